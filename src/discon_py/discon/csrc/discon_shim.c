/*
 * discon_shim.c -- the Bladed-style DISCON entry point of discon_py.
 *
 * This file is compiled by cffi (discon_py.discon.build) into one shared
 * library, libdiscon_py.so, that OpenFAST's ServoDyn (or any Bladed-style
 * host) loads with dlopen and calls as
 *
 *     void DISCON(float *avrSWAP, int *aviFAIL, const char *accINFILE,
 *                 char *avcOUTNAME, char *avcMSG);
 *
 * The shim is thin: it knows records, lifecycles, files and threads, not
 * control.  The control law and the record map are Python modules compiled
 * by Numba (discon_py.law.step, discon_py.discon.record_map); the shim calls the record map's
 * @cfunc through a function pointer.
 *
 * Start-up.  The library's ELF constructor starts the Python interpreter of
 * the environment discon_py is installed in (see find_python()), with no
 * signal handlers, and releases the GIL.  When the library is loaded into a
 * process that already runs Python (a pytest harness using ctypes or cffi)
 * it attaches to that interpreter instead.  The first iStatus = 0 call of a
 * turbine calls discon_py.discon.entry.open_turbine (through cffi's
 * embedding), which loads the parameter file named by accINFILE, allocates
 * the turbine's state and returns pointers to it and the address of the
 * compiled step.
 *
 * Hot path.  Every iStatus = 1 call of an initialised turbine: validate
 * records 1, 49, 51 and 129, find the turbine by its avcOUTNAME (lock-free),
 * call the compiled step, copy a log row into a ring buffer if logging, map
 * the fault code onto aviFAIL.  No Python object, no GIL, no lock, no
 * allocation.
 *
 * Turbines.  A turbine is identified by the root of avcOUTNAME (the text
 * before its extension, as ROSCO does for its .dbg files) and by the
 * avrSWAP array it was initialised with.  Many turbines (FAST.Farm) share
 * one loaded library; each has its own state.  The registry of turbines is
 * an append-only array read without locks; insertions, initialisations and
 * closes take one process-wide mutex.
 *
 * Failure.  Every failure answers aviFAIL = -1 with a message in avcMSG
 * (at most record 49 bytes, NUL included) naming the file, key or record and
 * the reason; a warning answers aviFAIL = 1.  A start-up failure (Python,
 * Numba, the discon_py package) is permanent: every later call answers -1
 * with the same message.  A turbine whose initialisation failed answers -1
 * until it is initialised again (iStatus = 0).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

#include "discon_py_tables.h" /* generated from discon_py.law.faults and discon_py.law.signals */

/* ------------------------------------------------------------------ interface */

/* records read by the shim itself (1-based, as in the Bladed documentation) */
#define REC_STATUS 1
#define REC_DT 3
#define REC_MSG_SIZE 49
#define REC_INFILE_SIZE 50
#define REC_OUTNAME_SIZE 51
#define REC_ARRAY_SIZE 129
#define REC(k) (avrSWAP[(k) - 1])

#define STATUS_INIT 0
#define STATUS_STEP 1
#define STATUS_CLOSE (-1)
#define STATUS_CHECKPOINT (-8)
#define STATUS_RESTART (-9)

#define MAX_TURBINES 4096
#define MAX_STRING (1 << 20)     /* largest string length accepted from records 49-51 */
#define MAX_RECORDS (1 << 24)    /* largest array size accepted from record 129 */
#define STARTUP_ERROR_SIZE 2048
#define LOG_RING_ROWS 4096       /* rows buffered between the step and the writer thread */
#define LOG_WAIT_MIN_NS 100000L /* the writer's wait between batches adapts between these */
#define LOG_WAIT_MAX_NS 50000000L

/* the compiled record map, discon_py.discon.record_map.discon_step: io is this call's inputs and outputs
   (the state's own slots, or the log row of a logged call), last_io the previous call's */
typedef int32_t (*discon_step_fn)(float *swap, int32_t n_records, double *params, double *state, double *io,
                                  double *last_io);

#if DISCON_PY_HAS_COMPILED_STEP
/* the record map compiled ahead of time and linked in (discon_py.discon.compiled_step, csrc/numba_runtime.c) */
int32_t discon_py_compiled_step(float *swap, int32_t n_records, double *params, double *state, double *io,
                                double *last_io) __attribute__((visibility("hidden")));
long discon_py_rt_reached(void) __attribute__((visibility("hidden")));
#endif

/* filled by discon_py.discon.entry.open_turbine; library_build.py hands this very declaration to cffi */
struct discon_py_turbine {
    /* set by the shim before the call: source hash of the linked compiled step, "" if none */
    const char *compiled_step_sources;
    /* set by Python: 1 to step with the linked compiled step, 0 to call `step` (JIT-compiled) */
    int32_t use_compiled_step;
    double *params;
    double *state;
    int32_t n_params;
    int32_t n_state;
    void *step;
    int32_t step_completed;
    int32_t io_first;           /* the state slot of the io vector's home: the inputs, then the outputs */
    int32_t io_size;            /* slots of an io vector (a log row) */
    int32_t io_outputs;         /* the first output's slot in an io vector */
    int32_t state_fault_detail;
    int32_t output_fault_input;
    int32_t log_decimation;
    int32_t log_columns_count;
    const int32_t *log_columns; /* the io slot of each logged column */
    const char *log_header;
    const char *log_path;
    const char *layout_hash;
    const char *tables_hash;
    const char *parameter_file;
};

/* implemented in Python (cffi embedding_api, see library_build.py):
   1 ok, -1 turbine error (message set), -2 start-up error (message set),
   0 cffi's embedded start-up failed (it printed the reason on stderr) */
int discon_py_open(const char *parameter_file, const char *root, struct discon_py_turbine *turbine,
                   char *message, int message_size);
int discon_py_close(const char *root);

/* ------------------------------------------------------------------ state */

enum { T_EMPTY = 0, T_ACTIVE = 1, T_FAILED = 2, T_CLOSED = 3 };

struct log_writer;

struct turbine {
    _Atomic int status;
    /* immutable once published */
    char *outname;
    size_t outname_len;
    char *root;
    size_t root_len;
    /* written under g_lock before status is set to T_ACTIVE */
    const float *owner;            /* the avrSWAP array it was initialised with */
    struct discon_py_turbine info;
    discon_step_fn step;
    struct log_writer *log;
    double *io;                    /* the io vector's home in the state (info.io_first) */
    double *last_io;               /* the last call's io vector: io, or a row of log's ring */
    char *parameter_file;
    /* written by the turbine's own calls */
    int64_t calls;
    int64_t log_countdown;         /* calls until the next log row (1: this one) */
    int32_t last_code;
    char failure[STARTUP_ERROR_SIZE]; /* message of a failed initialisation */
};

static pthread_mutex_t g_lock = PTHREAD_MUTEX_INITIALIZER;
static struct turbine *_Atomic g_turbines[MAX_TURBINES];
static _Atomic int g_count;

enum { PY_NONE = 0, PY_EMBEDDED = 1, PY_ATTACHED = 2 };
static int g_python_mode;
static char g_python_program[4096];
static const char *g_python_source = "";
static char g_startup_error[STARTUP_ERROR_SIZE]; /* non-empty: permanent failure */
static _Atomic int g_startup_failed;

