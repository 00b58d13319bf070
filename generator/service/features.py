"""Regression features: monomials of the input vector R.

R of a sample is [1, a_x, a_y, a_z, w_x, w_y, w_z] (SI: m/s^2, rad/s), with T (K)
appended where the plan has temperature. A feature is a monomial of the inputs
(everything after the leading 1), named like "1", "a_x", "w_x^2", "a_x*w_y":
factors in input order, the exponent after "^" when above 1.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass

import numpy as np

INPUTS: tuple[str, ...] = ("a_x", "a_y", "a_z", "w_x", "w_y", "w_z", "T")
GROUPS: dict[str, tuple[int, ...]] = {"a": (0, 1, 2), "w": (3, 4, 5), "T": (6,)}
_FACTOR = re.compile(r"^(a_x|a_y|a_z|w_x|w_y|w_z|T)(?:\^([1-9]))?$")


@dataclass(frozen=True, order=True)
class Feature:
    """A monomial: `exponents[k]` is the power of input INPUTS[k] (length 7)."""

    exponents: tuple[int, ...]

    @property
    def degree(self) -> int:
        return sum(self.exponents)

    @property
    def name(self) -> str:
        parts = []
        for inp, e in zip(INPUTS, self.exponents):
            if e == 1:
                parts.append(inp)
            elif e > 1:
                parts.append(f"{inp}^{e}")
        return "*".join(parts) if parts else "1"

    def __str__(self) -> str:
        return self.name


def parse_feature(text: str) -> Feature:
    """The feature named `text` ("1", "a_x", "w_x^2*w_y"); ValueError if malformed."""
    text = text.strip()
    exps = [0] * len(INPUTS)
    if text == "1":
        return Feature(tuple(exps))
    for factor in text.split("*"):
        m = _FACTOR.match(factor.strip())
        if not m:
            raise ValueError(f"malformed feature term {text!r} (factor {factor!r})")
        k = INPUTS.index(m.group(1))
        exps[k] += int(m.group(2) or 1)
    return Feature(tuple(exps))


def linear_features(with_temperature: bool = False) -> tuple[Feature, ...]:
    """1 and every input to the first power: the K row of eq. (9)."""
    n = 7 if with_temperature else 6
    out = [Feature((0,) * 7)]
    for k in range(n):
        e = [0] * 7
        e[k] = 1
        out.append(Feature(tuple(e)))
    return tuple(out)


def monomials(groups: tuple[str, ...], degree: int) -> tuple[Feature, ...]:
    """All monomials of exactly `degree` in the inputs of `groups` ("a", "w", "T")."""
    idx = sorted({k for g in groups for k in GROUPS[g]})
    out = []
    for combo in itertools.combinations_with_replacement(idx, degree):
        e = [0] * 7
        for k in combo:
            e[k] += 1
        out.append(Feature(tuple(e)))
    return tuple(out)


def feature_set(
    degree: int,
    nonlinear: tuple[str, ...] = (),
    terms: tuple[str, ...] | None = None,
    with_temperature: bool = False,
    drop: tuple[str, ...] = (),
) -> tuple[Feature, ...]:
    """The features of a channel at `degree`: linear terms, then the monomials of
    degree 2..`degree` of the `nonlinear` inputs, or of `terms` up to that degree;
    without the features named in `drop`."""
    feats = list(linear_features(with_temperature))
    if terms is not None:
        extra = [parse_feature(t) for t in terms]
        feats += [f for f in extra if 2 <= f.degree <= degree]
    else:
        for d in range(2, degree + 1):
            feats += monomials(nonlinear, d)
    gone = {parse_feature(t) for t in drop}
    seen: dict[Feature, None] = {}
    for f in feats:
        if f not in gone:
            seen.setdefault(f, None)
    return tuple(seen)


def evaluate(features: tuple[Feature, ...], R: np.ndarray) -> np.ndarray:
    """φ(R): (n, len(features)) for R of shape (n, 7) or (n, 8) (leading 1 column)."""
    X = R[:, 1:]
    n = R.shape[0]
    out = np.empty((n, len(features)))
    for j, f in enumerate(features):
        col = np.ones(n)
        for k, e in enumerate(f.exponents):
            if e:
                col = col * X[:, k] ** e
        out[:, j] = col
    return out
