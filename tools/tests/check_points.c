/*
 * check_points.c - zt-points' CSV against libzerotwo, value by value.
 *
 *   check_points --args K     print zt-points' arguments for case K
 *                             (nothing, exit 1, past the last case)
 *   check_points K FILE.csv   check the CSV zt-points wrote for case K
 *
 * The expected values come from other calls than the ones zt-points
 * makes: zt_pixel_1d / zt_pixel_2d (bulk, documented to equal what the
 * gets return) for the dimensions, zt_set_sample_number (random access)
 * before each array, and the stateless functions themselves.  Every
 * float is read back with strtof and compared bit for bit: %.9g must
 * round-trip.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <zerotwo.h>

#include "../../tests/check.h"

typedef struct pcase {
    const char *args;            /* zt-points' arguments */
    int mode, scramble;
    uint32_t flags;
    int spp, sampled;
    uint64_t seed;
    int x0, y0, x1, y1;
    int n1, d1[4], n2, d2[4];    /* dimensions, in CSV order */
    int na1, a1[2], na2, a2[2];  /* arrays */
    const char *sequence;        /* NULL: a sampler */
    uint32_t n, sx, sy;
} pcase;

static const pcase cases[] = {
    {"--spp 16 --2d 0,1,7 --1d 0,3", ZT_MODE_PIXEL, ZT_SCRAMBLE_DEFAULT, 0, 16, 4, 0,
     0, 0, 0, 0, 2, {0, 3}, 3, {0, 1, 7}, 0, {0}, 0, {0}, NULL, 0, 0, 0},
    {"--spp 8 --seed 12345678901234567890 --pixels -2,-1,1,1 --2d 2 --1d 1 --arrays-2d 4,1 --arrays-1d 2",
     ZT_MODE_PIXEL, ZT_SCRAMBLE_DEFAULT, 0, 8, 4, 12345678901234567890ULL,
     -2, -1, 1, 1, 1, {1}, 1, {2}, 1, {2}, 2, {4, 1}, NULL, 0, 0, 0},
    {"--spp 32 --scramble xor --seed 7 --pixels 3,4,4,4 --2d 0,5", ZT_MODE_PIXEL, ZT_SCRAMBLE_XOR,
     0, 32, 4, 7, 3, 4, 4, 4, 0, {0}, 2, {0, 5}, 0, {0}, 0, {0}, NULL, 0, 0, 0},
    {"--spp 8 --scramble none --no-shuffle --pixels 0,0,1,0 --2d 0,3 --1d 2", ZT_MODE_PIXEL,
     ZT_SCRAMBLE_NONE, ZT_FLAG_NO_SHUFFLE, 8, 4, 0, 0, 0, 1, 0, 1, {2}, 2, {0, 3}, 0, {0}, 0, {0},
     NULL, 0, 0, 0},
    {"--spp 4 --blue-noise --seed 3 --pixels 14,14,17,17 --2d 0,1 --1d 0 --arrays-2d 2",
     ZT_MODE_PIXEL, ZT_SCRAMBLE_DEFAULT, ZT_FLAG_BLUE_NOISE, 4, 4, 3, 14, 14, 17, 17, 1, {0}, 2,
     {0, 1}, 0, {0}, 1, {2}, NULL, 0, 0, 0},
    {"--mode pbrt3 --spp 16 --pixels 0,0,2,1 --2d 0,3 --1d 1 --arrays-2d 4", ZT_MODE_PBRT3,
     ZT_SCRAMBLE_DEFAULT, 0, 16, 4, 0, 0, 0, 2, 1, 1, {1}, 2, {0, 3}, 0, {0}, 1, {4}, NULL, 0, 0, 0},
    {"--mode pbrt3 --spp 8 --seed 5 --sampled-dimensions 6 --pixels 16,0,17,0 --2d 5 --1d 4",
     ZT_MODE_PBRT3, ZT_SCRAMBLE_DEFAULT, 0, 8, 6, 5, 16, 0, 17, 0, 1, {4}, 1, {5}, 0, {0}, 0, {0},
     NULL, 0, 0, 0},
    {"--sequence van_der_corput --n 100 --scramble-x 4294967295", 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
     0, {0}, 0, {0}, 0, {0}, 0, {0}, "van_der_corput", 100, 4294967295u, 0},
    {"--sequence van_der_corput_u32 --n 33 --scramble-x 123", 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
     0, {0}, 0, {0}, 0, {0}, 0, {0}, "van_der_corput_u32", 33, 123, 0},
    {"--sequence sobol02 --n 257 --scramble-x 1 --scramble-y 2147483648", 0, 0, 0, 0, 0, 0, 0, 0,
     0, 0, 0, {0}, 0, {0}, 0, {0}, 0, {0}, "sobol02", 257, 1, 2147483648u},
    {"--sequence sobol02_u32 --n 64 --scramble-y 99", 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, {0}, 0,
     {0}, 0, {0}, 0, {0}, "sobol02_u32", 64, 0, 99},
    {"--sequence sobol02_owen --n 1000 --seed 18446744073709551615", 0, 0, 0, 0, 0,
     18446744073709551615ULL, 0, 0, 0, 0, 0, {0}, 0, {0}, 0, {0}, 0, {0}, "sobol02_owen", 1000, 0, 0},
};
#define NCASES ((int)(sizeof cases / sizeof cases[0]))

