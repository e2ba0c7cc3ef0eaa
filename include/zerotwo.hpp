/*
 * zerotwo.hpp - the C++ interface of libzerotwo: header-only, C++11, over
 * the C API of zerotwo.h (which it includes; link -lzerotwo as from C).
 *
 *   zt::options o;                 // zt_options with the defaults
 *   o.samples_per_pixel = 64;
 *   zt::sampler s(o);              // throws zt::error on failure
 *   s.request_2d_array(4);
 *   s.start_pixel(x, y);
 *   do {
 *       zt::float2 film = s.get_2d();
 *       zt::span<const zt::float2> light = s.get_2d_array(4);
 *   } while (s.start_next_sample());
 *
 * Statuses.  Every call whose C function returns a zt_status throws
 * zt::error (a std::system_error) when it is not ZT_OK; a call that
 * throws changed nothing, as in C.  error::status() is the zt_status,
 * error::code() a std::error_code of zt::category(), which compares
 * equal to the zt::errc values (e.code() == zt::errc::too_large).
 * The per-sample calls never throw and cost what the C calls cost: they
 * are inline forwarders.  get_1d, get_2d and sample_number compile to a
 * load of the handle and a tail call to the C function; get_1d_array and
 * get_2d_array add the span's size, start_next_sample and
 * set_sample_number the int-to-bool test (tests/cxx/check_hpp.sh reads
 * the object code of g++ and clang++ -O2).  They answer as in C (0, {0, 0}, an empty span whose data() is nullptr,
 * false) and last_error() says why.  They, and the other calls that
 * return no status, are not declared noexcept although they cannot
 * throw: the C declarations have no exception specification, so a
 * noexcept wrapper would have to keep a frame (no tail call) to call
 * std::terminate should one throw.  Exceptions are required: without
 * them use zerotwo.h (sampler::get() gives the C handle).
 *
 * The handle.  zt::sampler owns one zt_sampler: move-only (a moved-from
 * sampler is empty, and every call on an empty one fails with
 * ZT_ERR_INVALID_ARGUMENT as the C calls do on NULL); clone(seed) makes
 * the deep copy of zt_sampler_clone.  Thread rule as in C: one thread at
 * a time per sampler, except the const sample_* queries (1.1), which any
 * number of threads may call on one sampler at once.
 *
 * Arrays.  zt::span<T> is a pointer and a size (built from a pointer and
 * a count, a C array, or any container with data() and size(), such as
 * std::vector or std::array); the arrays of a sample are spans into the
 * sampler's memory, valid as long as the C pointers are (until the
 * sampler moves to another sample or is destroyed).
 */
#ifndef ZEROTWO_HPP
#define ZEROTWO_HPP

#include <zerotwo.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <system_error>
#include <type_traits>

#if !defined(__cpp_exceptions) && !defined(__EXCEPTIONS) && !defined(_CPPUNWIND)
#error "zerotwo.hpp reports statuses as exceptions; without exceptions include zerotwo.h"
#endif

namespace zt {

using float2 = zt_float2;

/* ------------------------------------------------------------- statuses */

/* The error statuses of zerotwo.h, as a std::error_code enum. */
enum class errc : std::int32_t {
    invalid_argument = ZT_ERR_INVALID_ARGUMENT,
    out_of_memory = ZT_ERR_OUT_OF_MEMORY,
    too_large = ZT_ERR_TOO_LARGE,
    bad_state = ZT_ERR_BAD_STATE,
    array_mismatch = ZT_ERR_ARRAY_MISMATCH,
    unsupported = ZT_ERR_UNSUPPORTED
};

} // namespace zt

/* e.code() == zt::errc::bad_state, std::error_code ec = zt::errc::...: */
namespace std {
template <>
struct is_error_code_enum<zt::errc> : true_type {};
} // namespace std

