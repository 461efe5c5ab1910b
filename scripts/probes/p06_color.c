/* Colour quantisation (flat quads, clear colour) and interpolation (smooth ramp). */
#include "probe.h"
static void rect(float x0,float y0,float x1,float y1){
    glBegin(GL_QUADS); glVertex2f(x0,y0); glVertex2f(x1,y0); glVertex2f(x1,y1); glVertex2f(x0,y1); glEnd();
}
int main(void){
    probe_init(300,8);
    /* flat colours c = (k + f)/255 for fractional parts f */
    float fr[] = {0.0f, 0.25f, 0.49f, 0.499f, 0.5f, 0.501f, 0.51f, 0.75f, 0.999f};
    printf("flat glColor3f((k+f)/255): f -> stored byte for k=0,1,2,100,127,128,254\n");
    int ks[] = {0,1,2,100,127,128,254};
    for (unsigned i=0;i<sizeof fr/sizeof fr[0];i++){
        printf("  f=%.3f:", fr[i]);
        for (unsigned j=0;j<7;j++){ probe_clear(); glColor3f((ks[j]+fr[i])/255.0f, 0, 0); rect(0,0,4,4); glFinish(); printf(" %d", px(1,1)[0]); }
        printf("\n");
    }
    /* exhaustive: for all k, f=0.5 exactly, and f=0.5 +- 1 ulp (float) */
    int up=0, down=0;
    for (int k=0;k<255;k++){ probe_clear(); glColor3f((k+0.5f)/255.0f,0,0); rect(0,0,4,4); glFinish(); if(px(1,1)[0]==k+1) up++; else if (px(1,1)[0]==k) down++; }
    printf("colour (k+0.5)/255 in float, k=0..254: rounds up %d, down %d\n", up, down);
    /* glClearColor quantisation */
    printf("glClearColor((k+f)/255) -> byte, k=0,1,100,254:\n");
    for (unsigned i=0;i<sizeof fr/sizeof fr[0];i++){
        printf("  f=%.3f:", fr[i]);
        int kk[]={0,1,100,254};
        for (int j=0;j<4;j++){ glClearColor((kk[j]+fr[i])/255.0f,0,0,0); glClear(GL_COLOR_BUFFER_BIT); glFinish(); printf(" %d", px(1,1)[0]); }
        printf("\n");
    }
    glClearColor(-0.5f, 1.5f, 0.5f, 2.0f); glClear(GL_COLOR_BUFFER_BIT); glFinish();
    printf("clear (-0.5,1.5,0.5,2.0) -> %d %d %d %d\n", px(0,0)[0],px(0,0)[1],px(0,0)[2],px(0,0)[3]);
    glColor4f(-0.5f, 1.5f, 0.5f, 2.0f); rect(0,0,4,4); glFinish();
    printf("glColor4f(-0.5,1.5,0.5,2.0) -> %d %d %d %d\n", px(1,1)[0],px(1,1)[1],px(1,1)[2],px(1,1)[3]);
    glColor4ub(17, 200, 3, 99); rect(0,0,4,4); glFinish();
    printf("glColor4ub(17,200,3,99) -> %d %d %d %d\n", px(1,1)[0],px(1,1)[1],px(1,1)[2],px(1,1)[3]);
    /* smooth ramp: x from 0 to 256 with red 0..1: at pixel x centre red = (x+0.5)/256 */
    probe_clear();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor3f(0,0,0); glVertex2f(0,0); glColor3f(1,0,0); glVertex2f(256,0);
    glColor3f(1,0,0); glVertex2f(256,8); glColor3f(0,0,0); glVertex2f(0,8);
    glEnd(); glFinish();
    int m_round=0, m_trunc=0, m_left=0, maxerr=0;
    for (int x=0;x<256;x++){ int v=px(x,4)[0];
        double c = (x+0.5)/256.0;
        if (v == (int)floor(c*255+0.5)) m_round++;
        if (v == (int)floor(c*255)) m_trunc++;
        if (v == (int)floor(x/256.0*255+0.5)) m_left++;
        int e = abs(v - (int)floor(c*255+0.5)); if (e>maxerr) maxerr=e; }
    printf("ramp 0..1 over 256 px: matches round(255*(x+0.5)/256) at %d/256, trunc %d/256, round at left edge %d/256, max err vs centre-round %d\n", m_round, m_trunc, m_left, maxerr);
    printf("  ramp samples x=0..9:"); for(int x=0;x<10;x++) printf(" %d", px(x,4)[0]); printf("\n");
    printf("  row consistency y=0 vs y=7:"); int diff=0; for(int x=0;x<256;x++) if(px(x,0)[0]!=px(x,7)[0]) diff++; printf(" %d differ\n", diff);
    /* a ramp of 255 px where centre values are k/255 + 0.5/255 exactly-ish */
    probe_clear();
    glBegin(GL_QUADS);
    glColor3f(0,0,0); glVertex2f(0,0); glColor3f(1,0,0); glVertex2f(255,0);
    glColor3f(1,0,0); glVertex2f(255,8); glColor3f(0,0,0); glVertex2f(0,8);
    glEnd(); glFinish();
    int eqk=0, eqk1=0; for (int x=0;x<255;x++){ int v=px(x,4)[0]; if(v==x) eqk++; else if(v==x+1) eqk1++; }
    printf("ramp over 255 px (centre value exactly (x+0.5)/255): byte==x %d, byte==x+1 %d of 255\n", eqk, eqk1);
    printf("  samples:"); for(int x=0;x<12;x++) printf(" %d", px(x,4)[0]); printf(" ... "); for(int x=245;x<255;x++) printf(" %d", px(x,4)[0]); printf("\n");
    return 0;
}
