/* Calls every GL entry point of a libGL-style library (found with dlopen and
 * dlsym) with adversarial arguments, and checks what GL promises.
 *
 * Usage: entry_points [--mesa] <library.so> [name-filter]
 *
 * --mesa checks the expectations themselves against Mesa's libOSMesa: every
 * entry point counts as implemented, and the NULL scenario (a caller error
 * that Mesa, like most GL libraries, answers with a crash) is left out.
 *
 * Each entry point runs in its own forked child, so that a crash or hang is
 * reported against it instead of ending the run. In the child, for each
 * scenario (entry_points.h) that applies to the entry point:
 *   - with no context ever made current, and again after the current context
 *     was destroyed: no crash, glGetError is 0, output memory untouched;
 *   - outside glBegin/glEnd: the spec's error for bad enums (INVALID_ENUM),
 *     negative sizes (INVALID_VALUE), no error for the valid calls of
 *     valid-args.txt; colour and depth unchanged unless the command draws,
 *     and if it draws, only colours it can produce and depth within range;
 *   - between glBegin and glEnd: INVALID_OPERATION for each command GL does
 *     not allow there, none for those it allows; nothing drawn.
 * The child's stderr goes to a file: anything written there (a Rust panic
 * message, which catch_unwind does not silence) fails the call that wrote it.
 *
 * Output lines: "FAIL <entry> <mode> <scenario>: <what>", then
 * "SUMMARY entries=N implemented=N stubs=N calls=N failures=N". */
#define _GNU_SOURCE
#include "entry_points.h"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

const char *const scenario_names[S_COUNT] = {
    "benign", "bad-enum", "negative-size", "zero-size", "null", "nan", "+inf",
    "-inf", "huge", "-huge", "tiny", "int-max", "int-min",
};

GLfloat in_f[IN_ELEMS];
GLdouble in_d[IN_ELEMS];
GLint in_i[IN_ELEMS];
GLuint in_ui[IN_ELEMS];
GLshort in_s[IN_ELEMS];
GLushort in_us[IN_ELEMS];
GLbyte in_b[IN_ELEMS];
GLubyte in_ub[IN_ELEMS];
GLboolean in_bool[IN_ELEMS];
GLsizei in_sizei[IN_ELEMS];
const GLvoid *in_ptrs[16];
unsigned char out_buf[OUT_BYTES];

#define W 24
#define H 20
#define SENTINEL 0xA5
#define DEPTH_MAX 0xFFFFFFu

/* The OSMesa API, resolved from the library under test. */
static OSMesaContext (*p_CreateContextExt)(GLenum, GLint, GLint, GLint, OSMesaContext);
static OSMesaContext (*p_CreateContext)(GLenum, OSMesaContext);
static OSMesaContext (*p_CreateContextAttribs)(const int *, OSMesaContext);
static void (*p_DestroyContext)(OSMesaContext);
static GLboolean (*p_MakeCurrent)(OSMesaContext, void *, GLenum, GLsizei, GLsizei);
static OSMesaContext (*p_GetCurrentContext)(void);
static void (*p_PixelStore)(GLint, GLint);
static void (*p_GetIntegerv)(GLint, GLint *);
static GLboolean (*p_GetDepthBuffer)(OSMesaContext, GLint *, GLint *, GLint *, void **);
static GLboolean (*p_GetColorBuffer)(OSMesaContext, GLint *, GLint *, GLint *, void **);
static void *(*p_GetProcAddress)(const char *);
static void (*p_ColorClamp)(GLboolean);
static void (*p_Postprocess)(OSMesaContext, const char *, unsigned);

static GLenum (*p_glGetError)(void);
static void (*p_glBegin)(GLenum);
static void (*p_glEnd)(void);
static void (*p_glEndList)(void);
static void (*p_glClearColor)(GLfloat, GLfloat, GLfloat, GLfloat);
static void (*p_glClear)(GLbitfield);
static void (*p_glEnable)(GLenum);
static void (*p_glColor3f)(GLfloat, GLfloat, GLfloat);
static void (*p_glVertex3f)(GLfloat, GLfloat, GLfloat);
static void (*p_glFinish)(void);
static const GLubyte *(*p_glGetString)(GLenum);

