#!/usr/bin/env python3
"""Evolves one experiment under several variants of its settings, each in its own results folder,
and compares the variants' final best robots with the report's statistics (docs/reproduction.md,
"The readings study").

    scripts/evolve_variants.py STUDY.toml OUT [--threads N] [--stop-after D] [--compare-only]

STUDY.toml names the experiment and its variants:

    config = "../reproduction.toml"        # the experiment, relative to STUDY.toml
    baseline = "default"                   # the variant the others are tested against
    [set]                                  # settings of every variant (evovox.evolve's set=)
    "experiment.conditions" = ["ground"]
    [variants.default]                     # one table a variant: its own settings (may be empty)
    [variants.crossover-output]
    "evolution.crossover_units" = "output"
    [paper]                                # optional: the paper's value of a measure
    "ground.voxels" = 110

Each variant is `evovox evolve --config CONFIG --set KEY=VALUE... --resume` in OUT/<variant>/
(evovox.evolve, so every key and value is checked by the program, with its messages). Running the
script again continues where it stopped; --stop-after bounds the whole study's time, and a study
stopped by it exits with 6, as `evovox evolve` does ("incomplete, resume").

Once every variant's runs are complete (or at once, with --compare-only, which evolves nothing:
for a study whose folders are kept without their checkpoints) it compares them at their last
common generation: for each condition and each objective environment E of it, the best robot's
fitness, voxels, muscle share (%) and static voxels (bone + fat), from the runs' generations.csv.
Printed, and written as
OUT/summary.tsv and OUT/summary.md: each variant's mean with its 95 % t interval over the runs, and
the two-sided Mann-Whitney U test against the baseline (evovox.mean_interval, evovox.mann_whitney).
A measure with a [paper] value also says whether the variant moves it towards the paper's: its
mean is nearer the paper's than the baseline's, and p < 0.05.

Exit status, as `evovox evolve`'s (README, "Exit codes"): 0 done, 1 a study file or setting
refused (nothing run), 3 a results folder that could not be written, read or is in use, 6 stopped by
--stop-after, 130 interrupted (Ctrl-C); finished generations are kept in each case.
Needs the evovox Python module (docs/python.md).
"""
import argparse
import csv
import os
import pathlib
import re
import statistics
import sys
import time
import tomllib

import evovox

INCOMPLETE = 6  # `evovox evolve`'s status for "stopped by --stop-after, resume to continue"
MEASURES = ["fitness", "voxels", "muscle_share", "static_voxels"]
STUDY_KEYS = {"config", "baseline", "set", "variants", "paper"}


class StudyError(Exception):
    """A study file that cannot be used: the message names the file and the key."""


def read_study(path):
    """The study file, checked: {config (a path), baseline, set, variants, paper}."""
    try:
        study = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise StudyError(f"{path}: {e}") from e
    unknown = sorted(set(study) - STUDY_KEYS)
    if unknown:
        raise StudyError(f"{path}: {unknown[0]}: expected one of {', '.join(sorted(STUDY_KEYS))}")
    for key, kind, what in [("config", str, "a path"), ("baseline", str, "a variant's name"),
                            ("set", dict, "a table of settings"), ("variants", dict, "a table of variants"),
                            ("paper", dict, "a table of the paper's values")]:
        if key in study and not isinstance(study[key], kind):
            raise StudyError(f"{path}: {key}: expected {what}, got {study[key]!r}")
    for key in ["config", "variants"]:
        if key not in study:
            raise StudyError(f"{path}: {key}: missing")
    variants = study["variants"]
    if not variants:
        raise StudyError(f"{path}: variants: expected at least one variant ([variants.NAME])")
    for name, settings in variants.items():
        if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_-]*", name):  # it names a folder in OUT, and only there
            raise StudyError(f"{path}: variants.{name}: expected a name of letters, digits, '-' and '_' (it names "
                             "the variant's results folder)")
        if not isinstance(settings, dict):
            raise StudyError(f"{path}: variants.{name}: expected a table of settings, got {settings!r}")
    baseline = study.get("baseline", next(iter(variants), ""))
    if baseline not in variants:
        raise StudyError(f"{path}: baseline: expected one of the variants ({', '.join(variants)}), got {baseline!r}")
    for key, value in study.get("paper", {}).items():
        condition, _, measure = key.rpartition(".")
        if not condition or measure not in MEASURES or isinstance(value, bool) or not isinstance(value, (int, float)):
            raise StudyError(f"{path}: paper.{key}: expected CONDITION.MEASURE = a number, MEASURE one of "
                             f"{', '.join(MEASURES)}")
    config = pathlib.Path(os.path.normpath(path.parent / study["config"]))
    study = dict(config=config, baseline=baseline, set=study.get("set", {}), variants=variants,
                 paper=study.get("paper", {}))
    # Every variant's settings checked by the program before any runs.
    for name in variants:
        try:
            evovox.resolved_config(str(study["config"]), set=settings_of(study, name))
        except ValueError as e:
            raise StudyError(f"{path}: variants.{name}: {e}") from e
    return study


def settings_of(study, name):
    """A variant's settings: every variant's, then its own."""
    return {**study["set"], **study["variants"][name]}


def evolve_all(study, out, threads, stop_after):
    """Evolves (or continues) every variant; False where --stop-after left one incomplete."""
    deadline = None if stop_after is None else time.monotonic() + stop_after
    for name in study["variants"]:
        left = None if deadline is None else deadline - time.monotonic()
        if left is not None and left <= 0:
            print(f"== {name}: not started, --stop-after reached", flush=True)
            return False
        print(f"== {name}: {study['variants'][name] or 'the settings of every variant'}", flush=True)
        done = evovox.evolve(str(study["config"]), out=str(out / name), set=settings_of(study, name),
                             threads=threads, resume=True, stop_after=left)
        if not done["complete"]:
            return False
    return True


