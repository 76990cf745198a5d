"""Stress tests under extreme but legal input.

Each case asserts physical invariants, not only that it ran:

- the mesh-free kernels (``Test-stress``, tests/unit/Test-stress): every
  shape, impact speeds 1-3000 m/s, alpha1 from 1e-4 deg (grazing) to 90 deg,
  no spin and 10^6 rad/s, sizes 0.1-100 um, 24 000 random orientations per
  shape and speed: nothing non-finite, no energy gained, nothing left inside
  the wall, every rebound separated, every contact converged; rough-sphere
  collisions at up to 3000 m/s and 10^6 rad/s gain no energy and conserve
  momentum and angular momentum;
- the cylinder case on the frozen coarse gas field: particles of 0.1 and
  100 um, time steps of ~60 particle response times at Courant 5, parcels
  injected touching the wall (stagnation point and flank, in the boundary
  layer), parcels spinning at 10^6 rad/s, a dense cloud (alpha_p = 1e-2)
  with DSMC collisions. Invariants: every parcel accounted for (injected =
  in flight + escaped + deposited, none lost), all parcel fields finite, no
  parcel inside the cylinder, parcel speeds bounded by the gas's, no energy
  gained at the wall in any bin.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from dustyfoam import particles as P
from dustyfoam.foamrun import run

CASE = "cylinderM3/particles"
RADIUS = 0.01  # the cylinder's [m]
# The coarse mesh's wall is a polygon of 1.5 deg facets (120 over the half
# circle): its chords lie up to R (1 - cos 0.75 deg) = 8.57e-5 R inside the
# circle, where a parcel on the wall face is
WALL_SAGITTA = 9e-5
GAS_MAX_SPEED = 620.0  # free stream 600 m/s, the frozen field never exceeds it by much


# ---------------------------------------------------------------- kernels


def test_rebound_and_collision_kernels_under_stress() -> None:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-stress"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    proc = subprocess.run(
        [str(exe), "-n", "2000", "-nCollisions", "200000"],
        capture_output=True, text=True, timeout=300, check=False,
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-4000:]
    cases = [line.split() for line in out.splitlines() if line.startswith("case ")]
    # 4 shapes x 5 speeds x 6 angles x 2 spins
    assert len(cases) == 240, out[-2000:]
    per_shape_speed: dict[tuple[str, str], int] = {}
    for c in cases:
        shape = c[1]
        f = dict(zip(c[2::2], c[3::2]))
        assert float(f["maxEnergyRatio"]) <= 1 + 1e-9, c
        assert f["violations"] == "0" and f["unconverged"] == "0" and f["unseparated"] == "0", c
        per_shape_speed[(shape, f["V"])] = per_shape_speed.get((shape, f["V"]), 0) + int(f["N"])
    assert len(per_shape_speed) == 20
    assert min(per_shape_speed.values()) >= 10_000
    coll = [line for line in out.splitlines() if line.startswith("collisions ")]
    assert len(coll) == 2 and all(line.endswith("violations 0") for line in coll), coll
    assert "OK 0 cases failed" in out


# ---------------------------------------------------------------- cylinder case


def foam_set(case: Path, file: str, **entries: str) -> None:
    for key, value in entries.items():
        run(["foamDictionary", file, "-entry", key, "-set", value], cwd=case)


def set_property(case: Path, key: str, value: str, indent: str = "") -> None:
    """Set an entry of constant/cloudProperties (foamDictionary cannot expand
    its #include "$FOAM_CASE/..." outside a run): the first line ``key ...;``
    at that indentation is replaced, else a top-level entry is appended."""
    path = case / "constant" / "cloudProperties"
    text = path.read_text()
    pattern = re.compile(rf"^{indent}{re.escape(key)}\s+[^\n]*;\s*$", re.M)
    line = f"{indent}{key} {value};"
    if pattern.search(text):
        text = pattern.sub(lambda _: line, text, count=1)
    else:
        text += f"\n{line}\n"
    path.write_text(text)


@pytest.fixture
def cylinder(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> Path:
    case = case_copy(CASE)
    foam_set(case, "constant/cloudParameters", gasCase=f'"{coarse_gas_case}"',
             nParcels="400", cloudLength="0.02")
    # ASCII output: the invariants read the parcels' positions and fields
    foam_set(case, "system/controlDict", writeFormat="ascii", endTime="6e-4",
             writeInterval="1e-4")
    return case


_VEC = re.compile(r"\(([^()]+)\)")


def read_vectors(path: Path) -> np.ndarray:
    """The vectors of an ASCII lagrangian vector field (or the positions file)."""
    text = path.read_text()
    body = text[text.index("//", text.index("FoamFile")) :]
    body = body[body.index("\n") :]
    rows = [list(map(float, m.group(1).split())) for m in _VEC.finditer(body)]
    rows = [r for r in rows if len(r) == 3]
    return np.array(rows, dtype=float).reshape(-1, 3)


def read_scalars_list(path: Path) -> np.ndarray:
    text = path.read_text()
    m = re.search(r"\n(\d+)\s*\n\(\s*\n(.*?)\n\)", text, re.S)
    if not m:
        m2 = re.search(r"\n(\d+)\{([^}]*)\}", text)
        return np.full(int(m2.group(1)), float(m2.group(2))) if m2 else np.zeros(0)
    return np.array(m.group(2).split(), dtype=float)


def check_invariants(case: Path, expect_impacts: bool = True) -> dict[str, int]:
    """Assert the physical invariants of a finished run; return its counters."""
    log = case / "log.dustyParcelFoam"
    text = log.read_text()
    assert "nan" not in text.lower().replace("nanoseconds", ""), "NaN in the log"
    c = P.read_counters(log)
    assert c["injected"] > 0
    assert c["lost"] == 0, c
    assert c["in_flight"] + c["escaped"] + c["deposited"] == c["injected"], c
    if expect_impacts:
        assert c["impacts"] > 0, c

    # every written time: parcels finite, outside the body, not faster than the gas
    times = [t for t in P.time_dirs(case) if float(t) > 0]
    assert times
    for t in times:
        cloud = case / t / "lagrangian" / "cloud"
        if not (cloud / "positions").is_file():
            continue
        x = read_vectors(cloud / "positions")
        U = read_vectors(cloud / "U")
        omega = read_vectors(cloud / "omega")
        assert len(x) == len(U) == len(omega)
        for name, a in (("positions", x), ("U", U), ("omega", omega)):
            assert np.all(np.isfinite(a)), (t, name)
        r = np.hypot(x[:, 0], x[:, 1])
        assert np.all(r >= RADIUS * (1 - WALL_SAGITTA)), (t, r.min())
        assert np.all(np.linalg.norm(U, axis=1) <= GAS_MAX_SPEED * 1.05), (t, np.abs(U).max())

    # the wall: energy lost in every bin, never gained
    bins = P.read_wall_statistics(case)
    hit = bins.parcels > 0
    assert np.all(np.isfinite(bins.mean_dE_over_E[hit]))
    assert np.all(bins.mean_dE_over_E[hit] >= -1e-12)
    assert np.all(bins.energy_lost_J[hit] >= -1e-18)
    assert bins.parcels.sum() <= c["impacts"] + 0.5
    return c


@pytest.mark.parametrize(
    "d,shapes",
    [("1e-7", "{ sphere 1; ellipsoid 1; prism 1; cutPrism 1; }"),
     ("1e-4", "{ sphere 1; ellipsoid 1; prism 1; cutPrism 1; }")],
    ids=["0.1um", "100um"],
)
def test_extreme_sizes(cylinder: Path, d: str, shapes: str) -> None:
    foam_set(cylinder, "constant/cloudParameters",
             sizeDistribution=f"{{ type fixed; d {d}; }}", shapeFractions=shapes,
             ratioDistribution="truncatedNormal")
    run(["./Allrun", "-no-pictures"], cwd=cylinder)
    c = check_invariants(cylinder, expect_impacts=float(d) > 1e-6)
    if float(d) < 1e-6:
        # 0.1 um follows the gas: almost none reach the wall (Stokes ~ 0.01)
        assert c["impacts"] < 0.05 * c["injected"], c


def test_large_steps_courant_5(cylinder: Path) -> None:
    """0.1 and 1 um at deltaT = 16 us (~60 tau_p of 0.1 um; the inflow allows
    at most 16.7 us, a quarter of the mesh per step) and maxCo 5. A parcel of
    this run (0:347, near the stagnation point) once went back and forth
    across the face of two wall cells whose gas turned its track each way,
    without advancing, until maxSubSteps: it was lost. It slides along the
    face now: nothing is lost (the run gave 112 impacts before and after)."""
    foam_set(cylinder, "constant/cloudParameters",
             sizeDistribution="{ type lognormal; mostProbable 5e-7; sigma 1.728; }")
    set_property(cylinder, "maxCo", "5")
    foam_set(cylinder, "system/controlDict", deltaT="1.6e-5", writeInterval="1e-4")
    # tau_p = rho_p d^2/(18 mu) of 0.1 um in the free stream
    tau = 2650 * 1e-14 / (18 * 5.755e-6)
    assert 1.6e-5 / tau > 60
    run(["./Allrun", "-no-pictures"], cwd=cylinder)
    check_invariants(cylinder, expect_impacts=False)


@pytest.mark.parametrize(
    "origin,length,width",
    [("(-0.0125 -0.002 0)", "0.0025", "0.004"),  # touches the stagnation point
     ("(-0.003 0.01 0)", "0.0029", "0.0004")],  # on the flank, in the boundary layer
    ids=["stagnation", "flank-boundary-layer"],
)
def test_injection_at_the_wall(cylinder: Path, origin: str, length: str, width: str) -> None:
    set_property(cylinder, "injectionModel", "cloudBlock")
    coeffs = (
        f"{{ SOI 0; origin {origin}; length {length}; width {width}; volumeFraction 1e-4;"
        " nParcels 400; density 2650; velocity gas; omega (0 0 0); seed 3;"
        " sizeDistribution { type fixed; d 5e-6; }"
        " shapes { fractions { sphere 1; prism 1; } ratioDistribution fixed;"
        " bByA 0.8; cByB 1; } }"
    )
    set_property(cylinder, "cloudBlockCoeffs", coeffs)
    run(["./Allrun", "-no-pictures"], cwd=cylinder)
    c = check_invariants(cylinder, expect_impacts=False)
    assert c["injected"] == 400


def test_spin_1e6(cylinder: Path) -> None:
    foam_set(cylinder, "constant/cloudParameters",
             shapeFractions="{ prism 1; ellipsoid 1; }")
    set_property(cylinder, "omega", "(3e5 -4e5 8.66e5)", indent="    ")
    run(["./Allrun", "-no-pictures"], cwd=cylinder)
    c = check_invariants(cylinder)
    assert c["impacts"] > 100
    omega = read_vectors(cylinder / "0.0001" / "lagrangian" / "cloud" / "omega")
    assert np.linalg.norm(omega, axis=1).max() > 1e5  # the spin was really there


def _dsmc_registered() -> bool:
    src = (Path(__file__).parents[1] / "src/dustyCloud/parcels/derived/dustyParcel"
           / "makeDustyParcelSubmodels.C").read_text()
    return "makeDustyCollisionModelType(DSMCCollision" in src


@pytest.mark.skipif(not _dsmc_registered(), reason="collision model dsmc not registered")
def test_dense_cloud_with_collisions(cylinder: Path) -> None:
    foam_set(cylinder, "constant/cloudParameters", volumeFraction="1e-2",
             collisionModel="dsmc", nParcels="1500",
             shapeFractions="{ sphere 1; prism 1; }")
    run(["./Allrun", "-no-pictures"], cwd=cylinder)
    c = check_invariants(cylinder)
    assert c["impacts"] > 100
    assert "collisions dsmc" in (cylinder / "log.dustyParcelFoam").read_text()
    assert math.isfinite(float(c["injected"]))
