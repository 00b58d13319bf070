"""Monte Carlo (strapcal.analysis.montecarlo), the in-memory run and the analysis commands."""

from __future__ import annotations

import csv
import dataclasses
import io
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from strapcal.analysis.montecarlo.parallel import parallel_map
from strapcal.analysis.montecarlo.report import run_montecarlo
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.stand_requirements import (
    nominal_analyses,
    stand_requirements,
    tolerance_budget,
    with_accuracy,
)
from strapcal.cli import app as cli
from strapcal.cli.demo import example_file
from strapcal.errors import StrapcalError
from strapcal.fit.channels import fit_channels, specs_from_service
from strapcal.fit.collect import collect
from strapcal.readers import read_data
from strapcal.results import STAND_PARAMETERS
from strapcal.service import StandAccuracy
from strapcal.simulate.files import simulate
from strapcal.simulate.inmemory import (
    fit_in_memory,
    fixed_degree,
    white_noise_only,
    without_bias_instability,
)
from test_truth_recovery import NO_STAND_ERRORS, example, reduced


def small_case():  # type: ignore[no-untyped-def]
    """Reduced bib plan, white noise, no stand accuracy: a quick, well-posed run."""
    service, truth = example("bib")
    service = without_bias_instability(reduced(service))
    return (
        service,
        white_noise_only(truth),
        fixed_degree(specs_from_service(service), [2, 2, 2, 1, 1, 1]),
    )


def test_in_memory_run_equals_the_file_pipeline(tmp_path: Path) -> None:
    """Same seed: the in-memory samples are the files' samples, read back (bdus-v:
    binary frames; bib: text with a logged table angle in whole µdeg)."""
    for name in ("bdus-v", "bib"):
        service, truth = example(name)
        service = reduced(service, (60.0,) if name == "bdus-v" else (30.0,))
        simulate(service, truth, tmp_path / name, 3)
        specs = specs_from_service(service)
        disk = collect(service, read_data(service, tmp_path / name), specs, quiet=True)
        fits = fit_channels(disk.accumulator, specs, service.model.cv_folds, service.path)
        mem = fit_in_memory(service, truth, 3)
        for a, b in zip(fits, mem.fits):
            assert a.degree == b.degree
            np.testing.assert_allclose(b.coefficients, a.coefficients, rtol=1e-12, atol=0)
        for pos in disk.means:
            np.testing.assert_array_equal(mem.means[pos], disk.means[pos])
        assert mem.realised_rate == pytest.approx(disk.realised_rate, rel=1e-12)


def _at_first_position(service, seq) -> list[float]:  # type: ignore[no-untyped-def]
    common, own = draw_stand_errors(service, seq)
    first = own[service.plan.positions[0].name]
    return [getattr(common, n) + getattr(first, n) for n in STAND_PARAMETERS]


def test_stand_error_draws_follow_the_accuracy() -> None:
    """Common ⊕ per-position ("both"): one position's total error is N(0, δs²)."""
    service, _ = example("bib")
    assert service.stand.error_model == "both"
    draws = np.array([_at_first_position(service, s) for _, s in run_seeds(11, 2000)])
    acc = np.array([getattr(service.stand.accuracy, n) for n in STAND_PARAMETERS])
    assert np.all(np.abs(draws.mean(axis=0)) < 4 * acc / np.sqrt(2000))
    np.testing.assert_allclose(draws.std(axis=0), acc, rtol=0.08)
    # Independent parameters: no correlation beyond sampling (|r| < 4/√n).
    r = np.corrcoef(draws.T)
    assert np.all(np.abs(r[~np.eye(8, dtype=bool)]) < 4 / np.sqrt(2000))


def test_run_seeds_are_distinct_and_reproducible() -> None:
    a, b = run_seeds(3, 50), run_seeds(3, 50)
    assert [s for s, _ in a] == [s for s, _ in b]
    assert len({s for s, _ in a}) == 50
    assert [s for s, _ in run_seeds(4, 50)] != [s for s, _ in a]


@cache
def bdus_v_analyses() -> tuple:  # type: ignore[type-arg]
    """The nominal error analyses of bdus-v (computed once for the module)."""
    return tuple(nominal_analyses(example("bdus-v")[0]))


def _square(ctx: int, item: int) -> int:
    return ctx * item * item


def test_parallel_map_keeps_item_order() -> None:
    assert list(parallel_map(_square, 2, list(range(9)), jobs=2)) == [2 * k * k for k in range(9)]
    assert list(parallel_map(_square, 2, [3], jobs=2)) == [18]


