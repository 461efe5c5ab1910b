/* glDepthMask: with the mask off, a near square is drawn but leaves the
 * depth buffer alone, so a farther square drawn later still covers it
 * (left). With the mask on, the near square hides the far one (right).
 * glClear honours the depth mask too: a depth clear with the mask off keeps
 * the old depth (bottom strip). */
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
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    /* left: near yellow square with the mask off, then far blue */
    glDepthMask(GL_FALSE);
    glColor3f(1, 1, 0); square(8.3f, 48.4f, 40.0f, 0.5f);
    glDepthMask(GL_TRUE);
    glColor3f(0, 0, 1); square(24.3f, 64.4f, 36.0f, -0.5f);

    /* right: the same with the mask on */
    glColor3f(1, 1, 0); square(72.3f, 48.4f, 40.0f, 0.5f);
    glColor3f(0, 0, 1); square(88.3f, 64.4f, 36.0f, -0.5f);

    /* bottom: write near depth, clear depth with the mask off (no effect),
     * then a far green bar must still fail */
    glColor3f(1, 0, 0); square(8.3f, 4.4f, 36.0f, 0.8f);
    glDepthMask(GL_FALSE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthMask(GL_TRUE);
    glColor3f(0, 1, 0);
    glBegin(GL_QUADS);
    glVertex3f(2.2f, 14.4f, 0.0f); glVertex3f(120.1f, 14.4f, 0.0f);
    glVertex3f(120.1f, 28.3f, 0.0f); glVertex3f(2.2f, 28.3f, 0.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}
