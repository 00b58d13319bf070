"""Words of the protocol's stand-estimate table (strapcal.render.protocol.stand_estimate),
English and Russian; merged into `strapcal.render.i18n`."""

from __future__ import annotations

# key: (English, Russian)
STAND_ESTIMATE_WORDS: dict[str, tuple[str, str]] = {
    "stand-estimate": (
        "Stand offsets estimated with the coefficients",
        "Смещения стенда, оценённые вместе с коэффициентами",
    ),
    "stand-estimate-note": (
        "The coefficients' σ hold the uncertainty of these estimates instead of the "
        "stand accuracy's common part.",
        "σ коэффициентов содержат неопределённость этих оценок вместо общей части "
        "погрешности стенда.",
    ),
    "stand-not-estimated": ("Not estimated", "Не оценивались"),
    "sample-clock": (
        "Turn rates: the logged table angle over the device's own sample clock, its "
        "period fitted to the time stamps of",
        "Скорости вращения: регистрируемый угол стола по собственной шкале отсчётов "
        "прибора, её период оценён по меткам времени",
    ),
    "sample-clock-positions": ("positions", "положений"),
    "sample-clock-nominal": ("nominal", "номинально"),
    "sample-clock-sigma": ("relative 1σ", "относительная σ"),
    "sample-clock-note": (
        "This σ is the turn rate's part of every σ, common to all turns; the stand's "
        "rate accuracy does not act, the table angle being logged.",
        "Эта σ входит во все σ как составляющая скорости вращения, общая для всех "
        "вращений; точность скорости стенда не действует, так как угол стола "
        "регистрируется.",
    ),
    "sample-clock-time-base": (
        "With the time base's accuracy above, in quadrature: the two are one rate error.",
        "Вместе с точностью шкалы времени выше, в квадратуре: обе — одна погрешность скорости.",
    ),
    "sample-clock-kept": (
        "Positions that kept their own time stamps (warned)",
        "Положения, сохранившие собственные метки времени (с предупреждением)",
    ),
    "placement-accuracy": ("Placement (hand-held session)", "Установка (ручной сеанс)"),
    "placement-error": ("placement error of a face", "погрешность установки грани"),
    "placement-note": (
        "No rate table: each static face's attitude is fitted from gravity (heading "
        "unknown), and its placement error enters the σ; the stand accuracies do not apply.",
        "Поворотного стенда нет: ориентация каждой статической грани оценивается по "
        "вектору силы тяжести (курс неизвестен), погрешность установки входит в σ; "
        "точность стенда не применяется.",
    ),
    "prior-sigma": ("σ before the fit", "σ до оценки"),
    "sigma-temperature": ("σ temperature reading", "σ измерения температуры"),
    "temperature-accuracy": ("temperature reading", "измерение температуры"),
    "time-base-accuracy": (
        "time base of the logged times (relative rate)",
        "шкала времени регистрации (относительная скорость хода)",
    ),
    "split-common": ("common to the run", "общая для прогона"),
    "split-per-position": ("per position", "для каждого положения"),
    "split-both": ("common and per position", "общая и для каждого положения"),
    "left-out-not-acting": (
        "does not act on the data (the table angle is logged)",
        "не влияет на данные (угол стола регистрируется)",
    ),
    "left-out-absorbed": (
        "not observable with this plan: the fitted coefficients absorb it",
        "ненаблюдаем при этом плане: его поглощают оцениваемые коэффициенты",
    ),
    "left-out-collinear": (
        "not observable with this plan: it acts like another offset",
        "ненаблюдаем при этом плане: действует как другое смещение",
    ),
    "left-out-weak": (
        "the plan determines it worse than its prior accuracy",
        "план определяет его хуже его априорной точности",
    ),
}
