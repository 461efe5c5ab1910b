/* Fog coordinates: GL_FOG_COORD_SRC = GL_FOG_COORD with glFogCoordf per
 * vertex (a ramp 0..10 across a quad, LINEAR 0..10), a constant coordinate
 * on a perspective quad (fog independent of depth), glFogCoord in a display
 * list, and back to GL_FRAGMENT_DEPTH. */
#include "harness.h"

#ifndef GL_FOG_COORD_SRC
#define GL_FOG_COORD_SRC 0x8450
#define GL_FOG_COORD 0x8451
#define GL_FRAGMENT_DEPTH 0x8452
#endif
void glFogCoordf(GLfloat);

void scene(void)
{
    static const GLfloat fog_color[4] = {1.0f, 0.2f, 0.2f, 1.0f};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 10.0f);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    GLint src;
    glGetIntegerv(GL_FOG_COORD_SRC, &src);
    CHECK(src == GL_FOG_COORD, "fog coord src %x", src);

    glColor3f(0.1f, 0.9f, 0.3f);
    glBegin(GL_QUADS);
    glFogCoordf(0.0f); glVertex2f(4, 68);
    glFogCoordf(10.0f); glVertex2f(124, 68);
    glFogCoordf(10.0f); glVertex2f(124, 124);
    glFogCoordf(0.0f); glVertex2f(4, 124);
    glEnd();

    /* perspective quad, constant coordinate 4 -> f = 0.6 everywhere */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 0, 64, 64);
    glFogCoordf(4.0f);
    glColor3f(0.2f, 0.3f, 1.0f);
    glBegin(GL_QUADS);
    glVertex3f(-2, -1, -2); glVertex3f(2, -1, -2); glVertex3f(2, -1, -18); glVertex3f(-2, -1, -18);
    glEnd();

    /* display list with fog coordinates */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glFogCoordf(2.0f); glVertex3f(-1, 0.2f, -2);
    glFogCoordf(8.0f); glVertex3f(1, 0.2f, -2);
    glFogCoordf(5.0f); glVertex3f(0, 1.5f, -2);
    glEnd();
    glEndList();
    glCallList(list);

    /* the same perspective quad with fragment depth: fog grows with distance */
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glFogf(GL_FOG_END, 20.0f);
    glViewport(64, 0, 64, 64);
    glBegin(GL_QUADS);
    glVertex3f(-2, -1, -2); glVertex3f(2, -1, -2); glVertex3f(2, -1, -18); glVertex3f(-2, -1, -18);
    glEnd();
    glCallList(list);
    glDisable(GL_FOG);
}
