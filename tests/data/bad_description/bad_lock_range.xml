<?xml version="1.0" encoding="UTF-8"?>
<!-- lock_range is true or false -->
<fuzzy>
  <engine><name>bad</name><rules>ok.rules</rules></engine>
  <input name="x"><range>0 1</range><term name="low">triangle 0 0 1</term><term name="high">triangle 0 1 1</term></input>
  <output name="y">
    <range>0 1</range>
    <lock_range>on</lock_range>
    <term name="small">triangle 0 0 1</term>
    <term name="big">triangle 0 1 1</term>
  </output>
</fuzzy>
