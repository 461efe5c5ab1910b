/* How quads, quad strips, polygons and triangle strips are split into triangles. */
#include "probe.h"
static void quadv(int mode){
    glBegin(mode);
    glColor3f(1,0,0); glVertex2f(4,4);     /* v0 bottom-left: red   */
    glColor3f(0,1,0); glVertex2f(28,4);    /* v1 bottom-right: green*/
    glColor3f(0,0,1); glVertex2f(28,28);   /* v2 top-right: blue    */
    glColor3f(1,1,1); glVertex2f(4,28);    /* v3 top-left: white    */
    glEnd();
}
static void show(const char *t){
    glFinish();
    /* probe points near the two possible diagonals' midpoints */
    int pts[][2]={{8,24},{24,8},{10,10},{22,22},{16,16}};
    printf("%s:", t);
    for (int i=0;i<5;i++){ unsigned char *p=px(pts[i][0],pts[i][1]); printf(" (%d,%d)=%d,%d,%d", pts[i][0],pts[i][1],p[0],p[1],p[2]); }
    printf("\n");
}
int main(void){
    probe_init(32,32);
    glShadeModel(GL_SMOOTH);
    probe_clear(); quadv(GL_QUADS); show("GL_QUADS smooth (v0 red BL, v1 green BR, v2 blue TR, v3 white TL)");
    probe_clear(); quadv(GL_POLYGON); show("GL_POLYGON smooth same verts");
    probe_clear(); quadv(GL_TRIANGLE_FAN); show("reference TRIANGLE_FAN (tris 012, 023)");
    probe_clear();
    glBegin(GL_TRIANGLES);
    glColor3f(0,1,0); glVertex2f(28,4); glColor3f(0,0,1); glVertex2f(28,28); glColor3f(1,1,1); glVertex2f(4,28);
    glColor3f(0,1,0); glVertex2f(28,4); glColor3f(1,1,1); glVertex2f(4,28); glColor3f(1,0,0); glVertex2f(4,4);
    glEnd(); show("reference TRIANGLES (123, 130)");
    /* quad strip: v0 BL, v1 TL, v2 BR, v3 TR */
    probe_clear();
    glBegin(GL_QUAD_STRIP);
    glColor3f(1,0,0); glVertex2f(4,4); glColor3f(1,1,1); glVertex2f(4,28);
    glColor3f(0,1,0); glVertex2f(28,4); glColor3f(0,0,1); glVertex2f(28,28);
    glEnd(); show("GL_QUAD_STRIP smooth (v0 red BL, v1 white TL, v2 green BR, v3 blue TR)");
    /* flat shading: which vertex colour per triangle */
    glShadeModel(GL_FLAT);
    probe_clear(); quadv(GL_QUADS); show("GL_QUADS flat");
    probe_clear(); quadv(GL_POLYGON); show("GL_POLYGON flat");
    probe_clear();
    glBegin(GL_QUAD_STRIP);
    glColor3f(1,0,0); glVertex2f(4,4); glColor3f(1,1,1); glVertex2f(4,28);
    glColor3f(0,1,0); glVertex2f(28,4); glColor3f(0,0,1); glVertex2f(28,28);
    glEnd(); show("GL_QUAD_STRIP flat");
    /* pentagon polygon flat + smooth: fan from v0? */
    glShadeModel(GL_SMOOTH);
    probe_clear();
    glBegin(GL_POLYGON);
    glColor3f(1,0,0); glVertex2f(16,2); glColor3f(0,1,0); glVertex2f(30,12); glColor3f(0,0,1); glVertex2f(24,30);
    glColor3f(1,1,1); glVertex2f(8,30); glColor3f(0,0,0); glVertex2f(2,12);
    glEnd(); glFinish();
    printf("pentagon smooth row y=16:"); for(int x=3;x<30;x+=3){unsigned char*p=px(x,16);printf(" %d:%d,%d,%d",x,p[0],p[1],p[2]);} printf("\n");
    probe_clear();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1,0,0); glVertex2f(16,2); glColor3f(0,1,0); glVertex2f(30,12); glColor3f(0,0,1); glVertex2f(24,30);
    glColor3f(1,1,1); glVertex2f(8,30); glColor3f(0,0,0); glVertex2f(2,12);
    glEnd(); glFinish();
    printf("same as fan from v0 y=16:"); for(int x=3;x<30;x+=3){unsigned char*p=px(x,16);printf(" %d:%d,%d,%d",x,p[0],p[1],p[2]);} printf("\n");
    /* triangle strip winding with culling: strip of 4 verts, cull back faces */
    glEnable(GL_CULL_FACE); glCullFace(GL_BACK);
    probe_clear(); glColor3f(1,1,1);
    glBegin(GL_TRIANGLE_STRIP); glVertex2f(4,4); glVertex2f(28,4); glVertex2f(4,28); glVertex2f(28,28); glEnd();
    show("TRIANGLE_STRIP v0 BL v1 BR v2 TL v3 TR, cull back (both tris should show if odd ones are re-wound)");
    glShadeModel(GL_FLAT); glDisable(GL_CULL_FACE);
    probe_clear();
    glBegin(GL_TRIANGLE_STRIP); glColor3f(1,0,0);glVertex2f(4,4); glColor3f(0,1,0);glVertex2f(28,4); glColor3f(0,0,1);glVertex2f(4,28); glColor3f(1,1,1);glVertex2f(28,28); glEnd();
    show("TRIANGLE_STRIP flat (provoking: tri0 -> v2 blue, tri1 -> v3 white)");
    return 0;
}
