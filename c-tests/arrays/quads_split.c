/* Which diagonal splits a smooth-coloured GL_QUADS quad, by the way it is
 * drawn (measured on Mesa 22.3, llvmpipe): glDrawArrays, glMultiDrawArrays
 * and glArrayElement in glBegin/glEnd split it on v0-v2, as immediate mode
 * does; glDrawElements, glDrawRangeElements and glMultiDrawElements, and any
 * quad drawn from a display list (glDrawElements, glDrawArrays or
 * glBegin(GL_QUADS) compiled), split it on v1-v3, but what
 * GL_COMPILE_AND_EXECUTE executes while compiling splits on v0-v2, indexed or
 * not (top row). The spec leaves the split open. The bottom right quad is flat shaded (the split cannot show). Each
 * draw is finished before the next, so deferred quads never merge. */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"
TEST_SIZE(256, 256);
static const GLfloat quad[4][2] = { {4, 4}, {56, 8}, {52, 56}, {8, 52} };
static const GLfloat c[8][3] = { {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 0}, {0.2f, 0.2f, 0.2f} };
static GLfloat v[8][2];
static void place(float dx, float dy)
{
    for (int i = 0; i < 4; i++) { v[i][0] = quad[i][0] + dx; v[i][1] = quad[i][1] + dy; }
}
void scene(void)
{
    static const GLuint idx[8] = { 0, 1, 2, 3 };
    static const GLuint strip[4] = { 0, 3, 1, 2 };
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(3, GL_FLOAT, 0, c);
    place(0, 0); glDrawArrays(GL_QUADS, 0, 4); glFinish();
    place(64, 0); glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, idx); glFinish();
    place(128, 0); glDrawRangeElements(GL_QUADS, 0, 3, 4, GL_UNSIGNED_INT, idx); glFinish();
    place(192, 0); glDrawElements(GL_POLYGON, 4, GL_UNSIGNED_INT, idx); glFinish();
    place(0, 64); glDrawElements(GL_QUAD_STRIP, 4, GL_UNSIGNED_INT, strip); glFinish();
    place(64, 64);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE); glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, idx); glEndList();
    glCallList(list); glFinish();
    place(128, 64);
    glBegin(GL_QUADS); for (int i = 0; i < 4; i++) glArrayElement(i); glEnd(); glFinish();
    place(192, 64); glShadeModel(GL_FLAT); glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, idx); glFinish();
    glShadeModel(GL_SMOOTH);
    place(0, 128);
    GLuint l2 = glGenLists(1);
    glNewList(l2, GL_COMPILE); glDrawArrays(GL_QUADS, 0, 4); glEndList();
    glCallList(l2); glFinish();
    place(64, 128);
    { const GLvoid *ptrs[1] = { idx }; GLsizei counts[1] = { 4 }; glMultiDrawElements(GL_QUADS, counts, GL_UNSIGNED_INT, ptrs, 1); }
    glFinish();
    place(128, 128);
    { GLint firsts[1] = { 0 }; GLsizei counts[1] = { 4 }; glMultiDrawArrays(GL_QUADS, firsts, counts, 1); }
    glFinish();
    place(192, 128);
    GLuint l3 = glGenLists(1);
    glNewList(l3, GL_COMPILE); glBegin(GL_QUADS); for (int i = 0; i < 4; i++) { glColor3fv(c[i]); glVertex2fv(v[i]); } glEnd(); glEndList();
    glCallList(l3); glFinish();
    /* Compiled and executed at once: the execution as outside a list. */
    GLuint l4 = glGenLists(3);
    place(0, 192);
    glNewList(l4, GL_COMPILE_AND_EXECUTE); glDrawArrays(GL_QUADS, 0, 4); glEndList();
    glFinish();
    place(64, 192);
    glNewList(l4 + 1, GL_COMPILE_AND_EXECUTE); glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, idx); glEndList();
    glFinish();
    place(128, 192);
    glNewList(l4 + 2, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_QUADS); for (int i = 0; i < 4; i++) { glColor3fv(c[i]); glVertex2fv(v[i]); } glEnd();
    glEndList();
    glFinish();
}
