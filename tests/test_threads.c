/* test_threads.c - several threads cloning one shared prototype at once.
 *
 * What it proves: zt_sampler_clone only reads its source, so 8 threads
 * may clone one prototype at the same moment (and call the const queries
 * zt_sampler_last_error, zt_samples_per_pixel, zt_round_count on it)
 * while each renders a few pixels with its own clones; every thread gets
 * exactly the bits a single thread gets from the same clones, and the
 * prototype is unchanged afterwards (its last_error, and the bits of a
 * clone made after the threads ended).  Prototypes in PIXEL mode (Owen,
 * XOR) and PBRT3 mode, each both fresh (arrays requested, no pixel yet)
 * and in the middle of a pixel and a sample.  The threads start together
 * behind a barrier, so the clones overlap.  And the 1.1 promise of
 * zt_sample_1d(3): 8 threads call zt_sample_1d / _2d / _2d_many on one
 * sampler while its own thread renders with it; every thread, the owner
 * included, gets the single-threaded bits.  Built and run with
 * ThreadSanitizer by `make check-tsan`, where any data race is a
 * failure; in the other builds it checks the bits.
 */
#define _POSIX_C_SOURCE 200809L /* pthread barriers */

#include <pthread.h>
#include <stdlib.h>

#include "check.h"
#include "zerotwo.h"

enum {
    THREADS = 8,
    CLONES = 3,  /* clones per thread, one after the other */
    PIXELS = 3,  /* pixels rendered by each clone */
    SPP = 16,
    N1 = 4,      /* the 1D array */
    N2 = 2,      /* the 2D array */
    GETS = 3,    /* 1D and 2D gets per sample (PBRT3: past D = 2, RNG draws) */
    PER_SAMPLE = GETS + 2 * GETS + N1 + 2 * N2,
    /* + the clone's own sample first, + one pixel_2d at the end */
    PER_CLONE = 3 + PIXELS * SPP * PER_SAMPLE + 2 * SPP,
    PER_THREAD = CLONES * PER_CLONE
};

typedef struct config {
    const char *name;
    int32_t mode, scramble;
    int mid; /* the prototype is in the middle of a pixel and a sample */
} config;

static const config configs[] = {
    {"pixel/owen", ZT_MODE_PIXEL, ZT_SCRAMBLE_OWEN, 0},
    {"pixel/owen, mid-sample prototype", ZT_MODE_PIXEL, ZT_SCRAMBLE_OWEN, 1},
    {"pixel/xor, mid-sample prototype", ZT_MODE_PIXEL, ZT_SCRAMBLE_XOR, 1},
    {"pbrt3", ZT_MODE_PBRT3, ZT_SCRAMBLE_DEFAULT, 0},
    {"pbrt3, mid-sample prototype", ZT_MODE_PBRT3, ZT_SCRAMBLE_DEFAULT, 1},
};

static zt_sampler *make_prototype(const config *c)
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_options_init(&o);
    o.mode = c->mode;
    o.scramble = c->scramble;
    o.samples_per_pixel = SPP;
    o.sampled_dimensions = 2;
    o.seed = c->mode == ZT_MODE_PIXEL ? 1234u : 0u;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    if (!s)
        return NULL;
    CHECK_STATUS(zt_request_1d_array(s, N1), ZT_OK);
    CHECK_STATUS(zt_request_2d_array(s, N2), ZT_OK);
    if (c->mid) {
        /* pixel (5, -3), sample 2, one 1D and two 2D dimensions used */
        CHECK_STATUS(zt_start_pixel(s, 5, -3), ZT_OK);
        CHECK(zt_start_next_sample(s) == 1 && zt_start_next_sample(s) == 1, "sample 2");
        (void)zt_get_1d(s);
        (void)zt_get_2d(s);
        (void)zt_get_2d(s);
    }
    return s;
}

/* Everything clone k of thread t gives, into out[0 .. PER_CLONE). */
static int render(const zt_sampler *proto, int t, int k, float *out)
{
    zt_sampler *s = NULL;
    size_t at = 0;
    int p, j;
    uint64_t seed = (uint64_t)(t * CLONES + k) * 0x9e3779b97f4a7c15ULL;
    if (zt_sampler_clone(proto, seed, &s) != ZT_OK)
        return 0;
    {
        /* where the prototype was: mid-sample, or before any pixel (0s) */
        zt_float2 v = zt_get_2d(s);
        out[at++] = zt_get_1d(s);
        out[at++] = v.x;
        out[at++] = v.y;
    }
    for (p = 0; p < PIXELS; ++p) {
        if (zt_start_pixel(s, 16 * t + p, k - 7) != ZT_OK)
            break;
        do {
            const float *a1 = zt_get_1d_array(s, N1);
            const zt_float2 *a2 = zt_get_2d_array(s, N2);
            for (j = 0; j < GETS; ++j) {
                zt_float2 v = zt_get_2d(s);
                out[at++] = zt_get_1d(s);
                out[at++] = v.x;
                out[at++] = v.y;
            }
            for (j = 0; j < N1; ++j)
                out[at++] = a1 ? a1[j] : -1.0f;
            for (j = 0; j < N2; ++j) {
                out[at++] = a2 ? a2[j].x : -1.0f;
                out[at++] = a2 ? a2[j].y : -1.0f;
            }
        } while (zt_start_next_sample(s));
    }
    {
        zt_float2 bulk[SPP];
        zt_status st = zt_pixel_2d(s, 1, bulk);
        for (j = 0; j < SPP; ++j) {
            out[at++] = st == ZT_OK ? bulk[j].x : -1.0f;
            out[at++] = st == ZT_OK ? bulk[j].y : -1.0f;
        }
    }
    zt_sampler_destroy(s);
    return at == PER_CLONE;
}

