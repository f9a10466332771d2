/*
 * fuzz_host.c -- a hostile Bladed-style host for the DISCON library (issue 18's campaign, in CI).
 *
 *     fuzz_host LIBRARY CONFIG SEED CAMPAIGNS CALLS
 *
 * Each campaign runs in a forked child that dlopens LIBRARY and makes CALLS
 * mixed calls with a fixed pseudo-random sequence (SEED + campaign) on a few
 * turbines.  Every buffer passed to DISCON (avrSWAP, avcMSG, accINFILE,
 * avcOUTNAME) is mmapped so that it ends exactly where a PROT_NONE guard page
 * begins: a read or write past it kills the child with SIGSEGV.  The sizes the
 * host states (records 49, 50, 51, 129) are honest or hostile in ways that
 * cannot make an honest library touch more than the buffer: NaN, infinities,
 * negative, fractional or huge values, or smaller than the buffer.
 *
 * The calls: healthy steps; steps with hostile values (NaN, +-Inf, +-1e30,
 * +-FLT_MAX, 1e-30, negative) on records 1-130 and 1001-1018; hostile sizes;
 * initialisations from good and hostile parameter files (CONFIG's `bad`
 * lines: unreadable, invalid, a FIFO, /dev/zero, a directory, oversized);
 * lifecycle abuse (steps before initialisation, double initialisation, -1
 * twice, -8 and -9 of turbines that do not run, -9 without a checkpoint);
 * checkpoints and restarts from them, from crafted copies (a parameter or
 * state slot set to a hostile value and the checksum recomputed, or a byte
 * flipped) and from checkpoint paths that are FIFOs or devices.
 *
 * The contract asserted after every call (a breach exits the child with
 * status 10 and a line on stdout; the parent reports the child's status or
 * signal): aviFAIL is -1, 0 or 1; with record 49 honest, avcMSG holds a NUL
 * within record 49, and is empty when aviFAIL is 0; each command record
 * (42-45, 47) is either untouched (the host puts a sentinel there before each
 * call) or finite and within the limits of the parameter file the turbine
 * runs with (CONFIG's `good` lines).
 *
 * CONFIG, one item per line:
 *   dir PATH                                    a directory for checkpoints
 *   good PATH PITCH_MIN PITCH_MAX TORQUE_MIN TORQUE_MAX SPEED   (SPEED: rated generator speed)
 *   bad PATH
 *   badck PATH                                  a checkpoint path that is not a checkpoint file
 *
 * Output: one "campaign K calls N fail F warn W ok O" line per campaign, then
 * "FUZZ OK" if every child passed; exit status 0, or 1 if any failed.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

typedef void (*discon_fn)(float *, int *, const char *, char *, char *);

#define N_RECORDS 3300
#define MSG_SIZE 8197
#define N_TURBINES 4
#define MAX_FILES 32
#define SENTINEL (-12345.5f)
#define UNKNOWN (-2) /* struct turbine's good: it may or may not run (a hostile call refused) */

struct good { char *path; double pitch_min, pitch_max, torque_min, torque_max, speed; };

static struct good g_good[MAX_FILES];
static int g_ngood;
static char *g_bad[MAX_FILES];
static int g_nbad;
static char *g_badck[MAX_FILES];
static int g_nbadck;
static char g_dir[4096] = ".";

static uint64_t g_rng;
static uint64_t rnd(void)
{
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 7;
    g_rng ^= g_rng << 17;
    return g_rng;
}
static int pick(int n) { return (int)(rnd() % (uint64_t)n); }
static double uniform(void) { return (double)(rnd() >> 11) / 9007199254740992.0; }

static long g_page;

