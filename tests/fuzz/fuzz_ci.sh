#!/bin/sh
# tests/fuzz/fuzz_ci.sh - make fuzz-ci: RUNS executions of the fuzz target
# from the committed corpus, split over PROCS processes run at once (one
# per core: the same number of executions in less time), each with its
# own seed and scratch corpus.  The first process alone may take
# FULL_N stateless calls at n near 2^32 to the end (ZT_FUZZ_FULL_N).
# Prints the tail of each log; exit status 1 if any process found
# something (its reproducer is left under WORK).
#
#   sh tests/fuzz/fuzz_ci.sh BIN CORPUS WORK RUNS PROCS SEED FULL_N [libFuzzer flags]
set -u
bin=$1 corpus=$2 work=$3 runs=$4 procs=$5 seed=$6 full=$7
shift 7
[ "$procs" -ge 1 ] || procs=1
each=$(( (runs + procs - 1) / procs ))
pids=
p=1
while [ "$p" -le "$procs" ]; do
    rm -rf "$work/ci-corpus-$p" && mkdir -p "$work/ci-corpus-$p"
    n=0
    [ "$p" -eq 1 ] && n=$full
    ZT_FUZZ_FULL_N=$n "$bin" "$@" -artifact_prefix="$work/" -runs="$each" \
        -seed=$(( seed + p - 1 )) "$work/ci-corpus-$p" "$corpus" > "$work/ci-$p.log" 2>&1 &
    pids="$pids $!"
    p=$(( p + 1 ))
done
status=0
p=1
for pid in $pids; do
    if ! wait "$pid"; then
        status=1
        echo "fuzz-ci: process $p found something (log: $work/ci-$p.log):"
        grep -v '^#' "$work/ci-$p.log" | tail -n 30
    fi
    grep -E 'stateless call|DONE|^Done' "$work/ci-$p.log" | cut -c1-110 | sed "s/^/  [$p] /"
    rm -rf "$work/ci-corpus-$p"
    p=$(( p + 1 ))
done
if [ "$status" -eq 0 ]; then
    echo "fuzz-ci: $procs x $each runs, no finding"
fi
exit "$status"
