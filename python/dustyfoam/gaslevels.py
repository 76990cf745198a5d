"""The cylinder particle case on the gas of several mesh levels: which level the studies need.

``python -m dustyfoam.gaslevels [--levels coarse medium paper] [--seeds K]
[--parcels N] [--out DIR] [--jobs J]`` runs the particle tutorial
(``tutorials/cylinderM3/particles``, collisions off) with 1 and 10 um
spheres and prisms on the converged gas of each level (from the cache,
``dustyfoam.gascase``; run there first if missing, the paper level on 2
ranks), K independent seeds each, and compares every level with the finest:

- the wall: the impact-weighted mean Delta E/E over theta <= 30 deg, the
  energy the wall takes there as a fraction of what the undisturbed cloud
  brings (``dE_over_E_incoming_theta_le_30``), and impacts per injected
  parcel (rebounded parcels hitting again count again);
- the rebounded particles: the 95th percentile of their upstream reach ahead
  of the cylinder's front (over the written times).

Each measure is the mean over the seeds with its standard error (sample
standard deviation / sqrt(K)). A level *agrees* with the finest if every
measure of every configuration differs from the finest's by at most
``max(2 se, 2 %)`` (se: of the difference). The chosen level is the
coarsest that agrees (the finest if none does). Writes ``gasLevels.json``,
``gasLevels.md`` and ``dE_theta_levels.png`` under ``--out`` (default
``tutorials/cylinderM3/studies/gasLevels``).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dustyfoam.foamrun import PROJECT_DIR

OUT = PROJECT_DIR / "tutorials" / "cylinderM3" / "studies" / "gasLevels"

AGREEMENT = 0.02
"""Relative difference accepted whatever the statistics (the issue's 2 %)."""

Z = 2.0
"""Standard errors of a difference accepted as statistical scatter."""

MEASURES = {
    "dE_over_E_30": "mean ΔE/E, θ ≤ 30°",
    "incoming_30": "ΔE/E of incoming energy, θ ≤ 30°",
    "impacts_per_parcel": "impacts per parcel",
    "reach_p95_mm": "upstream reach p95 [mm]",
}


@dataclass(frozen=True)
class Configuration:
    """One particle configuration of the comparison."""

    shape: str
    diameter_um: float
    collisions: bool = False
    """DSMC collisions at alpha_p_inf = 1e-3 (the claims' collisional runs): their cells are the gas mesh's."""

    @property
    def name(self) -> str:
        return f"{self.shape}_{self.diameter_um:g}um" + ("_dsmc_1e-3" if self.collisions else "")

    def entries(self) -> dict[str, str]:
        e = {"shapeFractions": f"{{ {self.shape} 1; }}", "sizeDistribution/type": "fixed",
             "sizeDistribution/d": f"{self.diameter_um * 1e-6:g}", "collisionModel": "none"}
        if self.collisions:
            e.update(collisionModel="dsmc", volumeFraction="1e-3")
        return e


CONFIGURATIONS = tuple(Configuration(s, d) for s in ("sphere", "prism") for d in (1.0, 10.0))
"""The default comparison: collisions off."""

KNOWN = {c.name: c for c in (*CONFIGURATIONS, *(Configuration(s, 10.0, True) for s in ("sphere", "prism")))}
"""Every configuration ``--configurations`` may name."""


def run_measures(config: Configuration, level: str, seed: int, gas: Path, parcels: int, out: Path) -> dict[str, float]:
    """Run (or reuse) one case and return its measures."""
    from dustyfoam import studies as S
    from dustyfoam.claims import WRITE_INTERVAL, cylinder_measures

    s = S.Scenario(f"{level}_{config.name}_s{seed}", config.entries(), write_interval=WRITE_INTERVAL,
                   delta_t=S.COLLISION_DT if config.collisions else None,
                   properties=S.seed_properties(seed), functions_off=("phaseFields",))
    case = S.run_scenario(s, gas, out / "runs", parcels)
    summary = json.loads((case / "postProcessing" / "particleSummary.json").read_text())
    pattern = cylinder_measures(case)
    mean30, _ = S.energy_loss(case, 30.0)
    return {
        "dE_over_E_30": mean30,
        "incoming_30": float(summary["dE_over_E_incoming_theta_le_30"]),
        "impacts_per_parcel": summary["impacts"] / summary["injected"],
        "reach_p95_mm": pattern["reach_p95_mm"],
        "wall_time_s": pattern["wall_time_s"],
    }


def pooled(samples: list[float]) -> tuple[float, float]:
    """Mean and standard error over the seeds."""
    a = np.asarray(samples, dtype=float)
    return float(a.mean()), float(a.std(ddof=1) / math.sqrt(len(a))) if len(a) > 1 else math.nan


def agrees(value: tuple[float, float], finest: tuple[float, float]) -> tuple[bool, float, float]:
    """Whether a level's measure agrees with the finest's; the relative difference and its standard error."""
    (a, sa), (b, sb) = value, finest
    d, sd = a - b, math.hypot(sa, sb)
    scale = abs(b) if b != 0 else 1.0
    return abs(d) <= max(Z * sd, AGREEMENT * abs(b)), d / scale, sd / scale


def compare(values: dict[str, dict[str, dict[str, list[float]]]], levels: list[str]) -> dict[str, object]:
    """The comparison of every level with the finest, and the chosen level.

    ``values[level][configuration][measure]`` are the seeds' samples.
    """
    finest = levels[-1]
    rows = []
    verdicts: dict[str, bool] = {}
    for level in levels:
        ok_level = True
        for config in values[level]:
            for m in MEASURES:
                v = pooled(values[level][config][m])
                f = pooled(values[finest][config][m])
                ok, rel, rel_se = agrees(v, f)
                ok_level = ok_level and (ok or level == finest)
                rows.append({"level": level, "configuration": config, "measure": m, "value": v[0],
                             "stderr": v[1], "relative_difference": rel, "relative_stderr": rel_se,
                             "agrees": ok})
        verdicts[level] = ok_level
    chosen = next(level for level in levels if verdicts[level])
    return {"finest": finest, "agrees": verdicts, "chosen": chosen, "rows": rows,
            "rule": f"a level agrees with {finest} if every measure differs by at most max({Z:g} se, "
                    f"{100 * AGREEMENT:g} %); chosen: the coarsest that agrees"}


def plot(curves: dict[str, dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]], out: Path, gas: dict[str, str]) -> None:
    """ΔE/E(θ) of every configuration, one line per level, with 1-se bands."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    configs = list(next(iter(curves.values())))
    fig, axes = plt.subplots(1, len(configs), figsize=(4 * len(configs), 3.6), sharey=True)
    for ax, config in zip(np.atleast_1d(axes), configs):
        for level, per_config in curves.items():
            theta, mean, se = per_config[config]
            ax.plot(theta, mean, label=f"{level} ({gas[level]})")
            ax.fill_between(theta, mean - se, mean + se, alpha=0.25)
        ax.set_title(config.replace("_", " "))
        ax.set_xlabel("θ [deg]")
        ax.set_xlim(0, 90)
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel("ΔE/E")
    np.atleast_1d(axes)[0].legend(fontsize=7)
    fig.suptitle("Cylinder M 3.18, collisions off: ΔE/E(θ) on the gas of each mesh level (mean of the seeds ± se)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "dE_theta_levels.png", dpi=120)
    plt.close(fig)


def _curve(cases: list[Path]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    from dustyfoam.particles import read_wall_statistics

    stats = [read_wall_statistics(c) for c in cases]
    theta = stats[0].theta_deg
    m = np.array([s.mean_dE_over_E for s in stats])
    return theta, np.nanmean(m, axis=0), np.nanstd(m, axis=0, ddof=1) / math.sqrt(len(stats))


def markdown(result: dict[str, object]) -> str:
    lines = [
        "# The particles on the gas of each mesh level",
        "",
        f"Cylinder M 3.18, collisions off, {result['parcels']} parcels per run, {result['seeds']} seeds "
        f"per configuration and level; mean over the seeds ± standard error. Gas levels: "
        + ", ".join(f"{k} ({v})" for k, v in result["gas"].items()) + ".",
        "",
        f"Rule: {result['comparison']['rule']}.",
        "",
        "| configuration | measure | " + " | ".join(result["levels"]) + " | "
        + " | ".join(f"{lv} − {result['comparison']['finest']}" for lv in result["levels"][:-1]) + " |",
        "|---|---|" + "---|" * (2 * len(result["levels"]) - 1),
    ]
    rows = result["comparison"]["rows"]
    for config in dict.fromkeys(r["configuration"] for r in rows):
        for m, label in MEASURES.items():
            cells = {r["level"]: r for r in rows if r["configuration"] == config and r["measure"] == m}
            vals = [f"{cells[lv]['value']:.4g} ± {cells[lv]['stderr']:.2g}" for lv in result["levels"]]
            diffs = [f"{100 * cells[lv]['relative_difference']:+.2f} ± {100 * cells[lv]['relative_stderr']:.2f} %"
                     + ("" if cells[lv]["agrees"] else " **differs**") for lv in result["levels"][:-1]]
            lines.append(f"| {config} | {label} | " + " | ".join(vals + diffs) + " |")
    lines += ["", "Agrees with the finest: " + ", ".join(f"{k} {'yes' if v else 'no'}"
                                                          for k, v in result["comparison"]["agrees"].items()),
              "", f"**Chosen gas level for the studies: {result['comparison']['chosen']}.**",
              "", "![ΔE/E(θ) per level](dE_theta_levels.png)", ""]
    return "\n".join(lines)


def run(levels: list[str], seeds: int, parcels: int, out: Path, jobs: int,
        configurations: tuple[Configuration, ...] = CONFIGURATIONS) -> dict[str, object]:
    from dustyfoam.claims import gas_level

    out.mkdir(parents=True, exist_ok=True)
    from dustyfoam.gascase import converged_case

    gases = {level: converged_case(level) for level in levels}
    tasks = [(c, lv, k) for lv in levels for c in configurations for k in range(1, seeds + 1)]
    start = time.perf_counter()
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(lambda t: run_measures(t[0], t[1], t[2], gases[t[1]], parcels, out), tasks))
    values: dict[str, dict[str, dict[str, list[float]]]] = {}
    for (c, lv, _), r in zip(tasks, results):
        per = values.setdefault(lv, {}).setdefault(c.name, {})
        for m, v in r.items():
            per.setdefault(m, []).append(v)
    gas_text = {}
    for lv, g in gases.items():
        info = gas_level(g)
        gas_text[lv] = f"{info.get('cells', '?')} cells"
    curves = {lv: {c.name: _curve([out / "runs" / f"{lv}_{c.name}_s{k}" for k in range(1, seeds + 1)])
                   for c in configurations} for lv in levels}
    plot(curves, out, gas_text)
    result = {"levels": levels, "seeds": seeds, "parcels": parcels, "gas": gas_text,
              "configurations": [c.name for c in configurations],
              "gas_cases": {lv: str(g) for lv, g in gases.items()},
              "comparison": compare({lv: {c: {m: v for m, v in ms.items() if m in MEASURES}
                                              for c, ms in per.items()} for lv, per in values.items()}, levels),
              "wall_time_s": round(time.perf_counter() - start, 1)}
    (out / "gasLevels.json").write_text(json.dumps(result, indent=1) + "\n")
    (out / "gasLevels.md").write_text(markdown(result))
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam.gaslevels", description=__doc__.splitlines()[0])
    parser.add_argument("--levels", nargs="+", default=["coarse", "medium", "paper"])
    parser.add_argument("--seeds", type=int, default=4)
    parser.add_argument("--parcels", type=int, default=4000)
    parser.add_argument("--out", type=Path, default=OUT)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--configurations", nargs="+", choices=list(KNOWN), default=[c.name for c in CONFIGURATIONS],
                        help="default: the collision-free ones; *_dsmc_1e-3: DSMC collisions, whose cells are the gas mesh's")
    args = parser.parse_args(argv)
    from dustyfoam.gascase import check_level

    for level in args.levels:
        check_level(level)
    if args.seeds < 2:
        parser.error("--seeds: at least 2 (the standard errors come from the scatter over the seeds)")
    result = run(args.levels, args.seeds, args.parcels, args.out.resolve(), args.jobs,
                 tuple(KNOWN[n] for n in args.configurations))
    print(f"chosen gas level: {result['comparison']['chosen']} -> {args.out}/gasLevels.md")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
