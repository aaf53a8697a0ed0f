#!/usr/bin/env python3
"""Scores every run's final best robots in every environment of a results folder's conditions,
and compares the conditions environment by environment (docs/environments.md, "River against
water").

    scripts/cross_evaluate.py RESULTS [--evovox build/evovox] [--tsv FILE] [--figure FILE.png]

Each run's final best robot of each objective (RESULTS/<condition>/run-NNN/best/<env>/, the last
file) is scored with `evovox evaluate ROBOT --env E1,E2,... --json`, under its run's config.toml,
in every environment any condition of RESULTS evolves for. Written to --tsv (one row per robot and
environment): the fitness, D_box and D_robot, how far the robot's centre of mass moved along x
(towards the box) and y and the box along x, in voxel lengths, and the body (voxels, bone, fat,
muscle share). Printed: for each environment, each condition's mean with its 95 % t interval, and
the two-sided Mann-Whitney test between every two conditions (evovox.mean_interval and
evovox.mann_whitney: the report's statistics). --figure draws, with gnuplot, a panel per
environment of the fitness and of the robot's x displacement there, each run a point and each
condition's mean a bar. Needs the evovox Python module (docs/python.md).
"""
import argparse
import itertools
import json
import pathlib
import subprocess
import sys

import evovox

MEASURES = ["fitness", "d_box", "d_robot", "robot_dx", "robot_dy", "box_dx"]


def runs_of(results):
    """(condition, run folder) for every run folder, conditions sorted by name."""
    for condition in sorted(p for p in results.iterdir() if p.is_dir()):
        for run in sorted(condition.glob("run-*")):
            if (run / "best").is_dir():
                yield condition.name, run


def final_best(run):
    """{objective environment: its final best robot file} of a run."""
    out = {}
    for env_dir in sorted((run / "best").iterdir()):
        files = sorted(env_dir.glob("gen-*.json"))
        if files:
            out[env_dir.name] = files[-1]
    return out


def score(evovox_bin, robot, envs):
    """One dict per environment, from `evovox evaluate --json`, with the displacements added."""
    done = subprocess.run([evovox_bin, "evaluate", str(robot), "--env", ",".join(envs), "--json"],
                          check=True, capture_output=True, text=True)
    body = json.loads(robot.read_text())
    voxel = body["voxel_size"]
    counts = body["counts"]
    muscle = counts.get("hard muscle", 0) + counts.get("soft muscle", 0)
    rows = []
    for line in done.stdout.splitlines():
        r = json.loads(line)
        r["robot_dx"] = (r["robot_end"][0] - r["robot_start"][0]) / voxel
        r["robot_dy"] = (r["robot_end"][1] - r["robot_start"][1]) / voxel
        r["box_dx"] = (r["box_end"][0][0] - r["box_start"][0][0]) / voxel
        r.update(voxels=body["voxel_count"], bone=counts.get("bone", 0), fat=counts.get("fat", 0),
                 muscle_share=muscle / body["voxel_count"])
        rows.append(r)
    return rows


def summary(conditions, values_of):
    """Each condition's mean [95 % t interval] (n), then the Mann-Whitney test of every two."""
    parts, tests = [], []
    for c in conditions:
        m = evovox.mean_interval(values_of(c))
        parts.append(f"{c} {m['mean']:.3f} [{m['lo']:.3f}, {m['hi']:.3f}] (n {m['n']})")
    for a, b in itertools.combinations(conditions, 2):
        t = evovox.mann_whitney(values_of(a), values_of(b))
        tests.append(f"{a} vs {b}: U {t['u']:g}, p {t['p']:.3g}{'' if t['exact'] else ' (ties: normal approx.)'}")
    return "; ".join(parts) + " | " + "; ".join(tests)


def draw(figure, conditions, envs, sample):
    """Panels of fitness and robot_dx per environment: runs as points, means as bars."""
    blocks, plots = [], []
    for row, measure in enumerate(["fitness", "robot_dx"]):
        for col, env in enumerate(envs):
            points = []
            for k, c in enumerate(conditions):
                values = sample(c, env, measure)
                mean = evovox.mean_interval(values)["mean"]
                points += [f"{k} {v:.6g} {mean:.6g}" for v in values]
            blocks.append("\n".join(points))
            label = "fitness" if measure == "fitness" else "robot x move (voxel lengths, + to the box)"
            plots.append((f"scored in {env}", label, len(blocks) - 1))
    xtics = ", ".join(f'"{c}" {k}' for k, c in enumerate(conditions))
    script = [f'set terminal pngcairo size {420 * len(envs)},720 font ",10"', f'set output "{figure}"',
              f"set multiplot layout 2,{len(envs)}", f"set xtics ({xtics})", "set xrange [-0.6:%g]" % (len(conditions) - 0.4),
              "set xlabel 'evolved in'", "set key off", "set grid ytics", "set boxwidth 0.5"]
    for title, label, index in plots:
        script += [f'set title "{title}"', f'set ylabel "{label}"',
                   f"plot $d{index} using 1:3 with boxes fill transparent solid 0.25 lc rgb '#1f77b4', "
                   f"$d{index} using 1:2 with points pt 7 ps 0.8 lc rgb '#000000'"]
    script.append("unset multiplot")
    data = "".join(f"$d{i} << EOD\n{b}\nEOD\n" for i, b in enumerate(blocks))
    subprocess.run(["gnuplot"], input=data + "\n".join(script) + "\n", check=True, text=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", type=pathlib.Path)
    parser.add_argument("--evovox", default="evovox", help="the program (default: evovox on PATH)")
    parser.add_argument("--tsv", type=pathlib.Path, help="write every score here")
    parser.add_argument("--figure", type=pathlib.Path, help="draw the fitness and x displacements here (PNG)")
    args = parser.parse_args()
    runs = list(runs_of(args.results))
    if not runs:
        sys.exit(f"{args.results}: no run folders with best robots (RESULTS/<condition>/run-NNN/best/)")
    envs = sorted({env for _, run in runs for env in final_best(run)})

    rows = []
    for condition, run in runs:
        for objective, robot in final_best(run).items():
            for r in score(args.evovox, robot, envs):
                rows.append(dict(condition=condition, run=run.name, objective=objective, **r))

    columns = ["condition", "run", "objective", "env"] + MEASURES + ["voxels", "bone", "fat", "muscle_share"]
    if args.tsv:
        with args.tsv.open("w") as out:
            out.write("\t".join(columns) + "\n")
            for r in rows:
                out.write("\t".join(f"{r[c]:.6g}" if isinstance(r[c], float) else str(r[c]) for c in columns) + "\n")

    # A condition's robots in an environment: one per run, its objective's (for a condition over
    # several environments, the robot of the environment scored, else the condition's one robot).
    def sample(condition, env, measure):
        chosen = {}
        for r in rows:
            if r["condition"] == condition and r["env"] == env:
                if r["run"] not in chosen or r["objective"] == env:
                    chosen[r["run"]] = r[measure]
        return list(chosen.values())

    conditions = sorted({c for c, _ in runs})
    for env in envs:
        print(f"== scored in {env}")
        for measure in MEASURES:
            print(f"  {measure}: " + summary(conditions, lambda c: sample(c, env, measure)))
    if args.figure:
        draw(args.figure, conditions, envs, sample)
    print("== bodies (the robots scored above)")
    for measure in ["voxels", "bone", "fat", "muscle_share"]:
        print(f"  {measure}: " + summary(conditions, lambda c: sample(c, envs[0], measure)))


if __name__ == "__main__":
    main()
