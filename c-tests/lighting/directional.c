/* One directional light (w = 0) on a specular sphere; the light position is
 * given under a rotated modelview, so its eye-space direction comes from the
 * modelview at the time of glLight. Left: default LIGHT0, right: a coloured
 * light from the upper left. */
#include "common.h"
TEST_SIZE(256, 128);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    material4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    material4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.5f, 0.3f, 1.0f);
    cell(0, 0, 2, 1);
    sphere(NULL);
    cell(1, 0, 2, 1);
    glPushMatrix();
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    glPopMatrix();
    light4(GL_LIGHT0, GL_DIFFUSE, 0.3f, 0.8f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.0f, 0.2f, 1.0f);
    sphere(NULL);
}
