/* glViewport sub-rectangles: the same scene drawn into four viewports of
 * different sizes and aspect ratios, one partly outside the window; the
 * viewport clamps nothing but clips to the window. */
#include "harness.h"

static void picture(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, -0.8f);
    glColor3f(0, 0, 1); glVertex2f(0.0f, 0.9f);
    glEnd();
    glColor3f(1, 1, 1);
    glRectf(-1.0f, 0.8f, -0.8f, 1.0f); /* marks the top-left corner */
}

void scene(void)
{
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glViewport(0, 0, 64, 64);
    picture();
    glViewport(70, 4, 54, 30);
    picture();
    glViewport(8, 72, 30, 50);
    picture();
    glViewport(80, 80, 96, 96); /* extends past the top-right corner */
    picture();
    glViewport(0, 0, 128, 128);
}
