/* test_status_order.c - which status a call returns when it breaks
 * several rules at once.
 *
 * What it proves: the order written in zt_sampler_create(3) (ERRORS) and
 * zerotwo(3) (Errors), case by case: every call below breaks two or more
 * rules, each of which alone gives a different status (checked too, so
 * that no case passes because a rule was not really broken), and the
 * status of the first rule in the documented order is the one returned
 * and recorded in zt_sampler_last_error.  The allocation failures
 * (ZT_ERR_OUT_OF_MEMORY) are not reached here. */
#include <stdlib.h>

#include "check.h"
#include "zerotwo.h"

#define LAST(s, want) CHECK_STATUS(zt_sampler_last_error(s), want)

/* ------------------------------------------------- zt_sampler_create */

/* Each alone, with its own status (checked in test_each_rule_alone). */
static void f_mode(zt_options *o) { o->mode = 99; }
static void f_scramble(zt_options *o) { o->scramble = 7; }
static void f_flags(zt_options *o) { o->flags |= 0x80u; }
static void f_reserved(zt_options *o) { o->reserved = 1u; }
static void f_dims(zt_options *o) { o->mode = ZT_MODE_PBRT3; o->sampled_dimensions = -1; }
static void f_spp_zero(zt_options *o) { o->samples_per_pixel = 0; }
static void f_spp_huge(zt_options *o) { o->samples_per_pixel = ((int64_t)1 << 31) + 1; }
static void f_spp_inexact(zt_options *o) { o->samples_per_pixel = 3; o->flags |= ZT_FLAG_EXACT_SPP; }
static void f_pbrt3_owen(zt_options *o) { o->mode = ZT_MODE_PBRT3; o->scramble = ZT_SCRAMBLE_OWEN; }
static void f_pbrt3_seed(zt_options *o) { o->mode = ZT_MODE_PBRT3; o->seed = 5u; }
static void f_pbrt3_blue(zt_options *o) { o->mode = ZT_MODE_PBRT3; o->flags |= ZT_FLAG_BLUE_NOISE; }

/* In the documented order; `st` is the status of the rule alone. */
typedef struct rule {
    const char *what;
    void (*apply)(zt_options *o);
    zt_status st;
} rule;

static const rule rules[] = {
    {"mode", f_mode, ZT_ERR_INVALID_ARGUMENT},
    {"scramble", f_scramble, ZT_ERR_INVALID_ARGUMENT},
    {"flags", f_flags, ZT_ERR_INVALID_ARGUMENT},
    {"reserved", f_reserved, ZT_ERR_INVALID_ARGUMENT},
    {"PBRT3 sampled_dimensions < 0", f_dims, ZT_ERR_INVALID_ARGUMENT},
    {"spp 0", f_spp_zero, ZT_ERR_INVALID_ARGUMENT},
    {"spp > 2^31", f_spp_huge, ZT_ERR_TOO_LARGE},
    {"spp 3 with EXACT_SPP", f_spp_inexact, ZT_ERR_INVALID_ARGUMENT},
    {"PBRT3 with Owen", f_pbrt3_owen, ZT_ERR_UNSUPPORTED},
    {"PBRT3 with a seed", f_pbrt3_seed, ZT_ERR_UNSUPPORTED},
    {"PBRT3 with BLUE_NOISE", f_pbrt3_blue, ZT_ERR_UNSUPPORTED},
};
#define N_RULES (sizeof rules / sizeof rules[0])

static zt_status create_with(void (*a)(zt_options *), void (*b)(zt_options *))
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_status st;
    zt_options_init(&o);
    if (b)
        b(&o); /* the later rule first, so that a's fields win where they overlap */
    if (a)
        a(&o);
    st = zt_sampler_create(&o, &s);
    CHECK((st == ZT_OK) == (s != NULL), "*out set exactly on success");
    zt_sampler_destroy(s);
    return st;
}

static void test_each_rule_alone(void)
{
    size_t i;
    CHECK_STATUS(create_with(NULL, NULL), ZT_OK);
    for (i = 0; i < N_RULES; ++i) {
        zt_status st = create_with(rules[i].apply, NULL);
        CHECK(st == rules[i].st, "rule \"%s\" alone: %s", rules[i].what, zt_status_string(st));
    }
}

