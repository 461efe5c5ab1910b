/* glBlendFunc with every source factor (top half, dst ONE_MINUS_SRC_ALPHA)
 * and every destination factor (bottom half, src SRC_ALPHA), over a
 * background of colour bars with varying alpha; a smooth source colour
 * so that many values are exercised. glBlendColor sets the constant. */
#include "harness.h"

TEST_SIZE(240, 128);

static const GLenum factors[15] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR,
    GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
    GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
    GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE};

static void background(void)
{
    glDisable(GL_BLEND);
    glBegin(GL_QUADS);
    for (int i = 0; i < 8; i++) {
        float y0 = i * 16.0f;
        glColor4f((i & 1) ? 0.9f : 0.2f, (i & 2) ? 0.8f : 0.1f, (i & 4) ? 0.7f : 0.3f, i / 7.0f);
        glVertex2f(0, y0); glVertex2f(240, y0);
        glColor4f(0.5f, (i & 2) ? 0.3f : 0.9f, 0.4f, 1.0f - i / 7.0f);
        glVertex2f(240, y0 + 16); glVertex2f(0, y0 + 16);
    }
    glEnd();
}

static void cell(int i, float y0)
{
    float x0 = i * 16.0f;
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.2f, 0.1f, 0.0f); glVertex2f(x0, y0);
    glColor4f(0.1f, 1.0f, 0.3f, 0.4f); glVertex2f(x0 + 16, y0);
    glColor4f(0.2f, 0.5f, 1.0f, 1.0f); glVertex2f(x0 + 16, y0 + 64);
    glColor4f(0.8f, 0.8f, 0.0f, 0.7f); glVertex2f(x0, y0 + 64);
    glEnd();
}

void scene(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    background();
    glEnable(GL_BLEND);
    glBlendColor(0.3f, 0.61f, 0.77f, 0.45f);
    for (int i = 0; i < 15; i++) {
        glBlendFunc(factors[i], GL_ONE_MINUS_SRC_ALPHA);
        cell(i, 64);
    }
    for (int i = 0; i < 14; i++) {
        glBlendFunc(GL_SRC_ALPHA, factors[i]);
        cell(i, 0);
    }
    GLint s, d; GLfloat c[4];
    glGetIntegerv(GL_BLEND_SRC, &s);
    glGetIntegerv(GL_BLEND_DST, &d);
    glGetFloatv(GL_BLEND_COLOR, c);
    CHECK(s == GL_SRC_ALPHA && d == GL_ONE_MINUS_CONSTANT_ALPHA, "blend func %x %x", s, d);
    CHECK(c[1] == 0.61f, "blend colour %g", c[1]);
    glDisable(GL_BLEND);
}
