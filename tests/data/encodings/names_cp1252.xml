<?xml version="1.0" encoding="windows-1252"?>
<fuzzy>
  <engine>
    <name>tip</name>
    <rule>if 'Qualité' is 'médiocre' then 'Résultat' is 'faible'</rule>
    <rule>if 'Qualité' is 'élevée' then 'Résultat' is 'énorme'</rule>
  </engine>
  <input name="'Qualité'">
    <range>0 10</range>
    <term name="'médiocre'">triangle -10 0 10</term>
    <term name="'élevée'">triangle 0 10 20</term>
  </input>
  <output name="'Résultat'">
    <range>0 30</range>
    <defuzzifier>centroid</defuzzifier>
    <term name="'faible'">triangle 0 5 10</term>
    <term name="'énorme'">triangle 20 25 30</term>
  </output>
</fuzzy>
