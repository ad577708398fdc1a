"""The engineering report's words in English (the source: each message is its own English text)
and in Russian (:data:`RU`, a reviewed catalogue keyed by the English message, with the terms of
docs/glossary.md and the GOST 8.417 unit symbols). Qt-free, so ``raums report --lang ru`` and the
GUI's Write Report… share it; files (the CSV tables) stay English.

Use: ``t = Words("ru")``; ``t("Joint %1 — %2", 2, "elbow")`` fills the placeholders %1, %2, …
(``t("uniform", context="vary")``: a word of two meanings, keyed ``(context, message)`` in :data:`RU`);
``t.count(3, "%n joint(s)")`` takes the plural form (Russian has three); ``t.unit("N·m")`` the unit
symbol in the language. A message without a Russian entry stays English (the tests walk the
Russian report for English left in its headings and headers).
"""
from __future__ import annotations

import re

LANGUAGES = ("en", "ru")

#: unit symbols in Russian (GOST 8.417)
RU_UNITS = {"N·m": "Н·м", "N": "Н", "rad/s": "рад/с", "rad": "рад", "m/s": "м/с", "m": "м", "s": "с", "W": "Вт",
            "J": "Дж", "kg": "кг", "kg·m²": "кг·м²", "kg·m": "кг·м", "ms": "мс", "rpm": "об/мин", "m/s²": "м/с²",
            "rad/s²": "рад/с²"}

#: plural forms: English (one, other), Russian (one, few, many)
PLURALS = {
    "%n joint(s)": (("%n joint", "%n joints"), ("%n сочленение", "%n сочленения", "%n сочленений")),
    "%n sample(s)": (("%n sample", "%n samples"), ("%n отсчёт", "%n отсчёта", "%n отсчётов")),
    "%n variant(s)": (("%n variant", "%n variants"), ("%n вариант", "%n варианта", "%n вариантов")),
    "%n round(s)": (("%n round", "%n rounds"), ("%n итерация", "%n итерации", "%n итераций")),
}

_PLACEHOLDER = re.compile(r"%(\d+)")


def _russian_form(n: int) -> int:
    if n % 10 == 1 and n % 100 != 11:
        return 0
    if 2 <= n % 10 <= 4 and not 12 <= n % 100 <= 14:
        return 1
    return 2


class Words:
    """The report's messages in one language (see the module docstring)."""

    def __init__(self, language: str = "en"):
        if language not in LANGUAGES:
            raise ValueError(f"unknown language {language!r} (known: {', '.join(LANGUAGES)})")
        self.language = language
        self._table = RU if language == "ru" else {}

    def __call__(self, message: str, *args, context: str = "") -> str:
        """``message`` in the language (``context`` tells apart a message of two meanings), its
        %1, %2, … replaced by ``args``."""
        text = self._table.get((context, message), self._table.get(message, message)) if context else \
            self._table.get(message, message)
        if not args:
            return text
        return _PLACEHOLDER.sub(lambda m: str(args[int(m.group(1)) - 1]) if 0 < int(m.group(1)) <= len(args)
                                else m.group(0), text)

    def count(self, n: int, message: str) -> str:
        """``message`` ("%n joint(s)") for ``n`` in its plural form."""
        en, ru = PLURALS[message]
        form = ru[_russian_form(abs(int(n)))] if self.language == "ru" else en[0 if abs(int(n)) == 1 else 1]
        return form.replace("%n", str(n))

    def unit(self, unit: str) -> str:
        """A unit symbol ("N·m", "kg·m² / kg") in the language."""
        if self.language != "ru" or not unit:
            return unit
        return " / ".join(RU_UNITS.get(part, part) for part in unit.split(" / "))

    def run_label(self, label: str) -> str:
        """An integrator run's label ("rk4, dt = 0.001 s") with the unit in the language."""
        return label[:-2] + " " + self.unit("s") if label.endswith(" s") else label

    def time_axis(self) -> str:
        return f"t [{self.unit('s')}]"


