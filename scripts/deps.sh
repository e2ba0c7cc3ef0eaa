#!/bin/sh
# scripts/deps.sh [test|demo|bench|all] - check, and install where we can,
# what a job needs; say what was found and what was done.
#
# Debian packages are installed with apt-get when running as root (as on
# CI); otherwise the missing ones are listed with the command to install
# them.  Python packages are installed with pip when missing.
set -u
what=${1:-all}

apt_pkgs="gcc g++ make pkg-config meson ninja-build"
py_pkgs=""
case $what in
test)  apt_pkgs="$apt_pkgs clang libclang-rt-14-dev mandoc man-db abigail-tools valgrind libopenexr-dev libpng-dev"
       py_pkgs="pytest numpy" ;;
demo)  apt_pkgs="$apt_pkgs libopenexr-dev libpng-dev" ;;
bench) apt_pkgs="$apt_pkgs libopenexr-dev libpng-dev"
       py_pkgs="numpy scipy matplotlib" ;;
all)   apt_pkgs="$apt_pkgs cmake clang libclang-rt-14-dev mandoc man-db abigail-tools valgrind libopenexr-dev libpng-dev"
       py_pkgs="pytest numpy scipy matplotlib" ;;
*) echo "usage: $0 [test|demo|bench|all]" >&2; exit 2 ;;
esac

missing=""
for p in $apt_pkgs; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
        missing="$missing $p"
done
if [ -z "$missing" ]; then
    echo "deps: Debian packages present:$(printf ' %s' $apt_pkgs)"
elif [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "deps: installing Debian packages:$missing"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >/dev/null &&
        apt-get install -y -qq --no-install-recommends $missing >/dev/null ||
        { echo "deps: apt-get install failed for:$missing" >&2; exit 1; }
    echo "deps: installed:$missing"
else
    echo "deps: missing Debian packages:$missing" >&2
    echo "deps: install them with: sudo apt-get install$missing" >&2
    exit 1
fi

PY=${PYTHON:-python3}
if [ -n "$py_pkgs" ]; then
    pmissing=""
    for p in $py_pkgs; do
        "$PY" -c "import $p" 2>/dev/null || pmissing="$pmissing $p"
    done
    if [ -z "$pmissing" ]; then
        echo "deps: Python packages present:$(printf ' %s' $py_pkgs)"
    else
        echo "deps: installing Python packages with pip:$pmissing"
        "$PY" -m pip install -q $pmissing ||
            { echo "deps: pip install failed for:$pmissing" >&2; exit 1; }
        echo "deps: installed:$pmissing"
    fi
fi
