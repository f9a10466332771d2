/*
 * discon_shim.c -- the Bladed-style DISCON entry point of discon_py, and its hot path.
 *
 * The library, libdiscon_py.so, is built by cffi (discon_py.discon.build)
 * from this file and the others named in discon_py_internal.h; OpenFAST's
 * ServoDyn (or any Bladed-style host) loads it with dlopen and calls
 *
 *     void DISCON(float *avrSWAP, int *aviFAIL, const char *accINFILE,
 *                 char *avcOUTNAME, char *avcMSG);
 *
 * The shim is thin: it knows records, lifecycles, files and threads, not
 * control.  The control law and the record map are Python modules compiled
 * by Numba (discon_py.law.step, discon_py.discon.record_map); the shim calls the record map's
 * @cfunc through a function pointer.  A turbine's first call opens it through
 * Python (registry.c), started then if it is not running yet (python_start.c),
 * or, when accINFILE is a pack (`discon-py pack`), from the pack alone, with
 * no Python at all (pack_reader.c); a parameter file loaded before (by any
 * process) starts from its pack in the pack cache (pack_cache.c), looked up
 * before the lock is taken.
 *
 * Hot path (this file).  Every iStatus = 1 call of an initialised turbine:
 * validate records 1, 49, 51 and 129, find the turbine by its avcOUTNAME
 * (lock-free, find_outname), call the compiled step, hand a log row to the
 * writer thread if logging (log_reserve, log_publish; log_writer.c), map the
 * fault code onto aviFAIL.  No Python object, no GIL, no lock, no allocation.
 * Every other call takes the slow path (slow_path), under g_lock.
 *
 * Failure.  Every failure answers aviFAIL = -1 with a message in avcMSG
 * (at most record 49 bytes, NUL included) naming the file, key or record and
 * the reason; a warning answers aviFAIL = 1.  A start-up failure (Python,
 * Numba, the discon_py package) is permanent: every later call answers -1
 * with the same message, except for turbines whose parameters come from a
 * pack (pack_reader.c), which need no Python.  A turbine whose
 * initialisation failed answers -1 until it is initialised again (iStatus = 0).
 */
#include "discon_py_internal.h"

/* ------------------------------------------------------------------ messages */

