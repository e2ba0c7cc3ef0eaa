/* bigbuf.h - an output buffer of up to 2^32 elements (16-32 GiB) that
 * needs two windows of memory, for test_large_n.c and the fuzz target.
 *
 * The buffer is a PROT_NONE reservation that ends exactly where a guard
 * region begins; the guard is never made writable, so a write at out[n]
 * or beyond faults and is reported (BIGBUF_PAST_END).  Inside the buffer
 * two windows (aligned pieces of `win` bytes, counted so that the last
 * one ends at the guard) are writable at a time.  When the writer reaches
 * the next window, the SIGSEGV handler hands the older window to the
 * caller's retire() to be checked, fills it with all-ones words (the
 * sentinel: no float in [0, 1) has those bits, so a word left unwritten
 * is seen), and moves its pages to the new place with
 * mremap(MREMAP_DONTUNMAP): no page faults and no zeroing, about 5 us per
 * 2 MiB window; the place left behind is PROT_NONE again.  A fault in a
 * window already left behind is a write out of order (BIGBUF_BEHIND; a
 * wrap back to out[0] is one), beyond the next window a skipped region
 * (BIGBUF_SKIPPED).  The caller may also stop the writer at a window
 * (stop_at: BIGBUF_STOPPED).  Each of these ends the call with
 * siglongjmp to the caller's sigsetjmp(b->jmp, 1).  Kernels without
 * MREMAP_DONTUNMAP (before Linux 5.7) get mprotect'ed windows instead
 * (fresh pages each time: slower).
 *
 * Linux and 64-bit only; the includer defines _GNU_SOURCE first.  One
 * buffer is served at a time per process (the handler's state is
 * global); the handler chains to the previous one for faults elsewhere.
 */
#ifndef ZT_BIGBUF_H
#define ZT_BIGBUF_H

#include <errno.h>
#include <setjmp.h>
#include <signal.h>
#include <stdint.h>
#include <string.h>
#include <sys/mman.h>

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

/* The scans over every window (16-32 GiB per call) are not instrumented:
 * a check per load made them 3x slower, the windows are plain mappings,
 * and the loops index them from 0 to n. */
#if defined(ZT_ASAN) && (defined(__GNUC__) || defined(__clang__))
#define BIGBUF_NO_SANITIZE __attribute__((no_sanitize("address", "undefined")))
#else
#define BIGBUF_NO_SANITIZE
#endif

#define BIGBUF_SENTINEL 0xffffffffu
#define BIGBUF_GUARD ((size_t)2 << 20)

enum bigbuf_fault {
    BIGBUF_NONE,
    BIGBUF_PAST_END, /* a write at out[n] or beyond */
    BIGBUF_BEHIND,   /* a write in a window already left */
    BIGBUF_SKIPPED,  /* a write beyond the next window */
    BIGBUF_STOPPED,  /* the writer reached stop_at */
    BIGBUF_NO_MAP    /* a window could not be mapped */
};

typedef struct bigbuf bigbuf;

/* Check window k, [lo, end) with lo >= out, before it moves on. */
typedef void (*bigbuf_retire_fn)(bigbuf *b, unsigned char *lo, unsigned char *end, long k);

struct bigbuf {
    size_t win;              /* window size, a multiple of the page size */
    unsigned char *out, *hi; /* the buffer [out, hi); the guard follows */
    unsigned char *origin;   /* window 0 starts here, win-aligned */
    long last;               /* the index of the window that ends at hi */
    long stop_at;            /* stop the writer there (-1: never) */
    bigbuf_retire_fn retire; /* may be NULL */
    void *user;
    /* results */
    enum bigbuf_fault fault;
    long long fault_off;     /* where, in bytes from out[n] */
    long cur;                /* the newest window placed, -1 none */
    long windows;            /* windows placed */
    int before_out;          /* a word below out[0] was written */
    int use_mprotect;
    /* private */
    unsigned char *res, *park_map, *park;
    size_t res_len, park_len;
    long at[2];
    sigjmp_buf jmp;
};

static bigbuf *bigbuf_active;
static struct sigaction bigbuf_old_action;
static int bigbuf_no_dontunmap;

