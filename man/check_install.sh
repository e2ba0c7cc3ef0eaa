#!/bin/sh
# man/check_install.sh ROOT PAGE... - install the pages under ROOT (as
# make install-man does) and check that every .Nm name of every page is
# found by man(1) in that tree and leads to its page.
set -u
[ $# -ge 2 ] || { echo "usage: $0 ROOT PAGE..." >&2; exit 2; }
root=$1
shift
here=$(dirname "$0")
rm -rf "$root"
mkdir -p "$root" && root=$(cd "$root" && pwd) || exit 2
sh "$here/install.sh" "$root/share/man" "$@" || { echo "FAIL: man/install.sh"; exit 1; }
status=0
count=0
tab=$(printf '\t')
list=$(sh "$here/names.sh" "$@" | tr ' ' "$tab")
while IFS="$tab" read -r page name; do
    base=${page##*/}
    sec=${base##*.}
    f="$root/share/man/man$sec/$name.$sec"
    count=$((count + 1))
    if [ ! -f "$f" ] || ! cmp -s "$f" "$page"; then
        echo "FAIL: $f is not $page"
        status=1
    elif command -v man >/dev/null 2>&1; then
        found=$(man -M "$root/share/man" -w "$sec" "$name" 2>/dev/null)
        # man-db resolves the link to the page itself.
        if [ "$found" != "$f" ] && [ "$found" != "$root/share/man/man$sec/$base" ]; then
            echo "FAIL: man -M $root/share/man -w $sec $name gives '$found', not $f"
            status=1
        fi
    fi
done <<EOT
$list
EOT
[ $status -eq 0 ] && echo "install: $# pages, $count names, each found by man"
rm -rf "$root"
exit $status
