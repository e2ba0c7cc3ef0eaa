/* digest.c - print a digest of the bits of a fixed set of calls: PBRT3
 * mode (plain, NO_SHUFFLE, FALLBACK_X_FIRST) and PIXEL mode with every
 * scramble (Owen, XOR, none; with and without the shuffle), arrays,
 * random access, bulk calls, clones, negative and extreme pixels, and the
 * stateless sequences.  One line per case: its name, how many words were
 * hashed, and their FNV-1a 64 hash; the last line hashes everything.
 *
 * tests/determinism/run.sh builds this against the library built by make
 * and by meson, with gcc and clang, at -O0 and -O2, and requires the same
 * output from all eight: the same bits on every build (SPEC.md). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "zerotwo.h"

typedef struct digest {
    uint64_t h;
    unsigned long n;
} digest;

static uint64_t all = 0xcbf29ce484222325ULL;
static int failures = 0;

static void put(digest *d, uint32_t w)
{
    int i;
    for (i = 0; i < 4; ++i) {
        d->h = (d->h ^ ((w >> (8 * i)) & 0xffu)) * 0x100000001b3ULL;
        all = (all ^ ((w >> (8 * i)) & 0xffu)) * 0x100000001b3ULL;
    }
    ++d->n;
}

static void put_f(digest *d, float f)
{
    uint32_t w;
    memcpy(&w, &f, sizeof w);
    put(d, w);
}

static void put_2(digest *d, zt_float2 p)
{
    put_f(d, p.x);
    put_f(d, p.y);
}

static void start(digest *d)
{
    d->h = 0xcbf29ce484222325ULL;
    d->n = 0;
}

static void finish(const char *name, const digest *d)
{
    printf("%-28s %8lu %016llx\n", name, d->n, (unsigned long long)d->h);
}

static void expect(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "digest: %s failed\n", what);
        ++failures;
    }
}

static const int32_t pixels[][2] = {
    {0, 0}, {1, 0}, {-3, 7}, {INT32_MAX, INT32_MIN}, {INT32_MIN, -1}};

/* Every sample of every pixel: 6 1D and 6 2D values (PBRT3: beyond the 4
 * sampled dimensions, the RNG fallback), every array; then pixel_1d/2d. */
static void run_pixels(digest *d, zt_sampler *s, int pbrt3)
{
    size_t p;
    int j;
    float *bulk1 = (float *)malloc(16 * sizeof *bulk1);
    zt_float2 *bulk2 = (zt_float2 *)malloc(16 * sizeof *bulk2);
    expect(bulk1 && bulk2, "malloc");
    for (p = 0; p < sizeof pixels / sizeof pixels[0] && bulk1 && bulk2; ++p) {
        expect(zt_start_pixel(s, pixels[p][0], pixels[p][1]) == ZT_OK, "start_pixel");
        do {
            const float *a1;
            const zt_float2 *a2;
            for (j = 0; j < 6; ++j)
                put_f(d, zt_get_1d(s));
            for (j = 0; j < 6; ++j)
                put_2(d, zt_get_2d(s));
            a1 = zt_get_1d_array(s, 4);
            a2 = zt_get_2d_array(s, 8);
            expect(a1 && a2 && zt_get_1d_array(s, 0) != NULL, "arrays");
            for (j = 0; a1 && j < 4; ++j)
                put_f(d, a1[j]);
            for (j = 0; a2 && j < 8; ++j)
                put_2(d, a2[j]);
        } while (zt_start_next_sample(s));
        expect(zt_pixel_1d(s, 0, bulk1) == ZT_OK, "pixel_1d");
        expect(zt_pixel_2d(s, pbrt3 ? 3 : 9, bulk2) == ZT_OK, "pixel_2d");
        for (j = 0; j < 16; ++j) {
            put_f(d, bulk1[j]);
            put_2(d, bulk2[j]);
        }
    }
    free(bulk1);
    free(bulk2);
}

static void sampler_case(const char *name, int32_t mode, int32_t scramble, uint32_t flags,
                         uint64_t seed)
{
    zt_options o;
    zt_sampler *s = NULL, *c = NULL;
    digest d;
    start(&d);
    zt_options_init(&o);
    o.mode = mode;
    o.scramble = scramble;
    o.flags = flags;
    o.seed = seed;
    o.samples_per_pixel = 16;
    expect(zt_sampler_create(&o, &s) == ZT_OK, name);
    if (!s)
        return;
    expect(zt_request_1d_array(s, 4) == ZT_OK && zt_request_2d_array(s, 8) == ZT_OK &&
               zt_request_1d_array(s, 0) == ZT_OK, "requests");
    run_pixels(&d, s, mode == ZT_MODE_PBRT3);
    /* A clone per "tile", as pbrt-v3's integrator does. */
    expect(zt_sampler_clone(s, 5, &c) == ZT_OK, "clone");
    if (c) {
        run_pixels(&d, c, mode == ZT_MODE_PBRT3);
        zt_sampler_destroy(c);
    }
    if (mode == ZT_MODE_PIXEL) {
        /* Random access, backwards. */
        int64_t i;
        expect(zt_start_pixel(s, 12, -34) == ZT_OK, "start_pixel");
        for (i = 15; i >= 0; i -= 3) {
            zt_set_sample_number(s, i);
            put_f(&d, zt_get_1d(s));
            put_2(&d, zt_get_2d(s));
        }
    }
    zt_sampler_destroy(s);
    finish(name, &d);
}

