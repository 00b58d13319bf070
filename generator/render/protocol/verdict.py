"""The protocol's overall verdict box: the worst per-parameter decision, stated rule.

The outcome is `strapcal.results.overall.overall_outcome` (each toleranced
parameter decided by `results.decision.decide` under the certificate's rule), never
the results file's stored pass flag; the box names the parameters that fail or are
conditional and states how the overall verdict follows from them, and names the
channels whose model failed the adequacy test (their U hold for the model only).
"""

from __future__ import annotations

from typing import Any

from strapcal.render.protocol.cells import parameter_name
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.tables import Words
from strapcal.render.typst.escape import TypstSafe
from strapcal.results import Results
from strapcal.results.overall import ParameterOutcome, combine, parameter_outcomes


def _listed(outs: list[ParameterOutcome], f: Formatter) -> str:
    """'A1: μ, β; G2: τ' (channels in results order)."""
    by_channel: dict[int, list[ParameterOutcome]] = {}
    for o in outs:
        by_channel.setdefault(o.fit, []).append(o)
    return "; ".join(
        f"{f.text(os[0].channel, f'fits[{i}].channel')}: "
        + ", ".join(parameter_name(o.name) for o in os)
        for i, os in by_channel.items()
    )


def verdict_context(r: Results, f: Formatter, w: Words) -> dict[str, Any]:
    """The verdict box: `passed`, `conditional`, `decided`, its word, its text and the
    overall rule; undecided (a neutral box) when no parameter has a tolerance."""
    outs = list(parameter_outcomes(r))
    overall = combine(tuple(o.outcome for o in outs))
    if overall is None:
        return {
            "passed": False,
            "conditional": False,
            "decided": False,
            "word": w("no-verdict"),
            "verdict_text": w("no-toleranced-parameters"),
            "overall_rule": w("overall-rule"),
        }
    lines = []
    for key, kinds in (
        ("failed-parameters", ("fail",)),
        ("conditional-parameters", ("conditional-pass", "conditional-fail")),
    ):
        picked = [o for o in outs if o.outcome in kinds]
        if picked:
            lines.append(f"{w(key)}: {_listed(picked, f)}")
    text = TypstSafe(". ".join(lines) + ".") if lines else w("all-parameters-pass")
    inadequate = [  # beside the verdict, not in it: the rule decides on U as printed
        f.text(fit.channel, f"fits[{i}].channel")
        for i, fit in enumerate(r.fits)
        if fit.adequate is False
    ]
    if inadequate:
        text = TypstSafe(f"{text} {w('inadequate-channels')}: {', '.join(inadequate)}.")
    return {
        "passed": overall in ("pass", "conditional-pass"),
        "conditional": overall.startswith("conditional"),
        "decided": True,
        "word": w(overall),
        "verdict_text": text,
        "overall_rule": w("overall-rule"),
    }
