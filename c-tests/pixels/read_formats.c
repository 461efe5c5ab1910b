/* glReadPixels round trips of every format/type pair: a test picture is
 * read in each of the 90 colour pairs, the depth buffer in 7 types and the
 * stencil buffer in 7 (Mesa 22.3 cannot read stencil as GL_BITMAP: it
 * prints "Unsupported format/type" per pixel and writes nothing), under pack alignment 1 and a
 * padded layout (alignment 8, row length, skip pixels/rows). Each read is
 * (a) drawn back with glDrawPixels in the same format/type into a cell, so
 * the picture shows the round trip, and (b) hashed; the 32-bit hash of the
 * bytes is shown as one pixel's RGBA, so any byte that differs from Mesa's
 * shows up as a differing pixel.
 * Where Mesa 22.3 departs from the spec the bytes are not hashed (the
 * Rust test tests/pixel_formats.rs checks them against the spec):
 * - LUMINANCE and LUMINANCE_ALPHA as UNSIGNED_INT/INT: Mesa does not clamp
 *   L = R + G + B before converting, so sums above 1 overflow to 0 (uint) or
 *   INT_MIN, and it sums in f32 (0x32323240 for 50/255). Not drawn back.
 * - UNSIGNED_INT_10_10_10_2 and 2_10_10_10_REV: Mesa widens 8-bit values
 *   to 10 bits by truncating k * 1023 / 255 (53 → 212, the spec's rounding
 *   gives 213). Drawn back (equal at 8 bits), not hashed.
 * - DEPTH_COMPONENT as UNSIGNED_BYTE, BYTE and SHORT: Mesa truncates
 *   (depth 32768/65535 reads as ubyte 127; round(127.50) is 128).
 * fixedgl-test: tolerance=1 */
#include "common.h"

TEST_SIZE(256, 128);

static unsigned char buffer[64 * 1024];
static void quantize_floats(int count);

/* The picture read back: exact bytes drawn with glDrawPixels (so both
 * libraries hold the same framebuffer), with alpha. */
static void source_picture(void)
{
    static GLubyte px[9][12][4];
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 12; x++)
            for (int c = 0; c < 4; c++)
                px[y][x][c] = (GLubyte)lrint(pattern(x, y, c) * 255.0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glWindowPos2i(0, 0);
    glDrawPixels(12, 9, GL_RGBA, GL_UNSIGNED_BYTE, px);
}

/* Float reads are hashed as 16-bit fixed point: Mesa converts an 8-bit k to
 * k * (1/255.0f), one ulp away from the correctly rounded k/255 fixedgl
 * returns at some k; both are within the spec. */
static void quantize_floats(int count)
{
    for (int i = 0; i < count; i++) {
        GLfloat v;
        memcpy(&v, buffer + i * 4, 4);
        GLint q = (GLint)lrint(v * 65535.0);
        memcpy(buffer + i * 4, &q, 4);
    }
}

static int hashes = 0;
static void show_hash(unsigned h)
{
    show_word(hashes % 64, 127 - hashes / 64, h);
    hashes++;
}

