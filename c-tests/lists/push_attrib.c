/* glPushAttrib / glPopAttrib round trips: state is changed for one drawing
 * and restored; the groups pushed decide what comes back. Also inside a
 * display list, glPushClientAttrib for pixel store and arrays, the stack
 * depths and the overflow / underflow errors. */
#include "harness.h"

TEST_SIZE(160, 120);

static void quad(float x, float y, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x, y, z); glVertex3f(x + 30, y, z); glVertex3f(x + 30, y + 30, z); glVertex3f(x, y + 30, z);
    glEnd();
}

void scene(void)
{
    GLint v, i;
    GLfloat f[4];
    GLboolean b;
    GLuint list;

    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_pixel_ortho();
    glColor3f(1.0f, 1.0f, 1.0f);

    /* CURRENT_BIT | POLYGON_BIT | LINE_BIT: colour, polygon mode, line width. */
    glPushAttrib(GL_CURRENT_BIT | GL_POLYGON_BIT | GL_LINE_BIT);
    glColor3f(1.0f, 0.2f, 0.2f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(3.0f);
    quad(5, 5, 0);
    glPopAttrib();
    quad(40, 5, 0); /* white, filled */
    glGetFloatv(GL_CURRENT_COLOR, f);
    CHECK(f[0] == 1.0f && f[1] == 1.0f, "current colour restored");
    glGetFloatv(GL_LINE_WIDTH, f);
    CHECK(f[0] == 1.0f, "line width restored %g", f[0]);

    /* ENABLE_BIT | DEPTH_BUFFER_BIT | SCISSOR_BIT. */
    glPushAttrib(GL_ENABLE_BIT | GL_DEPTH_BUFFER_BIT | GL_SCISSOR_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glEnable(GL_SCISSOR_TEST);
    glScissor(80, 0, 20, 40);
    glColor3f(0.2f, 1.0f, 0.2f);
    quad(75, 5, 0);
    glPopAttrib();
    CHECK(!glIsEnabled(GL_DEPTH_TEST) && !glIsEnabled(GL_SCISSOR_TEST), "enables restored");
    glGetIntegerv(GL_DEPTH_FUNC, &v);
    CHECK(v == GL_LESS, "depth func restored 0x%x", v);
    glColor3f(0.2f, 0.6f, 1.0f);
    quad(115, 5, 0.5f);

    /* TRANSFORM_BIT keeps the matrix mode; VIEWPORT_BIT the viewport. */
    glPushAttrib(GL_TRANSFORM_BIT | GL_VIEWPORT_BIT);
    glMatrixMode(GL_PROJECTION);
    glViewport(0, 40, 80, 80);
    glPopAttrib();
    glGetIntegerv(GL_MATRIX_MODE, &v);
    CHECK(v == GL_MODELVIEW, "matrix mode restored 0x%x", v);
    {
        GLint vp[4];
        glGetIntegerv(GL_VIEWPORT, vp);
        CHECK(vp[0] == 0 && vp[1] == 0 && vp[2] == 160 && vp[3] == 120, "viewport restored");
    }

    /* COLOR_BUFFER_BIT: the colour mask. A push of another group leaves it. */
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glPushAttrib(GL_POINT_BIT);
    glPointSize(6.0f);
    glPopAttrib();
    glColor3f(1.0f, 1.0f, 0.5f);
    quad(5, 45, 0); /* magenta-ish: green masked */
    glPopAttrib();
    glGetBooleanv(GL_COLOR_WRITEMASK, &b);
    CHECK(b, "colour mask restored");
    glGetFloatv(GL_POINT_SIZE, f);
    CHECK(f[0] == 1.0f, "point size restored %g", f[0]);

    /* Inside a display list: push and pop are compiled and run with the list. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushAttrib(GL_CURRENT_BIT | GL_ENABLE_BIT | GL_HINT_BIT);
    glColor3f(1.0f, 0.5f, 0.0f);
    glEnable(GL_CULL_FACE);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    quad(40, 45, 0);
    glPopAttrib();
    quad(75, 45, 0);
    glEndList();
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &v);
    CHECK(v == 0, "compiling does not push %d", v);
    glColor3f(0.6f, 0.6f, 0.6f);
    glCallList(list);
    CHECK(!glIsEnabled(GL_CULL_FACE), "cull face restored by the list");
    glGetIntegerv(GL_LINE_SMOOTH_HINT, &v);
    CHECK(v == GL_DONT_CARE, "hint restored 0x%x", v);

    /* LIST_BIT. */
    glListBase(7);
    glPushAttrib(GL_LIST_BIT);
    glListBase(99);
    glPopAttrib();
    glGetIntegerv(GL_LIST_BASE, &v);
    CHECK(v == 7, "list base restored %d", v);
    glListBase(0);

    /* Client attributes: pixel store and vertex arrays. */
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &v);
    CHECK(v == 1, "client stack depth %d", v);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_SHORT, 0, 0);
    glPopClientAttrib();
    glGetIntegerv(GL_PACK_ALIGNMENT, &v);
    CHECK(v == 2, "pack alignment restored %d", v);
    CHECK(!glIsEnabled(GL_VERTEX_ARRAY), "vertex array state restored");
    glGetIntegerv(GL_VERTEX_ARRAY_TYPE, &v);
    CHECK(v == GL_FLOAT, "vertex array type restored 0x%x", v);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);

    /* Overflow and underflow. */
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &v);
    CHECK(v >= 16, "GL_MAX_ATTRIB_STACK_DEPTH %d", v);
    for (i = 0; i < v; i++)
        glPushAttrib(GL_CURRENT_BIT);
    CHECK(glGetError() == GL_NO_ERROR, "pushes up to the limit");
    glPushAttrib(GL_CURRENT_BIT);
    CHECK(glGetError() == GL_STACK_OVERFLOW, "overflow");
    for (i = 0; i < v; i++)
        glPopAttrib();
    glPopAttrib();
    CHECK(glGetError() == GL_STACK_UNDERFLOW, "underflow");
    glPopClientAttrib();
    CHECK(glGetError() == GL_STACK_UNDERFLOW, "client underflow");

    /* Everything restored: a last quad with the initial state. */
    glColor3f(0.9f, 0.9f, 0.9f);
    quad(115, 45, 0);
}
