/*
 * tools/spectrum.c - the power spectrum, its radial average and the
 * low-frequency ratio (definitions in spectrum.h).
 *
 * The 2D DFT is done as 1D transforms of the rows, then of the columns.
 * The image is real, so only the columns kx = 0 .. w/2 are transformed
 * and the rest of the spectrum is filled in by P(kx, ky) = P(w - kx,
 * h - ky).  A 1D transform of a power-of-two length is the iterative
 * radix-2 FFT; any other length n goes through Bluestein's algorithm:
 * with c_k = exp(-i pi k^2 / n), kj = (k^2 + j^2 - (k - j)^2) / 2 turns
 * the DFT into X_k = c_k sum_j (x_j c_j) conj(c_(k-j)), a convolution
 * done with power-of-two FFTs of length m >= 2n - 1.
 */
#include "spectrum.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define SPECTRUM_PI 3.14159265358979323846

typedef struct fft_plan {
    int n, m;                /* length; power-of-two length used (m = n, or Bluestein's) */
    double *tw_re, *tw_im;   /* exp(-2 pi i k / m), k < m / 2 */
    double *ch_re, *ch_im;   /* Bluestein: c_k, k < n */
    double *fb_re, *fb_im;   /* Bluestein: FFT of the wrapped conj(c) */
    double *a_re, *a_im;     /* Bluestein: scratch of length m */
} fft_plan;

static int is_pow2(int n)
{
    return n > 0 && (n & (n - 1)) == 0;
}

/* In-place forward FFT of length m (a power of two) with p's twiddles. */
static void fft_pow2(const fft_plan *p, double *re, double *im)
{
    int m = p->m, i, j, len;
    for (i = 1, j = 0; i < m; i++) { /* bit-reversal permutation */
        int bit = m >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j) {
            double t = re[i];
            re[i] = re[j];
            re[j] = t;
            t = im[i];
            im[i] = im[j];
            im[j] = t;
        }
    }
    for (len = 2; len <= m; len <<= 1) {
        int half = len >> 1, step = m / len, k;
        for (i = 0; i < m; i += len)
            for (k = 0; k < half; k++) {
                double wr = p->tw_re[k * step], wi = p->tw_im[k * step];
                double *ur = re + i + k, *ui = im + i + k;
                double *vr = re + i + k + half, *vi = im + i + k + half;
                double xr = *vr * wr - *vi * wi, xi = *vr * wi + *vi * wr;
                *vr = *ur - xr;
                *vi = *ui - xi;
                *ur += xr;
                *ui += xi;
            }
    }
}

static void plan_free(fft_plan *p)
{
    free(p->tw_re);
    free(p->tw_im);
    free(p->ch_re);
    free(p->ch_im);
    free(p->fb_re);
    free(p->fb_im);
    free(p->a_re);
    free(p->a_im);
    memset(p, 0, sizeof *p);
}

static int plan_init(fft_plan *p, int n)
{
    int k;
    memset(p, 0, sizeof *p);
    p->n = n;
    if (is_pow2(n)) {
        p->m = n;
    } else {
        p->m = 1;
        while (p->m < 2 * n - 1)
            p->m <<= 1;
    }
    p->tw_re = malloc(sizeof(double) * (size_t)(p->m / 2 + 1));
    p->tw_im = malloc(sizeof(double) * (size_t)(p->m / 2 + 1));
    if (p->tw_re == NULL || p->tw_im == NULL)
        goto fail;
    for (k = 0; k < p->m / 2 + 1; k++) {
        double a = -2.0 * SPECTRUM_PI * k / p->m;
        p->tw_re[k] = cos(a);
        p->tw_im[k] = sin(a);
    }
    if (p->m == n)
        return 0;
    p->ch_re = malloc(sizeof(double) * (size_t)n);
    p->ch_im = malloc(sizeof(double) * (size_t)n);
    p->fb_re = calloc((size_t)p->m, sizeof(double));
    p->fb_im = calloc((size_t)p->m, sizeof(double));
    p->a_re = malloc(sizeof(double) * (size_t)p->m);
    p->a_im = malloc(sizeof(double) * (size_t)p->m);
    if (!p->ch_re || !p->ch_im || !p->fb_re || !p->fb_im || !p->a_re || !p->a_im)
        goto fail;
    for (k = 0; k < n; k++) {
        /* k^2 mod 2n keeps the angle small and exact */
        long long q = ((long long)k * k) % (2LL * n);
        double a = -SPECTRUM_PI * (double)q / n;
        p->ch_re[k] = cos(a);
        p->ch_im[k] = sin(a);
    }
    p->fb_re[0] = 1.0; /* conj(c_0) */
    p->fb_im[0] = 0.0;
    for (k = 1; k < n; k++) {
        p->fb_re[k] = p->fb_re[p->m - k] = p->ch_re[k];
        p->fb_im[k] = p->fb_im[p->m - k] = -p->ch_im[k];
    }
    fft_pow2(p, p->fb_re, p->fb_im);
    return 0;
fail:
    plan_free(p);
    return 1;
}

