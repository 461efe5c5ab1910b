/* Flat shading of GL_TRIANGLE_FAN: triangle i takes vertex i+2, never the
 * centre. Left smooth, right flat. */
#include "common.h"
#include <math.h>

static void draw(float x0)
{
    glBegin(GL_TRIANGLE_FAN);
    vertex_colour(6);
    glVertex2f(x0 + 64.3f, 64.2f);
    for (int i = 0; i <= 6; i++) {
        float a = i * 2.0f * 3.14159265f / 6.0f + 0.2f;
        vertex_colour(i % 6);
        glVertex2f(x0 + 64.3f + 58.0f * cosf(a), 64.2f + 58.0f * sinf(a));
    }
    glEnd();
}

void scene(void) { smooth_and_flat(draw); }
