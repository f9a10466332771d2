/*
 * log_writer.c -- a turbine's log file (interface.log: <root>.discon_py.tsv) and its writer thread.
 *
 * On a logged call the step writes its io vector straight into the next row of
 * a ring buffer of LOG_RING_ROWS rows (discon_shim.c: log_reserve, log_publish);
 * the writer thread formats the rows and writes them, waking between
 * LOG_WAIT_MIN_NS and LOG_WAIT_MAX_NS apart depending on the rate of rows, and
 * flushes the file at least once a second.
 *
 * Size cap.  A log file never grows past DISCON_PY_LOG_MAX_BYTES bytes (the
 * environment variable, read when the log opens; default LOG_MAX_BYTES_DEFAULT,
 * 1 GiB; 0: no cap): the row that would take it past the cap first rotates it,
 * renaming it to <log>.1 (replacing an older <log>.1) and starting <log> again
 * with the two header lines.  A turbine's logs take at most twice the cap on
 * disk, the newest rows in <log>, the ones before them in <log>.1.
 */
#include "discon_py_internal.h"

/* 1 if the processor has PREFETCHW (CPUID 0x80000001, ECX bit 8; the compiler emits it only for
   targets that have it, and the library is built for any x86-64) */
int cpu_has_prefetchw(void)
{
#if defined(__x86_64__) || defined(__i386__)
    unsigned a, b, c, d;
    return __get_cpuid(0x80000001u, &a, &b, &c, &d) && (c & (1u << 8)) != 0;
#else
    return 0;
#endif
}

void sleep_ns(long ns)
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

void log_writer_wake(struct log_writer *w)
{
    pthread_mutex_lock(&w->wake_lock);
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->wake_lock);
}

/* close the full log, keep it as <log>.1, start <log> again with its header (the writer's side) */
static void log_rotate(struct log_writer *w)
{
    if (fclose(w->file) != 0 && w->io_error == 0)
        w->io_error = errno != 0 ? errno : EIO;
    w->file = NULL;
    size_t n = strlen(w->path) + 3;
    char *old = malloc(n);
    if (old == NULL) {
        w->io_error = ENOMEM;
        return;
    }
    snprintf(old, n, "%s.1", w->path);
    if (rename(w->path, old) != 0 && w->io_error == 0)
        w->io_error = errno;
    free(old);
    char why[128];
    int fd = open_regular_file(w->path, O_WRONLY | O_CREAT | O_TRUNC, why, sizeof why);
    w->file = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (w->file == NULL) {
        if (fd >= 0)
            close(fd);
        w->io_error = errno != 0 ? errno : EIO;
        return;
    }
    setvbuf(w->file, NULL, _IOFBF, 1 << 16);
    size_t h = strlen(w->header);
    if (fwrite(w->header, 1, h, w->file) != h)
        w->io_error = errno != 0 ? errno : EIO;
    w->bytes = (int64_t)h;
    w->rotations++;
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
            if (w->max_bytes > 0 && w->file != NULL && w->bytes + (int64_t)n > w->max_bytes
                && w->bytes > (int64_t)strlen(w->header))
                log_rotate(w);
            if (w->file == NULL || fwrite(line, 1, n, w->file) != n)
                w->io_error = w->file != NULL && errno != 0 ? errno : (w->io_error ? w->io_error : EIO);
            w->bytes += (int64_t)n;
            atomic_store_explicit(&w->tail, tail + 1, memory_order_release);
        }
        if (stopping)
            break;
        if (now_s() - last_flush > 1.0 && w->file != NULL) {
            fflush(w->file);
            last_flush = now_s();
        }
        if (batch >= LOG_RING_ROWS / 8)
            wait_ns = wait_ns / 2 > LOG_WAIT_MIN_NS ? wait_ns / 2 : LOG_WAIT_MIN_NS;
        else if (batch < LOG_RING_ROWS / 32)
            wait_ns = wait_ns * 2 < LOG_WAIT_MAX_NS ? wait_ns * 2 : LOG_WAIT_MAX_NS;
        log_writer_wait(w, tail, wait_ns);
    }
    if (w->file != NULL && fclose(w->file) != 0 && w->io_error == 0)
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
    free(w->header);
    free(w->cols);
    free(w->line);
    free(w->ring);
    free(w);
}

/* open the log and start its writer; NULL and a message on failure */
struct log_writer *log_open(const struct discon_py_turbine *info, int append, char *err, size_t err_size)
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
    const char *cap = getenv("DISCON_PY_LOG_MAX_BYTES");
    w->max_bytes = LOG_MAX_BYTES_DEFAULT;
    if (cap != NULL && cap[0] != '\0') {
        char *end = NULL;
        errno = 0;
        long long v = strtoll(cap, &end, 10);
        if (errno != 0 || end == cap || *end != '\0' || v < 0) {
            snprintf(err, err_size, "the environment variable DISCON_PY_LOG_MAX_BYTES = '%.40s': expected the "
                     "largest size of a log file in bytes, an integer >= 0 (0: no cap)", cap);
            log_free(w);
            return NULL;
        }
        w->max_bytes = (int64_t)v;
    }
    w->path = strdup(info->log_path);
    w->header = strdup(info->log_header);
    w->cols = malloc(sizeof(int32_t) * (size_t)w->ncols);
    w->line = malloc((size_t)w->ncols * 32 + 2);
    size_t ring_bytes = sizeof(double) * (size_t)LOG_RING_ROWS * (size_t)w->stride;
    w->ring = aligned_alloc(64, ring_bytes);
    if (w->ring != NULL)
        memset(w->ring, 0, ring_bytes); /* fault the pages in now, not on the time step */
    if (w->path == NULL || w->header == NULL || w->cols == NULL || w->line == NULL || w->ring == NULL) {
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
    char why[128];
    int fd = open_regular_file(w->path, O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), why, sizeof why);
    w->file = fd >= 0 ? fdopen(fd, append ? "a" : "w") : NULL;
    if (w->file == NULL) {
        snprintf(err, err_size, "%s: cannot open the log for writing: %s", w->path, fd >= 0 ? strerror(errno) : why);
        if (fd >= 0)
            close(fd);
        log_free(w);
        return NULL;
    }
    setvbuf(w->file, NULL, _IOFBF, 1 << 16);
    if (header && fputs(info->log_header, w->file) == EOF) {
        snprintf(err, err_size, "%s: cannot write the log header: %s", w->path, strerror(errno));
        log_free(w);
        return NULL;
    }
    w->bytes = header ? (int64_t)strlen(info->log_header) : (int64_t)st.st_size; /* an appended log goes on */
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
void log_stop(struct log_writer *w)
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
int log_close(struct log_writer *w)
{
    if (w == NULL)
        return 0;
    log_stop(w);
    int e = w->io_error;
    log_free(w);
    return e;
}

