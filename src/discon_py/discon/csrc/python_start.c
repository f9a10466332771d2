/*
 * python_start.c -- starting the Python interpreter the library runs discon_py in.
 *
 * The library's ELF constructor starts the Python interpreter of the
 * environment discon_py is installed in (see find_python()), with no signal
 * handlers, and releases the GIL.  When the library is loaded into a process
 * that already runs Python (a pytest harness using ctypes or cffi) it attaches
 * to that interpreter instead.  A start-up failure is permanent: every later
 * call answers aviFAIL = -1 with g_startup_error.
 */
#include "discon_py_internal.h"

int g_python_mode;
char g_python_program[4096];
const char *g_python_source = "";
char g_startup_error[STARTUP_ERROR_SIZE]; /* non-empty: permanent failure */
_Atomic int g_startup_failed;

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
