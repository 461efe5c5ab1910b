/* Emission: added to the lit colour (left, with a dim light), and alone with
 * every light off (right: the flat emissive colour plus a*scene ambient). */
#include "common.h"
TEST_SIZE(256, 128);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    material4(GL_FRONT, GL_EMISSION, 0.3f, 0.1f, 0.05f, 1.0f);
    material4(GL_FRONT, GL_AMBIENT, 0.5f, 0.2f, 0.6f, 1.0f);
    float scene_ambient[4] = {0.3f, 0.5f, 0.2f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_ambient);
    cell(0, 0, 2, 1);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    sphere(NULL);
    cell(1, 0, 2, 1);
    glDisable(GL_LIGHT0);
    sphere(NULL);
}
