<?xml version="1.0" encoding="windows-1250"?>
<fuzzy>
  <engine>
    <name>tip</name>
    <rule>if 'Obsługa' is 'słaba' then 'Napiwek' is 'mały'</rule>
    <rule>if 'Obsługa' is 'dobra' then 'Napiwek' is 'duży'</rule>
  </engine>
  <input name="'Obsługa'">
    <range>0 10</range>
    <term name="'słaba'">triangle -10 0 10</term>
    <term name="'dobra'">triangle 0 10 20</term>
  </input>
  <output name="'Napiwek'">
    <range>0 30</range>
    <defuzzifier>centroid</defuzzifier>
    <term name="'mały'">triangle 0 5 10</term>
    <term name="'duży'">triangle 20 25 30</term>
  </output>
</fuzzy>
