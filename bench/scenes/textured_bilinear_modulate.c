/* Fill-bound, bilinear: 24 overlapping full-screen smooth-shaded quads,
 * each turned a little, with a 128 x 128 RGBA texture magnified, GL_LINEAR,
 * GL_MODULATE over the vertex colours, no mipmaps, depth test on, front to
 * back (z from 0.9 down, glOrtho: the first quad is nearest), so after the
 * first quad most fragments fail the early depth test before texturing.
 * The texture is made once (the first frame). 512 x 512.
 * fixedgl-bench: vertices=96 pixels=6291456 kind=texture */
#include "harness.h"
#include <math.h>
TEST_SIZE(512, 512);

void scene(void)
{
    static GLuint tex;
    static GLubyte texels[128 * 128 * 4];
    if (!tex) {
        for (int y = 0; y < 128; y++)
            for (int x = 0; x < 128; x++) {
                GLubyte *p = texels + 4 * (y * 128 + x);
                p[0] = (GLubyte)(128 + 120 * sin(x * 0.21));
                p[1] = (GLubyte)(128 + 120 * cos(y * 0.17));
                p[2] = (GLubyte)((x ^ y) & 255);
                p[3] = (GLubyte)(200 + (x + y) % 56);
            }
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 128, 128, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    for (int i = 0; i < 24; i++) {
        float z = 0.9f - i * 0.07f, k = i / 24.0f, a = 0.05f * i;
        float c = cosf(a) * 1.5f, s = sinf(a) * 1.5f;
        glColor3f(k, 0.6f, 1 - k);     glTexCoord2f(0.1f, 0.2f); glVertex3f(-c + s, -s - c, z);
        glColor3f(1 - k, k, 0.8f);     glTexCoord2f(0.9f, 0.2f); glVertex3f(c + s, s - c, z);
        glColor3f(0.9f, 1 - k, k);     glTexCoord2f(0.9f, 0.8f); glVertex3f(c - s, s + c, z);
        glColor3f(k, 0.9f, 0.9f);      glTexCoord2f(0.1f, 0.8f); glVertex3f(-c - s, -s + c, z);
    }
    glEnd();
    glDisable(GL_TEXTURE_2D);
}
