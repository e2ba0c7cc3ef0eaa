#!/bin/sh
# man/names.sh PAGE... - print "PAGE NAME" for every .Nm of each page's
# NAME section (the names a page documents; each gets an installed link).
for page in "$@"; do
    awk -v page="$page" '
        /^\.Sh / { inname = ($0 == ".Sh NAME"); next }
        inname && /^\.Nm / {
            name = $2
            gsub(/\\-/, "-", name); gsub(/\\&/, "", name)
            print page, name
        }' "$page"
done
