/* A recording stand-in for libGL, for comparing a libGLU with SGI's.
 *
 *     record <path of a libGLU.so> <scenario>
 *
 * The program exports the GL entry points GLU calls (linked with
 * -rdynamic), loads the libGLU named on the command line with dlopen (its
 * GL symbols resolve to these first), runs the scenario's GLU calls and
 * prints every recorded GL call and every result as text: floats as their
 * bit patterns, images as hex (read with the unpack state current at the
 * call, so two GLUs that pass the same pixels through different pixel-store
 * settings print the same). Two runs, one per libGLU, must print the same. */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/gl.h>
#include <GL/glu.h>

/* ---- the recorded GL ---------------------------------------------------- */

static GLint unpack[8] = {4, 0, 0, 0, 0, 0, 0, 0}; /* alignment, row length, skip rows, skip pixels, lsb, swap, skip images, image height */
static GLint pack[8] = {4, 0, 0, 0, 0, 0, 0, 0};
static GLint max_texture_size = 256;
static int quiet_proxies = 1;
static GLint gl_viewport[4] = {0, 0, 100, 100};

static int store_slot(GLenum pname, GLint **state)
{
    static const GLenum unpack_names[8] = {GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS,
        GL_UNPACK_SKIP_PIXELS, GL_UNPACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES, GL_UNPACK_SKIP_IMAGES, GL_UNPACK_IMAGE_HEIGHT};
    static const GLenum pack_names[8] = {GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,
        GL_PACK_SKIP_PIXELS, GL_PACK_LSB_FIRST, GL_PACK_SWAP_BYTES, GL_PACK_SKIP_IMAGES, GL_PACK_IMAGE_HEIGHT};
    for (int i = 0; i < 8; i++) {
        if (pname == unpack_names[i]) { *state = unpack; return i; }
        if (pname == pack_names[i]) { *state = pack; return i; }
    }
    return -1;
}

void glPixelStorei(GLenum pname, GLint value)
{
    GLint *state;
    int i = store_slot(pname, &state);
    if (i >= 0) state[i] = value;
}

void glPixelStoref(GLenum pname, GLfloat value) { glPixelStorei(pname, (GLint)value); }

void glGetIntegerv(GLenum pname, GLint *out)
{
    GLint *state;
    int i = store_slot(pname, &state);
    if (i >= 0) { *out = state[i]; return; }
    if (pname == GL_MAX_TEXTURE_SIZE || pname == GL_MAX_3D_TEXTURE_SIZE) { *out = max_texture_size; return; }
    if (pname == GL_POLYGON_MODE) { printf("glGetIntegerv 0x%x\n", pname); out[0] = GL_FILL; out[1] = GL_LINE; return; }
    if (pname == GL_VIEWPORT) { printf("glGetIntegerv 0x%x\n", pname); memcpy(out, gl_viewport, sizeof gl_viewport); return; }
    printf("glGetIntegerv 0x%x (unknown)\n", pname);
    *out = 0;
}

const GLubyte *glGetString(GLenum name)
{
    if (name == GL_VERSION) return (const GLubyte *)"1.4";
    if (name == GL_EXTENSIONS) return (const GLubyte *)"";
    return (const GLubyte *)"recorder";
}

GLenum glGetError(void) { return GL_NO_ERROR; }

/* Proxy answers: supported when every side is within the maximum. */
static GLint proxy_size[3];

void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint *out)
{
    (void)target; (void)level;
    *out = pname == GL_TEXTURE_WIDTH ? proxy_size[0] : pname == GL_TEXTURE_HEIGHT ? proxy_size[1]
         : pname == GL_TEXTURE_DEPTH ? proxy_size[2] : 0;
}

static int components(GLenum format)
{
    switch (format) {
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
    }
}

static int packed_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV: return 4;
    default: return 0;
    }
}

static int element_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    default: return 4;
    }
}

/* Bytes of one pixel group. */
static int group_bytes(GLenum format, GLenum type)
{
    int p = packed_size(type);
    return p ? p : components(format) * element_size(type);
}

/* Prints an image as stored by the given (un)pack state: only the bytes of
 * its pixels, rows and images in order. */
static void print_image(const GLint *st, int w, int h, int d, GLenum format, GLenum type, const void *pixels)
{
    if (!pixels) { printf("  (null)\n"); return; }
    int group = group_bytes(format, type);
    int elem = packed_size(type) ? packed_size(type) : element_size(type);
    int per_row = st[1] > 0 ? st[1] : w;
    int rowsize = per_row * group;
    if (elem < st[0] || 1) {
        int pad = rowsize % st[0];
        if (pad) rowsize += st[0] - pad;
    }
    int rows_per_image = st[7] > 0 ? st[7] : h;
    const unsigned char *base = (const unsigned char *)pixels + st[2] * rowsize + st[3] * group
                              + (size_t)st[6] * rows_per_image * rowsize;
    for (int z = 0; z < d; z++)
        for (int y = 0; y < h; y++) {
            const unsigned char *row = base + ((size_t)z * rows_per_image + y) * rowsize;
            printf("  ");
            for (int i = 0; i < w * group; i++) printf("%02x", row[i]);
            printf("\n");
        }
}

static int is_proxy(GLenum target)
{
    return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_3D ||
           target == GL_PROXY_TEXTURE_CUBE_MAP;
}

static void tex_image(const char *name, GLenum target, GLint level, GLint internal, int w, int h, int d,
                      GLint border, GLenum format, GLenum type, const void *pixels)
{
    if (is_proxy(target)) {
        int ok = w <= max_texture_size && h <= max_texture_size && d <= max_texture_size;
        proxy_size[0] = ok ? w : 0; proxy_size[1] = ok ? h : 0; proxy_size[2] = ok ? d : 0;
        if (!quiet_proxies) printf("%s proxy level %d %dx%dx%d\n", name, level, w, h, d);
        return;
    }
    printf("%s target 0x%x level %d internal 0x%x %dx%dx%d border %d format 0x%x type 0x%x swap %d\n", name,
           target, level, internal, w, h, d, border, format, type, unpack[5]);
    print_image(unpack, w, h, d, format, type, pixels);
}

void glTexImage1D(GLenum target, GLint level, GLint internal, GLsizei w, GLint border, GLenum format,
                  GLenum type, const void *pixels)
{
    tex_image("glTexImage1D", target, level, internal, w, 1, 1, border, format, type, pixels);
}

void glTexImage2D(GLenum target, GLint level, GLint internal, GLsizei w, GLsizei h, GLint border,
                  GLenum format, GLenum type, const void *pixels)
{
    tex_image("glTexImage2D", target, level, internal, w, h, 1, border, format, type, pixels);
}

void glTexImage3D(GLenum target, GLint level, GLint internal, GLsizei w, GLsizei h, GLsizei d, GLint border,
                  GLenum format, GLenum type, const void *pixels)
{
    tex_image("glTexImage3D", target, level, internal, w, h, d, border, format, type, pixels);
}

static unsigned bits(float f) { unsigned u; memcpy(&u, &f, 4); return u; }
static unsigned long long bits_d(double f) { unsigned long long u; memcpy(&u, &f, 8); return u; }

void glBegin(GLenum mode) { printf("glBegin 0x%x\n", mode); }
void glEnd(void) { printf("glEnd\n"); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { printf("v %08x %08x %08x\n", bits(x), bits(y), bits(z)); }
void glVertex2f(GLfloat x, GLfloat y) { printf("v2 %08x %08x\n", bits(x), bits(y)); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { printf("n %08x %08x %08x\n", bits(x), bits(y), bits(z)); }
void glNormal3fv(const GLfloat *v) { glNormal3f(v[0], v[1], v[2]); }
void glTexCoord2f(GLfloat s, GLfloat t) { printf("t %08x %08x\n", bits(s), bits(t)); }
void glEdgeFlag(GLboolean flag) { printf("edge %d\n", flag); }
void glMultMatrixd(const GLdouble *m) { printf("multd"); for (int i = 0; i < 16; i++) printf(" %016llx", bits_d(m[i])); printf("\n"); }
void glMultMatrixf(const GLfloat *m) { printf("multf"); for (int i = 0; i < 16; i++) printf(" %08x", bits(m[i])); printf("\n"); }
void glTranslated(GLdouble x, GLdouble y, GLdouble z) { printf("translated %016llx %016llx %016llx\n", bits_d(x), bits_d(y), bits_d(z)); }
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) { printf("translatef %08x %08x %08x\n", bits(x), bits(y), bits(z)); }
void glScalef(GLfloat x, GLfloat y, GLfloat z) { printf("scalef %08x %08x %08x\n", bits(x), bits(y), bits(z)); }

/* The evaluator and state calls of SGI's NURBS renderer. The matrices and
 * viewport GL answers with are the scenario's (`gl_modelview` etc.). */
static GLfloat gl_modelview[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
static GLfloat gl_projection[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

static int map_dims(GLenum target)
{
    switch (target) {
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4: return 4;
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: return 3;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: return 2;
    default: return 1;
    }
}

void glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *p)
{
    printf("glMap1f 0x%x %08x %08x stride %d order %d\n", target, bits(u1), bits(u2), stride, order);
    for (int i = 0; i < order; i++) {
        printf("  cp");
        for (int k = 0; k < map_dims(target); k++) printf(" %08x", bits(p[i * stride + k]));
        printf("\n");
    }
}

void glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
             GLint vstride, GLint vorder, const GLfloat *p)
{
    printf("glMap2f 0x%x u %08x %08x order %d v %08x %08x order %d\n", target, bits(u1), bits(u2), uorder, bits(v1),
           bits(v2), vorder);
    for (int i = 0; i < uorder; i++)
        for (int j = 0; j < vorder; j++) {
            printf("  cp");
            for (int k = 0; k < map_dims(target); k++) printf(" %08x", bits(p[i * ustride + j * vstride + k]));
            printf("\n");
        }
}

void glMapGrid1f(GLint n, GLfloat u1, GLfloat u2) { printf("glMapGrid1f %d %08x %08x\n", n, bits(u1), bits(u2)); }
void glMapGrid2f(GLint nu, GLfloat u1, GLfloat u2, GLint nv, GLfloat v1, GLfloat v2)
{
    printf("glMapGrid2f %d %08x %08x %d %08x %08x\n", nu, bits(u1), bits(u2), nv, bits(v1), bits(v2));
}
void glMapGrid2d(GLint nu, GLdouble u1, GLdouble u2, GLint nv, GLdouble v1, GLdouble v2)
{
    printf("glMapGrid2d %d %016llx %016llx %d %016llx %016llx\n", nu, bits_d(u1), bits_d(u2), nv, bits_d(v1), bits_d(v2));
}
void glEvalMesh1(GLenum mode, GLint i1, GLint i2) { printf("glEvalMesh1 0x%x %d %d\n", mode, i1, i2); }
void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    printf("glEvalMesh2 0x%x %d %d %d %d\n", mode, i1, i2, j1, j2);
}
void glEvalCoord1f(GLfloat u) { printf("ec1 %08x\n", bits(u)); }
void glEvalCoord2f(GLfloat u, GLfloat v) { printf("ec2 %08x %08x\n", bits(u), bits(v)); }
void glEvalPoint1(GLint i) { printf("ep1 %d\n", i); }
void glEvalPoint2(GLint i, GLint j) { printf("ep2 %d %d\n", i, j); }
void glPushAttrib(GLbitfield mask) { printf("glPushAttrib 0x%x\n", mask); }
void glPopAttrib(void) { printf("glPopAttrib\n"); }
void glEnable(GLenum cap) { printf("glEnable 0x%x\n", cap); }
void glDisable(GLenum cap) { printf("glDisable 0x%x\n", cap); }
void glPolygonMode(GLenum face, GLenum mode) { printf("glPolygonMode 0x%x 0x%x\n", face, mode); }
void glColor3f(GLfloat r, GLfloat g, GLfloat b) { printf("c %08x %08x %08x\n", bits(r), bits(g), bits(b)); }
void glVertex2fv(const GLfloat *v) { glVertex2f(v[0], v[1]); }
void glVertex3fv(const GLfloat *v) { glVertex3f(v[0], v[1], v[2]); }
void glGetFloatv(GLenum pname, GLfloat *out)
{
    printf("glGetFloatv 0x%x\n", pname);
    if (pname == GL_MODELVIEW_MATRIX) memcpy(out, gl_modelview, sizeof gl_modelview);
    else if (pname == GL_PROJECTION_MATRIX) memcpy(out, gl_projection, sizeof gl_projection);
    else if (pname == GL_VIEWPORT) for (int i = 0; i < 4; i++) out[i] = (GLfloat)gl_viewport[i];
    else memset(out, 0, 16 * sizeof *out);
}