typedef struct task {
    const zt_sampler *proto;
    pthread_barrier_t *start;
    int t;
    int ok;         /* every clone made and every value written */
    int queries_ok; /* the const queries on the prototype gave their values */
    float got[PER_THREAD];
} task;

static void *run(void *arg)
{
    task *w = (task *)arg;
    int k;
    pthread_barrier_wait(w->start);
    w->ok = 1;
    w->queries_ok = 1;
    for (k = 0; k < CLONES; ++k) {
        w->ok &= render(w->proto, w->t, k, w->got + (size_t)k * PER_CLONE);
        w->queries_ok &= zt_samples_per_pixel(w->proto) == SPP &&
                         zt_sampler_last_error(w->proto) == ZT_OK &&
                         zt_round_count(w->proto, 5) == 8;
    }
    return NULL;
}

static void test_config(const config *c)
{
    static float want[THREADS][PER_THREAD], after[PER_CLONE];
    static task tasks[THREADS];
    pthread_t th[THREADS];
    pthread_barrier_t start;
    zt_sampler *proto = make_prototype(c);
    int t, k, started = 0;
    if (!proto)
        return;

    /* single-threaded reference, from the same prototype and seeds */
    for (t = 0; t < THREADS; ++t)
        for (k = 0; k < CLONES; ++k)
            CHECK(render(proto, t, k, want[t] + (size_t)k * PER_CLONE),
                  "%s: reference clone %d of thread %d", c->name, k, t);

    CHECK(pthread_barrier_init(&start, NULL, THREADS) == 0, "barrier");
    for (t = 0; t < THREADS; ++t) {
        tasks[t].proto = proto;
        tasks[t].start = &start;
        tasks[t].t = t;
        tasks[t].ok = 0;
        memset(tasks[t].got, 0, sizeof tasks[t].got);
        if (pthread_create(&th[t], NULL, run, &tasks[t]) != 0)
            break;
        ++started;
    }
    CHECK(started == THREADS, "%s: %d threads started", c->name, started);
    if (started < THREADS) {
        /* the barrier would never open: give up on this config */
        fprintf(stderr, "%s: cannot start the threads\n", c->name);
        exit(1);
    }
    for (t = 0; t < THREADS; ++t)
        pthread_join(th[t], NULL);
    pthread_barrier_destroy(&start);

    for (t = 0; t < THREADS; ++t) {
        CHECK(tasks[t].ok, "%s: thread %d made its clones and rendered", c->name, t);
        CHECK(tasks[t].queries_ok, "%s: thread %d: const queries on the prototype", c->name, t);
        CHECK(memcmp(tasks[t].got, want[t], sizeof want[t]) == 0,
              "%s: thread %d gives the single-threaded bits", c->name, t);
    }
    /* the prototype is unchanged: its status, and a clone made now */
    CHECK_STATUS(zt_sampler_last_error(proto), ZT_OK);
    CHECK(render(proto, 2, 1, after) &&
              memcmp(after, want[2] + PER_CLONE, sizeof after) == 0,
          "%s: a clone made after the threads gives the same bits", c->name);
    zt_sampler_destroy(proto);
}

/* ------------------------------------------------------------------ */
/* zt_sample_* (1.1) only read the handle: threads query one sampler while
 * its own thread goes on rendering with it (zt_sample_1d(3)). */

enum { QUERIES = 64, ROUNDS = 4, OWNER_PIXELS = 6 };

typedef struct query_task {
    const zt_sampler *s;
    pthread_barrier_t *start;
    int t, ok;
    int32_t x[QUERIES], y[QUERIES], dim[QUERIES];
    int64_t index[QUERIES];
    zt_float2 want2[QUERIES], got2[QUERIES], many2[QUERIES];
    float want1[QUERIES], got1[QUERIES];
} query_task;

