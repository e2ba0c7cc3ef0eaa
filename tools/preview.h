/*
 * tools/preview.h - the 8-bit previews of zt-render: the sRGB encoding of
 * the estimate, the diverging colour map of the error, and the error
 * preview with a colour bar that states its range.  libc and libm only.
 */
#ifndef ZT_TOOLS_PREVIEW_H
#define ZT_TOOLS_PREVIEW_H

/* Linear value in [0, 1] (clamped) to an 8-bit sRGB code. */
unsigned char srgb_encode(double linear);

/* Diverging map of t in [-1, 1] (clamped; NaN counts as 1): white
   (255, 255, 255) at 0, straight lines in RGB to the end points of
   Moreland's cool-warm map, blue (59, 76, 192) at -1 and red
   (180, 4, 38) at +1. */
void diverging_rgb(double t, unsigned char rgb[3]);

/* The error preview: error[w*h] (row-major, y down) mapped by
   diverging_rgb(error / range) onto the top of an RGB canvas, with a
   strip below it: a colour bar from -range to +range with ticks and the
   labels -R, 0 and +R (R printed with %g).  The canvas is
   max(w, PREVIEW_MIN_WIDTH) wide (white beside a narrower image) and
   h + preview_strip_height(w) high.  Returns a malloc'ed buffer of
   *cw x *ch x 3 bytes (the caller frees it), NULL if out of memory or
   w, h < 1 or range is not positive. */
#define PREVIEW_MIN_WIDTH 160
int preview_strip_height(int w);
unsigned char *error_preview(const float *error, int w, int h, double range,
                             int *cw, int *ch);

/* Draw text (digits, '.', '-', '+', 'e'; other characters are blank) in
   a 5x7 pixel font scaled by `scale`, top-left corner at (x, y), clipped
   to the canvas of w x h; returns the width drawn in pixels. */
int preview_text(unsigned char *rgb, int w, int h, int x, int y, int scale,
                 const char *text, const unsigned char colour[3]);
/* The width preview_text would draw. */
int preview_text_width(const char *text, int scale);

#endif /* ZT_TOOLS_PREVIEW_H */