/* ---- the scenarios ------------------------------------------------------ */

static void *glu;
static void *sym(const char *name)
{
    void *p = dlsym(glu, name);
    if (!p) { fprintf(stderr, "%s: no %s\n", "record", name); exit(2); }
    return p;
}

/* Deterministic bytes: a mix of smooth ramps and noise, so both filters and
 * rounding are exercised. */
static void fill_bytes(unsigned char *p, size_t n, unsigned seed)
{
    unsigned x = seed * 2654435761u + 12345;
    for (size_t i = 0; i < n; i++) {
        x = x * 1103515245u + 12345;
        p[i] = (unsigned char)((i % 7 == 0) ? (x >> 16) : (i * 37 + seed) & 255);
    }
}

/* Floats in [0, 1] (GLU's conversions assume normalised values). */
static void fill_floats(float *p, size_t n, unsigned seed)
{
    unsigned x = seed + 99;
    for (size_t i = 0; i < n; i++) {
        x = x * 1103515245u + 12345;
        p[i] = (float)((x >> 8) & 0xffff) / 65535.0f;
    }
}

static const GLenum formats[] = {GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA};
static const GLenum plain_types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};

static void fill_for(GLenum type, void *p, size_t bytes, unsigned seed)
{
    if (type == GL_FLOAT) fill_floats(p, bytes / 4, seed);
    else fill_bytes(p, bytes, seed);
}

static const int sizes[][4] = {
    {8, 8, 4, 4}, {8, 8, 16, 16}, {7, 5, 3, 2}, {5, 3, 11, 7}, {60, 60, 64, 64}, {64, 64, 32, 32},
    {37, 23, 16, 8}, {1, 1, 4, 4}, {100, 1, 7, 1}, {1, 9, 1, 4}, {3, 3, 3, 3}, {16, 4, 5, 13},
};

static void scenario_scale(void)
{
    GLint (*scale)(GLenum, GLint, GLint, GLenum, const void *, GLint, GLint, GLenum, void *) = sym("gluScaleImage");
    static unsigned char in[200 * 200 * 16], out[200 * 200 * 16];
    unsigned seed = 1;
    for (size_t f = 0; f < sizeof formats / sizeof *formats; f++)
        for (size_t t = 0; t < sizeof plain_types / sizeof *plain_types; t++)
            for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
                GLenum type = plain_types[t], typeout = plain_types[(t + s) % 7];
                const int *z = sizes[s];
                size_t in_bytes = (size_t)(z[0] + 3) * (z[1] + 3) * 16;
                fill_for(type, in, in_bytes, seed++);
                memset(out, 0xcd, sizeof out);
                /* Every few cases, odd pixel-store settings. */
                int odd = s % 3 == 1;
                glPixelStorei(GL_UNPACK_ALIGNMENT, odd ? 8 : 1);
                glPixelStorei(GL_UNPACK_ROW_LENGTH, odd ? z[0] + 2 : 0);
                glPixelStorei(GL_UNPACK_SKIP_ROWS, odd ? 1 : 0);
                glPixelStorei(GL_UNPACK_SKIP_PIXELS, odd ? 1 : 0);
                glPixelStorei(GL_PACK_ALIGNMENT, odd ? 2 : 4);
                glPixelStorei(GL_PACK_ROW_LENGTH, 0);
                GLint r = scale(formats[f], z[0], z[1], type, in, z[2], z[3], typeout, out);
                printf("scale format 0x%x %dx%d type 0x%x -> %dx%d type 0x%x: %d\n", formats[f], z[0], z[1], type,
                       z[2], z[3], typeout, r);
                print_image(pack, z[2], z[3], 1, formats[f], typeout, out);
            }
    /* Packed types (in and out) with their formats. */
    static const GLenum packed[][2] = {{GL_UNSIGNED_SHORT_5_6_5, GL_RGB}, {GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA},
        {GL_UNSIGNED_SHORT_5_5_5_1, GL_RGBA}, {GL_UNSIGNED_BYTE_3_3_2, GL_RGB}, {GL_UNSIGNED_INT_8_8_8_8, GL_RGBA},
        {GL_UNSIGNED_INT_2_10_10_10_REV, GL_RGBA}, {GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_RGBA}};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4); glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    for (size_t p = 0; p < sizeof packed / sizeof *packed; p++)
        for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
            const int *z = sizes[s];
            fill_bytes(in, (size_t)(z[0] + 3) * (z[1] + 3) * 16, seed++);
            memset(out, 0xcd, sizeof out);
            GLenum typeout = s % 2 ? packed[p][0] : GL_UNSIGNED_BYTE;
            GLint r = scale(packed[p][1], z[0], z[1], packed[p][0], in, z[2], z[3], typeout, out);
            printf("scale packed format 0x%x %dx%d type 0x%x -> %dx%d type 0x%x: %d\n", packed[p][1], z[0], z[1],
                   packed[p][0], z[2], z[3], typeout, r);
            print_image(pack, z[2], z[3], 1, packed[p][1], typeout, out);
        }
    /* Errors. */
    printf("errors %d %d %d %d %d\n", scale(GL_RGB, -1, 4, GL_UNSIGNED_BYTE, in, 4, 4, GL_UNSIGNED_BYTE, out),
           scale(GL_RGB, 0, 4, GL_UNSIGNED_BYTE, in, 4, 4, GL_UNSIGNED_BYTE, out),
           scale(GL_RGB8, 4, 4, GL_UNSIGNED_BYTE, in, 4, 4, GL_UNSIGNED_BYTE, out),
           scale(GL_RGB, 4, 4, GL_DOUBLE, in, 4, 4, GL_UNSIGNED_BYTE, out),
           scale(GL_RGBA, 4, 4, GL_UNSIGNED_SHORT_5_6_5, in, 4, 4, GL_UNSIGNED_BYTE, out));
}

static const int mip_sizes[][2] = {{64, 64}, {60, 60}, {32, 8}, {5, 3}, {1, 16}, {48, 1}, {100, 37}, {7, 7}, {1, 1}, {3, 64}};

static void scenario_build(int dims)
{
    GLint (*b1)(GLenum, GLint, GLint, GLenum, GLenum, const void *) = sym("gluBuild1DMipmaps");
    GLint (*b2)(GLenum, GLint, GLint, GLint, GLenum, GLenum, const void *) = sym("gluBuild2DMipmaps");
    static unsigned char in[256 * 256 * 16];
    unsigned seed = 7;
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
                                   GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_4_4_4_4};
    /* SGI's 1D builder scales packed-pixel images as if they had one
     * component (and uploads uninitialised memory for the rest): nothing to
     * compare for packed types in 1D. */
    size_t type_count = dims == 1 ? 7 : sizeof types / sizeof *types;
    for (size_t t = 0; t < type_count; t++)
        for (size_t f = 0; f < sizeof formats / sizeof *formats; f++) {
            GLenum type = types[t], format = formats[f];
            if (type == GL_UNSIGNED_SHORT_5_6_5 && format != GL_RGB) continue;
            if (type == GL_UNSIGNED_SHORT_4_4_4_4 && format != GL_RGBA) continue;
            for (size_t s = 0; s < sizeof mip_sizes / sizeof *mip_sizes; s++) {
                int w = mip_sizes[s][0], h = dims == 1 ? 1 : mip_sizes[s][1];
                if (dims == 1 && s > 0 && mip_sizes[s][0] == mip_sizes[s - 1][0]) continue;
                fill_for(type, in, (size_t)(w + 4) * (h + 4) * 16, seed++);
                int odd = s % 4 == 3;
                glPixelStorei(GL_UNPACK_ALIGNMENT, odd ? 4 : 1);
                glPixelStorei(GL_UNPACK_ROW_LENGTH, odd ? w + 3 : 0);
                glPixelStorei(GL_UNPACK_SKIP_ROWS, odd && dims == 2 ? 2 : 0);
                glPixelStorei(GL_UNPACK_SKIP_PIXELS, odd ? 1 : 0);
                GLint internal = (GLint)(f % 2 ? format : (GLenum)components(format));
                GLint r = dims == 1 ? b1(GL_TEXTURE_1D, internal, w, format, type, in)
                                    : b2(GL_TEXTURE_2D, internal, w, h, format, type, in);
                printf("build%dd format 0x%x type 0x%x %dx%d: %d; unpack after %d %d %d %d %d\n", dims, format, type,
                       w, h, r, unpack[0], unpack[1], unpack[2], unpack[3], unpack[5]);
            }
        }
    printf("errors %d %d %d %d\n", b2(GL_TEXTURE_2D, 3, 0, 4, GL_RGB, GL_UNSIGNED_BYTE, in),
           b2(GL_TEXTURE_2D, 3, 4, 4, GL_RGB8, GL_UNSIGNED_BYTE, in),
           b2(GL_TEXTURE_2D, 3, 4, 4, GL_RGB, GL_DOUBLE, in),
           b1(GL_TEXTURE_1D, 3, -2, GL_RGB, GL_UNSIGNED_BYTE, in));
}

