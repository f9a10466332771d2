/*
 * host.c -- a test host that drives a Bladed-style DISCON library the way
 * OpenFAST's ServoDyn does: dlopen by path, dlsym "DISCON", one float32
 * avrSWAP array per turbine zeroed before the first call, record 129 = the
 * array size, records 49-51 = the string sizes, avcOUTNAME = "<root>.SrvD",
 * iStatus 0, steps, -1, dlclose.
 *
 *     host LIBRARY SCRIPT OUTPUT
 *
 * SCRIPT is a list of commands, one per line ('#' starts a comment):
 *
 *   load                         dlopen LIBRARY, dlsym DISCON  -> "L <seconds>"
 *   unload                       dlclose
 *   turbine ID INFILE ROOT [N]   select turbine ID (0-63); created with an N-record
 *                                array (default 3300) and avcOUTNAME "ROOT.SrvD"
 *   use ID                       select an existing turbine
 *   infile PATH                  change its accINFILE (and record 50), as ServoDyn does
 *                                for checkpoints (-8, -9)
 *   watch REC...                 records printed after each call of this turbine
 *   set REC VALUE                set a record (VALUE: any strtod text, nan, inf)
 *   step ISTATUS [REC=VALUE...]  set records, record 1 = ISTATUS, call DISCON
 *                                -> "R ID ISTATUS AVIFAIL SECONDS WATCHED... | MESSAGE"
 *   check on|off                 after each call, verify that only controller-owned
 *                                records changed and none past record 129, that
 *                                avcMSG stayed within record 49, and that a call
 *                                answering aviFAIL = 0 left avcMSG empty -> "V ..." lines
 *   signal REC MEAN AMP OMEGA    for `run`/`time`: REC = MEAN + AMP sin(OMEGA t)
 *   feedback FROM TO             for `run`/`time`: copy record FROM to TO before each call
 *   run N DT                     N steps (iStatus 1) of the current turbine with the
 *                                signals; record 2 = t, record 3 = DT  -> R lines
 *   time N DT [PACE_NS [ID...]]  like run, timing every call -> "TIMING n mean p50 p99
 *                                p999 max fail_count id mean99" (ns; mean99: the mean of
 *                                the fastest 99 % of the calls), then a second untimed loop
 *                                -> "LOOPMEAN ns_per_call ns_signals id"; PACE_NS busy-waits
 *                                before each call; with IDs the turbines are called round
 *                                robin in the timed loop (same conditions for each)
 *   block B                      in later `time` commands with IDs, B calls of one turbine
 *                                before the next (default 1: the turbines alternate every
 *                                call, as in a farm; B > 1: each stretch is like a host with
 *                                one turbine, while the turbines still share the machine)
 *   work KB                      in later `time` commands, before each call (after the
 *                                PACE_NS wait), store to every cache line of a KB-kilobyte
 *                                buffer, as a solver's own work between two controller calls
 *                                evicts the controller's memory from the caches (0: off)
 *   repeat N ... end             repeat a block
 *   cycle N PREFIX [open]        N turbines opened and closed in turn with the current one's
 *                                array and accINFILE: avcOUTNAME "PREFIX<k>.SrvD", iStatus 0
 *                                then -1 (with "open": 0 only, the turbines stay open),
 *                                k = 0..N-1 -> "C N OK FAILED" (calls answering 0 and not),
 *                                then "F k MESSAGE" for the first failure, if any; the
 *                                current turbine's avcOUTNAME is the last one after
 *   rss                          -> "M <VmRSS kB>"
 *   thread SCRIPT OUTPUT         run another script in a new thread (shares the library)
 *   join                         wait for every thread
 *   echo TEXT                    -> "E TEXT"
 *   sleep MS                     wait MS milliseconds (the library's threads go on)
 *   lines PATH                   -> "N <newlines in PATH>" (-1 if it cannot be read)
 *   exit CODE                    exit(CODE) at once, without the final call or dlclose,
 *                                other threads still running (the library's exit handlers run)
 *   quiet N DT [EVERY]           like run, printing nothing per call (or the R line of every
 *                                EVERY-th call): then "Q ID N FAILED" (calls answering aviFAIL != 0)
 *                                and the R line of the last call; the time goes on from the last
 *                                `quiet` in double precision (record 2 is its float32 rounding, as
 *                                ServoDyn's)
 *   sameclock ID                 the current turbine's `quiet` time := turbine ID's
 *   pyinit                       -> "P <Py_IsInitialized()>" of the library's libpython (-1: none)
 *   mapped TEXT                  -> "K <n>": files mapped into this process (/proc/self/maps) whose
 *                                path contains TEXT (libpython: 0 for the pack-only library)
 *   status FIELD                 -> "S FIELD <value>": a field of /proc/self/status (Threads, VmRSS)
 *   getenv NAME                  -> "G NAME <value>" of this process's environment ("G NAME" if unset)
 *   fork ... end                 fork: the child runs the block and exits (_exit 0) without the
 *                                final call; the parent waits for it -> "W <exit status>", then
 *                                goes on after the block (both write to OUTPUT, in turn)
 *
 * Exit status: 0, or 2 for a bad script, 3 if the library wrote past the
 * message buffer (record 49) or past the array.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <sys/wait.h>
#include <unistd.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef void (*discon_fn)(float *, int *, const char *, char *, char *);

#define MAX_TURBINES 64
#define MAX_WATCH 64
#define MAX_SIGNALS 32
#define MSG_SIZE 8197
#define GUARD 64
#define MAX_LINES 200000
#define MAX_THREADS 16

static const char *g_library;
static void *g_handle;
static discon_fn g_discon;
static pthread_mutex_t g_load_lock = PTHREAD_MUTEX_INITIALIZER;

struct turbine {
    int used;
    int n;                /* records */
    float *swap;          /* n + GUARD records, the guard filled with a pattern */
    float *before;
    char *infile;
    char *outname;
    char msg[MSG_SIZE + GUARD];
    int nwatch;
    int watch[MAX_WATCH];
    int nsignals;
    int sig_rec[MAX_SIGNALS];
    double sig_mean[MAX_SIGNALS], sig_amp[MAX_SIGNALS], sig_omega[MAX_SIGNALS];
    int nfeedback;
    int fb_from[MAX_SIGNALS], fb_to[MAX_SIGNALS];
    double clock;         /* `quiet`: the time of its last call */
};

