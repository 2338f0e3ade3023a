<?xml version="1.0"?>
<fuzzy>
  <engine><name>t</name></engine>
  <input name="x">
    <range>0 1</range>
    <term name="low">triangle 0 1</term>
  </input>
</fuzzy>
