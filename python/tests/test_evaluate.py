"""Evaluations from Python, against `evovox evaluate --json` of the same build."""
import json
import threading
import time

import numpy as np
import pytest

import evovox
from conftest import SOURCE_DIR, cli_error, run_cli

PUSHER = SOURCE_DIR / "tests" / "data" / "task" / "pusher.json"


def without_wall(result_json):
    fields = json.loads(result_json)
    del fields["wall_s"]
    return fields


def cli_results(robot, *args):
    code, out, err = run_cli("evaluate", robot, "--json", *args)
    assert code in (0, 2), err
    return [json.loads(line) for line in out.splitlines()]


@pytest.mark.parametrize("env", ["ground", "water", "ice", "slope", "moon", "river"])
def test_same_fitness_bits_as_the_program(robot_file, env):
    [cli] = cli_results(robot_file, "--env", env, "--duration", 0.5)
    ours = evovox.evaluate(evovox.Robot.read(str(robot_file)), env=env, duration=0.5)
    assert ours.fitness.hex() == float(cli["fitness"]).hex()
    del cli["wall_s"]
    assert without_wall(ours.to_json()) == cli
    assert ours.robot_end.shape == (3,) and ours.box_end.shape == (1, 3)


def test_task_settings_are_the_scenario_keys(robot_file, tmp_path):
    scenario = tmp_path / "small.toml"
    scenario.write_text('duration = 0.3\n[box]\nsize = [2, 2, 2]\n[physics]\ndt_frac = 0.5\n')
    [cli] = cli_results(robot_file, "--env", "ground", "--scenario", scenario)
    robot = evovox.Robot.read(str(robot_file))
    ours = evovox.evaluate(robot, duration=0.3, box={"size": [2, 2, 2]}, physics={"dt_frac": 0.5})
    del cli["wall_s"]
    assert without_wall(ours.to_json()) == cli
    from_file = evovox.evaluate(robot, scenario=str(scenario))
    assert without_wall(from_file.to_json()) == cli


@pytest.mark.parametrize("setting, toml", [({"durationz": 1.0}, "durationz = 1.0"),
                                           ({"duration": -1.0}, "duration = -1.0"),
                                           ({"physics": {"dt_frac": "fast"}}, '[physics]\ndt_frac = "fast"')])
def test_bad_settings_raise_the_programs_message(robot_file, tmp_path, setting, toml):
    scenario = tmp_path / "bad.toml"
    scenario.write_text(toml + "\n")
    cli = cli_error("evaluate", robot_file, "--env", "ground", "--scenario", scenario)
    with pytest.raises(ValueError) as e:
        evovox.evaluate(evovox.Robot.read(str(robot_file)), **setting)
    # The program names FILE:LINE, the module the call; the rest is the same text.
    assert str(e.value).startswith("evovox.evaluate: ")
    assert str(e.value).split(": ", 1)[1] == cli.split(": ", 1)[1]


@pytest.mark.parametrize("env, key, value, toml", [
    ("water", "global_damper", "off", "off"), ("water", "gravity", False, "false"),
    ("ground", "friction", False, "false"), ("ground", "gravity_acc", 1.62, "1.62"),
    ("ground", "floor_slope", 10.0, "10"), ("ground", "friction_scale", 0.1, "0.1"),
    ("water", "current", [0.05, 0, 0], "[0.05,0,0]")])
def test_environment_settings_are_the_environment_keys(robot_file, env, key, value, toml):
    [cli] = cli_results(robot_file, "--env", env, "--duration", 0.3, "--set", f"environment.{env}.{key}={toml}")
    [default] = cli_results(robot_file, "--env", env, "--duration", 0.3)
    ours = evovox.evaluate(evovox.Robot.read(str(robot_file)), env=env, duration=0.3, environment={key: value})
    assert ours.fitness.hex() == float(cli["fitness"]).hex()
    assert cli["fitness"] != default["fitness"]  # the key changes the evaluation
    [many] = evovox.evaluate_many([evovox.Robot.read(str(robot_file))], env=env, duration=0.3,
                                  environment={key: value})
    assert many.fitness.hex() == ours.fitness.hex()


def test_bad_environment_settings_name_the_key(robot_file):
    robot = evovox.Robot.read(str(robot_file))
    expected = r'^evovox.evaluate: environment: gravity: expected true or false, got the string "maybe"'
    with pytest.raises(ValueError, match=expected):
        evovox.evaluate(robot, env="water", environment={"gravity": "maybe"})
    with pytest.raises(ValueError, match=r"^evovox.evaluate: environment: unknown key 'gravityz'"):
        evovox.evaluate(robot, env="water", environment={"gravityz": False})


def test_a_bad_environment_is_refused(robot_file):
    with pytest.raises(ValueError, match="env.*ground.*water"):
        evovox.evaluate(evovox.Robot.read(str(robot_file)), env="lava")


