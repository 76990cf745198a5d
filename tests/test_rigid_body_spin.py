"""Rigid-body rotation of non-spherical parcels in flight (doc/derivations.md §7).

Euler's equations with the gas torque of eq. (6) in the body frame,

    J dω_b/dt + ω_b × (J ω_b) = k(|Ω − ω|) (Ω_b − ω_b),

the orientation by quaternion. Checked against independent references:

- ``Test-rigidBodySpin`` (tests/unit/Test-rigidBodySpin): the integrator's
  self-checks (conservation over 1e4 steps, stability of the principal axes),
  and its trajectories against a tight scipy integration of Euler's equations
  and of the quaternion's kinematics;
- ``dustyParcelFoam`` on the particle-relaxation case (still gas): a
  torque-free asymmetric prism conserves its kinetic energy and its
  world-frame angular momentum, and the Fig. 9 prism (b/a = c/a = 0.8) spins
  down under the Dennis torque per body axis as scipy's solution of the same
  equations with the Python correlations (``dustyfoam.correlations``).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from numpy.typing import NDArray
from scipy.integrate import solve_ivp

from dustyfoam import correlations as corr
from dustyfoam.foamrun import run
from dustyfoam.dictedit import set_values

CASE = "validation/particleRelaxation"
R_GAS = 287.0


# --------------------------------------------------------------------------- #
# Independent references
# --------------------------------------------------------------------------- #


def rotation(q: NDArray[np.float64]) -> NDArray[np.float64]:
    """Rotation matrix (body to world) of the unit quaternion (w, x, y, z)."""
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([
        [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z],
    ])


def prism_inertia_per_mass(a: float, b: float, c: float) -> NDArray[np.float64]:
    """Principal moments of the prism |x| <= a, |y| <= b, |z| <= c per unit mass."""
    return np.array([b * b + c * c, a * a + c * c, a * a + b * b]) / 3.0


def euler_rhs(j: NDArray[np.float64], torque_b: Callable[[NDArray[np.float64]], NDArray[np.float64]]):
    """d/dt of (ω_b, q): Euler's equations and q' = ½ q ⊗ (0, ω_b)."""

    def f(_t: float, y: NDArray[np.float64]) -> NDArray[np.float64]:
        w = y[:3]
        q0, qv = y[3], y[4:7]
        dw = (np.cross(j * w, w) + torque_b(w)) / j
        dq0 = -0.5 * qv @ w
        dqv = 0.5 * (q0 * w + np.cross(qv, w))
        return np.concatenate([dw, [dq0], dqv])

    return f


def integrate(j, torque_b, w0, q0, t_end, t_eval):  # type: ignore[no-untyped-def]
    sol = solve_ivp(euler_rhs(j, torque_b), (0.0, t_end), np.concatenate([w0, q0]),
                    method="DOP853", t_eval=t_eval, rtol=1e-12, atol=1e-14 * np.linalg.norm(w0))
    assert sol.success, sol.message
    return sol.y.T


# --------------------------------------------------------------------------- #
# The integrator alone (Test-rigidBodySpin)
# --------------------------------------------------------------------------- #


def _exe() -> Path:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-rigidBodySpin"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    return exe


@pytest.fixture(scope="module")
def kernel(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    out = tmp_path_factory.mktemp("rigidBodySpin") / "values.json"
    proc = subprocess.run([str(_exe()), "-output", str(out)], capture_output=True, text=True,
                          timeout=300, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "all checks passed" in proc.stdout and "FAIL" not in proc.stdout, proc.stdout
    return json.loads(out.read_text())


def test_kernel_conserves_energy_and_angular_momentum(kernel: dict[str, Any]) -> None:
    c = kernel["conservation"]
    assert c["steps"] == 10000
    assert c["energy"] < 1e-10 and c["angularMomentum"] < 1e-10, c


def test_intermediate_axis_unstable(kernel: dict[str, Any]) -> None:
    # J/m of the (1, 0.8, 0.6) prism: 0.333 < 0.453 < 0.547, eta intermediate
    small, middle, large = kernel["axisDeviation"]
    assert small < 1e-3 and large < 1e-3, kernel["axisDeviation"]
    assert middle > 0.5, kernel["axisDeviation"]


def _kernel_errors(runs: list[dict[str, Any]], torque: bool) -> list[float]:
    errors = []
    for r in runs:
        j = np.array(r["J"])
        kb = np.array(r["kB"])
        t = np.array([row["t"] for row in r["rows"]])
        ref = integrate(j, (lambda w: -kb * j * w) if torque else (lambda w: 0 * w),
                        np.array(r["omega0B"]), np.array(r["q0"]), t[-1], t)
        w = np.array([row["omegaB"] for row in r["rows"]])
        q = np.array([row["q"] for row in r["rows"]])
        ew = np.max(np.linalg.norm(w - ref[:, :3], axis=1)) / np.linalg.norm(r["omega0B"])
        # orientation: the rotation matrices (q and -q are the same rotation)
        eq = max(np.max(np.abs(rotation(a) - rotation(b))) for a, b in zip(q, ref[:, 3:]))
        errors.append(max(ew, eq))
    return errors


@pytest.mark.parametrize("case", ["torqueFree", "spinDown"])
def test_kernel_against_scipy_second_order(kernel: dict[str, Any], case: str) -> None:
    """Spin and orientation against DOP853 (rtol 1e-12): second order in the step."""
    errors = _kernel_errors(kernel[case], torque=case == "spinDown")
    orders = [math.log2(errors[i] / errors[i + 1]) for i in range(len(errors) - 1)]
    assert all(1.9 < p < 2.1 for p in orders), (errors, orders)
    # |omega| dt = 0.005 over 40 (torque-free) or 20 time units
    assert errors[-1] < 2e-4, errors


# --------------------------------------------------------------------------- #
# Through dustyParcelFoam (the particle-relaxation case, still gas)
# --------------------------------------------------------------------------- #


def _set(case: Path, dictionary: str, **entries: str) -> None:
    set_values(case, dictionary, **entries)


def _run_solver(case: Path) -> None:
    """blockMesh and dustyParcelFoam: the case's verdict is the sphere's ODE, not used here."""
    run(["./Allclean"], cwd=case)
    run(["cp", "-r", "0.orig", "0"], cwd=case)
    run(["blockMesh"], cwd=case)
    out = run(["dustyParcelFoam"], cwd=case).stdout
    assert "End" in out, out[-2000:]


def _read(path: Path) -> NDArray[np.float64]:
    from foamlib import FoamFile

    return np.asarray(FoamFile(path)[None], dtype=float)


def _states(case: Path) -> list[tuple[float, NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]]:
    """(t, half-axes, body-frame omega, quaternion) of the one parcel at each written time."""
    out = []
    for d in case.iterdir():
        cloud = d / "lagrangian" / "cloud"
        if not cloud.is_dir():
            continue
        q = np.concatenate([_read(cloud / "orientationW").ravel()[:1], _read(cloud / "orientationV")[0]])
        omega = _read(cloud / "omega")[0]
        out.append((float(d.name), _read(cloud / "halfAxes")[0], rotation(q).T @ omega, q))
    return sorted(out, key=lambda s: s[0])


@pytest.fixture
def prism_case(case_copy: Callable[[str], Path]) -> Path:
    case = case_copy(CASE)
    _set(case, "constant/caseParameters", U="(0 0 0)", shapeFractions="{ prism 1; }",
         drag="none", lift="none")
    _set(case, "system/controlDict", writePrecision="17")
    return case


def test_solver_torque_free_asymmetric_prism(prism_case: Path) -> None:
    """1e4 steps of an asymmetric prism without torque: energy and L (world) kept to 1e-10."""
    case = prism_case
    _set(case, "constant/caseParameters", torque="none", omega0="(3e3 1e4 2e3)",
         deltaT="1e-7", endTime="1.0001e-3")
    _set(case, "constant/cloudProperties", **{"cloudBlockCoeffs/shapes/cByB": "0.75"})
    _set(case, "system/controlDict", writeControl="timeStep", writeInterval="2000")
    # the state after the first step, then 1e4 steps later (the run writes its last step)
    first = case.parent / "first"
    run(["cp", "-r", str(case), str(first)], cwd=case.parent)
    _set(first, "constant/caseParameters", endTime="1e-7")
    _run_solver(first)
    _run_solver(case)
    states = _states(first)[-1:] + _states(case)
    assert len(states) >= 6 and abs(states[-1][0] - states[0][0] - 1e-3) < 1e-12
    a, b, c = states[0][1]
    assert b / a == pytest.approx(0.8) and c / b == pytest.approx(0.75)
    j = prism_inertia_per_mass(a, b, c)
    energy = [0.5 * w @ (j * w) for _, _, w, _ in states]
    momentum = [rotation(q) @ (j * w) for _, _, w, q in states]
    e_err = max(abs(e - energy[0]) for e in energy) / energy[0]
    l_err = max(np.linalg.norm(m - momentum[0]) for m in momentum) / np.linalg.norm(momentum[0])
    assert e_err < 1e-10 and l_err < 1e-10, (e_err, l_err)
    # and it does tumble: the body-frame spin turns
    w0, w1 = states[0][2], states[-1][2]
    assert math.acos(w0 @ w1 / np.linalg.norm(w0) / np.linalg.norm(w1)) > 0.3


def _gas(case: Path) -> tuple[float, float]:
    from foamlib import FoamFile

    e = FoamFile(case / "constant" / "caseParameters")
    p, t = float(e["p"]), float(e["T"])
    mu = float(e["As"]) * math.sqrt(t) / (1.0 + float(e["Ts"]) / t)
    return p / (R_GAS * t), mu


@pytest.mark.parametrize(
    ("p", "omega0", "dt", "end"),
    [
        # the free stream of the cylinder case: Re_pw < 6 (Stokes row of Table 1)
        ("853", "(2e3 1e4 5e3)", "1e-6", "2e-3"),
        # a dense gas: Re_pw from ~20 down through the rows 20-50, 6-20, < 6
        ("1e5", "(8e5 1e6 4e5)", "1e-8", "1e-3"),
    ],
)
def test_fig9_prism_spin_down_against_ode(prism_case: Path, p: str, omega0: str, dt: str, end: str) -> None:
    """The Fig. 9 prism under the Dennis torque (eqs. 6, 9, Table 1) per body axis."""
    case = prism_case
    n_writes = 10
    _set(case, "constant/caseParameters", p=p, omega0=omega0, deltaT=dt, endTime=end)
    _set(case, "system/controlDict", writeControl="timeStep",
         writeInterval=str(round(float(end) / float(dt) / n_writes)))
    _run_solver(case)
    states = _states(case)
    assert len(states) == n_writes
    a, b, c = states[0][1]
    assert b / a == pytest.approx(0.8) and c / a == pytest.approx(0.8)
    rho, mu = _gas(case)
    r_eq = (3 * 8 * a * b * c / (4 * math.pi)) ** (1 / 3)
    m = 2650.0 * 8 * a * b * c
    j = m * prism_inertia_per_mass(a, b, c)

    def dennis(w: NDArray[np.float64]) -> NDArray[np.float64]:
        return corr.torque(rho, mu, r_eq, -w)  # still gas; the torque is frame-free

    t0 = states[0][0]
    t = np.array([s[0] for s in states]) - t0
    w = np.array([s[2] for s in states])
    ref = integrate(j, dennis, w[0], states[0][3], t[-1], t)
    scale = np.linalg.norm(w[0])
    err = np.max(np.abs(w - ref[:, :3]), axis=0) / scale
    print(f"per-axis error {err}, Re_pw0 {rho * scale * r_eq**2 / mu:.3g}")
    assert np.all(err < 1e-4), err
    assert np.linalg.norm(w[-1]) < 0.6 * scale  # it does spin down
    if p == "1e5":
        re0 = rho * scale * r_eq**2 / mu
        assert re0 > 20, re0
    # the volume-equivalent sphere without the gyroscopic term (the old
    # reading) is off by far more than this tolerance
    i_eq = 0.4 * m * r_eq**2
    sphere = integrate(np.full(3, i_eq), dennis, w[0], states[0][3], t[-1], t)
    off = np.max(np.abs(sphere[:, :3] - ref[:, :3]), axis=0) / scale
    print(f"volume-equivalent sphere off by {off}")
    assert np.max(off) > 0.03
