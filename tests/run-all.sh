#!/bin/sh
# Runs every cmocka test binary given; prints each one's summary and a total.
# Exit status 1 when any test failed or a binary crashed.
passed=0 failed=0 crashed=0
for t in "$@"; do
    log=$(mktemp)
    "$t" >"$log" 2>&1
    rc=$?
    p=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -n 1)
    f=$(sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -n 1)
    passed=$((passed + ${p:-0}))
    failed=$((failed + ${f:-0}))
    if [ "$rc" -ne 0 ] || [ -n "$f" ]; then
        cat "$log"
        if [ -z "$f" ]; then crashed=$((crashed + 1)); echo "$t: exited with status $rc"; fi
    else
        printf '%-40s %s passed\n' "$(basename "$t")" "${p:-0}"
    fi
    rm -f "$log"
done
failed=$((failed + crashed))
echo "make test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
