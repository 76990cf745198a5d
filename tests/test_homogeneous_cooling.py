"""DSMC collisions against kinetic theory (tutorials/validation/homogeneousCooling).

A periodic box of spheres with Maxwellian velocities and spins and no gas
forces, cooled by the cloud's ``dsmc`` collision model only:

- elastic smooth spheres: the measured collision frequency per particle
  equals the dilute-gas value ``4 n d^2 sqrt(pi T_tr/m)`` with
  ``T_tr = m <|v - w|^2>/3`` in joules per particle (``kinetic.py``);
- rough inelastic spheres: ``T_tr(t)``, ``T_rot(t)`` follow the
  homogeneous-cooling ODEs (Huthmann & Zippelius 1997; Luding et al. 1998)
  with ``e_n = a_pn`` and ``beta = -a_pt`` (eq. 15 as printed keeps the sign
  of the tangential slip, U_t+ = a_pt U_t-; a_pt = 0.9 is nearly smooth);
- the results do not depend on the parcel weight (nor on unequal weights
  in a cell) within the statistical error;
- serial and 2-rank runs agree; a restart continues the run bit for bit;
- partners from subcells leave the rates of this homogeneous gas unchanged;
- momentum: conserved to round-off with equal weights, a zero-mean random
  walk of the size of the statistical error with unequal weights.

The statistical error of T at one instant is about sqrt(2/(3 N)) with N
parcels (0.6% at 16000); the ODE starts from the run's measured initial
temperatures, so the tolerances hold the dynamics' own noise.
"""

from __future__ import annotations

import math
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from dustyfoam import cooling as C
from dustyfoam.foamrun import run
from dustyfoam.dictedit import set_values

CASE = "validation/homogeneousCooling"


def set_entries(case: Path, **entries: str) -> None:
    """Change caseParameters as the documented command does (comments and digits kept)."""
    set_values(case, "constant/caseParameters", **entries)


def run_case(case: Path, parallel: bool = False, **entries: str) -> tuple[C.CoolingParameters, dict]:
    set_entries(case, **entries)
    run(["./Allrun", "-parallel"] if parallel else ["./Allrun"], cwd=case)
    log = (case / "log.dustyParcelFoam").read_text()
    assert "End" in log, log[-2000:]
    return C.read_parameters(case), C.read_temperatures(case)


def ode_errors(params: C.CoolingParameters, d: dict) -> tuple[float, float]:
    """Max relative deviation of T_tr and T_rot from the ODEs."""
    T_tr, T_rot = C.reference(params, d["t"], d["T_tr"][0], d["T_rot"][0])
    e_tr = float(np.max(np.abs(d["T_tr"] / T_tr - 1)))
    e_rot = float(np.max(np.abs(d["T_rot"] / T_rot - 1))) if params.T_rot0 > 0 else 0.0
    return e_tr, e_rot


@pytest.fixture
def cooling(case_copy: Callable[[str], Path]) -> Path:
    return case_copy(CASE)


def test_parameters_json(cooling: Path) -> None:
    import json

    run(["python", "-m", "dustyfoam.cooling", "parameters", "."], cwd=cooling)
    data = json.loads((cooling / "postProcessing" / "parameters.json").read_text())
    for key in ("a_pn", "a_pt", "d_m", "rho_p", "n_per_m3", "T_tr0", "T_rot0"):
        assert key in data
    assert data["a_pn"] == 0.5 and data["a_pt"] == 0.9


