"""A simulated fleet for the archive tests, built cheaply: modified copies of the
bundled bdus-d results file (no calibration is run).

30 units × 4 yearly calibrations. Every parameter of unit i at year k is
    value = v0 + spread·zᵢ + drift_i·(t_k − t_last) + σ·ε_ik
with v0 the example's value, σ the example's stated σ, zᵢ and the drift
multipliers normal quantiles in a shuffled order, ε_ik standard normal (seeded):
at the newest calibration the population is stratified, with no accidental 3σ
unit, so the planted outliers are the only right answer. Two outliers are planted
(PLANTED), a fifth-year-style drifter of another type leaves its tolerance, and
the units of INTERVAL_730 record a 730-day interval on their newest calibration.
Files keep one plan position and quality record to stay small (load ≈ 50 ms).
"""

from __future__ import annotations

import dataclasses
import datetime as dt
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.stats import norm
from strapcal.results import Results
from strapcal.results.read import load_results
from strapcal.results.write import results_to_bytes

ROOT = Path(__file__).resolve().parent.parent
BASE = ROOT / "examples" / "bdus-d" / "results.xml"
N_UNITS = 30
N_YEARS = 4
SPREAD = 5.0  # population spread of each parameter, in units of its stated σ
DRIFT = 1.0  # population spread of the drift, stated σ per year
FIRST = dt.date(2022, 1, 10)
STAGGER_DAYS = 7  # unit i is tested i·7 days after unit 0 each year
PLANTED = {("S007", "G2", "mu"): 12.0, ("S019", "G4", "beta"): -12.0}  # offsets in spread
INTERVAL_730 = ("S001", "S002", "S003")
DRIFTER = "D001"
DRIFTER_TYPE = "drifting test unit"
DRIFTER_RATE = 30e-6  # rad/s per year on G1 mu: tolerance 9.7e-5 is left in year 4


@dataclass(frozen=True)
class Calib:
    """One simulated calibration file and what it was made from."""

    path: Path
    serial: str
    device_type: str
    test_date: dt.date
    interval_days: int | None


@dataclass(frozen=True)
class Fleet:
    """The files (in add order) and the truths: drift per (serial, channel, name)
    in unit per year, and the planted outliers."""

    files: tuple[Calib, ...]
    drift: dict[tuple[str, str, str], float]
    planted: frozenset[tuple[str, str, str]]


def _stripped(r: Results) -> Results:
    # One raw file: the run's first, not the simulator's SIMULATED marker.
    run = tuple(f for f in r.header.raw_files if f.path != "SIMULATED")[:1]
    h = dataclasses.replace(r.header, plan=r.header.plan[:1], raw_files=run)
    fits = tuple(dataclasses.replace(f, residuals=(), degree_table=()) for f in r.fits)
    return dataclasses.replace(
        r, header=h, quality=r.quality[:1], fits=fits, budget=None, noise=None, canonical=None
    )


def _variant(base: Results, serial: str, dtype: str, date: dt.date, values: dict) -> Results:
    device = dataclasses.replace(base.header.device, serial=serial, type=dtype)
    header = dataclasses.replace(base.header, device=device, test_date=date.isoformat())
    fits = tuple(
        dataclasses.replace(
            f,
            parameters=tuple(
                dataclasses.replace(p, value=values.get((f.channel, p.name), p.value))
                for p in f.parameters
            ),
        )
        for f in base.fits
    )
    return dataclasses.replace(base, header=header, fits=fits)


def _write(results: Results, path: Path) -> None:
    path.write_bytes(results_to_bytes(results, str(path)))


def build(folder: Path, seed: int = 17) -> Fleet:
    """Write the fleet's results files into `folder`."""
    rng = np.random.default_rng(seed)
    base = _stripped(load_results(BASE))
    params = [(f.channel, p) for f in base.fits for p in f.parameters]
    quantiles = norm.ppf((np.arange(N_UNITS) + 0.5) / N_UNITS)
    offset = {(c, p.name): rng.permutation(quantiles) for c, p in params}
    rate = {(c, p.name): rng.permutation(quantiles) for c, p in params}
    files, drift = [], {}
    for k in range(N_YEARS):
        for i in range(N_UNITS):
            serial = f"S{i + 1:03d}"
            date = FIRST + dt.timedelta(days=365 * k + STAGGER_DAYS * i)
            t = 365 * k / 365.25
            t_last = 365 * (N_YEARS - 1) / 365.25
            values = {}
            for c, p in params:
                z = offset[(c, p.name)][i] + PLANTED.get((serial, c, p.name), 0.0)
                d = DRIFT * p.sigma * rate[(c, p.name)][i]
                drift[(serial, c, p.name)] = d
                values[(c, p.name)] = (
                    p.value
                    + SPREAD * p.sigma * z
                    + d * (t - t_last)
                    + p.sigma * rng.standard_normal()
                )
            r = _variant(base, serial, base.header.device.type, date, values)
            path = folder / f"{serial}-{date}.xml"
            _write(r, path)
            last = k == N_YEARS - 1
            files.append(
                Calib(path, serial, r.header.device.type, date,
                      730 if last and serial in INTERVAL_730 else None)
            )  # fmt: skip
    for k in range(N_YEARS):
        date = FIRST + dt.timedelta(days=365 * k)
        value = DRIFTER_RATE * k + base.fits[0].parameter("mu").sigma * rng.standard_normal()
        r = _variant(base, DRIFTER, DRIFTER_TYPE, date, {("G1", "mu"): value})
        path = folder / f"{DRIFTER}-{date}.xml"
        _write(r, path)
        files.append(Calib(path, DRIFTER, DRIFTER_TYPE, date, None))
    return Fleet(tuple(files), drift, frozenset(PLANTED))


def small_copy(source: Path, target: Path) -> Path:
    """`source` results file rewritten small (one position, no budget) at `target`."""
    _write(_stripped(load_results(source)), target)
    return target


def unit_copies(folder: Path, count: int, prefix: str = "R") -> list[Path]:
    """`count` small results files of distinct units (serials prefix001…), one
    calibration each, all dated 2025-06-01."""
    base = _stripped(load_results(BASE))
    paths = []
    for i in range(count):
        r = _variant(base, f"{prefix}{i + 1:03d}", base.header.device.type, dt.date(2025, 6, 1), {})
        path = folder / f"{prefix}{i + 1:03d}.xml"
        _write(r, path)
        paths.append(path)
    return paths


def parameter_count(path: Path) -> int:
    """The physical parameters of a results file: the rows the archive stores for it."""
    from strapcal.results.read import load_results

    return sum(len(f.parameters) for f in load_results(str(path)).fits)
