<?xml version="1.0"?>
<fuzzy>
  <engine>
    <name>t</name>
    <rule>if x is hihg then y is small</rule>
  </engine>
  <input name="x">
    <range>0 1</range>
    <term name="high">triangle 0 1 1</term>
  </input>
  <output name="y">
    <range>0 1</range>
    <term name="small">triangle 0 0 1</term>
  </output>
</fuzzy>
