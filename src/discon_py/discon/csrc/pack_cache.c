/*
 * pack_cache.c -- the pack cache: a parameter file the library loaded before starts from its pack.
 *
 * A YAML parameter file (or a ROSCO DISCON.IN) is read by Python, which costs
 * the first call ~150 ms (CPython, numpy, discon_py, the parse); a pack starts
 * in about a millisecond (pack_reader.c).  After a successful first call
 * through Python, discon_py.discon.pack_cache writes the file's pack into a
 * cache entry together with everything the load depended on; a later first
 * call of the same file, in any process, finds the entry here and opens the
 * turbine from the pack inside it, without Python.  This file only finds,
 * reads and checks entries (files and records, no control): the format, the
 * folder and the reasons for each check are documented in
 * discon_py/discon/pack_cache.py, which writes them.
 *
 * The entry of a parameter file is <folder>/<content>-<location>.dpkc:
 * <content> the SHA-256 of the file's bytes (sha256.c), <location> the first
 * 16 hex digits of the SHA-256 of its absolute spelling (the same bytes in
 * another folder read other relative table paths).  It is used only if every
 * check passes: its magic, versions (cache and pack format), lengths and
 * SHA-256 checksum; the file's absolute spelling and content hash; the
 * DISCON_PY_PYTHON it was written under; every dependency it records (the
 * files the load read, by path and SHA-256 of their bytes; files that must
 * still be absent or still be regular files; discon_py's own sources by
 * their stat identity, which tells the linked compiled step is still the one
 * the Python path would choose); and the pack's own checks (open_pack_data:
 * layout, build and table hashes, every record slot).  Anything else is a
 * miss, never an error: the caller then opens the turbine through Python as
 * if there were no cache.  DISCON_PY_PACK_CACHE = off (or 0, no, false) turns
 * the cache off; DISCON_PY_STEP set to anything but "compiled" is a miss (the
 * Python path honours it).  The pack-only library does not use the cache.
 */
#include "discon_py_internal.h"

#include <ctype.h>
#include <pwd.h>

#define ENTRY_HEAD_SIZE 72           /* discon_py.discon.pack_cache.HEAD */
#define ENTRY_DEP_SIZE 56            /* discon_py.discon.pack_cache.DEPENDENCY */
#define ENTRY_MAX_BYTES (1 << 23)
#define INPUT_MAX_BYTES (1 << 26)    /* a parameter file or a table larger than this is not looked at */

static const char ENTRY_MAGIC[8] = DISCON_PY_PACK_CACHE_MAGIC; /* 7 characters and the NUL */

struct entry_head {
    char magic[8];
    uint32_t version;
    uint32_t pack_version;
    uint32_t n_dependencies;
    uint32_t location_len;
    uint32_t source_len;
    uint32_t python_len;
    uint32_t pack_len;
    uint32_t reserved;
    unsigned char content[32];
};
_Static_assert(sizeof(struct entry_head) == ENTRY_HEAD_SIZE, "the cache entry's header is 72 bytes");

struct entry_dependency {
    uint32_t kind;
    uint32_t path_len;
    union {
        unsigned char sha256[32];
        int64_t identity[6]; /* device, inode, size, mtime_ns, ctime_ns, mode */
        unsigned char bytes[48];
    } u;
};
_Static_assert(sizeof(struct entry_dependency) == ENTRY_DEP_SIZE, "a dependency record is 56 bytes");

/* the whole content of a regular file of at most `max` bytes into *data (malloc); 0, or -1 */
static int read_whole(const char *path, long max, char **data, long *size)
{
    char why[128];
    *data = NULL;
    int fd = open_regular_file(path, O_RDONLY, why, sizeof why);
    if (fd < 0)
        return -1;
    struct stat st;
    if (fstat(fd, &st) != 0 || st.st_size > max) {
        close(fd);
        return -1;
    }
    char *buf = malloc((size_t)st.st_size + 1);
    size_t got = buf != NULL ? read_fully(fd, buf, (size_t)st.st_size) : 0;
    close(fd);
    if (buf == NULL || got != (size_t)st.st_size) {
        free(buf);
        return -1;
    }
    *data = buf;
    *size = (long)got;
    return 0;
}

