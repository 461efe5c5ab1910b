/* Flat shading with lighting: each triangle takes the lit colour of its
 * provoking vertex (the last of each strip triangle); two-sided lighting on
 * so back faces flat-shade with the back colour of that vertex. */
#include "common.h"
TEST_SIZE(256, 128);

void scene(void)
{
    begin_scene();
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT1, GL_POSITION, 1.0f, 1.0f, -3.0f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.9f, 0.3f, 1.0f);
    material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 15.0f);
    material4(GL_BACK, GL_DIFFUSE, 0.9f, 0.9f, 0.1f, 1.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    cell(0, 0, 2, 1);
    sphere_at(0.0f, 0.0f, -5.0f, 1.4f, 12, 8, NULL);
    cell(1, 0, 2, 1);
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(120.0f, 0.0f, 1.0f, 0.0f);
    grid(1.5f, 0.0f, 6, 0.3f, 0.2f, 1.0f, NULL);
}
