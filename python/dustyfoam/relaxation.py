"""The particle-relaxation verification case: parameters, history, reference.

``tutorials/validation/particleRelaxation`` moves parcels in a uniform gas.
This module writes the case's ``postProcessing/parameters.json`` (what the
run used, from ``constant/caseParameters``), reads
``postProcessing/parcelHistory.csv``, and integrates the same single-particle
equations independently (scipy, tight tolerances) with the correlations of
:mod:`dustyfoam.correlations`:

    m dU/dt     = f_D + f_M                        (eq. 6)
    I domega/dt = l_p                              (eq. 6, I = 2/5 m r^2)

so the C++ solver's output can be checked against it.

The verdict (``verdict <case>``, the last step of the case's Allrun) compares
every parcel's velocity, spin and displacement with the reference and
writes ``postProcessing/verdict.json`` and ``verdict.png``; its last line is
``PASS`` or ``FAIL`` with the largest error and the tolerance (the entry
``tolerance`` of ``constant/caseParameters``), and it exits non-zero on FAIL.

Errors are relative: velocity ``max_t |U - U_ref| / |U_gas - U_0|``, spin
``max_t |omega - omega_ref| / |omega_0|``, displacement
``|dx - dx_ref| / |dx_ref|`` in the mesh's plane (x, y: the 2D mesh
constrains the tracking, never the velocity) between the first and the last
sample; a zero scale counts as 1 m/s, 1 rad/s, 1 m.

Usage: ``python -m dustyfoam relaxation {parameters,verdict} <case>``
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from foamlib import FoamFile
from numpy.typing import NDArray
from scipy.integrate import solve_ivp

from dustyfoam import correlations as corr
from dustyfoam.foamrun import add_verification_arguments, run_verification, verdict_line

R_UNIVERSAL = 8314.46261815324  # J/(kmol K)


@dataclass
class RelaxationParameters:
    """The values a particle-relaxation run used (SI units)."""

    U_m_s: list[float]
    p_Pa: float
    T_K: float
    gamma: float
    R: float
    As: float
    Ts: float
    d_m: float
    rho_p: float
    U0_m_s: list[float]
    omega0_rad_s: list[float]
    shape_fractions: dict[str, float] = field(default_factory=lambda: {"sphere": 1.0})
    drag: str = "henderson"
    lift: str = "magnus"
    torque: str = "dennis"
    deltaT_s: float = 0.0
    endTime_s: float = 0.0
    maxCo: float = 0.3
    tolerance: float = 1e-4
    extra: dict[str, float] = field(default_factory=dict)

    @property
    def rho(self) -> float:
        return self.p_Pa / (self.R * self.T_K)

    @property
    def mu(self) -> float:
        return self.As * math.sqrt(self.T_K) / (1.0 + self.Ts / self.T_K)

    @property
    def sound_speed(self) -> float:
        return math.sqrt(self.gamma * self.R * self.T_K)


def read_parameters(case: Path) -> RelaxationParameters:
    """Read constant/caseParameters of a relaxation case."""
    e = FoamFile(case / "constant" / "caseParameters")
    return RelaxationParameters(
        U_m_s=list(map(float, e["U"])),
        p_Pa=float(e["p"]),
        T_K=float(e["T"]),
        gamma=float(e["gamma"]),
        R=float(e["R"]),
        As=float(e["As"]),
        Ts=float(e["Ts"]),
        d_m=float(e["d"]),
        rho_p=float(e["rho_p"]),
        U0_m_s=list(map(float, e["U0"])),
        omega0_rad_s=list(map(float, e["omega0"])),
        shape_fractions={str(k): float(v) for k, v in dict(e["shapeFractions"]).items()},
        drag=str(e["drag"]),
        lift=str(e["lift"]),
        torque=str(e["torque"]),
        deltaT_s=float(e["deltaT"]),
        endTime_s=float(e["endTime"]),
        maxCo=float(e["maxCo"]),
        tolerance=float(e.get("tolerance", 1e-4)),
    )


def write_parameters(case: Path) -> Path:
    """Write postProcessing/parameters.json of a relaxation case."""
    params = read_parameters(case)
    out = case / "postProcessing" / "parameters.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    data = asdict(params)
    data.pop("extra")
    out.write_text(json.dumps(data, indent=2) + "\n")
    return out


def read_history(case: Path) -> dict[int, NDArray[np.float64]]:
    """parcelHistory.csv as {parcel id: array of rows t,x,y,z,U,omega}."""
    rows: dict[int, list[list[float]]] = {}
    with open(case / "postProcessing" / "parcelHistory.csv", newline="") as f:
        for r in csv.DictReader(f):
            rows.setdefault(int(r["id"]), []).append(
                [float(r[k]) for k in ("t", "x", "y", "z", "Ux", "Uy", "Uz",
                                       "omegax", "omegay", "omegaz")]
            )
    return {k: np.array(v) for k, v in rows.items()}


def drag_cd(params: RelaxationParameters, re: float, mach: float) -> float:
    """C_D of the run's drag model (independent Python correlations)."""
    if params.drag == "henderson":
        return corr.henderson_cd(re, mach, params.gamma)
    if params.drag == "stokes":
        return corr.stokes_cd(re)
    if params.drag == "schillerNaumann":
        return corr.schiller_naumann_cd(re)
    if params.drag == "none":
        return 0.0
    raise ValueError(f"unknown drag model {params.drag}")


