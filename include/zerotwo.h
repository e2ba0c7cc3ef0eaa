/*
 * zerotwo.h - (0,2)-sequence samples for renderers, pixel by pixel.
 *
 * One public header; read it top to bottom in the order a caller uses it:
 * version, status codes, values, options, the sampler (create, request
 * arrays, per pixel, per sample, bulk, destroy), then the stateless
 * sequences.
 *
 * Thread rule: a zt_sampler is used by one thread at a time; distinct
 * samplers share nothing and may run concurrently.  The stateless
 * functions and the version/status calls are safe from any thread.
 *
 * The library never prints, aborts or exits.  Every failure is a status;
 * a failed call changes nothing and the handle stays usable.
 *
 * See zerotwo(3) for the lifecycle and zerotwo(7) for the concepts.
 */
#ifndef ZEROTWO_H
#define ZEROTWO_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(ZT_BUILDING) && defined(__GNUC__)
#define ZT_API __attribute__((visibility("default")))
#else
#define ZT_API
#endif

/* ---------------------------------------------------------------- version */

#define ZT_VERSION_MAJOR 1
#define ZT_VERSION_MINOR 1
#define ZT_VERSION_PATCH 0
/* major*10000 + minor*100 + patch, as zt_version() returns at run time. */
#define ZT_VERSION_NUMBER \
    (ZT_VERSION_MAJOR * 10000 + ZT_VERSION_MINOR * 100 + ZT_VERSION_PATCH)

/* Runtime version of the linked library (compare with ZT_VERSION_NUMBER). */
ZT_API unsigned zt_version(void);
/* "1.1.0": a static string, never NULL. */
ZT_API const char *zt_version_string(void);

/* ----------------------------------------------------------------- status */

/* Fixed width for binary stability; the numbers are never renumbered. */
typedef int32_t zt_status;
#define ZT_OK                   0
#define ZT_ERR_INVALID_ARGUMENT 1 /* NULL, zero/negative count, unknown enum */
#define ZT_ERR_OUT_OF_MEMORY    2 /* an allocation failed */
#define ZT_ERR_TOO_LARGE        3 /* beyond the documented limits */
#define ZT_ERR_BAD_STATE        4 /* a call out of order */
#define ZT_ERR_ARRAY_MISMATCH   5 /* no array left, or a different size */
#define ZT_ERR_UNSUPPORTED      6 /* an option combination the mode lacks */

/* A static English sentence for any value, never NULL (unknown values
 * give "unknown status"). */
ZT_API const char *zt_status_string(zt_status status);

/* ----------------------------------------------------------------- values */

typedef struct zt_float2 {
    float x, y;
} zt_float2;

/* ---------------------------------------------------------------- options */

enum { ZT_MODE_PIXEL = 0, ZT_MODE_PBRT3 = 1 };
enum {
    ZT_SCRAMBLE_DEFAULT = -1, /* Owen in PIXEL mode, XOR in PBRT3 mode */
    ZT_SCRAMBLE_OWEN = 0,     /* nested uniform (hash-based Owen) */
    ZT_SCRAMBLE_XOR = 1,      /* random digit scrambling, as pbrt-v3 */
    ZT_SCRAMBLE_NONE = 2      /* unscrambled: for tests and figures */
};
enum {
    ZT_FLAG_EXACT_SPP = 1u,        /* refuse a non-power-of-two spp */
    ZT_FLAG_NO_SHUFFLE = 2u,       /* no decorrelation: shows the artifact */
    ZT_FLAG_FALLBACK_X_FIRST = 4u, /* PBRT3: RNG 2D fallback as clang builds */
    /* (1.1) PIXEL only (PBRT3: UNSUPPORTED): neighbouring pixels' sequences
     * arranged so that the image's error is blue noise; every per-pixel
     * guarantee stays.  Values then depend on spp.  See zerotwo(7). */
    ZT_FLAG_BLUE_NOISE = 8u
};

/* Receives warnings (e.g. "spp rounded up"); called synchronously from
 * the call that warns.  NULL: silent. */
