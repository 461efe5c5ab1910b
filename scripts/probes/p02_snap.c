/* Sub-pixel snapping: move rectangle edges by m/1024 px around pixel centres
 * and report which columns/rows are covered. */
#include "probe.h"
static void rect(float x0,float y0,float x1,float y1){
    glBegin(GL_QUADS); glVertex2f(x0,y0); glVertex2f(x1,y0); glVertex2f(x1,y1); glVertex2f(x0,y1); glEnd();
}
int main(void){
    probe_init(16,16);
    glColor3f(1,1,1);
    printf("X edges: rect x from 2.5+d to 6.5+d, y 1..3; columns covered\n");
    for (int m = -8; m <= 8; m++) {
        float d = m / 1024.0f;
        probe_clear(); rect(2.5f + d, 1, 6.5f + d, 3); glFinish();
        int first=-1,last=-1; for (int x=0;x<16;x++) if (px(x,1)[0]) { if(first<0) first=x; last=x; }
        printf("  d=%+3d/1024 (%+.6f): columns %d..%d  left col2 %s, right col6 %s\n", m, d, first, last,
               px(2,1)[0]?"IN ":"out", px(6,1)[0]?"IN ":"out");
    }
    printf("Y edges: rect y from 2.5+d to 6.5+d, x 1..3; rows covered\n");
    for (int m = -8; m <= 8; m++) {
        float d = m / 1024.0f;
        probe_clear(); rect(1, 2.5f + d, 3, 6.5f + d); glFinish();
        int first=-1,last=-1; for (int y=0;y<16;y++) if (px(1,y)[0]) { if(first<0) first=y; last=y; }
        printf("  d=%+3d/1024: rows %d..%d  bottom row2 %s, top row6 %s\n", m, first, last,
               px(1,2)[0]?"IN ":"out", px(1,6)[0]?"IN ":"out");
    }
    /* ties at other parities: edge at 3.5 + d */
    printf("X edges at 3.5+d (odd-parity check)\n");
    for (int m = -6; m <= 6; m+=2) {
        float d = m / 1024.0f;
        probe_clear(); rect(3.5f + d, 1, 7.5f + d, 3); glFinish();
        printf("  d=%+3d/1024: left col3 %s right col7 %s\n", m, px(3,1)[0]?"IN ":"out", px(7,1)[0]?"IN ":"out");
    }
    return 0;
}
