// test_zerotwo_hpp.cpp - zerotwo.hpp against the C API it wraps: every
// call gives the C call's bits, statuses become zt::error with the right
// code and change nothing, the per-sample calls never throw, the handle
// is move-only and cleans up, spans come from the usual containers.
// Built as C++11 and C++17 with g++ and clang++ (tests/cxx/check_hpp.sh).
#include <zerotwo.hpp>

#include "../check.h"

#include <array>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

// What the C++ API promises at compile time.
static_assert(!std::is_copy_constructible<zt::sampler>::value, "move-only");
static_assert(!std::is_copy_assignable<zt::sampler>::value, "move-only");
static_assert(std::is_nothrow_move_constructible<zt::sampler>::value, "noexcept move");
static_assert(std::is_nothrow_move_assignable<zt::sampler>::value, "noexcept move");
static_assert(sizeof(zt::options) == sizeof(zt_options), "options is a zt_options");
static_assert(sizeof(zt::sampler) == sizeof(zt_sampler *), "sampler is one pointer");
static_assert(std::is_base_of<std::system_error, zt::error>::value, "error is a system_error");
static_assert(std::is_error_code_enum<zt::errc>::value, "errc is an error code enum");
static_assert(std::is_same<zt::float2, zt_float2>::value, "float2 is zt_float2");
static_assert(std::is_convertible<zt::span<float>, zt::span<const float>>::value,
              "span<T> converts to span<const T>");
static_assert(!std::is_convertible<zt::span<const float>, zt::span<float>>::value,
              "span<const T> does not convert to span<T>");
static_assert(!std::is_constructible<zt::span<float>, const std::vector<float> &>::value,
              "no mutable span over a const container");

bool same(float a, float b) { return float_bits(a) == float_bits(b); }
bool same(zt_float2 a, zt_float2 b) { return same(a.x, b.x) && same(a.y, b.y); }

// Runs f, which must throw zt::error with status want.
template <class F>
void expect_error(F f, zt_status want, const char *what)
{
    try {
        f();
        CHECK(false, "%s: no exception, wanted %s", what, zt_status_string(want));
    } catch (const zt::error &e) {
        CHECK(e.status() == want, "%s: status %d, wanted %d", what, (int)e.status(), (int)want);
        CHECK(e.code().category() == zt::category(), "%s: the zerotwo category", what);
        CHECK(std::strstr(e.what(), zt_status_string(want)) != nullptr,
              "%s: what() \"%s\" holds the status string", what, e.what());
    }
}

zt::options options_spp(std::int64_t spp, std::uint64_t seed)
{
    zt::options o;
    o.samples_per_pixel = spp;
    o.seed = seed;
    return o;
}

void test_errors_and_category()
{
    CHECK(std::string(zt::category().name()) == "zerotwo", "category name");
    for (zt_status s = ZT_OK; s <= ZT_ERR_UNSUPPORTED; ++s)
        CHECK(zt::category().message(s) == zt_status_string(s), "message of %d", (int)s);
    std::error_code ec = zt::errc::bad_state;
    CHECK(ec.value() == ZT_ERR_BAD_STATE && ec.category() == zt::category(), "errc -> error_code");
    CHECK(!zt::status_code(ZT_OK), "ZT_OK is no error");
    CHECK(zt::status_code(ZT_ERR_TOO_LARGE) == zt::errc::too_large, "status_code == errc");
    zt::error e(ZT_ERR_ARRAY_MISMATCH);
    CHECK(e.status() == ZT_ERR_ARRAY_MISMATCH && e.code() == zt::errc::array_mismatch,
          "error carries its status");
    CHECK(zt::version() == ZT_VERSION_NUMBER, "runtime version == header version");
    CHECK(std::strcmp(zt::version_string(), zt_version_string()) == 0, "version string");
    CHECK(std::strcmp(zt::status_string(ZT_OK), zt_status_string(ZT_OK)) == 0, "status_string");
}