typedef void (*zt_log_fn)(void *user, const char *message);

/*
 * Size-tagged and ABI-safe to grow: fields are only appended.  The
 * library reads struct_size bytes; fields beyond it take their defaults.
 * A struct_size below 8 (the first two fields) or above 4096 is
 * ZT_ERR_INVALID_ARGUMENT; a struct_size above sizeof(zt_options) is
 * accepted when every byte the library does not know is zero, else
 * ZT_ERR_UNSUPPORTED.  No padding holes.
 */
typedef struct zt_options {
    uint32_t struct_size;       /* sizeof(zt_options); zt_options_init sets it */
    int32_t mode;               /* ZT_MODE_*; default ZT_MODE_PIXEL */
    int32_t scramble;           /* ZT_SCRAMBLE_*; default ZT_SCRAMBLE_DEFAULT */
    int32_t sampled_dimensions; /* PBRT3 only: pbrt's nSampledDimensions (4) */
    uint32_t flags;             /* ZT_FLAG_*; unknown bits: INVALID_ARGUMENT */
    uint32_t reserved;          /* must be 0 */
    int64_t samples_per_pixel;  /* default 16; rounded up to a power of two */
    uint64_t seed;              /* PIXEL only; must be 0 in PBRT3 mode */
    zt_log_fn log;              /* warnings; NULL: silent */
    void *log_user;             /* passed to log */
} zt_options;

/* Fill *o with the defaults and set struct_size.  NULL is a no-op. */
ZT_API void zt_options_init(zt_options *o);

/* ---------------------------------------------------------------- limits */

/* PIXEL mode: spp <= 2^31, and spp * n <= 2^32 for every array.
 * PBRT3 mode (stores every value): spp * max(n, 1) <= 2^31 per dimension
 * or array.  Array sizes: 0 <= n <= 2^30, a power of two (or 0).
 * Beyond a limit: ZT_ERR_TOO_LARGE, and nothing is built. */
#define ZT_PIXEL_MAX_SPP        ((int64_t)1 << 31)
#define ZT_PIXEL_MAX_ARRAY_TOTAL ((int64_t)1 << 32)
#define ZT_PBRT3_MAX_TOTAL      ((int64_t)1 << 31)
#define ZT_MAX_ARRAY_SIZE       ((int32_t)1 << 30)

/* ---------------------------------------------------------------- sampler */

/* Opaque.  One thread at a time per handle; handles share nothing. */
typedef struct zt_sampler zt_sampler;

/* Make a sampler from *opt (NULL: all defaults).  On success *out owns a
 * new handle (free it with zt_sampler_destroy); on failure *out is left
 * unchanged.  Errors: INVALID_ARGUMENT (out NULL, bad field values),
 * UNSUPPORTED (mode/scramble/seed combination; unknown nonzero bytes of a
 * newer options struct), TOO_LARGE, OUT_OF_MEMORY. */
ZT_API zt_status zt_sampler_create(const zt_options *opt, zt_sampler **out);

/* Deep copy of s (options, arrays requested, current pixel and sample)
 * with a new seed.  PBRT3: as pbrt-v3's Clone(seed): the seed is taken as
 * an int32_t, sign-extended, and given to the RNG's SetSequence.  PIXEL:
 * the same options with `seed` as the seed; values then equal those of a
 * fresh sampler made with that seed.  Leaves s untouched: s is only
 * read, so any number of threads may clone one shared s at once (and call
 * the other const queries on it), as long as no thread changes s
 * meanwhile. */
ZT_API zt_status zt_sampler_clone(const zt_sampler *s, uint64_t seed,
                                  zt_sampler **out);

/* Free s and everything it handed out.  NULL is a no-op. */
ZT_API void zt_sampler_destroy(zt_sampler *s);

/* The status of the latest non-const call on s (ZT_OK after a success):
 * how a caller tells a failed zt_get_1d (0.0f) from a real 0.0f.
 * INVALID_ARGUMENT for NULL.  Const queries leave it unchanged. */
ZT_API zt_status zt_sampler_last_error(const zt_sampler *s);

