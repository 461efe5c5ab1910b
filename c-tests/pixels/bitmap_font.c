/* glBitmap as bitmap fonts use it: a string of our own 8x10 and 6x9 glyphs
 * drawn at integer and fractional raster positions, with origins and
 * advances, UNPACK_ALIGNMENT 1 (rows of 1 byte for the 6-wide font packed
 * tightly, 2 bytes for a 10-wide font) and 4, LSB_FIRST, UNPACK_ROW_LENGTH
 * and SKIP_PIXELS/ROWS, the raster colour latched at glRasterPos (not at
 * glBitmap), an invalid raster position suppressing drawing and moving, and
 * glBitmap(0, 0, ...) with a null pointer as a pure move. */
#include "harness.h"
#include <string.h>

TEST_SIZE(160, 128);

/* 8 wide x 10 high, bottom row first (as glBitmap reads them). */
static const GLubyte glyph8[5][10] = {
    {0x00, 0xC3, 0xC3, 0xC3, 0xFF, 0xFF, 0xC3, 0xC3, 0x66, 0x3C}, /* A */
    {0x00, 0xFE, 0xC3, 0xC3, 0xFE, 0xFE, 0xC3, 0xC3, 0xC3, 0xFE}, /* B */
    {0x00, 0x3E, 0x63, 0xC0, 0xC0, 0xC0, 0xC0, 0xC0, 0x63, 0x3E}, /* C */
    {0x00, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x78, 0x18}, /* 1 */
    {0x00, 0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81, 0x00}, /* X */
};

/* 10 wide x 7 high in 2 bytes a row (alignment 1 keeps rows at 2 bytes). */
static const GLubyte wide10[7][2] = {
    {0xFF, 0xC0}, {0x80, 0x40}, {0xBF, 0x40}, {0xA1, 0x40}, {0xBF, 0x40}, {0x80, 0x40}, {0xFF, 0xC0},
};

/* 6 wide x 9 high, one byte a row, high bits used. */
static const GLubyte glyph6[3][9] = {
    {0x78, 0x84, 0x84, 0xFC, 0x84, 0x84, 0x48, 0x30, 0x00},
    {0xFC, 0x80, 0x40, 0x20, 0x10, 0x08, 0x84, 0x78, 0x00},
    {0x20, 0x20, 0x20, 0xFC, 0x20, 0x20, 0x20, 0x00, 0x00},
};

static void string8(const char *s)
{
    for (; *s; s++) {
        int g = *s == 'A' ? 0 : *s == 'B' ? 1 : *s == 'C' ? 2 : *s == '1' ? 3 : 4;
        glBitmap(8, 10, 0.0f, 0.0f, 9.0f, 0.0f, glyph8[g]);
    }
}

void scene(void)
{
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    /* Alignment 4 with 1-byte rows is still 1-byte rows... no: rows are
     * padded to 4 bytes, so use a padded copy. */
    static GLubyte padded[10][4];
    for (int r = 0; r < 10; r++) {
        memset(padded[r], 0, 4);
        padded[r][0] = glyph8[0][r];
    }
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(4, 110);
    glBitmap(8, 10, 0.0f, 0.0f, 10.0f, 0.0f, &padded[0][0]);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColor3f(1.0f, 0.8f, 0.2f);
    glRasterPos2i(20, 110);
    string8("ABC1XCBA");

    /* Fractional positions and origins: floor(x - xorig) decides. */
    glColor3f(0.3f, 1.0f, 0.3f);
    glRasterPos2f(4.3f, 95.7f);
    string8("AB");
    glRasterPos2f(30.5f, 95.5f);
    glBitmap(8, 10, 0.5f, 0.5f, 9.5f, 0.25f, glyph8[2]);
    glBitmap(8, 10, 0.5f, 0.5f, 9.5f, 0.25f, glyph8[3]);
    glBitmap(8, 10, -1.25f, 2.75f, 9.5f, 0.25f, glyph8[4]);
    glBitmap(8, 10, 3.0f, -2.0f, 9.5f, 0.25f, glyph8[0]);

    /* The raster colour is latched by glRasterPos: this string is green, not red. */
    glColor3f(0.2f, 1.0f, 1.0f);
    glRasterPos2i(80, 95);
    glColor3f(1.0f, 0.0f, 0.0f);
    string8("CAB");

    /* 10-wide glyph, 2-byte rows. */
    glColor3f(1.0f, 0.5f, 1.0f);
    glRasterPos2i(4, 78);
    for (int i = 0; i < 5; i++)
        glBitmap(10, 7, 0.0f, 0.0f, 12.0f, 1.0f, &wide10[0][0]);

    /* 6-wide font, tight rows, moves with fractions. */
    glColor3f(0.9f, 0.9f, 0.5f);
    glRasterPos2f(70.25f, 78.0f);
    for (int i = 0; i < 9; i++)
        glBitmap(6, 9, 0.0f, 0.0f, 7.4f, 0.0f, glyph6[i % 3]);

    /* LSB first: the bit order of each byte reverses. */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glColor3f(0.5f, 0.7f, 1.0f);
    glRasterPos2i(4, 60);
    string8("ABC1X");
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);

    /* Row length, skip pixels and rows: a 5x5 window into a 16x12 bit sheet. */
    static GLubyte sheet[12][2];
    for (int r = 0; r < 12; r++) {
        sheet[r][0] = (GLubyte)(0xA5 ^ (r * 17));
        sheet[r][1] = (GLubyte)(0x3C + r * 29);
    }
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(60, 60);
    for (int i = 0; i < 4; i++)
        glBitmap(9, 7, 0.0f, 0.0f, 11.0f, 0.0f, &sheet[0][0]);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);

    /* Null bitmap = move only; then draw. */
    glColor3f(1.0f, 0.4f, 0.4f);
    glRasterPos2i(4, 40);
    glBitmap(0, 0, 0.0f, 0.0f, 23.0f, 2.0f, NULL);
    string8("X1");

    /* An invalid raster position draws nothing and does not move. */
    glRasterPos2i(500, 40);
    string8("AAAA");
    GLint valid;
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(valid == 0, "raster position at x=500 should be invalid, got %d", valid);

    /* Scissored and depth-tested bitmaps. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 10, 30, 8);
    glColor3f(1.0f, 1.0f, 0.0f);
    glRasterPos2i(4, 8);
    string8("ABCBA");
    glDisable(GL_SCISSOR_TEST);

    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.0f, 0.0f, 1.0f);
    glRecti(100, 0, 160, 30);           /* z = 0 (window 0.5) */
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos3f(90.0f, 5.0f, 0.5f);   /* behind the quad: hidden where it overlaps */
    string8("ABC1X");
    glRasterPos3f(90.0f, 18.0f, -0.5f); /* in front */
    string8("ABC1X");
    glDisable(GL_DEPTH_TEST);

    GLfloat pos[4];
    glRasterPos2f(12.5f, 20.25f);
    glBitmap(0, 0, 0.0f, 0.0f, 3.5f, -1.0f, NULL);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
    CHECK(pos[0] == 16.0f && pos[1] == 19.25f, "raster position after move: %g %g", pos[0], pos[1]);
}
