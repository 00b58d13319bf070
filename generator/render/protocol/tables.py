"""The protocol's device, conditions, quality, K-matrix and parameter tables.

Each function reads a `Results` and returns Typst-ready pieces (`protocol_cells`);
every number goes through the one `Formatter`, with its path into the Results.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from strapcal.render.protocol.cells import (
    Table,
    feature_math,
    kv_rows,
    stand_name,
    table,
)
from strapcal.render.protocol.format import STAND_DISPLAY_UNITS, Formatter, display_unit
from strapcal.render.typst.escape import TypstSafe, markup
from strapcal.results import STAND_PARAMETERS, ChannelFit, PlanPosition, Results

Words = Callable[[str], TypstSafe]
_QUALITY_FIELDS = (
    "bad_checksums",
    "resyncs",
    "counter_gaps",
    "missing_frames",
    "nonfinite",
    "malformed",
    "truncated_bytes",
)
# Display unit keys of the stand accuracies (STAND_PARAMETERS order).
_ACCURACY_UNITS = STAND_DISPLAY_UNITS


def unit_text(unit: str, w: Words) -> TypstSafe:
    """The printed unit of an SI unit key in the protocol's language, escaped."""
    text = display_unit(unit)[0]
    try:
        return w(f"unit:{text}")
    except KeyError:  # a unit with no translation prints as written
        return markup(text)


def reading_unit(fit: ChannelFit, w: Words) -> TypstSafe:
    """'LSB' or 'tick ratio', the channel's reading unit."""
    return w("unit-lsb") if fit.reading == "lsb" else w("unit-tick-ratio")


def title_fields(r: Results, f: Formatter, w: Words, date: TypstSafe) -> TypstSafe:
    """Title block fields: device, serial, date of test, operator, stand."""
    h = r.header
    pairs = [
        (w("device-type"), f.text(h.device.type, "header.device.type")),
        (w("model"), f.text(h.device.model, "header.device.model")),
        (w("serial"), f.text(h.device.serial, "header.device.serial")),
        (w("device-id"), f.text(h.device.id, "header.device.id")),
        (w("test-date"), date),
        (w("operator"), f.text(h.protocol.operator, "header.protocol.operator")),
        (w("organisation"), f.text(h.protocol.organisation, "header.protocol.organisation")),
        (w("stand"), f.text(h.stand.name, "header.stand.name")),
    ]
    return kv_rows([(k, v) for k, v in pairs if v])


def site_rows(r: Results, f: Formatter, w: Words) -> TypstSafe:
    """Latitude, g, Earth rate, lever arm, conventions of the stand."""
    s = r.header.stand
    table = s.placement_error is None
    arm = ("; " if f.decimal == "," else ", ").join(
        f.num(x, f"header.stand.lever_arm[{i}]", "m") for i, x in enumerate(s.lever_arm)
    )
    seq = " · ".join(
        f"R{rot.axis}({'−' if rot.sign < 0 else ''}ψ{rot.angle})" for rot in s.sequence
    )
    rows = [
        (w("latitude"), f"{f.num(s.latitude, 'header.stand.latitude', 'rad', 8)} °"),
        (w("gravity"), f"{f.num(s.g, 'header.stand.g', 'm/s^2', 7)} {unit_text('m/s^2', w)}"),
        (
            w("earth-rate"),
            f"{f.num(s.earth_rate, 'header.stand.earth_rate', 'rad/s', 6)} {unit_text('rad/s', w)}",
        ),
        (w("lever-arm"), f"({arm}) {unit_text('m', w)}"),
        # A hand-held session has no table: no axis sequence, no M(t) to model.
        (w("sequence"), markup(f"M = {seq}") if table else ""),
        (w("gravity-convention"), w(f"convention-{s.gravity_convention}")),
        (w("dynamic-kinematics"), w(f"kinematics-{s.dynamic_kinematics}") if table else ""),
    ]
    return kv_rows([(k, v) for k, v in rows if v])


