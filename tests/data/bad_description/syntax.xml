<?xml version="1.0"?>
<fuzzy>
  <engine>
    <name>bad</name>
    <rules>ok.rules</rules>
  </engine>
  <input name="x">
    <range 0 1</range>
  </input>
</fuzzy>
