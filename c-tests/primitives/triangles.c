/* GL_TRIANGLES: independent smooth-shaded triangles of several shapes,
 * including a thin sliver and a pair sharing an edge. */
#include "harness.h"

void scene(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(8.3f, 8.6f);
    glColor3f(0, 1, 0); glVertex2f(60.2f, 14.1f);
    glColor3f(0, 0, 1); glVertex2f(30.7f, 58.9f);

    /* two triangles sharing the edge (70,10)-(120,60): no gap, no overlap */
    glColor3f(1, 1, 0); glVertex2f(70.4f, 10.2f);
    glColor3f(0, 1, 1); glVertex2f(120.6f, 10.7f);
    glColor3f(1, 0, 1); glVertex2f(120.1f, 60.3f);
    glColor3f(1, 1, 1); glVertex2f(70.4f, 10.2f);
    glColor3f(1, 0, 1); glVertex2f(120.1f, 60.3f);
    glColor3f(0.5f, 0.5f, 0); glVertex2f(70.9f, 60.8f);

    /* a thin sliver */
    glColor3f(1, 0.5f, 0); glVertex2f(5.2f, 70.3f);
    glColor3f(0, 0.5f, 1); glVertex2f(122.7f, 76.4f);
    glColor3f(0.5f, 1, 0.5f); glVertex2f(6.1f, 73.9f);

    /* clockwise winding draws too (no culling) */
    glColor3f(0.9f, 0.2f, 0.4f); glVertex2f(20.5f, 84.3f);
    glColor3f(0.2f, 0.9f, 0.4f); glVertex2f(50.3f, 122.6f);
    glColor3f(0.2f, 0.4f, 0.9f); glVertex2f(90.8f, 88.1f);
    glEnd();
}
