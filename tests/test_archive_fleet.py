"""The archive's questions on a simulated fleet (30 units × 4 yearly calibrations,
known drifts, two planted outliers; see archive_fleet.py), on SQLite and PostgreSQL:
history recovers each drift within its printed σ, fleet names exactly the planted
outliers, due lists the right units."""

from __future__ import annotations

import datetime as dt
import re

import archive_fleet as af
import numpy as np
import pytest
import strapcal.archive
from archive_backends import BACKENDS, archive_url_for
from strapcal.archive.drift import drifts, weighted_line
from strapcal.archive.fleet import populations
from strapcal.archive.ingest import prepare
from strapcal.archive.plots import fleet_plots
from strapcal.cli.app import main

DTG_TYPE = "DTG rate-sensor unit"


@pytest.fixture(scope="session")
def fleet(tmp_path_factory):
    return af.build(tmp_path_factory.mktemp("fleet"))


@pytest.fixture(scope="session")
def prepared(fleet):
    """Each fleet file read and checked once (the read half of `add`, ~50 ms a file),
    stored into each backend's archive by the other half."""
    return [prepare(c.path) for c in fleet.files]


@pytest.fixture(scope="module", params=BACKENDS)
def fleet_url(request, fleet, prepared, tmp_path_factory):
    url = archive_url_for(request.param, request, tmp_path_factory.mktemp("fleet-archive"))
    with strapcal.archive.open(url) as archive:
        for c, incoming in zip(fleet.files, prepared):
            assert archive.store(incoming, c.interval_days).new
    return url


def test_history_recovers_every_drift_within_its_sigma(fleet, fleet_url):
    z = []
    with strapcal.archive.open(fleet_url, create=False) as archive:
        for i in range(af.N_UNITS):
            serial = f"S{i + 1:03d}"
            history = archive.history(serial)
            assert [r.test_date.year for r in history] == [2022, 2023, 2024, 2025]
            for d in drifts(history):
                z.append((d.rate - fleet.drift[(serial, d.channel, d.name)]) / d.sigma_rate)
    z = np.array(z)
    assert len(z) == af.N_UNITS * af.parameter_count(af.BASE)
    # (rate − truth)/σ must be standard normal: 840 draws pin its spread to ±2.4 %.
    assert abs(np.mean(z)) < 0.11  # 3 standard errors
    assert 0.92 < np.std(z) < 1.08
    assert 0.63 < np.mean(np.abs(z) < 1) < 0.73  # 68.3 % ± 3 standard errors
    assert np.max(np.abs(z)) < 4.5


def test_weighted_line_sigma_matches_monte_carlo():
    """u(b) of the weighted fit against the spread of b over 4000 simulated
    histories with unequal σ (independent of the archive)."""
    rng = np.random.default_rng(5)
    t = np.array([0.0, 1.1, 1.9, 3.2, 4.0])
    sigma = np.array([1.0, 2.0, 0.5, 1.5, 1.0])
    slopes = []
    for _ in range(4000):
        y = 3.0 + 0.7 * t + sigma * rng.standard_normal(t.size)
        slopes.append(weighted_line(t, y, sigma)[3])
    u_b = weighted_line(t, t, sigma)[4]
    assert np.std(slopes, ddof=1) == pytest.approx(u_b, rel=0.04)  # 4000 draws: 1.1 % s.e.
    assert np.mean(slopes) == pytest.approx(0.7, abs=4 * u_b / np.sqrt(4000))


def test_history_command_prints_the_drift_and_that_it_leaves_the_tolerance(
    fleet_url, tmp_path, capsys
):
    args = ["history", af.DRIFTER, "--channel", "G1", "--parameter", "mu", "--archive", fleet_url]
    assert main([*args, "--plots", str(tmp_path / "a")]) == 0
    out = capsys.readouterr().out
    found = re.search(r"drift (\S+) ± (\S+) per year", out)
    rate, sigma = float(found[1]), float(found[2])
    assert abs(rate - af.DRIFTER_RATE) < 3 * sigma
    assert re.search(
        r"at due \S+: \S+ ± \S+ \(k = 2\): leaves the tolerance 0 ± 9.69627e-05$", out, re.M
    )
    assert out.count(" ± ") == 1 + 4 + 3  # heading, four values, drift, prediction, tolerance
    png = (tmp_path / "a" / "G1-mu.png").read_bytes()
    assert png.startswith(b"\x89PNG")
    assert main([*args, "--plots", str(tmp_path / "b")]) == 0
    assert (tmp_path / "b" / "G1-mu.png").read_bytes() == png  # same inputs, same bytes
    assert main(["history", "S005", "--parameter", "beta", "--archive", fleet_url]) == 0
    assert capsys.readouterr().out.count("stays in the tolerance") == 4


def test_fleet_names_exactly_the_planted_outliers(fleet, fleet_url, capsys, tmp_path):
    assert main(["fleet", DTG_TYPE, "--archive", fleet_url]) == 0
    out = capsys.readouterr().out
    assert f"fleet {DTG_TYPE}: 30 unit(s)" in out
    named = set(re.findall(r"serial (\S+): (\S+) (\S+) = ", out))
    assert named == set(fleet.planted)
    # The drifter is another type: not in this population.
    assert af.DRIFTER not in out
    with strapcal.archive.open(fleet_url, create=False) as archive:
        pops = populations(archive.latest(DTG_TYPE))
    files = fleet_plots(pops[:2], tmp_path)
    assert [f.name for f in files] == ["G1-mu.png", "G1-beta.png"]


def _expected_due(fleet, on: dt.date, within: int) -> set[str]:
    newest = {}
    for c in fleet.files:  # files are in date order per unit
        newest[c.serial] = c.test_date + dt.timedelta(days=c.interval_days or 365)
    return {s for s, due in newest.items() if due <= on + dt.timedelta(days=within)}


@pytest.mark.parametrize("on, within", [("2026-01-01", 30), ("2026-03-01", 60), ("2025-06-01", 0)])
def test_due_lists_the_right_units(fleet, fleet_url, capsys, on, within):
    assert main(["due", "--on", on, "--within", str(within), "--archive", fleet_url]) == 0
    out = capsys.readouterr().out
    listed = set(re.findall(r"serial (\S+)", out))
    expected = _expected_due(fleet, dt.date.fromisoformat(on), within)
    assert listed == expected
    assert f"{len(expected)} unit(s) due by {on} + {within} days" in out
    # The units that recorded a 730-day interval are not due with the others.
    if on == "2026-03-01":
        assert expected and not set(af.INTERVAL_730) & expected
