"""Index pass over a semi-structured text file: where each block (or section
marker) starts, where its data lines begin, and its header fields.

One streaming pass finds the start lines with a multi-line regex per read block;
each block's header is then read on its own (headers are small).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from strapcal.errors import StrapcalError

_READ = 8 << 20  # bytes per read in the index pass
_HEADER_MAX = 64 << 10  # bytes of a block searched for its data-start line


@dataclass(frozen=True)
class BlockHit:
    """One block: the `position` token of its start line and its byte offsets.

    `start`/`line`: offset and 1-based line number of the start line; `data`/
    `data_line`: the same for the first line after the header.
    """

    token: str
    line: int
    start: int
    data: int
    data_line: int
    header: tuple[tuple[str, str], ...] = ()


_BOM = b"\xef\xbb\xbf"


def crlf_tolerant(pattern: str) -> str:
    """`pattern` with every end-of-line anchor `$` (outside a character class) also
    matching before a "\\r\\n": a log written on Windows matches the same patterns."""
    out, i, in_class = [], 0, False
    while i < len(pattern):
        c = pattern[i]
        if c == "\\":
            out.append(pattern[i : i + 2])
            i += 2
            continue
        if in_class:
            in_class = c != "]"
        elif c == "[":
            in_class = True
            # a "]" right after "[" or "[^" is a literal member of the class
            j = i + 1 + (pattern[i + 1 : i + 2] == "^")
            if pattern[j : j + 1] == "]":
                out.append(pattern[i : j + 1])
                i = j + 1
                continue
        elif c == "$":
            c = "(?=\\r?$)"
        out.append(c)
        i += 1
    return "".join(out)


def compile_pattern(pattern: str, what: str, service_path: str) -> re.Pattern[bytes]:
    """A bytes regex (multi-line) from the service file; it must have group `position`
    when `what` is a start or marker pattern. `$` also matches before "\\r\\n"."""
    try:
        rx = re.compile(crlf_tolerant(pattern).encode("utf-8"), re.MULTILINE)
    except re.error as err:
        raise StrapcalError(
            service_path, "interface/layout", f"bad {what} regex {pattern!r}: {err}"
        ) from err
    if what != "data-start" and "position" not in rx.groupindex:
        raise StrapcalError(
            service_path,
            "interface/layout",
            f"{what} regex {pattern!r} has no named group 'position'",
        )
    return rx


def find_starts(path: Path, rx: re.Pattern[bytes]) -> list[tuple[str, int, int, int]]:
    """(token, line number, offset of the line, offset after the line) of each match."""
    hits: list[tuple[str, int, int, int]] = []
    base, line, carry = 0, 1, b""
    with open(path, "rb") as f:
        if f.read(len(_BOM)) == _BOM:  # a UTF-8 byte-order mark is not part of line 1
            base = len(_BOM)
        else:
            f.seek(0)
        while True:
            data = f.read(_READ)
            buf = carry + data
            cut = len(buf) if not data else buf.rfind(b"\n") + 1
            chunk, carry = buf[:cut], buf[cut:]
            pos = 0
            for m in rx.finditer(chunk):
                ls = chunk.rfind(b"\n", 0, m.start()) + 1
                if hits and hits[-1][2] == base + ls:
                    continue  # one block per line
                line += chunk.count(b"\n", pos, ls)
                pos = ls
                le = chunk.find(b"\n", m.end())
                le = len(chunk) if le < 0 else le + 1
                hits.append(
                    (m.group("position").decode("utf-8", "replace"), line, base + ls, base + le)
                )
            line += chunk.count(b"\n", pos)
            base += cut
            if not data:
                return hits


def _header(
    path: Path,
    rel: str,
    hit: tuple[str, int, int, int],
    stop: int,
    data_rx: re.Pattern[bytes] | None,
    fields: tuple[tuple[str, str], ...],
) -> BlockHit:
    token, line, start, after = hit
    with open(path, "rb") as f:
        f.seek(start)
        text = f.read(min(stop - start, _HEADER_MAX))
    data, data_line = after, line + 1
    if data_rx is not None:
        m = data_rx.search(text, after - start)
        if m is None:
            raise StrapcalError(
                rel, f"line {line}", f"block of position '{token}' has no data-start line"
            )
        le = text.find(b"\n", m.end())
        le = len(text) if le < 0 else le + 1
        data = start + le
        data_line = line + text.count(b"\n", 0, le)
    head = text[: data - start].decode("utf-8", "replace").replace("\r\n", "\n")
    values = []
    for key, pattern in fields:
        fm = re.search(pattern, head, re.MULTILINE)
        if fm is not None:
            values.append((key, fm.group(1) if fm.groups() else fm.group(0)))
    return BlockHit(token, line, start, data, data_line, tuple(values))


def index_blocks(
    path: Path,
    rel: str,
    start: re.Pattern[bytes],
    data_start: re.Pattern[bytes] | None = None,
    fields: tuple[tuple[str, str], ...] = (),
) -> list[BlockHit]:
    """All blocks of `path` in file order (`rel` names the file in messages)."""
    starts = find_starts(path, start)
    size = path.stat().st_size
    stops = [h[2] for h in starts[1:]] + [size]
    return [_header(path, rel, h, stop, data_start, fields) for h, stop in zip(starts, stops)]
