<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="false" seal="677177fde4ab42915b17b601ba1f411b39c92466894c12f6125a4fb3f1eaa9bb">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="df8fa7a0952726b10d21429acfa174d337f0d4da2c9715986b9709dd43ecf559">
    <service-file path="service.xml" sha256="6baac74d330208f60a00cbd85fdbf647cae569bcf5a2c2d92f28c18db07914c5"/>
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
      <plan-position index="1" name="S1" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="0.0" total-angle="0.0" duration="37.61" settle-time="0.0"/>
      <plan-position index="2" name="T1" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="4.16" settle-time="0.0"/>
      <plan-position index="3" name="S2" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.0" total-angle="0.0" duration="2.29" settle-time="0.0"/>
      <plan-position index="4" name="T2" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.68" settle-time="0.0"/>
      <plan-position index="5" name="S3" kind="static" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.06" settle-time="0.0"/>
      <plan-position index="6" name="T3" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.93" settle-time="0.0"/>
      <plan-position index="7" name="S4" kind="static" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.47" settle-time="0.0"/>
      <plan-position index="8" name="T4" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="2.38" settle-time="0.0"/>
      <plan-position index="9" name="S5" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.0" total-angle="0.0" duration="4.42" settle-time="0.0"/>
      <plan-position index="10" name="T5" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.59" settle-time="0.0"/>
      <plan-position index="11" name="S6" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.0" total-angle="0.0" duration="3.35" settle-time="0.0"/>
      <plan-position index="12" name="T6" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="2.9" settle-time="0.0"/>
      <plan-position index="13" name="S7" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="0.0" total-angle="0.0" duration="4.13" settle-time="0.0"/>
      <plan-position index="14" name="T7" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="2.86" settle-time="0.0"/>
      <plan-position index="15" name="S8" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-0.7853981633974483" rate="0.0" total-angle="0.0" duration="4.02" settle-time="0.0"/>
      <plan-position index="16" name="T8" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.97" settle-time="0.0"/>
      <plan-position index="17" name="S9" kind="static" psi-i="0.0" psi-m="2.705260340591211" psi-o="0.0" rate="0.0" total-angle="0.0" duration="3.23" settle-time="0.0"/>
      <plan-position index="18" name="T9" kind="turn" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="2.16" settle-time="0.0"/>
      <plan-position index="19" name="S10" kind="static" psi-i="0.0" psi-m="0.9599310885968813" psi-o="0.0" rate="0.0" total-angle="0.0" duration="7.24" settle-time="0.0"/>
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
    <channel-fit channel="AX" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="0.0" nominal-alpha-z="0.0" degree="1" degree-selection="fixed" residual-sigma="58.543299631923546" noise-sigma="58.543299631923546" condition-number="3587649271556.7397" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.03338535673922565" adequacy-dof="1" adequacy-p="0.8550203883455966" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>728.4958287241637 1666.678970734288 0.0 0.0</coefficients>
      <covariance>
        <row>770.6856866001207 204.94421229085125 0.0 0.0</row>
        <row>204.94421229085202 54.87841674180579 0.0 0.0</row>
        <row>0.0 0.0 0.0 0.0</row>
        <row>0.0 0.0 0.0 0.0</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.10200581151719461" rms-held-out="0.10200581151719461" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="0.0025245186833444677" rms="58.543299686355006" flagged="false"/>
        <position-residual position="S2" samples="229" mean="0.005549835071406051" rms="58.543299894982425" flagged="false"/>
        <position-residual position="S3" samples="306" mean="0.19341808117678738" rms="58.54361914288615" flagged="false"/>
        <position-residual position="S4" samples="347" mean="-0.08341075279167853" rms="58.543359052473754" flagged="false"/>
        <position-residual position="S5" samples="442" mean="-0.002766422749687081" rms="58.54329969728624" flagged="false"/>
        <position-residual position="S6" samples="335" mean="0.005226363846190907" rms="58.54329986521138" flagged="false"/>
        <position-residual position="S7" samples="413" mean="-0.011110696861351244" rms="58.543300686250724" flagged="false"/>
        <position-residual position="S8" samples="402" mean="-0.0027681093329192663" rms="58.54329969736595" flagged="false"/>
        <position-residual position="S9" samples="323" mean="-0.23728401301195845" rms="58.54378050225328" flagged="false"/>
        <position-residual position="S10" samples="724" mean="0.05636482362751849" rms="58.5433267656231" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-0.4370942704120222" sigma="0.014721431494910286" unit="m/s^2" nominal="0.0"/>
        <physical-parameter name="beta" value="0.0005999955705683563" sigma="2.6668394760042547e-06" unit="m/s^2 per reading unit" nominal="0.000598550415"/>
        <physical-parameter name="delta_1" value="0.0" sigma="0.0" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.0" sigma="0.0" unit="rad" nominal="0.0"/>
        <physical-parameter name="rate_cross_1" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_3" value="-0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="AY" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="3.141592653589793" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="56.04922793041096" noise-sigma="56.04922793041096" condition-number="3587649271556.7397" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.03338535673922565" adequacy-dof="1" adequacy-p="0.8550203883455966" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>-356.38359151970764 134.4873020430676 1672.4009166587418 2.0481004294772277e-13</coefficients>
      <covariance>
        <row>11.869990285025848 266.8324182103115 -4.771328349368538 -5.843191990735205e-16</row>
        <row>266.8324182102273 9757.121978838864 -175.5567900256674 -2.1499506097351757e-14</row>
        <row>-4.7713283493672 -175.55679002566458 3.1980104775999534 3.916433295032481e-16</row>
        <row>-5.843191990733565e-16 -2.1499506097351413e-14 3.916433295032481e-16 4.7962474988356495e-32</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.04734790033177323" rms-held-out="0.04734790033177323" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="0.0011737090804899708" rms="56.04922794270009" flagged="false"/>
        <position-residual position="S2" samples="229" mean="0.005097922301501967" rms="56.04922816225012" flagged="false"/>
        <position-residual position="S3" samples="306" mean="-0.007738712658465373" rms="56.04922846465269" flagged="false"/>
        <position-residual position="S4" samples="347" mean="0.007743405198311848" rms="56.049228465300786" flagged="false"/>
        <position-residual position="S5" samples="442" mean="0.04352296492652386" rms="56.049244828486636" flagged="false"/>
        <position-residual position="S6" samples="335" mean="-0.07503285054553999" rms="56.04927815345904" flagged="false"/>
        <position-residual position="S7" samples="413" mean="0.08269060558995989" rms="56.049288927973144" flagged="false"/>
        <position-residual position="S8" samples="402" mean="-0.08785451931726129" rms="56.04929678427486" flagged="false"/>
        <position-residual position="S9" samples="323" mean="0.013137943466745128" rms="56.04922947017843" flagged="false"/>
        <position-residual position="S10" samples="724" mean="-0.00425285115898788" rms="56.0492280917579" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.21241129227902736" sigma="0.0027079193565289687" unit="m/s^2" nominal="0.0"/>
        <physical-parameter name="beta" value="0.000596018720652242" sigma="2.1844895314766227e-06" unit="m/s^2 per reading unit" nominal="0.000598550415"/>
        <physical-parameter name="delta_1" value="-0.08024303539960859" sigma="0.058769094005767096" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.0" sigma="8.925907517951585e-28" unit="rad" nominal="0.0"/>
        <physical-parameter name="rate_cross_1" value="-0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_3" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="3.141592653589793" sigma="8.92590751795159e-28" unit="rad" nominal="3.141592653589793"/>
        <physical-parameter name="alpha_z" value="1.4905532913952877" sigma="0.05876909400576708" unit="rad" nominal="1.5707963267948966"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="AZ" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="85.83776623498086" noise-sigma="85.83776623498086" condition-number="3587649271556.7397" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.03338535673922565" adequacy-dof="1" adequacy-p="0.8550203883455966" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>-1833.4604201864065 1.3412864850118336 6.876966565538298 1705.7220988974982</coefficients>
      <covariance>
        <row>9.31503073902531 -3.356763923807327 7.448752245081426 -0.9391475750755578</row>
        <row>-3.3567639238006906 7.392182042241022 -15.92700837157381 0.4102831978841356</row>
        <row>7.448752245092473 -15.927008371572835 36.863307865475846 -0.903712507726809</row>
        <row>-0.9391475750757248 0.4102831978853675 -0.903712507726158 0.11185288125527916</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.1713066647922711" rms-held-out="0.1713066647922711" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="-0.09980778925455526" rms="85.83782426067204" flagged="false"/>
        <position-residual position="S2" samples="229" mean="-0.24117459428453003" rms="85.83810504313425" flagged="false"/>
        <position-residual position="S3" samples="306" mean="0.02443681585293689" rms="85.83776971339125" flagged="false"/>
        <position-residual position="S4" samples="347" mean="-0.008761873103139806" rms="85.8377666821641" flagged="false"/>
        <position-residual position="S5" samples="442" mean="-0.006059306278984876" rms="85.83776644884472" flagged="false"/>
        <position-residual position="S6" samples="335" mean="0.0007317579012036113" rms="85.83776623809995" flagged="false"/>
        <position-residual position="S7" samples="413" mean="0.19741024567520074" rms="85.83799323735568" flagged="false"/>
        <position-residual position="S8" samples="402" mean="0.27747661678768054" rms="85.83821471514936" flagged="false"/>
        <position-residual position="S9" samples="323" mean="0.25146726677667175" rms="85.83813457897067" flagged="false"/>
        <position-residual position="S10" samples="724" mean="0.21312416809269052" rms="85.8380308145652" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="1.0748790518693223" sigma="0.0016030810614466697" unit="m/s^2" nominal="0.0"/>
        <physical-parameter name="beta" value="0.0005862570252593946" sigma="1.1174768253746035e-07" unit="m/s^2 per reading unit" nominal="0.000598550415"/>
        <physical-parameter name="delta_1" value="-0.0007863450965560319" sigma="0.0015938917727896795" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.004031682130097167" sigma="0.003559793023895986" unit="rad" nominal="0.0"/>
        <physical-parameter name="rate_cross_1" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_3" value="-0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="1.5748280089249937" sigma="0.003559793023895986" unit="rad" nominal="1.5707963267948966"/>
        <physical-parameter name="alpha_z" value="1.570009988089137" sigma="0.0015938897075826635" unit="rad" nominal="1.5707963267948966"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GX" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="0.0" nominal-alpha-z="0.0" degree="1" degree-selection="fixed" residual-sigma="23.779269498152935" noise-sigma="23.779269498152935" condition-number="139.11541286058258" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="3.7757397958938053" adequacy-dof="3" adequacy-p="0.286720638301517" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>-427.42408933794206 7387.311649724055 -42.03570119874169 -35.80851004646487</coefficients>
      <covariance>
        <row>0.1503466253299087 -0.1622565770761497 -0.09060198756603982 -0.6156189572062085</row>
        <row>-0.1622565770761497 197.33688888089023 27.442541833180112 41.45772215818094</row>
        <row>-0.09060198756603982 27.44254183332102 15.581505206895324 1.8042192000592967</row>
        <row>-0.6156189572062085 41.457722158920674 1.8042192001943946 31.1308269866884</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="27.897003302906" rms-held-out="27.897003302906" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="-3.251650820844438" rms="24.000560221096606" flagged="false"/>
        <position-residual position="T3" samples="393" mean="14.608491727713705" rms="27.908093600682694" flagged="false"/>
        <position-residual position="T4" samples="238" mean="1.4317618510761216" rms="23.82233405575498" flagged="false"/>
        <position-residual position="T6" samples="290" mean="8.443290407858933" rms="25.233763309844" flagged="false"/>
        <position-residual position="T7" samples="286" mean="6.776994804562336" rms="24.72612619167935" flagged="false"/>
        <position-residual position="T9" samples="216" mean="65.77392144751602" rms="69.94042036226115" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.057857603533285284" sigma="0.00012032426304216633" unit="rad/s" nominal="0.0"/>
        <physical-parameter name="beta" value="0.0001353634597968115" sigma="2.569265710433173e-07" unit="rad/s per reading unit" nominal="0.00013323124050100454"/>
        <physical-parameter name="delta_1" value="0.0056901955012917" sigma="0.0005397602261470883" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.004847261262601229" sigma="0.0007601795422591421" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="epsilon" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GY" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="3.141592653589793" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="27.72993184109891" noise-sigma="27.72993184109891" condition-number="139.11541286058258" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="3.7757397958938053" adequacy-dof="3" adequacy-p="0.286720638301517" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>147.97075245945229 29.898596315077317 7533.556358697664 28.300709014340665</coefficients>
      <covariance>
        <row>0.20445336876149725 1.4726200508768343 -0.9617715883422939 0.0432662809512997</row>
        <row>1.4726200508768343 175.30274124432793 -57.53493686479469 39.34778246237587</row>
        <row>-0.9617715883422939 -57.534936865144466 28.752599241701823 -11.407118903773517</row>
        <row>0.0432662809512997 39.347782462234804 -11.407118903624951 22.92613165989119</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="77.16560022121269" rms-held-out="77.16560022121269" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="-89.41859122617879" rms="93.61962175092596" flagged="false"/>
        <position-residual position="T3" samples="393" mean="161.32516820756356" rms="163.6910474555975" flagged="false"/>
        <position-residual position="T4" samples="238" mean="5.630198185737858" rms="28.29572850312706" flagged="false"/>
        <position-residual position="T6" samples="290" mean="-4.019928303457138" rms="28.01979556450987" flagged="false"/>
        <position-residual position="T7" samples="286" mean="-3.1966443072465025" rms="27.9135747395249" flagged="false"/>
        <position-residual position="T9" samples="216" mean="40.590729248491016" rms="49.15848269461025" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-0.0196412605204958" sigma="6.67501630662611e-05" unit="rad/s" nominal="0.0"/>
        <physical-parameter name="beta" value="0.00013273745111134716" sigma="9.35871947410392e-08" unit="rad/s per reading unit" nominal="0.00013323124050100454"/>
        <physical-parameter name="delta_1" value="-0.00396870188763323" sigma="0.0017597581488698712" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.0037566023986035087" sigma="0.00063675636432729" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="epsilon" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="3.1378360511911896" sigma="0.00063675636432729" unit="rad" nominal="3.141592653589793"/>
        <physical-parameter name="alpha_z" value="1.5668276529102192" sigma="0.001759739819861695" unit="rad" nominal="1.5707963267948966"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GZ" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="14.813193209747416" noise-sigma="14.813193209747416" condition-number="139.11541286058258" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="3.7757397958938053" adequacy-dof="3" adequacy-p="0.286720638301517" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>-80.71151289550652 -23.987984293970094 20.468977970160086 7459.700067384051</coefficients>
      <covariance>
        <row>0.058343709936002915 0.07780600475315214 -0.044072269393581893 -0.12258446785980788</row>
        <row>0.07780600475315214 16.730525969462963 -0.8148261681419777 -4.889807081179624</row>
        <row>-0.044072269393581893 -0.8148261681029982 31.375011951690315 -24.15254314433133</row>
        <row>-0.12258446785980788 -4.8898070812217735 -24.152543144242664 46.19141528916292</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="38.7803072498371" rms-held-out="38.7803072498371" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="-1.4888551895882334" rms="14.887826666269016" flagged="false"/>
        <position-residual position="T3" samples="393" mean="12.40382579552943" rms="19.32060007958211" flagged="false"/>
        <position-residual position="T4" samples="238" mean="87.23499593860589" rms="88.48375675499935" flagged="false"/>
        <position-residual position="T6" samples="290" mean="4.20069790544973" rms="15.397290539642249" flagged="false"/>
        <position-residual position="T7" samples="286" mean="-1.8007063143308701" rms="14.922239654280386" flagged="false"/>
        <position-residual position="T9" samples="216" mean="-35.16488128342391" rms="38.15756240572246" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.010819575991957354" sigma="3.312981278271831e-05" unit="rad/s" nominal="0.0"/>
        <physical-parameter name="beta" value="0.00013405244931990014" sigma="1.219979323820075e-07" unit="rad/s per reading unit" nominal="0.00013323124050100454"/>
        <physical-parameter name="delta_1" value="0.003215665696287809" sigma="0.0005478057661351419" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.002743934261931448" sigma="0.0007524629743356806" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="epsilon" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="1.573540261056828" sigma="0.0007524629743356807" unit="rad" nominal="1.5707963267948966"/>
        <physical-parameter name="alpha_z" value="1.5740119803856203" sigma="0.0005478034493956734" unit="rad" nominal="1.5707963267948966"/>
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
        <coefficients>728.4958287241637 1666.678970734288 0.0 0.0</coefficients>
      </apply-row>
      <apply-row channel="AY">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
        </features>
        <coefficients>-356.38359151970764 134.4873020430676 1672.4009166587418 2.0481004294772277e-13</coefficients>
      </apply-row>
      <apply-row channel="AZ">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
        </features>
        <coefficients>-1833.4604201864065 1.3412864850118336 6.876966565538298 1705.7220988974982</coefficients>
      </apply-row>
      <apply-row channel="GX">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>-427.42408933794206 7387.311649724055 -42.03570119874169 -35.80851004646487</coefficients>
      </apply-row>
      <apply-row channel="GY">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>147.97075245945229 29.898596315077317 7533.556358697664 28.300709014340665</coefficients>
      </apply-row>
      <apply-row channel="GZ">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>-80.71151289550652 -23.987984293970094 20.468977970160086 7459.700067384051</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="63">
        <pinv>
          <row>0.0005999955705683563 1.0824020619807889e-19 -2.6569045297779693e-20 0.0 0.0 0.0</row>
          <row>-4.824906798349629e-05 0.0005979427480809334 -9.603953924365071e-20 0.0 0.0 0.0</row>
          <row>-2.772777129610614e-07 -2.410728153968651e-06 0.0005862619711888325 0.0 0.0 0.0</row>
          <row>0.0 0.0 0.0 0.0001353662923315215 7.535584329531693e-07 6.46934723564849e-07</row>
          <row>0.0 0.0 0.0 -5.388720702248472e-07 0.0001327378015491328 -5.061691580999538e-07</row>
          <row>0.0 0.0 0.0 4.367728763199839e-07 -3.618015152731062e-07 0.0001340571162904704</row>
        </pinv>
      </mask-table>
    </masks>
    <limits step-tolerance="1.4813193209747417" false-alarm="1e-06">
      <residual-sigma>58.543299631923546 56.04922793041096 85.83776623498086 23.779269498152935 27.72993184109891 14.813193209747416</residual-sigma>
      <output-range>39.22659999744 39.22659999744 39.22659999744 8.731442577473834 8.731442577473834 8.731442577473834</output-range>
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
