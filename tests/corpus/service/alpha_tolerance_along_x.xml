<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: no paper angles -->
<service-file xmlns="urn:strapcal:service:1" format="1">
  <device id="mini" type="test unit" model="M-1" serial="0001">
    <channel id="A1" kind="accelerometer" reading="lsb">
      <alpha-x unit="deg">0</alpha-x>
      <alpha-z unit="deg">0</alpha-z>
      <scale unit="m/s^2">1e-4</scale>
      <noise-density unit="ug/sqrt(Hz)">20</noise-density>
      <tolerance parameter="alpha_x" unit="deg">0.1</tolerance>
    </channel>
    <channel id="G1" kind="gyro">
      <alpha-x unit="deg">90</alpha-x>
      <alpha-z unit="deg">90</alpha-z>
      <scale unit="rad/s">1e-6</scale>
      <noise-density unit="deg/sqrt(h)">0.001</noise-density>
    </channel>
  </device>
  <interface>
    <sample-rate unit="Hz">10</sample-rate>
    <layout><file-per-position pattern="pos{index:03d}.csv"/></layout>
    <text delimiter=",">
      <column name="t" type="float64" role="timestamp" unit="s"/>
      <column name="a1" type="int32" role="reading" channel="A1"/>
      <column name="g1" type="int32" role="reading" channel="G1"/>
    </text>
  </interface>
  <stand name="table">
    <latitude unit="deg">55.7558</latitude>
    <g unit="m/s^2">9.81552</g>
    <earth-rate unit="rad/s">7.292115e-5</earth-rate>
  </stand>
  <plan>
    <static-grid directions="+x -x +y -y +z -z">
      <headings unit="deg">0 90 180 270</headings>
      <dwell unit="s">10</dwell>
    </static-grid>
    <dynamic-grid directions="+x +y +z">
      <rates unit="deg/s">30 -30</rates>
    </dynamic-grid>
  </plan>
  <model>
    <averaging-time unit="s">10</averaging-time>
    <channel-model channels="G1" degree="1" nonlinear="w"/>
  </model>
</service-file>
