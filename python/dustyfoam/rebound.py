"""Reading, checking and plotting the output of ``reboundStatistics``.

The utility (``applications/utilities/reboundStatistics``) writes, under
``postProcessing/reboundStatistics/`` of its case:

- ``summary.csv``: one row per impact angle and shape (and ``mixture``), with the
  mean and most probable velocity ratios ``V = |V_p+|/|V_p-|``, ``v`` (normal),
  ``u`` (tangential in the plane of impact) of the paper's Figs. 4 and 5;
- ``contacts.csv``: the distribution of contacts per rebound;
- ``indicatrix2D_<alpha1>.csv``: ``shape,alpha2_deg,F`` (Fig. 7, 1 deg grid);
- ``indicatrix3D_<alpha1>.csv``: ``shape,alpha2_deg,beta2_deg,I``.

This module reads them, evaluates the paper's statements of its section 3
(``statement_checks``) and draws the figures (``plot_means``, ``plot_modes``,
``plot_indicatrices``).

Usage::

    python -m dustyfoam rebound plot  <postProcessing/reboundStatistics> [--output DIR]
    python -m dustyfoam rebound check <postProcessing/reboundStatistics>
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

SHAPES: tuple[str, ...] = ("sphere", "ellipsoid", "prism", "cutPrism")
"""Shape names of ``Foam::particleShape``, in its type order."""

SUMMARY_COLUMNS: tuple[str, ...] = (
    "alpha1_deg", "shape", "speed_m_s", "N", "mean_V", "mean_v", "mean_u",
    "mode_V", "mode_v", "mode_u", "mean_contacts",
)
"""The columns ``summary.csv`` must have (the rebound statistics of Figs. 4-7)."""

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class SummaryRow:
    """One row of ``summary.csv`` (velocity ratios to the impact speed)."""

    alpha1_deg: float
    shape: str
    speed_m_s: float
    N: int
    mean_V: float
    mean_v: float
    mean_u: float
    mode_V: float
    mode_v: float
    mode_u: float
    mean_contacts: float
    extra: dict[str, float]


def read_summary(directory: Path | str) -> list[SummaryRow]:
    """Rows of ``summary.csv`` in ``directory``."""
    rows: list[SummaryRow] = []
    with open(Path(directory) / "summary.csv", newline="") as f:
        reader = csv.DictReader(f)
        missing = set(SUMMARY_COLUMNS) - set(reader.fieldnames or ())
        if missing:
            raise ValueError(f"summary.csv lacks columns {sorted(missing)}")
        for r in reader:
            extra = {k: float(v) for k, v in r.items() if k not in SUMMARY_COLUMNS}
            rows.append(
                SummaryRow(
                    alpha1_deg=float(r["alpha1_deg"]), shape=r["shape"],
                    speed_m_s=float(r["speed_m_s"]), N=int(r["N"]),
                    mean_V=float(r["mean_V"]), mean_v=float(r["mean_v"]),
                    mean_u=float(r["mean_u"]), mode_V=float(r["mode_V"]),
                    mode_v=float(r["mode_v"]), mode_u=float(r["mode_u"]),
                    mean_contacts=float(r["mean_contacts"]), extra=extra,
                )
            )
    return rows


def angles(rows: list[SummaryRow]) -> list[float]:
    """The impact angles of a summary, ascending."""
    return sorted({r.alpha1_deg for r in rows})


def row(rows: list[SummaryRow], alpha1_deg: float, shape: str) -> SummaryRow:
    """The summary row of one angle and shape."""
    for r in rows:
        if r.shape == shape and math.isclose(r.alpha1_deg, alpha1_deg):
            return r
    raise KeyError(f"no row for alpha1 = {alpha1_deg}, shape {shape}")


def angle_name(alpha1_deg: float) -> str:
    """File-name form of an angle, as the utility writes it (30, 22.5)."""
    return f"{alpha1_deg:g}"


def read_indicatrix2d(directory: Path | str, alpha1_deg: float) -> dict[str, tuple[FloatArray, FloatArray]]:
    """``{shape: (alpha2_deg, F)}`` of ``indicatrix2D_<alpha1>.csv``."""
    path = Path(directory) / f"indicatrix2D_{angle_name(alpha1_deg)}.csv"
    data: dict[str, tuple[list[float], list[float]]] = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            a, F = data.setdefault(r["shape"], ([], []))
            a.append(float(r["alpha2_deg"]))
            F.append(float(r["F"]))
    return {k: (np.asarray(a), np.asarray(F)) for k, (a, F) in data.items()}


def read_contacts(directory: Path | str) -> dict[tuple[float, str], dict[int, float]]:
    """``{(alpha1_deg, shape): {contacts: fraction}}`` of ``contacts.csv``."""
    out: dict[tuple[float, str], dict[int, float]] = {}
    with open(Path(directory) / "contacts.csv", newline="") as f:
        for r in csv.DictReader(f):
            key = (float(r["alpha1_deg"]), r["shape"])
            out.setdefault(key, {})[int(r["contacts"])] = float(r["fraction"])
    return out


STAT_COLUMNS: tuple[str, ...] = (
    "mean_V", "mean_v", "mean_u", "mean_w", "mean_energy_ratio", "mean_spin", "mean_contacts",
)
"""The per-shape means compared by ``compare_statistics``."""

ALPHA2_BIN_DEG = 10
"""Width of the alpha2 bins of the distributions compared by ``compare_statistics``."""

MAX_CONTACTS_BIN = 6
"""Rebounds with this many contacts or more share the last contacts bin."""


def run_statistics(directory: Path | str) -> dict[str, dict[str, object]]:
    """Per-shape results of one run, keyed ``"<alpha1>/<shape>"``.

    Each entry: ``N``, ``means`` (the ``STAT_COLUMNS``), ``contacts`` (fractions
    with 1, 2, ..., ``MAX_CONTACTS_BIN`` or more contacts) and ``alpha2``
    (fractions in bins of ``ALPHA2_BIN_DEG``)."""
    rows = read_summary(directory)
    contacts = read_contacts(directory)
    out: dict[str, dict[str, object]] = {}
    for a in angles(rows):
        ind = read_indicatrix2d(directory, a)
        for r in rows:
            if r.shape not in SHAPES or not math.isclose(r.alpha1_deg, a):
                continue
            values = {"mean_V": r.mean_V, "mean_v": r.mean_v, "mean_u": r.mean_u,
                      "mean_contacts": r.mean_contacts, **r.extra}
            c = np.zeros(MAX_CONTACTS_BIN)
            for k, frac in contacts.get((a, r.shape), {}).items():
                c[min(max(k, 1), MAX_CONTACTS_BIN) - 1] += frac
            a2, F = ind[r.shape]
            binned = np.bincount((a2 // ALPHA2_BIN_DEG).astype(int), weights=F * math.radians(1.0),
                                 minlength=180 // ALPHA2_BIN_DEG)
            out[f"{a:g}/{r.shape}"] = {
                "N": r.N, "means": [float(values[k]) for k in STAT_COLUMNS],
                "contacts": c.tolist(), "alpha2": binned.tolist(),
            }
    return out


def reference_statistics(directories: list[Path]) -> dict[str, dict[str, object]]:
    """Pooled results of independent runs (different seeds, the same N): the
    mean of their means, ``sd`` the standard deviation of one run's mean
    (from the spread between the runs), ``N`` the pooled number of trials."""
    runs = [run_statistics(d) for d in directories]
    out: dict[str, dict[str, object]] = {}
    for key in runs[0]:
        means = np.array([r[key]["means"] for r in runs])
        out[key] = {
            "N": int(sum(int(r[key]["N"]) for r in runs)),  # type: ignore[call-overload]
            "N_run": int(runs[0][key]["N"]),  # type: ignore[call-overload]
            "means": means.mean(axis=0).tolist(),
            "sd": means.std(axis=0, ddof=1).tolist(),
            "contacts": np.mean([r[key]["contacts"] for r in runs], axis=0).tolist(),
            "alpha2": np.mean([r[key]["alpha2"] for r in runs], axis=0).tolist(),
        }
    return out


def compare_statistics(reference: dict[str, dict[str, object]], run: dict[str, dict[str, object]],
                       z_max: float = 5.0, p_min: float = 1e-6) -> tuple[list[str], dict[str, float]]:
    """Differences of ``run`` from ``reference`` beyond their statistical errors.

    Means: |difference| <= ``z_max`` standard errors of the difference (each
    run's error scaled from the reference's spread between runs as N^-1/2).
    Distributions (contacts, alpha2 bins): the two-sample chi-square test of
    the counts, p-value >= ``p_min``. Returns the failures and the largest
    z and the smallest p-value found."""
    from scipy.stats import chi2

    failures: list[str] = []
    worst = {"z": 0.0, "p": 1.0}
    for key, ref in reference.items():
        new = run[key]
        n_ref, n_new, n_run = float(ref["N"]), float(new["N"]), float(ref["N_run"])  # type: ignore[arg-type]
        for col, m_ref, sd, m_new in zip(STAT_COLUMNS, ref["means"], ref["sd"], new["means"]):  # type: ignore[call-overload]
            # (a floor for deterministic rows, the sphere's, given to 6 digits)
            se = max(sd * math.sqrt(n_run / n_ref + n_run / n_new), 1e-6 * abs(m_ref), 1e-12)
            z = abs(m_new - m_ref) / se
            worst["z"] = max(worst["z"], z)
            if z > z_max:
                failures.append(f"{key} {col}: {m_new:.6g} against {m_ref:.6g} ({z:.1f} standard errors)")
        for name in ("contacts", "alpha2"):
            a = np.asarray(ref[name]) * n_ref
            b = np.asarray(new[name]) * n_new
            used = (a + b) > 0
            if used.sum() < 2:
                continue
            stat = float(np.sum((a[used] * math.sqrt(n_new / n_ref) - b[used] * math.sqrt(n_ref / n_new)) ** 2
                                / (a[used] + b[used])))
            p = float(chi2.sf(stat, int(used.sum()) - 1))
            worst["p"] = min(worst["p"], p)
            if p < p_min:
                failures.append(f"{key} {name}: chi-square {stat:.1f} on {used.sum() - 1} dof, p = {p:.2g}")
    return failures, worst


def combine(indicatrices: dict[str, tuple[FloatArray, FloatArray]], shapes: tuple[str, ...]) -> tuple[FloatArray, FloatArray]:
    """Equal-parts mixture of the given shapes' F(alpha2)."""
    present = [s for s in shapes if s in indicatrices]
    a = indicatrices[present[0]][0]
    F = sum(indicatrices[s][1] for s in present) / len(present)
    return a, np.asarray(F)


