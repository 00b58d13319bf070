"""The archive commands: `archive add`, `archive verify`, `history`, `fleet`, `due`.

Every command takes `--archive PATH|URL` (default $STRAPCAL_ARCHIVE, else
./strapcal-archive.sqlite). Recalibration interval: the one recorded by
`archive add --interval DAYS`, else `--interval` of the query, else 365 days.
"""

from __future__ import annotations

import argparse
import datetime as dt
from pathlib import Path

from strapcal.cli.command import command
from strapcal.errors import StrapcalError


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--archive",
        help="archive file or URL (default $STRAPCAL_ARCHIVE, else ./strapcal-archive.sqlite)",
    )


def _interval(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--interval",
        type=int,
        default=None,
        metavar="DAYS",
        help="recalibration interval where add recorded none (default 365)",
    )


def _open(args: argparse.Namespace, create: bool = False):
    from strapcal.archive import DEFAULT_INTERVAL_DAYS, open

    interval = getattr(args, "interval", None) or DEFAULT_INTERVAL_DAYS
    if interval <= 0:
        raise StrapcalError("--interval", "", f"must be a positive number of days, not {interval}")
    return open(args.archive, create=create, default_interval_days=interval)


def _archive_args(p: argparse.ArgumentParser) -> None:
    sub = p.add_subparsers(dest="archive_command", required=True, metavar="ACTION")
    add = sub.add_parser("add", help="store a results file with its certificate and DCC")
    _common(add)
    add.add_argument("results", help="the results file (XML)")
    add.add_argument("--certificate", help="the (signed) certificate PDF")
    add.add_argument("--dcc", help="the digital calibration certificate (XML)")
    add.add_argument("--service", help="the service file (must match the results' hash)")
    add.add_argument("--raw", help="folder of the raw files: store them too (hashes checked)")
    add.add_argument("--interval", type=int, metavar="DAYS", help="recalibration interval")
    add.add_argument("--test-date", help="YYYY-MM-DD, only if the results record none")
    add.add_argument("--issue-date", help="YYYY-MM-DD, the certificate's date of issue")
    ver = sub.add_parser("verify", help="check every hash, record and (with --trust) signature")
    _common(ver)
    ver.add_argument(
        "--trust", action="append", default=[], metavar="PEM", help="trusted certificate"
    )


@command("archive", "the calibration archive: add a calibration, verify the archive", _archive_args)
def _archive(args: argparse.Namespace) -> int:
    if args.archive_command == "add":
        from strapcal.archive.ingest import prepare

        # Read and check every file before the archive is opened (or created).
        incoming = prepare(
            args.results, args.certificate, args.dcc, args.service, args.raw, args.test_date,
            args.issue_date,
        )  # fmt: skip
        with _open(args, create=True) as archive:
            out = archive.store(incoming, args.interval)
        what = "archived as" if out.new else "already archived as"
        docs = ", ".join(f"{k} (amendment)" if k in out.amended else k for k in out.stored)
        print(f"{args.results}: {what} calibration {out.calibration_id}"
              + (f"; stored {docs}" if docs else ""))  # fmt: skip
        return 0
    from strapcal.archive.report import verify_text
    from strapcal.archive.verify import verify

    with _open(args) as archive:
        report = verify(archive, [Path(t) for t in args.trust])
    print("\n".join(verify_text(report)))
    return 1 if report.problems else 0


def _history_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("serial", help="the unit's serial number")
    p.add_argument("--type", help="device type, when the serial exists in several")
    p.add_argument("--plots", metavar="DIR", help="write one PNG per parameter into DIR")
    p.add_argument("--channel", action="append", help="only this channel (repeatable)")
    p.add_argument("--parameter", action="append", help="only this parameter (repeatable)")
    _common(p)
    _interval(p)


@command("history", "every calibration of a unit, drift per year, outlook", _history_args)
def _history(args: argparse.Namespace) -> int:
    from strapcal.archive.drift import drifts
    from strapcal.archive.records import select_parameters
    from strapcal.archive.report import history_text

    with _open(args) as archive:
        records = archive.history(args.serial, args.type)
    if not records:
        raise StrapcalError(archive.label, f"serial {args.serial}", "no calibration archived")
    records = [select_parameters(r, args.channel, args.parameter) for r in records]
    if not records[-1].parameters:
        raise StrapcalError(archive.label, f"serial {args.serial}", "no parameter matches")
    found = drifts(records)
    print("\n".join(history_text(records, found)))
    if args.plots:
        from strapcal.archive.plots import history_plots

        files = history_plots(records, found, Path(args.plots))
        print(f"wrote {len(files)} plot(s) to {args.plots}")
    return 0


def _fleet_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("type", help="the device type")
    p.add_argument("--plots", metavar="DIR", help="write one histogram PNG per parameter")
    _common(p)


@command("fleet", "population statistics of a device type; outlying units", _fleet_args)
def _fleet(args: argparse.Namespace) -> int:
    from strapcal.archive.fleet import populations
    from strapcal.archive.report import fleet_text

    with _open(args) as archive:
        latest = archive.latest(args.type)
        if not latest:
            raise StrapcalError(
                archive.label, f"type {args.type!r}", f"none archived; types: {archive.types()}"
            )
    pops = populations(latest)
    print("\n".join(fleet_text(args.type, len(latest), pops)))
    if args.plots:
        from strapcal.archive.plots import fleet_plots

        files = fleet_plots(pops, Path(args.plots))
        print(f"wrote {len(files)} plot(s) to {args.plots}")
    return 0


def _due_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--within", type=int, default=30, metavar="DAYS", help="default 30")
    p.add_argument("--on", help="reference date YYYY-MM-DD (default: today, UTC)")
    p.add_argument("--type", help="only this device type")
    _common(p)
    _interval(p)


@command("due", "units whose calibration falls due", _due_args)
def _due(args: argparse.Namespace) -> int:
    from strapcal.archive.due import due_units
    from strapcal.archive.ingest import parse_date
    from strapcal.archive.report import due_text

    on = parse_date(args.on, "--on", "") if args.on else dt.datetime.now(dt.UTC).date()
    if args.within < 0:
        raise StrapcalError("--within", "", f"must be zero or more days, not {args.within}")
    with _open(args) as archive:
        units = due_units(archive.latest(args.type), on, args.within)
    print("\n".join(due_text(units, str(on), args.within)))
    return 0
