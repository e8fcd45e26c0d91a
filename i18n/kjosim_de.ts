<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>ChangeMarks</name>
    <message>
        <source> on</source>
        <translation> an</translation>
    </message>
    <message>
        <source> to %1 s</source>
        <translation> bis %1 s</translation>
    </message>
    <message>
        <source>towards extension</source>
        <translation>in Streckrichtung</translation>
    </message>
    <message>
        <source>towards flexion</source>
        <translation>in Beugerichtung</translation>
    </message>
    <message>
        <source>Push on the knee from t = %1 s%2, peak %3 N·m (%4)</source>
        <translation>Stoß auf das Knie ab t = %1 s%2, Spitze %3 N·m (%4)</translation>
    </message>
    <message>
        <source>push %1 N·m</source>
        <translation>Stoß %1 N·m</translation>
    </message>
    <message numerus="yes">
        <source>%n pushes</source>
        <translation>
            <numerusform>%n Stoß</numerusform>
            <numerusform>%n Stöße</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n push(es) from t = %1 s to %2 s (of %3 in the run)</source>
        <translation>
            <numerusform>%n Stoß von t = %1 s bis %2 s (von %3 im Lauf)</numerusform>
            <numerusform>%n Stöße von t = %1 s bis %2 s (von %3 im Lauf)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 = %2 from t = %3 s (applied during the run)</source>
        <translation>%1 = %2 ab t = %3 s (während des Laufs übernommen)</translation>
    </message>
    <message numerus="yes">
        <source>%n changes</source>
        <translation>
            <numerusform>%n Änderung</numerusform>
            <numerusform>%n Änderungen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n controller change(s) from t = %1 s to %2 s (of %3 in the run, marked in at most %4 groups)</source>
        <translation>
            <numerusform>%n Regleränderung von t = %1 s bis %2 s (von %3 im Lauf, in höchstens %4 Gruppen markiert)</numerusform>
            <numerusform>%n Regleränderungen von t = %1 s bis %2 s (von %3 im Lauf, in höchstens %4 Gruppen markiert)</numerusform>
        </translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <source>Emergency stop at t = %1 s: motor current set to 0 A</source>
        <translation>Not-Halt bei t = %1 s: Motorstrom auf 0 A gesetzt</translation>
    </message>
</context>
<context>
    <name>ChartTable</name>
    <message>
        <source>stops 0°, 120°</source>
        <translation>Anschläge 0°, 120°</translation>
    </message>
    <message>
        <source>How far the knee is from where the exercise wants it, in degrees: the desired angle
θd minus the knee&apos;s angle θ. Positive: the knee lags behind a bending movement.</source>
        <translation>Wie weit das Knie von der Stelle entfernt ist, an der die Übung es haben will, in Grad: der Sollwinkel
θd minus der Kniewinkel θ. Positiv: das Knie bleibt hinter einer Beugebewegung zurück.</translation>
    </message>
    <message>
        <source>ψ̂ (&quot;psi hat&quot;) are the controller&apos;s running estimates of what it does not know about
the leg and the orthosis -- friction, gravity and the patient&apos;s own torque, each divided
by the motor&apos;s torque constant, so in amperes. The controller learns them during the run
and uses them to add the current these effects need. They need not settle at the true
values for the knee to track well.</source>
        <translation>ψ̂ („psi Dach“) sind die laufenden Schätzwerte des Reglers für das, was er über
Bein und Orthese nicht weiß -- Reibung, Schwerkraft und das eigene Moment des Patienten, jeweils geteilt
durch die Drehmomentkonstante des Motors, also in Ampere. Der Regler lernt sie während des Laufs
und gibt damit den Strom dazu, den diese Einflüsse brauchen. Sie müssen sich nicht bei den wahren
Werten einpendeln, damit das Knie gut folgt.</translation>
    </message>
    <message>
        <source>effort</source>
        <translation>Auslastung</translation>
    </message>
    <message>
        <source>effort [% of limit]</source>
        <translation>Auslastung [% der Grenze]</translation>
    </message>
    <message>
        <source>motor limit 100 %</source>
        <translation>Motorgrenze 100 %</translation>
    </message>
    <message>
        <source>How hard the motor works: its current as a share of the drive&apos;s limit (100 % = i_max).
Near 100 % the motor has nothing left to correct with; long stretches there mean the
exercise asks more than the device can give this patient.</source>
        <translation>Wie stark der Motor arbeitet: sein Strom als Anteil der Grenze des Antriebs (100 % = i_max).
Nahe 100 % hat der Motor nichts mehr zum Korrigieren übrig; lange Strecken dort bedeuten, dass die
Übung mehr verlangt, als das Gerät diesem Patienten geben kann.</translation>
    </message>
    <message>
        <source>The patient&apos;s own knee torque τk (the profile&apos;s human-torque model: effort, tremor,
spasms, spasticity) and the pushes of the Leg tab τext (a drag, Spasm now, Resists / Helps),
in the direction of the motor&apos;s positive torque (towards larger θ). The controller measures neither;
the CSV columns are %1 and %2.</source>
        <translation>Das eigene Kniemoment des Patienten τk (das Modell des Profils: Kraft, Tremor,
Spasmen, Spastik) und die Stöße des Reiters Bein τext (Ziehen, Spasmus jetzt, Widersteht / Hilft),
in Richtung des positiven Motormoments (zu größerem θ). Der Regler misst keines von beiden;
die CSV-Spalten sind %1 und %2.</translation>
    </message>
    <message>
        <source>Knee angle</source>
        <translation>Kniewinkel</translation>
    </message>
    <message>
        <source>Tracking error  e = θd − θ</source>
        <translation>Nachführfehler  e = θd − θ</translation>
    </message>
    <message>
        <source>Combined error s (sliding surface)</source>
        <translation>Kombinierter Fehler s (Gleitfläche)</translation>
    </message>
    <message>
        <source>What the controller learned (estimates)</source>
        <translation>Was der Regler gelernt hat (Schätzwerte)</translation>
    </message>
    <message>
        <source>Motor effort</source>
        <translation>Motorauslastung</translation>
    </message>
    <message>
        <source>Motor current i</source>
        <translation>Motorstrom i</translation>
    </message>
    <message>
        <source>Torques τk, τext</source>
        <translation>Momente τk, τext</translation>
    </message>
</context>
<context>
    <name>ChartsPanel</name>
    <message>
        <source>Hover: read values · drag: zoom · right-drag: pan · wheel: zoom · double-click: whole run</source>
        <translation>Zeigen: Werte lesen · Ziehen: zoomen · rechts ziehen: verschieben · Rad: zoomen · Doppelklick: ganzer Lauf</translation>
    </message>
    <message>
        <source>Error scale after start-up</source>
        <translation>Skala nach Anlauf</translation>
    </message>
    <message>
        <source>The tracking-error chart fits its scale to the run after the start-up transient
(the device&apos;s approach when the run starts with one; else until the measured reaching
time, else the Ts bound, else 2 s), so a large initial
error does not hide the steady tracking. The start is still drawn (clipped).
Untick to fit the whole run.</source>
        <translation>Das Diagramm des Nachführfehlers passt seine Skala an den Lauf nach der Anlaufphase an
(die Anfahrt des Geräts, wenn der Lauf mit einer beginnt; sonst bis zur gemessenen
Erreichzeit, sonst bis zur Ts-Schranke, sonst 2 s), damit ein großer Anfangsfehler
das gleichmäßige Folgen nicht verdeckt. Der Anfang wird trotzdem gezeichnet (abgeschnitten).
Abwählen, um den ganzen Lauf einzupassen.</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <source>Length of the scrolling window while the run is live</source>
        <translation>Länge des mitlaufenden Fensters während des Laufs</translation>
    </message>
    <message>
        <source>Follow live</source>
        <translation>Live folgen</translation>
    </message>
    <message>
        <source>Scroll with the run, showing the last window seconds</source>
        <translation>Mit dem Lauf mitlaufen und die letzten Fenster-Sekunden zeigen</translation>
    </message>
    <message>
        <source>Whole run</source>
        <translation>Ganzer Lauf</translation>
    </message>
    <message>
        <source>Show the whole run (double-click a chart does the same when paused)</source>
        <translation>Den ganzen Lauf zeigen (ein Doppelklick auf ein Diagramm tut dasselbe, wenn pausiert)</translation>
    </message>
    <message>
        <source>Ts bound</source>
        <translation>Ts-Schranke</translation>
    </message>
    <message>
        <source>reached</source>
        <translation>erreicht</translation>
    </message>
    <message>
        <source>approach</source>
        <translation>Anfahrt</translation>
    </message>
    <message>
        <source>Ts bound %1 s</source>
        <translation>Ts-Schranke %1 s</translation>
    </message>
    <message>
        <source>reached %1 s</source>
        <translation>erreicht %1 s</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>   effort %1 %</source>
        <translation>   Auslastung %1 %</translation>
    </message>
    <message>
        <source>  (overview)</source>
        <translation>  (Übersicht)</translation>
    </message>
    <message>
        <source>θd of the setup shown</source>
        <translation>θd der gezeigten Einstellungen</translation>
    </message>
    <message>
        <source>Live metrics</source>
        <translation>Live-Kennzahlen</translation>
    </message>
</context>
<context>
    <name>ComparePanel</name>
    <message>
        <source>Runs the same patient and exercise with the controller and switching chosen above and draws it over this run, dashed</source>
        <translation>Lässt denselben Patienten und dieselbe Übung mit dem oben gewählten Regler und der Schaltfunktion laufen und zeichnet den Lauf gestrichelt über diesen</translation>
    </message>
    <message>
        <source>Removes every comparison run from the charts and the table</source>
        <translation>Entfernt alle Vergleichsläufe aus den Diagrammen und der Tabelle</translation>
    </message>
    <message>
        <source>Compare controllers</source>
        <translation>Regler vergleichen</translation>
    </message>
    <message>
        <source>Reruns the same patient and exercise with another controller and draws it dashed over the charts, with the metrics side by side.</source>
        <translation>Lässt denselben Patienten und dieselbe Übung mit einem anderen Regler noch einmal laufen, zeichnet den Lauf gestrichelt in die Diagramme und stellt die Kennzahlen nebeneinander.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Check two of the paper&apos;s claims&lt;/b&gt;</source>
        <translation>&lt;b&gt;Zwei Aussagen des Papers prüfen&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Fractional vs integer order (add ITSMC)</source>
        <translation>Fraktional gegen ganzzahlig (ITSMC dazu)</translation>
    </message>
    <message>
        <source>Adds ITSMC (the β → 1 surface, same gains, reaching and adaptive laws) and judges on these two runs “%1” and “%2”: holds or does not hold, as in the paper-claims table.</source>
        <translation>Fügt ITSMC hinzu (die Gleitfläche mit β → 1, dieselben Verstärkungen, Erreichens- und Adaptionsgesetze) und beurteilt an diesen beiden Läufen „%1“ und „%2“: trifft zu oder trifft nicht zu, wie in der Tabelle der Aussagen des Papers.</translation>
    </message>
    <message>
        <source>Without chattering avoidance (add sign(s))</source>
        <translation>Ohne Rattervermeidung (sign(s) dazu)</translation>
    </message>
    <message>
        <source>Adds the same controller with sign(s) instead of the pseudo-sign (paper Fig. 7) and judges on these two runs “%1”: holds or does not hold, as in the paper-claims table.</source>
        <translation>Fügt denselben Regler mit sign(s) statt des Pseudo-Signums hinzu (Paper, Abb. 7) und beurteilt an diesen beiden Läufen „%1“: trifft zu oder trifft nicht zu, wie in der Tabelle der Aussagen des Papers.</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>Switching</source>
        <translation>Schaltfunktion</translation>
    </message>
    <message>
        <source>Add comparison run</source>
        <translation>Lauf hinzufügen</translation>
    </message>
    <message>
        <source>Clear comparisons</source>
        <translation>Alle entfernen</translation>
    </message>
    <message>
        <source>✓ in bold: the better run in each row. Lower is better for every row (errors, reaching time, current, time at the limit, chattering, ∫ i² dt, time at a stop; for the verdict OK &lt; caution &lt; not OK); the Ts bound is a promise, not a result, and is not compared.</source>
        <translation>✓ fett: der bessere Lauf in jeder Zeile. In jeder Zeile ist weniger besser (Fehler, Erreichzeit, Strom, Zeit an der Grenze, Rattern, ∫ i² dt, Zeit an einem Anschlag; bei der Bewertung OK &lt; Vorsicht &lt; nicht OK); die Ts-Schranke ist ein Versprechen, kein Ergebnis, und wird nicht verglichen.</translation>
    </message>
    <message>
        <source>(main)</source>
        <translation>(Haupt)</translation>
    </message>
    <message>
        <source>Main run</source>
        <translation>Hauptlauf</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Caution</source>
        <translation>Vorsicht</translation>
    </message>
    <message>
        <source>Not OK</source>
        <translation>Nicht OK</translation>
    </message>
    <message>
        <source>(the better value in this row: lower is better)</source>
        <translation>(der bessere Wert in dieser Zeile: weniger ist besser)</translation>
    </message>
    <message>
        <source>✓ bold: the better run (hover for more)</source>
        <translation>✓ fett: der bessere Lauf (mehr beim Darüberfahren)</translation>
    </message>
</context>
<context>
    <name>CompareRunner</name>
    <message>
        <source>pseudo-sign</source>
        <translation>Pseudo-Signum</translation>
    </message>
    <message>
        <source>ext.</source>
        <comment>extended regressor</comment>
        <translation>erw.</translation>
    </message>
</context>
<context>
    <name>ControllerPanel</name>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>Tune for this patient…</source>
        <translation>Für diesen Patienten abstimmen…</translation>
    </message>
    <message>
        <source>Search gains that track this patient and exercise within the target and keep every limit on nearby plants too. Nothing changes until you click Apply there.</source>
        <translation>Sucht Verstärkungen, die diesem Patienten und dieser Übung im Zielbereich folgen und jede Grenze auch bei ähnlichen Strecken einhalten. Nichts ändert sich, bevor Sie dort auf Übernehmen klicken.</translation>
    </message>
    <message>
        <source>In plain words: the longest time the paper&apos;s theory (Lemma 1, Eq. 37) allows the
controller to bring the sliding surface s from its start value s(0) to zero with these
gains -- a promise under the paper&apos;s assumptions (bounded disturbance, no current
limit), not a measurement. The run&apos;s measured reaching time is in the live metrics.</source>
        <translation>Einfach gesagt: die längste Zeit, die die Theorie des Papers (Lemma 1, Gl. 37) dem
Regler erlaubt, die Gleitfläche s von ihrem Startwert s(0) mit diesen Verstärkungen
auf null zu bringen -- ein Versprechen unter den Annahmen des Papers (beschränkte Störung,
keine Stromgrenze), keine Messung. Die gemessene Erreichzeit steht in den Live-Kennzahlen.</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Apply the edited gains to the running session now (Enter or leaving the field does the same). Each applied change is marked on the charts and recorded with its time.</source>
        <translation>Die bearbeiteten Verstärkungen jetzt in die laufende Sitzung übernehmen (Enter oder Verlassen des Feldes tun dasselbe). Jede übernommene Änderung wird in den Diagrammen markiert und mit ihrer Zeit aufgezeichnet.</translation>
    </message>
    <message>
        <source>Digital implementation and start state</source>
        <translation>Digitale Umsetzung und Startzustand</translation>
    </message>
    <message>
        <source>Edited, not applied yet: %1. Press Enter, leave the field or click Apply.</source>
        <translation>Bearbeitet, noch nicht übernommen: %1. Enter drücken, das Feld verlassen oder Übernehmen klicken.</translation>
    </message>
    <message>
        <source>from s = %L1 rad/s after the first control step (t = %L2 s)</source>
        <translation>ab s = %L1 rad/s nach dem ersten Regelschritt (t = %L2 s)</translation>
    </message>
    <message>
        <source>from s(0) = %L1 rad/s</source>
        <translation>ab s(0) = %L1 rad/s</translation>
    </message>
    <message>
        <source>&lt;b&gt;Reaching time the theory promises&lt;/b&gt; (Ts bound) for these settings: &lt;b&gt;%L1 s&lt;/b&gt;&lt;br&gt;%2</source>
        <translation>&lt;b&gt;Von der Theorie versprochene Erreichzeit&lt;/b&gt; (Ts-Schranke) für diese Einstellungen: &lt;b&gt;%L1 s&lt;/b&gt;&lt;br&gt;%2</translation>
    </message>
    <message>
        <source>&lt;b&gt;Reaching time the theory promises&lt;/b&gt; (Ts bound): &lt;b&gt;n/a&lt;/b&gt; — %1</source>
        <translation>&lt;b&gt;Von der Theorie versprochene Erreichzeit&lt;/b&gt; (Ts-Schranke): &lt;b&gt;entfällt&lt;/b&gt; — %1</translation>
    </message>
    <message>
        <source>Finite-time bound on the reaching time (paper Lemma 1, Eq. 37): %1</source>
        <translation>Schranke endlicher Zeit für die Erreichzeit (Paper, Lemma 1, Gl. 37): %1</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>Nicht übernommen: %1</translation>
    </message>
    <message>
        <source>Not applied to the running session: %1. It will be used at the next Start.</source>
        <translation>Nicht in die laufende Sitzung übernommen: %1. Gilt beim nächsten Start.</translation>
    </message>
    <message>
        <source>shown once the scenario is valid</source>
        <translation>wird angezeigt, sobald das Szenario gültig ist</translation>
    </message>
</context>
<context>
    <name>DevicePresetBox</name>
    <message>
        <source>Custom device (edited)</source>
        <translation>Eigene Orthese (bearbeitet)</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Orthese</translation>
    </message>
    <message>
        <source>What the orthosis&apos;s own sensors, drive and start-up add to the paper&apos;s ideal loop (docs/device.md):</source>
        <translation>Was die eigenen Sensoren, der Antrieb und der Anlauf der Orthese zum idealen Regelkreis des Papers hinzufügen (docs/device.md):</translation>
    </message>
</context>
<context>
    <name>EditHistory</name>
    <message>
        <source>change of the setup</source>
        <translation>Änderung der Einstellungen</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Apply tuned gains</source>
        <translation>Abgestimmte Verstärkungen übernehmen</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>Rückgängig: %1</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>Wiederholen: %1</translation>
    </message>
    <message>
        <source>Stop the run to undo setup changes</source>
        <translation>Den Lauf stoppen, um Änderungen rückgängig zu machen</translation>
    </message>
</context>
<context>
    <name>EditWords</name>
    <message>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <source>on</source>
        <translation>ein</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>angle</source>
        <translation>Winkel</translation>
    </message>
    <message>
        <source>Waypoint %1 %2</source>
        <translation>Stützpunkt %1 %2</translation>
    </message>
    <message numerus="yes">
        <source>Add a waypoint (%n points)</source>
        <translation>
            <numerusform>Stützpunkt hinzufügen (%n Punkt)</numerusform>
            <numerusform>Stützpunkt hinzufügen (%n Punkte)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Remove a waypoint (%n points)</source>
        <translation>
            <numerusform>Stützpunkt entfernen (%n Punkt)</numerusform>
            <numerusform>Stützpunkt entfernen (%n Punkte)</numerusform>
        </translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>Patient %1</translation>
    </message>
    <message>
        <source>Exercise %1</source>
        <translation>Übung %1</translation>
    </message>
    <message>
        <source>waypoints</source>
        <translation>Stützpunkte</translation>
    </message>
    <message>
        <source> and </source>
        <translation> und </translation>
    </message>
    <message numerus="yes">
        <source>Move %n waypoints</source>
        <translation>
            <numerusform>%n Stützpunkt verschieben</numerusform>
            <numerusform>%n Stützpunkte verschieben</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1, %2 and %n more</source>
        <translation>
            <numerusform>%1, %2 und %n weiteres</numerusform>
            <numerusform>%1, %2 und %n weitere</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ExportReport</name>
    <message>
        <source>the tuning applied in this session (Controller tab &gt; Tune for this patient)</source>
        <translation>die in dieser Sitzung übernommene Abstimmung (Reiter Regler &gt; Für diesen Patienten abstimmen)</translation>
    </message>
    <message>
        <source>The run is still going or paused: the report shows a whole run. Let it finish or stop it (Esc), then export the report.</source>
        <translation>Der Lauf ist noch aktiv oder pausiert: der Bericht zeigt einen ganzen Lauf. Den Lauf beenden lassen oder stoppen (Esc), dann den Bericht exportieren.</translation>
    </message>
    <message>
        <source>The setup is not valid, so there is no run to report: %1</source>
        <translation>Die Einstellungen sind ungültig, es gibt also keinen Lauf für einen Bericht: %1</translation>
    </message>
    <message>
        <source>Report…</source>
        <translation>Bericht…</translation>
    </message>
    <message>
        <source>Export the clinic report (PDF, Ctrl+Shift+E): the verdict, the patient, the exercise, the controller, the charts and metrics, the comparisons, the rehearsal and the tuning</source>
        <translation>Den klinischen Bericht exportieren (PDF, Strg+Umschalt+E): Bewertung, Patient, Übung, Regler, Diagramme und Kennzahlen, Vergleiche, Probelauf und Abstimmung</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation>PDF-Bericht (*.pdf)</translation>
    </message>
    <message>
        <source>The report was not written.

%1</source>
        <translation>Der Bericht wurde nicht geschrieben.

%1</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>Bericht geschrieben: %1</translation>
    </message>
    <message>
        <source>Export &amp;report…</source>
        <translation>&amp;Bericht exportieren…</translation>
    </message>
</context>
<context>
    <name>FieldForm</name>
    <message>
        <source>on</source>
        <translation>ein</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <source>Reset to %1</source>
        <translation>Zurücksetzen auf %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>Allowed: %1</source>
        <translation>Erlaubt: %1</translation>
    </message>
    <message>
        <source>Allowed: whole number from %1 to %2</source>
        <translation>Erlaubt: ganze Zahl von %1 bis %2</translation>
    </message>
    <message>
        <source>Leave empty to use the estimate.</source>
        <translation>Leer lassen, um die Schätzung zu verwenden.</translation>
    </message>
</context>
<context>
    <name>GuideDialog</name>
    <message>
        <source>Getting started with KJO Sim</source>
        <translation>Erste Schritte mit KJO Sim</translation>
    </message>
    <message>
        <source>Guide pages</source>
        <translation>Seiten der Anleitung</translation>
    </message>
    <message>
        <source>The pages of the guide; Enter or a click shows one</source>
        <translation>Die Seiten der Anleitung; Eingabetaste oder ein Klick zeigt eine</translation>
    </message>
    <message>
        <source>Guide page</source>
        <translation>Seite der Anleitung</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <source>The page before (Alt+Left)</source>
        <translation>Die vorige Seite (Alt+Links)</translation>
    </message>
    <message>
        <source>Contents</source>
        <translation>Inhalt</translation>
    </message>
    <message>
        <source>The guide&apos;s first page</source>
        <translation>Die erste Seite der Anleitung</translation>
    </message>
    <message>
        <source>&amp;Getting started</source>
        <translation>&amp;Erste Schritte</translation>
    </message>
    <message>
        <source>What is &amp;this?</source>
        <translation>&amp;Was ist das?</translation>
    </message>
</context>
<context>
    <name>IdentificationSectionPainter</name>
    <message>
        <source>Current over the fitted window (filtered)</source>
        <translation>Strom über das angepasste Fenster (gefiltert)</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <source>predicted by the fit</source>
        <translation>von der Anpassung vorhergesagt</translation>
    </message>
    <message>
        <source>Residual (measured − predicted)</source>
        <translation>Residuum (gemessen − vorhergesagt)</translation>
    </message>
    <message>
        <source>residual</source>
        <translation>Residuum</translation>
    </message>
    <message>
        <source>This profile&apos;s plant values J, B, A and τg were measured from a device recording of the knee angle and the motor current (a least-squares fit of the model, the patient relaxed; docs/identification.md), not taken from the population tables. The 95 % intervals allow for correlated residuals and for what the recording cannot decide (the current&apos;s timing within a sample, the filter&apos;s cutoff), not for what the model lacks (joint stiffness, backlash, a torque constant off its data sheet) or for a patient who was not relaxed.</source>
        <translation>Die Streckenwerte J, B, A und τg dieses Profils wurden aus einer Geräteaufzeichnung von Kniewinkel und Motorstrom gemessen (eine Anpassung des Modells nach kleinsten Quadraten, der Patient entspannt; docs/identification.md), nicht aus den Bevölkerungstabellen genommen. Die 95-%-Intervalle berücksichtigen korrelierte Residuen und was die Aufzeichnung nicht entscheiden kann (die Lage des Stroms innerhalb eines Abtastschritts, die Grenzfrequenz des Filters), nicht aber, was dem Modell fehlt (Gelenksteifigkeit, Spiel, eine Drehmomentkonstante abweichend vom Datenblatt), oder einen Patienten, der nicht entspannt war.</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Aufzeichnung</translation>
    </message>
    <message>
        <source>Identified on</source>
        <translation>Identifiziert am</translation>
    </message>
    <message>
        <source>Window fitted</source>
        <translation>Angepasstes Fenster</translation>
    </message>
    <message>
        <source>Torque constant used</source>
        <translation>Verwendete Drehmomentkonstante</translation>
    </message>
    <message>
        <source>Recording fingerprint (SHA-256): %1</source>
        <translation>Fingerabdruck der Aufzeichnung (SHA-256): %1</translation>
    </message>
    <message>
        <source>Total inertia about the knee</source>
        <translation>Gesamtträgheitsmoment um das Knie</translation>
    </message>
    <message>
        <source>Viscous friction</source>
        <translation>Viskose Reibung</translation>
    </message>
    <message>
        <source>Coulomb friction</source>
        <translation>Coulomb-Reibung</translation>
    </message>
    <message>
        <source>Gravity torque amplitude</source>
        <translation>Amplitude des Schweremoments</translation>
    </message>
    <message>
        <source>The estimates beside the table values</source>
        <translation>Die Schätzwerte neben den Tabellenwerten</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Symbol</source>
        <translation>Symbol</translation>
    </message>
    <message>
        <source>Table value</source>
        <translation>Tabelle</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>Schätzung</translation>
    </message>
    <message>
        <source>95 % interval</source>
        <translation>95-%-Intervall</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>The fit</source>
        <translation>Die Anpassung</translation>
    </message>
    <message>
        <source>R² of the predicted current</source>
        <translation>R² des vorhergesagten Stroms</translation>
    </message>
    <message>
        <source>Residual RMS</source>
        <translation>RMS des Residuums</translation>
    </message>
    <message>
        <source>Condition number (scaled columns)</source>
        <translation>Konditionszahl (skalierte Spalten)</translation>
    </message>
    <message>
        <source>Filter cutoff (zero-phase low-pass)</source>
        <translation>Grenzfrequenz (phasenfreier Tiefpass)</translation>
    </message>
    <message>
        <source>Samples used</source>
        <translation>Verwendete Abtastwerte</translation>
    </message>
    <message>
        <source>Samples left out</source>
        <translation>Ausgelassene Abtastwerte</translation>
    </message>
    <message>
        <source>%1 (near zero speed, at a stop, saturated, start-up, outside the window, filter edges)</source>
        <translation>%1 (nahe Geschwindigkeit null, am Anschlag, gesättigt, Anlaufphase, außerhalb des Fensters, Filterränder)</translation>
    </message>
    <message>
        <source>The record holds no fit trace: there is no chart to draw.</source>
        <translation>Der Eintrag enthält keinen Verlauf der Anpassung: es gibt kein Diagramm zu zeichnen.</translation>
    </message>
    <message>
        <source>The current the model predicts with these estimates (vermillion, dashed) over the measured one (black), and the residual under it, both in A after the fit&apos;s zero-phase low-pass.</source>
        <translation>Der Strom, den das Modell mit diesen Schätzwerten vorhersagt (zinnoberrot, gestrichelt), über dem gemessenen (schwarz), darunter das Residuum, beide in A nach dem phasenfreien Tiefpass der Anpassung.</translation>
    </message>
    <message>
        <source>Identification of the plant from a recording</source>
        <translation>Identifikation der Strecke aus einer Aufzeichnung</translation>
    </message>
</context>
<context>
    <name>IdentifyDialog</name>
    <message>
        <source>Identify the patient&apos;s plant from a recording</source>
        <translation>Die Strecke des Patienten aus einer Aufzeichnung bestimmen</translation>
    </message>
    <message>
        <source>From the device&apos;s log of the knee angle and the motor current while the relaxed patient&apos;s knee moves, the fit measures J, B, A and τg (docs/identification.md). Open a recording, pick the time window, press Fit.</source>
        <translation>Aus dem Protokoll der Orthese von Kniewinkel und Motorstrom, während sich das Knie des entspannten Patienten bewegt, misst die Anpassung J, B, A und τg (docs/identification.md). Eine Aufzeichnung öffnen, das Zeitfenster wählen, Anpassen drücken.</translation>
    </message>
    <message>
        <source>Knee angle</source>
        <translation>Kniewinkel</translation>
    </message>
    <message>
        <source>Motor current</source>
        <translation>Motorstrom</translation>
    </message>
    <message>
        <source>Drag across the chart to pick the window to fit; double-click for all of it</source>
        <translation>Über das Diagramm ziehen, um das Fenster der Anpassung zu wählen; Doppelklick für alles</translation>
    </message>
    <message>
        <source>Fit from</source>
        <translation>Anpassen von</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>(or drag across a chart)</source>
        <translation>(oder über ein Diagramm ziehen)</translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation>&amp;Anpassen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>&amp;Save as profile…</source>
        <translation>Als Profil &amp;speichern…</translation>
    </message>
    <message>
        <source>Write the session&apos;s profile with the estimates as its direct values</source>
        <translation>Das Profil der Sitzung mit den Schätzwerten als direkten Werten schreiben</translation>
    </message>
    <message>
        <source>&amp;Use for this patient</source>
        <translation>Für diesen Patienten &amp;verwenden</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation>Wird angepasst…</translation>
    </message>
    <message>
        <source>fit window</source>
        <translation>Anpassungsfenster</translation>
    </message>
    <message>
        <source>Identified from the recording %1</source>
        <translation>Aus der Aufzeichnung %1 bestimmt</translation>
    </message>
    <message>
        <source>Use identified plant</source>
        <translation>Bestimmte Strecke verwenden</translation>
    </message>
    <message>
        <source>The Patient tab now uses the identified plant. Edit &gt; Undo takes it back.</source>
        <translation>Der Reiter Patient verwendet jetzt die bestimmte Strecke. Bearbeiten &gt; Rückgängig nimmt es zurück.</translation>
    </message>
    <message>
        <source>There is no fit to save.</source>
        <translation>Es gibt keine Anpassung zum Speichern.</translation>
    </message>
    <message>
        <source>Save the identified profile</source>
        <translation>Das bestimmte Profil speichern</translation>
    </message>
    <message>
        <source>Profiles (*.json)</source>
        <translation>Profile (*.json)</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Profile not saved</source>
        <translation>Profil nicht gespeichert</translation>
    </message>
    <message>
        <source>Saved to %1</source>
        <translation>Gespeichert in %1</translation>
    </message>
    <message>
        <source>Put the estimates into the Patient tab (Edit &gt; Undo takes them back)</source>
        <translation>Die Schätzwerte in den Reiter Patient übernehmen (Bearbeiten &gt; Rückgängig nimmt sie zurück)</translation>
    </message>
    <message>
        <source>A run is active: stop it to change the patient</source>
        <translation>Ein Lauf ist aktiv: stoppen, um den Patienten zu ändern</translation>
    </message>
</context>
<context>
    <name>IdentifyEntry</name>
    <message>
        <source>&amp;Identify from a recording…</source>
        <translation>Aus einer Aufzeichnung &amp;bestimmen…</translation>
    </message>
    <message>
        <source>Measure this patient&apos;s J, B, A and τg from a device recording of the knee angle and the motor current (docs/identification.md)</source>
        <translation>J, B, A und τg dieses Patienten aus einer Aufzeichnung von Kniewinkel und Motorstrom der Orthese messen (docs/identification.md)</translation>
    </message>
</context>
<context>
    <name>IdentifyResults</name>
    <message>
        <source>R² %1 · residual RMS %2 A · condition number %3 · cutoff %4 Hz (motion bandwidth %5 Hz) · window %6–%7 s
Samples: %8 used of %9; left out: %10</source>
        <translation>R² %1 · Residuum (RMS) %2 A · Konditionszahl %3 · Grenzfrequenz %4 Hz (Bewegungsbandbreite %5 Hz) · Fenster %6–%7 s
Werte: %8 von %9 verwendet; ausgelassen: %10</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>This profile</source>
        <translation>Dieses Profil</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>Schätzwert</translation>
    </message>
    <message>
        <source>95 % interval</source>
        <translation>95-%-Intervall</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Current: measured and predicted (filtered)</source>
        <translation>Strom: gemessen und vorhergesagt (gefiltert)</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <source>predicted by the fit</source>
        <translation>von der Anpassung vorhergesagt</translation>
    </message>
    <message>
        <source>Residual (measured − predicted)</source>
        <translation>Residuum (gemessen − vorhergesagt)</translation>
    </message>
    <message>
        <source>residual</source>
        <translation>Residuum</translation>
    </message>
    <message>
        <source>Press Fit to identify the plant from the window of the recording.</source>
        <translation>Anpassen drücken, um die Strecke aus dem Fenster der Aufzeichnung zu bestimmen.</translation>
    </message>
    <message>
        <source>The fit was cancelled.</source>
        <translation>Die Anpassung wurde abgebrochen.</translation>
    </message>
    <message>
        <source>No fit: %1</source>
        <translation>Keine Anpassung: %1</translation>
    </message>
</context>
<context>
    <name>JobPage</name>
    <message>
        <source>%L1 s</source>
        <translation>%L1 s</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop it: the work ends within a fraction of a second</source>
        <translation>Anhalten: die Arbeit endet in Sekundenbruchteilen</translation>
    </message>
