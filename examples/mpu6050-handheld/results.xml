<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="false" seal="e053015a8d624cfdb5869419d18271b89f3041f905a2a475e3fcddb0cc38edab">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="df8fa7a0952726b10d21429acfa174d337f0d4da2c9715986b9709dd43ecf559">
    <service-file path="service.xml" sha256="b99f4173a8561ebce615fe7e93ebacf74d4d50bdc146658b08ddfd8e325a96f7"/>
    <raw-files>
      <file-hash path="example_data_calibration.csv" sha256="e6185b2814aa51fcb981048de5c00481af53aee568ed8ce209f46004a228cf54"/>
    </raw-files>
    <device id="mpu6050" type="consumer MEMS IMU" model="MPU-6050" serial="tomisuarez2-example" description=""/>
    <stand name="hand" latitude="0.0" g="9.80665" earth-rate="0.0" gravity-convention="specific-force" dynamic-kinematics="instantaneous" stand-error-model="both">
      <lever-arm>0.0 0.0 0.0</lever-arm>
      <accuracy g="0.0" earth-rate="0.0" rate="0.0" latitude="0.0" psi-i="0.0" psi-m="0.0" psi-o="0.0" chi="0.0"/>
      <sequence>
        <axis-rotation axis="1" angle="O" sign="1"/>
        <axis-rotation axis="2" angle="M" sign="1"/>
        <axis-rotation axis="1" angle="I" sign="1"/>
      </sequence>
    </stand>
    <plan>
      <plan-position index="1" name="S1" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="0.0" total-angle="0.0" duration="37.61"/>
      <plan-position index="2" name="T1" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="4.16"/>
      <plan-position index="3" name="S2" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.0" total-angle="0.0" duration="2.29"/>
      <plan-position index="4" name="T2" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.68"/>
      <plan-position index="5" name="S3" kind="static" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.06"/>
      <plan-position index="6" name="T3" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.93"/>
      <plan-position index="7" name="S4" kind="static" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.47"/>
      <plan-position index="8" name="T4" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="2.38"/>
      <plan-position index="9" name="S5" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.0" total-angle="0.0" duration="4.42"/>
      <plan-position index="10" name="T5" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.59"/>
      <plan-position index="11" name="S6" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.0" total-angle="0.0" duration="3.35"/>
      <plan-position index="12" name="T6" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="2.9"/>
      <plan-position index="13" name="S7" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="0.0" total-angle="0.0" duration="4.13"/>
      <plan-position index="14" name="T7" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="2.86"/>
      <plan-position index="15" name="S8" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-0.7853981633974483" rate="0.0" total-angle="0.0" duration="4.02"/>
      <plan-position index="16" name="T8" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.97"/>
      <plan-position index="17" name="S9" kind="static" psi-i="0.0" psi-m="2.705260340591211" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.23"/>
      <plan-position index="18" name="T9" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="2.16"/>
      <plan-position index="19" name="S10" kind="static" psi-i="0.0" psi-m="0.9599310885968813" psi-o="0.0" rate="0.0" total-angle="0.0" duration="7.24"/>
    </plan>
    <protocol language="en" operator="" organisation="">
      <approvers/>
    </protocol>
  </header>
  <quality>
    <position-quality position="S1" source="example_data_calibration.csv records 0..3760" frames="3761" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="3761" expected="3761" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="T1" source="example_data_calibration.csv records 3761..4176" frames="416" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="416" expected="416" duplicates="0" backwards="0" saturated="2"/>
    <position-quality position="S2" source="example_data_calibration.csv records 4177..4405" frames="229" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="229" expected="229" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="T2" source="example_data_calibration.csv records 4406..4773" frames="368" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="368" expected="368" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S3" source="example_data_calibration.csv records 4774..5079" frames="306" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="306" expected="306" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="T3" source="example_data_calibration.csv records 5080..5472" frames="393" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="393" expected="393" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S4" source="example_data_calibration.csv records 5473..5819" frames="347" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="347" expected="347" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="T4" source="example_data_calibration.csv records 5820..6057" frames="238" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="238" expected="238" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S5" source="example_data_calibration.csv records 6058..6499" frames="442" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="442" expected="442" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="T5" source="example_data_calibration.csv records 6500..6858" frames="359" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="359" expected="359" duplicates="0" backwards="0" saturated="10"/>
    <position-quality position="S6" source="example_data_calibration.csv records 6859..7193" frames="335" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="335" expected="335" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="T6" source="example_data_calibration.csv records 7194..7483" frames="290" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="290" expected="290" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S7" source="example_data_calibration.csv records 7484..7896" frames="413" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="413" expected="413" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="T7" source="example_data_calibration.csv records 7897..8182" frames="286" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="286" expected="286" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S8" source="example_data_calibration.csv records 8183..8584" frames="402" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="402" expected="402" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="T8" source="example_data_calibration.csv records 8585..8981" frames="397" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="397" expected="397" duplicates="0" backwards="0" saturated="6"/>
    <position-quality position="S9" source="example_data_calibration.csv records 8982..9304" frames="323" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="323" expected="323" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="T9" source="example_data_calibration.csv records 9305..9520" frames="216" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="216" expected="216" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S10" source="example_data_calibration.csv records 9521..10244" frames="724" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="724" expected="724" duplicates="0" backwards="0" saturated="0"/>
  </quality>
  <fits>
    <channel-fit channel="AX" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="0.0" nominal-alpha-z="0.0" degree="1" degree-selection="fixed" residual-sigma="58.543299631923546" noise-sigma="58.543299631923546" condition-number="3587745375372.106" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.03338535673893142" adequacy-dof="1" adequacy-p="0.8550203883462284" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>728.495823327746 1666.6789692900925 0.0 0.0</coefficients>
      <covariance>
        <row>770.6856797473595 204.94417966246723 0.0 0.0</row>
        <row>204.9441796624668 54.878399766177594 0.0 0.0</row>
        <row>0.0 0.0 0.0 0.0</row>
        <row>0.0 0.0 0.0 0.0</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.10200571796968345" rms-held-out="0.10200571796968345" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="0.0025245192531428984" rms="58.54329968635503" flagged="false"/>
        <position-residual position="S2" samples="229" mean="0.005549835267629533" rms="58.54329989498244" flagged="false"/>
        <position-residual position="S3" samples="306" mean="0.19341790377075085" rms="58.54361914230003" flagged="false"/>
        <position-residual position="S4" samples="347" mean="-0.08341067626315635" rms="58.54335905236472" flagged="false"/>
        <position-residual position="S5" samples="442" mean="-0.002766427782091796" rms="58.54329969728647" flagged="false"/>
        <position-residual position="S6" samples="335" mean="0.005226371393860063" rms="58.54329986521205" flagged="false"/>
        <position-residual position="S7" samples="413" mean="-0.011110715293796147" rms="58.54330068625422" flagged="false"/>
        <position-residual position="S8" samples="402" mean="-0.0027681137062245398" rms="58.543299697366166" flagged="false"/>
        <position-residual position="S9" samples="323" mean="-0.23728379314707126" rms="58.54378050136214" flagged="false"/>
        <position-residual position="S10" samples="724" mean="0.05636477342886792" rms="58.54332676557477" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-0.43709426755294245" sigma="0.014721431745627829" unit="m/s^2" nominal="0.0"/>
        <physical-parameter name="beta" value="0.000599995571088259" sigma="2.666839068157059e-06" unit="m/s^2 per reading unit" nominal="0.000598550415"/>
        <physical-parameter name="delta_1" value="0.0" sigma="0.0" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.0" sigma="0.0" unit="rad" nominal="0.0"/>
        <physical-parameter name="rate_cross_1" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_3" value="-0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="AY" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="3.141592653589793" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="56.04922793041096" noise-sigma="56.04922793041096" condition-number="3587745375372.106" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.03338535673893142" adequacy-dof="1" adequacy-p="0.8550203883462284" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>-356.38359204649873 134.48728277846752 1672.4009170053666 2.0481004299017207e-13</coefficients>
      <covariance>
        <row>11.869986759846519 266.8323536415874 -4.771327212074363 -5.843190597951533e-16</row>
        <row>266.8323536417132 9757.12193169452 -175.55679008748984 -2.1499506104922824e-14</row>
        <row>-4.771327212076563 -175.5567900874925 3.198010495033996 3.9164333163830256e-16</row>
        <row>-5.843190597954227e-16 -2.1499506104923146e-14 3.9164333163830256e-16 4.7962475249825257e-32</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.047347973716063876" rms-held-out="0.047347973716063876" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="0.0011737093639112572" rms="56.0492279427001" flagged="false"/>
        <position-residual position="S2" samples="229" mean="0.00509792246714369" rms="56.04922816225013" flagged="false"/>
        <position-residual position="S3" samples="306" mean="-0.007738705164570091" rms="56.049228464651655" flagged="false"/>
        <position-residual position="S4" samples="347" mean="0.007743397757167258" rms="56.049228465299755" flagged="false"/>
        <position-residual position="S5" samples="442" mean="0.04352304442363675" rms="56.04924482854837" flagged="false"/>
        <position-residual position="S6" samples="335" mean="-0.07503295978312963" rms="56.04927815360527" flagged="false"/>
        <position-residual position="S7" samples="413" mean="0.0826907431383006" rms="56.04928892817607" flagged="false"/>
        <position-residual position="S8" samples="402" mean="-0.08785465595246933" rms="56.04929678448903" flagged="false"/>
        <position-residual position="S9" samples="323" mean="0.013137931416565605" rms="56.049229470175604" flagged="false"/>
        <position-residual position="S10" samples="724" mean="-0.004252847475846977" rms="56.04922809175762" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.21241129274475917" sigma="0.0027079188890577217" unit="m/s^2" nominal="0.0"/>
        <physical-parameter name="beta" value="0.0005960187210780598" sigma="2.1844891247993348e-06" unit="m/s^2 per reading unit" nominal="0.000598550415"/>
        <physical-parameter name="delta_1" value="-0.08024302393793263" sigma="0.058769093948200866" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.0" sigma="1.633398251054064e-27" unit="rad" nominal="0.0"/>
        <physical-parameter name="rate_cross_1" value="-0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_3" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="3.141592653589793" sigma="0.0" unit="rad" nominal="3.141592653589793"/>
        <physical-parameter name="alpha_z" value="1.4905533028569637" sigma="0.05876909394820087" unit="rad" nominal="1.5707963267948966"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="AZ" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="85.83776623498086" noise-sigma="85.83776623498086" condition-number="3587745375372.106" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.03338535673893142" adequacy-dof="1" adequacy-p="0.8550203883462284" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>-1833.4604204323507 1.3412869998401862 6.876965388079303 1705.7220989275045</coefficients>
      <covariance>
        <row>9.315030777986458 -3.3567641327627182 7.448752340028184 -0.9391475785689917</row>
        <row>-3.3567641327511164 7.392182742461046 -15.927009176633826 0.4102832203754725</row>
        <row>7.448752340018386 -15.927009176635528 36.86330785649389 -0.903712512929314</row>
        <row>-0.9391475785683676 0.4102832203768014 -0.903712512930152 0.11185288152423815</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.17130671693897873" rms-held-out="0.17130671693897873" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="-0.09980781209014822" rms="85.83782426069858" flagged="false"/>
        <position-residual position="S2" samples="229" mean="-0.24117460285924608" rms="85.83810504315834" flagged="false"/>
        <position-residual position="S3" samples="306" mean="0.024436793421045877" rms="85.83776971338487" flagged="false"/>
        <position-residual position="S4" samples="347" mean="-0.00876186504854104" rms="85.83776668216328" flagged="false"/>
        <position-residual position="S5" samples="442" mean="-0.006059317324343283" rms="85.8377664488455" flagged="false"/>
        <position-residual position="S6" samples="335" mean="0.000731758941973748" rms="85.83776623809995" flagged="false"/>
        <position-residual position="S7" samples="413" mean="0.19741057401552098" rms="85.83799323811078" flagged="false"/>
        <position-residual position="S8" samples="402" mean="0.2774770483993052" rms="85.83821471654457" flagged="false"/>
        <position-residual position="S9" samples="323" mean="0.2514670337377538" rms="85.83813457828798" flagged="false"/>
        <position-residual position="S10" samples="724" mean="0.21312397832662097" rms="85.83803081409404" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="1.0748790519973366" sigma="0.0016030810635930804" unit="m/s^2" nominal="0.0"/>
        <physical-parameter name="beta" value="0.000586257025250574" sigma="1.1174768334296024e-07" unit="m/s^2 per reading unit" nominal="0.000598550415"/>
        <physical-parameter name="delta_1" value="-0.000786345398366297" sigma="0.0015938918482271843" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.004031681439738034" sigma="0.0035597930233613427" unit="rad" nominal="0.0"/>
        <physical-parameter name="rate_cross_1" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_3" value="-0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="1.5748280082346344" sigma="0.0035597930233613414" unit="rad" nominal="1.5707963267948966"/>
        <physical-parameter name="alpha_z" value="1.5700099877873273" sigma="0.00159388978302634" unit="rad" nominal="1.5707963267948966"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GX" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="0.0" nominal-alpha-z="0.0" degree="1" degree-selection="fixed" residual-sigma="23.779269498152935" noise-sigma="23.779269498152935" condition-number="139.11541273187171" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="3.7757376834328076" adequacy-dof="3" adequacy-p="0.2867208862197588" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>-427.42408933794206 7387.311646170357 -42.035698925522816 -35.808525463795014</coefficients>
      <covariance>
        <row>0.1503466253299087 -0.1622565469534958 -0.09060198158441682 -0.6156189511412092</row>
        <row>-0.1622565469534958 197.3368890672899 27.442541369081187 41.45772222607678</row>
        <row>-0.09060198158441682 27.442541369486257 15.581505051269978 1.8042191036248099</row>
        <row>-0.6156189511412092 41.457722227508995 1.80421910384167 31.130826920489824</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="27.89699980015609" rms-held-out="27.89699980015609" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="-3.2516494234401763" rms="24.00056003177312" flagged="false"/>
        <position-residual position="T3" samples="393" mean="14.608487725822314" rms="27.908091505892834" flagged="false"/>
        <position-residual position="T4" samples="238" mean="1.431762303819451" rms="23.82233408296561" flagged="false"/>
        <position-residual position="T6" samples="290" mean="8.443288642234938" rms="25.233762719061144" flagged="false"/>
        <position-residual position="T7" samples="286" mean="6.776994479457907" rms="24.726126102573964" flagged="false"/>
        <position-residual position="T9" samples="216" mean="65.77391374189055" rms="69.94041311567615" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.057857603560632416" sigma="0.00012032426342979737" unit="rad/s" nominal="0.0"/>
        <physical-parameter name="beta" value="0.00013536345986079275" sigma="2.569265713069868e-07" unit="rad/s per reading unit" nominal="0.00013323124050100454"/>
        <physical-parameter name="delta_1" value="0.0056901951963195295" sigma="0.0005397602233818664" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.004847263351885407" sigma="0.0007601795439556756" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="epsilon" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GY" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="3.141592653589793" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="27.72993184109891" noise-sigma="27.72993184109891" condition-number="139.11541273187171" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="3.7757376834328076" adequacy-dof="3" adequacy-p="0.2867208862197588" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>147.97075245945229 29.898596333211966 7533.556341663752 28.30070836529131</coefficients>
      <covariance>
        <row>0.20445336876149725 1.4726200083662624 -0.9617715815334745 0.04326626889715241</row>
        <row>1.4726200083662624 175.3027388807043 -57.534937199093875 39.34778176344296</row>
        <row>-0.9617715815334745 -57.53493719984495 28.75259974039065 -11.407119061666279</row>
        <row>0.04326626889715241 39.34778176344805 -11.40711906145334 22.926131412938485</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="77.16559029518172" rms-held-out="77.16559029518172" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="-89.41858091834526" rms="93.61961190564" flagged="false"/>
        <position-residual position="T3" samples="393" mean="161.32514644067683" rms="163.6910260033146" flagged="false"/>
        <position-residual position="T4" samples="238" mean="5.63019733369379" rms="28.295728333589928" flagged="false"/>
        <position-residual position="T6" samples="290" mean="-4.019928350159086" rms="28.01979557121008" flagged="false"/>
        <position-residual position="T7" samples="286" mean="-3.196642582472668" rms="27.913574542004984" flagged="false"/>
        <position-residual position="T9" samples="216" mean="40.59072549622331" rms="49.15847959631933" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-0.019641260564910945" sigma="6.675016322586223e-05" unit="rad/s" nominal="0.0"/>
        <physical-parameter name="beta" value="0.0001327374514115088" sigma="9.358719598566013e-08" unit="rad/s per reading unit" nominal="0.00013323124050100454"/>
        <physical-parameter name="delta_1" value="-0.003968701899013801" sigma="0.001759758141035914" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.003756602320944149" sigma="0.0006367563623425436" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="epsilon" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="3.137836051268849" sigma="0.0006367563623425435" unit="rad" nominal="3.141592653589793"/>
        <physical-parameter name="alpha_z" value="1.5668276528988372" sigma="0.0017597398120284629" unit="rad" nominal="1.5707963267948966"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GZ" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="14.813193209747416" noise-sigma="14.813193209747416" condition-number="139.11541273187171" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="3.7757376834328076" adequacy-dof="3" adequacy-p="0.2867208862197588" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>-80.71151289550652 -23.987980439519763 20.468970005448398 7459.7000669141535</coefficients>
      <covariance>
        <row>0.058343709936002915 0.0778060067708198 -0.04407226980171979 -0.12258446732115623</row>
        <row>0.0778060067708198 16.73052603972604 -0.8148266916748292 -4.8898064017337415</row>
        <row>-0.04407226980171979 -0.8148266915249995 31.375012595937413 -24.152543720221605</row>
        <row>-0.12258446732115623 -4.889806401902927 -24.152543719854783 46.19141571499722</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="38.78030239623942" rms-held-out="38.78030239623942" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="-1.488855659236735" rms="14.88782671323616" flagged="false"/>
        <position-residual position="T3" samples="393" mean="12.4038285847982" rms="19.320601870292858" flagged="false"/>
        <position-residual position="T4" samples="238" mean="87.23498417400427" rms="88.48374515643019" flagged="false"/>
        <position-residual position="T6" samples="290" mean="4.200697885920698" rms="15.397290534314326" flagged="false"/>
        <position-residual position="T7" samples="286" mean="-1.800705102869548" rms="14.922239508090177" flagged="false"/>
        <position-residual position="T9" samples="216" mean="-35.16487741330099" rms="38.15755883913164" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.01081957599268856" sigma="3.312981280349451e-05" unit="rad/s" nominal="0.0"/>
        <physical-parameter name="beta" value="0.00013405244932895963" sigma="1.219979330139186e-07" unit="rad/s per reading unit" nominal="0.00013323124050100454"/>
        <physical-parameter name="delta_1" value="0.0032156651797925857" sigma="0.0005478057674759792" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.0027439331944136805" sigma="0.0007524629814991343" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="epsilon" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="1.5735402599893105" sigma="0.0007524629814991345" unit="rad" nominal="1.5707963267948966"/>
        <physical-parameter name="alpha_z" value="1.5740119798691365" sigma="0.0005478034507381002" unit="rad" nominal="1.5707963267948966"/>
      </parameters>
    </channel-fit>
  </fits>
  <apply-model gauss-newton-steps="3" redundant="false">
    <channels>
      <item>AX</item>
      <item>AY</item>
      <item>AZ</item>
      <item>GX</item>
      <item>GY</item>
      <item>GZ</item>
    </channels>
    <unknowns>
      <item>a_x</item>
      <item>a_y</item>
      <item>a_z</item>
      <item>w_x</item>
      <item>w_y</item>
      <item>w_z</item>
    </unknowns>
    <auxiliary/>
    <rows>
      <apply-row channel="AX">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
        </features>
        <coefficients>728.495823327746 1666.6789692900925 0.0 0.0</coefficients>
      </apply-row>
      <apply-row channel="AY">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
        </features>
        <coefficients>-356.38359204649873 134.48728277846752 1672.4009170053666 2.0481004299017207e-13</coefficients>
      </apply-row>
      <apply-row channel="AZ">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
        </features>
        <coefficients>-1833.4604204323507 1.3412869998401862 6.876965388079303 1705.7220989275045</coefficients>
      </apply-row>
      <apply-row channel="GX">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>-427.42408933794206 7387.311646170357 -42.035698925522816 -35.808525463795014</coefficients>
      </apply-row>
      <apply-row channel="GY">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>147.97075245945229 29.898596333211966 7533.556341663752 28.30070836529131</coefficients>
      </apply-row>
      <apply-row channel="GZ">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>-80.71151289550652 -23.987980439519763 20.468970005448398 7459.7000669141535</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="63">
        <pinv>
          <row>0.000599995571088259 2.0374223114508504e-19 1.1118686227165604e-20 0.0 0.0 0.0</row>
          <row>-4.824906110387865e-05 0.0005979427479570025 -7.032056766745814e-20 0.0 0.0 0.0</row>
          <row>-2.7727795550106393e-07 -2.4107277406670125e-06 0.0005862619711785193 0.0 0.0 0.0</row>
          <row>0.0 0.0 0.0 0.00013536629239736827 7.535583941004831e-07 6.469350039028456e-07</row>
          <row>0.0 0.0 0.0 -5.388720717288245e-07 0.00013273780184885645 -5.06169148840589e-07</row>
          <row>0.0 0.0 0.0 4.367728060438332e-07 -3.6180137490861804e-07 0.00013405711629891633</row>
        </pinv>
      </mask-table>
    </masks>
    <limits step-tolerance="1.4813193209747417" false-alarm="1e-06">
      <residual-sigma>58.543299631923546 56.04922793041096 85.83776623498086 23.779269498152935 27.72993184109891 14.813193209747416</residual-sigma>
      <output-range>19.6133 19.6133 19.6133 7.597422612740688 7.597422612740688 7.597422612740688</output-range>
      <auxiliary-range></auxiliary-range>
      <chi2-threshold></chi2-threshold>
    </limits>
  </apply-model>
  <verdict passed="true">
    <channels>
      <channel-verdict channel="AX" passed="true">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="AY" passed="true">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="AZ" passed="true">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="GX" passed="true">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="GY" passed="true">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="GZ" passed="true">
        <failed-parameters/>
      </channel-verdict>
    </channels>
  </verdict>
</results>
