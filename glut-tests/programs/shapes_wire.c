/* All of GLUT's wire shapes in a grid, lit, with a GLU perspective camera. */
#include <GL/freeglut.h>

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / h, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
}

static void at(float x, float y)
{
    glLoadIdentity();
    gluLookAt(0, 0, 14, 0, 0, 0, 0, 1, 0);
    glTranslatef(x, y, 0);
    glRotatef(25, 1, 0, 0);
    glRotatef(35, 0, 1, 0);
}

static void display(void)
{
    GLfloat pos[] = {3, 4, 5, 0}, red[] = {0.9f, 0.3f, 0.2f, 1}, white[] = {1, 1, 1, 1};
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.9f, 0.4f);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);

    at(-4.5f, 3); glutWireSphere(1.0, 20, 14);
    at(-1.5f, 3); glutWireCube(1.5);
    at(1.5f, 3); glutWireCone(0.9, 1.8, 16, 6);
    at(4.5f, 3); glutWireTorus(0.3, 0.8, 12, 24);
    at(-4.5f, 0); glScalef(0.6f, 0.6f, 0.6f); glutWireDodecahedron();
    at(-1.5f, 0); glutWireOctahedron();
    at(1.5f, 0); glutWireTetrahedron();
    at(4.5f, 0); glutWireIcosahedron();
    at(-4.5f, -3); glutWireRhombicDodecahedron();
    at(-1.5f, -3); glutWireTeapot(0.8);
    at(1.5f, -3); glutWireCylinder(0.7, 1.4, 14, 3);
    at(4.5f, -3); { double off[3] = {0, 0, 0}; glutWireSierpinskiSponge(2, off, 1.2); }
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("wire shapes");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
