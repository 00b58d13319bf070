"""The calibration table of one unit: every unit-specific number the apply
routine of its device type reads, and its little-endian binary form.

Blob layout (all integers and reals little-endian; reals IEEE-754 of the
routine's scalar, `real_bytes` 8 or 4):

    offset  size  field
         0     4  magic "SCTB"
         4     2  format version (FORMAT_VERSION)
         6     1  real_bytes
         7     1  reserved, 0
         8    32  device-type hash (SHA-256 of the apply structure)
        40    32  SHA-256 of the results file
        72    32  serial (UTF-8, zero padded)
       104    32  date of the results (ASCII, zero padded)
       136  2×6   channels, unknowns, auxiliary, masks, K entries, reserved 0
       148     4  total length of the blob in bytes
       152     4  nonlinear rows (bit c: row c has a term above first power)
       156     M  usable (1 byte per mask of the type: the unit admits it),
                  zero padded to a multiple of 8
         …     …  the reals of REAL_FIELDS, in order, row-major
     end-4     4  CRC-32C of every byte before it

The routine checks the length, the CRC, the magic, the version, the scalar
width and the device-type hash, refuses non-finite reals and flags other than
0 / 1, and answers BAD_TABLE for any of them.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np
from strapcal.codegen.crc32c import crc32c
from strapcal.errors import StrapcalError
from strapcal.model.apply.limits import chi2_of_mask, isolation_weights, reading_limits
from strapcal.model.apply.reference import row_parts
from strapcal.model.apply.spec import ApplyModel
from strapcal.model.apply.structure import ApplyStructure, type_hash
from strapcal.service.features import parse_feature

MAGIC = b"SCTB"
FORMAT_VERSION = 1
HEADER_BYTES = 156
TEXT_BYTES = 32


@dataclass(frozen=True)
class TableId:
    """What identifies a unit's table: serial, SHA-256 (hex) of its results
    file, and the results' date (from the data or SOURCE_DATE_EPOCH)."""

    serial: str
    results_sha256: str
    date: str


@dataclass(frozen=True)
class RealField:
    """One real array of the table: `name` (as the routine spells it), `shape`
    (() for a scalar) and what it is."""

    name: str
    shape: tuple[int, ...]
    what: str


def real_fields(structure: ApplyStructure) -> tuple[RealField, ...]:
    """The table's real arrays in blob order (KAUX only with auxiliary inputs)."""
    s = structure
    C, U, A, M = len(s.channels), len(s.unknowns), len(s.auxiliary), len(s.masks)
    K = sum(len(f) for f in s.features)
    fields = [
        RealField("PINV", (M, U, C), "pseudo-inverse of the healthy linear block per mask"),
        RealField("CHI2_MAX", (M,), "chi^2 threshold per mask (0: no redundancy)"),
        RealField("ISOLATION", (M, C), "1 / redundancy number per mask and channel"),
        RealField("SIGMA2", (C,), "residual sigma^2 of the fit (reading units^2)"),
        RealField("READING_LIMIT", (C,), "largest |reading| an in-range output explains"),
        RealField("K1", (C,), "K, constant term of each row (reading units)"),
        RealField("KAUX", (C, A), "K, first-power auxiliary terms"),
        RealField("KLIN", (C, U), "K, first-power terms of the unknowns"),
        RealField("SCALE", (U,), "Gauss-Newton column scales (SI per reading unit)"),
        RealField("STEP_TOLERANCE", (), "largest last scaled step (reading units)"),
        RealField("KROW", (K,), "K, every entry of every row of the type, row by row"),
    ]
    return tuple(f for f in fields if A or f.name != "KAUX")


