/* fixedgl-test: tolerance=1 diff-cap=12% coverage-cap=6% */
/* GL_POLYGON_SMOOTH with SRC_ALPHA / ONE_MINUS_SRC_ALPHA blending: a fan of
 * thin and wide triangles. llvmpipe ignores GL_POLYGON_SMOOTH (measured:
 * no fragment gets a partial alpha), fixedgl writes coverage into alpha as
 * the spec says, so only the edge pixels differ: the caps above bound
 * them (see docs/FRAGMENT.md). */
#include "harness.h"
#include <math.h>

void scene(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_POLYGON_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 9; i++) {
        float a0 = i * 0.7f, a1 = a0 + 0.25f + 0.05f * i;
        glColor4f(1.0f, 0.2f + 0.08f * i, 0.1f, 1.0f);
        glVertex2f(64.3f, 64.2f);
        glVertex2f(64.3f + 60 * cosf(a0), 64.2f + 60 * sinf(a0));
        glVertex2f(64.3f + 60 * cosf(a1), 64.2f + 60 * sinf(a1));
    }
    glEnd();
    glDisable(GL_BLEND);
    glDisable(GL_POLYGON_SMOOTH);
}
