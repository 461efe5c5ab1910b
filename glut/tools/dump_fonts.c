/* Dumps the glyph facts of the installed freeglut (libglut.a) as plain text
 * for gen_data.py.  The structure layouts below are freeglut 3.x's internal
 * font records (facts about the reference binary), declared here by hand. */
#include <stdio.h>

struct bitmap_font { char *name; int count; int height; const unsigned char **glyphs; float xorig, yorig; };
struct stroke_vertex { float x, y; };
struct stroke_strip { int count; const struct stroke_vertex *v; };
struct stroke_char { float right; int count; const struct stroke_strip *strips; };
struct stroke_font { char *name; int count; float height; const struct stroke_char **chars; };

extern struct bitmap_font fgFontFixed8x13, fgFontFixed9x15, fgFontTimesRoman10, fgFontTimesRoman24,
    fgFontHelvetica10, fgFontHelvetica12, fgFontHelvetica18;
extern struct stroke_font fgStrokeRoman, fgStrokeMonoRoman;

static void bitmap(const char *tag, const struct bitmap_font *f)
{
    printf("B %s %d %d %.9g %.9g\n", tag, f->count, f->height, f->xorig, f->yorig);
    for (int c = 0; c < f->count; c++) {
        const unsigned char *g = f->glyphs[c];
        int w = g ? g[0] : 0;
        int n = g ? 1 + f->height * ((w + 7) / 8) : 0;
        printf("G");
        for (int i = 0; i < n; i++) printf(" %d", g[i]);
        printf("\n");
    }
}

static void stroke(const char *tag, const struct stroke_font *f)
{
    printf("S %s %d %.9g\n", tag, f->count, f->height);
    for (int c = 0; c < f->count; c++) {
        const struct stroke_char *s = f->chars[c];
        if (!s) { printf("C -\n"); continue; }
        printf("C %.9g %d\n", s->right, s->count);
        for (int i = 0; i < s->count; i++) {
            printf("P");
            for (int j = 0; j < s->strips[i].count; j++)
                printf(" %.9g %.9g", s->strips[i].v[j].x, s->strips[i].v[j].y);
            printf("\n");
        }
    }
}

int main(void)
{
    bitmap("FIXED_8X13", &fgFontFixed8x13);
    bitmap("FIXED_9X15", &fgFontFixed9x15);
    bitmap("TIMES_ROMAN_10", &fgFontTimesRoman10);
    bitmap("TIMES_ROMAN_24", &fgFontTimesRoman24);
    bitmap("HELVETICA_10", &fgFontHelvetica10);
    bitmap("HELVETICA_12", &fgFontHelvetica12);
    bitmap("HELVETICA_18", &fgFontHelvetica18);
    stroke("ROMAN", &fgStrokeRoman);
    stroke("MONO_ROMAN", &fgStrokeMonoRoman);
    return 0;
}
