/*
 * tools/outfiles.h - a tool's output files, all or none: each is written
 * under a temporary name beside it (NAME.tmp-PID) and renamed to NAME
 * only when every file of the set was written, so a failure leaves no
 * half-written or stale mix behind.
 *
 *   outfiles o;  outfiles_init(&o);
 *   tmp = outfiles_add(&o, "a.png");      write tmp ...
 *   outfiles_commit(&o, err, n)           or outfiles_abort(&o)
 */
#ifndef ZT_TOOLS_OUTFILES_H
#define ZT_TOOLS_OUTFILES_H

#include <stddef.h>

#define OUTFILES_MAX 8
#define OUTFILES_PATH 4096

typedef struct outfiles {
    int n;
    char final[OUTFILES_MAX][OUTFILES_PATH];
    char tmp[OUTFILES_MAX][OUTFILES_PATH];
} outfiles;

void outfiles_init(outfiles *o);
/* The temporary name to write `path` under; NULL if the set is full or
   the name too long. */
const char *outfiles_add(outfiles *o, const char *path);
/* Rename every temporary file to its name; 0 on success.  On failure
   the files not yet renamed are removed and err gets a sentence; a
   directory in the way of any of them is found before anything moves. */
int outfiles_commit(outfiles *o, char *err, size_t err_size);
/* Put the final names in place of the temporary ones in msg (a message
   about a temporary file names the file the user asked for). */
void outfiles_message(const outfiles *o, char *msg, size_t msg_size);
/* Remove every temporary file (those that exist). */
void outfiles_abort(outfiles *o);

#endif /* ZT_TOOLS_OUTFILES_H */
