"""The protocol's note on the device's sample clock the turns' times were put on
(strapcal.fit.sample_clock), under the stand accuracy; None when the results have none."""

from __future__ import annotations

from collections.abc import Callable

from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.tables import unit_text
from strapcal.render.typst.escape import TypstSafe
from strapcal.results import Results

Words = Callable[[str], TypstSafe]

PERIOD_DIGITS = 10  # the period differs from its nominal in the 5th–7th digit


def sample_clock_note(r: Results, f: Formatter, w: Words) -> TypstSafe | None:
    """The fitted period against its nominal, over how many positions, its relative σ
    (the turn rate's part of every σ, with the time base's stated accuracy where there
    is one), and the positions that kept their stamps."""
    c = r.sample_clock
    if c is None:
        return None
    s = unit_text("s", w)
    text = (
        f"{w('sample-clock')} {f.count(c.positions, 'sample_clock.positions')} "
        f"{w('sample-clock-positions')}: "
        f"{f.num(c.period, 'sample_clock.period', 's', PERIOD_DIGITS)} {s} "
        f"({w('sample-clock-nominal')} "
        f"{f.num(c.nominal_period, 'sample_clock.nominal_period', 's')} {s}), "
        f"{w('sample-clock-sigma')} "
        f"{f.num(c.relative_sigma, 'sample_clock.relative_sigma', 'relative:ppm')} "
        f"{unit_text('relative:ppm', w)}. {w('sample-clock-note')}"
    )
    if r.header.stand.time_base_accuracy is not None:  # stated: it joins δb/b
        text += f" {w('sample-clock-time-base')}"
    if c.kept_stamps:
        kept = ", ".join(
            f.text(n, f"sample_clock.kept_stamps[{k}]") for k, n in enumerate(c.kept_stamps)
        )
        text += f" {w('sample-clock-kept')}: {kept}."
    return TypstSafe(text)
