"""Instructions per call of the generated C apply function against a plain
generic reference in C, measured with valgrind --tool=callgrind.

The reference evaluates every monomial of every K row from exponent tables,
differentiates them the same generic way, and solves each Gauss-Newton step by
normal equations and Gaussian elimination with partial pivoting; its linear
start uses the same pseudo-inverse. Both run the same number of steps on the
same inputs (all channels healthy). Goal: generated / reference <= 0.5.

Run: /opt/venv/bin/python benchmarks/apply.py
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

REFERENCE = r"""
#include <math.h>
#define NC %(C)d
#define NU %(U)d
#define NV %(V)d
#define NT %(T)d
static const int NTERMS[NC] = { %(nterms)s };
static const double COEF[NC][NT] = { %(coef)s };
static const int EXPO[NC][NT][NV] = { %(expo)s };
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

int reference_apply(const double n[NC], const double aux[], double x[NU])
{
    double v[NV], y[NC], J[NC][NU], r[NC], A[NU][NU + 1], d[NU];
    int c, t, u, w, k, step, known;
    for (c = 0; c < NC; ++c) if (!isfinite(n[c])) return 2;
    for (k = NU; k < NV; ++k) { v[k] = aux[k - NU]; if (!isfinite(v[k])) return 2; }
    for (c = 0; c < NC; ++c) {
        y[c] = n[c];
        for (t = 0; t < NTERMS[c]; ++t) {
            known = 1;
            for (u = 0; u < NU; ++u) if (EXPO[c][t][u]) known = 0;
            if (known) y[c] -= COEF[c][t] * monomial(v, EXPO[c][t]);
        }
    }
    for (u = 0; u < NU; ++u) { x[u] = 0.0; for (c = 0; c < NC; ++c) x[u] += PINV[u][c] * y[c]; }
    for (step = 0; step < %(steps)d; ++step) {
        for (u = 0; u < NU; ++u) v[u] = x[u];
        for (c = 0; c < NC; ++c) {
            r[c] = n[c];
            for (u = 0; u < NU; ++u) J[c][u] = 0.0;
            for (t = 0; t < NTERMS[c]; ++t) {
                r[c] -= COEF[c][t] * monomial(v, EXPO[c][t]);
                for (u = 0; u < NU; ++u) J[c][u] += COEF[c][t] * dmonomial(v, EXPO[c][t], u);
            }
        }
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

DRIVER = r"""
#include <stdlib.h>
#include "bench_apply.h"
int reference_apply(const double n[], const double aux[], double x[]);
static const double READINGS[%(S)d][%(C)d] = { %(readings)s };
static const double AUX[%(S)d][%(A1)d] = { %(aux)s };
volatile double sink;
int main(int argc, char **argv)
{
    long calls = atol(argv[2]), k; double x[%(U)d]; int impl = atoi(argv[1]);
    for (k = 0; k < calls; ++k) {
        const double *n = READINGS[k %% %(S)d];
        if (impl == 0) { %(generated_call)s; }
        else { reference_apply(n, AUX[k %% %(S)d], x); }
        sink = x[0];
    }
    return 0;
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
    """The generic reference implementation of `shape`'s apply step."""
    model = shape.model
    terms = row_parts(model).terms
    U, V = len(model.unknowns), len(model.unknowns) + len(model.auxiliary)
    T = max(len(t) for t in terms)
    coef = [[t.coefficient for t in row] + [0.0] * (T - len(row)) for row in terms]
    expo = [[list(t.exponents) for t in row] + [[0] * V] * (T - len(row)) for row in terms]
    return REFERENCE % dict(
        C=len(model.channels),
        U=U,
        V=V,
        T=T,
        steps=model.gauss_newton_steps,
        nterms=_c_list([len(r) for r in terms]),
        coef=_c_list(coef),
        expo=_c_list(expo),
        pinv=_c_list([list(r) for r in model.masks[0].pinv]),
    )


def driver_source(shape: Shape) -> str:
    """A main calling either implementation argv[2] times over fixed inputs."""
    model = shape.model
    x, aux = random_inputs(shape, SAMPLES, seed=1)
    N = forward(model, x, aux if aux.shape[1] else None)
    A1 = max(1, aux.shape[1])
    aux_rows = aux.tolist() if aux.shape[1] else [[0.0]] * SAMPLES
    args = (
        ["n"]
        + (["0xFFFu"] if model.redundant else [])
        + ([f"AUX[k % {SAMPLES}]"] if model.auxiliary else [])
        + ["x"]
    )
    return DRIVER % dict(
        S=SAMPLES,
        C=len(model.channels),
        U=len(model.unknowns),
        A1=A1,
        readings=_c_list(N.tolist()),
        aux=_c_list(aux_rows),
        generated_call=f"bench_apply({', '.join(args)})",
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


def measure(shape: Shape, work: Path) -> tuple[float, float]:
    """(generated, reference) instructions per call."""
    emit(shape.model, META, "c", work)
    (work / "reference.c").write_text(reference_source(shape))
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
            "driver.c",
            "-lm",
        ],
        cwd=work,
        check=True,
    )
    per_call = []
    for impl in (0, 1):
        lo, hi = (instructions(work / "bench", impl, n, work) for n in CALLS)
        per_call.append((hi - lo) / (CALLS[1] - CALLS[0]))
    return per_call[0], per_call[1]


def main() -> None:
    print(
        f"{'shape':8} {'generated':>10} {'reference':>10} {'ratio':>6}"
        "  (instructions per call, gcc -O2)"
    )
    for make in SHAPES:
        shape = make()
        with tempfile.TemporaryDirectory() as tmp:
            gen, ref = measure(shape, Path(tmp))
        print(f"{shape.name:8} {gen:10.0f} {ref:10.0f} {gen / ref:6.3f}")


if __name__ == "__main__":
    np.seterr(all="raise")
    main()
