<?xml version="1.0" encoding="UTF-8"?>
<!-- The true SKEW-5 unit of the benchmark: biases below 1 deg/h, misalignments of
     minutes of arc, g-sensitivity 0.5-1.5 deg/h/g, cubic scale nonlinearity except G3,
     a bias instability 4x the datasheet with a 60 s correlation time. -->
<truth xmlns="urn:strapcal:truth:1" device="skew5">
  <stand-errors>
    <g unit="m/s^2">3e-05</g>
    <rate unit="ppm">-2</rate>
    <latitude unit="arcsec">1</latitude>
    <psi-i unit="arcsec">-3.5</psi-i>
    <psi-m unit="arcsec">4</psi-m>
    <psi-o unit="arcsec">2</psi-o>
    <chi unit="ppm">-1.5</chi>
  </stand-errors>
  <channel ref="G1">
    <bias unit="deg/h">0.8</bias>
    <scale-error unit="ppm">350</scale-error>
    <alpha-x-error unit="arcsec">150</alpha-x-error>
    <alpha-z-error unit="arcsec">-90</alpha-z-error>
    <g-sensitivity unit="deg/h/g">1.5 -0.8 0.6</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">150</full-scale><quadratic unit="ppm">200</quadratic><cubic unit="ppm">600</cubic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.2</bias-instability><correlation-time unit="s">60</correlation-time></noise>
  </channel>
  <channel ref="G2">
    <bias unit="deg/h">-0.6</bias>
    <scale-error unit="ppm">-220</scale-error>
    <alpha-x-error unit="arcsec">-120</alpha-x-error>
    <alpha-z-error unit="arcsec">140</alpha-z-error>
    <g-sensitivity unit="deg/h/g">-1.1 1.3 0.9</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">150</full-scale><quadratic unit="ppm">-150</quadratic><cubic unit="ppm">800</cubic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.2</bias-instability><correlation-time unit="s">60</correlation-time></noise>
  </channel>
  <channel ref="G3">
    <bias unit="deg/h">1.1</bias>
    <scale-error unit="ppm">180</scale-error>
    <alpha-x-error unit="arcsec">80</alpha-x-error>
    <alpha-z-error unit="arcsec">60</alpha-z-error>
    <g-sensitivity unit="deg/h/g">0.9 0.7 -1.4</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">150</full-scale><quadratic unit="ppm">250</quadratic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.2</bias-instability><correlation-time unit="s">60</correlation-time></noise>
  </channel>
  <channel ref="G4">
    <bias unit="deg/h">-0.4</bias>
    <scale-error unit="ppm">260</scale-error>
    <alpha-x-error unit="arcsec">-200</alpha-x-error>
    <alpha-z-error unit="arcsec">-110</alpha-z-error>
    <g-sensitivity unit="deg/h/g">-0.7 -1.2 1.0</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">150</full-scale><quadratic unit="ppm">120</quadratic><cubic unit="ppm">-700</cubic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.2</bias-instability><correlation-time unit="s">60</correlation-time></noise>
  </channel>
  <channel ref="G5">
    <bias unit="deg/h">0.5</bias>
    <scale-error unit="ppm">-300</scale-error>
    <alpha-x-error unit="arcsec">100</alpha-x-error>
    <alpha-z-error unit="arcsec">170</alpha-z-error>
    <g-sensitivity unit="deg/h/g">1.2 0.5 -0.9</g-sensitivity>
    <nonlinearity><full-scale unit="deg/s">150</full-scale><quadratic unit="ppm">-180</quadratic><cubic unit="ppm">500</cubic></nonlinearity>
    <noise><white unit="rad/s/sqrt(Hz)">1e-06</white><bias-instability unit="deg/h">0.2</bias-instability><correlation-time unit="s">60</correlation-time></noise>
  </channel>
</truth>
