"""Raw-data readers: the service file's interface applied to the files of a run.

`read_data` maps each plan position to its source (layout), hashes every raw
file, and returns a `RawData` whose positions stream `SampleChunk`s of bounded
size; each position's `Quality` is filled by its first full iteration. `scan`
makes that pass for all positions and checks the service file's QualityLimits.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.readers import binary, layout, text
from strapcal.readers.checksums import CHECKSUM_NAMES
from strapcal.readers.decode import Decoder
from strapcal.readers.file_hashes import FileHashes, refuse_copies, sha256_file
from strapcal.readers.quality import Tally, check_limits
from strapcal.readers.samples import PositionSamples, Quality, RawData, SampleChunk
from strapcal.service import Interface, QualityLimits, ServiceFile

__all__ = ["SIMULATED_MARKER", "ServiceRawData", "read_data", "scan", "sha256_file"]

# The file `strapcal simulate` writes into its data folder: the data are not measured.
SIMULATED_MARKER = "SIMULATED"


@dataclass
class ServiceRawData(RawData):
    """RawData that remembers its quality limits, where each problem first
    showed (position → kind → place), and each block's header fields."""

    limits: QualityLimits = field(default_factory=QualityLimits)
    checksum_name: str = "no"
    places: dict[str, dict[str, str]] = field(default_factory=dict)
    headers: dict[str, dict[str, str]] = field(default_factory=dict)
    spans: dict[str, float] = field(default_factory=dict)  # s, first to last sample + 1/rate
    durations: dict[str, float] = field(default_factory=dict)  # s, each position's dwell
    allow_incomplete: bool = False  # incomplete positions become `warnings`, not errors
    warnings: list[str] = field(default_factory=list)
    simulated: bool = False  # the folder holds the simulator's SIMULATED marker

    # The raw files by relative name (the keys of `file_sha256`, known before the
    # hashes are: the background hashing runs on while the samples are read).
    files: tuple[str, ...] = ()

    def defer_hashes(self, hashes: FileHashes, extra: dict[str, str]) -> None:
        """`file_sha256` becomes `hashes.result()` plus `extra`, waited for on first
        use (a StrapcalError then if a file could not be read)."""
        self.__dict__.pop("file_sha256", None)
        self.__dict__["_pending_hashes"] = (hashes, extra)

    if not TYPE_CHECKING:  # mypy sees the dataclass field `file_sha256`

        def __getattr__(self, name: str):
            pending = self.__dict__.get("_pending_hashes")
            if name != "file_sha256" or pending is None:
                raise AttributeError(name)
            done = {**pending[0].result(), **pending[1]}
            self.__dict__["file_sha256"] = done
            del self.__dict__["_pending_hashes"]
            return done

    def check(self, q: Quality) -> None:
        """Check one read position against the limits (see `check_limits`)."""
        check_limits(
            q,
            self.places.get(q.position, {}),
            self.limits,
            self.checksum_name,
            self.spans.get(q.position),
            self.durations.get(q.position, 0.0),
            self.warnings if self.allow_incomplete else None,
        )


def _place(unit: str, where: np.ndarray) -> Callable[[int], str]:
    """Names row i of a chunk for messages: "byte 1234" or "line 17"."""
    return lambda i: f"{unit} {int(where[i])}"


def _columns(vals: np.ndarray, col: dict[str, int]) -> Callable[[str], np.ndarray]:
    """A field's column of a chunk of text records, by field name."""
    return lambda name: vals[:, col[name]]


def _spans(
    bounds: tuple[np.ndarray, np.ndarray], col: dict[str, int]
) -> Callable[[str], tuple[float, float]]:
    """A field's smallest and largest raw value in a chunk of text records."""
    return lambda name: (bounds[0][col[name]], bounds[1][col[name]])


def _binary_chunks(
    src: layout.Source, iface: Interface, dec: Decoder, chunk: int, tally: Tally
) -> Iterator[SampleChunk]:
    state: dict[str, float] = {}
    assert iface.binary is not None
    for frames, slots, offs in binary.iter_frames(
        src.path, src.begin, src.end, iface.binary, chunk, tally
    ):
        out = dec.decode(frames.__getitem__, slots, _place("byte", offs), tally, state)
        if out is not None:
            yield out


