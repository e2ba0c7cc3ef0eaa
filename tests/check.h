/* check.h - the tests' one assertion: a message that says what was
 * expected, and the run continues so one failure shows the others.
 * main() returns check_report(): 0 when every check passed. */
#ifndef ZT_CHECK_H
#define ZT_CHECK_H

#include <stdio.h>
#include <stdint.h>
#include <string.h>

static int check_failures = 0;
static int check_count = 0;

#define CHECK(cond, ...)                                                  \
    do {                                                                  \
        ++check_count;                                                    \
        if (!(cond)) {                                                    \
            ++check_failures;                                             \
            fprintf(stderr, "%s:%d: expected %s: ", __FILE__, __LINE__, #cond); \
            fprintf(stderr, __VA_ARGS__);                                 \
            fputc('\n', stderr);                                          \
        }                                                                 \
    } while (0)

#define CHECK_STATUS(got, want)                                           \
    CHECK((got) == (want), "status %d (%s), wanted %d (%s)", (int)(got),  \
          zt_status_string(got), (int)(want), zt_status_string(want))

static inline uint32_t float_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static inline int check_report(const char *name)
{
    fprintf(stderr, "%s: %d checks, %d failed\n", name, check_count, check_failures);
    return check_failures != 0;
}

#endif
