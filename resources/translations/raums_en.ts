<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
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
</TS>
