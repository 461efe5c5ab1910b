/* Distance attenuation of a positional light over a large grid: constant,
 * linear and quadratic terms in three cells (the ambient term is attenuated
 * too). Shininess is non-zero: Mesa's shininess-0 bug (docs/LIGHTING.md)
 * is not exercised. */
#include "common.h"
TEST_SIZE(384, 128);

void scene(void)
{
    static const float k[3][3] = {{2.0f, 0.0f, 0.0f}, {0.2f, 0.6f, 0.0f}, {0.1f, 0.0f, 0.35f}};
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT2);
    light4(GL_LIGHT2, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT2, GL_AMBIENT, 0.3f, 0.2f, 0.1f, 1.0f);
    light4(GL_LIGHT2, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    for (int i = 0; i < 3; i++) {
        cell(i, 0, 3, 1);
        light4(GL_LIGHT2, GL_POSITION, 0.4f, 0.3f, -4.2f, 1.0f);
        glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, k[i][0]);
        glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, k[i][1]);
        glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, k[i][2]);
        grid(1.8f, -5.5f, 24, 0.0f, 0.0f, 1.0f, NULL);
    }
}
