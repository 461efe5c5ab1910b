/* Flat shading of GL_TRIANGLE_STRIP: triangle i takes vertex i+2.
 * Left smooth, right flat. */
#include "common.h"

static void draw(float x0)
{
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; i++) {
        vertex_colour(i);
        glVertex2f(x0 + 6.3f + (i / 2) * 38.1f, (i & 1) ? 24.4f : 100.6f);
    }
    glEnd();
}

void scene(void) { smooth_and_flat(draw); }
