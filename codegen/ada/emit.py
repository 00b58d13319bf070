"""Ada 2012 apply sources: `<prefix>_apply.ads` and `<prefix>_apply.adb`
(GNAT file naming: the unit name in lower case)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from strapcal.atomic import write_bytes
from strapcal.codegen import (
    CodeMeta,
    Tables,
    preamble_lines,
    prefix,
    rounding,
    shape_context,
    tables,
)
from strapcal.codegen.ada.config import AdaConfig
from strapcal.codegen.literals import ada_real
from strapcal.codegen.names import ada_comment_text, ada_name
from strapcal.codegen.rows_cache import printed_rows_cached
from strapcal.codegen.templates import render
from strapcal.model.apply.limits import GUARD, ROUNDING_ULPS
from strapcal.model.apply.spec import ApplyModel


def _aggregate(values: list, depth: int = 1) -> str:
    """A named array aggregate, `(1 => a, 2 => b)`: named because Ada has no
    positional aggregate of one element."""
    if depth == 1:
        return "(" + ", ".join(f"{i + 1} => {v}" for i, v in enumerate(values)) + ")"
    return (
        "("
        + ", ".join(f"{i + 1} => {_aggregate(v, depth - 1)}" for i, v in enumerate(values))
        + ")"
    )


def _numbers(t: Tables, lit: Callable[[float], str], scalar: str) -> dict[str, object]:
    C = len(t.K1)
    return {
        "pinv": [[_aggregate([lit(v) for v in row]) for row in table] for table in t.pinv],
        "table_of_mask": ", ".join(
            f"{m} => {i + 1}" for m, i in enumerate(t.table_of_mask) if i >= 0
        )
        + ", others => 0",
        "K1": [lit(v) for v in t.K1],
        "K_aux": [[lit(v) for v in row] for row in t.K_aux],
        "K_lin": [[lit(v) for v in row] for row in t.K_lin],
        "scales": _aggregate([lit(v) for v in t.scales]),
        "guard_box": _aggregate([lit(v) for v in t.guard_box]),
        "bits": _aggregate([str(1 << c) for c in range(C)]),
        "nonlinear": str(t.nonlinear),
        "reading_limit": [lit(v) for v in t.reading_limit],
        "sigma2": [lit(v) for v in t.sigma2],
        "chi2": [lit(v) for v in t.chi2],
        "isolation": [[lit(v) for v in row] for row in t.isolation],
        "aggregate": _aggregate,
        "output_range": [lit(v) for v in t.output_range],
        "aux_range": [lit(v) for v in t.aux_range],
        "step_tolerance": lit(t.step_tolerance),
        "pivot_min": lit(t.pivot_min),
        "rounding": lit(rounding(scalar)),
        "rounding_ulps": f"{ROUNDING_ULPS:g}",
        "guard": f"{GUARD:g}",
    }


def context(model: ApplyModel, meta: CodeMeta, config: AdaConfig) -> dict[str, object]:
    """Everything the Ada templates read."""

    def lit(v: float) -> str:
        return ada_real(v, config.scalar)

    t = tables(model)
    unit = prefix(meta) + "_apply"
    ctx = shape_context(model, t)
    ctx.update(
        {
            "file": unit,
            "package": ada_name(unit),
            "real_type": config.real_type,
            "zero": lit(0.0),
            "channels": [ada_comment_text(c) for c in model.channels],
            "masks": [f"16#{m:X}#" for m in t.masks],
            "routine": False,  # the baked form: tables as constants
        }
    )
    # AdaPrinter.literal's text, without the printer: SymPy loads only for nonlinear rows
    ctx.update(_numbers(t, lambda v: ada_real(v, config.scalar), config.scalar))
    if ctx["gauss_newton"]:  # SymPy only for nonlinear rows not printed before
        ctx.update(printed_rows_cached(model, "ada", config.scalar))
    return ctx


def _render(
    template: str, meta: CodeMeta, ctx: dict[str, object], path: Path, **extra: object
) -> Path:
    preamble = [ada_comment_text(line) for line in preamble_lines(meta, template)]
    write_bytes(path, render(template, preamble=preamble, **ctx, **extra).encode("utf-8"))
    return path


def emit_ada(
    model: ApplyModel, meta: CodeMeta, out_dir: Path, scalar: str = "double"
) -> list[Path]:
    """Write the package spec and body into `out_dir`; returns their paths."""
    ctx = context(model, meta, AdaConfig(scalar))  # type: ignore[arg-type]
    return [
        _render(f"ada/apply.{ext}.j2", meta, ctx, out_dir / f"{ctx['file']}.{ext}")
        for ext in ("ads", "adb")
    ]


def emit_ada_test_main(
    model: ApplyModel,
    meta: CodeMeta,
    out_dir: Path,
    scalar: str = "double",
    tolerance: float = 1e-12,
) -> Path:
    """Write the procedure `<Package>_Test` that checks Apply against a vector
    file (first argument); exit status success when every case agrees."""
    ctx = context(model, meta, AdaConfig(scalar))  # type: ignore[arg-type]
    return _render(
        "ada/test_main.adb.j2",
        meta,
        ctx,
        out_dir / f"{ctx['file']}_test.adb",
        tolerance=ada_real(tolerance),
    )
