<?xml version="1.0" encoding="UTF-8"?>
<!-- The precision unit of the paper: vibrating-string accelerometers (tick-ratio
     readings) and fibre-optic gyros (LSB counts), one CSV file per position. -->
<service-file xmlns="urn:strapcal:service:1" format="1">
  <device id="bib" type="precision strapdown IMU" model="BIB-1" serial="0001">
    <description>Three vibrating-string accelerometers and three FOGs on a skewed triad
      (all axes at alpha_Z = 54.7356 deg); A_i and G_i share the axis.</description>
    <channel id="A1" kind="accelerometer" reading="tick-ratio">
      <description>Vibrating-string accelerometer 1</description>
      <alpha-x unit="deg">0</alpha-x>
      <alpha-z unit="deg">54.7356</alpha-z>
      <scale unit="m/s^2">30</scale>
      <bias unit="m/s^2">-15</bias>
      <noise-density unit="m/s^2/sqrt(Hz)">2e-5</noise-density>
      <bias-instability unit="ug">5</bias-instability>
      <tolerance parameter="mu" unit="m/s^2">0.1</tolerance>
      <tolerance parameter="beta" unit="ppm">10000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
    </channel>
    <channel id="A2" kind="accelerometer" reading="tick-ratio">
      <description>Vibrating-string accelerometer 2</description>
      <alpha-x unit="deg">120</alpha-x>
      <alpha-z unit="deg">54.7356</alpha-z>
      <scale unit="m/s^2">30</scale>
      <bias unit="m/s^2">-15</bias>
      <noise-density unit="m/s^2/sqrt(Hz)">2e-5</noise-density>
      <bias-instability unit="ug">5</bias-instability>
      <tolerance parameter="mu" unit="m/s^2">0.1</tolerance>
      <tolerance parameter="beta" unit="ppm">10000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
    </channel>
    <channel id="A3" kind="accelerometer" reading="tick-ratio">
      <description>Vibrating-string accelerometer 3</description>
      <alpha-x unit="deg">240</alpha-x>
      <alpha-z unit="deg">54.7356</alpha-z>
      <scale unit="m/s^2">30</scale>
      <bias unit="m/s^2">-15</bias>
      <noise-density unit="m/s^2/sqrt(Hz)">2e-5</noise-density>
      <bias-instability unit="ug">5</bias-instability>
      <tolerance parameter="mu" unit="m/s^2">0.1</tolerance>
      <tolerance parameter="beta" unit="ppm">10000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
    </channel>
    <channel id="G1" kind="gyro">
      <description>Fibre-optic gyro 1</description>
      <alpha-x unit="deg">0</alpha-x>
      <alpha-z unit="deg">54.7356</alpha-z>
      <scale unit="rad/s">1e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">3e-7</noise-density>
      <bias-instability unit="deg/h">0.005</bias-instability>
      <tolerance parameter="mu" unit="deg/h">5</tolerance>
      <tolerance parameter="beta" unit="ppm">10000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">2</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">2</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">2</tolerance>
    </channel>
    <channel id="G2" kind="gyro">
      <description>Fibre-optic gyro 2</description>
      <alpha-x unit="deg">120</alpha-x>
      <alpha-z unit="deg">54.7356</alpha-z>
      <scale unit="rad/s">1e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">3e-7</noise-density>
      <bias-instability unit="deg/h">0.005</bias-instability>
      <tolerance parameter="mu" unit="deg/h">5</tolerance>
      <tolerance parameter="beta" unit="ppm">10000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">2</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">2</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">2</tolerance>
    </channel>
    <channel id="G3" kind="gyro">
      <description>Fibre-optic gyro 3</description>
      <alpha-x unit="deg">240</alpha-x>
      <alpha-z unit="deg">54.7356</alpha-z>
      <scale unit="rad/s">1e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">3e-7</noise-density>
      <bias-instability unit="deg/h">0.005</bias-instability>
      <tolerance parameter="mu" unit="deg/h">5</tolerance>
      <tolerance parameter="beta" unit="ppm">10000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">2</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">2</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">2</tolerance>
    </channel>
  </device>

  <interface>
    <sample-rate unit="Hz">100</sample-rate>
    <layout>
      <file-per-position pattern="bib_{index:03d}.csv"/>
    </layout>
    <text delimiter="," header-lines="1">
      <column name="t_ms" type="uint32" role="timestamp" scale="1e-3" unit="s"/>
      <column name="psi_i_udeg" type="int64" role="table-angle" scale="1e-6" unit="deg"/>
      <column name="A1_ticks" type="uint32" role="reading" channel="A1"/>
      <column name="A2_ticks" type="uint32" role="reading" channel="A2"/>
      <column name="A3_ticks" type="uint32" role="reading" channel="A3"/>
      <column name="T_ticks" type="uint32" role="time-ticks"/>
      <column name="G1" type="int32" role="reading" channel="G1"/>
      <column name="G2" type="int32" role="reading" channel="G2"/>
      <column name="G3" type="int32" role="reading" channel="G3"/>
    </text>
    <quality max-bad-checksum-fraction="0.01" max-counter-gaps="10"
             max-nonfinite-fraction="0.001" min-samples-kept-fraction="0.95"/>
  </interface>

  <stand name="трёхосный поворотный стенд">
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
    <!-- S01-S24: the canonical six faces at four headings -->
    <static-grid directions="+x -x +y -y +z -z">
      <headings unit="deg">0 90 180 270</headings>
      <dwell unit="s">10</dwell>
    </static-grid>
    <!-- tumbles about body y and z in 30 deg steps, at four headings -->
    <tumble axis="y">
      <step unit="deg">30</step>
      <headings unit="deg">0 90 180 270</headings>
      <dwell unit="s">10</dwell>
    </tumble>
    <tumble axis="z">
      <step unit="deg">30</step>
      <headings unit="deg">0 90 180 270</headings>
      <dwell unit="s">10</dwell>
    </tumble>
    <!-- edges and corners up, at two headings -->
    <static-grid directions="+x+y +x-y +x+z +x-z +y+z +y-z +x+y+z +x+y-z +x-y+z +x-y-z -x+y+z -x-y+z -x+y-z">
      <headings unit="deg">0 180</headings>
      <dwell unit="s">10</dwell>
    </static-grid>
    <!-- D01-D06: +x, +y, +z up at +30 and -30 deg/s; D07-D12: -x, -y, -z -->
    <dynamic-grid directions="+x +y +z" revolutions="1">
      <rates unit="deg/s">30 -30</rates>
    </dynamic-grid>
    <dynamic-grid directions="-x -y -z" revolutions="1">
      <rates unit="deg/s">30 -30</rates>
    </dynamic-grid>
    <!-- edges and corners up at two rates each way: quadratic rate terms (lever arm) -->
    <dynamic-grid directions="+x+y +x-y +x+z +x-z +y+z +y-z +x+y+z +x+y-z +x-y+z +x-y-z -x+y+z -x-y+z -x+y-z"
                  revolutions="1">
      <rates unit="deg/s">30 -30 10 -10</rates>
    </dynamic-grid>
  </plan>

  <model gauss-newton-steps="3" residual-flag-sigma="5" cv-folds="0">
    <averaging-time unit="s">10</averaging-time>
    <channel-model channels="A1 A2 A3 G1 G2 G3" degree="auto" max-degree="2" nonlinear="w"/>
  </model>

  <protocol language="ru">
    <operator>Демо-оператор</operator>
    <organisation>пример strapcal</organisation>
    <approver role="Инженер ОТК">Демо-контролёр</approver>
  </protocol>
  <certificate number-pattern="SC-{year}-{serial}-{seq:04d}" sequence="17" received="2025-01-28" issued="2025-02-05" decision-rule="simple">
    <laboratory name="Демонстрационная калибровочная лаборатория" address="Москва, ул. Примерная, д. 1" accreditation="RA.RU.000000 (демо)" country="RU"/>
    <customer name="Демонстрационный заказчик" address="Москва, пр. Примерный, д. 2"/>
    <test start="2025-02-03" end="2025-02-04" location="Зал поворотных стендов, помещение 101">
      <environment temperature-min="20.5" temperature-max="21.8" humidity-min="38" humidity-max="45"/>
    </test>
    <reference role="стенд" name="трёхосный поворотный стенд (демо)" serial="RT-0001" certificate="DEMO-RT-2024-117" due="2025-12-31"/>
    <reference role="термометр" name="комнатный термометр (демо)" serial="TH-42" certificate="DEMO-TH-2023-009" due="2026-01-31"/>
    <deviation>Демо: иных отступлений от методики, кроме перечисленных по данным, нет.</deviation>
  </certificate>
</service-file>
