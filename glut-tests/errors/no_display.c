/* A window without a display callback. */
#include <GL/glut.h>
int main(int argc, char **argv) { glutInit(&argc, argv); glutCreateWindow("x"); glutMainLoop(); return 0; }
