"""Words of the uncertainty parts (budget, parameter and canonical tables), English and
Russian. Kept apart from `i18n` (which merges them) so each table stays one screen long.
"""

from __future__ import annotations

# key: (English, Russian)
BUDGET_WORDS: dict[str, tuple[str, str]] = {
    "standard-u": ("u (k = 1)", "u (k = 1)"),
    "dominant-part": ("Dominant part", "Основной вклад"),
    "sigma-bias": ("σ bias instab.", "σ нестаб. смещ."),
    # part:FIELD names the results-file field (strapcal.results.parts)
    "bias-correlation": (
        "Correlation time of the bias instability (each position's mean keeps "
        "φ(T/τ) = 2(T/τ − 1 + e^−T/τ)/(T/τ)² of its variance)",
        "Время корреляции нестабильности смещения (среднее по позиции длительностью T "
        "сохраняет долю φ(T/τ) = 2(T/τ − 1 + e^−T/τ)/(T/τ)² её дисперсии)",
    ),
    "bias-length-groups": (
        "Bias instability by position length",
        "Нестабильность смещения по длительности позиций",
    ),
    "bias-length-groups-note": (
        "No correlation time is stated and the positions differ in length: each group of "
        "positions of similar length (within 20 % of its shortest) carries its own "
        "mean-offset variance, estimated by restricted maximum likelihood from every "
        "position's mean residual; the σ used is the larger of the data's and the "
        "datasheet's; each group's ν (∞ where the datasheet's σ is used) enters every "
        "parameter's effective degrees of freedom.",
        "Время корреляции не задано, а позиции различаются по длительности: каждая группа "
        "позиций близкой длительности (в пределах 20 % от самой короткой) имеет свою "
        "дисперсию смещения среднего, оцененную методом ограниченного максимального "
        "правдоподобия по средним остаткам всех позиций; используется бо́льшая из σ по "
        "данным и по паспорту; ν каждой группы (∞, где используется паспортная σ) входит в "
        "эффективное число степеней свободы параметров.",
    ),
    "group-lengths": ("Lengths, s", "Длительность, с"),
    "group-positions": ("Positions", "Число позиций"),
    "sigma-group-used": ("σ used", "σ исп."),
    "sigma-group-data": ("σ data", "σ по данным"),
    "group-dof": ("ν", "ν"),
    "tau-source:datasheet": ("datasheet", "паспорт"),
    "tau-source:data": ("from the data", "по данным"),
    "part:sigma_noise": ("noise", "шум"),
    "part:sigma_noise_corrected": ("noise", "шум"),
    "part:sigma_bias_instability": ("bias instab.", "нестаб. смещ."),
    "part:sigma_stand": ("stand", "стенд"),
    "part:sigma_temperature": ("temperature reading", "изм. температуры"),
    "parts-note": (
        "u is the combined standard uncertainty (GUM 5.1.2): noise ⊕ bias instability ⊕ "
        "stand, side by side in the error budget of the results file and the protocol; "
        "U = k·u, k = 2 unless a k column gives the Student factor t(ν_eff) (GUM G.4). The "
        "dominant part is the largest of them with its share of u².",
        "u — суммарная стандартная неопределённость (GUM 5.1.2): шум ⊕ нестабильность "
        "смещения ⊕ стенд, составляющие приведены в бюджете погрешностей файла результатов и "
        "протокола; U = k·u, k = 2, если столбец k не даёт коэффициент Стьюдента t(ν_eff) "
        "(GUM G.4). Основной вклад — наибольшая из составляющих и её доля в u².",
    ),
    "budget-parts-note": (
        "σ noise ⊕ σ bias instab. ⊕ σ stand = σ total (quadrature sum, GUM 5.1.2), the u of "
        "the parameter tables (β relative here); the eq. (19) bound, the canonical σ and the "
        "Monte Carlo spread stand beside it for comparison.",
        "σ шум ⊕ σ нестаб. смещ. ⊕ σ стенд = σ полная (сумма в квадратурах, GUM 5.1.2) — u "
        "таблиц параметров (β здесь относительная); оценка по (19), σ канонического метода и "
        "разброс Монте-Карло приведены рядом для сравнения.",
    ),
    "canonical-parts-note": (
        "σ noise ⊕ σ stand = σ total (GUM 5.1.2); for a corrected value σ noise is that of "
        "the position means and of the correction together, with their covariance "
        "(GUM 5.2.2).",
        "σ шум ⊕ σ стенд = σ полная (GUM 5.1.2); для исправленного значения σ шум — шум "
        "средних положений и поправки вместе, с их ковариацией (GUM 5.2.2).",
    ),
    "canonical-temperature-note": (
        "σ temperature reading: the error of the temperature the fit reads moves the "
        "temperature terms the correction removes (each position's mean features and the "
        "regression's coefficients, taken jointly); it is a third part, σ noise ⊕ σ stand ⊕ "
        "σ temperature reading = σ total.",
        "σ измерения температуры: погрешность температуры, по которой ведётся расчёт, "
        "смещает удаляемые поправкой температурные члены (средние признаки положений и "
        "коэффициенты регрессии, совместно); это третья составляющая: σ шум ⊕ σ стенд ⊕ "
        "σ измерения температуры = σ полная.",
    ),
}
