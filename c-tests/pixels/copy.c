/* glCopyPixels: an overlapping copy up-right and one down-left of the same
 * region (the source is read whole before anything is written), with zoom
 * 2, -1 and 0.8 x 1.6, a source partly outside the window, a scaled and
 * biased copy (pixel transfer applies once), a depth copy through the depth
 * test, and a stencil copy shown by reading the stencil back.
 * fixedgl-test: tolerance=1 */
#include "common.h"

TEST_SIZE(160, 128);

void scene(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    harness_pixel_ortho();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2i(2, 2);
    glColor3f(0, 1, 0); glVertex2i(30, 4);
    glColor3f(0, 0, 1); glVertex2i(12, 28);
    glEnd();
    glColor3f(1, 1, 0);
    glRecti(20, 20, 26, 26);

    /* Overlapping: source (2,2)-(30,28) to (10,8). */
    glRasterPos2i(10, 8);
    glCopyPixels(2, 2, 28, 26, GL_COLOR);
    /* And back down-left onto itself. */
    glRasterPos2i(6, 4);
    glCopyPixels(10, 8, 28, 26, GL_COLOR);

    glPixelZoom(2, 2);
    glRasterPos2i(44, 2);
    glCopyPixels(2, 2, 24, 24, GL_COLOR);
    glPixelZoom(-1, 1);
    glRasterPos2i(130, 2);
    glCopyPixels(2, 2, 28, 26, GL_COLOR);
    glPixelZoom(0.8f, 1.6f);
    glRasterPos2i(132, 2);
    glCopyPixels(2, 2, 28, 26, GL_COLOR);
    glPixelZoom(1, 1);

    /* Source hanging off the left and bottom edges. */
    glRasterPos2i(4, 60);
    glCopyPixels(-6, -4, 30, 30, GL_COLOR);

    /* Scale and bias apply once. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferf(GL_BLUE_SCALE, 2.0f);
    glRasterPos2i(40, 60);
    glCopyPixels(2, 2, 28, 26, GL_COLOR);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);

    /* Depth: a ramp of depths copied over a flat quad with GL_LESS, drawn in
     * the raster colour where it passes. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glBegin(GL_QUADS);
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex3f(80, 60, -1); glVertex3f(110, 60, 1); glVertex3f(110, 90, 1); glVertex3f(80, 90, -1);
    glEnd();
    glColor3f(0.3f, 0.3f, 0.8f);
    glBegin(GL_QUADS);
    glVertex3f(115, 60, 0); glVertex3f(145, 60, 0); glVertex3f(145, 90, 0); glVertex3f(115, 90, 0);
    glEnd();
    glDepthFunc(GL_LESS);
    glColor3f(1.0f, 0.6f, 0.2f);
    glRasterPos2i(115, 60);
    glCopyPixels(80, 60, 30, 30, GL_DEPTH);
    glDisable(GL_DEPTH_TEST);

    /* Stencil: write a pattern with glDrawPixels, copy it, read it back. */
    static GLubyte st[16][16];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            st[y][x] = (GLubyte)(((x / 4 + y / 4) % 2) ? 200 : 50 + x * 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(4, 100);
    glDrawPixels(16, 16, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    glRasterPos2i(24, 100);
    glCopyPixels(4, 100, 16, 16, GL_STENCIL);
    static GLubyte back[16][40];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(4, 100, 40, 16, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, back);
    glRasterPos2i(60, 100);
    glDrawPixels(40, 16, GL_LUMINANCE, GL_UNSIGNED_BYTE, back);
    CHECK(back[3][22] == st[3][2], "stencil copy: %d vs %d", back[3][22], st[3][2]);
    CHECK(glGetError() == GL_NO_ERROR, "error pending");
}
