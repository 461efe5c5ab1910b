/* Bad input for the reference: every call must return, set the spec's error
 * and leave no NaN in the picture. */
#include "harness.h"
#include <math.h>
#include <stddef.h>

TEST_SIZE(64, 64);
TEST_EXPECTS_GL_ERRORS;

void scene(void)
{
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    CHECK(glGetError() == GL_NO_ERROR, "clean start");
    glBegin(0x1234);
    CHECK(glGetError() == GL_INVALID_ENUM, "bad mode");
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    CHECK(glGetError() == GL_INVALID_OPERATION, "nested glBegin");
    glEnd();
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION, "glEnd without glBegin");
    glViewport(0, 0, -1, 5);
    CHECK(glGetError() == GL_INVALID_VALUE, "negative viewport");
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    CHECK(glGetError() == GL_STACK_UNDERFLOW, "pop of the last matrix");
    for (int i = 0; i < 40; i++)
        glPushMatrix();
    CHECK(glGetError() == GL_STACK_OVERFLOW, "projection stack overflow");
    for (int i = 0; i < 40; i++)
        glPopMatrix();
    glGetError();
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 120.0f);
    CHECK(glGetError() == GL_INVALID_VALUE, "cutoff 120");
    glFrustum(-1, 1, -1, 1, 0, 1);
    CHECK(glGetError() == GL_INVALID_VALUE, "near 0");
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* NaN, infinite and w = 0 vertices, degenerate and enormous triangles. */
    float nan = NAN, inf = INFINITY;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_FOG);
    glEnable(GL_DEPTH_TEST);
    glNormal3f(nan, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex3f(nan, 0, 0); glVertex3f(0.5f, 0, 0); glVertex3f(0, 0.5f, 0);
    glVertex4f(0, 0, 0, 0); glVertex4f(1, 0, 0, 0); glVertex4f(0, 1, 0, 0);
    glVertex3f(inf, 0, 0); glVertex3f(-inf, 1, 0); glVertex3f(0, -inf, 0);
    glVertex2f(0, 0); glVertex2f(0, 0); glVertex2f(0, 0);
    glVertex2f(-1e30f, -1e30f); glVertex2f(1e30f, -1e30f); glVertex2f(0, 1e30f);
    glEnd();
    glDisable(GL_LIGHTING);
    glNormal3f(0, 0, 1);
    glViewport(-2000000000, -2000000000, 100000, 100000);
    glBegin(GL_LINES);
    glVertex2f(-1, -1); glVertex2f(1, 1);
    glVertex2f(nan, 0); glVertex2f(1, 1);
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(0, 0); glVertex2f(nan, nan);
    glEnd();
    glViewport(0, 0, 64, 64);
    glBegin(GL_QUADS);
    glVertex2f(-0.5f, -0.5f); glVertex2f(0.5f, -0.5f); glVertex2f(0.5f, 0.5f);
    glEnd(); /* incomplete quad: dropped */
    glLightfv(GL_LIGHT0, GL_POSITION, NULL);
    glGetError();
}
