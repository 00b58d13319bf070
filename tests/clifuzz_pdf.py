"""Fuzz cases for `strapcal verify`: a protocol signed once with a throw-away key,
then the signed PDF or the trusted CA certificate mutated byte-wise (truncated, bits
flipped, garbage of the right size, emptied, CRLF, a BOM)."""

from __future__ import annotations

import datetime as dt
import os
import shutil
from pathlib import Path

import numpy as np
from clifuzz_mutate import BYTES
from clifuzz_run import Outcome, _snapshot, judge, run

_SOURCE = """#import "lib.typ": *
#show: protocol.with(title: [Protocol], device-type: [BINS], serial: [1])
Text.
#approval-block(((role: [Engineer], name: [Ivanov], date: [2025-03-04]),))
"""


def signed(folder: Path) -> tuple[Path, Path]:
    """(signed PDF, CA certificate PEM) made once in `folder`."""
    from strapcal.render.signing import make_demo_identity, sign_pdf
    from strapcal.render.signing.clock import TEST_CLOCK_ENV
    from strapcal.render.typst.compile import compile_pdf, signature_boxes

    pdf, out = folder / "protocol.pdf", folder / "signed.pdf"
    if out.exists():
        return out, folder / "ca.pem"
    t0 = dt.datetime(2025, 3, 4, 9, 30, tzinfo=dt.UTC)
    folder.mkdir(parents=True, exist_ok=True)
    pdf.write_bytes(compile_pdf(_SOURCE, date=t0))
    box = signature_boxes(_SOURCE, date=t0)[0]
    p12, ca = make_demo_identity(folder / "ids", "Engineer", passphrase=b"fuzz")
    old = os.environ.get(TEST_CLOCK_ENV)
    os.environ[TEST_CLOCK_ENV] = t0.isoformat()
    try:
        sign_pdf(
            pdf,
            out,
            p12,
            b"fuzz",
            "engineer",
            "Calibration",
            "Moscow",
            "Engineer",
            box=box.box,
            page=box.page,
        )
    finally:
        if old is None:
            os.environ.pop(TEST_CLOCK_ENV, None)
        else:
            os.environ[TEST_CLOCK_ENV] = old
    shutil.copy(ca, folder / "ca.pem")
    return out, folder / "ca.pem"


def verify_case(base: Path, folder: Path, target: str, kind: str, seed: int) -> Outcome | None:
    """`verify` on a copy of the signed PDF with the PDF or the CA mutated; judged."""
    pdf, ca = signed(base)
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    p, c = folder / "signed.pdf", folder / "ca.pem"
    shutil.copy(pdf, p)
    shutil.copy(ca, c)
    path = p if target == "pdf" else c
    rng = np.random.default_rng([34, seed, len(kind), len(target)])
    data = path.read_bytes()
    new = BYTES[kind](data, rng)
    if new is None or new == data:
        return None
    path.write_bytes(new)
    before = _snapshot(folder)
    o = run(["verify", str(p), "--trust", str(c)], folder, 300)
    judge(o, [p, c], folder, before)
    if o.code == 1 and not o.stderr and "FAILED" in o.stdout or "no signatures" in o.stdout:
        o.problems = [x for x in o.problems if not x.startswith("exit 1 without")]
    return o
