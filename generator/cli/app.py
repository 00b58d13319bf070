"""The `strapcal` command line: one sub-command per job.

The parser is built from the table below (name, help line, argument specs, and the
"module:function" that runs the command); a command's module is imported only when
it runs. Exit codes: 0 success, 1 a user error (one paragraph on stderr, no
traceback), 2 a usage error (argparse's own).
"""

from __future__ import annotations

import argparse
import os
import signal
import sys

from strapcal.cli.command import COMMANDS, arg, lazy
from strapcal.errors import StrapcalError, printable

SERVICE = arg("service", help="the service file (XML)")
RESULTS = arg("results", help="the results file (XML)")
DATA = arg("--data", required=True, help="directory of the raw files")
TRUTH = arg("--truth", required=True, help="the truth file (XML)")
QUIET = arg("--quiet", action="store_true", help="no progress bar")
SEED = arg("--seed", type=int, default=1)
FAULT_HELP = "inject faults: bad-checksum=N, drop=N, truncate=BYTES, nan=N (repeatable)"
FAULT = arg("--fault", action="append", default=[], metavar="KIND=N", help=FAULT_HELP)
FOLLOW = arg(
    "--follow-symlinks", action="store_true", help="allow raw files linked from outside --data"
)
ACCEPT_EDITED = arg(
    "--accept-edited",
    action="store_true",
    help="use a results file whose seal or values disagree; the output is marked EDITED",
)


def _signer(default_label: str) -> tuple:
    """The signature options shared by `protocol --sign` and `sign`."""
    return (
        arg("--signer-label", default=default_label, help="role shown in the stamp"),
        arg("--reason", default="Calibration protocol approved", help="signature reason"),
        arg("--location", default="", help="signature location"),
        arg("--field", help="signature field name (default signature-N)"),
        arg(
            "--tsa",
            metavar="URL",
            help="RFC 3161 time stamping authority: embed its timestamp (PAdES B-T)",
        ),
    )


def _table() -> None:
    """The bundled commands, in the order of the chain (the order `--help` lists)."""
    chain = "strapcal.cli.chain"
    lazy(
        "validate",
        "check a service file against the schema and its semantics",
        f"{chain}:validate",
        SERVICE,
    )
    lazy(
        "inspect",
        "table of positions, samples and data quality",
        f"{chain}:inspect",
        SERVICE,
        DATA,
        FOLLOW,
        arg("--plot", metavar="FILE.png", help="draw a continuous log with its sections (PNG)"),
    )
    lazy(
        "plan",
        "the test plan as the stand's program (CSV or XML)",
        f"{chain}:plan",
        SERVICE,
        arg("--format", choices=("csv", "xml"), default="csv"),
        arg("--out", help="file to write (default: standard output)"),
    )
    lazy(
        "simulate",
        "write raw files in the device's format from a truth file",
        f"{chain}:simulate",
        SERVICE,
        TRUTH,
        arg("--out", required=True, help="directory for the raw files"),
        SEED,
        FAULT,
        arg("--force", action="store_true", help="write into a folder that is not empty"),
    )
    lazy(
        "calibrate",
        "fit K by regression over all samples; write the results file",
        f"{chain}:calibrate",
        SERVICE,
        DATA,
        arg("--out", required=True, help="directory for the results file"),
        QUIET,
        arg(
            "--allow-incomplete",
            action="store_true",
            help="calibrate incomplete positions; each is a warning in the results",
        ),
        FOLLOW,
    )
    lazy(
        "demo",
        "run the whole chain on a bundled example",
        f"{chain}:demo",
        arg("--example", default="bib", help="bundled example: bib, bdus-d, bdus-v"),
        arg("--out", default="demo-out", help="working folder (default demo-out)"),
        arg("--data", help="raw data directory (default: simulate into the folder)"),
        arg("--quiet", action="store_true"),
    )
    lazy(
        "montecarlo",
        "simulated calibrations: spread of the estimates against the predicted σ",
        "strapcal.cli.montecarlo:montecarlo_command",
        SERVICE,
        TRUTH,
        arg("--runs", type=int, default=100, help="simulated calibrations (default 100)"),
        SEED,
        arg("--jobs", type=int, default=None, help="processes (default: all cores)"),
        arg("--out", help="also write the table as CSV to this file"),
        QUIET,
    )
    lazy(
        "budget",
        "error budget of the plan and the stand requirements (no data needed)",
        "strapcal.cli.budget:budget_command",
        SERVICE,
        arg("--format", choices=("text", "csv"), default="text"),
    )
    lazy(
        "codegen",
        "generate C or Ada code that applies the calibration on board",
        "strapcal.cli.codegen:codegen_command",
        arg("results", metavar="FILE", help="the results file (with --routine: the service file)"),
        arg("--lang", required=True, choices=("c", "ada"), help="target language"),
        arg("--out", required=True, help="directory for the generated sources"),
        arg(
            "--float32",
            action="store_true",
            help="32-bit floating point instead of 64-bit (double)",
        ),
        arg("--routine", action="store_true", help="the device type's apply routine only"),
        arg("--table", action="store_true", help="the unit's calibration table only"),
        arg("--service", help="the service file: routine and table (table only with --table)"),
        arg("--baked", action="store_true", help="one file with the unit's numbers (default)"),
        ACCEPT_EDITED,
    )
    render = "strapcal.cli.render"
    lazy(
        "protocol",
        "render the calibration protocol (PDF) from a results file",
        f"{render}:protocol_command",
        RESULTS,
        arg("--out", required=True, help="the PDF to write"),
        arg("--lang", choices=("ru", "en"), help="language (default: the service file's)"),
        arg("--code", help="folder of generated code to hash into the traceability section"),
        arg("--sign", metavar="KEY.p12", help="sign with this PKCS#12 key (engineer)"),
        ACCEPT_EDITED,
        *_signer("Calibration engineer"),
    )
    lazy(
        "sign",
        "add a signature to a protocol (incremental: earlier ones stay valid)",
        f"{render}:sign_command",
        arg("pdf", help="the protocol PDF (signed or not)"),
        arg("--key", required=True, metavar="KEY.p12", help="PKCS#12 key of the signer"),
        arg("--out", required=True, help="the signed PDF to write (may be the input)"),
        *_signer("QA"),
    )
    lazy(
        "verify",
        "check every signature of a PDF: integrity, trust, key usage, validity at its time, order",
        f"{render}:verify_command",
        arg("pdf", help="the signed PDF"),
        arg(
            "--trust",
            required=True,
            action="append",
            metavar="CERT.pem",
            help="trusted CA certificate (repeatable; the TSA's CA too for a timestamp)",
        ),
        arg(
            "--crl",
            action="append",
            default=[],
            metavar="LIST.crl",
            help="revocation list (repeatable)",
        ),
    )
    lazy(
        "docs",
        "documentation sections (Typst and PDF): model, parameters, stand",
        f"{render}:docs_command",
        arg("input", help="a results file or a service file (XML)"),
        arg("--out", required=True, help="folder for the .typ sections and docs.pdf"),
        arg("--lang", choices=("ru", "en"), help="language (default: the file's)"),
        arg("--templates", help="folder of templates overriding the bundled ones"),
        ACCEPT_EDITED,
    )
    lazy(
        "cache",
        "fill the derivation cache ahead of time, or show where it lives",
        "strapcal.cli.cache:cache_command",
        arg("--warm", metavar="SERVICE", help="derive every model this service file needs"),
    )


