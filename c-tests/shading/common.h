/* Shared by the shading tests: each draws the same primitive twice, smooth
 * on the left half of the window and flat on the right half, with a distinct
 * colour per vertex, so the flat half shows which vertex is the provoking
 * one. draw(x0) draws the primitive with its left edge at x0. */
#ifndef SHADING_COMMON_H
#define SHADING_COMMON_H
#include "harness.h"

TEST_SIZE(256, 128);

/* Eight clearly distinct colours, then repeats. */
static void vertex_colour(int i)
{
    static const GLubyte palette[8][3] = {
        {255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0},
        {0, 255, 255}, {255, 0, 255}, {255, 255, 255}, {255, 128, 0},
    };
    glColor3ubv(palette[i % 8]);
}

static void smooth_and_flat(void (*draw)(float x0))
{
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glShadeModel(GL_SMOOTH);
    draw(0.0f);
    glShadeModel(GL_FLAT);
    draw(128.0f);
    glShadeModel(GL_SMOOTH);
}
#endif
