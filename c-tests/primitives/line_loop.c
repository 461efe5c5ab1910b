/* GL_LINE_LOOP: a pentagon and a star, smooth-shaded; the closing segment
 * runs from the last vertex back to the first.
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance
 * (before the rasterfix branch: 4 and 0).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "harness.h"
#include <math.h>

static void loop(float cx, float cy, float r, int n, int step)
{
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < n; i++) {
        float a = (float)(i * step) * 2.0f * 3.14159265f / n + 0.1f;
        glColor3f(i == 0, i == 1 || i == 3, i >= 2);
        glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
    }
    glEnd();
}

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    loop(34.3f, 64.4f, 28.0f, 5, 1);
    loop(94.2f, 64.3f, 28.0f, 5, 2);
    /* a loop of only two vertices draws the segment twice */
    loop(64.4f, 14.2f, 10.0f, 2, 1);
}
