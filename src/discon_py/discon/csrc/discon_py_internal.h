/*
 * discon_py_internal.h -- what the C files of the DISCON library share.
 *
 * The library is one shared object built by cffi (discon_py.discon.build)
 * from these files; its pack-only form, libdiscon_py_pack.so, is built from
 * the same files with python_absent.c in place of python_start.c and of
 * cffi's embedding, and links no Python at all:
 *
 *   discon_shim.c     the DISCON entry point, its record checks and messages,
 *                     the hot path (the lock-free turbine look-up, the step, the
 *                     log row handed to the writer) and the slow path of the
 *                     other iStatus values
 *   python_start.c    finding the Python to start and starting it (on the first call that
 *                     needs it); the permanent start-up error
 *   python_absent.c   (the pack-only library) the same functions without Python: a file that
 *                     is not a pack is refused, saying what to do
 *   registry.c        the turbines by avcOUTNAME root: registering, opening
 *                     (through Python) and releasing them
 *   checkpoint.c      writing and reading checkpoint files (iStatus -8, -9)
 *   log_writer.c      the log file of a turbine and its writer thread
 *   pack_reader.c     a turbine's parameters from a pack (`discon-py pack`), read and checked without Python
 *   pack_cache.c      the pack cache: the entry of a parameter file loaded before, found and checked
 *   sha256.c          SHA-256 (FIPS 180-4), the pack cache's key and file checks
 *   numba_runtime.c   (linked with the compiled step only) Numba runtime stand-ins
 *
 * Everything declared here is internal: the library exports DISCON and the
 * functions cffi's embedding defines, nothing else.
 */
#ifndef DISCON_PY_INTERNAL_H
#define DISCON_PY_INTERNAL_H

#ifndef _GNU_SOURCE
#define _GNU_SOURCE /* dladdr, __fpurge (Python.h defined it before the pack-only library, which has none) */
#endif

#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdio_ext.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

#include "discon_py_tables.h" /* generated from discon_py.law.faults and discon_py.law.signals */

#pragma GCC visibility push(hidden)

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
#define LOG_MAX_BYTES_DEFAULT (1LL << 30) /* a log file's size cap (DISCON_PY_LOG_MAX_BYTES), log_writer.c */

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

/* filled by discon_py.discon.entry.open_turbine; discon_py.discon.build hands this very declaration to cffi */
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


/* the memory of a turbine whose parameters come from a pack (pack_reader.c): owned by the shim */
struct pack_memory {
    double *params;
    double *state;
    int32_t *log_columns;
    char *log_header;
    char *log_path;
    char *parameter_file;
    char *source;       /* a cached turbine's: the parameter file as its load named it (restart messages) */
};

/* ------------------------------------------------------------------ state */

enum { T_EMPTY = 0, T_ACTIVE = 1, T_FAILED = 2, T_CLOSED = 3 };

struct turbine {
    _Atomic int status;
    /* immutable once published */
    char *outname;
    size_t outname_len;
    char *root;
    size_t root_len;
    int slot;                      /* its slot in g_slots */
    /* written under g_lock before status is set to T_ACTIVE */
    const float *owner;            /* the avrSWAP array it was initialised with */
    struct discon_py_turbine info;
    discon_step_fn step;
    struct log_writer *log;
    double *io;                    /* the io vector's home in the state (info.io_first) */
    double *last_io;               /* the last call's io vector: io, or a row of log's ring */
    char *parameter_file;
    int from_pack;                 /* its parameters came from a pack: no Python serves it */
    int from_cache;                /* that pack was the pack cache's entry of its parameter file (pack_cache.c) */
    struct pack_memory pack;
    /* written by the turbine's own calls */
    int64_t calls;
    int64_t log_countdown;         /* calls until the next log row (1: this one) */
    int32_t last_code;
    char failure[STARTUP_ERROR_SIZE]; /* message of a failed initialisation */
};

