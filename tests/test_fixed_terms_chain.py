"""Fixed terms through the chain (issue 12 item 4): bdus-d's G1 with its g-sensitivity
a_x and its w_x^3 held at given values. Noise-free they recover the truth to 1e-9;
the degrees of freedom and the adequacy test count the estimated coefficients only;
the canonical model bias sees a fixed w_x^3 like a fitted one; the results file
records the fixed terms and reads them back; the protocol says "fixed"; the apply
model, the baked C code and the flight routine with its table use the fixed value."""

from __future__ import annotations

import dataclasses
import re
import shutil
import subprocess
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from strapcal.analysis.canonical.correction import higher_degree_parts
from strapcal.analysis.canonical.positions import find_canonical
from strapcal.analysis.pipeline import calibrate
from strapcal.cli.demo import example_file
from strapcal.codegen import emit
from strapcal.codegen.c.emit import emit_c_test_main
from strapcal.codegen.c.routine_emit import emit_c_routine, emit_c_routine_test_main
from strapcal.codegen.flight import generate_table, service_structure
from strapcal.codegen.run import code_meta
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.render import i18n
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.tables import coefficient_table
from strapcal.render.typst.escape import markup
from strapcal.results.read import load_results
from strapcal.results.write import write_results
from strapcal.service import ServiceFile
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.simulate.forward import true_k_row
from strapcal.simulate.inmemory import fit_in_memory, simulated_raw
from strapcal.simulate.truth import Truth, load_truth
from test_codegen_examples import example_cases
from vectors import write_vectors

FIXED = ("a_x", "w_x^3")
UNIT = {"a_x": "reading/(m/s^2)", "w_x^3": "reading/(rad/s)^3"}
C_FLAGS = ["-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O2"]
needs_gcc = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")


@cache
def _truth_row() -> tuple[tuple[str, ...], np.ndarray]:
    sf = load_service_file(str(example_file("bdus-d", "service.xml")))
    truth = load_truth(str(example_file("bdus-d", "truth.xml")), sf)
    spec = dataclasses.replace(specs_from_service(sf)[0], degree=3)
    feats = spec.features(3)
    K = true_k_row("gyro", truth.channels[0], list(feats), convention=sf.stand.gravity_convention)
    return tuple(f.name for f in feats), np.asarray(K)


def _values(offset: float = 0.0) -> dict[str, float]:
    names, K = _truth_row()
    return {n: float(K[names.index(n)]) + offset for n in FIXED}


@cache
def _setup(tmp: str = "") -> tuple[ServiceFile, Truth, Path]:
    """bdus-d with every gyro at degree 3, G1 holding a_x and w_x^3 at the truth."""
    import tempfile

    work = Path(tmp or tempfile.mkdtemp(prefix="strapcal-fixed-"))
    fixes = "".join(
        f'\n      <fix term="{n}" value="{v!r}" unit="{UNIT[n]}"/>' for n, v in _values().items()
    )
    text = example_file("bdus-d", "service.xml").read_text("utf-8")
    text = re.sub(
        r"<channel-model .*?/>",
        f'<channel-model channels="G1" degree="3" nonlinear="w">{fixes}\n    </channel-model>\n'
        '    <channel-model channels="G2 G3 G4" degree="3" nonlinear="w"/>',
        text,
        count=1,
        flags=re.S,
    )
    path = work / "service.xml"
    path.write_text(text, "utf-8")
    service = load_service_file(str(path))
    truth = load_truth(str(example_file("bdus-d", "truth.xml")), service)
    return service, truth, work


def test_noise_free_recovery_with_fixed_terms_at_the_truth() -> None:
    service, truth, _ = _setup()
    assert dict(service.model.for_channel("G1").fixed) == _values()
    run = fit_in_memory(service, truth, 1, noise=False, quantise=False, stand_errors=StandErrors())
    g1, g2 = run.fits[0], run.fits[1]
    names, K = _truth_row()
    assert g1.features == names and g1.fixed == FIXED
    acc = run.collected.accumulator
    scale = acc.feature_scale[acc.columns([parse_feature(n) for n in names])]
    contrib = np.abs(K) * scale
    err = np.abs(g1.coefficients - K) * scale
    assert np.all(err <= 1e-9 * contrib.max()), err / contrib.max()
    big = contrib >= 1e-3 * contrib.max()
    assert np.all(err[big] <= 1e-9 * contrib[big])
    for n in FIXED:  # the value itself, σ 0
        j = names.index(n)
        assert g1.coefficients[j] == _values()[n] and not np.any(g1.covariance[j])
    # degrees of freedom: two fewer estimated coefficients than G2 (same features)
    assert len(g1.features) == len(g2.features)
    assert g1.dof == g2.dof + 2 and g1.rank == g2.rank - 2


