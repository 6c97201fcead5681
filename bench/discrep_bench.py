#!/usr/bin/env python3
"""discrep against scipy, side by side: times, ratios and relative errors.

usage: discrep_bench.py BIN BENCHBIN [quick]
(DISCREP_DIMS="4 8" and DISCREP_EXPS="12 14" restrict the dimensions and
the exponents of N)

Point sets: Owen-scrambled Sobol' from sampgen (.f64).  Ours: bench_discrep
(the library, every core).  Peers: scipy.stats.qmc.discrepancy (L2-star, CD,
WD, MD; O(N^2 d), one thread) and scipy.spatial.cKDTree (mindist, meandist).
References: quad precision (bench_discrep ... ref): O(N^2) textbook formulas
where affordable, an O(N log N) quad sweep for l2star in 2-D at every N.
Relative errors are of the discrepancy itself (sqrt of the square)."""
import os
import subprocess
import sys
import time

import numpy as np

try:
    from scipy.stats import qmc
    from scipy.spatial import cKDTree
    HAVE_SCIPY = True
except ImportError:
    HAVE_SCIPY = False

BIN, BENCHBIN = sys.argv[1], sys.argv[2]
QUICK = len(sys.argv) > 3
OUT = "bench/out"
JOBS = os.cpu_count() or 1

SCIPY_NAME = {"l2star": "L2-star", "cd": "CD", "wd": "WD", "md": "MD"}
PAIR = ["l2star", "cd", "wd", "md", "sd", "gl2", "ul2", "diaphony"]


def points(n, d):
    path = f"{OUT}/sobol_{n}_{d}.f64"
    if not os.path.exists(path):
        subprocess.run([f"{BIN}/sampgen", "-s", "sobol", "--scramble", "owen", "-n", str(n),
                        "-d", str(d), "--seed", "7", "-o", path], check=True)
    return path


def ours(path, d, m, ref, jobs=None):
    """(value, wall s, CPU s, reference or None) of bench_discrep on `jobs` threads."""
    args = [f"{BENCHBIN}/bench_discrep", path, str(d), m, str(jobs or JOBS)] + (["ref"] if ref else [])
    f = subprocess.run(args, check=True, capture_output=True, text=True).stdout.split()
    return float(f[0]), float(f[1]), float(f[2]), (float(f[3]) if ref else None)


def scipy_l2(x, m):
    """scipy's value (squared) and its CPU time (one thread: CPU time is the
    work, whatever the load of the shared machine)."""
    t = time.process_time()
    v = qmc.discrepancy(x, method=SCIPY_NAME[m])
    t = time.process_time() - t
    return (v * v if m == "l2star" else v), t   # scipy: l2star unsquared, the others squared


def scipy_nn(x, m):
    t = time.process_time()
    dist, _ = cKDTree(x).query(x, k=2)
    v = dist[:, 1].min() if m == "mindist" else dist[:, 1].mean()
    return v, time.process_time() - t


def rel(a, b):
    if a is None or b is None or b == 0:
        return ""
    return f"{abs(a - b) / abs(b):.1e}"


def row(d, n, m, ot, st, oe, se, o1=None):
    """ot: ours on every core (wall); o1: ours on one thread (CPU); st: scipy (CPU)."""
    ratio = f"{st / ot:.1f}" if st is not None and ot > 0 else ""
    ratio1 = f"{st / o1:.1f}" if st is not None and o1 else ""
    sts = f"{st:.4f}" if st is not None else "--"
    o1s = f"{o1:.4f}" if o1 is not None else ""
    print(f"| {d} | 2^{n.bit_length() - 1} | {m} | {o1s} | {ot:.4f} | {sts} | {ratio1} | {ratio} "
          f"| {oe} | {se} |", flush=True)


def main():
    os.makedirs(OUT, exist_ok=True)
    if not HAVE_SCIPY:
        print("scipy is not importable: peer columns skipped")
    print(f"threads: {JOBS}; seconds: ours -j 1 as CPU time, ours -j {JOBS} as wall clock, "
          "scipy (one thread) as CPU time; shared machine: noisy\n")
    print(f"| d | N | measure | ours -j 1 (s) | ours -j {JOBS} (s) | scipy (s) | scipy/ours -j 1 "
          f"| scipy/ours -j {JOBS} | our rel.err | scipy rel.err |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    exps = [10, 12, 14] if QUICK else [10, 12, 14, 15, 16, 18, 20]
    if os.environ.get("DISCREP_EXPS"):
        exps = [int(v) for v in os.environ["DISCREP_EXPS"].split()]
    dims = [int(v) for v in os.environ.get("DISCREP_DIMS", "2 4 8").split()]
    for d in dims:
        for e in exps:
            n = 1 << e
            if d > 2 and e > (16 if not QUICK else 12):
                continue
            path = points(n, d)
            x = np.fromfile(path, dtype="<f8").reshape(n, d)
            for m in PAIR:
                fast = d <= 2 or (d == 4 and m in ("l2star", "gl2", "ul2"))  # sweep / Heinrich
                if not fast and e > 15:
                    continue   # O(N^2): 2^16 and up take minutes on this shared machine
                want_ref = (d == 2 and m == "l2star") or e == 10
                ov, ot, _, rv = ours(path, d, m, want_ref)
                o1 = ours(path, d, m, False, 1)[2] if d > 2 or e <= 16 else None
                sv = st = None
                scipy_cap = 15
                if HAVE_SCIPY and m in SCIPY_NAME and e <= scipy_cap:
                    sv, st = scipy_l2(x, m)
                oe = rel(np.sqrt(ov), np.sqrt(rv)) if rv else ""
                se = rel(np.sqrt(sv), np.sqrt(rv)) if rv and sv is not None else ""
                row(d, n, m, ot, st, oe, se, o1)
            for m in ("mindist", "meandist"):
                if d == 8 and e > 14:
                    continue
                ov, ot, _, _ = ours(path, d, m, False)
                o1 = ours(path, d, m, False, 1)[2]
                sv = st = None
                if HAVE_SCIPY:
                    sv, st = scipy_nn(x, m)
                row(d, n, m, ot, st, rel(ov, sv) + " (vs scipy)" if sv else "", "", o1)
            if d == 2 or (d == 3 and e <= 12):
                ov, ot, _, _ = ours(path, d, "star", False)
                row(d, n, "star", ot, None, "", "")


if __name__ == "__main__":
    main()
