#!/bin/sh
# make test: the shared library exports exactly the public API, and the static
# archive defines no global name outside the library's two prefixes.
# usage: exported-symbols.sh LIBDIR INCLUDEDIR
#   LIBDIR holds libsampling.so and libsampling.a; INCLUDEDIR sampling.h.
#
# The public API is what the headers declare, as GCC itself reads them
# (-aux-info lists every function declared, with its file; the static inline
# ones are marked static and left out), plus any data they declare extern.
# Checked:
#  1. nm -D --defined-only of the .so lists exactly those names: nothing more
#     (no smpi_ internal, no stray helper), nothing missing;
#  2. every global symbol the .a defines is smp_* or smpi_*, and every smp_*
#     one is declared in the headers (internal names are smpi_).
# Prints one line; exit status 1 with the differences otherwise.
set -u
libdir=$1 incdir=$2
NM=${NM:-nm}
AUX_CC=${AUX_CC:-gcc}
so=$libdir/libsampling.so a=$libdir/libsampling.a
for f in "$so" "$a" "$incdir/sampling.h"; do
    [ -e "$f" ] || { echo "exported-symbols: $f missing"; exit 1; }
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/smpsym.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
fail=0

# The declared functions: every -aux-info line from a file under INCLUDEDIR
# naming an smp_ function, but the static (inline) ones.
printf '#include <sampling.h>\n' >"$tmp/h.c"
absinc=$(cd "$incdir" && pwd)
"$AUX_CC" -std=c11 -I"$absinc" -aux-info "$tmp/aux" -c "$tmp/h.c" -o "$tmp/h.o" || {
    echo "exported-symbols: $AUX_CC -aux-info failed (needs GCC)"; exit 1; }
grep -F "/* $absinc/" "$tmp/aux" | sed 's:^/\*[^*]*\*/ *::' | grep -v '^static ' |
    sed -n 's/.*[^a-zA-Z0-9_]\(smp_[a-zA-Z0-9_]*\) *(.*/\1/p' | sort -u >"$tmp/functions"
# Data: "extern T smp_a, smp_b[N];" in the preprocessed headers, every name
# of the list (no function declaration of theirs says extern).
"$AUX_CC" -std=c11 -I"$incdir" -E -P "$tmp/h.c" | tr '\n' ' ' | tr ';' '\n' |
    grep -E '^[ {}]*extern [^(]*$' | tr ',' '\n' |
    sed -n 's/.*[^a-zA-Z0-9_]\(smp_[a-zA-Z0-9_]*\) *\(\[[^]]*\]\)* *$/\1/p' |
    sort -u >"$tmp/data"
sort -u "$tmp/functions" "$tmp/data" >"$tmp/declared"
nfun=$(wc -l <"$tmp/functions") ndata=$(wc -l <"$tmp/data")
[ "$nfun" -gt 0 ] || { echo "exported-symbols: no function found in the headers"; exit 1; }

# 1. The .so's dynamic symbols, both directions.
"$NM" -D --defined-only "$so" | awk 'NF == 3 { print $3 }' | sort -u >"$tmp/exported"
extra=$(comm -13 "$tmp/declared" "$tmp/exported")
missing=$(comm -23 "$tmp/declared" "$tmp/exported")
if [ -n "$extra" ]; then
    echo "exported-symbols: $so exports what no header declares:"; echo "$extra" | sed 's/^/  /'; fail=1
fi
if [ -n "$missing" ]; then
    echo "exported-symbols: declared in $incdir but not exported by $so:"; echo "$missing" | sed 's/^/  /'; fail=1
fi
# Functions as functions (T, or i for an ifunc), data as data.
wrongtype=$("$NM" -D --defined-only "$so" | awk 'NF == 3 && $2 !~ /^[Ti]$/ { print $3 }' | sort -u |
    comm -12 - "$tmp/functions")
if [ -n "$wrongtype" ]; then
    echo "exported-symbols: declared as functions, not exported as code:"; echo "$wrongtype" | sed 's/^/  /'; fail=1
fi

# 2. The archive's global definitions.
"$NM" -g --defined-only "$a" | awk 'NF == 3 { print $3 }' | sort -u >"$tmp/archive"
foreign=$(grep -v -e '^smp_' -e '^smpi_' "$tmp/archive")
if [ -n "$foreign" ]; then
    echo "exported-symbols: $a defines globals outside smp_/smpi_:"; echo "$foreign" | sed 's/^/  /'; fail=1
fi
undeclared=$(grep '^smp_' "$tmp/archive" | comm -23 - "$tmp/declared")
if [ -n "$undeclared" ]; then
    echo "exported-symbols: $a defines smp_ names no header declares (internal ones are smpi_):"
    echo "$undeclared" | sed 's/^/  /'; fail=1
fi

[ "$fail" -eq 0 ] || exit 1
echo "exported-symbols: libsampling.so exports exactly the $nfun functions and $ndata data the headers declare; libsampling.a defines only smp_/smpi_ globals"
