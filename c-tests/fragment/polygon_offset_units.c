/* Polygon offset units in the 24-bit depth buffer: flat quads at several
 * depths, each redrawn with GL_EQUAL after offset units ±1, ±2 (only the
 * unit offsets differ: the second draw passes where depth rounds equal). */
#include "harness.h"

void scene(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_DEPTH_TEST);
    static const float zs[4] = {0.0f, 0.5f, -0.5f, 0.9f};
    static const float units[4] = {-2.0f, -1.0f, 1.0f, 2.0f};
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            float x = j * 32.0f, y = i * 32.0f;
            glDepthFunc(GL_ALWAYS);
            glColor3f(0.4f, 0.4f, 0.4f);
            glBegin(GL_QUADS);
            glVertex3f(x, y, zs[i]); glVertex3f(x + 30, y, zs[i]); glVertex3f(x + 30, y + 30, zs[i]); glVertex3f(x, y + 30, zs[i]);
            glEnd();
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(0.0f, units[j]);
            glDepthFunc(GL_LESS);
            glColor3f(0.1f, 0.9f, 0.2f);
            glBegin(GL_QUADS);
            glVertex3f(x, y + 15, zs[i]); glVertex3f(x + 30, y + 15, zs[i]); glVertex3f(x + 30, y + 30, zs[i]); glVertex3f(x, y + 30, zs[i]);
            glEnd();
            glDepthFunc(GL_GREATER);
            glColor3f(0.9f, 0.2f, 0.1f);
            glBegin(GL_QUADS);
            glVertex3f(x, y, zs[i]); glVertex3f(x + 30, y, zs[i]); glVertex3f(x + 30, y + 15, zs[i]); glVertex3f(x, y + 15, zs[i]);
            glEnd();
            glDisable(GL_POLYGON_OFFSET_FILL);
        }
    }
    glDisable(GL_DEPTH_TEST);
}
