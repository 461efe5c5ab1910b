/* Normals under a scaled modelview: the normal matrix is the inverse
 * transpose. Cells: no renormalisation under a uniform scale 0.6 (normals
 * too long, brighter), GL_RESCALE_NORMAL under the same scale, GL_NORMALIZE
 * under a non-uniform scale, and non-unit normals given by the application
 * with GL_NORMALIZE. */
#include "common.h"
TEST_SIZE(256, 256);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.7f, 1.0f, 0.0f);
    material4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    for (int c = 0; c < 4; c++) {
        cell(c % 2, c / 2, 2, 2);
        glTranslatef(0.0f, 0.0f, -5.0f);
        if (c == 2)
            glScalef(1.3f, 0.6f, 0.9f);
        else if (c < 2)
            glScalef(0.6f, 0.6f, 0.6f);
        if (c == 1) glEnable(GL_RESCALE_NORMAL);
        if (c >= 2) glEnable(GL_NORMALIZE);
        if (c == 3) {
            for (int j = 0; j < 12; j++) {
                glBegin(GL_TRIANGLE_STRIP);
                for (int i = 0; i <= 16; i++) {
                    for (int k = 0; k < 2; k++) {
                        float t = PI_F * (j + 1 - k) / 12, p = 2.0f * PI_F * i / 16;
                        float x = sinf(t) * cosf(p), y = cosf(t), z = sinf(t) * sinf(p);
                        float len = 0.3f + 2.0f * (float)i / 16;
                        glNormal3f(len * x, len * y, len * z);
                        glVertex3f(1.4f * x, 1.4f * y, 1.4f * z);
                    }
                }
                glEnd();
            }
        } else {
            sphere_at(0.0f, 0.0f, 0.0f, 1.4f, 24, 16, NULL);
        }
        glDisable(GL_RESCALE_NORMAL);
        glDisable(GL_NORMALIZE);
    }
}
