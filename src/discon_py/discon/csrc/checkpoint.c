/*
 * checkpoint.c -- checkpoint files (iStatus -8 writes one, -9 restores it).
 *
 * A checkpoint holds a turbine's parameter record and state, the layout hash
 * they were written with, the parameter file they came from, the call count
 * and the last fault code: a header (struct checkpoint_head), the layout hash,
 * the parameter file's path, the record, the state, then an FNV-1a checksum
 * of everything before it.  The file is named by OpenFAST
 * ("<CheckpointRoot>.dll.chkp" in accINFILE) or <root>.discon_py.chkp.
 */
#include "discon_py_internal.h"

static const char CHECKPOINT_MAGIC[8] = {'D', 'P', 'Y', 'C', 'H', 'K', 'P', '1'};

static uint64_t fnv1a(const void *data, size_t n, uint64_t h)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

/* open(path, flags) of a regular file only, without blocking on a FIFO or a device (O_NONBLOCK,
   cleared once the file is known to be regular); -1 with the reason in why */
int open_regular_file(const char *path, int flags, char *why, size_t why_size)
{
    int fd = open(path, flags | O_NONBLOCK | O_CLOEXEC, 0666);
    if (fd < 0) {
        snprintf(why, why_size, "%s", strerror(errno));
        return -1;
    }
    struct stat st;
    if (fstat(fd, &st) != 0) {
        snprintf(why, why_size, "%s", strerror(errno));
        close(fd);
        return -1;
    }
    if (!S_ISREG(st.st_mode)) {
        snprintf(why, why_size, "not a regular file (%s)", S_ISDIR(st.st_mode) ? "a directory"
                 : S_ISFIFO(st.st_mode) ? "a FIFO" : S_ISCHR(st.st_mode) ? "a character device"
                 : S_ISBLK(st.st_mode) ? "a block device" : S_ISSOCK(st.st_mode) ? "a socket" : "not a file");
        close(fd);
        return -1;
    }
    fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    return fd;
}

size_t read_fully(int fd, void *buffer, size_t size)
{
    size_t got = 0;
    while (got < size) {
        ssize_t n = read(fd, (char *)buffer + got, size - got);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        got += (size_t)n;
    }
    return got;
}

int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcmp(s + n - m, suffix) == 0;
}

/* OpenFAST passes "<CheckpointRoot>.dll.chkp" in accINFILE for -8/-9: use it;
   other hosts pass the parameter file, and the checkpoint is <root>.discon_py.chkp */
char *checkpoint_path(const struct turbine *t, const char *infile)
{
    if (ends_with(infile, ".chkp"))
        return strdup(infile);
    size_t n = t->root_len + sizeof ".discon_py.chkp";
    char *p = malloc(n);
    if (p != NULL)
        snprintf(p, n, "%s.discon_py.chkp", t->root);
    return p;
}

int write_checkpoint(struct turbine *t, const char *path, char *err, size_t err_size)
{
    /* the last call's io vector (the held commands of a restart's first bad call) goes into the state */
    if (t->last_io != t->io)
        memcpy(t->io, t->last_io, sizeof(double) * (size_t)t->info.io_size);
    struct checkpoint_head h;
    memset(&h, 0, sizeof h);
    memcpy(h.magic, CHECKPOINT_MAGIC, sizeof h.magic);
    h.n_params = (uint32_t)t->info.n_params;
    h.n_state = (uint32_t)t->info.n_state;
    h.layout_hash_len = (uint32_t)strlen(t->info.layout_hash);
    h.parameter_file_len = (uint32_t)strlen(t->parameter_file);
    h.calls = t->calls;
    h.last_code = t->last_code;
    size_t tmp_len = strlen(path) + 16;
    char *tmp = malloc(tmp_len);
    if (tmp == NULL) {
        snprintf(err, err_size, "%s: out of memory", path);
        return -1;
    }
    snprintf(tmp, tmp_len, "%s.tmp", path);
    char why[128];
    int fd = open_regular_file(tmp, O_WRONLY | O_CREAT | O_TRUNC, why, sizeof why);
    FILE *f = fd >= 0 ? fdopen(fd, "wb") : NULL;
    if (f == NULL) {
        snprintf(err, err_size, "%s: cannot write the checkpoint: %s", tmp, fd >= 0 ? strerror(errno) : why);
        if (fd >= 0)
            close(fd);
        free(tmp);
        return -1;
    }
    uint64_t sum = 14695981039346656037ull;
    const void *parts[] = {&h, t->info.layout_hash, t->parameter_file, t->info.params, t->info.state};
    size_t sizes[] = {sizeof h, h.layout_hash_len, h.parameter_file_len, sizeof(double) * h.n_params,
                      sizeof(double) * h.n_state};
    int bad = 0;
    for (size_t i = 0; i < 5; i++) {
        bad |= fwrite(parts[i], 1, sizes[i], f) != sizes[i];
        sum = fnv1a(parts[i], sizes[i], sum);
    }
    bad |= fwrite(&sum, 1, sizeof sum, f) != sizeof sum;
    bad |= fclose(f) != 0;
    if (bad || rename(tmp, path) != 0) {
        snprintf(err, err_size, "%s: cannot write the checkpoint: %s", path, strerror(errno));
        remove(tmp);
        free(tmp);
        return -1;
    }
    free(tmp);
    return 0;
}

