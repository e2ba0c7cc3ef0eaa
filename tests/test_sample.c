/* test_sample.c - the stateless sampling calls (zt_sample_1d/2d, their
 * _many forms) and zt_sample_number.
 *
 * Proves: for random queries (pixels anywhere in int32, near +-2^31
 * included; indices up to spp - 1 with spp 2^31; dimensions up to 10^6),
 * under every scramble and flag, the stateless value equals bit for bit
 * what the sequential calls give (zt_set_sample_number then dim + 1 gets,
 * and a pixel loop with zt_start_next_sample); the _many forms equal the
 * single queries; the handle is not moved and last_error not changed;
 * bad input gets the documented status in the documented order and
 * nothing is written; PBRT3 mode is UNSUPPORTED; zt_sample_number follows
 * pbrt-v3's CurrentSampleNumber in both modes. */
#include <stdlib.h>

#include "check.h"
#include "zerotwo.h"

static uint64_t rng_state = 0x2545f4914f6cdd1dULL;

static uint64_t next_u64(void)
{
    /* splitmix64: a fixed sequence of test queries */
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static zt_sampler *make(int64_t spp, int scramble, uint32_t flags, uint64_t seed)
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_options_init(&o);
    o.samples_per_pixel = spp;
    o.scramble = scramble;
    o.flags = flags;
    o.seed = seed;
    if (zt_sampler_create(&o, &s) != ZT_OK)
        return NULL;
    return s;
}

/* A coordinate: near the int32 limits, near 0, or anywhere. */
static int32_t coord(void)
{
    uint64_t r = next_u64();
    switch (r & 3u) {
    case 0: return (int32_t)(INT32_MIN + (int32_t)((r >> 8) & 15u));
    case 1: return (int32_t)(INT32_MAX - (int32_t)((r >> 8) & 15u));
    case 2: return (int32_t)((r >> 8) & 31u) - 16;
    default: return (int32_t)(uint32_t)(r >> 32);
    }
}

/* The sequential value: jump to the sample, consume dims 0..dim. */
static float seq_1d(zt_sampler *w, int32_t x, int32_t y, int64_t index, int32_t dim)
{
    float v = 0.0f;
    int32_t d;
    zt_start_pixel(w, x, y);
    zt_set_sample_number(w, index);
    for (d = 0; d <= dim; ++d)
        v = zt_get_1d(w);
    return v;
}

static zt_float2 seq_2d(zt_sampler *w, int32_t x, int32_t y, int64_t index, int32_t dim)
{
    zt_float2 v = {0.0f, 0.0f};
    int32_t d;
    zt_start_pixel(w, x, y);
    zt_set_sample_number(w, index);
    for (d = 0; d <= dim; ++d)
        v = zt_get_2d(w);
    return v;
}

/* Random queries against the sequential calls of a second handle made
 * with the same options; the queried handle sits in the middle of a
 * pixel and must not move. */
