/* A legacy course program, unmodified GLUT style: a lit, depth-tested scene
 * with a teapot, a torus and a sphere on a checkered floor, drawn with display
 * lists and double buffering. Build it the usual way:
 *     cc lit_scene.c -lglut -lGLU -lGL -lm
 */
#include <GL/glut.h>
#include <stdlib.h>

static GLuint floor_list;

static void init(void)
{
    GLfloat light_position[] = { 2.0f, 4.0f, 3.0f, 1.0f };
    GLfloat white[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GLfloat ambient[] = { 0.15f, 0.15f, 0.2f, 1.0f };
    int i, j;

    glClearColor(0.1f, 0.12f, 0.18f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_NORMALIZE);

    floor_list = glGenLists(1);
    glNewList(floor_list, GL_COMPILE);
    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    for (i = -4; i < 4; i++) {
        for (j = -4; j < 4; j++) {
            if ((i + j) & 1)
                glColor3f(0.8f, 0.8f, 0.8f);
            else
                glColor3f(0.3f, 0.3f, 0.35f);
            glVertex3f((GLfloat)i, 0.0f, (GLfloat)j);
            glVertex3f((GLfloat)i, 0.0f, (GLfloat)(j + 1));
            glVertex3f((GLfloat)(i + 1), 0.0f, (GLfloat)(j + 1));
            glVertex3f((GLfloat)(i + 1), 0.0f, (GLfloat)j);
        }
    }
    glEnd();
    glEnable(GL_LIGHTING);
    glEndList();
}

static void material(GLfloat r, GLfloat g, GLfloat b, GLfloat shininess)
{
    GLfloat diffuse[4];
    GLfloat specular[] = { 0.6f, 0.6f, 0.6f, 1.0f };
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glCallList(floor_list);

    glPushMatrix();
    glTranslatef(-1.3f, 0.75f, 0.0f);
    material(0.8f, 0.25f, 0.2f, 60.0f);
    glutSolidTeapot(0.75);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.4f, 0.7f, -0.6f);
    glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
    material(0.2f, 0.6f, 0.3f, 20.0f);
    glutSolidTorus(0.22, 0.5, 24, 48);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.6f, 0.45f, 1.4f);
    material(0.25f, 0.35f, 0.85f, 100.0f);
    glutSolidSphere(0.45, 32, 24);
    glPopMatrix();

    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLdouble)w / (GLdouble)(h ? h : 1), 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 3.2, 6.5, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 27)
        exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("lit scene");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
