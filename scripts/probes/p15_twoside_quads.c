/* Does Mesa's draw pipeline (quads split on v1-v3) run with lighting and
 * two-sided lighting on?  A lit quad whose colours differ per vertex (colour
 * material), drawn front-facing and back-facing, with TWO_SIDE off and on;
 * compared with the two triangle splits drawn as GL_TRIANGLES. */
#include "probe.h"
static const float col[4][3] = {{1,0,0},{0,1,0},{0,0,1},{1,1,1}};
static const float pos[4][2] = {{4,4},{28,4},{28,28},{4,28}};
static void v(int i, int flip){ glColor3fv(col[i]); glVertex2f(flip ? 32 - pos[i][0] : pos[i][0], pos[i][1]); }
static void quad(int flip){ glBegin(GL_QUADS); for (int i = 0; i < 4; i++) v(i, flip); glEnd(); }
static void tris(int a, int b, int c, int d, int e, int f, int flip){
    glBegin(GL_TRIANGLES); v(a,flip); v(b,flip); v(c,flip); v(d,flip); v(e,flip); v(f,flip); glEnd(); }
static void get(unsigned char out[6]){ glFinish(); memcpy(out, px(8,24), 3); memcpy(out+3, px(24,8), 3); }
int main(void){
    probe_init(32,32);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    float amb[4] = {1,1,1,1}; glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    float zero[4] = {0,0,0,1}; glLightfv(GL_LIGHT0, GL_DIFFUSE, zero); glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
    for (int flip = 0; flip < 2; flip++) for (int two = 0; two < 2; two++) {
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two);
        unsigned char q[6], d02[6], d13[6];
        probe_clear(); quad(flip); get(q);
        probe_clear(); tris(0,1,2, 0,2,3, flip); get(d02);
        probe_clear(); tris(0,1,3, 1,2,3, flip); get(d13);
        printf("%s two_side=%d: quad (8,24)=%d,%d,%d (24,8)=%d,%d,%d -> %s\n", flip ? "back-facing " : "front-facing", two,
               q[0],q[1],q[2],q[3],q[4],q[5],
               !memcmp(q,d02,6) ? "v0-v2" : !memcmp(q,d13,6) ? "v1-v3" : "neither");
    }
    return 0;
}
