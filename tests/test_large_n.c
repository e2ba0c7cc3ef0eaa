/* test_large_n.c - the stateless sequences at the largest n the header
 * allows ("any uint32_t"), up to n = 2^32 - 1, without 16-32 GiB of memory.
 *
 * What it proves: zt_van_der_corput, zt_van_der_corput_u32, zt_sobol02,
 * zt_sobol02_u32 and zt_sobol02_owen, called with n in 2^32 - 8 ..
 * 2^32 - 1, return ZT_OK and write exactly out[0 .. n-1]: nothing below
 * out, nothing at or past out[n], every element written once, in order,
 * every float in [0, 1), and the values at the start, at the end and at
 * spots in between equal the closed forms (written here from the
 * definitions in zt_sobol02(3), not from lib/).  Before commit 2ae8071 the
 * unrolled loops tested `i + 4 <= n` (graycode.c) and `e + 8 <= n`
 * (kernel.c), which wrap for n >= 2^32 - 4 (2^32 - 8): they wrote 16-64
 * bytes past out[n-1] and started again from out[0], forever.  Against
 * that library this test fails on every float call (a write at out[n]).
 *
 * How: the buffer is a PROT_NONE reservation that ends exactly where a
 * guard region begins, and the guard is never made writable, so a write
 * at out[n] or beyond faults and is reported as a write past the end.
 * Inside the buffer two 2 MiB windows are writable at a time.  When the
 * writer reaches the next window, the SIGSEGV handler checks the older
 * window (see retire()) and moves its pages to the new place with
 * mremap(MREMAP_DONTUNMAP) (no page faults, no zeroing: about 5 us a
 * window), maps PROT_NONE again behind the writer, and fills the new
 * window with all-ones words (a sentinel: no float in [0, 1) has those
 * bits; a u32 word that is all ones must equal its closed form).  A fault
 * in a window already left behind is a write out of order (a wrap back
 * to out[0] is one), a fault beyond the next window a skipped region.
 * A fault on an error ends the call with siglongjmp and is reported.
 * Each call also runs under alarm(): a call that never returns is killed
 * and reported.  Kernels without MREMAP_DONTUNMAP (before Linux 5.7) get
 * mprotect'ed windows instead (slower: fresh pages each time).
 *
 * Time: the library's own work is ~0.5-2 ns per point, 2-8 s per call of
 * 2^32 points; the calls run in two processes.  The normal build runs
 * every case (about 25 s on 2 cores); builds with AddressSanitizer (whose
 * instrumented library is 2-5x slower) run one call of each float
 * function and vdc_u32 at n = 2^32 - 1 (about 20 s).  ZT_LARGE_N=full or
 * ZT_LARGE_N=quick chooses explicitly.  Not run under valgrind (hours).
 * Linux, 64-bit only (a 32-bit process cannot hold such a buffer).
 */
#if defined(__linux__)
#define _GNU_SOURCE /* mremap, MREMAP_*, MAP_NORESERVE */
#endif

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "zerotwo.h"

#if defined(__linux__) && UINTPTR_MAX > 0xffffffffu

#include <errno.h>
#include <setjmp.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#ifndef MREMAP_DONTUNMAP
#define MREMAP_DONTUNMAP 4
#endif

#if defined(__SANITIZE_ADDRESS__)
#define ZT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ZT_ASAN 1
#endif
#endif

#ifdef ZT_ASAN
/* ASan must leave SIGSEGV to the window handler (the environment's
 * ASAN_OPTIONS are read after these and can only add to them). */
const char *__asan_default_options(void);
const char *__asan_default_options(void)
{
    return "handle_segv=0";
}
#endif

#ifndef WIN
#define WIN ((size_t)2 << 20)   /* window size: one transparent huge page */
#endif
#define GUARD ((size_t)2 << 20) /* never writable, right after out[n-1] */
#define SENTINEL 0xffffffffu
#define CALL_SECONDS 300        /* alarm per call (ASan: up to ~20 s) */

/* ------------------------------------------------------ closed forms */

