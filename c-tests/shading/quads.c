/* Flat shading of GL_QUADS: each quad takes its fourth vertex.
 * Left smooth, right flat. */
#include "common.h"

static void draw(float x0)
{
    glBegin(GL_QUADS);
    vertex_colour(0); glVertex2f(x0 + 8.3f, 8.4f);
    vertex_colour(1); glVertex2f(x0 + 118.2f, 12.6f);
    vertex_colour(2); glVertex2f(x0 + 112.7f, 56.3f);
    vertex_colour(3); glVertex2f(x0 + 14.1f, 52.2f);
    vertex_colour(4); glVertex2f(x0 + 10.6f, 68.3f);
    vertex_colour(5); glVertex2f(x0 + 120.4f, 70.1f);
    vertex_colour(6); glVertex2f(x0 + 100.2f, 122.6f);
    vertex_colour(7); glVertex2f(x0 + 20.3f, 118.4f);
    glEnd();
}

void scene(void) { smooth_and_flat(draw); }
