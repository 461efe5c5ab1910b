/* Brute-force check of the fill-rule + snapping model against llvmpipe.
 * Random triangles with vertex coordinates on a 1/512 or 1/1024 grid (so many
 * coordinates are exact ties of the 1/256 snap); each is rendered alone and
 * compared with the model coverage for three rounding modes. */
#include "probe.h"
#include <stdint.h>
static long snap(double v, int mode) { /* v = window coordinate */
    double t = (v - 0.5) * 256.0;
    if (mode == 0) return (long)nearbyint(t);          /* round half to even */
    if (mode == 1) return (long)(t < 0 ? -floor(-t + 0.5) : floor(t + 0.5)); /* half away from zero */
    return (long)floor(t + 0.5);                       /* half up */
}
static int model(double *vx, double *vy, int x, int y, int mode) {
    long X[3], Y[3];
    for (int i = 0; i < 3; i++) { X[i] = snap(vx[i], mode); Y[i] = snap(vy[i], mode); }
    int64_t area = (int64_t)(X[1]-X[0])*(Y[2]-Y[0]) - (int64_t)(X[2]-X[0])*(Y[1]-Y[0]);
    if (area == 0) return 0;
    int o[3] = {0,1,2}; if (area < 0) { o[1] = 2; o[2] = 1; }   /* make CCW */
    int64_t px_ = (int64_t)x * 256, py_ = (int64_t)y * 256;
    for (int e = 0; e < 3; e++) {
        int a = o[e], b = o[(e+1)%3];
        int64_t dx = X[b]-X[a], dy = Y[b]-Y[a];
        int64_t E = dx*(py_-Y[a]) - dy*(px_-X[a]);   /* > 0 inside for CCW */
        if (E > 0) continue;
        if (E == 0 && (dy < 0 || (dy == 0 && dx > 0))) continue; /* left or bottom edge owns */
        return 0;
    }
    return 1;
}
int main(int argc, char **argv){
    int N = argc > 1 ? atoi(argv[1]) : 3000;
    probe_init(32,32);
    glColor3f(1,1,1);
    srand(7);
    int bad[3] = {0,0,0}, pixbad[3]={0,0,0}, drawn = 0;
    for (int t = 0; t < N; t++) {
        double vx[3], vy[3];
        int grid = (t & 1) ? 512 : 1024;
        int span = (t % 3 == 0) ? 6 : 30;     /* small and large triangles */
        double ox = rand()%(32-span), oy = rand()%(32-span);
        for (int i = 0; i < 3; i++) { vx[i] = ox + (rand() % (span*grid)) / (double)grid; vy[i] = oy + (rand() % (span*grid)) / (double)grid; }
        probe_clear();
        glBegin(GL_TRIANGLES); for (int i=0;i<3;i++) glVertex2f((float)vx[i], (float)vy[i]); glEnd();
        glFinish();
        int mis[3] = {0,0,0};
        for (int y=0;y<32;y++) for (int x=0;x<32;x++) {
            int got = px(x,y)[0] != 0; if (got) drawn++;
            for (int m=0;m<3;m++) if (model(vx,vy,x,y,m) != got) mis[m]++;
        }
        for (int m=0;m<3;m++) { if (mis[m]) bad[m]++; pixbad[m]+=mis[m]; }
    }
    printf("%d random triangles (%d pixels drawn)\n", N, drawn);
    printf("model round-half-even : %d triangles differ, %d pixels\n", bad[0], pixbad[0]);
    printf("model round-half-away : %d triangles differ, %d pixels\n", bad[1], pixbad[1]);
    printf("model round-half-up   : %d triangles differ, %d pixels\n", bad[2], pixbad[2]);
    return 0;
}
