/* GLU polygon tessellation, as the Red Book's tess.c uses it: the callbacks
 * are glBegin, glVertex3dv and glEnd themselves (or a vertex callback that
 * sets the colour too), and a combine callback makes the crossing vertices.
 *   lower left:  a rectangle with a triangular hole (two contours, ODD);
 *   lower right: a self-intersecting star, GLU_TESS_WINDING_POSITIVE;
 *   upper left:  smooth-coloured convex polygons (one counter-clockwise,
 *                one clockwise with the normal given as +z): SGI's fan path,
 *                so the GL calls are the same with either GLU;
 *   upper right: two overlapping squares: the outline (BOUNDARY_ONLY,
 *                NONZERO) as line loops over their intersection (ABS_GEQ_TWO).
 * Flat colours where the GLUs' triangles may differ: any triangulation of
 * the region covers the same pixels.
 *
 * GLU is loaded with dlopen so both builds link only their GL: over fixedgl
 * it is fixedgl's libGLU.so (beside libfixedgl.so, where cargo builds both),
 * over Mesa the system's (SGI's) libGLU.so.1.
 * fixedgl-test: coverage-cap=0% diff-cap=0% */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/glu.h>
#include "harness.h"
TEST_SIZE(256, 256);

typedef void (*fn)(void);
static GLUtesselator *(*new_tess)(void);
static void (*delete_tess)(GLUtesselator *);
static void (*tess_callback)(GLUtesselator *, GLenum, fn);
static void (*tess_property)(GLUtesselator *, GLenum, GLdouble);
static void (*tess_normal)(GLUtesselator *, GLdouble, GLdouble, GLdouble);
static void (*begin_polygon)(GLUtesselator *, void *);
static void (*begin_contour)(GLUtesselator *);
static void (*tess_vertex)(GLUtesselator *, GLdouble *, void *);
static void (*end_contour)(GLUtesselator *);
static void (*end_polygon)(GLUtesselator *);

/* fixedgl's libGLU.so when the GL is fixedgl, else the system's. */
static void *open_glu(void)
{
    if (harness_is_fixedgl()) {
        Dl_info info;
        char real[PATH_MAX], path[PATH_MAX + 16];
        void *gl_begin = dlsym(RTLD_DEFAULT, "glBegin");
        CHECK(gl_begin && dladdr(gl_begin, &info) && realpath(info.dli_fname, real), "where is fixedgl's libGL?");
        char *slash = strrchr(real, '/');
        if (!slash) return NULL;
        *slash = 0;
        snprintf(path, sizeof path, "%s/libGLU.so", real);
        void *glu = dlopen(path, RTLD_NOW);
        CHECK(glu != NULL, "dlopen %s: %s", path, dlerror());
        return glu;
    }
    void *glu = dlopen("libGLU.so.1", RTLD_NOW);
    CHECK(glu != NULL, "dlopen libGLU.so.1: %s", dlerror());
    return glu;
}

/* Vertices: position then colour, as in tess.c. */
static GLdouble pool[64][6];
static int pool_used;

static void vertex_with_colour(void *p)
{
    const GLdouble *v = p;
    glColor3dv(v + 3);
    glVertex3dv(v);
}

static void combine(GLdouble coords[3], void *data[4], GLfloat weight[4], void **out)
{
    GLdouble *v = pool[pool_used++ % 64];
    v[0] = coords[0]; v[1] = coords[1]; v[2] = coords[2];
    for (int i = 3; i < 6; i++) {
        v[i] = 0;
        for (int k = 0; k < 4; k++)
            if (data[k]) v[i] += weight[k] * ((GLdouble *)data[k])[i];
    }
    *out = v;
}

static void contour(GLUtesselator *t, const double (*p)[2], int n, double x0, double y0, double scale)
{
    begin_contour(t);
    for (int i = 0; i < n; i++) {
        GLdouble *v = pool[pool_used++ % 64];
        v[0] = x0 + scale * p[i][0]; v[1] = y0 + scale * p[i][1]; v[2] = 0;
        v[3] = (i % 3 == 0); v[4] = (i % 3 == 1); v[5] = (i % 3 == 2) ? 1.0 : 0.3;
        tess_vertex(t, v, v);
    }
    end_contour(t);
}

