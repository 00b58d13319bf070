"""The generated code of the three real examples, compiled with strict flags and
run against the Python reference (strapcal.model.apply.reference.apply) on the
example's own apply model.

Inputs are realistic: the accelerometric input and body rate of every plan
position of the example's service file (static positions at their angles,
dynamic ones at several instants of the turn, M(t)), turned into readings by the
forward model. Every admissible mask (unhealthy readings NaN, which the code
must not touch), non-finite readings and auxiliary inputs, and inadmissible
masks (too few channels) are checked. One compile per example and language.
"""

from __future__ import annotations

import shutil
import subprocess
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from robust import robust_cases
from strapcal.codegen import emit
from strapcal.codegen.ada.emit import emit_ada_test_main
from strapcal.codegen.c.emit import emit_c_test_main
from strapcal.codegen.run import code_meta
from strapcal.model.apply.reference import forward
from strapcal.model.apply.solve import solve
from strapcal.model.apply.spec import (
    STATUS_NONFINITE_INPUT,
    STATUS_RESIDUAL_TOO_LARGE,
    STATUS_TOO_FEW_CHANNELS,
    ApplyModel,
)
from strapcal.model.kinematics import input_vectors
from strapcal.results.read import load_results
from strapcal.service import ServiceFile
from strapcal.service.features import INPUTS
from strapcal.service.loader import load_service_file
from vectors import Case, reference_case, write_vectors

