#!/bin/sh
# Quality of our embedded lattice vector (fast CBC, lib/sequence/lattice.h)
# against Kuo's published lattice-33002-1024-1048576 (bench/data, the copy
# qmcpy ships on PyPI): weighted P_2 and integration error.  Not a test.
# Writes bench/results/lattice.md.  FULL=1: more sizes.
#   sh bench/bench_lattice.sh BIN_DIR BENCH_BIN_DIR
set -e
BENCHBIN=${2:-build/rel/bench}
B=$BENCHBIN/bench_lattice
[ -x "$B" ] || { echo "bench_lattice.sh: $B not built (make bench-bin)" >&2; exit 1; }
mkdir -p bench/results
md=bench/results/lattice.md
args=""
[ "${FULL:-0}" = 1 ] && args="--full"
{
    echo "## lattice: our CBC vector against Kuo's lattice-33002-1024-1048576"
    echo
    echo "Command: \`make bench ONLY=lattice${FULL:+ FULL=$FULL}\` (bench/bench_lattice.sh: \`bench_lattice bench/data/kuo-lattice-33002-1024-1048576.txt${args:+ $args}\`), $(date -u +%Y-%m-%d), commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')."
    echo "Ours: smpi_lattice_z, embedded in 2^0 .. 2^20 for weighted P_2 with gamma_j = 1/j^2"
    echo "(scripts/gen_lattice_table.c); Kuo's: embedded in 2^10 .. 2^20 (its first 128 components,"
    echo "bench/data), built for weights the file does not state: the 1/j^2 rows favour ours by"
    echo "construction; the 0.5^j rows and the integrands favour neither. Both at n = 2^m, where the"
    echo "radical-inverse order of the sequence does not matter."
    echo
    "$B" bench/data/kuo-lattice-33002-1024-1048576.txt $args
    echo
} > "$md.tmp"
mv "$md.tmp" "$md"
cat "$md"
