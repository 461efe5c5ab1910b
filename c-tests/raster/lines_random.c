/* Many random non-smooth lines of widths 1, 1.5, 2, 3, 4.5 and 10 (fixed
 * seed), one per 32x32 cell, endpoints on 1/2, 1/4 and 1/1000 pixel grids,
 * some horizontal or vertical, smooth-shaded; plus lines of every width that
 * cross the window border (clipped). Checks llvmpipe's line rule: the
 * diamond-exit ends, round_half_away(width) spans, its tie rules, and
 * attributes interpolated along the major axis.
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the
 * tolerance (max difference 1/255). On other seeds expect a few pixels: exact
 * ties on slanted long edges that the model gets wrong, 0-0.09 % of lit
 * pixels (docs/MESA-RASTER.md §5).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "harness.h"

TEST_SIZE(512, 512);

static unsigned seed = 12345u;
static unsigned next(void) { seed = seed * 1103515245u + 12345u; return (seed >> 8) & 0xffffu; }
/* A coordinate in [0, span) on a grid of 1/g. */
static float coord(int span, int g) { return (float)(next() % (unsigned)(span * g)) / (float)g; }

void scene(void)
{
    static const float widths[6] = {1.0f, 1.5f, 2.0f, 3.0f, 4.5f, 10.0f};
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glShadeModel(GL_SMOOTH);
    int cell = 0;
    for (int cy = 0; cy < 16; cy++) {
        for (int cx = 0; cx < 16; cx++, cell++) {
            float width = widths[cell % 6];
            int g = (cell % 4 == 0) ? 2 : (cell % 4 == 1) ? 4 : 1000;
            int margin = width > 5.0f ? 7 : 3;
            int span = 32 - 2 * margin;
            float ox = cx * 32.0f + margin, oy = cy * 32.0f + margin;
            float ax = ox + coord(span, g), ay = oy + coord(span, g);
            float bx = ox + coord(span, g), by = oy + coord(span, g);
            if (cell % 7 == 0) by = ay;
            if (cell % 11 == 0) bx = ax;
            glLineWidth(width);
            glBegin(GL_LINES);
            glColor3f(1.0f, (float)(next() % 256) / 255.0f, 0.2f);
            glVertex2f(ax, ay);
            glColor3f(0.1f, (float)(next() % 256) / 255.0f, 1.0f);
            glVertex2f(bx, by);
            glEnd();
        }
    }
    /* Across the border: clipped by the view volume before rasterization. */
    for (int i = 0; i < 6; i++) {
        glLineWidth(widths[i]);
        glBegin(GL_LINES);
        glColor3f(1, 1, 1);
        glVertex2f(-40.0f + 3.3f * i, 20.0f + 80.0f * i + 0.37f);
        glColor3f(0, 1, 0);
        glVertex2f(60.0f + 7.1f * i, 60.0f + 80.0f * i);
        glColor3f(1, 0, 1);
        glVertex2f(470.0f - 9.0f * i, 30.0f + 79.0f * i);
        glColor3f(0, 1, 1);
        glVertex2f(560.25f, 40.0f + 83.0f * i);
        glEnd();
    }
    glLineWidth(1.0f);
}
