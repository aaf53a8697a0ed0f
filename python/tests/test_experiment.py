"""Experiments and reports from Python, against `evovox evolve` and `evovox report`."""
import os
import resource
import signal
import subprocess
import sys
import time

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


def test_a_condition_over_named_environments_from_python_is_the_programs(tmp_path):
    sets = dict(TINY)
    sets["experiment.conditions"] = [{"name": "cold", "environments": ["ice", "river"]}]
    sets["environment.ice.friction_scale"] = 0.2
    evovox.evolve(str(QUICK), out=str(tmp_path / "python"), set=sets, threads=2)
    cli_sets = ["--set", 'experiment.conditions=[{name = "cold", environments = ["ice", "river"]}]', "--set",
                "experiment.runs=1", "--set", "evolution.generations=1", "--set", "evolution.population=4", "--set",
                "task.duration=0.2", "--set", "environment.ice.friction_scale=0.2"]
    code, _, err = run_cli("evolve", "--config", QUICK, "--out", tmp_path / "cli", "--threads", 2, *cli_sets)
    assert code == 0, err
    ours, theirs = results(tmp_path / "python"), results(tmp_path / "cli")
    assert any(p.parts[0] == "cold" for p in ours)
    # config.toml records the --set texts, which differ in spelling only (TOML's inline table).
    strip = lambda files: {p: b for p, b in files.items() if p.name not in ("config.toml", "checkpoint.json")}
    assert len(strip(ours)) > 3 and strip(ours) == strip(theirs)
    with pytest.raises(ValueError) as e:
        evovox.evolve(str(QUICK), out=str(tmp_path / "x"), set={"experiment.conditions": [{"name": "a", "environments": []}]})
    assert str(e.value) == cli_error("evolve", "--config", QUICK, "--print-config", "--set",
                                     "experiment.conditions=[{environments = [], name = \"a\"}]")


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


def test_a_folder_in_use_names_pythons_arguments(tmp_path):
    evovox.evolve(out=str(tmp_path / "x"), set=TINY, threads=2)
    with pytest.raises(ValueError) as e:
        evovox.evolve(out=str(tmp_path / "x"), set=TINY, threads=2)
    assert "pass resume=True to continue the run, or choose another out=" in str(e.value)
    assert "--resume" not in str(e.value) and "--out" not in str(e.value)
    assert evovox.evolve(out=str(tmp_path / "x"), set=TINY, threads=2, resume=True)["runs_complete"] == 1


LONG = dict(TINY, **{"evolution.generations": 60, "task.duration": 0.05,
                     "experiment.conditions": ["ground", "both"]})


def test_stop_after_leaves_runs_that_resume_to_the_uninterrupted_files(tmp_path):
    whole = evovox.evolve(str(QUICK), out=str(tmp_path / "whole"), set=LONG, threads=1)
    assert whole["complete"] and whole["runs_incomplete"] == 0
    # To generation 1, then resumed under a limit shorter than any generation, given as a number of
    # seconds that Python prints in exponent form: it stops at the next boundary whatever the
    # machine's speed.
    evovox.evolve(str(QUICK), out=str(tmp_path / "cut"), set={**LONG, "evolution.generations": 1}, threads=1)
    cut = evovox.evolve(str(QUICK), out=str(tmp_path / "cut"), set=LONG, threads=1, resume=True, stop_after=1e-05)
    assert not cut["complete"] and cut["runs_incomplete"] >= 1
    rest = evovox.evolve(str(QUICK), out=str(tmp_path / "cut"), set=LONG, threads=1, resume=True, stop_after=3600)
    assert rest["complete"]
    assert results(tmp_path / "cut") == results(tmp_path / "whole")


@pytest.mark.parametrize("bad", ["10x", "0", "-5m", ""])
def test_a_bad_stop_after_is_the_programs_message(tmp_path, bad):
    with pytest.raises(ValueError) as e:
        evovox.evolve(str(QUICK), out=str(tmp_path / "x"), set=TINY, stop_after=bad)
    cli = cli_error("evolve", "--config", QUICK, "--out", tmp_path / "y", "--stop-after", bad)
    assert str(e.value) == cli.replace("--stop-after", "evovox.evolve: stop_after")
    assert not (tmp_path / "x").exists()
    with pytest.raises(ValueError, match="stop_after: expected a duration"):
        evovox.evolve(str(QUICK), out=str(tmp_path / "x"), set=TINY, stop_after=[1])


@pytest.mark.parametrize("bad", [0, -1.5, float("nan"), float("inf")])
def test_a_number_of_seconds_that_is_no_duration_is_refused_as_the_programs_are(tmp_path, bad):
    with pytest.raises(ValueError) as e:
        evovox.evolve(str(QUICK), out=str(tmp_path / "x"), set=TINY, stop_after=bad)
    assert str(e.value) == ("evovox.evolve: stop_after: expected a duration such as 2h30m, 90m, 600s or 45 "
                            f"(seconds) (more than 0 s), got '{bad!r}'")
    assert not (tmp_path / "x").exists()