/* In-place forward DFT of length p->n. */
static void fft(const fft_plan *p, double *re, double *im)
{
    int n = p->n, m = p->m, k;
    double *ar = p->a_re, *ai = p->a_im;
    if (m == n) {
        fft_pow2(p, re, im);
        return;
    }
    for (k = 0; k < n; k++) {
        ar[k] = re[k] * p->ch_re[k] - im[k] * p->ch_im[k];
        ai[k] = re[k] * p->ch_im[k] + im[k] * p->ch_re[k];
    }
    for (; k < m; k++)
        ar[k] = ai[k] = 0.0;
    fft_pow2(p, ar, ai);
    /* times the filter, conjugated: the inverse FFT as conj(FFT(conj)) */
    for (k = 0; k < m; k++) {
        double xr = ar[k] * p->fb_re[k] - ai[k] * p->fb_im[k];
        double xi = ar[k] * p->fb_im[k] + ai[k] * p->fb_re[k];
        ar[k] = xr;
        ai[k] = -xi;
    }
    fft_pow2(p, ar, ai);
    for (k = 0; k < n; k++) {
        double cr = ar[k] / m, ci = -ai[k] / m; /* the convolution */
        re[k] = cr * p->ch_re[k] - ci * p->ch_im[k];
        im[k] = cr * p->ch_im[k] + ci * p->ch_re[k];
    }
}

int spectrum_power(const float *img, int w, int h, double *power)
{
    fft_plan pw, ph;
    int half, x, y, k, rc = 1, len;
    double *bre = NULL, *bim = NULL, *lre = NULL, *lim = NULL;
    double norm;

    if (img == NULL || power == NULL || w < 1 || h < 1)
        return 1;
    half = w / 2 + 1;
    if ((size_t)half > ((size_t)-1) / sizeof(double) / (size_t)h)
        return 1;
    if (plan_init(&pw, w))
        return 1;
    if (plan_init(&ph, h)) {
        plan_free(&pw);
        return 1;
    }
    len = w > h ? w : h;
    bre = malloc(sizeof(double) * (size_t)half * (size_t)h);
    bim = malloc(sizeof(double) * (size_t)half * (size_t)h);
    lre = malloc(sizeof(double) * (size_t)len);
    lim = malloc(sizeof(double) * (size_t)len);
    if (!bre || !bim || !lre || !lim)
        goto done;
    for (y = 0; y < h; y++) {
        for (x = 0; x < w; x++) {
            lre[x] = img[(size_t)y * (size_t)w + (size_t)x];
            lim[x] = 0.0;
        }
        fft(&pw, lre, lim);
        for (k = 0; k < half; k++) {
            bre[(size_t)y * (size_t)half + (size_t)k] = lre[k];
            bim[(size_t)y * (size_t)half + (size_t)k] = lim[k];
        }
    }
    for (k = 0; k < half; k++) {
        for (y = 0; y < h; y++) {
            lre[y] = bre[(size_t)y * (size_t)half + (size_t)k];
            lim[y] = bim[(size_t)y * (size_t)half + (size_t)k];
        }
        fft(&ph, lre, lim);
        for (y = 0; y < h; y++) {
            bre[(size_t)y * (size_t)half + (size_t)k] = lre[y];
            bim[(size_t)y * (size_t)half + (size_t)k] = lim[y];
        }
    }
    norm = 1.0 / ((double)w * (double)h);
    for (y = 0; y < h; y++)
        for (k = 0; k < half && k < w; k++) {
            size_t i = (size_t)y * (size_t)half + (size_t)k;
            power[(size_t)y * (size_t)w + (size_t)k] = (bre[i] * bre[i] + bim[i] * bim[i]) * norm;
        }
    /* a real image: P(kx, ky) = P(w - kx, (h - ky) mod h) */
    for (y = 0; y < h; y++)
        for (k = half; k < w; k++)
            power[(size_t)y * (size_t)w + (size_t)k] =
                power[(size_t)((h - y) % h) * (size_t)w + (size_t)(w - k)];
    rc = 0;
done:
    free(bre);
    free(bim);
    free(lre);
    free(lim);
    plan_free(&pw);
    plan_free(&ph);
    return rc;
}

