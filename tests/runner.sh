#!/bin/sh
# tests/runner.sh - run each argument as one test (a shell command), print
# PASS/FAIL per test with the failing output, and end with the summary
# line "N passed, N failed".  Exit status 1 if anything failed.
passed=0
failed=0
log=$(mktemp "${TMPDIR:-/tmp}/zt-test.XXXXXX")
for t in "$@"; do
    if sh -c "$t" >"$log" 2>&1; then
        passed=$((passed + 1))
        echo "PASS: $t"
    else
        failed=$((failed + 1))
        echo "FAIL: $t"
        sed 's/^/    /' "$log" | tail -n 40
    fi
done
rm -f "$log"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
