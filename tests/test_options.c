/* test_options.c - defaults, older (shorter) and newer (longer) layouts,
 * validation of every field, and the spp rounding warning. */
#include <stdlib.h>

#include "check.h"
#include "zerotwo.h"

static zt_status create_with(const zt_options *o, int64_t *spp)
{
    zt_sampler *s = NULL;
    zt_status st = zt_sampler_create(o, &s);
    if (st == ZT_OK) {
        if (spp)
            *spp = zt_samples_per_pixel(s);
        zt_sampler_destroy(s);
    } else {
        CHECK(s == NULL, "a failed create leaves *out untouched");
    }
    return st;
}

static void test_defaults(void)
{
    zt_options o;
    int64_t spp = 0;
    memset(&o, 0xab, sizeof o);
    zt_options_init(&o);
    CHECK(o.struct_size == sizeof o, "struct_size %u", o.struct_size);
    CHECK(o.mode == ZT_MODE_PIXEL, "default mode PIXEL");
    CHECK(o.scramble == ZT_SCRAMBLE_DEFAULT, "default scramble");
    CHECK(o.sampled_dimensions == 4, "default dims 4");
    CHECK(o.flags == 0 && o.reserved == 0 && o.seed == 0, "zeros");
    CHECK(o.samples_per_pixel == 16, "default spp 16");
    CHECK(o.log == NULL && o.log_user == NULL, "no log");
    zt_options_init(NULL); /* a no-op, not a crash */
    CHECK_STATUS(create_with(NULL, &spp), ZT_OK);
    CHECK(spp == 16, "NULL options: spp 16, got %lld", (long long)spp);
}

static void test_struct_size_rules(void)
{
    zt_options o;
    unsigned char big[4096 + 16];
    zt_options *b = (zt_options *)(void *)big;
    int64_t spp;
    uint32_t sizes[] = {8, 12, 16, 20, 24, 32, 40};
    size_t i;

    zt_options_init(&o);
    o.struct_size = 7;
    CHECK_STATUS(create_with(&o, NULL), ZT_ERR_INVALID_ARGUMENT);
    o.struct_size = 0;
    CHECK_STATUS(create_with(&o, NULL), ZT_ERR_INVALID_ARGUMENT);
    o.struct_size = 4097;
    CHECK_STATUS(create_with(&o, NULL), ZT_ERR_INVALID_ARGUMENT);

    /* An older caller: fields past struct_size keep their defaults, even
     * when the bytes there hold garbage. */
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; ++i) {
        memset(&o, 0xff, sizeof o);
        o.struct_size = sizes[i];
        o.mode = ZT_MODE_PIXEL;
        if (sizes[i] >= 12) o.scramble = ZT_SCRAMBLE_XOR;
        if (sizes[i] >= 16) o.sampled_dimensions = 2;
        if (sizes[i] >= 20) o.flags = 0;
        if (sizes[i] >= 24) o.reserved = 0;
        if (sizes[i] >= 32) o.samples_per_pixel = 64;
        if (sizes[i] >= 40) o.seed = 5;
        spp = 0;
        CHECK_STATUS(create_with(&o, &spp), ZT_OK);
        CHECK(spp == (sizes[i] >= 32 ? 64 : 16), "size %u: spp %lld", sizes[i],
              (long long)spp);
    }
    /* A partly covered field is not read: size 28 covers half of spp. */
    memset(&o, 0xff, sizeof o);
    o.struct_size = 28;
    o.mode = ZT_MODE_PIXEL;
    o.scramble = ZT_SCRAMBLE_OWEN;
    o.sampled_dimensions = 1;
    o.flags = 0;
    o.reserved = 0;
    CHECK_STATUS(create_with(&o, &spp), ZT_OK);
    CHECK(spp == 16, "half a field is a default: %lld", (long long)spp);

    /* A newer caller: unknown bytes must be zero. */
    memset(big, 0, sizeof big);
    zt_options_init(b);
    b->struct_size = (uint32_t)sizeof(zt_options) + 16u;
    b->samples_per_pixel = 32;
    CHECK_STATUS(create_with(b, &spp), ZT_OK);
    CHECK(spp == 32, "newer layout read: %lld", (long long)spp);
    big[sizeof(zt_options) + 15] = 1;
    CHECK_STATUS(create_with(b, NULL), ZT_ERR_UNSUPPORTED);
    big[sizeof(zt_options) + 15] = 0;
    b->struct_size = 4096;
    CHECK_STATUS(create_with(b, NULL), ZT_OK);
}

