/* cli.h - the number parsing both tools' option readers share. */
#ifndef ZT_TOOLS_CLI_H
#define ZT_TOOLS_CLI_H

#include <errno.h>
#include <stdint.h>
#include <stdlib.h>

/* A whole decimal number in [lo, hi] into *out; 0 (and *out untouched)
 * for anything else: empty, trailing text, out of range. */
static inline int parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (errno != 0 || end == s || *end != '\0' || v < lo || v > hi)
        return 0;
    *out = v;
    return 1;
}

/* A whole unsigned 64-bit number (decimal, 0x hex or 0 octal). */
static inline int parse_u64(const char *s, uint64_t *out)
{
    char *end;
    unsigned long long v;
    if (*s == '-' || *s == '\0')
        return 0;
    errno = 0;
    v = strtoull(s, &end, 0);
    if (errno != 0 || *end != '\0')
        return 0;
    *out = (uint64_t)v;
    return 1;
}

#endif
