/* Width-1 lines: which pixels are lit for specific endpoints. */
#include "probe.h"
static void line(float ax,float ay,float bx,float by){ probe_clear(); glBegin(GL_LINES); glVertex2f(ax,ay); glVertex2f(bx,by); glEnd(); }
int main(void){
    probe_init(16,16); glColor3f(1,1,1);
    char t[200];
#define L(ax,ay,bx,by) do{ line(ax,ay,bx,by); snprintf(t,sizeof t,"line (%g,%g)-(%g,%g)",(double)ax,(double)ay,(double)bx,(double)by); list_lit(t);}while(0)
    L(2.5,2.5, 8.5,2.5);  L(8.5,2.5, 2.5,2.5);     /* horizontal, centres */
    L(2.5,2.5, 2.5,8.5);  L(2.5,8.5, 2.5,2.5);     /* vertical, centres */
    L(2,2, 8,2); L(8,2, 2,2);                      /* horizontal on pixel corners row boundary */
    L(2,2.5, 8,2.5); L(8,2.5,2,2.5);                 /* horizontal, x at pixel edges */
    L(2,2, 2,8); L(2.5,2, 2.5,8);
    L(2.5,2.5, 8.5,8.5); L(8.5,8.5, 2.5,2.5);      /* diagonal through centres */
    L(2,2, 8,8); L(8,8, 2,2);                      /* diagonal through corners */
    L(2.5,2.5, 8.5,5.5); L(8.5,5.5, 2.5,2.5);      /* shallow */
    L(2.5,2.5, 5.5,8.5); L(5.5,8.5, 2.5,2.5);      /* steep */
    L(2.5,2.5, 8.5,-0.5+3.0);                      /* dup */
    L(2.5,5.5, 8.5,2.5); L(8.5,2.5, 2.5,5.5);      /* shallow descending */
    L(2.2,2.5, 2.8,2.5); L(2.5,2.5, 2.9,2.5); L(2.1,2.5,2.4,2.5); L(2.6,2.5,2.9,2.5); L(2.4,2.5,2.6,2.5); L(2.5,2.5,2.5,2.5);
    L(2.9,2.5,3.1,2.5); L(2.5,2.2,2.5,2.8); L(2.5,2.6,2.5,2.9); L(2.5, 2.1, 2.5, 2.4);
    L(2.3,2.3,2.7,2.7); L(2.0,2.5,3.0,2.5); L(3.0,2.5,2.0,2.5);
    return 0;
}
