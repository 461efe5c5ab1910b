/* Depth buffer: what OSMesaGetDepthBuffer returns, quantisation, interpolation, depth range, coplanar LEQUAL/EQUAL. */
#include "probe.h"
#include <stdint.h>
static uint64_t dval(void *buf, int bpv, int w, int x, int y){
    unsigned char *p = (unsigned char*)buf + ((size_t)y*w + x)*bpv;
    if (bpv==2) return *(uint16_t*)p; if (bpv==4) return *(uint32_t*)p; return 0;
}
static void tri_z(float z){ /* object z -> window z = (1 - z)/2 with ortho(-1,1) (z_eye=z, ndc = -z) */
    glBegin(GL_QUADS); glVertex3f(0,0,z); glVertex3f(8,0,z); glVertex3f(8,8,z); glVertex3f(0,8,z); glEnd();
}
int main(void){
    int bits[] = {16, 24, 32};
    for (int b=0;b<3;b++){
        probe_init_depth(8,8,bits[b]);
        GLint db; glGetIntegerv(GL_DEPTH_BITS,&db);
        GLint w,h,bpv; void *buf;
        glClearDepth(1.0); glClear(GL_DEPTH_BUFFER_BIT); glFinish();
        if (!OSMesaGetDepthBuffer(PCTX,&w,&h,&bpv,&buf)) { printf("no depth buffer\n"); continue; }
        printf("ctx depth %d: GL_DEPTH_BITS=%d, OSMesaGetDepthBuffer w=%d h=%d bytesPerValue=%d\n", bits[b], db, w, h, bpv);
        printf("  clear 1.0 -> 0x%llx", (unsigned long long)dval(buf,bpv,w,0,0));
        glClearDepth(0.5); glClear(GL_DEPTH_BUFFER_BIT); glFinish(); printf("; 0.5 -> 0x%llx", (unsigned long long)dval(buf,bpv,w,0,0));
        glClearDepth(0.25); glClear(GL_DEPTH_BUFFER_BIT); glFinish(); printf("; 0.25 -> 0x%llx", (unsigned long long)dval(buf,bpv,w,0,0));
        glClearDepth(0.0); glClear(GL_DEPTH_BUFFER_BIT); glFinish(); printf("; 0.0 -> 0x%llx\n", (unsigned long long)dval(buf,bpv,w,0,0));
        glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
        float zw[] = {0.25f, 0.5f, 0.75f, 0.1f, 1.0f/3};
        printf("  quad at window z:");
        for (int i=0;i<5;i++){ glClear(GL_DEPTH_BUFFER_BIT); tri_z(1-2*zw[i]); glFinish(); printf(" %.4f->0x%llx", zw[i], (unsigned long long)dval(buf,bpv,w,3,3)); }
        printf("\n");
        if (bits[b]==24) {
            /* z ramp: window z from 0 at x=0 to 1 at x=8: centre value (x+0.5)/8 */
            glClear(GL_DEPTH_BUFFER_BIT);
            glBegin(GL_QUADS); glVertex3f(0,0,1); glVertex3f(8,0,-1); glVertex3f(8,8,-1); glVertex3f(0,8,1); glEnd(); glFinish();
            printf("  z ramp 0..1 over 8 px, row 4:"); for(int x=0;x<8;x++){ uint64_t v=dval(buf,bpv,w,x,4); printf(" 0x%06llx(%.6f,exp %.6f)", (unsigned long long)v, (double)v/16777215.0, (x+0.5)/8);} printf("\n");
            /* quantisation of many z values */
            int ok_rne=0, ok_trunc=0, n=0;
            for (int i=0;i<2000;i++){ double z=(rand()%1000001)/1000000.0; glClear(GL_DEPTH_BUFFER_BIT); tri_z((float)(1-2*z)); glFinish();
                uint64_t v=dval(buf,bpv,w,3,3); n++; float zf = (float)z; /* approx */
                if (v==(uint64_t)nearbyint(z*16777215.0)) ok_rne++; if (v==(uint64_t)floor(z*16777215.0)) ok_trunc++; }
            printf("  2000 random window z: value == rint(z*(2^24-1)) %d, floor %d (z passes through f32 -> expect small diffs)\n", ok_rne, ok_trunc);
            /* glDepthRange */
            glDepthRange(0.25, 0.75); glClear(GL_DEPTH_BUFFER_BIT); tri_z(0); glFinish();
            printf("  glDepthRange(0.25,0.75), ndc z 0 -> 0x%llx; ", (unsigned long long)dval(buf,bpv,w,3,3));
            glClear(GL_DEPTH_BUFFER_BIT); tri_z(1); glFinish(); printf("ndc z -1 -> 0x%llx; ", (unsigned long long)dval(buf,bpv,w,3,3));
            glClear(GL_DEPTH_BUFFER_BIT); tri_z(-1); glFinish(); printf("ndc z +1 -> 0x%llx\n", (unsigned long long)dval(buf,bpv,w,3,3));
            glDepthRange(0,1);
            /* coplanar triangles with different vertex order: LEQUAL and EQUAL */
            for (int f=0; f<2; f++){
                GLenum fn = f? GL_EQUAL: GL_LEQUAL;
                probe_init_depth(64,64,24);
                glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
                glColor3f(1,0,0);
                float A[3][3]={{1,2,0.9f},{61,9,-0.7f},{20,62,0.3f}};
                glBegin(GL_TRIANGLES); for(int i=0;i<3;i++) glVertex3fv(A[i]); glEnd();
                glDepthFunc(fn); glColor3f(0,1,0);
                glBegin(GL_TRIANGLES); glVertex3fv(A[1]); glVertex3fv(A[2]); glVertex3fv(A[0]); glEnd();
                glFinish();
                int red=0, green=0; for(int y=0;y<64;y++)for(int x=0;x<64;x++){ if(px(x,y)[0]) red++; if(px(x,y)[1]) green++; }
                printf("  coplanar, second tri rotated vertex order, %s: passed %d, failed %d\n", f?"GL_EQUAL":"GL_LEQUAL", green, red);
                probe_clear(); glDepthFunc(GL_ALWAYS); glColor3f(1,0,0);
                glBegin(GL_TRIANGLES); for(int i=0;i<3;i++) glVertex3fv(A[i]); glEnd();
                glDepthFunc(fn); glColor3f(0,1,0);
                glBegin(GL_TRIANGLES); glVertex3fv(A[0]); glVertex3fv(A[2]); glVertex3fv(A[1]); glEnd();
                glFinish();
                red=0; green=0; for(int y=0;y<64;y++)for(int x=0;x<64;x++){ if(px(x,y)[0]) red++; if(px(x,y)[1]) green++; }
                printf("  coplanar, second tri reversed (CW), %s: passed %d, failed %d\n", f?"GL_EQUAL":"GL_LEQUAL", green, red);
            }
        }
    }
    return 0;
}