struct interp {
    FILE *out;
    struct turbine t[MAX_TURBINES];
    int cur;
    int check;
    int block;       /* calls of one turbine in a row in `time` with several IDs */
    size_t work_bytes;      /* `work`: bytes stored to between calls in `time` */
    volatile char *work_buf;
    int violations;
    char **lines;
    int nlines;
    const char *name;
};

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int64_t now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static void die(struct interp *in, int line, const char *what)
{
    fprintf(stderr, "host: %s:%d: %s\n", in->name, line + 1, what);
    exit(2);
}

static const float GUARD_VALUE = -123456.75f;

static int owned(int rec)
{
    static const int fixed[] = {35, 36, 41, 42, 43, 44, 45, 46, 47, 48, 55, 56, 65, 79, 120, 121, 122};
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
        if (rec == fixed[i])
            return 1;
    return rec >= 2601 && rec <= 3000; /* cable and structural control blocks */
}

static void setup_turbine(struct turbine *t, const char *infile, const char *root, int n)
{
    t->used = 1;
    t->n = n;
    t->swap = calloc((size_t)(n + GUARD), sizeof(float));
    t->before = calloc((size_t)(n + GUARD), sizeof(float));
    for (int k = n; k < n + GUARD; k++)
        t->swap[k] = GUARD_VALUE;
    t->infile = strdup(infile);
    size_t len = strlen(root) + 6;
    t->outname = malloc(len);
    snprintf(t->outname, len, "%s.SrvD", root);
    t->swap[128] = (float)n;                          /* record 129: array size */
    t->swap[48] = (float)MSG_SIZE;                    /* record 49: avcMSG size */
    t->swap[49] = (float)(strlen(t->infile) + 1);     /* record 50 */
    t->swap[50] = (float)(strlen(t->outname) + 1);    /* record 51 */
}

static int msg_limit(const struct turbine *t)
{
    float r = t->swap[48];
    if (r == r && r >= 1 && r <= MSG_SIZE && r == floorf(r))
        return (int)r;
    return 0;
}

