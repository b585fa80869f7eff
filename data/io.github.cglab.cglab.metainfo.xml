<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: how software centres list cglab. -->
<component type="desktop-application">
  <id>io.github.cglab.cglab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>cglab</name>
  <summary>A computer graphics laboratory, drawn pixel by pixel</summary>
  <description>
    <p>
      cglab carries out the eight experiments of a university computer
      graphics lab course with the classic algorithms written out by hand and
      drawn pixel by pixel: OpenGL-style primitives, DDA and Bresenham lines,
      midpoint circles, flood, boundary and scan-line fills, Cohen-Sutherland,
      Liang-Barsky and Sutherland-Hodgman clipping, 2D transformations as 3x3
      matrices, Bezier curves and fractals, and animation.
    </p>
    <p>
      Everything done in the window can be recorded and replayed without a
      display, and saved as PNG for a lab journal or a slide.
    </p>
  </description>
  <launchable type="desktop-id">cglab.desktop</launchable>
  <url type="homepage">https://github.com/cglab/cglab</url>
  <url type="bugtracker">https://github.com/cglab/cglab/issues</url>
  <developer_name>The cglab authors</developer_name>
  <categories>
    <category>Education</category>
    <category>Science</category>
  </categories>
  <keywords>
    <keyword>graphics</keyword>
    <keyword>bresenham</keyword>
    <keyword>clipping</keyword>
    <keyword>bezier</keyword>
  </keywords>
  <screenshots>
    <screenshot type="default">
      <caption>Bresenham and DDA lines in every octant</caption>
      <image>https://raw.githubusercontent.com/cglab/cglab/main/doc/screenshots/lines.png</image>
    </screenshot>
    <screenshot>
      <caption>Flood, boundary and scan-line polygon fills</caption>
      <image>https://raw.githubusercontent.com/cglab/cglab/main/doc/screenshots/fill.png</image>
    </screenshot>
    <screenshot>
      <caption>Clipping against a window, mapped to a viewport</caption>
      <image>https://raw.githubusercontent.com/cglab/cglab/main/doc/screenshots/clipping.png</image>
    </screenshot>
    <screenshot>
      <caption>Bezier curves, the Koch snowflake, terrain and a fern</caption>
      <image>https://raw.githubusercontent.com/cglab/cglab/main/doc/screenshots/curves.png</image>
    </screenshot>
  </screenshots>
  <content_rating type="oars-1.1"/>
  <provides>
    <binary>cglab</binary>
  </provides>
  <releases>
    <release version="0.2.0" type="development" date="2026-12-24">
      <description>
        <p>Trace tables, stepping in every lab, graphics.h for students' programs, cglab --check, the OpenGL pipeline in the Primitives lab, HiDPI screens, and builds for i386, clang and every library variant.</p>
      </description>
    </release>
    <release version="0.1.0" type="development" date="2026-12-13">
      <description>
        <p>The first release: all eight labs, the X11 frontend with MIT-SHM, headless replay, a man page and a desktop entry.</p>
      </description>
    </release>
  </releases>
</component>
