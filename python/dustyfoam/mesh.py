"""Parametric gmsh mesh of the cylinder's forward half and flanks (2D, one cell thick).

The domain (body centre at the origin, free stream along +x) is bounded by

- ``cylinder``: the forward half of the wall, from the top (x = 0, y = R) over the
  stagnation point (-R, 0) to the bottom;
- ``inlet``: an elliptic arc from (0, H) through (-(R + upstream), 0) to (0, -H),
  upstream of the bow shock everywhere (supersonic inflow);
- ``outlet``: the plane x = 0 of the widest section, R < |y| < H, where the flow
  outside the boundary layer is supersonic (no wake in the domain);
- ``frontAndBack``: the two ``empty`` planes z = +-span/2.

Each half (top, bottom) is three structured blocks of quads, extruded to one
layer of hexahedra, along radial rays from the wall to the inlet (one ray per
contour node, uniform in angle):

1. a boundary-layer block: first cell ``first_cell*D/sqrt(Re_D)`` at the wall,
   growing by ``growth`` until the cells reach the shock-layer spacing;
2. the shock layer: ``n_shock`` uniform cells out to ``shock_margin`` times
   Billig's bow-shock distance (plus ``shock_pad*R``), so the shock lies inside
   uniform cells at every angle;
3. the free-stream block out to the inlet, ``n_free`` cells growing from the
   shock-layer spacing.

``n_contour`` cells lie along the contour from the stagnation point to the widest
section (each half). The mesh is mirror-symmetric about y = 0 node by node.

Levels: ``xcoarse``, ``coarse`` (the default), ``medium``, ``fine`` and ``xfine`` refine by
2 in every direction (for Richardson extrapolation); ``paper`` is the paper's mesh
(~250 000 cells in the shock layer, 1000 along the contour to the widest
section, ~15 across the stagnation-point boundary layer).

Usage::

    dustyfoam-mesh [-case DIR] [-level xcoarse|coarse|medium|fine|xfine|paper] [-first-cell F] [-growth G] [-o FILE]

reads ``DIR/constant/caseParameters`` (see ``dustyfoam.freestream``) and writes
MSH 2.2 (``DIR/cylinder.msh`` by default) for ``gmshToFoam``; the patch types
(``wall``, ``empty``) are set afterwards in ``constant/polyMesh/boundary``.
Beside the MSH file it writes ``mesh.json``: the level's name and resolution,
the domain and the cell count, which the summary (``level``) and the grid
sequencing (same domain) read.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import gmsh
import numpy as np
from scipy.optimize import brentq

from dustyfoam.freestream import CaseParameterError, FreeStream, read_free_stream


class MeshError(ValueError):
    """Bad mesh parameters (unknown level, domain too small, ...)."""


@dataclass(frozen=True)
class MeshLevel:
    """Resolution of one named level."""

    n_contour: int
    """cells along the contour, stagnation point to widest section (each half)"""
    n_shock: int
    """uniform cells across the shock layer (outside the boundary-layer block)"""
    n_free: int
    """cells from the shock-layer edge to the inlet"""
    first_cell: float
    """first-cell height at the wall in units of D/sqrt(Re_D)"""
    growth: float
    """wall-normal growth ratio in the boundary-layer block"""


# xcoarse, coarse, medium, fine, xfine: a factor-2 sequence (Richardson); paper: the paper's mesh
LEVELS: dict[str, MeshLevel] = {
    "xcoarse": MeshLevel(n_contour=30, n_shock=20, n_free=6, first_cell=0.5, growth=1.25**2),
    "coarse": MeshLevel(n_contour=60, n_shock=40, n_free=12, first_cell=0.25, growth=1.25),
    "medium": MeshLevel(n_contour=120, n_shock=80, n_free=24, first_cell=0.125, growth=1.25**0.5),
    "fine": MeshLevel(n_contour=240, n_shock=160, n_free=48, first_cell=0.0625, growth=1.25**0.25),
    "xfine": MeshLevel(n_contour=480, n_shock=320, n_free=96, first_cell=0.03125, growth=1.25**0.125),
    "paper": MeshLevel(n_contour=1000, n_shock=90, n_free=30, first_cell=0.05, growth=1.1),
}


@dataclass(frozen=True)
class Domain:
    """Extent of the domain, in units of the diameter D unless stated."""

    upstream: float = 1.5
    """inlet distance ahead of the stagnation point (at least; see domain_extent)"""
    height: float = 2.75
    """half-height H of the inlet/outlet at x = 0 from the axis (at least; see domain_extent)"""
    shock_margin: float = 1.3
    """shock-layer edge at this multiple of Billig's shock distance ..."""
    shock_pad: float = 0.05
    """... plus this many radii"""
    span: float = 1e-3
    """thickness of the one-cell layer [m]"""


