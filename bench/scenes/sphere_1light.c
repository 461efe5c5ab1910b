/* Vertex/lighting-bound: a lit 64 x 64 quad-strip sphere, one light. 512 x 512.
 * fixedgl-bench: vertices=8320 pixels=0 kind=vertex */
#include "harness.h"
#include <math.h>
TEST_SIZE(512, 512);

void scene(void)
{
    int i, j;
    const int n = 64;
    GLfloat pos[] = { 1, 1, 2, 0 };
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.2, 1.2, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    for (j = 0; j < n; j++) {
        double t0 = M_PI * j / n - M_PI / 2, t1 = M_PI * (j + 1) / n - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            double p = 2 * M_PI * i / n;
            float x0 = (float)(cos(t0) * cos(p)), y0 = (float)sin(t0), z0 = (float)(cos(t0) * sin(p));
            float x1 = (float)(cos(t1) * cos(p)), y1 = (float)sin(t1), z1 = (float)(cos(t1) * sin(p));
            glNormal3f(x1, y1, z1); glVertex3f(x1, y1, z1);
            glNormal3f(x0, y0, z0); glVertex3f(x0, y0, z0);
        }
        glEnd();
    }
    glDisable(GL_LIGHTING);
}
