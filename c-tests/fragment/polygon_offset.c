/* glPolygonOffset: coplanar z-fighting resolved. Left: a tilted perspective
 * quad drawn, then the same quad in another colour with GL_LEQUAL... no
 * offset (z-fights) vs. with offset (-1, -1) (wins everywhere). Right: the
 * outline (GL_LINE) and vertices (GL_POINT) of the same tilted quad over its
 * fill with GL_LESS: visible only with GL_POLYGON_OFFSET_LINE / _POINT
 * pulling the fill back (offset (1, 1) on the fill). */
#include "harness.h"

TEST_SIZE(192, 128);

static void tilted(void)
{
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, -1.0f, -2.0f);
    glVertex3f(1.0f, -1.0f, -3.0f);
    glVertex3f(1.0f, 1.0f, -5.0f);
    glVertex3f(-1.0f, 1.0f, -4.0f);
    glEnd();
}

static void view(int x, int y)
{
    glViewport(x, y, 64, 64);
}

void scene(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    /* 1: fill over fill with offset -1,-1 on the second (wins everywhere) */
    view(0, 64);
    glColor3f(0.8f, 0.1f, 0.1f); tilted();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -1.0f);
    glColor3f(0.1f, 0.8f, 0.1f); tilted();
    glDisable(GL_POLYGON_OFFSET_FILL);
    /* 2: units only (-4), factor 0 */
    view(64, 64);
    glColor3f(0.8f, 0.1f, 0.1f); tilted();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, -4.0f);
    glColor3f(0.1f, 0.1f, 0.8f); tilted();
    glDisable(GL_POLYGON_OFFSET_FILL);
    /* 3: factor only (-1.5) */
    view(128, 64);
    glColor3f(0.8f, 0.1f, 0.1f); tilted();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.5f, 0.0f);
    glColor3f(0.8f, 0.8f, 0.1f); tilted();
    glDisable(GL_POLYGON_OFFSET_FILL);
    /* 4: fill pushed back, then GL_LINE outline offset toward the viewer */
    view(0, 0);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glColor3f(0.3f, 0.3f, 0.6f); tilted();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 1); tilted();
    /* 5: the same with GL_POLYGON_OFFSET_LINE pulling the lines forward */
    view(64, 0);
    glColor3f(0.3f, 0.3f, 0.6f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    tilted();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -2.0f);
    glColor3f(1, 1, 0); tilted();
    glDisable(GL_POLYGON_OFFSET_LINE);
    /* 6: GL_POINT with GL_POLYGON_OFFSET_POINT */
    view(128, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColor3f(0.3f, 0.3f, 0.6f); tilted();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3.0f);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glPolygonOffset(-1.0f, -2.0f);
    glColor3f(1, 0.5f, 0); tilted();
    glDisable(GL_POLYGON_OFFSET_POINT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
    GLfloat f, u;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &u);
    CHECK(f == -1.0f && u == -2.0f, "offset %g %g", f, u);
    glDisable(GL_DEPTH_TEST);
}
