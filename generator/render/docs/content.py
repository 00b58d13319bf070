"""Content of the documentation sections: SymPy equations as Typst math, nominal tables.

Equations are derived by `strapcal.model.symbolic` and printed by `strapcal.render.typst.math`;
nothing is typed in from the paper. Inputs ω print as ω (the code names them w).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy as sp
from strapcal.model import symbolic as S
from strapcal.render.docs.reading_terms import printed_reading_terms
from strapcal.render.protocol.cells import Table, parameter_name, table
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.tables import unit_text
from strapcal.render.typst.escape import TypstSafe, markup
from strapcal.render.typst.math import typst_math
from strapcal.service import ServiceFile, Stand
from strapcal.service.features import parse_feature

Words = Callable[[str], TypstSafe]
_QUANTITY = {"accelerometer": "m/s^2", "gyro": "rad/s", "temperature": "K"}
# Display names of the inputs: the code's w_x is the paper's ω_x.
_OMEGA = {
    s: sp.Symbol(s.name.replace("w_", "omega_"), real=True)
    for s in S.INPUT_SYMBOLS
    if s.name.startswith("w_")
}


@dataclass(frozen=True)
class Equation:
    """One displayed equation: an escaped label and Typst math (no `$`)."""

    label: TypstSafe
    math: TypstSafe


def stand_of(src: Any) -> Stand:
    """The stand (kinematics, conventions) of a results or a service file."""
    if src.service is not None:
        return src.service.stand
    s = src.results.header.stand
    return Stand(
        name=s.name,
        latitude=s.latitude,
        g=s.g,
        earth_rate=s.earth_rate,
        lever_arm=s.lever_arm,
        sequence=s.sequence,
        gravity_convention=s.gravity_convention,
        accuracy=s.accuracy,
    )


def _omega(expr: Any) -> Any:
    """`expr` with the code's w_x… printed as the paper's ω_x…."""
    return expr.subs(_OMEGA) if hasattr(expr, "subs") else expr


def _eq(label: TypstSafe, lhs: Any, rhs: Any) -> Equation:
    return Equation(label, TypstSafe(f"{typst_math(_omega(lhs))} = {typst_math(_omega(rhs))}"))


def _rows_equation(label: TypstSafe, lhs: Any, rhs: Any) -> Equation:
    """A column vector equation as one aligned line per element (`K_1 &= …`), so the
    fractions print at display size instead of inside a tall vector."""
    lines = [
        f"{typst_math(_omega(a))} &= {typst_math(_omega(b))}" for a, b in zip(list(lhs), list(rhs))
    ]
    return Equation(label, TypstSafe(" \\\n".join(lines)))


def _lines(lhs: str, terms: list[str], per_line: int) -> TypstSafe:
    """`lhs = t1 + t2 ...` broken into aligned lines of `per_line` terms (Typst `&`, `\\`)."""
    lines = []
    for start in range(0, len(terms), per_line):
        chunk = " ".join(
            t if t.startswith("-") or i == 0 and start == 0 else f"+ {t}"
            for i, t in enumerate(terms[start : start + per_line])
        )
        lines.append(("&= " if start == 0 else "& ") + chunk)
    return TypstSafe(f"{lhs} " + " \\\n".join(lines))


def _printed(terms: list[Any]) -> list[str]:
    return [typst_math(_omega(t)) for t in terms]


def _sum_equation(label: TypstSafe, lhs: Any, terms: list[Any], per_line: int) -> Equation:
    """An equation whose right side is the sum of `terms`, kept in the given order."""
    return Equation(label, _lines(typst_math(lhs), _printed(terms), per_line))


def _reading_terms(kind: str) -> list[Any]:
    """β·n as −μ plus one term per input of R (eq. 6 solved for n, times β)."""
    x = S.INPUT_SYMBOLS[:6]
    num = sp.expand(S.reading(kind, sp.Matrix(x[0:3]), sp.Matrix(x[3:6])) * S.beta)
    terms = [num.subs({s: 0 for s in x})]
    terms += [sp.factor_terms(sp.simplify(num.diff(s))) * s for s in x]
    return [t for t in terms if t != 0]


def _printed_reading(kind: str) -> list[str]:
    return _printed(_reading_terms(kind))


def _kinds(src: Any) -> list[str]:
    chans = src.results.fits if src.results is not None else src.service.device.channels
    return [k for k in dict.fromkeys(c.kind for c in chans) if k in S.KINDS]


def model_equations(stand: Stand, src: Any, w: Words) -> list[Equation]:
    """M, R_A0, R_G0, a and ω of a position, e, C, and per kind n and its K row (eq. 2–9)."""
    RA0, RG0 = S.level_vectors(stand)
    a, om = S.inputs(stand, "instant")
    x = S.INPUT_SYMBOLS
    out = [
        _eq(w("eq-kinematics"), sp.Symbol("M"), S.orientation(stand.sequence)),
        _eq(w("eq-gravity"), sp.Symbol("R_A0"), RA0),
        _eq(w("eq-earth-rate"), sp.Symbol("R_G0"), RG0),
        _eq(w("eq-acceleration"), sp.Matrix(x[0:3]), a),
        _eq(w("eq-rate"), sp.Matrix(x[3:6]), om),
        _eq(w("eq-axis"), sp.Symbol("e"), S.sensitive_axis()),
        _eq(w("eq-frame"), sp.Symbol("C"), S.channel_frame()),
    ]
    for kind in _kinds(src):
        out.append(
            Equation(
                TypstSafe(f"{w('eq-reading')} ({w(kind)})"),
                _lines(
                    typst_math(S.beta * sp.Symbol("n")),
                    printed_reading_terms(kind, _printed_reading),
                    1,
                ),
            )
        )
        out.append(
            _rows_equation(
                TypstSafe(f"{w('eq-k-row')} ({w(kind)})"),
                sp.Matrix(S.K_SYMBOLS),
                sp.Matrix(S.k_row(kind)),
            )
        )
    return out


def unified_equations(src: Any, w: Words) -> list[Equation]:
    """n = Σ k_j·φ_j(R) of every fitted channel (values: the coefficient tables)."""
    if src.results is None:
        return []
    out = []
    for fit in src.results.fits:
        feats = [parse_feature(n) for n in fit.features]
        k = [sp.Symbol(f"k_{j + 1}") for j in range(len(feats))]
        label = TypstSafe(f"{w('eq-unified')} {markup(fit.channel)}")
        terms = [S.unified_row([f], [kj]) for f, kj in zip(feats, k)]
        out.append(_sum_equation(label, sp.Symbol("n"), terms, 7))
    return out


def equations(stand: Stand, src: Any, w: Words) -> list[Equation]:
    """Every equation of the model section."""
    return model_equations(stand, src, w) + unified_equations(src, w)


def _tolerance(ch: Any, name: str) -> tuple[float, str] | None:
    for t in ch.tolerances:
        if t.parameter == name:
            return t.limit, ("relative" if name == "beta" else "")
    return None


def nominal_table(sf: ServiceFile, f: Formatter, w: Words) -> Table:
    """Nominal parameters, tolerances and noise figures of every channel (service file)."""
    rows = []
    for c, ch in enumerate(sf.device.channels):
        q, p = _QUANTITY.get(ch.kind, ""), f"device.channels[{c}]"
        noms = [
            ("mu", ch.bias, q),
            ("beta", ch.scale, f"{q} per reading unit"),
            ("alpha_x", ch.alpha_x, "rad"),
            ("alpha_z", ch.alpha_z, "rad"),
        ]
        noms += [(n, 0.0, "rad/s/(m/s^2)") for n in ("tau", "rho", "epsilon") if _tolerance(ch, n)]
        noms += [(n, 0.0, "rad") for n in ("delta_1", "delta_2") if _tolerance(ch, n)]
        attr = {"mu": "bias", "beta": "scale", "alpha_x": "alpha_x", "alpha_z": "alpha_z"}
        for name, value, unit in noms:
            tol = _tolerance(ch, name)
            k = [t.parameter for t in ch.tolerances].index(name) if tol else -1
            tcell = (
                "—"
                if tol is None
                else f.num(tol[0], f"{p}.tolerances[{k}].limit", "" if tol[1] else unit)
                + (f" ({w('relative')})" if tol and tol[1] else "")
            )
            src = f"{p}.{attr[name]}" if name in attr else "0"
            rows.append(
                [
                    markup(ch.id),
                    parameter_name(name),
                    f.num(value, src, unit, 7) if name in attr else "0",
                    tcell,
                    _unit(unit, w),
                ]
            )
        for name, label in (
            ("noise_density", "noise-density"),
            ("bias_instability", "bias-instability"),
        ):
            unit = f"{q}/sqrtHz" if name == "noise_density" else q
            rows.append(
                [
                    markup(ch.id),
                    w(label),
                    f.num(getattr(ch, name), f"{p}.{name}", unit),
                    "—",
                    _unit(unit, w),
                ]
            )
    return table(
        [w("channel"), w("parameter"), w("nominal"), w("tolerance"), w("unit")],
        rows,
        ["left", "left", "right", "right", "left"],
    )


def _unit(unit: str, w: Words) -> TypstSafe:
    return unit_text(unit, w)
