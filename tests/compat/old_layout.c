/* old_layout.c - a caller compiled against an older, shorter zt_options
 * keeps working with this library (linked against the shared library, as
 * a program built years ago would be).
 *
 * zt_options only grows by appending fields, and a caller's struct_size
 * says how much of it the caller knows.  The structs below are frozen
 * copies of shorter layouts, declared here and not taken from the header:
 *   old_options_32  ends after samples_per_pixel (32 bytes, no seed/log);
 *   old_options_8   ends after mode (8 bytes, the smallest allowed).
 * Each is placed at the very end of a readable page followed by an
 * inaccessible one, so that a library reading one byte past struct_size
 * crashes the test instead of passing by luck.  The samples it gives must
 * equal, bit for bit, those of a sampler made with the current layout and
 * the same settings (the missing fields at their defaults). */
#define _DEFAULT_SOURCE 1
#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <unistd.h>

#include "../check.h"
#include "zerotwo.h"

typedef struct old_options_32 {
    uint32_t struct_size;
    int32_t mode;
    int32_t scramble;
    int32_t sampled_dimensions;
    uint32_t flags;
    uint32_t reserved;
    int64_t samples_per_pixel;
} old_options_32;

typedef struct old_options_8 {
    uint32_t struct_size;
    int32_t mode;
} old_options_8;