/* size bytes ending exactly at a PROT_NONE page */
static void *guarded(size_t size)
{
    size_t pages = (size + (size_t)g_page - 1) / (size_t)g_page + 1;
    char *base = mmap(NULL, pages * (size_t)g_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (base == MAP_FAILED) {
        perror("mmap");
        exit(2);
    }
    char *guard = base + (pages - 1) * (size_t)g_page;
    if (mprotect(guard, (size_t)g_page, PROT_NONE) != 0) {
        perror("mprotect");
        exit(2);
    }
    return guard - size;
}

static void unguard(void *p, size_t size)
{
    char *guard = (char *)p + size;
    size_t pages = (size + (size_t)g_page - 1) / (size_t)g_page + 1;
    munmap(guard - (pages - 1) * (size_t)g_page, pages * (size_t)g_page);
}

/* a string in a buffer of exactly strlen + 1 bytes before a guard page */
static char *guarded_string(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = guarded(n);
    memcpy(p, s, n);
    return p;
}

struct turbine {
    float *swap;
    char *msg;
    char *infile;
    char *outname;
    int good;          /* the good file it runs with, -1 if it should not be running */
    int ck_good;       /* the good file of its last checkpoint, -1 if none */
    char ckpath[4200];
    double time;
};

static struct turbine g_t[N_TURBINES];
static discon_fn g_discon;
static int g_campaign;
static long g_calls, g_fails, g_warns, g_oks;
static int g_action, g_istatus;

static void breach(const char *what, int rec, double value, const struct turbine *t)
{
    printf("BREACH campaign %d call %ld (action %d, iStatus %d, accINFILE %s): %s (record %d = %.9g; turbine "
           "%.300s; message: %.300s)\n", g_campaign, g_calls, g_action, g_istatus, t->infile, what, rec, value,
           t->outname, t->msg);
    fflush(stdout);
    _exit(10);
}

static void set_infile(struct turbine *t, const char *path)
{
    if (t->infile != NULL)
        unguard(t->infile, strlen(t->infile) + 1);
    t->infile = guarded_string(path);
    t->swap[49] = (float)(strlen(path) + 1);
}

static void healthy_inputs(struct turbine *t)
{
    const struct good *g = &g_good[t->good >= 0 ? t->good : 0];
    float *s = t->swap;
    t->time += 0.02;
    s[1] = (float)t->time;
    s[2] = 0.02f;
    double w = g->speed * (0.9 + 0.2 * uniform());
    s[19] = (float)w;
    s[20] = (float)(w / 50.0);
    s[3] = s[32] = s[33] = (float)(0.05 + 0.05 * uniform());
    s[22] = (float)(0.5 * g->torque_max);
    s[14] = 1e6f;
    s[26] = (float)(8 + 10 * uniform());
    s[52] = s[82] = 0.0f;
    s[1004] = (float)(0.02 * (uniform() - 0.5));
    s[1010] = (float)(0.01 * (uniform() - 0.5));
    s[48] = (float)MSG_SIZE;
    s[128] = (float)N_RECORDS;
    s[50] = (float)(strlen(t->outname) + 1);
    s[49] = (float)(strlen(t->infile) + 1);
}

/* the good file a path names, -1 if none */
static int good_index(const char *path)
{
    for (int i = 0; i < g_ngood; i++)
        if (strcmp(g_good[i].path, path) == 0)
            return i;
    return -1;
}

static float hostile_value(void)
{
    static const float values[] = {NAN, INFINITY, -INFINITY, 1e30f, -1e30f, FLT_MAX, -FLT_MAX, 1e-30f, -1.0f,
                                   0.0f, 3.5f, 1e9f, -7.0f, 1e7f};
    return values[pick((int)(sizeof values / sizeof values[0]))];
}

/* a hostile size record value the library must refuse, or an honest smaller one */
static float hostile_size(int rec)
{
    switch (pick(6)) {
    case 0: return NAN;
    case 1: return -5.0f;
    case 2: return 12.5f;
    case 3: return rec == 129 ? 3e7f : 3e6f;   /* beyond MAX_RECORDS / MAX_STRING: refused */
    case 4: return INFINITY;
    default:                                  /* smaller than the buffer: honest enough */
        if (rec == 49)
            return (float)(1 + pick(MSG_SIZE));
        if (rec == 129)
            return (float)(1 + pick(N_RECORDS));
        return (float)(1 + pick(300));
    }
}

static int one_call(struct turbine *t, int istatus)
{
    float *s = t->swap;
    s[0] = (float)istatus;
    g_istatus = istatus;
    static const int commands[] = {42, 43, 44, 45, 47};
    for (size_t k = 0; k < 5; k++)
        s[commands[k] - 1] = SENTINEL;
    float msg_size = s[48];
    memset(t->msg, 0xA5, MSG_SIZE);
    int fail = 12345;
    g_discon(s, &fail, t->infile, t->outname, t->msg);
    g_calls++;
    if (fail != -1 && fail != 0 && fail != 1)
        breach("aviFAIL not in {-1, 0, 1}", 0, fail, t);
    g_fails += fail == -1;
    g_warns += fail == 1;
    g_oks += fail == 0;
    if (msg_size == msg_size && msg_size >= 1 && msg_size <= MSG_SIZE && msg_size == floorf(msg_size)) {
        size_t limit = (size_t)msg_size;
        if (memchr(t->msg, 0, limit) == NULL)
            breach("avcMSG not NUL-terminated within record 49", 49, msg_size, t);
        if (fail == 0 && t->msg[0] != '\0')
            breach("avcMSG not empty on aviFAIL = 0", 49, msg_size, t);
        for (size_t k = limit; k < MSG_SIZE; k++)
            if ((unsigned char)t->msg[k] != 0xA5)
                breach("avcMSG written past record 49", 49, msg_size, t);
    }
    for (size_t k = 0; k < 5; k++) {
        float v = s[commands[k] - 1];
        if (v == SENTINEL)
            continue;
        if (t->good == -1)
            breach("a command written for a turbine that does not run", commands[k], v, t);
        double lo = INFINITY, hi = -INFINITY; /* the file's limits; any good file's if unknown */
        for (int i = 0; i < g_ngood; i++) {
            if (t->good != UNKNOWN && i != t->good)
                continue;
            const struct good *g = &g_good[i];
            lo = fmin(lo, commands[k] == 47 ? g->torque_min : g->pitch_min);
            hi = fmax(hi, commands[k] == 47 ? g->torque_max : g->pitch_max);
        }
        double slack = 1e-6 * (fabs(lo) + fabs(hi)) + 1e-6;
        if (!isfinite(v) || v < lo - slack || v > hi + slack)
            breach("a command non-finite or outside the parameter file's limits", commands[k], v, t);
    }
    return fail;
}

static uint64_t fnv1a(const unsigned char *p, size_t n)
{
    uint64_t h = 14695981039346656037ull;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

/* a crafted copy of the turbine's checkpoint: a slot hostile and the checksum recomputed, or a byte flipped */
static int craft_checkpoint(const struct turbine *t, char *out, size_t out_size)
{
    FILE *f = fopen(t->ckpath, "rb");
    if (f == NULL)
        return -1;
    static unsigned char buf[1 << 20];
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    if (n < 48)
        return -1;
    uint32_t n_params, n_state, hash_len, file_len;
    memcpy(&n_params, buf + 8, 4);
    memcpy(&n_state, buf + 12, 4);
    memcpy(&hash_len, buf + 16, 4);
    memcpy(&file_len, buf + 20, 4);
    size_t first = 40 + (size_t)hash_len + file_len;
    size_t slots = (size_t)n_params + n_state;
    if (first + 8 * slots + 8 != n)
        return -1;
    int mode = pick(4);
    if (mode == 0) {
        buf[pick((int)n)] ^= (unsigned char)(1 + pick(255));
    } else {
        int count = 1 + pick(3);
        for (int k = 0; k < count; k++) {
            size_t slot = mode == 1 ? (size_t)pick((int)n_params) : n_params + (size_t)pick((int)n_state);
            static const double hostile[] = {NAN, INFINITY, -INFINITY, 1e300, -1e300, 1e30, 10.0, -10.0, 1e38,
                                             4e38, 0.0, 1.0, 2.5};
            double v = hostile[pick((int)(sizeof hostile / sizeof hostile[0]))];
            memcpy(buf + first + 8 * slot, &v, 8);
        }
        uint64_t sum = fnv1a(buf, n - 8);
        memcpy(buf + n - 8, &sum, 8);
    }
    snprintf(out, out_size, "%s/crafted_%d_%ld.dll.chkp", g_dir, g_campaign, g_calls);
    f = fopen(out, "wb");
    if (f == NULL)
        return -1;
    fwrite(buf, 1, n, f);
    fclose(f);
    return 0;
}

static void campaign(const char *library, int k, long calls)
{
    g_campaign = k;
    void *h = dlopen(library, RTLD_NOW | RTLD_LOCAL);
    if (h == NULL) {
        printf("campaign %d: dlopen: %s\n", k, dlerror());
        _exit(2);
    }
    g_discon = (discon_fn)dlsym(h, "DISCON");
    if (g_discon == NULL)
        _exit(2);
    for (int i = 0; i < N_TURBINES; i++) {
        struct turbine *t = &g_t[i];
        memset(t, 0, sizeof *t);
        t->swap = guarded(sizeof(float) * N_RECORDS);
        memset(t->swap, 0, sizeof(float) * N_RECORDS);
        t->msg = guarded(MSG_SIZE);
        char name[8192];
        if (i == 3) { /* a long root */
            char longname[2600];
            memset(longname, 'x', sizeof longname - 1);
            longname[sizeof longname - 1] = '\0';
            snprintf(name, sizeof name, "%s/f%d_%s.SrvD", g_dir, k, longname);
        } else {
            snprintf(name, sizeof name, "%s/f%d_%d.SrvD", g_dir, k, i);
        }
        t->outname = guarded_string(name);
        t->good = t->ck_good = -1;
        set_infile(t, g_good[0].path);
        healthy_inputs(t);
    }
    for (long c = 0; c < calls; c++) {
        struct turbine *t = &g_t[pick(N_TURBINES)];
        int action = pick(100);
        g_action = action;
        if (action < 45) {                               /* a healthy step */
            healthy_inputs(t);
            one_call(t, 1);
        } else if (action < 60) {                        /* hostile record values */
            healthy_inputs(t);
            int n = 1 + pick(3);
            for (int j = 0; j < n; j++) {
                int rec = pick(4) == 0 ? 1001 + pick(18) : 1 + pick(130);
                if (rec == 49 || rec == 50 || rec == 51 || rec == 129)
                    t->swap[rec - 1] = hostile_size(rec);
                else
                    t->swap[rec - 1] = hostile_value();
            }
            int istatus = t->swap[0] == t->swap[0] && fabsf(t->swap[0]) < 10 ? (int)t->swap[0] : 1;
            if (pick(2))
                istatus = 1;
            if (istatus == -8 || istatus == -9)
                istatus = 1;
            int was = t->good;
            if (istatus == 0) /* a hostile iStatus 0 opens the turbine from its current accINFILE */
                t->good = good_index(t->infile) >= 0 ? good_index(t->infile) : UNKNOWN;
            int fail = one_call(t, istatus);
            if ((istatus == 0 || istatus == -1) && fail != 0)
                t->good = UNKNOWN; /* refused before or after it (re)opened or closed the turbine */
            else if (istatus == -1)
                t->good = -1;
            (void)was;
        } else if (action < 72) {                        /* initialisation, good or hostile file */
            int bad = g_nbad > 0 && pick(3) == 0;
            int which = bad ? pick(g_nbad) : pick(g_ngood);
            set_infile(t, bad ? g_bad[which] : g_good[which].path);
            t->time = 0;
            healthy_inputs(t);
            if (!bad)
                t->good = which; /* the limits to hold it to (before the call: it may step) */
            int fail = one_call(t, 0);
            t->good = !bad && fail != -1 ? which : -1;
        } else if (action < 80) {                        /* the final call (also twice, or of nothing) */
            healthy_inputs(t);
            one_call(t, -1);
            t->good = -1;
        } else if (action < 87) {                        /* a checkpoint */
            snprintf(t->ckpath, sizeof t->ckpath, "%s/ck_%d_%ld.dll.chkp", g_dir, k, c);
            set_infile(t, t->ckpath);
            healthy_inputs(t);
            int fail = one_call(t, -8);
            if (fail == 0)
                t->ck_good = t->good; /* UNKNOWN stays unknown */
            else
                t->ckpath[0] = '\0';
        } else {                                         /* a restart: own, crafted, missing, hostile path */
            char path[4300];
            int kind = pick(4);
            int crafted = 0;
            if (kind == 0 && t->ckpath[0])
                snprintf(path, sizeof path, "%s", t->ckpath);
            else if (kind == 1 && t->ckpath[0] && craft_checkpoint(t, path, sizeof path) == 0)
                crafted = 1;
            else if (kind == 2 && g_nbadck > 0)
                snprintf(path, sizeof path, "%s", g_badck[pick(g_nbadck)]);
            else
                snprintf(path, sizeof path, "%s/missing_%d.dll.chkp", g_dir, k);
            set_infile(t, path);
            healthy_inputs(t);
            int was = t->good;
            int from = (kind == 0 || crafted) ? t->ck_good : -1;
            t->good = from != -1 ? from : was; /* a restart in place keeps the running parameters */
            int fail = one_call(t, -9);
            if (fail == -1)
                t->good = was; /* refused: a running turbine runs on, a new one did not start */
            if (fail == -1 && was == -1)
                t->good = -1;
            (void)crafted;
        }
        if (strstr(t->infile, ".chkp") != NULL)
            set_infile(t, g_good[t->good >= 0 ? t->good : 0].path);
    }
    printf("campaign %d calls %ld fail %ld warn %ld ok %ld\n", k, g_calls, g_fails, g_warns, g_oks);
    fflush(stdout);
    _exit(0);
}

static void read_config(const char *path)
{
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        perror(path);
        exit(2);
    }
    char line[8192];
    while (fgets(line, sizeof line, f) != NULL) {
        line[strcspn(line, "\r\n")] = '\0';
        char word[16], arg[4096];
        if (sscanf(line, "%15s %4095s", word, arg) != 2)
            continue;
        if (strcmp(word, "dir") == 0) {
            snprintf(g_dir, sizeof g_dir, "%s", arg);
        } else if (strcmp(word, "good") == 0 && g_ngood < MAX_FILES) {
            struct good *g = &g_good[g_ngood];
            char p[4096];
            if (sscanf(line, "%*s %4095s %lf %lf %lf %lf %lf", p, &g->pitch_min, &g->pitch_max, &g->torque_min,
                       &g->torque_max, &g->speed) == 6) {
                g->path = strdup(p);
                g_ngood++;
            }
        } else if (strcmp(word, "bad") == 0 && g_nbad < MAX_FILES) {
            g_bad[g_nbad++] = strdup(arg);
        } else if (strcmp(word, "badck") == 0 && g_nbadck < MAX_FILES) {
            g_badck[g_nbadck++] = strdup(arg);
        }
    }
    fclose(f);
    if (g_ngood == 0) {
        fprintf(stderr, "%s: no good parameter file\n", path);
        exit(2);
    }
}

int main(int argc, char **argv)
{
    if (argc != 6) {
        fprintf(stderr, "usage: fuzz_host LIBRARY CONFIG SEED CAMPAIGNS CALLS\n");
        return 2;
    }
    g_page = sysconf(_SC_PAGESIZE);
    read_config(argv[2]);
    uint64_t seed = strtoull(argv[3], NULL, 10);
    int campaigns = atoi(argv[4]);
    long calls = atol(argv[5]);
    int failed = 0;
    for (int k = 0; k < campaigns; k++) {
        fflush(stdout);
        pid_t pid = fork();
        if (pid < 0) {
            perror("fork");
            return 2;
        }
        if (pid == 0) {
            g_rng = (seed + 1) * 0x9E3779B97F4A7C15ull + (uint64_t)k * 0xBF58476D1CE4E5B9ull;
            if (g_rng == 0)
                g_rng = 1;
            campaign(argv[1], k, calls);
        }
        int status = 0;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        if (WIFSIGNALED(status)) {
            printf("campaign %d: killed by signal %d (%s)\n", k, WTERMSIG(status), strsignal(WTERMSIG(status)));
            failed = 1;
        } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            printf("campaign %d: exit status %d\n", k, WIFEXITED(status) ? WEXITSTATUS(status) : -1);
            failed = 1;
        }
    }
    if (!failed)
        printf("FUZZ OK\n");
    return failed;
}
