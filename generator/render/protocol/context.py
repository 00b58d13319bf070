"""The protocol template's context: every section's Typst pieces and the figure files.

Sections whose data the results lack (canonical, noise, budget None) come out as
None and the template prints a one-line note instead.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from strapcal.render.figure_parallel import drawn_ahead
from strapcal.render.protocol import analysis as A
from strapcal.render.protocol import conformity as C
from strapcal.render.protocol import tables as T
from strapcal.render.protocol.annex import compact_hash_table
from strapcal.render.protocol.budget_groups import length_groups_table
from strapcal.render.protocol.budget_table import budget_table
from strapcal.render.protocol.figures import (
    Figure,
    budget_figures,
    degree_figures,
    noise_figures,
    residual_figures,
)
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.sample_clock import sample_clock_note
from strapcal.render.protocol.stand_estimate import stand_estimate_section
from strapcal.render.protocol.verdict import verdict_context
from strapcal.render.typst.escape import TypstSafe
from strapcal.results import Results

Words = Callable[[str], TypstSafe]


def _channels(r: Results, f: Formatter, w: Words) -> list[dict[str, Any]]:
    return [
        {
            "name": f.text(fit.channel, f"fits[{i}].channel"),
            "kind": w(fit.kind),
            "fit": T.fit_rows(r, i, f, w),
            "coefficients": T.coefficient_table(r, i, f, w),
            "parameters": C.parameter_table(r, i, f, w),
        }
        for i, fit in enumerate(r.fits)
    ]


def _canonical(r: Results, f: Formatter, w: Words) -> dict[str, Any] | None:
    if r.canonical is None:
        return None
    comps = [A.comparison(r, c, f, w) for c in range(len(r.canonical.channels))]
    return {
        "usage": A.usage_lines(r, f, w),
        "comparisons": [c for c in comps if c is not None],
        "normalised": A.normalised_table(r, f, w),
        "checks": A.checks_table(r, f, w),
        # the values are the model-corrected ones where any channel was corrected
        "corrected": any(
            p.formula_value is not None for ch in r.canonical.channels for p in ch.parameters
        ),
        # a temperature-reading part (its own column) where the service file states one
        "temperature": any(
            p.sigma_temperature is not None for ch in r.canonical.channels for p in ch.parameters
        ),
    }


def _budget(r: Results, f: Formatter, w: Words) -> dict[str, Any] | None:
    if r.budget is None:
        return None
    b = r.budget
    if b.monte_carlo_runs:
        seed = (
            "—"
            if b.monte_carlo_seed is None
            else f.count(b.monte_carlo_seed, "budget.monte_carlo_seed")
        )
        note = TypstSafe(
            f"{w('monte-carlo')}: {f.count(b.monte_carlo_runs, 'budget.monte_carlo_runs')} "
            f"{w('runs')}, {w('seed')} {seed}"
        )
    else:
        note = w("no-monte-carlo")
    taus = [
        f"{f.text(c.channel, f'fits[{i}].channel')} "
        f"{f.num(c.bias_correlation_time, f'fits[{i}].bias_correlation_time', 's', 3)} "
        f"{T.unit_text('s', w)} "
        f"({w('tau-source:' + str(c.bias_correlation_source))})"
        for i, c in enumerate(r.fits)
        if c.bias_correlation_time is not None
    ]
    if taus:  # one line, only where some channel has one (strapcal.fit.bias_process)
        stop = "" if str(note).endswith(".") else "."
        note = TypstSafe(f"{note}{stop} {w('bias-correlation')}: {', '.join(taus)}.")
    return {
        "note": note,
        "parameters": budget_table(r, f, w),
        "groups": length_groups_table(r, f, w),
        "stand": A.stand_requirements_table(r, f, w),
    }


def _figures(
    r: Results, word: Callable[[str], str], w: Words
) -> tuple[list[dict[str, Any]], dict[str, bytes]]:
    # The missing figures drawn on two cores at once (a new results file).
    figs: list[Figure] = drawn_ahead(
        lambda: (
            noise_figures(r, word)
            + budget_figures(r, word)
            + residual_figures(r, word)
            + degree_figures(r, word)
        )
    )
    listed = [
        {"name": fig.name, "caption": TypstSafe(f"{w(fig.caption)} ({w(fig.kind)})")}
        for fig in figs
    ]
    return listed, {fig.name: fig.svg for fig in figs}


def sections(
    r: Results,
    f: Formatter,
    w: Words,
    word: Callable[[str], str],
    date: TypstSafe,
    results_sha: str,
) -> tuple[dict[str, Any], dict[str, bytes]]:
    """The template context (without signatories and code files) and the SVG files."""
    figures, files = _figures(r, word, w)
    ctx: dict[str, Any] = {
        "device_type": f.text(r.header.device.type, "header.device.type"),
        "serial": f.text(r.header.device.serial, "header.device.serial"),
        "subtitle": TypstSafe(
            f"{f.text(r.header.device.type, 'header.device.type')} "
            f"{f.text(r.header.device.model, 'header.device.model')}, "
            f"{w('serial-word')} {f.text(r.header.device.serial, 'header.device.serial')}"
        ),
        "title_fields": T.title_fields(r, f, w, date),
        "site": T.site_rows(r, f, w),
        "accuracy": T.accuracy_table(r, f, w),
        "handheld": r.header.stand.placement_error is not None,
        "stand_estimate": stand_estimate_section(r, f, w),
        "sample_clock": sample_clock_note(r, f, w),
        "plan": T.plan_table(r, f, w),
        "plan_note": T.plan_note(r, f, w),
        "quality": T.quality_summary(r, f, w),
        "exclusions": T.quality_exclusions(r, f, w),
        "channels": _channels(r, f, w),
        "parameters_at": C.parameters_temperature(r, f, w),
        "canonical": _canonical(r, f, w),
        "budget": _budget(r, f, w),
        "figures": figures,
        "acceptance": C.acceptance_table(r, f, w),
        # The overall verdict follows the per-parameter decisions, not the stored flag.
        "verdict": verdict_context(r, f, w),
        "provenance": A.provenance_rows(r, f, w, results_sha),
        "raw_files": compact_hash_table(r.header.raw_files, "header.raw_files", f, w),
        "code_files": None,
    }
    if r.generated_code:
        ctx["code_files"] = A.hash_table(r.generated_code, "generated_code", f, w)
    return ctx, files