def test_report_does_not_depend_on_jobs() -> None:
    """6 runs, white noise, a ψM accuracy of 3e-5 rad (6″) as the only stand error:
    jobs 1 and 2 give the same report, and the drawn ψM error is felt. (The spread
    against the printed σ: tests/test_uncertainty.py.)"""
    service, truth, specs = small_case()
    service = dataclasses.replace(
        service, stand=dataclasses.replace(service.stand, accuracy=StandAccuracy(psi_m=3e-5))
    )
    one = run_montecarlo(service, truth, 6, 9, jobs=1, specs=specs)
    two = run_montecarlo(service, truth, 6, 9, jobs=2, specs=specs)
    assert one.rows == two.rows
    for method in one.errors:
        for ch in one.errors[method]:
            np.testing.assert_array_equal(one.errors[method][ch], two.errors[method][ch])
    assert one.degrees == {"A1": 2, "A2": 2, "A3": 2, "G1": 1, "G2": 1, "G3": 1}
    row = next(
        r for r in one.rows if (r.method, r.channel, r.parameter) == ("regression", "G1", "delta_1")
    )
    assert row.empirical > 100 * 4.5e-8  # the white-noise part alone is 4.5e-8
    assert len(one.rows) == 6 * 7 + 3 * 4 + 3 * 7


def test_too_few_runs_is_a_user_error() -> None:
    service, truth, specs = small_case()
    with pytest.raises(StrapcalError, match="at least 2"):
        run_montecarlo(service, truth, 1, 1, specs=specs)


def test_montecarlo_command(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "mc.csv"
    code = cli.main(
        [
            "montecarlo",
            str(example_file("bdus-v", "service.xml")),
            "--truth",
            str(example_file("bdus-v", "truth.xml")),
            "--runs",
            "2",
            "--seed",
            "4",
            "--jobs",
            "1",
            "--out",
            str(out),
            "--quiet",
        ]
    )
    assert code == 0
    text = capsys.readouterr().out
    assert "Monte Carlo: 2 runs, seed 4" in text and "regression  G1" in text
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert {r["method"] for r in rows} == {"regression", "canonical"}
    assert len(rows) == 2 * 4 * 7
    assert all(float(r["predicted"]) > 0 for r in rows)


def test_montecarlo_command_rejects_bad_jobs(capsys: pytest.CaptureFixture[str]) -> None:
    code = cli.main(
        [
            "montecarlo",
            str(example_file("bib", "service.xml")),
            "--truth",
            str(example_file("bib", "truth.xml")),
            "--jobs",
            "0",
        ]
    )
    assert code == 1 and "--jobs" in capsys.readouterr().err


def test_budget_command(capsys: pytest.CaptureFixture[str]) -> None:
    service = str(example_file("bdus-v", "service.xml"))
    assert cli.main(["budget", service]) == 0
    text = capsys.readouterr().out
    assert "Largest admissible stand error" in text and "psi_m" in text
    assert cli.main(["budget", service, "--format", "csv"]) == 0
    rows = list(csv.reader(io.StringIO(capsys.readouterr().out)))
    stand = [r for r in rows if r[0] == "stand"]
    tol = [r for r in rows if r[0] == "tolerance"]
    assert [r[1] for r in stand] == list(STAND_PARAMETERS)
    assert len(tol) == 4 * 7 and all(r[-1] == "pass" for r in tol)


def test_nominal_budget_predicts_the_calibrations_sigma() -> None:
    """The budget's σ_noise (nominal parameters, noise from the noise density) is the
    σ a white-noise calibration of the same plan reports, within 3 % (the true β, the
    estimated σ and the nonlinear terms differ a little)."""
    from strapcal.analysis.plan_design import plan_design
    from strapcal.analysis.regression_errors import channel_errors

    service, truth = example("bdus-v")
    truth = white_noise_only(truth)
    nominal = {a.channel: a for a in bdus_v_analyses()}
    run = fit_in_memory(service, truth, 5, quantise=False, stand_errors=NO_STAND_ERRORS)
    design = plan_design(service)
    for f in run.fits:
        fitted = channel_errors(
            service, design, f.channel, f.features, f.coefficients, f.covariance, f.sigma
        )
        np.testing.assert_allclose(nominal[f.channel].sigma_noise, fitted.sigma_noise, rtol=0.03)


def test_admissible_rate_error_uses_up_the_limiting_tolerance() -> None:
    service, _ = example("bdus-v")
    analyses = bdus_v_analyses()
    req = {r.parameter: r for r in stand_requirements(service, analyses)}["rate"]
    acc = with_accuracy(service.stand.accuracy, "rate", req.admissible)
    limiting = [
        t
        for t in tolerance_budget(service, analyses, acc)
        if (t.channel, t.parameter) == (req.limiting_channel, req.limiting_parameter)
    ]
    assert len(limiting) == 1 and limiting[0].ratio == pytest.approx(1.0, rel=1e-9)
