/* An edge-flag array with glPolygonMode(GL_LINE). Left: a hexagon as
 * independent triangles (centre, i, i + 1) with glDrawElements and a strided
 * flag array with the centre's flag off, which hides the edges centre → i;
 * then point mode, where only vertices starting a boundary edge are drawn.
 * Right: a polygon with glDrawArrays and two hidden edges.
 * Not here: triangle fans and strips, whose edge flags the spec ignores but
 * llvmpipe applies (in immediate mode too). */
#include "harness.h"

TEST_SIZE(128, 64);

void scene(void)
{
    static GLfloat hex[8][2];
    static struct { GLboolean flag; GLubyte pad[3]; } tri_flags[7];
    static GLushort tris[18];
    static const GLboolean poly_flags[6] = { 1, 0, 1, 1, 0, 1 };
    static const float dx[7] = { 0, 1, 0.5f, -0.5f, -1, -0.5f, 0.5f };
    static const float dy[7] = { 0, 0, 0.866f, 0.866f, 0, -0.866f, -0.866f };
    int i;

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    for (i = 0; i < 8; i++) {
        int k = i == 7 ? 1 : i;
        hex[i][0] = 32.3f + 26.0f * dx[k];
        hex[i][1] = 32.4f + 26.0f * dy[k];
    }
    /* Triangle (0, i, i+1): the flag of the vertex an edge starts at decides. */
    for (i = 0; i < 7; i++)
        tri_flags[i].flag = i != 0;
    for (i = 0; i < 6; i++) {
        tris[3 * i] = 0;
        tris[3 * i + 1] = (GLushort)(i + 1);
        tris[3 * i + 2] = (GLushort)(i + 2 == 7 ? 1 : i + 2);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, hex);

    glColor3f(1.0f, 0.8f, 0.2f);
    glEdgeFlagPointer(sizeof tri_flags[0], tri_flags);
    glDrawElements(GL_TRIANGLES, 18, GL_UNSIGNED_SHORT, tris);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glDrawElements(GL_TRIANGLES, 18, GL_UNSIGNED_SHORT, tris);
    glPointSize(1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);

    glTranslatef(64.0f, 0.0f, 0.0f);
    glColor3f(0.3f, 0.9f, 1.0f);
    glEdgeFlagPointer(0, poly_flags);
    glDrawArrays(GL_POLYGON, 1, 6);

    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}
