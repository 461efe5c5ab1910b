/* Exercises the OSMesa context API and prints what it observes, one fact a
 * line. Built against fixedgl and against Mesa's libOSMesa by
 * tests/osmesa_api.rs, which requires the two outputs to be identical. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

#define W 8
#define H 4

static unsigned char buf[W * H * 4 + 64];

static void draw_marker(void)
{
    /* A red pixel at window (1, 0), a green one at (6, 3). */
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 0);
    glVertex2f(1.5f, 0.5f);
    glColor3f(0, 1, 0);
    glVertex2f(6.5f, 3.5f);
    glEnd();
    glFinish();
}

static void dump(const char *what, int bpp, int row_pixels)
{
    int y, x, c;
    printf("%s:", what);
    for (y = 0; y < H; y++) {
        printf(" |");
        for (x = 0; x < W; x++) {
            for (c = 0; c < bpp; c++)
                printf("%02x", buf[(y * row_pixels + x) * bpp + c]);
            printf(" ");
        }
    }
    printf("\n");
}

static void format_case(const char *name, GLenum format, int bpp)
{
    OSMesaContext ctx = OSMesaCreateContextExt(format, 16, 0, 0, NULL);
    memset(buf, 0xee, sizeof buf);
    printf("%s create: %s\n", name, ctx ? "ok" : "null");
    if (!ctx)
        return;
    printf("%s make current: %d\n", name, OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H));
    draw_marker();
    dump(name, bpp, W);
    OSMesaDestroyContext(ctx);
}

int main(void)
{
    OSMesaContext ctx, other;
    GLint v, w, h, bytes, fmt;
    void *p;

    printf("no context current: %p\n", (void *)OSMesaGetCurrentContext());
    format_case("RGBA", OSMESA_RGBA, 4);
    format_case("BGRA", OSMESA_BGRA, 4);
    format_case("ARGB", OSMESA_ARGB, 4);
    format_case("RGB", OSMESA_RGB, 3);
    format_case("BGR", OSMESA_BGR, 3);

    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    printf("bad type: %d\n", OSMesaMakeCurrent(ctx, buf, GL_FLOAT + 100, W, H));
    printf("zero width: %d\n", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 0, H));
    printf("make current: %d\n", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H));
    printf("current is ctx: %d\n", OSMesaGetCurrentContext() == ctx);
    OSMesaGetIntegerv(OSMESA_WIDTH, &v); printf("width %d\n", v);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v); printf("height %d\n", v);
    OSMesaGetIntegerv(OSMESA_FORMAT, &v); printf("format 0x%x\n", v);
    OSMesaGetIntegerv(OSMESA_TYPE, &v); printf("type 0x%x\n", v);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v); printf("row length %d\n", v);
    OSMesaGetIntegerv(OSMESA_Y_UP, &v); printf("y up %d\n", v);
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v); printf("max width %d\n", v);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &v); printf("max height %d\n", v);
    {
        GLint vp[4];
        glGetIntegerv(GL_VIEWPORT, vp);
        printf("viewport %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);
        glGetIntegerv(GL_DEPTH_BITS, &v); printf("depth bits %d\n", v);
        glGetIntegerv(GL_STENCIL_BITS, &v); printf("stencil bits %d\n", v);
        glGetIntegerv(GL_RED_BITS, &v); printf("red bits %d\n", v);
    }
    printf("color buffer: %d", OSMesaGetColorBuffer(ctx, &w, &h, &fmt, &p));
    printf(" %d %d 0x%x same %d\n", w, h, fmt, p == (void *)buf);
    printf("depth buffer: %d", OSMesaGetDepthBuffer(ctx, &w, &h, &bytes, &p));
    printf(" %d %d %d\n", w, h, bytes);

    /* Y_UP off: row 0 of memory is the top row. */
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    memset(buf, 0xee, sizeof buf);
    draw_marker();
    dump("y down", 4, W);
    OSMesaPixelStore(OSMESA_Y_UP, 1);

    /* A row length longer than the width. */
    OSMesaPixelStore(OSMESA_ROW_LENGTH, W + 2);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v); printf("row length now %d\n", v);
    memset(buf, 0xee, sizeof buf);
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H - 1);
    draw_marker();
    printf("row length: pixel(1,0)=%02x%02x%02x first of row1=%02x%02x%02x\n",
           buf[4], buf[5], buf[6], buf[(W + 2) * 4], buf[(W + 2) * 4 + 1], buf[(W + 2) * 4 + 2]);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);

    printf("proc glBegin found %d\n", OSMesaGetProcAddress("glBegin") != NULL);
    printf("proc OSMesaGetCurrentContext found %d\n", OSMesaGetProcAddress("OSMesaGetCurrentContext") != NULL);
    printf("proc bogus found %d\n", OSMesaGetProcAddress("glNoSuchFunction") != NULL);

    other = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    printf("second make current: %d\n", OSMesaMakeCurrent(other, buf, GL_UNSIGNED_BYTE, W, H));
    printf("current is other: %d\n", OSMesaGetCurrentContext() == other);
    printf("no depth buffer: %d\n", OSMesaGetDepthBuffer(other, &w, &h, &bytes, &p));
    printf("release: %d\n", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    printf("current after release: %p\n", (void *)OSMesaGetCurrentContext());
    glClear(GL_COLOR_BUFFER_BIT); /* no context: must do nothing */
    printf("error without context: 0x%x\n", glGetError());
    OSMesaDestroyContext(other);
    OSMesaDestroyContext(ctx);
    printf("done\n");
    return 0;
}
