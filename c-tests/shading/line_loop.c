/* Flat shading of GL_LINE_LOOP: segment i takes vertex i+1, and the closing
 * segment (last vertex back to the first) takes vertex 1. Left smooth, right
 * flat.
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance
 * (before the rasterfix branch: 2 and 1).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "common.h"
#include <math.h>

static void draw(float x0)
{
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 5; i++) {
        float a = i * 2.0f * 3.14159265f / 5.0f + 0.15f;
        vertex_colour(i);
        glVertex2f(x0 + 64.3f + 56.0f * cosf(a), 64.2f + 56.0f * sinf(a));
    }
    glEnd();
}

void scene(void) { smooth_and_flat(draw); }
