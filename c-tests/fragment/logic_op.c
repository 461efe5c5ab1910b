/* glLogicOp: each of the sixteen operations (GL_COLOR_LOGIC_OP) of a smooth
 * source over a striped destination; logic op replaces blending. */
#include "harness.h"

TEST_SIZE(128, 64);

void scene(void)
{
    static const GLenum ops[16] = {GL_CLEAR, GL_AND, GL_AND_REVERSE, GL_COPY, GL_AND_INVERTED, GL_NOOP,
        GL_XOR, GL_OR, GL_NOR, GL_EQUIV, GL_INVERT, GL_OR_REVERSE, GL_COPY_INVERTED, GL_OR_INVERTED,
        GL_NAND, GL_SET};
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    for (int i = 0; i < 8; i++) {
        glColor4ub((GLubyte)(i * 36), (GLubyte)(255 - i * 30), (GLubyte)(0x5a ^ (i * 17)), (GLubyte)(i * 32 + 10));
        glRectf(0, i * 8, 128, i * 8 + 8);
    }
    glEnable(GL_COLOR_LOGIC_OP);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_ZERO);
    for (int i = 0; i < 16; i++) {
        glLogicOp(ops[i]);
        float x0 = i * 8.0f;
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.3f, 0.0f, 0.2f); glVertex2f(x0, 0);
        glColor4f(0.0f, 0.9f, 0.6f, 0.9f); glVertex2f(x0 + 8, 0);
        glColor4f(0.3f, 0.0f, 1.0f, 0.5f); glVertex2f(x0 + 8, 64);
        glColor4f(0.7f, 0.7f, 0.2f, 0.0f); glVertex2f(x0, 64);
        glEnd();
    }
    GLint op;
    glGetIntegerv(GL_LOGIC_OP_MODE, &op);
    CHECK(op == GL_SET, "logic op %x", op);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_BLEND);
}