def rhs(params: RelaxationParameters, y: NDArray[np.float64]) -> NDArray[np.float64]:
    """d/dt of (x, U, omega) of one sphere in the uniform gas (eq. 6)."""
    U = y[3:6]
    omega = y[6:9]
    r = 0.5 * params.d_m
    m = params.rho_p * 4.0 / 3.0 * math.pi * r**3
    inertia = 0.4 * m * r**2
    rho, mu, c = params.rho, params.mu, params.sound_speed
    ur = np.asarray(params.U_m_s) - U
    mag_ur = float(np.linalg.norm(ur))
    dU = np.zeros(3)
    if mag_ur > 0.0 and params.drag != "none":
        re = rho * mag_ur * params.d_m / mu
        cd = drag_cd(params, re, mag_ur / c)
        dU += 0.5 * cd * math.pi * r**2 * rho * mag_ur * ur / m
    omega_rel = -omega  # the uniform gas does not rotate
    if params.lift == "magnus":
        dU += corr.magnus_force(rho, mu, r, ur, omega_rel) / m
    domega = np.zeros(3)
    if params.torque == "dennis":
        domega = corr.torque(rho, mu, r, omega_rel) / inertia
    return np.concatenate([U, dU, domega])


def reference(
    params: RelaxationParameters, t: NDArray[np.float64], x0: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Reference (x, U, omega) at times t from x0, U0, omega0 at t = 0."""
    y0 = np.concatenate([x0, params.U0_m_s, params.omega0_rad_s])
    sol = solve_ivp(
        lambda _t, y: rhs(params, y), (0.0, float(t[-1])), y0,
        method="LSODA", t_eval=t, rtol=1e-10, atol=1e-12,
    )
    if not sol.success:
        raise RuntimeError(sol.message)
    return sol.y.T


@dataclass
class RelaxationVerdict:
    """Largest relative errors of the run against the reference, and the verdict."""

    velocity_error: float
    spin_error: float
    displacement_error: float
    tolerance: float
    parcels: int
    samples: int

    @property
    def error(self) -> float:
        return max(self.velocity_error, self.spin_error, self.displacement_error)

    @property
    def passed(self) -> bool:
        return bool(self.error <= self.tolerance)


def _scale(value: float) -> float:
    return value if value > 0.0 else 1.0


def parcel_errors(
    params: RelaxationParameters, h: NDArray[np.float64]
) -> tuple[tuple[float, float, float], NDArray[np.float64]]:
    """(velocity, spin, displacement) relative errors of one parcel's history, and its reference."""
    t = np.concatenate([[0.0], h[:, 0]])
    ref = reference(params, t, np.zeros(3))[1:]
    u_scale = _scale(float(np.linalg.norm(np.subtract(params.U_m_s, params.U0_m_s))))
    w_scale = _scale(float(np.linalg.norm(params.omega0_rad_s)))
    e_u = float(np.max(np.linalg.norm(h[:, 4:7] - ref[:, 3:6], axis=1))) / u_scale
    e_w = float(np.max(np.linalg.norm(h[:, 7:10] - ref[:, 6:9], axis=1))) / w_scale
    # in the plane of the 2D mesh (x, y): the tracking is constrained to it
    dx = h[-1, 1:3] - h[0, 1:3]
    dx_ref = ref[-1, 0:2] - ref[0, 0:2]
    e_x = float(np.linalg.norm(dx - dx_ref)) / _scale(float(np.linalg.norm(dx_ref)))
    return (e_u, e_w, e_x), ref


def plot_verdict(
    params: RelaxationParameters, h: NDArray[np.float64], ref: NDArray[np.float64], out: Path
) -> Path:
    """Velocity and spin of one parcel against the reference, and the velocity error."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t_ms = h[:, 0] * 1e3
    fig, (ax_u, ax_e) = plt.subplots(1, 2, figsize=(10, 3.8))
    for k, name in enumerate(("x", "y", "z")):
        if np.any(h[:, 4 + k]) or np.any(ref[:, 3 + k]):
            ax_u.plot(t_ms, h[:, 4 + k], lw=2, label=f"$U_{name}$ dustyParcelFoam")
            ax_u.plot(t_ms, ref[:, 3 + k], "k--", lw=1, label=f"$U_{name}$ reference")
    ax_u.set_xlabel("t [ms]")
    ax_u.set_ylabel("parcel velocity [m/s]")
    spin = np.linalg.norm(ref[:, 6:9], axis=1)
    if np.any(spin):
        ax_w = ax_u.twinx()
        ax_w.plot(t_ms, np.linalg.norm(h[:, 7:10], axis=1), color="tab:red", lw=2, label=r"$|\omega|$")
        ax_w.plot(t_ms, spin, "r:", lw=1, label=r"$|\omega|$ reference")
        ax_w.set_ylabel(r"$|\omega|$ [rad/s]")
        ax_w.legend(loc="center right", fontsize=8)
    ax_u.legend(loc="lower right", fontsize=8)
    ax_u.grid(alpha=0.3)
    u_scale = _scale(float(np.linalg.norm(np.subtract(params.U_m_s, params.U0_m_s))))
    ax_e.semilogy(t_ms, np.maximum(np.linalg.norm(h[:, 4:7] - ref[:, 3:6], axis=1) / u_scale, 1e-16))
    ax_e.axhline(params.tolerance, color="r", ls="--", label=f"tolerance {params.tolerance:g}")
    ax_e.set_xlabel("t [ms]")
    ax_e.set_ylabel(r"$|U - U_{ref}|\,/\,|U_{gas} - U_0|$")
    ax_e.legend(fontsize=8)
    ax_e.grid(alpha=0.3)
    fig.suptitle(f"particle relaxation: d = {params.d_m * 1e6:g} μm, drag {params.drag},"
                 f" lift {params.lift}, torque {params.torque}, dt = {params.deltaT_s:g} s")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def verdict(case: Path) -> RelaxationVerdict:
    """Compare every parcel of a finished run with the reference; write verdict.json/png."""
    case = Path(case)
    params = read_parameters(case)
    histories = read_history(case)
    if not histories:
        raise RuntimeError(f"{case}: postProcessing/parcelHistory.csv has no rows")
    errors = []
    for h in histories.values():
        e, ref = parcel_errors(params, h)
        errors.append(e)
    worst = np.max(np.array(errors), axis=0)
    first = next(iter(histories.values()))
    result = RelaxationVerdict(
        float(worst[0]), float(worst[1]), float(worst[2]), params.tolerance,
        len(histories), len(first),
    )
    plot_verdict(params, first, parcel_errors(params, first)[1], case / "postProcessing" / "verdict.png")
    data = asdict(result) | {"error": result.error, "passed": result.passed}
    (case / "postProcessing" / "verdict.json").write_text(json.dumps(data, indent=2) + "\n")
    return result


def print_verdict(v: RelaxationVerdict) -> None:
    """The verdict's lines; the last one is PASS or FAIL."""
    print(f"particle relaxation: {v.parcels} parcel(s), {v.samples} samples each, against the"
          " reference ODE of eq. (6) (scipy LSODA, rtol 1e-10)")
    print(f"  velocity     max |U - U_ref| / |U_gas - U_0|     = {v.velocity_error:.3e}")
    print(f"  spin         max |omega - omega_ref| / |omega_0| = {v.spin_error:.3e}")
    print(f"  displacement |dx - dx_ref| / |dx_ref| in (x, y)   = {v.displacement_error:.3e}")
    print("  plot postProcessing/verdict.png, numbers postProcessing/verdict.json")
    print(verdict_line("particleRelaxation", v.error, v.tolerance))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The command line of ``python -m dustyfoam relaxation``."""
    add_verification_arguments(parser, "particleRelaxation", "the reference ODE")


def check(case: Path) -> bool:
    """The verdict of a finished run, printed; True on PASS."""
    v = verdict(case)
    print_verdict(v)
    return v.passed


def run(args: argparse.Namespace) -> int:
    """Carry out ``relaxation parameters|verdict``; 1 on FAIL."""
    return run_verification(args, write_parameters, check)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam relaxation",
                                     description=__doc__.splitlines()[0])
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
