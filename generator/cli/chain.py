"""The handlers of the chain's commands: validate, inspect, plan, simulate, calibrate,
demo (their names, help lines and arguments are in `strapcal.cli.app`). Each imports
its stage only when it runs.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from strapcal.errors import StrapcalError


def validate(args: argparse.Namespace) -> int:
    """`strapcal validate SERVICE`: one line naming the device and the plan."""
    from strapcal.service.loader import load_service_file

    sf = load_service_file(args.service)
    print(
        f"{args.service}: valid — device {sf.device.id} ({sf.device.type}, serial "
        f"{sf.device.serial}), {len(sf.device.channels)} channels, "
        f"{len(sf.plan.positions)} positions"
    )
    return 0


def inspect(args: argparse.Namespace) -> int:
    """`strapcal inspect SERVICE --data DIR`: the quality table, then every limit broken."""
    from strapcal.cli.data_paths import in_data_folder
    from strapcal.cli.inspect_table import quality_table
    from strapcal.readers import read_data, scan
    from strapcal.service import QualityLimits
    from strapcal.service.loader import load_service_file

    if args.plot:
        from strapcal.cli.segment_plot import check_plot_path

        check_plot_path(args.plot, [args.service])
    sf = load_service_file(args.service)
    if args.plot:
        from strapcal.cli.inspect_plot import require_ranges

        require_ranges(sf, args.plot)
    # Incomplete positions are shown in the table first, then reported below.
    raw = read_data(sf, args.data, allow_incomplete=True, follow_symlinks=args.follow_symlinks)
    # Show every position first, then judge them against the service file's limits.
    anything = QualityLimits(1.0, 2**62, 1.0, 0.0, 1.0, max_saturated_fraction=1.0)
    print(quality_table(scan(raw, anything)))
    problems = []
    raw.allow_incomplete = False
    for pos in raw.positions:
        try:
            raw.check(pos.quality)
        except StrapcalError as err:
            problems.append(str(in_data_folder(err, args)))
    if args.plot:  # drawn whatever the limits say: the picture helps to see why
        from strapcal.cli.inspect_plot import draw_kept

        draw_kept(sf, args.data, args.plot, args.follow_symlinks)
    for text in problems:
        sys.stderr.write(f"strapcal: {text}\n")
    return 1 if problems else 0


def plan(args: argparse.Namespace) -> int:
    """`strapcal plan SERVICE`: the stand's program as CSV or XML."""
    from strapcal.service.loader import load_service_file
    from strapcal.service.program import write_program_csv, write_program_xml

    sf = load_service_file(args.service)
    write = write_program_csv if args.format == "csv" else write_program_xml
    if args.out:
        from strapcal.atomic import atomic_text
        from strapcal.cli.out_paths import file_out
        from strapcal.readers.confine import refuse_own_input

        refuse_own_input(args.out, [args.service], "program")
        file_out(args.out, (b"step,name,", b"<stand-program"), "stand program")

        with atomic_text(args.out) as fh:
            write(sf, fh)
    else:
        write(sf, sys.stdout)
    return 0


def simulate(args: argparse.Namespace) -> int:
    """`strapcal simulate`: raw files in the device's format from a truth file."""
    from strapcal.cli.faults import parse_faults
    from strapcal.service.handheld_check import refuse_handheld
    from strapcal.service.loader import load_service_file
    from strapcal.simulate.files import simulate as write_raw
    from strapcal.simulate.truth import load_truth

    sf = load_service_file(args.service)
    refuse_handheld(sf, "`simulate` from a truth file (a stand's table positions)")
    truth = load_truth(args.truth, sf)
    faults = parse_faults(args.fault, args.seed)
    files = write_raw(sf, truth, args.out, args.seed, faults, force=args.force)
    print(f"wrote {len(files)} raw file(s) to {args.out}")
    return 0


def calibrate(args: argparse.Namespace) -> int:
    """`strapcal calibrate`: the results file of a run."""
    from strapcal.analysis.pipeline import calibrate_to_file
    from strapcal.cli.out_paths import RESULTS, file_out, folder_out
    from strapcal.model.shipped import install_shipped

    folder_out(args.out)  # before the fit, not after it
    file_out(Path(args.out) / "results.xml", RESULTS, "results file")
    install_shipped()  # the bundled examples' products, checked against the package's list
    path = calibrate_to_file(
        args.service,
        args.data,
        args.out,
        quiet=args.quiet,
        allow_incomplete=args.allow_incomplete,
        follow_symlinks=args.follow_symlinks,
    )
    print(f"results: {path}")
    return 0


def demo(args: argparse.Namespace) -> int:
    """`strapcal demo`: the whole chain on a bundled example."""
    from strapcal.cli.demo import run_demo
    from strapcal.model.shipped import install_shipped

    install_shipped()
    for line in run_demo(args.example, Path(args.out), args.data, quiet=args.quiet):
        print(line)
    return 0
