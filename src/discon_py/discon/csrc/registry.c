/*
 * registry.c -- the turbines of this process, by avcOUTNAME root.
 *
 * A turbine is identified by the root of avcOUTNAME (the text before its
 * extension, as ROSCO does for its .dbg files) and by the avrSWAP array it was
 * initialised with.  Many turbines (FAST.Farm) share one loaded library; each
 * has its own state.
 *
 * The registry is an array of MAX_TURBINES slots, each holding a turbine
 * (being opened, or running) and, while it runs, the avrSWAP array it runs
 * with (its owner).  A slot is freed when its turbine closes (iStatus -1) or
 * fails to start, and taken again by a later turbine: MAX_TURBINES bounds the
 * turbines open at once, not the roots a process ever sees.  The hot path
 * (discon_shim.c: find_outname) reads the slots without a lock and looks into
 * a turbine only when the slot's owner is the array of the call: a host
 * thread reads only its own turbines, which only its own calls close, so a
 * turbine another thread closes and frees is never read.  Every other change
 * takes one process-wide mutex, g_lock.
 *
 * The reason of a failed start is remembered after its slot is freed (the
 * last FAILURE_MEMORY of them, by root): a later call of that root answers it
 * until the root is initialised again or closed.
 *
 * Opening a turbine calls discon_py.discon.entry.open_turbine through cffi's
 * embedding (discon_py_open), which loads the parameter file, allocates the
 * turbine's state and returns pointers to it and the address of the step;
 * or, for a pack, or a parameter file the pack cache holds (pack_cache.c),
 * reads the pack without Python (pack_reader.c).
 */
#include "discon_py_internal.h"

pthread_mutex_t g_lock = PTHREAD_MUTEX_INITIALIZER;
struct registry_slot g_slots[MAX_TURBINES];
_Atomic int g_count;

/* under g_lock: the turbine (being opened or running) of a root, NULL if none */
struct turbine *find_root(const char *root, size_t len)
{
    int n = atomic_load_explicit(&g_count, memory_order_acquire);
    for (int i = 0; i < n; i++) {
        struct turbine *t = atomic_load_explicit(&g_slots[i].turbine, memory_order_acquire);
        if (t != NULL && t->root_len == len && memcmp(t->root, root, len) == 0)
            return t;
    }
    return NULL;
}

/* length of the root of an avcOUTNAME: without the extension after the last '/' */
size_t root_length(const char *outname, size_t len)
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

/* under g_lock: the turbine of this root, created (T_EMPTY) in a free slot if new; NULL if every
   slot holds an open turbine (or out of memory) */
struct turbine *get_or_create(const char *outname, size_t len)
{
    size_t rlen = root_length(outname, len);
    struct turbine *t = find_root(outname, rlen);
    if (t != NULL)
        return t;
    int n = atomic_load_explicit(&g_count, memory_order_relaxed);
    int slot = 0;
    while (slot < n && atomic_load_explicit(&g_slots[slot].turbine, memory_order_relaxed) != NULL)
        slot++;
    if (slot >= MAX_TURBINES)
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
    t->slot = slot;
    atomic_store_explicit(&g_slots[slot].owner, NULL, memory_order_relaxed);
    atomic_store_explicit(&g_slots[slot].turbine, t, memory_order_release);
    if (slot == n)
        atomic_store_explicit(&g_count, n + 1, memory_order_release);
    return t;
}

/* under g_lock: the turbine runs with the array t->owner (the hot path finds it from now on) */
void activate_turbine(struct turbine *t)
{
    atomic_store_explicit(&t->status, T_ACTIVE, memory_order_release);
    atomic_store_explicit(&g_slots[t->slot].owner, t->owner, memory_order_release);
}

/* under g_lock: the turbine no longer runs (the hot path no longer finds it) */
void deactivate_turbine(struct turbine *t, int status)
{
    atomic_store_explicit(&g_slots[t->slot].owner, NULL, memory_order_release);
    atomic_store_explicit(&t->status, status, memory_order_release);
}

/* under g_lock: free a turbine that does not run (released, or never opened) and its slot */
void free_turbine(struct turbine *t)
{
    deactivate_turbine(t, T_CLOSED);
    atomic_store_explicit(&g_slots[t->slot].turbine, NULL, memory_order_release);
    int n = atomic_load_explicit(&g_count, memory_order_relaxed);
    while (n > 0 && atomic_load_explicit(&g_slots[n - 1].turbine, memory_order_relaxed) == NULL)
        n--; /* the hot path scans the slots up to the last one in use */
    atomic_store_explicit(&g_count, n, memory_order_release);
    free(t->outname);
    free(t->root);
    free(t);
}

