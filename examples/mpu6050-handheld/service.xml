<?xml version="1.0" encoding="UTF-8"?>
<!-- A real hand-held session of an MPU-6050 (tomisuarez2/ImuCalibration, MIT: LICENSE):
     a 37.5 s rest with +z up, the faces +z -z -x +x -y +y and four tilted positions, a turn
     of unknown angle by hand between each two. The sections are those `strapcal segment`
     finds in the log; S9 and S10 were tilted by hand, their nominal up direction
     (psi-m, psi-o) is read off the data to 5 deg; the three turns where the gyro saturates are left out of its fit. -->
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
    <layout>
      <sections file="example_data_calibration.csv">
        <range position="S1" first="0" count="3761"/>
        <range position="T1" first="3761" count="416"/>
        <range position="S2" first="4177" count="229"/>
        <range position="T2" first="4406" count="368"/>
        <range position="S3" first="4774" count="306"/>
        <range position="T3" first="5080" count="393"/>
        <range position="S4" first="5473" count="347"/>
        <range position="T4" first="5820" count="238"/>
        <range position="S5" first="6058" count="442"/>
        <range position="T5" first="6500" count="359"/>
        <range position="S6" first="6859" count="335"/>
        <range position="T6" first="7194" count="290"/>
        <range position="S7" first="7484" count="413"/>
        <range position="T7" first="7897" count="286"/>
        <range position="S8" first="8183" count="402"/>
        <range position="T8" first="8585" count="397"/>
        <range position="S9" first="8982" count="323"/>
        <range position="T9" first="9305" count="216"/>
        <range position="S10" first="9521" count="724"/>
      </sections>
    </layout>
    <text delimiter="," header-lines="5">
      <column name="ax" type="int16" role="reading" channel="AX"/>
      <column name="ay" type="int16" role="reading" channel="AY"/>
      <column name="az" type="int16" role="reading" channel="AZ"/>
      <column name="gx" type="int16" role="reading" channel="GX"/>
      <column name="gy" type="int16" role="reading" channel="GY"/>
      <column name="gz" type="int16" role="reading" channel="GZ"/>
    </text>
    <quality max-saturated-fraction="0.05"/>
  </interface>
  <stand name="hand">
    <g unit="m/s^2">9.80665</g>
    <earth-rate unit="rad/s">0</earth-rate>
    <kinematics gravity-convention="specific-force">
      <rotation axis="x" angle="O"/><rotation axis="y" angle="M"/><rotation axis="x" angle="I"/>
    </kinematics>
  </stand>
  <plan kind="hand-held">
    <placement-error unit="deg">2</placement-error>
    <position kind="static" name="S1" direction="+z"><dwell unit="s">37.61</dwell></position>
    <position kind="turn" name="T1"><dwell unit="s">4.16</dwell></position>
    <position kind="static" name="S2" direction="-z"><dwell unit="s">2.29</dwell></position>
    <position kind="turn" name="T2"><dwell unit="s">3.68</dwell></position>
    <position kind="static" name="S3" direction="-x"><dwell unit="s">3.06</dwell></position>
    <position kind="turn" name="T3"><dwell unit="s">3.93</dwell></position>
    <position kind="static" name="S4" direction="+x"><dwell unit="s">3.47</dwell></position>
    <position kind="turn" name="T4"><dwell unit="s">2.38</dwell></position>
    <position kind="static" name="S5" direction="-y"><dwell unit="s">4.42</dwell></position>
    <position kind="turn" name="T5"><dwell unit="s">3.59</dwell></position>
    <position kind="static" name="S6" direction="+y"><dwell unit="s">3.35</dwell></position>
    <position kind="turn" name="T6"><dwell unit="s">2.9</dwell></position>
    <position kind="static" name="S7" direction="+y+z"><dwell unit="s">4.13</dwell></position>
    <position kind="turn" name="T7"><dwell unit="s">2.86</dwell></position>
    <position kind="static" name="S8" direction="-y+z"><dwell unit="s">4.02</dwell></position>
    <position kind="turn" name="T8"><dwell unit="s">3.97</dwell></position>
    <position kind="static" name="S9" ><psi-m unit="deg">155</psi-m><psi-o unit="deg">0</psi-o><dwell unit="s">3.23</dwell></position>
    <position kind="turn" name="T9"><dwell unit="s">2.16</dwell></position>
    <position kind="static" name="S10" ><psi-m unit="deg">55</psi-m><psi-o unit="deg">0</psi-o><dwell unit="s">7.24</dwell></position>
  </plan>
  <model>
    <averaging-time unit="s">1</averaging-time>
    <!-- six usable turns cannot determine the gyros' g-sensitivity as well (18 terms) -->
    <channel-model channels="GX GY GZ" degree="1" drop="a_x a_y a_z"/>
  </model>
</service-file>
