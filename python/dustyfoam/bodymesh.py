"""Shock-fitted gmsh mesh of any blunt 2D body given by its contour (one cell thick).

The body is a closed contour in the x-y plane, the free stream along +x:

- a list of points (``.csv``, ``.txt``, ``.dat``: x and y per line, separated by
  commas, semicolons or blanks; ``#`` starts a comment, a first line that is not
  numbers is a header); the contour is closed when its last point repeats the
  first;
- or a gmsh ``.geo`` file whose curves form one closed loop (points, lines,
  circles, splines, ...; a ``Curve Loop`` and ``Plane Surface`` may be there
  too); the curves are sampled finely.

The body must be blunt (a rounded nose) and symmetric about a line along the
free stream. A contour lying on one side of its axis with a stretch of the
contour on the axis is a *half body*: only that half is meshed and the axis
ahead of the nose is the ``symmetry`` patch.

The mesh is that of ``dustyfoam.mesh`` (whose functions it uses) on the
body's forebody: the body is moved so that the centre of curvature of its
nose is at the origin (the stagnation point at (-R_n, 0), as the cylinder's),
the wall from the stagnation point to the widest section (largest |y|) is cut
into contour cells (the cylinder's spacing on the nose, ``n_contour`` cells per
quarter of the nose circle, growing by ``contour_growth`` per cell beyond it
up to ``max_spacing`` times that spacing), and one straight ray leaves each wall
node along the wall normal. Along each ray: the boundary-layer block, the
uniform shock layer out to ``shock_margin`` times the predicted shock distance
(plus ``shock_pad`` nose radii), and the free-stream block out to the inlet at
``outer_factor`` times the shock-layer edge. The predicted shock is Billig's
correlation for the nose radius (standoff 0.386 R_n exp(4.67/M^2), vertex
radius 1.386 R_n exp(1.8/(M - 1)^0.75)) with the asymptotic angle of the
sharp-wedge shock for the wall's inclination at the widest section (the Mach
angle where the wall is parallel to the stream there, as on the cylinder, so
a circle gets the cylinder's shock exactly).

Patches: ``inlet`` (the outer boundary), ``outlet`` (the ray at the widest
section), the wall (``cylinder`` by default: the name the gas and particle
cases read), ``frontAndBack`` (z = +-span/2), and ``symmetry`` for a half body.

Usage::

    python -m dustyfoam body-mesh BODY [--case DIR] [--level coarse] [--first-cell F] [--growth G]
                                  [--contour-growth R] [--max-spacing S] [--outer-factor F]
                                  [--max-extent E] [--half] [--wall NAME] [-o FILE]

reads ``DIR/constant/caseParameters`` (the free stream; D is the nose diameter
that the gas summary and Billig's reference use) and writes MSH 2.2 (default
``DIR/body.msh``) and ``mesh.json`` beside it (the level, the resolution, the
domain with the body's dimensions, the cells, and the body's record).

Bad geometry is refused by name (``BodyError``): ``too few points``, ``open
contour``, ``self-intersection``, ``sharp nose``, ``not symmetric``, ``body
larger than the domain``, ``rays cross``.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import gmsh
import numpy as np
from scipy.optimize import brentq

from dustyfoam.freestream import CaseParameterError, FreeStream, read_free_stream
from dustyfoam.mesh import (
    LEVELS,
    Domain,
    MeshError,
    MeshLevel,
    RayLayout,
    _growth_for,
    level,
    read_span,
)
from dustyfoam.oblique import ObliqueShockError, max_deflection_angle, shock_angle

MIN_POINTS = 8
"""Fewest distinct contour points accepted."""


class BodyError(MeshError):
    """Bad body geometry; the message starts with the name of the defect."""


@dataclass(frozen=True)
class BodyOptions:
    """Contour-wise resolution and domain size of a body mesh (beyond the level's)."""

    contour_growth: float = 1.05
    """growth of the contour cells beyond the first quarter of the nose circle"""
    max_spacing: float = 8.0
    """largest contour cell, in nose spacings (quarter nose arc / n_contour)"""
    outer_factor: float = 1.6
    """inlet distance along each ray over the shock-layer edge's"""
    max_extent: float = 50.0
    """largest body length or height accepted, in caseParameters D"""
    wall: str = "cylinder"
    """name of the wall patch"""


@dataclass(frozen=True)
class Body:
    """A body placed for the mesh: its forebody wall and what the mesh needs of it."""

    upper: np.ndarray
    """(m, 2) the wall from the stagnation point (-R_n, 0) to the widest section, y >= 0"""
    nose_radius: float
    half: bool
    shift: tuple[float, float]
    """added to the contour's coordinates to place it"""
    length: float
    height: float
    area: float

    @property
    def widest(self) -> np.ndarray:
        return self.upper[-1]

    @property
    def end_inclination(self) -> float:
        """Angle of the wall to the free stream at the widest section [rad].

        The angles of the last two chords, at their midpoints, extrapolated to
        the end point (exact for a circle given as points: 0 at its top).
        """
        chords = self.upper[-1:-4:-1][::-1] if len(self.upper) >= 3 else self.upper
        d = np.diff(chords, axis=0)
        angles = np.arctan2(d[:, 1], d[:, 0])
        if len(angles) < 2:
            return float(angles[-1])
        lengths = np.hypot(d[:, 0], d[:, 1])
        slope = (angles[1] - angles[0]) / (0.5 * (lengths[0] + lengths[1]))
        return float(angles[1] + slope * 0.5 * lengths[1])


# --------------------------------------------------------------------------- #
# Reading contours
# --------------------------------------------------------------------------- #


def read_contour(path: Path) -> np.ndarray:
    """The contour points of a points file or a ``.geo`` file, as given (closing point included)."""
    if not path.is_file():
        raise BodyError(f"no body file {path}")
    if path.suffix == ".geo":
        return read_geo(path)
    return read_points(path)


def read_points(path: Path) -> np.ndarray:
    """x, y per line (commas, semicolons or blanks; ``#`` comments; an optional header line)."""
    rows: list[tuple[float, float]] = []
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        words = [w for w in re.split(r"[,;\s]+", line.split("#", 1)[0].strip()) if w]
        if not words:
            continue
        try:
            values = [float(w) for w in words]
        except ValueError:
            if rows:
                raise BodyError(f"{path}:{number}: not numbers: {line.strip()!r}") from None
            continue  # a header
        if len(values) < 2 or not all(map(math.isfinite, values[:2])):
            raise BodyError(f"{path}:{number}: needs x and y, got {line.strip()!r}")
        rows.append((values[0], values[1]))
    return np.array(rows, dtype=float).reshape(-1, 2)


def read_geo(path: Path, samples: int = 400) -> np.ndarray:
    """The curves of a gmsh ``.geo`` file chained into one loop, each sampled at ``samples`` points."""
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        try:
            gmsh.open(str(path))
        except Exception as err:  # gmsh raises a bare Exception with its parser's message
            raise BodyError(f"{path}: gmsh cannot read it: {err}") from None
        curves = [tag for _, tag in gmsh.model.getEntities(1)]
        if not curves:
            raise BodyError(f"too few points: {path} has no curves")
        pieces = {c: _sample_curve(c, samples) for c in curves}
        ends = {c: _curve_ends(c) for c in curves}
    finally:
        gmsh.finalize()
    return _chain(pieces, ends, path)


def _sample_curve(tag: int, samples: int) -> np.ndarray:
    lo, hi = gmsh.model.getParametrizationBounds(1, tag)
    u = np.linspace(lo[0], hi[0], samples)
    return np.asarray(gmsh.model.getValue(1, tag, u.tolist())).reshape(-1, 3)[:, :2]


def _curve_ends(tag: int) -> tuple[int, int]:
    points = gmsh.model.getBoundary([(1, tag)], combined=False, oriented=True)
    if len(points) != 2:  # a closed curve (a full circle, a closed spline)
        return (-tag, -tag)
    return (abs(points[0][1]), abs(points[1][1]))


def _chain(pieces: dict[int, np.ndarray], ends: dict[int, tuple[int, int]], path: Path) -> np.ndarray:
    """Join the sampled curves end to end; refuse open chains and more than one loop."""
    closed = [c for c, (a, b) in ends.items() if a == b]
    if closed:
        if len(pieces) > 1:
            raise BodyError(f"open contour: {path}: a closed curve and other curves (one body, one loop)")
        return pieces[closed[0]]
    degree: dict[int, int] = {}
    for a, b in ends.values():
        degree[a] = degree.get(a, 0) + 1
        degree[b] = degree.get(b, 0) + 1
    loose = sorted(p for p, d in degree.items() if d != 2)
    if loose:
        raise BodyError(f"open contour: {path}: the curves do not close (points {loose} end fewer or more than two curves)")
    remaining = dict(ends)
    first = next(iter(remaining))
    a, b = remaining.pop(first)
    loop, at = [pieces[first]], b
    while remaining:
        nxt = next((c for c, (p, q) in remaining.items() if at in (p, q)), None)
        if nxt is None:
            raise BodyError(f"open contour: {path}: the curves form more than one loop (one body, one loop)")
        p, q = remaining.pop(nxt)
        loop.append(pieces[nxt] if p == at else pieces[nxt][::-1])
        at = q if p == at else p
    return np.vstack([loop[0]] + [piece[1:] for piece in loop[1:]])


# --------------------------------------------------------------------------- #
# Checking the contour
# --------------------------------------------------------------------------- #


def check_contour(points: np.ndarray) -> np.ndarray:
    """The closed polygon (n, 2), counterclockwise, without its closing point; ``BodyError`` if bad."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    size = float(np.ptp(points, axis=0).max()) if len(points) else 0.0
    if len(points) < 2 or size == 0.0:
        raise BodyError(f"too few points: {len(points)} distinct point(s), the contour needs at least {MIN_POINTS}")
    gap = float(np.hypot(*(points[-1] - points[0])))
    if gap > 1e-9 * size:
        raise BodyError(
            f"open contour: the last point ({points[-1][0]:.6g}, {points[-1][1]:.6g}) is {gap:.3g} from the first "
            f"({points[0][0]:.6g}, {points[0][1]:.6g}); repeat the first point at the end"
        )
    poly = _distinct(points[:-1], 1e-9 * size)
    if len(poly) < MIN_POINTS:
        raise BodyError(f"too few points: {len(poly)} distinct points, the contour needs at least {MIN_POINTS}")
    crossing = _self_intersection(poly)
    if crossing is not None:
        raise BodyError(
            f"self-intersection: the contour crosses itself near ({crossing[0]:.6g}, {crossing[1]:.6g})"
        )
    area = _signed_area(poly)
    return poly if area > 0 else poly[::-1]


def _distinct(points: np.ndarray, tol: float) -> np.ndarray:
    keep = np.ones(len(points), dtype=bool)
    keep[1:] = np.hypot(*np.diff(points, axis=0).T) > tol
    return points[keep]


def _signed_area(poly: np.ndarray) -> float:
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _self_intersection(poly: np.ndarray) -> np.ndarray | None:
    """A point where two non-adjacent edges of the closed polygon cross (or touch), else None."""
    a, b = poly, np.roll(poly, -1, axis=0)
    n = len(poly)
    d = b - a
    for i in range(n - 2):
        j = np.arange(i + 2, n if i > 0 else n - 1)  # skip the neighbours
        if len(j) == 0:
            continue
        e = d[j]
        denom = d[i, 0] * e[:, 1] - d[i, 1] * e[:, 0]
        w = a[j] - a[i]
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / denom
            t = (w[:, 0] * d[i, 1] - w[:, 1] * d[i, 0]) / denom
        hit = (np.abs(denom) > 0) & (s >= 0) & (s <= 1) & (t >= 0) & (t <= 1)
        hit |= _collinear_overlap(a[i], b[i], a[j], b[j], denom)
        if hit.any():
            k = int(np.argmax(hit))
            return a[i] + (s[k] if np.isfinite(s[k]) else 0.0) * d[i]
    return None


def _collinear_overlap(p: np.ndarray, q: np.ndarray, a: np.ndarray, b: np.ndarray, denom: np.ndarray) -> np.ndarray:
    """Parallel edges a-b on the line p-q that overlap p-q."""
    d = q - p
    length2 = float(d @ d)
    cross = (a[:, 0] - p[0]) * d[1] - (a[:, 1] - p[1]) * d[0]
    on_line = (np.abs(denom) <= 1e-14 * length2) & (np.abs(cross) <= 1e-12 * length2)
    ta, tb = ((a - p) @ d) / length2, ((b - p) @ d) / length2
    return on_line & (np.maximum(ta, tb) >= 0) & (np.minimum(ta, tb) <= 1)


# --------------------------------------------------------------------------- #
# Placing the body
# --------------------------------------------------------------------------- #


def place_body(poly: np.ndarray, half: bool = False) -> Body:
    """Nose radius, half or full body, the forebody wall with the nose centre at the origin.

    A contour on one side of its axis (with a stretch on it) is a half body;
    ``half`` meshes a full (symmetric) body as its upper half too.
    """
    size = float(np.ptp(poly, axis=0).max())
    tol = 1e-6 * size
    half_contour = bool(poly[:, 1].min() >= -tol and _on_axis_edges(poly, tol) > 0)
    y_axis = 0.0 if half_contour else 0.5 * (poly[:, 1].max() + poly[:, 1].min())
    ring = _with_nose_vertex(poly - np.array([0.0, y_axis]), tol)
    lead = _leading_index(ring, tol)
    upper = _upper_wall(ring, lead, tol)
    radius = nose_radius(upper)
    if not half_contour:
        _check_symmetric(ring, radius)
    shift = np.array([-(upper[0, 0] + radius), -y_axis])
    upper = upper - np.array([upper[0, 0] + radius, 0.0])
    return Body(
        upper=upper,
        nose_radius=radius,
        half=half or half_contour,
        shift=(float(shift[0]), float(shift[1])),
        length=float(np.ptp(poly[:, 0])),
        height=float(np.ptp(poly[:, 1])) * (2.0 if half_contour else 1.0),
        area=abs(_signed_area(poly)) * (2.0 if half_contour else 1.0),
    )


def _on_axis_edges(poly: np.ndarray, tol: float) -> int:
    on = np.abs(poly[:, 1]) <= tol
    return int(np.count_nonzero(on & np.roll(on, -1)))


def _with_nose_vertex(ring: np.ndarray, tol: float) -> np.ndarray:
    """The polygon with a vertex where its most upstream edge crosses the axis y = 0."""
    a, b = ring, np.roll(ring, -1, axis=0)
    crossing = np.nonzero((a[:, 1] * b[:, 1] < 0) & (np.abs(a[:, 1]) > tol) & (np.abs(b[:, 1]) > tol))[0]
    if len(crossing) == 0:
        return ring
    f = a[crossing, 1] / (a[crossing, 1] - b[crossing, 1])
    x = a[crossing, 0] + f * (b[crossing, 0] - a[crossing, 0])
    k = int(np.argmin(x))
    on_axis = np.abs(ring[:, 1]) <= tol
    if on_axis.any() and ring[on_axis, 0].min() <= x[k]:
        return ring
    return np.insert(ring, crossing[k] + 1, [x[k], 0.0], axis=0)


def _leading_index(ring: np.ndarray, tol: float) -> int:
    """Index of the stagnation point (the most upstream point on the axis), made a vertex if needed."""
    on_axis = np.nonzero(np.abs(ring[:, 1]) <= tol)[0]
    if len(on_axis) and ring[on_axis, 0].min() <= ring[:, 0].min() + 1e-3 * np.ptp(ring[:, 0]):
        return int(on_axis[np.argmin(ring[on_axis, 0])])
    raise BodyError(
        "not symmetric: no contour point on the body's axis at its nose (the nose must be a contour point on "
        "the line of symmetry, along the free stream)"
    )


def _upper_wall(ring: np.ndarray, lead: int, tol: float) -> np.ndarray:
    """From the stagnation point along the side with y > 0 to the widest section (largest y)."""
    order = np.roll(np.arange(len(ring)), -lead)
    forward = ring[np.append(order, order[0])]
    path = forward if forward[1, 1] > forward[-2, 1] else forward[::-1]
    if path[1, 1] <= tol:
        raise BodyError("sharp nose: the contour leaves the stagnation point along the axis")
    below = np.nonzero(path[1:, 1] <= tol)[0]
    side = path[: below[0] + 2] if len(below) else path  # up to where it returns to the axis
    y_max = side[:, 1].max()
    first = int(np.argmax(side[:, 1] >= y_max - tol))
    last = first
    while last + 1 < len(side) and side[last + 1, 1] >= y_max - tol:
        last += 1
    return side[: last + 1].copy()


def nose_radius(upper: np.ndarray) -> float:
    """Radius of the circle fitted to the wall within about 20 degrees of the stagnation point."""
    x0 = upper[0, 0]
    radius = 0.02 * float(np.ptp(upper[:, 0]) + np.ptp(upper[:, 1]))
    for _ in range(3):
        window = upper[(upper[:, 0] - x0) <= radius * (1 - math.cos(math.radians(20)))]
        if len(window) < 3:
            window = upper[: min(len(upper), 4)]
        pts = np.vstack([window, window[1:] * np.array([1.0, -1.0])])  # mirrored: the centre on the axis
        radius, residual = _fit_circle_on_axis(pts, x0)
    if len(window) < 3 or residual > 0.02 * radius:
        raise BodyError(
            f"sharp nose: no round nose at the stagnation point ({len(window)} points within 20 deg, fit residual "
            f"{residual / radius:.1%} of the radius); the body mesh needs a blunt nose (a detached bow shock)"
        )
    return radius


def _fit_circle_on_axis(pts: np.ndarray, x0: float) -> tuple[float, float]:
    """Least-squares circle through (x0, 0) with its centre on the axis: radius and rms residual."""
    dx, y = pts[:, 0] - x0, pts[:, 1]
    # (dx - r)^2 + y^2 = r^2  <=>  dx^2 + y^2 = 2 r dx
    lhs = dx**2 + y**2
    denom = 2.0 * float(dx @ dx)
    if denom == 0.0:
        return 0.0, math.inf
    r = float(lhs @ dx) / denom
    residual = float(np.sqrt(np.mean((np.hypot(dx - r, y) - r) ** 2)))
    return r, residual


def _check_symmetric(ring: np.ndarray, radius: float) -> None:
    mirrored = ring * np.array([1.0, -1.0])
    distance = _distance_to_polygon(mirrored, ring)
    worst = int(np.argmax(distance))
    if distance[worst] > 1e-3 * radius:
        raise BodyError(
            f"not symmetric: the contour's mirror image about its axis y = const misses it by {distance[worst]:.3g} "
            f"at ({ring[worst][0]:.6g}, {ring[worst][1]:.6g}); the body mesh needs a body symmetric about the free "
            "stream (or a half body)"
        )


def _distance_to_polygon(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    a, b = poly, np.roll(poly, -1, axis=0)
    d = b - a
    out = np.empty(len(points))
    for k, p in enumerate(points):
        t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.einsum("ij,ij->i", d, d), 0.0, 1.0)
        out[k] = np.min(np.hypot(*(a + t[:, None] * d - p).T))
    return out


# --------------------------------------------------------------------------- #
# The rays and the shock
# --------------------------------------------------------------------------- #


@dataclass(frozen=True)
class ShockShape:
    """Billig's hyperbola x(y) with vertex x0, vertex radius Rc and asymptotic angle beta."""

    x0: float
    Rc: float
    beta: float

    def x(self, y: float) -> float:
        tb = math.tan(self.beta)
        return self.x0 + self.Rc / tb**2 * (math.sqrt(1.0 + (y * tb / self.Rc) ** 2) - 1.0)


def nose_free_stream(fs: FreeStream, body: Body) -> FreeStream:
    """The free stream with D the body's nose diameter (for Billig's correlation)."""
    return replace(fs, D=2.0 * body.nose_radius)


def predicted_shock(fs: FreeStream, body: Body) -> ShockShape:
    """Billig's bow shock for the nose radius, asymptotic to the shock of the wall's end inclination."""
    nose = nose_free_stream(fs, body)
    mu = math.asin(1.0 / fs.mach)
    theta = max(0.0, body.end_inclination)
    try:
        beta = shock_angle(fs.mach, theta, fs.gamma) if theta > 0 else mu
    except ObliqueShockError:
        beta = max_deflection_angle(fs.mach, fs.gamma)  # detached beyond: bound it by the largest attached
    return ShockShape(x0=-(body.nose_radius + nose.billig_standoff), Rc=nose.billig_shock_radius, beta=max(beta, mu))


def wall_nodes(body: Body, lev: MeshLevel, opts: BodyOptions) -> np.ndarray:
    """Arc-length positions of the wall nodes: the nose spacing, then growing (last node at the end)."""
    upper = body.upper
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(upper, axis=0).T))])
    total = float(arc[-1])
    ds0 = 0.5 * math.pi * body.nose_radius / lev.n_contour
    s, ds, nodes = 0.0, ds0, [0.0]
    while s < total - 0.5 * ds:
        if s >= 0.5 * math.pi * body.nose_radius - 0.5 * ds0:
            ds = min(ds * opts.contour_growth, opts.max_spacing * ds0)
        s += ds
        nodes.append(s)
    nodes_arr = np.array(nodes) * total / nodes[-1]
    return np.interp(nodes_arr, arc, np.arange(len(arc)))  # fractional vertex index of each node


