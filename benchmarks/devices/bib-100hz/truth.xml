<?xml version="1.0" encoding="UTF-8"?>
<!-- The true precision unit behind the bundled bib data: each accelerometer sits
     off the rotation centre (its lever arm shows as quadratic rate terms). -->
<truth xmlns="urn:strapcal:truth:1" device="bib">
  <stand-errors>
    <g unit="m/s^2">1e-05</g>
    <rate unit="ppm">2</rate>
    <latitude unit="arcsec">0.5</latitude>
    <psi-i unit="arcsec">0.3</psi-i>
    <psi-m unit="arcsec">-0.2</psi-m>
    <psi-o unit="arcsec">0.25</psi-o>
    <chi unit="ppm">0.5</chi>
  </stand-errors>
  <clock unit="Hz">16e6</clock>
  <channel ref="A1">
    <bias unit="m/s^2">-14.99902</bias>
    <scale-error unit="ppm">120</scale-error>
    <alpha-x-error unit="arcsec">25</alpha-x-error>
    <alpha-z-error unit="arcsec">-18</alpha-z-error>
    <lever-arm unit="mm">40 -12 25</lever-arm>
    <noise><white unit="m/s^2/sqrt(Hz)">2e-05</white><bias-instability unit="ug">5</bias-instability></noise>
  </channel>
  <channel ref="A2">
    <bias unit="m/s^2">-15.00085</bias>
    <scale-error unit="ppm">-80</scale-error>
    <alpha-x-error unit="arcsec">-30</alpha-x-error>
    <alpha-z-error unit="arcsec">22</alpha-z-error>
    <lever-arm unit="mm">-15 35 -20</lever-arm>
    <noise><white unit="m/s^2/sqrt(Hz)">2e-05</white><bias-instability unit="ug">5</bias-instability></noise>
  </channel>
  <channel ref="A3">
    <bias unit="m/s^2">-14.99931</bias>
    <scale-error unit="ppm">60</scale-error>
    <alpha-x-error unit="arcsec">12</alpha-x-error>
    <alpha-z-error unit="arcsec">35</alpha-z-error>
    <lever-arm unit="mm">10 -25 -45</lever-arm>
    <noise><white unit="m/s^2/sqrt(Hz)">2e-05</white><bias-instability unit="ug">5</bias-instability></noise>
  </channel>
  <channel ref="G1">
    <bias unit="deg/h">0.012</bias>
    <scale-error unit="ppm">35</scale-error>
    <alpha-x-error unit="arcsec">8</alpha-x-error>
    <alpha-z-error unit="arcsec">-6</alpha-z-error>
    <g-sensitivity unit="deg/h/g">0.002 -0.001 0.003</g-sensitivity>
    <noise><white unit="rad/s/sqrt(Hz)">3e-07</white><bias-instability unit="deg/h">0.005</bias-instability></noise>
  </channel>
  <channel ref="G2">
    <bias unit="deg/h">-0.008</bias>
    <scale-error unit="ppm">-22</scale-error>
    <alpha-x-error unit="arcsec">-11</alpha-x-error>
    <alpha-z-error unit="arcsec">9</alpha-z-error>
    <g-sensitivity unit="deg/h/g">-0.002 0.002 0.001</g-sensitivity>
    <noise><white unit="rad/s/sqrt(Hz)">3e-07</white><bias-instability unit="deg/h">0.005</bias-instability></noise>
  </channel>
  <channel ref="G3">
    <bias unit="deg/h">0.015</bias>
    <scale-error unit="ppm">18</scale-error>
    <alpha-x-error unit="arcsec">5</alpha-x-error>
    <alpha-z-error unit="arcsec">12</alpha-z-error>
    <g-sensitivity unit="deg/h/g">0.001 0.003 -0.002</g-sensitivity>
    <noise><white unit="rad/s/sqrt(Hz)">3e-07</white><bias-instability unit="deg/h">0.005</bias-instability></noise>
  </channel>
</truth>
