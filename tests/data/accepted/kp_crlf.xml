<?xml version="1.0" encoding="UTF-8"?>
<!-- The K_P engine of rules/paper/kp.ini, in the XML layout of docs/engine-files.md. -->
<fuzzy>
  <engine>
    <name>kp</name>
    <conjunction>min</conjunction>
    <disjunction>max</disjunction>
    <implication>min</implication>
    <aggregation>max</aggregation>
    <out_of_range>clamp</out_of_range>
    <rules>../../../rules/paper/kp.rules</rules>
  </engine>
  <input name="e">
    <range>-1 1</range>
    <term name="NB">triangle -1.5 -1 -0.5</term>
    <term name="NS">triangle -1 -0.5 0</term>
    <term name="Z">triangle -0.5 0 0.5</term>
    <term name="PS">triangle 0 0.5 1</term>
    <term name="PB">triangle 0.5 1 1.5</term>
  </input>
  <input name="de">
    <range>-1 1</range>
    <term name="NB">triangle -1.5 -1 -0.5</term>
    <term name="NS">triangle -1 -0.5 0</term>
    <term name="Z">triangle -0.5 0 0.5</term>
    <term name="PS">triangle 0 0.5 1</term>
    <term name="PB">triangle 0.5 1 1.5</term>
  </input>
  <output name="kp">
    <range>0 1</range>
    <defuzzifier>centroid</defuzzifier>
    <default>2/3</default>
    <term name="ZE">triangle -1/3 0 1/3</term>
    <term name="PS">triangle 0 1/3 2/3</term>
    <term name="PM">triangle 1/3 2/3 1</term>
    <term name="PL">triangle 2/3 1 4/3</term>
  </output>
</fuzzy>