/* 1 if some word is not the bits of a float in [0, 1): w < 0x3f800000
 * exactly when neither w nor w + 0x40800000 has bit 31 set. */
BIGBUF_NO_SANITIZE static int bigbuf_any_not_unit_float(const uint32_t *w, size_t n)
{
    uint32_t acc = 0;
    size_t i = 0;
#if defined(__SSE2__)
    __m128i v = _mm_setzero_si128(), c = _mm_set1_epi32(0x40800000);
    for (; n - i >= 4; i += 4) {
        __m128i x = _mm_loadu_si128((const __m128i *)(const void *)(w + i));
        v = _mm_or_si128(v, _mm_or_si128(x, _mm_add_epi32(x, c)));
    }
    acc = _mm_movemask_ps(_mm_castsi128_ps(v)) ? 0x80000000u : 0u;
#endif
    for (; i < n; ++i)
        acc |= w[i] | (w[i] + 0x40800000u);
    return (acc >> 31) != 0;
}

/* 1 if some word is the sentinel. */
BIGBUF_NO_SANITIZE static int bigbuf_any_sentinel(const uint32_t *w, size_t n)
{
    int any = 0;
    size_t i = 0;
#if defined(__SSE2__)
    __m128i v = _mm_setzero_si128(), ones = _mm_set1_epi32(-1);
    for (; n - i >= 4; i += 4)
        v = _mm_or_si128(v, _mm_cmpeq_epi32(_mm_loadu_si128((const __m128i *)(const void *)(w + i)),
                                            ones));
    any = _mm_movemask_epi8(v) != 0;
#endif
    for (; i < n; ++i)
        any |= w[i] == BIGBUF_SENTINEL;
    return any;
}

static int bigbuf_map_none(void *p, size_t len)
{
    return mmap(p, len, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_FIXED,
                -1, 0) != MAP_FAILED;
}

/* Window k checked (below out[0]: the sentinel intact) and refilled. */
static void bigbuf_retire(bigbuf *b, long k)
{
    unsigned char *lo = b->origin + (size_t)k * b->win, *end = lo + b->win;
    if (lo < b->out) { /* window 0: [lo, out) must still hold the sentinel */
        const uint32_t *w;
        for (w = (const uint32_t *)(void *)lo; (const unsigned char *)w < b->out; ++w)
            b->before_out |= *w != BIGBUF_SENTINEL;
        if (b->retire)
            b->retire(b, b->out, end, k);
    } else if (b->retire) {
        b->retire(b, lo, end, k);
    }
    memset(lo, 0xff, b->win);
}

/* Put physical window `slot` at window w (writable, sentinel-filled). */
static int bigbuf_place(bigbuf *b, int slot, long w)
{
    unsigned char *dst = b->origin + (size_t)w * b->win;
    unsigned char *src = b->at[slot] >= 0 ? b->origin + (size_t)b->at[slot] * b->win
                                          : b->park + (size_t)slot * b->win;
    if (!b->use_mprotect) {
        if (mremap(src, b->win, b->win, MREMAP_MAYMOVE | MREMAP_FIXED | MREMAP_DONTUNMAP, dst) !=
            MAP_FAILED) {
            /* src stays mapped, empty and writable: PROT_NONE again */
            if (b->at[slot] >= 0 && !bigbuf_map_none(src, b->win))
                return 0;
            goto placed; /* its pages came sentinel-filled */
        }
        if (errno != EINVAL)
            return 0;
        b->use_mprotect = bigbuf_no_dontunmap = 1; /* before Linux 5.7 */
    }
    if (b->at[slot] >= 0 && !bigbuf_map_none(src, b->win))
        return 0;
    if (mprotect(dst, b->win, PROT_READ | PROT_WRITE) != 0)
        return 0;
    memset(dst, 0xff, b->win); /* fresh pages */
placed:
    b->at[slot] = w;
    ++b->windows;
    return 1;
}

