/* GL_TRIANGLE_FAN: a disc of 12 triangles around a white centre, and a
 * half-disc fan. */
#include "harness.h"
#include <math.h>

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(44.3f, 64.2f);
    for (int i = 0; i <= 12; i++) {
        float a = i * 2.0f * 3.14159265f / 12.0f + 0.02f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (i % 2) * 0.8f);
        glVertex2f(44.3f + 38.0f * cosf(a), 64.2f + 38.0f * sinf(a));
    }
    glEnd();

    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 0, 0);
    glVertex2f(108.4f, 20.3f);
    for (int i = 0; i <= 6; i++) {
        float a = i * 3.14159265f / 6.0f + 0.01f;
        glColor3f(0, i / 6.0f, 1.0f - i / 6.0f);
        glVertex2f(108.4f + 17.0f * cosf(a), 20.3f + 90.0f * sinf(a) * 0.5f + 10.0f);
    }
    glEnd();
}