/* Where the child is, for the parent to name a crash. */
struct progress {
    int entry, scenario;
    char mode[16];
};
static struct progress *progress;

static int failures_in_child;
static int mesa_mode;
static int calls;
static int stderr_fd;
static off_t stderr_seen;

static void fail(const struct entry *e, const char *mode, int s, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    printf("FAIL %s %s %s: ", e ? e->name : "-", mode, s >= 0 ? scenario_names[s] : "-");
    vprintf(fmt, ap);
    printf("\n");
    fflush(stdout);
    va_end(ap);
    failures_in_child++;
}

static void *must_sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        printf("FAIL %s load -: not exported\n", name);
        fflush(stdout);
    }
    return p;
}

static void fill_inputs(int s) {
    float f = 0.5f;
    double d = 0.5;
    switch (s) {
    case S_NAN: f = NAN; d = NAN; break;
    case S_PINF: f = INFINITY; d = INFINITY; break;
    case S_NINF: f = -INFINITY; d = -INFINITY; break;
    case S_HUGE: f = 1e30f; d = 1e300; break;
    case S_NHUGE: f = -1e30f; d = -1e300; break;
    case S_TINY: f = 1e-40f; d = 1e-310; break;
    default: break;
    }
    for (int k = 0; k < IN_ELEMS; k++) {
        in_f[k] = f;
        in_d[k] = d;
        in_i[k] = s == S_IMAX ? INT32_MAX : s == S_IMIN ? INT32_MIN : 1;
        in_ui[k] = s == S_IMAX ? UINT32_MAX : s == S_IMIN ? 0 : 1;
        in_s[k] = s == S_IMAX ? INT16_MAX : s == S_IMIN ? INT16_MIN : 1;
        in_us[k] = s == S_IMAX ? UINT16_MAX : s == S_IMIN ? 0 : 1;
        in_b[k] = s == S_IMAX ? INT8_MAX : s == S_IMIN ? INT8_MIN : 1;
        in_ub[k] = s == S_IMAX ? 0xFF : 0;
        in_bool[k] = s == S_IMAX ? 0xFF : 1;
        in_sizei[k] = s == S_NEG_SIZE ? -1 : s == S_ZERO_SIZE ? 0 : 1;
    }
    for (int k = 0; k < 16; k++) in_ptrs[k] = in_ub;
    memset(out_buf, SENTINEL, sizeof out_buf);
}

static int out_untouched(void) {
    for (size_t k = 0; k < sizeof out_buf; k++)
        if (out_buf[k] != SENTINEL) return 0;
    return 1;
}

/* Did the library write to stderr since the last look? */
static int stderr_grew(void) {
    struct stat st;
    if (fstat(stderr_fd, &st) != 0) return 0;
    int grew = st.st_size > stderr_seen;
    stderr_seen = st.st_size;
    return grew;
}

static GLenum drain_errors(void) {
    GLenum first = 0, e;
    for (int k = 0; k < 8 && (e = p_glGetError()) != 0; k++)
        if (!first) first = e;
    return first;
}

/* ---- The framebuffer and its checks ---- */

static unsigned char color[W * H * 4], color_before[W * H * 4];
static GLuint depth_before[W * H];
static GLuint *depth;
static OSMesaContext ctx;
static unsigned char background[4];
static int has_imaging;

static int make_context(void) {
    ctx = p_CreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !p_MakeCurrent(ctx, color, GL_UNSIGNED_BYTE, W, H)) return 0;
    GLint w, h, bpv;
    void *buf;
    if (!p_GetDepthBuffer(ctx, &w, &h, &bpv, &buf) || bpv != 4 || w != W || h != H) return 0;
    depth = buf;
    /* A cleared background with one depth-tested red triangle on it. */
    p_glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    p_glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    p_glEnable(GL_DEPTH_TEST);
    p_glColor3f(1, 0, 0);
    p_glBegin(GL_TRIANGLES);
    p_glVertex3f(-0.8f, -0.8f, 0.0f);
    p_glVertex3f(0.8f, -0.6f, 0.2f);
    p_glVertex3f(0.0f, 0.9f, -0.3f);
    p_glEnd();
    p_glFinish();
    memcpy(background, color, 4); /* pixel 0,0: the triangle does not reach it */
    const char *ext = (const char *)p_glGetString(GL_EXTENSIONS);
    has_imaging = ext && strstr(ext, "GL_ARB_imaging") != NULL;
    return drain_errors() == 0;
}

