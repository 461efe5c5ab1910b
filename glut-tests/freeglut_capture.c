/* LD_PRELOAD shim for the *system* freeglut (on Xvfb): captures the frames a
 * GLUT program finishes, so the same program can be compared with our
 * headless GLUT.  It mirrors the headless conventions:
 *   - a double-buffered frame is read from the back buffer in glutSwapBuffers,
 *   - a single-buffered frame is read when the display callback returns,
 *   - glutGet(GLUT_ELAPSED_TIME) is virtual: frame index * FIXEDGL_GLUT_FRAME_MS
 *     (default 1000/60), the frame index being that of the display running,
 *   - after FIXEDGL_GLUT_FRAMES frames (default 1) the process exits.
 * The frame is written (overwritten at each frame) as binary PPM to
 * FIXEDGL_GLUT_OUTPUT (default capture.ppm).  Scripted events are not
 * supported here.
 * Build: cc -shared -fPIC freeglut_capture.c -o libfreeglut_capture.so -ldl */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/freeglut.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

static void (*user_display[64])(void);
static long frames_started, frames_done;

static long frame_limit(void)
{
    const char *v = getenv("FIXEDGL_GLUT_FRAMES");
    long n = v ? atol(v) : 1;
    return n < 1 ? 1 : n;
}

static double frame_ms(void)
{
    const char *v = getenv("FIXEDGL_GLUT_FRAME_MS");
    return v ? atof(v) : 1000.0 / 60.0;
}

static void capture(GLenum buffer)
{
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    unsigned char *px = malloc((size_t)w * h * 3);
    const char *path = getenv("FIXEDGL_GLUT_OUTPUT");
    FILE *f;
    int row;
    glFinish();
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glReadBuffer(buffer);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, px);
    glPopClientAttrib();
    f = fopen(path ? path : "capture.ppm", "wb");
    if (f) {
        fprintf(f, "P6\n%d %d\n255\n", w, h);
        for (row = h - 1; row >= 0; row--)
            fwrite(px + (size_t)row * w * 3, 1, (size_t)w * 3, f);
        fclose(f);
    }
    free(px);
    if (++frames_done >= frame_limit())
        exit(0);
}

static void display_wrapper(void)
{
    int win = glutGetWindow();
    frames_started++;
    if (win > 0 && win < 64 && user_display[win])
        user_display[win]();
    if (!glutGet(GLUT_WINDOW_DOUBLEBUFFER))
        capture(GL_FRONT);
}

void glutDisplayFunc(void (*f)(void))
{
    static void (*real)(void (*)(void));
    int win = glutGetWindow();
    if (!real)
        real = (void (*)(void (*)(void)))dlsym(RTLD_NEXT, "glutDisplayFunc");
    if (win > 0 && win < 64)
        user_display[win] = f;
    real(f ? display_wrapper : NULL);
}

void glutSwapBuffers(void)
{
    static void (*real)(void);
    if (!real)
        real = (void (*)(void))dlsym(RTLD_NEXT, "glutSwapBuffers");
    capture(GL_BACK);
    real();
}

int glutGet(GLenum what)
{
    static int (*real)(GLenum);
    if (!real)
        real = (int (*)(GLenum))dlsym(RTLD_NEXT, "glutGet");
    if (what == GLUT_ELAPSED_TIME) {
        long frame = frames_started > 0 ? frames_started - 1 : 0;
        return (int)(frame * frame_ms());
    }
    return real(what);
}
