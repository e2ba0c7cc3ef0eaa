#!/bin/sh
# scripts/localize.sh OUT.o ARCHIVE - link every object of ARCHIVE into
# one relocatable object OUT.o (ld -r through $CC) and make its hidden
# symbols local (objcopy --localize-hidden).  The internal zt_* helpers
# are compiled with hidden visibility: after this they are resolved
# inside OUT.o and invisible to a program that links libzerotwo.a, as
# they are in libzerotwo.so.  Both build systems build both libraries
# from OUT.o.  CC may hold several words (ccache cc); OBJCOPY defaults to
# objcopy.
set -eu
[ $# -eq 2 ] || { echo "usage: $0 OUT.o ARCHIVE" >&2; exit 2; }
out=$1 archive=$2
: "${CC:=cc}" "${OBJCOPY:=objcopy}"
rm -f "$out"
# shellcheck disable=SC2086
$CC -r -nostdlib -o "$out.tmp" -Wl,--whole-archive "$archive" -Wl,--no-whole-archive
"$OBJCOPY" --localize-hidden "$out.tmp" "$out"
rm -f "$out.tmp"