def count_modes(alpha2_deg: FloatArray, F: FloatArray, smoothing_deg: float = 3.0, prominence: float = 0.05) -> int:
    """Number of maxima of F(alpha2) after Gaussian smoothing.

    A maximum counts if it stands out of the minima on both sides by at least
    ``prominence`` times the global maximum (so statistical noise and the
    grid's single-bin spikes of a deterministic shape are not modes).
    """
    step = float(alpha2_deg[1] - alpha2_deg[0])
    half = int(math.ceil(4 * smoothing_deg / step))
    x = np.arange(-half, half + 1) * step
    kernel = np.exp(-0.5 * (x / smoothing_deg) ** 2)
    kernel /= kernel.sum()
    padded = np.concatenate([np.zeros(half), F, np.zeros(half)])
    G = np.convolve(padded, kernel, mode="valid")
    top = float(G.max())
    if top <= 0:
        return 0
    peaks = [i for i in range(1, len(G) - 1) if G[i] > G[i - 1] and G[i] >= G[i + 1]]
    modes = 0
    for i in peaks:
        left = float(G[: i + 1].min())
        right = float(G[i:].min())
        # Minimum between this peak and the nearest higher peak on each side
        higher_left = [j for j in peaks if j < i and G[j] > G[i]]
        higher_right = [j for j in peaks if j > i and G[j] > G[i]]
        if higher_left:
            left = float(G[higher_left[-1] : i + 1].min())
        if higher_right:
            right = float(G[i : higher_right[0] + 1].min())
        if G[i] - max(left, right) >= prominence * top:
            modes += 1
    return modes


