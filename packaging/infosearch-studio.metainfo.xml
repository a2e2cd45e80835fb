<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>infosearch-studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Informed Search Studio</name>
  <summary>Sample-efficient robot skill learning in movement-parameter space</summary>
  <description>
    <p>
      Informed Search Studio teaches a robot, or a MuJoCo simulation of one, a skill by trial and error and
      shows it learning live. Gaussian-process task models over a discretised movement-parameter grid, a
      penalisation function that learns where trials fail, and the models' uncertainty choose each next trial
      (Informed Search, Rakicevic and Kormushev, Autonomous Robots 2019).
    </p>
    <p>
      The package also ships infosearch-cli, a headless command line for training, evaluation, export and
      rendering, and the 2-link and 5-link MuJoCo reacher environments.
    </p>
  </description>
  <launchable type="desktop-id">infosearch-studio.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Education</category>
    <category>Robotics</category>
  </categories>
  <provides>
    <binary>infosearch</binary>
    <binary>infosearch-cli</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
</component>
