/* glOrtho with an off-centre, non-square volume and a non-default near/far:
 * a rotated cube and a triangle whose z is in the middle of the volume. */
#include "common.h"

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.0, 5.0, -2.0, 4.0, 2.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glTranslatef(0.0f, 1.0f, -7.0f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glScalef(1.5f, 1.5f, 1.5f);
    colour_cube();

    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1); glVertex3f(2.0f, -1.5f, -4.0f);
    glColor3f(1, 0.5f, 0); glVertex3f(4.8f, -1.8f, -4.0f);
    glColor3f(0.5f, 0, 1); glVertex3f(4.0f, 3.5f, -11.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}
