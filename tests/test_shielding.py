"""Shielding by the layer of rebounded particles (sect. 7, Fig. 10).

Small clouds (1000 parcels of 10 um spheres) on the coarse gas, with and
without DSMC collisions. The energy loss is the fraction of the incoming
energy the wall takes near the stagnation point (theta <= 30 deg); see
dustyfoam.particles.energy_loss_per_incoming.

The shielding converges in the particles' time step: the collisions are
computed after the parcels' motion, so the time step is divided into
collision steps in which no parcel crosses more than a quarter of its cell
(dsmcCoeffs/maxCourant 0.25); with one collision per 0.1 us step the
incoming parcels skip the wall cells' dense layer of rebounded ones and
the wall takes 1.45 times the converged energy. Checked against the small-
step limit (0.0125 us, one collision per step: the wall cells of 19 um are
crossed in >= 2.6 steps there).

These small clouds are not converged in the number of parcels (a parcel of
the wall cells carries so many real particles that it collides as one; the
run warns): the shielding grows with the parcels (coarse, 3000 / 12000 /
48000 parcels: wall-energy fraction 0.194 / 0.120 / 0.106; medium 0.303 /
0.166 / 0.108, doc/paper-claims.md), so the assertions below are about its
presence and its convergence in the step, not its size.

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


STEP_PARCELS = 1500
STEP_SEEDS = (1, 2)


@pytest.fixture(scope="module")
def steps(coarse_gas_case: Path, tmp_path_factory: pytest.TempPathFactory) -> dict[str, float]:
    """Wall-energy fraction of 10 um spheres at 1e-3 with collisions, mean of two seeds, by step."""
    out = tmp_path_factory.mktemp("steps")
    runs = {"divided 0.1": (1e-7, None), "divided 0.05": (5e-8, None),
            "once 0.1": (1e-7, "0"), "once 0.0125": (1.25e-8, "0")}
    loss = {}
    for name, (dt, courant) in runs.items():
        values = []
        for seed in STEP_SEEDS:
            props = S.seed_properties(seed)
            if courant is not None:
                props["dsmcCoeffs/maxCourant"] = courant
            s = S.Scenario(f"step_{dt:g}_{courant}_s{seed}", {
                "volumeFraction": "1e-3", "collisionModel": "dsmc", "wallInteraction": "sphereRebound",
            }, delta_t=dt, properties=props, functions_off=("phaseFields",))
            case = S.run_scenario(s, coarse_gas_case, out, STEP_PARCELS)
            values.append(S.energy_loss_incoming(case))
            if courant is None:
                log = (case / "log.dustyParcelFoam").read_text()
                assert "collision steps in" in log and "for maxCourant 0.25" in log, log[-1500:]
                # the wall cells' parcels are optically thick at 1500 parcels: said
                assert "collide as one, so the collisions depend on the number of parcels" in log
        loss[name] = sum(values) / len(values)
    return loss


def test_shielding_converged_in_the_time_step(steps: dict[str, float]) -> None:
    # measured (1500 parcels x 2 seeds): divided 0.1 us 0.280, small-step limit 0.284,
    # seed-to-seed scatter ~0.01
    assert steps["divided 0.1"] == pytest.approx(steps["once 0.0125"], abs=0.04)
    assert steps["divided 0.05"] == pytest.approx(steps["once 0.0125"], abs=0.04)
    assert steps["divided 0.1"] == pytest.approx(steps["divided 0.05"], abs=0.04)


def test_one_collision_per_step_misses_the_layer(steps: dict[str, float]) -> None:
    # the error the collision steps remove (0.41 against 0.28 measured): the test above can fail
    assert steps["once 0.1"] > steps["once 0.0125"] + 0.08