static void *run_queries(void *arg)
{
    query_task *q = (query_task *)arg;
    int r, i;
    pthread_barrier_wait(q->start);
    q->ok = 1;
    for (r = 0; r < ROUNDS; ++r) {
        for (i = 0; i < QUERIES; ++i) {
            q->ok &= zt_sample_2d(q->s, q->x[i], q->y[i], q->index[i], q->dim[i], &q->got2[i]) ==
                     ZT_OK;
            q->ok &= zt_sample_1d(q->s, q->x[i], q->y[i], q->index[i], q->dim[i], &q->got1[i]) ==
                     ZT_OK;
        }
        q->ok &= zt_sample_2d_many(q->s, QUERIES, q->x, q->y, q->index, q->dim, q->many2) == ZT_OK;
        q->ok &= memcmp(q->got2, q->want2, sizeof q->got2) == 0 &&
                 memcmp(q->many2, q->want2, sizeof q->many2) == 0 &&
                 memcmp(q->got1, q->want1, sizeof q->got1) == 0;
    }
    return NULL;
}

/* What the owner renders: every sample of a few pixels, 2 dims each. */
static void owner_render(zt_sampler *s, float *out)
{
    size_t at = 0;
    int p;
    for (p = 0; p < OWNER_PIXELS; ++p) {
        zt_start_pixel(s, p, -p);
        do {
            zt_float2 v = zt_get_2d(s);
            out[at++] = zt_get_1d(s);
            out[at++] = v.x;
            out[at++] = v.y;
        } while (zt_start_next_sample(s));
    }
}

static void test_queries_while_used(uint32_t flags, const char *name)
{
    static query_task tasks[THREADS];
    static float want[OWNER_PIXELS * SPP * 3], got[OWNER_PIXELS * SPP * 3];
    pthread_t th[THREADS];
    pthread_barrier_t start;
    zt_options o;
    zt_sampler *s = NULL;
    int t, i, started = 0;
    zt_options_init(&o);
    o.samples_per_pixel = SPP;
    o.seed = 99;
    o.flags = flags;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    if (!s)
        return;
    owner_render(s, want);
    for (t = 0; t < THREADS; ++t) {
        query_task *q = &tasks[t];
        q->s = s;
        q->t = t;
        q->ok = 0;
        for (i = 0; i < QUERIES; ++i) {
            q->x[i] = t * 5 - i;
            q->y[i] = i * 3 - 40;
            q->index[i] = (int64_t)((i * 7 + t) % SPP);
            q->dim[i] = (i + t) % 37;
            CHECK_STATUS(zt_sample_2d(s, q->x[i], q->y[i], q->index[i], q->dim[i], &q->want2[i]),
                         ZT_OK);
            CHECK_STATUS(zt_sample_1d(s, q->x[i], q->y[i], q->index[i], q->dim[i], &q->want1[i]),
                         ZT_OK);
        }
    }
    CHECK(pthread_barrier_init(&start, NULL, THREADS + 1) == 0, "barrier");
    for (t = 0; t < THREADS; ++t) {
        tasks[t].start = &start;
        if (pthread_create(&th[t], NULL, run_queries, &tasks[t]) != 0)
            break;
        ++started;
    }
    if (started < THREADS) {
        fprintf(stderr, "%s: cannot start the threads\n", name);
        exit(1);
    }
    pthread_barrier_wait(&start);
    owner_render(s, got); /* meanwhile, on the owner's thread */
    for (t = 0; t < THREADS; ++t)
        pthread_join(th[t], NULL);
    pthread_barrier_destroy(&start);
    CHECK(memcmp(got, want, sizeof got) == 0, "%s: the owner's values while others query", name);
    for (t = 0; t < THREADS; ++t)
        CHECK(tasks[t].ok, "%s: thread %d's queries give the single-threaded bits", name, t);
    zt_sampler_destroy(s);
}

/* The reference itself is not trivial: clones of different seeds differ
 * (PIXEL), and the values are floats in [0, 1). */
static void test_reference_is_not_trivial(void)
{
    static float a[PER_CLONE], b[PER_CLONE];
    zt_sampler *proto = make_prototype(&configs[0]);
    size_t i;
    int in_range = 1;
    if (!proto)
        return;
    CHECK(render(proto, 0, 0, a) && render(proto, 0, 1, b), "two clones render");
    CHECK(memcmp(a, b, sizeof a) != 0, "clones with different seeds give different values");
    for (i = 0; i < PER_CLONE; ++i)
        in_range &= a[i] >= 0.0f && a[i] < 1.0f;
    CHECK(in_range, "every value in [0, 1)");
    zt_sampler_destroy(proto);
}

int main(void)
{
    size_t i;
    test_reference_is_not_trivial();
    for (i = 0; i < sizeof configs / sizeof configs[0]; ++i)
        test_config(&configs[i]);
    test_queries_while_used(0, "zt_sample_* on a sampler in use");
    test_queries_while_used(ZT_FLAG_BLUE_NOISE, "zt_sample_* on a sampler in use, blue noise");
    return check_report("test_threads");
}
