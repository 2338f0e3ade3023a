<?xml version="1.0" encoding="UTF-8"?>
<!-- The engine of all_keys.ini. -->
<fuzzy>
  <engine>
    <name>all_keys</name>
    <conjunction>product</conjunction>
    <disjunction>probabilistic_sum</disjunction>
    <implication>product</implication>
    <aggregation>bounded_sum</aggregation>
    <out_of_range>extrapolate</out_of_range>
    <integration>fuzzylite</integration>
    <resolution>200</resolution>
    <sugeno>locations</sugeno>
    <conclusion_hedges>degree</conclusion_hedges>
  </engine>
  <input name="x">
    <range>-1 1</range>
    <out_of_range>error</out_of_range>
    <term name="low">triangle -1 -1 1</term>
    <term name="high">triangle -1 1 1</term>
  </input>
  <input name="w">
    <range>0 10</range>
    <term name="small">ramp 10 0</term>
    <term name="big">ramp 0 10</term>
  </input>
  <output name="y">
    <range>0 1</range>
    <defuzzifier>centroid</defuzzifier>
    <default>nan</default>
    <aggregation>maximum</aggregation>
    <resolution>500</resolution>
    <lock_previous>true</lock_previous>
    <lock_range>TRUE</lock_range>
    <term name="small">triangle 0 0 1</term>
    <term name="big">triangle 0 1 1</term>
  </output>
  <output name="z">
    <range>-10 10</range>
    <defuzzifier>weighted_average</defuzzifier>
    <default>-0.125</default>
    <term name="lin">linear 2 -0.5 1/3</term>
    <term name="one">constant 1</term>
    <term name="two">singleton 2</term>
    <term name="f">function x + 2 * w</term>
  </output>
  <block name="coarse">
    <conjunction>minimum</conjunction>
    <disjunction>maximum</disjunction>
    <implication>minimum</implication>
    <rules>all_keys_coarse.rules</rules>
    <rule>if x is high and w is big then y is big and z is two with 0.25</rule>
  </block>
  <block>
    <rule>if x is low or w is small then z is f</rule>
  </block>
</fuzzy>