def sphere_rebound_angle_deg(rows: list[SummaryRow], alpha1_deg: float) -> float | None:
    """alpha2 of the sphere's (deterministic for Omega = 0) rebound."""
    try:
        s = row(rows, alpha1_deg, "sphere")
    except KeyError:
        return None
    return math.degrees(math.atan2(s.mean_v, s.mean_u))


def statement_checks(directory: Path | str) -> dict[str, object]:
    """The paper's statements of its section 3 evaluated on a run.

    - mean and most probable values differ noticeably (per shape, largest
      |mean - mode| over V, v, u and the angles);
    - F(alpha2) unimodal for alpha1 <~ 70 deg and bimodal above (modes of the
      mixture and of the non-spherical mixture per angle);
    - the prisms' most probable normal rebound velocity at 90 deg is about twice
      the sphere's (ratio mode_v(prism)/mode_v(sphere));
    - prisms mostly make 2 to 5 contacts per rebound (fraction, per angle).
    """
    rows = read_summary(directory)
    out: dict[str, object] = {}

    differences: dict[str, float] = {}
    for shape in SHAPES:
        d = [
            abs(getattr(r, f"mean_{q}") - getattr(r, f"mode_{q}"))
            for r in rows if r.shape == shape for q in "Vvu"
        ]
        if d:
            differences[shape] = max(d)
    out["max_abs_mean_minus_mode"] = differences

    modes: dict[str, dict[str, int]] = {"mixture": {}, "nonSpherical": {}}
    for a in angles(rows):
        try:
            ind = read_indicatrix2d(directory, a)
        except FileNotFoundError:
            continue
        if "mixture" in ind:
            modes["mixture"][angle_name(a)] = count_modes(*ind["mixture"])
        non_spherical = tuple(s for s in SHAPES[1:] if s in ind)
        if non_spherical:
            modes["nonSpherical"][angle_name(a)] = count_modes(*combine(ind, non_spherical))
    out["indicatrix_modes"] = modes

    try:
        # A non-rotating sphere's rebound is deterministic: its most probable
        # value is its mean, exact (the histogram's bin centre is not)
        out["prism_over_sphere_mode_v_90"] = row(rows, 90, "prism").mode_v / row(rows, 90, "sphere").mean_v
        out["prism_over_sphere_mean_v_90"] = row(rows, 90, "prism").mean_v / row(rows, 90, "sphere").mean_v
    except (KeyError, ZeroDivisionError):
        pass

    contacts = read_contacts(directory)
    fractions: dict[str, dict[str, float]] = {}
    for shape in ("prism", "cutPrism"):
        for (a, s), dist in sorted(contacts.items()):
            if s == shape:
                fractions.setdefault(shape, {})[angle_name(a)] = sum(
                    f for c, f in dist.items() if 2 <= c <= 5
                )
    out["fraction_2_to_5_contacts"] = fractions
    return out


