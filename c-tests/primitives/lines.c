/* GL_LINES: independent segments in every octant, horizontal, vertical and
 * diagonal, smooth-shaded from one colour to another.
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance
 * (before the rasterfix branch: 8 and 0).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "harness.h"
#include <math.h>

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glBegin(GL_LINES);
    /* a star of 16 segments from the centre, alternating colours */
    for (int i = 0; i < 16; i++) {
        float a = (float)i * 3.14159265f / 8.0f + 0.05f;
        glColor3f(1, 1, 1);
        glVertex2f(64.3f + 8.0f * cosf(a), 64.4f + 8.0f * sinf(a));
        glColor3f(i & 1 ? 1.0f : 0.0f, i & 2 ? 1.0f : 0.2f, i & 4 ? 1.0f : 0.3f);
        glVertex2f(64.3f + 56.0f * cosf(a), 64.4f + 56.0f * sinf(a));
    }
    /* axis-aligned segments near the border */
    glColor3f(1, 0, 0); glVertex2f(4.4f, 4.5f);
    glColor3f(0, 1, 0); glVertex2f(123.6f, 4.5f);
    glColor3f(0, 0, 1); glVertex2f(4.5f, 10.4f);
    glColor3f(1, 1, 0); glVertex2f(4.5f, 123.6f);
    glEnd();
}
