<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.parkmap.studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>parkmap studio</name>
  <summary>Map car parks from a 2D laser scanner</summary>
  <description>
    <p>
      The parkmap tools find parked vehicles in the scans of a 2D laser scanner (a SICK LMS),
      use them as landmarks in FastSLAM together with odometry, and merge everything into a
      map of vehicle poses, following Tay, Pradalier and Laugier (FSR 2005).
    </p>
    <p>
      The studio shows the pipeline live, from a scanner on a serial port or from a
      recorded log: the scan, its segments, the pose histogram, the accepted and rejected
      vehicle hypotheses, the particles and the merged map. Every threshold can be tuned with
      sliders while the data plays. The parkmap command-line tool runs the same pipeline in
      batch, simulates car parks and exports maps as JSON, CSV, SVG, PNG and GeoJSON.
    </p>
  </description>
  <launchable type="desktop-id">io.github.parkmap.studio.desktop</launchable>
  <provides>
    <binary>parkmap-studio</binary>
    <binary>parkmap</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <keywords>
    <keyword>lidar</keyword>
    <keyword>SLAM</keyword>
    <keyword>parking</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-12">
      <description>
        <p>First release: vehicle detection, FastSLAM, map merging, the studio and the CLI.</p>
      </description>
    </release>
  </releases>
</component>
