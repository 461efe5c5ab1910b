/* The raster position: transformed by modelview and projection (ortho and
 * perspective, glRasterPos4 with w != 1), clipped like a point against the
 * view volume (x, y, near, far) and user clip planes, the raster colour and
 * texture coordinates latched at glRasterPos, glWindowPos with the depth
 * range, and in display lists. Each case draws a small bitmap (a filled
 * 6x6 square) so the picture shows where the position went; with
 * lighting on, the raster colour is lit like a vertex. The state
 * queries are checked numerically against the values Mesa reports.
 * fixedgl-test: tolerance=1 */
#include "common.h"

static const GLubyte square[6] = {0xFC, 0xFC, 0xFC, 0xFC, 0xFC, 0xFC};

static void mark(void)
{
    glBitmap(6, 6, 3.0f, 3.0f, 0.0f, 0.0f, square);
}

static int near(float a, float b) { return fabsf(a - b) < 1e-4f; }

void scene(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLfloat v[4];
    GLint valid;

    /* Ortho -1..1 over the 128x128 window. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
    glTexCoord4f(1, 2, 3, 4);
    glRasterPos4f(0.5f, 0.5f, 0.5f, 2.0f);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    CHECK(near(v[0], 80) && near(v[1], 80) && near(v[2], 0.625f) && near(v[3], 2), "rasterpos4 %g %g %g %g", v[0], v[1], v[2], v[3]);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
    CHECK(near(v[0], 0.2f) && near(v[3], 0.8f), "raster colour %g %g %g %g", v[0], v[1], v[2], v[3]);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
    CHECK(v[0] == 1 && v[1] == 2 && v[2] == 3 && v[3] == 4, "raster texcoords %g %g %g %g", v[0], v[1], v[2], v[3]);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    CHECK(near(v[0], 0.866025f), "raster distance %g", v[0]);
    glColor3f(1, 1, 1); /* the latched colour is still used */
    mark();

    /* Translated and rotated modelview. */
    glColor3f(1, 0.5f, 0);
    for (int i = 0; i < 8; i++) {
        glPushMatrix();
        glRotatef(i * 45.0f, 0, 0, 1);
        glTranslatef(0.6f, 0, 0);
        glRasterPos2f(0, 0);
        mark();
        glPopMatrix();
    }

    /* Outside x, y, near and far: invalid; drawing is suppressed. */
    static const float outside[4][3] = {{1.2f, 0, 0}, {0, -1.01f, 0}, {0, 0, 1.5f}, {0, 0, -1.5f}};
    for (int i = 0; i < 4; i++) {
        glRasterPos3fv(outside[i]);
        glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        CHECK(!valid, "outside %d is valid", i);
        mark();
    }
    glRasterPos2f(-1.0f, -1.0f); /* on the boundary: valid */
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(valid, "corner invalid");
    glColor3f(0, 1, 0);
    glRasterPos2f(-0.9f, -0.9f);
    mark();

    /* A user clip plane x > -0.2 (eye space). */
    GLdouble plane[4] = {1, 0, 0, 0.2};
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glColor3f(1, 0, 1);
    for (int i = 0; i < 6; i++) {
        glRasterPos2f(-0.5f + i * 0.15f, -0.6f);
        glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        CHECK(valid == (-0.5f + i * 0.15f >= -0.2f), "plane case %d valid %d", i, valid);
        mark();
    }
    glDisable(GL_CLIP_PLANE0);

    /* Perspective. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(0.3f, 0.8f, 1);
    for (int i = 0; i < 5; i++) {
        glRasterPos3f(-0.5f + i * 0.4f, 0.5f, -2.0f - i);
        mark();
    }
    glRasterPos3f(0, 0, -0.5f); /* in front of the near plane */
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(!valid, "in front of near is valid");
    glRasterPos3f(0.3f, 0.2f, -4.0f);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    CHECK(near(v[0], sqrtf(0.09f + 0.04f + 16.0f)), "perspective distance %g", v[0]);

    /* glWindowPos: window coordinates, z through the depth range, always valid. */
    glWindowPos3f(3.5f, 4.5f, 0.25f);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    CHECK(v[0] == 3.5f && v[1] == 4.5f && v[2] == 0.25f && v[3] == 1, "windowpos %g %g %g %g", v[0], v[1], v[2], v[3]);
    glDepthRange(0.5, 1);
    glWindowPos3f(100, 10, 0.5f);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    CHECK(near(v[2], 0.75f), "windowpos depth range %g", v[2]);
    glDepthRange(0, 1);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    CHECK(v[0] == 0, "windowpos distance %g", v[0]);
    glColor3f(1, 1, 0);
    glWindowPos2i(120, 120);
    mark();
    glWindowPos2s(110, 120);
    mark();
    GLdouble wd[2] = {100.0, 120.0};
    glWindowPos2dv(wd);
    mark();

    /* Lit raster positions: the colour is the lighting of the raster
     * position's vertex (normal, material, light), then latched. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat light_pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    GLfloat diffuse[4] = {0.9f, 0.6f, 0.2f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    for (int i = 0; i < 6; i++) {
        float a = i * 0.5f;
        glNormal3f(sinf(a), 0.0f, cosf(a));
        glRasterPos2f(-0.9f + i * 0.12f, 0.2f);
        mark();
    }
    glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
    glDisable(GL_LIGHTING);
    glColor3f(0, 0, 1); /* unlit again */
    glRasterPos2f(-0.9f, 0.05f);
    mark();

    /* In a display list. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(1, 0.2f, 0.2f);
    glWindowPos2i(10, 120);
    mark();
    /* A zero-size move (Mesa 22.3 raises GL_OUT_OF_MEMORY compiling a null
     * bitmap into a list, so a real pointer is passed here). */
    glBitmap(0, 0, 0, 0, 10, 0, square);
    mark();
    glEndList();
    glCallList(list);
    glWindowPos2i(0, 0);
    glCallList(list);
    glDeleteLists(list, 1);
    CHECK(glGetError() == GL_NO_ERROR, "error pending");
}
