/* Two-sided lighting with different front and back materials: a wavy sheet
 * seen partly from the back (the normals point to +z; the sheet is rotated
 * so that half of it faces away), TWO_SIDE off (left) and on (right). */
#include "common.h"
TEST_SIZE(256, 128);

static void sheet(void)
{
    int n = 20;
    for (int j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= n; i++) {
            for (int k = 0; k < 2; k++) {
                float u = -1.0f + 2.0f * i / n, v = -1.0f + 2.0f * (j + 1 - k) / n;
                float z = 0.4f * sinf(2.5f * u) * cosf(1.5f * v);
                float dzdu = 0.4f * 2.5f * cosf(2.5f * u) * cosf(1.5f * v);
                float dzdv = -0.4f * 1.5f * sinf(2.5f * u) * sinf(1.5f * v);
                glNormal3f(-dzdu, -dzdv, 1.0f);
                glVertex3f(1.6f * u, 1.6f * v, z);
            }
        }
        glEnd();
    }
}

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1.0f, 0.0f);
    material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.3f, 0.2f, 1.0f);
    material4(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.9f, 1.0f);
    material4(GL_BACK, GL_AMBIENT, 0.1f, 0.4f, 0.1f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    material4(GL_BACK, GL_SPECULAR, 0.2f, 0.9f, 0.2f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 10.0f);
    for (int i = 0; i < 2; i++) {
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, i);
        cell(i, 0, 2, 1);
        glTranslatef(0.0f, 0.0f, -5.0f);
        glRotatef(110.0f, 0.0f, 1.0f, 0.0f);
        glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
        sheet();
    }
}
