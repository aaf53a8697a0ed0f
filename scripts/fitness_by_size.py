#!/usr/bin/env python3
"""How the fitness of every evaluated robot of a results folder goes with its size: for each
condition and each environment it is scored in, the robots grouped by voxel count, with how many
touch the box (fitness > 1, the paper's mark in Fig. 4) and their median and best fitness
(docs/reproduction.md, "Where it stands").

    scripts/fitness_by_size.py RESULTS [--edges 5,10,20,40,80,160]

Read from every run's individuals.csv (docs/evolve.md, "Results"): one row per evaluated
individual, every generation, so a body that selection keeps making counts each time it is made,
and the sample is what the search tried, not a random draw of bodies. Diverged evaluations are
left out. Plain Python: no module needed.
"""
import argparse
import csv
import pathlib
import statistics
import sys

TOUCH = 1.0  # fitness above 1: the box moved (Eq. 10, docs/task.md)


def classes(edges):
    """(low, high) voxel counts of each class: 1-e1, e1+1-e2, ..., past the last edge."""
    lows = [1] + [e + 1 for e in edges]
    return list(zip(lows, edges + [None]))


def fitnesses(results):
    """{(condition, env): [(voxels, fitness)]} over every run's individuals.csv."""
    out = {}
    for table in sorted(results.glob("*/run-*/individuals.csv")):
        condition = table.parent.parent.name
        with table.open(newline="") as f:
            for row in csv.DictReader(f):
                for column, value in row.items():
                    if column.startswith("fitness_") and value != "":
                        out.setdefault((condition, column[len("fitness_"):]), []).append(
                            (int(row["voxels"]), float(value)))
    return out


def table(scored, edges):
    """The rows of one condition and environment: class, evaluations, touching, median, best."""
    rows = []
    for low, high in classes(edges):
        values = sorted(f for n, f in scored if n >= low and (high is None or n <= high))
        if values:
            label = f"{low}-{high}" if high is not None else f"> {low - 1}"
            touching = sum(f > TOUCH for f in values)
            rows.append((label, len(values), touching, statistics.median(values), values[-1]))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", type=pathlib.Path)
    parser.add_argument("--edges", default="5,10,20,40,80,160",
                        help="upper voxel counts of the classes, increasing (default 5,10,20,40,80,160)")
    args = parser.parse_args()
    try:
        edges = [int(e) for e in args.edges.split(",")]
    except ValueError:
        edges = []
    if not edges or any(e < 1 for e in edges) or edges != sorted(set(edges)):
        print(f"fitness_by_size.py: error: --edges: expected increasing whole numbers >= 1 (5,10,20), got "
              f"'{args.edges}'", file=sys.stderr)
        return 1
    scored = fitnesses(args.results)
    if not scored:
        print(f"fitness_by_size.py: error: {args.results}: no runs with individuals.csv "
              "(RESULTS/<condition>/run-NNN/individuals.csv)", file=sys.stderr)
        return 1
    print("| condition | scored in | voxels | evaluations | touch the box (fitness > 1) | median fitness | best |")
    print("|---|---|---|---|---|---|---|")
    for (condition, env), values in sorted(scored.items()):
        for label, n, touching, median, best in table(values, edges):
            print(f"| {condition} | {env} | {label} | {n} | {touching} ({100 * touching / n:.0f} %) | {median:.3g} "
                  f"| {best:.3g} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
