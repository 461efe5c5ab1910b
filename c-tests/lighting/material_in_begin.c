/* glMaterial between glBegin and glEnd applies to the vertices after it: a
 * strip whose diffuse colour changes every few vertices (and once for the
 * back face only, which must not change the front), and GL_QUADS with a
 * shininess change inside. */
#include "common.h"
TEST_SIZE(256, 128);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.3f, 1.0f, 0.0f);
    material4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    cell(0, 0, 2, 1);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 16; i++) {
        if (i % 3 == 0)
            material4(GL_FRONT, GL_DIFFUSE, 0.1f * (i % 7), 0.9f - 0.05f * i, 0.3f + 0.04f * i, 1.0f);
        if (i == 8)
            material4(GL_BACK, GL_DIFFUSE, 1.0f, 0.0f, 0.0f, 1.0f);
        for (int k = 0; k < 2; k++) {
            float x = -1.8f + 3.6f * i / 16, y = k ? -1.0f : 1.0f;
            glNormal3f(0.3f * x, 0.4f * y, 1.0f);
            glVertex3f(x, y, -5.0f);
        }
    }
    glEnd();
    cell(1, 0, 2, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 2.0f);
    glBegin(GL_QUADS);
    for (int q = 0; q < 4; q++) {
        float x0 = -1.8f + 0.9f * q;
        if (q == 2) glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
        glNormal3f(-0.3f, -0.3f, 1.0f); glVertex3f(x0, -1.5f, -5.0f);
        glNormal3f(0.3f, -0.3f, 1.0f);  glVertex3f(x0 + 0.85f, -1.5f, -5.0f);
        glNormal3f(0.3f, 0.3f, 1.0f);   glVertex3f(x0 + 0.85f, 1.5f, -5.0f);
        glNormal3f(-0.3f, 0.3f, 1.0f);  glVertex3f(x0, 1.5f, -5.0f);
    }
    glEnd();
}
