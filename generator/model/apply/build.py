"""Build the apply model (what the on-board computer needs) from fitted K rows.

A channel's reading is its K row over monomial features of the inputs
(eq. 5: N = K·φ(R)). The apply step inverts that: from the C readings back to the
U inputs the channels sense. Its linear part is the pseudo-inverse of the
first-power block L of K, precomputed for every set of healthy channels that
still determines every sensed quantity.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.model.apply.limits import derive_limits
from strapcal.model.apply.magnitudes import plan_magnitudes
from strapcal.model.apply.spec import ApplyModel, ApplyRow, MaskTable
from strapcal.model.apply.structure import (
    ApplyStructure,
    NominalChannel,
    make_structure,
    nominal_linear_block,
    structure_inputs,
)
from strapcal.service import ServiceFile
from strapcal.service.features import GROUPS, INPUTS, feature_set, parse_feature

# Which inputs each channel kind senses (SPEC §3: a channel is a row of K).
SENSED: dict[str, str] = {"accelerometer": "a", "gyro": "w", "temperature": "T"}
# A table per mask is 2^C entries in the generated code: keep it small.
MAX_CHANNELS = 12
# Healthy axes whose (row-normalised) condition number exceeds this do not count
# as determining a quantity: the solve would amplify noise by that factor. Two
# nominally parallel axes differ by their misalignment (~1e-4 rad), which alone
# would pass a looser bound; a sound redundant geometry stays well below 100.
MAX_CONDITION = 100.0


def _fail(source: str, where: str, reason: str) -> StrapcalError:
    return StrapcalError(source, where, reason)


def _ordered_rows(
    channels: Sequence[tuple[str, str]], rows: Sequence[ApplyRow], source: str
) -> tuple[ApplyRow, ...]:
    """The rows in channel order, checked: one per channel, valid features."""
    by_id: dict[str, ApplyRow] = {}
    for row in rows:
        if row.channel in by_id:
            raise _fail(source, f"channel {row.channel}", "two K rows for one channel")
        if len(row.features) != len(row.coefficients):
            raise _fail(
                source,
                f"channel {row.channel}",
                f"{len(row.features)} features but {len(row.coefficients)} coefficients",
            )
        for name, value in zip(row.features, row.coefficients):
            try:
                parse_feature(name)
            except ValueError as err:
                raise _fail(source, f"channel {row.channel}", str(err)) from None
            if not np.isfinite(value):
                raise _fail(
                    source,
                    f"channel {row.channel}, feature {name}",
                    f"coefficient {value!r} is not finite",
                )
        by_id[row.channel] = row
    ids = [cid for cid, _ in channels]
    for cid in by_id:
        if cid not in ids:
            raise _fail(source, f"channel {cid}", "K row for a channel the device does not have")
    missing = [cid for cid in ids if cid not in by_id]
    if missing:
        raise _fail(source, f"channel {missing[0]}", "the channel has no K row")
    return tuple(by_id[cid] for cid in ids)


def _inputs(
    channels: Sequence[tuple[str, str]], rows: tuple[ApplyRow, ...], source: str
) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(unknowns, auxiliary), each in INPUTS order."""
    sensed: set[int] = set()
    for cid, kind in channels:
        if kind not in SENSED:
            raise _fail(source, f"channel {cid}", f"unknown channel kind {kind!r}")
        sensed.update(GROUPS[SENSED[kind]])
    used: set[int] = set()
    for row in rows:
        for name in row.features:
            used.update(k for k, e in enumerate(parse_feature(name).exponents) if e)
    unknowns = tuple(INPUTS[k] for k in sorted(sensed))
    auxiliary = tuple(INPUTS[k] for k in sorted(used - sensed))
    return unknowns, auxiliary


def linear_block(rows: Sequence[ApplyRow], unknowns: Sequence[str]) -> np.ndarray:
    """L (C × U): each row's coefficient of each unknown to the first power,
    in reading units per SI unit of the unknown."""
    L = np.zeros((len(rows), len(unknowns)))
    for c, row in enumerate(rows):
        for name, value in zip(row.features, row.coefficients):
            feat = parse_feature(name)
            if feat.degree == 1:
                k = feat.exponents.index(1)
                if INPUTS[k] in unknowns:
                    L[c, unknowns.index(INPUTS[k])] += value
    return L


