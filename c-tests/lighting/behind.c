/* A light behind the surface: a grid facing the viewer lit by a positional
 * and a directional light from behind it; n.l < 0 everywhere, so there is
 * neither diffuse nor specular (f_i = 0) - only ambient terms remain. A
 * third light grazes the surface so some vertices have n.l > 0. */
#include "common.h"
TEST_SIZE(128, 128);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT6);
    glEnable(GL_LIGHT7);
    light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.1f, -1.0f, 0.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.2f, 0.1f, 1.0f);
    light4(GL_LIGHT6, GL_POSITION, 0.0f, 0.0f, -7.0f, 1.0f);
    light4(GL_LIGHT6, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT6, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT6, GL_AMBIENT, 0.2f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT7, GL_POSITION, -3.0f, 0.0f, -5.4f, 1.0f);
    light4(GL_LIGHT7, GL_DIFFUSE, 0.2f, 0.6f, 1.0f, 1.0f);
    light4(GL_LIGHT7, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
    cell(0, 0, 1, 1);
    grid(2.0f, -5.5f, 30, 0.0f, 0.0f, 1.0f, NULL);
}
