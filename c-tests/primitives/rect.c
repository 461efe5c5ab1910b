/* glRect in its four argument types; a rectangle given with its corners
 * reversed is wound clockwise and is culled as a back face. */
#include "harness.h"

void scene(void)
{
    static const GLdouble d1[2] = {70.25, 8.5}, d2[2] = {120.75, 40.25};
    static const GLshort s1[2] = {8, 50}, s2[2] = {40, 80};

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glColor3f(1, 0, 0);
    glRectf(8.3f, 8.4f, 60.6f, 40.2f);
    glColor3f(0, 1, 0);
    glRectdv(d1, d2);
    glColor3f(0, 0, 1);
    glRectsv(s1, s2);
    glColor3ub(255, 255, 0);
    glRecti(50, 50, 120, 80);

    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glColor3f(1, 0, 1);
    glRectf(60.2f, 90.4f, 8.1f, 120.3f);   /* x reversed: clockwise, culled */
    glColor3f(0, 1, 1);
    glRectf(70.2f, 90.3f, 120.1f, 120.4f); /* counter-clockwise, drawn */
    glDisable(GL_CULL_FACE);
}
