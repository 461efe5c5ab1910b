/* A course-style GLUT program for the benchmark: a lit teapot, torus and
 * sphere turning in the idle callback (glutGet(GLUT_ELAPSED_TIME)), two
 * lights, a checker floor drawn as quads, fog, double buffered, 512 x 512. */
#include <GL/glut.h>

static float angle;

static void idle(void)
{
    angle = glutGet(GLUT_ELAPSED_TIME) * 0.06f;
    glutPostRedisplay();
}

static void floor_quads(void)
{
    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    for (int i = -8; i < 8; i++)
        for (int j = -8; j < 8; j++) {
            float c = ((i + j) & 1) ? 0.8f : 0.3f;
            glColor3f(c, c, c * 1.1f);
            glVertex3f(i * 0.5f, -1.0f, j * 0.5f);
            glVertex3f(i * 0.5f, -1.0f, (j + 1) * 0.5f);
            glVertex3f((i + 1) * 0.5f, -1.0f, (j + 1) * 0.5f);
            glVertex3f((i + 1) * 0.5f, -1.0f, j * 0.5f);
        }
    glEnd();
    glEnable(GL_LIGHTING);
}

static void display(void)
{
    static const GLfloat warm[] = {1.0f, 0.9f, 0.7f, 1.0f}, cool[] = {0.3f, 0.4f, 0.8f, 1.0f};
    static const GLfloat p0[] = {3.0f, 4.0f, 2.0f, 1.0f}, p1[] = {-2.0f, 1.0f, 1.0f, 0.0f};
    static const GLfloat gold[] = {0.8f, 0.6f, 0.2f, 1.0f}, white[] = {1, 1, 1, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0, 1.5, 6, 0, 0, 0, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
    floor_quads();
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glPushMatrix();
    glRotatef(angle, 0, 1, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glutSolidTeapot(0.9);
    glPopMatrix();
    glEnable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslatef(-2.0f, 0.0f, -1.0f);
    glRotatef(angle * 1.5f, 1, 0, 0);
    glColor3f(0.2f, 0.7f, 0.3f);
    glutSolidTorus(0.25, 0.6, 24, 48);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(2.0f, 0.0f, -1.0f);
    glColor3f(0.7f, 0.2f, 0.3f);
    glutSolidSphere(0.6, 40, 30);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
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
    static const GLfloat fog[] = {0.15f, 0.15f, 0.2f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(512, 512);
    glutCreateWindow("spinning scene");
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 5.0f);
    glFogf(GL_FOG_END, 12.0f);
    glFogfv(GL_FOG_COLOR, fog);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