// The C++ sampler and a C sampler of the same options hand out the same bits.
void test_same_bits_as_c()
{
    zt::options o = options_spp(8, 42);
    zt_sampler *c = nullptr;
    CHECK_STATUS(zt_sampler_create(&o, &c), ZT_OK);
    zt::sampler s(o);
    CHECK(static_cast<bool>(s) && s.samples_per_pixel() == 8, "spp 8");
    s.request_1d_array(4);
    s.request_2d_array(2);
    zt_request_1d_array(c, 4);
    zt_request_2d_array(c, 2);
    s.start_pixel(5, -7);
    zt_start_pixel(c, 5, -7);
    int n = 0, equal = 0;
    do {
        bool ok = same(s.get_1d(), zt_get_1d(c)) && same(s.get_2d(), zt_get_2d(c)) &&
                  same(s.get_2d(), zt_get_2d(c));
        zt::span<const float> a1 = s.get_1d_array(4);
        const float *c1 = zt_get_1d_array(c, 4);
        zt::span<const zt::float2> a2 = s.get_2d_array(2);
        const zt_float2 *c2 = zt_get_2d_array(c, 2);
        ok = ok && a1.size() == 4 && a2.size() == 2 && a1.data() != nullptr;
        for (std::size_t i = 0; ok && i < a1.size(); ++i)
            ok = same(a1[i], c1[i]);
        for (std::size_t i = 0; ok && i < a2.size(); ++i)
            ok = same(a2[i], c2[i]);
        float sum = 0;
        for (float v : a1) // begin/end
            sum += v;
        ok = ok && sum > 0.0f;
        equal += ok;
        ++n;
        CHECK(s.sample_number() == n - 1 && zt_sample_number(c) == n - 1, "sample_number %d", n - 1);
    } while (s.start_next_sample() && zt_start_next_sample(c));
    CHECK(n == 8 && equal == 8, "%d of %d samples equal to C's", equal, n);

    // pixel_1d / pixel_2d into a vector and a std::array.
    std::vector<float> v(8);
    std::array<zt::float2, 8> w;
    float cv[8];
    zt_float2 cw[8];
    s.pixel_1d(1, v);
    s.pixel_2d(0, w);
    zt_pixel_1d(c, 1, cv);
    zt_pixel_2d(c, 0, cw);
    bool ok = true;
    for (int i = 0; i < 8; ++i)
        ok = ok && same(v[i], cv[i]) && same(w[i], cw[i]);
    CHECK(ok, "pixel_1d/pixel_2d equal to C's");

    // set_sample_number and the gets after it.
    CHECK(s.set_sample_number(3) && zt_set_sample_number(c, 3), "set_sample_number(3)");
    CHECK(same(s.get_1d(), zt_get_1d(c)), "get_1d after set_sample_number");
    CHECK(!s.set_sample_number(8), "index spp: false");
    zt_sampler_destroy(c);
}

void test_statuses_change_nothing()
{
    zt::options bad;
    bad.samples_per_pixel = -4;
    expect_error([&] { zt::sampler s(bad); }, ZT_ERR_INVALID_ARGUMENT, "spp -4");
    bad = zt::options();
    bad.mode = ZT_MODE_PBRT3;
    bad.seed = 1;
    expect_error([&] { zt::sampler s(bad); }, ZT_ERR_UNSUPPORTED, "PBRT3 with a seed");

    zt::sampler s(options_spp(4, 1));
    expect_error([&] { s.request_1d_array(3); }, ZT_ERR_INVALID_ARGUMENT, "array of 3");
    CHECK(zt::sampler::round_count(3) == 4 && zt::sampler::round_count(-1) == -1, "round_count");
    s.request_1d_array(2);
    float four[4];
    expect_error([&] { s.pixel_1d(0, four); }, ZT_ERR_BAD_STATE, "pixel_1d before start_pixel");
    s.start_pixel(0, 0);
    expect_error([&] { s.request_2d_array(2); }, ZT_ERR_BAD_STATE, "request after start_pixel");

    // Too small an output: refused before the C call, nothing written.
    float small[3] = {-1, -1, -1};
    expect_error([&] { s.pixel_1d(0, small); }, ZT_ERR_INVALID_ARGUMENT, "pixel_1d into 3 of 4");
    CHECK(small[0] == -1 && small[2] == -1, "nothing written");

    // Failed gets: no exception, the C answer, last_error says why.
    zt::span<const float> none = s.get_1d_array(4);
    CHECK(none.empty() && none.data() == nullptr, "wrong size: empty span, null data");
    CHECK(s.last_error() == zt::errc::array_mismatch, "last_error array_mismatch");
    CHECK(s.get_1d_array(2).size() == 2 && !s.last_error(), "the right size works");
    CHECK(s.get_1d_array(2).data() == nullptr && s.last_error() == zt::errc::array_mismatch,
          "no array left");
    while (s.start_next_sample()) {
    }
    CHECK(s.get_1d() == 0.0f && s.last_error() == zt::errc::bad_state, "get past the last sample");
    zt_float2 p = s.get_2d();
    CHECK(p.x == 0.0f && p.y == 0.0f && s.last_error() == zt::errc::bad_state, "get_2d past the end");
}

