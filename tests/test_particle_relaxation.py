"""Single parcels in a uniform gas (tutorials/validation/particleRelaxation).

The solver's parcel histories are compared with independent references:
closed-form solutions (Stokes drag, constant C_D) and a tight scipy
integration of eq. (6) with the Python correlations (Henderson drag, Magnus
lift, Dennis torque).
"""

from __future__ import annotations

import math
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from dustyfoam import relaxation as R
from dustyfoam.foamrun import run
from dustyfoam.dictedit import set_values

CASE = "validation/particleRelaxation"


def set_entries(case: Path, **entries: str) -> None:
    """Change caseParameters as the documented command does (comments and digits kept)."""
    set_values(case, "constant/caseParameters", **entries)


def run_case(case: Path, **entries: str) -> tuple[R.RelaxationParameters, np.ndarray]:
    set_entries(case, **entries)
    run(["./Allrun"], cwd=case)
    log = (case / "log.dustyParcelFoam").read_text()
    assert "End" in log, log[-2000:]
    return R.read_parameters(case), R.read_history(case)[0]


def reference_at(params: R.RelaxationParameters, h: np.ndarray) -> np.ndarray:
    """Reference states at the history's times (x relative to t = 0)."""
    t = np.concatenate([[0.0], h[:, 0]])
    return R.reference(params, t, np.zeros(3))[1:]


@pytest.fixture
def relax(case_copy: Callable[[str], Path]) -> Path:
    return case_copy(CASE)


def test_henderson_drag_against_ode(relax: Path) -> None:
    params, h = run_case(relax)
    ref = reference_at(params, h)
    u_inf = 600.0
    assert np.max(np.abs(h[:, 4] - ref[:, 3])) / u_inf < 1e-5
    # displacement between the first and the last sample
    dx = (h[-1, 1] - h[0, 1]) - (ref[-1, 0] - ref[0, 0])
    assert abs(dx) < 1e-5 * (h[-1, 1] - h[0, 1])
    # the gas velocity is approached from below, never overshot
    assert np.all(np.diff(h[:, 4]) > 0) and np.all(h[:, 4] < u_inf)


def test_stokes_drag_exponential_solution(relax: Path) -> None:
    params, h = run_case(relax, drag="stokes", lift="none", torque="none", deltaT="2e-4")
    tau = params.rho_p * params.d_m**2 / (18 * params.mu)
    exact = 600.0 * (1 - np.exp(-h[:, 0] / tau))
    # exact integration for a constant rate: round-off only, any step
    assert np.max(np.abs(h[:, 4] - exact)) < 1e-8 * 600.0


def test_constant_cd_closed_form(relax: Path) -> None:
    # Schiller-Naumann is C_D = 0.44 above Re = 1000: a 1 mm bead in air
    params, h = run_case(
        relax, drag="schillerNaumann", lift="none", torque="none",
        p="1e5", T="300", U="(100 0 0)", d="1e-3", deltaT="1e-3", endTime="0.2",
    )
    w = 100.0 - h[:, 4]
    re = params.rho * w * params.d_m / params.mu
    assert re.min() > 1000.0
    c = 3 * 0.44 * params.rho / (8 * params.rho_p * 0.5 * params.d_m)
    exact = 100.0 / (1 + c * 100.0 * h[:, 0])
    assert np.max(np.abs(w - exact)) < 2e-5 * 100.0


def test_second_order_in_time_step(relax: Path, tmp_path: Path) -> None:
    # Subsonic slip throughout: Henderson's C_D is smooth there. Across
    # M = 1 and 1.75 it is only continuous (linear bridge), and the step
    # holding the kink makes the observed order erratic (1.4-2.5).
    errors = []
    steps = [4e-4, 2e-4, 1e-4]
    for dt in steps:
        case = tmp_path / f"dt{dt}"
        run(["cp", "-r", str(relax), str(case)], cwd=tmp_path)
        # one cell along x: the step is the time step, no face crossings
        run(["python", "-m", "dustyfoam", "set", ".", "system/blockMeshDict", "blocks",
             "( hex (0 1 2 3 4 5 6 7) (1 1 1) simpleGrading (1 1 1) )"], cwd=case)
        # steps of 20-80 us: errors of ~1e-4-1e-3, above the verdict's default
        params, h = run_case(case, U="(150 0 0)", deltaT=f"{dt}", endTime="2e-3", maxCo="10",
                             tolerance="1e-2")
        ref = reference_at(params, h)
        errors.append(float(np.max(np.abs(h[:, 4] - ref[:, 3]))))
    orders = [math.log2(errors[i] / errors[i + 1]) for i in range(len(errors) - 1)]
    assert all(1.9 < p < 2.15 for p in orders), (errors, orders)


