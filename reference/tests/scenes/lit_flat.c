/* Two flat-shaded lit triangles, 128 x 64, for the reference's lighting test
 * (reference/tests/agreement.rs computes their colours independently).
 * Left: front-facing; right: the same shape wound clockwise, so its back face
 * shows, with two-sided lighting and a different back material. Three lights:
 * positional with attenuation, a spot, a directional one; local viewer,
 * separate specular, GL_NORMALIZE on a non-unit normal. */
#include "harness.h"

TEST_SIZE(128, 64);

void scene(void)
{
    GLfloat l0_pos[] = {0.5f, 1.0f, 1.0f, 1.0f};
    GLfloat l0_dif[] = {0.9f, 0.7f, 0.5f, 1.0f};
    GLfloat l0_amb[] = {0.1f, 0.1f, 0.1f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat l1_pos[] = {0.0f, 3.0f, -3.0f, 1.0f};
    GLfloat l1_dir[] = {0.0f, -1.0f, 0.2f};
    GLfloat l1_dif[] = {0.2f, 0.5f, 0.9f, 1.0f};
    GLfloat l2_pos[] = {-1.0f, 0.5f, 1.0f, 0.0f};
    GLfloat l2_dif[] = {0.3f, 0.3f, 0.3f, 1.0f};
    GLfloat l2_spe[] = {0.5f, 0.5f, 0.5f, 1.0f};
    GLfloat f_amb[] = {0.3f, 0.2f, 0.1f, 1.0f};
    GLfloat f_dif[] = {0.6f, 0.6f, 0.7f, 0.75f};
    GLfloat f_spe[] = {0.8f, 0.8f, 0.8f, 1.0f};
    GLfloat f_emi[] = {0.05f, 0.0f, 0.02f, 1.0f};
    GLfloat b_amb[] = {0.1f, 0.3f, 0.1f, 1.0f};
    GLfloat b_dif[] = {0.9f, 0.1f, 0.1f, 0.6f};
    GLfloat b_spe[] = {0.2f, 0.9f, 0.2f, 1.0f};
    GLfloat model_amb[] = {0.1f, 0.1f, 0.15f, 1.0f};

    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -1.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glLightfv(GL_LIGHT0, GL_POSITION, l0_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, l0_dif);
    glLightfv(GL_LIGHT0, GL_AMBIENT, l0_amb);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f);
    glLightfv(GL_LIGHT1, GL_POSITION, l1_pos);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, l1_dir);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 60.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 2.0f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, l1_dif);
    glLightfv(GL_LIGHT1, GL_SPECULAR, white);
    glLightfv(GL_LIGHT2, GL_POSITION, l2_pos);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, l2_dif);
    glLightfv(GL_LIGHT2, GL_SPECULAR, l2_spe);

    glMaterialfv(GL_FRONT, GL_AMBIENT, f_amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, f_dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, f_spe);
    glMaterialfv(GL_FRONT, GL_EMISSION, f_emi);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glMaterialfv(GL_BACK, GL_AMBIENT, b_amb);
    glMaterialfv(GL_BACK, GL_DIFFUSE, b_dif);
    glMaterialfv(GL_BACK, GL_SPECULAR, b_spe);
    glMaterialf(GL_BACK, GL_SHININESS, 5.0f);

    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_FLAT);

    glBegin(GL_TRIANGLES);
    /* front (counter-clockwise); the third vertex is the provoking one */
    glNormal3f(0.0f, 0.0f, 1.0f); glVertex3f(-1.9f, -0.9f, -3.0f);
    glNormal3f(0.0f, 0.0f, 1.0f); glVertex3f(-0.1f, -0.9f, -3.0f);
    glNormal3f(0.6f, 0.8f, 1.7f); glVertex3f(-1.0f, 0.9f, -4.0f);
    /* back (clockwise) */
    glNormal3f(0.0f, 0.0f, 1.0f); glVertex3f(1.9f, -0.9f, -3.0f);
    glNormal3f(0.0f, 0.0f, 1.0f); glVertex3f(0.1f, -0.9f, -3.0f);
    glNormal3f(-0.5f, 0.2f, -1.3f); glVertex3f(1.0f, 0.9f, -4.0f);
    glEnd();
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
}
