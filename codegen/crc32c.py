"""CRC-32C (Castagnoli, RFC 3720 B.4): the checksum over a calibration table blob.

Reflected polynomial 0x82F63B78, initial value and final xor 0xFFFFFFFF; the
generated C and Ada compute it bit by bit the same way (the table is checked
once, at load, so speed does not matter and no 1 KiB lookup table is needed).
Check value: crc32c(b"123456789") == 0xE3069283.
"""

from __future__ import annotations

POLYNOMIAL = 0x82F63B78  # reflected 0x1EDC6F41
CHECK_VALUE = 0xE3069283  # crc32c(b"123456789")


def _table() -> tuple[int, ...]:
    out = []
    for n in range(256):
        c = n
        for _ in range(8):
            c = (c >> 1) ^ POLYNOMIAL if c & 1 else c >> 1
        out.append(c)
    return tuple(out)


_TABLE = _table()


def crc32c(data: bytes, crc: int = 0) -> int:
    """CRC-32C of `data`, continuing from the CRC `crc` of the bytes before it."""
    c = crc ^ 0xFFFFFFFF
    for byte in data:
        c = _TABLE[(c ^ byte) & 0xFF] ^ (c >> 8)
    return c ^ 0xFFFFFFFF
