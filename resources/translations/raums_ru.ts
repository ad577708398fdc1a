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
</context>
<context>
    <name>Application</name>
    <message>
        <source>Internal error: %1 (details on the console)</source>
        <translation>Внутренняя ошибка: %1 (подробности — в консоли)</translation>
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
</context>
</TS>
