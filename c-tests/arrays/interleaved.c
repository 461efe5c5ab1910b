/* glInterleavedArrays in seven of its formats, one cell each, drawn with
 * glDrawArrays; glGetPointerv and the strides it sets are checked. The
 * formats with texture coordinates or normals only show their colour and
 * position (no texturing or lighting in these cells). */
#include "harness.h"
#include <stddef.h>

TEST_SIZE(256, 128);

typedef struct { GLubyte c[4]; GLfloat v[2]; } C4UB_V2F;
typedef struct { GLfloat c[3]; GLfloat v[3]; } C3F_V3F;
typedef struct { GLfloat c[4]; GLfloat n[3]; GLfloat v[3]; } C4F_N3F_V3F;
typedef struct { GLfloat t[2]; GLubyte c[4]; GLfloat v[3]; } T2F_C4UB_V3F;
typedef struct { GLfloat t[4]; GLfloat c[4]; GLfloat n[3]; GLfloat v[4]; } T4F_C4F_N3F_V4F;
typedef struct { GLfloat t[2]; GLfloat c[3]; GLfloat v[3]; } T2F_C3F_V3F;

/* Cell origin (pixels) of cell k in a 4 × 2 layout. */
static float cx(int k) { return (float)(k % 4) * 64.0f; }
static float cy(int k) { return (float)(k / 4) * 64.0f; }