/* ------------------------------------------------------------------ failed starts (under g_lock) */

#define FAILURE_MEMORY 64

static struct failure {
    char *root;                       /* NULL: unused */
    char message[STARTUP_ERROR_SIZE];
} g_failures[FAILURE_MEMORY];
static unsigned g_failures_next;

static struct failure *failure_of(const char *root, size_t len)
{
    for (int i = 0; i < FAILURE_MEMORY; i++)
        if (g_failures[i].root != NULL && strlen(g_failures[i].root) == len
            && memcmp(g_failures[i].root, root, len) == 0)
            return &g_failures[i];
    return NULL;
}

void remember_failure(const char *root, const char *message)
{
    struct failure *f = failure_of(root, strlen(root));
    if (f == NULL) {
        f = &g_failures[g_failures_next++ % FAILURE_MEMORY]; /* the oldest goes */
        free(f->root);
        f->root = strdup(root);
        if (f->root == NULL)
            return;
    }
    snprintf(f->message, sizeof f->message, "%s", message);
}

/* the message of a remembered failed start of this root, NULL if none; *stored: the root's copy */
const char *remembered_failure(const char *root, size_t len, const char **stored)
{
    struct failure *f = failure_of(root, len);
    *stored = f != NULL ? f->root : NULL;
    return f != NULL ? f->message : NULL;
}

void forget_failure(const char *root, size_t len)
{
    struct failure *f = failure_of(root, len);
    if (f != NULL) {
        free(f->root);
        f->root = NULL;
    }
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
        struct turbine *t = atomic_load_explicit(&g_slots[i].turbine, memory_order_acquire);
        if (t != NULL && atomic_load_explicit(&t->status, memory_order_acquire) == T_ACTIVE && t->log != NULL)
            log_stop(t->log);
    }
    pthread_mutex_unlock(&g_lock);
}

/* pthread_atfork's child handler.  The child of a fork has only the forking
 * thread: g_lock is initialised again (a fork while another thread was in the
 * library's slow path would leave it held for ever), and the logs' writer
 * threads are not there: the turbines the child inherits go on stepping
 * without a log (the parent's writers own the files; their rings and
 * buffers are left as they are, the buffered rows discarded so that no exit or
 * fflush of the child writes them a second time), and
 * the turbines the child opens log as usual.  A child must not fork while
 * another of its threads is in a first call (docs/deployment.md). */
static void child_after_fork(void)
{
    pthread_mutex_init(&g_lock, NULL);
    int n = atomic_load_explicit(&g_count, memory_order_relaxed);
    for (int i = 0; i < n; i++) {
        struct turbine *t = atomic_load_explicit(&g_slots[i].turbine, memory_order_relaxed);
        if (t != NULL && t->log != NULL) {
            if (t->log->file != NULL)
                __fpurge(t->log->file); /* the parent's buffered rows: never written by the child's exit */
            t->log = NULL;
        }
    }
}

__attribute__((constructor))
static void registry_loaded(void)
{
    pthread_atfork(NULL, NULL, child_after_fork);
}

void release_turbine(struct turbine *t, char *err, size_t err_size)
{
    int e = log_close(t->log);
    t->log = NULL;
    if (e != 0 && err != NULL)
        snprintf(err, err_size, "writing the log failed: %s", strerror(e));
    if (t->from_pack)
        free_pack(&t->pack);
    else if (g_python_mode != PY_NONE && !atomic_load(&g_startup_failed))
        discon_py_close(t->root);
    t->from_pack = 0;
    t->from_cache = 0;
    free(t->parameter_file);
    t->parameter_file = NULL;
    memset(&t->info, 0, sizeof t->info);
    t->step = NULL;
    t->io = t->last_io = NULL; /* last_io may point into the ring freed above */
}

static int start_turbine(struct turbine *t, const struct discon_py_turbine *opened, const float *owner,
                         int append_log);

/* forget a turbine whose opening failed after its parameters were read (Python's record, or the pack's) */
static void forget_opened(struct turbine *t)
{
    if (t->from_pack)
        free_pack(&t->pack);
    else
        discon_py_close(t->root);
    t->from_pack = 0;
    t->from_cache = 0;
}

/* cffi's embedded start-up failed (a call into Python answered 0): the permanent start-up error */
static void embedding_failed(void)
{
    startup_error("the embedded Python could not set up discon_py's cffi module (%s from %s; the "
                  "reason is printed on stderr): install cffi and discon_py into that Python's environment "
                  "(python -m pip install discon_py), or convert the parameter file to a pack with "
                  "`discon-py pack FILE -o FILE.dpk` (the library reads a pack without Python)",
                  g_python_program[0] ? g_python_program : "the host's Python",
                  g_python_source[0] ? g_python_source : "the host process");
}

