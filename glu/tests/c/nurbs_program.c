/* Written like the Red Book's surface.c and trim.c: GLU's NURBS calls with
 * <GL/glu.h> and -lGLU, callbacks cast the old way. The program itself is
 * the GL (linked -rdynamic): it counts what GLU draws and prints it. */
#include <stdio.h>
#include <string.h>
#include <GL/gl.h>
#include <GL/glu.h>

static int maps, meshes, fans, coords, pushes, pops, queries;
void glMap2f(GLenum t, GLfloat a, GLfloat b, GLint c, GLint d, GLfloat e, GLfloat f, GLint g, GLint h, const GLfloat *p)
{ (void)t; (void)a; (void)b; (void)c; (void)d; (void)e; (void)f; (void)g; (void)h; (void)p; maps++; }
void glMap1f(GLenum t, GLfloat a, GLfloat b, GLint c, GLint d, const GLfloat *p) { (void)t; (void)a; (void)b; (void)c; (void)d; (void)p; maps++; }
void glMapGrid1f(GLint n, GLfloat a, GLfloat b) { (void)n; (void)a; (void)b; }
void glMapGrid2d(GLint n, GLdouble a, GLdouble b, GLint m, GLdouble c, GLdouble d) { (void)n; (void)a; (void)b; (void)m; (void)c; (void)d; }
void glEvalMesh1(GLenum m, GLint a, GLint b) { (void)m; (void)a; (void)b; meshes++; }
void glEvalMesh2(GLenum m, GLint a, GLint b, GLint c, GLint d) { (void)m; (void)a; (void)b; (void)c; (void)d; meshes++; }
void glEvalCoord2f(GLfloat u, GLfloat v) { (void)u; (void)v; coords++; }
void glBegin(GLenum m) { if (m == GL_TRIANGLE_FAN || m == GL_TRIANGLES) fans++; }
void glEnd(void) {}
void glEnable(GLenum c) { (void)c; }
void glPushAttrib(GLbitfield m) { (void)m; pushes++; }
void glPopAttrib(void) { pops++; }
void glPolygonMode(GLenum f, GLenum m) { (void)f; (void)m; }
void glGetFloatv(GLenum p, GLfloat *v)
{
    queries++;
    static const GLfloat id[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    static const GLfloat proj[16] = {0.25f, 0, 0, 0, 0, 0.25f, 0, 0, 0, 0, -0.1f, 0, 0, 0, 0, 1};
    memcpy(v, p == GL_PROJECTION_MATRIX ? proj : id, sizeof id);
}
void glGetIntegerv(GLenum p, GLint *v)
{
    if (p == GL_VIEWPORT) { v[0] = 0; v[1] = 0; v[2] = 500; v[3] = 500; }
    else if (p == GL_POLYGON_MODE) { v[0] = GL_FILL; v[1] = GL_FILL; }
    else v[0] = 0;
}

static GLfloat ctlpoints[4][4][3];
static int errors;
static void nurbsError(GLenum errorCode)
{
    errors++;
    printf("error %s\n", (const char *)gluErrorString(errorCode));
}

int main(void)
{
    for (int u = 0; u < 4; u++)
        for (int v = 0; v < 4; v++) {
            ctlpoints[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            ctlpoints[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            ctlpoints[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
        }
    GLUnurbsObj *theNurb = gluNewNurbsRenderer();
    gluNurbsProperty(theNurb, GLU_SAMPLING_TOLERANCE, 25.0);
    gluNurbsProperty(theNurb, GLU_DISPLAY_MODE, GLU_FILL);
    gluNurbsCallback(theNurb, GLU_ERROR, (GLvoid (*)())nurbsError);

    GLfloat knots[8] = {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0};
    gluBeginSurface(theNurb);
    gluNurbsSurface(theNurb, 8, knots, 8, knots, 4 * 3, 3, &ctlpoints[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(theNurb);
    printf("surface maps %d meshes %d fans %d pushes %d pops %d queries %d\n", maps, meshes, fans, pushes, pops, queries);

    maps = meshes = fans = coords = 0;
    GLfloat edgePt[5][2] = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}, {0.0, 0.0}};
    GLfloat curvePt[4][2] = {{0.25, 0.5}, {0.25, 0.75}, {0.75, 0.75}, {0.75, 0.5}};
    GLfloat curveKnots[8] = {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0};
    GLfloat pwlPt[3][2] = {{0.75, 0.5}, {0.5, 0.25}, {0.25, 0.5}};
    gluBeginSurface(theNurb);
    gluNurbsSurface(theNurb, 8, knots, 8, knots, 4 * 3, 3, &ctlpoints[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluBeginTrim(theNurb);
    gluPwlCurve(theNurb, 5, &edgePt[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(theNurb);
    gluBeginTrim(theNurb);
    gluNurbsCurve(theNurb, 8, curveKnots, 2, &curvePt[0][0], 4, GLU_MAP1_TRIM_2);
    gluPwlCurve(theNurb, 3, &pwlPt[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(theNurb);
    gluEndSurface(theNurb);
    printf("trimmed maps %d fans %d coords %d\n", maps, fans, coords);

    GLfloat value = 0;
    gluGetNurbsProperty(theNurb, GLU_SAMPLING_TOLERANCE, &value);
    printf("tolerance %g\n", value);
    printf("errors %d\n", errors);
    gluEndSurface(theNurb); /* an error on purpose */
    gluDeleteNurbsRenderer(theNurb);
    return 0;
}