def _register_all() -> None:
    """Register the sub-commands: the table, then the modules that register their own
    with `strapcal.cli.command.command` (one import line per module; they are imported
    at start, so their top-level imports must stay light)."""
    _table()
    from strapcal.cli import archive, segment  # noqa: F401


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every registered sub-command."""
    from strapcal.version import __version__

    _register_all()
    parser = argparse.ArgumentParser(
        prog="strapcal", description="Calibration of strapdown IMUs on a three-axis rate table."
    )
    parser.add_argument("--version", action="version", version=f"strapcal {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for entry in COMMANDS.values():
        entry.add_to(sub)
    return parser


def _terminate(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


def main(argv: list[str] | None = None) -> int:
    """Entry point of the `strapcal` console script."""
    args = build_parser().parse_args(argv)
    # SIGTERM unwinds like Ctrl-C, so half-written temporary files are removed.
    signal.signal(signal.SIGTERM, _terminate)
    try:
        return args.command_entry.run(args)
    except BrokenPipeError:
        # The reader of our output went away (strapcal plan … | head): not an error.
        sys.stderr.close()
        return 0
    except StrapcalError as err:
        from strapcal.cli.data_paths import in_data_folder

        sys.stderr.write(f"strapcal: {printable(str(in_data_folder(err, args)))}\n")
        return 1
    except KeyboardInterrupt:
        sys.stderr.write("strapcal: interrupted\n")
        return 1
    except Exception as err:  # a bug: one clear line, the traceback only on request
        from strapcal.cli.out_paths import os_error

        user = os_error(err, args) if isinstance(err, OSError) else None
        if user is not None:  # a file the system refused (disk full, read-only): no bug
            sys.stderr.write(f"strapcal: {printable(str(user))}\n")
            return 1
        if os.environ.get("STRAPCAL_DEBUG"):
            raise
        sys.stderr.write(
            f"strapcal: internal error in '{args.command}': {type(err).__name__}: "
            f"{printable(str(err))} (a bug: please report it with the command and its "
            "inputs; STRAPCAL_DEBUG=1 shows the traceback)\n"
        )
        return 70  # EX_SOFTWARE


if __name__ == "__main__":
    sys.exit(main())
