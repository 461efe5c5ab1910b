/* Clipping at the near and far planes: smooth triangles that pierce the near
 * plane and the far plane of a perspective frustum; clipped vertices get
 * interpolated colours. */
#include "harness.h"

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glBegin(GL_QUADS);
    /* starts in front of the near plane (z = -2): cut along the bottom */
    glColor3f(1, 0, 0); glVertex3f(-1.5f, -1.2f, -1.0f);
    glColor3f(0, 1, 0); glVertex3f(1.5f, -1.2f, -1.0f);
    glColor3f(0, 0, 1); glVertex3f(1.5f, 1.5f, -8.0f);
    glColor3f(1, 1, 1); glVertex3f(-1.5f, 1.5f, -8.0f);
    glEnd();

    glBegin(GL_TRIANGLES);
    /* reaches past the far plane (z = -10): its far tip is cut off */
    glColor3f(1, 1, 0); glVertex3f(2.0f, -3.0f, -5.0f);
    glColor3f(0, 1, 1); glVertex3f(4.5f, -3.0f, -5.0f);
    glColor3f(1, 0, 1); glVertex3f(9.0f, 5.0f, -18.0f);
    /* crosses both planes */
    glColor3f(1, 0.5f, 0); glVertex3f(-0.9f, -0.2f, -1.0f);
    glColor3f(0, 0.5f, 1); glVertex3f(-0.5f, 0.1f, -1.0f);
    glColor3f(0.5f, 1, 0); glVertex3f(-2.0f, 3.0f, -16.0f);
    glEnd();
}
