/* A lit sphere from vertex and normal arrays (glDrawElements of
 * GL_UNSIGNED_SHORT triangle strips, one per stack, as freeglut draws its
 * shapes), beside a torus-like ring whose colour array drives
 * GL_COLOR_MATERIAL, drawn with glDrawArrays from a display list. */
#include "harness.h"
#include <math.h>

TEST_SIZE(256, 128);

#define SLICES 24
#define STACKS 16

static GLfloat sphere_v[(STACKS + 1) * (SLICES + 1)][3];
static GLfloat sphere_n[(STACKS + 1) * (SLICES + 1)][3];
static GLushort strips[STACKS][2 * (SLICES + 1)];

#define RING 48
static GLfloat ring_v[2 * (RING + 1)][3];
static GLfloat ring_n[2 * (RING + 1)][3];
static GLubyte ring_c[2 * (RING + 1)][4];

static void build(void)
{
    int i, j;
    for (j = 0; j <= STACKS; j++) {
        float phi = (float)M_PI * j / STACKS;
        for (i = 0; i <= SLICES; i++) {
            float theta = 2.0f * (float)M_PI * i / SLICES;
            float *n = sphere_n[j * (SLICES + 1) + i], *v = sphere_v[j * (SLICES + 1) + i];
            n[0] = sinf(phi) * cosf(theta); n[1] = cosf(phi); n[2] = sinf(phi) * sinf(theta);
            v[0] = 0.8f * n[0]; v[1] = 0.8f * n[1]; v[2] = 0.8f * n[2];
        }
    }
    for (j = 0; j < STACKS; j++)
        for (i = 0; i <= SLICES; i++) {
            strips[j][2 * i] = (GLushort)(j * (SLICES + 1) + i);
            strips[j][2 * i + 1] = (GLushort)((j + 1) * (SLICES + 1) + i);
        }
    for (i = 0; i <= RING; i++) {
        float a = 2.0f * (float)M_PI * i / RING, c = cosf(a), s = sinf(a);
        int k;
        for (k = 0; k < 2; k++) {
            float r = k ? 0.85f : 0.45f;
            GLfloat *v = ring_v[2 * i + k], *n = ring_n[2 * i + k];
            v[0] = r * c; v[1] = r * s; v[2] = k ? -0.15f : 0.15f;
            n[0] = 0.3f * c; n[1] = 0.3f * s; n[2] = 1.0f;
            ring_c[2 * i + k][0] = (GLubyte)(127 + 127 * c);
            ring_c[2 * i + k][1] = (GLubyte)(127 + 127 * s);
            ring_c[2 * i + k][2] = (GLubyte)(k ? 255 : 64);
            ring_c[2 * i + k][3] = 255;
        }
    }
}

void scene(void)
{
    static const GLfloat light_pos[4] = { 1.0f, 1.5f, 2.0f, 0.0f };
    static const GLfloat spec[4] = { 0.8f, 0.8f, 0.8f, 1.0f };
    static const GLfloat red[4] = { 0.8f, 0.2f, 0.15f, 1.0f };
    GLuint list;
    int j;

    build();
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);

    /* Left: the sphere. */
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glPushMatrix();
    glTranslatef(-1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glVertexPointer(3, GL_FLOAT, 0, sphere_v);
    glNormalPointer(GL_FLOAT, 0, sphere_n);
    for (j = 0; j < STACKS; j++)
        glDrawElements(GL_TRIANGLE_STRIP, 2 * (SLICES + 1), GL_UNSIGNED_SHORT, strips[j]);
    glPopMatrix();

    /* Right: the ring, colours through GL_COLOR_MATERIAL, from a list. */
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, ring_v);
    glNormalPointer(GL_FLOAT, 0, ring_n);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, ring_c);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glDrawArrays(GL_QUAD_STRIP, 0, 2 * (RING + 1));
    glPopAttrib();
    glEndList();
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPushMatrix();
    glTranslatef(1.0f, 0.0f, 0.0f);
    glRotatef(-35.0f, 1.0f, 0.2f, 0.0f);
    glCallList(list);
    glPopMatrix();
    CHECK(!glIsEnabled(GL_COLOR_MATERIAL), "colour material restored by the list's glPopAttrib");
    {
        GLint two;
        glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, &two);
        CHECK(two == 0, "two-sided lighting restored");
    }
}
