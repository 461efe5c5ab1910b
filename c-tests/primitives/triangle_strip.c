/* GL_TRIANGLE_STRIP: a ribbon of 10 triangles with per-vertex colours, and a
 * second strip of 7 vertices (5 triangles, alternating winding). */
#include "harness.h"

void scene(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 12; i++) {
        float x = 6.3f + (i / 2) * 22.1f;
        float y = (i & 1) ? 20.4f : 62.7f + (i % 4) * 3.0f;
        glColor3f((i % 3) == 0, (i % 3) == 1, (i % 3) == 2);
        glVertex2f(x, y);
    }
    glEnd();

    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(1, 1, 0); glVertex2f(10.2f, 80.3f);
    glColor3f(0, 1, 1); glVertex2f(30.6f, 120.4f);
    glColor3f(1, 0, 1); glVertex2f(50.3f, 82.2f);
    glColor3f(1, 1, 1); glVertex2f(80.1f, 118.7f);
    glColor3f(1, 0, 0); glVertex2f(100.5f, 84.6f);
    glColor3f(0, 1, 0); glVertex2f(120.5f, 124.6f);
    glColor3f(0, 0, 1); glVertex2f(124.3f, 76.2f);
    glEnd();
}