static int file_sha256(const char *path, unsigned char digest[32])
{
    char *data;
    long size;
    if (read_whole(path, INPUT_MAX_BYTES, &data, &size) != 0)
        return -1;
    sha256(data, (size_t)size, digest);
    free(data);
    return 0;
}

static void hex(char *out, const unsigned char *digest, int n)
{
    for (int i = 0; i < n; i++)
        snprintf(out + 2 * i, 3, "%02x", digest[i]);
}

/* the value of an environment variable without surrounding white space, in buf; "" if unset */
static const char *trimmed_env(const char *name, char *buf, size_t size)
{
    const char *v = getenv(name);
    if (v == NULL)
        v = "";
    while (isspace((unsigned char)*v))
        v++;
    size_t n = strlen(v);
    while (n > 0 && isspace((unsigned char)v[n - 1]))
        n--;
    snprintf(buf, size, "%.*s", (int)n, v);
    return buf;
}

static const char *home_folder(void)
{
    const char *home = getenv("HOME");
    if (home != NULL && home[0] != '\0')
        return home;
    struct passwd *pw = getpwuid(getuid());
    return pw != NULL && pw->pw_dir != NULL ? pw->pw_dir : NULL;
}

/* the cache's folder (discon_py.discon.pack_cache.cache_folder): 0, or -1 when the cache is off */
static int cache_folder(char *out, size_t size)
{
    char value[4096];
    trimmed_env(DISCON_PY_PACK_CACHE_VARIABLE, value, sizeof value);
    for (const char *const *off = (const char *const[]){"off", "0", "no", "false", NULL}; *off != NULL; off++)
        if (strcasecmp(value, *off) == 0)
            return -1;
    const char *home = home_folder();
    int n;
    if (value[0] != '\0' && !(value[0] == '~' && (value[1] == '\0' || value[1] == '/')))
        n = snprintf(out, size, "%s", value);
    else if (home == NULL)
        return -1;
    else if (value[0] != '\0')
        n = snprintf(out, size, "%s%s", home, value + 1);
    else
        n = snprintf(out, size, "%s/.cache/discon_py/packs", home);
    return n > 0 && (size_t)n < size ? 0 : -1;
}

/* one recorded dependency still holds */
static int dependency_holds(const struct entry_dependency *d, const char *path)
{
    struct stat st;
    unsigned char digest[32];
    switch (d->kind) {
    case DISCON_PY_PACK_CACHE_CONTENT:
        return file_sha256(path, digest) == 0 && memcmp(digest, d->u.sha256, 32) == 0;
    case DISCON_PY_PACK_CACHE_ABSENT:
        return stat(path, &st) != 0 && (errno == ENOENT || errno == ENOTDIR || errno == ENAMETOOLONG);
    case DISCON_PY_PACK_CACHE_REGULAR:
        return stat(path, &st) == 0 && S_ISREG(st.st_mode);
    case DISCON_PY_PACK_CACHE_IDENTITY: {
        if (stat(path, &st) != 0)
            return 0;
        int64_t now[6] = {(int64_t)st.st_dev, (int64_t)st.st_ino, (int64_t)st.st_size,
                          (int64_t)st.st_mtim.tv_sec * 1000000000 + st.st_mtim.tv_nsec,
                          (int64_t)st.st_ctim.tv_sec * 1000000000 + st.st_ctim.tv_nsec, (int64_t)st.st_mode};
        return memcmp(now, d->u.identity, sizeof now) == 0;
    }
    default:
        return 0;
    }
}

