"""Instructions per call of the generated C apply function against two plain
dense references in C, measured with valgrind --tool=callgrind.

"per-term": evaluates every monomial of every K row from exponent tables,
differentiates them the same generic way, and solves each Gauss-Newton step by
normal equations and Gaussian elimination with partial pivoting.
"shared": what a good hand-written dense C does — the feature vector φ(x) and
its derivatives ∂φ/∂x_u are computed once per step over the distinct features
of all rows, and shared by every row (r = n − K·φ, J = K·∂φ/∂x).
Both start from the same pseudo-inverse and run the same number of steps on the
same inputs (all channels healthy). Neither checks anything beyond finiteness;
the generated code also runs its status checks (reading limits, guard box,
step tolerance, output range, and on redundant units the residual χ² with one
more row evaluation). Goal: generated / shared <= 0.5.

Run: .venv/bin/python benchmarks/apply.py
"""

from __future__ import annotations

import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from strapcal.codegen import CodeMeta, emit  # noqa: E402
from strapcal.model.apply.reference import forward, row_parts  # noqa: E402
from vectors import SHAPES, Shape, random_inputs  # noqa: E402

META = CodeMeta("bench", "benchmark", "0", "0" * 64, "0" * 64, "bench")
SAMPLES = 64
CALLS = (2000, 6000)

# The two baselines share everything but how they evaluate the rows: one
# harness, filled with each one's tables and row evaluation.
BASELINE = r"""
#include <math.h>
#define NC %(C)d
#define NU %(U)d
#define NV %(V)d
%(tables)s
static const double PINV[NU][NC] = { %(pinv)s };

static double monomial(const double v[NV], const int e[NV])
{
    double p = 1.0; int k, j;
    for (k = 0; k < NV; ++k) for (j = 0; j < e[k]; ++j) p *= v[k];
    return p;
}

static double dmonomial(const double v[NV], const int e[NV], int u)
{
    double p; int k, j;
    if (e[u] == 0) return 0.0;
    p = (double)e[u];
    for (k = 0; k < NV; ++k) for (j = 0; j < e[k] - (k == u); ++j) p *= v[k];
    return p;
}

static int solve(double A[NU][NU + 1], double d[NU])
{
    int i, j, k, piv; double t;
    for (k = 0; k < NU; ++k) {
        piv = k;
        for (i = k + 1; i < NU; ++i) if (fabs(A[i][k]) > fabs(A[piv][k])) piv = i;
        if (A[piv][k] == 0.0) return 0;
        for (j = 0; j <= NU; ++j) { t = A[k][j]; A[k][j] = A[piv][j]; A[piv][j] = t; }
        for (i = k + 1; i < NU; ++i) {
            t = A[i][k] / A[k][k];
            for (j = k; j <= NU; ++j) A[i][j] -= t * A[k][j];
        }
    }
    for (i = NU - 1; i >= 0; --i) {
        t = A[i][NU];
        for (j = i + 1; j < NU; ++j) t -= A[i][j] * d[j];
        d[i] = t / A[i][i];
    }
    return 1;
}

/* y = n - (the terms of the known inputs: constant and auxiliary), at v. */
static void known_terms(const double v[NV], const double n[NC], double y[NC])
{
%(known)s
}

/* r = n - f(v) and J = df/dv of every row. */
static void evaluate(const double v[NV], const double n[NC], double r[NC], double J[NC][NU])
{
%(evaluate)s
}

int %(name)s_apply(const double n[NC], const double aux[], double x[NU])
{
    double v[NV], y[NC], J[NC][NU], r[NC], A[NU][NU + 1], d[NU];
    int c, u, w, k, step;
    for (c = 0; c < NC; ++c) if (!isfinite(n[c])) return 2;
    for (k = NU; k < NV; ++k) { v[k] = aux[k - NU]; if (!isfinite(v[k])) return 2; }
    for (u = 0; u < NU; ++u) v[u] = 0.0;
    known_terms(v, n, y);
    for (u = 0; u < NU; ++u) { x[u] = 0.0; for (c = 0; c < NC; ++c) x[u] += PINV[u][c] * y[c]; }
    for (step = 0; step < %(steps)d; ++step) {
        for (u = 0; u < NU; ++u) v[u] = x[u];
        evaluate(v, n, r, J);
        for (u = 0; u < NU; ++u) {
            for (w = 0; w <= NU; ++w) A[u][w] = 0.0;
            for (c = 0; c < NC; ++c) {
                for (w = 0; w < NU; ++w) A[u][w] += J[c][u] * J[c][w];
                A[u][NU] += J[c][u] * r[c];
            }
        }
        if (!solve(A, d)) break;
        for (u = 0; u < NU; ++u) x[u] += d[u];
    }
    return 0;
}
"""

