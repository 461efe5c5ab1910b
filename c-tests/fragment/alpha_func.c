/* glAlphaFunc with each of the eight functions against reference 0.5, over
 * a horizontal alpha ramp 0..1 (one row per function), plus flat rows with
 * alpha exactly 0.5 and 128/255 (ties). */
#include "harness.h"

TEST_SIZE(128, 128);

void scene(void)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_ALPHA_TEST);
    for (int i = 0; i < 8; i++) {
        float y0 = i * 16.0f;
        glAlphaFunc(funcs[i], 0.5f);
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.0f, 0.0f, 0.0f); glVertex2f(0, y0); 
        glColor4f(1.0f, 1.0f, 0.0f, 1.0f); glVertex2f(100, y0);
        glColor4f(1.0f, 1.0f, 0.0f, 1.0f); glVertex2f(100, y0 + 10);
        glColor4f(1.0f, 0.0f, 0.0f, 0.0f); glVertex2f(0, y0 + 10);
        glEnd();
        glColor4f(0.0f, 1.0f, 1.0f, 0.5f);
        glRectf(104, y0, 114, y0 + 10);
        glColor4ub(0, 255, 0, 128);
        glRectf(116, y0, 126, y0 + 10);
    }
    GLint f; GLfloat r;
    glGetIntegerv(GL_ALPHA_TEST_FUNC, &f);
    glGetFloatv(GL_ALPHA_TEST_REF, &r);
    CHECK(f == GL_ALWAYS && r == 0.5f, "alpha func %x ref %g", f, r);
    glAlphaFunc(GL_LESS, 2.0f);
    glGetFloatv(GL_ALPHA_TEST_REF, &r);
    CHECK(r == 1.0f, "alpha ref clamped: %g", r);
    glDisable(GL_ALPHA_TEST);
}
