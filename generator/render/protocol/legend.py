"""The legend of symbols and units, and the reference paper, for the protocol and the docs.

One row per symbol the document uses, from `strapcal.render.symbols` (the table every
renderer prints from): the symbol as Typst math, its meaning in the document's
language, its display unit through the same `unit_text` the tables use, per
channel kind where it differs.
"""

from __future__ import annotations

from collections.abc import Iterable

from strapcal.render.protocol.cells import Table, math, table
from strapcal.render.protocol.tables import Words, unit_text
from strapcal.render.symbols import (
    CHANNEL_SYMBOLS,
    METHOD_SYMBOLS,
    STAND_SYMBOLS,
    Symbol,
    reference,
)
from strapcal.render.typst.escape import TypstSafe, markup
from strapcal.results import Results


def _units(s: Symbol, kinds: list[str], w: Words) -> TypstSafe:
    """'m/s² (accelerometer); °/h (gyro)' for the kinds present; a dash for none."""
    parts = []
    for kind, unit in s.units:
        if kind and kind not in kinds:
            continue
        text = unit_text(unit, w)
        parts.append(TypstSafe(f"{text} ({w(kind)})") if kind and len(kinds) > 1 else text)
    return TypstSafe("; ".join(parts)) if parts else TypstSafe("\u2014")


# The stand quantities a hand-held session has: no table, so no table angles ψ,
# no table rate Ω_c and no rotation-angle factor χ of a table turn.
_SITE_SYMBOLS = ("g", "earth_rate", "latitude")


def legend_table(
    parameters: Iterable[str],
    kinds: Iterable[str],
    w: Words,
    canonical: bool = True,
    rate_table: bool = True,
) -> Table:
    """Symbols of the stand, of the channel `parameters` used, and of the method.

    `kinds`: the channel kinds of the document (accelerometer, gyro); `canonical`
    False leaves out the canonical method's D±; `rate_table` False (a hand-held
    session) leaves out the table's quantities ψ, Ω_c, χ, which nothing then uses.
    """
    used, kinds = set(parameters), list(dict.fromkeys(kinds))
    aliases = {
        "cross_w_1": "rate_cross_1",
        "cross_w_2": "rate_cross_2",
        "cross_w_3": "rate_cross_3",
    }
    used |= {aliases[p] for p in used if p in aliases}
    stand = [s for s in STAND_SYMBOLS if rate_table or s.key in _SITE_SYMBOLS]
    chosen = stand + [s for s in CHANNEL_SYMBOLS if s.key in used]
    chosen += [s for s in METHOD_SYMBOLS if canonical or s.key != "D_pm"]
    rows = [[math(s.typst), w(f"sym:{s.key}"), _units(s, kinds, w)] for s in chosen]
    return table([w("symbol"), w("meaning"), w("unit")], rows, ["left", "left", "left"])


def reference_line(lang: str) -> TypstSafe:
    """The reference paper cited in full, in the document's language (the i18n word
    `reference-citation`, which is `symbols.REFERENCE`)."""
    return markup(reference(lang))


def legend_context(
    r: Results, lang: str, w: Words, rate_table: bool | None = None
) -> dict[str, TypstSafe]:
    """The legend table and the full reference of a protocol or docs made from `r`;
    `rate_table` whether the document uses the table's quantities ψ, Ω_c, χ (None:
    unless `r` is a hand-held session, whose protocol has no table)."""
    names = [p.name for fit in r.fits for p in fit.parameters]
    kinds = [fit.kind for fit in r.fits]
    table = r.header.stand.placement_error is None if rate_table is None else rate_table
    return {
        "table": legend_table(names, kinds, w, r.canonical is not None, table).typst,
        "note": w("reference-note"),
        "reference": reference_line(lang),
    }
