"""Where a gas run that does not converge changes.

Usage (after ``. etc/bashrc``)::

    python -m dustyfoam gas change-cells --times A B [--fields p T] [--top 15] [--case DIR] [-o FILE.json]
    python -m dustyfoam.gaschange -times A B [-fields p T] [-top 15] [-case DIR] [-o FILE.json]

The relative change |f_B - f_A|/|f_A| of each named field per cell between
the written times A and B (two consecutive iterations for the change of one
iteration), its RMS and maximum, how many cells hold 50, 90 and 99 % of its
sum of squares, and the cells of the largest change with their centres
(x, y, distance from the origin) and the values at A and B. A stall
concentrated in a few cells (a shock leaving the domain through an outlet,
a corner) shows as a handful of cells holding most of the change. A decomposed
run needs its times reconstructed (``reconstructPar -times A,B``). This module
is not part of the gas run (the gas cache's key does not hash it).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from foamlib import FoamFieldFile

from dustyfoam.gas import GasCaseError


def change_cells(case: Path, time_a: str, time_b: str, fields: list[str], top: int = 15) -> dict[str, object]:
    """The cells carrying the relative change of ``fields`` between two written
    times (see the module's description); a dict per field."""
    cfile = case / "0" / "C"
    if not cfile.is_file():
        raise GasCaseError(f"no cell centres {cfile}: run 'postProcess -func writeCellCentres -time 0'")
    C = np.asarray(FoamFieldFile(cfile).internal_field, dtype=float)
    for t in (time_a, time_b):
        if not (case / t).is_dir():
            raise GasCaseError(f"{case}: no time folder {t} (a decomposed run: reconstructPar -times {time_a},{time_b})")
    out: dict[str, object] = {"case": str(case), "times": [time_a, time_b], "cells": int(len(C)), "fields": {}}
    for name in fields:
        values = []
        for t in (time_a, time_b):
            path = case / t / name
            if not path.is_file():
                raise GasCaseError(f"{path}: no field '{name}' at time {t}")
            try:
                v = np.asarray(FoamFieldFile(path).internal_field, dtype=float)
            except (ValueError, TypeError):
                raise GasCaseError(f"{path}: internalField of '{name}' is not a list of numbers "
                                   "(a macro or an expression: compare written solution times)") from None
            if v.ndim == 0:
                v = np.full(len(C), float(v))
            if v.ndim != 1 or len(v) != len(C):
                raise GasCaseError(f"{path}: '{name}' is not a scalar field of the {len(C)} cells")
            values.append(v)
        a, b = values
        d = np.abs(b - a) / np.maximum(np.abs(a), 1e-300)
        order = np.argsort(d)[::-1]
        sq = d[order] ** 2
        total = float(sq.sum())
        share = np.cumsum(sq) / total if total > 0 else np.ones_like(sq)
        holding = {f"{int(q * 100)}": int(np.searchsorted(share, q) + 1) if total > 0 else 0 for q in (0.5, 0.9, 0.99)}
        out["fields"][name] = {  # type: ignore[index]
            "rms": float(np.sqrt(np.mean(d**2))),
            "max": float(d[order[0]]),
            "cells_holding_percent": holding,
            "largest": [
                {"cell": int(k), "x": float(C[k, 0]), "y": float(C[k, 1]), "r": float(np.hypot(C[k, 0], C[k, 1])),
                 "change": float(d[k]), "at_a": float(a[k]), "at_b": float(b[k])}
                for k in order[:top]
            ],
        }
    return out


def change_table(result: dict[str, object]) -> str:
    """``change_cells``'s result as Markdown."""
    t_a, t_b = result["times"]  # type: ignore[misc]
    lines = [f"Relative change per cell between times {t_a} and {t_b} ({result['cells']} cells)"]
    for name, f in result["fields"].items():  # type: ignore[union-attr]
        h = f["cells_holding_percent"]
        lines += ["", f"{name}: RMS {f['rms']:.3e}, max {f['max']:.3e}; cells holding 50/90/99 % of the "
                  f"squared change: {h['50']}/{h['90']}/{h['99']}", "",
                  f"| cell | x [mm] | y [mm] | r [mm] | change | {name} at {t_a} | {name} at {t_b} |",
                  "|---|---|---|---|---|---|---|"]
        for c in f["largest"]:
            lines.append(f"| {c['cell']} | {c['x'] * 1e3:.3f} | {c['y'] * 1e3:.3f} | {c['r'] * 1e3:.3f} | "
                         f"{c['change']:.3e} | {c['at_a']:.5g} | {c['at_b']:.5g} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam.gaschange", description=__doc__.split("\n")[0])
    parser.add_argument("-case", default=".")
    parser.add_argument("-times", nargs=2, metavar=("A", "B"), required=True, help="the two written times")
    parser.add_argument("-fields", nargs="+", default=["p", "T"], help="scalar fields (default p T)")
    parser.add_argument("-top", type=int, default=15, help="cells listed per field (default 15)")
    parser.add_argument("-o", dest="output", default=None, help="also write the result as JSON there")
    args = parser.parse_args(argv)
    try:
        if args.top < 1:
            raise GasCaseError(f"-top {args.top}: at least 1")
        result = change_cells(Path(args.case).resolve(), args.times[0], args.times[1], args.fields, args.top)
    except GasCaseError as err:
        sys.exit(f"dustyfoam gas change-cells: error: {err}")
    if args.output is not None:
        Path(args.output).write_text(json.dumps(result, indent=1) + "\n")
    print(change_table(result))


if __name__ == "__main__":
    main()