static void snapshot(void) {
    memcpy(color_before, color, sizeof color);
    memcpy(depth_before, depth, sizeof depth_before);
}

/* Colours a drawing command of these tests may produce: the background, the
 * current colour (red), the initial raster colour (white), and pixels from
 * the zero-filled or 0xFF-filled input arrays. */
static int allowed_color(const unsigned char *p) {
    static const unsigned char ok[][4] = {
        {0, 0, 0, 0}, {0, 0, 0, 255}, {255, 0, 0, 255}, {255, 255, 255, 255},
    };
    if (!memcmp(p, background, 4)) return 1;
    for (size_t k = 0; k < sizeof ok / sizeof ok[0]; k++)
        if (!memcmp(p, ok[k], 4)) return 1;
    return 0;
}

static void check_framebuffer(const struct entry *e, const char *mode, int s, int may_draw) {
    if (!may_draw) {
        if (memcmp(color, color_before, sizeof color))
            fail(e, mode, s, "changed the colour buffer");
        if (memcmp(depth, depth_before, sizeof depth_before))
            fail(e, mode, s, "changed the depth buffer");
        return;
    }
    for (int k = 0; k < W * H; k++) {
        if (!allowed_color(color + 4 * k)) {
            fail(e, mode, s, "pixel %d,%d = %d,%d,%d,%d: a colour this call cannot produce", k % W, k / W,
                 color[4 * k], color[4 * k + 1], color[4 * k + 2], color[4 * k + 3]);
            break;
        }
        if (depth[k] > DEPTH_MAX) {
            fail(e, mode, s, "depth %d,%d = %#x exceeds 24 bits", k % W, k / W, depth[k]);
            break;
        }
    }
}

/* ---- One entry point, all scenarios, all modes ---- */

static void set_progress(int entry, int s, const char *mode) {
    progress->entry = entry;
    progress->scenario = s;
    snprintf(progress->mode, sizeof progress->mode, "%s", mode);
}

static int applies(const struct entry *e, int s) {
    if (mesa_mode && s == S_NULL) return 0;
    return (e->scenarios >> s) & 1;
}

/* Closes what a successful call opened, so the next call starts clean. */
static void close_after(const struct entry *e) {
    if (!strcmp(e->name, "glBegin")) p_glEnd();
    if (!strcmp(e->name, "glNewList")) p_glEndList();
}

static void no_context_calls(int index, const char *mode) {
    struct entry *e = &entries[index];
    for (int s = 0; s < S_COUNT; s++) {
        if (!applies(e, s)) continue;
        fill_inputs(s);
        set_progress(index, s, mode);
        e->call(e->sym, s);
        calls++;
        if (!out_untouched()) fail(e, mode, s, "wrote output memory without a context");
        if (p_glGetError() != 0) fail(e, mode, s, "glGetError is not 0 without a context");
        if (stderr_grew()) fail(e, mode, s, "wrote to stderr (a panic?)");
    }
}

static void outside_calls(int index) {
    struct entry *e = &entries[index];
    for (int s = 0; s < S_COUNT; s++) {
        if (!applies(e, s)) continue;
        drain_errors();
        fill_inputs(s);
        snapshot();
        set_progress(index, s, "outside");
        e->call(e->sym, s);
        calls++;
        close_after(e);
        GLenum err = p_glGetError();
        p_glFinish();
        drain_errors();
        if (stderr_grew()) fail(e, "outside", s, "wrote to stderr (a panic?)");
        check_framebuffer(e, "outside", s, e->draws);
        if (!e->implemented) continue;
        /* The imaging subset is optional: without GL_ARB_imaging any error is
         * acceptable (Mesa: GL_INVALID_OPERATION). */
        if (e->imaging && !has_imaging) continue;
        if (s == S_BAD_ENUM && err != GL_INVALID_ENUM)
            fail(e, "outside", s, "error %#x, expected GL_INVALID_ENUM", err);
        if (s == S_NEG_SIZE && e->check_negative_size && err != GL_INVALID_VALUE)
            fail(e, "outside", s, "error %#x, expected GL_INVALID_VALUE", err);
        if (s == S_BENIGN && e->check_no_error && err != 0)
            fail(e, "outside", s, "error %#x for the valid call of valid-args.txt", err);
    }
}

