/* Helpers shared by the pixel-rectangle c-tests: a reference pattern of
 * RGBA values and its encoding in every client type. */
#ifndef PIXELS_COMMON_H
#define PIXELS_COMMON_H
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos (GL 1.4) is declared in glext.h */
#include "harness.h"
#include <GL/glext.h>
#include <math.h>
#include <string.h>
#ifdef PRINT_WORDS
#include <stdio.h>
#endif

/* The reference colour of image pixel (x, y), channel c, in [0, 1]. */
static double pattern(int x, int y, int c)
{
    static const int mul[4][2] = {{29, 7}, {13, 31}, {50, 50}, {5, 3}};
    static const int add[4] = {10, 40, 0, 200};
    return ((add[c] + x * mul[c][0] + y * mul[c][1]) % 256) / 255.0;
}

/* Writes v (a component in [0, 1], or beyond for floats) as one element of
 * `type` at p, so that the spec's unpack conversion gives back about v. */
static void put_component(void *p, GLenum type, double v)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: *(GLubyte *)p = (GLubyte)lrint(v * 255.0); break;
    case GL_BYTE: *(GLbyte *)p = (GLbyte)lrint((v * 255.0 - 1.0) / 2.0); break;
    case GL_UNSIGNED_SHORT: *(GLushort *)p = (GLushort)lrint(v * 65535.0); break;
    case GL_SHORT: *(GLshort *)p = (GLshort)lrint((v * 65535.0 - 1.0) / 2.0); break;
    case GL_UNSIGNED_INT: *(GLuint *)p = (GLuint)llrint(v * 4294967295.0); break;
    case GL_INT: *(GLint *)p = (GLint)llrint((v * 4294967295.0 - 1.0) / 2.0); break;
    case GL_FLOAT: *(GLfloat *)p = (GLfloat)v; break;
    }
}

static int type_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    default: return 4;
    }
}

static const GLenum plain_types[7] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                      GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
static const GLenum color_formats[10] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN,
                                         GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA};

/* Packed types: GL enum, component bit sizes in component order, reversed. */
struct packed { GLenum type; int n; int bits[4]; int rev; int total; };
static const struct packed packed_types[12] = {
    {GL_UNSIGNED_BYTE_3_3_2, 3, {3, 3, 2, 0}, 0, 8},
    {GL_UNSIGNED_BYTE_2_3_3_REV, 3, {3, 3, 2, 0}, 1, 8},
    {GL_UNSIGNED_SHORT_5_6_5, 3, {5, 6, 5, 0}, 0, 16},
    {GL_UNSIGNED_SHORT_5_6_5_REV, 3, {5, 6, 5, 0}, 1, 16},
    {GL_UNSIGNED_SHORT_4_4_4_4, 4, {4, 4, 4, 4}, 0, 16},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, 4, {4, 4, 4, 4}, 1, 16},
    {GL_UNSIGNED_SHORT_5_5_5_1, 4, {5, 5, 5, 1}, 0, 16},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, 4, {5, 5, 5, 1}, 1, 16},
    {GL_UNSIGNED_INT_8_8_8_8, 4, {8, 8, 8, 8}, 0, 32},
    {GL_UNSIGNED_INT_8_8_8_8_REV, 4, {8, 8, 8, 8}, 1, 32},
    {GL_UNSIGNED_INT_10_10_10_2, 4, {10, 10, 10, 2}, 0, 32},
    {GL_UNSIGNED_INT_2_10_10_10_REV, 4, {10, 10, 10, 2}, 1, 32},
};

/* The client components of `format`: indices into RGBA (4 = luminance). */
static int format_channels(GLenum format, int ch[4])
{
    switch (format) {
    case GL_RGBA: ch[0] = 0; ch[1] = 1; ch[2] = 2; ch[3] = 3; return 4;
    case GL_RGB: ch[0] = 0; ch[1] = 1; ch[2] = 2; return 3;
    case GL_BGRA: ch[0] = 2; ch[1] = 1; ch[2] = 0; ch[3] = 3; return 4;
    case GL_BGR: ch[0] = 2; ch[1] = 1; ch[2] = 0; return 3;
    case GL_RED: ch[0] = 0; return 1;
    case GL_GREEN: ch[0] = 1; return 1;
    case GL_BLUE: ch[0] = 2; return 1;
    case GL_ALPHA: ch[0] = 3; return 1;
    case GL_LUMINANCE: ch[0] = 0; return 1;
    case GL_LUMINANCE_ALPHA: ch[0] = 0; ch[1] = 3; return 2;
    }
    return 0;
}

/* Fills `out` with a w x h image of the pattern in (format, type), rows
 * tightly packed (use UNPACK_ALIGNMENT 1). Returns the bytes written. */
static int __attribute__((unused)) encode_image(void *out, int w, int h, GLenum format, GLenum type, int ox, int oy)
{
    int ch[4], n = format_channels(format, ch);
    unsigned char *p = out;
    for (int k = 0; k < 12; k++) {
        const struct packed *pk = &packed_types[k];
        if (pk->type != type)
            continue;
        int size = pk->total / 8;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                unsigned v = 0, shift = 0;
                for (int c = 0; c < pk->n; c++) {
                    unsigned max = (1u << pk->bits[c]) - 1;
                    unsigned q = (unsigned)lrint(pattern(x + ox, y + oy, ch[c]) * max);
                    int pos;
                    if (pk->rev) {
                        pos = shift;
                    } else {
                        int before = 0;
                        for (int j = 0; j <= c; j++) before += pk->bits[j];
                        pos = pk->total - before;
                    }
                    shift += pk->bits[c];
                    v |= q << pos;
                }
                if (size == 1) *p = (unsigned char)v;
                else if (size == 2) { GLushort s = (GLushort)v; memcpy(p, &s, 2); }
                else memcpy(p, &v, 4);
                p += size;
            }
        return (int)(p - (unsigned char *)out);
    }
    int size = type_size(type);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int c = 0; c < n; c++) {
                double v = pattern(x + ox, y + oy, ch[c]);
                /* Out-of-range floats and negative signed values test the clamp. */
                if (type == GL_FLOAT && (x + y) % 5 == 0) v = v * 1.6 - 0.3;
                if ((type == GL_BYTE || type == GL_SHORT || type == GL_INT) && (x * 3 + y) % 7 == 0) v = -v;
                put_component(p, type, v);
                p += size;
            }
    return (int)(p - (unsigned char *)out);
}

/* FNV-1a of n bytes. */
static unsigned __attribute__((unused)) fnv(const void *data, int n)
{
    const unsigned char *p = data;
    unsigned h = 2166136261u;
    for (int i = 0; i < n; i++) h = (h ^ p[i]) * 16777619u;
    return h;
}

/* Shows a 32-bit value as one pixel's RGBA bytes at window (x, y). */
static void __attribute__((unused)) show_word(int x, int y, unsigned v)
{
#ifdef PRINT_WORDS
    fprintf(stderr, "word %d,%d %08x\n", x, y, v);
#endif
    GLubyte px[4] = {(GLubyte)v, (GLubyte)(v >> 8), (GLubyte)(v >> 16), (GLubyte)(v >> 24)};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glWindowPos2i(x, y);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
}
#endif
