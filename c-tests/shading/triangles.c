/* Flat shading of GL_TRIANGLES takes the colour of each triangle's third
 * vertex. Left smooth, right flat. */
#include "common.h"

static void draw(float x0)
{
    glBegin(GL_TRIANGLES);
    vertex_colour(0); glVertex2f(x0 + 8.3f, 8.4f);
    vertex_colour(1); glVertex2f(x0 + 118.6f, 10.2f);
    vertex_colour(2); glVertex2f(x0 + 60.4f, 58.7f);
    vertex_colour(3); glVertex2f(x0 + 10.2f, 66.3f);
    vertex_colour(4); glVertex2f(x0 + 116.7f, 70.1f);
    vertex_colour(5); glVertex2f(x0 + 62.3f, 122.6f);
    glEnd();
}

void scene(void) { smooth_and_flat(draw); }
