/* Single-buffered 2D drawing finished with glFlush (no reshape callback: GLUT's default viewport). */
#include <GL/glut.h>

static void display(void)
{
    int i;
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 200, 0, 150);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2i(20, 20);
    glColor3f(0, 1, 0); glVertex2i(180, 30);
    glColor3f(0, 0, 1); glVertex2i(90, 140);
    glEnd();
    glColor3f(0, 0, 0);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 5; i++) glVertex2f(100 + 40 * (i % 2 ? 0.5f : 1.0f) * (i - 2), 75 + 10 * i);
    glEnd();
    glPointSize(4);
    glBegin(GL_POINTS);
    glVertex2i(10, 140); glVertex2i(190, 140);
    glEnd();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(200, 150);
    glutInitWindowPosition(100, 100);
    glutCreateWindow("single buffered");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
