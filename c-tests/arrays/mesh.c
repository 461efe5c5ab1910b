/* A height-field mesh drawn from vertex, colour and normal arrays: the rows
 * as glDrawArrays triangle strips on the left, the same grid as indexed
 * triangles with glDrawElements (GL_UNSIGNED_SHORT) on the right, in
 * perspective with the depth test. Array state is read back with glGet. */
#include "harness.h"
#include <math.h>

TEST_SIZE(256, 128);

#define N 12

static GLfloat verts[N * N][3];
static GLubyte colours[N * N][4];
static GLfloat normals[N * N][3];
static GLfloat strip[N - 1][2 * N][3];
static GLubyte strip_colours[N - 1][2 * N][4];
static GLushort tris[(N - 1) * (N - 1) * 6];

static void build(void)
{
    int i, j, k = 0;
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            float x = -1.0f + 2.0f * i / (N - 1), y = -1.0f + 2.0f * j / (N - 1);
            float *v = verts[j * N + i];
            v[0] = x; v[1] = y; v[2] = 0.35f * sinf(2.5f * x) * cosf(2.0f * y);
            colours[j * N + i][0] = (GLubyte)(255 * i / (N - 1));
            colours[j * N + i][1] = (GLubyte)(255 * j / (N - 1));
            colours[j * N + i][2] = (GLubyte)(128 + 127 * v[2] / 0.35f);
            colours[j * N + i][3] = 255;
            normals[j * N + i][0] = -v[2]; normals[j * N + i][1] = 0.3f; normals[j * N + i][2] = 1.0f;
        }
    for (j = 0; j < N - 1; j++)
        for (i = 0; i < N; i++) {
            int a = j * N + i, b = (j + 1) * N + i, c;
            for (c = 0; c < 3; c++) { strip[j][2 * i][c] = verts[b][c]; strip[j][2 * i + 1][c] = verts[a][c]; }
            for (c = 0; c < 4; c++) { strip_colours[j][2 * i][c] = colours[b][c]; strip_colours[j][2 * i + 1][c] = colours[a][c]; }
        }
    for (j = 0; j < N - 1; j++)
        for (i = 0; i < N - 1; i++) {
            GLushort a = j * N + i;
            tris[k++] = a; tris[k++] = a + 1; tris[k++] = a + N + 1;
            tris[k++] = a; tris[k++] = a + N + 1; tris[k++] = a + N;
        }
}

static void camera(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
}

void scene(void)
{
    GLint v;
    int j;
    build();
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);

    /* Left: one strip per row. */
    glViewport(0, 0, 128, 128);
    camera();
    for (j = 0; j < N - 1; j++) {
        glVertexPointer(3, GL_FLOAT, 0, strip[j]);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, strip_colours[j]);
        glNormalPointer(GL_FLOAT, 0, normals);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 2 * N);
    }
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
    CHECK(v == 3, "GL_VERTEX_ARRAY_SIZE %d", v);
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, &v);
    CHECK(v == GL_UNSIGNED_BYTE, "GL_COLOR_ARRAY_TYPE 0x%x", v);
    glGetIntegerv(GL_NORMAL_ARRAY_TYPE, &v);
    CHECK(v == GL_FLOAT, "GL_NORMAL_ARRAY_TYPE 0x%x", v);

    /* Right: indexed triangles, with a stride on the vertex array. */
    glViewport(128, 0, 128, 128);
    camera();
    glVertexPointer(3, GL_FLOAT, 3 * sizeof(GLfloat), verts);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours);
    glNormalPointer(GL_FLOAT, 0, normals);
    glDrawElements(GL_TRIANGLES, (N - 1) * (N - 1) * 6, GL_UNSIGNED_SHORT, tris);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
    CHECK(v == 12, "GL_VERTEX_ARRAY_STRIDE %d", v);
    CHECK(glIsEnabled(GL_NORMAL_ARRAY), "normal array enabled");

    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    CHECK(!glIsEnabled(GL_COLOR_ARRAY), "colour array disabled");
}
