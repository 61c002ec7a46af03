<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>Assignment</name>
    <message>
        <location filename="../app/grading/assignment.cpp" line="+48"/>
        <source>an empty list</source>
        <translation>eine leere Liste</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>a list of %1</source>
        <translation>eine Liste mit %1 Einträgen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>expected a number from %1 to %2, got %3</source>
        <translation>erwartet: eine Zahl von %1 bis %2, erhalten: %3</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>expected an integer from %1 to %2, got %3</source>
        <translation>erwartet: eine ganze Zahl von %1 bis %2, erhalten: %3</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>expected one of %1, got %2</source>
        <translation>erwartet: eines von %1, erhalten: %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>unknown key (expected one of %1)</source>
        <translation>unbekannter Schlüssel (erwartet: einer von %1)</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+268"/>
        <source>the text holds a lone surrogate escape (such as \ud800), which is no character</source>
        <translation>der Text enthält ein einzelnes Surrogat-Escape (wie \ud800), das kein Zeichen ist</translation>
    </message>
    <message>
        <location line="-254"/>
        <location line="+86"/>
        <location line="+85"/>
        <location line="+98"/>
        <source>expected an object, got </source>
        <translation>erwartet: ein Objekt, erhalten: </translation>
    </message>
    <message>
        <location line="-264"/>
        <source>expected preset:NAME, a world file or {&quot;random&quot;: {...}}, got %1</source>
        <translation>erwartet: preset:NAME, eine Weltdatei oder {&quot;random&quot;: {...}}, erhalten: %1</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>missing (the world&apos;s seed)</source>
        <translation>fehlt (der Seed der Welt)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>give seed or seeds, not both</source>
        <translation>seed oder seeds angeben, nicht beides</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>expected a count or a list of 1 to 1000 seeds, got %1</source>
        <translation>erwartet: eine Anzahl oder eine Liste von 1 bis 1000 Seeds, erhalten: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the seed %1 is listed twice</source>
        <translation>der Seed %1 steht zweimal in der Liste</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>give gamma beside parameters: the planner and the agent share it</source>
        <translation>gamma neben parameters angeben: Planer und Agent teilen es</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected a number, a string or true/false, got </source>
        <translation>erwartet: eine Zahl, ein Text oder true/false, erhalten: </translation>
    </message>
    <message>
        <location line="+10"/>
        <source>missing (one of %1)</source>
        <translation>fehlt (eines von %1)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>not a key of a %1 test (its keys: %2)</source>
        <translation>kein Schlüssel eines %1-Tests (seine Schlüssel: %2)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>expected a number above 0, got %1</source>
        <translation>erwartet: eine Zahl über 0, erhalten: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>missing</source>
        <translation>fehlt</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>missing (the planner&apos;s discount, 0 to 1)</source>
        <translation>fehlt (der Diskontfaktor des Planers, 0 bis 1)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>give steps or episodes, not both</source>
        <translation>steps oder episodes angeben, nicht beides</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 has no terminal cell and no dead end, so an episode never ends; use steps</source>
        <translation>%1 hat keine Endzelle und keine Sackgasse, eine Episode endet also nie; steps verwenden</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>below min_return (%1): no return could pass</source>
        <translation>unter min_return (%1): kein Ertrag könnte bestehen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>a learning test needs path &quot;optimal&quot;, min_return or max_return</source>
        <translation>ein learning-Test braucht path &quot;optimal&quot;, min_return oder max_return</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>expected a number or &quot;optimal&quot;, got %1</source>
        <translation>erwartet: eine Zahl oder &quot;optimal&quot;, erhalten: %1</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>expected a JSON object</source>
        <translation>erwartet: ein JSON-Objekt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the key &quot;%1&quot; appears twice</source>
        <translation>der Schlüssel &quot;%1&quot; kommt zweimal vor</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>expected &quot;crawlerlab-assignment-1&quot;, got %1</source>
        <translation>erwartet: &quot;crawlerlab-assignment-1&quot;, erhalten: %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>expected a list of 1 to %1 tests, got %2</source>
        <translation>erwartet: eine Liste von 1 bis %1 Tests, erhalten: %2</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>expected the test&apos;s name, got %1</source>
        <translation>erwartet: der Name des Tests, erhalten: %1</translation>
    </message>
    <message>
        <location line="-286"/>
        <source>the name holds a control or formatting character (U+%1)</source>
        <translation>der Name enthält ein Steuer- oder Formatierungszeichen (U+%1)</translation>
    </message>
    <message>
        <location line="+293"/>
        <source>the summary CSV has a column of this name already; choose another</source>
        <translation>die Übersichts-CSV hat schon eine Spalte dieses Namens; wähle einen anderen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>another test has this name; each needs its own</source>
        <translation>ein anderer Test hat diesen Namen; jeder braucht einen eigenen</translation>
    </message>
</context>
<context>
    <name>AtomicSave</name>
    <message>
        <location filename="../sdk/atomic_save.cpp" line="+102"/>
        <source>it is a named pipe that no program reads from (waited %1 s)</source>
        <translation>es ist eine benannte Pipe, aus der kein Programm liest (%1 s gewartet)</translation>
    </message>
</context>
<context>
    <name>CrawlerLabCli</name>
    <message>
        <location filename="../app/cli/arguments.cpp" line="+37"/>
        <source>option --%1 needs a value</source>
        <translation>Option --%1 braucht einen Wert</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>--%1: the value is empty (an empty file name?)</source>
        <translation>--%1: der Wert ist leer (ein leerer Dateiname?)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unknown option --%1</source>
        <translation>unbekannte Option --%1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>--%1: expected a number, got &quot;%2&quot;</source>
        <translation>--%1: erwartet: eine Zahl, erhalten: „%2“</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+12"/>
        <source>--%1: %2 is out of range [%3, %4]</source>
        <translation>--%1: %2 liegt außerhalb des Bereichs [%3, %4]</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>--%1: expected a whole number, got &quot;%2&quot;</source>
        <translation>--%1: erwartet: eine ganze Zahl, erhalten: „%2“</translation>
    </message>
    <message>
        <location filename="../app/cli/experiment_command.cpp" line="+38"/>
        <source>--size: expected WxH between 200x150 and 10000x10000, got &quot;%1&quot;</source>
        <translation>--size: erwartet: BxH zwischen 200x150 und 10000x10000, erhalten: „%1“</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>expected exactly one experiment FILE (*.experiment.json)</source>
        <translation>erwartet: genau eine Experiment-DATEI (*.experiment.json)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>--out DIR is required: the folder the CSVs and charts go to</source>
        <translation>--out VERZ ist nötig: der Ordner für die CSV-Dateien und Diagramme</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>--out -: the results are a folder of CSV, JSON and chart files, not one output; give a folder</source>
        <translation>--out -: die Ergebnisse sind ein Ordner mit CSV-, JSON- und Diagrammdateien, keine einzelne Ausgabe; geben Sie einen Ordner an</translation>
    </message>
    <message>
        <location line="+40"/>
        <location line="+2"/>
        <location filename="../app/cli/plugin_supervisor.cpp" line="+93"/>
        <location filename="../app/cli/solve_command.cpp" line="+59"/>
        <location line="+4"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: the run stopped: %2</source>
        <translation>%1: der Lauf wurde angehalten: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, seed %2</source>
        <translation>%1, Seed %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: all %2 runs stopped (see above); nothing was written</source>
        <translation>%1: alle %2 Läufe wurden angehalten (siehe oben); nichts wurde geschrieben</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>crawlerlab-cli experiment: %1 of %2 runs stopped (see above) and are left out of the summary
</source>
        <translation>crawlerlab-cli experiment: %1 von %2 Läufen wurden angehalten (siehe oben) und fehlen in der Zusammenfassung
