"""Experiments and reports from Python, against `evovox evolve` and `evovox report`."""
import pytest

import evovox
from conftest import SOURCE_DIR, cli_error, run_cli

QUICK = SOURCE_DIR / "configs" / "quick.toml"
TINY = {"experiment.conditions": ["ground"], "experiment.runs": 1, "evolution.generations": 1,
        "evolution.population": 4, "task.duration": 0.2}


def results(folder):
    """Every results file but the machine-dependent ones (timings, segments), by path."""
    return {p.relative_to(folder): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.name not in ("timing.csv", "segments.csv") and "report" not in p.parts}


def test_evolve_writes_the_programs_results(tmp_path):
    summary = evovox.evolve(str(QUICK), out=str(tmp_path / "python"), set=TINY, threads=2)
    assert summary["runs_computed"] == 1 and summary["generations_computed"] >= 1
    # As TOML text, the way the module passes them on: config.toml records each as given.
    sets = ["--set", 'experiment.conditions=["ground"]', "--set", "experiment.runs=1", "--set",
            "evolution.generations=1", "--set", "evolution.population=4", "--set", "task.duration=0.2"]
    code, _, err = run_cli("evolve", "--config", QUICK, "--out", tmp_path / "cli", "--threads", 2, *sets)
    assert code == 0, err
    ours, theirs = results(tmp_path / "python"), results(tmp_path / "cli")
    assert len(ours) > 3 and ours == theirs

    report = evovox.report(str(tmp_path / "python"), record=False)
    assert "report.html" in report["files"] and (tmp_path / "python" / "report" / "report.html").is_file()


def test_a_bad_override_is_the_programs_message(tmp_path):
    with pytest.raises(ValueError) as e:
        evovox.evolve(str(QUICK), out=str(tmp_path / "x"), set={"evolution.populashun": 3})
    assert str(e.value) == cli_error("evolve", "--config", QUICK, "--print-config", "--set", "evolution.populashun=3")
    with pytest.raises(ValueError) as e:
        evovox.evolve(str(QUICK), out=str(tmp_path / "x"), set={"evolution.population": 0})
    assert str(e.value) == cli_error("evolve", "--config", QUICK, "--print-config", "--set", "evolution.population=0")
    assert not (tmp_path / "x").exists()


def test_a_missing_results_folder_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="nothing"):
        evovox.report(str(tmp_path / "nothing"))


def test_a_set_that_would_corrupt_config_toml_is_refused_before_anything_is_written(tmp_path):
    # A line break became more TOML than one value and was written raw into config.toml; a key
    # with '=' moved the split of KEY=VALUE.
    # Each was accepted as evolution.population = 4, the rest silently dropped.
    for bad in ({"evolution.population=4\n[x]\ny": 1}, {"evolution.population=4 #": 5}):
        with pytest.raises(ValueError):
            evovox.evolve(str(QUICK), out=str(tmp_path / "x"), set=bad)
    assert not (tmp_path / "x").exists()
