"""Words of protocols and documentation sections, in Russian and English.

One table, one lookup. Templates get words through `words(lang)` (a dict of
plain strings, escaped by the Jinja finalizer like any other data), and the
layout library gets its own words through `lib_words(lang)` as Typst arguments.
"""

from __future__ import annotations

from typing import Literal

from .errors import StrapcalError
from .typst_escape import markup

Language = Literal["ru", "en"]
LANGUAGES: tuple[Language, ...] = ("en", "ru")

# key: (English, Russian)
_WORDS: dict[str, tuple[str, str]] = {
    # page furniture and layout library
    "page": ("Page", "Стр."),
    "of": ("of", "из"),
    "serial-word": ("S/N", "Зав. №"),
    "pass": ("PASS", "СООТВЕТСТВУЕТ"),
    "fail": ("FAIL", "НЕ СООТВЕТСТВУЕТ"),
    "role": ("Role", "Должность"),
    "name": ("Name", "Ф. И. О."),
    "signature": ("Signature", "Подпись"),
    "date": ("Date", "Дата"),
    "key": ("Item", "Параметр"),
    "value": ("Value", "Значение"),
    # titles and sections
    "protocol-title": ("Calibration protocol", "Протокол калибровки"),
    "device": ("Device", "Прибор"),
    "device-type": ("Device type", "Тип прибора"),
    "model": ("Model", "Модель"),
    "serial": ("Serial number", "Заводской номер"),
    "conditions": ("Test conditions", "Условия испытаний"),
    "stand": ("Rate table", "Испытательный стенд"),
    "latitude": ("Latitude", "Широта"),
    "gravity": ("Gravity", "Ускорение свободного падения"),
    "earth-rate": ("Earth rate", "Угловая скорость вращения Земли"),
    "data-quality": ("Data quality", "Качество данных"),
    "positions": ("Positions", "Положения"),
    "samples": ("Samples", "Отсчёты"),
    "rejected": ("Rejected", "Отбраковано"),
    "coefficients": ("Transformation matrix K", "Матрица преобразования K"),
    "parameters": ("Channel parameters", "Параметры измерительных каналов"),
    "canonical-vs-regression": ("Canonical and regression calibration",
                                "Каноническая и регрессионная калибровка"),
    "canonical": ("Canonical", "Канонический метод"),
    "regression": ("Regression", "Регрессия"),
    "error-budget": ("Error budget", "Бюджет погрешностей"),
    "figures": ("Figures", "Графики"),
    "acceptance": ("Acceptance", "Приёмка"),
    "traceability": ("Traceability", "Прослеживаемость"),
    "approval": ("Approval", "Согласование"),
    "engineer": ("Calibration engineer", "Инженер по калибровке"),
    "qa": ("Quality assurance", "Отдел технического контроля"),
    # table columns
    "channel": ("Channel", "Канал"),
    "parameter": ("Parameter", "Параметр"),
    "estimate": ("Estimate", "Оценка"),
    "uncertainty": ("Uncertainty (1σ)", "Погрешность (1σ)"),
    "tolerance": ("Tolerance", "Допуск"),
    "verdict": ("Verdict", "Заключение"),
    "position": ("Position", "Положение"),
    "file": ("File", "Файл"),
    "sha256": ("SHA-256", "SHA-256"),
    "degree": ("Degree", "Степень"),
    "residual-rms": ("Residual RMS", "СКО остатков"),
    "in-sample": ("in-sample", "на обучающих данных"),
    "held-out": ("held-out", "на контрольных данных"),
    "tool-version": ("Tool version", "Версия программы"),
    # figures
    "fig-noise": ("Noise versus averaging time", "Шум в зависимости от времени осреднения"),
    "fig-error-per-position": ("Error per position", "Погрешность по положениям"),
    "fig-contributions": ("Partial error contributions", "Частные составляющие погрешности"),
    "fig-residuals": ("Calibration residuals", "Остатки калибровки"),
    "fig-degree": ("Error versus model degree", "Погрешность в зависимости от степени модели"),
    "averaging-time": ("averaging time, s", "время осреднения, с"),
    "sigma-mean": ("σ of the mean", "СКО среднего"),
    "allan-deviation": ("Allan deviation", "девиация Аллана"),
    "static": ("static", "статическое"),
    "dynamic": ("dynamic", "динамическое"),
    "sample-index": ("sample", "отсчёт"),
    # documentation sections
    "measurement-model": ("Measurement model", "Модель измерений"),
    "stand-requirements": ("Stand requirements", "Требования к стенду"),
}


def _index(lang: str) -> int:
    """Column of `lang` in the table (0 English, 1 Russian)."""
    if lang not in LANGUAGES:
        raise StrapcalError("", "protocol language", f"unknown language {lang!r}; use one of en, ru")
    return 0 if lang == "en" else 1


def word(key: str, lang: str) -> str:
    """The word or phrase `key` in `lang` (plain text, not yet escaped)."""
    if key not in _WORDS:
        raise KeyError(f"no i18n entry {key!r}")
    return _WORDS[key][_index(lang)]


def words(lang: str) -> dict[str, str]:
    """All words in `lang`, for a template (`{{ w["conditions"] }}`)."""
    i = _index(lang)
    return {key: pair[i] for key, pair in _WORDS.items()}


def lib_words(lang: str) -> str:
    """Named Typst arguments with the layout library's words, e.g. for `protocol.with(...)`.

    Returns `page-word: [...], of-word: [...], serial-word: [...], lang: "ru"`;
    the other functions take pass-word/fail-word and role-word/... from `words`.
    """
    w = words(lang)
    return (f'page-word: [{markup(w["page"])}], of-word: [{markup(w["of"])}], '
            f'serial-word: [{markup(w["serial-word"])}], lang: "{lang}"')