def rows_of(run):
    """A run's generations.csv, as dicts."""
    with (run / "generations.csv").open(newline="") as f:
        return list(csv.DictReader(f))


def measures_of(row, env):
    """The best robot of objective env in a generation row: {measure: value}."""
    voxels = float(row[f"best_{env}_voxels"])
    muscle = float(row[f"best_{env}_hard_muscle"]) + float(row[f"best_{env}_soft_muscle"])
    return dict(fitness=float(row[f"best_{env}"]), voxels=voxels, muscle_share=100 * muscle / voxels,
                static_voxels=float(row[f"best_{env}_bone"]) + float(row[f"best_{env}_fat"]))


def samples(out, study):
    """(last common generation, {(variant, condition, env): {measure: one value a run}})."""
    runs = {}
    for name in study["variants"]:
        for condition in sorted(p for p in (out / name).iterdir() if p.is_dir()):
            for run in sorted(condition.glob("run-*")):
                runs.setdefault((name, condition.name), []).append(rows_of(run))
        if not any(variant == name for variant, _ in runs):
            raise FileNotFoundError(f"{out / name}: no runs (RESULTS/CONDITION/run-NNN/generations.csv)")
    generation = min(int(rows[-1]["generation"]) for all_rows in runs.values() for rows in all_rows)
    values = {}
    for (name, condition), all_rows in runs.items():
        header = all_rows[0][0].keys()
        envs = [c[len("best_"):-len("_voxels")] for c in header if c.startswith("best_") and c.endswith("_voxels")]
        for env in envs:
            at = [measures_of(next(r for r in rows if int(r["generation"]) == generation), env) for rows in all_rows]
            values[(name, condition, env)] = {m: [a[m] for a in at] for m in MEASURES}
    return generation, values


def compare(study, generation, values):
    """One row a variant, condition, environment and measure: the interval, the test, the paper."""
    rows = []
    for (name, condition, env), measured in values.items():
        base = values.get((study["baseline"], condition, env))
        for measure in MEASURES:
            m = evovox.mean_interval(measured[measure])
            row = dict(variant=name, condition=condition, env=env, measure=measure, generation=generation,
                       n=m["n"], mean=m["mean"], lo=m["lo"], hi=m["hi"], u="", p="", test="", paper="", towards="")
            if base and name != study["baseline"]:
                t = evovox.mann_whitney(measured[measure], base[measure])
                row.update(u=t["u"], p=t["p"], test="exact" if t["exact"] else "normal approximation")
            paper = study["paper"].get(f"{condition}.{measure}")
            if paper is not None:
                row["paper"] = paper
                if row["p"] != "":
                    nearer = abs(m["mean"] - paper) < abs(statistics.fmean(base[measure]) - paper)
                    row["towards"] = "yes" if nearer and row["p"] < 0.05 else "no"
            rows.append(row)
    return rows


def fmt(v):
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def write_whole(path, text):
    """path holds text or what it held before, never a part (written beside it, then renamed)."""
    partial = path.with_name(path.name + ".partial")
    partial.write_text(text)
    os.replace(partial, path)


def write_summary(out, rows):
    """OUT/summary.tsv (every column) and OUT/summary.md (a table for the docs), both printed."""
    columns = list(rows[0])
    tsv = "\t".join(columns) + "\n" + "".join("\t".join(fmt(r[c]) for c in columns) + "\n" for r in rows)
    md = ["| variant | condition | best robot of | measure | mean [95 % interval] | n | generation | "
          "vs baseline (Mann–Whitney) | paper | towards the paper |", "|" + "---|" * 10]
    for r in rows:
        test = f"U = {fmt(r['u'])}, p = {fmt(r['p'])} ({r['test']})" if r["p"] != "" else ""
        md.append(f"| {r['variant']} | {r['condition']} | {r['env']} | {r['measure']} | {fmt(r['mean'])} "
                  f"[{fmt(r['lo'])}, {fmt(r['hi'])}] | {r['n']} | {r['generation']} | {test} | {fmt(r['paper'])} "
                  f"| {r['towards']} |")
    write_whole(out / "summary.tsv", tsv)
    write_whole(out / "summary.md", "\n".join(md) + "\n")
    print("\n".join(md))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("study", type=pathlib.Path)
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("--threads", type=int, default=0, help="as evovox evolve's (default 0: every core)")
    parser.add_argument("--stop-after", help="as evovox evolve's, for the whole study ('2h30m', '90m', '600s')")
    parser.add_argument("--compare-only", action="store_true", help="compare the results in OUT, evolving nothing")
    args = parser.parse_args()
    try:
        study = read_study(args.study)
        stop_after = None if args.stop_after is None else evovox.duration_seconds(args.stop_after)
        if not args.compare_only and not evolve_all(study, args.out, args.threads, stop_after):
            print(f"stopped by --stop-after: the study is incomplete; run the same command to continue", flush=True)
            return INCOMPLETE
        write_summary(args.out, compare(study, *samples(args.out, study)))
    except (StudyError, ValueError) as e:
        print(f"evolve_variants.py: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:  # a results folder that cannot be written, or is in use by another process
        print(f"evolve_variants.py: error: {e}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:  # evovox.evolve raises it within a second; every finished generation is kept
        print("evolve_variants.py: interrupted; run the same command to continue", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
