#!/bin/sh
# scripts/uninstall.sh STAGE DESTDIR [DIR...] - make uninstall's remover.
# STAGE holds a scratch `make install DESTDIR=STAGE` with the same
# variables as the install to undo: every file and link under it is
# removed from DESTDIR (empty for a plain install), and then each DIR
# (zerotwo's own directories, without DESTDIR) if it is left empty.
# Directories other projects share (bin, lib, share/man/man3, ...) stay.
set -eu
[ $# -ge 2 ] || { echo "usage: $0 STAGE DESTDIR [DIR...]" >&2; exit 2; }
stage=$1 destdir=$2
shift 2
[ -d "$stage" ] || { echo "uninstall: no staged install in $stage" >&2; exit 1; }
n=0
for f in $(cd "$stage" && find . ! -type d | sed 's|^\.||' | sort); do
    if [ -e "$destdir$f" ] || [ -h "$destdir$f" ]; then
        rm -f "$destdir$f"
        echo "removed $destdir$f"
        n=$((n + 1))
    fi
done
for d in "$@"; do
    if [ -d "$destdir$d" ] && rmdir "$destdir$d" 2>/dev/null; then
        echo "removed $destdir$d/"
    fi
done
echo "uninstall: $n files and links removed"
