/* Everything together: eight lights of every kind (directional, positional,
 * attenuated, spot, directional spot), local viewer, two-sided lighting with
 * different materials, colour material with colours per vertex, separate
 * specular, emission, GL_NORMALIZE under a scaled modelview: two spheres and
 * a sheet seen from both sides. */
#include "common.h"
TEST_SIZE(256, 256);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + i;
        glEnable(l);
        float a = 0.7f * i;
        light4(l, GL_DIFFUSE, 0.3f + 0.1f * (i % 3), 0.2f + 0.08f * i, 0.5f - 0.05f * i, 1.0f);
        light4(l, GL_SPECULAR, 0.4f, 0.3f + 0.05f * i, 0.6f, 1.0f);
        light4(l, GL_AMBIENT, 0.02f * i, 0.03f, 0.01f * (8 - i), 1.0f);
        light4(l, GL_POSITION, 3.0f * cosf(a), 3.0f * sinf(a), (i % 2) ? -3.0f : 1.0f, (i % 3 == 0) ? 0.0f : 1.0f);
        if (i % 3 != 0) {
            glLightf(l, GL_LINEAR_ATTENUATION, 0.05f * i);
            glLightf(l, GL_QUADRATIC_ATTENUATION, 0.01f * i);
        }
        if (i == 2 || i == 3 || i == 6) {
            float dir[3] = {-cosf(a), -sinf(a), -1.0f};
            glLightfv(l, GL_SPOT_DIRECTION, dir);
            glLightf(l, GL_SPOT_CUTOFF, 35.0f + 5.0f * i);
            glLightf(l, GL_SPOT_EXPONENT, 2.0f * i);
        }
    }
    material4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    material4(GL_BACK, GL_SPECULAR, 0.3f, 0.8f, 0.3f, 1.0f);
    material4(GL_BACK, GL_DIFFUSE, 0.3f, 0.3f, 0.9f, 1.0f);
    material4(GL_FRONT, GL_EMISSION, 0.05f, 0.0f, 0.1f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 7.0f);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    cell(0, 0, 1, 1);
    glTranslatef(0.0f, 0.0f, -6.0f);
    glScalef(1.2f, 0.9f, 1.1f);
    sphere_at(-1.1f, 0.9f, 0.0f, 0.9f, 24, 16, rainbow);
    sphere_at(1.1f, 0.9f, 0.0f, 0.9f, 24, 16, NULL);
    glRotatef(60.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
    grid(1.2f, 0.0f, 16, 0.2f, 0.0f, 1.0f, rainbow);
}
