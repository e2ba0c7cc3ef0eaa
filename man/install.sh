#!/bin/sh
# man/install.sh MANDIR PAGE... - install each page into MANDIR/manN/
# (N from its suffix) and, for every other name of its NAME section, a
# symlink NAME.N -> the page, so that "man zt_get_2d" finds zt_get_1d.3.
set -eu
[ $# -ge 2 ] || { echo "usage: $0 MANDIR PAGE..." >&2; exit 2; }
mandir=$1
shift
here=$(dirname "$0")
for page in "$@"; do
    base=${page##*/}
    sec=${base##*.}
    install -d "$mandir/man$sec"
    install -m 644 "$page" "$mandir/man$sec/$base"
done
sh "$here/names.sh" "$@" | while read -r page name; do
    base=${page##*/}
    sec=${base##*.}
    [ "$name.$sec" = "$base" ] && continue
    ln -sf "$base" "$mandir/man$sec/$name.$sec"
done