static void bigbuf_handler(int sig, siginfo_t *si, void *uc)
{
    bigbuf *b = bigbuf_active;
    unsigned char *p = (unsigned char *)si->si_addr;
    long w;
    int slot;
    (void)uc;
    if (!b || p < b->origin || p >= b->hi + BIGBUF_GUARD) {
        /* not the buffer: the previous handler's, on the retried fault */
        sigaction(sig, &bigbuf_old_action, NULL);
        return;
    }
    b->fault_off = (long long)(p - b->hi);
    if (p >= b->hi) {
        b->fault = BIGBUF_PAST_END;
        siglongjmp(b->jmp, 1);
    }
    w = (long)((size_t)(p - b->origin) / b->win);
    if (w != b->cur + 1) {
        b->fault = w <= b->cur ? BIGBUF_BEHIND : BIGBUF_SKIPPED;
        siglongjmp(b->jmp, 1);
    }
    if (b->stop_at >= 0 && w >= b->stop_at) {
        b->fault = BIGBUF_STOPPED;
        siglongjmp(b->jmp, 1);
    }
    /* the free physical window, else the older one */
    slot = b->at[0] < 0 ? 0 : b->at[1] < 0 ? 1 : b->at[0] < b->at[1] ? 0 : 1;
    if (b->at[slot] >= 0)
        bigbuf_retire(b, b->at[slot]);
    if (!bigbuf_place(b, slot, w)) {
        b->fault = BIGBUF_NO_MAP;
        siglongjmp(b->jmp, 1);
    }
    b->cur = w;
}

/* Reserve a buffer of `bytes` (a multiple of 4) in windows of `win`
 * bytes and serve its faults until bigbuf_close.  0 on failure. */
static int bigbuf_open(bigbuf *b, size_t bytes, size_t win)
{
    size_t body = (bytes + win - 1) / win * win;
    unsigned char *q;
    struct sigaction sa;
    memset(b, 0, sizeof *b);
    b->win = win;
    b->res_len = body + BIGBUF_GUARD + win; /* + win: room to align */
    b->res = (unsigned char *)mmap(NULL, b->res_len, PROT_NONE,
                                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (b->res == MAP_FAILED)
        return 0;
    b->origin = (unsigned char *)(((uintptr_t)b->res + win - 1) & ~(uintptr_t)(win - 1));
    b->hi = b->origin + body;
    b->out = b->hi - bytes;
    b->last = (long)(body / win) - 1;
    b->park_len = 3 * win;
    b->park_map = (unsigned char *)mmap(NULL, b->park_len, PROT_READ | PROT_WRITE,
                                        MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (b->park_map == MAP_FAILED) {
        munmap(b->res, b->res_len);
        return 0;
    }
    q = (unsigned char *)(((uintptr_t)b->park_map + win - 1) & ~(uintptr_t)(win - 1));
#ifdef MADV_HUGEPAGE
    madvise(q, 2 * win, MADV_HUGEPAGE); /* 2 MiB windows: one page table entry each */
#endif
    memset(q, 0xff, 2 * win);
    b->park = q;
    b->at[0] = b->at[1] = -1;
    b->cur = -1;
    b->stop_at = -1;
    b->use_mprotect = bigbuf_no_dontunmap;
    memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = bigbuf_handler;
    sa.sa_flags = SA_SIGINFO;
    sigemptyset(&sa.sa_mask);
    if (sigaction(SIGSEGV, &sa, &bigbuf_old_action) != 0) {
        munmap(b->res, b->res_len);
        munmap(b->park_map, b->park_len);
        return 0;
    }
    bigbuf_active = b;
    return 1;
}

/* After the call returned: check the windows still in place, in order
 * (the last one is at b->cur). */
static void bigbuf_finish(bigbuf *b)
{
    long k;
    for (k = b->cur - 1; k <= b->cur; ++k)
        if (k >= 0 && (b->at[0] == k || b->at[1] == k))
            bigbuf_retire(b, k);
}

static void bigbuf_close(bigbuf *b)
{
    sigaction(SIGSEGV, &bigbuf_old_action, NULL);
    bigbuf_active = NULL;
    munmap(b->res, b->res_len);
    munmap(b->park_map, b->park_len);
}

#endif