# per-term: every monomial of every row from its exponent table, every time.
PER_TERM_TABLES = r"""#define NT %(T)d
static const int NTERMS[NC] = { %(nterms)s };
static const double COEF[NC][NT] = { %(coef)s };
static const int EXPO[NC][NT][NV] = { %(expo)s };"""
PER_TERM_KNOWN = r"""    int c, t, u, known;
    for (c = 0; c < NC; ++c) {
        y[c] = n[c];
        for (t = 0; t < NTERMS[c]; ++t) {
            known = 1;
            for (u = 0; u < NU; ++u) if (EXPO[c][t][u]) known = 0;
            if (known) y[c] -= COEF[c][t] * monomial(v, EXPO[c][t]);
        }
    }"""
PER_TERM_EVALUATE = r"""    int c, t, u;
    for (c = 0; c < NC; ++c) {
        r[c] = n[c];
        for (u = 0; u < NU; ++u) J[c][u] = 0.0;
        for (t = 0; t < NTERMS[c]; ++t) {
            r[c] -= COEF[c][t] * monomial(v, EXPO[c][t]);
            for (u = 0; u < NU; ++u) J[c][u] += COEF[c][t] * dmonomial(v, EXPO[c][t], u);
        }
    }"""

# shared: the feature vector and its derivatives once per step, shared by the rows.
SHARED_TABLES = r"""#define NF %(F)d
static const double K[NC][NF] = { %(kdense)s };
static const int FEXPO[NF][NV] = { %(fexpo)s };"""
SHARED_KNOWN = r"""    double phi[NF];
    int c, f, u, known;
    for (f = 0; f < NF; ++f) {
        known = 1;
        for (u = 0; u < NU; ++u) if (FEXPO[f][u]) known = 0;
        phi[f] = known ? monomial(v, FEXPO[f]) : 0.0;
    }
    for (c = 0; c < NC; ++c) { y[c] = n[c]; for (f = 0; f < NF; ++f) y[c] -= K[c][f] * phi[f]; }"""
SHARED_EVALUATE = r"""    double phi[NF], dphi[NF][NU];
    int c, f, u;
    for (f = 0; f < NF; ++f) {
        phi[f] = monomial(v, FEXPO[f]);
        for (u = 0; u < NU; ++u) dphi[f][u] = dmonomial(v, FEXPO[f], u);
    }
    for (c = 0; c < NC; ++c) {
        r[c] = n[c];
        for (u = 0; u < NU; ++u) J[c][u] = 0.0;
        for (f = 0; f < NF; ++f) {
            r[c] -= K[c][f] * phi[f];
            for (u = 0; u < NU; ++u) J[c][u] += K[c][f] * dphi[f][u];
        }
    }"""


def baseline_source(shape: Shape, name: str, tables: str, known: str, evaluate: str) -> str:
    """One baseline: the shared harness with its `tables` (already filled),
    `known` (the known-input terms) and `evaluate` (rows and Jacobian) blocks."""
    model = shape.model
    return BASELINE % dict(
        C=len(model.channels),
        U=len(model.unknowns),
        V=len(model.unknowns) + len(model.auxiliary),
        tables=tables,
        known=known,
        evaluate=evaluate,
        name=name,
        steps=model.gauss_newton_steps,
        pinv=_c_list([list(r) for r in model.masks[0].pinv]),
    )


DRIVER = r"""
#include <stdlib.h>
#include "bench_apply.h"
int reference_apply(const double n[], const double aux[], double x[]);
int shared_apply(const double n[], const double aux[], double x[]);
static const double READINGS[%(S)d][%(C)d] = { %(readings)s };
static const double AUX[%(S)d][%(A1)d] = { %(aux)s };
volatile double sink;
int main(int argc, char **argv)
{
    long calls = atol(argv[2]), k, bad = 0; double x[%(U)d]; int impl = atoi(argv[1]);
    int32_t worst = -1;
    for (k = 0; k < calls; ++k) {
        const double *n = READINGS[k %% %(S)d];
        if (impl == 0) { bad += %(generated_call)s != 0; }
        else if (impl == 1) { reference_apply(n, AUX[k %% %(S)d], x); }
        else { shared_apply(n, AUX[k %% %(S)d], x); }
        sink = x[0];
    }
    (void)worst;
    return bad != 0;  /* every generated call must be OK, or the count is short */
}
"""


def _c_list(values) -> str:
    return ", ".join(
        "{" + _c_list(v) + "}"
        if isinstance(v, (list, tuple))
        else repr(float(v))
        if isinstance(v, float)
        else str(v)
        for v in values
    )


