"""An independent check of the printed ν_eff: the ν the printed σ² actually has.

    .venv/bin/python benchmarks/nu_check.py EXAMPLE|FOLDER --out DIR
        [--seed 1 [2 …]] [--shipped] [--all] [--boot 400]

Reads the runs `benchmarks/montecarlo_chunked.py run` stored in DIR (one truth, the
same seeds) and prints, per parameter and method:

* ν_mc = 2·mean(σ²)²/var(σ²) over the runs: the degrees of freedom of the printed
  variance as the Monte Carlo sees it (a scaled χ²_ν has exactly this ratio,
  Satterthwaite 1946, GUM G.4.1's reference law), with its 95 % bootstrap band
  (runs resampled); ν_mc > 2000 prints as ∞ (its band's upper end then is too);
* the printed ν_eff, read back from each run's printed k (k = t_95.45(ν) rounded to
  two decimals, strapcal.results.coverage: the largest integer ν giving that k;
  k = 2 means ν ≥ 502, printed as ∞), as the median and the harmonic mean over runs;
* the coverage of the truth by U = k·σ with the printed k, with k = 2, and with
  k = t_95.45(ν_mc) (one k for every run of the parameter), against p = 95.45 % and
  the binomial 99.73 % band of the run count;
* that coverage apart for the runs that print ν = ∞ (k = 2: every part Type B or at
  its datasheet floor) and for the others, per parameter and pooled: ∞ is the right ν
  for a floored variance when those runs cover as the rest do.

This is the reference a ν rule is judged by: it uses neither the code's formula for ν
nor its parts, only what the results files printed and the truth. Rows are sorted by
ν_mc, smallest first; `--all` prints every parameter (default: the 25 smallest).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
from scipy.special import stdtrit
from strapcal.model.physical import NAMES

sys.path.insert(0, str(Path(__file__).parent))
from montecarlo_chunked import _context, load_chunks, report_from  # noqa: E402
from montecarlo_coverage import band  # noqa: E402

P = 0.9545
T_P = 0.5 + P / 2.0
CUT = 2000.0  # ν_mc beyond this reads ∞: var(σ²) is then sampling noise of ~0
NU_TABLE = np.arange(1, 503)
K_TABLE = np.round(stdtrit(NU_TABLE, T_P), 2)


def nu_mc(s2: np.ndarray) -> float:
    """2·mean²/var of the printed variances `s2` (module doc); ∞ beyond CUT."""
    v = float(np.var(s2, ddof=1))
    if v <= 0.0:
        return math.inf
    nu = 2.0 * float(np.mean(s2)) ** 2 / v
    return math.inf if nu > CUT else nu


def nu_band(s2: np.ndarray, boot: int, rng: np.random.Generator) -> tuple[float, float]:
    """The 2.5–97.5 % bootstrap band of `nu_mc(s2)` over `boot` resamples of the runs."""
    n = len(s2)
    vals = np.array([nu_mc(s2[rng.integers(0, n, n)]) for _ in range(boot)])
    vals = np.where(np.isinf(vals), 2.0 * CUT, vals)  # ∞ sorts last; read back as ∞
    lo, hi = (float(np.quantile(vals, q)) for q in (0.025, 0.975))
    return (math.inf if lo > CUT else lo), (math.inf if hi > CUT else hi)


def printed_nu(k: np.ndarray) -> np.ndarray:
    """The ν each printed k stands for (module doc); ∞ where k = 2."""
    out = np.full(len(k), math.inf)
    for i, kk in enumerate(k):
        if kk > 2.0:
            hit = NU_TABLE[K_TABLE >= kk - 1e-9]
            out[i] = float(hit.max()) if hit.size else 1.0
    return out


def t_factor(nu: float) -> float:
    """k = t_95.45(ν) (unrounded; 2 for ν = ∞)."""
    return 2.0 if math.isinf(nu) else float(stdtrit(nu, T_P))


def _split(z: np.ndarray, k: np.ndarray, nu: np.ndarray) -> dict[str, float]:
    """U coverage of the runs whose printed ν is ∞ (k = 2) and of the others, apart,
    with their counts: a ν of ∞ (a variance at its datasheet floor, a Type B part) is
    right when the runs that print it cover as the rest do (NaN: no such run)."""
    inf = np.isinf(nu)
    out = {"n_inf": float(inf.sum()), "n_fin": float((~inf).sum())}
    for key, sel in (("cov_inf", inf), ("cov_fin", ~inf)):
        out[key] = float(np.mean(z[sel] <= k[sel])) if sel.any() else math.nan
    return out


def _part(cov: float, n: float) -> str:
    return "–" if math.isnan(cov) else f"{100 * cov:5.1f}% ({n:.0f})"


def _pooled(rows: list[dict]) -> str:  # type: ignore[type-arg]
    """The U coverage over every (parameter, run) whose printed ν is ∞, and over the
    rest, pooled across `rows` (`_split`)."""
    out = []
    for key, n, what in (("cov_inf", "n_inf", "ν = ∞"), ("cov_fin", "n_fin", "ν < ∞")):
        total = sum(r[n] for r in rows)
        hit = sum(r[n] * r[key] for r in rows if r[n])
        out.append(f"{what}: {100 * hit / total:.2f} % of {total:.0f}" if total else f"{what}: –")
    return "printed-k U coverage pooled over parameters, runs printing " + "; ".join(out)


def _fmt(nu: float) -> str:
    return "∞" if math.isinf(nu) else f"{nu:.1f}"


def rows_of(ctx, notes, runs, seed, boot):  # type: ignore[no-untyped-def]
    """One row per (method, channel, parameter) with finite σ in every run."""
    report = report_from(ctx, notes, runs, seed)
    kinds = {c.id: c.kind for c in ctx.service.device.channels}
    rng = np.random.default_rng(12345)
    rows = []
    for method in ("regression", "canonical"):
        for cid, err in report.errors.get(method, {}).items():
            sig = np.array([e.sigmas[method][cid] for e in runs])
            k = np.array([e.factors[method][cid] for e in runs])
            for j, pname in enumerate(NAMES[kinds[cid]]):
                e, sg, kk = err[:, j], sig[:, j], k[:, j]
                ok = np.isfinite(e) & np.isfinite(sg) & (sg > 0) & np.isfinite(kk)
                if ok.sum() < 10:
                    continue
                e, sg, kk = e[ok], sg[ok], kk[ok]
                s2 = sg**2
                nu = nu_mc(s2)
                lo, hi = nu_band(s2, boot, rng)
                pn = printed_nu(kk)
                z = np.abs(e) / sg
                inv = float(np.mean(1.0 / pn))
                harm = math.inf if inv == 0.0 else 1.0 / inv
                rows.append(
                    dict(
                        meth=method[:3],
                        channel=cid,
                        param=pname,
                        nu_mc=nu,
                        band=(lo, hi),
                        nu_med=float(np.median(pn)),
                        nu_harm=harm,
                        k_mean=float(np.mean(kk)),
                        cov_k=float(np.mean(z <= kk)),
                        cov_2=float(np.mean(z <= 2.0)),
                        cov_mc=float(np.mean(z <= t_factor(nu))),
                        cov_3=float(np.mean(z <= 3.0)),
                        spread=float(np.std(e, ddof=1) / np.sqrt(np.mean(s2))),
                        **_split(z, kk, pn),
                    )
                )
    return rows


def table(name: str, out: Path, seeds: list[int], shipped: bool, every: bool, boot: int) -> str:
    """The table (module doc) over the stored runs."""
    kind = "shipped" if shipped else "varied"
    label = Path(name).name
    ctx, notes = _context(name, shipped)
    runs = [e for s in seeds for e in load_chunks(out / f"{label}-{kind}-s{s}")]
    if any(not isinstance(e.factors, dict) or "canonical" not in e.factors for e in runs):
        raise SystemExit("runs stored without coverage factors: rerun them with this code")
    rows = rows_of(ctx, notes, runs, seeds[0], boot)
    rows.sort(key=lambda r: (r["nu_mc"], r["meth"], r["channel"], r["param"]))
    n = len(runs)
    lo, hi = band(n)
    head = (
        f"== {label}: {n} runs (seeds {' '.join(map(str, seeds))}), {kind} truth; ν_mc ="
        f" 2·mean(σ²)²/var(σ²), bootstrap 95 % band ({boot} resamples); U coverage against"
        f" {100 * P:.2f} %, binomial 99.73 % band {100 * lo:.1f}–{100 * hi:.1f} %\n"
    )
    for m in ("reg", "can"):
        mine = [r for r in rows if r["meth"] == m]
        if not mine:
            continue
        low = [r for r in mine if r["nu_mc"] < 50]
        head += (
            f"  {m}: {len(mine)} parameters; mean U coverage printed k "
            f"{100 * np.mean([r['cov_k'] for r in mine]):.2f} %, k = 2 "
            f"{100 * np.mean([r['cov_2'] for r in mine]):.2f} %, k(ν_mc) "
            f"{100 * np.mean([r['cov_mc'] for r in mine]):.2f} %; below the band with printed"
            f" k: {sum(r['cov_k'] < lo for r in mine)}, above: "
            f"{sum(r['cov_k'] > hi for r in mine)}; ν_mc < 50: {len(low)}"
        )
        if low:
            head += (
                f" (their U coverage printed k {100 * np.mean([r['cov_k'] for r in low]):.2f} %,"
                f" k = 2 {100 * np.mean([r['cov_2'] for r in low]):.2f} %, k(ν_mc) "
                f"{100 * np.mean([r['cov_mc'] for r in low]):.2f} %; printed ν median of "
                f"medians {np.median([r['nu_med'] for r in low]):.1f})"
            )
        head += f"\n  {m}: {_pooled(mine)}\n"
    lines = [
        f"{'meth':5}{'chan':6}{'param':11}{'ν_mc':>7}{'band':>14}{'ν med':>7}{'ν harm':>7}"
        f"{'k mean':>7}{'U k':>7}{'U 2':>7}{'U ν_mc':>7}{'3σ':>7}{'spr/σ':>7}"
        f"{'U ν=∞ (runs)':>15}{'U ν<∞ (runs)':>15}"
    ]
    for r in rows if every else rows[:25]:
        b = f"{_fmt(r['band'][0])}–{_fmt(r['band'][1])}"
        lines.append(
            f"{r['meth']:5}{r['channel']:6}{r['param']:11}{_fmt(r['nu_mc']):>7}{b:>14}"
            f"{_fmt(r['nu_med']):>7}{_fmt(r['nu_harm']):>7}{r['k_mean']:7.2f}"
            f"{100 * r['cov_k']:6.1f}%{100 * r['cov_2']:6.1f}%{100 * r['cov_mc']:6.1f}%"
            f"{100 * r['cov_3']:6.1f}%{r['spread']:7.3f}"
            f"{_part(r['cov_inf'], r['n_inf']):>15}{_part(r['cov_fin'], r['n_fin']):>15}"
        )
    return head + "\n".join(lines)


def main() -> None:
    """Print the table (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("example")
    ap.add_argument("--out", required=True)
    ap.add_argument("--seed", type=int, nargs="+", default=[1], help="pooled over these")
    ap.add_argument("--shipped", action="store_true")
    ap.add_argument("--all", action="store_true")
    ap.add_argument("--boot", type=int, default=400)
    args = ap.parse_args()
    print(table(args.example, Path(args.out), args.seed, args.shipped, args.all, args.boot))


if __name__ == "__main__":
    main()
