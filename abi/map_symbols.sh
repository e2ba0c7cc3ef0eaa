#!/bin/sh
# abi/map_symbols.sh [-v] MAP - the global symbols of the version script
# MAP, one a line, sorted; with -v as "symbol@@NODE" (the node that lists
# it).  Handles several nodes (ZEROTWO_1.1 { global: ...; } ZEROTWO_1.0;).
set -u
ver=0
if [ "${1:-}" = -v ]; then
    ver=1
    shift
fi
[ $# -eq 1 ] || { echo "usage: $0 [-v] MAP" >&2; exit 2; }
awk -v ver=$ver '
    { sub(/#.*/, "") }
    /^[ \t]*[A-Za-z_][A-Za-z0-9_.]*[ \t]*\{/ { node = $1; sub(/\{.*/, "", node); glob = 0; next }
    /global:/ { glob = 1; sub(/.*global:/, "") }
    /local:/ { glob = 0; next }
    /^[ \t]*\}/ { glob = 0; node = ""; next }
    glob && node != "" {
        gsub(/[ \t;]/, "")
        if ($0 != "") print (ver ? $0 "@@" node : $0)
    }' "$1" | sort
