/* Two threads, each with its own OSMesa context and buffer, render at the same
 * time; each checks its own pixels after every frame. Prints "ok" and exits 0
 * when every frame of both threads was right. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <pthread.h>
#include <stdio.h>

#define SIZE 64
#define FRAMES 200

struct job {
    float r, g, b;
    unsigned char buf[SIZE * SIZE * 4];
    int bad_frames;
};

static void *render(void *arg)
{
    struct job *job = arg;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    int frame;
    if (!ctx || !OSMesaMakeCurrent(ctx, job->buf, GL_UNSIGNED_BYTE, SIZE, SIZE)) {
        job->bad_frames = FRAMES;
        return NULL;
    }
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, SIZE, 0, SIZE, -1, 1);
    for (frame = 0; frame < FRAMES; frame++) {
        const unsigned char *inside = job->buf + (10 * SIZE + 10) * 4;
        const unsigned char *outside = job->buf + (60 * SIZE + 60) * 4;
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(job->r, job->g, job->b);
        glBegin(GL_TRIANGLES);
        glVertex2f(0, 0);
        glVertex2f(SIZE, 0);
        glVertex2f(0, SIZE);
        glEnd();
        glFinish();
        if (inside[0] != (unsigned char)(job->r * 255) || inside[1] != (unsigned char)(job->g * 255) ||
            inside[2] != (unsigned char)(job->b * 255) || outside[0] || outside[1] || outside[2])
            job->bad_frames++;
        if (OSMesaGetCurrentContext() != ctx)
            job->bad_frames++;
    }
    OSMesaDestroyContext(ctx);
    return NULL;
}

int main(void)
{
    static struct job a = { 1, 0, 0, {0}, 0 }, b = { 0, 1, 1, {0}, 0 };
    pthread_t ta, tb;
    pthread_create(&ta, NULL, render, &a);
    pthread_create(&tb, NULL, render, &b);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    printf("bad frames: %d %d\n", a.bad_frames, b.bad_frames);
    if (a.bad_frames || b.bad_frames)
        return 1;
    printf("ok\n");
    return 0;
}
