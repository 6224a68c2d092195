"""Speed against accuracy from the Python bindings: the README's stability
chart (bench/stability/, docs/stability.csv) for the tests side and stabs.

For each degeneracy scale eps = 2^-k (k = 1..60) and n = 2..5 it draws
near-degenerate cases as bench/stability/cases.hpp does (side: n+1 points
within eps of a common hyperplane; stabs: a simplex and a line through a
point within eps of one of its boundary facets), answers them in one batch
call per kernel (nvis.side_many, nvis.stabs_many), and counts the answers
that differ from the exact kernel's. It plots, per test, the time per
operation against the failure rate over the whole sweep, one point per
kernel and n, and writes SVG and PNG (matplotlib) plus the CSV.

    python3 python/examples/stability.py [--out DIR] [--cases 200] [--step 1]
"""
import argparse
import csv
import time
from pathlib import Path

import numpy as np

import nvis

KERNELS = ("double", "filtered", "exact")


def simplex(rng, m, n):
    """m random simplices of n points in [-1, 1]^n (they span hyperplanes)."""
    return rng.uniform(-1, 1, size=(m, n, n))


def combination(rng, base, count, convex):
    """count points per case, affine (or convex) combinations of base's points."""
    m, k, _ = base.shape
    w = rng.uniform(0 if convex else -1, 1, size=(m, count, k))
    if convex:
        w /= w.sum(axis=2, keepdims=True)
    else:
        w[:, :, -1] = 1 - w[:, :, :-1].sum(axis=2)
    return np.einsum("mck,mkn->mcn", w, base)


def nudge(rng, p, eps):
    return p + eps * (1 + np.abs(p)) * rng.uniform(-1, 1, size=p.shape)


def side_cases(rng, m, n, eps):
    rows = nudge(rng, combination(rng, simplex(rng, m, n), n + 1, False), eps)
    return rows[:, :2], rows[:, 2:]


def stabs_cases(rng, m, n, eps):
    faces = simplex(rng, m, n)
    p = nudge(rng, combination(rng, faces[:, : n - 1], 1, False), eps)[:, 0]
    q = rng.uniform(-2, 2, size=(m, n))
    return np.stack([p, q], axis=1), faces


TESTS = {"side": (side_cases, nvis.side_many), "stabs": (stabs_cases, nvis.stabs_many)}


def timed(f, *args, kernel):
    t0 = time.perf_counter()
    out = f(*args, kernel=kernel)
    return out, time.perf_counter() - t0


def sweep(cases, step, seed=1):
    """Rows of (n, kernel, test, cases, failures, ns_per_op) over the sweep."""
    rng = np.random.default_rng(seed)
    rows = []
    for test, (make, batch) in TESTS.items():
        for n in range(2, 6):
            fails = {k: 0 for k in KERNELS}
            secs = {k: 0.0 for k in KERNELS}
            total = 0
            for k2 in range(1, 61, step):
                args = make(rng, cases, n, 2.0 ** -k2)
                truth, _ = timed(batch, *args, kernel="exact")
                for kernel in KERNELS:
                    got, s = timed(batch, *args, kernel=kernel)
                    fails[kernel] += int((got != truth).sum())
                    secs[kernel] += s
                total += cases
            for kernel in KERNELS:
                rows.append((n, kernel, test, total, fails[kernel], 1e9 * secs[kernel] / total))
    return rows


def plot(rows, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(TESTS), figsize=(11, 4.5))
    for ax, test in zip(axes, TESTS):
        for i, kernel in enumerate(KERNELS):
            pts = [(r[5], 100 * r[4] / r[3], r[0]) for r in rows if r[2] == test and r[1] == kernel]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], label=kernel, color=f"C{i}")
            for x, y, n in pts:
                ax.annotate(str(n), (x, y), textcoords="offset points", xytext=(5, 4), fontsize=8, color=f"C{i}")
        ax.set_xscale("log")
        ax.set_xlabel("time per operation, batch call (ns)")
        ax.set_ylabel("failures (%)")
        ax.set_title(f"{test} (labels: n)")
        ax.grid(True, alpha=0.4)
        ax.legend(fontsize=8)
    fig.suptitle("nvis from Python: speed against accuracy over eps = 2^-1..2^-60")
    fig.tight_layout()
    for ext in ("svg", "png"):
        fig.savefig(out / f"stability-python.{ext}", dpi=100)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=Path("out/python"))
    ap.add_argument("--cases", type=int, default=200, help="cases per scale, n and test")
    ap.add_argument("--step", type=int, default=1, help="step of k in eps = 2^-k")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    rows = sweep(args.cases, args.step)
    with open(args.out / "stability-python.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["n", "kernel", "test", "cases", "failures", "ns_per_op"])
        w.writerows(rows)
    bad = [r for r in rows if r[1] == "filtered" and r[4]]
    if bad:
        raise SystemExit(f"Filtered differs from Exact: {bad}")
    plot(rows, args.out)
    print(f"stability: {args.out}/stability-python.svg, .png and .csv ({len(rows)} points)")


if __name__ == "__main__":
    main()
