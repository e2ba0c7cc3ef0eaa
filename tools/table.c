/*
 * tools/table.c - CSV and .npy tables.
 *
 * The .npy format (NumPy's NEP 1): the magic "\x93NUMPY", a version
 * (1.0: a 2-byte header length; 2.0: 4 bytes, for headers of 64 KiB and
 * more), the little-endian length, then a Python dict literal
 * {'descr': [...], 'fortran_order': False, 'shape': (n,), } padded with
 * spaces and ended by '\n' so that the data starts at a multiple of 64
 * bytes; then the rows, packed.
 */
#include "table.h"

#include <stdlib.h>
#include <string.h>

static const char *const npy_code[] = {"<i4", "<i8", "<u4", "<f4"};
static const int col_size[] = {4, 8, 4, 4};

static int host_is_little(void)
{
    const uint16_t one = 1;
    unsigned char b;
    memcpy(&b, &one, 1);
    return b == 1;
}

/* v's bytes little-endian into out */
static void put_le(unsigned char *out, const table_value *v, int type)
{
    unsigned char b[8];
    int n = col_size[type], k;
    switch (type) {
    case COL_I32: memcpy(b, &v->i32, 4); break;
    case COL_I64: memcpy(b, &v->i64, 8); break;
    case COL_U32: memcpy(b, &v->u32, 4); break;
    default: memcpy(b, &v->f32, 4); break;
    }
    for (k = 0; k < n; k++)
        out[k] = host_is_little() ? b[k] : b[n - 1 - k];
}

static int npy_header(table *t, const char *const *names, const table_field *fields,
                      int nfields, long long rows)
{
    size_t cap = 64, len = 0, k, pad;
    char *h;
    int c, rc, covered = 0;
    unsigned char pre[12];
    int nf = fields ? nfields : t->ncols;
    for (c = 0; c < nf; c++) {
        const char *nm = fields ? fields[c].name : names[c];
        const char *shape = fields ? fields[c].shape : "";
        if (strpbrk(nm, "'\\\n") != NULL || strpbrk(shape, "'\\\n") != NULL)
            return 1;
        if (fields && (fields[c].type != t->types[covered] || fields[c].count < 1))
            return 1;
        covered += fields ? fields[c].count : 1;
        if (covered > t->ncols)
            return 1;
        cap += strlen(nm) + strlen(shape) + 20;
    }
    if (covered != t->ncols)
        return 1;
    cap += 128;
    h = malloc(cap);
    if (h == NULL)
        return 1;
    len += (size_t)sprintf(h + len, "{'descr': [");
    for (c = 0; c < nf; c++) {
        const char *nm = fields ? fields[c].name : names[c];
        const char *shape = fields ? fields[c].shape : "";
        int type = fields ? fields[c].type : t->types[c];
        len += (size_t)sprintf(h + len, "%s('%s', '%s'%s%s)", c ? ", " : "", nm,
                               npy_code[type], shape[0] ? ", " : "", shape);
    }
    len += (size_t)sprintf(h + len, "], 'fortran_order': False, 'shape': (%lld,), }", rows);
    /* version 1.0 if the padded header fits a 2-byte length, else 2.0 */
    {
        size_t pre_len = 10;
        pad = (64 - (pre_len + len + 1) % 64) % 64;
        if (len + pad + 1 > 65535) {
            pre_len = 12;
            pad = (64 - (pre_len + len + 1) % 64) % 64;
        }
        k = len + pad + 1; /* the header's length after the prefix */
        memcpy(pre, "\x93NUMPY", 6);
        pre[6] = pre_len == 10 ? 1 : 2;
        pre[7] = 0;
        pre[8] = (unsigned char)(k & 0xff);
        pre[9] = (unsigned char)((k >> 8) & 0xff);
        pre[10] = (unsigned char)((k >> 16) & 0xff);
        pre[11] = (unsigned char)((k >> 24) & 0xff);
        rc = fwrite(pre, 1, pre_len, t->f) != pre_len || fwrite(h, 1, len, t->f) != len;
    }
    for (k = 0; k < pad && !rc; k++)
        rc = fputc(' ', t->f) == EOF;
    if (!rc)
        rc = fputc('\n', t->f) == EOF;
    free(h);
    return rc;
}

int table_begin(table *t, FILE *f, int npy, int ncols, const char *const *names,
                const int *types, const table_field *fields, int nfields,
                long long rows)
{
    int c;
    t->f = f;
    t->npy = npy;
    t->ncols = ncols;
    t->types = types;
    t->rows_left = rows;
    if (npy)
        return npy_header(t, names, fields, nfields, rows);
    for (c = 0; c < ncols; c++)
        if (fprintf(f, "%s%s", c ? "," : "", names[c]) < 0)
            return 1;
    return fputc('\n', f) == EOF;
}

int table_row(table *t, const table_value *v)
{
    int c;
    if (t->npy) {
        unsigned char b[8];
        for (c = 0; c < t->ncols; c++) {
            put_le(b, &v[c], t->types[c]);
            if (fwrite(b, 1, (size_t)col_size[t->types[c]], t->f) != (size_t)col_size[t->types[c]])
                return 1;
        }
        t->rows_left--;
        return 0;
    }
    for (c = 0; c < t->ncols; c++) {
        const char *sep = c ? "," : "";
        int r;
        switch (t->types[c]) {
        case COL_I32: r = fprintf(t->f, "%s%ld", sep, (long)v[c].i32); break;
        case COL_I64: r = fprintf(t->f, "%s%lld", sep, (long long)v[c].i64); break;
        case COL_U32: r = fprintf(t->f, "%s%lu", sep, (unsigned long)v[c].u32); break;
        default: r = fprintf(t->f, "%s%.9g", sep, (double)v[c].f32); break;
        }
        if (r < 0)
            return 1;
    }
    return fputc('\n', t->f) == EOF;
}

int table_end(table *t)
{
    if (t->npy && t->rows_left != 0)
        return 1;
    return ferror(t->f) != 0;
}
