/* glReadPixels(GL_RGB, GL_UNSIGNED_BYTE) of an odd-width block with
 * GL_PACK_ALIGNMENT 1, 2, 4 and 8, GL_PACK_ROW_LENGTH and
 * GL_PACK_SKIP_PIXELS/ROWS: every byte written is checked, padding bytes
 * must keep their sentinel. The picture shows the four source colours; each
 * check that fails is also listed on stderr. */
#include "harness.h"
#include <string.h>

#define SENTINEL 0xAB

/* Colour of window pixel (x, y): quadrants of the 8x8 block at the origin. */
static void expected_rgb(int x, int y, GLubyte rgb[3])
{
    static const GLubyte q[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}};
    int i = (x >= 4) + 2 * (y >= 4);
    memcpy(rgb, q[i], 3);
}

static void read_and_check(int width, int height, int alignment, int row_length, int skip_pixels,
                           int skip_rows)
{
    GLubyte buffer[1024];
    int row_pixels = row_length ? row_length : width;
    int row_bytes = row_pixels * 3;
    int stride = (row_bytes + alignment - 1) / alignment * alignment;

    memset(buffer, SENTINEL, sizeof buffer);
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    glPixelStorei(GL_PACK_ROW_LENGTH, row_length);
    glPixelStorei(GL_PACK_SKIP_PIXELS, skip_pixels);
    glPixelStorei(GL_PACK_SKIP_ROWS, skip_rows);
    glReadPixels(1, 2, width, height, GL_RGB, GL_UNSIGNED_BYTE, buffer);

    for (int i = 0; i < (int)sizeof buffer; i++) {
        int row = i / stride - skip_rows;
        int column_byte = i % stride - skip_pixels * 3;
        int inside = row >= 0 && row < height && column_byte >= 0 && column_byte < width * 3;
        GLubyte want;
        if (inside) {
            GLubyte rgb[3];
            expected_rgb(1 + column_byte / 3, 2 + row, rgb);
            want = rgb[column_byte % 3];
        } else {
            want = SENTINEL;
        }
        CHECK(buffer[i] == want, "alignment %d row length %d skip %d,%d: byte %d is %d, expected %d",
              alignment, row_length, skip_pixels, skip_rows, i, buffer[i], want);
        if (buffer[i] != want)
            return; /* one report per configuration is enough */
    }
}

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glColor3ub(255, 0, 0);   glRecti(0, 0, 4, 4);
    glColor3ub(0, 255, 0);   glRecti(4, 0, 8, 4);
    glColor3ub(0, 0, 255);   glRecti(0, 4, 4, 8);
    glColor3ub(255, 255, 0); glRecti(4, 4, 8, 8);

    read_and_check(5, 4, 1, 0, 0, 0);
    read_and_check(5, 4, 2, 0, 0, 0);
    read_and_check(5, 4, 4, 0, 0, 0);
    read_and_check(5, 4, 8, 0, 0, 0);
    read_and_check(3, 5, 4, 7, 0, 0);
    read_and_check(5, 3, 4, 9, 2, 1);
    read_and_check(7, 6, 8, 0, 1, 2);

    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);

    /* enlarge the 8x8 block so the picture shows it */
    static GLubyte block[8][8][4];
    glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, block);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            glColor4ubv(block[y][x]);
            glRecti(32 + x * 8, 32 + y * 8, 40 + x * 8, 40 + y * 8);
        }
}