/* PIXEL mode at 2^31 samples: the last ones by random access. */
static void big_case(const char *name, int32_t scramble)
{
    zt_options o;
    zt_sampler *s = NULL;
    digest d;
    int64_t idx[] = {0, 1, ((int64_t)1 << 31) - 1, ((int64_t)1 << 31) - 2, (int64_t)1 << 30,
                     123456789};
    size_t i;
    start(&d);
    zt_options_init(&o);
    o.scramble = scramble;
    o.samples_per_pixel = (int64_t)1 << 31;
    o.seed = 0xffffffffffffffffULL;
    expect(zt_sampler_create(&o, &s) == ZT_OK, name);
    if (!s)
        return;
    expect(zt_request_2d_array(s, 2) == ZT_OK, "request 2 at 2^31");
    expect(zt_start_pixel(s, -1, INT32_MAX) == ZT_OK, "start_pixel");
    for (i = 0; i < sizeof idx / sizeof idx[0]; ++i) {
        const zt_float2 *a;
        expect(zt_set_sample_number(s, idx[i]) == 1, "set");
        put_f(&d, zt_get_1d(s));
        put_2(&d, zt_get_2d(s));
        a = zt_get_2d_array(s, 2);
        expect(a != NULL, "array");
        if (a) {
            put_2(&d, a[0]);
            put_2(&d, a[1]);
        }
    }
    zt_sampler_destroy(s);
    finish(name, &d);
}

static void stateless_case(void)
{
    enum { N = 1000 };
    static float f[2 * N];
    static uint32_t u[2 * N];
    uint32_t scr[] = {0u, 0xffffffffu, 0x12345678u, 0x7fffffffu};
    uint64_t seeds[] = {0u, 1u, 0xffffffffffffffffULL};
    size_t k, i;
    digest d;
    start(&d);
    for (k = 0; k < 4; ++k) {
        expect(zt_van_der_corput(N, scr[k], f) == ZT_OK, "vdc");
        for (i = 0; i < N; ++i)
            put_f(&d, f[i]);
        expect(zt_sobol02(N, scr[k], ~scr[k], (zt_float2 *)(void *)f) == ZT_OK, "sobol02");
        for (i = 0; i < 2 * N; ++i)
            put_f(&d, f[i]);
        expect(zt_sobol02_u32(N, scr[k], scr[3 - k], u) == ZT_OK, "sobol02_u32");
        for (i = 0; i < 2 * N; ++i)
            put(&d, u[i]);
    }
    finish("stateless/pbrt", &d);
    start(&d);
    for (k = 0; k < 3; ++k) {
        expect(zt_sobol02_owen(N, seeds[k], (zt_float2 *)(void *)f) == ZT_OK, "owen");
        for (i = 0; i < 2 * N; ++i)
            put_f(&d, f[i]);
    }
    finish("stateless/owen", &d);
}

int main(void)
{
    sampler_case("pbrt3/xor", ZT_MODE_PBRT3, ZT_SCRAMBLE_DEFAULT, 0, 0);
    sampler_case("pbrt3/xor/no-shuffle", ZT_MODE_PBRT3, ZT_SCRAMBLE_XOR, ZT_FLAG_NO_SHUFFLE, 0);
    sampler_case("pbrt3/xor/fallback-x-first", ZT_MODE_PBRT3, ZT_SCRAMBLE_XOR,
                 ZT_FLAG_FALLBACK_X_FIRST, 0);
    sampler_case("pixel/owen", ZT_MODE_PIXEL, ZT_SCRAMBLE_OWEN, 0, 0);
    sampler_case("pixel/owen/seed-max", ZT_MODE_PIXEL, ZT_SCRAMBLE_DEFAULT, 0,
                 0xffffffffffffffffULL);
    sampler_case("pixel/owen/no-shuffle", ZT_MODE_PIXEL, ZT_SCRAMBLE_OWEN, ZT_FLAG_NO_SHUFFLE, 3);
    sampler_case("pixel/xor", ZT_MODE_PIXEL, ZT_SCRAMBLE_XOR, 0, 42);
    sampler_case("pixel/none", ZT_MODE_PIXEL, ZT_SCRAMBLE_NONE, 0, 0);
    sampler_case("pixel/none/no-shuffle", ZT_MODE_PIXEL, ZT_SCRAMBLE_NONE, ZT_FLAG_NO_SHUFFLE, 0);
    big_case("pixel/owen/spp-2^31", ZT_SCRAMBLE_OWEN);
    big_case("pixel/xor/spp-2^31", ZT_SCRAMBLE_XOR);
    big_case("pixel/none/spp-2^31", ZT_SCRAMBLE_NONE);
    stateless_case();
    printf("%-28s %8s %016llx\n", "all", "", (unsigned long long)all);
    return failures != 0;
}
