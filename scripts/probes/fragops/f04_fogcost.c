/* Cost of per-fragment fog (fixedgl probe, own code): 40 full-screen smooth
 * quads at 512x512 with fog off, EXP2 and LINEAR; median of 9 frames.
 * Build against libfixedgl or libOSMesa. */
#include "../probe.h"
#include <time.h>
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + t.tv_nsec * 1e-9; }
static int cmp(const void *a, const void *b) { double x = *(double *)a, y = *(double *)b; return x < y ? -1 : x > y; }
static double frame(void) {
    double t0 = now();
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int i = 0; i < 40; i++) {
        float z = -0.9f + i * 0.04f;
        glColor3f(1, 0, 0); glVertex3f(0, 0, z);
        glColor3f(0, 1, 0); glVertex3f(512, 0, z);
        glColor3f(0, 0, 1); glVertex3f(512, 512, z);
        glColor3f(1, 1, 0); glVertex3f(0, 512, z);
    }
    glEnd();
    glFinish();
    return now() - t0;
}
static double median(void) { double t[9]; frame(); for (int i = 0; i < 9; i++) t[i] = frame(); qsort(t, 9, sizeof t[0], cmp); return t[4]; }
int main(void) {
    probe_init(512, 512);
    printf("%s\n", glGetString(GL_RENDERER));
    printf("fog off: %.2f ms\n", 1e3 * median());
    glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_EXP2); glFogf(GL_FOG_DENSITY, 0.7f);
    printf("fog EXP2: %.2f ms\n", 1e3 * median());
    glFogi(GL_FOG_MODE, GL_LINEAR);
    printf("fog LINEAR: %.2f ms\n", 1e3 * median());
    return 0;
}
