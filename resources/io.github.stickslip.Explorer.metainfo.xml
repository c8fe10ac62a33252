<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.stickslip.Explorer</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>Stick-slip explorer</name>
  <summary>See how friction models make a PID-controlled servo settle or hunt</summary>
  <description>
    <p>
      An interactive explorer of the paper "A Property of Stick-Slip Friction Models which
      Promotes Limit Cycle Generation": a mass with stick-slip friction (Karnopp's model with
      Coulomb, stiction and exponential slip laws, each with viscous damping) under PD or PID
      position control.
    </p>
    <p>
      Drag the integral gain and watch the orbit go from settling to hunting, click into a phase
      plane to launch trajectories, and read the limit cycle's amplitude off the iteration map's
      fixed point as it moves. For the classroom:
    </p>
    <ul>
      <li>the paper's Tables 3 to 5 recomputed beside the published values</li>
      <li>the Karnopp band of the paper and the ideal stick-slip model side by side</li>
      <li>phase planes, a 3-D view, time series, the friction law, the iteration map with its cobweb</li>
      <li>the mechanism and the control loop animated from the same run</li>
      <li>a presentation mode for the projector that hides the answer until it is revealed</li>
      <li>lessons with a question, what to change and the answer</li>
      <li>every view exported to PNG, SVG or PDF, also headless from the command line</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.stickslip.Explorer.desktop</launchable>
  <provides>
    <binary>stickslip-explorer</binary>
    <binary>stickslip</binary>
  </provides>
  <categories>
    <category>Education</category>
    <category>Science</category>
    <category>Physics</category>
  </categories>
  <keywords>
    <keyword>friction</keyword>
    <keyword>stick-slip</keyword>
    <keyword>PID</keyword>
    <keyword>limit cycle</keyword>
    <keyword>phase plane</keyword>
  </keywords>
  <!-- The images are resources/screenshots/*.png (scripts/screenshots.sh), published under this address. -->
  <screenshots>
    <screenshot type="default">
      <caption>Fig. 6 of the paper: the orbit grows into a limit cycle, the map shows its amplitude</caption>
      <image type="source" width="1600" height="1000">https://stickslip.github.io/explorer/screenshots/presentation.png</image>
    </screenshot>
    <screenshot>
      <caption>Table 4's stiction case in all views, with the parameters and the analysis</caption>
      <image type="source" width="1600" height="1000">https://stickslip.github.io/explorer/screenshots/phase-plane-and-map.png</image>
    </screenshot>
    <screenshot>
      <caption>The iteration map, its fit and the cobweb to the fixed point</caption>
      <image type="source" width="1600" height="1000">https://stickslip.github.io/explorer/screenshots/iteration-map.png</image>
    </screenshot>
  </screenshots>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-16">
      <description>
        <p>First release: the paper's model and tables, the explorer's views, the command line.</p>
      </description>
    </release>
  </releases>
</component>
