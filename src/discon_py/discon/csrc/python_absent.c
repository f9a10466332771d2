/*
 * python_absent.c -- the pack-only library's stand-ins for python_start.c and for the
 * functions cffi's embedding implements in Python.
 *
 * libdiscon_py_pack.so (discon_py.discon.build: built beside libdiscon_py.so, from the
 * same sources, generated header and compiled step) is compiled without cffi and links
 * no Python: its NEEDED list is the C runtime's (libc, libm), so it loads where only a C
 * runtime exists, and into a Python process of any version without touching its
 * interpreter.  It reads packs (`discon-py pack`, pack_reader.c) only.  The first call of
 * a turbine whose accINFILE is a YAML parameter file or a ROSCO DISCON.IN answers
 * aviFAIL = -1 with what to do: pack the file, or load the full library in a host where
 * its Python can start.  That refusal is the turbine's own (it names its file), not a
 * permanent start-up failure: g_startup_failed stays 0.  It does not use the pack cache
 * (pack_cache.c): a YAML file is refused here whether or not the full library cached its pack.
 */
#include "discon_py_internal.h"

int g_python_mode = PY_NONE;
char g_python_program[4096];
const char *g_python_source = "";
char g_startup_error[STARTUP_ERROR_SIZE];
_Atomic int g_startup_failed;
const int g_pack_cache_here = 0;

void startup_error(const char *fmt, ...)
{
    if (atomic_load_explicit(&g_startup_failed, memory_order_acquire))
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(g_startup_error, sizeof g_startup_error, fmt, ap);
    va_end(ap);
    atomic_store_explicit(&g_startup_failed, 1, memory_order_release);
}

int start_python(const char *parameter_file, char *err, size_t err_size)
{
    Dl_info self;
    const char *library = dladdr((void *)&start_python, &self) != 0 && self.dli_fname != NULL
                          ? self.dli_fname : "libdiscon_py_pack.so";
    snprintf(err, err_size, "%.*s%s: not a pack, and this is discon_py's pack-only library (%.*s%s), which has no "
             "Python to read a YAML parameter file or a ROSCO DISCON.IN: convert the file with `discon-py pack FILE "
             "-o FILE.dpk` and give the pack as accINFILE, or load the full library (`discon-py libpath`) in a host "
             "where Python %s with discon_py installed can start", QUOTED(parameter_file), QUOTED(library),
             PY_VERSION_SHORT);
    return -1;
}

void extend_python_path(void) {}

/* never reached: start_python refuses every file that is not a pack before these would be called */
int discon_py_open(const char *parameter_file, const char *root, struct discon_py_turbine *turbine, char *message,
                   int message_size)
{
    (void)root;
    (void)turbine;
    return start_python(parameter_file, message, message_size > 0 ? (size_t)message_size : 0) == 0 ? 1 : -2;
}

int discon_py_close(const char *root)
{
    (void)root;
    return -2;
}

int discon_py_check_checkpoint(const char *root, const char *checkpoint, const double *params, int n_params,
                               const double *state, int n_state, char *message, int message_size)
{
    (void)root; (void)params; (void)n_params; (void)state; (void)n_state;
    if (message_size > 0)
        snprintf(message, (size_t)message_size, "%s: this pack-only library checks only a pack's checkpoints",
                 checkpoint);
    return -1;
}

/* never reached: no turbine of this library comes from the pack cache */
int discon_py_check_cached_checkpoint(const char *source, const char *checkpoint, const double *record, int n_record,
                                      const double *params, int n_params, const double *state, int n_state,
                                      char *message, int message_size)
{
    (void)source; (void)record; (void)n_record; (void)params; (void)n_params; (void)state; (void)n_state;
    if (message_size > 0)
        snprintf(message, (size_t)message_size, "%s: this pack-only library checks only a pack's checkpoints",
                 checkpoint);
    return -1;
}