/* ------------------------------------------------------------------ messages */

struct call {
    float *avrSWAP;
    int *aviFAIL;
    char *msg;
    size_t msg_cap;               /* bytes of avcMSG we may write, NUL included (0: none) */
    const char *root;             /* for message prefixes (may be NULL) */
};

static void vsay(struct call *c, int fail, const char *fmt, va_list ap)
{
    *c->aviFAIL = fail;
    if (c->msg == NULL || c->msg_cap == 0)
        return;
    int n = 0;
    if (c->root != NULL)
        n = snprintf(c->msg, c->msg_cap, "discon_py [%s]: ", c->root);
    else
        n = snprintf(c->msg, c->msg_cap, "discon_py: ");
    if (n < 0)
        n = 0;
    if ((size_t)n < c->msg_cap)
        vsnprintf(c->msg + n, c->msg_cap - (size_t)n, fmt, ap);
}

__attribute__((format(printf, 2, 3)))
static void fail(struct call *c, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsay(c, -1, fmt, ap);
    va_end(ap);
}

__attribute__((format(printf, 2, 3)))
static void warn(struct call *c, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsay(c, 1, fmt, ap);
    va_end(ap);
}

static void ok(struct call *c)
{
    *c->aviFAIL = 0;
}

/* an integer-valued float in [lo, hi] */
static int is_count(float v, double lo, double hi)
{
    return v == v && v >= lo && v <= hi && (double)v == floor((double)v);
}

/* ------------------------------------------------------------------ Python start-up */

static void startup_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void startup_error(const char *fmt, ...)
{
    if (atomic_load_explicit(&g_startup_failed, memory_order_acquire))
        return; /* written once: later calls read it without the lock */
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(g_startup_error, sizeof g_startup_error, fmt, ap);
    va_end(ap);
    atomic_store_explicit(&g_startup_failed, 1, memory_order_release);
}

static int is_executable(const char *path)
{
    struct stat st;
    return path[0] != '\0' && stat(path, &st) == 0 && S_ISREG(st.st_mode) && access(path, X_OK) == 0;
}

/*
 * The Python interpreter to start, in order:
 *  1. the environment variable DISCON_PY_PYTHON (a python executable, usually
 *     <venv>/bin/python);
 *  2. the python recorded when the library was built by `discon-py build`
 *     or `make lib` (DISCON_PY_BUILD_PYTHON);
 *  3. for a library installed by pip into <prefix>/lib/pythonX.Y/site-packages/
 *     discon_py/lib/, the <prefix>/bin/python of that environment.
 */
static int find_python(void)
{
    const char *env = getenv("DISCON_PY_PYTHON");
    if (env != NULL && env[0] != '\0') {
        snprintf(g_python_program, sizeof g_python_program, "%s", env);
        g_python_source = "the environment variable DISCON_PY_PYTHON";
        if (!is_executable(g_python_program)) {
            startup_error("Python did not start: %s (from %s) is not an executable file", g_python_program,
                          g_python_source);
            return -1;
        }
        return 0;
    }
    if (DISCON_PY_BUILD_PYTHON[0] != '\0' && is_executable(DISCON_PY_BUILD_PYTHON)) {
        snprintf(g_python_program, sizeof g_python_program, "%s", DISCON_PY_BUILD_PYTHON);
        g_python_source = "the python recorded when the library was built";
        return 0;
    }
    Dl_info self;
    if (dladdr((void *)&find_python, &self) != 0 && self.dli_fname != NULL) {
        /* .../<prefix>/lib/pythonX.Y/site-packages/discon_py/lib/libdiscon_py.so: up 6 levels */
        char path[4096];
        snprintf(path, sizeof path, "%s", self.dli_fname);
        int up = 0;
        for (char *slash = strrchr(path, '/'); slash != NULL && up < 6; slash = strrchr(path, '/')) {
            *slash = '\0';
            up++;
        }
        if (up == 6) {
            const char *names[] = {"python" PY_VERSION_SHORT, "python3", "python"};
            for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
                snprintf(g_python_program, sizeof g_python_program, "%s/bin/%s", path, names[i]);
                if (is_executable(g_python_program)) {
                    g_python_source = "the environment the library is installed in";
                    return 0;
                }
            }
        }
    }
    if (DISCON_PY_BUILD_PYTHON[0] != '\0')
        startup_error("Python did not start: the python recorded at build time, %s, is missing; set "
                      "DISCON_PY_PYTHON to the python of the environment discon_py is installed in, or "
                      "rebuild with `discon-py build`", DISCON_PY_BUILD_PYTHON);
    else
        startup_error("Python did not start: no python found next to %s; set DISCON_PY_PYTHON to the "
                      "python of the environment discon_py is installed in",
                      self.dli_fname != NULL ? self.dli_fname : "the library");
    return -1;
}

__attribute__((constructor))
static void discon_py_library_loaded(void)
{
    if (Py_IsInitialized()) {
        /* loaded into a running Python: use it, if it is the version we were built for */
        const char *v = Py_GetVersion();
        if (strncmp(v, PY_VERSION_SHORT, strlen(PY_VERSION_SHORT)) != 0 ||
            (v[strlen(PY_VERSION_SHORT)] != '.' && v[strlen(PY_VERSION_SHORT)] != ' ')) {
            startup_error("loaded into a process running Python %.20s, but the library was built for Python %s",
                          v, PY_VERSION_SHORT);
            return;
        }
        g_python_mode = PY_ATTACHED;
        return;
    }
    if (find_python() != 0)
        return;

    /* hosts dlopen us with RTLD_LOCAL: make libpython's symbols global so that
       extension modules (_cffi_backend, numpy, llvmlite) can resolve them */
    Dl_info libpython;
    if (dladdr((void *)&Py_InitializeFromConfig, &libpython) != 0 && libpython.dli_fname != NULL)
        dlopen(libpython.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);

    PyConfig config;
    PyConfig_InitPythonConfig(&config);
    config.install_signal_handlers = 0; /* the host owns SIGINT, SIGFPE, ... */
    config.buffered_stdio = 0;
    config.parse_argv = 0;
    config.use_environment = 0;          /* ignore PYTHONHOME / PYTHONPATH meant for another Python */
    config.user_site_directory = 0;
    config.pathconfig_warnings = 0;
    PyStatus status = PyConfig_SetBytesString(&config, &config.program_name, g_python_program);
    if (!PyStatus_Exception(status))
        status = Py_InitializeFromConfig(&config);
    PyConfig_Clear(&config);
    if (PyStatus_Exception(status)) {
        startup_error("Python did not start from %s (from %s): %s%s%s", g_python_program, g_python_source,
                      status.func != NULL ? status.func : "", status.func != NULL ? ": " : "",
                      status.err_msg != NULL ? status.err_msg : "unknown error");
        return;
    }
    g_python_mode = PY_EMBEDDED;
    PyEval_SaveThread(); /* release the GIL: the hot path never takes it */
}

/* ------------------------------------------------------------------ log writer */