void test_handle()
{
    zt::sampler a(options_spp(16, 9));
    zt_sampler *raw = a.get();
    zt::sampler b(std::move(a));
    CHECK(!a && a.get() == nullptr && b.get() == raw, "move constructor moves the handle");
    zt::sampler c;
    CHECK(!c && c.samples_per_pixel() == -1, "default: empty");
    c = std::move(b);
    CHECK(!b && c.get() == raw, "move assignment moves the handle");
    zt::sampler &alias = c;
    c = std::move(alias); // self-move keeps it
    CHECK(c.get() == raw, "self move assignment");

    // Every call on an empty sampler fails as the C call on NULL does.
    expect_error([&] { b.start_pixel(0, 0); }, ZT_ERR_INVALID_ARGUMENT, "start_pixel on empty");
    expect_error([&] { b.clone(1); }, ZT_ERR_INVALID_ARGUMENT, "clone of empty");
    expect_error([&] { b.sample_1d(0, 0, 0, 0); }, ZT_ERR_INVALID_ARGUMENT, "sample_1d on empty");
    CHECK(b.get_1d() == 0.0f && !b.start_next_sample() && b.sample_number() == -1,
          "gets on empty");
    CHECK(b.last_error() == zt::errc::invalid_argument, "last_error of empty");

    // clone(seed) in PIXEL mode = a fresh sampler with that seed.
    zt::sampler d = c.clone(77);
    zt::sampler e(options_spp(16, 77));
    CHECK(d.get() != c.get(), "clone is a new handle");
    d.start_pixel(3, 3);
    e.start_pixel(3, 3);
    bool ok = true;
    for (int i = 0; i < 16; ++i) {
        ok = ok && same(d.get_2d(), e.get_2d()) && same(d.get_1d(), e.get_1d());
        d.start_next_sample();
        e.start_next_sample();
    }
    CHECK(ok, "clone(77) gives a seed-77 sampler's values");

    // release / adopt round trip.
    zt_sampler *r = d.release();
    CHECK(!d && r != nullptr && zt_samples_per_pixel(r) == 16, "release");
    zt::sampler f = zt::sampler::adopt(r);
    CHECK(f.get() == r, "adopt");
}

