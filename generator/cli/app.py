"""The `strapcal` command line: one sub-command per job.

Exit codes: 0 success, 1 a user error (one paragraph on stderr, no traceback),
2 a usage error (argparse's own).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from strapcal.cli.command import COMMANDS, command
from strapcal.errors import StrapcalError


def _service(p: argparse.ArgumentParser) -> None:
    p.add_argument("service", help="the service file (XML)")


@command("validate", "check a service file against the schema and its semantics", _service)
def _validate(args: argparse.Namespace) -> int:
    from strapcal.service.loader import load_service_file

    sf = load_service_file(args.service)
    print(
        f"{args.service}: valid — device {sf.device.id} ({sf.device.type}, serial "
        f"{sf.device.serial}), {len(sf.device.channels)} channels, "
        f"{len(sf.plan.positions)} positions"
    )
    return 0


def _inspect_args(p: argparse.ArgumentParser) -> None:
    _service(p)
    p.add_argument("--data", required=True, help="directory of the raw files")


@command("inspect", "table of positions, samples and data quality", _inspect_args)
def _inspect(args: argparse.Namespace) -> int:
    from strapcal.cli.inspect_table import quality_table
    from strapcal.readers import read_data, scan
    from strapcal.readers.quality import check_limits
    from strapcal.service import QualityLimits
    from strapcal.service.loader import load_service_file

    sf = load_service_file(args.service)
    raw = read_data(sf, args.data)
    # Show every position first, then judge them against the service file's limits.
    anything = QualityLimits(1.0, 2**62, 1.0, 0.0, 1.0)
    print(quality_table(scan(raw, anything)))
    problems = []
    for pos in raw.positions:
        try:
            check_limits(
                pos.quality, raw.places.get(pos.position, {}), raw.limits, raw.checksum_name
            )
        except StrapcalError as err:
            problems.append(str(err))
    for text in problems:
        sys.stderr.write(f"strapcal: {text}\n")
    return 1 if problems else 0


def _plan_args(p: argparse.ArgumentParser) -> None:
    _service(p)
    p.add_argument("--format", choices=("csv", "xml"), default="csv")
    p.add_argument("--out", help="file to write (default: standard output)")


@command("plan", "the test plan as the stand's program (CSV or XML)", _plan_args)
def _plan(args: argparse.Namespace) -> int:
    from strapcal.service.loader import load_service_file
    from strapcal.service.program import write_program_csv, write_program_xml

    sf = load_service_file(args.service)
    write = write_program_csv if args.format == "csv" else write_program_xml
    if args.out:
        from strapcal.atomic import atomic_text

        with atomic_text(args.out) as fh:
            write(sf, fh)
    else:
        write(sf, sys.stdout)
    return 0


def _simulate_args(p: argparse.ArgumentParser) -> None:
    _service(p)
    p.add_argument("--truth", required=True, help="the truth file (XML)")
    p.add_argument("--out", required=True, help="directory for the raw files")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument(
        "--fault",
        action="append",
        default=[],
        metavar="KIND=N",
        help="inject faults: bad-checksum=N, drop=N, truncate=BYTES, nan=N (repeatable)",
    )


@command("simulate", "write raw files in the device's format from a truth file", _simulate_args)
def _simulate(args: argparse.Namespace) -> int:
    from strapcal.cli.faults import parse_faults
    from strapcal.service.loader import load_service_file
    from strapcal.simulate.files import simulate
    from strapcal.simulate.truth import load_truth

    sf = load_service_file(args.service)
    truth = load_truth(args.truth, sf)
    files = simulate(sf, truth, args.out, args.seed, parse_faults(args.fault, args.seed))
    print(f"wrote {len(files)} raw file(s) to {args.out}")
    return 0


def _calibrate_args(p: argparse.ArgumentParser) -> None:
    _service(p)
    p.add_argument("--data", required=True, help="directory of the raw files")
    p.add_argument("--out", required=True, help="directory for the results file")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


@command(
    "calibrate", "fit K by regression over all samples; write the results file", _calibrate_args
)
def _calibrate(args: argparse.Namespace) -> int:
    from strapcal.analysis.pipeline import calibrate_to_file

    path = calibrate_to_file(args.service, args.data, args.out, quiet=args.quiet)
    print(f"results: {path}")
    return 0


def _demo_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--example", default="bib", help="bundled example: bib, bdus-d, bdus-v")
    p.add_argument("--out", default="demo-out", help="working folder (default demo-out)")
    p.add_argument("--data", help="raw data directory (default: simulate into the folder)")
    p.add_argument("--quiet", action="store_true")


@command("demo", "run the whole chain on a bundled example", _demo_args)
def _demo(args: argparse.Namespace) -> int:
    from strapcal.cli.demo import run_demo

    for line in run_demo(args.example, Path(args.out), args.data, quiet=args.quiet):
        print(line)
    return 0


def _register_all() -> None:
    """Import the modules that register the remaining sub-commands, after this
    module's own so that `--help` lists the commands in the order of the chain
    (montecarlo before budget: the split keeps the sorter from reordering them)."""
    from strapcal.cli import montecarlo  # noqa: F401

    # isort: split
    from strapcal.cli import budget, codegen, render, segment  # noqa: F401


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every registered sub-command."""
    from strapcal.version import __version__

    _register_all()
    parser = argparse.ArgumentParser(
        prog="strapcal", description="Calibration of strapdown IMUs on a three-axis rate table."
    )
    parser.add_argument("--version", action="version", version=f"strapcal {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (help_text, configure, fn) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        configure(p)
        p.set_defaults(handler=fn)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the `strapcal` console script."""
    args = build_parser().parse_args(argv)
    try:
        return args.handler(args)
    except BrokenPipeError:
        # The reader of our output went away (strapcal plan … | head): not an error.
        sys.stderr.close()
        return 0
    except StrapcalError as err:
        sys.stderr.write(f"strapcal: {err}\n")
        return 1
    except KeyboardInterrupt:
        sys.stderr.write("strapcal: interrupted\n")
        return 1


if __name__ == "__main__":
    sys.exit(main())
