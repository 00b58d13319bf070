"""The raw files' SHA-256 hashed in the background (strapcal.readers.file_hashes) and
the copied-file check, which waits for a full hash only where two sources could hold
the same bytes."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.readers.file_hashes import FileHashes, refuse_copies, sha256_range
from strapcal.readers.layout import Source
from test_writers_roundtrip import plan

POSITIONS = plan(4, 0).positions


class NeverWait(FileHashes):
    """Whole-file hashes that must not be needed."""

    def __init__(self) -> None:
        pass

    def result(self) -> dict[str, str]:
        raise AssertionError("waited for the whole-file hashes")


def _write(tmp: Path, name: str, data: bytes) -> Path:
    p = tmp / name
    p.write_bytes(data)
    return p


def _whole(paths: list[Path]) -> list[Source]:
    return [Source(POSITIONS[i], p, p.name, p.name) for i, p in enumerate(paths)]


def _noise(n: int, seed: int) -> bytes:
    return np.random.default_rng(seed).integers(0, 256, n, dtype=np.uint8).tobytes()


def test_hashes_match_hashlib(tmp_path: Path) -> None:
    files = [(f"f{i}", _write(tmp_path, f"f{i}", _noise(9 << 20, i))) for i in range(3)]
    got = FileHashes(files).result()
    assert list(got) == ["f0", "f1", "f2"]
    assert got == {rel: hashlib.sha256(p.read_bytes()).hexdigest() for rel, p in files}
    data = files[1][1].read_bytes()
    assert sha256_range(files[1][1], 5, 70000) == hashlib.sha256(data[5:70000]).hexdigest()
    assert sha256_range(files[1][1], 5, None, 10) == hashlib.sha256(data[5:15]).hexdigest()


def test_unreadable_file_named(tmp_path: Path) -> None:
    (tmp_path / "d.csv").mkdir()  # reading a directory fails
    with pytest.raises(StrapcalError, match=r"^d\.csv: cannot read the raw data file"):
        FileHashes([("d.csv", tmp_path / "d.csv")]).result()


def test_distinct_files_need_no_full_hash(tmp_path: Path) -> None:
    # Same size, different first bytes; and different sizes.
    paths = [_write(tmp_path, f"p{i}", _noise(100_000 + (i // 2), i)) for i in range(4)]
    refuse_copies(_whole(paths), NeverWait())


def test_same_prefix_different_tail_accepted(tmp_path: Path) -> None:
    head = _noise(70_000, 1)
    paths = [_write(tmp_path, f"p{i}", head + bytes([i]) * 10) for i in range(2)]
    srcs = _whole(paths)
    refuse_copies(srcs, FileHashes([(s.rel, s.path) for s in srcs]))


def test_copied_file_refused(tmp_path: Path) -> None:
    data = _noise(200_000, 3)
    paths = [_write(tmp_path, "a", data), _write(tmp_path, "b", _noise(9, 1))]
    paths.append(_write(tmp_path, "c", data))
    srcs = _whole(paths)
    with pytest.raises(StrapcalError, match=r"c: position S03: its file is byte for byte .* S01"):
        refuse_copies(srcs, FileHashes([(s.rel, s.path) for s in srcs]))


def test_copied_block_refused(tmp_path: Path) -> None:
    a, b = _noise(80_000, 5), _noise(80_000, 6)
    p = _write(tmp_path, "all", a + b + a + b"")
    spans = [(0, 80_000), (80_000, 160_000), (160_000, None), (160_000, 160_000)]
    srcs = [Source(POSITIONS[i], p, "all", f"all#{i}", s, e) for i, (s, e) in enumerate(spans)]
    with pytest.raises(StrapcalError, match=r"all#2: position S03: its samples are byte for"):
        refuse_copies(srcs, NeverWait())
    refuse_copies(srcs[:2] + srcs[3:], NeverWait())  # an empty range is no copy


def test_hashes_without_the_thread(tmp_path: Path) -> None:
    # In a forked child the hashing thread is gone: the digests are made on demand.
    p = _write(tmp_path, "f", _noise(1000, 9))
    job = FileHashes([("f", p)])
    job.result()
    job._done.clear()
    assert job.result() == {"f": hashlib.sha256(p.read_bytes()).hexdigest()}
