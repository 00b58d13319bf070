"""Length groups the design cannot determine join their neighbours in the joint fit
(strapcal.analysis.bias_pooling, issue 11 item 5): a short group whose residual
dimensions the stand's patterns take and whose stand misfit dominates gave an REML
variance at 0 in half the draws and many times the truth on average; pooled, the
variance its positions get is the truth's on average and its Fisher ν is the ν of its
spread."""

from __future__ import annotations

import dataclasses
from collections import Counter
from pathlib import Path

import numpy as np
from strapcal.analysis.bias_length import grouped_variances
from strapcal.analysis.bias_pooling import fisher, pooled_groups, relative_sd
from strapcal.analysis.montecarlo.runs import draw_stand_errors
from strapcal.analysis.pipeline import calibrate
from strapcal.service.loader import load_service_file
from strapcal.service.stand_model import ESTIMABLE
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth

EXAMPLES = Path(__file__).parent.parent / "examples"


def _case(rng: np.random.Generator):  # type: ignore[no-untyped-def]
    """A position-level design at 10 Hz: 16 turns of 3 s, 24 of 8 s and 24 statics of
    30 s, every offset of variance 1; the 3 s turns carry a misfit of variance 40 (a
    rate error at the fastest rate) and six patterns of estimated offsets that act on
    them alone (the joint fit's Q_E)."""
    P, F = 64, 4
    counts = np.array([30.0] * 16 + [80.0] * 24 + [300.0] * 24)
    xbar = np.column_stack([np.ones(P), rng.standard_normal((P, F - 1))])
    inv = np.linalg.inv((xbar * counts[:, None]).T @ xbar)
    M = np.eye(P) - xbar @ inv @ (xbar * counts[:, None]).T
    short = counts == 30.0
    D = np.where(short, 40.0, 0.25)
    patterns = np.zeros((P, 6))
    patterns[short] = rng.standard_normal((int(short.sum()), 6))
    return xbar, counts, inv, M, D, (M * D) @ M.T, M @ patterns


def test_an_undetermined_group_joins_its_neighbour_and_its_variance_holds() -> None:
    """Over 200 draws: unpooled (the former rule) the 3 s group's ŝ² is at 0 in more
    than a third of them and over 3× the truth on average; pooled it joins the 8 s
    group in every draw, the variance the 3 s positions get is the truth within 4
    standard errors, and the median Fisher ν is within 35 % of the ν of the spread."""
    rng = np.random.default_rng(11)
    xbar, counts, inv, M, D, other, Q = _case(rng)
    P = len(counts)
    got: dict[bool, list[tuple]] = {False: [], True: []}
    for _ in range(200):
        r = M @ (rng.standard_normal(P) + np.sqrt(D) * rng.standard_normal(P))
        for pool in (False, True):
            f = grouped_variances(xbar, counts, np.arange(P), inv, other, r, 10.0, Q, pool)
            assert f is not None
            j = int(f.group[0])  # the 3 s turns' group
            got[pool].append((f.lengths, float(f.variance[j]), float(f.dof[j])))
    old = np.array([v for _, v, _ in got[False]])
    assert {x[0] for x in got[False]} == {((3.0, 3.0), (8.0, 8.0), (30.0, 30.0))}
    assert np.mean(old == 0.0) > 0.35 and np.mean(old) > 3.0, (np.mean(old == 0), old.mean())
    assert Counter(x[0] for x in got[True]) == {((3.0, 8.0), (30.0, 30.0)): 200}
    new = np.array([v for _, v, _ in got[True]])
    se = new.std(ddof=1) / np.sqrt(len(new))
    assert abs(new.mean() - 1.0) <= 4.0 * se, (new.mean(), se)
    nu_spread = 2.0 * new.mean() ** 2 / new.var(ddof=1)
    nu_fisher = float(np.median([n for _, _, n in got[True]]))
    assert abs(np.log(nu_fisher / nu_spread)) < np.log(1.35), (nu_fisher, nu_spread)


def test_the_rule_keeps_determined_groups_and_pools_an_empty_level() -> None:
    """Well-determined groups (no misfit, no patterns) stay as they are; at the level 0
    (the data show no offset at all) nothing is determined: one group, None."""
    rng = np.random.default_rng(3)
    P = 48
    group = np.repeat([0, 1, 2], 16)
    lengths = np.array([3.0, 8.0, 30.0])[group]
    K = rng.standard_normal((40, P))  # whitened: O = I, every column its own share
    np.testing.assert_array_equal(pooled_groups(K, group, lengths, 1.0), group)
    assert np.all(relative_sd(K, group, 1.0) < 1.0)
    assert pooled_groups(K, group, lengths, 0.0) is None
    # a group whose columns the design does not see at all: undetermined, then pooled
    K[:, group == 0] = 0.0
    assert relative_sd(K, group, 1.0)[0] > 1e3
    assert fisher(K, group, np.ones(3))[0, 0] == 0.0
    np.testing.assert_array_equal(pooled_groups(K, group, lengths, 1.0), (group == 2).astype(int))


def test_bdus_d_turns_of_3_s_share_the_statics_group_in_the_joint_fit() -> None:
    """bdus-d with the shipped truth (the bias at its datasheet figure), stand errors
    drawn, every estimable offset estimated: the gyros' 3 s and 6 s turns (relative σ
    4–25 of their own REML variance, benchmarks/nuisance_groups.py) are no group of
    their own in the joint fit; they share the 10 s statics' group."""
    sf = load_service_file(str(EXAMPLES / "bdus-d" / "service.xml"))
    truth = load_truth(str(EXAMPLES / "bdus-d" / "truth.xml"), sf)
    names = tuple(n for n in ESTIMABLE if getattr(sf.stand.accuracy, n) > 0.0)
    on = dataclasses.replace(sf, stand=dataclasses.replace(sf.stand, estimate=names))
    common, own = draw_stand_errors(on, 5)
    raw = simulated_raw(on, dataclasses.replace(truth, stand=common, position_stand=own), 5)
    res = calibrate(on, raw, True, [], None, with_budget=False)
    assert res.stand_estimate is not None
    for f in res.fits:
        groups = f.bias_length_groups or ()
        assert all(g.shortest != 3.0 or g.longest >= 10.0 for g in groups), (f.channel, groups)
        assert not any(g.shortest == 6.0 for g in groups), (f.channel, groups)
