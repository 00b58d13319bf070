"""Layout → per-position sources: which file, which byte range, which lines.

"file-per-position": one file per position from `file_pattern`.
"sections": one file; positions by sample ranges (records of a text file after
its header lines, or fixed-length frame slots of a binary file) or by marker
lines. "blocks": one semi-structured text file with a header block per position.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from strapcal.errors import StrapcalError, printable
from strapcal.readers import binary
from strapcal.readers.blocks import BlockHit, compile_pattern, index_blocks
from strapcal.readers.confine import check_pattern, confine
from strapcal.readers.text_header import check_header
from strapcal.service import Plan, Position, ServiceFile, TextFormat


@dataclass(frozen=True)
class Source:
    """Where one position's samples are: bytes [begin, end) of `path`.

    `first_line` is the line number at `begin` (text), `skip_lines` the header
    lines to skip there, `label` the file (and part) named in messages.
    """

    position: Position
    path: Path
    rel: str
    label: str
    begin: int = 0
    end: int | None = None
    first_line: int = 1
    skip_lines: int = 0
    header: tuple[tuple[str, str], ...] = ()


def _require(path: Path, rel: str, where: str) -> None:
    if not path.is_file():
        raise StrapcalError(rel, where, "raw data file is missing")


def _per_position(service: ServiceFile, root: Path, follow: bool) -> list[Source]:
    lay, text = service.interface.layout, service.interface.text
    out = []
    check_pattern(lay.file_pattern, service.path)
    for p in service.plan.positions:
        rel = lay.file_pattern.format(index=p.index, name=p.name)
        confine(root, rel, service.path, follow)
        _require(root / rel, rel, f"position {p.name}")
        out.append(Source(p, root / rel, rel, rel, skip_lines=text.header_lines if text else 0))
    return out


def resolve(plan: Plan, token: str, rel: str, line: int) -> Position:
    """The plan position a block header or marker names (name, else 1-based index)."""
    for p in plan.positions:
        if p.name == token:
            return p
    if token.strip().isdigit():
        for p in plan.positions:
            if p.index == int(token):
                return p
    raise StrapcalError(rel, f"line {line}", f"names position '{token}', which is not in the plan")


def _from_hits(
    service: ServiceFile, hits: list[BlockHit], path: Path, rel: str, skip: int, what: str
) -> list[Source]:
    found: dict[str, Source] = {}
    size = path.stat().st_size
    ends = [h.start for h in hits[1:]] + [size]
    for h, end in zip(hits, ends):
        p = resolve(service.plan, h.token, rel, h.line)
        if p.name in found:
            raise StrapcalError(
                rel,
                f"line {h.line}",
                f"second {what} for position {p.name} (first at {found[p.name].label})",
            )
        named = dict(h.header).get("name")
        if named is not None and named.strip() != p.name:  # the header's own word on it
            raise StrapcalError(
                rel,
                f"line {h.line}",
                f"the {what} of position {p.name} (marker '{h.token}') names itself "
                f"'{printable(named.strip()[:60])}' in its header: a mislabelled or swapped "
                f"{what}?",
            )
        found[p.name] = Source(
            p, path, rel, f"{rel} line {h.line}", h.data, end, h.data_line, skip, h.header
        )
    missing = [p.name for p in service.plan.positions if p.name not in found]
    if missing:
        raise StrapcalError(
            rel,
            f"position {missing[0]}",
            f"no {what} for this position ({len(missing)} positions missing)",
        )
    return [found[p.name] for p in service.plan.positions]


def _blocks(service: ServiceFile, root: Path, follow: bool) -> list[Source]:
    lay, text = service.interface.layout, service.interface.text
    if lay.blocks is None or text is None:
        raise StrapcalError(
            service.path,
            "interface/layout",
            "blocks layout needs a block pattern and a text format",
        )
    rel = lay.file
    confine(root, rel, service.path, follow)
    _require(root / rel, rel, "")
    start = compile_pattern(lay.blocks.start, "block start", service.path)
    data = (
        compile_pattern(lay.blocks.data_start, "data-start", service.path)
        if lay.blocks.data_start
        else None
    )
    hits = index_blocks(root / rel, rel, start, data, lay.blocks.fields)
    return _from_hits(service, hits, root / rel, rel, text.header_lines, "block")


def _record_offsets(
    path: Path, skip: int, comment: str | None, wanted: set[int], fmt: TextFormat, rel: str
) -> tuple[dict[int, tuple[int, int]], int]:
    """Byte offset and line number of each wanted record index; total records (the
    header lines checked against the declared columns on the way)."""
    found: dict[int, tuple[int, int]] = {}
    mark = comment.encode() if comment else None
    offset, record = 0, 0
    with open(path, "rb") as f:
        for line_no, raw in enumerate(f, start=1):
            s = raw.strip()
            if line_no <= skip:
                check_header(raw, line_no, fmt, rel)
            if line_no > skip and s and not (mark and s.startswith(mark)):
                if record in wanted:
                    found[record] = (offset, line_no)
                record += 1
            offset += len(raw)
    found.setdefault(record, (offset, 0))
    return found, record


def _ranges(service: ServiceFile, root: Path, follow: bool) -> list[Source]:
    iface = service.interface
    rel = iface.layout.file
    confine(root, rel, service.path, follow)
    path = root / rel
    _require(path, rel, "")
    by_name: dict[str, tuple[int, int]] = {}
    names = {p.name for p in service.plan.positions}
    for name, first, count in iface.layout.ranges:
        if name not in names:
            raise StrapcalError(
                service.path,
                "interface/layout",
                f"section range names position '{name}', which is not in the plan",
            )
        by_name[name] = (first, count)
    if iface.binary is not None:
        frame = binary.frame_dtype(iface.binary).itemsize
        total = path.stat().st_size // frame
        offsets = lambda k: (k * frame, 0)  # noqa: E731 - fixed-length frame slots
    else:
        assert iface.text is not None  # an interface has a binary or a text format
        wanted = {v for f, c in by_name.values() for v in (f, f + c)}
        table, total = _record_offsets(
            path, iface.text.header_lines, iface.text.comment, wanted, iface.text, rel
        )
        offsets = table.__getitem__
    out = []
    for p in service.plan.positions:
        if p.name not in by_name:
            raise StrapcalError(rel, f"position {p.name}", "no section range for this position")
        first, count = by_name[p.name]
        unit = "frames" if iface.binary is not None else "records"
        if first < 0 or count <= 0 or first + count > total:
            raise StrapcalError(
                rel,
                f"position {p.name}",
                f"section {unit} {first}..{first + count - 1} run past the end of "
                f"the file ({total} {unit})",
            )
        (b, line), (e, _) = offsets(first), offsets(first + count)
        out.append(
            Source(p, path, rel, f"{rel} {unit} {first}..{first + count - 1}", b, e, line, 0)
        )
    return out


def _markers(service: ServiceFile, root: Path, follow: bool) -> list[Source]:
    lay, text = service.interface.layout, service.interface.text
    if text is None:
        raise StrapcalError(service.path, "interface/layout", "marker sections need a text format")
    rel = lay.file
    confine(root, rel, service.path, follow)
    _require(root / rel, rel, "")
    rx = compile_pattern(lay.marker or "", "marker", service.path)
    hits = index_blocks(root / rel, rel, rx)
    return _from_hits(service, hits, root / rel, rel, text.header_lines, "section marker")


def sources(
    service: ServiceFile, directory: str | Path, follow_symlinks: bool = False
) -> list[Source]:
    """Per-position sources in plan order; StrapcalError for a missing file or part,
    or a path that leaves `directory` (see `confine`)."""
    root = Path(directory)
    lay = service.interface.layout
    if lay.kind == "file-per-position":
        return _per_position(service, root, follow_symlinks)
    if lay.kind == "blocks":
        return _blocks(service, root, follow_symlinks)
    if lay.kind == "sections" and lay.ranges:
        return _ranges(service, root, follow_symlinks)
    if lay.kind == "sections" and lay.marker:
        return _markers(service, root, follow_symlinks)
    raise StrapcalError(
        service.path, "interface/layout", f"layout {lay.kind!r} needs ranges or a marker"
    )
