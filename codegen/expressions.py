"""The symbolic side of the generated apply code, language neutral.

SymPy builds every channel's residual r_c = n_c − f_c(x, aux) (eq. 5) and the
Jacobian ∂f_c/∂x_u, `cse` shares the common subterms, and the result is a small
typed tuple the printers of each language turn into statements (as SymForce's
`PrintCodeResult`). Arrays are `IndexedBase`s so each printer chooses its own
indexing (C `x[0]`, Ada `X (1)`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Protocol

import sympy
from strapcal.model.apply.reference import row_parts
from strapcal.model.apply.spec import ApplyModel

# The array names the generated code uses; printers render them.
X = sympy.IndexedBase("x")  # unknowns, SI
AUX = sympy.IndexedBase("aux")  # auxiliary inputs, SI
N = sympy.IndexedBase("n")  # readings, reading units
R = sympy.IndexedBase("r")  # residuals
J = sympy.IndexedBase("J")  # Jacobian of f, C × U
KROW = sympy.IndexedBase("KROW")  # every nonzero K entry, row by row (`coefficients`)


@dataclass(frozen=True)
class Coefficient:
    """One K entry the generated rows read: `channel`'s coefficient of `feature`
    (reading units per SI unit of the feature), for the table comment."""

    channel: str
    feature: str
    value: float


def _feature_name(names: tuple[str, ...], exponents: tuple[int, ...]) -> str:
    """ "1", "w_x", "w_x^2*w_y" — the service file's spelling of a monomial."""
    parts = [n if e == 1 else f"{n}^{e}" for n, e in zip(names, exponents) if e]
    return "*".join(parts) or "1"


def coefficients(model: ApplyModel) -> tuple[Coefficient, ...]:
    """The K entries in KROW order: channel by channel, the row's nonzero terms."""
    names = model.unknowns + model.auxiliary
    return tuple(
        Coefficient(model.channels[c], _feature_name(names, t.exponents), t.coefficient)
        for c, terms in enumerate(row_parts(model).terms)
        for t in terms
    )


@dataclass(frozen=True)
class ExprResult:
    """cse'd residuals and Jacobian of the nonlinear solve.

    `intermediates`: (temporary, expression) in evaluation order.
    `residuals`: C expressions, r_c. `jacobian`: C rows of U expressions ∂f_c/∂x_u.
    `uses_x` / `uses_aux`: whether any expression reads x / aux (so the
    generated function declares only the parameters it uses).
    """

    intermediates: tuple[tuple[sympy.Symbol, sympy.Expr], ...]
    residuals: tuple[sympy.Expr, ...]
    jacobian: tuple[tuple[sympy.Expr, ...], ...]
    uses_x: bool
    uses_aux: bool


def row_expression(model: ApplyModel, c: int) -> sympy.Expr:
    """f_c(x, aux): channel c's predicted reading as a SymPy expression, each
    coefficient the KROW entry it is (so the code names the K entry, not a
    folded literal)."""
    U = len(model.unknowns)
    v = [X[u] for u in range(U)] + [AUX[a] for a in range(len(model.auxiliary))]
    terms = row_parts(model).terms
    j = sum(len(t) for t in terms[:c])
    f = sympy.Integer(0)
    for k, t in enumerate(terms[c]):
        mono = sympy.Mul(*[v[i] ** e for i, e in enumerate(t.exponents) if e])
        f += KROW[j + k] * mono
    return f


@lru_cache(maxsize=16)
def residual_jacobian(model: ApplyModel) -> ExprResult:
    """The cse'd residuals r_c = n_c − f_c and Jacobian ∂f_c/∂x_u of every row."""
    C, U = len(model.channels), len(model.unknowns)
    f = [row_expression(model, c) for c in range(C)]
    r = [N[c] - f[c] for c in range(C)]
    jac = [sympy.diff(f[c], X[u]) for c in range(C) for u in range(U)]
    temps = sympy.numbered_symbols("t")
    intermediates, reduced = sympy.cse(r + jac, symbols=temps, order="canonical")
    exprs = [e for _, e in intermediates] + list(reduced)
    bases = {i.base for e in exprs for i in e.atoms(sympy.Indexed)}
    return ExprResult(
        intermediates=tuple((s, e) for s, e in intermediates),
        residuals=tuple(reduced[:C]),
        jacobian=tuple(tuple(reduced[C + c * U + u] for u in range(U)) for c in range(C)),
        uses_x=X in bases,
        uses_aux=AUX in bases,
    )


class StatementPrinter(Protocol):
    """What a language's printer offers the emitters: declarations and assignments."""

    def temporary(self, symbol: sympy.Symbol, value: sympy.Expr) -> str: ...

    def assignment(self, target: sympy.Expr, value: sympy.Expr) -> str: ...

    def literal(self, value: float) -> str: ...


def printed_rows(model: ApplyModel, printer: StatementPrinter) -> dict[str, object]:
    """The cse temporaries, residuals and Jacobian of the nonlinear rows printed as
    statements of one language, for its Evaluate_Rows template, and the KROW
    table they read."""
    e = residual_jacobian(model)
    U = len(model.unknowns)
    return {
        "temporaries": [printer.temporary(s, v) for s, v in e.intermediates],
        "residuals": [printer.assignment(R[c], v) for c, v in enumerate(e.residuals)],
        "jacobian": [
            printer.assignment(J[c, u], e.jacobian[c][u])
            for c in range(len(e.residuals))
            for u in range(U)
        ],
        "uses_x": e.uses_x,
        "uses_aux": e.uses_aux,
        # (literal, channel, feature) of each KROW entry, for its table comment
        "krow": [(printer.literal(k.value), k.channel, k.feature) for k in coefficients(model)],
    }
