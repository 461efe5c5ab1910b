/* glDrawPixels of the same 10x7 pattern in every colour format with every
 * plain type (7 types x 10 formats) and every packed type with each format
 * it allows (4 RGB + 8 x RGBA/BGRA): 90 cells. Signed types carry some
 * negative values, floats some values outside [0, 1] (clamped). Alpha is in
 * the picture too. Then SWAP_BYTES for shorts and ints, and row length /
 * skip pixels / skip rows / alignment 8 on unpack.
 * fixedgl-test: tolerance=1 */
#include "common.h"

TEST_SIZE(240, 96);

static unsigned char image[16 * 16 * 16];

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    int cell = 0;
    for (int f = 0; f < 10; f++)
        for (int t = 0; t < 7; t++, cell++) {
            encode_image(image, 10, 7, color_formats[f], plain_types[t], f, t);
            glRasterPos2i(2 + (cell % 20) * 12, 2 + (cell / 20) * 9);
            glDrawPixels(10, 7, color_formats[f], plain_types[t], image);
        }
    for (int k = 0; k < 12; k++) {
        for (int fi = 0; fi < (packed_types[k].n == 3 ? 1 : 2); fi++, cell++) {
            GLenum format = packed_types[k].n == 3 ? GL_RGB : fi ? GL_BGRA : GL_RGBA;
            encode_image(image, 10, 7, format, packed_types[k].type, k, fi);
            glRasterPos2i(2 + (cell % 20) * 12, 2 + (cell / 20) * 9);
            glDrawPixels(10, 7, format, packed_types[k].type, image);
        }
    }
    CHECK(cell == 90, "cells %d", cell);
    CHECK(glGetError() == GL_NO_ERROR, "error after the format cells");

    /* Swapped bytes. */
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    static const GLenum swapped[3] = {GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_SHORT_5_6_5};
    for (int i = 0; i < 3; i++) {
        GLenum format = i == 2 ? GL_RGB : GL_RGBA;
        int n = encode_image(image, 10, 7, format, swapped[i], 3, i);
        int size = type_size(swapped[i]);
        for (int b = 0; b < n; b += size)
            for (int j = 0; j < size / 2; j++) {
                unsigned char tmp = image[b + j];
                image[b + j] = image[b + size - 1 - j];
                image[b + size - 1 - j] = tmp;
            }
        glRasterPos2i(2 + i * 12, 60);
        glDrawPixels(10, 7, format, swapped[i], image);
    }
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);

    /* A 6x5 window into a 13x9 RGB ubyte sheet, alignment 8. */
    static unsigned char sheet[9][48];
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 13; x++)
            for (int c = 0; c < 3; c++)
                sheet[y][x * 3 + c] = (unsigned char)lrint(pattern(x, y, c) * 255.0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 13);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glRasterPos2i(50, 60);
    glDrawPixels(6, 5, GL_RGB, GL_UNSIGNED_BYTE, sheet);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    CHECK(glGetError() == GL_NO_ERROR, "error at the end");
}
