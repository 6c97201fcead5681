#!/bin/sh
# Runs one test and records it, for make -j test: LOG gets the whole output,
# then one closing line
#   @run-one name=NAME kind=KIND rc=STATUS passed=P failed=F seconds=S
# (P and F from cmocka's [  PASSED  ] / [  FAILED  ] lines, empty when it
# printed none).  Exit status 0 whatever the test did: tests/summary.sh reads
# the logs and decides.
# usage: run-one.sh cmocka LOG BINARY     a cmocka test binary
#        run-one.sh check NAME LOG CMD... a check (a script; its status only)
kind=$1; shift
case $kind in
    cmocka) log=$1 name=$(basename "$2"); shift ;;
    check) name=$1 log=$2; shift 2 ;;
    *) echo "run-one.sh: unknown kind $kind" >&2; exit 2 ;;
esac
mkdir -p "$(dirname "$log")"
rm -f "$log"
t0=$(date +%s.%N)
"$@" >"$log.tmp" 2>&1 </dev/null
rc=$?
t1=$(date +%s.%N)
p= f=
if [ "$kind" = cmocka ]; then
    p=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' "$log.tmp" | tail -n 1)
    f=$(sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' "$log.tmp" | tail -n 1)
fi
# the output may not end in a newline
[ -n "$(tail -c 1 "$log.tmp")" ] && echo >>"$log.tmp"
printf '@run-one name=%s kind=%s rc=%s passed=%s failed=%s seconds=%s\n' \
    "$name" "$kind" "$rc" "$p" "$f" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')" >>"$log.tmp"
mv "$log.tmp" "$log"
exit 0
