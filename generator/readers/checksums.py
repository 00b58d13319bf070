"""Frame checksums, computed for many frames at once.

All functions take `rows`, a C-contiguous (frames × frame length) uint8 array
(usually a reshaped view of the read buffer), and the byte range [a, b) of each
frame the checksum covers. CRCs are table-driven and advance two bytes per step
(a 65536-entry table), column by column over all frames, so the cost is a few
NumPy passes per pair of frame bytes instead of a Python loop per frame.

* "crc16-ccitt": CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, not reflected,
  no final XOR (check value of b"123456789" is 0x29B1).
* "crc32": the zlib / IEEE 802.3 CRC-32 (reflected, init and final XOR 0xFFFFFFFF).
* "sum8": sum of the bytes modulo 256.  "xor8": XOR of the bytes.
"""

from __future__ import annotations

from functools import cache

import numpy as np
from strapcal.service import Checksum

CHECKSUM_NAMES: dict[str, str] = {
    "none": "no",
    "crc16-ccitt": "CRC-16/CCITT-FALSE",
    "crc32": "CRC-32",
    "sum8": "8-bit sum",
    "xor8": "8-bit XOR",
}
_SIZES: dict[str, int] = {"none": 0, "crc16-ccitt": 2, "crc32": 4, "sum8": 1, "xor8": 1}


def checksum_size(kind: Checksum) -> int:
    """Bytes the checksum occupies in a frame (0 for "none")."""
    return _SIZES[kind]


def checksum_dtype(kind: Checksum, byte_order: str) -> np.dtype:
    """The NumPy dtype of the stored checksum in the format's byte order."""
    end = ">" if byte_order == "big" else "<"
    return np.dtype({1: "u1", 2: f"{end}u2", 4: f"{end}u4"}[_SIZES[kind]])


@cache
def _crc16_tables() -> tuple[np.ndarray, np.ndarray]:
    """Byte table and two-byte table of the non-reflected poly 0x1021."""
    t1 = np.zeros(256, np.uint16)
    for i in range(256):
        c = i << 8
        for _ in range(8):
            c = ((c << 1) ^ 0x1021) if c & 0x8000 else (c << 1)
        t1[i] = c & 0xFFFF
    # Feeding 16 bits into a 16-bit register depends only on register ^ word.
    x = np.arange(65536, dtype=np.uint32)
    hi = t1[x >> 8].astype(np.uint32)
    t2 = (((hi << 8) & 0xFFFF) ^ t1[((hi >> 8) ^ x) & 0xFF]).astype(np.uint16)
    return t1, t2


@cache
def _crc32_tables() -> tuple[np.ndarray, np.ndarray]:
    """Byte table and two-byte table of the reflected poly 0xEDB88320."""
    t1 = np.zeros(256, np.uint32)
    for i in range(256):
        c = i
        for _ in range(8):
            c = (c >> 1) ^ 0xEDB88320 if c & 1 else c >> 1
        t1[i] = c
    x = np.arange(65536, dtype=np.uint32)
    r = t1[x & 0xFF] ^ (x >> 8)  # first byte, register = x (low 16 bits)
    t2 = t1[r & 0xFF] ^ (r >> 8)  # second byte
    return t1, t2


def _word(rows: np.ndarray, j: int, order: str) -> np.ndarray:
    """Column of 16-bit words at byte offset j of every frame (unaligned view)."""
    return np.ndarray(
        (rows.shape[0],), dtype=f"{order}u2", buffer=rows, offset=j, strides=(rows.strides[0],)
    )


def _crc16(rows: np.ndarray, a: int, b: int) -> np.ndarray:
    t1, t2 = _crc16_tables()
    crc = np.full(rows.shape[0], 0xFFFF, np.uint16)
    for j in range(a, b - 1, 2):
        crc = t2[crc ^ _word(rows, j, ">")]
    if (b - a) % 2:
        crc = (crc << 8) ^ t1[(crc >> 8) ^ rows[:, b - 1]]
    return crc


def _crc32(rows: np.ndarray, a: int, b: int) -> np.ndarray:
    t1, t2 = _crc32_tables()
    crc = np.full(rows.shape[0], 0xFFFFFFFF, np.uint32)
    for j in range(a, b - 1, 2):
        crc = t2[(crc ^ _word(rows, j, "<")) & 0xFFFF] ^ (crc >> 16)
    if (b - a) % 2:
        crc = t1[(crc ^ rows[:, b - 1]) & 0xFF] ^ (crc >> 8)
    return crc ^ np.uint32(0xFFFFFFFF)


def compute(kind: Checksum, rows: np.ndarray, a: int, b: int) -> np.ndarray:
    """Checksum of bytes [a, b) of every row of `rows` (frames × length uint8).

    Returns an unsigned integer array, one value per frame. `rows` must be
    C-contiguous in its last axis (a reshaped slice of a buffer is).
    """
    if kind == "crc16-ccitt":
        return _crc16(np.ascontiguousarray(rows), a, b)
    if kind == "crc32":
        return _crc32(np.ascontiguousarray(rows), a, b)
    if kind == "sum8":
        return rows[:, a:b].sum(axis=1, dtype=np.uint8)
    if kind == "xor8":
        return np.bitwise_xor.reduce(rows[:, a:b], axis=1)
    raise ValueError(f"unknown checksum {kind!r}")


def stored(kind: Checksum, rows: np.ndarray, at: int, byte_order: str) -> np.ndarray:
    """The checksum each frame carries at byte offset `at`."""
    dt = checksum_dtype(kind, byte_order)
    rows = np.ascontiguousarray(rows)
    return np.ndarray(
        (rows.shape[0],), dtype=dt, buffer=rows, offset=at, strides=(rows.strides[0],)
    )


def valid(kind: Checksum, rows: np.ndarray, a: int, at: int, byte_order: str) -> np.ndarray:
    """Boolean per frame: the stored checksum at `at` matches bytes [a, at)."""
    if kind == "none":
        return np.ones(rows.shape[0], bool)
    return compute(kind, rows, a, at) == stored(kind, rows, at, byte_order)
