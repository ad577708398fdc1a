<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru" sourcelanguage="en">
<context>
    <name>Actions</name>
    <message>
        <source>RAUMS — modelling of robot manipulators and their working environment.

Build a manipulator from links (DH or URDF-style joints), place it among obstacles, apply loads, and solve its inverse and forward dynamics.</source>
        <translation>RAUMS — моделирование роботов-манипуляторов и их рабочей среды.

Соберите манипулятор из звеньев (сочленения по Денавиту–Хартенбергу или в стиле URDF), разместите его среди препятствий, приложите нагрузки и решите обратную и прямую задачи динамики.</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Сочетания клавиш</translation>
    </message>
    <message>
        <source>The scene is valid: no errors, no warnings.</source>
        <translation>Сцена корректна: ошибок и предупреждений нет.</translation>
    </message>
    <message>
        <source>Scene check</source>
        <translation>Проверка сцены</translation>
    </message>
    <message>
        <source>About RAUMS</source>
        <translation>О программе RAUMS</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Отменить: %1</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Повторить: %1</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>Созд&amp;ать</translation>
    </message>
    <message>
        <source>Start a new scene</source>
        <translation>Создать новую сцену</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Открыть…</translation>
    </message>
    <message>
        <source>Open a scene file</source>
        <translation>Открыть файл сцены</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Сохранить</translation>
    </message>
    <message>
        <source>Save the scene</source>
        <translation>Сохранить сцену</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Сохранить &amp;как…</translation>
    </message>
    <message>
        <source>Save the scene under a new name</source>
        <translation>Сохранить сцену под другим именем</translation>
    </message>
    <message>
        <source>&amp;Import URDF…</source>
        <translation>&amp;Импорт URDF…</translation>
    </message>
    <message>
        <source>Import a robot description (URDF): its chain becomes the manipulator</source>
        <translation>Импортировать описание робота (URDF): его кинематическая цепь становится манипулятором</translation>
    </message>
    <message>
        <source>Export &amp;URDF…</source>
        <translation>Экспорт в &amp;URDF…</translation>
    </message>
    <message>
        <source>Write the manipulator as URDF (for ROS, MuJoCo, Pinocchio)</source>
        <translation>Записать манипулятор в формате URDF (для ROS, MuJoCo, Pinocchio)</translation>
    </message>
    <message>
        <source>&amp;Export Results…</source>
        <translation>&amp;Экспорт результатов…</translation>
    </message>
    <message>
        <source>Export the results: table (CSV, XLSX) or plot (PNG, SVG)</source>
        <translation>Экспортировать результаты: таблицу (CSV, XLSX) или график (PNG, SVG)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>В&amp;ыход</translation>
    </message>
    <message>
        <source>Quit RAUMS</source>
        <translation>Завершить работу RAUMS</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Отменить</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Повторить</translation>
    </message>
    <message>
        <source>Angles in &amp;Degrees</source>
        <translation>Углы в &amp;градусах</translation>
    </message>
    <message>
        <source>Show angles in degrees (else radians)</source>
        <translation>Показывать углы в градусах (иначе — в радианах)</translation>
    </message>
    <message>
        <source>&amp;Reset Layout</source>
        <translation>&amp;Сбросить расположение панелей</translation>
    </message>
    <message>
        <source>Put the panels back where they started</source>
        <translation>Вернуть панели на исходные места</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Расчёт</translation>
    </message>
    <message>
        <source>Run the selected problem on the scene</source>
        <translation>Решить выбранную задачу динамики для сцены</translation>
    </message>
    <message>
        <source>&amp;Cancel Run</source>
        <translation>&amp;Прервать расчёт</translation>
    </message>
    <message>
        <source>Cancel the running problem</source>
        <translation>Прервать выполняемый расчёт</translation>
    </message>
    <message>
        <source>C&amp;heck Scene</source>
        <translation>Про&amp;верить сцену</translation>
    </message>
    <message>
        <source>Validate the scene and list its errors and warnings</source>
        <translation>Проверить сцену и перечислить её ошибки и предупреждения</translation>
    </message>
    <message>
        <source>&amp;Compare Integrators</source>
        <translation>&amp;Сравнить методы интегрирования</translation>
    </message>
    <message>
        <source>Rerun the simulation with other integrators and steps, and compare (in the background)</source>
        <translation>Повторить моделирование с другими методами и шагами интегрирования и сравнить результаты (в фоне)</translation>
    </message>
    <message>
        <source>Compute Round &amp;Trip</source>
        <translation>Восстановить &amp;движение по τ</translation>
    </message>
    <message>
        <source>Recover the motion from its own computed torques by a forward simulation, and show the error</source>
        <translation>Восстановить движение по рассчитанным для него обобщённым силам решением прямой задачи динамики и показать погрешность</translation>
    </message>
    <message>
        <source>Write &amp;Report…</source>
        <translation>Составить &amp;отчёт…</translation>
    </message>
    <message>
        <source>Write the engineering report of the scene (HTML with charts, and CSV tables) into a folder</source>
        <translation>Записать в папку инженерный отчёт по сцене (HTML с графиками и таблицы CSV)</translation>
    </message>
    <message>
        <source>User &amp;Guide</source>
        <translation>&amp;Руководство пользователя</translation>
    </message>
    <message>
        <source>Open the user guide in a window of its own</source>
        <translation>Открыть руководство пользователя в отдельном окне</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Сочетания клавиш</translation>
    </message>
    <message>
        <source>The keyboard shortcuts</source>
        <translation>Список сочетаний клавиш</translation>
    </message>
    <message>
        <source>&amp;About RAUMS</source>
        <translation>&amp;О программе RAUMS</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Открыть &amp;недавние</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Правка</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Вид</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Язык</translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation>&amp;Анализ</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Справка</translation>
    </message>
    <message>
        <source>&amp;Examples</source>
        <translation>&amp;Примеры</translation>
    </message>
    <message>
        <source>Main Toolbar</source>
        <translation>Основная панель инструментов</translation>
    </message>
    <message>
        <source>Add an environment object</source>
        <translation>Добавить объект рабочей среды</translation>
    </message>
    <message>
        <source>Add a load</source>
        <translation>Добавить нагрузку</translation>
    </message>
    <message>
        <source>&amp;Torque Terms</source>
        <translation>&amp;Составляющие моментов</translation>
    </message>
    <message>
        <source>Show the Torque Terms view</source>
        <translation>Показать вид «Составляющие моментов»</translation>
    </message>
    <message>
        <source>Joint &amp;Reactions</source>
        <translation>&amp;Реакции в сочленениях</translation>
    </message>
    <message>
        <source>Show the Joint Reactions view</source>
        <translation>Показать вид «Реакции в сочленениях»</translation>
    </message>
    <message>
        <source>&amp;Drive Sizing</source>
        <translation>&amp;Подбор приводов</translation>
    </message>
    <message>
        <source>Show the Drive Sizing view</source>
        <translation>Показать вид «Подбор приводов»</translation>
    </message>
    <message>
        <source>&amp;Energy and Integrators</source>
        <translation>&amp;Энергия и методы интегрирования</translation>
    </message>
    <message>
        <source>Show the Energy and Integrators view</source>
        <translation>Показать вид «Энергия и методы интегрирования»</translation>
    </message>
    <message>
        <source>&amp;Inner Workings</source>
        <translation>&amp;Внутренние величины</translation>
    </message>
    <message>
        <source>Show the Inner Workings view</source>
        <translation>Показать вид «Внутренние величины»</translation>
    </message>
    <message>
        <source>Run &amp;History</source>
        <translation>&amp;История расчётов</translation>
    </message>
    <message>
        <source>Show the Run History view</source>
        <translation>Показать вид «История расчётов»</translation>
    </message>
</context>
<context>
    <name>AnalysisController</name>
    <message>
        <source>inverse dynamics</source>
        <translation>обратная задача динамики</translation>
    </message>
    <message>
        <source>forward dynamics</source>
        <translation>прямая задача динамики</translation>
    </message>
    <message>
        <source>integrator comparison</source>
        <translation>сравнение методов интегрирования</translation>
    </message>
    <message>
        <source>torque terms and reactions</source>
        <translation>составляющие моментов и реакции</translation>
    </message>
    <message>
        <source>cross-check</source>
        <translation>перекрёстная проверка</translation>
    </message>
    <message>
        <source>round trip</source>
        <translation>восстановление движения</translation>
    </message>
    <message>
        <source>writing the files</source>
        <translation>запись файлов</translation>
    </message>
    <message>
        <source>The round trip needs a run of a scene with a motion: run inverse dynamics first</source>
        <translation>Для восстановления движения нужен расчёт сцены с заданным движением: сначала решите обратную задачу динамики</translation>
    </message>
    <message>
        <source>A report is being written already</source>
        <translation>Отчёт уже составляется</translation>
    </message>
    <message>
        <source>Cannot write the report</source>
        <translation>Не удаётся составить отчёт</translation>
    </message>
    <message>
        <source>%1: exists and is not a folder</source>
        <translation>%1: уже существует и не является папкой</translation>
    </message>
    <message>
        <source>The scene has errors:</source>
        <translation>В сцене есть ошибки:</translation>
    </message>
    <message>
        <source>The report needs a motion (inverse dynamics) or a simulation (forward dynamics).</source>
        <translation>Для отчёта нужно движение (обратная задача динамики) или моделирование (прямая задача динамики).</translation>
    </message>
    <message>
        <source>starting</source>
        <translation>запуск</translation>
    </message>
    <message>
        <source>Writing the report into %1: %2…</source>
        <translation>Запись отчёта в %1: %2…</translation>
    </message>
    <message>
        <source>Report written: %1</source>
        <translation>Отчёт составлен: %1</translation>
    </message>
    <message>
        <source>with %1</source>
        <translation>и %1</translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s) in it</source>
        <translation>
            <numerusform>в нём %n предупреждение</numerusform>
            <numerusform>в нём %n предупреждения</numerusform>
            <numerusform>в нём %n предупреждений</numerusform>
        </translation>
    </message>
    <message>
        <source>The report was cancelled.</source>
        <translation>Составление отчёта прервано.</translation>
    </message>
    <message>
        <source>the report failed</source>
        <translation>отчёт не составлен</translation>
    </message>
    <message>
        <source>The report failed: %1</source>
        <translation>Отчёт не составлен: %1</translation>
    </message>
</context>
<context>
    <name>AnalysisPlot</name>
    <message>
        <source>Export…</source>
        <translation>Экспорт…</translation>
    </message>
    <message>
        <source>Write this plot as a PNG image or an SVG drawing</source>
        <translation>Сохранить этот график как изображение PNG или рисунок SVG</translation>
    </message>
    <message>
        <source>t [%1]</source>
        <translation>t [%1]</translation>
    </message>
    <message>
        <source>Write the plots of this view as a PNG image or an SVG drawing</source>
        <translation>Сохранить графики этого вида как изображение PNG или рисунок SVG</translation>
    </message>
</context>
<context>
    <name>AnalysisViews</name>
    <message>
        <source>Cancel</source>
        <translation>Прервать</translation>
    </message>
    <message>
        <source>Joint %1 · %2</source>
        <translation>Сочленение %1 · %2</translation>
    </message>
    <message>
        <source>(1 sample in %1)</source>
        <translation>(каждый %1-й отсчёт)</translation>
    </message>
    <message>
        <source>Run a problem (F5) to see this analysis.</source>
        <translation>Выполните расчёт (F5), чтобы увидеть этот анализ.</translation>
    </message>
    <message>
        <source>— computing…</source>
        <translation>— вычисляется…</translation>
    </message>
    <message>
        <source>Computing the analysis of run #%1…</source>
        <translation>Вычисляется анализ расчёта № %1…</translation>
    </message>
    <message>
        <source>The analysis failed:
%1</source>
        <translation>Анализ не выполнен:
%1</translation>
    </message>
    <message>
        <source>Torque Terms</source>
        <translation>Составляющие моментов</translation>
    </message>
    <message>
        <source>Joint Reactions</source>
        <translation>Реакции в сочленениях</translation>
    </message>
    <message>
        <source>Drive Sizing</source>
        <translation>Подбор приводов</translation>
    </message>
    <message>
        <source>Energy and Integrators</source>
        <translation>Энергия и методы интегрирования</translation>
    </message>
    <message>
        <source>Inner Workings</source>
        <translation>Внутренние величины</translation>
    </message>
    <message>
        <source>Run History</source>
        <translation>История расчётов</translation>
    </message>
    <message>
        <source>Run inverse dynamics (F5) to size the drives: peak and RMS torque, speed, power and energy per joint, checked against the torque and speed limits.</source>
        <translation>Решите обратную задачу динамики (F5), чтобы подобрать приводы: пиковый и среднеквадратичный момент, скорость, мощность и энергия по каждому сочленению в сравнении с предельными моментом и скоростью.</translation>
    </message>
    <message>
        <source>Run forward dynamics (F5) to see the energy of the simulation: kinetic, potential, total, and how well the integrator keeps the balance.</source>
        <translation>Решите прямую задачу динамики (F5), чтобы увидеть энергию при моделировании: кинетическую, потенциальную, полную — и насколько точно метод интегрирования соблюдает энергетический баланс.</translation>
    </message>
    <message>
        <source>Run a problem (F5) to look inside the Lagrange–Euler formulation at any sample: the link transforms ⁰Aᵢ, their derivatives Uᵢⱼ, the pseudo-inertias Jᵢ, D, h and c.</source>
        <translation>Выполните расчёт (F5), чтобы заглянуть внутрь уравнений Лагранжа–Эйлера в любом отсчёте: матрицы преобразования звеньев ⁰Aᵢ, их производные Uᵢⱼ, матрицы псевдоинерции Jᵢ, D, h и c.</translation>
    </message>
    <message>
        <source>Run a problem (F5) to see the forces and moments the joints and the base carry.</source>
        <translation>Выполните расчёт (F5), чтобы увидеть силы и моменты, которые воспринимают сочленения и основание.</translation>
    </message>
    <message>
        <source>Run inverse dynamics (F5) to see what the drive torques are for: inertia, velocity coupling, gravity, friction, loads and the motor rotors.</source>
        <translation>Решите обратную задачу динамики (F5), чтобы увидеть, на что расходуются моменты приводов: инерцию, скоростные составляющие, силу тяжести, трение, нагрузки и роторы двигателей.</translation>
    </message>
</context>
<context>
    <name>Application</name>
    <message>
        <source>Internal error: %1 (details on the console)</source>
        <translation>Внутренняя ошибка: %1 (подробности — в консоли)</translation>
    </message>
</context>
<context>
    <name>Autosave</name>
    <message>
        <source>Unsaved changes to %1 were kept from %2.</source>
        <translation>Несохранённые изменения файла %1 сохранены в резервной копии от %2.</translation>
    </message>
    <message>
        <source>Unsaved changes to an untitled scene were kept from %1.</source>
        <translation>Несохранённые изменения безымянной сцены сохранены в резервной копии от %1.</translation>
    </message>
    <message>
        <source>%1 changed on disk since then: recovering replaces that version in the editor (the file itself stays as it is until you save).</source>
        <translation>С тех пор файл %1 изменился на диске: восстановление заменит эту версию в редакторе (сам файл не изменится, пока вы его не сохраните).</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Не удалось выполнить автосохранение: %1</translation>
    </message>
</context>
<context>
    <name>CartesianGoal</name>
    <message>
        <source>Cartesian…</source>
        <translation>Декартова цель…</translation>
    </message>
    <message>
        <source>Set the goal q from where the tool should be: x, y, z, roll, pitch, yaw (inverse kinematics)</source>
        <translation>Задать целевые q по требуемому положению инструмента: x, y, z, крен, тангаж, рыскание (обратная задача кинематики)</translation>
    </message>
</context>
<context>
    <name>CartesianGoalDialog</name>
    <message>
        <source>Goal from a Cartesian target</source>
        <translation>Цель по декартовым координатам</translation>
    </message>
    <message>
        <source>Cannot solve: %1</source>
        <translation>Не удалось решить: %1</translation>
    </message>
    <message>
        <source>Where the tool point should be at the end of the motion (world frame). The joint values are found from the motion&apos;s start.</source>
        <translation>Где должна оказаться точка инструмента в конце движения (в мировой системе координат). Значения обобщённых координат ищутся от начала движения.</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>рад</translation>
    </message>
    <message>
        <source>Position only (any orientation)</source>
        <translation>Только положение (ориентация любая)</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>крен</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>тангаж</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>рыскание</translation>
    </message>
    <message>
        <source>m</source>
        <translation>м</translation>
    </message>
    <message>
        <source>Angles in</source>
        <translation>Углы в</translation>
    </message>
    <message>
        <source>Solve</source>
        <translation>Решить</translation>
    </message>
    <message>
        <source>Set goal</source>
        <translation>Задать цель</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>The motion is of type %1: it has no single goal to set.</source>
        <translation>Движение типа %1 не имеет единственной цели, которую можно задать.</translation>
    </message>
    <message>
        <source>The scene has errors: correct them first (see the property editor).</source>
        <translation>В сцене есть ошибки: сначала исправьте их (см. редактор свойств).</translation>
    </message>
    <message>
        <source>Solving…</source>
        <translation>Решение…</translation>
    </message>
    <message>
        <source>The tool cannot reach this target from the motion&apos;s start within the joint limits: it stays %1 m and %2° away. Nothing was changed.</source>
        <translation>Из начала движения инструмент не достигает этой цели в пределах ограничений сочленений: остаётся %1 м и %2°. Ничего не изменено.</translation>
    </message>
    <message>
        <source>Reached (within %1 m). Goal q: %2</source>
        <translation>Цель достигнута (с точностью %1 м). Целевые q: %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>; </translation>
    </message>
    <message>
        <source>Set the motion&apos;s goal from a Cartesian target</source>
        <translation>Задать цель движения по декартовым координатам</translation>
    </message>
</context>
<context>
    <name>Columns</name>
    <message>
        <source>motion</source>
        <translation>движение</translation>
    </message>
    <message>
        <source>kinetic energy</source>
        <translation>кинетическая энергия</translation>
    </message>
    <message>
        <source>potential energy</source>
        <translation>потенциальная энергия</translation>
    </message>
    <message>
        <source>total energy</source>
        <translation>полная энергия</translation>
    </message>
    <message>
        <source>least distance</source>
        <translation>наименьшее расстояние</translation>
    </message>
    <message>
        <source>contact</source>
        <translation>контакт</translation>
    </message>
    <message>
        <source>contact pair</source>
        <translation>пара контакта</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>покой</translation>
    </message>
    <message>
        <source>accelerating</source>
        <translation>разгон</translation>
    </message>
    <message>
        <source>decelerating</source>
        <translation>торможение</translation>
    </message>
    <message>
        <source>uniform</source>
        <translation>равномерное</translation>
    </message>
    <message>
        <source>at limit</source>
        <translation>на упоре</translation>
    </message>
    <message>
        <source>blocked</source>
        <translation>заблокировано</translation>
    </message>