EXAMPLES_DIR = Path(__file__).resolve().parents[1] / "examples"
# Not mpu6050-handheld: the cases here come from the plan's commanded table inputs, which
# a hand-held plan has not; its generated code is checked byte for byte by test_golden_code.
EXAMPLES = ("bib", "bdus-d", "bdus-v")
C_FLAGS = ["-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O2"]
SANITIZE = ["-g", "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
ADA_FLAGS = ["-gnat2012", "-gnatwa", "-gnatwe", "-gnata", "-gnatVa"]
TOLERANCE = {"double": 1e-12, "float": 1e-5}
# Fractions of a dynamic position's dwell at which its inputs are taken.
INSTANTS = (0.0, 0.3, 0.55, 0.8)
ROOM_TEMPERATURE = 293.15  # K, where a model uses T and the plan sets none


def position_inputs(service: ServiceFile, model: ApplyModel) -> tuple[np.ndarray, np.ndarray]:
    """(x (n, U), aux (n, A)) in SI at every plan position: one sample of each
    static position, len(INSTANTS) of each turning one (instantaneous M(t))."""
    rows = []
    for pos in service.plan.positions:
        t = np.zeros(1) if pos.kind == "static" else np.array(INSTANTS) * pos.duration
        T = np.full(t.shape, pos.temperature or ROOM_TEMPERATURE)
        R = input_vectors(service.stand, pos, t, None, T)
        rows.append(R[:, 1:])  # drop the constant 1: columns are INPUTS
    v = np.vstack(rows)
    pick = lambda names: v[:, [INPUTS.index(n) for n in names]]  # noqa: E731
    return pick(model.unknowns), pick(model.auxiliary)


def _case(model: ApplyModel, mask: int, n: np.ndarray, aux: np.ndarray) -> Case:
    return reference_case(model, mask, n, aux)


def _masked_batch(model: ApplyModel, mask: int, N: np.ndarray, aux: np.ndarray) -> list[Case]:
    """Every row of N under `mask`, unhealthy readings NaN; one batched apply
    (elementwise numpy: the same numbers as one call per row)."""
    n = N.copy()
    n[:, [c for c in range(N.shape[1]) if not mask >> c & 1]] = np.nan
    s = solve(model, n, mask, aux if aux.shape[1] else None)
    return [
        Case(mask, n[k], aux[k], int(s.status[k]), s.x[k], int(s.worst[k])) for k in range(len(n))
    ]


def example_cases(service: ServiceFile, model: ApplyModel) -> list[Case]:
    """Every position under every admissible mask, then the error cases."""
    x, aux = position_inputs(service, model)
    N = forward(model, x, aux if aux.shape[1] else None)
    C, full = len(model.channels), (1 << len(model.channels)) - 1
    out = [case for t in model.masks for case in _masked_batch(model, t.mask, N, aux)]
    for k, bad in enumerate((np.nan, np.inf, -np.inf)):
        n = N[k].copy()
        n[k % C] = bad
        out.append(_case(model, full, n, aux[k]))
    if aux.shape[1]:
        a = aux[0].copy()
        a[-1] = np.nan
        out.append(_case(model, full, N[0], a))
    if model.redundant:
        sigma = model.limits.residual_sigma
        for c in range(C):  # one channel 50 sigma off: RESIDUAL_TOO_LARGE
            n = N[c].copy()
            n[c] += 50.0 * sigma[c]
            out.append(_case(model, full, n, aux[c]))
        out.append(_case(model, full | 1 << C, N[0], aux[0]))  # BAD_MASK
        admissible = {t.mask for t in model.masks}
        out += [
            _case(model, m, N[m % len(N)], aux[m % len(N)])
            for m in range(1 << C)
            if m not in admissible
        ]
    return out


class Example:
    """One example's model, traceability record, vector file and work folder."""

    def __init__(self, name: str, work: Path) -> None:
        results = EXAMPLES_DIR / name / "results.xml"
        loaded = load_results(results)
        self.name, self.work, self.model = name, work, loaded.apply_model
        self.meta = code_meta(loaded, "0" * 64)
        service = load_service_file(str(EXAMPLES_DIR / name / "service.xml"))
        self.cases = example_cases(service, self.model)
        self.vectors = write_vectors(work / "vectors.txt", self.model, self.cases)
        x, aux = position_inputs(service, self.model)
        N = forward(self.model, x, aux if aux.shape[1] else None)
        self.robust = robust_cases(self.model, N, aux)
        self.robust_vectors = write_vectors(work / "robust.txt", self.model, self.robust)
        self.robust_invariants = write_vectors(
            work / "robust-invariants.txt", self.model, self.robust, invariants_only=True
        )

    def robust_file(self, scalar: str) -> Path:
        """Hostile inputs: compared with the reference in binary64, invariants
        only in float32 (1e300 becomes an infinity there)."""
        return self.robust_vectors if scalar == "double" else self.robust_invariants

    def expect_line(self, cases: list[Case] | None = None) -> str:
        """The summary line the test mains print when every case agrees."""
        return f"{len(self.cases if cases is None else cases)} cases, 0 failures"


@pytest.fixture(scope="module", params=EXAMPLES)
def example(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Example:
    return Example(request.param, tmp_path_factory.mktemp(request.param))


def _run(cmd: list[str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=180)


def _build_c(ex: Example, scalar: str, extra: list[str]) -> Path:
    d = ex.work / f"c-{scalar}{'-san' if extra else ''}"
    emit(ex.model, ex.meta, "c", d, scalar)  # type: ignore[arg-type]
    emit_c_test_main(ex.model, ex.meta, d, scalar, TOLERANCE[scalar])
    sources = sorted(p.name for p in d.glob("*.c"))
    res = _run(["gcc", *C_FLAGS, *extra, *sources, "-o", "apply_test", "-lm"], d)
    assert res.returncode == 0, res.stderr
    return d


def test_cases_cover_what_they_claim(example: Example) -> None:
    statuses = {c.status for c in example.cases}
    masks = {c.mask for c in example.cases}
    assert {t.mask for t in example.model.masks} <= masks
    assert STATUS_NONFINITE_INPUT in statuses
    assert (STATUS_TOO_FEW_CHANNELS in statuses) == example.model.redundant
    assert (STATUS_RESIDUAL_TOO_LARGE in statuses) == example.model.redundant
    finite = np.array([c.x for c in example.cases if c.status == 0])
    assert len(finite) > 100 and np.all(np.isfinite(finite))
    w = [example.model.unknowns.index(n) for n in ("w_x", "w_y", "w_z")]
    rate = np.linalg.norm(finite[:, w], axis=1)
    earth = load_service_file(str(EXAMPLES_DIR / example.name / "service.xml")).stand.earth_rate
    assert rate.min() < 1.01 * earth and rate.max() > 1000 * earth  # static and dynamic


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
@pytest.mark.parametrize("scalar", ["double", "float"])
def test_c_matches_reference(example: Example, scalar: str) -> None:
    d = _build_c(example, scalar, [])
    res = _run(["./apply_test", str(example.vectors)], d)
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr
    assert example.expect_line() in res.stdout
    res = _run(["./apply_test", str(example.robust_file(scalar))], d)
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr
    assert example.expect_line(example.robust) in res.stdout


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
def test_c_under_sanitizers(example: Example) -> None:
    probe = example.work / "probe"
    probe.mkdir(exist_ok=True)
    (probe / "p.c").write_text("int main(void) { return 0; }\n")
    if (
        _run(["gcc", *SANITIZE, "p.c", "-o", "p"], probe).returncode
        or _run(["./p"], probe).returncode
    ):
        pytest.skip("this gcc cannot build or run -fsanitize=address,undefined programs")
    d = _build_c(example, "double", SANITIZE)
    for vectors, cases in ((example.vectors, None), (example.robust_vectors, example.robust)):
        res = _run(["./apply_test", str(vectors)], d)
        assert res.returncode == 0, res.stdout[-4000:] + res.stderr
        assert example.expect_line(cases) in res.stdout
        assert "runtime error" not in res.stderr and "Sanitizer" not in res.stderr


@pytest.mark.skipif(shutil.which("gnatmake") is None, reason="gnatmake not installed")
@pytest.mark.parametrize("scalar", ["double", "float"])
def test_ada_matches_reference(example: Example, scalar: str) -> None:
    d = example.work / f"ada-{scalar}"
    emit(example.model, example.meta, "ada", d, scalar)  # type: ignore[arg-type]
    main = emit_ada_test_main(example.model, example.meta, d, scalar, TOLERANCE[scalar])
    res = _run(["gnatmake", "-q", *ADA_FLAGS, main.name], d)
    assert res.returncode == 0, res.stdout + res.stderr
    for vectors, cases in ((example.vectors, None), (example.robust_file(scalar), example.robust)):
        res = _run([f"./{main.stem}", str(vectors)], d)
        assert res.returncode == 0, res.stdout[-4000:] + res.stderr
        assert example.expect_line(cases) in " ".join(res.stdout.split())


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
def test_c_check_catches_a_wrong_table(example: Example) -> None:
    """The comparison can fail: code from a K row whose first-power coefficient
    is off by 1e-9 relative (the Gauss-Newton steps would mend a wrong pinv)."""
    row = example.model.rows[0]
    j = row.features.index(example.model.unknowns[0])
    coefficients = (
        row.coefficients[:j] + (row.coefficients[j] * (1 + 1e-9),) + row.coefficients[j + 1 :]
    )
    wrong = replace(
        example.model, rows=(replace(row, coefficients=coefficients),) + example.model.rows[1:]
    )
    d = example.work / "c-wrong"
    emit(wrong, example.meta, "c", d)
    emit_c_test_main(wrong, example.meta, d, "double", TOLERANCE["double"])
    sources = sorted(p.name for p in d.glob("*.c"))
    assert _run(["gcc", *C_FLAGS, *sources, "-o", "apply_test", "-lm"], d).returncode == 0
    res = _run(["./apply_test", str(example.vectors)], d)
    assert res.returncode == 1 and ", 0 failures" not in res.stdout
