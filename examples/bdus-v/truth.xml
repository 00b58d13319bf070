<?xml version="1.0" encoding="UTF-8"?>
<!-- The true FOG rate unit behind the bundled bdus-v data: scale-factor
     nonlinearity up to cubic, so degree 3 pays off. -->
<truth xmlns="urn:strapcal:truth:1" device="bdus_v">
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
    <nonlinearity><full-scale unit="deg/s">200</full-scale><quadratic unit="ppm">60</quadratic><cubic unit="ppm">300</cubic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.05</bias-instability></noise>
  </channel>
  <channel ref="G2">
    <bias unit="deg/h">-0.08</bias>
    <scale-error unit="ppm">-40</scale-error>
    <alpha-x-error unit="arcsec">-25</alpha-x-error>
    <alpha-z-error unit="arcsec">18</alpha-z-error>
    <g-sensitivity unit="deg/h/g">-0.015 0.01 0.02</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">200</full-scale><quadratic unit="ppm">-50</quadratic><cubic unit="ppm">250</cubic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.05</bias-instability></noise>
  </channel>
  <channel ref="G3">
    <bias unit="deg/h">0.12</bias>
    <scale-error unit="ppm">30</scale-error>
    <alpha-x-error unit="arcsec">15</alpha-x-error>
    <alpha-z-error unit="arcsec">22</alpha-z-error>
    <g-sensitivity unit="deg/h/g">0.02 0.015 -0.01</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">200</full-scale><quadratic unit="ppm">40</quadratic><cubic unit="ppm">-350</cubic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.05</bias-instability></noise>
  </channel>
  <channel ref="G4">
    <bias unit="deg/h">-0.05</bias>
    <scale-error unit="ppm">-60</scale-error>
    <alpha-x-error unit="arcsec">-18</alpha-x-error>
    <alpha-z-error unit="arcsec">-20</alpha-z-error>
    <g-sensitivity unit="deg/h/g">-0.01 -0.02 0.01</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">200</full-scale><quadratic unit="ppm">-70</quadratic><cubic unit="ppm">280</cubic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.05</bias-instability></noise>
  </channel>
</truth>
