/* A positional light (w != 0) without attenuation close to a sphere, and a
 * second one with w = 2 (position divided by w), each on its own sphere. */
#include "common.h"
TEST_SIZE(256, 128);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT1, GL_DIFFUSE, 1.0f, 0.9f, 0.7f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    cell(0, 0, 2, 1);
    light4(GL_LIGHT1, GL_POSITION, -1.5f, 1.5f, -2.5f, 1.0f);
    sphere(NULL);
    cell(1, 0, 2, 1);
    light4(GL_LIGHT1, GL_POSITION, 3.0f, -1.0f, -4.0f, 2.0f);
    sphere(NULL);
}