/* 1 if the processor has PREFETCHW (CPUID 0x80000001, ECX bit 8; the compiler emits it only for
   targets that have it, and the library is built for any x86-64) */
static int cpu_has_prefetchw(void)
{
#if defined(__x86_64__) || defined(__i386__)
    unsigned a, b, c, d;
    return __get_cpuid(0x80000001u, &a, &b, &c, &d) && (c & (1u << 8)) != 0;
#else
    return 0;
#endif
}

/* ask for a cache line to write it (a hint: nothing is stored); a read prefetch without PREFETCHW */
static inline void prefetch_for_write(const void *p, int prefetchw)
{
#if defined(__x86_64__) || defined(__i386__)
    if (prefetchw) {
        __asm__ volatile("prefetchw %0" : : "m"(*(const char *)p));
        return;
    }
#else
    (void)prefetchw;
#endif
    __builtin_prefetch(p, 1, 3);
}

struct log_writer {
    FILE *file;
    char *path;
    int size;                     /* slots of a row: the step's io vector; the columns are row[cols[k]], */
    int stride;                   /* k < ncols; doubles per ring row: size rounded up to a cache line */
    int ncols;
    int32_t *cols;
    int64_t decimation;
    int prefetchw;                /* the processor has PREFETCHW (cpu_has_prefetchw) */
    double *ring;                 /* LOG_RING_ROWS x stride */
    int io_error;
    pthread_t thread;
    char *line;                   /* the writer's line buffer: ncols numbers of at most 32 characters */
    pthread_mutex_t wake_lock;    /* the writer waits on wake between batches; close and a full */
    pthread_cond_t wake;          /* ring wake it early (never the step's ordinary path) */
    clockid_t wake_clock;         /* the clock of wake's deadlines */
    int wake_ready;
    int stopped;                  /* the writer has been stopped and joined (log_stop) */
    /* the step's side and the writer's side on their own cache lines */
    _Alignas(64) _Atomic uint64_t head;  /* rows written by the step, published to the writer */
    uint64_t written;                    /* the step's copy of head */
    uint64_t tail_seen;                  /* the step's last look at tail */
    _Alignas(64) _Atomic uint64_t tail;  /* rows formatted by the writer */
    _Atomic int stop;
};

static void sleep_ns(long ns)
{
    struct timespec ts = {0, ns};
    nanosleep(&ts, NULL);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* x with 9 significant digits, shortest of fixed or exponent form like printf's
   "%.9g" (the last digit may differ by one unit from correct rounding: a log is
   read back as float32-level data) */
static char *put_number(char *p, double x)
{
    static const double pow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13,
                                   1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    if (x != x) {
        memcpy(p, "nan", 3);
        return p + 3;
    }
    if (x < 0) {
        *p++ = '-';
        x = -x;
    }
    if (isinf(x)) {
        memcpy(p, "inf", 3);
        return p + 3;
    }
    if (x == 0) {
        *p++ = '0';
        return p;
    }
    int e = (int)floor(log10(x));
    double m = x;
    for (int k = 8 - e; k > 0; k -= 22) /* m = x 10^(8 - e) in [1e8, 1e9) */
        m *= pow10[k > 22 ? 22 : k];
    for (int k = e - 8; k > 0; k -= 22)
        m /= pow10[k > 22 ? 22 : k];
    uint64_t d = (uint64_t)(m + 0.5);
    if (d >= 1000000000u) {
        d = (d + 5) / 10;
        e++;
    } else if (d < 100000000u) {
        d = d * 10;
        e--;
    }
    if (d >= 1000000000u) { /* rounding carried again */
        d /= 10;
        e++;
    }
    char digits[10];
    for (int k = 8; k >= 0; k--) {
        digits[k] = (char)('0' + d % 10);
        d /= 10;
    }
    int nd = 9;
    while (nd > 1 && digits[nd - 1] == '0')
        nd--;
    if (e >= -5 && e < 9) {
        if (e >= 0) {
            for (int k = 0; k <= e; k++)
                *p++ = k < nd ? digits[k] : '0';
            if (nd > e + 1) {
                *p++ = '.';
                for (int k = e + 1; k < nd; k++)
                    *p++ = digits[k];
            }
        } else {
            *p++ = '0';
            *p++ = '.';
            for (int k = 0; k < -e - 1; k++)
                *p++ = '0';
            for (int k = 0; k < nd; k++)
                *p++ = digits[k];
        }
        return p;
    }
    *p++ = digits[0];
    if (nd > 1) {
        *p++ = '.';
        for (int k = 1; k < nd; k++)
            *p++ = digits[k];
    }
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    int ae = e < 0 ? -e : e;
    if (ae >= 100)
        *p++ = (char)('0' + ae / 100);
    *p++ = (char)('0' + (ae / 10) % 10);
    *p++ = (char)('0' + ae % 10);
    return p;
}

/* the writer's wait between batches: until ns have passed or it is woken (by close, or by
   the step when it finds the ring full); no wait once stop is set or the ring is half full */
static void log_writer_wait(struct log_writer *w, uint64_t tail, long ns)
{
    struct timespec until;
    clock_gettime(w->wake_clock, &until);
    until.tv_sec += ns / 1000000000L;
    until.tv_nsec += ns % 1000000000L;
    if (until.tv_nsec >= 1000000000L) {
        until.tv_sec++;
        until.tv_nsec -= 1000000000L;
    }
    pthread_mutex_lock(&w->wake_lock);
    if (!atomic_load_explicit(&w->stop, memory_order_acquire)
        && atomic_load_explicit(&w->head, memory_order_acquire) - tail < LOG_RING_ROWS / 2)
        pthread_cond_timedwait(&w->wake, &w->wake_lock, &until);
    pthread_mutex_unlock(&w->wake_lock);
}

static void log_writer_wake(struct log_writer *w)
{
    pthread_mutex_lock(&w->wake_lock);
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->wake_lock);
}

/* The writer formats rows in batches and then waits, for longer when the
 * batches are small: at a solver's pace of a few thousand rows per second it
 * wakes a few tens of times per second, not a thousand. (This wait and the
 * inline row copy together cut a logged call by about 11 ns against a wake-up
 * every millisecond and a memcpy, bench/bench_log_variants.py --before; each
 * alone, and a fixed 50 ms wait, are within the machine's spread: BENCHMARKS.md.) */
