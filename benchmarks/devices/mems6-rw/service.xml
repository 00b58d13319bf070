<?xml version="1.0" encoding="UTF-8"?>
<!-- A MEMS IMU (a benchmark device, not an example): three accelerometers and three
     gyros on a triad turned 30 deg about body z, the third accelerometer mounted
     upside down; datasheet noise and bias instability 10x the precision examples',
     a short plan: two rates each way on seven lines, long dwells. -->
<service-file xmlns="urn:strapcal:service:1" format="1">
  <device id="mems6" type="MEMS inertial measurement unit" model="MEMS-6" serial="A17">
    <description>x' = (cos 30, sin 30, 0), y' = (-sin 30, cos 30, 0); A3 senses -z, G3 senses +z.</description>
    <channel id="A1" kind="accelerometer">
      <description>MEMS accelerometer 1, along x'</description>
      <alpha-x unit="deg">180</alpha-x>
      <alpha-z unit="deg">30</alpha-z>
      <scale unit="m/s^2">2e-4</scale>
      <noise-density unit="m/s^2/sqrt(Hz)">2e-4</noise-density>
      <bias-instability unit="ug">50</bias-instability>
      <tolerance parameter="mu" unit="m/s^2">0.5</tolerance>
      <tolerance parameter="beta" unit="ppm">20000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">2</tolerance>
      <tolerance parameter="alpha_z" unit="deg">2</tolerance>
    </channel>
    <channel id="A2" kind="accelerometer">
      <description>MEMS accelerometer 2, along y'</description>
      <alpha-x unit="deg">180</alpha-x>
      <alpha-z unit="deg">120</alpha-z>
      <scale unit="m/s^2">2e-4</scale>
      <noise-density unit="m/s^2/sqrt(Hz)">2e-4</noise-density>
      <bias-instability unit="ug">50</bias-instability>
      <tolerance parameter="mu" unit="m/s^2">0.5</tolerance>
      <tolerance parameter="beta" unit="ppm">20000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">2</tolerance>
      <tolerance parameter="alpha_z" unit="deg">2</tolerance>
    </channel>
    <channel id="A3" kind="accelerometer">
      <description>MEMS accelerometer 3, along -z</description>
      <alpha-x unit="deg">270</alpha-x>
      <alpha-z unit="deg">90</alpha-z>
      <scale unit="m/s^2">2e-4</scale>
      <noise-density unit="m/s^2/sqrt(Hz)">2e-4</noise-density>
      <bias-instability unit="ug">50</bias-instability>
      <tolerance parameter="mu" unit="m/s^2">0.5</tolerance>
      <tolerance parameter="beta" unit="ppm">20000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">2</tolerance>
      <tolerance parameter="alpha_z" unit="deg">2</tolerance>
    </channel>
    <channel id="G1" kind="gyro">
      <description>MEMS gyro 1, along x'</description>
      <alpha-x unit="deg">180</alpha-x>
      <alpha-z unit="deg">30</alpha-z>
      <scale unit="rad/s">2e-5</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-5</noise-density>
      <bias-instability unit="deg/h">0.5</bias-instability>
      <tolerance parameter="mu" unit="deg/h">200</tolerance>
      <tolerance parameter="beta" unit="ppm">20000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">2</tolerance>
      <tolerance parameter="alpha_z" unit="deg">2</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">100</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">100</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">100</tolerance>
    </channel>
    <channel id="G2" kind="gyro">
      <description>MEMS gyro 2, along y'</description>
      <alpha-x unit="deg">180</alpha-x>
      <alpha-z unit="deg">120</alpha-z>
      <scale unit="rad/s">2e-5</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-5</noise-density>
      <bias-instability unit="deg/h">0.5</bias-instability>
      <tolerance parameter="mu" unit="deg/h">200</tolerance>
      <tolerance parameter="beta" unit="ppm">20000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">2</tolerance>
      <tolerance parameter="alpha_z" unit="deg">2</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">100</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">100</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">100</tolerance>
    </channel>
    <channel id="G3" kind="gyro">
      <description>MEMS gyro 3, along z</description>
      <alpha-x unit="deg">90</alpha-x>
      <alpha-z unit="deg">90</alpha-z>
      <scale unit="rad/s">2e-5</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-5</noise-density>
      <bias-instability unit="deg/h">0.5</bias-instability>
      <tolerance parameter="mu" unit="deg/h">200</tolerance>
      <tolerance parameter="beta" unit="ppm">20000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">2</tolerance>
      <tolerance parameter="alpha_z" unit="deg">2</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">100</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">100</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">100</tolerance>
    </channel>
  </device>

  <interface>
    <sample-rate unit="Hz">100</sample-rate>
    <layout>
      <file-per-position pattern="mems6_{index:03d}.csv"/>
    </layout>
    <text delimiter="," header-lines="1">
      <column name="t_s" type="float64" role="timestamp" unit="s"/>
      <column name="acc1" type="int32" role="reading" channel="A1"/>
      <column name="acc2" type="int32" role="reading" channel="A2"/>
      <column name="acc3" type="int32" role="reading" channel="A3"/>
      <column name="gyr1" type="int32" role="reading" channel="G1"/>
      <column name="gyr2" type="int32" role="reading" channel="G2"/>
      <column name="gyr3" type="int32" role="reading" channel="G3"/>
    </text>
    <quality max-bad-checksum-fraction="0.01" max-counter-gaps="10"
             max-nonfinite-fraction="0.001" min-samples-kept-fraction="0.95"/>
  </interface>

  <stand name="single-axis rate table with a cube fixture">
    <latitude unit="deg">59.9343</latitude>
    <g unit="m/s^2">9.81920</g>
    <earth-rate unit="rad/s">7.292115e-5</earth-rate>
    <lever-arm unit="mm">0 0 0</lever-arm>
    <kinematics gravity-convention="gravity">
      <rotation axis="x" angle="O"/>
      <rotation axis="y" angle="M"/>
      <rotation axis="x" angle="I"/>
    </kinematics>
    <accuracy>
      <g unit="m/s^2">1e-4</g>
      <earth-rate unit="rad/s">1e-10</earth-rate>
      <rate unit="1">2e-5</rate>
      <latitude unit="arcsec">5</latitude>
      <psi-i unit="arcsec">20</psi-i>
      <psi-m unit="arcsec">20</psi-m>
      <psi-o unit="arcsec">20</psi-o>
      <chi unit="1">5e-6</chi>
    </accuracy>
  </stand>

  <plan>
    <settle-time unit="s">2</settle-time>
    <!-- S01-S24: six faces at four headings (the canonical statics), long dwells -->
    <static-grid directions="+x -x +y -y +z -z">
      <headings unit="deg">0 90 180 270</headings>
      <dwell unit="s">30</dwell>
    </static-grid>
    <!-- faces, edges and a corner up (7 lines), two rates each way, two turns -->
    <dynamic-grid directions="+x -x +y -y +z -z +x+y +x+z +y+z +x+y+z" revolutions="2">
      <rates unit="deg/s">30 -30 90 -90</rates>
    </dynamic-grid>
  </plan>

  <model gauss-newton-steps="3" residual-flag-sigma="5" cv-folds="0">
    <averaging-time unit="s">30</averaging-time>
    <channel-model channels="A1 A2 A3" degree="auto" max-degree="2" nonlinear="w"/>
    <channel-model channels="G1 G2 G3" degree="auto" max-degree="2" nonlinear="w"/>
  </model>

  <protocol language="en">
    <operator>Benchmark operator</operator>
    <organisation>strapcal benchmark device</organisation>
  </protocol>
</service-file>
