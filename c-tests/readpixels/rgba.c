/* glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE): reads back the left half of a
 * drawn picture, checks known pixels numerically, and copies what it read
 * into the right half with 1x1 rectangles, so the picture shows the result
 * (both halves must look alike). */
#include "harness.h"

#define W 64
#define H 128

void scene(void)
{
    static GLubyte pixels[H][W][4];
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_pixel_ortho();

    glColor3ub(200, 100, 50);
    glRecti(4, 4, 30, 30);
    glColor4ub(10, 20, 30, 128);
    glRecti(34, 4, 60, 30);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(4.3f, 40.2f);
    glColor3f(0, 1, 0); glVertex2f(60.6f, 44.4f);
    glColor3f(0, 0, 1); glVertex2f(30.2f, 124.7f);
    glEnd();

    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    CHECK(pixels[10][10][0] == 200 && pixels[10][10][1] == 100 && pixels[10][10][2] == 50 &&
          pixels[10][10][3] == 255, "pixel (10,10) = %d %d %d %d, expected 200 100 50 255",
          pixels[10][10][0], pixels[10][10][1], pixels[10][10][2], pixels[10][10][3]);
    CHECK(pixels[20][40][0] == 10 && pixels[20][40][1] == 20 && pixels[20][40][2] == 30 &&
          pixels[20][40][3] == 128, "pixel (40,20) = %d %d %d %d, expected 10 20 30 128",
          pixels[20][40][0], pixels[20][40][1], pixels[20][40][2], pixels[20][40][3]);
    CHECK(pixels[2][2][0] == 0 && pixels[2][2][3] == 255, "pixel (2,2) is not the clear colour");

    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            glColor4ubv(pixels[y][x]);
            glRecti(64 + x, y, 65 + x, y + 1);
        }
    }
}