static void *log_writer_main(void *arg)
{
    struct log_writer *w = arg;
    char *line = w->line;
    double last_flush = now_s();
    long wait_ns = LOG_WAIT_MIN_NS;
    uint64_t tail = atomic_load_explicit(&w->tail, memory_order_relaxed);
    for (;;) {
        int stopping = atomic_load_explicit(&w->stop, memory_order_acquire); /* before head: no row is left */
        uint64_t head = atomic_load_explicit(&w->head, memory_order_acquire);
        uint64_t batch = head - tail;
        for (; tail != head; tail++) {
            const double *row = w->ring + (size_t)(tail % LOG_RING_ROWS) * (size_t)w->stride;
            char *p = line;
            for (int k = 0; k < w->ncols; k++) {
                p = put_number(p, row[w->cols[k]]);
                *p++ = k + 1 < w->ncols ? '\t' : '\n';
            }
            size_t n = (size_t)(p - line);
            if (fwrite(line, 1, n, w->file) != n)
                w->io_error = errno != 0 ? errno : EIO;
            atomic_store_explicit(&w->tail, tail + 1, memory_order_release);
        }
        if (stopping)
            break;
        if (now_s() - last_flush > 1.0) {
            fflush(w->file);
            last_flush = now_s();
        }
        if (batch >= LOG_RING_ROWS / 8)
            wait_ns = wait_ns / 2 > LOG_WAIT_MIN_NS ? wait_ns / 2 : LOG_WAIT_MIN_NS;
        else if (batch < LOG_RING_ROWS / 32)
            wait_ns = wait_ns * 2 < LOG_WAIT_MAX_NS ? wait_ns * 2 : LOG_WAIT_MAX_NS;
        log_writer_wait(w, tail, wait_ns);
    }
    if (fclose(w->file) != 0 && w->io_error == 0)
        w->io_error = errno != 0 ? errno : EIO;
    w->file = NULL;
    return NULL;
}

static void log_free(struct log_writer *w)
{
    if (w == NULL)
        return;
    if (w->file != NULL)
        fclose(w->file);
    if (w->wake_ready) {
        pthread_cond_destroy(&w->wake);
        pthread_mutex_destroy(&w->wake_lock);
    }
    free(w->path);
    free(w->cols);
    free(w->line);
    free(w->ring);
    free(w);
}

/* open the log and start its writer; NULL and a message on failure */
static struct log_writer *log_open(const struct discon_py_turbine *info, int append, char *err, size_t err_size)
{
    struct log_writer *w = aligned_alloc(64, (sizeof *w + 63) / 64 * 64);
    if (w == NULL) {
        snprintf(err, err_size, "out of memory for the log");
        return NULL;
    }
    memset(w, 0, sizeof *w);
    w->size = info->io_size;
    w->ncols = info->log_columns_count;
    w->decimation = info->log_decimation;
    w->prefetchw = cpu_has_prefetchw();
    /* each row on its own cache lines: the step writes one while the writer reads the one before */
    w->stride = (w->size + 7) / 8 * 8;
    if (w->size < 1 || w->ncols < 1) {
        snprintf(err, err_size, "log rows of %d slots and %d columns", w->size, w->ncols);
        log_free(w);
        return NULL;
    }
    w->path = strdup(info->log_path);
    w->cols = malloc(sizeof(int32_t) * (size_t)w->ncols);
    w->line = malloc((size_t)w->ncols * 32 + 2);
    size_t ring_bytes = sizeof(double) * (size_t)LOG_RING_ROWS * (size_t)w->stride;
    w->ring = aligned_alloc(64, ring_bytes);
    if (w->ring != NULL)
        memset(w->ring, 0, ring_bytes); /* fault the pages in now, not on the time step */
    if (w->path == NULL || w->cols == NULL || w->line == NULL || w->ring == NULL) {
        snprintf(err, err_size, "out of memory for the log");
        log_free(w);
        return NULL;
    }
    for (int k = 0; k < w->ncols; k++) {
        int32_t col = info->log_columns[k];
        if (col < 0 || col >= w->size) {
            snprintf(err, err_size, "log column %d refers to slot %d outside the row (%d slots)", k, (int)col,
                     w->size);
            log_free(w);
            return NULL;
        }
        w->cols[k] = col;
    }
    struct stat st;
    int header = !(append && stat(w->path, &st) == 0 && st.st_size > 0);
    w->file = fopen(w->path, append ? "a" : "w");
    if (w->file == NULL) {
        snprintf(err, err_size, "%s: cannot open the log for writing: %s", w->path, strerror(errno));
        log_free(w);
        return NULL;
    }
    setvbuf(w->file, NULL, _IOFBF, 1 << 16);
    if (header && fputs(info->log_header, w->file) == EOF) {
        snprintf(err, err_size, "%s: cannot write the log header: %s", w->path, strerror(errno));
        log_free(w);
        return NULL;
    }
    pthread_condattr_t cattr;
    pthread_condattr_init(&cattr);
    /* deadlines on the monotonic clock, or on the realtime clock where it cannot be set */
    w->wake_clock = pthread_condattr_setclock(&cattr, CLOCK_MONOTONIC) == 0 ? CLOCK_MONOTONIC : CLOCK_REALTIME;
    int rc_cond = pthread_cond_init(&w->wake, &cattr);
    pthread_condattr_destroy(&cattr);
    int rc_mutex = rc_cond == 0 ? pthread_mutex_init(&w->wake_lock, NULL) : 0;
    if (rc_cond != 0 || rc_mutex != 0) {
        if (rc_cond == 0)
            pthread_cond_destroy(&w->wake);
        snprintf(err, err_size, "cannot set up the log writer's wake-up: %s", strerror(rc_cond ? rc_cond : rc_mutex));
        log_free(w);
        return NULL;
    }
    w->wake_ready = 1;
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_SETMASK, &all, &old); /* the writer inherits a mask that blocks every signal */
    int rc = pthread_create(&w->thread, &attr, log_writer_main, w);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    pthread_attr_destroy(&attr);
    if (rc != 0) {
        snprintf(err, err_size, "cannot start the log writer thread: %s", strerror(rc));
        log_free(w);
        return NULL;
    }
    return w;
}

/* stop the writer after it has written every row published so far and closed the file;
   the ring stays allocated (a step still running writes into it, and nothing reads it) */
static void log_stop(struct log_writer *w)
{
    if (w->stopped)
        return;
    pthread_mutex_lock(&w->wake_lock);
    atomic_store_explicit(&w->stop, 1, memory_order_release);
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->wake_lock);
    pthread_join(w->thread, NULL);
    w->stopped = 1;
}

/* stop the writer and free the log; 0 or the errno of a write failure */
static int log_close(struct log_writer *w)
{
    if (w == NULL)
        return 0;
    log_stop(w);
    int e = w->io_error;
    log_free(w);
    return e;
}

/* hot path: the ring row a logged call's step writes its io vector into (the step
 * writes the log row itself; nothing is copied); waits only if the writer is
 * LOG_RING_ROWS rows behind.  NULL once the writers were stopped at process
 * exit with the ring full: the call then steps in the state's own io slots. */
static inline double *log_reserve(struct log_writer *w)
{
    uint64_t n = w->written;
    if (n - w->tail_seen >= LOG_RING_ROWS) {
        w->tail_seen = atomic_load_explicit(&w->tail, memory_order_acquire);
        if (n - w->tail_seen >= LOG_RING_ROWS)
            log_writer_wake(w); /* the ring is full: the writer is waiting, or about to see it full */
        while (n - w->tail_seen >= LOG_RING_ROWS) {
            if (atomic_load_explicit(&w->stop, memory_order_acquire))
                return NULL; /* stopped at process exit: no writer will free a slot, nothing reads the row */
            sleep_ns(20000);
            w->tail_seen = atomic_load_explicit(&w->tail, memory_order_acquire);
        }
    }
    return w->ring + (size_t)(n % LOG_RING_ROWS) * (size_t)w->stride;
}

