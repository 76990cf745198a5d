"""The choice of the studies' gas level (dustyfoam.gaslevels): the agreement
rule on synthetic seeds, worked by hand."""

from __future__ import annotations

import math

import pytest

from dustyfoam import gaslevels as G


def seeds(mean: float, sd: float) -> list[float]:
    """Four samples with the given mean and sample standard deviation (so se = sd / 2)."""
    z = [-1.0, 1.0, -1.0, 1.0]
    return [mean + sd * v / math.sqrt(4 / 3) for v in z]


def values(per_level: dict[str, tuple[float, float]]) -> dict[str, dict[str, dict[str, list[float]]]]:
    return {lv: {"sphere_10um": {m: seeds(*v) for m in G.MEASURES}} for lv, v in per_level.items()}


def test_pooled_is_mean_and_standard_error() -> None:
    m, se = G.pooled(seeds(2.0, 0.4))
    assert m == pytest.approx(2.0) and se == pytest.approx(0.2)


def test_within_two_percent_agrees_whatever_the_statistics() -> None:
    ok, rel, _ = G.agrees((1.019, 1e-9), (1.0, 1e-9))
    assert ok and rel == pytest.approx(0.019)


def test_beyond_two_percent_and_two_standard_errors_differs() -> None:
    # difference 0.05, se of the difference hypot(0.01, 0.01) = 0.01414: 3.5 se
    ok, rel, rel_se = G.agrees((1.05, 0.01), (1.0, 0.01))
    assert not ok and rel == pytest.approx(0.05) and rel_se == pytest.approx(0.014142, rel=1e-4)


def test_beyond_two_percent_within_the_scatter_agrees() -> None:
    # difference 0.05, se of the difference 0.0283: 1.77 se
    assert G.agrees((1.05, 0.02), (1.0, 0.02))[0]


def test_the_coarsest_agreeing_level_is_chosen() -> None:
    r = G.compare(values({"coarse": (1.10, 0.01), "medium": (1.01, 0.01), "paper": (1.0, 0.01)}),
                  ["coarse", "medium", "paper"])
    assert r["agrees"] == {"coarse": False, "medium": True, "paper": True}
    assert r["chosen"] == "medium"
    r = G.compare(values({"coarse": (1.005, 0.01), "medium": (1.01, 0.01), "paper": (1.0, 0.01)}),
                  ["coarse", "medium", "paper"])
    assert r["chosen"] == "coarse"


def test_the_finest_is_chosen_if_no_coarser_level_agrees() -> None:
    r = G.compare(values({"coarse": (1.2, 0.001), "medium": (1.1, 0.001), "paper": (1.0, 0.001)}),
                  ["coarse", "medium", "paper"])
    assert r["chosen"] == "paper"
