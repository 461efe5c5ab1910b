/* A program written the way the Red Book's tess.c and tesswind.c are: it
 * includes <GL/glu.h>, calls gluNewTess and friends directly, passes
 * glBegin, glVertex3dv and glEnd as callbacks with old-style casts, and uses
 * the GLU 1.0 calls too. Linked with -lGLU, it must build and run against
 * our libGLU unmodified. It is its own "GL": the three entry points below
 * add up the area of what is drawn, and it prints one line per polygon. */
#include <stdio.h>
#include <GL/glu.h>

static GLenum mode;
static int count;
static double first[2], prev[2], area;

void glBegin(GLenum m) { mode = m; count = 0; }
void glEnd(void) {}
void glVertex3dv(const GLdouble *v)
{
    /* Triangles, fans and strips: add each triangle's signed area. */
    double a[2] = {v[0], v[1]};
    if (mode == GL_TRIANGLE_FAN && count >= 2)
        area += 0.5 * ((prev[0] - first[0]) * (a[1] - first[1]) - (prev[1] - first[1]) * (a[0] - first[0]));
    if (mode == GL_TRIANGLES && count % 3 == 2)
        area += 0.5 * ((prev[0] - first[0]) * (a[1] - first[1]) - (prev[1] - first[1]) * (a[0] - first[0]));
    if (mode == GL_TRIANGLE_STRIP && count >= 2) {
        double s = 0.5 * ((prev[0] - first[0]) * (a[1] - first[1]) - (prev[1] - first[1]) * (a[0] - first[0]));
        area += count % 2 ? -s : s;
    }
    if (mode == GL_TRIANGLES ? count % 3 == 0 : mode == GL_TRIANGLE_STRIP ? 1 : count == 0) {
        if (mode == GL_TRIANGLE_STRIP) { first[0] = prev[0]; first[1] = prev[1]; }
        else { first[0] = a[0]; first[1] = a[1]; }
    }
    prev[0] = a[0]; prev[1] = a[1];
    count++;
}

static void error_callback(GLenum e) { printf("error %s\n", (const char *)gluErrorString(e)); }

static GLdouble made[16][3];
static int made_count;
static void combine_callback(GLdouble coords[3], GLdouble *data[4], GLfloat weight[4], GLdouble **out)
{
    (void)data; (void)weight;
    GLdouble *v = made[made_count++ % 16];
    v[0] = coords[0]; v[1] = coords[1]; v[2] = coords[2];
    *out = v;
}

int main(void)
{
    GLdouble rect[4][3] = {{50, 50, 0}, {200, 50, 0}, {200, 200, 0}, {50, 200, 0}};
    GLdouble tri[3][3] = {{75, 75, 0}, {125, 175, 0}, {175, 75, 0}};
    GLdouble star[5][3] = {{250, 50, 0}, {325, 200, 0}, {400, 50, 0}, {250, 150, 0}, {400, 150, 0}};
    GLUtesselator *tobj = gluNewTess();
    gluTessCallback(tobj, GLU_TESS_VERTEX, (GLvoid (*)())&glVertex3dv);
    gluTessCallback(tobj, GLU_TESS_BEGIN, (GLvoid (*)())&glBegin);
    gluTessCallback(tobj, GLU_TESS_END, (GLvoid (*)())&glEnd);
    gluTessCallback(tobj, GLU_TESS_ERROR, (GLvoid (*)())&error_callback);
    gluTessCallback(tobj, GLU_TESS_COMBINE, (GLvoid (*)())&combine_callback);

    area = 0;
    gluTessBeginPolygon(tobj, NULL);
    gluTessBeginContour(tobj);
    for (int i = 0; i < 4; i++) gluTessVertex(tobj, rect[i], rect[i]);
    gluTessEndContour(tobj);
    gluTessBeginContour(tobj);
    for (int i = 0; i < 3; i++) gluTessVertex(tobj, tri[i], tri[i]);
    gluTessEndContour(tobj);
    gluTessEndPolygon(tobj);
    printf("hole %.6f\n", area);

    static const GLenum rules[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                   GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
    for (int r = 0; r < 5; r++) {
        gluTessProperty(tobj, GLU_TESS_WINDING_RULE, rules[r]);
        area = 0;
        gluTessBeginPolygon(tobj, NULL);
        gluTessBeginContour(tobj);
        for (int i = 0; i < 5; i++) gluTessVertex(tobj, star[i], star[i]);
        gluTessEndContour(tobj);
        gluTessEndPolygon(tobj);
        printf("star %d %.6f\n", r, area);
    }

    /* GLU 1.0: the two rectangles of the hole again, as contours. */
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    area = 0;
    gluBeginPolygon(tobj);
    for (int i = 0; i < 4; i++) gluTessVertex(tobj, rect[i], rect[i]);
    gluNextContour(tobj, GLU_INTERIOR);
    for (int i = 0; i < 3; i++) gluTessVertex(tobj, tri[i], tri[i]);
    gluEndPolygon(tobj);
    printf("glu10 %.6f\n", area);

    /* Out of order: a vertex with no polygon begun. */
    gluTessVertex(tobj, rect[0], rect[0]);
    gluTessEndPolygon(tobj);
    gluDeleteTess(tobj);
    return 0;
}
