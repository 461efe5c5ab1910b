/* glLoadMatrixf/d and glMultMatrixf/d with column-major matrices: a shear
 * that no glRotate/glScale builds, a projection loaded by hand (the same as
 * glOrtho(-2, 2, -2, 2, -1, 1)), and glMultMatrix composing on the right.
 * glGetFloatv(GL_MODELVIEW_MATRIX) is checked against the expected product. */
#include "harness.h"
#include <math.h>

void scene(void)
{
    static const GLdouble ortho[16] = {
        0.5, 0, 0, 0,  0, 0.5, 0, 0,  0, 0, -1, 0,  0, 0, 0, 1,
    };
    static const GLfloat translate[16] = {
        1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  -0.8f, -0.6f, 0, 1,
    };
    static const GLfloat shear[16] = { /* x' = x + 0.6 y */
        1, 0, 0, 0,  0.6f, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1,
    };
    GLfloat m[16];

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(ortho);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(translate);
    glMultMatrixf(shear);

    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    CHECK(fabsf(m[4] - 0.6f) < 1e-6f && fabsf(m[12] + 0.8f) < 1e-6f && fabsf(m[13] + 0.6f) < 1e-6f,
          "modelview = translate * shear: got m[4]=%g m[12]=%g m[13]=%g", m[4], m[12], m[13]);

    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(-1.0f, -1.0f);
    glColor3f(0, 1, 0); glVertex2f(0.5f, -1.0f);
    glColor3f(0, 0, 1); glVertex2f(0.5f, 0.5f);
    glColor3f(1, 1, 0); glVertex2f(-1.0f, 0.5f);
    glEnd();

    /* a second shape: the double versions, scale then rotate 90 degrees */
    static const GLdouble scale[16] = {0.5, 0, 0, 0,  0, 0.25, 0, 0,  0, 0, 1, 0,  1.2, 1.2, 0, 1};
    static const GLdouble rot90[16] = {0, 1, 0, 0,  -1, 0, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1};
    glLoadMatrixd(scale);
    glMultMatrixd(rot90);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1); glVertex2f(-1.0f, -1.0f);
    glColor3f(1, 0, 1); glVertex2f(1.0f, -1.0f);
    glColor3f(0, 1, 1); glVertex2f(1.0f, 1.0f);
    glEnd();
}
