#!/bin/sh
# man/check_example.sh PAGE OUTDIR CC INCDIR LIBDIR - the program in the
# EXAMPLES section of PAGE (its first literal display) must compile as
# C99 with warnings as errors against INCDIR/zerotwo.h, link against the
# shared library in LIBDIR, and run with exit status 0.
set -u
[ $# -eq 5 ] || { echo "usage: $0 PAGE OUTDIR CC INCDIR LIBDIR" >&2; exit 2; }
page=$1 out=$2 cc=$3 inc=$4 libdir=$5
mkdir -p "$out" || exit 2
src="$out/example.c"
awk '/^\.Sh / { ex = ($0 == ".Sh EXAMPLES"); next }
     ex && /^\.Bd -literal/ { lit = 1; next }
     lit && /^\.Ed/ { exit }
     lit { print }' "$page" |
    sed -e 's/\\e/\\/g' -e 's/\\&//g' -e 's/\\-/-/g' > "$src"
grep -q 'int main' "$src" || { echo "FAIL: no program in the EXAMPLES of $page"; exit 1; }
# $cc may hold several words (ccache gcc).
$cc -std=c99 -Wall -Wextra -Wpedantic -Werror -I"$inc" "$src" \
    -o "$out/example" -L"$libdir" -lzerotwo || { echo "FAIL: the example of $page does not build"; exit 1; }
LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$out/example" ||
    { echo "FAIL: the example of $page exits with status $?"; exit 1; }
