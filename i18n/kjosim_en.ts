<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>ChangeMarks</name>
    <message numerus="yes">
        <source>%n changes</source>
        <translation>
            <numerusform>%n change</numerusform>
            <numerusform>%n changes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n controller change(s) from t = %1 s to %2 s (of %3 in the run, marked in at most %4 groups)</source>
        <translation>
            <numerusform>%n controller change from t = %1 s to %2 s (of %3 in the run, marked in at most %4 groups)</numerusform>
            <numerusform>%n controller changes from t = %1 s to %2 s (of %3 in the run, marked in at most %4 groups)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n pushes</source>
        <translation>
            <numerusform>%n push</numerusform>
            <numerusform>%n pushes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n push(es) from t = %1 s to %2 s (of %3 in the run)</source>
        <translation>
            <numerusform>%n push from t = %1 s to %2 s (of %3 in the run)</numerusform>
            <numerusform>%n pushes from t = %1 s to %2 s (of %3 in the run)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>EditWords</name>
    <message numerus="yes">
        <source>Add a waypoint (%n points)</source>
        <translation>
            <numerusform>Add a waypoint (%n point)</numerusform>
            <numerusform>Add a waypoint (%n points)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Remove a waypoint (%n points)</source>
        <translation>
            <numerusform>Remove a waypoint (%n point)</numerusform>
            <numerusform>Remove a waypoint (%n points)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Move %n waypoints</source>
        <translation>
            <numerusform>Move %n waypoint</numerusform>
            <numerusform>Move %n waypoints</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1, %2 and %n more</source>
        <translation>
            <numerusform>%1, %2 and %n more</numerusform>
            <numerusform>%1, %2 and %n more</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RehearsePanel</name>
    <message numerus="yes">
        <source>Varied for this patient: %n field(s) (%1), and the spasm onsets.</source>
        <translation>
            <numerusform>Varied for this patient: %n field (%1), and the spasm onsets.</numerusform>
            <numerusform>Varied for this patient: %n fields (%1), and the spasm onsets.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Varied for this patient: %n field(s) (%1).</source>
        <translation>
            <numerusform>Varied for this patient: %n field (%1).</numerusform>
            <numerusform>Varied for this patient: %n fields (%1).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ReportContent</name>
    <message numerus="yes">
        <source>%1: %n block(s), %2 in all (min:s%3). In each block&apos;s bar the sets&apos; exercise is solid, the rests pale, the moves grey.</source>
        <translation>
            <numerusform>%1: %n block, %2 in all (min:s%3). In each block&apos;s bar the sets&apos; exercise is solid, the rests pale, the moves grey.</numerusform>
            <numerusform>%1: %n blocks, %2 in all (min:s%3). In each block&apos;s bar the sets&apos; exercise is solid, the rests pale, the moves grey.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n mark(s)</source>
        <translation>
            <numerusform>%n mark</numerusform>
            <numerusform>%n marks</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>… and %n more change(s), from t = %1 s to %2 s (all in the session file, in the appendix). On the charts they are marked in at most %3 groups.</source>
        <translation>
            <numerusform>… and %n more change, from t = %1 s to %2 s (all in the session file, in the appendix). On the charts they are marked in at most %3 groups.</numerusform>
            <numerusform>… and %n more changes, from t = %1 s to %2 s (all in the session file, in the appendix). On the charts they are marked in at most %3 groups.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 … %2 (%n rows)</source>
        <translation>
            <numerusform>%1 … %2 (%n row)</numerusform>
            <numerusform>%1 … %2 (%n rows)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>StudySectionPainter</name>
    <message numerus="yes">
        <source>%n point(s): %1</source>
        <translation>
            <numerusform>%n point: %1</numerusform>
            <numerusform>%n points: %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>SuggestionList</name>
    <message numerus="yes">
        <source>%1 (%n reason(s))</source>
        <comment>verdict level and how many reasons</comment>
        <translation>
            <numerusform>%1 (%n reason)</numerusform>
            <numerusform>%1 (%n reasons)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>TunePanel</name>
    <message numerus="yes">
        <source>Cancelled after %n candidate(s) · %1 runs · %2</source>
        <translation>
            <numerusform>Cancelled after %n candidate · %1 runs · %2</numerusform>
            <numerusform>Cancelled after %n candidates · %1 runs · %2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stopped early (%1) after %n candidate(s) · %2 runs · %3</source>
        <translation>
            <numerusform>Stopped early (%1) after %n candidate · %2 runs · %3</numerusform>
            <numerusform>Stopped early (%1) after %n candidates · %2 runs · %3</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n candidate(s) · %1 runs · %2</source>
        <translation>
            <numerusform>%n candidate · %1 runs · %2</numerusform>
            <numerusform>%n candidates · %1 runs · %2</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>VerdictBanner</name>
    <message numerus="yes">
        <source>%n reason(s)</source>
        <comment>the verdict&apos;s</comment>
        <translation>
            <numerusform>%n reason</numerusform>
            <numerusform>%n reasons</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kjosim::verdict</name>
    <message numerus="yes">
        <source>%n times</source>
        <translation>
            <numerusform>once</numerusform>
            <numerusform>%n times</numerusform>
        </translation>
    </message>
</context>
</TS>
