/* Float -> unorm8 conversion: compare many random flat colours with candidate formulas. */
#include "probe.h"
int main(void){
    probe_init(64,64);
    srand(3);
    int n=0, ok_rne32=0, ok_half_up64=0, ok_trunc=0, ok_rne64=0;
    int bad_shown=0;
    for (int frame=0; frame<6; frame++){
        static float cs[64][64];
        probe_clear();
        glBegin(GL_QUADS);
        for (int y=0;y<64;y++) for (int x=0;x<64;x++){
            float c;
            int r = rand();
            if (frame < 3) c = (rand()%2550001)/2550000.0f;           /* uniform */
            else c = ((r%255) + 0.5f + ((rand()%2001)-1000)*1e-6f)/255.0f; /* near ties */
            cs[y][x]=c;
            glColor3f(c,0,0);
            glVertex2f(x,y); glVertex2f(x+1,y); glVertex2f(x+1,y+1); glVertex2f(x,y+1);
        }
        glEnd(); glFinish();
        for (int y=0;y<64;y++) for (int x=0;x<64;x++){
            float c=cs[y][x]; int v=px(x,y)[0]; n++;
            float t = c*255.0f;
            if (v == (int)nearbyintf(t)) ok_rne32++;
            else if (bad_shown++ < 5) printf("  mismatch rne32: c=%.9g c*255f=%.9g got %d\n", c, t, v);
            if (v == (int)floor(c*255.0+0.5)) ok_half_up64++;
            if (v == (int)nearbyint(c*255.0)) ok_rne64++;
            if (v == (int)(c*255.0f)) ok_trunc++;
        }
    }
    printf("%d colours: byte == rint_even(float(c*255f)) %d; floor(c*255+0.5) in double %d; rint_even double %d; trunc %d\n",
           n, ok_rne32, ok_half_up64, ok_rne64, ok_trunc);
    return 0;
}