/* one DISCON call with checks; returns aviFAIL */
static int call(struct interp *in, struct turbine *t, int istatus, double *seconds)
{
    t->swap[0] = (float)istatus;
    int limit = msg_limit(t);
    memset(t->msg, 0xA5, MSG_SIZE + GUARD);
    if (in->check)
        memcpy(t->before, t->swap, sizeof(float) * (size_t)(t->n + GUARD));
    float size_at_call = t->swap[128];
    int fail = 0;
    double t0 = now();
    g_discon(t->swap, &fail, t->infile, t->outname, t->msg);
    if (seconds)
        *seconds = now() - t0;
    for (int k = limit; k < MSG_SIZE + GUARD; k++) {
        if ((unsigned char)t->msg[k] != 0xA5) {
            fprintf(in->out, "V message written past record 49 (%d) at byte %d\n", limit, k);
            fflush(in->out);
            exit(3);
        }
    }
    if (fail != 0 && limit > 0 && memchr(t->msg, 0, (size_t)limit) == NULL) {
        fprintf(in->out, "V message not NUL-terminated within record 49 (%d)\n", limit);
        fflush(in->out);
        exit(3);
    }
    for (int k = t->n; k < t->n + GUARD; k++) {
        if (memcmp(&t->swap[k], &GUARD_VALUE, sizeof(float)) != 0) {
            fprintf(in->out, "V record %d written past the end of the array (%d records)\n", k + 1, t->n);
            fflush(in->out);
            exit(3);
        }
    }
    if (in->check && fail == 0 && limit > 0 && t->msg[0] != '\0') {
        fprintf(in->out, "V avcMSG not cleared on aviFAIL = 0\n");
        in->violations++;
    }
    if (in->check) {
        int valid = size_at_call == size_at_call && size_at_call >= 1 && size_at_call == floorf(size_at_call);
        int declared = valid && size_at_call < (float)t->n ? (int)size_at_call : t->n;
        for (int k = 1; k < t->n; k++) { /* record 1 (iStatus) is the host's */
            if (memcmp(&t->swap[k], &t->before[k], sizeof(float)) == 0)
                continue;
            int rec = k + 1;
            if (rec > declared) {
                fprintf(in->out, "V record %d written past record 129 (%d)\n", rec, declared);
                in->violations++;
            } else if (!owned(rec)) {
                fprintf(in->out, "V record %d (not owned by the controller) changed from %.9g to %.9g\n", rec,
                        (double)t->before[k], (double)t->swap[k]);
                in->violations++;
            }
        }
    }
    return fail;
}

static void print_result(struct interp *in, int id, int istatus, int fail, double seconds)
{
    struct turbine *t = &in->t[id];
    fprintf(in->out, "R %d %d %d %.9f", id, istatus, fail, seconds);
    for (int i = 0; i < t->nwatch; i++)
        fprintf(in->out, " %.9g", (double)t->swap[t->watch[i] - 1]);
    if (fail != 0) {
        int limit = msg_limit(t);
        fputs(" | ", in->out);
        for (int k = 0; k < limit && t->msg[k] != '\0'; k++)
            fputc(t->msg[k] == '\n' ? ' ' : t->msg[k], in->out);
    }
    fputc('\n', in->out);
}

static void apply_signals(struct turbine *t, double time_s, double dt)
{
    t->swap[1] = (float)time_s;
    t->swap[2] = (float)dt;
    for (int i = 0; i < t->nsignals; i++)
        t->swap[t->sig_rec[i] - 1] = (float)(t->sig_mean[i] + t->sig_amp[i] * sin(t->sig_omega[i] * time_s));
    for (int i = 0; i < t->nfeedback; i++)
        t->swap[t->fb_to[i] - 1] = t->swap[t->fb_from[i] - 1];
}

static int cmp_i64(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

static struct turbine *current(struct interp *in, int line)
{
    if (in->cur < 0 || !in->t[in->cur].used)
        die(in, line, "no turbine selected");
    return &in->t[in->cur];
}

static int check_record(struct interp *in, int line, struct turbine *t, long rec)
{
    if (rec < 1 || rec > t->n)
        die(in, line, "record outside the array");
    return (int)rec;
}

static void *thread_main(void *arg);

struct thread_job {
    char *script;
    char *output;
};

static void run_script(struct interp *in);

static void load_script(struct interp *in, const char *path)
{
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        fprintf(stderr, "host: cannot read %s: %s\n", path, strerror(errno));
        exit(2);
    }
    in->lines = calloc(MAX_LINES, sizeof(char *));
    char buf[1 << 16];
    while (fgets(buf, sizeof buf, f) != NULL) {
        if (in->nlines >= MAX_LINES) {
            fprintf(stderr, "host: %s: too many lines\n", path);
            exit(2);
        }
        buf[strcspn(buf, "\r\n")] = '\0';
        in->lines[in->nlines++] = strdup(buf);
    }
    fclose(f);
    in->name = path;
}