</context>
<context>
    <name>ComponentTree</name>
    <message>
        <source>Box</source>
        <translation>Параллелепипед</translation>
    </message>
    <message>
        <source>Sphere</source>
        <translation>Сфера</translation>
    </message>
    <message>
        <source>Cylinder</source>
        <translation>Цилиндр</translation>
    </message>
    <message>
        <source>Capsule</source>
        <translation>Капсула</translation>
    </message>
    <message>
        <source>Mesh…</source>
        <translation>Полигональная модель…</translation>
    </message>
    <message>
        <source>box</source>
        <translation>параллелепипед</translation>
    </message>
    <message>
        <source>sphere</source>
        <translation>сфера</translation>
    </message>
    <message>
        <source>cylinder</source>
        <translation>цилиндр</translation>
    </message>
    <message>
        <source>capsule</source>
        <translation>капсула</translation>
    </message>
    <message>
        <source>mesh</source>
        <translation>полигональная модель</translation>
    </message>
    <message>
        <source>revolute</source>
        <translation>вращательное</translation>
    </message>
    <message>
        <source>prismatic</source>
        <translation>поступательное</translation>
    </message>
    <message>
        <source>force</source>
        <translation>сила</translation>
    </message>
    <message>
        <source>moment</source>
        <translation>момент</translation>
    </message>
    <message>
        <source>object</source>
        <translation>объект</translation>
    </message>
    <message>
        <source>load</source>
        <translation>нагрузка</translation>
    </message>
    <message>
        <source>%1 %2 m</source>
        <translation>%1 %2 м</translation>
    </message>
    <message>
        <source>%1 r %2 m</source>
        <translation>%1 r %2 м</translation>
    </message>
    <message>
        <source>%1 r %2, l %3 m</source>
        <translation>%1 r %2, l %3 м</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>(no file)</source>
        <translation>(файл не задан)</translation>
    </message>
    <message>
        <source>standard DH</source>
        <translation>стандартная нотация DH</translation>
    </message>
    <message>
        <source>modified DH</source>
        <translation>модифицированная нотация DH</translation>
    </message>
    <message>
        <source>URDF-style joints</source>
        <translation>сочленения в стиле URDF</translation>
    </message>
    <message>
        <source>mixed joints</source>
        <translation>сочленения заданы по-разному</translation>
    </message>
    <message>
        <source>Component</source>
        <translation>Компонент</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Сведения</translation>
    </message>
</context>
<context>
    <name>ComponentTreeModel</name>
    <message>
        <source>scene</source>
        <translation>сцена</translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>Сцена</translation>
    </message>
    <message>
        <source>scene · g %1 m/s²</source>
        <translation>сцена · g %1 м/с²</translation>
    </message>
    <message>
        <source>Manipulator</source>
        <translation>Манипулятор</translation>
    </message>
    <message numerus="yes">
        <source>%n joint(s) · %1</source>
        <translation>
            <numerusform>%n сочленение · %1</numerusform>
            <numerusform>%n сочленения · %1</numerusform>
            <numerusform>%n сочленений · %1</numerusform>
        </translation>
    </message>
    <message>
        <source>J%1 · %2 · %3 kg</source>
        <translation>J%1 · %2 · %3 кг</translation>
    </message>
    <message>
        <source>DH</source>
        <translation>DH</translation>
    </message>
    <message>
        <source>origin/axis</source>
        <translation>начало и ось</translation>
    </message>
    <message>
        <source>joint</source>
        <translation>сочленение</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>visual</source>
        <translation>визуальная</translation>
    </message>
    <message>
        <source>collision</source>
        <translation>для столкновений</translation>
    </message>
    <message>
        <source>drive</source>
        <translation>привод</translation>
    </message>
    <message>
        <source>ideal</source>
        <translation>идеальный</translation>
    </message>
    <message>
        <source>gear %1</source>
        <translation>передаточное число %1</translation>
    </message>
    <message>
        <source>Environment</source>
        <translation>Рабочая среда</translation>
    </message>
    <message numerus="yes">
        <source>%n object(s)</source>
        <translation>
            <numerusform>%n объект</numerusform>
            <numerusform>%n объекта</numerusform>
            <numerusform>%n объектов</numerusform>
        </translation>
    </message>
    <message>
        <source>Loads</source>
        <translation>Нагрузки</translation>
    </message>
    <message numerus="yes">
        <source>%n load(s)</source>
        <translation>
            <numerusform>%n нагрузка</numerusform>
            <numerusform>%n нагрузки</numerusform>
            <numerusform>%n нагрузок</numerusform>
        </translation>
    </message>
    <message>
        <source>force %1 N on %2</source>
        <translation>сила %1 Н на звено %2</translation>
    </message>
    <message>
        <source>moment %1 N·m on %2</source>
        <translation>момент %1 Н·м на звено %2</translation>
    </message>
</context>
<context>
    <name>ComponentTreePanel</name>
    <message>
        <source>Add</source>
        <translation>Добавить</translation>
    </message>
    <message>
        <source>Add a link, a shape, an environment object or a load</source>
        <translation>Добавить звено, форму, объект рабочей среды или нагрузку</translation>
    </message>
    <message>
        <source>Add &amp;Link</source>
        <translation>Добавить &amp;звено</translation>
    </message>
    <message>
        <source>Add a link after the selected one (or at the tip)</source>
        <translation>Добавить звено после выделенного (или в конец цепи)</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>&amp;Удалить</translation>
    </message>
    <message>
        <source>Remove the selected component</source>
        <translation>Удалить выделенный компонент</translation>
    </message>
    <message>
        <source>D&amp;uplicate</source>
        <translation>&amp;Дублировать</translation>
    </message>
    <message>
        <source>Duplicate the selected component</source>
        <translation>Дублировать выделенный компонент</translation>
    </message>
    <message>
        <source>Move &amp;Up</source>
        <translation>Переместить &amp;вверх</translation>
    </message>
    <message>
        <source>Move the selected component up (towards the base)</source>
        <translation>Переместить выделенный компонент вверх (к основанию)</translation>
    </message>
    <message>
        <source>Move &amp;Down</source>
        <translation>Переместить в&amp;низ</translation>
    </message>
    <message>
        <source>Move the selected component down (towards the tip)</source>
        <translation>Переместить выделенный компонент вниз (к концу цепи)</translation>
    </message>
    <message>
        <source>Add Environment &amp;Object</source>
        <translation>Добавить &amp;объект рабочей среды</translation>
    </message>
    <message>
        <source>Add a %1 to the environment</source>
        <translation>Добавить в рабочую среду: %1</translation>
    </message>
    <message>
        <source>Add &amp;Shape to Link</source>
        <translation>Добавить &amp;форму к звену</translation>
    </message>
    <message>
        <source>Add a %1 to the selected link</source>
        <translation>Добавить к выделенному звену: %1</translation>
    </message>
    <message>
        <source>Add Loa&amp;d</source>
        <translation>Добавить &amp;нагрузку</translation>
    </message>
    <message>
        <source>Force</source>
        <translation>Сила</translation>
    </message>
    <message>
        <source>Add a force acting on the selected link</source>
        <translation>Добавить силу, действующую на выделенное звено</translation>
    </message>
    <message>
        <source>Moment</source>
        <translation>Момент</translation>
    </message>
    <message>
        <source>Add a moment acting on the selected link</source>
        <translation>Добавить момент, действующий на выделенное звено</translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation>Д&amp;обавить</translation>
    </message>
    <message>
        <source>Add link &apos;%1&apos;</source>
        <translation>Добавить звено «%1»</translation>
    </message>
    <message>
        <source>Added link &apos;%1&apos;</source>
        <translation>Добавлено звено «%1»</translation>
    </message>
    <message>
        <source>Add %1 &apos;%2&apos;</source>
        <translation>Добавить: %1 «%2»</translation>
    </message>
    <message>
        <source>Added environment object &apos;%1&apos;</source>
        <translation>Добавлен объект рабочей среды «%1»</translation>
    </message>
    <message>
        <source>Add %1 to link &apos;%2&apos;</source>
        <translation>Добавить к звену «%2»: %1</translation>
    </message>
    <message>
        <source>Added %1 &apos;%2&apos; on link &apos;%3&apos;</source>
        <translation>Добавлено: %1 «%2» на звено «%3»</translation>
    </message>
    <message numerus="yes">
        <source>Remove link &apos;%1&apos; and %n load(s) on it</source>
        <translation>
            <numerusform>Удалить звено «%1» и %n нагрузку на нём</numerusform>
            <numerusform>Удалить звено «%1» и %n нагрузки на нём</numerusform>
            <numerusform>Удалить звено «%1» и %n нагрузок на нём</numerusform>
        </translation>
    </message>
    <message>
        <source>Remove link &apos;%1&apos;</source>
        <translation>Удалить звено «%1»</translation>
    </message>
    <message>
        <source>Remove visual %1 of link &apos;%2&apos;</source>
        <translation>Удалить визуальную форму звена «%2»: %1</translation>
    </message>
    <message>
        <source>Remove %1 of link &apos;%2&apos;</source>
        <translation>Удалить форму звена «%2»: %1</translation>
    </message>
    <message>
        <source>Remove %1 &apos;%2&apos;</source>
        <translation>Удалить: %1 «%2»</translation>
    </message>
    <message>
        <source>Duplicate link &apos;%1&apos;</source>
        <translation>Дублировать звено «%1»</translation>
    </message>
    <message>
        <source>Duplicate visual %1 of link &apos;%2&apos;</source>
        <translation>Дублировать визуальную форму звена «%2»: %1</translation>
    </message>
    <message>
        <source>Duplicate %1 of link &apos;%2&apos;</source>
        <translation>Дублировать форму звена «%2»: %1</translation>
    </message>
    <message>
        <source>Duplicate %1 &apos;%2&apos;</source>
        <translation>Дублировать: %1 «%2»</translation>
    </message>
    <message>
        <source>Move %1 &apos;%2&apos; up</source>
        <translation>Переместить вверх: %1 «%2»</translation>
    </message>
    <message>
        <source>Move %1 &apos;%2&apos; down</source>
        <translation>Переместить вниз: %1 «%2»</translation>
    </message>
    <message>
        <source>link</source>
        <translation>звено</translation>
    </message>
    <message>
        <source>shape</source>
        <translation>форма</translation>
    </message>
</context>
<context>
    <name>Dialogs</name>
    <message>
        <source>RAUMS scenes (*.json);;All files (*)</source>
        <translation>Сцены RAUMS (*.json);;Все файлы (*)</translation>
    </message>
    <message>
        <source>URDF robot descriptions (*.urdf);;All files (*)</source>
        <translation>Описания роботов URDF (*.urdf);;Все файлы (*)</translation>
    </message>
    <message>
        <source>Meshes (*.stl *.obj *.ply *.dae *.glb *.gltf *.off);;All files (*)</source>
        <translation>Полигональные модели (*.stl *.obj *.ply *.dae *.glb *.gltf *.off);;Все файлы (*)</translation>
    </message>
    <message>
        <source>JSON files (*.json);;All files (*)</source>
        <translation>Файлы JSON (*.json);;Все файлы (*)</translation>
    </message>
    <message>
        <source>CSV table (*.csv)</source>
        <translation>Таблица CSV (*.csv)</translation>
    </message>
    <message>
        <source>Excel workbook (*.xlsx)</source>
        <translation>Книга Excel (*.xlsx)</translation>
    </message>
    <message>
        <source>PNG image of the plot (*.png)</source>
        <translation>Графики, изображение PNG (*.png)</translation>
    </message>
    <message>
        <source>SVG image of the plot (*.svg)</source>
        <translation>Графики, рисунок SVG (*.svg)</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>Изображение PNG (*.png)</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation>Рисунок SVG (*.svg)</translation>
    </message>
    <message>
        <source>Open scene</source>
        <translation>Открыть сцену</translation>
    </message>
    <message>
        <source>Save scene as</source>
        <translation>Сохранить сцену как</translation>
    </message>
    <message>
        <source>Mesh file</source>
        <translation>Файл полигональной модели</translation>
    </message>
    <message>
        <source>Import the motion&apos;s rows</source>
        <translation>Импорт строк движения</translation>
    </message>
    <message>
        <source>Tables (*.csv *.tsv *.txt);;All files (*)</source>
        <translation>Таблицы (*.csv *.tsv *.txt);;Все файлы (*)</translation>
    </message>
    <message>
        <source>Export results</source>
        <translation>Экспорт результатов</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Экспорт графиков</translation>
    </message>
    <message>
        <source>Write the report into the folder</source>
        <translation>Записать отчёт в папку</translation>
    </message>
    <message>
        <source>Report folder:</source>
        <translation>Папка отчёта:</translation>
    </message>
    <message>
        <source>Write Report</source>
        <translation>Составить отчёт</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Несохранённые изменения</translation>
    </message>
    <message>
        <source>Save the changes to %1?</source>
        <translation>Сохранить изменения в %1?</translation>
    </message>
    <message>
        <source>Your changes will be lost if you don&apos;t save them.</source>
        <translation>Если их не сохранить, изменения будут потеряны.</translation>
    </message>
    <message>
        <source>Recover unsaved changes?</source>
        <translation>Восстановить несохранённые изменения?</translation>
    </message>
    <message>
        <source>Recover them, or discard them for good?</source>
        <translation>Восстановить их или удалить безвозвратно?</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>Восстановить</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Удалить</translation>
    </message>
    <message>
        <source>Load study</source>
        <translation>Открыть исследование</translation>
    </message>
    <message>
        <source>Save study as</source>
        <translation>Сохранить исследование как</translation>
    </message>
    <message>
        <source>Drive catalog</source>
        <translation>Каталог приводов</translation>
    </message>
    <message>
        <source>Export the manipulator as URDF</source>
        <translation>Экспорт манипулятора в URDF</translation>
    </message>
</context>
<context>
    <name>DockTabs</name>
    <message>
        <source>Components</source>
        <translation>Компоненты</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Свойства</translation>
    </message>
    <message>
        <source>Dynamics</source>
        <translation>Динамика</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Таблица</translation>
    </message>
    <message>
        <source>Plot</source>
        <translation>Графики</translation>
    </message>
    <message>
        <source>Terms</source>
        <translation>Вклады</translation>
    </message>
    <message>
        <source>Reactions</source>
        <translation>Реакции</translation>
    </message>
    <message>
        <source>Drives</source>
        <translation>Приводы</translation>
    </message>
    <message>
        <source>Energy</source>
        <translation>Энергия</translation>
    </message>
    <message>
        <source>Inner</source>
        <translation>Матрицы</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Расчёты</translation>
    </message>
    <message>
        <source>Study</source>
        <translation>Серии</translation>
    </message>
</context>
<context>
    <name>DriveSizingView</name>
    <message>
        <source>no limit</source>
        <translation>нет предела</translation>
    </message>
    <message>
        <source>pass  %1</source>
        <translation>норма  %1</translation>
    </message>
    <message>
        <source>fail  %1</source>
        <translation>превышен  %1</translation>
    </message>
    <message>
        <source>rectangle envelope</source>
        <translation>прямоугольная характеристика</translation>
    </message>
    <message>
        <source>linear envelope</source>
        <translation>линейная характеристика</translation>
    </message>
    <message>
        <source>drive %1</source>
        <translation>привод: %1</translation>
    </message>
    <message>
        <source>joint %1</source>
        <translation>сочленение: %1</translation>
    </message>
    <message>
        <source>linear envelope: torque_limit read as stall torque, velocity_limit as no-load speed</source>
        <translation>линейная характеристика: torque_limit понимается как пусковой момент, velocity_limit — как скорость холостого хода</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Сочленение</translation>
    </message>
    <message>
        <source>Torque</source>
        <translation>Момент</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Скорость</translation>
    </message>
    <message>
        <source>Envelope</source>
        <translation>Характеристика</translation>
    </message>
    <message>
        <source>Peak power [%1]</source>
        <translation>Пиковая мощность [%1]</translation>
    </message>
    <message>
        <source>Mean power [%1]</source>
        <translation>Средняя мощность [%1]</translation>
    </message>
    <message>
        <source>Energy [%1]</source>
        <translation>Энергия [%1]</translation>
    </message>
    <message>
        <source>Gear G</source>
        <translation>Редуктор G</translation>
    </message>
    <message>
        <source>Link side</source>
        <translation>Со стороны звена</translation>
    </message>
    <message>
        <source>At the joint: τ and the joint speed (rad/s or m/s)</source>
        <translation>В сочленении: τ и скорость сочленения (рад/с или м/с)</translation>
    </message>
    <message>
        <source>Motor side</source>
        <translation>Со стороны двигателя</translation>
    </message>
    <message>
        <source>At the motor, through the gear G: τ/G and G·speed</source>
        <translation>На валу двигателя, через редуктор G: τ/G и G·скорость</translation>
    </message>
    <message>
        <source>Rectangle</source>
        <translation>Прямоугольная</translation>
    </message>
    <message>
        <source>Motor line</source>
        <translation>Линейная (двигатель)</translation>
    </message>
    <message>
        <source>The torque–speed envelope of the drives:
Rectangle: |τ| ≤ τmax and |speed| ≤ speed max (the limits as given)
Motor line: |τ| ≤ τmax·(1 − |speed|/speed max), a DC motor at constant voltage</source>
        <translation>Механическая характеристика приводов (момент–скорость):
