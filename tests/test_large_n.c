/* test_large_n.c - the stateless sequences at the largest n the header
 * allows ("any uint32_t"), up to n = 2^32 - 1, without 16-32 GiB of memory.
 *
 * What it proves: zt_van_der_corput, zt_van_der_corput_u32, zt_sobol02,
 * zt_sobol02_u32 and zt_sobol02_owen, called with n in 2^32 - 8 ..
 * 2^32 - 1, return ZT_OK and write exactly out[0 .. n-1]: nothing below
 * out, nothing at or past out[n], every element written, in order, every
 * float in [0, 1), and the values at every element of the first and the
 * last 2 MiB and at spots in between equal the closed forms (written here
 * from the definitions in zt_sobol02(3), not from lib/).  Before commit
 * 2ae8071 the unrolled loops tested `i + 4 <= n` (graycode.c) and
 * `e + 8 <= n` (kernel.c), which wrap for n >= 2^32 - 4 (2^32 - 8): they
 * wrote 16-64 bytes past out[n-1] and started again from out[0], forever.
 * Against that library this test fails on every float call (a write at
 * out[n]); the _u32 forms, plain `i < n` loops, pass there too.
 *
 * How: the buffer is bigbuf.h's, a reservation ending at a guard, with
 * two 2 MiB windows moved along behind the writer by a SIGSEGV handler;
 * retire() below checks each window before it moves on.  Each call also
 * runs under alarm(): a call that never returns is killed and reported.
 *
 * Time: a call costs 2^32 points of the library's own work whatever the
 * windows do, 0.6-2 ns a point: 3-8 s of CPU; the windows add ~25%.  The
 * calls run in two worker processes.  By default (ZT_LARGE_N=quick) one
 * call of each function with an unrolled loop runs; ZT_LARGE_N=usual
 * runs 11 calls (measured: 48 s of CPU, 28 s on 2 cores; builds with
 * AddressSanitizer are 2-4x slower), ZT_LARGE_N=full 24;
 * ZT_LARGE_N_WORKERS sets the number of workers.  Not run under valgrind
 * (hours).  Linux, 64-bit only (a 32-bit process cannot hold the buffer).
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

#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bigbuf.h"

#ifdef ZT_ASAN
/* ASan must leave SIGSEGV to the window handler (the environment's
 * ASAN_OPTIONS are read after these and can only add to them). */
const char *__asan_default_options(void);
const char *__asan_default_options(void)
{
    return "handle_segv=0";
}
#endif

#define WIN ((size_t)2 << 20) /* window size: one transparent huge page */
#define CALL_SECONDS 300      /* alarm per call (ASan: up to ~30 s) */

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

/* ------------------------------------------------------ the checks */

/* What one call found, besides the faults of bigbuf.h. */
typedef struct findings {
    const job *job;
    long long n_bad;
    uint32_t first_bad; /* element index */
    uint32_t bad_got[2], bad_want[2];
    const char *bad_what;
    long long spots; /* closed-form comparisons made */
} findings;

static void bad(findings *f, const char *what, uint32_t i, const uint32_t *got,
                const uint32_t *want)
{
    if (f->n_bad++ == 0) {
        unsigned w, nw = words_per(f->job->kind);
        f->first_bad = i;
        f->bad_what = what;
        for (w = 0; w < nw; ++w) {
            f->bad_got[w] = got[w];
            f->bad_want[w] = want ? want[w] : 0u;
        }
    }
}

static void spot(bigbuf *b, findings *f, uint32_t i)
{
    uint32_t want[2], got[2];
    unsigned nw = words_per(f->job->kind);
    memcpy(got, b->out + (size_t)i * (nw * 4u), nw * 4u);
    expected(f->job->kind, i, want);
    ++f->spots;
    if (memcmp(got, want, nw * 4u) != 0)
        bad(f, "value differs from the closed form", i, got, want);
}

/* Window k, [lo, end), before it moves on: every word was written
 * (floats: in [0, 1), which the sentinel is not; u32: a word equal to the
 * sentinel must be its closed form); the closed form holds at the first
 * and last element and one between, and at every element of the first
 * and the last window (the start and the end of the range). */
