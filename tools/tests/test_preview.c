/*
 * test_preview.c - the previews of zt-render: sRGB, the diverging map
 * (white at zero error), and the error preview's colour bar: its size,
 * its colours at the ends and the centre, its frame and labels.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../tests/check.h"
#include "../preview.h"

static void test_maps(void)
{
    unsigned char c[3];
    CHECK(srgb_encode(0.0) == 0 && srgb_encode(-1.0) == 0 && srgb_encode(NAN) == 0, "black");
    CHECK(srgb_encode(1.0) == 255 && srgb_encode(7.0) == 255, "white");
    /* sRGB(0.5) = 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354 -> 187.5 -> 188 */
    CHECK(srgb_encode(0.5) == 188, "sRGB(0.5) = 188, got %d", srgb_encode(0.5));
    CHECK(srgb_encode(0.002) == 7, "linear toe: 0.002 * 12.92 * 255 = 6.6 -> 7, got %d",
          srgb_encode(0.002));
    diverging_rgb(0.0, c);
    CHECK(c[0] == 255 && c[1] == 255 && c[2] == 255, "0: white (%d %d %d)", c[0], c[1], c[2]);
    diverging_rgb(-0.0, c);
    CHECK(c[0] == 255 && c[1] == 255 && c[2] == 255, "-0: white");
    diverging_rgb(-1.0, c);
    CHECK(c[0] == 59 && c[1] == 76 && c[2] == 192, "-1: blue");
    diverging_rgb(-5.0, c);
    CHECK(c[0] == 59 && c[1] == 76 && c[2] == 192, "-5: clamped blue");
    diverging_rgb(1.0, c);
    CHECK(c[0] == 180 && c[1] == 4 && c[2] == 38, "+1: red");
    diverging_rgb(NAN, c);
    CHECK(c[0] == 180 && c[1] == 4 && c[2] == 38, "NaN: red (as +1)");
    /* half way: (255 + 59) / 2 = 157, (255 + 76) / 2 = 165.5 -> 166, (255 + 192) / 2 = 223.5 -> 224 */
    diverging_rgb(-0.5, c);
    CHECK(c[0] == 157 && c[1] == 166 && c[2] == 224, "-0.5: half way to blue (%d %d %d)", c[0], c[1], c[2]);
}

static const unsigned char *at(const unsigned char *rgb, int w, int x, int y)
{
    return rgb + 3 * ((size_t)y * (size_t)w + (size_t)x);
}

static int is(const unsigned char *p, int r, int g, int b)
{
    return p[0] == r && p[1] == g && p[2] == b;
}

/* the bar's row: the first row below the image's rule that is neither
   white nor ink all along */
static void check_preview(int w, int h)
{
    float *e = malloc(sizeof(float) * (size_t)w * (size_t)h);
    unsigned char *rgb;
    int cw = 0, ch = 0, x, y, k, bar = -1, left = -1, right = -1, ink = 0;
    for (k = 0; k < w * h; k++)
        e[k] = (k % 3 == 0) ? 0.0f : (k % 3 == 1 ? -0.05f : 0.01f);
    rgb = error_preview(e, w, h, 0.02, &cw, &ch);
    CHECK(rgb != NULL, "%dx%d: preview made", w, h);
    if (rgb == NULL) {
        free(e);
        return;
    }
    CHECK(cw == (w > PREVIEW_MIN_WIDTH ? w : PREVIEW_MIN_WIDTH) && ch == h + preview_strip_height(cw),
          "%dx%d: canvas %dx%d", w, h, cw, ch);
    CHECK(is(at(rgb, cw, 0, 0), 255, 255, 255), "zero error is white");
    CHECK(is(at(rgb, cw, 1 % w, 1 / w), 59, 76, 192), "-0.05 with range 0.02: clamped blue");
    if (w > 2)
        /* (255 + 180) / 2 = 217.5, (255 + 4) / 2 = 129.5, (255 + 38) / 2 = 146.5, rounded up */
        CHECK(is(at(rgb, cw, 2, 0), 218, 130, 147),
              "+0.01: half way to red (%d %d %d)", at(rgb, cw, 2, 0)[0], at(rgb, cw, 2, 0)[1],
              at(rgb, cw, 2, 0)[2]);
    if (w < cw)
        CHECK(is(at(rgb, cw, cw - 1, 0), 255, 255, 255), "white beside a narrow image");
    CHECK(is(at(rgb, cw, cw / 2, h), 20, 20, 20), "a rule under the image");
    for (y = h + 1; y < ch && bar < 0; y++)
        for (x = 0; x < cw; x++)
            if (is(at(rgb, cw, x, y), 59, 76, 192)) {
                bar = y;
                break;
            }
    CHECK(bar > h, "%dx%d: the bar has a blue end", w, h);
    if (bar > h) {
        for (x = 0; x < cw; x++) {
            if (is(at(rgb, cw, x, bar), 59, 76, 192) && left < 0)
                left = x;
            if (is(at(rgb, cw, x, bar), 180, 4, 38))
                right = x;
        }
        CHECK(left >= 0 && right > left, "blue on the left, red on the right (%d, %d)", left, right);
        CHECK(is(at(rgb, cw, (left + right) / 2, bar), 255, 255, 255), "white in the middle");
        CHECK(is(at(rgb, cw, left - 1, bar), 20, 20, 20) && is(at(rgb, cw, right + 1, bar), 20, 20, 20),
              "a frame around the bar");
        for (y = bar + 1; y < ch; y++)
            for (x = 0; x < cw; x++)
                ink += is(at(rgb, cw, x, y), 20, 20, 20);
        /* "-0.02", "0", "+0.02": 11 glyphs of at least 6 ink pixels each */
        CHECK(ink > 66, "labels and ticks drawn below the bar (%d ink pixels)", ink);
    }
    free(rgb);
    free(e);
}

static void test_text(void)
{
    unsigned char rgb[3 * 40 * 10];
    static const unsigned char c[3] = {1, 2, 3};
    int n = 0, k;
    memset(rgb, 255, sizeof rgb);
    CHECK(preview_text_width("-0.02", 1) == 29, "5 glyphs: 5 * 6 - 1 = 29 pixels");
    CHECK(preview_text_width("", 2) == 0, "empty: 0");
    CHECK(preview_text(rgb, 40, 10, 0, 0, 1, "1", c) == 5, "one glyph: 5 wide");
    for (k = 0; k < 40 * 10; k++)
        n += rgb[3 * k] == 1;
    /* the glyph '1': 1 + 2 + 1 + 1 + 1 + 1 + 3 = 10 pixels */
    CHECK(n == 10, "'1' has 10 pixels, drew %d", n);
    preview_text(rgb, 40, 10, 38, 8, 2, "8", c); /* clipped at the corner: no crash */
}

int main(void)
{
    test_maps();
    check_preview(37, 23);
    check_preview(256, 192);
    check_preview(640, 48);
    CHECK(error_preview(NULL, 4, 4, 0.02, NULL, NULL) == NULL, "NULL error refused");
    {
        float e[4] = {0};
        int cw, ch;
        CHECK(error_preview(e, 2, 2, 0.0, &cw, &ch) == NULL, "range 0 refused");
        CHECK(error_preview(e, 0, 2, 0.02, &cw, &ch) == NULL, "width 0 refused");
    }
    test_text();
    return check_report("test_preview");
}
