#!/bin/sh
# man/check_lint.sh PAGE... - mandoc -Tlint on every page, with nothing at
# warning level or above, and the sections in the project's order: NAME
# first everywhere; in section 3, NAME, LIBRARY, SYNOPSIS, DESCRIPTION,
# RETURN VALUES, ERRORS, SEE ALSO, HISTORY, all present, in that order
# (other sections such as EXAMPLES may sit between them where mdoc(7)
# puts them; mandoc checks that).
set -u
[ $# -ge 1 ] || { echo "usage: $0 PAGE..." >&2; exit 2; }
command -v mandoc >/dev/null 2>&1 || { echo "FAIL: mandoc is not installed"; exit 1; }
status=0
for page in "$@"; do
    if ! out=$(mandoc -Tlint -Wwarning "$page" 2>&1) || [ -n "$out" ]; then
        echo "FAIL: mandoc -Tlint -Wwarning $page"
        echo "$out"
        status=1
    fi
    case $page in
    *.3) want="NAME|LIBRARY|SYNOPSIS|DESCRIPTION|RETURN VALUES|ERRORS|SEE ALSO|HISTORY" ;;
    *) want="NAME" ;;
    esac
    if ! awk -v want="$want" -v page="$page" '
        BEGIN { n = split(want, w, "|"); k = 1; first = "" }
        /^\.Sh / {
            s = substr($0, 5)
            if (first == "") first = s
            for (i = k; i <= n; ++i)
                if (w[i] == s) {
                    if (i != k) { printf "%s: %s before %s\n", page, s, w[k]; failed = 1; exit 1 }
                    ++k
                    break
                }
        }
        END {
            if (failed) exit 1
            if (first != "NAME") { printf "%s: the first section is %s, not NAME\n", page, first; exit 1 }
            if (k <= n) { printf "%s: section %s missing or out of order\n", page, w[k]; exit 1 }
        }' "$page"; then
        echo "FAIL: $page: sections not in the order $want"
        status=1
    fi
done
[ $status -eq 0 ] && echo "lint: $# pages clean at warning level, sections in order"
exit $status
