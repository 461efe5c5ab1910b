/* glPushAttrib/glPopAttrib restore the fog, colour-buffer (alpha test,
 * blending, logic op), stencil and pixel-mode groups: state is set, pushed,
 * changed, popped, checked with glGet, then used to draw. */
#include "harness.h"

static GLint geti(GLenum pname)
{
    GLint v = -1;
    glGetIntegerv(pname, &v);
    return v;
}

static GLfloat getf(GLenum pname)
{
    GLfloat v = -1;
    glGetFloatv(pname, &v);
    return v;
}

void scene(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    harness_pixel_ortho();

    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.25f);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glAlphaFunc(GL_GREATER, 0.25f);
    glLogicOp(GL_XOR);
    glStencilFunc(GL_ALWAYS, 3, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glPixelZoom(2.0f, 3.0f);
    glPixelTransferf(GL_RED_SCALE, 0.5f);

    glPushAttrib(GL_FOG_BIT | GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_PIXEL_MODE_BIT);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_START, 7.0f);
    glBlendFunc(GL_ONE, GL_ONE);
    glAlphaFunc(GL_LESS, 0.75f);
    glLogicOp(GL_AND);
    glStencilFunc(GL_NEVER, 9, 0x0f);
    glStencilOp(GL_ZERO, GL_INCR, GL_DECR);
    glPixelZoom(1.0f, 1.0f);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPopAttrib();

    CHECK(geti(GL_FOG_MODE) == GL_LINEAR, "fog mode 0x%x", geti(GL_FOG_MODE));
    CHECK(getf(GL_FOG_START) == 0.25f, "fog start %g", getf(GL_FOG_START));
    CHECK(geti(GL_BLEND_SRC) == GL_SRC_ALPHA && geti(GL_BLEND_DST) == GL_ONE_MINUS_SRC_ALPHA, "blend func");
    CHECK(geti(GL_ALPHA_TEST_FUNC) == GL_GREATER && getf(GL_ALPHA_TEST_REF) == 0.25f, "alpha func");
    CHECK(geti(GL_LOGIC_OP_MODE) == GL_XOR, "logic op 0x%x", geti(GL_LOGIC_OP_MODE));
    CHECK(geti(GL_STENCIL_FUNC) == GL_ALWAYS && geti(GL_STENCIL_REF) == 3, "stencil func");
    CHECK(geti(GL_STENCIL_PASS_DEPTH_PASS) == GL_REPLACE, "stencil op");
    CHECK(getf(GL_ZOOM_X) == 2.0f && getf(GL_ZOOM_Y) == 3.0f, "zoom %g %g", getf(GL_ZOOM_X), getf(GL_ZOOM_Y));
    CHECK(getf(GL_RED_SCALE) == 0.5f, "red scale %g", getf(GL_RED_SCALE));

    /* Draw with the restored blend and stencil state. */
    glEnable(GL_BLEND);
    glEnable(GL_STENCIL_TEST);
    glColor4f(1.0f, 0.5f, 0.0f, 0.5f);
    glRectf(16, 16, 96, 96);
    glStencilFunc(GL_EQUAL, 3, 0xff);
    glColor4f(0.0f, 0.5f, 1.0f, 0.5f);
    glRectf(48, 48, 120, 120);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
}
