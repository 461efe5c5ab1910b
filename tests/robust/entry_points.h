/* Shared between the hand-written driver (entry_points.c) and the calls that
 * tests/every_entry_point.rs generates from scripts/gl-api.txt (calls.c). */
#ifndef ROBUST_ENTRY_POINTS_H
#define ROBUST_ENTRY_POINTS_H

#include <GL/gl.h>
#include <stddef.h>

/* The argument sets every entry point is called with. */
enum scenario {
    S_BENIGN,    /* plausible values (tests/robust/valid-args.txt where listed) */
    S_BAD_ENUM,  /* every GLenum argument 0x7fff0000: no GL enum has that value */
    S_NEG_SIZE,  /* every GLsizei argument -1 */
    S_ZERO_SIZE, /* every GLsizei argument 0 */
    S_NULL,      /* every pointer argument NULL */
    S_NAN,       /* every float/double argument, and every value behind a float pointer, NaN */
    S_PINF,      /* +Inf */
    S_NINF,      /* -Inf */
    S_HUGE,      /* 1e30 (float), 1e300 (double) */
    S_NHUGE,     /* -1e30, -1e300 */
    S_TINY,      /* 1e-40 (a float denormal), 1e-310 */
    S_IMAX,      /* every integer argument (and value behind an integer pointer) its type's maximum */
    S_IMIN,      /* its type's minimum */
    S_COUNT
};

extern const char *const scenario_names[S_COUNT];

/* Input arrays, refilled for each scenario; large enough for any read a
 * call with the sizes used here may make. */
#define IN_ELEMS 16384
extern GLfloat in_f[IN_ELEMS];
extern GLdouble in_d[IN_ELEMS];
extern GLint in_i[IN_ELEMS];
extern GLuint in_ui[IN_ELEMS];
extern GLshort in_s[IN_ELEMS];
extern GLushort in_us[IN_ELEMS];
extern GLbyte in_b[IN_ELEMS];
extern GLubyte in_ub[IN_ELEMS];
extern GLboolean in_bool[IN_ELEMS];
extern GLsizei in_sizei[IN_ELEMS];
extern const GLvoid *in_ptrs[16];
/* Output memory, filled with a sentinel before each call. */
#define OUT_BYTES 262144
extern unsigned char out_buf[OUT_BYTES];

/* Generated: one record per entry point of scripts/gl-api.txt's GL sections. */
struct entry {
    const char *name;
    void *sym;                       /* resolved with dlsym before use */
    unsigned scenarios;              /* bit i: scenario i applies */
    int implemented;                 /* 0: listed in src/ffi/stubs.rs */
    int allowed_in_begin_end;        /* GL 2.1 §2.6.3's list */
    int draws;                       /* may change the framebuffer outside glBegin/glEnd */
    int check_no_error;              /* its valid-args.txt call must give no error */
    int check_negative_size;         /* all other arguments valid when the sizes are -1 */
    int imaging;                     /* of the optional imaging subset (GL_ARB_imaging) */
    void (*call)(void *sym, int scenario);
};
extern struct entry entries[];
extern const int entry_count;

#endif
