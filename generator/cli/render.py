"""Sub-commands `protocol`, `sign`, `verify` and `docs` (listed in `strapcal.cli.app`).

Passphrases come from STRAPCAL_SIGN_PASSPHRASE or a prompt (signing.read_passphrase),
never from the command line, and are never printed.
"""

from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path
from typing import Any


def _request(args: argparse.Namespace, p12: str):
    from strapcal.render.protocol.sign import SignRequest
    from strapcal.render.signing import read_passphrase

    return SignRequest(
        Path(p12),
        read_passphrase(),
        args.signer_label,
        args.reason,
        args.location,
        args.field,
        args.tsa,
    )


def _signed_line(outcome) -> str:
    """What the signature recorded: field, the clock's time and the TSA's, if any."""
    line = f"field {outcome.field_name}, signed {outcome.signing_time.isoformat()}"
    if outcome.timestamp is not None:
        line += f", timestamp {outcome.timestamp.isoformat()} from {outcome.tsa_url}"
    return line


def _trust(args: argparse.Namespace, out: Path, inputs: list) -> None:
    """Set the results check for --accept-edited; refuse an output that is an input."""
    from strapcal.readers.confine import refuse_own_input
    from strapcal.results.trust import accept_edited

    accept_edited(getattr(args, "accept_edited", False))
    refuse_own_input(out, inputs)


def protocol_command(args: argparse.Namespace) -> int:
    """`strapcal protocol`: render (and optionally sign) the PDF, and write the DCC."""
    from strapcal.atomic import write_bytes
    from strapcal.cli.out_paths import DCC, PDF, file_out
    from strapcal.render.protocol.document import dcc_path, render_protocol, write_protocol

    out = Path(args.out)
    code = Path(args.code) if args.code else None
    _trust(args, out, [args.results])
    file_out(out, PDF, "PDF")
    file_out(dcc_path(out), DCC, "Digital Calibration Certificate")
    if not args.sign:
        rendered = write_protocol(Path(args.results), out, args.lang, code)
        print(f"protocol: {out}")
        if rendered.dcc is not None:
            print(f"digital calibration certificate: {dcc_path(out)}")
        return 0
    from strapcal.render.protocol.sign import sign_protocol  # pyHanko only when signing

    req = _request(args, args.sign)  # ask before the render, not after it
    rendered = render_protocol(Path(args.results), args.lang, code)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=out.parent, prefix=f".{out.name}.", suffix=".unsigned.pdf")
    os.close(fd)
    try:
        Path(tmp).write_bytes(rendered.pdf)
        outcome = sign_protocol(Path(tmp), out, req)
    finally:
        os.unlink(tmp)
    print(f"protocol: {out} (signed, {_signed_line(outcome)})")
    if rendered.dcc is not None:
        write_bytes(dcc_path(out), rendered.dcc)
        print(f"digital calibration certificate: {dcc_path(out)}")
    return 0


def sign_command(args: argparse.Namespace) -> int:
    """`strapcal sign`: add a signature to a PDF."""
    from strapcal.cli.out_paths import PDF, file_out
    from strapcal.render.protocol.sign import sign_protocol

    file_out(args.out, PDF, "PDF")
    outcome = sign_protocol(Path(args.pdf), Path(args.out), _request(args, args.key))
    print(f"signed: {args.out} ({_signed_line(outcome)})")
    return 0


def verify_command(args: argparse.Namespace) -> int:
    """`strapcal verify`: one line per signature, then the verdict."""
    from strapcal.render.protocol.sign import verify_protocol

    reports = verify_protocol(
        Path(args.pdf), [Path(t) for t in args.trust], [Path(c) for c in args.crl]
    )
    if not reports:
        print(f"{args.pdf}: no signatures")
        return 1
    for r in reports:
        when = r.signing_time.isoformat() if r.signing_time else "unknown"
        stamp = f", timestamp {r.timestamp.isoformat()}" if r.timestamp else ", no timestamp"
        print(
            f"{r.field_name}: signer {r.signer_cn!r}, time {when}{stamp}, "
            f"integrity {'ok' if r.intact and r.valid else 'FAILED'}, "
            f"trust {'ok' if r.trusted else 'FAILED'}, covers {r.coverage}"
            + ("" if r.ok else f" — {r.reason}")
        )
    ok = all(r.ok for r in reports)
    print("all signatures valid" if ok else "verification FAILED")
    return 0 if ok else 1


def _service_requirements(service: Any) -> list[Any]:
    """The stand requirements `strapcal budget` prints, for `docs SERVICE` (no data)."""
    from strapcal.analysis.stand_requirements import service_requirements

    return service_requirements(service)


def docs_command(args: argparse.Namespace) -> int:
    """`strapcal docs`: the documentation sections."""
    from strapcal.cli.out_paths import folder_out
    from strapcal.render.docs.document import write_docs

    _trust(args, Path(args.out), [args.input])
    folder_out(args.out)
    paths = write_docs(
        Path(args.input),
        Path(args.out),
        args.lang,
        Path(args.templates) if args.templates else None,
        _service_requirements,
    )
    for path in paths:
        print(f"wrote {path}")
    return 0
