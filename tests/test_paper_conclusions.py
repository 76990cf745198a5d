"""The paper's conclusions of sect. 7, as checks on small clouds.

Non-spherical particles rebound farther upstream from the forward part than
spheres of the same size; size dispersion changes the pattern less than shape
does; prisms make several contacts per rebound. (The collision statements are
checked in test_shielding.py once collisions are on.)
"""

from __future__ import annotations

from pathlib import Path

import pytest

from dustyfoam import studies as S

PARCELS = 1000


@pytest.fixture(scope="module")
def runs(coarse_gas_case: Path, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("conclusions")
    scenarios = {
        "sphere": S.Scenario("sphere", {"shapeFractions": S.SHAPES["sphere"]}, write_interval=2e-5),
        "prism": S.Scenario("prism", {"shapeFractions": S.SHAPES["prism"]}, write_interval=2e-5),
        "prism_poly": S.Scenario("prism_poly", {
            "shapeFractions": S.SHAPES["prism"],
            "sizeDistribution": "{ type lognormal; mostProbable 10e-6; sigma 1.728; minD 1e-7; maxD 1e-4; }",
        }, write_interval=2e-5),
    }
    return {k: S.run_scenario(s, coarse_gas_case, out, PARCELS) for k, s in scenarios.items()}


def test_prisms_rebound_farther_upstream_than_spheres(runs: dict[str, Path]) -> None:
    sphere = S.reach_numbers(runs["sphere"])
    prism = S.reach_numbers(runs["prism"])
    assert sphere["rebounded"] > 0.8 * PARCELS and prism["rebounded"] > 0.8 * PARCELS
    assert prism["max_mm"] > 3 * sphere["max_mm"]
    assert prism["p95_mm"] > 3 * sphere["p95_mm"]


def test_size_dispersion_matters_less_than_shape(runs: dict[str, Path]) -> None:
    sphere = S.reach_numbers(runs["sphere"])["p95_mm"]
    prism = S.reach_numbers(runs["prism"])["p95_mm"]
    poly = S.reach_numbers(runs["prism_poly"])["p95_mm"]
    assert abs(poly - prism) < abs(prism - sphere)


def test_prisms_make_several_contacts(runs: dict[str, Path]) -> None:
    import json

    summary = json.loads((runs["prism"] / "postProcessing" / "particleSummary.json").read_text())
    assert 1.5 < summary["mean_contacts"] < 5
    sphere = json.loads((runs["sphere"] / "postProcessing" / "particleSummary.json").read_text())
    assert sphere["mean_contacts"] == pytest.approx(1.0)