void scene(void)
{
    void *glu = open_glu();
    if (!glu) return;
    new_tess = (GLUtesselator *(*)(void))dlsym(glu, "gluNewTess");
    delete_tess = (void (*)(GLUtesselator *))dlsym(glu, "gluDeleteTess");
    tess_callback = (void (*)(GLUtesselator *, GLenum, fn))dlsym(glu, "gluTessCallback");
    tess_property = (void (*)(GLUtesselator *, GLenum, GLdouble))dlsym(glu, "gluTessProperty");
    tess_normal = (void (*)(GLUtesselator *, GLdouble, GLdouble, GLdouble))dlsym(glu, "gluTessNormal");
    begin_polygon = (void (*)(GLUtesselator *, void *))dlsym(glu, "gluTessBeginPolygon");
    begin_contour = (void (*)(GLUtesselator *))dlsym(glu, "gluTessBeginContour");
    tess_vertex = (void (*)(GLUtesselator *, GLdouble *, void *))dlsym(glu, "gluTessVertex");
    end_contour = (void (*)(GLUtesselator *))dlsym(glu, "gluTessEndContour");
    end_polygon = (void (*)(GLUtesselator *))dlsym(glu, "gluTessEndPolygon");
    CHECK(new_tess && delete_tess && tess_callback && tess_property && tess_normal && begin_polygon &&
          begin_contour && tess_vertex && end_contour && end_polygon, "libGLU lacks a tessellation entry point");
    if (!(new_tess && delete_tess && tess_callback && tess_property && tess_normal && begin_polygon &&
          begin_contour && tess_vertex && end_contour && end_polygon)) return;

    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glShadeModel(GL_FLAT);

    GLUtesselator *t = new_tess();
    tess_callback(t, GLU_TESS_BEGIN, (fn)glBegin);
    tess_callback(t, GLU_TESS_VERTEX, (fn)glVertex3dv);
    tess_callback(t, GLU_TESS_END, (fn)glEnd);
    tess_callback(t, GLU_TESS_COMBINE, (fn)combine);

    /* A rectangle with a triangular hole (tess.c's first object). */
    static const double rect[4][2] = {{50, 50}, {200, 50}, {200, 200}, {50, 200}};
    static const double hole[3][2] = {{75, 75}, {125, 175}, {175, 75}};
    glColor3f(0.9f, 0.7f, 0.2f);
    begin_polygon(t, NULL);
    contour(t, rect, 4, -12.3, -12.6, 0.6);
    contour(t, hole, 3, -12.3, -12.6, 0.6);
    end_polygon(t);

    /* The self-intersecting star (tess.c's second object), POSITIVE. */
    static const double star[5][2] = {{250, 50}, {325, 200}, {400, 50}, {250, 150}, {400, 150}};
    tess_property(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
    glColor3f(0.3f, 0.8f, 0.9f);
    begin_polygon(t, NULL);
    contour(t, star, 5, -61.2, -15.7, 0.75);
    end_polygon(t);

    /* Smooth convex polygons through the fan path. */
    glShadeModel(GL_SMOOTH);
    tess_callback(t, GLU_TESS_VERTEX, (fn)vertex_with_colour);
    tess_property(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    double hexagon[6][2], heptagon[7][2];
    for (int i = 0; i < 6; i++) {
        hexagon[i][0] = 35 * cos(0.4 + i * 3.14159265358979 / 3);
        hexagon[i][1] = 30 * sin(0.4 + i * 3.14159265358979 / 3);
    }
    for (int i = 0; i < 7; i++) { /* clockwise */
        heptagon[i][0] = 28 * cos(-0.2 - i * 2 * 3.14159265358979 / 7);
        heptagon[i][1] = 33 * sin(-0.2 - i * 2 * 3.14159265358979 / 7);
    }
    begin_polygon(t, NULL);
    contour(t, (const double (*)[2])hexagon, 6, 42.3, 192.6, 1.0);
    end_polygon(t);
    tess_normal(t, 0, 0, 1);
    begin_polygon(t, NULL);
    contour(t, (const double (*)[2])heptagon, 7, 90.4, 170.2, 1.0);
    end_polygon(t);
    tess_normal(t, 0, 0, 0);

    /* Two overlapping squares: intersection filled, outline as lines. */
    glShadeModel(GL_FLAT);
    tess_callback(t, GLU_TESS_VERTEX, (fn)glVertex3dv);
    static const double sq1[4][2] = {{0, 0}, {60, 0}, {60, 60}, {0, 60}};
    static const double sq2[4][2] = {{30, 25}, {90, 25}, {90, 85}, {30, 85}};
    tess_property(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ABS_GEQ_TWO);
    glColor3f(0.8f, 0.2f, 0.5f);
    begin_polygon(t, NULL);
    contour(t, sq1, 4, 148.4, 150.3, 1.0);
    contour(t, sq2, 4, 148.4, 150.3, 1.0);
    end_polygon(t);
    tess_property(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    tess_property(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    glColor3f(1.0f, 1.0f, 1.0f);
    begin_polygon(t, NULL);
    contour(t, sq1, 4, 148.4, 150.3, 1.0);
    contour(t, sq2, 4, 148.4, 150.3, 1.0);
    end_polygon(t);

    delete_tess(t);
    dlclose(glu);
}
