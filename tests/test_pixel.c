/* test_pixel.c - ZT_MODE_PIXEL: exact (0,2) nets on the floats for every
 * aligned power-of-two block of samples (all shapes up to m = 16), array
 * stratification and union, determinism under reordering, random access
 * and cloning, decorrelation, the NO_SHUFFLE artifact, huge spp, memory. */
#if defined(__linux__) && !defined(_DEFAULT_SOURCE)
#define _DEFAULT_SOURCE /* mallinfo2 */
#endif
#include <math.h>
#include <stdlib.h>
#if defined(__GLIBC__) || defined(__linux__)
#include <malloc.h>
#endif

#include "check.h"
#include "nets.h"
#include "zerotwo.h"

static zt_sampler *make(int64_t spp, int32_t scramble, uint64_t seed, uint32_t flags)
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_options_init(&o);
    o.samples_per_pixel = spp;
    o.scramble = scramble;
    o.seed = seed;
    o.flags = flags;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    return s;
}

static const char *scramble_name(int32_t s)
{
    return s == ZT_SCRAMBLE_OWEN ? "owen" : s == ZT_SCRAMBLE_XOR ? "xor" : "none";
}

/* Every aligned block of 2^m samples, m = 0..log_n, a net / stratified. */
static int all_blocks_nets(const uint32_t *xs, const uint32_t *ys, unsigned log_n)
{
    unsigned m;
    for (m = 0; m <= log_n; ++m) {
        uint32_t start;
        for (start = 0; start < (1u << log_n); start += 1u << m)
            if (ys ? !is_net_u32(xs + start, ys + start, m) : !is_stratified_u32(xs + start, m))
                return 0;
    }
    return 1;
}

static void test_nets_on_floats(void)
{
    enum { LOG = 16, SPP = 1 << LOG };
    static zt_float2 p[SPP];
    static float f[SPP];
    static uint32_t xs[SPP], ys[SPP];
    int32_t scrambles[] = {ZT_SCRAMBLE_OWEN, ZT_SCRAMBLE_XOR, ZT_SCRAMBLE_NONE};
    int32_t pixels[][2] = {{0, 0}, {-7, 123456}, {INT32_MAX, INT32_MIN}};
    int32_t dims[] = {0, 3, 40}; /* 40: past the cache */
    uint64_t seeds[] = {0, UINT64_MAX};
    size_t sc, px, d;
    for (sc = 0; sc < 3; ++sc)
        for (px = 0; px < 3; ++px) {
            zt_sampler *s = make(SPP, scrambles[sc], seeds[px % 2], 0);
            zt_start_pixel(s, pixels[px][0], pixels[px][1]);
            for (d = 0; d < 3; ++d) {
                uint32_t i;
                int range = 1;
                /* the 2D dimension and the 1D dimension of the same index */
                if (d != 1 || px == 0) {
                    CHECK_STATUS(zt_pixel_2d(s, dims[d], p), ZT_OK);
                    for (i = 0; i < SPP; ++i) {
                        range &= p[i].x >= 0.0f && p[i].x < 1.0f && p[i].y >= 0.0f && p[i].y < 1.0f;
                        xs[i] = fixed_of(p[i].x);
                        ys[i] = fixed_of(p[i].y);
                    }
                    CHECK(range, "%s: 2D floats in [0,1)", scramble_name(scrambles[sc]));
                    CHECK(all_blocks_nets(xs, ys, LOG),
                          "%s pixel (%d,%d) 2D dim %d: every aligned block of 2^m samples is a net",
                          scramble_name(scrambles[sc]), pixels[px][0], pixels[px][1], dims[d]);
                }
                CHECK_STATUS(zt_pixel_1d(s, dims[d], f), ZT_OK);
                for (i = 0; i < SPP; ++i) {
                    range &= f[i] >= 0.0f && f[i] < 1.0f;
                    xs[i] = fixed_of(f[i]);
                }
                CHECK(range, "1D floats in [0,1)");
                CHECK(all_blocks_nets(xs, NULL, LOG), "%s 1D dim %d: every aligned block stratified",
                      scramble_name(scrambles[sc]), dims[d]);
            }
            zt_sampler_destroy(s);
        }
}

/* pbrt-v3's rounding conversion moves 0x7fffffff onto 0.5, so the two
 * points {0x7fffffff, 0xffffffff} of a stratified pair both land in
 * [0.5, 1).  PIXEL mode's truncation keeps every point in its stratum. */
