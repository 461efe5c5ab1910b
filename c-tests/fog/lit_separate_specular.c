/* Fog with lighting and separate specular: a lit, shiny sphere-like fan
 * grid receding in depth, GL_SEPARATE_SPECULAR_COLOR, EXP2 fog. The
 * specular highlight must be fogged too (fog comes after the colour sum).
 * Needs the lighting issue's work. */
#include "harness.h"
#include <math.h>

#ifndef GL_LIGHT_MODEL_COLOR_CONTROL
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#endif

static void sphere(float cx, float cy, float cz, float r)
{
    const int slices = 24, stacks = 16;
    for (int i = 0; i < stacks; i++) {
        float a0 = (float)M_PI * i / stacks - (float)M_PI / 2, a1 = (float)M_PI * (i + 1) / stacks - (float)M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            float b = 2.0f * (float)M_PI * j / slices;
            float n0[3] = {cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b)};
            float n1[3] = {cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b)};
            glNormal3fv(n1); glVertex3f(cx + r * n1[0], cy + r * n1[1], cz + r * n1[2]);
            glNormal3fv(n0); glVertex3f(cx + r * n0[0], cy + r * n0[1], cz + r * n0[2]);
        }
        glEnd();
    }
}

void scene(void)
{
    static const GLfloat fog_color[4] = {0.5f, 0.5f, 0.55f, 1.0f};
    static const GLfloat light_pos[4] = {2.0f, 3.0f, 4.0f, 0.0f};
    static const GLfloat white[4] = {1, 1, 1, 1};
    /* primary + secondary stays <= 1: GL clamps the colour sum before fog,
     * Mesa does not (docs/FRAGMENT.md), and this test is about the order. */
    static const GLfloat red[4] = {0.45f, 0.08f, 0.08f, 1};
    static const GLfloat grey[4] = {0.45f, 0.45f, 0.45f, 1};
    glClearColor(0.5f, 0.5f, 0.55f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, grey);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.09f);
    glFogfv(GL_FOG_COLOR, fog_color);
    sphere(-1.2f, 0.6f, -3.0f, 0.8f);
    sphere(0.9f, 0.3f, -7.0f, 1.2f);
    sphere(-0.5f, -1.8f, -14.0f, 2.0f);
    glDisable(GL_FOG);
    glDisable(GL_LIGHTING);
}