/* hot path: hand the reserved row, now written by the step, to the writer, and
 * ask for the next row's cache lines (last written LOG_RING_ROWS rows ago, so
 * far out of this core's caches) while the host works until the next call
 * (bench/bench_log_variants.py: prefetchw_next) */
static inline void log_publish(struct log_writer *w)
{
    uint64_t n = ++w->written;
    atomic_store_explicit(&w->head, n, memory_order_release);
    const char *next = (const char *)(w->ring + (size_t)(n % LOG_RING_ROWS) * (size_t)w->stride);
    for (int k = 0; k < w->stride * (int)sizeof(double); k += 64)
        prefetch_for_write(next + k, w->prefetchw);
}

/* Flush every log at process exit or library unload (hosts that stop without
 * the final call). The logs are stopped, not freed: another host thread may
 * still be stepping a turbine while the process exits, and its rows then go
 * to a ring that is still there (a host that unloads the library without the
 * final call leaves the rings allocated, as it leaves the turbines). Under
 * g_lock, as the final call's close. */
static void close_logs_at_exit(void)
{
    pthread_mutex_lock(&g_lock);
    int n = atomic_load_explicit(&g_count, memory_order_acquire);
    for (int i = 0; i < n; i++) {
        struct turbine *t = atomic_load_explicit(&g_turbines[i], memory_order_acquire);
        if (atomic_load_explicit(&t->status, memory_order_acquire) == T_ACTIVE && t->log != NULL)
            log_stop(t->log);
    }
    pthread_mutex_unlock(&g_lock);
}

/* ------------------------------------------------------------------ registry */

static struct turbine *find_outname(const char *outname, size_t len)
{
    int n = atomic_load_explicit(&g_count, memory_order_acquire);
    for (int i = 0; i < n; i++) {
        struct turbine *t = atomic_load_explicit(&g_turbines[i], memory_order_acquire);
        if (t->outname_len == len && memcmp(t->outname, outname, len) == 0)
            return t;
    }
    return NULL;
}

static struct turbine *find_root(const char *root, size_t len)
{
    int n = atomic_load_explicit(&g_count, memory_order_acquire);
    for (int i = 0; i < n; i++) {
        struct turbine *t = atomic_load_explicit(&g_turbines[i], memory_order_acquire);
        if (t->root_len == len && memcmp(t->root, root, len) == 0)
            return t;
    }
    return NULL;
}

/* length of the root of an avcOUTNAME: without the extension after the last '/' */
static size_t root_length(const char *outname, size_t len)
{
    for (size_t i = len; i > 0; i--) {
        char ch = outname[i - 1];
        if (ch == '/' || ch == '\\')
            return len;
        if (ch == '.')
            return i - 1 > 0 && outname[i - 2] != '/' && outname[i - 2] != '\\' ? i - 1 : len;
    }
    return len;
}

/* under g_lock: the turbine of this root, created (T_EMPTY) if new; NULL if the registry is full */
static struct turbine *get_or_create(const char *outname, size_t len)
{
    size_t rlen = root_length(outname, len);
    struct turbine *t = find_root(outname, rlen);
    if (t != NULL)
        return t;
    int n = atomic_load_explicit(&g_count, memory_order_relaxed);
    if (n >= MAX_TURBINES)
        return NULL;
    t = calloc(1, sizeof *t);
    if (t == NULL)
        return NULL;
    t->outname = malloc(len + 1);
    t->root = malloc(rlen + 1);
    if (t->outname == NULL || t->root == NULL) {
        free(t->outname);
        free(t->root);
        free(t);
        return NULL;
    }
    memcpy(t->outname, outname, len);
    t->outname[len] = '\0';
    t->outname_len = len;
    memcpy(t->root, outname, rlen);
    t->root[rlen] = '\0';
    t->root_len = rlen;
    atomic_store_explicit(&g_turbines[n], t, memory_order_release);
    atomic_store_explicit(&g_count, n + 1, memory_order_release);
    return t;
}

/* ------------------------------------------------------------------ fault messages */

static const char *fault_text(int code)
{
    for (size_t i = 0; i < DISCON_PY_N_FAULTS; i++)
        if (DISCON_PY_FAULTS[i].code == code)
            return DISCON_PY_FAULTS[i].text;
    return "unknown fault code";
}

/* aviFAIL and avcMSG for a fault code returned by the compiled step */
static void report_fault(struct call *c, struct turbine *t, int code)
{
    const double *state = t->info.state;
    const double *io = t->last_io; /* this call's inputs and outputs */
    double time_s = io[DISCON_PY_INPUT_TIME];
    if (code == DISCON_PY_FAULT_RECORD_UNAVAILABLE) {
        double rec = state[t->info.state_fault_detail];
        const char *name = "";
        for (int k = 0; k < DISCON_PY_N_INPUTS; k++)
            if ((double)DISCON_PY_INPUTS[k].record == rec)
                name = DISCON_PY_INPUTS[k].name;
        fail(c, "t = %.9g s: record %.0f%s%s%s: %s (record 129 = %.0f)", time_s, rec, name[0] ? " (" : "", name,
             name[0] ? ")" : "", fault_text(code), (double)c->avrSWAP[REC_ARRAY_SIZE - 1]);
        return;
    }
    int which = (int)io[t->info.io_outputs + t->info.output_fault_input];
    if (code < 0 && which >= 0 && which < DISCON_PY_N_INPUTS) {
        const struct discon_py_input_text *in = &DISCON_PY_INPUTS[which];
        fail(c, "t = %.9g s: record %d (%s, %s) = %.9g: %s", time_s, in->record, in->name, in->unit,
             io[which], fault_text(code));
        return;
    }
    if (code < 0) {
        fail(c, "t = %.9g s: %s (fault %d)", time_s, fault_text(code), code);
        return;
    }
    warn(c, "t = %.9g s: %s (warning %d)", time_s, fault_text(code), code);
}

/* one step of an initialised turbine (hot path) */
static inline void step_turbine(struct call *c, struct turbine *t, int32_t n_records)
{
    double *io = t->io;
    struct log_writer *log = NULL;
    if (t->log != NULL && --t->log_countdown <= 0) {
        t->log_countdown = t->log->decimation;
        double *row = log_reserve(t->log);
        if (row != NULL) {
            io = row;
            log = t->log;
        }
    }
    int32_t r = t->step(c->avrSWAP, n_records, t->info.params, t->info.state, io, t->last_io);
    if (log != NULL)
        log_publish(log);
    t->last_io = io;
    t->calls++;
    if (r == 0) {
#if DISCON_PY_HAS_COMPILED_STEP
        if (t->step == discon_py_compiled_step) {
            fail(c, "the linked compiled step took Numba's exception path (%ld time(s)); commands not updated",
                 discon_py_rt_reached());
            return;
        }
#endif
        fail(c, "the compiled step raised a Python exception (Numba printed it on stderr); commands not updated");
        return;
    }
    int code = r - t->info.step_completed;
    if (code == 0) {
        t->last_code = 0;
        ok(c);
        return;
    }
    if (code > 0 && code == t->last_code) {
        ok(c); /* a warning is reported once, when it appears */
        return;
    }
    t->last_code = code;
    report_fault(c, t, code);
}

