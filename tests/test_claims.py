"""The claims table (dustyfoam.claims): its statistics and verdict rules on
synthetic data, and one small end-to-end run (2 seeds, tiny clouds and
rebound samples) through the runs, the measures, the JSON and the pictures.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from dustyfoam import claims as C

SEEDS = 4


def samples(mean: float, spread: float = 0.0) -> list[float]:
    """Four seeds' values with the given mean and sample standard deviation."""
    z = np.array([-1.0, 1.0, -1.0, 1.0]) / math.sqrt(4 / 3)  # ddof=1 sd of z is 1
    return (mean + spread * z).tolist()


def table(values: dict[str, dict[str, float | tuple[float, float]]]) -> C.Table:
    out: dict[str, dict[str, list[float]]] = {}
    for config, ms in values.items():
        for k, v in ms.items():
            m, s = v if isinstance(v, tuple) else (v, 0.0)
            out.setdefault(config, {})[k] = samples(m, s)
    return C.Table(out)


# --------------------------------------------------------------------------- #
# Statistics
# --------------------------------------------------------------------------- #


def test_pool_is_the_mean_and_its_standard_error() -> None:
    rng = np.random.default_rng(3)
    x = rng.normal(2.0, 0.5, size=10)
    v = C.pool(x)
    assert v.value == pytest.approx(np.mean(x))
    assert v.stderr == pytest.approx(np.std(x, ddof=1) / math.sqrt(10))
    assert v.n == 10


def test_ratio_error_propagates_both_relative_errors() -> None:
    a, b = C.Value(6.0, 0.3, 4), C.Value(2.0, 0.08, 4)
    r = C.ratio(a, b)
    assert r.value == pytest.approx(3.0)
    assert r.rse == pytest.approx(math.hypot(0.05, 0.04))


def test_ratio_error_matches_monte_carlo() -> None:
    rng = np.random.default_rng(7)
    a, b = C.Value(5.0, 0.1, 4), C.Value(2.5, 0.05, 4)
    mc = rng.normal(a.value, a.stderr, 200000) / rng.normal(b.value, b.stderr, 200000)
    assert C.ratio(a, b).stderr == pytest.approx(mc.std(), rel=0.03)


# --------------------------------------------------------------------------- #
# Rules on synthetic measures
# --------------------------------------------------------------------------- #

CYL = "cylinder:default"
RB = "rebound:100ms:default"


def cyl(config: str) -> str:
    return f"{CYL}:{config}"


def shielding_table(sphere_on: float, prism_on: float, off: float = 0.85, spread: float = 0.01) -> C.Table:
    return table({
        cyl("sphere_none_1e-3"): {"wall_energy_fraction": (off, spread)},
        cyl("prism_none_1e-3"): {"wall_energy_fraction": (off, spread)},
        cyl("sphere_dsmc_1e-3"): {"wall_energy_fraction": (sphere_on, spread)},
        cyl("prism_dsmc_1e-3"): {"wall_energy_fraction": (prism_on, spread)},
    })


@pytest.mark.parametrize(("sphere_on", "prism_on", "verdict"), [
    (0.40, 0.20, C.REPRODUCED),        # both shielded, prisms more
    (0.40, 0.40, C.PARTLY),            # shielded the same
    (0.40, 0.45, C.PARTLY),            # prisms less
    (0.84, 0.83, C.NOT_REPRODUCED),    # no shielding
])
def test_shielding_rule(sphere_on: float, prism_on: float, verdict: str) -> None:
    row = C.row_shielding(shielding_table(sphere_on, prism_on), CYL)
    assert row.verdict == verdict
    s = {d["configuration"]: d["value"] for d in row.derived if d["name"] == "shielding S"}
    assert s[f"{CYL}:sphere_1e-3"] == pytest.approx(1 - sphere_on / 0.85)


def pattern_table(change: dict[str, float], spread: float = 0.01) -> C.Table:
    """Every pattern measure 1.0 without collisions, 1 + change[shape] with them."""
    values: dict[str, dict[str, float | tuple[float, float]]] = {}
    for s in C.SHAPES:
        for k in (*C.PATTERN, "wall_energy_fraction"):
            values.setdefault(cyl(f"{s}_none_1e-3"), {})[k] = (1.0, spread)
            for alpha in ("1e-3", "1e-4"):
                values.setdefault(cyl(f"{s}_dsmc_{alpha}"), {})[k] = (1.0 + change.get(s, 0.0), spread)
    return table(values)


def test_collisions_change_the_pattern_rule() -> None:
    assert C.row_collisions_1e3(pattern_table({s: -0.5 for s in C.SHAPES}), CYL).verdict == C.REPRODUCED
    assert C.row_collisions_1e3(pattern_table({"prism": -0.5}), CYL).verdict == C.PARTLY
    assert C.row_collisions_1e3(pattern_table({}), CYL).verdict == C.NOT_REPRODUCED
    # a large change within the noise is no change
    assert C.row_collisions_1e3(pattern_table({s: 0.3 for s in C.SHAPES}, spread=0.4), CYL).verdict == C.NOT_REPRODUCED