static void test_rounding_case(void)
{
    float f[2];
    uint32_t u[2], t[2];
    zt_van_der_corput(2, 0x7fffffffu, f); /* pbrt-v3 conversion, kept */
    zt_van_der_corput_u32(2, 0x7fffffffu, u);
    t[0] = fixed_of(f[0]);
    t[1] = fixed_of(f[1]);
    CHECK(is_stratified_u32(u, 1), "the 32-bit pair is stratified");
    CHECK(!is_stratified_u32(t, 1), "pbrt's rounding breaks it (0x7fffffff -> 0.5)");
    t[0] = fixed_of((float)(u[0] >> 8) * 0x1p-24f);
    t[1] = fixed_of((float)(u[1] >> 8) * 0x1p-24f);
    CHECK(is_stratified_u32(t, 1), "the exact conversion keeps it");
}

static void test_arrays(void)
{
    enum { LOG_SPP = 8, SPP = 1 << LOG_SPP, LOG_N = 4, N = 1 << LOG_N };
    static uint32_t ux[SPP * N], uy[SPP * N], u1[SPP * 2];
    int32_t sc;
    for (sc = 0; sc <= 2; ++sc) {
        zt_sampler *s = make(SPP, sc, 42, 0);
        int i, e, each = 1, each1 = 1;
        CHECK_STATUS(zt_request_2d_array(s, N), ZT_OK);
        CHECK_STATUS(zt_request_1d_array(s, 2), ZT_OK);
        CHECK_STATUS(zt_request_2d_array(s, 1), ZT_OK);
        zt_start_pixel(s, 5, -9);
        for (i = 0; i < SPP; ++i) {
            const zt_float2 *a;
            const float *b;
            zt_set_sample_number(s, i);
            a = zt_get_2d_array(s, N);
            b = zt_get_1d_array(s, 2);
            CHECK(zt_get_2d_array(s, 1) != NULL, "third array");
            for (e = 0; e < N; ++e) {
                ux[i * N + e] = fixed_of(a[e].x);
                uy[i * N + e] = fixed_of(a[e].y);
            }
            u1[2 * i] = fixed_of(b[0]);
            u1[2 * i + 1] = fixed_of(b[1]);
            each &= all_blocks_nets(ux + i * N, uy + i * N, LOG_N);
            each1 &= is_stratified_u32(u1 + 2 * i, 1);
        }
        CHECK(each, "%s: each sample's 16-point array is a net", scramble_name(sc));
        CHECK(each1, "%s: each sample's 2-value 1D array is stratified", scramble_name(sc));
        /* every aligned block of samples: the union of their arrays */
        CHECK(all_blocks_nets(ux, uy, LOG_SPP + LOG_N),
              "%s: unions over aligned sample blocks are nets (whole pixel: 4096 points)",
              scramble_name(sc));
        CHECK(all_blocks_nets(u1, NULL, LOG_SPP + 1), "%s: 1D array unions stratified",
              scramble_name(sc));
        zt_sampler_destroy(s);
    }
}

/* The value of (pixel, sample, dimension) does not depend on how it was
 * reached. */
