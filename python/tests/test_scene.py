"""Scenes and the engine from Python: VXA in and out, state arrays, divergence."""
import numpy as np
import pytest

import evovox
from conftest import SOURCE_DIR, cli_error, run_cli

BLOB = SOURCE_DIR / "bench" / "blob110.vxa"


def test_vxa_round_trip(tmp_path):
    scene = evovox.read_vxa(str(BLOB))
    assert len(scene) > 0
    first, second = tmp_path / "a.vxa", tmp_path / "b.vxa"
    scene.write_vxa(str(first))
    again = evovox.read_vxa(str(first))
    again.write_vxa(str(second))
    assert len(again) == len(scene) and again.lattice == scene.lattice and again.materials == scene.materials
    assert first.read_bytes() == second.read_bytes()


def test_state_arrays_have_one_row_per_voxel():
    sim = evovox.Simulation(evovox.read_vxa(str(BLOB)))
    sim.step(10)
    assert sim.steps == 10 and sim.t == pytest.approx(10 * sim.dt)
    for a in (sim.positions, sim.velocities):
        assert a.shape == (sim.voxels, 3) and a.dtype == np.float64
    assert sim.body_centres.shape == (len(sim.body_labels), 3)
    assert np.all(np.isfinite(sim.positions)) and np.any(sim.velocities != 0)


def test_positions_are_the_programs(tmp_path):
    record = tmp_path / "voxels.csv"
    code, _, err = run_cli("simulate", BLOB, "--duration", 0.02, "--record-every", 0.01, "--record-voxels", record)
    assert code == 0, err
    rows = np.loadtxt(record, delimiter=",", skiprows=1)
    sim = evovox.Simulation(evovox.read_vxa(str(BLOB)))
    sim.run(0.02)
    last = rows[rows[:, 0] == rows[-1, 0]]
    assert last[0, 0] == pytest.approx(sim.t, abs=1e-9)
    np.testing.assert_allclose(sim.positions, last[:, 2:5], rtol=1e-8, atol=1e-12)  # the file's 10 digits


def test_divergence_raises_with_the_reason(robot_file):
    scene = evovox.Robot.read(str(robot_file)).to_scene("ground", physics={"max_speed": 1e-9})
    sim = evovox.Simulation(scene)
    reason = r"^simulation diverged at step \d+ \(t = [0-9.]+ s\): voxel \d+ speed [0-9.e-]+ m/s exceeds the limit 1e-09 m/s$"
    with pytest.raises(evovox.DivergedError, match=reason):
        sim.run(0.01)
    assert issubclass(evovox.DivergedError, RuntimeError)


def test_a_bad_scene_is_the_programs_message():
    bad = SOURCE_DIR / "tests" / "data" / "vxa" / "bad_dimension.vxa"
    with pytest.raises(ValueError) as e:
        evovox.read_vxa(str(bad))
    assert str(e.value) == cli_error("simulate", bad)