def test_no_role_at_1e_4_rule() -> None:
    assert C.row_collisions_1e4(pattern_table({}), CYL).verdict == C.REPRODUCED
    assert C.row_collisions_1e4(pattern_table({"sphere": 0.05}), CYL).verdict == C.REPRODUCED
    assert C.row_collisions_1e4(pattern_table({"prism": -0.5}), CYL).verdict == C.NOT_REPRODUCED


def test_prism_twice_rule() -> None:
    def verdict(r: float) -> str:
        return C.row_prism_twice(table({RB: {"prism_mode_v_over_sphere_v_90": (r, 0.02)}}), RB).verdict

    assert verdict(2.0) == C.REPRODUCED
    assert verdict(1.6) == C.REPRODUCED
    assert verdict(1.4) == C.PARTLY
    assert verdict(8.8) == C.PARTLY
    assert verdict(1.0) == C.NOT_REPRODUCED


def test_indicatrix_rule() -> None:
    def verdict(modes: list[float]) -> str:
        return C.row_indicatrix(table({RB: {f"modes_F/alpha1={a}": m for a, m in zip(range(10, 100, 10), modes)}}),
                                RB).verdict

    assert verdict([1, 1, 1, 1, 1, 1, 2, 2, 2]) == C.REPRODUCED
    assert verdict([1, 1, 1, 1, 1, 1, 1, 2, 2]) == C.REPRODUCED
    assert verdict([1, 1, 1, 1, 1, 1, 1, 1, 2]) == C.PARTLY
    assert verdict([1] * 9) == C.NOT_REPRODUCED
    assert verdict([1, 1, 2, 1, 1, 1, 1, 2, 2]) == C.NOT_REPRODUCED


def size_table(poly: float, sphere: float, coll: float) -> C.Table:
    ms = (*C.PATTERN, "wall_energy_fraction")
    return table({
        cyl("prism_none_1e-3"): {k: (1.0, 0.01) for k in ms},
        cyl("prism_sigma1.728_none_1e-3"): {k: (poly, 0.01) for k in ms},
        cyl("sphere_none_1e-3"): {k: (sphere, 0.01) for k in ms},
        cyl("prism_dsmc_1e-3"): {k: (coll, 0.01) for k in ms},
    })


def test_size_dispersion_rule() -> None:
    assert C.row_size(size_table(1.05, 0.2, 0.5), CYL).verdict == C.REPRODUCED
    assert C.row_size(size_table(1.3, 0.2, 0.5), CYL).verdict == C.PARTLY
    assert C.row_size(size_table(1.8, 0.2, 0.5), CYL).verdict == C.NOT_REPRODUCED


def test_reach_rule() -> None:
    def verdict(prism: float, cut: float) -> str:
        t = table({cyl(f"{s}_none_1e-3"): {"reach_p90_mm": 1.0, "reach_p95_mm": (v, 0.02),
                                                 "flight_p50_mm": 1.0, "flight_p95_mm": 1.0}
                   for s, v in (("sphere", 1.0), ("ellipsoid", 1.5), ("prism", prism), ("cutPrism", cut))})
        return C.row_reach(t, CYL).verdict

    assert verdict(5.0, 8.0) == C.REPRODUCED
    assert verdict(1.5, 8.0) == C.PARTLY
    assert verdict(1.0, 1.0) == C.NOT_REPRODUCED


def test_markdown_and_json_fields(tmp_path: Path) -> None:
    rows = [C.row_shielding(shielding_table(0.4, 0.2), CYL)]
    meta = {"gas_level": {"level": "coarse", "cells": 7560, "note": "the coarse level"}, "seeds": [1, 2, 3, 4],
            "parcels": C.study_parcels(), "trials": 10, "jobs": 2, "wall_time_s": 1.0, "load_before": 0.0,
            "load_after": 0.0}
    C.write_table(rows, meta, tmp_path, {"fig10.png": "Fig. 10"})
    data = json.loads((tmp_path / "claims.json").read_text())
    row = data["rows"][0]
    for key in ("claim", "paper", "measures", "seeds", "parcels", "gas_level", "rule", "verdict"):
        assert key in row
    assert {"name", "configuration", "value", "stderr"} <= set(row["measures"][0])
    text = (tmp_path / "claims.md").read_text()
    assert "![Fig. 10](fig10.png)" in text and row["rule"] in text and "coarse" in text


