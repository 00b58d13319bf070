"""Cells of the uncertainty parts: the dominant part of a σ and its share of the variance.

The parts and which of them dominates come from `strapcal.results.parts`; the
share printed is (σ_part/σ_total)² of the results file's own numbers, traced as
`share(part, total)` like every other printed value.
"""

from __future__ import annotations

from collections.abc import Sequence

from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.tables import Words
from strapcal.render.typst.escape import TypstSafe
from strapcal.results import CanonicalParameter, ParameterErrors, Results
from strapcal.results.parts import budget_index, dominant, parameter_parts


def dominant_cell(
    record: ParameterErrors | CanonicalParameter,
    parts: Sequence[str],
    source: str,
    f: Formatter,
    w: Words,
) -> TypstSafe:
    """'stand 99.7 %': the largest of `parts` of `record` (at Results path `source`)
    and its share of sigma_total²; an em dash when every part is 0."""
    best = dominant(record, parts)
    total = float(record.sigma_total)
    if best is None or not total > 0.0:
        return TypstSafe("\u2014")
    share = (float(getattr(record, best)) / total) ** 2
    text = f.num(share, f"share({source}.{best}, {source}.sigma_total)", "share:%", 3)
    # The share keeps its "%" (Typst's non-breaking "~"); the part's name may wrap and
    # hyphenate (ru "температуры" is wider than the column beside a temperature one).
    return TypstSafe(f"#text(hyphenate: true)[{w('part:' + best)} {text}~%]")


def parameter_dominant(r: Results, channel: str, name: str, f: Formatter, w: Words) -> TypstSafe:
    """The dominant part of a regression parameter's σ from the budget section; an em
    dash when the budget has no entry for it (or the results have no budget)."""
    k = budget_index(r, channel, name)
    if k is None or r.budget is None:
        return TypstSafe("\u2014")
    e = r.budget.parameters[k]
    return dominant_cell(e, parameter_parts(e), f"budget.parameters[{k}]", f, w)


__all__ = ["dominant_cell", "parameter_dominant"]
