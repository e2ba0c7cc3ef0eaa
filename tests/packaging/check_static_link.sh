#!/bin/sh
# tests/packaging/check_static_link.sh CC INCDIR ARCHIVE INTERNAL MAP OUTDIR
# - a program that defines, for its own use, a function under the name of
# every internal helper of the library (the global symbols of INTERNAL
# that MAP does not export: zt_fill_1d, zt_options_read, ...) links
# statically against ARCHIVE (libzerotwo.a), with the public calls, and
# runs: a static link cannot clash with a user's names.  Against an
# archive that still exports its helpers the link fails ("multiple
# definition").  CC may hold several words.
set -u
[ $# -eq 6 ] || { echo "usage: $0 CC INCDIR ARCHIVE INTERNAL MAP OUTDIR" >&2; exit 2; }
cc=$1 inc=$2 archive=$3 internal=$4 map=$5 out=$6
mkdir -p "$out" || exit 2
sh "$(dirname "$0")/../../abi/map_symbols.sh" "$map" > "$out/public" || exit 2
nm -P -g --defined-only "$internal" | awk 'NF >= 2 && $1 !~ /:$/ { print $1 }' |
    sort -u | comm -23 - "$out/public" > "$out/helpers"
[ -s "$out/helpers" ] || { echo "FAIL: $internal has no internal helper to shadow"; exit 1; }
{
    echo '#include <zerotwo.h>'
    echo '/* The names of the library'"'"'s internal helpers, as the user'"'"'s own. */'
    awk '{ printf "int %s(void);\nint %s(void) { return %d; }\n", $1, $1, NR }' "$out/helpers"
    echo 'int main(void)'
    echo '{'
    echo '    zt_sampler *s;'
    echo '    zt_float2 p[4];'
    echo '    int sum = 0;'
    awk '{ printf "    sum += %s();\n", $1 }' "$out/helpers"
    echo "    if (sum != $(awk 'END { print NR * (NR + 1) / 2 }' "$out/helpers")) return 1;"
    echo '    if (zt_sampler_create(NULL, &s) != ZT_OK || zt_start_pixel(s, 3, 4) != ZT_OK) return 2;'
    echo '    p[0] = zt_get_2d(s);'
    echo '    zt_sampler_destroy(s);'
    echo '    if (!(p[0].x >= 0 && p[0].x < 1)) return 3;'
    echo '    if (zt_sobol02(4, 0, 0, p) != ZT_OK || p[1].x != 0.5f) return 4;'
    echo '    return 0;'
    echo '}'
} > "$out/shadow.c"
# shellcheck disable=SC2086
$cc -std=c99 -Wall -Wextra -Werror -I"$inc" "$out/shadow.c" "$archive" -o "$out/shadow" \
    > "$out/link.log" 2>&1 || { echo "FAIL: a program defining the helpers' names does not link against $archive:"; head -n 5 "$out/link.log"; exit 1; }
"$out/shadow" || { echo "FAIL: the statically linked program exits with status $?"; exit 1; }
echo "static link: $(wc -l < "$out/helpers") helper names defined by the program, linked against $archive, runs"
