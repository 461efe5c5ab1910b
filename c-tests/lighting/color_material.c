/* GL_COLOR_MATERIAL in all five modes, with a colour per vertex: emission,
 * ambient, diffuse, specular, ambient-and-diffuse (and the last once more for
 * the back face only, where the front is unaffected). */
#include "common.h"
TEST_SIZE(384, 256);

void scene(void)
{
    static const GLenum modes[6] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                                    GL_AMBIENT_AND_DIFFUSE, GL_AMBIENT_AND_DIFFUSE};
    begin_scene();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.5f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);
    for (int c = 0; c < 6; c++) {
        cell(c % 3, c / 3, 3, 2);
        glColorMaterial(c == 5 ? GL_BACK : GL_FRONT, modes[c]);
        glEnable(GL_COLOR_MATERIAL);
        sphere(rainbow);
        glDisable(GL_COLOR_MATERIAL);
    }
}
