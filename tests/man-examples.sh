#!/bin/sh
# Every EXAMPLES section runs as written (issue #15): a user who copies an
# example from a man page gets what the page says.
# usage: man-examples.sh BIN LIBA [MAN...]
#   BIN: the directory holding the four tools; LIBA: libsampling.a (with
#   include/ beside the Makefile, for the C examples of section 3).
# Section 1: each page's examples run in order in one fresh directory (a
# later example may read what an earlier one wrote), each under bash with
# pipefail.  In a display block whose commands start with '$ ', the other
# lines are what the command before them prints: such a command must print
# exactly that (stdout and stderr together); it may then fail, when what it
# prints is the tool's error line.  Every other command must exit 0.
# Section 3: a display block with main() is compiled as it stands; any other
# (a fragment) is compiled as the body of main() with the public header,
# <stdio.h> and <stdlib.h>; each must compile -Wall -Wextra -Werror clean
# and exit 0.
# Prints one line a failure and a closing line; exit status 1 on a failure.
set -u
bin=$(cd "$1" && pwd) liba=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
shift 2
top=$(cd "$(dirname "$0")/.." && pwd)
[ $# -gt 0 ] || set -- "$top"/man/*.[13]
cc=${CC:-cc}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/smpman.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
fail=0 ran=0

# extract PAGE: the EXAMPLES section's blocks, mdoc escapes undone, as
# records "@block KIND" (KIND: line for .Dl, display for .Bd) then lines.
extract() {
    awk '
        /^\.Sh / { ex = ($2 == "EXAMPLES"); next }
        !ex { next }
        { gsub(/\\e/, "\\"); gsub(/\\&/, ""); gsub(/\\-/, "-") }
        /^\.Dl / { print "@block line"; sub(/^\.Dl /, ""); print; next }
        /^\.Bd / { inbd = 1; print "@block display"; next }
        /^\.Ed/ { inbd = 0; next }
        inbd { print }
    ' "$1"
}

# section 1: split the blocks into commands (joined over \ and | line ends)
# and expected output, then run them.
run_tools() {
    page=$1 name=$(basename "$1")
    dir=$tmp/$name
    mkdir -p "$dir"
    extract "$page" | awk -v dir="$dir" '
        function flush() {
            if (cmd == "") return
            n++
            printf "%s\n", cmd > (dir "/cmd." n)
            close(dir "/cmd." n)
            if (expect != "") { printf "%s", expect > (dir "/exp." n); close(dir "/exp." n) }
            cmd = ""; expect = ""
        }
        /^@block/ { flush(); kind = $2; dollar = 0; pending = ""; next }
        {
            line = $0
            if (kind == "display" && line ~ /^\$ /) dollar = 1
            if (pending != "") { cmd = pending " " line; pending = "" }
            else if (line ~ /^\$ /) { flush(); cmd = substr(line, 3) }
            else if (kind == "line" || !dollar) { flush(); cmd = line }
            else { expect = expect line "\n"; next }
            if (cmd ~ /\\$/) { sub(/\\$/, "", cmd); pending = cmd; cmd = "" }
            else if (cmd ~ /\|[ ]*$/) { pending = cmd; cmd = "" }
        }
        END { flush() }
    '
    i=1
    while [ -f "$dir/cmd.$i" ]; do
        c=$(cat "$dir/cmd.$i")
        ran=$((ran + 1))
        (cd "$dir" && PATH="$bin:$PATH" bash -c "set -o pipefail; $c") >"$dir/out.$i" 2>&1 </dev/null
        rc=$?
        if [ -f "$dir/exp.$i" ]; then
            if ! cmp -s "$dir/out.$i" "$dir/exp.$i"; then
                echo "man-examples: $name: '$c' printed $(head -c 200 "$dir/out.$i" | tr '\n' ' ')where the page shows $(tr '\n' ' ' <"$dir/exp.$i")"
                fail=1
            elif [ $rc -ne 0 ] && ! grep -q '^[a-z]*: ' "$dir/exp.$i"; then
                echo "man-examples: $name: '$c' exited $rc"
                fail=1
            fi
        elif [ $rc -ne 0 ]; then
            echo "man-examples: $name: '$c' exited $rc: $(head -n 1 "$dir/out.$i")"
            fail=1
        fi
        i=$((i + 1))
    done
}

# section 3: each display block a program.
run_c() {
    page=$1 name=$(basename "$1")
    dir=$tmp/$name
    mkdir -p "$dir"
    extract "$page" | awk -v dir="$dir" '
        /^@block display/ { if (n) close(f); n++; f = dir "/ex" n ".txt"; next }
        /^@block/ { f = ""; next }
        f != "" { print > f }
    '
    for ex in "$dir"/ex*.txt; do
        [ -f "$ex" ] || continue
        src=${ex%.txt}.c
        if grep -q 'int main' "$ex"; then
            cp "$ex" "$src"
        else
            { printf '#include <sampling.h>\n#include <stdio.h>\n#include <stdlib.h>\n'
              printf 'int main(void)\n{\n'; cat "$ex"; printf 'return 0;\n}\n'; } >"$src"
        fi
        ran=$((ran + 1))
        if ! $cc -std=c11 -Wall -Wextra -Werror -I"$top/include" -o "${ex%.txt}" "$src" \
                "$liba" -lm >"$dir/cc.out" 2>&1; then
            echo "man-examples: $name: example $(basename "$ex" .txt) does not compile: $(grep -m 1 error "$dir/cc.out")"
            fail=1
        elif ! (cd "$dir" && "${ex%.txt}") >"$dir/run.out" 2>&1; then
            echo "man-examples: $name: example $(basename "$ex" .txt) exited $?"
            fail=1
        fi
    done
}

for page in "$@"; do
    case $page in
        *.1) run_tools "$page" ;;
        *.3) run_c "$page" ;;
    esac
done
if [ $fail -eq 0 ]; then
    echo "man-examples: $ran examples, every one runs as written"
else
    echo "man-examples: FAIL"
fi
exit $fail
