/*
 * python_start.c -- starting the Python interpreter the library runs discon_py in.
 *
 * Python starts when a turbine first needs it: the first call (iStatus 0 or
 * -9) of a turbine whose accINFILE is a YAML parameter file or a ROSCO
 * DISCON.IN (a pack needs no Python, pack_reader.c).  start_python() then
 * starts the Python interpreter of the environment discon_py is installed in
 * (see find_python()), with no signal handlers, and releases the GIL.  When
 * the library is loaded into a process that already runs Python (a pytest
 * harness, a ctypes host) it attaches to that interpreter instead, if it is
 * the Python version the library was built for (the ELF constructor checks
 * it).  Two copies of the library in one process (FAST.Farm) may start Python
 * from two threads at once: the start holds an exclusive flock on libpython's
 * file, which every copy opens.  A start-up failure is permanent for the
 * turbines that need Python: every later call of such a turbine answers
 * aviFAIL = -1 with g_startup_error (a pack's turbine still runs).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include "discon_py_internal.h"

int g_python_mode;
char g_python_program[4096];
const char *g_python_source = "";
char g_startup_error[STARTUP_ERROR_SIZE]; /* non-empty: permanent failure */
_Atomic int g_startup_failed;
const int g_pack_cache_here = 1; /* a miss opens the turbine through Python, which writes the entry */

/* ------------------------------------------------------------------ Python start-up */

void startup_error(const char *fmt, ...)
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

/* loaded into a running Python of another version: why that Python cannot serve a parameter file */
static char g_python_mismatch[STARTUP_ERROR_SIZE];

static int same_version(const char *v)
{
    size_t n = strlen(PY_VERSION_SHORT);
    return strncmp(v, PY_VERSION_SHORT, n) == 0 && (v[n] == '.' || v[n] == ' ' || v[n] == '\0');
}

static int attach(void)
{
    const char *v = Py_GetVersion();
    if (!same_version(v)) {
        snprintf(g_python_mismatch, sizeof g_python_mismatch,
                 "loaded into a process running Python %.*s, but the library was built for Python %s: it cannot "
                 "read a YAML or DISCON.IN parameter file in this process (that needs discon_py, numpy and Numba "
                 "built for Python %s, and they are never loaded into another Python); deploy a pack instead "
                 "(`discon-py pack FILE -o FILE.dpk`, read by the library without Python), or run the host from "
                 "a Python %s environment with discon_py installed", (int)strcspn(v, " "), v, PY_VERSION_SHORT, PY_VERSION_SHORT,
                 PY_VERSION_SHORT);
        return -1;
    }
    g_python_mode = PY_ATTACHED;
    return 0;
}

__attribute__((constructor))
static void discon_py_library_loaded(void)
{
    if (Py_IsInitialized())
        attach(); /* loaded into a running Python: use it, if it is the version we were built for */
}

/* the exclusive flock every copy of the library takes to start Python (on libpython's file); -1 if none */
static int lock_python_start(void)
{
    Dl_info libpython;
    if (dladdr((void *)&Py_InitializeFromConfig, &libpython) == 0 || libpython.dli_fname == NULL)
        return -1;
    int fd = open(libpython.dli_fname, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return -1;
    while (flock(fd, LOCK_EX) != 0 && errno == EINTR)
        ;
    return fd;
}

static void unlock_python_start(int fd)
{
    if (fd >= 0) {
        flock(fd, LOCK_UN);
        close(fd);
    }
}

static void import_numpy_single_threaded(void);

static int start_interpreter(void)
{
    if (g_python_mode != PY_NONE)
        return 0;
    if (atomic_load_explicit(&g_startup_failed, memory_order_acquire))
        return -1;
    if (g_python_mismatch[0]) {
        startup_error("%s", g_python_mismatch);
        return -1;
    }
    int lock = lock_python_start();
    if (Py_IsInitialized()) { /* another copy of the library, or the host, started it since we were loaded */
        unlock_python_start(lock);
        if (attach() != 0) {
            startup_error("%s", g_python_mismatch);
            return -1;
        }
        return 0;
    }
    if (find_python() != 0) {
        unlock_python_start(lock);
        return -1;
    }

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
        unlock_python_start(lock);
        startup_error("Python did not start from %s (from %s): %s%s%s", g_python_program, g_python_source,
                      status.func != NULL ? status.func : "", status.func != NULL ? ": " : "",
                      status.err_msg != NULL ? status.err_msg : "unknown error");
        return -1;
    }
    g_python_mode = PY_EMBEDDED;
    import_numpy_single_threaded();
    PyEval_SaveThread(); /* release the GIL: the hot path never takes it */
    unlock_python_start(lock);
    return 0;
}

/* under the GIL, in the interpreter this library started: numpy, imported with OpenBLAS's thread pool at one
 * thread.  The first call's checks multiply a few 3x3 matrices; a pool of a thread per core with its buffers
 * cost the start-up ~50 ms (BENCHMARKS.md) and left idle threads in the host.  OPENBLAS_NUM_THREADS is set
 * only while numpy loads, and only when the host set neither it nor OMP_NUM_THREADS; a failed import is left to
 * discon_py's own, which reports it. */
static void import_numpy_single_threaded(void)
{
    int set = getenv("OPENBLAS_NUM_THREADS") == NULL && getenv("OMP_NUM_THREADS") == NULL
              && setenv("OPENBLAS_NUM_THREADS", "1", 0) == 0;
    PyObject *numpy = PyImport_ImportModule("numpy");
    if (numpy == NULL)
        PyErr_Clear();
    Py_XDECREF(numpy);
    if (set)
        unsetenv("OPENBLAS_NUM_THREADS");
}

int start_python(const char *parameter_file, char *err, size_t err_size)
{
    (void)parameter_file; /* any file that is not a pack: the interpreter reads it */
    if (start_interpreter() == 0)
        return 0;
    snprintf(err, err_size, "%s", g_startup_error);
    return -1;
}

/* before the first call into cffi's embedded module (under g_lock, Python running): a Python of
 * another environment may lack cffi's _cffi_backend, which cffi imports before discon_py's own start-up
 * code runs; then look, after that Python's own paths, where the environment that built the library
 * has it (DISCON_PY_SEARCH_PATHS, as the start-up code does for discon_py itself) */
void extend_python_path(void)
{
    static int done;
    if (done || g_python_mode == PY_NONE || DISCON_PY_SEARCH_PATHS[0] == '\0')
        return;
    done = 1;
    PyGILState_STATE gil = PyGILState_Ensure();
    PyObject *scope = PyDict_New(); /* its own namespace: another copy of the library may run this at once */
    if (scope != NULL && PyDict_SetItemString(scope, "__builtins__", PyEval_GetBuiltins()) == 0) {
        PyObject *r = PyRun_String("import importlib.util, sys\n"
                                   "if importlib.util.find_spec('_cffi_backend') is None:\n"
                                   "    sys.path.extend(p for p in " DISCON_PY_SEARCH_PATHS " if p not in sys.path)\n",
                                   Py_file_input, scope, scope);
        if (r == NULL)
            PyErr_Clear(); /* the import that follows reports what is missing */
        Py_XDECREF(r);
    }
    Py_XDECREF(scope);
    PyGILState_Release(gil);
}
