#!/bin/sh
# poisson and bridson in 3-D and 4-D against scipy.stats.qmc.PoissonDisk at
# the same minimum distance (scipy's radius R is the distance; sampgen's -r
# is the half distance, R / 2), torus off: the seconds to make the set, the
# points that fit, the minimum distance measured (scipy's cKDTree).
# sampgen's count: the "placed only X" of a run asking for more than fit
# (the tool takes no N = 0); its time: a run asking for that count.
# Usage: bench_bluenoise_nd.sh BIN BENCHBIN; prints a markdown table.
BIN=$1
# the first python3 with scipy: on PATH, else Debian's (python3-scipy)
PY=
for p in python3 /usr/bin/python3; do
    if command -v "$p" >/dev/null 2>&1 && "$p" -c 'import scipy.stats, scipy.spatial' 2>/dev/null; then
        PY=$p
        break
    fi
done
if [ -z "$PY" ]; then
    echo "bench_bluenoise_nd: python3 with scipy not found (apt-get install python3-scipy): skipped"
    exit 0
fi
exec "$PY" - "$BIN" <<'PY'
import subprocess, sys, time, re, os, tempfile
import numpy as np, scipy
from scipy.stats import qmc
from scipy.spatial import cKDTree
b = sys.argv[1]
def mind(x):
    d, _ = cKDTree(x).query(x, k=2)
    return d[:, 1].min()
print("scipy %s (Debian 12's python3-scipy), numpy %s; seconds are wall-clock on a shared machine" % (scipy.__version__, np.__version__))
print()
print("| d | R | scipy PoissonDisk (ncandidates 30) s | points | min dist | sampgen bridson s | points | min dist | sampgen poisson s | points | min dist |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
tmp = tempfile.mkdtemp()
# scipy 1.10's PoissonDisk takes 87 s at d = 3, R = 0.05 and 267 s at 0.03
# here: make bench runs the small radii, FULL=1 those too
cases = [(3, 0.1), (3, 0.07), (4, 0.18), (4, 0.14)]
if os.environ.get("FULL") == "1":
    cases += [(3, 0.05), (3, 0.03), (4, 0.1)]
for d, R in cases:
    t = time.perf_counter()
    xs = qmc.PoissonDisk(d, radius=R, seed=1).fill_space()
    ts = time.perf_counter() - t
    row = ["%d" % d, "%g" % R, "%.3f" % ts, "%d" % len(xs), "%.4f" % mind(xs)]
    for s in ("bridson", "poisson"):
        p = subprocess.run([b + "/sampgen", "-s", s, "-d", str(d), "-r", repr(R / 2), "-n", "67108864", "-q"],
                           capture_output=True, text=True)
        m = re.search(r"placed only (\d+)", p.stderr)
        n = int(m.group(1)) if m else 0
        out = os.path.join(tmp, "p.txt")
        t = time.perf_counter()
        subprocess.run([b + "/sampgen", "-s", s, "-d", str(d), "-r", repr(R / 2), "-n", str(n), "-q", "-o", out], check=True)
        tb = time.perf_counter() - t
        x = np.loadtxt(out)
        row += ["%.3f" % tb, "%d" % len(x), "%.4f" % mind(x)]
    print("| " + " | ".join(row) + " |")
PY
