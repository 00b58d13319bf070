<?xml version="1.0" encoding="UTF-8"?>
<!-- Test service file (not a shipped example): the bdus-v FOG unit calibrated over a
     plan at three set temperatures, 15, 25 and 35 degC (+-10 K), the frame's temperature
     word logging T; the gyro rows carry T and T*w terms. The physical parameters are
     stated at T_ref, the mean logged temperature (tests/test_reference_temperature.py). -->
<service-file xmlns="urn:strapcal:service:1" format="1">
  <device id="bdus_v_thermal" type="FOG rate-sensor unit" model="BDUS-V" serial="0001">
    <description>Four FOGs at alpha_Z = 54.7356 deg, alpha_X = 0, 90, 180, 270 deg.</description>
    <channel id="G1" kind="gyro">
      <description>FOG 1</description>
      <alpha-x unit="deg">0</alpha-x>
      <alpha-z unit="deg">54.7356</alpha-z>
      <scale unit="rad/s">2e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-6</noise-density>
      <bias-instability unit="deg/h">0.05</bias-instability>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">10</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">10</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">10</tolerance>
    </channel>
    <channel id="G2" kind="gyro">
      <description>FOG 2</description>
      <alpha-x unit="deg">90</alpha-x>
      <alpha-z unit="deg">54.7356</alpha-z>
      <scale unit="rad/s">2e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-6</noise-density>
      <bias-instability unit="deg/h">0.05</bias-instability>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">10</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">10</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">10</tolerance>
    </channel>
    <channel id="G3" kind="gyro">
      <description>FOG 3</description>
      <alpha-x unit="deg">180</alpha-x>
      <alpha-z unit="deg">54.7356</alpha-z>
      <scale unit="rad/s">2e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-6</noise-density>
      <bias-instability unit="deg/h">0.05</bias-instability>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">10</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">10</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">10</tolerance>
    </channel>
    <channel id="G4" kind="gyro">
      <description>FOG 4</description>
      <alpha-x unit="deg">270</alpha-x>
      <alpha-z unit="deg">54.7356</alpha-z>
      <scale unit="rad/s">2e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-6</noise-density>
      <bias-instability unit="deg/h">0.05</bias-instability>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">10</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">10</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">10</tolerance>
    </channel>
  </device>

  <interface>
    <sample-rate unit="Hz">50</sample-rate>
    <layout>
      <file-per-position pattern="pos{index:03d}.bin"/>
    </layout>
    <!-- frame: A5 5A, counter, G1..G4, temperature, status, CRC-16/CCITT over the
         frame from the first byte after the sync word -->
    <binary sync="A55A" byte-order="big" checksum="crc16-ccitt" checksum-from="2"
            counter-modulo="65536">
      <field name="counter" type="uint16" role="counter"/>
      <field name="G1" type="int32" role="reading" channel="G1"/>
      <field name="G2" type="int32" role="reading" channel="G2"/>
      <field name="G3" type="int32" role="reading" channel="G3"/>
      <field name="G4" type="int32" role="reading" channel="G4"/>
      <field name="temperature" type="int16" role="temperature" scale="0.01" offset="273.15" unit="K"/>
      <field name="status" type="uint8" role="status"/>
    </binary>
    <quality max-bad-checksum-fraction="0.01" max-counter-gaps="10"
             max-nonfinite-fraction="0.001" min-samples-kept-fraction="0.95"/>
  </interface>

  <stand name="three-axis rate table">
    <latitude unit="deg">55.7558</latitude>
    <g unit="m/s^2">9.81552</g>
    <earth-rate unit="rad/s">7.292115e-5</earth-rate>
    <lever-arm unit="mm">0 0 0</lever-arm>
    <kinematics gravity-convention="gravity">
      <rotation axis="x" angle="O"/>
      <rotation axis="y" angle="M"/>
      <rotation axis="x" angle="I"/>
    </kinematics>
    <accuracy>
      <g unit="m/s^2">2e-5</g>
      <earth-rate unit="rad/s">1e-10</earth-rate>
      <rate unit="1">1e-5</rate>
      <latitude unit="arcsec">1</latitude>
      <psi-i unit="arcsec">3</psi-i>
      <psi-m unit="arcsec">3</psi-m>
      <psi-o unit="arcsec">3</psi-o>
      <chi unit="1">1e-6</chi>
    </accuracy>
  </stand>

  <plan>
    <settle-time unit="s">5</settle-time>
    <!-- at 15 degC: six faces at two headings, six faces turning at four rates -->
    <static-grid directions="+x -x +y -y +z -z">
      <headings unit="deg">0 180</headings>
      <dwell unit="s">10</dwell>
      <temperature unit="degC">15</temperature>
    </static-grid>
    <dynamic-grid directions="+x -x +y -y +z -z +x+y+z" revolutions="1">
      <rates unit="deg/s">60 -60 200 -200</rates>
      <temperature unit="degC">15</temperature>
    </dynamic-grid>
    <!-- at 25 degC: six faces at two headings, six faces turning at four rates -->
    <static-grid directions="+x -x +y -y +z -z">
      <headings unit="deg">0 180</headings>
      <dwell unit="s">10</dwell>
      <temperature unit="degC">25</temperature>
    </static-grid>
    <dynamic-grid directions="+x -x +y -y +z -z +x+y+z" revolutions="1">
      <rates unit="deg/s">60 -60 200 -200</rates>
      <temperature unit="degC">25</temperature>
    </dynamic-grid>
    <!-- at 35 degC: six faces at two headings, six faces turning at four rates -->
    <static-grid directions="+x -x +y -y +z -z">
      <headings unit="deg">0 180</headings>
      <dwell unit="s">10</dwell>
      <temperature unit="degC">35</temperature>
    </static-grid>
    <dynamic-grid directions="+x -x +y -y +z -z +x+y+z" revolutions="1">
      <rates unit="deg/s">60 -60 200 -200</rates>
      <temperature unit="degC">35</temperature>
    </dynamic-grid>
  </plan>

  <model gauss-newton-steps="3" residual-flag-sigma="5" cv-folds="0">
    <averaging-time unit="s">10</averaging-time>
    <channel-model channels="G1 G2 G3 G4" degree="2">
      <terms>T*w_x T*w_y T*w_z</terms>
    </channel-model>
  </model>
</service-file>