static void test_determinism(void)
{
    enum { SPP = 64 };
    static zt_float2 ref2[3][4][SPP];
    static float ref1[3][4][SPP];
    int32_t px[3][2] = {{3, 4}, {-1, -1}, {INT32_MIN, INT32_MAX}};
    zt_sampler *a = make(SPP, ZT_SCRAMBLE_OWEN, 7, 0), *b, *c = NULL;
    int p, i, d, ok = 1;
    /* reference: bulk */
    for (p = 0; p < 3; ++p) {
        zt_start_pixel(a, px[p][0], px[p][1]);
        for (d = 0; d < 4; ++d) {
            zt_pixel_2d(a, d == 3 ? 36 : d, ref2[p][d]);
            zt_pixel_1d(a, d, ref1[p][d]);
        }
    }
    /* the next-sample loop, pixels in reverse order, 2D and 1D gets
     * interleaved, dimensions 3..35 skipped */
    b = make(SPP, ZT_SCRAMBLE_OWEN, 7, 0);
    for (p = 2; p >= 0; --p) {
        zt_start_pixel(b, px[p][0], px[p][1]);
        i = 0;
        do {
            zt_float2 v;
            for (d = 0; d < 3; ++d) {
                v = zt_get_2d(b);
                ok &= float_bits(v.x) == float_bits(ref2[p][d][i].x) &&
                      float_bits(v.y) == float_bits(ref2[p][d][i].y);
                ok &= float_bits(zt_get_1d(b)) == float_bits(ref1[p][d][i]);
            }
            for (d = 3; d < 36; ++d)
                (void)zt_get_2d(b);
            v = zt_get_2d(b); /* dimension 36 */
            ok &= float_bits(v.x) == float_bits(ref2[p][3][i].x) &&
                  float_bits(v.y) == float_bits(ref2[p][3][i].y);
            ok &= float_bits(zt_get_1d(b)) == float_bits(ref1[p][3][i]);
            ++i;
        } while (zt_start_next_sample(b));
        ok &= i == SPP;
    }
    CHECK(ok, "the next-sample loop, other pixel order, gives the bulk values");
    /* random access, in a scrambled order, each dimension by itself */
    ok = 1;
    CHECK_STATUS(zt_sampler_clone(a, 7, &c), ZT_OK);
    for (p = 0; p < 3; ++p) {
        zt_start_pixel(c, px[p][0], px[p][1]);
        for (i = 0; i < SPP; ++i) {
            int k = (i * 37 + 11) % SPP;
            zt_float2 v;
            zt_set_sample_number(c, k);
            for (d = 0; d < 3; ++d) {
                v = zt_get_2d(c);
                ok &= float_bits(v.x) == float_bits(ref2[p][d][k].x) &&
                      float_bits(v.y) == float_bits(ref2[p][d][k].y);
            }
            for (d = 3; d < 36; ++d)
                (void)zt_get_2d(c);
            v = zt_get_2d(c); /* dimension 36 */
            ok &= float_bits(v.x) == float_bits(ref2[p][3][k].x) &&
                  float_bits(v.y) == float_bits(ref2[p][3][k].y);
        }
    }
    CHECK(ok, "random access and a clone with the same seed give the same bits");
    zt_sampler_destroy(c);
    /* another seed gives other values; clone(seed) == create(seed) */
    {
        zt_sampler *d9 = make(SPP, ZT_SCRAMBLE_OWEN, 9, 0), *c9 = NULL;
        static zt_float2 x9[SPP], y9[SPP];
        CHECK_STATUS(zt_sampler_clone(a, 9, &c9), ZT_OK);
        zt_start_pixel(d9, 3, 4);
        zt_start_pixel(c9, 3, 4);
        zt_pixel_2d(d9, 0, x9);
        zt_pixel_2d(c9, 0, y9);
        CHECK(memcmp(x9, y9, sizeof x9) == 0, "clone(9) equals a fresh sampler with seed 9");
        CHECK(memcmp(x9, ref2[0][0], sizeof x9) != 0, "seed 9 differs from seed 7");
        zt_sampler_destroy(d9);
        zt_sampler_destroy(c9);
    }
    zt_sampler_destroy(a);
    zt_sampler_destroy(b);
}

/* Occupied cells of a 16x16 grid by the pairs (u[i], v[i]): about 256
 * for independent patterns (4096 points, 16 per cell: P(a cell empty) =
 * (1 - 1/256)^4096 ~ 1e-7), 16 when one value fixes the other's stratum. */
static int occupied_cells(const float *u, const float *v, int n, int stride)
{
    unsigned char grid[256];
    int i, k = 0;
    memset(grid, 0, sizeof grid);
    for (i = 0; i < n; ++i)
        grid[(int)(u[i * stride] * 16.0f) * 16 + (int)(v[i * stride] * 16.0f)] = 1;
    for (i = 0; i < 256; ++i)
        k += grid[i];
    return k;
}

static double correlation(const float *u, const float *v, int n, int stride)
{
    double su = 0, sv = 0, suu = 0, svv = 0, suv = 0;
    int i;
    for (i = 0; i < n; ++i) {
        double a = u[i * stride], b = v[i * stride];
        su += a;
        sv += b;
        suu += a * a;
        svv += b * b;
        suv += a * b;
    }
    su /= n;
    sv /= n;
    return (suv / n - su * sv) / sqrt((suu / n - su * su) * (svv / n - sv * sv));
}

