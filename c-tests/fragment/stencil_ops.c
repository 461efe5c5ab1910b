/* Stencil operations: each of the eight glStencilOp actions as the zpass,
 * zfail and sfail operation, on columns whose stencil was preset to
 * 0, 1, 128 and 255 by masked clears; then the result is made visible by
 * drawing grey levels with glStencilFunc(GL_EQUAL, v) for each value. */
#include "harness.h"

TEST_SIZE(192, 96);

static const GLenum ops[8] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};

static void rect(float x, float y, float w, float h) { glRectf(x, y, x + w, y + h); }

void scene(void)
{
    glClearColor(0, 0, 0, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_STENCIL_TEST);
    /* preset: 4 stencil rows per band: 0, 1, 128, 255 */
    static const int preset[4] = {0, 1, 128, 255};
    glColorMask(0, 0, 0, 0);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    for (int k = 0; k < 4; k++) {
        for (int band = 0; band < 3; band++) {
            glStencilFunc(GL_ALWAYS, preset[k], 0xff);
            rect(0, band * 32 + k * 8, 192, 8);
        }
    }
    /* band 0: zpass ops (depth off), band 1: zfail (depth test fails), band 2: sfail */
    for (int i = 0; i < 8; i++) {
        glStencilFunc(GL_ALWAYS, 0x5a, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, ops[i]);
        rect(i * 24, 0, 24, 32);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_NEVER);
        glStencilOp(GL_KEEP, ops[i], GL_KEEP);
        rect(i * 24, 32, 24, 32);
        glDisable(GL_DEPTH_TEST);
        glStencilFunc(GL_NEVER, 0x5a, 0xff);
        glStencilOp(ops[i], GL_KEEP, GL_KEEP);
        rect(i * 24, 64, 24, 32);
    }
    /* visualise: for each possible result value, draw its colour where stencil == v */
    glColorMask(1, 1, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    static const int values[] = {0, 1, 2, 127, 128, 129, 254, 255, 0x5a, 0xa5, 0xfe, 0x7f, 0x80};
    for (unsigned v = 0; v < sizeof values / sizeof values[0]; v++) {
        glStencilFunc(GL_EQUAL, values[v], 0xff);
        glColor3ub((GLubyte)(values[v] * 37), (GLubyte)(values[v] * 91 + 40), (GLubyte)(v * 19 + 20));
        rect(0, 0, 192, 96);
    }
    GLint op, ref;
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &op);
    glGetIntegerv(GL_STENCIL_REF, &ref);
    CHECK(op == GL_KEEP && ref == 0x80, "stencil state %x %d", op, ref);
    glStencilOp(GL_KEEP, GL_ADD, GL_KEEP);
    CHECK(glGetError() == GL_INVALID_ENUM, "bad stencil op");
    glDisable(GL_STENCIL_TEST);
}
