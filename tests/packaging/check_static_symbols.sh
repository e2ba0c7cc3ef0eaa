#!/bin/sh
# tests/packaging/check_static_symbols.sh ARCHIVE MAP [INTERNAL] - the
# global symbols ARCHIVE (libzerotwo.a) defines must be exactly the
# global symbols of the version script MAP (every node), as for the shared
# library: the internal zt_* helpers are local, so a static link cannot
# clash with a program's own names, and no zt_* symbol is left undefined
# (each is resolved inside the archive).  With INTERNAL (the uninstalled
# archive with the helpers global) it also checks that every helper
# INTERNAL defines is still in ARCHIVE, as a local symbol.
set -u
[ $# -eq 2 ] || [ $# -eq 3 ] || { echo "usage: $0 ARCHIVE MAP [INTERNAL]" >&2; exit 2; }
archive=$1 map=$2 internal=${3:-}
command -v nm >/dev/null 2>&1 || { echo "FAIL: nm (binutils) is not installed"; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/zt-static.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM

sh "$(dirname "$0")/../../abi/map_symbols.sh" "$map" > "$tmp/map" || exit 2
[ -s "$tmp/map" ] || { echo "FAIL: $map lists no symbol"; exit 1; }
# nm -P: "NAME TYPE VALUE SIZE"; member headers end in "[member]:" or ":".
globals() { nm -P -g --defined-only "$1" | awk 'NF >= 2 && $1 !~ /:$/ { print $1 }' | sort -u; }
nm -P -g --defined-only "$archive" > /dev/null || { echo "FAIL: nm $archive"; exit 1; }
globals "$archive" > "$tmp/lib"

status=0
for s in $(comm -23 "$tmp/lib" "$tmp/map"); do
    echo "FAIL: $archive defines $s as a global symbol; $map does not list it"
    status=1
done
for s in $(comm -13 "$tmp/lib" "$tmp/map"); do
    echo "FAIL: $map lists $s, which $archive does not define"
    status=1
done
for s in $(nm -P -u "$archive" | awk '$1 ~ /^zt_/ { print $1 }' | sort -u); do
    echo "FAIL: $archive leaves $s undefined"
    status=1
done
hidden=0
if [ -n "$internal" ]; then
    nm -P --defined-only "$archive" | awk '$2 ~ /^[a-z]$/ { print $1 }' | sort -u > "$tmp/local"
    for s in $(globals "$internal" | comm -23 - "$tmp/map"); do
        if grep -qx "$s" "$tmp/local"; then
            hidden=$((hidden + 1))
        else
            echo "FAIL: $internal defines $s, which $archive has neither global nor local"
            status=1
        fi
    done
fi
[ $status -eq 0 ] && echo "static symbols: $archive defines exactly the $(wc -l < "$tmp/map") symbols of $map as global${internal:+; $hidden internal helpers are local}"
exit $status
