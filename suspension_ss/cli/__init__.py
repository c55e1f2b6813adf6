"""Command-line interface of suspension_ss: scenario files, one-off analyses and the worked demos.

A thin layer over the library: ``run`` and the one-off commands read a
scenario file with :meth:`suspension_ss.Scenario.from_toml`, run it with
:meth:`~suspension_ss.Scenario.run` and write what it returns.
"""

from __future__ import annotations

import argparse
import importlib.metadata
import sys
from pathlib import Path

from ..errors import SuspensionError
from ..scenarios import Scenario, ScenarioError
from .demo import DEFAULT_OUTPUT, print_worksheet, run_demo, run_half
from .figures import figures
from .output import OutputError, check_target, is_nonempty, write_folder

__all__ = ["main", "run_demo", "EXIT_OK", "EXIT_INPUT", "EXIT_FILESYSTEM", "EXIT_INTERNAL"]

#: Exit status: success.
EXIT_OK = 0
#: Exit status: an unexpected error (a bug: please report it).
EXIT_INTERNAL = 1
#: Exit status: bad input (command line, scenario file, parameter values).
EXIT_INPUT = 2
#: Exit status: a filesystem problem (output folder exists, is a link, permissions, disk full...).
EXIT_FILESYSTEM = 3

EPILOG = f"""exit status:
  {EXIT_OK}  success
  {EXIT_INTERNAL}  unexpected internal error (please report it)
  {EXIT_INPUT}  bad input: command line, scenario file or parameter values
  {EXIT_FILESYSTEM}  filesystem problem: output folder not empty (use --force), a symbolic link,
     permissions, disk full, unreadable file
"""

#: The analyses each one-off command runs.
ONE_OFF = {"modes": ("modes",), "simulate": ("simulate",), "transmissibility": ("transmissibility",),
           "sweep": ("sweep",)}

#: Options of the ``modes`` command that describe a quarter car without a file (the old interface).
CAR_OPTIONS = ("sprung_mass", "unsprung_mass", "tire_stiffness", "tire_damping", "suspension_stiffness",
               "suspension_damping", "shock_stiffness", "shock_damping", "mount_distance", "arm_length",
               "shock_angle", "convention")


def _version() -> str:
    try:
        return importlib.metadata.version("suspension_ss")
    except importlib.metadata.PackageNotFoundError:  # pragma: no cover
        return "unknown"


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(EXIT_INPUT, f"{self.prog}: error: {' '.join(message.split())}\n")


