/* Display lists as a course program uses them: glGenLists, a square list
 * called by a row list (nesting), a COMPILE_AND_EXECUTE list, glCallLists
 * with glListBase and several name types, a list holding glDrawArrays and one
 * holding glArrayElement that keep the array values of compile time, a list that calls itself (it stops
 * at GL_MAX_LIST_NESTING = 64), and the display-list errors. */
#include "harness.h"

TEST_SIZE(200, 140);

static GLfloat tri[3][2] = { {0, 0}, {16, 0}, {8, 14} };
static GLubyte tri_colours[3][4] = { {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255} };

void scene(void)
{
    GLuint base, square, row, live, arrays_list, elements_list, self;
    GLint v;
    GLfloat current[4];
    static const GLubyte byte_names[3] = { 0, 1, 2 };
    static const GLubyte two_byte_names[4] = { 0, 2, 0, 1 }; /* 2 and 1 */
    static const GLint int_names[2] = { 1, 0 };

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    CHECK(glGenLists(0) == 0, "glGenLists(0) is 0");
    base = glGenLists(3);
    CHECK(base != 0 && glIsList(base) && glIsList(base + 2), "glGenLists makes empty lists");
    square = glGenLists(1);
    row = glGenLists(1);
    live = glGenLists(1);
    arrays_list = glGenLists(1);
    elements_list = glGenLists(1);
    self = glGenLists(1);

    /* base + 0..2: a coloured square each, then a move right. */
    glNewList(base, GL_COMPILE);
    glColor3f(1.0f, 0.3f, 0.3f); glRectf(0, 0, 12, 12); glTranslatef(16, 0, 0);
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    glColor3f(0.3f, 1.0f, 0.3f); glRectf(0, 0, 12, 12); glTranslatef(16, 0, 0);
    glEndList();
    glNewList(base + 2, GL_COMPILE);
    glColor3f(0.3f, 0.3f, 1.0f); glRectf(0, 0, 12, 12); glTranslatef(16, 0, 0);
    glEndList();

    /* A square list and a row list that calls it (nesting). */
    glNewList(square, GL_COMPILE);
    glBegin(GL_QUADS);
    glVertex2f(0, 0); glVertex2f(10, 0); glVertex2f(10, 10); glVertex2f(0, 10);
    glEnd();
    glEndList();
    glNewList(row, GL_COMPILE);
    glPushMatrix();
    glColor3f(1, 1, 0); glCallList(square); glTranslatef(14, 0, 0);
    glColor3f(0, 1, 1); glCallList(square); glTranslatef(14, 0, 0);
    glColor3f(1, 0, 1); glCallList(square);
    glPopMatrix();
    glEndList();
    glGetIntegerv(GL_LIST_INDEX, &v);
    CHECK(v == 0, "GL_LIST_INDEX outside glNewList %d", v);

    /* Row 1: the nested row, twice. */
    glPushMatrix();
    glTranslatef(4, 4, 0);
    glCallList(row);
    glTranslatef(50, 0, 0);
    glCallList(row);
    glPopMatrix();

    /* Row 2: COMPILE_AND_EXECUTE draws while compiling, and again when called. */
    glPushMatrix();
    glTranslatef(4, 24, 0);
    glNewList(live, GL_COMPILE_AND_EXECUTE);
    glGetIntegerv(GL_LIST_MODE, &v); /* a query: executed, not compiled */
    CHECK(v == GL_COMPILE_AND_EXECUTE, "GL_LIST_MODE 0x%x", v);
    glColor3f(0.8f, 0.5f, 0.2f);
    glRectf(0, 0, 30, 12);
    glTranslatef(40, 0, 0);
    glEndList();
    glCallList(live);
    glPopMatrix();

    /* Row 3: glCallLists with a base and three name types. */
    glPushMatrix();
    glTranslatef(4, 44, 0);
    glListBase(base);
    glCallLists(3, GL_UNSIGNED_BYTE, byte_names);
    glCallLists(2, GL_2_BYTES, two_byte_names);
    glCallLists(2, GL_INT, int_names);
    glListBase(0);
    glGetIntegerv(GL_LIST_BASE, &v);
    CHECK(v == 0, "GL_LIST_BASE %d", v);
    glPopMatrix();

    /* Row 4: a list holding glDrawArrays keeps the compile-time values. */
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, tri);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, tri_colours);
    glNewList(arrays_list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glTranslatef(20, 0, 0);
    glEndList();
    glNewList(elements_list, GL_COMPILE); /* glArrayElement: values read now, too */
    glBegin(GL_TRIANGLES);
    glArrayElement(2); glArrayElement(0); glArrayElement(1);
    glEnd();
    glEndList();
    tri[2][1] = 2.0f;            /* changed after compiling: not seen by the list */
    tri_colours[0][0] = 0;
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPushMatrix();
    glTranslatef(4, 64, 0);
    glCallList(arrays_list);
    glCallList(arrays_list);
    glColor3f(1, 1, 1);
    glCallList(elements_list);
    glPopMatrix();
    glGetFloatv(GL_CURRENT_COLOR, current);
    CHECK(current[0] == 0.0f && current[1] == 1.0f && current[2] == 0.0f,
          "the list's glArrayElement set the current colour %g %g %g", current[0], current[1], current[2]);

    /* Row 5: a list calling itself: 64 small squares, then it stops. */
    glNewList(self, GL_COMPILE);
    glRectf(0, 0, 2, 2);
    glTranslatef(3, 0, 0);
    glCallList(self);
    glEndList();
    glPushMatrix();
    glTranslatef(2, 90, 0);
    glColor3f(1, 1, 1);
    glCallList(self);
    glPopMatrix();

    /* Errors. */
    glNewList(0, GL_COMPILE);
    CHECK(glGetError() == GL_INVALID_VALUE, "glNewList(0)");
    glNewList(square, GL_RGB);
    CHECK(glGetError() == GL_INVALID_ENUM, "glNewList with a bad mode");
    glEndList();
    CHECK(glGetError() == GL_INVALID_OPERATION, "glEndList without glNewList");
    glNewList(200, GL_COMPILE);
    glNewList(201, GL_COMPILE);
    CHECK(glGetError() == GL_INVALID_OPERATION, "glNewList inside glNewList");
    glEndList();
    CHECK(glIsList(200) && !glIsList(201), "the outer list was made");
    glGenLists(-1);
    CHECK(glGetError() == GL_INVALID_VALUE, "glGenLists(-1)");
    glDeleteLists(base, -1);
    CHECK(glGetError() == GL_INVALID_VALUE, "glDeleteLists(range < 0)");
    glGetIntegerv(GL_MAX_LIST_NESTING, &v);
    CHECK(v == 64, "GL_MAX_LIST_NESTING %d", v);

    /* Deleted lists draw nothing. */
    glDeleteLists(base, 3);
    CHECK(!glIsList(base + 1), "deleted");
    glTranslatef(150, 110, 0);
    glCallList(base);
    glColor3f(0.5f, 0.5f, 1.0f);
    glCallList(square);
}
