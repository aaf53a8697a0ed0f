#!/usr/bin/python3
"""The table and figure of scripts/readings_study.sh's TSV (docs/readings.md, "Measured effects").

    readings_summary.py readings.tsv --duration S --figure out.png > table.md

Per reading and environment: the share of valid bodies, the body size and the fitness (median and
quartiles over the valid bodies), and how the reading reorders the genomes against the default
(Spearman's rank correlation over the genomes valid under both). Plain Python (no numpy), and
gnuplot for the figure, as the report's figures.
"""
import argparse
import collections
import csv
import os
import subprocess


def quantile(values, q):
    """Linear interpolation between order statistics (R's type 7)."""
    v = sorted(values)
    if not v:
        return float("nan")
    h = (len(v) - 1) * q
    lo = int(h)
    return v[lo] + (h - lo) * (v[min(lo + 1, len(v) - 1)] - v[lo])


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return r


def spearman(a, b):
    if len(a) < 3:
        return float("nan")
    ra, rb = ranks(a), ranks(b)
    ma, mb = sum(ra) / len(ra), sum(rb) / len(rb)
    cov = sum((x - ma) * (y - mb) for x, y in zip(ra, rb))
    var = (sum((x - ma) ** 2 for x in ra) * sum((y - mb) ** 2 for y in rb)) ** 0.5
    return cov / var if var else float("nan")


def read(path):
    rows = collections.OrderedDict()  # (n, env) -> rows
    with open(path) as f:
        for r in csv.DictReader(f, delimiter="\t"):
            rows.setdefault((int(r["n"]), r["env"]), []).append(r)
    return rows


def fitness_by_seed(rows):
    return {int(r["seed"]): float(r["fitness"]) for r in rows if r["valid"] == "1" and r["fitness"]}


def fmt(x, digits=3):
    return "–" if x != x else f"{x:.{digits}g}"


def table(groups, duration):
    out = [f"Each row: the same genomes (the first genome of seeds 1–N), {duration} s of locomotion. "
           "Fitness and size over the valid bodies: median [quartiles]. ρ: Spearman's rank "
           "correlation of the genomes' fitness with the default's (1: the same order).", "",
           "| reading | env | valid | voxels | muscle share | fitness | ρ vs default | diverged |",
           "|---|---|---|---|---|---|---|---|"]
    defaults = {env: fitness_by_seed(rows) for (n, env), rows in groups.items() if n == 1}
    for (n, env), rows in sorted(groups.items()):
        valid = [r for r in rows if r["valid"] == "1"]
        sizes = [int(r["voxels"]) for r in valid]
        muscle = [int(r["muscle"]) / int(r["voxels"]) for r in valid]
        fit = fitness_by_seed(rows)
        f = list(fit.values())
        both = sorted(set(fit) & set(defaults.get(env, {})))
        rho = spearman([defaults[env][s] for s in both], [fit[s] for s in both]) if n != 1 else 1.0
        diverged = sum(1 for r in rows if r["diverged"] == "1")
        out.append(
            f"| {rows[0]['reading']} | {env} | {len(valid)}/{len(rows)} | "
            f"{fmt(quantile(sizes, .5))} [{fmt(quantile(sizes, .25))}, {fmt(quantile(sizes, .75))}] | "
            f"{fmt(quantile(muscle, .5), 2)} | "
            f"{fmt(quantile(f, .5))} [{fmt(quantile(f, .25))}, {fmt(quantile(f, .75))}] | "
            f"{fmt(rho, 2)} | {diverged} |")
    return "\n".join(out) + "\n"


def figure(groups, path, work):
    """Box plots of the fitness, one panel per environment, one box per reading (log scale); the
    numbers and the gnuplot script stay in `work`."""
    labels = {n: rows[0]["label"] for (n, e), rows in groups.items()}
    plots = []  # (env, data file, the readings of its blocks)
    for env in ("ground", "water"):
        data, blocks = os.path.join(work, f"fitness-{env}.dat"), []
        with open(data, "w") as f:
            for (n, e), rows in sorted(groups.items()):
                values = fitness_by_seed(rows).values()
                if e == env and values:
                    f.write("".join(f"{v!r}\n" for v in values) + "\n\n")
                    blocks.append(n)
        plots.append((env, data, blocks))
    last = max(labels)
    xtics = ", ".join(f"'{labels[n]}' {n}" for n in sorted(labels))
    script = [
        "set terminal pngcairo size 1200,520 font 'sans,10'", f"set output '{path}'",
        "set multiplot layout 1,2", "set style fill solid 0.3", "set boxwidth 0.6",
        "set logscale y", "set ylabel 'fitness'", f"set xrange [0.5:{last + 0.5}]",
        f"set xtics ({xtics}) rotate by -45", "unset key", "set grid ytics"]
    for env, data, blocks in plots:
        boxes = ", ".join(f"'{data}' index {k} using ({n}):1 with boxplot lc rgb '#4477aa' pointsize 0.4"
                          for k, n in enumerate(blocks))
        script += [f"set title '{env}'", "plot " + boxes]
    script.append("unset multiplot")
    gp = os.path.join(work, "readings-study.gp")
    with open(gp, "w") as f:
        f.write("\n".join(script) + "\n")
    subprocess.run(["gnuplot", gp], check=True)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("tsv")
    p.add_argument("--duration", required=True)
    p.add_argument("--figure", required=True)
    a = p.parse_args()
    groups = read(a.tsv)
    print(table(groups, a.duration), end="")
    figure(groups, a.figure, os.path.dirname(os.path.abspath(a.tsv)))


if __name__ == "__main__":
    main()
