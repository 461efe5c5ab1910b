/* glPointSize 1..8 without smoothing: square points, rows at different
 * sub-pixel offsets (odd sizes centre on the pixel containing the point,
 * even sizes on the nearest pixel corner).
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance
 * (before the rasterfix branch: 0 and 0).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "harness.h"

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    for (int size = 1; size <= 8; size++) {
        glPointSize((GLfloat)size);
        glBegin(GL_POINTS);
        for (int row = 0; row < 4; row++) {
            static const float offsets[4] = {0.3f, 0.6f, 0.1f, 0.8f};
            glColor3f(size / 8.0f, row / 3.0f, 1.0f - size / 8.0f);
            glVertex2f(10.0f + (size - 1) * 15.0f + offsets[row], 14.0f + row * 30.0f + offsets[3 - row]);
        }
        glEnd();
    }
    glPointSize(2.5f); /* a non-integer size */
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex2f(120.4f, 120.3f);
    glEnd();
    glPointSize(1.0f);
}
