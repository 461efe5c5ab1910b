/* Smooth colour interpolation: random triangles (w=1 and random w via glVertex4f),
 * compare each lit pixel with models evaluated at the pixel centre in double. */
#include "probe.h"
typedef struct { double x,y,w,c[3]; } V;
static double snapd(double v){ return nearbyint((v-0.5)*256)/256+0.5; }
/* model: 0 = screen-linear, 1 = perspective-correct; snapped: use snapped xy */
static void eval(V *v, double px_, double py_, int persp, int snapped, double out[3]){
    double X[3],Y[3];
    for(int i=0;i<3;i++){ X[i]=snapped?snapd(v[i].x):v[i].x; Y[i]=snapped?snapd(v[i].y):v[i].y; }
    double A = (X[1]-X[0])*(Y[2]-Y[0]) - (X[2]-X[0])*(Y[1]-Y[0]);
    double b1 = ((px_-X[0])*(Y[2]-Y[0]) - (X[2]-X[0])*(py_-Y[0]))/A;
    double b2 = ((X[1]-X[0])*(py_-Y[0]) - (px_-X[0])*(Y[1]-Y[0]))/A;
    double b0 = 1-b1-b2, b[3]={b0,b1,b2};
    if (persp){ double s=0; for(int i=0;i<3;i++){ b[i]/=v[i].w; s+=b[i]; } for(int i=0;i<3;i++) b[i]/=s; }
    for(int k=0;k<3;k++){ out[k]=0; for(int i=0;i<3;i++) out[k]+=b[i]*v[i].c[k]; }
}
int main(void){
    probe_init(64,64);
    glShadeModel(GL_SMOOTH);
    srand(11);
    for (int wmode=0; wmode<2; wmode++){
        long n=0, hist[4][2][4]={{{0}}};
        for (int t=0;t<400;t++){
            V v[3];
            for(int i=0;i<3;i++){ v[i].x=(rand()%64000)/1000.0; v[i].y=(rand()%64000)/1000.0; v[i].w= wmode? 0.25+(rand()%1000)/250.0 : 1.0;
                for(int k=0;k<3;k++) v[i].c[k]=(rand()%1001)/1000.0; }
            probe_clear();
            glBegin(GL_TRIANGLES);
            for(int i=0;i<3;i++){ glColor3d(v[i].c[0],v[i].c[1],v[i].c[2]); glVertex4d(v[i].x*v[i].w, v[i].y*v[i].w, 0, v[i].w); }
            glEnd(); glFinish();
            for(int y=0;y<64;y++) for(int x=0;x<64;x++){ unsigned char *p=px(x,y); if(!(p[0]|p[1]|p[2])) continue;
                for(int m=0;m<4;m++){ double o[3]; eval(v,x+0.5,y+0.5,m&1,m>>1,o);
                    for(int k=0;k<3;k++){ int e=abs(p[k]-(int)nearbyint(o[k]*255)); if(e>3)e=3; hist[m][0][e]++; } }
                n++; }
        }
        printf("%s: %ld pixels x 3 channels; |byte - rint(255*model)| histogram 0/1/2/>=3:\n", wmode?"random w (perspective)":"w=1", n);
        const char *nm[4]={"linear, float xy","perspective, float xy","linear, snapped xy","perspective, snapped xy"};
        for(int m=0;m<4;m++) printf("  %-24s %ld %ld %ld %ld\n", nm[m], hist[m][0][0],hist[m][0][1],hist[m][0][2],hist[m][0][3]);
    }
    return 0;
}
