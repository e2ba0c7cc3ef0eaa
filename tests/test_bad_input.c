/* test_bad_input.c - every public function with every NULL pointer,
 * out-of-range count and out-of-order call; each status checked, and the
 * handle shown to give correct samples afterwards: a twin sampler that
 * never saw the bad calls, driven through the same good ones, must give
 * the same bits (SPEC.md: a failed call changes nothing). */
#include <stdlib.h>

#include "check.h"
#include "zerotwo.h"

enum { SPP = 8, N1 = 4, N2 = 2 };

typedef struct cfg {
    const char *name;
    int32_t mode, scramble;
} cfg;

static const cfg configs[] = {
    {"pixel/owen", ZT_MODE_PIXEL, ZT_SCRAMBLE_OWEN},
    {"pixel/xor", ZT_MODE_PIXEL, ZT_SCRAMBLE_XOR},
    {"pixel/none", ZT_MODE_PIXEL, ZT_SCRAMBLE_NONE},
    {"pbrt3", ZT_MODE_PBRT3, ZT_SCRAMBLE_DEFAULT},
};

static zt_sampler *make(const cfg *c)
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_options_init(&o);
    o.mode = c->mode;
    o.scramble = c->scramble;
    o.samples_per_pixel = SPP;
    o.seed = c->mode == ZT_MODE_PIXEL ? 77u : 0u;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    if (s) {
        CHECK_STATUS(zt_request_1d_array(s, N1), ZT_OK);
        CHECK_STATUS(zt_request_2d_array(s, N2), ZT_OK);
    }
    return s;
}

#define LAST(s, want) CHECK_STATUS(zt_sampler_last_error(s), want)

static int same_f(float a, float b)
{
    return float_bits(a) == float_bits(b);
}

static int same_2(zt_float2 a, zt_float2 b)
{
    return same_f(a.x, b.x) && same_f(a.y, b.y);
}

/* Good calls on both, compared bit for bit: k 1D and 2D gets (PBRT3:
 * beyond its 4 sampled dimensions, RNG draws) and the arrays. */
static void gets_agree(zt_sampler *a, zt_sampler *b, int k, int arrays, const char *ctx)
{
    int j;
    for (j = 0; j < k; ++j) {
        float fa = zt_get_1d(a), fb = zt_get_1d(b);
        zt_float2 pa = zt_get_2d(a), pb = zt_get_2d(b);
        LAST(a, ZT_OK);
        CHECK(same_f(fa, fb) && same_2(pa, pb), "%s: get %d agrees with the twin", ctx, j);
        CHECK(fa >= 0.0f && fa < 1.0f, "%s: in [0,1)", ctx);
    }
    if (arrays) {
        const float *a1 = zt_get_1d_array(a, N1), *b1 = zt_get_1d_array(b, N1);
        const zt_float2 *a2 = zt_get_2d_array(a, N2), *b2 = zt_get_2d_array(b, N2);
        CHECK(a1 && b1 && memcmp(a1, b1, N1 * sizeof *a1) == 0, "%s: 1D array agrees", ctx);
        CHECK(a2 && b2 && memcmp(a2, b2, N2 * sizeof *a2) == 0, "%s: 2D array agrees", ctx);
    }
}

/* A whole pixel on both, every sample, then the bulk calls. */
static void pixel_agrees(zt_sampler *a, zt_sampler *b, int32_t x, int32_t y, const char *ctx)
{
    float fa[SPP], fb[SPP];
    zt_float2 pa[SPP], pb[SPP];
    int more_a, more_b;
    CHECK_STATUS(zt_start_pixel(a, x, y), ZT_OK);
    CHECK_STATUS(zt_start_pixel(b, x, y), ZT_OK);
    do {
        gets_agree(a, b, 6, 1, ctx);
        more_a = zt_start_next_sample(a);
        more_b = zt_start_next_sample(b);
        CHECK(more_a == more_b, "%s: next agrees", ctx);
    } while (more_a && more_b);
    CHECK_STATUS(zt_pixel_1d(a, 1, fa), ZT_OK);
    CHECK_STATUS(zt_pixel_1d(b, 1, fb), ZT_OK);
    CHECK_STATUS(zt_pixel_2d(a, 2, pa), ZT_OK);
    CHECK_STATUS(zt_pixel_2d(b, 2, pb), ZT_OK);
    CHECK(memcmp(fa, fb, sizeof fa) == 0 && memcmp(pa, pb, sizeof pa) == 0,
          "%s: pixel_1d/2d agree", ctx);
}