def _along(upper: np.ndarray, index: np.ndarray) -> np.ndarray:
    k = np.clip(np.floor(index).astype(int), 0, len(upper) - 2)
    f = (index - k)[:, None]
    return upper[k] * (1 - f) + upper[k + 1] * f


def wall_normals(body: Body, index: np.ndarray) -> np.ndarray:
    """Outward unit normals at the wall nodes: (-1, 0) at the stagnation point, one-sided at the end."""
    upper = body.upper
    half_step = 0.5 * np.minimum(np.diff(index, prepend=index[0] - 1), np.diff(index, append=index[-1] + 1))
    before = _along(upper, np.clip(index - half_step, 0, len(upper) - 1))
    after = _along(upper, np.clip(index + half_step, 0, len(upper) - 1))
    t = after - before
    t /= np.linalg.norm(t, axis=1)[:, None]
    normal = np.column_stack([-t[:, 1], t[:, 0]])  # the body lies to the right of the upper wall's direction
    normal[0] = (-1.0, 0.0)
    return normal


@dataclass(frozen=True)
class BodyLayout(RayLayout):
    """``dustyfoam.mesh.RayLayout`` with a growth ratio of the boundary-layer block per ray."""

    growth_bl: np.ndarray = field(default_factory=lambda: np.zeros(0))
    """wall-normal growth ratio of each ray's boundary-layer block (its n_bl cells fill t_bl of the ray)"""


