#!/bin/sh
# Compares two matrix outputs (tests/cross/matrix.c) of the same source: the
# native one and a cross target's.  Equal byte for byte: one line, status 0.
# Otherwise the first differing line (what, native value, cross value), the
# number of differing lines per group (the first word after the group name:
# "sampler bridson", "filter mitchell/separable", ...), status 1; with
# CROSS_REPORT=1 every differing line too.
# usage: compare.sh NATIVE CROSS ARCH
native=$1 cross=$2 arch=$3
if [ ! -s "$cross" ]; then echo "matrix $arch: no output ($cross)"; exit 1; fi
if cmp -s "$native" "$cross"; then
    echo "matrix $arch: identical to the native one ($(wc -l < "$native") lines)"
    exit 0
fi
awk -F '\t' -v arch="$arch" -v all="${CROSS_REPORT:-0}" '
    function group(w,   p) { split(w, p, " "); sub(/\/.*/, "", p[2]); return p[1] " " p[2] }
    NR == FNR { if (!($1 in nat)) order[++n] = $1; nat[$1] = $2; next }
    { crs[$1] = $2; if (!($1 in nat)) extra[++m] = $1 }
    END {
        bad = 0
        for (k = 1; k <= n; k++) {
            w = order[k]
            if (!(w in crs)) v = "(missing)"; else if (crs[w] == nat[w]) continue; else v = crs[w]
            if (bad == 0) printf "matrix %s: FIRST DIFFERENCE %s\n    native %s\n    %-6s %s\n", arch, w, nat[w], arch, v
            if (all == 1) printf "  differs: %s\tnative %s\t%s %s\n", w, nat[w], arch, v
            bad++; g = group(w); if (!(g in cnt)) gorder[++ng] = g; cnt[g]++
        }
        for (k = 1; k <= m; k++) {
            if (bad == 0) printf "matrix %s: FIRST DIFFERENCE %s only in the %s output\n", arch, extra[k], arch
            bad++; g = group(extra[k]); if (!(g in cnt)) gorder[++ng] = g; cnt[g]++
        }
        printf "matrix %s: %d of %d lines differ from the native ones, by group:\n", arch, bad, n
        for (k = 1; k <= ng; k++) printf "    %-40s %d\n", gorder[k], cnt[gorder[k]]
    }' "$native" "$cross"
exit 1
