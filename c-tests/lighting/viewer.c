/* Local vs infinite viewer: the same specular sphere lit by a positional and
 * a directional light, GL_LIGHT_MODEL_LOCAL_VIEWER off (left) and on
 * (right); the sphere is off-axis so the two half vectors differ. */
#include "common.h"
TEST_SIZE(256, 128);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT4);
    light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT4, GL_POSITION, 2.0f, -1.0f, -2.0f, 1.0f);
    light4(GL_LIGHT4, GL_DIFFUSE, 0.2f, 0.4f, 0.9f, 1.0f);
    light4(GL_LIGHT4, GL_SPECULAR, 0.9f, 0.9f, 0.2f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    for (int i = 0; i < 2; i++) {
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, i);
        cell(i, 0, 2, 1);
        sphere_at(0.9f, 0.5f, -5.0f, 1.0f, 24, 16, NULL);
    }
}
