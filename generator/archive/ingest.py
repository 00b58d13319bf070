"""Read and check everything one `archive add` stores, before the database is touched.

The results file goes through `strapcal.results.read.load_results` (schema and
whatever seal it checks); the bytes stored are the bytes that were checked.
A certificate must be a PDF, a DCC well-formed XML (no DOCTYPE), a service file
and raw files must have the SHA-256 the results file recorded for them.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import os
import re
from dataclasses import dataclass
from pathlib import Path

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.results import Results
from strapcal.results.read import load_results, parse_safe
from strapcal.results.seal import seal_problem

_DECLARATION = re.compile(rb"<!\s*(DOCTYPE|ENTITY)", re.IGNORECASE)


@dataclass(frozen=True)
class StoredFile:
    """A file to store: its kind, name (as given), bytes and SHA-256 (hex)."""

    kind: str
    name: str
    data: bytes
    sha256: str


@dataclass(frozen=True)
class RawRef:
    """A raw file of the run by its recorded hash; `data` None: hash only."""

    path: str
    sha256: str
    data: bytes | None


@dataclass(frozen=True)
class Incoming:
    """One checked calibration ready to store."""

    results: Results
    results_file: StoredFile
    test_date: dt.date
    issue_date: dt.date | None
    documents: tuple[StoredFile, ...]
    raw: tuple[RawRef, ...]


def sha256(data: bytes) -> str:
    """SHA-256 (hex) of `data`."""
    return hashlib.sha256(data).hexdigest()


def _read(path: str | os.PathLike[str], what: str) -> bytes:
    try:
        return Path(path).read_bytes()
    except OSError as exc:
        raise StrapcalError(str(path), "", f"cannot read the {what}: {exc.strerror}") from None


def parse_date(text: str, name: str, where: str) -> dt.date:
    """An ISO 8601 calendar date (YYYY-MM-DD); StrapcalError naming `name`/`where`."""
    try:
        return dt.date.fromisoformat(text.strip())
    except ValueError:
        raise StrapcalError(name, where, f"{text!r} is not a date (YYYY-MM-DD)") from None


def _check_dcc(data: bytes, name: str) -> None:
    found = _DECLARATION.search(data)
    if found:
        line = data.count(b"\n", 0, found.start()) + 1
        raise StrapcalError(name, f"line {line}", "DOCTYPE is not allowed in a DCC")
    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False)
    try:
        etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        raise StrapcalError(name, f"line {exc.lineno}", f"not well-formed XML: {exc.msg}") from None


def _stored(kind: str, path: str | os.PathLike[str], what: str) -> StoredFile:
    data = _read(path, what)
    return StoredFile(kind, str(path), data, sha256(data))


def _raw(results: Results, raw_dir: str | os.PathLike[str] | None) -> tuple[RawRef, ...]:
    refs = []
    for fh in results.header.raw_files:
        data = None
        if raw_dir is not None:
            path = Path(raw_dir) / fh.path
            data = _read(path, "raw file")
            if sha256(data) != fh.sha256:
                raise StrapcalError(
                    str(path), "", f"SHA-256 differs from the results file's {fh.sha256}"
                )
        refs.append(RawRef(fh.path, fh.sha256, data))
    return tuple(refs)


def prepare(
    results_path: str | os.PathLike[str],
    certificate: str | os.PathLike[str] | None = None,
    dcc: str | os.PathLike[str] | None = None,
    service: str | os.PathLike[str] | None = None,
    raw_dir: str | os.PathLike[str] | None = None,
    test_date: str | None = None,
    issue_date: str | None = None,
) -> Incoming:
    """Read and check one calibration's files. `test_date` (YYYY-MM-DD) is used only
    when the results file records none; `issue_date` is the certificate's date."""
    name = str(results_path)
    data = _read(results_path, "results file")
    # A file edited after strapcal wrote it is not archived: the archive is the record.
    sealed = seal_problem(parse_safe(data, name))
    if sealed is not None:
        raise StrapcalError(name, "seal", f"refused: {sealed}")
    results = load_results(results_path)
    # a file sealed again after an edit that no output can show (a unit unknown for its
    # parameter, coefficients and covariance of other sizes than the features): protocol
    # and codegen refuse it even with --accept-edited, so the record must too
    from strapcal.results.structure import structure_problems

    broken = structure_problems(results)
    if broken:
        more = f" (and {len(broken) - 3} more)" if len(broken) > 3 else ""
        raise StrapcalError(name, "", "refused: " + "; ".join(broken[:3]) + more)
    if _read(results_path, "results file") != data:
        raise StrapcalError(name, "", "the file changed while it was being archived")
    if results.header.test_date:
        date = parse_date(results.header.test_date, name, "header test-date")
    elif test_date:
        date = parse_date(test_date, "--test-date", "")
    else:
        raise StrapcalError(name, "header", "records no date of test; give --test-date")
    docs = []
    if certificate is not None:
        cert = _stored("certificate", certificate, "certificate")
        if not cert.data.startswith(b"%PDF-"):
            raise StrapcalError(cert.name, "", "a certificate must be a PDF file")
        docs.append(cert)
    if dcc is not None:
        xml = _stored("dcc", dcc, "DCC")
        _check_dcc(xml.data, xml.name)
        docs.append(xml)
    if service is not None:
        sf = _stored("service", service, "service file")
        if sf.sha256 != results.header.service_file.sha256:
            raise StrapcalError(
                sf.name, "", "SHA-256 differs from the service file the results record"
            )
        docs.append(sf)
    issued = parse_date(issue_date, "--issue-date", "") if issue_date else None
    return Incoming(
        results,
        StoredFile("results", name, data, sha256(data)),
        date,
        issued,
        tuple(docs),
        _raw(results, raw_dir),
    )
