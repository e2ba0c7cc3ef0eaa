/* test_status.c - status numbers never change; strings; versions agree. */
#include <stdlib.h>

#include "check.h"
#include "zerotwo.h"

static void test_numbers_are_frozen(void)
{
    /* Binary callers hold these numbers: they are never renumbered. */
    CHECK(ZT_OK == 0, "ZT_OK is 0");
    CHECK(ZT_ERR_INVALID_ARGUMENT == 1, "INVALID_ARGUMENT is 1");
    CHECK(ZT_ERR_OUT_OF_MEMORY == 2, "OUT_OF_MEMORY is 2");
    CHECK(ZT_ERR_TOO_LARGE == 3, "TOO_LARGE is 3");
    CHECK(ZT_ERR_BAD_STATE == 4, "BAD_STATE is 4");
    CHECK(ZT_ERR_ARRAY_MISMATCH == 5, "ARRAY_MISMATCH is 5");
    CHECK(ZT_ERR_UNSUPPORTED == 6, "UNSUPPORTED is 6");
    CHECK(sizeof(zt_status) == 4, "zt_status is 32 bits");
    CHECK(ZT_MODE_PIXEL == 0 && ZT_MODE_PBRT3 == 1, "mode numbers");
    CHECK(ZT_SCRAMBLE_DEFAULT == -1 && ZT_SCRAMBLE_OWEN == 0 &&
              ZT_SCRAMBLE_XOR == 1 && ZT_SCRAMBLE_NONE == 2, "scramble numbers");
    CHECK(ZT_FLAG_EXACT_SPP == 1u && ZT_FLAG_NO_SHUFFLE == 2u &&
              ZT_FLAG_FALLBACK_X_FIRST == 4u, "flag bits");
}

static void test_strings(void)
{
    zt_status st;
    for (st = -3; st < 12; ++st) {
        const char *m = zt_status_string(st);
        CHECK(m != NULL && m[0] != '\0', "a message for status %d", (int)st);
    }
    CHECK(strcmp(zt_status_string(ZT_OK), "success") == 0, "ZT_OK says success");
    CHECK(strcmp(zt_status_string(99), "unknown status") == 0, "unknown value");
    CHECK(zt_status_string(INT32_MIN) != NULL, "INT32_MIN has a string");
}

static void test_versions_agree(void)
{
    char want[32];
    CHECK(zt_version() == ZT_VERSION_NUMBER, "runtime %u == header %d",
          zt_version(), ZT_VERSION_NUMBER);
    snprintf(want, sizeof want, "%d.%d.%d", ZT_VERSION_MAJOR, ZT_VERSION_MINOR,
             ZT_VERSION_PATCH);
    CHECK(strcmp(zt_version_string(), want) == 0, "version string %s == %s",
          zt_version_string(), want);
}

static void test_options_layout(void)
{
    /* The layout is part of the ABI: offsets frozen, no padding holes. */
    CHECK(offsetof(zt_options, struct_size) == 0, "struct_size at 0");
    CHECK(offsetof(zt_options, mode) == 4, "mode at 4");
    CHECK(offsetof(zt_options, scramble) == 8, "scramble at 8");
    CHECK(offsetof(zt_options, sampled_dimensions) == 12, "dims at 12");
    CHECK(offsetof(zt_options, flags) == 16, "flags at 16");
    CHECK(offsetof(zt_options, reserved) == 20, "reserved at 20");
    CHECK(offsetof(zt_options, samples_per_pixel) == 24, "spp at 24");
    CHECK(offsetof(zt_options, seed) == 32, "seed at 32");
    CHECK(offsetof(zt_options, log) == 40, "log at 40");
    CHECK(offsetof(zt_options, log_user) == 40 + sizeof(void *), "log_user");
    CHECK(sizeof(zt_options) == 40 + 2 * sizeof(void *), "no tail padding");
    CHECK(sizeof(zt_float2) == 8, "zt_float2 is two floats");
}

int main(void)
{
    test_numbers_are_frozen();
    test_strings();
    test_versions_agree();
    test_options_layout();
    return check_report("test_status");
}