static void retire(bigbuf *b, unsigned char *lo, unsigned char *end, long k)
{
    enum { CHUNK = 4096 }; /* bytes; scanned while in the cache */
    findings *f = (findings *)b->user;
    unsigned per = words_per(f->job->kind);
    size_t elem = per * 4u;
    uint32_t first = (uint32_t)((size_t)(lo - b->out) / elem);
    uint32_t count = (uint32_t)((size_t)(end - lo) / elem), e;
    unsigned char *c;
    if (k == 0 || k == b->last) {
        for (e = 0; e < count; ++e)
            spot(b, f, first + e);
    } else {
        spot(b, f, first);
        spot(b, f, first + (uint32_t)((unsigned long)k * 7919u % count));
        spot(b, f, first + count - 1u);
    }
    for (c = lo; c < end; c += CHUNK) {
        size_t len = (size_t)(end - c) < CHUNK ? (size_t)(end - c) : CHUNK, nw = len / 4u, i;
        uint32_t at = (uint32_t)((size_t)(c - b->out) / elem);
        const uint32_t *w = (const uint32_t *)(void *)c;
        if (is_float(f->job->kind)) {
            if (bigbuf_any_not_unit_float(w, nw))
                for (i = 0; i < nw; ++i)
                    if (w[i] >= 0x3f800000u)
                        bad(f,
                            w[i] == BIGBUF_SENTINEL ? "element never written"
                                                    : "float not in [0, 1)",
                            at + (uint32_t)(i / per), w + i / per * per, NULL);
        } else if (bigbuf_any_sentinel(w, nw)) {
            for (i = 0; i < nw; ++i)
                if (w[i] == BIGBUF_SENTINEL)
                    spot(b, f, at + (uint32_t)(i / per));
        }
    }
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* One call with the windows; every finding is a CHECK. */
static void run_job(const job *j)
{
    static bigbuf buf; /* the handler's; one per process */
    bigbuf *b = &buf;
    findings f;
    volatile zt_status st = -1;
    double t0 = now();
    size_t elem = words_per(j->kind) * 4u;
    char name[64];
    snprintf(name, sizeof name, "%s(n = %#x)", kind_name[j->kind], (unsigned)j->n);
    memset(&f, 0, sizeof f);
    f.job = j;
    if (!bigbuf_open(b, (size_t)j->n * elem, WIN)) {
        CHECK(0, "%s: reserve %zu bytes of address space", name, (size_t)j->n * elem);
        return;
    }
    b->retire = retire;
    b->user = &f;
    if (sigsetjmp(b->jmp, 1) == 0) {
        alarm(CALL_SECONDS);
        st = call(j->kind, j->n, b->out);
    }
    alarm(0);
    CHECK(b->fault != BIGBUF_PAST_END,
          "%s: no write past the end; a write reached the guard at &out[n] + %lld bytes", name,
          b->fault_off);
    CHECK(b->fault != BIGBUF_BEHIND,
          "%s: writes in order; wrote again at %lld bytes before &out[n] (a wrap?)", name,
          -b->fault_off);
    CHECK(b->fault != BIGBUF_SKIPPED, "%s: no region skipped; jumped to %lld bytes before &out[n]",
          name, -b->fault_off);
    CHECK(b->fault != BIGBUF_NO_MAP, "%s: a window could be mapped", name);
    if (b->fault == BIGBUF_NONE) {
        CHECK_STATUS(st, ZT_OK);
        CHECK(b->cur == b->last, "%s: the writer reached the last window (%ld of %ld)", name,
              b->cur, b->last);
        bigbuf_finish(b);
    }
    CHECK(!b->before_out, "%s: nothing written before out[0]", name);
    CHECK(f.n_bad == 0,
          "%s: %lld bad elements; first at i = %u (%s): got %08x %08x, want %08x %08x", name,
          f.n_bad, f.first_bad, f.bad_what ? f.bad_what : "", f.bad_got[0], f.bad_got[1],
          f.bad_want[0], f.bad_want[1]);
    printf("%-38s %s: %ld windows, %lld closed-form checks, %.1f s%s\n", name,
           b->fault == BIGBUF_NONE && f.n_bad == 0 && !b->before_out && st == ZT_OK ? "ok"
                                                                                   : "FAILED",
           b->windows, f.spots, now() - t0, b->use_mprotect ? " (mprotect windows)" : "");
    fflush(stdout);
    bigbuf_close(b);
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
 * are plain `i < n` ones (ZT_LARGE_N=usual; CI runs it once).
 * ZT_LARGE_N=full adds every other n >= 2^32 - 4 (2^32 - 8 for Owen);
 * the default, ZT_LARGE_N=quick, keeps one call of each function with an
 * unrolled loop, at n = 2^32 - 1 (enough to fail on the wrap: every
 * unrolled loop then passes its bound).  Each call costs 2^32 points
 * whatever the windows do. */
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
    int set = 0; /* the quick set unless asked (.ci/run asks for "usual" once) */
    if (env && strcmp(env, "quick") == 0)
        set = 0;
    else if (env && strcmp(env, "usual") == 0)
        set = 1;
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

    init_columns();
    test_closed_forms_small();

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
            prctl(PR_SET_PDEATHSIG, SIGKILL); /* no orphans if the test is killed */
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
