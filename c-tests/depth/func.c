/* glDepthFunc with each of the eight functions, one cell each (columns:
 * NEVER LESS EQUAL LEQUAL / GREATER NOTEQUAL GEQUAL ALWAYS). The depth buffer
 * is cleared to 0.75 with glClearDepth; a grey square at depth 0.4 is drawn
 * with GL_ALWAYS, then three bars cross it: green nearer (0.2), blue at the
 * square's depth (0.4) and red farther (0.7), each also over cleared depth. */
#include "harness.h"

TEST_SIZE(256, 128);

static void bar(float x, float y, float w, float h, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x, y, z);
    glVertex3f(x + w, y, z);
    glVertex3f(x + w, y + h, z);
    glVertex3f(x, y + h, z);
    glEnd();
}

/* With glOrtho(..., -1, 1) and an identity modelview, window depth is
 * (1 - z) / 2. */
static float z_for_depth(float depth) { return 1.0f - 2.0f * depth; }

void scene(void)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(0.75);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_DEPTH_TEST);

    for (int i = 0; i < 8; i++) {
        float x0 = (i % 4) * 64.0f, y0 = (i < 4) ? 64.0f : 0.0f;
        glDepthFunc(GL_ALWAYS);
        glColor3f(0.5f, 0.5f, 0.5f);
        bar(x0 + 4.3f, y0 + 4.3f, 36.0f, 56.0f, z_for_depth(0.4f));
        glDepthFunc(funcs[i]);
        glColor3f(0, 1, 0);
        bar(x0 + 2.2f, y0 + 8.4f, 59.5f, 10.0f, z_for_depth(0.2f));
        glColor3f(0, 0, 1);
        bar(x0 + 2.2f, y0 + 26.4f, 59.5f, 10.0f, z_for_depth(0.4f));
        glColor3f(1, 0, 0);
        bar(x0 + 2.2f, y0 + 44.4f, 59.5f, 10.0f, z_for_depth(0.7f));
    }
    glDisable(GL_DEPTH_TEST);
}