/* Every pair of field rules: the earlier one in the list wins.  Pairs
 * that cannot both hold (two values of one field) are skipped. */
static int compatible(size_t i, size_t j)
{
    zt_options o;
    zt_options_init(&o);
    rules[j].apply(&o);
    rules[i].apply(&o);
    /* rule j must still be broken after rule i was applied */
    switch (j) {
    case 1: return o.scramble == 7;
    case 2: return (o.flags & 0x80u) != 0;
    case 3: return o.reserved == 1u;
    case 4: return o.mode == ZT_MODE_PBRT3 && o.sampled_dimensions == -1;
    case 5: return o.samples_per_pixel == 0;
    case 6: return o.samples_per_pixel == ((int64_t)1 << 31) + 1;
    case 7: return o.samples_per_pixel == 3 && (o.flags & ZT_FLAG_EXACT_SPP);
    case 8: return o.mode == ZT_MODE_PBRT3 && o.scramble == ZT_SCRAMBLE_OWEN;
    case 9: return o.mode == ZT_MODE_PBRT3 && o.seed == 5u;
    case 10: return o.mode == ZT_MODE_PBRT3 && (o.flags & ZT_FLAG_BLUE_NOISE);
    default: return 1;
    }
}

static void test_field_pairs(void)
{
    size_t i, j;
    int pairs = 0;
    for (i = 0; i < N_RULES; ++i)
        for (j = i + 1; j < N_RULES; ++j) {
            zt_status st;
            if (!compatible(i, j) || rules[i].st == rules[j].st)
                continue; /* one field twice, or the same status either way */
            st = create_with(rules[i].apply, rules[j].apply);
            CHECK(st == rules[i].st, "\"%s\" and \"%s\": %s, wanted %s (the first rule's)",
                  rules[i].what, rules[j].what, zt_status_string(st),
                  zt_status_string(rules[i].st));
            ++pairs;
        }
    CHECK(pairs == 25, "%d pairs with different statuses tested, wanted 25", pairs);
}

/* Before the fields: out NULL, then struct_size, then a newer caller's
 * unknown nonzero bytes; after them: the storage limit. */
static void test_create_outer_rules(void)
{
    unsigned char *big = (unsigned char *)calloc(1, sizeof(zt_options) + 16u);
    zt_options o, *b = (zt_options *)(void *)big;
    zt_sampler *s = NULL;
    size_t i;
    if (!big)
        return;
    /* out NULL first, even with options that are themselves refused */
    zt_options_init(&o);
    f_pbrt3_owen(&o);
    CHECK_STATUS(zt_sampler_create(&o, NULL), ZT_ERR_INVALID_ARGUMENT);
    o.struct_size = 4097;
    CHECK_STATUS(zt_sampler_create(&o, NULL), ZT_ERR_INVALID_ARGUMENT);

    /* struct_size outside 8..4096 wins over everything in the fields */
    zt_options_init(&o);
    f_pbrt3_owen(&o);
    f_spp_huge(&o);
    o.struct_size = 4;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_ERR_INVALID_ARGUMENT);
    o.struct_size = 4097;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_ERR_INVALID_ARGUMENT);
    CHECK(s == NULL, "nothing made");

    /* a newer caller's nonzero unknown byte (UNSUPPORTED) wins over every
     * field rule, INVALID_ARGUMENT and TOO_LARGE included */
    for (i = 0; i < N_RULES; ++i) {
        zt_status st;
        zt_options_init(b);
        b->struct_size = (uint32_t)sizeof(zt_options) + 16u;
        rules[i].apply(b);
        big[sizeof(zt_options) + 3u] = 1;
        st = zt_sampler_create(b, &s);
        CHECK(st == ZT_ERR_UNSUPPORTED, "unknown byte and \"%s\": %s", rules[i].what,
              zt_status_string(st));
        big[sizeof(zt_options) + 3u] = 0;
        st = zt_sampler_create(b, &s);
        CHECK(st == rules[i].st, "the zeroed newer struct with \"%s\": %s", rules[i].what,
              zt_status_string(st));
    }
    CHECK(s == NULL, "nothing made");
    free(big);

    /* spp above 2^31 is TOO_LARGE before its rounding is looked at */
    zt_options_init(&o);
    o.samples_per_pixel = ((int64_t)1 << 31) + 1;
    o.flags = ZT_FLAG_EXACT_SPP;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_ERR_TOO_LARGE);
    o.samples_per_pixel = ((int64_t)1 << 30) + 1;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_ERR_INVALID_ARGUMENT);

    /* PBRT3 storage beyond size_t (D x spp x 8 bytes): TOO_LARGE, but
     * only once every option is valid; the combination rule comes first */
    zt_options_init(&o);
    o.mode = ZT_MODE_PBRT3;
    o.sampled_dimensions = INT32_MAX;
    o.samples_per_pixel = (int64_t)1 << 31;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_ERR_TOO_LARGE);
    o.scramble = ZT_SCRAMBLE_NONE;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_ERR_UNSUPPORTED);
    o.flags = 0x80u;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_ERR_INVALID_ARGUMENT);
    CHECK(s == NULL, "nothing made");
}

