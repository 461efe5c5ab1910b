/* GLU NURBS, as the Red Book's surface.c draws them: a 4 x 4 bicubic
 * surface (the hill of surface.c, control points at z = +-3) lit with
 * GL_AUTO_NORMAL, under gluPerspective(45, 1, 3, 8) and the book's
 * transforms, sampled by GLU's default path-length method at tolerance 25
 * (glMap2f, the edge fans and the inset glEvalMesh2 grid); over it, unlit,
 * a two-piece NURBS curve and the same surface's outline as
 * GLU_OUTLINE_PATCH. Our GLU makes the same GL calls as SGI's (the
 * transcript tests in glu/tests/sgi_compare.rs), so the pictures differ
 * only where the GL evaluators do.
 *
 * GLU is loaded with dlopen, as in tessellation.c: fixedgl's libGLU.so over
 * fixedgl, the system's (SGI's) libGLU.so.1 over Mesa. */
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

static GLUnurbs *(*new_nurbs)(void);
static void (*delete_nurbs)(GLUnurbs *);
static void (*nurbs_property)(GLUnurbs *, GLenum, GLfloat);
static void (*begin_surface)(GLUnurbs *);
static void (*end_surface)(GLUnurbs *);
static void (*begin_curve)(GLUnurbs *);
static void (*end_curve)(GLUnurbs *);
static void (*nurbs_surface)(GLUnurbs *, GLint, GLfloat *, GLint, GLfloat *, GLint, GLint, GLfloat *, GLint, GLint,
                             GLenum);
static void (*nurbs_curve)(GLUnurbs *, GLint, GLfloat *, GLint, GLfloat *, GLint, GLenum);

void scene(void)
{
    void *glu = open_glu();
    if (!glu) return;
    new_nurbs = (GLUnurbs * (*)(void)) dlsym(glu, "gluNewNurbsRenderer");
    delete_nurbs = (void (*)(GLUnurbs *))dlsym(glu, "gluDeleteNurbsRenderer");
    nurbs_property = (void (*)(GLUnurbs *, GLenum, GLfloat))dlsym(glu, "gluNurbsProperty");
    begin_surface = (void (*)(GLUnurbs *))dlsym(glu, "gluBeginSurface");
    end_surface = (void (*)(GLUnurbs *))dlsym(glu, "gluEndSurface");
    begin_curve = (void (*)(GLUnurbs *))dlsym(glu, "gluBeginCurve");
    end_curve = (void (*)(GLUnurbs *))dlsym(glu, "gluEndCurve");
    nurbs_surface = (void (*)(GLUnurbs *, GLint, GLfloat *, GLint, GLfloat *, GLint, GLint, GLfloat *, GLint, GLint,
                              GLenum))dlsym(glu, "gluNurbsSurface");
    nurbs_curve = (void (*)(GLUnurbs *, GLint, GLfloat *, GLint, GLfloat *, GLint, GLenum))dlsym(glu, "gluNurbsCurve");
    int ok = new_nurbs && delete_nurbs && nurbs_property && begin_surface && end_surface && begin_curve &&
             end_curve && nurbs_surface && nurbs_curve;
    CHECK(ok, "libGLU lacks a NURBS entry point");
    if (!ok) return;

    static GLfloat cp[4][4][3];
    for (int u = 0; u < 4; u++)
        for (int v = 0; v < 4; v++) {
            cp[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            cp[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            cp[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
        }
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double f = 3.0 * tan(22.5 * M_PI / 180.0);
    glFrustum(-f, f, -f, f, 3.0, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);

    GLfloat diffuse[] = {0.7f, 0.7f, 0.7f, 1.0f}, specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 100.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);

    GLUnurbs *nb = new_nurbs();
    nurbs_property(nb, GLU_SAMPLING_TOLERANCE, 25.0f);
    nurbs_property(nb, GLU_DISPLAY_MODE, GLU_FILL);

    glPushMatrix();
    glRotatef(330.0f, 1.0f, 0.0f, 0.0f);
    glScalef(0.5f, 0.5f, 0.5f);
    begin_surface(nb);
    nurbs_surface(nb, 8, knots, 8, knots, 4 * 3, 3, &cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    end_surface(nb);

    /* Unlit on top: the patch outline and a curve of two pieces. */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glColor3f(0.2f, 0.6f, 1.0f);
    nurbs_property(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    begin_surface(nb);
    nurbs_surface(nb, 8, knots, 8, knots, 4 * 3, 3, &cp[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    end_surface(nb);
    glColor3f(1.0f, 0.9f, 0.2f);
    static GLfloat curve[5][3] = {{-3.0f, -2.5f, 2.0f}, {-1.0f, 2.5f, 4.0f}, {0.0f, -2.0f, 3.0f}, {1.5f, 2.0f, 2.0f},
                                 {3.0f, -1.0f, 3.5f}};
    GLfloat ck[9] = {0, 0, 0, 0, 0.5f, 1, 1, 1, 1};
    begin_curve(nb);
    nurbs_curve(nb, 9, ck, 3, &curve[0][0], 4, GL_MAP1_VERTEX_3);
    end_curve(nb);
    glPopMatrix();
    delete_nurbs(nb);
}
