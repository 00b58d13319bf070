"""From a results file to generated apply code: the ApplyModel stored in the
file, the traceability record (CodeMeta) from its header, `strapcal.codegen.emit`.

The code is made from the results file alone (SPEC §8: everything downstream
reads it), so the preamble can name the SHA-256 of exactly the bytes it came
from. The stored model is checked for consistency first: the XSD fixes the
form of the file, not that the pinv tables fit the channel count, and a
malformed table must be a user error, not a traceback inside an emitter.
"""

from __future__ import annotations

import hashlib
import math
import os
from pathlib import Path
from typing import Literal

from strapcal.codegen import CodeMeta, emit
from strapcal.errors import StrapcalError
from strapcal.model.apply.spec import ApplyModel
from strapcal.results import Results
from strapcal.results.trust import checked_results
from strapcal.service.features import INPUTS, parse_feature
from strapcal.version import __version__

Language = Literal["c", "ada"]
Scalar = Literal["double", "float"]


def code_meta(results: Results, results_sha256: str) -> CodeMeta:
    """The preamble record: device id / type / serial from the results header,
    the SHA-256 (hex) of the results file's bytes, the service file's SHA-256
    as the results record it, and the version of the strapcal that emits."""
    dev = results.header.device
    return CodeMeta(
        device_id=dev.id,
        device_type=dev.type,
        serial=dev.serial,
        results_sha256=results_sha256,
        service_sha256=results.header.service_file.sha256,
        tool_version=__version__,
    )


def _check_rows(model: ApplyModel, source: str) -> None:
    """One row per channel, in channel order, with parseable features and
    finite coefficients over the model's own inputs."""
    if tuple(r.channel for r in model.rows) != model.channels:
        raise StrapcalError(
            source,
            "apply-model",
            f"the K rows are not one per channel in device order ({', '.join(model.channels)})",
        )
    known = set(model.unknowns) | set(model.auxiliary)
    for row in model.rows:
        where = f"apply-model, row {row.channel}"
        if len(row.features) != len(row.coefficients):
            raise StrapcalError(
                source,
                where,
                f"{len(row.features)} features but {len(row.coefficients)} coefficients",
            )
        for name, value in zip(row.features, row.coefficients):
            try:
                feat = parse_feature(name)
            except ValueError as err:
                raise StrapcalError(source, where, str(err)) from None
            used = {INPUTS[k] for k, e in enumerate(feat.exponents) if e}
            if not used <= known:
                raise StrapcalError(
                    source,
                    f"{where}, feature {name}",
                    "uses an input that is neither unknown nor auxiliary",
                )
            if not math.isfinite(value):
                raise StrapcalError(
                    source, f"{where}, feature {name}", f"coefficient {value!r} is not finite"
                )


def _check_masks(model: ApplyModel, source: str) -> None:
    """Distinct masks within 2^C, the all-healthy one first, U × C finite tables."""
    C, U = len(model.channels), len(model.unknowns)
    full = (1 << C) - 1
    if not model.masks or model.masks[0].mask != full:
        raise StrapcalError(
            source,
            "apply-model, masks",
            f"the first mask table must be the all-healthy mask {full}",
        )
    seen: set[int] = set()
    for t in model.masks:
        where = f"apply-model, mask-table {t.mask}"
        if not 0 < t.mask <= full or t.mask in seen:
            raise StrapcalError(source, where, f"mask outside 1..{full} or given twice")
        seen.add(t.mask)
        if len(t.pinv) != U or any(len(r) != C for r in t.pinv):
            raise StrapcalError(source, where, f"pinv is not {U} × {C} (unknowns × channels)")
        if not all(math.isfinite(v) for r in t.pinv for v in r):
            raise StrapcalError(source, where, "pinv has a non-finite entry")


def _check_limits(model: ApplyModel, source: str) -> None:
    """The status limits exist, fit the model's sizes and are positive and finite."""
    lim = model.limits
    where = "apply-model, limits"
    if lim is None:
        raise StrapcalError(
            source,
            "apply-model",
            "no limits (the results file predates them): recalibrate to generate apply code",
        )
    C, U, A = len(model.channels), len(model.unknowns), len(model.auxiliary)
    sizes = {
        "residual-sigma": (lim.residual_sigma, C),
        "output-range": (lim.output_range, U),
        "auxiliary-range": (lim.auxiliary_range, A),
        "chi2-threshold": (lim.chi2_threshold, max(C - U, 0)),
        "step-tolerance": ((lim.step_tolerance,), 1),
    }
    for name, (values, n) in sizes.items():
        if len(values) != n:
            raise StrapcalError(source, f"{where}, {name}", f"{len(values)} values, need {n}")
        if not all(math.isfinite(v) and v > 0.0 for v in values):
            raise StrapcalError(source, f"{where}, {name}", "a value is not positive and finite")


def check_apply_model(model: ApplyModel, source: str) -> None:
    """Raise StrapcalError (naming `source` and the element) unless `model` is
    consistent enough to emit: rows, inputs, mask tables, step count."""
    if not model.channels or not model.unknowns:
        raise StrapcalError(source, "apply-model", "no channels or no unknowns")
    if set(model.unknowns) & set(model.auxiliary) or not set(model.unknowns) | set(
        model.auxiliary
    ) <= set(INPUTS):
        raise StrapcalError(
            source,
            "apply-model",
            "unknowns and auxiliary inputs overlap or name an input that does not exist",
        )
    if not 0 <= model.gauss_newton_steps <= 20:
        raise StrapcalError(
            source,
            "apply-model, gauss-newton-steps",
            f"{model.gauss_newton_steps} is outside 0..20",
        )
    _check_rows(model, source)
    _check_masks(model, source)
    _check_limits(model, source)


def read_for_code(results_path: str | os.PathLike[str]) -> tuple[bytes, Results]:
    """The bytes of the results file at `results_path` and its Results, sealed,
    trusted (strapcal.results.trust) and with a consistent apply model; every
    emitter starts here."""
    name = str(results_path)
    try:
        data = Path(results_path).read_bytes()
    except OSError as exc:
        raise StrapcalError(name, "", f"cannot read results: {exc.strerror or exc}") from exc
    results = checked_results(data, name)
    check_apply_model(results.apply_model, name)
    return data, results


def generate_code(
    results_path: str | os.PathLike[str],
    lang: Language,
    out_dir: str | os.PathLike[str],
    scalar: Scalar = "double",
) -> list[Path]:
    """Emit the apply sources of `lang` ("c" or "ada") for the results file at
    `results_path` into `out_dir`; `scalar` "double" or "float" (32-bit).
    Returns the paths written. Same file bytes → same output bytes."""
    data, results = read_for_code(results_path)
    meta = code_meta(results, hashlib.sha256(data).hexdigest())
    try:
        return emit(results.apply_model, meta, lang, out_dir, scalar)
    except OSError as exc:
        raise StrapcalError(
            str(out_dir), "", f"cannot write generated code: {exc.strerror or exc}"
        ) from exc
