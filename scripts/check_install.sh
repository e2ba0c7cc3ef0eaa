#!/bin/sh
# scripts/check_install.sh - the installed trees and their consumers (CI).
#  1. make install (PREFIX, and PREFIX with DESTDIR) and meson install
#     into scratch prefixes have the layout the README gives; the .pc
#     file names the PREFIX given and is ${prefix}-relative.
#  2. make's tree and meson's (both for prefix /usr) are the same: every
#     path, file type, mode and link target; every file byte for byte but
#     the ELF ones, whose exported symbols are compared instead.
#  3. A program built with `pkg-config --cflags --libs zerotwo` and an
#     rpath, as the README says for a non-system prefix, runs.
#  4. A CMake project (tests/packaging/cmake_consumer: find_package(zerotwo
#     1.0 REQUIRED), C, C++ and static programs) builds and runs against
#     the make install and against the meson install (moved away from the
#     prefix it was configured for: the package finds itself); the
#     version file accepts what it should (tests/packaging/cmake_versions).
#  5. make uninstall (PREFIX, then PREFIX with DESTDIR) leaves exactly
#     the tree there was before make install.
#  6. pip install bindings/python into a fresh venv loads the installed
#     library; the Python tests pass against the pip-installed package.
set -eu
cd "$(dirname "$0")/.."
tmp=$(mktemp -d "${TMPDIR:-/tmp}/zt-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "check_install: $*" >&2; exit 1; }
version=$(sed -n 's/^VERSION *:= *//p' Makefile)
[ -n "$version" ] || fail "no VERSION in the Makefile"

layout() { # root prefix-path: the files every install must have
    r=$1
    for f in include/zerotwo.h include/zerotwo.hpp lib/libzerotwo.so lib/libzerotwo.so.1 \
             "lib/libzerotwo.so.$version" lib/libzerotwo.a lib/pkgconfig/zerotwo.pc \
             lib/cmake/zerotwo/zerotwoConfig.cmake lib/cmake/zerotwo/zerotwoConfigVersion.cmake \
             share/doc/zerotwo/LICENSE share/doc/zerotwo/NOTICE \
             bin/zt-pattern bin/zt-render share/man/man3/zerotwo.3 \
             share/man/man7/zerotwo.7 share/man/man1/zt-render.1 \
             share/man/man1/zt-pattern.1 share/man/man3/zt_get_2d.3; do
        [ -e "$r/$f" ] || fail "missing $r/$f"
    done
    [ "$(readlink "$r/lib/libzerotwo.so")" = libzerotwo.so.1 ] || fail "$r: libzerotwo.so -> .so.1"
    [ "$(readlink "$r/lib/libzerotwo.so.1")" = "libzerotwo.so.$version" ] || fail "$r: .so.1 -> .so.$version"
    objdump -p "$r/lib/libzerotwo.so.$version" | grep -q 'SONAME *libzerotwo.so.1$' || fail "soname"
    grep -qx 'libdir=${prefix}/lib' "$r/lib/pkgconfig/zerotwo.pc" &&
        grep -qx 'includedir=${prefix}/include' "$r/lib/pkgconfig/zerotwo.pc" ||
        fail "$r: zerotwo.pc is not \${prefix}-relative"
}

echo "make install PREFIX=$tmp/usr (and DESTDIR=$tmp/dest)"
make --no-print-directory -s install PREFIX="$tmp/usr" >/dev/null
make --no-print-directory -s install PREFIX=/opt/zt DESTDIR="$tmp/dest" >/dev/null
layout "$tmp/usr"
layout "$tmp/dest/opt/zt"
grep -q '^prefix=/opt/zt$' "$tmp/dest/opt/zt/lib/pkgconfig/zerotwo.pc" || fail "the installed .pc file does not name the PREFIX given (prefix=/opt/zt)"

echo "meson install --destdir $tmp/meson"
rm -rf "$tmp/mbuild"
meson setup "$tmp/mbuild" --prefix=/usr --libdir=lib >/dev/null
meson compile -C "$tmp/mbuild" >/dev/null
meson install -C "$tmp/mbuild" --destdir "$tmp/meson" >/dev/null
layout "$tmp/meson/usr"

echo "make's install tree == meson's (prefix /usr)"
make --no-print-directory -s install PREFIX=/usr DESTDIR="$tmp/make" >/dev/null
listing() { (cd "$1" && find . -printf '%y %m %p %l\n' | sort); }
listing "$tmp/make" > "$tmp/make.list"
listing "$tmp/meson" > "$tmp/meson.list"
diff "$tmp/make.list" "$tmp/meson.list" || fail "make install (<) and meson install (>) differ"
n=0
for f in $(cd "$tmp/make" && find . -type f | sort); do
    n=$((n + 1))
    case $f in
    *.a) kind=archive ;;
    *) if head -c 4 "$tmp/make/$f" | grep -q 'ELF'; then kind=elf; else kind=text; fi ;;
    esac
    if [ $kind != text ]; then
        case $f in
        *.so.*) nm -D --defined-only "$tmp/make/$f" | awk '{ print $NF }' > "$tmp/a.sym"
                nm -D --defined-only "$tmp/meson/$f" | awk '{ print $NF }' > "$tmp/b.sym" ;;
        *.a)    nm -g --defined-only "$tmp/make/$f" | awk 'NF == 3 { print $3 }' | sort > "$tmp/a.sym"
                nm -g --defined-only "$tmp/meson/$f" | awk 'NF == 3 { print $3 }' | sort > "$tmp/b.sym" ;;
        *)      : > "$tmp/a.sym"; : > "$tmp/b.sym" ;; # the tools: built, not compared
        esac
        [ -s "$tmp/a.sym" ] || case $f in *bin/*) ;; *) fail "$f: no symbols" ;; esac
        cmp -s "$tmp/a.sym" "$tmp/b.sym" || fail "$f: make's and meson's define different symbols"
    else
        cmp -s "$tmp/make/$f" "$tmp/meson/$f" || { diff "$tmp/make/$f" "$tmp/meson/$f" || :; fail "$f differs"; }
    fi
done
echo "  $(wc -l < "$tmp/make.list") paths alike; $n files, the same bytes (symbols for the ELF ones)"

echo "a pkg-config consumer against the make install (PKG_CONFIG_PATH and an rpath, as the README says)"
cat > "$tmp/consumer.c" <<'C'
#include <stdio.h>
#include <zerotwo.h>
int main(void)
{
    zt_sampler *s;
    zt_float2 p;
    if (zt_version() != ZT_VERSION_NUMBER || zt_sampler_create(NULL, &s) != ZT_OK)
        return 1;
    zt_start_pixel(s, 0, 0);
    p = zt_get_2d(s);
    zt_sampler_destroy(s);
    printf("zerotwo %s: %g %g\n", zt_version_string(), p.x, p.y);
    return !(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
}
C
PKG_CONFIG_PATH="$tmp/usr/lib/pkgconfig"
export PKG_CONFIG_PATH
# shellcheck disable=SC2046
cc -std=c99 -Wall -Werror "$tmp/consumer.c" -o "$tmp/consumer" $(pkg-config --cflags --libs zerotwo) \
    -Wl,-rpath,"$tmp/usr/lib"
env -u LD_LIBRARY_PATH "$tmp/consumer"

if command -v cmake >/dev/null 2>&1; then
    cmake_consumer() { # name prefix
        b="$tmp/cmake-$1"
        cmake -S tests/packaging/cmake_consumer -B "$b" -DCMAKE_PREFIX_PATH="$2" \
            -DCMAKE_BUILD_TYPE=Release > "$b.log" 2>&1 || { cat "$b.log"; fail "cmake: configure against $2"; }
        grep -q "zerotwo $version from $2/lib/cmake/zerotwo" "$b.log" ||
            { cat "$b.log"; fail "cmake: zerotwo $version not found in $2"; }
        cmake --build "$b" > "$b.build.log" 2>&1 || { cat "$b.build.log"; fail "cmake: build against $2"; }
        env -u LD_LIBRARY_PATH "$b/consumer_c"
        env -u LD_LIBRARY_PATH "$b/consumer_cxx"
        "$b/consumer_static" > /dev/null
        if readelf -d "$b/consumer_static" | grep -q 'NEEDED.*libzerotwo'; then
            fail "cmake: zerotwo::zerotwo_static links the shared library"
        fi
        readelf -d "$b/consumer_c" | grep -q 'NEEDED.*libzerotwo.so.1' ||
            fail "cmake: zerotwo::zerotwo is not the shared library"
    }
    echo "a CMake consumer (find_package(zerotwo 1.0 REQUIRED)) against the make install"
    cmake_consumer make "$tmp/usr"
    echo "a CMake consumer against the meson install, moved from /usr to $tmp/meson/usr"
    cmake_consumer meson "$tmp/meson/usr"
    echo "the CMake version file: the same major version, not newer"
    cmake -S tests/packaging/cmake_versions -B "$tmp/cmake-versions" -DZT_VERSION="$version" \
        -DCMAKE_PREFIX_PATH="$tmp/usr" > "$tmp/cmake-versions.log" 2>&1 ||
        { cat "$tmp/cmake-versions.log"; fail "cmake: the version file accepts the wrong requests"; }
    echo "  $(grep -c 'as it should' "$tmp/cmake-versions.log") requests answered as they should"
else
    fail "cmake is not installed (apt-get install cmake): the CMake package is not checked"
fi

echo "make uninstall: back to the tree before make install (PREFIX, then DESTDIR)"
u="$tmp/uninstall"
mkdir -p "$u/bin" "$u/include" "$u/lib/pkgconfig" "$u/lib/cmake" "$u/share/doc" \
         "$u/share/man/man1" "$u/share/man/man3" "$u/share/man/man7"
echo other > "$u/lib/libother.so.1"
ln -s libother.so.1 "$u/lib/libother.so"
echo other > "$u/share/man/man3/other.3"
listing "$u" > "$tmp/before"
make --no-print-directory -s install PREFIX="$u" >/dev/null
make --no-print-directory -s uninstall PREFIX="$u" > "$tmp/uninstall.log"
listing "$u" > "$tmp/after"
diff "$tmp/before" "$tmp/after" || fail "make uninstall left (>) or removed (<) these"
grep -q "uninstall: $(($(wc -l < "$tmp/make.list") - $(grep -c '^d' "$tmp/make.list"))) files and links removed" "$tmp/uninstall.log" ||
    { tail -n 1 "$tmp/uninstall.log"; fail "make uninstall removed another number of files than install put there"; }
make --no-print-directory -s install PREFIX=/opt/zt DESTDIR="$tmp/udest" >/dev/null
make --no-print-directory -s uninstall PREFIX=/opt/zt DESTDIR="$tmp/udest" >/dev/null
left=$(find "$tmp/udest" ! -type d; find "$tmp/udest" -type d -name zerotwo)
[ -z "$left" ] || fail "make uninstall DESTDIR= left $left"
echo "  $(tail -n 1 "$tmp/uninstall.log")"

echo "pip install bindings/python into a fresh venv"
python3 -m venv "$tmp/venv"
"$tmp/venv/bin/pip" install -q bindings/python
ZEROTWO_LIBRARY="$tmp/usr/lib/libzerotwo.so.1" "$tmp/venv/bin/python" -c '
import zerotwo
with zerotwo.Sampler(spp=16) as s:
    s.start_pixel(0, 0)
    x, y = s.get_2d()
    pts = s.pixel_2d(0)
assert 0 <= x < 1 and 0 <= y < 1 and len(pts) == 32
print("python binding", zerotwo.version(), "ok (no numpy in the venv: array.array path)")
'
echo "the Python tests against the pip-installed package and the installed library"
cp -r bindings/python "$tmp/pysrc" # setuptools' build/ and egg-info stay out of the tree
python3 -m pip install -q --root-user-action=ignore --target "$tmp/pytarget" "$tmp/pysrc"
env -u ZEROTWO_LIBRARY ZEROTWO_TEST_INSTALLED=1 PYTHONPATH="$tmp/pytarget" \
    LD_LIBRARY_PATH="$tmp/usr/lib" python3 -m pytest -q -p no:cacheprovider tests/python | tail -n 1
echo "install checks passed"
