/* glLineStipple with GL_LINE_STIPPLE: independent lines (the pattern restarts
 * at each segment), a strip and a loop (it runs on across vertices and
 * restarts at glBegin), factors 1, 2, 3 and 7, widths 1, 2 and 5, x- and
 * y-major, smooth-shaded; then the stipple disabled again.
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance.
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "harness.h"
#include <math.h>

TEST_SIZE(256, 256);

void scene(void)
{
    static const GLushort patterns[4] = {0x00FF, 0x0F0F, 0xA5C3, 0x1111};
    static const GLint factors[4] = {1, 2, 3, 7};
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_LINE_STIPPLE);
    for (int i = 0; i < 4; i++) {
        glLineStipple(factors[i], patterns[i]);
        glLineWidth(i == 3 ? 2.0f : 1.0f);
        glBegin(GL_LINES);
        glColor3f(1, 0, 0); glVertex2f(5.3f, 8.4f + 12.0f * i);
        glColor3f(0, 1, 0); glVertex2f(120.7f, 14.9f + 12.0f * i);
        glColor3f(0, 0, 1); glVertex2f(130.2f + 9.0f * i, 5.5f);
        glColor3f(1, 1, 0); glVertex2f(136.6f + 9.0f * i, 118.1f);
        glEnd();
    }
    glLineStipple(2, 0x3F07);
    glBegin(GL_LINE_STRIP);
    for (int k = 0; k < 9; k++) {
        glColor3f(k / 8.0f, 1.0f - k / 8.0f, 0.5f);
        glVertex2f(8.5f + 13.1f * k, 130.0f + (k & 1 ? 30.3f : 0.0f));
    }
    glEnd();
    glLineStipple(3, 0x5F5F);
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 7; k++) {
        float a = 6.2831853f * k / 7.0f;
        glColor3f(1.0f, k / 6.0f, 0.3f);
        glVertex2f(190.0f + 50.0f * cosf(a), 190.0f + 50.0f * sinf(a));
    }
    glEnd();
    glLineStipple(1, 0xF0F0);
    glLineWidth(5.0f);
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex2f(10.25f, 200.5f);
    glColor3f(0, 1, 1); glVertex2f(120.75f, 240.0f);
    glEnd();
    glLineWidth(1.0f);
    /* A strip crossing the border: the counter counts the clipped part only. */
    glLineStipple(4, 0x00FF);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 0, 1); glVertex2f(-60.0f, 175.3f);
    glColor3f(1, 1, 1); glVertex2f(100.0f, 185.7f);
    glColor3f(0, 1, 0); glVertex2f(110.0f, 300.0f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glBegin(GL_LINES);
    glColor3f(0.5f, 0.5f, 1); glVertex2f(5.5f, 250.5f); glVertex2f(250.5f, 250.5f);
    glEnd();
}