RU = {
    # the page
    "Engineering analysis — %1": "Инженерный анализ — %1",
    "%1 · %2 · method %3 · sized on %4": "%1 · %2 · метод %3 · приводы подобраны по результатам: %4",
    "inverse dynamics (RAUMS: direct problem)": "обратная задача динамики («прямая» в RAUMS)",
    "forward dynamics (RAUMS: inverse problem)": "прямая задача динамики («обратная» в RAUMS)",
    "Warnings": "Предупреждения",
    "Drive sizing": "Подбор приводов",
    "Torque–speed": "Момент–скорость",
    "Torque terms": "Составляющие моментов",
    "Joint reactions": "Реакции в сочленениях",
    "Energy": "Энергия",
    "Verification": "Проверка",
    "Conventions": "Соглашения",
    "Study": "Исследование",
    "RAUMS (raums_gui %1) · generated %2 · files: %3": "RAUMS (raums_gui %1) · составлен %2 · файлы: %3",
    # the summary cards
    "Drive check": "Проверка приводов",
    "no limits": "пределы не заданы",
    "no torque or speed limits are given": "предельные моменты и скорости не заданы",
    "all pass": "все в норме",
    "%1 of %2 fail": "%1 из %2 не проходят",
    "%1 of %2 joints have limits": "пределы заданы для %1 из %2 сочленений",
    "Least torque margin": "Наименьший запас по моменту",
    "joint %1 (%2): %3 of %4 %5": "сочленение %1 (%2): %3 из %4 %5",
    "Largest peak torque": "Наибольший пиковый момент",
    "joint %1 (%2)": "сочленение %1 (%2)",
    "Peak total power": "Пиковая суммарная мощность",
    "energy ∫|p|dt %1 J over %2 s": "энергия ∫|p|dt %1 Дж за %2 с",
    "Lagrange–Euler vs Newton–Euler": "Лагранж–Эйлер и Ньютон–Эйлер",
    "max |Δτ| (relative %1)": "max |Δτ| (относительная %1)",
    "max |q_sim − q_motion|, joint %1, dt = %2 s": "max |q_мод − q_зад|, сочленение %1, dt = %2 с",
    "; %1 without Coulomb friction": "; %1 без кулонова трения",
    "Round trip (RK4)": "Восстановление движения (RK4)",
    "Energy balance": "Энергетический баланс",
    "%1, dt = %2 s: relative residual %3": "%1, dt = %2 с: относительная невязка %3",
    "balanced": "баланс соблюдён",
    "gains energy": "энергия растёт",
    "loses energy": "энергия теряется",
    "complete": "завершён",
    "failed": "сбой",
    "cancelled": "прерван",
    # drive sizing
    "drive": "привод",
    "no limit": "нет предела",
    "pass": "норма",
    "fail": "превышен",
    "Joint": "Сочленение",
    "Link": "Звено",
    "Peak |τ|": "Пиковый |τ|",
    "RMS τ": "СКЗ τ",
    "Limit": "Предел",
    "Margin": "Запас",
    "Torque": "Момент",
    "Peak |q̇|": "Пиковая |q̇|",
    "Speed": "Скорость",
    "Units": "Единицы",
    "Gear G": "Редуктор G",
    "Peak |τ<sub>m</sub>|": "Пиковый |τ<sub>m</sub>|",
    "RMS τ<sub>m</sub>": "СКЗ τ<sub>m</sub>",
    "Limit τ<sub>m</sub>": "Предел τ<sub>m</sub>",
    "Peak |ω<sub>m</sub>|": "Пиковая |ω<sub>m</sub>|",
    "(rpm)": "(об/мин)",
    "Limit ω<sub>m</sub>": "Предел ω<sub>m</sub>",
    "Peak power %1": "Пиковая мощность, %1",
    "Peak regen %1": "Пиковая рекуперация, %1",
    "Mean power %1": "Средняя мощность, %1",
    "Envelope use": "Загрузка по характеристике",
    "Envelope": "Характеристика",
    "inverse dynamics along the motion": "обратной задаче динамики вдоль заданного движения",
    "the forward simulation": "моделированию (прямой задаче динамики)",
    "Sized on %1 (%2, %3 s, method %4). Link side = at the joint. Limits: the drive's torque/velocity limits and "
    "the joint's URDF effort/velocity limits, the smaller where both are given. Margin = 1 − peak / limit.":
        "Приводы подобраны по %1 (%2, %3 с, метод %4). Со стороны звена — в сочленении. Пределы: предельные момент и "
        "скорость привода и пределы усилия и скорости сочленения из URDF; если заданы оба, берётся меньший. "
        "Запас = 1 − пиковое значение / предел.",
    "Motor side and power": "Со стороны двигателя; мощность",
    "Motor torque τ<sub>m</sub> = τ / G and speed ω<sub>m</sub> = G·q̇ through an ideal gear (rotor inertia already "
    "in τ; N·m and rad/s). Power p = τ·q̇: peak motoring, peak braking (regenerative), mean of the positive part over "
    "the run. Envelope use: largest %1 (%2); ≤ 1 fits.":
        "Момент двигателя τ<sub>m</sub> = τ / G и скорость ω<sub>m</sub> = G·q̇ через идеальный редуктор (инерция "
        "ротора уже входит в τ; Н·м и рад/с). Мощность p = τ·q̇: пиковая двигательная, пиковая тормозная "
        "(рекуперативная), среднее положительной части за время движения. Загрузка по характеристике: наибольшее "
        "значение %1 (%2); допустимо при ≤ 1.",
    "%1 envelope": "%1 характеристика",
    "rectangle": "прямоугольная",
    "linear": "линейная",
    # the character of motion (glossary.md)
    "Motion": "Характер движения",
    "Character of motion": "Характер движения звеньев",
    "rest": "покой",
    "accelerating": "разгон",
    "decelerating": "торможение",
    "uniform": "равномерное",
    "at-limit": "на упоре",
    "blocked": "заблокировано",
    "The share of the run's samples in which each link is at rest, accelerates (q̇·q̈ &gt; 0), decelerates, moves "
    "uniformly, stands at a joint limit or is blocked by a contact (the columns motion1…motion%1 of results.csv).":
        "Доля отсчётов расчёта, в которых звено находится в покое, разгоняется (q̇·q̈ &gt; 0), тормозится, "
        "движется равномерно, стоит на упоре или заблокировано контактом (столбцы motion1…motion%1 в results.csv).",
    # torque–speed
    "Joint %1 — %2": "Сочленение %1 — %2",
    "run": "расчёт",
    "Torque–speed operating points": "Рабочие точки «момент–скорость»",
    "Every sample of the run (link side) and the drive's limit envelope; all four quadrants (τ·q̇ &lt; 0: the drive "
    "brakes).": "Все отсчёты расчёта (со стороны звена) и предельная характеристика привода; все четыре квадранта "
                "(τ·q̇ &lt; 0: привод тормозит).",
    # torque terms
    "inertial D·q̈": "инерционная D·q̈",
    "velocity coupling h": "скоростная составляющая h",
    "gravity c": "гравитационная составляющая c",
    "friction": "трение",
    "external loads −JᵀF": "внешние нагрузки −JᵀF",
    "rotor inertia G²Jm·q̈": "инерция роторов G²Jm·q̈",
    "τ total": "τ полный",
    "inertial": "инерционная",
    "coupling": "скоростная",
    "gravity": "гравитационная",
    "loads": "нагрузки",
    "rotor": "роторы",
    "joint %1": "сочленение %1",
    "Share of each term (RMS over the run)": "Доля каждой составляющей (СКЗ за время движения)",
    "Unit": "Единица",
    "τ = D·q̈ + h + c + friction − JᵀF + G²J<sub>m</sub>q̈ (the paper's eq. (2) plus the drive and the loads); the terms "
    "sum to τ exactly. Peak |term| per joint:":
        "τ = D·q̈ + h + c + трение − JᵀF + G²J<sub>m</sub>q̈ (уравнение (2) статьи с учётом привода и нагрузок); сумма "
        "составляющих в точности равна τ. Пиковые |составляющие| по сочленениям:",
    # joint reactions
    "Peak |F| %1": "Пиковая |F|, %1",
    "Axial |F<sub>z</sub>| %1": "Осевая |F<sub>z</sub>|, %1",
    "Radial %1": "Радиальная, %1",
    "Peak |M| %1": "Пиковый |M|, %1",
    "Bending %1": "Изгибающий, %1",
    "Torsion %1": "Крутящий, %1",
    "Radial (bearing) force": "Радиальная сила (на опору)",
    "Bending moment on the bearing": "Изгибающий момент на опоре",
    "Base reaction force (joint 1, world axes)": "Сила реакции основания (сочленение 1, мировые оси)",
    "Base reaction moment (about the joint-1 origin)": "Момент реакции основания (относительно начала сочленения 1)",
    "The wrench link i−1 exerts on link i at the joint-i origin (rigid links, gravity and loads included; drive "
    "friction and rotor inertia stay inside the drive). In the joint frame z is the joint axis: for a revolute joint "
    "M<sub>z</sub> is the drive's share, F<sub>z</sub> the axial and F<sub>x,y</sub> the radial bearing load, "
    "M<sub>x,y</sub> the bending moment. Columns Fx1…Mz%1 (joint frames) and Fx1_world… in results.csv.":
        "Силы и моменты, с которыми звено i−1 действует на звено i в начале системы координат сочленения i (жёсткие "
        "звенья, с учётом силы тяжести и нагрузок; трение и инерция ротора остаются внутри привода). В системе "
        "координат сочленения z — ось сочленения: для вращательного сочленения M<sub>z</sub> — доля привода, "
        "F<sub>z</sub> — осевая, F<sub>x,y</sub> — радиальная нагрузка на опору, M<sub>x,y</sub> — изгибающий "
        "момент. Столбцы Fx1…Mz%1 (системы сочленений) и Fx1_world… — в results.csv.",
    # energy
    "Energy and integrator quality": "Энергия и точность методов интегрирования",
    "kinetic": "кинетическая",
    "potential": "потенциальная",
    "total": "полная",
    "Energy along the motion (inverse dynamics)": "Энергия вдоль движения (обратная задача динамики)",
    "∫(q̇·τ − friction + loads) dt": "∫(q̇·τ − трение + нагрузки) dt",
    "Forward simulation (%1, dt = %2 s)": "Моделирование (%1, dt = %2 с)",
    "residual": "невязка",
    "Energy residual E − E(0) − ∫(q̇·τ − P_friction + P_loads) dt":
        "Энергетическая невязка E − E(0) − ∫(q̇·τ − P_тр + P_нагр) dt",
    "Energy residual by integrator and step": "Энергетическая невязка по методам и шагам интегрирования",
    "The scene has no simulation: no forward run to check.": "В сцене не задано моделирование: проверять нечего.",
    "Residual = E(t) − E(0) − ∫₀ᵗ(q̇·τ − P<sub>friction</sub> + P<sub>loads</sub>)dt (trapezoid rule); zero for exact "
    "dynamics. Largest |residual| %1 J = %2 of the energy scale %3 J: <b>%4</b>.":
        "Невязка = E(t) − E(0) − ∫₀ᵗ(q̇·τ − P<sub>тр</sub> + P<sub>нагр</sub>)dt (по формуле трапеций); для точной "
        "динамики равна нулю. Наибольшая |невязка| %1 Дж = %2 от масштаба энергии %3 Дж: <b>%4</b>.",
    " (reference)": " (эталон)",
    "Integrator comparison": "Сравнение методов интегрирования",
    "Run": "Расчёт",
    "Status": "Состояние",
    "Samples": "Отсчёты",
    "max |Δq| vs reference": "max |Δq| от эталона",
    "at joint": "в сочленении",
    "Final residual %1": "Итоговая невязка, %1",
    "Max |residual| %1": "Наибольшая |невязка|, %1",
    "Relative": "Относительная",
    "Verdict": "Вывод",
    "Time %1": "Время, %1",
    "Δq: rad (m for prismatic joints), the reference interpolated onto each run's samples. \"euler\" is the seed "
    "paper's explicit scheme (8)–(9).":
        "Δq: рад (м для поступательных сочленений), эталон интерполирован на отсчёты каждого расчёта. «euler» — "
        "явная схема (8)–(9) исходной статьи.",
    # verification
    "Lagrange–Euler vs Newton–Euler, max |Δτ|": "Лагранж–Эйлер и Ньютон–Эйлер, max |Δτ|",
    "joint %1 at t = %2 s; relative %3": "сочленение %1 при t = %2 с; относительная %3",
    "Lagrange–Euler vs Newton–Euler, max |ΔD|": "Лагранж–Эйлер и Ньютон–Эйлер, max |ΔD|",
    "mass matrices": "матрицы инерции",
    "Round trip: motion → τ → RK4 simulation, max |Δq|": "Восстановление: движение → τ → моделирование RK4, max |Δq|",
    "joint %1 at t = %2 s, dt = %3 s (%4)": "сочленение %1 при t = %2 с, dt = %3 с (%4)",
    "Round trip without Coulomb friction, max |Δq|": "Восстановление без кулонова трения, max |Δq|",
    "joint %1: the rest of the error is friction switching at q̇ = 0 (open-loop replay)":
        "сочленение %1: остаток ошибки — переключение трения при q̇ = 0 (разомкнутое воспроизведение)",
    "Check": "Проверка",
    "Value": "Значение",
    "Where": "Где",
    "Lagrange–Euler matrices at the most loaded sample (row %1, t = %2 s)":
        "Матрицы метода Лагранжа–Эйлера в наиболее нагруженном отсчёте (строка %1, t = %2 с)",
    "(the sample with the largest Σᵢ |τᵢ| / max|τᵢ|)": "(отсчёт с наибольшим Σᵢ |τᵢ| / max|τᵢ|)",
    "τ here is the rigid-body τ of the paper's eq. (2); the drive terms and the loads come on top of it in the result "
    "table.": "Здесь τ — момент жёстких звеньев по уравнению (2) статьи; составляющие привода и нагрузок добавляются к "
              "нему в таблице результатов.",
    "All matrices (⁰Aᵢ, Uᵢⱼ, Jⱼ) as text": "Все матрицы (⁰Aᵢ, Uᵢⱼ, Jⱼ) в виде текста",
    "LaTeX (bmatrix) for copying": "LaTeX (bmatrix) для копирования",
    "Verification and inner workings": "Проверка и внутренние величины",
    "SI units: N·m and rad/s for revolute joints, N and m/s for prismatic joints; power W, energy J. τ is the "
    "generalized force the drive delivers at the joint (rigid body + rotor inertia G²J<sub>m</sub>q̈ + viscous and "
    "Coulomb friction − the loads' JᵀF). Motor side through an ideal gear: τ<sub>m</sub> = τ/G, ω<sub>m</sub> = G·q̇. "
    "RMS and energies by the trapezoid rule over the samples; mean power is the time average of the positive "
    "(motoring) part of τ·q̇. Joint reactions: the wrench of link i−1 on link i about the joint-i origin, in the joint "
    "frame (z = axis) and in world axes. The paper's \"direct problem\" is inverse dynamics, its \"inverse problem\" "
    "forward dynamics.":
        "Единицы СИ: Н·м и рад/с для вращательных сочленений, Н и м/с для поступательных; мощность — Вт, энергия — "
        "Дж. τ — обобщённая сила, которую привод развивает в сочленении (жёсткие звенья + инерция ротора "
        "G²J<sub>m</sub>q̈ + вязкое и кулоново трение − JᵀF нагрузок). Сторона двигателя — через идеальный редуктор: "
        "τ<sub>m</sub> = τ/G, ω<sub>m</sub> = G·q̇. СКЗ и энергии — по формуле трапеций по отсчётам; средняя "
        "мощность — среднее по времени положительной (двигательной) части τ·q̇. Реакции в сочленениях: силы и "
        "моменты звена i−1 на звено i относительно начала сочленения i, в системе координат сочленения (z — ось) и в "
        "мировых осях. «Прямая задача» статьи — это обратная задача динамики, её «обратная задача» — прямая задача "
        "динамики.",
    # the study section
    "%1 · %2 (%3 ok, %4 failed) · %5 mode · %6 · ran on %7 in %8 s":
        "%1 · %2 (успешно: %3, со сбоем: %4) · режим «%5» · %6 · выполнено (%7) за %8 с",
    "Varied": "Что варьировалось",
    "path": "параметр",
    "as": "как",
    "given": "задано",
    "Envelope (worst ok variant, its number after #)": "Огибающая (наихудший успешный вариант, его номер после #)",
    "least clearance %1 m in variant #%2": "наименьший зазор %1 м в варианте № %2",
    "Drives chosen from the catalog (fraction of each limit the worst variant uses)":
        "Приводы, выбранные из каталога (доля каждого предела, используемая наихудшим вариантом)",
    "motor": "двигатель",
    "gear": "редуктор",
    "mass %1": "масса, %1",
    "reason": "обоснование",
    "re-selected with the chosen drives' masses on their links: %1, %2":
        "повторный подбор с массами выбранных приводов на их звеньях: %1, %2",
    "settled": "сошёлся",
    "not settled": "не сошёлся",
    "peak |τ|": "пиковый |τ|",
    "rms τ": "СКЗ τ",
    "peak |q̇|": "пиковая |q̇|",
    "peak |q̈|": "пиковое |q̈|",
    "peak |τq̇|": "пиковая |τq̇|",
    ("vary", "values"): "значения",
    ("vary", "range"): "диапазон",
    ("vary", "uniform"): "равномерное распределение",
    ("vary", "normal"): "нормальное распределение",
    "grid": "сетка",
    "random": "случайные варианты",
    "local": "локально",
    "joint": "сочленение",
    "motor peak": "двигатель, пик",
    "motor rms": "двигатель, СКЗ",
    "motor speed": "двигатель, скорость",
    "gear peak": "редуктор, пик",
    "gear rms": "редуктор, СКЗ",
    "gear speed": "редуктор, скорость",
    "lagrange-euler": "Лагранжа–Эйлера",
    "newton-euler": "Ньютона–Эйлера",
    "inverse-dynamics": "обратная задача динамики",
    "forward-dynamics": "прямая задача динамики",
}

__all__ = ["Words", "LANGUAGES", "RU", "RU_UNITS", "PLURALS"]
