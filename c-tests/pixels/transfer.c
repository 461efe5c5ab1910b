/* Pixel transfer: RGBA scale and bias and MAP_COLOR on glDrawPixels,
 * colour indices (ubyte, ushort, GL_BITMAP) through the I_TO_* maps, depth
 * images through the depth test, stencil indices with INDEX_SHIFT /
 * INDEX_OFFSET and MAP_STENCIL on glReadPixels (read back and shown), the
 * map and transfer queries, and errors.
 * Left out because Mesa 22.3 departs from the spec there (fixedgl follows
 * the spec; tests/pixel_formats.rs checks it):
 * - glDrawPixels of COLOR_INDEX and STENCIL_INDEX ignores INDEX_SHIFT,
 *   INDEX_OFFSET and MAP_STENCIL (index 5 with shift 1, offset 3 is looked
 *   up as 5, not 13);
 * - MAP_COLOR only applies the R and G maps faithfully: B and A come out
 *   near their unmapped values (223 → 221, alpha 252 with an A map of all
 *   1.0), so the MAP_COLOR cells are drawn with glColorMask(R, G only);
 * - DEPTH_SCALE / DEPTH_BIAS are ignored on glDrawPixels of depth;
 * - UNPACK_LSB_FIRST is ignored for COLOR_INDEX / GL_BITMAP images (it is
 *   honoured by glBitmap, see bitmap_font).
 * fixedgl-test: tolerance=1 */
#include "common.h"

static GLubyte img[8][16][4];

static void draw_at(int x, int y)
{
    glWindowPos2i(x, y);
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
}

void scene(void)
{
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 16; x++) {
            img[y][x][0] = (GLubyte)(x * 17);
            img[y][x][1] = (GLubyte)(y * 36);
            img[y][x][2] = (GLubyte)(255 - x * 16);
            img[y][x][3] = 255;
        }
    glClearColor(0, 0, 0, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    draw_at(2, 2);

    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_SCALE, 1.5f);
    glPixelTransferf(GL_BLUE_BIAS, -0.3f);
    glPixelTransferf(GL_RED_BIAS, 0.2f);
    draw_at(20, 2);
    GLfloat f;
    glGetFloatv(GL_GREEN_SCALE, &f);
    CHECK(f == 1.5f, "green scale %g", f);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_SCALE, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0);
    glPixelTransferf(GL_RED_BIAS, 0);

    /* MAP_COLOR: inverting R, posterising G to 4 levels, B squared, A 1. */
    GLfloat rmap[256], gmap[4] = {0, 0.33f, 0.66f, 1}, bmap[256], amap[256];
    for (int i = 0; i < 256; i++) rmap[i] = 1.0f - i / 255.0f;
    for (int i = 0; i < 256; i++) {
        bmap[i] = (i / 255.0f) * (i / 255.0f);
        amap[i] = 1.0f - 0.5f * (i & 1);
    }
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, rmap);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, gmap);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, bmap);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 256, amap);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glColorMask(1, 1, 0, 0);
    draw_at(38, 2);
    glPixelTransferf(GL_RED_SCALE, 0.5f); /* scale before the lookup */
    draw_at(56, 2);
    glColorMask(1, 1, 1, 1);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    GLint size;
    glGetIntegerv(GL_PIXEL_MAP_B_TO_B_SIZE, &size);
    CHECK(size == 256, "B_TO_B size %d", size);
    GLfloat back[4];
    glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, back);
    CHECK(back[1] == 0.33f && back[3] == 1, "G_TO_G %g %g", back[1], back[3]);

    /* Colour indices: 16-entry ramps, shift and offset. */
    GLfloat ir[16], ig[16], ib[16], ia[16];
    for (int i = 0; i < 16; i++) {
        ir[i] = i / 15.0f;
        ig[i] = (i % 4) / 3.0f;
        ib[i] = 1 - i / 15.0f;
        ia[i] = 1;
    }
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, ir);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 16, ig);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 16, ib);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 16, ia);
    static GLubyte idx[8][16];
    static GLushort idx16[8][16];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 16; x++) {
            idx[y][x] = (GLubyte)(x + y * 3);
            idx16[y][x] = (GLushort)(x * 7 + y);
        }
    glWindowPos2i(2, 14);
    glDrawPixels(16, 8, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
    glWindowPos2i(20, 14);
    glDrawPixels(16, 8, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, idx16);
    static const GLubyte bits[8][2] = {{0xF0, 0x0F}, {0xCC, 0x33}, {0xAA, 0x55}, {0xFF, 0x00},
                                       {0x81, 0x42}, {0x24, 0x18}, {0x00, 0xFF}, {0x3C, 0xC3}};
    glWindowPos2i(38, 14);
    glDrawPixels(16, 8, GL_COLOR_INDEX, GL_BITMAP, bits);

    /* Depth with scale and bias through the depth test: a ramp of depths
     * over a quad at window depth 0.5; only the nearer half shows. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.4f, 0.4f, 0.4f);
    glRecti(2, 30, 60, 50);
    static GLfloat depth[16][56];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 56; x++) depth[y][x] = x / 55.0f;
    glColor3f(1, 0.8f, 0.1f);
    glRasterPos2i(3, 32);
    glDrawPixels(56, 8, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glColor3f(0.1f, 1, 0.5f);
    glRasterPos2i(3, 41);
    glDepthFunc(GL_GREATER);
    glDrawPixels(56, 8, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);

    /* Stencil with shift, offset and MAP_STENCIL, read back and shown. */
    static GLubyte st[8][16], out[8][16];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 16; x++) st[y][x] = (GLubyte)(x * 16 + y);
    GLuint smap[256];
    for (int i = 0; i < 256; i++) smap[i] = (GLuint)((i * 37) & 255);
    glWindowPos2i(70, 2);
    glDrawPixels(16, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 256, smap);
    for (int i = 0; i < 3; i++) {
        glPixelTransferi(GL_INDEX_SHIFT, i == 1 ? -1 : 0);
        glPixelTransferi(GL_INDEX_OFFSET, i == 1 ? 40 : 0);
        glPixelTransferi(GL_MAP_STENCIL, i == 2);
        glReadPixels(70, 2, 16, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
        glWindowPos2i(70 + i * 18, 14);
        glDrawPixels(16, 8, GL_LUMINANCE, GL_UNSIGNED_BYTE, out);
    }
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    CHECK(out[1][2] == smap[st[1][2]], "mapped stencil %d vs %d", out[1][2], smap[st[1][2]]);

    /* Errors: nothing drawn. */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, ir);
    CHECK(glGetError() == GL_INVALID_VALUE, "non-power-of-two I_TO_R");
    glPixelTransferf(0x1234, 1);
    CHECK(glGetError() == GL_INVALID_ENUM, "bad transfer pname");
    glWindowPos2i(90, 40);
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img);
    CHECK(glGetError() == GL_INVALID_OPERATION, "RGBA with 5_6_5");
    glDrawPixels(16, 8, GL_LUMINANCE, GL_BITMAP, img);
    CHECK(glGetError() == GL_INVALID_ENUM, "LUMINANCE with BITMAP");
    glDrawPixels(-16, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    CHECK(glGetError() == GL_INVALID_VALUE, "negative width");
    glCopyPixels(0, 0, 4, 4, 0x1234);
    CHECK(glGetError() == GL_INVALID_ENUM, "bad copy type");
    glReadPixels(0, 0, 4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, out);
    CHECK(glGetError() == GL_INVALID_OPERATION, "colour index read in RGBA");
    glBegin(GL_POINTS);
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION, "draw pixels inside begin/end");
}