/* a parameter file's turbine from its pack cache entry, as the Python path would open it (the parameter file
   named by its resolved path, as entry.open_turbine names it); 0, or -1 (then the Python path opens it) */
static int open_cached(struct turbine *t, const char *parameter_file, const struct pack_cache_hit *hit,
                       struct discon_py_turbine *info)
{
    char err[STARTUP_ERROR_SIZE];
    struct stat st;
    if (stat(t->root, &st) == 0 && (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) || S_ISFIFO(st.st_mode)
                                    || S_ISSOCK(st.st_mode)))
        return -1; /* a root the Python path refuses (entry.root_problem): let it say so */
    char *resolved = realpath(parameter_file, NULL);
    int rc = resolved == NULL ? -1 : open_pack_data(hit->path, hit->pack, hit->pack_size, t->root, resolved, info,
                                                    &t->pack, err, sizeof err);
    free(resolved);
    if (rc != 0)
        return -1;
    t->pack.source = strdup(hit->source);
    if (t->pack.source == NULL) {
        free_pack(&t->pack);
        return -1;
    }
    info->compiled_step_sources = DISCON_PY_COMPILED_STEP_SOURCES; /* as for a pack opened below */
    t->from_pack = 1;
    t->from_cache = 1;
    return 0;
}

/* initialise a turbine from a parameter file (from `hit`, its pack cache entry, if not NULL) or a pack; 0 or -1
   with t->failure set */
int open_turbine(struct turbine *t, const char *parameter_file, const float *owner, int append_log,
                 const struct pack_cache_hit *hit)
{
    t->failure[0] = '\0';
    struct discon_py_turbine info;
    memset(&info, 0, sizeof info);
    char message[sizeof t->failure];
    message[0] = '\0';
    t->from_cache = 0;
    if (hit != NULL && open_cached(t, parameter_file, hit, &info) == 0)
        return start_turbine(t, &info, owner, append_log);
    memset(&info, 0, sizeof info); /* open_cached may have filled part of it */
    info.compiled_step_sources = DISCON_PY_COMPILED_STEP_SOURCES;
    t->from_pack = is_pack_file(parameter_file) || ends_with(parameter_file, ".dpk");
    if (t->from_pack) { /* read and checked here: no Python */
        if (open_pack(parameter_file, t->root, &info, &t->pack, t->failure, sizeof t->failure) != 0) {
            t->from_pack = 0;
            return -1;
        }
        return start_turbine(t, &info, owner, append_log);
    }
    if (start_python(parameter_file, t->failure, sizeof t->failure) != 0)
        return -1;
    extend_python_path();
    int rc = discon_py_open(parameter_file, t->root, &info, message, (int)sizeof message);
    if (rc == 0) {
        embedding_failed();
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
    return start_turbine(t, &info, owner, append_log);
}

/* a restart of a turbine opened from the pack cache: its checkpoint is checked by the law's own checks in
   Python, as the YAML path checks it (discon_py.discon.entry.check_cached_checkpoint), Python started for it;
   1, or -1 with the reason in err */
int check_cached_checkpoint(const struct turbine *t, const char *path, const double *params, int n_params,
                            const double *state, int n_state, char *err, size_t err_size)
{
    if (start_python(t->parameter_file, err, err_size) != 0)
        return -1;
    extend_python_path();
    int rc = discon_py_check_cached_checkpoint(t->pack.source, path, t->info.params, t->info.n_params, params,
                                               n_params, state, n_state, err, (int)err_size);
    if (rc == 1 || rc == -1)
        return rc;
    if (rc == 0) /* cffi's embedded start-up failed: the same permanent error as a YAML file's first call */
        embedding_failed();
    else
        startup_error("%s", err);
    snprintf(err, err_size, "%s", g_startup_error);
    return -1;
}

/* the checks and set-up common to a turbine opened through Python and one from a pack */
static int start_turbine(struct turbine *t, const struct discon_py_turbine *opened, const float *owner,
                         int append_log)
{
    static int at_exit_registered;
    struct discon_py_turbine info = *opened;
    if (info.io_first < 0 || info.io_size < 1 || info.io_first > info.n_state - info.io_size
        || info.io_outputs < 0 || info.io_outputs >= info.io_size) {
        snprintf(t->failure, sizeof t->failure, "the io vector (state slots %d + %d, outputs from %d) does not fit "
                 "the state (%d slots)", (int)info.io_first, (int)info.io_size, (int)info.io_outputs,
                 (int)info.n_state);
        forget_opened(t);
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
        forget_opened(t);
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
