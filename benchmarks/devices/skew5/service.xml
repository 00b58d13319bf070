<?xml version="1.0" encoding="UTF-8"?>
<!-- A redundant five-gyro FOG unit (a benchmark device, not an example): five rate
     channels on a 60 deg cone about body x at 72 deg steps, so any four determine the
     body rate. G1 has its g-sensitivity known from a centrifuge test and held (fixed
     a-terms), G2 its cubic scale nonlinearity from the manufacturer (fixed cubic
     terms), G3 has only a quadratic scale nonlinearity, G1, G2, G4, G5 a cubic one. -->
<service-file xmlns="urn:strapcal:service:1" format="1">
  <device id="skew5" type="redundant FOG rate unit" model="SKEW-5" serial="0042">
    <description>Five single-axis fibre-optic gyros; e_k = (cos 60, -sin 60 cos a_k, sin 60 sin a_k),
      a_k = 0, 72, 144, 216, 288 deg.</description>
    <channel id="G1" kind="gyro">
      <description>FOG 1: axis on the 60 deg cone about body x, azimuth 0 deg</description>
      <alpha-x unit="deg">0</alpha-x>
      <alpha-z unit="deg">60</alpha-z>
      <scale unit="rad/s">2e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-6</noise-density>
      <bias-instability unit="deg/h">0.05</bias-instability>
      <tolerance parameter="mu" unit="deg/h">5</tolerance>
      <tolerance parameter="beta" unit="ppm">5000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">5</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">5</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">5</tolerance>
    </channel>
    <channel id="G2" kind="gyro">
      <description>FOG 2: axis on the 60 deg cone about body x, azimuth 72 deg</description>
      <alpha-x unit="deg">72</alpha-x>
      <alpha-z unit="deg">60</alpha-z>
      <scale unit="rad/s">2e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-6</noise-density>
      <bias-instability unit="deg/h">0.05</bias-instability>
      <tolerance parameter="mu" unit="deg/h">5</tolerance>
      <tolerance parameter="beta" unit="ppm">5000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">5</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">5</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">5</tolerance>
    </channel>
    <channel id="G3" kind="gyro">
      <description>FOG 3: axis on the 60 deg cone about body x, azimuth 144 deg</description>
      <alpha-x unit="deg">144</alpha-x>
      <alpha-z unit="deg">60</alpha-z>
      <scale unit="rad/s">2e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-6</noise-density>
      <bias-instability unit="deg/h">0.05</bias-instability>
      <tolerance parameter="mu" unit="deg/h">5</tolerance>
      <tolerance parameter="beta" unit="ppm">5000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">5</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">5</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">5</tolerance>
    </channel>
    <channel id="G4" kind="gyro">
      <description>FOG 4: axis on the 60 deg cone about body x, azimuth 216 deg</description>
      <alpha-x unit="deg">216</alpha-x>
      <alpha-z unit="deg">60</alpha-z>
      <scale unit="rad/s">2e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-6</noise-density>
      <bias-instability unit="deg/h">0.05</bias-instability>
      <tolerance parameter="mu" unit="deg/h">5</tolerance>
      <tolerance parameter="beta" unit="ppm">5000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">5</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">5</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">5</tolerance>
    </channel>
    <channel id="G5" kind="gyro">
      <description>FOG 5: axis on the 60 deg cone about body x, azimuth 288 deg</description>
      <alpha-x unit="deg">288</alpha-x>
      <alpha-z unit="deg">60</alpha-z>
      <scale unit="rad/s">2e-6</scale>
      <noise-density unit="rad/s/sqrt(Hz)">1e-6</noise-density>
      <bias-instability unit="deg/h">0.05</bias-instability>
      <tolerance parameter="mu" unit="deg/h">5</tolerance>
      <tolerance parameter="beta" unit="ppm">5000</tolerance>
      <tolerance parameter="alpha_x" unit="deg">0.5</tolerance>
      <tolerance parameter="alpha_z" unit="deg">0.5</tolerance>
      <tolerance parameter="tau" unit="deg/h/g">5</tolerance>
      <tolerance parameter="rho" unit="deg/h/g">5</tolerance>
      <tolerance parameter="epsilon" unit="deg/h/g">5</tolerance>
    </channel>
  </device>

  <interface>
    <sample-rate unit="Hz">50</sample-rate>
    <layout>
      <file-per-position pattern="skew5_{name}.csv"/>
    </layout>
    <text delimiter="," header-lines="1">
      <column name="t_s" type="float64" role="timestamp" unit="s"/>
      <column name="g1" type="int32" role="reading" channel="G1"/>
      <column name="g2" type="int32" role="reading" channel="G2"/>
      <column name="g3" type="int32" role="reading" channel="G3"/>
      <column name="g4" type="int32" role="reading" channel="G4"/>
      <column name="g5" type="int32" role="reading" channel="G5"/>
    </text>
    <quality max-bad-checksum-fraction="0.01" max-counter-gaps="10"
             max-nonfinite-fraction="0.001" min-samples-kept-fraction="0.95"/>
  </interface>

  <stand name="two-axis rate table with tilt fixture">
    <latitude unit="deg">48.1351</latitude>
    <g unit="m/s^2">9.80766</g>
    <earth-rate unit="rad/s">7.292115e-5</earth-rate>
    <lever-arm unit="mm">0 0 0</lever-arm>
    <kinematics gravity-convention="gravity">
      <rotation axis="x" angle="O"/>
      <rotation axis="y" angle="M"/>
      <rotation axis="x" angle="I"/>
    </kinematics>
    <accuracy>
      <g unit="m/s^2">5e-5</g>
      <earth-rate unit="rad/s">1e-10</earth-rate>
      <rate unit="1">5e-6</rate>
      <latitude unit="arcsec">2</latitude>
      <psi-i unit="arcsec">5</psi-i>
      <psi-m unit="arcsec">5</psi-m>
      <psi-o unit="arcsec">5</psi-o>
      <chi unit="1">2e-6</chi>
    </accuracy>
  </stand>

  <plan>
    <settle-time unit="s">3</settle-time>
    <!-- S01-S24: six faces at four headings (the canonical statics) -->
    <static-grid directions="+x -x +y -y +z -z">
      <headings unit="deg">0 90 180 270</headings>
      <dwell unit="s">8</dwell>
    </static-grid>
    <!-- 16 directions up (12 distinct lines), three rates each way: linear, quadratic and cubic rate terms -->
    <dynamic-grid directions="+x -x +y -y +z -z +x+y +x-y +x+z +x-z +y+z +y-z +x+y+z +x-y-z +x-y+z -x-y+z" revolutions="1">
      <rates unit="deg/s">15 -15 50 -50 150 -150</rates>
    </dynamic-grid>
  </plan>

  <model gauss-newton-steps="3" residual-flag-sigma="5" cv-folds="0">
    <averaging-time unit="s">8</averaging-time>
    <channel-model channels="G1" degree="3" nonlinear="w">
      <!-- g-sensitivity from the centrifuge test, as K-row coefficients -->
      <fix term="a_x" value="-1.552090346e-01" unit="reading/(m/s^2)"/>
      <fix term="a_y" value="3.382188444e-01" unit="reading/(m/s^2)"/>
      <fix term="a_z" value="-2.448622479e-01" unit="reading/(m/s^2)"/>
    </channel-model>
    <channel-model channels="G2" degree="3" nonlinear="w">
      <!-- the cubic scale nonlinearity from the manufacturer's test: k3·(e·w)^3 over the ten
           cubic monomials, as K-row coefficients -->
      <fix term="w_x^3" value="7.271021373e+00" unit="reading/(rad/s)^3"/>
      <fix term="w_x^2*w_y" value="-1.171433201e+01" unit="reading/(rad/s)^2*(rad/s)"/>
      <fix term="w_x^2*w_z" value="3.598176544e+01" unit="reading/(rad/s)^2*(rad/s)"/>
      <fix term="w_x*w_y^2" value="6.290981113e+00" unit="reading/(rad/s)*(rad/s)^2"/>
      <fix term="w_x*w_y*w_z" value="-3.864678014e+01" unit="reading/(rad/s)*(rad/s)*(rad/s)"/>
      <fix term="w_x*w_z^2" value="5.935376327e+01" unit="reading/(rad/s)*(rad/s)^2"/>
      <fix term="w_y^3" value="-1.126154507e+00" unit="reading/(rad/s)^3"/>
      <fix term="w_y^2*w_z" value="1.037729526e+01" unit="reading/(rad/s)^2*(rad/s)"/>
      <fix term="w_y*w_z^2" value="-3.187492069e+01" unit="reading/(rad/s)*(rad/s)^2"/>
      <fix term="w_z^3" value="3.263568988e+01" unit="reading/(rad/s)^3"/>
    </channel-model>
    <channel-model channels="G3" degree="2" nonlinear="w">
      <fix term="a_z" value="-4.460787634e-01" unit="reading/(m/s^2)"/>
    </channel-model>
    <channel-model channels="G4 G5" degree="3" nonlinear="w"/>
  </model>

  <protocol language="en">
    <operator>Benchmark operator</operator>
    <organisation>strapcal benchmark device</organisation>
  </protocol>
</service-file>