Прямоугольная: |τ| ≤ τmax и |скорость| ≤ предельная скорость (пределы как заданы)
Линейная: |τ| ≤ τmax·(1 − |скорость|/предельная скорость), двигатель постоянного тока при постоянном напряжении</translation>
    </message>
    <message>
        <source>Report…</source>
        <translation>Отчёт…</translation>
    </message>
    <message>
        <source>Write the engineering report of the scene (HTML and CSV) into a folder</source>
        <translation>Составить инженерный отчёт по сцене (HTML и CSV) в папку</translation>
    </message>
    <message>
        <source>Torque–speed points of the run over the drive&apos;s envelope</source>
        <translation>Рабочие точки на фоне характеристики привода</translation>
    </message>
    <message>
        <source>Write the torque–speed plot as a PNG image or an SVG drawing</source>
        <translation>Сохранить график «момент–скорость» как изображение PNG или рисунок SVG</translation>
    </message>
    <message>
        <source>speed [%1]</source>
        <translation>скорость [%1]</translation>
    </message>
    <message>
        <source>joint %1 torque %2 &amp;gt; %3 %4</source>
        <translation>сочленение %1: момент %2 &amp;gt; %3 %4</translation>
    </message>
    <message>
        <source>joint %1 speed %2 &amp;gt; %3 %4</source>
        <translation>сочленение %1: скорость %2 &amp;gt; %3 %4</translation>
    </message>
    <message>
        <source>joint %1 leaves the envelope</source>
        <translation>сочленение %1 выходит за характеристику</translation>
    </message>
    <message>
        <source>No torque or speed limits in the scene&apos;s drives or joints: nothing to check.</source>
        <translation>Для приводов и сочленений сцены не заданы предельные моменты и скорости: проверять нечего.</translation>
    </message>
    <message>
        <source>✓ Every drive is within its limits</source>
        <translation>✓ Все приводы в пределах допустимого</translation>
    </message>
    <message numerus="yes">
        <source>✗ %n check(s) fail:</source>
        <translation>
            <numerusform>✗ не пройдена %n проверка:</numerusform>
            <numerusform>✗ не пройдены %n проверки:</numerusform>
            <numerusform>✗ не пройдено %n проверок:</numerusform>
        </translation>
    </message>
    <message>
        <source>Whole arm: peak supply power %1 W, energy ∫|p| %2 J in %3 s.</source>
        <translation>Манипулятор в целом: пиковая мощность питания %1 Вт, энергия ∫|p| %2 Дж за %3 с.</translation>
    </message>
    <message>
        <source>none given</source>
        <translation>не задан</translation>
    </message>
    <message>
        <source>at the motor %1 %2</source>
        <translation>на валу двигателя %1 %2</translation>
    </message>
    <message>
        <source>&lt;b&gt;Joint %1 · %2&lt;/b&gt; &amp;nbsp; gear ratio G = %3</source>
        <translation>&lt;b&gt;Сочленение %1 · %2&lt;/b&gt; &amp;nbsp; передаточное число G = %3</translation>
    </message>
    <message>
        <source>torque limit: %1</source>
        <translation>предельный момент: %1</translation>
    </message>
    <message>
        <source>speed limit: %1</source>
        <translation>предельная скорость: %1</translation>
    </message>
    <message>
        <source>peak |τ| %1 %2 at t = %3 s; peak |speed| %4 %5 at t = %6 s</source>
        <translation>пиковый |τ| %1 %2 при t = %3 с; пиковая |скорость| %4 %5 при t = %6 с</translation>
    </message>
    <message>
        <source>power: peak motoring %1 W, peak braking %2 W, mean motoring %3 W; energy ∫|p| %4 J, net %5 J</source>
        <translation>мощность: пиковая двигательная %1 Вт, пиковая тормозная %2 Вт, средняя двигательная %3 Вт; энергия ∫|p| %4 Дж, итоговая %5 Дж</translation>
    </message>
    <message>
        <source>Peak %1</source>
        <translation>Пиковый %1</translation>
    </message>
    <message>
        <source>RMS %1</source>
        <translation>СКЗ %1</translation>
    </message>
    <message>
        <source>%1 limit</source>
        <translation>Предельный %1</translation>
    </message>
    <message>
        <source>Peak speed</source>
        <translation>Пиковая скорость</translation>
    </message>
    <message>
        <source>Speed limit</source>
        <translation>Предельная скорость</translation>
    </message>
    <message>
        <source>peak |τ| against the limit: %1 of the limit left</source>
        <translation>пиковый |τ| в сравнении с пределом: запас %1 от предела</translation>
    </message>
    <message>
        <source>no torque limit</source>
        <translation>предельный момент не задан</translation>
    </message>
    <message>
        <source>peak |speed| against the limit: %1 of the limit left</source>
        <translation>пиковая |скорость| в сравнении с пределом: запас %1 от предела</translation>
    </message>
    <message>
        <source>no speed limit</source>
        <translation>предельная скорость не задана</translation>
    </message>
    <message>
        <source>%1: largest utilization %2 (fits when ≤ 1)</source>
        <translation>%1: наибольшая загрузка %2 (допустимо при ≤ 1)</translation>
    </message>
    <message>
        <source>at t = %1 s</source>
        <translation>при t = %1 с</translation>
    </message>
    <message>
        <source>no limit given</source>
        <translation>предел не задан</translation>
    </message>
    <message>
        <source>peak braking (regenerative) power: %1 W</source>
        <translation>пиковая тормозная (рекуперативная) мощность: %1 Вт</translation>
    </message>
    <message>
        <source>time average of the motoring power max(p, 0)</source>
        <translation>среднее по времени значение двигательной мощности max(p, 0)</translation>
    </message>
    <message>
        <source>∫|p| dt; net ∫p dt = %1 J</source>
        <translation>∫|p| dt; итоговая ∫p dt = %1 Дж</translation>
    </message>
    <message>
        <source>gear ratio G (motor turns per joint turn)</source>
        <translation>передаточное число G (оборотов двигателя на оборот сочленения)</translation>
    </message>
    <message>
        <source>speed%1</source>
        <translation>скорость%1</translation>
    </message>
    <message>
        <source>run (within)</source>
        <translation>расчёт (в пределах)</translation>
    </message>
    <message>
        <source>run (outside)</source>
        <translation>расчёт (за пределами)</translation>
    </message>
</context>
<context>
    <name>DynamicsPanel</name>
    <message>
        <source>Inverse dynamics — direct problem (RAUMS)</source>
        <translation>Обратная задача динамики — τ по движению («прямая» в RAUMS)</translation>
    </message>
    <message>
        <source>Forward dynamics — inverse problem (RAUMS)</source>
        <translation>Прямая задача динамики — движение по τ («обратная» в RAUMS)</translation>
    </message>
    <message>
        <source>Lagrange–Euler</source>
        <translation>Лагранжа–Эйлера</translation>
    </message>
    <message>
        <source>Newton–Euler</source>
        <translation>Ньютона–Эйлера (рекуррентный)</translation>
    </message>
    <message>
        <source>quintic</source>
        <translation>полином пятой степени</translation>
    </message>
    <message>
        <source>trapezoidal</source>
        <translation>трапецеидальный профиль скорости</translation>
    </message>
    <message>
        <source>via-points</source>
        <translation>опорные точки</translation>
    </message>
    <message>
        <source>table</source>
        <translation>таблица</translation>
    </message>
    <message>
        <source>euler</source>
        <translation>явный метод Эйлера</translation>
    </message>
    <message>
        <source>semi-implicit-euler</source>
        <translation>полунеявный метод Эйлера</translation>
    </message>
    <message>
        <source>rk4</source>
        <translation>Рунге–Кутты 4-го порядка</translation>
    </message>
    <message>
        <source>zero</source>
        <translation>нулевые</translation>
    </message>
    <message>
        <source>constant</source>
        <translation>постоянные</translation>
    </message>
    <message>
        <source>from-motion</source>
        <translation>по заданному движению</translation>
    </message>
    <message>
        <source>pd</source>
        <translation>ПД-регулятор</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>остановить расчёт</translation>
    </message>
    <message>
        <source>continue</source>
        <translation>продолжить расчёт</translation>
    </message>
    <message>
        <source>motion</source>
        <translation>движение</translation>
    </message>
    <message>
        <source>simulation</source>
        <translation>моделирование</translation>
    </message>
    <message>
        <source>drive torques</source>
        <translation>моменты приводов</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>Inverse dynamics (the direct problem of RAUMS): the drive forces τ(t) of the motion.
Forward dynamics (the inverse problem of RAUMS): the motion q(t) under the drive torques.</source>
        <translation>Обратная задача динамики («прямая» в RAUMS): обобщённые силы τ(t), создающие заданное движение.
Прямая задача динамики («обратная» в RAUMS): движение q(t) под действием моментов приводов.</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Метод</translation>
    </message>
    <message>
        <source>Choose the problem</source>
        <translation>Выбор задачи</translation>
    </message>
    <message>
        <source>Choose the method</source>
        <translation>Выбор метода</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Вид</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Длительность</translation>
    </message>
    <message>
        <source>Step dt</source>
        <translation>Шаг dt</translation>
    </message>
    <message>
        <source>Start q</source>
        <translation>Начальное q</translation>
    </message>
    <message>
        <source>Goal q</source>
        <translation>Целевое q</translation>
    </message>
    <message>
        <source>Integrator</source>
        <translation>Интегрирование</translation>
    </message>
    <message>
        <source>euler: the seed paper&apos;s equations (8)–(9)</source>
        <translation>Явный метод Эйлера — уравнения (8)–(9) исходной статьи RAUMS</translation>
    </message>
    <message>
        <source>Initial q</source>
        <translation>Начальное q</translation>
    </message>
    <message>
        <source>Initial qd</source>
        <translation>Начальная скорость</translation>
    </message>
    <message>
        <source>Torques</source>
        <translation>Моменты</translation>
    </message>
    <message>
        <source>τ (constant)</source>
        <translation>τ (постоянные)</translation>
    </message>
    <message>
        <source>PD target</source>
        <translation>Цель ПД-регулятора</translation>
    </message>
    <message>
        <source>gravity compensation</source>
        <translation>компенсация силы тяжести</translation>
    </message>
    <message>
        <source>On contact</source>
        <translation>При контакте</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Расчёт</translation>
    </message>
    <message>
        <source>Run the selected problem on the open scene (in the background)</source>
        <translation>Решить выбранную задачу для открытой сцены (в фоновом режиме)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Прервать</translation>
    </message>
    <message>
        <source>Stop the run (the results so far are kept)</source>
        <translation>Прервать расчёт (полученные результаты сохраняются)</translation>
    </message>
    <message>
        <source>Change the %1: %2</source>
        <translation>Изменить: %1 — %2</translation>
    </message>
    <message>
        <source>Motion (input of inverse dynamics)</source>
        <translation>Движение (исходные данные обратной задачи)</translation>
    </message>
    <message>
        <source>Simulation (input of forward dynamics)</source>
        <translation>Моделирование (исходные данные прямой задачи)</translation>
    </message>
    <message>
        <source>The scene has no motion yet: editing a field makes one.</source>
        <translation>В сцене ещё нет движения: оно появится, как только будет изменено любое поле.</translation>
    </message>
    <message>
        <source>Running %1 (%2)…</source>
        <translation>Идёт расчёт: %1 (%2)…</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Расчёт прерывается…</translation>
    </message>
    <message numerus="yes">
        <source>Done: %n sample(s) in %1 s</source>
        <translation>
            <numerusform>Готово: %n отсчёт за %1 с</numerusform>
            <numerusform>Готово: %n отсчёта за %1 с</numerusform>
            <numerusform>Готово: %n отсчётов за %1 с</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 — warnings: %2</source>
        <translation>%1 — предупреждения: %2</translation>
    </message>
    <message numerus="yes">
        <source>Cancelled at t = %1 s (%n sample(s) kept)</source>
        <translation>
            <numerusform>Прервано при t = %1 с (сохранён %n отсчёт)</numerusform>
            <numerusform>Прервано при t = %1 с (сохранено %n отсчёта)</numerusform>
            <numerusform>Прервано при t = %1 с (сохранено %n отсчётов)</numerusform>
        </translation>
    </message>
    <message>
        <source>the run failed</source>
        <translation>расчёт не удался</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Ошибка: %1</translation>
    </message>
    <message>
        <source>Run failed</source>
        <translation>Расчёт не удался</translation>
    </message>
    <message>
        <source>The run failed.</source>
        <translation>Расчёт не удался.</translation>
    </message>
    <message>
        <source>there are no results to export yet: run a problem first</source>
        <translation>результатов для экспорта пока нет: сначала выполните расчёт</translation>
    </message>
    <message>
        <source>%1: results export as .csv, .tsv, .xlsx, .png or .svg, not %2</source>
        <translation>%1: результаты экспортируются в .csv, .tsv, .xlsx, .png или .svg, а не в %2</translation>
    </message>
    <message>
        <source>no ending</source>
        <translation>файл без расширения</translation>
    </message>
</context>
<context>
    <name>EnergyView</name>
    <message>
        <source>balanced</source>
        <translation>баланс соблюдён</translation>
    </message>
    <message>
        <source>gains energy</source>
        <translation>энергия растёт</translation>
    </message>
    <message>
        <source>loses energy</source>
        <translation>энергия теряется</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>сбой</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>завершён</translation>
    </message>
    <message>
        <source>Stop the integrator comparison</source>
        <translation>Остановить сравнение методов интегрирования</translation>
    </message>
    <message>
        <source>Cancelling the comparison…</source>
        <translation>Сравнение прерывается…</translation>
    </message>
    <message>
        <source>Compare integrators</source>
        <translation>Сравнить методы интегрирования</translation>
    </message>
    <message>
        <source>Rerun the simulation with euler, semi-implicit Euler and rk4, at dt and dt/2, against a fine rk4 reference (in the background)</source>
        <translation>Повторить моделирование явным и полунеявным методами Эйлера и методом Рунге–Кутты 4-го порядка (rk4) с шагом dt и dt/2 и сравнить с эталоном — rk4 с мелким шагом (в фоновом режиме)</translation>
    </message>
    <message>
        <source>Write the energy and residual plots as a PNG image or an SVG drawing</source>
        <translation>Сохранить графики энергии и невязки как изображение PNG или рисунок SVG</translation>
    </message>
    <message>
        <source>residual [%1]</source>
        <translation>невязка [%1]</translation>
    </message>
    <message>
        <source>“Compare integrators” reruns this simulation with the other integrators and a halved step, against a fine rk4 reference, and overlays the motions here.</source>
        <translation>«Сравнить методы интегрирования» повторяет это моделирование другими методами и с вдвое меньшим шагом, сравнивает с эталоном (rk4 с мелким шагом) и накладывает здесь полученные движения.</translation>
    </message>
    <message>
        <source>Write the comparison&apos;s motion and residual plots as a PNG image or an SVG drawing</source>
        <translation>Сохранить графики движения и невязки сравнения как изображение PNG или рисунок SVG</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Расчёт</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Состояние</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Отсчёты</translation>
    </message>
    <message>
        <source>max |Δq| vs ref.</source>
        <translation>max |Δq| от эталона</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Сочленение</translation>
    </message>
    <message>
        <source>Final residual [%1]</source>
        <translation>Итоговая невязка [%1]</translation>
    </message>
    <message>
        <source>Relative</source>
        <translation>Относительная</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Вывод</translation>
    </message>
    <message>
        <source>Time [%1]</source>
        <translation>Время [%1]</translation>
    </message>
    <message>
        <source>the %1 integrator</source>
        <translation>метод интегрирования %1</translation>
    </message>
    <message>
        <source>the integrator</source>
        <translation>метод интегрирования</translation>
    </message>
    <message>
        <source> at dt = %1 s</source>
        <translation> с шагом dt = %1 с</translation>
    </message>
    <message>
        <source>%1 J by t = %2 s, %3 % of the energy scale %4 J</source>
        <translation>%1 Дж к t = %2 с, %3 % от масштаба энергии %4 Дж</translation>
    </message>
    <message>
        <source>&lt;b&gt;⚠ Energy gain: %1%2 creates energy&lt;/b&gt; (%3). The motion is not to be trusted: use a smaller step (halve dt and compare) or the &lt;b&gt;rk4&lt;/b&gt; integrator — “Compare integrators” shows both.</source>
        <translation>&lt;b&gt;⚠ Рост энергии: %1%2 создаёт энергию&lt;/b&gt; (%3). Полученному движению доверять нельзя: уменьшите шаг (вдвое — и сравните) или выберите метод &lt;b&gt;rk4&lt;/b&gt;; «Сравнить методы интегрирования» покажет оба варианта.</translation>
    </message>
    <message>
        <source> — the joint-limit stops take energy</source>
        <translation> — энергию поглощают упоры сочленений</translation>
    </message>
    <message>
        <source>&lt;b&gt;⚠ Energy loss: %1%2 loses energy&lt;/b&gt; (%3)%4. If unexpected, use a smaller step or the &lt;b&gt;rk4&lt;/b&gt; integrator.</source>
        <translation>&lt;b&gt;⚠ Потеря энергии: %1%2 теряет энергию&lt;/b&gt; (%3)%4. Если это неожиданно, уменьшите шаг или выберите метод &lt;b&gt;rk4&lt;/b&gt;.</translation>
    </message>
    <message>
        <source>max |residual| = &lt;b&gt;%1 J&lt;/b&gt; at t = %2 s, %3 % of the energy scale %4 J (tolerance %5 %); final residual %6 J</source>
        <translation>max |невязки| = &lt;b&gt;%1 Дж&lt;/b&gt; при t = %2 с, %3 % от масштаба энергии %4 Дж (допуск %5 %); итоговая невязка %6 Дж</translation>
    </message>
    <message numerus="yes">
        <source>; %n sample(s) at a joint limit</source>
        <translation>
            <numerusform>; %n отсчёт на упоре</numerusform>
            <numerusform>; %n отсчёта на упоре</numerusform>
            <numerusform>; %n отсчётов на упоре</numerusform>
        </translation>
    </message>
    <message>
        <source>kinetic</source>
        <translation>кинетическая</translation>
    </message>
    <message>
        <source>potential</source>
        <translation>потенциальная</translation>
    </message>
    <message>
        <source>total E</source>
        <translation>полная E</translation>
    </message>
    <message>
        <source>E(0) + work in</source>
        <translation>E(0) + подведённая работа</translation>
    </message>
    <message>
        <source>E − E(0) − ∫(qd·τ − friction + loads) dt</source>
        <translation>E − E(0) − ∫(qd·τ − трение + нагрузки) dt</translation>
    </message>
    <message>
        <source>Comparing integrators needs a scene with a simulation: run forward dynamics first.</source>
        <translation>Для сравнения методов интегрирования нужна сцена с моделированием: сначала решите прямую задачу динамики.</translation>
    </message>
    <message>
        <source>Comparing integrators… (reruns of the simulation in the background)</source>
        <translation>Сравнение методов интегрирования… (повторное моделирование в фоновом режиме)</translation>
    </message>
    <message>
        <source>Comparing integrators… %1 % — running %2 (in the background)</source>
        <translation>Сравнение методов интегрирования… %1 % — считается %2 (в фоновом режиме)</translation>
    </message>
    <message>
        <source>Comparison cancelled. “Compare integrators” starts it again.</source>
        <translation>Сравнение прервано. «Сравнить методы интегрирования» запустит его снова.</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;%n run(s)&lt;/b&gt; against the reference &lt;b&gt;%1&lt;/b&gt;</source>
        <translation>
            <numerusform>&lt;b&gt;%n расчёт&lt;/b&gt; в сравнении с эталоном &lt;b&gt;%1&lt;/b&gt;</numerusform>
            <numerusform>&lt;b&gt;%n расчёта&lt;/b&gt; в сравнении с эталоном &lt;b&gt;%1&lt;/b&gt;</numerusform>
            <numerusform>&lt;b&gt;%n расчётов&lt;/b&gt; в сравнении с эталоном &lt;b&gt;%1&lt;/b&gt;</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n failed</source>
        <translation>
            <numerusform>%n со сбоем</numerusform>
            <numerusform>%n со сбоем</numerusform>
            <numerusform>%n со сбоем</numerusform>
        </translation>
    </message>
    <message>
        <source>%1  (reference)</source>
        <translation>%1  (эталон)</translation>
    </message>
    <message>
        <source>%1 or %2</source>
        <translation>%1 или %2</translation>
    </message>
    <message>
        <source>The comparison failed:
