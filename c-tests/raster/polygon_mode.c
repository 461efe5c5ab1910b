/* glPolygonMode per face: cells with (front, back) = (LINE, FILL),
 * (POINT, LINE), (FILL, POINT) and FRONT_AND_BACK LINE; each cell has a
 * counter-clockwise (front) quad on top and a clockwise (back) quad below,
 * smooth-shaded.
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance
 * (before the rasterfix branch: 0 and 0).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "harness.h"

TEST_SIZE(256, 128);

static void quad(float x, float y, int clockwise)
{
    float xs[4] = {x + 4.3f, x + 58.6f, x + 54.2f, x + 8.4f};
    float ys[4] = {y + 4.2f, y + 6.3f, y + 52.7f, y + 54.6f};
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) {
        int i = clockwise ? 3 - k : k;
        glColor3f(i == 0 || i == 3, i == 1 || i == 3, i == 2);
        glVertex2f(xs[i], ys[i]);
    }
    glEnd();
}

void scene(void)
{
    static const GLenum front[3] = {GL_LINE, GL_POINT, GL_FILL};
    static const GLenum back[3] = {GL_FILL, GL_LINE, GL_POINT};
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glPointSize(3.0f);
    for (int c = 0; c < 4; c++) {
        if (c < 3) {
            glPolygonMode(GL_FRONT, front[c]);
            glPolygonMode(GL_BACK, back[c]);
        } else {
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        }
        quad(c * 64.0f, 64.0f, 0);
        quad(c * 64.0f, 0.0f, 1);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
}
