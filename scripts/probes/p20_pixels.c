#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>
#define W 64
#define H 64
static GLubyte buf[W*H*4];
static void clear(void){ glClearColor(0,0,0,0); glClear(GL_COLOR_BUFFER_BIT); }
static void extent(const char*what){ int x0=999,x1=-1,y0=999,y1=-1;
 for(int y=0;y<H;y++)for(int x=0;x<W;x++) if(buf[(y*W+x)*4]){ if(x<x0)x0=x; if(x>x1)x1=x; if(y<y0)y0=y; if(y>y1)y1=y;}
 printf("%-40s x %d..%d y %d..%d\n",what,x0,x1,y0,y1);}
int main(){
 OSMesaContext c=OSMesaCreateContextExt(OSMESA_RGBA,24,8,0,NULL);
 OSMesaMakeCurrent(c,buf,GL_UNSIGNED_BYTE,W,H);
 glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0,W,0,H,-1,1); glMatrixMode(GL_MODELVIEW);
 GLubyte bm[1]={0x80}; char s[100];
 float rp[]={10.0,10.3,10.5,10.7,10.9999,9.99995};
 float org[]={0,0.3,0.5,-0.5,0.7};
 glPixelStorei(GL_UNPACK_ALIGNMENT,1);
 for(int i=0;i<6;i++)for(int j=0;j<5;j++){ clear(); glColor3f(1,1,1); glRasterPos2f(rp[i],rp[i]); glBitmap(1,1,org[j],org[j],0,0,bm); glFinish();
   sprintf(s,"bitmap rp %g org %g",rp[i],org[j]); extent(s);}
 GLubyte img[4*4*4]; memset(img,255,sizeof img);
 float zs[]={1,2,-1,-2,1.5,0.5,-1.5,0.3,-0.5, 2.5};
 float rps[]={10,10.3,10.5,10.7};
 for(int i=0;i<4;i++)for(int j=0;j<10;j++){ clear(); glRasterPos2f(rps[i],rps[i]); glPixelZoom(zs[j],zs[j]); glDrawPixels(4,4,GL_RGBA,GL_UNSIGNED_BYTE,img); glFinish();
   sprintf(s,"draw rp %g zoom %g",rps[i],zs[j]); extent(s);}
 glPixelZoom(1,1);
 // zoom pixel mapping: image with distinct columns
 GLubyte col[8*4]; for(int i=0;i<8;i++){col[i*4]=(i+1)*30;col[i*4+1]=0;col[i*4+2]=0;col[i*4+3]=255;}
 float zz[]={1.5,0.5,-1.5,0.3,2.5,-0.7};
 for(int j=0;j<6;j++){ clear(); glRasterPos2f(30.3,10); glPixelZoom(zz[j],1); glDrawPixels(8,1,GL_RGBA,GL_UNSIGNED_BYTE,col); glFinish();
  printf("zoom %g:",zz[j]); for(int x=0;x<64;x++){int v=buf[(10*W+x)*4]; if(v) printf(" %d:%d",x,v/30-1);} printf("\n");}
 glPixelZoom(1,1);
 clear(); glColor3f(0.2,0.3,0.4); glRecti(0,0,4,4); GLubyte l[4]; GLfloat lf[2];
 glReadPixels(0,0,1,1,GL_LUMINANCE,GL_UNSIGNED_BYTE,l); glReadPixels(0,0,1,1,GL_LUMINANCE,GL_FLOAT,lf); printf("lum of (51,77,102): %d %f\n",l[0],lf[0]);
 glColor3f(0.5,0.6,0.7); glRecti(0,0,4,4); glReadPixels(0,0,1,1,GL_LUMINANCE,GL_UNSIGNED_BYTE,l); printf("lum of .5 .6 .7: %d\n",l[0]);
 GLbyte b[4]; glReadPixels(0,0,1,1,GL_RGBA,GL_BYTE,b); printf("byte of 128,153,179,255: %d %d %d %d\n",b[0],b[1],b[2],b[3]);
 GLshort sh[4]; glReadPixels(0,0,1,1,GL_RGBA,GL_SHORT,sh); printf("short: %d %d %d %d\n",sh[0],sh[1],sh[2],sh[3]);
 GLuint ui[4]; glReadPixels(0,0,1,1,GL_RGBA,GL_UNSIGNED_INT,ui); printf("uint: %u %u %u %u\n",ui[0],ui[1],ui[2],ui[3]);
 GLint ii[4]; glReadPixels(0,0,1,1,GL_RGBA,GL_INT,ii); printf("int: %d %d %d %d\n",ii[0],ii[1],ii[2],ii[3]);
 // draw bytes
 GLbyte sb[4]={64,-5,127,100}; clear(); glRasterPos2i(0,0); glDrawPixels(1,1,GL_RGBA,GL_BYTE,sb); glReadPixels(0,0,1,1,GL_RGBA,GL_UNSIGNED_BYTE,l); printf("draw byte 64,-5,127,100 -> %d %d %d %d\n",l[0],l[1],l[2],l[3]);
 GLshort ss[4]={16384,-5,32767,1000}; glDrawPixels(1,1,GL_RGBA,GL_SHORT,ss); glReadPixels(0,0,1,1,GL_RGBA,GL_UNSIGNED_BYTE,l); printf("draw short -> %d %d %d %d\n",l[0],l[1],l[2],l[3]);
 // raster pos rounding: rasterpos at 10.5 query
 glRasterPos2f(10.5,10.25); GLfloat r[4]; glGetFloatv(GL_CURRENT_RASTER_POSITION,r); printf("rp %f %f %f %f\n",r[0],r[1],r[2],r[3]);
 glRasterPos2f(100,10); GLint v; glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID,&v); printf("valid outside %d\n",v);
 glWindowPos2f(100,10); glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID,&v); glGetFloatv(GL_CURRENT_RASTER_POSITION,r); printf("windowpos valid %d %f %f %f %f\n",v,r[0],r[1],r[2],r[3]);
 glRasterPos3f(10,10,0.5); glGetFloatv(GL_CURRENT_RASTER_DISTANCE,r); printf("dist %f\n",r[0]);
 glWindowPos3f(10,10,0.5); glGetFloatv(GL_CURRENT_RASTER_DISTANCE,r); printf("wdist %f\n",r[0]);
 // 3_3_2 read
 glColor3f(0.5,0.6,0.7); glRecti(0,0,4,4); GLubyte p8; glReadPixels(0,0,1,1,GL_RGB,GL_UNSIGNED_BYTE_3_3_2,&p8); printf("332 %02x\n",p8);
 GLushort p16; glReadPixels(0,0,1,1,GL_RGB,GL_UNSIGNED_SHORT_5_6_5,&p16); printf("565 %04x\n",p16);
 glReadPixels(0,0,1,1,GL_RGBA,GL_UNSIGNED_SHORT_4_4_4_4,&p16); printf("4444 %04x\n",p16);
 glReadPixels(0,0,1,1,GL_RGBA,GL_UNSIGNED_SHORT_5_5_5_1,&p16); printf("5551 %04x\n",p16);
 GLuint p32; glReadPixels(0,0,1,1,GL_RGBA,GL_UNSIGNED_INT_10_10_10_2,&p32); printf("1010102 %08x\n",p32);
 glReadPixels(0,0,1,1,GL_RGB,GL_UNSIGNED_SHORT_4_4_4_4,&p16); printf("err rgb4444 %x\n",glGetError());
 glReadPixels(0,0,1,1,GL_STENCIL_INDEX,GL_FLOAT,&p32); printf("err stencil float %x\n",glGetError());
 glReadPixels(0,0,1,1,GL_COLOR_INDEX,GL_UNSIGNED_BYTE,&p32); printf("err colorindex read %x\n",glGetError());
 glReadPixels(0,0,1,1,GL_DEPTH_COMPONENT,GL_UNSIGNED_BYTE_3_3_2,&p32); printf("err depth 332 %x\n",glGetError());
 glReadPixels(0,0,1,1,GL_RGBA,GL_BITMAP,&p32); printf("err rgba bitmap %x\n",glGetError());
 glDrawPixels(1,1,GL_COLOR_INDEX,GL_BITMAP,&p32); printf("err draw ci bitmap %x\n",glGetError());
 return 0;}