namespace zt {

namespace detail {
class category_impl final : public std::error_category {
public:
    const char *name() const noexcept override { return "zerotwo"; }
    std::string message(int ev) const override
    {
        return zt_status_string(static_cast<zt_status>(ev));
    }
};
} // namespace detail

/* The error category of zerotwo statuses; message() is zt_status_string. */
inline const std::error_category &category() noexcept
{
    static const detail::category_impl c;
    return c;
}

inline std::error_code make_error_code(errc e) noexcept
{
    return std::error_code(static_cast<int>(e), category());
}

/* A status as a std::error_code (ZT_OK: no error, false). */
inline std::error_code status_code(zt_status s) noexcept
{
    return std::error_code(static_cast<int>(s), category());
}

/* Thrown for every status other than ZT_OK. */
class error : public std::system_error {
public:
    explicit error(zt_status s) : std::system_error(status_code(s)) {}
    zt_status status() const noexcept { return static_cast<zt_status>(code().value()); }
};

namespace detail {
/* Out of line and cold: the inlined checks stay a compare and a branch. */
#if defined(__GNUC__)
#define ZT_HPP_COLD_ __attribute__((noinline, cold))
#else
#define ZT_HPP_COLD_
#endif
[[noreturn]] inline ZT_HPP_COLD_ void raise(zt_status s)
{
    throw error(s);
}

#undef ZT_HPP_COLD_

inline void check(zt_status s)
{
    if (s != ZT_OK)
        raise(s);
}

/* A count for the C calls that take a uint32_t n. */
inline std::uint32_t count32(std::size_t n)
{
    if (n > UINT32_MAX)
        raise(ZT_ERR_TOO_LARGE);
    return static_cast<std::uint32_t>(n);
}

template <class C>
using data_pointer = decltype(std::declval<C &>().data());
} // namespace detail

/* --------------------------------------------------------------- arrays */

/* A view of n contiguous T: a pointer and a size. */
template <class T>
class span {
public:
    using element_type = T;
    using value_type = typename std::remove_cv<T>::type;
    using size_type = std::size_t;
    using pointer = T *;
    using reference = T &;
    using iterator = T *;

    constexpr span() noexcept : data_(nullptr), size_(0) {}
    constexpr span(T *data, std::size_t size) noexcept : data_(data), size_(size) {}
    template <std::size_t N>
    constexpr span(T (&a)[N]) noexcept : data_(a), size_(N) {}
    /* Any contiguous container: std::vector, std::array, std::span... */
    template <class C, class = typename std::enable_if<
                           !std::is_same<typename std::remove_cv<C>::type, span>::value &&
                           std::is_convertible<detail::data_pointer<C>, T *>::value>::type>
    span(C &c) : data_(c.data()), size_(static_cast<std::size_t>(c.size())) {}
    template <class C, class = typename std::enable_if<
                           !std::is_same<C, span>::value &&
                           std::is_convertible<detail::data_pointer<const C>, T *>::value>::type>
    span(const C &c) : data_(c.data()), size_(static_cast<std::size_t>(c.size())) {}
    /* span<U> to span<const U>. */
    template <class U, class = typename std::enable_if<
                           std::is_convertible<U (*)[], T (*)[]>::value>::type>
    constexpr span(const span<U> &s) noexcept : data_(s.data()), size_(s.size()) {}

    constexpr T *data() const noexcept { return data_; }
    constexpr std::size_t size() const noexcept { return size_; }
    constexpr bool empty() const noexcept { return size_ == 0; }
    constexpr T &operator[](std::size_t i) const noexcept { return data_[i]; }
    constexpr T *begin() const noexcept { return data_; }
    constexpr T *end() const noexcept { return data_ + size_; }

private:
    T *data_;
    std::size_t size_;
};

/* -------------------------------------------------------------- version */

/* The linked library's version (compare with ZT_VERSION_NUMBER). */
inline unsigned version() { return zt_version(); }
inline const char *version_string() { return zt_version_string(); }
inline const char *status_string(zt_status s) { return zt_status_string(s); }

/* -------------------------------------------------------------- options */

/* zt_options filled with the defaults (zt_options_init); set its fields
 * as in C (o.mode = ZT_MODE_PBRT3; o.flags |= ZT_FLAG_EXACT_SPP; ...). */
class options : public zt_options {
public:
    options() : zt_options() { zt_options_init(this); }
};

/* -------------------------------------------------------------- sampler */

class sampler {
public:
    /* Empty: no handle (every call fails as on NULL); assign one later. */
    sampler() noexcept : h_(nullptr) {}
    /* zt_sampler_create(&opt); throws zt::error. */
    explicit sampler(const zt_options &opt) : h_(nullptr)
    {
        detail::check(zt_sampler_create(&opt, &h_));
    }
    /* Take ownership of a handle made by the C API (or release()). */
    static sampler adopt(zt_sampler *h) noexcept { return sampler(h, adopt_tag()); }