int read_checkpoint(const char *path, struct checkpoint *ck, char *err, size_t err_size)
{
    memset(ck, 0, sizeof *ck);
    /* a regular file of at most CHECKPOINT_MAX_BYTES: opened without blocking (a FIFO without a
       writer would block the open), never read past the cap (/dev/zero is endless) */
    char why[128];
    int fd = open_regular_file(path, O_RDONLY, why, sizeof why);
    if (fd < 0) {
        snprintf(err, err_size, "%s: cannot read the checkpoint: %s", path, why);
        return -1;
    }
    struct stat st;
    long size = fstat(fd, &st) == 0 ? (long)st.st_size : -1;
    if (size < (long)(sizeof(struct checkpoint_head) + sizeof(uint64_t)) || size > CHECKPOINT_MAX_BYTES) {
        close(fd);
        snprintf(err, err_size, "%s: not a discon_py checkpoint (%ld bytes; at most %d)", path, size,
                 CHECKPOINT_MAX_BYTES);
        return -1;
    }
    ck->buffer = malloc((size_t)size);
    size_t got = ck->buffer != NULL ? read_fully(fd, ck->buffer, (size_t)size) : 0;
    close(fd);
    if (ck->buffer == NULL || got != (size_t)size) {
        free(ck->buffer);
        ck->buffer = NULL;
        snprintf(err, err_size, "%s: cannot read the checkpoint", path);
        return -1;
    }
    memcpy(&ck->head, ck->buffer, sizeof ck->head);
    const struct checkpoint_head *h = &ck->head;
    uint64_t need = sizeof *h + (uint64_t)h->layout_hash_len + h->parameter_file_len
                    + sizeof(double) * ((uint64_t)h->n_params + h->n_state) + sizeof(uint64_t);
    uint64_t stored;
    if (memcmp(h->magic, CHECKPOINT_MAGIC, sizeof h->magic) != 0 || need != (uint64_t)size) {
        snprintf(err, err_size, "%s: not a discon_py checkpoint (bad header or size)", path);
        goto bad;
    }
    memcpy(&stored, ck->buffer + size - sizeof stored, sizeof stored);
    if (fnv1a(ck->buffer, (size_t)size - sizeof stored, 14695981039346656037ull) != stored) {
        snprintf(err, err_size, "%s: the checkpoint is corrupt (checksum mismatch)", path);
        goto bad;
    }
    char *p = ck->buffer + sizeof *h;
    ck->layout_hash = strndup(p, h->layout_hash_len);
    p += h->layout_hash_len;
    ck->parameter_file = strndup(p, h->parameter_file_len);
    p += h->parameter_file_len;
    ck->params = malloc(sizeof(double) * (h->n_params ? h->n_params : 1));
    ck->state = malloc(sizeof(double) * (h->n_state ? h->n_state : 1));
    if (ck->layout_hash == NULL || ck->parameter_file == NULL || ck->params == NULL || ck->state == NULL) {
        snprintf(err, err_size, "%s: out of memory", path);
        goto bad;
    }
    memcpy(ck->params, p, sizeof(double) * h->n_params);
    p += sizeof(double) * h->n_params;
    memcpy(ck->state, p, sizeof(double) * h->n_state);
    return 0;
bad:
    free(ck->buffer);
    free(ck->layout_hash);
    free(ck->parameter_file);
    free(ck->params);
    free(ck->state);
    memset(ck, 0, sizeof *ck);
    return -1;
}

void free_checkpoint(struct checkpoint *ck)
{
    free(ck->buffer);
    free(ck->layout_hash);
    free(ck->parameter_file);
    free(ck->params);
    free(ck->state);
}