/* the registry of turbines (registry.c): slots [0, g_count) may hold a turbine; the hot path reads
   them without a lock (a turbine only through a slot whose owner is the call's avrSWAP), every
   change takes g_lock */
struct registry_slot {
    const float *_Atomic owner;          /* the avrSWAP array of the running turbine, NULL if none */
    struct turbine *_Atomic turbine;     /* NULL: a free slot */
};
extern pthread_mutex_t g_lock;
extern struct registry_slot g_slots[MAX_TURBINES];
extern _Atomic int g_count;

/* Python (python_start.c) */
enum { PY_NONE = 0, PY_EMBEDDED = 1, PY_ATTACHED = 2 };
extern int g_python_mode;
extern char g_python_program[4096];
extern const char *g_python_source;
extern char g_startup_error[STARTUP_ERROR_SIZE]; /* non-empty: permanent failure */
extern _Atomic int g_startup_failed;    /* Python cannot serve a turbine: permanent (packs still run) */
extern const int g_pack_cache_here;     /* 1: this library uses the pack cache (0: the pack-only library) */
void startup_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* under g_lock, before the first call into Python for `parameter_file`: 0, or -1 with the reason in err
   (python_start.c: the permanent start-up error; python_absent.c: this library has no Python) */
int start_python(const char *parameter_file, char *err, size_t err_size);
void extend_python_path(void);          /* under g_lock, after start_python: _cffi_backend's path */

/* ------------------------------------------------------------------ one DISCON call */

struct call {
    float *avrSWAP;
    int *aviFAIL;
    char *msg;
    size_t msg_cap;               /* bytes of avcMSG we may write, NUL included (0: none) */
    const char *root;             /* for message prefixes (may be NULL) */
};

/* an integer-valued float in [lo, hi] */
static inline int is_count(float v, double lo, double hi)
{
    return v == v && v >= lo && v <= hi && (double)v == floor((double)v);
}

/* ------------------------------------------------------------------ the log (log_writer.c) */