    sampler(const sampler &) = delete;
    sampler &operator=(const sampler &) = delete;
    sampler(sampler &&o) noexcept : h_(o.h_) { o.h_ = nullptr; }
    sampler &operator=(sampler &&o) noexcept
    {
        if (this != &o) {
            zt_sampler_destroy(h_);
            h_ = o.h_;
            o.h_ = nullptr;
        }
        return *this;
    }
    ~sampler() { zt_sampler_destroy(h_); }

    /* zt_sampler_clone: the deep copy with a new seed; throws. */
    sampler clone(std::uint64_t seed) const
    {
        zt_sampler *c = nullptr;
        detail::check(zt_sampler_clone(h_, seed, &c));
        return adopt(c);
    }

    /* The C handle (still owned here); release() gives up ownership. */
    zt_sampler *get() const noexcept { return h_; }
    zt_sampler *release() noexcept
    {
        zt_sampler *h = h_;
        h_ = nullptr;
        return h;
    }
    explicit operator bool() const noexcept { return h_ != nullptr; }

    /* The status of the latest non-const call (no error after a success). */
    std::error_code last_error() const { return status_code(zt_sampler_last_error(h_)); }
    /* After rounding; -1 when empty. */
    std::int64_t samples_per_pixel() const { return zt_samples_per_pixel(h_); }
    /* Smallest power of two >= n (0 for 0, -1 out of range). */
    static std::int32_t round_count(std::int32_t n) { return zt_round_count(nullptr, n); }

    /* Before the first start_pixel; n a power of two (round_count). */
    void request_1d_array(std::int32_t n) { detail::check(zt_request_1d_array(h_, n)); }
    void request_2d_array(std::int32_t n) { detail::check(zt_request_2d_array(h_, n)); }

    void start_pixel(std::int32_t x, std::int32_t y) { detail::check(zt_start_pixel(h_, x, y)); }
    /* true while samples remain. */
    bool start_next_sample() { return zt_start_next_sample(h_) != 0; }
    /* true if index < spp. */
    bool set_sample_number(std::int64_t index) { return zt_set_sample_number(h_, index) != 0; }

    float get_1d() { return zt_get_1d(h_); }
    float2 get_2d() { return zt_get_2d(h_); }
    /* The next requested array (n values); empty with data() == nullptr
     * on failure (none left, or another size: last_error()). */
    span<const float> get_1d_array(std::int32_t n)
    {
        const float *p = zt_get_1d_array(h_, n);
        return p ? span<const float>(p, static_cast<std::size_t>(n)) : span<const float>();
    }
    span<const float2> get_2d_array(std::int32_t n)
    {
        const float2 *p = zt_get_2d_array(h_, n);
        return p ? span<const float2>(p, static_cast<std::size_t>(n)) : span<const float2>();
    }

    /* Dimension dim of every sample of the current pixel into out, which
     * must hold samples_per_pixel() values (else invalid_argument). */
    void pixel_1d(std::int32_t dim, span<float> out)
    {
        check_room(out.size());
        detail::check(zt_pixel_1d(h_, dim, out.data()));
    }
    void pixel_2d(std::int32_t dim, span<float2> out)
    {
        check_room(out.size());
        detail::check(zt_pixel_2d(h_, dim, out.data()));
    }