def _figure(ncols: int, nrows: int = 1, polar: bool = False, size: tuple[float, float] | None = None):  # type: ignore[no-untyped-def]
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(
        nrows, ncols, figsize=size or (4.2 * ncols, 3.6 * nrows),
        subplot_kw={"projection": "polar"} if polar else None, squeeze=False,
    )
    return fig, axes


def _plot_ratios(rows: list[SummaryRow], kind: str, out_png: Path, title: str) -> Path:
    fig, axes = _figure(3)
    labels = {"V": "$V_p^+/V_p^-$", "v": "$v_p^+/V_p^-$", "u": "$u_p^+/V_p^-$"}
    shapes = [s for s in (*SHAPES, "mixture") if any(r.shape == s for r in rows)]
    if kind == "mode":
        shapes = [s for s in shapes if s != "mixture"]
    for ax, q in zip(axes[0], "Vvu"):
        for shape in shapes:
            rs = sorted((r for r in rows if r.shape == shape), key=lambda r: r.alpha1_deg)
            ax.plot(
                [r.alpha1_deg for r in rs], [getattr(r, f"{kind}_{q}") for r in rs],
                "k-" if shape == "mixture" else "o-", lw=2 if shape == "mixture" else 1,
                ms=3, label=shape,
            )
        ax.set_xlabel(r"$\alpha_1$ [deg]")
        ax.set_ylabel(labels[q])
        ax.set_xlim(0, 90)
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    speed = rows[0].speed_m_s if rows else float("nan")
    fig.suptitle(f"{title}, $|V_p^-|$ = {speed:g} m/s")
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)
    return out_png


