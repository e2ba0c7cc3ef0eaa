/*
 * tools/preview.c - sRGB, the diverging error map and its colour bar.
 */
#include "preview.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

unsigned char srgb_encode(double v)
{
    double s;
    if (!(v > 0.0))
        return 0;
    if (v >= 1.0)
        return 255;
    s = v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
    return (unsigned char)floor(s * 255.0 + 0.5);
}

void diverging_rgb(double t, unsigned char rgb[3])
{
    static const double neg[3] = {59, 76, 192}, mid[3] = {255, 255, 255},
                        pos[3] = {180, 4, 38};
    const double *end = t < 0.0 ? neg : pos;
    double a = fabs(t);
    int k;
    if (!(a <= 1.0))
        a = 1.0; /* also NaN */
    for (k = 0; k < 3; k++)
        rgb[k] = (unsigned char)floor(mid[k] + a * (end[k] - mid[k]) + 0.5);
}

/* ------------------------------------------------------------ the font */

/* 5x7 glyphs, one byte a row, bit 4 the leftmost pixel. */
static const char glyph_chars[] = "0123456789.-+e";
static const unsigned char glyphs[][7] = {
    {0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e}, /* 0 */
    {0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e}, /* 1 */
    {0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f}, /* 2 */
    {0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e}, /* 3 */
    {0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02}, /* 4 */
    {0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e}, /* 5 */
    {0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e}, /* 6 */
    {0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}, /* 7 */
    {0x0e, 0x11, 0x11, 0x0e, 0x11, 0x11, 0x0e}, /* 8 */
    {0x0e, 0x11, 0x11, 0x0f, 0x01, 0x02, 0x0c}, /* 9 */
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x0c, 0x0c}, /* . */
    {0x00, 0x00, 0x00, 0x1f, 0x00, 0x00, 0x00}, /* - */
    {0x00, 0x04, 0x04, 0x1f, 0x04, 0x04, 0x00}, /* + */
    {0x00, 0x00, 0x0e, 0x11, 0x1f, 0x10, 0x0e}, /* e */
};

/* 5 pixels a glyph and 1 between glyphs */
int preview_text_width(const char *text, int scale)
{
    size_t n = strlen(text);
    return n == 0 ? 0 : (int)(6 * n - 1) * scale;
}

static void put(unsigned char *rgb, int w, int h, int x, int y,
                const unsigned char c[3])
{
    if (x < 0 || y < 0 || x >= w || y >= h)
        return;
    memcpy(rgb + 3 * ((size_t)y * (size_t)w + (size_t)x), c, 3);
}

int preview_text(unsigned char *rgb, int w, int h, int x, int y, int scale,
                 const char *text, const unsigned char colour[3])
{
    int k, r, b, dx, dy;
    for (k = 0; text[k] != '\0'; k++) {
        const char *g = strchr(glyph_chars, text[k]);
        if (g == NULL)
            continue;
        for (r = 0; r < 7; r++)
            for (b = 0; b < 5; b++)
                if (glyphs[g - glyph_chars][r] & (0x10 >> b))
                    for (dy = 0; dy < scale; dy++)
                        for (dx = 0; dx < scale; dx++)
                            put(rgb, w, h, x + (6 * k + b) * scale + dx,
                                y + r * scale + dy, colour);
    }
    return preview_text_width(text, scale);
}

/* ------------------------------------------------------- the colour bar */

/* Layout of the strip, in pixels times the scale s: a 1-pixel rule, 3s
   gap, 8s bar in a 1-pixel frame, 3s ticks, 2s gap, 7s labels, 3s gap. */
static int strip_scale(int w)
{
    return w >= 480 ? 2 : 1;
}

int preview_strip_height(int w)
{
    int s = strip_scale(w);
    return 2 + 26 * s;
}

unsigned char *error_preview(const float *error, int w, int h, double range,
                             int *cw, int *ch)
{
    static const unsigned char ink[3] = {20, 20, 20};
    char lo[32], hi[32];
    unsigned char *rgb, c[3];
    int W, H, s, x, y, x0, x1, by, ty, ly, mid, wl, wh;
    size_t k;

    if (error == NULL || w < 1 || h < 1 || !(range > 0.0) || !(range < 1e300))
        return NULL;
    W = w > PREVIEW_MIN_WIDTH ? w : PREVIEW_MIN_WIDTH;
    H = h + preview_strip_height(W);
    if ((size_t)W > ((size_t)-1) / 3u / (size_t)H)
        return NULL;
    rgb = malloc((size_t)W * (size_t)H * 3u);
    if (rgb == NULL)
        return NULL;
    memset(rgb, 255, (size_t)W * (size_t)H * 3u);
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            k = (size_t)y * (size_t)w + (size_t)x;
            diverging_rgb(error[k] / range, rgb + 3 * ((size_t)y * (size_t)W + (size_t)x));
        }

    s = strip_scale(W);
    snprintf(lo, sizeof lo, "-%g", range);
    snprintf(hi, sizeof hi, "+%g", range);
    wl = preview_text_width(lo, s);
    wh = preview_text_width(hi, s);
    /* the bar's ends sit under the middles of their labels */
    x0 = 2 * s + wl / 2;
    x1 = W - 1 - 2 * s - wh / 2;
    mid = (x0 + x1) / 2;
    for (x = 0; x < W; x++)
        put(rgb, W, H, x, h, ink); /* the rule under the image */
    by = h + 1 + 3 * s;
    for (x = x0; x <= x1; x++) {
        double t = x1 > x0 ? 2.0 * (x - x0) / (double)(x1 - x0) - 1.0 : 0.0;
        if (x == mid)
            t = 0.0; /* the centre column is exactly zero error */
        diverging_rgb(t, c);
        for (y = by; y < by + 8 * s; y++)
            put(rgb, W, H, x, y, c);
    }
    for (x = x0 - 1; x <= x1 + 1; x++) { /* a frame: white meets white */
        put(rgb, W, H, x, by - 1, ink);
        put(rgb, W, H, x, by + 8 * s, ink);
    }
    for (y = by - 1; y <= by + 8 * s; y++) {
        put(rgb, W, H, x0 - 1, y, ink);
        put(rgb, W, H, x1 + 1, y, ink);
    }
    ty = by + 8 * s + 1;
    for (y = ty; y < ty + 3 * s; y++) {
        put(rgb, W, H, x0, y, ink);
        put(rgb, W, H, mid, y, ink);
        put(rgb, W, H, x1, y, ink);
    }
    ly = ty + 5 * s;
    preview_text(rgb, W, H, x0 - wl / 2, ly, s, lo, ink);
    preview_text(rgb, W, H, mid - preview_text_width("0", s) / 2, ly, s, "0", ink);
    preview_text(rgb, W, H, x1 - wh / 2, ly, s, hi, ink);
    *cw = W;
    *ch = H;
    return rgb;
}