def test_a_presets_keys_set_from_python_are_the_programs(robot_file):
    [cli] = cli_results(robot_file, "--env", "ice", "--duration", 0.3, "--set", "environment.ice.friction_scale=0.2")
    ours = evovox.evaluate(evovox.Robot.read(str(robot_file)), env="ice", duration=0.3,
                           environment={"friction_scale": 0.2})
    assert ours.env == "ice" and ours.fitness.hex() == float(cli["fitness"]).hex()


def test_a_configs_environment_is_evaluated_by_its_name(robot_file, tmp_path):
    config = tmp_path / "murky.toml"
    config.write_text('[environment.murky]\nextends = "water"\ndrag_coefficient = 2\n')
    [cli] = cli_results(robot_file, "--env", "murky", "--duration", 0.3, "--config", config)
    ours = evovox.evaluate(evovox.Robot.read(str(robot_file)), env="murky", duration=0.3, config=str(config))
    assert ours.env == "murky" and ours.fitness.hex() == float(cli["fitness"]).hex()
    with pytest.raises(ValueError, match="^env: unknown environment 'murky' \\(expected ground, water, ice, slope, moon or river\\)"):
        evovox.evaluate(evovox.Robot.read(str(robot_file)), env="murky")


def test_divergence_is_a_result_with_the_programs_reason(robot_file, tmp_path):
    scenario = tmp_path / "fast.toml"
    scenario.write_text("[physics]\nmax_speed = 1e-9\n")
    [cli] = cli_results(robot_file, "--env", "ground", "--scenario", scenario)
    ours = evovox.evaluate(evovox.Robot.read(str(robot_file)), physics={"max_speed": 1e-9})
    assert ours.diverged and cli["diverged"] and ours.reason == cli["reason"]
    assert np.isnan(ours.fitness)


def test_record_keeps_the_trajectory_and_the_result(robot_file):
    robot = evovox.Robot.read(str(robot_file))
    plain = evovox.evaluate(robot, duration=0.2)
    recorded = evovox.evaluate(robot, duration=0.2, record=True, frame_rate=50)
    assert without_wall(recorded.to_json()) == without_wall(plain.to_json())
    traj = recorded.trajectory
    frames, n = len(traj["t"]), recorded.scene_voxels
    assert frames == 11 and traj["t"][0] == 0.0 and traj["t"][-1] == plain.t_end  # 0, 0.02, ..., 0.18, the end
    assert traj["positions"].shape == (frames, n, 3) and traj["positions"].dtype == np.float64
    assert traj["orientations"].shape == (frames, n, 4)
    assert list(traj["part"]).count(-1) == len(robot) and plain.trajectory is None
    robot_rows = traj["part"] == -1
    np.testing.assert_allclose(traj["positions"][0][robot_rows].mean(axis=0), plain.robot_start, atol=0.01)


def test_evaluate_many_equals_evaluate(robot_file):
    robots = [evovox.Robot.read(str(robot_file)), evovox.Robot.read(str(PUSHER)),
              evovox.develop(evovox.random_genome(2))]
    many = evovox.evaluate_many(robots, env="water", threads=2, duration=0.2)
    assert [without_wall(r.to_json()) for r in many] == \
        [without_wall(evovox.evaluate(r, env="water", duration=0.2).to_json()) for r in robots]


def test_evaluations_in_two_threads_overlap(robot_file):
    """The GIL is released while evaluating: two Python threads are inside evaluate() at once. Were
    it held, the second thread could not start its call until the first returned, and the two
    intervals would share at most the few bytecodes around each call."""
    robot = evovox.Robot.read(str(robot_file))
    intervals = [None, None]
    barrier = threading.Barrier(2)

    def work(k):
        barrier.wait()
        start = time.perf_counter()
        evovox.evaluate(robot, duration=1.0)
        intervals[k] = (start, time.perf_counter())

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    shared = min(end for _, end in intervals) - max(start for start, _ in intervals)
    shortest = min(end - start for start, end in intervals)
    assert shared > 0.5 * shortest, intervals


def test_a_runs_best_robot_gets_its_recorded_fitness_with_run_config(tmp_path):
    evovox.evolve(out=str(tmp_path / "out"), threads=2, set={
        "experiment.conditions": ["water"], "experiment.runs": 1, "evolution.population": 4,
        "evolution.generations": 1, "task.duration": 0.3})
    run = tmp_path / "out" / "water" / "run-000"
    path = str(run / "best" / "water" / "gen-0001.json")
    assert evovox.run_config(path) == str(run / "config.toml")
    assert evovox.run_config(str(PUSHER)) is None
    header, _, gen1 = (run / "generations.csv").read_text().splitlines()[:3]
    recorded = float(gen1.split(",")[header.split(",").index("best_water")])
    robot = evovox.Robot.read(path)
    assert evovox.evaluate(robot, env="water", config=evovox.run_config(path)).fitness.hex() == recorded.hex()
    [many] = evovox.evaluate_many([robot], env="water", config=evovox.run_config(path))
    assert many.fitness.hex() == recorded.hex()