%1</source>
        <translation>Сравнение не выполнено:
%1</translation>
    </message>
</context>
<context>
    <name>Examples</name>
    <message>
        <source>PUMA 560</source>
        <translation>PUMA 560</translation>
    </message>
    <message>
        <source>The PUMA 560 with its published masses and inertias: a six-joint industrial arm for inverse and forward dynamics.</source>
        <translation>PUMA 560 с опубликованными массами и моментами инерции: шестизвенный промышленный манипулятор для обратной и прямой задач динамики.</translation>
    </message>
    <message>
        <source>Planar two-link arm</source>
        <translation>Плоский двухзвенный манипулятор</translation>
    </message>
    <message>
        <source>Two uniform rods in a vertical plane: small enough to check the torques by hand.</source>
        <translation>Два однородных стержня в вертикальной плоскости: моменты легко проверить вручную.</translation>
    </message>
    <message>
        <source>SCARA</source>
        <translation>SCARA</translation>
    </message>
    <message>
        <source>A SCARA arm of the Adept Cobra 600 class: revolute and prismatic joints in one chain.</source>
        <translation>Манипулятор SCARA класса Adept Cobra 600: вращательные и поступательное сочленения в одной цепи.</translation>
    </message>
    <message>
        <source>Stanford arm</source>
        <translation>Стэнфордский манипулятор</translation>
    </message>
    <message>
        <source>The Stanford arm: a six-joint arm with a prismatic third joint.</source>
        <translation>Стэнфордский манипулятор: шесть сочленений, третье — поступательное.</translation>
    </message>
    <message>
        <source>Arm sweeping into a wall</source>
        <translation>Манипулятор, задевающий стену</translation>
    </message>
    <message>
        <source>A planar three-joint arm sweeping into a wall: contacts and clearance along a motion.</source>
        <translation>Плоский трёхзвенный манипулятор задевает стену: контакты и зазоры вдоль движения.</translation>
    </message>
    <message>
        <source>Payload cell</source>
        <translation>Ячейка с полезной нагрузкой</translation>
    </message>
    <message>
        <source>A UR5-like arm with a 2 kg gripper load in a work cell: loads, obstacles and drive sizing.</source>
        <translation>Манипулятор типа UR5 со схватом массой 2 кг в рабочей ячейке: нагрузки, препятствия и подбор приводов.</translation>
    </message>
    <message>
        <source>(no example scenes found in %1)</source>
        <translation>(в %1 нет сцен-примеров)</translation>
    </message>
</context>
<context>
    <name>Fields</name>
    <message>
        <source>Set %1</source>
        <translation>Изменить: %1</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Отклонено: %1</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Предупреждение: %1</translation>
    </message>
    <message>
        <source>a value is needed</source>
        <translation>нужно задать значение</translation>
    </message>
    <message>
        <source>expected a number, got nothing</source>
        <translation>ожидалось число, ничего не задано</translation>
    </message>
    <message>
        <source>e.g. 0, pi/2, -90deg</source>
        <translation>например: 0; pi/2; -90deg</translation>
    </message>
</context>
<context>
    <name>FileController</name>
    <message>
        <source>Name the scene after its file</source>
        <translation>Назвать сцену по имени файла</translation>
    </message>
    <message>
        <source>A table is being exported already: wait for it to end</source>
        <translation>Таблица уже экспортируется: дождитесь окончания</translation>
    </message>
    <message>
        <source>Exporting the results to %1… %2 %</source>
        <translation>Экспорт результатов в %1… %2 %</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Экспортировано: %1</translation>
    </message>
    <message>
        <source>(no recent files)</source>
        <translation>(недавних файлов нет)</translation>
    </message>
    <message>
        <source>Clear Recent Files</source>
        <translation>Очистить список недавних файлов</translation>
    </message>
    <message>
        <source>New scene</source>
        <translation>Новая сцена</translation>
    </message>
    <message>
        <source>Cannot open the scene</source>
        <translation>Не удаётся открыть сцену</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Открыт файл %1</translation>
    </message>
    <message>
        <source>Cannot open the example scene: %1</source>
        <translation>Не удаётся открыть сцену-пример: %1</translation>
    </message>
    <message>
        <source>Cannot save the scene</source>
        <translation>Не удаётся сохранить сцену</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Сохранено в %1</translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s) (File → Import URDF lists them)</source>
        <translation>
            <numerusform>%n предупреждение (их список — в «Файл → Импорт URDF»)</numerusform>
            <numerusform>%n предупреждения (их список — в «Файл → Импорт URDF»)</numerusform>
            <numerusform>%n предупреждений (их список — в «Файл → Импорт URDF»)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n pair(s) touching at q = 0 allowed</source>
        <translation>
            <numerusform>разрешена %n пара, касающаяся при q = 0</numerusform>
            <numerusform>разрешены %n пары, касающиеся при q = 0</numerusform>
            <numerusform>разрешено %n пар, касающихся при q = 0</numerusform>
        </translation>
    </message>
    <message>
        <source>a starter motion and simulation added (Dynamics panel)</source>
        <translation>добавлены начальные движение и моделирование (панель «Динамика»)</translation>
    </message>
    <message numerus="yes">
        <source>Imported %1: %n joint(s) up to %2</source>
        <translation>
            <numerusform>Импортирован %1: %n сочленение до %2</numerusform>
            <numerusform>Импортирован %1: %n сочленения до %2</numerusform>
            <numerusform>Импортирован %1: %n сочленений до %2</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot export URDF</source>
        <translation>Не удаётся экспортировать в URDF</translation>
    </message>
    <message>
        <source>URDF written, with warnings</source>
        <translation>URDF записан, есть предупреждения</translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation>Записан файл %1.</translation>
    </message>
    <message>
        <source>Exported the manipulator to %1</source>
        <translation>Манипулятор экспортирован в %1</translation>
    </message>
    <message>
        <source>The export failed: %1</source>
        <translation>Экспорт не удался: %1</translation>
    </message>
    <message>
        <source>Discarded the recovered changes</source>
        <translation>Восстановленные изменения удалены</translation>
    </message>
    <message>
        <source>Cannot recover the changes</source>
        <translation>Не удаётся восстановить изменения</translation>
    </message>
    <message>
        <source>Recovered the unsaved changes — save them to keep them</source>
        <translation>Несохранённые изменения восстановлены — сохраните сцену, чтобы их не потерять</translation>
    </message>
    <message>
        <source>Cannot export the results</source>
        <translation>Не удалось экспортировать результаты</translation>
    </message>
</context>
<context>
    <name>InnerWorkingsView</name>
    <message>
        <source>with the drives&apos; friction</source>
        <translation>с трением в приводах</translation>
    </message>
    <message>
        <source>without Coulomb friction</source>
        <translation>без кулонова трения</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>завершён</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>сбой</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>прерван</translation>
    </message>
    <message>
        <source>Cross-check failed: %1</source>
        <translation>Перекрёстная проверка не выполнена: %1</translation>
    </message>
    <message>
        <source>Stop the round trip&apos;s simulation</source>
        <translation>Остановить моделирование для восстановления движения</translation>
    </message>
    <message>
        <source>cancelling the round trip…</source>
        <translation>восстановление движения прерывается…</translation>
    </message>
    <message>
        <source>include hᵢₖₘ</source>
        <translation>с hᵢₖₘ</translation>
    </message>
    <message>
        <source>Also compute the coupling coefficients hᵢₖₘ (n matrices n×n)</source>
        <translation>Вычислить также коэффициенты скоростных составляющих hᵢₖₘ (n матриц n×n)</translation>
    </message>
    <message>
        <source>Lagrange–Euler vs Newton–Euler</source>
        <translation>Лагранж–Эйлер и Ньютон–Эйлер</translation>
    </message>
    <message>
        <source>Simulate the motion&apos;s own torques (rk4, the motion&apos;s dt) and compare with the motion.</source>
        <translation>Промоделировать движение под действием его собственных моментов (rk4, шаг dt движения) и сравнить с заданным движением.</translation>
    </message>
    <message>
        <source>Compute round trip</source>
        <translation>Восстановить движение по τ</translation>
    </message>
    <message>
        <source>Round trip: motion → τ → motion</source>
        <translation>Восстановление: движение → τ → движение</translation>
    </message>
    <message>
        <source>Copied to the clipboard</source>
        <translation>Скопировано в буфер обмена</translation>
    </message>
    <message>
        <source>Simulate the motion&apos;s own torques (rk4, the motion&apos;s dt) from its start and compare with the motion.</source>
        <translation>Промоделировать движение под действием его собственных моментов (rk4, шаг dt движения) от начального состояния и сравнить с заданным движением.</translation>
    </message>
    <message>
        <source>The scene has no motion: nothing to recover.</source>
        <translation>В сцене не задано движение: восстанавливать нечего.</translation>
    </message>
    <message>
        <source>checking the whole run…</source>
        <translation>проверяется весь расчёт…</translation>
    </message>
    <message>
        <source>Sample &lt;b&gt;%1&lt;/b&gt; of %2 · &lt;b&gt;t = %3 s&lt;/b&gt; · %4</source>
        <translation>Отсчёт &lt;b&gt;%1&lt;/b&gt; из %2 · &lt;b&gt;t = %3 с&lt;/b&gt; · %4</translation>
    </message>
    <message>
        <source>(follows the results table and the playback)</source>
        <translation>(следует за таблицей результатов и воспроизведением)</translation>
    </message>
    <message>
        <source>The matrices could not be computed:
%1</source>
        <translation>Не удалось вычислить матрицы:
%1</translation>
    </message>
    <message>
        <source>✓ agree</source>
        <translation>✓ совпадают</translation>
    </message>
    <message>
        <source>✗ differ</source>
        <translation>✗ расходятся</translation>
    </message>
    <message>
        <source>; %1 of max |τ|</source>
        <translation>; %1 от max |τ|</translation>
    </message>
    <message numerus="yes">
        <source>%1 to &lt;b&gt;%2&lt;/b&gt; (largest |τ&lt;sub&gt;LE&lt;/sub&gt; − τ&lt;sub&gt;NE&lt;/sub&gt;|, joint %3 at t = %4 s%5) over all %n sample(s). Mass matrices: max |D&lt;sub&gt;LE&lt;/sub&gt; − D&lt;sub&gt;NE&lt;/sub&gt;| = %6.</source>
        <translation>
            <numerusform>%1 с точностью до &lt;b&gt;%2&lt;/b&gt; (наибольшая |τ&lt;sub&gt;LE&lt;/sub&gt; − τ&lt;sub&gt;NE&lt;/sub&gt;|, сочленение %3 при t = %4 с%5) по всем отсчётам расчёта (%n). Матрицы инерции: max |D&lt;sub&gt;LE&lt;/sub&gt; − D&lt;sub&gt;NE&lt;/sub&gt;| = %6.</numerusform>
            <numerusform>%1 с точностью до &lt;b&gt;%2&lt;/b&gt; (наибольшая |τ&lt;sub&gt;LE&lt;/sub&gt; − τ&lt;sub&gt;NE&lt;/sub&gt;|, сочленение %3 при t = %4 с%5) по всем отсчётам расчёта (%n). Матрицы инерции: max |D&lt;sub&gt;LE&lt;/sub&gt; − D&lt;sub&gt;NE&lt;/sub&gt;| = %6.</numerusform>
            <numerusform>%1 с точностью до &lt;b&gt;%2&lt;/b&gt; (наибольшая |τ&lt;sub&gt;LE&lt;/sub&gt; − τ&lt;sub&gt;NE&lt;/sub&gt;|, сочленение %3 при t = %4 с%5) по всем отсчётам расчёта (%n). Матрицы инерции: max |D&lt;sub&gt;LE&lt;/sub&gt; − D&lt;sub&gt;NE&lt;/sub&gt;| = %6.</numerusform>
        </translation>
    </message>
    <message>
        <source>simulating the motion&apos;s torques…</source>
        <translation>моделируется движение под действием его моментов…</translation>
    </message>
    <message>
        <source>Round trip cancelled. “Compute round trip” starts it again.</source>
        <translation>Восстановление движения прервано. «Восстановить движение по τ» запустит его снова.</translation>
    </message>
    <message>
        <source>max |q&lt;sub&gt;sim&lt;/sub&gt; − q&lt;sub&gt;motion&lt;/sub&gt;| = %1 %2</source>
        <translation>max |q&lt;sub&gt;мод&lt;/sub&gt; − q&lt;sub&gt;зад&lt;/sub&gt;| = %1 %2</translation>
    </message>
    <message numerus="yes">
        <source>(joint %1 at t = %2 s) — %n sample(s), rk4, dt = %3 s, %4.</source>
        <translation>
            <numerusform>(сочленение %1 при t = %2 с) — %n отсчёт, rk4, dt = %3 с, %4.</numerusform>
            <numerusform>(сочленение %1 при t = %2 с) — %n отсчёта, rk4, dt = %3 с, %4.</numerusform>
            <numerusform>(сочленение %1 при t = %2 с) — %n отсчётов, rk4, dt = %3 с, %4.</numerusform>
        </translation>
    </message>
    <message>
        <source>per joint: %1</source>
        <translation>по сочленениям: %1</translation>
    </message>
    <message>
        <source>Without the drives&apos; Coulomb friction: &lt;b&gt;%1 %2&lt;/b&gt; (joint %3) — the rest is friction&apos;s switch at qd = 0, where the open-loop replay chatters, not the integration.</source>
        <translation>Без кулонова трения в приводах: &lt;b&gt;%1 %2&lt;/b&gt; (сочленение %3) — остаток даёт переключение трения при qd = 0, где разомкнутое воспроизведение дребезжит; метод интегрирования здесь ни при чём.</translation>
    </message>
    <message>
        <source>The round trip failed: %1</source>
        <translation>Восстановление движения не выполнено: %1</translation>
    </message>
</context>
<context>
    <name>JointReactionsView</name>
    <message>
        <source>Joint frame</source>
        <translation>Система сочленения</translation>
    </message>
    <message>
        <source>Components in the joint&apos;s own frame (z = joint axis)</source>
        <translation>Составляющие в собственной системе координат сочленения (z — ось сочленения)</translation>
    </message>
    <message>
        <source>World frame</source>
        <translation>Мировая система</translation>
    </message>
    <message>
        <source>Components in world axes</source>
        <translation>Составляющие в осях мировой системы координат</translation>
    </message>
    <message>
        <source>Write the force and moment plots as a PNG image or an SVG drawing</source>
        <translation>Сохранить графики силы и момента как изображение PNG или рисунок SVG</translation>
    </message>
    <message>
        <source>Peak bearing loads per joint (joint frame)</source>
        <translation>Пиковые нагрузки на опоры по сочленениям (система сочленения)</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Сочленение</translation>
    </message>
    <message>
        <source>axial F [%1]</source>
        <translation>осевая F [%1]</translation>
    </message>
    <message>
        <source>radial F [%1]</source>
        <translation>радиальная F [%1]</translation>
    </message>
    <message>
        <source>bending M [%1]</source>
        <translation>изгибающий M [%1]</translation>
    </message>
    <message>
        <source>Base (what it exerts on link 1, world axes)</source>
        <translation>Основание (действие на звено 1, мировые оси)</translation>
    </message>
    <message>
        <source>at t = %1 s</source>
        <translation>при t = %1 с</translation>
    </message>
    <message>
        <source>zero</source>
        <translation>ноль</translation>
    </message>
    <message>
        <source>&lt;b&gt;Base reaction&lt;/b&gt; (base → link 1, world axes, about joint 1&apos;s origin; the mount carries the opposite): peak |F| = &lt;b&gt;%1 N&lt;/b&gt; at t = %2 s, peak |M| = &lt;b&gt;%3 N·m&lt;/b&gt; at t = %4 s; F at t = 0: [%5] N</source>
        <translation>&lt;b&gt;Реакция основания&lt;/b&gt; (основание → звено 1, мировые оси, относительно начала системы сочленения 1; крепление воспринимает противоположную): пиковая |F| = &lt;b&gt;%1 Н&lt;/b&gt; при t = %2 с, пиковый |M| = &lt;b&gt;%3 Н·м&lt;/b&gt; при t = %4 с; F при t = 0: [%5] Н</translation>
    </message>
    <message>
        <source>%1 (joint axis: the drive)</source>
        <translation>%1 (ось сочленения: привод)</translation>
    </message>
    <message>
        <source>Force and moment through base → link 1, in world axes (moments about the joint&apos;s origin)</source>
        <translation>Сила и момент, передаваемые основанием звену 1, в мировых осях (моменты относительно начала системы сочленения)</translation>
    </message>
    <message>
        <source>Force and moment through joint %1, in world axes (moments about the joint&apos;s origin)</source>
        <translation>Сила и момент в сочленении %1, в мировых осях (моменты относительно начала системы сочленения)</translation>
    </message>
    <message>
        <source>Force and moment through joint %1, in joint %1&apos;s frame (moments about the joint&apos;s origin)</source>
        <translation>Сила и момент в сочленении %1, в системе координат сочленения %1 (моменты относительно её начала)</translation>
    </message>
</context>
<context>
    <name>KernelStatus</name>
    <message>
        <source>Preparing compiled kernels — first start only</source>
        <translation>Подготовка скомпилированных ядер — только при первом запуске</translation>
    </message>
    <message>
        <source>The numerical kernels are compiled once for this installation (a minute or more) and then kept; the window stays usable meanwhile.</source>
        <translation>Вычислительные ядра компилируются один раз для этой установки (минута и более) и затем сохраняются; окно тем временем остаётся доступным.</translation>
    </message>
    <message>
        <source>Compiled kernels ready</source>
        <translation>Скомпилированные ядра готовы</translation>
    </message>
</context>
<context>
    <name>Language</name>
    <message>
        <source>The interface will be in %1 from the next start of RAUMS.</source>
        <translation>Интерфейс переключится на язык «%1» при следующем запуске RAUMS.</translation>
    </message>
    <message>
        <source>The environment variable RAUMS_LANG=%1 takes precedence over this choice; remove it to use the choice.</source>
        <translation>Переменная окружения RAUMS_LANG=%1 важнее этого выбора; чтобы выбор действовал, удалите её.</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Язык</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Components</source>
        <translation>Компоненты</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Свойства</translation>
    </message>
    <message>
        <source>Dynamics</source>
        <translation>Динамика</translation>
    </message>
    <message>
        <source>Results Table</source>
        <translation>Таблица результатов</translation>
    </message>
    <message>
        <source>Results Plot</source>
        <translation>Графики результатов</translation>
    </message>
    <message>
        <source>Study</source>
        <translation>Исследование</translation>
    </message>
