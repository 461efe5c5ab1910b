/* fixedgl's reading of llvmpipe's width-N non-AA line setup (lp_setup_line.c, Mesa 22.3),
 * written from scratch for the probes: returns coverage of pixel (px,py) for a line from a to b.
 * Coordinates are gallium window coordinates (y may be flipped relative to GL: see flip).
 * All arithmetic f32 like llvmpipe. */
#include <stdint.h>
#include <stdbool.h>
#include <math.h>
static inline int lm_snap(float v) { return (int)lrintf(v * 256.0f); }   /* round half even */
static inline bool lm_sign(float v) { return v < 0.0f; }                  /* "negative?" */
static inline float lm_frac(float v) { return v - floorf(v); }
typedef struct { int64_t x[4], y[4]; bool ok; } lm_quad;
static lm_quad lm_setup(float ax, float ay, float bx, float by, float width, bool bottom_edge_rule) {
    lm_quad q; q.ok = false;
    float dx = ax - bx, dy = ay - by;
    if (dx*dx + dy*dy == 0.0f) return q;
    const float *v1x = &ax, *v1y = &ay, *v2x = &bx, *v2y = &by;
    float x1d = ax - floorf(ax) - 0.5f, y1d = ay - floorf(ay) - 0.5f;
    float x2d = bx - floorf(bx) - 0.5f, y2d = by - floorf(by) - 0.5f;
    int fw = (int)floorf(width + 0.5f) * 256;   /* util_iround: half away from zero */
    float xo = 0, yo = 0, xoe = 0, yoe = 0;
    bool ds, de, ws, we;
    if (fabsf(dx) >= fabsf(dy)) {
        float k = dy / dx;
        if (y2d == -0.5f && dy < 0.0f) y2d = 0.5f;
        if (fabsf(x1d) + fabsf(y1d) < 0.5f) ds = true;
        else if (lm_sign(x1d) == lm_sign(-dx)) ds = false;
        else if (lm_sign(-y1d) != lm_sign(dy)) ds = true;
        else { float yi = lm_frac(ay) + x1d * k; ds = yi < 1.0f && yi > 0.0f; }
        if (fabsf(x2d) + fabsf(y2d) < 0.5f) de = false;
        else if (lm_sign(x2d) != lm_sign(-dx)) de = false;
        else if (lm_sign(-y2d) == lm_sign(dy)) de = true;
        else { float yi = lm_frac(by) + x2d * k; de = yi < 1.0f && yi > 0.0f; }
        if (dx < 0.0f) {           /* a is left of b: swap the roles of the pointers */
            const float *t; t = v1x; v1x = v2x; v2x = t; t = v1y; v1y = v2y; v2y = t;
            ws = x1d <= 0.0f; if (ws != ds) { xoe = -x1d - 0.5f; yoe = xoe * k; }
            we = x2d > 0.0f;  if (we != de) { xo = -x2d - 0.5f; yo = xo * k; }
        } else {
            ws = x1d > 0.0f;  if (ws != ds) { xo = -x1d + 0.5f; yo = xo * k; }
            we = x2d <= 0.0f; if (we != de) { xoe = -x2d + 0.5f; yoe = xoe * k; }
        }
        q.x[0] = lm_snap(*v1x + xo - 0.5f);  q.x[1] = lm_snap(*v2x + xoe - 0.5f);
        q.x[2] = q.x[1];                      q.x[3] = q.x[0];
        int y1s = lm_snap(*v1y + yo - 0.5f), y2s = lm_snap(*v2y + yoe - 0.5f);
        q.y[0] = y1s - fw/2; q.y[1] = y2s - fw/2; q.y[2] = y2s + fw/2; q.y[3] = y1s + fw/2;
    } else {
        float k = dx / dy;
        if (x2d == -0.5f && dx < 0.0f) x2d = 0.5f;
        if (fabsf(x1d) + fabsf(y1d) < 0.5f) ds = true;
        else if (lm_sign(-y1d) == lm_sign(dy)) ds = false;
        else if (lm_sign(x1d) != lm_sign(-dx)) ds = true;
        else { float xi = lm_frac(ax) + y1d * k; ds = xi < 1.0f && xi > 0.0f; }
        if (fabsf(x2d) + fabsf(y2d) < 0.5f) de = false;
        else if (lm_sign(-y2d) != lm_sign(dy)) de = false;
        else if (lm_sign(x2d) == lm_sign(-dx)) de = true;
        else { float xi = lm_frac(bx) + y2d * k; de = xi < 1.0f && xi >= 0.0f; }
        if (dy > 0.0f) {
            const float *t; t = v1x; v1x = v2x; v2x = t; t = v1y; v1y = v2y; v2y = t;
            if (bottom_edge_rule) { ws = y1d >= 0.0f; we = y2d < 0.0f; } else { ws = y1d > 0.0f; we = y2d <= 0.0f; }
            if (ws != ds) { yoe = -y1d + 0.5f; xoe = yoe * k; }
            if (we != de) { yo = -y2d + 0.5f; xo = yo * k; }
        } else {
            if (bottom_edge_rule) { ws = y1d < 0.0f; we = y2d >= 0.0f; } else { ws = y1d <= 0.0f; we = y2d > 0.0f; }
            if (ws != ds) { yo = -y1d - 0.5f; xo = yo * k; }
            if (we != de) { yoe = -y2d - 0.5f; xoe = yoe * k; }
        }
        int x1s = lm_snap(*v1x + xo - 0.5f), x2s = lm_snap(*v2x + xoe - 0.5f);
        q.x[0] = x1s - fw/2; q.x[1] = x2s - fw/2; q.x[2] = x2s + fw/2; q.x[3] = x1s + fw/2;
        q.y[0] = lm_snap(*v1y + yo - 0.5f); q.y[1] = lm_snap(*v2y + yoe - 0.5f);
        q.y[2] = q.y[1];                     q.y[3] = q.y[0];
    }
    q.ok = true;
    return q;
}
/* Variant search (p12): llvmpipe matches s=+1, ownv=3 (own iff a<0 || (a==0 && b<0)) with
 * y flipped (y_gallium = H - y_gl) and bottom_edge_rule = true.
 * pixel (px,py) in the same (gallium) window space; centre (px+0.5,py+0.5) = fixed (256px, 256py) */
static bool lm_covers_v(const lm_quad *q, int px, int py, int s, int ownv) {
    if (!q->ok) return false;
    int64_t X = (int64_t)px * 256, Y = (int64_t)py * 256;
    for (int i = 0; i < 4; i++) {
        int j = (i + 1) & 3;
        int64_t a = q->y[i] - q->y[j];          /* coefficient on -x */
        int64_t b = q->x[i] - q->x[j];          /* coefficient on +y */
        int64_t e = a * (q->x[i] - X) + b * (Y - q->y[i]);
        int sa = (ownv & 1) ? -1 : 1, sb = (ownv & 2) ? -1 : 1;
        bool own = sa * a > 0 || (a == 0 && sb * b > 0);
        if (!(s * e > 0 || (e == 0 && own))) return false;
    }
    return true;
}

/* The variant that matches llvmpipe: GL window coords in, H = framebuffer height. */
static lm_quad lm_setup_gl(float ax, float ay, float bx, float by, float width, int H) {
    return lm_setup(ax, (float)H - ay, bx, (float)H - by, width, true);
}
static bool lm_covers_gl(const lm_quad *q, int x, int y, int H) { return lm_covers_v(q, x, H - 1 - y, 1, 3); }
