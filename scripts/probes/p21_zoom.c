#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <string.h>
#define W 160
#define H 128
static GLubyte buf[W*H*4];
static void run(float zx,float zy,float x,float y,int win){
 static GLubyte img[6][8][4];
 for(int j=0;j<6;j++)for(int i=0;i<8;i++){img[j][i][0]=1+i;img[j][i][1]=1+j;img[j][i][2]=0;img[j][i][3]=255;}
 glClearColor(0,0,0,0); glClear(GL_COLOR_BUFFER_BIT);
 glPixelZoom(zx,zy); if(win) glWindowPos2f(x,y); else glRasterPos2f(x,y);
 glDrawPixels(8,6,GL_RGBA,GL_UNSIGNED_BYTE,img); glFinish();
 int x0=999,x1=-1,y0=999,y1=-1;
 for(int j=0;j<H;j++)for(int i=0;i<W;i++) if(buf[(j*W+i)*4]){ if(i<x0)x0=i; if(i>x1)x1=i; if(j<y0)y0=j; if(j>y1)y1=j;}
 printf("zoom %g %g at %g %g: x %d..%d y %d..%d  cols:",zx,zy,x,y,x0,x1,y0,y1);
 if(x1>=0){ for(int i=x0;i<=x1;i++) printf("%d",buf[(y0*W+i)*4]-1); printf(" rows:"); for(int j=y0;j<=y1;j++) printf("%d",buf[(j*W+x0)*4+1]-1);} printf("\n");
}
int main(){
 OSMesaContext c=OSMesaCreateContextExt(OSMESA_RGBA,24,8,0,NULL);
 OSMesaMakeCurrent(c,buf,GL_UNSIGNED_BYTE,W,H);
 glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0,W,0,H,-1,1); glMatrixMode(GL_MODELVIEW);
 run(3,0.4f,32,2,0); run(1,-1,110,10,0); run(2,-1.2f,2,50,0); run(-0.8f,1.6f,150,30,0); run(-2,-2,140,20,0);
 run(2,2,-5,100,1); run(1,1,150,110,1); run(-1.6f,-0.8f,40.7f,100.3f,0); run(2,2,110.5f,60.5f,0);
 run(0.4f,3,30,40,0); run(0.8f,0.8f,60,2,0); run(1.6f,1.2f,72,2,0);
 run(1,1,-3.5f,20,1); run(1,1,-3.4f,20,1);run(1,1,-3.6f,20,1);
 return 0;}