def _determines(block: np.ndarray, need: int) -> bool:
    """True if the rows of `block` span `need` dimensions, well conditioned."""
    if block.shape[0] < need:
        return False
    norms = np.linalg.norm(block, axis=1)
    if np.any(norms == 0.0):
        block = block[norms > 0.0]
        norms = norms[norms > 0.0]
        if block.shape[0] < need:
            return False
    s = np.linalg.svd(block / norms[:, None], compute_uv=False)  # row scale is no information
    return bool(s[need - 1] > 0.0 and s[0] / s[need - 1] <= MAX_CONDITION)


def admissible(mask: int, kinds: Sequence[str], L: np.ndarray, unknowns: Sequence[str]) -> bool:
    """True if the healthy channels of `mask` determine every sensed quantity:
    per quantity (a, w, T), the healthy channels of the kind that senses it have
    full column rank on its unknowns, and the whole healthy L has rank U."""
    healthy = [c for c in range(len(kinds)) if mask >> c & 1]
    for kind, group in SENSED.items():
        cols = [unknowns.index(INPUTS[k]) for k in GROUPS[group] if INPUTS[k] in unknowns]
        if not cols:
            continue
        own = [c for c in healthy if kinds[c] == kind]
        if not _determines(L[np.ix_(own, cols)], len(cols)):
            return False
    return _determines(L[healthy], len(unknowns))


def column_scales(mask: int, L: np.ndarray) -> np.ndarray:
    """(U,) the norm of each unknown's column over the healthy rows of L (reading
    units per SI unit; 1 where a column is zero): D⁻¹ of `mask_table`."""
    healthy = [c for c in range(L.shape[0]) if mask >> c & 1]
    scale = np.linalg.norm(L[healthy], axis=0)
    return np.where(scale > 0.0, scale, 1.0)


def mask_table(mask: int, L: np.ndarray) -> MaskTable:
    """The pseudo-inverse of the healthy rows of L, embedded in U × C with zero
    columns for the unhealthy channels (SI unit per reading unit)."""
    C, U = L.shape
    healthy = [c for c in range(C) if mask >> c & 1]
    P = np.zeros((U, C))
    # The unknowns' columns differ in scale by ~1e7 (counts per m/s² against counts
    # per rad/s): the plain SVD's error, ε·κ(L), reached 1e-8 of a table's entries and
    # changed with the machine's LAPACK kernel. With full column rank (`admissible`),
    # pinv(L) = D·pinv(L·D) for any diagonal D > 0; D the inverse column norms makes
    # L·D's condition that of the geometry alone.
    scale = column_scales(mask, L)
    P[:, healthy] = np.linalg.pinv(L[healthy] / scale) / scale[:, None]
    return MaskTable(mask=mask, pinv=tuple(tuple(float(v) for v in r) for r in P))


def unit_masks(
    channels: Sequence[tuple[str, str]], rows: Sequence[ApplyRow], source: str
) -> tuple[tuple[ApplyRow, ...], tuple[str, ...], tuple[str, ...], tuple[MaskTable, ...]]:
    """(rows in channel order, unknowns, auxiliary, mask tables) of fitted rows:
    a table for every mask the fitted linear block admits, the all-healthy one
    first. No limits are involved (`strapcal.results.trust` compares these)."""
    if not 1 <= len(channels) <= MAX_CHANNELS:
        raise _fail(source, "channels", f"{len(channels)} channels, need 1..{MAX_CHANNELS}")
    ordered = _ordered_rows(channels, rows, source)
    unknowns, auxiliary = _inputs(channels, ordered, source)
    kinds = [kind for _, kind in channels]
    L = linear_block(ordered, unknowns)
    full = (1 << len(channels)) - 1
    if not admissible(full, kinds, L, unknowns):
        raise _fail(
            source,
            "K rows",
            "the channels do not determine every sensed "
            f"quantity ({', '.join(unknowns)}): the linear block is rank deficient",
        )
    masks = [full] + [m for m in range(full) if admissible(m, kinds, L, unknowns)]
    return ordered, unknowns, auxiliary, tuple(mask_table(m, L) for m in masks)