</context>
<context>
    <name>LegPainter</name>
    <message>
        <source>at the limit</source>
        <translation>an der Grenze</translation>
    </message>
    <message>
        <source>high</source>
        <comment>motor current</comment>
        <translation>hoch</translation>
    </message>
    <message>
        <source>Drive off (emergency stop)</source>
        <translation>Antrieb aus (Not-Halt)</translation>
    </message>
    <message>
        <source>i %1 A, %2 % of i_max</source>
        <translation>i %1 A, %2 % von i_max</translation>
    </message>
    <message>
        <source>stop %1°</source>
        <translation>Anschlag %1°</translation>
    </message>
    <message>
        <source>free range %1–%2°</source>
        <translation>freier Bereich %1–%2°</translation>
    </message>
    <message>
        <source>exercise %1–%2°</source>
        <translation>Übung %1–%2°</translation>
    </message>
    <message>
        <source>dashed: θd desired</source>
        <translation>gestrichelt: θd Sollwert</translation>
    </message>
</context>
<context>
    <name>LegPanel</name>
    <message>
        <source>Spasm now</source>
        <translation>Spasmus jetzt</translation>
    </message>
    <message>
        <source>flexor</source>
        <translation>Beuger</translation>
    </message>
    <message>
        <source>extensor</source>
        <translation>Strecker</translation>
    </message>
    <message>
        <source>Flexor: the spasm bends the knee (θ grows); extensor: it straightens it</source>
        <translation>Beuger: der Spasmus beugt das Knie (θ wächst); Strecker: er streckt es</translation>
    </message>
    <message>
        <source>Patient resists</source>
        <translation>Patient widersteht</translation>
    </message>
    <message>
        <source>Hold: the patient pushes against the way the exercise moves, with the torque set on the right</source>
        <translation>Halten: der Patient drückt gegen die Bewegungsrichtung der Übung, mit dem rechts eingestellten Moment</translation>
    </message>
    <message>
        <source>Patient helps</source>
        <translation>Patient hilft</translation>
    </message>
    <message>
        <source>Hold: the patient pushes the way the exercise moves</source>
        <translation>Halten: der Patient drückt in Bewegungsrichtung der Übung</translation>
    </message>
    <message>
        <source>The size of the patient&apos;s push while Resists or Helps is held</source>
        <translation>Die Stärke des Drückens, solange Widersteht oder Hilft gehalten wird</translation>
    </message>
    <message>
        <source>What the slider plays back</source>
        <translation>Was der Schieberegler wiedergibt</translation>
    </message>
    <message>
        <source>Open recording…</source>
        <translation>Aufzeichnung öffnen…</translation>
    </message>
    <message>
        <source>Plays back a run recording (CSV) with the patient of the setup shown</source>
        <translation>Gibt eine Laufaufzeichnung (CSV) mit dem Patienten der gezeigten Einstellungen wieder</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergabe</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <source>The replayed time; the charts&apos; cursor follows</source>
        <translation>Die wiedergegebene Zeit; der Cursor der Diagramme folgt</translation>
    </message>
    <message>
        <source>Replay speed: simulated seconds per second</source>
        <translation>Wiedergabetempo: simulierte Sekunden je Sekunde</translation>
    </message>
    <message>
        <source>Pause</source>
        <comment>replay</comment>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Drag the shank to push it; Spasm now, or hold Resists / Helps. Every push is recorded with its time: Save run as session replays it.</source>
        <translation>Den Unterschenkel ziehen, um ihn anzustoßen; Spasmus jetzt, oder Widersteht / Hilft halten. Jeder Stoß wird mit seiner Zeit aufgezeichnet: Lauf als Sitzung speichern gibt ihn wieder.</translation>
    </message>
    <message>
        <source>Press Start to see the knee follow the exercise; push it while it runs.</source>
        <translation>Start drücken, um das Knie der Übung folgen zu sehen; während des Laufs anstoßen.</translation>
    </message>
    <message>
        <source>A spasm of this patient&apos;s shape now: %L1 N·m at its peak, %L2 s long (Patient tab, human torque)</source>
        <translation>Ein Spasmus in der Form dieses Patienten, jetzt: %L1 N·m an der Spitze, %L2 s lang (Reiter Patient, Eigenmoment)</translation>
    </message>
    <message>
        <source>This run</source>
        <translation>Dieser Lauf</translation>
    </message>
    <message>
        <source>Comparison: %1</source>
        <translation>Vergleich: %1</translation>
    </message>
    <message>
        <source>Replaying %1. The charts&apos; cursor follows the slider; hover a chart to see the knee at that time.</source>
        <translation>Wiedergabe von %1. Der Cursor der Diagramme folgt dem Schieberegler; über einem Diagramm zeigt sich das Knie zu dieser Zeit.</translation>
    </message>
    <message>
        <source>Running %1 for the replay…</source>
        <translation>%1 läuft für die Wiedergabe…</translation>
    </message>
    <message>
        <source>Recording: %1</source>
        <translation>Aufzeichnung: %1</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>%1 wird gelesen…</translation>
    </message>
    <message>
        <source>A spasm of this patient&apos;s shape now (Patient tab, human torque)</source>
        <translation>Ein Spasmus in der Form dieses Patienten, jetzt (Reiter Patient, Eigenmoment)</translation>
    </message>
    <message>
        <source>Replay the run chosen above in the leg view, at the speed beside</source>
        <translation>Den oben gewählten Lauf in der Beinansicht abspielen, mit der Geschwindigkeit daneben</translation>
    </message>
</context>
<context>
    <name>LegTab</name>
    <message>
        <source>Leg</source>
        <translation>Bein</translation>
    </message>
    <message>
        <source>The patient&apos;s leg in the orthosis: watch it, push it, replay it</source>
        <translation>Das Bein des Patienten in der Orthese: beobachten, anstoßen, wiedergeben</translation>
    </message>
    <message>
        <source>Replay a run recording</source>
        <translation>Eine Laufaufzeichnung wiedergeben</translation>
    </message>
    <message>
        <source>Run recordings (*.csv);;All files (*)</source>
        <translation>Laufaufzeichnungen (*.csv);;Alle Dateien (*)</translation>
    </message>
</context>
<context>
    <name>LegView</name>
    <message>
        <source>Drag the shank to push</source>
        <translation>Den Unterschenkel ziehen, um ihn anzustoßen</translation>
    </message>
</context>
<context>
    <name>LiveChart</name>
    <message>
        <source>Save chart as PNG…</source>
        <translation>Diagramm als PNG speichern…</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
</context>
<context>
    <name>LongSessionNotice</name>
    <message>
        <source>Keep it smooth (χ floor 0.01)</source>
        <translation>Glatt halten (χ-Untergrenze 0,01)</translation>
    </message>
    <message>
        <source>Sets the χ floor (chi_min, beyond the paper) to 0.01 rad/s in the Controller tab: the pseudo-sign keeps its smoothing for the whole session (the default exercise over 300 s: 0.7 A/s of chattering in the last minute instead of 112 A/s). Before a run, Edit &gt; Undo takes it back; during a run it is applied at once and recorded with the run.</source>
        <translation>Setzt die χ-Untergrenze (chi_min, über das Paper hinaus) im Reiter Regler auf 0,01 rad/s: das Pseudo-Signum glättet die ganze Sitzung lang (die Standardübung über 300 s: 0,7 A/s Rattern in der letzten Minute statt 112 A/s). Vor einem Lauf nimmt Bearbeiten &gt; Rückgängig es zurück; während eines Laufs wirkt es sofort und wird mit dem Lauf aufgezeichnet.</translation>
    </message>
    <message>
        <source>The paper&apos;s pseudo-sign s/(|s| + χ(t)) smooths the motor current with χ(t) = 1/(1 + tⁿ), which fades as the session goes on: after a few minutes it acts like the plain sign and the current chatters (switches back and forth) more and more. Chattering is the total change of the motor current per second, as the verdict measures it.</source>
        <translation>Das Pseudo-Signum des Papers s/(|s| + χ(t)) glättet den Motorstrom mit χ(t) = 1/(1 + tⁿ), das im Lauf der Sitzung abklingt: nach einigen Minuten wirkt es wie das einfache Signum, und der Strom rattert (springt hin und her) immer mehr. Rattern ist die gesamte Änderung des Motorstroms je Sekunde, wie die Bewertung sie misst.</translation>
    </message>
    <message>
        <source> Chattering: first %1 s %2 A/s, last %1 s %3 A/s.</source>
        <translation> Rattern: erste %1 s %2 A/s, letzte %1 s %3 A/s.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Long session:&lt;/b&gt; the paper&apos;s pseudo-sign smooths the current less and less, so it chatters more the longer it runs.</source>
        <translation>&lt;b&gt;Lange Sitzung:&lt;/b&gt; das Pseudo-Signum des Papers glättet den Strom immer weniger, daher rattert er umso mehr, je länger er läuft.</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Restored from the interrupted session (use Save as to keep the profile)</source>
        <translation>Aus der unterbrochenen Sitzung wiederhergestellt (Speichern unter behält das Profil)</translation>
    </message>
    <message>
        <source>The setup of the interrupted run is restored (Ctrl+Z undoes it).</source>
        <translation>Die Einstellungen des unterbrochenen Laufs sind wiederhergestellt (Strg+Z macht es rückgängig).</translation>
    </message>
    <message>
        <source>1 Patient</source>
        <translation>1 Patient</translation>
    </message>
    <message>
        <source>2 Exercise</source>
        <translation>2 Übung</translation>
    </message>
    <message>
        <source>3 Controller</source>
        <translation>3 Regler</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Vergleich</translation>
    </message>
    <message>
        <source>Pick a patient, shape the exercise, press Start (Space).</source>
        <translation>Patient wählen, Übung gestalten, Start drücken (Leertaste).</translation>
    </message>
    <message>
        <source>Save chart as PNG</source>
        <translation>Diagramm als PNG speichern</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <source>Not saved</source>
        <translation>Nicht gespeichert</translation>
    </message>
    <message>
        <source>Could not write %1</source>
        <translation>%1 konnte nicht geschrieben werden</translation>
    </message>
    <message>
        <source>Comparison not run: %1</source>
        <translation>Vergleich nicht gelaufen: %1</translation>
    </message>
    <message>
        <source>Comparison added: %1</source>
        <translation>Vergleich hinzugefügt: %1</translation>
    </message>
    <message>
        <source>Comparison added: %1 — %2</source>
        <translation>Vergleich hinzugefügt: %1 — %2</translation>
    </message>
    <message>
        <source>Export charts</source>
        <translation>Diagramme exportieren</translation>
    </message>
    <message>
        <source>Not exported</source>
        <translation>Nicht exportiert</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Lauf</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Start nicht möglich: %1</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Running. Space pauses, Esc stops.</source>
        <translation>Läuft. Leertaste pausiert, Esc stoppt.</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>Run finished. Export it as CSV (Ctrl+E), or compare controllers.</source>
        <translation>Lauf beendet. Als CSV exportieren (Strg+E) oder Regler vergleichen.</translation>
    </message>
    <message>
        <source>Computing the comparison run…</source>
        <translation>Der Vergleichslauf wird berechnet…</translation>
    </message>
    <message>
        <source>Export c&amp;harts as PNG…</source>
        <translation>&amp;Diagramme als PNG exportieren…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>B&amp;eenden</translation>
    </message>
    <message>
        <source>Start the main run first.</source>
        <translation>Erst den Hauptlauf starten.</translation>
    </message>
</context>
<context>
    <name>MetricsPanel</name>
    <message>
        <source>Typical tracking error</source>
        <translation>Typischer Nachführfehler</translation>
    </message>
    <message>
        <source>How far, on average, the knee was from where the exercise wanted it. Small values: the patient&apos;s knee follows the planned movement closely.</source>
        <translation>Wie weit das Knie im Mittel von der Stelle entfernt war, an der die Übung es haben wollte. Kleine Werte: das Knie des Patienten folgt der geplanten Bewegung genau.</translation>
    </message>
    <message>
        <source>Typical error once locked on</source>
        <translation>Typischer Fehler nach dem Einrasten</translation>
    </message>
    <message>
        <source>The average distance from the planned movement once the controller has caught up with the exercise: the steady quality of the movement the patient feels.</source>
        <translation>Der mittlere Abstand von der geplanten Bewegung, sobald der Regler die Übung eingeholt hat: die gleichbleibende Qualität der Bewegung, die der Patient spürt.</translation>
    </message>
    <message>
        <source>Largest tracking error</source>
        <translation>Größter Nachführfehler</translation>
    </message>
    <message>
        <source>The furthest the knee was from the planned movement, the first moments included. A large value early on is the device catching up; later it means the knee was pulled off course.</source>
        <translation>Der größte Abstand des Knies von der geplanten Bewegung, die ersten Augenblicke eingeschlossen. Ein großer Wert am Anfang ist das Gerät, das aufholt; später heißt er, dass das Knie aus der Bahn gezogen wurde.</translation>
    </message>
    <message>
        <source>Time to lock on</source>
        <translation>Zeit bis zum Einrasten</translation>
    </message>
    <message>
        <source>How long after the start the controller needed to follow the exercise closely. Before it the movement may feel less smooth.</source>
        <translation>Wie lange der Regler nach dem Start brauchte, um der Übung genau zu folgen. Davor kann sich die Bewegung weniger glatt anfühlen.</translation>
    </message>
    <message>
        <source>Lock-on time the theory promises</source>
        <translation>Von der Theorie versprochene Einrastzeit</translation>
    </message>
    <message>
        <source>An engineering check of the controller&apos;s theory; it says nothing directly about the patient.</source>
        <translation>Eine technische Prüfung der Theorie des Reglers; sie sagt nichts direkt über den Patienten.</translation>
    </message>
    <message>
        <source>Motor effort, peak (A)</source>
        <translation>Motorauslastung, Spitze (A)</translation>
    </message>
    <message>
        <source>How hard the motor had to work at its hardest moment. Near the drive&apos;s limit it has no reserve left to correct a push or a spasm.</source>
        <translation>Wie stark der Motor im anstrengendsten Moment arbeiten musste. Nahe der Grenze des Antriebs hat er keine Reserve mehr, um einen Stoß oder einen Spasmus auszugleichen.</translation>
    </message>
    <message>
        <source>Motor effort, peak</source>
        <translation>Motorauslastung, Spitze</translation>
    </message>
    <message>
        <source>How hard the motor had to work at its hardest moment, as a share of what the drive can give. Near 100 % it has no reserve left to correct a push or a spasm.</source>
        <translation>Wie stark der Motor im anstrengendsten Moment arbeiten musste, als Anteil dessen, was der Antrieb geben kann. Nahe 100 % hat er keine Reserve mehr, um einen Stoß oder einen Spasmus auszugleichen.</translation>
    </message>
    <message>
        <source>Time at the motor&apos;s limit</source>
        <translation>Zeit an der Grenze des Motors</translation>
    </message>
    <message>
        <source>How long the motor gave all it could. Then it cannot hold the planned movement: the knee lags behind or is pushed off course.</source>
        <translation>Wie lange der Motor alles gab, was er konnte. Dann kann er die geplante Bewegung nicht halten: das Knie bleibt zurück oder wird aus der Bahn gedrückt.</translation>
    </message>
    <message>
        <source>Times the motor hit its limit</source>
        <translation>Male an der Grenze des Motors</translation>
    </message>
    <message>
        <source>How often the motor ran out of reserve. Each time the patient may feel the device give way for a moment.</source>
        <translation>Wie oft dem Motor die Reserve ausging. Jedes Mal kann der Patient spüren, wie das Gerät kurz nachgibt.</translation>
    </message>
    <message>
        <source>Motor buzz (chattering)</source>
        <translation>Brummen des Motors (Rattern)</translation>
    </message>
    <message>
        <source>The motor&apos;s current changes direction rapidly: the patient feels it as a buzz or vibration in the orthosis. Low values feel smooth.</source>
        <translation>Der Strom des Motors wechselt rasch die Richtung: der Patient spürt es als Brummen oder Vibration in der Orthese. Kleine Werte fühlen sich glatt an.</translation>
    </message>
    <message>
        <source>Motor heating</source>
        <translation>Erwärmung des Motors</translation>
    </message>
    <message>
        <source>How much the motor&apos;s windings warm up and the battery drains: matters for long sessions and small devices, not for the movement.</source>
        <translation>Wie stark sich die Wicklungen des Motors erwärmen und der Akku sich leert: wichtig für lange Sitzungen und kleine Geräte, nicht für die Bewegung.</translation>
    </message>
    <message>
        <source>Time against an end stop</source>
        <translation>Zeit an einem Endanschlag</translation>
    </message>
    <message>
        <source>How long the knee was pressed against the device&apos;s full-extension (0°) or flexion (120°) stop. Any time here is uncomfortable and worth avoiding.</source>
        <translation>Wie lange das Knie gegen den Anschlag des Geräts in voller Streckung (0°) oder Beugung (120°) gedrückt wurde. Jede Zeit hier ist unangenehm und besser zu vermeiden.</translation>
    </message>
    <message>
        <source>Root mean square of e = θd − θ over the run</source>
        <translation>Quadratisches Mittel von e = θd − θ über den Lauf</translation>
    </message>
    <message>
        <source>RMS of e from the measured reaching time on (steady tracking)</source>
        <translation>RMS von e ab der gemessenen Erreichzeit (gleichmäßiges Folgen)</translation>
    </message>
    <message>
        <source>Largest |e| over the whole run, the start-up included; the verdict judges only
after the start-up (see Judged from)</source>
        <translation>Größtes |e| über den ganzen Lauf, die Anlaufphase eingeschlossen; die Bewertung urteilt erst
nach der Anlaufphase (siehe Bewertet ab)</translation>
    </message>
    <message>
        <source>First time |s| fell below the tolerance and stayed there</source>
        <translation>Erster Zeitpunkt, an dem |s| unter die Toleranz fiel und dort blieb</translation>
    </message>
    <message>
        <source>Ts bound (paper Eq. 37): the longest time the paper&apos;s theory allows the controller to bring
the sliding surface s to zero, under the paper&apos;s assumptions (matched model,
bounded disturbance, no current limit). A promise of the theory: compare it with
the measured reaching time above.
</source>
        <translation>Ts-Schranke (Paper, Gl. 37): die längste Zeit, die die Theorie des Papers dem Regler lässt, um
die Gleitfläche s auf null zu bringen, unter den Annahmen des Papers (passendes Modell,
beschränkte Störung, keine Stromgrenze). Ein Versprechen der Theorie: mit der
gemessenen Erreichzeit oben vergleichen.
</translation>
    </message>
    <message>
        <source>Largest applied |i|</source>
        <translation>Größtes angelegtes |i|</translation>
    </message>
    <message>
        <source>Total time the commanded current exceeded ±i_max and the drive clipped it</source>
        <translation>Gesamtzeit, in der der Sollstrom ±i_max überschritt und der Antrieb ihn begrenzte</translation>
    </message>
    <message>
        <source>How many separate times the current was clipped at ±i_max
(one episode = from reaching the limit until leaving it)</source>
        <translation>Wie oft der Strom getrennt voneinander bei ±i_max begrenzt wurde
(eine Episode = vom Erreichen der Grenze bis zum Verlassen)</translation>
    </message>
    <message>
        <source>Total variation of the current per second, Σ|i(n+1) − i(n)| / T</source>
        <translation>Totale Variation des Stroms je Sekunde, Σ|i(n+1) − i(n)| / T</translation>
    </message>
    <message>
        <source>Integral of the squared current: proportional to the winding losses</source>
        <translation>Integral des quadrierten Stroms: proportional zu den Wicklungsverlusten</translation>
    </message>
    <message>
        <source>Time the knee touched the 0° or 120° stop</source>
        <translation>Zeit, in der das Knie den Anschlag bei 0° oder 120° berührte</translation>
    </message>
    <message>
        <source>

Peak |current| %1 A of the drive&apos;s %2 A limit.</source>
        <translation>

Spitze |Strom| %1 A der Grenze des Antriebs von %2 A.</translation>
    </message>
    <message>
        <source>Simulated time</source>
        <translation>Simulierte Zeit</translation>
    </message>
    <message>
        <source>Judged from</source>
        <translation>Bewertet ab</translation>
    </message>
    <message>
        <source>The verdict judges the run from this time on. With Start = approach the start-up is
the device&apos;s approach from the rest angle (the whole approach is left out); with
Start = paper it is the profile&apos;s start-up time (limits.startup_s).</source>
        <translation>Die Bewertung beurteilt den Lauf ab diesem Zeitpunkt. Mit Start = Anfahrt ist die Anlaufphase
die Anfahrt des Geräts aus dem Ruhewinkel (die ganze Anfahrt bleibt außen vor); mit
Start = Paper ist es die Anlaufzeit des Profils (limits.startup_s).</translation>
    </message>
    <message>
        <source>&lt;b&gt;What the verdict judges&lt;/b&gt;</source>
        <translation>&lt;b&gt;Was die Bewertung beurteilt&lt;/b&gt;</translation>
    </message>
    <message>
        <source>The values the verdict compares with the patient&apos;s clinical limits: from the end of
the start-up on (time at a mechanical stop: over the whole run)</source>
        <translation>Die Werte, die die Bewertung mit den klinischen Grenzen des Patienten vergleicht: ab dem Ende
der Anlaufphase (Zeit an einem mechanischen Anschlag: über den ganzen Lauf)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Whole run&lt;/b&gt; (start-up included; not judged)</source>
        <translation>&lt;b&gt;Ganzer Lauf&lt;/b&gt; (mit Anlaufphase; nicht bewertet)</translation>
    </message>
    <message>
        <source>&lt;b&gt;This run&lt;/b&gt; (start-up included)</source>
        <translation>&lt;b&gt;Dieser Lauf&lt;/b&gt; (mit Anlaufphase)</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>

For the patient: %1</source>
        <translation>

Für den Patienten: %1</translation>
    </message>
    <message>
        <source>Judged from (end of the approach)</source>
        <translation>Bewertet ab (Ende der Anfahrt)</translation>
    </message>
    <message>
        <source>Judged from (after start-up)</source>
        <translation>Bewertet ab (nach der Anlaufphase)</translation>
    </message>
    <message>
        <source>The verdict leaves out the device&apos;s approach from the rest angle</source>
        <translation>Die Bewertung lässt die Anfahrt des Geräts aus dem Ruhewinkel außen vor</translation>
    </message>
    <message>
        <source>The verdict leaves out the profile&apos;s start-up time (Start-up (not judged))</source>
        <translation>Die Bewertung lässt die Anlaufzeit des Profils außen vor (Anlaufphase (nicht bewertet))</translation>
    </message>
    <message>
        <source>&lt;b&gt;Live metrics&lt;/b&gt; · %1</source>
        <translation>&lt;b&gt;Live-Kennzahlen&lt;/b&gt; · %1</translation>
    </message>
    <message>
        <source>Live metrics · %1</source>
        <translation>Live-Kennzahlen · %1</translation>
    </message>
    <message>
        <source>RMS error</source>
        <translation>RMS-Fehler</translation>
    </message>
    <message>
        <source>RMS error after reaching</source>
        <translation>RMS-Fehler nach Erreichen</translation>
    </message>
    <message>
        <source>Max |error| incl. start-up (not judged)</source>
        <translation>Max. |Fehler| mit Anlauf (nicht bewertet)</translation>
    </message>
    <message>
        <source>Reaching time (measured)</source>
        <translation>Erreichzeit (gemessen)</translation>
    </message>
    <message>
        <source>not reached</source>
        <translation>nicht erreicht</translation>
    </message>
    <message>
        <source>Reaching time the theory promises</source>
        <translation>Erreichzeit laut Theorie</translation>
    </message>
    <message>
        <source>n/a</source>
        <comment>not available</comment>
        <translation>k. A.</translation>
    </message>
    <message>
        <source>Peak |current|</source>
        <translation>Max. |Strom|</translation>
    </message>
    <message>
        <source>Time at the current limit</source>
        <translation>Zeit an der Stromgrenze</translation>
    </message>
    <message>
        <source>Current-limit episodes</source>
        <translation>Episoden an der Stromgrenze</translation>
    </message>
    <message>
        <source>Chattering index</source>
        <translation>Ratterindex</translation>
    </message>
    <message>
        <source>Time at a mechanical stop</source>
        <translation>Zeit am Anschlag</translation>
    </message>
</context>
<context>
    <name>MotionImportDialog</name>
    <message>
        <source>OpenSim&apos;s gait models count knee flexion negative (knee_angle_r runs from about −120° to 10°). KJO Sim counts 0° = knee extended and flexion positive, so the imported angle is negated: −60° in the file is 60° of flexion here.</source>
        <translation>Die Gangmodelle von OpenSim zählen die Kniebeugung negativ (knee_angle_r läuft von etwa −120° bis 10°). KJO Sim zählt 0° = Knie gestreckt und Beugung positiv, daher wird der importierte Winkel negiert: −60° in der Datei sind hier 60° Beugung.</translation>
    </message>
    <message>
        <source>Import an OpenSim motion</source>
        <translation>Eine OpenSim-Bewegung importieren</translation>
    </message>
    <message>
        <source>Knee column</source>
        <translation>Kniespalte</translation>
    </message>
    <message>
        <source>Clip samples outside 0–120° (else refuse the file)</source>
        <translation>Werte außerhalb 0–120° abschneiden (sonst die Datei ablehnen)</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Importieren</translation>
    </message>
</context>
<context>
    <name>NoticeStrip</name>
    <message>
        <source>No problems or notices.</source>
        <translation>Keine Probleme oder Hinweise.</translation>
    </message>
</context>
<context>
    <name>OverlayLook</name>
    <message>
        <source>vermillion</source>
        <translation>Zinnoberrot</translation>
    </message>
    <message>
        <source>reddish purple</source>
        <translation>rötliches Purpur</translation>
    </message>
    <message>
        <source>sky blue</source>
        <translation>Himmelblau</translation>
    </message>
    <message>
        <source>dark yellow</source>
        <translation>Dunkelgelb</translation>
    </message>
    <message>
        <source>grey</source>
        <translation>Grau</translation>
    </message>
    <message>
        <source>bluish green</source>
        <translation>bläuliches Grün</translation>
    </message>
    <message>
        <source>dashed</source>
        <translation>gestrichelt</translation>
    </message>
    <message>
        <source>solid</source>
        <translation>durchgezogen</translation>
    </message>
    <message>
        <source>dotted</source>
        <translation>gepunktet</translation>
    </message>
    <message>
        <source>dash-dot</source>
        <translation>Strich-Punkt</translation>
    </message>
    <message>
        <source>dash-dot-dot</source>
        <translation>Strich-Punkt-Punkt</translation>
    </message>
    <message>
        <source>before tuning</source>
        <translation>vor der Abstimmung</translation>
    </message>
    <message>
        <source>tuned</source>
        <translation>abgestimmt</translation>
    </message>
    <message>
        <source>best set found (tuning failed: no set passes every check)</source>
        <translation>bester gefundener Satz (Abstimmung gescheitert: kein Satz besteht jede Prüfung)</translation>
    </message>
    <message>
        <source>best set so far (tuning cancelled)</source>
        <translation>bisher bester Satz (Abstimmung abgebrochen)</translation>
    </message>
</context>
<context>
    <name>PreviousRunMark</name>
    <message>
        <source>previous setup — press Start</source>
        <translation>vorige Einstellungen — Start drücken</translation>
    </message>
</context>
<context>
    <name>ProblemBanner</name>
    <message>
        <source>Start is disabled until this is fixed:
%1</source>
        <translation>Start ist gesperrt, bis dies behoben ist:
%1</translation>
    </message>
    <message>
        <source>Start is disabled until this is fixed: </source>
        <translation>Start ist gesperrt, bis dies behoben ist: </translation>
    </message>
    <message>
        <source>   … and %1 more (hover for the list)</source>
        <translation>   … und %1 weitere (Liste beim Überfahren)</translation>
    </message>
</context>
<context>
    <name>ProblemWords</name>
    <message>
        <source>at least %1</source>
        <translation>mindestens %1</translation>
    </message>
    <message>
        <source>more than %1</source>
        <translation>mehr als %1</translation>
    </message>
    <message>
        <source>at most %1</source>
        <translation>höchstens %1</translation>
    </message>
    <message>
        <source>less than %1</source>
        <translation>weniger als %1</translation>
    </message>
    <message>
        <source>must be between %1 and %2</source>
        <translation>muss zwischen %1 und %2 liegen</translation>
    </message>
    <message>
        <source>must be %1 and %2</source>
        <translation>muss %1 und %2 sein</translation>
    </message>
    <message>
        <source>must be %1</source>
        <translation>muss %1 sein</translation>
    </message>
    <message>
        <source>%1 (got %2)</source>
        <translation>%1 (erhalten: %2)</translation>
    </message>
    <message>
        <source>Exercise:</source>
        <translation>Übung:</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <comment>field label, then its rule</comment>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 bis %2</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 und %2</translation>
    </message>
    <message>
        <source>any finite number</source>
        <translation>jede endliche Zahl</translation>
    </message>
</context>
<context>
    <name>ProfilePanel</name>
    <message>
        <source>Patient profile</source>
        <translation>Patientenprofil</translation>
    </message>
    <message>
        <source>Bundled profiles (read-only) and your own profiles</source>
        <translation>Mitgelieferte Profile (schreibgeschützt) und Ihre eigenen Profile</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation>Speichern unter…</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplizieren</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Write the changes to this user profile (atomically)</source>
        <translation>Die Änderungen in dieses eigene Profil schreiben (atomar)</translation>
    </message>
    <message>
        <source>Save as a new profile in your profile folder</source>
        <translation>Als neues Profil in Ihrem Profilordner speichern</translation>
    </message>
    <message>
        <source>Copy this profile into your profile folder to edit it</source>
        <translation>Dieses Profil in Ihren Profilordner kopieren, um es zu bearbeiten</translation>
    </message>
    <message>
        <source>Discard the changes</source>
        <translation>Die Änderungen verwerfen</translation>
    </message>
    <message>
        <source>Plant parameters (the model: docs/model.md §1), derived from the values below (Winter&apos;s anthropometric table), or the direct values when given</source>
        <translation>Streckenparameter (das Modell: docs/model.md §1), abgeleitet aus den Werten unten (anthropometrische Tabelle nach Winter) oder die direkten Werte, wenn angegeben</translation>
    </message>
    <message>
        <source>Profile saved to %1</source>
        <translation>Profil gespeichert in %1</translation>
    </message>
    <message>
        <source>Profile not saved</source>
        <translation>Profil nicht gespeichert</translation>
    </message>
    <message>
        <source>Save profile as</source>
        <translation>Profil speichern unter</translation>
    </message>
    <message>
        <source>Profile name:</source>
        <translation>Profilname:</translation>
    </message>
    <message>
        <source>Copy saved to %1</source>
        <translation>Kopie gespeichert in %1</translation>
    </message>
    <message>
        <source>Profile not duplicated</source>
        <translation>Profil nicht dupliziert</translation>
    </message>
    <message>
        <source>  (bundled)</source>
        <translation>  (mitgeliefert)</translation>
    </message>
    <message>
        <source>  (mine)</source>
        <translation>  (eigenes)</translation>
    </message>
    <message>
        <source>  invalid</source>
        <translation>  ungültig</translation>
    </message>
    <message>
        <source>Discard changes?</source>
        <translation>Änderungen verwerfen?</translation>
    </message>
    <message>
        <source>The profile has unsaved changes. Discard them?</source>
        <translation>Das Profil hat ungespeicherte Änderungen. Verwerfen?</translation>
    </message>
    <message>
        <source>Cannot read %1</source>
        <translation>%1 kann nicht gelesen werden</translation>
    </message>
    <message>
        <source>Bundled profile (read-only): %1</source>
        <translation>Mitgeliefertes Profil (schreibgeschützt): %1</translation>
    </message>
    <message>
        <source>Your profile: %1</source>
        <translation>Ihr Profil: %1</translation>
    </message>
    <message>
        <source>%1  (from session)</source>
        <translation>%1  (aus der Sitzung)</translation>
    </message>
    <message>
        <source>%1  (file)</source>
        <translation>%1  (Datei)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Derived plant — not valid:&lt;/b&gt; computed from the fields marked ⚠; a run cannot use these values until they are fixed.</source>
        <translation>&lt;b&gt;Abgeleitete Strecke — ungültig:&lt;/b&gt; berechnet aus den mit ⚠ markierten Feldern; ein Lauf kann diese Werte erst nach der Korrektur verwenden.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Derived plant&lt;/b&gt;</source>
        <translation>&lt;b&gt;Abgeleitete Strecke&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;J = %1 kg·m%2 &amp;nbsp; B = %3 N·m·s/rad &amp;nbsp; A = %4 N·m&lt;br&gt;τg = %5 N·m &amp;nbsp; M = J/km = %6 A·s%2/rad &amp;nbsp; peak torque %7 N·m</source>
        <translation>&lt;br&gt;J = %1 kg·m%2 &amp;nbsp; B = %3 N·m·s/rad &amp;nbsp; A = %4 N·m&lt;br&gt;τg = %5 N·m &amp;nbsp; M = J/km = %6 A·s%2/rad &amp;nbsp; Spitzenmoment %7 N·m</translation>
    </message>
    <message>
        <source>auto: %1</source>
        <translation>auto: %1</translation>
    </message>
    <message>
        <source>A run is active: stop it to edit the patient. Changes apply at the next Start.</source>
        <translation>Ein Lauf ist aktiv: zum Bearbeiten des Patienten stoppen. Änderungen gelten beim nächsten Start.</translation>
    </message>
    <message>
        <source>Fix the fields marked ⚠ to save or run this profile.</source>
        <translation>Die mit ⚠ markierten Felder korrigieren, um dieses Profil zu speichern oder zu verwenden.</translation>
    </message>
    <message>
        <source>Bundled profiles are read-only: edits are used for runs; Save as or Duplicate keeps them.</source>
        <translation>Mitgelieferte Profile sind schreibgeschützt: Änderungen gelten für Läufe; Speichern unter oder Duplizieren behält sie.</translation>
    </message>
    <message>
        <source>Bundled profiles are read-only: use Save as or Duplicate</source>
        <translation>Mitgelieferte Profile sind schreibgeschützt: Speichern unter oder Duplizieren verwenden</translation>
    </message>
    <message>
        <source>This profile is not a file yet: use Save as</source>
        <translation>Dieses Profil ist noch keine Datei: Speichern unter verwenden</translation>
    </message>
    <message>
        <source>%1 (copy)</source>
        <translation>%1 (Kopie)</translation>
    </message>
</context>
<context>
    <name>ProfileStore</name>
    <message>
        <source>%1: cannot create the folder</source>
        <translation>%1: der Ordner kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>bundled profiles are read-only: use Save as or Duplicate</source>
        <translation>mitgelieferte Profile sind schreibgeschützt: Speichern unter oder Duplizieren verwenden</translation>
    </message>
    <message>
        <source>not saved: %1</source>
        <translation>nicht gespeichert: %1</translation>
    </message>
