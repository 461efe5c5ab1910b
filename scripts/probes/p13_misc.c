/* Line strips/loops/colour, points, polygon mode, guard band, limits, glRect, clear vs scissor/mask. */
#include "probe.h"
int main(void){
    probe_init(16,16);
    glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); glColor3f(100/255.0f,0,0);
    probe_clear(); glBegin(GL_LINE_STRIP); glVertex2f(2.5,2.5); glVertex2f(8.5,2.5); glVertex2f(8.5,8.5); glEnd();
    dump_r("LINE_STRIP (2.5,2.5)-(8.5,2.5)-(8.5,8.5), additive 100 each", 0,0,10,10);
    probe_clear(); glBegin(GL_LINE_LOOP); glVertex2f(2.5,2.5); glVertex2f(8.5,2.5); glVertex2f(8.5,8.5); glEnd();
    dump_r("LINE_LOOP same vertices", 0,0,10,10);
    glDisable(GL_BLEND);
    glShadeModel(GL_SMOOTH);
    probe_clear(); glBegin(GL_LINES); glColor3f(0,0,0); glVertex2f(0,0.5); glColor3f(1,0,0); glVertex2f(16,0.5); glEnd(); glFinish();
    printf("smooth line x 0..16 red 0..1, row 0:"); for(int x=0;x<16;x++) printf(" %d", px(x,0)[0]); printf("  (rint(255*(x+0.5)/16) = 8 24 40 ...)\n");
    probe_clear(); glBegin(GL_LINES); glColor3f(0,0,0); glVertex2f(0.5,0); glColor3f(1,0,0); glVertex2f(3.5,12); glEnd(); glFinish();
    printf("smooth steep line (0.5,0)-(3.5,12):"); for(int y=0;y<12;y++) for(int x=0;x<16;x++) if(px(x,y)[0]) printf(" (%d,%d)=%d",x,y,px(x,y)[0]); printf("\n");
    glShadeModel(GL_FLAT);
    probe_clear(); glBegin(GL_LINES); glColor3f(1,0,0); glVertex2f(0,0.5); glColor3f(0,1,0); glVertex2f(16,0.5); glEnd(); glFinish();
    printf("flat line: colour %d,%d,%d (second vertex = green)\n", px(5,0)[0],px(5,0)[1],px(5,0)[2]);
    glShadeModel(GL_SMOOTH); glColor3f(1,1,1);
    /* points */
    float pos[][2]={{5.5,5.5},{5.0,5.0},{5.99,5.01},{5.49,5.51},{5.5,5.0}};
    float sizes[]={1,2,3,4.5,10,1.5,2.5};
    for (unsigned s=0;s<sizeof sizes/sizeof sizes[0];s++){ glPointSize(sizes[s]);
        for (unsigned p=0;p<5;p++){ probe_clear(); glBegin(GL_POINTS); glVertex2f(pos[p][0],pos[p][1]); glEnd(); glFinish();
            int x0=99,x1=-1,y0=99,y1=-1,n=0; for(int y=0;y<16;y++)for(int x=0;x<16;x++) if(px(x,y)[0]){n++; if(x<x0)x0=x; if(x>x1)x1=x; if(y<y0)y0=y; if(y>y1)y1=y;}
            printf("point size %.1f at (%g,%g): %d px, x %d..%d, y %d..%d\n", sizes[s], pos[p][0], pos[p][1], n, x0,x1,y0,y1); } }
    glPointSize(1);
    /* polygon mode line: polygon edges vs GL_LINES */
    probe_clear(); glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES); glVertex2f(2.3,2.7); glVertex2f(12.6,4.1); glVertex2f(6.2,13.4); glEnd(); glFinish();
    static unsigned char a[16*16*4]; memcpy(a, PBUF, sizeof a);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    probe_clear(); glBegin(GL_LINE_LOOP); glVertex2f(2.3,2.7); glVertex2f(12.6,4.1); glVertex2f(6.2,13.4); glEnd(); glFinish();
    printf("polygon mode LINE vs LINE_LOOP same vertices: %s\n", memcmp(a,PBUF,sizeof a)?"DIFFERENT":"identical");
    dump_c("polygon mode LINE", 0,0,15,15);
    /* clipped polygon in line mode: triangle crossing right edge of viewport */
    probe_clear(); glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES); glVertex2f(4.5,2.5); glVertex2f(30.5,8.5); glVertex2f(4.5,12.5); glEnd();
    dump_c("polygon-mode LINE triangle crossing x=16 (is an edge drawn along the clip boundary x=15?)", 0,0,15,15);
    probe_clear();
    glBegin(GL_TRIANGLES); glEdgeFlag(GL_TRUE); glVertex2f(2.5,2.5); glEdgeFlag(GL_FALSE); glVertex2f(12.5,2.5); glEdgeFlag(GL_TRUE); glVertex2f(2.5,12.5); glEnd();
    dump_c("edge flag false on edge v1->v2 (hypotenuse should be missing)", 0,0,15,15);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    probe_clear(); glBegin(GL_TRIANGLES); glVertex2f(4.5,2.5); glVertex2f(30.5,8.5); glVertex2f(4.5,12.5); glEnd(); list_lit("polygon mode POINT, clipped tri");
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* guard band: smooth triangle with far vertex */
    glShadeModel(GL_SMOOTH);
    double V[3][2]={{1.0,1.0},{40000.0,3.0},{2.0,14.0}}; double C[3]={0,1,0.5};
    probe_clear(); glBegin(GL_TRIANGLES); for(int i=0;i<3;i++){ glColor3d(C[i],0,0); glVertex2d(V[i][0],V[i][1]); } glEnd(); glFinish();
    int ex=0,off=0,n=0;
    for(int y=0;y<16;y++)for(int x=0;x<16;x++) if(px(x,y)[0]||1){ double X=x+.5,Y=y+.5;
        double A=(V[1][0]-V[0][0])*(V[2][1]-V[0][1])-(V[2][0]-V[0][0])*(V[1][1]-V[0][1]);
        double b1=((X-V[0][0])*(V[2][1]-V[0][1])-(V[2][0]-V[0][0])*(Y-V[0][1]))/A, b2=((V[1][0]-V[0][0])*(Y-V[0][1])-(X-V[0][0])*(V[1][1]-V[0][1]))/A;
        if (b1<0||b2<0||b1+b2>1) continue; n++;
        int m=(int)nearbyint(255*((1-b1-b2)*C[0]+b1*C[1]+b2*C[2])); int d=abs(m-px(x,y)[0]); if(d==0)ex++; else off++; }
    printf("guard band: vertex at x=40000: %d inside px, exact barycentric %d, off %d\n", n, ex, off);
    /* limits */
    printf("VENDOR=%s\nRENDERER=%s\nVERSION=%s\n", glGetString(GL_VENDOR), glGetString(GL_RENDERER), glGetString(GL_VERSION));
    GLint iv[2]; GLfloat fv[2];
