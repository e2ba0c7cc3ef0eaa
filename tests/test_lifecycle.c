/* test_lifecycle.c - every entry point with NULL, calls out of order,
 * last_error, clone and destroy, in both modes. */
#include <stdlib.h>

#include "check.h"
#include "zerotwo.h"

static zt_sampler *make(int32_t mode, int64_t spp)
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_options_init(&o);
    o.mode = mode;
    o.samples_per_pixel = spp;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    return s;
}

static void test_null_everywhere(void)
{
    zt_float2 q, buf[16];
    float f[16];
    zt_sampler *out = (zt_sampler *)(void *)&q;
    CHECK_STATUS(zt_sampler_create(NULL, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sampler_clone(NULL, 0, &out), ZT_ERR_INVALID_ARGUMENT);
    CHECK(out == (zt_sampler *)(void *)&q, "failed clone leaves *out");
    zt_sampler_destroy(NULL);
    CHECK_STATUS(zt_sampler_last_error(NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK(zt_samples_per_pixel(NULL) == -1, "spp of NULL is -1");
    CHECK(zt_round_count(NULL, 5) == 8, "round_count needs no sampler");
    CHECK_STATUS(zt_request_1d_array(NULL, 4), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_request_2d_array(NULL, 4), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_start_pixel(NULL, 0, 0), ZT_ERR_INVALID_ARGUMENT);
    CHECK(zt_start_next_sample(NULL) == 0, "next of NULL is 0");
    CHECK(zt_set_sample_number(NULL, 0) == 0, "set of NULL is 0");
    CHECK(zt_get_1d(NULL) == 0.0f, "get_1d of NULL is 0");
    q = zt_get_2d(NULL);
    CHECK(q.x == 0.0f && q.y == 0.0f, "get_2d of NULL is 0");
    CHECK(zt_get_1d_array(NULL, 4) == NULL, "array of NULL");
    CHECK(zt_get_2d_array(NULL, 4) == NULL, "array of NULL");
    CHECK_STATUS(zt_pixel_1d(NULL, 0, f), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_2d(NULL, 0, buf), ZT_ERR_INVALID_ARGUMENT);
}

static void test_round_count(void)
{
    CHECK(zt_round_count(NULL, 0) == 0, "0 stays 0");
    CHECK(zt_round_count(NULL, 1) == 1, "1");
    CHECK(zt_round_count(NULL, 3) == 4, "3 -> 4");
    CHECK(zt_round_count(NULL, 64) == 64, "64");
    CHECK(zt_round_count(NULL, 65) == 128, "65 -> 128");
    CHECK(zt_round_count(NULL, (1 << 29) + 1) == 1 << 30, "2^29+1 -> 2^30");
    CHECK(zt_round_count(NULL, 1 << 30) == 1 << 30, "2^30");
    CHECK(zt_round_count(NULL, (1 << 30) + 1) == -1, "2^30+1 -> -1");
    CHECK(zt_round_count(NULL, INT32_MAX) == -1, "INT32_MAX -> -1");
    CHECK(zt_round_count(NULL, -1) == -1, "-1 -> -1");
    CHECK(zt_round_count(NULL, INT32_MIN) == -1, "INT32_MIN -> -1");
}

static void test_out_of_order(int32_t mode)
{
    zt_sampler *s = make(mode, 4);
    zt_float2 q, buf[4];
    float f[4];
    CHECK(zt_start_next_sample(s) == 0, "next before start_pixel");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_BAD_STATE);
    CHECK(zt_set_sample_number(s, 0) == 0, "set before start_pixel");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_BAD_STATE);
    CHECK(zt_get_1d(s) == 0.0f, "get before start_pixel");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_BAD_STATE);
    q = zt_get_2d(s);
    CHECK(q.x == 0.0f && q.y == 0.0f, "get_2d before start_pixel");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_BAD_STATE);
    CHECK(zt_get_1d_array(s, 4) == NULL, "array before start");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_pixel_1d(s, 0, f), ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_pixel_2d(s, 0, buf), ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_request_2d_array(s, 2), ZT_OK);
    CHECK_STATUS(zt_sampler_last_error(s), ZT_OK);
    CHECK_STATUS(zt_start_pixel(s, INT32_MIN, INT32_MAX), ZT_OK);
    CHECK_STATUS(zt_request_2d_array(s, 2), ZT_ERR_BAD_STATE);
    CHECK_STATUS(zt_pixel_1d(s, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_pixel_2d(s, -1, buf), ZT_ERR_INVALID_ARGUMENT);
    CHECK(zt_get_2d_array(s, 4) == NULL, "wrong size");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_ARRAY_MISMATCH);
    CHECK(zt_get_2d_array(s, 2) != NULL, "right size");
    CHECK(zt_get_1d_array(s, 0) == NULL, "no 1D array requested");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_ARRAY_MISMATCH);
    /* last_error follows the latest call */
    (void)zt_get_1d(s);
    CHECK_STATUS(zt_sampler_last_error(s), ZT_OK);
    CHECK(zt_set_sample_number(s, -1) == 0, "negative index");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_INVALID_ARGUMENT);
    CHECK(zt_set_sample_number(s, 3) == 1, "index 3 of 4");
    CHECK(zt_start_next_sample(s) == 0, "no sample after the last");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_OK);
    CHECK(zt_start_next_sample(s) == 0, "still none");
    (void)zt_get_1d(s);
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_BAD_STATE);
    CHECK(zt_set_sample_number(s, 4) == 0, "index == spp accepted, returns 0");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_OK);
    CHECK(zt_set_sample_number(s, INT64_MAX) == 0, "huge index");
    (void)zt_get_2d(s);
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_BAD_STATE);
    CHECK(zt_set_sample_number(s, 0) == 1, "back to 0");
    (void)zt_get_2d(s);
    CHECK_STATUS(zt_sampler_last_error(s), ZT_OK);
    zt_sampler_destroy(s);
}

static void test_clone_is_deep(int32_t mode)
{
    zt_sampler *s = make(mode, 8), *c = NULL, *d = NULL;
    const zt_float2 *a, *b;
    CHECK_STATUS(zt_request_2d_array(s, 4), ZT_OK);
    CHECK_STATUS(zt_sampler_clone(s, 5, &c), ZT_OK);
    CHECK_STATUS(zt_sampler_clone(s, 5, &d), ZT_OK);
    zt_sampler_destroy(s); /* the clones own their own memory */
    CHECK_STATUS(zt_start_pixel(c, 3, 4), ZT_OK);
    CHECK_STATUS(zt_start_pixel(d, 3, 4), ZT_OK);
    a = zt_get_2d_array(c, 4);
    b = zt_get_2d_array(d, 4);
    CHECK(a && b && a != b, "separate storage");
    CHECK(a && b && memcmp(a, b, 4 * sizeof *a) == 0, "same seed, same values");
    CHECK(zt_samples_per_pixel(c) == 8, "clone keeps spp");
    zt_sampler_destroy(c);
    zt_sampler_destroy(d);
}

int main(void)
{
    test_null_everywhere();
    test_round_count();
    test_out_of_order(ZT_MODE_PBRT3);
    test_out_of_order(ZT_MODE_PIXEL);
    test_clone_is_deep(ZT_MODE_PBRT3);
    test_clone_is_deep(ZT_MODE_PIXEL);
    return check_report("test_lifecycle");
}
