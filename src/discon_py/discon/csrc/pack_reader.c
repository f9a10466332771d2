/*
 * pack_reader.c -- a turbine's parameters from a pack: read and checked here, with no Python.
 *
 * `discon-py pack FILE -o FILE.dpk` (discon_py.discon.pack) writes a parameter
 * file's validated, packed float64 record and its log layout into a small
 * binary file.  Given one in accINFILE (recognised by its magic, whatever its
 * name) the first call takes the turbine's parameters from it instead of
 * starting Python: this file reads the pack, checks its size, magic, format
 * version, lengths, checksum, the layout, build and table hashes (those of
 * this library, discon_py_tables.h) and every record slot against the
 * declarations' kinds and ranges (DISCON_PY_SLOTS), and fills the turbine's
 * description as discon_py.discon.entry.open_turbine does for a YAML file.
 * The format is documented in discon_py/discon/pack.py and docs/deployment.md.
 */
#include "discon_py_internal.h"

#define PACK_HEAD_SIZE 160 /* discon_py.discon.pack.HEAD */

struct pack_head {
    char magic[8];
    uint32_t version;
    uint32_t n_params;
    uint32_t log_decimation;
    uint32_t n_log_columns;
    uint32_t name_len;
    uint32_t source_len;
    uint32_t log_header_len;
    uint32_t reserved;
    char layout_hash[48];
    char build_hash[48];
    char tables_hash[24];
};
_Static_assert(sizeof(struct pack_head) == PACK_HEAD_SIZE, "the pack header is 160 bytes");

static const char PACK_MAGIC[8] = DISCON_PY_PACK_MAGIC; /* 7 characters and the NUL */

