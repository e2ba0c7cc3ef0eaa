/* test_fake_handle.c - every call, the per-sample ones included, checks
 * that its handle is a live sampler (its magic), so that a pointer to
 * memory that is not one - zeroed, garbage, or a destroyed handle's
 * bytes copied out - gets 0 / NULL / INVALID_ARGUMENT and is not written.
 * (In 1.0 the gets and zt_start_next_sample checked only for NULL: on a
 * zeroed block they wrote into it, on garbage they crashed.) */
#include <stdlib.h>

#include "check.h"
#include "zerotwo.h"

static void calls_on(unsigned char *block, size_t size, const char *what)
{
    unsigned char *copy = (unsigned char *)malloc(size);
    zt_sampler *s = (zt_sampler *)(void *)block;
    zt_float2 p;
    float v = 1.0f;
    if (!copy)
        return;
    memcpy(copy, block, size);
    CHECK(zt_get_1d(s) == 0.0f, "%s: get_1d returns 0", what);
    p = zt_get_2d(s);
    CHECK(p.x == 0.0f && p.y == 0.0f, "%s: get_2d returns 0", what);
    CHECK(zt_start_next_sample(s) == 0, "%s: start_next_sample returns 0", what);
    CHECK(zt_set_sample_number(s, 0) == 0, "%s: set_sample_number returns 0", what);
    CHECK(zt_get_1d_array(s, 2) == NULL && zt_get_2d_array(s, 2) == NULL, "%s: arrays NULL", what);
    CHECK_STATUS(zt_start_pixel(s, 0, 0), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_INVALID_ARGUMENT);
    CHECK(zt_sample_number(s) == -1 && zt_samples_per_pixel(s) == -1, "%s: queries -1", what);
    CHECK_STATUS(zt_sample_1d(s, 0, 0, 0, 0, &v), ZT_ERR_INVALID_ARGUMENT);
    CHECK(v == 1.0f, "%s: stateless call wrote nothing", what);
    zt_sampler_destroy(s); /* not a live sampler: a no-op */
    CHECK(memcmp(copy, block, size) == 0, "%s: the block was not written", what);
    free(copy);
}

int main(void)
{
    enum { SIZE = 1 << 16 };
    unsigned char *block = (unsigned char *)calloc(1, SIZE);
    uint64_t z = 0x9e3779b97f4a7c15ULL;
    size_t i;
    if (!block)
        return 1;
    calls_on(block, SIZE, "zeroed block");
    for (i = 0; i < SIZE; ++i) { /* garbage, but not the magic */
        z ^= z << 13, z ^= z >> 7, z ^= z << 17;
        block[i] = (unsigned char)z;
    }
    block[0] ^= 0x5a;
    calls_on(block, SIZE, "garbage block");
    free(block);
    return check_report("test_fake_handle");
}