static void test_random_queries(int64_t spp, int scramble, uint32_t flags, int queries)
{
    zt_sampler *s = make(spp, scramble, flags, 0x1234567890abcdefULL);
    zt_sampler *w = make(spp, scramble, flags, 0x1234567890abcdefULL);
    int q, bad = 0;
    float before;
    CHECK(s && w, "samplers for spp %lld scramble %d flags %u", (long long)spp, scramble, flags);
    if (!s || !w)
        return;
    zt_start_pixel(s, 7, -3);
    zt_set_sample_number(s, spp - 1);
    before = zt_get_1d(s); /* s at dimension 1 of its last sample */
    for (q = 0; q < queries; ++q) {
        uint64_t r = next_u64();
        int32_t x = coord(), y = coord();
        int64_t index = (r & 1u) ? (int64_t)((r >> 1) % (uint64_t)spp) : spp - 1 - (int64_t)((r >> 8) & 3u) % spp;
        int32_t dim = (int32_t)((r >> 40) % ((r & 2u) ? 40u : 4u));
        float a = -1.0f, b;
        zt_float2 p = {-1.0f, -1.0f}, pw;
        if (index < 0)
            index = 0;
        CHECK_STATUS(zt_sample_1d(s, x, y, index, dim, &a), ZT_OK);
        b = seq_1d(w, x, y, index, dim);
        CHECK_STATUS(zt_sample_2d(s, x, y, index, dim, &p), ZT_OK);
        pw = seq_2d(w, x, y, index, dim);
        if (float_bits(a) != float_bits(b) || float_bits(p.x) != float_bits(pw.x) ||
            float_bits(p.y) != float_bits(pw.y)) {
            if (++bad <= 5)
                CHECK(0, "pixel (%d, %d) index %lld dim %d: stateless %a (%a, %a), "
                         "sequential %a (%a, %a)", x, y, (long long)index, dim,
                      (double)a, (double)p.x, (double)p.y, (double)b, (double)pw.x,
                      (double)pw.y);
        }
    }
    CHECK(bad == 0, "%d of %d queries differ (spp %lld scramble %d flags %u)", bad,
          queries, (long long)spp, scramble, flags);
    /* s has not moved: its next value is dimension 1 of its last sample */
    CHECK(zt_sample_number(s) == spp - 1, "sample number %lld", (long long)zt_sample_number(s));
    CHECK(float_bits(zt_get_1d(s)) == float_bits(seq_1d(w, 7, -3, spp - 1, 1)),
          "the queried handle kept its cursors");
    (void)before;
    zt_sampler_destroy(s);
    zt_sampler_destroy(w);
}

/* The pixel loop (zt_start_next_sample, the block cache) gives the same
 * values as the stateless calls for every sample of a pixel. */
static void test_pixel_loop(int scramble, uint32_t flags)
{
    zt_sampler *s = make(64, scramble, flags, 99);
    int bad = 0;
    int64_t i = 0;
    CHECK(s != NULL, "sampler");
    if (!s)
        return;
    zt_start_pixel(s, -5, 12);
    do {
        int32_t d;
        CHECK(zt_sample_number(s) == i, "sample number %lld, wanted %lld",
              (long long)zt_sample_number(s), (long long)i);
        for (d = 0; d < 40; ++d) {
            float v = zt_get_1d(s), u = -1.0f;
            zt_float2 p = zt_get_2d(s), q = {-1.0f, -1.0f};
            zt_sample_1d(s, -5, 12, i, d, &u);
            zt_sample_2d(s, -5, 12, i, d, &q);
            bad += float_bits(u) != float_bits(v) || float_bits(p.x) != float_bits(q.x) ||
                   float_bits(p.y) != float_bits(q.y);
        }
        ++i;
    } while (zt_start_next_sample(s));
    CHECK(bad == 0, "%d values of the pixel loop differ from the stateless calls "
                    "(scramble %d flags %u)", bad, scramble, flags);
    zt_sampler_destroy(s);
}

/* Large dimensions and the largest index of the largest spp. */
static void test_far_queries(void)
{
    zt_sampler *s = make((int64_t)1 << 31, ZT_SCRAMBLE_OWEN, 0, 5);
    zt_sampler *w = make((int64_t)1 << 31, ZT_SCRAMBLE_OWEN, 0, 5);
    const int32_t dims[] = {1000, 65535, 1000000};
    const int64_t idx[] = {0, ((int64_t)1 << 31) - 1, 1234567890};
    int k;
    CHECK(s && w, "spp 2^31 samplers");
    if (!s || !w)
        return;
    for (k = 0; k < 3; ++k) {
        float a = -1.0f;
        zt_float2 p = {-1.0f, -1.0f}, q = seq_2d(w, INT32_MAX, INT32_MIN, idx[k], dims[k]);
        float b = seq_1d(w, INT32_MAX, INT32_MIN, idx[k], dims[k]);
        CHECK_STATUS(zt_sample_1d(s, INT32_MAX, INT32_MIN, idx[k], dims[k], &a), ZT_OK);
        CHECK_STATUS(zt_sample_2d(s, INT32_MAX, INT32_MIN, idx[k], dims[k], &p), ZT_OK);
        CHECK(float_bits(a) == float_bits(b), "dim %d index %lld: 1D %a vs %a", dims[k],
              (long long)idx[k], (double)a, (double)b);
        CHECK(float_bits(p.x) == float_bits(q.x) && float_bits(p.y) == float_bits(q.y),
              "dim %d index %lld: 2D differs", dims[k], (long long)idx[k]);
    }
    zt_sampler_destroy(s);
    zt_sampler_destroy(w);
}

