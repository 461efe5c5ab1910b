/* Fog factor edge cases in llvmpipe (fixedgl probe, own code): LINEAR with
 * start = end, negative fog coordinates, as fog factor f read back from a
 * black fragment fogged towards white (red channel = 255·(1 − f)). */
#include "../probe.h"
void glFogCoordf(GLfloat);
#define GL_FOG_COORD_SRC 0x8450
#define GL_FOG_COORD 0x8451

static int fogged(float c) {
    probe_clear();
    glFogCoordf(c);
    glColor3f(0, 0, 0);
    glRectf(0, 0, 4, 4);
    glFinish();
    return px(1, 1)[0];
}

int main(void) {
    probe_init(4, 4);
    static const float white[4] = {1, 1, 1, 1};
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, white);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    float cs[] = {-2, 0, 4, 7, 7.5f, 7.9f, 8, 8.1f, 8.5f, 9, 12};
    float ends[][2] = {{8, 8}, {0, 0}, {2, 10}};
    for (int e = 0; e < 3; e++) {
        glFogf(GL_FOG_START, ends[e][0]);
        glFogf(GL_FOG_END, ends[e][1]);
        printf("LINEAR start %g end %g: 255(1-f) =", ends[e][0], ends[e][1]);
        for (unsigned i = 0; i < sizeof cs / sizeof cs[0]; i++) printf(" c=%g:%d", cs[i], fogged(cs[i]));
        printf("\n");
    }
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.25f);
    printf("EXP d 0.25:");
    for (unsigned i = 0; i < sizeof cs / sizeof cs[0]; i++) printf(" c=%g:%d", cs[i], fogged(cs[i]));
    printf("\n");
    return 0;
}