def reference_source(shape: Shape) -> str:
    """The generic per-term reference implementation of `shape`'s apply step."""
    model = shape.model
    terms = row_parts(model).terms
    V = len(model.unknowns) + len(model.auxiliary)
    T = max(len(t) for t in terms)
    coef = [[t.coefficient for t in row] + [0.0] * (T - len(row)) for row in terms]
    expo = [[list(t.exponents) for t in row] + [[0] * V] * (T - len(row)) for row in terms]
    tables = PER_TERM_TABLES % dict(
        T=T,
        nterms=_c_list([len(r) for r in terms]),
        coef=_c_list(coef),
        expo=_c_list(expo),
    )
    return baseline_source(shape, "reference", tables, PER_TERM_KNOWN, PER_TERM_EVALUATE)


def shared_source(shape: Shape) -> str:
    """The feature-sharing dense reference of `shape`'s apply step."""
    terms = row_parts(shape.model).terms
    features = sorted({t.exponents for row in terms for t in row})
    K = [[0.0] * len(features) for _ in terms]
    for c, row in enumerate(terms):
        for t in row:
            K[c][features.index(t.exponents)] += t.coefficient
    tables = SHARED_TABLES % dict(
        F=len(features), kdense=_c_list(K), fexpo=_c_list([list(e) for e in features])
    )
    return baseline_source(shape, "shared", tables, SHARED_KNOWN, SHARED_EVALUATE)


def driver_source(shape: Shape) -> str:
    """A main calling either implementation argv[2] times over fixed inputs."""
    model = shape.model
    x, aux = random_inputs(shape, SAMPLES, seed=1)
    N = forward(model, x, aux if aux.shape[1] else None)
    A1 = max(1, aux.shape[1])
    aux_rows = aux.tolist() if aux.shape[1] else [[0.0]] * SAMPLES
    args = (
        ["n"]
        + ([f"0x{(1 << len(model.channels)) - 1:X}u"] if model.redundant else [])
        + ([f"AUX[k % {SAMPLES}]"] if model.auxiliary else [])
        + ["x"]
        + (["&worst"] if model.redundant else [])
    )
    return DRIVER % dict(
        S=SAMPLES,
        C=len(model.channels),
        U=len(model.unknowns),
        A1=A1,
        readings=_c_list(N.tolist()),
        aux=_c_list(aux_rows),
        generated_call=f"(int)bench_apply({', '.join(args)})",
    )


def instructions(binary: Path, impl: int, calls: int, work: Path) -> int:
    """Total instructions executed (callgrind Ir) of one run."""
    out = work / f"cg.{impl}.{calls}"
    subprocess.run(
        [
            "valgrind",
            "--tool=callgrind",
            f"--callgrind-out-file={out}",
            str(binary),
            str(impl),
            str(calls),
        ],
        check=True,
        capture_output=True,
    )
    m = re.search(r"^(?:summary|totals): (\d+)", out.read_text(), re.M)
    assert m, "no callgrind summary"
    return int(m.group(1))


def measure(shape: Shape, work: Path) -> tuple[float, float, float]:
    """(generated, per-term reference, shared reference) instructions per call."""
    emit(shape.model, META, "c", work)
    (work / "reference.c").write_text(reference_source(shape))
    (work / "shared.c").write_text(shared_source(shape))
    (work / "driver.c").write_text(driver_source(shape))
    subprocess.run(
        [
            "gcc",
            "-std=c99",
            "-O2",
            "-o",
            "bench",
            "bench_apply.c",
            "reference.c",
            "shared.c",
            "driver.c",
            "-lm",
        ],
        cwd=work,
        check=True,
    )
    per_call = []
    for impl in (0, 1, 2):
        lo, hi = (instructions(work / "bench", impl, n, work) for n in CALLS)
        per_call.append((hi - lo) / (CALLS[1] - CALLS[0]))
    return per_call[0], per_call[1], per_call[2]


def main() -> None:
    print(HEADER)
    for make in SHAPES:
        shape = make()
        with tempfile.TemporaryDirectory() as tmp:
            gen, ref, shared = measure(shape, Path(tmp))
        print(row(shape.name, gen, ref, shared))


HEADER = (
    f"{'shape':8} {'generated':>10} {'per-term':>10} {'shared':>10} {'/per-term':>9} "
    f"{'/shared':>8}  (instructions per call, gcc -O2)"
)


def row(name: str, gen: float, ref: float, shared: float) -> str:
    """One line of the table."""
    return f"{name:8} {gen:10.0f} {ref:10.0f} {shared:10.0f} {gen / ref:9.3f} {gen / shared:8.3f}"


if __name__ == "__main__":
    np.seterr(all="raise")
    main()
