<?xml version="1.0" encoding="UTF-8"?>
<!-- Test truth (not a shipped example): the bdus-v FOG unit, linear in rate, with a
     bias of 0.5 deg/h per K and a scale of 50 ppm per K about 25 degC, one axis
     tilting with T and one extra K-row term; the stand errors are bdus-v's own. -->
<truth xmlns="urn:strapcal:truth:1" device="bdus_v_thermal">
  <stand-errors>
    <g unit="m/s^2">1e-05</g>
    <rate unit="ppm">2</rate>
    <latitude unit="arcsec">0.5</latitude>
    <psi-i unit="arcsec">1.0</psi-i>
    <psi-m unit="arcsec">2.0</psi-m>
    <psi-o unit="arcsec">-1.5</psi-o>
    <chi unit="ppm">0.8</chi>
  </stand-errors>
  <channel ref="G1">
    <bias unit="deg/h">0.1</bias>
    <scale-error unit="ppm">50</scale-error>
    <alpha-x-error unit="arcsec">20</alpha-x-error>
    <alpha-z-error unit="arcsec">-15</alpha-z-error>
    <g-sensitivity unit="deg/h/g">0.01 -0.02 0.015</g-sensitivity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.05</bias-instability></noise>
    <temperature-dependence>
      <reference unit="degC">25</reference>
      <bias unit="deg/h">0.5</bias>
      <scale unit="ppm">50</scale>
    </temperature-dependence>
  </channel>
  <channel ref="G2">
    <bias unit="deg/h">-0.08</bias>
    <scale-error unit="ppm">-40</scale-error>
    <alpha-x-error unit="arcsec">-25</alpha-x-error>
    <alpha-z-error unit="arcsec">18</alpha-z-error>
    <g-sensitivity unit="deg/h/g">-0.015 0.01 0.02</g-sensitivity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.05</bias-instability></noise>
    <temperature-dependence>
      <reference unit="degC">25</reference>
      <bias unit="deg/h">0.5</bias>
      <scale unit="ppm">50</scale>
      <alpha-z unit="arcsec">0.2</alpha-z>
    </temperature-dependence>
  </channel>
  <channel ref="G3">
    <bias unit="deg/h">0.12</bias>
    <scale-error unit="ppm">30</scale-error>
    <alpha-x-error unit="arcsec">15</alpha-x-error>
    <alpha-z-error unit="arcsec">22</alpha-z-error>
    <g-sensitivity unit="deg/h/g">0.02 0.015 -0.01</g-sensitivity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.05</bias-instability></noise>
    <temperature-dependence>
      <reference unit="degC">25</reference>
      <bias unit="deg/h">0.5</bias>
      <scale unit="ppm">50</scale>
      <alpha-x unit="arcsec">-0.3</alpha-x>
    </temperature-dependence>
  </channel>
  <channel ref="G4">
    <bias unit="deg/h">-0.05</bias>
    <scale-error unit="ppm">-60</scale-error>
    <alpha-x-error unit="arcsec">-18</alpha-x-error>
    <alpha-z-error unit="arcsec">-20</alpha-z-error>
    <g-sensitivity unit="deg/h/g">-0.01 -0.02 0.01</g-sensitivity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.05</bias-instability></noise>
    <temperature-dependence>
      <reference unit="degC">25</reference>
      <bias unit="deg/h">0.5</bias>
      <scale unit="ppm">50</scale>
      <k-term feature="T*w_z">0.02</k-term>
    </temperature-dependence>
  </channel>
</truth>