def level(name: str) -> MeshLevel:
    """The named level; an unknown name raises ``MeshError`` naming it."""
    try:
        return LEVELS[name]
    except KeyError:
        raise MeshError(f"unknown mesh level '{name}'; choose one of: {', '.join(LEVELS)}") from None


@dataclass(frozen=True)
class RayLayout:
    """Where the layers end along each ray (fractions of the ray, per sample angle)."""

    phi: np.ndarray  # polar angle of each ray from the stagnation line (one per contour node)
    wall: np.ndarray  # (n, 2) nodes on the cylinder
    outer: np.ndarray  # (n, 2) nodes on the inlet
    t_bl: np.ndarray  # boundary-layer edge
    t_shock: np.ndarray  # shock-layer edge
    n_bl: int
    growth_free: float

    def point(self, t: np.ndarray) -> np.ndarray:
        return self.wall + t[:, None] * (self.outer - self.wall)


def ray_layout(fs: FreeStream, lev: MeshLevel, dom: Domain) -> RayLayout:
    """Wall and inlet nodes on the radial rays (one per contour node) and where each block ends."""
    R = 0.5 * fs.D
    a, b = domain_extent(fs, dom)
    phi = np.linspace(0.0, 0.5 * math.pi, lev.n_contour + 1)
    direction = np.column_stack([-np.cos(phi), np.sin(phi)])
    wall = R * direction
    r_outer = a * b / np.sqrt((b * np.cos(phi)) ** 2 + (a * np.sin(phi)) ** 2)  # radial ray meets the ellipse
    outer = r_outer[:, None] * direction
    length = r_outer - R

    t_s = np.array([_shock_crossing(fs, w, o) for w, o in zip(wall, outer)])
    t_shock = dom.shock_margin * t_s + dom.shock_pad * R / length
    if np.any(t_shock > 0.92):
        raise MeshError(
            f"the bow shock predicted for M = {fs.mach:.2f} leaves too little room to the inlet "
            "(Domain.upstream/height)"
        )

    h1 = lev.first_cell * fs.D / math.sqrt(fs.reynolds)
    spacing = t_shock[0] * length[0] / lev.n_shock  # shock-layer target spacing on the axis
    if h1 >= spacing:
        raise MeshError(f"first cell {h1:.3g} m is not smaller than the shock-layer spacing {spacing:.3g} m")
    n_bl = max(2, math.ceil(math.log(spacing / h1) / math.log(lev.growth)))
    thickness = h1 * (lev.growth**n_bl - 1) / (lev.growth - 1)
    if thickness >= 0.5 * t_shock[0] * length[0]:
        raise MeshError("boundary-layer block thicker than half the shock layer: refine n_shock or growth")
    t_bl = thickness / length

    free = (1 - t_shock[0]) * length[0]
    growth_free = _growth_for(free, spacing, lev.n_free)
    return RayLayout(phi, wall, outer, t_bl, t_shock, n_bl, growth_free)


def domain_extent(fs: FreeStream, dom: Domain) -> tuple[float, float]:
    """Semi-axes (upstream from the centre, height at x = 0) of the elliptic inlet.

    ``dom.upstream`` and ``dom.height`` are minima; they grow where Billig's bow
    shock for this Mach number would leave less than 25 % of room beyond the
    shock-layer edge (low Mach numbers, whose shock stands further off).
    """
    R = 0.5 * fs.D
    if dom.height * fs.D <= R:
        raise MeshError(f"domain height {dom.height} D does not clear the cylinder")
    edge_axis = dom.shock_margin * fs.billig_standoff + dom.shock_pad * R
    y_out = brentq(fs.billig_shock_x, 0.0, 1e3 * fs.D)  # the shock meets the outlet plane x = 0
    edge_out = dom.shock_margin * (y_out - R) + dom.shock_pad * R
    a = max(R + dom.upstream * fs.D, R + 1.6 * edge_axis)
    b = max(dom.height * fs.D, R + 1.3 * edge_out)
    return a, b


