/* Which context a GL call reaches, as threads come and go and the process
 * forks. The library is dlopen()ed (argv[1]), so its thread-locals are
 * allocated per thread and freed at thread exit, as in programs that load
 * libGL at run time. fixedgl reaches one thread's context without the
 * thread-local lookup (src/ffi/current.rs); every check here is about a
 * thread that must not reach another's:
 *  - a thread that exits with its context still current, then new threads
 *    (which get the dead thread's stack and thread pointer back): no context
 *    until they make their own, and theirs draws;
 *  - fork() while another thread has a current context: in the child, a
 *    new thread has none.
 * Each thread leaves an error pending in its context, and a thread without
 * a context must read none. Prints "ok" and exits 0 when all checks pass. */
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#define SIZE 16
#define GL_UNSIGNED_BYTE 0x1401
#define GL_COLOR_BUFFER_BIT 0x4000
#define GL_TRIANGLES 0x0004
#define OSMESA_RGBA 0x1908
#define GL_INVALID_ENUM 0x0500

typedef void *Ctx;
static Ctx (*CreateContextExt)(unsigned, int, int, int, Ctx);
static unsigned char (*MakeCurrent)(Ctx, void *, unsigned, int, int);
static void (*DestroyContext)(Ctx);
static Ctx (*GetCurrentContext)(void);
static unsigned (*GetError)(void);
static void (*Enable)(unsigned);
static void (*ClearColor)(float, float, float, float);
static void (*Clear)(unsigned);
static void (*Begin)(unsigned);
static void (*End)(void);
static void (*Color3f)(float, float, float);
static void (*Vertex2f)(float, float);
static void (*Finish)(void);

static int failures;
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

static void fail(const char *what, int round)
{
    pthread_mutex_lock(&lock);
    printf("FAIL %s (round %d)\n", what, round);
    failures++;
    pthread_mutex_unlock(&lock);
}

/* GL calls that must do nothing without a context (glGetError first: the
 * first call of a new thread may be one that never touches its
 * thread-locals). */
static void no_context_calls(int round)
{
    if (GetError())
        fail("a thread without a context reads an error", round);
    if (GetCurrentContext())
        fail("a new thread has a current context", round);
    Color3f(1, 0, 0);
    Begin(GL_TRIANGLES);
    Vertex2f(-1, -1);
    Vertex2f(3, -1);
    Vertex2f(-1, 3);
    End();
    Clear(GL_COLOR_BUFFER_BIT);
    Finish();
    if (GetError())
        fail("a thread without a context reads an error after calls", round);
}

/* Makes a context current, draws green over the whole buffer, checks it
 * and leaves GL_INVALID_ENUM pending. */
static Ctx draw_own(unsigned char *buf, int round)
{
    Ctx ctx = CreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !MakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, SIZE, SIZE)) {
        fail("make current", round);
        return ctx;
    }
    if (GetError())
        fail("a new context has an error", round);
    ClearColor(0, 0, 1, 1);
    Clear(GL_COLOR_BUFFER_BIT);
    Color3f(0, 1, 0);
    Begin(GL_TRIANGLES);
    Vertex2f(-1, -1);
    Vertex2f(3, -1);
    Vertex2f(-1, 3);
    End();
    Finish();
    for (int i = 0; i < SIZE * SIZE; i++)
        if (buf[4 * i] != 0 || buf[4 * i + 1] != 255 || buf[4 * i + 2] != 0) {
            fail("own drawing", round);
            break;
        }
    if (GetCurrentContext() != ctx)
        fail("current context", round);
    Enable(0xdead);
    return ctx;
}

/* A thread that checks it has no context, draws with its own and exits
 * with it still current (odd rounds) or after destroying it. */
static void *visitor(void *arg)
{
    int round = (int)(long)arg;
    unsigned char *buf = calloc(SIZE * SIZE, 4);
    no_context_calls(round);
    Ctx ctx = draw_own(buf, round);
    if (GetError() != GL_INVALID_ENUM)
        fail("own pending error", round);
    Enable(0xdead);
    if (round % 2 == 0) {
        DestroyContext(ctx);
        no_context_calls(round);
        free(buf);
    }
    return NULL;
}

static pthread_barrier_t forked;

/* Holds a current context with an error pending while the main thread forks. */
static void *holder(void *arg)
{
    unsigned char *buf = arg;
    draw_own(buf, -1);
    pthread_barrier_wait(&forked);
    pthread_barrier_wait(&forked);
    if (GetError() != GL_INVALID_ENUM)
        fail("the holder's pending error after the fork", -1);
    return NULL;
}

static void *child_thread(void *arg)
{
    (void)arg;
    unsigned char *buf = calloc(SIZE * SIZE, 4);
    no_context_calls(-2);
    draw_own(buf, -2);
    return NULL;
}

#define LOAD(var, name)                                                                                            \
    do {                                                                                                           \
        *(void **)&var = dlsym(lib, name);                                                                         \
        if (!var) {                                                                                                \
            printf("no %s\n", name);                                                                               \
            return 1;                                                                                              \
        }                                                                                                          \
    } while (0)

int main(int argc, char **argv)
{
    if (argc < 2)
        return 2;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        printf("dlopen: %s\n", dlerror());
        return 1;
    }
    LOAD(CreateContextExt, "OSMesaCreateContextExt");
    LOAD(MakeCurrent, "OSMesaMakeCurrent");
    LOAD(DestroyContext, "OSMesaDestroyContext");
    LOAD(GetCurrentContext, "OSMesaGetCurrentContext");
    LOAD(GetError, "glGetError");
    LOAD(Enable, "glEnable");
    LOAD(ClearColor, "glClearColor");
    LOAD(Clear, "glClear");
    LOAD(Begin, "glBegin");
    LOAD(End, "glEnd");
    LOAD(Color3f, "glColor3f");
    LOAD(Vertex2f, "glVertex2f");
    LOAD(Finish, "glFinish");

    /* Threads one after the other: each gets its predecessor's stack. */
    for (int round = 0; round < 16; round++) {
        pthread_t t;
        pthread_create(&t, NULL, visitor, (void *)(long)round);
        pthread_join(t, NULL);
        no_context_calls(round);
    }

    /* The main thread with a context of its own, while others come and go. */
    unsigned char main_buf[SIZE * SIZE * 4];
    draw_own(main_buf, 100);
    for (int round = 16; round < 24; round++) {
        pthread_t t;
        pthread_create(&t, NULL, visitor, (void *)(long)round);
        pthread_join(t, NULL);
        if (GetError() != GL_INVALID_ENUM)
            fail("the main thread's pending error", round);
        Enable(0xdead);
    }
    MakeCurrent(NULL, NULL, 0, 0, 0);
    no_context_calls(101);

    /* fork() while another thread holds a context. */
    static unsigned char holder_buf[SIZE * SIZE * 4];
    pthread_barrier_init(&forked, NULL, 2);
    pthread_t h;
    pthread_create(&h, NULL, holder, holder_buf);
    pthread_barrier_wait(&forked);
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        alarm(30);
        for (int i = 0; i < 4; i++) {
            pthread_t t;
            pthread_create(&t, NULL, child_thread, NULL);
            pthread_join(t, NULL);
        }
        no_context_calls(-3);
        fflush(stdout);
        _exit(failures ? 1 : 0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        fail("the fork's child", -3);
    pthread_barrier_wait(&forked);
    pthread_join(h, NULL);

    if (failures)
        return 1;
    printf("ok\n");
    return 0;
}
