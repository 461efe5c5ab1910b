/* Shininess 0 (specular = s_cm*s_cli wherever n.l > 0) and 128 (a pin-point
 * highlight), with directional lights without spot (Mesa's shininess-0 bug
 * only concerns lights with a spot or attenuation: docs/LIGHTING.md). */
#include "common.h"
TEST_SIZE(256, 128);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.4f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.3f, 0.3f, 0.2f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    material4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.3f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    cell(0, 0, 2, 1);
    sphere_at(0.0f, 0.0f, -5.0f, 1.4f, 48, 32, NULL);
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    cell(1, 0, 2, 1);
    sphere_at(0.0f, 0.0f, -5.0f, 1.4f, 48, 32, NULL);
}