static uint64_t fnv1a(const void *data, size_t n)
{
    const unsigned char *p = data;
    uint64_t h = 14695981039346656037ull;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

/* the first 8 bytes of a readable regular file are a pack's magic; 0 otherwise (or unreadable) */
int is_pack_file(const char *path)
{
    char why[128];
    int fd = open_regular_file(path, O_RDONLY, why, sizeof why);
    if (fd < 0)
        return 0;
    char head[8];
    ssize_t n;
    do
        n = read(fd, head, sizeof head);
    while (n < 0 && errno == EINTR);
    close(fd);
    return n == (ssize_t)sizeof head && memcmp(head, PACK_MAGIC, sizeof head) == 0;
}

/* the text of a hash field (NUL-padded, not necessarily NUL-terminated) */
static void hash_text(char *out, size_t out_size, const char *field, size_t field_size)
{
    size_t n = strnlen(field, field_size);
    snprintf(out, out_size, "%.*s", (int)n, field);
}

static void range_text(char *out, size_t size, const struct discon_py_slot *s)
{
    char lo[32], hi[32];
    if (isinf(s->minimum))
        snprintf(lo, sizeof lo, "-inf");
    else
        snprintf(lo, sizeof lo, "%.9g", s->minimum);
    if (isinf(s->maximum))
        snprintf(hi, sizeof hi, "inf");
    else
        snprintf(hi, sizeof hi, "%.9g", s->maximum);
    snprintf(out, size, "%s%s, %s%s", s->exclusive_minimum || isinf(s->minimum) ? "(" : "[", lo, hi,
             isinf(s->maximum) ? ")" : "]");
}

static int in_range(const struct discon_py_slot *s, double x)
{
    if (x < s->minimum || x > s->maximum)
        return 0;
    return !(s->exclusive_minimum && x == s->minimum);
}

static int is_integer(double x) { return isfinite(x) && x == floor(x); }

/* every slot of the record as the declarations allow it; 0, or -1 with the key and reason in why */
static int check_record(const double *r, char *why, size_t size)
{
    char range[96];
    for (int i = 0; i < DISCON_PY_N_SLOTS; i++) {
        const struct discon_py_slot *s = &DISCON_PY_SLOTS[i];
        const double *v = r + s->offset;
        double x = v[0];
        switch (s->kind) {
        case 0: /* float */
        case 1: /* int */
            if (!isfinite(x) || (s->kind == 1 && !is_integer(x))) {
                snprintf(why, size, "%s = %.17g: expected %s", s->key, x, s->kind == 1 ? "an integer" : "a finite number");
                return -1;
            }
            if (!in_range(s, x)) {
                range_text(range, sizeof range, s);
                snprintf(why, size, "%s = %.17g: expected a number in %s", s->key, x, range);
                return -1;
            }
            break;
        case 2: /* bool */
            if (x != 0.0 && x != 1.0) {
                snprintf(why, size, "%s = %.17g: expected 0 or 1 (false or true)", s->key, x);
                return -1;
            }
            break;
        case 3: /* enum: the index of the choice */
            if (!is_integer(x) || x < 0 || x >= s->n_choices) {
                snprintf(why, size, "%s = %.17g: expected the index of one of its %d choices", s->key, x,
                         s->n_choices);
                return -1;
            }
            break;
        case 4: { /* array: the count, then the values */
            if (!is_integer(x) || x < 0 || x > s->capacity) {
                snprintf(why, size, "%s: count %.17g: expected an integer in [0, %d]", s->key, x, s->capacity);
                return -1;
            }
            int n = (int)x;
            for (int k = 1; k < s->size; k++) {
                if (!isfinite(v[k]) || (k <= n && !in_range(s, v[k]))) {
                    int bounded = k <= n && !(isinf(s->minimum) && isinf(s->maximum));
                    range_text(range, sizeof range, s);
                    snprintf(why, size, "%s[%d] = %.17g: expected a finite number%s%s", s->key, k - 1, v[k],
                             bounded ? " in " : "", bounded ? range : "");
                    return -1;
                }
                if (s->increasing && k >= 2 && k <= n && !(v[k] > v[k - 1])) {
                    snprintf(why, size, "%s[%d] = %.17g: expected strictly increasing values (> %.17g)", s->key,
                             k - 1, v[k], v[k - 1]);
                    return -1;
                }
            }
            break;
        }
        default: /* derived quantities and the rotor table: finite */
            for (int k = 0; k < s->size; k++)
                if (!isfinite(v[k])) {
                    if (s->size > 1)
                        snprintf(why, size, "%s slot %d = %.17g: expected a finite number", s->key, k, v[k]);
                    else
                        snprintf(why, size, "%s = %.17g: expected a finite number", s->key, v[k]);
                    return -1;
                }
        }
    }
    return 0;
}

void free_pack(struct pack_memory *m)
{
    free(m->params);
    free(m->state);
    free(m->log_columns);
    free(m->log_header);
    free(m->log_path);
    free(m->parameter_file);
    free(m->source);
    memset(m, 0, sizeof *m);
}

#define REFUSE(...)                                                                                               \
    do {                                                                                                          \
        int n_ = snprintf(err, err_size, "%s: refused: ", path);                                                 \
        if (n_ >= 0 && (size_t)n_ < err_size)                                                                     \
            snprintf(err + n_, err_size - (size_t)n_, __VA_ARGS__);                                               \
        goto refused;                                                                                             \
    } while (0)

int open_pack(const char *path, const char *root, struct discon_py_turbine *info, struct pack_memory *m,
              char *err, size_t err_size)
{
    memset(m, 0, sizeof *m);
    char *data = NULL;
    char *resolved = NULL;
    char why[128];
    int fd = open_regular_file(path, O_RDONLY, why, sizeof why);
    if (fd < 0)
        REFUSE("cannot read the pack: %s", why);
    struct stat st;
    long size = fstat(fd, &st) == 0 ? (long)st.st_size : -1;
    if (size < PACK_HEAD_SIZE + 8 || size > DISCON_PY_PACK_MAX_BYTES) {
        close(fd);
        REFUSE("%ld bytes: a discon_py pack has between %d and %d bytes", size, PACK_HEAD_SIZE + 8,
               DISCON_PY_PACK_MAX_BYTES);
    }
    data = malloc((size_t)size);
    size_t got = data != NULL ? read_fully(fd, data, (size_t)size) : 0;
    close(fd);
    if (data == NULL)
        REFUSE("out of memory");
    if (got != (size_t)size)
        REFUSE("read %zu of its %ld bytes", got, size);
    resolved = realpath(path, NULL);
    int rc = open_pack_data(path, data, size, root, resolved != NULL ? resolved : path, info, m, err, err_size);
    free(resolved);
    free(data);
    return rc;
refused:
    free(data);
    free_pack(m);
    return -1;
}

#undef REFUSE
#define REFUSE(...)                                                                                               \
    do {                                                                                                          \
        int n_ = snprintf(err, err_size, "%s: refused: ", label);                                                \
        if (n_ >= 0 && (size_t)n_ < err_size)                                                                     \
            snprintf(err + n_, err_size - (size_t)n_, __VA_ARGS__);                                               \
        goto refused;                                                                                             \
    } while (0)

/* the checks and the turbine's description of a pack's bytes (a pack file's, or a pack cache entry's, whose
   parameter file is the YAML file or DISCON.IN it was made from): the same for both */
int open_pack_data(const char *label, const char *data, long size, const char *root, const char *parameter_file,
                   struct discon_py_turbine *info, struct pack_memory *m, char *err, size_t err_size)
{
    memset(m, 0, sizeof *m);
    char why[128];
    if (size < PACK_HEAD_SIZE + 8 || size > DISCON_PY_PACK_MAX_BYTES)
        REFUSE("%ld bytes: a discon_py pack has between %d and %d bytes", size, PACK_HEAD_SIZE + 8,
               DISCON_PY_PACK_MAX_BYTES);
    struct pack_head h;
    memcpy(&h, data, sizeof h);
    if (memcmp(h.magic, PACK_MAGIC, sizeof h.magic) != 0)
        REFUSE("not a discon_py pack (its first bytes are not the magic \"%s\"): write it with "
               "`discon-py pack FILE -o FILE.dpk`", DISCON_PY_PACK_MAGIC);
    if (h.version != DISCON_PY_PACK_VERSION)
        REFUSE("pack format version %u, this library reads version %d: write the pack again with the discon-py "
               "this library was built from", h.version, DISCON_PY_PACK_VERSION);
    uint64_t need = PACK_HEAD_SIZE + (uint64_t)h.name_len + h.source_len + h.log_header_len
                    + 4ull * h.n_log_columns + 8ull * h.n_params + 8;
    if (need != (uint64_t)size)
        REFUSE("its lengths (record %u slots, %u log columns, strings %u + %u + %u bytes) make %llu bytes, the "
               "file has %ld (truncated or altered)", h.n_params, h.n_log_columns, h.name_len, h.source_len,
               h.log_header_len, (unsigned long long)need, size);
    uint64_t stored;
    memcpy(&stored, data + size - 8, 8);
    if (fnv1a(data, (size_t)size - 8) != stored)
        REFUSE("checksum mismatch (the file is corrupt or was altered): write it again with `discon-py pack`");
    char theirs[64];
    hash_text(theirs, sizeof theirs, h.layout_hash, sizeof h.layout_hash);
    if (strcmp(theirs, DISCON_PY_LAYOUT_HASH) != 0)
        REFUSE("written for another parameter and state layout (%s, this library has %s): a stale pack; write it "
               "again with the discon-py this library was built from", theirs, DISCON_PY_LAYOUT_HASH);
#if !DISCON_PY_HAS_COMPILED_STEP
    REFUSE("this library was built without a compiled step (see its .build.json), and a pack runs only on the "
           "compiled step linked into the library: rebuild it with `discon-py build` where Numba can emit it");
#endif
    hash_text(theirs, sizeof theirs, h.build_hash, sizeof h.build_hash);
    if (strcmp(theirs, DISCON_PY_COMPILED_STEP_SOURCES) != 0)
        REFUSE("written for another build of the library (sources %.16s, this library's compiled step was built "
               "from %.16s): a stale pack; write it again with the discon-py this library was built from", theirs,
               DISCON_PY_COMPILED_STEP_SOURCES);
    hash_text(theirs, sizeof theirs, h.tables_hash, sizeof h.tables_hash);
    if (strcmp(theirs, DISCON_PY_TABLES_HASH) != 0)
        REFUSE("written with other fault and signal tables (%s, this library has %s): write it again with the "
               "discon-py this library was built from", theirs, DISCON_PY_TABLES_HASH);
    if (h.n_params != DISCON_PY_RECORD_SIZE)
        REFUSE("a record of %u slots, this library's has %d", h.n_params, DISCON_PY_RECORD_SIZE);
    if (h.log_decimation > 0 && (h.n_log_columns < 1 || h.n_log_columns > DISCON_PY_IO_SIZE))
        REFUSE("%u log columns: expected 1 to %d", h.n_log_columns, DISCON_PY_IO_SIZE);
    if (h.log_decimation > (1u << 30))
        REFUSE("log decimation %u: expected at most %u", h.log_decimation, 1u << 30);

    const char *p = data + PACK_HEAD_SIZE;
    p += h.name_len; /* the turbine's name: for people reading the file */
    const char *source = p;
    p += h.source_len;
    const char *header = p;
    p += h.log_header_len;
    m->log_columns = malloc(4 * (size_t)(h.n_log_columns ? h.n_log_columns : 1));
    m->params = malloc(8 * (size_t)h.n_params);
    m->state = calloc(DISCON_PY_STATE_SIZE, sizeof(double)); /* fresh: the law initialises it on its first call */
    m->log_header = strndup(header, h.log_header_len);
    size_t root_len = strlen(root);
    m->log_path = malloc(root_len + sizeof ".discon_py.tsv");
    m->parameter_file = strdup(parameter_file);
    if (m->log_columns == NULL || m->params == NULL || m->state == NULL || m->log_header == NULL
        || m->log_path == NULL || m->parameter_file == NULL)
        REFUSE("out of memory");
    memcpy(m->log_columns, p, 4 * (size_t)h.n_log_columns);
    p += 4 * (size_t)h.n_log_columns;
    memcpy(m->params, p, 8 * (size_t)h.n_params);
    for (uint32_t k = 0; k < h.n_log_columns; k++)
        if (m->log_columns[k] < 0 || m->log_columns[k] >= DISCON_PY_IO_SIZE)
            REFUSE("log column %u is io slot %d: expected one in [0, %d)", k, (int)m->log_columns[k],
                   DISCON_PY_IO_SIZE);
    if (check_record(m->params, why, sizeof why) != 0)
        REFUSE("the record's %s (the pack of %.*s)", why, (int)(h.source_len < 400 ? h.source_len : 400), source);
    snprintf(m->log_path, root_len + sizeof ".discon_py.tsv", "%s.discon_py.tsv", root);

    info->use_compiled_step = 1;
    info->params = m->params;
    info->state = m->state;
    info->n_params = (int32_t)h.n_params;
    info->n_state = DISCON_PY_STATE_SIZE;
    info->step = NULL;
    info->step_completed = DISCON_PY_STEP_COMPLETED;
    info->io_first = DISCON_PY_IO_FIRST;
    info->io_size = DISCON_PY_IO_SIZE;
    info->io_outputs = DISCON_PY_IO_OUTPUTS;
    info->state_fault_detail = DISCON_PY_STATE_FAULT_DETAIL;
    info->output_fault_input = DISCON_PY_OUTPUT_FAULT_INPUT;
    info->log_decimation = (int32_t)h.log_decimation;
    info->log_columns_count = (int32_t)h.n_log_columns;
    info->log_columns = m->log_columns;
    info->log_header = m->log_header;
    info->log_path = m->log_path;
    info->layout_hash = DISCON_PY_LAYOUT_HASH;
    info->tables_hash = DISCON_PY_TABLES_HASH;
    info->parameter_file = m->parameter_file;
    return 0;
refused:
    free_pack(m);
    return -1;
}

/* a restart of a pack's turbine: the checkpoint's record must be the pack's, bit for bit, and its state
   finite within float32 range (the law's own bounds on the state, discon_py.law.state.check_state, need
   Python: a pack's restart checks these two); 0, or -1 with the reason in err */
int check_pack_checkpoint(const struct turbine *t, const char *path, const double *params, int n_params,
                          const double *state, int n_state, char *err, size_t err_size)
{
    if (n_params != t->info.n_params || n_state != t->info.n_state) {
        snprintf(err, err_size, "%s: refused: %d parameter and %d state slots, this turbine has %d and %d", path,
                 n_params, n_state, (int)t->info.n_params, (int)t->info.n_state);
        return -1;
    }
    for (int k = 0; k < n_params; k++)
        if (memcmp(&params[k], &t->info.params[k], sizeof(double)) != 0) {
            const char *key = "?";
            for (int i = 0; i < DISCON_PY_N_SLOTS; i++)
                if (DISCON_PY_SLOTS[i].offset <= k && k < DISCON_PY_SLOTS[i].offset + DISCON_PY_SLOTS[i].size)
                    key = DISCON_PY_SLOTS[i].key;
            snprintf(err, err_size, "%s: refused: the checkpoint's parameter %s (record slot %d) = %.17g (the pack "
                     "%s has %.17g): a restart takes the parameters of the pack, and they must be the checkpoint's",
                     path, key, k, params[k], t->parameter_file, t->info.params[k]);
            return -1;
        }
    for (int k = 0; k < n_state; k++)
        if (!(fabs(state[k]) <= 3.4028234663852886e38)) {
            snprintf(err, err_size, "%s: refused: state slot %d = %.17g: expected a finite number within float32 "
                     "range", path, k, state[k]);
            return -1;
        }
    return 0;
}