static void test_decorrelation(void)
{
    enum { SPP = 4096 };
    static zt_float2 d0[SPP], d1[SPP], n0[SPP];
    static float e0[SPP];
    /* Pearson r of independent uniform pairs has sd 1/sqrt(n) = 0.0156;
     * a scrambled net's variance is at most e times that of independent
     * samples (Owen 1997), so 6 * sqrt(e) / sqrt(n) = 0.154 bounds it. */
    const double bound = 6.0 * sqrt(2.718281828) / sqrt((double)SPP);
    uint32_t flags[2] = {0, ZT_FLAG_NO_SHUFFLE};
    int f;
    for (f = 0; f < 2; ++f) {
        zt_sampler *s = make(SPP, ZT_SCRAMBLE_OWEN, 3, flags[f]);
        int cells_dims, cells_1d2d, cells_pix;
        double r1, r2, r3, r4;
        zt_start_pixel(s, 10, 10);
        zt_pixel_2d(s, 0, d0);
        zt_pixel_2d(s, 1, d1);
        zt_pixel_1d(s, 0, e0);
        zt_start_pixel(s, 11, 10); /* the neighbour */
        zt_pixel_2d(s, 0, n0);
        cells_dims = occupied_cells(&d0[0].x, &d1[0].x, SPP, 2);
        cells_1d2d = occupied_cells(e0, &d0[0].y, SPP, 1);
        cells_pix = occupied_cells(&d0[0].x, &n0[0].x, SPP, 2);
        r1 = correlation(&d0[0].x, &d1[0].x, SPP, 2);
        r2 = correlation(&d0[0].x, &d1[0].y, SPP, 2);
        r3 = correlation(e0, &d0[0].x, SPP, 1);
        r4 = correlation(&d0[0].x, &n0[0].x, SPP, 2);
        if (f == 0) {
            CHECK(cells_dims == 256, "dims 0 and 1 fill the 16x16 grid: %d", cells_dims);
            CHECK(cells_1d2d == 256, "1D dim 0 vs 2D dim 0 y: %d", cells_1d2d);
            CHECK(cells_pix == 256, "neighbouring pixels: %d", cells_pix);
            CHECK(fabs(r1) < bound && fabs(r2) < bound && fabs(r3) < bound && fabs(r4) < bound,
                  "correlations %.4f %.4f %.4f %.4f below %.3f", r1, r2, r3, r4, bound);
        } else {
            /* the artifact the shuffle removes: one dimension's stratum
             * decides the other's */
            CHECK(cells_dims == 16, "NO_SHUFFLE: dims 0 and 1 on 16 cells only: %d", cells_dims);
            /* and so do neighbouring pixels: only the scramble differs */
            CHECK(cells_pix == 16, "NO_SHUFFLE: neighbours on 16 cells: %d", cells_pix);
        }
        zt_sampler_destroy(s);
    }
}

/* spp 2^31: random access to the last sample, arrays at the 2^32 limit,
 * with no per-sample storage. */
static void test_huge_spp(void)
{
    const int64_t spp = (int64_t)1 << 31;
    zt_sampler *s = make(spp, ZT_SCRAMBLE_OWEN, 1, 0), *c = NULL;
    zt_float2 v, w;
    const zt_float2 *a;
    float f, g;
    CHECK(zt_samples_per_pixel(s) == spp, "spp 2^31");
    CHECK_STATUS(zt_request_2d_array(s, 2), ZT_OK);                /* 2^32: the limit */
    CHECK_STATUS(zt_request_2d_array(s, 4), ZT_ERR_TOO_LARGE);     /* one past */
    CHECK_STATUS(zt_request_1d_array(s, 1 << 30), ZT_ERR_TOO_LARGE);
    CHECK_STATUS(zt_sampler_clone(s, 1, &c), ZT_OK);
    zt_start_pixel(s, -3, 3);
    zt_start_pixel(c, -3, 3);
    CHECK(zt_set_sample_number(s, spp - 1) == 1, "the last sample exists");
    CHECK(zt_set_sample_number(s, spp) == 0, "one past does not");
    zt_set_sample_number(s, spp - 1);
    v = zt_get_2d(s);
    f = zt_get_1d(s);
    a = zt_get_2d_array(s, 2);
    CHECK(a != NULL && a[0].x < 1.0f && a[1].y < 1.0f, "the last sample's array");
    CHECK(v.x >= 0.0f && v.x < 1.0f && v.y >= 0.0f && v.y < 1.0f && f >= 0.0f && f < 1.0f,
          "last sample in [0,1)");
    zt_set_sample_number(c, spp - 1);
    w = zt_get_2d(c);
    g = zt_get_1d(c);
    CHECK(float_bits(v.x) == float_bits(w.x) && float_bits(v.y) == float_bits(w.y) &&
              float_bits(f) == float_bits(g), "the clone agrees at sample 2^31 - 1");
    /* The pair of the last two samples is a 2-point net (stratified in x
     * and in y): an aligned block at the very end of the range. */
    {
        uint32_t xs[2], ys[2];
        zt_set_sample_number(s, spp - 2);
        w = zt_get_2d(s);
        xs[0] = fixed_of(w.x), ys[0] = fixed_of(w.y);
        xs[1] = fixed_of(v.x), ys[1] = fixed_of(v.y);
        CHECK(is_net_u32(xs, ys, 1), "the last aligned pair is a net");
    }
    zt_sampler_destroy(s);
    zt_sampler_destroy(c);
}

