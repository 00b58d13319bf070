<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="false" seal="6565fb3f536ec64687410704db3f696dbd9d90d892e1840e2d31b1c87d17a271">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="df8fa7a0952726b10d21429acfa174d337f0d4da2c9715986b9709dd43ecf559">
    <service-file path="service.xml" sha256="6baac74d330208f60a00cbd85fdbf647cae569bcf5a2c2d92f28c18db07914c5"/>
    <raw-files>
      <file-hash path="example_data_calibration.csv" sha256="e6185b2814aa51fcb981048de5c00481af53aee568ed8ce209f46004a228cf54"/>
    </raw-files>
    <device id="mpu6050" type="consumer MEMS IMU" model="MPU-6050" serial="tomisuarez2-example" description=""/>
    <stand name="hand" latitude="0.0" g="9.80665" earth-rate="0.0" gravity-convention="specific-force" dynamic-kinematics="instantaneous" stand-error-model="both" placement-error="0.03490658503988659">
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
    <channel-fit channel="AX" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="0.0" nominal-alpha-z="0.0" degree="1" degree-selection="fixed" residual-sigma="58.543299631923546" noise-sigma="58.543299631923546" condition-number="3587632410099.926" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.03338535673939581" adequacy-dof="1" adequacy-p="0.8550203883452312" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>728.495828758315 1666.678970743428 0.0 0.0</coefficients>
      <covariance>
        <row>770.6856867262658 204.94421251950467 0.0 0.0</row>
        <row>204.94421251950135 54.87841685517017 0.0 0.0</row>
        <row>0.0 0.0 0.0 0.0</row>
        <row>0.0 0.0 0.0 0.0</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.10200581210857787" rms-held-out="0.10200581210857787" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="0.002524518679592802" rms="58.543299686355006" flagged="false"/>
        <position-residual position="S2" samples="229" mean="0.005549835070382869" rms="58.543299894982425" flagged="false"/>
        <position-residual position="S3" samples="306" mean="0.19341808229910384" rms="58.54361914288986" flagged="false"/>
        <position-residual position="S4" samples="347" mean="-0.08341075327552971" rms="58.54335905247444" flagged="false"/>
        <position-residual position="S5" samples="442" mean="-0.002766422717627393" rms="58.54329969728623" flagged="false"/>
        <position-residual position="S6" samples="335" mean="0.005226363798044531" rms="58.543299865211374" flagged="false"/>
        <position-residual position="S7" samples="413" mean="-0.0111106967442538" rms="58.5433006862507" flagged="false"/>
        <position-residual position="S8" samples="402" mean="-0.002768109305179678" rms="58.54329969736595" flagged="false"/>
        <position-residual position="S9" samples="323" mean="-0.23728401440166635" rms="58.543780502258905" flagged="false"/>
        <position-residual position="S10" samples="724" mean="0.05636482394311315" rms="58.543326765623405" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-0.43709427043011584" sigma="0.0147214314941127" unit="m/s^2" nominal="0.0"/>
        <physical-parameter name="beta" value="0.000599995570565066" sigma="2.6668394787294994e-06" unit="m/s^2 per reading unit" nominal="0.000598550415"/>
        <physical-parameter name="delta_1" value="0.0" sigma="0.0" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.0" sigma="0.0" unit="rad" nominal="0.0"/>
        <physical-parameter name="rate_cross_1" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_3" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="AY" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="3.141592653589793" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="56.04922793041096" noise-sigma="56.04922793041096" condition-number="3587632410099.926" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.03338535673939581" adequacy-dof="1" adequacy-p="0.8550203883452312" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>-356.38359151637894 134.48730216498828 1672.4009166565481 0.0</coefficients>
      <covariance>
        <row>11.86999030812865 266.83241864781803 -4.771328357085777 0.0</row>
        <row>266.8324186478546 9757.121980192473 -175.55679004426298 0.0</row>
        <row>-4.771328357086403 -175.55679004426105 3.1980104778312546 0.0</row>
        <row>0.0 0.0 0.0 0.0</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.04734789986717683" rms-held-out="0.04734789986717683" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="0.0011737090786709814" rms="56.04922794270009" flagged="false"/>
        <position-residual position="S2" samples="229" mean="0.005097922300819846" rms="56.04922816225012" flagged="false"/>
        <position-residual position="S3" samples="306" mean="-0.007738712705872785" rms="56.0492284646527" flagged="false"/>
        <position-residual position="S4" samples="347" mean="0.007743405245605572" rms="56.04922846530079" flagged="false"/>
        <position-residual position="S5" samples="442" mean="0.04352296442812075" rms="56.049244828486245" flagged="false"/>
        <position-residual position="S6" samples="335" mean="-0.07503284985068603" rms="56.04927815345811" flagged="false"/>
        <position-residual position="S7" samples="413" mean="0.08269060472048295" rms="56.04928892797186" flagged="false"/>
        <position-residual position="S8" samples="402" mean="-0.08785451845142235" rms="56.0492967842735" flagged="false"/>
        <position-residual position="S9" samples="323" mean="0.013137943542233188" rms="56.049229470178446" flagged="false"/>
        <position-residual position="S10" samples="724" mean="-0.004252851182130257" rms="56.0492280917579" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.21241129227608296" sigma="0.0027079193596017347" unit="m/s^2" nominal="0.0"/>
        <physical-parameter name="beta" value="0.0005960187206495471" sigma="2.1844895341683825e-06" unit="m/s^2 per reading unit" nominal="0.000598550415"/>
        <physical-parameter name="delta_1" value="-0.08024303547214658" sigma="0.05876909400930939" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.0" sigma="0.0" unit="rad" nominal="0.0"/>
        <physical-parameter name="rate_cross_1" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_3" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="3.141592653589793" sigma="0.0" unit="rad" nominal="3.141592653589793"/>
        <physical-parameter name="alpha_z" value="1.4905532913227502" sigma="0.05876909400930939" unit="rad" nominal="1.5707963267948966"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="AZ" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="85.83776623498086" noise-sigma="85.83776623498086" condition-number="3587632410099.926" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.03338535673939581" adequacy-dof="1" adequacy-p="0.8550203883452312" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>-1833.460420184849 1.341286481753899 6.876966572991185 1705.7220988973083</coefficients>
      <covariance>
        <row>9.315030738940262 -3.356763922827284 7.448752245296651 -0.9391475750733267</row>
        <row>-3.3567639228390855 7.392182038563236 -15.927008368201076 0.41028319778579586</row>
        <row>7.448752245316597 -15.927008368201479 36.86330786947459 -0.9037125077944953</row>
        <row>-0.9391475750730988 0.41028319778439226 -0.9037125077918906 0.11185288125598197</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.17130666446319373" rms-held-out="0.17130666446319373" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="-0.09980778911267407" rms="85.83782426067187" flagged="false"/>
        <position-residual position="S2" samples="229" mean="-0.24117459423359833" rms="85.8381050431341" flagged="false"/>
        <position-residual position="S3" samples="306" mean="0.02443681599493175" rms="85.8377697133913" flagged="false"/>
        <position-residual position="S4" samples="347" mean="-0.008761873154185196" rms="85.8377666821641" flagged="false"/>
        <position-residual position="S5" samples="442" mean="-0.006059306209067472" rms="85.83776644884472" flagged="false"/>
        <position-residual position="S6" samples="335" mean="0.0007317578945533755" rms="85.83776623809995" flagged="false"/>
        <position-residual position="S7" samples="413" mean="0.19741024359791481" rms="85.8379932373509" flagged="false"/>
        <position-residual position="S8" samples="402" mean="0.27747661405737745" rms="85.83821471514054" flagged="false"/>
        <position-residual position="S9" samples="323" mean="0.25146726825369115" rms="85.838134578975" flagged="false"/>
        <position-residual position="S10" samples="724" mean="0.21312416929140454" rms="85.83803081456819" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="1.0748790518685114" sigma="0.001603081061446779" unit="m/s^2" nominal="0.0"/>
        <physical-parameter name="beta" value="0.0005862570252594503" sigma="1.1174768253327238e-07" unit="m/s^2 per reading unit" nominal="0.000598550415"/>
        <physical-parameter name="delta_1" value="-0.0007863450946461174" sigma="0.0015938917723935136" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.004031682134466889" sigma="0.0035597930240897006" unit="rad" nominal="0.0"/>
        <physical-parameter name="rate_cross_1" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="rate_cross_3" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="1.5748280089293631" sigma="0.0035597930240896993" unit="rad" nominal="1.5707963267948966"/>
        <physical-parameter name="alpha_z" value="1.570009988091047" sigma="0.0015938897071864576" unit="rad" nominal="1.5707963267948966"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GX" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="0.0" nominal-alpha-z="0.0" degree="1" degree-selection="fixed" residual-sigma="23.779269498152935" noise-sigma="23.779269498152935" condition-number="139.11541286603565" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="3.7757398064166012" adequacy-dof="3" adequacy-p="0.28672063706656226" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>-427.42408933794206 7387.311649725137 -42.035701199490106 -35.80851004591412</coefficients>
      <covariance>
        <row>0.1503466253299087 -0.16225657731338905 -0.09060198760303446 -0.6156189572452025</row>
        <row>-0.16225657731338905 197.3368888860315 27.44254183684689 41.45772215619843</row>
        <row>-0.09060198760303446 27.44254183747402 15.58150520774562 1.8042192005910267</row>
        <row>-0.6156189572452025 41.45772215641185 1.8042192004075872 31.130826985879562</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="27.897003330924495" rms-held-out="27.897003330924495" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="-3.2516508302509375" rms="24.00056022237102" flagged="false"/>
        <position-residual position="T3" samples="393" mean="14.608491752584635" rms="27.908093613701382" flagged="false"/>
        <position-residual position="T4" samples="238" mean="1.4317618519504713" rms="23.822334055807527" flagged="false"/>
        <position-residual position="T6" samples="290" mean="8.443290415820389" rms="25.233763312507925" flagged="false"/>
        <position-residual position="T7" samples="286" mean="6.776994810434447" rms="24.72612619328879" flagged="false"/>
        <position-residual position="T9" samples="216" mean="65.77392151118275" rms="69.94042042213512" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.057857603533276805" sigma="0.00012032426304135196" unit="rad/s" nominal="0.0"/>
        <physical-parameter name="beta" value="0.00013536345979679165" sigma="2.569265710465866e-07" unit="rad/s per reading unit" nominal="0.00013323124050100454"/>
        <physical-parameter name="delta_1" value="0.005690195501392175" sigma="0.0005397602261622966" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.004847261262525967" sigma="0.0007601795422489454" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="epsilon" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GY" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="3.141592653589793" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="27.72993184109891" noise-sigma="27.72993184109891" condition-number="139.11541286603565" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="3.7757398064166012" adequacy-dof="3" adequacy-p="0.28672063706656226" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>147.97075245945229 29.898596308713532 7533.55635869911 28.300709013831433</coefficients>
      <covariance>
        <row>0.20445336876149725 1.47262005118965 -0.961771588366546 0.04326628101992364</row>
        <row>1.47262005118965 175.3027412622561 -57.534936861334984 39.347782465031806</row>
        <row>-0.961771588366546 -57.534936861898046 28.752599236757842 -11.407118901711375</row>
        <row>0.04326628101992364 39.34778246509003 -11.407118901579686 22.92613166041486</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="77.16560029207477" rms-held-out="77.16560029207477" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="-89.41859130961353" rms="93.61962183061671" flagged="false"/>
        <position-residual position="T3" samples="393" mean="161.32516835537243" rms="163.69104760127001" flagged="false"/>
        <position-residual position="T4" samples="238" mean="5.630198191352747" rms="28.29572850424429" flagged="false"/>
        <position-residual position="T6" samples="290" mean="-4.019928307296789" rms="28.019795565060736" flagged="false"/>
        <position-residual position="T7" samples="286" mean="-3.196644310900231" rms="27.913574739943325" flagged="false"/>
        <position-residual position="T9" samples="216" mean="40.59072928406696" rms="49.15848272398572" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-0.0196412605204921" sigma="6.675016306612694e-05" unit="rad/s" nominal="0.0"/>
        <physical-parameter name="beta" value="0.00013273745111132217" sigma="9.358719473303661e-08" unit="rad/s per reading unit" nominal="0.00013323124050100454"/>
        <physical-parameter name="delta_1" value="-0.003968701886787757" sigma="0.0017597581489586754" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.0037566023985351935" sigma="0.0006367563643341769" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="epsilon" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="3.137836051191258" sigma="0.0006367563643341769" unit="rad" nominal="3.141592653589793"/>
        <physical-parameter name="alpha_z" value="1.5668276529110647" sigma="0.0017597398199504998" unit="rad" nominal="1.5707963267948966"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GZ" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="14.813193209747416" noise-sigma="14.813193209747416" condition-number="139.11541286603565" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="3.7757398064166012" adequacy-dof="3" adequacy-p="0.28672063706656226" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>-80.71151289550652 -23.987984290178826 20.468977973590842 7459.700067375342</coefficients>
      <covariance>
        <row>0.058343709936002915 0.07780600474124104 -0.04407226938725409 -0.12258446786125059</row>
        <row>0.07780600474124104 16.730525969280873 -0.8148261651075626 -4.889807085283918</row>
        <row>-0.04407226938725409 -0.8148261651038662 31.375011946823957 -24.152543140803516</row>
        <row>-0.12258446786125059 -4.889807085313095 -24.152543140718194 46.19141528801496</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="38.78030728586598" rms-held-out="38.78030728586598" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="-1.48885519071971" rms="14.887826666382168" flagged="false"/>
        <position-residual position="T3" samples="393" mean="12.403825808094664" rms="19.32060008764899" flagged="false"/>
        <position-residual position="T4" samples="238" mean="87.23499601972718" rms="88.48375683497578" flagged="false"/>
        <position-residual position="T6" samples="290" mean="4.200697909505017" rms="15.397290540748616" flagged="false"/>
        <position-residual position="T7" samples="286" mean="-1.8007063164825505" rms="14.922239654540036" flagged="false"/>
        <position-residual position="T9" samples="216" mean="-35.164881315507024" rms="38.157562435289314" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.01081957599196999" sigma="3.312981278271568e-05" unit="rad/s" nominal="0.0"/>
        <physical-parameter name="beta" value="0.0001340524493200567" sigma="1.2199793238079748e-07" unit="rad/s per reading unit" nominal="0.00013323124050100454"/>
        <physical-parameter name="delta_1" value="0.0032156656957833354" sigma="0.0005478057661324427" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.002743934262394553" sigma="0.000752462974278486" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="epsilon" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0"/>
        <physical-parameter name="alpha_x" value="1.5735402610572908" sigma="0.0007524629742784863" unit="rad" nominal="1.5707963267948966"/>
        <physical-parameter name="alpha_z" value="1.5740119803851158" sigma="0.0005478034493929742" unit="rad" nominal="1.5707963267948966"/>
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
        <coefficients>728.495828758315 1666.678970743428 0.0 0.0</coefficients>
      </apply-row>
      <apply-row channel="AY">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
        </features>
        <coefficients>-356.38359151637894 134.48730216498828 1672.4009166565481 0.0</coefficients>
      </apply-row>
      <apply-row channel="AZ">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
        </features>
        <coefficients>-1833.460420184849 1.341286481753899 6.876966572991185 1705.7220988973083</coefficients>
      </apply-row>
      <apply-row channel="GX">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>-427.42408933794206 7387.311649725137 -42.035701199490106 -35.80851004591412</coefficients>
      </apply-row>
      <apply-row channel="GY">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>147.97075245945229 29.898596308713532 7533.55635869911 28.300709013831433</coefficients>
      </apply-row>
      <apply-row channel="GZ">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>-80.71151289550652 -23.987984290178826 20.468977973590842 7459.700067375342</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="63">
        <pinv>
          <row>0.0005999955705650662 5.945066590820636e-20 -1.692716387044818e-20 0.0 0.0 0.0</row>
          <row>-4.8249068027035677e-05 0.0005979427480817174 -3.5398386371304036e-20 0.0 0.0 0.0</row>
          <row>-2.7727771142615335e-07 -2.410728156584699e-06 0.0005862619711888977 0.0 0.0 0.0</row>
          <row>0.0 0.0 0.0 0.00013536629233150204 7.535584329660999e-07 6.469347235554969e-07</row>
          <row>0.0 0.0 0.0 -5.388720701100361e-07 0.00013273780154910813 -5.061691580907377e-07</row>
          <row>0.0 0.0 0.0 4.367728762515325e-07 -3.6180151533486147e-07 0.00013405711629062693</row>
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
