/* Consecutive glBegin(GL_QUADS) blocks form one draw in Mesa (its vbo merges
 * them), and a draw with any vertex outside the view volume splits its quads
 * on the other diagonal. Left: a quad alone. Right: the same quad followed by
 * a quad block whose vertices are off-screen — the visible quad's smooth
 * colours change with the diagonal. Bottom left: a redundant glEnable (dither
 * is on already) changes nothing and does not break the merge; bottom right:
 * a real state change does, a current-colour change does not. */
#include "harness.h"
TEST_SIZE(128, 128);

static void quad(float x, float y)
{
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(x, y);
    glColor3f(0, 1, 0); glVertex2f(x + 56, y);
    glColor3f(0, 0, 1); glVertex2f(x + 56, y + 56);
    glColor3f(1, 1, 1); glVertex2f(x, y + 56);
    glEnd();
}

static void offscreen_quad(void)
{
    glBegin(GL_QUADS);
    glColor3f(0, 0, 0);
    glVertex2f(10, -30); glVertex2f(20, -30); glVertex2f(20, -20); glVertex2f(10, -20);
    glEnd();
}

void scene(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    quad(4, 68);
    glFinish();
    quad(68, 68);
    offscreen_quad();
    glFinish();
    quad(4, 4);
    glEnable(GL_DITHER);
    offscreen_quad();
    glFinish();
    quad(68, 4);
    glColor3f(0.5f, 0.5f, 0.5f);
    glDisable(GL_DITHER);
    offscreen_quad();
}
