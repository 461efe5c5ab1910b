/* Shared edges: additive blending of meshes whose edges pass through pixel centres
 * and through arbitrary positions; report pixels hit twice or missed. */
#include "probe.h"
int main(void){
    probe_init(64,64);
    glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(100/255.0f, 0, 0);
    /* 1: triangle fan around (32.5,32.5) with rim vertices on a square of pixel centres */
    probe_clear();
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(32.5,32.5);
    float rim[][2]={{8.5,8.5},{20.5,8.5},{56.5,8.5},{56.5,30.5},{56.5,56.5},{40.5,56.5},{8.5,56.5},{8.5,44.5},{8.5,8.5}};
    for (int i=0;i<9;i++) glVertex2f(rim[i][0],rim[i][1]);
    glEnd(); glFinish();
    int twice=0, once=0, miss=0;
    for (int y=0;y<64;y++) for (int x=0;x<64;x++){ int v=px(x,y)[0];
        int inside = (x>=8 && x<56 && y>=8 && y<56);
        if (v>100) twice++; else if (v==100) once++; if (inside && v==0) miss++; if(!inside && v) miss+=1000; }
    printf("fan through centres: once=%d twice=%d missing/outside=%d (expect once=48*48=2304)\n", once, twice, miss);
    /* 2: random mesh: grid of jittered vertices, 2 tris per cell, both diagonal directions */
    srand(1);
    float gx[9][9], gy[9][9];
    for (int j=0;j<9;j++) for (int i=0;i<9;i++) {
        gx[j][i] = 4 + i*7 + ((i>0&&i<8) ? (rand()%1000)/1000.0f*4-2 : 0);
        gy[j][i] = 4 + j*7 + ((j>0&&j<8) ? (rand()%1000)/1000.0f*4-2 : 0);
    }
    for (int pass=0; pass<2; pass++) {
        probe_clear();
        glBegin(GL_TRIANGLES);
        for (int j=0;j<8;j++) for (int i=0;i<8;i++) {
            float ax=gx[j][i],ay=gy[j][i],bx=gx[j][i+1],by=gy[j][i+1],cx=gx[j+1][i+1],cy=gy[j+1][i+1],dx=gx[j+1][i],dy=gy[j+1][i];
            if (((i+j+pass)&1)==0) { glVertex2f(ax,ay);glVertex2f(bx,by);glVertex2f(cx,cy); glVertex2f(ax,ay);glVertex2f(dx,dy);glVertex2f(cx,cy);} /* second CW */
            else { glVertex2f(ax,ay);glVertex2f(bx,by);glVertex2f(dx,dy); glVertex2f(bx,by);glVertex2f(cx,cy);glVertex2f(dx,dy);}
        }
        glEnd(); glFinish();
        twice=0; once=0; miss=0;
        for (int y=4;y<60;y++) for (int x=4;x<60;x++){ int v=px(x,y)[0]; if(v>100) twice++; else if(v==100) once++; else miss++; }
        printf("jittered mesh pass %d: once=%d twice=%d missing=%d (region 4..60 fully covered: 3136)\n", pass, once, twice, miss);
    }
    /* 3: edges exactly through pixel centres with slopes 1/2, 2, -1/3 */
    probe_clear();
    glBegin(GL_TRIANGLES);
    glVertex2f(10.5,10.5); glVertex2f(30.5,20.5); glVertex2f(10.5,40.5);
    glVertex2f(30.5,20.5); glVertex2f(40.5,40.5); glVertex2f(10.5,40.5);
    glVertex2f(10.5,10.5); glVertex2f(40.5,0.5); glVertex2f(30.5,20.5);
    glVertex2f(40.5,0.5); glVertex2f(40.5,40.5); glVertex2f(30.5,20.5);
    glEnd(); glFinish();
    twice=0; once=0;
    for (int y=0;y<64;y++) for (int x=0;x<64;x++){ int v=px(x,y)[0]; if(v>100) twice++; else if(v==100) once++; }
    printf("4 tris with slanted shared edges through centres: once=%d twice=%d\n", once, twice);
    return 0;
}