def _shock_crossing(fs: FreeStream, wall: np.ndarray, outer: np.ndarray) -> float:
    """Fraction along the ray wall->outer where Billig's shock lies."""

    def ahead(t: float) -> float:  # > 0 downstream of the shock
        x, y = wall + t * (outer - wall)
        return x - fs.billig_shock_x(y)

    if ahead(1.0) >= 0:
        raise MeshError(
            f"the inlet at ({outer[0]:.4g}, {outer[1]:.4g}) m is inside the bow shock predicted "
            f"for M = {fs.mach:.2f}: enlarge the domain"
        )
    return brentq(ahead, 0.0, 1.0, xtol=1e-12)


def _growth_for(length: float, first: float, n: int) -> float:
    """Ratio r with first*(r^n - 1)/(r - 1) = length (r = 1 for uniform)."""
    if first * n >= length:
        return 1.0
    return brentq(lambda r: first * (r**n - 1) / (r - 1) - length, 1.0 + 1e-9, 10.0)


def cell_count(lev: MeshLevel, layout: RayLayout) -> int:
    return 2 * lev.n_contour * (layout.n_bl + lev.n_shock + lev.n_free)


def build(fs: FreeStream, lev: MeshLevel, dom: Domain, msh: Path) -> int:
    """Generate the mesh with gmsh and write MSH 2.2 to ``msh``; return the cell count."""
    layout = ray_layout(fs, lev, dom)
    z0 = -0.5 * dom.span
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("cylinder")
        patches: dict[str, list[int]] = {"inlet": [], "outlet": [], "cylinder": [], "frontAndBack": []}
        volumes: list[int] = []
        axis = _axis_lines(layout, lev, z0)
        for sign in (1.0, -1.0):
            _half(layout, lev, dom, sign, z0, axis, patches, volumes)
        gmsh.model.geo.synchronize()
        for name, tags in patches.items():
            gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, tags), name)
        gmsh.model.setPhysicalName(3, gmsh.model.addPhysicalGroup(3, volumes), "fluid")
        gmsh.model.mesh.generate(3)
        gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
        gmsh.option.setNumber("Mesh.Binary", 0)
        msh.parent.mkdir(parents=True, exist_ok=True)
        gmsh.write(str(msh))
        n_cells = len(gmsh.model.mesh.getElementsByType(5)[0])  # 5: 8-node hexahedron
    finally:
        gmsh.finalize()
    expected = cell_count(lev, layout)
    if n_cells != expected:
        raise MeshError(f"gmsh made {n_cells} hexahedra, expected {expected}")
    return n_cells


def _axis_lines(layout: RayLayout, lev: MeshLevel, z0: float) -> dict[str, list[int]]:
    """Points and radial lines on the stagnation line, shared by both halves."""
    geo = gmsh.model.geo
    ts = [0.0, layout.t_bl[0], layout.t_shock[0], 1.0]
    pts = [geo.addPoint(*_on_ray(layout, 0, t), z0) for t in ts]
    lines = [geo.addLine(pts[i], pts[i + 1]) for i in range(3)]
    _set_radial(lines, lev, layout)
    return {"points": pts, "lines": lines}


def _on_ray(layout: RayLayout, i: int, t: float) -> tuple[float, float]:
    p = layout.wall[i] + t * (layout.outer[i] - layout.wall[i])
    return float(p[0]), float(p[1])


def _set_radial(lines: list[int], lev: MeshLevel, layout: RayLayout) -> None:
    mesh = gmsh.model.geo.mesh
    mesh.setTransfiniteCurve(lines[0], layout.n_bl + 1, "Progression", lev.growth)
    mesh.setTransfiniteCurve(lines[1], lev.n_shock + 1)
    mesh.setTransfiniteCurve(lines[2], lev.n_free + 1, "Progression", layout.growth_free)


