"""Kinetic-theory references for the collisional particle gas (paper §5).

Hand-derived results for a dilute gas of identical rough inelastic hard
spheres, used to verify the binary collision kernel
(``src/rigidParticle/roughSphereCollision``) and, later, the DSMC of the cloud:

- the collision frequency per particle of a Maxwellian gas;
- the mean translational and rotational energy changes per collision;
- the homogeneous-cooling ODEs for T_tr(t), T_rot(t) (Huthmann & Zippelius
  1997; Luding, Huthmann, McNamara & Zippelius 1998), solved with scipy;
- an independent reference of the collision rule itself (eqs. 13-15 solved
  as a linear system, not through the closed-form impulse of the C++ code).

Definitions (all energies in joules, "temperatures" per particle):

- ``T_tr = m <|v - w|^2>/3`` and ``T_rot = I <|Omega|^2>/3``: translational
  and rotational granular temperatures in energy units (``k T`` of a
  molecular gas; divide by Boltzmann's constant for kelvin).  The
  translational kinetic energy of the chaotic motion is ``3/2 T_tr`` per
  particle, the rotational ``3/2 T_rot``.
- ``d``: particle diameter, ``m``: mass, ``I = q m (d/2)^2`` (``q = 2/5``
  for homogeneous spheres), ``n``: number density.
- Restitution coefficients as in the paper's eq. (15): ``a_pn`` (normal) and
  ``a_pt`` (tangential, U_t+ = a_pt U_t-).  The literature's coefficients
  are ``e_n = a_pn`` and ``beta = -a_pt``; ``eta = q (1 + beta)/(2 (1 + q))``.

Derivation (molecular chaos, Maxwellian translational and rotational
velocities, uncorrelated): per collision the contact normal has density
``~ |g.n|``, so that ``<g_n^2>_coll = <g_t^2>_coll = 4 T_tr/m``; with the
impulse of eq. (15) this gives

    <dE_tr>_coll  = -4 A T_tr + 4 B T_rot
    <dE_rot>_coll =  4 B T_tr - 4 C T_rot

    A = (1 - e_n^2)/4 + eta (1 - eta),  B = eta^2/q,  C = eta/q (1 - eta/q)

and with the collision frequency per particle
``omega_c = 4 n d^2 sqrt(pi T_tr/m)`` (each collision involves two
particles, 3/2 T per particle):

    dT_tr/dt  = (4/3) omega_c (-A T_tr + B T_rot)
    dT_rot/dt = (4/3) omega_c ( B T_tr - C T_rot)

i.e. Luding et al.'s form dT_tr/dt = G (-A T_tr^3/2 + B T_tr^1/2 T_rot),
dT_rot/dt = G (B T_tr^3/2 - C T_tr^1/2 T_rot) with
``G = (16/3) n d^2 sqrt(pi/m)`` in 3D.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp

Q_SPHERE: Final = 0.4
"""Reduced moment of inertia I/(m r^2) of a homogeneous sphere."""


# --------------------------------------------------------------------------- #
# Dilute Maxwellian gas
# --------------------------------------------------------------------------- #


def mean_relative_speed(kT: float, m: float) -> float:
    """Mean relative speed <|v_j - v_i|> of two Maxwellian particles, sqrt(16 kT/(pi m))."""
    return math.sqrt(16.0 * kT / (math.pi * m))


def collision_frequency(n: float, d: float, kT: float, m: float) -> float:
    """Collision frequency per particle of a dilute hard-sphere gas [1/s].

    ``4 n d^2 sqrt(pi kT/m)`` with ``kT = T_tr = m <|v - w|^2>/3`` the
    translational temperature in joules per particle (k T of a gas),
    ``n`` the number density [1/m^3], ``d`` the diameter [m], ``m`` the mass
    [kg].  Equal to ``n pi d^2 <g>``.
    """
    return 4.0 * n * d * d * math.sqrt(math.pi * kT / m)


def collision_frequency_per_mass(n: float, d: float, theta: float) -> float:
    """The same with the temperature per unit mass ``theta = kT/m = <|v - w|^2>/3`` [m^2/s^2].

    ``4 n d^2 sqrt(pi theta)``: the form for a code that stores the
    granular temperature per unit mass rather than in joules per particle.
    """
    return 4.0 * n * d * d * math.sqrt(math.pi * theta)


# --------------------------------------------------------------------------- #
# Rough inelastic spheres
# --------------------------------------------------------------------------- #


@dataclass(frozen=True)
class RoughSpheres:
    """Restitution of the paper's eq. (15) and the literature's coefficients."""

    a_pn: float
    a_pt: float
    q: float = Q_SPHERE

    def __post_init__(self) -> None:
        if not 0.0 <= self.a_pn <= 1.0:
            raise ValueError(f"a_pn = {self.a_pn} outside [0, 1]")
        if not -1.0 <= self.a_pt <= 1.0:
            raise ValueError(f"a_pt = {self.a_pt} outside [-1, 1]")
        if not self.q > 0.0:
            raise ValueError(f"q = {self.q} must be positive")

    @property
    def e_n(self) -> float:
        """Normal restitution of the literature (= a_pn)."""
        return self.a_pn

    @property
    def beta(self) -> float:
        """Tangential restitution of the literature (= -a_pt)."""
        return -self.a_pt

    @property
    def eta(self) -> float:
        """q (1 + beta)/(2 (1 + q))."""
        return self.q * (1.0 + self.beta) / (2.0 * (1.0 + self.q))

    @property
    def A(self) -> float:
        return (1.0 - self.e_n**2) / 4.0 + self.eta * (1.0 - self.eta)

    @property
    def B(self) -> float:
        return self.eta**2 / self.q

    @property
    def C(self) -> float:
        return self.eta / self.q * (1.0 - self.eta / self.q)

    def energy_change_per_collision(self, T_tr: float, T_rot: float) -> tuple[float, float]:
        """Mean (dE_tr, dE_rot) of the colliding pair per collision [J]."""
        return (
            4.0 * (-self.A * T_tr + self.B * T_rot),
            4.0 * (self.B * T_tr - self.C * T_rot),
        )

    def asymptotic_ratio(self) -> float:
        """T_rot/T_tr of the homogeneous cooling state (root of B + (A-C) R - B R^2)."""
        if self.B == 0.0:
            return 0.0
        a_c = self.A - self.C
        return (a_c + math.sqrt(a_c**2 + 4.0 * self.B**2)) / (2.0 * self.B)


@dataclass(frozen=True)
class CoolingCase:
    """A homogeneous cooling problem: particles, gas density and coefficients."""

    spheres: RoughSpheres
    n: float  # number density [1/m^3]
    d: float  # diameter [m]
    m: float  # mass [kg]

    @property
    def G(self) -> float:
        """(16/3) n d^2 sqrt(pi/m)."""
        return 16.0 / 3.0 * self.n * self.d**2 * math.sqrt(math.pi / self.m)

    def rates(self, T_tr: float, T_rot: float) -> tuple[float, float]:
        """(dT_tr/dt, dT_rot/dt) [J/s]."""
        s = self.spheres
        sq = math.sqrt(max(T_tr, 0.0))
        return (
            self.G * sq * (-s.A * T_tr + s.B * T_rot),
            self.G * sq * (s.B * T_tr - s.C * T_rot),
        )

    def solve(
        self,
        t: ArrayLike,
        T_tr0: float,
        T_rot0: float,
        rtol: float = 1e-10,
        atol: float = 0.0,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """T_tr(t), T_rot(t) from the initial temperatures (scipy's LSODA)."""
        times = np.asarray(t, dtype=float)

        def rhs(_t: float, y: NDArray[np.float64]) -> list[float]:
            return list(self.rates(float(y[0]), float(y[1])))

        sol = solve_ivp(
            rhs,
            (0.0, float(times[-1])),
            [T_tr0, T_rot0],
            t_eval=times,
            method="LSODA",
            rtol=rtol,
            atol=atol if atol > 0 else 1e-14 * (T_tr0 + T_rot0),
        )
        if not sol.success:
            raise RuntimeError(f"homogeneous cooling ODE failed: {sol.message}")
        return sol.y[0], sol.y[1]

    def haff(self, t: ArrayLike, T0: float) -> NDArray[np.float64]:
        """Haff's law for smooth spheres (a_pt = 1): T0/(1 + t/t0)^2."""
        t0 = 2.0 / (self.G * self.spheres.A * math.sqrt(T0))
        return T0 / (1.0 + np.asarray(t, dtype=float) / t0) ** 2


# --------------------------------------------------------------------------- #
# Reference collision rule: eqs. (13)-(15) as a linear system
# --------------------------------------------------------------------------- #


def _cross_matrix(a: NDArray[np.float64]) -> NDArray[np.float64]:
    """Matrix [a]x with [a]x b = a x b."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def rough_sphere_collision(
    mi: float, ri: float, Ii: float, vi: ArrayLike, wi: ArrayLike,
    mj: float, rj: float, Ij: float, vj: ArrayLike, wj: ArrayLike,
    n: ArrayLike, a_pn: float, a_pt: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Post-collision (v_i, Omega_i, v_j, Omega_j) of two rough spheres.

    Solves the 12 linear equations of the paper's model generalised to
    unequal spheres: momentum conservation (eq. 13, first), the angular
    momentum balances I_k dOmega_k = m_k r_k e_k x dv_k with e_i = n,
    e_j = -n (eq. 13, second) and eq. (15) for the contact velocity
    U = v_j - v_i - (r_i Omega_i + r_j Omega_j) x n (eq. 14).  No
    approach check: the caller ensures (v_j - v_i).n < 0.
    """
    vi_, wi_, vj_, wj_ = (np.asarray(x, dtype=float) for x in (vi, wi, vj, wj))
    nn = np.asarray(n, dtype=float)
    nn = nn / np.linalg.norm(nn)
    eye = np.eye(3)
    nx = _cross_matrix(nn)

    # Unknowns x = [vi+, wi+, vj+, wj+]
    a = np.zeros((12, 12))
    b = np.zeros(12)
    # momentum
    a[0:3, 0:3] = mi * eye
    a[0:3, 6:9] = mj * eye
    b[0:3] = mi * vi_ + mj * vj_
    # angular momentum balances: I (w+ - w-) - m r e x (v+ - v-) = 0
    a[3:6, 3:6] = Ii * eye
    a[3:6, 0:3] = -mi * ri * nx
    b[3:6] = Ii * wi_ - mi * ri * nx @ vi_
    a[6:9, 9:12] = Ij * eye
    a[6:9, 6:9] = mj * rj * nx  # e_j = -n
    b[6:9] = Ij * wj_ + mj * rj * nx @ vj_
    # eq. (15): U+ = -a_pn U-_n + a_pt U-_t, U = vj - vi + (ri wi + rj wj) ... x n
    u_minus = vj_ - vi_ - np.cross(ri * wi_ + rj * wj_, nn)
    un = np.dot(u_minus, nn) * nn
    ut = u_minus - un
    # U+ = vj+ - vi+ - (ri wi+ + rj wj+) x n = vj+ - vi+ + n x (ri wi+ + rj wj+)
    a[9:12, 6:9] = eye
    a[9:12, 0:3] = -eye
    a[9:12, 3:6] = ri * nx
    a[9:12, 9:12] = rj * nx
    b[9:12] = -a_pn * un + a_pt * ut

    x = np.linalg.solve(a, b)
    return x[0:3], x[3:6], x[6:9], x[9:12]


def collision_energy_change(
    mi: float, ri: float, Ii: float, mj: float, rj: float, Ij: float,
    u_minus: ArrayLike, n: ArrayLike, a_pn: float, a_pt: float,
) -> float:
    """Analytic kinetic-energy change of one collision [J] (<= 0).

    -1/2 m* (1 - a_pn^2) |U_n|^2 - 1/2 m_t (1 - a_pt^2) |U_t|^2 with
    1/m* = 1/m_i + 1/m_j and 1/m_t = 1/m* + r_i^2/I_i + r_j^2/I_j.
    """
    u = np.asarray(u_minus, dtype=float)
    nn = np.asarray(n, dtype=float)
    un2 = float(np.dot(u, nn)) ** 2
    ut2 = float(np.dot(u, u)) - un2
    inv_m = 1.0 / mi + 1.0 / mj
    m_star = 1.0 / inv_m
    m_t = 1.0 / (inv_m + ri**2 / Ii + rj**2 / Ij)
    return -0.5 * (m_star * (1.0 - a_pn**2) * un2 + m_t * (1.0 - a_pt**2) * ut2)
