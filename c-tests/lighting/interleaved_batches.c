/* Many lit strips whose triangles wait for the raster worker, interleaved
 * with everything that must see them drawn first or must not overtake them:
 * state changes between strips (depth function, blending, colour mask),
 * lines and points (drawn at once), a glClear of part of the depth buffer
 * through the scissor, glCopyPixels of a finished region, and a mid-frame
 * glReadPixels whose values are checked and drawn back as a bar; then
 * textured strips, the texture changed by glTexSubImage2D between them
 * (the strips drawn before must keep the texels they were drawn with).
 * 256 x 256; each band of strips has more than 4096 vertices. */
#include "harness.h"
#include <math.h>

TEST_SIZE(256, 256);

/* A wavy sheet of `rows` quad strips over x in [x0, x1], y in [y0, y1]. */
static void sheet(float x0, float x1, float y0, float y1, int rows, int cols, float phase)
{
    for (int r = 0; r < rows; r++) {
        float ya = y0 + (y1 - y0) * r / rows, yb = y0 + (y1 - y0) * (r + 1) / rows;
        glBegin(GL_QUAD_STRIP);
        for (int c = 0; c <= cols; c++) {
            float x = x0 + (x1 - x0) * c / cols;
            float za = 0.3f * sinf(x * 3.1f + ya * 2.3f + phase);
            float zb = 0.3f * sinf(x * 3.1f + yb * 2.3f + phase);
            glNormal3f(-0.3f * cosf(x * 3.1f + ya * 2.3f + phase), 0.2f, 1.0f);
            glVertex3f(x, ya, za);
            glNormal3f(-0.3f * cosf(x * 3.1f + yb * 2.3f + phase), 0.2f, 1.0f);
            glVertex3f(x, yb, zb);
        }
        glEnd();
    }
}

void scene(void)
{
    static const GLfloat light_pos[4] = {0.4f, 0.7f, 1.0f, 0.0f};
    static const GLfloat spec[4] = {0.4f, 0.4f, 0.4f, 1.0f};
    GLubyte probe[4 * 4];

    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);

    /* Band 1: 40 strips x 130 vertices, colour changed between strips. */
    glColor3f(0.8f, 0.3f, 0.2f);
    sheet(-1.0f, 1.0f, 0.2f, 1.0f, 20, 64, 0.0f);
    glDepthFunc(GL_LEQUAL);
    glColor3f(0.2f, 0.7f, 0.3f);
    sheet(-1.0f, 1.0f, 0.2f, 1.0f, 20, 64, 1.3f);

    /* Lines and points are drawn at once: after the strips before them. */
    glDisable(GL_LIGHTING);
    glColor3f(1, 1, 0);
    glBegin(GL_LINES);
    for (int i = 0; i < 16; i++) {
        glVertex3f(-1.0f + i / 8.0f, 0.2f, 1.5f);
        glVertex3f(-0.9f + i / 8.0f, 1.0f, 1.5f);
    }
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int i = 0; i < 16; i++)
        glVertex3f(-0.95f + i / 8.0f, 0.6f, 1.5f);
    glEnd();
    glEnable(GL_LIGHTING);

    /* The pixels read here must hold every fragment drawn so far. */
    glReadPixels(64, 180, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, probe);
    CHECK(probe[3] == 255, "alpha read back %d", probe[3]);

    /* Clear a window of the depth buffer only, then band 2 over it with
     * blending and a colour mask. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(96, 0, 64, 256);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.3f, 0.4f, 0.9f, 0.6f);
    sheet(-1.0f, 1.0f, -0.4f, 0.6f, 20, 64, 2.1f);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glColor4f(0.9f, 0.9f, 0.2f, 0.5f);
    sheet(-1.0f, 1.0f, -0.4f, 0.6f, 20, 64, 0.4f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_BLEND);

    /* Copy a finished region down, then draw band 3 partly over the copy. */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glRasterPos3f(-0.9375f, -0.9375f, 0.0f); /* window (8, 8) */
    glCopyPixels(0, 200, 64, 40, GL_COLOR);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glColor3f(0.9f, 0.5f, 0.8f);
    sheet(-0.6f, 1.0f, -1.0f, -0.5f, 40, 64, 0.9f);

    /* Textured strips at the bottom left, the texture changed in between. */
    {
        GLubyte texels[8 * 8 * 3], dark[4 * 4 * 3];
        GLuint name;
        for (int i = 0; i < 64; i++) {
            int on = ((i % 8) / 2 + (i / 16)) % 2;
            texels[3 * i] = on ? 230 : 40;
            texels[3 * i + 1] = on ? 200 : 60;
            texels[3 * i + 2] = on ? 90 : 160;
        }
        for (int i = 0; i < 16 * 3; i++)
            dark[i] = (GLubyte)(20 + 10 * (i % 3));
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
        glEnable(GL_TEXTURE_2D);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glColor3f(1, 1, 1);
        for (int k = 0; k < 2; k++) {
            float y0 = -0.45f + 0.2f * k;
            for (int r = 0; r < 8; r++) {
                float ya = y0 + 0.02f * r, yb = ya + 0.02f;
                glBegin(GL_QUAD_STRIP);
                for (int c = 0; c <= 16; c++) {
                    float x = -1.0f + 0.05f * c;
                    glTexCoord2f(c / 4.0f, r / 4.0f);
                    glVertex3f(x, ya, 0.0f);
                    glTexCoord2f(c / 4.0f, (r + 1) / 4.0f);
                    glVertex3f(x, yb, 0.0f);
                }
                glEnd();
            }
            /* Darkens the texture's lower left quarter for the second band. */
            glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, dark);
        }
        glDisable(GL_TEXTURE_2D);
        glDepthFunc(GL_LEQUAL);
        glDeleteTextures(1, &name);
    }

    /* The probe drawn back as a bar, unlit, at the bottom right. */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glColor4ub(probe[0], probe[1], probe[2], 255);
    glRectf(0.7f, -1.0f, 1.0f, -0.9f);
}