def body_layout(fs: FreeStream, lev: MeshLevel, dom: Domain, body: Body, opts: BodyOptions) -> BodyLayout:
    """The rays (wall nodes, inlet nodes) and where each block ends, as ``dustyfoam.mesh.RayLayout``.

    The boundary-layer block is the cylinder's on the nose (first cell, growth,
    n_bl cells, thickness T_0, the same on every ray of the first quarter of
    the nose circle). Beyond it the block thickens with the shock layer,
    T = T_0 edge/edge_q (edge_q: the shock-layer edge at the end of that
    quarter), its n_bl cells scaled with it (same growth, first cell
    h_1 T/T_0): a flank's boundary layer grows along it (like the square root
    of the distance) and outgrows the nose's block. A circle has no ray
    beyond the quarter and gets the cylinder's block.
    """
    shock = predicted_shock(fs, body)
    index = wall_nodes(body, lev, opts)
    wall = _along(body.upper, index)
    wall[0] = (-body.nose_radius, 0.0)
    normal = wall_normals(body, index)
    d_shock = np.array([_shock_distance(shock, w, n, body.nose_radius) for w, n in zip(wall, normal)])
    edge = dom.shock_margin * d_shock + dom.shock_pad * body.nose_radius
    length = opts.outer_factor * edge
    outer = wall + length[:, None] * normal
    _check_rays(wall, outer)
    t_shock = edge / length

    h1 = lev.first_cell * fs.D / math.sqrt(fs.reynolds)
    spacing = edge[0] / lev.n_shock
    if h1 >= spacing:
        raise MeshError(f"first cell {h1:.3g} m is not smaller than the shock-layer spacing {spacing:.3g} m")
    n_bl = max(2, math.ceil(math.log(spacing / h1) / math.log(lev.growth)))
    thickness_nose = h1 * (lev.growth**n_bl - 1) / (lev.growth - 1)
    if thickness_nose >= 0.5 * edge[0]:
        raise MeshError("boundary-layer block thicker than half the shock layer: refine n_shock or growth")
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(wall, axis=0).T))])
    thickness = wall_block_thickness(arc, edge, thickness_nose, body.nose_radius)
    growth_bl = np.full(len(wall), lev.growth)
    if np.any(thickness >= 0.5 * edge):
        raise MeshError("boundary-layer block thicker than half the shock layer on the flank")
    growth_free = _growth_for((1 - t_shock[0]) * length[0], spacing, lev.n_free)
    phi = np.arctan2(normal[:, 1], -normal[:, 0])
    return BodyLayout(phi, wall, outer, thickness / length, t_shock, n_bl, growth_free, growth_bl)


