<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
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
</context>
</TS>
