#!/bin/sh
# size-check.sh: what libsampling.a adds to a small static program
# (libsampling(3), SIZE).  Usage: sh tests/size-check.sh LIBA [LIMIT_BYTES]
# LIBA is the default library (make lib); a library with the build switches
#   make BUILD=build/size/small LIB_MODULES="core sequence" SMP_SOBOL_DIMS=1024 lib
# is built here.  The program, tests/size/use.c, links libc dynamically; its
# text + data (size(1)) less that of the same program without the library
# calls is the library's share.  Fails when a Halton-only program's share
# (from its family handle, Owen-scrambled, value by value) reaches LIMIT_BYTES
# (default 100 KB), when that program links the Sobol' table or the registry,
# or when the switched library does not do what it says (sobol stops at 1024
# dimensions with SMP_ERANGE, the same values below; no stratified family).
set -u
LIBA=$1
LIMIT=${2:-102400}
CC=${CC:-cc}
MAKE=${MAKE:-make}
OUT=build/size
SMALL=$OUT/small
mkdir -p "$OUT" || exit 1
fail=0
no() { echo "size-check: FAIL: $*"; fail=1; }

$MAKE --no-print-directory BUILD=$SMALL LIB_MODULES="core sequence" SMP_SOBOL_DIMS=1024 lib \
    >"$OUT/small.log" 2>&1 || { cat "$OUT/small.log"; echo "size-check: the switched build failed"; exit 1; }

# prog NAME LIB CFLAGS...: builds $OUT/NAME from tests/size/use.c
prog() {
    name=$1 lib=$2
    shift 2
    $CC -std=c11 -Wall -Wextra -O2 -Iinclude "$@" tests/size/use.c $lib -lm -o "$OUT/$name" ||
        { echo "size-check: cannot build $name"; exit 1; }
}
# text + data of a program
td() { size -B "$1" | awk 'NR == 2 { print $1 + $2 }'; }

prog base "" -DSIZE_BASELINE
prog halton "$LIBA" -DSIZE_FAMILY=halton
prog sobol "$LIBA" -DSIZE_FAMILY=sobol
prog byname "$LIBA" -DSIZE_FAMILY=halton -DSIZE_BY_NAME
prog sobol1024 "$SMALL/libsampling.a" -DSIZE_FAMILY=sobol
prog list-small "$SMALL/libsampling.a" -DSIZE_LIST
prog list "$LIBA" -DSIZE_LIST

base=$(td "$OUT/base")
halton=$(( $(td "$OUT/halton") - base ))
sobol=$(( $(td "$OUT/sobol") - base ))
byname=$(( $(td "$OUT/byname") - base ))
sobol1024=$(( $(td "$OUT/sobol1024") - base ))
archive=$(size -t "$LIBA" | awk 'END { print $1 + $2 }')
small=$(size -t "$SMALL/libsampling.a" | awk 'END { print $1 + $2 }')
kb() { awk -v b="$1" 'BEGIN { printf "%.1f KB", b / 1024 }'; }
echo "size-check: text+data libsampling adds to a program (libc dynamic, $CC -O2):"
printf '  %-58s %10d bytes (%s)\n' \
    "halton, from smp_family_halton, Owen scrambling, value" "$halton" "$(kb $halton)" \
    "sobol, from smp_family_sobol (all 21201 dimensions)" "$sobol" "$(kb $sobol)" \
    "sobol, SMP_SOBOL_DIMS=1024 LIB_MODULES=\"core sequence\"" "$sobol1024" "$(kb $sobol1024)" \
    "halton by name, smp_sampler_create (every family)" "$byname" "$(kb $byname)" \
    "the whole libsampling.a (size -t: text+data of every object)" "$archive" "$(kb $archive)" \
    "the switched libsampling.a" "$small" "$(kb $small)"

[ "$halton" -lt "$LIMIT" ] || no "a Halton-only program: $halton bytes, not under $LIMIT"
nm "$OUT/halton" | grep -qE ' (smpi_sobol_jk_m|smp_family_sobol|smp_sampler_list_count|smp_family_poisson)$' &&
    no "a Halton-only program links the Sobol' table, another family or the registry"
[ "$sobol1024" -lt $(( sobol / 10 )) ] || no "SMP_SOBOL_DIMS=1024 does not shrink the Sobol' table"

# The switched library: Sobol' the same up to 1024 dimensions, SMP_ERANGE past them
a=$("$OUT/sobol" 1024 64) && b=$("$OUT/sobol1024" 1024 64) && [ -n "$a" ] && [ "$a" = "$b" ] ||
    no "sobol in 1024 dimensions: '$a' from the full library, '$b' from the switched one"
"$OUT/sobol1024" 1025 1 >/dev/null 2>&1
[ $? -eq 3 ] || no "sobol in 1025 dimensions from the switched library: not SMP_ERANGE"
"$OUT/sobol" 1025 1 >/dev/null || no "sobol in 1025 dimensions from the full library failed"
# ... and a registry of the sequence families only, in the full order
"$OUT/list" | head -n 9 >"$OUT/list-seq"   # vdc .. zerotwo, kronecker, lattice
"$OUT/list-small" | cmp -s - "$OUT/list-seq" || no "the switched registry is not the sequence families"
[ "$("$OUT/list" | wc -l)" -gt 9 ] || no "the full registry lists only $("$OUT/list" | wc -l) families"
nm "$SMALL/libsampling.a" | grep -q 'smp_family_poisson' && no "the switched library holds stratified code"

[ $fail -eq 0 ] && echo "size-check: ok (a Halton-only program adds $(kb $halton), under $(kb $LIMIT))"
exit $fail