</translation>
    </message>
    <message>
        <location filename="../app/cli/learn_command.cpp" line="+44"/>
        <source>expected exactly one WORLD (a file, preset:NAME or crawler:NAME)</source>
        <translation>erwartet: genau eine WELT (eine Datei, preset:NAME oder crawler:NAME)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>give --steps or --episodes, not both</source>
        <translation>--steps oder --episodes angeben, nicht beides</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>--csv - and --json: only one of them can be standard output</source>
        <translation>--csv - und --json: nur eines von beiden kann die Standardausgabe sein</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>--episodes: %1 has no terminal cell and no dead end, so an episode never ends; use --steps N</source>
        <translation>--episodes: %1 hat keine Endzelle und keine Sackgasse, eine Episode endet also nie; nimm --steps N</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>the run stopped: %1</source>
        <translation>der Lauf wurde angehalten: %1</translation>
    </message>
    <message>
        <location filename="../app/cli/plugin_setup.cpp" line="+30"/>
        <source>--set: expected key=value, got &quot;%1&quot;</source>
        <translation>--set: erwartet: schlüssel=wert, erhalten: „%1“</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>--set: %1 is given twice</source>
        <translation>--set: %1 ist doppelt angegeben</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>--set: %1 is given by --%1 too; give it once</source>
        <translation>--set: %1 ist auch mit --%1 angegeben; nur einmal angeben</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+29"/>
        <source>--algorithm %1: %2</source>
        <translation>--algorithm %1: %2</translation>
    </message>
    <message>
        <location line="-24"/>
        <source>--algorithm: the plugin &quot;%1&quot; did not load: %2</source>
        <translation>--algorithm: das Plugin „%1“ wurde nicht geladen: %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>--algorithm: unknown algorithm &quot;%1&quot; (loaded: %2; see crawlerlab-cli plugins)</source>
        <translation>--algorithm: unbekannter Algorithmus „%1“ (geladen: %2; siehe crawlerlab-cli plugins)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>--%1: the algorithm %2 has no parameter %1</source>
        <translation>--%1: der Algorithmus %2 hat keinen Parameter %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1: the environment has no model to show</source>
        <translation>%1: die Umgebung hat kein Modell, das sich zeigen ließe</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: unknown crawler (the kinematic crawler: crawler:carpet, table, snow or cs188; a reward table: crawler:flat, rough or crawler:PRESET)</source>
        <translation>%1: unbekannter Crawler (der kinematische Crawler: crawler:carpet, table, snow oder cs188; eine Belohnungstabelle: crawler:flat, rough oder crawler:PRESET)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>the %1 environment plugin is not loaded (see crawlerlab-cli plugins)</source>
        <translation>das Umgebungs-Plugin %1 ist nicht geladen (siehe crawlerlab-cli plugins)</translation>
    </message>
    <message>
        <location filename="../app/cli/plugins_command.cpp" line="+20"/>
        <source>plugins takes no arguments</source>
        <translation>plugins nimmt keine Argumente</translation>
    </message>
    <message>
        <location filename="../app/cli/render_command.cpp" line="+40"/>
        <source>--size: expected WxH between 64x48 and 8192x8192, got &quot;%1&quot;</source>
        <translation>--size: erwartet: BxH zwischen 64x48 und 8192x8192, erhalten: „%1“</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location filename="../app/cli/robot_command.cpp" line="+270"/>
        <source>cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <location filename="../app/cli/render_command.cpp" line="+74"/>
        <source>--frames: %1: %2</source>
        <translation>--frames: %1: %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>expected exactly one WORLD, e.g. crawler:carpet</source>
        <translation>erwartet: genau eine WELT, z. B. crawler:carpet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>give --frames DIR and/or --sheet FILE</source>
        <translation>--frames VERZ und/oder --sheet DATEI angeben</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>--frames -: the frames are a folder of PNG files, not one output; give a folder</source>
        <translation>--frames -: die Bilder sind ein Ordner mit PNG-Dateien, keine einzelne Ausgabe; geben Sie einen Ordner an</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>--sheet %1: give a .png, .svg or .pdf file</source>
        <translation>--sheet %1: bitte eine .png-, .svg- oder .pdf-Datei angeben</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>--frames: %1 steps of %2 frames are %3 frames, more than the %4 it writes at most; give fewer --steps or --frames-per-step</source>
        <translation>--frames: %1 Schritte zu %2 Bildern sind %3 Bilder, mehr als die höchstens %4, die es schreibt; weniger --steps oder --frames-per-step angeben</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1 has no robot to draw (try crawler:carpet, table, snow or cs188)</source>
        <translation>%1 hat keinen Roboter zum Zeichnen (crawler:carpet, table, snow oder cs188 versuchen)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: the greedy policy has no cycle</source>
        <translation>%1: die gierige Strategie hat keinen Zyklus</translation>
    </message>
    <message>
        <location filename="../app/cli/robot_table_file.cpp" line="+34"/>
        <source>put %1: %2</source>
        <translation>put %1: %2</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>expected a JSON object, as get --out writes</source>
        <translation>erwartet: ein JSON-Objekt, wie get --out es schreibt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the key appears twice</source>
        <translation>%1: der Schlüssel kommt zweimal vor</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: unknown key (expected %2)</source>
        <translation>%1: unbekannter Schlüssel (erwartet: %2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: expected a whole number from 1 to 255</source>
        <translation>%1: erwartet: eine ganze Zahl von 1 bis 255</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1: %2 elements, the file&apos;s %3x%4 grid has %5</source>
        <translation>%1: %2 Elemente, das %3x%4-Gitter der Datei hat %5</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1: expected a whole number from 0 to 65535</source>
        <translation>%1: erwartet wird eine ganze Zahl von 0 bis 65535</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the file has no %2</source>
        <translation>%1: die Datei hat keine %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: %2 is not the checksum of the %3 (%4): they changed after get; remove the key to put them as they are</source>
        <translation>%1: %2 ist nicht die Prüfsumme der %3 (%4): sie wurden nach get geändert; entfernen Sie den Schlüssel, um sie so zu übertragen, wie sie sind</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>put %1: the file is for a %2x%3 grid, the robot has %4x%5</source>
        <translation>put %1: die Datei ist für ein %2x%3-Raster, der Roboter hat %4x%5</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>put %1: %2: the file has %3 elements, the robot&apos;s %4x%5 grid %6</source>
        <translation>put %1: %2: die Datei hat %3 Elemente, das %4x%5-Raster des Roboters %6</translation>
    </message>
    <message>
        <location filename="../app/cli/robot_command.cpp" line="-133"/>
        <source>%1 wants a number in [0, 1], got &quot;%2&quot;</source>
        <translation>%1 braucht eine Zahl in [0, 1], erhalten: „%2“</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>gamma must be below 1 on the robot (at most 0.99997), got &quot;%1&quot;: at 1 its values grow without bound</source>
        <translation>gamma muss auf dem Roboter unter 1 liegen (höchstens 0,99997), angegeben „%1“: bei 1 wachsen seine Werte ohne Grenze</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>exploration is counter or epsilon-greedy</source>
        <translation>exploration ist counter oder epsilon-greedy</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>seed wants a whole number from 0 to 4294967295</source>
        <translation>seed verlangt eine ganze Zahl von 0 bis 4294967295</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>set wants a name and a value</source>
        <translation>set braucht einen Namen und einen Wert</translation>
    </message>
    <message>
        <location line="-63"/>
        <source>algorithm is value-iteration (vi, 0) or qlearning (q, 1)</source>
        <translation>algorithm ist value-iteration (vi, 0) oder qlearning (q, 1)</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>set: unknown parameter &quot;%1&quot; (gamma, epsilon, alpha, algorithm, exploration or seed)</source>
        <translation>set: unbekannter Parameter „%1“ (gamma, epsilon, alpha, algorithm, exploration oder seed)</translation>
    </message>
    <message>
        <location line="+226"/>
        <source>%1: unexpected argument &quot;%2&quot;
%3</source>
        <translation>%1: unerwartetes Argument „%2“
%3</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>put wants a file (as written by get --out)</source>
        <translation>put braucht eine Datei (wie von get --out geschrieben)</translation>
    </message>
    <message>
        <location filename="../app/cli/robot_table_file.cpp" line="-61"/>
        <source>the file has no rewards or values</source>
        <translation>die Datei hat weder Belohnungen noch Werte</translation>
    </message>
    <message>
        <location filename="../app/cli/robot_command.cpp" line="-60"/>
        <location line="+32"/>
        <source>unknown robot command &quot;%1&quot;
%2</source>
        <translation>unbekannter Roboterbefehl „%1“
%2</translation>
    </message>
    <message>
        <location filename="../app/cli/solve_command.cpp" line="-32"/>
        <source>--sweep: expected sync or inplace, got &quot;%1&quot;</source>
        <translation>--sweep: erwartet: sync oder inplace, erhalten: „%1“</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>the key appears twice</source>
        <translation>der Schlüssel kommt zweimal vor</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>expected %1 rows, got %2</source>
        <translation>erwartet: %1 Zeilen, erhalten: %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected %1 columns</source>
        <translation>erwartet: %1 Spalten</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>null, but cell (%1,%2) has actions (%3): name one</source>
        <translation>null, aber Zelle (%1,%2) hat Aktionen (%3): nenne eine</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>expected up, down, left, right or null</source>
        <translation>erwartet: up, down, left, right oder null</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 is not available in cell (%2,%3) (available: %4)</source>
        <translation>%1 ist in Zelle (%2,%3) nicht verfügbar (verfügbar: %4)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>expected exactly one WORLD (a file or preset:NAME)</source>
        <translation>erwartet: genau eine WELT (eine Datei oder preset:NAME)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>--policy belongs to evaluate</source>
        <translation>--policy gehört zu evaluate</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the WORLD and --policy cannot both be - (standard input holds one file)</source>
        <translation>WORLD und --policy können nicht beide - sein (die Standardeingabe enthält eine Datei)</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>crawlerlab-cli: the values left the float range (±3.4e38) after sweep %1: scale the rewards down
</source>
        <translation>crawlerlab-cli: die Werte haben nach Durchlauf %1 den Float-Bereich (±3,4e38) verlassen: verkleinern Sie die Belohnungen
</translation>
    </message>
    <message>
        <location filename="../app/cli/tabulate_command.cpp" line="+21"/>
        <source>expected exactly one WORLD, e.g. crawler:snow</source>
        <translation>erwartet: genau eine WELT, z. B. crawler:snow</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>--out FILE is required (a *.world.json)</source>
        <translation>--out DATEI ist nötig (eine *.world.json)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 has no model to tabulate</source>
        <translation>%1 hat kein Modell zum Tabellieren</translation>
    </message>
    <message>
        <location filename="../app/cli/command_table.cpp" line="+16"/>
        <source>WORLD [--gamma G] [--sweep sync|inplace] [--theta T] [--max-sweeps N] [--json]</source>
        <translation>WELT [--gamma G] [--sweep sync|inplace] [--theta T] [--max-sweeps N] [--json]</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>WORLD [--policy random|FILE] [--gamma G] [--sweep sync|inplace] [--theta T]
[--max-sweeps N] [--json]</source>
        <translation>WELT [--policy random|DATEI] [--gamma G] [--sweep sync|inplace] [--theta T]
[--max-sweeps N] [--json]</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>WORLD|crawler[:PRESET] [--algorithm ID|PLUGIN-FILE]
[--steps N | --episodes N] [--epsilon E] [--alpha A] [--gamma G] [--seed S]
[--set KEY=VALUE,...] [--csv FILE] [--window W] [--json] [--quiet]</source>
        <translation>WELT|crawler[:PRESET] [--algorithm ID|PLUGIN-DATEI]
[--steps N | --episodes N] [--epsilon E] [--alpha A] [--gamma G] [--seed S]
[--set SCHLÜSSEL=WERT,...] [--csv DATEI] [--window W] [--json] [--quiet]</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>[--json]</source>
        <translation>[--json]</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>crawler:SURFACE --frames DIR [--sheet FILE] [--steps N] [--gamma G]
[--frames-per-step K] [--size WxH] [--seed S]</source>
        <translation>crawler:UNTERGRUND --frames VERZ [--sheet DATEI] [--steps N] [--gamma G]
[--frames-per-step K] [--size BxH] [--seed S]</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>WORLD --out FILE</source>
        <translation>WELT --out DATEI</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FILE --out DIR [--threads N] [--size WxH] [--quiet]</source>
        <translation>DATEI --out VERZ [--threads N] [--size BxH] [--quiet]</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>--port P [--baud B] [--retries N] [--timeout MS] [--json] COMMAND
COMMAND: hello, status, start, stop, get [--out FILE], put FILE,
set gamma|epsilon|alpha|algorithm|exploration|seed VALUE, counter,
reset-counter, monitor [--seconds N], servos
or: flash --programmer ID [--port P] [--robot prototype|lab] [--grid 5x5|10x10]
[--image FILE.hex] [--no-fuses]</source>
        <translation>--port P [--baud B] [--retries N] [--timeout MS] [--json] BEFEHL
BEFEHL: hello, status, start, stop, get [--out DATEI], put DATEI,
set gamma|epsilon|alpha|algorithm|exploration|seed WERT, counter,
reset-counter, monitor [--seconds N], servos
oder: flash --programmer ID [--port P] [--robot prototype|lab] [--grid 5x5|10x10]
[--image DATEI.hex] [--no-fuses]</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>ASSIGNMENT --algorithm FILE | --submissions DIR [--summary FILE]
[--json] [--junit FILE]</source>
        <translation>AUFGABE --algorithm DATEI | --submissions ORDNER [--summary DATEI]
[--json] [--junit DATEI]</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>crawler:carpet, table, snow and cs188 are the kinematic crawler; crawler:flat and rough its reward table.
WORLD is a *.world.json file or preset:NAME (flat, rough, sutton-3.5, sutton-4.1, cliff, windy,
aima-4x3, frozenlake-4x4, frozenlake-8x8).
--language de|en, anywhere on the line, chooses the language (default: the system&apos;s).
crawlerlab-cli COMMAND --help shows one command&apos;s usage; crawlerlab-cli --version the version.
</source>
        <translation>crawler:carpet, table, snow und cs188 sind der kinematische Crawler; crawler:flat und rough seine Belohnungstabelle.
WELT ist eine *.world.json-Datei oder preset:NAME (flat, rough, sutton-3.5, sutton-4.1, cliff, windy,
aima-4x3, frozenlake-4x4, frozenlake-8x8).
--language de|en, an beliebiger Stelle der Zeile, wählt die Sprache (Vorgabe: die des Systems).
crawlerlab-cli BEFEHL --help zeigt den Aufruf eines Befehls, crawlerlab-cli --version die Version.
</translation>
    </message>
    <message>
        <location line="+36"/>
        <location line="+8"/>
        <source>usage:</source>
        <translation>Aufruf:</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>crawlerlab-cli: unknown command &quot;%1&quot; (expected %2)
</source>
        <translation>crawlerlab-cli: unbekannter Befehl „%1“ (erwartet: %2)
</translation>
    </message>
    <message>
        <location filename="../app/cli/main.cpp" line="+159"/>
        <source>crawlerlab-cli: --language needs a language, e.g. --language de
</source>
        <translation>crawlerlab-cli: --language braucht eine Sprache, z. B. --language de
</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>crawlerlab-cli: argument %1 (%2) is not UTF-8 text: CrawlerLab reads file names as UTF-8; rename the file
</source>
        <translation>crawlerlab-cli: Argument %1 (%2) ist kein UTF-8-Text: CrawlerLab liest Dateinamen als UTF-8; benennen Sie die Datei um
</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>crawlerlab-cli: CRAWLERLAB_PLUGIN_TIMEOUT=%1: expected a whole number of seconds from 1 to 86400
</source>
        <translation>crawlerlab-cli: CRAWLERLAB_PLUGIN_TIMEOUT=%1: erwartet wird eine ganze Zahl von Sekunden von 1 bis 86400
</translation>
    </message>
    <message>
        <location filename="../app/cli/grade_command.cpp" line="+56"/>
        <source>is a folder</source>
        <translation>ist ein Ordner</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the folder %1 does not exist</source>
        <translation>der Ordner %1 existiert nicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the folder %1 is not writable</source>
        <translation>in den Ordner %1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the file is not writable</source>
        <translation>in die Datei kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>expected exactly one ASSIGNMENT file</source>
        <translation>erwartet: genau eine AUFGABE-Datei</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>give --algorithm FILE or --submissions DIR (one of them)</source>
        <translation>--algorithm DATEI oder --submissions ORDNER angeben (eines von beiden)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>--summary needs --submissions DIR</source>
        <translation>--summary braucht --submissions ORDNER</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>--junit - and --summary -: only one of them can be standard output</source>
        <translation>--junit - und --summary -: nur eines von beiden kann die Standardausgabe sein</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>--algorithm %1: is a folder; give the agent file, or the folder as --submissions</source>
        <translation>--algorithm %1: ist ein Ordner; die Agentendatei angeben oder den Ordner als --submissions</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>--algorithm %1: not a regular file (a pipe, a device or a socket)</source>
        <translation>--algorithm %1: keine reguläre Datei (eine Pipe, ein Gerät oder ein Socket)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>--algorithm %1: no such file</source>
        <translation>--algorithm %1: keine solche Datei</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>--submissions %1: not a folder</source>
        <translation>--submissions %1: kein Ordner</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>--submissions %1: no agent files (.py, .so) or student folders in it</source>
        <translation>--submissions %1: enthält keine Agentendateien (.py, .so) und keine Ordner von Studierenden</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>crawlerlab-cli grade: warning: the agents run without namespaces of their own (%1), so an agent can signal the grader</source>
        <translation>crawlerlab-cli grade: Warnung: die Agenten laufen ohne eigene Namensräume (%1), ein Agent kann also dem Bewerter Signale senden</translation>
    </message>
    <message>
        <location filename="../app/cli/robot_flash.cpp" line="+55"/>
        <source>--image %1: %2</source>
        <translation>--image %1: %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 is not an image for the %2 robot&apos;s %3 (%4 KB of flash, %5 interrupt vectors): it has %6 bytes and %7 vectors%8</source>
        <translation>%1 ist kein Abbild für den %3 des Roboters %2 (%4 KB Flash, %5 Interruptvektoren): es hat %6 Bytes und %7 Vektoren%8</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>, as the %1&apos;s; give --robot %2</source>
        <translation>, wie der %1; geben Sie --robot %2 an</translation>
    </message>
    <message>
        <location line="+68"/>
        <source>--robot %1: wants prototype or lab</source>
        <translation>--robot %1: erwartet prototype oder lab</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>--grid %1: images are built for 5x5 and 10x10; give another one with --image</source>
        <translation>--grid %1: Images gibt es für 5x5 und 10x10; ein anderes mit --image angeben</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>--image and --grid: give one of them</source>
        <translation>--image und --grid: nur eines von beiden angeben</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>--image %1: is a folder, not an image</source>
        <translation>--image %1: ist ein Ordner, kein Abbild</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>--image %1: no such file</source>
        <translation>--image %1: keine solche Datei</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no firmware image %1.hex is installed beside %2 (the package installs it into /usr/lib/crawlerlab/firmware); give one with --image</source>
        <translation>kein Firmware-Image %1.hex neben %2 installiert (das Paket installiert es nach /usr/lib/crawlerlab/firmware); eines mit --image angeben</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>avrdude is not installed: it writes the image (apt-get install avrdude)</source>
        <translation>avrdude ist nicht installiert: es schreibt das Image (apt-get install avrdude)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>cannot start %1: %2</source>
        <translation>%1 lässt sich nicht starten: %2</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>the port %1 is gone (unplugged?) while avrdude was writing: avrdude is stopped; the chip may hold part of the image, flash it again</source>
        <translation>der Anschluss %1 ist verschwunden (abgezogen?), während avrdude schrieb: avrdude wurde beendet; der Chip enthält vielleicht nur einen Teil des Abbilds, flashen Sie ihn erneut</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>avrdude has said nothing for %1 s (the programmer does not answer): it is stopped</source>
        <translation>avrdude hat %1 s lang nichts ausgegeben (der Programmer antwortet nicht): es wurde beendet</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>avrdude did not finish within %1 minutes</source>
        <translation>avrdude wurde nicht innerhalb von %1 Minuten fertig</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>crawlerlab-cli robot flash: avrdude at work, %1 s
</source>
        <translation>crawlerlab-cli robot flash: avrdude arbeitet, %1 s
</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>avrdude %1 was killed by signal %2 (%3):
%4</source>
        <translation>avrdude %1 wurde durch Signal %2 (%3) beendet:
%4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>avrdude %1 failed (exit code %2):
%3</source>
        <translation>avrdude %1 ist fehlgeschlagen (Exit-Code %2):
%3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>flashed %1 into the %2 robot&apos;s %3 (avrdude %4)
</source>
        <translation>%1 in den %3 des Roboters %2 geschrieben (avrdude %4)
</translation>
    </message>
    <message>
        <location filename="../app/cli/flash_image.cpp" line="+37"/>
        <source>not an Intel HEX record (avrdude&apos;s :i format, as the firmware build writes)</source>
        <translation>kein Intel-HEX-Datensatz (das Format :i von avrdude, wie es der Firmware-Build schreibt)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the record&apos;s length does not match its count</source>
        <translation>die Länge des Datensatzes passt nicht zu seiner Anzahl</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the checksum does not add up</source>
        <translation>die Prüfsumme stimmt nicht</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the image goes beyond 16 MB</source>
        <translation>das Abbild reicht über 16 MB hinaus</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>an unknown record type</source>
        <translation>ein unbekannter Datensatztyp</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the end-of-file record is missing (a truncated file?)</source>
        <translation>der Dateiende-Datensatz fehlt (eine abgeschnittene Datei?)</translation>
    </message>
    <message>
        <location filename="../app/cli/plugin_supervisor.cpp" line="-6"/>
        <source>%1 while it was loaded</source>
        <translation>%1 (beim Laden)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the run stopped: %1: %2</source>
        <translation>der Lauf wurde angehalten: %1: %2</translation>
    </message>
    <message>
        <location line="+214"/>
        <source>%1 did not return from %2() within %3 s (CRAWLERLAB_PLUGIN_TIMEOUT)</source>
        <translation>%1 ist aus %2() nicht innerhalb von %3 s zurückgekehrt (CRAWLERLAB_PLUGIN_TIMEOUT)</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>the process crashed (signal %3) outside a plugin call; the last call was %2() of %1</source>
        <translation>der Prozess ist außerhalb eines Plugin-Aufrufs abgestürzt (Signal %3); der letzte Aufruf war %2() von %1</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>%1 crashed in %2() (signal %3)</source>
        <translation>%1 ist in %2() abgestürzt (Signal %3)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>a plugin interrupted the command (signal %3) although no one pressed Ctrl-C; the last call was %2() of %1</source>
        <translation>ein Plugin hat den Befehl unterbrochen (Signal %3), obwohl niemand Strg+C gedrückt hat; der letzte Aufruf war %2() von %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 ended the process in %2() (exit code %3)</source>
        <translation>%1 hat in %2() den Prozess beendet (Exit-Code %3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the command ended before it finished (exit code 0): a plugin called exit()</source>
        <translation>der Befehl endete, bevor er fertig war (Exit-Code 0): ein Plugin hat exit() aufgerufen</translation>
    </message>
</context>
<context>
    <name>CrawlerPainter</name>
    <message>
        <location filename="../sdk/painting/crawler_painter.cpp" line="+219"/>
        <source>distance %L1 counts</source>
        <translation>Strecke %L1 Encoder-Schritte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>body at x = %L1</source>
        <translation>Körper bei x = %L1</translation>
    </message>
</context>
<context>
    <name>ExperimentSpec</name>
    <message>
        <location filename="../app/experiment/experiment_spec.cpp" line="+38"/>
        <source>a list</source>
        <translation>eine Liste</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>unknown key (expected one of %1)</source>
        <translation>unbekannter Schlüssel (erwartet: einer von %1)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>expected an integer in [%1, %2], got %3</source>
        <translation>erwartet: eine ganze Zahl in [%1, %2], erhalten: %3</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>missing (expected {&quot;plugin&quot;: ID, &quot;parameters&quot;: {...}})</source>
        <translation>fehlt (erwartet: {&quot;plugin&quot;: ID, &quot;parameters&quot;: {...}})</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+12"/>
        <location line="+46"/>
        <source>expected an object, got </source>
        <translation>erwartet: ein Objekt, erhalten: </translation>
    </message>
    <message>
        <location line="-52"/>
        <location line="+80"/>
        <source>expected a plugin id, got </source>
        <translation>erwartet: eine Plugin-Kennung, erhalten: </translation>
    </message>
    <message>
        <location line="-67"/>
        <source>expected a positive integer or a list of integers, got </source>
        <translation>erwartet: eine positive ganze Zahl oder eine Liste ganzer Zahlen, erhalten: </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>missing (e.g. 30, or [1, 2, 3])</source>
        <translation>fehlt (z. B. 30 oder [1, 2, 3])</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>expected an integer in [0, 4294967295], got </source>
        <translation>erwartet: eine ganze Zahl in [0, 4294967295], erhalten: </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 is listed twice (also seeds[%2]): the same seed gives the same run</source>
        <translation>%1 steht zweimal in der Liste (auch seeds[%2]): derselbe Seed ergibt denselben Lauf</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>expected a parameter name (gamma, epsilon, alpha, ...), &quot;algorithm&quot;, &quot;environment&quot; or &quot;environment.KEY&quot;, got </source>
        <translation>erwartet ein Parametername (gamma, epsilon, alpha, ...), &quot;algorithm&quot;, &quot;environment&quot; oder &quot;environment.KEY&quot;, gefunden: </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected a list of 1 to %1 values, got </source>
        <translation>erwartet: eine Liste von 1 bis %1 Werten, erhalten: </translation>
    </message>
    <message>
        <location line="+15"/>
        <source>expected a value, got </source>
        <translation>erwartet: ein Wert, erhalten: </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 is listed twice</source>
        <translation>%1 steht doppelt in der Liste</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>expected a list of names, got </source>
        <translation>erwartet: eine Liste von Namen, erhalten: </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>unknown metric %1 (expected one of %2)</source>
        <translation>unbekannte Messgröße %1 (erwartet: eine von %2)</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>not JSON (%1 at offset %2)</source>
        <translation>kein JSON (%1 bei Offset %2)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>expected a JSON object at the top</source>
        <translation>erwartet: ein JSON-Objekt auf oberster Ebene</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>the key appears twice (a key may be given only once)</source>
        <translation>der Schlüssel kommt zweimal vor (ein Schlüssel darf nur einmal angegeben werden)</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>give &quot;steps&quot; or &quot;episodes&quot;, not both</source>
        <translation>&quot;steps&quot; oder &quot;episodes&quot; angeben, nicht beides</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>missing (give &quot;steps&quot; or &quot;episodes&quot;)</source>
        <translation>fehlt (&quot;steps&quot; oder &quot;episodes&quot; angeben)</translation>
    </message>
</context>
<context>
    <name>ExplorationParameters</name>
    <message>
        <location filename="../sdk/plugin/exploration_parameters.h" line="+31"/>
        <source>Exploration rule</source>
        <translation>Erkundungsregel</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Ties</source>
        <translation>Gleichstände</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>epsilon-greedy: a random action with probability ε; softmax: P(a) ∝ exp(q(a)/T); counter: argmax q(a) + c/√(1 + n(s,a)) (Thrun 1992); vdbe: ε-greedy with a per-state ε adapted from value differences (Tokic 2010); scale-free-counter: the counter rule in units u of the reward range seen so far, argmax q(a) + c·u/√(1 + n(s,a)), untried pairs believed to pay ρ·u (the robot&apos;s rule)</source>
        <translation>epsilon-greedy: mit Wahrscheinlichkeit ε eine zufällige Aktion; softmax: P(a) ∝ exp(q(a)/T); counter: argmax q(a) + c/√(1 + n(s,a)) (Thrun 1992); vdbe: ε-greedy mit einem ε je Zustand, angepasst an Wertänderungen (Tokic 2010); scale-free-counter: die Zählerregel in Einheiten u der bisher gesehenen Belohnungsspanne, argmax q(a) + c·u/√(1 + n(s,a)), nie versuchte Paare gelten als ρ·u wert (die Regel des Roboters)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>among tied greedy actions: random (seeded), first in the order up, down, left, right, as a microcontroller&apos;s `if (q &gt; best)` loop keeps it, or repeat-last: the previous action if it is among them, else random</source>
        <translation>unter gleich guten gierigen Aktionen: zufällig (mit Startwert), die erste in der Reihenfolge oben, unten, links, rechts, wie sie die Schleife `if (q &gt; best)` eines Mikrocontrollers behält, oder repeat-last: die vorige Aktion, wenn sie darunter ist, sonst zufällig</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>ε decay per step</source>
        <translation>ε-Abnahme pro Schritt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ε(t) = max(ε_min, ε · decay^t); 1 keeps ε constant</source>
        <translation>ε(t) = max(ε_min, ε · decay^t); 1 hält ε konstant</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ε minimum</source>
        <translation>ε-Minimum</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the floor of a decaying ε</source>
        <translation>die Untergrenze eines abnehmenden ε</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Softmax temperature T</source>
        <translation>Softmax-Temperatur T</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>softmax: higher explores more; 0 is greedy</source>
        <translation>softmax: höher erkundet mehr; 0 ist gierig</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Counter bonus c</source>
        <translation>Zählerbonus c</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>counter: weight of the bonus c/√(1 + n(s,a)) of rarely tried actions</source>
        <translation>counter: Gewicht des Bonus c/√(1 + n(s,a)) selten versuchter Aktionen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Scale-free bonus c</source>
        <translation>Skalenfreier Bonus c</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>scale-free-counter: the bonus c·u/√(1 + n(s,a)), u the range of the rewards seen so far</source>
        <translation>scale-free-counter: der Bonus c·u/√(1 + n(s,a)), u die Spanne der bisher gesehenen Belohnungen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Scale-free optimism ρ</source>
        <translation>Skalenfreier Optimismus ρ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>scale-free-counter: an untried pair is believed to pay ρ·u</source>
        <translation>scale-free-counter: ein nie versuchtes Paar gilt als ρ·u wert</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>VDBE σ</source>
        <translation>VDBE σ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vdbe: inverse sensitivity of ε(s) to the value change of a step</source>
        <translation>vdbe: inverse Empfindlichkeit von ε(s) gegenüber der Wertänderung eines Schritts</translation>
    </message>
</context>
<context>
    <name>Grading</name>
    <message>
        <location filename="../app/grading/grade_report.cpp" line="+51"/>
        <source>%1: grading %2
</source>
        <translation>%1: Bewertung von %2
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>PASS</source>
        <translation>BESTANDEN</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>FAIL</source>
        <translation>FEHLGESCHLAGEN</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>to reproduce: %1</source>
        <translation>zum Nachvollziehen: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>total: %1 of %2 points (%3 %), %4 of %5 tests passed
</source>
        <translation>gesamt: %1 von %2 Punkten (%3 %), %4 von %5 Tests bestanden
</translation>
    </message>
    <message>
        <location filename="../app/grading/grader.cpp" line="+38"/>
        <source>world %1, agent seed %2</source>
        <translation>Welt %1, Seed des Agenten %2</translation>
    </message>
    <message>
        <location line="+111"/>
        <source>the memory limit of %1 MB is too low for the agent&apos;s runtime to start (it loads with more); raise memory_limit_mb</source>
        <translation>die Speichergrenze von %1 MB ist zu niedrig, als dass die Laufzeitumgebung des Agenten starten könnte (mit mehr lädt er); memory_limit_mb erhöhen</translation>
    </message>
    <message>
        <location line="+29"/>
        <source> (the memory limit is %1 MB)</source>
        <translation> (die Speichergrenze ist %1 MB)</translation>
    </message>
    <message>
        <location filename="../app/grading/grading_checks.cpp" line="+26"/>
        <source>infinity</source>
        <translation>unendlich</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>minus infinity</source>
        <translation>minus unendlich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not a number</source>
        <translation>keine Zahl</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>the agent&apos;s tables do not fit the %1x%2 world</source>
        <translation>die Tabellen des Agenten passen nicht zur %1x%2-Welt</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>V%1 = %2, expected %3 (tolerance %4); %5 of the values are off</source>
        <translation>V%1 = %2, erwartet: %3 (Toleranz %4); %5 der Werte weichen ab</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> (values cross the agent interface as 32-bit floats: beyond 3.4e38 they become infinity)</source>
        <translation> (Werte gehen als 32-Bit-Gleitkommazahlen durch die Agentenschnittstelle: jenseits von 3.4e38 werden sie unendlich)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>in %1 the policy&apos;s action mask is %2, which holds bits that name no action (the four actions are the bits 1, 2, 4, 8)</source>
        <translation>in %1 ist die Aktionsmaske der Strategie %2 und enthält Bits, die keine Aktion bezeichnen (die vier Aktionen sind die Bits 1, 2, 4, 8)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>in %1 the policy takes %2, but only %3 are available</source>
        <translation>in %1 wählt die Strategie %2, verfügbar sind aber nur %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the policy has no action in %1</source>
        <translation>die Strategie hat in %1 keine Aktion</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>in %1 the policy takes %2, worth %3; the best is %4 (%5)</source>
        <translation>in %1 wählt die Strategie %2 mit Wert %3; der beste Wert ist %4 (%5)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>in %1 the policy lists %2; the optimal actions are %3 (every tie is expected)</source>
        <translation>in %1 nennt die Strategie %2; optimal sind %3 (jede gleichwertige Aktion wird erwartet)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>under policy evaluation the policy&apos;s values do not converge (%1 after %2 sweeps): from some state it never reaches a terminal, while the optimal policy does</source>
        <translation>bei der Strategiebewertung konvergieren die Werte der Strategie nicht (%1 nach %2 Durchläufen): von einem Zustand aus erreicht sie nie einen Endzustand, die optimale Strategie aber schon</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>the policy is worth %1 in %2 under policy evaluation; the optimal value is %3</source>
        <translation>die Strategie ist laut Strategiebewertung in %2 %1 wert; der optimale Wert ist %3</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>the greedy path from the start goes round in a loop: %1</source>
        <translation>der gierige Pfad vom Start läuft im Kreis: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the greedy path from the start ends in %1 without an action</source>
        <translation>der gierige Pfad vom Start endet in %1 ohne Aktion</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>the greedy path from the start returns %1 in %2 steps</source>
        <translation>der gierige Pfad vom Start bringt %1 in %2 Schritten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; the optimal return is %1</source>
        <translation>; der optimale Ertrag ist %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; expected at least %1</source>
        <translation>; erwartet: mindestens %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; expected at most %1</source>
        <translation>; erwartet: höchstens %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>the greedy policy has no cycle from the start</source>
        <translation>die gierige Strategie hat vom Start aus keinen Zyklus</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the greedy cycle (%1 steps) averages %2 reward a step; expected at least %3</source>
        <translation>der gierige Zyklus (%1 Schritte) bringt im Mittel %2 Belohnung je Schritt; erwartet: mindestens %3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>the two runs took different actions</source>
        <translation>die beiden Läufe wählten verschiedene Aktionen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the two runs end with different values: V%1 = %2 and %3</source>
        <translation>die beiden Läufe enden mit verschiedenen Werten: V%1 = %2 und %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the two runs end with different policies</source>
        <translation>die beiden Läufe enden mit verschiedenen Strategien</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the two runs end with different Q values</source>
        <translation>die beiden Läufe enden mit verschiedenen Q-Werten</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>%1 of %2 seeds passed, %3 needed; seed %4: %5</source>
        <translation>%1 von %2 Seeds bestanden, %3 nötig; Seed %4: %5</translation>
    </message>
    <message>
        <location filename="../app/grading/grading_run.cpp" line="+201"/>
        <source>%1 is not an agent plugin or an agent script</source>
        <translation>%1 ist weder ein Agenten-Plugin noch ein Agentenskript</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>the agent has no parameter %1 (it has none)</source>
        <translation>der Agent hat keinen Parameter %1 (er hat keine)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the agent has no parameter %1 (it has: %2)</source>
        <translation>der Agent hat keinen Parameter %1 (er hat: %2)</translation>
    </message>
    <message>
        <location filename="../app/grading/grader.cpp" line="-56"/>
        <location filename="../app/grading/isolated_run.cpp" line="+101"/>
        <location line="+6"/>
        <location line="+17"/>
        <source>the grader could not make a temporary folder: %1</source>
        <translation>der Bewerter konnte keinen temporären Ordner anlegen: %1</translation>
    </message>
    <message>
        <location filename="../app/grading/isolated_run.cpp" line="+40"/>
        <source>the grader could not start %1: %2</source>
        <translation>der Bewerter konnte %1 nicht starten: %2</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>the agent&apos;s process sent more than %1 MB of results</source>
        <translation>der Prozess des Agenten hat mehr als %1 MB Ergebnisse gesendet</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>did not finish within the time limit of %1 s</source>
        <translation>nicht innerhalb der Zeitgrenze von %1 s fertig</translation>
    </message>
    <message>
        <location line="-9"/>
        <location line="+16"/>
        <source>the agent wrote more than %1 MB of output</source>
        <translation>der Agent hat mehr als %1 MB ausgegeben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>used more than %1 s of processor time</source>
        <translation>mehr als %1 s Rechenzeit verbraucht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the agent&apos;s process crashed (signal %1, %2)</source>
        <translation>der Prozess des Agenten ist abgestürzt (Signal %1, %2)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>the agent&apos;s process ended (exit code %1) before the test finished</source>
        <translation>der Prozess des Agenten endete (Exit-Code %1), bevor der Test fertig war</translation>
    </message>
    <message>
        <location filename="../app/grading/reference_values.cpp" line="+85"/>
        <source>at gamma 1 the planner&apos;s values diverge (the planner stopped after sweep %1): a state cannot reach a terminal, so its value has no limit; use a gamma below 1, a world whose states all reach a terminal, or a values check after a fixed number of planner sweeps</source>
        <translation>bei gamma 1 divergieren die Werte des Planers (er hielt nach Durchlauf %1 an): ein Zustand kann keinen Endzustand erreichen, sein Wert hat also keinen Grenzwert; ein gamma unter 1 verwenden, eine Welt, in der jeder Zustand einen Endzustand erreicht, oder eine Werteprüfung nach einer festen Zahl von Durchläufen des Planers</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the planner&apos;s values overflow the floating-point range (at sweep %1)</source>
        <translation>die Werte des Planers überschreiten den Gleitkommabereich (in Durchlauf %1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the planner did not converge within %1 sweeps</source>
        <translation>der Planer ist in %1 Durchläufen nicht konvergiert</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the start state of %1 has no action to take, so no episode can run; choose another world</source>
        <translation>der Startzustand von %1 hat keine Aktion, also kann keine Episode laufen; wähle eine andere Welt</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>from the start of %1 no terminal can be reached, so no episode ends; choose another world</source>
        <translation>vom Start von %1 ist kein Endzustand erreichbar, also endet keine Episode; wähle eine andere Welt</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>the planner&apos;s values overflow after %1 sweeps</source>
        <translation>die Werte des Planers laufen nach %1 Durchläufen über</translation>
    </message>
    <message>
        <location filename="../app/grading/submission_folder.cpp" line="+29"/>
        <source>a link to %1, which does not exist</source>
        <translation>ein Verweis auf %1, das nicht existiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not a regular file (a pipe, a device or a socket)</source>
        <translation>keine gewöhnliche Datei (eine Pipe, ein Gerät oder ein Socket)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the name ends in .%1; agent files end in .py or .so</source>
        <translation>der Name endet auf .%1; Agentendateien enden auf .py oder .so</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>both agent.py and agent.so in the folder; expected one agent</source>
        <translation>agent.py und agent.so im Ordner; erwartet: ein Agent</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no agent file (.py or .so) in the folder</source>
        <translation>keine Agentendatei (.py oder .so) im Ordner</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 agent files in the folder and none is named agent.py; name the agent agent.py (the other .py files are its helper modules)</source>
        <translation>%1 Agentendateien im Ordner und keine heißt agent.py; den Agenten agent.py nennen (die anderen .py-Dateien sind seine Hilfsmodule)</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>the name is not valid UTF-8, so it cannot be graded; rename it</source>
        <translation>der Name ist kein gültiges UTF-8 und kann daher nicht bewertet werden; benenne ihn um</translation>
    </message>
    <message>
        <location filename="../app/grading/output_overlap.cpp" line="+42"/>
        <source>would replace the assignment file</source>
        <translation>würde die Aufgabendatei ersetzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>would replace the submission being graded</source>
        <translation>würde die bewertete Abgabe ersetzen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>would replace or join a submission in %1</source>
        <translation>würde eine Abgabe in %1 ersetzen oder ergänzen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>is also --%1&apos;s file; give each output its own</source>
        <translation>ist auch die Datei von --%1; gib jeder Ausgabe ihre eigene</translation>
    </message>
</context>
<context>
    <name>InputFile</name>
    <message>
        <location filename="../sdk/input_file.cpp" line="+43"/>
        <source>%1 MB</source>
        <translation>%1 MB</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 KB</source>
        <translation>%1 KB</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 bytes</source>
        <translation>%1 Bytes</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>it is larger than %1</source>
        <translation>sie ist größer als %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>no file is named (the path is empty)</source>
        <translation>keine Datei genannt (der Pfad ist leer)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>it is a directory, not a file</source>
        <translation>das ist ein Verzeichnis, keine Datei</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>it is a device or a pipe, not a regular file</source>
        <translation>das ist ein Gerät oder eine Pipe, keine gewöhnliche Datei</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>standard input is closed</source>
        <translation>die Standardeingabe ist geschlossen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>standard input is a directory, not a file</source>
        <translation>die Standardeingabe ist ein Verzeichnis, keine Datei</translation>
    </message>
</context>
<context>
    <name>LanguageMenu</name>
    <message>
        <location filename="../app/gui/window/language_menu.cpp" line="+52"/>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Applies at the next start of CrawlerLab</source>
        <translation>Gilt ab dem nächsten Start von CrawlerLab</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The language changes at the next start of CrawlerLab.</source>
        <translation>Die Sprache wechselt beim nächsten Start von CrawlerLab.</translation>
    </message>
</context>
<context>
    <name>NnApproxAgent</name>
    <message>
        <location filename="../plugins/nnapprox/nnapprox_agent.cpp" line="+36"/>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fitted: one iteration of fitted value iteration on the known model per step, act greedily; online: Algorithm 1 with the network for the table, learn R(s,a), one iteration per action</source>
        <translation>fitted: pro Schritt eine Iteration der angepassten Wertiteration (fitted value iteration) auf dem bekannten Modell, gierig handeln; online: Algorithmus 1 mit dem Netz statt der Tabelle, R(s,a) lernen, eine Iteration pro Aktion</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Discount γ</source>
        <translation>Diskontfaktor γ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weight of future rewards; the flat surface needs 0.95</source>
        <translation>Gewicht künftiger Belohnungen; der flache Untergrund braucht 0,95</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exploration ε</source>
        <translation>Erkundung ε</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>online: probability of a random action instead of the greedy one</source>
        <translation>online: Wahrscheinlichkeit einer zufälligen statt der gierigen Aktion</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Hidden layers</source>
        <translation>Verborgene Schichten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Units per hidden layer, e.g. 16 or 16,16 (on the command line 16x16); empty for a linear network</source>
        <translation>Neuronen pro verborgener Schicht, z. B. 16 oder 16,16 (auf der Kommandozeile 16x16); leer für ein lineares Netz</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Activation</source>
        <translation>Aktivierungsfunktion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The hidden layers&apos; activation function; the output is linear</source>
        <translation>Die Aktivierungsfunktion der verborgenen Schichten; die Ausgabe ist linear</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>State encoding</source>
        <translation>Zustandskodierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>onehot: one input per cell; rbf: a Gaussian centred on every cell; scaled: (row, col) mapped onto [-1, 1]</source>
        <translation>onehot: ein Eingang pro Zelle; rbf: eine Gaußglocke um jede Zelle; scaled: (Zeile, Spalte) auf [-1, 1] abgebildet</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>RBF width</source>
        <translation>RBF-Breite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rbf: the Gaussians&apos; standard deviation, in cells</source>
        <translation>rbf: die Standardabweichung der Gaußglocken, in Zellen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Training</source>
        <translation>Training</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>irprop+ / irprop-: resilient propagation (Riedmiller &amp; Braun 1992; Igel &amp; Hüsken 2000); backprop: gradient descent with momentum</source>
        <translation>irprop+ / irprop-: Resilient Propagation (Riedmiller &amp; Braun 1992; Igel &amp; Hüsken 2000); backprop: Gradientenabstieg mit Momentum</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Learning rate η</source>
        <translation>Lernrate η</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>backprop: step along the negative gradient</source>
        <translation>backprop: Schritt entlang des negativen Gradienten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Momentum α</source>
        <translation>Momentum α</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>backprop: share of the previous weight change kept</source>
        <translation>backprop: beibehaltener Anteil der vorigen Gewichtsänderung</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Epochs per iteration</source>
        <translation>Epochen pro Iteration</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Full-batch training epochs on each iteration&apos;s targets</source>
        <translation>Trainingsepochen (voller Batch) auf den Zielwerten jeder Iteration</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RPROP η+</source>
        <translation>RPROP η+</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RPROP: step-size growth while a gradient keeps its sign</source>
        <translation>RPROP: Wachstum der Schrittweite, solange ein Gradient sein Vorzeichen behält</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RPROP η−</source>
        <translation>RPROP η−</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RPROP: step-size shrink when a gradient changes sign</source>
        <translation>RPROP: Verkleinerung der Schrittweite, wenn ein Gradient das Vorzeichen wechselt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RPROP Δ0</source>
        <translation>RPROP Δ0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RPROP: initial step size of every weight</source>
        <translation>RPROP: anfängliche Schrittweite jedes Gewichts</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RPROP Δmax</source>
        <translation>RPROP Δmax</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RPROP: largest step size</source>
        <translation>RPROP: größte Schrittweite</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RPROP Δmin</source>
        <translation>RPROP Δmin</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RPROP: smallest step size</source>
        <translation>RPROP: kleinste Schrittweite</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>parameter &apos;hidden&apos;: &quot;%1&quot; is not a list of up to 8 layer sizes in [1, 1024], e.g. 16 or 16,16</source>
        <translation>Parameter &apos;hidden&apos;: „%1“ ist keine Liste von bis zu 8 Schichtgrößen in [1, 1024], z. B. 16 oder 16,16</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>parameter &apos;delta_min&apos;: must not exceed delta_max</source>
        <translation>Parameter &apos;delta_min&apos;: darf nicht größer als delta_max sein</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>the neural V-function needs a model of the world, the moves δ(s,a)</source>
        <translation>die neuronale V-Funktion braucht ein Modell der Welt, die Züge δ(s,a)</translation>
    </message>
</context>
<context>
    <name>Parameter</name>
    <message>
        <location filename="../sdk/plugin/parameter.cpp" line="+51"/>
        <location line="+136"/>
        <source>parameter &apos;%1&apos;</source>
        <translation>Parameter &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="-127"/>
        <source>%1: &apos;%2&apos; is not a number</source>
        <translation>%1: &apos;%2&apos; ist keine Zahl</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+16"/>
        <source>%1: %2 is out of range [%3, %4]</source>
        <translation>%1: %2 liegt außerhalb des Bereichs [%3, %4]</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>%1: &apos;%2&apos; is not an integer</source>
        <translation>%1: &apos;%2&apos; ist keine ganze Zahl</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1: &apos;%2&apos; is not true or false</source>
        <translation>%1: &apos;%2&apos; ist weder true noch false</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: &apos;%2&apos; is not one of %3</source>
        <translation>%1: &apos;%2&apos; ist keiner von %3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: unknown parameter type</source>
        <translation>%1: unbekannter Parametertyp</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>unknown parameter &apos;%1&apos; (known: %2)</source>
        <translation>unbekannter Parameter &apos;%1&apos; (bekannt: %2)</translation>
    </message>
</context>
<context>
    <name>PluginChoice</name>
    <message>
        <location filename="../sdk/plugin/plugin_choice.cpp" line="+45"/>
        <source>the python agent plugin, which runs .py files, is not loaded</source>
        <translation>das Python-Agenten-Plugin, das .py-Dateien ausführt, ist nicht geladen</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1: no such file</source>
        <translation>%1: keine solche Datei</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 is an environment, not an algorithm (an environment is chosen as the world)</source>
        <translation>%1 ist eine Umgebung, kein Algorithmus (eine Umgebung wird als Welt gewählt)</translation>
    </message>
</context>
<context>
    <name>PluginFactory</name>
    <message>
        <location filename="../sdk/plugin/plugin_factory.cpp" line="+19"/>
        <source>%1 threw an exception in %2(): %3</source>
        <translation>%1 hat in %2() eine Ausnahme geworfen: %3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 threw an unknown exception in %2()</source>
        <translation>%1 hat in %2() eine unbekannte Ausnahme geworfen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>its model is %1 x %2, its grid %3 x %4</source>
        <translation>ihr Modell ist %1 x %2, ihr Raster %3 x %4</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>its model&apos;s tables do not match its %1 x %2 grid</source>
        <translation>die Tabellen ihres Modells passen nicht zu ihrem %1 x %2-Raster</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>its model&apos;s start is off its grid</source>
        <translation>der Start ihres Modells liegt außerhalb ihres Rasters</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>its model has a jump off its grid</source>
        <translation>ihr Modell hat einen Sprung aus dem Raster hinaus</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the algorithm plugin %1</source>
        <translation>das Algorithmus-Plugin %1</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>the environment plugin %1</source>
        <translation>das Umgebungs-Plugin %1</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%1 made a grid of %2 x %3 states</source>
        <translation>%1 hat ein Raster aus %2 x %3 Zuständen erzeugt</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 made an environment that does not fit together: %2</source>
        <translation>%1 hat eine Umgebung erzeugt, die nicht zusammenpasst: %2</translation>
    </message>
</context>
<context>
    <name>PresetNames</name>
    <message>
        <location filename="../app/gui/world/preset_names.cpp" line="+12"/>
        <source>4x3 world</source>
        <translation>4x3-Welt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cliff walking</source>
        <translation>Klippenwanderung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flat surface</source>
        <translation>Flache Oberfläche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>FrozenLake 4x4</source>
        <translation>Zugefrorener See 4x4</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>FrozenLake 8x8</source>
        <translation>Zugefrorener See 8x8</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rough surface (deep snow)</source>
        <translation>Raue Oberfläche (tiefer Schnee)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gridworld with A and B</source>
        <translation>Gitterwelt mit A und B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Small gridworld</source>
        <translation>Kleine Gitterwelt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Windy gridworld</source>
        <translation>Windige Gitterwelt</translation>
    </message>
</context>
<context>
    <name>PythonAgent</name>
    <message>
        <location filename="../plugins/python_agent/python_agent.cpp" line="+132"/>
        <source>the python plugin has no file: name the agent&apos;s .py file (the parameter &apos;file&apos;, or --algorithm my_agent.py)</source>
        <translation>das Python-Plugin hat keine Datei: bitte die .py-Datei des Agenten angeben (der Parameter &apos;file&apos; oder --algorithm mein_agent.py)</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>%1: Agent(info, ...) did not return within %2 s: %3</source>
        <translation>%1: Agent(info, ...) ist nicht innerhalb von %2 s zurückgekehrt: %3</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1: %2 did not return within %3 s (the python plugin&apos;s time_limit); it was stopped at %4</source>
        <translation>%1: %2 ist nicht innerhalb von %3 s zurückgekehrt (time_limit des Python-Plugins); angehalten bei %4</translation>
    </message>
    <message>
        <location filename="../plugins/python_agent/python_interpreter.cpp" line="+40"/>
        <location line="+17"/>
        <source>cannot start Python: %1</source>
        <translation>Python kann nicht gestartet werden: %1</translation>
    </message>
    <message>
        <location filename="../plugins/python_agent/python_script.cpp" line="+52"/>
        <source>%1 defines no class Agent (the class the python plugin runs)</source>
        <translation>%1 definiert keine Klasse Agent (die Klasse, die das Python-Plugin ausführt)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: class Agent has no method %2()</source>
        <translation>%1: die Klasse Agent hat keine Methode %2()</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: class Agent needs q(), or values() and policy(), for the views to show what it learned</source>
        <translation>%1: die Klasse Agent braucht q() oder values() und policy(), damit die Ansichten zeigen können, was sie gelernt hat</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1: cannot read it: %2</source>
        <translation>%1: kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>%1: its top-level code did not finish within %2 s: %3</source>
        <translation>%1: der Code auf oberster Ebene ist nicht innerhalb von %2 s fertig geworden: %3</translation>
    </message>
    <message>
        <location filename="../plugins/python_agent/python_values.cpp" line="+36"/>
        <location line="+6"/>
        <source>%1 is not a number</source>
        <translation>%1 ist keine Zahl</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 is neither a number nor a sequence of numbers</source>
        <translation>%1 ist weder eine Zahl noch eine Folge von Zahlen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>iterating over %1 raised an error</source>
        <translation>das Durchlaufen von %1 hat einen Fehler ausgelöst</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>returned %1; expected an action 0 (up), 1 (down), 2 (left) or 3 (right), or None when the state has none</source>
        <translation>hat %1 zurückgegeben; erwartet: eine Aktion 0 (hoch), 1 (runter), 2 (links) oder 3 (rechts), oder None, wenn der Zustand keine hat</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>returned %1; expected %2 numbers%3</source>
        <translation>hat %1 zurückgegeben; erwartet: %2 Zahlen%3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>returned %1 numbers; expected %2</source>
        <translation>hat %1 Zahlen zurückgegeben; erwartet: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>more than %1</source>
        <translation>mehr als %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>returned %1; expected a list of %2 entries, one list of greedy actions per state</source>
        <translation>hat %1 zurückgegeben; erwartet: eine Liste mit %2 Einträgen, eine Liste gieriger Aktionen je Zustand</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>returned %1 entries; expected %2, one list of greedy actions per state</source>
        <translation>hat %1 Einträge zurückgegeben; erwartet: %2, eine Liste gieriger Aktionen je Zustand</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>entry %1 holds %2, which is not an action 0..3</source>
        <translation>Eintrag %1 enthält %2, das ist keine Aktion 0..3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>entry %1 is %2; expected a list of actions 0..3</source>
        <translation>Eintrag %1 ist %2; erwartet: eine Liste von Aktionen 0..3</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>returned %1; expected None or a number (its TD error, charted as the residual)</source>
        <translation>hat %1 zurückgegeben; erwartet: None oder eine Zahl (sein TD-Fehler, als Residuum gezeichnet)</translation>
    </message>
    <message>
        <location filename="../plugins/python_agent/script_parameters.cpp" line="+60"/>
        <source>unknown key &apos;%1&apos; (expected %2)</source>
        <translation>unbekannter Schlüssel &apos;%1&apos; (erwartet: %2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no &apos;default&apos;</source>
        <translation>kein &apos;default&apos;</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&apos;type&apos; is &apos;%1&apos; (expected real, integer, bool, choice or text)</source>
        <translation>&apos;type&apos; ist &apos;%1&apos; (erwartet: real, integer, bool, choice oder text)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the default %1 is a %2; expected a bool, int, float or str</source>
        <translation>der Standardwert %1 ist ein %2; erwartet: bool, int, float oder str</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>the default %1 is not %2</source>
        <translation>der Standardwert %1 ist nicht %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+9"/>
        <source>an integer</source>
        <translation>eine ganze Zahl</translation>
    </message>
    <message>
        <location line="-9"/>
        <location line="+9"/>
        <source>a number</source>
        <translation>eine Zahl</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>&apos;%1&apos; is %2, not %3</source>
        <translation>&apos;%1&apos; ist %2, nicht %3</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&apos;min&apos; is greater than &apos;max&apos;</source>
        <translation>&apos;min&apos; ist größer als &apos;max&apos;</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the default %1 is outside [min, max]</source>
        <translation>der Standardwert %1 liegt außerhalb von [min, max]</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the default is not True or False</source>
        <translation>der Standardwert ist nicht True oder False</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>a choice needs &apos;choices&apos;</source>
        <translation>eine Auswahl braucht &apos;choices&apos;</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&apos;choices&apos; must be strings, not %1</source>
        <translation>&apos;choices&apos; müssen Zeichenketten sein, nicht %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the default &apos;%1&apos; is not one of the choices</source>
        <translation>der Standardwert &apos;%1&apos; ist keine der Auswahlmöglichkeiten</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the default is not a str</source>
        <translation>der Standardwert ist kein str</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unknown type</source>
        <translation>unbekannter Typ</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>expected a dict of name: description, got a %1</source>
        <translation>erwartet: ein dict aus Name: Beschreibung, bekommen: ein %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>the name %1 is not a Python identifier</source>
        <translation>der Name %1 ist kein Python-Bezeichner</translation>
    </message>
</context>
<context>
    <name>QLearningAgent</name>
    <message>
        <location filename="../plugins/qlearning/q_learning_agent.cpp" line="+15"/>
        <source>Learning rate α</source>
        <translation>Lernrate α</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step size of each update of Q(s,a)</source>
        <translation>Schrittweite jeder Aktualisierung von Q(s,a)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Discount γ</source>
        <translation>Diskontfaktor γ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Weight of future rewards</source>
        <translation>Gewicht künftiger Belohnungen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Exploration ε</source>
        <translation>Erkundung ε</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Probability of a random action instead of the greedy one</source>
        <translation>Wahrscheinlichkeit einer zufälligen statt der gierigen Aktion</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Variant</source>
        <translation>Variante</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>qlearning: target max Q(s&apos;,·) (off-policy); sarsa: target Q(s&apos;,a&apos;) of the next action taken (on-policy)</source>
        <translation>qlearning: Ziel max Q(s&apos;,·) (off-policy); sarsa: Ziel Q(s&apos;,a&apos;) der als Nächstes gewählten Aktion (on-policy)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Initial value Q₀</source>
        <translation>Anfangswert Q₀</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Q(s,a) at the start; above the values to be learned it is optimistic (takes effect at the next reset)</source>
        <translation>Q(s,a) zu Beginn; über den zu lernenden Werten ist er optimistisch (wirkt ab dem nächsten Zurücksetzen)</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Q-learning needs an environment with states and their actions</source>
        <translation>Q-Lernen braucht eine Umgebung mit Zuständen und ihren Aktionen</translation>
    </message>
    <message>
        <location line="+67"/>
        <source>the saved Q table is for another number of states</source>
        <translation>die gespeicherte Q-Tabelle gehört zu einer anderen Anzahl von Zuständen</translation>
    </message>
</context>
<context>
    <name>RandomWorld</name>
    <message>
        <location filename="../sdk/random_world.cpp" line="+18"/>
        <source>the size must be 1 to %1 rows and columns, got %2x%3</source>
        <translation>die Größe muss 1 bis %1 Zeilen und Spalten sein, erhalten: %2x%3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the slip must be from 0 to 1, got %1</source>
        <translation>der Schlupf muss von 0 bis 1 sein, erhalten: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the numbers of walls, terminals and cliffs cannot be negative</source>
        <translation>die Zahlen der Wände, Endzellen und Klippen können nicht negativ sein</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 walls, terminals and cliffs do not fit beside the start on %2x%3 cells</source>
        <translation>%1 Wände, Endzellen und Klippen passen neben dem Start nicht auf %2x%3 Zellen</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>random world, seed %1: %2x%3, slip %4, walls %5, terminals %6, cliffs %7</source>
        <translation>Zufallswelt, Seed %1: %2x%3, Schlupf %4, Wände %5, Endzellen %6, Klippen %7</translation>
    </message>
</context>
<context>
    <name>RobotTables</name>
    <message>
        <location filename="../robotlink/table_json.cpp" line="+29"/>
        <source>a list</source>
        <translation>eine Liste</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>expected a number in [0, 1], got %1</source>
        <translation>erwartet: eine Zahl in [0, 1], erhalten: %1</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>%1: expected a list of numbers, got %2</source>
        <translation>%1: erwartet: eine Liste von Zahlen, erhalten: %2</translation>
    </message>
    <message>
        <location line="+13"/>
        <source> (row %1, column %2, %3)</source>
        <translation> (Zeile %1, Spalte %2, %3)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> (row %1, column %2)</source>
        <translation> (Zeile %1, Spalte %2)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>expected a number, got %1</source>
        <translation>erwartet: eine Zahl, erhalten: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 is not a whole number of encoder counts from -32768 to 32767</source>
        <translation>%1 ist keine ganze Zahl von Encoder-Schritten von -32768 bis 32767</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 is outside what the robot holds, -32768 to %2</source>
        <translation>%1 liegt außerhalb dessen, was der Roboter speichern kann, -32768 bis %2</translation>
    </message>
</context>
<context>
    <name>ScreenshotWriter</name>
    <message>
        <location filename="../app/gui/window/screenshot_reports.cpp" line="+23"/>
        <location filename="../app/gui/window/screenshot_writer.cpp" line="+92"/>
        <source>cannot create %1</source>
        <translation>%1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the classroom default does not start</source>
        <translation>die Unterrichtsvorgabe startet nicht</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>the experiment does not start</source>
        <translation>das Experiment startet nicht</translation>
    </message>
    <message>
        <location filename="../app/gui/window/screenshot_writer.cpp" line="-10"/>
        <source>cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>the qlearning plugin is not loaded</source>
        <translation>das Plugin qlearning ist nicht geladen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>the nnapprox plugin is not loaded</source>
        <translation>das Plugin nnapprox ist nicht geladen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>the crawler plugin is not loaded</source>
        <translation>das Plugin crawler ist nicht geladen</translation>
    </message>
</context>
<context>
    <name>SerialTransport</name>
    <message>
        <location filename="../robotlink/serial_transport.cpp" line="+23"/>
        <source>another program uses the port, or this user may not open it (%1)</source>
        <translation>ein anderes Programm benutzt den Anschluss, oder dieser Benutzer darf ihn nicht öffnen (%1)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>there is no such port (%1)</source>
        <translation>diesen Anschluss gibt es nicht (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the device went away (%1)</source>
        <translation>das Gerät ist verschwunden (%1)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>cannot open %1: %2</source>
        <translation>kann %1 nicht öffnen: %2</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>the other end hung up</source>
        <translation>die Gegenseite hat aufgelegt</translation>
    </message>
</context>
<context>
    <name>SessionFile</name>
    <message>
        <location filename="../app/gui/session/session_file.cpp" line="+55"/>
        <source>tables.%1 must be an array of numbers</source>
        <translation>tables.%1 muss ein Array von Zahlen sein</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>a number (at most 3.4e38 in size)</source>
        <translation>eine Zahl (höchstens 3,4e38 groß)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>a whole number from 0 to 15 (a set of actions)</source>
        <translation>eine ganze Zahl von 0 bis 15 (eine Menge von Aktionen)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>tables.%1[%2] must be %3</source>
        <translation>tables.%1[%2] muss %3 sein</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1 must be a whole number from 0 to %2</source>
        <translation>%1 muss eine ganze Zahl von 0 bis %2 sein</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1.plugin must name a plugin</source>
        <translation>%1.plugin muss ein Plugin nennen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1.parameters must be an object</source>
        <translation>%1.parameters muss ein Objekt sein</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>not JSON (%1 at offset %2)</source>
        <translation>kein JSON (%1 bei Offset %2)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>format must be &quot;%1&quot;</source>
        <translation>format muss „%1“ sein</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>version must be %1</source>
        <translation>version muss %1 sein</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> (environment.world)</source>
        <translation> (environment.world)</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>%1: cannot read (%2)</source>
        <translation>%1: kann nicht gelesen werden (%2)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: cannot write (%2)</source>
        <translation>%1: kann nicht geschrieben werden (%2)</translation>
    </message>
</context>
<context>
    <name>StartOptions</name>
    <message>
        <location filename="../app/gui/window/start_options.cpp" line="+28"/>
        <source>--%1: the value is empty (an empty name?)</source>
        <translation>--%1: der Wert ist leer (ein leerer Name?)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The CrawlerLab workbench: value tables and policies of reinforcement learning on grid worlds and the Crawler.</source>
        <translation>Die CrawlerLab-Werkbank: Wertetabellen und Strategien des bestärkenden Lernens auf Gitterwelten und dem Crawler.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The world: a *.world.json file, preset:NAME, or crawler:carpet|table|snow|cs188 for the kinematic crawler (default preset:flat).</source>
        <translation>Die Welt: eine *.world.json-Datei, preset:NAME oder crawler:carpet|table|snow|cs188 für den kinematischen Crawler (Vorgabe preset:flat).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The algorithm plugin&apos;s id (default valueiteration), or a Python agent&apos;s .py file.</source>
        <translation>Die Kennung des Algorithmus-Plugins (Vorgabe valueiteration) oder die .py-Datei eines Python-Agenten.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Save screenshots of the window and views into DIR, then quit.</source>
        <translation>Bildschirmfotos des Fensters und der Ansichten in DIR speichern, dann beenden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The language of the window: de or en (default: the one chosen in View &gt; Language, else the system&apos;s).</source>
        <translation>Die Sprache des Fensters: de oder en (Vorgabe: die unter Ansicht &gt; Sprache gewählte, sonst die des Systems).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>A world file (*.world.json) or a session file (*.session.json) to open.</source>
        <translation>Eine Weltdatei (*.world.json) oder eine Sitzungsdatei (*.session.json), die geöffnet wird.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Try &apos;crawlerlab --help&apos;.</source>
        <translation>Mehr mit &apos;crawlerlab --help&apos;.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>
Exit status:
  0   the window was closed; --help or --version printed; --screenshot wrote its pictures
  1   --help, --version or --screenshot could not write what it makes (a full disk)
  2   a bad command line (an unknown option, a missing or empty value, more than one FILE), or a
      world, FILE or algorithm that --screenshot cannot open
</source>
        <translation>
Exit-Status:
  0   das Fenster wurde geschlossen; --help oder --version hat gedruckt; --screenshot hat seine Bilder geschrieben
  1   --help, --version oder --screenshot konnte nicht schreiben, was es erzeugt (ein volles Laufwerk)
  2   eine falsche Befehlszeile (eine unbekannte Option, ein fehlender oder leerer Wert, mehr als eine DATEI),
      oder eine Welt, DATEI oder ein Algorithmus, die --screenshot nicht öffnen kann
</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>crawlerlab: one file at most, not %1</source>
        <translation>crawlerlab: höchstens eine Datei, nicht %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the FILE is empty (an empty name?)</source>
        <translation>die DATEI ist leer (ein leerer Name?)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>-: the workbench reads no world from standard input; name its file</source>
        <translation>-: die Werkbank liest keine Welt von der Standardeingabe; bitte ihre Datei nennen</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="+71"/>
        <source>%1: cannot be opened</source>
        <translation>%1: kann nicht geöffnet werden</translation>
    </message>
</context>
<context>
    <name>Translation</name>
    <message>
        <location filename="../sdk/translation.cpp" line="+61"/>
        <source>no translation for language &apos;%1&apos; (available: %2)</source>
        <translation>keine Übersetzung für die Sprache &apos;%1&apos; (verfügbar: %2)</translation>
    </message>
</context>
<context>
    <name>ValueIterationAgent</name>
    <message>
        <location filename="../plugins/valueiteration/value_iteration_agent.cpp" line="+26"/>
        <source>Discount γ</source>
        <translation>Diskontfaktor γ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weight of future rewards; the paper&apos;s flat surface needs 0.95 for the optimal gait</source>
        <translation>Gewicht künftiger Belohnungen; der flache Untergrund des Artikels braucht 0,95 für die optimale Gangart</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Exploration ε</source>
        <translation>Erkundung ε</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Probability of a random action instead of the greedy one (online mode only)</source>
        <translation>Wahrscheinlichkeit einer zufälligen statt der gierigen Aktion (nur im Modus online)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>online: Algorithm 1, learn R(s,a), one sweep per action; planner: one sweep of the known model per step, act greedily; evaluation: one sweep evaluating the random policy per step, act uniformly at random</source>
        <translation>online: Algorithmus 1, R(s,a) lernen, ein Durchlauf pro Aktion; planner: pro Schritt ein Durchlauf über das bekannte Modell, gierig handeln; evaluation: pro Schritt ein Durchlauf, der die Zufallsstrategie bewertet, gleichverteilt zufällig handeln</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Sweep</source>
        <translation>Durchlauf</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>planner and evaluation: sync reads the previous sweep&apos;s values (Jacobi), inplace the values already updated (Gauss-Seidel)</source>
        <translation>planner und evaluation: sync liest die Werte des vorigen Durchlaufs (Jacobi), inplace die bereits aktualisierten Werte (Gauß-Seidel)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Threshold θ</source>
        <translation>Schwelle θ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>planner and evaluation: no more sweeps once the Bellman residual falls under θ</source>
        <translation>planner und evaluation: keine weiteren Durchläufe, sobald das Bellman-Residuum unter θ fällt</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Initial reward r₀</source>
        <translation>Anfangsbelohnung r₀</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>online mode: r(s,a) of every move not yet tried; above the rewards it is optimistic and draws the agent to try it (Algorithm 1 has 0)</source>
        <translation>Modus online: r(s,a) jedes noch nicht versuchten Zugs; über den Belohnungen ist sie optimistisch und lockt den Agenten, den Zug zu versuchen (Algorithmus 1 hat 0)</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>value iteration needs a model of the world, the moves δ(s,a)</source>
        <translation>die Wertiteration braucht ein Modell der Welt, die Züge δ(s,a)</translation>
    </message>
    <message>
        <location line="+142"/>
        <source>the saved values are for another number of states</source>
        <translation>die gespeicherten Werte gehören zu einer anderen Anzahl von Zuständen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the saved tables lack the learned rewards or visited marks</source>
        <translation>den gespeicherten Tabellen fehlen die gelernten Belohnungen oder die Besuchsmarken</translation>
    </message>
</context>
<context>
    <name>WorldDocument</name>
    <message>
        <location filename="../app/gui/world/world_document.cpp" line="+15"/>
        <source>up</source>
        <translation>oben</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>down</source>
        <translation>unten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>rechts</translation>
    </message>
</context>
<context>
    <name>WorldFile</name>
    <message>
        <location filename="../sdk/world_file.cpp" line="+34"/>
        <source>: cannot read: </source>
        <translation>: kann nicht gelesen werden: </translation>
    </message>
    <message>
        <location line="+23"/>
        <source>: unknown preset (known presets: </source>
        <translation>: unbekannte Vorgabe (bekannte Vorgaben: </translation>
    </message>
    <message>
        <location line="+14"/>
        <source>not saved: </source>
        <translation>nicht gespeichert: </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>: not saved: the format cannot express this world exactly (is the start on a wall, terminal or cliff cell?)</source>
        <translation>: nicht gespeichert: das Format kann diese Welt nicht genau ausdrücken (liegt der Start auf einer Wand-, End- oder Klippenzelle?)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>: cannot write: </source>
        <translation>: kann nicht geschrieben werden: </translation>
    </message>
    <message>
        <location filename="../sdk/world_json_read.cpp" line="+23"/>
        <source>nothing (the key is missing)</source>
        <translation>nichts (der Schlüssel fehlt)</translation>
    </message>
    <message>
        <location line="+15"/>
        <location filename="../sdk/world_parse.cpp" line="+255"/>
        <source>an array</source>
        <translation>ein Array</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>an array of %1</source>
        <translation>ein Array mit %1 Elementen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>something else</source>
        <translation>etwas anderes</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>line %1, column %2</source>
        <translation>Zeile %1, Spalte %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>expected a number, got </source>
        <translation>erwartet: eine Zahl, erhalten: </translation>
    </message>
    <message>
        <location filename="../app/gui/world/world_grid_editor.cpp" line="+207"/>
        <location filename="../sdk/world_json_read.cpp" line="+4"/>
        <source>expected a finite number (at most 3.4e38 in size), got </source>
        <translation>erwartet: eine endliche Zahl (höchstens 3.4e38 groß), erhalten: </translation>
    </message>
    <message>
        <location filename="../sdk/world_json_read.cpp" line="+8"/>
        <source>expected an integer from %1 to %2, got %3</source>
        <translation>erwartet: eine ganze Zahl von %1 bis %2, erhalten: %3</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>expected an array of %1 rows (%2), got %3</source>
        <translation>erwartet: ein Array mit %1 Zeilen (%2), erhalten: %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>expected %1 rows, got %2</source>
        <translation>erwartet: %1 Zeilen, erhalten: %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>arrays of numbers</source>
        <translation>Arrays von Zahlen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>expected an array of %1 numbers, got %2</source>
        <translation>erwartet: ein Array mit %1 Zahlen, erhalten: %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <location filename="../sdk/world_parse.cpp" line="-66"/>
        <source>expected %1 columns, got %2</source>
        <translation>erwartet: %1 Spalten, erhalten: %2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>unknown key (expected one of %1)</source>
        <translation>unbekannter Schlüssel (erwartet: einer von %1)</translation>
    </message>
    <message>
        <location filename="../sdk/world_parse.cpp" line="-153"/>
        <location line="+168"/>
        <source>expected a string, got </source>
        <translation>erwartet: eine Zeichenkette, erhalten: </translation>
    </message>
    <message>
        <location line="-163"/>
        <source>expected %1 cells, got %2</source>
        <translation>erwartet: %1 Zellen, erhalten: %2</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>a second start cell &apos;S&apos; (the first is at [%1,%2])</source>
        <translation>eine zweite Startzelle &apos;S&apos; (die erste liegt bei [%1,%2])</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>unknown cell &apos;%1&apos; (expected one of . # S T C)</source>
        <translation>unbekannte Zelle &apos;%1&apos; (erwartet: eines von . # S T C)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>no start cell &apos;S&apos;, and the default start [0,0] is a wall</source>
        <translation>keine Startzelle &apos;S&apos;, und der vorgegebene Start [0,0] ist eine Wand</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>expected &quot;block&quot; or &quot;bounce&quot;, got </source>
        <translation>erwartet: &quot;block&quot; oder &quot;bounce&quot;, erhalten: </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>expected a probability from 0 to 1, got </source>
        <translation>erwartet: eine Wahrscheinlichkeit von 0 bis 1, erhalten: </translation>
    </message>
    <message>
        <location line="+10"/>
        <source>expected an object with up, down, left, right, got </source>
        <translation>erwartet: ein Objekt mit up, down, left, right, erhalten: </translation>
    </message>
    <message>
        <location line="+20"/>
        <source>expected a cell [row, col], got </source>
        <translation>erwartet: eine Zelle [Zeile, Spalte], erhalten: </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>cell %1 is off the %2x%3 grid</source>
        <translation>Zelle %1 liegt außerhalb des %2x%3-Gitters</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>cell %1 is a wall</source>
        <translation>Zelle %1 ist eine Wand</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>expected an array, got </source>
        <translation>erwartet: ein Array, erhalten: </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected an object {from, to, reward}, got </source>
        <translation>erwartet: ein Objekt {from, to, reward}, erhalten: </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>missing (expected a cell [row, col])</source>
        <translation>fehlt (erwartet: eine Zelle [Zeile, Spalte])</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>cell %1 is a terminal: an episode ends there, so no jump can leave it</source>
        <translation>Zelle %1 ist eine Endzelle: dort endet eine Episode, also kann kein Sprung von ihr ausgehen</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>jumps[%1] already leaves this cell</source>
        <translation>jumps[%1] verlässt diese Zelle bereits</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>expected an array of %1 integers, got </source>
        <translation>erwartet: ein Array mit %1 ganzen Zahlen, erhalten: </translation>
    </message>
    <message>
        <location line="+31"/>
        <source>expected &quot;crawlerlab.world&quot;, got </source>
        <translation>erwartet: &quot;crawlerlab.world&quot;, erhalten: </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>expected 1 (the only version there is), got </source>
        <translation>erwartet: 1 (die einzige Version, die es gibt), erhalten: </translation>
    </message>
    <message>
        <location line="+26"/>
        <source>the file is empty (expected a JSON object)</source>
        <translation>die Datei ist leer (erwartet: ein JSON-Objekt)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>invalid JSON: </source>
        <translation>ungültiges JSON: </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>expected a JSON object {&quot;format&quot;: &quot;crawlerlab.world&quot;, ...}, got </source>
        <translation>erwartet: ein JSON-Objekt {&quot;format&quot;: &quot;crawlerlab.world&quot;, ...}, erhalten: </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>a single value</source>
        <translation>ein einzelner Wert</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the key appears twice (a key may be given only once)</source>
        <translation>der Schlüssel kommt zweimal vor (ein Schlüssel darf nur einmal angegeben werden)</translation>
    </message>
</context>
<context>
    <name>crawlerlab::CrawlerPlugin</name>
    <message>
        <location filename="../plugins/crawler/crawler_plugin.cpp" line="+21"/>
        <source>Surface</source>
        <translation>Untergrund</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>carpet grips; table slips outside its friction cone; snow drags a tip below the snow line; cs188 is UC Berkeley&apos;s crawler (carpet, one straight chord per move)</source>
        <translation>carpet greift; table rutscht außerhalb seines Reibungskegels; snow bremst eine Spitze unter der Schneegrenze; cs188 ist der Crawler der UC Berkeley (Teppich, eine gerade Sehne pro Zug)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Arm buckets (rows)</source>
        <translation>Armstufen (Zeilen)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Positions of the upper joint q_y</source>
        <translation>Stellungen des oberen Gelenks q_y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hand buckets (columns)</source>
        <translation>Handstufen (Spalten)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Positions of the lower joint q_x</source>
        <translation>Stellungen des unteren Gelenks q_x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Arm length</source>
        <translation>Armlänge</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Upper link, in CS188 units (pixels)</source>
        <translation>Oberes Glied, in CS188-Einheiten (Pixel)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hand length</source>
        <translation>Handlänge</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Lower link, in CS188 units (pixels)</source>
        <translation>Unteres Glied, in CS188-Einheiten (Pixel)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Encoder counts per unit</source>
        <translation>Encoder-Zählschritte pro Einheit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The reward is the body&apos;s travel times this</source>
        <translation>Die Belohnung ist der Weg des Körpers mal diesem Wert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whole encoder ticks</source>
        <translation>Ganze Encoder-Schritte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The counter changes by whole ticks, as a real encoder does</source>
        <translation>Der Zähler ändert sich in ganzen Schritten, wie bei einem echten Encoder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Encoder noise (counts)</source>
        <translation>Encoder-Rauschen (Zählschritte)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard deviation of zero-mean noise added to each step&apos;s count</source>
        <translation>Standardabweichung des mittelwertfreien Rauschens auf dem Zählwert jedes Schritts</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sub-steps per move</source>
        <translation>Teilschritte pro Zug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Straight sub-moves per joint move; 0: 1 for cs188, 8 for the surfaces</source>
        <translation>Gerade Teilbewegungen pro Gelenkzug; 0: 1 für cs188, 8 für die Untergründe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Table slip</source>
        <translation>Tisch-Schlupf</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Table: fraction of the stroke a slipping tip loses</source>
        <translation>Tisch: Anteil des Hubs, den eine rutschende Spitze verliert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Table friction angle (rad)</source>
        <translation>Tisch-Reibungswinkel (rad)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Table: half-angle of the friction cone, atan(mu)</source>
        <translation>Tisch: halber Öffnungswinkel des Reibungskegels, atan(mu)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Snow depth</source>
        <translation>Schneetiefe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Snow: how far the tip sinks to the hard ground</source>
        <translation>Schnee: wie tief die Spitze bis zum festen Boden einsinkt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Snow drag</source>
        <translation>Schneewiderstand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Snow: fraction of the tip&apos;s travel through the snow that drags the body back</source>
        <translation>Schnee: Anteil des Wegs der Spitze durch den Schnee, der den Körper zurückzieht</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Kinematic crawler (CS188 preset)</source>
        <translation>Kinematischer Crawler (CS188-Vorgabe)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Kinematic crawler (%1)</source>
        <translation>Kinematischer Crawler (%1)</translation>
    </message>
    <message>
        <location filename="../plugins/crawler/crawler_plugin.h" line="+22"/>
        <source>Kinematic crawler</source>
        <translation>Kinematischer Crawler</translation>
    </message>
</context>
<context>
    <name>crawlerlab::CrawlerTablePlugin</name>
    <message>
        <location filename="../plugins/crawler/crawler_table_plugin.cpp" line="+12"/>
        <source>Reward table</source>
        <translation>Belohnungstabelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>flat or rough (the paper&apos;s Figures 9 and 10), preset:NAME, or a world file (*.world.json), e.g. one written by crawlerlab-cli tabulate</source>
        <translation>flat oder rough (Abbildungen 9 und 10 des Artikels), preset:NAME oder eine Weltdatei (*.world.json), z. B. eine von crawlerlab-cli tabulate geschriebene</translation>
    </message>
    <message>
        <location filename="../plugins/crawler/crawler_table_plugin.h" line="+21"/>
        <source>Reward-table crawler</source>
        <translation>Crawler mit Belohnungstabelle</translation>
    </message>
</context>
<context>
    <name>crawlerlab::ExperimentRunner</name>
    <message>
        <location filename="../app/experiment/experiment_runner.cpp" line="+82"/>
        <source>the plugin &quot;%1&quot; did not load: %2</source>
        <translation>das Plugin „%1“ wurde nicht geladen: %2</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>the environment %1 has no terminal cell and no dead end, so an episode never ends; give &quot;steps&quot;</source>
        <translation>die Umgebung %1 hat keine Endzelle und keine Sackgasse, eine Episode endet also nie; gib &quot;steps&quot; an</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 runs of %2 steps would keep about %3 in memory (every step of every run is kept for the curves and steps.csv), more than the %4 this machine can spare; use fewer values, seeds or steps</source>
        <translation>%1 Läufe zu %2 Schritten würden etwa %3 im Speicher halten (jeder Schritt jedes Laufs wird für die Kurven und steps.csv behalten), mehr als die %4, die dieser Rechner übrig hat; weniger Werte, Seeds oder Schritte wählen</translation>
    </message>
    <message>
        <location line="+142"/>
        <source>%1, seed %2</source>
        <translation>%1, Seed %2</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
</context>
<context>
    <name>crawlerlab::GridWorldPlugin</name>
    <message>
        <location filename="../plugins/gridworld/gridworld_plugin.cpp" line="+12"/>
        <source>World</source>
        <translation>Welt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A world file (*.world.json) or preset:NAME, one of: %1</source>
        <translation>Eine Weltdatei (*.world.json) oder preset:NAME, eines von: %1</translation>
    </message>
    <message>
        <location filename="../plugins/gridworld/gridworld_plugin.h" line="+19"/>
        <source>Grid world</source>
        <translation>Gitterwelt</translation>
    </message>
</context>
<context>
    <name>crawlerlab::NnApproxPlugin</name>
    <message>
        <location filename="../plugins/nnapprox/nnapprox_plugin.h" line="+22"/>
        <source>Neural V-function</source>
        <translation>Neuronale Wertfunktion V</translation>
    </message>
</context>
<context>
    <name>crawlerlab::PictureExport</name>
    <message>
        <location filename="../app/export/picture_export.cpp" line="+43"/>
        <source>cannot encode the PNG</source>
        <translation>das PNG kann nicht kodiert werden</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>cannot paint the SVG</source>
        <translation>das SVG kann nicht gezeichnet werden</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>cannot paint the PDF</source>
        <translation>das PDF kann nicht gezeichnet werden</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>unknown format &quot;%1&quot; (expected .png, .svg or .pdf)</source>
        <translation>unbekanntes Format „%1“ (erwartet: .png, .svg oder .pdf)</translation>
    </message>
</context>
<context>
    <name>crawlerlab::PythonAgentPlugin</name>
    <message>
        <location filename="../plugins/python_agent/python_agent_plugin.cpp" line="+20"/>
        <source>Python file</source>
        <translation>Python-Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The .py file whose class Agent learns (docs/python.md)</source>
        <translation>Die .py-Datei, deren Klasse Agent lernt (docs/python.md)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time limit per call (s)</source>
        <translation>Zeitlimit pro Aufruf (s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A call into the agent (act, learn, ...) that takes longer is stopped, and the run with it, showing where the code was</source>
        <translation>Ein Aufruf des Agenten (act, learn, ...), der länger dauert, wird abgebrochen und mit ihm der Lauf; die Meldung zeigt, wo der Code stand</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1: Agent.parameters[&apos;%2&apos;]: &apos;%2&apos; is the python plugin&apos;s own parameter; choose another name</source>
        <translation>%1: Agent.parameters[&apos;%2&apos;]: &apos;%2&apos; ist ein Parameter des Python-Plugins selbst; bitte einen anderen Namen wählen</translation>
    </message>
    <message>
        <location filename="../plugins/python_agent/python_agent_plugin.h" line="+24"/>
        <source>Python agent</source>
        <translation>Python-Agent</translation>
    </message>
</context>
<context>
    <name>crawlerlab::QLearningPlugin</name>
    <message>
        <location filename="../plugins/qlearning/q_learning_plugin.h" line="+19"/>
        <source>Q-learning / SARSA</source>
        <translation>Q-Learning / SARSA</translation>
    </message>
</context>
<context>
    <name>crawlerlab::SerialCrawlerPlugin</name>
    <message>
        <location filename="../plugins/serial_crawler/serial_crawler_plugin.cpp" line="+10"/>
        <source>Serial port</source>
        <translation>Serielle Schnittstelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a port name (ttyUSB0, COM3) or any path, e.g. the virtual crawler&apos;s pseudo-terminal</source>
        <translation>ein Schnittstellenname (ttyUSB0, COM3) oder ein beliebiger Pfad, z. B. das Pseudo-Terminal des virtuellen Crawlers</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Baud rate</source>
        <translation>Baudrate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the radio&apos;s line rate, 8N1</source>
        <translation>die Leitungsrate des Funkmoduls, 8N1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Retries</source>
        <translation>Wiederholungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>re-sends of an unanswered command before the link counts as lost</source>
        <translation>erneute Sendungen eines unbeantworteten Befehls, bevor die Verbindung als verloren gilt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Timeout (ms)</source>
        <translation>Zeitlimit (ms)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the base answer timeout, plus two line times of the frames</source>
        <translation>das Grund-Zeitlimit für eine Antwort, plus zwei Leitungszeiten der Rahmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reconnect (ms)</source>
        <translation>Neu verbinden (ms)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>after a lost link, how long a step keeps trying (a Hello every second) before it reports the loss</source>
        <translation>wie lange ein Schritt nach verlorener Verbindung weiterversucht (jede Sekunde ein Hello), bevor er den Verlust meldet</translation>
    </message>
    <message>
        <location filename="../plugins/serial_crawler/serial_crawler_plugin.h" line="+20"/>
        <source>Crawler robot (serial link)</source>
        <translation>Crawler-Roboter (serielle Verbindung)</translation>
    </message>
</context>
<context>
    <name>crawlerlab::Stepper</name>
    <message>
        <location filename="../sdk/runner/stepper.cpp" line="+58"/>
        <source>the agent</source>
        <translation>der Agent</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the agent %1</source>
        <translation>der Agent %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the environment</source>
        <translation>die Umgebung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the environment %1</source>
        <translation>die Umgebung %1</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>at the start</source>
        <translation>beim Start</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+1"/>
        <source>after step %1</source>
        <translation>nach Schritt %1</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>the plugin file %1</source>
        <translation>die Plugin-Datei %1</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>before the first step</source>
        <translation>vor dem ersten Schritt</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>state %1</source>
        <translation>Zustand %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>state %1 (row %2, column %3)</source>
        <translation>Zustand %1 (Zeile %2, Spalte %3)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+3"/>
        <source>%1: %2 threw an exception in %3(): %4</source>
        <translation>%1: %2 hat in %3() eine Ausnahme geworfen: %4</translation>
    </message>
    <message>
        <location line="-4"/>
        <location line="+7"/>
        <source>%1: %2 threw an unknown exception in %3()</source>
        <translation>%1: %2 hat in %3() eine unbekannte Ausnahme geworfen</translation>
    </message>
    <message>
        <location line="-42"/>
        <source>in the first step</source>
        <translation>im ersten Schritt</translation>
    </message>
    <message>
        <location line="+60"/>
        <location filename="../sdk/runner/stepper_between.cpp" line="+127"/>
        <source>%1: %2 has a grid of %3 x %4 states</source>
        <translation>%1: %2 hat ein Raster aus %3 x %4 Zuständen</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>%1: %2 started an episode in state %3, outside its %4 states</source>
        <translation>%1: %2 hat eine Episode im Zustand %3 begonnen, außerhalb ihrer %4 Zustände</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1: the run has not begun (%2 refused or failed at the start)</source>
        <translation>%1: der Lauf hat nicht begonnen (%2 hat beim Start abgelehnt oder ist gescheitert)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: %2 chose no action in %3, which has actions (%4)</source>
        <translation>%1: %2 hat in %3 keine Aktion gewählt, obwohl es dort Aktionen gibt (%4)</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+5"/>
        <source>%1: the start %2 has no action to take</source>
        <translation>%1: der Start %2 hat keine ausführbare Aktion</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: %2 chose action %3 in %4, which is none of up, down, left, right (0 to 3)</source>
        <translation>%1: %2 hat in %4 die Aktion %3 gewählt, die keine von up, down, left, right (0 bis 3) ist</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: %2 chose %3 in %4, which is not available there</source>
        <translation>%1: %2 hat in %4 %3 gewählt, was dort nicht verfügbar ist</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: %2 refused %3 in %4, which it lists as available</source>
        <translation>%1: %2 hat %3 in %4 abgelehnt, obwohl sie es als verfügbar angibt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: %2 went to state %3 after %4 in %5, outside its %6 states</source>
        <translation>%1: %2 ging nach %4 in %5 in den Zustand %3, außerhalb ihrer %6 Zustände</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: %2 returned a reward that is not a number for %3 in %4</source>
        <translation>%1: %2 lieferte für %3 in %4 eine Belohnung, die keine Zahl ist</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: the values of %2 are no longer finite (NaN or infinity)</source>
        <translation>%1: %2 hat Werte, die nicht mehr endlich sind (NaN oder unendlich)</translation>
    </message>
    <message>
        <location filename="../sdk/runner/stepper_between.cpp" line="-114"/>
        <source>%1: the snapshot of %2 has %3 entries in %4, expected %5</source>
        <translation>%1: der Schnappschuss von %2 hat %3 Einträge in %4, erwartet: %5</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+5"/>
        <source>0 or %1</source>
        <translation>0 oder %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: the snapshot of %2 has %3 in %4 of %5%6</source>
        <translation>%1: der Schnappschuss von %2 hat %3 in %4 von %5%6</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1: the snapshot of %2 has %3 in its policy for %4, which has no action</source>
        <translation>%1: der Schnappschuss von %2 hat %3 in seiner Strategie für %4, das keine Aktion hat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the snapshot of %2 has %3 in its policy for %4, which has only %5</source>
        <translation>%1: der Schnappschuss von %2 hat %3 in seiner Strategie für %4, das nur %5 hat</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: the run has not begun</source>
        <translation>%1: der Lauf hat nicht begonnen</translation>
    </message>
</context>
<context>
    <name>crawlerlab::ValueIterationPlugin</name>
    <message>
        <location filename="../plugins/valueiteration/value_iteration_plugin.h" line="+22"/>
        <source>Value iteration</source>
        <translation>Wertiteration</translation>
    </message>
</context>
<context>
    <name>crawlerlab::charts</name>
    <message>
        <location filename="../app/charts/chart_export.cpp" line="+64"/>
        <source>unknown chart format &quot;%1&quot; (expected .png, .svg or .pdf)</source>
        <translation>unbekanntes Diagrammformat „%1“ (erwartet: .png, .svg oder .pdf)</translation>
    </message>
    <message>
        <location filename="../app/charts/learning_curve_chart.cpp" line="+70"/>
        <source>Reward per step (moving average of %1), mean and 95 % band over %2 seeds</source>
        <translation>Belohnung pro Schritt (gleitender Mittelwert über %1), Mittelwert und 95-%-Band über %2 Seeds</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Average reward of the greedy gait, mean and 95 % band over %1 seeds</source>
        <translation>Mittlere Belohnung der gierigen Gangart, Mittelwert und 95-%-Band über %1 Seeds</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>reward per step</source>
        <translation>Belohnung/Schritt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>average reward of the cycle</source>
        <translation>Ø Belohnung im Zyklus</translation>
    </message>
    <message>
        <location filename="../app/charts/summary_chart.cpp" line="+28"/>
        <source>Final gait: average reward of the greedy cycle (mean over %1 seeds) and the optimum</source>
        <translation>Gangart am Ende: mittlere Belohnung des gierigen Zyklus (Mittelwert über %1 Seeds) und das Optimum</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>learned (mean)</source>
        <translation>gelernt (Mittelwert)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>optimal for this value</source>
        <translation>optimal für diesen Wert</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>average reward per step</source>
        <translation>mittlere Belohnung pro Schritt</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::CounterChart</name>
    <message>
        <location filename="../app/gui/robot/counter_chart.cpp" line="+27"/>
        <source>Counter c</source>
        <translation>Zähler c</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>seconds</source>
        <translation>Sekunden</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::ErrorBanner</name>
    <message>
        <location filename="../app/gui/window/error_banner.cpp" line="+80"/>
        <source>Dismiss</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hide this message</source>
        <translation>Diese Meldung ausblenden</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::ExperimentDialog</name>
    <message>
        <location filename="../app/gui/reports/experiment_dialog.cpp" line="+42"/>
        <source>Experiment</source>
        <translation>Experiment</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open experiment file…</source>
        <translation>Experimentdatei öffnen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Use the window&apos;s setup</source>
        <translation>Aufbau des Fensters verwenden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>γ (gamma)</source>
        <translation>γ (Gamma)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ε (epsilon)</source>
        <translation>ε (Epsilon)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>α (alpha)</source>
        <translation>α (Alpha)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>algorithm (plugin ids)</source>
        <translation>Algorithmus (Plugin-Kennungen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing (seeds only)</source>
        <translation>nichts (nur Seeds)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A comma-separated list: numbers, or plugin ids when the algorithm is swept</source>
        <translation>Eine durch Kommas getrennte Liste: Zahlen oder, wenn der Algorithmus variiert wird, Plugin-Kennungen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Setup</source>
        <translation>Aufbau</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Sweep</source>
        <translation>Variierter Parameter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Values</source>
        <translation>Werte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seeds</source>
        <translation>Seeds</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steps per run</source>
        <translation>Schritte pro Lauf</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Run</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Export results…</source>
        <translation>Ergebnisse &amp;exportieren…</translation>
    </message>
    <message>
        <location line="+205"/>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Runs</source>
        <translation>Läufe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Median steps to the optimal gait</source>
        <translation>Median der Schritte bis zur optimalen Gangart</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reached it</source>
        <translation>Erreicht</translation>
    </message>
    <message>
        <location line="-173"/>
        <source>Open experiment</source>
        <translation>Experiment öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Experiments (*.experiment.json);;All files (*)</source>
        <translation>Experimente (*.experiment.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Export the results into</source>
        <translation>Ergebnisse exportieren nach</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>All %1 runs done: computing the chart and the summary…</source>
        <translation>Alle %1 Läufe fertig: Diagramm und Zusammenfassung werden berechnet …</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 of %2 runs done</source>
        <translation>%1 von %2 Läufen fertig</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1 (as in the file)</source>
        <translation>%1 (wie in der Datei)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Values: &quot;%1&quot; is not a number</source>
        <translation>Werte: „%1“ ist keine Zahl</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Values: give at least one value, separated by commas</source>
        <translation>Werte: mindestens einen Wert angeben, durch Kommas getrennt</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Running %1 runs on the machine&apos;s cores…</source>
        <translation>%1 Läufe laufen auf den Kernen des Rechners…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cancelling after the runs under way…</source>
        <translation>Abbruch nach den laufenden Läufen…</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Cancelled before any run ended: nothing to show or export</source>
        <translation>Abgebrochen, bevor ein Lauf fertig war: nichts anzuzeigen oder zu exportieren</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cancelled: the chart and the table show the %1 runs that ended</source>
        <translation>Abgebrochen: Diagramm und Tabelle zeigen die %1 fertigen Läufe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Done: %1 runs in %2 s</source>
        <translation>Fertig: %1 Läufe in %2 s</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Greedy gait from the start (95 % CI)</source>
        <translation>Gierige Gangart ab dem Start (95-%-KI)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reward while learning (last %1 steps)</source>
        <translation>Belohnung beim Lernen (letzte %1 Schritte)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The seeds that ran to the end</source>
        <translation>Die Seeds, die bis zum Ende liefen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The optimal gait is the best cycle a planner with this value finds on the world (value iteration on its model); the median is over the runs whose greedy gait settled on it</source>
        <translation>Die optimale Gangart ist der beste Zyklus, den ein Planer mit diesem Wert in der Welt findet (Wertiteration auf ihrem Modell); der Median geht über die Läufe, deren gierige Gangart bei ihr blieb</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The share of the runs whose greedy gait settled on the optimal gait</source>
        <translation>Der Anteil der Läufe, deren gierige Gangart bei der optimalen Gangart blieb</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reward per step of the cycle the greedy policy walks from the world&apos;s start state after the last step, with the world&apos;s rewards: mean and 95 % confidence interval over the seeds</source>
        <translation>Belohnung pro Schritt des Zyklus, den die gierige Strategie nach dem letzten Schritt vom Startzustand der Welt aus läuft, mit den Belohnungen der Welt: Mittelwert und 95-%-Konfidenzintervall über die Seeds</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mean reward per step the exploring agent got over its last %1 steps (the chart&apos;s curve at its end), over the seeds. It exceeds the greedy gait when exploration took the agent into a better cycle than the one the greedy policy reaches from the start</source>
        <translation>Mittlere Belohnung pro Schritt, die der erkundende Agent in seinen letzten %1 Schritten bekam (die Kurve des Diagramms an ihrem Ende), über die Seeds. Sie liegt über der gierigen Gangart, wenn die Erkundung den Agenten in einen besseren Zyklus gebracht hat als den, den die gierige Strategie vom Start aus erreicht</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>no runs</source>
        <translation>keine Läufe</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>not reached</source>
        <translation>nicht erreicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (%2 – %3)</source>
        <translation>%1 (%2 – %3)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Run an experiment first</source>
        <translation>Zuerst ein Experiment starten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Nothing to export: the experiment was cancelled before any run ended</source>
        <translation>Nichts zu exportieren: das Experiment wurde abgebrochen, bevor ein Lauf fertig war</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a folder to export into</source>
        <translation>Einen Ordner für den Export wählen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 already holds files (%2): choose an empty folder or make a new one, so that an earlier export is neither overwritten nor mixed with this one</source>
        <translation>%1 enthält schon Dateien (%2): einen leeren Ordner wählen oder einen neuen anlegen, damit ein früherer Export weder überschrieben noch mit diesem vermischt wird</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Exported to %1</source>
        <translation>Exportiert nach %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;span style=&apos;color:#b00020&apos;&gt;%1&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#b00020&apos;&gt;%1&lt;/span&gt;</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::ExperimentJob</name>
    <message>
        <location filename="../app/gui/reports/experiment_job.cpp" line="+19"/>
        <source>an experiment is running</source>
        <translation>ein Experiment läuft</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::Exports</name>
    <message>
        <location filename="../app/gui/reports/exports.cpp" line="+45"/>
        <source>step %1</source>
        <translation>Schritt %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: the value table shows nothing yet</source>
        <translation>%1: die Wertetabelle zeigt noch nichts</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Value table exported to %1</source>
        <translation>Wertetabelle exportiert nach %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Learning curves exported to %1-*.%2</source>
        <translation>Lernkurven exportiert nach %1-*.%2</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Metrics exported to %1 and %2</source>
        <translation>Messwerte exportiert nach %1 und %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: this environment has no grid model to export</source>
        <translation>%1: diese Umgebung hat kein Gittermodell zum Exportieren</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Policy, V and Q exported to %1</source>
        <translation>Strategie, V und Q exportiert nach %1</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::LearningCurvesPanel</name>
    <message>
        <location filename="../app/gui/run/learning_curves_panel.cpp" line="+127"/>
        <source>Reward per step (moving average) by step</source>
        <translation>Belohnung pro Schritt (gleitender Mittelwert) nach Schritten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mean reward per step</source>
        <translation>Ø Belohnung je Schritt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Episode return and length</source>
        <translation>Ertrag und Länge der Episoden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Episodes</source>
        <translation>Episoden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bellman residual by step (log scale)</source>
        <translation>Bellman-Residuum nach Schritten (logarithmisch)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Bellman residual (log)</source>
        <translation>Bellman-Residuum (log)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exploration rate ε by step</source>
        <translation>Erkundungsrate ε nach Schritten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Exploration rate ε</source>
        <translation>Erkundungsrate ε</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+155"/>
        <source>return</source>
        <translation>Ertrag</translation>
    </message>
    <message>
        <location line="-153"/>
        <source>length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Distance (counts)</source>
        <translation>Strecke (Encoder-Schritte)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cumulative reward</source>
        <translation>Kumulierte Belohnung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cumulative reward by step: the distance in encoder counts</source>
        <translation>Kumulierte Belohnung nach Schritten: die Strecke in Encoder-Schritten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cumulative reward by step</source>
        <translation>Kumulierte Belohnung nach Schritten</translation>
    </message>
    <message>
        <location line="+110"/>
        <source>Episodes: return, length</source>
        <translation>Episoden: Ertrag, Länge</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>No episodes (continuing)</source>
        <translation>Keine Episoden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Episode return (left) and length (right) by episode</source>
        <translation>Ertrag (links) und Länge (rechts) je Episode</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Episodes: none, a continuing task</source>
        <translation>Episoden: keine, eine fortlaufende Aufgabe</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+1"/>
        <location line="+2"/>
        <location line="+4"/>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>reward per step</source>
        <translation>Belohnung pro Schritt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>distance (encoder counts)</source>
        <translation>Strecke (Encoder-Schritte)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>cumulative reward</source>
        <translation>kumulierte Belohnung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>episode</source>
        <translation>Episode</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>length (steps)</source>
        <translation>Länge (Schritte)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bellman residual</source>
        <translation>Bellman-Residuum</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>ε</source>
        <translation>ε</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::LearningSession</name>
    <message>
        <location filename="../app/gui/session/learning_session.cpp" line="+22"/>
        <source>%1 cannot learn on %2: %3, and this environment has none. Choose Q-learning or SARSA, which learn without one.</source>
        <translation>%1 kann nicht auf %2 lernen: %3, und diese Umgebung hat keins. Wählen Sie Q-Learning oder SARSA, die ohne Modell lernen.</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>The environment plugin &quot;%1&quot; is not loaded</source>
        <translation>Das Umgebungs-Plugin „%1“ ist nicht geladen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The algorithm plugin &quot;%1&quot; is not loaded</source>
        <translation>Das Algorithmus-Plugin „%1“ ist nicht geladen</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>The environment &quot;%1&quot; cannot take an edited world</source>
        <translation>Die Umgebung „%1“ kann keine bearbeitete Welt übernehmen</translation>
    </message>
    <message>
        <location line="+91"/>
        <source>This environment cannot take an edited world</source>
        <translation>Diese Umgebung kann keine bearbeitete Welt übernehmen</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::MainWindow</name>
    <message>
        <location filename="../app/gui/window/main_window.cpp" line="+54"/>
        <source>CrawlerLab</source>
        <translation>CrawlerLab</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>Choose a world and an algorithm</source>
        <translation>Welt und Algorithmus wählen</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Ready: the simulated crawler on the flat surface with value iteration, γ = 0.95 (its optimal 10-step gait needs 0.95). Press Run (Space).</source>
        <translation>Bereit: der simulierte Crawler auf dem flachen Untergrund mit Wertiteration, γ = 0,95 (seine optimale 10-Schritt-Gangart braucht 0,95). Starten drücken (Leertaste).</translation>
    </message>
    <message>
        <location line="+20"/>
        <location filename="../app/gui/window/main_window_files.cpp" line="+246"/>
        <source>Python agent %1: learning starts</source>
        <translation>Python-Agent %1: das Lernen beginnt</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>World %1 loaded: learning starts over</source>
        <translation>Welt %1 geladen: das Lernen beginnt von vorn</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Learning is running</source>
        <translation>Das Lernen läuft</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Learning is running. Start over with %1? What was learned so far is discarded.</source>
        <translation>Das Lernen läuft. Mit %1 neu beginnen? Was bisher gelernt wurde, wird verworfen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../app/gui/window/main_window_menus.cpp" line="+136"/>
        <source>&amp;Start over</source>
        <translation>&amp;Neu beginnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../app/gui/window/main_window_menus.cpp" line="+1"/>
        <source>&amp;Keep learning</source>
        <translation>&amp;Weiterlernen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Unknown algorithm &quot;%1&quot; (loaded: %2)</source>
        <translation>Unbekannter Algorithmus „%1“ (geladen: %2)</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Algorithm: %1</source>
        <translation>Algorithmus: %1</translation>
    </message>
    <message>
        <location line="+165"/>
        <source>Paused</source>
        <translation>Angehalten</translation>
    </message>
    <message>
        <location filename="../app/gui/window/main_window_files.cpp" line="+18"/>
        <source>%1 reloaded: learning starts over</source>
        <translation>%1 neu geladen: das Lernen beginnt von vorn</translation>
    </message>
    <message>
        <location filename="../app/gui/window/main_window.cpp" line="-133"/>
        <source>Remote mode needs the robot: connect to it in View → Robot link, or start the virtual robot there, then choose %1 again</source>
        <translation>Der Fernmodus braucht den Roboter: verbinden Sie sich unter Ansicht → Verbindung oder starten Sie dort den virtuellen Roboter, dann wählen Sie %1 erneut</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Remote mode: %1 learns on the robot at %2, one move per step</source>
        <translation>Fernmodus: %1 lernt auf dem Roboter an %2, ein Zug pro Schritt</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>%1: learning starts over</source>
        <translation>%1: das Lernen beginnt von vorn</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: applies from the next step</source>
        <translation>%1: gilt ab dem nächsten Schritt</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Environment changed: learning starts over</source>
        <translation>Umgebung geändert: das Lernen beginnt von vorn</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>The run stopped: %1</source>
        <translation>Der Lauf wurde angehalten: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/window/main_window_docks.cpp" line="+64"/>
        <source>Reward and world editor</source>
        <translation>Belohnungs- und Welteditor</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Robot link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <location line="+83"/>
        <source>The layout is as at the first start</source>
        <translation>Die Anordnung ist wie beim ersten Start</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Session world</source>
        <translation>Welt der Sitzung</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This environment computes its rewards itself (shown here read-only). Save it as a world file and open that to edit it.</source>
        <translation>Diese Umgebung berechnet ihre Belohnungen selbst (hier nur lesbar). Als Weltdatei speichern und diese öffnen, um sie zu bearbeiten.</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>World changed: learning starts over on the edited world</source>
        <translation>Welt geändert: das Lernen beginnt auf der bearbeiteten Welt von vorn</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reward changed: applies from the next step; what was learned stays</source>
        <translation>Belohnung geändert: gilt ab dem nächsten Schritt; das Gelernte bleibt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>World&apos;s name or description changed: what was learned stays</source>
        <translation>Name oder Beschreibung der Welt geändert: das Gelernte bleibt</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1[*] — CrawlerLab</source>
        <translation>%1[*] — CrawlerLab</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 at %2</source>
        <translation>%1 an %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>untitled world</source>
        <translation>unbenannte Welt</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The kinematic crawler on %1: watch it in the Robot view</source>
        <translation>Der kinematische Crawler auf %1: in der Roboteransicht zusehen</translation>
    </message>
    <message>
        <location filename="../app/gui/window/main_window_files.cpp" line="-196"/>
        <source>&amp;Open world file…</source>
        <translation>Weltdatei ö&amp;ffnen…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Save world</source>
        <translation>Welt &amp;speichern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save world &amp;as…</source>
        <translation>Welt speichern &amp;unter…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open sessio&amp;n…</source>
        <translation>S&amp;itzung öffnen…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Save sess&amp;ion…</source>
        <translation>Sitzung spei&amp;chern…</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&amp;%1 %2 — %3</source>
        <translation>&amp;%1 %2 — %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No recent files</source>
        <translation>Keine zuletzt geöffneten Dateien</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Clear the list</source>
        <translation>Liste &amp;leeren</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: cannot open the file: %2</source>
        <translation>%1: die Datei lässt sich nicht öffnen: %2</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>Quit during the experiment?</source>
        <translation>Während des Experiments beenden?</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>An experiment is running in the background (%1 of %2 runs done). Quitting ends it, and its results are lost.</source>
        <translation>Im Hintergrund läuft ein Experiment (%1 von %2 Läufen fertig). Beenden bricht es ab, und seine Ergebnisse gehen verloren.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Quit anyway</source>
        <translation>&amp;Trotzdem beenden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Keep running</source>
        <translation>&amp;Weiterlaufen lassen</translation>
    </message>
    <message>
        <location line="+30"/>
        <source> (%1 goes on learning)</source>
        <translation> (%1 lernt weiter)</translation>
    </message>
    <message>
        <location filename="../app/gui/window/main_window_menus.cpp" line="-107"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Run</source>
        <translation>&amp;Lauf</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1 (%2) is not available now</source>
        <translation>%1 (%2) ist jetzt nicht verfügbar</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (%2) is not available now: %3</source>
        <translation>%1 (%2) ist jetzt nicht verfügbar: %3</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show &amp;Q values</source>
        <translation>&amp;Q-Werte zeigen</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Four wedges per cell with the learned Q(s,a), for algorithms that learn Q (Q-learning, SARSA)</source>
        <translation>Vier Keile pro Zelle mit dem gelernten Q(s,a), für Verfahren, die Q lernen (Q-Learning, SARSA)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>this algorithm learns V, not Q (choose Q-learning or SARSA)</source>
        <translation>dieses Verfahren lernt V, nicht Q (wählen Sie Q-Learning oder SARSA)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&amp;Full screen</source>
        <translation>&amp;Vollbild</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Reset layout</source>
        <translation>Anordnung &amp;zurücksetzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The docks and the window as at the first start</source>
        <translation>Die Docks und das Fenster wie beim ersten Start</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Reset</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start over with seed %1? The %L2 steps learned so far are discarded.</source>
        <translation>Mit Seed %1 neu beginnen? Die %L2 bisher gelernten Schritte werden verworfen.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Reset with seed %1: learning starts over</source>
        <translation>Zurückgesetzt mit Seed %1: das Lernen beginnt von vorn</translation>
    </message>
    <message>
        <location filename="../app/gui/window/main_window_reports.cpp" line="+58"/>
        <source>Learning curves</source>
        <translation>Lernkurven</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>&amp;Export…</source>
        <translation>&amp;Exportieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg);;PDF-Dokument (*.pdf)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Value table…</source>
        <translation>&amp;Wertetabelle…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export the value table</source>
        <translation>Wertetabelle exportieren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Learning curves…</source>
        <translation>&amp;Lernkurven…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the learning curves</source>
        <translation>Lernkurven exportieren</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Metrics (CSV)…</source>
        <translation>&amp;Messwerte (CSV)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export the metrics</source>
        <translation>Messwerte exportieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Policy, V and Q…</source>
        <translation>&amp;Strategie, V und Q…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the policy, V and Q</source>
        <translation>Strategie, V und Q exportieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>JSON (*.json);;CSV (*.csv)</source>
        <translation>JSON (*.json);;CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Experiment…</source>
        <translation>&amp;Experiment…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sweep one parameter over values × seeds on every core, with mean and 95 % band</source>
        <translation>Einen Parameter über Werte × Seeds auf allen Kernen variieren, mit Mittelwert und 95-%-Band</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>The current setup: %1 with %2</source>
        <translation>Der aktuelle Aufbau: %1 mit %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The current setup: %1 (%2) with %3</source>
        <translation>Der aktuelle Aufbau: %1 (%2) mit %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (the world as saved, without the unsaved edits)</source>
        <translation> (die Welt wie gespeichert, ohne die ungespeicherten Änderungen)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>An experiment runs in the background: click to show it</source>
        <translation>Im Hintergrund läuft ein Experiment: Klicken zeigt es</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Experiment: %1 of %2 runs (%3 %)</source>
        <translation>Experiment: %1 von %2 Läufen (%3 %)</translation>
    </message>
    <message>
        <location filename="../app/gui/window/main_window_help.cpp" line="+68"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;User guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;About CrawlerLab</source>
        <translation>&amp;Über CrawlerLab</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>About CrawlerLab</source>
        <translation>Über CrawlerLab</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>CrawlerLab %1
A reinforcement-learning lab around the Crawler robot (Tokic, Fessler and Ertel).

Qt %2 (built with %3)
%4</source>
        <translation>CrawlerLab %1
Ein Labor für bestärkendes Lernen rund um den Crawler-Roboter (Tokic, Fessler und Ertel).

Qt %2 (gebaut mit %3)
%4</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Robot: none connected</source>
        <translation>Roboter: keiner verbunden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot firmware %1 at %2</source>
        <translation>Roboter-Firmware %1 an %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The user guide (user-guide.md) is neither installed nor in the source tree</source>
        <translation>Das Benutzerhandbuch (user-guide.md) ist weder installiert noch im Quellbaum</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+29"/>
        <source>The user guide: %1</source>
        <translation>Das Benutzerhandbuch: %1</translation>
    </message>
    <message>
        <location line="-18"/>
        <source>User guide</source>
        <translation>Benutzerhandbuch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No program to open Markdown files was found; the guide is %1</source>
        <translation>Es wurde kein Programm zum Öffnen von Markdown-Dateien gefunden; das Handbuch ist %1</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Keys</source>
        <translation>Tasten</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::ParameterEditor</name>
    <message>
        <location filename="../app/gui/run/parameter_editor.cpp" line="+98"/>
        <source>%1 takes numbers from %L2 to %L3: “%4” is not one, so it stays %L5</source>
        <translation>%1 erlaubt Zahlen von %L2 bis %L3: „%4“ gehört nicht dazu, es bleibt bei %L5</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::RobotPanel</name>
    <message>
        <location filename="../app/gui/robot/robot_panel.cpp" line="+102"/>
        <source>Connection</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>A serial port, or any path such as the virtual crawler&apos;s pseudo-terminal</source>
        <translation>Eine serielle Schnittstelle oder ein beliebiger Pfad wie das Pseudo-Terminal des virtuellen Crawlers</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Port</source>
        <translation>Schnittstelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Baud</source>
        <translation>Baud</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>carpet</source>
        <translation>Teppich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>slippery table</source>
        <translation>glatter Tisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>snow</source>
        <translation>Schnee</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>real time</source>
        <translation>Echtzeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>as fast as it runs</source>
        <translation>so schnell es geht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start virtual robot</source>
        <translation>Virtuellen Roboter starten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Starts crawlerlab-vcrawler (the robot&apos;s firmware in a simulated crawler) and connects to it; Disconnect stops it</source>
        <translation>Startet crawlerlab-vcrawler (die Firmware des Roboters in einem simulierten Crawler) und verbindet sich mit ihm; Trennen beendet ihn</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Surface</source>
        <translation>Untergrund</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed</source>
        <translation>Tempo</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Virtual robot: %1; its port is gone with it: start it again</source>
        <translation>Virtueller Roboter: %1; sein Port ist mit ihm verschwunden: bitte neu starten</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+165"/>
        <source>Virtual robot: %1</source>
        <translation>Virtueller Roboter: %1</translation>
    </message>
    <message>
        <location line="-157"/>
        <location filename="../app/gui/robot/robot_panel_tables.cpp" line="+89"/>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Start walking</source>
        <translation>Laufen starten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop walking</source>
        <translation>Laufen anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Download R and V</source>
        <translation>R und V herunterladen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Read counter</source>
        <translation>Zähler lesen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Upload R</source>
        <translation>R hochladen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Upload V</source>
        <translation>V hochladen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset learning</source>
        <translation>Lernen zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset counter</source>
        <translation>Zähler zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save to EEPROM</source>
        <translation>Im EEPROM speichern</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Set %1</source>
        <translation>%1 setzen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>γ</source>
        <translation>γ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ε</source>
        <translation>ε</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The learning rate of the robot&apos;s Q-learning</source>
        <translation>Die Lernrate des Q-Learnings auf dem Roboter</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The algorithm the robot learns with on board</source>
        <translation>Das Verfahren, mit dem der Roboter an Bord lernt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Set algorithm</source>
        <translation>Verfahren setzen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Set exploration</source>
        <translation>Erkundung setzen</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>in remote mode: %1</source>
        <translation>im Fernmodus: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>not connected: trying %1 every 2 s (Disconnect stops)</source>
        <translation>nicht verbunden: versuche %1 alle 2 s (Trennen beendet das)</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>The virtual robot was stopped</source>
        <translation>Der virtuelle Roboter wurde beendet</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Starting the virtual robot on %1…</source>
        <translation>Der virtuelle Roboter startet an %1…</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>%1 is in remote mode: the host&apos;s algorithm drives the robot</source>
        <translation>%1 ist im Fernmodus: das Verfahren des Rechners steuert den Roboter</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Remote mode has ended: connecting to %1 again</source>
        <translation>Der Fernmodus ist beendet: %1 wird wieder verbunden</translation>
    </message>
    <message>
        <location line="-189"/>
        <source>α</source>
        <translation>α</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Value iteration</source>
        <translation>Wertiteration</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+265"/>
        <source>Q-learning</source>
        <translation>Q-Learning</translation>
    </message>
    <message>
        <location line="-259"/>
        <source>Counter rule</source>
        <translation>Zählerregel</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+259"/>
        <source>ε-greedy</source>
        <translation>ε-greedy</translation>
    </message>
    <message>
        <location line="-257"/>
        <source>Counter rule: tries the moves it knows least, with a bonus in units of the rewards seen so far (the default after a reset); ε-greedy: the paper&apos;s rule</source>
        <translation>Zählerregel: versucht die Züge, die er am wenigsten kennt, mit einem Bonus in Einheiten der bisher gesehenen Belohnungen (die Vorgabe nach einem Reset); ε-greedy: die Regel des Artikels</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The seed of the robot&apos;s exploration: different seeds give different runs</source>
        <translation>Der Startwert der Erkundung des Roboters: verschiedene Startwerte ergeben verschiedene Läufe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Set seed</source>
        <translation>Startwert setzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Telemetry: every step</source>
        <translation>Telemetrie: jeder Schritt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot reports each step: the chart of c and the shown R follow it live</source>
        <translation>Der Roboter meldet jeden Schritt: das Diagramm von c und das angezeigte R folgen ihm live</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Download R and V every refresh</source>
        <translation>R und V bei jeder Aktualisierung herunterladen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Keeps the value table on the robot&apos;s current V and R</source>
        <translation>Hält die Wertetabelle auf dem aktuellen V und R des Roboters</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>connected: firmware %1.%2, %3x%4</source>
        <translation>verbunden: Firmware %1.%2, %3x%4</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, lab robot</source>
        <translation>%1, Laborroboter</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Link: frames good %1, bad %2, retried %3; %4 bytes/s</source>
        <translation>Verbindung: Rahmen gut %1, fehlerhaft %2, wiederholt %3; %4 Byte/s</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Choose a port or type a path</source>
        <translation>Eine Schnittstelle wählen oder einen Pfad eingeben</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Connecting to %1…</source>
        <translation>Verbinde mit %1…</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/robot/robot_panel_tables.cpp" line="-42"/>
        <source>%n telemetry frame(s) lost: downloading R and V again</source>
        <translation>
            <numerusform>%n Telemetrie-Rahmen verloren: R und V werden neu heruntergeladen</numerusform>
            <numerusform>%n Telemetrie-Rahmen verloren: R und V werden neu heruntergeladen</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/robot/robot_panel.cpp" line="+24"/>
        <source>Servo fault: %1; the move is not learned from</source>
        <translation>Servofehler: %1; aus diesem Zug wird nicht gelernt</translation>
    </message>
    <message>
        <location filename="../app/gui/robot/robot_panel_tables.cpp" line="+12"/>
        <source>Upload R needs a connected robot and a world of its grid (%1x%2)</source>
        <translation>R hochladen braucht einen verbundenen Roboter und eine Welt mit seinem Gitter (%1x%2)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Upload V needs a connected robot and values of its grid (%1x%2)</source>
        <translation>V hochladen braucht einen verbundenen Roboter und Werte für sein Gitter (%1x%2)</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>the virtual robot on %1</source>
        <translation>dem virtuellen Roboter auf %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the robot&apos;s R and V from %1 (firmware %2), downloaded at %3</source>
        <translation>R und V des Roboters von %1 (Firmware %2), heruntergeladen um %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>R, V from %2 · firmware %3 · %1</source>
        <translation>R, V von %2 · Firmware %3 · %1</translation>
    </message>
    <message>
        <location filename="../app/gui/robot/robot_panel.cpp" line="+107"/>
        <source>This robot has no counter rule (its firmware does not announce it): it explores ε-greedily</source>
        <translation>Dieser Roboter hat keine Zählerregel (seine Firmware meldet sie nicht): er erkundet ε-greedy</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Remote mode drives the robot at %1: choose another Kind in the setup panel to give it back to this panel</source>
        <translation>Der Fernmodus steuert den Roboter an %1: Wählen Sie im Einrichtungsbereich eine andere Art, um ihn diesem Bereich zurückzugeben</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Trying %1 every 2 s: Connect tries at once and says how it went, Disconnect stops trying</source>
        <translation>Versucht %1 alle 2 s: Verbinden versucht es sofort und sagt, wie es ausging, Trennen beendet die Versuche</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connects to the robot at the chosen port</source>
        <translation>Verbindet mit dem Roboter am gewählten Anschluss</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Closes the link to the robot; a virtual robot started here is stopped</source>
        <translation>Trennt die Verbindung zum Roboter; ein hier gestarteter virtueller Roboter wird beendet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>crawlerlab-vcrawler is not found next to this program</source>
        <translation>crawlerlab-vcrawler liegt nicht neben diesem Programm</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>value iteration</source>
        <translation>Wertiteration</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>counter rule</source>
        <translation>Zählerregel</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1, %2, %9; γ %3, ε %4, α %5; steps %6, state %7; counter c = %8</source>
        <translation>%1, %2, %9; γ %3, ε %4, α %5; Schritte %6, Zustand %7; Zähler c = %8</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>walking</source>
        <translation>läuft</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>standing</source>
        <translation>steht</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::RobotView</name>
    <message>
        <location filename="../app/gui/robot/robot_view.cpp" line="+29"/>
        <source>The crawler in side view (x forward, z up): body, arm, hand and the tip (magenta when it touches the ground and pushes). The counter shows the distance travelled.</source>
        <translation>Der Crawler in Seitenansicht (x vorwärts, z aufwärts): Körper, Arm, Hand und die Spitze (magenta, wenn sie den Boden berührt und schiebt). Der Zähler zeigt die zurückgelegte Strecke.</translation>
    </message>
    <message>
        <location line="+88"/>
        <source>This environment has no robot to draw. The reward-table crawler and the kinematic crawler (Environment: Kind) are drawn here as they learn.</source>
        <translation>Diese Umgebung hat keinen Roboter zum Zeichnen. Der Crawler mit Belohnungstabelle und der kinematische Crawler (Umgebung: Art) werden hier beim Lernen gezeichnet.</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>step %1</source>
        <translation>Schritt %1</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::RunCommands</name>
    <message>
        <location filename="../app/gui/run/run_commands.cpp" line="+37"/>
        <source>Running with %1 ms between steps</source>
        <translation>Läuft mit %1 ms zwischen den Schritten</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Running at full speed</source>
        <translation>Läuft mit voller Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Paused</source>
        <translation>Angehalten</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::RunControls</name>
    <message>
        <location filename="../app/gui/run/run_controls.cpp" line="+25"/>
        <source>&amp;Next iteration</source>
        <translation>&amp;Nächste Iteration</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>One learning step (one action and one sweep)</source>
        <translation>Ein Lernschritt (eine Aktion und ein Durchlauf)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Run</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Run with the delay set on the slider; Space again pauses</source>
        <translation>Mit der am Schieberegler eingestellten Verzögerung laufen; erneut Leertaste hält an</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Full speed</source>
        <translation>&amp;Volle Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Run as fast as the computer can</source>
        <translation>So schnell laufen, wie der Rechner kann</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stop after the step in progress</source>
        <translation>Nach dem laufenden Schritt anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rese&amp;t</source>
        <translation>&amp;Zurücksetzen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Forget what was learned and start over with the seed</source>
        <translation>Das Gelernte vergessen und mit dem Seed von vorn beginnen</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Delay</source>
        <translation>Verzögerung</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Pause between two steps of a timed run, 0 to 1000 ms</source>
        <translation>Pause zwischen zwei Schritten eines getakteten Laufs, 0 bis 1000 ms</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+2"/>
        <location line="+3"/>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>learning runs; Pause (P) first</source>
        <translation>das Lernen läuft; zuerst Anhalten (P)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>it runs at full speed already</source>
        <translation>es läuft schon mit voller Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>nothing is running</source>
        <translation>nichts läuft</translation>
    </message>
    <message>
        <location line="-37"/>
        <location line="+42"/>
        <source>Step %1</source>
        <translation>Schritt %1</translation>
    </message>
    <message>
        <location line="-40"/>
        <location line="+41"/>
        <source>Episode %1</source>
        <translation>Episode %1</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::ScriptChooser</name>
    <message>
        <location filename="../app/gui/run/script_chooser.cpp" line="+18"/>
        <source>no file chosen</source>
        <translation>keine Datei gewählt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose…</source>
        <translation>Wählen…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The .py file whose class Agent learns (docs/python.md)</source>
        <translation>Die .py-Datei, deren Klasse Agent lernt (docs/python.md)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reload</source>
        <translation>Neu laden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Read the file again after editing it; learning starts over</source>
        <translation>Die Datei nach dem Bearbeiten neu einlesen; das Lernen beginnt von vorn</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Choose a Python agent</source>
        <translation>Einen Python-Agenten wählen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Python agents (*.py);;All files (*)</source>
        <translation>Python-Agenten (*.py);;Alle Dateien (*)</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::ServoView</name>
    <message>
        <location filename="../app/gui/robot/servo_view.cpp" line="+18"/>
        <source>Servos</source>
        <translation>Servos</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Load</source>
        <translation>Last</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Voltage</source>
        <translation>Spannung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Temperature</source>
        <translation>Temperatur</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Load: percent of the maximum torque, counter-clockwise positive</source>
        <translation>Last: Prozent des maximalen Drehmoments, gegen den Uhrzeigersinn positiv</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Arm (ID %1)</source>
        <translation>Arm (ID %1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hand (ID %1)</source>
        <translation>Hand (ID %1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Servo %1</source>
        <translation>Servo %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no answer</source>
        <translation>keine Antwort</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+14"/>
        <source>overload</source>
        <translation>Überlast</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>stalled</source>
        <translation>blockiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>servo error</source>
        <translation>Servofehler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fault %1</source>
        <translation>Fehler %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>input voltage</source>
        <translation>Eingangsspannung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>angle limit</source>
        <translation>Winkelgrenze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>overheating</source>
        <translation>Überhitzung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>range</source>
        <translation>Wertebereich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>checksum</source>
        <translation>Prüfsumme</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>instruction</source>
        <translation>Befehl</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No servo status yet</source>
        <translation>Noch kein Servostatus</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>not answering</source>
        <translation>antwortet nicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>torque off</source>
        <translation>Drehmoment aus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>moving</source>
        <translation>bewegt sich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>holding</source>
        <translation>hält</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, error: %2</source>
        <translation>%1, Fehler: %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 V</source>
        <translation>%1 V</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 °C</source>
        <translation>%1 °C</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Faults %1, bus timeouts %2, retries %3</source>
        <translation>Fehler %1, Bus-Zeitüberschreitungen %2, Wiederholungen %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1; last fault: %2</source>
        <translation>%1; letzter Fehler: %2</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::SessionFiles</name>
    <message>
        <location filename="../app/gui/session/session_files.cpp" line="+50"/>
        <source>Session saved to %1, but without what %2 learned: it cannot take learned tables back, so reopening the session restores the setup and learning starts again from step 0</source>
        <translation>Sitzung gespeichert in %1, aber ohne das, was %2 gelernt hat: es kann gelernte Tabellen nicht zurücknehmen, daher stellt das Öffnen der Sitzung nur den Aufbau wieder her, und das Lernen beginnt wieder bei Schritt 0</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Session saved to %1</source>
        <translation>Sitzung gespeichert in %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Save session</source>
        <translation>Sitzung speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sessions (%1)</source>
        <translation>Sitzungen (%1)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Open session</source>
        <translation>Sitzung öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sessions (%1);;All files (*)</source>
        <translation>Sitzungen (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>it cannot take learned tables back</source>
        <translation>es kann gelernte Tabellen nicht zurücknehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: the setup is restored, but not what %2 learned in the %3 steps saved (%4): it starts again from step 0</source>
        <translation>%1: Der Aufbau ist wiederhergestellt, aber nicht, was %2 in den gespeicherten %3 Schritten gelernt hat (%4): es beginnt wieder bei Schritt 0</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Session %1 reopened at step %2</source>
        <translation>Sitzung %1 bei Schritt %2 wieder geöffnet</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::SetupPanel</name>
    <message>
        <location filename="../app/gui/run/setup_panel.cpp" line="+40"/>
        <source>Environment</source>
        <translation>Umgebung</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>World</source>
        <translation>Welt</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+15"/>
        <source>Algorithm</source>
        <translation>Algorithmus</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Seed of the agent&apos;s and the world&apos;s random numbers; applies at the next Reset, and the same seed repeats the same run</source>
        <translation>Seed der Zufallszahlen von Agent und Welt; gilt ab dem nächsten Zurücksetzen, und derselbe Seed wiederholt denselben Lauf</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>
The window starts with γ = 0.95: on the flat surface the paper&apos;s γ = 0.9 learns a slower 8-step gait (0.375 per step).</source>
        <translation>
Das Fenster startet mit γ = 0,95: auf dem flachen Untergrund lernt das γ = 0,9 des Artikels eine langsamere 8-Schritt-Gangart (0,375 pro Schritt).</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::StuckCallWatch</name>
    <message>
        <location filename="../app/gui/run/stuck_call_watch.cpp" line="+39"/>
        <source>The agent %1</source>
        <translation>Der Agent %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The environment %1</source>
        <translation>Die Umgebung %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 has not returned from %2() for %3 s</source>
        <translation>%1 ist seit %3 s nicht aus %2() zurückgekehrt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(its time limit: %L1 s)</source>
        <translation>(Zeitlimit: %L1 s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1; the run goes on when it returns</source>
        <translation>%1; der Lauf geht weiter, sobald der Aufruf zurückkehrt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1; the run pauses when it returns</source>
        <translation>%1; der Lauf pausiert, sobald der Aufruf zurückkehrt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1; Reset and a new run are refused until it returns</source>
        <translation>%1; Zurücksetzen und ein neuer Lauf sind erst möglich, wenn der Aufruf zurückkehrt</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::TableSourceNote</name>
    <message>
        <location filename="../app/gui/run/table_source_note.cpp" line="+24"/>
        <source>Show the run&apos;s tables</source>
        <translation>Tabellen des Laufs zeigen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The value table shows what the algorithm below learns again</source>
        <translation>Die Wertetabelle zeigt wieder, was das Verfahren unten lernt</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The value table shows %1, not the run set up below.</source>
        <translation>Die Wertetabelle zeigt %1, nicht den unten eingestellten Lauf.</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::ValueTableView</name>
    <message>
        <location filename="../app/gui/run/value_table_view.cpp" line="+53"/>
        <source>V(s) per state: blue positive, red negative. Arrows: the greedy actions (all ties); dashed and hollow: not tried yet. ⊙: the policy cycle from the current state (amber frame).</source>
        <translation>V(s) pro Zustand: blau positiv, rot negativ. Pfeile: die gierigen Aktionen (alle Gleichstände); gestrichelt und hohl: noch nicht versucht. ⊙: der Strategiezyklus ab dem aktuellen Zustand (oranger Rahmen).</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>No run yet</source>
        <translation>Noch kein Lauf</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No model of this environment: the policy cycle cannot be computed</source>
        <translation>Kein Modell dieser Umgebung: der Strategiezyklus kann nicht berechnet werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No policy yet</source>
        <translation>Noch keine Strategie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The greedy path from the current state ends: no policy cycle</source>
        <translation>Der gierige Pfad ab dem aktuellen Zustand endet: kein Strategiezyklus</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Policy cycle ⊙: 1 step, average reward %1 per step</source>
        <translation>Strategiezyklus ⊙: 1 Schritt, mittlere Belohnung %1 pro Schritt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Policy cycle ⊙: %1 steps, average reward %2 per step</source>
        <translation>Strategiezyklus ⊙: %1 Schritte, mittlere Belohnung %2 pro Schritt</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Q(s,a) per wedge · heavy outline: greedy · hatched: not tried yet · amber: current state</source>
        <translation>Q(s,a) je Keil · kräftiger Rand: gierig · schraffiert: unversucht · orange: aktueller Zustand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>V(s) · arrows: greedy actions (ties all shown) · dashed, hollow head: not tried yet · amber: current state</source>
        <translation>V(s) · Pfeile: gierige Aktionen (alle Gleichstände) · gestrichelt, hohl: unversucht · orange: aktueller Zustand</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::VirtualRobot</name>
    <message>
        <location filename="../app/gui/robot/virtual_robot.cpp" line="+37"/>
        <source>the virtual robot made no terminal within %1 s</source>
        <translation>der virtuelle Roboter hat binnen %1 s kein Terminal angelegt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 does not start: %2</source>
        <translation>%1 startet nicht: %2</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>%1 is not found next to this program (set CRAWLERLAB_VCRAWLER to its path)</source>
        <translation>%1 liegt nicht neben diesem Programm (setzen Sie CRAWLERLAB_VCRAWLER auf seinen Pfad)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no temporary folder for the virtual robot: %1</source>
        <translation>kein temporärer Ordner für den virtuellen Roboter: %1</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>the virtual robot crashed</source>
        <translation>der virtuelle Roboter ist abgestürzt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the virtual robot ended (exit code %1)</source>
        <translation>der virtuelle Roboter hat sich beendet (Exit-Code %1)</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::WorldAutosave</name>
    <message>
        <location filename="../app/gui/world/world_autosave.cpp" line="+131"/>
        <source>cannot create the folder</source>
        <translation>der Ordner kann nicht angelegt werden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The autosave %1 could not be written: %2</source>
        <translation>Die automatische Sicherung %1 konnte nicht geschrieben werden: %2</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::WorldChooser</name>
    <message>
        <location filename="../app/gui/world/world_chooser.cpp" line="+20"/>
        <source>Open world file…</source>
        <translation>Weltdatei öffnen…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The grid world: a preset (flat and rough are the paper&apos;s crawler surfaces) or a world file (*.world.json)</source>
        <translation>Die Gitterwelt: eine Vorgabe (flat und rough sind die Crawler-Untergründe des Artikels) oder eine Weltdatei (*.world.json)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none: this kind computes its world</source>
        <translation>keine: diese Art berechnet ihre Welt</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 (edited)</source>
        <translation>%1 (geändert)</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Open world file</source>
        <translation>Weltdatei öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>World files (*.world.json *.json);;All files (*)</source>
        <translation>Weltdateien (*.world.json *.json);;Alle Dateien (*)</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::WorldDocument</name>
    <message>
        <location filename="../app/gui/world/world_document.cpp" line="+7"/>
        <source>free</source>
        <translation>frei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>wall</source>
        <translation>Wand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>terminal</source>
        <translation>Endzustand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cliff</source>
        <translation>Klippe</translation>
    </message>
    <message>
        <location line="+87"/>
        <source>Reward %1 of (%2, %3) = %4</source>
        <translation>Belohnung %1 von (%2, %3) = %4</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Cell (%1, %2) made %3</source>
        <translation>Zelle (%1, %2) wird %3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Arrival reward of (%1, %2) = %3</source>
        <translation>Ankunftsbelohnung von (%1, %2) = %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Size %1 x %2</source>
        <translation>Größe %1 x %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Slip = %1</source>
        <translation>Rutschen = %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Name = %1</source>
        <translation>Name = %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Description changed</source>
        <translation>Beschreibung geändert</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Edges block</source>
        <translation>Ränder sperren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Edges bounce</source>
        <translation>Ränder prallen ab</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Preset %1</source>
        <translation>Vorgabe %1</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::WorldEditorPanel</name>
    <message>
        <location filename="../app/gui/world/world_editor_panel.cpp" line="+93"/>
        <source>Rewards</source>
        <translation>Belohnungen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Click a triangle to edit the reward of that action</source>
        <translation>Ein Dreieck anklicken, um die Belohnung dieser Aktion zu bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free</source>
        <translation>Frei</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paint free cells</source>
        <translation>Freie Zellen malen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wall</source>
        <translation>Wand</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paint walls: no move goes into them</source>
        <translation>Wände malen: kein Zug führt hinein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Move the start cell</source>
        <translation>Die Startzelle verschieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Terminal</source>
        <translation>Endzustand</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paint terminals: arriving ends the episode</source>
        <translation>Endzustände malen: Ankunft beendet die Episode</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cliff</source>
        <translation>Klippe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paint cliffs: arriving sends the agent back to the start</source>
        <translation>Klippen malen: Ankunft schickt den Agenten zurück zum Start</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The world&apos;s name: the window&apos;s title and a saved file show it</source>
        <translation>Der Name der Welt: der Fenstertitel und eine gespeicherte Datei zeigen ihn</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>What the world is and where it comes from, saved in its file</source>
        <translation>Was die Welt ist und woher sie kommt, in ihrer Datei gespeichert</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Probability that a move goes sideways instead</source>
        <translation>Wahrscheinlichkeit, dass ein Zug stattdessen seitwärts geht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Block (not an action)</source>
        <translation>Sperren (keine Aktion)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bounce (stay in place)</source>
        <translation>Abprallen (an Ort und Stelle bleiben)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Paid on arriving in the selected cell, on top of the move&apos;s reward</source>
        <translation>Wird bei Ankunft in der gewählten Zelle zusätzlich zur Belohnung des Zugs gezahlt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose a preset</source>
        <translation>Eine Vorgabe wählen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Load preset</source>
        <translation>Vorgabe laden</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Description</source>
        <translation>Beschreibung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Size (rows x cols)</source>
        <translation>Größe (Zeilen x Spalten)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Slip</source>
        <translation>Rutschen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edges</source>
        <translation>Ränder</translation>
    </message>
    <message>
        <location line="-120"/>
        <source>Arrival reward</source>
        <translation>Ankunftsbelohnung</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>World: name, size, slip, edges, presets</source>
        <translation>Welt: Name, Größe, Rutschen, Ränder, Vorlagen</translation>
    </message>
    <message>
        <location line="+136"/>
        <source>Preset</source>
        <translation>Vorgabe</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::WorldFiles</name>
    <message>
        <location filename="../app/gui/world/world_files.cpp" line="+33"/>
        <source>Open world file</source>
        <translation>Weltdatei öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>World files (%1 *.json);;All files (*)</source>
        <translation>Weltdateien (%1 *.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>World saved to %1</source>
        <translation>Welt gespeichert in %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Save world</source>
        <translation>Welt speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>World files (%1)</source>
        <translation>Weltdateien (%1)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Unsaved world edits</source>
        <translation>Ungespeicherte Änderungen an der Welt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The world has edits that are not saved. Save them before they are lost?</source>
        <translation>Die Welt hat nicht gespeicherte Änderungen. Vor dem Verlust speichern?</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+36"/>
        <source>&amp;Discard</source>
        <translation>&amp;Verwerfen</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Recovered, they open as unsaved edits of %1; Save writes them there.</source>
        <translation>Wiederhergestellt öffnen sie sich als ungespeicherte Änderungen von %1; Speichern schreibt sie dorthin.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recovered, they open as unsaved edits; Save asks for a file.</source>
        <translation>Wiederhergestellt öffnen sie sich als ungespeicherte Änderungen; Speichern fragt nach einer Datei.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Recover unsaved world edits?</source>
        <translation>Ungespeicherte Änderungen an der Welt wiederherstellen?</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CrawlerLab did not close normally. The world &quot;%1&quot; has edits that were not saved (autosaved %2).

%3</source>
        <translation>CrawlerLab wurde nicht normal beendet. Die Welt „%1“ hat Änderungen, die nicht gespeichert wurden (automatisch gesichert %2).

%3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Recover</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The autosaved world edits were discarded</source>
        <translation>Die automatisch gesicherten Änderungen an der Welt wurden verworfen</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Recovered edits</source>
        <translation>Wiederhergestellte Änderungen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Recovered the unsaved world edits; their file %1 is gone, so Save asks for a new one</source>
        <translation>Die ungespeicherten Änderungen an der Welt wurden wiederhergestellt; ihre Datei %1 gibt es nicht mehr, daher fragt Speichern nach einer neuen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Recovered the unsaved world edits (autosaved %1)</source>
        <translation>Die ungespeicherten Änderungen an der Welt wurden wiederhergestellt (automatisch gesichert %1)</translation>
    </message>
</context>
<context>
    <name>crawlerlab::gui::WorldGridEditor</name>
    <message>
        <location filename="../app/gui/world/world_grid_editor.cpp" line="-175"/>
        <source>R(s,a): click a cell&apos;s up, down, left or right triangle and type a number (Enter applies, Esc cancels). Arrow keys move between cells, Ctrl+arrow picks the triangle of that direction.</source>
        <translation>R(s,a): das obere, untere, linke oder rechte Dreieck einer Zelle anklicken und eine Zahl eingeben (Eingabetaste übernimmt, Esc bricht ab). Pfeiltasten wechseln die Zelle, Strg+Pfeil wählt das Dreieck dieser Richtung.</translation>
    </message>
</context>
<context>
    <name>crawlerlab::robot::RobotMonitor</name>
    <message>
        <location filename="../robotlink/robot_monitor.cpp" line="+19"/>
        <source>a value out of its range (OutOfRange)</source>
        <translation>ein Wert außerhalb seines Bereichs (OutOfRange)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>it is busy, e.g. walking on its own (Busy)</source>
        <translation>er ist beschäftigt, z. B. läuft er selbst (Busy)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>its firmware cannot do that (Unsupported)</source>
        <translation>seine Firmware kann das nicht (Unsupported)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>another protocol version (BadVersion)</source>
        <translation>eine andere Protokollversion (BadVersion)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>disconnected: no answer after %1 attempts</source>
        <translation>getrennt: keine Antwort nach %1 Versuchen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>disconnected: no answer to %1 table reads</source>
        <translation>getrennt: keine Antwort auf %1 Tabellenlesungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>disconnected: the serial port went away</source>
        <translation>getrennt: die serielle Schnittstelle ist weg</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the robot refused: %1</source>
        <translation>der Roboter lehnte ab: %1</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
    <message>
        <location line="+36"/>
        <location line="+175"/>
        <source>%1 failed: %2</source>
        <translation>%1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <location line="-139"/>
        <source>Connecting failed: %1</source>
        <translation>Verbinden fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Start walking</source>
        <translation>Laufen starten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Walking started</source>
        <translation>Laufen gestartet</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stop walking</source>
        <translation>Laufen anhalten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Walking stopped</source>
        <translation>Laufen angehalten</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Reset counter</source>
        <translation>Zähler zurücksetzen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Counter reset</source>
        <translation>Zähler zurückgesetzt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Reset learning</source>
        <translation>Lernen zurücksetzen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Learning reset: R and V cleared</source>
        <translation>Lernen zurückgesetzt: R und V gelöscht</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save to EEPROM</source>
        <translation>Im EEPROM speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Saved in the robot&apos;s EEPROM</source>
        <translation>Im EEPROM des Roboters gespeichert</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Read counter</source>
        <translation>Zähler lesen</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Servo status</source>
        <translation>Servostatus</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Download</source>
        <translation>Herunterladen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>R and V downloaded</source>
        <translation>R und V heruntergeladen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Upload failed: V of state %1 is %2, outside what the robot holds (-32768 to 32767.99998)</source>
        <translation>Hochladen fehlgeschlagen: V von Zustand %1 ist %2, außerhalb dessen, was der Roboter speichern kann (-32768 bis 32767.99998)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Upload</source>
        <translation>Hochladen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Tables uploaded</source>
        <translation>Tabellen hochgeladen</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Set γ</source>
        <translation>γ setzen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>γ set</source>
        <translation>γ gesetzt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Set ε</source>
        <translation>ε setzen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ε set</source>
        <translation>ε gesetzt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Set α</source>
        <translation>α setzen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>α set</source>
        <translation>α gesetzt</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Set algorithm</source>
        <translation>Algorithmus setzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Algorithm set</source>
        <translation>Algorithmus gesetzt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Set exploration</source>
        <translation>Erkundung setzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Exploration set</source>
        <translation>Erkundung gesetzt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Set seed</source>
        <translation>Startwert setzen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Seed set</source>
        <translation>Startwert gesetzt</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+2"/>
        <source>Telemetry on</source>
        <translation>Telemetrie an</translation>
    </message>
    <message>
        <location line="-2"/>
        <location line="+2"/>
        <source>Telemetry off</source>
        <translation>Telemetrie aus</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Telemetry</source>
        <translation>Telemetrie</translation>
    </message>
</context>
</TS>
