#!/bin/sh
# scripts/demo.sh - what `make demo` runs: check the dependencies, build
# the tools, render the demo scene with every sampler at several spp into
# out/, write the pattern PNGs, and print a table of RMSE and time.
#
#   sh scripts/demo.sh            (B, MAKE, CC, OUT, SPPS may be set)
set -eu
B=${B:-build-make}
MAKE=${MAKE:-make}
OUT=${OUT:-out}
SPPS=${SPPS:-"4 16 64 256"}
LIGHT=${LIGHT:-4}
SEED=${SEED:-1}

# OpenEXR and libpng: installs them as root, otherwise says how and stops.
sh scripts/deps.sh demo || {
    echo "demo: install the packages above, then run make demo again" >&2
    exit 1
}
$MAKE --no-print-directory B="$B" CC="${CC:-cc}" tools >/dev/null
render="$B/tools/zt-render"
pattern="$B/tools/zt-pattern"
mkdir -p "$OUT"
lines="$OUT/summary.txt"
: >"$lines"

# The exact reference once (Lambert's formula, adaptive quadrature); every
# other run reads it from the first run's EXR.
echo "demo: computing the exact reference and rendering into $OUT/ ..." >&2
first=1
ref=""
for spp in $SPPS; do
    for s in pixel-owen pixel-xor pbrt3 random stratified; do
        if [ $first -eq 1 ]; then
            "$render" --sampler $s --spp $spp --light-samples $LIGHT --seed $SEED \
                --output "$OUT/$s-$spp" --quiet >>"$lines"
            ref="$OUT/$s-$spp.exr"
            first=0
        else
            "$render" --sampler $s --spp $spp --light-samples $LIGHT --seed $SEED \
                --reference "$ref" --output "$OUT/$s-$spp" --quiet >>"$lines"
        fi
    done
    for s in pixel-owen pixel-xor pbrt3; do
        "$render" --sampler $s --spp $spp --light-samples $LIGHT --seed $SEED --no-shuffle \
            --reference "$ref" --output "$OUT/$s-noshuffle-$spp" --quiet >>"$lines"
    done
done

# The patterns: one pixel's 64 points of the first 2D dimension, with the
# 2^-3 x 2^-3 elementary intervals (and 2^-1 x 2^-5 for one of them).
{
    "$pattern" --mode pixel --scramble owen --spp 64 --grid 3 --output "$OUT/pattern-pixel-owen.png"
    "$pattern" --mode pixel --scramble owen --spp 64 --grid 1 --output "$OUT/pattern-pixel-owen-a1.png"
    "$pattern" --mode pixel --scramble xor --spp 64 --grid 3 --output "$OUT/pattern-pixel-xor.png"
    "$pattern" --mode pixel --scramble none --spp 64 --grid 3 --output "$OUT/pattern-unscrambled.png"
    "$pattern" --mode pbrt3 --spp 64 --grid 3 --output "$OUT/pattern-pbrt3.png"
    "$pattern" --mode pixel --spp 64 --pixel 1,0 --grid 3 --output "$OUT/pattern-pixel-owen-next-pixel.png"
} >"$OUT/patterns.txt"

awk -v light="$LIGHT" '
function field(name,   i, kv) {
    for (i = 1; i <= NF; i++) { split($i, kv, "="); if (kv[1] == name) return kv[2] }
    return ""
}
{
    s = field("sampler"); p = field("spp"); r = field("rmse")
    t = field("time"); sub(/s$/, "", t)
    key = s SUBSEP p
    rm[key] = r; rel[key] = field("rel_rmse"); tm[key] = t; ns[key] = field("ns_per_sample")
    if (!(s in seen)) { seen[s] = 1; order[++n] = s }
    if (!(p in seenp)) { seenp[p] = 1; spps[++m] = p }
}
END {
    printf "demo scene %s, %s light samples per camera sample, seed %s\n", field("size"), light, field("seed")
    printf "%-22s %6s %12s %10s %9s %8s %10s\n", "sampler", "spp", "RMSE", "rel RMSE", "time s", "ns/spl", "vs random"
    for (i = 1; i <= n; i++)
        for (j = 1; j <= m; j++) {
            k = order[i] SUBSEP spps[j]
            if (!(k in rm)) continue
            rr = rm["random" SUBSEP spps[j]]
            printf "%-22s %6s %12.6g %10.5f %9.3f %8.1f %10.3f\n", order[i], spps[j], rm[k], rel[k], tm[k], ns[k], (rr > 0 ? rm[k] / rr : 0)
        }
    printf "\n--no-shuffle (pixel and light samples correlated) against the shuffled sampler:\n"
    printf "%-12s", "spp"
    for (j = 1; j <= m; j++) printf " %9s", spps[j]
    printf "\n"
    split("pixel-owen pixel-xor pbrt3", z, " ")
    for (i = 1; i <= 3; i++) {
        printf "%-12s", z[i]
        for (j = 1; j <= m; j++) {
            a = rm[z[i] "+no-shuffle" SUBSEP spps[j]]; b = rm[z[i] SUBSEP spps[j]]
            printf " %8.2fx", (b > 0 ? a / b : 0)
        }
        printf "\n"
    }
}' "$lines"
echo
cat "$OUT/patterns.txt"
echo "demo: images in $OUT/ (NAME-SPP.png, NAME-SPP-error.png, NAME-SPP.exr, pattern-*.png)"
