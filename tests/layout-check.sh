#!/bin/sh
# The layout check: which object needs which, from the symbol tables.
#
#   sh tests/layout-check.sh BUILD_DIR     (e.g. build/rel)
#
# For the library's objects (BUILD_DIR/lib/**/*.o) and the tools' part
# objects (BUILD_DIR/tools/PART/*.o; not the tools' own main objects), every
# undefined symbol of an object is looked up among the symbols the others
# define (nm -P); that gives an edge from the object to the one defining it.
# It fails, with one line naming the cycle, when
#   - the object graph has a cycle (an object needing itself is no cycle);
#   - a module needs a module that is not below it in the allowed order:
#       library:  core < warp < sequence < stratified < discrepancy < optimize
#                 < filter < spectrum < pixel < registry
#       tools:    common < exr < pointio < imageio < scene < render
#     the library as a whole below every tools part (a part may need any
#     library module, the library no part).  A module's objects may need
#     each other (the object check above keeps them acyclic).
# Modules are folders (lib/MODULE, lib/stratified/bluenoise in stratified;
# tools/PART).  lib/core holds the sampler object (the families' common
# entry points, which look nothing up by name) below every family;
# lib/registry, the table of every family, sits on top.
# It prints the module graph it found (module -> modules it needs, with the
# number of object edges) before judging it.
#
# LAYOUT_CHECK_ALLOW="a.o:b.o ..." names object edges (paths relative to
# BUILD_DIR, "from:to") to leave out of the graph: for trying the check on
# a tree with a cycle known to be on its way out, never for make's target.
set -u
B=${1:?usage: layout-check.sh BUILD_DIR}
B=${B%/}
[ -d "$B/lib" ] || { echo "layout-check: $B/lib: no such directory (build first)"; exit 2; }
NM=${NM:-nm}

LIB_ORDER="core warp sequence stratified discrepancy optimize filter spectrum pixel registry"
TOOL_ORDER="common exr pointio imageio scene render"

objs=$(find "$B/lib" -name '*.o' | sort; find "$B/tools" -mindepth 2 -maxdepth 2 -name '*.o' | sort)
[ -n "$objs" ] || { echo "layout-check: no objects under $B"; exit 2; }

# One line per symbol: "D obj sym" (defined) or "U obj sym" (undefined).
syms=$(for o in $objs; do
    "$NM" -P "$o" | awk -v o="${o#"$B"/}" '
        $2 == "U" || $2 == "w" || $2 == "v" { print "U", o, $1; next }
        $2 ~ /^[A-Z]$/ { print "D", o, $1 }'
done) || { echo "layout-check: $NM failed"; exit 2; }

printf '%s\n' "$syms" | awk -v lib_order="$LIB_ORDER" -v tool_order="$TOOL_ORDER" \
    -v allow="${LAYOUT_CHECK_ALLOW:-}" '
function module(o,   p) {
    split(o, p, "/")                 # lib/MODULE/... or tools/PART/x.o
    return (p[1] == "lib" ? "lib:" : "tools:") p[2]
}
# DFS from u; on a back edge sets cyc to the cycle "a -> b -> a".
function dfs(u,   k, v, i, s) {
    state[u] = 1
    stack[++depth] = u
    for (k = 1; k <= nout[u] && cyc == ""; k++) {
        v = out[u, k]
        if (state[v] == 1) {
            s = ""
            for (i = 1; i <= depth; i++)
                if (s != "" || stack[i] == v)
                    s = s stack[i] " -> "
            cyc = s v
        } else if (state[v] == 0)
            dfs(v)
    }
    depth--
    state[u] = 2
}
BEGIN {
    n = split(lib_order, lo, " ")
    for (i = 1; i <= n; i++) rank["lib:" lo[i]] = i
    m = split(tool_order, to, " ")
    for (i = 1; i <= m; i++) rank["tools:" to[i]] = 100 + i
    k = split(allow, al, " ")
    for (i = 1; i <= k; i++) skip[al[i]] = 1
}
$1 == "D" { if (!($3 in def)) def[$3] = $2; objs[$2] = 1; next }
$1 == "U" { nu++; uo[nu] = $2; us[nu] = $3; objs[$2] = 1 }
END {
    for (i = 1; i <= nu; i++) {
        a = uo[i]; s = us[i]
        if (!(s in def)) continue            # libc, libm, the system libraries
        b = def[s]
        if (a == b || (a ":" b) in skip) continue
        if (!((a, b) in edge)) {
            edge[a, b] = s
            out[a, ++nout[a]] = b
        }
        ma = module(a); mb = module(b)
        if (ma != mb && !((ma, mb) in medge_seen)) {
            medge_seen[ma, mb] = 1
            mout[ma] = mout[ma] " " mb
        }
        if (ma != mb && !((a, b) in mcounted)) { mcounted[a, b] = 1; mcount[ma, mb]++ }
    }
    print "layout-check: module graph (module -> modules it needs, object edges):"
    nmods = 0
    for (o in objs) { mm = module(o); if (!(mm in mods)) { mods[mm] = 1; ml[++nmods] = mm } }
    # print in the allowed order
    for (i = 1; i <= nmods; i++)
        for (j = i + 1; j <= nmods; j++)
            if (rank[ml[j]] < rank[ml[i]]) { t = ml[i]; ml[i] = ml[j]; ml[j] = t }
    for (i = 1; i <= nmods; i++) {
        line = "  " ml[i] " ->"
        c = split(mout[ml[i]], dl, " ")
        if (c == 0) line = line " (nothing)"
        for (j = 1; j <= c; j++) line = line " " dl[j] "(" mcount[ml[i], dl[j]] ")"
        print line
    }
    bad = 0
    for (i = 1; i <= nmods; i++) {
        if (!(ml[i] in rank)) {
            print "layout-check: FAIL: module " ml[i] " is in no allowed order (tests/layout-check.sh)"
            bad = 1
        }
    }
    for (i = 1; i <= nmods; i++) {
        a = ml[i]
        c = split(mout[a], dl, " ")
        for (j = 1; j <= c; j++) {
            b = dl[j]
            if (!(a in rank) || !(b in rank)) continue
            ok = rank[b] < rank[a]
            if (!ok) {
                ex = ""
                for (e in edge) {
                    split(e, pr, SUBSEP)
                    if (module(pr[1]) == a && module(pr[2]) == b) {
                        cand = pr[1] " -> " pr[2] " (" edge[e] ")"
                        if (ex == "" || cand < ex) ex = cand
                    }
                }
                print "layout-check: FAIL: " a " may not need " b ": " ex
                bad = 1
            }
        }
    }
    cyc = ""
    no = 0
    for (o in objs) ol[++no] = o
    for (i = 1; i <= no; i++)
        for (j = i + 1; j <= no; j++)
            if (ol[j] < ol[i]) { t = ol[i]; ol[i] = ol[j]; ol[j] = t }
    for (i = 1; i <= no && cyc == ""; i++)
        if (state[ol[i]] == 0) dfs(ol[i])
    if (cyc != "") {
        print "layout-check: FAIL: object cycle: " cyc
        bad = 1
    }
    ne = 0
    for (e in edge) ne++
    if (!bad)
        printf "layout-check: %d objects, %d object edges, no cycle, every module needs only modules below it\n", no, ne
    exit bad
}'