def _outputs(p: argparse.ArgumentParser, *, scenario_required: bool = True) -> None:
    if scenario_required:
        p.add_argument("file", metavar="FILE", help="scenario file (TOML)")
    p.add_argument("-o", "--output", "--output-dir", dest="output", metavar="DIR",
                   help="write summary.json and the CSV tables into DIR (atomically)")
    p.add_argument("--force", action="store_true", help="replace DIR if it exists and is not empty")
    p.add_argument("--figures", action="store_true", help="also write PNG figures (needs -o)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="suspension-ss", description=__doc__.splitlines()[0], epilog=EPILOG,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"suspension-ss {_version()}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    kw = dict(epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    run = sub.add_parser("run", help="run every analysis of a scenario file", **kw)
    _outputs(run)
    for name, help in (("simulate", "the time response of a scenario"),
                       ("transmissibility", "the transmissibility of a scenario's car"),
                       ("sweep", "the design sweep of a scenario's [sweep] table")):
        _outputs(sub.add_parser(name, help=help, **kw))
    modes = sub.add_parser(
        "modes", help="modes of a scenario's car, or of a quarter car given with units",
        description="Give a scenario FILE, or the car: values take units, e.g. --sprung-mass '5.4 slug' "
                    "--tire-stiffness '75 lbf/in'; bare numbers are SI. Give --suspension-stiffness, or "
                    "--shock-stiffness with the linkage.", **kw)
    modes.add_argument("file", metavar="FILE", nargs="?", help="scenario file (TOML)")
    _outputs(modes, scenario_required=False)
    modes.add_argument("--sprung-mass")
    modes.add_argument("--unsprung-mass")
    modes.add_argument("--tire-stiffness")
    modes.add_argument("--tire-damping")
    modes.add_argument("--suspension-stiffness", help="vertical wheel rate")
    modes.add_argument("--suspension-damping")
    modes.add_argument("--shock-stiffness", help="shock rate on the lower A-arm (needs the linkage options)")
    modes.add_argument("--shock-damping")
    modes.add_argument("--mount-distance", help="l1, pivot to shock mount")
    modes.add_argument("--arm-length", help="l2, pivot to wheel")
    modes.add_argument("--shock-angle", help="from vertical, e.g. '56 deg'")
    modes.add_argument("--convention", choices=["virtual_work", "paper"])
    modes.add_argument("--zeta", type=float, nargs="+", help="modal damping ratio(s), one per mode")
    demo = sub.add_parser("demo", help="the paper's Mini-Baja quarter car, end to end (writes its figures)", **kw)
    demo.add_argument("--output-dir", default=DEFAULT_OUTPUT, help=f"folder for figures (default {DEFAULT_OUTPUT})")
    half = sub.add_parser("half", help="the Mini-Baja half car (heave and pitch) on one road, with Olley's report",
                          **kw)
    half.add_argument("--speed", default="10 mph", type=_bare_si,
                      help="vehicle speed, e.g. '10 mph' (default) or '15 km/h'; a bare number is m/s")
    half.add_argument("--no-tires", action="store_true", help="rigid tires: the body alone on its wheel rates")
    half.add_argument("--output-dir", default=DEFAULT_OUTPUT)
    return parser


def _bare_si(value: str):
    """A bare number on the command line is SI (as in a scenario file); anything else stays a string."""
    try:
        return float(value)
    except ValueError:
        return value


def _car_scenario(args, parser) -> Scenario:
    """The ``modes`` command's quarter car from its options, as a scenario."""
    given = {k: _bare_si(getattr(args, k)) for k in CAR_OPTIONS if getattr(args, k) is not None}
    if args.shock_stiffness is None and args.suspension_stiffness is None:
        parser.error("give a scenario FILE, or --suspension-stiffness, or --shock-stiffness with "
                     "--mount-distance and --arm-length")
    if args.shock_stiffness is not None and (args.mount_distance is None or args.arm_length is None):
        parser.error("--shock-stiffness needs --mount-distance and --arm-length")
    for key in ("sprung_mass", "unsprung_mass", "tire_stiffness"):
        if key not in given:
            parser.error(f"--{key.replace('_', '-')} is required without a scenario FILE")
    if args.shock_stiffness is not None:
        given.setdefault("shock_angle", "0 deg")
    data = {"name": "modes", "vehicle": {"model": "quarter_car", **given}, "road": {"type": "flat"},
            "run": {"analyses": ["modes"]}}
    if args.zeta:
        data["damping"] = {"zeta": list(args.zeta) if len(args.zeta) > 1 else list(args.zeta) * 2}
    return Scenario.from_dict(data, source="<command line>")


def _text_summary(result) -> str:
    lines = [f"{result.scenario.name}"]
    width = max((len(k) for k in result.scalars), default=0)
    for key, s in result.scalars.items():
        lines.append(f"  {key:<{width}}  {s.value:.6g} {s.unit if s.unit != '-' else ''}".rstrip())
    for key, label in result.labels.items():
        lines.append(f"  {key:<{width}}  {label}")
    return "\n".join(lines)


def _files(result, with_figures: bool) -> dict:
    files = {"summary.json": result.to_json().encode()}
    for name, table in result.tables.items():
        files[f"{name}.csv"] = table.to_csv().encode()
    if with_figures:
        files.update(figures(result))
    return files


def _run(args, parser, out) -> list[Path]:
    if args.figures and not args.output:
        parser.error("--figures needs -o DIR")
    if args.output:
        target = check_target(args.output)
        if is_nonempty(target) and not args.force:
            raise OutputError(f"{target}: exists and is not empty; pass --force to replace it")
    if args.command == "modes" and args.file is None:
        scenario = _car_scenario(args, parser)
        if not args.json:
            print_worksheet(scenario.car, out)
    else:
        if args.command == "modes" and any(getattr(args, k) is not None for k in CAR_OPTIONS + ("zeta",)):
            parser.error("give a scenario FILE or the car's options, not both")
        scenario = Scenario.from_toml(args.file)
        if args.command != "run":
            scenario = scenario.only(*ONE_OFF[args.command])
    result = scenario.run()
    written = []
    if args.output:
        files = _files(result, args.figures)
        folder = write_folder(args.output, files, force=args.force)
        written = [folder / name for name in files]
    if args.json:
        print(result.to_json(), end="", file=out)
    elif not (args.command == "modes" and args.file is None):
        print(_text_summary(result), file=out)
    return written


def main(argv=None) -> int:
    """Entry point of the ``suspension-ss`` console script.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status: 0 success, 1 internal error, 2 bad input, 3 filesystem problem.
    """
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:
        return int(exit_.code or 0)
    out = sys.stdout
    try:
        if args.command == "demo":
            written = run_demo(args.output_dir)
        elif args.command == "half":
            written = run_half(args)
        else:
            written = _run(args, parser, out)
    except SystemExit as exit_:  # parser.error in a command
        return int(exit_.code or 0)
    except OutputError as err:
        print(f"suspension-ss: error: {_one_line(err)}", file=sys.stderr)
        return EXIT_FILESYSTEM
    except (ScenarioError, SuspensionError) as err:
        print(f"suspension-ss: error: {_one_line(err)}", file=sys.stderr)
        return EXIT_INPUT
    except OSError as err:
        print(f"suspension-ss: error: {err.filename or ''}: {err.strerror or err}", file=sys.stderr)
        return EXIT_FILESYSTEM
    except Exception as err:  # noqa: BLE001 - the last line of defence: one line, never a traceback
        print(f"suspension-ss: internal error: {err.__class__.__name__}: {_one_line(err)} (please report it)",
              file=sys.stderr)
        return EXIT_INTERNAL
    if not getattr(args, "json", False):
        for path in written:
            print(f"wrote {path}", file=out)
    return EXIT_OK


def _one_line(err: BaseException) -> str:
    return " ".join(str(err).split())
