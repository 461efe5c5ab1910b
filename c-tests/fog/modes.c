/* Each fog mode over a perspective depth range: three rows (LINEAR, EXP, EXP2)
 * of a long smooth-coloured floor strip receding from z = -1 to z = -30,
 * fog colour light blue; the last column of each row uses different
 * parameters (LINEAR start = end, EXP density 0, EXP2 dense). */
#include "harness.h"

TEST_SIZE(192, 192);

static void strip(float x0, float x1)
{
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 12; i++) {
        float t = i / 12.0f, z = -1.0f - 29.0f * t;
        glColor3f(1.0f - t, 0.3f + 0.5f * t, 0.2f);
        glVertex3f(x0, -1.0f, z);
        glVertex3f(x1, -1.0f, z);
    }
    glEnd();
}

void scene(void)
{
    static const GLfloat fog_color[4] = {0.6f, 0.7f, 0.9f, 1.0f};
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    for (int row = 0; row < 3; row++) {
        for (int col = 0; col < 2; col++) {
            glViewport(col == 0 ? 0 : 128, row * 64, col == 0 ? 128 : 64, 64);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glFrustum(-0.5, 0.5, -0.25, 0.25, 0.5, 40.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glFogi(GL_FOG_MODE, modes[row]);
            if (col == 0) {
                glFogf(GL_FOG_START, 3.0f);
                glFogf(GL_FOG_END, 25.0f);
                glFogf(GL_FOG_DENSITY, row == 1 ? 0.08f : 0.06f);
            } else {
                glFogf(GL_FOG_START, 8.0f);
                glFogf(GL_FOG_END, 8.0f);
                glFogf(GL_FOG_DENSITY, row == 1 ? 0.0f : 0.3f);
            }
            strip(-4.0f, 4.0f);
        }
    }
    GLint mode; GLfloat d, c[4];
    glGetIntegerv(GL_FOG_MODE, &mode);
    glGetFloatv(GL_FOG_DENSITY, &d);
    glGetFloatv(GL_FOG_COLOR, c);
    CHECK(mode == GL_EXP2, "fog mode %x", mode);
    CHECK(d == 0.3f, "density %g", d);
    CHECK(c[2] == 0.9f, "fog colour %g", c[2]);
    glFogf(GL_FOG_DENSITY, -1.0f);
    CHECK(glGetError() == GL_INVALID_VALUE, "negative density");
    glFogi(GL_FOG_MODE, GL_LINE);
    CHECK(glGetError() == GL_INVALID_ENUM, "bad mode");
    glGetFloatv(GL_FOG_DENSITY, &d);
    CHECK(d == 0.3f, "density unchanged %g", d);
    glDisable(GL_FOG);
}