def plot_means(directory: Path | str, out_png: Path | str) -> Path:
    """Fig. 4: mean velocity ratios against the impact angle, per shape."""
    return _plot_ratios(read_summary(directory), "mean", Path(out_png), "Mean restitution ratios (Fig. 4)")


def plot_modes(directory: Path | str, out_png: Path | str) -> Path:
    """Fig. 5: most probable velocity ratios against the impact angle."""
    return _plot_ratios(read_summary(directory), "mode", Path(out_png), "Most probable ratios (Fig. 5)")


def plot_indicatrices(directory: Path | str, out_png: Path | str, shape: str = "nonSpherical") -> Path:
    """Fig. 7: polar plots of F(alpha2), incident direction (black) and the
    sphere's rebound direction (red dotted) marked.

    ``shape`` is a shape of the run, ``mixture``, or ``nonSpherical`` (the
    equal-parts mixture of the non-spherical shapes: the spheres of the full
    mixture rebound all in one direction, a single-bin spike that is the red
    line here).
    """
    rows = read_summary(directory)
    alphas = angles(rows)
    ncols = min(4, len(alphas))
    nrows = int(math.ceil(len(alphas) / ncols))
    fig, axes = _figure(ncols, nrows, polar=True)
    for k, a in enumerate(alphas):
        ax = axes[k // ncols][k % ncols]
        ind = read_indicatrix2d(directory, a)
        non_spherical = tuple(s for s in SHAPES[1:] if s in ind)
        if shape == "nonSpherical" and non_spherical:
            a2, F = combine(ind, non_spherical)
        else:
            a2, F = ind[shape if shape in ind else next(iter(ind))]
        top = 1.1 * float(F.max()) if F.size and F.max() > 0 else 1.0
        ax.plot(np.radians(a2), F, "b-", lw=1)
        ax.set_rlim(0, top)
        # Incident particles arrive from the upper left towards the origin
        ax.plot([math.radians(180 - a)] * 2, [0, top], "k-", lw=1.5)
        sphere = sphere_rebound_angle_deg(rows, a)
        if sphere is not None:
            ax.plot([math.radians(sphere)] * 2, [0, top], "r:", lw=1.5)
        ax.set_thetamin(0)
        ax.set_thetamax(180)
        ax.set_title(rf"$\alpha_1$ = {a:g}$^\circ$", fontsize=9)
        ax.tick_params(labelsize=7)
    for k in range(len(alphas), nrows * ncols):
        axes[k // ncols][k % ncols].set_visible(False)
    fig.suptitle(f"2D scattering indicatrices F($\\alpha_2$), {shape} (Fig. 7)")
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)
    return Path(out_png)


def plot_all(directory: Path | str, out_dir: Path | str | None = None) -> list[Path]:
    """All figures of a run into ``out_dir`` (default: the run's folder)."""
    directory = Path(directory)
    out = Path(out_dir) if out_dir is not None else directory
    out.mkdir(parents=True, exist_ok=True)
    return [
        plot_means(directory, out / "means.png"),
        plot_modes(directory, out / "modes.png"),
        plot_indicatrices(directory, out / "indicatrix2D.png"),
    ]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The command line of ``python -m dustyfoam rebound``."""
    parser.add_argument("action", choices=("plot", "check"),
                        help="plot: means.png, modes.png, indicatrix2D.png (Figs. 4, 5, 7);"
                             " check: the paper's statements of its section 3 as numbers (JSON)")
    parser.add_argument("directory", type=Path,
                        help="postProcessing/reboundStatistics of a reboundStatistics case")
    parser.add_argument("-o", "--output", type=Path, default=None,
                        help="folder of the PNGs (plot; default: DIRECTORY)")


def run(args: argparse.Namespace) -> int:
    """Carry out ``rebound plot|check``."""
    if args.action == "plot":
        for p in plot_all(args.directory, args.output):
            print(p)
    else:
        print(json.dumps(statement_checks(args.directory), indent=2))
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam rebound", description=__doc__.splitlines()[0])
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
