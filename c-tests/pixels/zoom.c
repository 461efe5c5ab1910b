/* glPixelZoom: one 8x6 image at zooms 1, 2, 3, 0.8, 0.4, 1.6, negative in
 * x, y and both, and at fractional raster positions (x.3, x.5, x.7 round to
 * the nearest column, half away). Zooms are chosen so that no pixel centre
 * falls exactly on an image-pixel boundary (there Mesa's texture sampling
 * rounds either way). A glWindowPos at a negative x clips the image.
 * fixedgl-test: tolerance=1 */
#include "common.h"

TEST_SIZE(160, 128);

void scene(void)
{
    static GLubyte img[6][8][4];
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 8; x++) {
            img[y][x][0] = (GLubyte)(40 + x * 30);
            img[y][x][1] = (GLubyte)(40 + y * 40);
            img[y][x][2] = (GLubyte)((x + y) % 2 ? 255 : 60);
            img[y][x][3] = 255;
        }
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();
    static const float zooms[][2] = {
        {1, 1}, {2, 2}, {3, 0.4f}, {0.8f, 0.8f}, {1.6f, 1.2f}, {-1, 1},
        {1, -1}, {-2, -2}, {-0.8f, 1.6f}, {2, -1.2f}, {0.4f, 3},
    };
    static const float at[][2] = {
        {2, 2}, {12, 2}, {32, 2}, {60, 2}, {72, 2}, {100, 2},
        {110, 10}, {140, 20}, {150, 30}, {2, 50}, {30, 40},
    };
    for (int i = 0; i < 11; i++) {
        glPixelZoom(zooms[i][0], zooms[i][1]);
        glRasterPos2f(at[i][0], at[i][1]);
        glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    GLfloat zx, zy;
    glGetFloatv(GL_ZOOM_X, &zx);
    glGetFloatv(GL_ZOOM_Y, &zy);
    CHECK(zx == 0.4f && zy == 3.0f, "zoom query %g %g", zx, zy);

    /* Fractional raster positions. */
    glPixelZoom(1, 1);
    static const float frac[] = {0.3f, 0.5f, 0.7f, 0.49f, 0.51f};
    for (int i = 0; i < 5; i++) {
        glRasterPos2f(50.0f + i * 10 + frac[i], 60.0f + frac[i]);
        glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glPixelZoom(2, 2);
    glRasterPos2f(110.5f, 60.5f);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(-1.6f, -0.8f);
    glRasterPos2f(40.7f, 100.3f);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, img);

    /* Off the left edge through glWindowPos. */
    glPixelZoom(2, 2);
    glWindowPos2f(-5.0f, 100.0f);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1, 1);
    glWindowPos2f(150.0f, 110.0f);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, img);
}
