#!/bin/sh
# scripts/check_install.sh - install with make (PREFIX and DESTDIR) and with
# meson into scratch prefixes, check the layout SPEC.md gives, build and
# run a program with `pkg-config --cflags --libs zerotwo` against the make
# install, and `pip install bindings/python` into a fresh venv that then
# loads the installed library.
set -eu
cd "$(dirname "$0")/.."
tmp=$(mktemp -d "${TMPDIR:-/tmp}/zt-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "check_install: $*" >&2; exit 1; }

layout() { # root prefix-path: the files every install must have
    r=$1
    for f in include/zerotwo.h lib/libzerotwo.so lib/libzerotwo.so.1 \
             lib/libzerotwo.so.1.0.0 lib/libzerotwo.a lib/pkgconfig/zerotwo.pc \
             bin/zt-pattern bin/zt-render share/man/man3/zerotwo.3 \
             share/man/man7/zerotwo.7 share/man/man1/zt-render.1 \
             share/man/man1/zt-pattern.1 share/man/man3/zt_get_2d.3; do
        [ -e "$r/$f" ] || fail "missing $r/$f"
    done
    [ "$(readlink "$r/lib/libzerotwo.so")" = libzerotwo.so.1 ] || fail "$r: libzerotwo.so -> .so.1"
    [ "$(readlink "$r/lib/libzerotwo.so.1")" = libzerotwo.so.1.0.0 ] || fail "$r: .so.1 -> .so.1.0.0"
    objdump -p "$r/lib/libzerotwo.so.1.0.0" | grep -q 'SONAME *libzerotwo.so.1$' || fail "soname"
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

echo "a pkg-config consumer against the make install"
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
cc -std=c99 -Wall -Werror "$tmp/consumer.c" -o "$tmp/consumer" $(pkg-config --cflags --libs zerotwo)
LD_LIBRARY_PATH="$tmp/usr/lib" "$tmp/consumer"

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
