#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
static GLubyte fb[16*16*4];
#define E(x) do { x; printf("%-70s %x\n", #x, glGetError()); } while(0)
int main(){ OSMesaContext c=OSMesaCreateContextExt(OSMESA_RGBA,24,0,0,NULL); OSMesaMakeCurrent(c,fb,GL_UNSIGNED_BYTE,16,16);
 GLubyte b[64]={0}; GLfloat f[4];
 E(glDrawPixels(2,2,GL_RGBA,GL_UNSIGNED_BYTE,NULL));
 E(glReadPixels(0,0,2,2,GL_RGBA,GL_UNSIGNED_BYTE,NULL));
 E(glBitmap(2,2,0,0,1,1,NULL));
 E(glDrawPixels(-1,2,GL_RGBA,GL_UNSIGNED_BYTE,b));
 E(glDrawPixels(-1,2,0x1234,GL_UNSIGNED_BYTE,b));
 E(glDrawPixels(2,2,GL_STENCIL_INDEX,GL_UNSIGNED_BYTE,b));
 E(glReadPixels(0,0,2,2,GL_STENCIL_INDEX,GL_UNSIGNED_BYTE,b));
 E(glCopyPixels(0,0,2,2,GL_STENCIL));
 E(glDrawPixels(2,2,GL_RGBA,GL_UNSIGNED_SHORT_5_6_5,b));
 E(glDrawPixels(2,2,GL_LUMINANCE,GL_BITMAP,b));
 E(glDrawPixels(2,2,GL_COLOR_INDEX,GL_BITMAP,b));
 E(glPixelMapfv(GL_PIXEL_MAP_I_TO_R,3,f));
 E(glPixelMapfv(GL_PIXEL_MAP_R_TO_R,3,f));
 E(glPixelMapfv(GL_PIXEL_MAP_R_TO_R,0,f));
 E(glPixelMapfv(GL_PIXEL_MAP_R_TO_R,300,f));
 E(glPixelTransferf(GL_POST_COLOR_MATRIX_RED_SCALE,1));
 E(glPixelTransferf(0x1234,1));
 E(glCopyPixels(0,0,2,2,0x1234));
 E(glCopyPixels(0,0,-2,2,GL_COLOR));
 E(glBitmap(-2,2,0,0,1,1,b));
 E(glPixelZoom(-3,0.5));
 E(glBegin(GL_POINTS); glRasterPos2i(1,1); glEnd());
 E(glBegin(GL_POINTS); glDrawPixels(1,1,GL_RGBA,GL_UNSIGNED_BYTE,b); glEnd());
 GLfloat m[4]={0.1,0.2,0.3,0.4}; glPixelMapfv(GL_PIXEL_MAP_R_TO_R,4,m); GLuint mu[4]; GLushort ms[4]; glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R,mu); glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R,ms);
 printf("map uiv %u %u  usv %u %u\n",mu[0],mu[3],ms[0],ms[3]);
 GLuint iu[2]={7,300}; glPixelMapuiv(GL_PIXEL_MAP_I_TO_I,2,iu); GLfloat ff[2]; glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I,ff); printf("i2i %g %g\n",ff[0],ff[1]);
 GLint sz; glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE,&sz); printf("size %d\n",sz);
 GLfloat big[2]={-1,2}; glPixelMapfv(GL_PIXEL_MAP_G_TO_G,2,big); glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G,ff); printf("g2g clamp %g %g\n",ff[0],ff[1]);
 glColor4f(0.2,0.4,0.6,0.8); glSecondaryColor3f(0.1,0.2,0.3); glTexCoord4f(1,2,3,4); glRasterPos4f(0.5,0.5,0.5,2); GLfloat v[4];
 glGetFloatv(GL_CURRENT_RASTER_POSITION,v); printf("pos %g %g %g %g\n",v[0],v[1],v[2],v[3]);
 glGetFloatv(GL_CURRENT_RASTER_COLOR,v); printf("col %g %g %g %g\n",v[0],v[1],v[2],v[3]);
 glGetFloatv(0x845F,v); printf("sec %g %g %g %g err %x\n",v[0],v[1],v[2],v[3],glGetError());
 glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS,v); printf("tex %g %g %g %g\n",v[0],v[1],v[2],v[3]);
 glGetFloatv(GL_CURRENT_RASTER_DISTANCE,v); printf("dist %g\n",v[0]);
 glGetFloatv(GL_CURRENT_RASTER_INDEX,v); printf("index %g\n",v[0]);
 glWindowPos3f(3.5,4.5,0.25); glGetFloatv(GL_CURRENT_RASTER_POSITION,v); printf("wpos %g %g %g %g\n",v[0],v[1],v[2],v[3]);
 glDepthRange(0.5,1); glWindowPos3f(3.5,4.5,0.5); glGetFloatv(GL_CURRENT_RASTER_POSITION,v); printf("wpos dr %g %g %g %g\n",v[0],v[1],v[2],v[3]);
 glWindowPos3f(3.5,4.5,2); glGetFloatv(GL_CURRENT_RASTER_POSITION,v); printf("wpos z2 %g\n",v[2]);
 return 0;}
