"""The row layout of the shifted pass: which monomials of the centred inputs are built,
in which order, and where each one's binomial coefficient lands in T(x̄).

The monomials ψ (the downward closure of the union features) are ordered by degree,
then by their last input k, then by the row of their parent ψ/x_k. Every ψ of one
degree and one last input is then its parents' run times x_k: one NumPy multiply per
run (6 for the 21 quadratics of six inputs) instead of one per row. For one set of
varying inputs only the ψ whose factors all vary are kept (the others vanish), in
the same order, so the runs survive the compaction.
"""

from __future__ import annotations

from math import comb

import numpy as np
from strapcal.fit.feature_plan import parent, unit
from strapcal.service.features import INPUTS, Feature


def support(f: Feature) -> tuple[int, ...]:
    """The inputs that divide f."""
    return tuple(k for k, e in enumerate(f.exponents) if e)


def closure(features: tuple[Feature, ...]) -> list[Feature]:
    """Every monomial that divides a feature, in the run order (module docstring)."""
    seen: set[Feature] = set()
    for f in features:
        grid = np.indices([e + 1 for e in f.exponents]).reshape(len(INPUTS), -1).T
        seen.update(Feature(tuple(int(v) for v in a)) for a in grid)
    order: list[Feature] = []
    pos: dict[Feature, int] = {}
    for d in range(max(f.degree for f in seen) + 1):
        level = [f for f in seen if f.degree == d]
        if d:
            level.sort(key=lambda f: (parent(f)[1], pos[parent(f)[0]]))
        for f in level:
            pos[f] = len(order)
            order.append(f)
    return order


def _runs(steps: list[tuple[int, int, int]]) -> list[tuple[int, int, int, int]]:
    """(dst, parent, input row) steps, by dst, as runs (d0, d1, p0, input row):
    rows d0..d1−1 = rows p0..p0+(d1−d0)−1 times the input row."""
    runs: list[list[int]] = []
    for dst, up, inp in steps:
        last = runs[-1] if runs else None
        if last and last[1] == dst and last[2] + (dst - last[0]) == up and last[3] == inp:
            last[1] += 1
        else:
            runs.append([dst, dst + 1, up, inp])
    return [(a, b, c, d) for a, b, c, d in runs]


class RowPlan:
    """The work rows for one set of `varying` inputs over the closure `psi`.

    Row 0 is the constant, rows 1..v the varying inputs in order (`inputs`), then
    the products (`runs`); `index` maps the kept rows to closure rows. T(x̄)'s
    entries for `features` restricted to the kept rows: `flat` (flat indices into
    the (features + C) × (kept + C) transform), `coef` the binomial coefficients,
    `shift` the closure row of x̄^(e − α) and `alpha` the closure row of ψ_α.
    """

    def __init__(
        self, psi: list[Feature], features: tuple[Feature, ...], varying: tuple[int, ...], C: int
    ) -> None:
        keep = [i for i, f in enumerate(psi) if set(support(f)) <= set(varying)]
        rows = {psi[i]: r for r, i in enumerate(keep)}
        self.index = np.array(keep)
        self.q = len(keep)
        self.inputs = tuple(k for k in varying if unit(k) in rows)
        first, v = (self.inputs[0] if self.inputs else 0), len(self.inputs)
        contiguous = self.inputs == tuple(range(first, first + v))
        # R's columns of the varying inputs (a slice reads them without a copy).
        self.columns: slice | np.ndarray = (
            slice(1 + first, 1 + first + v) if contiguous else np.array(self.inputs) + 1
        )
        steps = []
        for f, r in rows.items():
            if f.degree >= 2:
                up, k = parent(f)
                steps.append((r, rows[up], rows[unit(k)]))
        self.runs = _runs(sorted(steps))
        closure_row = {f: i for i, f in enumerate(psi)}
        width = self.q + C
        flat, coef, shift, alpha = [], [], [], []
        for j, f in enumerate(features):
            for a, r in rows.items():
                if all(x <= e for x, e in zip(a.exponents, f.exponents)):
                    flat.append(j * width + r)
                    coef.append(np.prod([comb(e, x) for x, e in zip(a.exponents, f.exponents)]))
                    rest = Feature(tuple(e - x for x, e in zip(a.exponents, f.exponents)))
                    shift.append(closure_row[rest])
                    alpha.append(closure_row[a])
        self.flat = np.array(flat, dtype=np.intp)
        self.coef = np.array(coef, dtype=float)
        self.shift = np.array(shift, dtype=np.intp)
        self.alpha = np.array(alpha, dtype=np.intp)
        # The transform's fixed parts: zeros, and the identity of the readings.
        self.U = np.zeros((len(features) + C, width))
        self.U[len(features) :, self.q :] = np.eye(C)
        self.scaled_coef: np.ndarray | None = None  # coef / s^α, set with the scale


class MonomialSteps:
    """x̄ ↦ every closure monomial at the point x̄, one vector product per degree."""

    def __init__(self, psi: list[Feature]) -> None:
        row = {f: i for i, f in enumerate(psi)}
        self.n = len(psi)
        self.levels: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
        for d in range(1, max(f.degree for f in psi) + 1):
            dst, up, inp = [], [], []
            for f in psi:
                if f.degree == d:
                    g, k = parent(f)
                    dst.append(row[f])
                    up.append(row[g])
                    inp.append(k)
            self.levels.append((np.array(dst), np.array(up), np.array(inp)))

    def at(self, x: np.ndarray) -> np.ndarray:
        """The closure monomials (n,) at the point x (7 inputs)."""
        out = np.empty(self.n)
        out[0] = 1.0
        for dst, up, inp in self.levels:
            out[dst] = out[up] * x[inp]
        return out
