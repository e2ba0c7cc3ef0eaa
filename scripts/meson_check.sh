#!/bin/sh
# scripts/meson_check.sh DIR - the meson build's whole test suite, as one
# entry of `make test`: set DIR up if it is not a meson build directory
# yet (`meson setup DIR`, the defaults), build it, run `meson test`.  On
# success prints meson's count; on failure its failing tests' logs.
set -u
[ $# -eq 1 ] || { echo "usage: $0 DIR" >&2; exit 2; }
dir=$1
if [ ! -f "$dir/build.ninja" ]; then
    meson setup "$dir" > /dev/null || { echo "FAIL: meson setup $dir"; exit 1; }
fi
meson compile -C "$dir" > "$dir/meson-check-compile.log" 2>&1 ||
    { tail -n 30 "$dir/meson-check-compile.log"; echo "FAIL: meson compile -C $dir"; exit 1; }
if meson test -C "$dir" --print-errorlogs > "$dir/meson-check-test.log" 2>&1; then
    echo "meson test -C $dir: $(awk '/^Ok:/ { print $2 }' "$dir/meson-check-test.log") tests passed"
else
    grep -v '^ *[0-9]*/[0-9]* .* OK ' "$dir/meson-check-test.log" | tail -n 60
    echo "FAIL: meson test -C $dir"
    exit 1
fi
