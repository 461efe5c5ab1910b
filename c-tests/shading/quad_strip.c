/* Flat shading of GL_QUAD_STRIP: quad i takes vertex 2i+4 (1-based), the
 * last of its four. Left smooth, right flat. */
#include "common.h"

static void draw(float x0)
{
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 8; i++) {
        vertex_colour(i);
        glVertex2f(x0 + 8.3f + (i / 2) * 36.7f + (i & 1) * 4.0f, (i & 1) ? 112.4f : 14.6f);
    }
    glEnd();
}

void scene(void) { smooth_and_flat(draw); }
