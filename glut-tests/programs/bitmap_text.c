/* Bitmap fonts with glRasterPos, and stroke fonts with the modelview matrix. */
#include <GL/glut.h>
#include <string.h>

static void text(void *font, float x, float y, const char *s)
{
    glRasterPos2f(x, y);
    while (*s) glutBitmapCharacter(font, *s++);
}

static void display(void)
{
    const char *msg = "Stroke Roman";
    int i;
    glClearColor(0, 0, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 320, 0, 240);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    text(GLUT_BITMAP_8_BY_13, 10, 220, "8x13: The quick brown fox");
    text(GLUT_BITMAP_9_BY_15, 10, 200, "9x15: jumps over");
    text(GLUT_BITMAP_TIMES_ROMAN_10, 10, 185, "Times 10: the lazy dog");
    text(GLUT_BITMAP_TIMES_ROMAN_24, 10, 160, "Times 24 {}[]");
    text(GLUT_BITMAP_HELVETICA_10, 10, 145, "Helvetica 10 0123456789");
    text(GLUT_BITMAP_HELVETICA_12, 10, 130, "Helvetica 12 !@#$%^&*()");
    glColor3f(1, 0.8f, 0.2f);
    text(GLUT_BITMAP_HELVETICA_18, 10, 110, "Helvetica 18");
    glColor3f(0.4f, 1, 0.6f);
    glPushMatrix();
    glTranslatef(10, 60, 0);
    glScalef(0.2f, 0.2f, 1);
    for (i = 0; i < (int)strlen(msg); i++) glutStrokeCharacter(GLUT_STROKE_ROMAN, msg[i]);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(10, 15, 0);
    glScalef(0.15f, 0.15f, 1);
    for (i = 0; msg[i]; i++) glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, msg[i]);
    glPopMatrix();
    glColor3f(1, 0, 0);
    glBegin(GL_LINES);
    glVertex2f(10, 58); glVertex2f(10 + 0.2f * glutStrokeLength(GLUT_STROKE_ROMAN, (const unsigned char *)msg), 58);
    glVertex2f(10, 208); glVertex2f(10 + glutBitmapLength(GLUT_BITMAP_9_BY_15, (const unsigned char *)"9x15: jumps over"), 208);
    glEnd();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("text");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
