/* Flat shading of GL_POLYGON takes the FIRST vertex's colour (unlike every
 * other primitive). Left smooth, right flat. */
#include "common.h"
#include <math.h>

static void draw(float x0)
{
    glBegin(GL_POLYGON);
    for (int i = 0; i < 7; i++) {
        float a = i * 2.0f * 3.14159265f / 7.0f + 0.25f;
        vertex_colour(i);
        glVertex2f(x0 + 64.3f + 58.0f * cosf(a), 64.2f + 58.0f * sinf(a));
    }
    glEnd();
}

void scene(void) { smooth_and_flat(draw); }