/* Calls on NULL handles and NULL outputs; none may crash, each returns
 * its documented failure. */
static void test_null_handles(void)
{
    zt_float2 q[SPP];
    float f[SPP];
    zt_sampler *keep = (zt_sampler *)(void *)q, *out = keep;
    zt_options o;
    zt_options_init(NULL); /* a no-op */
    zt_options_init(&o);
    CHECK_STATUS(zt_sampler_create(NULL, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sampler_create(&o, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sampler_clone(NULL, 1, &out), ZT_ERR_INVALID_ARGUMENT);
    CHECK(out == keep, "failed clone leaves *out");
    CHECK_STATUS(zt_sampler_clone(NULL, 1, NULL), ZT_ERR_INVALID_ARGUMENT);
    zt_sampler_destroy(NULL);
    LAST(NULL, ZT_ERR_INVALID_ARGUMENT);
    CHECK(zt_samples_per_pixel(NULL) == -1, "spp(NULL) = -1");
    CHECK_STATUS(zt_request_1d_array(NULL, 4), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_request_2d_array(NULL, -1), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_start_pixel(NULL, INT32_MIN, INT32_MAX), ZT_ERR_INVALID_ARGUMENT);
    CHECK(zt_start_next_sample(NULL) == 0, "next(NULL) = 0");
    CHECK(zt_set_sample_number(NULL, 0) == 0, "set(NULL) = 0");
    CHECK(zt_set_sample_number(NULL, -1) == 0, "set(NULL, -1) = 0");
    CHECK(float_bits(zt_get_1d(NULL)) == 0u, "get_1d(NULL) = +0");
    q[0] = zt_get_2d(NULL);
    CHECK(float_bits(q[0].x) == 0u && float_bits(q[0].y) == 0u, "get_2d(NULL) = (0, 0)");
    CHECK(zt_get_1d_array(NULL, 4) == NULL && zt_get_2d_array(NULL, 0) == NULL, "arrays NULL");
    CHECK_STATUS(zt_pixel_1d(NULL, 0, f), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_2d(NULL, 0, q), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_1d(NULL, -1, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_2d(NULL, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
}

/* Statuses outside the list still get a sentence. */
static void test_status_strings(void)
{
    zt_status odd[] = {-1, 7, 100, INT32_MIN, INT32_MAX};
    size_t i;
    for (i = 0; i < sizeof odd / sizeof odd[0]; ++i) {
        const char *s = zt_status_string(odd[i]);
        CHECK(s != NULL && s[0] != '\0', "status_string(%d) is a sentence", (int)odd[i]);
    }
}

/* The stateless calls: n > 0 with NULL out is INVALID_ARGUMENT; n == 0
 * writes nothing, NULL or not. */
static void test_stateless_bad(void)
{
    float f[4] = {-1.0f, -1.0f, -1.0f, -1.0f};
    zt_float2 q[2] = {{-1.0f, -1.0f}, {-1.0f, -1.0f}};
    uint32_t u[4] = {7u, 7u, 7u, 7u};
    CHECK_STATUS(zt_van_der_corput(1, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_van_der_corput(UINT32_MAX, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sobol02(1, 0, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_van_der_corput_u32(2, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sobol02_u32(3, 0, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sobol02_owen(4, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_van_der_corput(0, 0, NULL), ZT_OK);
    CHECK_STATUS(zt_sobol02(0, 1, 2, NULL), ZT_OK);
    CHECK_STATUS(zt_van_der_corput_u32(0, 0, NULL), ZT_OK);
    CHECK_STATUS(zt_sobol02_u32(0, 0, 0, NULL), ZT_OK);
    CHECK_STATUS(zt_sobol02_owen(0, 9, NULL), ZT_OK);
    CHECK_STATUS(zt_van_der_corput(0, 5, f), ZT_OK);
    CHECK_STATUS(zt_sobol02(0, 5, 5, q), ZT_OK);
    CHECK_STATUS(zt_sobol02_owen(0, 5, q), ZT_OK);
    CHECK_STATUS(zt_van_der_corput_u32(0, 5, u), ZT_OK);
    CHECK_STATUS(zt_sobol02_u32(0, 5, 5, u), ZT_OK);
    CHECK(f[0] == -1.0f && q[0].x == -1.0f && q[1].y == -1.0f && u[0] == 7u && u[3] == 7u,
          "n == 0 writes nothing");
}

/* Out-of-range counts everywhere they are taken. */
static void test_counts(const cfg *c)
{
    zt_sampler *a = make(c), *b = make(c);
    int32_t bad_n[] = {-1, -2, INT32_MIN, 3, 6, (1 << 30) - 1, 12345};
    int32_t huge_n[] = {(1 << 30) + 1, INT32_MAX};
    size_t i;
    if (!a || !b)
        return;
    for (i = 0; i < sizeof bad_n / sizeof bad_n[0]; ++i) {
        CHECK_STATUS(zt_request_1d_array(a, bad_n[i]), ZT_ERR_INVALID_ARGUMENT);
        LAST(a, ZT_ERR_INVALID_ARGUMENT);
        CHECK_STATUS(zt_request_2d_array(a, bad_n[i]), ZT_ERR_INVALID_ARGUMENT);
        CHECK(zt_round_count(a, bad_n[i]) == (bad_n[i] < 0 ? -1 : zt_round_count(NULL, bad_n[i])),
              "round_count(%d) the same with or without a sampler", (int)bad_n[i]);
    }
    for (i = 0; i < sizeof huge_n / sizeof huge_n[0]; ++i) {
        /* not a power of two and beyond 2^30: either rule applies */
        zt_status st = zt_request_1d_array(a, huge_n[i]);
        CHECK(st == ZT_ERR_INVALID_ARGUMENT || st == ZT_ERR_TOO_LARGE, "%s: request(%d): %s",
              c->name, (int)huge_n[i], zt_status_string(st));
        LAST(a, st);
        CHECK(zt_round_count(a, huge_n[i]) == -1, "round_count(%d) = -1", (int)huge_n[i]);
    }
    CHECK(zt_round_count(a, INT32_MIN) == -1 && zt_round_count(a, -1) == -1, "negative: -1");
    CHECK(zt_samples_per_pixel(a) == SPP, "spp unchanged");
    /* the refused requests added nothing: the arrays are still N1, N2 */
    pixel_agrees(a, b, 4, 5, c->name);
    CHECK(zt_get_1d_array(a, N1) == NULL, "%s: no array beyond the good ones", c->name);
    zt_sampler_destroy(a);
    zt_sampler_destroy(b);
}

/* Before the first zt_start_pixel: every per-pixel call is BAD_STATE. */
static void test_before_start(const cfg *c)
{
    zt_sampler *a = make(c), *b = make(c);
    float f[SPP];
    zt_float2 q[SPP], z;
    if (!a || !b)
        return;
    CHECK(zt_start_next_sample(a) == 0, "next before start");
    LAST(a, ZT_ERR_BAD_STATE);
    CHECK(zt_set_sample_number(a, 0) == 0, "set before start");
    LAST(a, ZT_ERR_BAD_STATE);
    CHECK(float_bits(zt_get_1d(a)) == 0u, "get_1d before start");
    LAST(a, ZT_ERR_BAD_STATE);
    z = zt_get_2d(a);
    CHECK(float_bits(z.x) == 0u && float_bits(z.y) == 0u, "get_2d before start");
    LAST(a, ZT_ERR_BAD_STATE);
    CHECK(zt_get_1d_array(a, N1) == NULL, "1D array before start");
    LAST(a, ZT_ERR_BAD_STATE);
    CHECK(zt_get_2d_array(a, N2) == NULL, "2D array before start");
    LAST(a, ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_pixel_1d(a, 0, f), ZT_ERR_BAD_STATE);
    LAST(a, ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_pixel_2d(a, 0, q), ZT_ERR_BAD_STATE);
    /* NULL output and negative dimension are wrong in any state */
    {
        zt_status st = zt_pixel_1d(a, 0, NULL);
        CHECK(st == ZT_ERR_INVALID_ARGUMENT || st == ZT_ERR_BAD_STATE, "pixel_1d NULL early");
        st = zt_pixel_2d(a, -1, q);
        CHECK(st == ZT_ERR_INVALID_ARGUMENT || st == ZT_ERR_BAD_STATE, "pixel_2d -1 early");
    }
    CHECK(zt_set_sample_number(a, -1) == 0, "set(-1) before start");
    /* a clone of a fresh sampler is fresh too */
    {
        zt_sampler *k = NULL;
        CHECK_STATUS(zt_sampler_clone(a, c->mode == ZT_MODE_PIXEL ? 77u : 0u, &k), ZT_OK);
        if (k) {
            CHECK(zt_start_next_sample(k) == 0, "clone not started either");
            LAST(k, ZT_ERR_BAD_STATE);
            zt_sampler_destroy(k);
        }
    }
    pixel_agrees(a, b, -2, 3, c->name);
    zt_sampler_destroy(a);
    zt_sampler_destroy(b);
}

/* In the middle of a sample: bad calls must not move the dimension
 * counters, the array cursors, the sample or (PBRT3) the RNG. */
static void test_mid_sample(const cfg *c)
{
    zt_sampler *a = make(c), *b = make(c);
    float f[SPP];
    zt_float2 q[SPP];
    int32_t wrong_n[] = {0, 1, N1 * 2, -1, INT32_MAX, INT32_MIN};
    size_t i;
    if (!a || !b)
        return;
    CHECK_STATUS(zt_start_pixel(a, 1, 1), ZT_OK);
    CHECK_STATUS(zt_start_pixel(b, 1, 1), ZT_OK);
    CHECK(zt_set_sample_number(a, 3) == 1 && zt_set_sample_number(b, 3) == 1, "sample 3");
    gets_agree(a, b, 2, 0, c->name);
    /* requests after start */
    CHECK_STATUS(zt_request_1d_array(a, 4), ZT_ERR_BAD_STATE);
    LAST(a, ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_request_2d_array(a, 0), ZT_ERR_BAD_STATE);
    {
        zt_status st = zt_request_2d_array(a, -1); /* both rules broken: either */
        CHECK(st == ZT_ERR_BAD_STATE || st == ZT_ERR_INVALID_ARGUMENT, "request(-1) late");
    }
    /* arrays with wrong counts, then the right one still comes first */
    for (i = 0; i < sizeof wrong_n / sizeof wrong_n[0]; ++i) {
        CHECK(zt_get_1d_array(a, wrong_n[i]) == NULL, "wrong 1D count %d", (int)wrong_n[i]);
        LAST(a, ZT_ERR_ARRAY_MISMATCH);
        CHECK(zt_get_2d_array(a, wrong_n[i] == N2 ? N1 : wrong_n[i]) == NULL, "wrong 2D count");
        LAST(a, ZT_ERR_ARRAY_MISMATCH);
    }
    /* the negative index, bad bulk calls, bad clone calls */
    CHECK(zt_set_sample_number(a, -1) == 0, "set(-1)");
    LAST(a, ZT_ERR_INVALID_ARGUMENT);
    CHECK(zt_set_sample_number(a, INT64_MIN) == 0, "set(INT64_MIN)");
    LAST(a, ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_1d(a, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    LAST(a, ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_2d(a, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_1d(a, -1, f), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_2d(a, INT32_MIN, q), ZT_ERR_INVALID_ARGUMENT);
    if (c->mode == ZT_MODE_PBRT3) {
        /* only the 4 sampled dimensions are tables; the rest are draws */
        CHECK_STATUS(zt_pixel_1d(a, 4, f), ZT_ERR_INVALID_ARGUMENT);
        CHECK_STATUS(zt_pixel_2d(a, INT32_MAX, q), ZT_ERR_INVALID_ARGUMENT);
    }
    LAST(a, ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sampler_clone(a, 1, NULL), ZT_ERR_INVALID_ARGUMENT);
    LAST(a, ZT_ERR_INVALID_ARGUMENT); /* clone is const: unchanged */
    /* now the rest of the sample, the arrays in order, and more pixels */
    gets_agree(a, b, 4, 1, c->name);
    CHECK(zt_get_1d_array(a, N1) == NULL, "%s: the 1D array was handed out once", c->name);
    LAST(a, ZT_ERR_ARRAY_MISMATCH);
    CHECK(zt_start_next_sample(a) == 1 && zt_start_next_sample(b) == 1, "sample 4");
    gets_agree(a, b, 6, 1, c->name);
    pixel_agrees(a, b, INT32_MAX, INT32_MIN, c->name);
    zt_sampler_destroy(a);
    zt_sampler_destroy(b);
}

/* Past the last sample: gets and arrays fail and draw nothing; going back
 * by zt_set_sample_number works. */
static void test_past_end(const cfg *c)
{
    zt_sampler *a = make(c), *b = make(c);
    int64_t idx[] = {SPP, SPP + 1, INT64_MAX};
    size_t i;
    zt_float2 z;
    if (!a || !b)
        return;
    CHECK_STATUS(zt_start_pixel(a, 0, 9), ZT_OK);
    CHECK_STATUS(zt_start_pixel(b, 0, 9), ZT_OK);
    CHECK(zt_set_sample_number(a, SPP - 1) == 1 && zt_set_sample_number(b, SPP - 1) == 1, "last");
    CHECK(zt_start_next_sample(a) == 0 && zt_start_next_sample(b) == 0, "past the end");
    LAST(a, ZT_OK);
    for (i = 0; i < 3; ++i) {
        CHECK(float_bits(zt_get_1d(a)) == 0u, "get_1d past the end");
        LAST(a, ZT_ERR_BAD_STATE);
        z = zt_get_2d(a);
        CHECK(float_bits(z.x) == 0u && float_bits(z.y) == 0u, "get_2d past the end");
        LAST(a, ZT_ERR_BAD_STATE);
        CHECK(zt_get_1d_array(a, N1) == NULL, "1D array past the end");
        LAST(a, ZT_ERR_BAD_STATE);
        CHECK(zt_get_2d_array(a, N2) == NULL, "2D array past the end");
        LAST(a, ZT_ERR_BAD_STATE);
        CHECK(zt_start_next_sample(a) == 0, "still past the end");
        CHECK(zt_set_sample_number(a, idx[i]) == 0, "index %lld accepted, returns 0",
              (long long)idx[i]);
        LAST(a, ZT_OK);
    }
    /* the twin took none of those; back into the pixel on both */
    CHECK(zt_set_sample_number(a, 2) == 1 && zt_set_sample_number(b, 2) == 1, "back to 2");
    gets_agree(a, b, 6, 1, c->name);
    pixel_agrees(a, b, 0, 10, c->name);
    zt_sampler_destroy(a);
    zt_sampler_destroy(b);
}

/* Bad options never give a handle and never touch *out. */
static void test_bad_options(void)
{
    zt_options o;
    zt_sampler *keep = (zt_sampler *)(void *)&o, *out;
    static union {
        zt_options o;
        unsigned char b[4096];
    } big; /* aligned as zt_options */
    int i;
    for (i = 0; i < 9; ++i) {
        zt_options_init(&o);
        switch (i) {
        case 0: o.struct_size = 0; break;
        case 1: o.struct_size = 7; break;
        case 2: o.struct_size = 4097; break;
        case 3: o.struct_size = UINT32_MAX; break;
        case 4: o.mode = INT32_MIN; break;
        case 5: o.scramble = INT32_MAX; break;
        case 6: o.samples_per_pixel = INT64_MIN; break;
        case 7: o.flags = UINT32_MAX; break;
        default: o.reserved = UINT32_MAX; break;
        }
        out = keep;
        CHECK_STATUS(zt_sampler_create(&o, &out), ZT_ERR_INVALID_ARGUMENT);
        CHECK(out == keep, "bad options %d leave *out", i);
    }
    /* a newer caller's struct with a nonzero byte the library does not know */
    memset(&big, 0, sizeof big);
    zt_options_init(&big.o);
    big.o.struct_size = (uint32_t)sizeof big.b;
    big.b[sizeof(zt_options) + 5] = 1;
    out = keep;
    CHECK_STATUS(zt_sampler_create(&big.o, &out), ZT_ERR_UNSUPPORTED);
    CHECK(out == keep, "unsupported options leave *out");
}

int main(void)
{
    size_t i;
    test_null_handles();
    test_status_strings();
    test_stateless_bad();
    test_bad_options();
    for (i = 0; i < sizeof configs / sizeof configs[0]; ++i) {
        test_counts(&configs[i]);
        test_before_start(&configs[i]);
        test_mid_sample(&configs[i]);
        test_past_end(&configs[i]);
    }
    return check_report("test_bad_input");
}
