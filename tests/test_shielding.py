"""Shielding by the layer of rebounded particles (sect. 7, Fig. 10).

Small clouds (1000 parcels of 10 um spheres) on the coarse gas, with and
without DSMC collisions. The energy loss is the fraction of the incoming
energy the wall takes near the stagnation point (theta <= 30 deg); see
dustyfoam.particles.energy_loss_per_incoming.

The paper finds shielding at alpha_p = 1e-3 and none at 1e-4. With
the reading of a_n of doc/model-readings.md sect. 1, near-normal impacts at ~580 m/s keep ~1 % of the
normal velocity: the rebounded particles crawl away at ~5 m/s and the layer
in front of the stagnation point is 12-20 times denser than the free stream,
so collisions matter at 1e-4 too (measured: 0.86 -> 0.55). That disagreement
is asserted below (strict xfail), so the day it goes away the suite says so.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from dustyfoam import studies as S

PARCELS = 1000


@pytest.fixture(scope="module")
def shielding(coarse_gas_case: Path, tmp_path_factory: pytest.TempPathFactory) -> dict[str, float]:
    out = tmp_path_factory.mktemp("shielding")
    loss = {}
    for alpha in ("1e-3", "1e-4"):
        for coll in ("none", "dsmc"):
            s = S.Scenario(f"sphere_{alpha}_{coll}", {
                "volumeFraction": alpha, "collisionModel": coll, "wallInteraction": "sphereRebound",
            }, delta_t=S.COLLISION_DT if coll == "dsmc" else None)
            case = S.run_scenario(s, coarse_gas_case, out, PARCELS)
            loss[f"{alpha}_{coll}"] = S.energy_loss_incoming(case)
    return loss


def test_collisions_shield_the_stagnation_region(shielding: dict[str, float]) -> None:
    assert shielding["1e-3_none"] > 0.8  # 10 um spheres lose most of their energy
    assert shielding["1e-3_dsmc"] < 0.6 * shielding["1e-3_none"]


def test_shielding_weaker_in_the_dilute_cloud(shielding: dict[str, float]) -> None:
    # without collisions the volume fraction does not matter at all
    assert shielding["1e-4_none"] == pytest.approx(shielding["1e-3_none"], rel=1e-9)
    assert shielding["1e-4_dsmc"] > shielding["1e-3_dsmc"]


@pytest.mark.xfail(strict=True, reason="paper: no role at 1e-4; here the slow rebounded layer shields")
def test_collisions_play_no_role_at_1e_4(shielding: dict[str, float]) -> None:
    assert shielding["1e-4_dsmc"] == pytest.approx(shielding["1e-4_none"], rel=0.05)