</context>
<context>
    <name>MatrixView</name>
    <message>
        <source>link frames in the world</source>
        <translation>системы координат звеньев в мировой системе</translation>
    </message>
    <message>
        <source>pseudo-inertias</source>
        <translation>матрицы псевдоинерции</translation>
    </message>
    <message>
        <source>inertia matrix</source>
        <translation>матрица инерции</translation>
    </message>
    <message>
        <source>coupling coefficients, per i (n×n)</source>
        <translation>коэффициенты скоростных составляющих, для каждого i (n×n)</translation>
    </message>
    <message>
        <source>velocity coupling Σ hᵢₖₘ qdₖ qdₘ</source>
        <translation>скоростные составляющие Σ hᵢₖₘ qdₖ qdₘ</translation>
    </message>
    <message>
        <source>gravity</source>
        <translation>гравитационная составляющая</translation>
    </message>
    <message>
        <source>Jᵢ = ∫ r rᵀ dm about link frame i: the upper 3×3 in kg·m², the last column m·com in kg·m, the corner m in kg.</source>
        <translation>Jᵢ = ∫ r rᵀ dm в системе координат звена i: верхний блок 3×3 в кг·м², последний столбец m·r_c в кг·м, угловой элемент m в кг.</translation>
    </message>
    <message>
        <source>Homogeneous transform of link frame i in the world: rotation (3×3) and origin (m).</source>
        <translation>Однородное преобразование системы координат звена i в мировую: поворот (3×3) и начало (м).</translation>
    </message>
    <message>
        <source>Uᵢⱼ = ∂⁰Aᵢ/∂qⱼ: how link frame i moves with joint j (j ≤ i).</source>
        <translation>Uᵢⱼ = ∂⁰Aᵢ/∂qⱼ: как система координат звена i смещается при движении сочленения j (j ≤ i).</translation>
    </message>
    <message>
        <source>Dᵢₖ = Σⱼ tr(Uⱼₖ Jⱼ Uⱼᵢᵀ): rigid links only (the rotors&apos; G²Jm is added to the diagonal in τ).</source>
        <translation>Dᵢₖ = Σⱼ tr(Uⱼₖ Jⱼ Uⱼᵢᵀ): только жёсткие звенья (инерция роторов G²Jm добавляется к диагонали при расчёте τ).</translation>
    </message>
    <message>
        <source>Matrix</source>
        <translation>Матрица</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Размер</translation>
    </message>
    <message>
        <source>Copy as text</source>
        <translation>Копировать как текст</translation>
    </message>
    <message>
        <source>The selected matrix (or group) as aligned text</source>
        <translation>Выбранная матрица (или группа) в виде выровненного текста</translation>
    </message>
    <message>
        <source>Copy as LaTeX</source>
        <translation>Копировать в LaTeX</translation>
    </message>
    <message>
        <source>The selected matrix (or group) as LaTeX bmatrix</source>
        <translation>Выбранная матрица (или группа) в виде LaTeX bmatrix</translation>
    </message>
    <message numerus="yes">
        <source>%n matrices (pick one to see it; Copy takes them all)</source>
        <translation>
            <numerusform>%n матрица (выберите одну, чтобы увидеть её; копируются все)</numerusform>
            <numerusform>%n матрицы (выберите одну, чтобы увидеть её; копируются все)</numerusform>
            <numerusform>%n матриц (выберите одну, чтобы увидеть её; копируются все)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>MotionTableEditor</name>
    <message>
        <source>Add row</source>
        <translation>Добавить строку</translation>
    </message>
    <message>
        <source>Add a row after the current one</source>
        <translation>Добавить строку после текущей</translation>
    </message>
    <message>
        <source>Remove rows</source>
        <translation>Удалить строки</translation>
    </message>
    <message>
        <source>Remove the selected rows</source>
        <translation>Удалить выделенные строки</translation>
    </message>
    <message>
        <source>Paste</source>
        <translation>Вставить</translation>
    </message>
    <message>
        <source>Paste a spreadsheet&apos;s cells at the current cell (tab or ; separated)</source>
        <translation>Вставить ячейки электронной таблицы начиная с текущей (разделитель — табуляция или ;)</translation>
    </message>
    <message>
        <source>Import CSV…</source>
        <translation>Импорт CSV…</translation>
    </message>
    <message>
        <source>Replace the rows by those of a CSV file (t, q1 … qn)</source>
        <translation>Заменить строки строками файла CSV (t, q1 … qₙ)</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (с)</translation>
    </message>
    <message>
        <source>q%1 (m)</source>
        <translation>q%1 (м)</translation>
    </message>
    <message>
        <source>q%1 (rad)</source>
        <translation>q%1 (рад)</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Отклонено: %1</translation>
    </message>
    <message>
        <source>Row %1: %2</source>
        <translation>Строка %1: %2</translation>
    </message>
    <message>
        <source>Row %1, column %2: %3</source>
        <translation>Строка %1, столбец %2: %3</translation>
    </message>
    <message>
        <source>expected a number, got “%1”</source>
        <translation>ожидалось число, задано «%1»</translation>
    </message>
    <message>
        <source>expected %1 columns, got %2</source>
        <translation>ожидалось столбцов: %1, задано: %2</translation>
    </message>
    <message>
        <source>Edit the via points</source>
        <translation>Изменить опорные точки</translation>
    </message>
    <message>
        <source>Edit the motion table</source>
        <translation>Изменить таблицу движения</translation>
    </message>
    <message>
        <source>Add a row to the motion</source>
        <translation>Добавить строку в движение</translation>
    </message>
    <message>
        <source>Remove rows from the motion</source>
        <translation>Удалить строки из движения</translation>
    </message>
    <message>
        <source>Nothing to paste: the clipboard holds no cells</source>
        <translation>Нечего вставить: в буфере обмена нет ячеек</translation>
    </message>
    <message>
        <source>The pasted rows have %1 columns; from column %2 on there are %3</source>
        <translation>Во вставляемых строках столбцов: %1, а в таблице начиная со столбца %2 их %3</translation>
    </message>
    <message>
        <source>Paste into the motion</source>
        <translation>Вставить в движение</translation>
    </message>
    <message>
        <source>%1 is not a text file (UTF-8)</source>
        <translation>%1 — не текстовый файл (UTF-8)</translation>
    </message>
    <message>
        <source>Line %1 of %2: %3</source>
        <translation>Строка %1 файла %2: %3</translation>
    </message>
    <message>
        <source>%1 has no rows</source>
        <translation>В файле %1 нет строк</translation>
    </message>
    <message>
        <source>Import the motion from a file</source>
        <translation>Импортировать движение из файла</translation>
    </message>
</context>
<context>
    <name>PlaybackBar</name>
    <message>
        <source>Play / pause the motion of the last run</source>
        <translation>Воспроизвести / приостановить движение последнего расчёта</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Playback speed (times real time)</source>
        <translation>Скорость воспроизведения (относительно реального времени)</translation>
    </message>
    <message>
        <source>t = — s</source>
        <translation>t = — с</translation>
    </message>
    <message>
        <source>t = %1 s / %2 s</source>
        <translation>t = %1 с / %2 с</translation>
    </message>
</context>
<context>
    <name>PlotExport</name>
    <message>
        <source>Cannot export the plot</source>
        <translation>Не удалось экспортировать график</translation>
    </message>
</context>
<context>
    <name>PropertyEditor</name>
    <message>
        <source>Set %1 of %2</source>
        <translation>Изменить: %1 (%2)</translation>
    </message>
    <message>
        <source>&apos;%1&apos;</source>
        <translation>«%1»</translation>
    </message>
    <message>
        <source>joint</source>
        <translation>сочленение</translation>
    </message>
    <message>
        <source>drive</source>
        <translation>привод</translation>
    </message>
    <message>
        <source>shape</source>
        <translation>форма</translation>
    </message>
    <message>
        <source>scene</source>
        <translation>сцена</translation>
    </message>
    <message>
        <source>manipulator</source>
        <translation>манипулятор</translation>
    </message>
    <message>
        <source>this component</source>
        <translation>этот компонент</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… и ещё %n</numerusform>
            <numerusform>… и ещё %n</numerusform>
            <numerusform>… и ещё %n</numerusform>
        </translation>
    </message>
    <message>
        <source>No selection</source>
        <translation>Ничего не выделено</translation>
    </message>
    <message>
        <source>Select a component in the tree</source>
        <translation>Выделите компонент в дереве</translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>Сцена</translation>
    </message>
    <message>
        <source>Manipulator</source>
        <translation>Манипулятор</translation>
    </message>
    <message>
        <source>Link %1 (joint %1)</source>
        <translation>Звено %1 (сочленение %1)</translation>
    </message>
    <message>
        <source>Revolute joint</source>
        <translation>Вращательное сочленение</translation>
    </message>
    <message>
        <source>Prismatic joint</source>
        <translation>Поступательное сочленение</translation>
    </message>
    <message>
        <source>Joint of %1</source>
        <translation>Сочленение звена %1</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Сочленение</translation>
    </message>
    <message>
        <source>Drive of %1</source>
        <translation>Привод звена %1</translation>
    </message>
    <message>
        <source>Drive</source>
        <translation>Привод</translation>
    </message>
    <message>
        <source>Visual shape (display only)</source>
        <translation>Визуальная форма (только для отображения)</translation>
    </message>
    <message>
        <source>Link shape</source>
        <translation>Форма звена</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 — звено %2</translation>
    </message>
    <message>
        <source>Environment object</source>
        <translation>Объект рабочей среды</translation>
    </message>
    <message>
        <source>Load (%1)</source>
        <translation>Нагрузка (%1)</translation>
    </message>
    <message>
        <source>Environment</source>
        <translation>Рабочая среда</translation>
    </message>
    <message numerus="yes">
        <source>%n fixed object(s)</source>
        <translation>
            <numerusform>%n неподвижный объект</numerusform>
            <numerusform>%n неподвижных объекта</numerusform>
            <numerusform>%n неподвижных объектов</numerusform>
        </translation>
    </message>
    <message>
        <source>Loads</source>
        <translation>Нагрузки</translation>
    </message>
    <message numerus="yes">
        <source>%n external load(s)</source>
        <translation>
            <numerusform>%n внешняя нагрузка</numerusform>
            <numerusform>%n внешние нагрузки</numerusform>
            <numerusform>%n внешних нагрузок</numerusform>
        </translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Положение</translation>
    </message>
    <message>
        <source>Translation (m)</source>
        <translation>Смещение (м)</translation>
    </message>
    <message>
        <source>Rotation</source>
        <translation>Поворот</translation>
    </message>
    <message>
        <source>Roll, pitch, yaw: R = Rz(yaw)·Ry(pitch)·Rx(roll)</source>
        <translation>Крен φ, тангаж θ, рыскание ψ: R = R_z(ψ)·R_y(θ)·R_x(φ)</translation>
    </message>
    <message>
        <source>Select a component in the tree to edit its properties.

Every edit can be undone (Ctrl+Z); values the scene cannot take are refused with the reason.</source>
        <translation>Выделите компонент в дереве, чтобы изменить его свойства.

Любое изменение можно отменить (Ctrl+Z); значения, недопустимые для сцены, отклоняются с указанием причины.</translation>
    </message>
    <message>
        <source>Shape</source>
        <translation>Форма</translation>
    </message>
    <message>
        <source>Placement in the link frame</source>
        <translation>Положение в системе координат звена</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>Объект</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Имя</translation>
    </message>
    <message>
        <source>Pose in the world</source>
        <translation>Положение в мировой системе координат</translation>
    </message>
    <message>
        <source>Shape origin in the object frame</source>
        <translation>Начало формы в системе координат объекта</translation>
    </message>
    <message>
        <source>Gravity</source>
        <translation>Ускорение свободного падения</translation>
    </message>
    <message>
        <source>Gravity vector in the world frame</source>
        <translation>Вектор ускорения свободного падения в мировой системе координат</translation>
    </message>
    <message>
        <source>Contents</source>
        <translation>Состав</translation>
    </message>
    <message>
        <source>none</source>
        <translation>нет</translation>
    </message>
    <message numerus="yes">
        <source>%1 · %n joint(s)</source>
        <translation>
            <numerusform>%1 · %n сочленение</numerusform>
            <numerusform>%1 · %n сочленения</numerusform>
            <numerusform>%1 · %n сочленений</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n object(s)</source>
        <translation>
            <numerusform>%n объект</numerusform>
            <numerusform>%n объекта</numerusform>
            <numerusform>%n объектов</numerusform>
        </translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Движение</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Моделирование</translation>
    </message>
    <message>
        <source>%1, %2 s</source>
        <translation>%1, %2 с</translation>
    </message>
    <message>
        <source>DH convention</source>
        <translation>Нотация DH</translation>
    </message>
    <message>
        <source>Standard (Fu–Gonzalez–Lee, Corke)</source>
        <translation>Стандартная (Фу–Гонсалес–Ли, Корке)</translation>
    </message>
    <message>
        <source>Modified (Craig)</source>
        <translation>Модифицированная (по Крейгу)</translation>
    </message>
    <message>
        <source>How the DH parameters of the joints are read</source>
        <translation>Как читаются параметры Денавита–Хартенберга сочленений</translation>
    </message>
    <message>
        <source>Base frame (in the world)</source>
        <translation>Система координат основания (в мировой)</translation>
    </message>
    <message>
        <source>Tool point (in the last link frame)</source>
        <translation>Точка инструмента (в системе координат последнего звена)</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Звено</translation>
    </message>
    <message>
        <source>Loads acting on the link follow a rename</source>
        <translation>Нагрузки на звено сохраняют связь с ним при переименовании</translation>
    </message>
    <message>
        <source>Mass</source>
        <translation>Масса</translation>
    </message>
    <message>
        <source>Centre of mass</source>
        <translation>Центр масс</translation>
    </message>
    <message>
        <source>In the link frame</source>
        <translation>В системе координат звена</translation>
    </message>
    <message>
        <source>Inertia about the centre of mass</source>
        <translation>Тензор инерции относительно центра масс</translation>
    </message>
    <message>
        <source>Moments</source>
        <translation>Осевые моменты</translation>
    </message>
    <message>
        <source>Principal entries of the inertia tensor, link frame axes</source>
        <translation>Диагональные элементы тензора инерции (осевые моменты инерции) в осях системы координат звена</translation>
    </message>
    <message>
        <source>Products</source>
        <translation>Центробежные моменты</translation>
    </message>
    <message>
        <source>Off-diagonal entries of the inertia tensor</source>
        <translation>Внедиагональные элементы тензора инерции (центробежные моменты инерции)</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Тип</translation>
    </message>
    <message>
        <source>Given by</source>
        <translation>Способ задания</translation>
    </message>
    <message>
        <source>DH parameters</source>
        <translation>Параметры Денавита–Хартенберга</translation>
    </message>
    <message>
        <source>Origin and axis (URDF)</source>
        <translation>Начало и ось (URDF)</translation>
    </message>
    <message>
        <source>DH parameters (standard)</source>
        <translation>Параметры Денавита–Хартенберга (стандартные)</translation>
    </message>
    <message>
        <source>DH parameters (modified)</source>
        <translation>Параметры Денавита–Хартенберга (модифицированные)</translation>
    </message>
    <message>
        <source>Link length</source>
        <translation>Длина звена</translation>
    </message>
    <message>
        <source>Link twist</source>
        <translation>Угол скручивания звена</translation>
    </message>
    <message>
        <source>Link offset</source>
        <translation>Смещение звена</translation>
    </message>
    <message>
        <source>Link offset; the joint variable adds to it</source>
        <translation>Смещение звена; к нему прибавляется обобщённая координата</translation>
    </message>
    <message>
        <source>Joint angle offset; the joint variable adds to it</source>
        <translation>Начальный угол сочленения; к нему прибавляется обобщённая координата</translation>
    </message>
    <message>
        <source>Joint angle offset</source>
        <translation>Начальный угол сочленения</translation>
    </message>
    <message>
        <source>Joint frame</source>
        <translation>Система координат сочленения</translation>
    </message>
    <message>
        <source>Origin</source>
        <translation>Начало</translation>
    </message>
    <message>
        <source>Parent link frame → joint frame</source>
        <translation>Система координат предыдущего звена → система координат сочленения</translation>
    </message>
    <message>
        <source>Origin rpy</source>
        <translation>Ориентация начала</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Ось</translation>
    </message>
    <message>
        <source>Unit vector in the joint frame</source>
        <translation>Единичный вектор в системе координат сочленения</translation>
    </message>
    <message>
        <source>Limits</source>
        <translation>Ограничения</translation>
    </message>
    <message>
        <source>Lower</source>
        <translation>Нижний предел</translation>
    </message>
    <message>
        <source>Upper</source>
        <translation>Верхний предел</translation>
    </message>
    <message>
        <source>Velocity</source>
        <translation>Скорость</translation>
    </message>
    <message>
        <source>unlimited</source>
        <translation>без ограничения</translation>
    </message>
    <message>
        <source>Effort</source>
        <translation>Предельное усилие</translation>
    </message>
    <message>
        <source>The joint frame starts at the parent frame: set its origin and axis</source>
        <translation>Система координат сочленения совпадает с системой координат предыдущего звена: задайте её начало и ось</translation>
    </message>
    <message>
        <source>Gear ratio</source>
        <translation>Передаточное число</translation>
    </message>
    <message>
        <source>Motor turns per joint turn</source>
        <translation>Число оборотов двигателя на один оборот сочленения</translation>
    </message>
    <message>
        <source>Rotor inertia</source>
        <translation>Момент инерции ротора</translation>
    </message>
    <message>
        <source>Motor side; reflected as G²·Jm</source>
        <translation>Со стороны двигателя; приводится к сочленению как G²·Jₘ</translation>
    </message>
    <message>
        <source>Viscous friction</source>
        <translation>Вязкое трение</translation>
    </message>
    <message>
        <source>Joint side</source>
        <translation>Со стороны сочленения</translation>
    </message>
    <message>
        <source>Torque limit</source>
        <translation>Предельный момент</translation>
    </message>
    <message>
        <source>Velocity limit</source>
        <translation>Предельная скорость</translation>
    </message>
    <message>
        <source>Coulomb friction</source>
        <translation>Кулоново трение</translation>
    </message>
    <message>
        <source>The same both ways</source>
        <translation>Одинаковое в обе стороны</translation>
    </message>
    <message>
        <source>Per direction of motion</source>
        <translation>Своё для каждого направления движения</translation>
    </message>
    <message>
        <source>Asymmetric friction (as in Corke&apos;s PUMA 560 data) has one magnitude for each direction</source>
        <translation>Несимметричное трение (как в данных PUMA 560 у Корке) имеет свою величину для каждого направления</translation>
    </message>
    <message>
        <source>Joint side, magnitudes ≥ 0: the drive adds +c while the joint moves forwards, −c while it moves backwards</source>
        <translation>Со стороны сочленения, величины ≥ 0: привод добавляет +c, пока сочленение движется в положительном направлении, и −c, пока в отрицательном</translation>
    </message>
    <message>
        <source>coulomb friction (%1)</source>
        <translation>кулоново трение (%1)</translation>
    </message>
    <message>
        <source>Joint side: +c while q̇ &gt; 0, −c while q̇ &lt; 0</source>
        <translation>Со стороны сочленения: +c при q̇ &gt; 0, −c при q̇ &lt; 0</translation>
    </message>
    <message>
        <source>coulomb friction</source>
        <translation>кулоново трение</translation>
    </message>
    <message>
        <source>Coulomb friction: the mean of the two directions</source>
        <translation>Кулоново трение: среднее двух направлений</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Размеры</translation>
    </message>
    <message>
        <source>Edge lengths, centred</source>
        <translation>Длины рёбер, с центром в начале координат</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>Радиус</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Длина</translation>
    </message>
    <message>
        <source>Along z, centred; without the end caps</source>
        <translation>Вдоль z, с центром в начале координат; без полусфер на концах</translation>
    </message>
    <message>
        <source>Along z, centred</source>
        <translation>Вдоль z, с центром в начале координат</translation>
    </message>
    <message>
        <source>Choose the mesh file</source>
        <translation>Выбрать файл полигональной модели</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Файл</translation>
    </message>
    <message>
        <source>Relative to the scene file&apos;s folder</source>
        <translation>Относительно папки файла сцены</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Масштаб</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Нагрузка</translation>
    </message>
    <message>
        <source>Acts on link</source>
        <translation>Действует на звено</translation>
    </message>
    <message>
        <source>Force</source>
        <translation>Сила</translation>
    </message>
    <message>
        <source>Moment</source>
        <translation>Момент</translation>
    </message>
    <message>
        <source>Point</source>
        <translation>Точка приложения</translation>
    </message>
    <message>
        <source>Application point, in the link frame</source>
        <translation>Точка приложения в системе координат звена</translation>
    </message>
    <message>
        <source>Vector frame</source>
        <translation>Система координат вектора</translation>
    </message>
    <message>
        <source>World</source>
        <translation>Мировая</translation>
    </message>
    <message>
        <source>The frame the vector is given in</source>
        <translation>Система координат, в которой задан вектор</translation>
    </message>
    <message>
        <source>Active</source>
        <translation>Время действия</translation>
    </message>
    <message>
        <source>From</source>
        <translation>С</translation>
    </message>
    <message>
        <source>the start</source>
        <translation>начала</translation>
    </message>
    <message>
        <source>Until</source>
        <translation>До</translation>
    </message>
    <message>
        <source>the end</source>
        <translation>конца</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Добавить</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(нет)</translation>
    </message>
    <message>
        <source>%1 on %2</source>
        <translation>%1 на звено %2</translation>
    </message>