def test_a_set_that_would_corrupt_config_toml_is_refused_before_anything_is_written(tmp_path):
    # A line break became more TOML than one value and was written raw into config.toml; a key
    # with '=' moved the split of KEY=VALUE.
    # Each was accepted as evolution.population = 4, the rest silently dropped.
    for bad in ({"evolution.population=4\n[x]\ny": 1}, {"evolution.population=4 #": 5}):
        with pytest.raises(ValueError):
            evovox.evolve(str(QUICK), out=str(tmp_path / "x"), set=bad)
    assert not (tmp_path / "x").exists()


def run_python(code, **kwargs):
    """Runs `code` in another interpreter with this module (signals and limits of its own)."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    return subprocess.Popen([sys.executable, "-c", code], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, **kwargs)


def test_sigterm_during_evolve_removes_the_locks(tmp_path):
    # Python leaves SIGTERM at its default: it ended the process with the runs' .lock files left.
    out = tmp_path / "out"
    many = dict(TINY, **{"evolution.generations": 100000, "task.duration": 0.05})
    p = run_python(f"import evovox; evovox.evolve({str(QUICK)!r}, out={str(out)!r}, set={many!r}, threads=1)")
    checkpoint = out / "ground" / "run-000" / "checkpoint.json"
    for _ in range(1200):  # up to 2 minutes, for a slow machine
        if checkpoint.exists() or p.poll() is not None:
            break
        time.sleep(0.1)
    assert checkpoint.exists(), p.stderr.read()
    p.send_signal(signal.SIGTERM)
    assert p.wait() == -signal.SIGTERM
    assert [f for f in out.rglob("*") if f.name == ".lock" or ".tmp-" in f.name] == []


def test_a_thread_the_system_refuses_is_an_os_error(robot_file):
    # A stack limit of ~1 TB makes every thread's stack too big to map: the pool's first thread is
    # refused, reported with the count, no pool left waiting for it.
    def huge_stacks():
        resource.setrlimit(resource.RLIMIT_STACK, (1 << 40, resource.RLIM_INFINITY))
    code = ("import evovox\n"
            f"robot = evovox.Robot.read({str(robot_file)!r})\n"
            "try:\n"
            "    evovox.evaluate_many([robot] * 4, threads=4, duration=0.05)\n"
            "except OSError as e:\n"
            "    raise SystemExit(str(e))\n")
    p = run_python(code, preexec_fn=huge_stacks)
    assert p.wait() == 1
    assert "cannot start 4 evaluation threads: the system refused thread 1 of 4" in p.stderr.read()


def interrupt_when(p, ready):
    """SIGINT to `p` once ready() (up to 2 minutes); returns its exit status and stderr."""
    for _ in range(1200):
        if ready() or p.poll() is not None:
            break
        time.sleep(0.1)
    assert ready(), p.stderr.read()
    p.send_signal(signal.SIGINT)
    return p.wait(timeout=120), p.stderr.read()


# Ctrl-C was ignored for the whole of a call (raised at its end, here after minutes of simulation,
# past interrupt_when's wait); now it raises KeyboardInterrupt from the call.
INTERRUPTED = ("import sys, evovox\n"
               "{setup}\n"
               "try:\n"
               "    print('started', file=sys.stderr, flush=True)\n"
               "    {call}\n"
               "except KeyboardInterrupt:\n"
               "    raise SystemExit(3)\n")


@pytest.mark.parametrize("call", [
    "evovox.evaluate_many([robot] * 4, threads=2, duration=2000)",
    "evovox.evaluate(robot, duration=2000)",
    "evovox.Simulation(evovox.read_vxa(scene)).run(2000.0)",
])
def test_ctrl_c_raises_keyboard_interrupt_from_a_long_call(robot_file, call):
    setup = (f"robot = evovox.Robot.read({str(robot_file)!r})\n"
             f"scene = {str(SOURCE_DIR / 'bench' / 'blob110.vxa')!r}")
    p = run_python(INTERRUPTED.format(setup=setup, call=call))
    assert p.stderr.readline() == "started\n"
    time.sleep(1)  # into the call: the interrupt must come from inside it
    code, err = interrupt_when(p, lambda: True)
    assert code == 3, err


def test_ctrl_c_during_evolve_abandons_the_generation_and_resumes_to_the_same_files(tmp_path):
    out = tmp_path / "out"
    slow = dict(TINY, **{"evolution.generations": 100000, "task.duration": 0.5})
    p = run_python(INTERRUPTED.format(setup="", call=f"evovox.evolve({str(QUICK)!r}, out={str(out)!r}, "
                                                     f"set={slow!r}, threads=1)"))
    code, err = interrupt_when(p, lambda: (out / "ground" / "run-000" / "checkpoint.json").exists())
    assert code == 3, err
    assert [f for f in out.rglob("*") if f.name == ".lock" or ".tmp-" in f.name] == []
    # Resumed to a few generations, the files are those of a run never interrupted.
    done = max(int(line.split(",")[0]) for line in
               (out / "ground" / "run-000" / "generations.csv").read_text().splitlines()[1:])
    upto = dict(slow, **{"evolution.generations": done + 1})
    evovox.evolve(str(QUICK), out=str(out), set=upto, threads=1, resume=True)
    evovox.evolve(str(QUICK), out=str(tmp_path / "whole"), set=upto, threads=1)
    assert results(out) == results(tmp_path / "whole")


@pytest.mark.parametrize("algorithm", ["nsga2", "map-elites"])
def test_evolve_runs_each_algorithm_as_the_program_does(tmp_path, algorithm):
    settings = dict(TINY, **{"evolution.algorithm": algorithm, "evolution.mutation_rate": 0.1})
    evovox.evolve(str(QUICK), out=str(tmp_path / "python"), set=settings, threads=2)
    sets = ["--set", 'experiment.conditions=["ground"]', "--set", "experiment.runs=1", "--set",
            "evolution.generations=1", "--set", "evolution.population=4", "--set", "task.duration=0.2",
            "--set", f'evolution.algorithm="{algorithm}"', "--set", "evolution.mutation_rate=0.1"]
    code, _, err = run_cli("evolve", "--config", QUICK, "--out", tmp_path / "cli", "--threads", 2, *sets)
    assert code == 0, err
    assert results(tmp_path / "python") == results(tmp_path / "cli")
    archive = tmp_path / "python" / "ground" / "run-000" / "archive.csv"
    assert archive.is_file() == (algorithm == "map-elites")
    report = evovox.report(str(tmp_path / "python"), record=False)
    assert ("map_elites_coverage.png" in report["files"]) == (algorithm == "map-elites")


def test_resolved_config_is_the_programs_print_config():
    text = evovox.resolved_config(str(QUICK), set={"evolution.population": 6, "experiment.conditions": ["water"]})
    code, printed, err = run_cli("evolve", "--config", QUICK, "--set", "evolution.population=6", "--set",
                                 'experiment.conditions=["water"]', "--print-config")
    assert code == 0, err
    assert text == printed and "population = 6" in text
    with pytest.raises(ValueError) as e:
        evovox.resolved_config(str(QUICK), set={"evolution.population": 0})
    assert str(e.value) == cli_error("evolve", "--config", QUICK, "--set", "evolution.population=0", "--print-config")


@pytest.mark.parametrize("text, seconds", [("2h30m", 9000.0), ("90m", 5400.0), ("1.5h", 5400.0), ("45", 45.0), (7, 7.0)])
def test_duration_seconds_reads_a_duration_as_stop_after_does(text, seconds):
    assert evovox.duration_seconds(text) == seconds


def test_a_bad_duration_is_the_programs_message(tmp_path):
    with pytest.raises(ValueError) as e:
        evovox.duration_seconds("10x")
    cli = cli_error("evolve", "--config", QUICK, "--out", tmp_path / "y", "--stop-after", "10x")
    assert str(e.value) == cli.replace("--stop-after", "evovox.duration_seconds")


def test_report_up_to_is_the_programs_up_to(tmp_path):
    settings = dict(TINY, **{"evolution.generations": 2})
    evovox.evolve(str(QUICK), out=str(tmp_path / "python"), set=settings, threads=2)
    sets = ["--set", 'experiment.conditions=["ground"]', "--set", "experiment.runs=1", "--set",
            "evolution.generations=2", "--set", "evolution.population=4", "--set", "task.duration=0.2"]
    code, _, err = run_cli("evolve", "--config", QUICK, "--out", tmp_path / "cli", "--threads", 2, *sets)
    assert code == 0, err
    evovox.report(str(tmp_path / "python"), record=False, up_to=1)
    code, _, err = run_cli("report", tmp_path / "cli", "--no-replays", "--up-to", 1)
    assert code == 0, err
    claims = (tmp_path / "python" / "report" / "claims.md").read_text()
    assert claims == (tmp_path / "cli" / "report" / "claims.md").read_text() and "| 1 | 1 |" in claims
    with pytest.raises(ValueError) as e:
        evovox.report(str(tmp_path / "python"), record=False, up_to=-1)
    assert str(e.value) == "evovox.report: up_to: expected a whole number >= 0, got -1"