def wall_block_thickness(arc: np.ndarray, edge: np.ndarray, thickness_nose: float, radius: float) -> np.ndarray:
    """Boundary-layer block thickness per ray: T_0 on the nose's first quarter, T_0 edge/edge_q beyond."""
    quarter = 0.5 * math.pi * radius
    beyond = arc > quarter * (1.0 + 1e-9)
    if not beyond.any():
        return np.full(len(arc), thickness_nose)
    edge_q = float(np.interp(quarter, arc, edge))
    return np.where(beyond, thickness_nose * np.maximum(1.0, edge / edge_q), thickness_nose)


def _shock_distance(shock: ShockShape, wall: np.ndarray, normal: np.ndarray, radius: float) -> float:
    """Distance along the ray from ``wall`` in direction ``normal`` to the predicted shock."""

    def downstream(d: float) -> float:
        x, y = wall + d * normal
        return x - shock.x(abs(y))

    far = 4.0 * radius
    while downstream(far) > 0:
        far *= 2.0
        if far > 1e4 * radius:
            raise BodyError(
                f"rays cross: the wall normal at ({wall[0]:.4g}, {wall[1]:.4g}) never meets the predicted bow shock"
            )
    return brentq(downstream, 0.0, far, xtol=1e-12 * radius)


def _check_rays(wall: np.ndarray, outer: np.ndarray) -> None:
    """Neighbouring rays must not cross, nor the inlet fold back (concave walls)."""
    for k in range(len(wall) - 1):
        cross_at = _segments_cross(wall[k], outer[k], wall[k + 1], outer[k + 1])
        step = outer[k + 1] - outer[k]
        ray = outer[k] - wall[k]
        if cross_at or (ray[0] * step[1] - ray[1] * step[0]) >= 0:
            raise BodyError(
                f"rays cross: the wall normals near ({wall[k][0]:.4g}, {wall[k][1]:.4g}) cross before the inlet "
                "(a concave or kinked stretch of the forebody); smooth the contour there"
            )