def test_elastic_smooth_collision_frequency(cooling: Path) -> None:
    params, d = run_case(cooling, a_pn="1", a_pt="1", nParcels="16000")
    # elastic smooth spheres with equal weights: energy exactly conserved
    assert np.max(np.abs(d["T_tr"] / d["T_tr"][0] - 1)) < 1e-9
    assert np.max(np.abs(d["T_rot"] / d["T_rot"][0] - 1)) < 1e-12
    measured = (d["collisions"][-1] - d["collisions"][0]) / (d["t"][-1] - d["t"][0])
    theory = params.collision_frequency(float(np.mean(d["T_tr"])))
    ratio = measured / theory
    print(f"collision frequency: measured {measured:.6g} 1/s, theory {theory:.6g} 1/s,"
          f" ratio {ratio:.5f}")
    assert abs(ratio - 1) < 0.02
    # 8.5 collisions per particle over the run (omega_c t = 14250/s x 0.6 ms)
    assert d["collisions"][-1] > 8

    # the written field: collisions per particle per second in each cell
    from foamlib import FoamFieldFile

    last = max((p for p in cooling.iterdir() if p.name.replace(".", "").isdigit()
                and p.name != "0"), key=lambda p: float(p.name))
    nu = np.asarray(FoamFieldFile(last / "dsmcCollisionFrequency").internal_field, dtype=float)
    assert nu.shape == (16,)
    assert abs(nu.mean() / theory - 1) < 0.02
    # every cell at the same rate within its own statistical error (~2%)
    assert np.max(np.abs(nu / theory - 1)) < 0.08


@pytest.mark.parametrize(
    "a_pn, a_pt, T_rot0",
    [("0.5", "0.9", "1.4e-10"), ("0.8", "-0.5", "0.3e-10")],
    ids=["paper-0.5-0.9", "rough-0.8--0.5"],
)
def test_cooling_follows_odes(cooling: Path, a_pn: str, a_pt: str, T_rot0: str) -> None:
    params, d = run_case(cooling, a_pn=a_pn, a_pt=a_pt, T_rot0=T_rot0, nParcels="16000")
    e_tr, e_rot = ode_errors(params, d)
    print(f"(a_pn, a_pt) = ({a_pn}, {a_pt}): max error T_tr {e_tr:.4f}, T_rot {e_rot:.4f},"
          f" T_tr(end)/T_tr(0) = {d['T_tr'][-1] / d['T_tr'][0]:.3f},"
          f" T_rot(end)/T_rot(0) = {d['T_rot'][-1] / d['T_rot'][0]:.3f}")
    assert e_tr < 0.03 and e_rot < 0.03
    # it does cool substantially (not a trivially flat comparison)
    assert d["T_tr"][-1] < 0.5 * d["T_tr"][0]


def test_subcells_keep_the_rates(cooling: Path, tmp_path: Path) -> None:
    # partners from subcells of ~2 parcels: the same collision frequency
    # and cooling in this homogeneous gas (velocities independent of position)
    elastic = tmp_path / "elastic"
    run(["cp", "-r", str(cooling), str(elastic)], cwd=tmp_path)
    params, d = run_case(elastic, a_pn="1", a_pt="1", nParcels="16000", subcellParcels="2")
    assert "subcells adaptive" in (elastic / "log.dustyParcelFoam").read_text()
    measured = (d["collisions"][-1] - d["collisions"][0]) / (d["t"][-1] - d["t"][0])
    ratio = measured / params.collision_frequency(float(np.mean(d["T_tr"])))
    params, d = run_case(cooling, nParcels="16000", subcellParcels="2")
    e_tr, e_rot = ode_errors(params, d)
    print(f"subcells: collision frequency ratio {ratio:.5f}, cooling max error"
          f" T_tr {e_tr:.4f}, T_rot {e_rot:.4f}")
    assert abs(ratio - 1) < 0.02
    assert e_tr < 0.03 and e_rot < 0.03