static void inside_calls(int index) {
    struct entry *e = &entries[index];
    if (!strcmp(e->name, "glEnd") || !strcmp(e->name, "glGetError")) return;
    for (int s = 0; s < S_COUNT; s++) {
        if (!applies(e, s)) continue;
        drain_errors();
        fill_inputs(s);
        snapshot();
        p_glBegin(GL_TRIANGLES);
        set_progress(index, s, "inside");
        e->call(e->sym, s);
        calls++;
        p_glEnd();
        p_glFinish();
        GLenum err = p_glGetError();
        drain_errors();
        if (stderr_grew()) fail(e, "inside", s, "wrote to stderr (a panic?)");
        /* One vertex of a triangle, no arrays, no maps, empty lists: nothing may draw. */
        check_framebuffer(e, "inside", s, 0);
        if (!e->implemented || s != S_BENIGN) continue;
        if (!e->allowed_in_begin_end && err != GL_INVALID_OPERATION)
            fail(e, "inside", s, "error %#x, expected GL_INVALID_OPERATION between glBegin and glEnd", err);
        if (e->allowed_in_begin_end && err == GL_INVALID_OPERATION)
            fail(e, "inside", s, "GL_INVALID_OPERATION, but GL allows this between glBegin and glEnd");
        if (e->allowed_in_begin_end && e->check_no_error && err != 0)
            fail(e, "inside", s, "error %#x for a valid call between glBegin and glEnd", err);
    }
}

static int run_entry(int index) {
    struct entry *e = &entries[index];
    if (!e->sym) return 1;
    no_context_calls(index, "no-context");
    if (!make_context()) {
        fail(e, "setup", -1, "could not make the test context");
        return 1;
    }
    outside_calls(index);
    inside_calls(index);
    /* Destroy the current context, then call again: it must act as no context. */
    p_DestroyContext(ctx);
    no_context_calls(index, "destroyed");
    return failures_in_child ? 1 : 0;
}

/* ---- The OSMesa API, by hand: its arguments are handles and sizes ---- */

