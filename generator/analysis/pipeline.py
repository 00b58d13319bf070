"""The calibration run: service file and raw data in, one results file out.

service file → readers → one streaming pass (collect) → regression fit →
physical view, apply model → canonical method and noise → error budget →
Results → results file. Renderers and emitters start from the file.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from strapcal import results as R
from strapcal.analysis.budget.section import budget_section
from strapcal.analysis.canonical_dof import with_coverage
from strapcal.analysis.nuisance import stand_offsets
from strapcal.analysis.plan_design import time_base
from strapcal.analysis.sections import canonical_section, noise_curve, noise_section, run_canonical
from strapcal.analysis.uncertainty import annotate, combine
from strapcal.errors import StrapcalError
from strapcal.fit.assemble import apply_model, channel_fit, header, quality, verdict
from strapcal.fit.channels import ChannelSpec, fit_channels, specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.plausibility import check_plausible
from strapcal.fit.reference_temperature import reference_temperature
from strapcal.fit.sample_clock import SampleClock
from strapcal.fit.tick_steps import with_tick_steps
from strapcal.progress import Progress
from strapcal.readers import ServiceRawData, read_data
from strapcal.readers.confine import refuse_own_input
from strapcal.results.write import write_results
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.threads import one_blas_thread

RESULTS_NAME = "results.xml"


def _test_date(raw: ServiceRawData) -> str | None:
    """The date of test where the data records one (a block header field 'date')."""
    for fields in raw.headers.values():
        for key, value in fields.items():
            if key.lower() == "date" and value.strip():
                return value.strip()
    return None


def calibrate(
    service: ServiceFile,
    raw: ServiceRawData,
    quiet: bool = True,
    notes: list[str] | None = None,
    specs: Sequence[ChannelSpec] | None = None,
    with_budget: bool = True,
) -> R.Results:
    """Fit, analyse and assemble the results of one calibration run (in memory).

    What could not be done and why (a plan without the canonical positions) is
    appended to `notes`; the results then leave that section out. `specs` replaces
    the service file's model settings (e.g. a fixed degree, for the Monte Carlo);
    `with_budget` False leaves the budget section out (no σ elsewhere depends on it).
    """
    with one_blas_thread():  # the same bytes on every machine (strapcal.threads)
        return _calibrate(service, raw, quiet, notes, specs, with_budget)


def _calibrate(
    service: ServiceFile,
    raw: ServiceRawData,
    quiet: bool,
    notes: list[str] | None,
    specs: Sequence[ChannelSpec] | None,
    with_budget: bool,
) -> R.Results:
    if service.plan.kind == "hand-held":  # no stand: strapcal.analysis.handheld
        from strapcal.analysis.handheld import handheld_results  # its modules only here

        return handheld_results(service, raw, _test_date(raw), notes)[0]
    specs = list(specs) if specs is not None else specs_from_service(service)
    data = collect(service, raw, specs, quiet)
    declared = service  # the header records the stand as the service file declares it
    # the logged turns' rates rest on the time base, and on the fitted sample clock if any
    if data.clock is not None or service.stand.time_base_accuracy > 0.0:
        fitted = () if data.clock is None else (data.clock.relative_sigma, data.clock.dof)
        service = time_base(service, *fitted)
    specs = with_tick_steps(specs, data)  # a tick-ratio channel's effective LSB
    check_plausible(
        service, data.means, data.mean_inputs, {q.position: q.source for q in data.quality}
    )
    bar = Progress("fitting", 3, quiet)
    static = [p.name for p in service.plan.positions if p.kind == "static"]
    fits = fit_channels(data.accumulator, specs, service.model.cv_folds, service.path, static)
    # Every σ from here on is the combined one (strapcal.analysis.uncertainty).
    fits, found = combine(service, data, fits, specs, notes)
    # The canonical method's model correction and its σ rest on the ordinary regression
    # (strapcal.analysis.canonical.correction_stand propagates the stand errors through
    # its response to them): the joint fit's K̂ does not move with the offsets it
    # estimates, so with it the corrected values' stand part was wrong (bdus-d δ₁
    # spread/σ 0.29–1.68, benchmarks/nuisance.py --full).
    ordinary = fits
    # The stand's common offsets fitted with K where the service file asks for it.
    joint_groups: dict[str, tuple[R.BiasLengthGroup, ...]] = {}
    joint_chi2: dict[str, tuple[float, int, float]] = {}
    fits, stand_estimate = stand_offsets(service, data, fits, notes, joint_groups, joint_chi2)
    if stand_estimate is not None:  # the σ rest on the joint fit's length groups, if any,
        # and its residuals' adequacy is the joint fit's own (analysis.nuisance_checks)
        found = {
            c: replace(
                u,
                length_groups=joint_groups.get(c, ()),
                adequacy=joint_chi2.get(c, u.adequacy),
            )
            for c, u in found.items()
        }
    bar.step()
    logged = data.logged_temperature.record()
    # μ, β, the angles of a row with T features at T_ref, not at 0 K
    t_ref = reference_temperature(fits, logged, data.mean_temperature)
    at = None if t_ref is None else t_ref.value
    chans = [
        annotate(channel_fit(service.device.channel(f.channel), f, at), f, found.get(f.channel))
        for f in fits
    ]
    model = apply_model(service, fits)
    curve = noise_curve(service, data)
    canonical = run_canonical(service, data, curve, ordinary, at)  # at T_ref, as the fits
    if isinstance(canonical, StrapcalError):
        if notes is not None:
            notes.append(f"no canonical calibration: {canonical}")
        section = None
    else:
        section = with_coverage(
            service, data, canonical[0], ordinary, canonical_section(service, *canonical), at
        )
    bar.step()
    results = R.Results(
        # Every sample has a time (logged, or its index over the sample rate), so a
        # turning position's table angle is known at each sample: M(t), not k_c.
        header=header(
            declared,
            raw.file_sha256,
            "instantaneous",
            _test_date(raw),
            logged,
            t_ref,
        ),
        quality=quality(data.quality),
        fits=tuple(chans),
        apply_model=model,
        verdict=verdict(chans),
        canonical=section,
        noise=noise_section(service, curve),
        budget=budget_section(
            service, fits, chans, curve, section, data.mean_temperature, at, declared.stand.accuracy
        )
        if with_budget
        else None,
        warnings=tuple(raw.warnings) or None,
        simulated=raw.simulated,
        stand_estimate=stand_estimate,
        sample_clock=_clock_record(data.clock),
    )
    bar.step()
    return results


def calibrate_to_file(
    service_path: str,
    data_dir: str,
    out_dir: str,
    quiet: bool = False,
    *,
    allow_incomplete: bool = False,
    follow_symlinks: bool = False,
) -> Path:
    """Run `calibrate` and write `out_dir`/results.xml atomically; returns its path.

    `allow_incomplete`: incomplete positions become warnings in the results (and on
    stderr) instead of errors; `follow_symlinks`: raw files may be linked from
    outside `data_dir`.
    """
    service = load_service_file(service_path)
    raw = read_data(
        service, data_dir, allow_incomplete=allow_incomplete, follow_symlinks=follow_symlinks
    )
    path = Path(out_dir) / RESULTS_NAME
    inputs = [service_path] + [Path(data_dir) / rel for rel in raw.files]
    refuse_own_input(path, inputs, "results file")
    notes: list[str] = []
    results = calibrate(service, raw, quiet, notes)
    for note in notes:
        sys.stderr.write(f"strapcal: note: {note}\n")
    for warning in raw.warnings:
        sys.stderr.write(f"strapcal: warning: {warning}\n")
    path.parent.mkdir(parents=True, exist_ok=True)
    write_results(results, path)
    return path


def _clock_record(clock: SampleClock | None) -> R.SampleClock | None:
    """The results' record of the sample clock the turns' times were put on."""
    if clock is None:
        return None
    return R.SampleClock(
        clock.period,
        clock.nominal,
        clock.relative_sigma,
        clock.positions,
        tuple(clock.kept),
        clock.effective_positions,
        clock.resolution if clock.coarse else None,
    )
