/* Fill rule: triangles whose edges pass exactly through pixel centres. */
#include "probe.h"
static void tri(float ax,float ay,float bx,float by,float cx,float cy){
    glBegin(GL_TRIANGLES); glVertex2f(ax,ay); glVertex2f(bx,by); glVertex2f(cx,cy); glEnd();
}
int main(void){
    probe_init(16,16);
    glColor3f(1,1,1);
    /* axis-aligned right triangle, edges through centres: x=2.5 (left, vertical), y=2.5 (bottom, horizontal), hypotenuse */
    probe_clear(); tri(2.5,2.5, 10.5,2.5, 2.5,10.5); dump_c("CCW tri (2.5,2.5)(10.5,2.5)(2.5,10.5): left vertical edge x=2.5, bottom edge y=2.5",0,0,12,12);
    probe_clear(); tri(2.5,2.5, 2.5,10.5, 10.5,2.5); dump_c("same, CW order",0,0,12,12);
    /* right-side vertical edge and top horizontal edge */
    probe_clear(); tri(10.5,10.5, 2.5,10.5, 10.5,2.5); dump_c("CCW tri (10.5,10.5)(2.5,10.5)(10.5,2.5): right edge x=10.5, top edge y=10.5",0,0,12,12);
    probe_clear(); tri(10.5,10.5, 10.5,2.5, 2.5,10.5); dump_c("same, CW",0,0,12,12);
    /* axis-aligned rect from two tris, all edges through centres */
    probe_clear(); glBegin(GL_QUADS); glVertex2f(2.5,2.5); glVertex2f(6.5,2.5); glVertex2f(6.5,5.5); glVertex2f(2.5,5.5); glEnd();
    dump_c("quad x 2.5..6.5, y 2.5..5.5",0,0,8,7);
    /* rect on integer coords for reference */
    probe_clear(); glBegin(GL_QUADS); glVertex2f(2,2); glVertex2f(6,2); glVertex2f(6,5); glVertex2f(2,5); glEnd();
    dump_c("quad x 2..6, y 2..5 (integers)",0,0,8,7);
    return 0;
}
