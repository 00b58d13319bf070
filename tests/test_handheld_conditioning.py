"""The hand-held fits print the condition number the stand fits print: that of the
design with unit-norm columns (strapcal.fit.solve), not of the raw information
matrix, whose value is the ratio of its units (1.4e16 on the MPU-6050 recording, at
rounding level, and different on each LAPACK kernel)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from strapcal.fit.handheld.conditioning import design_condition
from strapcal.results.read import load_results

ROOT = Path(__file__).resolve().parent.parent


def test_it_is_the_equilibrated_designs_svd_condition_and_unit_free() -> None:
    rng = np.random.default_rng(3)
    J = rng.normal(size=(40, 6)) @ np.diag([1e-6, 1.0, 3e4, 1e8, 2.0, 5e-3])
    W = np.diag(rng.uniform(0.5, 2.0, 40))
    info = J.T @ W @ J
    # the reference: the SVD of the weighted design with its columns scaled to norm 1
    A = np.sqrt(W) @ J
    s = np.linalg.svd(A / np.linalg.norm(A, axis=0), compute_uv=False)
    assert np.isclose(design_condition(info), s[0] / s[-1], rtol=1e-9)
    D = np.diag([7.0, 1e-9, 3e5, 2.0, 1e3, 4.0])  # other units for the same unknowns
    assert np.isclose(design_condition(D @ info @ D), design_condition(info), rtol=1e-9)
    assert np.linalg.cond(info) > 1e20  # what was printed: the units' ratio


def test_the_recordings_fits_print_a_condition_that_says_something() -> None:
    r = load_results(ROOT / "examples" / "mpu6050-handheld" / "results.xml")
    conds = [f.condition_number for f in r.fits]
    assert all(1.0 <= c < 1e4 for c in conds), conds
