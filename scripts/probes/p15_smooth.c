/* GL_POINT_SMOOTH and GL_LINE_SMOOTH in llvmpipe (docs/MESA-RASTER.md §6b).
 * 1. Smooth lines: a model of the draw module's AA-line rectangle (corners
 *    and coverage coordinates in f32, two triangles, triangle fill rule,
 *    coverage clamp(hw-|s|)*clamp(hl-|t|)) against llvmpipe's alpha, widths
 *    1..5, six segments.
 * 2. Smooth points: alpha with colour alpha 0.5 (shows the swapped branches)
 *    and the footprint model (disc of radius max(size/2,1) inside the square
 *    by the fill rule) on random quarter-pixel positions. */
#include "probe.h"

typedef struct { float x, y, s, t; } Corner;

static long snapf(float v) { return lrintf((v - 0.5f) * 256.0f); }

static int in_triangle(const Corner *a, const Corner *b, const Corner *c, int i, int j)
{
    long X[3] = {snapf(a->x), snapf(b->x), snapf(c->x)}, Y[3] = {snapf(a->y), snapf(b->y), snapf(c->y)};
    long area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area == 0) return 0;
    if (area < 0) { long t = X[1]; X[1] = X[2]; X[2] = t; t = Y[1]; Y[1] = Y[2]; Y[2] = t; }
    for (int k = 0; k < 3; k++) {
        int l = (k + 1) % 3;
        long dx = X[l] - X[k], dy = Y[l] - Y[k];
        long e = dx * (256L * j - Y[k]) - dy * (256L * i - X[k]);
        int owns = dy < 0 || (dy == 0 && dx > 0);
        if (e < 0 || (e == 0 && !owns)) return 0;
    }
    return 1;
}

static void barycentric(const Corner *a, const Corner *b, const Corner *c, float x, float y, float *s, float *t)
{
    double area = (b->x - a->x) * (double)(c->y - a->y) - (c->x - a->x) * (double)(b->y - a->y);
    double l1 = ((x - a->x) * (double)(c->y - a->y) - (c->x - a->x) * (double)(y - a->y)) / area;
    double l2 = ((b->x - a->x) * (double)(y - a->y) - (x - a->x) * (double)(b->y - a->y)) / area;
    *s = a->s + l1 * (b->s - a->s) + l2 * (c->s - a->s);
    *t = a->t + l1 * (b->t - a->t) + l2 * (c->t - a->t);
}

