<?xml version="1.0" encoding="windows-1251"?>
<fuzzy>
  <engine>
    <name>tip</name>
    <rule>if 'Скорость' is 'низкая' then 'Тяга' is 'малая'</rule>
    <rule>if 'Скорость' is 'высокая' then 'Тяга' is 'большая'</rule>
  </engine>
  <input name="'Скорость'">
    <range>0 10</range>
    <term name="'низкая'">triangle -10 0 10</term>
    <term name="'высокая'">triangle 0 10 20</term>
  </input>
  <output name="'Тяга'">
    <range>0 30</range>
    <defuzzifier>centroid</defuzzifier>
    <term name="'малая'">triangle 0 5 10</term>
    <term name="'большая'">triangle 20 25 30</term>
  </output>
</fuzzy>