def test_weight_independence(cooling: Path, tmp_path: Path) -> None:
    results = {}
    for label, entries in {
        "w=8": dict(nParcels="4000"),
        "w=2": dict(nParcels="16000"),
        "spread": dict(nParcels="16000", weightSpread="0.6"),
    }.items():
        case = tmp_path / label
        run(["cp", "-r", str(cooling), str(case)], cwd=tmp_path)
        params, d = run_case(case, **entries)
        results[label] = (params, d)
    finals = {}
    for label, (params, d) in results.items():
        n = params.nParcels
        e_tr, e_rot = ode_errors(params, d)
        # statistical error ~ 1/sqrt(N): 3% at 16000 parcels scaled
        tol = 0.03 * math.sqrt(16000 / n)
        print(f"{label}: {n} parcels, max error T_tr {e_tr:.4f}, T_rot {e_rot:.4f} (tol {tol:.3f})")
        assert e_tr < tol and e_rot < tol, label
        finals[label] = (d["T_tr"][-1], d["collisions"][-1])
    # the runs agree with each other within the statistical error
    ref_T, ref_c = finals["w=2"]
    for label, (T, c) in finals.items():
        assert abs(T / ref_T - 1) < 0.05, label
        assert abs(c / ref_c - 1) < 0.03, label

    # Unequal weights: momentum conserved in expectation only, its random
    # walk a small fraction of the thermal momentum scale
    params = results["spread"][0]
    p = C.read_momentum(tmp_path / "spread")
    P = np.stack([p["Px"], p["Py"], p["Pz"]], axis=1)
    n_real = params.n_per_m3 * 4e-3 * 4e-3 * 1e-3
    scale = n_real * params.mass * math.sqrt(params.T_tr0 / params.mass)
    drift = float(np.max(np.linalg.norm(P - P[0], axis=1))) / scale
    print(f"unequal weights: momentum drift {drift:.2e} of the thermal scale")
    assert 0 < drift < 0.05


def test_optical_depth_reported_without_warning(cooling: Path) -> None:
    # A parcel's optical depth w pi d^2/A (A its cell's area projected along
    # its velocity): in this 2D box of 1 mm x 1 mm x 1 mm cells, A = L H
    # (|v_x| + |v_y|)/|v_xy|, so the largest over 8000 isotropic parcels is
    # within 1e-3 of w pi d^2/(L H), w = n V_box/nParcels = 4 (by hand): far
    # below the warning's 0.3
    run(["./Allrun"], cwd=cooling)
    log = (cooling / "log.dustyParcelFoam").read_text()
    import re

    found = re.findall(r"largest optical depth of a parcel sharing its cell (\S+)", log)
    assert len(found) == 1, log[-1500:]
    w = 2e12 * (4e-3 * 4e-3 * 1e-3) / 8000
    expected = w * math.pi * (10e-6) ** 2 / (1e-3 * 1e-3)
    assert expected == pytest.approx(1.2566e-3, rel=1e-4)
    assert 0.999 * expected < float(found[0]) <= expected * (1 + 1e-9)
    assert "collide as one" not in log


def test_momentum_conserved_equal_weights(cooling: Path) -> None:
    params, _ = run_case(cooling)
    p = C.read_momentum(cooling)
    P = np.stack([p["Px"], p["Py"], p["Pz"]], axis=1)
    n_real = params.n_per_m3 * 4e-3 * 4e-3 * 1e-3
    scale = n_real * params.mass * math.sqrt(params.T_tr0 / params.mass)
    drift = float(np.max(np.linalg.norm(P - P[0], axis=1))) / scale
    assert drift < 1e-10
    # energy decreases monotonically (inelastic collisions only)
    assert np.all(np.diff(p["E"]) <= 1e-12 * p["E"][0])