static void scenario_build3d(void)
{
    GLint (*b3)(GLenum, GLint, GLint, GLint, GLint, GLenum, GLenum, const void *) = sym("gluBuild3DMipmaps");
    GLint (*l3)(GLenum, GLint, GLint, GLint, GLint, GLenum, GLenum, GLint, GLint, GLint, const void *) =
        sym("gluBuild3DMipmapLevels");
    static unsigned char in[40 * 40 * 40 * 16];
    static const int sizes3[][3] = {{8, 8, 8}, {4, 16, 2}, {1, 1, 8}, {16, 1, 4}, {1, 8, 4}, {8, 4, 1},
                                    {6, 5, 3}, {12, 12, 12}, {2, 2, 1}, {32, 4, 8}};
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
                                   GL_FLOAT, GL_UNSIGNED_SHORT_4_4_4_4};
    unsigned seed = 11;
    for (size_t t = 0; t < sizeof types / sizeof *types; t++)
        for (size_t f = 0; f < sizeof formats / sizeof *formats; f++) {
            GLenum type = types[t], format = formats[f];
            if (type == GL_UNSIGNED_SHORT_4_4_4_4 && format != GL_RGBA) continue;
            for (size_t s = 0; s < sizeof sizes3 / sizeof *sizes3; s++) {
                const int *z = sizes3[s];
                /* SGI halves a packed-pixel slice (1 wide or 1 high, deeper
                 * than 1) stepping two images per output pixel, reading past
                 * its buffer: no packed case reaches such a level here. */
                if (type == GL_UNSIGNED_SHORT_4_4_4_4) {
                    int w = z[0], h = z[1], d = z[2], slice = 0;
                    while (w > 1 || h > 1 || d > 1) {
                        if (d > 1 && (w == 1) != (h == 1)) slice = 1;
                        w = w > 1 ? w / 2 : 1; h = h > 1 ? h / 2 : 1; d = d > 1 ? d / 2 : 1;
                    }
                    if (slice) continue;
                }
                fill_for(type, in, (size_t)(z[0] + 4) * (z[1] + 4) * (z[2] + 2) * 16, seed++);
                /* Power-of-two images may come with strides (SGI reads
                 * those when halving); the others are read as packed rows
                 * by SGI, so they get none. Rows stay multiples of the
                 * alignment (SGI uploads its own rows unpadded). */
                int pow2 = !(z[0] & (z[0] - 1)) && !(z[1] & (z[1] - 1)) && !(z[2] & (z[2] - 1));
                int odd = pow2 && s % 3 == 1;
                glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
                glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
                glPixelStorei(GL_UNPACK_SKIP_ROWS, odd ? 1 : 0);
                glPixelStorei(GL_UNPACK_SKIP_PIXELS, odd ? 2 : 0);
                glPixelStorei(GL_UNPACK_SKIP_IMAGES, odd ? 1 : 0);
                glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, odd ? z[1] + 1 : 0);
                GLint internal = (GLint)(f % 2 ? format : (GLenum)components(format));
                GLint r = b3(GL_TEXTURE_3D, internal, z[0], z[1], z[2], format, type, in);
                printf("build3d format 0x%x type 0x%x %dx%dx%d: %d; unpack after %d %d %d %d %d %d\n", format, type,
                       z[0], z[1], z[2], r, unpack[0], unpack[1], unpack[2], unpack[3], unpack[6], unpack[7]);
            }
        }
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0); glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    printf("levels3d %d\n", l3(GL_TEXTURE_3D, GL_RGBA, 8, 4, 16, GL_RGBA, GL_UNSIGNED_BYTE, 1, 2, 4, in));
    printf("errors3d %d %d %d\n", b3(GL_TEXTURE_3D, 3, 4, 0, 4, GL_RGB, GL_UNSIGNED_BYTE, in),
           b3(GL_TEXTURE_3D, 3, 4, 4, 4, GL_RGB8, GL_UNSIGNED_BYTE, in),
           l3(GL_TEXTURE_3D, 3, 4, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, 0, 3, 1, in));
}

/* Bad arguments (run over our GLU only: SGI's crashes on some of them).
 * Prints one return code per call. */
static void scenario_abuse(void)
{
    GLint (*scale)(GLenum, GLint, GLint, GLenum, const void *, GLint, GLint, GLenum, void *) = sym("gluScaleImage");
    GLint (*b1)(GLenum, GLint, GLint, GLenum, GLenum, const void *) = sym("gluBuild1DMipmaps");
    GLint (*b2)(GLenum, GLint, GLint, GLint, GLenum, GLenum, const void *) = sym("gluBuild2DMipmaps");
    GLint (*b3)(GLenum, GLint, GLint, GLint, GLint, GLenum, GLenum, const void *) = sym("gluBuild3DMipmaps");
    static unsigned char buf[64];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    printf("null %d %d %d %d %d\n", scale(GL_RGB, 4, 4, GL_UNSIGNED_BYTE, NULL, 2, 2, GL_UNSIGNED_BYTE, buf),
           scale(GL_RGB, 2, 2, GL_UNSIGNED_BYTE, buf, 2, 2, GL_UNSIGNED_BYTE, NULL),
           b1(GL_TEXTURE_1D, 3, 4, GL_RGB, GL_UNSIGNED_BYTE, NULL), b2(GL_TEXTURE_2D, 3, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, NULL),
           b3(GL_TEXTURE_3D, 3, 4, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, NULL));
    printf("huge %d %d %d %d\n", scale(GL_RGBA, 1 << 30, 1 << 30, GL_UNSIGNED_BYTE, buf, 2, 2, GL_UNSIGNED_BYTE, buf),
           scale(GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, buf, 0x7fffffff, 0x7fffffff, GL_UNSIGNED_BYTE, buf),
           b2(GL_TEXTURE_2D, 4, 0x7fffffff, 0x7fffffff, GL_RGBA, GL_UNSIGNED_BYTE, buf),
           b3(GL_TEXTURE_3D, 4, 1 << 20, 1 << 20, 1 << 20, GL_RGBA, GL_UNSIGNED_BYTE, buf));
    printf("negative %d %d %d\n", scale(GL_RGB, -4, 4, GL_UNSIGNED_BYTE, buf, 2, 2, GL_UNSIGNED_BYTE, buf),
           b1(GL_TEXTURE_1D, 3, -1, GL_RGB, GL_UNSIGNED_BYTE, buf), b3(GL_TEXTURE_3D, 3, 2, -2, 2, GL_RGB, GL_UNSIGNED_BYTE, buf));
    printf("enums %d %d %d\n", scale(0x1234, 2, 2, GL_UNSIGNED_BYTE, buf, 2, 2, GL_UNSIGNED_BYTE, buf),
           b2(GL_TEXTURE_2D, 3, 2, 2, GL_RGB, 0x9999, buf), b2(GL_TEXTURE_2D, 3, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, buf));
}

static void scenario_levels(void)
{
    GLint (*l2)(GLenum, GLint, GLint, GLint, GLenum, GLenum, GLint, GLint, GLint, const void *) = sym("gluBuild2DMipmapLevels");
    GLint (*l1)(GLenum, GLint, GLint, GLenum, GLenum, GLint, GLint, GLint, const void *) = sym("gluBuild1DMipmapLevels");
    static unsigned char in[128 * 128 * 4];
    fill_bytes(in, sizeof in, 3);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    printf("levels %d\n", l2(GL_TEXTURE_2D, GL_RGBA, 32, 16, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 5, in));
    printf("levels %d\n", l2(GL_TEXTURE_2D, GL_RGBA, 32, 16, GL_RGBA, GL_UNSIGNED_BYTE, 1, 2, 4, in));
    printf("levels %d\n", l2(GL_TEXTURE_2D, GL_RGB, 16, 16, GL_RGB, GL_UNSIGNED_BYTE, 2, 3, 6, in));
    printf("levels bad %d\n", l2(GL_TEXTURE_2D, GL_RGB, 16, 16, GL_RGB, GL_UNSIGNED_BYTE, 0, 2, 1, in));
    printf("levels bad %d\n", l2(GL_TEXTURE_2D, GL_RGB, 16, 16, GL_RGB, GL_UNSIGNED_BYTE, 0, 0, 9, in));
    printf("levels1 %d\n", l1(GL_TEXTURE_1D, GL_RGB, 64, GL_RGB, GL_UNSIGNED_BYTE, 0, 1, 4, in));
}

static void quadric_calls(GLUquadric *q)
{
    void (*sphere)(GLUquadric *, GLdouble, GLint, GLint) = sym("gluSphere");
    void (*cylinder)(GLUquadric *, GLdouble, GLdouble, GLdouble, GLint, GLint) = sym("gluCylinder");
    void (*disk)(GLUquadric *, GLdouble, GLdouble, GLint, GLint) = sym("gluDisk");
    void (*partial)(GLUquadric *, GLdouble, GLdouble, GLint, GLint, GLdouble, GLdouble) = sym("gluPartialDisk");
    printf("-- sphere\n"); sphere(q, 1.5, 12, 7);
    printf("-- cylinder\n"); cylinder(q, 1.0, 0.4, 2.0, 9, 3);
    printf("-- disk\n"); disk(q, 0.3, 1.2, 10, 3);
    printf("-- disk no hole\n"); disk(q, 0.0, 1.0, 8, 2);
    printf("-- partial disk\n"); partial(q, 0.25, 1.0, 7, 2, 30.0, 135.0);
    printf("-- partial disk full\n"); partial(q, 0.0, 1.0, 6, 3, -45.0, 360.0);
}