struct log_writer {
    FILE *file;
    char *path;
    char *header;                 /* the two header lines, written again at each rotation */
    int64_t max_bytes;            /* the file's size cap (0: none), DISCON_PY_LOG_MAX_BYTES */
    int64_t bytes;                /* the writer's count of the file's bytes */
    int rotations;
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

struct log_writer *log_open(const struct discon_py_turbine *info, int append, char *err, size_t err_size);
void log_stop(struct log_writer *w);
int log_close(struct log_writer *w);
void log_writer_wake(struct log_writer *w);
void sleep_ns(long ns);
int cpu_has_prefetchw(void);

/* ------------------------------------------------------------------ turbines (registry.c, under g_lock) */

struct turbine *find_root(const char *root, size_t len);
size_t root_length(const char *outname, size_t len);
struct turbine *get_or_create(const char *outname, size_t len);
void activate_turbine(struct turbine *t);
void deactivate_turbine(struct turbine *t, int status);
void free_turbine(struct turbine *t);
void remember_failure(const char *root, const char *message);
const char *remembered_failure(const char *root, size_t len, const char **stored);
void forget_failure(const char *root, size_t len);

/* at most this much of a root (or another unbounded host string) is quoted in a message:
   printf("%.*s%s", QUOTED(s)) */
#define QUOTE_MAX 200
#define QUOTED(s) QUOTE_MAX, (s), (strnlen((s), QUOTE_MAX + 1) > QUOTE_MAX ? "..." : "")
#define QUOTED_N(s, n) (int)((n) < QUOTE_MAX ? (n) : QUOTE_MAX), (s), ((n) > QUOTE_MAX ? "..." : "")
struct pack_cache_hit;
int open_turbine(struct turbine *t, const char *parameter_file, const float *owner, int append_log,
                 const struct pack_cache_hit *hit);
void release_turbine(struct turbine *t, char *err, size_t err_size);

/* ------------------------------------------------------------------ packs (pack_reader.c) */

int is_pack_file(const char *path);
int open_pack(const char *path, const char *root, struct discon_py_turbine *info, struct pack_memory *m,
              char *err, size_t err_size);
/* a pack's bytes (`label` names them in messages) for the parameter file `parameter_file` (a resolved path) */
int open_pack_data(const char *label, const char *data, long size, const char *root, const char *parameter_file,
                   struct discon_py_turbine *info, struct pack_memory *m, char *err, size_t err_size);
void free_pack(struct pack_memory *m);
int check_pack_checkpoint(const struct turbine *t, const char *path, const double *params, int n_params,
                          const double *state, int n_state, char *err, size_t err_size);

/* ------------------------------------------------------------------ the pack cache (pack_cache.c, sha256.c) */

struct sha256 {
    uint32_t h[8];
    uint64_t length;
    unsigned char block[64];
    size_t used;
};
void sha256_init(struct sha256 *s);
void sha256_update(struct sha256 *s, const void *data, size_t n);
void sha256_final(struct sha256 *s, unsigned char digest[32]);
void sha256(const void *data, size_t n, unsigned char digest[32]);

/* the cache entry found for a parameter file: its bytes, the pack inside them, the source it records */
struct pack_cache_hit {
    char *entry;
    long entry_size;
    const char *pack;
    long pack_size;
    char *source;
    char path[4096 + 200];
};
/* 1: `parameter_file` has a valid entry (hit filled; pack_cache_release it); 0: a miss (nothing to release) */
int pack_cache_find(const char *parameter_file, struct pack_cache_hit *hit);
void pack_cache_release(struct pack_cache_hit *hit);
/* a restart of a cached turbine: its checkpoint checked by Python as the YAML path checks it
   (registry.c); 1, or -1 with the reason in err */
int check_cached_checkpoint(const struct turbine *t, const char *path, const double *params, int n_params,
                            const double *state, int n_state, char *err, size_t err_size);

/* ------------------------------------------------------------------ checkpoints (checkpoint.c) */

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

struct checkpoint {
    struct checkpoint_head head;
    char *layout_hash;
    char *parameter_file;
    double *params;
    double *state;
    char *buffer;
};

#define CHECKPOINT_MAX_BYTES (1 << 20) /* a checkpoint holds a record and a state: about 7 kB */

int open_regular_file(const char *path, int flags, char *why, size_t why_size);
int ends_with(const char *s, const char *suffix);
size_t read_fully(int fd, void *buffer, size_t size); /* bytes read: size, or fewer on an error or end of file */
char *checkpoint_path(const struct turbine *t, const char *infile);
int write_checkpoint(struct turbine *t, const char *path, char *err, size_t err_size);
int read_checkpoint(const char *path, struct checkpoint *ck, char *err, size_t err_size);
void free_checkpoint(struct checkpoint *ck);

#pragma GCC visibility pop

/* (outside the hidden block: cffi's embedding defines and exports them) implemented in Python (cffi embedding_api, see library_build.py):
   1 ok, -1 turbine error (message set), -2 start-up error (message set),
   0 cffi's embedded start-up failed (it printed the reason on stderr) */
int discon_py_open(const char *parameter_file, const char *root, struct discon_py_turbine *turbine,
                   char *message, int message_size);
int discon_py_close(const char *root);
/* 1: the checkpoint's record is the open turbine's own and its state passes the law's checks;
   -1 refused (message set, naming the checkpoint and the key or slot) */
int discon_py_check_checkpoint(const char *root, const char *checkpoint, const double *params, int n_params,
                               const double *state, int n_state, char *message, int message_size);
/* the same for a turbine opened from the pack cache, which Python does not hold: its record and the source its
   load named are given; 1, -1 refused (message set), -2 the embedded start-up failed (message set) */
int discon_py_check_cached_checkpoint(const char *source, const char *checkpoint, const double *record,
                                      int n_record, const double *params, int n_params, const double *state,
                                      int n_state, char *message, int message_size);

#endif
