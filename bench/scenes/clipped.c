/* Heavily clipped geometry: 2000 large smooth triangles in perspective that
 * cross the near plane and the sides of the view volume, two user planes on.
 * fixedgl-bench: vertices=6000 pixels=0 kind=clip */
#include "harness.h"
TEST_SIZE(512, 512);

void scene(void)
{
    int i;
    unsigned s = 12345u;
    double plane0[4] = { 1, 0.2, 0, 0.8 }, plane1[4] = { -0.3, 1, 0, 0.9 };
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClipPlane(GL_CLIP_PLANE0, plane0);
    glClipPlane(GL_CLIP_PLANE1, plane1);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6000; i++) {
        float r[3];
        int k;
        for (k = 0; k < 3; k++) {
            s = s * 1664525u + 1013904223u;
            r[k] = (float)(s >> 8) / 16777216.0f;
        }
        glColor3f(r[0], r[1], r[2]);
        glVertex3f(r[0] * 8 - 4, r[1] * 8 - 4, -r[2] * 12 + 0.5f);
    }
    glEnd();
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);
}