def padded_mask_bytes(structure: ApplyStructure) -> int:
    """Bytes of the usable flags with their zero padding (a multiple of 8)."""
    return -(-len(structure.masks) // 8) * 8


def blob_length(structure: ApplyStructure, real_bytes: int) -> int:
    """Total length of a table blob of `structure` (bytes)."""
    reals = sum(int(np.prod(f.shape)) for f in real_fields(structure))
    return HEADER_BYTES + padded_mask_bytes(structure) + real_bytes * reals + 4


@dataclass(frozen=True)
class TableValues:
    """A unit's table: `nonlinear` rows, `usable` per mask of the type, and the
    reals of every `real_fields` entry (numpy arrays of its shape); `krow_names`
    (channel, feature) of each KROW entry, for the comments of the initializers."""

    nonlinear: int
    usable: tuple[int, ...]
    reals: dict[str, np.ndarray]
    krow_names: tuple[tuple[str, str], ...]


def _fail(source: str, where: str, why: str) -> StrapcalError:
    return StrapcalError(source, where, why)


def _close(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    return len(a) == len(b) and all(abs(x - y) <= 1e-12 * max(abs(x), abs(y)) for x, y in zip(a, b))


def check_compatible(structure: ApplyStructure, model: ApplyModel, source: str) -> None:
    """Raise StrapcalError (naming `source`) unless `model` (a unit's, from its
    results file) fits the routine of `structure`: same channels, inputs, step
    count and service-file limits; features and admissible masks within the type's."""
    lim = model.limits
    if lim is None:
        raise _fail(source, "apply-model", "no limits: recalibrate to make a table")
    checks = [
        (model.channels == structure.channels, "channels", "not the device type's channels"),
        (
            (model.unknowns, model.auxiliary) == (structure.unknowns, structure.auxiliary),
            "apply-model",
            "unknowns or auxiliary inputs differ from the device type's",
        ),
        (
            model.gauss_newton_steps == structure.gauss_newton_steps,
            "gauss-newton-steps",
            f"{model.gauss_newton_steps}, the device type has {structure.gauss_newton_steps}",
        ),
        (
            _close(lim.output_range, structure.output_range)
            and _close(lim.auxiliary_range, structure.auxiliary_range),
            "apply-model, limits",
            "the output or auxiliary range is not the service file's (another plan?)",
        ),
        (
            _close(lim.chi2_threshold, structure.chi2_threshold),
            "apply-model, limits, chi2-threshold",
            "not the device type's thresholds",
        ),
    ]
    for ok, where, why in checks:
        if not ok:
            raise _fail(source, where, why)
    for row, feats in zip(model.rows, structure.features):
        allowed = {parse_feature(f) for f in feats}
        for name in row.features:
            if parse_feature(name) not in allowed:
                raise _fail(
                    source,
                    f"apply-model, row {row.channel}, feature {name}",
                    "not a feature the device type's channel model allows",
                )
    extra = sorted({t.mask for t in model.masks} - set(structure.masks))
    if extra:
        raise _fail(
            source,
            f"apply-model, mask-table {extra[0]}",
            "admissible for this unit but not on the device type's nominal geometry",
        )


def table_values(structure: ApplyStructure, model: ApplyModel, source: str) -> TableValues:
    """The unit's numbers laid out for the routine of `structure` (checked with
    `check_compatible` first): mask tables in the type's mask order (zeros and
    usable 0 where the unit does not admit the mask), K entries over the type's
    features (0 where the unit's fit has none)."""
    check_compatible(structure, model, source)
    assert model.limits is not None
    lim = model.limits
    parts = row_parts(model)
    C, U, A = len(structure.channels), len(structure.unknowns), len(structure.auxiliary)
    M = len(structure.masks)
    mine = {t.mask: np.array(t.pinv, dtype=float) for t in model.masks}
    pinv, chi2, iso = np.zeros((M, U, C)), np.zeros(M), np.zeros((M, C))
    usable = []
    for t, mask in enumerate(structure.masks):
        usable.append(1 if mask in mine else 0)
        if mask in mine:
            pinv[t] = mine[mask]
            chi2[t] = chi2_of_mask(lim, mask, U)
            iso[t] = isolation_weights(parts.L, mine[mask], mask)
    krow, names = [], []
    for row, feats in zip(model.rows, structure.features):
        have = {parse_feature(n): v for n, v in zip(row.features, row.coefficients)}
        for f in feats:
            krow.append(float(have.get(parse_feature(f), 0.0)))
            names.append((row.channel, f))
    terms = [[(t.coefficient, t.exponents) for t in r] for r in parts.terms]
    reals = {
        "PINV": pinv,
        "CHI2_MAX": chi2,
        "ISOLATION": iso,
        "SIGMA2": np.array([s * s for s in lim.residual_sigma]),
        "READING_LIMIT": np.array(reading_limits(lim, terms)),
        "K1": np.array(parts.K1, dtype=float),
        "KAUX": np.array(parts.K_aux, dtype=float).reshape(C, A),
        "KLIN": np.array(parts.L, dtype=float),
        "SCALE": np.array(parts.scales, dtype=float),
        "STEP_TOLERANCE": np.array(lim.step_tolerance),
        "KROW": np.array(krow),
    }
    for field in real_fields(structure):
        v = reals[field.name]
        if v.shape != field.shape or not np.all(np.isfinite(v)):
            raise _fail(source, f"apply-model, table {field.name}", "wrong shape or not finite")
    return TableValues(parts.nonlinear, tuple(usable), reals, tuple(names))


def _text(value: str, what: str, source: str) -> bytes:
    data = value.encode("utf-8")
    if len(data) > TEXT_BYTES:
        raise _fail(source, what, f"{len(data)} bytes, the table holds {TEXT_BYTES}")
    return data + bytes(TEXT_BYTES - len(data))


def header_texts(ident: TableId, source: str) -> tuple[bytes, bytes, bytes]:
    """(results SHA-256 as 32 bytes, serial, date) as the header stores them."""
    try:
        digest = bytes.fromhex(ident.results_sha256)
    except ValueError:
        digest = b""
    if len(digest) != 32:
        raise _fail(source, "results sha256", "not 64 hex digits")
    return digest, _text(ident.serial, "serial", source), _text(ident.date, "date", source)


def encode_table(
    structure: ApplyStructure,
    values: TableValues,
    ident: TableId,
    real_bytes: int = 8,
    source: str = "results",
) -> bytes:
    """The blob of `values` (layout in the module docstring); `real_bytes` 8
    (double routine) or 4 (float routine: each real rounded to binary32)."""
    if real_bytes not in (4, 8):
        raise ValueError("real_bytes must be 4 or 8")
    s = structure
    digest, serial, date = header_texts(ident, source)
    K = sum(len(f) for f in s.features)
    length = blob_length(s, real_bytes)
    out = bytearray(MAGIC)
    out += struct.pack("<HBB", FORMAT_VERSION, real_bytes, 0)
    out += type_hash(s) + digest + serial + date
    out += struct.pack(
        "<6H", len(s.channels), len(s.unknowns), len(s.auxiliary), len(s.masks), K, 0
    )
    out += struct.pack("<II", length, values.nonlinear)
    out += bytes(values.usable) + bytes(padded_mask_bytes(s) - len(s.masks))
    code = "<d" if real_bytes == 8 else "<f"
    for f in real_fields(s):
        for v in np.asarray(values.reals[f.name], dtype=float).reshape(-1):
            out += struct.pack(code, float(v))
    out += struct.pack("<I", crc32c(bytes(out)))
    assert len(out) == length
    return bytes(out)