#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
static size_t heap_in_use(void)
{
    struct mallinfo2 mi = mallinfo2();
    return mi.uordblks + mi.hblkhd;
}
#define HAVE_HEAP_IN_USE 1
#endif

/* Memory does not grow with spp: a sampler at 2^20 (and 2^31) samples
 * uses what one at 16 uses, arrays aside (one sample's worth). */
static void test_memory(void)
{
#ifdef HAVE_HEAP_IN_USE
    int64_t spps[3] = {16, (int64_t)1 << 20, (int64_t)1 << 31};
    size_t used[3];
    int k;
    for (k = 0; k < 3; ++k) {
        size_t before = heap_in_use();
        zt_sampler *s = make(spps[k], ZT_SCRAMBLE_OWEN, 0, 0);
        int64_t i;
        zt_request_2d_array(s, 4);
        zt_start_pixel(s, 0, 0);
        /* walk 2^20 samples of the big pixels (all of the 2^20 one) */
        for (i = 0; i < (spps[k] < ((int64_t)1 << 20) ? spps[k] : ((int64_t)1 << 20)); ++i) {
            zt_set_sample_number(s, i);
            (void)zt_get_2d(s);
            (void)zt_get_2d_array(s, 4);
        }
        used[k] = heap_in_use() - before;
        zt_sampler_destroy(s);
    }
    if (used[0] == 0) {
        fprintf(stderr, "note: the allocator reports no heap use here (sanitizer?); "
                        "memory check not applicable\n");
        return;
    }
    /* equal up to the allocator's chunk rounding (tens of bytes); one
     * byte per sample would be a megabyte */
    CHECK(used[1] <= used[0] + 256 && used[2] <= used[0] + 256,
          "heap in use: %zu bytes at spp 16, %zu at 2^20, %zu at 2^31", used[0], used[1], used[2]);
    /* the block cache (32 dimensions x 64 samples of 1D and 2D values, 24
     * KiB), the pixel's keys (1 KiB), the array's block (64 samples x 4
     * points, 2 KiB) */
    CHECK(used[0] < 30720, "a sampler with one array stays small: %zu bytes", used[0]);
#else
    fprintf(stderr, "note: no mallinfo2 on this libc; memory check not applicable\n");
#endif
}

/* A pixel does not depend on the calls made for the one before: a
 * sampler left mid-sample (no final zt_start_next_sample) starts the next
 * pixel at dimension 0 (PBRT3 mode keeps pbrt-v3's carry-over instead). */
static void test_start_pixel_resets_dimensions(void)
{
    zt_sampler *a = make(4, ZT_SCRAMBLE_OWEN, 5, 0), *b = make(4, ZT_SCRAMBLE_OWEN, 5, 0);
    zt_float2 u, v;
    zt_start_pixel(a, 0, 0);
    (void)zt_get_2d(a);
    (void)zt_get_2d(a);
    (void)zt_get_1d(a);
    zt_start_pixel(a, 1, 0);
    zt_start_pixel(b, 1, 0);
    u = zt_get_2d(a);
    v = zt_get_2d(b);
    CHECK(float_bits(u.x) == float_bits(v.x) && float_bits(u.y) == float_bits(v.y),
          "after a half-used pixel, the next starts at dimension 0");
    CHECK(float_bits(zt_get_1d(a)) == float_bits(zt_get_1d(b)), "1D too");
    zt_sampler_destroy(a);
    zt_sampler_destroy(b);
}

int main(void)
{
    test_start_pixel_resets_dimensions();
    test_nets_on_floats();
    test_rounding_case();
    test_arrays();
    test_determinism();
    test_decorrelation();
    test_huge_spp();
    test_memory();
    return check_report("test_pixel");
}