/* ------------------------------------------------------------ the CSV */

typedef struct csv {
    int rows, cols; /* rows below the header */
    char **cell;    /* (rows + 1) x cols, the header first */
} csv;

/* split line at commas into at most max cells (pointers into line) */
static int split(char *line, char **out, int max)
{
    int n = 0;
    char *p = line;
    while (n < max) {
        char *c = strchr(p, ',');
        out[n++] = p;
        if (c == NULL)
            break;
        *c = '\0';
        p = c + 1;
    }
    return n;
}

static int read_csv(const char *path, csv *c)
{
    FILE *f = fopen(path, "r");
    static char line[1 << 16];
    char *cells[4096];
    size_t cap = 0;
    int k, n;
    c->rows = -1;
    c->cols = 0;
    c->cell = NULL;
    if (f == NULL)
        return 1;
    while (fgets(line, sizeof line, f) != NULL) {
        line[strcspn(line, "\n")] = '\0';
        n = split(line, cells, 4096);
        if (c->rows < 0)
            c->cols = n;
        if (n != c->cols) {
            fclose(f);
            return 1;
        }
        if ((size_t)(c->rows + 2) * (size_t)c->cols > cap) {
            cap = 2 * (size_t)(c->rows + 2) * (size_t)c->cols;
            c->cell = realloc(c->cell, sizeof(char *) * cap);
            if (c->cell == NULL) {
                fclose(f);
                return 1;
            }
        }
        for (k = 0; k < n; k++) {
            char *d = malloc(strlen(cells[k]) + 1);
            strcpy(d, cells[k]);
            c->cell[(size_t)(c->rows + 1) * (size_t)c->cols + (size_t)k] = d;
        }
        c->rows++;
    }
    fclose(f);
    return c->rows < 0;
}

static const char *cell(const csv *c, int row, int col) /* row -1: the header */
{
    return c->cell[(size_t)(row + 1) * (size_t)c->cols + (size_t)col];
}

/* ------------------------------------------------------- the expected */

enum { E_INT, E_U32, E_F32 };
typedef struct ev {
    char name[40];
    int type;
    long long i;
    float f;
} ev;

static int bad_rows = 0;

/* one expected row against row r of the CSV */
static void compare_row(const csv *c, int r, const ev *e, int n)
{
    int k, wrong = 0;
    if (r >= c->rows) {
        CHECK(r < c->rows, "row %d missing (the CSV has %d)", r, c->rows);
        bad_rows++;
        return;
    }
    CHECK(n == c->cols, "row %d: %d columns expected, the CSV has %d", r, n, c->cols);
    for (k = 0; k < n && k < c->cols; k++) {
        const char *s = cell(c, r, k);
        char *end;
        if (r == 0)
            CHECK(strcmp(cell(c, -1, k), e[k].name) == 0, "column %d is '%s', wanted '%s'", k,
                  cell(c, -1, k), e[k].name);
        if (e[k].type == E_F32) {
            float got = strtof(s, &end);
            if (*end != '\0' || float_bits(got) != float_bits(e[k].f))
                wrong++;
            if (wrong == 1 && (*end != '\0' || float_bits(got) != float_bits(e[k].f)))
                CHECK(0, "row %d %s: '%s' reads as %a, the library gives %a (%.9g)", r,
                      e[k].name, s, (double)got, (double)e[k].f, (double)e[k].f);
        } else {
            long long got = strtoll(s, &end, 10);
            if (*end != '\0' || got != e[k].i) {
                wrong++;
                if (wrong == 1)
                    CHECK(0, "row %d %s: '%s', the library gives %lld", r, e[k].name, s, e[k].i);
            }
        }
    }
    bad_rows += wrong > 0;
}

