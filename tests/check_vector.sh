#!/bin/sh
# tests/check_vector.sh DRIVER VECTOR - rerun the pbrt-v3 harness call
# named on the vector's first line through DRIVER (pbrt3_stream) and
# compare the output with the rest of the file, byte for byte.  Files from
# pbrt-v3's clang build ("harness_clang") get --fallback-x-first.
driver=$1
vector=$2
head=$(head -n 1 "$vector")
args=${head#*args: }
case $head in *harness_clang*) args="$args --fallback-x-first" ;; esac
out=$(mktemp "${TMPDIR:-/tmp}/zt-vec.XXXXXX")
# shellcheck disable=SC2086
"$driver" $args > "$out" || { echo "driver failed: $driver $args"; rm -f "$out"; exit 1; }
if tail -n +2 "$vector" | cmp -s - "$out"; then
    rm -f "$out"
    exit 0
fi
echo "mismatch for $vector; regenerate the stream with: $driver $args"
tail -n +2 "$vector" | diff - "$out" | head -n 20
rm -f "$out"
exit 1
