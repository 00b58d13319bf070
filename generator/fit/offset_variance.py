"""The variance of one position's mean offset, as a fit's covariance has it.

Three models give it (strapcal.analysis.uncertainty): one σ for every position
(`position_bias`, bias instability ⊕ quantisation floor); a stated correlation time,
the Gauss–Markov share w·B² ⊕ q² of the position's length (strapcal.fit.bias_process);
or, with no correlation time stated and positions of several lengths, each length
group's own variance (strapcal.analysis.bias_length, `offset_shares`). The canonical
budget reads its means' offsets here, so that it and the regression it corrects with
rest on the same model.
"""

from __future__ import annotations

import math

from strapcal.fit.bias_process import kept_variance, mean_share
from strapcal.fit.channels import ChannelFit


def offset_variance(fit: ChannelFit, position: str, count: int) -> float:
    """The variance (reading units²) of the mean offset of `position` (`count` samples)
    in `fit`'s covariance (module doc)."""
    if fit.offset_shares is not None and position in fit.offset_shares:
        return fit.offset_shares[position][0]
    if not math.isinf(fit.correlation_samples):
        w = mean_share(count / fit.correlation_samples)
        return float(kept_variance(fit.position_bias, fit.quantisation, w))
    return fit.position_bias**2


def position_dof(fit: ChannelFit, position: str) -> float:
    """ν of that variance: its length group's where the groups are used, else the
    fit's `bias_dof` (inf: Type B)."""
    if fit.offset_shares is not None and position in fit.offset_shares:
        return fit.offset_shares[position][1]
    return fit.bias_dof
