/* GL_LINE_STRIP: a zig-zag and a spiral, smooth-shaded per vertex.
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance
 * (before the rasterfix branch: 3 and 2).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "harness.h"
#include <math.h>

void scene(void)
{
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 12; i++) {
        glColor3f(i % 3 == 0, i % 3 == 1, i % 3 == 2);
        glVertex2f(6.3f + i * 10.3f, i & 1 ? 30.6f : 8.2f);
    }
    glEnd();

    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 40; i++) {
        float a = i * 0.45f;
        float r = 6.0f + i * 1.1f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), i / 40.0f);
        glVertex2f(64.2f + r * cosf(a), 84.3f + 0.8f * r * sinf(a));
    }
    glEnd();
}