</context>
<context>
    <name>ResultsPlot</name>
    <message>
        <source>energies</source>
        <translation>энергия</translation>
    </message>
    <message>
        <source>other</source>
        <translation>прочее</translation>
    </message>
    <message>
        <source>generalized coordinates q (rad or m)</source>
        <translation>обобщённые координаты q (рад или м)</translation>
    </message>
    <message>
        <source>velocities qd (rad/s or m/s)</source>
        <translation>скорости q̇ (рад/с или м/с)</translation>
    </message>
    <message>
        <source>accelerations qdd (rad/s² or m/s²)</source>
        <translation>ускорения q̈ (рад/с² или м/с²)</translation>
    </message>
    <message>
        <source>generalized forces τ (N·m or N)</source>
        <translation>обобщённые силы τ (Н·м или Н)</translation>
    </message>
    <message>
        <source>kinetic, potential and total energy (J)</source>
        <translation>кинетическая, потенциальная и полная энергия (Дж)</translation>
    </message>
    <message>
        <source>further columns (least distance, …)</source>
        <translation>прочие столбцы (наименьшее расстояние, …)</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Сочленения</translation>
    </message>
    <message>
        <source>The joints whose curves show</source>
        <translation>Сочленения, кривые которых показаны</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Экспорт…</translation>
    </message>
    <message>
        <source>Write the shown graphs as a PNG image or an SVG drawing</source>
        <translation>Записать показанные графики в изображение PNG или рисунок SVG</translation>
    </message>
    <message>
        <source>PNG image…</source>
        <translation>Изображение PNG…</translation>
    </message>
    <message>
        <source>SVG drawing…</source>
        <translation>Рисунок SVG…</translation>
    </message>
    <message>
        <source>energy [%1]</source>
        <translation>энергия [%1]</translation>
    </message>
    <message>
        <source>All joints</source>
        <translation>Все сочленения</translation>
    </message>
    <message>
        <source>Joint %1</source>
        <translation>Сочленение %1</translation>
    </message>
</context>
<context>
    <name>ResultsTableView</name>
    <message>
        <source>Copy</source>
        <translation>Копировать</translation>
    </message>
    <message>
        <source>Copy with headers</source>
        <translation>Копировать с заголовками</translation>
    </message>
</context>
<context>
    <name>RunHistoryView</name>
    <message>
        <source>Runs of this session — pick two to compare (Ctrl+click)</source>
        <translation>Расчёты этого сеанса — выберите два для сравнения (Ctrl+щелчок)</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Метод</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Завершён</translation>
    </message>
    <message>
        <source>Rows</source>
        <translation>Строки</translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>Сцена</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Состояние</translation>
    </message>
    <message>
        <source>Write the overlay and the difference plots as a PNG image or an SVG drawing</source>
        <translation>Сохранить графики наложения и разности как изображение PNG или рисунок SVG</translation>
    </message>
    <message>
        <source>Column</source>
        <translation>Столбец</translation>
    </message>
    <message>
        <source>Run a problem twice (F5) to compare two runs: the graphs overlay them and the table lists the largest differences of every column.</source>
        <translation>Выполните расчёт дважды (F5), чтобы сравнить два расчёта: графики наложат их друг на друга, а таблица покажет наибольшие расхождения по каждому столбцу.</translation>
    </message>
    <message>
        <source>value</source>
        <translation>значение</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Единица</translation>
    </message>
    <message>
        <source>RMS Δ</source>
        <translation>СКЗ Δ</translation>
    </message>
    <message>
        <source>relative</source>
        <translation>относительная</translation>
    </message>
    <message numerus="yes">
        <source>%n row(s)</source>
        <translation>
            <numerusform>%n строка</numerusform>
            <numerusform>%n строки</numerusform>
            <numerusform>%n строк</numerusform>
        </translation>
    </message>
    <message>
        <source>A and B are the same run: choose another one to compare.</source>
        <translation>A и B — один и тот же расчёт: выберите для сравнения другой.</translation>
    </message>
    <message>
        <source>Comparing %1 (A) with %2 (B)…</source>
        <translation>Сравнение %1 (A) с %2 (B)…</translation>
    </message>
    <message>
        <source>interpolated onto a common grid</source>
        <translation>интерполировано на общую сетку</translation>
    </message>
    <message>
        <source>same time grid</source>
        <translation>одна и та же сетка по времени</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;B − A&lt;/b&gt;: %1 minus %2 — %n sample(s), %3.</source>
        <translation>
            <numerusform>&lt;b&gt;B − A&lt;/b&gt;: %1 минус %2 — %n отсчёт, %3.</numerusform>
            <numerusform>&lt;b&gt;B − A&lt;/b&gt;: %1 минус %2 — %n отсчёта, %3.</numerusform>
            <numerusform>&lt;b&gt;B − A&lt;/b&gt;: %1 минус %2 — %n отсчётов, %3.</numerusform>
        </translation>
    </message>
    <message>
        <source>time grids differ (%1 and %2 samples): compared on %3 samples in %4–%5 s by linear interpolation</source>
        <translation>сетки по времени различаются (число отсчётов — %1 и %2): сравнение на общей сетке (число отсчётов — %3) на отрезке %4–%5 с с линейной интерполяцией</translation>
    </message>
    <message>
        <source>no common samples</source>
        <translation>общих отсчётов нет</translation>
    </message>
    <message>
        <source>columns only in a: %1; only in b: %2</source>
        <translation>столбцы только в A: %1; только в B: %2</translation>
    </message>
    <message>
        <source>Cannot compare: %1</source>
        <translation>Сравнение невозможно: %1</translation>
    </message>
</context>
<context>
    <name>RunRecord</name>
    <message>
        <source>inverse dynamics</source>
        <translation>обратная задача динамики</translation>
    </message>
    <message>
        <source>forward dynamics</source>
        <translation>прямая задача динамики</translation>
    </message>
    <message>
        <source>inverse</source>
        <translation>обратная</translation>
    </message>
    <message>
        <source>forward</source>
        <translation>прямая</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>завершён</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>прерван</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>сбой</translation>
    </message>
    <message>
        <source>Run #%1</source>
        <translation>Расчёт № %1</translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s)</source>
        <translation>
            <numerusform>%n отсчёт</numerusform>
            <numerusform>%n отсчёта</numerusform>
            <numerusform>%n отсчётов</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RunView</name>
    <message>
        <source>Latest inverse-dynamics run:</source>
        <translation>Последний расчёт обратной задачи динамики:</translation>
    </message>
    <message>
        <source>Latest simulation (forward dynamics):</source>
        <translation>Последнее моделирование (прямая задача динамики):</translation>
    </message>
    <message>
        <source>Latest run (no inverse-dynamics run yet):</source>
        <translation>Последний расчёт (обратная задача ещё не решалась):</translation>
    </message>
</context>
<context>
    <name>SceneDocument</name>
    <message>
        <source>Untitled</source>
        <translation>Без имени</translation>
    </message>
</context>
<context>
    <name>SelectionView</name>
    <message>
        <source>Apply</source>
        <translation>Применить</translation>
    </message>
    <message>
        <source>Write the chosen motors and gears into the scene&apos;s drives (gear ratio, rotor inertia, torque and speed limits) as one undoable edit</source>
        <translation>Записать выбранные двигатели и редукторы в приводы сцены (передаточное число, момент инерции ротора, пределы момента и скорости) одной отменяемой правкой</translation>
    </message>
    <message>
        <source>Re-select with Drive Masses</source>
        <translation>Подобрать заново с массами приводов</translation>
    </message>
    <message>
        <source>Put each chosen drive&apos;s mass on the link that carries it, run the study again and choose again, until the choice holds</source>
        <translation>Добавить массу каждого выбранного привода к несущему его звену, повторить исследование и подбор, пока выбор не перестанет меняться</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Сочленение</translation>
    </message>
    <message>
        <source>Motor</source>
        <translation>Двигатель</translation>
    </message>
    <message>
        <source>Gear</source>
        <translation>Редуктор</translation>
    </message>
    <message>
        <source>Mass [%1]</source>
        <translation>Масса [%1]</translation>
    </message>
    <message>
        <source>Motor: peak</source>
        <translation>Двигатель: пик</translation>
    </message>
    <message>
        <source>Motor: RMS</source>
        <translation>Двигатель: СКЗ</translation>
    </message>
    <message>
        <source>Motor: speed</source>
        <translation>Двигатель: скорость</translation>
    </message>
    <message>
        <source>Gear: peak</source>
        <translation>Редуктор: пик</translation>
    </message>
    <message>
        <source>Gear: RMS</source>
        <translation>Редуктор: СКЗ</translation>
    </message>
    <message>
        <source>Gear: speed</source>
        <translation>Редуктор: скорость</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Обоснование</translation>
    </message>
</context>
<context>
    <name>SpecEditor</name>
    <message>
        <source>values</source>
        <translation>значения</translation>
    </message>
    <message>
        <source>range</source>
        <translation>диапазон</translation>
    </message>
    <message>
        <source>uniform</source>
        <translation>равномерное</translation>
    </message>
    <message>
        <source>normal</source>
        <translation>нормальное</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Путь</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Вид</translation>
    </message>
    <message>
        <source>Numbers</source>
        <translation>Числа</translation>
    </message>
    <message>
        <source>Right-click a number in Properties or Dynamics → Vary in Study… adds it.
values: a, b, c …  range: start, stop, count  uniform: low, high  normal: mean, std</source>
        <translation>Число добавляется правым щелчком в «Свойствах» или «Динамике» → «Варьировать в исследовании…».
значения: a, b, c …  диапазон: начало, конец, количество  равномерное: нижняя и верхняя границы  нормальное: среднее, СКО</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Удалить</translation>
    </message>
    <message>
        <source>Grid (every combination)</source>
        <translation>Сетка (все сочетания)</translation>
    </message>
    <message>
        <source>Random (drawn samples)</source>
        <translation>Случайный (выборка)</translation>
    </message>
    <message>
        <source>Inverse dynamics (torques of the motion)</source>
        <translation>Обратная задача динамики (моменты по движению)</translation>
    </message>
    <message>
        <source>Forward dynamics (the simulation)</source>
        <translation>Прямая задача динамики (моделирование движения)</translation>
    </message>
    <message>
        <source>Newton–Euler</source>
        <translation>Ньютона–Эйлера</translation>
    </message>
    <message>
        <source>Lagrange–Euler</source>
        <translation>Лагранжа–Эйлера</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Режим</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Число вариантов</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Зерно генератора</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Метод</translation>
    </message>
    <message>
        <source>Varied numbers</source>
        <translation>Варьируемые величины</translation>
    </message>
</context>
<context>
    <name>StatusBar</name>
    <message numerus="yes">
        <source>Run complete: %n sample(s)</source>
        <translation>
            <numerusform>Расчёт завершён: %n отсчёт</numerusform>
            <numerusform>Расчёт завершён: %n отсчёта</numerusform>
            <numerusform>Расчёт завершён: %n отсчётов</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Run cancelled: %n sample(s)</source>
        <translation>
            <numerusform>Расчёт прерван: %n отсчёт</numerusform>
            <numerusform>Расчёт прерван: %n отсчёта</numerusform>
            <numerusform>Расчёт прерван: %n отсчётов</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Run stopped on contact: %n sample(s)</source>
        <translation>
            <numerusform>Расчёт остановлен при контакте: %n отсчёт</numerusform>
            <numerusform>Расчёт остановлен при контакте: %n отсчёта</numerusform>
            <numerusform>Расчёт остановлен при контакте: %n отсчётов</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Run failed: %n sample(s)</source>
        <translation>
            <numerusform>Расчёт завершился ошибкой: %n отсчёт</numerusform>
            <numerusform>Расчёт завершился ошибкой: %n отсчёта</numerusform>
            <numerusform>Расчёт завершился ошибкой: %n отсчётов</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Run finished: %n sample(s)</source>
        <translation>
            <numerusform>Расчёт окончен: %n отсчёт</numerusform>
            <numerusform>Расчёт окончен: %n отсчёта</numerusform>
            <numerusform>Расчёт окончен: %n отсчётов</numerusform>
        </translation>
    </message>
    <message>
        <source>from %1 (unsaved copy)</source>
        <translation>из %1 (несохранённая копия)</translation>
    </message>
    <message>
        <source>not saved yet</source>
        <translation>ещё не сохранено</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Готово</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n ошибка</numerusform>
            <numerusform>%n ошибки</numerusform>
            <numerusform>%n ошибок</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n предупреждение</numerusform>
            <numerusform>%n предупреждения</numerusform>
            <numerusform>%n предупреждений</numerusform>
        </translation>
    </message>
    <message>
        <source>Scene valid</source>
        <translation>Сцена корректна</translation>
    </message>
    <message>
        <source>Click to select the first one</source>
        <translation>Щёлкните, чтобы выделить место первой из них</translation>
    </message>
    <message>
        <source>No errors or warnings</source>
        <translation>Ошибок и предупреждений нет</translation>
    </message>
    <message>
        <source>Running…</source>
        <translation>Идёт расчёт…</translation>
    </message>
    <message>
        <source>the run failed</source>
        <translation>расчёт не удался</translation>
    </message>
    <message>
        <source>Run failed: %1</source>
        <translation>Ошибка расчёта: %1</translation>
    </message>
    <message>
        <source>Run ended without results</source>
        <translation>Расчёт завершился без результатов</translation>
    </message>
    <message numerus="yes">
        <source>Run %1: %n sample(s)</source>
        <translation>
            <numerusform>Расчёт (%1): %n отсчёт</numerusform>
            <numerusform>Расчёт (%1): %n отсчёта</numerusform>
            <numerusform>Расчёт (%1): %n отсчётов</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>StudyPanel</name>
    <message>
        <source>Load…</source>
        <translation>Открыть…</translation>
    </message>
    <message>
        <source>Load a study (raums-study JSON)</source>
        <translation>Открыть исследование (JSON raums-study)</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>Сохранить…</translation>
    </message>
    <message>
        <source>Save the study as raums-study JSON (for raums study --spec)</source>
        <translation>Сохранить исследование в JSON raums-study (для raums study --spec)</translation>
    </message>
    <message>
        <source>This machine</source>
        <translation>Этот компьютер</translation>
    </message>
    <message>
        <source>Dask scheduler</source>
        <translation>Планировщик Dask</translation>
    </message>
    <message>
        <source>Worker processes on this machine (1: in this process)</source>
        <translation>Рабочие процессы на этом компьютере (1 — в этом процессе)</translation>
    </message>
    <message>
        <source>Drive catalog (raums-drives JSON); empty: no drive choice</source>
        <translation>Каталог приводов (JSON raums-drives); пусто — без подбора приводов</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <source>Run on</source>
        <translation>Где считать</translation>
    </message>
    <message>
        <source>Workers</source>
        <translation>Процессов</translation>
    </message>
    <message>
        <source>Scheduler</source>
        <translation>Планировщик</translation>
    </message>
    <message>
        <source>Catalog</source>
        <translation>Каталог</translation>
    </message>
    <message>
        <source>Run Study</source>
        <translation>Запустить исследование</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <source>Variants</source>
        <translation>Варианты</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Графики</translation>
    </message>
    <message>
        <source>Drive Choice</source>
        <translation>Подбор приводов</translation>
    </message>
    <message>
        <source>Saved the study to %1</source>
        <translation>Исследование сохранено в %1</translation>
    </message>
    <message>
        <source>Loaded the study from %1</source>
        <translation>Исследование загружено из %1</translation>
    </message>
    <message>
        <source>expected an address such as tcp://HOST:PORT, got %1</source>
        <translation>нужен адрес вида tcp://ХОСТ:ПОРТ, а задано %1</translation>
    </message>
    <message>
        <source>this machine</source>
        <translation>этом компьютере</translation>
    </message>
    <message numerus="yes">
        <source>Running %n variants on %1…</source>
        <translation>
            <numerusform>Расчёт %n варианта на %1…</numerusform>
            <numerusform>Расчёт %n вариантов на %1…</numerusform>
            <numerusform>Расчёт %n вариантов на %1…</numerusform>
        </translation>
    </message>
    <message>
        <source>Re-selecting with the drives&apos; masses: round %1…</source>
        <translation>Повторный подбор с массами приводов: итерация %1…</translation>
    </message>
    <message numerus="yes">
        <source>Done: %n variants (%1 ok, %2 failed) in %3 s</source>
        <translation>
            <numerusform>Готово: %n вариант (%1 успешно, %2 с ошибкой) за %3 с</numerusform>
            <numerusform>Готово: %n варианта (%1 успешно, %2 с ошибкой) за %3 с</numerusform>
            <numerusform>Готово: %n вариантов (%1 успешно, %2 с ошибкой) за %3 с</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The choice settled after %n rounds.</source>
        <translation>
            <numerusform>Выбор установился за %n итерацию.</numerusform>
            <numerusform>Выбор установился за %n итерации.</numerusform>
            <numerusform>Выбор установился за %n итераций.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The choice did not settle in %n rounds.</source>
        <translation>
            <numerusform>Выбор не установился за %n итерацию.</numerusform>
            <numerusform>Выбор не установился за %n итерации.</numerusform>
            <numerusform>Выбор не установился за %n итераций.</numerusform>
        </translation>
    </message>
    <message>
        <source>No drive catalog: no drive choice.</source>
        <translation>Каталог приводов не задан: подбора нет.</translation>
    </message>
    <message>
        <source>Cancelled: %1 of %2 variants came back (shown); no drive choice.</source>
        <translation>Прервано: получено %1 из %2 вариантов (показаны); подбора приводов нет.</translation>
    </message>
    <message>
        <source>The study failed: %1</source>
        <translation>Исследование не выполнено: %1</translation>
    </message>
    <message>
        <source>Not applied: the arm has %1 joints now, the study had %2; run it again.</source>
        <translation>Не применено: у манипулятора теперь сочленений: %1, а в исследовании было %2; повторите исследование.</translation>
    </message>
    <message>
        <source>Apply the study&apos;s drive choice</source>
        <translation>Применить подбор приводов из исследования</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>Не применено: %1</translation>
    </message>
    <message numerus="yes">
        <source>Applied the drive choice (%n changes; Undo takes it back).</source>
        <translation>
            <numerusform>Подбор приводов применён (%n изменение; «Отменить» вернёт прежнее).</numerusform>
            <numerusform>Подбор приводов применён (%n изменения; «Отменить» вернёт прежнее).</numerusform>
            <numerusform>Подбор приводов применён (%n изменений; «Отменить» вернёт прежнее).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>StudyPlots</name>
    <message>
        <source>peak |τ| [N·m]</source>
        <translation>пиковый |τ| [Н·м]</translation>
    </message>
    <message>
        <source>varied value</source>
        <translation>варьируемая величина</translation>
    </message>
    <message>
        <source>envelope of peak |τ| [N·m]</source>
        <translation>огибающая |τ| [Н·м]</translation>
    </message>
    <message>
        <source>joint</source>
        <translation>сочленение</translation>
    </message>
    <message>
        <source>Peak torque against</source>
        <translation>Пиковый момент в зависимости от</translation>
    </message>
    <message>
        <source>joint %1</source>
        <translation>сочленение %1</translation>
    </message>
    <message>
        <source>envelope</source>
        <translation>огибающая</translation>
    </message>
    <message>
        <source>drive torque limit</source>
        <translation>предельный момент привода</translation>
    </message>
