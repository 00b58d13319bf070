"""Words of the overall verdict, the symbol legend and the reference, English and Russian.

Kept apart from `i18n` (which merges them) so each table stays one screen long.
"""

from __future__ import annotations

from strapcal.render.symbols import REFERENCE

# key: (English, Russian)
PRESENTATION_WORDS: dict[str, tuple[str, str]] = {
    "canonical-at-t-ref": (
        "Temperature terms are removed from the position means only beyond the reference "
        "temperature stated with the channel parameters: the canonical values of a channel "
        "with temperature terms are, like the regression's, the sensor's at that temperature.",
        "Температурные члены вычтены из средних положений только сверх опорной температуры, "
        "указанной для параметров каналов: значения канонического метода для канала с "
        "температурными членами, как и регрессии, приведены при этой температуре.",
    ),
    "canonical-corrected": (
        "Canonical values are corrected for the channel model's higher-degree terms: the "
        "regression's estimate of them is removed from each position mean before the strict "
        "formulas (GUM 3.2.4), and σ includes the correction's uncertainty. The uncorrected "
        "values of the formulas are kept in the results file (formula-value).",
        "Значения канонического метода исправлены на члены модели канала высших степеней: "
        "их оценка регрессией вычтена из среднего каждого положения до применения формул "
        "(GUM 3.2.4), σ включает неопределённость поправки. Неисправленные значения формул "
        "сохранены в файле результатов (formula-value).",
    ),
    "failed-parameters": ("Out of tolerance", "Вне допуска"),
    "conditional-parameters": (
        "Conditional (the interval ± U straddles the tolerance)",
        "Условно (интервал ± U пересекает границу допуска)",
    ),
    "all-parameters-pass": (
        "Every toleranced parameter passes under the decision rule.",
        "Все параметры с допуском соответствуют по правилу принятия решения.",
    ),
    "inadequate-channels": (
        "Model not adequate (χ² p < 0.001; the σ and U of these channels hold for their "
        "model, not for the device)",
        "Модель не адекватна (χ², p < 0,001; σ и U этих каналов относятся к их модели, "
        "а не к прибору)",
    ),
    "model-adequacy": ("Model adequacy", "Адекватность модели"),
    "model-adequate": ("adequate (p ≥ 0.001)", "адекватна (p ≥ 0,001)"),
    "model-inadequate": (
        "NOT adequate (p < 0.001): the σ hold for the model, not for the device",
        "НЕ адекватна (p < 0,001): σ относятся к модели, а не к прибору",
    ),
    "no-verdict": ("NO VERDICT", "БЕЗ ЗАКЛЮЧЕНИЯ"),
    "no-toleranced-parameters": (
        "No parameter has a tolerance in the service file: conformity is not decided.",
        "Ни для одного параметра в служебном файле не задан допуск: соответствие не оценивается.",
    ),
    "overall-rule": (
        "Overall verdict: each toleranced parameter is decided under the decision rule of "
        "section 1; the certificate FAILS when any parameter fails, is conditional when any "
        "decision is conditional and none fails (FAIL (conditional) before PASS "
        "(conditional)), and PASSES only when every parameter passes.",
        "Общее заключение: решение по каждому параметру с допуском принимается по правилу "
        "раздела 1; НЕ СООТВЕТСТВУЕТ, если не соответствует хотя бы один параметр; условное, "
        "если хотя бы одно решение условное и несоответствий нет (НЕ СООТВЕТСТВУЕТ (условно) "
        "прежде СООТВЕТСТВУЕТ (условно)); СООТВЕТСТВУЕТ, только если соответствуют все "
        "параметры.",
    ),
    "legend": ("Symbols and units", "Обозначения и единицы"),
    "symbol": ("Symbol", "Обозначение"),
    "meaning": ("Meaning", "Смысл"),
    "reference-paper": ("Reference", "Литература"),
    # the paper's own citation lines (a fixed text of the document, like every word here)
    "reference-citation": REFERENCE,
    "reference-note": (
        "Symbols, equation numbers and the canonical method follow the reference:",
        "Обозначения, номера формул и канонический метод — по работе:",
    ),
    "sym:g": ("gravity at the stand", "ускорение свободного падения на стенде"),
    "sym:earth_rate": ("Earth rate", "угловая скорость вращения Земли"),
    "sym:rate": (
        "table rate set by the stand (its accuracy is relative, ppm)",
        "угловая скорость, задаваемая стендом (её погрешность относительная, млн⁻¹)",
    ),
    "sym:latitude": ("latitude of the stand", "широта места калибровки"),
    "sym:psi_i": ("table angle about the inner axis", "угол поворота стенда вокруг внутренней оси"),
    "sym:psi_m": (
        "table angle about the middle axis",
        "угол поворота стенда вокруг промежуточной оси",
    ),
    "sym:psi_o": ("table angle about the outer axis", "угол поворота стенда вокруг внешней оси"),
    "sym:chi": (
        "rotation-angle factor of a turn (nominally 1)",
        "коэффициент угла поворота (номинально 1)",
    ),
    "sym:mu": ("bias (zero signal) of the channel", "нулевой сигнал канала"),
    "sym:beta": ("scale factor of the channel", "масштабный коэффициент канала"),
    "sym:alpha_x": (
        "sensitive-axis angle about body X (eq. 7)",
        "угол оси чувствительности вокруг оси X (7)",
    ),
    "sym:alpha_z": (
        "sensitive-axis angle about body Z (eq. 7)",
        "угол оси чувствительности вокруг оси Z (7)",
    ),
    "sym:delta_1": (
        "misalignment of the sensitive axis towards ∂e/∂αZ",
        "отклонение оси чувствительности в сторону ∂e/∂αZ",
    ),
    "sym:delta_2": (
        "misalignment of the sensitive axis towards ∂e/∂αX",
        "отклонение оси чувствительности в сторону ∂e/∂αX",
    ),
    "sym:tau": (
        "gyro bias per acceleration along the sensitive axis",
        "нулевой сигнал гироскопа, пропорциональный перегрузке по оси чувствительности",
    ),
    "sym:rho": (
        "gyro bias per acceleration along the 1st perpendicular axis",
        "нулевой сигнал гироскопа, пропорциональный перегрузке по 1-й перпендикулярной оси",
    ),
    "sym:epsilon": (
        "gyro bias per acceleration along the 2nd perpendicular axis",
        "нулевой сигнал гироскопа, пропорциональный перегрузке по 2-й перпендикулярной оси",
    ),
    "sym:rate_cross_1": (
        "accelerometer sensitivity to the body rate, axis 1 of eq. (8)",
        "чувствительность акселерометра к угловой скорости, ось 1 базиса (8)",
    ),
    "sym:rate_cross_2": (
        "accelerometer sensitivity to the body rate, axis 2 of eq. (8)",
        "чувствительность акселерометра к угловой скорости, ось 2 базиса (8)",
    ),
    "sym:rate_cross_3": (
        "accelerometer sensitivity to the body rate, axis 3 of eq. (8)",
        "чувствительность акселерометра к угловой скорости, ось 3 базиса (8)",
    ),
    "sym:K": (
        "transformation matrix: reading = K·R (eq. 5)",
        "матрица преобразования: показание = K·R (5)",
    ),
    "sym:R": ("input vector of a sample [1, a, ω]", "вектор входных величин отсчёта [1, a, ω]"),
    "sym:a": ("accelerometric input in body axes", "входное ускорение в осях прибора"),
    "sym:omega": ("body angular rate", "угловая скорость в осях прибора"),
    "sym:n": (
        "reading of a channel (LSB or tick ratio)",
        "показание канала (ЕМР или отношение отсчётов)",
    ),
    "sym:k_j": (
        "coefficient j of a channel's row of K (its table in the parameters section)",
        "j-й коэффициент строки K канала (таблица канала в разделе параметров)",
    ),
    "sym:D_pm": (
        "gyro reading averaged over a ±Ωc run (canonical method)",
        "показание гироскопа, осреднённое за вращение с ±Ωc (канонический метод)",
    ),
    "sym:U": (
        "expanded uncertainty U = k·u (k = 2, or the Student factor t(ν) at the "
        "effective degrees of freedom ν where the table gives k)",
        "расширенная неопределённость U = k·u (k = 2 или коэффициент Стьюдента t(ν) при "
        "эффективном числе степеней свободы ν, если k указан в таблице)",
    ),
    "plan-time-dwell": (
        "Time: the dwell of every position (the plan has no settle time).",
        "Время: длительность записи всех положений (время успокоения не задано).",
    ),
    "plan-time-settle": (
        "Time: dwell plus the settle time before each position, as in the stand program "
        "(strapcal plan); settle time",
        "Время: длительность записи и время успокоения перед каждым положением, как в "
        "программе стенда (strapcal plan); время успокоения",
    ),
    "plan-time-settles": (
        "Time: dwell plus the settle time before each position, as in the stand program "
        "(strapcal plan).",
        "Время: длительность записи и время успокоения перед каждым положением, как в "
        "программе стенда (strapcal plan).",
    ),
    "received-date": ("Date of receipt of the item", "Дата получения объекта калибровки"),
    "logged-temperature": (
        "temperature logged in the data (unit's sensor), min / mean / max",
        "температура по данным (датчик прибора), мин. / сред. / макс.",
    ),
    "samples-word": ("samples", "отсчётов"),
    "parameters-at": (
        "Physical parameters of the channels with temperature terms are stated at",
        "Физические параметры каналов с температурными членами приведены при",
    ),
    "logged-mean": (
        "the mean temperature logged over the run",
        "средняя температура по данным за время испытаний",
    ),
    "plan-mean": (
        "the mean of the positions' temperatures",
        "среднее значение температур положений",
    ),
    "dated-by-data": (
        "results file undated; date of test from the data",
        "файл результатов без даты; дата калибровки — по данным",
    ),
    "dated-by-certificate": (
        "results file undated; dates of test from the service file's <test> element",
        "файл результатов без даты; даты калибровки — из элемента <test> служебного файла",
    ),
    "decimal-sign": (".", ","),
    "residual-mean-rms": (
        "mean residual of a position, bar ± its RMS",
        "средний остаток положения, отрезок ± СКО",
    ),
    "flagged-position": (
        "flagged position (outlier against the error model)",
        "отмеченное положение (выброс относительно модели погрешностей)",
    ),
    "polar-floor": (
        "centre: 10⁻⁶ of the largest or less",
        "центр: 10⁻⁶ от наибольшей и менее",
    ),
}