/* The _many forms equal the single queries, for any mix of queries. */
static void test_many(int scramble)
{
    enum { N = 1000 };
    zt_sampler *s = make(256, scramble, 0, 77);
    int32_t *x = malloc(N * sizeof *x), *y = malloc(N * sizeof *y), *dim = malloc(N * sizeof *dim);
    int64_t *index = malloc(N * sizeof *index);
    float *o1 = malloc(N * sizeof *o1);
    zt_float2 *o2 = malloc(N * sizeof *o2);
    int i, bad = 0;
    CHECK(s && x && y && dim && index && o1 && o2, "setup");
    if (!s || !x || !y || !dim || !index || !o1 || !o2)
        goto out;
    for (i = 0; i < N; ++i) {
        uint64_t r = next_u64();
        x[i] = coord();
        y[i] = coord();
        index[i] = (int64_t)(r % 256u);
        dim[i] = (int32_t)((r >> 32) % 50u);
    }
    CHECK_STATUS(zt_sample_1d_many(s, N, x, y, index, dim, o1), ZT_OK);
    CHECK_STATUS(zt_sample_2d_many(s, N, x, y, index, dim, o2), ZT_OK);
    for (i = 0; i < N; ++i) {
        float a;
        zt_float2 p;
        zt_sample_1d(s, x[i], y[i], index[i], dim[i], &a);
        zt_sample_2d(s, x[i], y[i], index[i], dim[i], &p);
        bad += float_bits(a) != float_bits(o1[i]) || float_bits(p.x) != float_bits(o2[i].x) ||
               float_bits(p.y) != float_bits(o2[i].y);
    }
    CHECK(bad == 0, "%d of %d batch values differ from the single queries", bad, N);
    /* every batch length (vector bodies and tails) and every offset */
    for (i = 0; i < 40; ++i) {
        int j, n = i;
        zt_float2 part[40];
        float part1[40];
        CHECK_STATUS(zt_sample_2d_many(s, (size_t)n, x + 3, y + 3, index + 3, dim + 3, part),
                     ZT_OK);
        CHECK_STATUS(zt_sample_1d_many(s, (size_t)n, x + 3, y + 3, index + 3, dim + 3, part1),
                     ZT_OK);
        for (j = 0; j < n; ++j)
            bad += memcmp(&part[j], &o2[3 + j], sizeof part[j]) != 0 ||
                   memcmp(&part1[j], &o1[3 + j], sizeof part1[j]) != 0;
    }
    CHECK(bad == 0, "short batches differ");
out:
    free(x), free(y), free(dim), free(index), free(o1), free(o2);
    zt_sampler_destroy(s);
}

