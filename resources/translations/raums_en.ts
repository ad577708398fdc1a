<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>AnalysisController</name>
    <message numerus="yes">
        <source>%n warning(s) in it</source>
        <translation>
            <numerusform>%n warning in it</numerusform>
            <numerusform>%n warnings in it</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ComponentTreeModel</name>
    <message numerus="yes">
        <source>%n joint(s) · %1</source>
        <translation>
            <numerusform>%n joint · %1</numerusform>
            <numerusform>%n joints · %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n object(s)</source>
        <translation>
            <numerusform>%n object</numerusform>
            <numerusform>%n objects</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n load(s)</source>
        <translation>
            <numerusform>%n load</numerusform>
            <numerusform>%n loads</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ComponentTreePanel</name>
    <message numerus="yes">
        <source>Remove link &apos;%1&apos; and %n load(s) on it</source>
        <translation>
            <numerusform>Remove link &apos;%1&apos; and %n load on it</numerusform>
            <numerusform>Remove link &apos;%1&apos; and %n loads on it</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>DriveSizingView</name>
    <message numerus="yes">
        <source>✗ %n check(s) fail:</source>
        <translation>
            <numerusform>✗ %n check fails:</numerusform>
            <numerusform>✗ %n checks fail:</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>DynamicsPanel</name>
    <message numerus="yes">
        <source>Done: %n sample(s) in %1 s</source>
        <translation>
            <numerusform>Done: %n sample in %1 s</numerusform>
            <numerusform>Done: %n samples in %1 s</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled at t = %1 s (%n sample(s) kept)</source>
        <translation>
            <numerusform>Cancelled at t = %1 s (%n sample kept)</numerusform>
            <numerusform>Cancelled at t = %1 s (%n samples kept)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>EnergyView</name>
    <message numerus="yes">
        <source>; %n sample(s) at a joint limit</source>
        <translation>
            <numerusform>; %n sample at a joint limit</numerusform>
            <numerusform>; %n samples at a joint limit</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;%n run(s)&lt;/b&gt; against the reference &lt;b&gt;%1&lt;/b&gt;</source>
        <translation>
            <numerusform>&lt;b&gt;%n run&lt;/b&gt; against the reference &lt;b&gt;%1&lt;/b&gt;</numerusform>
            <numerusform>&lt;b&gt;%n runs&lt;/b&gt; against the reference &lt;b&gt;%1&lt;/b&gt;</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n failed</source>
        <translation>
            <numerusform>%n failed</numerusform>
            <numerusform>%n failed</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>FileController</name>
    <message numerus="yes">
        <source>%n warning(s) (File → Import URDF lists them)</source>
        <translation>
            <numerusform>%n warning (File → Import URDF lists it)</numerusform>
            <numerusform>%n warnings (File → Import URDF lists them)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n pair(s) touching at q = 0 allowed</source>
        <translation>
            <numerusform>%n pair touching at q = 0 allowed</numerusform>
            <numerusform>%n pairs touching at q = 0 allowed</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Imported %1: %n joint(s) up to %2</source>
        <translation>
            <numerusform>Imported %1: %n joint up to %2</numerusform>
            <numerusform>Imported %1: %n joints up to %2</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>InnerWorkingsView</name>
    <message numerus="yes">
        <source>%1 to &lt;b&gt;%2&lt;/b&gt; (largest |τ&lt;sub&gt;LE&lt;/sub&gt; − τ&lt;sub&gt;NE&lt;/sub&gt;|, joint %3 at t = %4 s%5) over all %n sample(s). Mass matrices: max |D&lt;sub&gt;LE&lt;/sub&gt; − D&lt;sub&gt;NE&lt;/sub&gt;| = %6.</source>
        <translation>
            <numerusform>%1 to &lt;b&gt;%2&lt;/b&gt; (largest |τ&lt;sub&gt;LE&lt;/sub&gt; − τ&lt;sub&gt;NE&lt;/sub&gt;|, joint %3 at t = %4 s%5) over all %n sample. Mass matrices: max |D&lt;sub&gt;LE&lt;/sub&gt; − D&lt;sub&gt;NE&lt;/sub&gt;| = %6.</numerusform>
            <numerusform>%1 to &lt;b&gt;%2&lt;/b&gt; (largest |τ&lt;sub&gt;LE&lt;/sub&gt; − τ&lt;sub&gt;NE&lt;/sub&gt;|, joint %3 at t = %4 s%5) over all %n samples. Mass matrices: max |D&lt;sub&gt;LE&lt;/sub&gt; − D&lt;sub&gt;NE&lt;/sub&gt;| = %6.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>(joint %1 at t = %2 s) — %n sample(s), rk4, dt = %3 s, %4.</source>
        <translation>
            <numerusform>(joint %1 at t = %2 s) — %n sample, rk4, dt = %3 s, %4.</numerusform>
            <numerusform>(joint %1 at t = %2 s) — %n samples, rk4, dt = %3 s, %4.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>MatrixView</name>
    <message numerus="yes">
        <source>%n matrices (pick one to see it; Copy takes them all)</source>
        <translation>
            <numerusform>%n matrix (pick one to see it; Copy takes them all)</numerusform>
            <numerusform>%n matrices (pick one to see it; Copy takes them all)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>PropertyEditor</name>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… and %n more</numerusform>
            <numerusform>… and %n more</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n fixed object(s)</source>
        <translation>
            <numerusform>%n fixed object</numerusform>
            <numerusform>%n fixed objects</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n external load(s)</source>
        <translation>
            <numerusform>%n external load</numerusform>
            <numerusform>%n external loads</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 · %n joint(s)</source>
        <translation>
            <numerusform>%1 · %n joint</numerusform>
            <numerusform>%1 · %n joints</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n object(s)</source>
        <translation>
            <numerusform>%n object</numerusform>
            <numerusform>%n objects</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RunHistoryView</name>
    <message numerus="yes">
        <source>%n row(s)</source>
        <translation>
            <numerusform>%n row</numerusform>
            <numerusform>%n rows</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;B − A&lt;/b&gt;: %1 minus %2 — %n sample(s), %3.</source>
        <translation>
            <numerusform>&lt;b&gt;B − A&lt;/b&gt;: %1 minus %2 — %n sample, %3.</numerusform>
            <numerusform>&lt;b&gt;B − A&lt;/b&gt;: %1 minus %2 — %n samples, %3.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RunRecord</name>
    <message numerus="yes">
        <source>%n sample(s)</source>
        <translation>
            <numerusform>%n sample</numerusform>
            <numerusform>%n samples</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>StatusBar</name>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n error</numerusform>
            <numerusform>%n errors</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n warning</numerusform>
            <numerusform>%n warnings</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Run complete: %n sample(s)</source>
        <translation>
            <numerusform>Run complete: %n sample</numerusform>
            <numerusform>Run complete: %n samples</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Run cancelled: %n sample(s)</source>
        <translation>
            <numerusform>Run cancelled: %n sample</numerusform>
            <numerusform>Run cancelled: %n samples</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Run stopped on contact: %n sample(s)</source>
        <translation>
            <numerusform>Run stopped on contact: %n sample</numerusform>
            <numerusform>Run stopped on contact: %n samples</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Run failed: %n sample(s)</source>
        <translation>
            <numerusform>Run failed: %n sample</numerusform>
            <numerusform>Run failed: %n samples</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Run finished: %n sample(s)</source>
        <translation>
            <numerusform>Run finished: %n sample</numerusform>
            <numerusform>Run finished: %n samples</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Run %1: %n sample(s)</source>
        <translation>
            <numerusform>Run %1: %n sample</numerusform>
            <numerusform>Run %1: %n samples</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>StudyPanel</name>
    <message numerus="yes">
        <source>Running %n variants on %1…</source>
        <translation>
            <numerusform>Running %n variant on %1…</numerusform>
            <numerusform>Running %n variants on %1…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Done: %n variants (%1 ok, %2 failed) in %3 s</source>
        <translation>
            <numerusform>Done: %n variant (%1 ok, %2 failed) in %3 s</numerusform>
            <numerusform>Done: %n variants (%1 ok, %2 failed) in %3 s</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The choice settled after %n rounds.</source>
        <translation>
            <numerusform>The choice settled after %n round.</numerusform>
            <numerusform>The choice settled after %n rounds.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The choice did not settle in %n rounds.</source>
        <translation>
            <numerusform>The choice did not settle in %n round.</numerusform>
            <numerusform>The choice did not settle in %n rounds.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Applied the drive choice (%n changes; Undo takes it back).</source>
        <translation>
            <numerusform>Applied the drive choice (%n change; Undo takes it back).</numerusform>
            <numerusform>Applied the drive choice (%n changes; Undo takes it back).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>UrdfImportDialog</name>
    <message numerus="yes">
        <source>%n joint(s)</source>
        <translation>
            <numerusform>%n joint</numerusform>
            <numerusform>%n joints</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n base object(s)</source>
        <translation>
            <numerusform>%n base object</numerusform>
            <numerusform>%n base objects</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n mesh shape(s)</source>
        <translation>
            <numerusform>%n mesh shape</numerusform>
            <numerusform>%n mesh shapes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n warning</numerusform>
            <numerusform>%n warnings</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 — %n mesh file(s) not found: add the package folder</source>
        <translation>
            <numerusform>%1 — %n mesh file not found: add the package folder</numerusform>
            <numerusform>%1 — %n mesh files not found: add the package folder</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 — %n joint(s)</source>
        <translation>
            <numerusform>%1 — %n joint</numerusform>
            <numerusform>%1 — %n joints</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 — %n joint(s) (not a leaf)</source>
        <translation>
            <numerusform>%1 — %n joint (not a leaf)</numerusform>
            <numerusform>%1 — %n joints (not a leaf)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Viewport3D</name>
    <message numerus="yes">
        <source>Reading %n mesh file(s)…</source>
        <translation>
            <numerusform>Reading %n mesh file…</numerusform>
            <numerusform>Reading %n mesh files…</numerusform>
        </translation>
    </message>
</context>
</TS>
