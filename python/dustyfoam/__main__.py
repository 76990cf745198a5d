"""The dustyFoam command line: ``python -m dustyfoam <command> [options]``.

One entry point for the mesh generator, the gas and particle case steps, the
pictures, the figure studies, the rebound statistics, the dictionary editor
and the validation verdicts; ``python -m dustyfoam <command> --help`` shows
each command's options. Options are GNU style (``--case DIR``); the
single-dash spellings of the older scripts (``-case``, ``-level``, ``-time``,
``-first-cell``, ``-growth``) are still understood. The console scripts
``dustyfoam-mesh`` and ``dustyfoam-gas`` are aliases of ``python -m
dustyfoam mesh`` and ``python -m dustyfoam gas``.

The command modules are imported only when their command runs (the mesh
generator loads gmsh, the pictures pyvista).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

PROG = "python -m dustyfoam"


@dataclass(frozen=True)
class Command:
    """One sub-command: a one-line summary, its options and what it runs."""

    summary: str
    configure: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int] | None = None
    """Runs the parsed arguments."""
    forward: Callable[[list[str]], int] | None = None
    """Or: the checked arguments go, as words, to a module's own main."""
    epilog: Callable[[], str] | None = None


# --------------------------------------------------------------------------- #
# mesh, gas, particles: the modules' own entry points, arguments passed on
# --------------------------------------------------------------------------- #
#
# These parsers give the help and check the positional arguments; the
# arguments themselves go to the module's main as they are (mesh and gas
# still spell their options with one dash), so an option the module gains
# works here before its help does.


def single_dash(argv: list[str], renames: dict[str, str] | None = None) -> list[str]:
    """``--case X`` -> ``-case X`` (and ``--output`` -> ``-o``) for the older parsers."""
    renames = renames or {}
    out = []
    for word in argv:
        name, eq, value = word.partition("=")
        if name in renames:
            word = renames[name] + eq + value
        elif name.startswith("--") and len(name) > 2:
            word = word[1:]
        out.append(word)
    return out


def _mesh_options(parser: argparse.ArgumentParser) -> None:
    from dustyfoam.mesh import LEVELS

    parser.add_argument("--case", type=Path, default=Path("."),
                        help="case folder; reads CASE/constant/caseParameters (default: .)")
    parser.add_argument("--level", default="coarse",
                        help=f"mesh level: {', '.join(LEVELS)} (default: coarse)")
    parser.add_argument("--first-cell", type=float, default=None, metavar="F",
                        help="override the level's first wall cell, in units of D/sqrt(Re_D)")
    parser.add_argument("--growth", type=float, default=None, metavar="G",
                        help="override the level's wall-normal growth ratio")
    parser.add_argument("-o", "--output", type=Path, default=None, metavar="FILE",
                        help="the MSH 2.2 file to write (default: CASE/cylinder.msh)")


def _mesh_forward(argv: list[str]) -> int:
    from dustyfoam import mesh

    mesh.main(single_dash(argv, {"--output": "-o"}))
    return 0


def _gas_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("step", metavar="STEP",
                        help="check: caseParameters and the mesh patches; init: 0/ from Billig's"
                             " bow shock (needs 0/C); map: 0/ from a converged coarser case"
                             " (--source); summary: postProcessing/gasSummary.json; grid-study:"
                             " three levels and their Richardson extrapolation; change-cells: the"
                             " cells that carry the change between two times (--times)")
    parser.add_argument("--case", type=Path, default=Path("."), help="the gas case (default: .)")
    parser.add_argument("--time", default=None,
                        help="summary: the time to evaluate (default: the latest)")
    parser.add_argument("--source", default=None, help="map: the converged coarser case")
    parser.add_argument("--levels", nargs=3, default=None, metavar="LEVEL",
                        help="grid-study: three mesh levels (default: xcoarse coarse medium)")
    parser.add_argument("--parallel", action="store_true",
                        help="grid-study: run the missing levels on 2 ranks")
    parser.add_argument("--times", nargs=2, default=None, metavar=("A", "B"),
                        help="change-cells: the two written times")
    parser.add_argument("--fields", nargs="+", default=None, metavar="FIELD",
                        help="change-cells: scalar fields (default: p T)")
    parser.add_argument("--top", type=int, default=None, help="change-cells: cells listed per field (default 15)")
    parser.add_argument("-o", "--output", default=None, metavar="FILE",
                        help="grid-study: the JSON to write (default: gridStudy.json); change-cells: also as JSON")


def _gas_forward(argv: list[str]) -> int:
    from dustyfoam import gas

    args = single_dash(argv, {"--output": "-o"})
    if args and args[0] == "change-cells":
        from dustyfoam import gaschange

        gaschange.main(args[1:])
    else:
        gas.main(args)
    return 0