static void set_i(ev *e, const char *name, long long v)
{
    snprintf(e->name, sizeof e->name, "%s", name);
    e->type = E_INT;
    e->i = v;
}

static void set_f(ev *e, float v, const char *fmt, int a, int b, const char *c)
{
    snprintf(e->name, sizeof e->name, fmt, a, b, c);
    e->type = E_F32;
    e->f = v;
}

static void check_sequence(const pcase *p, const csv *c)
{
    int two = strncmp(p->sequence, "sobol02", 7) == 0;
    int u32 = strstr(p->sequence, "_u32") != NULL;
    uint32_t *u = malloc(sizeof(uint32_t) * 2u * (p->n + 1u));
    float *f = malloc(sizeof(float) * 2u * (p->n + 1u));
    zt_status st;
    uint32_t i;
    if (strcmp(p->sequence, "van_der_corput") == 0)
        st = zt_van_der_corput(p->n, p->sx, f);
    else if (strcmp(p->sequence, "van_der_corput_u32") == 0)
        st = zt_van_der_corput_u32(p->n, p->sx, u);
    else if (strcmp(p->sequence, "sobol02") == 0)
        st = zt_sobol02(p->n, p->sx, p->sy, (zt_float2 *)f);
    else if (strcmp(p->sequence, "sobol02_u32") == 0)
        st = zt_sobol02_u32(p->n, p->sx, p->sy, u);
    else
        st = zt_sobol02_owen(p->n, p->seed, (zt_float2 *)f);
    CHECK_STATUS(st, ZT_OK);
    CHECK(c->rows == (int)p->n, "%u rows wanted, the CSV has %d", p->n, c->rows);
    for (i = 0; i < p->n; i++) {
        ev e[3];
        int k;
        set_i(&e[0], "index", i);
        for (k = 0; k < 1 + two; k++) {
            const char *nm = k ? "y" : "x";
            if (u32) {
                set_i(&e[1 + k], nm, u[two ? 2 * i + (uint32_t)k : i]);
            } else {
                set_f(&e[1 + k], f[two ? 2 * i + (uint32_t)k : i], k ? "y" : "x", 0, 0, "");
            }
        }
        compare_row(c, (int)i, e, 2 + two);
    }
    free(u);
    free(f);
}