def _with_and_without_position_tracking(relax: Path, tmp_path: Path) -> tuple[np.ndarray, np.ndarray, Path]:
    """The histories of the case as it is (trackByPosition, the default) and of
    a copy with trackByPosition false (OpenFOAM's tet walk), 150 m/s, spinning;
    and the copy's folder."""
    off = tmp_path / "off"
    run(["cp", "-r", str(relax), str(off)], cwd=tmp_path)
    with open(off / "constant" / "cloudProperties", "a") as f:
        f.write("\ntrackByPosition false;\n")
    entries = dict(U="(150 0 0)", omega0="(0 0 2e5)", deltaT="2e-5", endTime="2e-3")
    _, h_on = run_case(relax, **entries)
    _, h_off = run_case(off, **entries)
    return h_on, h_off, off


def test_position_tracking_equals_barycentric_walk(relax: Path, tmp_path: Path) -> None:
    # trackByPosition (the default): inside convex cells the parcel is
    # followed by its position, the barycentric state set at boundary faces
    # and at the end of each step; false: OpenFOAM's tet walk in every
    # sub-step. The same path and the same physics, to round-off.
    # 1 cm cells along x, 2.5 cm across: many face crossings, by both
    run(["python", "-m", "dustyfoam", "set", ".", "system/blockMeshDict", "blocks",
         "( hex (0 1 2 3 4 5 6 7) (2000 4 1) simpleGrading (1 1 1) )"], cwd=relax)
    h_on, h_off, off = _with_and_without_position_tracking(relax, tmp_path)
    assert "convex cells" in (relax / "log.dustyParcelFoam").read_text()
    assert "convex cells" not in (off / "log.dustyParcelFoam").read_text()
    assert h_on.shape == h_off.shape and h_on.shape[0] > 50
    assert h_on[-1, 1] - h_on[0, 1] > 0.1  # through more than 10 cells
    scale = np.max(np.abs(h_off), axis=0) + 1e-300
    assert np.all(np.abs(h_on - h_off) <= 1e-12 * scale), np.max(np.abs(h_on - h_off) / scale, axis=0)


def test_position_tracking_into_cells_that_do_not_qualify(relax: Path, tmp_path: Path) -> None:
    # A 3D mesh: 10 x 4 x 4 regular cells (convex, planar faces), then a
    # block with a lifted corner (twisted cells: their faces are not planar,
    # so they keep the barycentric walk). The parcel crosses from the first
    # block into the second: the same history as the walk throughout.
    mesh = relax / "system" / "blockMeshDict"
    text = mesh.read_text()
    a, b = text.index("vertices"), text.index("// ****", text.index("vertices"))
    mesh.write_text(text[:a] + """vertices
(
    (0 0 0) (0.1 0 0) (0.1 0.1 0) (0 0.1 0)
    (0 0 0.1) (0.1 0 0.1) (0.1 0.1 0.1) (0 0.1 0.1)
    (20 0 0) (20 0.1 0) (20 0 0.1) (20 0.13 0.13)
);
blocks
(
    hex (0 1 2 3 4 5 6 7) (10 4 4) simpleGrading (1 1 1)
    hex (1 8 9 2 5 10 11 6) (1990 4 4) simpleGrading (1 1 1)
);
boundary
(
    ends { type patch; faces ((0 4 7 3) (8 9 11 10)); }
);
defaultPatch { name sides; type wall; }

""" + text[b:])
    cloud = relax / "constant" / "cloudProperties"
    cloud.write_text(cloud.read_text().replace("origin          (0.1 0.045 0);",
                                               "origin          (0.05 0.045 0.05);"))
    h_on, h_off, off = _with_and_without_position_tracking(relax, tmp_path)
    assert "convex cells (parcels followed by position inside): 160 of 32000" in (
        relax / "log.dustyParcelFoam").read_text()
    assert h_on[0, 1] < 0.1 < h_on[-1, 1]  # from the first block into the second
    scale = np.max(np.abs(h_off), axis=0) + 1e-300
    assert np.all(np.abs(h_on - h_off) <= 1e-12 * scale), np.max(np.abs(h_on - h_off) / scale, axis=0)