static void test_clone_order(void)
{
    zt_sampler *keep = (zt_sampler *)(void *)&keep, *out = keep;
    CHECK_STATUS(zt_sampler_clone(NULL, 1u, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sampler_clone(NULL, 1u, &out), ZT_ERR_INVALID_ARGUMENT);
    CHECK(out == keep, "failed clone leaves *out");
}

/* ------------------------------------------------ calls on a sampler */

static zt_sampler *make(int32_t mode, int64_t spp, int32_t dims)
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_options_init(&o);
    o.mode = mode;
    o.samples_per_pixel = spp;
    o.sampled_dimensions = dims;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    return s;
}

/* Requests: BAD_STATE (after the first pixel) before the value of n
 * (INVALID_ARGUMENT, TOO_LARGE above 2^30) before the mode's limit on
 * spp x n (TOO_LARGE). */
static void test_request_order(int32_t mode)
{
    /* spp 2^31: every n >= 4 (PIXEL: spp x n > 2^32) or >= 2 (PBRT3:
     * > 2^31) is beyond the mode's limit, and nothing is allocated */
    zt_sampler *s = make(mode, (int64_t)1 << 31, 0);
    int32_t over = mode == ZT_MODE_PIXEL ? 4 : 2;
    if (!s)
        return;
    CHECK_STATUS(zt_request_1d_array(s, over), ZT_ERR_TOO_LARGE);   /* limit alone */
    CHECK_STATUS(zt_request_2d_array(s, 3), ZT_ERR_INVALID_ARGUMENT); /* value and limit */
    LAST(s, ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_request_1d_array(s, -4), ZT_ERR_INVALID_ARGUMENT);
    /* above 2^30: TOO_LARGE (no such n is a power of two) */
    CHECK_STATUS(zt_request_1d_array(s, (1 << 30) + 1), ZT_ERR_TOO_LARGE);
    CHECK_STATUS(zt_request_2d_array(s, INT32_MAX), ZT_ERR_TOO_LARGE);
    /* after the first pixel: BAD_STATE whatever n is */
    CHECK_STATUS(zt_start_pixel(s, 0, 0), ZT_OK);
    CHECK_STATUS(zt_request_1d_array(s, 3), ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_request_2d_array(s, -1), ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_request_1d_array(s, INT32_MAX), ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_request_2d_array(s, over), ZT_ERR_BAD_STATE);
    LAST(s, ZT_ERR_BAD_STATE);
    zt_sampler_destroy(s);
}

/* zt_set_sample_number: BAD_STATE (before the first pixel) before
 * index < 0 (INVALID_ARGUMENT). */
static void test_set_order(void)
{
    zt_sampler *s = make(ZT_MODE_PIXEL, 4, 4);
    if (!s)
        return;
    CHECK(zt_set_sample_number(s, -1) == 0, "set(-1) before a pixel is 0");
    LAST(s, ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_start_pixel(s, 1, 1), ZT_OK);
    CHECK(zt_set_sample_number(s, -1) == 0, "set(-1) is 0");
    LAST(s, ZT_ERR_INVALID_ARGUMENT);
    zt_sampler_destroy(s);
}

/* zt_get_*_array: BAD_STATE before the first pixel, then ARRAY_MISMATCH
 * (no array left, or another size), then BAD_STATE past the last sample. */
