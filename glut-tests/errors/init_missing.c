/* A GLUT call before glutInit: freeglut prints its error and exits with status 1. */
#include <GL/glut.h>
int main(void) { glutCreateWindow("x"); return 0; }
