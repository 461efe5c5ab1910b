/* Pixel rectangles and bitmaps through the per-fragment operations like any
 * other fragments: blending, the alpha test, the stencil test (with a
 * stencil pattern drawn by glDrawPixels), the stencil write mask on
 * stencil images, and the scissor. Fog is left out: Mesa 22.3 fogs pixel
 * rectangles and bitmaps with fog coordinate 0 (linear fog -10..10 gives
 * 0.5 at raster distances 2, 6 and 10); the spec, and fixedgl, use the
 * raster distance.
 * fixedgl-test: tolerance=1 */
#include "common.h"

static GLubyte img[12][16][4];
static const GLubyte square[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};

void scene(void)
{
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 16; x++) {
            img[y][x][0] = (GLubyte)(x * 16);
            img[y][x][1] = (GLubyte)(255 - y * 20);
            img[y][x][2] = 128;
            img[y][x][3] = (GLubyte)(x * 16 + y * 4);
        }
    glClearColor(0.2f, 0.2f, 0.5f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Blending. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glWindowPos2i(2, 2);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(2, 2);
    glWindowPos2i(20, 2);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1, 1);
    glColor4f(1, 1, 0, 0.5f);
    glWindowPos2i(60, 2);
    glBitmap(8, 8, 0, 0, 10, 0, square);
    glBitmap(8, 8, 0, 0, 10, 0, square);
    glDisable(GL_BLEND);

    /* Alpha test. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glWindowPos2i(2, 30);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_ALPHA_TEST);

    /* Stencil: a checker drawn into the stencil buffer, then an image and
     * bitmaps drawn only where stencil == 1. */
    static GLubyte st[24][40];
    for (int y = 0; y < 24; y++)
        for (int x = 0; x < 40; x++) st[y][x] = (GLubyte)(((x / 5) + (y / 4)) % 2);
    glWindowPos2i(30, 30);
    glDrawPixels(40, 24, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glPixelZoom(2.4f, 2); /* no pixel centre on an image-pixel boundary */
    glWindowPos2i(30, 30);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1, 1);
    glColor3f(1, 0.3f, 0.3f);
    glWindowPos2i(72, 30);
    glBitmap(8, 8, 0, 0, 0, 0, square);
    glDisable(GL_STENCIL_TEST);
    /* The stencil write mask applies to stencil images. */
    glStencilMask(0x0F);
    static GLubyte ff[4][4];
    memset(ff, 0xFF, sizeof ff);
    glWindowPos2i(100, 30);
    glDrawPixels(4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, ff);
    glStencilMask(0xFF);
    GLubyte got;
    glReadPixels(101, 31, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &got);
    CHECK(got == 0x0F, "stencil write mask: %d", got);

    /* Scissor. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(6, 60, 10, 6);
    glWindowPos2i(2, 58);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_SCISSOR_TEST);

    CHECK(glGetError() == GL_NO_ERROR, "error pending");
}
