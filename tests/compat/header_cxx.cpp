// header_cxx.cpp - zerotwo.h compiles as C++ (warnings as errors) and its
// functions link with C linkage: a C++ renderer includes it as it is.
#include <zerotwo.h>

#include <cstdio>
#include <cstring>

static int failures = 0;

static void check(bool ok, const char *what)
{
    if (!ok) {
        std::fprintf(stderr, "header_cxx: expected %s\n", what);
        ++failures;
    }
}

int main()
{
    // The header's constants are usable in constant expressions.
    static_assert(ZT_VERSION_NUMBER == ZT_VERSION_MAJOR * 10000 +
                                           ZT_VERSION_MINOR * 100 +
                                           ZT_VERSION_PATCH,
                  "ZT_VERSION_NUMBER");
    static_assert(sizeof(zt_status) == 4, "zt_status is 32 bits");
    static_assert(sizeof(zt_float2) == 2 * sizeof(float), "zt_float2");

    check(zt_version() == ZT_VERSION_NUMBER, "runtime version == header version");
    check(std::strcmp(zt_status_string(ZT_OK), "success") == 0, "ZT_OK string");

    zt_options o;
    zt_options_init(&o);
    o.samples_per_pixel = 4;
    zt_sampler *s = nullptr;
    check(zt_sampler_create(&o, &s) == ZT_OK, "create");
    check(zt_start_pixel(s, 1, 2) == ZT_OK, "start_pixel");
    int n = 0;
    do {
        zt_float2 p = zt_get_2d(s);
        float u = zt_get_1d(s);
        check(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f && u >= 0.0f && u < 1.0f,
              "values in [0, 1)");
        ++n;
    } while (zt_start_next_sample(s));
    check(n == 4, "four samples");
    check(zt_sampler_last_error(s) == ZT_OK, "last_error ZT_OK");
    zt_sampler_destroy(s);

    zt_float2 pts[4];
    check(zt_sobol02(4, 0, 0, pts) == ZT_OK && pts[1].x == 0.5f && pts[1].y == 0.5f,
          "zt_sobol02 point 1 is (1/2, 1/2)");
    if (failures == 0)
        std::printf("header_cxx: the header works from C++\n");
    return failures != 0;
}
