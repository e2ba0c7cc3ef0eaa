#!/bin/sh
# abi/check_symbols.sh LIB MAP - the dynamic symbols LIB defines
# (nm -D --defined-only) must be exactly the global symbols of the version
# script MAP, each with the version node that lists it as its default
# version (sym@@ZEROTWO_1.0), and MAP must hide everything else.
set -u
[ $# -eq 2 ] || { echo "usage: $0 LIB MAP" >&2; exit 2; }
lib=$1 map=$2
command -v nm >/dev/null 2>&1 || { echo "FAIL: nm (binutils) is not installed"; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/zt-symbols.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM

grep -q 'local:[ \t]*\*[ \t]*;' "$map" || { echo "FAIL: $map does not hide the rest (local: *;)"; exit 1; }
# "symbol@@node" for every global of every node of the map.
sh "$(dirname "$0")/map_symbols.sh" -v "$map" > "$tmp/map" || exit 2

# "ADDR TYPE NAME@@VERSION"; a version node itself is an absolute (A) symbol.
nm -D --defined-only "$lib" > "$tmp/nm" || { echo "FAIL: nm -D $lib"; exit 1; }
awk '$2 != "A" { print $3 }' "$tmp/nm" | sort > "$tmp/lib"

status=0
for s in $(comm -23 "$tmp/lib" "$tmp/map"); do
    echo "FAIL: $lib exports $s, which $map does not list (with that version)"
    status=1
done
for s in $(comm -13 "$tmp/lib" "$tmp/map"); do
    echo "FAIL: $map lists $s, which $lib does not export"
    status=1
done
[ -s "$tmp/map" ] || { echo "FAIL: $map lists no symbol"; status=1; }
[ $status -eq 0 ] && echo "symbols: $lib exports exactly the $(wc -l < "$tmp/map") symbols of $map, with their versions"
exit $status
