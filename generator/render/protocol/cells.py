"""Typst building blocks of the protocol's tables: cells, rows, tables, math names.

Everything returned is `TypstSafe` source built from already escaped cells
(`Formatter` output, `markup`), so templates only place it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from strapcal.render.symbols import BY_KEY, CHANNEL_SYMBOLS, STAND_SYMBOLS
from strapcal.render.typst.escape import TypstSafe, markup
from strapcal.service.features import INPUTS, parse_feature

# Parameter and stand-parameter names as Typst math: the one symbol table.
_PARAMETER_MATH = {s.key: s.typst for s in CHANNEL_SYMBOLS} | {
    alias: BY_KEY[alias].typst for alias in ("cross_w_1", "cross_w_2", "cross_w_3")
}
_STAND_MATH = {s.key: s.typst for s in STAND_SYMBOLS}
_INPUT_MATH = {
    "a_x": "a_x",
    "a_y": "a_y",
    "a_z": "a_z",
    "w_x": "omega_x",
    "w_y": "omega_y",
    "w_z": "omega_z",
    "T": "T",
}


def cell(content: str) -> TypstSafe:
    """A content block `[...]` around already escaped Typst markup."""
    return TypstSafe(f"[{content}]")


def row(cells: Sequence[str]) -> TypstSafe:
    """A Typst array of cells `([a], [b],)` from escaped markup strings."""
    return TypstSafe("(" + "".join(f"{cell(c)}, " for c in cells) + ")")


def math(source: str) -> TypstSafe:
    """Inline Typst math `$...$` from trusted math source (never user text)."""
    return TypstSafe(f"${source}$")


def parameter_name(name: str) -> TypstSafe:
    """A channel parameter as math (`alpha_x` → α_X); an unknown name as text."""
    return math(_PARAMETER_MATH[name]) if name in _PARAMETER_MATH else markup(name)


def stand_name(name: str) -> TypstSafe:
    """A stand parameter of eq. (12) as math (`psi_i` → ψ_I); unknown as text."""
    return math(_STAND_MATH[name]) if name in _STAND_MATH else markup(name)


def feature_math(name: str) -> TypstSafe:
    """A feature of R (`w_x^2*w_y`) as math; a name that does not parse as text."""
    try:
        feat = parse_feature(name)
    except ValueError:
        return markup(name)
    parts = []
    for inp, e in zip(INPUTS, feat.exponents):
        if e:
            parts.append(_INPUT_MATH[inp] + (f"^{e}" if e > 1 else ""))
    return math(" ".join(parts) if parts else "1")


@dataclass(frozen=True)
class Table:
    """A `data-table` call's arguments: head cells, rows of cells, column alignment."""

    head: TypstSafe
    rows: TypstSafe
    align: TypstSafe
    n_rows: int

    @property
    def typst(self) -> TypstSafe:
        """The `#data-table(...)` call."""
        return TypstSafe(f"#data-table({self.head}, {self.rows}, align: {self.align})")


def table(
    head: Sequence[str], rows: Sequence[Sequence[str]], align: Sequence[str] | None = None
) -> Table:
    """A Table from escaped head cells and rows; default: first column left, rest right."""
    n = len(head)
    for r in rows:
        if len(r) != n:
            raise ValueError(f"table row has {len(r)} cells, head has {n}")
    al = list(align) if align else ["left"] + ["right"] * (n - 1)
    body = "(" + "".join(f"{row(r)}, " for r in rows) + ")"
    return Table(row(head), TypstSafe(body), TypstSafe("(" + ", ".join(al) + ",)"), len(rows))


def kv_rows(pairs: Sequence[tuple[str, str]]) -> TypstSafe:
    """An array of (key, value) content pairs for `kv-table` / `title-block`."""
    return TypstSafe("(" + "".join(f"({cell(k)}, {cell(v)}), " for k, v in pairs) + ")")