/* ------------------------------------------------------------------ open / close (under g_lock) */

static void release_turbine(struct turbine *t, char *err, size_t err_size)
{
    int e = log_close(t->log);
    t->log = NULL;
    if (e != 0 && err != NULL)
        snprintf(err, err_size, "writing the log failed: %s", strerror(e));
    if (g_python_mode != PY_NONE && !atomic_load(&g_startup_failed))
        discon_py_close(t->root);
    free(t->parameter_file);
    t->parameter_file = NULL;
    memset(&t->info, 0, sizeof t->info);
    t->step = NULL;
    t->io = t->last_io = NULL; /* last_io may point into the ring freed above */
}

/* initialise a turbine from a parameter file; 0 or -1 with t->failure set */
static int open_turbine(struct turbine *t, const char *parameter_file, const float *owner, int append_log)
{
    static int at_exit_registered;
    t->failure[0] = '\0';
    struct discon_py_turbine info;
    memset(&info, 0, sizeof info);
    info.compiled_step_sources = DISCON_PY_COMPILED_STEP_SOURCES;
    char message[sizeof t->failure];
    message[0] = '\0';
    int rc = discon_py_open(parameter_file, t->root, &info, message, (int)sizeof message);
    if (rc == 0) {
        startup_error("the embedded Python could not set up discon_py's cffi module (%s from %s; the "
                      "reason is printed on stderr)", g_python_program[0] ? g_python_program : "the host's Python",
                      g_python_source[0] ? g_python_source : "the host process");
        snprintf(t->failure, sizeof t->failure, "%s", g_startup_error);
        return -1;
    }
    if (rc == -2) {
        startup_error("%s", message);
        snprintf(t->failure, sizeof t->failure, "%s", message);
        return -1;
    }
    if (rc != 1) {
        snprintf(t->failure, sizeof t->failure, "%s", message[0] ? message : "initialisation failed");
        return -1;
    }
    if (strcmp(info.tables_hash, DISCON_PY_TABLES_HASH) != 0) {
        startup_error("the library was built from another version of discon_py's fault and signal tables "
                      "(%.12s, the package has %.12s): rebuild it with `discon-py build`",
                      DISCON_PY_TABLES_HASH, info.tables_hash);
        snprintf(t->failure, sizeof t->failure, "%s", g_startup_error);
        discon_py_close(t->root);
        return -1;
    }
    if (info.io_first < 0 || info.io_size < 1 || info.io_first > info.n_state - info.io_size
        || info.io_outputs < 0 || info.io_outputs >= info.io_size) {
        snprintf(t->failure, sizeof t->failure, "the io vector (state slots %d + %d, outputs from %d) does not fit "
                 "the state (%d slots)", (int)info.io_first, (int)info.io_size, (int)info.io_outputs,
                 (int)info.n_state);
        discon_py_close(t->root);
        return -1;
    }
    t->info = info;
    t->io = info.state + info.io_first;
    t->last_io = t->io;
#if DISCON_PY_HAS_COMPILED_STEP
    t->step = info.use_compiled_step ? discon_py_compiled_step : (discon_step_fn)info.step;
#else
    t->step = (discon_step_fn)info.step;
#endif
    if (t->step == NULL) {
        snprintf(t->failure, sizeof t->failure, "the package chose the linked compiled step, but this library "
                 "was built without one: rebuild it with `discon-py build`");
        discon_py_close(t->root);
        return -1;
    }
    t->parameter_file = strdup(info.parameter_file);
    if (t->parameter_file == NULL) {
        snprintf(t->failure, sizeof t->failure, "out of memory");
        release_turbine(t, NULL, 0);
        return -1;
    }
    t->owner = owner;
    t->calls = 0;
    t->log_countdown = 1;
    t->last_code = 0;
    t->log = NULL;
    if (info.log_decimation > 0) {
        char err[512];
        t->log = log_open(&info, append_log, err, sizeof err);
        if (t->log == NULL) {
            snprintf(t->failure, sizeof t->failure, "%s", err);
            release_turbine(t, NULL, 0);
            return -1;
        }
        if (!at_exit_registered) {
            atexit(close_logs_at_exit);
            at_exit_registered = 1;
        }
    }
    return 0;
}

/* ------------------------------------------------------------------ checkpoints */

static const char CHECKPOINT_MAGIC[8] = {'D', 'P', 'Y', 'C', 'H', 'K', 'P', '1'};

struct checkpoint_head {
    char magic[8];
    uint32_t n_params;
    uint32_t n_state;
    uint32_t layout_hash_len;
    uint32_t parameter_file_len;
    int64_t calls;
    int32_t last_code;
    int32_t reserved;
};

static uint64_t fnv1a(const void *data, size_t n, uint64_t h)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcmp(s + n - m, suffix) == 0;
}

/* OpenFAST passes "<CheckpointRoot>.dll.chkp" in accINFILE for -8/-9: use it;
   other hosts pass the parameter file, and the checkpoint is <root>.discon_py.chkp */
static char *checkpoint_path(const struct turbine *t, const char *infile)
{
    if (ends_with(infile, ".chkp"))
        return strdup(infile);
    size_t n = t->root_len + sizeof ".discon_py.chkp";
    char *p = malloc(n);
    if (p != NULL)
        snprintf(p, n, "%s.discon_py.chkp", t->root);
    return p;
}

static int write_checkpoint(struct turbine *t, const char *path, char *err, size_t err_size)
{
    /* the last call's io vector (the held commands of a restart's first bad call) goes into the state */
    if (t->last_io != t->io)
        memcpy(t->io, t->last_io, sizeof(double) * (size_t)t->info.io_size);
    struct checkpoint_head h;
    memset(&h, 0, sizeof h);
    memcpy(h.magic, CHECKPOINT_MAGIC, sizeof h.magic);
    h.n_params = (uint32_t)t->info.n_params;
    h.n_state = (uint32_t)t->info.n_state;
    h.layout_hash_len = (uint32_t)strlen(t->info.layout_hash);
    h.parameter_file_len = (uint32_t)strlen(t->parameter_file);
    h.calls = t->calls;
    h.last_code = t->last_code;
    size_t tmp_len = strlen(path) + 16;
    char *tmp = malloc(tmp_len);
    if (tmp == NULL) {
        snprintf(err, err_size, "%s: out of memory", path);
        return -1;
    }
    snprintf(tmp, tmp_len, "%s.tmp", path);
    FILE *f = fopen(tmp, "wb");
    if (f == NULL) {
        snprintf(err, err_size, "%s: cannot write the checkpoint: %s", tmp, strerror(errno));
        free(tmp);
        return -1;
    }
    uint64_t sum = 14695981039346656037ull;
    const void *parts[] = {&h, t->info.layout_hash, t->parameter_file, t->info.params, t->info.state};
    size_t sizes[] = {sizeof h, h.layout_hash_len, h.parameter_file_len, sizeof(double) * h.n_params,
                      sizeof(double) * h.n_state};
    int bad = 0;
    for (size_t i = 0; i < 5; i++) {
        bad |= fwrite(parts[i], 1, sizes[i], f) != sizes[i];
        sum = fnv1a(parts[i], sizes[i], sum);
    }
    bad |= fwrite(&sum, 1, sizeof sum, f) != sizeof sum;
    bad |= fclose(f) != 0;
    if (bad || rename(tmp, path) != 0) {
        snprintf(err, err_size, "%s: cannot write the checkpoint: %s", path, strerror(errno));
        remove(tmp);
        free(tmp);
        return -1;
    }
    free(tmp);
    return 0;
}

