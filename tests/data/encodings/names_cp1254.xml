<?xml version="1.0" encoding="windows-1254"?>
<fuzzy>
  <engine>
    <name>tip</name>
    <rule>if 'Sıcaklık' is 'Düşük' then 'Hız' is 'yavaş'</rule>
    <rule>if 'Sıcaklık' is 'Yüksek' then 'Hız' is 'hızlı'</rule>
  </engine>
  <input name="'Sıcaklık'">
    <range>0 10</range>
    <term name="'Düşük'">triangle -10 0 10</term>
    <term name="'Yüksek'">triangle 0 10 20</term>
  </input>
  <output name="'Hız'">
    <range>0 30</range>
    <defuzzifier>centroid</defuzzifier>
    <term name="'yavaş'">triangle 0 5 10</term>
    <term name="'hızlı'">triangle 20 25 30</term>
  </output>
</fuzzy>
