"""Genomes, growth and robot files from Python, against `evovox develop`."""
import json

import numpy as np
import pytest

import evovox
from conftest import cli_error, run_cli


@pytest.mark.parametrize("seed", [1, 5])
def test_develop_is_the_programs(tmp_path, seed):
    ours, theirs = tmp_path / "python.json", tmp_path / "cli.json"
    evovox.develop(evovox.random_genome(seed)).write(str(ours))
    code, _, err = run_cli("develop", "--seed", seed, "-o", theirs)
    assert code == 0, err
    assert ours.read_bytes() == theirs.read_bytes()


def test_first_genome_is_the_streams_first(tmp_path):
    path = tmp_path / "first.json"
    assert run_cli("develop", "--seed", 3, "--first", "-o", path)[0] == 0
    weights = json.loads(path.read_text())["genome"]
    np.testing.assert_array_equal(evovox.random_genome(3, first=True).weights, weights)


def test_robot_file_round_trip(tmp_path, robot_file):
    robot = evovox.Robot.read(str(robot_file))
    robot.write(str(tmp_path / "again.json"))
    assert (tmp_path / "again.json").read_bytes() == robot_file.read_bytes()
    assert evovox.Robot.read(str(tmp_path / "again.json")) == robot


def test_robot_fields(robot_file):
    robot = evovox.Robot.read(str(robot_file))
    data = json.loads(robot_file.read_text())
    assert robot.cells.shape == (len(robot), 4)
    np.testing.assert_array_equal(robot.cells, data["cells"])
    assert robot.body_hash == data["body_hash"] and robot.counts == data["counts"]
    assert robot.materials == [m["name"] for m in data["palette"]]
    assert robot.validity == "valid" and len(robot.genome) == 245
    np.testing.assert_array_equal(robot.genome.weights, data["genome"])


def test_genome_checks_its_weights():
    assert len(evovox.Genome(np.zeros(245))) == 245
    with pytest.raises(ValueError, match="245"):
        evovox.Genome(np.zeros(10))
    with pytest.raises(ValueError, match=r"\[-1, 1\]"):
        evovox.Genome(np.full(245, 2.0))


def test_develop_settings_are_the_configs_keys():
    genome = evovox.random_genome(1)
    assert evovox.develop(genome, steps=0).counts["fat"] == 1  # the seed voxel alone
    with pytest.raises(ValueError) as e:
        evovox.develop(genome, stepz=3)
    cli = cli_error("evolve", "--print-config", "--set", "develop.stepz=3")
    # Each names where the value came from first; what follows is the same text.
    assert str(e.value).split(": ", 1)[1] == cli.split(": ", 1)[1]
    assert str(e.value).startswith("evovox.develop: unknown key 'develop.stepz'")
    with pytest.raises(ValueError, match="develop.steps: expected an integer from 0 to 100000, got -1"):
        evovox.develop(genome, steps=-1)
