/* fuzz_api.c - libFuzzer target: the input is a program of API calls.
 *
 * The bytes decode into options (of any size and content) and then a
 * sequence of calls with arbitrary arguments: requests, start_pixel,
 * next, set_sample_number, gets, arrays with right and wrong counts,
 * pixel_*, clone (in any state), destroy, calls on NULL, the stateless
 * sequences (also at n near 2^32, into bigbuf.h's guarded reservation),
 * the 1.1 calls zt_sample_1d/2d, their _many forms and zt_sample_number.
 * After every call the target checks what SPEC.md states:
 *
 *   - the status is the one the contract gives for that call in that
 *     state (a small model of the handle tracks started / index /
 *     counters / arrays); when several rules are broken at once, the
 *     first in the order of zerotwo(3) and zt_sampler_create(3);
 *   - zt_sampler_last_error is that status (const calls leave it);
 *   - every float returned is in [0, 1) and normal (or 0); PIXEL mode
 *     floats are multiples of 2^-24 (its exact conversion);
 *   - a failed call changes nothing: handle A gets every call, its twin
 *     B only the calls that succeeded on A, and every successful call
 *     must give the same bits on both;
 *   - PIXEL values depend only on (seed, x, y, i, d, ...): a get may be
 *     re-derived with a fresh sampler by random access;
 *   - PIXEL mode: arrays and pixel_* blocks are stratified / nets;
 *     pixel_* equals what the gets return;
 *   - a returned array stays unchanged until the sampler moves on;
 *   - clones of the twins are twins (PBRT3: whatever the seed's high
 *     32 bits), start with ZT_OK and keep the sample index; PIXEL clones
 *     equal a fresh sampler with their seed;
 *   - zt_sample_* equal the sequential calls (the very next get, or a
 *     fresh sampler), the _many forms the single ones; ZT_ERR_UNSUPPORTED
 *     in PBRT3 mode; nothing written on failure;
 *   - at n = 2^32 - 16 .. 2^32 - 1 the stateless calls write in order
 *     from out[0], nothing before it, and their first elements are those
 *     of a small call; ZT_FUZZ_FULL_N=k lets the first k such calls of
 *     the process run to the end: ZT_OK, nothing at or past out[n], every
 *     element written, every float in [0, 1).
 *
 * A violation prints what failed and aborts (a libFuzzer finding).  Work
 * per input is bounded (big but valid sizes are skipped, see BUDGET) so
 * that the target runs at thousands of executions per second; the big
 * valid cases are in tests/test_hard_cases.c.
 *
 * Built by tests/fuzz/fuzz.mk with clang -fsanitize=fuzzer,address,
 * undefined; tests/fuzz/replay.c gives it a main() to replay the corpus
 * without libFuzzer (make check, valgrind).  Seed corpus: corpus/,
 * written by make_corpus.py (which documents the byte encoding).
 */
#if defined(__linux__)
#define _GNU_SOURCE /* mremap, for bigbuf.h */
#endif

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "zerotwo.h"

#if defined(__linux__) && UINTPTR_MAX > 0xffffffffu
#define ZT_FUZZ_BIGBUF 1
#include "../bigbuf.h"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* ------------------------------------------------------------ failing */

static void fail(const char *what, long long a, long long b)
{
    fprintf(stderr, "zerotwo fuzz invariant violated: %s (%lld, %lld)\n", what, a, b);
    abort();
}

#define ENSURE(cond, what, a, b)                                          \
    do {                                                                  \
        if (!(cond))                                                      \
            fail(what, (long long)(a), (long long)(b));                   \
    } while (0)

/* ------------------------------------------------------------ reading */

typedef struct reader {
    const uint8_t *p;
    size_t n;
} reader;

static uint8_t u8(reader *r)
{
    if (r->n == 0)
        return 0;
    --r->n;
    return *r->p++;
}

static uint32_t u32(reader *r)
{
    uint32_t v = 0;
    int i;
    for (i = 0; i < 4; ++i)
        v |= (uint32_t)u8(r) << (8 * i);
    return v;
}

static uint64_t u64(reader *r)
{
    uint64_t lo = u32(r);
    return lo | (uint64_t)u32(r) << 32;
}

static int32_t to_i32(uint32_t u)
{
    return u <= (uint32_t)INT32_MAX ? (int32_t)u : -(int32_t)(~u) - 1;
}

static int64_t to_i64(uint64_t u)
{
    return u <= (uint64_t)INT64_MAX ? (int64_t)u : -(int64_t)(~u) - 1;
}

/* An int32 biased to the edges: small, 2^k, 2^k +- 1, extremes, raw. */
static int32_t gi32(reader *r)
{
    uint8_t s = u8(r);
    uint32_t p = 1u << (s & 31);
    if (s < 0x80)
        return (int32_t)s;
    if (s < 0xa0)
        return to_i32(p);
    if (s < 0xc0)
        return to_i32(p + 1u);
    if (s < 0xe0)
        return to_i32(p - 1u);
    switch (s) {
    case 0xe0: return INT32_MIN;
    case 0xe1: return INT32_MAX;
    case 0xe2: return -1;
    case 0xe3: return -(int32_t)u8(r);
    default: return to_i32(u32(r));
    }
}

static int64_t gi64(reader *r)
{
    uint8_t s = u8(r);
    uint64_t p = (uint64_t)1 << (s & 63);
    if (s < 0x80)
        return (int64_t)s;
    if (s < 0xc0)
        return to_i64(p);              /* 2^k, k = 0 .. 63 */
    if (s < 0xe0)
        return to_i64(((uint64_t)2 << (s & 31)) - 1u); /* 2^(k+1) - 1 */
    switch (s) {
    case 0xe0: return INT64_MIN;
    case 0xe1: return INT64_MAX;
    case 0xe2: return -1;
    case 0xe3: return to_i64(p + 1u);
    case 0xe4: return to_i64(((uint64_t)1 << (u8(r) & 63)) + 1u);
    case 0xe5: return to_i64(((uint64_t)1 << (u8(r) & 63)) - 1u);
    default: return to_i64(u64(r));
    }
}

/* --------------------------------------------------------------- model */

#define MAX_ARRAYS 16
#define BUDGET 40000u        /* values computed per input, roughly */
#define MAX_ARRAY_N 4096     /* largest array actually requested */
#define MAX_PBRT3_PIXEL 4096u /* PBRT3 values per start_pixel */
#define MAX_BULK 4096        /* largest spp given a pixel_* buffer */
#define MAX_HELD 8

#define BIT(st) (1u << (unsigned)(st))
/* The rules of a call are listed in the documented order (zerotwo(3),
 * zt_sampler_create(3)): the first one broken decides the status. */
#define FIRST(bad, st)                                                    \
    do {                                                                  \
        if (!(bad))                                                       \
            (bad) = BIT(st);                                              \
    } while (0)

typedef struct held {
    const void *ptr;
    void *copy;
    size_t bytes;
} held;

typedef struct model {
    int32_t mode, scramble, dims;
    uint32_t flags;
    int64_t spp;
    uint64_t seed;
    int started;
    int32_t px, py;
    int64_t index;
    int32_t dim[2], cursor[2], n_arr[2];
    int32_t arr[2][MAX_ARRAYS];
    uint64_t pixel_cost; /* PBRT3: values made per start_pixel */
    int last;            /* expected last_error, -1 unknown */
    /* the latest pixel_* result of the current pixel (compared with gets) */
    int bulk_kind;       /* 0 none, 1 or 2 */
    int32_t bulk_dim;
    void *bulk;
} model;

typedef struct world {
    zt_sampler *a, *b; /* a: every call; b: the successful ones */
    model m;
    uint64_t work;
    held held[MAX_HELD];
    int n_held;
    int huge_done; /* a huge stateless call made in this input */
} world;

