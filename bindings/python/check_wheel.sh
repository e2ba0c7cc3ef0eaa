#!/bin/sh
# bindings/python/check_wheel.sh [REFERENCE_LIBRARY] - the wheel as a user
# gets it: build it with pip in a fresh virtual environment, install it
# into another one, and from outside the source tree, with no environment
# variables (env -i: no ZEROTWO_LIBRARY, no LD_LIBRARY_PATH, no
# PYTHONPATH) check that the package loads its own library and run the
# whole pytest suite against it; then compare the bits of the wheel's
# library with REFERENCE_LIBRARY's (the make build's).  `make
# check-python-wheel` runs it; CI too.
#
# The test environment is created with --system-site-packages for numpy,
# scipy and pytest only: it has no zerotwo but the wheel's (checked).
set -eu
cd "$(dirname "$0")/../.."
root=$(pwd)
ref=${1:-}
py=${ZT_PYTHON:-python3}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/zt-wheel.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "check_wheel: $*" >&2; exit 1; }

"$py" -m venv "$tmp/build-env"
t0=$(date +%s)
"$tmp/build-env/bin/python" -m pip wheel -q --no-deps --disable-pip-version-check \
    -w "$tmp/dist" "$root" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "pip wheel failed"; }
t1=$(date +%s)
whl=$(ls "$tmp/dist"/zerotwo-*.whl)
echo "check_wheel: built $(basename "$whl") in $((t1 - t0)) s"
case $whl in *-py3-none-linux_*.whl) ;; *) fail "not a py3-none-<platform> wheel: $whl" ;; esac
"$py" -m zipfile -l "$whl" >"$tmp/files"
grep -q '^zerotwo/libzerotwo.so.1 ' "$tmp/files" || fail "no zerotwo/libzerotwo.so.1 in the wheel"

"$py" -m venv --system-site-packages "$tmp/env"
"$tmp/env/bin/python" -m pip install -q --no-deps --no-index --disable-pip-version-check "$whl"
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
clean() { env -i PATH=/usr/local/bin:/usr/bin:/bin HOME="$tmp" "$@"; }
clean "$tmp/env/bin/python" -c '
import os, zerotwo
here = os.path.dirname(zerotwo.__file__)
assert here.startswith(os.environ.get("VENV", "") or os.sys.prefix), here
assert zerotwo.library_path == os.path.join(here, "libzerotwo.so.1"), zerotwo.library_path
with zerotwo.Sampler(spp=16, seed=1) as s:
    s.start_pixel(0, 0)
    film, lens = s.get_2d(), s.get_2d()
print("check_wheel: import from outside the tree:", zerotwo.version(), zerotwo.library_path)
'
clean "$tmp/env/bin/python" -m pytest -q -p no:cacheprovider --installed "$root/tests/python" \
    >"$tmp/pytest.log" 2>&1 || { cat "$tmp/pytest.log"; fail "pytest against the wheel failed"; }
echo "check_wheel: pytest against the wheel: $(tail -n 1 "$tmp/pytest.log")"
if [ -n "$ref" ]; then
    a=$(clean "$tmp/env/bin/python" "$root/tests/python/bits_digest.py" --installed 2>/dev/null)
    b=$(cd "$root" && ZEROTWO_LIBRARY="$ref" "$py" tests/python/bits_digest.py 2>/dev/null)
    [ "$a" = "$b" ] || fail "the wheel's library gives other bits than $ref ($a != $b)"
    echo "check_wheel: same bits as $ref ($a)"
fi
echo "check_wheel: passed"
