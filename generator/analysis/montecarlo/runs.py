"""One Monte Carlo run (strapcal.analysis.montecarlo): its context, seeds, stand-error
draw and both methods' estimates."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.canonical.positions import CanonicalSubset, find_canonical
from strapcal.errors import StrapcalError
from strapcal.fit.assemble import linear_part
from strapcal.fit.channels import ChannelFit, ChannelSpec, specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.model.physical import NAMES, physical_values, physical_view
from strapcal.results import STAND_PARAMETERS
from strapcal.service import ServiceFile
from strapcal.simulate.inmemory import InMemoryRun, fit_in_memory, fixed_degree
from strapcal.simulate.truth import Truth


@dataclass(frozen=True)
class Context:
    """What every run needs: the service file, the truth, the fixed-degree specs and
    the canonical subset (None: the plan has none, the canonical method is left out)."""

    service: ServiceFile
    truth: Truth
    specs: tuple[ChannelSpec, ...]
    subset: CanonicalSubset | None


@dataclass(frozen=True)
class RunEstimates:
    """One run's estimates: method → channel → parameter values (NAMES order; SI,
    β SI per reading unit; NaN where a method does not estimate the parameter)."""

    values: dict[str, dict[str, np.ndarray]]


def run_seeds(seed: int, runs: int) -> list[tuple[int, np.random.SeedSequence]]:
    """Per run: the simulator's integer seed and the stand errors' seed sequence."""
    out = []
    for child in np.random.SeedSequence(seed).spawn(runs):
        sim, stand = child.spawn(2)
        out.append((int(sim.generate_state(1, np.uint32)[0]), stand))
    return out


def draw_stand_errors(service: ServiceFile, seq: np.random.SeedSequence) -> StandErrors:
    """One draw of every stand error, N(0, accuracy²) (SI; rate relative)."""
    rng = np.random.default_rng(seq)
    acc = service.stand.accuracy
    return StandErrors(
        **{n: float(getattr(acc, n) * rng.standard_normal()) for n in STAND_PARAMETERS}
    )


def linear_row(fit: ChannelFit) -> tuple[np.ndarray, np.ndarray]:
    """The linear sub-row of a fit (CANONICAL_FEATURES order) and its covariance."""
    return linear_part(fit)


def regression_values(service: ServiceFile, fits: Sequence[ChannelFit]) -> dict[str, np.ndarray]:
    """The physical view of each accelerometer / gyro fit's linear part (NAMES order)."""
    out = {}
    for f in fits:
        if f.kind in NAMES:
            ch = service.device.channel(f.channel)
            out[f.channel] = np.array(
                physical_view(
                    f.kind, linear_row(f)[0], nominal=(ch.alpha_x, ch.alpha_z), channel=f.channel
                ).values
            )
    return out


def canonical_values(ctx: Context, run: InMemoryRun) -> dict[str, np.ndarray]:
    """The canonical estimates of the run, in NAMES order (cross terms NaN for
    accelerometers: the canonical model has none)."""
    from strapcal.analysis.canonical.method import canonical_calibration

    if ctx.subset is None:
        return {}
    service = ctx.service
    result = canonical_calibration(
        service.device,
        service.stand,
        ctx.subset,
        run.means,
        run.realised_rate or None,
        source=service.path,
    )
    out = {}
    for ch in result.channels:
        names = NAMES[ch.kind]
        phys = dict(ch.physical)
        # The misalignment about the nominal axis, from the canonical K row itself.
        nominal = service.device.channel(ch.channel)
        view = physical_values(ch.kind, np.array(ch.k_row), (nominal.alpha_x, nominal.alpha_z))[0]
        phys.update({n: float(view[names.index(n)]) for n in ("delta_1", "delta_2")})
        out[ch.channel] = np.array([phys.get(n, np.nan) for n in names])
    return out


def one_run(
    ctx: Context, seeds: tuple[int, np.random.SeedSequence]
) -> tuple[RunEstimates, InMemoryRun]:
    """Simulate and calibrate one run (both methods)."""
    sim_seed, stand_seq = seeds
    errors = draw_stand_errors(ctx.service, stand_seq)
    run = fit_in_memory(ctx.service, ctx.truth, sim_seed, stand_errors=errors, specs=ctx.specs)
    values = {
        "regression": regression_values(ctx.service, run.fits),
        "canonical": canonical_values(ctx, run),
    }
    return RunEstimates(values), run


def estimates_only(ctx: Context, seeds: tuple[int, np.random.SeedSequence]) -> RunEstimates:
    """One run's estimates only (the runs after run 0)."""
    return one_run(ctx, seeds)[0]


def make_context(
    service: ServiceFile, truth: Truth, specs: Sequence[ChannelSpec] | None = None
) -> tuple[Context, tuple[str, ...]]:
    """The runs' context: each channel's degree fixed (as given, else as a noisy
    calibration on the nominal stand chooses by cross-validation) and the canonical
    subset; notes say what is left out and why."""
    base = list(specs) if specs is not None else specs_from_service(service)
    if all(s.degree is not None for s in base):
        degrees = [int(s.degree) for s in base]  # type: ignore[arg-type]
    else:
        probe = fit_in_memory(
            service, truth, run_seeds(0, 1)[0][0], stand_errors=StandErrors(), specs=base
        )
        degrees = [f.degree for f in probe.fits]
    needs_turning = any(c.kind == "gyro" for c in service.device.channels)
    try:
        subset: CanonicalSubset | None = find_canonical(
            service.plan, service.stand, require_turning=needs_turning, source=service.path
        )
        notes: tuple[str, ...] = ()
    except StrapcalError as exc:
        subset, notes = None, (f"canonical method left out: {exc.reason}",)
    return Context(service, truth, tuple(fixed_degree(base, degrees)), subset), notes
