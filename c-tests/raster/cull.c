/* Face culling: eight cells, columns = culling off, GL_BACK, GL_FRONT,
 * GL_FRONT_AND_BACK; top row glFrontFace(GL_CCW), bottom row GL_CW. Each cell
 * holds a counter-clockwise triangle (warm colours) and a clockwise one
 * (cool colours). */
#include "harness.h"

TEST_SIZE(256, 128);

static void cell(float x0, float y0)
{
    glBegin(GL_TRIANGLES);
    /* counter-clockwise in window coordinates */
    glColor3f(1, 0, 0); glVertex2f(x0 + 4.3f, y0 + 6.2f);
    glColor3f(1, 1, 0); glVertex2f(x0 + 30.6f, y0 + 8.4f);
    glColor3f(1, 0.5f, 0); glVertex2f(x0 + 14.2f, y0 + 58.7f);
    /* clockwise */
    glColor3f(0, 0, 1); glVertex2f(x0 + 34.3f, y0 + 6.2f);
    glColor3f(0, 1, 1); glVertex2f(x0 + 44.2f, y0 + 58.7f);
    glColor3f(0, 1, 0); glVertex2f(x0 + 60.6f, y0 + 8.4f);
    glEnd();
}

void scene(void)
{
    static const GLenum faces[4] = {0, GL_BACK, GL_FRONT, GL_FRONT_AND_BACK};
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    for (int row = 0; row < 2; row++) {
        glFrontFace(row == 0 ? GL_CCW : GL_CW);
        for (int col = 0; col < 4; col++) {
            if (faces[col]) {
                glEnable(GL_CULL_FACE);
                glCullFace(faces[col]);
            } else {
                glDisable(GL_CULL_FACE);
            }
            cell(col * 64.0f, (1 - row) * 64.0f);
        }
    }
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
}