def accuracy_table(r: Results, f: Formatter, w: Words) -> Table:
    """The stand's 1σ accuracy of every stand parameter (eq. 12); for a hand-held
    session (no table) the placement error of a face instead."""
    if r.header.stand.placement_error is not None:
        value = f.num(r.header.stand.placement_error, "header.stand.placement_error", "rad")
        row = [w("placement-error"), value, unit_text("rad", w)]
        return table([w("parameter"), w("accuracy"), w("unit")], [row], ["left", "right", "left"])
    acc = r.header.stand.accuracy
    rows = []
    for name, unit in zip(STAND_PARAMETERS, _ACCURACY_UNITS):
        rows.append(
            [
                stand_name(name),
                f.num(getattr(acc, name), f"header.stand.accuracy.{name}", unit),
                unit_text(unit, w),
            ]
        )
    t_acc = r.header.stand.temperature_accuracy
    if t_acc is not None:  # the temperature the fit read, with how it acted
        split = w(f"split-{r.header.stand.temperature_accuracy_model}")
        label = f"{w('temperature-accuracy')} ({split})"
        value = f.num(t_acc, "header.stand.temperature_accuracy", "K")
        rows.append([TypstSafe(label), value, unit_text("K", w)])
    t_base = r.header.stand.time_base_accuracy
    if t_base is not None:  # the clock the turns' rates are counted in
        value = f.num(t_base, "header.stand.time_base_accuracy", "relative:ppm")
        rows.append([w("time-base-accuracy"), value, unit_text("relative:ppm", w)])
    return table([w("parameter"), w("accuracy"), w("unit")], rows, ["left", "right", "left"])


def _time(plan: Sequence[PlanPosition], sel: str, f: Formatter) -> TypstSafe:
    """Dwell plus settle time of `plan` (s): the total `strapcal plan` prints."""
    total = sum(p.duration for p in plan) + sum(p.settle_time for p in plan)
    return f.num(total, f"sum({sel}.duration) + sum({sel}.settle_time)", "s")


def plan_note(r: Results, f: Formatter, w: Words) -> TypstSafe:
    """What the time column counts: dwell and the settle time before each position."""
    settles = {p.settle_time for p in r.header.plan}
    if settles == {0.0} or not settles:
        return w("plan-time-dwell")
    if len(settles) == 1:
        value = f.num(r.header.plan[0].settle_time, "header.plan[0].settle_time", "s")
        return TypstSafe(f"{w('plan-time-settle')} {value} {w('unit:s')}")
    return w("plan-time-settles")


def plan_table(r: Results, f: Formatter, w: Words) -> Table:
    """Plan summary by kind (every kind the plan holds, in plan order): count, rates,
    dwell range and time."""
    rows = []
    for kind in dict.fromkeys(p.kind for p in r.header.plan):
        plan = [p for p in r.header.plan if p.kind == kind]
        sel = f"header.plan[kind={kind}]"
        first: dict[float, int] = {}
        for p in r.header.plan:
            if p.kind == kind and p.rate != 0.0:
                first.setdefault(p.rate, p.index - 1)
        rates = ", ".join(
            f.num(v, f"header.plan[{i}].rate", "rad/s:deg/s") for v, i in sorted(first.items())
        )
        lo, hi = min(p.duration for p in plan), max(p.duration for p in plan)
        dwell = f.num(lo, f"min({sel}.duration)", "s")
        if hi != lo:
            dwell = TypstSafe(f"{dwell} – {f.num(hi, f'max({sel}.duration)', 's')}")
        rows.append(
            [
                w(kind),
                f.count(len(plan), f"count({sel})"),
                rates or "—",
                dwell,
                _time(plan, sel, f),
            ]
        )
    every = "header.plan[*]"
    rows.append(
        [
            w("total"),
            f.count(len(r.header.plan), "len(header.plan)"),
            "",
            "",
            _time(r.header.plan, every, f),
        ]
    )
    return table([w("kind"), w("positions"), w("rates-deg-s"), w("dwell-s"), w("time-s")], rows)


