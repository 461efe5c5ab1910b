/* glArrayElement between glBegin and glEnd, glDrawRangeElements,
 * glMultiDrawArrays, glMultiDrawElements, and the component types the
 * arrays accept: vertices as GLshort, GLint and GLdouble, colours as
 * GLushort, GLuint, GLdouble and GLfloat (normalised integers), indices as
 * GLubyte and GLuint. The current colour after glArrayElement is checked. */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"

TEST_SIZE(192, 128);

void scene(void)
{
    static const GLshort sv[5][2] = { {6, 6}, {58, 10}, {60, 58}, {30, 62}, {4, 40} };
    static const GLushort uc[5][3] = { {65535, 0, 0}, {0, 65535, 0}, {0, 0, 65535}, {65535, 65535, 0}, {32768, 16384, 65535} };
    static const GLint iv[6][3] = { {70, 6, 0}, {122, 8, 0}, {96, 60, 0}, {68, 70, 0}, {124, 70, 0}, {96, 124, 0} };
    static const GLuint ic[6][4] = {
        {0xffffffffu, 0, 0, 0xffffffffu}, {0, 0xffffffffu, 0, 0xffffffffu}, {0, 0, 0xffffffffu, 0xffffffffu},
        {0x80000000u, 0x80000000u, 0, 0xffffffffu}, {0, 0x40000000u, 0xc0000000u, 0xffffffffu}, {0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu},
    };
    static const GLdouble dv[8][2] = {
        {134.5, 4.5}, {186.5, 6.5}, {186.0, 40.0}, {132.0, 42.0},
        {134.0, 70.0}, {186.0, 68.5}, {184.0, 122.0}, {136.0, 110.0},
    };
    static const GLdouble dc[8][3] = {
        {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0.5, 0.5, 0.5},
    };
    static const GLfloat fv[8][3] = {
        {4, 70, 0}, {30, 72, 0}, {8, 122, 0}, {32, 120, 0}, {36, 68, 0}, {62, 70, 0}, {40, 124, 0}, {60, 122, 0},
    };
    static const GLfloat fc[8][3] = {
        {1, 0.5f, 0}, {0, 0.5f, 1}, {1, 1, 1}, {0.2f, 0.2f, 0.2f}, {0, 1, 0.5f}, {1, 0, 0.5f}, {0.5f, 0, 1}, {1, 1, 0},
    };
    static const GLubyte range_indices[] = { 3, 4, 5, 0, 1, 2 };
    static const GLuint strip_a[] = { 0, 1, 2, 3 };
    static const GLuint strip_b[] = { 4, 5, 6, 7 };
    const GLvoid *strips[2] = { strip_a, strip_b };
    static const GLsizei strip_counts[2] = { 4, 4 };
    static const GLint firsts[2] = { 0, 4 };
    static const GLsizei counts[2] = { 4, 4 };
    GLfloat current[4];
    int i;

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);

    /* Bottom left: a polygon of glArrayElement calls (short vertices, ushort colours). */
    glVertexPointer(2, GL_SHORT, 0, sv);
    glColorPointer(3, GL_UNSIGNED_SHORT, 0, uc);
    glBegin(GL_POLYGON);
    for (i = 0; i < 5; i++)
        glArrayElement(i);
    glEnd();
    glGetFloatv(GL_CURRENT_COLOR, current);
    CHECK(current[0] > 0.49f && current[0] < 0.51f && current[2] == 1.0f && current[3] == 1.0f,
          "current colour after glArrayElement %g %g %g %g", current[0], current[1], current[2], current[3]);

    /* Bottom middle: glDrawRangeElements with GLubyte indices (int vertices, uint colours). */
    glVertexPointer(3, GL_INT, 0, iv);
    glColorPointer(4, GL_UNSIGNED_INT, 0, ic);
    glDrawRangeElements(GL_TRIANGLES, 0, 5, 6, GL_UNSIGNED_BYTE, range_indices);

    /* Right: glMultiDrawArrays of two quads (double vertices and colours). */
    glVertexPointer(2, GL_DOUBLE, 0, dv);
    glColorPointer(3, GL_DOUBLE, 0, dc);
    glMultiDrawArrays(GL_QUADS, firsts, counts, 2);

    /* Top left: glMultiDrawElements of two strips with GLuint indices (float arrays). */
    glVertexPointer(3, GL_FLOAT, 0, fv);
    glColorPointer(3, GL_FLOAT, 0, fc);
    glMultiDrawElements(GL_TRIANGLE_STRIP, strip_counts, GL_UNSIGNED_INT, strips, 2);

    /* Top middle: the colour array off, so the current colour applies. */
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.9f, 0.6f, 0.1f);
    glPushMatrix();
    glTranslatef(64.0f, 0.0f, 0.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 4, 4);
    glPopMatrix();
    glDisableClientState(GL_VERTEX_ARRAY);
}
