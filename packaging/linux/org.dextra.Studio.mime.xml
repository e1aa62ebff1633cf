<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-dextra-design+json">
    <comment>Dextra hand design</comment>
    <comment xml:lang="de">Dextra-Handentwurf</comment>
    <comment xml:lang="zh_CN">Dextra 机械手设计</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.dextra.json"/>
    <magic priority="60">
      <match type="string" value="&quot;dextra-design&quot;" offset="0:256"/>
    </magic>
    <icon name="org.dextra.Studio"/>
  </mime-type>
</mime-info>
