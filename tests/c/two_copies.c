/*
 * two_copies.c -- two copies of the DISCON library (two files, as FAST.Farm may load one per
 * turbine) in one process, their first calls made at the same moment from two threads: each
 * copy starts Python on its first call, so the two starts race unless serialised.
 *
 *     two_copies LIBRARY_A LIBRARY_B INFILE ROOT STEPS
 *
 * prints one line per thread: "T <k> <aviFAIL of the first call> <failed steps> <last pitch> | <message>"
 */
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void (*discon_fn)(float *, int *, const char *, char *, char *);

static pthread_barrier_t g_barrier;
static const char *g_infile, *g_root;
static int g_steps;

struct job {
    int k;
    discon_fn discon;
    char line[4096];
};

static void *run(void *arg)
{
    struct job *j = arg;
    float *swap = calloc(3300, sizeof(float));
    char outname[1024], msg[2048] = "";
    snprintf(outname, sizeof outname, "%s%d.SrvD", g_root, j->k);
    swap[128] = 3300;
    swap[48] = sizeof msg;
    swap[49] = (float)strlen(g_infile) + 1;
    swap[50] = (float)strlen(outname) + 1;
    swap[2] = 0.0125f;
    swap[19] = 53.0f; /* generator speed above USFLOWT's rated 50.25 rad/s: the pitch moves */
    swap[20] = 1.06f;
    int fail = 0, first, failed = 0;
    pthread_barrier_wait(&g_barrier);
    j->discon(swap, &fail, g_infile, outname, msg);
    first = fail;
    char first_msg[2048];
    snprintf(first_msg, sizeof first_msg, "%s", msg);
    for (int s = 1; s <= g_steps; s++) {
        swap[0] = 1.0f;
        swap[1] = 0.0125f * (float)s;
        j->discon(swap, &fail, g_infile, outname, msg);
        failed += fail != 0;
    }
    snprintf(j->line, sizeof j->line, "T %d %d %d %.9g | %s", j->k, first, failed, (double)swap[44], first_msg);
    free(swap);
    return NULL;
}

int main(int argc, char **argv)
{
    if (argc != 6) {
        fprintf(stderr, "usage: two_copies LIBRARY_A LIBRARY_B INFILE ROOT STEPS\n");
        return 2;
    }
    g_infile = argv[3];
    g_root = argv[4];
    g_steps = atoi(argv[5]);
    struct job jobs[2];
    for (int k = 0; k < 2; k++) {
        void *h = dlopen(argv[1 + k], RTLD_NOW | RTLD_LOCAL);
        if (h == NULL) {
            fprintf(stderr, "dlopen %s: %s\n", argv[1 + k], dlerror());
            return 2;
        }
        jobs[k].k = k;
        jobs[k].discon = (discon_fn)dlsym(h, "DISCON");
    }
    pthread_barrier_init(&g_barrier, NULL, 2);
    pthread_t t[2];
    for (int k = 0; k < 2; k++)
        pthread_create(&t[k], NULL, run, &jobs[k]);
    for (int k = 0; k < 2; k++)
        pthread_join(t[k], NULL);
    for (int k = 0; k < 2; k++)
        printf("%s\n", jobs[k].line);
    return 0;
}