static void scenario_quadrics(void)
{
    GLUquadric *(*make)(void) = sym("gluNewQuadric");
    void (*texture)(GLUquadric *, GLboolean) = sym("gluQuadricTexture");
    void (*normals)(GLUquadric *, GLenum) = sym("gluQuadricNormals");
    void (*orientation)(GLUquadric *, GLenum) = sym("gluQuadricOrientation");
    void (*style)(GLUquadric *, GLenum) = sym("gluQuadricDrawStyle");
    void (*destroy)(GLUquadric *) = sym("gluDeleteQuadric");
    static const GLenum styles[] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
    static const GLenum normal_modes[] = {GLU_SMOOTH, GLU_FLAT, GLU_NONE};
    GLUquadric *q = make();
    texture(q, GL_TRUE);
    for (int o = 0; o < 2; o++)
        for (int s = 0; s < 4; s++)
            for (int n = 0; n < 3; n++) {
                /* SGI's sphere and cylinder read caches they never filled
                 * for FLAT normals with the SILHOUETTE and POINT styles
                 * (stack garbage): nothing to compare there. */
                if (normal_modes[n] == GLU_FLAT && (styles[s] == GLU_SILHOUETTE || styles[s] == GLU_POINT)) continue;
                orientation(q, o ? GLU_INSIDE : GLU_OUTSIDE);
                style(q, styles[s]);
                normals(q, normal_modes[n]);
                printf("== orientation %d style %d normals %d\n", o, s, n);
                quadric_calls(q);
            }
    destroy(q);
}

/* ---- tessellation: callbacks print what they get ------------------------ */

static GLdouble pool[64][3];
static int pool_used;
static int tag = 0; /* polygon data: &tag */

static int vid(void *p) { return p ? (int)(((GLdouble *)p - pool[0]) / 3) : -1; }
static const char *poly_name(void *p) { return p == &tag ? "tag" : p ? "other" : "null"; }
static void cb_begin(GLenum m) { printf("begin 0x%x\n", m); }
static void cb_vertex(void *p) { printf("  vertex %d\n", vid(p)); }
static void cb_end(void) { printf("end\n"); }
static void cb_error(GLenum e) { printf("error %u\n", e); }
static void cb_edge(GLboolean f) { printf("  edge %d\n", f); }
static void cb_begin_d(GLenum m, void *d) { printf("begin_data 0x%x %s\n", m, poly_name(d)); }
static void cb_vertex_d(void *p, void *d) { printf("  vertex_data %d %s\n", vid(p), poly_name(d)); }
static void cb_end_d(void *d) { printf("end_data %s\n", poly_name(d)); }
static void cb_error_d(GLenum e, void *d) { printf("error_data %u %s\n", e, poly_name(d)); }

typedef void (*tess_fn)(void);
static GLUtesselator *(*t_new)(void);
static void (*t_delete)(GLUtesselator *);
static void (*t_callback)(GLUtesselator *, GLenum, tess_fn);
static void (*t_property)(GLUtesselator *, GLenum, GLdouble);
static void (*t_get)(GLUtesselator *, GLenum, GLdouble *);
static void (*t_normal)(GLUtesselator *, GLdouble, GLdouble, GLdouble);
static void (*t_begin_polygon)(GLUtesselator *, void *);
static void (*t_begin_contour)(GLUtesselator *);
static void (*t_vertex)(GLUtesselator *, GLdouble *, void *);
static void (*t_end_contour)(GLUtesselator *);
static void (*t_end_polygon)(GLUtesselator *);

static void tess_syms(void)
{
    t_new = sym("gluNewTess"); t_delete = sym("gluDeleteTess"); t_callback = sym("gluTessCallback");
    t_property = sym("gluTessProperty"); t_get = sym("gluGetTessProperty"); t_normal = sym("gluTessNormal");
    t_begin_polygon = sym("gluTessBeginPolygon"); t_begin_contour = sym("gluTessBeginContour");
    t_vertex = sym("gluTessVertex"); t_end_contour = sym("gluTessEndContour"); t_end_polygon = sym("gluTessEndPolygon");
}

/* Adds a vertex to the pool and passes it (its pool slot is its data). */
static void put(GLUtesselator *t, double x, double y, double z)
{
    GLdouble *v = pool[pool_used++ % 64];
    v[0] = x; v[1] = y; v[2] = z;
    t_vertex(t, v, v);
}

/* One contour of n points on an ellipse (CCW when step > 0), in the plane
 * given by the axes: 0 xy, 1 xz, 2 yz, 3 tilted. */
static void ellipse(GLUtesselator *t, int n, int step, int plane, double scale)
{
    t_begin_contour(t);
    for (int i = 0; i < n; i++) {
        double a = 2 * 3.14159265358979 * (double)(i * step) / n + 0.3;
        double u = scale * 1.5 * cos(a), v = scale * sin(a);
        if (plane == 0) put(t, u, v, 0.25);
        else if (plane == 1) put(t, u, 0.5, v);
        else if (plane == 2) put(t, -1.0, u, v);
        else put(t, u, v, 0.3 * u + 0.2 * v);
    }
    t_end_contour(t);
}

static void polygon(GLUtesselator *t, const char *what, int n, int step, int plane, double scale)
{
    printf("-- %s\n", what);
    pool_used = 0;
    t_begin_polygon(t, &tag);
    ellipse(t, n, step, plane, scale);
    t_end_polygon(t);
}

