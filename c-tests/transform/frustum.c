/* glFrustum: three colour cubes at different distances in an off-centre
 * frustum, with the depth test on. */
#include "common.h"

void scene(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 1.2, -1.0, 1.0, 1.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glTranslatef(-1.5f, 0.8f, -5.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    colour_cube();
    glLoadIdentity();
    glTranslatef(1.6f, -0.5f, -8.0f);
    glRotatef(-40.0f, 0.3f, 1.0f, 0.2f);
    colour_cube();
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -20.0f);
    glRotatef(45.0f, 1.0f, 0.0f, 1.0f);
    glScalef(3.0f, 3.0f, 3.0f);
    colour_cube();
    glDisable(GL_DEPTH_TEST);
}
