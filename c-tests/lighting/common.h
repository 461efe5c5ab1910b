/* Shared by the lighting tests: tessellated geometry with normals, laid out
 * in cells of the window, under a perspective projection (so eye positions
 * vary and Gouraud interpolation across many small triangles is exercised).
 * Each cell is its own viewport; the sphere or sheet sits at eye z = -5. */
#ifndef LIGHTING_COMMON_H
#define LIGHTING_COMMON_H
#include <math.h>
#include <stddef.h>
#include "harness.h"

#define PI_F 3.14159265358979f

/* Selects cell (i, j) of a cols x rows layout and a frustum looking down -z. */
static inline void cell(int i, int j, int cols, int rows)
{
    int w = harness_get_width() / cols, h = harness_get_height() / rows;
    glViewport(i * w, j * h, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 3.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static inline void begin_scene(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
}

/* A sphere of radius r centred at (0,0,-5) in the current modelview, as
 * triangle strips; colour_fn (if not NULL) sets a colour per vertex. */
static inline void sphere_at(float cx, float cy, float cz, float r, int slices, int stacks,
                      void (*colour_fn)(float u, float v))
{
    for (int j = 0; j < stacks; j++) {
        float t0 = PI_F * j / stacks, t1 = PI_F * (j + 1) / stacks;
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= slices; i++) {
            float p = 2.0f * PI_F * i / slices;
            for (int k = 0; k < 2; k++) {
                float t = k ? t0 : t1;
                float x = sinf(t) * cosf(p), y = cosf(t), z = sinf(t) * sinf(p);
                if (colour_fn) colour_fn((float)i / slices, t / PI_F);
                glNormal3f(x, y, z);
                glVertex3f(cx + r * x, cy + r * y, cz + r * z);
            }
        }
        glEnd();
    }
}

static inline void sphere(void (*colour_fn)(float u, float v))
{
    sphere_at(0.0f, 0.0f, -5.0f, 1.4f, 24, 16, colour_fn);
}

/* A flat n x n grid of triangles in the plane z = z0, x, y in [-s, s],
 * normal (nx, ny, nz) at every vertex; colour_fn as for sphere_at. */
static inline void grid(float s, float z0, int n, float nx, float ny, float nz,
                 void (*colour_fn)(float u, float v))
{
    for (int j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= n; i++) {
            for (int k = 0; k < 2; k++) {
                float u = (float)i / n, v = (float)(j + 1 - k) / n;
                if (colour_fn) colour_fn(u, v);
                glNormal3f(nx, ny, nz);
                glVertex3f(-s + 2 * s * u, -s + 2 * s * v, z0);
            }
        }
        glEnd();
    }
}

static inline void light4(GLenum light, GLenum pname, float a, float b, float c, float d)
{
    float v[4] = {a, b, c, d};
    glLightfv(light, pname, v);
}

static inline void material4(GLenum face, GLenum pname, float a, float b, float c, float d)
{
    float v[4] = {a, b, c, d};
    glMaterialfv(face, pname, v);
}

static inline void rainbow(float u, float v)
{
    glColor4f(0.5f + 0.5f * sinf(6.0f * u), 0.5f + 0.5f * cosf(5.0f * v), u * v, 0.5f + 0.5f * u);
}
#endif
