/* Vertex/lighting-bound: 25 tori (48 × 24 quad strips each, 57 600
 * triangles) lit by 8 mixed lights — directional, positional with
 * attenuation, spots — with a local viewer, two-sided lighting, colour
 * material, separate specular and EXP2 fog. 512 x 512.
 * fixedgl-bench: vertices=62400 pixels=0 kind=vertex */
#include "harness.h"
#include <math.h>
TEST_SIZE(512, 512);

static void torus(float r, float R, int sides, int rings)
{
    int i, j;
    for (i = 0; i < rings; i++) {
        double a0 = 2 * M_PI * i / rings, a1 = 2 * M_PI * (i + 1) / rings;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            double b = 2 * M_PI * j / sides;
            float cb = (float)cos(b), sb = (float)sin(b);
            float c0 = (float)cos(a0), s0 = (float)sin(a0), c1 = (float)cos(a1), s1 = (float)sin(a1);
            glColor3f(0.5f + 0.5f * c0, 0.5f + 0.5f * sb, 0.6f);
            glNormal3f(c0 * cb, s0 * cb, sb);
            glVertex3f(c0 * (R + r * cb), s0 * (R + r * cb), r * sb);
            glColor3f(0.5f + 0.5f * c1, 0.5f + 0.5f * sb, 0.6f);
            glNormal3f(c1 * cb, s1 * cb, sb);
            glVertex3f(c1 * (R + r * cb), s1 * (R + r * cb), r * sb);
        }
        glEnd();
    }
}

void scene(void)
{
    int i, x, y;
    GLfloat fog_color[] = { 0.1f, 0.1f, 0.15f, 1 };
    GLfloat spec[] = { 0.8f, 0.8f, 0.8f, 1 };
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.06f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 8; i++) {
        GLfloat pos[4] = { (float)cos(i * 0.8) * 6, (float)sin(i * 0.8) * 6, 4.0f - i, i % 3 == 0 ? 0.0f : 1.0f };
        GLfloat col[4] = { 0.3f + 0.1f * (i % 3), 0.3f + 0.1f * ((i + 1) % 3), 0.3f + 0.1f * ((i + 2) % 3), 1 };
        GLfloat dir[3] = { -pos[0], -pos[1], -8 - pos[2] };
        glEnable(GL_LIGHT0 + i);
        glLightfv(GL_LIGHT0 + i, GL_POSITION, pos);
        glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, col);
        glLightfv(GL_LIGHT0 + i, GL_SPECULAR, col);
        if (i % 3 == 1) {
            glLightf(GL_LIGHT0 + i, GL_LINEAR_ATTENUATION, 0.05f);
            glLightf(GL_LIGHT0 + i, GL_QUADRATIC_ATTENUATION, 0.01f);
        }
        if (i % 3 == 2) {
            glLightfv(GL_LIGHT0 + i, GL_SPOT_DIRECTION, dir);
            glLightf(GL_LIGHT0 + i, GL_SPOT_CUTOFF, 40);
            glLightf(GL_LIGHT0 + i, GL_SPOT_EXPONENT, 8);
        }
    }
    for (y = 0; y < 5; y++) {
        for (x = 0; x < 5; x++) {
            glPushMatrix();
            glTranslatef((x - 2) * 3.2f, (y - 2) * 3.2f, -14.0f - (x + y) * 0.5f);
            glRotatef(30.0f * x + 10.0f * y, 1, 0.5f, 0);
            torus(0.4f, 1.1f, 24, 48);
            glPopMatrix();
        }
    }
    for (i = 0; i < 8; i++)
        glDisable(GL_LIGHT0 + i);
    glDisable(GL_FOG);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
}
