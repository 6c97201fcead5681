#!/bin/sh
# Runs every cmocka test binary given, one after another; prints each one's
# summary and a total (tests/summary.sh).  Exit status 1 when any test failed
# or a binary crashed.  (make test runs them through make instead, -j-able;
# make test-valgrind through this.)
here=$(dirname "$0")
logs=$(mktemp -d "${TMPDIR:-/tmp}/smprun.XXXXXX") || exit 1
trap 'rm -rf "$logs"' EXIT
k=0 list=
for t in "$@"; do
    k=$((k + 1))
    sh "$here/run-one.sh" cmocka "$logs/$k.log" "$t"
    list="$list $logs/$k.log"
done
sh "$here/summary.sh" $list
