/* Shared helpers for the Mesa OSMesa rasterization probes (fixedgl, own code). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

static int PW, PH;
static unsigned char *PBUF;
static OSMesaContext PCTX;

/* Create a W x H RGBA context, ortho projection mapping object coords 1:1 to
 * window coords (x,y in pixels, z in [-1,1] -> window z = (z+1)/2). */
static void probe_init_depth(int w, int h, int depth_bits) {
    PW = w; PH = h;
    PCTX = OSMesaCreateContextExt(OSMESA_RGBA, depth_bits, 8, 0, NULL);
    if (!PCTX) { fprintf(stderr, "no ctx\n"); exit(1); }
    PBUF = calloc((size_t)w * h, 4);
    if (!OSMesaMakeCurrent(PCTX, PBUF, GL_UNSIGNED_BYTE, w, h)) { fprintf(stderr, "no current\n"); exit(1); }
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION); glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}
static void probe_init(int w, int h) { probe_init_depth(w, h, 24); }

static void probe_clear(void) { glClearColor(0,0,0,0); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }

/* OSMesa's default buffer row 0 is the bottom row (GL window y = 0). */
static unsigned char *px(int x, int y) { return PBUF + ((size_t)y * PW + x) * 4; }

/* Print a rectangle of the red channel, top row first, y labels on the left. '.' for 0. */
static void dump_r(const char *title, int x0, int y0, int x1, int y1) {
    glFinish();
    printf("%s  (red channel, x %d..%d, y %d..%d, top row = highest y)\n", title, x0, x1, y0, y1);
    for (int y = y1; y >= y0; y--) {
        printf("y=%3d ", y);
        for (int x = x0; x <= x1; x++) {
            int v = px(x, y)[0];
            if (v == 0) printf("  .");
            else printf("%3d", v);
        }
        printf("\n");
    }
}
/* Compact: one char per pixel: '.' zero, '#' nonzero (or digit = r/64+1). */
static void dump_c(const char *title, int x0, int y0, int x1, int y1) {
    glFinish();
    printf("%s  (x %d..%d, y %d..%d, top row = highest y)\n", title, x0, x1, y0, y1);
    for (int y = y1; y >= y0; y--) {
        printf("y=%3d ", y);
        for (int x = x0; x <= x1; x++) {
            int v = px(x, y)[0];
            putchar(v == 0 ? '.' : (v < 128 ? '1' : (v < 255 ? '2' : '#')));
        }
        printf("\n");
    }
}
static void list_lit(const char *title) {
    glFinish();
    printf("%s lit:", title);
    int n = 0;
    for (int y = 0; y < PH; y++) for (int x = 0; x < PW; x++) if (px(x, y)[0]) {
        printf(" (%d,%d)", x, y);
        if (px(x,y)[0] != 255) printf("=%d", px(x,y)[0]);
        n++;
    }
    printf("  [%d]\n", n);
}
static int count_lit(void) {
    glFinish();
    int n = 0;
    for (int y = 0; y < PH; y++) for (int x = 0; x < PW; x++) if (px(x, y)[0]) n++;
    return n;
}