def quality_summary(r: Results, f: Formatter, w: Words) -> Table:
    """Totals of every data-quality count over all positions."""
    rows = [
        [w("positions"), f.count(len(r.quality), "len(quality)")],
        [w("frames"), f.count(sum(q.frames for q in r.quality), "sum(quality[*].frames)")],
        [
            w("samples-kept"),
            f.count(sum(q.samples_kept for q in r.quality), "sum(quality[*].samples_kept)"),
        ],
    ]
    for name in _QUALITY_FIELDS:
        total = sum(getattr(q, name) for q in r.quality)
        rows.append([w(f"q-{name}"), f.count(total, f"sum(quality[*].{name})")])
    return table([w("item"), w("count")], rows)


def quality_exclusions(r: Results, f: Formatter, w: Words) -> Table | None:
    """The positions with any exclusion, each count; None when there is none."""
    rows = []
    for i, q in enumerate(r.quality):
        if not any(getattr(q, n) for n in _QUALITY_FIELDS):
            continue
        rows.append(
            [f.text(q.position, f"quality[{i}].position")]
            + [f.count(getattr(q, n), f"quality[{i}].{n}") for n in _QUALITY_FIELDS]
            + [f.count(q.samples_kept, f"quality[{i}].samples_kept")]
        )
    if not rows:
        return None
    head = [w("position")] + [w(f"q-short-{n}") for n in _QUALITY_FIELDS] + [w("q-short-kept")]
    return table(head, rows)


def coefficient_table(r: Results, i: int, f: Formatter, w: Words) -> Table:
    """One channel's K row: feature (math), coefficient, its σ (√ of the LS covariance);
    a term the service file fixes says "fixed" in place of its σ."""
    fit = r.fits[i]
    held = {t.feature for t in fit.fixed_terms or ()}
    rows = []
    for j, name in enumerate(fit.features):
        rows.append(
            [
                feature_math(name),
                f.num(fit.coefficients[j], f"fits[{i}].coefficients[{j}]"),
                w("held-fixed")
                if name in held
                else f.num(fit.covariance[j][j] ** 0.5, f"sqrt(fits[{i}].covariance[{j}][{j}])"),
            ]
        )
    return table([w("feature"), w("coefficient"), w("uncertainty")], rows)


def fit_rows(r: Results, i: int, f: Formatter, w: Words) -> TypstSafe:
    """Fit statistics of one channel (degree, residual σ, noise σ, condition...)."""
    fit, p = r.fits[i], f"fits[{i}]"
    ru = reading_unit(fit, w)
    return kv_rows(
        [
            (
                w("degree"),
                f"{f.count(fit.degree, p + '.degree')} ({w('selection-' + fit.degree_selection)})",
            ),
            (w("residual-sigma"), f"{f.num(fit.residual_sigma, p + '.residual_sigma')} {ru}"),
            (w("noise-sigma"), f"{f.num(fit.noise_sigma, p + '.noise_sigma')} {ru}"),
            (w("condition-number"), f.num(fit.condition_number, p + ".condition_number")),
            (
                w("samples"),
                f"{f.count(fit.n_samples, p + '.n_samples')} ({w('dof')} "
                f"{f.count(fit.dof, p + '.dof')}, {w('rank')} {f.count(fit.rank, p + '.rank')})",
            ),
        ]
        + _adequacy_row(fit, p, f, w)
    )


def _adequacy_row(fit: ChannelFit, p: str, f: Formatter, w: Words) -> list[tuple[str, str]]:
    """The adequacy test of the results file (χ², ν, p and its mark at p < 0.001,
    strapcal.analysis.adequacy); none where the channel was not tested."""
    if fit.adequacy_dof is None or fit.adequacy_chi2 is None or fit.adequacy_p is None:
        return []
    verdict = w("model-adequate") if fit.adequate else w("model-inadequate")
    return [
        (
            w("model-adequacy"),
            f"χ² {f.num(fit.adequacy_chi2, p + '.adequacy_chi2')}, ν "
            f"{f.count(fit.adequacy_dof, p + '.adequacy_dof')}, p "
            f"{f.num(fit.adequacy_p, p + '.adequacy_p', digits=2)}: {verdict}",
        )
    ]
