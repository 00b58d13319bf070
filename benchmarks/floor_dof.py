"""ν of an offset variance the datasheet floors: the law of max(ŝ², σ_ds²), not of ŝ².

A diagnostic (benchmarks/nu_diagnose.py), not the code's rule: on the shipped bib the
variance used spreads MORE than the code's ν says (the floor is Type B, ∞, in half
the runs), not less, so this truncated law, which raises ν, is not applied.

A length group's offset variance is estimated by REML (strapcal.analysis.bias_length)
with Satterthwaite's ν from the Fisher information, and the covariance uses
v = max(ŝ², f) + q² (f = σ_ds² the datasheet floor, q² the quantisation floor, both
Type B). Where ŝ² lies above f but not far above, the floor cuts off the lower tail of
the estimate's law: in a repeated calibration the variance used spreads less than ŝ²
does, and ν·(v/ŝ²)² (the untruncated figure) understates its degrees of freedom.

The reference law is Satterthwaite's scaled χ², ŝ² ~ s²·χ²_ν/ν (GUM G.4.1; ν the
Fisher figure, s² taken at the estimate). With a = f·ν/s² and F_k the χ²_k cdf
(E[χ²_ν; χ²_ν > a] = ν·(1 − F_{ν+2}(a)), E[χ⁴_ν; χ²_ν > a] = ν(ν+2)·(1 − F_{ν+4}(a))):

    E[max(ŝ², f)]  = f·F_ν(a) + s²·(1 − F_{ν+2}(a))
    E[max(ŝ², f)²] = f²·F_ν(a) + s⁴·(ν+2)/ν·(1 − F_{ν+4}(a))

and the variance used has ν_v = 2·v²/Var(max(ŝ², f)), v the variance printed (the
same form as Satterthwaite's 2·E²/Var with the estimate for E, which gives back
ν·(v/ŝ²)² as f → 0). Below the floor the datasheet figure is used: Type B, ∞.
"""

from __future__ import annotations

import math

# chdtr(ν, x) is chi2.cdf(x, ν) without importing scipy.stats (≈0.9 s): same values.
from scipy.special import chdtr


def floored_dof(s2: float, nu: float, floor: float, q2: float = 0.0) -> float:
    """ν of v = max(`s2`, `floor`) + `q2` (reading units², module doc) where `s2` = ŝ²
    carries `nu` degrees of freedom (the untruncated Satterthwaite figure); ∞ where
    `s2` ≤ `floor` (the datasheet figure is used) or `nu` is infinite."""
    if s2 <= floor or not math.isfinite(nu) or s2 <= 0.0:
        return math.inf
    if nu <= 0.0:
        raise ValueError(f"degrees of freedom must be positive, got {nu}")
    a = max(floor, 0.0) * nu / s2
    below = float(chdtr(nu, a))
    m1 = floor * below + s2 * (1.0 - float(chdtr(nu + 2.0, a)))
    m2 = floor**2 * below + s2**2 * (nu + 2.0) / nu * (1.0 - float(chdtr(nu + 4.0, a)))
    var = m2 - m1**2
    v = s2 + q2
    if var <= 0.0:
        return math.inf
    return 2.0 * v**2 / var
