/* GL_LINE_SMOOTH with blending off: the colour buffer's alpha holds
 * colour alpha × coverage. Widths 1, 1.5, 2, 3, 5 at several slopes (both
 * directions), smooth and flat colours, a translucent colour, short
 * segments, a strip, a stippled smooth line and a perspective line; the
 * smooth hints are set (llvmpipe ignores them).
 * Measured against llvmpipe: see the figures in the header line below
 * (docs/MESA-RASTER.md §6b).
 * fixedgl-test: coverage-cap=0% tolerance=1 diff-cap=0% */
#include "harness.h"

static void segment(float x0, float y0, float x1, float y1)
{
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
}

void scene(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    glEnable(GL_LINE_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    static const float widths[5] = {1.0f, 1.5f, 2.0f, 3.0f, 5.0f};
    for (int i = 0; i < 5; i++) {
        float x = 4.0f + i * 24.5f;
        glLineWidth(widths[i]);
        glBegin(GL_LINES);
        glColor4f(1, 0.5f, 0.2f, 1);
        segment(x + 0.3f, 4.2f, x + 19.6f, 10.9f);        /* gentle x-major */
        glColor4f(0.2f, 1, 0.4f, 1);
        glColor4f(0.2f, 1, 0.4f, 1);
        segment(x + 18.7f, 14.1f, x + 1.4f, 30.3f);       /* 45°-ish, right to left */
        glColor4f(0.3f, 0.4f, 1, 1);
        segment(x + 6.25f, 34.5f, x + 12.75f, 60.2f);     /* steep y-major */
        glColor4f(1, 1, 1, 1);
        segment(x + 2.5f, 66.5f, x + 20.5f, 66.5f);       /* horizontal on centres */
        segment(x + 10.0f, 70.0f, x + 10.0f, 88.0f);      /* vertical on pixel edges */
        glColor4f(1, 0, 0, 1);
        glVertex2f(x + 1.2f, 92.3f);
        glColor4f(0, 0, 1, 0.6f);                          /* smooth colour, translucent end */
        glVertex2f(x + 20.8f, 104.7f);
        glColor4f(1, 1, 0, 1);
        segment(x + 4.1f, 110.2f, x + 4.6f, 110.5f);      /* shorter than a pixel */
        segment(x + 9.3f, 112.4f, x + 11.1f, 109.8f);     /* about two pixels */
        glEnd();
    }
    glShadeModel(GL_FLAT);
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    glColor4f(0, 1, 1, 0.8f); glVertex2f(4.4f, 118.3f);
    glColor4f(1, 0, 1, 1);    glVertex2f(40.7f, 124.6f);
    glColor4f(1, 1, 1, 0.5f); glVertex2f(70.2f, 116.1f);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x33FF);
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    glColor4f(1, 1, 1, 1);
    segment(74.3f, 118.2f, 124.6f, 125.1f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    /* A perspective line: coverage coordinates interpolated with 1/w. */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glColor4f(1, 0.7f, 0.1f, 1);
    glVertex3f(-0.9f, -0.2f, -1.2f);
    glColor4f(0.1f, 0.7f, 1, 1);
    glVertex3f(4.0f, 2.5f, -8.0f);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glLineWidth(1.0f);
    glDisable(GL_LINE_SMOOTH);
}