static void vsay(struct call *c, int fail, const char *fmt, va_list ap)
{
    *c->aviFAIL = fail;
    if (c->msg == NULL || c->msg_cap == 0)
        return;
    int n = 0;
    if (c->root != NULL)
        n = snprintf(c->msg, c->msg_cap, "discon_py [%.*s%s]: ", QUOTED(c->root));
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

/* aviFAIL = 0 and an empty avcMSG (a host shows the message of a warning: not the last call's) */
static void ok(struct call *c)
{
    *c->aviFAIL = 0;
    if (c->msg_cap > 0 && c->msg != NULL)
        c->msg[0] = '\0';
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


/* ------------------------------------------------------------------ registry look-up (hot path) */

/* the running turbine of this avrSWAP array and avcOUTNAME, NULL if none: a turbine is looked
   into only when its slot's owner is this call's array (registry.c) */
static struct turbine *find_outname(const float *avrSWAP, const char *outname, size_t len)
{
    int n = atomic_load_explicit(&g_count, memory_order_acquire);
    for (int i = 0; i < n; i++) {
        if (atomic_load_explicit(&g_slots[i].owner, memory_order_acquire) != avrSWAP)
            continue;
        struct turbine *t = atomic_load_explicit(&g_slots[i].turbine, memory_order_acquire);
        if (t != NULL && t->outname_len == len && memcmp(t->outname, outname, len) == 0)
            return t;
    }
    return NULL;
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

/* iStatus -9: restore the turbine t (running, or new: T_EMPTY) from its checkpoint.  The
 * checkpoint is an input file like the parameter file: its parameters are never taken (the
 * turbine's are those of the parameter file, read and validated by the Python loader, and the
 * checkpoint's must be the same, bit for bit), and its state must pass the law's checks
 * (discon_py_check_checkpoint: finite, within float32 range, the law's bounds).  A refused
 * restart of a running turbine leaves it running as it was; a turbine this call opened is
 * closed again and its slot freed, and its later calls answer the reason. */
static void restart(struct call *c, struct turbine *t, int status, const char *infile, const float *avrSWAP)
{
    char err[STARTUP_ERROR_SIZE];
    char *path = checkpoint_path(t, infile);
    struct checkpoint ck;
    int opened = status != T_ACTIVE;
    if (path == NULL) {
        fail(c, "out of memory");
        goto refused;
    }
    if (read_checkpoint(path, &ck, err, sizeof err) != 0) {
        fail(c, "%s", err);
        free(path);
        goto refused;
    }
    /* the parameter file: accINFILE, unless it names the checkpoint (OpenFAST) */
    const char *parameter_file = ends_with(infile, ".chkp") ? ck.parameter_file : infile;
    /* a turbine opened by a restart is opened through Python, never from the pack cache: its checkpoint
       is then checked by the YAML path's own checks */
    if (opened && open_turbine(t, parameter_file, avrSWAP, 1, NULL) != 0) {
        char reason[sizeof t->failure];
        snprintf(reason, sizeof reason, "%s", t->failure);
        snprintf(t->failure, sizeof t->failure, "restart from %s: %s", path, reason);
        fail(c, "%s", t->failure);
        remember_failure(t->root, t->failure);
        free_checkpoint(&ck);
        free(path);
        c->root = NULL;
        free_turbine(t);
        return;
    }
    int refused = 0;
    if (strcmp(ck.layout_hash, t->info.layout_hash) != 0 || ck.head.n_params != (uint32_t)t->info.n_params
        || ck.head.n_state != (uint32_t)t->info.n_state) {
        snprintf(t->failure, sizeof t->failure, "%s: the checkpoint was written by a discon_py with another "
                 "state or parameter layout (%s, this one has %s)", path, ck.layout_hash, t->info.layout_hash);
        refused = 1;
    } else {
        int rc = t->from_cache
            ? check_cached_checkpoint(t, path, ck.params, (int)ck.head.n_params, ck.state, (int)ck.head.n_state,
                                      err, sizeof err)
            : t->from_pack
            ? (check_pack_checkpoint(t, path, ck.params, (int)ck.head.n_params, ck.state, (int)ck.head.n_state,
                                     err, sizeof err) == 0 ? 1 : -1)
            : discon_py_check_checkpoint(t->root, path, ck.params, (int)ck.head.n_params, ck.state,
                                         (int)ck.head.n_state, err, (int)sizeof err);
        if (rc != 1) {
            snprintf(t->failure, sizeof t->failure, "%s", rc == -1 ? err : "the checkpoint could not be checked");
            refused = 1;
        }
    }
    if (refused) {
        fail(c, "%s", t->failure);
        if (opened) { /* opened by this call: failed, not running from a cold state */
            remember_failure(t->root, t->failure);
            release_turbine(t, NULL, 0);
            c->root = NULL;
            free_turbine(t);
        }
    } else {
        /* the parameters are the turbine's own (the same as the checkpoint's): only the state is restored */
        memcpy(t->info.state, ck.state, sizeof(double) * ck.head.n_state);
        t->last_io = t->io;
        t->calls = ck.head.calls;
        if (t->log != NULL) /* keep the decimation phase: a row on every call with calls % n == 0 */
            t->log_countdown = (t->log->decimation - t->calls % t->log->decimation) % t->log->decimation + 1;
        t->last_code = ck.head.last_code;
        t->owner = avrSWAP;
        if (opened)
            activate_turbine(t);
        ok(c);
    }
    free_checkpoint(&ck);
    free(path);
    return;
refused:
    if (opened) { /* registered by this call, never opened */
        c->root = NULL;
        free_turbine(t);
    }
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

    /* a pack needs no Python: it opens even after Python failed to start; so does a parameter file whose
       pack the pack cache holds (looked up here, outside the lock: it reads and hashes files) */
    int infile_is_pack = infile != NULL && (is_pack_file(infile) || ends_with(infile, ".dpk"));
    struct pack_cache_hit hit;
    int cached = istatus == STATUS_INIT && infile != NULL && !infile_is_pack && pack_cache_find(infile, &hit);
    pthread_mutex_lock(&g_lock);
    struct turbine *t = NULL;
    size_t root_len = root_length(outname, outname_len);
    if (atomic_load_explicit(&g_startup_failed, memory_order_acquire)) { /* perhaps while this call waited */
        struct turbine *running = find_root(outname, root_len);
        int pack_turbine = running != NULL && running->from_pack
                           && atomic_load_explicit(&running->status, memory_order_acquire) == T_ACTIVE;
        if (!pack_turbine && !(infile_is_pack && (istatus == STATUS_INIT || istatus == STATUS_RESTART)) && !cached) {
            fail(c, "%s", g_startup_error);
            goto done;
        }
    }
    if (istatus == STATUS_INIT || istatus == STATUS_RESTART)
        t = get_or_create(outname, outname_len);
    else
        t = find_root(outname, root_len);
    if (t != NULL)
        c->root = t->root;
    int status = t != NULL ? atomic_load_explicit(&t->status, memory_order_acquire) : T_EMPTY;

    if (t == NULL && (istatus == STATUS_INIT || istatus == STATUS_RESTART)) {
        fail(c, "cannot register turbine '%.*s%s': %d turbines are open in this process, the most at once "
             "(or out of memory); close one (iStatus -1) first", QUOTED_N(outname, root_len), MAX_TURBINES);
        goto done;
    }
    if (status == T_ACTIVE && t->owner != avrSWAP) { /* also a restart: the owner may still be stepping */
        fail(c, "turbine '%.*s%s' is already running with another avrSWAP array: two turbines share this "
             "avcOUTNAME root; give each turbine its own output file root", QUOTED(t->root));
        goto done;
    }
    /* a failed start of this root, remembered after its slot was freed */
    const char *failed_root = NULL;
    const char *failed = t == NULL ? remembered_failure(outname, root_len, &failed_root) : NULL;
    if (failed != NULL)
        c->root = failed_root;

    switch (istatus) {
    case STATUS_STEP:
        if (status == T_ACTIVE) /* same turbine, avcOUTNAME with another extension */
            step_turbine(c, t, n_records);
        else if (failed != NULL)
            fail(c, "%s", failed);
        else
            fail(c, "record 1 (iStatus) = 1 before the turbine '%.*s%s' was initialised (iStatus = 0)",
                 QUOTED_N(outname, root_len));
        break;

    case STATUS_INIT:
        if (status == T_ACTIVE) { /* the same host re-initialises its turbine */
            deactivate_turbine(t, T_CLOSED);
            release_turbine(t, NULL, 0);
        }
        forget_failure(t->root, t->root_len);
        if (open_turbine(t, infile, avrSWAP, 0, cached ? &hit : NULL) != 0) {
            fail(c, "%s", t->failure);
            remember_failure(t->root, t->failure);
            c->root = NULL;
            free_turbine(t); /* a failed start takes no slot */
            break;
        }
        activate_turbine(t);
        step_turbine(c, t, n_records);
        break;

    case STATUS_CLOSE:
        if (status == T_ACTIVE) {
            char err[512] = "";
            deactivate_turbine(t, T_CLOSED);
            release_turbine(t, err, sizeof err);
            if (err[0])
                fail(c, "%s", err);
            else
                ok(c);
            c->root = NULL;
            free_turbine(t);
        } else if (failed != NULL) {
            fail(c, "%s", failed);
            forget_failure(outname, root_len);
        } else {
            fail(c, "record 1 (iStatus) = -1 for turbine '%.*s%s', which is not running",
                 QUOTED_N(outname, root_len));
        }
        break;

    case STATUS_CHECKPOINT: {
        if (status != T_ACTIVE) {
            fail(c, "%s", failed != NULL ? failed : "record 1 (iStatus) = -8 (checkpoint) for a turbine "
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

    case STATUS_RESTART:
        restart(c, t, status, infile, avrSWAP);
        break;
    }
done:
    pthread_mutex_unlock(&g_lock);
    if (cached)
        pack_cache_release(&hit);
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

    if (c.msg_cap == 0) {
        /* avcMSG has no usable size, so the refusal cannot be written there: stderr is the only place */
        fprintf(stderr, "discon_py: record 49 (size of avcMSG) = %.9g: expected an integer in [1, %d]; "
                "answering aviFAIL = -1 with no message\n", (double)msg_size, MAX_STRING);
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
        struct turbine *t = find_outname(avrSWAP, avcOUTNAME, len);
        if (t != NULL && atomic_load_explicit(&t->status, memory_order_acquire) == T_ACTIVE
            && t->owner == avrSWAP
            && (t->from_pack || !atomic_load_explicit(&g_startup_failed, memory_order_relaxed))) {
            c.root = t->root;
            step_turbine(&c, t, n_records);
            return;
        }
    }
    slow_path(&c, istatus, n_records, accINFILE, avcOUTNAME, len);
}

