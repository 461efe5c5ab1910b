/* Thousands of depth-tested strip triangles in three layers of different
 * state, with a pixel read between the second and third: enough vertices
 * for fixedgl's raster worker to be busy when the picture is needed, so the
 * job it has in hand is called back and shared out over the threads
 * (src/raster/worker.rs). The picture must be Mesa's all the same. */
#include "harness.h"
#include <math.h>

TEST_SIZE(192, 160);

/* One wavy sheet of 48 quad strips of 40 quads at depth z (window units
 * through the ortho projection below), coloured by (r, g, b) and position. */
static void sheet(float z, float r, float g, float b, float phase)
{
    for (int j = 0; j < 48; j++) {
        float y0 = 4.0f + j * 3.1f, y1 = y0 + 3.1f;
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 40; i++) {
            float x = 3.0f + i * 4.6f;
            float w = 0.25f * sinf(0.21f * x + phase) * cosf(0.17f * y0 + phase);
            glColor3f(r * (0.5f + w), g * (0.6f + 0.01f * j), b * (0.4f + 0.012f * i));
            glVertex3f(x, y1, z + w);
            glVertex3f(x + 0.3f, y0, z + w);
        }
        glEnd();
    }
}

void scene(void)
{
    GLubyte probe[4];
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 192, 0, 160, -4, 4);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);

    /* Far sheet, smooth; then a nearer one, flat, over its left part. */
    sheet(-2.0f, 1.0f, 0.4f, 0.2f, 0.0f);
    glShadeModel(GL_FLAT);
    glPushMatrix();
    glTranslatef(-70.0f, 20.0f, 0.0f);
    sheet(0.0f, 0.2f, 1.0f, 0.5f, 1.3f);
    glPopMatrix();
    glShadeModel(GL_SMOOTH);

    /* Reading a pixel needs every triangle so far. */
    glReadPixels(96, 80, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, probe);

    /* The nearest sheet, scaled down, in front of both, depth func LEQUAL. */
    glDepthFunc(GL_LEQUAL);
    glPushMatrix();
    glTranslatef(60.0f, -30.0f, 0.0f);
    glScalef(0.6f, 0.9f, 1.0f);
    sheet(1.5f, 0.3f, 0.5f, 1.0f, 2.1f);
    glPopMatrix();
}