def _segments_cross(p: np.ndarray, q: np.ndarray, a: np.ndarray, b: np.ndarray) -> bool:
    d, e = q - p, b - a
    denom = d[0] * e[1] - d[1] * e[0]
    if denom == 0.0:
        return False
    w = a - p
    s = (w[0] * e[1] - w[1] * e[0]) / denom
    t = (w[0] * d[1] - w[1] * d[0]) / denom
    return bool(0.0 < s <= 1.0 and 0.0 < t <= 1.0)


# --------------------------------------------------------------------------- #
# The mesh
# --------------------------------------------------------------------------- #


def check_size(fs: FreeStream, body: Body, opts: BodyOptions) -> None:
    """Refuse a body that the domain (sized by caseParameters D) cannot hold."""
    extent = max(body.length, body.height)
    if extent > opts.max_extent * fs.D:
        raise BodyError(
            f"body larger than the domain: the body is {extent:.4g} m long or high, more than {opts.max_extent:g} "
            f"times caseParameters D = {fs.D:g} m (are the points in other units than metres?)"
        )


def cell_total(lev: MeshLevel, layout: RayLayout, half: bool) -> int:
    return (1 if half else 2) * (len(layout.wall) - 1) * (layout.n_bl + lev.n_shock + lev.n_free)


