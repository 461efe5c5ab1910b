/* Point size rounding and huge viewport clamping. */
#include "probe.h"
int main(void){
    probe_init(32,32); glColor3f(1,1,1);
    float s[]={1.4f,1.6f,1.7f,2.4f,2.6f,3.4f,3.5f,3.6f,5.5f,6.5f};
    for (unsigned i=0;i<sizeof s/sizeof s[0];i++){ glPointSize(s[i]); probe_clear(); glBegin(GL_POINTS); glVertex2f(16.25f,16.25f); glEnd();
        glFinish(); int x0=99,x1=-1; for(int x=0;x<32;x++) if(px(x,16)[0]||px(x,15)[0]||px(x,17)[0]){ if(x<x0)x0=x; x1=x; }
        printf("point size %.1f at (16.25,16.25): %d px, columns %d..%d\n", s[i], count_lit(), x0, x1); }
    glPointSize(3); probe_clear(); glBegin(GL_POINTS); glVertex2f(16.25f,16.25f); glEnd(); glFinish();
    GLint vp[4]; glViewport(-5,-7,100000,100000); glGetIntegerv(GL_VIEWPORT,vp); printf("glViewport(-5,-7,100000,100000) -> GL_VIEWPORT %d %d %d %d\n", vp[0],vp[1],vp[2],vp[3]);
    return 0;
}
