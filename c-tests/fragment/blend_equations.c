/* glBlendEquation FUNC_ADD, SUBTRACT, REVERSE_SUBTRACT, MIN, MAX, and
 * glBlendFuncSeparate (different alpha factors; the alpha channel of the
 * picture shows them), over a gradient background. */
#include "harness.h"

void glBlendEquation(GLenum);
void glBlendFuncSeparate(GLenum, GLenum, GLenum, GLenum);

TEST_SIZE(160, 96);

void scene(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glBegin(GL_QUADS);
    glColor4f(0.0f, 0.3f, 0.9f, 0.2f); glVertex2f(0, 0);
    glColor4f(1.0f, 0.6f, 0.1f, 0.9f); glVertex2f(160, 0);
    glColor4f(0.4f, 1.0f, 0.5f, 0.5f); glVertex2f(160, 96);
    glColor4f(0.7f, 0.0f, 0.3f, 0.0f); glVertex2f(0, 96);
    glEnd();
    glEnable(GL_BLEND);
    static const GLenum eqs[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    for (int i = 0; i < 5; i++) {
        glBlendEquation(eqs[i]);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        for (int k = 0; k < 2; k++) {
            if (k == 1) glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_SRC_ALPHA);
            float x0 = i * 32.0f, y0 = k * 48.0f;
            glBegin(GL_TRIANGLES);
            glColor4f(0.9f, 0.1f, 0.5f, 0.8f); glVertex2f(x0 + 1, y0 + 2);
            glColor4f(0.2f, 0.8f, 0.3f, 0.3f); glVertex2f(x0 + 31, y0 + 5);
            glColor4f(0.5f, 0.5f, 1.0f, 0.6f); glVertex2f(x0 + 15, y0 + 46);
            glEnd();
        }
    }
    GLint eq;
    glGetIntegerv(GL_BLEND_EQUATION, &eq);
    CHECK(eq == GL_MAX, "blend equation %x", eq);
    glBlendEquation(GL_ONE);
    CHECK(glGetError() == GL_INVALID_ENUM, "bad equation");
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);
}