void test_sample_queries()
{
    zt::sampler s(options_spp(16, 5));
    s.start_pixel(-2, 9);
    s.set_sample_number(11);
    s.get_1d();
    float v1 = s.get_1d(); // 1D dimension 1 of sample 11
    s.get_2d();
    s.get_2d();
    zt_float2 v2 = s.get_2d(); // 2D dimension 2
    CHECK(same(s.sample_1d(-2, 9, 11, 1), v1), "sample_1d == the sequential value");
    CHECK(same(s.sample_2d(-2, 9, 11, 2), v2), "sample_2d == the sequential value");
    CHECK(s.sample_number() == 11, "queries leave the cursor");
    expect_error([&] { s.sample_1d(0, 0, 16, 0); }, ZT_ERR_TOO_LARGE, "index spp");
    expect_error([&] { s.sample_2d(0, 0, -1, 0); }, ZT_ERR_INVALID_ARGUMENT, "index -1");

    const std::int32_t x[3] = {-2, 4, 0}, y[3] = {9, 4, 0}, dim[3] = {1, 0, 7};
    const std::int64_t index[3] = {11, 0, 15};
    float out1[3];
    zt_float2 out2[3];
    s.sample_1d_many(x, y, index, dim, out1);
    s.sample_2d_many(x, y, index, dim, out2);
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
        float c1;
        zt_float2 c2;
        zt_sample_1d(s.get(), x[i], y[i], index[i], dim[i], &c1);
        zt_sample_2d(s.get(), x[i], y[i], index[i], dim[i], &c2);
        ok = ok && same(out1[i], c1) && same(out2[i], c2);
    }
    CHECK(ok && same(out1[0], v1), "the _many forms equal the single queries");
    std::vector<float> four(4, -1.0f);
    expect_error([&] { s.sample_1d_many(x, y, index, dim, four); }, ZT_ERR_INVALID_ARGUMENT,
                 "sizes differ");
    CHECK(four[0] == -1.0f && four[3] == -1.0f, "nothing written");
    s.sample_2d_many(zt::span<const std::int32_t>(), zt::span<const std::int32_t>(),
                     zt::span<const std::int64_t>(), zt::span<const std::int32_t>(),
                     zt::span<zt::float2>());

    // ZT_FLAG_BLUE_NOISE (1.1): the C constant in zt::options.flags.
    zt::options b = options_spp(16, 5);
    b.flags |= ZT_FLAG_BLUE_NOISE;
    zt::sampler blue(b);
    zt_sampler *cb = nullptr;
    CHECK_STATUS(zt_sampler_create(&b, &cb), ZT_OK);
    blue.start_pixel(6, 1);
    zt_start_pixel(cb, 6, 1);
    CHECK(same(blue.get_2d(), zt_get_2d(cb)) && same(blue.sample_1d(6, 1, 3, 2), [&] {
              float f = -1;
              zt_sample_1d(cb, 6, 1, 3, 2, &f);
              return f;
          }()),
          "blue-noise sampler: the C values");
    zt_sampler_destroy(cb);

    zt::options o;
    o.mode = ZT_MODE_PBRT3;
    o.flags = ZT_FLAG_BLUE_NOISE;
    expect_error([&] { zt::sampler s2(o); }, ZT_ERR_UNSUPPORTED, "PBRT3 with ZT_FLAG_BLUE_NOISE");
    o.flags = 0;
    zt::sampler p(o);
    p.start_pixel(0, 0);
    expect_error([&] { p.sample_1d(0, 0, 0, 0); }, ZT_ERR_UNSUPPORTED, "sample_1d in PBRT3 mode");
}

void test_stateless()
{
    std::vector<float> v(37);
    float cv[37];
    zt::van_der_corput(0x1234u, v);
    zt_van_der_corput(37, 0x1234u, cv);
    std::array<zt::float2, 37> p;
    zt_float2 cp[37];
    zt::sobol02(1u, 2u, p);
    zt_sobol02(37, 1u, 2u, cp);
    zt_float2 o[37], co[37];
    zt::sobol02_owen(99u, o);
    zt_sobol02_owen(37, 99u, co);
    bool ok = true;
    for (int i = 0; i < 37; ++i)
        ok = ok && same(v[i], cv[i]) && same(p[i], cp[i]) && same(o[i], co[i]);
    CHECK(ok, "van_der_corput, sobol02, sobol02_owen equal to C");

    std::uint32_t u[10], cu[10], w[5], cw[5];
    zt::sobol02_u32(3u, 4u, u);
    zt_sobol02_u32(5, 3u, 4u, cu);
    zt::van_der_corput_u32(7u, w);
    zt_van_der_corput_u32(5, 7u, cw);
    CHECK(std::memcmp(u, cu, sizeof u) == 0 && std::memcmp(w, cw, sizeof w) == 0, "_u32 forms");
    expect_error([&] { zt::sobol02_u32(0, 0, zt::span<std::uint32_t>(u, 9)); },
                 ZT_ERR_INVALID_ARGUMENT, "sobol02_u32 into an odd count");
    zt::van_der_corput(0, zt::span<float>()); // n == 0 writes nothing
}

} // namespace

int main()
{
    test_errors_and_category();
    test_same_bits_as_c();
    test_statuses_change_nothing();
    test_handle();
    test_sample_queries();
    test_stateless();
    const std::string name = "test_zerotwo_hpp (__cplusplus " + std::to_string(__cplusplus) + ")";
    return check_report(name.c_str());
}
