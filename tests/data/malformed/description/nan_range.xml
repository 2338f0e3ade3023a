<?xml version="1.0"?>
<fuzzy>
  <engine><name>t</name></engine>
  <input name="x">
    <range>nan 1</range>
  </input>
</fuzzy>