</context>
<context>
    <name>ProtocolFiles</name>
    <message>
        <source>no knee_angle column in the header of %1</source>
        <translation>keine knee_angle-Spalte in der Kopfzeile von %1</translation>
    </message>
</context>
<context>
    <name>ProtocolPanel</name>
    <message>
        <source>Run this protocol</source>
        <translation>Dieses Protokoll ausführen</translation>
    </message>
    <message>
        <source>Start runs the whole session instead of the Exercise tab&apos;s exercise</source>
        <translation>Start führt die ganze Sitzung aus statt der Übung im Reiter Übung</translation>
    </message>
    <message>
        <source>The protocol&apos;s name (in its file, the report and the results)</source>
        <translation>Der Name des Protokolls (in seiner Datei, im Bericht und in den Ergebnissen)</translation>
    </message>
    <message>
        <source>Bundled</source>
        <translation>Mitgeliefert</translation>
    </message>
    <message>
        <source>Open a bundled protocol (File &gt; Open protocol… opens any)</source>
        <translation>Ein mitgeliefertes Protokoll öffnen (Datei &gt; Protokoll öffnen… öffnet jedes)</translation>
    </message>
    <message>
        <source>(none found)</source>
        <translation>(keines gefunden)</translation>
    </message>
    <message>
        <source>Add block</source>
        <translation>Block hinzufügen</translation>
    </message>
    <message>
        <source>Adds the Exercise tab&apos;s exercise; the arrow offers the bundled exercises, a trajectory file and an OpenSim motion</source>
        <translation>Fügt die Übung des Reiters Übung hinzu; der Pfeil bietet die mitgelieferten Übungen, eine Übungsdatei und eine OpenSim-Bewegung</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Move the block earlier</source>
        <translation>Den Block nach vorn schieben</translation>
    </message>
    <message>
        <source>Move the block later</source>
        <translation>Den Block nach hinten schieben</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Vorschau</translation>
    </message>
    <message>
        <source>Results per block</source>
        <translation>Ergebnisse je Block</translation>
    </message>
    <message>
        <source>Bundled exercise</source>
        <translation>Mitgelieferte Übung</translation>
    </message>
    <message>
        <source>The Exercise tab&apos;s exercise</source>
        <translation>Die Übung des Reiters Übung</translation>
    </message>
    <message>
        <source>Trajectory file (JSON or CSV)…</source>
        <translation>Übungsdatei (JSON oder CSV)…</translation>
    </message>
    <message>
        <source>OpenSim motion (.mot, .sto)…</source>
        <translation>OpenSim-Bewegung (.mot, .sto)…</translation>
    </message>
    <message>
        <source>Add an exercise</source>
        <translation>Eine Übung hinzufügen</translation>
    </message>
    <message>
        <source>Exercises (*.json *.csv);;All files (*)</source>
        <translation>Übungen (*.json *.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Not added: %1</source>
        <translation>Nicht hinzugefügt: %1</translation>
    </message>
    <message>
        <source>Import an OpenSim motion</source>
        <translation>Eine OpenSim-Bewegung importieren</translation>
    </message>
    <message>
        <source>OpenSim motion (*.mot *.sto);;All files (*)</source>
        <translation>OpenSim-Bewegung (*.mot *.sto);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Imported %1: %2</source>
        <translation>%1 importiert: %2</translation>
    </message>
    <message>
        <source>Add a block: the Exercise tab&apos;s exercise, a bundled one, a file or a motion</source>
        <translation>Einen Block hinzufügen: die Übung des Reiters Übung, eine mitgelieferte, eine Datei oder eine Bewegung</translation>
    </message>
    <message>
        <source>Fix the problems above to see the session</source>
        <translation>Die Probleme oben beheben, um die Sitzung zu sehen</translation>
    </message>
    <message>
        <source>What to do next for block %1 (%2)</source>
        <translation>Nächste Schritte für Block %1 (%2)</translation>
    </message>
    <message>
        <source>Remove the selected block from the protocol</source>
        <translation>Den gewählten Block aus dem Protokoll entfernen</translation>
    </message>
    <message>
        <source>Shown in the timeline and the results; empty: the exercise&apos;s name</source>
        <translation>Erscheint im Zeitstrahl und in den Ergebnissen; leer: der Name der Übung</translation>
    </message>
    <message>
        <source>Between two sets: hold the last angle, or move to the profile&apos;s rest angle and hold</source>
        <translation>Zwischen zwei Sätzen: den letzten Winkel halten, oder in den Ruhewinkel des Profils fahren und halten</translation>
    </message>
</context>
<context>
    <name>ProtocolPreview</name>
    <message>
        <source>Preview of θd over the session</source>
        <translation>Vorschau von θd über die Sitzung</translation>
    </message>
    <message>
        <source>t in the session [min]</source>
        <translation>t in der Sitzung [min]</translation>
    </message>
    <message>
        <source>t in the session [s]</source>
        <translation>t in der Sitzung [s]</translation>
    </message>
</context>
<context>
    <name>ProtocolResults</name>
    <message>
        <source>Block</source>
        <translation>Block</translation>
    </message>
    <message>
        <source>Sets</source>
        <translation>Sätze</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>RMS e [°]</source>
        <translation>RMS e [°]</translation>
    </message>
    <message>
        <source>Max e [°]</source>
        <translation>Max. e [°]</translation>
    </message>
    <message>
        <source>Peak i [A]</source>
        <translation>Spitze i [A]</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>RMS tracking error θd − θ, degrees</source>
        <translation>Nachführfehler θd − θ (RMS), Grad</translation>
    </message>
    <message>
        <source>Largest |θd − θ|, degrees</source>
        <translation>Größtes |θd − θ|, Grad</translation>
    </message>
    <message>
        <source>Peak |motor current|, ampere</source>
        <translation>Spitze |Motorstrom|, Ampere</translation>
    </message>
    <message>
        <source>Run the protocol to see the results per block.</source>
        <translation>Das Protokoll laufen lassen, um die Ergebnisse je Block zu sehen.</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 von %2</translation>
    </message>
    <message>
        <source>not reached</source>
        <translation>nicht erreicht</translation>
    </message>
</context>
<context>
    <name>ProtocolRunStrip</name>
    <message>
        <source>Skip rest</source>
        <translation>Pause überspringen</translation>
    </message>
    <message>
        <source>Skip set</source>
        <translation>Satz überspringen</translation>
    </message>
    <message>
        <source>Stop session</source>
        <translation>Sitzung stoppen</translation>
    </message>
    <message>
        <source>%1: the device moves to rest and the run ends (Esc stops at once)</source>
        <translation>%1: die Orthese fährt in Ruhe und der Lauf endet (Esc stoppt sofort)</translation>
    </message>
    <message>
        <source>the rest</source>
        <translation>die Pause</translation>
    </message>
    <message>
        <source>the set</source>
        <translation>den Satz</translation>
    </message>
    <message>
        <source>the rest of the session</source>
        <translation>den Rest der Sitzung</translation>
    </message>
    <message>
        <source>Skipped %1 at %2</source>
        <translation>%1 übersprungen bei %2</translation>
    </message>
    <message>
        <source>Not skipped (%1): %2</source>
        <translation>Nicht übersprungen (%1): %2</translation>
    </message>
</context>
<context>
    <name>ProtocolTab</name>
    <message>
        <source>not a protocol: %1</source>
        <translation>kein Protokoll: %1</translation>
    </message>
    <message>
        <source>From protocol %1</source>
        <translation>Aus dem Protokoll %1</translation>
    </message>
    <message>
        <source>Open protocol %1</source>
        <translation>Protokoll %1 öffnen</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>A therapy session: blocks of exercises in sets, reps and rests</source>
        <translation>Eine Therapiesitzung: Blöcke von Übungen in Sätzen, Wiederholungen und Pausen</translation>
    </message>
    <message>
        <source>Not opened</source>
        <translation>Nicht geöffnet</translation>
    </message>
    <message>
        <source>Open protocol</source>
        <translation>Protokoll öffnen</translation>
    </message>
    <message>
        <source>Protocol (*.json);;All files (*)</source>
        <translation>Protokoll (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>No protocol</source>
        <translation>Kein Protokoll</translation>
    </message>
    <message>
        <source>Tick &quot;Run this protocol&quot; in the Protocol tab first.</source>
        <translation>Zuerst im Reiter Protokoll „Dieses Protokoll ausführen“ ankreuzen.</translation>
    </message>
    <message>
        <source>Save protocol</source>
        <translation>Protokoll speichern</translation>
    </message>
    <message>
        <source>Protocol (*.json)</source>
        <translation>Protokoll (*.json)</translation>
    </message>
    <message>
        <source>Not saved</source>
        <translation>Nicht gespeichert</translation>
    </message>
    <message>
        <source>Run the protocol to see the results per block.</source>
        <translation>Das Protokoll laufen lassen, um die Ergebnisse je Block zu sehen.</translation>
    </message>
    <message>
        <source>Open &amp;protocol…</source>
        <translation>&amp;Protokoll öffnen…</translation>
    </message>
    <message>
        <source>Save pro&amp;tocol as…</source>
        <translation>Protokoll speichern un&amp;ter…</translation>
    </message>
</context>
<context>
    <name>ProtocolTimeline</name>
    <message>
        <source>total %1</source>
        <translation>gesamt %1</translation>
    </message>
    <message>
        <source>No protocol</source>
        <translation>Kein Protokoll</translation>
    </message>
</context>
<context>
    <name>ProtocolWords</name>
    <message>
        <source>rest after set %1 of %2</source>
        <translation>Pause nach Satz %1 von %2</translation>
    </message>
    <message>
        <source>move into set %1 of %2</source>
        <translation>Bewegung in Satz %1 von %2</translation>
    </message>
    <message>
        <source>end of set %1 of %2</source>
        <translation>Ende von Satz %1 von %2</translation>
    </message>
    <message>
        <source>%1 × %2 reps</source>
        <translation>%1 × %2 Wdh.</translation>
    </message>
    <message>
        <source>hold</source>
        <translation>halten</translation>
    </message>
    <message>
        <source>return to rest</source>
        <translation>zurück in Ruhe</translation>
    </message>
    <message>
        <source>, rest %L1 s (%2)</source>
        <translation>, Pause %L1 s (%2)</translation>
    </message>
    <message>
        <source>, speed %L1–%L2 %</source>
        <translation>, Tempo %L1–%L2 %</translation>
    </message>
    <message>
        <source>, +%L1° a set up to %L2°</source>
        <translation>, +%L1° je Satz bis %L2°</translation>
    </message>
    <message>
        <source>Session ended</source>
        <translation>Sitzung beendet</translation>
    </message>
    <message>
        <source>Approach · session %1 left</source>
        <translation>Anfahrt · Sitzung noch %1</translation>
    </message>
    <message>
        <source>set %1 of %2 · rep %3 of %4</source>
        <translation>Satz %1 von %2 · Wdh. %3 von %4</translation>
    </message>
    <message>
        <source>Block %1 of %2 (%3) · %4 · block %5 left · session %6 left</source>
        <translation>Block %1 von %2 (%3) · %4 · Block noch %5 · Sitzung noch %6</translation>
    </message>
    <message>
        <source>set %1 of %2, rep %3</source>
        <translation>Satz %1 von %2, Wdh. %3</translation>
    </message>
    <message>
        <source>Block %1 of %2 · %3 · %4 / %5 left</source>
        <translation>Block %1 von %2 · %3 · noch %4 / %5</translation>
    </message>
    <message>
        <source>Run the protocol</source>
        <translation>Das Protokoll ausführen</translation>
    </message>
    <message>
        <source>Run the exercise instead of the protocol</source>
        <translation>Die Übung statt des Protokolls ausführen</translation>
    </message>
    <message>
        <source>Protocol name</source>
        <translation>Name des Protokolls</translation>
    </message>
    <message>
        <source>Add block %1</source>
        <translation>Block %1 hinzufügen</translation>
    </message>
    <message>
        <source>Remove block %1</source>
        <translation>Block %1 entfernen</translation>
    </message>
    <message>
        <source>Move block %1 up</source>
        <translation>Block %1 nach vorn</translation>
    </message>
    <message>
        <source>%1 of block %2: %3 → %4</source>
        <translation>%1 von Block %2: %3 → %4</translation>
    </message>
    <message>
        <source>Exercise of block %1</source>
        <translation>Übung von Block %1</translation>
    </message>
</context>
<context>
    <name>RecordingPicker</name>
    <message>
        <source>The file could not be read.</source>
        <translation>Die Datei konnte nicht gelesen werden.</translation>
    </message>
    <message>
        <source>%1: cannot be opened (%2)</source>
        <translation>%1: kann nicht geöffnet werden (%2)</translation>
    </message>
    <message>
        <source>%1: has no header line (expected column names, e.g. t_s,theta_rad,current_A)</source>
        <translation>%1: hat keine Kopfzeile (erwartet sind Spaltennamen, z. B. t_s,theta_rad,current_A)</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Aufzeichnung</translation>
    </message>
    <message>
        <source>a CSV file: the run CSV of KJO Sim or any CSV with a header</source>
        <translation>eine CSV-Datei: die Lauf-CSV von KJO Sim oder jede CSV mit Kopfzeile</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>Winkel</translation>
    </message>
    <message>
        <source>The unit of the angle column</source>
        <translation>Die Einheit der Winkelspalte</translation>
    </message>
    <message>
        <source>Current (A)</source>
        <translation>Strom (A)</translation>
    </message>
    <message>
        <source>Read</source>
        <translation>Lesen</translation>
    </message>
    <message>
        <source>Read the recording with these columns</source>
        <translation>Die Aufzeichnung mit diesen Spalten lesen</translation>
    </message>
    <message>
        <source>Open a recording</source>
        <translation>Eine Aufzeichnung öffnen</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV-Dateien (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Not a run CSV of KJO Sim: name the columns that hold time, angle and current, then press Read.</source>
        <translation>Keine Lauf-CSV von KJO Sim: die Spalten für Zeit, Winkel und Strom benennen, dann Lesen drücken.</translation>
    </message>
    <message>
        <source>%1: %2 rows, %L3 s (angle %4, current %5)</source>
        <translation>%1: %2 Zeilen, %L3 s (Winkel %4, Strom %5)</translation>
    </message>
</context>
<context>
    <name>RecoveryBar</name>
    <message>
        <source>Keep as CSV</source>
        <translation>Als CSV behalten</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation>Speichern unter…</translation>
    </message>
    <message>
        <source>Show in folder</source>
        <translation>Im Ordner zeigen</translation>
    </message>
    <message>
        <source>Restore setup</source>
        <translation>Einstellungen wiederherstellen</translation>
    </message>
    <message>
        <source>Load the patient, exercise and controller of the crashed run</source>
        <translation>Patient, Übung und Regler des abgestürzten Laufs laden</translation>
    </message>
    <message>
        <source>Save the recovered recording</source>
        <translation>Die wiederhergestellte Aufzeichnung speichern</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Not saved</source>
        <translation>Nicht gespeichert</translation>
    </message>
    <message>
        <source>Recovered recording saved as %1</source>
        <translation>Wiederhergestellte Aufzeichnung gespeichert als %1</translation>
    </message>
    <message>
        <source>Setup not restored</source>
        <translation>Einstellungen nicht wiederhergestellt</translation>
    </message>
    <message>
        <source>Recovered recording kept as %1</source>
        <translation>Wiederhergestellte Aufzeichnung behalten als %1</translation>
    </message>
    <message>
        <source>Not kept: %1</source>
        <translation>Nicht behalten: %1</translation>
    </message>
    <message>
        <source>Not deleted: %1</source>
        <translation>Nicht gelöscht: %1</translation>
    </message>
    <message>
        <source>A recording from an interrupted session was found (%1, %2 rows): %3</source>
        <translation>Eine Aufzeichnung aus einer unterbrochenen Sitzung wurde gefunden (%1, %2 Zeilen): %3</translation>
    </message>
    <message>
        <source> — patient “%1”, exercise “%2”</source>
        <translation> — Patient „%1“, Übung „%2“</translation>
    </message>
    <message>
        <source> — not a readable recording (no CSV header)</source>
        <translation> — keine lesbare Aufzeichnung (keine CSV-Kopfzeile)</translation>
    </message>
</context>
<context>
    <name>RehearseFieldList</name>
    <message>
        <source>Tick what varies, each by ± % of the profile&apos;s value:</source>
        <translation>Ankreuzen, was variiert, jeweils um ± % des Profilwerts:</translation>
    </message>
</context>
<context>
    <name>RehearsePanel</name>
    <message>
        <source>not used by this patient&apos;s own-torque model</source>
        <translation>vom Eigenmoment-Modell dieses Patienten nicht verwendet</translation>
    </message>
    <message>
        <source>worked out by the profile from others</source>
        <translation>vom Profil aus anderen berechnet</translation>
    </message>
    <message>
        <source>zero for this patient (± % of 0 is 0)</source>
        <translation>null für diesen Patienten (± % von 0 ist 0)</translation>
    </message>
    <message>
        <source>refused for this profile</source>
        <translation>für dieses Profil abgelehnt</translation>
    </message>
    <message>
        <source>Varied for this patient: no field, and the spasm onsets.</source>
        <translation>Für diesen Patienten variiert: kein Feld, und die Spasmus-Einsätze.</translation>
    </message>
    <message>
        <source>Varied for this patient: no field.</source>
        <translation>Für diesen Patienten variiert: kein Feld.</translation>
    </message>
    <message numerus="yes">
        <source>Varied for this patient: %n field(s) (%1), and the spasm onsets.</source>
        <translation>
            <numerusform>Für diesen Patienten variiert: %n Feld (%1), und die Spasmus-Einsätze.</numerusform>
            <numerusform>Für diesen Patienten variiert: %n Felder (%1), und die Spasmus-Einsätze.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Varied for this patient: %n field(s) (%1).</source>
        <translation>
            <numerusform>Für diesen Patienten variiert: %n Feld (%1).</numerusform>
            <numerusform>Für diesen Patienten variiert: %n Felder (%1).</numerusform>
        </translation>
    </message>
    <message>
        <source> Not varied: the one field of this choice, as it does not apply to this patient: %1.</source>
        <translation> Nicht variiert: das eine Feld dieser Auswahl, da es für diesen Patienten nicht gilt: %1.</translation>
    </message>
    <message>
        <source> Not varied: %1 of the %2 fields of this choice, as they do not apply to this patient: %3.</source>
        <translation> Nicht variiert: %1 der %2 Felder dieser Auswahl, da sie für diesen Patienten nicht gelten: %3.</translation>
    </message>
    <message>
        <source> The spasm onsets are not varied (hover for why).</source>
        <translation> Die Spasmus-Einsätze werden nicht variiert (Grund beim Überfahren).</translation>
    </message>
    <message>
        <source>Rehearse the exercise</source>
        <translation>Die Übung im Probelauf prüfen</translation>
    </message>
    <message>
        <source>Runs this patient, exercise and controller over many likely variations of the patient and judges every run. Variation 0 is the profile as it is.</source>
        <translation>Lässt diesen Patienten, diese Übung und diesen Regler über viele wahrscheinliche Varianten des Patienten laufen und bewertet jeden Lauf. Variante 0 ist das Profil, wie es ist.</translation>
    </message>
    <message>
        <source>What varies</source>
        <translation>Was variiert</translation>
    </message>
    <message>
        <source> variations</source>
        <translation> Varianten</translation>
    </message>
    <message>
        <source>How many likely patients, the profile itself included (1 to %1)</source>
        <translation>Wie viele wahrscheinliche Patienten, das Profil selbst eingeschlossen (1 bis %1)</translation>
    </message>
    <message>
        <source>The same seed gives the same variations, here and in kjosim-cli study</source>
        <translation>Der gleiche Startwert ergibt dieselben Varianten, hier und in kjosim-cli study</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>How many</source>
        <translation>Wie viele</translation>
    </message>
    <message>
        <source>Identified uncertainty (the intervals of a fit to the device&apos;s recording) is offered once this patient&apos;s profile is identified: Patient tab, Identify from a recording…</source>
        <translation>Die bestimmte Unsicherheit (die Intervalle einer Anpassung an die Aufzeichnung der Orthese) wird angeboten, sobald das Profil dieses Patienten bestimmt ist: Reiter Patient, Aus einer Aufzeichnung bestimmen…</translation>
    </message>
    <message>
        <source>Run rehearsal</source>
        <translation>Probelauf starten</translation>
    </message>
    <message>
        <source>%v of %m runs</source>
        <translation>%v von %m Läufen</translation>
    </message>
    <message>
        <source>Rehearsal verdict</source>
        <translation>Bewertung des Probelaufs</translation>
    </message>
    <message>
        <source>Open worst case</source>
        <translation>Schlechtesten Fall öffnen</translation>
    </message>
    <message>
        <source>Loads the worst variation into the Patient, Exercise and Controller tabs as a normal run: press Start to watch it. Edit &gt; Undo returns to the studied patient.</source>
        <translation>Lädt die schlechteste Variante als normalen Lauf in die Reiter Patient, Übung und Regler: Start drücken, um ihn anzusehen. Bearbeiten &gt; Rückgängig führt zum untersuchten Patienten zurück.</translation>
    </message>
    <message>
        <source>Replay in the leg view</source>
        <translation>In der Beinansicht wiedergeben</translation>
    </message>
    <message>
        <source>Plays the worst variation back in the Leg tab, with its own patient, without changing the setup tabs</source>
        <translation>Gibt die schlechteste Variante im Reiter Bein mit ihrem eigenen Patienten wieder, ohne die Einstellungsreiter zu ändern</translation>
    </message>
    <message>
        <source>No rehearsal yet: choose what varies and press Run rehearsal. The verdict for the whole population appears here.</source>
        <translation>Noch kein Probelauf: wählen, was variiert, und Probelauf starten drücken. Die Bewertung für die ganze Population erscheint hier.</translation>
    </message>
    <message>
        <source>Cannot rehearse: %1</source>
        <translation>Probelauf nicht möglich: %1</translation>
    </message>
    <message>
        <source> %1 to %2</source>
        <translation> %1 bis %2</translation>
    </message>
    <message>
        <source>the spasm onsets (random onsets per variation)</source>
        <translation>die Spasmus-Einsätze (zufällige Einsätze je Variante)</translation>
    </message>
    <message>
        <source>it</source>
        <comment>the field</comment>
        <translation>es</translation>
    </message>
    <message>
        <source>Spasm onsets: %1</source>
        <translation>Spasmus-Einsätze: %1</translation>
    </message>
    <message>
        <source> Hover for each one&apos;s ± % and reason.</source>
        <translation> Beim Überfahren: ± % und Grund jedes Feldes.</translation>
    </message>
    <message>
        <source>Varied:
%1</source>
        <translation>Variiert:
%1</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>

Not varied for this profile:
%1</source>
        <translation>

Für dieses Profil nicht variiert:
%1</translation>
    </message>
    <message>
        <source>Cannot rehearse: nothing varies. Tick at least one field.</source>
        <translation>Probelauf nicht möglich: nichts variiert. Mindestens ein Feld ankreuzen.</translation>
    </message>
    <message>
        <source>The run in progress must end first (Stop, or let it finish): a rehearsal uses every core.</source>
        <translation>Der laufende Lauf muss zuerst enden (Stopp, oder enden lassen): ein Probelauf belegt jeden Prozessorkern.</translation>
    </message>
    <message>
        <source>Runs every variation on every core</source>
        <translation>Lässt jede Variante auf jedem Prozessorkern laufen</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Start…</translation>
    </message>
    <message>
        <source>Running %1 variations…</source>
        <translation>%1 Varianten laufen…</translation>
    </message>
    <message>
        <source>%1 of %2 runs · %3 elapsed%4</source>
        <translation>%1 von %2 Läufen · %3 vergangen%4</translation>
    </message>
    <message>
        <source> · about %1 left</source>
        <translation> · noch etwa %1</translation>
    </message>
    <message>
        <source>Cancelled after %1 of %2 runs (%3).</source>
        <translation>Abgebrochen nach %1 von %2 Läufen (%3).</translation>
    </message>
    <message>
        <source>Cancelled after %1 of %2 runs: no verdict (a rehearsal judges the whole population).</source>
        <translation>Abgebrochen nach %1 von %2 Läufen: keine Bewertung (ein Probelauf bewertet die ganze Population).</translation>
    </message>
    <message>
        <source>%1 runs in %2 on %3 cores.</source>
        <translation>%1 Läufe in %2 auf %3 Prozessorkernen.</translation>
    </message>
    <message>
        <source>%1 variations of %2 · runs of %3 s · seed %4</source>
        <translation>%1 Varianten von %2 · Läufe von %3 s · Startwert %4</translation>
    </message>
    <message>
        <source>Member %1: </source>
        <translation>Variante %1: </translation>
    </message>
    <message>
        <source>The setup tabs show the worst case; this result is for the patient studied. Edit &gt; Undo returns to it.</source>
        <translation>Die Einstellungsreiter zeigen den schlechtesten Fall; dieses Ergebnis gilt für den untersuchten Patienten. Bearbeiten &gt; Rückgängig führt zu ihm zurück.</translation>
    </message>
    <message>
        <source>Stale: the patient, exercise or controller changed after this rehearsal. Run it again for a verdict on the setup as it is now.</source>
        <translation>Veraltet: Patient, Übung oder Regler haben sich nach diesem Probelauf geändert. Erneut starten für eine Bewertung der jetzigen Einstellungen.</translation>
    </message>
    <message>
        <source>Worst case %1 · %2</source>
        <translation>Schlechtester Fall %1 · %2</translation>
    </message>
    <message>
        <source>Worst case of the rehearsal (variation %1 of %2%3; to 4 significant digits). Edit &gt; Undo returns to the studied patient.</source>
        <translation>Schlechtester Fall des Probelaufs (Variante %1 von %2%3; auf 4 signifikante Stellen). Bearbeiten &gt; Rückgängig führt zum untersuchten Patienten zurück.</translation>
    </message>
    <message>
        <source>Worst case %1 of the rehearsal</source>
        <translation>Schlechtester Fall %1 des Probelaufs</translation>
    </message>
    <message>
        <source>Rehearse</source>
        <translation>Probelauf</translation>
    </message>
    <message>
        <source>Which of the patient&apos;s values vary from one likely patient to the next, and by how much (the text below lists them)</source>
        <translation>Welche Werte des Patienten von einem wahrscheinlichen Patienten zum nächsten schwanken, und wie stark (der Text darunter nennt sie)</translation>
    </message>
    <message>
        <source>Table-based profile</source>
        <translation>Profil aus Tabellenwerten</translation>
    </message>
    <message>
        <source>Day to day</source>
        <translation>Von Tag zu Tag</translation>
    </message>
    <message>
        <source>Identified (recording)</source>
        <translation>Identifiziert (Aufzeichnung)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>ReportContent</name>
    <message>
        <source>invalid scenario: %1</source>
        <translation>ungültiges Szenario: %1</translation>
    </message>
    <message>
        <source>the run has no history to chart</source>
        <translation>der Lauf hat keinen Verlauf für die Diagramme</translation>
    </message>
    <message>
        <source>the comparison %1 has no history to chart</source>
        <translation>der Vergleich %1 hat keinen Verlauf für die Diagramme</translation>
    </message>
    <message>
        <source>KJO Sim report: %1</source>
        <translation>KJO-Sim-Bericht: %1</translation>
    </message>
    <message>
        <source>cannot start the PDF</source>
        <translation>das PDF kann nicht begonnen werden</translation>
    </message>
    <message>
        <source>The session, block by block</source>
        <translation>Die Sitzung, Block für Block</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>, after the device&apos;s approach of %1 s</source>
        <translation>, nach der Anfahrt des Geräts von %1 s</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n block(s), %2 in all (min:s%3). In each block&apos;s bar the sets&apos; exercise is solid, the rests pale, the moves grey.</source>
        <translation>
            <numerusform>%1: %n Block, %2 insgesamt (min:s%3). Im Balken jedes Blocks ist die Übung der Sätze durchgezogen, die Pausen blass, die Wege grau.</numerusform>
            <numerusform>%1: %n Blöcke, %2 insgesamt (min:s%3). Im Balken jedes Blocks ist die Übung der Sätze durchgezogen, die Pausen blass, die Wege grau.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <comment>sets run of the block&apos;s sets</comment>
        <translation>%1 von %2</translation>
    </message>
    <message>
        <source>not run</source>
        <translation>nicht gelaufen</translation>
    </message>
    <message>
        <source>Block</source>
        <translation>Block</translation>
    </message>
    <message>
        <source>Sets</source>
        <translation>Sätze</translation>
    </message>
    <message>
        <source>Run time</source>
        <translation>Laufzeit</translation>
    </message>
    <message>
        <source>RMS error [°]</source>
        <translation>RMS-Fehler [°]</translation>
    </message>
    <message>
        <source>Max error [°]</source>
        <translation>Max. Fehler [°]</translation>
    </message>
    <message>
        <source>Peak current [A]</source>
        <translation>Max. Strom [A]</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>Each block judged on its own rows (run time, min:s), with the patient&apos;s clinical limits; the reasons and where they happened are under each block&apos;s charts.</source>
        <translation>Jeder Block ist nach seinen eigenen Zeilen bewertet (Laufzeit, min:s), mit den klinischen Grenzen des Patienten; die Gründe und wo sie auftraten, stehen unter den Diagrammen jedes Blocks.</translation>
    </message>
    <message>
        <source>Block %1 · %2 · %3–%4</source>
        <translation>Block %1 · %2 · %3–%4</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>KJO Sim — report of a simulated run</source>
        <translation>KJO Sim — Bericht über einen simulierten Lauf</translation>
    </message>
    <message>
        <source>(not saved)</source>
        <translation>(nicht gespeichert)</translation>
    </message>
    <message>
        <source>Product</source>
        <translation>Produkt</translation>
    </message>
    <message>
        <source>Report created</source>
        <translation>Bericht erstellt</translation>
    </message>
    <message>
        <source>Patient id (pseudonymous)</source>
        <translation>Patienten-ID (pseudonym)</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <source>Session file</source>
        <translation>Sitzungsdatei</translation>
    </message>
    <message>
        <source>Session fingerprint (SHA-256): %1</source>
        <translation>Fingerabdruck der Sitzung (SHA-256): %1</translation>
    </message>
    <message>
        <source>the device&apos;s approach before it is not judged</source>
        <translation>die Anfahrt des Geräts davor wird nicht bewertet</translation>
    </message>
    <message>
        <source>the start-up before it is not judged</source>
        <translation>die Anlaufphase davor wird nicht bewertet</translation>
    </message>
    <message>
        <source>Judged against the limits of the profile “%1” over %2 s of simulated time. %3 %4: %5.</source>
        <translation>Bewertet an den Grenzen des Profils „%1“ über %2 s simulierte Zeit. %3 %4: %5.</translation>
    </message>
    <message>
        <source>Patient and orthosis</source>
        <translation>Patient und Orthese</translation>
    </message>
    <message>
        <source>%1 (the approach; %2 with a paper start)</source>
        <translation>%1 (die Anfahrt; %2 bei einem Start wie im Paper)</translation>
    </message>
    <message>
        <source>Derived plant (docs/model.md §1)</source>
        <translation>Abgeleitete Strecke (docs/model.md §1)</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Symbol</source>
        <translation>Symbol</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Total inertia about the knee</source>
        <translation>Gesamtträgheitsmoment um das Knie</translation>
    </message>
    <message>
        <source>Viscous friction</source>
        <translation>Viskose Reibung</translation>
    </message>
    <message>
        <source>Coulomb friction</source>
        <translation>Coulomb-Reibung</translation>
    </message>
    <message>
        <source>Gravity torque amplitude</source>
        <translation>Amplitude des Schweremoments</translation>
    </message>
    <message>
        <source>Motor torque constant (at the knee)</source>
        <translation>Drehmomentkonstante des Motors (am Knie)</translation>
    </message>
    <message>
        <source>Normalised inertia</source>
        <translation>Normierte Trägheit</translation>
    </message>
    <message>
        <source>Shank and foot mass</source>
        <translation>Masse Unterschenkel und Fuß</translation>
    </message>
    <message>
        <source>Shank length</source>
        <translation>Unterschenkellänge</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source> on the run&apos;s time axis: the device&apos;s approach from the rest angle (shaded, 0–%1, not judged), then the exercise</source>
        <translation> auf der Zeitachse des Laufs: die Anfahrt des Geräts aus dem Ruhewinkel (schattiert, 0–%1, nicht bewertet), dann die Übung</translation>
    </message>
    <message>
        <source>none does</source>
        <translation>keine tut es</translation>
    </message>
    <message numerus="yes">
        <source>%n mark(s)</source>
        <translation>
            <numerusform>%n Markierung</numerusform>
            <numerusform>%n Markierungen</numerusform>
        </translation>
    </message>
    <message>
        <source>Desired knee angle θd over the run%1, inside the allowed 0–120° band; a mark would show where it breaks the patient&apos;s speed or acceleration limit (%2).</source>
        <translation>Soll-Kniewinkel θd über den Lauf%1, innerhalb des erlaubten Bereichs 0–120°; eine Markierung zeigte, wo er die Geschwindigkeits- oder Beschleunigungsgrenze des Patienten verletzt (%2).</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>Gains</source>
        <translation>Verstärkungen</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Changes during the run</source>
        <translation>Änderungen während des Laufs</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Ab</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>New value</source>
        <translation>Neuer Wert</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more change(s), from t = %1 s to %2 s (all in the session file, in the appendix). On the charts they are marked in at most %3 groups.</source>
        <translation>
            <numerusform>… und %n weitere Änderung, von t = %1 s bis %2 s (alle in der Sitzungsdatei, im Anhang). In den Diagrammen sind sie in höchstens %3 Gruppen markiert.</numerusform>
            <numerusform>… und %n weitere Änderungen, von t = %1 s bis %2 s (alle in der Sitzungsdatei, im Anhang). In den Diagrammen sind sie in höchstens %3 Gruppen markiert.</numerusform>
        </translation>
    </message>
    <message>
        <source>Charts over the whole run</source>
        <translation>Diagramme über den ganzen Lauf</translation>
    </message>
    <message>
        <source>0 to %1 s, the main run (%2) in solid lines</source>
        <translation>0 bis %1 s, der Hauptlauf (%2) in durchgezogenen Linien</translation>
    </message>
    <message>
        <source>; each comparison in its own line, named under the first chart and under Comparisons</source>
        <translation>; jeder Vergleich in seiner eigenen Linie, benannt unter dem ersten Diagramm und unter Vergleiche</translation>
    </message>
    <message>
        <source>; the device&apos;s approach (0–%1) shaded: not judged</source>
        <translation>; die Anfahrt des Geräts (0–%1) schattiert: nicht bewertet</translation>
    </message>
    <message>
        <source>Poses at the moments that matter</source>
        <translation>Stellungen in den entscheidenden Momenten</translation>
    </message>
    <message>
        <source>Metrics</source>
        <translation>Kennzahlen</translation>
    </message>
    <message>
        <source>Simulated time</source>
        <translation>Simulierte Zeit</translation>
    </message>
    <message>
        <source>Length of the run</source>
        <translation>Länge des Laufs</translation>
    </message>
    <message>
        <source>Metric</source>
        <translation>Kennzahl</translation>
    </message>
    <message>
        <source>What it measures</source>
        <translation>Was sie misst</translation>
    </message>
    <message>
        <source>Comparisons</source>
        <translation>Vergleiche</translation>
    </message>
    <message>
        <source>The same patient, exercise and run with another controller (or gain set); each is drawn over the charts above in the line named here. Metrics side by side (the same formatting as the window):</source>
        <translation>Derselbe Patient, dieselbe Übung und derselbe Lauf mit einem anderen Regler (oder Verstärkungssatz); jeder ist über die Diagramme oben in der hier genannten Linie gezeichnet. Kennzahlen nebeneinander (formatiert wie im Fenster):</translation>
    </message>
    <message>
        <source>Main run</source>
        <translation>Hauptlauf</translation>
    </message>
    <message>
        <source>%1 — solid lines</source>
        <translation>%1 — durchgezogene Linien</translation>
    </message>
    <message>
        <source>Comparison %1</source>
        <translation>Vergleich %1</translation>
    </message>
    <message>
        <source>%1 — %2 line</source>
        <translation>%1 — Linie %2</translation>
    </message>
    <message>
        <source>Appendix: the protocol file</source>
        <translation>Anhang: die Protokolldatei</translation>
    </message>
    <message>
        <source>Appendix: the session file</source>
        <translation>Anhang: die Sitzungsdatei</translation>
    </message>
    <message>
        <source>File &gt; Open protocol in kjosim, or kjosim-cli run --protocol FILE.json. Its SHA-256:</source>
        <translation>Datei &gt; Protokoll öffnen in kjosim, oder kjosim-cli run --protocol FILE.json. Ihr SHA-256:</translation>
    </message>
    <message>
        <source>kjosim --session FILE.json, or kjosim-cli run --session FILE.json. The original file&apos;s SHA-256:</source>
        <translation>kjosim --session FILE.json, oder kjosim-cli run --session FILE.json. SHA-256 der ursprünglichen Datei:</translation>
    </message>
    <message>
        <source>protocol</source>
        <comment>the file in the appendix</comment>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>session</source>
        <comment>the file in the appendix</comment>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>To rerun: copy the %1 below into a file FILE.json (pdftotext -layout gives it back; leave out the page footers; a line broken to fit the page goes on after ↪ on the next line: join them, e.g. sed -z &apos;s/\n↪//g&apos;), then run %2</source>
        <translation>Zum Wiederholen: die %1 unten in eine Datei FILE.json kopieren (pdftotext -layout gibt sie zurück; die Fußzeilen der Seiten weglassen; eine Zeile, die für die Seite umbrochen wurde, geht nach ↪ auf der nächsten Zeile weiter: sie zusammenfügen, z. B. sed -z &apos;s/\n↪//g&apos;), dann ausführen: %2</translation>
    </message>
    <message>
        <source>The same session, self-contained (every file it names written out)</source>
        <translation>Dieselbe Sitzung, in sich vollständig (jede genannte Datei ausgeschrieben)</translation>
    </message>
    <message>
        <source>unnamed exercise</source>
        <translation>unbenannte Übung</translation>
    </message>
    <message numerus="yes">
        <source>%1 … %2 (%n rows)</source>
        <translation>
            <numerusform>%1 … %2 (%n Zeile)</numerusform>
            <numerusform>%1 … %2 (%n Zeilen)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ReportPoses</name>
    <message>
        <source>Start</source>
        <comment>the run&apos;s</comment>
        <translation>Start</translation>
    </message>
    <message>
        <source>End of the approach: the exercise begins</source>
        <translation>Ende der Anfahrt: die Übung beginnt</translation>
    </message>
    <message>
        <source>Largest error after the start-up: %1°</source>
        <translation>Größter Fehler nach der Anlaufphase: %1°</translation>
    </message>
    <message>
        <source>Peak current: %1 A, %2 % of i_max</source>
        <translation>Spitzenstrom: %1 A, %2 % von i_max</translation>
    </message>
    <message>
        <source>First stop contact, at the %1° stop</source>
        <translation>Erster Anschlagkontakt, am %1°-Anschlag</translation>
    </message>
    <message>
        <source>Emergency stop: the drive is off</source>
        <translation>Not-Halt: der Antrieb ist aus</translation>
    </message>
    <message>
        <source>The knee seen from the side (the patient faces right) as the leg view draws it: the shank and foot at θ, the dashed ghost where the exercise wants them (θd), the 0° and 120° stops and the free range (grey arc), the exercise&apos;s range (blue arc), the motor&apos;s torque as an arc arrow at the knee (its length the share of i_max, blue, orange when high, vermillion at the limit), the patient&apos;s torque τk in green, a push τext in purple; positive torques turn towards flexion (clockwise here).</source>
        <translation>Das Knie von der Seite (der Patient blickt nach rechts), wie die Beinansicht es zeichnet: Unterschenkel und Fuß bei θ, gestrichelt, wo die Übung sie haben will (θd), die Anschläge 0° und 120° und der freie Bereich (grauer Bogen), der Bewegungsumfang der Übung (blauer Bogen), das Motormoment als Bogenpfeil am Knie (seine Länge der Anteil an i_max, blau, orange wenn hoch, zinnoberrot an der Grenze), das Moment des Patienten τk in Grün, ein Anstoß τext in Violett; positive Momente drehen zur Beugung (hier im Uhrzeigersinn).</translation>
    </message>
</context>
<context>
    <name>ReportSuggestions</name>
    <message>
        <source>%1 (a new table)</source>
        <translation>%1 (eine neue Tabelle)</translation>
    </message>
    <message>
        <source>What to do next</source>
        <translation>Nächste Schritte</translation>
    </message>
    <message>
        <source>No suggestion for this reason with this setup.</source>
        <translation>Kein Vorschlag für diesen Grund bei dieser Einstellung.</translation>
    </message>
    <message>
        <source>Controller tab &gt; Tune for this patient</source>
        <translation>Reiter Regler &gt; Für diesen Patienten abstimmen</translation>
    </message>
</context>
<context>
    <name>RunController</name>
    <message>
        <source>Applied to the running session at t = %L1 s.</source>
        <translation>In die laufende Sitzung übernommen bei t = %L1 s.</translation>
    </message>
    <message>
        <source>Not applied to the running session: %1. It will be used at the next Start.</source>
        <translation>Nicht in die laufende Sitzung übernommen: %1. Gilt beim nächsten Start.</translation>
    </message>
    <message>
        <source>Emergency stop at t = %L1 s: motor current set to 0 A</source>
        <translation>Not-Halt bei t = %L1 s: Motorstrom auf 0 A gesetzt</translation>
    </message>
    <message>
        <source>The simulation is running slower than %1× (%2×)</source>
        <translation>Die Simulation läuft langsamer als %1× (%2×)</translation>
    </message>
    <message>
        <source>The simulation is running slower than real time (%1×)</source>
        <translation>Die Simulation läuft langsamer als Echtzeit (%1×)</translation>
    </message>
    <message>
        <source>There is no run to export yet.</source>
        <translation>Es gibt noch keinen Lauf zum Exportieren.</translation>
    </message>
    <message>
        <source>Pause or stop the run first.</source>
        <translation>Den Lauf zuerst pausieren oder stoppen.</translation>
    </message>
    <message>
        <source>The recording is not available: %1</source>
        <translation>Die Aufzeichnung ist nicht verfügbar: %1</translation>
    </message>
    <message>
        <source>There is no run to save yet.</source>
        <translation>Es gibt noch keinen Lauf zum Speichern.</translation>
    </message>
    <message>
        <source>No interrupted recording is pending.</source>
        <translation>Keine unterbrochene Aufzeichnung liegt vor.</translation>
    </message>
</context>
<context>
    <name>RunControlsText</name>
    <message>
        <source>Space</source>
        <translation>Leertaste</translation>
    </message>
    <message>
        <source>start / pause / resume (not while the focus is in a field or on a control)</source>
        <translation>Start / Pause / Weiter (nicht, solange der Fokus in einem Feld oder auf einem Bedienelement ist)</translation>
    </message>
    <message>
        <source>Ctrl+→</source>
        <translation>Strg+→</translation>
    </message>
    <message>
        <source>single step (paused; from rest it starts paused at t = 0)</source>
        <translation>Einzelschritt (pausiert; aus der Ruhe startet er pausiert bei t = 0)</translation>
    </message>
    <message>
        <source>Esc, F12</source>
        <translation>Esc, F12</translation>
    </message>
    <message>
        <source>emergency stop (from anywhere)</source>
        <translation>Not-Halt (von überall)</translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation>Strg+R</translation>
    </message>
    <message>
        <source>reset</source>
        <translation>zurücksetzen</translation>
    </message>
    <message>
        <source>follow live / whole run</source>
        <translation>live folgen / ganzer Lauf</translation>
    </message>
    <message>
        <source>setup tabs</source>
        <translation>Reiter der Einstellungen</translation>
    </message>
    <message>
        <source>Ctrl+1 / Ctrl+2</source>
        <translation>Strg+1 / Strg+2</translation>
    </message>
    <message>
        <source>clinical view / engineering view</source>
        <translation>klinische Ansicht / technische Ansicht</translation>
    </message>
    <message>
        <source>getting started (the built-in guide)</source>
        <translation>Erste Schritte (die eingebaute Anleitung)</translation>
    </message>
    <message>
        <source>Shift+F1</source>
        <translation>Umschalt+F1</translation>
    </message>
    <message>
        <source>what is this? (then click a panel)</source>
        <translation>Was ist das? (dann auf einen Bereich klicken)</translation>
    </message>
    <message>
        <source>Ctrl+O / Ctrl+S</source>
        <translation>Strg+O / Strg+S</translation>
    </message>
    <message>
        <source>open / save session</source>
        <translation>Sitzung öffnen / speichern</translation>
    </message>
    <message>
        <source>Ctrl+Shift+S</source>
        <translation>Strg+Umschalt+S</translation>
    </message>
    <message>
        <source>save session as</source>
        <translation>Sitzung speichern unter</translation>
    </message>
    <message>
        <source>Ctrl+Z / Ctrl+Shift+Z</source>
        <translation>Strg+Z / Strg+Umschalt+Z</translation>
    </message>
    <message>
        <source>undo / redo a setup edit</source>
        <translation>eine Änderung der Einstellungen rückgängig machen / wiederholen</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Strg+E</translation>
    </message>
    <message>
        <source>export the run as CSV</source>
        <translation>den Lauf als CSV exportieren</translation>
    </message>
    <message>
        <source>Ctrl+Shift+E</source>
        <translation>Strg+Umschalt+E</translation>
    </message>
    <message>
        <source>export the clinic report (PDF)</source>
        <translation>den klinischen Bericht exportieren (PDF)</translation>
    </message>
    <message>
        <source>Enter</source>
        <translation>Eingabe</translation>
    </message>
    <message>
        <source>apply an edited gain to the running session</source>
        <translation>eine geänderte Verstärkung in die laufende Sitzung übernehmen</translation>
    </message>
    <message>
        <source>Paused at t = %L1 s. Resume (Space) continues, Step (Ctrl+→) computes one control step, Esc stops.</source>
        <translation>Pausiert bei t = %L1 s. Weiter (Leertaste) setzt fort, Schritt (Strg+→) berechnet einen Regelschritt, Esc stoppt.</translation>
    </message>
</context>
<context>
    <name>RunToolBar</name>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pausiert</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Beendet</translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Gestoppt</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Start the run (Space)</source>
        <translation>Den Lauf starten (Leertaste)</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Pause / resume (Space)</source>
        <translation>Pausieren / fortsetzen (Leertaste)</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Compute a single control step while paused (Ctrl+→)</source>
        <translation>Einen einzelnen Regelschritt rechnen, während pausiert ist (Strg+→)</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <source>Emergency stop: end the run now (Esc)</source>
        <translation>Not-Halt: den Lauf sofort beenden (Esc)</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>Clear the charts and return to t = 0 (Ctrl+R)</source>
        <translation>Die Diagramme leeren und zu t = 0 zurückkehren (Strg+R)</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Tempo</translation>
    </message>
    <message>
        <source>max</source>
        <comment>as fast as the computer can</comment>
        <translation>max.</translation>
    </message>
    <message>
        <source>Simulated seconds per wall-clock second; max = as fast as the computer can</source>
        <translation>Simulierte Sekunden je Sekunde Uhrzeit; max. = so schnell, wie der Rechner kann</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Simulated time of a fixed-length run</source>
        <translation>Simulierte Zeit eines Laufs fester Länge</translation>
    </message>
    <message>
        <source>Continuous</source>
        <translation>Dauerlauf</translation>
    </message>
    <message>
        <source>Simulated time of the run</source>
        <translation>Simulierte Zeit des Laufs</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>Start a new run (Space)</source>
        <translation>Einen neuen Lauf starten (Leertaste)</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Start nicht möglich: %1</translation>
    </message>
    <message>
        <source>%1: run until stopped</source>
        <translation>%1: laufen, bis er gestoppt wird</translation>
    </message>
</context>
<context>
    <name>SessionDocument</name>
    <message>
        <source>Sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>Profiles</source>
        <translation>Profile</translation>
    </message>
    <message>
        <source>Exercises</source>
        <translation>Übungen</translation>
    </message>
    <message>
        <source>Untitled session[*] — KJO Sim</source>
        <translation>Unbenannte Sitzung[*] — KJO Sim</translation>
    </message>
    <message>
        <source>%1[*] — KJO Sim</source>
        <translation>%1[*] — KJO Sim</translation>
    </message>
    <message>
        <source>No recent files</source>
        <translation>Keine zuletzt geöffneten Dateien</translation>
    </message>
    <message>
        <source>The setup has changes that are not saved in a session.</source>
        <translation>Die Einstellungen haben Änderungen, die in keiner Sitzung gespeichert sind.</translation>
    </message>
    <message>
        <source>%1 has unsaved changes.</source>
        <translation>%1 hat ungespeicherte Änderungen.</translation>
    </message>
    <message>
        <source>Open %1?</source>
        <translation>Soll %1 geöffnet werden?</translation>
    </message>
    <message>
        <source>Opening %1 replaces the setup, and Edit &gt; Undo cannot bring these changes back. Save the session first?</source>
        <translation>Das Öffnen von %1 ersetzt die Einstellungen, und Bearbeiten &gt; Rückgängig kann diese Änderungen nicht zurückholen. Zuerst die Sitzung speichern?</translation>
    </message>
    <message>
        <source>Open without saving</source>
        <translation>Ohne Speichern öffnen</translation>
    </message>
    <message>
        <source>Quit KJO Sim?</source>
        <translation>KJO Sim beenden?</translation>
    </message>
    <message>
        <source>A run is paused at t = %L1 s; quitting ends it (its recording is deleted unless exported).</source>
        <translation>Ein Lauf ist bei t = %L1 s pausiert; Beenden beendet ihn (seine Aufzeichnung wird gelöscht, wenn sie nicht exportiert ist).</translation>
    </message>
    <message>
        <source>Save the session before quitting?</source>
        <translation>Die Sitzung vor dem Beenden speichern?</translation>
    </message>
    <message>
        <source>Quit without saving</source>
        <translation>Ohne Speichern beenden</translation>
    </message>
    <message>
        <source>End the run and quit</source>
        <translation>Lauf beenden und schließen</translation>
    </message>
    <message>
        <source>Open re&amp;cent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
</context>
<context>
    <name>SetupFiles</name>
    <message>
        <source>Open session</source>
        <translation>Sitzung öffnen</translation>
    </message>
    <message>
        <source>Session (*.json)</source>
        <translation>Sitzung (*.json)</translation>
    </message>
    <message>
        <source>Session not loaded</source>
        <translation>Sitzung nicht geladen</translation>
    </message>
    <message>
        <source>Session not saved</source>
        <translation>Sitzung nicht gespeichert</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Sitzung speichern</translation>
    </message>
    <message>
        <source>Save run as session</source>
        <translation>Lauf als Sitzung speichern</translation>
    </message>
    <message>
        <source>Export run (SI units: angles in rad, velocities in rad/s)</source>
        <translation>Lauf exportieren (SI-Einheiten: Winkel in rad, Geschwindigkeiten in rad/s)</translation>
    </message>
    <message>
        <source>CSV, SI units: angles in rad (*.csv)</source>
        <translation>CSV, SI-Einheiten: Winkel in rad (*.csv)</translation>
    </message>
    <message>
        <source>Not exported</source>
        <translation>Nicht exportiert</translation>
    </message>
    <message>
        <source>A run is active: stop it to change the patient or the exercise.</source>
        <translation>Ein Lauf ist aktiv: stoppen, um Patient oder Übung zu wechseln.</translation>
    </message>
    <message>
        <source>Not opened</source>
        <translation>Nicht geöffnet</translation>
    </message>
    <message>
        <source>unknown profile %1</source>
        <translation>unbekanntes Profil %1</translation>
    </message>
    <message>
        <source>Profile file: %1</source>
        <translation>Profildatei: %1</translation>
    </message>
    <message>
        <source>From session %1 (use Save as to keep the profile)</source>
        <translation>Aus der Sitzung %1 (Speichern unter behält das Profil)</translation>
    </message>
    <message>
        <source>Setup restored from %1. Verdict, rehearsal and tuning are not stored in a session: press Start (or Rehearse, Tune) to get them.</source>
        <translation>Einstellungen aus %1 wiederhergestellt. Bewertung, Probelauf und Abstimmung werden nicht in einer Sitzung gespeichert: Start (oder Probelauf, Abstimmen) drücken, um sie zu erhalten.</translation>
    </message>
    <message>
        <source>Not saved as a session: this setup runs a protocol, and a session file keeps one exercise. File &gt; Save protocol as… keeps the blocks with the profile, controller and run (or untick Run this protocol to save the exercise alone).</source>
        <translation>Nicht als Sitzung gespeichert: diese Einstellungen führen ein Protokoll aus, und eine Sitzungsdatei hält eine Übung. Datei &gt; Protokoll speichern unter… behält die Blöcke mit Profil, Regler und Lauf (oder „Dieses Protokoll ausführen“ abwählen, um nur die Übung zu speichern).</translation>
    </message>
    <message>
        <source>Not saved: the scenario is not valid (%1)</source>
        <translation>Nicht gespeichert: das Szenario ist ungültig (%1)</translation>
    </message>
    <message>
        <source>Session saved: %1  (kjosim-cli run --session accepts it)</source>
        <translation>Sitzung gespeichert: %1  (kjosim-cli run --session liest sie)</translation>
    </message>
    <message>
        <source>A run is active: stop it to open another session.</source>
        <translation>Ein Lauf ist aktiv: stoppen, um eine andere Sitzung zu öffnen.</translation>
    </message>
    <message>
        <source>another session</source>
        <translation>eine andere Sitzung</translation>
    </message>
    <message>
        <source>Exported the full-rate run (SI units, rad) to %1</source>
        <translation>Den Lauf in voller Abtastrate (SI-Einheiten, rad) exportiert nach %1</translation>
    </message>
    <message>
        <source>&amp;Open session…</source>
        <translation>Sitzung ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>&amp;Save session…</source>
        <translation>Sitzung &amp;speichern…</translation>
    </message>
    <message>
        <source>Save session &amp;as…</source>
        <translation>Sitzung speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Save run as sessio&amp;n…</source>
        <translation>&amp;Lauf als Sitzung speichern…</translation>
    </message>
    <message>
        <source>&amp;Export run as CSV…</source>
        <translation>Lauf als &amp;CSV exportieren…</translation>
    </message>
</context>
<context>
    <name>StudyFanChart</name>
    <message>
        <source>Tracking error  e = θd − θ</source>
        <translation>Nachführfehler  e = θd − θ</translation>
    </message>
    <message>
        <source>Motor current i</source>
        <translation>Motorstrom i</translation>
    </message>
    <message>
        <source>5–95 % of runs</source>
        <translation>5–95 % der Läufe</translation>
    </message>
    <message>
        <source>median</source>
        <translation>Median</translation>
    </message>
    <message>
        <source>nominal run (member 0)</source>
        <translation>Nennlauf (Variante 0)</translation>
    </message>
</context>
<context>
    <name>StudyHeatMap</name>
    <message>
        <source>The grid setting across (columns)</source>
        <translation>Die Gittereinstellung quer (Spalten)</translation>
    </message>
    <message>
        <source>The grid setting down (rows)</source>
        <translation>Die Gittereinstellung längs (Zeilen)</translation>
    </message>
    <message>
        <source>Across</source>
        <translation>Quer</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Längs</translation>
    </message>
    <message>
        <source>%1 at</source>
        <translation>%1 bei</translation>
    </message>
    <message>
        <source>No grid in this study</source>
        <translation>Kein Gitter in dieser Studie</translation>
    </message>
    <message>
        <source>Pass rate (share of OK runs at the point)</source>
        <translation>Bestehensquote (Anteil der OK-Läufe am Punkt)</translation>
    </message>
</context>
<context>
    <name>StudyPercentileTable</name>
    <message>
        <source>p5</source>
        <translation>p5</translation>
    </message>
    <message>
        <source>median</source>
        <translation>Median</translation>
    </message>
    <message>
        <source>p95</source>
        <translation>p95</translation>
    </message>
    <message>
        <source>max</source>
        <translation>max.</translation>
    </message>
    <message>
        <source>5th percentile over the runs (nearest rank): 95 % of the runs are at or above it</source>
        <translation>5. Perzentil über die Läufe (nächster Rang): 95 % der Läufe liegen darauf oder darüber</translation>
    </message>
    <message>
        <source>50th percentile (nearest rank): half of the runs are at or below it</source>
        <translation>50. Perzentil (nächster Rang): die Hälfte der Läufe liegt darauf oder darunter</translation>
    </message>
    <message>
        <source>95th percentile (nearest rank): 95 % of the runs are at or below it</source>
        <translation>95. Perzentil (nächster Rang): 95 % der Läufe liegen darauf oder darunter</translation>
    </message>
    <message>
        <source>The largest value of any run</source>
        <translation>Der größte Wert aller Läufe</translation>
    </message>
    <message>
        <source> (%1 of %2 runs)</source>
        <translation> (%1 von %2 Läufen)</translation>
    </message>
    <message>
        <source>
No run of the study has a value.</source>
        <translation>
Kein Lauf der Studie hat einen Wert.</translation>
    </message>
</context>
<context>
    <name>StudyResultsView</name>
    <message>
        <source>⚠ These results are from an earlier setup: the patient, exercise or controller has changed since. Run the rehearsal again to update them.</source>
        <translation>⚠ Diese Ergebnisse stammen von früheren Einstellungen: Patient, Übung oder Regler haben sich seitdem geändert. Den Probelauf erneut starten, um sie zu aktualisieren.</translation>
    </message>
    <message>
        <source>Grid point</source>
        <translation>Gitterpunkt</translation>
    </message>
    <message>
        <source>The controller settings whose runs the charts and the scatter show
(a click on a cell of the pass-rate map chooses it too)</source>
        <translation>Die Reglereinstellungen, deren Läufe die Diagramme und die Streuung zeigen
(ein Klick auf eine Zelle der Bestehensquote wählt sie auch)</translation>
    </message>
    <message>
        <source>Open in a window</source>
        <translation>In einem Fenster öffnen</translation>
    </message>
    <message>
        <source>Show these results in a separate, larger window
(it stays open beside the main window)</source>
        <translation>Diese Ergebnisse in einem eigenen, größeren Fenster zeigen
(es bleibt neben dem Hauptfenster offen)</translation>
    </message>
    <message>
        <source>Charts</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Percentiles</source>
        <translation>Perzentile</translation>
    </message>
    <message>
        <source>Scatter</source>
        <translation>Streuung</translation>
    </message>
    <message>
        <source>Pass rate</source>
        <translation>Bestehensquote</translation>
    </message>
    <message>
        <source>&lt;b&gt;Study results&lt;/b&gt;&lt;br&gt;No study results yet: run a rehearsal to see the spread over the population here.</source>
        <translation>&lt;b&gt;Ergebnisse der Studie&lt;/b&gt;&lt;br&gt;Noch keine Ergebnisse: einen Probelauf starten, um hier die Streuung über die Population zu sehen.</translation>
    </message>
    <message>
        <source>%1 runs</source>
        <translation>%1 Läufe</translation>
    </message>
    <message>
        <source>%1 runs: %2 members × %3 grid points</source>
        <translation>%1 Läufe: %2 Varianten × %3 Gitterpunkte</translation>
    </message>
    <message>
        <source> (cancelled: %1 of %2 made)</source>
        <translation> (abgebrochen: %1 von %2 gemacht)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Study results&lt;/b&gt; · %1&lt;br&gt;%2 · OK in %3 of %4</source>
        <translation>&lt;b&gt;Ergebnisse der Studie&lt;/b&gt; · %1&lt;br&gt;%2 · OK in %3 von %4</translation>
    </message>
    <message>
        <source>%1 · OK %2/%3</source>
        <translation>%1 · OK %2/%3</translation>
    </message>
    <message>
        <source>Band 5–95 %, line median of %1 runs%2; dashed: nominal run</source>
        <translation>Band 5–95 %, Linie Median von %1 Läufen%2; gestrichelt: Nennlauf</translation>
    </message>
    <message>
        <source> here</source>
        <translation> hier</translation>
    </message>
    <message>
        <source>Per %L1 s bin, each run contributes its peak in the bin (signed), so a short current spike is not averaged away;
the band holds the middle 90 % of the runs%2, the line is their median.
The dashed line is the nominal run (member 0: %3).
The error scale is fitted from %L4 s on (the start-up, which the verdict also leaves out, is clipped).</source>
        <translation>Je Intervall von %L1 s trägt jeder Lauf seine Spitze im Intervall bei (mit Vorzeichen), damit eine kurze Stromspitze nicht weggemittelt wird;
das Band hält die mittleren 90 % der Läufe%2, die Linie ist ihr Median.
Die gestrichelte Linie ist der Nennlauf (Variante 0: %3).
Die Fehlerskala ist ab %L4 s angepasst (die Anlaufphase, die auch die Bewertung auslässt, ist abgeschnitten).</translation>
    </message>
    <message>
        <source> at this grid point</source>
        <translation> an diesem Gitterpunkt</translation>
    </message>
    <message>
        <source>the base scenario, unchanged</source>
        <translation>das Grundszenario, unverändert</translation>
    </message>
    <message>
        <source>the base scenario with these settings</source>
        <translation>das Grundszenario mit diesen Einstellungen</translation>
    </message>
    <message>
        <source>Study results: %1 — KJO Sim</source>
        <translation>Ergebnisse der Studie: %1 — KJO Sim</translation>
    </message>
</context>
<context>
    <name>StudyScatter</name>
    <message>
        <source>The varied value on the horizontal axis</source>
        <translation>Der variierte Wert auf der waagrechten Achse</translation>
    </message>
    <message>
        <source>The metric on the vertical axis</source>
        <translation>Die Kennzahl auf der senkrechten Achse</translation>
    </message>
    <message>
        <source>Runs by their verdict</source>
        <translation>Läufe nach ihrer Bewertung</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>caution</source>
        <translation>Vorsicht</translation>
    </message>
    <message>
        <source>not OK</source>
        <translation>nicht OK</translation>
    </message>
    <message>
        <source>limit</source>
        <translation>Grenze</translation>
    </message>
    <message>
        <source>Varied value</source>
        <translation>Variierter Wert</translation>
    </message>
    <message>
        <source>Metric</source>
        <translation>Kennzahl</translation>
    </message>
    <message>
        <source>This study varies no profile value: nothing to plot.</source>
        <translation>Diese Studie variiert keinen Profilwert: nichts zu zeichnen.</translation>
    </message>
    <message>
        <source>Shown first: %1, the check the runs fail most often here (the first reason of %2 of the %3 runs that are not fully OK, out of %4).</source>
        <translation>Zuerst gezeigt: %1, die Prüfung, an der die Läufe hier am häufigsten scheitern (der erste Grund bei %2 der %3 nicht voll OK-Läufe, von %4).</translation>
    </message>
    <message>
        <source> The dots are over the whole run, start-up included; the verdict compares the line with the values after the start-up (and chattering per second too), so a dot below the line may still be a caution.</source>
        <translation> Die Punkte gelten für den ganzen Lauf, die Anlaufphase eingeschlossen; die Bewertung vergleicht die Linie mit den Werten nach der Anlaufphase (und Rattern je Sekunde auch), daher kann ein Punkt unter der Linie trotzdem „Vorsicht“ sein.</translation>
    </message>
    <message>
        <source> The dots are from the reaching time on; the verdict judges from the end of the start-up.</source>
        <translation> Die Punkte gelten ab der Erreichzeit; die Bewertung urteilt ab dem Ende der Anlaufphase.</translation>
    </message>
    <message>
        <source>Shown first: %1, the metric that best tells the runs that are not OK from the OK ones.</source>
        <translation>Zuerst gezeigt: %1, die Kennzahl, die die nicht-OK-Läufe am besten von den OK-Läufen trennt.</translation>
    </message>
    <message>
        <source> (The check failed most often, %1, has the same whole-run value in every run: nothing to plot.)</source>
        <translation> (Die am häufigsten verletzte Prüfung, %1, hat in jedem Lauf denselben Wert über den ganzen Lauf: nichts zu zeichnen.)</translation>
    </message>
    <message>
        <source>Every run here is fully OK: shown first, the RMS error.</source>
        <translation>Jeder Lauf hier ist voll OK: zuerst gezeigt der RMS-Fehler.</translation>
    </message>
    <message>
        <source>Shown first: the RMS error (no measured check failed).</source>
        <translation>Zuerst gezeigt: der RMS-Fehler (keine gemessene Prüfung verletzt).</translation>
    </message>
    <message>
        <source> Across: %1, the varied value most closely related to it (rank correlation ρ = %L2).</source>
        <translation> Quer: %1, der variierte Wert, der am engsten damit zusammenhängt (Rangkorrelation ρ = %L2).</translation>
    </message>
    <message>
        <source>% of nominal</source>
        <translation>% vom Nennwert</translation>
    </message>
    <message>
        <source>limit %L1%2</source>
        <translation>Grenze %L1%2</translation>
    </message>
</context>
<context>
    <name>StudySectionPainter</name>
    <message>
        <source> %1 to %2%3</source>
        <translation> %1 bis %2%3</translation>
    </message>
    <message>
        <source> (uniform)</source>
        <translation> (gleichverteilt)</translation>
    </message>
    <message>
        <source> (normal, range = ±%1σ)</source>
        <translation> (normalverteilt, Bereich = ±%1σ)</translation>
    </message>
    <message>
        <source>Note: this rehearsal was made on another setup than the run of this report (it differs in: %1). Its figures are of the study&apos;s own setup.</source>
        <translation>Hinweis: dieser Probelauf wurde mit anderen Einstellungen gemacht als der Lauf dieses Berichts (er unterscheidet sich in: %1). Seine Zahlen gelten für die eigenen Einstellungen der Studie.</translation>
    </message>
    <message>
        <source>Pass rate %1</source>
        <translation>Bestehensquote %1</translation>
    </message>
    <message>
        <source>Study</source>
        <translation>Studie</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Ab</translation>
    </message>
    <message>
        <source>Variations of the patient</source>
        <translation>Varianten des Patienten</translation>
    </message>
    <message>
        <source>the spasm onsets (random onsets per variation)</source>
        <translation>die Spasmus-Einsätze (zufällige Einsätze je Variante)</translation>
    </message>
    <message>
        <source>Varied</source>
        <translation>Variiert</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>Controller grid</source>
        <translation>Reglergitter</translation>
    </message>
    <message numerus="yes">
        <source>%n point(s): %1</source>
        <translation>
            <numerusform>%n Punkt: %1</numerusform>
            <numerusform>%n Punkte: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Läufe</translation>
    </message>
    <message>
        <source>%1, each %2 s at a control period of %3 ms</source>
        <translation>%1, je %2 s bei einer Regelperiode von %3 ms</translation>
    </message>
    <message>
        <source>Judged</source>
        <translation>Bewertet</translation>
    </message>
    <message>
        <source>by each run&apos;s verdict against the patient&apos;s limits, after the first %1 s (start-up)</source>
        <translation>nach der Bewertung jedes Laufs an den Grenzen des Patienten, nach den ersten %1 s (Anlaufphase)</translation>
    </message>
    <message>
        <source>Worst member and why</source>
        <translation>Schlechteste Variante und warum</translation>
    </message>
    <message>
        <source>member %1 (run %2)</source>
        <translation>Variante %1 (Lauf %2)</translation>
    </message>
    <message>
        <source>, controller %1</source>
        <translation>, Regler %1</translation>
    </message>
    <message>
        <source>Worst run</source>
        <translation>Schlechtester Lauf</translation>
    </message>
    <message>
        <source>Its variation</source>
        <translation>Ihre Werte</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Warum</translation>
    </message>
    <message>
        <source>every limit held (all runs are OK)</source>
        <translation>jede Grenze gehalten (alle Läufe sind OK)</translation>
    </message>
    <message>
        <source>First at</source>
        <translation>Zuerst bei</translation>
    </message>
    <message>
        <source>To rerun it</source>
        <translation>Zum Wiederholen</translation>
    </message>
    <message>
        <source>kjosim-cli run --session worst-session.json (in the folder)</source>
        <translation>kjosim-cli run --session worst-session.json (im Ordner)</translation>
    </message>
    <message>
        <source>Open worst case in the Rehearse tab</source>
        <translation>Schlechtesten Fall im Reiter Probelauf öffnen</translation>
    </message>
    <message>
        <source>Fan charts</source>
        <translation>Fächerdiagramme</translation>
    </message>
    <message>
        <source> at the worst run&apos;s grid point (%1)</source>
        <translation> am Gitterpunkt des schlechtesten Laufs (%1)</translation>
    </message>
    <message>
        <source>Band: the middle 90 % (5–95 %) of the %1 runs%2, line: their median; dashed: the nominal run (member 0). Per %3 s bin each run contributes its peak in the bin, so a short spike is not averaged away. The error scale is fitted from %4 s on (the start-up, clipped).</source>
        <translation>Band: die mittleren 90 % (5–95 %) der %1 Läufe%2, Linie: ihr Median; gestrichelt: der Nennlauf (Variante 0). Je Intervall von %3 s trägt jeder Lauf seine Spitze im Intervall bei, so dass eine kurze Spitze nicht weggemittelt wird. Die Fehlerskala ist ab %4 s angepasst (die Anlaufphase abgeschnitten).</translation>
    </message>
    <message>
        <source>Metrics over the runs</source>
        <translation>Kennzahlen über die Läufe</translation>
    </message>
    <message>
        <source>Percentiles over every run (nearest rank), each printed as the metrics table prints a single run&apos;s value.</source>
        <translation>Perzentile über alle Läufe (nächster Rang), jedes so gedruckt, wie die Kennzahlentabelle den Wert eines einzelnen Laufs druckt.</translation>
    </message>
    <message>
        <source>Metric</source>
        <translation>Kennzahl</translation>
    </message>
    <message>
        <source>median</source>
        <translation>Median</translation>
    </message>
    <message>
        <source>max</source>
        <translation>Max.</translation>
    </message>
    <message>
        <source>Pass rate per controller setting</source>
        <translation>Bestehensquote je Reglereinstellung</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Pass rate</source>
        <translation>Bestehensquote</translation>
    </message>
    <message>
        <source>study folder %1</source>
        <translation>Studienordner %1</translation>
    </message>
    <message>
        <source>the Rehearse tab of this session</source>
        <translation>der Reiter Probelauf dieser Sitzung</translation>
    </message>
    <message>
        <source>%1 % (%2 of %3 runs OK, %4 caution, %5 not OK)</source>
        <translation>%1 % (%2 von %3 Läufen OK, %4 Vorsicht, %5 nicht OK)</translation>
    </message>
    <message>
        <source>patient</source>
        <comment>a part of the setup</comment>
        <translation>Patient</translation>
    </message>
    <message>
        <source>exercise</source>
        <comment>a part of the setup</comment>
        <translation>Übung</translation>
    </message>
    <message>
        <source>controller</source>
        <comment>a part of the setup</comment>
        <translation>Regler</translation>
    </message>
    <message>
        <source>run settings</source>
        <comment>a part of the setup</comment>
        <translation>Laufeinstellungen</translation>
    </message>
    <message>
        <source>Rehearsal over likely variations of the patient</source>
        <translation>Probelauf über wahrscheinliche Varianten des Patienten</translation>
    </message>
    <message>
        <source>Latin hypercube sampling</source>
        <translation>Latin-Hypercube-Stichprobe</translation>
    </message>
    <message>
        <source>random sampling</source>
        <translation>Zufallsstichprobe</translation>
    </message>
    <message>
        <source>%1 (member 0 is the patient as set up; %2, seed %3)</source>
        <translation>%1 (Variante 0 ist der Patient wie eingestellt; %2, Startwert %3)</translation>
    </message>
</context>
<context>
    <name>SuggestionActions</name>
    <message>
        <source>It no longer applies: %1</source>
        <translation>Er passt nicht mehr: %1</translation>
    </message>
    <message>
        <source>Nothing changed (stop the run first, or it is applied already)</source>
        <translation>Nichts geändert (zuerst den Lauf stoppen, oder er ist schon übernommen)</translation>
    </message>
    <message>
        <source>“%1” was not applied. %2</source>
        <translation>„%1“ wurde nicht übernommen. %2</translation>
    </message>
</context>
<context>
    <name>SuggestionList</name>
    <message numerus="yes">
        <source>%1 (%n reason(s))</source>
        <comment>verdict level and how many reasons</comment>
        <translation>
            <numerusform>%1 (%n Grund)</numerusform>
            <numerusform>%1 (%n Gründe)</numerusform>
        </translation>
    </message>
    <message>
        <source>Tried “%1”: %2 → %3</source>
        <translation>Ausprobiert: „%1“: %2 → %3</translation>
    </message>
    <message>
        <source>What to do next</source>
        <translation>Nächste Schritte</translation>
    </message>
    <message>
        <source>The verdict is OK: nothing to do.</source>
        <translation>Das Urteil ist OK: nichts zu tun.</translation>
    </message>
    <message>
        <source>No suggestion for this reason with this setup.</source>
        <translation>Kein Vorschlag für diesen Grund bei dieser Einstellung.</translation>
    </message>
    <message>
        <source>Open Tune</source>
        <translation>Abstimmen öffnen</translation>
    </message>
    <message>
        <source>Open the Tune page: %1</source>
        <translation>Die Abstimmungsseite öffnen: %1</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Apply: %1</source>
        <translation>Übernehmen: %1</translation>
    </message>
    <message>
        <source>Try it</source>
        <translation>Ausprobieren</translation>
    </message>
    <message>
        <source>Try it (apply and run): %1</source>
        <translation>Ausprobieren (übernehmen und starten): %1</translation>
    </message>
    <message>
        <source>Before:</source>
        <translation>Vorher:</translation>
    </message>
    <message>
        <source>After:</source>
        <translation>Nachher:</translation>
    </message>
</context>
<context>
    <name>TrajectoryPanel</name>
    <message>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>Examples</source>
        <translation>Beispiele</translation>
    </message>
    <message>
        <source>Bundled example exercises</source>
        <translation>Mitgelieferte Beispielübungen</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>%1 geladen</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Öffnen…</translation>
    </message>
    <message>
        <source>Load a trajectory JSON file, or import a CSV recording (t_s, theta_deg)</source>
        <translation>Eine Übungsdatei (JSON) laden oder eine CSV-Aufzeichnung importieren (t_s, theta_deg)</translation>
    </message>
    <message>
        <source>Import CSV…</source>
        <translation>CSV importieren…</translation>
    </message>
    <message>
        <source>Import a recorded knee angle: columns t_s and theta_deg (or theta_rad)</source>
        <translation>Einen aufgezeichneten Kniewinkel importieren: Spalten t_s und theta_deg (oder theta_rad)</translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation>Speichern unter…</translation>
    </message>
    <message>
        <source>Save this exercise as a trajectory JSON file</source>
        <translation>Diese Übung als JSON-Datei speichern</translation>
    </message>
    <message>
        <source>Waypoints: time and knee angle of each point (minimum-jerk moves, at rest at each point); the first time must be 0</source>
        <translation>Stützpunkte: Zeit und Kniewinkel jedes Punktes (ruckminimale Bewegungen, Stillstand an jedem Punkt); die erste Zeit muss 0 sein</translation>
    </message>
    <message>
        <source>Add point</source>
        <translation>Punkt hinzufügen</translation>
    </message>
    <message>
        <source>Remove point</source>
        <translation>Punkt entfernen</translation>
    </message>
    <message>
        <source>Open trajectory</source>
        <translation>Übung öffnen</translation>
    </message>
    <message>
        <source>Trajectories (*.json *.csv)</source>
        <translation>Übungen (*.json *.csv)</translation>
    </message>
    <message>
        <source>Import knee-angle CSV</source>
        <translation>Kniewinkel-CSV importieren</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Imported %1</source>
        <translation>%1 importiert</translation>
    </message>
    <message>
        <source>Save trajectory</source>
        <translation>Übung speichern</translation>
    </message>
    <message>
        <source>Trajectory JSON (*.json)</source>
        <translation>Übung als JSON (*.json)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>No recording loaded: use Import CSV.</source>
        <translation>Keine Aufzeichnung geladen: CSV importieren verwenden.</translation>
    </message>
    <message>
        <source>Recording: %1 samples over %L2 s%3, interpolated by a clamped cubic spline.</source>
        <translation>Aufzeichnung: %1 Werte über %L2 s%3, interpoliert mit einem eingespannten kubischen Spline.</translation>
    </message>
    <message>
        <source> from %1</source>
        <translation> aus %1</translation>
    </message>
    <message>
        <source>✓ Inside 0–120° and the patient&apos;s limits (%L1 °/s, %L2 °/s²).</source>
        <translation>✓ Innerhalb 0–120° und der Grenzen des Patienten (%L1 °/s, %L2 °/s²).</translation>
    </message>
    <message>
        <source>&lt;b&gt;This exercise cannot be run:&lt;/b&gt;</source>
        <translation>&lt;b&gt;Diese Übung kann nicht ausgeführt werden:&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
</context>
<context>
    <name>TrajectoryPreview</name>
    <message>
        <source>Preview of θd over the run</source>
        <translation>Vorschau von θd über den Lauf</translation>
    </message>
    <message>
        <source>allowed 0–120°</source>
        <translation>erlaubt 0–120°</translation>
    </message>
    <message>
        <source>approach (start-up, not the exercise)</source>
        <translation>Anfahrt (Anlauf, nicht die Übung)</translation>
    </message>
    <message>
        <source>limit broken</source>
        <translation>Grenze überschritten</translation>
    </message>
    <message>
        <source>waypoint (drag)</source>
        <translation>Stützpunkt (ziehen)</translation>
    </message>
    <message>
        <source>Preview of θd over the run (start-up approach shaded)</source>
        <translation>Vorschau von θd über den Lauf (Anfahrt schattiert)</translation>
    </message>
</context>
<context>
    <name>TuneBoxEditor</name>
    <message>
        <source>Tuned</source>
        <translation>Abgestimmt</translation>
    </message>
    <message>
        <source>now</source>
        <translation>jetzt</translation>
    </message>
    <message>
        <source>low</source>
        <translation>unten</translation>
    </message>
    <message>
        <source>high</source>
        <translation>oben</translation>
    </message>
    <message>
        <source>scale</source>
        <translation>Skala</translation>
    </message>
    <message>
        <source>Ticked: the tuner searches %1 between low and high. Unticked: it keeps the value the Controller tab has now.</source>
        <translation>Angekreuzt: die Abstimmung sucht %1 zwischen unten und oben. Nicht angekreuzt: sie behält den Wert, den der Reiter Regler jetzt hat.</translation>
    </message>
    <message>
        <source>Lowest value searched</source>
        <translation>Kleinster gesuchter Wert</translation>
    </message>
    <message>
        <source>Highest value searched</source>
        <translation>Größter gesuchter Wert</translation>
    </message>
    <message>
        <source>log</source>
        <translation>log</translation>
    </message>
    <message>
        <source>linear</source>
        <translation>linear</translation>
    </message>
    <message>
        <source>Searched in log(value): a factor of 10 is the same step anywhere in the range (both bounds above 0).</source>
        <translation>Gesucht in log(Wert): ein Faktor 10 ist überall im Bereich derselbe Schritt (beide Grenzen über 0).</translation>
    </message>
    <message>
        <source>Searched in equal steps of the value.</source>
        <translation>Gesucht in gleichen Schritten des Wertes.</translation>
    </message>
    <message>
        <source>%1: the low bound must be a number (got &quot;%2&quot;)</source>
        <translation>%1: Die untere Grenze muss eine Zahl sein (erhalten: „%2“)</translation>
    </message>
    <message>
        <source>%1: the high bound must be a number (got &quot;%2&quot;)</source>
        <translation>%1: Die obere Grenze muss eine Zahl sein (erhalten: „%2“)</translation>
    </message>
    <message>
        <source>%1: the low bound (%2) must be below the high bound (%3)</source>
        <translation>%1: Die untere Grenze (%2) muss unter der oberen Grenze (%3) liegen</translation>
    </message>
    <message>
        <source>%1 is searched on a log scale: its low bound must be above 0 (got %2)</source>
        <translation>%1 wird auf logarithmischer Skala gesucht: Die untere Grenze muss über 0 liegen (erhalten: %2)</translation>
    </message>
</context>
<context>
    <name>TunePanel</name>
    <message>
        <source>checking the gains as they are</source>
        <translation>die Verstärkungen so, wie sie sind, werden geprüft</translation>
    </message>
    <message>
        <source>global search</source>
        <translation>globale Suche</translation>
    </message>
    <message>
        <source>local refinement</source>
        <translation>lokale Verfeinerung</translation>
    </message>
    <message>
        <source>checking a long session</source>
        <translation>eine lange Sitzung wird geprüft</translation>
    </message>
    <message>
        <source>choosing a switching function that holds</source>
        <translation>eine Schaltfunktion, die hält, wird gewählt</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>‹ Gains</source>
        <translation>‹ Verstärkungen</translation>
    </message>
    <message>
        <source>Back to the controller&apos;s gains (the tuning goes on meanwhile)</source>
        <translation>Zurück zu den Verstärkungen des Reglers (die Abstimmung läuft weiter)</translation>
    </message>
    <message>
        <source>Tune for this patient</source>
        <translation>Für diesen Patienten abstimmen</translation>
    </message>
    <message>
        <source>&lt;b&gt;What is tuned&lt;/b&gt;</source>
        <translation>&lt;b&gt;Was abgestimmt wird&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Default box</source>
        <translation>Vorgabebereich</translation>
    </message>
    <message>
        <source>Every parameter ticked, with the tuner&apos;s default bounds for this law</source>
        <translation>Jeder Parameter angekreuzt, mit den Vorgabegrenzen der Abstimmung für dieses Regelgesetz</translation>
    </message>
    <message>
        <source>The search stops once a set tracks with this RMS error after start-up and keeps every limit with margin: a smaller error is more than the device&apos;s sensors can tell.</source>
        <translation>Die Suche endet, sobald ein Satz Verstärkungen mit diesem RMS-Fehler nach der Anlaufphase folgt und jede Grenze mit Reserve einhält: ein kleinerer Fehler ist mehr, als die Sensoren der Orthese unterscheiden können.</translation>
    </message>
    <message>
        <source>° RMS after start-up</source>
        <translation>° RMS nach der Anlaufphase</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source> candidates</source>
        <translation> Kandidaten</translation>
    </message>
    <message>
        <source>At most this many gain sets are tried (each a few runs)</source>
        <translation>Höchstens so viele Sätze Verstärkungen werden versucht (je einige Läufe)</translation>
    </message>
    <message>
        <source>Budget</source>
        <translation>Budget</translation>
    </message>
    <message>
        <source>Besides the nominal patient, every candidate must pass at twice the control period, at ±20 % mass and friction, and on members of this variation set</source>
        <translation>Außer beim Nennpatienten muss jeder Kandidat bei doppelter Regelperiode, bei ±20 % Masse und Reibung und bei den Mitgliedern dieser Variation bestehen</translation>
    </message>
    <message>
        <source>Also pass on</source>
        <translation>Auch bestehen bei</translation>
    </message>
    <message>
        <source>The same setup, box and seed give the same tuned gains (also in kjosim-cli tune)</source>
        <translation>Gleiche Einstellungen, gleicher Bereich und gleicher Startwert ergeben dieselben Verstärkungen (auch in kjosim-cli tune)</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Start tuning</source>
        <translation>Abstimmung starten</translation>
    </message>
    <message>
        <source>%v of %m candidates</source>
        <translation>%v von %m Kandidaten</translation>
    </message>
    <message>
        <source>Apply the tuned gains</source>
        <translation>Die abgestimmten Verstärkungen übernehmen</translation>
    </message>
    <message>
        <source>Puts the tuned gains into the Controller tab as one edit: Edit &gt; Undo returns to the gains before</source>
        <translation>Übernimmt die abgestimmten Verstärkungen als eine Änderung in den Reiter Regler: Bearbeiten &gt; Rückgängig stellt die vorigen wieder her</translation>
    </message>
    <message>
        <source>&lt;b&gt;Gains&lt;/b&gt;</source>
        <translation>&lt;b&gt;Verstärkungen&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Nominal run, before and after&lt;/b&gt;</source>
        <translation>&lt;b&gt;Nennlauf, vorher und nachher&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Every check of the tuned set&lt;/b&gt;</source>
        <translation>&lt;b&gt;Jede Prüfung des abgestimmten Satzes&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Nothing is ticked: tick at least one parameter to tune.</source>
        <translation>Nichts ist angekreuzt: mindestens einen Parameter zum Abstimmen ankreuzen.</translation>
    </message>
    <message>
        <source>The target must be an RMS error above 0° (got &quot;%1&quot;)</source>
        <translation>Das Ziel muss ein RMS-Fehler über 0° sein (erhalten „%1“)</translation>
    </message>
    <message>
        <source>None (nominal, 2 × control period, ±20 % mass and friction)</source>
        <translation>Keine (Nennwerte, 2 × Regelperiode, ±20 % Masse und Reibung)</translation>
    </message>
    <message>
        <source>Searches the gains of %1 for this patient and exercise. Every candidate must also pass at twice the control period, at ±20 % mass and friction and on the variation set below. The charts then show the nominal run before and after. Nothing changes until you click Apply.</source>
        <translation>Sucht die Verstärkungen von %1 für diesen Patienten und diese Übung. Jeder Kandidat muss auch bei doppelter Regelperiode, bei ±20 % Masse und Reibung und bei der Variation unten bestehen. Die Diagramme zeigen dann den Nennlauf vorher und nachher. Nichts ändert sich, bevor Sie auf Übernehmen klicken.</translation>
    </message>
    <message>
        <source>Starting: the nominal run of the gains as they are.</source>
        <translation>Start: der Nennlauf mit den Verstärkungen, wie sie sind.</translation>
    </message>
    <message>
        <source>best so far %1 RMS, passes every check (cost %L2)</source>
        <translation>bisher bester %1 RMS, besteht jede Prüfung (Kosten %L2)</translation>
    </message>
    <message>
        <source>best so far %1 RMS, still breaks a limit (cost %L2)</source>
        <translation>bisher bester %1 RMS, verletzt noch eine Grenze (Kosten %L2)</translation>
    </message>
    <message>
        <source>%1 · candidate %2 of %3 · %4 runs · %5%6</source>
        <translation>%1 · Kandidat %2 von %3 · %4 Läufe · %5%6</translation>
    </message>
    <message numerus="yes">
        <source>Cancelled after %n candidate(s) · %1 runs · %2</source>
        <translation>
            <numerusform>Abgebrochen nach %n Kandidat · %1 Läufe · %2</numerusform>
            <numerusform>Abgebrochen nach %n Kandidaten · %1 Läufe · %2</numerusform>
        </translation>
    </message>
    <message>
        <source>the target error was reached</source>
        <translation>der Zielfehler wurde erreicht</translation>
    </message>
    <message>
        <source>the search converged</source>
        <translation>die Suche ist konvergiert</translation>
    </message>
    <message numerus="yes">
        <source>Stopped early (%1) after %n candidate(s) · %2 runs · %3</source>
        <translation>
            <numerusform>Früh beendet (%1) nach %n Kandidat · %2 Läufe · %3</numerusform>
            <numerusform>Früh beendet (%1) nach %n Kandidaten · %2 Läufe · %3</numerusform>
        </translation>
    </message>
    <message>
        <source>stopped early: %1 of %2 candidates</source>
        <translation>früh beendet: %1 von %2 Kandidaten</translation>
    </message>
    <message numerus="yes">
        <source>%n candidate(s) · %1 runs · %2</source>
        <translation>
            <numerusform>%n Kandidat · %1 Läufe · %2</numerusform>
            <numerusform>%n Kandidaten · %1 Läufe · %2</numerusform>
        </translation>
    </message>
    <message>
        <source>No tuning yet</source>
        <translation>Noch keine Abstimmung</translation>
    </message>
    <message>
        <source>Check the box and the target, then press Start tuning. The tuned gains, their checks and Apply appear here; the charts show the nominal run before and after.</source>
        <translation>Bereich und Ziel prüfen, dann Abstimmung starten drücken. Die abgestimmten Verstärkungen, ihre Prüfungen und Übernehmen erscheinen hier; die Diagramme zeigen den Nennlauf vorher und nachher.</translation>
    </message>
    <message>
        <source>Not tuned</source>
        <translation>Nicht abgestimmt</translation>
    </message>
    <message>
        <source>Cancelled: the best set so far passes every check</source>
        <translation>Abgebrochen: der bisher beste Satz besteht jede Prüfung</translation>
    </message>
    <message>
        <source>Cancelled: the best set so far breaks a limit</source>
        <translation>Abgebrochen: der bisher beste Satz verletzt eine Grenze</translation>
    </message>
    <message>
        <source>Tuned: the target is met and every check passes</source>
        <translation>Abgestimmt: das Ziel ist erreicht und jede Prüfung bestanden</translation>
    </message>
    <message>
        <source>Every check passes, the target is not met</source>
        <translation>Jede Prüfung bestanden, das Ziel ist nicht erreicht</translation>
    </message>
    <message>
        <source>No set found that passes every check</source>
        <translation>Kein Satz gefunden, der jede Prüfung besteht</translation>
    </message>
    <message>
        <source>Long session: %1</source>
        <translation>Lange Sitzung: %1</translation>
    </message>
    <message>
        <source>Stale: the device changed after this tuning (tuned with %1, the setup now has %2). These gains were not checked with it: Start tuning again to tune with this device.</source>
        <translation>Veraltet: die Orthese hat sich nach dieser Abstimmung geändert (abgestimmt mit %1, die Einstellungen haben jetzt %2). Diese Verstärkungen wurden damit nicht geprüft: Abstimmung erneut starten, um mit dieser Orthese abzustimmen.</translation>
    </message>
    <message>
        <source>Stale: the patient, exercise or controller changed after this tuning started. Start it again to tune the setup as it is now (Edit &gt; Undo may also return to it).</source>
        <translation>Veraltet: Patient, Übung oder Regler haben sich nach dem Start dieser Abstimmung geändert. Erneut starten, um die jetzigen Einstellungen abzustimmen (Bearbeiten &gt; Rückgängig kann auch dorthin zurückführen).</translation>
    </message>
    <message>
        <source>Nothing to apply yet.</source>
        <translation>Noch nichts zu übernehmen.</translation>
    </message>
    <message>
        <source>Nothing to apply: the tuning could not run.</source>
        <translation>Nichts zu übernehmen: die Abstimmung konnte nicht laufen.</translation>
    </message>
    <message>
        <source>Applied: the Controller tab has the tuned gains. Edit &gt; Undo returns to the gains before.</source>
        <translation>Übernommen: der Reiter Regler hat die abgestimmten Verstärkungen. Bearbeiten &gt; Rückgängig stellt die vorigen wieder her.</translation>
    </message>
    <message>
        <source>Not offered: the result is for the setup as it was when the tuning started.</source>
        <translation>Nicht angeboten: das Ergebnis gilt für die Einstellungen beim Start der Abstimmung.</translation>
    </message>
    <message>
        <source>Not offered: this set breaks a limit (see the checks below).</source>
        <translation>Nicht angeboten: dieser Satz verletzt eine Grenze (siehe die Prüfungen unten).</translation>
    </message>
    <message>
        <source>The gains as they are were the best found: nothing to apply.</source>
        <translation>Die Verstärkungen, wie sie sind, waren die besten gefundenen: nichts zu übernehmen.</translation>
    </message>
    <message>
        <source>Stop the run first: the setup does not change during a run.</source>
        <translation>Zuerst den Lauf stoppen: die Einstellungen ändern sich nicht während eines Laufs.</translation>
    </message>
    <message>
        <source>A new tuning is running.</source>
        <translation>Eine neue Abstimmung läuft.</translation>
    </message>
    <message>
        <source>One edit of the Controller tab: Edit &gt; Undo returns to the gains before.</source>
        <translation>Eine Änderung des Reiters Regler: Bearbeiten &gt; Rückgängig stellt die vorigen Verstärkungen wieder her.</translation>
    </message>
    <message>
        <source>Cannot tune: %1</source>
        <translation>Abstimmung nicht möglich: %1</translation>
    </message>
    <message>
        <source>Cannot tune a continuous run: set a duration in the tool bar (the error is judged over the run).</source>
        <translation>Ein Dauerlauf kann nicht abgestimmt werden: in der Werkzeugleiste eine Dauer setzen (der Fehler wird über den Lauf bewertet).</translation>
    </message>
    <message>
        <source>A run is active: the tuning waits for it to end (it takes every core).</source>
        <translation>Ein Lauf ist aktiv: die Abstimmung wartet auf sein Ende (sie belegt jeden Prozessorkern).</translation>
    </message>
    <message>
        <source>Check a %L1 s session too</source>
        <translation>Auch eine Sitzung von %L1 s prüfen</translation>
    </message>
    <message>
        <source>The kept set is also run for a whole long session. The paper&apos;s pseudo-sign can decay into chattering in long sessions; if it does, the tuner picks a switching function that holds and says so</source>
        <translation>Der behaltene Satz läuft auch eine ganze lange Sitzung. Das Pseudo-Signum der Veröffentlichung kann in langen Sitzungen ins Rattern übergehen; tut es das, wählt die Abstimmung eine Schaltfunktion, die hält, und sagt es</translation>
    </message>
</context>
<context>
    <name>TuneTables</name>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>caution</source>
        <translation>Vorsicht</translation>
    </message>
    <message>
        <source>not OK</source>
        <translation>nicht OK</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>before</source>
        <translation>vorher</translation>
    </message>
    <message>
        <source>tuned</source>
        <translation>abgestimmt</translation>
    </message>
    <message>
        <source>Switching function</source>
        <translation>Schaltfunktion</translation>
    </message>
    <message>
        <source>Nominal run</source>
        <translation>Nennlauf</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>RMS error after %1 s</source>
        <translation>RMS-Fehler nach %1 s</translation>
    </message>
    <message>
        <source>Max error after %1 s</source>
        <translation>Max. Fehler nach %1 s</translation>
    </message>
    <message>
        <source>Peak current after %1 s</source>
        <translation>Spitzenstrom nach %1 s</translation>
    </message>
    <message>
        <source>Chattering (change of current)</source>
        <translation>Rattern (Stromänderung)</translation>
    </message>
    <message>
        <source>Run verdict</source>
        <translation>Bewertung des Laufs</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <source>value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>limit</source>
        <translation>Grenze</translation>
    </message>
    <message>
        <source>margin</source>
        <translation>Reserve</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <source>Headroom: (limit − value) / limit, as a share of the limit; negative when broken</source>
        <translation>Reserve: (Grenze − Wert) / Grenze, als Anteil der Grenze; negativ, wenn verletzt</translation>
    </message>
    <message>
        <source>holds</source>
        <translation>hält</translation>
    </message>
    <message>
        <source>broken</source>
        <translation>verletzt</translation>
    </message>
    <message>
        <source>%1 runs</source>
        <translation>%1 Läufe</translation>
    </message>
</context>
<context>
    <name>TuningDeviceNotice</name>
    <message>
        <source>a custom device</source>
        <translation>eine eigene Orthese</translation>
    </message>
    <message>
        <source>Tune again with this device</source>
        <translation>Mit dieser Orthese neu abstimmen</translation>
    </message>
    <message>
        <source>Opens the Tune page (Controller tab) and starts a tuning of the setup as it is now, with this device; Apply puts the new gains in as one undoable edit</source>
        <translation>Öffnet die Seite Abstimmen (Reiter Regler) und startet eine Abstimmung der jetzigen Einstellungen mit dieser Orthese; Übernehmen setzt die neuen Verstärkungen als eine rückgängig machbare Änderung ein</translation>
    </message>
    <message>
        <source>&lt;b&gt;The tuning no longer applies:&lt;/b&gt; these gains were tuned with %1; the setup now has %2, which they were not checked with.</source>
        <translation>&lt;b&gt;Die Abstimmung gilt nicht mehr:&lt;/b&gt; diese Verstärkungen wurden mit %1 abgestimmt; die Einstellungen haben jetzt %2, womit sie nicht geprüft wurden.</translation>
    </message>
</context>
<context>
    <name>TuningSectionPainter</name>
    <message>
        <source>the best set so far (the tuning was cancelled)</source>
        <translation>den bisher besten Satz (die Abstimmung wurde abgebrochen)</translation>
    </message>
    <message>
        <source>the tuned set</source>
        <translation>den abgestimmten Satz</translation>
    </message>
    <message>
        <source>the best set found (the tuning failed)</source>
        <translation>den besten gefundenen Satz (die Abstimmung ist gescheitert)</translation>
    </message>
    <message>
        <source>at the target: a set met it in the short checks (the long session is checked after them)</source>
        <translation>am Ziel: ein Satz erreichte es in den kurzen Prüfungen (die lange Sitzung wird danach geprüft)</translation>
    </message>
    <message>
        <source>the budget of candidates was used up</source>
        <translation>das Budget an Kandidaten war aufgebraucht</translation>
    </message>
    <message>
        <source>the search converged (no better set nearby)</source>
        <translation>die Suche ist konvergiert (kein besserer Satz in der Nähe)</translation>
    </message>
    <message>
        <source>cancelled by the user (the best set so far)</source>
        <translation>vom Benutzer abgebrochen (der bisher beste Satz)</translation>
    </message>
    <message>
        <source>not run</source>
        <translation>nicht gelaufen</translation>
    </message>
    <message>
        <source>%1 (aborted)</source>
        <translation>%1 (abgebrochen)</translation>
    </message>
    <message>
        <source>After</source>
        <translation>Nachher</translation>
    </message>
    <message>
        <source>Best set found</source>
        <translation>Bester gefundener Satz</translation>
    </message>
    <message>
        <source>Note: the run of this report does not use %1 below (its controller differs from the “%2” column); the figures are the tuner&apos;s own.</source>
        <translation>Hinweis: der Lauf dieses Berichts verwendet nicht %1 unten (sein Regler weicht von der Spalte „%2“ ab); die Zahlen sind die der Abstimmung.</translation>
    </message>
    <message>
        <source>The tuning failed: no set passes every check. </source>
        <translation>Die Abstimmung ist gescheitert: kein Satz besteht jede Prüfung. </translation>
    </message>
    <message>
        <source>From</source>
        <translation>Ab</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>Tuned session</source>
        <translation>Abgestimmte Sitzung</translation>
    </message>
    <message>
        <source>Every constraint holds</source>
        <translation>Jede Bedingung gilt</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no: see the constraints below</source>
        <translation>nein: siehe die Bedingungen unten</translation>
    </message>
    <message>
        <source>Long session</source>
        <translation>Lange Sitzung</translation>
    </message>
    <message>
        <source>%1 (kept)</source>
        <translation>%1 (beibehalten)</translation>
    </message>
    <message>
        <source>Switching function</source>
        <translation>Schaltfunktion</translation>
    </message>
    <message>
        <source>Gains before and after</source>
        <translation>Verstärkungen vorher und nachher</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>Before</source>
        <translation>Vorher</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>RMS error after start-up</source>
        <translation>RMS-Fehler nach der Anlaufphase</translation>
    </message>
    <message>
        <source>Max error after start-up</source>
        <translation>Max. Fehler nach der Anlaufphase</translation>
    </message>
    <message>
        <source>Peak current</source>
        <translation>Spitzenstrom</translation>
    </message>
    <message>
        <source>Chattering</source>
        <translation>Rattern</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>The nominal run before and after</source>
        <translation>Der Nennlauf vorher und nachher</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Verdict of %1: %2</source>
        <translation>Bewertung für %1: %2</translation>
    </message>
    <message>
        <source>✔ holds</source>
        <translation>✔ gilt</translation>
    </message>
    <message>
        <source>✖ broken</source>
        <translation>✖ verletzt</translation>
    </message>
    <message>
        <source>Constraints of %1</source>
        <translation>Bedingungen für %1</translation>
    </message>
    <message>
        <source>Each limit checked on %1, stage by stage (nominal; robust: twice the control period, moving mass and friction changed; the variation set; the long session). Margin: the headroom as a share of the limit.</source>
        <translation>Jede Grenze geprüft für %1, Stufe für Stufe (Nennwerte; robust: doppelte Regelperiode, bewegte Masse und Reibung verändert; der Variantensatz; die lange Sitzung). Spielraum: der Abstand als Anteil der Grenze.</translation>
    </message>
    <message>
        <source>Constraint</source>
        <translation>Bedingung</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>Grenze</translation>
    </message>
    <message>
        <source>Margin</source>
        <translation>Spielraum</translation>
    </message>
    <message>
        <source>%1 %2 to %3%4</source>
        <translation>%1 %2 bis %3%4</translation>
    </message>
    <message>
        <source> (log)</source>
        <translation> (log.)</translation>
    </message>
    <message>
        <source>Searched</source>
        <translation>Durchsucht</translation>
    </message>
    <message>
        <source>Variation set</source>
        <translation>Variantensatz</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>Runs used</source>
        <translation>Verwendete Läufe</translation>
    </message>
    <message>
        <source>%1 simulation runs for %2 candidate gain sets (budget %3)</source>
        <translation>%1 Simulationsläufe für %2 Kandidaten-Verstärkungssätze (Budget %3)</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>RMS error %1 ° (met)</source>
        <translation>RMS-Fehler %1 ° (erreicht)</translation>
    </message>
    <message>
        <source>RMS error %1 ° (not met)</source>
        <translation>RMS-Fehler %1 ° (nicht erreicht)</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Beendet</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Wall time</source>
        <translation>Rechenzeit</translation>
    </message>
    <message>
        <source>What the search used</source>
        <translation>Was die Suche verwendet hat</translation>
    </message>
    <message>
        <source>tuning report %1</source>
        <translation>Abstimmungsbericht %1</translation>
    </message>
    <message>
        <source>Tuning of the controller: before and after</source>
        <translation>Abstimmung des Reglers: vorher und nachher</translation>
    </message>
</context>
<context>
    <name>VerdictBanner</name>
    <message>
        <source>What to do &amp;next…</source>
        <translation>&amp;Nächste Schritte…</translation>
    </message>
    <message>
        <source>Suggestions for each reason of the verdict (Alt+N)</source>
        <translation>Vorschläge zu jedem Grund des Urteils (Alt+N)</translation>
    </message>
    <message>
        <source>What to do next</source>
        <translation>Nächste Schritte</translation>
    </message>
    <message>
        <source>Suggestions for each reason of the verdict: apply one, or try it at once</source>
        <translation>Vorschläge zu jedem Grund des Urteils: einen übernehmen oder gleich ausprobieren</translation>
    </message>
    <message>
        <source>%1 → %2 · tried “%3”</source>
        <translation>%1 → %2 · ausprobiert: „%3“</translation>
    </message>
    <message>
        <source>within every limit</source>
        <translation>innerhalb aller Grenzen</translation>
    </message>
    <message>
        <source>nothing judged yet</source>
        <translation>noch nichts bewertet</translation>
    </message>
    <message numerus="yes">
        <source>%n reason(s)</source>
        <comment>the verdict&apos;s</comment>
        <translation>
            <numerusform>%n Grund</numerusform>
            <numerusform>%n Gründe</numerusform>
        </translation>
    </message>
    <message>
        <source>(%1 not OK, %2 caution)</source>
        <translation>(%1 nicht OK, %2 Vorsicht)</translation>
    </message>
    <message>
        <source>Run verdict: %1 — %2</source>
        <translation>Bewertung des Laufs: %1 — %2</translation>
    </message>
    <message>
        <source>Verdict so far (running): %1 — %2</source>
        <translation>Bewertung bisher (läuft): %1 — %2</translation>
    </message>
    <message>
        <source>Details…</source>
        <translation>Details…</translation>
    </message>
    <message>
        <source>Every reason of the verdict in full</source>
        <translation>Jeder Grund der Bewertung vollständig</translation>
    </message>
    <message>
        <source>Run verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>Running: the verdict so far appears here within a moment.</source>
        <translation>Lauf gestartet: die bisherige Bewertung erscheint hier in einem Augenblick.</translation>
    </message>
    <message>
        <source>No run yet: the verdict (OK / caution / not OK against the patient&apos;s limits) appears here as soon as a run starts.</source>
        <translation>Noch kein Lauf: die Bewertung (OK / Vorsicht / nicht OK gegenüber den Grenzen des Patienten) erscheint hier, sobald ein Lauf beginnt.</translation>
    </message>
    <message>
        <source>From the previous setup — press Start</source>
        <translation>Aus den vorigen Einstellungen — Start drücken</translation>
    </message>
    <message>
        <source>(+%1 more)</source>
        <translation>(+%1 weitere)</translation>
    </message>
</context>
<context>
    <name>ViewModeSwitch</name>
    <message>
        <source>&amp;Clinical view</source>
        <translation>&amp;Klinische Ansicht</translation>
    </message>
    <message>
        <source>The patient&apos;s view: knee angle, error in degrees and the motor&apos;s effort in % of its
limit, with the metrics in plain words</source>
        <translation>Die Sicht des Patienten: Kniewinkel, Abweichung in Grad und die Motorauslastung in % der
Grenze, die Kennzahle in einfachen Worten</translation>
    </message>
    <message>
        <source>&amp;Engineering view</source>
        <translation>&amp;Technische Ansicht</translation>
    </message>
    <message>
        <source>Every control-engineering chart and field: the sliding surface s, the estimates ψ̂,
the torques, the Ts bound, the derived plant and the Compare tab</source>
        <translation>Alle regelungstechnischen Diagramme und Felder: die Gleitfläche s, die Schätzwerte ψ̂,
die Drehmomente, die Ts-Schranke, die abgeleitete Strecke und der Reiter Vergleich</translation>
    </message>
    <message>
        <source>Engineering view</source>
        <translation>Technische Ansicht</translation>
    </message>
    <message>
        <source>Clinical view</source>
        <translation>Klinische Ansicht</translation>
    </message>
</context>
<context>
    <name>kjosim::AccessibleNames</name>
    <message>
        <source>Push torque</source>
        <translation>Stoßmoment</translation>
    </message>
    <message>
        <source>The torque of Patient resists and Patient helps, in newton metres</source>
        <translation>Das Moment von Patient widersteht und Patient hilft, in Newtonmetern</translation>
    </message>
    <message>
        <source>Run to replay</source>
        <translation>Wiederzugebender Lauf</translation>
    </message>
    <message>
        <source>This run, a comparison or an opened recording, shown in the leg view</source>
        <translation>Dieser Lauf, ein Vergleich oder eine geöffnete Aufzeichnung, gezeigt in der Beinansicht</translation>
    </message>
    <message>
        <source>Replay time</source>
        <translation>Wiedergabezeit</translation>
    </message>
    <message>
        <source>The time of the run the leg view and the charts&apos; cursor show; arrow keys step, Page Up and Page Down jump</source>
        <translation>Die Zeit des Laufs, die die Beinansicht und der Cursor der Diagramme zeigen; Pfeiltasten gehen einen Schritt, Bild auf und Bild ab springen</translation>
    </message>
    <message>
        <source>Number of patients</source>
        <translation>Anzahl der Patienten</translation>
    </message>
    <message>
        <source>How many likely patients the rehearsal runs, the profile itself included</source>
        <translation>Wie viele wahrscheinliche Patienten der Probelauf rechnet, das Profil selbst eingeschlossen</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>The same seed gives the same patients, here and on the command line</source>
        <translation>Der gleiche Startwert ergibt dieselben Patienten, hier und auf der Kommandozeile</translation>
    </message>
    <message>
        <source>Protocol name</source>
        <translation>Name des Protokolls</translation>
    </message>
    <message>
        <source>The protocol&apos;s name in its file, the report and the results</source>
        <translation>Der Name des Protokolls in seiner Datei, im Bericht und in den Ergebnissen</translation>
    </message>
    <message>
        <source>Blocks</source>
        <translation>Blöcke</translation>
    </message>
    <message>
        <source>The protocol&apos;s blocks in the order they run; the fields below edit the one selected</source>
        <translation>Die Blöcke des Protokolls in der Reihenfolge ihres Ablaufs; die Felder unten bearbeiten den gewählten</translation>
    </message>
    <message>
        <source>Runs compared</source>
        <translation>Verglichene Läufe</translation>
    </message>
    <message>
        <source>The verdict and metrics of this run and each comparison, one column each</source>
        <translation>Bewertung und Kennzahlen dieses Laufs und jedes Vergleichs, je eine Spalte</translation>
    </message>
    <message>
        <source>Spasm kind</source>
        <translation>Art des Spasmus</translation>
    </message>
    <message>
        <source>Flexor: the spasm bends the knee; extensor: it straightens it</source>
        <translation>Beuger: der Spasmus beugt das Knie; Strecker: er streckt es</translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation>Wiedergabegeschwindigkeit</translation>
    </message>
    <message>
        <source>Simulated seconds per second of the replay</source>
        <translation>Simulierte Sekunden je Sekunde der Wiedergabe</translation>
    </message>
    <message>
        <source>Controller to compare</source>
        <translation>Regler für den Vergleich</translation>
    </message>
    <message>
        <source>The control law of the comparison run, on the same patient and exercise</source>
        <translation>Das Regelgesetz des Vergleichslaufs, mit demselben Patienten und derselben Übung</translation>
    </message>
    <message>
        <source>Switching function to compare</source>
        <translation>Schaltfunktion für den Vergleich</translation>
    </message>
    <message>
        <source>The switching function of the comparison run (for the laws that have one)</source>
        <translation>Die Schaltfunktion des Vergleichslaufs (für die Regelgesetze, die eine haben)</translation>
    </message>
</context>
<context>
    <name>kjosim::field</name>
    <message>
        <source>Adaptation gain, Gamma = gamma I: how fast the estimates move</source>
        <translation>Adaptionsverstärkung, Gamma = gamma I: wie schnell sich die Schätzwerte ändern</translation>
    </message>
    <message>
        <source>Bandwidth of the current loop, a first-order lag before the +-i_max clamp; 0 = ideal (the command appears at once)</source>
        <translation>Bandbreite des Stromregelkreises, eine Verzögerung erster Ordnung vor der Begrenzung auf ±i_max; 0 = ideal (der Sollwert wirkt sofort)</translation>
    </message>
    <message>
        <source>Body mass</source>
        <translation>Körpermasse</translation>
    </message>
    <message>
        <source>Boundary layer width of sat and tanh</source>
        <translation>Breite der Grenzschicht von sat und tanh</translation>
    </message>
    <message>
        <source>Centre of mass from the knee as a fraction of l3, k2</source>
        <translation>Schwerpunkt ab dem Knie als Anteil von l3, k2</translation>
    </message>
    <message>
        <source>Centre of mass from the knee as a fraction of the length (default 0.606)</source>
        <translation>Schwerpunkt ab dem Knie als Anteil der Länge (Vorgabe 0,606)</translation>
    </message>
    <message>
        <source>Computation delay: 1 = the command computed at t_n acts from t_(n+1) for one period; 0 = at once</source>
        <translation>Rechenverzögerung: 1 = der bei t_n berechnete Sollwert wirkt ab t_(n+1) eine Periode lang; 0 = sofort</translation>
    </message>
    <message>
        <source>Control period h (zero-order hold)</source>
        <translation>Regelperiode h (Halteglied nullter Ordnung)</translation>
    </message>
    <message>
        <source>Current limit of the drive</source>
        <translation>Stromgrenze des Antriebs</translation>
    </message>
    <message>
        <source>Cutoff of the first-order low-pass on the encoder&apos;s backward difference that estimates the velocity; 0 = the exact velocity</source>
        <translation>Grenzfrequenz des Tiefpasses erster Ordnung auf der Rückwärtsdifferenz des Drehgebers, die die Geschwindigkeit schätzt; 0 = die exakte Geschwindigkeit</translation>
    </message>
    <message>
        <source>Damping of the mechanical stops</source>
        <translation>Dämpfung der mechanischen Anschläge</translation>
    </message>
    <message>
        <source>Derivative gain of PD + gravity comp.: joint torque per rad/s of error rate</source>
        <translation>D-Verstärkung von PD + Schwerkraftkomp.: Gelenkmoment je rad/s Fehleränderung</translation>
    </message>
    <message>
        <source>Direct values that replace the derived plant parameters</source>
        <translation>Direkte Werte, die die abgeleiteten Streckenparameter ersetzen</translation>
    </message>
    <message>
        <source>Exponent n of chi(t) = 1/(1 + t^n) in the pseudo-sign (paper Remark 1)</source>
        <translation>Exponent n von chi(t) = 1/(1 + t^n) in der Pseudo-Signumfunktion (Paper, Bemerkung 1)</translation>
    </message>
    <message>
        <source>FFOASMC  fractional (paper)</source>
        <translation>FFOASMC  fraktional (Paper)</translation>
    </message>
    <message>
        <source>Finite-time reaching gain (the paper gives none; our default 1)</source>
        <translation>Verstärkung des Erreichens in endlicher Zeit (das Paper nennt keine; unsere Vorgabe 1)</translation>
    </message>
    <message>
        <source>Floor of chi(t) in the pseudo-sign, chi = max(chi_min, 1/(1 + t^n)): keeps a boundary layer in long sessions (beyond the paper; 0 = the paper)</source>
        <translation>Untergrenze von chi(t) in der Pseudo-Signumfunktion, chi = max(chi_min, 1/(1 + t^n)): hält in langen Sitzungen eine Grenzschicht (über das Paper hinaus; 0 = wie im Paper)</translation>
    </message>
    <message>
        <source>Fractional order: u uses D^beta, the surface I^(1-beta); 1 = integer order</source>
        <translation>Fraktionale Ordnung: u nutzt D^beta, die Gleitfläche I^(1-beta); 1 = ganzzahlige Ordnung</translation>
    </message>
    <message>
        <source>Gravity torque amplitude tau_g</source>
        <translation>Amplitude des Schwerkraftmoments tau_g</translation>
    </message>
    <message>
        <source>How long |s| must stay below the tolerance</source>
        <translation>Wie lange |s| unter der Toleranz bleiben muss</translation>
    </message>
    <message>
        <source>ISMC  integer linear</source>
        <translation>ISMC  ganzzahlig linear</translation>
    </message>
    <message>
        <source>ITSMC  integer terminal</source>
        <translation>ITSMC  ganzzahlig terminal</translation>
    </message>
    <message>
        <source>ITSMC: |e| floor in k alpha |e|^(alpha-1) e&apos; (guards the singularity)</source>
        <translation>ITSMC: Untergrenze von |e| in k alpha |e|^(alpha-1) e&apos; (schützt vor der Singularität)</translation>
    </message>
    <message>
        <source>Inertia about the knee incl. the reflected motor inertia, Jeq_ex</source>
        <translation>Trägheitsmoment um das Knie einschl. der reflektierten Motorträgheit, Jeq_ex</translation>
    </message>
    <message>
        <source>Initial estimates: zero (the paper) or the profile&apos;s nominal values</source>
        <translation>Anfangsschätzwerte: null (Paper) oder die Nennwerte des Profils</translation>
    </message>
    <message>
        <source>Initial knee angle</source>
        <translation>Anfänglicher Kniewinkel</translation>
    </message>
    <message>
        <source>Initial knee velocity</source>
        <translation>Anfängliche Kniewinkelgeschwindigkeit</translation>
    </message>
    <message>
        <source>Joint encoder resolution, counts per joint revolution (a motor encoder: its counts x the gear ratio); 0 = ideal, no quantisation</source>
        <translation>Auflösung des Gelenk-Drehgebers, Schritte je Gelenkumdrehung (Motor-Drehgeber: seine Schritte × Übersetzung); 0 = ideal, keine Quantisierung</translation>
    </message>
    <message>
        <source>Joint-side torque constant (motor constant x gear ratio x efficiency)</source>
        <translation>Gelenkseitige Drehmomentkonstante (Motorkonstante × Übersetzung × Wirkungsgrad)</translation>
    </message>
    <message>
        <source>Kd  derivative gain</source>
        <translation>Kd  D-Verstärkung</translation>
    </message>
    <message>
        <source>Knee angle at rest, seated in the device before it moves (shank hanging: 90); where a run with start = approach begins</source>
        <translation>Kniewinkel in Ruhe, sitzend in der Orthese, bevor sie sich bewegt (Unterschenkel hängend: 90); hier beginnt ein Lauf mit Start = Anfahrt</translation>
    </message>
    <message>
        <source>Kp  proportional gain</source>
        <translation>Kp  P-Verstärkung</translation>
    </message>
    <message>
        <source>Largest allowed knee acceleration of a trajectory</source>
        <translation>Größte erlaubte Kniewinkelbeschleunigung einer Übung</translation>
    </message>
    <message>
        <source>Largest allowed knee speed of a trajectory</source>
        <translation>Größte erlaubte Kniewinkelgeschwindigkeit einer Übung</translation>
    </message>
    <message>
        <source>Length of the lower part, l3</source>
        <translation>Länge des Unterteils, l3</translation>
    </message>
    <message>
        <source>Limits for this patient: what a trajectory may ask, and what a run is judged against (verdict)</source>
        <translation>Grenzen für diesen Patienten: was eine Übung verlangen darf und woran ein Lauf gemessen wird (Bewertung)</translation>
    </message>
    <message>
        <source>Linear reaching gain: pulls s to 0 at rate rho</source>
        <translation>Lineare Annäherungsverstärkung: zieht s mit der Rate rho gegen 0</translation>
    </message>
    <message>
        <source>Mass of the lower part, m3</source>
        <translation>Masse des Unterteils, m3</translation>
    </message>
    <message>
        <source>Measured knee-to-ankle length (default 0.246 x height)</source>
        <translation>Gemessene Länge Knie bis Knöchel (Vorgabe 0,246 × Körpergröße)</translation>
    </message>
    <message>
        <source>Measured shank + foot inertia about the knee (default m1 (0.735 l1)^2)</source>
        <translation>Gemessenes Trägheitsmoment von Unterschenkel + Fuß um das Knie (Vorgabe m1 (0,735 l1)^2)</translation>
    </message>
    <message>
        <source>Measured shank + foot mass (default 0.061 x body mass)</source>
        <translation>Gemessene Masse von Unterschenkel + Fuß (Vorgabe 0,061 × Körpermasse)</translation>
    </message>
    <message>
        <source>Mechanical stops and friction model</source>
        <translation>Mechanische Anschläge und Reibungsmodell</translation>
    </message>
    <message>
        <source>Name shown in the profile list</source>
        <translation>Name in der Profilliste</translation>
    </message>
    <message>
        <source>Name shown in the trajectory list</source>
        <translation>Name in der Übungsliste</translation>
    </message>
    <message>
        <source>Nominal normalised inertia M = J/km assumed by the controller</source>
        <translation>Vom Regler angenommene normierte Nennträgheit M = J/km</translation>
    </message>
    <message>
        <source>PD + gravity comp.  (commercial baseline)</source>
        <translation>PD + Schwerkraftkomp.  (kommerzielle Referenz)</translation>
    </message>
    <message>
        <source>Power of the error in g = sig(e)^alpha (&lt; 1: finite-time convergence)</source>
        <translation>Potenz des Fehlers in g = sig(e)^alpha (&lt; 1: Konvergenz in endlicher Zeit)</translation>
    </message>
    <message>
        <source>Power of the finite-time reaching term mu sig(s)^lambda</source>
        <translation>Potenz des Annäherungsterms endlicher Zeit mu sig(s)^lambda</translation>
    </message>
    <message>
        <source>Proportional gain of PD + gravity comp.: joint torque per rad of error</source>
        <translation>P-Verstärkung von PD + Schwerkraftkomp.: Gelenkmoment je rad Fehler</translation>
    </message>
    <message>
        <source>Pseudonymous patient id (never a real name)</source>
        <translation>Pseudonyme Patienten-ID (nie ein echter Name)</translation>
    </message>
    <message>
        <source>RK4 substeps of the plant per control period</source>
        <translation>RK4-Teilschritte der Strecke je Regelperiode</translation>
    </message>
    <message>
        <source>Relative error of the sum-of-exponentials kernel on [h, horizon]</source>
        <translation>Relativer Fehler des Summe-von-Exponentialfunktionen-Kerns auf [h, Horizont]</translation>
    </message>
    <message>
        <source>Run until stopped (GUI); the duration is then ignored</source>
        <translation>Laufen bis zum Stoppen (Oberfläche); die Dauer gilt dann nicht</translation>
    </message>
    <message>
        <source>STA  super-twisting (2nd-order sliding mode)</source>
        <translation>STA  Super-Twisting (Sliding Mode 2. Ordnung)</translation>
    </message>
    <message>
        <source>STA: gain of the continuous term k1 sig(s)^(1/2)</source>
        <translation>STA: Verstärkung des stetigen Terms k1 sig(s)^(1/2)</translation>
    </message>
    <message>
        <source>STA: gain of the integral v&apos; = k2 sgn(s); must exceed how fast the unmodelled current changes</source>
        <translation>STA: Verstärkung des Integrals v&apos; = k2 sgn(s); muss größer sein als die Änderungsrate des nicht modellierten Stroms</translation>
    </message>
    <message>
        <source>Seed of the angle noise (same seed, same run)</source>
        <translation>Startwert des Winkelrauschens (gleicher Startwert, gleicher Lauf)</translation>
    </message>
    <message>
        <source>Simulated time of a fixed run</source>
        <translation>Simulierte Zeit eines Laufs fester Dauer</translation>
    </message>
    <message>
        <source>Solid (Coulomb) friction of the knee, fsk</source>
        <translation>Coulomb-Reibung des Kniegelenks, fsk</translation>
    </message>
    <message>
        <source>Solid friction of the orthosis joint, fsex</source>
        <translation>Coulomb-Reibung des Orthesengelenks, fsex</translation>
    </message>
    <message>
        <source>Standard deviation of additive angle noise before the encoder; 0 = none</source>
        <translation>Standardabweichung des additiven Winkelrauschens vor dem Drehgeber; 0 = keines</translation>
    </message>
    <message>
        <source>Standing height</source>
        <translation>Körpergröße (stehend)</translation>
    </message>
    <message>
        <source>Start-up: the run is judged from this time on (the approach to the reference is not the exercise)</source>
        <translation>Anlaufphase: der Lauf wird ab dieser Zeit bewertet (das Heranführen an die Sollbahn ist nicht die Übung)</translation>
    </message>
    <message>
        <source>Stiffness of the mechanical stops at 0 and 120 deg</source>
        <translation>Steifigkeit der mechanischen Anschläge bei 0 und 120°</translation>
    </message>
    <message>
        <source>Surface gain: how hard the error term shapes the sliding surface</source>
        <translation>Flächenverstärkung: wie stark der Fehlerterm die Gleitfläche formt</translation>
    </message>
    <message>
        <source>Switching gain: robustness margin</source>
        <translation>Schaltverstärkung: Robustheitsreserve</translation>
    </message>
    <message>
        <source>The BLDC drive</source>
        <translation>Der BLDC-Antrieb</translation>
    </message>
    <message>
        <source>The joint sensor and velocity estimate the controller sees (all 0 = ideal)</source>
        <translation>Gelenksensor und Geschwindigkeitsschätzung, die der Regler sieht (alle 0 = ideal)</translation>
    </message>
    <message>
        <source>The lower (moving) part of the orthosis</source>
        <translation>Das untere (bewegte) Teil der Orthese</translation>
    </message>
    <message>
        <source>The patient (pseudonymous)</source>
        <translation>Der Patient (pseudonym)</translation>
    </message>
    <message>
        <source>The patient&apos;s own knee torque, a disturbance</source>
        <translation>Das eigene Kniemoment des Patienten, eine Störgröße</translation>
    </message>
    <message>
        <source>Total inertia J</source>
        <translation>Gesamtträgheitsmoment J</translation>
    </message>
    <message>
        <source>Total solid friction A</source>
        <translation>Gesamte Coulomb-Reibung A</translation>
    </message>
    <message>
        <source>Total viscous damping B</source>
        <translation>Gesamte viskose Dämpfung B</translation>
    </message>
    <message>
        <source>Verdict: a value up to this far beyond its limit is &apos;caution&apos;, further is &apos;not OK&apos;</source>
        <translation>Bewertung: ein Wert bis so weit über seiner Grenze ist „Vorsicht“, darüber „nicht OK“</translation>
    </message>
    <message>
        <source>Verdict: largest allowed chattering (total variation of the current per second) after start-up</source>
        <translation>Bewertung: größtes erlaubtes Rattern (Gesamtvariation des Stroms je Sekunde) nach der Anlaufphase</translation>
    </message>
    <message>
        <source>Verdict: largest allowed |motor current| after start-up, in % of i_max</source>
        <translation>Bewertung: größter erlaubter |Motorstrom| nach der Anlaufphase, in % von i_max</translation>
    </message>
    <message>
        <source>Verdict: largest allowed |tracking error| after start-up</source>
        <translation>Bewertung: größter erlaubter |Nachführfehler| nach der Anlaufphase</translation>
    </message>
    <message>
        <source>Verdict: time allowed at a mechanical stop (0 or 120 deg) over the whole run</source>
        <translation>Bewertung: erlaubte Zeit an einem mechanischen Anschlag (0 oder 120°) im ganzen Lauf</translation>
    </message>
    <message>
        <source>Verdict: time allowed at the current limit (+-i_max) after start-up</source>
        <translation>Bewertung: erlaubte Zeit an der Stromgrenze (±i_max) nach der Anlaufphase</translation>
    </message>
    <message>
        <source>Viscous damping of the knee, fvk</source>
        <translation>Viskose Dämpfung des Kniegelenks, fvk</translation>
    </message>
    <message>
        <source>Viscous damping of the orthosis joint, fvex</source>
        <translation>Viskose Dämpfung des Orthesengelenks, fvex</translation>
    </message>
    <message>
        <source>What the exercise is for</source>
        <translation>Wozu die Übung dient</translation>
    </message>
    <message>
        <source>Who this profile represents and where its numbers come from</source>
        <translation>Wen dieses Profil darstellt und woher seine Zahlen stammen</translation>
    </message>
    <message>
        <source>Width of tanh(w / width), the sgn(w) column of the regressor</source>
        <translation>Breite von tanh(w / Breite), der sgn(w)-Spalte des Regressors</translation>
    </message>
    <message>
        <source>Width of the regularised sign tanh(w / width) of Coulomb friction</source>
        <translation>Breite der geglätteten Signumfunktion tanh(w / Breite) der Coulomb-Reibung</translation>
    </message>
    <message>
        <source>constant: the patient&apos;s steady torque (+ flexes the knee)</source>
        <translation>konstant: das gleichbleibende Moment des Patienten (+ beugt das Knie)</translation>
    </message>
    <message>
        <source>continue (the paper: adapt also on a command the drive clipped) | freeze (beyond the paper: psi_hat held on every period with |f| &gt; i_max)</source>
        <translation>continue (Paper: auch bei einem vom Antrieb begrenzten Sollwert adaptieren) | freeze (über das Paper hinaus: psi_hat in jeder Periode mit |f| &gt; i_max halten)</translation>
    </message>
    <message>
        <source>csv: file with columns t_s and theta_deg or theta_rad</source>
        <translation>csv: Datei mit den Spalten t_s und theta_deg oder theta_rad</translation>
    </message>
    <message>
        <source>csv: inline samples [[t_s, angle_rad], ...] (instead of csv_file)</source>
        <translation>csv: eingebettete Werte [[t_s, angle_rad], ...] (statt csv_file)</translation>
    </message>
    <message>
        <source>fast (sum of exponentials, O(1) per step) | reference (full memory, O(n))</source>
        <translation>fast (Summe von Exponentialfunktionen, O(1) je Schritt) | reference (volles Gedächtnis, O(n))</translation>
    </message>
    <message>
        <source>ffoasmc (fractional, the paper&apos;s) | itsmc (integer terminal) | ismc (linear) | pd (PD with gravity compensation, no sliding mode) | sta (super-twisting, second-order sliding mode)</source>
        <translation>ffoasmc (fraktional, der des Papers) | itsmc (ganzzahlig terminal) | ismc (linear) | pd (PD mit Schwerkraftkompensation, kein Sliding Mode) | sta (Super-Twisting, Sliding Mode zweiter Ordnung)</translation>
    </message>
    <message>
        <source>k1  super-twisting gain</source>
        <translation>k1  Super-Twisting-Verstärkung</translation>
    </message>
    <message>
        <source>k2  super-twisting integral gain</source>
        <translation>k2  Super-Twisting-Integralverstärkung</translation>
    </message>
    <message>
        <source>motion: OpenSim .mot or .sto file (flexion = -knee angle)</source>
        <translation>motion: OpenSim-Datei .mot oder .sto (Beugung = −Kniewinkel)</translation>
    </message>
    <message>
        <source>motion: clip samples outside 0-120 deg instead of refusing the file</source>
        <translation>motion: Werte außerhalb 0–120° abschneiden, statt die Datei abzulehnen</translation>
    </message>
    <message>
        <source>motion: the knee column (knee_angle_r or knee_angle_l)</source>
        <translation>motion: die Kniespalte (knee_angle_r oder knee_angle_l)</translation>
    </message>
    <message>
        <source>none | constant | sinusoid (tremor) | spasm (pulses) | spasticity (velocity-dependent resistance)</source>
        <translation>none | constant | sinusoid (Tremor) | spasm (Impulse) | spasticity (geschwindigkeitsabhängiger Widerstand)</translation>
    </message>
    <message>
        <source>paper (4 columns) | extended (adds th_r&apos;&apos; to estimate M - Mbar; beyond the paper)</source>
        <translation>paper (4 Spalten) | extended (fügt th_r&apos;&apos; hinzu, um M − Mbar zu schätzen; über das Paper hinaus)</translation>
    </message>
    <message>
        <source>paper (theta0_deg, the exercise from t = 0) | approach (from the profile&apos;s rest angle, a minimum-jerk approach of approach_s to the exercise&apos;s first point)</source>
        <translation>paper (theta0_deg, die Übung ab t = 0) | approach (vom Ruhewinkel des Profils eine ruckminimale Anfahrt von approach_s zum ersten Punkt der Übung)</translation>
    </message>
    <message>
        <source>pseudo (paper Remark 1; becomes sign as chi(t) decays in long runs) | sign (chatters) | sat | tanh (boundary layers that stay, for long sessions)</source>
        <translation>pseudo (Paper, Bemerkung 1; wird zu sign, wenn chi(t) in langen Läufen abklingt) | sign (rattert) | sat | tanh (bleibende Grenzschichten, für lange Sitzungen)</translation>
    </message>
    <message>
        <source>ramp_hold: angle to hold</source>
        <translation>ramp_hold: zu haltender Winkel</translation>
    </message>
    <message>
        <source>ramp_hold: duration of each ramp</source>
        <translation>ramp_hold: Dauer jeder Rampe</translation>
    </message>
    <message>
        <source>ramp_hold: number of cycles, 0 = for ever</source>
        <translation>ramp_hold: Anzahl der Zyklen, 0 = endlos</translation>
    </message>
    <message>
        <source>ramp_hold: resting angle</source>
        <translation>ramp_hold: Ruhewinkel</translation>
    </message>
    <message>
        <source>ramp_hold: time held at the target</source>
        <translation>ramp_hold: Haltezeit am Ziel</translation>
    </message>
    <message>
        <source>ramp_hold: time resting at the start</source>
        <translation>ramp_hold: Pause am Anfang</translation>
    </message>
    <message>
        <source>sinusoid | waypoints (minimum-jerk) | ramp_hold | csv | motion (an OpenSim motion file&apos;s knee column)</source>
        <translation>sinusoid | waypoints (ruckminimal) | ramp_hold | csv | motion (die Kniespalte einer OpenSim-Bewegungsdatei)</translation>
    </message>
    <message>
        <source>sinusoid: amplitude</source>
        <translation>sinusoid: Amplitude</translation>
    </message>
    <message>
        <source>sinusoid: frequency</source>
        <translation>sinusoid: Frequenz</translation>
    </message>
    <message>
        <source>sinusoid: frequency (pathological tremor is 3-12 Hz)</source>
        <translation>sinusoid: Frequenz (pathologischer Tremor: 3–12 Hz)</translation>
    </message>
    <message>
        <source>sinusoid: mean knee angle</source>
        <translation>sinusoid: mittlerer Kniewinkel</translation>
    </message>
    <message>
        <source>sinusoid: phase at t = 0</source>
        <translation>sinusoid: Phase bei t = 0</translation>
    </message>
    <message>
        <source>sinusoid: torque amplitude</source>
        <translation>sinusoid: Momentamplitude</translation>
    </message>
    <message>
        <source>spasm: duration of one sin^2 pulse</source>
        <translation>spasm: Dauer eines sin²-Impulses</translation>
    </message>
    <message>
        <source>spasm: mean rate of random onsets when none are listed</source>
        <translation>spasm: mittlere Rate zufälliger Einsätze, wenn keine angegeben sind</translation>
    </message>
    <message>
        <source>spasm: onset times [[t1], [t2], ...]; empty = random onsets at spasm_rate_per_min</source>
        <translation>spasm: Einsatzzeiten [[t1], [t2], ...]; leer = zufällige Einsätze mit spasm_rate_per_min</translation>
    </message>
    <message>
        <source>spasm: peak torque (+ flexor, - extensor spasm)</source>
        <translation>spasm: Spitzenmoment (+ Beuger-, − Streckerspasmus)</translation>
    </message>
    <message>
        <source>spasm: seed of the random onsets (same seed, same run)</source>
        <translation>spasm: Startwert der zufälligen Einsätze (gleicher Startwert, gleicher Lauf)</translation>
    </message>
    <message>
        <source>spasticity: knee speed at which the resistance starts, v_th</source>
        <translation>spasticity: Kniewinkelgeschwindigkeit, ab der der Widerstand beginnt, v_th</translation>
    </message>
    <message>
        <source>spasticity: resistance per rad/s above the threshold, K_sp</source>
        <translation>spasticity: Widerstand je rad/s über der Schwelle, K_sp</translation>
    </message>
    <message>
        <source>start = approach: duration of the approach (part of duration_s; the exercise starts after it)</source>
        <translation>Start = Anfahrt: Dauer der Anfahrt (Teil von duration_s; die Übung beginnt danach)</translation>
    </message>
    <message>
        <source>waypoints: [[t_s, angle_deg], ...], first t = 0, strictly increasing</source>
        <translation>waypoints: [[t_s, angle_deg], ...], erstes t = 0, streng steigend</translation>
    </message>
    <message>
        <source>waypoints: restart after the last point (last angle = first)</source>
        <translation>waypoints: nach dem letzten Punkt neu beginnen (letzter Winkel = erster)</translation>
    </message>
    <message>
        <source>|s| below which the surface counts as reached</source>
        <translation>|s|, unter dem die Gleitfläche als erreicht gilt</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Profile name</source>
        <translation>Profilname</translation>
    </message>
    <message>
        <source>Exercise name</source>
        <translation>Name der Übung</translation>
    </message>
    <message>
        <source>Exercise type</source>
        <translation>Art der Übung</translation>
    </message>
    <message>
        <source>Patient ID</source>
        <translation>Patienten-ID</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Körpergröße</translation>
    </message>
    <message>
        <source>Shank + foot mass m₁</source>
        <translation>Masse Unterschenkel + Fuß m₁</translation>
    </message>
    <message>
        <source>Shank length l₁</source>
        <translation>Unterschenkellänge l₁</translation>
    </message>
    <message>
        <source>Shank centre of mass k₁</source>
        <translation>Schwerpunkt Unterschenkel k₁</translation>
    </message>
    <message>
        <source>Shank inertia Jk</source>
        <translation>Trägheit Unterschenkel Jk</translation>
    </message>
    <message>
        <source>Knee viscous friction fvk</source>
        <translation>Viskose Reibung Knie fvk</translation>
    </message>
    <message>
        <source>Knee solid friction fsk</source>
        <translation>Coulomb-Reibung Knie fsk</translation>
    </message>
    <message>
        <source>Lower-part mass m₃</source>
        <translation>Masse Unterteil m₃</translation>
    </message>
    <message>
        <source>Lower-part length l₃</source>
        <translation>Länge Unterteil l₃</translation>
    </message>
    <message>
        <source>Centre of mass k₂</source>
        <translation>Schwerpunkt k₂</translation>
    </message>
    <message>
        <source>Inertia Jeq_ex</source>
        <translation>Trägheit Jeq_ex</translation>
    </message>
    <message>
        <source>Viscous friction fvex</source>
        <translation>Viskose Reibung fvex</translation>
    </message>
    <message>
        <source>Solid friction fsex</source>
        <translation>Coulomb-Reibung fsex</translation>
    </message>
    <message>
        <source>Torque constant km</source>
        <translation>Drehmomentkonstante km</translation>
    </message>
    <message>
        <source>Current limit i_max</source>
        <translation>Stromgrenze i_max</translation>
    </message>
    <message>
        <source>Current-loop bandwidth</source>
        <translation>Bandbreite Stromregelung</translation>
    </message>
    <message>
        <source>Encoder resolution</source>
        <translation>Drehgeber-Auflösung</translation>
    </message>
    <message>
        <source>Angle noise (std. dev.)</source>
        <translation>Winkelrauschen (Std.-Abw.)</translation>
    </message>
    <message>
        <source>Noise seed</source>
        <translation>Startwert Rauschen</translation>
    </message>
    <message>
        <source>Velocity filter cutoff</source>
        <translation>Grenzfrequenz Geschwindigkeitsfilter</translation>
    </message>
    <message>
        <source>Computation delay (periods)</source>
        <translation>Rechenverzögerung (Perioden)</translation>
    </message>
    <message>
        <source>Total viscous friction B</source>
        <translation>Gesamte viskose Reibung B</translation>
    </message>
    <message>
        <source>Gravity torque τg</source>
        <translation>Schwerkraftmoment τg</translation>
    </message>
    <message>
        <source>Patient torque τk</source>
        <translation>Patientenmoment τk</translation>
    </message>
    <message>
        <source>Constant torque</source>
        <translation>Konstantes Moment</translation>
    </message>
    <message>
        <source>Tremor amplitude</source>
        <translation>Tremor-Amplitude</translation>
    </message>
    <message>
        <source>Tremor frequency</source>
        <translation>Tremor-Frequenz</translation>
    </message>
    <message>
        <source>Tremor phase</source>
        <translation>Tremor-Phase</translation>
    </message>
    <message>
        <source>Spasm onsets</source>
        <translation>Spasmus-Einsätze</translation>
    </message>
    <message>
        <source>Spasm peak torque</source>
        <translation>Spasmus-Spitzenmoment</translation>
    </message>
    <message>
        <source>Spasm duration</source>
        <translation>Spasmus-Dauer</translation>
    </message>
    <message>
        <source>Random spasm rate</source>
        <translation>Rate zufälliger Spasmen</translation>
    </message>
    <message>
        <source>Random seed</source>
        <translation>Zufallsstartwert</translation>
    </message>
    <message>
        <source>Spastic resistance K_sp</source>
        <translation>Spastischer Widerstand K_sp</translation>
    </message>
    <message>
        <source>Spastic threshold v_th</source>
        <translation>Spastik-Schwelle v_th</translation>
    </message>
    <message>
        <source>Rest angle (seated, device off)</source>
        <translation>Ruhewinkel (sitzend, Orthese aus)</translation>
    </message>
    <message>
        <source>Max. exercise speed</source>
        <translation>Max. Übungsgeschwindigkeit</translation>
    </message>
    <message>
        <source>Max. exercise acceleration</source>
        <translation>Max. Übungsbeschleunigung</translation>
    </message>
    <message>
        <source>Start-up (not judged)</source>
        <translation>Anlaufphase (nicht bewertet)</translation>
    </message>
    <message>
        <source>Block name</source>
        <translation>Name des Blocks</translation>
    </message>
    <message>
        <source>Sets</source>
        <translation>Sätze</translation>
    </message>
    <message>
        <source>Reps a set</source>
        <translation>Wiederholungen je Satz</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>At rest</source>
        <translation>In der Pause</translation>
    </message>
    <message>
        <source>Speed set 1</source>
        <translation>Tempo Satz 1</translation>
    </message>
    <message>
        <source>Speed last</source>
        <translation>Tempo letzter Satz</translation>
    </message>
    <message>
        <source>Range step</source>
        <translation>Schritt Bewegungsumfang</translation>
    </message>
    <message>
        <source>Range limit</source>
        <translation>Grenze Bewegungsumfang</translation>
    </message>
    <message>
        <source>Verdict: max. tracking error</source>
        <translation>Bewertung: max. Nachführfehler</translation>
    </message>
    <message>
        <source>Verdict: max. current (% of i_max)</source>
        <translation>Bewertung: max. Motorstrom (% von i_max)</translation>
    </message>
    <message>
        <source>Verdict: time at the current limit</source>
        <translation>Bewertung: Zeit an der Stromgrenze</translation>
    </message>
    <message>
        <source>Verdict: max. chattering</source>
        <translation>Bewertung: max. Rattern</translation>
    </message>
    <message>
        <source>Verdict: time at a stop</source>
        <translation>Bewertung: Zeit am Anschlag</translation>
    </message>
    <message>
        <source>Verdict: caution margin</source>
        <translation>Bewertung: Vorsichtsspanne</translation>
    </message>
    <message>
        <source>Stop stiffness</source>
        <translation>Anschlagsteifigkeit</translation>
    </message>
    <message>
        <source>Stop damping</source>
        <translation>Anschlagdämpfung</translation>
    </message>
    <message>
        <source>Friction sign smoothing</source>
        <translation>Glättung des Reibungsvorzeichens</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>ρ  linear reaching gain</source>
        <translation>ρ  lineare Annäherungs-Verstärkung</translation>
    </message>
    <message>
        <source>k  surface gain</source>
        <translation>k  Flächen-Verstärkung</translation>
    </message>
    <message>
        <source>α  error power</source>
        <translation>α  Fehlerexponent</translation>
    </message>
    <message>
        <source>Nominal inertia M̄</source>
        <translation>Nennträgheit M̄</translation>
    </message>
    <message>
        <source>λ  reaching power</source>
        <translation>λ  Annäherungs-Exponent</translation>
    </message>
    <message>
        <source>β  fractional order</source>
        <translation>β  fraktionale Ordnung</translation>
    </message>
    <message>
        <source>η  switching gain</source>
        <translation>η  Schalt-Verstärkung</translation>
    </message>
    <message>
        <source>μ  finite-time gain</source>
        <translation>μ  Endliche-Zeit-Verstärkung</translation>
    </message>
    <message>
        <source>γ  adaptation gain (Γ = γI)</source>
        <translation>γ  Adaptions-Verstärkung (Γ = γI)</translation>
    </message>
    <message>
        <source>n  of χ(t) = 1/(1+tⁿ)</source>
        <translation>n  von χ(t) = 1/(1+tⁿ)</translation>
    </message>
    <message>
        <source>χ floor  (beyond the paper)</source>
        <translation>χ-Untergrenze  (über das Paper hinaus)</translation>
    </message>
    <message>
        <source>Switching function</source>
        <translation>Schaltfunktion</translation>
    </message>
    <message>
        <source>φ  boundary layer</source>
        <translation>φ  Grenzschicht</translation>
    </message>
    <message>
        <source>What the controller learns</source>
        <translation>Was der Regler lernt</translation>
    </message>
    <message>
        <source>Starting estimates</source>
        <translation>Anfangsschätzwerte</translation>
    </message>
    <message>
        <source>Adaptation while saturated</source>
        <translation>Adaption bei Begrenzung</translation>
    </message>
    <message>
        <source>ITSMC |e| floor</source>
        <translation>ITSMC |e|-Untergrenze</translation>
    </message>
    <message>
        <source>sgn(θ̇) smoothing</source>
        <translation>Glättung von sgn(θ̇)</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Run until stopped</source>
        <translation>Laufen bis zum Stopp</translation>
    </message>
    <message>
        <source>Control period h</source>
        <translation>Regelperiode h</translation>
    </message>
    <message>
        <source>RK4 substeps per period</source>
        <translation>RK4-Teilschritte je Periode</translation>
    </message>
    <message>
        <source>Initial angle θ(0)</source>
        <translation>Anfangswinkel θ(0)</translation>
    </message>
    <message>
        <source>Initial velocity θ̇(0)</source>
        <translation>Anfangsgeschwindigkeit θ̇(0)</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Approach duration</source>
        <translation>Dauer der Anfahrt</translation>
    </message>
    <message>
        <source>Fractional operator</source>
        <translation>Fraktionaler Operator</translation>
    </message>
    <message>
        <source>Fractional memory accuracy</source>
        <translation>Genauigkeit des fraktionalen Gedächtnisses</translation>
    </message>
    <message>
        <source>Reached when |s| ≤</source>
        <translation>Erreicht, wenn |s| ≤</translation>
    </message>
    <message>
        <source>… and stays so for</source>
        <translation>… und so bleibt für</translation>
    </message>
    <message>
        <source>Mean angle</source>
        <translation>Mittlerer Winkel</translation>
    </message>
    <message>
        <source>Amplitude</source>
        <translation>Amplitude</translation>
    </message>
    <message>
        <source>Frequency</source>
        <translation>Frequenz</translation>
    </message>
    <message>
        <source>Phase</source>
        <translation>Phase</translation>
    </message>
    <message>
        <source>Repeat the sequence</source>
        <translation>Folge wiederholen</translation>
    </message>
    <message>
        <source>Rest angle</source>
        <translation>Ruhewinkel</translation>
    </message>
    <message>
        <source>Target angle</source>
        <translation>Zielwinkel</translation>
    </message>
    <message>
        <source>Ramp time</source>
        <translation>Rampenzeit</translation>
    </message>
    <message>
        <source>Hold time</source>
        <translation>Haltezeit</translation>
    </message>
    <message>
        <source>Rest time</source>
        <translation>Pausenzeit</translation>
    </message>
    <message>
        <source>Repetitions (0 = endless)</source>
        <translation>Wiederholungen (0 = endlos)</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Orthosis (lower part)</source>
        <translation>Orthese (Unterteil)</translation>
    </message>
    <message>
        <source>Drive</source>
        <translation>Antrieb</translation>
    </message>
    <message>
        <source>Sensing (what the controller reads)</source>
        <translation>Sensorik (was der Regler misst)</translation>
    </message>
    <message>
        <source>Direct plant values (override the estimates)</source>
        <translation>Direkte Streckenwerte (ersetzen die Schätzungen)</translation>
    </message>
    <message>
        <source>Patient&apos;s own knee torque</source>
        <translation>Eigenes Kniemoment des Patienten</translation>
    </message>
    <message>
        <source>Exercise and verdict limits</source>
        <translation>Grenzen der Übung und der Bewertung</translation>
    </message>
    <message>
        <source>Pseudo-sign s/(|s|+χ(t))  (chattering avoidance)</source>
        <translation>Pseudo-Signum s/(|s|+χ(t))  (vermeidet Rattern)</translation>
    </message>
    <message>
        <source>sign(s)  (chatters)</source>
        <translation>sign(s)  (rattert)</translation>
    </message>
    <message>
        <source>sat(s/φ)  boundary layer</source>
        <translation>sat(s/φ)  Grenzschicht</translation>
    </message>
    <message>
        <source>tanh(s/φ)  boundary layer</source>
        <translation>tanh(s/φ)  Grenzschicht</translation>
    </message>
    <message>
        <source>Paper: [θ̇, cos θ, sgn θ̇, 1]</source>
        <translation>Paper: [θ̇, cos θ, sgn θ̇, 1]</translation>
    </message>
    <message>
        <source>Extended: + θ̈r  (beyond the paper)</source>
        <translation>Erweitert: + θ̈r  (über das Paper hinaus)</translation>
    </message>
    <message>
        <source>Zero (paper)</source>
        <translation>Null (Paper)</translation>
    </message>
    <message>
        <source>Nominal (from the profile)</source>
        <translation>Nennwerte (aus dem Profil)</translation>
    </message>
    <message>
        <source>Continue (paper)</source>
        <translation>Weiter (Paper)</translation>
    </message>
    <message>
        <source>Freeze while clipped  (beyond the paper)</source>
        <translation>Anhalten während der Begrenzung  (über das Paper hinaus)</translation>
    </message>
    <message>
        <source>Fast (sum of exponentials)</source>
        <translation>Schnell (Summe von Exponentialfunktionen)</translation>
    </message>
    <message>
        <source>Reference (full memory)</source>
        <translation>Referenz (volles Gedächtnis)</translation>
    </message>
    <message>
        <source>Paper: θ(0), exercise from t = 0</source>
        <translation>Paper: θ(0), Übung ab t = 0</translation>
    </message>
    <message>
        <source>Approach from the rest angle (device)</source>
        <translation>Anfahrt vom Ruhewinkel (Orthese)</translation>
    </message>
    <message>
        <source>None (relaxed)</source>
        <translation>Keines (entspannt)</translation>
    </message>
    <message>
        <source>Constant</source>
        <translation>Konstant</translation>
    </message>
    <message>
        <source>Tremor (sinusoid)</source>
        <translation>Tremor (Sinus)</translation>
    </message>
    <message>
        <source>Spasm pulses</source>
        <translation>Spasmus-Impulse</translation>
    </message>
    <message>
        <source>Spasticity (speed-dependent)</source>
        <translation>Spastik (geschwindigkeitsabhängig)</translation>
    </message>
    <message>
        <source>Sinusoid</source>
        <translation>Sinus</translation>
    </message>
    <message>
        <source>Waypoints (min. jerk)</source>
        <translation>Stützpunkte (ruckminimal)</translation>
    </message>
    <message>
        <source>Ramp and hold</source>
        <translation>Rampe und Halten</translation>
    </message>
    <message>
        <source>Recorded (CSV)</source>
        <translation>Aufgezeichnet (CSV)</translation>
    </message>
    <message>
        <source>hold the angle</source>
        <translation>Winkel halten</translation>
    </message>
    <message>
        <source>return to rest</source>
        <translation>zurück in Ruhe</translation>
    </message>
    <message>
        <source>Hold the last angle</source>
        <translation>Letzten Winkel halten</translation>
    </message>
    <message>
        <source>Return to rest and hold</source>
        <translation>Zurück in Ruhe und halten</translation>
    </message>
    <message>
        <source>Cycles of the exercise per set</source>
        <translation>Zyklen der Übung je Satz</translation>
    </message>
    <message>
        <source>Flexion end raised by this per set (the lowest angle kept)</source>
        <translation>Um so viel wird das Beugeende je Satz angehoben (der kleinste Winkel bleibt)</translation>
    </message>
    <message>
        <source>Rest between two sets (the moves to and from it come on top)</source>
        <translation>Pause zwischen zwei Sätzen (die Bewegungen hin und zurück kommen hinzu)</translation>
    </message>
    <message>
        <source>Sets of the exercise in this block</source>
        <translation>Sätze der Übung in diesem Block</translation>
    </message>
    <message>
        <source>Shown in the timeline and the results; empty: the exercise&apos;s name</source>
        <translation>In der Zeitleiste und den Ergebnissen gezeigt; leer: der Name der Übung</translation>
    </message>
    <message>
        <source>Speed of the first set, % of the exercise as designed</source>
        <translation>Tempo des ersten Satzes, % der Übung wie entworfen</translation>
    </message>
    <message>
        <source>Speed of the last set (linear in between)</source>
        <translation>Tempo des letzten Satzes (dazwischen linear)</translation>
    </message>
    <message>
        <source>The flexion end is never raised above this</source>
        <translation>Das Beugeende wird nie über diesen Wert angehoben</translation>
    </message>
    <message>
        <source>hold (the last angle) | return_to_rest (move to the profile&apos;s rest angle and hold)</source>
        <translation>hold (den letzten Winkel halten) | return_to_rest (zum Ruhewinkel des Profils fahren und halten)</translation>
    </message>
    <message>
        <source>Gait-lab motion (OpenSim .mot/.sto)</source>
        <translation>Ganglabor-Bewegung (OpenSim .mot/.sto)</translation>
    </message>
    <message>
        <source>FFOASMC</source>
        <translation>FFOASMC</translation>
    </message>
    <message>
        <source>ISMC</source>
        <translation>ISMC</translation>
    </message>
    <message>
        <source>ITSMC</source>
        <translation>ITSMC</translation>
    </message>
    <message>
        <source>PD + gravity comp.</source>
        <translation>PD + Schwerkraftkomp.</translation>
    </message>
    <message>
        <source>PD with gravity compensation, no sliding mode</source>
        <translation>PD mit Schwerkraftkompensation, ohne Gleitzustand</translation>
    </message>
    <message>
        <source>STA</source>
        <translation>STA</translation>
    </message>
    <message>
        <source>fractional, the paper&apos;s</source>
        <translation>fraktional, wie im Paper</translation>
    </message>
    <message>
        <source>integer terminal</source>
        <translation>ganzzahlig, terminal</translation>
    </message>
    <message>
        <source>linear</source>
        <translation>linear</translation>
    </message>
    <message>
        <source>super-twisting, second-order sliding mode</source>
        <translation>Super-Twisting, Gleitzustand zweiter Ordnung</translation>
    </message>
    <message>
        <source>Waypoints</source>
        <translation>Stützpunkte</translation>
    </message>
    <message>
        <source>Recording file (CSV)</source>
        <translation>Aufzeichnungsdatei (CSV)</translation>
    </message>
    <message>
        <source>Recorded samples</source>
        <translation>Aufgezeichnete Abtastwerte</translation>
    </message>
    <message>
        <source>Motion file (OpenSim)</source>
        <translation>Bewegungsdatei (OpenSim)</translation>
    </message>
    <message>
        <source>Knee angle column</source>
        <translation>Spalte des Kniewinkels</translation>
    </message>
    <message>
        <source>Clip to 0–120°</source>
        <translation>Auf 0–120° begrenzen</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Beschreibung</translation>
    </message>
    <message>
        <source>Ideal (the paper)</source>
        <translation>Ideal (wie im Paper)</translation>
    </message>
    <message>
        <source>exact sensing, an instant drive, the paper&apos;s start and pseudo-sign: the loop of the paper&apos;s simulations</source>
        <translation>exakte Sensorik, ein verzögerungsfreier Antrieb, Start und Pseudo-Signum des Papers: der Regelkreis der Simulationen des Papers</translation>
    </message>
    <message>
        <source>Typical device</source>
        <translation>Typische Orthese</translation>
    </message>
    <message>
        <source>a typical powered knee orthosis: joint encoder, measurement noise, filtered velocity, one period of computation delay, the current loop&apos;s lag, a start-up approach, a floor on chi(t) and no adaptation while the drive clips</source>
        <translation>eine typische motorisierte Knieorthese: Gelenkencoder, Messrauschen, gefilterte Geschwindigkeit, eine Periode Rechenverzögerung, die Verzögerung des Stromregelkreises, eine Anfahrt zu Beginn, eine Untergrenze für chi(t) und keine Adaption, solange der Antrieb begrenzt</translation>
    </message>
    <message>
        <source>Typical uncertainty of a table-based profile</source>
        <translation>Typische Unsicherheit eines Profils aus Tabellenwerten</translation>
    </message>
    <message>
        <source>Body-segment values as estimated from Winter&apos;s tables (body mass ±15 %, height ±5 %), joint and orthosis friction ±30 %, orthosis inertia ±10 %, torque constant ±5 %.</source>
        <translation>Körpersegmentwerte, wie sie Winters Tabellen schätzen (Körpermasse ±15 %, Größe ±5 %), Gelenk- und Orthesenreibung ±30 %, Orthesenträgheit ±10 %, Drehmomentkonstante ±5 %.</translation>
    </message>
    <message>
        <source>Day-to-day friction and spasticity</source>
        <translation>Reibung und Spastik von Tag zu Tag</translation>
    </message>
    <message>
        <source>The same body on another day: joint and orthosis friction ±30 %, spastic resistance ±30 % and its threshold ±20 %, tremor, steady and spasm torque ±30 %, and other spasm onsets (when the patient has random spasms).</source>
        <translation>Derselbe Körper an einem anderen Tag: Gelenk- und Orthesenreibung ±30 %, spastischer Widerstand ±30 % und seine Schwelle ±20 %, Tremor-, Dauer- und Spasmusmoment ±30 % und andere Spasmusbeginne (wenn der Patient zufällige Spasmen hat).</translation>
    </message>
    <message>
        <source>Identified uncertainty (from the device recording)</source>
        <translation>Identifizierte Unsicherheit (aus der Geräteaufzeichnung)</translation>
    </message>
    <message>
        <source>The plant values fitted to this patient&apos;s recording: inertia, viscous and solid friction and gravity torque, each within its identified 95 % interval (normal, the interval as ±1.96 σ).</source>
        <translation>Die an die Aufzeichnung dieses Patienten angepassten Streckenwerte: Trägheit, viskose und trockene Reibung und Schwerkraftmoment, jeweils innerhalb ihres identifizierten 95-%-Intervalls (normalverteilt, das Intervall als ±1,96 σ).</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Benutzerdefiniert</translation>
    </message>
    <message>
        <source>The fields you tick, each by its own ± %.</source>
        <translation>Die angekreuzten Felder, jedes um sein eigenes ± %.</translation>
    </message>
</context>
<context>
    <name>kjosim::signal</name>
    <message>
        <source>θd desired</source>
        <translation>θd Soll</translation>
    </message>
    <message>
        <source>θ knee</source>
        <translation>θ Knie</translation>
    </message>
    <message>
        <source>e</source>
        <translation>e</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>i</source>
        <translation>i</translation>
    </message>
    <message>
        <source>ψ̂₁ B/km</source>
        <translation>ψ̂₁ B/km</translation>
    </message>
    <message>
        <source>ψ̂₂ −τg/km</source>
        <translation>ψ̂₂ −τg/km</translation>
    </message>
    <message>
        <source>ψ̂₃ A/km</source>
        <translation>ψ̂₃ A/km</translation>
    </message>
    <message>
        <source>ψ̂₄ −τk/km</source>
        <translation>ψ̂₄ −τk/km</translation>
    </message>
    <message>
        <source>ψ̂₅ M − M̄</source>
        <translation>ψ̂₅ M − M̄</translation>
    </message>
    <message>
        <source>τk</source>
        <translation>τk</translation>
    </message>
    <message>
        <source>θm measured</source>
        <translation>θm gemessen</translation>
    </message>
    <message>
        <source>τext push</source>
        <translation>τext Stoß</translation>
    </message>
    <message>
        <source>θ̇m measured</source>
        <translation>θ̇m gemessen</translation>
    </message>
</context>
<context>
    <name>kjosim::ui::PanelHelp</name>
    <message>
        <source>The patient</source>
        <translation>Der Patient</translation>
    </message>
    <message>
        <source>The patient&apos;s profile: body mass, height, the knee&apos;s friction and the patient&apos;s own muscle activity, the device, and the clinical limits every run is judged against.</source>
        <translation>Das Profil des Patienten: Körpermasse, Größe, die Reibung im Knie und die eigene Muskelaktivität, die Orthese und die klinischen Grenzen, an denen jeder Lauf gemessen wird.</translation>
    </message>
    <message>
        <source>The exercise</source>
        <translation>Die Übung</translation>
    </message>
    <message>
        <source>The knee movement the orthosis should make, always inside 0–120°: a sine, waypoints you drag or type, a ramp and hold, or a recorded motion file.</source>
        <translation>Die Kniebewegung, die die Orthese ausführen soll, immer innerhalb 0–120°: ein Sinus, Stützpunkte zum Ziehen oder Eintippen, Rampe und Halten oder eine aufgezeichnete Bewegungsdatei.</translation>
    </message>
    <message>
        <source>The controller</source>
        <translation>Der Regler</translation>
    </message>
    <message>
        <source>The control law and its gains (engineering view). Tune for this patient searches for gains that suit the patient shown.</source>
        <translation>Das Regelgesetz und seine Verstärkungen (technische Ansicht). »Für diesen Patienten abstimmen« sucht Verstärkungen, die zum gezeigten Patienten passen.</translation>
    </message>
    <message>
        <source>Tune for this patient</source>
        <translation>Für diesen Patienten abstimmen</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Vergleich</translation>
    </message>
    <message>
        <source>Runs the same exercise with another controller and draws it dashed over this run, for a side-by-side comparison (engineering view).</source>
        <translation>Rechnet dieselbe Übung mit einem anderen Regler und zeichnet sie gestrichelt über diesen Lauf, zum direkten Vergleich (technische Ansicht).</translation>
    </message>
    <message>
        <source>Your first run</source>
        <translation>Ihr erster Lauf</translation>
    </message>
    <message>
        <source>The leg</source>
        <translation>Das Bein</translation>
    </message>
    <message>
        <source>The patient&apos;s leg as the orthosis moves it. Drag the shank to push the knee, or press Spasm now; replay a run with the slider.</source>
        <translation>Das Bein des Patienten, wie die Orthese es bewegt. Ziehen Sie am Unterschenkel, um gegen das Knie zu drücken, oder drücken Sie »Spasmus jetzt«; mit dem Schieberegler wird ein Lauf wiedergegeben.</translation>
    </message>
    <message>
        <source>Rehearse</source>
        <translation>Probelauf</translation>
    </message>
    <message>
        <source>The same exercise for many patients like this one, on all cores: how many runs are OK, the worst case and the spread of every metric.</source>
        <translation>Dieselbe Übung für viele Patienten wie diesen, auf allen Prozessorkernen: wie viele Läufe OK sind, der ungünstigste Fall und die Streuung jedes Kennzahls.</translation>
    </message>
    <message>
        <source>Rehearse for many patients</source>
        <translation>Probelauf für viele Patienten</translation>
    </message>
    <message>
        <source>The protocol</source>
        <translation>Das Protokoll</translation>
    </message>
    <message>
        <source>A whole therapy session: blocks of exercises with sets, repetitions, rests and progression, run one after the other with a verdict per block.</source>
        <translation>Eine ganze Therapiesitzung: Übungsblöcke mit Sätzen, Wiederholungen, Pausen und Steigerung, nacheinander ausgeführt, mit einer Bewertung je Block.</translation>
    </message>
    <message>
        <source>The charts</source>
        <translation>Die Diagramme</translation>
    </message>
    <message>
        <source>The run over time: the knee angle against the planned movement, the error in degrees and the motor&apos;s effort (clinical view), or every signal of the controller (engineering view). Hover to read values, drag to zoom, double-click for the whole run.</source>
        <translation>Der Lauf über die Zeit: der Kniewinkel gegen die geplante Bewegung, die Abweichung in Grad und die Motorauslastung (klinische Ansicht) oder jedes Signal des Reglers (technische Ansicht). Zeigen Sie auf eine Stelle, um Werte abzulesen, ziehen Sie zum Vergrößern, Doppelklick zeigt den ganzen Lauf.</translation>
    </message>
    <message>
        <source>The metrics</source>
        <translation>Die Kennzahlen</translation>
    </message>
    <message>
        <source>The numbers of the run in plain words: how far the knee was from the movement, how hard the motor worked, how long at its limit, the motor&apos;s buzz. Hover a value for what it means for the patient.</source>
        <translation>Die Zahlen des Laufs in einfachen Worten: wie weit das Knie von der Bewegung abwich, wie stark der Motor arbeitete, wie lange an seiner Grenze, das Brummen des Motors. Zeigen Sie auf einen Wert, um zu sehen, was er für den Patienten bedeutet.</translation>
    </message>
    <message>
        <source>The verdict</source>
        <translation>Die Bewertung</translation>
    </message>
    <message>
        <source>OK, caution or not OK against the patient&apos;s clinical limits, with a symbol, the words and each reason with its time. Details lists the reasons and what to do next.</source>
        <translation>OK, Vorsicht oder nicht OK gegenüber den klinischen Grenzen des Patienten, mit Symbol, Worten und jedem Grund mit seiner Zeit. »Details« nennt die Gründe und was als Nächstes zu tun ist.</translation>
    </message>
    <message>
        <source>Run controls</source>
        <translation>Laufsteuerung</translation>
    </message>
    <message>
        <source>Start or pause (Space), one step (Ctrl+→), the emergency stop (Esc or F12, from anywhere), reset (Ctrl+R), the speed and the length of the run.</source>
        <translation>Start oder Pause (Leertaste), ein Schritt (Strg+→), der Not-Halt (Esc oder F12, von überall), Zurücksetzen (Strg+R), die Geschwindigkeit und die Länge des Laufs.</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2&lt;br&gt;&lt;i&gt;More: Help ▸ Getting started ▸ %3 (F1).&lt;/i&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2&lt;br&gt;&lt;i&gt;Mehr: Hilfe ▸ Erste Schritte ▸ %3 (F1).&lt;/i&gt;</translation>
    </message>
</context>
<context>
    <name>kjosim::ui::ReportPainter</name>
    <message>
        <source>Session fingerprint (SHA-256) %1</source>
        <translation>Fingerabdruck der Sitzung (SHA-256) %1</translation>
    </message>
    <message>
        <source>Simulation — not a clinical guarantee</source>
        <translation>Simulation — keine klinische Garantie</translation>
    </message>
    <message>
        <source>page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
    <message>
        <source>page %1</source>
        <translation>Seite %1</translation>
    </message>
</context>
<context>
    <name>kjosim::ui::WindowChrome</name>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>The language changes when KJO Sim starts next.</source>
        <translation>Die Sprache wechselt beim nächsten Start von KJO Sim.</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Wie das System</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Follow live</source>
        <translation>Live folgen</translation>
    </message>
    <message>
        <source>Whole run</source>
        <translation>Ganzer Lauf</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>About KJO Sim</source>
        <translation>Über KJO Sim</translation>
    </message>
    <message>
        <source>KJO Sim 0.1 — a simulator of a powered knee-joint orthosis with the fast finite-time fractional-order adaptive sliding-mode controller (Azizi et al., Mathematics 2023, 11(21), 4511).

For training and research; not a medical device.</source>
        <translation>KJO Sim 0.1 — ein Simulator einer motorisierten Kniegelenkorthese mit dem schnellen fraktionalen adaptiven Sliding-Mode-Regler endlicher Zeit (FFOASMC; Azizi et al., Mathematics 2023, 11(21), 4511).

Für Ausbildung und Forschung; kein Medizinprodukt.</translation>
    </message>
    <message>
        <source>Keyboard &amp;shortcuts</source>
        <translation>Tasten&amp;kürzel</translation>
    </message>
    <message>
        <source>&amp;About KJO Sim</source>
        <translation>Ü&amp;ber KJO Sim</translation>
    </message>
</context>
<context>
    <name>kjosim::verdict</name>
    <message>
        <source>%1 over the whole run after start-up</source>
        <translation>%1 über den ganzen Lauf nach der Anlaufphase</translation>
    </message>
    <message>
        <source>%1 over the whole run after the approach</source>
        <translation>%1 über den ganzen Lauf nach der Anfahrt</translation>
    </message>
    <message>
        <source>%1: max |error| %2 (limit %3), peak current %4 (limit %5), %6 at the current limit, chattering %7 (limit %8); %9.</source>
        <translation>%1: max. |Fehler| %2 (Grenze %3), Spitzenstrom %4 (Grenze %5), %6 an der Stromgrenze, Rattern %7 (Grenze %8); %9.</translation>
    </message>
    <message numerus="yes">
        <source>%n times</source>
        <translation>
            <numerusform>einmal</numerusform>
            <numerusform>%n-mal</numerusform>
        </translation>
    </message>
    <message>
        <source>A slower movement needs less torque to accelerate the leg, so the motor works further from its limit and the knee follows the reference more closely.</source>
        <translation>Eine langsamere Bewegung braucht weniger Drehmoment, um das Bein zu beschleunigen: der Motor arbeitet weiter entfernt von seiner Grenze, und das Knie folgt der Vorgabe genauer.</translation>
    </message>
    <message>
        <source>After start-up (from %1)</source>
        <translation>Nach der Anlaufphase (ab %1)</translation>
    </message>
    <message>
        <source>After the approach (from %1)</source>
        <translation>Nach der Anfahrt (ab %1)</translation>
    </message>
    <message>
        <source>Approach (first %1): judged from %2 on.</source>
        <translation>Anfahrt (die ersten %1): bewertet ab %2.</translation>
    </message>
    <message>
        <source>Current chattering %1 %2, above the %3 limit (first above it in the second from %4; worst %5 in the second from %6)</source>
        <translation>Rattern des Stroms %1 %2, über der Grenze von %3 (zuerst darüber in der Sekunde ab %4; am stärksten %5 in der Sekunde ab %6)</translation>
    </message>
    <message>
        <source>Current chattering burst %1: %2 in the second from %3, above the %4 limit (first in the second from %5; %6)</source>
        <translation>Rattern des Stroms, Ausbruch %1: %2 in der Sekunde ab %3, über der Grenze von %4 (zuerst in der Sekunde ab %5; %6)</translation>
    </message>
    <message>
        <source>Emergency stop at %1: the motor current was cut to 0 A</source>
        <translation>Not-Halt bei %1: der Motorstrom wurde auf 0 A abgeschaltet</translation>
    </message>
    <message>
        <source>Emergency stop at %1: the motor current was cut to 0 A before the run&apos;s end</source>
        <translation>Not-Halt bei %1: der Motorstrom wurde vor dem Ende des Laufs auf 0 A abgeschaltet</translation>
    </message>
    <message>
        <source>Ended within the approach (%1): not judged.</source>
        <translation>Innerhalb der Anfahrt (%1) beendet: nicht bewertet.</translation>
    </message>
    <message>
        <source>Ended within the start-up (%1): not judged.</source>
        <translation>Innerhalb der Anlaufphase (%1) beendet: nicht bewertet.</translation>
    </message>
    <message>
        <source>Keep %1 below %2</source>
        <translation>%1 unter %2 halten</translation>
    </message>
    <message>
        <source>Keep a minimum boundary layer: χ floor %1</source>
        <translation>Eine Mindestgrenzschicht behalten: χ-Untergrenze %1</translation>
    </message>
    <message>
        <source>Knee against the %1 at %2 (%3, %4 at a stop in all)</source>
        <translation>Knie am %1 bei %2 (%3, insgesamt %4 an einem Anschlag)</translation>
    </message>
    <message>
        <source>Knee against the %1 at %2 (%3, %4 at a stop in all, %5 allowed)</source>
        <translation>Knie am %1 bei %2 (%3, insgesamt %4 an einem Anschlag, %5 erlaubt)</translation>
    </message>
    <message>
        <source>Motor current above %1 of its %2 limit (%3) %4, first at %5: up to %6 at %7</source>
        <translation>Motorstrom über %1 seiner Grenze von %2 (%3) %4, zuerst bei %5: bis zu %6 bei %7</translation>
    </message>
    <message>
        <source>Motor current at its %1 limit for %2 %3 (first at %4, %5)</source>
        <translation>Motorstrom an seiner Grenze von %1 für %2 %3 (zuerst bei %4, %5)</translation>
    </message>
    <message>
        <source>Motor current at its %1 limit for %2 %3 (first at %4, %5; %6 allowed)</source>
        <translation>Motorstrom an seiner Grenze von %1 für %2 %3 (zuerst bei %4, %5; %6 erlaubt)</translation>
    </message>
    <message>
        <source>Reduce the range to %1–%2</source>
        <translation>Bewegungsumfang auf %1–%2 verringern</translation>
    </message>
    <message>
        <source>Run aborted at %1: %2</source>
        <translation>Lauf abgebrochen bei %1: %2</translation>
    </message>
    <message>
        <source>Run for %1, past the %2 start-up</source>
        <translation>%1 laufen lassen, über die Anlaufphase von %2 hinaus</translation>
    </message>
    <message>
        <source>Slow %1 to %2 of its speed</source>
        <translation>%1 auf %2 seines Tempos verlangsamen</translation>
    </message>
    <message>
        <source>Slow the exercise to %1</source>
        <translation>Übung auf %1 verlangsamen</translation>
    </message>
    <message>
        <source>So far, after start-up (from %1)</source>
        <translation>Bisher, nach der Anlaufphase (ab %1)</translation>
    </message>
    <message>
        <source>So far, after the approach (from %1)</source>
        <translation>Bisher, nach der Anfahrt (ab %1)</translation>
    </message>
    <message>
        <source>Start-up (first %1): judged from %2 on.</source>
        <translation>Anlaufphase (die ersten %1): bewertet ab %2.</translation>
    </message>
    <message>
        <source>The gains were not chosen for this patient&apos;s leg: the tuner searches gains that pass the verdict (the Tune page, or kjosim-cli tune).</source>
        <translation>Die Verstärkungen wurden nicht für das Bein dieses Patienten gewählt: die Abstimmung sucht Verstärkungen, die die Bewertung bestehen (die Abstimmungsseite oder kjosim-cli tune).</translation>
    </message>
    <message>
        <source>The knee reached a mechanical stop: a range that ends well inside the stops (0° and 120°) leaves room for the overshoot of a fast reversal.</source>
        <translation>Das Knie hat einen mechanischen Anschlag erreicht: ein Bewegungsumfang, der deutlich innerhalb der Anschläge (0° und 120°) endet, lässt Raum für das Überschwingen bei einer schnellen Umkehr.</translation>
    </message>
    <message>
        <source>The pseudo-sign&apos;s boundary layer χ(t) shrinks as the run goes on until the current switches like a sign: a floor keeps it smooth in long sessions (the patient feels the switching as a buzz).</source>
        <translation>Die Grenzschicht χ(t) der Pseudo-Signumfunktion schrumpft im Lauf der Zeit, bis der Strom wie ein Signum schaltet: eine Untergrenze hält ihn in langen Sitzungen glatt (der Patient spürt das Schalten als Brummen).</translation>
    </message>
    <message>
        <source>The run ended at %1, within the %2 approach: the tracking was not judged</source>
        <translation>Der Lauf endete bei %1, innerhalb der Anfahrt von %2: die Nachführung wurde nicht bewertet</translation>
    </message>
    <message>
        <source>The run ended at %1, within the %2 start-up: the tracking was not judged</source>
        <translation>Der Lauf endete bei %1, innerhalb der Anlaufphase von %2: die Nachführung wurde nicht bewertet</translation>
    </message>
    <message>
        <source>The verdict judges the tracking only after the start-up: a run that ends inside it says nothing about the exercise.</source>
        <translation>Die Bewertung beurteilt die Nachführung erst nach der Anlaufphase: ein Lauf, der in ihr endet, sagt nichts über die Übung.</translation>
    </message>
    <message>
        <source>Tracking error above the %1 limit %2, first at %3: up to %4 at %5 (%6 above the limit in all)</source>
        <translation>Nachführfehler über der Grenze von %1 %2, zuerst bei %3: bis zu %4 bei %5 (insgesamt %6 über der Grenze)</translation>
    </message>
    <message>
        <source>Tune the gains for this patient</source>
        <translation>Verstärkungen für diesen Patienten abstimmen</translation>
    </message>
    <message>
        <source>Use a smoother switching function (tanh)</source>
        <translation>Eine glattere Schaltfunktion verwenden (tanh)</translation>
    </message>
    <message>
        <source>after start-up (%1)</source>
        <translation>nach der Anlaufphase (%1)</translation>
    </message>
    <message>
        <source>after the approach (%1)</source>
        <translation>nach der Anfahrt (%1)</translation>
    </message>
    <message>
        <source>after the end, t = %1</source>
        <translation>nach dem Ende, t = %1</translation>
    </message>
    <message>
        <source>approach, t = %1</source>
        <translation>Anfahrt, t = %1</translation>
    </message>
    <message>
        <source>block %1</source>
        <translation>Block %1</translation>
    </message>
    <message>
        <source>block %1 (%2)</source>
        <translation>Block %1 (%2)</translation>
    </message>
    <message>
        <source>block %1 (%2), end of set %3, t = %4</source>
        <translation>Block %1 (%2), Ende von Satz %3, t = %4</translation>
    </message>
    <message>
        <source>block %1 (%2), move into set %3, t = %4</source>
        <translation>Block %1 (%2), Übergang in Satz %3, t = %4</translation>
    </message>
    <message>
        <source>block %1 (%2), rest after set %3, t = %4</source>
        <translation>Block %1 (%2), Pause nach Satz %3, t = %4</translation>
    </message>
    <message>
        <source>block %1 (%2), set %3, rep %4, t = %5</source>
        <translation>Block %1 (%2), Satz %3, Wdh. %4, t = %5</translation>
    </message>
    <message>
        <source>flexion stop (120°)</source>
        <translation>Beugeanschlag (120°)</translation>
    </message>
    <message>
        <source>full-extension stop (0°)</source>
        <translation>Streckanschlag (0°)</translation>
    </message>
    <message>
        <source>no stop contact</source>
        <translation>kein Anschlagkontakt</translation>
    </message>
    <message>
        <source>stop contact %1</source>
        <translation>Anschlagkontakt %1</translation>
    </message>
    <message>
        <source>tanh(s/φ) changes the current gradually near the sliding surface instead of flipping it, which removes most of the chattering at a small cost in accuracy.</source>
        <translation>tanh(s/φ) ändert den Strom nahe der Gleitfläche allmählich, statt ihn umzuschalten: das beseitigt den größten Teil des Ratterns bei geringem Verlust an Genauigkeit.</translation>
    </message>
    <message>
        <source>the simulation diverged (%1 = %2, beyond +-%3)</source>
        <translation>die Simulation ist divergiert (%1 = %2, jenseits von ±%3)</translation>
    </message>
    <message>
        <source>the simulation diverged (%1 = %2, not a finite number)</source>
        <translation>die Simulation ist divergiert (%1 = %2, keine endliche Zahl)</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Caution</source>
        <translation>Vorsicht</translation>
    </message>
    <message>
        <source>Not OK</source>
        <translation>Nicht OK</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1: %2 on these runs (RMS error %3 vs %4 rad, %5 vs %6).</source>
        <translation>%1: %2 bei diesen Läufen (RMS-Fehler %3 gegen %4 rad, %5 gegen %6).</translation>
    </message>
    <message>
        <source>%1: %2 on these runs (RMS error %3 vs %4 rad, %5 vs %6, ITSMC lower).</source>
        <translation>%1: %2 bei diesen Läufen (RMS-Fehler %3 gegen %4 rad, %5 gegen %6, ITSMC niedriger).</translation>
    </message>
    <message>
        <source>%1: %2 on these runs (RMS error %3 vs %4 rad, %5 vs %6, equal within 1 %).</source>
        <translation>%1: %2 bei diesen Läufen (RMS-Fehler %3 gegen %4 rad, %5 gegen %6, gleich innerhalb 1 %).</translation>
    </message>
    <message>
        <source>%1: %2 on these runs (chattering index %3 vs %4 A/s).</source>
        <translation>%1: %2 bei diesen Läufen (Ratterindex %3 gegen %4 A/s).</translation>
    </message>
    <message>
        <source>%1: %2 on these runs (chattering index %3 vs %4 A/s). It holds only when the session is short: χ(t) = 1/(1 + tⁿ) → 0 turns the pseudo-sign into sign(s).</source>
        <translation>%1: %2 bei diesen Läufen (Ratterindex %3 gegen %4 A/s). Das gilt nur für eine kurze Sitzung: χ(t) = 1/(1 + tⁿ) → 0 macht das Pseudo-Signum zu sign(s).</translation>
    </message>
    <message>
        <source>A fractional-order surface chatters less than the integer-order one</source>
        <translation>Eine Gleitfläche fraktionaler Ordnung rattert weniger als die ganzzahliger Ordnung</translation>
    </message>
    <message>
        <source>FFOASMC tracks better than ITSMC</source>
        <translation>FFOASMC folgt besser als ITSMC</translation>
    </message>
    <message>
        <source>The pseudo-sign s/(|s| + χ(t)) chatters less than sign(s)</source>
        <translation>Das Pseudo-Signum s/(|s| + χ(t)) rattert weniger als sign(s)</translation>
    </message>
    <message>
        <source>does not hold</source>
        <translation>trifft nicht zu</translation>
    </message>
    <message>
        <source>holds</source>
        <translation>trifft zu</translation>
    </message>
    <message>
        <source>Cannot tune: %1.</source>
        <translation>Abstimmung nicht möglich: %1.</translation>
    </message>
    <message>
        <source>Cancelled after %1 candidates, %2 runs; the best set so far (RMS error %3, passing the checks so far) was not checked over a long session.</source>
        <translation>Abgebrochen nach %1 Kandidaten, %2 Läufen; der bisher beste Satz (RMS-Fehler %3, besteht die bisherigen Prüfungen) wurde nicht über eine lange Sitzung geprüft.</translation>
    </message>
    <message>
        <source>Cancelled after %1 candidates, %2 runs; the best set so far (RMS error %3, not passing every check) was not checked over a long session.</source>
        <translation>Abgebrochen nach %1 Kandidaten, %2 Läufen; der bisher beste Satz (RMS-Fehler %3, besteht nicht jede Prüfung) wurde nicht über eine lange Sitzung geprüft.</translation>
    </message>
    <message>
        <source>Tuned: RMS error after start-up %1 -&gt; %2 (target %3), every check passed (%4 candidates, %5 runs).</source>
        <translation>Abgestimmt: RMS-Fehler nach der Anlaufphase %1 -&gt; %2 (Ziel %3), jede Prüfung bestanden (%4 Kandidaten, %5 Läufe).</translation>
    </message>
    <message>
        <source>Target not met: the best set that passes every check reaches %1 RMS error after start-up (target %2; before %3; %4 candidates, %5 runs). Widen the box, raise the budget or the target.</source>
        <translation>Ziel nicht erreicht: Der beste Satz, der jede Prüfung besteht, erreicht %1 RMS-Fehler nach der Anlaufphase (Ziel %2; vorher %3; %4 Kandidaten, %5 Läufe). Den Bereich erweitern, das Budget oder das Ziel erhöhen.</translation>
    </message>
    <message>
        <source>No set found that passes every check (%1 candidates, %2 runs); the best found fails: %3; its RMS error is %4. %5</source>
        <translation>Kein Satz gefunden, der jede Prüfung besteht (%1 Kandidaten, %2 Läufe); der beste gefundene verletzt: %3; sein RMS-Fehler beträgt %4. %5</translation>
    </message>
    <message>
        <source>the long session</source>
        <translation>die lange Sitzung</translation>
    </message>
    <message>
        <source>Widen the box or raise the budget.</source>
        <translation>Den Bereich erweitern oder das Budget erhöhen.</translation>
    </message>
    <message>
        <source>Most often (%1 of %2 sets tried) %3: %4.</source>
        <translation>Am häufigsten (%1 von %2 geprüften Sätzen) %3: %4.</translation>
    </message>
    <message>
        <source>the %1 check failed %2</source>
        <translation>scheiterte die Prüfung „%1“ %2</translation>
    </message>
    <message>
        <source>a set that passed the short checks failed the long session</source>
        <translation>scheiterte ein Satz, der die kurzen Prüfungen bestand, an der langen Sitzung</translation>
    </message>
    <message>
        <source>on the nominal patient</source>
        <translation>am Patienten mit Nennwerten</translation>
    </message>
    <message>
        <source>on a robust plant (±mass or friction, or a longer control period)</source>
        <translation>an einer robusten Strecke (±Masse oder Reibung oder eine längere Regelperiode)</translation>
    </message>
    <message>
        <source>on a member of the variation set</source>
        <translation>an einem Mitglied des Variantensatzes</translation>
    </message>
    <message>
        <source>over the long session</source>
        <translation>über die lange Sitzung</translation>
    </message>
    <message>
        <source>%1, then tune again</source>
        <translation>%1, dann neu abstimmen</translation>
    </message>
    <message>
        <source>lower the box&apos;s high bounds</source>
        <translation>die oberen Grenzen des Bereichs senken</translation>
    </message>
    <message>
        <source>set a χ floor (chi_min, e.g. 0.01 rad/s) or the sat switching function</source>
        <translation>eine χ-Untergrenze setzen (chi_min, z. B. 0,01 rad/s) oder die Schaltfunktion sat wählen</translation>
    </message>
    <message>
        <source>choose the sat switching function (boundary layer phi 0.05 to 0.2 rad/s)</source>
        <translation>die Schaltfunktion sat wählen (Grenzschicht phi 0,05 bis 0,2 rad/s)</translation>
    </message>
    <message>
        <source>widen the boundary layer phi or lower the box&apos;s high bounds</source>
        <translation>die Grenzschicht phi verbreitern oder die oberen Grenzen des Bereichs senken</translation>
    </message>
    <message>
        <source>make the exercise slower (more time between its points) or lower the box&apos;s high bounds</source>
        <translation>die Übung langsamer machen (mehr Zeit zwischen ihren Punkten) oder die oberen Grenzen des Bereichs senken</translation>
    </message>
    <message>
        <source>widen the box (higher high bounds) or make the exercise slower</source>
        <translation>den Bereich erweitern (höhere obere Grenzen) oder die Übung langsamer machen</translation>
    </message>
    <message>
        <source>lower the box&apos;s high bounds or shorten the control period</source>
        <translation>die oberen Grenzen des Bereichs senken oder die Regelperiode verkürzen</translation>
    </message>
    <message>
        <source>its reasons are in the checks; a slower exercise or a wider box may pass</source>
        <translation>die Gründe stehen bei den Prüfungen; eine langsamere Übung oder ein weiterer Bereich kann bestehen</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: %2 (worst: %3)</source>
        <translation>%1: %2 (ungünstigster Fall: %3)</translation>
    </message>
    <message>
        <source>nominal</source>
        <translation>Nennlauf</translation>
    </message>
    <message>
        <source>robust</source>
        <translation>robust</translation>
    </message>
    <message>
        <source>variations</source>
        <translation>Varianten</translation>
    </message>
    <message>
        <source>long session</source>
        <translation>lange Sitzung</translation>
    </message>
    <message>
        <source>aborted runs</source>
        <translation>abgebrochene Läufe</translation>
    </message>
    <message>
        <source>max error after start-up</source>
        <translation>max. Fehler nach der Anlaufphase</translation>
    </message>
    <message>
        <source>peak current</source>
        <translation>Spitzenstrom</translation>
    </message>
    <message>
        <source>peak current after %1</source>
        <translation>Spitzenstrom nach %1</translation>
    </message>
    <message>
        <source>chattering after start-up</source>
        <translation>Rattern nach der Anlaufphase</translation>
    </message>
    <message>
        <source>verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>%1x control period</source>
        <translation>Regelperiode × %1</translation>
    </message>
    <message>
        <source>mass -%1 %</source>
        <translation>Masse −%1 %</translation>
    </message>
    <message>
        <source>mass +%1 %</source>
        <translation>Masse +%1 %</translation>
    </message>
    <message>
        <source>friction -%1 %</source>
        <translation>Reibung −%1 %</translation>
    </message>
    <message>
        <source>friction +%1 %</source>
        <translation>Reibung +%1 %</translation>
    </message>
    <message>
        <source>member %1</source>
        <translation>Mitglied %1</translation>
    </message>
    <message>
        <source>No long-session check: a protocol runs its whole session in every stage.</source>
        <translation>Keine Prüfung über eine lange Sitzung: Ein Protokoll läuft in jeder Stufe seine ganze Sitzung.</translation>
    </message>
    <message>
        <source>No long-session check: the exercise cannot run %1 (%2).</source>
        <translation>Keine Prüfung über eine lange Sitzung: Die Übung kann nicht %1 lang laufen (%2).</translation>
    </message>
    <message>
        <source>The tuned set holds over a %1 session (chattering %2); kept.</source>
        <translation>Der abgestimmte Satz hält über eine Sitzung von %1 (Rattern %2); behalten.</translation>
    </message>
    <message>
        <source>The tuned set holds over a %1 session with the %2 switching function (chattering %3); kept.</source>
        <translation>Der abgestimmte Satz hält mit der Schaltfunktion %2 über eine Sitzung von %1 (Rattern %3); behalten.</translation>
    </message>
    <message>
        <source>Over a %1 session the set gives %2</source>
        <translation>Über eine Sitzung von %1 ergibt der Satz %2</translation>
    </message>
    <message>
        <source>Over a %1 session the %2 switching function gives %3</source>
        <translation>Über eine Sitzung von %1 ergibt die Schaltfunktion %2: %3</translation>
    </message>
    <message>
        <source>an aborted run</source>
        <translation>einen abgebrochenen Lauf</translation>
    </message>
    <message>
        <source>chattering %1, peak current %2, verdict %3</source>
        <translation>Rattern %1, Spitzenstrom %2, Bewertung %3</translation>
    </message>
    <message>
        <source>%1; switched to %2 with phi = %3, which holds there (chattering %4) and passes every check.</source>
        <translation>%1; gewechselt zu %2 mit phi = %3, das dort hält (Rattern %4) und jede Prüfung besteht.</translation>
    </message>
    <message>
        <source>%1; no sat or tanh boundary layer tried held there: the set fails the long session.</source>
        <translation>%1; keine der versuchten Grenzschichten sat oder tanh hielt dort: Der Satz besteht die lange Sitzung nicht.</translation>
    </message>
    <message>
        <source>%1: the set fails the long session.</source>
        <translation>%1: Der Satz besteht die lange Sitzung nicht.</translation>
    </message>
    <message>
        <source>worst block %1: %2</source>
        <translation>schlechtester Block %1: %2</translation>
    </message>
    <message>
        <source>run aborted at t = %1 s: %2 = %3 is beyond the divergence limit of +-%4</source>
        <translation>Lauf abgebrochen bei t = %1 s: %2 = %3 liegt jenseits der Divergenzgrenze von ±%4</translation>
    </message>
    <message>
        <source>run aborted at t = %1 s: %2 = %3 is not a finite number</source>
        <translation>Lauf abgebrochen bei t = %1 s: %2 = %3 ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>n/a: %1</source>
        <translation>k. A.: %1</translation>
    </message>
    <message>
        <source>the first control step already fails</source>
        <translation>schon der erste Regelschritt scheitert</translation>
    </message>
    <message>
        <source>the first control step already fails (%1)</source>
        <translation>schon der erste Regelschritt scheitert (%1)</translation>
    </message>
    <message>
        <source>the run starts on the sliding surface (|s| = %1 rad/s at t = %2 s, within the reaching tolerance of %3 rad/s); Lemma 1 then promises only &quot;reached at once&quot;, not that the surface is held: see the measured reaching time</source>
        <translation>der Lauf beginnt auf der Gleitfläche (|s| = %1 rad/s bei t = %2 s, innerhalb der Erreichtoleranz von %3 rad/s); Lemma 1 verspricht dann nur „sofort erreicht“, nicht, dass die Fläche gehalten wird: siehe die gemessene Erreichzeit</translation>
    </message>
    <message>
        <source>the scenario cannot run (%1)</source>
        <translation>das Szenario kann nicht laufen (%1)</translation>
    </message>
    <message>
        <source>paper Lemma 1 (Eq. 37) from s = %1 rad/s at t = %2 s</source>
        <translation>Paper, Lemma 1 (Gl. 37), ab s = %1 rad/s bei t = %2 s</translation>
    </message>
    <message>
        <source>paper Lemma 1 (Eq. 37) from s = %1 rad/s at t = %2 s%3</source>
        <translation>Paper, Lemma 1 (Gl. 37), ab s = %1 rad/s bei t = %2 s%3</translation>
    </message>
    <message>
        <source>%1; it holds for a matched model (Mbar = M); here Mbar = %2 and M = %3, so the measured reaching time may exceed it</source>
        <translation>%1; sie gilt für ein passendes Modell (Mbar = M); hier ist Mbar = %2 und M = %3, daher kann die gemessene Erreichzeit sie überschreiten</translation>
    </message>
    <message>
        <source>Lemma 1 holds for the sliding-mode laws; PD + gravity comp. has no reaching law (its s = e&apos; + (Kp/Kd) e is a filtered tracking error)</source>
        <translation>Lemma 1 gilt für die Sliding-Mode-Regelgesetze; PD + Schwerkraftkomp. hat kein Erreichgesetz (sein s = e&apos; + (Kp/Kd) e ist ein gefilterter Nachführfehler)</translation>
    </message>
    <message>
        <source>Lemma 1 holds for the paper&apos;s reaching law; STA&apos;s finite-time reaching has its own bound (not computed)</source>
        <translation>Lemma 1 gilt für das Erreichgesetz des Papers; das Erreichen in endlicher Zeit des STA hat eine eigene Schranke (nicht berechnet)</translation>
    </message>
    <message>
        <source>, the surface after the first control step (k I^(1-beta)[g] has already risen to nearly k g(0) there; s(0) would understate it)</source>
        <translation>, die Fläche nach dem ersten Regelschritt (k I^(1-beta)[g] ist dort schon auf fast k g(0) gestiegen; s(0) würde sie unterschätzen)</translation>
    </message>
    <message>
        <source>n/a (a part of a protocol run)</source>
        <translation>k. A. (ein Teil eines Protokolllaufs)</translation>
    </message>
    <message>
        <source>a protocol needs at least one block</source>
        <translation>ein Protokoll braucht mindestens einen Block</translation>
    </message>
    <message>
        <source>at most %1 blocks</source>
        <translation>höchstens %1 Blöcke</translation>
    </message>
    <message>
        <source>a range progression needs an exercise that moves (this one stays at %1 deg)</source>
        <translation>eine Steigerung des Bewegungsumfangs braucht eine Übung, die sich bewegt (diese bleibt bei %1 deg)</translation>
    </message>
    <message>
        <source>must be above the exercise&apos;s lowest angle (%1 deg)</source>
        <translation>muss über dem kleinsten Winkel der Übung liegen (%1 deg)</translation>
    </message>
    <message>
        <source>has no length (a cycle of 0 s)</source>
        <translation>hat keine Länge (ein Zyklus von 0 s)</translation>
    </message>
    <message>
        <source>the session would last more than %1 h (without its moves)</source>
        <translation>die Sitzung würde länger als %1 h dauern (ohne die Übergänge)</translation>
    </message>
    <message>
        <source>the session lasts more than %1 h</source>
        <translation>die Sitzung dauert länger als %1 h</translation>
    </message>
    <message>
        <source>a protocol run has the protocol&apos;s length</source>
        <translation>ein Protokolllauf hat die Länge des Protokolls</translation>
    </message>
    <message>
        <source>must be the approach plus the protocol, %1</source>
        <translation>muss Anfahrt plus Protokoll sein, %1</translation>
    </message>
    <message>
        <source>the recording needs at least 100 rows of time, angle and current</source>
        <translation>die Aufzeichnung braucht mindestens 100 Zeilen mit Zeit, Winkel und Strom</translation>
    </message>
    <message>
        <source>the base profile&apos;s torque constant km must be &gt; 0 N m/A</source>
        <translation>die Drehmomentkonstante km des Ausgangsprofils muss &gt; 0 N m/A sein</translation>
    </message>
    <message>
        <source>the recording is not sampled uniformly: the rows at t = %1 s and %2 s are %3 ms apart, the others about %4 ms (the filter needs one sample period: resample the recording, or fit a window without the gap with --from and --to)</source>
        <translation>die Aufzeichnung ist nicht gleichmäßig abgetastet: die Zeilen bei t = %1 s und %2 s liegen %3 ms auseinander, die anderen etwa %4 ms (das Filter braucht eine einzige Abtastperiode: die Aufzeichnung neu abtasten oder ein Fenster ohne die Lücke anpassen)</translation>
    </message>
    <message>
        <source>the window %1 to %2 s holds no samples (the recording runs from %3 to %4 s)</source>
        <translation>das Fenster %1 bis %2 s enthält keine Abtastwerte (die Aufzeichnung reicht von %3 bis %4 s)</translation>
    </message>
    <message>
        <source>the filter&apos;s cutoff %1 Hz must be below %2 Hz for a recording sampled every %3 ms</source>
        <translation>die Grenzfrequenz des Filters (%1 Hz) muss unter %2 Hz liegen, wenn die Aufzeichnung alle %3 ms abgetastet ist</translation>
    </message>
    <message>
        <source>only %1 of %2 samples are left that the model describes (left out: %3): record a longer stretch of motion away from the stops, moving faster than %4 deg/s</source>
        <translation>nur %1 von %2 Abtastwerten bleiben, die das Modell beschreibt (ausgelassen: %3): einen längeren Abschnitt Bewegung abseits der Anschläge aufzeichnen, schneller als %4 °/s</translation>
    </message>
    <message>
        <source>the recording cannot separate the four parameters: %1</source>
        <translation>die Aufzeichnung kann die vier Parameter nicht trennen: %1</translation>
    </message>
    <message>
        <source>the fit is not physically possible: %1. Check that the current&apos;s sign drives flexion (+ angle), that the angle is the knee&apos;s (0 deg extended) in the unit given, and that the patient was relaxed</source>
        <translation>die Anpassung ist physikalisch nicht möglich: %1. Prüfen, dass positiver Strom in Beugung treibt (+ Winkel), dass der Winkel der des Knies ist (0° gestreckt) in der angegebenen Einheit, und dass der Patient entspannt war</translation>
    </message>
    <message>
        <source>the inertia J came out %1 kg m^2 (it must be &gt; 0)</source>
        <translation>das Trägheitsmoment J ergab %1 kg m² (es muss &gt; 0 sein)</translation>
    </message>
    <message>
        <source>the gravity torque tau_g came out %1 N m (it must be &gt; 0)</source>
        <translation>das Schweremoment τg ergab %1 N m (es muss &gt; 0 sein)</translation>
    </message>
    <message>
        <source>the viscous friction B came out %1 N m s/rad (it cannot be negative)</source>
        <translation>die viskose Reibung B ergab %1 N m s/rad (sie kann nicht negativ sein)</translation>
    </message>
    <message>
        <source>the solid friction A came out %1 N m (it cannot be negative)</source>
        <translation>die Festkörperreibung A ergab %1 N m (sie kann nicht negativ sein)</translation>
    </message>
    <message>
        <source>the recording cannot separate the four parameters (the regressor&apos;s condition number is %1): record slow and fast motion, both directions, over a wide range (the bundled identification exercise does)</source>
        <translation>die Aufzeichnung kann die vier Parameter nicht trennen (die Konditionszahl des Regressors ist %1): langsame und schnelle Bewegung in beide Richtungen über einen weiten Bereich aufzeichnen (die mitgelieferte Identifikationsübung tut das)</translation>
    </message>
    <message>
        <source>it moves only in flexion (the knee bends in %1 % of the samples it moves in): record both directions, so the solid friction A can be told from gravity and from the motor&apos;s effort</source>
        <translation>sie bewegt sich nur in Beugung (das Knie beugt sich in %1 % der Abtastwerte, in denen es sich bewegt): beide Richtungen aufzeichnen, damit die Festkörperreibung A von der Schwerkraft und vom Motormoment unterschieden werden kann</translation>
    </message>
    <message>
        <source>it moves only in extension (the knee straightens in %1 % of the samples it moves in): record both directions, so the solid friction A can be told from gravity and from the motor&apos;s effort</source>
        <translation>sie bewegt sich nur in Streckung (das Knie streckt sich in %1 % der Abtastwerte, in denen es sich bewegt): beide Richtungen aufzeichnen, damit die Festkörperreibung A von der Schwerkraft und vom Motormoment unterschieden werden kann</translation>
    </message>
    <message>
        <source>it never moves fast (90 % of its motion is slower than %1 deg/s): include fast motion, above %2 deg/s, so the viscous friction B can be told from the solid friction A</source>
        <translation>sie bewegt sich nie schnell (90 % der Bewegung sind langsamer als %1 °/s): schnelle Bewegung über %2 °/s aufnehmen, damit die viskose Reibung B von der Festkörperreibung A unterschieden werden kann</translation>
    </message>
    <message>
        <source>it covers only %1 deg (%2 to %3 deg): move through a wide range, at least 30 deg and better 20 to 100 deg, so gravity tau_g can be told from friction</source>
        <translation>sie überstreicht nur %1° (%2° bis %3°): durch einen weiten Bereich bewegen, mindestens 30°, besser 20° bis 100°, damit die Schwerkraft τg von der Reibung unterschieden werden kann</translation>
    </message>
    <message>
        <source>it never changes speed quickly (90 % of its accelerations are below %1 deg/s^2): include quick changes of direction, so the inertia J can be measured</source>
        <translation>sie ändert die Geschwindigkeit nie schnell (90 % der Beschleunigungen liegen unter %1 °/s²): schnelle Richtungswechsel aufnehmen, damit das Trägheitsmoment J gemessen werden kann</translation>
    </message>
    <message>
        <source>%1 is poorly determined: its 95 % interval %2 to %3 %4 is wider than the estimate</source>
        <translation>%1 ist schlecht bestimmt: sein 95-%-Intervall %2 bis %3 %4 ist breiter als der Schätzwert</translation>
    </message>
    <message>
        <source>the model explains only %1 % of the current&apos;s variation (R² %2): was the patient relaxed? spasms, effort or a loose cuff break it</source>
        <translation>das Modell erklärt nur %1 % der Schwankung des Stroms (R² %2): war der Patient entspannt? Spasmen, Eigenaktivität oder eine lose Manschette stören es</translation>
    </message>
    <message>
        <source>the current departs from the model in 1 second of the recording (the worst from t = %1 s, %2 mA RMS against %3 mA in a typical second): a spasm, the patient&apos;s own effort or a bump on the cuff is a torque the model has no term for; fit a window without it (--from, --to) or record again with the patient relaxed</source>
        <translation>der Strom weicht in 1 Sekunde der Aufzeichnung vom Modell ab (die stärkste ab t = %1 s, %2 mA RMS gegen %3 mA in einer typischen Sekunde): ein Spasmus, die Eigenaktivität des Patienten oder ein Stoß an der Manschette ist ein Moment, für das das Modell keinen Term hat; ein Fenster ohne sie anpassen oder mit entspanntem Patienten neu aufzeichnen</translation>
    </message>
    <message>
        <source>the current departs from the model in %1 seconds of the recording (the worst from t = %2 s, %3 mA RMS against %4 mA in a typical second): a spasm, the patient&apos;s own effort or a bump on the cuff is a torque the model has no term for; fit a window without it (--from, --to) or record again with the patient relaxed</source>
        <translation>der Strom weicht in %1 Sekunden der Aufzeichnung vom Modell ab (die stärkste ab t = %2 s, %3 mA RMS gegen %4 mA in einer typischen Sekunde): ein Spasmus, die Eigenaktivität des Patienten oder ein Stoß an der Manschette ist ein Moment, für das das Modell keinen Term hat; ein Fenster ohne sie anpassen oder mit entspanntem Patienten neu aufzeichnen</translation>
    </message>
    <message>
        <source>the damping grows with speed: above %1 deg/s the knee resists %2 N m s/rad more than the fit&apos;s B = %3 N m s/rad. A stretch reflex (spasticity) or the patient resisting fast motion does this; B then holds it, which is what the controller meets at these speeds but not the passive knee</source>
        <translation>die Dämpfung wächst mit der Geschwindigkeit: über %1 °/s widersteht das Knie %2 N m s/rad mehr als das B = %3 N m s/rad der Anpassung. Ein Dehnungsreflex (Spastik) oder ein Patient, der schneller Bewegung widersteht, bewirkt das; B enthält es dann, was der Regler bei diesen Geschwindigkeiten antrifft, aber nicht das passive Knie</translation>
    </message>
    <message>
        <source>only %1 s of motion were used: a recording of 40 s or more gives tighter intervals</source>
        <translation>nur %1 s Bewegung wurden verwendet: eine Aufzeichnung von 40 s oder mehr gibt engere Intervalle</translation>
    </message>
    <message>
        <source>%1 outside the window</source>
        <translation>%1 außerhalb des Fensters</translation>
    </message>
    <message>
        <source>%1 start-up</source>
        <translation>%1 Anlaufphase</translation>
    </message>
    <message>
        <source>%1 filter edge</source>
        <translation>%1 Filterrand</translation>
    </message>
    <message>
        <source>%1 at a mechanical stop</source>
        <translation>%1 am mechanischen Anschlag</translation>
    </message>
    <message>
        <source>%1 drive saturated</source>
        <translation>%1 Antrieb gesättigt</translation>
    </message>
    <message>
        <source>%1 too slow (static friction)</source>
        <translation>%1 zu langsam (Haftreibung)</translation>
    </message>
    <message>
        <source>the base profile derives %1 (no value of its own): give a range, or a value in the profile</source>
        <translation>das Ausgangsprofil leitet %1 ab (kein eigener Wert): einen Bereich angeben oder einen Wert im Profil</translation>
    </message>
    <message>
        <source>the nominal value of %1 is 0: a percentage of it is 0; give a range</source>
        <translation>der Nennwert von %1 ist 0: ein Prozentsatz davon ist 0; einen Bereich angeben</translation>
    </message>
    <message>
        <source>%1 would span %2 to %3, but it %4 (got %5)</source>
        <translation>%1 würde von %2 bis %3 reichen, aber es %4 (Wert %5)</translation>
    </message>
    <message>
        <source>acts only when the patient&apos;s own torque is &quot;%1&quot; (this profile: &quot;%2&quot;)</source>
        <translation>wirkt nur, wenn das Eigenmoment des Patienten „%1“ ist (dieses Profil: „%2“)</translation>
    </message>
    <message>
        <source>needs the base profile&apos;s human_torque.mode &quot;spasm&quot; (got &quot;%1&quot;)</source>
        <translation>braucht im Ausgangsprofil human_torque.mode „spasm“ (ist „%1“)</translation>
    </message>
    <message>
        <source>the base profile lists its spasm onsets (human_torque.spasm_onsets_s): seeds only vary random onsets</source>
        <translation>das Ausgangsprofil nennt seine Spasmus-Zeitpunkte (human_torque.spasm_onsets_s): Zufallswerte verändern nur zufällige Zeitpunkte</translation>
    </message>
</context>
</TS>
