/* glPolygonStipple: a checker/diagonal pattern on a smooth triangle and a
 * quad (window-aligned: the pattern does not move with the viewport), the
 * pattern unpacked with GL_UNPACK_LSB_FIRST and with a row length and skip
 * pixels; disabling the stipple restores solid fill. */
#include "harness.h"

void scene(void)
{
    GLubyte pattern[128];
    for (int r = 0; r < 32; r++)
        for (int b = 0; b < 4; b++)
            pattern[r * 4 + b] = (GLubyte)(((r / 4 + b) & 1) ? 0xf0 : 0x0f) ^ (GLubyte)(1u << (r & 7));
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glPolygonStipple(pattern);
    glEnable(GL_POLYGON_STIPPLE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(3.3f, 66.1f);
    glColor3f(0, 1, 0); glVertex2f(61.7f, 70.4f);
    glColor3f(0, 0, 1); glVertex2f(30.2f, 125.6f);
    glEnd();
    glViewport(5, 3, 128, 128);
    glColor3f(1, 1, 0);
    glRectf(64, 64, 124, 124);
    glViewport(0, 0, 128, 128);
    /* LSB first */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(pattern);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glColor3f(0, 1, 1);
    glRectf(4, 4, 60, 60);
    /* row length 48 pixels (6 bytes a row) and skip 8 pixels */
    GLubyte wide[6 * 32];
    for (int i = 0; i < 6 * 32; i++) wide[i] = (GLubyte)(i * 29 + 7);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 48);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPolygonStipple(wide);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glColor3f(1, 0, 1);
    glRectf(68, 4, 124, 60);
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(0.5f, 0.5f, 0.5f);
    glRectf(60, 2, 68, 126);
}