static void test_field_validation(void)
{
    zt_options o;
#define WITH(stmt, want)                                                  \
    do {                                                                  \
        zt_options_init(&o);                                              \
        stmt;                                                             \
        CHECK_STATUS(create_with(&o, NULL), want);                        \
    } while (0)
    WITH(o.mode = 2, ZT_ERR_INVALID_ARGUMENT);
    WITH(o.mode = -1, ZT_ERR_INVALID_ARGUMENT);
    WITH(o.scramble = 3, ZT_ERR_INVALID_ARGUMENT);
    WITH(o.scramble = -2, ZT_ERR_INVALID_ARGUMENT);
    WITH(o.flags = 16u, ZT_ERR_INVALID_ARGUMENT); /* the first unknown bit */
    WITH(o.flags = ZT_FLAG_BLUE_NOISE, ZT_OK);    /* known from 1.1 on */
    WITH(o.flags = 0x80000000u, ZT_ERR_INVALID_ARGUMENT);
    WITH(o.reserved = 1u, ZT_ERR_INVALID_ARGUMENT);
    WITH(o.samples_per_pixel = 0, ZT_ERR_INVALID_ARGUMENT);
    WITH(o.samples_per_pixel = -16, ZT_ERR_INVALID_ARGUMENT);
    WITH(o.samples_per_pixel = INT64_MIN, ZT_ERR_INVALID_ARGUMENT);
    WITH(o.samples_per_pixel = ((int64_t)1 << 31) + 1, ZT_ERR_TOO_LARGE);
    WITH(o.samples_per_pixel = INT64_MAX, ZT_ERR_TOO_LARGE);
    WITH(o.samples_per_pixel = (int64_t)1 << 31, ZT_OK); /* largest PIXEL */
    WITH((o.samples_per_pixel = 6, o.flags = ZT_FLAG_EXACT_SPP), ZT_ERR_INVALID_ARGUMENT);
    WITH((o.samples_per_pixel = 8, o.flags = ZT_FLAG_EXACT_SPP), ZT_OK);
    WITH(o.flags = ZT_FLAG_NO_SHUFFLE | ZT_FLAG_FALLBACK_X_FIRST, ZT_OK);
    /* PBRT3: XOR only, seed 0 only, dims >= 0. */
    WITH(o.mode = ZT_MODE_PBRT3, ZT_OK);
    WITH((o.mode = ZT_MODE_PBRT3, o.scramble = ZT_SCRAMBLE_XOR), ZT_OK);
    WITH((o.mode = ZT_MODE_PBRT3, o.scramble = ZT_SCRAMBLE_OWEN), ZT_ERR_UNSUPPORTED);
    WITH((o.mode = ZT_MODE_PBRT3, o.scramble = ZT_SCRAMBLE_NONE), ZT_ERR_UNSUPPORTED);
    WITH((o.mode = ZT_MODE_PBRT3, o.seed = 1), ZT_ERR_UNSUPPORTED);
    WITH((o.mode = ZT_MODE_PBRT3, o.flags = ZT_FLAG_BLUE_NOISE), ZT_ERR_UNSUPPORTED);
    WITH((o.mode = ZT_MODE_PBRT3, o.sampled_dimensions = -1), ZT_ERR_INVALID_ARGUMENT);
    WITH((o.mode = ZT_MODE_PBRT3, o.sampled_dimensions = 0), ZT_OK);
    WITH((o.mode = ZT_MODE_PBRT3, o.samples_per_pixel = ((int64_t)1 << 31) + 1), ZT_ERR_TOO_LARGE);
    /* PIXEL: every scramble and any seed. */
    WITH(o.scramble = ZT_SCRAMBLE_NONE, ZT_OK);
    WITH(o.seed = UINT64_MAX, ZT_OK);
#undef WITH
}

typedef struct log_record {
    int calls;
    char last[256];
} log_record;

static void record(void *user, const char *message)
{
    log_record *r = (log_record *)user;
    ++r->calls;
    snprintf(r->last, sizeof r->last, "%s", message);
}

static void test_rounding_warns_once(void)
{
    zt_options o;
    log_record r = {0, ""};
    int64_t spp = 0;
    zt_options_init(&o);
    o.samples_per_pixel = 6;
    o.log = record;
    o.log_user = &r;
    CHECK_STATUS(create_with(&o, &spp), ZT_OK);
    CHECK(spp == 8, "6 rounds to 8, got %lld", (long long)spp);
    CHECK(r.calls == 1, "one warning, got %d", r.calls);
    CHECK(strstr(r.last, "rounded up to 8") != NULL, "message: %s", r.last);
    r.calls = 0;
    o.samples_per_pixel = 1024;
    CHECK_STATUS(create_with(&o, &spp), ZT_OK);
    CHECK(r.calls == 0, "no warning for a power of two");
    o.samples_per_pixel = ((int64_t)1 << 30) + 1; /* rounds to the limit */
    CHECK_STATUS(create_with(&o, &spp), ZT_OK);
    CHECK(spp == (int64_t)1 << 31, "rounded to 2^31");
    o.log = NULL; /* silent */
    o.samples_per_pixel = 3;
    CHECK_STATUS(create_with(&o, &spp), ZT_OK);
    CHECK(spp == 4, "3 rounds to 4");
}

int main(void)
{
    test_defaults();
    test_struct_size_rules();
    test_field_validation();
    test_rounding_warns_once();
    return check_report("test_options");
}