#define GI(e) do{ iv[0]=iv[1]=-1; glGetIntegerv(e,iv); printf("%s = %d %d\n", #e, iv[0], iv[1]); }while(0)
#define GF(e) do{ glGetFloatv(e,fv); printf("%s = %g %g\n", #e, fv[0], fv[1]); }while(0)
    GI(GL_MAX_LIGHTS); GI(GL_MAX_CLIP_PLANES); GI(GL_MAX_MODELVIEW_STACK_DEPTH); GI(GL_MAX_PROJECTION_STACK_DEPTH);
    GI(GL_MAX_TEXTURE_STACK_DEPTH); GI(GL_MAX_ATTRIB_STACK_DEPTH); GI(GL_MAX_NAME_STACK_DEPTH); GI(GL_MAX_LIST_NESTING);
    GI(GL_MAX_VIEWPORT_DIMS); GI(GL_MAX_TEXTURE_SIZE); GI(GL_MAX_EVAL_ORDER); GI(GL_SUBPIXEL_BITS); GI(GL_DEPTH_BITS); GI(GL_STENCIL_BITS);
    GI(GL_RED_BITS); GI(GL_ALPHA_BITS); GI(GL_ACCUM_RED_BITS); GI(GL_MAX_TEXTURE_UNITS); GI(GL_AUX_BUFFERS); GI(GL_DOUBLEBUFFER);
    GF(GL_ALIASED_POINT_SIZE_RANGE); GF(GL_ALIASED_LINE_WIDTH_RANGE); GF(GL_SMOOTH_POINT_SIZE_RANGE); GF(GL_SMOOTH_LINE_WIDTH_RANGE);
    GF(GL_POINT_SIZE_GRANULARITY); GF(GL_LINE_WIDTH_GRANULARITY);
    glViewport(0,0,100000,100000); GI(GL_VIEWPORT); printf("glError after huge viewport: 0x%x\n", glGetError());
    glViewport(0,0,-1,5); printf("glViewport(-1 width) error: 0x%x\n", glGetError());
    GI(OSMESA_WIDTH); 
    GLint v; OSMesaGetIntegerv(OSMESA_WIDTH,&v); printf("OSMESA_WIDTH=%d ", v); OSMesaGetIntegerv(OSMESA_HEIGHT,&v); printf("HEIGHT=%d ", v);
    OSMesaGetIntegerv(OSMESA_FORMAT,&v); printf("FORMAT=0x%x ", v); OSMesaGetIntegerv(OSMESA_TYPE,&v); printf("TYPE=0x%x ", v);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH,&v); printf("ROW_LENGTH=%d ", v); OSMesaGetIntegerv(OSMESA_Y_UP,&v); printf("Y_UP=%d ", v);
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH,&v); printf("MAX_WIDTH=%d ", v); OSMesaGetIntegerv(OSMESA_MAX_HEIGHT,&v); printf("MAX_HEIGHT=%d\n", v);
    glViewport(0,0,16,16); glGetError();
    /* clear with scissor and colour mask */
    glClearColor(0,0,0,0); glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST); glScissor(2,2,3,3); glColorMask(1,0,1,1); glClearColor(1,1,1,1); glClear(GL_COLOR_BUFFER_BIT); glFinish();
    printf("clear with scissor(2,2,3,3) + mask(1,0,1,1): (3,3)=%d,%d,%d,%d (0,0)=%d,%d,%d,%d\n", px(3,3)[0],px(3,3)[1],px(3,3)[2],px(3,3)[3], px(0,0)[0],px(0,0)[1],px(0,0)[2],px(0,0)[3]);
    glDisable(GL_SCISSOR_TEST); glColorMask(1,1,1,1);
    probe_clear(); glColor3f(1,1,1); glRectf(2.5,2.5,6.5,5.5); list_lit("glRectf(2.5,2.5,6.5,5.5)");
    glShadeModel(GL_FLAT); probe_clear(); glRectf(6.5,5.5,2.5,2.5); list_lit("glRectf reversed corners");
    printf("extensions: %s\n", glGetString(GL_EXTENSIONS));
    return 0;
}
