"""What a results file records about its own data, as marks every output must show.

A protocol or DCC made from simulated data, or from a results file accepted with
--accept-edited, must not look like a certificate of a measurement: `data_marks`
names the marks (keys into `MARK_WORDS`), the protocol prints them on every page
and the DCC states them. Accepted defects (`Results.warnings`: an
incomplete position under --allow-incomplete, late or stepped time stamps, a sample clock
resting on few positions) are deviations from the procedure: `deviations` lists them.
"""

from __future__ import annotations

from strapcal.results import Results
from strapcal.results.trust import EDITED

# key: (English, Russian)
MARK_WORDS: dict[str, tuple[str, str]] = {
    "mark-simulated": (
        "SIMULATED DATA — not a measurement",
        "МОДЕЛИРОВАННЫЕ ДАННЫЕ — не измерение",
    ),
    "mark-edited": (
        "EDITED — results file failed its seal/consistency check",
        "ИЗМЕНЁН — файл результатов не прошёл проверку печати и согласованности",
    ),
    "accepted-defects": (
        "Accepted defects of the data (warned by the calibration run)",
        "Принятые дефекты данных (предупреждения при калибровке)",
    ),
    # The run writes its warnings in English only (the results file records that text,
    # traced); a Russian document says so instead of passing them off as translated.
    "defects-verbatim": (
        "",
        "Тексты предупреждений приведены дословно, как их записал расчёт (на английском языке).",
    ),
    "defects-verbatim-short": (
        "",
        "предупреждения расчёта приведены дословно, на английском языке",
    ),
}


def is_edited(r: Results) -> bool:
    """True when `r` came through `strapcal.results.trust.mark_edited` (--accept-edited)."""
    return r.header.created_from.startswith(f"{EDITED}:")


def data_marks(r: Results) -> tuple[str, ...]:
    """Keys of the marks `r` needs on every page (simulated first, then edited)."""
    out = ("mark-simulated",) if r.simulated else ()
    return out + (("mark-edited",) if is_edited(r) else ())


def deviations(r: Results) -> tuple[str, ...]:
    """The accepted defects recorded in `r` (plain text, not yet escaped)."""
    return tuple(r.warnings or ())
