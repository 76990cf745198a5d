"""The cylinder particle case on the frozen coarse gas field.

Integration of the cloud: every parcel accounted for, the wall statistics
against the closed-form sphere rebound of eqs. (1)-(5), a restart equal to the
uninterrupted run, serial and 2-rank runs alike, and bad input refused.
"""

from __future__ import annotations

import math
import shutil
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from dustyfoam import particles as P
from dustyfoam.foamrun import run

CASE = "cylinderM3/particles"


def set_cloud(case: Path, **entries: str) -> None:
    for key, value in entries.items():
        run(["foamDictionary", "constant/cloudParameters", "-entry", key, "-set", value], cwd=case)


@pytest.fixture
def cylinder(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> Path:
    case = case_copy(CASE)
    set_cloud(case, gasCase=f'"{coarse_gas_case}"', nParcels="1500")
    return case


def lashkov_an(speed: float, sin_alpha: float, A: float = 0.1, n: float = 0.61) -> float:
    """The reading of the normal restitution (doc/model-readings.md sect. 1) of the contact point."""
    return 1.0 - (1.0 - math.exp(-A * speed**n)) * sin_alpha


def sphere_energy_loss(speed: float, alpha_deg: float) -> float:
    """Delta E / E_in of a non-spinning sphere, eqs. (1)-(5) solved by hand
    (doc/derivations.md sect. 1).

    Contact point r_c = -R n: V_c = V, C_f = exp(r_c.V/|r_c||V|) = exp(sin a).
    The tangential slip changes by 7/2 of the centre's tangential change, so
    du = -C_f dv u / (|V| + 7/4 C_f dv), dv = (1 + a_n)|v|; the spin takes
    I w^2/2 = (5/2) m du^2 / 2.
    """
    a = math.radians(alpha_deg)
    u, v = speed * math.cos(a), speed * math.sin(a)
    an = lashkov_an(speed, math.sin(a))
    dv = (1 + an) * v
    cf = math.exp(math.sin(a))
    du = -cf * dv * u / (speed + 1.75 * cf * dv)
    e_after = (u + du) ** 2 + (an * v) ** 2 + 2.5 * du**2
    return 1.0 - e_after / speed**2


def test_spheres_accounted_for_and_energy_loss(cylinder: Path) -> None:
    set_cloud(cylinder, wallInteraction="sphereRebound")
    run(["./Allrun"], cwd=cylinder)
    pictures = sorted((cylinder / "postProcessing" / "pictures").glob("*.png"))
    names = sorted(p.stem.split("_")[0] for p in pictures)
    assert names == ["energy", "erosion", "mach"] and all(p.stat().st_size > 10_000 for p in pictures)
    c = P.read_counters(cylinder / "log.dustyParcelFoam")
    assert c["injected"] == 1500 and c["lost"] == 0 and c["in_flight"] == 0
    assert c["escaped"] + c["deposited"] == c["injected"]
    bins = P.read_wall_statistics(cylinder)
    # 10 um spheres reach the wall at almost the free-stream speed
    assert 0.9 * 600 < bins.mean_impact_speed_m_s[0] < 600
    # each bin against the closed form at its mean speed and angle (the
    # bins are 5 deg wide: a few per cent of spread)
    for k in range(0, 12):
        if bins.parcels[k] < 30:
            continue
        speed = bins.mean_impact_speed_m_s[k]
        e_in = speed**2 / 600.0**2  # E_in/E_p, no spin before the impact
        expected = e_in * sphere_energy_loss(speed, bins.mean_impact_angle_deg[k])
        assert bins.mean_dE_over_E[k] == pytest.approx(expected, rel=0.03), k
    assert np.all(bins.mean_contacts[bins.parcels > 0] == 1)


def test_cell_point_interpolation_close_to_cell_values(cylinder: Path, tmp_path: Path) -> None:
    other = tmp_path / "cellPoint"
    shutil.copytree(cylinder, other)
    set_cloud(other, interpolation="cellPoint")
    run(["./Allrun", "-no-pictures"], cwd=cylinder)
    run(["./Allrun", "-no-pictures"], cwd=other)
    assert "interpolation cellPoint" in (other / "log.dustyParcelFoam").read_text()
    a = P.read_wall_statistics(cylinder)
    b = P.read_wall_statistics(other)
    assert P.read_counters(other / "log.dustyParcelFoam")["lost"] == 0
    # 10 um spheres barely feel the gas: the same impacts within a few per cent
    assert b.mean_dE_over_E[0] == pytest.approx(a.mean_dE_over_E[0], rel=0.03)
    assert b.parcels.sum() == pytest.approx(a.parcels.sum(), rel=0.03)


@pytest.mark.parametrize("sampling", ["random", "stratified"])
def test_restart_equals_uninterrupted_run(cylinder: Path, tmp_path: Path, sampling: str) -> None:
    """Stopped at 1e-4, in the middle of the cloud's entry (until ~1.85e-4), and
    continued to 3e-4: the wall sums and the parcels' fields of the uninterrupted run,
    also with stratified start positions (the parcels still to enter keep their
    slices at the restart)."""
    set_cloud(cylinder, shapeFractions="{ prism 1; }", positionSampling=sampling)
    run(["foamDictionary", "system/controlDict", "-entry", "endTime", "-set", "3e-4"], cwd=cylinder)
    restart = tmp_path / "restart"
    shutil.copytree(cylinder, restart)
    run(["./Allrun", "-no-pictures"], cwd=cylinder)

    # the same run stopped at 1e-4, then continued from its last time
    run(["foamDictionary", "system/controlDict", "-entry", "endTime", "-set", "1e-4"], cwd=restart)
    run(["./Allrun", "-no-pictures"], cwd=restart)
    entered = P.read_counters(restart, "0.0001")["injected"]
    assert 0 < entered < 1500, entered  # stopped while the cloud enters
    run(["foamDictionary", "system/controlDict", "-entry", "endTime", "-set", "3e-4"], cwd=restart)
    run(["dustyParcelFoam"], cwd=restart, log="dustyParcelFoam.restart")

    a = P.read_wall_statistics(cylinder, time="0.0003")
    b = P.read_wall_statistics(restart, time="0.0003")
    assert a.parcels.sum() > 100
    np.testing.assert_array_equal(a.parcels, b.parcels)
    np.testing.assert_allclose(a.mean_dE_over_E, b.mean_dE_over_E, rtol=1e-9, atol=1e-12)
    for field in ("U", "omega", "orientationW", "orientationV", "nContacts"):
        fa = (cylinder / "0.0003" / "lagrangian" / "cloud" / field).read_bytes()
        fb = (restart / "0.0003" / "lagrangian" / "cloud" / field).read_bytes()
        assert fa == fb, field


def test_serial_and_parallel_alike(cylinder: Path, tmp_path: Path) -> None:
    set_cloud(cylinder, shapeFractions="{ prism 1; }")
    parallel = tmp_path / "parallel"
    shutil.copytree(cylinder, parallel)
    run(["./Allrun", "-no-pictures"], cwd=cylinder)
    run(["./Allrun-parallel", "-no-pictures"], cwd=parallel)
    s = P.read_counters(cylinder / "log.dustyParcelFoam")
    p = P.read_counters(parallel / "log.dustyParcelFoam")
    assert p["injected"] == s["injected"] and p["lost"] == 0
    a = P.read_wall_statistics(cylinder)
    b = P.read_wall_statistics(parallel)
    # the same candidates, the same tracking: the impacts agree closely
    assert abs(a.parcels.sum() - b.parcels.sum()) <= 0.01 * a.parcels.sum()
    ok = a.parcels > 50
    diff = np.abs(a.mean_dE_over_E - b.mean_dE_over_E)[ok]
    err = np.hypot(a.stderr_dE_over_E, b.stderr_dE_over_E)[ok]
    assert np.all(diff <= 3 * err + 1e-9)


BAD_INPUT = [
    ("negative diameter", {"sizeDistribution": "{ type fixed; d -1e-6; }"}, "d"),
    ("unknown wall model", {"wallInteraction": "bouncy"}, "wallInteractionModel"),
    ("density not positive", {"density": "0"}, "density"),
    ("alpha_p >= 1", {"volumeFraction": "1"}, "volumeFraction"),
    ("sigma <= 1", {"sizeDistribution": "{ type lognormal; mostProbable 1e-5; sigma 1; }"}, "sigma"),
    ("shape ratio > 1", {"bByA": "1.2"}, "bByA"),
    ("unknown collision model", {"collisionModel": "billiard"}, "collisionModel"),
    ("gas time missing", {"gasTime": "12345"}, "gasTime"),
]


@pytest.mark.parametrize("what,entries,name", BAD_INPUT, ids=[b[0] for b in BAD_INPUT])
def test_bad_input_stops_naming_the_entry(
    cylinder: Path, what: str, entries: dict[str, str], name: str
) -> None:
    set_cloud(cylinder, **entries)
    proc = subprocess.run(["./Allrun"], cwd=cylinder, capture_output=True, text=True)
    assert proc.returncode != 0, what
    logs = "".join(p.read_text() for p in cylinder.glob("log.*")) + proc.stderr
    assert name in logs, (what, logs[-3000:])
    assert not (cylinder / "0.0001").exists()


def test_missing_gas_field_named(cylinder: Path, coarse_gas_case: Path) -> None:
    run(["python", "-m", "dustyfoam.particles", "import-gas", str(coarse_gas_case), "."], cwd=cylinder)
    (cylinder / "0" / "T").unlink()
    proc = subprocess.run(["dustyParcelFoam"], cwd=cylinder, capture_output=True, text=True)
    assert proc.returncode != 0
    assert "gas field T" in proc.stdout + proc.stderr


def test_restitution_out_of_range(cylinder: Path) -> None:
    set_cloud(cylinder, wallInteraction="restitution", restitution="{ e 1.5; mu 0.9; }")
    proc = subprocess.run(["./Allrun"], cwd=cylinder, capture_output=True, text=True)
    assert proc.returncode != 0
    log = (cylinder / "log.dustyParcelFoam").read_text()
    assert "entry 'e' = 1.5" in log and "[0, 1]" in log
