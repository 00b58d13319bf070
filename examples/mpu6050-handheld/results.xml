<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="false" seal="ab637706c9021b471237e7891b9a4c1a470955191337375df3de69620d3504fb">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="51fdd16b9474ce31ea798e895054996993fb89e521e5ca9267c42edef801df8b">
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
    <channel-fit channel="AX" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="0.0" nominal-alpha-z="0.0" degree="1" degree-selection="fixed" residual-sigma="58.543299631923546" noise-sigma="58.543299631923546" condition-number="35.29209521817172" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="1.8670938706651943" adequacy-dof="1" adequacy-p="0.1718082935539319" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>691.7991664021151 1661.9495927105643 0.0 0.0</coefficients>
      <covariance>
        <row>5.650635456861843 0.04098890357257882 0.0 0.0</row>
        <row>0.040988903572576015 0.04324804430143409 0.0 0.0</row>
        <row>0.0 0.0 0.0 0.0</row>
        <row>0.0 0.0 0.0 0.0</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.5551363336526118" rms-held-out="0.5551363336526118" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="0.007056072865793794" rms="58.54330005714867" flagged="false"/>
        <position-residual position="S2" samples="229" mean="-0.06706867604634681" rms="58.543338049691755" flagged="false"/>
        <position-residual position="S3" samples="306" mean="-0.8501030364568578" rms="58.54947144907264" flagged="false"/>
        <position-residual position="S4" samples="347" mean="0.6571242176978558" rms="58.54698748894485" flagged="false"/>
        <position-residual position="S5" samples="442" mean="-0.12876982385358815" rms="58.54344125058515" flagged="false"/>
        <position-residual position="S6" samples="335" mean="-0.12865353349042152" rms="58.54344099491299" flagged="false"/>
        <position-residual position="S7" samples="413" mean="-0.12026515175409713" rms="58.5434231617857" flagged="false"/>
        <position-residual position="S8" samples="402" mean="-0.10416677764374072" rms="58.54339230443299" flagged="false"/>
        <position-residual position="S9" samples="323" mean="1.3318646793759399" rms="58.55844768534553" flagged="false"/>
        <position-residual position="S10" samples="724" mean="-0.3006937581467355" rms="58.54407184787686" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-0.4162576106016682" sigma="0.0014269376875610822" unit="m/s^2" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="0.0006017029664353691" sigma="7.529177605328873e-08" unit="m/s^2 per reading unit" nominal="0.000598550415" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="0.0" sigma="0.0" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="0.0" sigma="0.0" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rate_cross_1" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rate_cross_3" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="AY" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="3.141592653589793" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="56.04922793041096" noise-sigma="56.04922793041096" condition-number="35.29209521817172" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="1.8670938706651943" adequacy-dof="1" adequacy-p="0.1718082935539319" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>-357.42139971896694 3.6812200547301925 1674.783892212049 0.0</coefficients>
      <covariance>
        <row>3.9933789664105555 -0.31177659964799165 0.02997181844472018 0.0</row>
        <row>-0.3117765996479059 5.530342506727584 -0.07213535791672522 0.0</row>
        <row>0.029971818444719196 -0.07213535791672301 0.039805612441097094 0.0</row>
        <row>0.0 0.0 0.0 0.0</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.5367600251935652" rms-held-out="0.5367600251935652" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="0.003066433684978165" rms="56.049228014292716" flagged="false"/>
        <position-residual position="S2" samples="229" mean="-0.24726600926169337" rms="56.04977334543375" flagged="false"/>
        <position-residual position="S3" samples="306" mean="-0.1489743467665221" rms="56.04942591098641" flagged="false"/>
        <position-residual position="S4" samples="347" mean="-0.1583939894671289" rms="56.04945173907644" flagged="false"/>
        <position-residual position="S5" samples="442" mean="0.8141182246472455" rms="56.05514017535646" flagged="false"/>
        <position-residual position="S6" samples="335" mean="-0.42372364595939865" rms="56.050829550714994" flagged="false"/>
        <position-residual position="S7" samples="413" mean="0.8342461012998683" rms="56.05543611597981" flagged="false"/>
        <position-residual position="S8" samples="402" mean="-1.1103777709122369" rms="56.06022556491631" flagged="false"/>
        <position-residual position="S9" samples="323" mean="0.02191483196338595" rms="56.04923221467909" flagged="false"/>
        <position-residual position="S10" samples="724" mean="0.0310729598597419" rms="56.049236543631835" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.21341292925920777" sigma="0.0011953267387530076" unit="m/s^2" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="0.0005970905195576145" sigma="7.086984883399071e-08" unit="m/s^2 per reading unit" nominal="0.000598550415" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-0.002198023364971778" sigma="0.001404195572898774" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="0.0" sigma="0.0" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rate_cross_1" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rate_cross_3" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="3.141592653589793" sigma="0.0" unit="rad" nominal="3.141592653589793" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="1.5685983034299245" sigma="0.0014041955728987742" unit="rad" nominal="1.5707963267948966" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="AZ" kind="accelerometer" reading="lsb" nominal-scale="0.000598550415" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="85.83776623498086" noise-sigma="85.83776623498086" condition-number="35.29209521817172" rank="4" n-samples="7282" dof="1" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="1.8670938706651943" adequacy-dof="1" adequacy-p="0.1718082935539319" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
      </features>
      <coefficients>-1835.2163963690941 5.498531645141737 -1.0578414426181886 1705.9333672978833</coefficients>
      <covariance>
        <row>7.176636653310328 0.04265249408401939 -0.2310636823908486 -0.6942155232091336</row>
        <row>0.04265249408401513 0.43695272004243685 -0.06262073218762286 -0.004329398568641771</row>
        <row>-0.23106368239085584 -0.06262073218762307 0.3924603979115672 0.029965609504293545</row>
        <row>-0.6942155232091338 -0.004329398568642204 0.029965609504292886 0.08341597669696382</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="1.431955507913448" rms-held-out="1.431955507913448" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S1" samples="3761" mean="-0.2658660542801954" rms="85.83817796860578" flagged="false"/>
        <position-residual position="S2" samples="229" mean="-0.3890997802518541" rms="85.83864811872455" flagged="false"/>
        <position-residual position="S3" samples="306" mean="0.041448666088172104" rms="85.83777624218338" flagged="false"/>
        <position-residual position="S4" samples="347" mean="0.3315130558688679" rms="85.83840639898571" flagged="false"/>
        <position-residual position="S5" samples="442" mean="-0.34503433149598095" rms="85.83845968388023" flagged="false"/>
        <position-residual position="S6" samples="335" mean="-0.039790614588484326" rms="85.83777545757013" flagged="false"/>
        <position-residual position="S7" samples="413" mean="2.299200040717551" rms="85.86855322548794" flagged="false"/>
        <position-residual position="S8" samples="402" mean="3.460392237848282" rms="85.90748760527794" flagged="false"/>
        <position-residual position="S9" samples="323" mean="-1.2342061822173491" rms="85.84663870595892" flagged="false"/>
        <position-residual position="S10" samples="724" mean="-1.125491590530146" rms="85.84514455420047" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="1.0757785420330135" sigma="0.0014092958920915695" unit="m/s^2" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="0.0005861862089731764" sigma="9.920575904859643e-08" unit="m/s^2 per reading unit" nominal="0.000598550415" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-0.0032231696204806913" sigma="0.000387493969121492" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-0.0006200953257085399" sigma="0.0003672453182917043" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rate_cross_1" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rate_cross_2" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rate_cross_3" value="0.0" sigma="0.0" unit="(m/s^2)/(rad/s)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="1.5701762314691878" sigma="0.00036724531829170423" unit="rad" nominal="1.5707963267948966" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="1.5675731577940955" sigma="0.00038749378346358035" unit="rad" nominal="1.5707963267948966" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GX" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="0.0" nominal-alpha-z="0.0" degree="1" degree-selection="fixed" residual-sigma="23.779269498152935" noise-sigma="23.779269498152935" condition-number="35.29209521817172" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.17652355564052508" adequacy-dof="3" adequacy-p="0.9812871412553444" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>-427.42408933794206 7385.74958336092 -41.94884313692396 -36.191300281574634</coefficients>
      <covariance>
        <row>0.1503466253299087 0.11309819540534546 -0.052104479164412694 -0.5590359852787808</row>
        <row>0.11309819540534546 183.42975904650655 22.00099019787598 42.443158279381684</row>
        <row>-0.052104479164412694 22.000990197874607 14.480084292947431 1.184063908682454</row>
        <row>-0.5590359852787808 42.443158279384086 1.1840639086831115 32.00556183446294</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.07610908399685985" rms-held-out="0.07610908399685985" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="0.004007308220719735" rms="23.77926983581089" flagged="false"/>
        <position-residual position="T3" samples="393" mean="-0.007067644361414762" rms="23.779270548471064" flagged="false"/>
        <position-residual position="T4" samples="238" mean="0.17245595538893552" rms="23.779894846746814" flagged="false"/>
        <position-residual position="T6" samples="290" mean="0.05543696422635732" rms="23.779334118574244" flagged="false"/>
        <position-residual position="T7" samples="286" mean="-0.039405149049093924" rms="23.779302147698914" flagged="false"/>
        <position-residual position="T9" samples="216" mean="-0.017957353973369134" rms="23.779276278565508" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.05786982882914177" sigma="0.00011925408726283306" unit="rad/s" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="0.00013539206205897088" sigma="2.4781119610105923e-07" unit="rad/s per reading unit" nominal="0.00013323124050100454" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="0.005679639093685551" sigma="0.0005197326895702887" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-0.004900113415461002" sigma="0.0007709765368648751" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GY" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="3.141592653589793" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="27.72993184109891" noise-sigma="27.72993184109891" condition-number="35.29209521817172" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.17652355564052508" adequacy-dof="3" adequacy-p="0.9812871412553444" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>147.97075245945229 33.95217232045193 7532.4855791150785 28.675966412322285</coefficients>
      <covariance>
        <row>0.20445336876149725 1.0352278830053345 -0.8743733406946946 -0.06355512791249832</row>
        <row>1.0352278830053345 149.8901351622507 -57.99129919777877 34.275476542289304</row>
        <row>-0.8743733406946946 -57.99129919777961 33.38853492574366 -12.73078491975879</row>
        <row>-0.06355512791249832 34.275476542288466 -12.730784919758246 21.68794059939598</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.07305633944529644" rms-held-out="0.07305633944529644" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="0.15777461260100437" rms="27.730380681490338" flagged="false"/>
        <position-residual position="T3" samples="393" mean="0.005925034576722165" rms="27.72993247409784" flagged="false"/>
        <position-residual position="T4" samples="238" mean="0.006612670033517337" rms="27.72993262955026" flagged="false"/>
        <position-residual position="T6" samples="290" mean="0.06465884278589079" rms="27.73000722462837" flagged="false"/>
        <position-residual position="T7" samples="286" mean="0.04298045042735911" rms="27.72996515019646" flagged="false"/>
        <position-residual position="T9" samples="216" mean="-0.03199414803404682" rms="27.729950298143336" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-0.019644004033235813" sigma="6.654740326789874e-05" unit="rad/s" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="0.0001327559920236181" sigma="1.0089302912150547e-07" unit="rad/s per reading unit" nominal="0.00013323124050100454" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-0.004507402242166503" sigma="0.0016281575094260678" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-0.0038069542355384403" sigma="0.0006196375491791968" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="3.1377856993542546" sigma="0.000619637549179197" unit="rad" nominal="3.141592653589793" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="1.5662889572149146" sigma="0.0016281392934305572" unit="rad" nominal="1.5707963267948966" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="GZ" kind="gyro" reading="lsb" nominal-scale="0.00013323124050100454" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="1" degree-selection="fixed" residual-sigma="14.813193209747416" noise-sigma="14.813193209747416" condition-number="35.29209521817172" rank="4" n-samples="5552" dof="3" bias-instability="0.0" bias-instability-data="0.0" quantisation-floor="0.0" adequacy-chi2="0.17652355564052508" adequacy-dof="3" adequacy-p="0.9812871412553444" adequate="true">
      <features>
        <item>1</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
      </features>
      <coefficients>-80.71151289550652 -26.042002061204183 18.434679220603975 7464.682909949204</coefficients>
      <covariance>
        <row>0.058343709936002915 0.08897586322002882 -0.04469134495349363 -0.12774724353526412</row>
        <row>0.08897586322002882 17.401396283430444 -4.3577200662582385 -0.6083121117795934</row>
        <row>-0.04469134495349363 -4.357720066257889 35.78355738092072 -26.464991673056485</row>
        <row>-0.12774724353526412 -0.6083121117800544 -26.464991673056318 45.393664659357</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="4" rms-in-sample="0.11158645325440822" rms-held-out="0.11158645325440822" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="T2" samples="368" mean="-0.1649461238140761" rms="14.81411152560518" flagged="false"/>
        <position-residual position="T3" samples="393" mean="0.138545677845084" rms="14.813841094535762" flagged="false"/>
        <position-residual position="T4" samples="238" mean="0.1544966057562592" rms="14.813998861566622" flagged="false"/>
        <position-residual position="T6" samples="290" mean="-0.059368332881563686" rms="14.813312177506289" flagged="false"/>
        <position-residual position="T7" samples="286" mean="0.02843888346614273" rms="14.813220508700995" flagged="false"/>
        <position-residual position="T9" samples="216" mean="0.010223524656646787" rms="14.813196737698563" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="0.01081235152057518" sigma="3.30495427154925e-05" unit="rad/s" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="0.0001339629395198357" sigma="1.207423376815875e-07" unit="rad/s per reading unit" nominal="0.00013323124050100454" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="0.00348868086210678" sigma="0.0005587651649156004" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="0.002469581356141445" sigma="0.0008028255732460677" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="-0.0" sigma="0.0" unit="rad/s/(m/s^2)" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="1.573265908151038" sigma="0.0008028255732460679" unit="rad" nominal="1.5707963267948966" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="1.5742849970186557" sigma="0.0005587622300385137" unit="rad" nominal="1.5707963267948966" coverage-factor="2.0"/>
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
        <coefficients>691.7991664021151 1661.9495927105643 0.0 0.0</coefficients>
      </apply-row>
      <apply-row channel="AY">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
        </features>
        <coefficients>-357.42139971896694 3.6812200547301925 1674.783892212049 0.0</coefficients>
      </apply-row>
      <apply-row channel="AZ">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
        </features>
        <coefficients>-1835.2163963690941 5.498531645141737 -1.0578414426181886 1705.9333672978833</coefficients>
      </apply-row>
      <apply-row channel="GX">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>-427.42408933794206 7385.74958336092 -41.94884313692396 -36.191300281574634</coefficients>
      </apply-row>
      <apply-row channel="GY">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>147.97075245945229 33.95217232045193 7532.4855791150785 28.675966412322285</coefficients>
      </apply-row>
      <apply-row channel="GZ">
        <features>
          <item>1</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
        </features>
        <coefficients>-80.71151289550652 -26.042002061204183 18.434679220603975 7464.682909949204</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="63">
        <pinv>
          <row>0.0006017029664353721 1.69876566629112e-18 1.9431589176168504e-18 0.0 0.0 0.0</row>
          <row>-1.3225593088969082e-06 0.0005970919619242347 -1.1019441692988706e-18 0.0 0.0 0.0</row>
          <row>-1.9402175509438463e-06 3.7025398206247007e-07 0.0005861893665776343 0.0 0.0 0.0</row>
          <row>0.0 0.0 0.0 0.00013539471682449922 7.524214571562113e-07 6.535487842623524e-07</row>
          <row>0.0 0.0 0.0 -6.120865646376757e-07 0.00013275614926517052 -5.129572323712459e-07</row>
          <row>0.0 0.0 0.0 4.7386247436981004e-07 -3.2522780865776846e-07 0.0001339677100802161</row>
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
  <verdict>
    <channels>
      <channel-verdict channel="AX">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="AY">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="AZ">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="GX">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="GY">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="GZ">
        <failed-parameters/>
      </channel-verdict>
    </channels>
  </verdict>
</results>
