#!/bin/sh
# The end of make test: reads the logs tests/run-one.sh wrote, in the order
# given (a fixed one, whatever order make -j ran them in), and prints
#  - for a cmocka binary that passed, one line: its name and how many passed;
#    for one that failed or crashed, its whole log;
#  - for a check (man-lint, determinism, install-check, exported-symbols...)
#    that passed, the last line it printed (its verdict); for one that
#    failed, its whole log and exit status;
#  - last, the line CI reads: "make test: N passed, M failed".
# N and M count cmocka tests; a crashed binary, a failed check or a missing
# log counts as one failure more.  Exit status 1 when M > 0.
passed=0 failed=0
for log in "$@"; do
    if [ ! -f "$log" ]; then
        echo "$log: no log (the test did not run)"; failed=$((failed + 1)); continue
    fi
    meta=$(tail -n 1 "$log")
    case $meta in
        "@run-one "*) ;;
        *) echo "$log: not a log of tests/run-one.sh"; failed=$((failed + 1)); continue ;;
    esac
    name= kind= rc= p= f= seconds=
    for kv in ${meta#@run-one }; do
        case $kv in
            name=*) name=${kv#name=} ;; kind=*) kind=${kv#kind=} ;; rc=*) rc=${kv#rc=} ;;
            passed=*) p=${kv#passed=} ;; failed=*) f=${kv#failed=} ;; seconds=*) seconds=${kv#seconds=} ;;
        esac
    done
    if [ "$kind" = cmocka ]; then
        passed=$((passed + ${p:-0}))
        failed=$((failed + ${f:-0}))
        if [ "$rc" -ne 0 ] || [ -n "$f" ]; then
            sed '$d' "$log"
            if [ -z "$f" ]; then failed=$((failed + 1)); echo "$name: exited with status $rc"; fi
        else
            printf '%-40s %s passed  (%s s)\n' "$name" "${p:-0}" "$seconds"
        fi
    elif [ "$rc" -ne 0 ]; then
        sed '$d' "$log"
        failed=$((failed + 1)); echo "$name: failed, exit status $rc"
    else
        tail -n 2 "$log" | sed '$d'   # its verdict, not a build's progress
    fi
done
echo "make test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