def build(fs: FreeStream, lev: MeshLevel, dom: Domain, body: Body, opts: BodyOptions, msh: Path) -> int:
    """Generate the body mesh with gmsh, write MSH 2.2 to ``msh``; return the cell count."""
    check_size(fs, body, opts)
    layout = body_layout(fs, lev, dom, body, opts)
    z0 = -0.5 * dom.span
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("body")
        patches: dict[str, list[int]] = {"inlet": [], "outlet": [], "cylinder": [], "frontAndBack": []}
        volumes: list[int] = []
        axis = [_ray_points(layout, 0, 1.0, z0)]
        axis.append(_ray_lines(axis[0], layout, lev, 0))
        for sign in (1.0,) if body.half else (1.0, -1.0):
            _body_half(layout, lev, dom, sign, z0, axis, patches, volumes)
        gmsh.model.geo.synchronize()
        patches[opts.wall] = patches.pop("cylinder")
        if body.half:
            patches["symmetry"] = _axis_surfaces(patches, dom.span)
        for name, tags in patches.items():
            gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, tags), name)
        gmsh.model.setPhysicalName(3, gmsh.model.addPhysicalGroup(3, volumes), "fluid")
        gmsh.model.mesh.generate(3)
        gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
        gmsh.option.setNumber("Mesh.Binary", 0)
        msh.parent.mkdir(parents=True, exist_ok=True)
        gmsh.write(str(msh))
        n_cells = len(gmsh.model.mesh.getElementsByType(5)[0])
    finally:
        gmsh.finalize()
    expected = cell_total(lev, layout, body.half)
    if n_cells != expected:
        raise MeshError(f"gmsh made {n_cells} hexahedra, expected {expected}")
    return n_cells


