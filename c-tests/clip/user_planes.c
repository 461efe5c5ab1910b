/* User clip planes GL_CLIP_PLANE0..5: six planes cut a smooth full-window
 * quad down to a hexagon. The planes are given under a rotated modelview
 * matrix, so their equations are transformed into eye space when set. */
#include "harness.h"
#include <math.h>

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glPushMatrix();
    glRotatef(10.0f, 0.0f, 0.0f, 1.0f);
    for (int i = 0; i < 6; i++) {
        double a = i * 3.14159265358979 / 3.0;
        /* keeps points with -(cos a x + sin a y) + d >= 0 */
        GLdouble plane[4] = {-cos(a), -sin(a), 0.0, 0.6 + 0.05 * i};
        glClipPlane(GL_CLIP_PLANE0 + i, plane);
        glEnable(GL_CLIP_PLANE0 + i);
    }
    glPopMatrix();

    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(-1, -1);
    glColor3f(0, 1, 0); glVertex2f(1, -1);
    glColor3f(0, 0, 1); glVertex2f(1, 1);
    glColor3f(1, 1, 0); glVertex2f(-1, 1);
    glEnd();

    /* plane 0 off for a second, smaller quad at the right edge */
    glDisable(GL_CLIP_PLANE0);
    glColor3f(1, 1, 1);
    glRectf(0.5f, -0.15f, 0.95f, 0.15f);
    for (int i = 1; i < 6; i++)
        glDisable(GL_CLIP_PLANE0 + i);
}
