/* glRotate, glTranslate and glScale composed: a windmill of eight blades,
 * each rotated about the hub, translated out and scaled non-uniformly, and a
 * mirrored copy via a negative scale (which flips the winding). */
#include "harness.h"

static void blade(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1); glVertex2f(0.0f, 0.0f);
    glColor3f(1, 0, 0); glVertex2f(1.0f, -0.15f);
    glColor3f(0, 0, 1); glVertex2f(1.0f, 0.2f);
    glEnd();
}

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(-0.7f, 0.6f, 0.0f);
    for (int i = 0; i < 8; i++) {
        glPushMatrix();
        glRotatef(i * 45.0f + 5.0f, 0.0f, 0.0f, 1.0f);
        glTranslatef(0.1f, 0.0f, 0.0f);
        glScalef(1.0f + 0.05f * i, 1.0f, 1.0f);
        blade();
        glPopMatrix();
    }
    glLoadIdentity();
    glTranslatef(1.2f, -1.2f, 0.0f);
    glScalef(-0.6f, 0.6f, 1.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT); /* the mirrored blades are clockwise: back faces, kept */
    for (int i = 0; i < 4; i++) {
        glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
        blade();
    }
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
}
