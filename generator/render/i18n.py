"""Words of protocols and documentation sections, in Russian and English.

One table, one lookup. Templates get words through `words(lang)` (a dict of
plain strings, escaped by the Jinja finalizer like any other data), and the
layout library gets its own words through `lib_words(lang)` as Typst arguments.
"""

from __future__ import annotations

from typing import Literal

from strapcal.errors import StrapcalError
from strapcal.render.i18n_budget import BUDGET_WORDS
from strapcal.render.i18n_certificate import CERTIFICATE_WORDS
from strapcal.render.i18n_dcc import DCC_WORDS
from strapcal.render.i18n_presentation import PRESENTATION_WORDS
from strapcal.render.i18n_stand import STAND_ESTIMATE_WORDS
from strapcal.render.marks import MARK_WORDS
from strapcal.render.typst.escape import markup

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
    "canonical-vs-regression": (
        "Canonical and regression calibration",
        "Каноническая и регрессионная калибровка",
    ),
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
    "uncertainty": ("Standard uncertainty u", "Стандартная неопределённость u"),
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
    "fig-error-per-position": (
        "Predicted error per position (error budget, 1σ)",
        "Прогнозируемая погрешность по положениям (бюджет погрешностей, 1σ)",
    ),
    "fig-contributions": ("Partial error contributions", "Частные составляющие погрешности"),
    "fig-residuals": ("Calibration residuals", "Остатки калибровки"),
    "fig-degree": ("Error versus model degree", "Погрешность в зависимости от степени модели"),
    "averaging-time": ("averaging time, s", "время осреднения, с"),
    "sigma-mean": ("σ of the mean", "СКО среднего"),
    "allan-deviation": ("Allan deviation", "девиация Аллана"),
    "static": ("static", "статическое"),
    "dynamic": ("dynamic", "динамическое"),
    "rotation": ("rotation by angle", "поворот на угол"),
    "turn": ("turn by hand", "поворот вручную"),
    "sample-index": ("sample", "отсчёт"),
    # protocol (strapcal.render.protocol.document): sections, fields, columns, notes
    "accelerometer": ("accelerometer", "акселерометр"),
    "gyro": ("gyro", "гироскоп"),
    "accuracy": ("Accuracy (1σ)", "Погрешность (1σ)"),
    "admissible": ("Admissible (1σ)", "Допустимая (1σ)"),
    "bound-19": ("Bound, eq. (19)", "Оценка по (19)"),
    "canonical-checks": (
        "Consistency checks of the canonical method",
        "Контроль согласованности канонического метода",
    ),
    "check": ("Check", "Проверка"),
    "code-files": ("Generated code", "Сгенерированный код"),
    "coefficient": ("Coefficient", "Коэффициент"),
    "coefficients-note": (
        "Each row of K maps the features of R to the reading (reading units per SI "
        "unit of the feature); u from the combined covariance (GUM 5.1.2).",
        "Строка матрицы K связывает признаки вектора R с показанием (единицы "
        "показания на единицу СИ признака); u — из суммарной ковариации (GUM 5.1.2).",
    ),
    "condition-number": ("Condition number", "Число обусловленности"),
    "convention-gravity": ("gravity vector (down)", "вектор тяготения (вниз)"),
    "convention-specific-force": ("specific force (up)", "кажущееся ускорение (вверх)"),
    "count": ("Count", "Количество"),
    "created-from": ("Results dated by", "Источник даты результатов"),
    "current": ("Current (1σ)", "Текущая (1σ)"),
    "date-not-recorded": ("date not recorded", "дата не записана"),
    "device-id": ("Device identifier", "Идентификатор прибора"),
    "dof": ("degrees of freedom", "степеней свободы"),
    "dwell-s": ("Dwell, s", "Длительность, с"),
    "dynamic-kinematics": ("Dynamic positions", "Динамические положения"),
    "feature": ("Feature", "Признак"),
    "format-version": ("Results format", "Формат результатов"),
    "frames": ("Frames", "Кадры"),
    "gravity-convention": ("Accelerometric input", "Входное ускорение"),
    "item": ("Item", "Показатель"),
    "kind": ("Kind", "Вид"),
    "kinematics-instantaneous": ("instantaneous M(t)", "мгновенная матрица M(t)"),
    "kinematics-full-turn-average": ("full-turn average", "осреднение за полный оборот"),
    "lever-arm": ("Lever arm", "Плечо (смещение точки измерения)"),
    "limiting-parameter": ("Limiting parameter", "Ограничивающий параметр"),
    "model-hash": ("Model hash", "Хеш модели"),
    "monte-carlo": ("Monte Carlo", "Метод Монте-Карло"),
    "no-budget": (
        "The results file has no error budget: section left out.",
        "В файле результатов нет бюджета погрешностей: раздел опущен.",
    ),
    "no-canonical": (
        "The results file has no canonical calibration: section left out.",
        "В файле результатов нет канонической калибровки: раздел опущен.",
    ),
    "no-exclusions": ("No sample was excluded.", "Ни один отсчёт не отбракован."),
    "no-monte-carlo": ("Monte Carlo not run.", "Моделирование методом Монте-Карло не проводилось."),
    "noise": ("noise", "шум"),
    "noise-sigma": ("Noise σ per sample", "СКО шума на отсчёт"),
    "nominal": ("Nominal", "Номинал"),
    "operator": ("Operator", "Оператор"),
    "organisation": ("Organisation", "Организация"),
    "plan-summary": ("Test plan", "Программа испытаний"),
    "position-index": ("position (plan order)", "положение (по программе)"),
    "positions-used": ("positions used:", "использовано положений:"),
    "positions-with-exclusions": ("Positions with exclusions", "Положения с отбраковкой"),
    "q-bad_checksums": ("Bad checksums", "Ошибки контрольной суммы"),
    "q-resyncs": ("Resynchronisations", "Повторные синхронизации"),
    "q-counter_gaps": ("Counter gaps", "Разрывы счётчика"),
    "q-missing_frames": ("Missing frames", "Пропущенные кадры"),
    "q-nonfinite": ("Non-finite values", "Нечисловые значения"),
    "q-malformed": ("Malformed records", "Искажённые записи"),
    "q-truncated_bytes": ("Truncated bytes", "Усечённые байты"),
    "q-short-bad_checksums": ("CRC", "КС"),
    "q-short-resyncs": ("Resync", "Синхр."),
    "q-short-counter_gaps": ("Gaps", "Разрывы"),
    "q-short-missing_frames": ("Missing", "Пропуск"),
    "q-short-nonfinite": ("Non-finite", "Нечисл."),
    "q-short-malformed": ("Malformed", "Искаж."),
    "q-short-truncated_bytes": ("Truncated, B", "Усеч., Б"),
    "q-short-kept": ("Kept", "Принято"),
    "rank": ("rank", "ранг"),
    "rates-deg-s": ("Rates, °/s", "Скорости, °/с"),
    "raw-files": ("Raw data files", "Файлы исходных данных"),
    "residual-sigma": ("Residual σ per sample", "СКО остатков на отсчёт"),
    "results-sha": ("Results file SHA-256", "SHA-256 файла результатов"),
    "runs": ("runs", "прогонов"),
    "samples-kept": ("Samples kept", "Принятые отсчёты"),
    "seed": ("seed", "зерно"),
    "selection-fixed": ("fixed", "задана"),
    "held-fixed": ("fixed", "фиксирован"),
    "selection-terms": ("named terms", "заданные члены"),
    "selection-cross-validation": ("by cross-validation", "по перекрёстной проверке"),
    "sequence": ("Axis sequence", "Последовательность поворотов"),
    "service-file": ("Service file", "Служебный файл"),
    "service-sha": ("Service file SHA-256", "SHA-256 служебного файла"),
    "sigma": ("σ", "σ"),
    "sigma-canonical": ("σ canonical", "σ канон."),
    "sigma-mc": ("σ Monte Carlo", "σ Монте-Карло"),
    "sigma-noise": ("σ noise", "σ шум"),
    "sigma-stand": ("σ stand", "σ стенд"),
    "sigma-total": ("σ total", "σ полная"),
    "stand-accuracy": ("Stand accuracy", "Точность стенда"),
    "table-1": (
        "Canonical errors normalised to the largest (the paper's Table 1)",
        "Погрешности канонического метода, нормированные к наибольшей (табл. 1 статьи)",
    ),
    "test-date": ("Date of test", "Дата испытаний"),
    "time-s": ("Time, s", "Время, с"),
    "total": ("Total", "Всего"),
    "unit": ("Unit", "Ед."),
    "unit-lsb": ("LSB", "ЕМР"),
    "unit-tick-ratio": ("tick ratio", "отношение отсчётов"),
    # printed units (strapcal.render.protocol.format.DISPLAY_UNITS), by their English form
    "unit:°/h": ("°/h", "°/ч"),
    "unit:(°/h) per reading unit": ("(°/h) per reading unit", "(°/ч) на ед. показания"),
    "unit:(°/h)/(m/s²)": ("(°/h)/(m/s²)", "(°/ч)/(м/с²)"),
    "unit:(m/s²)/(°/h)": ("(m/s²)/(°/h)", "(м/с²)/(°/ч)"),
    "unit:m/s²": ("m/s²", "м/с²"),
    "unit:(m/s²) per reading unit": ("(m/s²) per reading unit", "(м/с²) на ед. показания"),
    "unit:°/s": ("°/s", "°/с"),
    "unit:s": ("s", "с"),
    "unit:m": ("m", "м"),
    "unit:reading units": ("reading units", "ед. показания"),
    "unit:(°/h)/√Hz": ("(°/h)/√Hz", "(°/ч)/√Гц"),
    "unit:(m/s²)/√Hz": ("(m/s²)/√Hz", "(м/с²)/√Гц"),
    "unit:K": ("K", "К"),
    "unit:K/√Hz": ("K/√Hz", "К/√Гц"),
    # documentation sections
    "measurement-model": ("Measurement model", "Модель измерений"),
    "stand-requirements": ("Stand requirements", "Требования к стенду"),
    "docs-title": ("Calibration documentation", "Документация по калибровке"),
    "docs-model-intro": (
        "Printed from the symbolic derivation (SymPy); symbols as in the paper.",
        "Формулы выведены символьно (SymPy); обозначения — как в статье.",
    ),
    "eq-kinematics": (
        "Table orientation, L → body (eq. 2)",
        "Ориентация стола, L → связанные оси (2)",
    ),
    "eq-gravity": ("Accelerometric input at rest, frame L", "Входное ускорение в покое, система L"),
    "eq-earth-rate": ("Earth rate, frame L", "Угловая скорость Земли, система L"),
    "eq-acceleration": (
        "Accelerometric input of a position (eq. 4)",
        "Входное ускорение в положении (4)",
    ),
    "eq-rate": ("Body rate of a position (eq. 4)", "Угловая скорость в положении (4)"),
    "eq-axis": ("Sensitive axis (eq. 7)", "Ось чувствительности (7)"),
    "eq-frame": ("Channel frame C (eq. 8)", "Базис канала C (8)"),
    "eq-reading": ("Reading", "Показание"),
    "eq-k-row": ("Row of K over R = [1, a, ω] (eq. 9)", "Строка K по R = [1, a, ω] (9)"),
    "eq-unified": (
        "Unified row over the fitted features, channel",
        "Обобщённая строка по признакам, канал",
    ),
    "unified-note": (
        "the coefficients of the channel's table below (the unified row of the model section).",
        "коэффициенты из таблицы канала ниже (обобщённая строка раздела модели).",
    ),
    "nominal-parameters": ("Nominal parameters and tolerances", "Номинальные параметры и допуски"),
    "relative": ("relative", "относит."),
    "noise-density": ("Noise density", "Спектральная плотность шума"),
    "bias-instability": ("Bias instability", "Нестабильность смещения"),
    "no-stand-requirements": (
        "The results have no stand requirements.",
        "В результатах нет требований к стенду.",
    ),
}

for _more in (CERTIFICATE_WORDS, DCC_WORDS, MARK_WORDS, PRESENTATION_WORDS, STAND_ESTIMATE_WORDS):
    _WORDS.update(_more)
_WORDS.update(BUDGET_WORDS)


def _index(lang: str) -> int:
    """Column of `lang` in the table (0 English, 1 Russian)."""
    if lang not in LANGUAGES:
        raise StrapcalError("", "protocol language", f"unknown language {lang!r}; use en or ru")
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
    return (
        f"page-word: [{markup(w['page'])}], of-word: [{markup(w['of'])}], "
        f'serial-word: [{markup(w["serial-word"])}], lang: "{lang}"'
    )
