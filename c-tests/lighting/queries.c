/* The lighting state through glGet*: defaults, positions and spot directions
 * in eye coordinates (transformed by the modelview at the time of glLight),
 * integer forms, out-of-range values (GL_INVALID_VALUE, nothing changes),
 * bad enums, and glIsEnabled. The picture is a plain lit quad. */
#include <math.h>
#include "common.h"

static int near(float a, float b) { return fabsf(a - b) < 1e-5f; }

void scene(void)
{
    float v[4];
    GLint iv[4];
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    CHECK(v[0] == 1.0f && v[3] == 1.0f, "LIGHT0 diffuse %g %g", v[0], v[3]);
    glGetLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    CHECK(v[0] == 0.0f && v[3] == 1.0f, "LIGHT1 diffuse %g", v[0]);
    glGetLightfv(GL_LIGHT3, GL_POSITION, v);
    CHECK(v[0] == 0 && v[1] == 0 && v[2] == 1 && v[3] == 0, "default position");
    glGetLightfv(GL_LIGHT3, GL_SPOT_CUTOFF, v);
    CHECK(v[0] == 180.0f, "cutoff %g", v[0]);
    glGetLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, v);
    CHECK(v[2] == -1.0f, "spot direction");
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    CHECK(near(v[0], 0.2f) && v[3] == 1.0f, "material ambient %g", v[0]);
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
    CHECK(near(v[0], 0.8f), "material diffuse %g", v[0]);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    CHECK(near(v[0], 0.2f), "model ambient %g", v[0]);
    glGetIntegerv(GL_MAX_LIGHTS, iv);
    CHECK(iv[0] == 8, "max lights %d", iv[0]);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
    CHECK(iv[0] == GL_SINGLE_COLOR, "color control %x", iv[0]);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv);
    CHECK(iv[0] == GL_AMBIENT_AND_DIFFUSE, "color material parameter %x", iv[0]);
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, iv);
    CHECK(iv[0] == GL_FRONT_AND_BACK, "color material face %x", iv[0]);

    /* Positions in eye coordinates. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1.0f, 2.0f, 3.0f);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT2, GL_POSITION, 1.0f, 0.0f, 0.0f, 1.0f);
    glGetLightfv(GL_LIGHT2, GL_POSITION, v);
    CHECK(near(v[0], 1.0f) && near(v[1], 3.0f) && near(v[2], 3.0f) && v[3] == 1.0f,
          "eye position %g %g %g %g", v[0], v[1], v[2], v[3]);
    light4(GL_LIGHT2, GL_POSITION, 1.0f, 0.0f, 0.0f, 0.0f);
    glGetLightfv(GL_LIGHT2, GL_POSITION, v);
    CHECK(near(v[0], 0.0f) && near(v[1], 1.0f) && near(v[2], 0.0f) && v[3] == 0.0f,
          "eye direction %g %g %g %g", v[0], v[1], v[2], v[3]);
    float dir[3] = {1.0f, 0.0f, 0.0f};
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, dir);
    glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, v);
    CHECK(near(v[0], 0.0f) && near(v[1], 1.0f) && near(v[2], 0.0f), "spot direction %g %g %g", v[0], v[1], v[2]);
    glLoadIdentity();

    /* Range checks: GL_INVALID_VALUE, state unchanged. */
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 91.0f);
    CHECK(glGetError() == GL_INVALID_VALUE, "cutoff 91");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -1.0f);
    CHECK(glGetError() == GL_INVALID_VALUE, "cutoff -1");
    glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, v);
    CHECK(v[0] == 30.0f, "cutoff kept %g", v[0]);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 129.0f);
    CHECK(glGetError() == GL_INVALID_VALUE, "exponent 129");
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, -0.5f);
    CHECK(glGetError() == GL_INVALID_VALUE, "negative attenuation");
    glMaterialf(GL_FRONT, GL_SHININESS, 128.5f);
    CHECK(glGetError() == GL_INVALID_VALUE, "shininess 128.5");
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    CHECK(v[0] == 0.0f, "shininess kept %g", v[0]);
    glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f);
    CHECK(glGetError() == GL_INVALID_ENUM, "LIGHT8");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT);
    CHECK(glGetError() == GL_INVALID_ENUM, "color control");
    glColorMaterial(GL_FRONT, GL_SHININESS);
    CHECK(glGetError() == GL_INVALID_ENUM, "color material shininess");
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, v);
    CHECK(glGetError() == GL_INVALID_ENUM, "get material front and back");

    /* Integer forms. */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, iv);
    CHECK(iv[0] == 1, "two side");
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 45);
    glGetLightiv(GL_LIGHT1, GL_SPOT_CUTOFF, iv);
    CHECK(iv[0] == 45, "cutoff int %d", iv[0]);
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
    CHECK(iv[0] == 0x7fffffff, "diffuse as int %d", iv[0]);
    GLint half[4] = {0x3fffffff, 0, 0, 0x7fffffff};
    glMaterialiv(GL_FRONT, GL_EMISSION, half);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    CHECK(fabsf(v[0] - 0.5f) < 1e-6f && v[3] == 1.0f, "int emission %g", v[0]);
    material4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT5);
    CHECK(glIsEnabled(GL_LIGHTING) && glIsEnabled(GL_LIGHT5) && !glIsEnabled(GL_LIGHT4), "IsEnabled");
    GLboolean b;
    glGetBooleanv(GL_LIGHT5, &b);
    CHECK(b, "GetBooleanv(LIGHT5)");
    glDisable(GL_LIGHT5);

    /* Colour material makes the material track the current colour. */
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    CHECK(near(v[0], 0.25f) && near(v[2], 0.75f), "tracked diffuse %g %g", v[0], v[2]);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHT0);
    cell(0, 0, 1, 1);
    grid(1.5f, -5.0f, 4, 0.2f, 0.2f, 1.0f, NULL);
    CHECK(glGetError() == GL_NO_ERROR, "no error at the end");
}
