/*
 * tools/table.h - a table of typed columns written row by row, as CSV
 * (a header line, then one line a row) or as a NumPy .npy file (one
 * structured array: a named field per column, little-endian, packed),
 * so that every value goes out exactly: floats with %.9g, which reads
 * back to the same float, integers in full.  libc only.
 */
#ifndef ZT_TOOLS_TABLE_H
#define ZT_TOOLS_TABLE_H

#include <stdint.h>
#include <stdio.h>

enum { COL_I32, COL_I64, COL_U32, COL_F32 };

typedef union table_value {
    int32_t i32;
    int64_t i64;
    uint32_t u32;
    float f32;
} table_value;

/* A .npy field: `count` consecutive columns of one type under one name,
   shape "" for a single column or a NumPy shape such as "(4, 2)" whose
   product is count. */
typedef struct table_field {
    const char *name;
    int type, count;
    const char *shape;
} table_field;

typedef struct table {
    FILE *f;
    int npy;            /* 1: .npy, 0: CSV */
    int ncols;
    const int *types;   /* COL_* per column */
    long long rows_left; /* .npy: rows promised in the header */
} table;

/* Start a table of ncols columns names[k] of types[k] on f (names and
   types must outlive the table).  npy: rows is the number of rows that
   will be written (the .npy header holds the shape), and fields[0 ..
   nfields-1] group the columns into the structured array's fields
   (fields NULL: one field a column, named as in the CSV).  Returns 0, or
   1 if a name cannot go into a .npy header (a quote or backslash), the
   fields do not cover the columns, or the header cannot be written. */
int table_begin(table *t, FILE *f, int npy, int ncols, const char *const *names,
                const int *types, const table_field *fields, int nfields,
                long long rows);
/* One row of ncols values.  Returns 0, or 1 on a write error. */
int table_row(table *t, const table_value *v);
/* 0 if every row promised was written and f has no error, else 1. */
int table_end(table *t);

#endif /* ZT_TOOLS_TABLE_H */
