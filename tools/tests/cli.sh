#!/bin/sh
# tools/tests/cli.sh BINDIR - the tools' command lines: --help documents
# every option, bad options give a clear message and exit 2, and small
# runs write what they promise.
set -u
bin=${1:?usage: cli.sh BINDIR}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/zt-cli.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# expect_bad TOOL "WORDS IN THE MESSAGE" ARGS...: exit 2, message on stderr
expect_bad() {
    tool=$1; want=$2; shift 2
    "$bin/$tool" "$@" >"$tmp/out" 2>"$tmp/err"
    rc=$?
    [ "$rc" -eq 2 ] || fail "$tool $*: exit $rc, wanted 2"
    grep -q -- "$want" "$tmp/err" || fail "$tool $*: stderr lacks '$want': $(cat "$tmp/err")"
    [ -s "$tmp/out" ] && fail "$tool $*: wrote to stdout"
}

for tool in zt-render zt-pattern; do
    "$bin/$tool" --help >"$tmp/help" 2>&1 || fail "$tool --help: non-zero exit"
done
"$bin/zt-render" --help >"$tmp/help"
for o in --sampler --spp --light-samples --size --seed --no-shuffle --output \
         --error-range --reference --quiet --help pixel-owen pixel-xor pbrt3 random stratified; do
    grep -q -- "$o" "$tmp/help" || fail "zt-render --help does not document $o"
done
"$bin/zt-pattern" --help >"$tmp/help"
for o in --mode --scramble --spp --seed --pixel --dimension --no-shuffle \
         --image-size --grid --output --help; do
    grep -q -- "$o" "$tmp/help" || fail "zt-pattern --help does not document $o"
done

expect_bad zt-render "unknown option '--frobnicate'" --frobnicate
expect_bad zt-render "unknown option '--frobnicate'" --frobnicate 3
expect_bad zt-render "unknown argument 'foo'" foo
expect_bad zt-render "unknown sampler 'halton'" --sampler halton
expect_bad zt-render "--spp wants an integer" --spp 0
expect_bad zt-render "--spp wants an integer" --spp 12x
expect_bad zt-render "--spp wants an integer" --spp 99999999999999999999
expect_bad zt-render "--light-samples wants" --light-samples -1
expect_bad zt-render "--size wants WxH" --size 100
expect_bad zt-render "--size wants WxH" --size 0x10
expect_bad zt-render "--seed wants" --seed -3
expect_bad zt-render "needs a value" --spp
expect_bad zt-render "takes no value" --no-shuffle=1
expect_bad zt-render "meaningless for the 'random' sampler" --sampler random --no-shuffle
expect_bad zt-render "meaningless for the 'stratified' sampler" --no-shuffle --sampler stratified
expect_bad zt-render "--error-range wants" --error-range 0
expect_bad zt-pattern "unknown option '--colour'" --colour red
expect_bad zt-pattern "--mode wants pixel or pbrt3" --mode halton
expect_bad zt-pattern "--scramble wants" --scramble sobol
expect_bad zt-pattern "PBRT3 mode takes only" --mode pbrt3 --scramble owen
expect_bad zt-pattern "--pixel wants X,Y" --pixel 3
expect_bad zt-pattern "--dimension wants" --dimension -1
expect_bad zt-pattern "--image-size wants" --image-size 10
expect_bad zt-pattern "A must be at most log2(spp) = 4" --spp 16 --grid 5
expect_bad zt-pattern "--spp wants" --spp 70000

# a small render: one summary line, three files, and --reference reuses
# the reference channel (same RMSE to the printed digits)
"$bin/zt-render" --size 24x18 --spp 4 --sampler pbrt3 --output "$tmp/r" --quiet >"$tmp/line" ||
    fail "zt-render small run failed"
grep -Eq '^sampler=pbrt3 spp=4 light_samples=4 size=24x18 seed=1 rmse=[0-9.e-]+ rel_rmse=[0-9.e-]+ time=[0-9.]+s ns_per_sample=[0-9.]+$' "$tmp/line" ||
    fail "summary line: $(cat "$tmp/line")"
for f in r.exr r.png r-error.png; do [ -s "$tmp/$f" ] || fail "zt-render did not write $f"; done
"$bin/zt-render" --size 24x18 --spp 4 --sampler pbrt3 --output "$tmp/s" --quiet \
    --reference "$tmp/r.exr" >"$tmp/line2" || fail "zt-render --reference failed"
[ "$(sed 's/ time=.*//' "$tmp/line")" = "$(sed 's/ time=.*//' "$tmp/line2")" ] ||
    fail "--reference changed the result: $(cat "$tmp/line") / $(cat "$tmp/line2")"
"$bin/zt-render" --size 20x18 --spp 4 --reference "$tmp/r.exr" --output "$tmp/t" --quiet \
    >/dev/null 2>"$tmp/err" && fail "a reference of another size was accepted"
grep -q "is 24x18, not 20x18" "$tmp/err" || fail "size mismatch message: $(cat "$tmp/err")"
"$bin/zt-render" --size 8x6 --spp 3 --output "$tmp/u" >/dev/null 2>"$tmp/err" || fail "spp 3 run failed"
grep -q "spp 3 rounded up to 4" "$tmp/err" || fail "no rounding notice: $(cat "$tmp/err")"

"$bin/zt-pattern" --spp 32 --grid 2 --output "$tmp/p.png" >"$tmp/line" || fail "zt-pattern run failed"
grep -q "6 of 6 shapes .* (a (0,m,2)-net); grid a=2: one point per cell" "$tmp/line" ||
    fail "zt-pattern line: $(cat "$tmp/line")"
[ -s "$tmp/p.png" ] || fail "zt-pattern wrote no PNG"
"$bin/zt-pattern" --mode pbrt3 --spp 16 --dimension 5 --seed 3 --output "$tmp/q.png" >"$tmp/line" ||
    fail "zt-pattern pbrt3 run failed"
grep -q "5 of 5 shapes" "$tmp/line" || fail "pbrt3 pattern is not a net: $(cat "$tmp/line")"

if [ "$fails" -eq 0 ]; then echo "cli: all passed"; else echo "cli: $fails failed"; exit 1; fi
