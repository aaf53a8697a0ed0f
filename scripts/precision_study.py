#!/usr/bin/env python3
"""Compares the float and double fitness distributions of scripts/precision_study.sh's OUT_DIR.

Per environment: the number of robots, medians and quartiles of each precision, the median of the
per-robot differences, the share of robots whose fitness agrees within 1 %, and the two-sample
Kolmogorov-Smirnov statistic D with its asymptotic p-value (no SciPy needed). Writes
OUT_DIR/fitness.csv and OUT_DIR/summary.md.
"""
import glob
import json
import math
import os
import sys


def quantile(xs, q):
    xs = sorted(xs)
    pos = q * (len(xs) - 1)
    lo = math.floor(pos)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)


def ks(a, b):
    """Two-sample KS statistic and its asymptotic p-value (Kolmogorov distribution)."""
    a, b = sorted(a), sorted(b)
    i = j = 0
    d = 0.0
    while i < len(a) and j < len(b):
        x = min(a[i], b[j])
        while i < len(a) and a[i] <= x:
            i += 1
        while j < len(b) and b[j] <= x:
            j += 1
        d = max(d, abs(i / len(a) - j / len(b)))
    n = len(a) * len(b) / (len(a) + len(b))
    lam = (math.sqrt(n) + 0.12 + 0.11 / math.sqrt(n)) * d
    p = 2 * sum((-1) ** (k - 1) * math.exp(-2 * k * k * lam * lam) for k in range(1, 101))
    return d, min(max(p, 0.0), 1.0)


def load(out):
    rows = {}
    for path in glob.glob(os.path.join(out, "json", "*.json")):
        seed, env, precision = os.path.basename(path)[:-5].split("-")
        with open(path) as f:
            line = f.readline()
        if not line.startswith("{"):
            continue
        j = json.loads(line)
        rows[(int(seed), env, precision)] = j
    return rows


def main(out):
    rows = load(out)
    with open(os.path.join(out, "fitness.csv"), "w") as f:
        f.write("seed,env,precision,fitness,voxels,diverged\n")
        for (seed, env, p), j in sorted(rows.items()):
            f.write(f"{seed},{env},{p},{j['fitness']!r},{j['voxels']},{int(j['diverged'])}\n")
    lines = ["| env | robots | precision | median | Q1 | Q3 | diverged |", "|---|---|---|---|---|---|---|"]
    notes = []
    for env in ("ground", "water"):
        seeds = sorted({s for (s, e, p) in rows if e == env and (s, e, "float") in rows and (s, e, "double") in rows})
        fit = {p: [rows[(s, env, p)]["fitness"] for s in seeds] for p in ("float", "double")}
        for p in ("double", "float"):
            div = sum(rows[(s, env, p)]["diverged"] for s in seeds)
            lines.append(f"| {env} | {len(seeds)} | {p} | {quantile(fit[p], 0.5):.4f} | {quantile(fit[p], 0.25):.4f} | "
                         f"{quantile(fit[p], 0.75):.4f} | {div} |")
        d, pval = ks(fit["float"], fit["double"])
        diffs = [a - b for a, b in zip(fit["float"], fit["double"])]
        close = sum(abs(a - b) <= 0.01 * max(abs(b), 1e-12) for a, b in zip(fit["float"], fit["double"]))
        notes.append(f"- {env}: KS D = {d:.3f}, p = {pval:.3f}; median of float - double per robot "
                     f"{quantile(diffs, 0.5):+.4f} (quartiles {quantile(diffs, 0.25):+.4f}, {quantile(diffs, 0.75):+.4f}); "
                     f"{close} of {len(seeds)} robots within 1 %")
    text = "\n".join(lines + [""] + notes) + "\n"
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(text)
    print(text, end="")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
