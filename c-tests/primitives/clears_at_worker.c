/* Large glClears between batches of strip triangles: fixedgl sends a clear
 * of at least 65 536 pixels to its raster worker, to be done there in order
 * with the batches sent before and after it (src/raster/worker.rs,
 * Drawable::clear). Depth, colour under a channel mask, a scissored colour
 * and depth clear, and stencil, with reads between; the picture must be
 * Mesa's all the same. */
#include "harness.h"
#include <math.h>

TEST_SIZE(320, 256);

/* 40 quad strips of 48 quads filling most of the buffer at depth z (window
 * units through the ortho projection below), coloured by (r, g, b). */
static void sheet(float z, float r, float g, float b, float phase)
{
    for (int j = 0; j < 40; j++) {
        float y0 = 6.0f + j * 6.1f, y1 = y0 + 6.1f;
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 48; i++) {
            float x = 4.0f + i * 6.4f;
            float w = 0.3f * sinf(0.13f * x + phase) * cosf(0.11f * y0 + phase);
            glColor3f(r * (0.6f + w), g * (0.5f + 0.01f * j), b * (0.4f + 0.01f * i));
            glVertex3f(x, y1, z + w);
            glVertex3f(x + 0.4f, y0, z + w);
        }
        glEnd();
    }
}

void scene(void)
{
    GLubyte probe[4];
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 256, -4, 4);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);

    /* A near sheet; then only depth is cleared, so a farther one, drawn
     * after, covers it. */
    sheet(1.0f, 1.0f, 0.3f, 0.2f, 0.0f);
    glClear(GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(30.0f, 20.0f, 0.0f);
    glScalef(0.7f, 0.6f, 1.0f);
    sheet(-1.0f, 0.2f, 1.0f, 0.4f, 0.7f);
    glPopMatrix();
    glReadPixels(160, 128, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, probe);

    /* Green and alpha kept: red and blue cleared to 0.8 and 0.9. */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glClearColor(0.8f, 0.0f, 0.9f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    /* A scissored clear of colour and depth (69 000 pixels), then a sheet
     * that passes the depth test only inside the cleared box. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 12, 300, 230);
    glClearColor(0.0f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glPushMatrix();
    glTranslatef(-40.0f, -30.0f, 0.0f);
    sheet(0.5f, 0.3f, 0.4f, 1.0f, 1.9f);
    glPopMatrix();

    /* Stencil: a cleared 1 everywhere, then a sheet drawn only where the
     * stencil is 1 and writing 2; a second clear back to 1 and a sheet
     * drawn where it is 2 draws nothing. */
    glClearStencil(1);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glDisable(GL_DEPTH_TEST);
    glPushMatrix();
    glTranslatef(100.0f, 60.0f, 0.0f);
    glScalef(0.5f, 0.5f, 1.0f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    sheet(0.0f, 1.0f, 1.0f, 0.2f, 2.5f);
    glPopMatrix();
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_EQUAL, 2, 0xff);
    sheet(0.0f, 1.0f, 0.0f, 1.0f, 3.1f);
    glDisable(GL_STENCIL_TEST);
    glReadPixels(40, 40, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, probe);
}
