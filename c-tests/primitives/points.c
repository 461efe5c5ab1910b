/* GL_POINTS: a grid of single-pixel points in distinct colours, at
 * positions away from pixel edges so every rasterizer picks the same pixel.
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance
 * (before the rasterfix branch: 0 and 0).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "harness.h"

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glBegin(GL_POINTS);
    for (int j = 0; j < 15; j++) {
        for (int i = 0; i < 15; i++) {
            glColor3f(i / 14.0f, j / 14.0f, 1.0f - (i + j) / 28.0f);
            glVertex2f(6.3f + i * 8.0f + (j % 3) * 0.2f, 6.6f + j * 8.0f);
        }
    }
    glEnd();
}
