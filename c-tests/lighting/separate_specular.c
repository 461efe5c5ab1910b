/* GL_SEPARATE_SPECULAR_COLOR: the specular sum goes to the secondary colour
 * and is added per fragment (here without texturing the visible difference
 * is the separate clamping of the two colours). Left SINGLE_COLOR, right
 * SEPARATE_SPECULAR_COLOR, with a bright diffuse term so sums exceed 1. */
#include "common.h"
TEST_SIZE(256, 128);

void scene(void)
{
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT5);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.2f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.3f, 0.6f, 1.0f, 1.0f);
    light4(GL_LIGHT5, GL_POSITION, 2.0f, 2.0f, -3.0f, 1.0f);
    light4(GL_LIGHT5, GL_DIFFUSE, 0.8f, 0.8f, 0.1f, 1.0f);
    light4(GL_LIGHT5, GL_SPECULAR, 1.0f, 0.3f, 0.9f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    material4(GL_FRONT, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 6.0f);
    for (int i = 0; i < 2; i++) {
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, i ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        cell(i, 0, 2, 1);
        sphere(NULL);
    }
}
