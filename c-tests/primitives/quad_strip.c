/* GL_QUAD_STRIP: a curved band of quads with per-vertex colours; a final
 * odd vertex is ignored. */
#include "harness.h"
#include <math.h>

void scene(void)
{
    glClearColor(0.0f, 0.1f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 8; i++) {
        float a = 0.15f + i * 0.35f;
        glColor3f(i / 8.0f, 0.2f, 1.0f - i / 8.0f);
        glVertex2f(64.3f + 30.0f * cosf(a), 40.2f + 30.0f * sinf(a));
        glColor3f(1.0f, i / 8.0f, 0.0f);
        glVertex2f(64.3f + 58.0f * cosf(a), 40.2f + 58.0f * sinf(a));
    }
    glColor3f(1, 1, 1);
    glVertex2f(2.0f, 2.0f); /* odd vertex: ignored */
    glEnd();
}
