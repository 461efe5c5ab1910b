/* glutMainLoop with no window. */
#include <GL/glut.h>
int main(int argc, char **argv) { glutInit(&argc, argv); glutMainLoop(); return 0; }
