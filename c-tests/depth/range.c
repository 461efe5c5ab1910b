/* glDepthRange: two overlapping squares; the one nearer in z is drawn with
 * glDepthRange(0.5, 1) and the farther one with glDepthRange(0, 0.5), so the
 * farther one wins (left). On the right a reversed range glDepthRange(1, 0)
 * with GL_GREATER gives the ordinary near-wins picture. */
#include "harness.h"

static void square(float x, float y, float s, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x, y, z); glVertex3f(x + s, y, z);
    glVertex3f(x + s, y + s, z); glVertex3f(x, y + s, z);
    glEnd();
}

void scene(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    glDepthRange(0.5, 1.0);
    glColor3f(1, 0, 0); square(8.3f, 30.4f, 40.0f, 0.9f);   /* near in z */
    glDepthRange(0.0, 0.5);
    glColor3f(0, 1, 0); square(24.3f, 46.4f, 36.0f, -0.9f); /* far in z, wins */

    glClearDepth(0.0);
    glScissor(64, 0, 64, 128);
    glEnable(GL_SCISSOR_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glDepthRange(1.0, 0.0);
    glDepthFunc(GL_GREATER);
    glColor3f(0, 0, 1); square(72.3f, 30.4f, 40.0f, -0.5f);
    glColor3f(1, 1, 0); square(88.3f, 46.4f, 36.0f, 0.5f);  /* nearer: wins */
    glColor3f(1, 0, 1); square(80.3f, 10.4f, 20.0f, -0.9f); /* farther than blue */

    glDepthRange(0.0, 1.0);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
}
