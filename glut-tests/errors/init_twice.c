/* glutInit twice. */
#include <GL/glut.h>
int main(int argc, char **argv) { glutInit(&argc, argv); glutInit(&argc, argv); return 0; }