def _ray_points(layout: BodyLayout, i: int, sign: float, z0: float) -> list[int]:
    """The four block corners on ray ``i``: wall, boundary-layer edge, shock-layer edge, inlet."""
    ts = (0.0, layout.t_bl[i], layout.t_shock[i], 1.0)
    return [gmsh.model.geo.addPoint(float(x), sign * float(y), z0)
            for x, y in (layout.wall[i] + t * (layout.outer[i] - layout.wall[i]) for t in ts)]


def _ray_lines(points: list[int], layout: BodyLayout, lev: MeshLevel, i: int) -> list[int]:
    """The ray's three block lines, wall outwards, with their cells: graded, uniform, graded."""
    geo = gmsh.model.geo
    lines = [geo.addLine(points[k], points[k + 1]) for k in range(3)]
    geo.mesh.setTransfiniteCurve(lines[0], layout.n_bl + 1, "Progression", float(layout.growth_bl[i]))
    geo.mesh.setTransfiniteCurve(lines[1], lev.n_shock + 1)
    geo.mesh.setTransfiniteCurve(lines[2], lev.n_free + 1, "Progression", layout.growth_free)
    return lines


def _body_half(layout: BodyLayout, lev: MeshLevel, dom: Domain, sign: float, z0: float, axis: list[list[int]],
               patches: dict[str, list[int]], volumes: list[int]) -> None:
    """One half (sign +1 upper, -1 lower): a structured column of three cells' blocks between neighbouring rays.

    Every ray has its own lines (so its own boundary-layer growth); every node
    lies on its ray, the wall normal (orthogonal cells at the wall).
    """
    geo = gmsh.model.geo
    points, lines = [axis[0]], [axis[1]]
    for i in range(1, len(layout.wall)):
        points.append(_ray_points(layout, i, sign, z0))
        lines.append(_ray_lines(points[-1], layout, lev, i))
    last = len(layout.wall) - 1
    for i in range(last):
        along = [geo.addLine(points[i][k], points[i + 1][k]) for k in range(4)]
        for c in along:
            geo.mesh.setTransfiniteCurve(c, 2)
        for k in range(3):
            loop = [along[k], lines[i + 1][k], -along[k + 1], -lines[i][k]]
            if sign < 0:
                loop = [-c for c in reversed(loop)]
            surface = geo.addPlaneSurface([geo.addCurveLoop(loop)])
            geo.mesh.setTransfiniteSurface(surface, "Left", [points[i][k], points[i + 1][k], points[i + 1][k + 1],
                                                             points[i][k + 1]])
            geo.mesh.setRecombine(2, surface)
            out = geo.extrude([(2, surface)], 0, 0, dom.span, numElements=[1], recombine=True)
            top, vol, lateral = out[0][1], out[1][1], [o[1] for o in out[2:]]
            volumes.append(vol)
            patches["frontAndBack"] += [surface, top]
            by_curve = dict(zip((abs(c) for c in loop), lateral))
            if i == last - 1:
                patches["outlet"].append(by_curve[lines[i + 1][k]])
            if k == 0:
                patches["cylinder"].append(by_curve[along[0]])
            if k == 2:
                patches["inlet"].append(by_curve[along[3]])


def _axis_surfaces(patches: dict[str, list[int]], span: float) -> list[int]:
    """The extruded faces of the axis lines ahead of the nose (y = 0): the symmetry plane of a half body."""
    taken = {t for tags in patches.values() for t in tags}
    found = gmsh.model.getEntitiesInBoundingBox(-1e9, -1e-12, -span, 1e9, 1e-12, span, dim=2)
    return [tag for _, tag in found if tag not in taken]


def write_record(path: Path, name: str, lev: MeshLevel, dom: Domain, body: Body, opts: BodyOptions,
                 source: Path, cells: int) -> None:
    """``mesh.json`` as ``dustyfoam.mesh`` writes it, the domain holding the body's dimensions."""
    domain = {k: v for k, v in asdict(dom).items() if k not in ("upstream", "height")} | {
        "nose_radius": body.nose_radius,
        "body_length": body.length,
        "body_height": body.height,
        "body_area": body.area,
        "outer_factor": opts.outer_factor,
        "contour_growth": opts.contour_growth,
        "max_spacing": opts.max_spacing,
    }
    record = {
        "level": name,
        "resolution": asdict(lev),
        "domain": domain,
        "cells": cells,
        "body": {
            "file": str(source),
            "half": body.half,
            "wall": opts.wall,
            "shift": list(body.shift),
            "stagnation_point": [-body.nose_radius, 0.0],
            "widest_section": [float(body.widest[0]), float(body.widest[1])],
            "end_inclination_deg": math.degrees(body.end_inclination),
        },
    }
    path.write_text(json.dumps(record, indent=2) + "\n")


