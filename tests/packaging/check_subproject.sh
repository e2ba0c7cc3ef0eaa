#!/bin/sh
# tests/packaging/check_subproject.sh - zerotwo as a meson subproject of a
# small C-only parent (CI; make check-subproject).  The parent gets it
# with the wrap file of the README (its [provide] line) over a directory
# that is this source tree, built twice:
#   default_library=static, dependency('zerotwo', version : '>=1.0',
#     fallback : 'zerotwo'): the program links libzerotwo.a (no NEEDED
#     libzerotwo.so), defines zt_fill_1d itself (an internal helper's
#     name) and runs;
#   default_library=shared, dependency('zerotwo', version : '>=1.0') found
#     through the wrap file alone: the program needs libzerotwo.so.1, runs.
# (--force-fallback-for=zerotwo: an installed zerotwo is not taken instead.)
# Each time: the parent's tests are its own only, no C++ compiler, no
# OpenEXR/libpng/python3/abidw probe, no -Werror, and meson install puts
# there the library, its headers and zerotwo.pc and nothing else of
# zerotwo's (no tools, man pages, CMake files, docs).
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/zt-subproject.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: subproject: $*" >&2; exit 1; }
version=$(sed -n "s/^  version : '\([0-9.]*\)',$/\1/p" "$root/meson.build")
[ -n "$version" ] || fail "no version in meson.build"

mkdir -p "$tmp/parent/subprojects"
ln -s "$root" "$tmp/parent/subprojects/zerotwo"
# The wrap file exactly as the README gives it (its ```ini block).
awk '/^```ini$/ { on = 1; next } on && /^```$/ { exit } on { print }' "$root/README.md" \
    > "$tmp/parent/subprojects/zerotwo.wrap"
grep -q '^zerotwo = zerotwo_dep$' "$tmp/parent/subprojects/zerotwo.wrap" ||
    fail "the README's wrap file (its \`\`\`ini block) has no [provide] line zerotwo = zerotwo_dep"
cat > "$tmp/parent/consumer.c" <<'C'
#include <stdio.h>
#include <zerotwo.h>
#ifdef OWN_HELPER
/* The parent's own function, under the name of a zerotwo internal. */
int zt_fill_1d(void);
int zt_fill_1d(void) { return 7; }
#endif
int main(void)
{
    zt_options o;
    zt_sampler *s;
    zt_float2 p;
    zt_options_init(&o);
    o.samples_per_pixel = 4;
    if (zt_version() != ZT_VERSION_NUMBER || zt_sampler_create(&o, &s) != ZT_OK)
        return 1;
    zt_start_pixel(s, 1, 2);
    p = zt_get_2d(s);
    zt_sampler_destroy(s);
#ifdef OWN_HELPER
    if (zt_fill_1d() != 7)
        return 2;
#endif
    printf("consumer: zerotwo %s: %g %g\n", zt_version_string(), p.x, p.y);
    return !(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
}
C

build() { # kind fallback-kwarg c_args
    kind=$1 fb=$2 args=$3
    cat > "$tmp/parent/meson.build" <<MESON
project('parent', 'c')
zt = dependency('zerotwo', version : '>=1.0'$fb)
exe = executable('consumer', 'consumer.c', dependencies : zt, c_args : [$args],
  install : true)
test('consumer', exe)
MESON
    b="$tmp/build-$kind"
    meson setup "$b" "$tmp/parent" -Ddefault_library="$kind" --prefix=/usr --libdir=lib \
        --force-fallback-for=zerotwo \
        > "$tmp/setup-$kind.log" 2>&1 || { cat "$tmp/setup-$kind.log"; fail "$kind: meson setup"; }
    meson compile -C "$b" > "$tmp/compile-$kind.log" 2>&1 ||
        { tail -n 30 "$tmp/compile-$kind.log"; fail "$kind: meson compile"; }
    grep -q "Executing subproject zerotwo" "$tmp/setup-$kind.log" ||
        fail "$kind: zerotwo was not used as a subproject"
    if grep -E 'zerotwo\| .*(OpenEXR|libpng|python3|abidw|C\+\+ compiler)' "$tmp/setup-$kind.log"; then
        fail "$kind: the subproject probes what only its own build needs"
    fi
    if grep -q -- '-Werror' "$b/compile_commands.json"; then
        fail "$kind: -Werror in a consumer's build"
    fi
    if grep -q '"c++\|"g++\|clang++' "$b/compile_commands.json" ||
       grep -q '^cpp_std\|C++ compiler' "$tmp/setup-$kind.log"; then
        fail "$kind: C++ enabled in a C-only parent"
    fi
    tests=$(meson test -C "$b" --list 2>/dev/null | grep -v "^$\|^ninja:" | tr "\n" " ")
    [ "$tests" = "consumer " ] || fail "$kind: the parent's tests are \"$tests\", not only its own"
    meson test -C "$b" --print-errorlogs > "$tmp/test-$kind.log" 2>&1 ||
        { cat "$tmp/test-$kind.log"; fail "$kind: the consumer fails"; }
    "$b/consumer"
    meson install -C "$b" --destdir "$tmp/dest-$kind" > /dev/null
    (cd "$tmp/dest-$kind/usr" && find . ! -type d | sort) > "$tmp/installed-$kind"
}

build static ", fallback : 'zerotwo'" "'-DOWN_HELPER'"
if readelf -d "$tmp/build-static/consumer" | grep -q 'NEEDED.*libzerotwo'; then
    fail "static: the consumer needs libzerotwo.so"
fi
printf '%s\n' ./bin/consumer ./include/zerotwo.h ./include/zerotwo.hpp \
    ./lib/libzerotwo.a ./lib/pkgconfig/zerotwo.pc > "$tmp/want-static"
diff "$tmp/want-static" "$tmp/installed-static" ||
    fail "static: meson install should put there exactly the files on the left"
echo "subproject, default_library=static: links libzerotwo.a (its own zt_fill_1d kept), runs; installs the library, headers and .pc only"

build shared "" ""
readelf -d "$tmp/build-shared/consumer" | grep -q 'NEEDED.*libzerotwo.so.1' ||
    fail "shared: the consumer does not need libzerotwo.so.1"
printf '%s\n' ./bin/consumer ./include/zerotwo.h ./include/zerotwo.hpp \
    ./lib/libzerotwo.so ./lib/libzerotwo.so.1 "./lib/libzerotwo.so.$version" \
    ./lib/pkgconfig/zerotwo.pc > "$tmp/want-shared"
diff "$tmp/want-shared" "$tmp/installed-shared" ||
    fail "shared: meson install should put there exactly the files on the left"
echo "subproject, default_library=shared: found through the wrap file, needs libzerotwo.so.1, runs; installs the library, headers and .pc only"
