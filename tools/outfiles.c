/* tools/outfiles.c - write under temporary names, rename on success. */
#define _POSIX_C_SOURCE 200112L

#include "outfiles.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

void outfiles_init(outfiles *o)
{
    o->n = 0;
}

const char *outfiles_add(outfiles *o, const char *path)
{
    int len;
    if (o->n >= OUTFILES_MAX || strlen(path) >= OUTFILES_PATH)
        return NULL;
    len = snprintf(o->tmp[o->n], OUTFILES_PATH, "%s.tmp-%ld", path, (long)getpid());
    if (len < 0 || len >= OUTFILES_PATH)
        return NULL;
    strcpy(o->final[o->n], path);
    return o->tmp[o->n++];
}

int outfiles_commit(outfiles *o, char *err, size_t err_size)
{
    int k;
    /* what rename can refuse in a directory we could write to: a
       directory in the way; checked for every file before any moves */
    for (k = 0; k < o->n; k++) {
        struct stat st;
        if (stat(o->final[k], &st) == 0 && S_ISDIR(st.st_mode)) {
            if (err != NULL && err_size > 0)
                snprintf(err, err_size, "%s: is a directory", o->final[k]);
            outfiles_abort(o);
            return 1;
        }
    }
    for (k = 0; k < o->n; k++)
        if (rename(o->tmp[k], o->final[k]) != 0) {
            int e = errno;
            if (err != NULL && err_size > 0)
                snprintf(err, err_size, "%s: cannot rename %s into place: %s",
                         o->final[k], o->tmp[k], strerror(e));
            for (; k < o->n; k++)
                remove(o->tmp[k]);
            o->n = 0;
            return 1;
        }
    o->n = 0;
    return 0;
}

void outfiles_abort(outfiles *o)
{
    int k;
    for (k = 0; k < o->n; k++)
        remove(o->tmp[k]);
    o->n = 0;
}

void outfiles_message(const outfiles *o, char *msg, size_t msg_size)
{
    int k;
    for (k = 0; k < o->n; k++) {
        char *at = strstr(msg, o->tmp[k]);
        size_t lt = strlen(o->tmp[k]), lf = strlen(o->final[k]);
        if (at == NULL)
            continue;
        /* the final name is shorter: shift the rest left */
        memmove(at + lf, at + lt, strlen(at + lt) + 1);
        memcpy(at, o->final[k], lf);
    }
    (void)msg_size;
}
