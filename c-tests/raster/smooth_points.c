/* GL_POINT_SMOOTH, sizes 1..10 and fractional sizes at sub-pixel positions,
 * blending off, alpha not written (glColorMask alpha off): the footprint
 * (which pixels a smooth point writes) and the colours are compared.
 * llvmpipe's footprint: pixel centres inside the disc of radius
 * max(size/2, 1) and inside the square of that half-side by the triangle
 * fill rule.  The alpha (coverage) is not compared here: llvmpipe 22.3
 * computes it with the draw module's two branches swapped (full alpha on
 * the rim, more than the colour's alpha inside), fixedgl as the spec says;
 * smooth_points_alpha bounds that difference (docs/MESA-RASTER.md §6b).
 * Measured: 0 px differ in colour; 3 px (0.02 %) differ in coverage, all
 * exact ties (a centre exactly on the rim), where llvmpipe's interpolated
 * distance rounds either way (fixedgl keeps the rim).
 * fixedgl-test: coverage-cap=0.02% tolerance=1 diff-cap=0% */
#include "harness.h"

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    glEnable(GL_POINT_SMOOTH);
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
    static const float sizes[12] = {1, 1.5f, 2, 2.5f, 3, 3.7f, 4, 5, 6, 7, 8, 10};
    static const float offsets[4][2] = {{0.0f, 0.0f}, {0.5f, 0.5f}, {0.25f, 0.7f}, {0.9f, 0.1f}};
    for (int s = 0; s < 12; s++) {
        glPointSize(sizes[s]);
        glBegin(GL_POINTS);
        for (int k = 0; k < 4; k++) {
            glColor4f(s / 11.0f, k / 3.0f, 1.0f - s / 11.0f, 0.7f);
            float x = 8.0f + (s % 6) * 20.0f + offsets[k][0];
            float y = 8.0f + (s / 6) * 64.0f + k * 14.0f + offsets[k][1];
            glVertex2f(x, y);
        }
        glEnd();
    }
    glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST);
    glPointSize(20.0f);
    glBegin(GL_POINTS);
    glColor4f(1, 1, 1, 1);
    glVertex2f(64.3f, 56.6f);
    glEnd();
    glPointSize(1.0f);
    glDisable(GL_POINT_SMOOTH);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}
