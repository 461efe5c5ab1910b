/* glPushMatrix / glPopMatrix on the modelview and projection stacks: a
 * hierarchy three levels deep, and a projection pushed and replaced for an
 * inset, then restored. glGet of the stack depths is checked. */
#include "harness.h"

static void square(float r, float g, float b)
{
    glColor3f(r, g, b);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
}

void scene(void)
{
    GLint depth;
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glPushMatrix();
    glTranslatef(-1.0f, -1.0f, 0.0f);
    square(1, 0, 0);
    glPushMatrix();
    glTranslatef(0.9f, 0.2f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.7f, 0.7f, 1.0f);
    square(0, 1, 0);
    glPushMatrix();
    glTranslatef(0.9f, 0.4f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    square(0, 0, 1);
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    CHECK(depth == 4, "modelview stack depth %d, expected 4", depth);
    glPopMatrix();
    glPopMatrix();
    glTranslatef(0.0f, 1.6f, 0.0f); /* back at level 1: only the first translate applies */
    square(1, 1, 0);
    glPopMatrix();

    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(-8.0, 2.0, -8.0, 2.0, -1.0, 1.0); /* small squares at the top right */
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1.2f, 1.2f, 0.0f);
    square(1, 0, 1);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &depth);
    CHECK(depth == 2, "projection stack depth %d, expected 2", depth);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1.3f, -1.3f, 0.0f);
    square(0, 1, 1); /* back in the first projection */
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    CHECK(depth == 1, "modelview stack depth %d, expected 1", depth);
}