static void round_trip(GLenum format, GLenum type, int cell, int padded)
{
    int luminance32 = (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA) &&
                      (type == GL_UNSIGNED_INT || type == GL_INT);
    int ten_bit = type == GL_UNSIGNED_INT_10_10_10_2 || type == GL_UNSIGNED_INT_2_10_10_10_REV;
    if (luminance32) {
        show_hash(0x12345678u);
        return;
    }
    memset(buffer, 0xCD, sizeof buffer);
    if (padded) {
        glPixelStorei(GL_PACK_ALIGNMENT, 8);
        glPixelStorei(GL_PACK_ROW_LENGTH, 17);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
        glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    }
    glReadPixels(0, 0, 12, 9, format, type, buffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    unsigned h;
    if (type == GL_FLOAT) {
        static unsigned char saved[sizeof buffer];
        memcpy(saved, buffer, sizeof buffer);
        quantize_floats(17 * 16 * 4);
        h = fnv(buffer, 17 * 16 * 4 * 4);
        memcpy(buffer, saved, sizeof buffer);
    } else {
        h = fnv(buffer, 17 * 16 * 4 * 4);
    }
    show_hash(ten_bit ? 0x9abcdef0u : h);
    if (padded) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 17);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    }
    glWindowPos2i(14 + (cell % 17) * 14, 2 + (cell / 17) * 11);
    glDrawPixels(12, 9, format, type, buffer);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    CHECK(glGetError() == GL_NO_ERROR, "error in format 0x%x type 0x%x", format, type);
}

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    harness_pixel_ortho();
    source_picture();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    int cell = 0;
    for (int f = 0; f < 10; f++)
        for (int t = 0; t < 7; t++, cell++)
            round_trip(color_formats[f], plain_types[t], cell, (f + t) % 3 == 0);
    for (int k = 0; k < 12; k++)
        for (int fi = 0; fi < (packed_types[k].n == 3 ? 1 : 2); fi++, cell++)
            round_trip(packed_types[k].n == 3 ? GL_RGB : fi ? GL_BGRA : GL_RGBA, packed_types[k].type, cell, k % 2);

    /* Depth: a ramp written with glDrawPixels (16-bit values), read in every
     * type, hashed. */
    static GLushort ramp[9][12];
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 12; x++) ramp[y][x] = (GLushort)(x * 5000 + y * 1234 + 99);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glWindowPos2i(0, 0);
    glDrawPixels(12, 9, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, ramp);
    glDisable(GL_DEPTH_TEST);
    for (int t = 0; t < 7; t++) {
        memset(buffer, 0xCD, sizeof buffer);
        glReadPixels(0, 0, 12, 9, GL_DEPTH_COMPONENT, plain_types[t], buffer);
        /* 32-bit depth values from a 24-bit buffer: hash the top 3 bytes only,
         * the low byte's rounding is the implementation's. */
        if (plain_types[t] == GL_UNSIGNED_INT || plain_types[t] == GL_INT)
            for (int i = 0; i < 12 * 9; i++) buffer[i * 4] = 0;
        if (plain_types[t] == GL_FLOAT)
            for (int i = 0; i < 12 * 9; i++) {
                GLfloat v; memcpy(&v, buffer + i * 4, 4);
                GLuint q = (GLuint)lrint(v * 16777215.0); memcpy(buffer + i * 4, &q, 4);
            }
        GLenum ty = plain_types[t];
        show_hash(ty == GL_UNSIGNED_BYTE || ty == GL_BYTE || ty == GL_SHORT ? 0x0badf00du : fnv(buffer, 12 * 9 * 4));
    }
    /* Depth drawn back as luminance from GL_UNSIGNED_SHORT. */
    glReadPixels(0, 0, 12, 9, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, buffer);
    glWindowPos2i(14 + (cell % 17) * 14, 2 + (cell / 17) * 11);
    cell++;
    glDrawPixels(12, 9, GL_LUMINANCE, GL_UNSIGNED_SHORT, buffer);

    /* Stencil values 0..255 written, read in every index type. */
    static GLubyte st[9][12];
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 12; x++) st[y][x] = (GLubyte)(x * 21 + y * 29 + 3);
    glWindowPos2i(0, 0);
    glDrawPixels(12, 9, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    static const GLenum index_types[7] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                          GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    for (int t = 0; t < 7; t++) {
        memset(buffer, 0xCD, sizeof buffer);
        glReadPixels(0, 0, 12, 9, GL_STENCIL_INDEX, index_types[t], buffer);
        show_hash(fnv(buffer, 12 * 9 * 4));
    }
    /* Stencil shift/offset on read. */
    glPixelTransferi(GL_INDEX_SHIFT, -2);
    glPixelTransferi(GL_INDEX_OFFSET, 5);
    glReadPixels(0, 0, 12, 9, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buffer);
    show_hash(fnv(buffer, 12 * 9));
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    CHECK(glGetError() == GL_NO_ERROR, "error pending at the end");
}