static void check_sampler(const pcase *p, const csv *c)
{
    zt_options o;
    zt_sampler *s = NULL;
    int k, j, e, x, y, row = 0, ncols = 3 + p->n1 + 2 * p->n2;
    float *v1[4];
    zt_float2 *v2[4];
    ev *ex;
    for (k = 0; k < p->na1; k++)
        ncols += p->a1[k];
    for (k = 0; k < p->na2; k++)
        ncols += 2 * p->a2[k];
    ex = malloc(sizeof(ev) * (size_t)ncols);
    zt_options_init(&o);
    o.mode = p->mode;
    o.scramble = p->scramble;
    o.flags = p->flags;
    o.samples_per_pixel = p->spp;
    if (p->mode == ZT_MODE_PBRT3)
        o.sampled_dimensions = p->sampled;
    else
        o.seed = p->seed;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    if (p->mode == ZT_MODE_PBRT3 && p->seed != 0) {
        zt_sampler *cl = NULL;
        CHECK_STATUS(zt_sampler_clone(s, p->seed, &cl), ZT_OK);
        zt_sampler_destroy(s);
        s = cl;
    }
    for (k = 0; k < p->na1; k++)
        CHECK_STATUS(zt_request_1d_array(s, p->a1[k]), ZT_OK);
    for (k = 0; k < p->na2; k++)
        CHECK_STATUS(zt_request_2d_array(s, p->a2[k]), ZT_OK);
    for (k = 0; k < 4; k++) {
        v1[k] = malloc(sizeof(float) * (size_t)p->spp);
        v2[k] = malloc(sizeof(zt_float2) * (size_t)p->spp);
    }
    CHECK(c->rows == (p->x1 - p->x0 + 1) * (p->y1 - p->y0 + 1) * p->spp,
          "%d rows wanted, the CSV has %d", (p->x1 - p->x0 + 1) * (p->y1 - p->y0 + 1) * p->spp,
          c->rows);
    for (y = p->y0; y <= p->y1; y++)
        for (x = p->x0; x <= p->x1; x++) {
            int i;
            CHECK_STATUS(zt_start_pixel(s, x, y), ZT_OK);
            for (k = 0; k < p->n1; k++)
                CHECK_STATUS(zt_pixel_1d(s, p->d1[k], v1[k]), ZT_OK);
            for (k = 0; k < p->n2; k++)
                CHECK_STATUS(zt_pixel_2d(s, p->d2[k], v2[k]), ZT_OK);
            for (i = 0; i < p->spp; i++, row++) {
                int n = 0;
                set_i(&ex[n++], "x", x);
                set_i(&ex[n++], "y", y);
                set_i(&ex[n++], "sample", i);
                for (k = 0; k < p->n1; k++)
                    set_f(&ex[n++], v1[k][i], "1d.%d", p->d1[k], 0, "");
                for (k = 0; k < p->n2; k++) {
                    set_f(&ex[n++], v2[k][i].x, "2d.%d.x", p->d2[k], 0, "");
                    set_f(&ex[n++], v2[k][i].y, "2d.%d.y", p->d2[k], 0, "");
                }
                /* random access to the sample, then its arrays */
                zt_set_sample_number(s, i);
                for (j = 0; j < p->na1; j++) {
                    const float *a = zt_get_1d_array(s, p->a1[j]);
                    CHECK(a != NULL, "1D array %d", j);
                    for (e = 0; e < p->a1[j] && a; e++)
                        set_f(&ex[n++], a[e], "a1d.%d.%d", j, e, "");
                }
                for (j = 0; j < p->na2; j++) {
                    const zt_float2 *a = zt_get_2d_array(s, p->a2[j]);
                    CHECK(a != NULL, "2D array %d", j);
                    for (e = 0; e < p->a2[j] && a; e++) {
                        set_f(&ex[n++], a[e].x, "a2d.%d.%d.%s", j, e, "x");
                        set_f(&ex[n++], a[e].y, "a2d.%d.%d.%s", j, e, "y");
                    }
                }
                compare_row(c, row, ex, n);
            }
        }
    for (k = 0; k < 4; k++) {
        free(v1[k]);
        free(v2[k]);
    }
    free(ex);
    zt_sampler_destroy(s);
}

int main(int argc, char **argv)
{
    int k;
    csv c;
    if (argc == 3 && strcmp(argv[1], "--args") == 0) {
        k = atoi(argv[2]);
        if (k < 0 || k >= NCASES)
            return 1;
        printf("%s\n", cases[k].args);
        return 0;
    }
    if (argc != 3) {
        fprintf(stderr, "usage: check_points --args K | check_points K FILE.csv\n");
        return 2;
    }
    k = atoi(argv[1]);
    if (k < 0 || k >= NCASES || read_csv(argv[2], &c)) {
        fprintf(stderr, "check_points: no case %s or no CSV %s\n", argv[1], argv[2]);
        return 2;
    }
    if (cases[k].sequence != NULL)
        check_sequence(&cases[k], &c);
    else
        check_sampler(&cases[k], &c);
    CHECK(bad_rows == 0, "%d rows differ from the library (case %d: %s)", bad_rows, k, cases[k].args);
    for (k = 0; k < (c.rows + 1) * c.cols; k++)
        free(c.cell[k]);
    free(c.cell);
    return check_report("check_points");
}
