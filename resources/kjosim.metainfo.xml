<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.example.kjosim</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>KJO Sim</name>
  <summary>Simulate a powered knee orthosis and its sliding-mode controller</summary>
  <description>
    <p>
      KJO Sim simulates a powered knee-joint orthosis (a knee rehabilitation exoskeleton) under
      the fast finite-time fractional-order adaptive sliding-mode controller (FFOASMC) and its
      integer-order baselines. It is for therapists and rehabilitation engineers who want to see
      what a controller does with a given patient and exercise before it touches a knee.
    </p>
    <p>
      Pick a patient profile, design a knee trajectory within 0 to 120 degrees, and watch the
      knee angle, sliding surface, adaptive estimates and motor current; every run gets a verdict
      against the patient's clinical limits. The same engine runs from the command line
      (kjosim-cli) for scripts and population studies.
    </p>
  </description>
  <launchable type="desktop-id">kjosim.desktop</launchable>
  <provides>
    <binary>kjosim</binary>
    <binary>kjosim-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
  </categories>
  <keywords>
    <keyword>knee</keyword>
    <keyword>orthosis</keyword>
    <keyword>exoskeleton</keyword>
    <keyword>rehabilitation</keyword>
    <keyword>sliding mode</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15">
      <description>
        <p>First installable release: Debian package, man pages, desktop entry and icons.</p>
      </description>
    </release>
  </releases>
</component>