double spectrum_rho(int kx, int ky, int w, int h)
{
    double fx = (kx <= w / 2 ? kx : kx - w) / (double)w;
    double fy = (ky <= h / 2 ? ky : ky - h) / (double)h;
    return sqrt(fx * fx + fy * fy) / 0.5;
}

/* rho < 1/4, decided exactly: (kx'/w)^2 + (ky'/h)^2 < (1/8)^2, that is
   64 (kx'^2 h^2 + ky'^2 w^2) < w^2 h^2 in 64-bit integers: both sides
   stay below 32 w^2 h^2 < 2^63 when w h < 2^29 (16384 x 16384 is 2^28) */
static int is_low(int kx, int ky, int w, int h)
{
    int64_t sx = kx <= w / 2 ? kx : kx - w, sy = ky <= h / 2 ? ky : ky - h;
    int64_t W = w, H = h;
    if (W * H >= ((int64_t)1 << 29))
        return spectrum_rho(kx, ky, w, h) < 0.25;
    return 64 * (sx * sx * H * H + sy * sy * W * W) < W * W * H * H;
}

double spectrum_low_freq_ratio(const double *power, int w, int h)
{
    double low = 0.0, all = 0.0;
    long nlow = 0, nall = 0;
    int x, y;
    if (power == NULL || w < 1 || h < 1)
        return NAN;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            double p = power[(size_t)y * (size_t)w + (size_t)x];
            if (x == 0 && y == 0)
                continue;
            all += p;
            nall++;
            if (is_low(x, y, w, h)) {
                low += p;
                nlow++;
            }
        }
    if (nlow == 0 || !(all > 0.0))
        return NAN;
    return (low / (double)nlow) / (all / (double)nall);
}

int spectrum_radial(const double *power, int w, int h, int nbins,
                    double *mean, long *count)
{
    int x, y, b;
    if (power == NULL || mean == NULL || count == NULL || nbins < 1 || w < 1 || h < 1)
        return 1;
    for (b = 0; b < nbins; b++) {
        mean[b] = 0.0;
        count[b] = 0;
    }
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            double r = spectrum_rho(x, y, w, h);
            if ((x == 0 && y == 0) || r >= 1.0)
                continue;
            b = (int)(r * nbins);
            if (b >= nbins)
                b = nbins - 1;
            mean[b] += power[(size_t)y * (size_t)w + (size_t)x];
            count[b]++;
        }
    for (b = 0; b < nbins; b++)
        if (count[b] > 0)
            mean[b] /= (double)count[b];
    return 0;
}

double spectrum_image_low_freq_ratio(const float *img, int w, int h)
{
    double *p, r;
    if (w < 1 || h < 1 || (size_t)w > ((size_t)-1) / sizeof(double) / (size_t)h)
        return NAN;
    p = malloc(sizeof(double) * (size_t)w * (size_t)h);
    if (p == NULL)
        return NAN;
    r = spectrum_power(img, w, h, p) ? NAN : spectrum_low_freq_ratio(p, w, h);
    free(p);
    return r;
}
