<?xml version="1.0" encoding="UTF-8"?>
<!-- mems6 with a rate / acceleration random walk whose position-mean variance K^2 T/3 (3x the datasheet bias at a 30 s static) dominates the statics scatter. The true MEMS-6 of the benchmark: biases, scale errors and misalignments of a MEMS
     unit, lever arms of centimetres, a quadratic rate nonlinearity on the gyros. -->
<truth xmlns="urn:strapcal:truth:1" device="mems6">
  <stand-errors>
    <g unit="m/s^2">5e-05</g>
    <rate unit="ppm">8</rate>
    <psi-i unit="arcsec">12</psi-i>
    <psi-m unit="arcsec">-15</psi-m>
    <psi-o unit="arcsec">9</psi-o>
  </stand-errors>
  <channel ref="A1">
    <bias unit="m/s^2">0.021</bias>
    <scale-error unit="ppm">900</scale-error>
    <alpha-x-error unit="arcsec">250</alpha-x-error>
    <alpha-z-error unit="arcsec">-300</alpha-z-error>
    <lever-arm unit="mm">25 -10 18</lever-arm>
    <noise><white unit="m/s^2/sqrt(Hz)">2e-04</white><bias-instability unit="ug">50</bias-instability><random-walk unit="m/s^2/sqrt(s)">4.6e-04</random-walk></noise>
  </channel>
  <channel ref="A2">
    <bias unit="m/s^2">-0.034</bias>
    <scale-error unit="ppm">-1200</scale-error>
    <alpha-x-error unit="arcsec">-320</alpha-x-error>
    <alpha-z-error unit="arcsec">180</alpha-z-error>
    <lever-arm unit="mm">-12 22 18</lever-arm>
    <noise><white unit="m/s^2/sqrt(Hz)">2e-04</white><bias-instability unit="ug">50</bias-instability><random-walk unit="m/s^2/sqrt(s)">4.6e-04</random-walk></noise>
  </channel>
  <channel ref="A3">
    <bias unit="m/s^2">0.015</bias>
    <scale-error unit="ppm">700</scale-error>
    <alpha-x-error unit="arcsec">200</alpha-x-error>
    <alpha-z-error unit="arcsec">260</alpha-z-error>
    <lever-arm unit="mm">5 8 -30</lever-arm>
    <noise><white unit="m/s^2/sqrt(Hz)">2e-04</white><bias-instability unit="ug">50</bias-instability><random-walk unit="m/s^2/sqrt(s)">4.6e-04</random-walk></noise>
  </channel>
  <channel ref="G1">
    <bias unit="deg/h">12.0</bias>
    <scale-error unit="ppm">800</scale-error>
    <alpha-x-error unit="arcsec">300</alpha-x-error>
    <alpha-z-error unit="arcsec">-420</alpha-z-error>
    <g-sensitivity unit="deg/h/g">8 -5 6</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">90</full-scale><quadratic unit="ppm">300</quadratic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-05</white><bias-instability unit="deg/h">0.5</bias-instability><random-walk unit="rad/s/sqrt(s)">2.3e-06</random-walk></noise>
  </channel>
  <channel ref="G2">
    <bias unit="deg/h">-9.0</bias>
    <scale-error unit="ppm">-650</scale-error>
    <alpha-x-error unit="arcsec">-380</alpha-x-error>
    <alpha-z-error unit="arcsec">250</alpha-z-error>
    <g-sensitivity unit="deg/h/g">-6 9 4</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">90</full-scale><quadratic unit="ppm">-250</quadratic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-05</white><bias-instability unit="deg/h">0.5</bias-instability><random-walk unit="rad/s/sqrt(s)">2.3e-06</random-walk></noise>
  </channel>
  <channel ref="G3">
    <bias unit="deg/h">6.5</bias>
    <scale-error unit="ppm">500</scale-error>
    <alpha-x-error unit="arcsec">210</alpha-x-error>
    <alpha-z-error unit="arcsec">330</alpha-z-error>
    <g-sensitivity unit="deg/h/g">5 7 -8</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">90</full-scale><quadratic unit="ppm">200</quadratic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-05</white><bias-instability unit="deg/h">0.5</bias-instability><random-walk unit="rad/s/sqrt(s)">2.3e-06</random-walk></noise>
  </channel>
</truth>