def build_apply_model(
    channels: Sequence[tuple[str, str]],
    rows: Sequence[ApplyRow],
    gauss_newton_steps: int,
    source: str = "calibration results",
    *,
    residual_sigma: Sequence[float],
    magnitude: Mapping[str, float],
) -> ApplyModel:
    """The ApplyModel of a device.

    `channels`: (id, kind) in device order, kind one of accelerometer, gyro,
    temperature. `rows`: one fitted K row per channel (reading units per SI unit
    of each feature). `gauss_newton_steps`: fixed number of Gauss-Newton steps
    for nonlinear rows (0..20). `source` names the file in error messages.
    `residual_sigma`: the fit's residual σ per sample of each channel (device
    order, reading units); `magnitude`: the largest input magnitude the plan
    applied per quantity ({"a": m/s², "w": rad/s, "T": K}); both set the limits
    behind the statuses (`strapcal.model.apply.limits`).
    """
    if not 0 <= gauss_newton_steps <= 20:
        raise _fail(source, "gauss-newton-steps", f"{gauss_newton_steps} is outside 0..20")
    ordered, unknowns, auxiliary, masks = unit_masks(channels, rows, source)
    C = len(channels)
    try:
        limits = derive_limits(C, unknowns, auxiliary, residual_sigma, magnitude)
    except ValueError as err:
        raise _fail(source, "residual sigma", str(err)) from None
    return ApplyModel(
        channels=tuple(cid for cid, _ in channels),
        unknowns=unknowns,
        auxiliary=auxiliary,
        rows=ordered,
        masks=masks,
        gauss_newton_steps=gauss_newton_steps,
        redundant=C > len(unknowns),
        limits=limits,
    )


def nominal_masks(
    channels: Sequence[NominalChannel], gauss_newton_steps: int, source: str = "service file"
) -> list[int]:
    """The masks admissible on the nominal geometry of `channels`, the all-healthy one
    first; StrapcalError (naming `source`) if the channels or the steps are not a
    device type's (the structure's checks, without its limits)."""
    if not 0 <= gauss_newton_steps <= 20:
        raise _fail(source, "gauss-newton-steps", f"{gauss_newton_steps} is outside 0..20")
    if not 1 <= len(channels) <= MAX_CHANNELS:
        raise _fail(source, "channels", f"{len(channels)} channels, need 1..{MAX_CHANNELS}")
    for ch in channels:
        if ch.kind not in SENSED:
            raise _fail(source, f"channel {ch.id}", f"unknown channel kind {ch.kind!r}")
        for name in ch.features:
            try:
                parse_feature(name)
            except ValueError as err:
                raise _fail(source, f"channel {ch.id}", str(err)) from None
    unknowns, _ = structure_inputs(channels)
    kinds = [ch.kind for ch in channels]
    L = nominal_linear_block(channels, unknowns)
    full = (1 << len(channels)) - 1
    if not admissible(full, kinds, L, unknowns):
        raise _fail(
            source,
            "channels",
            f"the nominal axes do not determine every sensed quantity ({', '.join(unknowns)})",
        )
    return [full] + [m for m in range(full) if admissible(m, kinds, L, unknowns)]


def build_structure(
    channels: Sequence[NominalChannel],
    gauss_newton_steps: int,
    magnitude: Mapping[str, float],
    source: str = "service file",
) -> ApplyStructure:
    """The apply structure of a device type from its nominal channels alone (no
    fitted value): unknowns, auxiliary inputs, the masks admissible on the
    nominal geometry, and the limits the plan sets (`magnitude` as in
    `build_apply_model`). `source` names the file in error messages."""
    masks = nominal_masks(channels, gauss_newton_steps, source)
    return make_structure(channels, gauss_newton_steps, masks, magnitude)


def _uses_temperature(service: ServiceFile) -> bool:
    """As `strapcal.fit.channels.uses_temperature` (the fit's input vector has T)."""
    if any(ch.kind == "temperature" for ch in service.device.channels):
        return True
    return any(
        "T" in cm.nonlinear or any("T" in t for t in (cm.terms or ()))
        for cm in service.model.channels
    )


def apply_structure(service: ServiceFile) -> ApplyStructure:
    """The structure-only entry point: the apply structure of the service file's
    device type, every channel with the features of the highest degree its
    channel model allows (a unit's fit may choose fewer), without fitted values."""
    temperature = _uses_temperature(service)
    channels = []
    for ch in service.device.channels:
        cm = service.model.for_channel(ch.id)
        degree = cm.degree if cm.degree is not None else cm.max_degree
        feats = feature_set(degree, cm.nonlinear, cm.terms, temperature, cm.drop)
        channels.append(
            NominalChannel(ch.id, ch.kind, ch.alpha_x, ch.alpha_z, tuple(f.name for f in feats))
        )
    return build_structure(
        channels, service.model.gauss_newton_steps, plan_magnitudes(service), service.path
    )