def test_serial_and_two_ranks_agree(cooling: Path, tmp_path: Path) -> None:
    serial = tmp_path / "serial"
    run(["cp", "-r", str(cooling), str(serial)], cwd=tmp_path)
    params, ds = run_case(serial, nParcels="16000")
    _, dp = run_case(cooling, parallel=True, nParcels="16000")
    assert "Finalising parallel run" in (cooling / "log.dustyParcelFoam").read_text()
    assert len(dp["t"]) == len(ds["t"])
    # the same initial cloud on any number of ranks
    assert dp["T_tr"][0] == pytest.approx(ds["T_tr"][0], rel=1e-12)
    e_tr, e_rot = ode_errors(params, dp)
    print(f"2 ranks: max error T_tr {e_tr:.4f}, T_rot {e_rot:.4f}")
    assert e_tr < 0.03 and e_rot < 0.03
    assert np.max(np.abs(dp["T_tr"] / ds["T_tr"] - 1)) < 0.04
    assert abs(dp["collisions"][-1] / ds["collisions"][-1] - 1) < 0.03
    p = C.read_momentum(cooling)
    assert np.max(np.abs(p["Px"] - p["Px"][0])) < 1e-9 * np.max(np.abs(p["E"]))


def test_restart_continues_exactly(cooling: Path, tmp_path: Path) -> None:
    set_entries(cooling, endTime="3e-4", nWrites="2")
    whole = tmp_path / "whole"
    run(["cp", "-r", str(cooling), str(whole)], cwd=tmp_path)
    _, d_whole = run_case(whole)

    # the same case stopped at the first write time, then restarted
    set_entries(cooling, endTime="1.5e-4", nWrites="1")
    run(["./Allrun"], cwd=cooling)
    set_entries(cooling, endTime="3e-4", nWrites="2")
    # a longer run is no change of the scenario: continued as it is
    run(["dustyParcelFoam"], cwd=cooling, log="dustyParcelFoam.restart")
    d = C.read_temperatures(cooling)
    assert len(d["t"]) == len(d_whole["t"])
    for key in ("T_tr", "T_rot", "collisions"):
        assert np.array_equal(d[key], d_whole[key]), key


@pytest.mark.parametrize(
    "entry, value, name",
    [("a_pn", "1.5", "apn"), ("a_pt", "-1.2", "apt"), ("weightSpread", "1", "weightSpread"),
     ("subcellParcels", "0.5", "subcellParcels")],
)
def test_bad_entries_are_reported(cooling: Path, entry: str, value: str, name: str) -> None:
    set_entries(cooling, **{entry: value})
    with pytest.raises(subprocess.CalledProcessError):
        run(["./Allrun"], cwd=cooling)
    log = (cooling / "log.dustyParcelFoam").read_text()
    assert "FOAM FATAL IO ERROR" in log and name in log and value in log, log[-1500:]


def test_verdict_pass_line_units_and_plot(cooling: Path) -> None:
    import json

    out = run(["./Allrun"], cwd=cooling).stdout.strip().splitlines()
    assert out[-1].startswith("PASS: homogeneousCooling: max relative error"), out[-10:]
    assert "tolerance 0.0424" in out[-1]  # 0.03 sqrt(16000/8000)
    text = "\n".join(out)
    assert "J per particle" in text and "m^2/s^2" in text
    v = json.loads((cooling / "postProcessing" / "verdict.json").read_text())
    params = C.read_parameters(cooling)
    # the same temperature in both units: T/m
    assert v["T_tr_m2_s2"][0] == pytest.approx(v["T_tr_J"][0] / params.mass, rel=1e-12)
    assert v["T_tr_m2_s2"][0] == pytest.approx(100.0, rel=0.05)  # ~10 m/s per component
    assert v["collisions_error"] < 0.02 and v["passed"]
    assert (cooling / "postProcessing" / "verdict.png").stat().st_size > 10_000


def test_verdict_fail_exits_non_zero(cooling: Path) -> None:
    set_entries(cooling, tolerance="1e-5")
    with pytest.raises(subprocess.CalledProcessError) as err:
        run(["./Allrun"], cwd=cooling)
    assert "FAIL: homogeneousCooling" in str(err.value.output)
    last = (cooling / "log.python.verdict").read_text().strip().splitlines()[-1]
    assert last.startswith("FAIL:") and "> tolerance" in last
