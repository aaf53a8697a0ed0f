"""scripts/evolve_variants.py on a tiny study: every variant evolved as `evovox evolve` would, the
summary's numbers those of the runs' generations.csv, a stopped study continued to the same files,
a bad study refused before anything runs."""
import csv
import os
import signal
import subprocess
import sys
import time

import pytest

import evovox
from conftest import SOURCE_DIR

SCRIPT = SOURCE_DIR / "scripts" / "evolve_variants.py"
QUICK = SOURCE_DIR / "configs" / "quick.toml"
TINY = f'''config = "{QUICK}"
[set]
"experiment.conditions" = ["ground"]
"experiment.runs" = 3
"evolution.population" = 4
"evolution.generations" = 2
"task.duration" = 0.2
[variants.default]
[variants.occupied]
"develop.morphogen_divisor" = "occupied"
[paper]
"ground.voxels" = 110
'''


def start(tmp_path, text, *args):
    """The script started on `text` as a study file."""
    path = tmp_path / "study.toml"
    path.write_text(text)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    return subprocess.Popen([sys.executable, str(SCRIPT), str(path), *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)


def study(tmp_path, text=TINY, *args):
    """Runs the script on `text` as a study file; returns (exit status, stdout, stderr)."""
    p = start(tmp_path, text, *args)
    out, err = p.communicate()
    return p.returncode, out, err


def run_files(folder):
    """Every run's results but the machine-dependent ones, by path."""
    return {p.relative_to(folder): p.read_bytes() for p in sorted(folder.rglob("run-*/*"))
            if p.is_file() and p.name not in ("timing.csv", "segments.csv")}


def last_rows(variant):
    """The last generations.csv row of each run of a variant's ground condition."""
    rows = []
    for run in sorted((variant / "ground").glob("run-*")):
        with (run / "generations.csv").open(newline="") as f:
            rows.append(list(csv.DictReader(f))[-1])
    return rows


def test_every_variant_is_evolved_and_tested_against_the_baseline(tmp_path):
    code, out, err = study(tmp_path, TINY, tmp_path / "out", "--threads", 2)
    assert code == 0, err
    # Each variant is the program's experiment with the study's settings and its own.
    assert 'morphogen_divisor = "occupied"' in (tmp_path / "out" / "occupied" / "config.toml").read_text()
    assert 'morphogen_divisor = "cells"' in (tmp_path / "out" / "default" / "config.toml").read_text()
    with (tmp_path / "out" / "summary.tsv").open(newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    # 2 variants x 1 condition x 1 objective x 4 measures.
    assert len(rows) == 8 and {r["generation"] for r in rows} == {"2"}
    by = {(r["variant"], r["measure"]): r for r in rows}
    for variant in ("default", "occupied"):
        voxels = [float(r["best_ground_voxels"]) for r in last_rows(tmp_path / "out" / variant)]
        interval = evovox.mean_interval(voxels)
        assert float(by[(variant, "voxels")]["mean"]) == pytest.approx(interval["mean"], rel=1e-3)
        assert float(by[(variant, "voxels")]["hi"]) == pytest.approx(interval["hi"], rel=1e-3)
        assert by[(variant, "voxels")]["n"] == "3" and by[(variant, "voxels")]["paper"] == "110"
    # The baseline is not tested against itself; the variant is, by the report's test.
    assert by[("default", "fitness")]["p"] == ""
    base = [float(r["best_ground"]) for r in last_rows(tmp_path / "out" / "default")]
    other = [float(r["best_ground"]) for r in last_rows(tmp_path / "out" / "occupied")]
    assert float(by[("occupied", "fitness")]["p"]) == pytest.approx(evovox.mann_whitney(other, base)["p"], rel=1e-3)
    assert by[("occupied", "voxels")]["towards"] in ("yes", "no") and by[("occupied", "fitness")]["towards"] == ""
    assert "| occupied | ground | ground | voxels |" in (tmp_path / "out" / "summary.md").read_text()
    assert "| occupied | ground | ground | voxels |" in out

    # Run again: nothing is evolved, the summary is the same.
    before = (tmp_path / "out" / "summary.tsv").read_text()
    code, out, err = study(tmp_path, TINY, tmp_path / "out", "--threads", 2)
    assert code == 0, err
    assert "0 generation(s) computed" in out and (tmp_path / "out" / "summary.tsv").read_text() == before


def test_compare_only_summarises_a_study_kept_without_its_checkpoints_and_evolves_nothing(tmp_path):
    code, _, err = study(tmp_path, TINY, tmp_path / "out", "--threads", 2)
    assert code == 0, err
    before = (tmp_path / "out" / "summary.tsv").read_text()
    for path in [*(tmp_path / "out").rglob("checkpoint.json"), tmp_path / "out" / "summary.tsv"]:
        path.unlink()
    runs = run_files(tmp_path / "out")
    code, out, err = study(tmp_path, TINY, tmp_path / "out", "--compare-only")
    assert code == 0, err
    assert (tmp_path / "out" / "summary.tsv").read_text() == before
    # Without its checkpoint a run would start afresh; here none is evolved, nothing rewritten.
    assert "generation(s) computed" not in out and run_files(tmp_path / "out") == runs
    assert not list((tmp_path / "out").rglob("checkpoint.json"))


def test_compare_only_without_results_is_status_3_naming_the_folder(tmp_path):
    (tmp_path / "out" / "default").mkdir(parents=True)
    code, _, err = study(tmp_path, TINY, tmp_path / "out", "--compare-only")
    assert code == 3
    assert err.startswith("evolve_variants.py: error: ") and "out/default: no runs" in err, err
    assert not (tmp_path / "out" / "summary.tsv").exists() and not (tmp_path / "out" / "occupied").exists()


def test_a_study_stopped_by_stop_after_exits_6_and_continues_to_the_uninterrupted_files(tmp_path):
    code, _, err = study(tmp_path, TINY, tmp_path / "whole", "--threads", 1)
    assert code == 0, err
    # A limit shorter than any generation: the first variant stops at its first boundary (or, on a
    # slow start, is not begun), and the second is not started.
    code, out, err = study(tmp_path, TINY, tmp_path / "cut", "--threads", 1, "--stop-after", "0.001")
    assert code == 6, err
    assert "the study is incomplete" in out
    assert not (tmp_path / "cut" / "occupied").exists() and not (tmp_path / "cut" / "summary.tsv").exists()
    code, _, err = study(tmp_path, TINY, tmp_path / "cut", "--threads", 1)
    assert code == 0, err
    assert run_files(tmp_path / "cut") == run_files(tmp_path / "whole")
    assert (tmp_path / "cut" / "summary.tsv").read_text() == (tmp_path / "whole" / "summary.tsv").read_text()


@pytest.mark.parametrize("edit, message", [
    (("config =", "colour = 1\nconfig ="),
     "study.toml: colour: expected one of baseline, config, paper, set, variants"),
    (("config =", 'baseline = "none"\nconfig ='),
     "study.toml: baseline: expected one of the variants (default, occupied), got 'none'"),
    (('"ground.voxels" = 110', '"ground.size" = 110'),
     "study.toml: paper.ground.size: expected CONDITION.MEASURE = a number, MEASURE one of fitness, voxels, "
     "muscle_share, static_voxels"),
    (('"develop.morphogen_divisor" = "occupied"', '"develop.morphogen_divisor" = "all"'),
     "study.toml: variants.occupied: --set develop.morphogen_divisor=\"all\": develop.morphogen_divisor: expected"),
    (("[variants.default]\n", '[variants.default]\n"evolution.populatio" = 3\n'),
     "study.toml: variants.default: --set evolution.populatio=3: unknown key 'evolution.populatio'"),
    (("[set]", "[set\n"), "study.toml: "),
    (("[variants.default]\n[variants.occupied]\n\"develop.morphogen_divisor\" = \"occupied\"\n", "[variants]\n"),
     "study.toml: variants: expected at least one variant ([variants.NAME])"),
    (("[variants.occupied]", '[variants."../x"]'),
     "study.toml: variants.../x: expected a name of letters, digits, '-' and '_' (it names the variant's results "
     "folder)"),
])
def test_a_bad_study_is_refused_naming_the_file_and_key_before_anything_runs(tmp_path, edit, message):
    code, _, err = study(tmp_path, TINY.replace(*edit), tmp_path / "out")
    assert code == 1
    assert err.startswith("evolve_variants.py: error: ") and message in err, err
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("name", sorted(path.stem for path in (SOURCE_DIR / "configs" / "studies").glob("*.toml")))
def test_every_study_file_is_the_reproductions_ground_condition_with_one_reading_changed_a_variant(name):
    sys.path.insert(0, str(SCRIPT.parent))
    import evolve_variants
    path = SOURCE_DIR / "configs" / "studies" / f"{name}.toml"
    study = evolve_variants.read_study(path)
    assert study["config"] == SOURCE_DIR / "configs" / "reproduction.toml"  # relative to the study file

    def keys(variant):  # the resolved config's key lines (its header lists the settings)
        text = evovox.resolved_config(str(study["config"]), set=evolve_variants.settings_of(study, variant))
        return [line for line in text.splitlines() if line and not line.startswith("#")]
    default = keys("default")
    assert 'conditions = ["ground"]' in "\n".join(default) and "population = 16" in "\n".join(default)
    for variant, settings in study["variants"].items():
        changed = [b for a, b in zip(default, keys(variant)) if a != b]
        assert len(changed) == len(settings), (variant, changed)


def test_a_results_folder_that_cannot_be_made_is_status_3(tmp_path):
    (tmp_path / "file").write_text("")
    code, _, err = study(tmp_path, TINY, tmp_path / "file" / "out")
    assert code == 3, err
    assert err.startswith("evolve_variants.py: error: ") and "file/out" in err, err


def test_ctrl_c_is_status_130_and_the_same_command_continues_to_the_uninterrupted_files(tmp_path):
    long = TINY.replace('"evolution.generations" = 2', '"evolution.generations" = 100000')
    p = start(tmp_path, long, tmp_path / "cut", "--threads", 1)
    run = tmp_path / "cut" / "default" / "ground" / "run-000"
    for _ in range(1200):  # up to 2 minutes, until the first generation is kept
        if (run / "checkpoint.json").exists() or p.poll() is not None:
            break
        time.sleep(0.1)
    assert (run / "checkpoint.json").exists(), p.communicate()
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 130, err
    assert "interrupted; run the same command to continue" in err
    assert [f for f in (tmp_path / "cut").rglob("*") if f.name == ".lock" or ".tmp-" in f.name] == []
    # Continued to a few generations, the files are those of a study never interrupted.
    done = max(len(r.read_text().splitlines()) - 2 for r in (tmp_path / "cut").rglob("generations.csv"))
    upto = TINY.replace('"evolution.generations" = 2', f'"evolution.generations" = {done + 1}')
    code, _, err = study(tmp_path, upto, tmp_path / "cut", "--threads", 1)
    assert code == 0, err
    code, _, err = study(tmp_path, upto, tmp_path / "whole", "--threads", 1)
    assert code == 0, err
    assert run_files(tmp_path / "cut") == run_files(tmp_path / "whole")