/* Samples per pixel after rounding; -1 for NULL. */
ZT_API int64_t zt_samples_per_pixel(const zt_sampler *s);

/* Smallest power of two >= n for 1 <= n <= 2^30; 0 for 0; -1 for n < 0 or
 * n > 2^30.  The same in both modes (s may be NULL). */
ZT_API int32_t zt_round_count(const zt_sampler *s, int32_t n);

/* Ask for an n-point array of 1D values / 2D points in every sample.
 * Only before the first zt_start_pixel (else BAD_STATE); n must be a
 * power of two or 0 (else INVALID_ARGUMENT: use zt_round_count first);
 * TOO_LARGE beyond the limits above.  Arrays are handed out in request
 * order, 1D and 2D counted separately. */
ZT_API zt_status zt_request_1d_array(zt_sampler *s, int32_t n);
ZT_API zt_status zt_request_2d_array(zt_sampler *s, int32_t n);

/* Begin pixel (x, y) at sample 0; resets the array cursors.  Any int32
 * coordinates are valid.  PBRT3 mode generates the pixel's tables here
 * and, as pbrt-v3, does not reset the dimension counters (a sampler left
 * without its last zt_start_next_sample carries them into the next
 * pixel); PIXEL mode only resets them and its caches (the pixel's keys
 * are computed when a dimension is first asked for). */
ZT_API zt_status zt_start_pixel(zt_sampler *s, int32_t x, int32_t y);

/* Move to the next sample; resets both dimension counters and the array
 * cursors.  1 while samples remain, else 0 (also 0 with BAD_STATE before
 * the first zt_start_pixel). */
ZT_API int zt_start_next_sample(zt_sampler *s);

/* Jump to sample `index` of the current pixel (O(1) in PIXEL mode);
 * resets the counters and cursors.  1 if index < spp, else 0 (index >= spp
 * is accepted: the gets then fail).  index < 0: 0 with INVALID_ARGUMENT
 * and nothing changed; before zt_start_pixel: 0 with BAD_STATE. */
ZT_API int zt_set_sample_number(zt_sampler *s, int64_t index);

/* The current sample index of the current pixel: 0 after zt_start_pixel,
 * + 1 per zt_start_next_sample (past spp too, as pbrt-v3's
 * CurrentSampleNumber), the index given to zt_set_sample_number.  -1 for
 * NULL or before the first zt_start_pixel.  Only reads s.  (1.1) */
ZT_API int64_t zt_sample_number(const zt_sampler *s);

/* The next 1D value / 2D point of the current sample, in [0, 1).
 * On failure (BAD_STATE: before zt_start_pixel or past the last sample)
 * 0 / {0, 0}, with the status in zt_sampler_last_error. */
ZT_API float zt_get_1d(zt_sampler *s);
ZT_API zt_float2 zt_get_2d(zt_sampler *s);

/* The next requested array of the current sample.  Checks, in order: an
 * array left (else NULL, ARRAY_MISMATCH; pbrt-v3 answers null here), its
 * size equal to n (else NULL, ARRAY_MISMATCH).  The pointer is owned by
 * s and stays valid until s moves to another sample (zt_start_next_sample,
 * zt_set_sample_number, zt_start_pixel) or is destroyed.  A zero-length
 * array gives a non-NULL pointer that must not be dereferenced. */
ZT_API const float *zt_get_1d_array(zt_sampler *s, int32_t n);
ZT_API const zt_float2 *zt_get_2d_array(zt_sampler *s, int32_t n);

/* Bulk: write into out[0 .. spp-1] the value of 1D (2D) dimension `dim`
 * of every sample of the current pixel, exactly what zt_get_1d
 * (zt_get_2d) returns as that dimension.  The sample cursor is not moved.
 * PBRT3 mode: only dim < sampled_dimensions (the rest are RNG draws:
 * INVALID_ARGUMENT).  BAD_STATE before zt_start_pixel. */
