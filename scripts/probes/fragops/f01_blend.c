/* Blending arithmetic of llvmpipe (fixedgl probe, own code).
 * For each blend configuration, 64x64 points: destination bytes drawn first
 * with blending off (glColor4ub, exact), then a source colour given as floats
 * (random, not on the 8-bit grid) blended over it. Prints one line per pixel:
 * cfg src(4 floats, %.9g) dst(4 bytes) result(4 bytes). Analysed by f01_fit.py. */
#include "../probe.h"

static unsigned rng = 12345;
static unsigned rnd(void) { rng = rng * 1103515245u + 12345u; return (rng >> 8) & 0xffffff; }
static float frand(void) { return (float)rnd() / 16777216.0f; }

struct cfg { GLenum sr, dr, sa, da, eq; };

int main(void) {
    probe_init(64, 64);
    static const GLenum factors[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR,
        GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
        GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
        GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE};
    static const GLenum eqs[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    struct cfg cfgs[64]; int n = 0;
    /* each src factor against ONE_MINUS_SRC_ALPHA, each dst factor against SRC_ALPHA */
    for (int i = 0; i < 15; i++) cfgs[n++] = (struct cfg){factors[i], GL_ONE_MINUS_SRC_ALPHA, factors[i], GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD};
    for (int i = 0; i < 14; i++) cfgs[n++] = (struct cfg){GL_SRC_ALPHA, factors[i], GL_SRC_ALPHA, factors[i], GL_FUNC_ADD};
    for (int i = 1; i < 5; i++) cfgs[n++] = (struct cfg){GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, eqs[i]};
    cfgs[n++] = (struct cfg){GL_ONE, GL_ONE, GL_ONE, GL_ONE, GL_FUNC_ADD};
    cfgs[n++] = (struct cfg){GL_SRC_COLOR, GL_DST_COLOR, GL_ZERO, GL_ONE, GL_FUNC_ADD};
    for (int c = 0; c < n; c++) {
        float src[64 * 64][4]; unsigned char dst[64 * 64][4];
        glDisable(GL_BLEND);
        glBegin(GL_POINTS);
        for (int i = 0; i < 64 * 64; i++) {
            for (int k = 0; k < 4; k++) dst[i][k] = rnd() & 0xff;
            glColor4ub(dst[i][0], dst[i][1], dst[i][2], dst[i][3]);
            glVertex2f(i % 64 + 0.5f, i / 64 + 0.5f);
        }
        glEnd();
        glEnable(GL_BLEND);
        glBlendColor(0.3f, 0.61f, 0.77f, 0.45f);
        glBlendFuncSeparate(cfgs[c].sr, cfgs[c].dr, cfgs[c].sa, cfgs[c].da);
        glBlendEquation(cfgs[c].eq);
        glBegin(GL_POINTS);
        for (int i = 0; i < 64 * 64; i++) {
            for (int k = 0; k < 4; k++) src[i][k] = frand();
            glColor4f(src[i][0], src[i][1], src[i][2], src[i][3]);
            glVertex2f(i % 64 + 0.5f, i / 64 + 0.5f);
        }
        glEnd();
        glFinish();
        if (glGetError()) { fprintf(stderr, "error cfg %d\n", c); return 1; }
        for (int i = 0; i < 64 * 64; i++) {
            unsigned char *p = px(i % 64, i / 64);
            printf("%x %x %x %x %x %.9g %.9g %.9g %.9g %d %d %d %d %d %d %d %d\n", cfgs[c].sr, cfgs[c].dr, cfgs[c].sa, cfgs[c].da, cfgs[c].eq,
                   src[i][0], src[i][1], src[i][2], src[i][3], dst[i][0], dst[i][1], dst[i][2], dst[i][3], p[0], p[1], p[2], p[3]);
        }
    }
    return 0;
}
