"""Python's arguments checked as the program checks them (docs/reliability.md, "Input" and
"Limits"; issue 33): settings nested past the one limit (or holding themselves) and integers
beyond 64 bits raise ValueError, not a crash or a RuntimeError; threads, durations and loop bounds
are refused with the CLI's limits before any work."""
import math
import random
import re

import pytest

import evovox
from conftest import SOURCE_DIR

PUSHER = SOURCE_DIR / "tests" / "data" / "task" / "pusher.json"
SCENE = SOURCE_DIR / "tests" / "data" / "vxa" / "ascii.vxa"
NESTED = "nested deeper than 64 levels"


@pytest.fixture(scope="module")
def robot():
    return evovox.Robot.read(str(PUSHER))


def nested_lists(depth):
    value = 1
    for _ in range(depth):
        value = [value]
    return value


def self_containing_dict():
    d = {}
    d["a"] = d
    return d


def self_containing_list():
    items = []
    items.append(items)
    return items


@pytest.mark.parametrize("make", [self_containing_dict, self_containing_list, lambda: nested_lists(100000),
                                  lambda: {"a": nested_lists(64)}])
def test_settings_nested_past_the_limit_raise_value_error(robot, make):
    with pytest.raises(ValueError, match=NESTED):
        evovox.evaluate(robot, box=make())
    with pytest.raises(ValueError, match=NESTED):
        evovox.evolve(out="unused", set={"task.duration": make()})


def test_settings_nested_to_the_limit_are_converted(robot):
    # The settings dict is level 1 and the list of box 2 ... 64: converted, then refused by the key table.
    with pytest.raises(ValueError) as e:
        evovox.evaluate(robot, box=nested_lists(63))
    assert NESTED not in str(e.value)


@pytest.mark.parametrize("value", [2**63, -(2**63) - 1, 10**100])
def test_integers_beyond_64_bits_raise_value_error(robot, value):
    with pytest.raises(ValueError, match="expected an integer from -9223372036854775808 to 9223372036854775807"):
        evovox.evaluate(robot, scored_box=value)


def random_value(rng, depth):
    """A value of the kinds the conversion meets: nested, shared, self-referential, huge."""
    kind = rng.randrange(9)
    if kind == 0 or depth > 80:
        return rng.choice([0, -1, 2**63, -(2**63), 10**30, 1.5, math.nan, math.inf, "x", True, None, b"b"])
    if kind <= 3:
        return [random_value(rng, depth + 1) for _ in range(rng.randrange(3))]
    if kind <= 5:
        return {rng.choice("abc"): random_value(rng, depth + 1) for _ in range(rng.randrange(3))}
    if kind == 6:
        return tuple(random_value(rng, depth + 1) for _ in range(rng.randrange(3)))
    if kind == 7:
        return nested_lists(rng.choice([10, 63, 64, 65, 1000, 100000]))
    return rng.choice([self_containing_dict(), self_containing_list()])


def test_generated_settings_are_converted_or_refused_never_a_crash(robot):
    """The settings conversion's fuzz target (tests/fuzz/ cannot host Python): every generated
    value, under a key no table has, ends in ValueError (a bad value or the unknown key)."""
    rng = random.Random(33)
    for _ in range(300):
        value = random_value(rng, 0)
        with pytest.raises(ValueError):
            evovox.evaluate(robot, not_a_key=value)
        with pytest.raises(ValueError):
            evovox.evolve(out="unused", set={"not.a_key": value})


def test_threads_are_refused_as_the_cli_refuses_them(robot, tmp_path):
    with pytest.raises(ValueError, match="threads: expected a whole number >= 1"):
        evovox.evaluate_many([robot], threads=-1)
    with pytest.raises(ValueError, match="threads: expected a whole number >= 1"):
        evovox.evolve(out=str(tmp_path / "out"), threads=-1)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("duration", [math.nan, -1.0, math.inf])
def test_report_multi_target_duration_is_finite_and_non_negative(tmp_path, duration):
    with pytest.raises(ValueError, match="multi_target_duration: expected a finite number >= 0"):
        evovox.report(str(tmp_path), multi_target_duration=duration)


def test_endless_work_is_refused_before_it_starts(robot):
    with pytest.raises(ValueError, match=r"steps .*beyond the limit of 1e\+09 steps \(--max-steps\)"):
        evovox.evaluate(robot, duration=1e9)
    with pytest.raises(ValueError, match=r"steps .*beyond the limit"):
        evovox.evaluate_many([robot], duration=1e9)
    with pytest.raises(ValueError, match=r"samples .*beyond the limit"):
        evovox.evaluate(robot, duration=1.0, record=True, frame_rate=1e300)
    with pytest.raises(ValueError, match=r"steps .*beyond the limit"):
        evovox.evaluate(robot, duration=0.5, physics={"dt_frac": 1e-320})
    sim = evovox.Simulation(evovox.read_vxa(str(SCENE)))
    with pytest.raises(ValueError, match=r"Simulation.run: would take inf steps"):
        sim.run(math.inf)
    with pytest.raises(ValueError, match=r"Simulation.step: would take .* steps"):
        sim.step(10**15)
    assert sim.steps == 0
    # A step of 0 s: n steps are n steps, whatever they simulate.
    still = evovox.read_vxa(str(SCENE))
    still.dt_frac = 1e-320
    with pytest.raises(ValueError, match=r"Simulation.step: would take 1e\+15 steps"):
        evovox.Simulation(still).step(10**15)
    scene = evovox.read_vxa(str(SCENE))
    with pytest.raises(ValueError, match="Scene.duration: expected a finite number >= 0, got inf"):
        scene.duration = math.inf


def test_a_deeply_nested_vxd_raises_value_error(tmp_path):
    vxd = tmp_path / "d.vxd"
    vxd.write_text("<VXD>" + "<a>" * 100000 + "</a>" * 100000 + "</VXD>")
    with pytest.raises(ValueError, match=re.escape(str(vxd)) + ": " + NESTED):
        evovox.read_vxa(str(SCENE), vxd=[str(vxd)])
