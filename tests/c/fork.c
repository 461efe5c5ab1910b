/* fork() after a context exists: the child goes on rendering with the
 * context it inherited. Twice: once forking after glFinish, once with a
 * large draw still being rasterized (no glFinish before fork). The child
 * draws a strip long enough to go to the raster worker, checks its pixels
 * and exits 0; the parent gives it 30 s, then kills it. Prints "ok" and
 * exits 0 when both children passed. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/wait.h>
#include <unistd.h>

#define SIZE 128

static unsigned char buf[SIZE * SIZE * 4];

/* A strip of 4096 vertices over the window, coloured (r, g, b). */
static void strip(float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 2048; i++) {
        float x = (float)i * SIZE / 2047.0f;
        glVertex2f(x, 0);
        glVertex2f(x, SIZE);
    }
    glEnd();
}

static int centre_is(unsigned char r, unsigned char g, unsigned char b)
{
    const unsigned char *p = buf + ((SIZE / 2) * SIZE + SIZE / 2) * 4;
    return p[0] == r && p[1] == g && p[2] == b;
}

static int child_passes(int finish_first)
{
    strip(1, 0, 0);
    if (finish_first)
        glFinish();
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        alarm(30);
        glFinish();
        if (!centre_is(255, 0, 0))
            _exit(3);
        strip(0, 1, 0);
        glFinish();
        _exit(centre_is(0, 255, 0) ? 0 : 4);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    glFinish();
    if (!centre_is(255, 0, 0)) {
        printf("parent's pixels changed\n");
        return 0;
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        printf("child (glFinish before fork: %d): %s %d\n", finish_first,
               WIFSIGNALED(status) ? "killed by signal" : "exit", WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
        return 0;
    }
    return 1;
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, SIZE, SIZE))
        return 1;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, SIZE, 0, SIZE, -1, 1);
    int ok = child_passes(1);
    ok = child_passes(0) && ok;
    OSMesaDestroyContext(ctx);
    printf(ok ? "ok\n" : "failed\n");
    return ok ? 0 : 1;
}
