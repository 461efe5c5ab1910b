/* Clipping at the left, right, bottom and top planes: a smooth triangle
 * that pokes out on every side, a quad larger than the view, and lines
 * crossing the borders.
 * fixedgl-test: coverage-cap=0.3% */
#include "harness.h"

void scene(void)
{
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-1.3f, -0.6f);
    glColor3f(0, 1, 0); glVertex2f(1.2f, -1.3f);
    glColor3f(0, 0, 1); glVertex2f(0.1f, 1.4f);
    glEnd();

    glBegin(GL_QUADS);
    glColor3f(1, 1, 0); glVertex2f(-3.0f, 0.5f);
    glColor3f(0, 1, 1); glVertex2f(0.2f, 0.55f);
    glColor3f(1, 0, 1); glVertex2f(0.25f, 3.0f);
    glColor3f(1, 1, 1); glVertex2f(-3.0f, 3.1f);
    glEnd();

    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex2f(-1.5f, -0.81f);
    glColor3f(0, 0, 0); glVertex2f(1.5f, -0.71f);
    glColor3f(1, 0.5f, 0); glVertex2f(0.61f, -1.5f);
    glColor3f(0, 0.5f, 1); glVertex2f(0.71f, 1.5f);
    glEnd();
}