static void test_array_order(int32_t mode)
{
    zt_sampler *s = make(mode, 4, 4);
    if (!s)
        return;
    CHECK_STATUS(zt_request_1d_array(s, 2), ZT_OK);
    CHECK_STATUS(zt_request_2d_array(s, 4), ZT_OK);
    /* before any pixel, a wrong size too: BAD_STATE */
    CHECK(zt_get_1d_array(s, 8) == NULL, "array before a pixel");
    LAST(s, ZT_ERR_BAD_STATE);
    CHECK(zt_get_2d_array(s, 4) == NULL, "array before a pixel");
    LAST(s, ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_start_pixel(s, 0, 0), ZT_OK);
    CHECK(zt_set_sample_number(s, 4) == 0, "past the last sample");
    /* past the last sample: a wrong size is ARRAY_MISMATCH, the right
     * one BAD_STATE */
    CHECK(zt_get_1d_array(s, 8) == NULL, "wrong size past the end");
    LAST(s, ZT_ERR_ARRAY_MISMATCH);
    CHECK(zt_get_1d_array(s, 2) == NULL, "right size past the end");
    LAST(s, ZT_ERR_BAD_STATE);
    CHECK(zt_get_2d_array(s, 2) == NULL, "wrong size past the end");
    LAST(s, ZT_ERR_ARRAY_MISMATCH);
    zt_sampler_destroy(s);
    /* no array at all, past the last sample: ARRAY_MISMATCH */
    s = make(mode, 4, 4);
    if (!s)
        return;
    CHECK_STATUS(zt_start_pixel(s, 0, 0), ZT_OK);
    CHECK(zt_get_1d_array(s, 0) == NULL, "no array left");
    LAST(s, ZT_ERR_ARRAY_MISMATCH);
    CHECK(zt_set_sample_number(s, 9) == 0, "past the last sample");
    CHECK(zt_get_2d_array(s, 1) == NULL, "no array left, past the end");
    LAST(s, ZT_ERR_ARRAY_MISMATCH);
    zt_sampler_destroy(s);
}

/* zt_pixel_1d / _2d: out NULL or dim < 0 (INVALID_ARGUMENT) before
 * BAD_STATE (before the first pixel); PBRT3's dim >= D after that. */
static void test_bulk_order(int32_t mode)
{
    float f[4];
    zt_float2 q[4];
    zt_sampler *s = make(mode, 4, 2);
    if (!s)
        return;
    CHECK_STATUS(zt_pixel_1d(s, 0, f), ZT_ERR_BAD_STATE); /* alone */
    CHECK_STATUS(zt_pixel_1d(s, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    LAST(s, ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_2d(s, -1, q), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_2d(s, 5, q), ZT_ERR_BAD_STATE); /* PBRT3: dim >= D as well */
    LAST(s, ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_start_pixel(s, 0, 0), ZT_OK);
    CHECK_STATUS(zt_pixel_2d(s, 5, q), mode == ZT_MODE_PBRT3 ? ZT_ERR_INVALID_ARGUMENT : ZT_OK);
    CHECK_STATUS(zt_pixel_1d(s, 1, NULL), ZT_ERR_INVALID_ARGUMENT);
    zt_sampler_destroy(s);
}

/* The stateless sequences: n == 0 is ZT_OK before out is looked at. */
static void test_stateless_order(void)
{
    CHECK_STATUS(zt_van_der_corput(0, 1u, NULL), ZT_OK);
    CHECK_STATUS(zt_sobol02_owen(0, 1u, NULL), ZT_OK);
    CHECK_STATUS(zt_van_der_corput(1, 1u, NULL), ZT_ERR_INVALID_ARGUMENT);
}

int main(void)
{
    test_each_rule_alone();
    test_field_pairs();
    test_create_outer_rules();
    test_clone_order();
    test_request_order(ZT_MODE_PIXEL);
    test_request_order(ZT_MODE_PBRT3);
    test_set_order();
    test_array_order(ZT_MODE_PIXEL);
    test_array_order(ZT_MODE_PBRT3);
    test_bulk_order(ZT_MODE_PIXEL);
    test_bulk_order(ZT_MODE_PBRT3);
    test_stateless_order();
    return check_report("test_status_order");
}