static int float_eq(float a, float b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static void check_float(float f, int exact)
{
    ENSURE(f >= 0.0f && f < 1.0f, "float in [0,1)", (long long)(f * 1e9), 0);
    ENSURE(f == 0.0f || isnormal(f), "float normal", 0, 0);
    if (exact) {
        float t = f * 16777216.0f; /* exact: f is k * 2^-24 */
        ENSURE(t == floorf(t), "PIXEL float a multiple of 2^-24", (long long)t, 0);
    }
}

static void check_status(zt_status st, unsigned want, const char *what)
{
    if (!(want & BIT(st))) {
        fprintf(stderr, "call %s: status %d (%s), allowed mask 0x%x\n", what, (int)st,
                zt_status_string(st), want);
        fail("status as SPEC.md says", st, want);
    }
}

static void check_last(world *w, const char *what)
{
    if (w->a && w->m.last >= 0 && zt_sampler_last_error(w->a) != w->m.last) {
        fprintf(stderr, "after %s: last_error %d, wanted %d\n", what,
                (int)zt_sampler_last_error(w->a), w->m.last);
        fail("last_error is the latest call's status", zt_sampler_last_error(w->a), w->m.last);
    }
}

static int is_pow2_or_0(int64_t n)
{
    return n >= 0 && (n & (n - 1)) == 0;
}

static unsigned log2u(uint64_t v)
{
    unsigned k = 0;
    while (v > 1u) {
        v >>= 1;
        ++k;
    }
    return k;
}

/* ---------------------------------------------------------- nets, exact */

static uint32_t fixed_of(float f)
{
    return (uint32_t)((double)f * 4294967296.0);
}

/* 2^m points (x, y) (y NULL: 1D) with stride, every aligned 2^k block
 * stratified / a net for k <= m.  O(2^m * m^2): callers keep m small. */
static void check_blocks(const float *xs, const float *ys, size_t stride, unsigned m,
                         int only_full, const char *what)
{
    static unsigned char seen[1u << 12];
    size_t n = (size_t)1 << m, start, i;
    unsigned k, a;
    for (k = only_full ? m : 0; k <= m; ++k) {
        size_t bn = (size_t)1 << k;
        for (start = 0; start < n; start += bn) {
            for (a = 0; a <= (ys ? k : 0); ++a) {
                unsigned b = k - a;
                memset(seen, 0, bn);
                for (i = start; i < start + bn; ++i) {
                    uint32_t x = fixed_of(xs[i * stride]);
                    size_t cell;
                    if (ys) {
                        uint32_t y = fixed_of(ys[i * stride]);
                        size_t cx = a ? x >> (32 - a) : 0;
                        size_t cy = b ? y >> (32 - b) : 0;
                        cell = (cx << b) | cy;
                    } else {
                        cell = k ? x >> (32 - k) : 0;
                    }
                    if (seen[cell]) {
                        fprintf(stderr, "%s: block [%zu, %zu) of 2^%u, shape 2^-%u x 2^-%u\n",
                                what, start, start + bn, k, a, b);
                        fail("every aligned power-of-two block a net", (long long)start, k);
                    }
                    seen[cell] = 1;
                }
            }
        }
    }
}

/* ----------------------------------------------------------- the pair */

static void release_held(world *w)
{
    int i;
    for (i = 0; i < w->n_held; ++i) {
        ENSURE(memcmp(w->held[i].ptr, w->held[i].copy, w->held[i].bytes) == 0,
               "array unchanged until the sampler moves", i, w->held[i].bytes);
        free(w->held[i].copy);
    }
    w->n_held = 0;
}

static void hold(world *w, const void *p, size_t bytes)
{
    void *c;
    if (w->n_held == MAX_HELD || bytes == 0)
        return;
    c = malloc(bytes);
    if (!c)
        return;
    memcpy(c, p, bytes);
    w->held[w->n_held].ptr = p;
    w->held[w->n_held].copy = c;
    w->held[w->n_held].bytes = bytes;
    ++w->n_held;
}

static void drop_bulk(model *m)
{
    free(m->bulk);
    m->bulk = NULL;
    m->bulk_kind = 0;
}

static void drop_pair(world *w)
{
    release_held(w);
    drop_bulk(&w->m);
    zt_sampler_destroy(w->a);
    zt_sampler_destroy(w->b);
    w->a = w->b = NULL;
}

/* Warnings of the current create.  log_user is &log_calls, or NULL when
 * struct_size does not cover it (then the library passes its default). */
static int log_calls;

static void count_log(void *user, const char *message)
{
    ENSURE(user == NULL || user == &log_calls, "log gets log_user", 0, 0);
    ENSURE(message != NULL && strlen(message) > 0, "log message non-empty", 0, 0);
    ++log_calls;
}

/* The effective options of a caller's struct, and the statuses SPEC.md
 * allows for it. */
static unsigned options_verdict(const zt_options *full, uint32_t size,
                                const unsigned char *extra, size_t n_extra,
                                model *out, int *rounds)
{
    zt_options e;
    unsigned bad = 0;
    size_t i;
    int64_t spp, r;
    zt_options_init(&e);
    *rounds = 0;
    if (size < 8u || size > 4096u)
        return BIT(ZT_ERR_INVALID_ARGUMENT);
    for (i = 0; i < n_extra; ++i)
        if (extra[i])
            FIRST(bad, ZT_ERR_UNSUPPORTED);
#define COVER(f)                                                          \
    if (offsetof(zt_options, f) + sizeof e.f <= size)                     \
        e.f = full->f;
    COVER(mode) COVER(scramble) COVER(sampled_dimensions) COVER(flags)
    COVER(reserved) COVER(samples_per_pixel) COVER(seed)
#undef COVER
    if (e.mode != ZT_MODE_PIXEL && e.mode != ZT_MODE_PBRT3)
        FIRST(bad, ZT_ERR_INVALID_ARGUMENT);
    if (e.scramble < -1 || e.scramble > 2)
        FIRST(bad, ZT_ERR_INVALID_ARGUMENT);
    if ((e.flags & ~15u) || e.reserved) /* 1.1: ZT_FLAG_BLUE_NOISE = 8 */
        FIRST(bad, ZT_ERR_INVALID_ARGUMENT);
    if (e.mode == ZT_MODE_PBRT3 && e.sampled_dimensions < 0)
        FIRST(bad, ZT_ERR_INVALID_ARGUMENT);
    spp = e.samples_per_pixel;
    if (spp <= 0)
        FIRST(bad, ZT_ERR_INVALID_ARGUMENT);
    else if (spp > ((int64_t)1 << 31))
        FIRST(bad, ZT_ERR_TOO_LARGE);
    else {
        for (r = 1; r < spp; r <<= 1)
            ;
        if (r != spp) {
            if (e.flags & ZT_FLAG_EXACT_SPP)
                FIRST(bad, ZT_ERR_INVALID_ARGUMENT);
            *rounds = 1;
        }
        spp = r;
    }
    if (e.mode == ZT_MODE_PBRT3 &&
        ((e.scramble != ZT_SCRAMBLE_DEFAULT && e.scramble != ZT_SCRAMBLE_XOR) || e.seed ||
         (e.flags & ZT_FLAG_BLUE_NOISE)))
        FIRST(bad, ZT_ERR_UNSUPPORTED);
    memset(out, 0, sizeof *out);
    out->mode = e.mode;
    out->scramble = e.scramble == ZT_SCRAMBLE_DEFAULT
                        ? (e.mode == ZT_MODE_PBRT3 ? ZT_SCRAMBLE_XOR : ZT_SCRAMBLE_OWEN)
                        : e.scramble;
    out->dims = e.sampled_dimensions;
    out->flags = e.flags;
    out->spp = spp;
    out->seed = e.seed;
    out->pixel_cost = (uint64_t)spp * (1u + 2u * (uint64_t)(e.sampled_dimensions > 0 ? e.sampled_dimensions : 0));
    out->last = -1;
    return bad ? bad : BIT(ZT_OK);
}

static const uint32_t size_choices[] = {
    0, 1, 4, 7, 8, 11, 12, 16, 20, 24, 28, 32, 36, 40, 48, 56, 63, 64,
    65, 72, 80, 128, 4095, 4096, 4097, 65536, 0x80000000u, 0xffffffffu};

/* Decode options and create the pair (a and b from the same bytes). */
static void op_create(world *w, reader *r)
{
    uint8_t form = u8(r);
    zt_options o;
    uint32_t size = (uint32_t)sizeof o, alloc;
    unsigned char *buf;
    unsigned want;
    model m;
    int rounds = 0, logs_b = 0;
    zt_sampler *a = NULL, *b = NULL;
    zt_status st;

    drop_pair(w);
    if (form == 0) { /* NULL: all defaults */
        zt_options d;
        zt_options_init(&d);
        want = options_verdict(&d, size, NULL, 0, &m, &rounds);
        st = zt_sampler_create(NULL, &a);
        check_status(st, want, "create(NULL)");
        ENSURE(zt_sampler_create(NULL, &b) == ZT_OK, "twin create", 0, 0);
        w->a = a;
        w->b = b;
        w->m = m;
        ENSURE(zt_samples_per_pixel(a) == 16, "default spp 16", zt_samples_per_pixel(a), 16);
        return;
    }
    zt_options_init(&o);
    {
        uint32_t present = u8(r) | (uint32_t)u8(r) << 8;
        if (present & 1u)
            o.mode = gi32(r);
        if (present & 2u)
            o.scramble = to_i32((uint32_t)gi32(r) - 1u);
        if (present & 4u)
            o.sampled_dimensions = gi32(r);
        if (present & 8u)
            o.flags = (uint32_t)gi32(r);
        if (present & 16u)
            o.reserved = (uint32_t)gi32(r);
        if (present & 32u)
            o.samples_per_pixel = gi64(r);
        if (present & 64u)
            o.seed = (uint64_t)gi64(r);
        if (present & 128u) {
            o.log = count_log;
            o.log_user = &log_calls;
        }
        if (present & 256u) {
            uint8_t c = u8(r);
            if (c < sizeof size_choices / sizeof size_choices[0])
                size = size_choices[c];
            else if (c & 1u)
                size = u8(r) | (uint32_t)u8(r) << 8;
            else
                size = u32(r);
        }
        if (present & 512u)
            o.samples_per_pixel = (int64_t)1 << (u8(r) % 32); /* spp 2^k, k < 32 */
        if (present & 1024u)
            o.mode = ZT_MODE_PBRT3;
        o.struct_size = size;
        /* Bytes a newer caller would send: zero, or one nonzero byte. */
        alloc = size < 4u ? 4u : (size > 4096u ? (uint32_t)sizeof o : size);
        buf = (unsigned char *)calloc(1, alloc > sizeof o ? alloc : sizeof o);
        if (!buf)
            return;
        memcpy(buf, &o, sizeof o);
        if ((present & 2048u) && size > sizeof o && size <= 4096u)
            buf[sizeof o + (u8(r) | (uint32_t)u8(r) << 8) % (size - sizeof o)] = (unsigned char)(u8(r) | 1u);
        want = options_verdict(&o, size, buf + sizeof o,
                               size > sizeof o && size <= 4096u ? size - sizeof o : 0, &m, &rounds);
        /* A valid PBRT3 sampler costs spp * (1 + 2 * dims) per pixel: keep
         * it small (the big ones are in tests/test_hard_cases.c). */
        if (want == BIT(ZT_OK) && m.mode == ZT_MODE_PBRT3 && m.pixel_cost > MAX_PBRT3_PIXEL) {
            free(buf);
            return;
        }
        /* The exact-size buffer: ASan reports any read past it. */
        {
            unsigned char *exact = (unsigned char *)malloc(alloc);
            if (!exact) {
                free(buf);
                return;
            }
            memcpy(exact, buf, alloc);
            free(buf);
            buf = exact;
        }
    }
    log_calls = 0;
    st = zt_sampler_create((const zt_options *)(void *)buf, &a);
    check_status(st, want, "create");
    ENSURE((st == ZT_OK) == (a != NULL), "*out set only on success", st, 0);
    if (st == ZT_OK) {
        int log_seen = o.log && offsetof(zt_options, log) + sizeof o.log <= size;
        ENSURE(log_calls == (rounds && log_seen ? 1 : 0), "one warning when spp rounded",
               log_calls, rounds);
        ENSURE(zt_samples_per_pixel(a) == m.spp, "spp after rounding", zt_samples_per_pixel(a), m.spp);
        log_calls = 0;
        st = zt_sampler_create((const zt_options *)(void *)buf, &b);
        ENSURE(st == ZT_OK && b, "twin create", st, 0);
        (void)logs_b;
        w->a = a;
        w->b = b;
        w->m = m;
        w->work += m.mode == ZT_MODE_PBRT3 ? m.pixel_cost : 0;
    } else {
        ENSURE(log_calls <= 1, "at most one warning", log_calls, 0);
    }
    free(buf);
}

/* ------------------------------------------------------------- the ops */

static void op_request(world *w, reader *r, int kind)
{
    model *m = &w->m;
    int32_t n = gi32(r);
    unsigned bad = 0;
    zt_status st;
    int k = kind - 1;
    if (m->started)
        FIRST(bad, ZT_ERR_BAD_STATE);
    if (n > (1 << 30)) /* no such n is a power of two: TOO_LARGE first */
        FIRST(bad, ZT_ERR_TOO_LARGE);
    if (n < 0 || !is_pow2_or_0(n))
        FIRST(bad, ZT_ERR_INVALID_ARGUMENT);
    if (m->mode == ZT_MODE_PIXEL && n > 0 && m->spp * (int64_t)n > ((int64_t)1 << 32))
        FIRST(bad, ZT_ERR_TOO_LARGE);
    if (m->mode == ZT_MODE_PBRT3 && n >= 0 && m->spp * (int64_t)(n > 1 ? n : 1) > ((int64_t)1 << 31))
        FIRST(bad, ZT_ERR_TOO_LARGE);
    if (!bad) {
        /* Valid: skip what would be too big to run fast. */
        uint64_t c = (uint64_t)m->spp * (uint64_t)(n > 1 ? n : 1);
        if (n > MAX_ARRAY_N || m->n_arr[k] == MAX_ARRAYS)
            return;
        if (m->mode == ZT_MODE_PBRT3 && m->pixel_cost + c > MAX_PBRT3_PIXEL)
            return;
        if (m->mode == ZT_MODE_PBRT3)
            m->pixel_cost += c;
    }
    st = kind == 1 ? zt_request_1d_array(w->a, n) : zt_request_2d_array(w->a, n);
    check_status(st, bad ? bad : BIT(ZT_OK), "request");
    m->last = st;
    if (st == ZT_OK) {
        zt_status sb = kind == 1 ? zt_request_1d_array(w->b, n) : zt_request_2d_array(w->b, n);
        ENSURE(sb == ZT_OK, "twin request", sb, n);
        m->arr[k][m->n_arr[k]++] = n;
    }
}

static void moved(world *w)
{
    release_held(w);
}

static void op_start_pixel(world *w, reader *r)
{
    model *m = &w->m;
    int32_t x = gi32(r), y = gi32(r);
    zt_status st;
    moved(w);
    if (m->mode == ZT_MODE_PBRT3)
        w->work += m->pixel_cost;
    st = zt_start_pixel(w->a, x, y);
    check_status(st, BIT(ZT_OK), "start_pixel");
    ENSURE(zt_start_pixel(w->b, x, y) == ZT_OK, "twin start_pixel", 0, 0);
    m->last = st;
    m->started = 1;
    m->px = x;
    m->py = y;
    m->index = 0;
    m->cursor[0] = m->cursor[1] = 0;
    /* PBRT3 carries the dimension counters into the next pixel, as
     * pbrt-v3; PIXEL resets them (zerotwo.h, zt_start_pixel). */
    if (m->mode == ZT_MODE_PIXEL)
        m->dim[0] = m->dim[1] = 0;
    drop_bulk(m);
}

static void new_sample(model *m)
{
    m->dim[0] = m->dim[1] = 0;
    m->cursor[0] = m->cursor[1] = 0;
}

static void op_next(world *w)
{
    model *m = &w->m;
    int ra = zt_start_next_sample(w->a), want;
    if (!m->started) {
        ENSURE(ra == 0, "next before start_pixel is 0", ra, 0);
        m->last = ZT_ERR_BAD_STATE;
        return;
    }
    moved(w);
    new_sample(m);
    if (m->index < INT64_MAX) /* past spp too (zt_sample_number) */
        ++m->index;
    want = m->index < m->spp;
    ENSURE(ra == want, "next: 1 while samples remain", ra, want);
    ENSURE(zt_start_next_sample(w->b) == want, "twin next", 0, 0);
    m->last = ZT_OK;
}

static void op_set(world *w, reader *r)
{
    model *m = &w->m;
    int64_t i = gi64(r);
    unsigned bad = 0;
    int ra;
    zt_status st;
    if (u8(r) & 1u) /* an index inside the pixel */
        i = m->spp ? (int64_t)((uint64_t)i % (uint64_t)m->spp) : 0;
    if (!m->started)
        FIRST(bad, ZT_ERR_BAD_STATE);
    if (i < 0)
        FIRST(bad, ZT_ERR_INVALID_ARGUMENT);
    if (!bad)
        moved(w);
    ra = zt_set_sample_number(w->a, i);
    st = zt_sampler_last_error(w->a);
    check_status(st, bad ? bad : BIT(ZT_OK), "set_sample_number");
    m->last = st;
    if (bad) {
        ENSURE(ra == 0, "failed set_sample_number is 0", ra, 0);
        return;
    }
    ENSURE(ra == (i < m->spp), "set_sample_number: 1 iff index < spp", ra, i);
    ENSURE(zt_set_sample_number(w->b, i) == ra, "twin set", 0, 0);
    new_sample(m);
    m->index = i;
}

static int in_sample(const model *m)
{
    return m->started && m->index < m->spp;
}

/* Is there a fresh sampler that must give the same value?  PIXEL only. */
static zt_sampler *fresh_at(const model *m)
{
    zt_options o;
    zt_sampler *f = NULL;
    zt_options_init(&o);
    o.mode = ZT_MODE_PIXEL;
    o.scramble = m->scramble;
    o.flags = m->flags;
    o.samples_per_pixel = m->spp;
    o.seed = m->seed;
    ENSURE(zt_sampler_create(&o, &f) == ZT_OK, "fresh create", 0, 0);
    ENSURE(zt_start_pixel(f, m->px, m->py) == ZT_OK, "fresh start", 0, 0);
    ENSURE(zt_set_sample_number(f, m->index) == 1, "fresh set", m->index, m->spp);
    return f;
}

/* One get on both handles; on success its value into *got (float or
 * zt_float2, may be NULL) and 1. */
static int op_get(world *w, int verify, int kind, void *got)
{
    model *m = &w->m;
    int exact = m->mode == ZT_MODE_PIXEL;
    int k = kind - 1;
    int32_t d = m->dim[k];
    zt_status st;
    if (kind == 1) {
        float fa = zt_get_1d(w->a), fb;
        st = zt_sampler_last_error(w->a);
        check_status(st, in_sample(m) ? BIT(ZT_OK) : BIT(ZT_ERR_BAD_STATE), "get_1d");
        m->last = st;
        if (st != ZT_OK) {
            ENSURE(fa == 0.0f && !signbit(fa), "failed get_1d is 0", 0, 0);
            return 0;
        }
        if (got)
            memcpy(got, &fa, sizeof fa);
        check_float(fa, exact);
        fb = zt_get_1d(w->b);
        ENSURE(memcmp(&fa, &fb, sizeof fa) == 0, "twin get_1d: same bits", m->index, d);
        if (m->bulk_kind == 1 && m->bulk_dim == d)
            ENSURE(memcmp(&fa, (float *)m->bulk + m->index, sizeof fa) == 0,
                   "get_1d equals pixel_1d", m->index, d);
        if (verify && exact && d <= 64) {
            zt_sampler *f = fresh_at(m);
            float ff = 0.0f;
            int32_t j;
            for (j = 0; j <= d; ++j)
                ff = zt_get_1d(f);
            ENSURE(memcmp(&fa, &ff, sizeof fa) == 0, "PIXEL get_1d by random access", m->index, d);
            zt_sampler_destroy(f);
            w->work += (uint64_t)d;
        }
    } else {
        zt_float2 pa = zt_get_2d(w->a), pb;
        st = zt_sampler_last_error(w->a);
        check_status(st, in_sample(m) ? BIT(ZT_OK) : BIT(ZT_ERR_BAD_STATE), "get_2d");
        m->last = st;
        if (st != ZT_OK) {
            ENSURE(pa.x == 0.0f && pa.y == 0.0f && !signbit(pa.x) && !signbit(pa.y),
                   "failed get_2d is 0", 0, 0);
            return 0;
        }
        if (got)
            memcpy(got, &pa, sizeof pa);
        check_float(pa.x, exact);
        check_float(pa.y, exact);
        pb = zt_get_2d(w->b);
        ENSURE(memcmp(&pa, &pb, sizeof pa) == 0, "twin get_2d: same bits", m->index, d);
        if (m->bulk_kind == 2 && m->bulk_dim == d)
            ENSURE(memcmp(&pa, (zt_float2 *)m->bulk + m->index, sizeof pa) == 0,
                   "get_2d equals pixel_2d", m->index, d);
        if (verify && exact && d <= 64) {
            zt_sampler *f = fresh_at(m);
            zt_float2 ff = {0.0f, 0.0f};
            int32_t j;
            for (j = 0; j <= d; ++j)
                ff = zt_get_2d(f);
            ENSURE(memcmp(&pa, &ff, sizeof pa) == 0, "PIXEL get_2d by random access", m->index, d);
            zt_sampler_destroy(f);
            w->work += (uint64_t)d;
        }
    }
    if (m->dim[k] < INT32_MAX)
        ++m->dim[k];
    return 1;
}

static void op_get_array(world *w, reader *r, int kind)
{
    model *m = &w->m;
    int k = kind - 1;
    uint8_t how = u8(r);
    int32_t n;
    unsigned bad = 0;
    const void *pa, *pb;
    size_t elem = kind == 1 ? sizeof(float) : sizeof(zt_float2), i;
    zt_status st;
    if ((how & 3u) != 0 && m->cursor[k] < m->n_arr[k])
        n = m->arr[k][m->cursor[k]]; /* the right count */
    else
        n = gi32(r); /* any count */
    if (!m->started)
        FIRST(bad, ZT_ERR_BAD_STATE);
    if (m->cursor[k] >= m->n_arr[k] || m->arr[k][m->cursor[k]] != n)
        FIRST(bad, ZT_ERR_ARRAY_MISMATCH);
    if (m->index >= m->spp)
        FIRST(bad, ZT_ERR_BAD_STATE);
    pa = kind == 1 ? (const void *)zt_get_1d_array(w->a, n) : (const void *)zt_get_2d_array(w->a, n);
    st = zt_sampler_last_error(w->a);
    check_status(st, bad ? bad : BIT(ZT_OK), "get_array");
    m->last = st;
    ENSURE((pa != NULL) == (st == ZT_OK), "array NULL exactly on failure", st, n);
    if (st != ZT_OK)
        return;
    pb = kind == 1 ? (const void *)zt_get_1d_array(w->b, n) : (const void *)zt_get_2d_array(w->b, n);
    ENSURE(pb != NULL, "twin array", 0, 0);
    ++m->cursor[k];
    if (n == 0)
        return; /* not to be dereferenced */
    w->work += (uint64_t)n;
    ENSURE(memcmp(pa, pb, (size_t)n * elem) == 0, "twin array: same bits", m->index, n);
    for (i = 0; i < (size_t)n * (kind == 1 ? 1u : 2u); ++i)
        check_float(((const float *)pa)[i], m->mode == ZT_MODE_PIXEL);
    if (m->mode == ZT_MODE_PIXEL && n <= 256) {
        /* SPEC: the n-point array of each sample is itself stratified. */
        if (kind == 1)
            check_blocks((const float *)pa, NULL, 1, log2u((uint64_t)n), 1, "1D array");
        else
            check_blocks(&((const zt_float2 *)pa)->x, &((const zt_float2 *)pa)->y, 2,
                         log2u((uint64_t)n), 1, "2D array");
        w->work += (uint64_t)n * 64u;
    }
    hold(w, pa, (size_t)n * elem);
}

static void op_bulk(world *w, reader *r, int kind)
{
    model *m = &w->m;
    int32_t d = (u8(r) & 1u) ? gi32(r) : (int32_t)(u8(r) % 8u);
    int give = m->spp <= MAX_BULK && (u8(r) & 7u) != 0;
    size_t elem = kind == 1 ? sizeof(float) : sizeof(zt_float2), i;
    void *out = give ? calloc((size_t)m->spp, elem) : NULL;
    void *outb = give ? calloc((size_t)m->spp, elem) : NULL;
    unsigned bad = 0;
    zt_status st;
    if (give && (!out || !outb)) {
        free(out);
        free(outb);
        return;
    }
    if (!out || d < 0)
        FIRST(bad, ZT_ERR_INVALID_ARGUMENT);
    if (!m->started)
        FIRST(bad, ZT_ERR_BAD_STATE);
    if (m->mode == ZT_MODE_PBRT3 && d >= m->dims)
        FIRST(bad, ZT_ERR_INVALID_ARGUMENT);
    st = kind == 1 ? zt_pixel_1d(w->a, d, (float *)out) : zt_pixel_2d(w->a, d, (zt_float2 *)out);
    check_status(st, bad ? bad : BIT(ZT_OK), "pixel_*");
    m->last = st;
    if (st == ZT_OK) {
        zt_status sb = kind == 1 ? zt_pixel_1d(w->b, d, (float *)outb)
                                 : zt_pixel_2d(w->b, d, (zt_float2 *)outb);
        ENSURE(sb == ZT_OK, "twin pixel_*", sb, 0);
        ENSURE(memcmp(out, outb, (size_t)m->spp * elem) == 0, "twin pixel_*: same bits", d, 0);
        w->work += (uint64_t)m->spp;
        for (i = 0; i < (size_t)m->spp * (kind == 1 ? 1u : 2u); ++i)
            check_float(((const float *)out)[i], m->mode == ZT_MODE_PIXEL);
        if (m->mode == ZT_MODE_PIXEL && m->spp <= 256) {
            /* SPEC: every aligned power-of-two block of a pixel's samples
             * is stratified / a net, on the floats. */
            unsigned mm = log2u((uint64_t)m->spp);
            if (kind == 1)
                check_blocks((const float *)out, NULL, 1, mm, 0, "pixel_1d");
            else
                check_blocks(&((const zt_float2 *)out)->x, &((const zt_float2 *)out)->y, 2, mm,
                             0, "pixel_2d");
            w->work += (uint64_t)m->spp * (mm + 1u) * (mm + 1u);
        }
        drop_bulk(m);
        m->bulk = out;
        m->bulk_kind = kind;
        m->bulk_dim = d;
        out = NULL;
    }
    free(out);
    free(outb);
}

/* Two handles given the same calls must give the same bits and statuses:
 * a few gets, the next array of each kind (cursors as the model has
 * them), a move to the next sample, and gets again. */
static void twin_walk(const model *m, zt_sampler *x, zt_sampler *y, int steps)
{
    int j, k;
    for (j = 0; j < 2 * steps + 1; ++j) {
        float fx = zt_get_1d(x), fy = zt_get_1d(y);
        zt_float2 px = zt_get_2d(x), py = zt_get_2d(y);
        ENSURE(memcmp(&fx, &fy, sizeof fx) == 0 && memcmp(&px, &py, sizeof px) == 0,
               "clones of twins: same bits", j, m->index);
        ENSURE(zt_sampler_last_error(x) == zt_sampler_last_error(y),
               "clones of twins: same status", zt_sampler_last_error(x), zt_sampler_last_error(y));
        if (zt_sampler_last_error(x) == ZT_OK) {
            check_float(fx, m->mode == ZT_MODE_PIXEL);
            check_float(px.x, m->mode == ZT_MODE_PIXEL);
            check_float(px.y, m->mode == ZT_MODE_PIXEL);
        }
        if (j == steps) {
            for (k = 0; k < 2; ++k) {
                int32_t n = m->cursor[k] < m->n_arr[k] ? m->arr[k][m->cursor[k]] : 1;
                const void *ax = k ? (const void *)zt_get_2d_array(x, n)
                                   : (const void *)zt_get_1d_array(x, n);
                const void *ay = k ? (const void *)zt_get_2d_array(y, n)
                                   : (const void *)zt_get_1d_array(y, n);
                size_t bytes = (size_t)n * (k ? sizeof(zt_float2) : sizeof(float));
                ENSURE((ax == NULL) == (ay == NULL), "clones of twins: same array answer", k, n);
                ENSURE(zt_sampler_last_error(x) == zt_sampler_last_error(y),
                       "clones of twins: same array status", k, n);
                if (ax && ay && n > 0 && n <= MAX_ARRAY_N)
                    ENSURE(memcmp(ax, ay, bytes) == 0, "clones of twins: same array", k, n);
            }
            ENSURE(zt_start_next_sample(x) == zt_start_next_sample(y), "clones of twins: next", 0,
                   0);
        }
    }
}

/* zt_sampler_clone in whatever state the program has reached (before any
 * pixel, mid-pixel, mid-sample, past the end, after failed calls on a but
 * not on b): the clones of the twins are twins too, start with ZT_OK, and
 * keep the sample index; PBRT3 takes the seed as an int32_t (so the twin
 * is cloned with other high bits); PIXEL clones equal a fresh sampler of
 * that seed (op_get's random-access check).  Then either the clones go on
 * as the pair, the originals destroyed first, or they are compared for a
 * short walk and dropped while the originals go on. */
static void op_clone(world *w, reader *r)
{
    model *m = &w->m;
    uint64_t seed = (uint64_t)gi64(r);
    uint8_t how = u8(r), hi = u8(r);
    uint64_t seed_b = seed;
    zt_sampler *ca = NULL, *cb = NULL, *keep = (zt_sampler *)(void *)&ca;
    zt_status st;
    if (how & 1u) { /* out NULL */
        st = zt_sampler_clone(w->a, seed, NULL);
        check_status(st, BIT(ZT_ERR_INVALID_ARGUMENT), "clone(out NULL)");
        return; /* const: last_error unchanged */
    }
    if (how & 2u) {
        zt_sampler *out = keep;
        st = zt_sampler_clone(NULL, seed, &out);
        check_status(st, BIT(ZT_ERR_INVALID_ARGUMENT), "clone(NULL)");
        ENSURE(out == keep, "failed clone leaves *out", 0, 0);
        return;
    }
    if (m->mode == ZT_MODE_PBRT3)
        seed_b ^= (uint64_t)hi << 32; /* only the low 32 bits count */
    st = zt_sampler_clone(w->a, seed, &ca);
    check_status(st, BIT(ZT_OK), "clone");
    ENSURE(zt_sampler_clone(w->b, seed_b, &cb) == ZT_OK, "twin clone", 0, 0);
    ENSURE(zt_sampler_last_error(ca) == ZT_OK && zt_sampler_last_error(cb) == ZT_OK,
           "a clone starts with ZT_OK", zt_sampler_last_error(ca), zt_sampler_last_error(cb));
    ENSURE(zt_samples_per_pixel(ca) == m->spp, "clone keeps spp", zt_samples_per_pixel(ca), m->spp);
    ENSURE(zt_sample_number(ca) == (m->started ? m->index : -1), "clone keeps the sample index",
           zt_sample_number(ca), m->index);
    if (how & 4u) {
        /* The clones agree for a while; the originals go on, untouched. */
        twin_walk(m, ca, cb, 1 + (how >> 5));
        w->work += 64u;
        zt_sampler_destroy(ca);
        zt_sampler_destroy(cb);
        return;
    }
    release_held(w);
    zt_sampler_destroy(w->a); /* the clones share nothing with them */
    zt_sampler_destroy(w->b);
    w->a = ca;
    w->b = cb;
    if (m->mode == ZT_MODE_PIXEL) {
        m->seed = seed;
        drop_bulk(m); /* the original's values; the clone's seed differs */
    }
    m->last = ZT_OK;
    if (how & 8u) { /* check the clone at once, by random access too */
        op_get(w, 1, 1, NULL);
        op_get(w, 1, 2, NULL);
    }
}

static void op_null(reader *r)
{
    float f[4];
    zt_float2 q[4], p;
    int32_t n = gi32(r);
    switch (u8(r) % 12u) {
    case 0: check_status(zt_request_1d_array(NULL, n), BIT(ZT_ERR_INVALID_ARGUMENT), "NULL req"); break;
    case 1: check_status(zt_request_2d_array(NULL, n), BIT(ZT_ERR_INVALID_ARGUMENT), "NULL req"); break;
    case 2: check_status(zt_start_pixel(NULL, n, n), BIT(ZT_ERR_INVALID_ARGUMENT), "NULL start"); break;
    case 3: ENSURE(zt_start_next_sample(NULL) == 0, "NULL next", 0, 0); break;
    case 4: ENSURE(zt_set_sample_number(NULL, n) == 0, "NULL set", 0, 0); break;
    case 5: ENSURE(zt_get_1d(NULL) == 0.0f, "NULL get", 0, 0); break;
    case 6:
        p = zt_get_2d(NULL);
        ENSURE(p.x == 0.0f && p.y == 0.0f, "NULL get_2d", 0, 0);
        break;
    case 7: ENSURE(zt_get_1d_array(NULL, n) == NULL, "NULL array", 0, 0); break;
    case 8: ENSURE(zt_get_2d_array(NULL, n) == NULL, "NULL array", 0, 0); break;
    case 9: check_status(zt_pixel_1d(NULL, n, f), BIT(ZT_ERR_INVALID_ARGUMENT), "NULL pixel_1d"); break;
    case 10: check_status(zt_pixel_2d(NULL, n, q), BIT(ZT_ERR_INVALID_ARGUMENT), "NULL pixel_2d"); break;
    default:
        check_status(zt_sampler_last_error(NULL), BIT(ZT_ERR_INVALID_ARGUMENT), "NULL last_error");
        ENSURE(zt_samples_per_pixel(NULL) == -1, "NULL spp", 0, 0);
        zt_sampler_destroy(NULL);
        zt_options_init(NULL);
        break;
    }
}

static float pbrt_float(uint32_t v)
{
    float f = (float)v * 0x1p-32f;
    return f < 0x1.fffffep-1f ? f : 0x1.fffffep-1f;
}

static void op_stateless(world *w, reader *r)
{
    uint8_t how = u8(r);
    uint32_t n = (uint32_t)u8(r) | (uint32_t)(u8(r) & 0x0fu) << 8; /* < 4096 */
    uint32_t sx = (uint32_t)gi32(r), sy = (uint32_t)gi32(r), i;
    uint64_t seed = (uint64_t)gi64(r);
    int null_out = (how & 0x10u) != 0;
    unsigned want = null_out && n ? BIT(ZT_ERR_INVALID_ARGUMENT) : BIT(ZT_OK);
    float *f = (float *)calloc(2 * (size_t)n + 1u, sizeof(float));
    uint32_t *u = (uint32_t *)calloc(2 * (size_t)n + 1u, sizeof(uint32_t));
    if (!f || !u) {
        free(f);
        free(u);
        return;
    }
    w->work += n;
    switch (how % 3u) {
    case 0:
        check_status(zt_van_der_corput(n, sx, null_out ? NULL : f), want, "van_der_corput");
        check_status(zt_van_der_corput_u32(n, sx, null_out ? NULL : u), want, "vdc_u32");
        if (null_out)
            break;
        for (i = 0; i < n; ++i) {
            check_float(f[i], 0);
            ENSURE(float_eq(f[i], pbrt_float(u[i])), "vdc float = pbrt conversion of u32", i, u[i]);
        }
        break;
    case 1:
        check_status(zt_sobol02(n, sx, sy, null_out ? NULL : (zt_float2 *)(void *)f), want, "sobol02");
        check_status(zt_sobol02_u32(n, sx, sy, null_out ? NULL : u), want, "sobol02_u32");
        if (null_out)
            break;
        for (i = 0; i < 2 * n; ++i) {
            check_float(f[i], 0);
            ENSURE(float_eq(f[i], pbrt_float(u[i])), "sobol float = pbrt conversion of u32", i, u[i]);
        }
        break;
    default:
        check_status(zt_sobol02_owen(n, seed, null_out ? NULL : (zt_float2 *)(void *)f), want,
                     "sobol02_owen");
        if (null_out)
            break;
        for (i = 0; i < 2 * n; ++i)
            check_float(f[i], 1);
        if (n) {
            unsigned mm = log2u(n); /* the largest power-of-two prefix */
            if (mm <= 8u) {
                check_blocks(f, f + 1, 2, mm, 0, "sobol02_owen");
                w->work += (uint64_t)n * 64u;
            }
        }
        break;
    }
    free(f);
    free(u);
}

static void op_query(world *w, reader *r)
{
    int32_t n = gi32(r);
    int32_t rc = zt_round_count(w->a, n), want;
    zt_status any = to_i32(u32(r));
    const char *s = zt_status_string(any);
    ENSURE(s != NULL && s[0] != '\0', "status_string never NULL", any, 0);
    if (n == 0)
        want = 0;
    else if (n < 0 || n > (1 << 30))
        want = -1;
    else
        for (want = 1; want < n; want <<= 1)
            ;
    ENSURE(rc == want, "round_count", rc, want);
    ENSURE(zt_samples_per_pixel(w->a) == w->m.spp, "samples_per_pixel", zt_samples_per_pixel(w->a),
           w->m.spp);
    ENSURE(zt_sample_number(w->a) == (w->m.started ? w->m.index : -1), "sample_number",
           zt_sample_number(w->a), w->m.index);
}

/* ------------------------------------------------- the 1.1 sampling calls */

/* zt_sample_1d/2d's status for one query (zt_sample_1d(3), in order):
 * PBRT3 mode, a negative index or dimension, index >= spp.  The handle
 * and out come before. */
static zt_status query_verdict(const model *m, int64_t index, int32_t dim)
{
    if (m->mode == ZT_MODE_PBRT3)
        return ZT_ERR_UNSUPPORTED;
    if (index < 0 || dim < 0)
        return ZT_ERR_INVALID_ARGUMENT;
    if (index >= m->spp)
        return ZT_ERR_TOO_LARGE;
    return ZT_OK;
}

/* A query: the next value the sequential calls will give (then it must
 * equal it), or any (pixel, index, dim), biased to valid ones. */
typedef struct query {
    int32_t x, y, dim;
    int64_t index;
} query;

static query read_query(const model *m, reader *r)
{
    query q;
    uint8_t sel = u8(r);
    q.x = (sel & 1u) ? gi32(r) : (int32_t)(u8(r) % 8u) - 4;
    q.y = (sel & 2u) ? gi32(r) : (int32_t)(u8(r) % 8u) - 4;
    q.index = (sel & 4u) ? gi64(r) : (int64_t)(u32(r) % (uint64_t)(m->spp > 0 ? m->spp : 1));
    q.dim = (sel & 8u) ? gi32(r) : (int32_t)(u8(r) % 40u);
    return q;
}

/* The value of q by the sequential calls of a fresh sampler (PIXEL). */
static void sequential_value(const model *m, const query *q, int kind, void *out)
{
    zt_options o;
    zt_sampler *f = NULL;
    int32_t j;
    zt_options_init(&o);
    o.scramble = m->scramble;
    o.flags = m->flags;
    o.samples_per_pixel = m->spp;
    o.seed = m->seed;
    ENSURE(zt_sampler_create(&o, &f) == ZT_OK, "fresh create", 0, 0);
    ENSURE(zt_start_pixel(f, q->x, q->y) == ZT_OK, "fresh start", 0, 0);
    ENSURE(zt_set_sample_number(f, q->index) == 1, "fresh set", q->index, m->spp);
    for (j = 0; j <= q->dim; ++j) {
        if (kind == 1) {
            float v = zt_get_1d(f);
            memcpy(out, &v, sizeof v);
        } else {
            zt_float2 v = zt_get_2d(f);
            memcpy(out, &v, sizeof v);
        }
    }
    zt_sampler_destroy(f);
}

/* zt_sample_1d / _2d: the documented status; const (last_error as it
 * was: the main loop checks); the twin agrees; PIXEL: the value is the
 * sequential one (the very next get of a, or, 1 in 4, a fresh sampler's),
 * and the _many form of the same single query gives the same bits. */
static void op_sample(world *w, reader *r)
{
    model *m = &w->m;
    uint8_t how = u8(r);
    int kind = (how & 1u) ? 2 : 1, next = (how & 2u) != 0 && w->a && in_sample(m);
    int null_out = (how & 0x1cu) == 0x1cu; /* 1 in 8 */
    zt_float2 va = {-1.0f, -1.0f}, vb = {-2.0f, -2.0f}, vs = {-3.0f, -3.0f};
    query q = read_query(m, r);
    zt_status want, st, sb;
    if (next) {
        q.x = m->px;
        q.y = m->py;
        q.index = m->index;
        q.dim = m->dim[kind - 1];
    }
    want = !w->a || null_out ? ZT_ERR_INVALID_ARGUMENT : query_verdict(m, q.index, q.dim);
    st = kind == 1 ? zt_sample_1d(w->a, q.x, q.y, q.index, q.dim, null_out ? NULL : &va.x)
                   : zt_sample_2d(w->a, q.x, q.y, q.index, q.dim, null_out ? NULL : &va);
    check_status(st, BIT(want), "sample_1d/2d");
    if (st != ZT_OK) {
        ENSURE(va.x == -1.0f && va.y == -1.0f, "failed sample_*: nothing written", st, 0);
        return;
    }
    sb = kind == 1 ? zt_sample_1d(w->b, q.x, q.y, q.index, q.dim, &vb.x)
                   : zt_sample_2d(w->b, q.x, q.y, q.index, q.dim, &vb);
    ENSURE(sb == ZT_OK && memcmp(&va, &vb, kind * sizeof(float)) == 0, "twin sample_*", q.index,
           q.dim);
    check_float(va.x, 1);
    if (kind == 2)
        check_float(va.y, 1);
    ENSURE(va.y == -1.0f || kind == 2, "sample_1d writes one float", 0, 0);
    {
        zt_float2 vm = {-4.0f, -4.0f};
        st = kind == 1 ? zt_sample_1d_many(w->a, 1, &q.x, &q.y, &q.index, &q.dim, &vm.x)
                       : zt_sample_2d_many(w->a, 1, &q.x, &q.y, &q.index, &q.dim, &vm);
        ENSURE(st == ZT_OK && memcmp(&va, &vm, kind * sizeof(float)) == 0,
               "sample_*_many of one query = sample_*", q.index, q.dim);
    }
    if (next) {
        /* the sequential get of a (and b) right after: the same bits */
        ENSURE(op_get(w, 0, kind, &vs) && memcmp(&va, &vs, kind * sizeof(float)) == 0,
               "sample_* = the next sequential get", q.index, q.dim);
    } else if (q.dim <= 64 && (how & 0x60u) == 0) { /* 1 in 4: a sampler is made */
        sequential_value(m, &q, kind, &vs);
        ENSURE(memcmp(&va, &vs, kind * sizeof(float)) == 0, "sample_* = the sequential value",
               q.index, q.dim);
        w->work += (uint64_t)q.dim + 8u;
    }
}

/* zt_sample_1d_many / _2d_many over up to 40 queries (the 8-lane paths and
 * their tails), some invalid: the status of the first failing query (the
 * handle, then NULL arrays, then PBRT3 mode (for n == 0 too) first; n == 0
 * is otherwise ZT_OK), nothing written on
 * failure, and each value the single query's. */
static void op_sample_many(world *w, reader *r)
{
    model *m = &w->m;
    uint8_t how = u8(r);
    int kind = (how & 1u) ? 2 : 1;
    size_t n = u8(r) % 41u, i, elem = kind == 1 ? sizeof(float) : sizeof(zt_float2);
    int null_which = (how >> 1) & 7u; /* 1..5: that pointer NULL */
    int32_t *x = (int32_t *)calloc(n + 1, sizeof *x), *y = (int32_t *)calloc(n + 1, sizeof *y);
    int32_t *dim = (int32_t *)calloc(n + 1, sizeof *dim);
    int64_t *index = (int64_t *)calloc(n + 1, sizeof *index);
    unsigned char *out = (unsigned char *)malloc((n + 1) * elem), *outb;
    zt_status want = ZT_OK, st;
    outb = (unsigned char *)malloc((n + 1) * elem);
    if (!x || !y || !dim || !index || !out || !outb)
        goto done;
    for (i = 0; i < n; ++i) {
        query q = read_query(m, r);
        x[i] = q.x;
        y[i] = q.y;
        index[i] = q.index;
        dim[i] = q.dim;
    }
    if (!w->a)
        want = ZT_ERR_INVALID_ARGUMENT;
    else if (n > 0 && null_which >= 1 && null_which <= 5)
        want = ZT_ERR_INVALID_ARGUMENT;
    else if (m->mode == ZT_MODE_PBRT3)
        want = ZT_ERR_UNSUPPORTED; /* for n == 0 too */
    else if (n == 0)
        want = ZT_OK;
    else
        for (i = 0; i < n && want == ZT_OK; ++i)
            want = query_verdict(m, index[i], dim[i]);
    memset(out, 0xa5, (n + 1) * elem);
    {
        const int32_t *px = null_which == 1 ? NULL : x, *py = null_which == 2 ? NULL : y;
        const int64_t *pi = null_which == 3 ? NULL : index;
        const int32_t *pd = null_which == 4 ? NULL : dim;
        void *po = null_which == 5 ? NULL : out;
        st = kind == 1 ? zt_sample_1d_many(w->a, n, px, py, pi, pd, (float *)po)
                       : zt_sample_2d_many(w->a, n, px, py, pi, pd, (zt_float2 *)po);
    }
    check_status(st, BIT(want), "sample_*_many");
    for (i = (st == ZT_OK ? n : 0) * elem; i < (n + 1) * elem; ++i)
        ENSURE(out[i] == 0xa5, "sample_*_many writes out[0 .. n-1] only, nothing on failure", i,
               st);
    if (st != ZT_OK || n == 0)
        goto done;
    st = kind == 1 ? zt_sample_1d_many(w->b, n, x, y, index, dim, (float *)outb)
                   : zt_sample_2d_many(w->b, n, x, y, index, dim, (zt_float2 *)outb);
    ENSURE(st == ZT_OK && memcmp(out, outb, n * elem) == 0, "twin sample_*_many", n, 0);
    for (i = 0; i < n; ++i) {
        zt_float2 v = {-1.0f, -1.0f};
        st = kind == 1 ? zt_sample_1d(w->a, x[i], y[i], index[i], dim[i], &v.x)
                       : zt_sample_2d(w->a, x[i], y[i], index[i], dim[i], &v);
        ENSURE(st == ZT_OK && memcmp(&v, out + i * elem, elem) == 0,
               "sample_*_many[i] = sample_* of query i", i, dim[i]);
        check_float(v.x, 1);
        if (kind == 2)
            check_float(v.y, 1);
    }
    w->work += 4u * n;
done:
    free(x);
    free(y);
    free(dim);
    free(index);
    free(out);
    free(outb);
}

/* ------------------------------------------- stateless calls at huge n */

#ifdef ZT_FUZZ_BIGBUF
/* Calls that run to n = 2^32 - 1 (2-30 s each) are allowed this many
 * times per process: ZT_FUZZ_FULL_N (default 0; fuzz.mk's fuzz-ci gives
 * 1, so each CI run takes one of them to the end).  The others stop the
 * writer after a few windows. */
static long full_runs_left = -1;
static int huge_off;

typedef struct huge_check {
    const void *ref; /* the first ref_n elements, from a small call */
    size_t ref_bytes, elem;
    int floats;
    int bad;         /* 1 a prefix differs, 2 a float not in [0,1) or unwritten */
    long sentinels;  /* u32: words equal to the sentinel (legitimately <= 2) */
} huge_check;

static void huge_retire(bigbuf *b, unsigned char *lo, unsigned char *end, long k)
{
    huge_check *h = (huge_check *)b->user;
    size_t off = (size_t)(lo - b->out), len = (size_t)(end - lo), i;
    const uint32_t *w = (const uint32_t *)(void *)lo;
    (void)k;
    if (off < h->ref_bytes &&
        memcmp(lo, (const unsigned char *)h->ref + off,
               len < h->ref_bytes - off ? len : h->ref_bytes - off) != 0)
        h->bad = 1;
    if (h->floats) {
        if (bigbuf_any_not_unit_float(w, len / 4u))
            h->bad = 2;
    } else if (bigbuf_any_sentinel(w, len / 4u)) {
        for (i = 0; i < len / 4u; ++i)
            h->sentinels += w[i] == BIGBUF_SENTINEL;
    }
}

/* One of the five stateless calls at n = 2^32 - 1 - (0 .. 15) into a
 * guarded reservation (bigbuf.h): it starts at out[0], writes in order,
 * nothing below out, and its first elements are those of the same call
 * with a small n; the writer is stopped after three 4 KiB windows.  With
 * a full run left: 2 MiB windows to the end, which must come with ZT_OK,
 * nothing at or past out[n], every element written and every float in
 * [0, 1). */
static void op_stateless_huge(world *w, reader *r)
{
    static bigbuf b;
    uint8_t how = u8(r);
    uint32_t n = 0xffffffffu - (u8(r) & 0x0fu);
    uint32_t sx = (uint32_t)gi32(r), sy = (uint32_t)gi32(r);
    uint64_t seed = (uint64_t)gi64(r);
    unsigned fn = how % 5u;
    size_t elem = fn == 0 || fn == 2 ? 4u : 8u, win;
    huge_check h;
    volatile zt_status st = -1;
    int full;
    uint32_t ref_n;
    void *ref;
    if (full_runs_left < 0) {
        const char *e = getenv("ZT_FUZZ_FULL_N"), *off = getenv("ZT_FUZZ_HUGE");
        full_runs_left = e ? atol(e) : 0;
        /* ZT_FUZZ_HUGE=0: none (valgrind reports the guarded writes) */
        huge_off = off && strcmp(off, "0") == 0;
    }
    if (huge_off)
        return;
    full = full_runs_left > 0;
    win = full ? (size_t)2 << 20 : (size_t)4096;
    if (full)
        --full_runs_left;
    /* the elements of windows 0 and 1, compared with a small call */
    ref_n = (uint32_t)(2 * win / elem);
    ref = malloc((size_t)ref_n * elem);
    if (!ref)
        return;
    switch (fn) {
    case 0: st = zt_van_der_corput(ref_n, sx, (float *)ref); break;
    case 1: st = zt_sobol02(ref_n, sx, sy, (zt_float2 *)ref); break;
    case 2: st = zt_van_der_corput_u32(ref_n, sx, (uint32_t *)ref); break;
    case 3: st = zt_sobol02_u32(ref_n, sx, sy, (uint32_t *)ref); break;
    default: st = zt_sobol02_owen(ref_n, seed, (zt_float2 *)ref); break;
    }
    ENSURE(st == ZT_OK, "small stateless call", st, ref_n);
    if (!bigbuf_open(&b, (size_t)n * elem, win)) {
        free(ref); /* no address space (valgrind): nothing to check */
        return;
    }
    memset(&h, 0, sizeof h);
    h.ref = ref;
    h.elem = elem;
    h.floats = fn == 0 || fn == 1 || fn == 4;
    /* out is at the end of window 0, so windows 0 and 1 hold fewer than
     * ref_n elements: all compared */
    h.ref_bytes = (size_t)ref_n * elem;
    b.retire = huge_retire;
    b.user = &h;
    b.stop_at = full ? -1 : 3;
    st = -1;
    if (sigsetjmp(b.jmp, 1) == 0) {
        switch (fn) {
        case 0: st = zt_van_der_corput(n, sx, (float *)(void *)b.out); break;
        case 1: st = zt_sobol02(n, sx, sy, (zt_float2 *)(void *)b.out); break;
        case 2: st = zt_van_der_corput_u32(n, sx, (uint32_t *)(void *)b.out); break;
        case 3: st = zt_sobol02_u32(n, sx, sy, (uint32_t *)(void *)b.out); break;
        default: st = zt_sobol02_owen(n, seed, (zt_float2 *)(void *)b.out); break;
        }
    }
    if (b.fault == BIGBUF_STOPPED && b.cur >= 1) /* window 1 is whole; 2 is not */
        huge_retire(&b, b.origin + b.win, b.origin + 2 * b.win, 1);
    if (b.fault == BIGBUF_NONE)
        bigbuf_finish(&b);
    if (full || b.fault != BIGBUF_STOPPED)
        fprintf(stderr, "stateless call %u at n = %#x to the end: fault %d, status %d, %ld windows\n",
                fn, (unsigned)n, (int)b.fault, (int)st, b.windows);
    ENSURE(b.fault != BIGBUF_PAST_END, "huge n: no write at out[n] or past it", fn, b.fault_off);
    ENSURE(b.fault != BIGBUF_BEHIND && b.fault != BIGBUF_SKIPPED, "huge n: writes in order", fn,
           b.fault_off);
    ENSURE(b.fault != BIGBUF_NO_MAP, "huge n: window mapped", fn, 0);
    ENSURE(full ? b.fault == BIGBUF_NONE && st == ZT_OK && b.cur == b.last
                : b.fault == BIGBUF_STOPPED,
           "huge n: the call ran (to the end when full)", b.fault, st);
    ENSURE(!b.before_out, "huge n: nothing written before out[0]", fn, 0);
    ENSURE(h.bad != 1, "huge n: the first elements equal the small call's", fn, n);
    ENSURE(h.bad != 2, "huge n: every float in [0, 1) and written", fn, n);
    ENSURE(h.sentinels <= 2, "huge n: every u32 word written", fn, h.sentinels);
    bigbuf_close(&b);
    free(ref);
    w->work += 4096u;
}
#endif

/* Op 19: the 1.1 calls and the huge stateless calls. */
static void op_more(world *w, reader *r, const char **name)
{
    switch (u8(r) % 4u) {
    case 0: case 1: op_sample(w, r); *name = "sample_1d/2d"; break;
    case 2: op_sample_many(w, r); *name = "sample_*_many"; break;
    default:
#ifdef ZT_FUZZ_BIGBUF
        if (!w->huge_done) { /* one per input: each maps 16-32 GiB of address space */
            w->huge_done = 1;
            op_stateless_huge(w, r);
        }
#endif
        *name = "stateless huge n";
        break;
    }
}

/* A whole pixel the way a renderer walks it: every sample, a few gets and
 * every array with its right size. */
static void op_walk(world *w, reader *r)
{
    model *m = &w->m;
    uint8_t g1 = u8(r) % 6u, g2 = u8(r) % 6u;
    int64_t s;
    int32_t j;
    if (!m->started || m->spp > 64)
        return;
    if (w->work + (uint64_t)m->spp * (g1 + g2 + 8u) > BUDGET)
        return;
    for (s = 0; s < m->spp + 1; ++s) {
        for (j = 0; j < g1; ++j)
            op_get(w, 0, 1, NULL);
        for (j = 0; j < g2; ++j)
            op_get(w, 0, 2, NULL);
        while (m->cursor[0] < m->n_arr[0] && m->arr[0][m->cursor[0]] <= 64 && m->index < m->spp) {
            uint8_t right[1] = {1};
            reader rr = {right, 1};
            op_get_array(w, &rr, 1);
        }
        while (m->cursor[1] < m->n_arr[1] && m->arr[1][m->cursor[1]] <= 64 && m->index < m->spp) {
            uint8_t right[1] = {1};
            reader rr = {right, 1};
            op_get_array(w, &rr, 2);
        }
        op_next(w);
        check_last(w, "walk");
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    reader r;
    world w;
    int ops = 0;
    /* ZT_FUZZ_TRACE=1: print each call of the program (for reproducers) */
    int trace = getenv("ZT_FUZZ_TRACE") != NULL;
    memset(&w, 0, sizeof w);
    r.p = data;
    r.n = size;
    op_create(&w, &r);
    if (trace)
        fprintf(stderr, "create: %s mode %d scramble %d spp %lld seed %llx flags %u\n",
                w.a ? "ok" : "failed", (int)w.m.mode, (int)w.m.scramble, (long long)w.m.spp,
                (unsigned long long)w.m.seed, w.m.flags);
    while (r.n > 0 && ops++ < 512 && w.work < BUDGET) {
        uint8_t op = u8(&r);
        const char *name = "op";
        if (!w.a && op % 20u < 16u) {
            /* No handle: the same calls on NULL. */
            op_null(&r);
            continue;
        }
        switch (op % 20u) {
        case 0: op_request(&w, &r, 1); name = "request_1d"; break;
        case 1: op_request(&w, &r, 2); name = "request_2d"; break;
        case 2: op_start_pixel(&w, &r); name = "start_pixel"; break;
        case 3: op_next(&w); name = "next"; break;
        case 4: op_set(&w, &r); name = "set_sample_number"; break;
        case 5: case 6: op_get(&w, (u8(&r) & 7u) == 0, 1, NULL); name = "get_1d"; break;
        case 7: case 8: op_get(&w, (u8(&r) & 7u) == 0, 2, NULL); name = "get_2d"; break;
        case 9: op_get_array(&w, &r, 1); name = "get_1d_array"; break;
        case 10: op_get_array(&w, &r, 2); name = "get_2d_array"; break;
        case 11: op_bulk(&w, &r, 1); name = "pixel_1d"; break;
        case 12: op_bulk(&w, &r, 2); name = "pixel_2d"; break;
        case 13: op_clone(&w, &r); name = "clone"; break;
        case 14: op_query(&w, &r); name = "query"; break;
        case 15: op_walk(&w, &r); name = "walk"; break;
        case 16: op_create(&w, &r); name = "destroy+create"; break;
        case 17: op_null(&r); name = "null"; break;
        case 18: op_stateless(&w, &r); name = "stateless"; break;
        default: op_more(&w, &r, &name); break;
        }
        check_last(&w, name);
        if (trace)
            fprintf(stderr, "op %-16s -> last %d  [pixel (%d, %d) index %lld dims %d/%d]\n", name,
                    w.m.last, (int)w.m.px, (int)w.m.py, (long long)w.m.index, (int)w.m.dim[0],
                    (int)w.m.dim[1]);
    }
    drop_pair(&w);
    return 0;
}