def _particles_options(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
    imp = sub.add_parser("import-gas", help="copy the frozen gas (mesh, U, p, T, rho) into CASE/0",
                         description="Copy the gas case's mesh, thermophysical dictionaries and"
                                     " the fields U, p, T, rho of one time into CASE/0 (the gas"
                                     " case is only read).")
    imp.add_argument("gas_case", type=Path, help="the converged gas case")
    imp.add_argument("case", type=Path, help="the particle case")
    imp.add_argument("--time", default="latest", help="the gas case's time (default: latest)")
    imp.add_argument("--allow-unconverged", action="store_true",
                     help="accept a gas case whose summary says converged: false")
    imp.add_argument("--dry-run", action="store_true", help="check the gas case only, write nothing")
    chk = sub.add_parser("check", help="refuse unknown entries of CASE/constant/cloudParameters",
                         description="Check the particle case's scenario file before a run.")
    chk.add_argument("case", type=Path, help="the particle case")
    summ = sub.add_parser("summary", help="write CASE/postProcessing/particleSummary.json",
                          description="Read the latest wall statistics and the cloud's counters"
                                      " and write postProcessing/particleSummary.json.")
    summ.add_argument("case", type=Path, help="the particle case after its run")
    summ.add_argument("--patch", default="cylinder", help="the wall patch (default: cylinder)")


def _particles_forward(argv: list[str]) -> int:
    from dustyfoam import particles

    return int(particles.main(argv) or 0)


# --------------------------------------------------------------------------- #
# Commands of modules with their own add_arguments/run
# --------------------------------------------------------------------------- #


def _module_options(name: str) -> Callable[[argparse.ArgumentParser], None]:
    def configure(parser: argparse.ArgumentParser) -> None:
        _module(name).add_arguments(parser)

    return configure


def _module_run(name: str) -> Callable[[argparse.Namespace], int]:
    def run(args: argparse.Namespace) -> int:
        return int(_module(name).run(args))

    return run


def _module(name: str):  # type: ignore[no-untyped-def]
    import importlib

    return importlib.import_module(f"dustyfoam.{name}")


def _study_epilog() -> str:
    from dustyfoam.studies import study_list

    return "studies:\n" + study_list()


# --------------------------------------------------------------------------- #
# set, get, verdict
# --------------------------------------------------------------------------- #


def _set_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("case", type=Path, help="the case folder")
    parser.add_argument("file", help="the dictionary, relative to CASE (constant/ and system/ are"
                                     " searched too): constant/cloudParameters, caseParameters, ...")
    parser.add_argument("assignments", nargs="+", metavar="ENTRY VALUE",
                        help="entry (a/b for b inside the sub-dictionary a) and its new value,"
                             " as OpenFOAM text: 1e-4, '(600 0 0)', '\"../gas\"', '{ prism 1; }'")
    parser.add_argument("--dry-run", action="store_true",
                        help="print the lines that would change (a unified diff), write nothing")


def _set_run(args: argparse.Namespace) -> int:
    from dustyfoam import dictedit

    items = args.assignments
    if len(items) % 2:
        print(f"{PROG} set: error: entries and values come in pairs (got {len(items)} words)",
              file=sys.stderr)
        return 2
    pairs = list(zip(items[0::2], items[1::2]))
    try:
        edit = dictedit.set_entries(args.case, args.file, pairs, write=not args.dry_run)
    except dictedit.DictEditError as err:
        print(f"{PROG} set: error: {args.file}: {err}", file=sys.stderr)
        return 1
    if args.dry_run:
        print(edit.diff(), end="")
        print(f"(--dry-run: {edit.path} not written)")
        return 0
    for entry, old, new in edit.changes:
        print(f"{args.file}: {entry}: {old} -> {new}")
    return 0


def _get_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("case", type=Path, help="the case folder")
    parser.add_argument("file", help="the dictionary, relative to CASE (or in its constant/, system/)")
    parser.add_argument("entry", help="the entry (a/b for b inside the sub-dictionary a)")


def _get_run(args: argparse.Namespace) -> int:
    from dustyfoam import dictedit

    try:
        text = dictedit.resolve_file(args.case, args.file).read_text()
        print(dictedit.get_entry(text, args.entry))
    except dictedit.DictEditError as err:
        print(f"{PROG} get: error: {args.file}: {err}", file=sys.stderr)
        return 1
    return 0


def _verdict_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("case", type=Path, nargs="?", default=Path("."),
                        help="a validation case after its run: particleRelaxation or"
                             " homogeneousCooling (default: .)")


def validation_kind(case: Path) -> str:
    """``relaxation`` or ``cooling``: which validation case ``case`` is."""
    from dustyfoam import dictedit

    params = case / "constant" / "caseParameters"
    if not params.is_file():
        raise SystemExit(f"{PROG} verdict: {case} has no constant/caseParameters")
    names = {e.keyword for e in dictedit.parse(params.read_text())}
    if {"a_pn", "a_pt"} <= names:
        return "cooling"
    if {"drag", "U0"} <= names:
        return "relaxation"
    raise SystemExit(f"{PROG} verdict: {case} is neither particleRelaxation nor homogeneousCooling")


def _verdict_run(args: argparse.Namespace) -> int:
    kind = validation_kind(args.case)
    return _module_run(kind)(argparse.Namespace(action="verdict", case=args.case))


# --------------------------------------------------------------------------- #
# The table of commands and the dispatch
# --------------------------------------------------------------------------- #

COMMANDS: dict[str, Command] = {
    "mesh": Command("write the gmsh mesh of the cylinder case (MSH 2.2 for gmshToFoam)",
                    _mesh_options, forward=_mesh_forward),
    "body-mesh": Command("write the shock-fitted gmsh mesh of any blunt 2D body (a points or .geo contour)",
                         _module_options("bodymesh"), _module_run("bodymesh")),
    "gas": Command("gas case steps: check, init, map, summary, grid-study, change-cells",
                   _gas_options, forward=_gas_forward),
    "particles": Command("particle case steps: import-gas, check, summary",
                         _particles_options, forward=_particles_forward),
    "pictures": Command("Mach field with the parcels, Delta E/E(theta) of a particle case",
                        _module_options("pictures"), _module_run("pictures")),
    "studies": Command("the figure studies of the cylinder case (Figs. 9-12, Stokes sweep)",
                       _module_options("studies"), _module_run("studies"), epilog=_study_epilog),
    "rebound": Command("plot or check the output of the reboundStatistics utility (Figs. 4-7)",
                       _module_options("rebound"), _module_run("rebound")),
    "set": Command("set dictionary entries, keeping comments, layout and digits",
                   _set_options, _set_run),
    "get": Command("print the text of a dictionary entry", _get_options, _get_run),
    "relaxation": Command("particleRelaxation validation: parameters, verdict",
                          _module_options("relaxation"), _module_run("relaxation")),
    "cooling": Command("homogeneousCooling validation: parameters, verdict",
                       _module_options("cooling"), _module_run("cooling")),
    "verdict": Command("PASS/FAIL of a validation case against its reference",
                       _verdict_options, _verdict_run),
}

EXAMPLES = """\
examples:
  python -m dustyfoam set tutorials/cylinderM3/particles constant/cloudParameters \\
      shapeFractions "{ prism 1; }" volumeFraction 1e-3
  python -m dustyfoam mesh --case tutorials/cylinderM3/gas --level medium
  python -m dustyfoam studies --parcels 2000 fig9 fig10
  python -m dustyfoam verdict tutorials/validation/homogeneousCooling
"""


def command_parser(name: str) -> argparse.ArgumentParser:
    """The parser of one command, its options configured."""
    cmd = COMMANDS[name]
    parser = argparse.ArgumentParser(
        prog=f"{PROG} {name}", description=cmd.summary[0].upper() + cmd.summary[1:] + ".",
        epilog=cmd.epilog() if cmd.epilog else None,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    cmd.configure(parser)
    return parser


def top_parser() -> argparse.ArgumentParser:
    """The parser of ``python -m dustyfoam``: the command and its arguments."""
    width = max(map(len, COMMANDS))
    listing = "\n".join(f"  {n:{width}s}  {c.summary}" for n, c in COMMANDS.items())
    parser = argparse.ArgumentParser(
        prog=PROG, description="The dustyFoam command line: one command for each step of the cases.",
        epilog=f"commands:\n{listing}\n\n{EXAMPLES}\n"
               f"'{PROG} <command> --help' shows the options of each command.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("command", choices=list(COMMANDS), metavar="command",
                        help="one of: " + ", ".join(COMMANDS))
    parser.add_argument("arguments", nargs=argparse.REMAINDER, help="the command's arguments")
    return parser


def gnu_spelling(argv: list[str], parser: argparse.ArgumentParser) -> list[str]:
    """``-case`` -> ``--case`` for every single-dash long option the parser knows."""
    known = set(parser._option_string_actions)  # argparse keeps no public list
    out = []
    for word in argv:
        name = word.split("=", 1)[0]
        if name.startswith("-") and not name.startswith("--") and len(name) > 2 \
                and f"-{name}" in known:
            word = f"-{word}"
        out.append(word)
    return out


def main(argv: list[str] | None = None) -> int:
    """Parse ``[command] [arguments]`` and run the command; its exit status."""
    argv = sys.argv[1:] if argv is None else argv
    top = top_parser()
    if not argv or argv[0] in ("-h", "--help"):
        top.print_help()
        return 0 if argv else 2
    ns = top.parse_args(argv[:1])
    cmd = COMMANDS[ns.command]
    parser = command_parser(ns.command)
    words = gnu_spelling(argv[1:], parser)
    if cmd.forward is not None:
        parser.parse_known_args(words)  # --help, and the positional arguments checked
        return cmd.forward(words)
    assert cmd.run is not None, ns.command
    return cmd.run(parser.parse_args(words))


def mesh_script() -> int:
    """The console script ``dustyfoam-mesh``: ``python -m dustyfoam mesh``."""
    return main(["mesh", *sys.argv[1:]])


def gas_script() -> int:
    """The console script ``dustyfoam-gas``: ``python -m dustyfoam gas``."""
    return main(["gas", *sys.argv[1:]])


if __name__ == "__main__":
    raise SystemExit(main())
