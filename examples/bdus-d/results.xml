<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="964e134a5686850a92dcf8bf225a651a4cb2c5e02c1015e9740ddfccd5b4f1c2">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="fd5d2b84147ae0bf820779956f605662e998ed8f3ebdcc996057ce1a9ee153a8" test-date="2026-11-20">
    <service-file path="service.xml" sha256="ed32d811068df35506ea89c5d692c2141ec58bfc86ee96c128d7fb60124d1c7a"/>
    <raw-files>
      <file-hash path="SIMULATED" sha256="34fe6410e5f652e14c8e1dd8e7c06975c0cd89027a9c77dac76861231c95ce3a"/>
      <file-hash path="bdus_d_run.txt" sha256="8862ad49d1fd30c02f8e01b64135026ccf7f62758e47c37582a2670b43d6f467"/>
    </raw-files>
    <device id="bdus_d" type="DTG rate-sensor unit" model="BDUS-D" serial="0001" description="DTG1 spin axis along (1,1,0)/sqrt(2) senses G1 = (1,-1,0)/sqrt(2) and G2 = z; DTG2 spin axis along (1,-1,0)/sqrt(2) senses G3 = (1,1,0)/sqrt(2) and G4 = z."/>
    <stand name="three-axis rate table" latitude="0.9731222870834544" g="9.81552" earth-rate="7.292115e-05" gravity-convention="gravity" dynamic-kinematics="instantaneous" stand-error-model="both">
      <lever-arm>0.0 0.0 0.0</lever-arm>
      <accuracy g="2e-05" earth-rate="1e-10" rate="1e-05" latitude="4.84813681109536e-06" psi-i="1.454441043328608e-05" psi-m="1.454441043328608e-05" psi-o="1.454441043328608e-05" chi="1e-06"/>
      <sequence>
        <axis-rotation axis="1" angle="O" sign="1"/>
        <axis-rotation axis="2" angle="M" sign="1"/>
        <axis-rotation axis="1" angle="I" sign="1"/>
      </sequence>
    </stand>
    <plan>
      <plan-position index="1" name="S01" kind="static" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="2" name="S02" kind="static" psi-i="1.5707963267948966" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="3" name="S03" kind="static" psi-i="3.141592653589793" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="4" name="S04" kind="static" psi-i="4.71238898038469" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="5" name="S05" kind="static" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="6" name="S06" kind="static" psi-i="1.5707963267948966" psi-m="3.141592653589793" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="7" name="S07" kind="static" psi-i="3.141592653589793" psi-m="3.141592653589793" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="8" name="S08" kind="static" psi-i="4.71238898038469" psi-m="3.141592653589793" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="9" name="S09" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="10" name="S10" kind="static" psi-i="1.5707963267948966" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="11" name="S11" kind="static" psi-i="3.141592653589793" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="12" name="S12" kind="static" psi-i="4.71238898038469" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="13" name="S13" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="14" name="S14" kind="static" psi-i="1.5707963267948966" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="15" name="S15" kind="static" psi-i="3.141592653589793" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="16" name="S16" kind="static" psi-i="4.71238898038469" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="17" name="S17" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="18" name="S18" kind="static" psi-i="1.5707963267948966" psi-m="1.5707963267948966" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="19" name="S19" kind="static" psi-i="3.141592653589793" psi-m="1.5707963267948966" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="20" name="S20" kind="static" psi-i="4.71238898038469" psi-m="1.5707963267948966" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="21" name="S21" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="22" name="S22" kind="static" psi-i="1.5707963267948966" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="23" name="S23" kind="static" psi-i="3.141592653589793" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="24" name="S24" kind="static" psi-i="4.71238898038469" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.0" total-angle="0.0" duration="10.0" settle-time="5.0"/>
      <plan-position index="25" name="D001" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="26" name="D002" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="27" name="D003" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="28" name="D004" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="29" name="D005" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="30" name="D006" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="31" name="D007" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="32" name="D008" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="33" name="D009" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="34" name="D010" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="35" name="D011" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="36" name="D012" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="37" name="D013" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="38" name="D014" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="39" name="D015" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="40" name="D016" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="41" name="D017" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="42" name="D018" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="43" name="D019" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="44" name="D020" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="45" name="D021" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="46" name="D022" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="47" name="D023" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="48" name="D024" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="49" name="D025" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="50" name="D026" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="51" name="D027" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="52" name="D028" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="53" name="D029" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="54" name="D030" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="55" name="D031" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="56" name="D032" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="57" name="D033" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="58" name="D034" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="59" name="D035" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="60" name="D036" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="61" name="D037" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="62" name="D038" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="63" name="D039" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="64" name="D040" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="65" name="D041" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="66" name="D042" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="67" name="D043" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="68" name="D044" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="69" name="D045" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="70" name="D046" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="71" name="D047" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="72" name="D048" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="73" name="D049" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="74" name="D050" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="75" name="D051" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="76" name="D052" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="77" name="D053" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="78" name="D054" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="79" name="D055" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="80" name="D056" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="81" name="D057" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="82" name="D058" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="83" name="D059" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="84" name="D060" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="85" name="D061" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="86" name="D062" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="87" name="D063" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="88" name="D064" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="89" name="D065" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="90" name="D066" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="91" name="D067" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="92" name="D068" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="93" name="D069" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="94" name="D070" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="95" name="D071" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="96" name="D072" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="97" name="D073" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="98" name="D074" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="99" name="D075" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="100" name="D076" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="101" name="D077" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="102" name="D078" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="103" name="D079" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="104" name="D080" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="105" name="D081" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="106" name="D082" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="107" name="D083" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="108" name="D084" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="109" name="D085" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="110" name="D086" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="111" name="D087" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="112" name="D088" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="113" name="D089" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="114" name="D090" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="115" name="D091" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="116" name="D092" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="117" name="D093" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="118" name="D094" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="119" name="D095" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="120" name="D096" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="121" name="D097" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="122" name="D098" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-0.08726646259971647" total-angle="0.0" duration="72.0" settle-time="5.0"/>
      <plan-position index="123" name="D099" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="124" name="D100" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="125" name="D101" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="126" name="D102" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="127" name="D103" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="128" name="D104" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
    </plan>
    <protocol language="en" operator="Demo operator" organisation="strapcal example">
      <approvers>
        <approver role="QA engineer" name="Demo QA"/>
      </approvers>
    </protocol>
    <certificate number="SC-2025-0001-0017" issued="2025-02-05" test-start="2025-02-03" test-end="2025-02-04" location="Room 101, rate-table hall" decision-rule="simple" received="2025-01-28">
      <laboratory name="Demo calibration laboratory" address="1 Example Street, Moscow" accreditation="RA.RU.000000 (demo)" country="RU"/>
      <customer name="Demo customer" address="2 Example Avenue, Moscow" accreditation="" country=""/>
      <references>
        <reference-instrument role="stand" name="three-axis rate table (demo)" serial="RT-0001" certificate="DEMO-RT-2024-117" due="2025-12-31"/>
        <reference-instrument role="thermometer" name="room thermometer (demo)" serial="TH-42" certificate="DEMO-TH-2023-009" due="2026-01-31"/>
      </references>
      <environment temperature-min="293.65" temperature-max="294.95" humidity-min="38.0" humidity-max="45.0"/>
      <deviations>
        <item>Demo: no deviations from the procedure other than those listed from the data.</item>
      </deviations>
    </certificate>
    <logged-temperature minimum="298.15" mean="298.15" maximum="298.15" samples="56280"/>
  </header>
  <quality>
    <position-quality position="S01" source="bdus_d_run.txt line 1" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S02" source="bdus_d_run.txt line 207" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S03" source="bdus_d_run.txt line 413" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S04" source="bdus_d_run.txt line 619" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S05" source="bdus_d_run.txt line 825" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S06" source="bdus_d_run.txt line 1031" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S07" source="bdus_d_run.txt line 1237" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S08" source="bdus_d_run.txt line 1443" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S09" source="bdus_d_run.txt line 1649" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S10" source="bdus_d_run.txt line 1855" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S11" source="bdus_d_run.txt line 2061" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S12" source="bdus_d_run.txt line 2267" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S13" source="bdus_d_run.txt line 2473" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S14" source="bdus_d_run.txt line 2679" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S15" source="bdus_d_run.txt line 2885" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S16" source="bdus_d_run.txt line 3091" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S17" source="bdus_d_run.txt line 3297" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S18" source="bdus_d_run.txt line 3503" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S19" source="bdus_d_run.txt line 3709" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S20" source="bdus_d_run.txt line 3915" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S21" source="bdus_d_run.txt line 4121" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S22" source="bdus_d_run.txt line 4327" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S23" source="bdus_d_run.txt line 4533" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S24" source="bdus_d_run.txt line 4739" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200" expected="200" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D001" source="bdus_d_run.txt line 4945" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D002" source="bdus_d_run.txt line 6391" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D003" source="bdus_d_run.txt line 7837" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D004" source="bdus_d_run.txt line 8203" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D005" source="bdus_d_run.txt line 8569" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D006" source="bdus_d_run.txt line 8695" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D007" source="bdus_d_run.txt line 8821" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D008" source="bdus_d_run.txt line 8887" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D009" source="bdus_d_run.txt line 8953" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D010" source="bdus_d_run.txt line 10399" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D011" source="bdus_d_run.txt line 11845" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D012" source="bdus_d_run.txt line 12211" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D013" source="bdus_d_run.txt line 12577" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D014" source="bdus_d_run.txt line 12703" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D015" source="bdus_d_run.txt line 12829" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D016" source="bdus_d_run.txt line 12895" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D017" source="bdus_d_run.txt line 12961" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D018" source="bdus_d_run.txt line 14407" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D019" source="bdus_d_run.txt line 15853" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D020" source="bdus_d_run.txt line 16219" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D021" source="bdus_d_run.txt line 16585" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D022" source="bdus_d_run.txt line 16711" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D023" source="bdus_d_run.txt line 16837" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D024" source="bdus_d_run.txt line 16903" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D025" source="bdus_d_run.txt line 16969" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D026" source="bdus_d_run.txt line 18415" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D027" source="bdus_d_run.txt line 19861" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D028" source="bdus_d_run.txt line 20227" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D029" source="bdus_d_run.txt line 20593" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D030" source="bdus_d_run.txt line 20719" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D031" source="bdus_d_run.txt line 20845" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D032" source="bdus_d_run.txt line 20911" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D033" source="bdus_d_run.txt line 20977" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D034" source="bdus_d_run.txt line 22423" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D035" source="bdus_d_run.txt line 23869" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D036" source="bdus_d_run.txt line 24235" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D037" source="bdus_d_run.txt line 24601" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D038" source="bdus_d_run.txt line 24727" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D039" source="bdus_d_run.txt line 24853" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D040" source="bdus_d_run.txt line 24919" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D041" source="bdus_d_run.txt line 24985" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D042" source="bdus_d_run.txt line 26431" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D043" source="bdus_d_run.txt line 27877" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D044" source="bdus_d_run.txt line 28243" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D045" source="bdus_d_run.txt line 28609" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D046" source="bdus_d_run.txt line 28735" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D047" source="bdus_d_run.txt line 28861" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D048" source="bdus_d_run.txt line 28927" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D049" source="bdus_d_run.txt line 28993" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D050" source="bdus_d_run.txt line 30439" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D051" source="bdus_d_run.txt line 31885" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D052" source="bdus_d_run.txt line 32251" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D053" source="bdus_d_run.txt line 32617" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D054" source="bdus_d_run.txt line 32743" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D055" source="bdus_d_run.txt line 32869" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D056" source="bdus_d_run.txt line 32935" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D057" source="bdus_d_run.txt line 33001" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D058" source="bdus_d_run.txt line 34447" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D059" source="bdus_d_run.txt line 35893" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D060" source="bdus_d_run.txt line 36259" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D061" source="bdus_d_run.txt line 36625" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D062" source="bdus_d_run.txt line 36751" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D063" source="bdus_d_run.txt line 36877" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D064" source="bdus_d_run.txt line 36943" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D065" source="bdus_d_run.txt line 37009" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D066" source="bdus_d_run.txt line 38455" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D067" source="bdus_d_run.txt line 39901" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D068" source="bdus_d_run.txt line 40267" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D069" source="bdus_d_run.txt line 40633" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D070" source="bdus_d_run.txt line 40759" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D071" source="bdus_d_run.txt line 40885" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D072" source="bdus_d_run.txt line 40951" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D073" source="bdus_d_run.txt line 41017" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D074" source="bdus_d_run.txt line 42463" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D075" source="bdus_d_run.txt line 43909" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D076" source="bdus_d_run.txt line 44275" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D077" source="bdus_d_run.txt line 44641" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D078" source="bdus_d_run.txt line 44767" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D079" source="bdus_d_run.txt line 44893" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D080" source="bdus_d_run.txt line 44959" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D081" source="bdus_d_run.txt line 45025" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D082" source="bdus_d_run.txt line 46471" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D083" source="bdus_d_run.txt line 47917" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D084" source="bdus_d_run.txt line 48283" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D085" source="bdus_d_run.txt line 48649" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D086" source="bdus_d_run.txt line 48775" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D087" source="bdus_d_run.txt line 48901" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D088" source="bdus_d_run.txt line 48967" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D089" source="bdus_d_run.txt line 49033" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D090" source="bdus_d_run.txt line 50479" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D091" source="bdus_d_run.txt line 51925" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D092" source="bdus_d_run.txt line 52291" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D093" source="bdus_d_run.txt line 52657" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D094" source="bdus_d_run.txt line 52783" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D095" source="bdus_d_run.txt line 52909" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D096" source="bdus_d_run.txt line 52975" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D097" source="bdus_d_run.txt line 53041" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D098" source="bdus_d_run.txt line 54487" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440" expected="1440" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D099" source="bdus_d_run.txt line 55933" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D100" source="bdus_d_run.txt line 56299" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360" expected="360" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D101" source="bdus_d_run.txt line 56665" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D102" source="bdus_d_run.txt line 56791" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120" expected="120" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D103" source="bdus_d_run.txt line 56917" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D104" source="bdus_d_run.txt line 56983" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60" expected="60" duplicates="0" backwards="0" saturated="0"/>
  </quality>
  <fits>
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.539230920811101" noise-sigma="4.474242306928127" condition-number="13.997208811617382" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.42330590765588677" quantisation-floor="7.019006644447716e-173" adequacy-chi2="45.25830150902513" adequacy-dof="105" adequacy-p="0.9999999425325834" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
        <item>w_x^2</item>
        <item>w_x*w_y</item>
        <item>w_x*w_z</item>
        <item>w_y^2</item>
        <item>w_y*w_z</item>
        <item>w_z^2</item>
        <item>w_x^3</item>
        <item>w_x^2*w_y</item>
        <item>w_x^2*w_z</item>
        <item>w_x*w_y^2</item>
        <item>w_x*w_y*w_z</item>
        <item>w_x*w_z^2</item>
        <item>w_y^3</item>
        <item>w_y^2*w_z</item>
        <item>w_y*w_z^2</item>
        <item>w_z^3</item>
      </features>
      <coefficients>-1.2349037473844213 -0.03823595583507289 0.06599645351536597 -0.12727166714080348 141421.43243908565 -141337.9068539633 60.06939762862692 7.328907438581106 -14.376046928130378 -0.3885782148763056 7.127266279435919 0.004684624418571711 0.046447338438245826 12.68451159403498 -38.20181435619228 0.3436902501043492 38.927798863863316 -1.0791539872790108 0.006067743923743488 -13.006402548869541 0.15195802787057014 0.34900978515621295 -0.0015485709893624832</coefficients>
      <covariance>
        <row>0.008075049623420611 0.00047872243186016823 0.0001358480964745213 0.00026232052944486037 3.101188466944118e-05 7.907686611078062e-05 1.8304582518921052e-05 -0.0031788221821083614 0.00012318843911257712 0.003814224309003581 -0.003097865234543701 -0.00011100137260844914 -0.003739366960426166 -1.4230690209909916e-05 3.265845023932933e-05 4.5997792008653126e-05 3.0100430657906648e-05 -5.663507634493232e-05 -2.0039137019512302e-05 -1.3120401883084076e-05 1.3728569915233948e-06 4.6029029926405574e-05 -4.566676790609361e-06</row>
        <row>0.00047872243186016823 0.00020918662591313885 1.6055709495113348e-06 -1.7498228196330607e-05 1.289012353183921e-05 -1.993273465165745e-06 1.2931602341380091e-06 -0.0001401683357992109 8.779330410201182e-05 0.0007621026168451777 0.00011745869236376769 -0.0006648976779076968 -0.00010115444677742665 -1.4942645212904158e-06 3.06479254196654e-06 3.962865892285419e-06 2.1527731135874404e-06 -5.078479545693494e-06 -1.947696343661339e-06 -1.2499046916286586e-06 4.87966044663232e-07 3.916021828433094e-06 -3.10848791921891e-07</row>
        <row>0.0001358480964745213 1.6055709495113348e-06 0.00019846954362858908 -2.1706264209132817e-07 -1.9858621377545595e-06 8.436018784500126e-06 -1.0687688115562932e-06 -3.820286206360387e-05 0.0013185098690280772 -0.00017269631413210522 2.3353672921818855e-05 0.0005771050872937784 7.979399424146567e-05 -6.329004615893088e-07 1.0438860985237637e-06 2.157613993375124e-06 1.3216219671334942e-06 -2.5172522155609603e-06 -1.0109697680319202e-06 -1.015066126893475e-06 -7.243866949733969e-08 1.7479260550407427e-06 -2.0735865775017997e-07</row>
        <row>0.00026232052944486037 -1.7498228196330607e-05 -2.1706264209132827e-07 0.00024017767573389029 1.8015251123648921e-06 1.9518487888682906e-06 1.6143272002769077e-06 -0.00014031443136967934 -0.0001961809583577214 0.0015581428293504089 -8.693461514666797e-05 0.0008073738083965853 -1.4446547170999821e-05 -4.513247047479474e-07 1.1637069466516652e-06 1.6037699921259375e-06 1.3141320966290348e-06 -2.351502012801087e-06 -9.557280601020005e-07 -5.003413760265374e-07 -7.475936542687269e-07 2.0151691316588194e-06 -7.150958837259255e-07</row>
        <row>3.101188466944118e-05 1.289012353183921e-05 -1.9858621377545595e-06 1.8015251123648921e-06 2.096509919721041 -0.22575709913027092 0.18970808714850262 7.526604635820485e-05 -0.00020612820105684975 0.00010248825430700231 0.00012629647854484614 -0.0001599929534309807 3.0165284231848073e-05 -0.2735605886249753 0.4504071862308144 0.6729177106660188 0.3689423594408057 -0.8007986056603605 -0.349155087190186 -0.19542329328864738 0.03699295668981459 0.6459173115615885 -0.04500269874175138</row>
        <row>7.907686611078062e-05 -1.993273465165745e-06 8.436018784500126e-06 1.9518487888682906e-06 -0.22575709913027092 2.0943943758530637 0.2504774903886541 -0.00014538957298898382 0.00023201066961103068 0.00011352829023314528 -6.171215455472204e-05 -0.00015434152872683223 3.757371947966315e-05 -0.19592933377168759 0.3428027653424089 0.6255264537270507 0.41964262551280346 -0.7631252335487572 -0.26186198800869864 -0.27857352282030445 0.01298315652249437 0.5214970738353972 -0.06213969590446656</row>
        <row>1.8304582518921052e-05 1.2931602341380091e-06 -1.0687688115562932e-06 1.6143272002769077e-06 0.18970808714850262 0.2504774903886541 2.67698100865896 -1.083871848743738e-05 -5.288840425564613e-06 0.0002598729950299805 9.87247929661407e-06 -0.00025188083165471353 1.2950941841070066e-05 -0.04682136548365164 0.1580061147457438 0.10511676021914892 0.17488088801689908 -0.28192925600803065 -0.07385956482432642 -0.062214486541564355 -0.1264696935086243 0.22508150841754115 -0.15318446709657169</row>
        <row>-0.0031788221821083614 -0.0001401683357992109 -3.820286206360387e-05 -0.00014031443136967934 7.526604635820485e-05 -0.00014538957298898382 -1.083871848743738e-05 0.05891529712622436 0.009681628179292918 -0.03478114571139044 -0.013240696675881578 0.01829851528069612 -0.006118881963768856 1.7769302565058337e-05 -4.025145436247863e-05 -2.7022470088355625e-05 -1.2826765924668909e-05 4.534915492911116e-05 8.187014761315559e-06 1.3749274438784855e-05 -1.2688010843929346e-05 -2.3373450869569183e-05 2.7683359018271776e-06</row>
        <row>0.00012318843911257712 8.779330410201185e-05 0.0013185098690280772 -0.0001961809583577214 -0.00020612820105684975 0.00023201066961103068 -5.288840425564613e-06 0.009681628179292918 0.42060540348813497 0.11443782621779801 0.01807972166742927 -0.10967293876716036 -0.029999765740792248 -4.77359991054982e-06 2.71101315504122e-05 5.436668233301072e-05 -4.530447179459398e-05 -5.849055367512409e-05 -4.4174426785087266e-05 -3.344299886846374e-06 3.55379809041595e-06 3.951444652071221e-05 1.5027188722201162e-08</row>
        <row>0.003814224309003581 0.0007621026168451777 -0.00017269631413210522 0.0015581428293504089 0.00010248825430700231 0.00011352829023314528 0.0002598729950299805 -0.03478114571139044 0.11443782621779801 0.6554537824650009 0.004983763406258113 -0.07058914042309601 -0.10972121623506088 -3.322295119187283e-05 8.078793181497883e-05 0.00018847022769115056 4.478460156491714e-05 -0.00026176579731203374 -8.752891115951918e-05 -2.857672008353534e-05 7.055234855217426e-06 0.00014456148141786575 -1.135455237530178e-05</row>
        <row>-0.003097865234543701 0.00011745869236376769 2.3353672921818855e-05 -8.693461514666797e-05 0.00012629647854484614 -6.171215455472204e-05 9.87247929661407e-06 -0.013240696675881578 0.01807972166742927 0.004983763406258113 0.11159362274378182 -0.02051003956007399 -0.0209533979830473 -9.434928228834909e-06 2.5774440905021102e-05 1.7747728587314325e-05 2.1045342409330876e-05 -2.9273175099804985e-05 -5.661782110816591e-06 -3.099276731375488e-05 7.173901764512625e-06 1.6566969826688464e-05 -2.393358584649818e-06</row>
        <row>-0.00011100137260844914 -0.0006648976779076968 0.0005771050872937784 0.0008073738083965853 -0.0001599929534309807 -0.00015434152872683223 -0.00025188083165471353 0.01829851528069612 -0.10967293876716036 -0.07058914042309601 -0.02051003956007399 0.6361959438704039 -0.005240939372666384 4.488888033721142e-05 -0.00010651657680780618 -0.00025528533931756727 -7.757633532275648e-05 0.0003146809893797866 0.0001580224705823889 4.304231458288098e-05 -8.486042572580609e-05 -0.00023316966934548022 9.819888044570023e-06</row>
        <row>-0.003739366960426166 -0.00010115444677742665 7.979399424146566e-05 -1.4446547170999818e-05 3.0165284231848073e-05 3.757371947966315e-05 1.2950941841070066e-05 -0.006118881963768856 -0.029999765740792248 -0.10972121623506088 -0.0209533979830473 -0.005240939372666385 0.1645459846205192 -9.264873505650742e-06 1.7928709389902233e-05 6.228559373568997e-06 2.0290407738353576e-05 -3.508578362666292e-06 1.3923886429197252e-05 -5.082679003198479e-06 8.434034269368102e-07 -1.0892984580968105e-05 -3.7558014994574445e-06</row>
        <row>-1.4230690209909916e-05 -1.4942645212904158e-06 -6.329004615893088e-07 -4.513247047479474e-07 -0.2735605886249753 -0.19592933377168759 -0.04682136548365164 1.7769302565058337e-05 -4.77359991054982e-06 -3.322295119187283e-05 -9.434928228834909e-06 4.488888033721142e-05 -9.264873505650742e-06 0.08322094194796627 -0.11279427485559937 -0.196693106857129 -0.10561554716275202 0.2143124629726226 0.10204216979966448 0.04872277898185361 0.004851944852952797 -0.17565436641021617 0.011126970421310743</row>
        <row>3.265845023932933e-05 3.06479254196654e-06 1.0438860985237637e-06 1.1637069466516652e-06 0.4504071862308144 0.3428027653424089 0.1580061147457438 -4.025145436247863e-05 2.71101315504122e-05 8.078793181497883e-05 2.5774440905021102e-05 -0.00010651657680780618 1.7928709389902233e-05 -0.11279427485559937 0.6527186746022396 0.9576761701262217 0.37004040018619444 -0.9333949048839787 -0.7375884920549396 -0.1239577677761221 -0.10348071922390914 0.5485066760259015 -0.03952600221933597</row>
        <row>4.5997792008653126e-05 3.962865892285419e-06 2.1576139933751244e-06 1.6037699921259375e-06 0.6729177106660188 0.6255264537270507 0.1051167602191489 -2.7022470088355625e-05 5.436668233301071e-05 0.00018847022769115054 1.7747728587314325e-05 -0.00025528533931756727 6.228559373568996e-06 -0.196693106857129 0.9576761701262217 9.661837309176644 1.148330835147864 -6.6660835002456995 -8.093325094548812 -0.1967562584623188 -3.6059602485560243 5.084439374293697 -0.1312427609722857</row>
        <row>3.0100430657906648e-05 2.1527731135874404e-06 1.3216219671334942e-06 1.3141320966290348e-06 0.3689423594408057 0.41964262551280346 0.17488088801689908 -1.2826765924668909e-05 -4.530447179459398e-05 4.478460156491714e-05 2.1045342409330876e-05 -7.757633532275648e-05 2.0290407738353576e-05 -0.10561554716275202 0.37004040018619444 1.148330835147864 0.6141506676251693 -0.8982182635808789 -0.9022105932856391 -0.10512953867032891 -0.33860455248485793 0.7054481480993204 -0.04423731539794633</row>
        <row>-5.663507634493232e-05 -5.078479545693494e-06 -2.5172522155609603e-06 -2.351502012801087e-06 -0.8007986056603605 -0.7631252335487572 -0.28192925600803065 4.534915492911116e-05 -5.849055367512409e-05 -0.00026176579731203374 -2.9273175099804985e-05 0.0003146809893797866 -3.508578362666292e-06 0.2143124629726226 -0.9333949048839787 -6.6660835002456995 -0.8982182635808789 5.767411762977598 5.66978663685727 0.2310663185673383 2.327935906044933 -3.840077796125902 0.12421622371772408</row>
        <row>-2.0039137019512302e-05 -1.947696343661339e-06 -1.0109697680319202e-06 -9.557280601020005e-07 -0.349155087190186 -0.26186198800869864 -0.07385956482432642 8.187014761315559e-06 -4.4174426785087266e-05 -8.752891115951919e-05 -5.661782110816591e-06 0.0001580224705823889 1.3923886429197252e-05 0.10204216979966448 -0.7375884920549396 -8.093325094548812 -0.9022105932856391 5.66978663685727 7.364425173263409 0.1057583305213136 3.0767765894293713 -4.159245477764396 0.07199001861528642</row>
        <row>-1.3120401883084076e-05 -1.2499046916286586e-06 -1.015066126893475e-06 -5.003413760265374e-07 -0.19542329328864738 -0.27857352282030445 -0.062214486541564355 1.3749274438784855e-05 -3.344299886846374e-06 -2.857672008353534e-05 -3.099276731375488e-05 4.304231458288098e-05 -5.082679003198479e-06 0.04872277898185361 -0.1239577677761221 -0.1967562584623188 -0.10512953867032891 0.2310663185673383 0.1057583305213136 0.11207642873461496 -0.0032956761859732823 -0.16878512001516527 0.015463680719373363</row>
        <row>1.3728569915233948e-06 4.879660446632321e-07 -7.243866949733969e-08 -7.475936542687268e-07 0.03699295668981459 0.012983156522494373 -0.1264696935086243 -1.2688010843929346e-05 3.5537980904159506e-06 7.055234855217429e-06 7.1739017645126244e-06 -8.486042572580609e-05 8.434034269368106e-07 0.004851944852952797 -0.10348071922390914 -3.6059602485560243 -0.33860455248485793 2.327935906044933 3.0767765894293713 -0.0032956761859732823 2.018272867833387 -1.9744577875616636 0.03480627528759992</row>
        <row>4.6029029926405574e-05 3.916021828433094e-06 1.7479260550407427e-06 2.0151691316588194e-06 0.6459173115615885 0.5214970738353972 0.22508150841754113 -2.3373450869569183e-05 3.9514446520712205e-05 0.00014456148141786575 1.6566969826688464e-05 -0.00023316966934548022 -1.0892984580968105e-05 -0.17565436641021617 0.5485066760259015 5.084439374293697 0.7054481480993204 -3.840077796125902 -4.159245477764396 -0.16878512001516527 -1.9744577875616636 3.3887764736037256 -0.11038492353308371</row>
        <row>-4.566676790609361e-06 -3.10848791921891e-07 -2.0735865775017997e-07 -7.150958837259256e-07 -0.04500269874175138 -0.06213969590446656 -0.15318446709657169 2.7683359018271776e-06 1.502718872220119e-08 -1.135455237530178e-05 -2.393358584649818e-06 9.819888044570023e-06 -3.7558014994574445e-06 0.011126970421310743 -0.03952600221933597 -0.1312427609722857 -0.04423731539794633 0.12421622371772408 0.07199001861528642 0.015463680719373363 0.03480627528759992 -0.11038492353308371 0.09543503195696432</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="14.542810717699643" rms-held-out="15.459991944326557" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="13.711478918090247" rms-held-out="17.467998813016838" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.5383033001653" rms-held-out="4.558546639277587" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.5877550570416483" rms="4.227180621534645" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.8494092093913999" rms="4.8944122226268325" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.14217475008012848" rms="4.249375090476286" flagged="false"/>
        <position-residual position="S04" samples="200" mean="1.0250104597936414" rms="4.710684286033863" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9575625003145714" rms="4.279547399201077" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.6097968865917345" rms="4.399002982824286" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.387632689348127" rms="4.59785103084596" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.20039827923332432" rms="4.418929108994585" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.11567309476409804" rms="4.364089855267912" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.9349887044262797" rms="4.247187761025492" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.6894196627993496" rms="4.600782484692616" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.08508148650649083" rms="4.451181175749439" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.27461217338828003" rms="4.3760012392334895" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.5297961472654427" rms="4.768590877571413" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.27913425240762635" rms="4.667193046239587" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.6897259562863196" rms="4.148653021737909" flagged="false"/>
        <position-residual position="S17" samples="200" mean="-0.03482809385003183" rms="4.5109658606690015" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.2982555048640183" rms="4.886978242859456" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.11391840499948813" rms="4.600407851810275" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.37765418330743206" rms="4.605325469732795" flagged="false"/>
        <position-residual position="S21" samples="200" mean="0.7308890666731296" rms="4.281424859527762" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.17693702472982098" rms="4.4495035353082075" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.020364438322019396" rms="4.55504003389083" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.5775383462400558" rms="4.464339317455349" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.07361680101712409" rms="4.538842237428827" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.242941034535761" rms="4.4761948547141905" flagged="false"/>
        <position-residual position="D003" samples="360" mean="0.5229211647019838" rms="4.483545707991603" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.3932625489323982" rms="4.327796885566649" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.5834949878044426" rms="4.345403868712764" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.1821242950099986" rms="4.230109825827345" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.1307070876355283" rms="4.571805170407569" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.33303472690749913" rms="4.498030085459088" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="0.36427188316520187" rms="4.663321446794685" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.7598340781660227" rms="4.484561429924349" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.053629773879947606" rms="4.456039894563293" flagged="false"/>
        <position-residual position="D012" samples="360" mean="0.21059587657509837" rms="4.494172261990519" flagged="false"/>
        <position-residual position="D013" samples="120" mean="1.4606925072148442" rms="4.873640212596154" flagged="false"/>
        <position-residual position="D014" samples="120" mean="1.0071076617750805" rms="5.047327311801633" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.46622401900822297" rms="4.736407359730118" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.37316083832411095" rms="4.025203064072108" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.19449039896426257" rms="4.604137730845951" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.606249611470048" rms="4.5291191032089495" flagged="false"/>
        <position-residual position="D019" samples="360" mean="-0.6427234600123484" rms="4.3139157009250795" flagged="false"/>
        <position-residual position="D020" samples="360" mean="0.17540673476469237" rms="4.4054478189967705" flagged="false"/>
        <position-residual position="D021" samples="120" mean="1.0095533375861123" rms="4.620097666909941" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.1271873099321965" rms="4.470462704357792" flagged="false"/>
        <position-residual position="D023" samples="60" mean="2.5410117337596603" rms="5.550435274770979" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-2.9593274530488998" rms="5.342706743563469" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.028526300304292818" rms="4.671390648152716" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.03362476083566435" rms="4.474905095286465" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.13617055114445975" rms="4.2527161021337" flagged="false"/>
        <position-residual position="D028" samples="360" mean="0.0025734480877872556" rms="4.629826760420022" flagged="false"/>
        <position-residual position="D029" samples="120" mean="1.7516103133093566" rms="4.66395310747305" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-1.8624243838712573" rms="5.120519785023155" flagged="false"/>
        <position-residual position="D031" samples="60" mean="2.1811531867133453" rms="5.366959371919572" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-2.6113090761355124" rms="4.824065647614406" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="0.6646481400572535" rms="4.503223753393902" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.3769597021669382" rms="4.475657430811346" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.03327426629605412" rms="4.509282990453829" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.7999472657193323" rms="4.7879927335754875" flagged="false"/>
        <position-residual position="D037" samples="120" mean="1.0283566425817199" rms="4.84846999033614" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-1.4494694626367775" rms="4.59513061823292" flagged="false"/>
        <position-residual position="D039" samples="60" mean="2.883468424664912" rms="5.476087556461792" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-1.2935239726855343" rms="4.858021974221072" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="0.1773675859487298" rms="4.358304052880087" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="-0.3782448393874134" rms="4.429660169155127" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.08632147086828468" rms="4.344124944592688" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.37767140069100336" rms="4.639189369573916" flagged="false"/>
        <position-residual position="D045" samples="120" mean="2.1645686871214167" rms="5.109991113685254" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-1.3075817517173647" rms="4.599151432342375" flagged="false"/>
        <position-residual position="D047" samples="60" mean="1.5455006064875079" rms="5.1507748178355754" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-2.394126750943272" rms="5.337021466242505" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.01797092089790553" rms="4.57346051236883" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.016786399803138785" rms="4.54457032659823" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.22829981403462796" rms="4.413103210734453" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.5528769490415826" rms="4.648555207384468" flagged="false"/>
        <position-residual position="D053" samples="120" mean="-0.4830829858542742" rms="4.902915774804814" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.13180535328729093" rms="4.96222808884225" flagged="false"/>
        <position-residual position="D055" samples="60" mean="1.237484411342436" rms="4.564407721611718" flagged="false"/>
        <position-residual position="D056" samples="60" mean="1.158850680145207" rms="4.271403799663976" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="-0.14032818950363435" rms="4.5177424079025785" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.348813947824965" rms="4.573521827027611" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.03298069573065732" rms="4.447892661520805" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.7536598371516448" rms="4.7926440220853035" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.1953659995633643" rms="4.313687365443486" flagged="false"/>
        <position-residual position="D062" samples="120" mean="0.19017554132733494" rms="4.224352940753836" flagged="false"/>
        <position-residual position="D063" samples="60" mean="-0.13012421689927578" rms="4.920298114209972" flagged="false"/>
        <position-residual position="D064" samples="60" mean="-0.14846000692341477" rms="4.423489278208944" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="-0.14771658660720277" rms="4.490179137282158" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="-0.005391590450017247" rms="4.639202604867973" flagged="false"/>
        <position-residual position="D067" samples="360" mean="0.5531364223570563" rms="4.473039847297951" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.12878816953889327" rms="4.4528144403896555" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.5599002936796751" rms="4.709533745566358" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.15743784737423994" rms="4.645528656848633" flagged="false"/>
        <position-residual position="D071" samples="60" mean="-0.07122311013517901" rms="5.0918047142998555" flagged="false"/>
        <position-residual position="D072" samples="60" mean="-0.2389622570190113" rms="4.157051052541688" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="0.5451801141480246" rms="4.55600012471816" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.3333598871522554" rms="4.523836941375266" flagged="false"/>
        <position-residual position="D075" samples="360" mean="-0.37372351145313587" rms="4.1772048536654145" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.17614366505586077" rms="4.362038681711956" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.7811988506728085" rms="4.181633405275164" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.10510376782622188" rms="4.637403946196073" flagged="false"/>
        <position-residual position="D079" samples="60" mean="-0.17129273083992302" rms="3.8591613802623392" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.036665699823061004" rms="3.733190829029358" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="0.22765090688950007" rms="4.584460444406469" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="-0.21661255863954043" rms="4.59745736173108" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.21693717326597906" rms="4.483204167625466" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.6642368014056785" rms="4.865080346506209" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.17093488673930324" rms="4.641022127189288" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-1.2090025633264077" rms="3.928624952351621" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.3839570493315989" rms="4.301674927670594" flagged="false"/>
        <position-residual position="D088" samples="60" mean="-0.14832220649503824" rms="3.935497293175342" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.5143629209997016" rms="4.589584765240488" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="0.37779561277420726" rms="4.524412087623442" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.6440829420753289" rms="4.50172963164343" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.9570152262385818" rms="4.530560638163898" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.3619306970213074" rms="5.028390024576834" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.30682255764259025" rms="4.6335032081040515" flagged="false"/>
        <position-residual position="D095" samples="60" mean="0.05220012919744477" rms="4.499103919481719" flagged="false"/>
        <position-residual position="D096" samples="60" mean="0.10890848538838327" rms="3.7085652601205337" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="0.7189665608298927" rms="4.48592140503831" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.23236279358215883" rms="4.471526009076563" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.43425829349278766" rms="4.5368454264114195" flagged="false"/>
        <position-residual position="D100" samples="360" mean="0.24957155690073396" rms="4.645913939751486" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.3639628600624878" rms="5.156021567080968" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.9952852481826042" rms="5.2591419720423795" flagged="false"/>
        <position-residual position="D103" samples="60" mean="-0.7405149979066366" rms="4.400762212157116" flagged="false"/>
        <position-residual position="D104" samples="60" mean="-0.39402952864229945" rms="4.834478646885609" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="6.176338780290015e-06" sigma="4.49438830866099e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="5.001473834192959e-06" sigma="3.81110395983081e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-0.00029539460270955483" sigma="6.83885414799303e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="0.00030043553810263417" sigma="8.183192299213777e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="3.686258440106636e-07" sigma="7.112344163921537e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="-5.195276330324295e-07" sigma="7.672532562039338e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="3.806842302602692e-07" sigma="7.25263830939841e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="0.0004250055441525902" sigma="1.1576604907254521e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.7851028139521601" sigma="6.8385117022912e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.507770415930328" noise-sigma="4.494261649280592" condition-number="13.997208811617382" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.3082688466012094" quantisation-floor="2.0282212012046805e-174" adequacy-chi2="50.532584159625294" adequacy-dof="105" adequacy-p="0.9999985398071254" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
        <item>w_x^2</item>
        <item>w_x*w_y</item>
        <item>w_x*w_z</item>
        <item>w_y^2</item>
        <item>w_y*w_z</item>
        <item>w_z^2</item>
        <item>w_x^3</item>
        <item>w_x^2*w_y</item>
        <item>w_x^2*w_z</item>
        <item>w_x*w_y^2</item>
        <item>w_x*w_y*w_z</item>
        <item>w_x*w_z^2</item>
        <item>w_y^3</item>
        <item>w_y^2*w_z</item>
        <item>w_y*w_z^2</item>
        <item>w_z^3</item>
      </features>
      <coefficients>1.0000317203527698 -0.09938871683694417 0.01929249780318273 0.13629396327264134 -107.37660572155684 -74.94464556239204 200050.59590558574 0.03245997259724405 0.2032738002574637 0.42612380400884925 0.07186212967142314 0.08191212587888748 -11.673870966275377 -0.2223698982687897 -0.015739756631609553 0.05619319229078447 0.5074561845928459 -0.2845097336463994 -0.21564069156375276 -0.11692039088243779 -0.5052760189133124 0.26689066894002517 27.414296883133964</coefficients>
      <covariance>
        <row>0.008443652341484616 0.0005947413651623004 0.00016501908994563845 0.00022770427738739828 -2.436431594754099e-05 4.313085538701547e-06 -1.7527570754101885e-05 -0.002972844347103794 0.0015022140820613054 0.0031743408053230815 -0.0028308465169549165 -0.000466486686747499 -0.0034656988567098417 -4.340025344126819e-06 -1.1361321198648894e-06 5.358154649185285e-06 1.676784878826927e-05 -1.2918927796548118e-05 -7.188843739824507e-06 -1.0676760112889535e-06 -9.319854806705242e-06 1.1692714999716224e-05 2.3537246906244246e-06</row>
        <row>0.0005947413651623004 0.0002468676168866517 -6.396093866017311e-07 -1.6456276847066288e-05 1.3851175825754707e-06 -1.0620470757000835e-07 -5.622884110041142e-06 0.00023088838091344564 0.00023487924958929903 0.0006583175863993725 0.0001886433791530954 -0.0006636923995131322 -0.00022138538429041632 -5.284129861183977e-07 1.6058088651758904e-08 3.795328420361423e-07 -2.3158542332367044e-07 -1.95367761520954e-07 -8.035179405025702e-07 3.143850465370657e-08 -7.23631046541374e-08 3.928413707053555e-07 9.783863595714319e-08</row>
        <row>0.00016501908994563845 -6.396093866017311e-07 0.00020394597727908678 -6.289277402907727e-08 -4.4307293042954687e-07 4.602286658725187e-06 4.943662088546611e-07 -5.0517403575076716e-05 0.0012319511491732582 -0.0002921800982123243 1.933469908755491e-05 0.0006358258573359388 -1.5303679586834038e-06 -2.2476450940510468e-09 -4.809766029716891e-07 3.778760192216768e-07 2.2422099837463833e-07 -5.664949263464111e-07 -2.4766760640762777e-07 -4.781947814760798e-07 -1.3213930964542124e-07 -2.4284411337205717e-07 -4.716117694373923e-09</row>
        <row>0.00022770427738739828 -1.6456276847066288e-05 -6.289277402907727e-08 0.00021452325980625642 -9.266187934226489e-08 -4.1153760900484757e-07 1.2532658498535096e-05 -0.00016317641714022168 -0.00012320421980688466 0.0013805682788197982 -2.877511458369472e-05 0.0006538483765260282 -4.816609813677728e-05 1.1375185439129825e-07 4.5392436987321125e-09 -5.188212080797743e-07 -5.4080032858647194e-08 -9.084446012636839e-08 -1.2252724490523455e-07 1.799443484072471e-09 -3.139993411332075e-07 -1.480812717833549e-07 -4.4920821698102554e-07</row>
        <row>-2.436431594754099e-05 1.3851175825754707e-06 -4.4307293042954687e-07 -9.26618793422649e-08 1.8131168827212845 -0.28135243349006706 0.3853427538981339 8.743543251451549e-06 -5.691634440372699e-05 -0.00018051939550422876 3.370268751067453e-06 6.874897431114506e-05 -2.226831522149539e-05 0.15094260554662034 0.06976857757038787 -0.15454558004035834 -1.0664360079725195 0.6816206553174954 0.21881113535056995 0.07098727157175307 0.5879722095969191 -0.6106668342645094 -0.09544194244340976</row>
        <row>4.313085538701547e-06 -1.0620470757000835e-07 4.602286658725188e-06 -4.1153760900484757e-07 -0.28135243349006706 4.644966620799159 -0.08447721175517402 -7.475106659522949e-07 3.202223208954406e-05 2.602862529549628e-05 2.6762674639502197e-06 -0.0004975916873377382 2.2791231644575707e-06 -0.037158421417921916 -0.10248004873433354 0.03918809324714861 0.17825428356776776 -0.12631954350923458 -0.055433169847688396 -0.11349985746437977 -0.09938692576779115 0.014760580359640351 0.02143046989567115</row>
        <row>-1.7527570754101885e-05 -5.622884110041142e-06 4.943662088546611e-07 1.2532658498535096e-05 0.3853427538981339 -0.08447721175517402 2.5107593171302733 -1.0775281116467906e-06 -1.6093424117157887e-05 -2.5581457292030863e-05 -7.692227547942517e-07 3.827249671338378e-05 -0.00023512126001337138 0.10144369197602188 0.021145072161506285 -0.16657840589652032 -0.2920119700866966 0.22673593016822075 0.13269277828325138 0.02158767011272998 0.09222822658023598 -0.20515656022005177 -0.12719191733991778</row>
        <row>-0.002972844347103794 0.00023088838091344564 -5.0517403575076716e-05 -0.00016317641714022168 8.743543251451549e-06 -7.475106659522949e-07 -1.0775281116467904e-06 0.15451714335131578 -0.031008365807920855 -0.09734944889886363 -0.048035607772493764 0.0670365387998913 -0.0075799056297633375 -1.0585533201172095e-07 2.856367514591015e-06 -4.614117372300739e-05 -1.3193833529065543e-05 1.648432765357815e-05 3.1061050926223965e-05 1.4720364802049478e-07 2.2354896936140892e-05 -2.7939238876217487e-05 1.4191571733669655e-06</row>
        <row>0.0015022140820613054 0.00023487924958929903 0.0012319511491732582 -0.00012320421980688466 -5.691634440372699e-05 3.202223208954406e-05 -1.6093424117157887e-05 -0.031008365807920855 0.3234768614375223 0.10592729196360795 -0.0012036206836876 -0.08636700314398635 -0.012223930799504906 -1.0443883655910603e-05 -2.972108609165445e-05 2.8021747430890456e-05 4.162757296650388e-05 -0.0001263825523199631 -5.9040528349425866e-05 -6.116598237460063e-06 -2.447710966499995e-05 5.835701166618232e-05 7.714542442974447e-06</row>
        <row>0.0031743408053230815 0.0006583175863993725 -0.0002921800982123243 0.0013805682788197982 -0.00018051939550422876 2.602862529549628e-05 -2.5581457292030863e-05 -0.09734944889886363 0.10592729196360795 0.6500683841854438 0.020034834747149684 -0.16248109758746496 -0.048212367842400496 -3.740590188353221e-05 -1.5787356221947705e-05 2.1924220504197606e-05 0.00013396494317834208 -0.00013621610765775918 -0.00021917837549034023 -7.446905559022303e-06 -8.897457552386673e-05 0.0001488308159669894 2.2865702826547444e-05</row>
        <row>-0.0028308465169549165 0.0001886433791530954 1.933469908755491e-05 -2.8775114583694717e-05 3.370268751067453e-06 2.6762674639502197e-06 -7.692227547942517e-07 -0.048035607772493764 -0.0012036206836876003 0.020034834747149684 0.13957104336753423 -0.03953889712998747 -0.014377691637247341 -1.701085406372952e-06 -2.564461759670553e-07 1.0329406229921533e-05 -7.568368939580957e-06 5.541498553036681e-06 -2.808117949039621e-06 -1.243563233466169e-07 -3.1598927655027045e-05 5.426641120046623e-06 2.4060584994818174e-06</row>
        <row>-0.000466486686747499 -0.0006636923995131322 0.0006358258573359388 0.0006538483765260281 6.874897431114506e-05 -0.0004975916873377382 3.827249671338378e-05 0.0670365387998913 -0.08636700314398635 -0.16248109758746496 -0.03953889712998747 0.5800896460243024 -0.003469678647014896 1.564584205085957e-05 7.0102032550195324e-06 -7.715632961896879e-05 -5.225416182781163e-05 6.65747922466268e-05 0.00011618458335566271 -9.369675202158639e-08 4.184235614791156e-05 -0.00022746967448903429 -5.867902944101821e-06</row>
        <row>-0.0034656988567098417 -0.00022138538429041632 -1.5303679586834038e-06 -4.816609813677728e-05 -2.226831522149539e-05 2.2791231644575707e-06 -0.00023512126001337138 -0.0075799056297633375 -0.012223930799504906 -0.048212367842400496 -0.014377691637247341 -0.003469678647014896 0.09215849723975053 -3.5717692725835364e-06 -1.797125140166106e-07 -1.5952307968007306e-05 1.6497389067505492e-05 9.898523088270264e-06 1.8412675354644542e-05 -1.0388815101258684e-06 -6.7376349071559525e-06 -4.100050472262347e-06 -1.91553171492956e-05</row>
        <row>-4.340025344126819e-06 -5.284129861183977e-07 -2.2476450940510468e-09 1.1375185439129825e-07 0.15094260554662034 -0.037158421417921916 0.10144369197602188 -1.0585533201172098e-07 -1.0443883655910603e-05 -3.740590188353221e-05 -1.701085406372952e-06 1.564584205085957e-05 -3.5717692725835364e-06 0.12967541149227457 0.009200714556497397 -0.15029162066406143 -0.2022706728010204 0.1794157479677872 0.14455402292082503 0.009095921602236913 0.15378167658259054 -0.1703198508884892 -0.025595363425141647</row>
        <row>-1.1361321198648894e-06 1.6058088651758894e-08 -4.809766029716891e-07 4.539243698732109e-09 0.06976857757038787 -0.10248004873433354 0.02114507216150628 2.856367514591015e-06 -2.972108609165445e-05 -1.5787356221947705e-05 -2.564461759670553e-07 7.010203255019532e-06 -1.7971251401661063e-07 0.009200714556497397 0.3030076039002349 0.2677927880315084 -0.04419309879168322 -0.24620517219844315 -0.263774080580942 -0.025935091040493467 0.024639029184863544 0.051048007800977103 -0.005313655218133024</row>
        <row>5.358154649185285e-06 3.7953284203614215e-07 3.778760192216769e-07 -5.188212080797745e-07 -0.15454558004035834 0.039188093247148614 -0.16657840589652034 -4.614117372300739e-05 2.8021747430890453e-05 2.1924220504197592e-05 1.0329406229921533e-05 -7.715632961896879e-05 -1.5952307968007306e-05 -0.15029162066406143 0.2677927880315084 7.736359372777669 0.6735268290042744 -4.885043382530573 -6.274320735544627 -0.06403062337862359 -3.3703149793519396 4.161424073786573 -0.010620113161563792</row>
        <row>1.676784878826927e-05 -2.3158542332367044e-07 2.2422099837463833e-07 -5.40800328586472e-08 -1.0664360079725195 0.17825428356776776 -0.2920119700866966 -1.3193833529065543e-05 4.162757296650388e-05 0.00013396494317834208 -7.568368939580957e-06 -5.225416182781163e-05 1.649738906750549e-05 -0.2022706728010204 -0.04419309879168322 0.6735268290042744 0.9604147483594146 -0.7428446620022434 -0.6976978671505994 -0.0446953660181169 -0.6710440526475672 0.6981673708730483 0.0726582981653194</row>
        <row>-1.2918927796548118e-05 -1.9536776152095394e-07 -5.664949263464111e-07 -9.084446012636833e-08 0.6816206553174954 -0.1263195435092346 0.22673593016822075 1.648432765357815e-05 -0.0001263825523199631 -0.00013621610765775918 5.541498553036681e-06 6.657479224662681e-05 9.898523088270264e-06 0.1794157479677872 -0.24620517219844315 -4.885043382530573 -0.7428446620022434 4.171370393577977 4.224863742695246 0.08570804239018182 2.1815025430264874 -2.9356804930623173 -0.02979562088444098</row>
        <row>-7.188843739824507e-06 -8.035179405025701e-07 -2.4766760640762777e-07 -1.2252724490523457e-07 0.21881113535056995 -0.055433169847688396 0.13269277828325138 3.1061050926223965e-05 -5.904052834942587e-05 -0.00021917837549034026 -2.808117949039621e-06 0.00011618458335566271 1.8412675354644546e-05 0.14455402292082503 -0.263774080580942 -6.274320735544627 -0.6976978671505994 4.224863742695246 5.600312830065427 0.06783370198858717 2.7481682900828996 -3.497438403024831 -0.006574589635958865</row>
        <row>-1.0676760112889535e-06 3.143850465370657e-08 -4.781947814760797e-07 1.7994434840724719e-09 0.07098727157175307 -0.11349985746437977 0.02158767011272998 1.4720364802049478e-07 -6.116598237460063e-06 -7.446905559022304e-06 -1.243563233466169e-07 -9.369675202158639e-08 -1.0388815101258684e-06 0.009095921602236913 -0.025935091040493467 -0.06403062337862359 -0.0446953660181169 0.08570804239018182 0.06783370198858717 0.08515961078921655 0.024749902682716395 -0.05477116286107196 -0.005425049671158972</row>
        <row>-9.319854806705242e-06 -7.23631046541373e-08 -1.3213930964542124e-07 -3.139993411332074e-07 0.5879722095969191 -0.09938692576779115 0.092228226580236 2.2354896936140892e-05 -2.447710966499995e-05 -8.897457552386673e-05 -3.159892765502705e-05 4.184235614791156e-05 -6.7376349071559525e-06 0.15378167658259054 0.024639029184863548 -3.370314979351939 -0.6710440526475672 2.1815025430264874 2.7481682900828996 0.024749902682716395 2.1619650042706726 -2.156747471137511 -0.021602247283646448</row>
        <row>1.1692714999716224e-05 3.9284137070535547e-07 -2.4284411337205717e-07 -1.4808127178335501e-07 -0.6106668342645094 0.014760580359640348 -0.2051565602200518 -2.7939238876217487e-05 5.835701166618232e-05 0.0001488308159669894 5.426641120046623e-06 -0.00022746967448903429 -4.100050472262347e-06 -0.1703198508884892 0.05104800780097711 4.161424073786573 0.6981673708730483 -2.9356804930623173 -3.497438403024831 -0.05477116286107196 -2.156747471137511 2.9350311362750414 0.024373536413974696</row>
        <row>2.3537246906244246e-06 9.783863595714319e-08 -4.716117694373923e-09 -4.4920821698102554e-07 -0.09544194244340976 0.02143046989567115 -0.12719191733991778 1.4191571733669655e-06 7.714542442974447e-06 2.2865702826547444e-05 2.4060584994818174e-06 -5.867902944101821e-06 -1.91553171492956e-05 -0.025595363425141647 -0.005313655218133024 -0.010620113161563792 0.0726582981653194 -0.02979562088444098 -0.006574589635958865 -0.005425049671158972 -0.021602247283646448 0.024373536413974696 0.06022369201828751</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="12.76771603467528" rms-held-out="13.608153134781254" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.080358750841317" rms-held-out="14.758870091799858" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.506849224438242" rms-held-out="4.520082560991073" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.08804327552195446" rms="4.220148293409206" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.6739643055732452" rms="3.9108346788360695" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.9448213279878841" rms="5.047837392569292" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.022813707337318245" rms="4.771320096707247" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.4379798717856538" rms="4.665214503973997" flagged="false"/>
        <position-residual position="S06" samples="200" mean="-0.5428771475151452" rms="4.480456516616824" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.08511527249196682" rms="4.210299230412414" flagged="false"/>
        <position-residual position="S08" samples="200" mean="-0.3090277477623059" rms="4.490531499598578" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.6744457215219364" rms="4.760740701957969" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.1677841634103414" rms="4.251814498010387" flagged="false"/>
        <position-residual position="S11" samples="200" mean="-0.2567420359305411" rms="4.3351922071591895" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.42508043839648124" rms="4.457868703664044" flagged="false"/>
        <position-residual position="S13" samples="200" mean="0.3616785935878253" rms="4.197286195276619" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.36215243508030603" rms="4.459924818450931" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.46549083814657544" rms="4.495848832022536" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.08501703607667732" rms="5.184817055251155" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.19430254968071914" rms="4.414901299101989" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.133216030244812" rms="4.395511518664715" flagged="false"/>
        <position-residual position="S19" samples="200" mean="-0.6518852088740044" rms="4.425576722366101" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.3906333709189518" rms="4.234898987045094" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.048178149210658106" rms="4.593701789848941" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.7668473262696889" rms="4.620371177925749" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.14436590354922885" rms="4.480395240836191" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.7406967266230033" rms="4.403113289574778" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.13102722367258757" rms="4.550711429869293" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.5350207499321193" rms="4.407175589391001" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.24043176909955832" rms="4.074184495499895" flagged="false"/>
        <position-residual position="D004" samples="360" mean="-0.047357363598280244" rms="4.328627894348183" flagged="false"/>
        <position-residual position="D005" samples="120" mean="0.3952165248785917" rms="4.017511271940597" flagged="false"/>
        <position-residual position="D006" samples="120" mean="-0.3462096473314631" rms="4.608595971730036" flagged="false"/>
        <position-residual position="D007" samples="60" mean="0.5872978985146062" rms="4.153098758051279" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.14327115305758298" rms="4.400644216513079" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="1.003830944918148" rms="4.540363250831973" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.11553638211357331" rms="4.542734205988371" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.6231002384015056" rms="4.721763538497172" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.4245025131150797" rms="4.577618640366289" flagged="false"/>
        <position-residual position="D013" samples="120" mean="1.1335191712217636" rms="4.537407872626527" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-1.1833715975383257" rms="4.703152968985534" flagged="false"/>
        <position-residual position="D015" samples="60" mean="0.4778515424674765" rms="4.667405009607721" flagged="false"/>
        <position-residual position="D016" samples="60" mean="0.14178671209933214" rms="3.9459136663744103" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.4293691406837583" rms="4.503631803071344" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.5177596361672583" rms="4.475188307172865" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.7617956997419171" rms="4.502898937462299" flagged="false"/>
        <position-residual position="D020" samples="360" mean="0.6167341263160182" rms="4.642491739975641" flagged="false"/>
        <position-residual position="D021" samples="120" mean="0.09784541015683601" rms="4.619263787272672" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.9156267152769146" rms="4.619451376747663" flagged="false"/>
        <position-residual position="D023" samples="60" mean="0.5498887187422952" rms="4.7824362672670215" flagged="false"/>
        <position-residual position="D024" samples="60" mean="0.057555333751480475" rms="4.243512876387526" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.2256674861280379" rms="4.353747802546312" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.2735476482633148" rms="4.479076936018597" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.7011780205571156" rms="4.1014201565049175" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.6204149758556952" rms="4.52776351315485" flagged="false"/>
        <position-residual position="D029" samples="120" mean="-0.45553826397490127" rms="4.0142168910123015" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-1.1232832786112965" rms="4.415511833113223" flagged="false"/>
        <position-residual position="D031" samples="60" mean="-0.3304335786534125" rms="4.442422090037724" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-0.42136094602849994" rms="5.107196741366043" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.09656354717662907" rms="4.3992190637623425" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.7120413980737794" rms="4.464942536918867" flagged="false"/>
        <position-residual position="D035" samples="360" mean="-0.33802944321359973" rms="4.526299161933086" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.2386875696684001" rms="4.3617039791534395" flagged="false"/>
        <position-residual position="D037" samples="120" mean="-0.541284012113465" rms="4.261045626120412" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.7835078298812732" rms="4.8805340500883965" flagged="false"/>
        <position-residual position="D039" samples="60" mean="0.25589764391770586" rms="4.081648598105875" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-0.827317034243606" rms="4.531215274928278" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="-0.5421176148156519" rms="4.601627249268195" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="0.25064673769520596" rms="4.273493217919901" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.6560224238783121" rms="4.620841104053994" flagged="false"/>
        <position-residual position="D044" samples="360" mean="0.5519376678566914" rms="4.451999124945776" flagged="false"/>
        <position-residual position="D045" samples="120" mean="-0.6021676276868675" rms="4.536133943380568" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-0.9158391239470802" rms="5.303732571146739" flagged="false"/>
        <position-residual position="D047" samples="60" mean="1.281257217633538" rms="5.08220535422536" flagged="false"/>
        <position-residual position="D048" samples="60" mean="0.219347934180405" rms="4.0804204680401375" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="0.341335298155764" rms="4.508260057463211" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.6564941464979857" rms="4.623871434895196" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.3063298551152229" rms="4.4518665836373525" flagged="false"/>
        <position-residual position="D052" samples="360" mean="0.005825477500231102" rms="4.762320658255641" flagged="false"/>
        <position-residual position="D053" samples="120" mean="1.2349093556389334" rms="4.6757892422239715" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.6769364240213918" rms="4.6169329199255476" flagged="false"/>
        <position-residual position="D055" samples="60" mean="0.12600245388421172" rms="4.390306694305438" flagged="false"/>
        <position-residual position="D056" samples="60" mean="0.5949563963932292" rms="4.660634180793577" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4889000249576011" rms="4.489677754566463" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="0.12613966954193012" rms="4.366579960530308" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.09078605482971813" rms="4.434021059162531" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.22652316390095883" rms="4.719636082504006" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.5274855742691678" rms="4.3171772296240825" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-1.0971060450630965" rms="4.78656083007183" flagged="false"/>
        <position-residual position="D063" samples="60" mean="-0.9818691892115581" rms="5.1131830336745905" flagged="false"/>
        <position-residual position="D064" samples="60" mean="-0.5790556503945581" rms="4.662110111415785" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.6135544200042204" rms="4.53356261833479" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.24537930586666334" rms="4.515435443159389" flagged="false"/>
        <position-residual position="D067" samples="360" mean="0.19835738641268108" rms="4.6943739336422" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.5767375806462951" rms="4.36886503375904" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.37156717546167783" rms="4.702655438946249" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.3173491784837097" rms="4.801509635624737" flagged="false"/>
        <position-residual position="D071" samples="60" mean="-0.11833837418816984" rms="4.724647975337859" flagged="false"/>
        <position-residual position="D072" samples="60" mean="-0.30043587676482275" rms="4.473281713251182" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.06422016013857501" rms="4.44349874153128" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.6715137325809337" rms="4.5644313667431975" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.6060181981738424" rms="4.603051711895611" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.4731165106059052" rms="4.73488848389658" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.4419217961258255" rms="4.085427692926682" flagged="false"/>
        <position-residual position="D078" samples="120" mean="1.124462015926838" rms="4.416344357941012" flagged="false"/>
        <position-residual position="D079" samples="60" mean="0.5226400524843484" rms="4.577293613854834" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.35695948282955214" rms="4.0275706414252515" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.3452878909520223" rms="4.589064079176519" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.4975960796382424" rms="4.645259232504373" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.03313102187530603" rms="4.371623742275878" flagged="false"/>
        <position-residual position="D084" samples="360" mean="-0.1823167979819118" rms="4.251003398587189" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.19372624637617264" rms="4.428704813708294" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-1.3034246981405886" rms="4.458099040697345" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.6800455852062441" rms="4.018473354966176" flagged="false"/>
        <position-residual position="D088" samples="60" mean="-0.40014507199521177" rms="4.279866971960988" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.29189568179026537" rms="4.573310281509564" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="-0.5096832224153331" rms="4.67454229887732" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.4088039788621245" rms="4.621079114111269" flagged="false"/>
        <position-residual position="D092" samples="360" mean="0.2798783524267492" rms="4.479922804682331" flagged="false"/>
        <position-residual position="D093" samples="120" mean="-0.37355577721609734" rms="4.617472515736125" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.9039487996487878" rms="4.373971411742663" flagged="false"/>
        <position-residual position="D095" samples="60" mean="0.7692538111878093" rms="3.9795776988316423" flagged="false"/>
        <position-residual position="D096" samples="60" mean="0.45399612706387416" rms="5.10771530086636" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="0.2658486181553599" rms="4.5181934576536" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.9736650052436744" rms="4.55847630597027" flagged="false"/>
        <position-residual position="D099" samples="360" mean="-0.7625111034649308" rms="4.256829514764866" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-1.0019253782957094" rms="4.7903251983277855" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.006914485726156272" rms="4.186501157175422" flagged="false"/>
        <position-residual position="D102" samples="120" mean="0.41919459497148637" rms="4.592710227275365" flagged="false"/>
        <position-residual position="D103" samples="60" mean="-0.2525698335666675" rms="4.788396251060334" flagged="false"/>
        <position-residual position="D104" samples="60" mean="-0.3469798123696819" rms="4.309374467996059" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-4.998892913050704e-06" sigma="4.5933044863286544e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="4.998734351433674e-06" sigma="3.959062438781716e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="0.0005367471909986207" sigma="6.731665842255373e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-0.00037462843695640867" sigma="1.0773292365070137e-05" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="-6.812973161039918e-07" sigma="7.321452267572438e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="4.194952447606099e-07" sigma="7.515516942366029e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="2.831112161250732e-07" sigma="7.49422126939354e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="1.57042169835794" sigma="1.0773292365070133e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="1.5713330739482299" sigma="6.731665579798652e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.504468905299135" noise-sigma="4.439053123112602" condition-number="13.997208811617382" rank="23" n-samples="56280" dof="56257" bias-instability="0.5792385510992771" bias-instability-data="0.5792385510992771" quantisation-floor="3.428423988478659e-170" adequacy-chi2="51.588921101728616" adequacy-dof="105" adequacy-p="0.999997402904199" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
        <item>w_x^2</item>
        <item>w_x*w_y</item>
        <item>w_x*w_z</item>
        <item>w_y^2</item>
        <item>w_y*w_z</item>
        <item>w_z^2</item>
        <item>w_x^3</item>
        <item>w_x^2*w_y</item>
        <item>w_x^2*w_z</item>
        <item>w_x*w_y^2</item>
        <item>w_x*w_y*w_z</item>
        <item>w_x*w_z^2</item>
        <item>w_y^3</item>
        <item>w_y^2*w_z</item>
        <item>w_y*w_z^2</item>
        <item>w_z^3</item>
      </features>
      <coefficients>-0.7330021680971548 -0.061052012807998386 -0.078333235522946 -0.09618646676260702 141341.78904096724 141451.3446510399 -39.27596543058942 4.8087995084901936 9.627930389181271 -0.12322578114489723 4.930965197624694 -0.03981988602066918 0.0070680875684135495 -11.309943015761608 -34.374441159682824 0.74150695192243 -33.389549207784086 -1.1030613599449575 -0.21279398473831193 -11.267907724096943 0.04738741598885502 0.506032726647055 0.03535999991437884</coefficients>
      <covariance>
        <row>0.008129112868568702 0.00048568612378142265 0.00017161111702726736 0.00025158567800962666 2.2667348069180373e-05 -4.138836912823066e-05 3.301598898846004e-05 -0.0033599627853947225 0.003392517990376581 0.0036852796216540152 -0.0031980315183756914 -0.0008123409799678995 -0.0036373035443144812 -1.211847528570247e-05 -4.079124364205122e-05 4.574873832453846e-05 3.1831656600039294e-05 -5.905837192527156e-05 -2.2197096162837965e-05 3.7606686481830426e-06 -2.6587695871625733e-06 6.0145737523411044e-05 -8.241343125825787e-06</row>
        <row>0.00048568612378142265 0.00021075908785806653 -4.218952860832783e-06 -1.6939744816675263e-05 1.171800897838521e-05 4.94806906486594e-06 2.4966143819978797e-06 -0.0002247703708579037 0.0007073623350248827 0.000978657117437776 8.409165974752227e-05 -0.0009509178292353029 -7.730865270669949e-05 -1.28804867005107e-06 -3.481837572727082e-06 3.866336698612256e-06 2.275966534164633e-06 -4.919782469311863e-06 -2.199639346531755e-06 4.1465529031171924e-07 -1.3476127263699605e-07 5.078782652046675e-06 -6.122540605045312e-07</row>
        <row>0.00017161111702726736 -4.218952860832788e-06 0.00020021048486825287 7.332950127370099e-07 5.110812317629848e-06 6.536231613204698e-06 1.5289181996312085e-06 -8.791378786882791e-05 0.00129528837268889 -0.00038838222785588054 -5.480093271285989e-05 0.0006505627617447482 7.721749418158146e-05 -1.2664724279393979e-08 -5.926291142477645e-07 2.466641276214951e-08 2.3287792380318138e-07 -4.6903316955011054e-08 9.62459555306079e-08 -3.8038903621686704e-07 7.223839848425357e-08 -3.628341098181883e-07 -2.0981122853307285e-08</row>
        <row>0.0002515856780096267 -1.6939744816675266e-05 7.332950127370127e-07 0.00023809306543281093 1.9705996220153427e-06 5.685027185429668e-08 1.827584866552975e-06 -8.403550922419611e-05 -0.00024066256087416064 0.001240108543015565 -5.88796066217833e-05 0.0007443456116872729 5.383254291682642e-06 -3.453073028823704e-07 -1.395455298668745e-06 1.0448797225023908e-06 1.1751398324114726e-06 -1.812650838991357e-06 -5.777879616935552e-07 1.4414921728393306e-07 -5.775379963448705e-07 1.9936803271787997e-06 -8.15652164159565e-07</row>
        <row>2.2667348069180254e-05 1.1718008978385186e-05 5.110812317629862e-06 1.970599622015343e-06 1.8996167045295225 0.7599474998045815 0.36044200988175235 4.630562948032594e-05 0.0001800872680663239 1.5111053886013032e-05 0.00010336680043986441 5.843338306202515e-07 4.583544316802007e-05 -0.22489967760506144 -0.5009987300622704 0.6053260443079294 0.33141994314711454 -0.7677845356256371 -0.35979825027414436 0.06263837734742615 -0.016057495448530856 0.7945212121433772 -0.08782346232606221</row>
        <row>-4.138836912823048e-05 4.948069064865933e-06 6.536231613204726e-06 5.685027185431617e-08 0.7599474998045815 1.4312460342607487 -0.13932896825537258 8.490084722355604e-05 0.0001495824591931497 -6.761099230589152e-06 4.774226346821604e-05 1.5409966976688531e-06 -2.046209084454637e-05 0.06223862509966534 0.06725230556588292 -0.19062705408516778 -0.11269844105649506 0.2474643246123231 0.10769481732331733 -0.11298024536365917 0.013019215206053644 -0.3494049432612616 0.03515606987118921</row>
        <row>3.301598898846016e-05 2.4966143819978835e-06 1.5289181996311858e-06 1.8275848665531142e-06 0.36044200988175235 -0.13932896825537258 2.8696160315749637 -1.670671521650501e-05 1.7594744413848744e-05 0.0001566217485993772 2.6751018491715387e-05 0.00015544723658556247 3.5460830076009646e-05 -0.08955033593157098 -0.3606767030970841 0.29917800471574896 0.3067413298895501 -0.5317713058369147 -0.18412834487046606 0.03507594164334553 -0.15350131992407018 0.5483409115259796 -0.20036834176739476</row>
        <row>-0.003359962785394723 -0.0002247703708579037 -8.79137878688279e-05 -8.403550922419614e-05 4.630562948032589e-05 8.490084722355614e-05 -1.6706715216504892e-05 0.0638703297468692 -0.03897234792555096 -0.04732240791987393 -0.01199696224048105 0.03725378364133557 -0.007107736493036311 1.2867396898325008e-05 3.2004264280661185e-05 -2.507077947610544e-05 -1.8239221437505203e-05 2.5819775368654165e-05 1.1204008723654238e-05 -5.955563241538109e-06 2.841725084703159e-06 -2.932871821679303e-05 4.2031208061458116e-06</row>
        <row>0.003392517990376581 0.0007073623350248828 0.00129528837268889 -0.00024066256087416064 0.00018008726806632402 0.00014958245919314972 1.7594744413848815e-05 -0.03897234792555096 0.41810829497589763 0.12530482542883967 -0.03135722111759196 -0.0947064828175964 -0.02964418070345979 -8.655845037154816e-06 -2.4333053419054017e-05 1.8928830952810147e-05 4.7752635797672844e-05 -2.1892449733862574e-05 -2.6035486212402175e-07 -3.4953587394555453e-07 -3.575056874007439e-06 2.6825483852621026e-05 -3.82673003381141e-06</row>
        <row>0.003685279621654016 0.0009786571174377763 -0.0003883822278558805 0.001240108543015565 1.5111053886013346e-05 -6.761099230589034e-06 0.0001566217485993772 -0.04732240791987393 0.12530482542883967 0.6382208715220739 0.00665474469623343 -0.21801407395446162 -0.08838577916996633 -7.075333571435092e-06 -1.0527276733027918e-05 3.97596287467696e-05 1.1252945826278487e-05 3.706970345898476e-05 -1.8555851242378053e-05 3.607027277876819e-06 -2.2098073190627076e-05 1.9819010829446316e-05 -3.470452507425639e-06</row>
        <row>-0.003198031518375692 8.409165974752226e-05 -5.480093271285989e-05 -5.88796066217833e-05 0.00010336680043986441 4.7742263468216046e-05 2.6751018491715404e-05 -0.01199696224048105 -0.03135722111759196 0.00665474469623343 0.11279503680209124 -0.018466474684495797 -0.020129878635592253 -1.1115365935846196e-05 -3.7330887764459124e-05 2.6127435885104722e-05 2.4725079794160518e-05 -3.817814099213861e-05 -8.204604279364682e-06 1.8903143324424383e-05 -3.612788409241378e-06 4.0306107850898016e-05 -6.52347844561825e-06</row>
        <row>-0.0008123409799678995 -0.000950917829235303 0.0006505627617447482 0.0007443456116872727 5.843338306202756e-07 1.540996697668643e-06 0.0001554472365855623 0.03725378364133557 -0.0947064828175964 -0.21801407395446162 -0.018466474684495797 0.6429400042912914 -6.875657056473462e-05 1.9409687571962433e-06 -4.253468254105432e-06 9.528226529133543e-06 9.63396936521092e-10 -1.9274466500385625e-05 -1.7392810920241405e-06 -4.630424010267237e-06 4.9145548179706175e-05 4.149343017244795e-06 -2.27127990188008e-06</row>
        <row>-0.0036373035443144812 -7.730865270669949e-05 7.721749418158146e-05 5.38325429168264e-06 4.5835443168020026e-05 -2.046209084454638e-05 3.546083007600983e-05 -0.007107736493036311 -0.029644180703459793 -0.08838577916996633 -0.020129878635592253 -6.875657056473484e-05 0.16028306648027166 -1.336967344925054e-05 -4.1905236664067446e-05 5.19029857246013e-05 3.324860687336684e-05 -7.00256695749126e-05 -2.693357825231276e-05 1.4364468636098936e-06 -6.024563504975956e-06 7.361409828292573e-05 -9.2253290495211e-06</row>
        <row>-1.2118475285702449e-05 -1.2880486700510862e-06 -1.2664724279400128e-08 -3.4530730288236054e-07 -0.22489967760506144 0.06223862509966534 -0.08955033593157098 1.2867396898324986e-05 -8.655845037154862e-06 -7.075333571435036e-06 -1.1115365935846193e-05 1.940968757196132e-06 -1.3369673449250552e-05 0.07093593453625048 0.12481844419800099 -0.17975777059898324 -0.09659135631704947 0.20590308588726516 0.1046643795559942 -0.015733790503315172 0.018167610402988504 -0.21261917126976698 0.021799291519789744</row>
        <row>-4.079124364205127e-05 -3.4818375727270844e-06 -5.926291142477703e-07 -1.3954552986687489e-06 -0.5009987300622704 0.06725230556588292 -0.3606767030970841 3.200426428066125e-05 -2.433305341905375e-05 -1.0527276733027857e-05 -3.7330887764459096e-05 -4.253468254105522e-06 -4.190523666406745e-05 0.12481844419800099 0.8320829648106404 -0.35949677465817176 -0.4689827735156328 0.3977891715528466 0.09220674840270025 -0.05552388769912505 0.14163023409051712 -0.7071445136811422 0.0899884862348963</row>
        <row>4.574873832453847e-05 3.866336698612245e-06 2.4666412762145866e-08 1.0448797225024011e-06 0.6053260443079294 -0.19062705408516778 0.29917800471574896 -2.5070779476105517e-05 1.8928830952810746e-05 3.975962874677159e-05 2.6127435885104655e-05 9.528226529133473e-06 5.190298572460124e-05 -0.17975777059898324 -0.35949677465817176 7.849418280284732 0.9657526921675567 -5.122117235847429 -6.291151584395186 0.0070932400690912195 -3.191936138166154 4.852628715147578 -0.18028756386522318</row>
        <row>3.183165660003915e-05 2.275966534164631e-06 2.3287792380317235e-07 1.1751398324114668e-06 0.33141994314711454 -0.11269844105649506 0.3067413298895501 -1.8239221437505196e-05 4.7752635797672505e-05 1.1252945826278509e-05 2.472507979416044e-05 9.633969364190775e-10 3.324860687336685e-05 -0.09659135631704947 -0.4689827735156328 0.9657526921675567 0.6437155218916709 -0.7497539424610613 -0.7235674561726115 0.027830962103094402 -0.36942437838381986 0.8643290562024399 -0.0771528465850238</row>
        <row>-5.9058371925271555e-05 -4.919782469311862e-06 -4.690331695500967e-08 -1.812650838991357e-06 -0.7677845356256372 0.2474643246123231 -0.5317713058369147 2.5819775368654178e-05 -2.1892449733862774e-05 3.7069703458984017e-05 -3.81781409921386e-05 -1.9274466500385893e-05 -7.00256695749125e-05 0.20590308588726516 0.3977891715528466 -5.122117235847429 -0.7497539424610613 4.510481356209611 4.1166372584744275 -0.021340089103307182 1.6733885741553507 -3.4634165060140334 0.1867964257016761</row>
        <row>-2.2197096162837995e-05 -2.1996393465317464e-06 9.624595553059909e-08 -5.77787961693546e-07 -0.35979825027414436 0.10769481732331733 -0.18412834487046606 1.1204008723654132e-05 -2.603548621247176e-07 -1.8555851242378965e-05 -8.204604279364855e-06 -1.7392810920238347e-06 -2.693357825231253e-05 0.1046643795559942 0.09220674840270024 -6.291151584395186 -0.7235674561726115 4.1166372584744275 5.548301248352576 0.013433999784026858 2.637402080546552 -3.8455787375942645 0.09966980334743034</row>
        <row>3.7606686481829625e-06 4.146552903117148e-07 -3.803890362168694e-07 1.441492172839327e-07 0.06263837734742615 -0.11298024536365917 0.03507594164334553 -5.95556324153806e-06 -3.4953587394547417e-07 3.607027277876837e-06 1.8903143324424403e-05 -4.630424010267301e-06 1.4364468636098974e-06 -0.015733790503315172 -0.05552388769912505 0.0070932400690912195 0.027830962103094402 -0.021340089103307182 0.013433999784026858 0.07052301654532481 -0.003302918851566695 0.048704289921911795 -0.008830652557332536</row>
        <row>-2.6587695871625763e-06 -1.3476127263699822e-07 7.223839848425517e-08 -5.775379963448773e-07 -0.01605749544853085 0.013019215206053645 -0.15350131992407018 2.841725084703134e-06 -3.575056874007475e-06 -2.2098073190627405e-05 -3.6127884092412593e-06 4.914554817970594e-05 -6.02456350497587e-06 0.018167610402988504 0.14163023409051712 -3.191936138166154 -0.36942437838381986 1.6733885741553507 2.637402080546552 -0.003302918851566695 2.0225071535298293 -2.0341985156151807 0.04126336818838767</row>
        <row>6.014573752341097e-05 5.078782652046676e-06 -3.628341098181761e-07 1.9936803271787976e-06 0.7945212121433772 -0.3494049432612616 0.5483409115259796 -2.9328718216793074e-05 2.6825483852621196e-05 1.9819010829446824e-05 4.0306107850898056e-05 4.149343017244834e-06 7.361409828292557e-05 -0.21261917126976698 -0.7071445136811422 4.852628715147578 0.8643290562024399 -3.4634165060140334 -3.8455787375942645 0.048704289921911795 -2.0341985156151807 3.8660150918284835 -0.1912537179073747</row>
        <row>-8.241343125825858e-06 -6.122540605045439e-07 -2.0981122853315364e-08 -8.156521641595669e-07 -0.08782346232606221 0.03515606987118921 -0.20036834176739476 4.203120806145829e-06 -3.826730033811418e-06 -3.4704525074256123e-06 -6.523478445618226e-06 -2.2712799018802383e-06 -9.225329049521048e-06 0.021799291519789744 0.0899884862348963 -0.18028756386522318 -0.0771528465850238 0.1867964257016761 0.09966980334743034 -0.008830652557332536 0.04126336818838767 -0.1912537179073747 0.10735630247312504</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="13.216867896308067" rms-held-out="13.950205596774028" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.737360539501456" rms-held-out="15.422427915930902" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.503548388491776" rms-held-out="4.521420264420884" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="0.6702693805843882" rms="4.455472594747831" flagged="false"/>
        <position-residual position="S02" samples="200" mean="-0.38069649044251896" rms="4.201051037280462" flagged="false"/>
        <position-residual position="S03" samples="200" mean="-0.36295394200316977" rms="4.417704218710851" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.4330119124486367" rms="4.3820399720133105" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9757349212484332" rms="4.476765979649113" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.5279924198230268" rms="4.683842012215035" flagged="false"/>
        <position-residual position="S07" samples="200" mean="1.0889582426167692" rms="4.224405881797226" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.8117007274536032" rms="4.427169871480958" flagged="false"/>
        <position-residual position="S09" samples="200" mean="1.3922881739944848" rms="4.627033753869201" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.23418214480438238" rms="4.555868882764865" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.8175708424085499" rms="4.506220376585751" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.3309588226292366" rms="4.422288292533192" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-1.2015666058738823" rms="4.781512554448776" flagged="false"/>
        <position-residual position="S14" samples="200" mean="-1.0448135550572228" rms="4.626122605901329" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.33871615780076203" rms="4.1991223649180895" flagged="false"/>
        <position-residual position="S16" samples="200" mean="-0.03803687683838319" rms="4.3717527153305" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.4861081697597678" rms="4.6173884559030975" flagged="false"/>
        <position-residual position="S18" samples="200" mean="0.10189535033903496" rms="4.278102109863759" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.6463908864038386" rms="4.576439246622415" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.10560370541330677" rms="4.340628081579555" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.0903865658455203" rms="4.499327142060838" flagged="false"/>
        <position-residual position="S22" samples="200" mean="0.13910896939526118" rms="4.70890128430892" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.11989614957933181" rms="4.918266980012772" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.9145993860729993" rms="4.419871834907106" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.022681872334942454" rms="4.491852700776906" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.2442719398495683" rms="4.503120093581196" flagged="false"/>
        <position-residual position="D003" samples="360" mean="0.3114643899607472" rms="4.758948491471376" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.22502974209783133" rms="4.488744081223911" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.1453911795397289" rms="4.688313024947685" flagged="false"/>
        <position-residual position="D006" samples="120" mean="-0.794685074390145" rms="4.075855636857875" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.1847823395510204" rms="4.5563808206772745" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.22413563379086554" rms="4.439814740512934" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="-0.09182652520212287" rms="4.592626407219465" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.5080036757190101" rms="4.474775510604071" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.03440678379411111" rms="4.531515207046768" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.4999404311820399" rms="4.733094823009146" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.9133037391293328" rms="4.450083190185612" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-0.4933072517742403" rms="3.8525433289294932" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.17248518660198897" rms="4.698643648431146" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.0116083305911161" rms="4.785401011831034" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.9745468301625806" rms="4.531473875247779" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.3442041091166175" rms="4.467034085030951" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.41810120057925815" rms="4.4904317900458155" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.22216969775763573" rms="4.520026420114916" flagged="false"/>
        <position-residual position="D021" samples="120" mean="1.886414753011195" rms="4.99095049648267" flagged="false"/>
        <position-residual position="D022" samples="120" mean="-1.588570090214489" rms="4.702968799735324" flagged="false"/>
        <position-residual position="D023" samples="60" mean="1.714133299072273" rms="4.124308302273929" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-1.9139983881032094" rms="4.628898915391324" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="0.30166747808470973" rms="4.410711028537669" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.46368148469991866" rms="4.60972594281276" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.0263973072214867" rms="4.60884122077841" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.010279525100486353" rms="4.365351297922224" flagged="false"/>
        <position-residual position="D029" samples="120" mean="0.9801942871999927" rms="4.601717564175974" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.35066406152327545" rms="4.1336099468785035" flagged="false"/>
        <position-residual position="D031" samples="60" mean="1.6234467930044048" rms="5.100379289373521" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-2.5601079037296586" rms="5.456549085764657" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.04454779713568424" rms="4.435366787517188" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.07653311965235687" rms="4.5082166451257315" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.35711487928913144" rms="4.4787631569997295" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.04856205393391022" rms="4.466431119557679" flagged="false"/>
        <position-residual position="D037" samples="120" mean="1.3975786780596238" rms="5.407412176980827" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.7139290308598802" rms="4.813385617100871" flagged="false"/>
        <position-residual position="D039" samples="60" mean="2.144751321435237" rms="5.404512541319546" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-2.557649900510171" rms="5.36283184777772" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="0.3965554261323003" rms="4.309169391871121" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="-0.5679867316736038" rms="4.475075955318121" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.9738330621318223" rms="4.222424225337128" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.8038221481576748" rms="4.32651697639495" flagged="false"/>
        <position-residual position="D045" samples="120" mean="1.011255139580527" rms="4.652973248409446" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-1.2272335820376128" rms="4.3751976226090346" flagged="false"/>
        <position-residual position="D047" samples="60" mean="2.0092412260254093" rms="5.074324655195872" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-2.6216837464378244" rms="5.085231982656214" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.10045370106672635" rms="4.454611828323071" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="-0.6326007314273738" rms="4.509754288625084" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.5588143690838479" rms="4.2028658548877935" flagged="false"/>
        <position-residual position="D052" samples="360" mean="1.1542614172358299" rms="5.028380053912862" flagged="false"/>
        <position-residual position="D053" samples="120" mean="-0.4458040797908325" rms="4.096201701979367" flagged="false"/>
        <position-residual position="D054" samples="120" mean="0.7677970963413827" rms="4.827493563664023" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.016111645963974297" rms="4.431607805301452" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.36605269444407895" rms="4.690849451676819" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4103374389237171" rms="4.615009965556054" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.39248916828189095" rms="4.532860159058595" flagged="false"/>
        <position-residual position="D059" samples="360" mean="1.030654736043786" rms="4.52280072030803" flagged="false"/>
        <position-residual position="D060" samples="360" mean="-0.6762896877140534" rms="4.388598031865897" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.49553337596518077" rms="4.312140781920991" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-0.09474367644710924" rms="3.7638869727374895" flagged="false"/>
        <position-residual position="D063" samples="60" mean="0.1471362624596111" rms="4.387588467839608" flagged="false"/>
        <position-residual position="D064" samples="60" mean="0.34366996812522643" rms="4.415528227829655" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.13636294012030703" rms="4.522095116881232" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.023014289703496615" rms="4.539792222374784" flagged="false"/>
        <position-residual position="D067" samples="360" mean="-0.2291645660516224" rms="4.709153699545222" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.10334554133441998" rms="4.268507928459861" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.25327748744166456" rms="4.706991569423811" flagged="false"/>
        <position-residual position="D070" samples="120" mean="-1.1288088353758212" rms="5.123520345606027" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.6913285910268314" rms="4.758140076308509" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.9012662883615121" rms="3.232662901480989" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.6201980879013718" rms="4.4206591116002" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.25038124578895804" rms="4.496337138419125" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.45809338559774915" rms="4.358689025837718" flagged="false"/>
        <position-residual position="D076" samples="360" mean="-0.4442971502940054" rms="4.548382409457672" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.20848530270450283" rms="4.163030351376576" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.5819064341922058" rms="4.223891198241078" flagged="false"/>
        <position-residual position="D079" samples="60" mean="0.13476563410949893" rms="4.0192055311147685" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.3568296213343274" rms="4.712442902176816" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.14559619899227982" rms="4.471379046001049" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.6525377125617524" rms="4.577177936402273" flagged="false"/>
        <position-residual position="D083" samples="360" mean="0.6063429191926843" rms="4.28729885011101" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.3208997333640582" rms="4.344097692448419" flagged="false"/>
        <position-residual position="D085" samples="120" mean="0.4528296445205342" rms="4.265748208381814" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.6014246800041292" rms="4.432264573071474" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.17950236977776513" rms="4.37178409581244" flagged="false"/>
        <position-residual position="D088" samples="60" mean="0.09058013721369207" rms="4.483420094314456" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.46348905527180495" rms="4.547252158119745" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="-0.1574172281035615" rms="4.545408494260561" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.18036734284252987" rms="4.217239689034275" flagged="false"/>
        <position-residual position="D092" samples="360" mean="0.29322827660159945" rms="4.306083488515755" flagged="false"/>
        <position-residual position="D093" samples="120" mean="1.0110462006173577" rms="4.1935729733439455" flagged="false"/>
        <position-residual position="D094" samples="120" mean="-0.8301084178561382" rms="4.284959524186827" flagged="false"/>
        <position-residual position="D095" samples="60" mean="-0.5311436310237525" rms="4.507435866585399" flagged="false"/>
        <position-residual position="D096" samples="60" mean="-0.07459711841278249" rms="4.574002995647895" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="-0.28689993079024134" rms="4.509861876040193" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="0.4830423608455021" rms="4.614283972877437" flagged="false"/>
        <position-residual position="D099" samples="360" mean="-0.4743018208537251" rms="4.7762533000212395" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.44450898564537056" rms="4.316868541032684" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.021987094514770433" rms="4.691588594192888" flagged="false"/>
        <position-residual position="D102" samples="120" mean="0.2325270730361808" rms="4.71902014195784" flagged="false"/>
        <position-residual position="D103" samples="60" mean="0.4768455276498571" rms="3.957913728777637" flagged="false"/>
        <position-residual position="D104" samples="60" mean="0.4220154269132763" rms="4.503612509189309" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="3.6656530377981516e-06" sigma="4.5088695596615993e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="5.000876119253569e-06" sigma="3.89457640276676e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="0.00038740546194157316" sigma="4.7591569584496695e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="0.00019641425358466507" sigma="8.471545939483336e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="4.928876219973303e-07" sigma="7.094652693727652e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="2.9691947600279785e-07" sigma="7.271103245246758e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="-3.833407299894817e-07" sigma="7.688920272005553e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="3.141870317718883" sigma="1.1975645580297214e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.7857855881337268" sigma="4.759521625452024e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
      <bias-length-groups>
        <bias-length-group shortest="3.0" longest="10.0" positions="76" sigma="0.5351733371471182" sigma-data="0.5351733371471182" dof="12.55892785710845"/>
        <bias-length-group shortest="18.0" longest="18.0" positions="26" sigma="0.48481368110953593" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="72.0" longest="72.0" positions="26" sigma="0.48481368110953593" sigma-data="0.38483544069741304" dof="INF"/>
      </bias-length-groups>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.497042728513006" noise-sigma="4.444320995633394" condition-number="13.997208811617382" rank="23" n-samples="56280" dof="56257" bias-instability="0.5469383928077297" bias-instability-data="0.5469383928077297" quantisation-floor="1.3612115373404845e-170" adequacy-chi2="46.59572166410063" adequacy-dof="105" adequacy-p="0.9999998612874561" adequate="true">
      <features>
        <item>1</item>
        <item>a_x</item>
        <item>a_y</item>
        <item>a_z</item>
        <item>w_x</item>
        <item>w_y</item>
        <item>w_z</item>
        <item>w_x^2</item>
        <item>w_x*w_y</item>
        <item>w_x*w_z</item>
        <item>w_y^2</item>
        <item>w_y*w_z</item>
        <item>w_z^2</item>
        <item>w_x^3</item>
        <item>w_x^2*w_y</item>
        <item>w_x^2*w_z</item>
        <item>w_x*w_y^2</item>
        <item>w_x*w_y*w_z</item>
        <item>w_x*w_z^2</item>
        <item>w_y^3</item>
        <item>w_y^2*w_z</item>
        <item>w_y*w_z^2</item>
        <item>w_z^3</item>
      </features>
      <coefficients>1.4718678331522854 0.015354168846499339 -0.14951299936073006 0.07133935241508102 47.935229420331446 -99.0264631399019 200064.50787692962 -0.055145107914124886 0.13485921934913922 0.09508109068206429 -0.1479623242778887 -0.038190194839157816 -8.550759230706545 -0.22856174544810962 -0.3380729177050865 0.110004992769643 0.4100771077696682 -0.24273517962403202 -0.1778655975659197 -0.0907758101261542 -0.7121785725358059 0.4497873338618517 41.13406718462488</coefficients>
      <covariance>
        <row>0.008432728533084938 0.0005939908942472835 0.00016479365605266675 0.00022739755327862596 -1.6066503467044573e-05 2.792394063293688e-06 -1.457444740889425e-05 -0.0029702012982555817 0.00150025378194946 0.0031734019816910992 -0.0028284518863081866 -0.0004666741101542389 -0.0034645171838284137 -2.8339838262885416e-06 -7.524211548990602e-07 3.721185559124781e-06 1.1132879387033606e-05 -8.674223576657334e-06 -4.875019759456449e-06 -6.892282594710816e-07 -6.1530809290091464e-06 7.889905160644444e-06 1.5550816202058374e-06</row>
        <row>0.0005939908942472835 0.000246569818693587 -6.38930484633372e-07 -1.6439017661025118e-05 5.617201211175299e-07 4.084203343226109e-08 -5.857482587958565e-06 0.00023083463085429328 0.00023447510518187422 0.0006579220460780141 0.00018856442474287206 -0.0006631949395802684 -0.00022129074096440172 -6.586953248552132e-07 -1.9077287126704007e-08 4.349844799701386e-07 3.0826578430650824e-07 -5.633986499925458e-07 -9.171868943953082e-07 -5.7804910254084776e-09 -3.8424947676398763e-07 6.911928273041329e-07 1.6030478486037026e-07</row>
        <row>0.00016479365605266675 -6.38930484633378e-07 0.00020369927427118338 -6.263458765443633e-08 -1.1896290766374495e-06 3.3148235829224356e-06 2.550543189842109e-07 -5.048154345451331e-05 0.0012308821192106934 -0.00029200419392078666 1.9312845841823402e-05 0.0006353090549976631 -1.4685995302567962e-06 -1.427766956489872e-07 -5.004515105966663e-07 3.939583867717595e-07 7.376234467000797e-07 -8.335584665681857e-07 -3.724884561574292e-07 -5.026156967593798e-07 -4.3461555405028414e-07 8.098798836250508e-08 6.085279881164671e-08</row>
        <row>0.00022739755327862596 -1.6439017661025118e-05 -6.263458765443686e-08 0.0002142488751216763 -2.5916179980009336e-07 3.1809604844579415e-06 1.2468706876053685e-05 -0.000163103471771554 -0.00012309198620983307 0.0013798435851181349 -2.8795887428792765e-05 0.0006532914425859339 -4.814685263892833e-05 9.41388859729922e-08 -6.400134026711138e-10 -5.346438495895092e-07 5.3045657673478236e-08 -1.1017380120389073e-07 -6.944082668735633e-08 -3.712397674306569e-09 -3.944975409617523e-07 -7.83352861371183e-08 -4.2626065166326734e-07</row>
        <row>-1.606650346704447e-05 5.617201211174933e-07 -1.1896290766374482e-06 -2.5916179980009235e-07 1.8107079147617986 -0.2816660888558099 0.3861254313984844 5.593169178926635e-06 -3.6882037442294704e-05 -0.0001330499188989128 7.847785029419228e-06 4.533348604813386e-05 -1.2849183474168189e-05 0.1511488267816543 0.06970409014451769 -0.15475216399685648 -1.0663961300922695 0.6822570223632816 0.21895470899214525 0.07106552265691682 0.5874594250962502 -0.6112243208734847 -0.09524123332905567</row>
        <row>2.79239406329381e-06 4.084203343224022e-08 3.31482358292245e-06 3.180960484457961e-06 -0.2816660888558099 4.645386415682886 -0.0842823150076136 -1.6040731247955406e-07 2.155247202954923e-05 1.9040686400998242e-05 -6.242648574339545e-07 -0.0003540953529770975 3.190441111965534e-06 -0.037314535085170936 -0.10241137257528866 0.03931850815147853 0.17873587730967766 -0.12675491095320585 -0.05561624471828192 -0.11346334191045038 -0.09957870397183531 0.016108957674601507 0.0214445941991742</row>
        <row>-1.4574447408894128e-05 -5.857482587958588e-06 2.550543189842024e-07 1.246870687605377e-05 0.3861254313984844 -0.0842823150076136 2.510351375731603 -4.073476687320746e-06 -1.1131233292084343e-05 -1.6134001799841287e-05 -3.99599462977279e-06 2.804736650842945e-05 -0.00017086880406801846 0.101439817446636 0.021107820977649204 -0.16655596830247849 -0.2919222324978303 0.2268712490316846 0.13269968203035448 0.02160633640756484 0.09208568194342334 -0.20526653540396192 -0.12662344598537084</row>
        <row>-0.0029702012982555817 0.00023083463085429328 -5.0481543454513304e-05 -0.00016310347177155403 5.593169178926737e-06 -1.604073124795564e-07 -4.073476687320688e-06 0.15447223563328394 -0.030986929228205895 -0.0973241008330229 -0.048023103546750046 0.06701031633585938 -0.007579651763663432 -1.2818904091914807e-06 2.606905428014342e-06 -3.727616632437814e-05 -1.0494505877596086e-05 1.2609482807538968e-05 2.503368451336667e-05 4.876821684629815e-08 1.859438268810889e-05 -2.27654937250215e-05 1.3214767193828173e-06</row>
        <row>0.00150025378194946 0.00023447510518187422 0.0012308821192106934 -0.00012309198620983307 -3.6882037442294637e-05 2.1552472029549413e-05 -1.1131233292084333e-05 -0.030986929228205895 0.32334542268419847 0.1058626245068421 -0.0011987983718812572 -0.08641461325946555 -0.012225029165218447 -6.743960235416122e-06 -2.9135439431830538e-05 2.3460330138735366e-05 2.7643234605374593e-05 -9.257943309682473e-05 -4.671109928742789e-05 -5.2595772351695e-06 -1.7458094359439897e-05 4.3685546381285226e-05 5.311815137627513e-06</row>
        <row>0.0031734019816910992 0.0006579220460780143 -0.0002920041939207866 0.0013798435851181349 -0.00013304991889891304 1.9040686400998164e-05 -1.6134001799841317e-05 -0.0973241008330229 0.1058626245068421 0.6500248492327274 0.020015050408864723 -0.16243724965960898 -0.04827327649430142 -2.7674860804147607e-05 -1.3699900397410653e-05 1.4616073140895532e-05 0.00010060187653827836 -0.00010761859785884382 -0.00016942715917398182 -5.360292975366252e-06 -7.183281726580261e-05 0.00011964148784177991 1.6033973758472236e-05</row>
        <row>-0.0028284518863081866 0.00018856442474287204 1.931284584182341e-05 -2.8795887428792768e-05 7.847785029419252e-06 -6.24264857433892e-07 -3.995994629772739e-06 -0.048023103546750046 -0.0011987983718812574 0.020015050408864723 0.13953355807179144 -0.03951331393398297 -0.014376746826326375 -7.625991530883891e-07 4.9675335055277923e-08 6.972659429292453e-06 -1.0805419194062636e-05 7.793895715833847e-06 -5.654434829881968e-07 -1.1848494536708598e-07 -2.2646221501321435e-05 1.2775267532117745e-06 1.4269221505688886e-06</row>
        <row>-0.0004666741101542389 -0.0006631949395802686 0.000635309054997663 0.0006532914425859339 4.5333486048133925e-05 -0.00035409535297709776 2.8047366508429188e-05 0.06701031633585938 -0.08641461325946555 -0.16243724965960898 -0.03951331393398297 0.5801768621263539 -0.003461172862186745 1.1135775290195325e-05 6.519949719561078e-06 -6.920325231098734e-05 -3.602818878813144e-05 4.778376879696232e-05 9.925853826815453e-05 -5.621580767638922e-07 2.989738132074056e-05 -0.00017965699952629747 -4.324646028425247e-06</row>
        <row>-0.0034645171838284133 -0.0002212907409644017 -1.4685995302567929e-06 -4.814685263892833e-05 -1.2849183474168267e-05 3.19044111196549e-06 -0.00017086880406801838 -0.007579651763663432 -0.012225029165218447 -0.048273276494301416 -0.014376746826326375 -0.003461172862186745 0.09222494559303315 -1.9393824613274056e-06 2.3642742882153683e-07 -1.1933336629818429e-05 1.012716144170261e-05 1.029243603473504e-05 1.3560829474466898e-05 -6.057901132977531e-07 -3.7671771189260975e-06 -6.003421017469936e-06 -1.4370289843767471e-05</row>
        <row>-2.8339838262885755e-06 -6.586953248552124e-07 -1.427766956489968e-07 9.413888597300178e-08 0.1511488267816543 -0.037314535085170936 0.101439817446636 -1.2818904091914098e-06 -6.743960235416136e-06 -2.76748608041477e-05 -7.625991530883989e-07 1.1135775290195349e-05 -1.9393824613274128e-06 0.12974592928434156 0.009213870440699011 -0.15036417358876292 -0.20261552499742141 0.17974828777445048 0.14464930369723364 0.00913488104464387 0.15387168232925263 -0.1706136034033784 -0.02559534203920745</row>
        <row>-7.524211548990596e-07 -1.907728712670667e-08 -5.004515105966703e-07 -6.400134026748461e-10 0.06970409014451769 -0.10241137257528866 0.021107820977649204 2.60690542801433e-06 -2.9135439431830697e-05 -1.3699900397410756e-05 4.967533505523248e-08 6.5199497195610734e-06 2.3642742882154334e-07 0.009213870440699011 0.30282753125905243 0.2676241978535513 -0.044215471396796706 -0.24600753119617272 -0.26360534528258933 -0.025937074642088536 0.02463073260365347 0.050979657012309956 -0.005306913498748198</row>
        <row>3.7211855591248203e-06 4.3498447997013446e-07 3.939583867717525e-07 -5.346438495895178e-07 -0.1547521639968565 0.03931850815147854 -0.1665559683024785 -3.727616632437813e-05 2.3460330138735562e-05 1.4616073140895962e-05 6.972659429292141e-06 -6.920325231098715e-05 -1.1933336629818222e-05 -0.15036417358876292 0.2676241978535513 7.735521506073815 0.6735421791481416 -4.8846845099640595 -6.27358733251996 -0.06404695218844755 -3.369652528131586 4.1612984654375005 -0.010674319812639086</row>
        <row>1.1132879387033464e-05 3.0826578430650623e-07 7.37623446700074e-07 5.30456576734725e-08 -1.0663961300922695 0.17873587730967766 -0.2919222324978303 -1.0494505877595996e-05 2.7643234605374664e-05 0.00010060187653827829 -1.0805419194062628e-05 -3.602818878813139e-05 1.0127161441702603e-05 -0.20261552499742141 -0.044215471396796706 0.6735421791481416 0.9612461187331041 -0.7438122485476985 -0.6978010064948736 -0.044815425378392684 -0.671119476246505 0.699014510445496 0.07263425697759722</row>
        <row>-8.67422357665734e-06 -5.633986499925457e-07 -8.335584665681866e-07 -1.1017380120389267e-07 0.6822570223632816 -0.12675491095320585 0.2268712490316846 1.2609482807538948e-05 -9.257943309682503e-05 -0.00010761859785884462 7.793895715833845e-06 4.7783768796962343e-05 1.02924360347351e-05 0.17974828777445048 -0.24600753119617272 -4.8846845099640595 -0.7438122485476985 4.171953007883634 4.224631210545725 0.08580364118110378 2.181443102037761 -2.936560366958704 -0.029802141876327775</row>
        <row>-4.875019759456507e-06 -9.171868943952964e-07 -3.724884561574348e-07 -6.944082668734828e-08 0.21895470899214525 -0.055616244718281915 0.13269968203035448 2.5033684513366534e-05 -4.671109928742773e-05 -0.00016942715917398236 -5.654434829881219e-07 9.925853826815426e-05 1.3560829474466976e-05 0.14464930369723364 -0.26360534528258933 -6.27358733251996 -0.6978010064948738 4.224631210545725 5.599615657733138 0.06786463018375644 2.7475180861872435 -3.4974246979772436 -0.006549972891885196</row>
        <row>-6.892282594711219e-07 -5.780491025414487e-09 -5.026156967593889e-07 -3.7123976743035687e-09 0.07106552265691682 -0.11346334191045038 0.02160633640756484 4.876821684631779e-08 -5.259577235169495e-06 -5.360292975366242e-06 -1.1848494536708614e-07 -5.621580767639743e-07 -6.057901132977576e-07 0.00913488104464387 -0.025937074642088536 -0.06404695218844755 -0.044815425378392684 0.08580364118110378 0.06786463018375644 0.0851351932549511 0.02479930151338908 -0.054873284681133595 -0.0054296287835799446</row>
        <row>-6.153080929009148e-06 -3.8424947676398986e-07 -4.3461555405027906e-07 -3.944975409617861e-07 0.5874594250962502 -0.09957870397183531 0.09208568194342337 1.8594382688108946e-05 -1.745809435943985e-05 -7.18328172658032e-05 -2.26462215013214e-05 2.989738132074057e-05 -3.7671771189260593e-06 0.15387168232925263 0.024630732603653473 -3.369652528131586 -0.671119476246505 2.181443102037761 2.7475180861872435 0.02479930151338908 2.1613899985721474 -2.1566279861397994 -0.021563331821476173</row>
        <row>7.889905160644424e-06 6.911928273041413e-07 8.098798836250357e-08 -7.833528613712738e-08 -0.6112243208734847 0.016108957674601507 -0.20526653540396192 -2.276549372502149e-05 4.3685546381285674e-05 0.00011964148784178012 1.2775267532116829e-06 -0.0001796569995262975 -6.003421017470087e-06 -0.1706136034033784 0.05097965701230996 4.1612984654375005 0.699014510445496 -2.936560366958704 -3.4974246979772436 -0.054873284681133595 -2.1566279861397994 2.9357879909013342 0.024375476793724045</row>
        <row>1.5550816202057538e-06 1.6030478486037797e-07 6.085279881164638e-08 -4.262606516632825e-07 -0.09524123332905567 0.0214445941991742 -0.12662344598537084 1.321476719382838e-06 5.311815137627539e-06 1.6033973758472284e-05 1.4269221505688965e-06 -4.324646028425495e-06 -1.4370289843767507e-05 -0.02559534203920745 -0.005306913498748198 -0.010674319812639084 0.07263425697759722 -0.029802141876327775 -0.006549972891885196 -0.0054296287835799446 -0.021563331821476173 0.024375476793724045 0.0602178676522332</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="17.66921971277877" rms-held-out="18.899311287774637" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="17.40292573470029" rms-held-out="21.545464220560376" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.496123729291881" rms-held-out="4.507307370559453" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="1.8114486271365173" rms="4.3551488067292" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.7000152610103256" rms="4.75495755666098" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.05545496448417797" rms="4.72061174564123" flagged="false"/>
        <position-residual position="S04" samples="200" mean="-0.2281116976872115" rms="4.7552113461571555" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.4048157352850419" rms="4.230206942873406" flagged="false"/>
        <position-residual position="S06" samples="200" mean="-0.12062396705115597" rms="4.2443521462559115" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.48580939887813024" rms="4.777215273780147" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.0962490729169796" rms="4.149802872913047" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.03352063807995265" rms="4.326071963476485" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.266056832737279" rms="4.267398064189254" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.9945866620966197" rms="4.307470560366083" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.5370504960491669" rms="4.789156839706407" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.9833223278073483" rms="4.563036028826034" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.3452075306402609" rms="4.35028082302864" flagged="false"/>
        <position-residual position="S15" samples="200" mean="-0.27225630245636007" rms="4.197204247380298" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.37421386770623233" rms="4.223080749735157" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.15043763828890633" rms="4.565329285277673" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.04746586967121047" rms="4.104126339281437" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.016503662502534766" rms="4.511958817506648" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.38559282922460625" rms="4.5184269198416205" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.28023926695029644" rms="4.464261870314155" flagged="false"/>
        <position-residual position="S22" samples="200" mean="1.24373026619533" rms="4.505248603024067" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.8858267582040842" rms="4.36287623541516" flagged="false"/>
        <position-residual position="S24" samples="200" mean="0.7668572253708632" rms="4.239981722142621" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.20935885045865366" rms="4.543804390440686" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="0.014913042354852468" rms="4.560353870457849" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.2984852154331499" rms="4.381905744535403" flagged="false"/>
        <position-residual position="D004" samples="360" mean="-0.29727371718454343" rms="4.60530893297274" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.6153681954262851" rms="4.592458857843397" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.5383091820917585" rms="4.5693629221953405" flagged="false"/>
        <position-residual position="D007" samples="60" mean="0.2558711669153695" rms="4.331664062961314" flagged="false"/>
        <position-residual position="D008" samples="60" mean="0.030182047330868045" rms="4.168531581856836" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="-0.25294787779092687" rms="4.4816966267637905" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.01544883482085968" rms="4.439615382596093" flagged="false"/>
        <position-residual position="D011" samples="360" mean="0.26263717838877376" rms="4.370344092268258" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.42469471372823264" rms="4.873842672512628" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.750926557142698" rms="4.896861644543979" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-0.494445335313884" rms="3.9627015328220407" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.8824586145511404" rms="4.043527067684429" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.49015852484372147" rms="4.840136233325616" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.8226260500548941" rms="4.565949072120346" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.2094871126946778" rms="4.44572927140468" flagged="false"/>
        <position-residual position="D019" samples="360" mean="-0.1031251876713064" rms="4.377635063959268" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.32215042067728206" rms="4.504136724356733" flagged="false"/>
        <position-residual position="D021" samples="120" mean="-0.7083025962852503" rms="4.901370904432961" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.29929693862929696" rms="3.881701164176826" flagged="false"/>
        <position-residual position="D023" samples="60" mean="-0.8331340698043448" rms="4.942026770619016" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-0.6688771709307275" rms="4.841740228134355" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.14674388123329685" rms="4.443771734921321" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="-0.1479702785703818" rms="4.377873455522002" flagged="false"/>
        <position-residual position="D027" samples="360" mean="-0.010096043958483847" rms="4.429079512106201" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-1.0633179401879218" rms="4.391029837977544" flagged="false"/>
        <position-residual position="D029" samples="120" mean="0.7891219964861875" rms="4.49888281512055" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.2685522594680094" rms="5.028721906170649" flagged="false"/>
        <position-residual position="D031" samples="60" mean="0.4375439017840961" rms="4.06043578566919" flagged="false"/>
        <position-residual position="D032" samples="60" mean="1.139804227497848" rms="4.805111003140136" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.018386825497145765" rms="4.546004311640168" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.17218854944076156" rms="4.56875460149842" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.3532474452367751" rms="4.362234636509432" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.8454618473770097" rms="4.491876478129514" flagged="false"/>
        <position-residual position="D037" samples="120" mean="0.1130534938420169" rms="4.4654302294855315" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.505180187348742" rms="4.9573746271862715" flagged="false"/>
        <position-residual position="D039" samples="60" mean="-0.26349123782711104" rms="4.554022903575027" flagged="false"/>
        <position-residual position="D040" samples="60" mean="0.1674938943469897" rms="4.913749199684859" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="-0.20604445622302592" rms="4.665544904342679" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="0.24531408937036758" rms="4.421018352188946" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.15417147890548222" rms="4.341640562838516" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.029114164106431417" rms="4.460264828141031" flagged="false"/>
        <position-residual position="D045" samples="120" mean="-0.3923831528518349" rms="4.806143308527395" flagged="false"/>
        <position-residual position="D046" samples="120" mean="0.3548657214269042" rms="3.978961039207697" flagged="false"/>
        <position-residual position="D047" samples="60" mean="-0.026938727241940796" rms="4.54439564888565" flagged="false"/>
        <position-residual position="D048" samples="60" mean="0.03343986038817093" rms="4.393725812195873" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.2839564889878796" rms="4.488384174123217" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="-0.11233372890404336" rms="4.554223728478976" flagged="false"/>
        <position-residual position="D051" samples="360" mean="0.2982877253960705" rms="4.491004652619322" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.047194899179237026" rms="4.459802998672167" flagged="false"/>
        <position-residual position="D053" samples="120" mean="0.6857564712460871" rms="4.174038293172417" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.7375505575236119" rms="4.815493419101802" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.6169161975969786" rms="4.635350164087211" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.2519128850152441" rms="5.371145821389662" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.494604617787866" rms="4.545517563194021" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.06737332325789858" rms="4.568320732564972" flagged="false"/>
        <position-residual position="D059" samples="360" mean="-0.015970547317223804" rms="4.389204602662417" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.26443826356405964" rms="4.507718018849767" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.5230223099328839" rms="4.51440237319206" flagged="false"/>
        <position-residual position="D062" samples="120" mean="0.1464776864458912" rms="4.5791573862170045" flagged="false"/>
        <position-residual position="D063" samples="60" mean="0.5302014088409805" rms="5.521887547584613" flagged="false"/>
        <position-residual position="D064" samples="60" mean="0.6175741996499369" rms="4.1145369190584695" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.3082881466998515" rms="4.624629130939577" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="-0.5306888383656769" rms="4.271618818120271" flagged="false"/>
        <position-residual position="D067" samples="360" mean="-0.5682983436345239" rms="4.573432060683758" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.3883388451504288" rms="4.635166693549901" flagged="false"/>
        <position-residual position="D069" samples="120" mean="0.44056924045435153" rms="4.437943847560896" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.7621916652133223" rms="4.888175994331825" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.3745120626408607" rms="4.436082992933344" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.2688885400420986" rms="4.492695818028131" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="0.04453052927601675" rms="4.4153214450159135" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="0.6101468210508756" rms="4.560248083489269" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.4962955038572545" rms="4.458628632405687" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.13359474900789792" rms="4.21593635970633" flagged="false"/>
        <position-residual position="D077" samples="120" mean="-0.40315674111479893" rms="4.345802888774412" flagged="false"/>
        <position-residual position="D078" samples="120" mean="0.019493392028380185" rms="4.633041569176978" flagged="false"/>
        <position-residual position="D079" samples="60" mean="-0.3387470201123506" rms="4.382195242695644" flagged="false"/>
        <position-residual position="D080" samples="60" mean="-0.43545140232890844" rms="3.7798731664309337" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.23638205686256697" rms="4.589122707684135" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="-0.11527197914801945" rms="4.475638211054673" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.7525882268528221" rms="4.726823289080106" flagged="false"/>
        <position-residual position="D084" samples="360" mean="-0.21053833076439332" rms="4.399355956123213" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.13080505399557296" rms="4.735687917300756" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.10707220640324522" rms="4.377862517477514" flagged="false"/>
        <position-residual position="D087" samples="60" mean="0.6096560483565554" rms="4.81628463029554" flagged="false"/>
        <position-residual position="D088" samples="60" mean="0.5887247358332388" rms="4.526626906618091" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.0650194943191309" rms="4.490566889832901" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="0.43416223876556614" rms="4.461745868452832" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.005622803335427307" rms="4.336662623884799" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.14434368425281718" rms="4.58843422216769" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.37008396789315157" rms="4.517233570382046" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.17538851105200592" rms="3.9864803483052498" flagged="false"/>
        <position-residual position="D095" samples="60" mean="-0.9231596956960857" rms="5.83886367220927" flagged="false"/>
        <position-residual position="D096" samples="60" mean="-0.8711735691758804" rms="4.514166558380558" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="-0.08919214202614967" rms="4.44548739439445" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.9799102395918453" rms="4.5351177194426935" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.3294373298995197" rms="4.569981587061749" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.0597343433109927" rms="4.337181932314463" flagged="false"/>
        <position-residual position="D101" samples="120" mean="1.0656242106924765" rms="4.322417586531483" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.7134857858036412" rms="4.070442375836699" flagged="false"/>
        <position-residual position="D103" samples="60" mean="0.274567891494371" rms="3.789706689785978" flagged="false"/>
        <position-residual position="D104" samples="60" mean="0.7318318044708576" rms="4.246929962773289" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-7.3569651419993664e-06" sigma="4.5900133963171183e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="4.998387067297356e-06" sigma="3.958679063564584e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-0.0002395988624455284" sigma="6.7256142015933514e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-0.0004949726270974265" sigma="1.0773005828857686e-05" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="-3.5658169650090944e-07" sigma="7.316260336464302e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="-5.827054295859941e-07" sigma="7.510456766666514e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="4.741700838173395e-07" sigma="7.489172144493639e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="1.5703013541677988" sigma="1.0773005828857686e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="1.5705567279618018" sigma="6.7256132537182926e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
      <bias-length-groups>
        <bias-length-group shortest="3.0" longest="18.0" positions="102" sigma="0.48481368110953593" sigma-data="0.4003973816549512" dof="INF"/>
        <bias-length-group shortest="72.0" longest="72.0" positions="26" sigma="0.48481368110953593" sigma-data="0.3518071261032535" dof="INF"/>
      </bias-length-groups>
    </channel-fit>
  </fits>
  <apply-model gauss-newton-steps="3" redundant="true">
    <channels>
      <item>G1</item>
      <item>G2</item>
      <item>G3</item>
      <item>G4</item>
    </channels>
    <unknowns>
      <item>w_x</item>
      <item>w_y</item>
      <item>w_z</item>
    </unknowns>
    <auxiliary>
      <item>a_x</item>
      <item>a_y</item>
      <item>a_z</item>
    </auxiliary>
    <rows>
      <apply-row channel="G1">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
          <item>w_x^2</item>
          <item>w_x*w_y</item>
          <item>w_x*w_z</item>
          <item>w_y^2</item>
          <item>w_y*w_z</item>
          <item>w_z^2</item>
          <item>w_x^3</item>
          <item>w_x^2*w_y</item>
          <item>w_x^2*w_z</item>
          <item>w_x*w_y^2</item>
          <item>w_x*w_y*w_z</item>
          <item>w_x*w_z^2</item>
          <item>w_y^3</item>
          <item>w_y^2*w_z</item>
          <item>w_y*w_z^2</item>
          <item>w_z^3</item>
        </features>
        <coefficients>-1.2349037473844213 -0.03823595583507289 0.06599645351536597 -0.12727166714080348 141421.43243908565 -141337.9068539633 60.06939762862692 7.328907438581106 -14.376046928130378 -0.3885782148763056 7.127266279435919 0.004684624418571711 0.046447338438245826 12.68451159403498 -38.20181435619228 0.3436902501043492 38.927798863863316 -1.0791539872790108 0.006067743923743488 -13.006402548869541 0.15195802787057014 0.34900978515621295 -0.0015485709893624832</coefficients>
      </apply-row>
      <apply-row channel="G2">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
          <item>w_x^2</item>
          <item>w_x*w_y</item>
          <item>w_x*w_z</item>
          <item>w_y^2</item>
          <item>w_y*w_z</item>
          <item>w_z^2</item>
          <item>w_x^3</item>
          <item>w_x^2*w_y</item>
          <item>w_x^2*w_z</item>
          <item>w_x*w_y^2</item>
          <item>w_x*w_y*w_z</item>
          <item>w_x*w_z^2</item>
          <item>w_y^3</item>
          <item>w_y^2*w_z</item>
          <item>w_y*w_z^2</item>
          <item>w_z^3</item>
        </features>
        <coefficients>1.0000317203527698 -0.09938871683694417 0.01929249780318273 0.13629396327264134 -107.37660572155684 -74.94464556239204 200050.59590558574 0.03245997259724405 0.2032738002574637 0.42612380400884925 0.07186212967142314 0.08191212587888748 -11.673870966275377 -0.2223698982687897 -0.015739756631609553 0.05619319229078447 0.5074561845928459 -0.2845097336463994 -0.21564069156375276 -0.11692039088243779 -0.5052760189133124 0.26689066894002517 27.414296883133964</coefficients>
      </apply-row>
      <apply-row channel="G3">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
          <item>w_x^2</item>
          <item>w_x*w_y</item>
          <item>w_x*w_z</item>
          <item>w_y^2</item>
          <item>w_y*w_z</item>
          <item>w_z^2</item>
          <item>w_x^3</item>
          <item>w_x^2*w_y</item>
          <item>w_x^2*w_z</item>
          <item>w_x*w_y^2</item>
          <item>w_x*w_y*w_z</item>
          <item>w_x*w_z^2</item>
          <item>w_y^3</item>
          <item>w_y^2*w_z</item>
          <item>w_y*w_z^2</item>
          <item>w_z^3</item>
        </features>
        <coefficients>-0.7330021680971548 -0.061052012807998386 -0.078333235522946 -0.09618646676260702 141341.78904096724 141451.3446510399 -39.27596543058942 4.8087995084901936 9.627930389181271 -0.12322578114489723 4.930965197624694 -0.03981988602066918 0.0070680875684135495 -11.309943015761608 -34.374441159682824 0.74150695192243 -33.389549207784086 -1.1030613599449575 -0.21279398473831193 -11.267907724096943 0.04738741598885502 0.506032726647055 0.03535999991437884</coefficients>
      </apply-row>
      <apply-row channel="G4">
        <features>
          <item>1</item>
          <item>a_x</item>
          <item>a_y</item>
          <item>a_z</item>
          <item>w_x</item>
          <item>w_y</item>
          <item>w_z</item>
          <item>w_x^2</item>
          <item>w_x*w_y</item>
          <item>w_x*w_z</item>
          <item>w_y^2</item>
          <item>w_y*w_z</item>
          <item>w_z^2</item>
          <item>w_x^3</item>
          <item>w_x^2*w_y</item>
          <item>w_x^2*w_z</item>
          <item>w_x*w_y^2</item>
          <item>w_x*w_y*w_z</item>
          <item>w_x*w_z^2</item>
          <item>w_y^3</item>
          <item>w_y^2*w_z</item>
          <item>w_y*w_z^2</item>
          <item>w_z^3</item>
        </features>
        <coefficients>1.4718678331522854 0.015354168846499339 -0.14951299936073006 0.07133935241508102 47.935229420331446 -99.0264631399019 200064.50787692962 -0.055145107914124886 0.13485921934913922 0.09508109068206429 -0.1479623242778887 -0.038190194839157816 -8.550759230706545 -0.22856174544810962 -0.3380729177050865 0.110004992769643 0.4100771077696682 -0.24273517962403202 -0.1778655975659197 -0.0907758101261542 -0.7121785725358059 0.4497873338618517 41.13406718462488</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="15">
        <pinv>
          <row>3.5379449039684606e-06 -2.126752463621816e-09 3.5351077309180496e-06 1.758336104849888e-09</row>
          <row>-3.535206048504237e-06 1.179231724445138e-09 3.537198769850024e-06 5.767069155395844e-10</row>
          <row>-1.0115724978913078e-09 2.49919422661469e-06 2.0631212029193497e-09 2.499368092741156e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="7">
        <pinv>
          <row>3.5379460198561337e-06 -3.6829425501759285e-10 3.5351085466222055e-06 0.0</row>
          <row>-3.5352056825104218e-06 1.7559786881162396e-09 3.537199037388308e-06 0.0</row>
          <row>5.745941293109724e-10 4.99873588243129e-06 3.2225951730665684e-09 0.0</row>
        </pinv>
      </mask-table>
      <mask-table mask="13">
        <pinv>
          <row>3.5379462535694094e-06 0.0 3.535108717464569e-06 -3.6826868141541917e-10</row>
          <row>-3.535206796824638e-06 0.0 3.537198222834338e-06 1.7558567565368707e-09</row>
          <row>-2.5975186524292486e-09 0.0 9.038083963697811e-10 4.9983887804051755e-06</row>
        </pinv>
      </mask-table>
    </masks>
    <limits step-tolerance="0.4497042728513006" false-alarm="1e-06">
      <residual-sigma>4.539230920811101 4.507770415930328 4.504468905299135 4.497042728513006</residual-sigma>
      <output-range>4.188910765648842 4.188910765648842 4.188910765648842</output-range>
      <auxiliary-range>19.63104 19.63104 19.63104</auxiliary-range>
      <chi2-threshold>23.928126976934827</chi2-threshold>
    </limits>
  </apply-model>
  <verdict passed="true">
    <channels>
      <channel-verdict channel="G1" passed="true">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="G2" passed="true">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="G3" passed="true">
        <failed-parameters/>
      </channel-verdict>
      <channel-verdict channel="G4" passed="true">
        <failed-parameters/>
      </channel-verdict>
    </channels>
  </verdict>
  <canonical>
    <channels>
      <canonical-channel channel="G1">
        <coefficients>-1.063125025705867 -0.02898316030180698 0.08215580358774817 -0.12023074753221946 141421.4676987675 -141337.82235737963 60.097730993200884</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.317192923534464e-06" sigma-noise="5.815266035866019e-07" sigma-stand="3.2761263008218355e-10" sigma-total="5.815266959983741e-07" unit="rad/s" sigma-model="9.922830362102808e-12" formula-value="5.315074494432622e-06" sigma-noise-corrected="5.815266037153847e-07" coverage-factor="2.0">
            <stand-contributions>7.940933880509067e-28 2.6164480096402264e-19 3.8595060491937364e-11 1.1731218295670904e-18 4.9734951666088326e-11 3.1440267804916465e-10 6.710403509723348e-11 3.859506049193736e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.001474704260759e-06" sigma-noise="4.360170870012107e-12" sigma-stand="3.7262135324846435e-11" sigma-total="3.809054834506309e-11" unit="rad/s per reading unit" sigma-model="9.3336438218247e-12" formula-value="4.999482181712049e-06" sigma-noise-corrected="7.900831871418348e-12" coverage-factor="2.0">
            <stand-contributions>1.2495556738700827e-32 2.46138609256361e-19 3.630340847551361e-11 1.1033946434515806e-18 9.408270669697353e-20 6.355700994627287e-12 4.117639156685268e-12 3.6303408475513605e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="3.9317655100355983e-07" sigma-noise="1.0261643039792191e-07" sigma-stand="5.662255070274848e-11" sigma-total="1.02616446267886e-07" unit="rad/s/(m/s^2)" sigma-model="1.2365638608516388e-11" formula-value="3.905741699720086e-07" sigma-noise-corrected="1.0261643064605534e-07" coverage-factor="2.0">
            <stand-contributions>8.011323923817788e-13 8.421832823504841e-12 4.743298918216711e-11 2.0267884031257544e-11 7.600455307605565e-12 1.7356769078199275e-11 9.609648415194457e-12 4.74329891821671e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-5.582625530595531e-07" sigma-noise="1.0261643038792724e-07" sigma-stand="4.003063590075306e-11" sigma-total="1.0261643845453228e-07" unit="rad/s/(m/s^2)" sigma-model="1.2325249852816127e-11" formula-value="-5.580172214488181e-07" sigma-noise-corrected="1.0261643064656362e-07" coverage-factor="2.0">
            <stand-contributions>1.1375098885429457e-12 3.921262056380548e-21 6.514006294718742e-12 8.145069172431118e-20 9.309552314499095e-12 3.480204314233882e-11 1.6138503955038935e-11 6.514006294718742e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="2.919007981747525e-07" sigma-noise="1.0261643041703869e-07" sigma-stand="5.165367992560374e-11" sigma-total="1.0261644360299782e-07" unit="rad/s/(m/s^2)" sigma-model="1.2034253785554859e-11" formula-value="2.9180891115494566e-07" sigma-noise-corrected="1.02616430602631e-07" coverage-factor="2.0">
            <stand-contributions>5.947739868590809e-13 1.7651195002160725e-20 5.776736832688437e-12 1.8470664025459468e-19 9.307687010505135e-12 4.774859072791791e-11 1.6354924165371705e-11 5.776736832688436e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.0004252062637513099" sigma-noise="1.2332437434814532e-06" sigma-stand="1.133395481797655e-05" sigma-total="1.1567239515589434e-05" unit="rad" sigma-model="2.7096661675637558e-06" formula-value="0.00042498665286494486" sigma-noise-corrected="2.3113844758239243e-06" coverage-factor="2.0">
            <stand-contributions>1.6808310047077523e-26 9.434944075443849e-15 1.121306792316312e-06 6.750766274967045e-14 2.1030103124147209e-13 3.8956085183429825e-06 1.0583612987823571e-05 1.1213067923163118e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7851023904161702" sigma-noise="8.717770513360138e-07" sigma-stand="7.258701861221383e-06" sigma-total="7.407157604811221e-06" unit="rad" sigma-model="1.7726337124658201e-06" formula-value="0.7851074997769949" sigma-noise-corrected="1.4755443308873998e-06" coverage-factor="2.0">
            <stand-contributions>2.2499312661442354e-27 5.467005669995764e-16 7.865911625740992e-07 4.218309365355285e-16 8.643527498715214e-14 7.165707275076804e-06 8.464508517333114e-07 7.865911625740991e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>1.0316666871736693 -0.12336023219547551 0.033478636164880386 0.11719256109620302 -107.32951524891266 -74.89673124847427 200050.5984487299</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-5.157027643960097e-06" sigma-noise="6.066972749674603e-07" sigma-stand="1.386994928126502e-10" sigma-total="6.066972909776687e-07" unit="rad/s" sigma-model="9.886721927254899e-12" formula-value="-5.153929441956819e-06" sigma-noise-corrected="6.066972751233457e-07" coverage-factor="2.0">
            <stand-contributions>6.617444900424222e-29 2.478536431649303e-19 3.746406975265428e-11 1.3614584076409434e-18 4.973495166875468e-11 9.193083565390964e-11 8.30368186849113e-11 3.7464069752654275e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.998734288967082e-06" sigma-noise="4.734880014013827e-12" sigma-stand="3.896730221502515e-11" sigma-total="3.985679633596627e-11" unit="rad/s per reading unit" sigma-model="9.583252011516786e-12" formula-value="4.995731284610809e-06" sigma-noise-corrected="8.373384754661074e-12" coverage-factor="2.0">
            <stand-contributions>2.0194839173657903e-32 2.4023905458427576e-19 3.631412292363737e-11 1.3196852232045909e-18 6.16895809568463e-20 1.1841709852326758e-11 6.806017245073196e-12 3.6314122923637367e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.860825312049045e-07" sigma-noise="1.0705805767898622e-07" sigma-stand="5.03485618378465e-11" sigma-total="1.0705806970313014e-07" unit="rad/s/(m/s^2)" sigma-model="1.087728616081546e-11" formula-value="-5.894222546880216e-07" sigma-noise-corrected="1.0705805786386466e-07" coverage-factor="2.0">
            <stand-contributions>1.1941955825160655e-12 8.421832874135114e-12 4.0387482766078845e-11 2.026788406306652e-11 9.94483051647926e-15 1.5057821821176234e-11 1.3328121922323462e-11 4.038748276607884e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="5.5430156324313e-07" sigma-noise="1.0705805767856981e-07" sigma-stand="3.1232386025427034e-11" sigma-total="1.0705806237611595e-07" unit="rad/s/(m/s^2)" sigma-model="1.0333498962836827e-11" formula-value="5.539772538277272e-07" sigma-noise-corrected="1.0705805782035464e-07" coverage-factor="2.0">
            <stand-contributions>1.1294390174807442e-12 1.9080612437272217e-20 5.872190767767748e-12 7.18288104536772e-20 1.0748666667854995e-11 2.0983633330062114e-11 1.958346626168984e-11 5.872190767767747e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="3.1732163076503176e-07" sigma-noise="1.0705805767770844e-07" sigma-stand="3.5612972200188504e-11" sigma-total="1.0705806370232038e-07" unit="rad/s/(m/s^2)" sigma-model="9.798262254677745e-12" formula-value="3.1715803983118115e-07" sigma-noise-corrected="1.0705805777897476e-07" coverage-factor="2.0">
            <stand-contributions>6.465712071597464e-13 4.635616040332691e-20 5.05302267087607e-12 1.5511749127720037e-19 1.0748664509368302e-11 2.7631239171364717e-11 1.905408615577892e-11 5.05302267087607e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5704219378736441" sigma-noise="9.472159194218236e-07" sigma-stand="1.0647413074816848e-05" sigma-total="1.0760791894729707e-05" unit="rad" sigma-model="1.8083712421321526e-06" formula-value="1.5704196006256002" sigma-noise-corrected="1.557959247188388e-06" coverage-factor="2.0">
            <stand-contributions>2.6138907356675675e-27 2.0219995727974173e-15 8.041152067788964e-07 2.637874767209165e-15 1.2734350538266437e-13 1.322664142709696e-06 1.0533987728915387e-05 8.041152067788962e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5713328385487282" sigma-noise="9.472157830962094e-07" sigma-stand="6.125921220930992e-06" sigma-total="6.327924698512114e-06" unit="rad" sigma-model="1.8343596598954373e-06" formula-value="1.5713373891922071" sigma-noise-corrected="1.5861021987838511e-06" coverage-factor="2.0">
            <stand-contributions>6.700162961679525e-27 1.366129705281491e-14 8.197900130626362e-07 5.817753458099265e-14 6.141108163403159e-14 5.892977195106357e-06 1.45634966983779e-06 8.197900130626362e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.5639583506095756 -0.022277106123988907 -0.1240573910039743 -0.1227512186868442 141341.8129416809 141451.27835230174 -39.26743358178402</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="2.8202862710230115e-06" sigma-noise="6.419589409738415e-07" sigma-stand="3.284745342405142e-10" sigma-total="6.419590251116076e-07" unit="rad/s" sigma-model="5.105734402147551e-12" formula-value="2.8212742282644218e-06" sigma-noise-corrected="6.4195894107546e-07" coverage-factor="2.11" effective-dof="23.932792489895835">
            <stand-contributions>5.293955920339378e-28 1.1589009474288759e-19 2.0468939129162976e-11 5.105603117176992e-19 4.9734951666310166e-11 3.1656561608326377e-10 6.917367777798198e-11 2.0468939129162974e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.000876869674151e-06" sigma-noise="4.81350280035513e-12" sigma-stand="3.850299887631499e-11" sigma-total="3.9255393434569434e-11" unit="rad/s per reading unit" sigma-model="9.053388993334393e-12" formula-value="5.002628849526862e-06" sigma-noise-corrected="7.648855550559425e-12" coverage-factor="2.0">
            <stand-contributions>1.262177448353619e-33 2.0544191515520988e-19 3.629512728650709e-11 9.054411655965835e-19 8.376405859778491e-20 1.1577574724534718e-11 4.234508067785257e-12 3.6295127286507086e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="5.174800319804833e-07" sigma-noise="1.1328034622005668e-07" sigma-stand="5.963016380439843e-11" sigma-total="1.1328036208163851e-07" unit="rad/s/(m/s^2)" sigma-model="1.2294209243682362e-11" formula-value="5.198135495213655e-07" sigma-noise-corrected="1.1328034638714118e-07" coverage-factor="2.11" effective-dof="23.932793185652034">
            <stand-contributions>1.0544118538406188e-12 8.421832869239735e-12 4.8374796560901887e-11 2.02678837999675e-11 7.600453966893806e-12 2.3587928799080798e-11 9.759653226952749e-12 4.837479656090188e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.7992048010543536e-07" sigma-noise="1.1328034624654444e-07" sigma-stand="4.8336637667475425e-11" sigma-total="1.1328035677640056e-07" unit="rad/s/(m/s^2)" sigma-model="1.3191189301599026e-11" formula-value="1.7998340453408425e-07" sigma-noise-corrected="1.1328034646379778e-07" coverage-factor="2.11" effective-dof="23.932788631336237">
            <stand-contributions>3.6660407213359103e-13 3.883163192039407e-20 6.409286894086858e-12 2.0789462207742217e-19 9.309229552716136e-12 4.38475343851644e-11 1.689788057278605e-11 6.409286894086857e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.884574611611931e-07" sigma-noise="1.132803462131333e-07" sigma-stand="3.065129905407312e-11" sigma-total="1.13280350603439e-07" unit="rad/s/(m/s^2)" sigma-model="1.3099274018876972e-11" formula-value="-6.886917370682177e-07" sigma-noise-corrected="1.1328034645663795e-07" coverage-factor="2.11" effective-dof="23.93278341759968">
            <stand-contributions>1.4027936597575942e-12 2.1630428871655118e-20 8.788459035454627e-12 1.3457495290317157e-19 9.308010919560687e-12 2.2153586247432186e-11 1.6795965896882725e-11 8.788459035454625e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.141870257532511" sigma-noise="1.3606988326080311e-06" sigma-stand="1.1812875910038924e-05" sigma-total="1.2051106970485536e-05" unit="rad" sigma-model="2.7629441460478757e-06" formula-value="3.141869257649609" sigma-noise-corrected="2.3843535702800324e-06" coverage-factor="2.0">
            <stand-contributions>7.080666043453917e-27 1.3693022882778177e-14 1.4922494929817472e-06 7.117346069031067e-14 1.209441655417277e-13 5.0288309067732e-06 1.0583280226010423e-05 1.492249492981747e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7857852692243243" sigma-noise="9.625317570893861e-07" sigma-stand="4.8097949090581125e-06" sigma-total="5.079389133896843e-06" unit="rad" sigma-model="1.9047483425029537e-06" formula-value="0.7857860569463284" sigma-noise-corrected="1.6328095131851664e-06" coverage-factor="2.0">
            <stand-contributions>7.080666043453917e-27 1.2843722317320551e-15 9.779963790021209e-07 6.6306491437882985e-15 8.740399254575014e-14 4.635701593708376e-06 8.236237701622499e-07 9.779963790021208e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>1.757291682182878 -0.003398293344575858 -0.17966092952245313 0.10804488416009106 48.00899644839639 -98.96224371131542 200064.46363903198</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-8.783625960529353e-06" sigma-noise="5.817415949157974e-07" sigma-stand="1.4109389185849307e-10" sigma-total="5.81741612278793e-07" unit="rad/s" sigma-model="1.6780592950555882e-11" formula-value="-8.775711245571919e-06" sigma-noise-corrected="5.817415951685449e-07" coverage-factor="2.0">
            <stand-contributions>0.0 4.2566749847150477e-19 6.3757330642568e-11 2.309155674930463e-18 4.973495166943705e-11 7.847234881764362e-11 8.467800299065017e-11 6.3757330642568e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.998388172883446e-06" sigma-noise="4.363510600631105e-12" sigma-stand="3.8938638373828896e-11" sigma-total="3.9785514195092287e-11" unit="rad/s per reading unit" sigma-model="9.549122137825106e-12" formula-value="4.993884289122136e-06" sigma-noise-corrected="8.165144295116267e-12" coverage-factor="2.0">
            <stand-contributions>3.2816613657194095e-32 2.4222333669293707e-19 3.6281587270500133e-11 1.3140566385609348e-18 6.171530545705068e-20 1.1848816006415582e-11 6.8048517278734334e-12 3.628158727050013e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.404903181065069e-07" sigma-noise="1.0265436781292151e-07" sigma-stand="5.1540107940965575e-11" sigma-total="1.0265438094102055e-07" unit="rad/s/(m/s^2)" sigma-model="1.0857108723677284e-11" formula-value="-5.455384951462344e-07" sigma-noise-corrected="1.0265436800254257e-07" coverage-factor="2.0">
            <stand-contributions>1.1012973700965552e-12 8.421832875966366e-12 4.065735292451995e-11 2.0267884037423817e-11 8.35724887756821e-15 1.779592759442848e-11 1.3682463931500927e-11 4.065735292451995e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-6.227009499169556e-07" sigma-noise="1.0265436781136346e-07" sigma-stand="3.273113489719473e-11" sigma-total="1.0265437319825786e-07" unit="rad/s/(m/s^2)" sigma-model="1.0599910232379645e-11" formula-value="-6.221252923327146e-07" sigma-noise-corrected="1.0265436798013034e-07" coverage-factor="2.0">
            <stand-contributions>1.2688088861658991e-12 7.58360169800243e-20 6.5026311355521665e-12 3.8483232730368703e-19 1.0748665625791376e-11 2.273260206808613e-11 1.9867190348557575e-11 6.502631135552166e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="6.469061907294892e-07" sigma-noise="1.0265436781148648e-07" sigma-stand="3.565448039981174e-11" sigma-total="1.0265437410915651e-07" unit="rad/s/(m/s^2)" sigma-model="9.824794817900578e-12" formula-value="6.463500559138833e-07" sigma-noise-corrected="1.0265436791730145e-07" coverage-factor="2.0">
            <stand-contributions>1.3181292294845083e-12 2.8329584077918524e-20 6.471352914980903e-12 7.689482701676965e-20 1.0748666902619377e-11 2.7273901294802982e-11 1.9178315443674473e-11 6.471352914980902e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5703016750519536" sigma-noise="8.729835649697222e-07" sigma-stand="1.0647694858770259e-05" sigma-total="1.0754794348787506e-05" unit="rad" sigma-model="1.8020534347993644e-06" formula-value="1.570300132265671" sigma-noise-corrected="1.5139998940650806e-06" coverage-factor="2.0">
            <stand-contributions>9.132073962585427e-27 1.7699245940067718e-15 8.043161541064525e-07 3.261976190750462e-15 1.2729750848878495e-13 1.3243250682180323e-06 1.0534048376510227e-05 8.043161541064523e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5705563591925538" sigma-noise="8.72983539834583e-07" sigma-stand="6.119939686751216e-06" sigma-total="6.311475589277115e-06" unit="rad" sigma-model="1.8282290834844866e-06" formula-value="1.5705615822081578" sigma-noise-corrected="1.5430691314935738e-06" coverage-factor="2.0">
            <stand-contributions>7.279189390466644e-28 1.3299021063740198e-14 8.203876074599718e-07 5.909672115944001e-14 6.143383167535761e-14 5.886609738554873e-06 1.4566129790321325e-06 8.203876074599716e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
    </channels>
    <usage>
      <canonical-usage kind="gyro" used="36" total="128">
        <positions/>
      </canonical-usage>
    </usage>
    <checks>
      <canonical-check name="D± +x" channel="G1" value="31.569166666645323" unit="reading units"/>
      <canonical-check name="D± +y" channel="G1" value="31.055416666662786" unit="reading units"/>
      <canonical-check name="D± +z" channel="G1" value="1.147916666666673" unit="reading units"/>
      <canonical-check name="D± -x" channel="G1" value="31.179583333343032" unit="reading units"/>
      <canonical-check name="D± -y" channel="G1" value="30.752916666668607" unit="reading units"/>
      <canonical-check name="D± -z" channel="G1" value="-0.20958333333333545" unit="reading units"/>
      <canonical-check name="D± +x" channel="G2" value="-0.02416666666665712" unit="reading units"/>
      <canonical-check name="D± +y" channel="G2" value="0.5787499999999972" unit="reading units"/>
      <canonical-check name="D± +z" channel="G2" value="-51.42125" unit="reading units"/>
      <canonical-check name="D± -x" channel="G2" value="0.5345833333333346" unit="reading units"/>
      <canonical-check name="D± -y" channel="G2" value="-0.3791666666666602" unit="reading units"/>
      <canonical-check name="D± -z" channel="G2" value="-50.05375000001165" unit="reading units"/>
      <canonical-check name="D± +x" channel="G3" value="20.790416666662786" unit="reading units"/>
      <canonical-check name="D± +y" channel="G3" value="21.109583333343036" unit="reading units"/>
      <canonical-check name="D± +z" channel="G3" value="-0.5104166666666685" unit="reading units"/>
      <canonical-check name="D± -x" channel="G3" value="20.159583333354675" unit="reading units"/>
      <canonical-check name="D± -y" channel="G3" value="21.656666666662787" unit="reading units"/>
      <canonical-check name="D± -z" channel="G3" value="-0.08875000000000277" unit="reading units"/>
      <canonical-check name="D± +x" channel="G4" value="-0.6837499999999985" unit="reading units"/>
      <canonical-check name="D± +y" channel="G4" value="-1.8579166666666684" unit="reading units"/>
      <canonical-check name="D± +z" channel="G4" value="-37.45666666668025" unit="reading units"/>
      <canonical-check name="D± -x" channel="G4" value="-1.14458333333333" unit="reading units"/>
      <canonical-check name="D± -y" channel="G4" value="0.2737500000000057" unit="reading units"/>
      <canonical-check name="D± -z" channel="G4" value="-38.19124999998836" unit="reading units"/>
    </checks>
    <table>
      <normalised-error channel="G1" parameter="mu" value="0.04590699114904062"/>
      <normalised-error channel="G1" parameter="beta" value="0.6324403884987301"/>
      <normalised-error channel="G1" parameter="tau" value="0.008100767142719524"/>
      <normalised-error channel="G1" parameter="rho" value="0.008100766302548811"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.008100766361114278"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.999194520669213"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.2920961815013183"/>
      <normalised-error channel="G2" parameter="mu" value="0.04789401301843154"/>
      <normalised-error channel="G2" parameter="beta" value="0.6316473423696596"/>
      <normalised-error channel="G2" parameter="tau" value="0.008451398579886239"/>
      <normalised-error channel="G2" parameter="rho" value="0.008451398101269422"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.008451398096079596"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.9107809388719434"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.9107806262683058"/>
      <normalised-error channel="G3" parameter="mu" value="0.05067765139524206"/>
      <normalised-error channel="G3" parameter="beta" value="0.6332600188404698"/>
      <normalised-error channel="G3" parameter="tau" value="0.008942599920430037"/>
      <normalised-error channel="G3" parameter="rho" value="0.008942599211508235"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.008942599158671245"/>
      <normalised-error channel="G3" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.29367508875128717"/>
      <normalised-error channel="G4" parameter="mu" value="0.045923957133792215"/>
      <normalised-error channel="G4" parameter="beta" value="0.6309803144368915"/>
      <normalised-error channel="G4" parameter="tau" value="0.008103761701735015"/>
      <normalised-error channel="G4" parameter="rho" value="0.008103761208448764"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.008103761209290348"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.9103185304318855"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.9103183903413863"/>
    </table>
  </canonical>
  <noise>
    <channels>
      <noise-channel channel="G1" averaging-time="10.0" budget-value="0.29901595181361873">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.4593383689710056 3.1730641633960825 2.2171806341336704 1.6013384999801101 1.0664811577351874 0.694339861208771</sigma-of-mean>
        <allan-deviation>4.471373537737147 3.1829156025813274 2.181281896516049 1.5425602364656041 1.076162727343773 0.7475398795340468</allan-deviation>
      </noise-channel>
      <noise-channel channel="G2" averaging-time="10.0" budget-value="0.3442280965642381">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.452521492499889 3.155843654122192 2.2757664741255392 1.62327931484122 1.1450960470383071 0.7832705501719159</sigma-of-mean>
        <allan-deviation>4.402631302869581 3.1708535519076104 2.208799014641819 1.529407746044173 1.1238837431648936 0.8605702414105951</allan-deviation>
      </noise-channel>
      <noise-channel channel="G3" averaging-time="10.0" budget-value="0.3302689828720116">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.418386770805919 3.1725099059394664 2.241993704176683 1.5645844960425705 1.1802821290353265 0.8294216516918351</sigma-of-mean>
        <allan-deviation>4.4293629853371845 3.1051409340361453 2.2039712890351795 1.51098256469239 1.224922290465234 0.8256724571800291</allan-deviation>
      </noise-channel>
      <noise-channel channel="G4" averaging-time="10.0" budget-value="0.3000860077708409">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.338918539785652 3.0780556927597873 2.163042576864761 1.543376109720313 1.11130348233833 0.81757229949355</sigma-of-mean>
        <allan-deviation>4.397767062112191 3.0260664838658773 2.075025636946193 1.503937152322081 1.077365302975623 0.7502150194271022</allan-deviation>
      </noise-channel>
    </channels>
  </noise>
  <budget monte-carlo-runs="0">
    <entries>
      <budget-entry position="S01" channel="G1" sigma-stand="0.00013977913261738583" sigma-channel="0.16896456839799018" sigma-noise="0.29901595181361873" total="0.34345244845703077">
        <stand>7.651089236608057e-07 1.1693936518358538e-05 0.0 2.8116797392675387e-05 8.435320757945479e-05 6.61769659232148e-05 8.435320757945479e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 5.842945824743481e-05 0.09872822020885985 0.07526546502955142 0.07114641621057119 6.714082783115914e-05 6.267541248505392e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00016699880928908485" sigma-channel="0.1736673653201697" sigma-noise="0.3442280965642381" total="0.3855559156984756">
        <stand>1.9892371582682852e-06 1.1248395884821639e-05 0.0 5.848531368608437e-05 4.4728419889703304e-08 0.00015600507335114408 4.4728419889703304e-08 0.0</stand>
        <channel-parameters>0.09188934965130247 8.061710895884348e-05 7.71649748555594e-05 0.10435110505495433 0.10405541987127237 3.3131101924667034e-08 7.220512696510601e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00014204246449540651" sigma-channel="0.16914808001888937" sigma-noise="0.3302689828720116" total="0.37106427232684563">
        <stand>1.2204331998750613e-06 1.1681762448311974e-05 0.0 2.8129986418419797e-05 8.442090945970162e-05 7.066139430359347e-05 8.442090945970162e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 6.529618583311937e-05 0.0984271786712228 0.07138479602147514 0.07548675719895855 6.951088845389031e-05 4.425125005991465e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.0001756019653479748" sigma-channel="0.17356036612468684" sigma-noise="0.3000860077708409" total="0.34666243463234775">
        <stand>3.0742522462410407e-07 1.1262017542877014e-05 0.0 5.8458481695228825e-05 5.9100916286638187e-08 0.00016520206299171485 5.9100916286638187e-08 0.0</stand>
        <channel-parameters>0.09182989101320145 7.55035686907899e-05 3.44236782043234e-05 0.10428810314246151 0.1039925508290037 4.3775890302824204e-08 7.638771399691073e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="7.189315645895254e-05" sigma-channel="0.16896456494485462" sigma-noise="0.29901595181361873" total="0.3434524258389134">
        <stand>7.651089236608057e-07 3.7371719257068165e-06 0.0 6.94397661547621e-05 3.585058304688794e-08 1.822609134750014e-05 3.585058304688794e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 1.4217188308549021e-05 0.09872822020885985 0.07526546502955142 0.07114641621057119 2.853522578534451e-08 0.00010237702533953199</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.00022985091303392505" sigma-channel="0.1736673698126114" sigma-noise="0.3442280965642381" total="0.38555595006861326">
        <stand>1.9892371582682852e-06 1.3093546323842976e-08 0.0 5.407788780225537e-10 0.00011939408060042534 0.00015594098890760573 0.00011939408060042534 0.0</stand>
        <channel-parameters>0.09188934965130247 1.5576943685625402e-05 7.71649748555594e-05 0.10435110505495433 0.10405541987127237 8.843722768049792e-05 7.217545531720242e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="2.738003301427055e-05" sigma-channel="0.16914808426425565" sigma-noise="0.3302689828720116" total="0.37106424808548594">
        <stand>1.2204331998750613e-06 1.9643740336243554e-05 0.0 1.3220057272865665e-05 2.3440658904515294e-08 1.3694130240456958e-05 2.3440658904515294e-08 0.0</stand>
        <channel-parameters>0.09016159273176703 0.00011051181807668615 0.0984271786712228 0.07138479602147514 0.07548675719895855 1.9300680800829794e-08 1.6639033698981425e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.0002362522576415129" sigma-channel="0.1735603725556141" sigma-noise="0.3000860077708409" total="0.34666247388001775">
        <stand>3.0742522462410407e-07 1.609879507412465e-09 0.0 3.847629606663846e-08 0.00011940238353509255 0.0001652306716675306 0.00011940238353509255 0.0</stand>
        <channel-parameters>0.09182989101320145 1.0452835545630974e-05 3.44236782043234e-05 0.10428810314246151 0.1039925508290037 8.844102548558435e-05 7.640094974164373e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.0001602915305718614" sigma-channel="0.16896456839752008" sigma-noise="0.29901595181361873" total="0.3434524574175287">
        <stand>7.651089236608057e-07 1.168717605305594e-05 0.0 2.815190745446791e-05 8.435320757945479e-05 0.00010262914861821507 8.435320757945479e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 5.839189329080066e-05 0.09872822020885985 0.07526546502955142 0.07114641621057119 6.714082783115914e-05 6.270914496174526e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.00016686531371453006" sigma-channel="0.1736673536142057" sigma-noise="0.3442280965642381" total="0.3855559103679166">
        <stand>1.9892371582682852e-06 1.1266148388544816e-05 0.0 5.84425907237255e-05 4.4728419889688686e-08 0.00015587690446406744 4.4728419889688686e-08 0.0</stand>
        <channel-parameters>0.09188934965130247 4.9414508043881085e-05 7.71649748555594e-05 0.10435110505495433 0.10405541987127237 3.31311019246562e-08 7.21458058926605e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00015746611117223303" sigma-channel="0.16914808002457185" sigma-noise="0.3302689828720116" total="0.3710642785541182">
        <stand>1.2204331998750613e-06 1.1686182732383418e-05 0.0 2.8107029944280488e-05 8.442090945970162e-05 9.804965478450743e-05 8.442090945970162e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 6.532128838198343e-05 0.0984271786712228 0.07138479602147514 0.07548675719895855 6.951088845389031e-05 4.4235920471981174e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00017566163545660877" sigma-channel="0.17356035828061528" sigma-noise="0.3000860077708409" total="0.346662430735358">
        <stand>3.0742522462410407e-07 1.1254092442870015e-05 0.0 5.847755414577264e-05 5.910091628662356e-08 0.0001652592803433463 5.910091628662356e-08 0.0</stand>
        <channel-parameters>0.09182989101320145 5.453353278853215e-05 3.44236782043234e-05 0.10428810314246151 0.1039925508290037 4.377589030281337e-08 7.641417239019522e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="2.9868706501323986e-05" sigma-channel="0.1689645660509359" sigma-noise="0.29901595181361873" total="0.34345242015732697">
        <stand>7.651089236608057e-07 1.964394064570766e-05 0.0 1.3171061307618805e-05 3.5850583046898266e-08 1.8226091347500156e-05 3.5850583046898266e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 0.00010260416322968646 0.09872822020885985 0.07526546502955142 0.07114641621057119 2.853522578535273e-08 2.3007532107267192e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.00022985091677923055" sigma-channel="0.1736673698169968" sigma-noise="0.3442280965642381" total="0.3855559500705908">
        <stand>1.9892371582682852e-06 4.6589573993353325e-09 0.0 4.3263741236894465e-08 0.00011939408060042534 0.00015594098890760573 0.00011939408060042534 0.0</stand>
        <channel-parameters>0.09188934965130247 1.562565722933699e-05 7.71649748555594e-05 0.10435110505495433 0.10405541987127237 8.843722768049792e-05 7.21754775405641e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="7.090257074963364e-05" sigma-channel="0.1691480637989703" sigma-noise="0.3302689828720116" total="0.37106424452030967">
        <stand>1.2204331998750613e-06 3.724204844451835e-06 0.0 6.945707363556594e-05 2.3440658904525638e-08 1.3694130240456977e-05 2.3440658904525638e-08 0.0</stand>
        <channel-parameters>0.09016159273176703 2.0105656138416628e-05 0.0984271786712228 0.07138479602147514 0.07548675719895855 1.9300680800838307e-08 7.18481368329144e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.00023625225549213233" sigma-channel="0.1735603725594967" sigma-noise="0.3000860077708409" total="0.34666247388196014">
        <stand>3.0742522462410407e-07 9.53497951440884e-09 0.0 1.9403845522808766e-08 0.00011940238353509255 0.0001652306716675306 0.00011940238353509255 0.0</stand>
        <channel-parameters>0.09182989101320145 1.0517200356626778e-05 3.44236782043234e-05 0.10428810314246151 0.1039925508290037 8.844102548558435e-05 7.640093664546223e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.00013977913261738583" sigma-channel="0.1689645759541668" sigma-noise="0.29901595181361873" total="0.34345245217436093">
        <stand>7.651089236608054e-07 1.169393651835854e-05 0.0 2.811679739267538e-05 8.435320757945479e-05 6.61769659232148e-05 8.435320757945477e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 7.724929702972085e-05 0.09872822020885985 0.07526546502955145 0.07114641621057119 6.714082783115914e-05 6.267541248505393e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00016699880928908485" sigma-channel="0.17366735868926597" sigma-noise="0.3442280965642381" total="0.3855559127116933">
        <stand>1.9892371582682857e-06 1.1248395884821635e-05 0.0 5.848531368608438e-05 4.4728419889703304e-08 0.00015600507335114408 4.472841988970297e-08 0.0</stand>
        <channel-parameters>0.09188934965130247 6.47763471047818e-05 7.716497485557701e-05 0.10435110505495433 0.10405541987127237 3.313110192466678e-08 7.220512696510601e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.0001420424644954065" sigma-channel="0.16914808481146648" sigma-noise="0.3302689828720116" total="0.37106427451152163">
        <stand>1.220433199875061e-06 1.1681762448311976e-05 0.0 2.8129986418419797e-05 8.442090945970162e-05 7.066139430359346e-05 8.442090945970161e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 7.671311710265121e-05 0.0984271786712228 0.07138479602147513 0.07548675719895856 6.95108884538903e-05 4.425125005991465e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.00017560196534797484" sigma-channel="0.17356035754827173" sigma-noise="0.3000860077708409" total="0.3466624303384711">
        <stand>3.0742522462410386e-07 1.126201754287701e-05 0.0 5.845848169522883e-05 5.9100916286638187e-08 0.00016520206299171488 5.9100916286640794e-08 0.0</stand>
        <channel-parameters>0.09182989101320145 5.218943836440598e-05 3.4423678204305804e-05 0.10428810314246151 0.1039925508290037 4.3775890302826136e-08 7.638771399691073e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="2.9868706501323982e-05" sigma-channel="0.16896457852743882" sigma-noise="0.29901595181361873" total="0.34345242629525713">
        <stand>7.651089236608054e-07 1.964394064570766e-05 0.0 1.3171061307618805e-05 3.585058304688794e-08 1.8226091347500153e-05 3.585058304689394e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 0.0001214240020119725 0.09872822020885985 0.07526546502955145 0.07114641621057119 2.8535225785349284e-08 2.3007532107267192e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.00022985091677923055" sigma-channel="0.17366736911417363" sigma-noise="0.3442280965642381" total="0.3855559497540156">
        <stand>1.9892371582682857e-06 4.6589573993346e-09 0.0 4.326374123691366e-08 0.00011939408060042534 0.00015594098890760573 0.00011939408060042534 0.0</stand>
        <channel-parameters>0.09188934965130247 2.1510462472467883e-07 7.716497485557701e-05 0.10435110505495433 0.10405541987127237 8.843722768049792e-05 7.21754775405641e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="7.090257074963364e-05" sigma-channel="0.16914806554133757" sigma-noise="0.3302689828720116" total="0.37106424531456045">
        <stand>1.220433199875061e-06 3.724204844451835e-06 0.0 6.945707363556594e-05 2.344065890449463e-08 1.3694130240456972e-05 2.3440658904521518e-08 0.0</stand>
        <channel-parameters>0.09016159273176703 3.152258740794846e-05 0.0984271786712228 0.07138479602147513 0.07548675719895856 1.9300680800834916e-08 7.18481368329144e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.00023625225549213233" sigma-channel="0.1735603727126132" sigma-noise="0.3000860077708409" total="0.3466624739586196">
        <stand>3.0742522462410386e-07 9.534979514409573e-09 0.0 1.9403845522827963e-08 0.00011940238353509255 0.0001652306716675306 0.00011940238353509255 0.0</stand>
        <channel-parameters>0.09182989101320145 1.279692996975714e-05 3.4423678204305804e-05 0.10428810314246151 0.1039925508290037 8.844102548558435e-05 7.640093664546223e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00016029153057186142" sigma-channel="0.1689645759495126" sigma-noise="0.29901595181361873" total="0.34345246113280037">
        <stand>7.651089236608054e-07 1.168717605305594e-05 0.0 2.8151907454467904e-05 8.435320757945479e-05 0.0001026291486182151 8.43532075794548e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 7.721173207308671e-05 0.09872822020885985 0.07526546502955145 0.07114641621057119 6.714082783115916e-05 6.270914496174524e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.00016686531371453003" sigma-channel="0.17366735884390658" sigma-noise="0.3442280965642381" total="0.38555591272354983">
        <stand>1.9892371582682857e-06 1.1266148388544816e-05 0.0 5.844259072372549e-05 4.4728419889717935e-08 0.0001558769044640674 4.472841988971828e-08 0.0</stand>
        <channel-parameters>0.09188934965130247 6.525526989794277e-05 7.716497485557701e-05 0.10435110505495433 0.10405541987127237 3.3131101924678125e-08 7.21458058926605e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00015746611117223303" sigma-channel="0.1691480848188433" sigma-noise="0.3302689828720116" total="0.3710642807395666">
        <stand>1.220433199875061e-06 1.1686182732383415e-05 0.0 2.810702994428051e-05 8.442090945970162e-05 9.804965478450743e-05 8.442090945970163e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 7.673821965151525e-05 0.0984271786712228 0.07138479602147513 0.07548675719895856 6.951088845389032e-05 4.4235920471981174e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00017566163545660874" sigma-channel="0.17356036717190937" sigma-noise="0.3000860077708409" total="0.3466624351868823">
        <stand>3.0742522462410386e-07 1.1254092442870017e-05 0.0 5.8477554145772634e-05 5.9100916286652805e-08 0.00016525928034334629 5.910091628665019e-08 0.0</stand>
        <channel-parameters>0.09182989101320145 7.784766311491607e-05 3.4423678204305804e-05 0.10428810314246151 0.1039925508290037 4.37758903028331e-08 7.641417239019522e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="7.189315645895255e-05" sigma-channel="0.16896456757652092" sigma-noise="0.29901595181361873" total="0.3434524271335857">
        <stand>7.651089236608054e-07 3.7371719257068165e-06 0.0 6.94397661547621e-05 3.585058304687762e-08 1.822609134750017e-05 3.585058304685095e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 3.3037027090835064e-05 0.09872822020885985 0.07526546502955145 0.07114641621057119 2.8535225785315065e-08 0.00010237702533953199</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.00022985091303392505" sigma-channel="0.17366736911423158" sigma-noise="0.3442280965642381" total="0.38555594975403945">
        <stand>1.9892371582682857e-06 1.3093546323847755e-08 0.0 5.407788780320011e-10 0.00011939408060042534 0.00015594098890760573 0.00011939408060042534 0.0</stand>
        <channel-parameters>0.09188934965130247 2.638181684362934e-07 7.716497485557701e-05 0.10435110505495433 0.10405541987127237 8.843722768049792e-05 7.217545531720242e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="2.7380033014270566e-05" sigma-channel="0.1691480921087368" sigma-noise="0.3302689828720116" total="0.37106425166135987">
        <stand>1.220433199875061e-06 1.9643740336243554e-05 0.0 1.3220057272865665e-05 2.344065890448429e-08 1.3694130240456992e-05 2.344065890447806e-08 0.0</stand>
        <channel-parameters>0.09016159273176703 0.00012192874934621799 0.0984271786712228 0.07138479602147513 0.07548675719895856 1.9300680800799135e-08 1.6639033698981425e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.0002362522576415129" sigma-channel="0.17356037271737665" sigma-noise="0.3000860077708409" total="0.34666247396100597">
        <stand>3.0742522462410386e-07 1.609879507417248e-09 0.0 3.84762960666479e-08 0.00011940238353509255 0.0001652306716675306 0.00011940238353509255 0.0</stand>
        <channel-parameters>0.09182989101320145 1.2861294780752973e-05 3.4423678204305804e-05 0.10428810314246151 0.1039925508290037 8.844102548558435e-05 7.640094974164373e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.4111785516084935e-05" sigma-channel="0.16896590013338614" sigma-noise="0.29901595181361873" total="0.34345307943731573">
        <stand>1.3186212109349254e-06 1.9641736192799597e-05 0.0 1.3212087875223364e-05 3.585058304688794e-08 4.509764752266984e-05 1.822609134750015e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 0.00012348171961660602 0.09866990986495501 0.07526467902244825 0.07123122339596225 1.4507034128427583e-05 2.1204067342206175e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0001969019644064502" sigma-channel="0.17366737943847788" sigma-noise="0.3442280965642381" total="0.38555593616964356">
        <stand>3.8482913697287576e-07 1.5296474410763357e-10 0.0 4.628983843075474e-08 0.00011939408060042534 1.406039995799946e-05 0.00015594098890760573 0.0</stand>
        <channel-parameters>0.09188934965130247 6.423662947650054e-06 5.385811603487712e-05 0.10435113374694704 0.10405540663487842 0.00011550814472032376 5.525734518763385e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.00022833842111474073" sigma-channel="0.16914446683215137" sigma-noise="0.3302689828720116" total="0.37106266835358204">
        <stand>1.5676717442822731e-06 3.7394261499759052e-06 0.0 6.944685143738289e-05 2.3440658904515294e-08 0.00021705206455473007 1.3694130240456955e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 2.1519263482728232e-05 0.09850347068422358 0.07130148194954367 0.07545791645504474 1.1275537846128457e-05 7.102824765503747e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.0002038919830932074" sigma-channel="0.17356038576883617" sigma-noise="0.3000860077708409" total="0.34666245995205364">
        <stand>2.9909658049768876e-06 1.0883407287585423e-08 0.0 5.691434577613649e-09 0.00011940238353509255 2.2114901827952433e-06 0.0001652306716675306 0.0</stand>
        <channel-parameters>0.09182989101320145 2.3219804915113e-05 7.111377460933537e-05 0.10428808099271002 0.10399255340798885 0.00012238591568528828 5.5214442728889706e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00017082781127115613" sigma-channel="0.16896589082566066" sigma-noise="0.29901595181361873" total="0.34345311307899734">
        <stand>1.3186212109349254e-06 1.1687031903284786e-05 0.0 2.810018082892199e-05 8.440305727071496e-05 0.00012945085510212464 6.612711623195463e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 7.928089788350595e-05 0.09866990986495501 0.07526467902244825 0.07123122339596225 5.263379370273155e-05 6.0882248963669414e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.00016746912305035748" sigma-channel="0.17366738040250607" sigma-noise="0.3442280965642381" total="0.38555592269606537">
        <stand>3.8482913697287576e-07 1.1263467411205264e-05 0.0 5.844904273160837e-05 6.408444353832593e-08 1.4105128377889155e-05 0.00015589626048771602 0.0</stand>
        <channel-parameters>0.09188934965130247 5.8627042609647086e-05 5.385811603487712e-05 0.10435113374694704 0.10405540663487842 0.00011547501361839908 2.7214830585804295e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00018778686280469895" sigma-channel="0.16914448818820713" sigma-noise="0.3302689828720116" total="0.37106265535037275">
        <stand>1.5676717442822731e-06 1.169523911092436e-05 0.0 2.8128824916164222e-05 8.435552454405044e-05 0.00013263115509502848 9.811503970015857e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 6.669988544678896e-05 0.09850347068422358 0.07130148194954367 0.07545791645504474 8.078642630001879e-05 4.340996215381723e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00017560854556885504" sigma-channel="0.17356038043157565" sigma-noise="0.3000860077708409" total="0.3466624417985827">
        <stand>2.9909658049768876e-06 1.1266240982939843e-05 0.0 5.844831761507185e-05 2.8608675815726488e-08 2.152389266508612e-06 0.00016517157075124396 0.0</stand>
        <channel-parameters>0.09182989101320145 4.1783167453454846e-05 7.111377460933537e-05 0.10428808099271002 0.10399255340798885 0.00012234213979498549 1.2736547477369432e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0002255724962320933" sigma-channel="0.1689658872202685" sigma-noise="0.29901595181361873" total="0.3434531428973797">
        <stand>1.3186212109349254e-06 3.72556714846738e-06 0.0 6.94475595948599e-05 3.585058304689828e-08 0.0002138040626815794 1.822609134750014e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 3.504251119377172e-05 0.09866990986495501 0.07526467902244825 0.07123122339596225 1.4507034128427576e-05 0.00010052669810844134</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.00019690836819651403" sigma-channel="0.17366737943746677" sigma-noise="0.3442280965642381" total="0.38555593617245854">
        <stand>3.8482913697287576e-07 1.2237584299966517e-08 0.0 1.647089183763124e-08 0.00011939408060042534 1.4149856797778852e-05 0.00015594098890760573 0.0</stand>
        <channel-parameters>0.09188934965130247 6.353868835780334e-06 5.385811603487712e-05 0.10435113374694704 0.10405540663487842 0.00011550814472032376 5.526223659890777e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.543965442601762e-05" sigma-channel="0.1691444882707291" sigma-noise="0.3302689828720116" total="0.3710626120120905">
        <stand>1.5676717442822731e-06 1.9646631787801367e-05 0.0 1.3166245130915147e-05 2.3440658904504965e-08 4.821024563532685e-05 1.3694130240456965e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 0.00011185540486198563 0.09850347068422358 0.07130148194954367 0.07545791645504474 1.1275537846128467e-05 1.5776347064663503e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.00020389073778021737" sigma-channel="0.17356038577269386" sigma-noise="0.3000860077708409" total="0.34666245995325257">
        <stand>2.9909658049768876e-06 5.4885728450706304e-09 0.0 3.370917628013311e-08 0.00011940238353509255 2.0932883502219813e-06 0.0001652306716675306 0.0</stand>
        <channel-parameters>0.09182989101320145 2.325096165729934e-05 7.111377460933537e-05 0.10428808099271002 0.10399255340798885 0.00012238591568528828 5.521345743055998e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.0001879725368981555" sigma-channel="0.1689659023250104" sigma-noise="0.29901595181361873" total="0.34345312769166036">
        <stand>1.3186212109349254e-06 1.1680271437982187e-05 0.0 2.813529089071453e-05 8.440305727071496e-05 0.00012945085510212466 0.00010257929892695493 0.0</stand>
        <channel-parameters>0.08986127804837765 7.92433329268718e-05 0.09866990986495501 0.07526467902244825 0.07123122339596225 8.164786195958674e-05 6.08485164869781e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0001675619731644" sigma-channel="0.17366738523009956" sigma-noise="0.3442280965642381" total="0.38555592491091756">
        <stand>3.8482913697287576e-07 1.1251076862161189e-05 0.0 5.84788616782015e-05 6.408444353834055e-08 1.4105128377889155e-05 0.00015598571732749548 0.0</stand>
        <channel-parameters>0.09188934965130247 7.140457439307748e-05 5.385811603487712e-05 0.10435113374694704 0.10405540663487842 0.00011554127582224843 3.210624185971478e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00017504516776152012" sigma-channel="0.16914447890688364" sigma-noise="0.3302689828720116" total="0.3710626448900577">
        <stand>1.5676717442822731e-06 1.1690818826852917e-05 0.0 2.8151781390303524e-05 8.435552454405044e-05 0.00013263115509502845 7.072677921924467e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 6.667478289792491e-05 0.09850347068422358 0.07130148194954367 0.07545791645504474 5.823535060776185e-05 4.339463256588375e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00017573178748059082" sigma-channel="0.17356039790201938" sigma-noise="0.3000860077708409" total="0.3466624506078061">
        <stand>2.9909658049768876e-06 1.1249869002807186e-05 0.0 5.8487718225929615e-05 2.8608675815711866e-08 2.152389266508612e-06 0.00016528977258381723 0.0</stand>
        <channel-parameters>0.09182989101320145 8.825393402586721e-05 7.111377460933537e-05 0.10428808099271002 0.10399255340798885 0.0001224296915755911 1.3721845807112034e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.00022557249623209326" sigma-channel="0.16896588436524695" sigma-noise="0.29901595181361873" total="0.34345314149281764">
        <stand>1.3186212109349256e-06 3.72556714846738e-06 0.0 6.944755959485989e-05 3.5850583046877606e-08 0.00021380406268157938 1.8226091347500136e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 1.6222672411485702e-05 0.09866990986495501 0.07526467902244825 0.07123122339596225 1.4507034128427572e-05 0.00010052669810844133</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.00019690836819651403" sigma-channel="0.1736673795803534" sigma-noise="0.3442280965642381" total="0.3855559362368195">
        <stand>3.8482913697287565e-07 1.2237584299967164e-08 0.0 1.647089183761921e-08 0.00011939408060042534 1.4149856797778865e-05 0.00015594098890760573 0.0</stand>
        <channel-parameters>0.09188934965130247 9.48689301828134e-06 5.385811603489471e-05 0.10435113374694704 0.10405540663487842 0.00011550814472032376 5.526223659890776e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.5439654426017624e-05" sigma-channel="0.16914449620606656" sigma-noise="0.3302689828720116" total="0.37106261562931997">
        <stand>1.5676717442822725e-06 1.9646631787801367e-05 0.0 1.3166245130915153e-05 2.344065890450496e-08 4.8210245635326865e-05 1.369413024045697e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 0.00012327233613151746 0.09850347068422358 0.07130148194954367 0.07545791645504474 1.1275537846128469e-05 1.577634706466351e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.00020389073778021737" sigma-channel="0.1735603842153015" sigma-noise="0.3000860077708409" total="0.3466624591735269">
        <stand>2.9909658049768876e-06 5.4885728450712765e-09 0.0 3.3709176280145133e-08 0.00011940238353509255 2.093288350221964e-06 0.0001652306716675306 0.0</stand>
        <channel-parameters>0.09182989101320145 6.316866908457763e-08 7.111377460935296e-05 0.10428808099271002 0.10399255340798885 0.00012238591568528828 5.521345743055996e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00017082781127115613" sigma-channel="0.1689658830432581" sigma-noise="0.29901595181361873" total="0.34345310925035083">
        <stand>1.3186212109349256e-06 1.1687031903284788e-05 0.0 2.810018082892201e-05 8.440305727071493e-05 0.00012945085510212464 6.612711623195466e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 6.046105910121992e-05 0.09866990986495501 0.07526467902244825 0.07123122339596225 5.2633793702731586e-05 6.0882248963669414e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.00016746912305035748" sigma-channel="0.1736673864725111" sigma-noise="0.3442280965642381" total="0.38555592543020023">
        <stand>3.8482913697287565e-07 1.1263467411205264e-05 0.0 5.844904273160837e-05 6.408444353831131e-08 1.4105128377889155e-05 0.00015589626048771602 0.0</stand>
        <channel-parameters>0.09188934965130247 7.446780446370877e-05 5.385811603489471e-05 0.10435113374694704 0.10405540663487842 0.00011547501361839908 2.7214830585805566e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00018778686280469898" sigma-channel="0.16914449307563303" sigma-noise="0.3302689828720116" total="0.3710626575782476">
        <stand>1.5676717442822725e-06 1.1695239110924356e-05 0.0 2.8128824916164222e-05 8.435552454405045e-05 0.00013263115509502848 9.81150397001586e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 7.811681671632079e-05 0.09850347068422358 0.07130148194954367 0.07545791645504474 8.078642630001879e-05 4.3409962153817235e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00017560854556885504" sigma-channel="0.17356038761012943" sigma-noise="0.3000860077708409" total="0.34666244539260493">
        <stand>2.9909658049768876e-06 1.1266240982939843e-05 0.0 5.844831761507185e-05 2.8608675815741102e-08 2.1523892665086096e-06 0.00016517157075124396 0.0</stand>
        <channel-parameters>0.09182989101320145 6.50972977798388e-05 7.111377460935296e-05 0.10428808099271002 0.10399255340798885 0.00012234213979498549 1.2736547477366717e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.41117855160849e-05" sigma-channel="0.16896588742778715" sigma-noise="0.29901595181361873" total="0.34345307318664264">
        <stand>1.3186212109349256e-06 1.9641736192799597e-05 0.0 1.3212087875223355e-05 3.5850583046867263e-08 4.509764752266982e-05 1.8226091347500125e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 0.00010466188083432001 0.09866990986495501 0.07526467902244825 0.07123122339596225 1.4507034128427566e-05 2.1204067342206168e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0001969019644064502" sigma-channel="0.17366737957499837" sigma-noise="0.3442280965642381" total="0.385555936231137">
        <stand>3.8482913697287565e-07 1.5296474411103773e-10 0.0 4.6289838430752465e-08 0.00011939408060042534 1.4060399957999444e-05 0.00015594098890760573 0.0</stand>
        <channel-parameters>0.09188934965130247 9.417098906411639e-06 5.385811603489471e-05 0.10435113374694704 0.10405540663487842 0.00011550814472032376 5.525734518763386e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.00022833842111474078" sigma-channel="0.16914446866997151" sigma-noise="0.3302689828720116" total="0.3710626691913303">
        <stand>1.5676717442822725e-06 3.7394261499759052e-06 0.0 6.94468514373829e-05 2.344065890451529e-08 0.00021705206455473013 1.369413024045698e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 3.2936194752260045e-05 0.09850347068422358 0.07130148194954367 0.07545791645504474 1.1275537846128479e-05 7.102824765503748e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.0002038919830932074" sigma-channel="0.1735603842156291" sigma-noise="0.3000860077708409" total="0.34666245917442334">
        <stand>2.9909658049768876e-06 1.0883407287588828e-08 0.0 5.69143457761137e-09 0.00011940238353509255 2.2114901827952556e-06 0.0001652306716675306 0.0</stand>
        <channel-parameters>0.09182989101320145 9.432541127094481e-08 7.111377460935296e-05 0.10428808099271002 0.10399255340798885 0.00012238591568528828 5.5214442728889726e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00018797253689815545" sigma-channel="0.16896589454679245" sigma-noise="0.29901595181361873" total="0.34345312386507243">
        <stand>1.3186212109349256e-06 1.168027143798219e-05 0.0 2.8135290890714508e-05 8.440305727071493e-05 0.0001294508551021246 0.00010257929892695491 0.0</stand>
        <channel-parameters>0.08986127804837765 6.0423494144585785e-05 0.09866990986495501 0.07526467902244825 0.07123122339596225 8.164786195958671e-05 6.0848516486978075e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0001675619731644" sigma-channel="0.1736673794395016" sigma-noise="0.3442280965642381" total="0.3855559223026371">
        <stand>3.8482913697287565e-07 1.1251076862161189e-05 0.0 5.84788616782015e-05 6.408444353829669e-08 1.4105128377889155e-05 0.00015598571732749548 0.0</stand>
        <channel-parameters>0.09188934965130247 5.556381253901578e-05 5.385811603489471e-05 0.10435113374694704 0.10405540663487842 0.00011554127582224843 3.210624185968644e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00017504516776152017" sigma-channel="0.16914448379261543" sigma-noise="0.3302689828720116" total="0.3710626471171603">
        <stand>1.5676717442822725e-06 1.1690818826852912e-05 0.0 2.8151781390303527e-05 8.435552454405045e-05 0.0001326311550950285 7.072677921924466e-05 0.0</stand>
        <channel-parameters>0.09016159273176703 7.809171416745671e-05 0.09850347068422358 0.07130148194954367 0.07545791645504474 5.823535060776184e-05 4.3394632565883766e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.00017573178748059082" sigma-channel="0.17356038761286666" sigma-noise="0.3000860077708409" total="0.3466624454564279">
        <stand>2.9909658049768876e-06 1.1249869002807186e-05 0.0 5.8487718225929615e-05 2.8608675815755724e-08 2.1523892665086096e-06 0.00016528977258381723 0.0</stand>
        <channel-parameters>0.09182989101320145 6.493980369948328e-05 7.111377460935296e-05 0.10428808099271002 0.10399255340798885 0.0001224296915755911 1.3721845807141796e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.00020841705427985155" sigma-channel="0.1718775000339889" sigma-noise="0.29901595181361873" total="0.3448948504901265">
        <stand>2.545993994065562e-06 7.953118905131162e-06 0.0 4.134177392939058e-05 8.435320757945479e-05 0.00012948670568517149 0.0001333286221303737 0.0</stand>
        <channel-parameters>0.08986127804837765 4.408069241363084e-05 4.1935261258566367e-05 0.10650489030023032 0.1006156922592022 0.00010612274648820123 3.9687183509780323e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.00014032975234106888" sigma-channel="0.17062176215760194" sigma-noise="0.3442280965642381" total="0.3841936853703391">
        <stand>2.724956299781541e-06 1.6543159146229656e-05 0.0 3.976664650167425e-05 4.4728419889703304e-08 0.0001334992089783145 2.812635468056476e-06 0.0</stand>
        <channel-parameters>0.09188934965130247 9.287263252301845e-05 0.14376408249414874 1.691726393551965e-05 9.483357585581738e-05 2.083366964424434e-06 6.178814080285225e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0002115771808273524" sigma-channel="0.1723369369834408" sigma-noise="0.3302689828720116" total="0.37252874474468545">
        <stand>1.923294123188616e-06 7.95684955370124e-06 0.0 4.1298734731180854e-05 8.442090945970162e-05 0.00013260771443612398 0.00013520581185501407 0.0</stand>
        <channel-parameters>0.09016159273176703 4.354402969750567e-05 2.7350881102755533e-05 0.10093405933017659 0.10669211269718762 0.00011132640202908305 2.761389903378035e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="0.00012672942735803927" sigma-channel="0.17051225254932878" sigma-noise="0.3000860077708409" total="0.3451464274617876">
        <stand>1.4252331589773038e-06 1.653556944777448e-05 0.0 3.981480338254877e-05 5.9100916286638187e-08 0.00011724999426858392 2.1262835998159974e-05 0.0</stand>
        <channel-parameters>0.09182989101320145 0.00010161505759947053 0.14367212429247495 7.660706099720102e-05 2.655697420437108e-05 1.5749325639352774e-05 5.4218644283654214e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00020843288261003916" sigma-channel="0.17187750003838034" sigma-noise="0.29901595181361873" total="0.3448948505018803">
        <stand>2.545993994065562e-06 7.948418742965476e-06 0.0 4.131736392553942e-05 8.440305727071493e-05 0.00012945085510212464 0.0001333644727134206 0.0</stand>
        <channel-parameters>0.08986127804837765 4.4054575662782405e-05 4.1935261258566367e-05 0.10650489030023032 0.1006156922592022 0.00010615128171398656 3.9658878489469644e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.0001303833927898221" sigma-channel="0.17062177506181755" sigma-noise="0.3442280965642381" total="0.3841936875969112">
        <stand>2.724956299781541e-06 1.653289954198947e-05 0.0 3.981992912686591e-05 6.408444353832593e-08 1.4105128377889153e-05 0.00012220671606848183 0.0</stand>
        <channel-parameters>0.09188934965130247 9.281337869522779e-05 0.14376408249414874 1.691726393551965e-05 9.483357585581738e-05 9.052059464492237e-05 6.528361021262284e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.00021159006806158634" sigma-channel="0.17233693785328683" sigma-noise="0.3302689828720116" total="0.3725287451544077">
        <stand>1.923294123188616e-06 7.956521011107355e-06 0.0 4.134637900718398e-05 8.435552454405045e-05 0.00013263115509502848 0.00013522925251391858 0.0</stand>
        <channel-parameters>0.09016159273176703 4.682712196125779e-05 2.7350881102755533e-05 0.10093405933017659 0.10669211269718762 0.00011134570270988387 2.759250030555986e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00010722767096477988" sigma-channel="0.17051225868964126" sigma-noise="0.3000860077708409" total="0.3451464238856572">
        <stand>1.4252331589773038e-06 1.6532694435484828e-05 0.0 3.982973458249224e-05 2.860867581572648e-08 2.152389266508614e-06 9.813954753693257e-05 0.0</stand>
        <channel-parameters>0.09182989101320145 0.00010159845356506581 0.14367212429247495 7.660706099720102e-05 2.655697420437108e-05 7.269169984623156e-05 9.953123441613737e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.00020836815358797367" sigma-channel="0.17187750009352737" sigma-noise="0.29901595181361873" total="0.34489485049025054">
        <stand>2.545993994065562e-06 7.963050139201054e-06 0.0 4.131787354069266e-05 8.435320757945479e-05 0.00012941500451907773 0.0001333286221303737 0.0</stand>
        <channel-parameters>0.08986127804837765 4.435851600920346e-05 4.1935261258566367e-05 0.10650489030023032 0.1006156922592022 0.00010612274648820123 3.9635447256454836e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="0.00011384533311171484" sigma-channel="0.1706217578909127" sigma-noise="0.3442280965642381" total="0.38419367471469845">
        <stand>2.724956299781541e-06 1.6531074526673798e-05 0.0 3.982940723194265e-05 4.47284198897033e-08 0.00010528895222253621 2.8126354680564906e-06 0.0</stand>
        <channel-parameters>0.09188934965130247 9.280283841114873e-05 0.14376408249414874 1.691726393551965e-05 9.483357585581738e-05 2.083366964424445e-06 4.8731440983689376e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.00021160937362076586" sigma-channel="0.17233693783859963" sigma-noise="0.3302689828720116" total="0.372528745158579">
        <stand>1.923294123188616e-06 7.950356084124226e-06 0.0 4.13143618371172e-05 8.442090945970161e-05 0.00013265459575393298 0.00013520581185501407 0.0</stand>
        <channel-parameters>0.09016159273176703 4.679211168175174e-05 2.7350881102755533e-05 0.10093405933017659 0.10669211269718762 0.00011132640202908305 2.763800155659362e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0001307145652902748" sigma-channel="0.1705122532124835" sigma-noise="0.3000860077708409" total="0.3451464292756581">
        <stand>1.4252331589773038e-06 1.6540964282216997e-05 0.0 3.978678564084626e-05 5.9100916286638187e-08 0.00012155477280160119 2.126283599815996e-05 0.0</stand>
        <channel-parameters>0.09182989101320145 0.00010164621434165689 0.14367212429247495 7.660706099720102e-05 2.655697420437108e-05 1.574932563935276e-05 5.620925587579547e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.0002083826539343569" sigma-channel="0.17187750008652314" sigma-noise="0.29901595181361873" total="0.3448948504955207">
        <stand>2.545993994065562e-06 7.95834997703537e-06 0.0 4.129346353684149e-05 8.440305727071492e-05 0.00012945085510212464 0.0001332927715473268 0.0</stand>
        <channel-parameters>0.08986127804837765 4.4332399258355044e-05 4.1935261258566367e-05 0.10650489030023032 0.1006156922592022 0.00010609421126241589 3.971061474279513e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.0001251134417755431" sigma-channel="0.1706217729286075" sigma-noise="0.3442280965642381" total="0.38419368489723127">
        <stand>2.724956299781541e-06 1.6541334130913984e-05 0.0 3.977612460675098e-05 6.408444353832593e-08 1.4105128377889123e-05 0.00011658144513236887 0.0</stand>
        <channel-parameters>0.09188934965130247 9.286209223893941e-05 0.14376408249414874 1.691726393551965e-05 9.483357585581738e-05 8.635386071607349e-05 6.528338797900582e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00021155729960881166" sigma-channel="0.1723369369802568" sigma-noise="0.3302689828720116" total="0.3725287447319215">
        <stand>1.923294123188616e-06 7.963014480684367e-06 0.0 4.133075190124764e-05 8.435552454405046e-05 0.00013263115509502848 0.00013518237119610952 0.0</stand>
        <channel-parameters>0.09016159273176703 4.357903997701173e-05 2.7350881102755533e-05 0.10093405933017659 0.10669211269718762 0.00011130710134828222 2.761660282837313e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00014713554260673155" sigma-channel="0.17051227506567387" sigma-noise="0.3000860077708409" total="0.3451464466813777">
        <stand>1.4252331589773038e-06 1.654383929450665e-05 0.0 3.9771854440902786e-05 2.8608675815726474e-08 2.1523892665086434e-06 0.00014066521953325255 0.0</stand>
        <channel-parameters>0.09182989101320145 0.00010166281837606162 0.14367212429247495 7.660706099720102e-05 2.655697420437108e-05 0.00010419035112493713 9.95299247979885e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.00020836815358797367" sigma-channel="0.17187750598093707" sigma-noise="0.29901595181361873" total="0.3448948534242267">
        <stand>2.545993994065562e-06 7.963050139201056e-06 0.0 4.131787354069266e-05 8.435320757945479e-05 0.0001294150045190777 0.0001333286221303737 0.0</stand>
        <channel-parameters>0.08986127804837765 6.317835479148949e-05 4.193526125856636e-05 0.10650489030023033 0.10061569225920217 0.00010612274648820123 3.9635447256454816e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="0.0001138453331117148" sigma-channel="0.17062175001030683" sigma-noise="0.3442280965642381" total="0.3841936712148938">
        <stand>2.724956299781541e-06 1.6531074526673798e-05 0.0 3.982940723194263e-05 4.4728419889688686e-08 0.00010528895222253617 2.8126354680564567e-06 0.0</stand>
        <channel-parameters>0.09188934965130247 7.696207655708707e-05 0.14376408249414874 1.691726393551965e-05 9.483357585579189e-05 2.08336696442442e-06 4.8731440983689355e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.00021160937362076586" sigma-channel="0.17233694131664376" sigma-noise="0.3302689828720116" total="0.3725287467675702">
        <stand>1.923294123188616e-06 7.950356084124223e-06 0.0 4.13143618371172e-05 8.442090945970162e-05 0.00013265459575393298 0.00013520581185501407 0.0</stand>
        <channel-parameters>0.09016159273176703 5.820904295128353e-05 2.735088110277965e-05 0.1009340593301766 0.10669211269718762 0.00011132640202908305 2.763800155659362e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.00013071456529027478" sigma-channel="0.170512240908272" sigma-noise="0.3000860077708409" total="0.3451464231970242">
        <stand>1.4252331589773044e-06 1.6540964282216997e-05 0.0 3.978678564084625e-05 5.910091628662356e-08 0.00012155477280160116 2.1262835998159995e-05 0.0</stand>
        <channel-parameters>0.09182989101320145 7.833208401527298e-05 0.14367212429247495 7.660706099720102e-05 2.6556974204345606e-05 1.5749325639352788e-05 5.6209255875795456e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00020843288261003916" sigma-channel="0.1718774962449411" sigma-noise="0.29901595181361873" total="0.34489484861142916">
        <stand>2.545993994065562e-06 7.948418742965474e-06 0.0 4.131736392553942e-05 8.440305727071496e-05 0.00012945085510212464 0.0001333644727134206 0.0</stand>
        <channel-parameters>0.08986127804837765 2.5234736880496376e-05 4.193526125856636e-05 0.10650489030023033 0.10061569225920217 0.00010615128171398658 3.965887848946963e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.00013038339278982207" sigma-channel="0.17062176718023392" sigma-noise="0.3442280965642381" total="0.3841936840966721">
        <stand>2.724956299781541e-06 1.6532899541989474e-05 0.0 3.981992912686591e-05 6.408444353831131e-08 1.4105128377889158e-05 0.0001222067160684818 0.0</stand>
        <channel-parameters>0.09188934965130247 7.697261684116613e-05 0.14376408249414874 1.691726393551965e-05 9.483357585579189e-05 9.052059464492235e-05 6.528361021262286e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00021159006806158634" sigma-channel="0.17233694133365035" sigma-noise="0.3302689828720116" total="0.37252874676447195">
        <stand>1.923294123188616e-06 7.956521011107351e-06 0.0 4.134637900718399e-05 8.435552454405044e-05 0.00013263115509502848 0.00013522925251391858 0.0</stand>
        <channel-parameters>0.09016159273176703 5.8244053230789595e-05 2.735088110277965e-05 0.1009340593301766 0.10669211269718762 0.00011134570270988387 2.759250030555986e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00010722767096477987" sigma-channel="0.17051224639196047" sigma-noise="0.3000860077708409" total="0.3451464178102494">
        <stand>1.4252331589773044e-06 1.653269443548483e-05 0.0 3.9829734582492234e-05 2.8608675815741116e-08 2.1523892665086087e-06 9.813954753693256e-05 0.0</stand>
        <channel-parameters>0.09182989101320145 7.828432323868191e-05 0.14367212429247495 7.660706099720102e-05 2.6556974204345606e-05 7.269169984623154e-05 9.953123441613711e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.00020841705427985158" sigma-channel="0.17187749623768997" sigma-noise="0.29901595181361873" total="0.3448948485982503">
        <stand>2.545993994065562e-06 7.953118905131162e-06 0.0 4.134177392939059e-05 8.435320757945477e-05 0.0001294867056851715 0.0001333286221303737 0.0</stand>
        <channel-parameters>0.08986127804837765 2.5260853631344825e-05 4.193526125856636e-05 0.10650489030023033 0.10061569225920217 0.00010612274648820123 3.968718350978034e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0001403297523410689" sigma-channel="0.17062175427051648" sigma-noise="0.3442280965642381" total="0.38419368186765684">
        <stand>2.724956299781541e-06 1.6543159146229656e-05 0.0 3.976664650167426e-05 4.472841988968869e-08 0.00013349920897831453 2.812635468056471e-06 0.0</stand>
        <channel-parameters>0.09188934965130247 7.703187066895679e-05 0.14376408249414874 1.691726393551965e-05 9.483357585579189e-05 2.0833669644244307e-06 6.178814080285226e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0002115771808273524" sigma-channel="0.17233693447692047" sigma-noise="0.3302689828720116" total="0.3725287435851346">
        <stand>1.923294123188616e-06 7.95684955370124e-06 0.0 4.1298734731180854e-05 8.442090945970163e-05 0.00013260771443612395 0.00013520581185501407 0.0</stand>
        <channel-parameters>0.09016159273176703 3.212709842797385e-05 2.735088110277965e-05 0.1009340593301766 0.10669211269718762 0.00011132640202908305 2.761389903378036e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="0.00012672942735803932" sigma-channel="0.1705122402493773" sigma-noise="0.3000860077708409" total="0.3451464213852583">
        <stand>1.4252331589773044e-06 1.653556944777448e-05 0.0 3.981480338254879e-05 5.910091628662356e-08 0.00011724999426858397 2.126283599815998e-05 0.0</stand>
        <channel-parameters>0.09182989101320145 7.830092727308662e-05 0.14367212429247495 7.660706099720102e-05 2.6556974204345606e-05 1.5749325639352778e-05 5.421864428365423e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.0002083826539343569" sigma-channel="0.1718775059710732" sigma-noise="0.29901595181361873" total="0.3448948534280718">
        <stand>2.545993994065562e-06 7.958349977035366e-06 0.0 4.129346353684148e-05 8.440305727071496e-05 0.00012945085510212464 0.00013329277154732678 0.0</stand>
        <channel-parameters>0.08986127804837765 6.315223804064105e-05 4.193526125856636e-05 0.10650489030023033 0.10061569225920217 0.00010609421126241588 3.971061474279516e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0001251134417755431" sigma-channel="0.17062176504250112" sigma-noise="0.3442280965642381" total="0.3841936813949836">
        <stand>2.724956299781541e-06 1.654133413091398e-05 0.0 3.977612460675099e-05 6.40844435383113e-08 1.4105128377889187e-05 0.00011658144513236887 0.0</stand>
        <channel-parameters>0.09188934965130247 7.70213303848777e-05 0.14376408249414874 1.691726393551965e-05 9.483357585579189e-05 8.635386071607349e-05 6.52833879790061e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00021155729960881166" sigma-channel="0.17233693447141712" sigma-noise="0.3302689828720116" total="0.37252874357129767">
        <stand>1.923294123188616e-06 7.963014480684372e-06 0.0 4.133075190124765e-05 8.435552454405042e-05 0.00013263115509502848 0.00013518237119610954 0.0</stand>
        <channel-parameters>0.09016159273176703 3.216210870747993e-05 2.735088110277965e-05 0.1009340593301766 0.10669211269718762 0.00011130710134828222 2.761660282837312e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00014713554260673158" sigma-channel="0.17051226275919368" sigma-noise="0.3000860077708409" total="0.3451464406016226">
        <stand>1.4252331589773044e-06 1.6543839294506646e-05 0.0 3.97718544409028e-05 2.8608675815741116e-08 2.152389266508579e-06 0.00014066521953325258 0.0</stand>
        <channel-parameters>0.09182989101320145 7.834868804967771e-05 0.14367212429247495 7.660706099720102e-05 2.6556974204345606e-05 0.00010419035112493714 9.952992479798553e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="0.12402920550534703" sigma-channel="0.2110179349377502" sigma-noise="0.29901595181361873" total="0.3864225046793788">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 0.12341363262625553 2.813435242357164e-05 8.181419933600494e-21 9.44685284882291e-05 5.884881004870531e-21 0.012341363262625547</stand>
        <channel-parameters>0.08986127804837765 0.09409901219312802 0.09872822020885985 0.07526546502955143 0.0711464162105712 6.511990746278089e-21 0.08440930781525638</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="0.2540680093962955" sigma-channel="0.20973349292890262" sigma-noise="0.3442280965642381" total="0.476478408659818">
        <stand>1.9892371582682844e-06 8.876251861589081e-09 1.1614505611999078e-05 2.1361481179437345e-08 6.9970918364586715e-22 0.2540680091203786 6.9970918364586715e-22 1.1614505611999084e-06</stand>
        <channel-parameters>0.09188934965130247 5.8613297113507675e-05 7.716497485555939e-05 0.1043511050549543 0.10405541987127236 5.182865019189605e-22 0.11759163471986382</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="0.12395903078894634" sigma-channel="0.20324273972142146" sigma-noise="0.3302689828720116" total="0.40712535368227504">
        <stand>1.2204331998750617e-06 1.1683972590347694e-05 0.1233438367232573 2.8118508181350147e-05 3.606283786521271e-21 3.615646663065243e-05 1.3097448577913073e-21 0.012334383672325729</stand>
        <channel-parameters>0.090161592731767 0.0961229875151226 0.09842717867122279 0.07138479602147514 0.07548675719895855 1.0784239271486021e-21 0.05879558316820301</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="0.2540949869460735" sigma-channel="0.20959260109736838" sigma-noise="0.3000860077708409" total="0.44558381129224955">
        <stand>3.07425224624104e-07 3.962550003498561e-09 0.00012392636914205056 9.53622527191423e-09 5.3605853304789676e-21 0.2540949564232006 7.675074730190405e-22 1.2392636914205051e-05</stand>
        <channel-parameters>0.09182989101320146 4.36151061640164e-05 3.442367820432341e-05 0.1042881031424615 0.10399255082900367 5.684907283421492e-22 0.11749837181434226</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="0.12402913355381102" sigma-channel="0.21091573065784533" sigma-noise="0.29901595181361873" total="0.38636667926730717">
        <stand>7.651089236608057e-07 1.169055628570724e-05 0.1234135833282433 2.8134352423571644e-05 8.181419933600494e-21 5.801634579322881e-05 8.181419933600494e-21 0.012341358332824327</stand>
        <channel-parameters>0.08986127804837765 0.0939821908415898 0.09872822020885985 0.07526546502955143 0.0711464162105712 6.511990746278089e-21 0.08428392325780955</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="0.2537561886506856" sigma-channel="0.2096526045638132" sigma-noise="0.3442280965642381" total="0.4762766006672503">
        <stand>1.9892371582682844e-06 8.876251861589081e-09 0.00017579289114841933 2.1361481179434285e-08 6.9970918364586715e-22 0.25375612714256335 6.9970918364586715e-22 1.757928911484193e-05</stand>
        <channel-parameters>0.09188934965130247 8.981589802847007e-05 7.716497485555939e-05 0.1043511050549543 0.10405541987127236 5.182865019189605e-22 0.11744728378700606</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="0.12395907419716755" sigma-channel="0.20315540885513794" sigma-noise="0.3302689828720116" total="0.4070817771286628">
        <stand>1.2204331998750617e-06 1.1683972590347694e-05 0.12334386895642592 2.8118508181350147e-05 3.606283786521271e-21 6.354472711156636e-05 1.3097448577913073e-21 0.012334386895642596</stand>
        <channel-parameters>0.090161592731767 0.09599237004090752 0.09842717867122279 0.07138479602147514 0.07548675719895855 2.969359032285877e-21 0.0587070959976711</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="0.2537644983061839" sigma-channel="0.20950697470007412" sigma-noise="0.3000860077708409" total="0.4453551449219015">
        <stand>3.07425224624104e-07 3.962550003498561e-09 4.026343373099158e-05 9.5362252719127e-09 7.675074730190405e-22 0.2537644950798655 7.675074730190405e-22 4.026343373099159e-06</stand>
        <channel-parameters>0.09182989101320146 2.2645070261758655e-05 3.442367820432341e-05 0.1042881031424615 0.10399255082900367 5.684907283421492e-22 0.11734556992795515</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="0.4961166950306511" sigma-channel="0.5328818333348381" sigma-noise="0.29901595181361873" total="0.7870866298098568">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 0.4936544565574172 2.8134352423571644e-05 9.760290447102345e-21 0.00032319583991041593 7.46375151837238e-21 0.049365445655741705</stand>
        <channel-parameters>0.08986127804837767 0.3762208167452047 0.09872822020885984 0.07526546502955142 0.07114641621057119 7.768690714858072e-21 0.3374491544248553</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="1.0158042561166383" sigma-channel="0.5012000153683187" sigma-noise="0.3442280965642381" total="1.1838719206967103">
        <stand>1.9892371582682844e-06 8.876251861589185e-09 0.00029272755434424033 2.136148117943206e-08 2.7988367345834686e-21 1.0158042135147916 2.7988367345834686e-21 2.927275543442404e-05</stand>
        <channel-parameters>0.09188934965130247 0.0002812570898264742 7.716497485555939e-05 0.10435110505495429 0.10405541987127234 2.073146007675842e-21 0.4701500124801687</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="0.49583617138514163" sigma-channel="0.4811889558460116" sigma-noise="0.3302689828720116" total="0.7658158532763366">
        <stand>1.2204331998750617e-06 1.1683972590347697e-05 0.4933753952431658 2.8118508181350144e-05 7.535518359895193e-21 0.00018570825724398057 5.238979431165229e-21 0.04933753952431657</stand>
        <channel-parameters>0.09016159273176702 0.38429602384916783 0.09842717867122279 0.07138479602147514 0.07548675719895855 4.3136957085944084e-21 0.23504960191701413</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="1.0158841646025558" sigma-channel="0.5008010508454928" sigma-noise="0.3000860077708409" total="1.1716970344240116">
        <stand>3.07425224624104e-07 3.962550003499265e-09 0.00024941881853116803 9.536225271910845e-09 1.5230479653837647e-21 1.0158841336777997 1.5230479653837647e-21 2.4941881853116792e-05</stand>
        <channel-parameters>0.09182989101320146 0.00014300537080267898 3.442367820432341e-05 0.1042881031424615 0.10399255082900367 1.1281175461852014e-21 0.4697642844277884</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="0.49611662308029136" sigma-channel="0.5327199588831443" sigma-noise="0.29901595181361873" total="0.7869769994911257">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 0.49365440726057813 2.813435242357164e-05 7.46375151837238e-21 0.0002867436572154157 5.167212589642418e-21 0.049365440726057815</stand>
        <channel-parameters>0.08986127804837767 0.3761039953936665 0.09872822020885984 0.07526546502955142 0.07114641621057119 2.2849090337817856e-21 0.3373237698674085</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="1.0154924353541113" sigma-channel="0.5010646281490375" sigma-noise="0.3442280965642381" total="1.183547054538938">
        <stand>1.9892371582682844e-06 8.876251861588927e-09 0.0004569020326974332 2.1361481179438182e-08 1.7942411228764586e-21 1.0154923315369762 6.387318980336385e-21 4.569020326974332e-05</stand>
        <channel-parameters>0.09188934965130247 0.00031245969074143666 7.716497485555939e-05 0.10435110505495429 0.10405541987127234 4.7311958858533425e-21 0.47000566154731094</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="0.4958362147925933" sigma-channel="0.48104141902614805" sigma-noise="0.3302689828720116" total="0.765723187428623">
        <stand>1.2204331998750617e-06 1.1683972590347697e-05 0.4933754274755673 2.8118508181350147e-05 3.947176283754625e-21 0.0002130965177248945 6.243715212484588e-21 0.04933754274755672</stand>
        <channel-parameters>0.09016159273176702 0.3841654063749527 0.09842717867122279 0.07138479602147514 0.07548675719895855 5.318254983198586e-22 0.2349611147464823</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="1.015553675946973" sigma-channel="0.5006577159904934" sigma-noise="0.3000860077708409" total="1.1713492345880745">
        <stand>3.07425224624104e-07 3.962550003498489e-09 8.523292311306765e-05 9.536225271910845e-09 3.070029892076162e-21 1.0155536723344647 3.070029892076162e-21 8.523292311306765e-06</stand>
        <channel-parameters>0.09182989101320146 0.0001220353349004212 3.442367820432341e-05 0.1042881031424615 0.10399255082900367 2.2739629133685966e-21 0.4696114825414013</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="1.4883500097476123" sigma-channel="1.5253713602397219" sigma-noise="0.29901595181361873" total="2.1520581027459045">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 1.4809633203704062 2.8134352423571644e-05 9.257922556442665e-21 0.0009331353370362473 9.365572818726882e-21 0.14809633203704065</stand>
        <channel-parameters>0.0898612780483777 1.128545628884076 0.0987282202088599 0.0752654650295514 0.07114641621057118 7.454515722713075e-21 1.0122220787171188</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="3.047100938641425" sigma-channel="1.4209585627454562" sigma-noise="0.3442280965642381" total="3.379710098480833">
        <stand>1.989237158268286e-06 8.876251861589784e-09 0.0010423738127908378 2.1361481179433183e-08 1.4665245692039334e-21 3.047100758566559 7.264290159999412e-22 0.00010423738127908376</stand>
        <channel-parameters>0.09188934965130242 0.0008749738703943852 7.716497485555938e-05 0.10435110505495428 0.10405541987127231 5.380783365358734e-22 1.4103056865076484</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="1.4875085545646796" sigma-channel="1.3618262968084178" sigma-noise="0.3302689828720116" total="2.043607145130723">
        <stand>1.2204331998750617e-06 1.1683972590347692e-05 1.4801262179651717 2.8118508181350144e-05 1.0872676490705921e-20 0.0005845130322128559 1.0119124654716402e-20 0.14801262179651717</stand>
        <channel-parameters>0.09016159273176705 1.1527574540732883 0.09842717867122283 0.07138479602147513 0.07548675719895853 8.331932807011118e-21 0.7050603185805108</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="3.0473219962200666" sigma-channel="1.4197883786346968" sigma-noise="0.3000860077708409" total="3.3752069567380065">
        <stand>3.074252246241039e-07 3.962550003497939e-09 0.0005840538876111125 9.536225271916873e-09 1.8240622079037597e-21 3.0473219396900655 2.2546632570406276e-21 5.840538876111125e-05</stand>
        <channel-parameters>0.09182989101320144 0.00040804607650577916 3.442367820432341e-05 0.10428810314246142 0.1039925508290036 1.6700230319835732e-21 1.4091400513969783</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="1.4883499378073144" sigma-channel="1.5252017261733155" sigma-noise="0.29901595181361873" total="2.1519378202755073">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 1.4809632710835792 2.813435242357165e-05 9.79617386786375e-21 0.000896683154341247 8.181419933600494e-21 0.1480963271083579</stand>
        <channel-parameters>0.0898612780483777 1.1284288075325375 0.0987282202088599 0.0752654650295514 0.07114641621057118 8.568408876681697e-21 1.0120966941596723</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="3.046789117865554" sigma-channel="1.4208153136739567" sigma-noise="0.3442280965642381" total="3.3793687379122486">
        <stand>1.989237158268286e-06 8.87625186158976e-09 0.001206514948334183 2.1361481179433474e-08 1.2089629065122032e-22 3.046788876588744 1.8365723458059294e-21 0.0001206514948334183</stand>
        <channel-parameters>0.09188934965130242 0.0009061764713093472 7.716497485555938e-05 0.10435110505495428 0.10405541987127231 1.3603803964228233e-21 1.4101613355747906</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="1.487508597965553" sigma-channel="1.3616699194189736" sigma-noise="0.3302689828720116" total="2.0435029727209186">
        <stand>1.2204331998750617e-06 1.1683972590347692e-05 1.4801262501910275 2.8118508181350158e-05 9.473223081011098e-21 0.0006119012926937697 9.79617386786375e-21 0.1480126250191027</stand>
        <channel-parameters>0.09016159273176705 1.1526268365990733 0.09842717867122283 0.07138479602147513 0.07548675719895853 8.066020057851188e-21 0.7049718314099785</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="3.0469915075690617" sigma-channel="1.4196367170035942" sigma-noise="0.3000860077708409" total="3.374844776804197">
        <stand>3.074252246241039e-07 3.9625500034978425e-09 0.0004199013373215943 9.536225271915867e-09 7.595440869174493e-22 3.046991478346729 1.1901451360543175e-21 4.199013373215944e-05</stand>
        <channel-parameters>0.09182989101320144 0.00038707604060352145 3.442367820432341e-05 0.10428810314246142 0.1039925508290036 8.815373126817752e-22 1.4089872495105908</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="2.9766999828726646" sigma-channel="3.036587987008273" sigma-noise="0.29901595181361873" total="4.26274793182943">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 2.961926616080501 2.8134352423571644e-05 1.0119124654716402e-20 0.0018480445827249949 9.257922556442665e-21 0.29619266160805</stand>
        <channel-parameters>0.08986127804837764 2.2570328470923826 0.09872822020885985 0.07526546502955145 0.07114641621057122 7.368831633946258e-21 2.0243814651555145</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="6.0940459652373145" sigma-channel="2.8258812473523327" sigma-noise="0.3442280965642381" total="6.726179750276304">
        <stand>1.9892371582682844e-06 8.876251861589748e-09 0.002166874469345896 2.1361481179432825e-08 3.763554091577119e-22 6.09404557614421 5.34046223050608e-23 0.00021668744693458954</stand>
        <channel-parameters>0.09188934965130245 0.0017655490412462514 7.716497485555942e-05 0.1043511050549543 0.10405541987127236 3.9557712729410083e-23 2.8205391975488676</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="2.9750171302781214" sigma-channel="2.7077711042585255" sigma-noise="0.3302689828720116" total="4.036313773674319">
        <stand>1.2204331998750617e-06 1.1683972590347695e-05 2.9602524520543203 2.811850818135014e-05 8.612020982737363e-21 0.0011827201946661688 9.473223081011098e-21 0.29602524520543205</stand>
        <channel-parameters>0.090161592731767 2.3054495994094686 0.09842717867122279 0.07138479602147513 0.07548675719895853 7.800107308691257e-21 1.4100763935757552</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="6.094478746430985" sigma-channel="2.8235431541383713" sigma-noise="0.3000860077708409" total="6.7234751985889325">
        <stand>3.074252246241042e-07 3.962550003498011e-09 0.0010859752201713584 9.536225271916011e-09 2.7600097519627286e-21 6.09447864870846 2.9753102765311625e-21 0.00010859752201713581</stand>
        <channel-parameters>0.09182989101320144 0.0008056071350604296 3.442367820432341e-05 0.10428810314246152 0.10399255082900372 2.2038043479833586e-21 2.8182037018507633</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="2.9766999109663317" sigma-channel="3.0364175669047757" sigma-noise="0.29901595181361873" total="4.262626483753166">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 2.9619265668274704 2.8134352423571644e-05 9.688523605579533e-21 0.0018115924000299947 8.827321507305798e-21 0.29619265668274686</stand>
        <channel-parameters>0.08986127804837764 2.2569160257408445 0.09872822020885985 0.07526546502955145 0.07114641621057122 7.02609527887899e-21 2.0242560805980676</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="6.093734144419406" sigma-channel="2.8257371889825773" sigma-noise="0.3442280965642381" total="6.725836711259522">
        <stand>1.9892371582682844e-06 8.876251861589796e-09 0.0023309030529041455 2.136148117943182e-08 1.964196777849913e-21 6.093733694166395 2.8253988761236496e-21 0.00023309030529041448</stand>
        <channel-parameters>0.09188934965130245 0.0017967516421612138 7.716497485555942e-05 0.1043511050549543 0.10405541987127236 2.092821038022885e-21 2.8203948466160096</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="2.975017173656786" sigma-channel="2.707613814154546" sigma-noise="0.3302689828720116" total="4.036208288877155">
        <stand>1.2204331998750617e-06 1.1683972590347697e-05 2.960252484258078 2.8118508181350144e-05 1.0119124654716402e-20 0.0012101084551470827 9.473223081011098e-21 0.29602524842580785</stand>
        <channel-parameters>0.090161592731767 2.3053189819352538 0.09842717867122279 0.07138479602147513 0.07548675719895853 7.09100664426478e-21 1.4099879064052236</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="6.094148257798621" sigma-channel="2.823390635317555" sigma-noise="0.3000860077708409" total="6.7231115772154695">
        <stand>3.074252246241042e-07 3.9625500034979145e-09 0.0009219352296940557 9.536225271915293e-09 1.4921756082638443e-21 6.094148187365127 1.4921756082638443e-21 9.219352296940556e-05</stand>
        <channel-parameters>0.09182989101320144 0.0007846370991581717 3.442367820432341e-05 0.10428810314246152 0.10399255082900372 1.1052504740045152e-21 2.8180508999643754</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="0.12402895118365517" sigma-channel="0.21102632792155818" sigma-noise="0.29901595181361873" total="0.38642700636314087">
        <stand>7.651089236608054e-07 1.169055628570724e-05 0.1234133795666328 2.8134352423571644e-05 3.588342076140568e-21 9.44685284882511e-05 2.198984466876968e-17 0.012341337956663275</stand>
        <channel-parameters>0.08986127804837765 0.0941178320319103 0.09872822020885985 0.07526546502955145 0.0711464162105712 1.7500960849940902e-17 0.08440930781525638</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="0.2540680093963017" sigma-channel="0.20973349795406154" sigma-noise="0.3442280965642381" total="0.47647841087176657">
        <stand>1.989237158268286e-06 8.876251861591412e-09 1.1614639797280152e-05 2.1361481179443476e-08 6.9970918364586715e-22 0.2540680091203786 9.894187469298957e-21 1.1614639797280148e-06</stand>
        <channel-parameters>0.09188934965130247 7.445405896758628e-05 7.716497485557701e-05 0.1043511050549543 0.10405541987127236 7.328793065246856e-21 0.11759163471986382</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="0.1239592853148198" sigma-channel="0.20324813957057405" sigma-noise="0.3302689828720116" total="0.4071281268863324">
        <stand>1.2204331998750613e-06 1.1683972590347694e-05 0.12334408998598569 2.8118508181350147e-05 3.606283786521271e-21 3.615646663063044e-05 2.20013542759789e-17 0.01233440899859857</stand>
        <channel-parameters>0.090161592731767 0.09613440444639214 0.09842717867122279 0.07138479602147514 0.07548675719895857 1.8115579335734596e-17 0.05879558316820301</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="0.2540949869459862" sigma-channel="0.2095925975425008" sigma-noise="0.3000860077708409" total="0.44558380962007005">
        <stand>3.074252246241039e-07 3.962550003496231e-09 0.0001239261918392803 9.536225271906568e-09 7.675074730190405e-22 0.2540949564232006 1.4555624294581454e-20 1.2392619183928027e-05</stand>
        <channel-parameters>0.09182989101320146 2.030097583761554e-05 3.4423678204305804e-05 0.1042881031424615 0.10399255082900367 1.0781311905865977e-20 0.11749837181434229</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="0.12402887923207319" sigma-channel="0.2109073453764923" sigma-noise="0.29901595181361873" total="0.3863620202042736">
        <stand>7.651089236608054e-07 1.169055628570724e-05 0.12341333026862056 2.8134352423571644e-05 5.884881004870531e-21 5.8016345793250765e-05 2.19504984979048e-17 0.012341333026862054</stand>
        <channel-parameters>0.08986127804837765 0.09396337100280751 0.09872822020885985 0.07526546502955145 0.0711464162105712 1.7471471242723658e-17 0.08428392325780958</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="0.25375618865077954" sigma-channel="0.2096525983760179" sigma-noise="0.3442280965642381" total="0.4762765979434895">
        <stand>1.989237158268286e-06 8.876251861591154e-09 0.0001757930253337004 2.1361481179441948e-08 6.9970918364586715e-22 0.25375612714256335 1.3087382647626242e-20 1.7579302533370035e-05</stand>
        <channel-parameters>0.09188934965130247 7.39751361744253e-05 7.716497485557701e-05 0.1043511050549543 0.10405541987127236 9.69404708449002e-21 0.11744728378700606</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="0.1239593287230184" sigma-channel="0.20315001452341142" sigma-noise="0.3302689828720116" total="0.40707916260309457">
        <stand>1.2204331998750613e-06 1.1683972590347694e-05 0.12334412221915433 2.8118508181350158e-05 3.606283786521271e-21 6.35447271115444e-05 2.1966565299550717e-17 0.012334412221915432</stand>
        <channel-parameters>0.090161592731767 0.09598095310963797 0.09842717867122279 0.07138479602147514 0.07548675719895857 1.8086934623477866e-17 0.0587070959976711</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="0.2537644983062124" sigma-channel="0.2095069785172475" sigma-noise="0.3000860077708409" total="0.4453551467176182">
        <stand>3.074252246241039e-07 3.962550003496231e-09 4.0263611033761854e-05 9.536225271906568e-09 5.3605853304789676e-21 0.2537644950798655 1.761729657352129e-20 4.0263611033761836e-06</stand>
        <channel-parameters>0.09182989101320146 4.595920058812565e-05 3.4423678204305804e-05 0.1042881031424615 0.10399255082900367 1.3049084357582934e-20 0.11734556992795515</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="0.49611567774377563" sigma-channel="0.5328951205281577" sigma-noise="0.29901595181361873" total="0.7870949844998949">
        <stand>7.651089236608054e-07 1.1690556285707236e-05 0.49365344431892627 2.813435242357164e-05 7.46375151837238e-21 0.0003231958399105039 8.790365172263625e-17 0.04936534443189262</stand>
        <channel-parameters>0.08986127804837767 0.3762396365839869 0.09872822020885984 0.07526546502955143 0.07114641621057119 6.99649713848264e-17 0.3374491544248553</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="1.0158042561167946" sigma-channel="0.5012000245079661" sigma-noise="0.3442280965642381" total="1.1838719245661746">
        <stand>1.989237158268286e-06 8.876251861591004e-09 0.0002927280910853646 2.136148117944127e-08 1.7942411228764586e-21 1.0158042135147916 3.5080774518690837e-20 2.9272809108536454e-05</stand>
        <channel-parameters>0.09188934965130247 0.0002970978516806036 7.716497485557698e-05 0.10435110505495429 0.10405541987127234 2.598492678795852e-20 0.4701500124801687</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="0.4958371894886361" sigma-channel="0.4811980738958793" sigma-noise="0.3302689828720116" total="0.7658222416777974">
        <stand>1.2204331998750613e-06 1.1683972590347697e-05 0.49337640829407925 2.8118508181350147e-05 2.9424405024352656e-21 0.0001857082572438927 8.797279907444348e-17 0.049337640829407926</stand>
        <channel-parameters>0.09016159273176702 0.3843074407804374 0.09842717867122279 0.07138479602147514 0.07548675719895857 7.243546015527322e-17 0.23504960191701413</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="1.01588416460238" sigma-channel="0.5008010447307462" sigma-noise="0.3000860077708409" total="1.171697031810324">
        <stand>3.074252246241039e-07 3.9625500034964115e-09 0.000249418109320087 9.536225271906227e-09 3.070029892076162e-21 1.0158841336777997 5.835078741602846e-20 2.4941810932008698e-05</stand>
        <channel-parameters>0.09182989101320146 0.0001196912404762273 3.4423678204305804e-05 0.1042881031424615 0.10399255082900367 4.3220271858711915e-20 0.4697642844277884</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="0.49611560579336994" sigma-channel="0.5327066721128316" sigma-noise="0.29901595181361873" total="0.78696736416719">
        <stand>7.651089236608054e-07 1.1690556285707236e-05 0.4936533950220872 2.8134352423571644e-05 5.167212589642418e-21 0.0002867436572155036 8.785876156326374e-17 0.04936533950220871</stand>
        <channel-parameters>0.08986127804837767 0.37608517555488424 0.09872822020885984 0.07526546502955143 0.07114641621057119 6.992738463122069e-17 0.3373237698674085</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="1.015492435354355" sigma-channel="0.501064618521268" sigma-noise="0.3442280965642381" total="1.1835470504631498">
        <stand>1.989237158268286e-06 8.876251861591521e-09 0.00045690256943855737 2.1361481179439737e-08 2.7988367345834686e-21 1.0154923315369762 4.3260442332136967e-20 4.569025694385573e-05</stand>
        <channel-parameters>0.09188934965130247 0.00029661892888744267 7.716497485557698e-05 0.10435110505495429 0.10405541987127234 3.2043720005157754e-20 0.4700056615473108</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="0.4958372328960653" sigma-channel="0.4810323013779377" sigma-noise="0.3302689828720116" total="0.7657181188546442">
        <stand>1.2204331998750613e-06 1.1683972590347697e-05 0.49337644052648083 2.8118508181350144e-05 7.535518359895193e-21 0.00021309651772480668 8.792776538138791e-17 0.04933764405264808</stand>
        <channel-parameters>0.09016159273176702 0.38415398944368323 0.09842717867122279 0.07138479602147514 0.07548675719895857 7.239459822948565e-17 0.2349611147464823</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="1.0155536759469128" sigma-channel="0.5006577222161481" sigma-noise="0.3000860077708409" total="1.1713492372489898">
        <stand>3.074252246241039e-07 3.9625500034969285e-09 8.523221390198671e-05 9.536225271903167e-09 1.5230479653837647e-21 1.0155536723344647 6.600439867432789e-20 8.523221390198667e-06</stand>
        <channel-parameters>0.09182989101320146 0.00014534946522673744 3.4423678204305804e-05 0.1042881031424615 0.10399255082900367 4.8889281206025947e-20 0.4696114825414015</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="1.4883469578869333" sigma-channel="1.5253852841454039" sigma-noise="0.29901595181361873" total="2.152065861347568">
        <stand>7.651089236608053e-07 1.1690556285707236e-05 1.4809602836549338 2.8134352423571654e-05 1.0657375966137486e-20 0.0009331353370365113 2.6365594588388154e-16 0.14809602836549335</stand>
        <channel-parameters>0.0898612780483777 1.1285644487228583 0.0987282202088599 0.07526546502955142 0.07114641621057118 2.0985661336680045e-16 1.012222078717119</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="3.0471009386419814" sigma-channel="1.4209585725879086" sigma-noise="0.3442280965642381" total="3.379710102619476">
        <stand>1.989237158268287e-06 8.876251861591955e-09 0.0010423754230142108 2.1361481179438784e-08 1.2089629065122032e-22 3.047100758566559 1.3832070507754827e-19 0.00010423754230142101</stand>
        <channel-parameters>0.09188934965130242 0.0008908146322486499 7.716497485557698e-05 0.10435110505495428 0.10405541987127231 1.0245650057651654e-19 1.410305686507648</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="1.4875116088751466" sigma-channel="1.3618359610153208" sigma-noise="0.3302689828720116" total="2.0436158083896694">
        <stand>1.2204331998750615e-06 1.1683972590347692e-05 1.480129257117912 2.8118508181350158e-05 9.473223081011098e-21 0.0005845130322125922 2.6386941635399114e-16 0.14801292571179123</stand>
        <channel-parameters>0.09016159273176705 1.1527688710045578 0.09842717867122283 0.07138479602147513 0.07548675719895855 2.1726534126486601e-16 0.7050603185805107</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="3.0473219962196545" sigma-channel="1.4197883721256523" sigma-noise="0.3000860077708409" total="3.3752069539995904">
        <stand>3.074252246241038e-07 3.962550003495842e-09 0.0005840517599778695 9.536225271910703e-09 7.595440869174493e-22 3.0473219396900655 1.8554500387730942e-19 5.8405175997786956e-05</stand>
        <channel-parameters>0.09182989101320144 0.00038473194617919204 3.44236782043058e-05 0.10428810314246142 0.1039925508290036 1.3743268711058105e-19 1.409140051396978</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="1.4883468859465887" sigma-channel="1.525187802265602" sigma-noise="0.29901595181361873" total="2.1519258408517916">
        <stand>7.651089236608053e-07 1.1690556285707236e-05 1.480960234368106 2.8134352423571644e-05 8.504370720453146e-21 0.0008966831543415108 2.6360739561559134e-16 0.14809602343681064</stand>
        <channel-parameters>0.0898612780483777 1.1284099876937552 0.0987282202088599 0.07526546502955142 0.07114641621057118 2.0981445679512716e-16 1.012096694159672</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="3.046789117866198" sigma-channel="1.420815303659241" sigma-noise="0.3442280965642381" total="3.379368733702261">
        <stand>1.989237158268287e-06 8.87625186159187e-09 0.0012065165585575554 2.1361481179438566e-08 1.4665245692039334e-21 3.046788876588744 1.377368285573075e-19 0.00012065165585575555</stand>
        <channel-parameters>0.09188934965130242 0.0008903357094554891 7.716497485557698e-05 0.10435110505495428 0.10405541987127231 1.0202401329994342e-19 1.4101613355747902</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="1.4875116522759968" sigma-channel="1.3616602552245087" sigma-noise="0.3302689828720116" total="2.0434987563887224">
        <stand>1.2204331998750615e-06 1.1683972590347697e-05 1.4801292893437674 2.8118508181350144e-05 1.0011474392432185e-20 0.000611901292693506 2.638182824794061e-16 0.14801292893437676</stand>
        <channel-parameters>0.09016159273176705 1.1526154196678036 0.09842717867122283 0.07138479602147513 0.07548675719895855 2.1721933835926132e-16 0.7049718314099784</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="3.0469915075687655" sigma-channel="1.41963672355183" sigma-noise="0.3000860077708409" total="3.374844779558461">
        <stand>3.074252246241038e-07 3.962550003495672e-09 0.00041989920968835153 9.536225271908835e-09 1.8240622079037597e-21 3.046991478346729 1.8744013207867425e-19 4.1989920968835144e-05</stand>
        <channel-parameters>0.09182989101320144 0.0004103901709297021 3.44236782043058e-05 0.10428810314246142 0.1039925508290036 1.3883632562293877e-19 1.408987249510591</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="2.9766938791512825" sigma-channel="3.036601975430062" sigma-noise="0.29901595181361873" total="4.262753634307462">
        <stand>7.651089236608053e-07 1.1690556285707238e-05 2.961920542649556 2.813435242357165e-05 9.688523605579533e-21 0.0018480445827255222 5.272813190932743e-16 0.29619205426495543</stand>
        <channel-parameters>0.08986127804837764 2.2570516669311647 0.09872822020885985 0.07526546502955145 0.0711464162105712 4.1968820697968095e-16 2.0243814651555145</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="6.094045965238471" sigma-channel="2.8258812572936947" sigma-noise="0.3442280965642381" total="6.726179754454033">
        <stand>1.9892371582682852e-06 8.876251861591955e-09 0.002166877689792641 2.1361481179439142e-08 1.964196777849913e-21 6.09404557614421 2.802225685386042e-19 0.0002166877689792641</stand>
        <channel-parameters>0.09188934965130245 0.0017813898031007198 7.716497485557702e-05 0.1043511050549543 0.10405541987127236 2.074061493586581e-19 2.820539197548868</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="2.9750232388990456" sigma-channel="2.707780824865082" sigma-noise="0.3302689828720116" total="4.036324797206452">
        <stand>1.2204331998750613e-06 1.1683972590347697e-05 2.9602585303598015 2.8118508181350144e-05 8.396720458168929e-21 0.0011827201946656414 5.277069682303461e-16 0.2960258530359801</stand>
        <channel-parameters>0.090161592731767 2.3054610163407383 0.09842717867122279 0.07138479602147513 0.07548675719895855 4.345044458051482e-16 1.410076393575755</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="6.0944787464302195" sigma-channel="2.8235431475826873" sigma-noise="0.3000860077708409" total="6.72347519583516">
        <stand>3.0742522462410397e-07 3.962550003495708e-09 0.0010859709649048725 9.53622527190984e-09 1.4921756082638443e-21 6.09447864870846 3.7280925813488846e-19 0.00010859709649048724</stand>
        <channel-parameters>0.09182989101320144 0.0007822930047336391 3.4423678204305804e-05 0.10428810314246152 0.10399255082900372 2.7613881837023e-19 2.8182037018507624</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="2.9766938072449016" sigma-channel="3.0364035784741468" sigma-noise="0.29901595181361873" total="4.2626122569264675">
        <stand>7.651089236608053e-07 1.1690556285707236e-05 2.9619204933965237 2.8134352423571644e-05 8.396720458168929e-21 0.001811592400030522 5.272339529778693e-16 0.2961920493396523</stand>
        <channel-parameters>0.08986127804837764 2.256897205902062 0.09872822020885985 0.07526546502955145 0.0711464162105712 4.1965256239875395e-16 2.0242560805980676</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="6.093734144420649" sigma-channel="2.8257371789545926" sigma-noise="0.3442280965642381" total="6.725836707047574">
        <stand>1.9892371582682852e-06 8.87625186159198e-09 0.0023309062733508907 2.1361481179438857e-08 3.763554091577119e-22 6.093733694166395 2.80077598117032e-19 0.00023309062733508905</stand>
        <channel-parameters>0.09188934965130245 0.0017809108803075579 7.716497485557702e-05 0.1043511050549543 0.10405541987127236 2.0745824406302028e-19 2.82039484661601</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="2.9750232822776876" sigma-channel="2.707604093547307" sigma-noise="0.3302689828720116" total="4.036206270563455">
        <stand>1.2204331998750613e-06 1.1683972590347695e-05 2.960258562563559 2.811850818135014e-05 9.473223081011098e-21 0.0012101084551465549 5.276570185086463e-16 0.2960258562563559</stand>
        <channel-parameters>0.090161592731767 2.3053075650039845 0.09842717867122279 0.07138479602147513 0.07548675719895855 4.3446473616794037e-16 1.4099879064052239</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="6.094148257797971" sigma-channel="2.8233906418929497" sigma-noise="0.3000860077708409" total="6.723111579976237">
        <stand>3.0742522462410397e-07 3.962550003495732e-09 0.0009219309744275697 9.536225271909409e-09 2.7600097519627286e-21 6.094148187365127 3.7144554797634274e-19 9.219309744275695e-05</stand>
        <channel-parameters>0.09182989101320144 0.0008079512294841492 3.4423678204305804e-05 0.10428810314246152 0.10399255082900372 2.7512872191054375e-19 2.8180508999643763</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="0.2182782428514685" sigma-channel="0.21102274584219366" sigma-noise="0.29901595181361873" total="0.42612971030439556">
        <stand>1.3186212109349254e-06 1.1683651670633486e-05 0.123398622745606 2.811773585981826e-05 1.828411846186972e-21 0.1796270835723297 9.446852848824009e-05 0.012339862274560595</stand>
        <channel-parameters>0.08986127804837765 0.09406432186563919 0.09866990986495501 0.07526467902244827 0.07123122339596225 7.51921045885245e-05 0.08445731147035215</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="0.2540680469432516" sigma-channel="0.2560795987717517" sigma-noise="0.3442280965642381" total="0.498618407049818">
        <stand>3.8482913697287576e-07 6.195274522037133e-09 6.517838882145076e-05 1.4909473296569733e-08 2.117121824922935e-21 0.00012218147404024604 0.2540680091203785 6.517838882145079e-06</stand>
        <channel-parameters>0.09188934965130247 4.541010289482802e-05 5.385811603487712e-05 0.10435113374694702 0.1040554066348784 0.1881924987898411 2.1185196737209346e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="0.21818793215897564" sigma-channel="0.20326222384147838" sigma-noise="0.3302689828720116" total="0.44497090514786036">
        <stand>1.5676717442822731e-06 1.1693028968888638e-05 0.12338158624713265 2.814030315323387e-05 2.5665494051184605e-22 0.17952917734549798 3.615646663066343e-05 0.01233815862471326</stand>
        <channel-parameters>0.090161592731767 0.09619882149917597 0.09850347068422358 0.07130148194954367 0.07545791645504477 2.9770682819409363e-05 0.05874923380057868</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="0.2540949780058478" sigma-channel="0.25601803929312594" sigma-noise="0.3000860077708409" total="0.4692132844998424">
        <stand>2.9909658049768864e-06 8.18599006632725e-09 8.625745768991992e-05 1.9700305428875693e-08 4.054826546038841e-21 5.8688885328891115e-05 0.25409495642320057 8.625745768991991e-06</stand>
        <channel-parameters>0.09182989101320146 4.5206042757068374e-05 7.11137746093354e-05 0.10428808099271 0.10399255340798882 0.1882074532471795 1.3432993190570677e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="0.21799890952416612" sigma-channel="0.21090341541748733" sigma-noise="0.29901595181361873" total="0.42592759317458073">
        <stand>1.3186212109349254e-06 1.1683651670633488e-05 0.12328256039471423 2.811773585981826e-05 1.828411846186972e-21 0.17936818186212547 5.801634579323978e-05 0.012328256039471422</stand>
        <channel-parameters>0.08986127804837765 0.09390579763482879 0.09866990986495501 0.07526467902244827 0.07123122339596225 4.617803633166931e-05 0.08433558070490146</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="0.2537561801858793" sigma-channel="0.2559098758035902" sigma-noise="0.3442280965642381" total="0.4983723968886879">
        <stand>3.8482913697287576e-07 6.195274522036097e-09 6.526651111717272e-05 1.4909473296572794e-08 6.710199682382862e-21 0.00015039173079602433 0.25375612714256335 6.526651111717275e-06</stand>
        <channel-parameters>0.09188934965130247 5.818763467825839e-05 5.385811603487712e-05 0.10435113374694702 0.1040554066348784 0.18796148250040048 2.6076608011120778e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="0.21803606536201298" sigma-channel="0.2031740594598888" sigma-noise="0.3302689828720116" total="0.4448561849443835">
        <stand>1.5676717442822731e-06 1.1693028968888638e-05 0.12349758323593704 2.814030315323387e-05 2.5665494051184605e-22 0.17926391503530792 6.354472711157734e-05 0.012349758323593706</stand>
        <channel-parameters>0.090161592731767 0.09606544683083126 0.09850347068422358 0.07130148194954367 0.07545791645504477 5.232175851166628e-05 0.05866242920585897</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="0.2537645177092073" sigma-channel="0.25583816554958977" sigma-noise="0.3000860077708409" total="0.4689362530875674">
        <stand>2.9909658049768864e-06 8.185990066327767e-09 8.621811799917358e-05 1.9700305428878754e-08 1.758287617308878e-21 6.299366386190834e-05 0.2537644950798655 8.621811799917357e-06</stand>
        <channel-parameters>0.09182989101320146 9.167680932948069e-05 7.11137746093354e-05 0.10428808099271 0.10399255340798882 0.18796268141580888 1.4418291520313158e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="0.8726939541850712" sigma-channel="0.5328653216077435" sigma-noise="0.29901595181361873" total="1.0653406629253872">
        <stand>1.318621210934925e-06 1.1683651670633486e-05 0.49342039607503707 2.811773585981826e-05 1.872508330171966e-21 0.7181199817240123 0.0003231958399104599 0.04934203960750369</stand>
        <channel-parameters>0.08986127804837767 0.37601950111634125 0.09866990986495501 0.07526467902244827 0.07123122339596225 0.00025724731596881513 0.33764664973323266</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="1.0158043861493704" sigma-channel="0.7722055826434843" sigma-noise="0.3442280965642381" total="1.3216100011918421">
        <stand>3.8482913697287576e-07 6.19527452203638e-09 0.0002608457397779711 1.4909473296572407e-08 1.0765026228421704e-20 0.0005310412812946515 1.015804213514791 2.6084573977797105e-05</stand>
        <channel-parameters>0.09188934965130247 0.00020080670925445762 5.385811603487712e-05 0.10435113374694706 0.10405540663487842 0.7524234707252033 9.207790385969588e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="0.8725237887643731" sigma-channel="0.4813374437878945" sigma-noise="0.3302689828720116" total="1.049790978147228">
        <stand>1.5676717442822731e-06 1.1693028968888638e-05 0.49370034185200873 2.814030315323387e-05 3.566458095412543e-21 0.7177188159167072 0.0001857082572440246 0.04937003418520086</stand>
        <channel-parameters>0.09016159273176702 0.3845952239941867 0.09850347068422355 0.07130148194954367 0.07545791645504478 0.00015290934481602286 0.23486672831023508</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="1.0158842214768997" sigma-channel="0.7722197221263505" sigma-noise="0.3000860077708409" total="1.3108759143208277">
        <stand>2.9909658049768868e-06 8.18599006632681e-09 0.00034497082075544944 1.9700305428877027e-08 7.033150469235512e-21 0.00024121270911509022 1.0158841336777995 3.4497082075544933e-05</stand>
        <channel-parameters>0.09182989101320146 0.00025053032088689204 7.11137746093354e-05 0.10428808099271 0.10399255340798885 0.752462655241662 5.520992025690864e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="0.8724146224298766" sigma-channel="0.5326763149043259" sigma-noise="0.29901595181361873" total="1.065017309403242">
        <stand>1.318621210934925e-06 1.1683651670633486e-05 0.49330433648624383 2.8117735859818258e-05 1.872508330171966e-21 0.7178610800138081 0.0002867436572154596 0.049330433648624376</stand>
        <channel-parameters>0.08986127804837767 0.37586097688553083 0.09866990986495501 0.07526467902244827 0.07123122339596225 0.00022823324771196002 0.3375249189677819</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="1.015492519391541" sigma-channel="0.7719804896320851" sigma-noise="0.3442280965642381" total="1.3212387807572905">
        <stand>3.8482913697287576e-07 6.195274522036898e-09 0.0002609338599765232 1.4909473296569343e-08 8.46848729969174e-21 0.00055925153805043 1.0154923315369762 2.6093385997652318e-05</stand>
        <channel-parameters>0.09188934965130247 0.00021358424103788806 5.385811603487712e-05 0.10435113374694706 0.10405540663487842 0.7521924544357629 9.69693151336157e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="0.8723719203650161" sigma-channel="0.4811885305968683" sigma-noise="0.3302689828720116" total="1.049596479827668">
        <stand>1.5676717442822731e-06 1.169302896888864e-05 0.49381633608027015 2.8140303153233865e-05 1.0266197620473842e-21 0.7174535536065169 0.00021309651772493852 0.04938163360802701</stand>
        <channel-parameters>0.09016159273176702 0.38446184932584204 0.09850347068422355 0.07130148194954367 0.07545791645504478 0.00017546042050827976 0.23477992371551545</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="1.0155537611802266" sigma-channel="0.7719812311669428" sigma-noise="0.3000860077708409" total="1.3104793303143605">
        <stand>2.9909658049768868e-06 8.185990066327328e-09 0.0003449314820009249 1.9700305428883148e-08 4.736611540505549e-21 0.0002455174876481075 1.0155536723344647 3.449314820009248e-05</stand>
        <channel-parameters>0.09182989101320146 0.00029700108745930426 7.11137746093354e-05 0.10428808099271 0.10399255340798885 0.7522178834102915 5.619521858664353e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="2.6178025211464093" sigma-channel="1.5252898470887342" sigma-noise="0.29901595181361873" total="3.044471989818838">
        <stand>1.3186212109349254e-06 1.1683651670633486e-05 1.4801451168508295 2.8117735859818265e-05 7.405686256456708e-22 2.154101043461833 0.0009331353370363792 0.14801451168508298</stand>
        <channel-parameters>0.0898612780483777 1.127899979118213 0.09866990986495501 0.07526467902244828 0.07123122339596222 0.0007427278796495902 1.012818218434247</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="3.047101291425799" sigma-channel="2.263711014086097" sigma-noise="0.3442280965642381" total="3.8115229000975077">
        <stand>3.848291369728759e-07 6.195274522036738e-09 0.0007826253484807958 1.490947329656882e-08 1.270273094953761e-20 0.0016213341006397328 3.047100758566559 7.826253484807961e-05</stand>
        <channel-parameters>0.09188934965130242 0.0006151976595468033 5.385811603487712e-05 0.10435113374694699 0.10405540663487835 2.25703939588617 2.8112512285300804e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="2.6174194796536043" sigma-channel="1.3623005552465621" sigma-noise="0.3302689828720116" total="2.969145522931227">
        <stand>1.567671744282274e-06 1.169302896888864e-05 1.4812170315631383 2.814030315323387e-05 1.4549080125804899e-21 2.1528911854399317 0.0005845130322129879 0.14812170315631387</stand>
        <channel-parameters>0.09016159273176705 1.1536522973142158 0.0985034706842236 0.0713014819495437 0.0754579164550448 0.0004812791101403256 0.7045133803359855</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="3.0473222041159724" sigma-channel="2.263806357351472" sigma-noise="0.3000860077708409" total="3.8080235623408387">
        <stand>2.9909658049768876e-06 8.185990066327229e-09 0.0010348731195170963 1.9700305428879174e-08 1.4425135146085083e-20 0.0007279429058782879 3.0473219396900633 0.0001034873119517096</stand>
        <channel-parameters>0.09182989101320144 0.0007980617292330885 7.111377460933541e-05 0.10428808099270993 0.10399255340798882 2.257143193893615 1.666150591004581e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="2.6175232028517534" sigma-channel="1.525091778908981" sigma-noise="0.29901595181361873" total="3.044132584333683">
        <stand>1.3186212109349254e-06 1.1683651670633485e-05 1.4800290808330125 2.8117735859818265e-05 8.751314535009422e-22 2.1538421417516287 0.0008966831543413791 0.1480029080833013</stand>
        <channel-parameters>0.0898612780483777 1.1277414548874027 0.09866990986495501 0.07526467902244828 0.07123122339596222 0.0007137138113927353 1.0126964876687963</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="3.046789424667938" sigma-channel="2.2634806822270863" sigma-noise="0.3442280965642381" total="3.81113678310656">
        <stand>3.848291369728759e-07 6.195274522036998e-09 0.000782713450782687 1.490947329656819e-08 1.485573619522195e-20 0.0016495443573955116 3.0467888765887436 7.827134507826868e-05</stand>
        <channel-parameters>0.09188934965130242 0.0006279751913302336 5.385811603487712e-05 0.10435113374694699 0.10405540663487835 2.256808379596729 2.860165341269288e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="2.617267597787087" sigma-channel="1.3621427254081035" sigma-noise="0.3302689828720116" total="2.9689392186192896">
        <stand>1.567671744282274e-06 1.1693028968888638e-05 1.4813330022336975 2.8140303153233878e-05 5.433499810702888e-22 2.1526259231297407 0.0006119012926939016 0.14813330022336976</stand>
        <channel-parameters>0.09016159273176705 1.1535189226458709 0.0985034706842236 0.0713014819495437 0.0754579164550448 0.0005038301858325823 0.7044265757412657</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="3.0469917438193" sigma-channel="2.2635623229070445" sigma-noise="0.3000860077708409" total="3.807614041449994">
        <stand>2.9909658049768876e-06 8.185990066327542e-09 0.0010348337887520263 1.970030542887994e-08 1.2272129900400742e-20 0.000732247684411305 3.0469914783467287 0.0001034833788752026</stand>
        <channel-parameters>0.09182989101320144 0.0008445324958055005 7.111377460933541e-05 0.10428808099270993 0.10399255340798882 2.256898422062245 1.6760035743019092e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="5.235465359878155" sigma-channel="3.0364097019175196" sigma-noise="0.29901595181361873" total="6.059644540055294">
        <stand>1.3186212109349254e-06 1.1683651670633486e-05 2.960232175909657 2.8117735859818265e-05 2.0279038666626433e-22 4.308072636068563 0.0018480445827252585 0.2960232175909657</stand>
        <channel-parameters>0.08986127804837764 2.255720696121021 0.09866990986495501 0.07526467902244824 0.07123122339596226 0.0014709487251707532 2.0255755714857693</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="6.094046649423082" sigma-channel="4.517303000443703" sigma-noise="0.3442280965642381" total="7.593544886653836">
        <stand>3.848291369728759e-07 6.1952745220369295e-09 0.001565294778318521 1.490947329656754e-08 1.420983462151665e-20 0.0032567733296573562 6.094045576144209 0.00015652947783185208</stand>
        <channel-parameters>0.09188934965130245 0.0012367840849853218 5.385811603487712e-05 0.10435113374694707 0.10405540663487843 4.513963283627619 5.64695951342975e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="5.234763036418864" sigma-channel="2.7087250983459144" sigma-noise="0.3302689828720116" total="5.903305286609667">
        <stand>1.567671744282273e-06 1.1693028968888636e-05 2.962492088222245 2.8140303153233868e-05 6.491605171924221e-22 4.305649739724765 0.0011827201946664327 0.2962492088222245</stand>
        <channel-parameters>0.090161592731767 2.3072379072942586 0.09850347068422353 0.07130148194954368 0.07545791645504475 0.0009738337581267796 1.4089833583746119</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="6.0944791780802205" sigma-channel="4.517499579087773" sigma-noise="0.3000860077708409" total="7.592136096723465">
        <stand>2.9909658049768876e-06 8.185990066327428e-09 0.002069726560167056 1.9700305428879376e-08 1.162622832669544e-20 0.0014580382010230845 6.09447864870846 0.0002069726560167055</stand>
        <channel-parameters>0.09182989101320144 0.0016193588417523826 7.111377460933537e-05 0.10428808099271003 0.10399255340798885 4.514164001871545 3.337227673657841e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="5.235186087021917" sigma-channel="3.0362107158144354" sigma-noise="0.29901595181361873" total="6.0593035421583945">
        <stand>1.3186212109349254e-06 1.1683651670633486e-05 2.960116219458027 2.811773585981827e-05 9.81362498460123e-22 4.307813734358359 0.001811592400030258 0.29601162194580277</stand>
        <channel-parameters>0.08986127804837764 2.2555621718902104 0.09866990986495501 0.07526467902244824 0.07123122339596226 0.0014419346569138978 2.0254538407203175</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="6.093734782665205" sigma-channel="4.517072158473748" sigma-noise="0.3442280965642381" total="7.593157279339516">
        <stand>3.848291369728759e-07 6.1952745220367905e-09 0.0015653828202084447 1.490947329656953e-08 1.3348632523242915e-20 0.0032849835864131333 6.093733694166397 0.00015653828202084443</stand>
        <channel-parameters>0.09188934965130245 0.001249561616768752 5.385811603487712e-05 0.10435113374694707 0.10405540663487843 4.51373226733818 5.695873626168938e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="5.234611109097362" sigma-channel="2.708566348000974" sigma-noise="0.3302689828720116" total="5.90309772289568">
        <stand>1.567671744282273e-06 1.1693028968888636e-05 2.962607979371427 2.814030315323387e-05 2.454720336266082e-22 4.305384477414576 0.0012101084551473461 0.29626079793714266</stand>
        <channel-parameters>0.090161592731767 2.307104532625914 0.09850347068422353 0.07130148194954368 0.07545791645504475 0.0009963848338190363 1.4088965537798916</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="6.094148717783558" sigma-channel="4.517255004895895" sigma-noise="0.3000860077708409" total="7.591725297044133">
        <stand>2.9909658049768876e-06 8.18599006632761e-09 0.00206968725637119 1.9700305428879233e-08 1.2056829375832309e-20 0.0014623429795561018 6.094148187365126 0.00020696872563711894</stand>
        <channel-parameters>0.09182989101320144 0.0016658296083247952 7.111377460933537e-05 0.10428808099271003 0.10399255340798885 4.513919230040176 3.3470806569551927e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="0.21821199462978258" sigma-channel="0.21101435748834735" sigma-noise="0.29901595181361873" total="0.42609162524688593">
        <stand>1.3186212109349254e-06 1.1683651670633492e-05 0.12328256039471423 2.811773585981826e-05 2.7574866989404424e-21 0.1796270835723297 9.446852848821808e-05 0.012328256039471425</stand>
        <channel-parameters>0.08986127804837765 0.09404550202685691 0.09866990986495501 0.07526467902244827 0.07123122339596225 7.519210458850698e-05 0.08445731147035217</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="0.2540680469660999" sigma-channel="0.2560796020707083" sigma-noise="0.3442280965642381" total="0.4986184087557328">
        <stand>3.8482913697287565e-07 6.195274522038332e-09 6.526651111719411e-05 1.4909473296569528e-08 6.710199682382862e-21 0.00012218147404024606 0.2540680091203785 6.526651111719409e-06</stand>
        <channel-parameters>0.09188934965130247 6.125086474890661e-05 5.38581160348947e-05 0.10435113374694702 0.1040554066348784 0.1881924987898411 2.1185196751622693e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="0.21825420351615438" sigma-channel="0.20326762743239787" sigma-noise="0.3302689828720116" total="0.4450058727272935">
        <stand>1.5676717442822731e-06 1.1693028968888635e-05 0.12349758323593704 2.814030315323387e-05 2.4947781832952632e-22 0.17952917734549806 3.615646663064142e-05 0.012349758323593701</stand>
        <channel-parameters>0.090161592731767 0.09621023843044547 0.09850347068422358 0.07130148194954367 0.07545791645504477 2.9770682819391257e-05 0.058749233800578685</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="0.25409497799236275" sigma-channel="0.256018044471331" sigma-noise="0.3000860077708409" total="0.469213287317937">
        <stand>2.9909658049768864e-06 8.185990066328748e-09 8.621811799919496e-05 1.9700305428878376e-08 1.758287617308878e-21 5.86888853288911e-05 0.25409495642320057 8.6218117999195e-06</stand>
        <channel-parameters>0.09182989101320146 6.852017308346924e-05 7.111377460935295e-05 0.10428808099271 0.10399255340798882 0.1882074532471795 1.3432993176181612e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="0.2180652224811236" sigma-channel="0.2109117957177644" sigma-noise="0.29901595181361873" total="0.42596568672563084">
        <stand>1.3186212109349254e-06 1.1683651670633492e-05 0.123398622745606 2.811773585981826e-05 2.7574866989404424e-21 0.1793681818621254 5.801634579321782e-05 0.0123398622745606</stand>
        <channel-parameters>0.08986127804837765 0.09392461747361107 0.09866990986495501 0.07526467902244827 0.07123122339596225 4.617803633165184e-05 0.08433558070490146</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="0.25375618016300294" sigma-channel="0.2559098726920589" sigma-noise="0.3442280965642381" total="0.4983723952792958">
        <stand>3.8482913697287565e-07 6.195274522038332e-09 6.517838882147214e-05 1.4909473296569528e-08 2.117121824922935e-21 0.00015039173079602433 0.25375612714256335 6.517838882147214e-06</stand>
        <channel-parameters>0.09188934965130247 4.2346872824213645e-05 5.38581160348947e-05 0.10435113374694702 0.1040554066348784 0.18796148250040048 2.6076608025502762e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="0.21796972768227896" sigma-channel="0.2031686615168517" sigma-noise="0.3302689828720116" total="0.4448212093142019">
        <stand>1.5676717442822731e-06 1.1693028968888635e-05 0.12338158624713265 2.814030315323387e-05 2.4947781832952632e-22 0.17926391503530795 6.354472711155537e-05 0.01233815862471326</stand>
        <channel-parameters>0.090161592731767 0.09605402989956172 0.09850347068422358 0.07130148194954367 0.07545791645504477 5.23217585116482e-05 0.05866242920585897</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="0.25376451772270997" sigma-channel="0.255838158257516" sigma-noise="0.3000860077708409" total="0.46893624911652815">
        <stand>2.9909658049768864e-06 8.185990066328748e-09 8.625745768994131e-05 1.9700305428881437e-08 4.054826546038841e-21 6.29936638619083e-05 0.2537644950798655 8.625745768994129e-06</stand>
        <channel-parameters>0.09182989101320146 6.836267900311371e-05 7.111377460935295e-05 0.10428808099271 0.10399255340798882 0.18796268141580888 1.4418291505951893e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="0.8726276832737975" sigma-channel="0.5328520414463382" sigma-noise="0.29901595181361873" total="1.06527973374524">
        <stand>1.318621210934925e-06 1.1683651670633486e-05 0.49330433648624383 2.8117735859818258e-05 7.342364634077939e-21 0.7181199817240123 0.00032319583991037196 0.04933043364862438</stand>
        <channel-parameters>0.08986127804837767 0.3760006812775589 0.09866990986495501 0.07526467902244827 0.07123122339596225 0.0002572473159687452 0.3376466497332326</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="1.0158043861722286" sigma-channel="0.7722055869252406" sigma-noise="0.3442280965642381" total="1.3216100037112053">
        <stand>3.848291369728757e-07 6.195274522038591e-09 0.0002609338599766087 1.4909473296574643e-08 8.46848729969174e-21 0.0005310412812946515 1.015804213514791 2.609338599766086e-05</stand>
        <channel-parameters>0.09188934965130247 0.000216647471108587 5.38581160348947e-05 0.10435113374694706 0.10405540663487842 0.7524234707252033 9.207790391731306e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="0.8725900834051681" sigma-channel="0.4813465661216341" sigma-noise="0.3302689828720116" total="1.0498502614284762">
        <stand>1.5676717442822725e-06 1.1693028968888638e-05 0.49381633608027015 2.8140303153233878e-05 5.5909891307780325e-21 0.7177188159167073 0.00018570825724393658 0.049381633608027</stand>
        <channel-parameters>0.09016159273176702 0.38460664092545627 0.09850347068422355 0.07130148194954367 0.07545791645504478 0.00015290934481595038 0.2348667283102351</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="1.0158842214634083" sigma-channel="0.7722197300420649" sigma-noise="0.3000860077708409" total="1.3108759189734154">
        <stand>2.9909658049768868e-06 8.185990066328665e-09 0.0003449314820010105 1.9700305428884693e-08 4.736611540505549e-21 0.00024121270911509017 1.0158841336777995 3.449314820010104e-05</stand>
        <channel-parameters>0.09182989101320146 0.0002738444512133437 7.111377460935295e-05 0.10428808099271 0.10399255340798885 0.752462655241662 5.520992019938231e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="0.8724809095245835" sigma-channel="0.532689594510929" sigma-noise="0.29901595181361873" total="1.0650782511271493">
        <stand>1.318621210934925e-06 1.1683651670633486e-05 0.49342039607503707 2.8117735859818258e-05 2.7492867766180118e-21 0.7178610800138081 0.00028674365721537175 0.0493420396075037</stand>
        <channel-parameters>0.08986127804837767 0.3758797967243132 0.09866990986495501 0.07526467902244827 0.07123122339596225 0.00022823324771189008 0.3375249189677819</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="1.0154925193686757" sigma-channel="0.7719804854119366" sigma-noise="0.3442280965642381" total="1.3212387782739454">
        <stand>3.848291369728757e-07 6.195274522038074e-09 0.0002608457397780566 1.490947329656852e-08 1.0765026228421704e-20 0.00055925153805043 1.0154923315369762 2.608457397780565e-05</stand>
        <channel-parameters>0.09188934965130247 0.00019774347918389407 5.38581160348947e-05 0.10435113374694706 0.10405540663487842 0.7521924544357629 9.696931519119994e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="0.8723056091439769" sigma-channel="0.48117940870251347" sigma-noise="0.3302689828720116" total="1.0495371837865766">
        <stand>1.5676717442822725e-06 1.1693028968888638e-05 0.49370034185200873 2.8140303153233878e-05 9.979112733181053e-22 0.717453553606517 0.00021309651772485056 0.049370034185200855</stand>
        <channel-parameters>0.09016159273176702 0.38445043239457244 0.09850347068422355 0.07130148194954367 0.07545791645504478 0.00017546042050820736 0.23477992371551554</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="1.0155537611937224" sigma-channel="0.7719812225494435" sigma-noise="0.3000860077708409" total="1.3104793252483957">
        <stand>2.9909658049768868e-06 8.185990066328665e-09 0.000344970820755535 1.9700305428884693e-08 7.033150469235512e-21 0.0002455174876481074 1.0155536723344647 3.449708207555349e-05</stand>
        <channel-parameters>0.09182989101320146 0.0002736869571329882 7.111377460935295e-05 0.10428808099271 0.10399255340798885 0.7522178834102915 5.6195218529155165e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="2.6177362583014916" sigma-channel="1.525275930510484" sigma-noise="0.29901595181361873" total="3.044408041255298">
        <stand>1.3186212109349254e-06 1.168365167063349e-05 1.4800290808330125 2.811773585981826e-05 7.661671011009509e-22 2.154101043461833 0.0009331353370361157 0.1480029080833013</stand>
        <channel-parameters>0.0898612780483777 1.127881159279431 0.09866990986495501 0.07526467902244828 0.07123122339596222 0.0007427278796493806 1.0128182184342471</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="3.0471012914486555" sigma-channel="2.2637110184464877" sigma-noise="0.3442280965642381" total="3.8115229027054705">
        <stand>3.8482913697287576e-07 6.195274522038306e-09 0.0007827134507829434 1.4909473296570306e-08 1.485573619522195e-20 0.0016213341006397334 3.047100758566559 7.827134507829429e-05</stand>
        <channel-parameters>0.09188934965130242 0.0006310384214010682 5.385811603489473e-05 0.10435113374694699 0.10405540663487835 2.25703939588617 2.81125123025823e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="2.6174857663554274" sigma-channel="1.3623102235883764" sigma-noise="0.3302689828720116" total="2.9692083933961224">
        <stand>1.5676717442822736e-06 1.1693028968888633e-05 1.4813330022336975 2.8140303153233885e-05 9.080099881976111e-22 2.15289118543993 0.000584513032212724 0.14813330022336976</stand>
        <channel-parameters>0.09016159273176705 1.153663714245485 0.0985034706842236 0.0713014819495437 0.0754579164550448 0.0004812791101401083 0.7045133803359857</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="3.0473222041024823" sigma-channel="2.263806365690476" sigma-noise="0.3000860077708409" total="3.808023567287442">
        <stand>2.9909658049768876e-06 8.185990066328983e-09 0.0010348337887522835 1.970030542888215e-08 1.2272129900400742e-20 0.0007279429058782878 3.0473219396900633 0.0001034833788752283</stand>
        <channel-parameters>0.09182989101320144 0.0008213758595596756 7.111377460935295e-05 0.10428808099270993 0.10399255340798882 2.257143193893615 1.6661505892791884e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="2.617589471090053" sigma-channel="1.5251056954436588" sigma-noise="0.29901595181361873" total="3.0441965378199867">
        <stand>1.3186212109349254e-06 1.168365167063349e-05 1.4801451168508295 2.811773585981826e-05 2.295978250280566e-22 2.1538421417516282 0.0008966831543411154 0.14801451168508298</stand>
        <channel-parameters>0.0898612780483777 1.1277602747261852 0.09866990986495501 0.07526467902244828 0.07123122339596222 0.0007137138113925254 1.0126964876687965</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="3.0467894246450795" sigma-channel="2.2634806778876895" sigma-noise="0.3442280965642381" total="3.811136780511065">
        <stand>3.8482913697287576e-07 6.195274522038481e-09 0.0007826253484810526 1.4909473296570405e-08 1.270273094953761e-20 0.001649544357395512 3.0467888765887436 7.826253484810522e-05</stand>
        <channel-parameters>0.09188934965130242 0.0006121344294763749 5.385811603489473e-05 0.10435113374694699 0.10405540663487835 2.256808379596729 2.8601653429969883e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="2.6172013055596364" sigma-channel="1.3621330570909904" sigma-noise="0.3302689828720116" total="2.9688763430110092">
        <stand>1.5676717442822736e-06 1.1693028968888635e-05 1.4812170315631383 2.8140303153233878e-05 1.803430993086106e-21 2.1526259231297407 0.000611901292693638 0.14812170315631387</stand>
        <channel-parameters>0.09016159273176705 1.1535075057146014 0.0985034706842236 0.0713014819495437 0.0754579164550448 0.0005038301858323654 0.7044265757412661</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="3.0469917438327916" sigma-channel="2.2635623143286345" sigma-noise="0.3000860077708409" total="3.80761403636107">
        <stand>2.9909658049768876e-06 8.185990066329507e-09 0.0010348731195173528 1.9700305428881434e-08 1.4425135146085083e-20 0.000732247684411305 3.0469914783467287 0.00010348731195173526</stand>
        <channel-parameters>0.09182989101320144 0.0008212183654793202 7.111377460935295e-05 0.10428808099270993 0.10399255340798882 2.256898422062245 1.6760035725769833e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="5.235399141122465" sigma-channel="3.0363957208594123" sigma-noise="0.29901595181361873" total="6.059580322098074">
        <stand>1.3186212109349254e-06 1.168365167063349e-05 2.960116219458027 2.8117735859818258e-05 1.1017331530650337e-21 4.308072636068563 0.001848044582724731 0.29601162194580277</stand>
        <channel-parameters>0.08986127804837764 2.2557018762822385 0.09866990986495501 0.07526467902244824 0.07123122339596226 0.0014709487251703332 2.0255755714857693</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="6.094046649445923" sigma-channel="4.517303004808491" sigma-noise="0.3442280965642381" total="7.593544889268723">
        <stand>3.8482913697287576e-07 6.19527452203837e-09 0.0015653828202089569 1.4909473296569935e-08 1.3348632523242915e-20 0.003256773329657356 6.094045576144209 0.00015653828202089566</stand>
        <channel-parameters>0.09188934965130245 0.0012526248468397898 5.3858116034894704e-05 0.10435113374694707 0.10405540663487843 4.513963283627619 5.646959516885887e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="5.234829279048141" sigma-channel="2.7087348230664166" sigma-noise="0.3302689828720116" total="5.90336848955913">
        <stand>1.5676717442822725e-06 1.1693028968888635e-05 2.962607979371427 2.8140303153233878e-05 1.287808313458651e-23 4.3056497397247675 0.0011827201946659047 0.29626079793714266</stand>
        <channel-parameters>0.090161592731767 2.3072493242255283 0.09850347068422353 0.07130148194954368 0.07545791645504475 0.000973833758126345 1.4089833583746119</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="6.094479178066739" sigma-channel="4.517499587505199" sigma-noise="0.3000860077708409" total="7.592136101721209">
        <stand>2.9909658049768876e-06 8.185990066329042e-09 0.0020696872563717036 1.9700305428881066e-08 1.2056829375832309e-20 0.0014580382010230843 6.09447864870846 0.00020696872563717033</stand>
        <channel-parameters>0.09182989101320144 0.0016426729720791732 7.111377460935295e-05 0.10428808099271003 0.10399255340798885 4.514164001871545 3.337227670207263e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="5.23525230847245" sigma-channel="3.0362246968584974" sigma-noise="0.29901595181361873" total="6.059367762615056">
        <stand>1.3186212109349254e-06 1.168365167063349e-05 2.960232175909657 2.8117735859818258e-05 4.558315793597315e-22 4.307813734358359 0.0018115924000297308 0.2960232175909657</stand>
        <channel-parameters>0.08986127804837764 2.2555809917289933 0.09866990986495501 0.07526467902244824 0.07123122339596226 0.0014419346569134782 2.025453840720318</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="6.093734782642363" sigma-channel="4.51707215411948" sigma-noise="0.3442280965642381" total="7.593157276730886">
        <stand>3.8482913697287576e-07 6.1952745220383944e-09 0.0015652947783190338 1.490947329657121e-08 1.420983462151665e-20 0.0032849835864131333 6.093733694166397 0.00015652947783190336</stand>
        <channel-parameters>0.09188934965130245 0.0012337208549150964 5.3858116034894704e-05 0.10435113374694707 0.10405540663487843 4.51373226733818 5.695873629624656e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="5.23454486370717" sigma-channel="2.7085566232859004" sigma-noise="0.3302689828720116" total="5.903034517327199">
        <stand>1.5676717442822725e-06 1.1693028968888635e-05 2.962492088222245 2.8140303153233878e-05 1.116293271547811e-21 4.305384477414577 0.0012101084551468183 0.2962492088222245</stand>
        <channel-parameters>0.090161592731767 2.3070931156946446 0.09850347068422353 0.07130148194954368 0.07545791645504475 0.0009963848338186017 1.4088965537798919</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="6.094148717797039" sigma-channel="4.517254996358499" sigma-noise="0.3000860077708409" total="7.591725291975004">
        <stand>2.9909658049768876e-06 8.1859900663288e-09 0.0020697265601675695 1.9700305428882198e-08 1.162622832669544e-20 0.0014623429795561013 6.094148187365126 0.0002069726560167569</stand>
        <channel-parameters>0.09182989101320144 0.0016425154779988178 7.111377460935295e-05 0.10428808099271003 0.10399255340798885 4.513919230040176 3.3470806535050327e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="0.25395884691101756" sigma-channel="0.22351772478247575" sigma-noise="0.29901595181361873" total="0.4515150148724985">
        <stand>2.5459939940655615e-06 4.965617034947749e-09 5.484207219033413e-06 1.1950194348961213e-08 5.884881004870531e-21 0.1796270835723297 0.1795249473884156 5.484207219033398e-07</stand>
        <channel-parameters>0.08986127804837765 4.0083085664188886e-05 4.1935261258566367e-05 0.10650489030023032 0.10061569225920217 0.14289265257222153 3.589482778034081e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="0.17544791201857218" sigma-channel="0.2196709182306362" sigma-noise="0.3442280965642381" total="0.444443769910442">
        <stand>2.7249562997815414e-06 1.6537116836451725e-05 0.17457712258469846 3.9798026866808434e-05 4.467906393632055e-24 0.00012218147404026162 9.793532112661939e-05 0.017457712258469843</stand>
        <channel-parameters>0.09188934965130247 0.13836014809793537 0.14376408249414874 1.691726393551965e-05 9.483357585581737e-05 7.254235929353657e-05 5.654988693712528e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="0.25399277953653043" sigma-channel="0.2271248911379872" sigma-noise="0.3302689828720116" total="0.47452676350069883">
        <stand>1.9232941231886167e-06 3.2467347885067802e-09 9.23998714494574e-05 7.813552968171471e-09 1.3097448577913073e-21 0.17952917734549798 0.17967080428252266 9.23998714494574e-06</stand>
        <channel-parameters>0.090161592731767 2.5068405004323143e-05 2.7350881102755526e-05 0.10093405933017659 0.1066921126971876 0.14793819818850518 1.6312555257158837e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="0.17546002002562228" sigma-channel="0.219595080167805" sigma-noise="0.3000860077708409" total="0.411168858160656">
        <stand>1.4252331589773038e-06 1.6538266864995742e-05 0.17458919936053358 3.980079451169751e-05 2.742068041582026e-24 5.868888532887553e-05 0.00010442543771975641 0.01745891993605336</stand>
        <channel-parameters>0.09182989101320146 0.1383747728403044 0.14367212429247497 7.660706099720104e-05 2.6556974204371068e-05 7.73476418584387e-05 2.7138858496310106e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="0.2535872465369933" sigma-channel="0.2233820979201371" sigma-noise="0.29901595181361873" total="0.45123895301316785">
        <stand>2.5459939940655615e-06 4.965617034947749e-09 0.00011057814367271278 1.1950194348958149e-08 1.0477958862330458e-20 0.1793681818621254 0.17925829014415479 1.1057814367271278e-05</stand>
        <channel-parameters>0.08986127804837765 3.980526206861626e-05 4.1935261258566367e-05 0.10650489030023032 0.10061569225920217 0.14268040707924506 3.584309152701532e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="0.17544784232046415" sigma-channel="0.21955401995950252" sigma-noise="0.3442280965642381" total="0.44438597583578454">
        <stand>2.7249562997815414e-06 1.6537116836451725e-05 0.17457703446240275 3.979802686680845e-05 2.2251925960442e-24 0.00015039173079603988 9.231005019050644e-05 0.017457703446240275</stand>
        <channel-parameters>0.09188934965130247 0.13817447262700122 0.14376408249414874 1.691726393551965e-05 9.483357585581737e-05 6.837562536468768e-05 6.960658675628815e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="0.2536139836168613" sigma-channel="0.22697992909510403" sigma-noise="0.3302689828720116" total="0.4742547226389477">
        <stand>1.9232941231886167e-06 3.246734788505745e-09 2.359711735495014e-05 7.813552968174533e-09 5.902822715251234e-21 0.179263915035308 0.1794003926588126 2.359711735495012e-06</stand>
        <channel-parameters>0.090161592731767 2.83164869885692e-05 2.7350881102755526e-05 0.10093405933017659 0.1066921126971876 0.147715545384447 1.628845273434557e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="0.1754600915168526" sigma-channel="0.21946706828417656" sigma-noise="0.3000860077708409" total="0.41110053495002274">
        <stand>1.4252331589773038e-06 1.6538266864995742e-05 0.17458923870022433 3.980079451169751e-05 3.8634249403759535e-24 6.299366386189278e-05 0.00014695110971607635 0.017458923870022434</stand>
        <channel-parameters>0.09182989101320146 0.13817151156836327 0.14367212429247497 7.660706099720104e-05 2.6556974204371068e-05 0.00010884629313714425 2.9129470088451352e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="1.0152779618184014" sigma-channel="0.5965492690884371" sigma-noise="0.29901595181361873" total="1.2149365866756503">
        <stand>2.545993994065561e-06 4.965617034947459e-09 0.00015215807851073047 1.1950194348958892e-08 9.760290447102345e-21 0.7181199817240123 0.7176998036872712 1.5215807851073045e-05</stand>
        <channel-parameters>0.08986127804837767 0.0001599156072633966 4.1935261258566367e-05 0.10650489030023032 0.10061569225920217 0.5712522420494214 0.000143501706741375</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="0.7017915213864759" sigma-channel="0.5788783984078446" sigma-noise="0.3442280965642381" total="0.9726790437227556">
        <stand>2.724956299781541e-06 1.653711683645173e-05 0.6983083581543016 3.979802686680845e-05 4.4153427890010895e-24 0.0005310412812947138 0.00038330337810230813 0.06983083581543016</stand>
        <channel-parameters>0.09188934965130247 0.5531620791853403 0.14376408249414874 1.691726393551965e-05 9.483357585581738e-05 0.0002839193362808729 0.00024578459747724544</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="1.0154028991442252" sigma-channel="0.6160164227710196" sigma-noise="0.3302689828720116" total="1.2327193037189832">
        <stand>1.9232941231886167e-06 3.246734788506175e-09 0.00019560262231973 7.813552968172727e-09 5.238979431165229e-21 0.7177188159167069 0.7182775996945254 1.9560262231973002e-05</stand>
        <channel-parameters>0.09016159273176702 0.00010514574299366166 2.735088110275553e-05 0.10093405933017659 0.10669211269718762 0.5914188135479332 6.521406724441547e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="0.701840162586425" sigma-channel="0.5788768234239748" sigma-noise="0.3000860077708409" total="0.9579820471055877">
        <stand>1.4252331589773038e-06 1.6538266864995742e-05 0.6983568564521387 3.980079451169751e-05 2.4529682161117166e-25 0.00024121270911502796 0.0004814902588735055 0.06983568564521386</stand>
        <channel-parameters>0.09182989101320146 0.5531941994533058 0.14367212429247497 7.660706099720103e-05 2.6556974204371068e-05 0.00035663854435181313 0.0001115413513734523</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="1.0149063614345493" sigma-channel="0.596346027040524" sigma-noise="0.29901595181361873" total="1.2145262639755214">
        <stand>2.545993994065561e-06 4.965617034947976e-09 0.0002682176673039869 1.1950194348958892e-08 5.167212589642418e-21 0.7178610800138081 0.7174331464430106 2.682176673039869e-05</stand>
        <channel-parameters>0.08986127804837767 0.00015963778366782398 4.1935261258566367e-05 0.10650489030023032 0.10061569225920217 0.5710399965564451 0.00014344997048804952</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="0.7017914516904733" sigma-channel="0.5787009777074671" sigma-noise="0.3442280965642381" total="0.9725734140565631">
        <stand>2.724956299781541e-06 1.653711683645173e-05 0.698308270034103 3.9798026866808455e-05 2.1726289914132346e-24 0.0005592515380504922 0.0003776781071661952 0.06983082700341031</stand>
        <channel-parameters>0.09188934965130247 0.5529764037144062 0.14376408249414874 1.691726393551965e-05 9.483357585581738e-05 0.00027975260235202403 0.0002588412972964083</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="1.0150241032155587" sigma-channel="0.6158026642309269" sigma-noise="0.3302689828720116" total="1.2323004716503885">
        <stand>1.9232941231886167e-06 3.2467347885072095e-09 7.9608394058299e-05 7.813552968171196e-09 5.238979431165229e-21 0.717453553606517 0.7180071880708156 7.9608394058299e-06</stand>
        <channel-parameters>0.09016159273176702 0.00010839382497790773 2.735088110275553e-05 0.10093405933017659 0.10669211269718762 0.5911961607438754 6.518996472160218e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="0.7018402340767168" sigma-channel="0.5786826038570875" sigma-noise="0.3000860077708409" total="0.9578647515362075">
        <stand>1.4252331589773038e-06 1.6538266864995742e-05 0.6983568957908931 3.980079451169751e-05 1.997416975976683e-24 0.0002455174876480453 0.0005240159308698255 0.06983568957908931</stand>
        <channel-parameters>0.09182989101320146 0.5529909381813648 0.14367212429247497 7.660706099720103e-05 2.6556974204371068e-05 0.00038813719563051866 0.00011353196296559353</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="3.0454622805817295" sigma-channel="1.7221431306957478" sigma-noise="0.29901595181361873" total="3.5114139608550325">
        <stand>2.5459939940655602e-06 4.965617034948106e-09 0.0005725456098137862 1.1950194348954896e-08 7.858469146747844e-21 2.154101043461833 2.1528327538175525 5.725456098137861e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004794689981946172 4.193526125856635e-05 0.10650489030023029 0.10061569225920211 1.7135444806552875 0.00043045338397079946</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="2.1053744905185034" sigma-channel="1.6680501821399398" sigma-noise="0.3442280965642381" total="2.708041014816314">
        <stand>2.724956299781541e-06 1.6537116836451732e-05 2.0949249863337576 3.979802686680845e-05 4.573033602893985e-24 0.0016213341006399197 0.0011442848633708114 0.20949249863337574</stand>
        <channel-parameters>0.09188934965130242 1.659300562085087 0.14376408249414876 1.691726393551965e-05 9.483357585581735e-05 0.0008475912749137699 0.0007504104922508993</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="3.045829897035674" sigma-channel="1.7823849261650664" sigma-noise="0.3302689828720116" total="3.5444397847535947">
        <stand>1.923294123188617e-06 3.246734788506462e-09 0.00047080185984657835 7.813552968174305e-09 9.580873343295317e-21 2.152891185439931 2.154562387459867 4.7080185984657826e-05</stand>
        <channel-parameters>0.09016159273176705 0.0003186853109652311 2.735088110275552e-05 0.10093405933017664 0.10669211269718763 1.7740337878397425 0.00019561809921043308</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="2.1055205548529803" sigma-channel="1.6681173596403565" sigma-noise="0.3000860077708409" total="2.7029398706781764">
        <stand>1.4252331589773036e-06 1.6538266864995742e-05 2.0950706086991646 3.980079451169751e-05 6.833268602025496e-24 0.0007279429058781011 0.0014869964486168366 0.2095070608699165</stand>
        <channel-parameters>0.09182989101320144 1.6593793370879764 0.143672124292475 7.660706099720102e-05 2.655697420437107e-05 0.001101414284334145 0.0003366146657124981</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="3.045090680192399" sigma-channel="1.7219319449832382" sigma-noise="0.29901595181361873" total="3.5109880964177833">
        <stand>2.5459939940655602e-06 4.96561703494773e-09 0.000688581627630366 1.195019434895547e-08 9.042622031874231e-21 2.1538421417516287 2.1525660965732913 6.885816276303662e-05</stand>
        <channel-parameters>0.0898612780483777 0.00047919117459904455 4.193526125856635e-05 0.10650489030023029 0.10061569225920211 1.713332235162311 0.000430401647717474</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="2.1053744208404868" sigma-channel="1.667865484535886" sigma-noise="0.3442280965642381" total="2.707927197858129">
        <stand>2.724956299781541e-06 1.6537116836451722e-05 2.0949248982314557 3.9798026866808455e-05 6.78070499739453e-24 0.0016495443573956983 0.0011386595924346985 0.20949248982314553</stand>
        <channel-parameters>0.09188934965130242 1.6591148866141525 0.14376408249414876 1.691726393551965e-05 9.483357585581735e-05 0.0008434245409849209 0.0007634671920700618</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="3.0454511011096765" sigma-channel="1.7821633172836209" sigma-noise="0.3302689828720116" total="3.54400283574503">
        <stand>1.923294123188617e-06 3.2467347885060734e-09 0.0003548311892875086 7.813552968172727e-09 9.903824130147969e-21 2.1526259231297407 2.1542919758361565 3.548311892875086e-05</stand>
        <channel-parameters>0.09016159273176705 0.00032193339294947715 2.735088110275552e-05 0.10093405933017664 0.10669211269718763 1.7738111350356842 0.00019559399668761982</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="2.105520626335243" sigma-channel="1.6679151847326277" sigma-noise="0.3000860077708409" total="2.70281515894903">
        <stand>1.4252331589773036e-06 1.6538266864995742e-05 2.09507064802993 3.980079451169753e-05 7.674286276120941e-24 0.0007322476844111185 0.001529522120613157 0.20950706480299305</stand>
        <channel-parameters>0.09182989101320144 1.6591760758160354 0.143672124292475 7.660706099720102e-05 2.655697420437107e-05 0.0011329129356128507 0.00033860527730463934</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="6.090738760134821" sigma-channel="3.4312905584432936" sigma-noise="0.29901595181361873" total="6.997161144357742">
        <stand>2.545993994065562e-06 4.965617034947912e-09 0.001203149011628944 1.19501943489554e-08 9.257922556442665e-21 4.308072636068563 4.305532179012975 0.00012031490116289442</stand>
        <channel-parameters>0.08986127804837764 0.000958799084591448 4.193526125856635e-05 0.10650489030023032 0.10061569225920221 3.426982838564087 0.0008608808998149364</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="4.210748945429655" sigma-channel="3.3228924386890695" sigma-noise="0.3442280965642381" total="5.37498965794337">
        <stand>2.7249562997815405e-06 1.653711683645173e-05 4.189849928586158 3.979802686680845e-05 3.364070696381783e-24 0.0032567733296577296 0.002285757091273566 0.4189849928586158</stand>
        <channel-parameters>0.09188934965130245 3.3185082864347057 0.1437640824941487 1.691726393551965e-05 9.483357585581738e-05 0.001693099182863115 0.0015073493344113795</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="6.09147039526537" sigma-channel="3.552139371273897" sigma-noise="0.3302689828720116" total="7.059233902513492">
        <stand>1.9232941231886154e-06 3.2467347885062674e-09 0.0008835786237249286 7.813552968173875e-09 8.181419933600494e-21 4.3056497397247675 4.308989569107878 8.83578623724928e-05</stand>
        <channel-parameters>0.090161592731767 0.0006389946629225852 2.7350881102755536e-05 0.10093405933017659 0.10669211269718763 3.547956249277455 0.00039122414715945955</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="4.211041144635531" sigma-channel="3.323035414204971" sigma-noise="0.3000860077708409" total="5.372660746588562">
        <stand>1.4252331589773036e-06 1.6538266864995742e-05 4.1901412370771975 3.980079451169751e-05 6.728141392763565e-24 0.001458038201022711 0.002995255733231833 0.4190141237077198</stand>
        <channel-parameters>0.09182989101320144 3.3186570435399836 0.14367212429247495 7.660706099720104e-05 2.6556974204371065e-05 0.002218577894307643 0.0006742246372210667</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="6.090367159728799" sigma-channel="3.4310785793339833" sigma-noise="0.29901595181361873" total="6.996733730627923">
        <stand>2.545993994065562e-06 4.965617034948009e-09 0.0013191054632593598 1.1950194348956405e-08 7.966119409032062e-21 4.307813734358359 4.305265521768713 0.000131910546325936</stand>
        <channel-parameters>0.08986127804837764 0.0009585212609958755 4.193526125856635e-05 0.10650489030023032 0.10061569225920221 3.4267705930711108 0.0008608291635616108</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="4.210748875812352" sigma-channel="3.322707012036282" sigma-noise="0.3442280965642381" total="5.374874972076495">
        <stand>2.7249562997815405e-06 1.6537116836451735e-05 4.189849840544269 3.9798026866808455e-05 7.35890464833515e-24 0.0032849835864135063 0.0022801318203374537 0.41898498405442686</stand>
        <channel-parameters>0.09188934965130245 3.3183226109637722 0.1437640824941487 1.691726393551965e-05 9.483357585581738e-05 0.0016889324489342663 0.0015204060342305429</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="6.091091599350206" sigma-channel="3.551916981273061" sigma-noise="0.3302689828720116" total="7.058795131931362">
        <stand>1.9232941231886154e-06 3.2467347885063646e-09 0.0007676874745432457 7.813552968171722e-09 9.257922556442665e-21 4.3053844774145755 4.308719157484168 7.676874745432456e-05</stand>
        <channel-parameters>0.090161592731767 0.0006422427449068312 2.7350881102755536e-05 0.10093405933017659 0.10669211269718763 3.5477335964733965 0.0003912000446366463</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="4.21104121609069" sigma-channel="3.32283244234745" sigma-noise="0.3000860077708409" total="5.372535265178919">
        <stand>1.4252331589773036e-06 1.6538266864995742e-05 4.190141276380993 3.980079451169753e-05 5.676869300144258e-24 0.0014623429795557286 0.003037781405228154 0.41901412763809937</stand>
        <channel-parameters>0.09182989101320144 3.3184537822680418 0.14367212429247495 7.660706099720104e-05 2.6556974204371065e-05 0.002250076545586349 0.0006762152488132082</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="0.2539588711657804" sigma-channel="0.22351772894970842" sigma-noise="0.29901595181361873" total="0.45151503057776177">
        <stand>2.5459939940655615e-06 4.965617034947238e-09 0.00011057814367271278 1.195019434896358e-08 1.0477958862330458e-20 0.17962708357232968 0.1795249473884156 1.1057814367271278e-05</stand>
        <channel-parameters>0.08986127804837765 5.8902924446474896e-05 4.1935261258566367e-05 0.10650489030023032 0.10061569225920215 0.14289265257222153 3.5894827780361494e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="0.17544782345679902" sigma-channel="0.2196609412410599" sigma-noise="0.3442280965642381" total="0.44443880380416256">
        <stand>2.7249562997815414e-06 1.653711683645173e-05 0.17457703446240275 3.979802686680845e-05 3.40787370024092e-24 0.00012218147404023048 9.793532112658828e-05 0.017457703446240275</stand>
        <channel-parameters>0.09188934965130247 0.1383443073360813 0.14376408249414874 1.691726393551965e-05 9.483357585579193e-05 7.25423592935135e-05 5.654988693711087e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="0.2539927636685171" sigma-channel="0.22712489016481735" sigma-noise="0.3302689828720116" total="0.47452675454147436">
        <stand>1.923294123188616e-06 3.246734788510793e-09 2.3597117354919915e-05 7.8135529681754e-09 5.902822715251234e-21 0.17952917734549803 0.17967080428252266 2.359711735491992e-06</stand>
        <channel-parameters>0.090161592731767 1.3651473734814867e-05 2.7350881102779643e-05 0.10093405933017659 0.1066921126971876 0.14793819818850518 1.631255525715883e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="0.17546005956151178" sigma-channel="0.21958038984043546" sigma-noise="0.3000860077708409" total="0.41116102948072314">
        <stand>1.4252331589773042e-06 1.6538266864995742e-05 0.17458923870022433 3.980079451169753e-05 3.9247491457787466e-24 5.8688885328906694e-05 0.0001044254377197253 0.017458923870022434</stand>
        <channel-parameters>0.09182989101320146 0.13835145870997803 0.14367212429247497 7.660706099720104e-05 2.65569742043456e-05 7.734764185841566e-05 2.71388584963245e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="0.25358722224668584" sigma-channel="0.2233820953593435" sigma-noise="0.29901595181361873" total="0.45123893809480276">
        <stand>2.5459939940655615e-06 4.965617034947238e-09 5.484207219033413e-06 1.195019434896511e-08 5.884881004870531e-21 0.17936818186212544 0.17925829014415479 5.484207219033423e-07</stand>
        <channel-parameters>0.08986127804837765 2.098542328633022e-05 4.1935261258566367e-05 0.10650489030023032 0.10061569225920215 0.14268040707924506 3.584309152703596e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="0.1754479308822278" sigma-channel="0.21956398955461195" sigma-noise="0.3442280965642381" total="0.44439093647849204">
        <stand>2.7249562997815414e-06 1.653711683645173e-05 0.17457712258469846 3.979802686680845e-05 1.1651599026530653e-24 0.00015039173079600882 9.231005019047533e-05 0.017457712258469843</stand>
        <channel-parameters>0.09188934965130247 0.13819031338885526 0.14376408249414874 1.691726393551965e-05 9.483357585579193e-05 6.837562536466464e-05 6.960658675627376e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="0.25361399950857405" sigma-channel="0.22697993080653528" sigma-noise="0.3302689828720116" total="0.47425473195634815">
        <stand>1.923294123188616e-06 3.246734788509758e-09 9.239987144948765e-05 7.813552968170807e-09 1.3097448577913073e-21 0.179263915035308 0.1794003926588126 9.239987144948765e-06</stand>
        <channel-parameters>0.090161592731767 3.9733418258124547e-05 2.7350881102779643e-05 0.10093405933017659 0.1066921126971876 0.147715545384447 1.6288452734345565e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="0.1754600519809703" sigma-channel="0.21948174708174778" sigma-noise="0.3000860077708409" total="0.41110835457706557">
        <stand>1.4252331589773042e-06 1.6538266864995742e-05 0.17458919936053358 3.980079451169753e-05 6.167462943366601e-24 6.299366386192385e-05 0.0001469511097160453 0.01745891993605336</stand>
        <channel-parameters>0.09182989101320146 0.13819482569868968 0.14367212429247497 7.660706099720104e-05 2.65569742043456e-05 0.00010884629313712123 2.912947008846571e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="1.0152779860859045" sigma-channel="0.5965492744302912" sigma-noise="0.29901595181361873" total="1.2149366095780312">
        <stand>2.545993994065561e-06 4.965617034946453e-09 0.0002682176673039869 1.1950194348962242e-08 5.167212589642418e-21 0.7181199817240123 0.7176998036872712 2.6821766730398684e-05</stand>
        <channel-parameters>0.08986127804837767 0.00017873544604568264 4.1935261258566367e-05 0.10650489030023032 0.10061569225920215 0.5712522420494214 0.0001435017067414577</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="0.7017914328268111" sigma-channel="0.5788632613809885" sigma-noise="0.3442280965642381" total="0.9726699712800748">
        <stand>2.724956299781541e-06 1.653711683645173e-05 0.698308270034103 3.979802686680845e-05 1.7521201543655115e-25 0.0005310412812945893 0.0003833033781021837 0.06983082700341031</stand>
        <channel-parameters>0.09188934965130247 0.5531462384234861 0.14376408249414874 1.691726393551965e-05 9.483357585579193e-05 0.0002839193362807807 0.0002457845974771878</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="1.0154028832677104" sigma-channel="0.6160164209281003" sigma-noise="0.3302689828720116" total="1.2327192897203967">
        <stand>1.923294123188616e-06 3.2467347885098085e-09 7.960839405841987e-05 7.813552968171603e-09 5.238979431165229e-21 0.7177188159167072 0.7182775996945254 7.960839405841984e-06</stand>
        <channel-parameters>0.09016159273176702 9.372881172422402e-05 2.7350881102779636e-05 0.10093405933017659 0.10669211269718762 0.5914188135479332 6.521406724441543e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="0.7018402021213721" sigma-channel="0.5788545436961318" sigma-noise="0.3000860077708409" total="0.9579686133330604">
        <stand>1.4252331589773042e-06 1.6538266864995742e-05 0.6983568957908931 3.980079451169751e-05 2.242713797587855e-24 0.00024121270911515237 0.0004814902588733813 0.06983568957908931</stand>
        <channel-parameters>0.09182989101320146 0.5531708853229796 0.14367212429247497 7.660706099720103e-05 2.65569742043456e-05 0.0003566385443517211 0.00011154135137350985</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="1.0149063371581601" sigma-channel="0.5963460222995447" sigma-noise="0.29901595181361873" total="1.2145262413613327">
        <stand>2.545993994065561e-06 4.9656170349469705e-09 0.00015215807851073047 1.1950194348965302e-08 9.760290447102345e-21 0.7178610800138081 0.7174331464430106 1.521580785107304e-05</stand>
        <channel-parameters>0.08986127804837767 0.00014081794488553793 4.1935261258566367e-05 0.10650489030023032 0.10061569225920215 0.5710399965564451 0.00014344997048813213</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="0.7017915402501358" sigma-channel="0.5787161143302927" sigma-noise="0.3442280965642381" total="0.9725824846337964">
        <stand>2.724956299781541e-06 1.653711683645173e-05 0.6983083581543016 3.979802686680845e-05 4.660639610612261e-24 0.0005592515380503679 0.00037767810716607083 0.06983083581543016</stand>
        <channel-parameters>0.09188934965130247 0.5529922444762603 0.14376408249414874 1.691726393551965e-05 9.483357585579193e-05 0.0002797526023519319 0.0002588412972963508</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="1.0150241190979985" sigma-channel="0.615802666346374" sigma-noise="0.3302689828720116" total="1.2323004857896">
        <stand>1.923294123188616e-06 3.2467347885098085e-09 0.00019560262231985094 7.813552968173134e-09 5.238979431165229e-21 0.7174535536065171 0.7180071880708156 1.9560262231985088e-05</stand>
        <channel-parameters>0.09016159273176702 0.00011981075624753368 2.7350881102779636e-05 0.10093405933017659 0.10669211269718762 0.5911961607438754 6.518996472160217e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="0.7018401945417715" sigma-channel="0.5787048829550099" sigma-noise="0.3000860077708409" total="0.9578781823855497">
        <stand>1.4252331589773042e-06 1.6538266864995742e-05 0.6983568564521387 3.980079451169753e-05 4.48542759517571e-24 0.0002455174876481696 0.0005240159308697012 0.06983568564521386</stand>
        <channel-parameters>0.09182989101320146 0.5530142523116913 0.14367212429247497 7.660706099720103e-05 2.65569742043456e-05 0.0003881371956304266 0.00011353196296565103</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="3.0454623048472644" sigma-channel="1.72214313603829" sigma-noise="0.29901595181361873" total="3.511413984520824">
        <stand>2.5459939940655602e-06 4.965617034946517e-09 0.0006885816276303659 1.1950194348968748e-08 9.042622031874231e-21 2.1541010434618335 2.1528327538175525 6.885816276303657e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004982888369769031 4.193526125856635e-05 0.10650489030023029 0.10061569225920211 1.7135444806552875 0.0004304533839710476</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="2.1053744019768255" sigma-channel="1.668034424470286" sigma-noise="0.3442280965642381" total="2.7080312398828474">
        <stand>2.724956299781541e-06 1.6537116836451735e-05 2.0949248982314557 3.9798026866808434e-05 8.25248592706156e-24 0.0016213341006395465 0.0011442848633704385 0.20949248982314553</stand>
        <channel-parameters>0.09188934965130242 1.6592847213232327 0.14376408249414876 1.691726393551965e-05 9.483357585579188e-05 0.0008475912749134935 0.0007504104922507266</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="3.0458298811604108" sigma-channel="1.7823849241603171" sigma-noise="0.3302689828720116" total="3.544439770103441">
        <stand>1.9232941231886167e-06 3.246734788510633e-09 0.0003548311892878713 7.813552968169497e-09 9.903824130147969e-21 2.1528911854399317 2.154562387459867 3.5483118928787126e-05</stand>
        <channel-parameters>0.09016159273176705 0.00030726837969598166 2.7350881102779636e-05 0.10093405933017664 0.10669211269718763 1.7740337878397425 0.00019561809921043308</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="2.105520594379898" sigma-channel="1.668094167637071" sigma-noise="0.3000860077708409" total="2.702925588602567">
        <stand>1.4252331589773038e-06 1.6538266864995742e-05 2.09507064802993 3.980079451169751e-05 5.8871237186681195e-24 0.0007279429058784745 0.0014869964486164634 0.20950706480299305</stand>
        <channel-parameters>0.09182989101320144 1.6593560229576505 0.143672124292475 7.660706099720102e-05 2.6556974204345586e-05 0.0011014142843338685 0.0003366146657126706</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="3.0450906559239024" sigma-channel="1.7219319398487685" sigma-noise="0.29901595181361873" total="3.5109880728514886">
        <stand>2.5459939940655602e-06 4.965617034946481e-09 0.0005725456098137862 1.1950194348968677e-08 7.858469146747844e-21 2.1538421417516287 2.1525660965732913 5.7254560981378596e-05</stand>
        <channel-parameters>0.0898612780483777 0.00046037133581675835 4.193526125856635e-05 0.10650489030023029 0.10061569225920211 1.713332235162311 0.000430401647717722</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="2.105374509382164" sigma-channel="1.6678812421886244" sigma-noise="0.3442280965642381" total="2.7079369721736684">
        <stand>2.724956299781541e-06 1.6537116836451725e-05 2.0949249863337576 3.979802686680845e-05 7.201213834442253e-24 0.0016495443573953249 0.0011386595924343253 0.20949249863337574</stand>
        <channel-parameters>0.09188934965130242 1.659130727376006 0.14376408249414876 1.691726393551965e-05 9.483357585579188e-05 0.0008434245409846445 0.0007634671920698892</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="3.0454511169869156" sigma-channel="1.7821633193825668" sigma-noise="0.3302689828720116" total="3.5440028504442336">
        <stand>1.9232941231886167e-06 3.2467347885105604e-09 0.000470801859846941 7.813552968170359e-09 9.580873343295317e-21 2.1526259231297407 2.1542919758361565 4.7080185984694107e-05</stand>
        <channel-parameters>0.09016159273176705 0.0003333503242192914 2.7350881102779636e-05 0.10093405933017664 0.10669211269718763 1.7738111350356842 0.00019559399668761976</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="2.1055205868083258" sigma-channel="1.6679383767093305" sigma-noise="0.3000860077708409" total="2.702829440055971">
        <stand>1.4252331589773038e-06 1.653826686499574e-05 2.0950706086991646 3.980079451169751e-05 6.833268602025496e-24 0.0007322476844114919 0.0015295221206127834 0.2095070608699165</stand>
        <channel-parameters>0.09182989101320144 1.659199389946362 0.143672124292475 7.660706099720102e-05 2.6556974204345586e-05 0.001132912935612574 0.00033860527730481183</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="6.090738784384457" sigma-channel="3.4312905637536972" sigma-noise="0.29901595181361873" total="6.997161168070178">
        <stand>2.545993994065562e-06 4.965617034946602e-09 0.0013191054632593598 1.1950194348968748e-08 7.966119409032062e-21 4.308072636068563 4.305532179012975 0.00013191054632593596</stand>
        <channel-parameters>0.08986127804837764 0.0009776189233737338 4.193526125856635e-05 0.10650489030023033 0.1006156922592022 3.426982838564087 0.0008608808998154325</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="4.21074885694869" sigma-channel="3.3228766188272716" sigma-noise="0.3442280965642381" total="5.374979808586066">
        <stand>2.7249562997815405e-06 1.653711683645173e-05 4.189849840544269 3.9798026866808455e-05 7.253777439073218e-24 0.0032567733296569824 0.00228575709127282 0.41898498405442686</stand>
        <channel-parameters>0.09188934965130245 3.3184924456728506 0.1437640824941487 1.691726393551965e-05 9.48335758557919e-05 0.001693099182862562 0.001507349334411034</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="6.091470379400498" sigma-channel="3.5521393692384517" sigma-noise="0.3302689828720116" total="7.059233887799349">
        <stand>1.923294123188615e-06 3.2467347885105604e-09 0.0007676874745439709 7.813552968169856e-09 9.257922556442665e-21 4.3056497397247675 4.308989569107878 7.676874745439708e-05</stand>
        <channel-parameters>0.090161592731767 0.0006275777316536183 2.7350881102779646e-05 0.10093405933017659 0.10669211269718763 3.547956249277455 0.0003912241471594594</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="4.211041184135345" sigma-channel="3.32301213079313" sigma-noise="0.3000860077708409" total="5.372646376595258">
        <stand>1.4252331589773038e-06 1.6538266864995742e-05 4.190141276380993 3.980079451169751e-05 6.728141392763565e-24 0.0014580382010234575 0.002995255733231087 0.41901412763809937</stand>
        <channel-parameters>0.09182989101320144 3.3186337294096555 0.14367212429247495 7.660706099720104e-05 2.6556974204345606e-05 0.00221857789430709 0.0006742246372214119</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="6.090367135477684" sigma-channel="3.4310785741280045" sigma-noise="0.29901595181361873" total="6.996733706965409">
        <stand>2.545993994065562e-06 4.965617034946675e-09 0.001203149011628944 1.1950194348968748e-08 9.257922556442665e-21 4.307813734358359 4.305265521768713 0.0001203149011628944</stand>
        <channel-parameters>0.08986127804837764 0.0009397014222135891 4.193526125856635e-05 0.10650489030023033 0.1006156922592022 3.4267705930711108 0.0008608291635621066</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="4.210748964293316" sigma-channel="3.322722831895926" sigma-noise="0.3442280965642381" total="5.3748848211253755">
        <stand>2.7249562997815405e-06 1.653711683645173e-05 4.189849928586158 3.9798026866808455e-05 3.784579533429505e-24 0.003284983586412761 0.002280131820336707 0.4189849928586158</stand>
        <channel-parameters>0.09188934965130245 3.3183384517256274 0.1437640824941487 1.691726393551965e-05 9.48335758557919e-05 0.0016889324489337133 0.001520406034230197</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="6.091091615216065" sigma-channel="3.5519169833557713" sigma-noise="0.3302689828720116" total="7.058795146670141">
        <stand>1.923294123188615e-06 3.2467347885107304e-09 0.0008835786237256538 7.813552968168564e-09 8.181419933600494e-21 4.3053844774145755 4.308719157484168 8.835786237256535e-05</stand>
        <channel-parameters>0.090161592731767 0.0006536596761769278 2.7350881102779646e-05 0.10093405933017659 0.10669211269718763 3.5477335964733965 0.0003912000446366462</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="4.211041176590877" sigma-channel="3.3228557257558125" sigma-noise="0.3000860077708409" total="5.372549634688535">
        <stand>1.4252331589773038e-06 1.6538266864995742e-05 4.1901412370771975 3.980079451169751e-05 6.5178869742397045e-24 0.0014623429795564747 0.0030377814052274074 0.4190141237077198</stand>
        <channel-parameters>0.09182989101320144 3.3184770963983676 0.14367212429247495 7.660706099720104e-05 2.6556974204345606e-05 0.002250076545585796 0.0006762152488135532</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="0.25395884720496453" sigma-channel="0.20928062606505443" sigma-noise="0.29901595181361873" total="0.4446391975060903">
        <stand>3.913922918016061e-07 4.8823001401336635e-09 3.050329767597468e-05 1.1749684910039372e-08 2.764666011272955e-21 0.2539588365692638 6.679933710274911e-05 3.0503297675978904e-06</stand>
        <channel-parameters>0.08986127804837765 2.8427482041587704e-05 4.1231639588450275e-05 0.10644088563215683 0.10067619445511417 5.3168847046233776e-05 0.1194067316129008</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="0.17965324841327307" sigma-channel="0.23392483238950143" sigma-noise="0.3442280965642381" total="0.4533090549924367">
        <stand>1.1344877916480742e-06 1.0657178508692677e-08 0.00011231593975381778 2.5647437870092475e-08 4.413660753652899e-21 1.7144619142922353e-05 0.17965321213158528 1.1231593975381778e-05</stand>
        <channel-parameters>0.09188934965130247 7.683638074711227e-05 9.264731606064903e-05 2.028830260617148e-08 0.1471565766608363 0.1330721920627378 0.08314982734103091</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="0.17537274065411024" sigma-channel="0.2145097684612093" sigma-noise="0.3302689828720116" total="0.43110049869737865">
        <stand>1.9714879126733915e-06 1.6530036326344503e-05 0.17450236351810336 3.9780986996178955e-05 1.2571462107572546e-24 0.00010014536756881131 2.556648273828723e-05 0.01745023635181033</stand>
        <channel-parameters>0.090161592731767 0.13599441984796087 0.13925099758270634 5.89119452310114e-05 2.0393485595916463e-05 2.1051051702158216e-05 3.277395215087753e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="0.1796723065522278" sigma-channel="0.2338281193120681" sigma-noise="0.3000860077708409" total="0.42072477842724887">
        <stand>1.8975497419567366e-06 2.986423108360865e-09 3.1390256337003845e-05 7.187090003514377e-09 8.647904403498768e-21 0.00011533924393634083 0.1796722667521454 3.139025633700384e-06</stand>
        <channel-parameters>0.09182989101320146 5.953476541445911e-06 2.594381597037213e-05 1.5662239478955427e-08 0.14706767759176836 0.1330827664609307 0.08308390498686029</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="0.25358724912421776" sigma-channel="0.20918097760847423" sigma-noise="0.29901595181361873" total="0.4443801455405377">
        <stand>3.913922918016061e-07 4.882300140133404e-09 0.00013358518218331076 1.1749684910036308e-08 2.764666011272955e-21 0.25358721026864833 4.102375153006348e-05 1.335851821833065e-05</stand>
        <channel-parameters>0.08986127804837765 5.012043830462594e-05 4.1231639588450275e-05 0.10644088563215683 0.10067619445511417 3.2652802632002126e-05 0.1192319946923449</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="0.17943271848945053" sigma-channel="0.2337956760030501" sigma-noise="0.3442280965642381" total="0.4531550518823287">
        <stand>1.1344877916480742e-06 1.0657178508693711e-08 0.00011233476039137722 2.5647437870089414e-08 4.413660753652899e-21 4.106995021888387e-05 0.17943267827014225 1.123347603913772e-05</stand>
        <channel-parameters>0.09188934965130247 0.00010137357241735532 9.264731606064903e-05 2.028830260617148e-08 0.1471565766608363 0.13290883887790975 0.08304775235878649</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="0.1753726786118511" sigma-channel="0.21438847840024422" sigma-noise="0.3302689828720116" total="0.43104013400329755">
        <stand>1.9714879126733915e-06 1.6530036326344503e-05 0.1745022999417293 3.9780986996178955e-05 3.014084695547271e-23 9.65042530603964e-05 4.4932907449245e-05 0.01745022999417293</stand>
        <channel-parameters>0.090161592731767 0.13580302016600432 0.13925099758270634 5.89119452310114e-05 2.0393485595916463e-05 3.699707024720418e-05 3.158419138420996e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="0.1794386594727446" sigma-channel="0.23369127319761948" sigma-noise="0.3000860077708409" total="0.4205489932718198">
        <stand>1.8975497419567366e-06 2.986423108360865e-09 3.1304972785309164e-05 7.1870900035113145e-09 8.647904403498768e-21 0.0001484533730716563 0.17943859529535314 3.1304972785309143e-06</stand>
        <channel-parameters>0.09182989101320146 4.398429632382554e-05 2.594381597037213e-05 1.5662239478955427e-08 0.14706767759176836 0.1329096866391251 0.08297585843352902</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="1.0152779402101597" sigma-channel="0.5073634162309619" sigma-noise="0.29901595181361873" total="1.1737195028821585">
        <stand>3.913922918016061e-07 4.88230014013439e-09 0.0001241214816068374 1.1749684910040292e-08 1.105866404509182e-20 1.0152779068261322 0.00022853397005196798 1.2412148160682054e-05</stand>
        <channel-parameters>0.08986127804837767 0.00014624936256094024 4.123163958845028e-05 0.1064408856321568 0.10067619445511417 0.00018190132156358763 0.4773648210707694</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="0.718282197255131" sigma-channel="0.650914626609154" sigma-noise="0.3442280965642381" total="1.0286457837815852">
        <stand>1.1344877916480742e-06 1.065717850869386e-08 0.00044929199019556095 2.5647437870092805e-08 8.46848729969174e-21 0.00010446647318563172 0.7182820477341764 4.4929199019556094e-05</stand>
        <channel-parameters>0.09188934965130247 0.0003441513104938136 9.264731606064903e-05 2.0288302606171482e-08 0.1471565766608363 0.532043738473709 0.33244619689075694</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="0.7014908486318319" sigma-channel="0.5684359524769889" sigma-noise="0.3302689828720116" total="0.9613981713265021">
        <stand>1.9714879126733915e-06 1.6530036326344506e-05 0.6980093587070959 3.978098699617897e-05 1.3177695680983014e-22 0.00039511979851262796 0.0001313155680195856 0.06980093587070958</stand>
        <channel-parameters>0.09016159273176702 0.5436905798689088 0.13925099758270634 5.8911945231011395e-05 2.0393485595916463e-05 0.00010812323462620182 0.00012931116745350905</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="0.7183387526601462" sigma-channel="0.6507694899512951" sigma-noise="0.3000860077708409" total="1.01467389080662">
        <stand>1.8975497419567366e-06 2.9864231083611655e-09 0.00012543309900566734 7.18709000351263e-09 1.162622832669544e-20 0.0005110281694483365 0.7183385598233936 1.2543309900566733e-05</stand>
        <channel-parameters>0.09182989101320146 8.086013583935311e-05 2.594381597037213e-05 1.5662239478955424e-08 0.14706767759176836 0.5320714461110146 0.3321735501174442</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="1.0149063421097597" sigma-channel="0.5071990141135683" sigma-noise="0.29901595181361873" total="1.1733270058305965">
        <stand>3.913922918016061e-07 4.882300140133614e-09 0.00028820605642250686 1.1749684910038761e-08 7.313647384747887e-21 1.0149062805255165 0.0002027583844792824 2.882060564224899e-05</stand>
        <channel-parameters>0.08986127804837767 0.00016794231882391312 4.123163958845028e-05 0.1064408856321568 0.10067619445511417 0.000161385277149356 0.4771900841502134</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="0.7180616673308439" sigma-channel="0.6507289871911363" sigma-noise="0.3442280965642381" total="1.0283743264614262">
        <stand>1.1344877916480742e-06 1.065717850869386e-08 0.00044931081038521924 2.5647437870089745e-08 8.46848729969174e-21 0.00012839180426159317 0.7180615138727335 4.493108103852192e-05</stand>
        <channel-parameters>0.09188934965130247 0.0003686885021640567 9.264731606064903e-05 2.0288302606171482e-08 0.1471565766608363 0.531880385288881 0.33234412190851254</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="0.7014907865910914" sigma-channel="0.5682528906133104" sigma-noise="0.3302689828720116" total="0.9612899002953709">
        <stand>1.9714879126733915e-06 1.6530036326344506e-05 0.6980092951322349 3.9780986996178955e-05 9.249442294895536e-23 0.0003914786840042037 0.0001506819927305433 0.06980092951322348</stand>
        <channel-parameters>0.09016159273176702 0.5434991801869521 0.13925099758270634 5.8911945231011395e-05 2.0393485595916463e-05 0.00012406925317124778 0.00012812140668684149</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="0.71810510557971" sigma-channel="0.650572836969306" sigma-noise="0.3000860077708409" total="1.0143823593309274">
        <stand>1.8975497419567366e-06 2.9864231083611655e-09 0.00012534781748358494 7.18709000351263e-09 4.736611540505549e-21 0.000544142298583652 0.718104888366601 1.2534781748358486e-05</stand>
        <channel-parameters>0.09182989101320146 0.00011889095562173274 2.594381597037213e-05 1.5662239478955424e-08 0.14706767759176836 0.5318983662892088 0.33206550356411296</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="3.045462213378788" sigma-channel="1.442197975185242" sigma-noise="0.29901595181361873" total="3.3829256025200203">
        <stand>3.913922918016062e-07 4.8823001401345395e-09 0.0005364656819116824 1.1749684910034741e-08 2.94739900247212e-21 3.045462094177781 0.0006598263245832181 5.364656819116873e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004604410439458229 4.123163958845028e-05 0.1064408856321569 0.10067619445511419 0.0005251879202765311 1.4319197262917525</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="2.15462606157224" sigma-channel="1.8898925688949417" sigma-noise="0.3442280965642381" total="2.8866243901198616">
        <stand>1.134487791648074e-06 1.0657178508693187e-08 0.0013478947926874724 2.564743787009189e-08 1.3994534096948215e-20 0.00033732475063285645 2.154625609341087 0.00013478947926874723</stand>
        <channel-parameters>0.09188934965130242 0.001056991123151684 9.264731606064898e-05 2.0288302606171482e-08 0.14715657666083629 1.5959678622362992 0.9972365156900261</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="2.1044724801290733" sigma-channel="1.6392958566277358" sigma-noise="0.3302689828720116" total="2.6879681780528557">
        <stand>1.9714879126733906e-06 1.653003632634451e-05 2.09402801253997 3.9780986996178955e-05 1.0213108379796567e-22 0.0011817182810294725 0.00041331312876971446 0.20940280125399705</stand>
        <channel-parameters>0.09016159273176705 1.6308803399247689 0.13925099758270634 5.8911945231011374e-05 2.0393485595916463e-05 0.0003403157224236514 0.0003867437415938512</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="2.154782610379137" sigma-channel="1.8895098533670356" sigma-noise="0.3000860077708409" total="2.881559854666095">
        <stand>1.8975497419567357e-06 2.986423108361024e-09 0.0003762140068348476 7.187090003515719e-09 1.4425135146085083e-20 0.0015661986374803248 2.1547820080133873 3.7621400683484755e-05</stand>
        <channel-parameters>0.09182989101320144 0.0002806112273004389 2.5943815970372117e-05 1.566223947895542e-08 0.14706767759176836 1.5960412585112376 0.9964126037990013</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="3.0450906152704356" sigma-channel="1.4420244834929405" sigma-noise="0.29901595181361873" total="3.382517110916095">
        <stand>3.913922918016062e-07 4.8823001401342e-09 0.0007005169321763502 1.1749684910034812e-08 3.561184213747903e-22 3.0450904678771655 0.0006340507390105325 7.005169321763553e-05</stand>
        <channel-parameters>0.0898612780483777 0.00048213400020879983 4.123163958845028e-05 0.1064408856321569 0.10067619445511419 0.0005046718758622996 1.4317449893711964</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="2.1544055316479223" sigma-channel="1.8897007733700923" sigma-noise="0.3442280965642381" total="2.886334213173334">
        <stand>1.134487791648074e-06 1.065717850869333e-08 0.001347913609054868 2.5647437870092068e-08 1.3563933047811348e-20 0.0003612500817088181 2.1544050754796435 0.0001347913609054868</stand>
        <channel-parameters>0.09188934965130242 0.0010815283148219272 9.264731606064898e-05 2.0288302606171482e-08 0.14715657666083629 1.5958045090514712 0.9971344407077818</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="2.1044724181013086" sigma-channel="1.639105442740871" sigma-noise="0.3302689828720116" total="2.6878520070902767">
        <stand>1.9714879126733906e-06 1.6530036326344503e-05 2.0940279489780207 3.9780986996178955e-05 7.203842014673801e-23 0.0011780771665211528 0.00043267955348067226 0.20940279489780206</stand>
        <channel-parameters>0.09016159273176705 1.6306889402428126 0.13925099758270634 5.8911945231011374e-05 2.0393485595916463e-05 0.0003562617409686974 0.0003855539808272304</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="2.154548963298647" sigma-channel="1.8893066843219462" sigma-noise="0.3000860077708409" total="2.8812519144869477">
        <stand>1.8975497419567357e-06 2.9864231083612147e-09 0.00037612874263290904 7.18709000351511e-09 1.485573619522195e-20 0.0015993127666156406 2.154548336556595 3.761287426329089e-05</stand>
        <channel-parameters>0.09182989101320144 0.0003186420470828186 2.5943815970372117e-05 1.566223947895542e-08 0.14706767759176836 1.5958681786894324 0.9963045572456701</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="6.090738625998376" sigma-channel="2.868905428650442" sigma-noise="0.29901595181361873" total="6.739222945429804">
        <stand>3.913922918016062e-07 4.882300140134442e-09 0.0011550132341309667 1.1749684910035461e-08 7.3914940832063475e-22 6.090738375205253 0.0013067648563800938 0.00011550132341309764</stand>
        <channel-parameters>0.08986127804837764 0.0009317285660232542 4.12316395884503e-05 0.10644088563215678 0.10067619445511419 0.0010401178183459467 2.863752084123226</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="4.309141858131911" sigma-channel="3.7677253871317453" sigma-noise="0.3442280965642381" total="5.734365800051984">
        <stand>1.1344877916480744e-06 1.0657178508693213e-08 0.002695799000009858 2.564743787009223e-08 1.3779233572379782e-20 0.0006866121668036938 4.309140951751452 0.0002695799000009858</stand>
        <channel-parameters>0.09188934965130245 0.00212625084213849 9.264731606064903e-05 2.028830260617148e-08 0.14715657666083626 3.1918540478801845 1.9944219938889305</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="4.208944928525015" sigma-channel="3.2658811169991373" sigma-noise="0.3302689828720116" total="5.337628170149667">
        <stand>1.971487912673392e-06 1.6530036326344503e-05 4.188055993277174 3.9780986996178955e-05 3.9112578205901316e-22 0.0023616160048050166 0.0008363094698949077 0.4188055993277174</stand>
        <channel-parameters>0.090161592731767 3.2616649800085606 0.13925099758270634 5.891194523101141e-05 2.039348559591646e-05 0.0006886044541198256 0.0007728926028044782</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="4.309448397120359" sigma-channel="3.7669665885142556" sigma-noise="0.3000860077708409" total="5.731617082332508">
        <stand>1.8975497419567368e-06 2.9864231083610824e-09 0.0007523853523357883 7.187090003514236e-09 1.420983462151665e-20 0.003148954339528308 4.309447180298379 7.523853523357883e-05</stand>
        <channel-parameters>0.09182989101320144 0.0005802378644920675 2.5943815970372134e-05 1.5662239478955427e-08 0.14706767759176836 3.1919959771115733 1.9927711843213378</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="6.090367027866845" sigma-channel="2.8687310053871067" sigma-noise="0.29901595181361873" total="6.738812852041223">
        <stand>3.913922918016062e-07 4.8823001401342e-09 0.0013189519940450985 1.1749684910035173e-08 2.816357936127123e-22 6.090366748904639 0.0012809892708074084 0.00013189519940451082</stand>
        <channel-parameters>0.08986127804837764 0.0009534215222859633 4.12316395884503e-05 0.10644088563215678 0.10067619445511419 0.0010196017739317151 2.863577347202671</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="4.308921328207581" sigma-channel="3.767532982557613" sigma-noise="0.3442280965642381" total="5.734073662746746">
        <stand>1.1344877916480744e-06 1.065717850869302e-08 0.0026958178034748232 2.5647437870093e-08 1.2918031474106045e-20 0.0007105374978796552 4.308920417890008 0.00026958178034748234</stand>
        <channel-parameters>0.09188934965130245 0.002150788033808732 9.264731606064903e-05 2.028830260617148e-08 0.14715657666083626 3.191690694695356 1.9943199189066865</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="4.208944866541053" sigma-channel="3.265689967541822" sigma-noise="0.3302689828720116" total="5.337511166708029">
        <stand>1.971487912673392e-06 1.6530036326344503e-05 4.188055929758809 3.978098699617895e-05 4.1146789705119677e-22 0.0023579748902961806 0.0008556758946058657 0.41880559297588094</stand>
        <channel-parameters>0.090161592731767 3.2614735803266046 0.13925099758270634 5.891194523101141e-05 2.039348559591646e-05 0.0007045504726648718 0.0007717028420376803</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="4.309214750039875" sigma-channel="3.766762774835663" sigma-noise="0.3000860077708409" total="5.731307457806528">
        <stand>1.8975497419567368e-06 2.9864231083609943e-09 0.0007523001465997252 7.187090003514953e-09 1.420983462151665e-20 0.0031820684686636224 4.309213508841587 7.52300146599725e-05</stand>
        <channel-parameters>0.09182989101320144 0.0006182686842744474 2.5943815970372134e-05 1.5662239478955427e-08 0.14706767759176836 3.191822897289768 1.992663137768006</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="0.17535172404712598" sigma-channel="0.2127399444576923" sigma-noise="0.29901595181361873" total="0.40671494997499885">
        <stand>1.4734197083353993e-06 1.652806095079308e-05 0.1744814540649671 3.9776233081089334e-05 9.538542120365845e-23 7.222118825016045e-05 6.679933710273357e-05 0.017448145406496713</stand>
        <channel-parameters>0.08986127804837765 0.13304215956423282 0.13958155636873867 5.557909527094511e-07 5.996773588334917e-05 5.316884704622141e-05 3.3943710039947746e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="0.1796532807029882" sigma-channel="0.23418811277056872" sigma-noise="0.3442280965642381" total="0.4534449866242053">
        <stand>1.6787183763514489e-06 1.8957372570032736e-09 2.013888435040506e-05 4.562258526248211e-09 1.3599816468572752e-20 0.0001556460785155518 0.17965321213158528 2.0138884350405068e-06</stand>
        <channel-parameters>0.09188934965130247 1.41568723830859e-06 1.64804379202495e-05 0.14757476830563868 9.359543937163892e-09 0.1330721920627378 0.08314985730142346</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="0.2539927886293863" sigma-channel="0.19133568900882533" sigma-noise="0.3302689828720116" total="0.45847495418128037">
        <stand>2.4553472943968507e-07 6.403826679289446e-09 0.0001496571702362488 1.5411372414749548e-08 4.8425556757894534e-21 0.2539927428112567 2.5566482738271675e-05 1.4965717023624702e-05</stand>
        <channel-parameters>0.090161592731767 5.933119000326282e-05 5.394659974320159e-05 0.10089443473557609 0.10673400232473611 2.10510517021454e-05 0.0831167371719571</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="0.17967229270867519" sigma-channel="0.23409123676800048" sigma-noise="0.3000860077708409" total="0.42087106334197544">
        <stand>2.3323146640357392e-06 8.590315064892116e-09 9.052094256607831e-05 2.0673349116895968e-08 1.758287617308878e-21 3.2340626343685676e-05 0.1796722667521454 9.052094256607833e-06</stand>
        <channel-parameters>0.09182989101320146 7.446310187808318e-05 7.462624855370584e-05 0.14748563419599373 1.8236179013705156e-09 0.1330827664609307 0.08308388598973919</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="0.1753517671794853" sigma-channel="0.2126299948454818" sigma-noise="0.29901595181361873" total="0.4066574681472878">
        <stand>1.4734197083353993e-06 1.652806095079308e-05 0.17448150253581993 3.9776233081089334e-05 6.60899722226671e-23 7.77051789732436e-05 4.1023751530047954e-05 0.017448150253581988</stand>
        <channel-parameters>0.08986127804837765 0.13286628067456666 0.13958155636873867 5.557909527094511e-07 5.996773588334917e-05 3.265280263198977e-05 3.652733113747589e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="0.17943276150145376" sigma-channel="0.2340590967203771" sigma-noise="0.3442280965642381" total="0.4532910313714963">
        <stand>1.6787183763514489e-06 1.8957372570032736e-09 2.0244687458603103e-05 4.562258526245149e-09 1.1303277539842788e-20 0.0001716160751416392 0.17943267827014225 2.0244687458603105e-06</stand>
        <channel-parameters>0.09188934965130247 3.0284940419107503e-05 1.64804379202495e-05 0.14757476830563868 9.359543937163892e-09 0.13290883887790975 0.08304778923667919</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="0.25361396853642654" sigma-channel="0.19128187611954803" sigma-noise="0.3302689828720116" total="0.4582427328566409">
        <stand>2.4553472943968507e-07 6.4038266792891875e-09 1.445092089941987e-05 1.541137241475108e-08 2.4947781832952632e-22 0.2536139641400911 4.493290744922944e-05 1.44509208994216e-06</stand>
        <channel-parameters>0.090161592731767 4.596462806764271e-05 5.394659974320159e-05 0.10089443473557609 0.10673400232473611 3.6997070247191404e-05 0.08299278717606151</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="0.17943862817687015" sigma-channel="0.23395453839193828" sigma-noise="0.3000860077708409" total="0.4206953284456854">
        <stand>2.3323146640357392e-06 8.590315064892116e-09 9.049129373857663e-05 2.0673349116899035e-08 4.054826546038841e-21 5.936687929459562e-05 0.17943859529535314 9.049129373857665e-06</stand>
        <channel-parameters>0.09182989101320146 6.918071113377734e-05 7.462624855370584e-05 0.14748563419599373 1.8236179013705156e-09 0.1329096866391251 0.0829758380429856</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="0.7014069391693779" sigma-channel="0.5572080884321848" sigma-noise="0.29901595181361873" total="0.9443850314189701">
        <stand>1.4734197083353995e-06 1.652806095079308e-05 0.6979258889667243 3.9776233081089334e-05 1.7745472923413902e-22 0.0002971107390853061 0.0002285339700519058 0.06979258889667243</stand>
        <channel-parameters>0.08986127804837767 0.531904819922432 0.13958155636873867 5.557909527094511e-07 5.996773588334917e-05 0.00018190132156353813 0.00013965027180607467</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="0.7182823432975607" sigma-channel="0.6510092684026869" sigma-noise="0.3442280965642381" total="1.028705776548122">
        <stand>1.6787183763514489e-06 1.8957372570032935e-09 8.071424332288967e-05 4.562258526248285e-09 1.0765026228421704e-20 0.0006465393090013383 0.7182820477341764 8.071424332288966e-06</stand>
        <channel-parameters>0.09188934965130247 4.8966628724432704e-05 1.64804379202495e-05 0.1475747683056387 9.359543937163892e-09 0.532043738473709 0.33244632710857747</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="1.0154028735145444" sigma-channel="0.37431495766690775" sigma-noise="0.3302689828720116" total="1.1314735012902803">
        <stand>2.4553472943968507e-07 6.403826679288469e-09 0.00035246459148632555 1.541137241475413e-08 3.595166584141821e-21 1.0154028032382783 0.00013131556801952336 3.524645914863186e-05</stand>
        <channel-parameters>0.09016159273176702 0.00021727491710962934 5.394659974320159e-05 0.10089443473557609 0.10673400232473611 0.00010812323462615059 0.332281023693985</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="0.7183386720652137" sigma-channel="0.6508640949526135" sigma-noise="0.3000860077708409" total="1.0147345120487135">
        <stand>2.3323146640357396e-06 8.590315064891322e-09 0.0003620392966702636 2.0673349116894042e-08 9.329689397965476e-21 0.00016990188480110757 0.7183385598233936 3.620392966702635e-05</stand>
        <channel-parameters>0.09182989101320146 0.00028992882139587396 7.462624855370584e-05 0.14748563419599378 1.8236179013705153e-09 0.5320714461110146 0.33217347203882625</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="0.7014069823005795" sigma-channel="0.5570401931411771" sigma-noise="0.29901595181361873" total="0.9442860112454117">
        <stand>1.4734197083353995e-06 1.652806095079308e-05 0.6979259374364237 3.9776233081089334e-05 1.4998148521368782e-22 0.00030259472980830753 0.00020275838447922026 0.06979259374364236</stand>
        <channel-parameters>0.08986127804837767 0.5317289410327657 0.13958155636873867 5.557909527094511e-07 5.996773588334917e-05 0.00016138527714930652 0.00014223389290361928</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="0.7180618240958074" sigma-channel="0.6508236488667839" sigma-noise="0.3442280965642381" total="1.0284343380169254">
        <stand>1.6787183763514489e-06 1.8957372570027757e-09 8.082004391314279e-05 4.5622585262452235e-09 6.1719483709617775e-21 0.0006625093056274257 0.7180615138727335 8.082004391314282e-06</stand>
        <channel-parameters>0.09188934965130247 7.78358819052316e-05 1.64804379202495e-05 0.1475747683056387 9.359543937163892e-09 0.531880385288881 0.3323442590438332</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="1.0150240534036528" sigma-channel="0.3742049284904032" sigma-noise="0.3302689828720116" total="1.1310971481450223">
        <stand>2.4553472943968507e-07 6.4038266792887276e-09 0.00018836040586099 1.5411372414748006e-08 1.018406698823796e-20 1.015024024567113 0.00015068199273048113 1.8836040586098302e-05</stand>
        <channel-parameters>0.09016159273176702 0.0002039083551739887 5.394659974320159e-05 0.10089443473557609 0.10673400232473611 0.00012406925317119658 0.33215707369808944</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="0.7181050075327672" sigma-channel="0.6506674616952473" sigma-noise="0.3000860077708409" total="1.0144429799709853">
        <stand>2.3323146640357396e-06 8.59031506489184e-09 0.00036200964854835656 2.0673349116900166e-08 9.329689397965476e-21 0.00019692813775201755 0.718104888366601 3.620096485483565e-05</stand>
        <channel-parameters>0.09182989101320146 0.0002846464306515681 7.462624855370584e-05 0.14748563419599378 1.8236179013705153e-09 0.5318983662892088 0.3320654240920728</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="2.104220856783261" sigma-channel="1.6041514518117912" sigma-noise="0.29901595181361873" total="2.662791361318149">
        <stand>1.4734197083354e-06 1.6528060950793083e-05 2.0937777153747947 3.9776233081089334e-05 1.4323582261938058e-22 0.000896816207978789 0.0006598263245830318 0.2093777715374794</stand>
        <channel-parameters>0.0898612780483777 1.5955385808776292 0.1395815563687387 5.557909527094511e-07 5.996773588334919e-05 0.0005251879202763828 0.0004215344365157151</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="2.154626510564324" sigma-channel="1.889925097575987" sigma-noise="0.3442280965642381" total="2.886646022105661">
        <stand>1.6787183763514476e-06 1.8957372570037203e-09 0.00024224854130264122 4.562258526247195e-09 1.2487430424969176e-20 0.001955587923630102 2.154625609341087 2.4224854130264136e-05</stand>
        <channel-parameters>0.09188934965130242 0.00017576913935409707 1.648043792024951e-05 0.14757476830563876 9.35954393716389e-09 1.5959678622362992 0.9972369132609878</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="3.045829791384821" sigma-channel="1.011509011185392" sigma-noise="0.3302689828720116" total="3.2263457965388436">
        <stand>2.45534729439685e-07 6.403826679288298e-09 0.0008932729245667239 1.5411372414753985e-08 6.699231410216534e-23 3.0458296310436697 0.0004133131287695278 8.932729245667028e-05</stand>
        <channel-parameters>0.09016159273176705 0.0006384581893931708 5.3946599743201555e-05 0.10089443473557615 0.10673400232473615 0.00034031572242349765 0.9967191210860591</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="2.154782351312616" sigma-channel="1.8895424844193889" sigma-noise="0.3000860077708409" total="2.8815810580328924">
        <stand>2.3323146640357392e-06 8.590315064891875e-09 0.0010860882388782093 2.0673349116897645e-08 1.3133331998674478e-20 0.0005367319073542325 2.1547820080133873 0.00010860882388782092</stand>
        <channel-parameters>0.09182989101320144 0.0008645040734433159 7.462624855370586e-05 0.1474856341959938 1.823617901370515e-09 1.5960412585112376 0.9964123681697254</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="2.1042208999045697" sigma-channel="1.6039765114338214" sigma-noise="0.29901595181361873" total="2.6626860093269755">
        <stand>1.4734197083354e-06 1.652806095079308e-05 2.09377776383465 3.9776233081089334e-05 3.074970870911473e-23 0.000902300198701926 0.0006340507390103461 0.20937777638346497</stand>
        <channel-parameters>0.0898612780483777 1.5953627019879641 0.1395815563687387 5.557909527094511e-07 5.996773588334919e-05 0.0005046718758621513 0.00042411805761332055</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="2.154405991362555" sigma-channel="1.8897332980031398" sigma-noise="0.3442280965642381" total="2.886355850491227">
        <stand>1.6787183763514476e-06 1.8957372570033336e-09 0.00024235432040545617 4.562258526247141e-09 1.3348632523242915e-20 0.00197155792025619 2.1544050754796435 2.423543204054563e-05</stand>
        <channel-parameters>0.09188934965130242 0.00020463839253489593 1.648043792024951e-05 0.14757476830563876 9.35954393716389e-09 1.5958045090514712 0.9971348451962442</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="3.045450971281771" sigma-channel="1.0113868709001697" sigma-noise="0.3302689828720116" total="3.2259498790523127">
        <stand>2.45534729439685e-07 6.4038266792884314e-09 0.0007292020674752228 1.541137241475334e-08 2.7246081642437735e-21 3.0454508523725043 0.0004326795534804857 7.29202067475202e-05</stand>
        <channel-parameters>0.09016159273176705 0.0006250916274576321 5.3946599743201555e-05 0.10089443473557615 0.10673400232473615 0.0003562617409685438 0.9965951710901638</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="2.1545486867801347" sigma-channel="1.8893393097210336" sigma-noise="0.3000860077708409" total="2.881273101082748">
        <stand>2.3323146640357392e-06 8.590315064891994e-09 0.0010860585967776503 2.0673349116899273e-08 1.4425135146085083e-20 0.0005637581603051429 2.154548336556595 0.00010860585967776506</stand>
        <channel-parameters>0.09182989101320144 0.0008592216826990101 7.462624855370586e-05 0.1474856341959938 1.823617901370515e-09 1.5958681786894324 0.9963043202229719</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="4.2084417344199325" sigma-channel="3.1953046921160095" sigma-noise="0.29901595181361873" total="5.292481879695484">
        <stand>1.4734197083354e-06 1.652806095079308e-05 4.187555454996131 3.977623308108935e-05 2.051031852700268e-22 0.0017963744113195569 0.0013067648563797208 0.4187555454996131</stand>
        <channel-parameters>0.08986127804837764 3.1909892223104266 0.13958155636873867 5.557909527094513e-07 5.996773588334915e-05 0.0010401178183456498 0.000844360683580376</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="4.309142761504028" sigma-channel="3.767741583123599" sigma-noise="0.3442280965642381" total="5.734377120375458">
        <stand>1.6787183763514489e-06 1.8957372570032393e-09 0.00048455000842318683 4.562258526247486e-09 1.3779233572379782e-20 0.003919160845573247 4.309140951751452 4.845500084231871e-05</stand>
        <channel-parameters>0.09188934965130245 0.0003659729052985937 1.64804379202495e-05 0.14757476830563865 9.359543937163892e-09 3.1918540478801845 1.9944227924896043</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="6.091470171007286" sigma-channel="2.0008128298590258" sigma-noise="0.3302689828720116" total="6.420150965938989">
        <stand>2.45534729439685e-07 6.403826679288493e-09 0.0017044541686902035 1.5411372414753555e-08 1.5738068862557335e-21 6.091469872751756 0.0008363094698945346 0.00017044541686901627</stand>
        <channel-parameters>0.090161592731767 0.001270233097818745 5.39465997432016e-05 0.10089443473557609 0.10673400232473611 0.0006886044541195184 1.9933762671741713</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="4.309447870293251" sigma-channel="3.7669830311603576" sigma-noise="0.3000860077708409" total="5.731627492770701">
        <stand>2.3323146640357392e-06 8.590315064891795e-09 0.002172161646543308 2.0673349116897506e-08 1.162622832669544e-20 0.0010869769411839204 4.309447180298379 0.0002172161646543308</stand>
        <channel-parameters>0.09182989101320144 0.0017263669515144788 7.462624855370582e-05 0.14748563419599375 1.823617901370516e-09 3.1919959771115733 1.992770712366074</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="4.208441777507846" sigma-channel="3.1951290448464897" sigma-noise="0.29901595181361873" total="5.292375869808762">
        <stand>1.4734197083354e-06 1.6528060950793083e-05 4.187555503422758 3.977623308108935e-05 8.231460485209174e-23 0.0018018584020419541 0.0012809892708070352 0.4187555503422757</stand>
        <channel-parameters>0.08986127804837764 3.190813343420759 0.13958155636873867 5.557909527094513e-07 5.996773588334915e-05 0.0010196017739314183 0.0008469443046776903</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="4.308922242302248" sigma-channel="3.767549172003885" sigma-noise="0.3442280965642381" total="5.734084986825573">
        <stand>1.6787183763514489e-06 1.895737257003409e-09 0.00048465571499300785 4.5622585262458885e-09 1.3779233572379782e-20 0.0039351308421993365 4.308920417890008 4.846557149930081e-05</stand>
        <channel-parameters>0.09188934965130245 0.00039484215847939233 1.64804379202495e-05 0.14757476830563865 9.359543937163892e-09 3.191690694695356 1.9943207244248602</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="6.091091350934396" sigma-channel="2.0006893376954986" sigma-noise="0.3302689828720116" total="6.419753053852116">
        <stand>2.45534729439685e-07 6.4038266792885414e-09 0.001540495815393689 1.5411372414752982e-08 6.330234905707157e-22 6.09109109408059 0.0008556758946054923 0.00015404958153936472</stand>
        <channel-parameters>0.090161592731767 0.0012568665358828205 5.39465997432016e-05 0.10089443473557609 0.10673400232473611 0.0007045504726645645 1.9932523171782752</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="4.309214205760777" sigma-channel="3.7667792091802763" sigma-noise="0.3000860077708409" total="5.7313178496662625">
        <stand>2.3323146640357392e-06 8.590315064892058e-09 0.002172132024768412 2.0673349116898893e-08 1.2918031474106045e-20 0.0011140031941348307 4.309213508841587 0.00021721320247684113</stand>
        <channel-parameters>0.09182989101320144 0.0017210845607701735 7.462624855370582e-05 0.14748563419599375 1.823617901370516e-09 3.191822897289768 1.9926626644193206</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="0.19980367347675662" sigma-channel="0.21538820289189808" sigma-noise="0.29901595181361873" total="0.4191946150880426">
        <stand>2.3413033263308773e-06 8.269982846944793e-06 0.08726268619041268 1.9902441446460333e-05 5.884881004870531e-21 0.1269487295416543 0.12694330769050682 0.008726268619041267</stand>
        <channel-parameters>0.08986127804837765 0.06657029036263311 0.0698410467117703 0.02208960944926743 0.1214541516498761 0.10104036361555119 0.059661012475297426</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="0.21839243600090774" sigma-channel="0.21475605534219686" sigma-noise="0.3442280965642381" total="0.46076935865223256">
        <stand>5.20231994012768e-07 1.1687230998446391e-05 0.12343645449620637 2.8126349827166483e-05 6.9970918364586715e-22 0.17973960748041454 6.925072968631472e-05 0.012343645449620634</stand>
        <channel-parameters>0.09188934965130247 0.0977906723769693 0.10160199374568434 0.07379933632071596 0.07364535047476195 5.129519417973066e-05 0.08318982912975575</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="0.1998351223836771" sigma-channel="0.21352788595458716" sigma-noise="0.3302689828720116" total="0.4411415138769503">
        <stand>2.2229509083397593e-06 8.25952046164694e-06 0.08715197924132734 1.987726279559315e-05 3.606283786521271e-21 0.1269718652045822 0.1270464440894128 0.008715197924132733</stand>
        <channel-parameters>0.090161592731767 0.06795385478456722 0.0695791854979824 0.12184783114545676 0.0220655184821347 0.10460810313561143 0.04158629028049479</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="0.2183624979680387" sigma-channel="0.21465588360158458" sigma-noise="0.3000860077708409" total="0.4287317820543048">
        <stand>1.225174492524278e-06 1.1697122595289536e-05 0.12354083592903092 2.815015482539033e-05 7.675074730190405e-22 0.1796307674433491 7.383993514001323e-05 0.012354083592903088</stand>
        <channel-parameters>0.09182989101320146 0.09787175224337001 0.10161587457097719 0.07368865555679871 0.07355261650062295 5.469304206689045e-05 0.0830647054174233</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="0.19962020581680393" sigma-channel="0.21526530446731074" sigma-noise="0.29901595181361873" total="0.4190440517615678">
        <stand>2.3413033263308773e-06 8.269982846944793e-06 0.08734471980680995 1.990244144646034e-05 1.2918031474106045e-21 0.1267914339722807 0.12675475254483753 0.008734471980680994</stand>
        <channel-parameters>0.08986127804837765 0.06647969330935935 0.0698410467117703 0.02208960944926743 0.1214541516498761 0.10089028338819127 0.05957238878752626</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="0.21816104336224343" sigma-channel="0.21465329344549333" sigma-noise="0.3442280965642381" total="0.46061183190636573">
        <stand>5.20231994012768e-07 1.1687230998446391e-05 0.12332030053459643 2.812634982716649e-05 6.9970918364586715e-22 0.1795390212828225 6.527306246137766e-05 0.012332030053459642</stand>
        <channel-parameters>0.09188934965130247 0.09764387788007238 0.10160199374568434 0.07379933632071596 0.07364535047476195 4.834886836324156e-05 0.08309699008724347</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="0.19964291264079173" sigma-channel="0.213406993626338" sigma-noise="0.3302689828720116" total="0.4409959620491369">
        <stand>2.2229509083397593e-06 8.259520461646942e-06 0.08723402429100027 1.987726279559315e-05 3.606283786521271e-21 0.1268036628509646 0.12685523419657574 0.008723402429100028</stand>
        <channel-parameters>0.090161592731767 0.06785446849423883 0.0695791854979824 0.12184783114545676 0.0220655184821347 0.1044506638280117 0.04152370335910635</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="0.21810145973011222" sigma-channel="0.21454569648080496" sigma-noise="0.3000860077708409" total="0.42854371384338447">
        <stand>1.225174492524278e-06 1.1697122595289535e-05 0.1234247640233798 2.815015482539033e-05 7.675074730190405e-22 0.17939405204846462 0.00010391012618312596 0.012342476402337979</stand>
        <channel-parameters>0.09182989101320146 0.09772285379401573 0.10161587457097719 0.07368865555679871 0.07355261650062295 7.696595198429347e-05 0.08295525059242537</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="0.7989394099772781" sigma-channel="0.5648692761544759" sigma-noise="0.29901595181361873" total="1.0231285449038783">
        <stand>2.341303326330878e-06 8.269982846944793e-06 0.34917379616238114 1.9902441446460336e-05 9.760290447102345e-21 0.5075589748125566 0.5074903980435234 0.03491737961623811</stand>
        <channel-parameters>0.08986127804837767 0.26614526587062187 0.0698410467117703 0.02208960944926743 0.12145415164987605 0.40393633412116486 0.23851111436953298</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="0.873222645567734" sigma-channel="0.5413952135145129" sigma-noise="0.3442280965642381" total="1.0835679712934376">
        <stand>5.20231994012768e-07 1.1687230998446391e-05 0.4935715856602713 2.8126349827166483e-05 1.7942411228764586e-21 0.71865755062527 0.00027103641790785323 0.04935715856602712</stand>
        <channel-parameters>0.09188934965130247 0.3909424977625318 0.10160199374568434 0.07379933632071595 0.07364535047476194 0.00020076128799418895 0.3326200579552546</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="0.7990520895136048" sigma-channel="0.5519369093507079" sigma-noise="0.3302689828720116" total="1.0257661501078024">
        <stand>2.2229509083397593e-06 8.25952046164694e-06 0.34873098551608933 1.9877262795593154e-05 7.535518359895193e-21 0.5076351572879024 0.5078989615183954 0.03487309855160893</stand>
        <channel-parameters>0.09016159273176702 0.2716663397027763 0.0695791854979824 0.12184783114545676 0.0220655184821347 0.4181962535810461 0.1662512807398965</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="0.8730584205656228" sigma-channel="0.5412695132637281" sigma-noise="0.3000860077708409" total="1.0701660169194003">
        <stand>1.2251744925242778e-06 1.1697122595289536e-05 0.493989234476484 2.815015482539033e-05 3.070029892076162e-21 0.7181679966810696 0.00034046502712472204 0.0493989234476484</stand>
        <channel-parameters>0.09182989101320146 0.3912636612994487 0.10161587457097719 0.07368865555679872 0.07355261650062292 0.0002521815331436664 0.33209463943219636</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="0.7987559414363258" sigma-channel="0.5646818507734171" sigma-noise="0.29901595181361873" total="1.022881804516889">
        <stand>2.341303326330878e-06 8.269982846944794e-06 0.34925582782650944 1.9902441446460336e-05 5.7413473218249085e-22 0.5074016792431834 0.5073018428978541 0.034925582782650934</stand>
        <channel-parameters>0.08986127804837767 0.266054668817348 0.0698410467117703 0.02208960944926743 0.12145415164987605 0.403786253893805 0.2384224906817618</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="0.8729912545048678" sigma-channel="0.5412321771105726" sigma-noise="0.3442280965642381" total="1.0833000426687296">
        <stand>5.20231994012768e-07 1.1687230998446391e-05 0.49345543446293993 2.812634982716649e-05 7.391914592043397e-21 0.7184569644276783 0.00026705875068291625 0.04934554344629399</stand>
        <channel-parameters>0.09188934965130247 0.39079570326563484 0.10160199374568434 0.07379933632071595 0.07364535047476194 0.00019781496217769991 0.33252721891274223</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="0.798859878889191" sigma-channel="0.5517498521043737" sigma-noise="0.3302689828720116" total="1.0255157758139872">
        <stand>2.2229509083397593e-06 8.259520461646942e-06 0.3488130286132212 1.9877262795593154e-05 5.238979431165229e-21 0.5074669549342847 0.5077077516255584 0.03488130286132211</stand>
        <channel-parameters>0.09016159273176702 0.2715669534124479 0.0695791854979824 0.12184783114545676 0.0220655184821347 0.41803881427344636 0.16618869381850807</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="0.872797383902405" sigma-channel="0.5410947385101613" sigma-noise="0.3000860077708409" total="1.0698646650161427">
        <stand>1.2251744925242778e-06 1.1697122595289536e-05 0.4938731653331587 2.815015482539033e-05 1.5230479653837647e-21 0.7179312812861853 0.00037053521816783467 0.04938731653331587</stand>
        <channel-parameters>0.09182989101320146 0.3911147628500944 0.10161587457097719 0.07368865555679872 0.07355261650062292 0.0002744544430610693 0.3319851846071985</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="2.3966347503350542" sigma-channel="1.626507126418781" sigma-noise="0.29901595181361873" total="2.9118368941689803">
        <stand>2.3413033263308785e-06 8.269982846944793e-06 1.0476034284813307 1.9902441446460333e-05 1.0980326752990138e-20 1.522519628868297 1.5222826389849005 0.10476034284813306</stand>
        <channel-parameters>0.0898612780483777 0.7983452005585916 0.06984104671177029 0.022089609449267432 0.121454151649876 1.2116589221361347 0.7154447194208278</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="2.6194365373619783" sigma-channel="1.5493084368073342" sigma-noise="0.3442280965642381" total="3.062727116165189">
        <stand>5.20231994012768e-07 1.168723099844639e-05 1.4805985939886919 2.8126349827166497e-05 6.99516450428887e-22 2.1557720656782178 0.0008091315864986229 0.14805985939886912</stand>
        <channel-parameters>0.09188934965130242 1.1726806987906986 0.1016019937456843 0.07379933632071593 0.07364535047476194 0.0005993375381660777 0.9977673348232511</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="2.3969640463284656" sigma-channel="1.5857668418767141" sigma-noise="0.3302689828720116" total="2.8929519037195024">
        <stand>2.2229509083397597e-06 8.259520461646938e-06 1.04627500797662 1.9877262795593148e-05 9.688523605579533e-21 1.5227372695100894 1.5235056746623497 0.10462750079766196</stand>
        <channel-parameters>0.09016159273176705 0.8148996328180006 0.0695791854979824 0.12184783114545672 0.022065518482134703 1.2544313214355387 0.49869125529830105</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="2.6189142159579495" sigma-channel="1.5489991714545428" sigma-noise="0.3000860077708409" total="3.057476363894469">
        <stand>1.2251744925242773e-06 1.1697122595289535e-05 1.4818516224996678 2.8150154825390328e-05 1.6020335419425619e-21 2.154267274648325 0.001051465272417279 0.14818516224996686</stand>
        <channel-parameters>0.09182989101320144 1.1736420854489915 0.10161587457097726 0.0736886555567987 0.0735526165006229 0.0007788175093484022 0.9961744634715912</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="2.396451274437204" sigma-channel="1.6263118743463412" sigma-noise="0.29901595181361873" total="2.911576817264249">
        <stand>2.3413033263308785e-06 8.269982846944796e-06 1.047685443485341 1.990244144646034e-05 1.0657375966137486e-20 1.5223623332989233 1.5220940838392312 0.10476854434853403</stand>
        <channel-parameters>0.0898612780483777 0.798254603505318 0.06984104671177029 0.022089609449267432 0.121454151649876 1.2115088419087745 0.7153560957330565</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="2.6192051597660497" sigma-channel="1.5491375372550569" sigma-noise="0.3442280965642381" total="3.062442776729387">
        <stand>5.20231994012768e-07 1.1687230998446391e-05 1.480482466380942 2.812634982716649e-05 1.6799328040056526e-22 2.155571479480627 0.0008051539192736858 0.14804824663809416</stand>
        <channel-parameters>0.09188934965130242 1.1725339042938017 0.1016019937456843 0.07379933632071593 0.07364535047476194 0.0005963912123495888 0.9976744957807393</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="2.396771828356358" sigma-channel="1.5855715433169226" sigma-noise="0.3302689828720116" total="2.8926855890722725">
        <stand>2.2229509083397597e-06 8.259520461646938e-06 1.046357034411312 1.987726279559315e-05 1.0442075441569052e-20 1.5225690671564722 1.523314464769512 0.10463570344113116</stand>
        <channel-parameters>0.09016159273176705 0.8148002465276721 0.0695791854979824 0.12184783114545672 0.022065518482134703 1.2542738821279389 0.4986286683769128</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="2.618653192766211" sigma-channel="1.548815974649907" sigma-noise="0.3000860077708409" total="3.057159969542852">
        <stand>1.2251744925242773e-06 1.1697122595289536e-05 1.4817355769292604 2.8150154825390318e-05 3.62583744744399e-22 2.1540305592534406 0.0010815354634603914 0.148173557692926</stand>
        <channel-parameters>0.09182989101320144 1.1734931869996377 0.10161587457097726 0.0736886555567987 0.0735526165006229 0.000801090419265805 0.9960650086465934</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="4.793177772373627" sigma-channel="3.239890574060013" sigma-noise="0.29901595181361873" total="5.793173105380032">
        <stand>2.3413033263308773e-06 8.269982846944796e-06 2.095247892583612 1.9902441446460333e-05 1.0549725703853269e-20 3.044960609951907 3.0444710003969666 0.2095247892583612</stand>
        <channel-parameters>0.08986127804837764 1.596645102590547 0.0698410467117703 0.022089609449267432 0.1214541516498761 2.423242804158589 1.4308451269977693</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="5.2387573629066075" sigma-channel="3.0841509677034984" sigma-noise="0.3442280965642381" total="6.088929206474555">
        <stand>5.202319940127682e-07 1.1687230998446393e-05 2.9611390843590137 2.812634982716649e-05 1.3460487873897607e-21 4.311443838257641 0.001616274339384777 0.2961139084359014</stand>
        <channel-parameters>0.09188934965130245 2.345288000332948 0.10160199374568431 0.07379933632071593 0.07364535047476191 0.0011972019134239111 1.9954882501252464</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="4.793831993208723" sigma-channel="3.158020590444154" sigma-noise="0.3302689828720116" total="5.750043202431446">
        <stand>2.2229509083397584e-06 8.25952046164694e-06 2.0925910572934505 1.987726279559315e-05 1.0334425179284836e-20 3.0453904378433707 3.04691574437828 0.20925910572934506</stand>
        <channel-parameters>0.090161592731767 1.6297495724908366 0.0695791854979824 0.12184783114545673 0.0220655184821347 2.508783923217277 0.9973512171359081</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="5.237697897143744" sigma-channel="3.083541897922809" sigma-noise="0.3000860077708409" total="6.085372750296339">
        <stand>1.2251744925242778e-06 1.1697122595289535e-05 2.9636451824277645 2.8150154825390328e-05 5.262668095652251e-22 4.308416191599207 0.002117965640356114 0.2963645182427764</stand>
        <channel-parameters>0.09182989101320144 2.3472097216733063 0.10161587457097719 0.07368865555679871 0.07355261650062292 0.0015687714736555057 1.992294199530683</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="4.792994271645536" sigma-channel="3.239694536924829" sigma-noise="0.29901595181361873" total="5.792911644419108">
        <stand>2.3413033263308773e-06 8.269982846944794e-06 2.0953298513497307 1.9902441446460333e-05 8.827321507305798e-21 3.0448033143825337 3.0442824452512975 0.20953298513497304</stand>
        <channel-parameters>0.08986127804837764 1.5965545055372727 0.0698410467117703 0.022089609449267432 0.1214541516498761 2.4230927239312297 1.430756503309999</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="5.238526030770115" sigma-channel="3.083979271254426" sigma-noise="0.3442280965642381" total="6.088643207073914">
        <stand>5.202319940127682e-07 1.1687230998446391e-05 2.961023036380254 2.8126349827166494e-05 7.800438927235258e-22 4.311243252060048 0.00161229667215984 0.29610230363802537</stand>
        <channel-parameters>0.09188934965130245 2.3451412058360517 0.10160199374568431 0.07379933632071593 0.07364535047476191 0.001194255587607422 1.9953954110827343</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="4.793639750437754" sigma-channel="3.157824462193991" sigma-noise="0.3302689828720116" total="5.749775212306566">
        <stand>2.2229509083397584e-06 8.259520461646938e-06 2.092673027482412 1.987726279559315e-05 8.827321507305798e-21 3.0452222354897525 3.0467245344854432 0.20926730274824115</stand>
        <channel-parameters>0.090161592731767 1.6296501862005086 0.0695791854979824 0.12184783114545673 0.0220655184821347 2.5086264839096777 0.9972886302145196</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="5.237436919427092" sigma-channel="3.083357847635133" sigma-noise="0.3000860077708409" total="6.085054865291763">
        <stand>1.2251744925242778e-06 1.1697122595289535e-05 2.9635292164300924 2.8150154825390328e-05 3.10966284996791e-22 4.308179476204323 0.0021480358313992263 0.29635292164300925</stand>
        <channel-parameters>0.09182989101320144 2.347060823223952 0.10161587457097719 0.07368865555679871 0.07355261650062292 0.0015910443835729085 1.9921847447056857</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="0.23681986873600222" sigma-channel="0.21539636757252206" sigma-noise="0.29901595181361873" total="0.4380522626703105">
        <stand>8.678836179954786e-07 8.258078103848289e-06 0.0872358435527024 1.9873791634629005e-05 7.275363559375e-21 0.17962708357232973 0.12701010702760956 0.008723584355270236</stand>
        <channel-parameters>0.08986127804837765 0.06648127912099083 0.06974050965696835 0.02209016524022015 0.12151411938575941 0.10109353246259742 0.05969495618533738</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="0.21835671822875424" sigma-channel="0.23858567353539933" sigma-noise="0.3442280965642381" total="0.47233014140134033">
        <stand>2.198950370364217e-06 1.1689126735703398e-05 0.12339856088822798 2.813091208569274e-05 3.0949450406712398e-21 0.00012218147404025704 0.17972246286127155 0.012339856088822794</stand>
        <channel-parameters>0.09188934965130247 0.09780000844513463 0.10161847418360459 0.0737754319849227 0.073645341115218 0.1331234872569175 3.997182833229721e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="0.23676647968491976" sigma-channel="0.21749322332648227" sigma-noise="0.3302689828720116" total="0.46091134629410646">
        <stand>2.468485637779443e-06 8.265924288326231e-06 0.08720264349619632 1.98926741680079e-05 2.870673660912454e-21 0.17952917734549803 0.12707201057215106 0.008720264349619632</stand>
        <channel-parameters>0.090161592731767 0.06800747750893574 0.06963313209772559 0.020953396409880636 0.12879952080687088 0.10462915418731357 0.041530446891462285</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="0.21837253495703624" sigma-channel="0.2385194104509334" sigma-noise="0.3000860077708409" total="0.44116854516756293">
        <stand>1.1071401715114612e-06 1.1688532280224646e-05 0.12339222170401963 2.8129481476273433e-05 6.136064950200371e-21 5.8688885328880104e-05 0.17974610668728544 0.012339222170401964</stand>
        <channel-parameters>0.09182989101320146 0.09780894620665515 0.10154124832242355 0.07379697863919504 0.07355261832424081 0.13313745950299757 1.9180572315829317e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="0.236465365020879" sigma-channel="0.21526039163308844" sigma-noise="0.29901595181361873" total="0.4377938378957526">
        <stand>8.678836179954786e-07 8.258078103848289e-06 0.08711978120181066 1.9873791634629002e-05 2.6822857019150747e-21 0.17936818186212544 0.1267957762963676 0.008711978120181063</stand>
        <channel-parameters>0.08986127804837765 0.06637717744581612 0.06974050965696835 0.02209016524022015 0.12151411938575941 0.10092293619082329 0.05960891611866375</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="0.21817193448028066" sigma-channel="0.23843810226905257" sigma-noise="0.3442280965642381" total="0.4721702066763356">
        <stand>2.198950370364217e-06 1.1689126735703398e-05 0.12339847276593227 2.813091208569274e-05 7.688022898131167e-21 0.0001503917307960353 0.1794979513326036 0.012339847276593225</stand>
        <channel-parameters>0.09188934965130247 0.09766624243956448 0.10161847418360459 0.0737754319849227 0.073645341115218 0.13295718774627296 4.920085056426308e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="0.23651637266976527" sigma-channel="0.21738180128250437" sigma-noise="0.3302689828720116" total="0.46073033665800933">
        <stand>2.468485637779443e-06 8.265924288326231e-06 0.08731864048500071 1.9892674168007896e-05 6.315482054007399e-21 0.17926391503530795 0.126900167104025 0.008731864048500071</stand>
        <channel-parameters>0.090161592731767 0.06790614158794123 0.06963313209772559 0.020953396409880636 0.12879952080687088 0.10448766089825892 0.04146908381695517</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="0.21820500163079054" sigma-channel="0.2383668374506693" sigma-noise="0.3000860077708409" total="0.44100315644308974">
        <stand>1.1071401715114612e-06 1.1688532280224646e-05 0.12339226104371037 2.8129481476273433e-05 3.839526021470408e-21 6.299366386189734e-05 0.17954250542153627 0.012339226104371036</stand>
        <channel-parameters>0.09182989101320146 0.09764201601771881 0.10154124832242355 0.07379697863919504 0.07355261832424081 0.13298665259110942 2.058745056021049e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="0.9467477133998822" sigma-channel="0.5648816889240652" sigma-noise="0.29901595181361873" total="1.1422929110996942">
        <stand>8.678836179954787e-07 8.258078103848285e-06 0.3487692793034227 1.9873791634629002e-05 1.5429870927404444e-21 0.7181199817240124 0.5077189320135754 0.03487692793034227</stand>
        <channel-parameters>0.08986127804837767 0.26576896397120126 0.06974050965696835 0.02209016524022015 0.12151411938575941 0.4041182354427285 0.23865076464133908</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="0.8731496526526765" sigma-channel="0.6824962813880385" sigma-noise="0.3442280965642381" total="1.160467350898003">
        <stand>2.198950370364217e-06 1.1689126735703398e-05 0.49359411136841974 2.8130912085692736e-05 5.490163376495069e-21 0.0005310412812946954 0.7185530841520842 0.04935941113684197</stand>
        <channel-parameters>0.09188934965130247 0.3909993847721833 0.10161847418360459 0.07377543198492273 0.073645341115218 0.5322444997617032 0.00017373084667713767</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="0.9466906541339494" sigma-channel="0.5535957643752578" sigma-noise="0.3302689828720116" total="1.145324873564747">
        <stand>2.4684856377794436e-06 8.265924288326231e-06 0.3489845708482634 1.9892674168007896e-05 2.2965389287299634e-21 0.7177188159167069 0.508030277086415 0.034898457084826334</stand>
        <channel-parameters>0.09016159273176702 0.27187790615425117 0.06963313209772559 0.020953396409880636 0.12879952080687088 0.4183043768156723 0.16602974295408843</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="0.8732388030770776" sigma-channel="0.6825227917894569" sigma-noise="0.3000860077708409" total="1.148231240025894">
        <stand>1.1071401715114612e-06 1.1688532280224646e-05 0.49356894582608263 2.8129481476273433e-05 1.5788705135018498e-21 0.0002412127091150462 0.718679024850518 0.04935689458260825</stand>
        <channel-parameters>0.09182989101320146 0.39098538954321604 0.10154124832242355 0.07379697863919504 0.07355261832424081 0.5323236276441581 7.883260662988902e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="0.9463932107104318" sigma-channel="0.564674319100912" sigma-noise="0.29901595181361873" total="1.1418965519563857">
        <stand>8.678836179954787e-07 8.258078103848287e-06 0.3486532197146295 1.9873791634629002e-05 1.5429870927404444e-21 0.7178610800138083 0.5075046012823333 0.03486532197146294</stand>
        <channel-parameters>0.08986127804837767 0.2656648622960265 0.06974050965696835 0.02209016524022015 0.12151411938575941 0.40394763917095444 0.23856472457466538</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="0.8729648688959516" sigma-channel="0.6822899633570824" sigma-noise="0.3442280965642381" total="1.1602069810549207">
        <stand>2.198950370364217e-06 1.1689126735703398e-05 0.49359402324822116 2.813091208569274e-05 3.1936244477651055e-21 0.0005592515380504739 0.7183285726234163 0.04935940232482212</stand>
        <channel-parameters>0.09188934965130247 0.3908656187666132 0.10161847418360459 0.07377543198492273 0.073645341115218 0.5320782002510587 0.0001829598689091036</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="0.9464405460630346" sigma-channel="0.5534206823726038" sigma-noise="0.3302689828720116" total="1.1450335191413248">
        <stand>2.4684856377794436e-06 8.26592428832623e-06 0.3491005650765247 1.98926741680079e-05 2.2965389287299634e-21 0.717453553606517 0.507858433618289 0.03491005650765247</stand>
        <channel-parameters>0.09016159273176702 0.2717765702332567 0.06963313209772559 0.020953396409880636 0.12879952080687088 0.41816288352661757 0.16596837987958132</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="0.8730712697432431" sigma-channel="0.682309549581102" sigma-noise="0.3000860077708409" total="1.1479770797191406">
        <stand>1.1071401715114612e-06 1.1688532280224646e-05 0.49356898516483716 2.8129481476273433e-05 1.5788705135018498e-21 0.0002455174876480635 0.7184754235847689 0.04935689851648373</stand>
        <channel-parameters>0.09182989101320146 0.3908184593542798 0.10154124832242355 0.07379697863919504 0.07355261832424081 0.53217282073227 8.023948487427019e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="2.8398886321547128" sigma-channel="1.6265237604901674" sigma-noise="0.29901595181361873" total="3.28632888279911">
        <stand>8.678836179954783e-07 8.258078103848287e-06 1.0461917665359863 1.9873791634629005e-05 7.64316862217941e-21 2.154101043461832 1.5229424653094843 0.10461917665359868</stand>
        <channel-parameters>0.0898612780483777 0.7972027902384289 0.06974050965696836 0.02209016524022015 0.1215141193857594 1.2121841100564115 0.7158662538573435</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="2.619264166259809" sigma-channel="1.9885357415993512" sigma-noise="0.3442280965642381" total="3.3065559349170264">
        <stand>2.198950370364218e-06 1.1689126735703398e-05 1.4807822459761124 2.813091208569274e-05 9.473223081011098e-21 0.0016213341006398652 2.155434740927585 0.1480782245976112</stand>
        <channel-parameters>0.09188934965130242 1.1728643883109797 0.10161847418360458 0.0737754319849227 0.07364534111521799 1.5965671997744653 0.0005304215622633789</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="2.8398218401211093" sigma-channel="1.5866892987482701" sigma-noise="0.3302689828720116" total="3.2697474849655337">
        <stand>2.468485637779444e-06 8.265924288326228e-06 1.0470697185519027 1.9892674168007896e-05 6.674316261621457e-21 2.152891185439931 1.523918987791119 0.10470697185519025</stand>
        <channel-parameters>0.09016159273176705 0.8155323825417587 0.06963313209772559 0.020953396409880636 0.1287995208068709 1.2547716371579622 0.4980278657877581</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="2.6195488693638014" sigma-channel="1.9886850794674296" sigma-noise="0.3000860077708409" total="3.3025681274337684">
        <stand>1.107140171511461e-06 1.1688532280224648e-05 1.4807068768209974 2.8129481476273426e-05 8.934971769590014e-21 0.0007279429058781558 2.1558334732858047 0.14807068768209972</stand>
        <channel-parameters>0.09182989101320144 1.1727892384407115 0.10154124832242356 0.07379697863919506 0.07355261832424081 1.5968200760205857 0.00023790469813404815</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="2.8395341382353916" sigma-channel="1.6263077310122454" sigma-noise="0.29901595181361873" total="3.2859156254525783">
        <stand>8.678836179954783e-07 8.258078103848289e-06 1.04607573051817 1.9873791634629005e-05 6.351365474768805e-21 2.1538421417516287 1.522728134578242 0.10460757305181702</stand>
        <channel-parameters>0.0898612780483777 0.7970986885632543 0.06974050965696836 0.02209016524022015 0.1215141193857594 1.212013513784637 0.71578021379067</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="2.6190793825127425" sigma-channel="1.9883233277276626" sigma-noise="0.3442280965642381" total="3.3062818164750523">
        <stand>2.198950370364218e-06 1.1689126735703398e-05 1.4807821578738103 2.8130912085692732e-05 1.0549725703853269e-20 0.0016495443573956436 2.1552102293989166 0.14807821578738095</stand>
        <channel-parameters>0.09188934965130242 1.1727306223054097 0.10161847418360458 0.0737754319849227 0.07364534111521799 1.5964009002638206 0.0005396505844953447</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="2.8395717232748723" sigma-channel="1.5865060588579154" sigma-noise="0.3302689828720116" total="3.269441335681437">
        <stand>2.468485637779444e-06 8.26592428832623e-06 1.0471856892224611 1.9892674168007896e-05 6.674316261621457e-21 2.152625923129741 1.523747144322993 0.10471856892224615</stand>
        <channel-parameters>0.09016159273176705 0.8154310466207645 0.06963313209772559 0.020953396409880636 0.1287995208068709 1.2546301438689078 0.49796650271325105</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="2.619381336024987" sigma-channel="1.9884655455171591" sigma-noise="0.3000860077708409" total="3.3023030480688385">
        <stand>1.107140171511461e-06 1.1688532280224646e-05 1.480706916151762 2.8129481476273423e-05 9.365572818726882e-21 0.000732247684411173 2.1556298720200555 0.14807069161517628</stand>
        <channel-parameters>0.09182989101320144 1.1726223082517755 0.10154124832242356 0.07379697863919506 0.07355261832424081 1.5966692691086977 0.00023931157637842947</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="5.67960000236539" sigma-channel="3.2399132854120736" sigma-noise="0.29901595181361873" total="6.54555611260782">
        <stand>8.678836179954789e-07 8.258078103848287e-06 2.0923254752799716 1.9873791634629005e-05 6.674316261621457e-21 4.308072636068563 3.045777765253347 0.2092325475279972</stand>
        <channel-parameters>0.08986127804837764 1.5943535296392706 0.06974050965696836 0.022090165240220148 0.1215141193857594 2.424282921976936 1.4316894876813502</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="5.2384359391407385" sigma-channel="3.9657714956478363" sigma-noise="0.3442280965642381" total="6.579289294949602">
        <stand>2.1989503703642168e-06 1.1689126735703398e-05 2.9615644478708676 2.8130912085692736e-05 7.750818884463627e-21 0.0032567733296576203 4.310757226090837 0.2961564447870867</stand>
        <channel-parameters>0.09188934965130245 2.345661893619175 0.10161847418360459 0.0737754319849227 0.07364534111521802 3.193051249793609 0.0010654576356427408</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="5.679518633140371" sigma-channel="3.159071303362125" sigma-noise="0.3302689828720116" total="6.50736052520237">
        <stand>2.468485637779444e-06 8.26592428832623e-06 2.094197462199773 1.9892674168007896e-05 4.951912065073984e-21 4.3056497397247675 3.0477520538481753 0.20941974621997733</stand>
        <channel-parameters>0.090161592731767 1.6310140971230207 0.06963313209772559 0.020953396409880632 0.12879952080687082 2.5094725276713974 0.9960250500382628</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="5.239013970840398" sigma-channel="3.966081468717102" sigma-noise="0.3000860077708409" total="6.57777479207231">
        <stand>1.1071401715114612e-06 1.1688532280224646e-05 2.961413773320862 2.8129481476273423e-05 9.257922556442665e-21 0.0014580382010228206 4.311565145938736 0.2961413773320861</stand>
        <channel-parameters>0.09182989101320144 2.3454950117869555 0.10154124832242356 0.07379697863919506 0.07355261832424081 3.1935647485852283 0.0004765128353902871</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="5.679245538050912" sigma-channel="3.2396963873196363" sigma-noise="0.29901595181361873" total="6.5451411828105055">
        <stand>8.678836179954789e-07 8.258078103848287e-06 2.092209518828341 1.9873791634629005e-05 6.889616786189891e-21 4.307813734358359 3.045563434522105 0.20922095188283413</stand>
        <channel-parameters>0.08986127804837764 1.5942494279640962 0.06974050965696836 0.022090165240220148 0.1215141193857594 2.424112325705162 1.4316034476146762</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="5.238251155428117" sigma-channel="3.9655584821849144" sigma-noise="0.3442280965642381" total="6.579013773008608">
        <stand>2.1989503703642168e-06 1.1689126735703398e-05 2.961564359828978 2.8130912085692732e-05 9.257922556442665e-21 0.0032849835864133974 4.310532714562169 0.29615643598289776</stand>
        <channel-parameters>0.09188934965130245 2.3455281276136044 0.10161847418360459 0.0737754319849227 0.07364534111521802 3.192884950282964 0.0010746866578747066</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="5.679268486677534" sigma-channel="3.158887238852833" sigma-noise="0.3302689828720116" total="6.5070528453827015">
        <stand>2.468485637779444e-06 8.26592428832623e-06 2.094313353348955 1.9892674168007896e-05 8.396720458168929e-21 4.305384477414576 3.0475802103800493 0.20943133533489547</stand>
        <channel-parameters>0.090161592731767 1.6309127612020269 0.06963313209772559 0.020953396409880632 0.12879952080687082 2.509331034382343 0.9959636869637557</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="5.238846437486147" sigma-channel="3.965861315947162" sigma-noise="0.3000860077708409" total="6.577508615345729">
        <stand>1.1071401715114612e-06 1.168853228022465e-05 2.961413812624658 2.8129481476273426e-05 9.903824130147969e-21 0.001462342979555838 4.3113615446729865 0.29614138126246575</stand>
        <channel-parameters>0.09182989101320144 2.3453280815980198 0.10154124832242356 0.07379697863919506 0.07355261832424081 3.1934139416733403 0.0004779197136346682</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="0.24314173404599648" sigma-channel="0.2114653366992322" sigma-noise="0.29901595181361873" total="0.4395975783591376">
        <stand>1.1503598497714443e-06 6.8532817032999865e-09 1.3880922996140299e-06 1.6493025480261092e-08 1.9107921555448525e-21 0.2199170858305037 0.10370331813130779 1.3880922996088648e-07</stand>
        <channel-parameters>0.08986127804837765 5.005898930155884e-05 5.7876827126169395e-05 0.0254179921047256 0.14029226556396657 0.08254252360961689 0.0974744642132066</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="0.20628395537448907" sigma-channel="0.22927989150565067" sigma-noise="0.3442280965642381" total="0.46218537553456357">
        <stand>6.469488502239404e-07 9.539007307331011e-06 0.10073392662714 2.2956460479437335e-05 7.688022898131167e-21 0.10378260921333231 0.14674277644213846 0.010073392662713999</stand>
        <channel-parameters>0.09188934965130247 0.07981641269020877 0.0829265855110007 9.750621557422371e-06 0.12020759389515023 0.10869487218644885 0.06792419882112827</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="0.1913675224833025" sigma-channel="0.21879606533570756" sigma-noise="0.3302689828720116" total="0.4399668713836277">
        <stand>2.720127519791937e-06 1.3494843639867265e-05 0.14243701313685705 3.2476528711400946e-05 1.7224041965474727e-21 0.07324942160045049 0.10375386216377319 0.014243701313685705</stand>
        <channel-parameters>0.090161592731767 0.11102675384194158 0.1136821723784875 0.05832240772653605 0.0615820687748689 0.08542934665930144 3.617787804356459e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="0.20626369207103254" sigma-channel="0.2291956143173141" sigma-noise="0.3000860077708409" total="0.4302638171504849">
        <stand>7.264841284544367e-07 9.54593442217798e-06 0.10080700025783101 2.2973131190874853e-05 3.839526021470408e-21 0.10364328079462186 0.14676208154523881 0.010080700025783101</stand>
        <channel-parameters>0.09182989101320146 0.07988126025676621 0.08292795659826978 4.4216319123564215e-05 0.12009558859486577 0.10870628047760114 0.06782205572463713</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="0.24279093417638942" sigma-channel="0.21134527824462276" sigma-noise="0.29901595181361873" total="0.43934588173049405">
        <stand>1.1503598497714443e-06 6.853281703299469e-09 0.0001434867508268467 1.6493025480259564e-08 2.6822857019150747e-21 0.21961171264648524 0.10352831782206097 1.434867508268415e-05</stand>
        <channel-parameters>0.08986127804837765 6.019867816873819e-05 5.7876827126169395e-05 0.0254179921047256 0.14029226556396657 0.0824032323369943 0.09733182198495069</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="0.2060691641025199" sigma-channel="0.22915099110989" sigma-noise="0.3442280965642381" total="0.46202560490171385">
        <stand>6.469488502239404e-07 9.539007307331011e-06 0.10066685424003688 2.2956460479437335e-05 7.688022898131167e-21 0.103680614014494 0.14655946354660226 0.01006668542400369</stand>
        <channel-parameters>0.09188934965130247 0.07969541720813837 0.0829265855110007 9.750621557422371e-06 0.12020759389515023 0.10855908920459763 0.06784839323628276</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="0.19129073169950736" sigma-channel="0.21866847523479682" sigma-noise="0.3302689828720116" total="0.4398700343771521">
        <stand>2.720127519791937e-06 1.3494843639867265e-05 0.14248434516253475 3.2476528711400946e-05 6.315482054007399e-21 0.07315441212475263 0.10361355255959351 0.014248434516253475</stand>
        <channel-parameters>0.090161592731767 0.11086410485260692 0.1136821723784875 0.05832240772653605 0.0615820687748689 0.08531381787256406 3.519252684742614e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="0.20603408279349608" sigma-channel="0.22906229822980553" sigma-noise="0.3000860077708409" total="0.43008277319920496">
        <stand>7.264841284544367e-07 9.545934422177978e-06 0.10074003535033953 2.297313119087485e-05 1.5429870927404444e-21 0.10348749464629375 0.14659584180788207 0.010074003535033953</stand>
        <channel-parameters>0.09182989101320146 0.07974203746916526 0.08292795659826978 4.4216319123564215e-05 0.12009558859486577 0.10858314714966413 0.06773268680312253</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="0.9720406954546198" sigma-channel="0.5377090249366924" sigma-noise="0.29901595181361873" total="1.1503932582196723">
        <stand>1.1503598497714445e-06 6.853281703299537e-09 0.00021870204784980851 1.6493025480259574e-08 1.5429870927404444e-21 0.8792102835459872 0.41455077206136093 2.1870204784978782e-05</stand>
        <channel-parameters>0.08986127804837767 0.00021544549050703745 5.7876827126169395e-05 0.025417992104725593 0.14029226556396657 0.3299611575295337 0.3896838935104425</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="0.8248136230831633" sigma-channel="0.6278523297127091" sigma-noise="0.3442280965642381" total="1.0922495334004447">
        <stand>6.469488502239404e-07 9.539007307331015e-06 0.4028350971297974 2.2956460479437335e-05 5.490163376495069e-21 0.41497744405507175 0.5866961364252495 0.04028350971297974</stand>
        <channel-parameters>0.09188934965130247 0.31908415753772945 0.0829265855110007 9.750621557422371e-06 0.12020759389515023 0.4345758142730186 0.2715830869072448</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="0.7653548305474828" sigma-channel="0.5847336075511702" sigma-noise="0.3302689828720116" total="1.0182136364680474">
        <stand>2.720127519791937e-06 1.3494843639867261e-05 0.5698190511491581 3.247652871140095e-05 4.593077857459927e-21 0.29285517218825513 0.4148049842488233 0.056981905114915805</stand>
        <channel-parameters>0.09016159273176702 0.4438630418837644 0.11368217237848752 0.05832240772653603 0.0615820687748689 0.34154409345709974 0.00014323348538005962</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="0.8247103398982046" sigma-channel="0.6277996871534313" sigma-noise="0.3000860077708409" total="1.079041798997981">
        <stand>7.264841284544367e-07 9.545934422177981e-06 0.4031275528732579 2.297313119087485e-05 1.5788705135018498e-21 0.41433944395599526 0.5867989665749201 0.04031275528732579</stand>
        <channel-parameters>0.09182989101320146 0.31931620684566336 0.08292795659826978 4.421631912356423e-05 0.12009558859486577 0.43464042191849905 0.27115416951627663</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="0.9716898955692195" sigma-channel="0.5375201833813107" sigma-noise="0.29901595181361873" total="1.1500085826343223">
        <stand>1.1503598497714445e-06 6.853281703299278e-09 0.00036079732465603426 1.6493025480262637e-08 1.5429870927404444e-21 0.8789049103619687 0.41437577175211415 3.607973246560137e-05</stand>
        <channel-parameters>0.08986127804837767 0.00022558517937415145 5.7876827126169395e-05 0.025417992104725593 0.14029226556396657 0.3298218662569111 0.3895412512821866</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="0.8245988325957163" sigma-channel="0.6276640663897243" sigma-noise="0.3442280965642381" total="1.0919791194978687">
        <stand>6.469488502239404e-07 9.539007307331015e-06 0.40276802633890996 2.2956460479437335e-05 5.490163376495069e-21 0.41487544885623334 0.5865128235297132 0.040276802633890996</stand>
        <channel-parameters>0.09188934965130247 0.3189631620556591 0.0829265855110007 9.750621557422371e-06 0.12020759389515023 0.43444003129116743 0.2715072813223993</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="0.765278038909192" sigma-channel="0.5845426650128294" sigma-noise="0.3302689828720116" total="1.0180462686461322">
        <stand>2.720127519791937e-06 1.3494843639867265e-05 0.5698663820484092 3.247652871140095e-05 3.4448083930949455e-21 0.2927601627125573 0.41466467464464357 0.056986638204840914</stand>
        <channel-parameters>0.09016159273176702 0.4437003928944297 0.11368217237848752 0.05832240772653603 0.0615820687748689 0.3414285646703623 0.00014224813418390583</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="0.8244807314035798" sigma-channel="0.6276050307176191" sigma-noise="0.3000860077708409" total="1.0787530593688652">
        <stand>7.264841284544367e-07 9.54593442217798e-06 0.40306058955942425 2.2973131190874853e-05 1.5788705135018498e-21 0.41418365780766725 0.5866327268375634 0.040306058955942414</stand>
        <channel-parameters>0.09182989101320146 0.31917698405806244 0.08292795659826978 4.421631912356423e-05 0.12009558859486577 0.4345172885905621 0.271064800594762</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="2.915771279206293" sigma-channel="1.5408910934840003" sigma-noise="0.29901595181361873" total="3.311416321464522">
        <stand>1.1503598497714443e-06 6.853281703300394e-09 0.000798215849686697 1.6493025480257707e-08 5.490163376495069e-21 2.6373254774539427 1.2434773158748358 7.982158496867462e-05</stand>
        <channel-parameters>0.0898612780483777 0.0006564761603881466 5.7876827126169395e-05 0.025417992104725593 0.14029226556396662 0.9897441813159783 1.1689090383030714</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="2.4742260734264057" sigma-channel="1.8190423457154532" sigma-noise="0.3442280965642381" total="3.0901784253329554">
        <stand>6.469488502239405e-07 9.539007307331013e-06 1.2084382137876757 2.2956460479437328e-05 8.612020982737363e-21 1.244830336966377 1.7599050963802119 0.12084382137876754</stand>
        <channel-parameters>0.09188934965130242 0.9571314771311179 0.0829265855110007 9.750621557422368e-06 0.12020759389515025 1.3035916598372044 0.8146734551368888</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="2.2959876905277907" sigma-channel="1.6883654297540962" sigma-noise="0.3302689828720116" total="2.869009393587129">
        <stand>2.7201275197919364e-06 1.3494843639867266e-05 1.70950448915303 3.247652871140095e-05 5.81311416334772e-21 0.8784705070890675 1.2442746431422904 0.17095044891530295</stand>
        <channel-parameters>0.09016159273176705 1.3314264766619583 0.11368217237848759 0.05832240772653601 0.06158206877486893 1.0245167515845617 0.00042871510494402095</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="2.47390140534002" sigma-channel="1.818954920835018" sigma-noise="0.3000860077708409" total="3.085261217374162">
        <stand>7.264841284544371e-07 9.545934422177978e-06 1.209315688506025 2.2973131190874856e-05 9.365572818726882e-21 1.2428625457196578 1.7602306599874031 0.12093156885060245</stand>
        <channel-parameters>0.09182989101320144 0.9578093977493889 0.08292795659826976 4.4216319123564195e-05 0.12009558859486574 1.3037981324275596 0.8133731396273153</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="2.915420479311328" sigma-channel="1.5406934211938619" sigma-noise="0.29901595181361873" total="3.3110154528085407">
        <stand>1.1503598497714443e-06 6.853281703300006e-09 0.0009402822678308313 1.6493025480258856e-08 4.413660753652899e-21 2.6370201042699244 1.243302315565589 9.402822678308805e-05</stand>
        <channel-parameters>0.0898612780483777 0.0006666158492554309 5.7876827126169395e-05 0.025417992104725593 0.14029226556396662 0.9896048900433556 1.1687663960748158</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="2.474011289658385" sigma-channel="1.8188474241781807" sigma-noise="0.3442280965642381" total="3.089891712707904">
        <stand>6.469488502239405e-07 9.539007307331013e-06 1.2083711566184467 2.2956460479437328e-05 1.0119124654716402e-20 1.2447283417675385 1.7597217834846766 0.12083711566184464</stand>
        <channel-parameters>0.09188934965130242 0.9570104816490476 0.0829265855110007 9.750621557422368e-06 0.12020759389515025 1.3034558768553537 0.8145976495520433</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="2.295910891660088" sigma-channel="1.688167062423094" sigma-noise="0.3302689828720116" total="2.8688312000082807">
        <stand>2.7201275197919364e-06 1.3494843639867265e-05 1.7095518104396712 3.247652871140096e-05 6.781966523905674e-21 0.8783754976133697 1.2441343335381103 0.1709551810439671</stand>
        <channel-parameters>0.09016159273176705 1.3312638276726234 0.11368217237848759 0.05832240772653601 0.06158206877486893 1.0244012227978245 0.00042772975374787316</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="2.473671803559765" sigma-channel="1.8187533879573339" sigma-noise="0.3000860077708409" total="3.0849582963133786">
        <stand>7.264841284544371e-07 9.545934422177981e-06 1.2092487387920214 2.2973131190874853e-05 1.2056829375832309e-20 1.2427067595713297 1.7600644202500468 0.12092487387920213</stand>
        <channel-parameters>0.09182989101320144 0.9576701749617883 0.08292795659826976 4.4216319123564195e-05 0.12009558859486574 1.303674999099623 0.8132837707058005</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="5.831367157115385" sigma-channel="3.067827103004744" sigma-noise="0.29901595181361873" total="6.59589391928444">
        <stand>1.150359849771444e-06 6.853281703299921e-09 0.0016675136160936828 1.649302548025943e-08 9.688523605579533e-21 5.2744982683158765 2.4868671315950484 0.00016675136160937808</stand>
        <channel-parameters>0.08986127804837764 0.0013180221652099814 5.7876827126169415e-05 0.025417992104725593 0.1402922655639665 1.9794187169956459 2.337746755492015</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="4.948344743256987" sigma-channel="3.625691669071298" sigma-noise="0.3442280965642381" total="6.144123107470773">
        <stand>6.469488502239401e-07 9.539007307331013e-06 2.416842876000103 2.2956460479437338e-05 1.1195627277558573e-20 2.489609676333335 3.519718536312656 0.2416842876000102</stand>
        <channel-parameters>0.09188934965130245 1.9142024565212015 0.0829265855110007 9.750621557422376e-06 0.12020759389515025 2.607115428183483 1.6293090074813552</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="4.591936991368236" sigma-channel="3.3640602942411415" sigma-noise="0.3302689828720116" total="5.701917624539403">
        <stand>2.720127519791937e-06 1.3494843639867265e-05 3.419032655173543 3.2476528711400946e-05 5.5978136387792865e-21 1.7568935094402862 2.48847913148249 0.3419032655173542</stand>
        <channel-parameters>0.090161592731767 2.66277162882925 0.1136821723784875 0.05832240772653607 0.061582068774868916 2.0489757387757543 0.000856937534289915</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="4.947687997987746" sigma-channel="3.62552846971653" sigma-noise="0.3000860077708409" total="6.141182689207097">
        <stand>7.264841284544371e-07 9.545934422177981e-06 2.418597879201255 2.2973131190874853e-05 6.889616786189891e-21 2.485647198365152 3.520378200106129 0.24185978792012544</stand>
        <channel-parameters>0.09182989101320144 1.9155491841049779 0.08292795659826978 4.4216319123564235e-05 0.12009558859486576 2.6075346981911514 1.6267015947938728</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="5.831016357191004" sigma-channel="3.0676285378438406" sigma-noise="0.29901595181361873" total="6.595491425471038">
        <stand>1.150359849771444e-06 6.8532817033001395e-09 0.0018094826189413735 1.6493025480258713e-08 4.5213110159371156e-21 5.274192895131859 2.486692131285802 0.00018094826189414724</stand>
        <channel-parameters>0.08986127804837764 0.001328161854077142 5.7876827126169415e-05 0.025417992104725593 0.1402922655639665 1.9792794257230228 2.3376041132637595</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="4.948129982171621" sigma-channel="3.6254960864742722" sigma-noise="0.3442280965642381" total="6.1438347288945065">
        <stand>6.469488502239401e-07 9.539007307331015e-06 2.4167758648121414 2.295646047943734e-05 9.257922556442665e-21 2.489507681134497 3.51953522341712 0.24167758648121412</stand>
        <channel-parameters>0.09188934965130245 1.9140814610391303 0.0829265855110007 9.750621557422376e-06 0.12020759389515025 2.6069796452016325 1.6292332018965092</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="4.59186016809837" sigma-channel="3.363861185574215" sigma-noise="0.3302689828720116" total="5.701738285841298">
        <stand>2.720127519791937e-06 1.3494843639867261e-05 3.41907994401186 3.2476528711400946e-05 6.674316261621457e-21 1.7567984999645885 2.4883388218783113 0.341907994401186</stand>
        <channel-parameters>0.090161592731767 2.6626089798399146 0.1136821723784875 0.05832240772653607 0.061582068774868916 2.048860209989017 0.0008559521830938671</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="4.94745841887328" sigma-channel="3.625326254156692" sigma-noise="0.3000860077708409" total="6.140878346589983">
        <stand>7.264841284544371e-07 9.545934422177978e-06 2.418530975394837 2.297313119087485e-05 9.903824130147969e-21 2.4854914122168235 3.520211960368772 0.24185309753948367</stand>
        <channel-parameters>0.09182989101320144 1.9154099613173767 0.08292795659826978 4.4216319123564235e-05 0.12009558859486576 2.6074115648632143 1.6266122258723583</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="0.19133898368333127" sigma-channel="0.21638859935654906" sigma-noise="0.29901595181361873" total="0.41574652379480403">
        <stand>2.6729724719563034e-06 1.3497972156019427e-05 0.1424701898401022 3.2484057760817995e-05 3.1128867510519426e-21 0.07333558009663255 0.10359423527060255 0.014247018984010222</stand>
        <channel-parameters>0.08986127804837765 0.10865531645084726 0.11399207487002193 0.06149017328343696 0.05804153355923621 0.08245569924596667 4.843881167312798e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="0.20628093508705697" sigma-channel="0.22943972575170848" sigma-noise="0.3442280965642381" total="0.4622633387990532">
        <stand>2.0258643857733785e-07 9.546160994157018e-06 0.10080921765843202 2.2973676456279824e-05 5.355600548639798e-21 0.10386257306818422 0.1466296904741072 0.010080921765843203</stand>
        <channel-parameters>0.09188934965130247 0.07987799342858991 0.08298877550658229 0.12050406093964244 5.475983258420444e-05 0.1086111074851173 0.06792422328368636</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="0.243175316706047" sigma-channel="0.2011583457510265" sigma-noise="0.3302689828720116" total="0.45681124741810913">
        <stand>9.099361126672554e-07 7.103205792626595e-09 0.000146134090594767 1.7094489793550593e-08 6.961383627712702e-21 0.21995001898966485 0.10371211227228888 1.4613409059476512e-05</stand>
        <channel-parameters>0.090161592731767 6.066870294819808e-05 5.983825281025383e-05 0.1406542673209126 0.025549227980747827 0.08539497043582193 0.06787394977694026</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="0.20626996324801147" sigma-channel="0.2293536070300185" sigma-noise="0.3000860077708409" total="0.43035100424636785">
        <stand>2.727185696826306e-06 9.555386789314735e-06 0.10090656577629337 2.2995879144159814e-05 6.69225797200216e-21 0.10372854380748195 0.14664150143608332 0.010090656577629335</stand>
        <channel-parameters>0.09182989101320146 0.07994692011809568 0.08301007171209733 0.12037728694969763 1.5331187227969757e-05 0.10861696711390482 0.06782204021355268</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="0.1912691297089532" sigma-channel="0.21627242551603826" sigma-noise="0.29901595181361873" total="0.4156539202957372">
        <stand>2.6729724719563034e-06 1.3497972156019427e-05 0.14251757995527162 3.2484057760817995e-05 3.1128867510519426e-21 0.07324793164083258 0.10346132631633874 0.014251757995527163</stand>
        <channel-parameters>0.08986127804837765 0.10850413940302567 0.11399207487002193 0.06149017328343696 0.05804153355923621 0.08234991053358083 5.0518459525877805e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="0.2060684557586035" sigma-channel="0.22931197979372106" sigma-noise="0.3442280965642381" total="0.46210515578154926">
        <stand>2.0258643857733785e-07 9.546160994157018e-06 0.1007420950519761 2.297367645627983e-05 3.059061619909834e-21 0.1037559848548598 0.14645287308194943 0.010074209505197608</stand>
        <channel-parameters>0.09188934965130247 0.07975346083310776 0.08298877550658229 0.12050406093964244 5.475983258420444e-05 0.10848013583317703 0.06784842334695607</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="0.2428163064286625" sigma-channel="0.20106414678041212" sigma-noise="0.3302689828720116" total="0.4565787454925014">
        <stand>9.099361126672554e-07 7.103205792627113e-09 4.017508487043498e-06 1.7094489793552125e-08 2.2247720872071522e-21 0.21963421934776461 0.10354017742898664 4.0175084870415735e-07</stand>
        <channel-parameters>0.090161592731767 5.6126754255458246e-05 5.983825281025383e-05 0.1406542673209126 0.025549227980747827 0.08525340190984172 0.0677727311134875</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="0.2060228818770094" sigma-channel="0.2292124893811263" sigma-noise="0.3000860077708409" total="0.43015741909798827">
        <stand>2.727185696826306e-06 9.555386789314735e-06 0.10083953451256181 2.2995879144159814e-05 8.988796900732122e-21 0.10360747972494047 0.1464261572823775 0.010083953451256178</stand>
        <channel-parameters>0.09182989101320146 0.07983443631083505 0.08301007171209733 0.12037728694969763 1.5331187227969757e-05 0.10845746227637809 0.06773267015431356</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="0.7652510862918626" sigma-channel="0.570610332931952" sigma-noise="0.29901595181361873" total="1.0003079108747432">
        <stand>2.6729724719563026e-06 1.349797215601943e-05 0.5699518450970674 3.2484057760818e-05 9.688523605579533e-22 0.29321084770283024 0.4141775776510145 0.05699518450970675</stand>
        <channel-parameters>0.08986127804837767 0.43439450023165677 0.11399207487002197 0.06149017328343695 0.05804153355923621 0.32966411391528794 0.00019687471847161848</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="0.824805010721773" sigma-channel="0.6278131257374374" sigma-noise="0.3442280965642381" total="1.0922204946915224">
        <stand>2.025864385773378e-07 9.546160994157014e-06 0.4031361859253388 2.297367645627983e-05 7.64316862217941e-21 0.4152904099527502 0.5862535358081921 0.04031361859253388</stand>
        <channel-parameters>0.09188934965130247 0.31932517482113654 0.08298877550658228 0.12050406093964244 5.475983258420444e-05 0.4342479724625587 0.27158319322964997</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="0.9721627112810126" sigma-channel="0.4676803379070939" sigma-noise="0.3302689828720116" total="1.1282299573745842">
        <stand>9.099361126672554e-07 7.103205792627179e-09 0.00037135979814370296 1.709448979355423e-08 4.880145223551172e-21 0.8793263764958091 0.4145905468242021 3.7135979814369535e-05</stand>
        <channel-parameters>0.09016159273176702 0.00023586188875367045 5.983825281025383e-05 0.14065426732091263 0.025549227980747824 0.3413675289543174 0.27134397111258196</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="0.8247092145613089" sigma-channel="0.6277335457324975" sigma-noise="0.3000860077708409" total="1.0790024583290185">
        <stand>2.727185696826306e-06 9.555386789314735e-06 0.4035257154119576 2.2995879144159814e-05 6.1001815294389656e-21 0.4147325791061155 0.5862429895137746 0.04035257154119576</stand>
        <channel-parameters>0.09182989101320146 0.31961895476149177 0.08301007171209734 0.12037728694969765 1.5331187227969757e-05 0.43422861119932926 0.271154105765352</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="0.7651812314628299" sigma-channel="0.5704341298319358" sigma-noise="0.29901595181361873" total="1.000153964596999">
        <stand>2.6729724719563026e-06 1.349797215601943e-05 0.5699992340844279 3.2484057760817995e-05 9.688523605579533e-22 0.29312319924703023 0.41404466869675055 0.05699992340844279</stand>
        <channel-parameters>0.08986127804837767 0.43424332318383496 0.11399207487002197 0.06149017328343695 0.05804153355923621 0.329558325202902 0.00019895436632440697</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="0.8245925321792839" sigma-channel="0.6276264065061304" sigma-noise="0.3442280965642381" total="1.09195271542951">
        <stand>2.025864385773378e-07 9.546160994157014e-06 0.40306906491629363 2.297367645627983e-05 7.64316862217941e-21 0.41518382173942586 0.5860767184160344 0.040306906491629366</stand>
        <channel-parameters>0.09188934965130247 0.31920064222565425 0.08298877550658228 0.12050406093964244 5.475983258420444e-05 0.4341170008106185 0.2715073932929198</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="0.9718037009898596" sigma-channel="0.46751828059004913" sigma-noise="0.3302689828720116" total="1.1278534377261868">
        <stand>9.099361126672554e-07 7.103205792627438e-09 0.00022924659818353895 1.709448979355117e-08 4.880145223551172e-21 0.8790105768539088 0.4144186119808999 2.2924659818353122e-05</stand>
        <channel-parameters>0.09016159273176702 0.00023131994006095495 5.983825281025383e-05 0.14065426732091263 0.025549227980747824 0.3412259604283372 0.27124275244912915</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="0.8244621339739164" sigma-channel="0.6275273359466859" sigma-noise="0.3000860077708409" total="1.078693645006315">
        <stand>2.727185696826306e-06 9.555386789314737e-06 0.403458685743463 2.2995879144159807e-05 7.894352567509249e-22 0.4146115150235741 0.5860276453600687 0.0403458685743463</stand>
        <channel-parameters>0.09182989101320146 0.31950647095423107 0.08301007171209734 0.12037728694969765 1.5331187227969757e-05 0.43406910636180246 0.2710647357061129</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="2.295683395594584" sigma-channel="1.6443872129129176" sigma-noise="0.29901595181361873" total="2.8396447133821505">
        <stand>2.672972471956302e-06 1.349797215601943e-05 1.7099029290907666 3.2484057760817995e-05 8.181419933600494e-21 0.8795448946526908 1.2423998239987792 0.17099029290907655</stand>
        <channel-parameters>0.0898612780483777 1.3030323236471482 0.11399207487002198 0.06149017328343695 0.058041533559236226 0.9888865530334775 0.0005927038032676822</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="2.4742025484374657" sigma-channel="1.8187425319647297" sigma-noise="0.3442280965642381" total="3.0899831117234546">
        <stand>2.0258643857733796e-07 9.546160994157016e-06 1.2093414299510425 2.2973676456279834e-05 9.903824130147969e-21 1.2457646416449266 1.7585837900324184 0.12093414299510422</stand>
        <channel-parameters>0.09188934965130242 0.957850991867927 0.08298877550658228 0.1205040609396424 5.4759832584204415e-05 1.3026129457357358 0.8146737797522197</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="2.9161291164128937" sigma-channel="1.3189182459226483" sigma-noise="0.3302689828720116" total="3.2175195359260886">
        <stand>9.099361126672554e-07 7.103205792626493e-09 0.0009719517633198589 1.7094489793555093e-08 6.566665999337239e-21 2.6376633298455268 1.2435997056293042 9.71951763319725e-05</stand>
        <channel-parameters>0.09016159273176705 0.0007030437175682576 5.983825281025382e-05 0.14065426732091268 0.025549227980747824 1.023961018336972 0.813930694674293</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="2.473880556891369" sigma-channel="1.8185585687145485" sigma-noise="0.3000860077708409" total="3.0850108410944195">
        <stand>2.727185696826306e-06 9.555386789314737e-06 1.210510109760725 2.299587914415981e-05 1.1949179113548092e-20 1.2440766732358055 1.7585136243876178 0.12105101097607254</stand>
        <channel-parameters>0.09182989101320144 0.9587443804772147 0.0830100717120973 0.12037728694969763 1.5331187227969757e-05 1.3025263287604607 0.8133729472368167</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="2.2956135335247025" sigma-channel="1.6442038010163853" sigma-noise="0.29901595181361873" total="2.839482025654944">
        <stand>2.672972471956302e-06 1.3497972156019427e-05 1.7099503084537193 3.248405776081799e-05 7.858469146747844e-21 0.8794572461968907 1.2422669150445158 0.17099503084537196</stand>
        <channel-parameters>0.0898612780483777 1.3028811465993269 0.11399207487002198 0.06149017328343695 0.058041533559236226 0.9887807643210922 0.0005947834511203922</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="2.4739900766245357" sigma-channel="1.8185491891791759" sigma-noise="0.3442280965642381" total="3.089699181986031">
        <stand>2.0258643857733796e-07 9.546160994157016e-06 1.209274322573855 2.2973676456279838e-05 1.1087977015274355e-20 1.245658053431602 1.758406972640261 0.12092743225738543</stand>
        <channel-parameters>0.09188934965130242 0.9577264592724449 0.08298877550658228 0.1205040609396424 5.4759832584204415e-05 1.3024819740837958 0.8145979798154893</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="2.9157701061298695" sigma-channel="1.3187458709283693" sigma-noise="0.3302689828720116" total="3.2171234954441097">
        <stand>9.099361126672554e-07 7.103205792626177e-09 0.0008298674256618668 1.709448979355466e-08 6.351365474768805e-21 2.637347530203627 1.243427770786002 8.298674256617329e-05</stand>
        <channel-parameters>0.09016159273176705 0.0006985017688756244 5.983825281025382e-05 0.14065426732091268 0.025549227980747824 1.0238194498109918 0.8138294760108405</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="2.473633483031667" sigma-channel="1.8183450515819213" sigma-noise="0.3000860077708409" total="3.0846868474851186">
        <stand>2.727185696826306e-06 9.555386789314735e-06 1.2104430937055368 2.299587914415982e-05 8.612020982737363e-21 1.2439556091532633 1.7582982802339115 0.12104430937055373</stand>
        <channel-parameters>0.09182989101320144 0.9586318966699537 0.0830100717120973 0.12037728694969763 1.5331187227969757e-05 1.302366823922934 0.8132835771775778</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="4.591331870111155" sigma-channel="3.2757864279210462" sigma-noise="0.29901595181361873" total="5.648054143002626">
        <stand>2.6729724719563034e-06 1.349797215601943e-05 3.4198295641070833 3.248405776081799e-05 6.889616786189891e-21 1.7590459650774815 2.484733193520427 0.34198295641070814</stand>
        <channel-parameters>0.08986127804837764 2.6059890587703856 0.11399207487002191 0.06149017328343693 0.058041533559236226 1.9777202117107635 0.001186447430461642</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="4.948298849268702" sigma-channel="3.6250570000991673" sigma-noise="0.3442280965642381" total="6.143711641842102">
        <stand>2.0258643857733775e-07 9.546160994157018e-06 2.4186492832056437 2.2973676456279838e-05 1.0549725703853269e-20 2.491475989183191 3.517079171368758 0.24186492832056428</stand>
        <channel-parameters>0.09188934965130245 1.915639717438113 0.08298877550658229 0.12050406093964242 5.475983258420442e-05 2.605160405645502 1.629309659536074</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="5.832078726331316" sigma-channel="2.6214557330978154" sigma-noise="0.3302689828720116" total="6.402675224604558">
        <stand>9.099361126672554e-07 7.103205792626395e-09 0.0018728126440187725 1.709448979355423e-08 6.889616786189891e-21 5.275168759870103 2.4871134438369573 0.00018728126440185037</stand>
        <channel-parameters>0.090161592731767 0.0014038164607902955 5.983825281025382e-05 0.1406542673209126 0.025549227980747814 2.047851252410954 1.6278107800168595</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="4.947637564964677" sigma-channel="3.6246933964921846" sigma-noise="0.3000860077708409" total="6.140649094752401">
        <stand>2.727185696826306e-06 9.555386789314735e-06 2.420986688517318 2.299587914415982e-05 1.1410927802127005e-20 2.4880928144303396 3.5169195766983825 0.24209866885173176</stand>
        <channel-parameters>0.09182989101320144 1.9174325190507995 0.08301007171209736 0.12037728694969763 1.533118722796975e-05 2.604972905102158 1.6267012094440145</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="4.59126198360027" sigma-channel="3.275602293918197" sigma-noise="0.29901595181361873" total="5.647890538016317">
        <stand>2.6729724719563034e-06 1.3497972156019427e-05 3.4198769109818876 3.248405776081799e-05 5.382513114210852e-21 1.7589583166216818 2.4846002845661634 0.3419876910981889</stand>
        <channel-parameters>0.08986127804837764 2.6058378817225645 0.11399207487002191 0.06149017328343693 0.058041533559236226 1.9776144229983765 0.0011885270783145137</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="4.948086400172582" sigma-channel="3.6248629995823967" sigma-noise="0.3442280965642381" total="6.143426061391037">
        <stand>2.0258643857733775e-07 9.546160994157014e-06 2.418582221844151 2.2973676456279834e-05 9.688523605579533e-21 2.491369400969867 3.5169023539766 0.24185822218441508</stand>
        <channel-parameters>0.09188934965130245 1.915515184842631 0.08298877550658229 0.12050406093964242 5.475983258420442e-05 2.605029433993561 1.6292338595993436</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="5.831719716078612" sigma-channel="2.6212822865760375" sigma-noise="0.3302689828720116" total="6.402277194394555">
        <stand>9.099361126672554e-07 7.10320579262625e-09 0.0017308257339446792 1.7094489793555093e-08 6.0284146879161544e-21 5.274852960228204 2.4869415089936546 0.00017308257339444105</stand>
        <channel-parameters>0.090161592731767 0.0013992745120974643 5.983825281025382e-05 0.1406542673209126 0.025549227980747814 2.0477096838849733 1.627709561353407</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="4.9473905138159004" sigma-channel="3.6244791537693737" sigma-noise="0.3000860077708409" total="6.140323578148317">
        <stand>2.727185696826306e-06 9.555386789314735e-06 2.4209197184152056 2.299587914415982e-05 6.674316261621457e-21 2.4879717503477976 3.516704232544677 0.24209197184152056</stand>
        <channel-parameters>0.09182989101320144 1.917320035243538 0.08301007171209736 0.12037728694969763 1.533118722796975e-05 2.6048134002646317 1.6266118393847746</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="0.24316501714129207" sigma-channel="0.2167649292939073" sigma-noise="0.29901595181361873" total="0.4421841240615971">
        <stand>1.7895007858864009e-06 1.1194810396607499e-09 5.934088216531408e-05 2.6941296317780825e-09 1.4712202512176328e-21 0.21999421906101965 0.1035942352706025 5.934088216530438e-06</stand>
        <channel-parameters>0.08986127804837765 7.090610281848225e-06 9.45415837382142e-06 0.14839924627442472 0.0241112715428647 0.08245569924596664 0.09751591199016961</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="0.20623396602181962" sigma-channel="0.22926094528834415" sigma-noise="0.3442280965642381" total="0.4621536673443505">
        <stand>2.499559656193738e-06 9.55641040696038e-06 0.10091734549531851 2.2998342570098308e-05 3.0500907647194828e-21 0.10366305155657105 0.14662969047410726 0.010091734549531847</stand>
        <channel-parameters>0.09188934965130247 0.07993897914058956 0.08307787794459194 9.783752216852164e-06 0.12009808951405311 0.10861110748511732 0.0678589006362367</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="0.19136349467197095" sigma-channel="0.21879415325798726" sigma-noise="0.3302689828720116" total="0.4399641685867864">
        <stand>4.992987602843908e-07 1.3498592646275528e-05 0.1424767824470788 3.248555102521995e-05 2.3772766254431264e-21 0.07321989996906812 0.10371211227228884 0.014247678244707873</stand>
        <channel-parameters>0.090161592731767 0.1110491087743546 0.113713754455622 0.0582262049228222 0.061615371197393416 0.08539497043582191 1.7341761705776767e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="0.2062943348811818" sigma-channel="0.22916370795022378" sigma-noise="0.3000860077708409" total="0.4302615131584579">
        <stand>2.372201624441491e-06 9.550811230692337e-06 0.10085829518110136 2.298486765970423e-05 6.6832871168118084e-21 0.1038243823559009 0.14664150143608334 0.010085829518110134</stand>
        <channel-parameters>0.09182989101320146 0.07988670402062006 0.0829703226723418 4.424189545352635e-05 0.12006492324245432 0.10861696711390484 0.06785339297915381</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="0.24280520098324038" sigma-channel="0.21666053982451952" sigma-noise="0.29901595181361873" total="0.441935170110468">
        <stand>1.7895007858864009e-06 1.1194810396602325e-09 8.279802802034784e-05 2.6941296317780825e-09 1.4712202512176328e-21 0.2196590827944634 0.10346132631633873 8.279802802035752e-06</stand>
        <channel-parameters>0.08986127804837765 2.5101159614829924e-05 9.45415837382142e-06 0.14839924627442472 0.0241112715428647 0.08234991053358082 0.09737321002203411</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="0.2059984253000794" sigma-channel="0.2291458464321326" sigma-noise="0.3442280965642381" total="0.46199150709450204">
        <stand>2.499559656193738e-06 9.55641040696038e-06 0.1008503667919689 2.2998342570098308e-05 5.346629693449446e-21 0.10351039618687027 0.14645287308194946 0.010085036679196887</stand>
        <channel-parameters>0.09188934965130247 0.07986386639264968 0.08307787794459194 9.783752216852164e-06 0.12009808951405311 0.10848013583317707 0.06776801847308055</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="0.19126106778870103" sigma-channel="0.21866499755488683" sigma-noise="0.3302689828720116" total="0.43985540607643536">
        <stand>4.992987602843908e-07 1.3498592646275528e-05 0.14252408815448447 3.248555102521995e-05 6.970354482903052e-21 0.07310252807233003 0.10354017742898661 0.014252408815448446</stand>
        <channel-parameters>0.090161592731767 0.11090339348371948 0.113713754455622 0.0582262049228222 0.061615371197393416 0.0852534019098417 1.6384241705707357e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="0.20605074866257905" sigma-channel="0.22903847370022673" sigma-noise="0.3000860077708409" total="0.43007806909813473">
        <stand>2.372201624441491e-06 9.55081123069234e-06 0.1007911996759238 2.298486765970423e-05 6.6832871168118084e-21 0.10371034794726718 0.14642615728237754 0.010079119967592379</stand>
        <channel-parameters>0.09182989101320146 0.07981814174691866 0.0829703226723418 4.424189545352635e-05 0.12006492324245432 0.10845746227637813 0.06776632261791637</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="0.9721203039554352" sigma-channel="0.5397590890582004" sigma-noise="0.29901595181361873" total="1.1514201227277343">
        <stand>1.789500785886401e-06 1.119481039661138e-09 2.4153472043297365e-05 2.6941296317786744e-09 1.2487430424969176e-20 0.8794741718442443 0.4141775776510144 2.415347204325864e-06</stand>
        <channel-parameters>0.08986127804837767 1.9925213717652502e-05 9.45415837382142e-06 0.14839924627442472 0.024111271542864698 0.3296641139152878 0.38984959500847516</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="0.8245825386818016" sigma-channel="0.6277862245658924" sigma-noise="0.3442280965642381" total="1.0920370366053802">
        <stand>2.499559656193738e-06 9.55641040696038e-06 0.4035689131292566 2.29983425700983e-05 5.31074627268804e-21 0.41442322317173313 0.5862535358081923 0.04035689131292564</stand>
        <channel-parameters>0.09188934965130247 0.3196432474404485 0.08307787794459194 9.783752216852167e-06 0.12009808951405311 0.434247972462559 0.2712992793002125</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="0.7653002406440884" sigma-channel="0.5847177200942869" sigma-noise="0.3302689828720116" total="1.0181634797857728">
        <stand>4.992987602843908e-07 1.3498592646275528e-05 0.5699780889123238 3.248555102521995e-05 1.4712202512176328e-21 0.29270354203116533 0.414590546824202 0.05699780889123236</stand>
        <channel-parameters>0.09016159273176702 0.44397786216146573 0.11371375445562201 0.05822620492282219 0.06161537119739341 0.3413675289543174 6.793076682300792e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="0.8248119436849096" sigma-channel="0.6276350670445537" sigma-noise="0.3000860077708409" total="1.0790236938497417">
        <stand>2.372201624441491e-06 9.55081123069234e-06 0.4033325366682561 2.2984867659704236e-05 8.360837037407523e-21 0.4151264778106529 0.5862429895137747 0.04033325366682562</stand>
        <channel-parameters>0.09182989101320146 0.31944397267192814 0.08297032267234179 4.424189545352635e-05 0.12006492324245432 0.43422861119932943 0.2712829663747591</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="0.9717604877822693" sigma-channel="0.5395914139438992" sigma-noise="0.29901595181361873" total="1.1510377400658134">
        <stand>1.789500785886401e-06 1.1194810396598445e-09 0.00011798205546343255 2.6941296317802055e-09 1.2918031474106045e-21 0.8791390355776877 0.4140446686967504 1.1798205546347127e-05</stand>
        <channel-parameters>0.08986127804837767 5.211698361427084e-05 9.45415837382142e-06 0.14839924627442472 0.024111271542864698 0.32955832520290185 0.3897068930403396</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="0.824346998744062" sigma-channel="0.6276181126808488" sigma-noise="0.3442280965642381" total="1.091762543856333">
        <stand>2.499559656193738e-06 9.55641040696038e-06 0.40350193601989304 2.2998342570098298e-05 5.31074627268804e-21 0.41427056780203225 0.5860767184160347 0.04035019360198929</stand>
        <channel-parameters>0.09188934965130247 0.3195681346925086 0.08307787794459194 9.783752216852167e-06 0.12009808951405311 0.43411700081061866 0.2712083971370564</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="0.7651978129007347" sigma-channel="0.5845244313246941" sigma-noise="0.3302689828720116" total="1.0179754931877476">
        <stand>4.992987602843908e-07 1.3498592646275528e-05 0.5700253934939292 3.248555102521995e-05 2.6194897155826145e-21 0.2925861701344273 0.41441861198089974 0.057002539349392915</stand>
        <channel-parameters>0.09016159273176702 0.4438321468708306 0.11371375445562201 0.05822620492282219 0.06161537119739341 0.3412259604283371 6.697324682292764e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="0.8245683582502222" sigma-channel="0.6274521869893811" sigma-noise="0.3000860077708409" total="1.0787311233319752">
        <stand>2.372201624441491e-06 9.55081123069234e-06 0.4032654427598445 2.298486765970423e-05 1.0657375966137486e-20 0.4150124434020193 0.5860276453600689 0.04032654427598444</stand>
        <channel-parameters>0.09182989101320146 0.31937541039822676 0.08297032267234179 4.424189545352635e-05 0.12006492324245432 0.4340691063618026 0.2711958960135217</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="2.916001088515585" sigma-channel="1.5414557889903722" sigma-noise="0.29901595181361873" total="3.3118814648285664">
        <stand>1.7895007858864017e-06 1.1194810396610653e-09 6.968954479521631e-05 2.69412963177633e-09 8.719671245021581e-21 2.638087379266176 1.2423998239987788 6.968954479516598e-06</stand>
        <channel-parameters>0.0898612780483777 9.19674110494444e-05 9.454158373821418e-06 0.14839924627442475 0.024111271542864698 0.9888865530334772 1.1694060830572903</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="2.4735120702689826" sigma-channel="1.8188605185233844" sigma-noise="0.3442280965642381" total="3.089499721649727">
        <stand>2.4995596561937384e-06 9.55641040696038e-06 1.2106397554770898 2.2998342570098308e-05 8.289070195884712e-21 1.2431170141454986 1.758583790032419 0.121063975547709</stand>
        <channel-parameters>0.09188934965130242 0.9588546295734054 0.08307787794459194 9.783752216852169e-06 0.12009808951405308 1.3026129457357363 0.8138069557374815</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="2.2957982803544055" sigma-channel="1.688313305562175" sigma-noise="0.3302689828720116" total="2.868827140638459">
        <stand>4.992987602843907e-07 1.3498592646275533e-05 1.7099815761222097 3.2485551025219944e-05 6.781966523905674e-21 0.877993254196758 1.2435997056293036 0.17099815761222092</stand>
        <channel-parameters>0.09016159273176705 1.331787871193762 0.11371375445562203 0.05822620492282217 0.0616153711973934 1.0239610183369714 0.00020283478046891038</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="2.4741922393892413" sigma-channel="1.8184565436387148" sigma-noise="0.3000860077708409" total="3.085200649976635">
        <stand>2.372201624441491e-06 9.550811230692337e-06 1.2099305092831807 2.298486765970423e-05 1.0765026228421704e-20 1.2452653990233253 1.7585136243876185 0.12099305092831801</stand>
        <channel-parameters>0.09182989101320144 0.9582633557420828 0.08297032267234179 4.424189545352637e-05 0.12006492324245427 1.3025263287604614 0.8137618287630398</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="2.915641272340127" sigma-channel="1.5412796659772834" sigma-noise="0.29901595181361873" total="3.3114826856209296">
        <stand>1.7895007858864017e-06 1.1194810396607985e-09 0.0002117962054651893 2.6941296317758996e-09 9.903824130147969e-21 2.63775224299962 1.2422669150445151 2.11796205465139e-05</stand>
        <channel-parameters>0.0898612780483777 0.00012415918094622487 9.454158373821418e-06 0.14839924627442475 0.024111271542864698 0.9887807643210915 1.1692633810891546</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="2.4732765370554124" sigma-channel="1.8186864602438422" sigma-noise="0.3442280965642381" total="3.08920867729704">
        <stand>2.4995596561937384e-06 9.55641040696038e-06 1.2105727919703586 2.29983425700983e-05 1.2918031474106045e-20 1.242964358775798 1.7584069726402614 0.12105727919703586</stand>
        <channel-parameters>0.09188934965130242 0.9587795168254657 0.08307787794459194 9.783752216852169e-06 0.12009808951405308 1.3024819740837963 0.8137160735743253</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="2.2956958453826655" sigma-channel="1.6881125002818578" sigma-noise="0.3302689828720116" total="2.868626993731044">
        <stand>4.992987602843907e-07 1.3498592646275532e-05 1.7100288710965494 3.248555102521996e-05 8.719671245021581e-21 0.8778758823000198 1.2434277707860013 0.17100288710965494</stand>
        <channel-parameters>0.09016159273176705 1.3316421559031266 0.11371375445562203 0.05822620492282217 0.0616153711973934 1.0238194498109912 0.0002018772604688241</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="2.473948660684617" sigma-channel="1.8182671997876627" sigma-noise="0.3000860077708409" total="3.0848937092850894">
        <stand>2.372201624441491e-06 9.550811230692339e-06 1.2098634290011219 2.2984867659704225e-05 1.0442075441569052e-20 1.2451513646146912 1.7582982802339124 0.12098634290011213</stand>
        <channel-parameters>0.09182989101320144 0.9581947934683814 0.08297032267234179 4.424189545352637e-05 0.12006492324245427 1.3023668239229345 0.8136747584018024</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="5.831822267599853" sigma-channel="3.0678599406216347" sigma-noise="0.29901595181361873" total="6.5963115538597386">
        <stand>1.789500785886401e-06 1.1194810396609683e-09 0.00021048114137084097 2.694129631776976e-09 3.660108917663379e-21 5.276007190399075 2.484733193520426 2.1048114137074028e-05</stand>
        <channel-parameters>0.08986127804837764 0.00020003070704732972 9.454158373821422e-06 0.14839924627442466 0.024111271542864687 1.9777202117107628 2.338740815130512</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="4.946906362117378" sigma-channel="3.625337744564106" sigma-noise="0.3442280965642381" total="6.142755839212787">
        <stand>2.4995596561937384e-06 9.55641040696038e-06 2.421246006242293 2.2998342570098308e-05 1.0549725703853269e-20 2.4861577006061473 3.5170791713687595 0.24212460062422925</stand>
        <channel-parameters>0.09188934965130245 1.9176717027728414 0.08307787794459198 9.783752216852169e-06 0.12009808951405314 2.605160405645503 1.627568470393385</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="4.591545352150101" sigma-channel="3.3639544005343747" sigma-noise="0.3302689828720116" total="5.70153975087196">
        <stand>4.99298760284391e-07 1.3498592646275533e-05 3.4199868159467295 3.248555102521995e-05 5.5978136387792865e-21 1.755927822445147 2.487113443836957 0.3419986815946729</stand>
        <channel-parameters>0.090161592731767 2.663502884742207 0.11371375445562203 0.058226204922822204 0.0616153711973934 2.0478512524109536 0.00040519080093771544</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="4.948262677529375" sigma-channel="3.624534592413618" sigma-noise="0.3000860077708409" total="6.141059041361919">
        <stand>2.3722016244414912e-06 9.550811230692339e-06 2.4198274554267725 2.2984867659704222e-05 9.257922556442665e-21 2.4904737808423336 3.516919576698384 0.24198274554267732</stand>
        <channel-parameters>0.09182989101320144 1.9164924303473154 0.08297032267234183 4.424189545352637e-05 0.12006492324245434 2.6049729051021595 1.6274801223454607</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="5.8314624514195605" sigma-channel="3.067682958514" sigma-noise="0.29901595181361873" total="6.595911127032599">
        <stand>1.789500785886401e-06 1.119481039660726e-09 0.0003524903591499704 2.6941296317775502e-09 9.042622031874231e-21 5.275672054132518 2.4846002845661626 3.5249035914986975e-05</stand>
        <channel-parameters>0.08986127804837764 0.0002322224769440144 9.454158373821422e-06 0.14839924627442466 0.024111271542864687 1.9776144229983763 2.3385981131623765</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="4.946670851602687" sigma-channel="3.6251630958928445" sigma-noise="0.3442280965642381" total="6.142463102728684">
        <stand>2.4995596561937384e-06 9.556410406960379e-06 2.421179088652605 2.29983425700983e-05 1.0549725703853269e-20 2.486005045236445 3.516902353976601 0.24211790886526044</stand>
        <channel-parameters>0.09188934965130245 1.9175965900249012 0.08307787794459198 9.783752216852169e-06 0.12009808951405314 2.605029433993562 1.6274775882302284</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="4.591442892780779" sigma-channel="3.3637528447574376" sigma-noise="0.3302689828720116" total="5.701338320019976">
        <stand>4.99298760284391e-07 1.3498592646275532e-05 3.4200340784907874 3.2485551025219944e-05 7.104917310758325e-21 1.7558104505484091 2.4869415089936537 0.3420034078490788</stand>
        <channel-parameters>0.090161592731767 2.663357169451571 0.11371375445562203 0.058226204922822204 0.0616153711973934 2.047709683884973 0.00040423328093775005</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="4.948019121543677" sigma-channel="3.624344606828298" sigma-noise="0.3000860077708409" total="6.140750659998098">
        <stand>2.3722016244414912e-06 9.550811230692337e-06 2.4197604211418304 2.2984867659704236e-05 1.0334425179284836e-20 2.4903597464336995 3.5167042325446785 0.2419760421141831</stand>
        <channel-parameters>0.09182989101320144 1.916423868073614 0.08297032267234183 4.424189545352637e-05 0.12006492324245434 2.6048134002646326 1.627393051984224</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="1.1249694867782925e-07" sigma-stand="1.8625556150087082e-07" bound="7.389177919475947e-10" sigma-canonical="5.815266959983741e-07" sigma-bias-instability="3.9325381757645926e-07" sigma-total="4.4943883086609894e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="7.01088202021122e-07" sigma-stand="7.4668739420608375e-06" bound="5.981843113153341e-05" sigma-canonical="7.6158634397598235e-06" sigma-bias-instability="1.3483644966349226e-06" sigma-total="7.6199618076094e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="6.551332026210572e-07" sigma-stand="6.6897811986157486e-06" bound="5.981842069226382e-05" sigma-bias-instability="1.2599817693094553e-06" sigma-total="6.83885414799303e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="7.250285616892247e-07" sigma-stand="8.030852820599744e-06" bound="3.594316292805894e-08" sigma-bias-instability="1.3944076751480018e-06" sigma-total="8.183192299213777e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.7732983191791955e-08" sigma-stand="2.9571123732297345e-08" bound="4.410123932651052e-11" sigma-canonical="1.02616446267886e-07" sigma-bias-instability="6.220638149688229e-08" sigma-total="7.112344163921537e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.8413109824162888e-08" sigma-stand="3.72871042580934e-08" bound="7.3594101304814e-11" sigma-canonical="1.0261643845453228e-07" sigma-bias-instability="6.447794067900106e-08" sigma-total="7.67253256203934e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.746470529616781e-08" sigma-stand="3.524964197562295e-08" bound="6.528870677801977e-11" sigma-canonical="1.0261644360299782e-07" sigma-bias-instability="6.093047721956354e-08" sigma-total="7.25263830939841e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.0256030582638538e-06" sigma-stand="1.1361127498775811e-05" bound="5.084632362391595e-08" sigma-canonical="1.1567239515589434e-05" sigma-bias-instability="1.9724861221588797e-06" sigma-total="1.1576604907254521e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="6.551684574603786e-07" sigma-stand="6.689414897305341e-06" bound="5.981842069545531e-05" sigma-canonical="7.407157604811221e-06" sigma-bias-instability="1.260049573005778e-06" sigma-total="6.838511702291201e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="1.1293840557857187e-07" sigma-stand="2.0916543451298567e-07" bound="8.898117244965339e-10" sigma-canonical="6.066972909776687e-07" sigma-bias-instability="3.930384187221821e-07" sigma-total="4.593304486328655e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="7.279269565793016e-07" sigma-stand="7.762477000080605e-06" bound="8.900087879193069e-05" sigma-canonical="7.973377665609452e-06" sigma-bias-instability="1.3937458871171965e-06" sigma-total="7.920129697722841e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="6.875060083384443e-07" sigma-stand="6.56581113479554e-06" bound="9.554192502567882e-08" sigma-bias-instability="1.3163527804054607e-06" sigma-total="6.731665842255373e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="6.747018415583279e-07" sigma-stand="1.0674257031256776e-05" bound="6.668451397985547e-08" sigma-bias-instability="1.2918369242832374e-06" sigma-total="1.0773292365070137e-05"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8213172157929304e-08" sigma-stand="3.122680056178859e-08" bound="1.2127211970367813e-10" sigma-canonical="1.0705806970313014e-07" sigma-bias-instability="6.366736697283836e-08" sigma-total="7.321452267572438e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7802570331109867e-08" sigma-stand="3.828801371561066e-08" bound="7.467089086546067e-11" sigma-canonical="1.0705806237611595e-07" sigma-bias-instability="6.21723088393714e-08" sigma-total="7.51551694236603e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7815824601019777e-08" sigma-stand="3.861549281873453e-08" bound="6.253259246371405e-11" sigma-canonical="1.0705806370232038e-07" sigma-bias-instability="6.17071742313243e-08" sigma-total="7.494221269393539e-08"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="6.747018415583277e-07" sigma-stand="1.0674257031256774e-05" bound="6.668451397985545e-08" sigma-canonical="1.0760791894729707e-05" sigma-bias-instability="1.291836924283237e-06" sigma-total="1.0773292365070133e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="6.875059692963509e-07" sigma-stand="6.565810884784102e-06" bound="9.554191832119699e-08" sigma-canonical="6.327924698512114e-06" sigma-bias-instability="1.3163527056524143e-06" sigma-total="6.731665579798651e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="1.1159884000260867e-07" sigma-stand="1.8751104821998653e-07" bound="4.3521061792714997e-10" sigma-canonical="6.419590251116076e-07" sigma-bias-instability="3.9456856535454507e-07" sigma-total="4.5088695596615993e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="6.499246373086641e-07" sigma-stand="7.652758494557051e-06" bound="5.936331309039658e-05" sigma-canonical="7.849702053777472e-06" sigma-bias-instability="1.2893914948179856e-06" sigma-total="7.787788199296696e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="6.955175621419518e-07" sigma-stand="4.5013177619957854e-06" bound="5.9363295271550185e-05" sigma-bias-instability="1.3798437163147459e-06" sigma-total="4.7591569584496695e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="7.191952747414343e-07" sigma-stand="8.319497505162014e-06" bound="2.331960106215801e-08" sigma-bias-instability="1.4268181464956193e-06" sigma-total="8.471545939483336e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.7604510689605154e-08" sigma-stand="2.979908885684315e-08" bound="5.851888444601714e-11" sigma-canonical="1.1328036208163851e-07" sigma-bias-instability="6.193145558715094e-08" sigma-total="7.094652693727652e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7326336376031956e-08" sigma-stand="3.4519719541642e-08" bound="5.850692362184461e-11" sigma-canonical="1.1328035677640056e-07" sigma-bias-instability="6.160423094930061e-08" sigma-total="7.271103245246758e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.825248307489592e-08" sigma-stand="3.7454992342341367e-08" bound="6.363717557992082e-11" sigma-canonical="1.13280350603439e-07" sigma-bias-instability="6.462135796438807e-08" sigma-total="7.688920272005552e-08"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.0167244106626235e-06" sigma-stand="1.1760684959611006e-05" bound="3.2966123563959435e-08" sigma-canonical="1.2051106970485536e-05" sigma-bias-instability="2.0170889465847607e-06" sigma-total="1.1975645580297216e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="6.955010276748152e-07" sigma-stand="4.501715924713175e-06" bound="5.936329526977708e-05" sigma-canonical="5.079389133896843e-06" sigma-bias-instability="1.3798109134343595e-06" sigma-total="4.759521625452024e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="1.1167566443642949e-07" sigma-stand="2.091722760261535e-07" bound="1.3063728895816304e-09" sigma-canonical="5.81741612278793e-07" sigma-bias-instability="3.930111126907567e-07" sigma-total="4.5900133963171183e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="7.196877054017037e-07" sigma-stand="7.763076429590206e-06" bound="8.878476820039712e-05" sigma-canonical="7.959668761008014e-06" sigma-bias-instability="1.3934545692108313e-06" sigma-total="7.919912984460116e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="6.799276772648317e-07" sigma-stand="6.5603725210729664e-06" bound="4.254545729833215e-08" sigma-bias-instability="1.3164714684011021e-06" sigma-total="6.725614201593351e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="6.67155876126166e-07" sigma-stand="1.0674453530642342e-05" bound="8.789204556920461e-08" sigma-bias-instability="1.2917427947192916e-06" sigma-total="1.0773005828857686e-05"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8009534451529118e-08" sigma-stand="3.123223964096921e-08" bound="6.331804653667519e-11" sigma-canonical="1.0265438094102055e-07" sigma-bias-instability="6.366294375019373e-08" sigma-total="7.316260336464302e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7603523452614458e-08" sigma-stand="3.8287767400343274e-08" bound="1.0347073298981059e-10" sigma-canonical="1.0265437319825786e-07" sigma-bias-instability="6.216798946360696e-08" sigma-total="7.510456766666513e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7616629507957776e-08" sigma-stand="3.861577426072188e-08" bound="9.383444747419066e-11" sigma-canonical="1.0265437410915651e-07" sigma-bias-instability="6.170288716105807e-08" sigma-total="7.489172144493638e-08"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="6.67155876126166e-07" sigma-stand="1.0674453530642342e-05" bound="8.789204556920461e-08" sigma-canonical="1.0754794348787506e-05" sigma-bias-instability="1.2917427947192916e-06" sigma-total="1.0773005828857686e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="6.799275886081314e-07" sigma-stand="6.56037159295785e-06" bound="4.254545208655897e-08" sigma-canonical="6.311475589277115e-06" sigma-bias-instability="1.3164712967445863e-06" sigma-total="6.7256132537182926e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9564488287671053e-05" current="1e-10" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.003333332181604045" current="1e-05" limiting-channel="G3" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.3941318815453873" current="4.84813681109536e-06" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.004825549571068745" current="1.454441043328608e-05" limiting-channel="G1" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.002908876843689286" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.003333317331565835" current="1e-06" limiting-channel="G3" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
