"""Words the Digital Calibration Certificate adds to the protocol's (English and Russian).

The DCC (strapcal.render.dcc) says everything else with the protocol's own words
(`i18n`, which merges this table); these are only the phrases it has and the printed
protocol has not. `{field}`s are filled by the DCC writer (str.format).
"""

from __future__ import annotations

# key: (English, Russian)
DCC_WORDS: dict[str, tuple[str, str]] = {
    # influence conditions: "<quantity>, lowest" (temperature, humidity: feminine in Russian)
    "dcc-lowest": ("lowest", "наименьшая"),
    "dcc-highest": ("highest", "наибольшая"),
    "dcc-mean": ("mean", "средняя"),
    "dcc-logged-temperature": ("temperature logged in the data", "температура по данным"),
    "dcc-data-status": ("Data status", "Статус данных"),
    "dcc-scope": ("Scope of the results", "Область действия результатов"),
    "dcc-coverage": (
        "U = k·u, k = 2 or t_95.45(ν_eff) (GUM G.4, EA-4/02 M:2022 Annex E), per result; "
        "coverage probability 95.45 %",
        "U = k·u, k = 2 или t_95,45(ν_eff) (GUM, G.4; EA-4/02 M:2022, приложение E), для "
        "каждого результата; вероятность охвата 95,45 %",
    ),
    "dcc-reference": (
        "calibration certificate {certificate}, due {due}",
        "сертификат калибровки {certificate}, действителен до {due}",
    ),
    "dcc-tolerance": (
        "nominal {nominal}, tolerance on |value − nominal| {tolerance} {unit}",
        "номинал {nominal}, допуск на |значение − номинал| {tolerance} {unit}",
    ),
    # the results file's SI units in a declaration's text (the D-SI unit is machine-read)
    "dcc-unit:m/s^2": ("m/s²", "м/с²"),
    "dcc-unit:rad": ("rad", "рад"),
    "dcc-unit:rad/s": ("rad/s", "рад/с"),
    "dcc-unit:m/s^2 per reading unit": ("(m/s²) per reading unit", "(м/с²) на ед. показания"),
    "dcc-unit:rad/s per reading unit": ("(rad/s) per reading unit", "(рад/с) на ед. показания"),
    "dcc-unit:rad/s/(m/s^2)": ("(rad/s)/(m/s²)", "(рад/с)/(м/с²)"),
    "dcc-unit:(m/s^2)/(rad/s)": ("(m/s²)/(rad/s)", "(м/с²)/(рад/с)"),
    "dcc-unit:m/s^2/(rad/s)": ("(m/s²)/(rad/s)", "(м/с²)/(рад/с)"),
    # a channel's bias length groups (strapcal.render.dcc.length_groups)
    "dcc-group": ("Group {j} of {n}", "Группа {j} из {n}"),
    "dcc-group-shortest": ("Shortest position length", "Наименьшая длительность позиции"),
    "dcc-group-longest": ("Longest position length", "Наибольшая длительность позиции"),
    "dcc-group-positions": ("Number of positions", "Число позиций"),
    "dcc-group-sigma": (
        "σ used: 1σ offset of a position mean (the larger of the data's and the datasheet's)",
        "Используемая σ: СКО смещения среднего по позиции (бо́льшая из σ по данным и паспортной)",
    ),
    "dcc-group-sigma-data": (
        "σ of the data (restricted maximum likelihood)",
        "σ по данным (метод ограниченного максимального правдоподобия)",
    ),
    "dcc-group-dof": (
        "ν, degrees of freedom of the σ used",
        "ν, число степеней свободы используемой σ",
    ),
    "dcc-group-dof-inf": ("∞: the datasheet's σ (Type B)", "∞: паспортная σ (тип B)"),
}
