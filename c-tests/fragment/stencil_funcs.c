/* Every stencil function against reference 2 over stored values 0..4
 * (columns), one row per function. */
#include "harness.h"

TEST_SIZE(80, 128);

void scene(void)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_STENCIL_TEST);
    glColorMask(0, 0, 0, 0);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    for (int v = 0; v < 5; v++) {
        glStencilFunc(GL_ALWAYS, v, 0xff);
        glRectf(v * 16, 0, v * 16 + 16, 128);
    }
    glColorMask(1, 1, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (int i = 0; i < 8; i++) {
        glStencilFunc(funcs[i], 2, 0xff);
        glColor3f(0.2f + 0.1f * i, 1.0f - 0.1f * i, 0.5f);
        glRectf(0, i * 16 + 2, 80, i * 16 + 14);
    }
    glDisable(GL_STENCIL_TEST);
}
