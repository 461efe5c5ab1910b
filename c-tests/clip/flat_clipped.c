/* A flat-shaded triangle and quad that are clipped keep the provoking
 * vertex's colour on every piece, even when that vertex is clipped away. */
#include "harness.h"

void scene(void)
{
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);

    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.4f, -0.8f);
    glColor3f(0, 0, 1); glVertex2f(-2.0f, 0.3f);  /* provoking, outside */
    glEnd();

    glBegin(GL_QUADS);
    glColor3f(1, 1, 0); glVertex2f(0.1f, 0.1f);
    glColor3f(0, 1, 1); glVertex2f(0.8f, 0.15f);
    glColor3f(1, 0, 1); glVertex2f(0.9f, 0.9f);
    glColor3f(1, 1, 1); glVertex3f(0.2f, 0.8f, 3.0f);  /* provoking, beyond near */
    glEnd();

    glBegin(GL_POLYGON);
    glColor3f(1, 0.5f, 0); glVertex2f(-1.5f, 0.5f);  /* provoking (first), outside */
    glColor3f(0, 0, 0); glVertex2f(-0.3f, 0.4f);
    glColor3f(0, 0, 0); glVertex2f(-0.2f, 0.95f);
    glColor3f(0, 0, 0); glVertex2f(-0.8f, 0.9f);
    glEnd();
    glShadeModel(GL_SMOOTH);
}
