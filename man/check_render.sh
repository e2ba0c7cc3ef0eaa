#!/bin/sh
# man/check_render.sh PAGE... - every page renders cleanly with man -l
# (man-db and groff, as a user reads it): groff's warnings all on (-ww),
# nothing on stderr, and a NAME section in the output.  Uses groff
# directly where man is missing.
set -u
[ $# -ge 1 ] || { echo "usage: $0 PAGE..." >&2; exit 2; }
if command -v man >/dev/null 2>&1 && command -v groff >/dev/null 2>&1; then
    how=man
elif command -v groff >/dev/null 2>&1; then
    how=groff
else
    echo "SKIP: neither man (man-db) nor groff is installed; nothing renders"
    exit 0
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/zt-render.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM
status=0
for page in "$@"; do
    if [ $how = man ]; then
        LC_ALL=C.UTF-8 MANWIDTH=80 MANROFFOPT=-ww MANPAGER=cat PAGER=cat \
            man -l "$page" > "$tmp/out" 2> "$tmp/err"
    else
        groff -mandoc -ww -Tutf8 "$page" > "$tmp/out" 2> "$tmp/err"
    fi
    rc=$?
    if [ $rc -ne 0 ] || [ -s "$tmp/err" ] || ! grep -q '^NAME' "$tmp/out"; then
        echo "FAIL: $how renders $page with status $rc:"
        cat "$tmp/err"
        status=1
    fi
done
[ $status -eq 0 ] && echo "render: $# pages render cleanly with $how -ww"
exit $status