def test_parcels_per_study() -> None:
    """--parcels-scale scales every study, --parcels STUDY=N then sets single
    ones; unknown studies and N < 1 are refused by name; claims.md says whether
    the collisional runs reached the parcels of their convergence study."""
    assert C.study_parcels() == C.PARCELS
    scaled = C.study_parcels(2.0, {"dsmc_1e-3": 48000})
    assert scaled == {**{k: 2 * v for k, v in C.PARCELS.items()}, "dsmc_1e-3": 48000}
    assert C.parcels_for(C.Config("sphere", True), 2.0, {"dsmc_1e-3": 48000}) == 48000
    assert C.parcels_for(C.Config("sphere", True, "1e-4"), 2.0, {"dsmc_1e-3": 48000}) == 2 * C.PARCELS["dsmc_1e-4"]
    assert C.parse_parcels("dsmc_1e-4=12000") == ("dsmc_1e-4", 12000)
    with pytest.raises(ValueError, match="unknown study 'dsmc'"):
        C.study_parcels(1.0, {"dsmc": 10})
    with pytest.raises(ValueError, match="at least 1 parcel"):
        C.study_parcels(1.0, {"none": 0})
    with pytest.raises(Exception, match="expected STUDY=N"):
        C.parse_parcels("48000")
    assert "not converged" in C.convergence_note(C.study_parcels())
    assert "dsmc_1e-3: 3000 < 48000" in C.convergence_note(C.study_parcels())
    converged = C.study_parcels(1.0, C.CONVERGED_PARCELS)
    assert "not converged" not in C.convergence_note(converged)


# --------------------------------------------------------------------------- #
# One small end-to-end run
# --------------------------------------------------------------------------- #


@pytest.fixture(scope="module")
def small(coarse_gas_case: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[C.Table, dict[str, list[str]], Path]:
    out = tmp_path_factory.mktemp("claims")
    reading = C.READINGS["default"]
    samples_: dict[str, dict[str, list[float]]] = {}
    cases: dict[str, list[str]] = {}
    for seed in (1, 2):
        for config in (C.Config("sphere", False), C.Config("prism", False)):
            case = C.run_cylinder(config, reading, seed, 150, coarse_gas_case, out)
            key = f"{CYL}:{config.name}"
            for k, v in C.cylinder_measures(case).items():
                samples_.setdefault(key, {}).setdefault(k, []).append(v)
            cases.setdefault(f"cylinder:default:{config.name}", []).append(str(case))
        d = C.run_rebound(reading, seed, 3000, out)
        for k, v in C.rebound_measures(d).items():
            samples_.setdefault(RB, {}).setdefault(k, []).append(v)
        cases.setdefault(RB, []).append(str(d))
    return C.Table(samples_), cases, out


def test_seeds_are_independent(small: tuple[C.Table, dict[str, list[str]], Path]) -> None:
    t, _, _ = small
    reach = t.samples[f"{CYL}:prism_none_1e-3"]["reach_p95_mm"]
    assert reach[0] != reach[1]
    spin = t.samples[RB]["mean_spin/prism"]
    assert spin[0] != spin[1]


def test_measures_are_physical(small: tuple[C.Table, dict[str, list[str]], Path]) -> None:
    t, _, _ = small
    sphere, prism = t.values[f"{CYL}:sphere_none_1e-3"], t.values[f"{CYL}:prism_none_1e-3"]
    assert sphere["mean_contacts"].value == pytest.approx(1.0)
    assert 1.0 < prism["mean_contacts"].value < 10
    for m in (sphere, prism):
        assert 0 < m["wall_energy_fraction"].value <= 1
        assert m["reach_p95_mm"].value >= m["reach_p90_mm"].value >= 0
        assert m["flight_p95_mm"].value >= m["flight_p50_mm"].value > 0
        assert m["layer_density"].value > 0 and m["layer_thickness_mm"].value > 0
    # the sphere's exact normal restitution at 90 deg, from the Lashkov law of doc/model-readings.md 1
    r = t.values[RB]
    assert 0 < r["prism_mode_v_over_sphere_v_90"].value
    assert 0 <= r["prism_fraction_2_5_contacts/alpha1=90"].value <= 1


def test_rows_and_pictures_from_the_runs(small: tuple[C.Table, dict[str, list[str]], Path]) -> None:
    from dustyfoam import pictures as P

    t, cases, out = small
    rows = [C.row_mean_vs_mode(t, RB), C.row_indicatrix(t, RB), C.row_prism_twice(t, RB),
            C.row_contacts(t, RB, CYL), C.row_twist(t, RB, CYL)]
    assert all(r.verdict in (C.REPRODUCED, C.PARTLY, C.NOT_REPRODUCED) for r in rows)
    made = P.claims_pictures(cases, out, "gas: coarse level")
    for name in ("fig4_100ms.png", "fig5_100ms.png", "fig7_100ms.png", "fig11.png"):
        assert name in made and (out / name).stat().st_size > 10000
    png = P.mach_particles_panels({"sphere": Path(cases[f"{CYL}:sphere_none_1e-3"][0]),
                                   "prism": Path(cases[f"{CYL}:prism_none_1e-3"][0])},
                                  out / "panels.png", "caption", time=1.2e-4, ncols=2)
    assert png.stat().st_size > 10000


def test_progress_line_names_the_run_and_what_is_left() -> None:
    from dustyfoam.claims import progress_line

    line = progress_line(7, 52, "ellipsoid_dsmc_1e-3_default_s2", 2073.8)
    assert "[7/52]" in line and "ellipsoid_dsmc_1e-3_default_s2" in line
    assert "45 to go" in line and "34.6 min" in line
