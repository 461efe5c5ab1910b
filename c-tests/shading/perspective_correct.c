/* Perspective-correct colour interpolation: a large smooth-shaded quad that
 * recedes from the near plane into the distance, with colour bands drawn as
 * separate quads alongside so a screen-linear interpolation shows up. */
#include "harness.h"

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* a floor from z = -1.2 to z = -60 */
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex3f(-1.1f, -1.0f, -1.2f);
    glColor3f(0, 1, 0); glVertex3f(1.1f, -1.0f, -1.2f);
    glColor3f(0, 0, 1); glVertex3f(1.1f, -1.0f, -60.0f);
    glColor3f(1, 1, 1); glVertex3f(-1.1f, -1.0f, -60.0f);
    glEnd();

    /* a wall on the right, split in two triangles with the colour changing
     * along the depth only */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex3f(1.0f, -0.9f, -1.1f);
    glColor3f(0, 0, 1); glVertex3f(1.0f, -0.9f, -40.0f);
    glColor3f(0, 0, 1); glVertex3f(1.0f, 3.0f, -40.0f);
    glColor3f(1, 1, 0); glVertex3f(1.0f, -0.9f, -1.1f);
    glColor3f(0, 0, 1); glVertex3f(1.0f, 3.0f, -40.0f);
    glColor3f(1, 1, 0); glVertex3f(1.0f, 3.0f, -1.1f);
    glEnd();
}
