"""Sub-commands `protocol`, `sign`, `verify` and `docs` (registered with `cli.command`).

Passphrases come from STRAPCAL_SIGN_PASSPHRASE or a prompt (signing.read_passphrase),
never from the command line, and are never printed.
"""

from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path

from strapcal.cli.command import command


def _signer_options(p: argparse.ArgumentParser, default_label: str) -> None:
    p.add_argument("--signer-label", default=default_label, help="role shown in the stamp")
    p.add_argument("--reason", default="Calibration protocol approved", help="signature reason")
    p.add_argument("--location", default="", help="signature location")
    p.add_argument("--field", help="signature field name (default signature-N)")
    p.add_argument(
        "--time",
        help="signing time, ISO 8601 (default SOURCE_DATE_EPOCH, else the protocol's date)",
    )


def _accept_edited(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--accept-edited",
        action="store_true",
        help="render a results file whose seal or values disagree, marked EDITED",
    )


def _trust(args: argparse.Namespace, out: Path, inputs: list) -> None:
    """Set the results check for --accept-edited; refuse an output that is an input."""
    from strapcal.readers.confine import refuse_own_input
    from strapcal.results.trust import accept_edited

    accept_edited(getattr(args, "accept_edited", False))
    refuse_own_input(out, inputs)


def _protocol_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("results", help="the results file (XML)")
    p.add_argument("--out", required=True, help="the PDF to write")
    p.add_argument("--lang", choices=("ru", "en"), help="language (default: the service file's)")
    p.add_argument("--code", help="folder of generated code to hash into the traceability section")
    p.add_argument("--sign", metavar="KEY.p12", help="sign with this PKCS#12 key (engineer)")
    _accept_edited(p)
    _signer_options(p, "Calibration engineer")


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
        args.time,
    )


@command("protocol", "render the calibration protocol (PDF) from a results file", _protocol_args)
def _protocol(args: argparse.Namespace) -> int:
    out = Path(args.out)
    _trust(args, out, [args.results])
    from strapcal.render.protocol.document import write_protocol
    from strapcal.render.protocol.sign import sign_protocol

    code = Path(args.code) if args.code else None
    if not args.sign:
        write_protocol(Path(args.results), out, args.lang, code)
        print(f"protocol: {out}")
        return 0
    req = _request(args, args.sign)  # ask before the render, not after it
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=out.parent, prefix=f".{out.name}.", suffix=".unsigned.pdf")
    os.close(fd)
    try:
        write_protocol(Path(args.results), Path(tmp), args.lang, code)
        field = sign_protocol(Path(tmp), out, req)
    finally:
        os.unlink(tmp)
    print(f"protocol: {out} (signed, field {field})")
    return 0


def _sign_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("pdf", help="the protocol PDF (signed or not)")
    p.add_argument("--key", required=True, metavar="KEY.p12", help="PKCS#12 key of the signer")
    p.add_argument("--out", required=True, help="the signed PDF to write (may be the input)")
    _signer_options(p, "QA")


@command("sign", "add a signature to a protocol (incremental: earlier ones stay valid)", _sign_args)
def _sign(args: argparse.Namespace) -> int:
    from strapcal.render.protocol.sign import sign_protocol

    field = sign_protocol(Path(args.pdf), Path(args.out), _request(args, args.key))
    print(f"signed: {args.out} (field {field})")
    return 0


def _verify_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("pdf", help="the signed PDF")
    p.add_argument(
        "--trust",
        required=True,
        action="append",
        metavar="CERT.pem",
        help="trusted CA certificate (repeatable)",
    )


@command("verify", "check every signature of a PDF: integrity and trust", _verify_args)
def _verify(args: argparse.Namespace) -> int:
    from strapcal.render.protocol.sign import verify_protocol

    reports = verify_protocol(Path(args.pdf), [Path(t) for t in args.trust])
    if not reports:
        print(f"{args.pdf}: no signatures")
        return 1
    for r in reports:
        when = r.signing_time.isoformat() if r.signing_time else "unknown"
        print(
            f"{r.field_name}: signer {r.signer_cn!r}, time {when}, "
            f"integrity {'ok' if r.intact and r.valid else 'FAILED'}, "
            f"trust {'ok' if r.trusted else 'FAILED'}, covers {r.coverage}"
            + ("" if r.ok else f" — {r.reason}")
        )
    ok = all(r.ok for r in reports)
    print("all signatures valid" if ok else "verification FAILED")
    return 0 if ok else 1


def _docs_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("input", help="a results file or a service file (XML)")
    p.add_argument("--out", required=True, help="folder for the .typ sections and docs.pdf")
    p.add_argument("--lang", choices=("ru", "en"), help="language (default: the file's)")
    p.add_argument("--templates", help="folder of templates overriding the bundled ones")
    _accept_edited(p)


@command("docs", "documentation sections (Typst and PDF): model, parameters, stand", _docs_args)
def _docs(args: argparse.Namespace) -> int:
    from strapcal.render.docs.document import write_docs

    _trust(args, Path(args.out), [args.input])
    paths = write_docs(
        Path(args.input),
        Path(args.out),
        args.lang,
        Path(args.templates) if args.templates else None,
    )
    for path in paths:
        print(f"wrote {path}")
    return 0
