#!/bin/sh
# man/check_names.sh MAP PAGE... - every global symbol of the version
# script MAP must be named by a .Nm of some page's NAME section, and every
# zt_ name in a NAME section must be a symbol of MAP (no stale pages).
set -u
[ $# -ge 2 ] || { echo "usage: $0 MAP PAGE..." >&2; exit 2; }
map=$1
shift
here=$(dirname "$0")
tmp=$(mktemp -d "${TMPDIR:-/tmp}/zt-names.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM

sh "$here/../abi/map_symbols.sh" "$map" | sort -u > "$tmp/map"
sh "$here/names.sh" "$@" | awk '{ print $2 }' | sort -u > "$tmp/names"

status=0
[ -s "$tmp/map" ] || { echo "FAIL: no global symbol in $map"; exit 1; }
for sym in $(comm -23 "$tmp/map" "$tmp/names"); do
    echo "FAIL: $sym is exported but no page names it in .Nm"
    status=1
done
for name in $(comm -13 "$tmp/map" "$tmp/names" | grep '^zt_'); do
    echo "FAIL: a page names $name in .Nm, but it is not exported"
    status=1
done
[ $status -eq 0 ] && echo "names: all $(wc -l < "$tmp/map") exported symbols have a page"
exit $status
