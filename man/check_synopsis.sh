#!/bin/sh
# man/check_synopsis.sh HEADER MAP PAGE... - the SYNOPSIS of the man pages
# must declare exactly the header's prototypes.
#
# From each page's SYNOPSIS it takes every function (.Ft then .Fn, or .Ft
# then .Fo/.Fa.../.Fc) and builds "type name(arg, ...)"; from the header
# it takes every ZT_API declaration.  Both are normalised (whitespace
# collapsed, no blanks around * ( ) ,) and compared: a page prototype that
# differs from the header's, names a function the header lacks, or a
# header function that no page declares, fails.  The header's functions
# must also be exactly the symbols of the version script MAP.
set -u
[ $# -ge 3 ] || { echo "usage: $0 HEADER MAP PAGE..." >&2; exit 2; }
hdr=$1 map=$2
shift 2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/zt-synopsis.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM

NORM='
function norm(s) {
    gsub(/[ \t\r\n]+/, " ", s)
    gsub(/ *\* */, "*", s)
    gsub(/ *\( */, "(", s)
    gsub(/ *\) */, ")", s)
    gsub(/ *, */, ",", s)
    sub(/^ /, "", s)
    sub(/ $/, "", s)
    return s
}
function name_of(s) {
    if (!match(s, /[A-Za-z_][A-Za-z_0-9]*\(/))
        return ""
    return substr(s, RSTART, RLENGTH - 1)
}'

# The header: drop preprocessor lines (and their continuations) and
# comments, split at ";", keep what follows ZT_API.
awk "$NORM"'
    cont { cont = /\\$/; next }
    /^[ \t]*#/ { cont = /\\$/; next }
    { text = text " " $0 }
    END {
        while ((i = index(text, "/*")) > 0) {
            rest = substr(text, i + 2)
            j = index(rest, "*/")
            if (j == 0) { print "unterminated comment" > "/dev/stderr"; exit 2 }
            text = substr(text, 1, i - 1) " " substr(rest, j + 2)
        }
        n = split(text, decl, ";")
        for (k = 1; k <= n; ++k) {
            if ((i = index(decl[k], "ZT_API ")) == 0)
                continue
            p = norm(substr(decl[k], i + 7))
            print name_of(p) "\t" p
        }
    }' "$hdr" | sort > "$tmp/header" || exit 2

# The pages.
for page in "$@"; do
    awk -v page="$page" "$NORM"'
    function args(line, arr,    n, i, c, tok, have, inq) {
        n = 0; tok = ""; have = 0; inq = 0
        for (i = 1; i <= length(line); ++i) {
            c = substr(line, i, 1)
            if (inq) {
                if (c == "\"") inq = 0; else tok = tok c
                continue
            }
            if (c == "\"") { inq = 1; have = 1; continue }
            if (c == " " || c == "\t") {
                if (have) { arr[++n] = tok; tok = ""; have = 0 }
                continue
            }
            tok = tok c; have = 1
        }
        if (have) arr[++n] = tok
        return n
    }
    function unescape(s) {
        gsub(/\\-/, "-", s); gsub(/\\&/, "", s); gsub(/\\e/, "\\", s)
        return s
    }
    function emit(name, list) {
        if (ft == "") {
            printf "%s: %s has no .Ft before it\n", page, name > "/dev/stderr"
            bad = 1
        }
        print name "\t" norm(ft " " name "(" list ")")
        ft = ""
    }
    /^\.Sh / { insyn = ($0 == ".Sh SYNOPSIS"); next }
    !insyn { next }
    { line = unescape($0) }
    /^\.Ft / { ft = substr(line, 5); n = args(ft, a); ft = a[1]
               for (i = 2; i <= n; ++i) ft = ft " " a[i]; next }
    /^\.Fn / { n = args(substr(line, 5), a); list = ""
               for (i = 2; i <= n; ++i) list = list (i > 2 ? ", " : "") a[i]
               emit(a[1], list); next }
    /^\.Fo / { n = args(substr(line, 5), a); fo = a[1]; list = ""; nfa = 0; next }
    /^\.Fa / && fo != "" { n = args(substr(line, 5), a)
               for (i = 1; i <= n; ++i) list = list (nfa++ ? ", " : "") a[i]
               next }
    /^\.Fc/ && fo != "" { emit(fo, list); fo = ""; next }
    END { exit bad }' "$page" > "$tmp/page" || { echo "FAIL: cannot parse $page"; exit 1; }
    sed "s|^|$page	|" "$tmp/page" >> "$tmp/pages"
done
[ -f "$tmp/pages" ] || : > "$tmp/pages"

# The map's global symbols.
sh "$(dirname "$0")/../abi/map_symbols.sh" "$map" > "$tmp/map"

awk -F '\t' -v hdrfile="$tmp/header" -v mapfile="$tmp/map" '
    BEGIN {
        while ((getline l < hdrfile) > 0) {
            split(l, f, "\t"); proto[f[1]] = f[2]; ++nh
        }
        while ((getline l < mapfile) > 0) inmap[l] = 1
    }
    {
        page = $1; name = $2; p = $3; ++np
        if (!(name in proto)) {
            printf "FAIL: %s declares %s, which %s does not declare\n", page, name, "the header"
            bad = 1
        } else if (proto[name] != p) {
            printf "FAIL: %s: SYNOPSIS and header differ\n  page:   %s\n  header: %s\n", page, p, proto[name]
            bad = 1
        }
        seen[name] = 1
    }
    END {
        if (nh == 0) { print "FAIL: no ZT_API prototype found in the header"; exit 1 }
        for (n in proto) {
            if (!(n in seen)) { printf "FAIL: %s is in the header but in no SYNOPSIS\n", n; bad = 1 }
            if (!(n in inmap)) { printf "FAIL: %s is in the header but not in the version script\n", n; bad = 1 }
        }
        for (n in inmap)
            if (!(n in proto)) { printf "FAIL: %s is in the version script but not in the header\n", n; bad = 1 }
        if (!bad) printf "synopsis: %d page prototypes match the %d header prototypes\n", np, nh
        exit bad
    }' "$tmp/pages"
