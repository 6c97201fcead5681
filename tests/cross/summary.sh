#!/bin/sh
# The end of make test-cross: for each architecture, the matrix compared
# with the native one (tests/cross/compare.sh) and its unit tests' logs read
# by tests/summary.sh; the closing line "make test-cross: ..." names every
# architecture that failed.  Exit status 1 on any difference or failure.
# usage: summary.sh NATIVE_MATRIX ARCH:BUILD_DIR...
native=$1
shift
failed=
for ad in "$@"; do
    arch=${ad%%:*} dir=${ad#*:}
    echo "== $arch ($dir)"
    sh tests/cross/compare.sh "$native" "$dir/cross/matrix.txt" "$arch" || failed="$failed $arch(matrix)"
    if [ -f "$dir/cross/logs" ]; then
        # shellcheck disable=SC2046
        out=$(sh tests/summary.sh $(cat "$dir/cross/logs"))
        rc=$?
        printf '%s\n' "$out" | sed "s/^make test:/unit tests $arch:/"
        [ "$rc" -eq 0 ] || failed="$failed $arch(unit tests)"
        if [ -s "$dir/cross/skipped" ] && [ -n "$(sed -n 1p "$dir/cross/skipped")" ]; then
            echo "unit tests $arch: NOT RUN: $(sed -n 1p "$dir/cross/skipped") ($(sed -n 2p "$dir/cross/skipped"))"
        fi
        slow=$(sed -n 3p "$dir/cross/skipped" 2>/dev/null)
        [ -z "$slow" ] || echo "unit tests $arch: NOT RUN, too slow under qemu (CROSS_ALL=1 runs them): $slow"
    else
        echo "unit tests $arch: not run"; failed="$failed $arch(unit tests)"
    fi
done
if [ -n "$failed" ]; then
    echo "make test-cross: FAILED:$failed"
    exit 1
fi
echo "make test-cross: passed ($*)"
