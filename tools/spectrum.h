/*
 * tools/spectrum.h - the power spectrum of an image (an error image, in
 * the tools), its radial average and its low-frequency ratio: how much
 * of the error sits at low spatial frequencies, where the eye and a
 * denoiser see it.  libc and libm only.
 *
 * Definitions, for an image e(x, y) of w x h pixels (any w, h >= 1; no
 * power of two needed):
 *
 *   F(kx, ky) = sum over x, y of e(x, y) exp(-2 pi i (kx x / w + ky y / h))
 *   P(kx, ky) = |F(kx, ky)|^2 / (w h)
 *
 * so that white noise of variance s^2 has E[P] = s^2 at every frequency.
 * Bin (kx, ky) has the frequency fx = kx' / w, fy = ky' / h in cycles per
 * pixel, where kx' = kx for kx <= w/2 and kx - w above (the signed index;
 * likewise ky').  Nyquist is 0.5 cycles per pixel on both axes (pixels
 * are square, so a non-square image has the same Nyquist along x and y
 * and only a different bin spacing, 1/w and 1/h), and the radius of a
 * bin in units of Nyquist is
 *
 *   rho = sqrt(fx^2 + fy^2) / 0.5,  0 (DC) .. sqrt(2) (the corner).
 *
 * DC (kx = ky = 0: the mean of the image, not how its variation is
 * spread) is left out of the ratio and of the radial average.
 *
 *   low-frequency ratio = mean P over the bins with 0 < rho < 1/4
 *                         / mean P over every bin but DC
 *
 * White noise gives about 1 (exactly 1 in expectation), blue noise
 * (little low-frequency energy) less, a smooth error more.  It is NaN
 * when no bin has 0 < rho < 1/4 (w and h both below 9) or the image is
 * constant.
 */
#ifndef ZT_TOOLS_SPECTRUM_H
#define ZT_TOOLS_SPECTRUM_H

/* P of img[w*h] (row-major) into power[w*h], power[ky * w + kx].  An
   O(w h log(w h)) FFT (radix 2, Bluestein's algorithm for other
   lengths).  Returns 0, or 1 if out of memory or w, h < 1. */
int spectrum_power(const float *img, int w, int h, double *power);

/* The radius rho of bin (kx, ky), as defined above. */
double spectrum_rho(int kx, int ky, int w, int h);

/* The low-frequency ratio of power[w*h] (from spectrum_power, or a mean
   of several). */
double spectrum_low_freq_ratio(const double *power, int w, int h);

/* Radial average over nbins equal bins of rho in [0, 1): bin b holds the
   bins other than DC with b/nbins <= rho < (b+1)/nbins (the corners,
   rho >= 1, exist only along the diagonals and are left out).  mean[b]
   gets their mean P (0 for an empty bin), count[b] how many there are.
   Returns 0, or 1 for nbins < 1. */
int spectrum_radial(const double *power, int w, int h, int nbins,
                    double *mean, long *count);

/* The same in one call from an image: the low-frequency ratio of img, or
   NaN if out of memory. */
double spectrum_image_low_freq_ratio(const float *img, int w, int h);

#endif /* ZT_TOOLS_SPECTRUM_H */
