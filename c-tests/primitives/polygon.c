/* GL_POLYGON: a convex octagon and a convex pentagon with per-vertex
 * colours, and a degenerate two-vertex polygon that draws nothing. */
#include "harness.h"
#include <math.h>

static void polygon(float cx, float cy, float r, int n)
{
    glBegin(GL_POLYGON);
    for (int i = 0; i < n; i++) {
        float a = i * 2.0f * 3.14159265f / n + 0.3f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (float)i / n);
        glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
    }
    glEnd();
}

void scene(void)
{
    glClearColor(0.2f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    polygon(40.3f, 84.2f, 36.0f, 8);
    polygon(96.4f, 34.6f, 28.0f, 5);

    glBegin(GL_POLYGON);
    glColor3f(1, 1, 1);
    glVertex2f(10.0f, 10.0f);
    glVertex2f(60.0f, 20.0f);
    glEnd();
}
