/* Immediate-mode call overhead: 1 048 576 glColor3f + glVertex3f pairs in
 * one glBegin(GL_POINTS) / glEnd, every point outside the view volume, so
 * the frame time is the cost of the calls, the transform and the clip test
 * (ns per vertex = frame time / vertices). 512 x 512.
 * fixedgl-bench: vertices=1048576 pixels=0 kind=calls */
#include "harness.h"
TEST_SIZE(512, 512);

void scene(void)
{
    int i;
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_POINTS);
    for (i = 0; i < 1048576; i++) {
        float t = (float)(i & 1023) / 1024.0f;
        glColor3f(t, 1.0f - t, 0.5f);
        /* x in [2, 3): right of the clip volume (|x| <= w = 1). */
        glVertex3f(2.0f + t, t - 0.5f, 0.0f);
    }
    glEnd();
}