/* the entry's bytes hold, and its records match this call: 1, or 0 (a miss) */
static int entry_holds(struct pack_cache_hit *hit, const char *location, const unsigned char content[32])
{
    const char *e = hit->entry;
    long size = hit->entry_size;
    if (size < ENTRY_HEAD_SIZE + 32)
        return 0;
    unsigned char digest[32];
    sha256(e, (size_t)size - 32, digest);
    if (memcmp(digest, e + size - 32, 32) != 0)
        return 0;
    struct entry_head h;
    memcpy(&h, e, sizeof h);
    if (memcmp(h.magic, ENTRY_MAGIC, sizeof h.magic) != 0 || h.version != DISCON_PY_PACK_CACHE_VERSION
        || h.pack_version != DISCON_PY_PACK_VERSION || memcmp(h.content, content, 32) != 0)
        return 0;
    uint64_t at = ENTRY_HEAD_SIZE + (uint64_t)h.location_len + h.source_len + h.python_len;
    if (at + h.pack_len + 32 > (uint64_t)size)
        return 0;
    const char *p = e + ENTRY_HEAD_SIZE;
    if (h.location_len != strlen(location) || memcmp(p, location, h.location_len) != 0)
        return 0;
    p += h.location_len;
    hit->source = strndup(p, h.source_len);
    p += h.source_len;
    const char *raw = getenv("DISCON_PY_PYTHON");
    if (h.python_len != strlen(raw != NULL ? raw : "") || memcmp(p, raw != NULL ? raw : "", h.python_len) != 0)
        return 0;
    p += h.python_len;
    for (uint32_t k = 0; k < h.n_dependencies; k++) {
        struct entry_dependency d;
        if ((uint64_t)(p - e) + ENTRY_DEP_SIZE + h.pack_len + 32 > (uint64_t)size)
            return 0;
        memcpy(&d, p, sizeof d);
        p += ENTRY_DEP_SIZE;
        if ((uint64_t)(p - e) + d.path_len + h.pack_len + 32 > (uint64_t)size || d.path_len == 0
            || d.path_len >= 4096)
            return 0;
        char path[4096];
        memcpy(path, p, d.path_len);
        path[d.path_len] = '\0';
        p += d.path_len;
        if (strlen(path) != d.path_len || !dependency_holds(&d, path))
            return 0;
    }
    if ((uint64_t)(p - e) + h.pack_len + 32 != (uint64_t)size)
        return 0;
    hit->pack = p;
    hit->pack_size = (long)h.pack_len;
    return hit->source != NULL;
}

void pack_cache_release(struct pack_cache_hit *hit)
{
    free(hit->entry);
    free(hit->source);
    memset(hit, 0, sizeof *hit);
}

int pack_cache_find(const char *parameter_file, struct pack_cache_hit *hit)
{
    memset(hit, 0, sizeof *hit);
    if (!g_pack_cache_here)
        return 0;
    char value[64];
    trimmed_env("DISCON_PY_STEP", value, sizeof value);
    if (value[0] != '\0' && strcmp(value, "compiled") != 0)
        return 0; /* the Python path honours (or refuses) it */
    char folder[4096], location[8192], name[160];
    if (cache_folder(folder, sizeof folder) != 0)
        return 0;
    /* the absolute spelling of accINFILE, as discon_py.discon.pack_cache.location spells it */
    if (parameter_file[0] == '/') {
        if (snprintf(location, sizeof location, "%s", parameter_file) >= (int)sizeof location)
            return 0;
    } else {
        char cwd[4096];
        if (getcwd(cwd, sizeof cwd) == NULL
            || snprintf(location, sizeof location, "%s/%s", cwd, parameter_file) >= (int)sizeof location)
            return 0;
    }
    unsigned char content[32], where[32];
    if (file_sha256(parameter_file, content) != 0)
        return 0;
    sha256(location, strlen(location), where);
    char content_hex[65], where_hex[17];
    hex(content_hex, content, 32);
    hex(where_hex, where, 8);
    snprintf(name, sizeof name, "%s-%s%s", content_hex, where_hex, DISCON_PY_PACK_CACHE_SUFFIX);
    char path[4096 + 200];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    if (read_whole(path, ENTRY_MAX_BYTES, &hit->entry, &hit->entry_size) != 0 || !entry_holds(hit, location, content)) {
        pack_cache_release(hit);
        return 0;
    }
    snprintf(hit->path, sizeof hit->path, "%s", path);
    return 1;
}