    /* 1.1.  Sample `index`, dimension `dim` of pixel (x, y), without
     * moving the cursors (PIXEL mode; PBRT3: unsupported); throws. */
    float sample_1d(std::int32_t x, std::int32_t y, std::int64_t index, std::int32_t dim) const
    {
        float v;
        detail::check(zt_sample_1d(h_, x, y, index, dim, &v));
        return v;
    }
    float2 sample_2d(std::int32_t x, std::int32_t y, std::int64_t index, std::int32_t dim) const
    {
        float2 v;
        detail::check(zt_sample_2d(h_, x, y, index, dim, &v));
        return v;
    }
    /* out.size() queries; x, y, index and dim hold as many (else
     * invalid_argument). */
    void sample_1d_many(span<const std::int32_t> x, span<const std::int32_t> y,
                        span<const std::int64_t> index, span<const std::int32_t> dim,
                        span<float> out) const
    {
        check_same(out.size(), x.size(), y.size(), index.size(), dim.size());
        detail::check(zt_sample_1d_many(h_, out.size(), x.data(), y.data(), index.data(),
                                        dim.data(), out.data()));
    }
    void sample_2d_many(span<const std::int32_t> x, span<const std::int32_t> y,
                        span<const std::int64_t> index, span<const std::int32_t> dim,
                        span<float2> out) const
    {
        check_same(out.size(), x.size(), y.size(), index.size(), dim.size());
        detail::check(zt_sample_2d_many(h_, out.size(), x.data(), y.data(), index.data(),
                                        dim.data(), out.data()));
    }
    /* The current sample index; -1 before the first start_pixel. */
    std::int64_t sample_number() const { return zt_sample_number(h_); }

private:
    struct adopt_tag {};
    sampler(zt_sampler *h, adopt_tag) noexcept : h_(h) {}

    void check_room(std::size_t n) const
    {
        const std::int64_t spp = zt_samples_per_pixel(h_);
        if (spp >= 0 && static_cast<std::uint64_t>(n) < static_cast<std::uint64_t>(spp))
            detail::raise(ZT_ERR_INVALID_ARGUMENT);
    }
    static void check_same(std::size_t n, std::size_t a, std::size_t b, std::size_t c,
                           std::size_t d)
    {
        if (a != n || b != n || c != n || d != n)
            detail::raise(ZT_ERR_INVALID_ARGUMENT);
    }

    zt_sampler *h_;
};

/* --------------------------------------------------- stateless sequences */

/* out.size() points; throws (too_large beyond 2^32 - 1 points). */
inline void van_der_corput(std::uint32_t scramble, span<float> out)
{
    detail::check(zt_van_der_corput(detail::count32(out.size()), scramble, out.data()));
}
inline void sobol02(std::uint32_t scramble_x, std::uint32_t scramble_y, span<float2> out)
{
    detail::check(zt_sobol02(detail::count32(out.size()), scramble_x, scramble_y, out.data()));
}
inline void van_der_corput_u32(std::uint32_t scramble, span<std::uint32_t> out)
{
    detail::check(zt_van_der_corput_u32(detail::count32(out.size()), scramble, out.data()));
}
/* out holds x0 y0 x1 y1 ...: out.size() / 2 points (an odd size is
 * invalid_argument). */
inline void sobol02_u32(std::uint32_t scramble_x, std::uint32_t scramble_y,
                        span<std::uint32_t> out)
{
    if (out.size() % 2 != 0)
        detail::raise(ZT_ERR_INVALID_ARGUMENT);
    detail::check(zt_sobol02_u32(detail::count32(out.size() / 2), scramble_x, scramble_y,
                                 out.data()));
}
inline void sobol02_owen(std::uint64_t seed, span<float2> out)
{
    detail::check(zt_sobol02_owen(detail::count32(out.size()), seed, out.data()));
}

} // namespace zt

#endif /* ZEROTWO_HPP */
