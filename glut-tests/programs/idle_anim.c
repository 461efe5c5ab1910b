/* Idle animation driven by glutGet(GLUT_ELAPSED_TIME); a display list holds the scene. */
#include <GL/glut.h>

static GLuint scene;
static float angle;

static void idle(void)
{
    angle = glutGet(GLUT_ELAPSED_TIME) * 0.09f; /* 90 degrees a second */
    glutPostRedisplay();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
    glRotatef(angle, 0.3f, 1, 0.2f);
    glCallList(scene);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("spin");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    scene = glGenLists(1);
    glNewList(scene, GL_COMPILE);
    glColor3f(0.2f, 0.8f, 0.3f);
    glutSolidTorus(0.4, 1.3, 16, 32);
    glColor3f(0.9f, 0.5f, 0.1f);
    glutSolidCube(1.0);
    glEndList();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
