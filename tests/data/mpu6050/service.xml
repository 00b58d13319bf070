<?xml version="1.0" encoding="UTF-8"?>
<service-file xmlns="urn:strapcal:service:1" format="1">
  <device id="mpu6050" type="consumer MEMS IMU" model="MPU-6050" serial="tomisuarez2-example">
    <channel id="AX" kind="accelerometer"><alpha-x unit="deg">0</alpha-x><alpha-z unit="deg">0</alpha-z>
      <scale unit="m/s^2">0.000598550415</scale><noise-density unit="ug/sqrt(Hz)">400</noise-density></channel>
    <channel id="AY" kind="accelerometer"><alpha-x unit="deg">180</alpha-x><alpha-z unit="deg">90</alpha-z>
      <scale unit="m/s^2">0.000598550415</scale><noise-density unit="ug/sqrt(Hz)">400</noise-density></channel>
    <channel id="AZ" kind="accelerometer"><alpha-x unit="deg">90</alpha-x><alpha-z unit="deg">90</alpha-z>
      <scale unit="m/s^2">0.000598550415</scale><noise-density unit="ug/sqrt(Hz)">400</noise-density></channel>
    <channel id="GX" kind="gyro"><alpha-x unit="deg">0</alpha-x><alpha-z unit="deg">0</alpha-z>
      <scale unit="deg/s">0.00763358778</scale><noise-density unit="rad/s/sqrt(Hz)">0.0001</noise-density></channel>
    <channel id="GY" kind="gyro"><alpha-x unit="deg">180</alpha-x><alpha-z unit="deg">90</alpha-z>
      <scale unit="deg/s">0.00763358778</scale><noise-density unit="rad/s/sqrt(Hz)">0.0001</noise-density></channel>
    <channel id="GZ" kind="gyro"><alpha-x unit="deg">90</alpha-x><alpha-z unit="deg">90</alpha-z>
      <scale unit="deg/s">0.00763358778</scale><noise-density unit="rad/s/sqrt(Hz)">0.0001</noise-density></channel>
  </device>
  <interface>
    <sample-rate unit="Hz">100</sample-rate>
    <layout><file-per-position pattern="pos{index:03d}.csv"/></layout>
    <text delimiter="," header-lines="5">
      <column name="ax" type="int32" role="reading" channel="AX"/>
      <column name="ay" type="int32" role="reading" channel="AY"/>
      <column name="az" type="int32" role="reading" channel="AZ"/>
      <column name="gx" type="int32" role="reading" channel="GX"/>
      <column name="gy" type="int32" role="reading" channel="GY"/>
      <column name="gz" type="int32" role="reading" channel="GZ"/>
    </text>
  </interface>
  <stand name="hand">
    <g unit="m/s^2">9.80665</g>
    <earth-rate unit="rad/s">0</earth-rate>
    <kinematics gravity-convention="specific-force">
      <rotation axis="x" angle="O"/><rotation axis="y" angle="M"/><rotation axis="x" angle="I"/>
    </kinematics>
  </stand>
  <plan>
    <position kind="static" name="S1" direction="+z"><dwell unit="s">37.5</dwell></position>
    <position kind="rotation" name="F1" direction="+x"><total-angle unit="deg">180</total-angle><dwell unit="s">4.33</dwell></position>
    <position kind="static" name="S2" direction="-z"><dwell unit="s">2.3</dwell></position>
    <position kind="static" name="S3" direction="-x"><dwell unit="s">3.25</dwell></position>
    <position kind="rotation" name="F2" direction="+y"><total-angle unit="deg">180</total-angle><dwell unit="s">3.86</dwell></position>
    <position kind="static" name="S4" direction="+x"><dwell unit="s">3.55</dwell></position>
    <position kind="static" name="S5" direction="-y"><dwell unit="s">4.49</dwell></position>
    <position kind="rotation" name="F3" direction="+z"><total-angle unit="deg">180</total-angle><dwell unit="s">3.84</dwell></position>
    <position kind="static" name="S6" direction="+y"><dwell unit="s">2.94</dwell></position>
    <position kind="static" name="S7" direction="+y+z"><dwell unit="s">4.33</dwell></position>
    <position kind="static" name="S8" direction="-y+z"><dwell unit="s">4.25</dwell></position>
    <position kind="static" name="S9" direction="-x+z"><dwell unit="s">3.15</dwell></position>
    <position kind="static" name="S10" direction="+x+z"><dwell unit="s">7.24</dwell></position>
  </plan>
  <model><averaging-time unit="s">1</averaging-time></model>
</service-file>