/* A block of `size` bytes whose last byte is the last readable one. */
static unsigned char *guarded(size_t size)
{
    static unsigned char *base = NULL;
    static size_t page = 0;
    if (!base) {
        page = (size_t)sysconf(_SC_PAGESIZE);
        base = (unsigned char *)mmap(NULL, 2 * page, PROT_READ | PROT_WRITE,
                                     MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (base == (unsigned char *)MAP_FAILED) {
            fprintf(stderr, "mmap failed\n");
            exit(1);
        }
        if (mprotect(base + page, page, PROT_NONE) != 0) {
            fprintf(stderr, "mprotect failed\n");
            exit(1);
        }
    }
    memset(base, 0xa5, page);
    return base + page - size;
}

/* Make a sampler from `size` bytes of `bytes`, copied into guarded memory. */
static zt_status create_old(const void *bytes, size_t size, zt_sampler **out)
{
    unsigned char *p = guarded(size);
    memcpy(p, bytes, size);
    return zt_sampler_create((const zt_options *)(void *)p, out);
}

/* Both samplers give the same bits: pixels, samples, 1D and 2D
 * dimensions (past sampled_dimensions too), the bulk calls. */
static void check_same(zt_sampler *a, zt_sampler *b, const char *what)
{
    static const int32_t px[3][2] = {{0, 0}, {5, -3}, {-1, 7}};
    int64_t spp = zt_samples_per_pixel(a), i;
    int p, d, diff = 0;
    CHECK(spp == zt_samples_per_pixel(b), "%s: spp %lld vs %lld", what,
          (long long)spp, (long long)zt_samples_per_pixel(b));
    for (p = 0; p < 3; ++p) {
        zt_start_pixel(a, px[p][0], px[p][1]);
        zt_start_pixel(b, px[p][0], px[p][1]);
        for (i = 0; i < spp; ++i) {
            zt_set_sample_number(a, i);
            zt_set_sample_number(b, i);
            for (d = 0; d < 6; ++d) {
                float u = zt_get_1d(a), v = zt_get_1d(b);
                zt_float2 q = zt_get_2d(a), r = zt_get_2d(b);
                diff += float_bits(u) != float_bits(v);
                diff += float_bits(q.x) != float_bits(r.x);
                diff += float_bits(q.y) != float_bits(r.y);
            }
        }
        {
            float fa[64], fb[64];
            zt_float2 ga[64], gb[64];
            CHECK(spp <= 64, "%s: spp %lld fits the buffers", what, (long long)spp);
            CHECK_STATUS(zt_pixel_1d(a, 0, fa), ZT_OK);
            CHECK_STATUS(zt_pixel_1d(b, 0, fb), ZT_OK);
            CHECK_STATUS(zt_pixel_2d(a, 1, ga), ZT_OK);
            CHECK_STATUS(zt_pixel_2d(b, 1, gb), ZT_OK);
            diff += memcmp(fa, fb, (size_t)spp * sizeof *fa) != 0;
            diff += memcmp(ga, gb, (size_t)spp * sizeof *ga) != 0;
        }
    }
    CHECK(diff == 0, "%s: %d values differ from the current layout's", what, diff);
}

static void test_old_32_pixel(void)
{
    old_options_32 old;
    zt_options now;
    zt_sampler *a = NULL, *b = NULL, *ca = NULL, *cb = NULL;

    memset(&old, 0, sizeof old);
    old.struct_size = (uint32_t)sizeof old;
    old.mode = ZT_MODE_PIXEL;
    old.scramble = ZT_SCRAMBLE_XOR;
    old.sampled_dimensions = 4;
    old.samples_per_pixel = 64;
    CHECK(sizeof old == 32, "the old layout is 32 bytes, got %u", (unsigned)sizeof old);
    CHECK_STATUS(create_old(&old, sizeof old, &a), ZT_OK);

    zt_options_init(&now);
    now.scramble = ZT_SCRAMBLE_XOR;
    now.samples_per_pixel = 64;
    CHECK_STATUS(zt_sampler_create(&now, &b), ZT_OK);
    if (a && b) {
        check_same(a, b, "32-byte layout, PIXEL");
        CHECK_STATUS(zt_sampler_clone(a, 99, &ca), ZT_OK);
        CHECK_STATUS(zt_sampler_clone(b, 99, &cb), ZT_OK);
        if (ca && cb)
            check_same(ca, cb, "clones of the 32-byte layout");
    }
    zt_sampler_destroy(ca);
    zt_sampler_destroy(cb);
    zt_sampler_destroy(a);
    zt_sampler_destroy(b);
}

static void test_old_32_pbrt3(void)
{
    old_options_32 old;
    zt_options now;
    zt_sampler *a = NULL, *b = NULL;

    memset(&old, 0, sizeof old);
    old.struct_size = (uint32_t)sizeof old;
    old.mode = ZT_MODE_PBRT3;
    old.scramble = ZT_SCRAMBLE_DEFAULT;
    old.sampled_dimensions = 2; /* dimensions 2..5 are the RNG fallback */
    old.samples_per_pixel = 16;
    CHECK_STATUS(create_old(&old, sizeof old, &a), ZT_OK);

    zt_options_init(&now);
    now.mode = ZT_MODE_PBRT3;
    now.sampled_dimensions = 2;
    now.samples_per_pixel = 16;
    CHECK_STATUS(zt_sampler_create(&now, &b), ZT_OK);
    if (a && b)
        check_same(a, b, "32-byte layout, PBRT3");
    zt_sampler_destroy(a);
    zt_sampler_destroy(b);

    /* The fields the old caller has are still validated. */
    old.reserved = 1;
    a = NULL;
    CHECK_STATUS(create_old(&old, sizeof old, &a), ZT_ERR_INVALID_ARGUMENT);
    CHECK(a == NULL, "a refused old layout makes no sampler");
    old.reserved = 0;
    old.scramble = ZT_SCRAMBLE_OWEN;
    CHECK_STATUS(create_old(&old, sizeof old, &a), ZT_ERR_UNSUPPORTED);
}

static void test_old_8(void)
{
    old_options_8 old;
    zt_options now;
    zt_sampler *a = NULL, *b = NULL;

    old.struct_size = (uint32_t)sizeof old;
    old.mode = ZT_MODE_PBRT3;
    CHECK_STATUS(create_old(&old, sizeof old, &a), ZT_OK);
    zt_options_init(&now);
    now.mode = ZT_MODE_PBRT3;
    CHECK_STATUS(zt_sampler_create(&now, &b), ZT_OK);
    if (a && b) {
        CHECK(zt_samples_per_pixel(a) == 16, "8-byte layout: default spp 16, got %lld",
              (long long)zt_samples_per_pixel(a));
        check_same(a, b, "8-byte layout, PBRT3 defaults");
    }
    zt_sampler_destroy(a);
    zt_sampler_destroy(b);
}

static void test_too_short(void)
{
    /* Only struct_size itself is readable: it is refused, without a read
     * past it (the next byte is on the inaccessible page). */
    uint32_t size = 4;
    zt_sampler *a = NULL;
    CHECK_STATUS(create_old(&size, sizeof size, &a), ZT_ERR_INVALID_ARGUMENT);
    CHECK(a == NULL, "no sampler from a 4-byte struct");
}

int main(void)
{
    test_old_32_pixel();
    test_old_32_pbrt3();
    test_old_8();
    test_too_short();
    return check_report("old_layout");
}