struct checkpoint {
    struct checkpoint_head head;
    char *layout_hash;
    char *parameter_file;
    double *params;
    double *state;
    char *buffer;
};

static int read_checkpoint(const char *path, struct checkpoint *ck, char *err, size_t err_size)
{
    memset(ck, 0, sizeof *ck);
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        snprintf(err, err_size, "%s: cannot read the checkpoint: %s", path, strerror(errno));
        return -1;
    }
    long size = -1;
    if (fseek(f, 0, SEEK_END) == 0)
        size = ftell(f);
    rewind(f);
    if (size < (long)(sizeof(struct checkpoint_head) + sizeof(uint64_t)) || size > (64L << 20)) {
        fclose(f);
        snprintf(err, err_size, "%s: not a discon_py checkpoint (%ld bytes)", path, size);
        return -1;
    }
    ck->buffer = malloc((size_t)size);
    if (ck->buffer == NULL || fread(ck->buffer, 1, (size_t)size, f) != (size_t)size) {
        fclose(f);
        free(ck->buffer);
        ck->buffer = NULL;
        snprintf(err, err_size, "%s: cannot read the checkpoint", path);
        return -1;
    }
    fclose(f);
    memcpy(&ck->head, ck->buffer, sizeof ck->head);
    const struct checkpoint_head *h = &ck->head;
    uint64_t need = sizeof *h + (uint64_t)h->layout_hash_len + h->parameter_file_len
                    + sizeof(double) * ((uint64_t)h->n_params + h->n_state) + sizeof(uint64_t);
    uint64_t stored;
    if (memcmp(h->magic, CHECKPOINT_MAGIC, sizeof h->magic) != 0 || need != (uint64_t)size) {
        snprintf(err, err_size, "%s: not a discon_py checkpoint (bad header or size)", path);
        goto bad;
    }
    memcpy(&stored, ck->buffer + size - sizeof stored, sizeof stored);
    if (fnv1a(ck->buffer, (size_t)size - sizeof stored, 14695981039346656037ull) != stored) {
        snprintf(err, err_size, "%s: the checkpoint is corrupt (checksum mismatch)", path);
        goto bad;
    }
    char *p = ck->buffer + sizeof *h;
    ck->layout_hash = strndup(p, h->layout_hash_len);
    p += h->layout_hash_len;
    ck->parameter_file = strndup(p, h->parameter_file_len);
    p += h->parameter_file_len;
    ck->params = malloc(sizeof(double) * (h->n_params ? h->n_params : 1));
    ck->state = malloc(sizeof(double) * (h->n_state ? h->n_state : 1));
    if (ck->layout_hash == NULL || ck->parameter_file == NULL || ck->params == NULL || ck->state == NULL) {
        snprintf(err, err_size, "%s: out of memory", path);
        goto bad;
    }
    memcpy(ck->params, p, sizeof(double) * h->n_params);
    p += sizeof(double) * h->n_params;
    memcpy(ck->state, p, sizeof(double) * h->n_state);
    return 0;
bad:
    free(ck->buffer);
    free(ck->layout_hash);
    free(ck->parameter_file);
    free(ck->params);
    free(ck->state);
    memset(ck, 0, sizeof *ck);
    return -1;
}

static void free_checkpoint(struct checkpoint *ck)
{
    free(ck->buffer);
    free(ck->layout_hash);
    free(ck->parameter_file);
    free(ck->params);
    free(ck->state);
}

/* ------------------------------------------------------------------ the slow path */

/* copy a host string of at most `size` bytes (record 50 or 51) */
static char *host_string(const char *s, float size_record)
{
    size_t n = strnlen(s, (size_t)size_record);
    char *copy = malloc(n + 1);
    if (copy != NULL) {
        memcpy(copy, s, n);
        copy[n] = '\0';
    }
    return copy;
}

