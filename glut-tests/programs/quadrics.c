/* GLU quadrics in every draw style, compiled into display lists. */
#include <GL/glut.h>

static GLuint lists;

static void build(void)
{
    GLUquadric *q = gluNewQuadric();
    GLenum styles[4] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
    int s;
    lists = glGenLists(4);
    for (s = 0; s < 4; s++) {
        gluQuadricDrawStyle(q, styles[s]);
        /* FLAT only with GLU_LINE: SGI reads uninitialised normal caches for FLAT with POINT or SILHOUETTE */
        gluQuadricNormals(q, s == 1 ? GLU_FLAT : GLU_SMOOTH);
        glNewList(lists + s, GL_COMPILE);
        gluSphere(q, 0.6, 16, 10);
        glTranslatef(1.5f, 0, 0);
        gluCylinder(q, 0.5, 0.2, 1.0, 12, 3);
        glTranslatef(1.5f, 0, 0);
        gluDisk(q, 0.2, 0.6, 14, 2);
        glTranslatef(1.5f, 0, 0);
        gluPartialDisk(q, 0.0, 0.6, 10, 3, 30, 240);
        glEndList();
    }
    gluDeleteQuadric(q);
}

static void display(void)
{
    int s;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (s = 0; s < 4; s++) {
        glLoadIdentity();
        glTranslatef(-2.3f, 1.8f - 1.2f * s, -7);
        glRotatef(-60, 1, 0, 0);
        glCallList(lists + s);
    }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)w / h, 1, 30);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat pos[] = {1, 2, 3, 0};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("quadrics");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.8f, 0.7f, 0.5f);
    glPointSize(2);
    build();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
