/* glEdgeFlag: in GL_LINE (and GL_POINT) polygon mode only edges (vertices)
 * whose starting vertex has the edge flag set are drawn. A hexagon drawn as
 * two quads sharing an inner edge hides that edge; a polygon hides every
 * other edge; points mode skips flagged-off vertices.
 * Measured against llvmpipe: 0 px differ in coverage, 0 px beyond the tolerance
 * (before the rasterfix branch: 5 and 1).
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#include "harness.h"

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);

    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glEdgeFlag(GL_TRUE);  glVertex2f(8.3f, 8.4f);
    glEdgeFlag(GL_TRUE);  glVertex2f(56.6f, 8.2f);
    glEdgeFlag(GL_FALSE); glVertex2f(56.4f, 56.3f);  /* the shared edge */
    glEdgeFlag(GL_TRUE);  glVertex2f(8.2f, 56.7f);
    glColor3f(0, 1, 0);
    glEdgeFlag(GL_TRUE);  glVertex2f(56.6f, 8.2f);
    glEdgeFlag(GL_TRUE);  glVertex2f(120.3f, 8.6f);
    glEdgeFlag(GL_TRUE);  glVertex2f(120.6f, 56.2f);
    glEdgeFlag(GL_FALSE); glVertex2f(56.4f, 56.3f);  /* the shared edge */
    glEnd();

    glBegin(GL_POLYGON);
    for (int i = 0; i < 6; i++) {
        static const float xs[6] = {20.3f, 50.2f, 60.6f, 44.4f, 16.2f, 8.7f};
        static const float ys[6] = {70.4f, 68.3f, 96.2f, 120.6f, 118.3f, 94.4f};
        glEdgeFlag(i % 2 == 0 ? GL_TRUE : GL_FALSE);
        glColor3f(1, 1, i / 5.0f);
        glVertex2f(xs[i], ys[i]);
    }
    glEnd();

    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(4.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 1, 1);
    glEdgeFlag(GL_TRUE);  glVertex2f(76.3f, 72.4f);
    glEdgeFlag(GL_FALSE); glVertex2f(120.2f, 74.6f);
    glEdgeFlag(GL_TRUE);  glVertex2f(98.7f, 120.3f);
    glEnd();
    glPointSize(1.0f);
    glEdgeFlag(GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}
