"""Words of the overall verdict, the symbol legend and the reference, English and Russian.

Kept apart from `i18n` (which merges them) so each table stays one screen long.
"""

from __future__ import annotations

# key: (English, Russian)
PRESENTATION_WORDS: dict[str, tuple[str, str]] = {
    "failed-parameters": ("Out of tolerance", "Вне допуска"),
    "conditional-parameters": (
        "Conditional (the interval ± U straddles the tolerance)",
        "Условно (интервал ± U пересекает границу допуска)",
    ),
    "all-parameters-pass": (
        "Every toleranced parameter passes under the decision rule.",
        "Все параметры с допуском соответствуют по правилу принятия решения.",
    ),
    "overall-rule": (
        "Overall verdict: each toleranced parameter is decided under the decision rule of "
        "section 1; the certificate FAILS when any parameter fails, is conditional when any "
        "decision is conditional and none fails (FAIL (conditional) before PASS "
        "(conditional)), and PASSES only when every parameter passes.",
        "Общее заключение: решение по каждому параметру с допуском принимается по правилу "
        "раздела 1; НЕ СООТВЕТСТВУЕТ, если не соответствует хотя бы один параметр; условное, "
        "если хотя бы одно решение условное и несоответствий нет (НЕ СООТВЕТСТВУЕТ (условно) "
        "прежде СООТВЕТСТВУЕТ (условно)); СООТВЕТСТВУЕТ, только если соответствуют все "
        "параметры.",
    ),
}