static void slow_path(struct call *c, int istatus, int32_t n_records, const char *accINFILE,
                      const char *outname, size_t outname_len)
{
    float *avrSWAP = c->avrSWAP;
    char *infile = NULL;
    if (istatus == STATUS_INIT || istatus == STATUS_CHECKPOINT || istatus == STATUS_RESTART) {
        if (!is_count(REC(REC_INFILE_SIZE), 1, MAX_STRING)) {
            fail(c, "record 50 (length of accINFILE) = %.9g: expected an integer in [1, %d]",
                 (double)REC(REC_INFILE_SIZE), MAX_STRING);
            return;
        }
        if (accINFILE == NULL) {
            fail(c, "accINFILE is a null pointer");
            return;
        }
        infile = host_string(accINFILE, REC(REC_INFILE_SIZE));
        if (infile == NULL) {
            fail(c, "out of memory");
            return;
        }
        if (infile[0] == '\0') {
            fail(c, "accINFILE (the controller's parameter file, ServoDyn's DLL_InFile) is empty");
            free(infile);
            return;
        }
    }

    pthread_mutex_lock(&g_lock);
    struct turbine *t = NULL;
    if (atomic_load_explicit(&g_startup_failed, memory_order_acquire)) { /* while this call waited for the lock */
        fail(c, "%s", g_startup_error);
        goto done;
    }
    if (istatus == STATUS_INIT || istatus == STATUS_RESTART)
        t = get_or_create(outname, outname_len);
    else
        t = find_root(outname, root_length(outname, outname_len));
    if (t != NULL)
        c->root = t->root;
    int status = t != NULL ? atomic_load_explicit(&t->status, memory_order_acquire) : T_EMPTY;

    if (t == NULL && (istatus == STATUS_INIT || istatus == STATUS_RESTART)) {
        fail(c, "cannot register turbine '%.*s': at most %d turbines per process", (int)outname_len, outname,
             MAX_TURBINES);
        goto done;
    }
    if (status == T_ACTIVE && t->owner != avrSWAP) { /* also a restart: the owner may still be stepping */
        fail(c, "turbine '%s' is already running with another avrSWAP array: two turbines share this "
             "avcOUTNAME root; give each turbine its own output file root", t->root);
        goto done;
    }

    switch (istatus) {
    case STATUS_STEP:
        if (status == T_FAILED)
            fail(c, "%s", t->failure);
        else if (status == T_ACTIVE) /* same turbine, avcOUTNAME with another extension */
            step_turbine(c, t, n_records);
        else
            fail(c, "record 1 (iStatus) = 1 before the turbine '%.*s' was initialised (iStatus = 0)",
                 (int)root_length(outname, outname_len), outname);
        break;

    case STATUS_INIT:
        if (status == T_ACTIVE) { /* the same host re-initialises its turbine */
            atomic_store_explicit(&t->status, T_CLOSED, memory_order_release);
            release_turbine(t, NULL, 0);
        }
        if (open_turbine(t, infile, avrSWAP, 0) != 0) {
            atomic_store_explicit(&t->status, T_FAILED, memory_order_release);
            fail(c, "%s", t->failure);
            break;
        }
        atomic_store_explicit(&t->status, T_ACTIVE, memory_order_release);
        step_turbine(c, t, n_records);
        break;

    case STATUS_CLOSE:
        if (status == T_ACTIVE) {
            char err[512] = "";
            atomic_store_explicit(&t->status, T_CLOSED, memory_order_release);
            release_turbine(t, err, sizeof err);
            if (err[0])
                fail(c, "%s", err);
            else
                ok(c);
        } else if (status == T_FAILED) {
            atomic_store_explicit(&t->status, T_CLOSED, memory_order_release);
            fail(c, "%s", t->failure);
        } else {
            fail(c, "record 1 (iStatus) = -1 for turbine '%.*s', which is not running",
                 (int)root_length(outname, outname_len), outname);
        }
        break;

    case STATUS_CHECKPOINT: {
        if (status != T_ACTIVE) {
            fail(c, "%s", status == T_FAILED ? t->failure : "record 1 (iStatus) = -8 (checkpoint) for a turbine "
                 "that is not running");
            break;
        }
        char err[1024];
        char *path = checkpoint_path(t, infile);
        if (path == NULL)
            fail(c, "out of memory");
        else if (write_checkpoint(t, path, err, sizeof err) != 0)
            fail(c, "%s", err);
        else
            ok(c);
        free(path);
        break;
    }

    case STATUS_RESTART: {
        char err[1024];
        char *path = checkpoint_path(t, infile);
        struct checkpoint ck;
        if (path == NULL) {
            fail(c, "out of memory");
            break;
        }
        if (read_checkpoint(path, &ck, err, sizeof err) != 0) {
            fail(c, "%s", err);
            free(path);
            break;
        }
        /* the parameter file: accINFILE, unless it names the checkpoint (OpenFAST) */
        const char *parameter_file = ends_with(infile, ".chkp") ? ck.parameter_file : infile;
        if (status != T_ACTIVE) {
            if (open_turbine(t, parameter_file, avrSWAP, 1) != 0) {
                atomic_store_explicit(&t->status, T_FAILED, memory_order_release);
                fail(c, "restart from %s: %s", path, t->failure);
                free_checkpoint(&ck);
                free(path);
                break;
            }
            atomic_store_explicit(&t->status, T_ACTIVE, memory_order_release);
        }
        if (strcmp(ck.layout_hash, t->info.layout_hash) != 0 || ck.head.n_params != (uint32_t)t->info.n_params
            || ck.head.n_state != (uint32_t)t->info.n_state) {
            snprintf(t->failure, sizeof t->failure, "%s: the checkpoint was written by a discon_py with another "
                     "state or parameter layout (%s, this one has %s)", path, ck.layout_hash, t->info.layout_hash);
            fail(c, "%s", t->failure);
            if (status != T_ACTIVE) { /* opened by this call: failed, not running from a cold state */
                atomic_store_explicit(&t->status, T_CLOSED, memory_order_release);
                release_turbine(t, NULL, 0);
                atomic_store_explicit(&t->status, T_FAILED, memory_order_release);
            }
        } else {
            int same = memcmp(ck.params, t->info.params, sizeof(double) * ck.head.n_params) == 0;
            memcpy(t->info.params, ck.params, sizeof(double) * ck.head.n_params);
            memcpy(t->info.state, ck.state, sizeof(double) * ck.head.n_state);
            t->last_io = t->io;
            t->calls = ck.head.calls;
            if (t->log != NULL) /* keep the decimation phase: a row on every call with calls % n == 0 */
                t->log_countdown = (t->log->decimation - t->calls % t->log->decimation) % t->log->decimation + 1;
            t->last_code = ck.head.last_code;
            t->owner = avrSWAP;
            if (same)
                ok(c);
            else
                warn(c, "restart from %s: the parameters in the checkpoint differ from %s; the checkpoint's "
                     "are used", path, parameter_file);
        }
        free_checkpoint(&ck);
        free(path);
        break;
    }
    }
done:
    pthread_mutex_unlock(&g_lock);
    free(infile);
}

/* ------------------------------------------------------------------ DISCON */

__attribute__((visibility("default")))
void DISCON(float *avrSWAP, int *aviFAIL, const char *accINFILE, char *avcOUTNAME, char *avcMSG)
{
    if (avrSWAP == NULL || aviFAIL == NULL)
        return; /* nothing can be answered */
    struct call c = {avrSWAP, aviFAIL, avcMSG, 0, NULL};
    float msg_size = REC(REC_MSG_SIZE);
    if (is_count(msg_size, 1, MAX_STRING))
        c.msg_cap = (size_t)msg_size;

    if (atomic_load_explicit(&g_startup_failed, memory_order_acquire)) {
        fail(&c, "%s", g_startup_error);
        return;
    }
    if (c.msg_cap == 0) {
        fail(&c, "record 49 (size of avcMSG) = %.9g: expected an integer in [1, %d]", (double)msg_size,
             MAX_STRING);
        return;
    }
    float s = REC(REC_STATUS);
    int istatus;
    if (s == 1.0f)
        istatus = STATUS_STEP;
    else if (s == 0.0f)
        istatus = STATUS_INIT;
    else if (s == -1.0f)
        istatus = STATUS_CLOSE;
    else if (s == -8.0f)
        istatus = STATUS_CHECKPOINT;
    else if (s == -9.0f)
        istatus = STATUS_RESTART;
    else {
        fail(&c, "record 1 (iStatus) = %.9g: expected 0 (first call), 1 (step), -1 (final call), "
             "-8 (checkpoint) or -9 (restart)", (double)s);
        return;
    }
    float size = REC(REC_ARRAY_SIZE);
    if (!is_count(size, DISCON_PY_MIN_RECORDS, MAX_RECORDS)) {
        fail(&c, "record 129 (size of avrSWAP) = %.9g: expected an integer >= %d", (double)size,
             DISCON_PY_MIN_RECORDS);
        return;
    }
    int32_t n_records = (int32_t)size;
    float name_size = REC(REC_OUTNAME_SIZE);
    if (!is_count(name_size, 1, MAX_STRING)) {
        fail(&c, "record 51 (length of avcOUTNAME) = %.9g: expected an integer in [1, %d]", (double)name_size,
             MAX_STRING);
        return;
    }
    if (avcOUTNAME == NULL) {
        fail(&c, "avcOUTNAME is a null pointer");
        return;
    }
    size_t len = strnlen(avcOUTNAME, (size_t)name_size);
    if (len == 0) {
        fail(&c, "avcOUTNAME (the simulation's output root) is empty");
        return;
    }

    /* hot path: a step of a running turbine */
    if (istatus == STATUS_STEP) {
        struct turbine *t = find_outname(avcOUTNAME, len);
        if (t != NULL && atomic_load_explicit(&t->status, memory_order_acquire) == T_ACTIVE
            && t->owner == avrSWAP) {
            c.root = t->root;
            step_turbine(&c, t, n_records);
            return;
        }
    }
    slow_path(&c, istatus, n_records, accINFILE, avcOUTNAME, len);
}