static void interp_lines(struct interp *in, int first, int last);

/* index of the "end" matching the "repeat" at line i */
static int matching_end(struct interp *in, int i, int last)
{
    int depth = 0;
    for (int k = i; k < last; k++) {
        char word[32] = "";
        sscanf(in->lines[k], "%31s", word);
        if (strcmp(word, "repeat") == 0 || strcmp(word, "fork") == 0)
            depth++;
        else if (strcmp(word, "end") == 0 && --depth == 0)
            return k;
    }
    die(in, i, "repeat without end");
    return -1;
}

static pthread_t g_threads[MAX_THREADS];
static int g_nthreads;

static void interp_lines(struct interp *in, int first, int last)
{
    for (int i = first; i < last; i++) {
        char *line = in->lines[i];
        char *hash = strchr(line, '#');
        char text[1 << 16];
        snprintf(text, sizeof text, "%.*s", hash ? (int)(hash - line) : (int)strlen(line), line);
        char *save = NULL;
        char *cmd = strtok_r(text, " \t", &save);
        if (cmd == NULL)
            continue;
        if (strcmp(cmd, "load") == 0) {
            double t0 = now();
            pthread_mutex_lock(&g_load_lock);
            g_handle = dlopen(g_library, RTLD_NOW | RTLD_LOCAL);
            if (g_handle == NULL) {
                fprintf(in->out, "L error %s\n", dlerror());
                pthread_mutex_unlock(&g_load_lock);
                fflush(in->out);
                exit(2);
            }
            g_discon = (discon_fn)dlsym(g_handle, "DISCON");
            pthread_mutex_unlock(&g_load_lock);
            if (g_discon == NULL)
                die(in, i, "DISCON not found in the library");
            fprintf(in->out, "L %.6f\n", now() - t0);
        } else if (strcmp(cmd, "unload") == 0) {
            pthread_mutex_lock(&g_load_lock);
            if (g_handle != NULL)
                dlclose(g_handle);
            g_handle = NULL;
            g_discon = NULL;
            pthread_mutex_unlock(&g_load_lock);
        } else if (strcmp(cmd, "turbine") == 0) {
            char *id = strtok_r(NULL, " \t", &save), *infile = strtok_r(NULL, " \t", &save);
            char *root = strtok_r(NULL, " \t", &save), *n = strtok_r(NULL, " \t", &save);
            if (id == NULL || infile == NULL || root == NULL)
                die(in, i, "turbine ID INFILE ROOT [N]");
            int k = atoi(id);
            if (k < 0 || k >= MAX_TURBINES)
                die(in, i, "turbine id out of range");
            in->cur = k;
            if (!in->t[k].used)
                setup_turbine(&in->t[k], infile, root, n ? atoi(n) : 3300);
        } else if (strcmp(cmd, "use") == 0) {
            char *id = strtok_r(NULL, " \t", &save);
            in->cur = id ? atoi(id) : -1;
            current(in, i);
        } else if (strcmp(cmd, "infile") == 0) {
            struct turbine *t = current(in, i);
            char *path = strtok_r(NULL, " \t", &save);
            if (path == NULL)
                die(in, i, "infile PATH");
            free(t->infile);
            t->infile = strdup(path);
            t->swap[49] = (float)(strlen(t->infile) + 1);
        } else if (strcmp(cmd, "watch") == 0) {
            struct turbine *t = current(in, i);
            t->nwatch = 0;
            for (char *w; (w = strtok_r(NULL, " \t", &save)) != NULL && t->nwatch < MAX_WATCH;)
                t->watch[t->nwatch++] = check_record(in, i, t, strtol(w, NULL, 10));
        } else if (strcmp(cmd, "set") == 0) {
            struct turbine *t = current(in, i);
            char *r = strtok_r(NULL, " \t", &save), *v = strtok_r(NULL, " \t", &save);
            if (r == NULL || v == NULL)
                die(in, i, "set REC VALUE");
            t->swap[check_record(in, i, t, strtol(r, NULL, 10)) - 1] = (float)strtod(v, NULL);
        } else if (strcmp(cmd, "step") == 0) {
            struct turbine *t = current(in, i);
            char *s = strtok_r(NULL, " \t", &save);
            if (s == NULL)
                die(in, i, "step ISTATUS [REC=VALUE...]");
            int istatus = atoi(s);
            for (char *kv; (kv = strtok_r(NULL, " \t", &save)) != NULL;) {
                char *eq = strchr(kv, '=');
                if (eq == NULL)
                    die(in, i, "expected REC=VALUE");
                *eq = '\0';
                t->swap[check_record(in, i, t, strtol(kv, NULL, 10)) - 1] = (float)strtod(eq + 1, NULL);
            }
            if (g_discon == NULL)
                die(in, i, "step before load");
            double seconds = 0.0;
            int fail = call(in, t, istatus, &seconds);
            print_result(in, in->cur, istatus, fail, seconds);
        } else if (strcmp(cmd, "check") == 0) {
            char *v = strtok_r(NULL, " \t", &save);
            in->check = v != NULL && strcmp(v, "on") == 0;
        } else if (strcmp(cmd, "signal") == 0) {
            struct turbine *t = current(in, i);
            char *r = strtok_r(NULL, " \t", &save), *m = strtok_r(NULL, " \t", &save);
            char *a = strtok_r(NULL, " \t", &save), *w = strtok_r(NULL, " \t", &save);
            if (r == NULL || m == NULL || a == NULL || w == NULL || t->nsignals >= MAX_SIGNALS)
                die(in, i, "signal REC MEAN AMP OMEGA");
            int k = t->nsignals++;
            t->sig_rec[k] = check_record(in, i, t, strtol(r, NULL, 10));
            t->sig_mean[k] = strtod(m, NULL);
            t->sig_amp[k] = strtod(a, NULL);
            t->sig_omega[k] = strtod(w, NULL);
        } else if (strcmp(cmd, "feedback") == 0) {
            struct turbine *t = current(in, i);
            char *a = strtok_r(NULL, " \t", &save), *b = strtok_r(NULL, " \t", &save);
            if (a == NULL || b == NULL || t->nfeedback >= MAX_SIGNALS)
                die(in, i, "feedback FROM TO");
            t->fb_from[t->nfeedback] = check_record(in, i, t, strtol(a, NULL, 10));
            t->fb_to[t->nfeedback++] = check_record(in, i, t, strtol(b, NULL, 10));
        } else if (strcmp(cmd, "run") == 0 || strcmp(cmd, "time") == 0) {
            struct turbine *t = current(in, i);
            char *ns = strtok_r(NULL, " \t", &save), *dts = strtok_r(NULL, " \t", &save);
            char *ps = strtok_r(NULL, " \t", &save);
            if (ns == NULL || dts == NULL)
                die(in, i, "run|time N DT [PACE_NS]");
            long n = strtol(ns, NULL, 10);
            double dt = strtod(dts, NULL);
            long pace = ps ? strtol(ps, NULL, 10) : 0;
            double t_start = (double)t->swap[1];
            if (strcmp(cmd, "run") == 0) {
                for (long k = 1; k <= n; k++) {
                    apply_signals(t, t_start + (double)k * dt, dt);
                    double seconds;
                    int fail = call(in, t, 1, &seconds);
                    print_result(in, in->cur, 1, fail, seconds);
                }
            } else {
                /* the turbines to time, round robin: the current one, or the ids listed */
                int ids[MAX_TURBINES], nids = 0;
                for (char *w; (w = strtok_r(NULL, " \t", &save)) != NULL && nids < MAX_TURBINES;) {
                    ids[nids] = atoi(w);
                    if (ids[nids] < 0 || ids[nids] >= MAX_TURBINES || !in->t[ids[nids]].used)
                        die(in, i, "time: unknown turbine");
                    nids++;
                }
                if (nids == 0)
                    ids[nids++] = in->cur;
                int64_t *lat = malloc(sizeof(int64_t) * (size_t)n * (size_t)nids);
                long fails[MAX_TURBINES] = {0};
                double starts[MAX_TURBINES];
                for (int q = 0; q < nids; q++) {
                    starts[q] = (double)in->t[ids[q]].swap[1];
                    in->t[ids[q]].swap[0] = 1.0f;
                }
                long block = in->block > 0 ? in->block : 1;
                for (long k0 = 1; k0 <= n; k0 += block) {
                    for (int q = 0; q < nids; q++) {
                        for (long k = k0; k < k0 + block && k <= n; k++) {
                            struct turbine *u = &in->t[ids[q]];
                            int fail = 0;
                            apply_signals(u, starts[q] + (double)k * dt, dt);
                            if (pace > 0) {
                                int64_t until = now_ns() + pace;
                                while (now_ns() < until) {
                                }
                            }
                            for (size_t b = 0; b < in->work_bytes; b += 64)
                                in->work_buf[b]++;
                            int64_t a = now_ns();
                            g_discon(u->swap, &fail, u->infile, u->outname, u->msg);
                            lat[(size_t)q * (size_t)n + (size_t)(k - 1)] = now_ns() - a;
                            fails[q] += fail < 0;
                        }
                    }
                }
                for (int q = 0; q < nids; q++) {
                    int64_t *l = lat + (size_t)q * (size_t)n;
                    double sum = 0.0;
                    for (long k = 0; k < n; k++)
                        sum += (double)l[k];
                    qsort(l, (size_t)n, sizeof(int64_t), cmp_i64);
                    long body = (long)(0.99 * (double)n); /* the fastest 99 % of the calls */
                    double body_sum = 0.0;
                    for (long k = 0; k < body; k++)
                        body_sum += (double)l[k];
                    fprintf(in->out, "TIMING %ld %.1f %lld %lld %lld %lld %ld %d %.1f\n", n, sum / (double)n,
                            (long long)l[n / 2], (long long)l[(long)(0.99 * (double)(n - 1))],
                            (long long)l[(long)(0.999 * (double)(n - 1))], (long long)l[n - 1], fails[q], ids[q],
                            body > 0 ? body_sum / (double)body : 0.0);
                }
                /* the same number of calls without a clock read around each (no pacing) */
                for (int q = 0; q < nids; q++) {
                    struct turbine *u = &in->t[ids[q]];
                    int fail = 0;
                    double base = (double)u->swap[1];
                    int64_t a = now_ns();
                    for (long k = 1; k <= n; k++) {
                        apply_signals(u, base + (double)k * dt, dt);
                        g_discon(u->swap, &fail, u->infile, u->outname, u->msg);
                    }
                    int64_t loop = now_ns() - a;
                    int64_t b = now_ns();
                    for (long k = 1; k <= n; k++)
                        apply_signals(u, base + (double)(n + k) * dt, dt);
                    int64_t signals_only = now_ns() - b;
                    fprintf(in->out, "LOOPMEAN %.1f %.1f %d\n", (double)(loop - signals_only) / (double)n,
                            (double)signals_only / (double)n, ids[q]);
                }
                free(lat);
            }
        } else if (strcmp(cmd, "cycle") == 0) {
            struct turbine *t = current(in, i);
            char *ns = strtok_r(NULL, " \t", &save), *prefix = strtok_r(NULL, " \t", &save);
            char *mode = strtok_r(NULL, " \t", &save);
            if (ns == NULL || prefix == NULL || g_discon == NULL)
                die(in, i, "cycle N PREFIX [open] (after load)");
            int last_status = mode != NULL && strcmp(mode, "open") == 0 ? 0 : -1;
            long n = strtol(ns, NULL, 10), good = 0, bad = 0, first_bad = -1;
            char first_msg[MSG_SIZE] = "";
            size_t cap = strlen(prefix) + 32;
            free(t->outname);
            t->outname = malloc(cap);
            for (long k = 0; k < n; k++) {
                snprintf(t->outname, cap, "%s%ld.SrvD", prefix, k);
                t->swap[50] = (float)(strlen(t->outname) + 1);
                for (int status = 0; status >= last_status; status--) {
                    int fail = call(in, t, status, NULL);
                    if (fail == 0) {
                        good++;
                    } else if (bad++ == 0) {
                        first_bad = k;
                        snprintf(first_msg, sizeof first_msg, "%s", t->msg);
                    }
                }
            }
            fprintf(in->out, "C %ld %ld %ld\n", n, good, bad);
            if (bad)
                fprintf(in->out, "F %ld %s\n", first_bad, first_msg);
        } else if (strcmp(cmd, "repeat") == 0) {
            char *ns = strtok_r(NULL, " \t", &save);
            int end = matching_end(in, i, last);
            long n = ns ? strtol(ns, NULL, 10) : 1;
            for (long k = 0; k < n; k++)
                interp_lines(in, i + 1, end);
            i = end;
        } else if (strcmp(cmd, "fork") == 0) {
            int end = matching_end(in, i, last);
            fflush(NULL);
            pid_t pid = fork();
            if (pid < 0)
                die(in, i, "fork failed");
            if (pid == 0) {
                interp_lines(in, i + 1, end);
                fflush(NULL);
                _exit(0);
            }
            int status = 0;
            while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            fprintf(in->out, "W %d\n", WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
            i = end;
        } else if (strcmp(cmd, "quiet") == 0) {
            struct turbine *t = current(in, i);
            char *ns = strtok_r(NULL, " \t", &save), *dts = strtok_r(NULL, " \t", &save);
            char *every_s = strtok_r(NULL, " \t", &save);
            if (ns == NULL || dts == NULL)
                die(in, i, "quiet N DT [EVERY]");
            long n = strtol(ns, NULL, 10), failed = 0, every = every_s ? strtol(every_s, NULL, 10) : 0;
            double dt = strtod(dts, NULL), seconds = 0;
            if (t->clock == 0)
                t->clock = (double)t->swap[1];
            int fail = 0;
            for (long k = 1; k <= n; k++) {
                t->clock += dt;
                apply_signals(t, t->clock, dt);
                fail = call(in, t, 1, &seconds);
                failed += fail != 0;
                if (every > 0 && k % every == 0 && k != n)
                    print_result(in, in->cur, 1, fail, seconds);
            }
            fprintf(in->out, "Q %d %ld %ld\n", in->cur, n, failed);
            print_result(in, in->cur, 1, fail, seconds);
        } else if (strcmp(cmd, "sameclock") == 0) {
            char *ids = strtok_r(NULL, " \t", &save);
            int id = ids ? atoi(ids) : -1;
            if (id < 0 || id >= MAX_TURBINES || !in->t[id].used)
                die(in, i, "sameclock ID");
            current(in, i)->clock = in->t[id].clock;
        } else if (strcmp(cmd, "pyinit") == 0) {
            int (*initialised)(void) = g_handle ? (int (*)(void))dlsym(g_handle, "Py_IsInitialized") : NULL;
            fprintf(in->out, "P %d\n", initialised ? initialised() : -1);
        } else if (strcmp(cmd, "mapped") == 0) {
            char *text = strtok_r(NULL, " \t", &save);
            if (text == NULL)
                die(in, i, "mapped TEXT");
            FILE *f = fopen("/proc/self/maps", "r");
            char buf[4096], last[4096] = "";
            int n = 0;
            while (f != NULL && fgets(buf, sizeof buf, f) != NULL) {
                char *path = strchr(buf, '/');
                if (path == NULL || strstr(path, text) == NULL || strcmp(path, last) == 0)
                    continue;
                snprintf(last, sizeof last, "%s", path);
                n++;
            }
            if (f != NULL)
                fclose(f);
            fprintf(in->out, "K %d\n", f != NULL ? n : -1);
        } else if (strcmp(cmd, "status") == 0) {
            char *field = strtok_r(NULL, " \t", &save);
            if (field == NULL)
                die(in, i, "status FIELD");
            FILE *f = fopen("/proc/self/status", "r");
            char buf[512], value[512] = "?";
            size_t n = strlen(field);
            while (f != NULL && fgets(buf, sizeof buf, f) != NULL)
                if (strncmp(buf, field, n) == 0 && buf[n] == ':') {
                    snprintf(value, sizeof value, "%s", buf + n + 1 + strspn(buf + n + 1, " \t"));
                    value[strcspn(value, "\n")] = '\0';
                }
            if (f != NULL)
                fclose(f);
            fprintf(in->out, "S %s %s\n", field, value);
        } else if (strcmp(cmd, "getenv") == 0) {
            char *name = strtok_r(NULL, " \t", &save);
            if (name == NULL)
                die(in, i, "getenv NAME");
            const char *value = getenv(name);
            fprintf(in->out, "G %s%s%s\n", name, value ? " " : "", value ? value : "");
        } else if (strcmp(cmd, "end") == 0) {
            die(in, i, "end without repeat");
        } else if (strcmp(cmd, "rss") == 0) {
            FILE *f = fopen("/proc/self/status", "r");
            char buf[256];
            long kb = -1;
            while (f != NULL && fgets(buf, sizeof buf, f) != NULL)
                if (strncmp(buf, "VmRSS:", 6) == 0)
                    kb = strtol(buf + 6, NULL, 10);
            if (f != NULL)
                fclose(f);
            fprintf(in->out, "M %ld\n", kb);
        } else if (strcmp(cmd, "thread") == 0) {
            char *script = strtok_r(NULL, " \t", &save), *output = strtok_r(NULL, " \t", &save);
            if (script == NULL || output == NULL || g_nthreads >= MAX_THREADS)
                die(in, i, "thread SCRIPT OUTPUT");
            struct thread_job *job = malloc(sizeof *job);
            job->script = strdup(script);
            job->output = strdup(output);
            pthread_create(&g_threads[g_nthreads++], NULL, thread_main, job);
        } else if (strcmp(cmd, "join") == 0) {
            for (int k = 0; k < g_nthreads; k++)
                pthread_join(g_threads[k], NULL);
            g_nthreads = 0;
        } else if (strcmp(cmd, "echo") == 0) {
            char *rest = strtok_r(NULL, "", &save);
            fprintf(in->out, "E %s\n", rest ? rest : "");
        } else if (strcmp(cmd, "work") == 0) {
            char *kb = strtok_r(NULL, " \t", &save);
            long v = kb ? strtol(kb, NULL, 10) : 0;
            free((void *)in->work_buf);
            in->work_bytes = v > 0 ? (size_t)v * 1024u : 0;
            in->work_buf = in->work_bytes ? calloc(in->work_bytes, 1) : NULL;
            if (in->work_bytes && in->work_buf == NULL)
                die(in, i, "work: out of memory");
        } else if (strcmp(cmd, "block") == 0) {
            char *b = strtok_r(NULL, " \t", &save);
            in->block = b ? atoi(b) : 1;
        } else if (strcmp(cmd, "sleep") == 0) {
            char *ms = strtok_r(NULL, " \t", &save);
            long v = ms ? strtol(ms, NULL, 10) : 0;
            struct timespec ts = {v / 1000, (v % 1000) * 1000000L};
            while (nanosleep(&ts, &ts) != 0 && errno == EINTR) {
            }
        } else if (strcmp(cmd, "lines") == 0) {
            char *path = strtok_r(NULL, "", &save);
            FILE *f = path ? fopen(path, "r") : NULL;
            long count = -1;
            if (f != NULL) {
                count = 0;
                for (int ch; (ch = fgetc(f)) != EOF;)
                    count += ch == '\n';
                fclose(f);
            }
            fprintf(in->out, "N %ld\n", count);
        } else if (strcmp(cmd, "exit") == 0) {
            char *code = strtok_r(NULL, " \t", &save);
            fflush(NULL);
            exit(code ? atoi(code) : 0);
        } else {
            die(in, i, "unknown command");
        }
    }
}

static void run_script(struct interp *in)
{
    interp_lines(in, 0, in->nlines);
    free((void *)in->work_buf);
    in->work_buf = NULL;
    in->work_bytes = 0;
    if (in->violations)
        fprintf(in->out, "VIOLATIONS %d\n", in->violations);
    fflush(in->out);
}

static void *thread_main(void *arg)
{
    struct thread_job *job = arg;
    struct interp *in = calloc(1, sizeof *in);
    in->cur = -1;
    load_script(in, job->script);
    in->out = fopen(job->output, "w");
    if (in->out == NULL) {
        fprintf(stderr, "host: cannot write %s\n", job->output);
        exit(2);
    }
    run_script(in);
    fclose(in->out);
    return NULL;
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: host LIBRARY SCRIPT OUTPUT\n");
        return 2;
    }
    g_library = argv[1];
    struct interp *in = calloc(1, sizeof *in);
    in->cur = -1;
    load_script(in, argv[2]);
    in->out = fopen(argv[3], "w");
    if (in->out == NULL) {
        fprintf(stderr, "host: cannot write %s\n", argv[3]);
        return 2;
    }
    run_script(in);
    fclose(in->out);
    return 0;
}