static float clamp01(float v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

/* Expected alpha*255 at pixel (i,j), or -1 when the pixel is not written. */
static float aaline_model(float x0, float y0, float x1, float y1, float w, int i, int j)
{
    float dx = x1 - x0, dy = y1 - y0, len = sqrtf(dx * dx + dy * dy);
    float c = dx / len, s = dy / len, half = 0.5f * len;
    float hl = half < 0.5f ? 2 * half : half + 0.5f;
    float hw = w <= 1 ? 1.0f : 0.5f * w + 0.5f;
    Corner v[4] = {
        {x0 - 0.5f * c - hw * s, y0 - 0.5f * s + hw * c, -hw, -hl},
        {x0 - 0.5f * c + hw * s, y0 - 0.5f * s - hw * c, hw, -hl},
        {x1 + 0.5f * c - hw * s, y1 + 0.5f * s + hw * c, -hw, hl},
        {x1 + 0.5f * c + hw * s, y1 + 0.5f * s - hw * c, hw, hl},
    };
    const Corner *tri[2][3] = {{&v[2], &v[1], &v[0]}, {&v[3], &v[1], &v[2]}};
    for (int k = 0; k < 2; k++)
        if (in_triangle(tri[k][0], tri[k][1], tri[k][2], i, j)) {
            float ss, tt;
            barycentric(tri[k][0], tri[k][1], tri[k][2], i + 0.5f, j + 0.5f, &ss, &tt);
            return 255.0f * clamp01(hw - fabsf(ss)) * clamp01(hl - fabsf(tt));
        }
    return -1;
}

static int aapoint_footprint(float x, float y, float size, int i, int j)
{
    float r = size <= 2 ? 1.0f : 0.5f * size;
    long P = 256L * i, Q = 256L * j;
    if (!(snapf(x - r) <= P && P < snapf(x + r) && snapf(y - r) <= Q && Q < snapf(y + r))) return 0;
    float s = (i + 0.5f - x) / r, t = (j + 0.5f - y) / r;
    return s * s + t * t <= 1.0f;
}

int main(void)
{
    probe_init(64, 64);
    glEnable(GL_LINE_SMOOTH);
    static const float widths[5] = {1, 1.5f, 2, 3, 5};
    static const float seg[6][4] = {{10.5f, 20.3f, 50.5f, 31.1f}, {12.2f, 10.7f, 40.9f, 50.3f}, {8.1f, 30.5f, 55.6f, 30.5f},
                                    {30.25f, 8.3f, 31.75f, 55.2f}, {50.3f, 12.4f, 14.2f, 48.9f}, {20.1f, 20.2f, 22.3f, 21.1f}};
    int pixels = 0, footprint = 0, off = 0;
    float worst = 0;
    for (int wi = 0; wi < 5; wi++)
        for (int li = 0; li < 6; li++) {
            probe_clear();
            glLineWidth(widths[wi]);
            glColor4f(1, 1, 1, 1);
            glBegin(GL_LINES);
            glVertex2f(seg[li][0], seg[li][1]);
            glVertex2f(seg[li][2], seg[li][3]);
            glEnd();
            glFinish();
            for (int j = 0; j < 64; j++)
                for (int i = 0; i < 64; i++) {
                    float m = aaline_model(seg[li][0], seg[li][1], seg[li][2], seg[li][3], widths[wi], i, j);
                    int written = px(i, j)[0] != 0;
                    if (written != (m >= 0)) { footprint++; continue; }
                    if (m < 0) continue;
                    float d = fabsf(m - px(i, j)[3]);
                    pixels++;
                    if (d > worst) worst = d;
                    if (d > 1) off++;
                }
        }
    printf("smooth lines: %d px, footprint mismatches %d, alpha off by >1: %d, max |model-mesa| %.2f\n",
           pixels, footprint, off, worst);
    glDisable(GL_LINE_SMOOTH);

    glEnable(GL_POINT_SMOOTH);
    probe_clear();
    glPointSize(6);
    glColor4f(1, 1, 1, 0.5f);
    glBegin(GL_POINTS);
    glVertex2f(32.25f, 32.7f);
    glEnd();
    glFinish();
    printf("smooth point size 6 at (32.25,32.7), colour alpha 0.5: alpha\n");
    for (int y = 36; y >= 29; y--) {
        printf("  y=%2d", y);
        for (int x = 28; x <= 36; x++) printf(px(x, y)[0] ? "%4d" : "   .", px(x, y)[3]);
        printf("\n");
    }
    srand(5);
    int lit = 0, bad = 0;
    for (int n = 0; n < 400; n++) {
        float size = 1 + (rand() % 19) * 0.5f, x = 16 + (rand() % 128) / 4.0f, y = 16 + (rand() % 128) / 4.0f;
        probe_clear();
        glPointSize(size);
        glColor4f(1, 1, 1, 1);
        glBegin(GL_POINTS);
        glVertex2f(x, y);
        glEnd();
        glFinish();
        for (int j = 0; j < 64; j++)
            for (int i = 0; i < 64; i++) {
                int m = px(i, j)[0] != 0;
                lit += m;
                bad += aapoint_footprint(x, y, size, i, j) != m;
            }
    }
    printf("smooth points, 400 at quarter-pixel positions: %d px lit, footprint mismatches %d (exact rim ties)\n", lit, bad);
    return 0;
}