ZT_API zt_status zt_pixel_1d(zt_sampler *s, int32_t dim, float *out);
ZT_API zt_status zt_pixel_2d(zt_sampler *s, int32_t dim, zt_float2 *out);

/* ---------------------------------------------- stateless sampling (1.1) */

/*
 * The value that sample `index`, 1D (2D) dimension `dim` of pixel (x, y)
 * has in s's configuration (PIXEL mode), without touching s's cursors:
 * equal, bit for bit, to what zt_start_pixel(s, x, y),
 * zt_set_sample_number(s, index) and dim + 1 calls of zt_get_1d
 * (zt_get_2d) give.  Arrays are not covered (their values are one
 * sequence over the pixel's spp * n points: use zt_get_*_array).
 * s is only read: any number of threads may call these on one handle at
 * once (and the handle's own thread may go on using it), and
 * zt_sampler_last_error is not changed.
 * Errors, in this order: INVALID_ARGUMENT (s not a live sampler, out
 * NULL), UNSUPPORTED (PBRT3 mode: its values depend on call order by
 * design), INVALID_ARGUMENT (index < 0, dim < 0), TOO_LARGE (index >=
 * spp).  Nothing is written on failure.
 */
ZT_API zt_status zt_sample_1d(const zt_sampler *s, int32_t x, int32_t y,
                              int64_t index, int32_t dim, float *out);
ZT_API zt_status zt_sample_2d(const zt_sampler *s, int32_t x, int32_t y,
                              int64_t index, int32_t dim, zt_float2 *out);

/* The same for n independent queries: out[i] is the value of pixel
 * (x[i], y[i]), sample index[i], dimension dim[i].  The form numpy and
 * wavefront renderers use.  n == 0 writes nothing (the pointers may then
 * be NULL; PBRT3 mode is UNSUPPORTED all the same).  Every query is
 * checked before anything is written; the first failing query's status
 * is returned and nothing is written. */
ZT_API zt_status zt_sample_1d_many(const zt_sampler *s, size_t n,
                                   const int32_t *x, const int32_t *y,
                                   const int64_t *index, const int32_t *dim,
                                   float *out);
ZT_API zt_status zt_sample_2d_many(const zt_sampler *s, size_t n,
                                   const int32_t *x, const int32_t *y,
                                   const int64_t *index, const int32_t *dim,
                                   zt_float2 *out);

/* ----------------------------------------------------- stateless sequences */

/* Gray-code order, as pbrt-v3's GrayCodeSample: point i+1 = point i XOR
 * column ctz(i+1); the loop starts from the scramble.  n need not be a
 * power of two; n == 0 writes nothing (out may then be NULL).  Floats use
 * pbrt-v3's conversion min((float)v * 2^-32, 1 - 2^-24), bit for bit.
 * zt_sobol02 equals pbrt-v3's GrayCodeSample(CSobol[0], CSobol[1], n,
 * {sx, sy}, out).  The _u32 forms give the 32-bit fixed-point values
 * (zt_sobol02_u32 writes 2n words: x0 y0 x1 y1 ...). */
ZT_API zt_status zt_van_der_corput(uint32_t n, uint32_t scramble, float *out);
ZT_API zt_status zt_sobol02(uint32_t n, uint32_t scramble_x,
                            uint32_t scramble_y, zt_float2 *out);
ZT_API zt_status zt_van_der_corput_u32(uint32_t n, uint32_t scramble,
                                       uint32_t *out);
ZT_API zt_status zt_sobol02_u32(uint32_t n, uint32_t scramble_x,
                                uint32_t scramble_y, uint32_t *out);

/* Owen-scrambled (0,2)-sequence in natural order (point i is the Sobol'
 * point of index i, each coordinate nested-uniform scrambled with a
 * 32-bit key derived from `seed`), with PIXEL mode's exact conversion
 * (the top 24 bits, truncated): every aligned block of 2^m points is a
 * net on the floats themselves, for m <= 24. */
ZT_API zt_status zt_sobol02_owen(uint32_t n, uint64_t seed, zt_float2 *out);

#ifdef __cplusplus
}
#endif

#endif /* ZEROTWO_H */