def _text_chunks(
    src: layout.Source, iface: Interface, dec: Decoder, chunk: int, tally: Tally
) -> Iterator[SampleChunk]:
    state: dict[str, float] = {}
    assert iface.text is not None
    col = {c.name: i for i, c in enumerate(iface.text.columns)}
    for vals, index, lines, bounds in text.iter_records(
        src.path, src.begin, src.end, src.first_line, src.skip_lines, iface.text, chunk, tally
    ):
        span = None if bounds is None else _spans(bounds, col)
        out = dec.decode(_columns(vals, col), index, _place("line", lines), tally, state, span)
        if out is not None:
            yield out


def _position(
    src: layout.Source,
    iface: Interface,
    dec: Decoder,
    chunk: int,
    places: dict[str, str],
    spans: dict[str, float],
) -> PositionSamples:
    expected = int(round(src.position.duration * iface.sample_rate))
    name = src.position.name
    quality = Quality(position=name, source=src.label, expected=expected)
    reader = _binary_chunks if iface.binary is not None else _text_chunks

    def chunks() -> Iterator[SampleChunk]:
        tally = Tally(Quality(position=name, source=quality.source, expected=expected))
        t0: float | None = None
        t1 = 0.0
        for part in reader(src, iface, dec, chunk, tally):
            t0 = float(part.time[0]) if t0 is None else t0
            t1 = float(part.time[-1])
            yield part
        tally.publish(quality, places)  # only a complete pass sets the counts
        if t0 is not None:
            spans[name] = t1 - t0 + 1.0 / iface.sample_rate

    return PositionSamples(src.position.name, quality, chunks)


def read_data(
    service: ServiceFile,
    directory: str | Path,
    chunk_samples: int = 65536,
    *,
    allow_incomplete: bool = False,
    follow_symlinks: bool = False,
) -> ServiceRawData:
    """The raw data of a run: positions in plan order, hashes of every raw file.

    `chunk_samples` bounds the samples per chunk (frames or records). Raises
    StrapcalError for a missing file, block or section, or a raw-file path that
    leaves `directory` (a symbolic link only with `follow_symlinks`); the samples
    themselves are read lazily (see `scan`). `allow_incomplete` turns incomplete
    positions into warnings (`ServiceRawData.warnings`).
    """
    iface = service.interface
    if (iface.binary is None) == (iface.text is None):
        raise StrapcalError(service.path, "interface", "needs exactly one of binary, text")
    dec = Decoder(service.device, iface, service.path)
    if not Path(directory).is_dir():  # else every raw file would be "missing", one by one
        what = "is a file" if Path(directory).exists() else "does not exist"
        raise StrapcalError(str(directory), "", f"{what}: give the folder of the raw data")
    srcs = layout.sources(service, directory, follow_symlinks)
    places: dict[str, dict[str, str]] = {s.position.name: {} for s in srcs}
    spans: dict[str, float] = {}
    rels = sorted({s.rel: s.path for s in srcs}.items())
    hashes = FileHashes(rels)  # a second core hashes while this one parses
    refuse_copies(srcs, hashes)
    marker = Path(directory) / SIMULATED_MARKER
    extra = {}
    if marker.is_file():  # recorded with the raw files: the results say what they came from
        extra[SIMULATED_MARKER] = sha256_file(marker)
    raw = ServiceRawData(
        directory=str(directory),
        positions=[
            _position(s, iface, dec, chunk_samples, places[s.position.name], spans) for s in srcs
        ],
        file_sha256={},
        limits=iface.quality,
        checksum_name=CHECKSUM_NAMES[iface.binary.checksum] if iface.binary else "no",
        places=places,
        headers={s.position.name: dict(s.header) for s in srcs if s.header},
        spans=spans,
        durations={s.position.name: s.position.duration for s in srcs},
        allow_incomplete=allow_incomplete,
        simulated=bool(extra),
        files=tuple(rel for rel, _ in rels) + tuple(extra),
    )
    raw.defer_hashes(hashes, extra)
    return raw


def scan(raw: RawData, limits: QualityLimits | None = None) -> list[Quality]:
    """One full pass over every position; returns the qualities, then checks limits.

    Limits: `limits` if given, else those `read_data` took from the service file.
    Raises StrapcalError naming the file, the position and the limit exceeded.
    """
    for pos in raw.positions:
        for _ in pos.chunks():
            pass
    info = raw if isinstance(raw, ServiceRawData) else ServiceRawData(raw.directory, [], {})
    lim = limits if limits is not None else info.limits
    for pos in raw.positions:
        check_limits(
            pos.quality,
            info.places.get(pos.position, {}),
            lim,
            info.checksum_name,
            info.spans.get(pos.position),
            info.durations.get(pos.position, 0.0),
            info.warnings if info.allow_incomplete else None,
        )
    return [p.quality for p in raw.positions]