# --------------------------------------------------------------------------- #
# The command line
# --------------------------------------------------------------------------- #


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``python -m dustyfoam body-mesh``."""
    d = BodyOptions()
    parser.add_argument("body", type=Path,
                        help="the body: a points file (x y per line, the first point repeated at the end)"
                             " or a gmsh .geo file with one closed loop of curves")
    parser.add_argument("--case", type=Path, default=Path("."),
                        help="case folder; reads CASE/constant/caseParameters (default: .)")
    parser.add_argument("--level", default="coarse", help=f"mesh level: {', '.join(LEVELS)} (default: coarse)")
    parser.add_argument("--first-cell", type=float, default=None, metavar="F",
                        help="override the level's first wall cell, in units of D/sqrt(Re_D)")
    parser.add_argument("--growth", type=float, default=None, metavar="G",
                        help="override the level's wall-normal growth ratio")
    parser.add_argument("--contour-growth", type=float, default=d.contour_growth, metavar="R",
                        help=f"growth of the contour cells beyond the nose (default: {d.contour_growth})")
    parser.add_argument("--max-spacing", type=float, default=d.max_spacing, metavar="S",
                        help=f"largest contour cell in nose spacings (default: {d.max_spacing:g})")
    parser.add_argument("--outer-factor", type=float, default=d.outer_factor, metavar="F",
                        help=f"inlet distance over the shock-layer edge's, along each ray (default: {d.outer_factor})")
    parser.add_argument("--max-extent", type=float, default=d.max_extent, metavar="E",
                        help=f"largest body length or height, in caseParameters D (default: {d.max_extent:g})")
    parser.add_argument("--half", action="store_true",
                        help="mesh the upper half of a symmetric body, with a symmetry patch on the axis"
                             " (half the cells; a contour on one side of its axis is a half body anyway)")
    parser.add_argument("--wall", default=d.wall, metavar="NAME",
                        help=f"name of the wall patch (default: {d.wall}, the name the gas and particle cases read)")
    parser.add_argument("-o", "--output", type=Path, default=None, metavar="FILE",
                        help="the MSH 2.2 file to write (default: CASE/body.msh)")


def options_of(args: argparse.Namespace) -> BodyOptions:
    opts = BodyOptions(contour_growth=args.contour_growth, max_spacing=args.max_spacing,
                       outer_factor=args.outer_factor, max_extent=args.max_extent, wall=args.wall)
    if opts.contour_growth < 1 or opts.max_spacing < 1 or opts.outer_factor <= 1 or opts.max_extent <= 0:
        raise MeshError("--contour-growth and --max-spacing must be >= 1, --outer-factor > 1, --max-extent > 0")
    if not re.fullmatch(r"[A-Za-z_]\w*", opts.wall) or opts.wall in ("inlet", "outlet", "frontAndBack", "symmetry"):
        raise MeshError(f"--wall '{opts.wall}': not a free patch name")
    return opts


def run(args: argparse.Namespace) -> int:
    """Read, check, place and mesh the body; 1 with the defect's name on bad input."""
    prog = "python -m dustyfoam body-mesh"
    try:
        lev = level(args.level)
        if args.first_cell is not None:
            lev = replace(lev, first_cell=args.first_cell)
        if args.growth is not None:
            lev = replace(lev, growth=args.growth)
        opts = options_of(args)
        params = args.case / "constant" / "caseParameters"
        fs = read_free_stream(params)
        dom = Domain(span=read_span(params))
        body = place_body(check_contour(read_contour(args.body)), half=args.half)
        out = args.output or args.case / "body.msh"
        n = build(fs, lev, dom, body, opts, out)
        write_record(out.parent / "mesh.json", args.level, lev, dom, body, opts, args.body, n)
    except (MeshError, CaseParameterError) as err:
        print(f"{prog}: error: {err}", file=sys.stderr)
        return 1
    kind = "half body" if body.half else "body"
    print(f"{prog}: level {args.level}: {n} cells, {kind} with nose radius {body.nose_radius:.6g} m, "
          f"M = {fs.mach:.3f} -> {out}")
    _warn_nose_diameter(fs, body)
    return 0


def _warn_nose_diameter(fs: FreeStream, body: Body) -> None:
    if not math.isclose(fs.D, 2.0 * body.nose_radius, rel_tol=0.01):
        print(f"warning: caseParameters D = {fs.D:g} m is not the nose diameter 2 R_n = {2 * body.nose_radius:.6g} m:"
              " the gas summary's standoff and Billig reference take D/2 as the nose radius", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam.bodymesh", description=__doc__.split("\n")[0])
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
