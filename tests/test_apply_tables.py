"""The apply model's tables are the pseudo-inverse of the fitted rows to rounding, on
any machine, and the trust check tells a machine's rounding from an edit.

The reference is an independent one: (LᵀL)⁻¹Lᵀ in 50-digit arithmetic (mpmath), not
the SVD the code uses. Compared as D⁻¹·P (strapcal.model.apply.build.column_scales),
the pseudo-inverse of the column-equilibrated L: dimensionless, every entry alike.
"""

from __future__ import annotations

from pathlib import Path

import mpmath
import numpy as np
import pytest
from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.model.apply.build import column_scales, linear_block, unit_masks
from strapcal.model.apply.spec import ApplyRow
from strapcal.results.read import results_from_bytes
from strapcal.results.seal import apply_seal
from strapcal.results.trust import TABLE_TOL, checked_results
from strapcal.results.write import results_to_bytes

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ("bib", "bdus-d", "bdus-v", "mpu6050-handheld")


def _rows(example: str):  # type: ignore[no-untyped-def]
    r = results_from_bytes((ROOT / "examples" / example / "results.xml").read_bytes(), example)
    rows = [ApplyRow(f.channel, f.features, f.coefficients) for f in r.fits]
    return r, rows


def _exact(L: np.ndarray, mask: int) -> np.ndarray:
    """The pseudo-inverse of the healthy rows of L, (LᵀL)⁻¹Lᵀ in 50 digits, as U × C."""
    healthy = [c for c in range(L.shape[0]) if mask >> c & 1]
    with mpmath.workdps(50):
        M = mpmath.matrix(L[healthy].tolist())
        P = np.array(((M.T * M) ** -1 * M.T).tolist(), dtype=float)
    out = np.zeros((L.shape[1], L.shape[0]))
    out[:, healthy] = P
    return out


@pytest.mark.parametrize("example", EXAMPLES)
def test_tables_are_the_exact_pseudo_inverse_to_rounding(example: str) -> None:
    # The plain SVD of L was 8e-9 off on bib (its columns differ in scale by 1e7).
    r, rows = _rows(example)
    _, unknowns, _, masks = unit_masks([(f.channel, f.kind) for f in r.fits], rows, example)
    L = linear_block(rows, unknowns)
    for t in masks:
        d = column_scales(t.mask, L)[:, None]
        mine, exact = np.array(t.pinv) * d, _exact(L, t.mask) * d
        assert np.max(np.abs(mine - exact)) <= 1e-13 * np.max(np.abs(exact)), (example, t.mask)


def _tables_changed(data: bytes, rounding: float = 0.0, edit: float = 0.0) -> bytes:
    """`data` resealed with the first mask table changed: every entry of each row moved
    by ± `rounding` × the row's largest entry (what an SVD's ε·κ(L) does to an
    unequilibrated table, the same on small and large entries of a row), and the
    table's largest entry × (1 + `edit`)."""
    root = etree.fromstring(data)
    table = next(root.iter("{*}mask-table"))
    rows = list(table.iter("{*}row"))
    values = [[float(v) for v in (e.text or "").split()] for e in rows]
    for v in values:
        top = max(abs(x) for x in v)
        v[:] = [x + (-1) ** j * rounding * top for j, x in enumerate(v)]
    i = max(range(len(values)), key=lambda n: max(abs(x) for x in values[n]))
    k = int(np.argmax(np.abs(values[i])))
    values[i][k] *= 1.0 + edit
    for e, v in zip(rows, values):
        e.text = " ".join(repr(x) for x in v)
    apply_seal(root)
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8")


def test_a_machines_rounding_passes_and_an_edit_does_not() -> None:
    # The check compared entry by entry (rtol 1e-7): a small entry beside large ones,
    # rounded by another machine's LAPACK kernel, refused the shipped bib results.
    data = results_to_bytes(
        results_from_bytes((ROOT / "examples" / "bib" / "results.xml").read_bytes(), "bib")
    )
    checked_results(_tables_changed(data, rounding=1e-9), "rounded")
    with pytest.raises(StrapcalError, match="apply model's tables are not those"):
        checked_results(_tables_changed(data, edit=100 * TABLE_TOL), "edited")