def _half(
    layout: RayLayout,
    lev: MeshLevel,
    dom: Domain,
    sign: float,
    z0: float,
    axis: dict[str, list[int]],
    patches: dict[str, list[int]],
    volumes: list[int],
) -> None:
    """Three blocks of one half (sign +1 top, -1 bottom), extruded and sorted into patches.

    Each contour-wise block edge is a polyline through the nodes on the rays,
    so every node sits on its radial ray (orthogonal cells at the wall).
    """
    geo = gmsh.model.geo
    ts = [np.zeros_like(layout.t_bl), layout.t_bl, layout.t_shock, np.ones_like(layout.t_bl)]

    # Contour-wise polylines: wall, boundary-layer edge, shock-layer edge, inlet
    contour: list[list[int]] = []
    corners: list[tuple[int, int]] = []
    for k, t in enumerate(ts):
        xy = layout.point(t)
        tags = [axis["points"][k]] + [geo.addPoint(float(x), sign * float(y), z0) for x, y in xy[1:]]
        segments = [geo.addLine(tags[i], tags[i + 1]) for i in range(len(tags) - 1)]
        for c in segments:
            geo.mesh.setTransfiniteCurve(c, 2)
        contour.append(segments)
        corners.append((tags[0], tags[-1]))

    # Radial lines at the widest section (the outlet plane)
    radial_end = [geo.addLine(corners[k][1], corners[k + 1][1]) for k in range(3)]
    _set_radial(radial_end, lev, layout)

    for k in range(3):
        inner, outer, r0, r1 = contour[k], contour[k + 1], axis["lines"][k], radial_end[k]
        loop = inner + [r1] + [-c for c in reversed(outer)] + [-r0]
        if sign < 0:
            loop = [-c for c in reversed(loop)]
        surface = geo.addPlaneSurface([geo.addCurveLoop(loop)])
        geo.mesh.setTransfiniteSurface(
            surface, "Left", [corners[k][0], corners[k][1], corners[k + 1][1], corners[k + 1][0]]
        )
        geo.mesh.setRecombine(2, surface)
        out = geo.extrude([(2, surface)], 0, 0, dom.span, numElements=[1], recombine=True)
        # out: extruded top, volume, then one lateral surface per loop curve, in loop order
        top, vol, lateral = out[0][1], out[1][1], [o[1] for o in out[2:]]
        volumes.append(vol)
        patches["frontAndBack"] += [surface, top]
        by_curve = dict(zip((abs(c) for c in loop), lateral))
        patches["outlet"].append(by_curve[r1])
        if k == 0:
            patches["cylinder"] += [by_curve[c] for c in inner]
        if k == 2:
            patches["inlet"] += [by_curve[c] for c in outer]


def write_mesh_record(path: Path, name: str, lev: MeshLevel, dom: Domain, cells: int) -> None:
    """``mesh.json``: what mesh this is (level name and resolution, domain, cells)."""
    record = {"level": name, "resolution": asdict(lev), "domain": asdict(dom), "cells": cells}
    path.write_text(json.dumps(record, indent=2) + "\n")


def read_mesh_record(case: Path) -> dict:
    """The ``mesh.json`` that dustyfoam-mesh wrote in ``case``; ``MeshError`` if there is none."""
    path = case / "mesh.json"
    if not path.is_file():
        raise MeshError(f"no mesh record {path} (the mesh was not made by dustyfoam-mesh)")
    return json.loads(path.read_text())


def read_span(case_parameters: Path) -> float:
    """The entry ``span`` (mesh thickness) of caseParameters, default 1 mm."""
    from foamlib import FoamFile

    span = FoamFile(case_parameters).get("span", Domain.span)
    if not isinstance(span, (int, float)) or span <= 0:
        raise CaseParameterError(f"caseParameters: entry 'span' = {span!r} must be a positive number")
    return float(span)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="dustyfoam-mesh", description=__doc__.split("\n")[0])
    parser.add_argument("-case", default=".", help="case folder (reads constant/caseParameters)")
    parser.add_argument("-level", default="coarse", help=f"mesh level: {', '.join(LEVELS)}")
    parser.add_argument("-first-cell", type=float, default=None, help="override: first cell in D/sqrt(Re_D)")
    parser.add_argument("-growth", type=float, default=None, help="override: wall-normal growth ratio")
    parser.add_argument("-o", dest="output", default=None, help="MSH file (default CASE/cylinder.msh)")
    args = parser.parse_args(argv)
    case = Path(args.case)
    try:
        lev = level(args.level)
        if args.first_cell is not None:
            lev = replace(lev, first_cell=args.first_cell)
        if args.growth is not None:
            lev = replace(lev, growth=args.growth)
        params = case / "constant" / "caseParameters"
        fs = read_free_stream(params)
        out = Path(args.output) if args.output else case / "cylinder.msh"
        dom = Domain(span=read_span(params))
        n = build(fs, lev, dom, out)
        write_mesh_record(out.parent / "mesh.json", args.level, lev, dom, n)
    except (MeshError, CaseParameterError) as err:
        sys.exit(f"dustyfoam-mesh: error: {err}")
    print(f"dustyfoam-mesh: level {args.level}: {n} cells, M = {fs.mach:.3f}, Re_D = {fs.reynolds:.4g} -> {out}")


if __name__ == "__main__":
    main()