def test_the_canonical_correction_sees_a_fixed_term_like_a_fitted_one() -> None:
    """Fit G1 freely (with noise), then hold w_x^3 at the fitted value: every other
    coefficient and the higher-degree part the canonical correction removes from each
    position mean stay the same; without the w_x^3 term that part changes, so the
    comparison can fail."""
    service, truth, _ = _setup()
    free_model = dataclasses.replace(
        service.model.for_channel("G1"), fixed=()
    )  # same degree, nothing fixed
    free = _with_g1(service, free_model)
    run = fit_in_memory(free, truth, 3, stand_errors=StandErrors())
    j = run.fits[0].features.index("w_x^3")
    value = float(run.fits[0].coefficients[j])
    held = _with_g1(service, dataclasses.replace(free_model, fixed=(("w_x^3", value),)))
    run_h = fit_in_memory(held, truth, 3, stand_errors=StandErrors())
    assert run_h.fits[0].fixed == ("w_x^3",)
    acc = run.collected.accumulator
    scale = acc.feature_scale[acc.columns([parse_feature(n) for n in run.fits[0].features])]
    contrib = np.abs(run.fits[0].coefficients) * scale
    err = np.abs(run_h.fits[0].coefficients - run.fits[0].coefficients) * scale
    assert np.all(err <= 1e-9 * contrib.max()), err / contrib.max()
    subset = find_canonical(held.plan, held.stand, require_turning=True)
    a = higher_degree_parts(free, run.collected, run.fits, subset)["G1"]
    b = higher_degree_parts(held, run_h.collected, run_h.fits, subset)["G1"]
    assert a.phi.keys() == b.phi.keys()
    parts_a = np.array([a.part(n) for n in a.phi])
    parts_b = np.array([b.part(n) for n in a.phi])
    assert np.abs(parts_a).max() > 0
    np.testing.assert_allclose(parts_b, parts_a, rtol=1e-7, atol=1e-12 * np.abs(parts_a).max())
    coef = run_h.fits[0].coefficients.copy()
    coef[j] = 0.0
    without = [dataclasses.replace(run_h.fits[0], coefficients=coef), *run_h.fits[1:]]
    c = higher_degree_parts(held, run_h.collected, without, subset)["G1"]
    parts_c = np.array([c.part(n) for n in a.phi])
    assert np.abs(parts_c - parts_b).max() > 0.1 * np.abs(parts_b).max()


def _with_g1(service: ServiceFile, cm) -> ServiceFile:
    chans = tuple(cm if c.channel == "G1" else c for c in service.model.channels)
    return dataclasses.replace(service, model=dataclasses.replace(service.model, channels=chans))


@cache
def _results() -> tuple[Path, Path]:
    service, truth, work = _setup()
    results = calibrate(service, simulated_raw(service, truth, 2), with_budget=False)
    path = work / "results.xml"
    write_results(results, path)
    return work / "service.xml", path


def test_the_results_record_the_fixed_terms_and_read_them_back() -> None:
    _, path = _results()
    r = load_results(path)
    g1 = r.fits[0]
    assert g1.fixed_terms is not None and r.fits[1].fixed_terms is None
    got = {t.feature: (t.value, t.unit) for t in g1.fixed_terms}
    assert got == {n: (v, UNIT[n]) for n, v in _values().items()}
    for n, v in _values().items():
        j = g1.features.index(n)
        assert g1.coefficients[j] == v and not any(g1.covariance[j])
        assert r.apply_model.rows[0].coefficients[r.apply_model.rows[0].features.index(n)] == v
    # the adequacy test counts the estimated coefficients only (P − F)
    service = load_service_file(str(_results()[0]))
    assert g1.adequacy_dof == r.fits[1].adequacy_dof + 2
    assert g1.adequacy_dof == len(service.plan.positions) - (len(g1.features) - len(FIXED))
    assert g1.dof == r.fits[1].dof + 2


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_the_protocol_says_fixed_for_each_fixed_term(lang: str) -> None:
    r = load_results(_results()[1])
    word = markup(i18n.word("held-fixed", lang))
    for i in (0, 1):
        rows = coefficient_table(r, i, Formatter(), lambda key: markup(i18n.word(key, lang)))
        assert str(rows.rows).count(f"[{word}]") == (len(FIXED) if i == 0 else 0)


def _run(cmd: list[str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=180)


@needs_gcc
def test_generated_c_agrees_with_python_on_a_fixed_term() -> None:
    """The baked code and the flight routine with the unit's table, compiled, give the
    Python reference's answers on every position under every mask; the routine's
    table holds the fixed value (it is a unit's coefficient, not the type's)."""
    service_path, results_path = _results()
    r = load_results(results_path)
    service = load_service_file(str(service_path))
    model = r.apply_model
    work = results_path.parent
    cases = example_cases(service, model)
    vectors = write_vectors(work / "vectors.txt", model, cases)
    expect = f"{len(cases)} cases, 0 failures"
    baked = work / "baked"
    meta = code_meta(r, "0" * 64)
    emit(model, meta, "c", baked, "double")
    emit_c_test_main(model, meta, baked, "double", 1e-12)
    sources = sorted(p.name for p in baked.glob("*.c"))
    assert _run(["gcc", *C_FLAGS, *sources, "-o", "apply_test", "-lm"], baked).returncode == 0
    res = _run(["./apply_test", str(vectors)], baked)
    assert res.returncode == 0 and expect in res.stdout, res.stdout[-2000:]
    flight = work / "flight"
    flight.mkdir(exist_ok=True)
    structure, rmeta = service_structure(service_path)
    emit_c_routine(structure, rmeta, flight, "double")
    emit_c_routine_test_main(structure, rmeta, flight, "double", 1e-12)
    tables = generate_table(results_path, service_path, "c", flight / "table", "double")
    sources = sorted(p.name for p in flight.glob("*.c"))
    res = _run(["gcc", *C_FLAGS, *sources, "-o", "routine_test", "-lm"], flight)
    assert res.returncode == 0, res.stderr
    blob = next(p for p in tables if p.suffix == ".bin")
    res = _run(["./routine_test", str(vectors), str(blob)], flight)
    assert res.returncode == 0 and expect in res.stdout, res.stdout[-2000:]
    table_c = next(p for p in tables if p.suffix == ".c").read_text()
    assert repr(_values()["a_x"]) in table_c or f"{_values()['a_x']:.17g}" in table_c
