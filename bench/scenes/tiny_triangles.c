/* Many tiny triangles: a 256 x 256 grid of sub-pixel-to-2-pixel smooth
 * triangles (131072 triangles) over the 512 x 512 window.
 * fixedgl-bench: vertices=393216 pixels=262144 kind=vertex */
#include "harness.h"
TEST_SIZE(512, 512);

void scene(void)
{
    int i, j;
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    for (j = 0; j < 256; j++) {
        for (i = 0; i < 256; i++) {
            float x = (float)i, y = (float)j;
            glColor3f(i / 255.0f, j / 255.0f, 0.5f);
            glVertex2f(x, y); glVertex2f(x + 1, y); glVertex2f(x + 1, y + 1);
            glColor3f(0.5f, i / 255.0f, j / 255.0f);
            glVertex2f(x, y); glVertex2f(x + 1, y + 1); glVertex2f(x, y + 1);
        }
    }
    glEnd();
}
