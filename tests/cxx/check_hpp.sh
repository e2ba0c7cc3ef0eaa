#!/bin/sh
# tests/cxx/check_hpp.sh OUTDIR ROOT LIBDIR [CXX...] - zerotwo.hpp with
# each C++ compiler (default: g++ clang++; a missing one is reported and
# skipped, at least one must be there), after checking that it calls every
# function of ROOT/lib/zerotwo.map (a new C function needs its wrapper):
#  1. tests/cxx/test_zerotwo_hpp.cpp built as C++11 and as C++17 with
#     -Wall -Wextra -Wpedantic -Werror against ROOT/include, linked with
#     the shared library in LIBDIR, run;
#  2. tests/cxx/inline_gets.cpp compiled at -O2 and its object code read:
#     each hpp_NAME wrapper may reference no function but zt_NAME; get_1d,
#     get_2d and sample_number must be a tail call (no call instruction,
#     at most 3 instructions), the others one call in at most 10.
# CXX may hold several words (ccache g++).
set -u
[ $# -ge 3 ] || { echo "usage: $0 OUTDIR ROOT LIBDIR [CXX...]" >&2; exit 2; }
out=$1 root=$2 libdir=$3
shift 3
[ $# -gt 0 ] || set -- g++ clang++
mkdir -p "$out" || exit 2
fail=0 ran=0

missing=""
for f in $(sh "$root/abi/map_symbols.sh" "$root/lib/zerotwo.map"); do
    grep -q "[^A-Za-z0-9_]$f(" "$root/include/zerotwo.hpp" || missing="$missing $f"
done
if [ -n "$missing" ]; then
    echo "FAIL: include/zerotwo.hpp does not call$missing (lib/zerotwo.map exports them)"
    fail=1
else
    echo "zerotwo.hpp calls each of the $(sh "$root/abi/map_symbols.sh" "$root/lib/zerotwo.map" | wc -l) functions of lib/zerotwo.map"
fi

inline_check() { # name object
    objdump -dr -C --no-show-raw-insn "$2" | awk -v who="$1" '
        /^[0-9a-f]+ <.*>:$/ {
            fn = $0; sub(/^[0-9a-f]+ </, "", fn); sub(/\(.*/, "", fn)
            if (fn !~ /^hpp_/) fn = ""
            next
        }
        fn == "" { next }
        /R_[A-Z0-9_]+[ \t]/ {                     # a relocation: what is referenced
            t = $NF; sub(/[-+]0x[0-9a-f]+$/, "", t); sub(/@.*/, "", t)
            refs[fn] = refs[fn] " " t; next
        }
        /^ *[0-9a-f]+:\t/ {                       # an instruction
            ins = $0; sub(/^ *[0-9a-f]+:\t/, "", ins)
            if (ins ~ /^(nop|data16|cs nop|xchg +%ax,%ax|int3)/) next
            n[fn]++
            if (ins ~ /^call/) calls[fn]++
            if (ins ~ /^jmp/) jmps[fn]++
        }
        END {
            bad = 0
            split("get_1d get_2d sample_number get_1d_array get_2d_array start_next_sample set_sample_number", names, " ")
            for (k in names) {
                f = "hpp_" names[k]; want = "zt_" names[k]
                if (!(f in n)) { printf "FAIL: %s: no %s in the object\n", who, f; bad = 1; continue }
                r = refs[f]; sub(/^ /, "", r)
                tail = (names[k] ~ /^(get_1d|get_2d|sample_number)$/)
                if (r != want) {
                    printf "FAIL: %s: %s references \"%s\", not only %s\n", who, f, r, want; bad = 1
                } else if (tail && (calls[f] > 0 || jmps[f] != 1 || n[f] > 3)) {
                    printf "FAIL: %s: %s is not a tail call to %s (%d instructions, %d calls)\n", who, f, want, n[f], calls[f]; bad = 1
                } else if (!tail && (calls[f] + jmps[f] != 1 || n[f] > 10)) {
                    printf "FAIL: %s: %s: %d instructions, %d calls/jumps, wanted one call of %s in <= 10\n", who, f, n[f], calls[f] + jmps[f], want; bad = 1
                }
            }
            exit bad
        }'
}

for cxx in "$@"; do
    # shellcheck disable=SC2086
    if ! command -v ${cxx%% *} >/dev/null 2>&1; then
        echo "SKIP: $cxx not found"
        continue
    fi
    ran=$((ran + 1))
    tag=$(echo "$cxx" | tr -c 'A-Za-z0-9+\n' '_')
    for std in c++11 c++17; do
        exe="$out/test_zerotwo_hpp-$tag-$std"
        # shellcheck disable=SC2086
        if ! $cxx -std=$std -Wall -Wextra -Wpedantic -Werror -O1 -I"$root/include" \
                "$root/tests/cxx/test_zerotwo_hpp.cpp" -o "$exe" -L"$libdir" -lzerotwo; then
            echo "FAIL: $cxx -std=$std: tests/cxx/test_zerotwo_hpp.cpp does not build"; fail=1; continue
        fi
        if LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$exe" > "$exe.log" 2>&1; then
            echo "$cxx -std=$std: $(tail -n 1 "$exe.log")"
        else
            echo "FAIL: $cxx -std=$std:"; cat "$exe.log"; fail=1
        fi
    done
    obj="$out/inline_gets-$tag.o"
    # shellcheck disable=SC2086
    if $cxx -std=c++11 -O2 -Wall -Wextra -Wpedantic -Werror -I"$root/include" \
            -c "$root/tests/cxx/inline_gets.cpp" -o "$obj"; then
        inline_check "$cxx -O2" "$obj" && echo "$cxx -O2: the gets are the C calls (tail calls), the rest one call each"
        [ $? -eq 0 ] || fail=1
    else
        echo "FAIL: $cxx: tests/cxx/inline_gets.cpp does not build"; fail=1
    fi
done
[ $ran -gt 0 ] || { echo "FAIL: none of the C++ compilers $* found"; fail=1; }
exit $fail
