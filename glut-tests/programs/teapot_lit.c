/* A classic: the lit teapot on a floor, two lights, gluLookAt camera, flat floor quad. */
#include <GL/glut.h>

static void display(void)
{
    GLfloat l0[] = {-2, 3, 4, 1}, l1[] = {3, 1, -2, 0};
    GLfloat gold[] = {0.75f, 0.6f, 0.23f, 1}, spec[] = {0.63f, 0.56f, 0.37f, 1};
    GLfloat blue[] = {0.3f, 0.4f, 0.8f, 1}, amb[] = {0.2f, 0.2f, 0.2f, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(2.5, 2.0, 3.5, 0, 0.2, 0, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, l0);
    glLightfv(GL_LIGHT1, GL_POSITION, l1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, gold);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 51.2f);
    glutSolidTeapot(1.0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glBegin(GL_QUADS);
    glNormal3f(0, 1, 0);
    glVertex3f(-3, -0.79f, 3); glVertex3f(3, -0.79f, 3);
    glVertex3f(3, -0.79f, -3); glVertex3f(-3, -0.79f, -3);
    glEnd();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (float)w / h, 0.5, 20);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("teapot");
    glClearColor(0.05f, 0.05f, 0.08f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
