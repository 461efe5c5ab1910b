/* Keyboard- and mouse-driven state, as in course exercises: keys pick the
 * shape and toggle lighting/wireframe, arrows rotate, a click recolours,
 * a menu entry changes the size. Events come from FIXEDGL_GLUT_EVENTS. */
#include <GL/glut.h>
#include <stdlib.h>

static int shape = 0, wire = 0, lit = 1;
static float rx = 20, ry = 30, size = 1.0f;
static float color[3] = {0.8f, 0.2f, 0.2f};

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (lit) glEnable(GL_LIGHTING); else glDisable(GL_LIGHTING);
    glColor3fv(color);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glRotatef(rx, 1, 0, 0);
    glRotatef(ry, 0, 1, 0);
    switch (shape) {
    case 0: wire ? glutWireCube(size * 1.5) : glutSolidCube(size * 1.5); break;
    case 1: wire ? glutWireSphere(size, 16, 12) : glutSolidSphere(size, 16, 12); break;
    default: wire ? glutWireTeapot(size) : glutSolidTeapot(size); break;
    }
    glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case '1': case '2': case '3': shape = key - '1'; break;
    case 'w': wire = !wire; break;
    case 'l': lit = !lit; break;
    case 27: exit(0);
    }
    glutPostRedisplay();
}

static void special(int key, int x, int y)
{
    (void)x; (void)y;
    if (key == GLUT_KEY_LEFT) ry -= 15;
    if (key == GLUT_KEY_RIGHT) ry += 15;
    if (key == GLUT_KEY_UP) rx -= 15;
    if (key == GLUT_KEY_DOWN) rx += 15;
    glutPostRedisplay();
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
        color[0] = x / 300.0f;
        color[1] = y / 300.0f;
        color[2] = (glutGetModifiers() & GLUT_ACTIVE_SHIFT) ? 1.0f : 0.3f;
        glutPostRedisplay();
    }
}

static void menu(int value)
{
    size = value / 10.0f;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("keyboard");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutCreateMenu(menu);
    glutAddMenuEntry("small", 6);
    glutAddMenuEntry("large", 12);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutMainLoop();
    return 0;
}
