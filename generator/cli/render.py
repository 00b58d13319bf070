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
        "--tsa",
        metavar="URL",
        help="RFC 3161 time stamping authority: embed its timestamp (PAdES B-T)",
    )


def _protocol_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("results", help="the results file (XML)")
    p.add_argument("--out", required=True, help="the PDF to write")
    p.add_argument("--lang", choices=("ru", "en"), help="language (default: the service file's)")
    p.add_argument("--code", help="folder of generated code to hash into the traceability section")
    p.add_argument("--sign", metavar="KEY.p12", help="sign with this PKCS#12 key (engineer)")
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
        args.tsa,
    )


def _signed_line(outcome) -> str:
    """What the signature recorded: field, the clock's time and the TSA's, if any."""
    line = f"field {outcome.field_name}, signed {outcome.signing_time.isoformat()}"
    if outcome.timestamp is not None:
        line += f", timestamp {outcome.timestamp.isoformat()} from {outcome.tsa_url}"
    return line


@command("protocol", "render the calibration protocol (PDF) from a results file", _protocol_args)
def _protocol(args: argparse.Namespace) -> int:
    from strapcal.atomic import write_bytes
    from strapcal.render.protocol.document import dcc_path, render_protocol, write_protocol
    from strapcal.render.protocol.sign import sign_protocol

    out = Path(args.out)
    code = Path(args.code) if args.code else None
    if not args.sign:
        rendered = write_protocol(Path(args.results), out, args.lang, code)
        print(f"protocol: {out}")
        if rendered.dcc is not None:
            print(f"digital calibration certificate: {dcc_path(out)}")
        return 0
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


def _sign_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("pdf", help="the protocol PDF (signed or not)")
    p.add_argument("--key", required=True, metavar="KEY.p12", help="PKCS#12 key of the signer")
    p.add_argument("--out", required=True, help="the signed PDF to write (may be the input)")
    _signer_options(p, "QA")


@command("sign", "add a signature to a protocol (incremental: earlier ones stay valid)", _sign_args)
def _sign(args: argparse.Namespace) -> int:
    from strapcal.render.protocol.sign import sign_protocol

    outcome = sign_protocol(Path(args.pdf), Path(args.out), _request(args, args.key))
    print(f"signed: {args.out} ({_signed_line(outcome)})")
    return 0


def _verify_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("pdf", help="the signed PDF")
    p.add_argument(
        "--trust",
        required=True,
        action="append",
        metavar="CERT.pem",
        help="trusted CA certificate (repeatable; the TSA's CA too for a timestamp)",
    )
    p.add_argument(
        "--crl",
        action="append",
        default=[],
        metavar="LIST.crl",
        help="revocation list (repeatable)",
    )


@command(
    "verify",
    "check every signature of a PDF: integrity, trust, key usage, validity at its time, order",
    _verify_args,
)
def _verify(args: argparse.Namespace) -> int:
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


def _docs_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("input", help="a results file or a service file (XML)")
    p.add_argument("--out", required=True, help="folder for the .typ sections and docs.pdf")
    p.add_argument("--lang", choices=("ru", "en"), help="language (default: the file's)")
    p.add_argument("--templates", help="folder of templates overriding the bundled ones")


@command("docs", "documentation sections (Typst and PDF): model, parameters, stand", _docs_args)
def _docs(args: argparse.Namespace) -> int:
    from strapcal.render.docs.document import write_docs

    paths = write_docs(
        Path(args.input),
        Path(args.out),
        args.lang,
        Path(args.templates) if args.templates else None,
    )
    for path in paths:
        print(f"wrote {path}")
    return 0