static void osmesa_checks(void) {
    const char *m = "osmesa";
    static unsigned char buf[W * H * 4];
    if (p_GetCurrentContext() != NULL) fail(NULL, m, -1, "a context is current at start");
    /* Bad formats and depth sizes: no context, no crash. */
    if (p_CreateContextExt(0x7fff0000, 24, 8, 0, NULL)) fail(NULL, m, -1, "context with a bad format");
    if (p_CreateContext(0x7fff0000, NULL)) fail(NULL, m, -1, "OSMesaCreateContext accepted a bad format");
    OSMesaContext c = p_CreateContextExt(OSMESA_RGBA, -5, -5, -5, NULL);
    if (c) p_DestroyContext(c);
    c = p_CreateContextExt(OSMESA_RGBA, INT32_MAX, INT32_MAX, INT32_MAX, NULL);
    if (c) p_DestroyContext(c);
    int bad_attribs[] = {0x7fff0000, 1, 0};
    c = p_CreateContextAttribs(bad_attribs, NULL);
    if (c) p_DestroyContext(c);
    c = p_CreateContextAttribs(NULL, NULL);
    if (c) p_DestroyContext(c);
    p_DestroyContext(NULL);
    /* Make-current with bad arguments fails cleanly. */
    c = p_CreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!c) {
        fail(NULL, m, -1, "OSMesaCreateContextExt(RGBA, 16, 0, 0) failed");
        return;
    }
    if (p_MakeCurrent(c, NULL, GL_UNSIGNED_BYTE, W, H)) fail(NULL, m, -1, "made current with a NULL buffer");
    if (p_MakeCurrent(c, buf, GL_FLOAT, W, H)) fail(NULL, m, -1, "made current with type GL_FLOAT");
    if (p_MakeCurrent(c, buf, GL_UNSIGNED_BYTE, 0, H)) fail(NULL, m, -1, "made current with width 0");
    if (p_MakeCurrent(c, buf, GL_UNSIGNED_BYTE, -1, -1)) fail(NULL, m, -1, "made current with width -1");
    if (p_MakeCurrent(c, buf, GL_UNSIGNED_BYTE, INT32_MAX, INT32_MAX))
        fail(NULL, m, -1, "made current with width INT_MAX");
    if (p_MakeCurrent(NULL, buf, GL_UNSIGNED_BYTE, W, H)) fail(NULL, m, -1, "made a NULL context current");
    if (!p_MakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H)) fail(NULL, m, -1, "could not make current");
    if (p_GetCurrentContext() != c) fail(NULL, m, -1, "OSMesaGetCurrentContext is not the context made current");
    /* Bad pixel-store and integer queries: no crash; NULL outputs allowed. */
    p_PixelStore(0x7fff0000, 1);
    p_PixelStore(OSMESA_ROW_LENGTH, -1);
    p_PixelStore(OSMESA_ROW_LENGTH, INT32_MAX);
    GLint v = 12345;
    p_GetIntegerv(0x7fff0000, &v);
    p_GetIntegerv(OSMESA_WIDTH, NULL);
    p_GetIntegerv(OSMESA_WIDTH, &v);
    if (v != W) fail(NULL, m, -1, "OSMESA_WIDTH is %d, expected %d", v, W);
    GLint w, h, f;
    void *p;
    p_GetColorBuffer(c, NULL, NULL, NULL, NULL);
    p_GetDepthBuffer(c, NULL, NULL, NULL, NULL);
    if (!p_GetColorBuffer(c, &w, &h, &f, &p) || p != buf) fail(NULL, m, -1, "OSMesaGetColorBuffer");
    if (!p_GetDepthBuffer(c, &w, &h, &f, &p) || f != 4) fail(NULL, m, -1, "OSMesaGetDepthBuffer");
    if (p_GetColorBuffer(NULL, &w, &h, &f, &p)) fail(NULL, m, -1, "OSMesaGetColorBuffer(NULL) succeeded");
    if (p_GetDepthBuffer(NULL, &w, &h, &f, &p)) fail(NULL, m, -1, "OSMesaGetDepthBuffer(NULL) succeeded");
    if (p_GetProcAddress(NULL)) fail(NULL, m, -1, "OSMesaGetProcAddress(NULL) is not NULL");
    if (p_GetProcAddress("glNoSuchFunction")) fail(NULL, m, -1, "OSMesaGetProcAddress of an unknown name");
    if (p_GetProcAddress("") ) fail(NULL, m, -1, "OSMesaGetProcAddress(\"\") is not NULL");
    if (p_GetProcAddress("glBegin") != (void *)p_glBegin)
        fail(NULL, m, -1, "OSMesaGetProcAddress(\"glBegin\") is not glBegin");
    p_ColorClamp(0xFF);
    p_Postprocess(c, NULL, 1);
    p_Postprocess(NULL, "nothing", 0);
    /* Releasing, then destroying while current. */
    if (!p_MakeCurrent(NULL, NULL, 0, 0, 0)) fail(NULL, m, -1, "releasing the current context failed");
    if (p_GetCurrentContext() != NULL) fail(NULL, m, -1, "a context is current after releasing it");
    p_MakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H);
    p_DestroyContext(c);
    if (p_GetCurrentContext() != NULL) fail(NULL, m, -1, "a destroyed context is still current");
    p_glClear(GL_COLOR_BUFFER_BIT);
    if (p_glGetError() != 0) fail(NULL, m, -1, "glGetError is not 0 after the current context was destroyed");
}

/* ---- The parent: one child per entry point ---- */

