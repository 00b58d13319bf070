"""One table of the symbols every renderer prints: protocol, docs, figures, budget CLI.

Each quantity of the results file (a stand parameter of eq. (12), a channel
parameter of eq. (13), a canonical-method quantity) has one symbol, written as
Typst math (tables, legend), matplotlib mathtext (figures) and plain Unicode
(console), one meaning per language (i18n `sym:KEY`), and its display units (SI unit keys of
`strapcal.render.protocol.format.DISPLAY_UNITS`, per channel kind where they differ),
so a symbol and its unit are the same in every section. Meanings follow the
reference paper (REFERENCE below): ψ about the table's inner (I), middle (M) and
outer (O) axes, χ the rotation-angle factor, Ω_c the table's commanded rate.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Symbol:
    """A quantity's symbol in three notations and its display units; its meaning is the
    i18n word `sym:KEY` (`strapcal.render.i18n_presentation`).

    `units`: (channel kind or "" for any, SI unit key) pairs; empty when the quantity
    has no single unit (a matrix, a reading).
    """

    key: str
    typst: str
    mathtext: str
    text: str
    units: tuple[tuple[str, str], ...] = ()


_A, _G = "accelerometer", "gyro"
_KW = "(m/s^2)/(rad/s)"  # an accelerometer's rate cross-sensitivity
STAND_SYMBOLS: tuple[Symbol, ...] = (
    Symbol("g", "g", "$g$", "g", (("", "m/s^2"),)),
    Symbol("earth_rate", "Omega_E", r"$\Omega_E$", "ΩE", (("", "rad/s:deg/h"),)),
    Symbol("rate", "Omega_c", r"$\Omega_c$", "Ωc", (("", "rad/s:deg/s"),)),
    Symbol("latitude", "phi", r"$\varphi$", "φ", (("", "rad"),)),
    Symbol("psi_i", "psi_I", r"$\psi_I$", "ψI", (("", "rad"),)),
    Symbol("psi_m", "psi_M", r"$\psi_M$", "ψM", (("", "rad"),)),
    Symbol("psi_o", "psi_O", r"$\psi_O$", "ψO", (("", "rad"),)),
    Symbol("chi", "chi", r"$\chi$", "χ", (("", "1"),)),
)
CHANNEL_SYMBOLS: tuple[Symbol, ...] = (
    Symbol("mu", "mu", r"$\mu$", "μ", ((_A, "m/s^2"), (_G, "rad/s"))),
    Symbol(
        "beta",
        "beta",
        r"$\beta$",
        "β",
        ((_A, "m/s^2 per reading unit"), (_G, "rad/s per reading unit")),
    ),
    Symbol("alpha_x", "alpha_X", r"$\alpha_X$", "αX", (("", "rad"),)),
    Symbol("alpha_z", "alpha_Z", r"$\alpha_Z$", "αZ", (("", "rad"),)),
    Symbol("delta_1", "delta_1", r"$\delta_1$", "δ1", (("", "rad"),)),
    Symbol("delta_2", "delta_2", r"$\delta_2$", "δ2", (("", "rad"),)),
    Symbol("tau", "tau", r"$\tau$", "τ", ((_G, "rad/s/(m/s^2)"),)),
    Symbol("rho", "rho", r"$\rho$", "ρ", ((_G, "rad/s/(m/s^2)"),)),
    Symbol("epsilon", "epsilon", r"$\varepsilon$", "ε", ((_G, "rad/s/(m/s^2)"),)),
    Symbol("rate_cross_1", "kappa_(omega 1)", r"$\kappa_{\omega 1}$", "κω1", ((_A, _KW),)),
    Symbol("rate_cross_2", "kappa_(omega 2)", r"$\kappa_{\omega 2}$", "κω2", ((_A, _KW),)),
    Symbol("rate_cross_3", "kappa_(omega 3)", r"$\kappa_{\omega 3}$", "κω3", ((_A, _KW),)),
)
# Quantities of the method that are not results-file parameters.
METHOD_SYMBOLS: tuple[Symbol, ...] = (
    Symbol("K", "K", "$K$", "K", ()),
    Symbol("R", "R", "$R$", "R", ()),
    Symbol("a", "a", "$a$", "a", (("", "m/s^2"),)),
    Symbol("omega", "omega", r"$\omega$", "ω", (("", "rad/s:deg/s"),)),
    Symbol("n", "n", "$n$", "n", ()),
    Symbol("k_j", "k_j", "$k_j$", "kj", ()),
    Symbol("D_pm", "D_(plus.minus)", r"$D_\pm$", "D±", ()),
    Symbol("U", "U", "$U$", "U", ()),
)
ALL_SYMBOLS: tuple[Symbol, ...] = STAND_SYMBOLS + CHANNEL_SYMBOLS + METHOD_SYMBOLS
# Aliases of the results file for the same quantity.
_ALIASES = {"cross_w_1": "rate_cross_1", "cross_w_2": "rate_cross_2", "cross_w_3": "rate_cross_3"}
BY_KEY: dict[str, Symbol] = {s.key: s for s in ALL_SYMBOLS}
BY_KEY.update({alias: BY_KEY[key] for alias, key in _ALIASES.items()})

# The reference paper, cited in full (its own citation lines, in Russian and in English).
REFERENCE: tuple[str, str] = (
    "Ilyushin P. A. Strapdown inertial measurement unit precision parameters calculation "
    "errors during calibration with canonical method and linear regression method "
    "analysis // Trudy MAI. 2025. No. 145. (In Russ.). "
    "URL: https://trudymai.ru/published.php?ID=186885",
    "Илюшин П. А. Анализ относительной погрешности определения точностных параметров "
    "бесплатформенного инерциального прибора при калибровке каноническим методом и "
    "методом линейной регрессии // Труды МАИ. 2025. № 145. "
    "URL: https://trudymai.ru/published.php?ID=186885",
)


def symbol_text(key: str) -> str:
    """The plain Unicode symbol of a results name (`psi_i` → ψI); the name when unknown."""
    s = BY_KEY.get(key)
    return s.text if s is not None else key


def mathtext(key: str) -> str:
    """The matplotlib mathtext of a results name; unknown names as literal text."""
    s = BY_KEY.get(key)
    return s.mathtext if s is not None else key.replace("$", r"\$")


def typst_math(key: str) -> str | None:
    """The Typst math source of a results name; None when the name has no symbol."""
    s = BY_KEY.get(key)
    return s.typst if s is not None else None


def reference(lang: str) -> str:
    """The reference paper in the language of the document (ru: its Russian citation)."""
    return REFERENCE[1] if lang == "ru" else REFERENCE[0]
