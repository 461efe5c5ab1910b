/* The GL errors of the vertex-array, attribute-stack and display-list entry
 * points, each checked right after the call (fixedgl and Mesa must agree),
 * and that a failed call changes nothing. Draws one triangle at the end to
 * show the arrays still work. */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"

TEST_SIZE(64, 64);

#define EXPECT(call, err) do { call; GLenum e_ = glGetError(); \
    CHECK(e_ == (err), "%s: error 0x%x, expected 0x%x", #call, e_, (err)); } while (0)

void scene(void)
{
    static const GLfloat v[3][2] = { {8, 8}, {56, 12}, {30, 56} };
    static const GLubyte idx[3] = { 0, 1, 2 };
    static const GLint firsts[1] = { 0 };
    static const GLsizei counts[1] = { 3 }, neg[1] = { -1 };
    const GLvoid *ptrs[1] = { idx };
    GLint i;
    GLvoid *p;

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    EXPECT(glVertexPointer(1, GL_FLOAT, 0, v), GL_INVALID_VALUE);
    EXPECT(glVertexPointer(5, GL_FLOAT, 0, v), GL_INVALID_VALUE);
    EXPECT(glVertexPointer(2, GL_UNSIGNED_BYTE, 0, v), GL_INVALID_ENUM);
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &i);
    CHECK(i == 4, "failed calls change nothing: size %d", i);
    /* (Mesa 22 raises the error of a negative stride but still takes the
     * size: fixedgl changes nothing, as the spec says; not compared here.) */
    EXPECT(glVertexPointer(2, GL_FLOAT, -1, v), GL_INVALID_VALUE);
    EXPECT(glNormalPointer(GL_UNSIGNED_BYTE, 0, v), GL_INVALID_ENUM);
    EXPECT(glNormalPointer(GL_FLOAT, -2, v), GL_INVALID_VALUE);
    EXPECT(glColorPointer(2, GL_FLOAT, 0, v), GL_INVALID_VALUE);
    EXPECT(glColorPointer(4, GL_RGBA, 0, v), GL_INVALID_ENUM);
    EXPECT(glTexCoordPointer(0, GL_FLOAT, 0, v), GL_INVALID_VALUE);
    EXPECT(glTexCoordPointer(2, GL_BYTE, 0, v), GL_INVALID_ENUM);
    EXPECT(glIndexPointer(GL_BYTE, 0, v), GL_INVALID_ENUM);
    EXPECT(glEdgeFlagPointer(-1, v), GL_INVALID_VALUE);
    EXPECT(glFogCoordPointer(GL_INT, 0, v), GL_INVALID_ENUM);
    EXPECT(glSecondaryColorPointer(3, GL_FLOAT, -1, v), GL_INVALID_VALUE);
    EXPECT(glSecondaryColorPointer(3, GL_FLOAT, 0, v), GL_NO_ERROR);
    EXPECT(glEnableClientState(GL_LIGHTING), GL_INVALID_ENUM);
    EXPECT(glDisableClientState(GL_DEPTH_TEST), GL_INVALID_ENUM);
    EXPECT(glInterleavedArrays(GL_RGB, 0, v), GL_INVALID_ENUM);
    EXPECT(glInterleavedArrays(GL_V2F, -1, v), GL_INVALID_VALUE);
    EXPECT(glGetPointerv(GL_VERTEX_ARRAY, &p), GL_INVALID_ENUM);

    EXPECT(glDrawArrays(GL_TRIANGLES, 0, -1), GL_INVALID_VALUE);
    EXPECT(glDrawArrays(0x7777, 0, 3), GL_INVALID_ENUM);
    EXPECT(glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_BYTE, idx), GL_INVALID_VALUE);
    EXPECT(glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx), GL_INVALID_ENUM);
    EXPECT(glDrawElements(0x7777, 3, GL_UNSIGNED_BYTE, idx), GL_INVALID_ENUM);
    EXPECT(glDrawRangeElements(GL_TRIANGLES, 2, 0, 3, GL_UNSIGNED_BYTE, idx), GL_INVALID_VALUE);
    EXPECT(glMultiDrawArrays(GL_TRIANGLES, firsts, neg, 1), GL_INVALID_VALUE);
    EXPECT(glMultiDrawElements(GL_TRIANGLES, neg, GL_UNSIGNED_BYTE, ptrs, 1), GL_INVALID_VALUE);

    /* Inside glBegin/glEnd. */
    glBegin(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, 0);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION, "glDrawArrays inside glBegin");
    glBegin(GL_POINTS);
    glPushAttrib(GL_CURRENT_BIT);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION, "glPushAttrib inside glBegin");
    glBegin(GL_POINTS);
    glNewList(1, GL_COMPILE);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION, "glNewList inside glBegin");

    EXPECT(glPopAttrib(), GL_STACK_UNDERFLOW);
    EXPECT(glPopClientAttrib(), GL_STACK_UNDERFLOW);
    EXPECT(glCallLists(-1, GL_UNSIGNED_BYTE, idx), GL_INVALID_VALUE);
    EXPECT(glCallLists(1, GL_RGB, idx), GL_INVALID_ENUM);
    EXPECT(glCallList(12345), GL_NO_ERROR);

    /* Errors of compiled commands are raised when the list runs. */
    glNewList(5, GL_COMPILE);
    glDrawArrays(0x7777, 0, 3);
    glEndList();
    glGetError(); /* Mesa may raise it at compile time too: ignore */
    EXPECT(glCallList(5), GL_INVALID_ENUM);

    /* The arrays still work. */
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColor3f(0.3f, 0.9f, 0.4f);
    EXPECT(glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx), GL_NO_ERROR);
    EXPECT(glMultiDrawArrays(GL_POINTS, firsts, counts, 1), GL_NO_ERROR);
    glDisableClientState(GL_VERTEX_ARRAY);
}