</context>
<context>
    <name>TorqueTerms</name>
    <message>
        <source>inertial D·qdd</source>
        <translation>инерционная D·qdd</translation>
    </message>
    <message>
        <source>velocity coupling h</source>
        <translation>скоростная составляющая h</translation>
    </message>
    <message>
        <source>gravity c</source>
        <translation>гравитационная составляющая c</translation>
    </message>
    <message>
        <source>friction</source>
        <translation>трение</translation>
    </message>
    <message>
        <source>external loads −JᵀF</source>
        <translation>внешние нагрузки −JᵀF</translation>
    </message>
    <message>
        <source>rotor inertia G²Jm·qdd</source>
        <translation>инерция роторов G²Jm·qdd</translation>
    </message>
    <message>
        <source>inertial</source>
        <translation>инерционная</translation>
    </message>
    <message>
        <source>coupling</source>
        <translation>скоростная</translation>
    </message>
    <message>
        <source>gravity</source>
        <translation>гравитационная</translation>
    </message>
    <message>
        <source>loads</source>
        <translation>нагрузки</translation>
    </message>
    <message>
        <source>rotor</source>
        <translation>роторы</translation>
    </message>
</context>
<context>
    <name>TorqueTermsView</name>
    <message>
        <source>Overlaid</source>
        <translation>Наложением</translation>
    </message>
    <message>
        <source>Each term as its own curve, with τ</source>
        <translation>Каждая составляющая — отдельной кривой, вместе с τ</translation>
    </message>
    <message>
        <source>Stacked</source>
        <translation>Накоплением</translation>
    </message>
    <message>
        <source>The terms stacked on each other: the stack ends on τ</source>
        <translation>Составляющие складываются одна над другой: сумма доходит до τ</translation>
    </message>
    <message>
        <source>Write the torque-terms plot as a PNG image or an SVG drawing</source>
        <translation>Сохранить график составляющих моментов как изображение PNG или рисунок SVG</translation>
    </message>
    <message>
        <source>Peak |term| per joint (largest in bold)</source>
        <translation>Пиковая |составляющая| по сочленениям (наибольшая выделена)</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Сочленение</translation>
    </message>
    <message>
        <source>max |τ%1| in %2</source>
        <translation>max |τ%1| в %2</translation>
    </message>
    <message>
        <source>%1: max %2 %3 at t = %4 s</source>
        <translation>%1: max %2 %3 при t = %4 с</translation>
    </message>
    <message>
        <source>%1: zero</source>
        <translation>%1: ноль</translation>
    </message>
    <message>
        <source>Zero all along (the scene has no data for them): %1.</source>
        <translation>Равны нулю на всём движении (в сцене нет для них данных): %1.</translation>
    </message>
    <message>
        <source>τ%1 (drive)</source>
        <translation>τ%1 (привод)</translation>
    </message>
</context>
<context>
    <name>Units</name>
    <message>
        <source>m</source>
        <translation>м</translation>
    </message>
    <message>
        <source>kg</source>
        <translation>кг</translation>
    </message>
    <message>
        <source>s</source>
        <translation>с</translation>
    </message>
    <message>
        <source>N</source>
        <translation>Н</translation>
    </message>
    <message>
        <source>N·m</source>
        <translation>Н·м</translation>
    </message>
    <message>
        <source>kg·m²</source>
        <translation>кг·м²</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>м/с</translation>
    </message>
    <message>
        <source>m/s²</source>
        <translation>м/с²</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>рад</translation>
    </message>
    <message>
        <source>rad/s</source>
        <translation>рад/с</translation>
    </message>
    <message>
        <source>rad/s²</source>
        <translation>рад/с²</translation>
    </message>
    <message>
        <source>/s</source>
        <translation>/с</translation>
    </message>
    <message>
        <source>°/s</source>
        <translation>°/с</translation>
    </message>
    <message>
        <source>N·m·s/rad</source>
        <translation>Н·м·с/рад</translation>
    </message>
    <message>
        <source>N·s/m</source>
        <translation>Н·с/м</translation>
    </message>
    <message>
        <source>W</source>
        <translation>Вт</translation>
    </message>
    <message>
        <source>J</source>
        <translation>Дж</translation>
    </message>
</context>
<context>
    <name>UrdfImportDialog</name>
    <message>
        <source>Import URDF</source>
        <translation>Импорт URDF</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <source>Folders where package://NAME/… mesh paths are looked up, as FOLDER/NAME/… or FOLDER/… (remembered). The folders beside the URDF are searched anyway.</source>
        <translation>Папки, в которых ищутся файлы полигональных моделей с путями package://ИМЯ/…, как ПАПКА/ИМЯ/… или ПАПКА/… (запоминаются). Папки рядом с файлом URDF просматриваются в любом случае.</translation>
    </message>
    <message>
        <source>Add…</source>
        <translation>Добавить…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Удалить</translation>
    </message>
    <message>
        <source>The link the manipulator&apos;s chain ends at. Branches off the chain (fingers, sensors) are locked and merged into the link they hang on.</source>
        <translation>Звено, которым заканчивается цепь манипулятора. Ответвления от цепи (пальцы схвата, датчики) фиксируются и объединяются со звеном, к которому они крепятся.</translation>
    </message>
    <message>
        <source>Choose a URDF file.</source>
        <translation>Выберите файл URDF.</translation>
    </message>
    <message>
        <source>No warnings.</source>
        <translation>Предупреждений нет.</translation>
    </message>
    <message>
        <source>URDF file</source>
        <translation>Файл URDF</translation>
    </message>
    <message>
        <source>Package folders</source>
        <translation>Папки пакетов</translation>
    </message>
    <message>
        <source>Chain ends at</source>
        <translation>Конец цепи</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Импортировать</translation>
    </message>
    <message>
        <source>Package folder</source>
        <translation>Папка пакета</translation>
    </message>
    <message>
        <source>Cannot read the URDF</source>
        <translation>Не удалось прочитать URDF</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: %2: %3: %4</source>
        <translation>%1: %2: %3: %4</translation>
    </message>
    <message>
        <source>The URDF has no movable joint: there is no chain to import.</source>
        <translation>В URDF нет подвижных сочленений: импортировать нечего.</translation>
    </message>
    <message>
        <source>Cannot import</source>
        <translation>Не удалось импортировать</translation>
    </message>
    <message>
        <source>“%1”: %2, %3, %4; %5</source>
        <translation>«%1»: %2, %3, %4; %5</translation>
    </message>
    <message numerus="yes">
        <source>%n joint(s)</source>
        <translation>
            <numerusform>%n сочленение</numerusform>
            <numerusform>%n сочленения</numerusform>
            <numerusform>%n сочленений</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n base object(s)</source>
        <translation>
            <numerusform>%n объект основания</numerusform>
            <numerusform>%n объекта основания</numerusform>
            <numerusform>%n объектов основания</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n mesh shape(s)</source>
        <translation>
            <numerusform>%n полигональная модель</numerusform>
            <numerusform>%n полигональные модели</numerusform>
            <numerusform>%n полигональных моделей</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n предупреждение</numerusform>
            <numerusform>%n предупреждения</numerusform>
            <numerusform>%n предупреждений</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 — %n mesh file(s) not found: add the package folder</source>
        <translation>
            <numerusform>%1 — не найден %n файл полигональной модели: добавьте папку пакета</numerusform>
            <numerusform>%1 — не найдено %n файла полигональных моделей: добавьте папку пакета</numerusform>
            <numerusform>%1 — не найдено %n файлов полигональных моделей: добавьте папку пакета</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 — %n joint(s)</source>
        <translation>
            <numerusform>%1 — %n сочленение</numerusform>
            <numerusform>%1 — %n сочленения</numerusform>
            <numerusform>%1 — %n сочленений</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 — %n joint(s) (not a leaf)</source>
        <translation>
            <numerusform>%1 — %n сочленение (не конечное звено)</numerusform>
            <numerusform>%1 — %n сочленения (не конечное звено)</numerusform>
            <numerusform>%1 — %n сочленений (не конечное звено)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>UserGuide</name>
    <message>
        <source>RAUMS User Guide</source>
        <translation>Руководство пользователя RAUMS</translation>
    </message>
    <message>
        <source># No user guide

The user guide (guide.%1.md) was not found. It was looked for in:

%2</source>
        <translation># Руководство не найдено

Файл руководства (guide.%1.md) не найден. Где он искался:

%2</translation>
    </message>
