/* glLineWidth above 1 without smoothing: x-major and y-major lines of widths
 * 1..6 (wide lines are widened along the minor axis).
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance
 * (before the rasterfix branch: 32 and 0).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "harness.h"

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    for (int w = 1; w <= 6; w++) {
        glLineWidth((GLfloat)w);
        glBegin(GL_LINES);
        glColor3f(1, w / 6.0f, 0);
        glVertex2f(6.3f, 6.4f + (w - 1) * 10.2f);     /* x-major, gentle slope */
        glColor3f(0, w / 6.0f, 1);
        glVertex2f(60.6f, 12.3f + (w - 1) * 10.2f);
        glColor3f(1, 1, 1);
        glVertex2f(72.4f + (w - 1) * 9.3f, 6.2f);     /* y-major */
        glColor3f(1, 0, 1);
        glVertex2f(78.3f + (w - 1) * 9.3f, 60.7f);
        glEnd();
    }
    glLineWidth(4.0f);
    glBegin(GL_LINE_STRIP);
    glColor3f(0, 1, 0); glVertex2f(8.3f, 80.4f);
    glColor3f(1, 1, 0); glVertex2f(60.2f, 120.3f);
    glColor3f(0, 1, 1); glVertex2f(118.6f, 76.2f);
    glEnd();
    glLineWidth(1.0f);
}
