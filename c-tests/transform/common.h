/* Shared by the transform tests: a unit cube (-1..1) with a colour per face,
 * drawn with GL_QUADS, for scenes seen through a projection. */
#ifndef TRANSFORM_COMMON_H
#define TRANSFORM_COMMON_H
#include "harness.h"

static void colour_cube(void)
{
    static const float v[8][3] = {
        {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
        {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1},
    };
    static const int faces[6][4] = {
        {4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4},
    };
    static const float colours[6][3] = {
        {1, 0, 0}, {0, 1, 1}, {0, 1, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 0},
    };
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        glColor3fv(colours[f]);
        for (int k = 0; k < 4; k++)
            glVertex3fv(v[faces[f][k]]);
    }
    glEnd();
}
#endif
