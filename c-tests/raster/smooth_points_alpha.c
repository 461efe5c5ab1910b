/* GL_POINT_SMOOTH with the alpha channel written (blending off, cleared to
 * 0): the scene of smooth_points, whose alpha holds colour alpha × coverage.
 * This is a known, deliberate difference from llvmpipe 22.3, bounded here:
 * its draw module runs the AA-point coverage with the two branches swapped,
 * so the rim gets the full colour alpha and the inside up to
 * (1 − d)/(1 − k) times it (clamped at 1); fixedgl gives coverage 1 inside
 * and a falloff to 0 at the rim, within [0, 1] as the spec requires
 * (docs/MESA-RASTER.md §6b).
 * Measured: of 1342 lit pixels, all have Mesa's colour, 277 have its alpha
 * within 1/255; 1065 px (6.5 % of the picture) differ, by up to 253/255 in
 * alpha; 3 px differ in coverage (exact rim ties, see smooth_points).
 * fixedgl-test: coverage-cap=0.02% tolerance=1 diff-cap=6.51% */
#include "harness.h"

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    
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