/* From zt_sobol02(3): point i of the Gray-code sequences is the sequence
 * point of index g(i) = i ^ (i >> 1); x (and Van der Corput) is g(i)
 * bit-reversed, y the second Sobol' matrix times g(i), its column k
 * having bit 31 - j set iff (j & ~k) == 0; XOR scrambled. */
static uint32_t sobol1_col[32];

static void init_columns(void)
{
    unsigned k, j;
    for (k = 0; k < 32; ++k) {
        uint32_t c = 0;
        for (j = 0; j < 32; ++j)
            if ((j & ~k) == 0)
                c |= 1u << (31 - j);
        sobol1_col[k] = c;
    }
}

static uint32_t rev32(uint32_t v)
{
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
    v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
    return (v >> 16) | (v << 16);
}

static uint32_t sobol1(uint32_t a)
{
    uint32_t y = 0;
    unsigned k;
    for (k = 0; k < 32; ++k)
        if (a & (1u << k))
            y ^= sobol1_col[k];
    return y;
}

static uint32_t bits_of(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

/* pbrt-v3's conversion (zt_sobol02(3)): min((float)v * 2^-32, 1 - 2^-24). */
static uint32_t pbrt_bits(uint32_t v)
{
    float f = (float)v * 0x1p-32f;
    return bits_of(f < 0x1.fffffep-1f ? f : 0x1.fffffep-1f);
}

/* PIXEL mode's: the top 24 bits, truncated. */
static uint32_t exact_bits(uint32_t v)
{
    return bits_of((float)(v >> 8) * 0x1p-24f);
}

/* zt_sobol02_owen(3): the keys are the halves of splitmix64's finalizer
 * of the seed; each coordinate is Owen-scrambled by the Laine-Karras hash
 * with Vegdahl's constants, in the bit-reversed domain. */
static uint64_t splitmix_final(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static uint32_t lk_hash(uint32_t x, uint32_t key)
{
    x ^= x * 0x3d20adeau;
    x += key;
    x *= (key >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}

static uint32_t owen(uint32_t v, uint32_t key)
{
    return rev32(lk_hash(rev32(v), key));
}

/* ------------------------------------------------------------- cases */

enum kind { VDC, VDC_U32, SOBOL, SOBOL_U32, OWEN };

static const char *const kind_name[] = {"zt_van_der_corput", "zt_van_der_corput_u32",
                                        "zt_sobol02", "zt_sobol02_u32", "zt_sobol02_owen"};

typedef struct job {
    enum kind kind;
    uint32_t n;
} job;

/* The arguments: scrambles with high bits set, and a seed. */
#define SX 0x9e3779b9u
#define SY 0x85ebca6bu
#define SEED 0x243f6a8885a308d3ULL

static unsigned words_per(enum kind k)
{
    return k == VDC || k == VDC_U32 ? 1u : 2u;
}

static int is_float(enum kind k)
{
    return k != VDC_U32 && k != SOBOL_U32;
}

/* The 32-bit word(s) element i must hold. */
static void expected(enum kind k, uint32_t i, uint32_t w[2])
{
    uint32_t g = i ^ (i >> 1);
    uint64_t h;
    switch (k) {
    case VDC: w[0] = pbrt_bits(SX ^ rev32(g)); break;
    case VDC_U32: w[0] = SX ^ rev32(g); break;
    case SOBOL: w[0] = pbrt_bits(SX ^ rev32(g)), w[1] = pbrt_bits(SY ^ sobol1(g)); break;
    case SOBOL_U32: w[0] = SX ^ rev32(g), w[1] = SY ^ sobol1(g); break;
    case OWEN:
        h = splitmix_final(SEED);
        /* natural order: x = Van der Corput of i, y = sobol1(i) */
        w[0] = exact_bits(owen(rev32(i), (uint32_t)h));
        w[1] = exact_bits(owen(sobol1(i), (uint32_t)(h >> 32)));
        break;
    }
}

static zt_status call(enum kind k, uint32_t n, void *out)
{
    switch (k) {
    case VDC: return zt_van_der_corput(n, SX, (float *)out);
    case VDC_U32: return zt_van_der_corput_u32(n, SX, (uint32_t *)out);
    case SOBOL: return zt_sobol02(n, SX, SY, (zt_float2 *)out);
    case SOBOL_U32: return zt_sobol02_u32(n, SX, SY, (uint32_t *)out);
    default: return zt_sobol02_owen(n, SEED, (zt_float2 *)out);
    }
}

/* ------------------------------------------------------------ arena */

enum fault { FAULT_NONE, FAULT_PAST_END, FAULT_BEHIND, FAULT_SKIPPED };

/* One reservation: [origin, hi) holds the buffer, which ends at hi, and
 * [hi, hi + GUARD) is the guard.  Windows are the aligned WIN-sized
 * pieces of [origin, hi); out = hi - n * elem lies in window 0. */
typedef struct arena {
    const job *job;
    size_t elem;
    unsigned char *res, *origin, *out, *hi;
    size_t res_len;
    unsigned char *park; /* where the two windows' pages start out */
    unsigned char *park_map;
    size_t park_len;
    long at[2];          /* window index of each physical window, or -1 */
    long cur;            /* the newest window */
    long windows;        /* windows placed */
    int use_mprotect;    /* no MREMAP_DONTUNMAP: mprotect'ed windows */
    enum fault fault;
    long long fault_off; /* byte offset of the fault from out[n] */
    /* value errors found by retire() */
    long long n_bad;
    uint32_t first_bad;  /* element index */
    uint32_t bad_got[2], bad_want[2];
    const char *bad_what;
    long long spots;     /* closed-form comparisons made */
    sigjmp_buf jmp;
} arena;

static arena A; /* one per process; workers are processes */
static int no_dontunmap;

static int map_none(void *p, size_t len)
{
    return mmap(p, len, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_FIXED,
                -1, 0) != MAP_FAILED;
}

static void bad(arena *a, const char *what, uint32_t i, const uint32_t *got, const uint32_t *want)
{
    if (a->n_bad++ == 0) {
        unsigned w, nw = words_per(a->job->kind);
        a->first_bad = i;
        a->bad_what = what;
        for (w = 0; w < nw; ++w) {
            a->bad_got[w] = got[w];
            a->bad_want[w] = want ? want[w] : 0u;
        }
    }
}

static void spot(arena *a, uint32_t i)
{
    uint32_t want[2], got[2];
    unsigned nw = words_per(a->job->kind);
    memcpy(got, a->out + (size_t)i * a->elem, nw * 4u);
    expected(a->job->kind, i, want);
    ++a->spots;
    if (memcmp(got, want, nw * 4u) != 0)
        bad(a, "value differs from the closed form", i, got, want);
}

/* The scans of retire(), over n words: 16-byte loads where SSE2 exists
 * (they run over every window: 16-32 GiB per call), and not instrumented
 * by the sanitizers (a check per load made them 3x slower; the windows
 * are plain mappings, and these loops index them from 0 to n). */
#if defined(ZT_ASAN) && (defined(__GNUC__) || defined(__clang__))
#define ZT_NO_ASAN __attribute__((no_sanitize("address", "undefined")))
#else
#define ZT_NO_ASAN
#endif

/* 1 if some word is not the bits of a float in [0, 1): w < 0x3f800000
 * exactly when neither w nor w + 0x40800000 has bit 31 set. */
ZT_NO_ASAN static int any_not_unit_float(const uint32_t *w, size_t n)
{
    uint32_t acc = 0;
    size_t i = 0;
#if defined(__SSE2__)
    __m128i v = _mm_setzero_si128(), c = _mm_set1_epi32(0x40800000);
    for (; n - i >= 4; i += 4) {
        __m128i x = _mm_loadu_si128((const __m128i *)(const void *)(w + i));
        v = _mm_or_si128(v, _mm_or_si128(x, _mm_add_epi32(x, c)));
    }
    acc = (uint32_t)_mm_movemask_ps(_mm_castsi128_ps(v)) ? 0x80000000u : 0u;
#endif
    for (; i < n; ++i)
        acc |= w[i] | (w[i] + 0x40800000u);
    return (acc >> 31) != 0;
}

/* 1 if some word is the sentinel. */
ZT_NO_ASAN static int any_sentinel(const uint32_t *w, size_t n)
{
    int any = 0;
    size_t i = 0;
#if defined(__SSE2__)
    __m128i v = _mm_setzero_si128(), ones = _mm_set1_epi32(-1);
    for (; n - i >= 4; i += 4)
        v = _mm_or_si128(v, _mm_cmpeq_epi32(_mm_loadu_si128((const __m128i *)(const void *)(w + i)), ones));
    any = _mm_movemask_epi8(v) != 0;
#endif
    for (; i < n; ++i)
        any |= w[i] == SENTINEL;
    return any;
}

/* Check window k before it leaves: below out the sentinel is intact (no
 * write before out[0]); every word was written (floats: in [0, 1), which
 * the sentinel is not; u32: a word that equals the sentinel must be its
 * closed form); and the closed form holds at the window's first and last
 * element and at one spot between.  `full` compares every element.
 * `refill` then writes the sentinel again for the window's next place;
 * chunk by chunk, so that the scan and the fill share the cache. */
static void retire(arena *a, long k, int full, int refill)
{
    enum { CHUNK = 4096 }; /* bytes; a multiple of both element sizes */
    unsigned char *lo = a->origin + (size_t)k * WIN, *end = lo + WIN, *c;
    uint32_t *w;
    uint32_t first, count, e;
    unsigned per = words_per(a->job->kind);
    if (lo < a->out) {
        for (w = (uint32_t *)(void *)lo; (unsigned char *)w < a->out; ++w)
            if (*w != SENTINEL) {
                uint32_t z[2] = {*w, 0};
                bad(a, "write before out[0]", 0, z, NULL);
                break;
            }
    }
    c = lo < a->out ? a->out : lo;
    first = (uint32_t)((size_t)(c - a->out) / a->elem);
    count = (uint32_t)((size_t)(end - c) / a->elem);
    if (full) {
        for (e = 0; e < count; ++e)
            spot(a, first + e);
    } else {
        spot(a, first);
        spot(a, first + (uint32_t)((unsigned long)k * 7919u % count));
        spot(a, first + count - 1u);
    }
    for (; c < end; c += CHUNK) {
        size_t len = (size_t)(end - c) < CHUNK ? (size_t)(end - c) : CHUNK, nw = len / 4u, i;
        uint32_t at = (uint32_t)((size_t)(c - a->out) / a->elem);
        w = (uint32_t *)(void *)c;
        if (is_float(a->job->kind)) {
            if (any_not_unit_float(w, nw))
                for (i = 0; i < nw; ++i)
                    if (w[i] >= 0x3f800000u)
                        bad(a, w[i] == SENTINEL ? "element never written" : "float not in [0, 1)",
                            at + (uint32_t)(i / per), w + i / per * per, NULL);
        } else if (any_sentinel(w, nw)) {
            for (i = 0; i < nw; ++i)
                if (w[i] == SENTINEL)
                    spot(a, at + (uint32_t)(i / per));
        }
        if (refill)
            memset(c, 0xff, len);
    }
    if (refill && lo < a->out)
        memset(lo, 0xff, (size_t)(a->out - lo));
}

/* Put physical window `slot` at window w (writable, sentinel-filled). */
static int place(arena *a, int slot, long w)
{
    unsigned char *dst = a->origin + (size_t)w * WIN;
    unsigned char *src =
        a->at[slot] >= 0 ? a->origin + (size_t)a->at[slot] * WIN : a->park + (size_t)slot * WIN;
    if (!a->use_mprotect) {
        if (mremap(src, WIN, WIN, MREMAP_MAYMOVE | MREMAP_FIXED | MREMAP_DONTUNMAP, dst) !=
            MAP_FAILED) {
            /* src stays mapped, empty and writable: PROT_NONE again */
            if (a->at[slot] >= 0 && !map_none(src, WIN))
                return 0;
            goto placed; /* its pages came sentinel-filled */
        }
        if (errno != EINVAL)
            return 0;
        a->use_mprotect = no_dontunmap = 1; /* before Linux 5.7 */
    }
    if (a->at[slot] >= 0 && !map_none(src, WIN))
        return 0;
    if (mprotect(dst, WIN, PROT_READ | PROT_WRITE) != 0)
        return 0;
    memset(dst, 0xff, WIN); /* fresh pages */
placed:
    a->at[slot] = w;
    ++a->windows;
    return 1;
}

static void on_segv(int sig, siginfo_t *si, void *uc)
{
    arena *a = &A;
    unsigned char *p = (unsigned char *)si->si_addr;
    long w;
    int slot;
    (void)uc;
    if (!a->job || p < a->origin || p >= a->hi + GUARD) {
        /* not the buffer: a real crash, reported as one */
        signal(sig, SIG_DFL);
        return;
    }
    if (p >= a->hi) {
        a->fault = FAULT_PAST_END;
        a->fault_off = (long long)(p - a->hi);
        siglongjmp(a->jmp, 1);
    }
    w = (long)((size_t)(p - a->origin) / WIN);
    if (w != a->cur + 1) {
        a->fault = w <= a->cur ? FAULT_BEHIND : FAULT_SKIPPED;
        a->fault_off = (long long)(p - a->hi);
        siglongjmp(a->jmp, 1);
    }
    /* the free physical window, else the older one */
    slot = a->at[0] < 0 ? 0 : a->at[1] < 0 ? 1 : a->at[0] < a->at[1] ? 0 : 1;
    if (a->at[slot] >= 0)
        retire(a, a->at[slot], a->at[slot] == 0, 1);
    if (!place(a, slot, w)) {
        signal(sig, SIG_DFL); /* cannot map: crash rather than spin */
        return;
    }
    a->cur = w;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static int setup(arena *a, const job *j)
{
    size_t bytes, body;
    unsigned char *q;
    memset(a, 0, sizeof *a);
    a->elem = words_per(j->kind) * 4u;
    bytes = (size_t)j->n * a->elem;
    body = (bytes + WIN - 1) / WIN * WIN;
    a->res_len = body + GUARD + WIN; /* + WIN: room to align origin */
    a->res = (unsigned char *)mmap(NULL, a->res_len, PROT_NONE,
                                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (a->res == MAP_FAILED)
        return 0;
    a->origin = (unsigned char *)(((uintptr_t)a->res + WIN - 1) & ~(uintptr_t)(WIN - 1));
    a->hi = a->origin + body;
    a->out = a->hi - bytes;
    a->park_len = 3 * WIN; /* + WIN: room to align */
    a->park_map = (unsigned char *)mmap(NULL, a->park_len, PROT_READ | PROT_WRITE,
                                        MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (a->park_map == MAP_FAILED) {
        munmap(a->res, a->res_len);
        return 0;
    }
    q = (unsigned char *)(((uintptr_t)a->park_map + WIN - 1) & ~(uintptr_t)(WIN - 1));
    madvise(q, 2 * WIN, MADV_HUGEPAGE); /* one page table entry per window */
    memset(q, 0xff, 2 * WIN);
    a->park = q;
    a->at[0] = a->at[1] = -1;
    a->cur = -1;
    a->use_mprotect = no_dontunmap;
    a->job = j;
    return 1;
}

static void teardown(arena *a)
{
    a->job = NULL;
    munmap(a->res, a->res_len);
    munmap(a->park_map, a->park_len);
}

/* One call with the windows; every finding is a CHECK. */
static void run_job(const job *j)
{
    arena *a = &A;
    volatile zt_status st = -1;
    double t0 = now();
    char name[64];
    snprintf(name, sizeof name, "%s(n = %#x)", kind_name[j->kind], (unsigned)j->n);
    if (!setup(a, j)) {
        CHECK(0, "%s: reserve %zu bytes of address space", name, (size_t)j->n * 8u);
        return;
    }
    if (sigsetjmp(a->jmp, 1) == 0) {
        alarm(CALL_SECONDS);
        st = call(j->kind, j->n, a->out);
    }
    alarm(0);
    CHECK(a->fault != FAULT_PAST_END,
          "%s: no write past the end; a write reached the guard at &out[n] + %lld bytes", name,
          a->fault_off);
    CHECK(a->fault != FAULT_BEHIND,
          "%s: writes in order; wrote again at %lld bytes before out[n] (a wrap?)", name,
          -a->fault_off);
    CHECK(a->fault != FAULT_SKIPPED, "%s: no region skipped; jumped to %lld bytes before out[n]",
          name, -a->fault_off);
    if (a->fault == FAULT_NONE) {
        long k;
        CHECK_STATUS(st, ZT_OK);
        CHECK(a->cur == (long)((size_t)(a->hi - a->origin) / WIN) - 1,
              "%s: the writer reached the last window (%ld of %ld)", name, a->cur,
              (long)((size_t)(a->hi - a->origin) / WIN) - 1);
        /* the last two windows: the older one spot-checked, the last one
         * (the end of the range) compared element by element */
        for (k = a->cur - 1; k <= a->cur; ++k)
            if (k >= 0)
                retire(a, k, k == a->cur || k == 0, 0);
    }
    CHECK(a->n_bad == 0,
          "%s: %lld bad elements; first at i = %u (%s): got %08x %08x, want %08x %08x", name,
          a->n_bad, a->first_bad, a->bad_what ? a->bad_what : "", a->bad_got[0], a->bad_got[1],
          a->bad_want[0], a->bad_want[1]);
    printf("%-38s %s: %ld windows, %lld closed-form checks, %.1f s%s\n", name,
           a->fault == FAULT_NONE && a->n_bad == 0 && st == ZT_OK ? "ok" : "FAILED", a->windows,
           a->spots, now() - t0, a->use_mprotect ? " (mprotect windows)" : "");
    fflush(stdout);
    teardown(a);
}

/* ------------------------------------------------------------- main */

#define NJOBS_MAX 32
#define WORKERS_MAX 8

/* Measured seconds per call at n = 2^32 - 1, to balance the workers. */
static double cost(enum kind k)
{
#ifdef ZT_ASAN
    static const double c[] = {7.3, 10.7, 14.9, 20.0, 14.5};
#else
    static const double c[] = {2.8, 3.0, 5.1, 6.0, 7.8};
#endif
    return c[k];
}

/* The default cases: every tail length of the 4-point loops (graycode.c,
 * n mod 4 = 0 .. 3) for zt_van_der_corput; the smallest n that wrapped
 * and the largest for zt_sobol02 (4-point loop) and zt_sobol02_owen
 * (8-point loop, kernel.c: n mod 8 = 0 and 7); the same two n for
 * zt_van_der_corput_u32 and the largest for zt_sobol02_u32, whose loops
 * are plain `i < n` ones.  ZT_LARGE_N=full adds every other n >= 2^32 - 4
 * (2^32 - 8 for Owen); ZT_LARGE_N=quick (the default under ASan) keeps
 * one call of each function with an unrolled loop, at n = 2^32 - 1.  Each
 * call costs 2^32 points whatever the windows do. */
static size_t job_list(job *jobs)
{
    static const job usual[] = {
        {VDC, 0xfffffffcu},       {VDC, 0xfffffffdu},     {VDC, 0xfffffffeu},
        {VDC, 0xffffffffu},       {VDC_U32, 0xfffffffcu}, {VDC_U32, 0xffffffffu},
        {SOBOL, 0xfffffffcu},     {SOBOL, 0xffffffffu},   {SOBOL_U32, 0xffffffffu},
        {OWEN, 0xfffffff8u},      {OWEN, 0xffffffffu},
    };
    static const job more[] = {
        {VDC_U32, 0xfffffffdu}, {VDC_U32, 0xfffffffeu},   {SOBOL, 0xfffffffdu},
        {SOBOL, 0xfffffffeu},   {SOBOL_U32, 0xfffffffcu}, {SOBOL_U32, 0xfffffffdu},
        {SOBOL_U32, 0xfffffffeu}, {OWEN, 0xfffffff9u},    {OWEN, 0xfffffffau},
        {OWEN, 0xfffffffbu},    {OWEN, 0xfffffffcu},      {OWEN, 0xfffffffdu},
        {OWEN, 0xfffffffeu},
    };
    static const job quick[] = {{VDC, 0xffffffffu}, {SOBOL, 0xffffffffu}, {OWEN, 0xffffffffu}};
    const char *env = getenv("ZT_LARGE_N");
    size_t n = 0;
#ifdef ZT_ASAN
    int set = 0;
#else
    int set = 1;
#endif
    if (env && strcmp(env, "quick") == 0)
        set = 0;
    else if (env && strcmp(env, "full") == 0)
        set = 2;
    if (set == 0) {
        memcpy(jobs, quick, sizeof quick);
        return sizeof quick / sizeof quick[0];
    }
    memcpy(jobs, usual, sizeof usual);
    n = sizeof usual / sizeof usual[0];
    if (set == 2) {
        memcpy(jobs + n, more, sizeof more);
        n += sizeof more / sizeof more[0];
    }
    return n;
}

/* The small calls first: the same closed forms at small n, so that a
 * failure of the big calls is not a failure of the formulas here. */
static void test_closed_forms_small(void)
{
    enum { N = 1000 };
    static uint32_t buf[2 * N];
    enum kind k;
    for (k = VDC; k <= OWEN; k = (enum kind)(k + 1)) {
        uint32_t i, want[2], per = words_per(k);
        int ok = 1;
        CHECK_STATUS(call(k, N, buf), ZT_OK);
        for (i = 0; i < N && ok; ++i) {
            expected(k, i, want);
            ok = memcmp(buf + (size_t)i * per, want, per * 4u) == 0;
            CHECK(ok, "%s point %u: got %08x, want %08x", kind_name[k], i, buf[(size_t)i * per],
                  want[0]);
        }
    }
}

/* Workers: ZT_LARGE_N_WORKERS, else one per online CPU, at most 2. */
static int worker_count(void)
{
    const char *env = getenv("ZT_LARGE_N_WORKERS");
    long n = env ? strtol(env, NULL, 10) : sysconf(_SC_NPROCESSORS_ONLN);
    if (!env && n > 2)
        n = 2;
    return n < 1 ? 1 : n > WORKERS_MAX ? WORKERS_MAX : (int)n;
}

int main(void)
{
    job jobs[NJOBS_MAX];
    size_t n_jobs = job_list(jobs), i;
    int n_workers = worker_count(), owner[NJOBS_MAX], w;
    double load[WORKERS_MAX] = {0};
    pid_t pid[WORKERS_MAX];
    struct sigaction sa;

    init_columns();
    test_closed_forms_small();

    memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_segv;
    sa.sa_flags = SA_SIGINFO;
    sigemptyset(&sa.sa_mask);
    CHECK(sigaction(SIGSEGV, &sa, NULL) == 0, "install the SIGSEGV handler");

    /* the longest call left to the least loaded worker */
    for (i = 0; i < n_jobs; ++i)
        owner[i] = -1;
    for (;;) {
        size_t best = n_jobs;
        int least = 0;
        for (i = 0; i < n_jobs; ++i)
            if (owner[i] < 0 && (best == n_jobs || cost(jobs[i].kind) > cost(jobs[best].kind)))
                best = i;
        if (best == n_jobs)
            break;
        for (w = 1; w < n_workers; ++w)
            if (load[w] < load[least])
                least = w;
        owner[best] = least;
        load[least] += cost(jobs[best].kind);
    }
    fflush(stdout);
    fflush(stderr);
    for (w = 0; w < n_workers; ++w) {
        pid[w] = fork();
        if (pid[w] == 0) {
            char label[32];
            for (i = 0; i < n_jobs; ++i)
                if (owner[i] == w)
                    run_job(&jobs[i]);
            snprintf(label, sizeof label, "test_large_n worker %d", w);
            exit(check_report(label));
        }
        CHECK(pid[w] > 0, "fork worker %d", w);
    }
    for (w = 0; w < n_workers; ++w) {
        int status = 0;
        if (pid[w] <= 0)
            continue;
        CHECK(waitpid(pid[w], &status, 0) == pid[w], "wait for worker %d", w);
        CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0, "worker %d: every check passed (%s)",
              w,
              WIFEXITED(status) ? "it reported failures above"
              : WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM
                  ? "killed by alarm: a call did not return"
                  : "killed by a signal");
    }
    return check_report("test_large_n");
}

#else

int main(void)
{
    puts("test_large_n: needs 64-bit Linux (a 2^32-element buffer); nothing to test here");
    return 0;
}

#endif
