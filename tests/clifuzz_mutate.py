"""Byte and line mutations of the bundled examples' input files for the CLI fuzzer
(`clifuzz_run`, `benchmarks/fuzz.py`, `tests/test_fuzz_cli.py`); the XML ones are in
`clifuzz_mutate_xml` (re-exported here as XML).

Every mutator takes the file's bytes and a seeded generator and returns new bytes
(or None when the mutation does not apply to this file): truncation, bit flips,
CRLF, a BOM, garbage of the right size, lines cut or duplicated, a field replaced by
NaN, inf or an overflow, columns swapped, timestamps rescaled. Deterministic in
(bytes, seed).
"""

from __future__ import annotations

import numpy as np
from clifuzz_mutate_xml import XML

__all__ = ["BYTES", "LINES", "XML"]

LINE_TOKENS = (
    b"nan",
    b"NaN",
    b"inf",
    b"-inf",
    b"1e308",
    b"-1e308",
    b"1e999",
    b"",
    b"99999999999999999999999",
    b"-5",
    b"1.5e3",
    b"0x1F",
    b"\xef\xbb\xbf1",
    b"\xff\xfe",
    b"1,5",
    b"--",
    b"+",
    b"4294967296",
    b"-2147483649",
)


def _rng_pick(rng: np.random.Generator, seq):
    return seq[int(rng.integers(0, len(seq)))]


# ---- byte-level mutations (any file) ----


def truncate(data: bytes, rng: np.random.Generator) -> bytes | None:
    """The file cut at a random byte (possibly to nothing)."""
    return data[: int(rng.integers(0, max(1, len(data))))]


def bitflip(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One to four bits flipped."""
    if not data:
        return None
    buf = bytearray(data)
    for _ in range(int(rng.integers(1, 5))):
        i = int(rng.integers(0, len(buf)))
        buf[i] ^= 1 << int(rng.integers(0, 8))
    return bytes(buf)


def crlf(data: bytes, rng: np.random.Generator) -> bytes | None:
    """Windows line endings."""
    return data.replace(b"\r\n", b"\n").replace(b"\n", b"\r\n") if b"\n" in data else None


def bom(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A UTF-8 byte-order mark in front."""
    return b"\xef\xbb\xbf" + data


def garbage(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A file of the same size holding random bytes (or random printable text)."""
    if rng.integers(0, 2):
        return rng.integers(0, 256, size=len(data), dtype=np.uint8).tobytes()
    alphabet = np.frombuffer(b"0123456789 ,.-\n+eE", np.uint8)
    return alphabet[rng.integers(0, len(alphabet), size=len(data))].tobytes()


def empty(data: bytes, rng: np.random.Generator) -> bytes | None:
    """An empty file."""
    return b""


# ---- line-level mutations (text data) ----


def _split_lines(data: bytes) -> list[bytes]:
    return data.split(b"\n")


def cut_line(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One line removed (or cut in the middle)."""
    lines = _split_lines(data)
    if len(lines) < 3:
        return None
    i = int(rng.integers(0, len(lines)))
    if rng.integers(0, 2):
        del lines[i]
    else:
        lines[i] = lines[i][: len(lines[i]) // 2]
    return b"\n".join(lines)


def duplicate_rows(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A run of 1 to 50 lines repeated right after itself."""
    lines = _split_lines(data)
    if len(lines) < 3:
        return None
    i = int(rng.integers(1, len(lines) - 1))
    n = int(rng.integers(1, 51))
    lines[i:i] = lines[i : i + n]
    return b"\n".join(lines)


def _tokens(line: bytes) -> tuple[list[bytes], bytes]:
    sep = b"," if b"," in line else b" "
    return line.split(sep), sep


def token(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One field of one line replaced by NaN, inf, an overflow or malformed text."""
    lines = _split_lines(data)
    full = [i for i, ln in enumerate(lines) if len(_tokens(ln)[0]) > 2]
    if not full:
        return None
    i = _rng_pick(rng, full)
    toks, sep = _tokens(lines[i])
    toks[int(rng.integers(0, len(toks)))] = _rng_pick(rng, LINE_TOKENS)
    lines[i] = sep.join(toks)
    return b"\n".join(lines)


def swap_columns(data: bytes, rng: np.random.Generator) -> bytes | None:
    """Two columns exchanged on every line that has them (the header too)."""
    lines = _split_lines(data)
    widths = [len(_tokens(ln)[0]) for ln in lines]
    w = max(widths) if widths else 0
    if w < 3:
        return None
    a, b = (int(x) for x in rng.choice(w, size=2, replace=False))
    out = []
    for ln in lines:
        toks, sep = _tokens(ln)
        if len(toks) == w:
            toks[a], toks[b] = toks[b], toks[a]
        out.append(sep.join(toks))
    return b"\n".join(out)


def time_scale(data: bytes, rng: np.random.Generator) -> bytes | None:
    """The first column (the timestamp) of every data line multiplied by 2 or 0.5:
    the data of another sample rate."""
    lines = _split_lines(data)
    factor = 2.0 if rng.integers(0, 2) else 0.5
    changed = False
    out = []
    for ln in lines:
        toks, sep = _tokens(ln)
        if len(toks) > 2:
            try:
                v = float(toks[0])
            except ValueError:
                out.append(ln)
                continue
            toks[0] = (str(int(v * factor)) if b"." not in toks[0] else repr(v * factor)).encode()
            changed = True
        out.append(sep.join(toks))
    return b"\n".join(out) if changed else None


BYTES = {
    "truncate": truncate,
    "bitflip": bitflip,
    "crlf": crlf,
    "bom": bom,
    "garbage": garbage,
    "empty": empty,
}
LINES = {
    "cut-line": cut_line,
    "duplicate-rows": duplicate_rows,
    "token": token,
    "swap-columns": swap_columns,
    "time-scale": time_scale,
}
