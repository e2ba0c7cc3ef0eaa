#!/bin/sh
# abi/check_abi.sh [--skip-missing] BASELINE LIB INCLUDEDIR - compare LIB's
# ABI (from its DWARF, public types only) with the committed abidw
# baseline; any difference, compatible or not, fails.  With
# --skip-missing a machine without abidiff (abigail-tools) passes with a
# message instead; without it, a missing abidiff fails.
#
# On a deliberate, compatible change (a new function, a field appended to
# zt_options) refresh the baseline: make abi-baseline (see man/README.md).
set -u
skip=0
if [ "${1:-}" = --skip-missing ]; then
    skip=1
    shift
fi
[ $# -eq 3 ] || { echo "usage: $0 [--skip-missing] BASELINE LIB INCLUDEDIR" >&2; exit 2; }
baseline=$1 lib=$2 inc=$3
if ! command -v abidiff >/dev/null 2>&1; then
    if [ $skip -eq 1 ]; then
        echo "SKIP: abidiff not found (install abigail-tools); ABI not compared"
        exit 0
    fi
    echo "FAIL: abidiff not found (install abigail-tools)"
    exit 1
fi
out=$(abidiff --no-show-locs --headers-dir2 "$inc" --drop-private-types \
      "$baseline" "$lib" 2>&1)
rc=$?
if [ $rc -ne 0 ]; then
    echo "$out"
    echo "FAIL: abidiff $baseline $lib: status $rc (1 error, 2 usage, 4 ABI change, 8 incompatible change)"
    exit 1
fi
echo "abi: $lib matches $baseline"
