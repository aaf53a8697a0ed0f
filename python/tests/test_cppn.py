"""The CPPN encoding and robots from arrays from Python, against `evovox develop`."""
import json

import numpy as np
import pytest

import evovox
from conftest import SOURCE_DIR, run_cli


def test_cppn_gene_count_and_round_trip():
    assert evovox.Cppn.gene_count == 157
    genes = np.linspace(-1, 1, 157)
    cppn = evovox.Cppn(genes)
    assert len(cppn) == 157
    np.testing.assert_array_equal(cppn.genes, genes)
    with pytest.raises(ValueError, match=r'Cppn: "weights" has 245 values, expected 157'):
        evovox.Cppn(np.zeros(245))
    with pytest.raises(ValueError, match=r'"weights"\[3\] is 2'):
        evovox.Cppn(np.where(np.arange(157) == 3, 2.0, 0.0))


@pytest.mark.parametrize("seed", [1, 4])
def test_develop_of_a_cppn_is_the_programs(tmp_path, seed):
    ours, theirs = tmp_path / "python.json", tmp_path / "cli.json"
    cppn = evovox.random_genome(seed, encoding="cppn")
    assert isinstance(cppn, evovox.Cppn)
    robot = evovox.develop(cppn)
    robot.write(str(ours))
    code, _, err = run_cli("develop", "--encoding", "cppn", "--seed", seed, "-o", theirs)
    assert code == 0, err
    assert ours.read_bytes() == theirs.read_bytes()
    assert robot.validity == "valid"
    assert isinstance(robot.genome, evovox.Cppn)
    np.testing.assert_array_equal(robot.genome.genes, cppn.genes)
    assert evovox.develop(cppn, encoding="cppn") == robot


def test_develop_settings_must_agree_with_the_genomes_encoding():
    with pytest.raises(ValueError, match="a Cppn is a cppn genome"):
        evovox.develop(evovox.Cppn(np.zeros(157)), encoding="developmental")
    with pytest.raises(ValueError, match="a Genome is developmental"):
        evovox.develop(evovox.random_genome(1), encoding="cppn")
    small = evovox.develop(evovox.Cppn(np.full(157, 0.25)), design_size=5)
    assert small.design_space == [5, 5, 5] and len(small) == 125


def cross():
    """A 3 x 3 x 1 plus sign: hard muscle in the middle, bone around it, empty corners."""
    m = np.full((3, 3, 1), -1, dtype=np.int32)
    m[1, :, 0] = 2
    m[:, 1, 0] = 2
    m[1, 1, 0] = 0
    return m


def test_from_array_is_the_robot_of_its_cells(tmp_path):
    robot = evovox.Robot.from_array(cross())
    assert robot.design_space == [3, 3, 1] and len(robot) == 5 and robot.validity == "valid"
    assert robot.counts == {"hard muscle": 1, "soft muscle": 0, "bone": 4, "fat": 0}
    assert robot.genome is None
    # cells sorted by x + X*y + X*Y*z, as a robot file's
    np.testing.assert_array_equal(robot.cells, [[1, 0, 0, 2], [0, 1, 0, 2], [1, 1, 0, 0], [2, 1, 0, 2], [1, 2, 0, 2]])
    robot.write(str(tmp_path / "cross.json"))
    assert evovox.Robot.read(str(tmp_path / "cross.json")) == robot
    assert json.loads((tmp_path / "cross.json").read_text())["voxel_size"] == 0.01
    assert evovox.Robot.from_array(cross().astype(np.int64), voxel_size=0.02).voxel_size == 0.02


@pytest.mark.parametrize("materials, message", [
    (np.zeros((3, 3)), r"Robot.from_array: materials: expected a 3-D array \(X, Y, Z\), got 2-D"),
    (np.zeros((2, 2, 2)), "expected an integer array of material codes, got dtype float64"),
    (np.full((2, 2, 2), 7), r"materials\[0, 0, 0\]: material 7 is not a palette index \(0..3\) or -1 \(empty\)"),
    (np.full((2, 2, 2), -1), "the body is not valid: empty"),
    (np.full((2, 2, 2), 3), "the body is not valid: no muscle voxel"),
    (np.array([[[0]], [[-1]], [[0]]]), "the body is not valid: more than one body"),
    (np.zeros((0, 2, 2), dtype=int), "expected 1 to 255 cells per side, got 0"),
])
def test_from_array_refuses_what_a_robot_cannot_be(materials, message):
    with pytest.raises(ValueError, match=message):
        evovox.Robot.from_array(materials)


def results(folder):
    """Every results file but the machine-dependent ones (timings, segments), by path."""
    return {p.relative_to(folder): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.name not in ("timing.csv", "segments.csv")}


def test_evolve_with_the_cppn_encoding_writes_the_programs_results(tmp_path):
    quick = SOURCE_DIR / "configs" / "quick.toml"
    tiny = {"experiment.conditions": ["ground"], "experiment.runs": 1, "evolution.generations": 1,
            "evolution.population": 4, "task.duration": 0.05, "develop.encoding": "cppn"}
    evovox.evolve(str(quick), out=str(tmp_path / "python"), set=tiny, threads=1)
    sets = ["--set", 'experiment.conditions=["ground"]', "--set", "experiment.runs=1", "--set",
            "evolution.generations=1", "--set", "evolution.population=4", "--set", "task.duration=0.05",
            "--set", 'develop.encoding="cppn"']
    code, _, err = run_cli("evolve", "--config", quick, "--out", tmp_path / "cli", "--threads", 1, *sets)
    assert code == 0, err
    ours, theirs = results(tmp_path / "python"), results(tmp_path / "cli")
    assert len(ours) > 3 and ours == theirs
    best = next((tmp_path / "python" / "ground" / "run-000" / "best" / "ground").glob("*.json"))
    robot = evovox.Robot.read(str(best))
    assert evovox.develop(robot.genome) == robot
