/* glColorMask: white quads drawn with one channel enabled at a time over a
 * grey background, a clear with only green enabled, and alpha masked off
 * (the alpha channel of the picture keeps the clear value 0.5). */
#include "harness.h"

void scene(void)
{
    glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    glRectf(4.3f, 68.4f, 40.2f, 124.6f);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    glRectf(46.3f, 68.4f, 82.2f, 124.6f);
    glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE);
    glRectf(88.3f, 68.4f, 124.2f, 124.6f);

    glColor4f(0.0f, 0.0f, 0.0f, 0.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    glRectf(4.3f, 36.4f, 60.2f, 62.6f);   /* black, alpha stays 0.5 */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glRectf(66.3f, 36.4f, 124.2f, 62.6f); /* only alpha becomes 0 */

    glEnable(GL_SCISSOR_TEST);
    glScissor(4, 4, 120, 26);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);     /* only green changes */
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}