static void test_bad_input(void)
{
    zt_sampler *s = make(16, ZT_SCRAMBLE_OWEN, 0, 0), *p = NULL;
    zt_options o;
    float v = 7.0f, ov[2] = {7.0f, 7.0f};
    zt_float2 q = {7.0f, 7.0f}, oq[2] = {{7.0f, 7.0f}, {7.0f, 7.0f}};
    int32_t xs[2] = {0, 0}, ds[2] = {0, 0}, bad_d[2] = {0, -1};
    int64_t is[2] = {0, 15}, big[2] = {0, 16}, neg[2] = {-1, 16};
    zt_options_init(&o);
    o.mode = ZT_MODE_PBRT3;
    zt_sampler_create(&o, &p);
    CHECK(s && p, "samplers");
    if (!s || !p)
        return;
    zt_request_1d_array(s, 2); /* a failed call next: last_error must survive */
    zt_start_pixel(s, 0, 0);
    CHECK_STATUS(zt_request_1d_array(s, 2), ZT_ERR_BAD_STATE);

    CHECK_STATUS(zt_sample_1d(NULL, 0, 0, 0, 0, &v), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_2d(NULL, 0, 0, 0, 0, &q), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_1d(s, 0, 0, 0, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_2d(s, 0, 0, 0, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_1d(s, 0, 0, -1, 0, &v), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_1d(s, 0, 0, 0, -1, &v), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_2d(s, 0, 0, INT64_MIN, 0, &q), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_2d(s, 0, 0, 0, INT32_MIN, &q), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_1d(s, 0, 0, 16, 0, &v), ZT_ERR_TOO_LARGE);
    CHECK_STATUS(zt_sample_2d(s, 0, 0, INT64_MAX, 0, &q), ZT_ERR_TOO_LARGE);
    /* order: a negative dim beats index >= spp; PBRT3 beats bad numbers */
    CHECK_STATUS(zt_sample_1d(s, 0, 0, 16, -1, &v), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_1d(p, 0, 0, 0, 0, &v), ZT_ERR_UNSUPPORTED);
    CHECK_STATUS(zt_sample_2d(p, 0, 0, -1, -1, &q), ZT_ERR_UNSUPPORTED);
    CHECK_STATUS(zt_sample_2d(p, 0, 0, 0, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK(v == 7.0f && q.x == 7.0f && q.y == 7.0f, "nothing written on failure");

    CHECK_STATUS(zt_sample_1d_many(s, 0, NULL, NULL, NULL, NULL, NULL), ZT_OK);
    CHECK_STATUS(zt_sample_2d_many(NULL, 0, NULL, NULL, NULL, NULL, NULL),
                 ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_1d_many(s, 2, xs, xs, is, ds, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_1d_many(s, 2, NULL, xs, is, ds, ov), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_2d_many(s, 2, xs, xs, is, NULL, oq), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_1d_many(s, 2, xs, xs, big, ds, ov), ZT_ERR_TOO_LARGE);
    CHECK_STATUS(zt_sample_2d_many(s, 2, xs, xs, neg, ds, oq), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_2d_many(s, 2, xs, xs, is, bad_d, oq), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sample_2d_many(p, 2, xs, xs, is, ds, oq), ZT_ERR_UNSUPPORTED);
    CHECK_STATUS(zt_sample_2d_many(p, 0, NULL, NULL, NULL, NULL, NULL), ZT_ERR_UNSUPPORTED);
    CHECK_STATUS(zt_sample_1d_many(p, 2, NULL, xs, is, ds, ov), ZT_ERR_INVALID_ARGUMENT);
    CHECK(ov[0] == 7.0f && ov[1] == 7.0f && oq[0].x == 7.0f && oq[1].y == 7.0f,
          "a failed batch writes nothing (not even its valid first query)");
    CHECK_STATUS(zt_sample_2d_many(s, 2, xs, xs, is, ds, oq), ZT_OK);

    /* a failing query anywhere in a batch long enough for the vector
     * checks, at every place: index == spp, index < 0, dim < 0 */
    {
        enum { B = 21 };
        int32_t bx[B], bd[B];
        int64_t bi[B];
        zt_float2 bo[B];
        int k, j, bad_write = 0;
        for (k = 0; k < B; ++k) {
            for (j = 0; j < 3; ++j) {
                int e;
                for (e = 0; e < B; ++e) {
                    bx[e] = e, bd[e] = e % 5, bi[e] = 15 - e % 16;
                    bo[e].x = bo[e].y = 7.0f;
                }
                if (j == 0)
                    bi[k] = 16;
                else if (j == 1)
                    bi[k] = -1 - (int64_t)k * ((int64_t)1 << 40);
                else
                    bd[k] = INT32_MIN + k;
                CHECK_STATUS(zt_sample_2d_many(s, B, bx, bx, bi, bd, bo),
                             j == 0 ? ZT_ERR_TOO_LARGE : ZT_ERR_INVALID_ARGUMENT);
                for (e = 0; e < B; ++e)
                    bad_write |= bo[e].x != 7.0f || bo[e].y != 7.0f;
            }
        }
        CHECK(!bad_write, "no failing batch wrote anything");
        for (k = 0; k < B; ++k)
            bx[k] = k, bd[k] = k, bi[k] = 15;
        CHECK_STATUS(zt_sample_2d_many(s, B, bx, bx, bi, bd, bo), ZT_OK);
    }

    /* const calls leave last_error alone */
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_BAD_STATE);
    zt_sampler_destroy(s);
    zt_sampler_destroy(p);
}

/* zt_sample_number: -1 before the first pixel and for NULL; then the
 * index pbrt-v3's CurrentSampleNumber gives (counting on past spp). */
static void test_sample_number(int mode)
{
    zt_options o;
    zt_sampler *s = NULL, *c = NULL;
    int64_t i;
    zt_options_init(&o);
    o.mode = mode;
    o.samples_per_pixel = 4;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    if (!s)
        return;
    CHECK(zt_sample_number(NULL) == -1, "NULL");
    CHECK(zt_sample_number(s) == -1, "before the first pixel: %lld", (long long)zt_sample_number(s));
    zt_start_next_sample(s); /* BAD_STATE, changes nothing */
    CHECK(zt_sample_number(s) == -1, "after a refused next");
    zt_start_pixel(s, 3, 4);
    CHECK(zt_sample_number(s) == 0, "after start_pixel");
    for (i = 1; i <= 6; ++i) {
        int more = zt_start_next_sample(s);
        CHECK(more == (i < 4), "next %lld returns %d", (long long)i, more);
        CHECK(zt_sample_number(s) == i, "sample number %lld, wanted %lld",
              (long long)zt_sample_number(s), (long long)i);
    }
    zt_set_sample_number(s, 2);
    CHECK(zt_sample_number(s) == 2, "after set 2");
    zt_set_sample_number(s, 1000);
    CHECK(zt_sample_number(s) == 1000, "after set 1000");
    zt_set_sample_number(s, -1); /* refused */
    CHECK(zt_sample_number(s) == 1000, "a refused set changes nothing");
    CHECK_STATUS(zt_sampler_clone(s, 1, &c), ZT_OK);
    CHECK(c && zt_sample_number(c) == 1000, "a clone copies the index");
    zt_start_pixel(s, 0, 0);
    CHECK(zt_sample_number(s) == 0, "start_pixel resets it");
    zt_sampler_destroy(c);
    zt_sampler_destroy(s);
}

int main(void)
{
    const int scr[3] = {ZT_SCRAMBLE_OWEN, ZT_SCRAMBLE_XOR, ZT_SCRAMBLE_NONE};
    int k;
    for (k = 0; k < 3; ++k) {
        test_random_queries(64, scr[k], 0, 300);
        test_random_queries(64, scr[k], ZT_FLAG_NO_SHUFFLE, 100);
        test_random_queries((int64_t)1 << 31, scr[k], 0, 200);
        test_random_queries(1, scr[k], ZT_FLAG_EXACT_SPP, 50);
        test_pixel_loop(scr[k], 0);
        test_pixel_loop(scr[k], ZT_FLAG_NO_SHUFFLE);
        test_many(scr[k]);
    }
    test_far_queries();
    test_bad_input();
    test_sample_number(ZT_MODE_PIXEL);
    test_sample_number(ZT_MODE_PBRT3);
    return check_report("test_sample");
}
