/* Depth quantisation model search + depth-buffer formats for several (depth,stencil) requests. */
#include "probe.h"
#include <stdint.h>
int main(void){
    int req[][2]={{16,0},{24,0},{32,0},{16,8},{24,8},{0,0}};
    for (int i=0;i<6;i++){
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, req[i][0], req[i][1], 0, NULL);
        unsigned char *b = calloc(8*8,4); OSMesaMakeCurrent(c,b,GL_UNSIGNED_BYTE,8,8);
        GLint db=0,sb=0; glGetIntegerv(GL_DEPTH_BITS,&db); glGetIntegerv(GL_STENCIL_BITS,&sb);
        GLint w=0,h=0,bpv=0; void *buf=NULL; int ok=OSMesaGetDepthBuffer(c,&w,&h,&bpv,&buf);
        glClearStencil(0xAB); glClearDepth(1.0); glClear(GL_DEPTH_BUFFER_BIT|GL_STENCIL_BUFFER_BIT); glFinish();
        printf("request depth=%d stencil=%d: DEPTH_BITS=%d STENCIL_BITS=%d GetDepthBuffer ok=%d bpv=%d", req[i][0],req[i][1],db,sb,ok,bpv);
        if (ok && bpv==4) printf(" word after clear(depth 1, stencil 0xAB)=0x%08x", *(uint32_t*)buf);
        if (ok && bpv==2) printf(" word=0x%04x", *(uint16_t*)buf);
        printf("\n");
        OSMesaDestroyContext(c); free(b);
    }
    probe_init_depth(64,64,24);
    GLint w,h,bpv; uint32_t *buf; OSMesaGetDepthBuffer(PCTX,&w,&h,&bpv,(void**)&buf);
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
    srand(5);
    int n=0, m[6]={0};
    static float zs[64*64];
    for (int frame=0; frame<3; frame++){
        glClear(GL_DEPTH_BUFFER_BIT);
        glBegin(GL_QUADS);
        for (int y=0;y<64;y++) for(int x=0;x<64;x++){
            float zo = ((rand()%2000001)-1000000)/1000000.0f;
            zs[y*64+x]=zo;
            glVertex3f(x,y,zo); glVertex3f(x+1,y,zo); glVertex3f(x+1,y+1,zo); glVertex3f(x,y+1,zo);
        }
        glEnd(); glFinish();
        for (int y=0;y<64;y++) for(int x=0;x<64;x++){
            uint32_t v = buf[y*64+x] & 0xffffff; n++;
            float ndc = -zs[y*64+x];
            float zw = ndc*0.5f + 0.5f;                  /* f32 viewport transform */
            double zd = (1.0 - (double)zs[y*64+x]) / 2;  /* exact */
            if (v == (uint32_t)nearbyintf(zw*16777215.0f)) m[0]++;
            if (v == (uint32_t)(zw*16777215.0f)) m[1]++;
            if (v == (uint32_t)nearbyint(zd*16777215.0)) m[2]++;
            if (v == (uint32_t)(zw*16777216.0f > 16777215.0f ? 16777215u : (uint32_t)(zw*16777216.0f))) m[3]++;
            if (v == (uint32_t)((double)zw*16777215.0)) m[4]++;
            if (v == (uint32_t)nearbyint((double)zw*16777215.0)) m[5]++;
        }
    }
    printf("%d flat quads at random z: matches\n  rint_f32(zw_f32*16777215f) %d\n  trunc_f32(zw_f32*16777215f) %d\n  rint(exact z*16777215) %d\n  min(trunc(zw*2^24), 2^24-1) %d\n  trunc(double(zw_f32)*16777215) %d\n  rint(double(zw_f32)*16777215) %d\n", n,m[0],m[1],m[2],m[3],m[4],m[5]);
    return 0;
}
