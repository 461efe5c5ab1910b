/* Flat shading of GL_LINES takes each segment's second vertex, of
 * GL_LINE_STRIP vertex i+1. Left smooth, right flat.
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance
 * (before the rasterfix branch: 15 and 0).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "common.h"

static void draw(float x0)
{
    glBegin(GL_LINES);
    for (int i = 0; i < 6; i++) {
        vertex_colour(i); glVertex2f(x0 + 6.3f, 8.4f + i * 9.1f);
        vertex_colour(i + 3); glVertex2f(x0 + 121.6f, 12.2f + i * 8.3f);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 7; i++) {
        vertex_colour(i);
        glVertex2f(x0 + 6.4f + i * 19.1f, (i & 1) ? 70.3f : 120.2f);
    }
    glEnd();
}

void scene(void) { smooth_and_flat(draw); }
