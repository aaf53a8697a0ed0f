"""evovox.mean_interval and evovox.mann_whitney: the report's statistics, against values computed
by hand from their definitions (docs/python.md, "Statistics")."""
import math

import pytest

import evovox


def test_mann_whitney_of_separated_samples_is_exact_with_the_smallest_p():
    # All of a below all of b: U = 0, and of the C(6, 3) = 20 equally likely splits 2 are as
    # extreme (U = 0 or U = 9), so p = 2 / 20.
    t = evovox.mann_whitney([1, 2, 3], [4, 5, 6])
    assert t["u"] == 0 and t["exact"] and t["sign"] == -1
    assert t["p"] == pytest.approx(0.1, rel=1e-12)
    # 5 against 5, the scale of docs/environments.md: 2 / C(10, 5) = 2 / 252.
    t = evovox.mann_whitney([6, 7, 8, 9, 10], [1, 2, 3, 4, 5])
    assert t["u"] == 25 and t["sign"] == 1
    assert t["p"] == pytest.approx(2 / 252, rel=1e-12)


def test_mann_whitney_with_ties_uses_the_normal_approximation():
    t = evovox.mann_whitney([1, 2, 2, 3], [2, 3, 4, 5])
    assert not t["exact"]
    # a's U: each 2 ties b's 2 (1/2 each); the 3 is above b's 2 (1) and ties its 3 (1/2).
    assert t["u"] == 2.5
    assert 0 < t["p"] < 1


def test_mean_interval_is_the_student_t_interval():
    m = evovox.mean_interval([1.0, 2.0, 3.0])
    # sd 1, n 3; with 2 degrees of freedom the t distribution's CDF is 1/2 + t / (2 sqrt(2 + t^2)),
    # so its 0.975 quantile is a sqrt(2 / (1 - a^2)) with a = 2 * 0.975 - 1.
    a = 2 * 0.975 - 1
    half = a * math.sqrt(2 / (1 - a * a)) / math.sqrt(3)
    assert m["mean"] == 2.0 and m["n"] == 3 and m["defined"]
    assert m["lo"] == pytest.approx(2.0 - half, rel=1e-12)
    assert m["hi"] == pytest.approx(2.0 + half, rel=1e-12)
    one = evovox.mean_interval([5.0])
    assert not one["defined"] and one["lo"] == one["hi"] == 5.0


def test_a_value_that_is_not_finite_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match=r"evovox.mann_whitney: b\[1\]: expected a finite number"):
        evovox.mann_whitney([1, 2], [3, float("nan")])
    with pytest.raises(ValueError, match=r"evovox.mean_interval: values\[0\]"):
        evovox.mean_interval([float("inf")])
    with pytest.raises(ValueError, match="two non-empty samples"):
        evovox.mann_whitney([], [1])
