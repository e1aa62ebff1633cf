<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.dextra.Studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Dextra Studio</name>
  <summary>Design and control the Dextra tendon-driven robotic hand</summary>
  <description>
    <p>
      Dextra Studio designs the lever and pulley actuation of a tendon-driven robotic hand with
      the simulation-optimisation framework of the Dextra paper (IEEE RO-MAN 2024), connects to the
      hand's two serial bus servos to jog, calibrate, log and measure it, and runs the
      rock-paper-scissors demonstrator.
    </p>
    <p>A simulated hand is built in, so everything works without hardware.</p>
  </description>
  <launchable type="desktop-id">org.dextra.Studio.desktop</launchable>
  <url type="homepage">https://sensorsini.github.io/dextra-robot-hand</url>
  <developer_name>The Dextra Studio developers</developer_name>
  <content_rating type="oars-1.1"/>
  <provides>
    <binary>dextra-studio</binary>
    <binary>dextra-cli</binary>
  </provides>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
</component>
