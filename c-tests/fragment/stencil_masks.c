/* Stencil masks and a stencil-masked scene: glStencilMask limits INCR and
 * REPLACE to some bits; glClear uses the stencil write mask; the value mask
 * of glStencilFunc selects bits of the comparison; then a ring written into
 * the stencil buffer masks a smooth quad (inside red-blue, outside green). */
#include "harness.h"
#include <math.h>

void scene(void)
{
    glClearColor(0, 0, 0, 1);
    glClearStencil(0xff);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_STENCIL_TEST);
    /* masked clear: only low nibble cleared to 0x03 -> 0xf3 */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 32, 32);
    glStencilMask(0x0f);
    glClearStencil(0x03);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xff);
    glColorMask(0, 0, 0, 0);
    /* in x 32..64: REPLACE 0x00 with write mask 0x3c -> 0xc3 */
    glStencilFunc(GL_ALWAYS, 0x00, 0xff);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glStencilMask(0x3c);
    glRectf(32, 0, 64, 32);
    glStencilMask(0xff);
    glColorMask(1, 1, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 0xf3, 0xff);
    glColor3f(1, 1, 0);
    glRectf(0, 0, 128, 32);
    glStencilFunc(GL_EQUAL, 0xc3, 0xff);
    glColor3f(0, 1, 1);
    glRectf(0, 0, 128, 32);
    /* value mask: 0x0f & 0x03 == stored & 0x0f passes for 0xf3, 0xc3, 0x33... */
    glStencilFunc(GL_EQUAL, 0x03, 0x0f);
    glColor3f(1, 0, 1);
    glRectf(0, 20, 128, 32);
    /* stencil-masked scene */
    glClearStencil(0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 32, 128, 96);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(0, 0, 0, 0);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 40; i++) {
        float a = i * 2.0f * 3.14159265f / 40;
        glVertex2f(64 + 40 * cosf(a), 80 + 40 * sinf(a));
        glVertex2f(64 + 20 * cosf(a), 80 + 20 * sinf(a));
    }
    glEnd();
    glColorMask(1, 1, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_NOTEQUAL, 0, 0xff);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(0, 32);
    glColor3f(0, 0, 1); glVertex2f(128, 32);
    glColor3f(1, 0, 1); glVertex2f(128, 128);
    glColor3f(0.5f, 0, 0.5f); glVertex2f(0, 128);
    glEnd();
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glColor3f(0, 0.6f, 0.2f);
    glRectf(0, 32, 128, 128);
    GLint wm;
    glGetIntegerv(GL_STENCIL_WRITEMASK, &wm);
    CHECK(wm == 0xff, "write mask %x", wm);
    glDisable(GL_STENCIL_TEST);
}
