/* Polygon offset units and slope, polygon stipple orientation, polygon smooth,
 * alpha-test ties (fixedgl probe, own code). */
#include "../probe.h"

static unsigned depth_at(int x, int y, int bits) {
    GLint w, h, bpv; void *buf;
    OSMesaGetDepthBuffer(PCTX, &w, &h, &bpv, &buf);
    if (bpv == 2) return ((unsigned short *)buf)[y * w + x];
    return ((unsigned *)buf)[y * w + x] & 0xffffff;
}

static void quad_z(float z0, float z1) { /* z varies with x from z0 (x=0) to z1 (x=PW) */
    glBegin(GL_QUADS);
    glVertex3f(0, 0, z0); glVertex3f(PW, 0, z1); glVertex3f(PW, PH, z1); glVertex3f(0, PH, z0);
    glEnd();
}

static void offset_probe(int bits, int stencil) {
    PW = 32; PH = 32;
    PCTX = OSMesaCreateContextExt(OSMESA_RGBA, bits, stencil, 0, NULL);
    PBUF = calloc(32 * 32, 4);
    OSMesaMakeCurrent(PCTX, PBUF, GL_UNSIGNED_BYTE, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 32, 0, 32, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
    GLint db; glGetIntegerv(GL_DEPTH_BITS, &db);
    printf("depth request %d stencil %d: DEPTH_BITS %d\n", bits, stencil, db);
    float zs[] = {0.0f, 0.5f, -0.5f, 0.9f};
    float units[] = {0, 1, -1, 2, 10, 0.5f, 100};
    for (int zi = 0; zi < 4; zi++) {
        glDisable(GL_POLYGON_OFFSET_FILL);
        glClear(GL_DEPTH_BUFFER_BIT); quad_z(zs[zi], zs[zi]); glFinish();
        unsigned base = depth_at(5, 5, bits);
        printf("  flat z=%g base %u:", zs[zi], base);
        glEnable(GL_POLYGON_OFFSET_FILL);
        for (int u = 0; u < 7; u++) {
            glPolygonOffset(0, units[u]);
            glClear(GL_DEPTH_BUFFER_BIT); quad_z(zs[zi], zs[zi]); glFinish();
            printf(" u%g:%+d", units[u], (int)depth_at(5, 5, bits) - (int)base);
        }
        printf("\n");
    }
    /* slope: window dz/dx = (z1-z0)/2/32 */
    float slopes[] = {0.01f, 0.1f, 0.5f};
    for (int s = 0; s < 3; s++) {
        float z0 = -0.5f, z1 = -0.5f + slopes[s];
        glDisable(GL_POLYGON_OFFSET_FILL);
        glClear(GL_DEPTH_BUFFER_BIT); quad_z(z0, z1); glFinish();
        unsigned base = depth_at(10, 5, bits);
        glEnable(GL_POLYGON_OFFSET_FILL);
        printf("  slope dzdx=%.9g (window) base %u:", slopes[s] / 2 / 32, base);
        float f[] = {1, 2, -1, 4};
        for (int k = 0; k < 4; k++) {
            glPolygonOffset(f[k], 0);
            glClear(GL_DEPTH_BUFFER_BIT); quad_z(z0, z1); glFinish();
            printf(" f%g:%+d", f[k], (int)depth_at(10, 5, bits) - (int)base);
        }
        glPolygonOffset(1, 1);
        glClear(GL_DEPTH_BUFFER_BIT); quad_z(z0, z1); glFinish();
        printf(" f1u1:%+d", (int)depth_at(10, 5, bits) - (int)base);
        printf("\n");
    }
    /* line and point modes */
    glPolygonOffset(0, 4);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glClear(GL_DEPTH_BUFFER_BIT); glBegin(GL_TRIANGLES); glVertex3f(2.5,2.5,0); glVertex3f(20.5,2.5,0); glVertex3f(2.5,20.5,0); glEnd(); glFinish();
    unsigned b0 = depth_at(5, 2, bits);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glClear(GL_DEPTH_BUFFER_BIT); glBegin(GL_TRIANGLES); glVertex3f(2.5,2.5,0); glVertex3f(20.5,2.5,0); glVertex3f(2.5,20.5,0); glEnd(); glFinish();
    printf("  line mode units 4: %+d  (fill enable only: ", (int)depth_at(5, 2, bits) - (int)b0);
    glDisable(GL_POLYGON_OFFSET_LINE); glEnable(GL_POLYGON_OFFSET_FILL);
    glClear(GL_DEPTH_BUFFER_BIT); glBegin(GL_TRIANGLES); glVertex3f(2.5,2.5,0); glVertex3f(20.5,2.5,0); glVertex3f(2.5,20.5,0); glEnd(); glFinish();
    printf("%+d)\n", (int)depth_at(5, 2, bits) - (int)b0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glClear(GL_DEPTH_BUFFER_BIT); glBegin(GL_TRIANGLES); glVertex3f(2.5,2.5,0); glVertex3f(20.5,2.5,0); glVertex3f(2.5,20.5,0); glEnd(); glFinish();
    printf("  point mode units 4: %+d\n", (int)depth_at(2, 2, bits) - (int)b0);
    /* GL_LINES are not offset */
    glClear(GL_DEPTH_BUFFER_BIT); glEnable(GL_POLYGON_OFFSET_LINE); glBegin(GL_LINES); glVertex3f(2.5,2.5,0); glVertex3f(20.5,2.5,0); glEnd(); glFinish();
    printf("  GL_LINES with offset line on: %+d\n", (int)depth_at(5, 2, bits) - (int)b0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE); glDisable(GL_POLYGON_OFFSET_POINT);
    /* clamp at 0 */
    glEnable(GL_POLYGON_OFFSET_FILL); glPolygonOffset(0, -100);
    glClear(GL_DEPTH_BUFFER_BIT); quad_z(-1.0f, -1.0f); glFinish();
    printf("  z=-1 (window 0) units -100: %u\n", depth_at(5, 5, bits));
    glPolygonOffset(0, 100);
    glClear(GL_DEPTH_BUFFER_BIT); quad_z(1.0f, 1.0f); glFinish();
    printf("  z=+1 (window 1) units +100: %u\n", depth_at(5, 5, bits));
    glDisable(GL_POLYGON_OFFSET_FILL);
    OSMesaDestroyContext(PCTX);
}

int main(void) {
    offset_probe(24, 8);
    offset_probe(16, 0);
    offset_probe(24, 0);
    /* stipple */
    probe_init(40, 8);
    GLubyte pat[128]; memset(pat, 0, sizeof pat);
    pat[0] = 0x80;            /* row 0: bit for x=0 (MSB first) */
    pat[4 * 1 + 0] = 0x40;    /* row 1: x = 1 */
    pat[4 * 2 + 3] = 0x01;    /* row 2: x = 31 */
    pat[4 * 3] = 0xff;        /* row 3: x = 0..7 */
    glPolygonStipple(pat);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(1, 1, 1);
    glRectf(0, 0, 40, 8);
    dump_c("stipple (rows 0..3 lit pattern)", 0, 0, 39, 7);
    glDisable(GL_POLYGON_STIPPLE);
    /* stipple with glRectf offset by window origin: does the pattern follow window coords? */
    probe_clear();
    glEnable(GL_POLYGON_STIPPLE);
    glViewport(3, 1, 37, 7);
    glRectf(0, 0, 40, 8);
    glViewport(0, 0, 40, 8);
    dump_c("stipple with viewport (3,1)", 0, 0, 39, 7);
    glDisable(GL_POLYGON_STIPPLE);
    /* LSB_FIRST */
    probe_clear();
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1);
    glPolygonStipple(pat);
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    glEnable(GL_POLYGON_STIPPLE);
    glRectf(0, 0, 40, 8);
    dump_c("stipple LSB_FIRST", 0, 0, 39, 7);
    glDisable(GL_POLYGON_STIPPLE);
    OSMesaDestroyContext(PCTX);

    /* polygon smooth */
    probe_init(24, 24);
    glEnable(GL_POLYGON_SMOOTH);
    glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 1, 1, 1);
    glBegin(GL_TRIANGLES); glVertex2f(2.3f, 3.1f); glVertex2f(21.7f, 5.2f); glVertex2f(8.4f, 20.9f); glEnd();
    dump_r("polygon smooth + blend", 0, 0, 23, 23);
    glDisable(GL_BLEND); probe_clear();
    glBegin(GL_TRIANGLES); glVertex2f(2.3f, 3.1f); glVertex2f(21.7f, 5.2f); glVertex2f(8.4f, 20.9f); glEnd();
    glFinish();
    int partial = 0, lit = 0;
    for (int i = 0; i < 24 * 24; i++) { if (PBUF[4*i+3]) lit++; if (PBUF[4*i+3] && PBUF[4*i+3] != 255) partial++; }
    printf("polygon smooth, no blend: %d lit, %d with alpha < 255\n", lit, partial);
    glDisable(GL_POLYGON_SMOOTH);
    OSMesaDestroyContext(PCTX);

    /* alpha test ties */
    probe_init(4, 4);
    struct { float a; float ref; GLenum f; } at[] = {
        {0.5f, 0.5f, GL_EQUAL}, {128/255.0f, 0.5f, GL_EQUAL}, {128/255.0f, 0.5f, GL_GREATER},
        {0.5f, 0.502f, GL_LESS}, {0.5f, 0.5f, GL_LEQUAL}, {0.5f, 0.5f, GL_GREATER}, {0.2f, 0.2f, GL_EQUAL},
        {1.0f, 1.0f, GL_EQUAL}, {1.5f, 1.0f, GL_EQUAL}, {0.5f, 1.5f, GL_LESS}, {0.5f, -1.0f, GL_GREATER},
        {0.501f, 0.5f, GL_EQUAL}, {0.5015f, 0.5f, GL_EQUAL}, {0.5f, 0.5015f, GL_EQUAL}};
    glEnable(GL_ALPHA_TEST);
    for (unsigned i = 0; i < sizeof at / sizeof at[0]; i++) {
        probe_clear();
        glAlphaFunc(at[i].f, at[i].ref);
        glColor4f(1, 1, 1, at[i].a);
        glRectf(0, 0, 4, 4);
        glFinish();
        GLfloat r; glGetFloatv(GL_ALPHA_TEST_REF, &r);
        printf("alpha %.6f ref %.6f func %x: %s (ref reads %.9g)\n", at[i].a, at[i].ref, at[i].f, px(1,1)[0] ? "pass" : "fail", r);
    }
    return 0;
}