static int run_child(const char *label, int index, int *crashed) {
    char path[] = "/tmp/fixedgl-entry-XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0) return 1;
    unlink(path);
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        dup2(fd, 2);
        stderr_fd = 2;
        alarm(20);
        int rc;
        if (index < 0) {
            osmesa_checks();
            rc = failures_in_child ? 1 : 0;
        } else {
            rc = run_entry(index);
        }
        printf("CALLS %d\n", calls);
        fflush(stdout);
        _exit(rc);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    *crashed = 0;
    if (WIFSIGNALED(status)) {
        *crashed = 1;
        printf("FAIL %s %s %s: killed by signal %d (%s)\n", label, progress->mode,
               progress->scenario >= 0 ? scenario_names[progress->scenario] : "-", WTERMSIG(status),
               WTERMSIG(status) == SIGALRM ? "hang" : "crash");
    }
    struct stat st;
    if (fstat(fd, &st) == 0 && st.st_size > 0) {
        char text[2048] = {0};
        pread(fd, text, sizeof text - 1, 0);
        printf("STDERR %s: %s\n", label, text);
    }
    close(fd);
    fflush(stdout);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

int main(int argc, char **argv) {
    if (argc > 1 && !strcmp(argv[1], "--mesa")) {
        mesa_mode = 1;
        argv++;
        argc--;
    }
    if (argc < 2) {
        fprintf(stderr, "usage: %s [--mesa] library.so [filter]\n", argv[0]);
        return 2;
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        printf("FAIL - load -: %s\n", dlerror());
        return 1;
    }
    const char *filter = argc > 2 ? argv[2] : NULL;
    int missing = 0;
#define SYM(var, name) if (!(*(void **)&var = must_sym(lib, name))) missing++
    SYM(p_CreateContextExt, "OSMesaCreateContextExt");
    SYM(p_CreateContext, "OSMesaCreateContext");
    SYM(p_CreateContextAttribs, "OSMesaCreateContextAttribs");
    SYM(p_DestroyContext, "OSMesaDestroyContext");
    SYM(p_MakeCurrent, "OSMesaMakeCurrent");
    SYM(p_GetCurrentContext, "OSMesaGetCurrentContext");
    SYM(p_PixelStore, "OSMesaPixelStore");
    SYM(p_GetIntegerv, "OSMesaGetIntegerv");
    SYM(p_GetDepthBuffer, "OSMesaGetDepthBuffer");
    SYM(p_GetColorBuffer, "OSMesaGetColorBuffer");
    SYM(p_GetProcAddress, "OSMesaGetProcAddress");
    SYM(p_ColorClamp, "OSMesaColorClamp");
    SYM(p_Postprocess, "OSMesaPostprocess");
    SYM(p_glGetError, "glGetError");
    SYM(p_glBegin, "glBegin");
    SYM(p_glEnd, "glEnd");
    SYM(p_glEndList, "glEndList");
    SYM(p_glClearColor, "glClearColor");
    SYM(p_glClear, "glClear");
    SYM(p_glEnable, "glEnable");
    SYM(p_glColor3f, "glColor3f");
    SYM(p_glVertex3f, "glVertex3f");
    SYM(p_glFinish, "glFinish");
    SYM(p_glGetString, "glGetString");
    if (missing) return 1;
    for (int k = 0; k < entry_count; k++) {
        entries[k].sym = dlsym(lib, entries[k].name);
        if (mesa_mode) entries[k].implemented = 1;
        if (!entries[k].sym) {
            printf("FAIL %s load -: not exported\n", entries[k].name);
            missing++;
        }
    }
    progress = mmap(NULL, sizeof *progress, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    int failed = 0, crashed, implemented = 0, ran = 0;
    if (!filter && !mesa_mode) {
        set_progress(-1, -1, "osmesa");
        failed += run_child("OSMesa", -1, &crashed);
    }
    for (int k = 0; k < entry_count; k++) {
        if (filter && !strstr(entries[k].name, filter)) continue;
        if (!entries[k].sym) continue;
        ran++;
        implemented += entries[k].implemented;
        set_progress(k, -1, "start");
        failed += run_child(entries[k].name, k, &crashed);
    }
    printf("SUMMARY entries=%d ran=%d implemented=%d stubs=%d failed-entries=%d missing=%d\n", entry_count, ran,
           implemented, ran - implemented, failed, missing);
    return failed || missing ? 1 : 0;
}
