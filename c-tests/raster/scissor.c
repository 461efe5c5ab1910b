/* glScissor limits both glClear and drawing: three scissored clears in
 * different colours, then a smooth triangle covering the window drawn
 * through a fourth scissor box; the scissor box may extend past the window. */
#include "harness.h"

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_SCISSOR_TEST);

    glScissor(4, 4, 40, 30);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(100, 90, 100, 100); /* runs past the top right corner */
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(50, 10, 0, 40);     /* empty: clears nothing */
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glScissor(30, 40, 70, 45);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex2f(-20.0f, -20.0f);
    glColor3f(0, 1, 1); glVertex2f(160.0f, 10.0f);
    glColor3f(1, 0, 1); glVertex2f(50.0f, 160.0f);
    glEnd();
    glDisable(GL_SCISSOR_TEST);

    /* the scissor test off again: this strip is whole */
    glColor3f(0, 1, 0);
    glRectf(2.2f, 100.3f, 60.6f, 108.4f);
}
