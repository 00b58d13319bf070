"""Line layout of generated statements: no line over 100 columns.

A long statement is broken before a top-level " + " / " - " (outside
parentheses), else after a ", ", the continuation indented one level deeper;
a single token longer than the width is left whole (it cannot be split).
"""

from __future__ import annotations

WIDTH = 100


def _breaks(text: str) -> list[int]:
    """Positions where `text` may break (start of the operator / after a comma)."""
    depth, out = 0, []
    for i, ch in enumerate(text):
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        elif depth == 0 and text.startswith((" + ", " - "), i):
            out.append(i + 1)
        elif text.startswith(", ", i):
            out.append(i + 2)
    return out


def wrap(statement: str, indent: int, step: int = 4, width: int = WIDTH) -> list[str]:
    """`statement` as lines that fit in `width` after `indent` spaces (the first
    line without the indent, the caller writes it; continuations with it)."""
    lines, rest, first = [], statement, True
    while True:
        room = width - indent - (0 if first else step)
        if len(rest) <= room:
            lines.append(rest)
            break
        cut = [b for b in _breaks(rest) if b <= room]
        if not cut:
            lines.append(rest)
            break
        lines.append(rest[: cut[-1]].rstrip())
        rest = rest[cut[-1] :].lstrip()
        first = False
    pad = " " * (indent + step)
    return [lines[0]] + [pad + line for line in lines[1:]]


def wrapped(statement: str, indent: int, step: int = 4) -> str:
    """`wrap` joined with newlines, for a template line that starts at `indent`."""
    return "\n".join(wrap(statement, indent, step))