void scene(void)
{
    static GLfloat v2f[4][2];
    static C4UB_V2F a[3];
    static C3F_V3F b[4];
    static C4F_N3F_V3F d[3];
    static T2F_C4UB_V3F e[4];
    static T4F_C4F_N3F_V4F f[3];
    static T2F_C3F_V3F g[6];
    GLvoid *p;
    GLint s;
    int i;

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    /* 0: GL_V2F, current colour. */
    for (i = 0; i < 4; i++) { v2f[i][0] = cx(0) + 8.5f + 47.0f * (i == 1 || i == 2); v2f[i][1] = cy(0) + 6.25f + 50.0f * (i >= 2); }
    glColor3f(1.0f, 0.5f, 0.0f);
    glInterleavedArrays(GL_V2F, 0, v2f);
    glDrawArrays(GL_QUADS, 0, 4);
    CHECK(!glIsEnabled(GL_COLOR_ARRAY), "GL_V2F disables the colour array");

    /* 1: GL_C4UB_V2F. */
    for (i = 0; i < 3; i++) {
        a[i].c[0] = i == 0 ? 255 : 0; a[i].c[1] = i == 1 ? 255 : 0; a[i].c[2] = i == 2 ? 255 : 0; a[i].c[3] = 255;
    }
    a[0].v[0] = cx(1) + 5.3f; a[0].v[1] = cy(1) + 4.1f;
    a[1].v[0] = cx(1) + 60.2f; a[1].v[1] = cy(1) + 12.7f;
    a[2].v[0] = cx(1) + 22.9f; a[2].v[1] = cy(1) + 59.6f;
    glInterleavedArrays(GL_C4UB_V2F, 0, a);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &s);
    CHECK(s == 12, "GL_C4UB_V2F stride %d", s);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)a[0].v, "GL_C4UB_V2F vertex pointer");

    /* 2: GL_C3F_V3F, a fan with a given stride equal to the struct. */
    for (i = 0; i < 4; i++) {
        b[i].c[0] = 0.25f * i; b[i].c[1] = 1.0f - 0.25f * i; b[i].c[2] = 0.5f;
        b[i].v[0] = cx(2) + 32.0f + (i == 0 ? 0.0f : 26.0f * (i == 1 ? 1.0f : i == 2 ? 0.1f : -0.9f));
        b[i].v[1] = cy(2) + 32.0f + (i == 0 ? 0.0f : 26.0f * (i == 1 ? 0.2f : i == 2 ? 1.0f : -0.7f));
        b[i].v[2] = 0.0f;
    }
    glInterleavedArrays(GL_C3F_V3F, sizeof(C3F_V3F), b);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);

    /* 3: GL_C4F_N3F_V3F. */
    for (i = 0; i < 3; i++) {
        d[i].c[0] = 1.0f; d[i].c[1] = 0.3f * i; d[i].c[2] = 1.0f - 0.4f * i; d[i].c[3] = 1.0f;
        d[i].n[0] = 0.0f; d[i].n[1] = 0.0f; d[i].n[2] = 1.0f;
        d[i].v[2] = 0.0f;
    }
    d[0].v[0] = cx(3) + 3.5f; d[0].v[1] = cy(3) + 60.5f;
    d[1].v[0] = cx(3) + 10.2f; d[1].v[1] = cy(3) + 2.2f;
    d[2].v[0] = cx(3) + 61.0f; d[2].v[1] = cy(3) + 30.4f;
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, d);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glGetPointerv(GL_NORMAL_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)d[0].n, "GL_C4F_N3F_V3F normal pointer");
    CHECK(glIsEnabled(GL_NORMAL_ARRAY), "GL_C4F_N3F_V3F enables the normal array");

    /* 4: GL_T2F_C4UB_V3F, a quad strip. */
    for (i = 0; i < 4; i++) {
        e[i].t[0] = 0.0f; e[i].t[1] = 0.0f;
        e[i].c[0] = 60 * i; e[i].c[1] = 255 - 60 * i; e[i].c[2] = 200; e[i].c[3] = 255;
        e[i].v[0] = cx(4) + 6.0f + 50.0f * (i / 2); e[i].v[1] = cy(4) + 8.0f + 44.0f * (i % 2) + 3.0f * i; e[i].v[2] = 0.0f;
    }
    glInterleavedArrays(GL_T2F_C4UB_V3F, 0, e);
    glDrawArrays(GL_QUAD_STRIP, 0, 4);
    CHECK(glIsEnabled(GL_TEXTURE_COORD_ARRAY), "GL_T2F_C4UB_V3F enables texture coordinates");

    /* 5: GL_T4F_C4F_N3F_V4F with w = 2 (positions doubled in the array). */
    for (i = 0; i < 3; i++) {
        int c;
        for (c = 0; c < 4; c++) f[i].t[c] = 0.0f;
        f[i].c[0] = i == 2; f[i].c[1] = 1.0f; f[i].c[2] = i == 0; f[i].c[3] = 1.0f;
        f[i].n[0] = 0.0f; f[i].n[1] = 0.0f; f[i].n[2] = 1.0f;
        f[i].v[2] = 0.0f; f[i].v[3] = 2.0f;
    }
    f[0].v[0] = 2.0f * (cx(5) + 4.0f); f[0].v[1] = 2.0f * (cy(5) + 4.0f);
    f[1].v[0] = 2.0f * (cx(5) + 59.0f); f[1].v[1] = 2.0f * (cy(5) + 20.0f);
    f[2].v[0] = 2.0f * (cx(5) + 30.0f); f[2].v[1] = 2.0f * (cy(5) + 58.0f);
    glInterleavedArrays(GL_T4F_C4F_N3F_V4F, 0, f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glGetIntegerv(GL_COLOR_ARRAY_STRIDE, &s);
    CHECK(s == 60, "GL_T4F_C4F_N3F_V4F stride %d", s);

    /* 6: GL_T2F_C3F_V3F as lines. */
    for (i = 0; i < 6; i++) {
        g[i].t[0] = g[i].t[1] = 0.0f;
        g[i].c[0] = 1.0f; g[i].c[1] = 1.0f - 0.15f * i; g[i].c[2] = 0.15f * i;
        g[i].v[0] = cx(6) + 4.5f + 10.0f * i; g[i].v[1] = cy(6) + 5.5f + (i % 2 ? 50.0f : 0.0f); g[i].v[2] = 0.0f;
    }
    glInterleavedArrays(GL_T2F_C3F_V3F, 0, g);
    glDrawArrays(GL_LINE_STRIP, 0, 6);

    /* 7: GL_C4UB_V3F with a stride larger than the element (every other vertex). */
    {
        static struct { GLubyte c[4]; GLfloat v[3]; GLfloat pad[2]; } h[4];
        for (i = 0; i < 4; i++) {
            h[i].c[0] = 255; h[i].c[1] = 255 * (i & 1); h[i].c[2] = 255 * (i >> 1); h[i].c[3] = 255;
            h[i].v[0] = cx(7) + 10.0f + 40.0f * (i & 1) + 5.0f * (i >> 1); h[i].v[1] = cy(7) + 10.0f + 40.0f * (i >> 1); h[i].v[2] = 0.0f;
        }
        glInterleavedArrays(GL_C4UB_V3F, sizeof h[0], h);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}
