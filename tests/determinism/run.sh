#!/bin/sh
# tests/determinism/run.sh [SCRATCH] - the same bits from every build.
#
# Builds the library 8 ways: {make, meson} x {gcc, clang} x {-O0, -O2},
# each in its own scratch directory under SCRATCH (default: a fresh
# directory under /tmp, removed afterwards), links tests/determinism/
# digest.c against each (compiled by the same compiler at the same level),
# and requires the eight outputs to be identical.  It also checks that
# every library compile line has -ffp-contract=off and none has
# -ffast-math.  Prints the matrix; exit 1 on any difference.
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
keep=0
if [ $# -gt 0 ]; then scratch=$1; keep=1; mkdir -p "$scratch"
else scratch=$(mktemp -d "${TMPDIR:-/tmp}/zt-determinism.XXXXXX"); fi
fail=0
ref=""
note() { printf '%s\n' "$*"; }

digest_of() { # name cc opt libdir
    name=$1 cc=$2 opt=$3 lib=$4
    "$cc" -std=c99 -Wall -Wextra -Wpedantic -Werror -ffp-contract=off $opt \
        -I"$root/include" "$root/tests/determinism/digest.c" "$lib" -lm \
        -o "$scratch/digest-$name" || return 1
    "$scratch/digest-$name" > "$scratch/out-$name" || return 1
}

compare() { # name
    name=$1
    sum=$(tail -n 1 "$scratch/out-$name" | awk '{print $2}')
    if [ -z "$ref" ]; then
        ref=$name
        note "  $name: $sum (reference)"
    elif cmp -s "$scratch/out-$ref" "$scratch/out-$name"; then
        note "  $name: $sum (same bits)"
    else
        note "  $name: $sum DIFFERS from $ref:"
        diff "$scratch/out-$ref" "$scratch/out-$name" | sed 's/^/    /'
        fail=1
    fi
}

flags_ok() { # name file-with-compile-lines
    if ! grep -q -- '-ffp-contract=off' "$2"; then
        note "  $1: library compiled without -ffp-contract=off"; fail=1
    fi
    if grep -q -- '-ffast-math\|-Ofast\|-ffp-contract=fast\|-march=native' "$2"; then
        note "  $1: library compiled with a value-changing flag"; fail=1
    fi
}

note "determinism: make/meson x gcc/clang x -O0/-O2 (scratch $scratch)"
for cc in gcc clang; do
    command -v $cc >/dev/null 2>&1 || { note "  $cc not found"; fail=1; continue; }
    for opt in -O0 -O2; do
        # make: the top Makefile, OPT as the level, its own build dir.
        name=make-$cc$opt
        b="$scratch/$name"
        if make -s -C "$root" B="$b" CC="$cc" OPT="$opt" "$b/libzerotwo.a" \
                > "$scratch/log-$name" 2>&1 &&
           make -n -B -C "$root" B="$b" CC="$cc" OPT="$opt" "$b/libzerotwo.a" \
                > "$scratch/cmd-$name" 2>&1 &&
           digest_of "$name" "$cc" "$opt" "$b/libzerotwo.a"; then
            flags_ok "$name" "$scratch/cmd-$name"
            compare "$name"
        else
            note "  $name: build or run failed:"; tail -n 20 "$scratch/log-$name"; fail=1
        fi
        # meson: plain build type, the level as c_args.
        name=meson-$cc$opt
        b="$scratch/$name"
        if CC=$cc meson setup "$b" "$root" --buildtype=plain -Dc_args="$opt -g" \
                > "$scratch/log-$name" 2>&1 &&
           ninja -C "$b" libzerotwo.a >> "$scratch/log-$name" 2>&1 &&
           digest_of "$name" "$cc" "$opt" "$b/libzerotwo.a"; then
            flags_ok "$name" "$b/compile_commands.json"
            compare "$name"
        else
            note "  $name: build or run failed:"; tail -n 20 "$scratch/log-$name"; fail=1
        fi
    done
done
if [ "$fail" -eq 0 ]; then
    note "determinism: 8 builds, identical bits"
else
    note "determinism: FAILED"
fi
[ "$keep" -eq 1 ] || rm -rf "$scratch"
exit $fail
