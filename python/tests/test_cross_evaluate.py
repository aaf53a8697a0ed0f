"""scripts/cross_evaluate.py on a tiny water-and-river experiment: every final best robot scored in
both environments, its rows agreeing with `evovox evaluate`, the summary and the figure written."""
import json
import os
import subprocess
import sys

import evovox
from conftest import BINARY, SOURCE_DIR, run_cli


def test_every_final_best_robot_is_scored_in_every_environment(tmp_path):
    out = tmp_path / "rvw"
    evovox.evolve(out=str(out), threads=2, set={
        "experiment.conditions": ["water", "river"], "experiment.runs": 2,
        "evolution.population": 4, "evolution.generations": 1, "task.duration": 0.2})
    tsv, png = tmp_path / "cross.tsv", tmp_path / "cross.png"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    done = subprocess.run([sys.executable, str(SOURCE_DIR / "scripts" / "cross_evaluate.py"), str(out),
                           "--evovox", BINARY, "--tsv", str(tsv), "--figure", str(png)],
                          capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert "== scored in river" in done.stdout and "== scored in water" in done.stdout
    assert "river vs water: U " in done.stdout
    header, *rows = [line.split("\t") for line in tsv.read_text().splitlines()]
    assert header[:5] == ["condition", "run", "objective", "env", "fitness"]
    # 2 conditions x 2 runs x 1 robot, each scored in 2 environments.
    assert len(rows) == 8
    assert {(r[0], r[3]) for r in rows} == {(c, e) for c in ("river", "water") for e in ("river", "water")}
    # A row is the program's score of that robot under its run's config.
    first = rows[0]
    run = out / first[0] / first[1] / "best" / first[2]
    robot = sorted(run.glob("gen-*.json"))[-1]
    code, stdout, stderr = run_cli("evaluate", robot, "--env", first[3], "--json")
    assert code == 0, stderr
    assert float(first[4]) == float(f"{json.loads(stdout)['fitness']:.6g}")
    assert png.stat().st_size > 1000