def test_bounded_at_hundred_response_times(relax: Path) -> None:
    # 1 um: tau = 26 us in the free stream; a step of 100 tau
    tau = 2650 * 1e-12 / (18 * 5.755e-6)
    params, h = run_case(
        relax, d="1e-6", deltaT=f"{100 * tau}", endTime=f"{2000 * tau}", maxCo="10",
    )
    assert np.all(np.isfinite(h))
    assert np.all(h[:, 4] <= 600.0 + 1e-9) and np.all(h[:, 4] >= 0)
    # after one step the particle moves with the gas (error e^-100)
    assert abs(h[0, 4] - 600.0) < 1e-6 * 600.0


def test_spin_down_in_still_gas(relax: Path) -> None:
    params, h = run_case(
        relax, U="(0 0 0)", omega0="(0 0 2e5)", deltaT="1e-5", endTime="2e-3",
    )
    ref = reference_at(params, h)
    assert h[-1, 9] < 0.5 * 2e5  # it does spin down
    assert np.max(np.abs(h[:, 9] - ref[:, 8])) / 2e5 < 1e-4


def test_magnus_deflection_sign_and_size(relax: Path) -> None:
    params, h = run_case(
        relax, U="(100 0 0)", omega0="(0 0 2e5)", torque="none",
        deltaT="1e-5", endTime="2e-3",
    )
    ref = reference_at(params, h)
    # (Omega - omega) x (v - U) = -(0 0 w) x (100 0 0): towards -y
    assert h[-1, 5] < 0
    assert abs(h[-1, 5] - ref[-1, 4]) < 1e-3 * abs(ref[-1, 4])


def test_out_of_plane_velocity_kept_on_2d_mesh(relax: Path) -> None:
    params, h = run_case(relax, U="(0 0 0)", U0="(0 0 100)", lift="none")
    ref = reference_at(params, h)
    assert np.allclose(h[:, 3], 0.05, atol=1e-12)  # tracked in the plane
    assert np.max(np.abs(h[:, 6] - ref[:, 5])) < 1e-5 * 100.0  # Uz relaxes by drag
    assert h[-1, 6] > 0


def test_verdict_pass_line_and_plot(relax: Path) -> None:
    out = run(["./Allrun"], cwd=relax).stdout.strip().splitlines()
    assert out[-1].startswith("PASS: particleRelaxation: max relative error"), out[-8:]
    assert "tolerance 1.000e-04" in out[-1]
    import json

    v = json.loads((relax / "postProcessing" / "verdict.json").read_text())
    assert v["passed"] and v["error"] < 1e-5 and v["velocity_error"] > 0
    assert (relax / "postProcessing" / "verdict.png").stat().st_size > 10_000


def test_verdict_fail_exits_non_zero(relax: Path) -> None:
    set_entries(relax, tolerance="1e-9")
    with pytest.raises(subprocess.CalledProcessError) as err:
        run(["./Allrun"], cwd=relax)
    assert "FAIL: particleRelaxation" in str(err.value.output)
    last = (relax / "log.python.verdict").read_text().strip().splitlines()[-1]
    assert last.startswith("FAIL:") and "> tolerance 1.000e-09" in last


def test_changed_gas_reaches_the_run(relax: Path) -> None:
    # a monatomic gas: the sound speed (Henderson's Mach) and the density
    # change; the verdict's reference uses the new values, so a PASS means
    # the solver read them (through constant/derivedParameters)
    params, h = run_case(relax, gamma="1.6667", R="208.13")
    assert params.gamma == 1.6667 and params.R == 208.13
    air = R.RelaxationParameters(**{**params.__dict__, "gamma": 1.4, "R": 287.0})
    (e_air, _, _), _ = R.parcel_errors(air, h)
    (e_new, _, _), _ = R.parcel_errors(params, h)
    assert e_new < 1e-4 < e_air / 10, (e_new, e_air)