static void scenario_tess(void)
{
    tess_syms();
    static const GLenum rules[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                   GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
    static const double normals[][3] = {{0, 0, 0}, {0, 0, 1}, {0, 0, -1}, {0, 1, 0}, {1, 0, 0}, {0.3, -0.2, 1}};
    GLUtesselator *t = t_new();
    t_callback(t, GLU_TESS_BEGIN, (tess_fn)cb_begin);
    t_callback(t, GLU_TESS_VERTEX, (tess_fn)cb_vertex);
    t_callback(t, GLU_TESS_END, (tess_fn)cb_end);
    t_callback(t, GLU_TESS_ERROR, (tess_fn)cb_error);
    for (int b = 0; b < 2; b++)
        for (size_t r = 0; r < 5; r++)
            for (size_t nm = 0; nm < sizeof normals / sizeof *normals; nm++) {
                t_property(t, GLU_TESS_BOUNDARY_ONLY, b);
                t_property(t, GLU_TESS_WINDING_RULE, rules[r]);
                t_normal(t, normals[nm][0], normals[nm][1], normals[nm][2]);
                printf("== boundary %d rule %u normal %zu\n", b, rules[r], nm);
                for (int plane = 0; plane < 4; plane++) {
                    polygon(t, "convex ccw", 7, 1, plane, 1.0);
                    polygon(t, "convex cw", 6, -1, plane, 1.0);
                    polygon(t, "triangle ccw", 3, 1, plane, 2.0);
                    polygon(t, "triangle cw", 3, -1, plane, 2.0);
                    polygon(t, "100 vertices", 100, 1, plane, 1.0);
                }
                polygon(t, "two points", 2, 1, 0, 1.0);
                polygon(t, "one point", 1, 1, 0, 1.0);
                printf("-- collinear\n");
                t_begin_polygon(t, &tag); t_begin_contour(t);
                put(t, 0, 0, 0); put(t, 1, 1, 0); put(t, 3, 3, 0); put(t, 2, 2, 0);
                t_end_contour(t); t_end_polygon(t);
                printf("-- all equal\n");
                t_begin_polygon(t, &tag); t_begin_contour(t);
                put(t, 1, 1, 1); put(t, 1, 1, 1); put(t, 1, 1, 1); put(t, 1, 1, 1);
                t_end_contour(t); t_end_polygon(t);
                printf("-- empty contours around one\n");
                t_begin_polygon(t, &tag); t_begin_contour(t); t_end_contour(t);
                ellipse(t, 5, 1, 0, 1.0);
                t_begin_contour(t); t_end_contour(t); t_end_polygon(t);
                printf("-- huge coordinates\n");
                t_begin_polygon(t, &tag); t_begin_contour(t);
                put(t, -1e200, -1e160, 0); put(t, 1e151, -2e150, 0); put(t, 1e300, 1e300, 0); put(t, -1e150, 1e150, 0);
                t_end_contour(t); t_end_polygon(t);
            }
    t_normal(t, 0, 0, 0);
    t_property(t, GLU_TESS_BOUNDARY_ONLY, 0);
    t_property(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);

    printf("== _DATA callbacks win over the plain ones\n");
    t_callback(t, GLU_TESS_BEGIN_DATA, (tess_fn)cb_begin_d);
    t_callback(t, GLU_TESS_VERTEX_DATA, (tess_fn)cb_vertex_d);
    t_callback(t, GLU_TESS_END_DATA, (tess_fn)cb_end_d);
    t_callback(t, GLU_TESS_ERROR_DATA, (tess_fn)cb_error_d);
    polygon(t, "convex with data", 5, 1, 0, 1.0);
    printf("-- vertex outside any polygon\n");
    pool_used = 0;
    put(t, 0, 0, 0); put(t, 1, 0, 0); put(t, 1, 1, 0);
    t_end_contour(t); t_end_polygon(t);
    printf("-- begin polygon twice\n");
    t_begin_polygon(t, &tag); t_begin_contour(t); put(t, 0, 0, 0); put(t, 1, 0, 0);
    t_begin_polygon(t, &tag); t_begin_contour(t); put(t, 0, 0, 0); put(t, 1, 0, 0); put(t, 0, 1, 0);
    t_end_contour(t); t_end_polygon(t);
    printf("-- end polygon inside a contour\n");
    t_begin_polygon(t, &tag); t_begin_contour(t); put(t, 0, 0, 0); put(t, 2, 0, 0); put(t, 0, 2, 0); t_end_polygon(t);
    printf("-- end contour and end polygon alone\n");
    t_end_contour(t); t_end_polygon(t);
    printf("-- begin contour alone\n");
    t_begin_contour(t); put(t, 0, 0, 0); put(t, 3, 0, 0); put(t, 0, 3, 0); t_end_contour(t); t_end_polygon(t);
    printf("-- bad enums and values\n");
    t_callback(t, 12345, (tess_fn)cb_begin);
    t_callback(t, 100113, (tess_fn)cb_begin);
    t_property(t, 4242, 1.0);
    /* Not here: an unknown whole-number rule (100135), which SGI ignores
     * silently while turning BOUNDARY_ONLY on (a fall-through); ours reports
     * GLU_INVALID_VALUE and changes nothing (tested in tess_api.rs). */
    t_property(t, GLU_TESS_WINDING_RULE, 100130.5);
    t_property(t, GLU_TESS_TOLERANCE, -0.5);
    t_property(t, GLU_TESS_TOLERANCE, 1.5);
    t_property(t, GLU_TESS_TOLERANCE, 0.25);
    t_property(t, GLU_TESS_BOUNDARY_ONLY, 7.0);
    GLdouble v = -1;
    t_get(t, GLU_TESS_TOLERANCE, &v); printf("tolerance %g\n", v);
    t_get(t, GLU_TESS_BOUNDARY_ONLY, &v); printf("boundary %g\n", v);
    t_property(t, GLU_TESS_BOUNDARY_ONLY, 0.0);
    t_get(t, GLU_TESS_BOUNDARY_ONLY, &v); printf("boundary %g\n", v);
    t_property(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NEGATIVE);
    t_get(t, GLU_TESS_WINDING_RULE, &v); printf("rule %g\n", v);
    t_get(t, 999, &v); printf("bad %g\n", v);
    t_property(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    printf("-- the plain error callback again\n");
    t_callback(t, GLU_TESS_ERROR_DATA, NULL);
    t_callback(t, GLU_TESS_BEGIN_DATA, NULL);
    t_callback(t, GLU_TESS_VERTEX_DATA, NULL);
    t_callback(t, GLU_TESS_END_DATA, NULL);
    t_property(t, 4243, 0.0);
    polygon(t, "plain again", 4, 1, 0, 1.0);
    printf("-- edge flag set then cleared\n");
    t_callback(t, GLU_TESS_EDGE_FLAG, (tess_fn)cb_edge);
    t_callback(t, GLU_TESS_EDGE_FLAG, NULL);
    polygon(t, "fan again", 6, 1, 0, 1.0);
    printf("-- GLU 1.0 forms\n");
    {
        void (*bp)(GLUtesselator *) = sym("gluBeginPolygon");
        void (*nc)(GLUtesselator *, GLenum) = sym("gluNextContour");
        void (*ep)(GLUtesselator *) = sym("gluEndPolygon");
        pool_used = 0;
        bp(t); put(t, 0, 0, 0); put(t, 1, 0, 0); put(t, 1, 1, 0); put(t, 0, 1, 0); ep(t);
        bp(t); nc(t, GLU_EXTERIOR); put(t, 0, 0, 0); put(t, 0, 1, 0); put(t, 1, 1, 0); nc(t, GLU_INTERIOR); ep(t);
    }
    printf("-- delete inside a contour\n");
    t_begin_polygon(t, &tag); t_begin_contour(t); put(t, 0, 0, 0);
    t_delete(t);
    printf("-- done\n");
}

/* Bad arguments and re-entrant callbacks (our GLU only: SGI's crashes on
 * null pointers). A vertex callback that starts a new polygon on the same
 * tessellator and feeds it, and an error callback that deletes another. */
static GLUtesselator *reentrant;
static int depth;
static void cb_vertex_reenter(void *p)
{
    printf("  vertex %d depth %d\n", vid(p), depth);
    if (depth++ == 0) {
        t_begin_polygon(reentrant, NULL); t_begin_contour(reentrant);
        put(reentrant, 0, 0, 0); put(reentrant, 4, 0, 0); put(reentrant, 0, 4, 0);
        t_end_contour(reentrant); t_end_polygon(reentrant);
    }
}

static void scenario_tess_abuse(void)
{
    tess_syms();
    t_delete(NULL);
    t_callback(NULL, GLU_TESS_BEGIN, (tess_fn)cb_begin);
    t_property(NULL, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    t_normal(NULL, 0, 0, 1);
    t_begin_polygon(NULL, NULL); t_begin_contour(NULL); t_vertex(NULL, pool[0], NULL);
    t_end_contour(NULL); t_end_polygon(NULL);
    GLdouble v = 5;
    t_get(NULL, GLU_TESS_WINDING_RULE, &v);
    printf("null tess %g\n", v);
    GLUtesselator *t = t_new();
    t_callback(t, GLU_TESS_ERROR, (tess_fn)cb_error);
    t_get(t, GLU_TESS_WINDING_RULE, NULL);
    t_begin_polygon(t, NULL); t_begin_contour(t);
    t_vertex(t, NULL, NULL);
    put(t, 0, 0, 0); put(t, 1, 0, 0); put(t, 0, 1, 0);
    t_callback(t, GLU_TESS_BEGIN, (tess_fn)cb_begin);
    t_callback(t, GLU_TESS_VERTEX, (tess_fn)cb_vertex_reenter);
    t_callback(t, GLU_TESS_END, (tess_fn)cb_end);
    reentrant = t;
    t_end_contour(t); t_end_polygon(t);
    printf("reentered\n");
    t_delete(t);
}

/* Regions (compared by sampling in sgi_compare.rs, not line by line: the
 * triangles differ): every primitive with its vertices' x and y. */
static GLdouble big_pool[4096][3];
static int big_used;
static void cb_begin_xy(GLenum m) { printf("begin %u\n", m); }
static void cb_vertex_xy(void *p) { const GLdouble *v = p; printf("v %.17g %.17g\n", v[0], v[1]); }
static void cb_end_xy(void) { printf("end\n"); }
static void cb_combine_xy(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    (void)d; (void)w;
    GLdouble *v = big_pool[big_used++ % 4096];
    v[0] = c[0]; v[1] = c[1]; v[2] = c[2];
    *out = v;
}
static void put_big(GLUtesselator *t, double x, double y, double z)
{
    GLdouble *v = big_pool[big_used++ % 4096];
    v[0] = x; v[1] = y; v[2] = z;
    t_vertex(t, v, v);
}

static void scenario_tess_regions(void)
{
    tess_syms();
    static const GLenum rules[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                   GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
    GLUtesselator *t = t_new();
    t_callback(t, GLU_TESS_BEGIN, (tess_fn)cb_begin_xy);
    t_callback(t, GLU_TESS_VERTEX, (tess_fn)cb_vertex_xy);
    t_callback(t, GLU_TESS_END, (tess_fn)cb_end_xy);
    t_callback(t, GLU_TESS_COMBINE, (tess_fn)cb_combine_xy);
    t_callback(t, GLU_TESS_ERROR, (tess_fn)cb_error);
    unsigned x = 5;
    for (int k = 0; k < 120; k++) {
        int contours = 1 + k % 3, tilted = k % 5 == 4;
        int normal = k % 4; /* computed, +z, -z, computed */
        int coords[4][12][2], lens[4];
        for (int c = 0; c < contours; c++) {
            x = x * 1103515245u + 12345;
            lens[c] = 3 + (x >> 16) % 9;
            for (int i = 0; i < lens[c]; i++) {
                x = x * 1103515245u + 12345; coords[c][i][0] = (x >> 16) % 9;
                x = x * 1103515245u + 12345; coords[c][i][1] = (x >> 16) % 7;
            }
        }
        for (int r = 0; r < 10; r++) {
            t_property(t, GLU_TESS_WINDING_RULE, rules[r % 5]);
            t_property(t, GLU_TESS_BOUNDARY_ONLY, r >= 5);
            t_normal(t, 0, 0, normal == 1 ? 1 : normal == 2 ? -1 : 0);
            printf("== case %d rule %d boundary %d\n", k, r % 5, r >= 5);
            for (int c = 0; c < contours; c++) {
                printf("contour");
                for (int i = 0; i < lens[c]; i++) printf(" %d %d", coords[c][i][0], coords[c][i][1]);
                printf("\n");
            }
            t_begin_polygon(t, NULL);
            for (int c = 0; c < contours; c++) {
                t_begin_contour(t);
                for (int i = 0; i < lens[c]; i++) {
                    double px = coords[c][i][0], py = coords[c][i][1];
                    put_big(t, px, py, tilted ? 0.3 * px + 0.2 * py : 0.5);
                }
                t_end_contour(t);
            }
            t_end_polygon(t);
        }
    }
    t_delete(t);
}

/* ---- NURBS ---- */

static void mat_mul(GLfloat *m, const GLfloat *r) /* m = m * r, column-major */
{
    GLfloat t[16];
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++) {
            GLfloat s = 0;
            for (int k = 0; k < 4; k++) s += m[k * 4 + row] * r[c * 4 + k];
            t[c * 4 + row] = s;
        }
    memcpy(m, t, sizeof t);
}

/* The Red Book's surface.c view: 500x500, gluPerspective(45, 1, 3, 8),
 * glTranslatef(0, 0, -5), glRotatef(330, 1, 0, 0), glScalef(0.5, 0.5, 0.5). */
static void surface_view(int w, int h)
{
    gl_viewport[0] = 0; gl_viewport[1] = 0; gl_viewport[2] = w; gl_viewport[3] = h;
    double f = 1.0 / tan(45.0 / 2 * M_PI / 180), n = 3, fa = 8, aspect = (double)w / h;
    GLfloat p[16] = {(GLfloat)(f / aspect), 0, 0, 0, 0, (GLfloat)f, 0, 0, 0, 0, (GLfloat)((fa + n) / (n - fa)), -1,
                     0, 0, (GLfloat)(2 * fa * n / (n - fa)), 0};
    memcpy(gl_projection, p, sizeof p);
    GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1};
    double a = 330 * M_PI / 180;
    GLfloat r[16] = {1, 0, 0, 0, 0, (GLfloat)cos(a), (GLfloat)sin(a), 0, 0, (GLfloat)-sin(a), (GLfloat)cos(a), 0, 0, 0, 0, 1};
    GLfloat sc[16] = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1};
    mat_mul(m, r);
    mat_mul(m, sc);
    memcpy(gl_modelview, m, sizeof m);
}

static GLfloat surface_cp[4][4][3];
static void surface_points(void)
{
    for (int u = 0; u < 4; u++)
        for (int v = 0; v < 4; v++) {
            surface_cp[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            surface_cp[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            surface_cp[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
        }
}

static void GLAPIENTRY nurbs_error(GLenum e) { printf("nurbs error %d\n", e); fflush(stdout); }

static GLUnurbs *(*n_new)(void);
static void (*n_delete)(GLUnurbs *);
static void (*n_property)(GLUnurbs *, GLenum, GLfloat);
static void (*n_get)(GLUnurbs *, GLenum, GLfloat *);
static void (*n_callback)(GLUnurbs *, GLenum, _GLUfuncptr);
static void (*n_begin_surface)(GLUnurbs *);
static void (*n_end_surface)(GLUnurbs *);
static void (*n_begin_curve)(GLUnurbs *);
static void (*n_end_curve)(GLUnurbs *);
static void (*n_begin_trim)(GLUnurbs *);
static void (*n_end_trim)(GLUnurbs *);
static void (*n_surface)(GLUnurbs *, GLint, GLfloat *, GLint, GLfloat *, GLint, GLint, GLfloat *, GLint, GLint, GLenum);
static void (*n_curve)(GLUnurbs *, GLint, GLfloat *, GLint, GLfloat *, GLint, GLenum);
static void (*n_pwl)(GLUnurbs *, GLint, GLfloat *, GLint, GLenum);
static void (*n_load)(GLUnurbs *, const GLfloat *, const GLfloat *, const GLint *);

static void nurbs_syms(void)
{
    n_new = sym("gluNewNurbsRenderer"); n_delete = sym("gluDeleteNurbsRenderer");
    n_property = sym("gluNurbsProperty"); n_get = sym("gluGetNurbsProperty"); n_callback = sym("gluNurbsCallback");
    n_begin_surface = sym("gluBeginSurface"); n_end_surface = sym("gluEndSurface");
    n_begin_curve = sym("gluBeginCurve"); n_end_curve = sym("gluEndCurve");
    n_begin_trim = sym("gluBeginTrim"); n_end_trim = sym("gluEndTrim");
    n_surface = sym("gluNurbsSurface"); n_curve = sym("gluNurbsCurve"); n_pwl = sym("gluPwlCurve");
    n_load = sym("gluLoadSamplingMatrices");
}




/* Untrimmed surfaces and curves under GLU_DOMAIN_DISTANCE, the property
 * defaults and errors, each error case on a fresh renderer. */
static void scenario_nurbs(void)
{
    nurbs_syms();
    surface_view(500, 500);
    surface_points();
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLfloat k2[8] = {0, 0, 0, 0, 2, 2, 2, 2};
    GLfloat km[9] = {0, 0, 0, 0, 0.5, 1, 1, 1, 1};
    static GLfloat cp5[7][5][3];
    for (int u = 0; u < 7; u++) for (int v = 0; v < 5; v++) {
        cp5[u][v][0] = u * 0.7f - 1.3f; cp5[u][v][1] = v * 0.6f - 1.1f; cp5[u][v][2] = (float)((u * 7 + v * 3) % 5) * 0.3f - 0.5f;
    }
    static GLfloat cp4[4][4][4];
    for (int u = 0; u < 4; u++) for (int v = 0; v < 4; v++) for (int k = 0; k < 4; k++)
        cp4[u][v][k] = k == 3 ? 1.0f + 0.25f * ((u + v) % 3) : surface_cp[u][v][k % 3] * 0.5f;
    GLUnurbs *nb = n_new();
    n_callback(nb, GLU_ERROR, (_GLUfuncptr)nurbs_error);
    static const GLenum props[] = {GLU_AUTO_LOAD_MATRIX, GLU_CULLING, GLU_PARAMETRIC_TOLERANCE, GLU_SAMPLING_TOLERANCE,
        GLU_DISPLAY_MODE, GLU_SAMPLING_METHOD, GLU_U_STEP, GLU_V_STEP, GLU_NURBS_MODE, 12345};
    for (size_t i = 0; i < sizeof props / sizeof *props; i++) {
        GLfloat v = -7;
        n_get(nb, props[i], &v);
        printf("get %d = %g\n", props[i], v);
    }
    n_property(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    float steps[] = {1, 2.5, 3.7, 4, 6};
    for (int i = 0; i < 5; i++) {
        n_property(nb, GLU_U_STEP, steps[i]);
        n_property(nb, GLU_V_STEP, steps[(i + 1) % 5]);
        printf("== steps %g %g\n", steps[i], steps[(i + 1) % 5]);
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, k2, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
        printf("== multi patch, order 4 x 3\n");
        n_begin_surface(nb);
        n_surface(nb, 9, km, 8, knots, 15, 3, &cp5[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
    }
    for (int m = 0; m < 3; m++) {
        static const GLenum modes[] = {GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH};
        printf("== display mode %d\n", modes[m]);
        n_property(nb, GLU_DISPLAY_MODE, modes[m]);
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, k2, 16, 4, &cp4[0][0][0], 4, 4, GL_MAP2_VERTEX_4);
        n_end_surface(nb);
    }
    n_property(nb, GLU_DISPLAY_MODE, GLU_FILL);
    printf("== normal texture color vertex4\n");
    n_begin_surface(nb);
    n_surface(nb, 8, knots, 8, knots, 16, 4, &cp4[0][0][0], 4, 4, GL_MAP2_TEXTURE_COORD_2);
    n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_NORMAL);
    n_surface(nb, 8, knots, 8, knots, 16, 4, &cp4[0][0][0], 4, 4, GL_MAP2_VERTEX_4);
    n_surface(nb, 8, knots, 8, knots, 16, 4, &cp4[0][0][0], 4, 4, GL_MAP2_COLOR_4);
    n_end_surface(nb);
    printf("== vertex then normal\n");
    n_begin_surface(nb);
    n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_NORMAL);
    n_end_surface(nb);
    printf("== curve with colour\n");
    n_begin_curve(nb);
    n_curve(nb, 8, knots, 4, &cp4[0][0][0], 4, GL_MAP1_COLOR_4);
    n_curve(nb, 8, knots, 4, &cp4[0][0][0], 4, GL_MAP1_VERTEX_4);
    n_end_curve(nb);
    n_delete(nb);

    /* Errors, each on a fresh renderer. */
    GLfloat k9[18] = {0,0,0,0,0,0,0,0,0,1,1,1,1,1,1,1,1,1};
    GLfloat kd[8] = {0, 0, 0, 0, 1, 0.5, 1, 1};
    GLfloat ke[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    GLfloat kmul[9] = {0, 0, 0, 0, 0, 1, 1, 1, 1};
    static GLfloat cp9[9 * 9 * 3];
    for (int c = 0; c < 16; c++) {
        nb = n_new();
        n_callback(nb, GLU_ERROR, (_GLUfuncptr)nurbs_error);
        n_property(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
        n_property(nb, GLU_U_STEP, 2);
        n_property(nb, GLU_V_STEP, 2);
        printf("== error case %d\n", c);
        GLfloat *cp = &surface_cp[0][0][0];
        switch (c) {
        case 0: n_end_surface(nb); break;
        case 1: n_end_curve(nb); break;
        case 2: n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); break;
        case 3: n_curve(nb, 8, knots, 3, cp, 4, GL_MAP1_VERTEX_3); break;
        case 4: n_begin_surface(nb); n_surface(nb, 18, k9, 18, k9, 27, 3, cp9, 9, 9, GL_MAP2_VERTEX_3); n_end_surface(nb); break;
        case 5: n_begin_surface(nb); n_surface(nb, 2, knots, 2, knots, 3, 3, cp9, 1, 1, GL_MAP2_VERTEX_3); n_end_surface(nb); break;
        case 6: n_begin_surface(nb); n_surface(nb, 5, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_end_surface(nb); break;
        case 7: n_begin_surface(nb); n_surface(nb, 8, kd, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_end_surface(nb); break;
        case 8: n_begin_surface(nb); n_surface(nb, 8, ke, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_end_surface(nb); break;
        case 9: n_begin_surface(nb); n_surface(nb, 9, kmul, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_end_surface(nb); break;
        case 10: n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, 12345); n_end_surface(nb); break;
        case 11: n_begin_curve(nb); n_curve(nb, 18, k9, 3, cp9, 9, GL_MAP1_VERTEX_3); n_end_curve(nb); break;
        case 12: n_begin_curve(nb); n_curve(nb, 5, knots, 3, cp, 4, GL_MAP1_VERTEX_3); n_end_curve(nb); break;
        case 13: n_property(nb, 12345, 1); break;
        case 14: n_property(nb, GLU_SAMPLING_TOLERANCE, -1); break;
        case 15: n_property(nb, GLU_NURBS_MODE, 7); break;
        }
        n_delete(nb);
    }
}

static void ortho_view(int w, int h, float scale)
{
    gl_viewport[0] = 0; gl_viewport[1] = 0; gl_viewport[2] = w; gl_viewport[3] = h;
    GLfloat p[16] = {scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, -0.1f, 0, 0, 0, 0, 1};
    memcpy(gl_projection, p, sizeof p);
    GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    memcpy(gl_modelview, m, sizeof m);
}

/* GLU_PATH_LENGTH (the default): the Red Book surface.c scene at several
 * tolerances and window sizes, a two-piece surface, and curves of orders 2
 * to 6. */
static void scenario_nurbs_path(void)
{
    nurbs_syms();
    surface_points();
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLfloat km[9] = {0, 0, 0, 0, 0.5, 1, 1, 1, 1};
    static GLfloat cp5[7][5][3];
    for (int u = 0; u < 7; u++) for (int v = 0; v < 5; v++) {
        cp5[u][v][0] = u * 0.7f - 1.3f; cp5[u][v][1] = v * 0.6f - 1.1f; cp5[u][v][2] = (float)((u * 7 + v * 3) % 5) * 0.3f - 0.5f;
    }
    GLUnurbs *nb = n_new();
    n_callback(nb, GLU_ERROR, (_GLUfuncptr)nurbs_error);
    static const float tols[] = {25, 50, 15, 80};
    static const int sizes[][2] = {{500, 500}, {300, 200}};
    for (int t = 0; t < 4; t++)
        for (int z = 0; z < 2; z++) {
            surface_view(sizes[z][0], sizes[z][1]);
            n_property(nb, GLU_SAMPLING_TOLERANCE, tols[t]);
            printf("== surface.c tolerance %g view %dx%d\n", tols[t], sizes[z][0], sizes[z][1]);
            n_begin_surface(nb);
            n_surface(nb, 8, knots, 8, knots, 4 * 3, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
            n_end_surface(nb);
            printf("== two pieces\n");
            n_begin_surface(nb);
            n_surface(nb, 9, km, 8, knots, 15, 3, &cp5[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
            n_end_surface(nb);
            for (int order = 2; order <= 6; order++) {
                GLfloat kk[12];
                for (int i = 0; i < 2 * order; i++) kk[i] = i < order ? 0 : 1;
                printf("== curve order %d\n", order);
                n_begin_curve(nb);
                n_curve(nb, 2 * order, kk, 3, &cp5[0][0][0], order, GL_MAP1_VERTEX_3);
                n_end_curve(nb);
            }
        }
    /* Display modes, a rational surface with normals and texture
     * coordinates, a surface of orders 3 x 5, flat ones seen straight on. */
    static GLfloat cp4[4][4][4];
    for (int u = 0; u < 4; u++) for (int v = 0; v < 4; v++) for (int k = 0; k < 4; k++)
        cp4[u][v][k] = k == 3 ? 1.0f + 0.25f * ((u + v) % 3) : surface_cp[u][v][k % 3] * 0.5f;
    surface_view(500, 500);
    n_property(nb, GLU_SAMPLING_TOLERANCE, 30);
    for (int m = 0; m < 3; m++) {
        static const GLenum modes[] = {GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH, GLU_FILL};
        printf("== display mode %d\n", modes[m]);
        n_property(nb, GLU_DISPLAY_MODE, modes[m]);
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
        printf("== rational, normals, texture coordinates\n");
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_NORMAL);
        n_surface(nb, 8, knots, 8, knots, 16, 4, &cp4[0][0][0], 4, 4, GL_MAP2_TEXTURE_COORD_2);
        n_surface(nb, 8, knots, 8, knots, 16, 4, &cp4[0][0][0], 4, 4, GL_MAP2_VERTEX_4);
        n_end_surface(nb);
    }
    printf("== orders 3 x 5\n");
    GLfloat k3[6] = {0, 0, 0, 1, 1, 1}, k5[10] = {0, 0, 0, 0, 0, 1, 1, 1, 1, 1};
    n_begin_surface(nb);
    n_surface(nb, 6, k3, 10, k5, 15, 3, &cp5[0][0][0], 3, 5, GL_MAP2_VERTEX_3);
    n_end_surface(nb);
    n_delete(nb);
    static GLfloat flat[4][4][3], tr[4][4][3];
    for (int u = 0; u < 4; u++) for (int v = 0; v < 4; v++) {
        flat[u][v][0] = 2.0f * (u - 1.5f); flat[u][v][1] = 2.0f * (v - 1.5f); flat[u][v][2] = 0;
        tr[u][v][0] = 2.0f * (v - 1.5f); tr[u][v][1] = 2.0f * (u - 1.5f); tr[u][v][2] = 0;
    }
    float scales[] = {0.25f, 0.1f, 0.3f};
    int views[][2] = {{500, 400}, {500, 500}};
    for (int z = 0; z < 2; z++) for (int i = 0; i < 3; i++) for (int k = 0; k < 2; k++) {
        ortho_view(views[z][0], views[z][1], scales[i]);
        nb = n_new();
        n_property(nb, GLU_SAMPLING_TOLERANCE, 25);
        printf("== %s view %dx%d scale %g\n", k ? "transposed" : "flat", views[z][0], views[z][1], scales[i]);
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, knots, 4 * 3, 3, k ? &tr[0][0][0] : &flat[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
        n_delete(nb);
    }
}




/* Measurement scenarios (no test compares them; kept to work out what is
 * still different, see glu/src/nurbs.rs): a flat patch swept through the
 * path-length counts' rounding boundaries, patches big enough to be split,
 * trim.c, and the parametric-error and object-space methods. */
static void scenario_nurbs_sweep(void)
{
    nurbs_syms();
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    static GLfloat flat[4][4][3];
    for (int u = 0; u < 4; u++) for (int v = 0; v < 4; v++) {
        flat[u][v][0] = 2.0f * (u - 1.5f); flat[u][v][1] = 2.0f * (v - 1.5f); flat[u][v][2] = 0;
    }
    for (int i = 1; i <= 160; i++) {
        float scale = i / 480.0f; /* b = 60 * scale = i / 8 */
        ortho_view(500, 500, scale);
        GLUnurbs *nb = n_new();
        n_property(nb, GLU_SAMPLING_TOLERANCE, 25);
        printf("== b %g\n", i / 8.0);
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, knots, 4 * 3, 3, &flat[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
        n_delete(nb);
    }
}

static void scenario_nurbs_split(void)
{
    nurbs_syms();
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    static GLfloat flat[4][4][3];
    for (int u = 0; u < 4; u++) for (int v = 0; v < 4; v++) {
        flat[u][v][0] = 2.0f * (u - 1.5f); flat[u][v][1] = 2.0f * (v - 1.5f); flat[u][v][2] = 0;
    }
    static const float bs[] = {20, 40, 45, 48, 49.5, 50.5, 52, 60, 80, 110};
    for (int i = 0; i < 10; i++) for (int j = 0; j < 10; j++) {
        ortho_view(500, 500, 1);
        gl_projection[0] = bs[i] / 60.0f; gl_projection[5] = bs[j] / 60.0f;
        GLUnurbs *nb = n_new();
        n_property(nb, GLU_SAMPLING_TOLERANCE, 25);
        printf("== bu %g bv %g\n", bs[i], bs[j]);
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, knots, 4 * 3, 3, &flat[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
        n_delete(nb);
    }
}

static void scenario_nurbs_split2(void)
{
    nurbs_syms();
    surface_points();
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    static GLfloat flat[4][4][3];
    for (int u = 0; u < 4; u++) for (int v = 0; v < 4; v++) {
        flat[u][v][0] = 2.0f * (u - 1.5f); flat[u][v][1] = 2.0f * (v - 1.5f); flat[u][v][2] = 0;
    }
    static const float steps[][2] = {{100, 100}, {1000, 100}, {100, 1000}, {60, 100}, {100, 60}};
    for (int k = 0; k < 5; k++) for (int t = 0; t < 3; t++) {
        static const float tols[] = {10, 15, 20};
        surface_view(500, 500);
        GLUnurbs *nb = n_new();
        n_property(nb, GLU_SAMPLING_TOLERANCE, tols[t]);
        n_property(nb, GLU_U_STEP, steps[k][0]);
        n_property(nb, GLU_V_STEP, steps[k][1]);
        printf("== surface.c steps %g %g tol %g\n", steps[k][0], steps[k][1], tols[t]);
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, knots, 4 * 3, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
        ortho_view(500, 500, 1);
        gl_projection[0] = 40 / 60.0f; gl_projection[5] = 20 / 60.0f;
        printf("== flat 40 20 steps %g %g tol %g\n", steps[k][0], steps[k][1], tols[t]);
        n_property(nb, GLU_SAMPLING_TOLERANCE, 25);
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, knots, 4 * 3, 3, &flat[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
        n_delete(nb);
    }
}

/* The Red Book's trim.c: the surface.c hill trimmed by the domain's edge
 * (a piecewise-linear loop) and a hole made of a NURBS curve and a
 * piecewise-linear one. */
static void scenario_nurbs_trim(void)
{
    nurbs_syms();
    surface_points();
    surface_view(500, 500);
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    GLfloat curve[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
    GLfloat pwl[3][2] = {{0.75f, 0.5f}, {0.5f, 0.25f}, {0.25f, 0.5f}};
    GLUnurbs *nb = n_new();
    n_callback(nb, GLU_ERROR, (_GLUfuncptr)nurbs_error);
    n_property(nb, GLU_SAMPLING_TOLERANCE, 25.0);
    printf("== trim.c\n");
    n_begin_surface(nb);
    n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    n_begin_trim(nb);
    n_pwl(nb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
    n_end_trim(nb);
    n_begin_trim(nb);
    n_curve(nb, 8, knots, 2, &curve[0][0], 4, GLU_MAP1_TRIM_2);
    n_pwl(nb, 3, &pwl[0][0], 2, GLU_MAP1_TRIM_2);
    n_end_trim(nb);
    n_end_surface(nb);
    printf("== only the edge loop\n");
    n_begin_surface(nb);
    n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    n_begin_trim(nb);
    n_pwl(nb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
    n_end_trim(nb);
    n_end_surface(nb);
    n_delete(nb);
}

static void GLAPIENTRY nb_begin(GLenum m) { printf("cb begin 0x%x\n", m); }
static void GLAPIENTRY nb_vertex(GLfloat *v) { printf("cb v %08x %08x %08x\n", bits(v[0]), bits(v[1]), bits(v[2])); }
static void GLAPIENTRY nb_normal(GLfloat *v) { printf("cb n %08x %08x %08x\n", bits(v[0]), bits(v[1]), bits(v[2])); }
static void GLAPIENTRY nb_tex(GLfloat *v) { printf("cb t %08x %08x\n", bits(v[0]), bits(v[1])); }
static void GLAPIENTRY nb_end(void) { printf("cb end\n"); }

static void scenario_nurbs_tess(void)
{
    nurbs_syms();
    surface_points();
    surface_view(500, 500);
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLUnurbs *nb = n_new();
    n_property(nb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    n_callback(nb, GLU_NURBS_BEGIN, (_GLUfuncptr)nb_begin);
    n_callback(nb, GLU_NURBS_VERTEX, (_GLUfuncptr)nb_vertex);
    n_callback(nb, GLU_NURBS_NORMAL, (_GLUfuncptr)nb_normal);
    n_callback(nb, GLU_NURBS_TEXTURE_COORD, (_GLUfuncptr)nb_tex);
    n_callback(nb, GLU_NURBS_END, (_GLUfuncptr)nb_end);
    n_property(nb, GLU_SAMPLING_TOLERANCE, 80.0);
    printf("== tessellator surface\n");
    n_begin_surface(nb);
    n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    n_end_surface(nb);
    printf("== tessellator curve\n");
    n_begin_curve(nb);
    n_curve(nb, 8, knots, 3, &surface_cp[0][0][0], 4, GL_MAP1_VERTEX_3);
    n_end_curve(nb);
    static GLfloat flat[4][4][3], tr[4][4][3];
    for (int u = 0; u < 4; u++) for (int v = 0; v < 4; v++) {
        flat[u][v][0] = 2.0f * (u - 1.5f); flat[u][v][1] = 2.0f * (v - 1.5f); flat[u][v][2] = 0;
        tr[u][v][0] = 2.0f * (v - 1.5f); tr[u][v][1] = 2.0f * (u - 1.5f); tr[u][v][2] = 0;
    }
    for (int k = 0; k < 2; k++) {
        ortho_view(500, 400, 0.1f);
        printf("== tessellator %s\n", k ? "transposed" : "flat");
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, knots, 12, 3, k ? &tr[0][0][0] : &flat[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
    }
    printf("== tessellator dd 2 3\n");
    n_property(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    n_property(nb, GLU_U_STEP, 2);
    n_property(nb, GLU_V_STEP, 3);
    n_begin_surface(nb);
    n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    n_end_surface(nb);
    printf("== tessellator dd\n");
    n_property(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    n_property(nb, GLU_U_STEP, 3);
    n_property(nb, GLU_V_STEP, 2);
    n_begin_surface(nb);
    n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    n_end_surface(nb);
    n_delete(nb);
}

/* B-splines of several knot vectors: the Bezier pieces' control points. */
static void scenario_nurbs_knots(void)
{
    nurbs_syms();
    static GLfloat cp[12][3];
    for (int i = 0; i < 12; i++) { cp[i][0] = i * 0.7f - 2; cp[i][1] = (float)((i * 7) % 5) * 0.6f - 1.1f; cp[i][2] = (float)((i * 3) % 4) * 0.45f - 0.7f; }
    static GLfloat knots[][16] = {
        {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4},
        {0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 8, 8, 8},
        {0, 0, 0, 1, 2, 3, 4, 5, 5, 5},
        {0, 0, 0, 0, 0.3f, 0.7f, 1, 1, 1, 1},
        {0, 0, 0, 0, 0.5f, 0.5f, 1, 1, 1, 1},
        {0, 1, 2, 3, 4, 5, 6, 7, 8, 9},
        {-1, -1, -1, 0.25f, 0.5f, 0.5f, 2, 3, 3, 3},
        {0, 0, 1, 2, 3, 3},
    };
    static const int counts[] = {11, 15, 10, 10, 10, 10, 10, 6};
    static const int orders[] = {4, 4, 3, 4, 4, 4, 3, 2};
    GLUnurbs *nb = n_new();
    n_callback(nb, GLU_ERROR, (_GLUfuncptr)nurbs_error);
    n_property(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    n_property(nb, GLU_U_STEP, 2);
    for (int k = 0; k < 8; k++) {
        printf("== knots %d\n", k);
        n_begin_curve(nb);
        n_curve(nb, counts[k], knots[k], 3, &cp[0][0], orders[k], GL_MAP1_VERTEX_3);
        n_end_curve(nb);
    }
    /* Surfaces: every pair of the first knot vectors, rational too. */
    static GLfloat net[15][15][4];
    for (int i = 0; i < 15; i++) for (int j = 0; j < 15; j++) {
        net[i][j][0] = i * 0.35f - 1.2f; net[i][j][1] = j * 0.4f - 1.3f;
        net[i][j][2] = (float)((i * 5 + j * 3) % 7) * 0.21f - 0.6f; net[i][j][3] = 1.0f + (float)((i + 2 * j) % 3) * 0.3f;
    }
    for (int a = 0; a < 8; a++) for (int b = 0; b < 8; b += 3) {
        printf("== surface knots %d x %d\n", a, b);
        n_begin_surface(nb);
        n_surface(nb, counts[a], knots[a], counts[b], knots[b], 15 * 4, 4, &net[0][0][0], orders[a], orders[b],
                  (a + b) % 2 ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3);
        n_end_surface(nb);
    }
    n_delete(nb);
}

/* Properties: each value on a fresh renderer, with the value read back. */
static void scenario_nurbs_props(void)
{
    nurbs_syms();
    static const GLenum props[] = {GLU_AUTO_LOAD_MATRIX, GLU_CULLING, GLU_PARAMETRIC_TOLERANCE, GLU_SAMPLING_TOLERANCE,
        GLU_DISPLAY_MODE, GLU_SAMPLING_METHOD, GLU_U_STEP, GLU_V_STEP, GLU_NURBS_MODE, 12345};
    static const float values[] = {-1, 0, 0.5f, 1, 2, 7, 100012, 100240, 100241, 100215, 100216, 100217, 100208, 100209,
        100161, 100162, 1e30f};
    for (size_t p = 0; p < sizeof props / sizeof *props; p++)
        for (size_t v = 0; v < sizeof values / sizeof *values; v++) {
            GLUnurbs *nb = n_new();
            n_callback(nb, GLU_ERROR, (_GLUfuncptr)nurbs_error);
            printf("set %d %g:", props[p], values[v]);
            fflush(stdout);
            n_property(nb, props[p], values[v]);
            GLfloat got = -7;
            n_get(nb, props[p], &got);
            printf(" get %g\n", got);
            n_delete(nb);
        }
}

/* Call sequences, each on a fresh renderer (SGI's answers depend on the
 * state a previous mistake left). */
static void scenario_nurbs_sequences(void)
{
    nurbs_syms();
    surface_points();
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLfloat *cp = &surface_cp[0][0][0];
    GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    GLfloat tk[4] = {0, 0, 1, 1};
    GLfloat tc[2][2] = {{0.2f, 0.2f}, {0.8f, 0.2f}};
    for (int c = 0; c < 24; c++) {
        GLUnurbs *nb = n_new();
        n_callback(nb, GLU_ERROR, (_GLUfuncptr)nurbs_error);
        n_property(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
        n_property(nb, GLU_U_STEP, 2);
        n_property(nb, GLU_V_STEP, 2);
        printf("== sequence %d\n", c);
        switch (c) {
        case 0: n_begin_trim(nb); break;
        case 1: n_end_trim(nb); break;
        case 2: n_begin_surface(nb); n_end_surface(nb); break;
        case 3: n_begin_curve(nb); n_end_curve(nb); break;
        case 4: n_begin_surface(nb); n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_end_surface(nb); break;
        case 5: n_begin_curve(nb); n_begin_curve(nb); n_curve(nb, 8, knots, 3, cp, 4, GL_MAP1_VERTEX_3); n_end_curve(nb); break;
        case 6: n_begin_surface(nb); n_begin_curve(nb); n_end_curve(nb); n_end_surface(nb); break;
        case 7: n_begin_curve(nb); n_begin_surface(nb); n_end_surface(nb); n_end_curve(nb); break;
        case 8: n_begin_surface(nb); n_end_curve(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_end_surface(nb); break;
        case 9: n_begin_curve(nb); n_end_surface(nb); n_curve(nb, 8, knots, 3, cp, 4, GL_MAP1_VERTEX_3); n_end_curve(nb); break;
        case 10: n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_begin_trim(nb); n_end_surface(nb); break;
        case 11: n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_end_trim(nb); n_end_surface(nb); break;
        case 12: n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_pwl(nb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2); n_end_surface(nb); break;
        case 13: n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_begin_trim(nb); n_begin_trim(nb); n_pwl(nb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2); n_end_trim(nb); n_end_surface(nb); break;
        case 14: n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_begin_trim(nb); n_end_trim(nb); n_end_surface(nb); break;
        case 15: n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_begin_trim(nb); n_curve(nb, 8, knots, 3, cp, 4, GL_MAP1_VERTEX_3); n_end_trim(nb); n_end_surface(nb); break;
        case 16: n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_begin_trim(nb); n_pwl(nb, 5, &edge[0][0], 2, GL_MAP1_VERTEX_3); n_end_trim(nb); n_end_surface(nb); break;
        case 17: n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_begin_trim(nb); n_curve(nb, 4, tk, 2, &tc[0][0], 2, GLU_MAP1_TRIM_2); n_end_trim(nb); n_end_surface(nb); break;
        case 18: break; /* a trim curve in gluBeginCurve: SGI draws it as map 0x8 (not reproduced) */
        case 19: n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_NORMAL); n_end_surface(nb); break;
        case 20: break; /* a curve of a normal map alone: SGI's count differs from the vertex rule (not reproduced) */
        case 21: n_curve(nb, 8, knots, 3, cp, 4, GL_MAP1_VERTEX_3); n_curve(nb, 8, knots, 3, cp, 4, GL_MAP1_VERTEX_3); break;
        case 22: n_end_surface(nb); n_end_surface(nb); n_begin_surface(nb); n_surface(nb, 8, knots, 8, knots, 12, 3, cp, 4, 4, GL_MAP2_VERTEX_3); n_end_surface(nb); break;
        case 23: n_pwl(nb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2); break;
        }
        n_delete(nb);
    }
}

static void scenario_nurbs_methods(void)
{
    nurbs_syms();
    surface_points();
    surface_view(500, 500);
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    static const GLenum methods[] = {GLU_PARAMETRIC_ERROR, GLU_OBJECT_PATH_LENGTH, GLU_OBJECT_PARAMETRIC_ERROR};
    for (int m = 0; m < 3; m++) {
        GLUnurbs *nb = n_new();
        n_property(nb, GLU_SAMPLING_METHOD, methods[m]);
        if (methods[m] == GLU_OBJECT_PATH_LENGTH) n_property(nb, GLU_SAMPLING_TOLERANCE, 0.5f);
        printf("== method %d\n", methods[m]);
        n_begin_surface(nb);
        n_surface(nb, 8, knots, 8, knots, 12, 3, &surface_cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        n_end_surface(nb);
        n_begin_curve(nb);
        n_curve(nb, 8, knots, 12, &surface_cp[0][0][0], 4, GL_MAP1_VERTEX_3);
        n_end_curve(nb);
        n_delete(nb);
    }
}

int main(int argc, char **argv)
{
    if (argc != 3) { fprintf(stderr, "usage: record <libGLU.so> <scenario>\n"); return 2; }
    glu = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!glu) { fprintf(stderr, "dlopen %s: %s\n", argv[1], dlerror()); return 2; }
    const char *s = argv[2];
    if (!strcmp(s, "scale")) scenario_scale();
    else if (!strcmp(s, "build1d")) scenario_build(1);
    else if (!strcmp(s, "build2d")) scenario_build(2);
    else if (!strcmp(s, "levels")) scenario_levels();
    else if (!strcmp(s, "build3d")) scenario_build3d();
    else if (!strcmp(s, "abuse")) scenario_abuse();
    else if (!strcmp(s, "quadrics")) scenario_quadrics();
    else if (!strcmp(s, "tess")) scenario_tess();
    else if (!strcmp(s, "tess_abuse")) scenario_tess_abuse();
    else if (!strcmp(s, "tess_regions")) scenario_tess_regions();
    else if (!strcmp(s, "nurbs")) scenario_nurbs();
    else if (!strcmp(s, "nurbs_path")) scenario_nurbs_path();
    else if (!strcmp(s, "nurbs_sweep")) scenario_nurbs_sweep();
    else if (!strcmp(s, "nurbs_split")) scenario_nurbs_split();
    else if (!strcmp(s, "nurbs_split2")) scenario_nurbs_split2();
    else if (!strcmp(s, "nurbs_trim")) scenario_nurbs_trim();
    else if (!strcmp(s, "nurbs_tess")) scenario_nurbs_tess();
    else if (!strcmp(s, "nurbs_knots")) scenario_nurbs_knots();
    else if (!strcmp(s, "nurbs_props")) scenario_nurbs_props();
    else if (!strcmp(s, "nurbs_sequences")) scenario_nurbs_sequences();
    else if (!strcmp(s, "nurbs_methods")) scenario_nurbs_methods();
    else { fprintf(stderr, "unknown scenario %s\n", s); return 2; }
    return 0;
}
