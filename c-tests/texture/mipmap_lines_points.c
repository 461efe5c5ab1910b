/* Mipmapped textures on lines and points. The 64 x 64 texture has all seven
 * levels, each a single colour of its own, and the minification filter is
 * NEAREST_MIPMAP_NEAREST, so every fragment shows the level its level of
 * detail chose. Lines run with texture coordinates that advance 1/64, 1/8,
 * 1/2 and 2 texels a pixel along them (λ = -6, -3, -1 and 1), one-pixel and
 * three-pixel wide, in x and in y, and two antialiased lines at 4 texels a
 * pixel (level 2). A perspective line recedes along x, so its λ grows along
 * it. Points of size 1 and 5: ρ is 1 for a point (GL 1.4 §3.8.8), λ = 0, so
 * they magnify (level 0) until TEXTURE_MIN_LOD = 2 clamps λ up to 2.
 * Diagonal lines are left out: llvmpipe measures ρ per major-axis pixel, the
 * spec along the line (docs/MESA-DIFFERENCES.md). */
#include "common.h"
TEST_SIZE(256, 256);

static const GLubyte level_colours[7][3] = {
    {255, 40, 40}, {40, 220, 40}, {60, 80, 255}, {240, 230, 30},
    {230, 40, 230}, {30, 230, 230}, {250, 250, 250}};

void scene(void)
{
    begin_scene();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int level = 0, size = 64; size >= 1; level++, size /= 2) {
        for (int i = 0; i < size * size; i++) {
            memcpy(texels + 4 * i, level_colours[level], 3);
            texels[4 * i + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    glViewport(0, 0, 256, 256);
    harness_pixel_ortho();

    static const float texels_per_pixel[4] = {1.0f / 64, 1.0f / 8, 0.5f, 2.0f};
    for (int k = 0; k < 4; k++) {
        float length = 100.0f;
        float span = texels_per_pixel[k] * length / 64.0f;
        for (int w = 0; w < 2; w++) {
            glLineWidth(w ? 3.0f : 1.0f);
            float y = 10.5f + 30.0f * k + 12.0f * w;
            glBegin(GL_LINES);
            glTexCoord2f(0.0f, 0.0f); glVertex2f(10.5f, y);
            glTexCoord2f(span, 0.0f); glVertex2f(10.5f + length, y);
            glEnd();
            float x = 140.5f + 28.0f * k + 12.0f * w;
            glBegin(GL_LINES);
            glTexCoord2f(0.0f, 0.0f); glVertex2f(x, 10.5f);
            glTexCoord2f(0.0f, span); glVertex2f(x, 10.5f + length);
            glEnd();
        }
    }
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(10.5f, 140.5f);
    glTexCoord2f(4.0f * 100 / 64.0f, 0.0f); glVertex2f(110.5f, 140.5f);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(240.5f, 120.5f);
    glTexCoord2f(0.0f, 4.0f * 100 / 64.0f); glVertex2f(240.5f, 220.5f);
    glEnd();
    glDisable(GL_BLEND);
    glDisable(GL_LINE_SMOOTH);
    glLineWidth(1.0f);

    /* A receding line: eye z from -2 to -40 under a frustum, s over 0..64. */
    glViewport(0, 150, 256, 40);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.2, 0.2, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_LINES);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-1.9f, 0.05f, -2.0f);
    glTexCoord2f(64.0f, 0.0f); glVertex3f(30.0f, 0.05f, -40.0f);
    glEnd();

    glViewport(0, 0, 256, 256);
    harness_pixel_ortho();
    for (int lod = 0; lod < 2; lod++) {
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, lod ? 2.0f : -1000.0f);
        for (int s = 0; s < 2; s++) {
            glPointSize(s ? 5.0f : 1.0f);
            glBegin(GL_POINTS);
            for (int k = 0; k < 4; k++) {
                glTexCoord2f(0.1f * k, 0.2f);
                glVertex2f(20.5f + 30.0f * k + 12.0f * s, 200.5f + 20.0f * lod);
            }
            glEnd();
        }
    }
}
