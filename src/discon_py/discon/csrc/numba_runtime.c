/*
 * numba_runtime.c -- the Numba runtime functions the ahead-of-time compiled
 * step refers to, for libdiscon_py.so.
 *
 * discon_py.discon.compiled_step emits Numba's code for the record map and the law
 * as an object file linked into the library.  The cfunc wrapper Numba
 * generates around the step declares a few runtime functions: its
 * exception-reporting path (reached only when a callee raised) and NRT's
 * release of a reference-counted array (reached only for an array Numba
 * allocated).  The build renames them discon_py_rt_<name> and refuses the
 * object unless the module has no raise site and allocates nothing, so none
 * of these is reachable.  They are defined here anyway, hidden, so that the
 * library links without Numba and never binds to a Numba loaded in the same
 * process.  Should one be reached all the same, it counts the event and does
 * nothing else; the wrapper then returns its return slot, which it
 * initialises to 0 (so in Numba 0.68's generated wrapper), and the shim
 * reports a return of 0 as a failed step (aviFAIL = -1) with
 * discon_py_rt_reached() in the message.
 *
 * Signatures are those of the declarations in Numba's module (pointer and
 * integer arguments only).
 */
#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>

#define HIDDEN __attribute__((visibility("hidden")))

static _Atomic long g_reached;

HIDDEN long discon_py_rt_reached(void) { return atomic_load(&g_reached); }

static void reached(void) { atomic_fetch_add(&g_reached, 1); }

/* Python exception types read by the wrapper's exception path */
HIDDEN void *discon_py_rt_PyExc_RuntimeError;
HIDDEN void *discon_py_rt_PyExc_StopIteration;
HIDDEN void *discon_py_rt_PyExc_SystemError;

HIDDEN void discon_py_rt_numba_gil_ensure(void *state) { (void)state; reached(); }
HIDDEN void discon_py_rt_numba_gil_release(void *state) { (void)state; }
HIDDEN void *discon_py_rt_numba_unpickle(const char *data, int32_t n, const char *hash)
{
    (void)data; (void)n; (void)hash;
    return NULL;
}
HIDDEN void discon_py_rt_numba_do_raise(void *excinfo) { (void)excinfo; }
HIDDEN void *discon_py_rt_numba_runtime_build_excinfo_struct(void *a, void *b)
{
    (void)a; (void)b;
    return NULL;
}
HIDDEN void discon_py_rt_PyErr_WriteUnraisable(void *obj) { (void)obj; }
HIDDEN void discon_py_rt_PyErr_Clear(void) {}
HIDDEN void discon_py_rt_PyErr_SetString(void *type, const char *text) { (void)type; (void)text; }
HIDDEN void discon_py_rt_PyErr_SetNone(void *type) { (void)type; }
HIDDEN void *discon_py_rt_PyUnicode_FromString(const char *text)
{
    (void)text;
    return NULL;
}
HIDDEN void *discon_py_rt_PyBytes_FromStringAndSize(const char *data, int64_t n)
{
    (void)data; (void)n;
    return NULL;
}
HIDDEN void discon_py_rt_Py_DecRef(void *obj) { (void)obj; }
HIDDEN void discon_py_rt_NRT_Free(void *ptr) { (void)ptr; reached(); }
HIDDEN void discon_py_rt_NRT_MemInfo_call_dtor(void *meminfo) { (void)meminfo; reached(); }
