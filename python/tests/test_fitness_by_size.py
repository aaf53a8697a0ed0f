"""scripts/fitness_by_size.py on a tiny experiment: every evaluated robot counted once per
environment in its size class, the touching counts and medians those of individuals.csv, bad
arguments refused."""
import csv
import statistics
import subprocess
import sys

import pytest

import evovox
from conftest import SOURCE_DIR

SCRIPT = SOURCE_DIR / "scripts" / "fitness_by_size.py"


def sizes(*args):
    done = subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def test_every_evaluated_robot_is_counted_in_its_size_class(tmp_path):
    out = tmp_path / "x"
    evovox.evolve(out=str(out), threads=2, set={
        "experiment.conditions": ["ground", "both"], "experiment.runs": 2, "evolution.population": 6,
        "evolution.generations": 2, "task.duration": 0.3})
    code, stdout, err = sizes(out, "--edges", "5,20")
    assert code == 0, err
    rows = [line.strip("|").split(" | ") for line in stdout.splitlines()[2:]]
    by = {(r[0].strip(), r[1], r[2]): r for r in rows}
    for condition, env in [("ground", "ground"), ("both", "ground"), ("both", "water")]:
        scored = []
        for f in sorted((out / condition).glob("run-*/individuals.csv")):
            scored += [(int(r["voxels"]), float(r[f"fitness_{env}"])) for r in csv.DictReader(f.open())
                       if r[f"fitness_{env}"] != ""]
        counted = 0
        for label, low, high in [("1-5", 1, 5), ("6-20", 6, 20), ("> 20", 21, 10**9)]:
            values = [v for n, v in scored if low <= n <= high]
            row = by.get((condition, env, label))
            if not values:
                assert row is None
                continue
            assert int(row[3]) == len(values)
            assert row[4].startswith(f"{sum(v > 1 for v in values)} (")
            assert float(row[5]) == pytest.approx(statistics.median(values), rel=1e-2)
            counted += int(row[3])
        assert counted == len(scored) > 0


@pytest.mark.parametrize("edges", ["5,3", "0,5", "a", ""])
def test_edges_that_are_not_increasing_whole_numbers_are_refused(tmp_path, edges):
    code, _, err = sizes(tmp_path, "--edges", edges)
    assert code == 1 and f"--edges: expected increasing whole numbers >= 1 (5,10,20), got '{edges}'" in err


def test_a_folder_without_runs_is_refused_naming_it(tmp_path):
    code, _, err = sizes(tmp_path)
    assert code == 1 and f"{tmp_path}: no runs with individuals.csv" in err
