/* GL_QUADS: independent quads, convex but not rectangular, with a colour per
 * corner. A trailing partial quad (fewer than 4 vertices) is ignored. */
#include "harness.h"

void scene(void)
{
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(8.3f, 8.4f);
    glColor3f(0, 1, 0); glVertex2f(58.6f, 12.2f);
    glColor3f(0, 0, 1); glVertex2f(54.1f, 56.7f);
    glColor3f(1, 1, 0); glVertex2f(12.2f, 50.3f);

    glColor3f(0, 1, 1); glVertex2f(70.2f, 30.3f);
    glColor3f(1, 0, 1); glVertex2f(100.7f, 6.1f);
    glColor3f(1, 1, 1); glVertex2f(122.4f, 40.6f);
    glColor3f(0, 0, 0); glVertex2f(90.3f, 60.2f);

    glColor3f(1, 0.5f, 0); glVertex2f(10.4f, 70.2f);
    glColor3f(0, 0.5f, 1); glVertex2f(118.3f, 74.6f);
    glColor3f(0.5f, 1, 0); glVertex2f(110.5f, 120.3f);
    glColor3f(1, 0, 0.5f); glVertex2f(20.1f, 110.2f);

    /* incomplete: ignored */
    glColor3f(1, 1, 1); glVertex2f(0.5f, 0.5f);
    glVertex2f(127.5f, 0.5f);
    glVertex2f(127.5f, 127.5f);
    glEnd();
}
