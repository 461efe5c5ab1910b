/* Spot lights on a grid: the cone edge (cutoff 25 degrees, exponent 0 and
 * 20), a directional light with a spot (the spot factor applies to it too),
 * and a wide cone (cutoff 70) with attenuation. No vertex lies exactly on a
 * cone edge (Mesa tests dot > cos(cutoff), the spec >=: docs/LIGHTING.md). */
#include "common.h"
TEST_SIZE(256, 256);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT3);
    light4(GL_LIGHT3, GL_DIFFUSE, 1.0f, 0.9f, 0.6f, 1.0f);
    light4(GL_LIGHT3, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT3, GL_AMBIENT, 0.2f, 0.2f, 0.4f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
    for (int c = 0; c < 4; c++) {
        cell(c % 2, c / 2, 2, 2);
        float dir[3] = {0.15f, -0.1f, -1.0f};
        glLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, dir);
        if (c == 2) {
            light4(GL_LIGHT3, GL_POSITION, 0.1f, 0.05f, 1.0f, 0.0f);
        } else {
            light4(GL_LIGHT3, GL_POSITION, 0.0f, 0.2f, -2.0f, 1.0f);
        }
        glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, c == 3 ? 70.0f : (c == 2 ? 80.0f : 25.0f));
        glLightf(GL_LIGHT3, GL_SPOT_EXPONENT, c == 1 ? 20.0f : (c == 3 ? 3.0f : 0.0f));
        glLightf(GL_LIGHT3, GL_LINEAR_ATTENUATION, c == 3 ? 0.3f : 0.0f);
        grid(2.2f, -5.3f, 40, 0.0f, 0.0f, 1.0f, NULL);
    }
}
