/* Compare llvmpipe lines (widths 1, 2, 3, 4.5, 5, 10, 1.4, 1.6) with line_model.h's reading of
 * lp_setup_line.c: random endpoints on 1/2, 1/4 and 1/1000 grids, horizontal and vertical ones. */
#include "probe.h"
#include "line_model.h"
int main(int argc, char **argv){
    int N = argc>1 ? atoi(argv[1]) : 2000;
    float widths[] = {1, 2, 3, 4.5f, 5, 10, 1.4f, 1.6f, 2.5f};
    probe_init(32,32); glColor3f(1,1,1);
    srand(9);
    for (int wi=0; wi<9; wi++){
        glLineWidth(widths[wi]);
        long bad=0, pixbad=0, lit=0;
        for (int t=0;t<N;t++){
            float ax,ay,bx,by; int g = (t%4==0)? 2 : (t%4==1? 4 : 1000);
            int span = (t%3==0)? 3 : 20;
            float ox = 6 + rand()%(20-span+1), oy = 6 + rand()%(20-span+1);
            ax = ox + (rand()%(span*g))/(float)g; ay = oy + (rand()%(span*g))/(float)g;
            bx = ox + (rand()%(span*g))/(float)g; by = oy + (rand()%(span*g))/(float)g;
            if (t%7==0) by = ay; if (t%11==0) bx = ax;
            probe_clear(); glBegin(GL_LINES); glVertex2f(ax,ay); glVertex2f(bx,by); glEnd(); glFinish();
            lm_quad q = lm_setup_gl(ax, ay, bx, by, widths[wi], 32);
            int m=0;
            for (int y=0;y<32;y++) for (int x=0;x<32;x++){ int got = px(x,y)[0]!=0; lit+=got; if (lm_covers_gl(&q,x,y,32)!=got) m++; }
            if (m) { bad++; pixbad+=m; if (bad<=2) printf("  mismatch (%g,%g)-(%g,%g) %d px\n",ax,ay,bx,by,m); }
        }
        printf("width %.1f: %d lines, %ld px lit; model differs on %ld lines / %ld px\n", widths[wi], N, lit, bad, pixbad);
    }
    return 0;
}