</context>
<context>
    <name>Validation</name>
    <message>
        <source>error</source>
        <translation>ошибка</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>предупреждение</translation>
    </message>
    <message>
        <source>expected a number, got %1</source>
        <translation>ожидалось число, задано %1</translation>
    </message>
    <message>
        <source>must be finite, got %1</source>
        <translation>значение должно быть конечным, задано %1</translation>
    </message>
    <message>
        <source>%1 is beyond the bound of ±%2 for sizes, positions and joint values</source>
        <translation>%1 выходит за предел ±%2, допустимый для размеров, положений и обобщённых координат</translation>
    </message>
    <message>
        <source>%1 is beyond the bound of ±%2 for numbers</source>
        <translation>%1 выходит за предел ±%2, допустимый для чисел</translation>
    </message>
    <message>
        <source>must be positive, got %1</source>
        <translation>значение должно быть положительным, задано %1</translation>
    </message>
    <message>
        <source>must not be negative, got %1</source>
        <translation>значение не может быть отрицательным, задано %1</translation>
    </message>
    <message>
        <source>must not be zero</source>
        <translation>значение не может быть нулевым</translation>
    </message>
    <message>
        <source>expected %1 numbers, got %2</source>
        <translation>ожидалось чисел: %1, задано: %2</translation>
    </message>
    <message>
        <source>must be one of %1, got %2</source>
        <translation>допустимые значения: %1; задано %2</translation>
    </message>
    <message>
        <source>a step of %1 s over %2 s asks for %3 samples; the limit is %4 (raise the step or shorten the duration)</source>
        <translation>шаг %1 с на интервале %2 с даёт отсчётов: %3, а предел — %4 (увеличьте шаг или сократите длительность)</translation>
    </message>
    <message>
        <source>a box needs size [lx, ly, lz], got %1</source>
        <translation>для параллелепипеда нужны размеры [lx, ly, lz], задано %1</translation>
    </message>
    <message>
        <source>a mesh needs a file</source>
        <translation>для полигональной модели (mesh) нужен файл</translation>
    </message>
    <message>
        <source>mesh file not found: %1</source>
        <translation>файл полигональной модели не найден: %1</translation>
    </message>
    <message>
        <source>a colour is [r, g, b, a], got %1</source>
        <translation>цвет задаётся как [r, g, b, a], задано %1</translation>
    </message>
    <message>
        <source>must be within 0..1, got %1</source>
        <translation>значение должно быть в пределах 0..1, задано %1</translation>
    </message>
    <message>
        <source>a principal moment must not be negative, got %1</source>
        <translation>осевой момент инерции не может быть отрицательным, задано %1</translation>
    </message>
    <message>
        <source>the inertia tensor is not positive semi-definite (eigenvalues %1)</source>
        <translation>тензор инерции не является положительно полуопределённым (собственные значения %1)</translation>
    </message>
    <message>
        <source>%1 = %2 exceeds the sum of the other two principal moments (triangle inequality): no real body has it, lumped published models do</source>
        <translation>%1 = %2 больше суммы двух других осевых моментов инерции (нарушено неравенство треугольника): у реального тела так не бывает, в упрощённых опубликованных моделях — встречается</translation>
    </message>
    <message>
        <source>a link needs a non-empty name</source>
        <translation>у звена должно быть непустое имя</translation>
    </message>
    <message>
        <source>give either &apos;dh&apos; or &apos;origin&apos;/&apos;axis&apos;, not both</source>
        <translation>задайте либо &apos;dh&apos;, либо &apos;origin&apos;/&apos;axis&apos;, но не то и другое сразу</translation>
    </message>
    <message>
        <source>a joint without &apos;dh&apos; needs an &apos;axis&apos;</source>
        <translation>сочленению без &apos;dh&apos; нужна ось &apos;axis&apos;</translation>
    </message>
    <message>
        <source>the axis must not be the zero vector</source>
        <translation>ось не может быть нулевым вектором</translation>
    </message>
    <message>
        <source>lower (%1) is above upper (%2)</source>
        <translation>нижний предел (%1) больше верхнего (%2)</translation>
    </message>
    <message>
        <source>expected a number c or a pair [c_pos, c_neg] (the magnitudes while q̇ &gt; 0 and while q̇ &lt; 0), got %1 numbers</source>
        <translation>ожидалось число c или пара [c_pos, c_neg] (модули при q̇ &gt; 0 и при q̇ &lt; 0), задано чисел: %1</translation>
    </message>
    <message>
        <source>missing: expected %1 joint values</source>
        <translation>не задано (ожидалось значений по сочленениям: %1)</translation>
    </message>
    <message>
        <source>the step (%1 s) is longer than the duration (%2 s)</source>
        <translation>шаг (%1 с) больше длительности (%2 с)</translation>
    </message>
    <message>
        <source>needs at least 2 points, got %1</source>
        <translation>нужны хотя бы 2 точки, задано: %1</translation>
    </message>
    <message>
        <source>times must increase (%1 after %2)</source>
        <translation>моменты времени должны возрастать (%1 после %2)</translation>
    </message>
    <message>
        <source>needs at least 2 times, got %1</source>
        <translation>нужны хотя бы 2 момента времени, задано: %1</translation>
    </message>
    <message>
        <source>expected %1 rows (one per time), got %2</source>
        <translation>ожидалось строк: %1 (по одной на момент времени), задано: %2</translation>
    </message>
    <message>
        <source>gains must not be negative</source>
        <translation>коэффициенты усиления не могут быть отрицательными</translation>
    </message>
    <message>
        <source>the manipulator has no links</source>
        <translation>у манипулятора нет звеньев</translation>
    </message>
    <message>
        <source>duplicate link name %1 (also links[%2])</source>
        <translation>имя звена %1 повторяется (оно же у links[%2])</translation>
    </message>
    <message>
        <source>an environment object needs a non-empty name</source>
        <translation>у объекта рабочей среды должно быть непустое имя</translation>
    </message>
    <message>
        <source>duplicate object name %1 (also environment[%2])</source>
        <translation>имя объекта %1 повторяется (оно же у environment[%2])</translation>
    </message>
    <message>
        <source>%1 is also the name of manipulator.links[%2]: objects and links need different names</source>
        <translation>%1 — это и имя звена manipulator.links[%2]: имена объектов и звеньев должны различаться</translation>
    </message>
    <message>
        <source>no link or environment object named %1</source>
        <translation>нет звена или объекта рабочей среды с именем %1</translation>
    </message>
    <message>
        <source>a pair needs at least one link (objects never collide with each other here)</source>
        <translation>в паре нужно хотя бы одно звено (столкновения объектов между собой здесь не проверяются)</translation>
    </message>
    <message>
        <source>no link named %1 (links: %2)</source>
        <translation>нет звена с именем %1 (звенья: %2)</translation>
    </message>
    <message>
        <source>no link named %1 (links: none)</source>
        <translation>нет звена с именем %1 (звеньев нет)</translation>
    </message>
    <message>
        <source>ends (%1 s) before it starts (%2 s)</source>
        <translation>заканчивается (%1 с) раньше, чем начинается (%2 с)</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>ожидался объект, задано %1</translation>
    </message>
    <message>
        <source>expected a JSON object, got %1</source>
        <translation>ожидался объект JSON, задано %1</translation>
    </message>
    <message>
        <source>the key %1 is given twice</source>
        <translation>ключ %1 задан дважды</translation>
    </message>
    <message>
        <source>unknown key %1 (allowed here: %2)</source>
        <translation>неизвестный ключ %1 (здесь допустимы: %2)</translation>
    </message>
    <message>
        <source>missing</source>
        <translation>не задано</translation>
    </message>
    <message>
        <source>missing (a number is required)</source>
        <translation>не задано (требуется число)</translation>
    </message>
    <message>
        <source>missing (a string is required)</source>
        <translation>не задано (требуется строка)</translation>
    </message>
    <message>
        <source>missing (a list of %1 numbers is required)</source>
        <translation>не задано (требуется список из %1 чисел)</translation>
    </message>
    <message>
        <source>missing (a list of numbers is required)</source>
        <translation>не задано (требуется список чисел)</translation>
    </message>
    <message>
        <source>missing (a list of rows is required)</source>
        <translation>не задано (требуется список строк таблицы)</translation>
    </message>
    <message>
        <source>missing (required when the mass is not 0; a massless link writes &quot;mass&quot;: 0)</source>
        <translation>не задано (требуется, если масса не равна 0; для звена без массы пишут &quot;mass&quot;: 0)</translation>
    </message>
    <message>
        <source>expected a list, got %1</source>
        <translation>ожидался список, задано %1</translation>
    </message>
    <message>
        <source>expected a list of rows, got %1</source>
        <translation>ожидался список строк таблицы, задано %1</translation>
    </message>
    <message>
        <source>expected a string, got %1</source>
        <translation>ожидалась строка, задано %1</translation>
    </message>
    <message>
        <source>expected a number, got %1 %2</source>
        <translation>ожидалось число, задано %1 %2</translation>
    </message>
    <message>
        <source>expected a list of numbers, got %1</source>
        <translation>ожидался список чисел, задано %1</translation>
    </message>
    <message>
        <source>expected true or false, got %1</source>
        <translation>ожидалось true или false, задано %1</translation>
    </message>
    <message>
        <source>expected a pair of names [&quot;a&quot;, &quot;b&quot;], got %1</source>
        <translation>ожидалась пара имён [&quot;a&quot;, &quot;b&quot;], задано %1</translation>
    </message>
    <message>
        <source>expected a whole number, got %1</source>
        <translation>ожидалось целое число, задано %1</translation>
    </message>
    <message>
        <source>not valid Unicode: a lone surrogate %1 at character %2</source>
        <translation>недопустимый Unicode: одиночный суррогат %1 в символе %2</translation>
    </message>
    <message>
        <source>the number has %1 digits: too large for a float</source>
        <translation>в числе %1 цифр: слишком велико для числа с плавающей точкой</translation>
    </message>
    <message>
        <source>a joint needs &apos;dh&apos;, or &apos;origin&apos; and &apos;axis&apos;</source>
        <translation>для сочленения нужны &apos;dh&apos; либо &apos;origin&apos; и &apos;axis&apos;</translation>
    </message>
    <message>
        <source>expected a number c or a pair [c_pos, c_neg] (the magnitudes while q̇ &gt; 0 and while q̇ &lt; 0), got a list of %1</source>
        <translation>ожидалось число c или пара [c_pos, c_neg] (значения при q̇ &gt; 0 и при q̇ &lt; 0), задан список из %1</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <translation>ожидалось %1, задано %2</translation>
    </message>
    <message>
        <source>version %1 is not supported (this program reads %2)</source>
        <translation>версия %1 не поддерживается (программа читает версии %2)</translation>
    </message>
    <message>
        <source>not valid JSON: %1</source>
        <translation>недопустимый JSON: %1</translation>
    </message>
    <message>
        <source>not a scene: lists or objects nested too deeply</source>
        <translation>это не сцена: слишком глубокая вложенность списков или объектов</translation>
    </message>
    <message>
        <source>not a UTF-8 text file</source>
        <translation>это не текстовый файл UTF-8</translation>
    </message>
    <message>
        <source>not a regular file (a folder, device or pipe cannot be read)</source>
        <translation>это не обычный файл (папку, устройство или канал прочитать нельзя)</translation>
    </message>
    <message>
        <source>the file has %1 bytes, more than the limit of %2</source>
        <translation>размер файла %1 байт, больше предела %2</translation>
    </message>
    <message>
        <source>the file grew past the limit of %1 bytes while being read</source>
        <translation>файл вырос больше предела %1 байт во время чтения</translation>
    </message>
    <message>
        <source>cannot read the file: %1</source>
        <translation>не удаётся прочитать файл: %1</translation>
    </message>
    <message>
        <source>entry %1 of %2 is empty</source>
        <translation>элемент %1 в %2 пуст</translation>
    </message>
    <message>
        <source>entry %1: expected a number, got %2</source>
        <translation>элемент %1: ожидалось число, задано %2</translation>
    </message>
    <message>
        <source>has no &lt;geometry&gt;: left out (line %1)</source>
        <translation>нет &lt;geometry&gt;: не учтено (строка %1)</translation>
    </message>
    <message>
        <source>%1 must be positive, got %2: the shape is left out (line %3)</source>
        <translation>%1 должно быть положительным, задано %2: форма не учтена (строка %3)</translation>
    </message>
    <message>
        <source>scale %1 has a zero: the shape is left out (line %2)</source>
        <translation>в масштабе %1 есть ноль: форма не учтена (строка %2)</translation>
    </message>
    <message>
        <source>mesh %1 not found (looked for %2): the shape is left out; pass the folder that holds the package &apos;%3&apos; (or the package folder itself) in package_dirs (--package-dir) (line %4)</source>
        <translation>полигональная модель %1 не найдена (искали %2): форма не учтена; укажите папку, в которой лежит пакет &apos;%3&apos; (или саму папку пакета), в package_dirs (--package-dir) (строка %4)</translation>
    </message>
    <message>
        <source>mesh %1 not found (looked for %2): the shape is left out; only package://, file:// and plain paths are supported (line %3)</source>
        <translation>полигональная модель %1 не найдена (искали %2): форма не учтена; поддерживаются только package://, file:// и обычные пути (строка %3)</translation>
    </message>
    <message>
        <source>mesh %1 not found (looked for %2): the shape is left out (line %3)</source>
        <translation>полигональная модель %1 не найдена (искали %2): форма не учтена (строка %3)</translation>
    </message>
    <message>
        <source>mesh %1 not found: the shape is left out; pass the folder that holds the package &apos;%2&apos; (or the package folder itself) in package_dirs (--package-dir) (line %3)</source>
        <translation>полигональная модель %1 не найдена: форма не учтена; укажите папку, в которой лежит пакет &apos;%2&apos; (или саму папку пакета), в package_dirs (--package-dir) (строка %3)</translation>
    </message>
    <message>
        <source>mesh %1 not found: the shape is left out; only package://, file:// and plain paths are supported (line %2)</source>
        <translation>полигональная модель %1 не найдена: форма не учтена; поддерживаются только package://, file:// и обычные пути (строка %2)</translation>
    </message>
    <message>
        <source>mesh %1 not found: the shape is left out (line %2)</source>
        <translation>полигональная модель %1 не найдена: форма не учтена (строка %2)</translation>
    </message>
    <message>
        <source>geometry &lt;%1&gt; is not supported: the shape is left out (line %2)</source>
        <translation>геометрия &lt;%1&gt; не поддерживается: форма не учтена (строка %2)</translation>
    </message>
    <message>
        <source>colour %1 outside 0..1: clipped (line %2)</source>
        <translation>цвет %1 вне диапазона 0..1: приведён к нему (строка %2)</translation>
    </message>
    <message>
        <source>no %1 bound: taken as no limit (URDF readers take 0) (line %2)</source>
        <translation>нет границы %1: считается, что предела нет (программы чтения URDF принимают 0) (строка %2)</translation>
    </message>
    <message>
        <source>no lower or upper bound: taken as no limit (URDF readers take 0) (line %1)</source>
        <translation>нет границ lower и upper: считается, что предела нет (программы чтения URDF принимают 0) (строка %1)</translation>
    </message>
    <message>
        <source>negative (%1): taken as no limit (line %2)</source>
        <translation>отрицательное значение (%1): считается, что предела нет (строка %2)</translation>
    </message>
    <message>
        <source>a %1 joint without &lt;limit&gt;: taken as unlimited (line %2)</source>
        <translation>сочленение типа %1 без &lt;limit&gt;: считается неограниченным (строка %2)</translation>
    </message>
    <message>
        <source>%1 &lt;transmission&gt; element(s) ignored (%2): gear ratios and actuators are not read from URDF; set them in the links&apos; drive data</source>
        <translation>не учтены элементы &lt;transmission&gt; (%1: %2): передаточные числа и приводы из URDF не читаются; задайте их в данных приводов звеньев</translation>
    </message>
    <message>
        <source>%1 %2 element(s) in links ignored (not used by this program)</source>
        <translation>не учтены элементы %2 в звеньях (%1): программа их не использует</translation>
    </message>
    <message>
        <source>%1 %2 element(s) in joints ignored (not used by this program)</source>
        <translation>не учтены элементы %2 в сочленениях (%1): программа их не использует</translation>
    </message>
    <message>
        <source>%1 %2 element(s) at the top level ignored (not used by this program)</source>
        <translation>не учтены элементы %2 верхнего уровня (%1): программа их не использует</translation>
    </message>
    <message>
        <source>not positive semi-definite (eigenvalues %1); merged into link &apos;%2&apos;, whose inertia is, so it is kept</source>
        <translation>тензор инерции не положительно полуопределён (собственные значения %1); звено объединено со звеном &apos;%2&apos;, у которого он полуопределён, поэтому оставлено</translation>
    </message>
    <message>
        <source>not positive semi-definite (eigenvalues %1); merged into the base, whose inertia is, so it is kept</source>
        <translation>тензор инерции не положительно полуопределён (собственные значения %1); звено объединено с основанием, у которого он полуопределён, поэтому оставлено</translation>
    </message>
    <message>
        <source>has no &lt;inertial&gt;: taken as massless (mass 0), merged into link &apos;%1&apos;</source>
        <translation>нет &lt;inertial&gt;: звено считается безмассовым (масса 0) и объединено со звеном &apos;%1&apos;</translation>
    </message>
    <message>
        <source>this %1 joint mimics joint &apos;%2&apos; (the mimic relation is not modelled): locked at 0 and merged into link &apos;%3&apos;</source>
        <translation>это сочленение типа %1 повторяет сочленение &apos;%2&apos; (связь mimic не моделируется): зафиксировано в 0 и объединено со звеном &apos;%3&apos;</translation>
    </message>
    <message>
        <source>this %1 joint mimics joint &apos;%2&apos; (the mimic relation is not modelled): locked at 0 and merged into the base (root link &apos;%3&apos;)</source>
        <translation>это сочленение типа %1 повторяет сочленение &apos;%2&apos; (связь mimic не моделируется): зафиксировано в 0 и объединено с основанием (корневое звено &apos;%3&apos;)</translation>
    </message>
    <message>
        <source>this %1 joint is off the chain %2 -&gt; %3: locked at 0 and merged into link &apos;%4&apos;</source>
        <translation>это сочленение типа %1 вне цепи %2 -&gt; %3: зафиксировано в 0 и объединено со звеном &apos;%4&apos;</translation>
    </message>
    <message>
        <source>this %1 joint is off the chain %2 -&gt; %3: locked at 0 and merged into the base (root link &apos;%4&apos;)</source>
        <translation>это сочленение типа %1 вне цепи %2 -&gt; %3: зафиксировано в 0 и объединено с основанием (корневое звено &apos;%4&apos;)</translation>
    </message>
    <message>
        <source>locked at 0, outside its limits [%1, %2]</source>
        <translation>зафиксировано в 0 — вне своих пределов [%1, %2]</translation>
    </message>
    <message>
        <source>asymmetric Coulomb friction [%1, %2] written as its mean %3 (URDF has one friction value)</source>
        <translation>несимметричное кулоново трение [%1, %2] записано как среднее %3 (в URDF одно значение трения)</translation>
    </message>
    <message>
        <source>gear_ratio not exported (URDF has no element for them)</source>
        <translation>gear_ratio не экспортировано (в URDF нет такого элемента)</translation>
    </message>
    <message>
        <source>rotor_inertia not exported (URDF has no element for them)</source>
        <translation>rotor_inertia не экспортировано (в URDF нет такого элемента)</translation>
    </message>
    <message>
        <source>gear_ratio and rotor_inertia not exported (URDF has no element for them)</source>
        <translation>gear_ratio и rotor_inertia не экспортированы (в URDF нет таких элементов)</translation>
    </message>
    <message>
        <source>one-sided limits: the missing bound is written as +-%1 (read back as none)</source>
        <translation>односторонние пределы: недостающая граница записана как ±%1 (при чтении — как отсутствующая)</translation>
    </message>
    <message>
        <source>%1 environment object(s) not exported (a URDF holds the robot only): %2</source>
        <translation>объекты рабочей среды не экспортированы (%1; URDF описывает только робота): %2</translation>
    </message>
    <message>
        <source>the scene has no environment objects and no link shapes: contacts were not checked</source>
        <translation>в сцене нет объектов рабочей среды и форм звеньев: контакты не проверялись</translation>
    </message>
    <message>
        <source>contact %1 – %2 first at t = %3 s</source>
        <translation>контакт %1 – %2 впервые при t = %3 с</translation>
    </message>
    <message>
        <source>the motion leaves the limits of joint %1 (%2) at t = %3 s</source>
        <translation>движение выходит за пределы сочленения %1 (%2) при t = %3 с</translation>
    </message>
    <message>
        <source>joint %1 exceeds its drive&apos;s velocity limit at t = %2 s</source>
        <translation>сочленение %1 превышает предельную скорость своего привода при t = %2 с</translation>
    </message>
    <message>
        <source>the simulation stopped on contact at t = %1 s</source>
        <translation>моделирование остановлено контактом при t = %1 с</translation>
    </message>
    <message>
        <source>links without shapes were given default capsules along their segments: %1</source>
        <translation>звеньям без форм даны капсулы по умолчанию вдоль их отрезков: %1</translation>
    </message>
    <message>
        <source>links with no geometry at all (not checked): %1</source>
        <translation>звенья без какой-либо геометрии (не проверялись): %1</translation>
    </message>
    <message>
        <source>null</source>
        <translation>значение null</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>значение типа «объект»</translation>
    </message>
    <message>
        <source>a list</source>
        <translation>значение типа «список»</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>значение типа «строка»</translation>
    </message>
    <message>
        <source>true/false</source>
        <translation>логическое значение</translation>
    </message>
</context>
<context>
    <name>VariantsModel</name>
    <message>
        <source>variant</source>
        <translation>вариант</translation>
    </message>
    <message>
        <source>status</source>
        <translation>состояние</translation>
    </message>
</context>
<context>
    <name>VaryEntries</name>
    <message>
        <source>Vary in Study…</source>
        <translation>Варьировать в исследовании…</translation>
    </message>
    <message>
        <source>Vary %1 in the Study panel</source>
        <translation>Варьировать %1 на панели «Исследование»</translation>
    </message>
    <message>
        <source>Vary in Study</source>
        <translation>Варьировать в исследовании</translation>
    </message>
    <message>
        <source>%1 (now %2)</source>
        <translation>%1 (сейчас %2)</translation>
    </message>
</context>
<context>
    <name>Viewport3D</name>
    <message>
        <source>3D view</source>
        <translation>Трёхмерный вид</translation>
    </message>
    <message>
        <source>OpenGL view unavailable: %1</source>
        <translation>Вид OpenGL недоступен: %1</translation>
    </message>
    <message>
        <source>The 3D view needs OpenGL, which this display does not provide
(Qt platform “%1”).

Run the application on a desktop, or under Xvfb with Mesa
(QT_QPA_PLATFORM=xcb xvfb-run …), to see the scene.</source>
        <translation>Для трёхмерного вида нужен OpenGL, а этот дисплей его не предоставляет
(платформа Qt «%1»).

Чтобы увидеть сцену, запустите программу на рабочем столе или под Xvfb с Mesa
(QT_QPA_PLATFORM=xcb xvfb-run …).</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Вписать</translation>
    </message>
    <message>
        <source>Fit the scene in the view</source>
        <translation>Вписать сцену в окно</translation>
    </message>
    <message>
        <source>Front</source>
        <translation>Спереди</translation>
    </message>
    <message>
        <source>View from the front (−y)</source>
        <translation>Вид спереди (−y)</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Сбоку</translation>
    </message>
    <message>
        <source>View from the side (+x)</source>
        <translation>Вид сбоку (+x)</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Сверху</translation>
    </message>
    <message>
        <source>View from above</source>
        <translation>Вид сверху</translation>
    </message>
    <message>
        <source>Iso</source>
        <translation>Изометрия</translation>
    </message>
    <message>
        <source>Isometric view</source>
        <translation>Изометрический вид</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Оси</translation>
    </message>
    <message>
        <source>Show the joint axes</source>
        <translation>Показывать оси сочленений</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Системы координат</translation>
    </message>
    <message>
        <source>Show the link frames (x red, y green, z blue)</source>
        <translation>Показывать системы координат звеньев (x — красная, y — зелёная, z — синяя)</translation>
    </message>
    <message>
        <source>Loads</source>
        <translation>Нагрузки</translation>
    </message>
    <message>
        <source>Show the loads (forces and moments)</source>
        <translation>Показывать нагрузки (силы и моменты)</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Сетка</translation>
    </message>
    <message>
        <source>Show the ground grid</source>
        <translation>Показывать сетку основания</translation>
    </message>
    <message>
        <source>Collision</source>
        <translation>Столкновения</translation>
    </message>
    <message>
        <source>Draw the collision shapes (what the collision checks see) instead of the links&apos; visual shapes</source>
        <translation>Показывать формы для проверки столкновений вместо визуальных форм звеньев</translation>
    </message>
    <message>
        <source>The scene has errors: the manipulator is not drawn (see the property editor).</source>
        <translation>В сцене есть ошибки: манипулятор не отображается (см. редактор свойств).</translation>
    </message>
    <message>
        <source>Preparing the 3D view…</source>
        <translation>Подготовка трёхмерного вида…</translation>
    </message>
    <message>
        <source>shape %1 (%2): %3</source>
        <translation>форма %1 (%2): %3</translation>
    </message>
    <message numerus="yes">
        <source>Reading %n mesh file(s)…</source>
        <translation>
            <numerusform>Чтение %n файла полигональной модели…</numerusform>
            <numerusform>Чтение %n файлов полигональных моделей…</numerusform>
            <numerusform>Чтение %n файлов полигональных моделей…</numerusform>
        </translation>
    </message>
</context>
</TS>
