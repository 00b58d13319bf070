<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="cb7890e442921405e0f521242e6540466e2cb733e3fa93fa9fffb13f41c3f7c3">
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.539230920811096" noise-sigma="4.474242306928127" condition-number="13.997208811617595" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.42330590765588555" quantisation-floor="7.019006644447716e-173" adequacy-chi2="49.7684038235302" adequacy-dof="105" adequacy-p="0.9999990507390263" adequate="true">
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
      <coefficients>-1.2349037473844195 -0.03823595583507289 0.06599645351536632 -0.12727166714080326 141421.43243908562 -141337.90685396327 60.06939762862642 7.3289074385811075 -14.376046928130384 -0.3885782148763046 7.127266279435921 0.004684624418579449 0.046447338438244556 12.684511594041467 -38.20181435620997 0.3436902495031173 38.927798863809436 -1.0791539869196933 0.006067744447499762 -13.006402548867335 0.15195802813433834 0.3490097848410678 -0.0015485709847927681</coefficients>
      <covariance>
        <row>0.008075049623420613 0.0004787224318601684 0.00013584809647452126 0.000262320529444861 3.1011884669415346e-05 7.907686611075821e-05 1.8304582518920534e-05 -0.0031788221821083657 0.00012318843911255089 0.0038142243090036917 -0.0030978652345437065 -0.00011100137260842201 -0.0037393669604262165 -1.4230690209903623e-05 3.265845023931577e-05 4.599779200861495e-05 3.0100430657891398e-05 -5.663507634490628e-05 -2.0039137019495504e-05 -1.3120401883078006e-05 1.3728569915278338e-06 4.602902992638686e-05 -4.566676790607544e-06</row>
        <row>0.0004787224318601684 0.0002091866259131388 1.6055709495113433e-06 -1.749822819633062e-05 1.2890123531839262e-05 -1.993273465167199e-06 1.293160234137581e-06 -0.00014016833579921152 8.779330410200878e-05 0.0007621026168451823 0.00011745869236376558 -0.0006648976779076912 -0.00010115444677742737 -1.4942645212902913e-06 3.0647925419661307e-06 3.962865892284104e-06 2.1527731135867666e-06 -5.078479545693099e-06 -1.9476963436615712e-06 -1.2499046916283994e-06 4.87966044663144e-07 3.916021828433108e-06 -3.108487919217899e-07</row>
        <row>0.00013584809647452126 1.6055709495113433e-06 0.00019846954362858903 -2.1706264209133092e-07 -1.9858621377565123e-06 8.436018784497903e-06 -1.0687688115578734e-06 -3.820286206360426e-05 0.0013185098690280733 -0.00017269631413210421 2.3353672921818333e-05 0.0005771050872937724 7.979399424146959e-05 -6.329004615887767e-07 1.0438860985225275e-06 2.157613993372811e-06 1.3216219671321417e-06 -2.5172522155583802e-06 -1.0109697680304298e-06 -1.0150661268929703e-06 -7.24386694971494e-08 1.7479260550383094e-06 -2.0735865775000416e-07</row>
        <row>0.000262320529444861 -1.7498228196330617e-05 -2.170626420913308e-07 0.00024017767573389066 1.8015251123624372e-06 1.951848788866723e-06 1.6143272002769202e-06 -0.00014031443136968156 -0.00019618095835773015 0.001558142829350412 -8.693461514666987e-05 0.0008073738083965913 -1.4446547171000184e-05 -4.513247047473399e-07 1.1637069466506244e-06 1.603769992122603e-06 1.3141320966282215e-06 -2.3515020127991594e-06 -9.55728060100179e-07 -5.003413760260642e-07 -7.475936542684689e-07 2.0151691316570813e-06 -7.150958837260139e-07</row>
        <row>3.1011884669415346e-05 1.2890123531839262e-05 -1.9858621377565123e-06 1.8015251123624372e-06 2.0965099197210413 -0.22575709913026995 0.1897080871485018 7.526604635805004e-05 -0.0002061282010569289 0.0001024882543070999 0.0001262964785449886 -0.00015999295343105142 3.0165284231907277e-05 -0.27356058862497 0.45040718623081377 0.6729177106659999 0.3689423594408003 -0.8007986056603605 -0.349155087190185 -0.19542329328864727 0.03699295668981853 0.6459173115615969 -0.04500269874175123</row>
        <row>7.907686611075821e-05 -1.993273465167199e-06 8.436018784497903e-06 1.951848788866723e-06 -0.22575709913026995 2.0943943758530628 0.2504774903886543 -0.00014538957298891172 0.00023201066961108394 0.00011352829023339799 -6.171215455464956e-05 -0.0001543415287269433 3.7573719479647464e-05 -0.19592933377168242 0.3428027653424087 0.6255264537270513 0.4196426255127996 -0.7631252335487706 -0.2618619880087129 -0.2785735228203044 0.012983156522488855 0.5214970738354134 -0.062139695904466614</row>
        <row>1.8304582518920534e-05 1.293160234137581e-06 -1.0687688115578734e-06 1.6143272002769202e-06 0.1897080871485018 0.2504774903886543 2.676981008658959 -1.0838718487501462e-05 -5.288840425635818e-06 0.00025987299503010006 9.872479296657859e-06 -0.00025188083165459795 1.2950941841102731e-05 -0.04682136548364969 0.15800611474573456 0.1051167602191368 0.17488088801690263 -0.2819292560080112 -0.07385956482432429 -0.06221448654156047 -0.12646969350863044 0.22508150841753483 -0.1531844670965679</row>
        <row>-0.0031788221821083657 -0.00014016833579921152 -3.820286206360426e-05 -0.00014031443136968156 7.526604635805004e-05 -0.00014538957298891172 -1.0838718487501462e-05 0.058915297126224425 0.009681628179293186 -0.03478114571139096 -0.01324069667588141 0.01829851528069568 -0.006118881963768991 1.7769302565072255e-05 -4.0251454362522736e-05 -2.702247008833434e-05 -1.2826765924685389e-05 4.534915492919886e-05 8.187014761343892e-06 1.374927443879387e-05 -1.2688010843934267e-05 -2.3373450869632236e-05 2.7683359018321547e-06</row>
        <row>0.00012318843911255089 8.779330410200878e-05 0.0013185098690280733 -0.00019618095835773015 -0.0002061282010569289 0.00023201066961108394 -5.288840425635818e-06 0.009681628179293186 0.42060540348813547 0.11443782621779582 0.018079721667429636 -0.10967293876716376 -0.02999976574079231 -4.773599910547056e-06 2.7110131550401777e-05 5.436668233346873e-05 -4.5304471794612606e-05 -5.849055367517615e-05 -4.417442678506198e-05 -3.3442998868363257e-06 3.5537980903302486e-06 3.9514446520644523e-05 1.502718873572444e-08</row>
        <row>0.0038142243090036917 0.0007621026168451823 -0.00017269631413210421 0.001558142829350412 0.0001024882543070999 0.00011352829023339799 0.00025987299503010006 -0.03478114571139096 0.11443782621779582 0.6554537824650003 0.004983763406257625 -0.07058914042309285 -0.10972121623506409 -3.3222951191910144e-05 8.078793181507405e-05 0.00018847022769115121 4.478460156502494e-05 -0.0002617657973124459 -8.752891115957125e-05 -2.8576720083577383e-05 7.055234855097229e-06 0.00014456148141820413 -1.1354552375309967e-05</row>
        <row>-0.0030978652345437065 0.00011745869236376558 2.3353672921818336e-05 -8.693461514666987e-05 0.0001262964785449886 -6.171215455464956e-05 9.872479296657859e-06 -0.01324069667588141 0.018079721667429636 0.004983763406257625 0.1115936227437817 -0.02051003956007394 -0.020953397983047507 -9.4349282288638e-06 2.5774440905083464e-05 1.774772858754075e-05 2.1045342409395863e-05 -2.9273175099916875e-05 -5.661782110967335e-06 -3.099276731377853e-05 7.173901764490082e-06 1.6566969826747343e-05 -2.3933585846578163e-06</row>
        <row>-0.00011100137260842201 -0.0006648976779076912 0.0005771050872937724 0.0008073738083965913 -0.00015999295343105142 -0.0001543415287269433 -0.00025188083165459795 0.01829851528069568 -0.10967293876716376 -0.07058914042309285 -0.02051003956007394 0.6361959438704077 -0.005240939372666905 4.4888880337248026e-05 -0.0001065165768078538 -0.00025528533931812997 -7.757633532276595e-05 0.00031468098937987644 0.0001580224705826032 4.304231458289531e-05 -8.486042572578664e-05 -0.0002331696693457149 9.8198880445536e-06</row>
        <row>-0.0037393669604262165 -0.00010115444677742737 7.979399424146959e-05 -1.4446547171000184e-05 3.0165284231907277e-05 3.7573719479647464e-05 1.2950941841102731e-05 -0.006118881963768991 -0.02999976574079231 -0.10972121623506409 -0.020953397983047507 -0.005240939372666905 0.16454598462052272 -9.264873505656272e-06 1.7928709389910443e-05 6.228559373836335e-06 2.0290407738370096e-05 -3.50857836276205e-06 1.3923886429036901e-05 -5.082679003203002e-06 8.434034268650055e-07 -1.089298458092442e-05 -3.7558014994660525e-06</row>
        <row>-1.4230690209903623e-05 -1.4942645212902913e-06 -6.329004615887767e-07 -4.513247047473399e-07 -0.27356058862497 -0.19592933377168242 -0.04682136548364969 1.7769302565072255e-05 -4.773599910547056e-06 -3.3222951191910144e-05 -9.4349282288638e-06 4.4888880337248026e-05 -9.264873505656272e-06 0.08322094194796358 -0.11279427485559619 -0.19669310685712232 -0.1056155471627478 0.21431246297261897 0.10204216979966434 0.04872277898185231 0.004851944852953046 -0.1756543664102149 0.01112697042131025</row>
        <row>3.265845023931577e-05 3.0647925419661307e-06 1.0438860985225275e-06 1.1637069466506244e-06 0.45040718623081377 0.3428027653424087 0.15800611474573456 -4.0251454362522736e-05 2.7110131550401777e-05 8.078793181507405e-05 2.5774440905083464e-05 -0.0001065165768078538 1.7928709389910443e-05 -0.11279427485559619 0.652718674602239 0.9576761701262156 0.3700404001861917 -0.9333949048839822 -0.7375884920549431 -0.12395776777612184 -0.10348071922390972 0.5485066760259084 -0.039526002219336005</row>
        <row>4.599779200861495e-05 3.962865892284104e-06 2.157613993372811e-06 1.603769992122603e-06 0.6729177106659999 0.6255264537270513 0.10511676021913677 -2.702247008833434e-05 5.436668233346873e-05 0.00018847022769115121 1.774772858754075e-05 -0.00025528533931812997 6.228559373836335e-06 -0.19669310685712232 0.9576761701262156 9.661837309176587 1.1483308351478538 -6.666083500245653 -8.093325094548787 -0.19675625846231634 -3.6059602485559883 5.08443937429367 -0.1312427609722874</row>
        <row>3.0100430657891398e-05 2.152773113586766e-06 1.3216219671321417e-06 1.3141320966282215e-06 0.3689423594408003 0.4196426255127996 0.17488088801690263 -1.2826765924685389e-05 -4.5304471794612606e-05 4.478460156502494e-05 2.1045342409395863e-05 -7.757633532276595e-05 2.0290407738370096e-05 -0.1056155471627478 0.3700404001861917 1.1483308351478538 0.6141506676251638 -0.8982182635808778 -0.9022105932856406 -0.10512953867032772 -0.3386045524848583 0.7054481480993231 -0.04423731539794606</row>
        <row>-5.663507634490628e-05 -5.078479545693098e-06 -2.5172522155583802e-06 -2.351502012799159e-06 -0.8007986056603605 -0.7631252335487706 -0.2819292560080112 4.534915492919886e-05 -5.849055367517615e-05 -0.0002617657973124459 -2.9273175099916875e-05 0.00031468098937987644 -3.508578362762049e-06 0.21431246297261897 -0.9333949048839822 -6.666083500245653 -0.8982182635808778 5.767411762977578 5.669786636857246 0.2310663185673397 2.327935906044908 -3.8400777961259034 0.12421622371772613</row>
        <row>-2.0039137019495504e-05 -1.9476963436615712e-06 -1.0109697680304298e-06 -9.55728060100179e-07 -0.349155087190185 -0.2618619880087129 -0.07385956482432428 8.18701476134389e-06 -4.417442678506198e-05 -8.752891115957125e-05 -5.661782110967335e-06 0.0001580224705826032 1.3923886429036901e-05 0.10204216979966434 -0.7375884920549431 -8.093325094548787 -0.9022105932856406 5.669786636857246 7.364425173263395 0.10575833052131509 3.076776589429342 -4.159245477764385 0.07199001861528802</row>
        <row>-1.3120401883078006e-05 -1.2499046916283994e-06 -1.0150661268929703e-06 -5.003413760260642e-07 -0.19542329328864727 -0.2785735228203044 -0.06221448654156047 1.374927443879387e-05 -3.3442998868363257e-06 -2.8576720083577383e-05 -3.099276731377853e-05 4.304231458289531e-05 -5.082679003203002e-06 0.04872277898185231 -0.12395776777612184 -0.19675625846231634 -0.10512953867032772 0.2310663185673397 0.10575833052131509 0.11207642873461474 -0.0032956761859730347 -0.1687851200151681 0.015463680719373376</row>
        <row>1.3728569915278338e-06 4.879660446631441e-07 -7.24386694971494e-08 -7.475936542684689e-07 0.03699295668981853 0.012983156522488853 -0.12646969350863044 -1.2688010843934267e-05 3.5537980903302486e-06 7.055234855097226e-06 7.173901764490082e-06 -8.486042572578664e-05 8.434034268650057e-07 0.004851944852953046 -0.10348071922390972 -3.6059602485559883 -0.3386045524848583 2.327935906044908 3.0767765894293415 -0.003295676185973035 2.0182728678333666 -1.9744577875616425 0.03480627528760027</row>
        <row>4.602902992638686e-05 3.916021828433108e-06 1.7479260550383094e-06 2.015169131657081e-06 0.6459173115615969 0.5214970738354134 0.22508150841753483 -2.3373450869632236e-05 3.9514446520644523e-05 0.00014456148141820413 1.6566969826747343e-05 -0.0002331696693457149 -1.089298458092442e-05 -0.1756543664102149 0.5485066760259084 5.08443937429367 0.7054481480993231 -3.8400777961259034 -4.159245477764385 -0.1687851200151681 -1.9744577875616425 3.3887764736037322 -0.11038492353308628</row>
        <row>-4.566676790607544e-06 -3.108487919217899e-07 -2.0735865775000416e-07 -7.150958837260139e-07 -0.04500269874175124 -0.062139695904466614 -0.1531844670965679 2.7683359018321547e-06 1.5027188735724467e-08 -1.1354552375309967e-05 -2.3933585846578163e-06 9.8198880445536e-06 -3.7558014994660525e-06 0.01112697042131025 -0.039526002219336005 -0.1312427609722874 -0.04423731539794606 0.12421622371772613 0.07199001861528802 0.015463680719373376 0.03480627528760027 -0.11038492353308628 0.09543503195696607</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="14.54281071769996" rms-held-out="15.459991944327303" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="13.711478918090673" rms-held-out="17.46799881301474" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.538303300165257" rms-held-out="4.558546639277258" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.5877550570416483" rms="4.227180621534645" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.8494092093913981" rms="4.8944122226268325" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.14217475008012848" rms="4.249375090476286" flagged="false"/>
        <position-residual position="S04" samples="200" mean="1.0250104597936431" rms="4.710684286033864" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9575625003145678" rms="4.279547399201076" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.6097968865917309" rms="4.399002982824286" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.38763268934812345" rms="4.59785103084596" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.20039827923332165" rms="4.418929108994585" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.11567309476409449" rms="4.364089855267912" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.9349887044262797" rms="4.247187761025492" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.6894196627993505" rms="4.600782484692616" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.08508148650649083" rms="4.451181175749439" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.27461217338828536" rms="4.3760012392334895" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.5297961472654391" rms="4.7685908775714125" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.2791342524076228" rms="4.6671930462395865" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.689725956286316" rms="4.148653021737908" flagged="false"/>
        <position-residual position="S17" samples="200" mean="-0.034828093850033603" rms="4.5109658606690015" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.2982555048640183" rms="4.886978242859456" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.11391840499948991" rms="4.600407851810275" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.3776541833074303" rms="4.605325469732795" flagged="false"/>
        <position-residual position="S21" samples="200" mean="0.7308890666731243" rms="4.281424859527761" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.1769370247298223" rms="4.4495035353082075" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.020364438322022504" rms="4.55504003389083" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.5775383462400594" rms="4.46433931745535" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.07361680101894308" rms="4.538842237428852" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.24294103453939897" rms="4.476194854714396" flagged="false"/>
        <position-residual position="D003" samples="360" mean="0.5229211647165357" rms="4.483545707993304" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.39326254892512225" rms="4.327796885565977" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.5834949877753388" rms="4.3454038687088605" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.1821242950099986" rms="4.230109825827342" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.1307070876355283" rms="4.571805170407568" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.33303472690749913" rms="4.498030085459081" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="0.3642718831633829" rms="4.663321446794542" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.7598340781623847" rms="4.484561429923725" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.05362977389449952" rms="4.4560398945634665" flagged="false"/>
        <position-residual position="D012" samples="360" mean="0.21059587658237433" rms="4.494172261990862" flagged="false"/>
        <position-residual position="D013" samples="120" mean="1.4606925072148442" rms="4.873640212596153" flagged="false"/>
        <position-residual position="D014" samples="120" mean="1.0071076618332881" rms="5.0473273118132465" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.46622401900822297" rms="4.736407359730123" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.37316083832411095" rms="4.025203064072116" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.19449039896244358" rms="4.60413773084587" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.606249611468229" rms="4.5291191032087035" flagged="false"/>
        <position-residual position="D019" samples="360" mean="-0.6427234600196243" rms="4.313915700926155" flagged="false"/>
        <position-residual position="D020" samples="360" mean="0.17540673477196833" rms="4.405447818997064" flagged="false"/>
        <position-residual position="D021" samples="120" mean="1.0095533375570085" rms="4.6200976669035825" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.12718730996130034" rms="4.470462704358631" flagged="false"/>
        <position-residual position="D023" samples="60" mean="2.541011733643245" rms="5.550435274717686" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-2.959327452990692" rms="5.342706743531227" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.028526300302473828" rms="4.671390648152687" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.03362476083384536" rms="4.474905095286465" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.1361705511517357" rms="4.252716102133935" flagged="false"/>
        <position-residual position="D028" samples="360" mean="0.002573448080511298" rms="4.629826760420014" flagged="false"/>
        <position-residual position="D029" samples="120" mean="1.7516103133384604" rms="4.663953107483983" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-1.8624243839003611" rms="5.120519785033745" flagged="false"/>
        <position-residual position="D031" samples="60" mean="2.1811531868297607" rms="5.366959371966888" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-2.61130907619372" rms="4.82406564764591" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="0.6646481400572926" rms="4.5032237533939075" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.37695970216697017" rms="4.475657430811349" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.03327426629602925" rms="4.509282990453831" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.7999472657193074" rms="4.78799273357548" flagged="false"/>
        <position-residual position="D037" samples="120" mean="1.0283566425769877" rms="4.848469990335137" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-1.4494694626320594" rms="4.595130618231429" flagged="false"/>
        <position-residual position="D039" samples="60" mean="2.8834684246239703" rms="5.476087556440246" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-1.293523972644607" rms="4.858021974210164" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="0.17736758594868451" rms="4.358304052880088" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="-0.37824483938738096" rms="4.429660169155125" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.08632147086828823" rms="4.344124944592686" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.3776714006910211" rms="4.639189369573921" flagged="false"/>
        <position-residual position="D045" samples="120" mean="2.1645686871261063" rms="5.109991113687241" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-1.307581751722097" rms="4.599151432343719" flagged="false"/>
        <position-residual position="D047" samples="60" mean="1.5455006065284351" rms="5.1507748178478705" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-2.3941267509841992" rms="5.337021466260867" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.0179709208960932" rms="4.573460512368822" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.01678639980131358" rms="4.544570326598224" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.22829981403384636" rms="4.413103210734402" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.5528769490423606" rms="4.648555207384555" flagged="false"/>
        <position-residual position="D053" samples="120" mean="-0.4830829858332848" rms="4.902915774802746" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.13180535332283227" rms="4.9622280888431956" flagged="false"/>
        <position-residual position="D055" samples="60" mean="1.237484411597606" rms="4.5644077216809" flagged="false"/>
        <position-residual position="D056" samples="60" mean="1.158850679977391" rms="4.271403799618449" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="-0.1403281894963584" rms="4.517742407902352" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.348813947824965" rms="4.573521827027609" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.03298069574520923" rms="4.447892661520915" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.7536598371225409" rms="4.792644022080729" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.19536599962157197" rms="4.313687365446123" flagged="false"/>
        <position-residual position="D062" samples="120" mean="0.19017554126912728" rms="4.224352940751215" flagged="false"/>
        <position-residual position="D063" samples="60" mean="-0.1301242167246528" rms="4.92029811420536" flagged="false"/>
        <position-residual position="D064" samples="60" mean="-0.14846000709803775" rms="4.423489278214815" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="-0.14771658660538378" rms="4.490179137282114" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="-0.005391590453655226" rms="4.639202604867958" flagged="false"/>
        <position-residual position="D067" samples="360" mean="0.5531364223643322" rms="4.473039847298849" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.12878816953889327" rms="4.452814440389654" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.5599002936214674" rms="4.7095337455594395" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.15743784728692845" rms="4.645528656845676" flagged="false"/>
        <position-residual position="D071" samples="60" mean="-0.07122310984414071" rms="5.091804714295784" flagged="false"/>
        <position-residual position="D072" samples="60" mean="-0.23896225725184195" rms="4.157051052555073" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="0.5451801141462056" rms="4.556000124717916" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.3333598871522554" rms="4.523836941375286" flagged="false"/>
        <position-residual position="D075" samples="360" mean="-0.37372351146041183" rms="4.177204853666061" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.17614366507041268" rms="4.362038681712542" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.7811988506582566" rms="4.181633405272446" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.10510376782622188" rms="4.637403946196075" flagged="false"/>
        <position-residual position="D079" samples="60" mean="-0.17129273066530004" rms="3.8591613802545846" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.03666569970664568" rms="3.733190829028216" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="0.22765090688761536" rms="4.584460444406374" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="-0.21661255864033357" rms="4.597457361731122" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.21693717326149553" rms="4.483204167625253" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.6642368014084497" rms="4.86508034650658" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.17093488676722757" rms="4.6410221271903165" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-1.2090025632840167" rms="3.928624952338572" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.38395704955473775" rms="4.3016749276905015" flagged="false"/>
        <position-residual position="D088" samples="60" mean="-0.1483222061848153" rms="3.9354972931636514" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.5143629209978826" rms="4.589584765240284" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="0.3777956127669313" rms="4.524412087622833" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.6440829421044327" rms="4.501729631647578" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.9570152262458578" rms="4.530560638165435" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.3619306969922036" rms="5.028390024574739" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.3068225576134864" rms="4.633503208102123" flagged="false"/>
        <position-residual position="D095" samples="60" mean="0.052200129139237106" rms="4.499103919481039" flagged="false"/>
        <position-residual position="D096" samples="60" mean="0.10890848538838327" rms="3.708565260120529" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="0.7189665608299651" rms="4.48592140503832" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.23236279358220635" rms="4.471526009076568" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.43425829350028966" rms="4.536845426412129" flagged="false"/>
        <position-residual position="D100" samples="360" mean="0.2495715569114454" rms="4.645913939752062" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.3639628600210152" rms="5.156021567078042" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.9952852481411014" rms="5.259141972034527" flagged="false"/>
        <position-residual position="D103" samples="60" mean="-0.740514998063837" rms="4.400762212183564" flagged="false"/>
        <position-residual position="D104" samples="60" mean="-0.39402952845583883" rms="4.834478646870407" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="6.176338780290008e-06" sigma="4.494388308660992e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="5.001473834192961e-06" sigma="3.811103959830812e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-0.0002953946027096277" sigma="6.838854147993034e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="0.0003004355381026317" sigma="8.183192299213777e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="3.68625844010665e-07" sigma="7.112344163921538e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="-5.195276330324298e-07" sigma="7.672532562039343e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="3.806842302602677e-07" sigma="7.252638309398415e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="0.0004250055441525902" sigma="1.1576604907254524e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.7851028139521601" sigma="6.838511702291203e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.507770415930401" noise-sigma="4.494261649280592" condition-number="13.997208811617595" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.30826884660120907" quantisation-floor="2.0282212012046805e-174" adequacy-chi2="51.6733034359392" adequacy-dof="105" adequacy-p="0.9999972832326003" adequate="true">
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
      <coefficients>1.00003172035277 -0.09938871683694428 0.019292497803182738 0.1362939632726414 -107.37660572157596 -74.94464556239159 200050.59590558574 0.03245997259724377 0.20327380025746436 0.42612380400885175 0.0718621296714237 0.08191212587888863 -11.673870966275379 -0.22236989826392523 -0.015739756636202164 0.0561931922883516 0.5074561845953648 -0.2845097336360593 -0.21564069154278792 -0.11692039088087733 -0.5052760189400273 0.2668906689400234 27.414296883133964</coefficients>
      <covariance>
        <row>0.008443652341484616 0.0005947413651623005 0.00016501908994563853 0.00022770427738739825 -2.436431594753647e-05 4.313085538713556e-06 -1.7527570754102905e-05 -0.002972844347103794 0.0015022140820613056 0.003174340805323078 -0.002830846516954916 -0.0004664866867474989 -0.0034656988567098417 -4.340025344126386e-06 -1.1361321198645616e-06 5.358154649191758e-06 1.676784878826494e-05 -1.2918927796548015e-05 -7.188843739820114e-06 -1.0676760112888137e-06 -9.319854806706006e-06 1.1692714999715882e-05 2.3537246906239744e-06</row>
        <row>0.0005947413651623005 0.0002468676168866516 -6.396093866017352e-07 -1.6456276847066288e-05 1.385117582576121e-06 -1.062047075693794e-07 -5.622884110040789e-06 0.00023088838091344583 0.0002348792495892987 0.000658317586399372 0.00018864337915309488 -0.0006636923995131316 -0.00022138538429041627 -5.284129861183667e-07 1.6058088651879897e-08 3.795328420357039e-07 -2.3158542332481415e-07 -1.9536776152023333e-07 -8.035179405022919e-07 3.143850465377258e-08 -7.236310465377874e-08 3.928413707048793e-07 9.783863595705267e-08</row>
        <row>0.00016501908994563853 -6.396093866017352e-07 0.00020394597727908678 -6.289277402907473e-08 -4.430729304297585e-07 4.602286658724886e-06 4.943662088542721e-07 -5.051740357507665e-05 0.0012319511491732577 -0.0002921800982123244 1.9334699087554903e-05 0.000635825857335939 -1.530367958683353e-06 -2.247645094113633e-09 -4.809766029717045e-07 3.778760192228944e-07 2.242209983747703e-07 -5.664949263467903e-07 -2.476676064076089e-07 -4.781947814763234e-07 -1.3213930964592305e-07 -2.428441133713805e-07 -4.716117694373832e-09</row>
        <row>0.00022770427738739825 -1.6456276847066288e-05 -6.289277402907473e-08 0.00021452325980625642 -9.266187934175271e-08 -4.115376090064706e-07 1.253265849853528e-05 -0.00016317641714022165 -0.00012320421980688447 0.0013805682788197975 -2.8775114583694727e-05 0.0006538483765260283 -4.816609813677712e-05 1.1375185439139612e-07 4.539243698719387e-09 -5.188212080806436e-07 -5.40800328590882e-08 -9.084446012513045e-08 -1.2252724490414007e-07 1.799443484151667e-09 -3.139993411328584e-07 -1.4808127178333572e-07 -4.4920821698099986e-07</row>
        <row>-2.436431594753647e-05 1.385117582576121e-06 -4.430729304297585e-07 -9.266187934175272e-08 1.8131168827212825 -0.28135243349006755 0.385342753898133 8.743543251438193e-06 -5.691634440378242e-05 -0.00018051939550428072 3.370268751068032e-06 6.874897431121291e-05 -2.226831522151198e-05 0.1509426055466196 0.06976857757038778 -0.15454558004035618 -1.0664360079725188 0.6816206553174942 0.21881113535056712 0.07098727157175301 0.5879722095969161 -0.6106668342645077 -0.09544194244340978</row>
        <row>4.313085538713556e-06 -1.062047075693794e-07 4.602286658724886e-06 -4.115376090064706e-07 -0.28135243349006755 4.644966620799158 -0.08447721175517328 -7.475106659323123e-07 3.202223208966886e-05 2.6028625295456793e-05 2.6762674637585992e-06 -0.0004975916873377604 2.2791231645308013e-06 -0.037158421417921916 -0.10248004873433322 0.03918809324713997 0.17825428356776732 -0.12631954350923183 -0.055433169847680853 -0.11349985746438007 -0.09938692576778861 0.014760580359636118 0.02143046989567112</row>
        <row>-1.7527570754102905e-05 -5.622884110040789e-06 4.943662088542721e-07 1.253265849853528e-05 0.385342753898133 -0.08447721175517328 2.5107593171302716 -1.077528111651474e-06 -1.609342411725042e-05 -2.5581457292050985e-05 -7.692227547653483e-07 3.82724967135116e-05 -0.0002351212600134014 0.10144369197602177 0.021145072161506087 -0.16657840589652176 -0.29201197008669677 0.22673593016822208 0.13269277828325313 0.021587670112730068 0.09222822658023541 -0.20515656022005474 -0.12719191733991783</row>
        <row>-0.002972844347103794 0.0002308883809134458 -5.051740357507665e-05 -0.00016317641714022165 8.743543251438193e-06 -7.475106659323123e-07 -1.0775281116514739e-06 0.15451714335131575 -0.031008365807920855 -0.09734944889886359 -0.04803560777249374 0.0670365387998913 -0.007579905629763348 -1.0585533201643575e-07 2.856367514588478e-06 -4.614117372308737e-05 -1.3193833529077625e-05 1.6484327653599094e-05 3.1061050926262454e-05 1.4720364801748746e-07 2.2354896936167306e-05 -2.7939238876245256e-05 1.4191571733683834e-06</row>
        <row>0.0015022140820613056 0.0002348792495892987 0.0012319511491732577 -0.00012320421980688447 -5.691634440378242e-05 3.202223208966886e-05 -1.609342411725042e-05 -0.031008365807920855 0.3234768614375222 0.10592729196360799 -0.001203620683687595 -0.08636700314398629 -0.01222393079950492 -1.0443883655926694e-05 -2.972108609165953e-05 2.8021747430930233e-05 4.162757296655712e-05 -0.00012638255231999627 -5.90405283493442e-05 -6.1165982374691185e-06 -2.4477109665127903e-05 5.835701166634498e-05 7.714542442983319e-06</row>
        <row>0.003174340805323078 0.000658317586399372 -0.0002921800982123244 0.0013805682788197975 -0.00018051939550428072 2.6028625295456793e-05 -2.5581457292050985e-05 -0.09734944889886359 0.10592729196360799 0.6500683841854438 0.020034834747149677 -0.16248109758746504 -0.048212367842400475 -3.7405901883528375e-05 -1.5787356221979607e-05 2.192422050320411e-05 0.0001339649431783089 -0.00013621610765709744 -0.0002191783754900054 -7.4469055590150435e-06 -8.897457552363776e-05 0.00014883081596690022 2.286570282656715e-05</row>
        <row>-0.002830846516954916 0.00018864337915309488 1.9334699087554903e-05 -2.8775114583694727e-05 3.370268751068032e-06 2.6762674637585992e-06 -7.692227547653483e-07 -0.04803560777249374 -0.001203620683687595 0.020034834747149677 0.13957104336753404 -0.039538897129987406 -0.014377691637247326 -1.7010854063744907e-06 -2.5644617595053184e-07 1.0329406229970287e-05 -7.5683689395693725e-06 5.541498553008501e-06 -2.808117949175792e-06 -1.2435632334713963e-07 -3.1598927655029146e-05 5.426641120041527e-06 2.406058499480352e-06</row>
        <row>-0.0004664866867474989 -0.0006636923995131316 0.000635825857335939 0.0006538483765260283 6.874897431121291e-05 -0.0004975916873377604 3.82724967135116e-05 0.0670365387998913 -0.08636700314398629 -0.16248109758746504 -0.039538897129987406 0.5800896460243022 -0.0034696786470148804 1.5645842050877664e-05 7.010203255022994e-06 -7.715632961890374e-05 -5.225416182793316e-05 6.657479224706448e-05 0.0001161845833561499 -9.369675201530813e-08 4.18423561480719e-05 -0.00022746967448909533 -5.8679029441028695e-06</row>
        <row>-0.0034656988567098417 -0.00022138538429041627 -1.530367958683353e-06 -4.816609813677711e-05 -2.226831522151198e-05 2.2791231645308013e-06 -0.0002351212600134014 -0.007579905629763348 -0.01222393079950492 -0.048212367842400475 -0.014377691637247326 -0.0034696786470148804 0.09215849723975053 -3.571769272587022e-06 -1.797125140192665e-07 -1.5952307968085582e-05 1.6497389067520353e-05 9.898523088311572e-06 1.8412675354622475e-05 -1.0388815101294152e-06 -6.737634907140688e-06 -4.100050472264226e-06 -1.9155317149294106e-05</row>
        <row>-4.340025344126386e-06 -5.284129861183667e-07 -2.247645094113633e-09 1.1375185439139612e-07 0.1509426055466196 -0.037158421417921916 0.10144369197602177 -1.0585533201643578e-07 -1.0443883655926694e-05 -3.7405901883528375e-05 -1.7010854063744907e-06 1.5645842050877664e-05 -3.571769272587022e-06 0.12967541149227435 0.009200714556497375 -0.15029162066406093 -0.20227067280102004 0.17941574796778678 0.14455402292082437 0.009095921602236892 0.15378167658258984 -0.1703198508884887 -0.025595363425141623</row>
        <row>-1.1361321198645616e-06 1.605808865187989e-08 -4.809766029717045e-07 4.5392436987193905e-09 0.06976857757038778 -0.10248004873433322 0.02114507216150609 2.8563675145884774e-06 -2.972108609165953e-05 -1.5787356221979607e-05 -2.564461759505319e-07 7.010203255022994e-06 -1.7971251401926656e-07 0.009200714556497375 0.3030076039002346 0.26779278803150797 -0.04419309879168315 -0.24620517219844285 -0.26377408058094154 -0.025935091040493415 0.024639029184863534 0.051048007800976965 -0.005313655218133024</row>
        <row>5.358154649191758e-06 3.795328420357038e-07 3.7787601922289445e-07 -5.188212080806438e-07 -0.15454558004035618 0.03918809324713997 -0.16657840589652176 -4.614117372308737e-05 2.8021747430930233e-05 2.19242205032041e-05 1.0329406229970287e-05 -7.715632961890374e-05 -1.5952307968085582e-05 -0.15029162066406093 0.26779278803150797 7.736359372777665 0.6735268290042731 -4.885043382530567 -6.274320735544624 -0.06403062337862353 -3.370314979351938 4.16142407378657 -0.010620113161563954</row>
        <row>1.676784878826494e-05 -2.3158542332481418e-07 2.242209983747703e-07 -5.408003285908821e-08 -1.0664360079725188 0.17825428356776732 -0.29201197008669677 -1.3193833529077625e-05 4.162757296655712e-05 0.0001339649431783089 -7.5683689395693725e-06 -5.225416182793316e-05 1.6497389067520353e-05 -0.20227067280102004 -0.04419309879168315 0.6735268290042731 0.9604147483594146 -0.7428446620022429 -0.6976978671505978 -0.04469536601811689 -0.6710440526475656 0.6981673708730474 0.07265829816531946</row>
        <row>-1.2918927796548015e-05 -1.9536776152023328e-07 -5.664949263467902e-07 -9.084446012513042e-08 0.6816206553174942 -0.1263195435092318 0.22673593016822208 1.6484327653599094e-05 -0.00012638255231999627 -0.00013621610765709744 5.541498553008501e-06 6.657479224706448e-05 9.898523088311572e-06 0.17941574796778678 -0.24620517219844285 -4.885043382530567 -0.7428446620022429 4.171370393577972 4.2248637426952405 0.08570804239018179 2.181502543026484 -2.9356804930623146 -0.029795620884441005</row>
        <row>-7.188843739820114e-06 -8.035179405022919e-07 -2.476676064076089e-07 -1.2252724490414e-07 0.21881113535056712 -0.055433169847680853 0.13269277828325315 3.1061050926262454e-05 -5.90405283493442e-05 -0.0002191783754900054 -2.8081179491757924e-06 0.0001161845833561499 1.8412675354622475e-05 0.14455402292082437 -0.26377408058094154 -6.274320735544624 -0.6976978671505978 4.2248637426952405 5.600312830065423 0.06783370198858711 2.748168290082897 -3.4974384030248302 -0.00657458963595867</row>
        <row>-1.0676760112888137e-06 3.143850465377258e-08 -4.781947814763234e-07 1.7994434841516678e-09 0.07098727157175301 -0.11349985746438007 0.021587670112730068 1.4720364801748746e-07 -6.1165982374691185e-06 -7.4469055590150435e-06 -1.2435632334713963e-07 -9.369675201530813e-08 -1.0388815101294152e-06 0.009095921602236892 -0.025935091040493415 -0.06403062337862353 -0.04469536601811689 0.08570804239018179 0.06783370198858711 0.08515961078921647 0.024749902682716336 -0.05477116286107189 -0.005425049671158974</row>
        <row>-9.319854806706006e-06 -7.23631046537787e-08 -1.3213930964592305e-07 -3.139993411328584e-07 0.5879722095969161 -0.09938692576778861 0.09222822658023541 2.2354896936167306e-05 -2.4477109665127903e-05 -8.897457552363777e-05 -3.1598927655029146e-05 4.18423561480719e-05 -6.737634907140687e-06 0.15378167658258984 0.024639029184863537 -3.370314979351938 -0.6710440526475656 2.181502543026484 2.748168290082897 0.024749902682716336 2.1619650042706713 -2.156747471137509 -0.021602247283646292</row>
        <row>1.1692714999715882e-05 3.928413707048793e-07 -2.428441133713805e-07 -1.480812717833358e-07 -0.6106668342645077 0.014760580359636115 -0.20515656022005477 -2.7939238876245256e-05 5.835701166634498e-05 0.00014883081596690022 5.426641120041527e-06 -0.00022746967448909533 -4.100050472264226e-06 -0.1703198508884887 0.051048007800976965 4.16142407378657 0.6981673708730474 -2.9356804930623146 -3.4974384030248302 -0.05477116286107189 -2.156747471137509 2.9350311362750396 0.024373536413974634</row>
        <row>2.3537246906239744e-06 9.783863595705269e-08 -4.716117694373833e-09 -4.4920821698099986e-07 -0.09544194244340978 0.02143046989567112 -0.12719191733991783 1.4191571733683834e-06 7.714542442983319e-06 2.286570282656715e-05 2.406058499480352e-06 -5.8679029441028695e-06 -1.9155317149294106e-05 -0.025595363425141623 -0.005313655218133024 -0.010620113161563952 0.07265829816531946 -0.029795620884441005 -0.00657458963595867 -0.005425049671158974 -0.021602247283646292 0.024373536413974634 0.060223692018287533</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="12.767716034675281" rms-held-out="13.60815313478125" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.080358750841595" rms-held-out="14.758870091798078" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.506849224438308" rms-held-out="4.520082560991923" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.08804327552195623" rms="4.220148293409206" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.6739643055732449" rms="3.91083467883607" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.9448213279878823" rms="5.047837392569296" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.022813707337318245" rms="4.771320096707249" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.4379798717856538" rms="4.665214503974" flagged="false"/>
        <position-residual position="S06" samples="200" mean="-0.5428771475151456" rms="4.480456516616826" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.08511527249196682" rms="4.210299230412416" flagged="false"/>
        <position-residual position="S08" samples="200" mean="-0.3090277477623061" rms="4.490531499598577" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.6744457215219353" rms="4.7607407019579675" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.16778416341033964" rms="4.251814498010386" flagged="false"/>
        <position-residual position="S11" samples="200" mean="-0.2567420359305407" rms="4.335192207159189" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.425080438396483" rms="4.457868703664044" flagged="false"/>
        <position-residual position="S13" samples="200" mean="0.3616785935878244" rms="4.197286195276618" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.36215243508030603" rms="4.459924818450933" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.4654908381465761" rms="4.495848832022536" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.08501703607667643" rms="5.184817055251155" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.19430254968071914" rms="4.414901299101989" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.1332160302448102" rms="4.395511518664716" flagged="false"/>
        <position-residual position="S19" samples="200" mean="-0.6518852088740026" rms="4.425576722366103" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.39063337091895356" rms="4.234898987045087" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.048178149210658106" rms="4.593701789848941" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.7668473262696889" rms="4.620371177925749" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.14436590354922885" rms="4.480395240836191" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.7406967266230033" rms="4.4031132895747795" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.13102722367428044" rms="4.550711429869345" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.5350207499337554" rms="4.407175589391198" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.24043176909309238" rms="4.074184495499514" flagged="false"/>
        <position-residual position="D004" samples="360" mean="-0.04735736360472487" rms="4.328627894348248" flagged="false"/>
        <position-residual position="D005" samples="120" mean="0.39521652489302994" rms="4.01751127194202" flagged="false"/>
        <position-residual position="D006" samples="120" mean="-0.3462096473458871" rms="4.608595971731118" flagged="false"/>
        <position-residual position="D007" samples="60" mean="0.5872978985099451" rms="4.153098758050615" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.14327115305292182" rms="4.400644216512926" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="1.0038309449164835" rms="4.540363250831607" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.11553638211191064" rms="4.542734205988329" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.6231002384079716" rms="4.721763538498026" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.42450251310859954" rms="4.577618640365686" flagged="false"/>
        <position-residual position="D013" samples="120" mean="1.1335191712073254" rms="4.537407872622912" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-1.1833715975239016" rms="4.703152968981902" flagged="false"/>
        <position-residual position="D015" samples="60" mean="0.4778515424721661" rms="4.667405009608199" flagged="false"/>
        <position-residual position="D016" samples="60" mean="0.14178671209472782" rms="3.9459136663742536" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.42936914068373433" rms="4.50363180307134" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.5177596361672183" rms="4.475188307172859" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.7617956997417181" rms="4.502898937462267" flagged="false"/>
        <position-residual position="D020" samples="360" mean="0.6167341263162207" rms="4.642491739975661" flagged="false"/>
        <position-residual position="D021" samples="120" mean="0.09784541015456227" rms="4.619263787272624" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.9156267152791884" rms="4.619451376748108" flagged="false"/>
        <position-residual position="D023" samples="60" mean="0.5498887187269759" rms="4.782436267265259" flagged="false"/>
        <position-residual position="D024" samples="60" mean="0.05755533376679978" rms="4.243512876387736" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.22566748612798015" rms="4.353747802546305" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.27354764826325706" rms="4.479076936018589" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.7011780205573395" rms="4.101420156504956" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.6204149758559403" rms="4.527763513154884" flagged="false"/>
        <position-residual position="D029" samples="120" mean="-0.45553826397262753" rms="4.014216891012046" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-1.1232832786135845" rms="4.415511833113806" flagged="false"/>
        <position-residual position="D031" samples="60" mean="-0.3304335786380932" rms="4.442422090036581" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-0.42136094604381924" rms="5.10719674136731" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.09656354718026705" rms="4.399219063762425" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.7120413980774174" rms="4.464942536919441" flagged="false"/>
        <position-residual position="D035" samples="360" mean="-0.33802944321359973" rms="4.526299161933086" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.2386875696684001" rms="4.3617039791534395" flagged="false"/>
        <position-residual position="D037" samples="120" mean="-0.541284012113465" rms="4.26104562612041" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.7835078298812732" rms="4.880534050088391" flagged="false"/>
        <position-residual position="D039" samples="60" mean="0.2558976439759135" rms="4.081648598109527" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-0.8273170341853984" rms="4.53121527491765" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="-0.5421176148192899" rms="4.601627249268634" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="0.250646737691568" rms="4.273493217919687" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.6560224238783121" rms="4.620841104053994" flagged="false"/>
        <position-residual position="D044" samples="360" mean="0.5519376678566914" rms="4.451999124945777" flagged="false"/>
        <position-residual position="D045" samples="120" mean="-0.6021676276868675" rms="4.536133943380567" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-0.9158391239470802" rms="5.303732571146732" flagged="false"/>
        <position-residual position="D047" samples="60" mean="1.2812572176917456" rms="5.082205354240032" flagged="false"/>
        <position-residual position="D048" samples="60" mean="0.21934793423861265" rms="4.080420468043267" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="0.34133529815691865" rms="4.508260057463297" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.6564941464968364" rms="4.623871434895035" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.30632985511069677" rms="4.451866583637035" flagged="false"/>
        <position-residual position="D052" samples="360" mean="0.0058254774956978395" rms="4.76232065825564" flagged="false"/>
        <position-residual position="D053" samples="120" mean="1.2349093556509843" rms="4.675789242227154" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.6769364240334426" rms="4.616932919927316" flagged="false"/>
        <position-residual position="D055" samples="60" mean="0.12600245389774045" rms="4.390306694305826" flagged="false"/>
        <position-residual position="D056" samples="60" mean="0.5949563963797004" rms="4.66063418079185" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4889000249587986" rms="4.489677754566586" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="0.12613966954072042" rms="4.366579960530266" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.09078605483438196" rms="4.434021059162624" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.22652316389628346" rms="4.719636082503779" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.5274855742794209" rms="4.317177229625336" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-1.0971060450733283" rms="4.786560830074176" flagged="false"/>
        <position-residual position="D063" samples="60" mean="-0.9818691892163827" rms="5.113183033675517" flagged="false"/>
        <position-residual position="D064" samples="60" mean="-0.5790556503896909" rms="4.662110111415179" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.6135544200042204" rms="4.533562618334814" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.24537930586302537" rms="4.515435443159192" flagged="false"/>
        <position-residual position="D067" samples="360" mean="0.198357386427233" rms="4.694373933642823" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.5767375806462951" rms="4.368865033759042" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.37156717549078166" rms="4.702655438948549" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.31734917845460586" rms="4.801509635622814" flagged="false"/>
        <position-residual position="D071" samples="60" mean="-0.11833837418816984" rms="4.724647975337859" flagged="false"/>
        <position-residual position="D072" samples="60" mean="-0.3004358767066151" rms="4.473281713247273" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.064220160140394" rms="4.443498741531337" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.6715137325827527" rms="4.564431366743473" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.6060181981811184" rms="4.603051711896557" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.4731165106059052" rms="4.734888483896549" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.44192179609672166" rms="4.085427692923535" flagged="false"/>
        <position-residual position="D078" samples="120" mean="1.1244620159559418" rms="4.4163443579484225" flagged="false"/>
        <position-residual position="D079" samples="60" mean="0.5226400525425561" rms="4.577293613861481" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.3569594827131368" rms="4.0275706414149335" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.3452878909502033" rms="4.589064079176378" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.4975960796364234" rms="4.645259232504162" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.033131021868030075" rms="4.371623742275814" flagged="false"/>
        <position-residual position="D084" samples="360" mean="-0.1823167979819118" rms="4.251003398587174" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.19372624637617264" rms="4.428704813708293" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-1.3034246981551405" rms="4.458099040701599" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.680045585235348" rms="4.018473354971101" flagged="false"/>
        <position-residual position="D088" samples="60" mean="-0.40014507199521177" rms="4.279866971960991" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.2918956817884464" rms="4.573310281509443" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="-0.5096832224153331" rms="4.674542298877344" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.40880397886940045" rms="4.621079114111911" flagged="false"/>
        <position-residual position="D092" samples="360" mean="0.2798783524267492" rms="4.479922804682298" flagged="false"/>
        <position-residual position="D093" samples="120" mean="-0.37355577723064926" rms="4.617472515737301" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.9039487996342359" rms="4.373971411739655" flagged="false"/>
        <position-residual position="D095" samples="60" mean="0.7692538112169132" rms="3.979577698837269" flagged="false"/>
        <position-residual position="D096" samples="60" mean="0.453996127092978" rms="5.107715300868947" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="0.26584861815717886" rms="4.518193457653698" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.9736650052454934" rms="4.558476305970675" flagged="false"/>
        <position-residual position="D099" samples="360" mean="-0.7625111034576548" rms="4.256829514763519" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-1.0019253782957094" rms="4.7903251983278" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.006914485726156272" rms="4.186501157175421" flagged="false"/>
        <position-residual position="D102" samples="120" mean="0.4191945949860383" rms="4.592710227276693" flagged="false"/>
        <position-residual position="D103" samples="60" mean="-0.252569833653979" rms="4.788396251064939" flagged="false"/>
        <position-residual position="D104" samples="60" mean="-0.34697981231147423" rms="4.309374467991373" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-4.998892913050705e-06" sigma="4.5933044863286544e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="4.998734351433674e-06" sigma="3.959062438781715e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="0.0005367471909987163" sigma="6.731665842255369e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-0.0003746284369564064" sigma="1.0773292365070135e-05" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="-6.812973161039921e-07" sigma="7.321452267572438e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="4.1949524476061025e-07" sigma="7.515516942366028e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="2.831112161250736e-07" sigma="7.494221269393539e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="1.57042169835794" sigma="1.0773292365070132e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="1.5713330739482299" sigma="6.73166557979865e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.504468905299107" noise-sigma="4.439053123112602" condition-number="13.997208811617595" rank="23" n-samples="56280" dof="56257" bias-instability="0.5792385510992767" bias-instability-data="0.5792385510992767" quantisation-floor="3.428423988478659e-170" adequacy-chi2="56.27756634893729" adequacy-dof="105" adequacy-p="0.9999739559280479" adequate="true">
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
      <coefficients>-0.7330021680971548 -0.06105201280799846 -0.07833323552294613 -0.096186466762607 141341.7890409672 141451.3446510399 -39.27596543058873 4.808799508490195 9.627930389181271 -0.123225781144898 4.930965197624697 -0.03981988602066804 0.007068087568412896 -11.309943015771978 -34.374441159694214 0.7415069519347587 -33.38954920779482 -1.1030613599399082 -0.21279398473883743 -11.267907724081512 0.047387415972750715 0.5060327266470546 0.03535999991437885</coefficients>
      <covariance>
        <row>0.00816256920791674 0.0004892040673809932 0.00017255270889268937 0.00025303869210422335 2.266387898300722e-05 -4.138905404662187e-05 3.301527005838828e-05 -0.0033691143532752076 0.003400629756174233 0.0037018749995903592 -0.0032066673500947274 -0.0008139053913305005 -0.0036480148967529507 -1.2116884220747674e-05 -4.079183933041917e-05 4.574859419164712e-05 3.183352206185932e-05 -5.905947190182557e-05 -2.219633436663202e-05 3.7610312668130963e-06 -2.6587701297603025e-06 6.014720555533716e-05 -8.240876147127624e-06</row>
        <row>0.0004892040673809933 0.00021142907024030794 -4.1770966866479415e-06 -1.6951591258232594e-05 1.1696858729748193e-05 4.949428451266625e-06 2.500989350111615e-06 -0.00022527221187150547 0.0007084361708618879 0.000980667432135299 8.357777307964937e-05 -0.0009524573916457957 -7.83027240891509e-05 -1.2829111301069432e-06 -3.4822836758337484e-06 3.865252430437372e-06 2.2810193596722344e-06 -4.919774549186372e-06 -2.194733860971353e-06 4.143427323874418e-07 -1.3582835415544455e-07 5.0786777574831525e-06 -6.132927213631921e-07</row>
        <row>0.0001725527088926894 -4.1770966866479415e-06 0.00020057531295929534 7.458386499022503e-07 5.112150356637763e-06 6.516264231938901e-06 1.5294373171326791e-06 -8.818083159033731e-05 0.0012975515180684172 -0.000388710114955869 -5.499082142279685e-05 0.0006516235939421324 7.707732220034742e-05 -1.2971547186671027e-08 -5.8814956219059e-07 2.4509408071067572e-08 2.3257223902300168e-07 -4.6985477752017916e-08 9.602127173580824e-08 -3.756023214429379e-07 7.212309236354438e-08 -3.5821318337605847e-07 -2.1099343788642188e-08</row>
        <row>0.00025303869210422335 -1.6951591258232594e-05 7.458386499022501e-07 0.00023861642447068037 1.9749268710615557e-06 5.735937354957166e-08 1.8041774862426613e-06 -8.459449016543547e-05 -0.00024099097537529877 0.0012430362544658125 -5.926707226063729e-05 0.0007458912014389301 5.0471290599037545e-06 -3.463327645876952e-07 -1.395525433973505e-06 1.050044350351987e-06 1.1741471377957776e-06 -1.812796610072416e-06 -5.787044653039846e-07 1.440336441819855e-07 -5.720131822721642e-07 1.9934709401235365e-06 -8.100203367417084e-07</row>
        <row>2.266387898300724e-05 1.1696858729748301e-05 5.112150356637762e-06 1.9749268710615913e-06 1.8963283849131318 0.7601660434411424 0.36111797041577054 4.627522352815579e-05 0.0001800594845078234 1.5054979927862916e-05 0.00010333887224439916 6.650326139696376e-07 4.582699248584917e-05 -0.22413357802683606 -0.5010496454860829 0.6051685616779515 0.33218604272759955 -0.7677845355993187 -0.3590321506486864 0.0625874619238153 -0.016214978016431757 0.7944702966909016 -0.0879809449121061</row>
        <row>-4.1389054046621954e-05 4.949428451266604e-06 6.5162642319388676e-06 5.735937354955906e-08 0.7601660434411424 1.428079692467911 -0.13924256727884407 8.49001878803114e-05 0.0001494460173890753 -6.721305239655521e-06 4.7737136206802436e-05 1.4694594270575203e-06 -2.0473008153044837e-05 0.06218770967539297 0.06798998725292074 -0.19064718339971426 -0.11274935647650741 0.247464324590604 0.10764390186240604 -0.11224256369213939 0.012999085833678373 -0.3486672615583974 0.0351359405162703</row>
        <row>3.301527005838846e-05 2.50098935011164e-06 1.5294373171326975e-06 1.8041774862426685e-06 0.36111797041577054 -0.13924256727884404 2.865931283969018 -1.6700557444519682e-05 1.7624602672243033e-05 0.000156479091262556 2.674821328500249e-05 0.00015535809000068068 3.54523195018146e-05 -0.08970781851821694 -0.3606968324515292 0.3000364625580932 0.3065838473052739 -0.5317713058562278 -0.18428582749162448 0.035055812288395945 -0.15264286214314737 0.548320782193697 -0.19950988397961583</row>
        <row>-0.0033691143532752076 -0.00022527221187150547 -8.81808315903373e-05 -8.459449016543547e-05 4.6275223528155803e-05 8.490018788031133e-05 -1.6700557444519628e-05 0.06335530356711915 -0.03885253703938058 -0.04699068525913979 -0.011868728564550898 0.03702652759854415 -0.007060215201432338 1.2874386195605334e-05 3.199250598217461e-05 -2.500252227394578e-05 -1.819353319881287e-05 2.5788308324119932e-05 1.1155064476315433e-05 -5.955466572719399e-06 2.7892558857900527e-06 -2.927219259735076e-05 4.2015657876258e-06</row>
        <row>0.003400629756174233 0.0007084361708618878 0.0012975515180684172 -0.0002409909753752988 0.00018005948450782328 0.00014944601738907444 1.7624602672243005e-05 -0.03885253703938058 0.41639425625658677 0.12475957750604057 -0.0313454969108873 -0.0942714790194141 -0.029557450076681403 -8.649126566347343e-06 -2.4131330091528397e-05 1.8858135099599535e-05 4.774591607845977e-05 -2.183469139167516e-05 -1.56734793553121e-07 -3.1722286805606263e-07 -3.5628596523913127e-06 2.6785175144236596e-05 -3.833765819192941e-06</row>
        <row>0.0037018749995903592 0.000980667432135299 -0.000388710114955869 0.0012430362544658125 1.5054979927862808e-05 -6.721305239655521e-06 0.00015647909126255595 -0.04699068525913979 0.12475957750604057 0.6353947743955586 0.006598198583520099 -0.21735903643871105 -0.08809572980753776 -7.061818937447959e-06 -1.0482517825485162e-05 3.9868278894449424e-05 1.1238398156815733e-05 3.717439074087868e-05 -1.8400039219024072e-05 3.5976779733549533e-06 -2.1980971919968592e-05 1.963755563145656e-05 -3.436558761376001e-06</row>
        <row>-0.0032066673500947274 8.357777307964936e-05 -5.499082142279684e-05 -5.9267072260637293e-05 0.00010333887224439904 4.7737136206802185e-05 2.6748213285002583e-05 -0.011868728564550898 -0.0313454969108873 0.006598198583520099 0.11232195541071126 -0.01833917199214318 -0.02005466066298867 -1.1108958423907012e-05 -3.733088548156074e-05 2.6122499692899202e-05 2.4766008062894624e-05 -3.820108485696065e-05 -8.206866113034273e-06 1.8904299333936243e-05 -3.59229221500761e-06 4.031451724165357e-05 -6.522905245908627e-06</row>
        <row>-0.0008139053913305005 -0.0009524573916457957 0.0006516235939421324 0.0007458912014389301 6.650326139687436e-07 1.4694594270573576e-06 0.00015535809000068065 0.03702652759854415 -0.0942714790194141 -0.21735903643871105 -0.01833917199214318 0.6404191005758043 -2.3509407950407404e-05 1.921789035252582e-06 -4.279768480066431e-06 9.78386410944256e-06 -8.179726599564989e-09 -1.9247028904480318e-05 -2.039801817283677e-06 -4.613500968601444e-06 4.913074479299944e-05 4.43467598245225e-06 -2.2501352928977113e-06</row>
        <row>-0.0036480148967529503 -7.830272408915093e-05 7.707732220034742e-05 5.047129059903761e-06 4.5826992485849145e-05 -2.0473008153044966e-05 3.545231950181478e-05 -0.007060215201432338 -0.029557450076681403 -0.08809572980753776 -0.02005466066298867 -2.3509407950407296e-05 0.15975808980438722 -1.3367917265310192e-05 -4.1911300523170896e-05 5.189792723457362e-05 3.323865800105301e-05 -7.00664836085368e-05 -2.690576231616515e-05 1.4389652242731456e-06 -6.01549895441468e-06 7.364998067891252e-05 -9.223410062354215e-06</row>
        <row>-1.211688422074766e-05 -1.2829111301069779e-06 -1.2971547186677467e-08 -3.4633276458768334e-07 -0.22413357802683606 0.06218770967539297 -0.08970781851821695 1.2874386195605422e-05 -8.649126566347429e-06 -7.061818937448135e-06 -1.1108958423907002e-05 1.9217890352525684e-06 -1.3367917265310202e-05 0.07060640190061891 0.12483024510064805 -0.1794173298830545 -0.09661694864245494 0.20575111577686353 0.10433484698364 -0.01572198959744885 0.01805214075293392 -0.21245540024577045 0.021835791994627443</row>
        <row>-4.079183933041921e-05 -3.4822836758337433e-06 -5.881495621906171e-07 -1.3955254339735024e-06 -0.5010496454860829 0.06798998725292074 -0.3606968324515292 3.199250598217457e-05 -2.413133009152839e-05 -1.0482517825485264e-05 -3.73308854815608e-05 -4.279768480066194e-06 -4.191130052317087e-05 0.12483024510064805 0.8305442574458559 -0.36085984023136297 -0.4689709725752932 0.39915690273304216 0.09358628040581417 -0.05554289347085554 0.1416348994026057 -0.7074674595657029 0.08999315170648964</row>
        <row>4.574859419164707e-05 3.865252430437377e-06 2.450940807106029e-08 1.050044350351975e-06 0.6051685616779515 -0.19064718339971426 0.30003646255809313 -2.500252227394598e-05 1.88581350996011e-05 3.986827889445036e-05 2.6122499692898982e-05 9.783864109442438e-06 5.189792723457348e-05 -0.1794173298830545 -0.3608598402313629 7.8173055883516405 0.9630537307052293 -5.102209151574794 -6.2646722849608745 0.007249875647143196 -3.1783818121319385 4.835992653749864 -0.18018259240746493</row>
        <row>3.183352206185922e-05 2.281019359672205e-06 2.325722390229915e-07 1.1741471377957761e-06 0.33218604272759955 -0.11274935647650741 0.3065838473052739 -1.819353319881272e-05 4.774591607846002e-05 1.1238398156815577e-05 2.4766008062894732e-05 -8.179726599558213e-09 3.3238658001053034e-05 -0.09661694864245494 -0.4689709725752932 0.9630537307052293 0.6421702280558973 -0.7483862116169487 -0.7211615267352068 0.02784276300362843 -0.36802014689068896 0.8629731261756963 -0.07711634611835053</row>
        <row>-5.9059471901825564e-05 -4.919774549186371e-06 -4.698547775202083e-08 -1.8127966100724165e-06 -0.7677845355993187 0.247464324590604 -0.5317713058562278 2.578830832412e-05 -2.1834691391675907e-05 3.717439074087697e-05 -3.820108485696076e-05 -1.9247028904480796e-05 -7.00664836085367e-05 0.20575111577686353 0.39915690273304216 -5.102209151574793 -0.7483862116169487 4.494524493674663 4.099464636078357 -0.021492059227528906 1.665486128798336 -3.452778598420255 0.18664445559712636</row>
        <row>-2.2196334366631986e-05 -2.194733860971352e-06 9.60212717358057e-08 -5.787044653039765e-07 -0.3590321506486864 0.10764390186240604 -0.18428582749162448 1.1155064476315384e-05 -1.567347935539206e-07 -1.840003921902489e-05 -8.206866113034405e-06 -2.039801817284706e-06 -2.6905762316165082e-05 0.10433484698364 0.09358628040581418 -6.2646722849608745 -0.7211615267352068 4.099464636078357 5.524416348448737 0.01329383057858762 2.6262687782159317 -3.8316616718276766 0.09955433373753428</row>
        <row>3.761031266813152e-06 4.143427323874495e-07 -3.756023214429117e-07 1.440336441819874e-07 0.0625874619238153 -0.11224256369213939 0.035055812288395945 -5.955466572719422e-06 -3.172228680560762e-07 3.5976779733549635e-06 1.8904299333936182e-05 -4.613500968601614e-06 1.4389652242731355e-06 -0.01572198959744885 -0.05554289347085554 0.007249875647143196 0.02784276300362843 -0.021492059227528906 0.01329383057858762 0.07020007046016713 -0.0032982533526961827 0.04868528412391833 -0.008825987082335958</row>
        <row>-2.6587701297602547e-06 -1.3582835415545784e-07 7.212309236353863e-08 -5.720131822721649e-07 -0.016214978016431753 0.012999085833678372 -0.15264286214314737 2.789255885790052e-06 -3.56285965239153e-06 -2.1980971919968487e-05 -3.5922922150076327e-06 4.9130744792999104e-05 -6.0154989544146485e-06 0.01805214075293392 0.1416348994026057 -3.1783818121319385 -0.36802014689068896 1.665486128798336 2.6262687782159317 -0.0032982533526961827 2.0144057385321403 -2.0262914043556095 0.041064399455382934</row>
        <row>6.014720555533716e-05 5.078677757483164e-06 -3.5821318337606355e-07 1.9934709401235263e-06 0.7944702966909016 -0.3486672615583974 0.548320782193697 -2.9272192597350788e-05 2.6785175144236938e-05 1.9637555631456964e-05 4.0314517241653575e-05 4.4346759824527505e-06 7.36499806789124e-05 -0.21245540024577045 -0.7074674595657029 4.835992653749864 0.8629731261756963 -3.452778598420255 -3.8316616718276766 0.04868528412391833 -2.0262914043556095 3.855206207745782 -0.19109708232123043</row>
        <row>-8.240876147127618e-06 -6.132927213631859e-07 -2.1099343788648567e-08 -8.100203367418024e-07 -0.0879809449121061 0.0351359405162703 -0.19950988397961583 4.201565787625845e-06 -3.833765819192931e-06 -3.436558761376055e-06 -6.522905245908628e-06 -2.2501352928977317e-06 -9.223410062354288e-06 0.021835791994627443 0.08999315170648964 -0.18018259240746493 -0.07711634611835053 0.18664445559712636 0.09955433373753428 -0.008825987082335958 0.041064399455382934 -0.19109708232123043 0.10700536354404035</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="13.216867896308763" rms-held-out="13.950205596774357" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.737360539499528" rms-held-out="15.422427915931658" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.503548388491788" rms-held-out="4.521420264421014" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="0.6702693805843882" rms="4.455472594747832" flagged="false"/>
        <position-residual position="S02" samples="200" mean="-0.3806964904425172" rms="4.201051037280463" flagged="false"/>
        <position-residual position="S03" samples="200" mean="-0.362953942003168" rms="4.41770421871085" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.43301191244863757" rms="4.382039972013311" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9757349212484332" rms="4.476765979649113" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.5279924198230259" rms="4.683842012215034" flagged="false"/>
        <position-residual position="S07" samples="200" mean="1.0889582426167674" rms="4.224405881797226" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.8117007274536032" rms="4.427169871480957" flagged="false"/>
        <position-residual position="S09" samples="200" mean="1.3922881739944821" rms="4.627033753869199" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.23418214480438415" rms="4.555868882764865" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.8175708424085499" rms="4.506220376585751" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.33095882262923837" rms="4.4222882925331914" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-1.2015666058738823" rms="4.781512554448779" flagged="false"/>
        <position-residual position="S14" samples="200" mean="-1.044813555057221" rms="4.62612260590133" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.3387161578007647" rms="4.199122364918091" flagged="false"/>
        <position-residual position="S16" samples="200" mean="-0.03803687683838142" rms="4.371752715330502" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.486108169759766" rms="4.617388455903097" flagged="false"/>
        <position-residual position="S18" samples="200" mean="0.10189535033903496" rms="4.278102109863755" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.6463908864038403" rms="4.5764392466224155" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.10560370541330677" rms="4.340628081579556" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.09038656584552207" rms="4.499327142060838" flagged="false"/>
        <position-residual position="S22" samples="200" mean="0.13910896939526118" rms="4.708901284308921" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.11989614957933359" rms="4.918266980012772" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.9145993860729993" rms="4.419871834907106" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.022681872338580433" rms="4.49185270077692" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.2442719398495683" rms="4.503120093581194" flagged="false"/>
        <position-residual position="D003" samples="360" mean="0.31146438996802317" rms="4.758948491471822" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.2250297420687275" rms="4.488744081222466" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.14539117951062508" rms="4.688313024946785" flagged="false"/>
        <position-residual position="D006" samples="120" mean="-0.7946850744192488" rms="4.075855636863547" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.18478233937639743" rms="4.55638082067019" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.22413563390728086" rms="4.439814740518811" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="-0.09182652520212287" rms="4.592626407219436" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.5080036757153721" rms="4.474775510603659" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.03440678381593898" rms="4.5315152070469" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.49994043117476394" rms="4.73309482300838" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.913303739100229" rms="4.45008319017964" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-0.4933072517160326" rms="3.8525433289220357" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.17248518677661195" rms="4.698643648437556" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.011608330416493118" rms="4.7854010118306105" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.9745468301625806" rms="4.531473875247797" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.3442041091166175" rms="4.467034085030968" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.41810120057925815" rms="4.490431790045798" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.22216969775763573" rms="4.520026420114927" flagged="false"/>
        <position-residual position="D021" samples="120" mean="1.8864147529820912" rms="4.990950496471669" flagged="false"/>
        <position-residual position="D022" samples="120" mean="-1.5885700901853852" rms="4.702968799725493" flagged="false"/>
        <position-residual position="D023" samples="60" mean="1.7141332989558578" rms="4.124308302225547" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-1.9139983879285865" rms="4.628898915319122" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="0.30166747808470973" rms="4.410711028537655" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.46368148469991866" rms="4.609725942812761" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.0263973072214867" rms="4.6088412207784115" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.010279525100486353" rms="4.365351297922238" flagged="false"/>
        <position-residual position="D029" samples="120" mean="0.9801942872290965" rms="4.601717564182172" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.3506640615523793" rms="4.1336099468809735" flagged="false"/>
        <position-residual position="D031" samples="60" mean="1.62344679312082" rms="5.1003792894105775" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-2.5601079039042816" rms="5.456549085846587" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.0445477971357513" rms="4.435366787517188" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.07653311965228005" rms="4.508216645125723" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.35711487928889163" rms="4.478763156999704" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.048562053933679294" rms="4.466431119557687" flagged="false"/>
        <position-residual position="D037" samples="120" mean="1.397578678058899" rms="5.407412176980639" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.7139290308591413" rms="4.813385617100762" flagged="false"/>
        <position-residual position="D039" samples="60" mean="2.1447513214337874" rms="5.404512541318972" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-2.557649900508693" rms="5.362831847777014" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="0.3965554261323807" rms="4.309169391871124" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="-0.5679867316736766" rms="4.4750759553181245" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.9738330621320621" rms="4.22242422533719" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.8038221481579217" rms="4.326516976395007" flagged="false"/>
        <position-residual position="D045" samples="120" mean="1.0112551395812517" rms="4.652973248409605" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-1.2272335820383375" rms="4.375197622609237" flagged="false"/>
        <position-residual position="D047" samples="60" mean="2.0092412260268873" rms="5.074324655196455" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-2.621683746439274" rms="5.0852319826569605" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.10045370106308837" rms="4.45461182832299" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="-0.6326007314273738" rms="4.509754288625069" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.5588143690838479" rms="4.202865854887773" flagged="false"/>
        <position-residual position="D052" samples="360" mean="1.154261417221278" rms="5.02838005390952" flagged="false"/>
        <position-residual position="D053" samples="120" mean="-0.4458040797908325" rms="4.096201701979367" flagged="false"/>
        <position-residual position="D054" samples="120" mean="0.7677970963122789" rms="4.827493563659394" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.016111645789351314" rms="4.431607805300816" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.3660526945604943" rms="4.690849451685903" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4103374389255299" rms="4.615009965556214" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.3924891682837286" rms="4.5328601590587505" flagged="false"/>
        <position-residual position="D059" samples="360" mean="1.0306547360441805" rms="4.522800720308125" flagged="false"/>
        <position-residual position="D060" samples="360" mean="-0.6762896877217273" rms="4.388598031867079" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.4955333759903624" rms="4.312140781923886" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-0.09474367647227666" rms="3.763886972738122" flagged="false"/>
        <position-residual position="D063" samples="60" mean="0.14713626260279966" rms="4.38758846784441" flagged="false"/>
        <position-residual position="D064" samples="60" mean="0.3436699679820663" rms="4.415528227818512" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.13636294012212602" rms="4.522095116881298" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.023014289701677626" rms="4.539792222374799" flagged="false"/>
        <position-residual position="D067" samples="360" mean="-0.2291645660516224" rms="4.709153699545221" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.10334554131986806" rms="4.2685079284594645" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.25327748742711265" rms="4.706991569423027" flagged="false"/>
        <position-residual position="D070" samples="120" mean="-1.128808835404925" rms="5.123520345612439" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.6913285910268314" rms="4.75814007630851" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.9012662883324083" rms="3.232662901472876" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.6201980878995528" rms="4.42065911159996" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.25038124578713905" rms="4.496337138419002" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.45809338559774915" rms="4.358689025837683" flagged="false"/>
        <position-residual position="D076" samples="360" mean="-0.44429715030128136" rms="4.548382409458427" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.20848530270450283" rms="4.163030351376575" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.5819064342213096" rms="4.223891198245089" flagged="false"/>
        <position-residual position="D079" samples="60" mean="0.13476563410949893" rms="4.0192055311147685" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.3568296213634312" rms="4.712442902179019" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.14559619898864185" rms="4.471379046000951" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.6525377125581144" rms="4.577177936401753" flagged="false"/>
        <position-residual position="D083" samples="360" mean="0.6063429191926843" rms="4.287298850111028" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.32089973335678224" rms="4.344097692447901" flagged="false"/>
        <position-residual position="D085" samples="120" mean="0.45282964454963803" rms="4.265748208384904" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.601424680033233" rms="4.4322645730754235" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.17950236971955746" rms="4.3717840958100505" flagged="false"/>
        <position-residual position="D088" samples="60" mean="0.09058013721369207" rms="4.4834200943144555" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.46348905527180406" rms="4.547252158119743" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="-0.15741722810632552" rms="4.545408494260659" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.1803673428465622" rms="4.21723968903445" flagged="false"/>
        <position-residual position="D092" samples="360" mean="0.2932282766012264" rms="4.3060834885157355" flagged="false"/>
        <position-residual position="D093" samples="120" mean="1.0110462006424825" rms="4.193572973350003" flagged="false"/>
        <position-residual position="D094" samples="120" mean="-0.8301084178958149" rms="4.284959524194513" flagged="false"/>
        <position-residual position="D095" samples="60" mean="-0.5311436309100941" rms="4.507435866572006" flagged="false"/>
        <position-residual position="D096" samples="60" mean="-0.07459711846829009" rms="4.574002995648802" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="-0.28689993079024134" rms="4.509861876040175" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="0.4830423608436831" rms="4.614283972877255" flagged="false"/>
        <position-residual position="D099" samples="360" mean="-0.4743018208537251" rms="4.776253300021208" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.4445089856599225" rms="4.316868541034189" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.021987094485666603" rms="4.691588594192752" flagged="false"/>
        <position-residual position="D102" samples="120" mean="0.23252707294886932" rms="4.719020141953538" flagged="false"/>
        <position-residual position="D103" samples="60" mean="0.4768455277662724" rms="3.957913728791664" flagged="false"/>
        <position-residual position="D104" samples="60" mean="0.422015426796861" rms="4.5036125091784" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="3.665653037798153e-06" sigma="4.5181384295491936e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="5.0008761192535705e-06" sigma="3.8921595837011495e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="0.0003874054619416459" sigma="4.750094390698684e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="0.0001964142535846616" sigma="8.466105652054886e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="4.928876219973314e-07" sigma="7.104502881600286e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="2.9691947600279764e-07" sigma="7.279391222426507e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="-3.8334072998948196e-07" sigma="7.697318710618078e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="3.141870317718883" sigma="1.196795430343403e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.7857855881337263" sigma="4.750460184644882e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
      <bias-length-groups>
        <bias-length-group shortest="3.0" longest="3.0" positions="26" sigma="0.48481368110953593" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="6.0" longest="6.0" positions="26" sigma="0.48481368110953593" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="10.0" longest="10.0" positions="24" sigma="0.5822598475561922" sigma-data="0.5822598475561922" dof="13.457234913069057"/>
        <bias-length-group shortest="18.0" longest="18.0" positions="26" sigma="0.48481368110953593" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="72.0" longest="72.0" positions="26" sigma="0.48481368110953593" sigma-data="0.3833895976666628" dof="INF"/>
      </bias-length-groups>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.497042728513011" noise-sigma="4.444320995633394" condition-number="13.997208811617595" rank="23" n-samples="56280" dof="56257" bias-instability="0.54693839280773" bias-instability-data="0.54693839280773" quantisation-floor="1.3612115373404845e-170" adequacy-chi2="47.075347462701686" adequacy-dof="105" adequacy-p="0.9999998117364195" adequate="true">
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
      <coefficients>1.4718678331522859 0.01535416884649922 -0.14951299936073006 0.07133935241508137 47.93522942030179 -99.02646313990448 200064.5078769297 -0.055145107914125316 0.13485921934913836 0.09508109068206738 -0.14796232427788872 -0.038190194839153646 -8.550759230706545 -0.22856174543939559 -0.338072917704424 0.11000499270355198 0.4100771077766489 -0.24273517958895105 -0.17786559750475972 -0.09077581012424181 -0.7121785725528662 0.4497873338369074 41.13406718459231</coefficients>
      <covariance>
        <row>0.008474759362078218 0.0005985001449846023 0.00016599186407875103 0.00022921518787117235 -1.607037208439604e-05 2.7916439890510044e-06 -1.4575205817880676e-05 -0.002979902787152596 0.0015096732438967927 0.003192522694823627 -0.0028375685996064976 -0.0004686610986575878 -0.0034760605656461536 -2.832328789522288e-06 -7.530533350784673e-07 3.7208697833249396e-06 1.1134686686270731e-05 -8.675211924627241e-06 -4.874206408592766e-06 -6.888578735035674e-07 -6.15307606378251e-06 7.891297589776473e-06 1.5555487368040659e-06</row>
        <row>0.0005985001449846023 0.0002475811379244671 -5.89540027612859e-07 -1.6477845024891483e-05 5.606361222881491e-07 4.086000411565678e-08 -5.857224753016832e-06 0.00023032139362062952 0.0002358135497586811 0.0006603908563236071 0.0001880324358044932 -0.0006651605946028774 -0.00022242610645978534 -6.582701129167143e-07 -1.9216685728008865e-08 4.348708522514819e-07 3.086036981858441e-07 -5.633917463350635e-07 -9.170042171093705e-07 -5.777431465372568e-09 -3.8434897372468587e-07 6.914132023038805e-07 1.6023446911664092e-07</row>
        <row>0.00016599186407875103 -5.895400276128586e-07 0.00020428201128259142 -4.22784496681476e-08 -1.1896360390143223e-06 3.3142583246927897e-06 2.5503733859330403e-07 -5.0784350128716554e-05 0.0012336406473131647 -0.0002923858907114521 1.9105605966963362e-05 0.000636619542834955 -1.6137450665158144e-06 -1.4276741016126584e-07 -5.005149248276203e-07 3.93924411098619e-07 7.376342608670984e-07 -8.336393815496208e-07 -3.7240229868413967e-07 -5.023855053795723e-07 -4.346070362096438e-07 8.106227780665847e-08 6.086014936341005e-08</row>
        <row>0.00022921518787117235 -1.6477845024891483e-05 -4.227844966814781e-08 0.0002150479249126596 -2.5896130691812893e-07 3.1809320101897694e-06 1.2467852199646133e-05 -0.0001637493261176651 -0.0001234834734815048 0.0013833839016301175 -2.9231018044425436e-05 0.0006552184632392545 -4.851070408026701e-05 9.408288886902707e-08 -5.881245768041368e-10 -5.347676363075766e-07 5.302468338447458e-08 -1.1032137183538523e-07 -6.938690293295308e-08 -3.7021770354155535e-09 -3.9426785894913574e-07 -7.841932975606615e-08 -4.259251379628834e-07</row>
        <row>-1.6070372084396213e-05 5.606361222884007e-07 -1.1896360390143212e-06 -2.5896130691810024e-07 1.8107079147913385 -0.28166608885925604 0.38612543138629635 5.593395078021223e-06 -3.688334613704578e-05 -0.00013305188427818298 7.848079355585595e-06 4.5336058893964915e-05 -1.2848226359230836e-05 0.15114882677411146 0.06970409014551637 -0.15475216399380679 -1.0663961300996965 0.6822570223632224 0.21895470898488373 0.07106552265777612 0.587459425099331 -0.6112243208728705 -0.09524123332598174</row>
        <row>2.7916439890507533e-06 4.0860004115622086e-08 3.3142583246927834e-06 3.18093201018981e-06 -0.28166608885925604 4.645386415708674 -0.0842823150086841 -1.6018832666198136e-07 2.1549871881226945e-05 1.904119238752354e-05 -6.241419017578051e-07 -0.00035409677371200845 3.190463682521511e-06 -0.037314535084307834 -0.10241137258153767 0.03931850815178658 0.17873587731053822 -0.12675491095313038 -0.05561624471750835 -0.11346334191697602 -0.09957870397157531 0.016108957668244328 0.021444594199437624</row>
        <row>-1.4575205817880227e-05 -5.857224753016781e-06 2.5503733859334204e-07 1.246785219964635e-05 0.38612543138629635 -0.0842823150086841 2.5103513757677134 -4.072972331000823e-06 -1.1130559806332681e-05 -1.6137216438954438e-05 -3.9957184293283044e-06 2.804489016581831e-05 -0.00017086873359433585 0.10143981744971865 0.02110782097784212 -0.16655596831114428 -0.2919222324947973 0.2268712490318381 0.1326996820332685 0.02160633640782955 0.09208568193438185 -0.20526653540354306 -0.1266234459945187</row>
        <row>-0.0029799027871525966 0.0002303213936206295 -5.078435012871655e-05 -0.0001637493261176651 5.593395078021222e-06 -1.6018832666206482e-07 -4.072972331000769e-06 0.15447500807567927 -0.030988532957707118 -0.09732811731438891 -0.0480205373506265 0.06700916306902516 -0.007576859844022757 -1.2820252409854466e-06 2.6069751706008192e-06 -3.7276180311462566e-05 -1.0494781763207949e-05 1.2609818980319848e-05 2.5033601458167334e-05 4.866726549591262e-08 1.8594285155973953e-05 -2.276574215074887e-05 1.321252091126615e-06</row>
        <row>0.0015096732438967927 0.0002358135497586811 0.0012336406473131647 -0.0001234834734815048 -3.688334613704588e-05 2.1549871881227758e-05 -1.1130559806332749e-05 -0.030988532957707118 0.32335993918075656 0.10586152731119686 -0.0012000939727653344 -0.08641168792041796 -0.012226723216366964 -6.743428930353765e-06 -2.9135913724500716e-05 2.3460118545073333e-05 2.7643659753105076e-05 -9.257972079145684e-05 -4.671053134927921e-05 -5.2585064557094095e-06 -1.7458289367666857e-05 4.368617627158922e-05 5.311587144475991e-06</row>
        <row>0.003192522694823627 0.0006603908563236071 -0.0002923858907114521 0.0013833839016301175 -0.00013305188427818258 1.9041192387523338e-05 -1.6137216438954438e-05 -0.09732811731438891 0.10586152731119686 0.6500480727049448 0.02001185093004438 -0.16243502007619634 -0.04827782358238286 -2.7673992799431147e-05 -1.3699968288437936e-05 1.4615237558116763e-05 0.00010060267067169815 -0.00010761917205821077 -0.00016942651414845862 -5.360477647072967e-06 -7.183203809342293e-05 0.00011964161297513503 1.6035317438445367e-05</row>
        <row>-0.0028375685996064976 0.0001880324358044932 1.9105605966963376e-05 -2.9231018044425446e-05 7.8480793555855e-06 -6.241419017580609e-07 -3.995718429328238e-06 -0.0480205373506265 -0.0012000939727653344 0.02001185093004438 0.13953598783191482 -0.03951373142898189 -0.014374053382483756 -7.627539367901744e-07 4.975086380969287e-08 6.972609921445262e-06 -1.080570430634493e-05 7.794180914468877e-06 -5.655020717412123e-07 -1.1854731466817719e-07 -2.2646256611199916e-05 1.2772646003054532e-06 1.4267866930577015e-06</row>
        <row>-0.00046866109865758773 -0.0006651605946028774 0.000636619542834955 0.0006552184632392545 4.5336058893964617e-05 -0.0003540967737120088 2.804489016581834e-05 0.06700916306902516 -0.08641168792041796 -0.16243502007619634 -0.03951373142898189 0.5801881474738967 -0.0034600950523236223 1.1134832480566123e-05 6.520193369711517e-06 -6.920338703852556e-05 -3.6028876923444634e-05 4.77832331158385e-05 9.92585012085885e-05 -5.616030664107182e-07 2.9898115588549712e-05 -0.00017965744992936767 -4.323733219622211e-06</row>
        <row>-0.0034760605656461536 -0.00022242610645978534 -1.6137450665158144e-06 -4.851070408026701e-05 -1.284822635923089e-05 3.1904636825213144e-06 -0.00017086873359433577 -0.007576859844022757 -0.012226723216366964 -0.04827782358238286 -0.014374053382483756 -0.0034600950523236223 0.09222827965247092 -1.9397949441181496e-06 2.3657992169821481e-07 -1.1933329942990344e-05 1.0126673388938612e-05 1.0292696222356768e-05 1.3560677327883495e-05 -6.058179277829206e-07 -3.76713814009843e-06 -6.003808995866176e-06 -1.4370363038545421e-05</row>
        <row>-2.832328789522294e-06 -6.582701129167558e-07 -1.4276741016127081e-07 9.408288886903893e-08 0.15114882677411146 -0.037314535084307834 0.10143981744971865 -1.2820252409853992e-06 -6.743428930353879e-06 -2.7673992799431282e-05 -7.627539367901778e-07 1.1134832480566082e-05 -1.9397949441181665e-06 0.1297459292862891 0.009213870440428363 -0.15036417358953982 -0.20261552499551427 0.1797482877744655 0.14464930369907367 0.009134881044429746 0.15387168232846685 -0.1706136034034974 -0.025595342039985716</row>
        <row>-7.530533350784991e-07 -1.921668572800723e-08 -5.005149248276202e-07 -5.881245768057217e-10 0.06970409014551637 -0.10241137258153767 0.02110782097784212 2.6069751706007523e-06 -2.9135913724501157e-05 -1.3699968288437997e-05 4.9750863809663216e-08 6.520193369711578e-06 2.365799216982351e-07 0.009213870440428363 0.3028275312606533 0.2676241978534915 -0.04421547139705492 -0.2460075311961732 -0.26360534528282886 -0.02593707464053801 0.024630732603610574 0.0509796570138406 -0.0053069134987884575</row>
        <row>3.720869783324965e-06 4.3487085225148233e-07 3.939244110986028e-07 -5.347676363075717e-07 -0.15475216399380679 0.03931850815178658 -0.16655596831114428 -3.727618031146278e-05 2.346011854507486e-05 1.461523755811968e-05 6.972609921445039e-06 -6.920338703852556e-05 -1.1933329942990483e-05 -0.15036417358953982 0.2676241978534915 7.735521506076058 0.6735421791473813 -4.884684509964044 -6.2735873325207345 -0.06404695218852996 -3.369652528129424 4.16129846543743 -0.010674319810495384</row>
        <row>1.1134686686270646e-05 3.086036981858296e-07 7.376342608670878e-07 5.3024683384472935e-08 -1.0663961300996965 0.17873587731053822 -0.2919222324947973 -1.0494781763207907e-05 2.7643659753105107e-05 0.00010060267067169809 -1.0805704306344927e-05 -3.602887692344471e-05 1.0126673388938626e-05 -0.20261552499551427 -0.04421547139705492 0.6735421791473813 0.9612461187349897 -0.7438122485477044 -0.6978010064930524 -0.04481542537860575 -0.6711194762472746 0.6990145104453689 0.07263425697683666</row>
        <row>-8.675211924627238e-06 -5.633917463350634e-07 -8.33639381549623e-07 -1.1032137183538687e-07 0.6822570223632224 -0.12675491095313038 0.2268712490318381 1.2609818980319928e-05 -9.257972079145802e-05 -0.00010761917205821253 7.794180914468877e-06 4.778323311583808e-05 1.0292696222356877e-05 0.1797482877744655 -0.24600753119617316 -4.884684509964044 -0.7438122485477044 4.171953007883684 4.224631210545711 0.08580364118107263 2.18144310203772 -2.936560366958711 -0.02980214187638824</row>
        <row>-4.874206408592784e-06 -9.17004217109366e-07 -3.724022986841405e-07 -6.938690293293818e-08 0.2189547089848837 -0.05561624471750834 0.1326996820332685 2.5033601458167554e-05 -4.6710531349279576e-05 -0.00016942651414845932 -5.655020717408838e-07 9.92585012085876e-05 1.3560677327883614e-05 0.14464930369907367 -0.26360534528282886 -6.2735873325207345 -0.6978010064930524 4.224631210545711 5.599615657734955 0.06786463018357741 2.7475180861865134 -3.4974246979774195 -0.006549972892603915</row>
        <row>-6.888578735035111e-07 -5.7774314653658514e-09 -5.023855053795731e-07 -3.7021770354165916e-09 0.07106552265777612 -0.11346334191697602 0.02160633640782955 4.8667265495895886e-08 -5.258506455709437e-06 -5.360477647072903e-06 -1.1854731466817253e-07 -5.616030664109011e-07 -6.058179277829511e-07 0.009134881044429746 -0.02593707464053801 -0.06404695218852996 -0.04481542537860575 0.08580364118107263 0.06786463018357741 0.08513519325661562 0.02479930151332548 -0.054873284679535915 -0.0054296287836444615</row>
        <row>-6.153076063782458e-06 -3.843489737247017e-07 -4.346070362096471e-07 -3.9426785894913637e-07 0.587459425099331 -0.09957870397157531 0.09208568193438185 1.8594285155973966e-05 -1.7458289367666897e-05 -7.18320380934226e-05 -2.264625661119993e-05 2.989811558854944e-05 -3.767138140098351e-06 0.15387168232846685 0.024630732603610577 -3.369652528129424 -0.6711194762472746 2.18144310203772 2.7475180861865134 0.02479930151332548 2.161389998574413 -2.1566279861399154 -0.021563331819183112</row>
        <row>7.891297589776455e-06 6.91413202303889e-07 8.106227780668727e-08 -7.841932975606898e-08 -0.6112243208728705 0.016108957668244325 -0.2052665354035431 -2.2765742150748788e-05 4.3686176271589774e-05 0.00011964161297513581 1.2772646003053604e-06 -0.0001796574499293672 -6.003808995866194e-06 -0.1706136034034974 0.0509796570138406 4.16129846543743 0.6990145104453689 -2.936560366958711 -3.4974246979774195 -0.054873284679535915 -2.1566279861399154 2.9357879909029863 0.024375476793606445</row>
        <row>1.555548736804073e-06 1.6023446911663714e-07 6.086014936340367e-08 -4.2592513796289524e-07 -0.09524123332598174 0.021444594199437624 -0.1266234459945187 1.321252091126653e-06 5.311587144475988e-06 1.603531743844561e-05 1.4267866930576943e-06 -4.323733219622225e-06 -1.437036303854548e-05 -0.025595342039985716 -0.005306913498788457 -0.010674319810495386 0.07263425697683666 -0.02980214187638824 -0.006549972892603915 -0.0054296287836444615 -0.021563331819183112 0.024375476793606445 0.06021786765456841</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="17.66921971277878" rms-held-out="18.899311287774687" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="17.402925734698677" rms-held-out="21.54546422056222" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.496123729291865" rms-held-out="4.507307370558633" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="1.8114486271365156" rms="4.355148806729199" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.7000152610103261" rms="4.75495755666098" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.055454964484181524" rms="4.72061174564123" flagged="false"/>
        <position-residual position="S04" samples="200" mean="-0.2281116976872115" rms="4.7552113461571555" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.40481573528504455" rms="4.230206942873407" flagged="false"/>
        <position-residual position="S06" samples="200" mean="-0.12062396705115686" rms="4.2443521462559115" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.4858093988781249" rms="4.777215273780147" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.09624907291697848" rms="4.149802872913047" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.03352063807995087" rms="4.326071963476485" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.2660568327372834" rms="4.267398064189254" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.9945866620966206" rms="4.307470560366083" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.5370504960491651" rms="4.789156839706406" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.9833223278073503" rms="4.563036028826034" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.34520753064025556" rms="4.3502808230286405" flagged="false"/>
        <position-residual position="S15" samples="200" mean="-0.2722563024563596" rms="4.197204247380298" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.3742138677062341" rms="4.223080749735157" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.15043763828890278" rms="4.565329285277673" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.047465869671212246" rms="4.104126339281437" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.01650366250253299" rms="4.511958817506649" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.3855928292246098" rms="4.5184269198416205" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.28023926695029466" rms="4.464261870314155" flagged="false"/>
        <position-residual position="S22" samples="200" mean="1.2437302661953318" rms="4.505248603024067" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.8858267582040877" rms="4.36287623541516" flagged="false"/>
        <position-residual position="S24" samples="200" mean="0.766857225370865" rms="4.239981722142621" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.2093588504612578" rms="4.543804390440795" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="0.01491304235227009" rms="4.560353870457841" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.2984852154231632" rms="4.381905744534726" flagged="false"/>
        <position-residual position="D004" samples="360" mean="-0.29727371719452655" rms="4.605308932973377" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.6153681954052317" rms="4.592458857840577" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.5383091820707122" rms="4.569362922192863" flagged="false"/>
        <position-residual position="D007" samples="60" mean="0.2558711668974212" rms="4.331664062960254" flagged="false"/>
        <position-residual position="D008" samples="60" mean="0.030182047348816354" rms="4.168531581856967" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="-0.25294787779350525" rms="4.481696626763934" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.015448834818283963" rms="4.43961538259608" flagged="false"/>
        <position-residual position="D011" samples="360" mean="0.2626371783787871" rms="4.370344092267664" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.4246947137182566" rms="4.873842672511757" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.7509265571216446" rms="4.896861644540748" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-0.49444533529283063" rms="3.9627015328194144" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.8824586145331921" rms="4.043527067680514" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.4901585248616698" rms="4.840136233327433" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.822626050055085" rms="4.565949072120375" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.20948711269489273" rms="4.44572927140468" flagged="false"/>
        <position-residual position="D019" samples="360" mean="-0.10312518767048573" rms="4.3776350639592465" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.3221504206780992" rms="4.5041367243567825" flagged="false"/>
        <position-residual position="D021" samples="120" mean="-0.7083025962847387" rms="4.901370904432883" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.2992969386287996" rms="3.881701164176782" flagged="false"/>
        <position-residual position="D023" samples="60" mean="-0.8331340698165093" rms="4.942026770621068" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-0.668877170918563" rms="4.841740228132673" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.14674388123351" rms="4.443771734921326" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="-0.14797027857015976" rms="4.3778734555219785" flagged="false"/>
        <position-residual position="D027" samples="360" mean="-0.01009604395927255" rms="4.4290795121062105" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-1.0633179401870976" rms="4.3910298379773325" flagged="false"/>
        <position-residual position="D029" samples="120" mean="0.7891219964856759" rms="4.498882815120458" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.26855225946751204" rms="5.028721906170618" flagged="false"/>
        <position-residual position="D031" samples="60" mean="0.43754390179626057" rms="4.060435785670502" flagged="false"/>
        <position-residual position="D032" samples="60" mean="1.1398042274856834" rms="4.805111003137253" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.018386825504421722" rms="4.546004311640195" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.17218854943712358" rms="4.568754601498285" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.3532474452222232" rms="4.362234636508244" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.8454618473479059" rms="4.491876478124035" flagged="false"/>
        <position-residual position="D037" samples="120" mean="0.11305349378380924" rms="4.465430229484058" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.5051801872905344" rms="4.95737462718034" flagged="false"/>
        <position-residual position="D039" samples="60" mean="-0.2634912377689034" rms="4.554022903571658" flagged="false"/>
        <position-residual position="D040" samples="60" mean="0.16749389423057437" rms="4.913749199680891" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="-0.20604445621574996" rms="4.665544904342369" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="0.24531408935945365" rms="4.421018352188337" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.15417147894913796" rms="4.341640562840067" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.029114164135535248" rms="4.46026482814122" flagged="false"/>
        <position-residual position="D045" samples="120" mean="-0.3923831528518349" rms="4.806143308527395" flagged="false"/>
        <position-residual position="D046" samples="120" mean="0.35486572136869654" rms="3.9789610392025057" flagged="false"/>
        <position-residual position="D047" samples="60" mean="-0.026938727300148457" rms="4.544395648885995" flagged="false"/>
        <position-residual position="D048" samples="60" mean="0.03343986050458625" rms="4.39372581219676" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.28395648898592474" rms="4.48838417412309" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="-0.11233372890601956" rms="4.554223728479022" flagged="false"/>
        <position-residual position="D051" samples="360" mean="0.2982877254037479" rms="4.49100465261984" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.04719489918691799" rms="4.459802998672258" flagged="false"/>
        <position-residual position="D053" samples="120" mean="0.6857564712625361" rms="4.174038293175121" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.7375505575400467" rms="4.815493419104318" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.6169161976085888" rms="4.635350164088758" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.25191288500366227" rms="5.37114582138912" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4946046177895571" rms="4.545517563194204" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.06737332325959855" rms="4.568320732564998" flagged="false"/>
        <position-residual position="D059" samples="360" mean="-0.015970547310743655" rms="4.389204602662394" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.2644382635575724" rms="4.507718018849388" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.5230223099476206" rms="4.514402373193766" flagged="false"/>
        <position-residual position="D062" samples="120" mean="0.14647768643116876" rms="4.579157386216532" flagged="false"/>
        <position-residual position="D063" samples="60" mean="0.530201408838451" rms="5.521887547584371" flagged="false"/>
        <position-residual position="D064" samples="60" mean="0.6175741996524096" rms="4.11453691905884" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.3082881466943945" rms="4.624629130939215" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="-0.5306888383638579" rms="4.271618818120024" flagged="false"/>
        <position-residual position="D067" samples="360" mean="-0.5682983436417999" rms="4.573432060684625" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.3883388451577048" rms="4.635166693550471" flagged="false"/>
        <position-residual position="D069" samples="120" mean="0.44056924039614387" rms="4.437943847555118" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.7621916652133223" rms="4.888175994331825" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.37451206269906834" rms="4.436082992938259" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.26888854015851393" rms="4.492695818035098" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="0.04453052927055978" rms="4.41532144501583" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="0.6101468210563326" rms="4.5602480834900065" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.4962955038427026" rms="4.458628632404085" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.13359474902244983" rms="4.2159363597067685" flagged="false"/>
        <position-residual position="D077" samples="120" mean="-0.40315674111479893" rms="4.345802888774412" flagged="false"/>
        <position-residual position="D078" samples="120" mean="0.019493392028380185" rms="4.633041569176978" flagged="false"/>
        <position-residual position="D079" samples="60" mean="-0.33874701999593526" rms="4.382195242686645" flagged="false"/>
        <position-residual position="D080" samples="60" mean="-0.43545140244532377" rms="3.7798731664443435" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.23638205686438596" rms="4.589122707684228" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="-0.11527197914438148" rms="4.475638211054596" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.7525882268600981" rms="4.726823289081264" flagged="false"/>
        <position-residual position="D084" samples="360" mean="-0.21053833076439332" rms="4.399355956123211" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.1308050540246768" rms="4.7356879173015605" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.10707220637414139" rms="4.3778625174768" flagged="false"/>
        <position-residual position="D087" samples="60" mean="0.6096560483856592" rms="4.816284630299225" flagged="false"/>
        <position-residual position="D088" samples="60" mean="0.5887247359496541" rms="4.526626906633234" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.06501949432094989" rms="4.490566889832946" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="0.4341622387692041" rms="4.461745868453198" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.005622803320875391" rms="4.336662623884743" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.14434368423826527" rms="4.588434222167237" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.370083967820392" rms="4.517233570376087" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.17538851108110975" rms="3.98648034830653" flagged="false"/>
        <position-residual position="D095" samples="60" mean="-0.9231596956669819" rms="5.838863672204666" flagged="false"/>
        <position-residual position="D096" samples="60" mean="-0.8711735691176727" rms="4.514166558369325" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="-0.08919214201887371" rms="4.445487394394297" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.9799102395991213" rms="4.535117719444273" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.32943732992134755" rms="4.569981587063324" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.05973434333282057" rms="4.3371819323147776" flagged="false"/>
        <position-residual position="D101" samples="120" mean="1.0656242107506841" rms="4.32241758654583" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.713485785832745" rms="4.070442375841802" flagged="false"/>
        <position-residual position="D103" samples="60" mean="0.2745678914070595" rms="3.789706689779651" flagged="false"/>
        <position-residual position="D104" samples="60" mean="0.7318318045581691" rms="4.246929962788333" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-7.356965141999365e-06" sigma="4.6014380653136715e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="4.9983870672973535e-06" sigma="3.9586790635930455e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-0.00023959886244538005" sigma="6.725614201648226e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-0.0004949726270974392" sigma="1.077300582888758e-05" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="-3.56581696500911e-07" sigma="7.329890783514621e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="-5.827054295859934e-07" sigma="7.522881741092807e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="4.741700838173398e-07" sigma="7.503277121021213e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="1.5703013541677988" sigma="1.0773005828887579e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="1.5705567279618018" sigma="6.725613253773166e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
      <bias-length-groups>
        <bias-length-group shortest="3.0" longest="3.0" positions="26" sigma="0.48481368110953593" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="6.0" longest="6.0" positions="26" sigma="0.48481368110953593" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="10.0" longest="10.0" positions="24" sigma="0.5406346103275987" sigma-data="0.5406346103275987" dof="12.487217817093288"/>
        <bias-length-group shortest="18.0" longest="18.0" positions="26" sigma="0.48481368110953593" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="72.0" longest="72.0" positions="26" sigma="0.48481368110953593" sigma-data="0.3428578177325928" dof="INF"/>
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
        <coefficients>-1.2349037473844195 -0.03823595583507289 0.06599645351536632 -0.12727166714080326 141421.43243908562 -141337.90685396327 60.06939762862642 7.3289074385811075 -14.376046928130384 -0.3885782148763046 7.127266279435921 0.004684624418579449 0.046447338438244556 12.684511594041467 -38.20181435620997 0.3436902495031173 38.927798863809436 -1.0791539869196933 0.006067744447499762 -13.006402548867335 0.15195802813433834 0.3490097848410678 -0.0015485709847927681</coefficients>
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
        <coefficients>1.00003172035277 -0.09938871683694428 0.019292497803182738 0.1362939632726414 -107.37660572157596 -74.94464556239159 200050.59590558574 0.03245997259724377 0.20327380025746436 0.42612380400885175 0.0718621296714237 0.08191212587888863 -11.673870966275379 -0.22236989826392523 -0.015739756636202164 0.0561931922883516 0.5074561845953648 -0.2845097336360593 -0.21564069154278792 -0.11692039088087733 -0.5052760189400273 0.2668906689400234 27.414296883133964</coefficients>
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
        <coefficients>-0.7330021680971548 -0.06105201280799846 -0.07833323552294613 -0.096186466762607 141341.7890409672 141451.3446510399 -39.27596543058873 4.808799508490195 9.627930389181271 -0.123225781144898 4.930965197624697 -0.03981988602066804 0.007068087568412896 -11.309943015771978 -34.374441159694214 0.7415069519347587 -33.38954920779482 -1.1030613599399082 -0.21279398473883743 -11.267907724081512 0.047387415972750715 0.5060327266470546 0.03535999991437885</coefficients>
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
        <coefficients>1.4718678331522859 0.01535416884649922 -0.14951299936073006 0.07133935241508137 47.93522942030179 -99.02646313990448 200064.5078769297 -0.055145107914125316 0.13485921934913836 0.09508109068206738 -0.14796232427788872 -0.038190194839153646 -8.550759230706545 -0.22856174543939559 -0.338072917704424 0.11000499270355198 0.4100771077766489 -0.24273517958895105 -0.17786559750475972 -0.09077581012424181 -0.7121785725528662 0.4497873338369074 41.13406718459231</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="15">
        <pinv>
          <row>3.5379449039684636e-06 -2.126752463620578e-09 3.5351077309180483e-06 1.7583361048509266e-09</row>
          <row>-3.5352060485042395e-06 1.1792317244452575e-09 3.537198769850025e-06 5.767069155403299e-10</row>
          <row>-1.0115724978906934e-09 2.499194226614689e-06 2.063121202921052e-09 2.4993680927411564e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="7">
        <pinv>
          <row>3.5379460198561417e-06 -3.682942550175811e-10 3.5351085466222072e-06 0.0</row>
          <row>-3.535205682510427e-06 1.7559786881163808e-09 3.5371990373883095e-06 0.0</row>
          <row>5.745941293103322e-10 4.998735882431289e-06 3.2225951730652793e-09 0.0</row>
        </pinv>
      </mask-table>
      <mask-table mask="13">
        <pinv>
          <row>3.53794625356941e-06 0.0 3.535108717464569e-06 -3.6826868141655277e-10</row>
          <row>-3.5352067968246346e-06 0.0 3.537198222834339e-06 1.7558567565404887e-09</row>
          <row>-2.5975186524304237e-09 0.0 9.038083963707438e-10 4.998388780405172e-06</row>
        </pinv>
      </mask-table>
    </masks>
    <limits step-tolerance="0.44970427285130116" false-alarm="1e-06">
      <residual-sigma>4.539230920811096 4.507770415930401 4.504468905299107 4.497042728513011</residual-sigma>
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
        <coefficients>-1.063125025705867 -0.02898316030180734 0.08215580358774799 -0.1202307475322196 141421.46769876743 -141337.82235737966 60.097730993180846</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.317192923534465e-06" sigma-noise="5.815266035866019e-07" sigma-stand="3.276126300821831e-10" sigma-total="5.815266959983741e-07" unit="rad/s" sigma-model="9.922830362102806e-12" formula-value="5.315074494432622e-06" sigma-noise-corrected="5.815266037153847e-07" coverage-factor="2.0">
            <stand-contributions>5.293955920339378e-28 2.6164480096402264e-19 3.859506049193738e-11 1.173121833673622e-18 4.973495166608832e-11 3.144026780491642e-10 6.71040350972335e-11 3.859506049193738e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.00147470426076e-06" sigma-noise="4.360170870012108e-12" sigma-stand="3.726213532484643e-11" sigma-total="3.8090548345063085e-11" unit="rad/s per reading unit" sigma-model="9.333643821824698e-12" formula-value="4.999482181712049e-06" sigma-noise-corrected="7.900831871418348e-12" coverage-factor="2.0">
            <stand-contributions>6.310887241768095e-34 2.461386092563293e-19 3.630340847551361e-11 1.1033946434514317e-18 9.408270669692561e-20 6.355700994627217e-12 4.1176391566852625e-12 3.630340847551361e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="3.931765510035605e-07" sigma-noise="1.0261643039792194e-07" sigma-stand="5.662255070274843e-11" sigma-total="1.0261644626788603e-07" unit="rad/s/(m/s^2)" sigma-model="1.236563860851639e-11" formula-value="3.905741699720086e-07" sigma-noise-corrected="1.0261643064605537e-07" coverage-factor="2.0">
            <stand-contributions>8.011323923817802e-13 8.421832823504843e-12 4.7432989182167115e-11 2.026788403125755e-11 7.600455307605565e-12 1.7356769078199065e-11 9.609648415194458e-12 4.743298918216711e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-5.582625530595522e-07" sigma-noise="1.0261643038792725e-07" sigma-stand="4.0030635900752856e-11" sigma-total="1.0261643845453228e-07" unit="rad/s/(m/s^2)" sigma-model="1.2325249852816127e-11" formula-value="-5.580172214488181e-07" sigma-noise-corrected="1.0261643064656362e-07" coverage-factor="2.0">
            <stand-contributions>1.137509888542944e-12 3.9212627069018514e-21 6.514006294718744e-12 8.145069223762763e-20 9.309552314499096e-12 3.4802043142338566e-11 1.6138503955038964e-11 6.514006294718743e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="2.919007981747545e-07" sigma-noise="1.0261643041703872e-07" sigma-stand="5.1653679925603417e-11" sigma-total="1.0261644360299785e-07" unit="rad/s/(m/s^2)" sigma-model="1.2034253785554863e-11" formula-value="2.9180891115494566e-07" sigma-noise-corrected="1.0261643060263102e-07" coverage-factor="2.0">
            <stand-contributions>5.947739868590853e-13 1.7651193701118118e-20 5.77673683268844e-12 1.8470664384780983e-19 9.307687010505138e-12 4.774859072791755e-11 1.6354924165371728e-11 5.776736832688439e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.0004252062637508658" sigma-noise="1.233243743481453e-06" sigma-stand="1.1333954817976466e-05" sigma-total="1.1567239515589351e-05" unit="rad" sigma-model="2.7096661675637553e-06" formula-value="0.00042498665286494486" sigma-noise-corrected="2.3113844758239243e-06" coverage-factor="2.0">
            <stand-contributions>8.33798057453452e-27 9.434944075448349e-15 1.1213067923163116e-06 6.750766274970522e-14 2.103010312414558e-13 3.895608518342998e-06 1.0583612987823473e-05 1.1213067923163114e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7851023904161702" sigma-noise="8.717770513360143e-07" sigma-stand="7.258701861221298e-06" sigma-total="7.407157604811138e-06" unit="rad" sigma-model="1.7726337124658201e-06" formula-value="0.7851074997769949" sigma-noise-corrected="1.4755443308873998e-06" coverage-factor="2.0">
            <stand-contributions>4.235164736271502e-27 5.467005670078958e-16 7.865911625740995e-07 4.2183093655476637e-16 8.643527498714087e-14 7.165707275076718e-06 8.464508517333131e-07 7.865911625740994e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>1.0316666871736693 -0.12336023219547564 0.033478636164880345 0.11719256109620302 -107.329515248934 -74.89673124848112 200050.5984487299</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-5.157027643960097e-06" sigma-noise="6.066972749674603e-07" sigma-stand="1.3869949281265022e-10" sigma-total="6.066972909776687e-07" unit="rad/s" sigma-model="9.886721927254899e-12" formula-value="-5.153929441956819e-06" sigma-noise-corrected="6.066972751233457e-07" coverage-factor="2.0">
            <stand-contributions>1.9852334701272667e-28 2.4785364594048785e-19 3.746406975265428e-11 1.3614584076409434e-18 4.973495166875468e-11 9.193083565390965e-11 8.30368186849113e-11 3.7464069752654275e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.998734288967082e-06" sigma-noise="4.734880014013827e-12" sigma-stand="3.8967302215025156e-11" sigma-total="3.985679633596628e-11" unit="rad/s per reading unit" sigma-model="9.583252011516786e-12" formula-value="4.995731284610809e-06" sigma-noise-corrected="8.373384754661074e-12" coverage-factor="2.0">
            <stand-contributions>3.2311742677852646e-32 2.40239054584244e-19 3.631412292363738e-11 1.3196852232045518e-18 6.168958095685848e-20 1.1841709852326762e-11 6.8060172450731985e-12 3.6314122923637375e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.860825312049046e-07" sigma-noise="1.0705805767898622e-07" sigma-stand="5.034856183784651e-11" sigma-total="1.0705806970313014e-07" unit="rad/s/(m/s^2)" sigma-model="1.087728616081546e-11" formula-value="-5.894222546880216e-07" sigma-noise-corrected="1.0705805786386466e-07" coverage-factor="2.0">
            <stand-contributions>1.1941955825160657e-12 8.421832874135116e-12 4.038748276607886e-11 2.026788406306652e-11 9.944830516480886e-15 1.5057821821176234e-11 1.3328121922323463e-11 4.038748276607885e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="5.543015632431302e-07" sigma-noise="1.0705805767856981e-07" sigma-stand="3.123238602542702e-11" sigma-total="1.0705806237611595e-07" unit="rad/s/(m/s^2)" sigma-model="1.0333498962836822e-11" formula-value="5.539772538277272e-07" sigma-noise-corrected="1.0705805782035464e-07" coverage-factor="2.0">
            <stand-contributions>1.1294390174807446e-12 1.9080612437272217e-20 5.872190767767751e-12 7.18288104536772e-20 1.0748666667854995e-11 2.0983633330062094e-11 1.9583466261689837e-11 5.87219076776775e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="3.1732163076503234e-07" sigma-noise="1.0705805767770844e-07" sigma-stand="3.561297220018848e-11" sigma-total="1.0705806370232038e-07" unit="rad/s/(m/s^2)" sigma-model="9.798262254677741e-12" formula-value="3.1715803983118115e-07" sigma-noise-corrected="1.0705805777897476e-07" coverage-factor="2.0">
            <stand-contributions>6.465712071597475e-13 4.6356160316590734e-20 5.0530226708760666e-12 1.5511749076388392e-19 1.0748664509368302e-11 2.763123917136469e-11 1.9054086155778916e-11 5.053022670876067e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5704219378736441" sigma-noise="9.472159194218236e-07" sigma-stand="1.0647413074816848e-05" sigma-total="1.0760791894729707e-05" unit="rad" sigma-model="1.8083712421321511e-06" formula-value="1.5704196006256002" sigma-noise-corrected="1.5579592471883863e-06" coverage-factor="2.0">
            <stand-contributions>4.202077511769381e-27 2.021999572791346e-15 8.041152067788963e-07 2.6378747672089087e-15 1.2734350538266444e-13 1.3226641427096963e-06 1.0533987728915387e-05 8.041152067788961e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5713328385487282" sigma-noise="9.472157830962094e-07" sigma-stand="6.1259212209310006e-06" sigma-total="6.327924698512122e-06" unit="rad" sigma-model="1.8343596598954373e-06" formula-value="1.5713373891922071" sigma-noise-corrected="1.5861021987838511e-06" coverage-factor="2.0">
            <stand-contributions>4.963083675318167e-29 1.366129705281929e-14 8.197900130626362e-07 5.81775345810083e-14 6.14110816340307e-14 5.892977195106367e-06 1.45634966983779e-06 8.197900130626362e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.5639583506095756 -0.022277106123988727 -0.12405739100397466 -0.1227512186868442 141341.81294168092 141451.27835230168 -39.26743358178402</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="2.8202862710230124e-06" sigma-noise="6.833292554359507e-07" sigma-stand="3.284745342405143e-10" sigma-total="6.833293344917758e-07" unit="rad/s" sigma-model="4.986479937283049e-12" formula-value="2.8212742282644218e-06" sigma-noise-corrected="6.83329255543368e-07" coverage-factor="2.11" effective-dof="23.49939029998613">
            <stand-contributions>1.0587911840678755e-27 1.1589009751844516e-19 2.0468939129162995e-11 5.105603117176992e-19 4.973495166631018e-11 3.1656561608326387e-10 6.917367777798199e-11 2.046893912916299e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.000876869674152e-06" sigma-noise="4.619396501361155e-12" sigma-stand="3.850299887631503e-11" sigma-total="3.9233485656738844e-11" unit="rad/s per reading unit" sigma-model="8.841929299356939e-12" formula-value="5.002628849526862e-06" sigma-noise-corrected="7.535613731343728e-12" coverage-factor="2.0">
            <stand-contributions>2.3728936029048037e-32 2.0544191515511195e-19 3.629512728650713e-11 9.054411655967088e-19 8.376405859779385e-20 1.1577574724534742e-11 4.2345080677852604e-12 3.6295127286507123e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="5.174800319804842e-07" sigma-noise="1.2058056936994602e-07" sigma-stand="5.96301638043985e-11" sigma-total="1.205805842549397e-07" unit="rad/s/(m/s^2)" sigma-model="1.2009450256923626e-11" formula-value="5.198135495213655e-07" sigma-noise-corrected="1.2058056951062297e-07" coverage-factor="2.11" effective-dof="23.49939127612288">
            <stand-contributions>1.0544118538406202e-12 8.421832869239736e-12 4.837479656090194e-11 2.02678837999675e-11 7.600453966893807e-12 2.3587928799080827e-11 9.75965322695275e-12 4.8374796560901935e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.799204801054339e-07" sigma-noise="1.2058056939286369e-07" sigma-stand="4.833663766747544e-11" sigma-total="1.2058057926925983e-07" unit="rad/s/(m/s^2)" sigma-model="1.288618999501701e-11" formula-value="1.7998340453408425e-07" sigma-noise-corrected="1.205805695810055e-07" coverage-factor="2.11" effective-dof="23.499387386944242">
            <stand-contributions>3.6660407213358835e-13 3.8831632874491984e-20 6.409286894086872e-12 2.078946223340804e-19 9.309229552716137e-12 4.384753438516441e-11 1.6897880572786057e-11 6.409286894086871e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.88457461161195e-07" sigma-noise="1.205805693639558e-07" sigma-stand="3.0651299054073125e-11" sigma-total="1.205805734667105e-07" unit="rad/s/(m/s^2)" sigma-model="1.28095737622058e-11" formula-value="-6.886917370682177e-07" sigma-noise-corrected="1.2058056957096626e-07" coverage-factor="2.11" effective-dof="23.49938288319773">
            <stand-contributions>1.4027936597575974e-12 2.163042852471042e-20 8.788459035454598e-12 1.345749503365893e-19 9.308010919560689e-12 2.2153586247432195e-11 1.679596589688273e-11 8.788459035454597e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.141870257532511" sigma-noise="1.3058281437567684e-06" sigma-stand="1.1812875910038924e-05" sigma-total="1.2044205031052558e-05" unit="rad" sigma-model="2.701181149465566e-06" formula-value="3.141869257649609" sigma-noise-corrected="2.349220629071229e-06" coverage-factor="2.0">
            <stand-contributions>7.44462551297725e-27 1.3693022882767595e-14 1.4922494929817477e-06 7.117346069028655e-14 1.209441655417307e-13 5.028830906773201e-06 1.0583280226010421e-05 1.4922494929817475e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7857852692243235" sigma-noise="9.23717304333899e-07" sigma-stand="4.809794909058116e-06" sigma-total="5.071695022933802e-06" unit="rad" sigma-model="1.86155952490368e-06" formula-value="0.7857860569463284" sigma-noise-corrected="1.6087148095452254e-06" coverage-factor="2.0">
            <stand-contributions>8.867376166568457e-27 1.284372231721094e-15 9.779963790021213e-07 6.630649143770236e-15 8.740399254575527e-14 4.635701593708379e-06 8.236237701622503e-07 9.779963790021212e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>1.757291682182878 -0.003398293344576093 -0.1796609295224532 0.10804488416009178 48.00899644835817 -98.96224371132381 200064.4636390321</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-8.783625960529347e-06" sigma-noise="6.308814345000492e-07" sigma-stand="1.4109389185849305e-10" sigma-total="6.308814505306041e-07" unit="rad/s" sigma-model="1.6780592953237947e-11" formula-value="-8.775711245571919e-06" sigma-noise-corrected="6.308814347530864e-07" coverage-factor="2.13" effective-dof="21.35906597828917">
            <stand-contributions>2.646977960169689e-28 4.256674956959472e-19 6.375733064256806e-11 2.309155674930463e-18 4.9734951669437044e-11 7.847234881764358e-11 8.467800299065012e-11 6.375733064256805e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.998388172883443e-06" sigma-noise="4.363510600631099e-12" sigma-stand="3.8938638373828935e-11" sigma-total="3.978551419544476e-11" unit="rad/s per reading unit" sigma-model="9.549122139293492e-12" formula-value="4.993884289122136e-06" sigma-noise-corrected="8.165144296833545e-12" coverage-factor="2.0">
            <stand-contributions>1.8680226235633562e-32 2.42223336693035e-19 3.628158727050018e-11 1.3140566385608722e-18 6.171530545708451e-20 1.1848816006415574e-11 6.804851727873426e-12 3.628158727050017e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.4049031810651e-07" sigma-noise="1.1132560466549934e-07" sigma-stand="5.154010794096562e-11" sigma-total="1.1132561675346254e-07" unit="rad/s/(m/s^2)" sigma-model="1.0857108725346001e-11" formula-value="-5.455384951462344e-07" sigma-noise-corrected="1.1132560482277243e-07" coverage-factor="2.13" effective-dof="21.35907327052882">
            <stand-contributions>1.1012973700965618e-12 8.421832875966367e-12 4.065735292452001e-11 2.0267884037423814e-11 8.357248877567508e-15 1.7795927594428477e-11 1.368246393150092e-11 4.065735292452001e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-6.227009499169545e-07" sigma-noise="1.1132560466406263e-07" sigma-stand="3.2731134897194655e-11" sigma-total="1.1132560961397976e-07" unit="rad/s/(m/s^2)" sigma-model="1.059991023391751e-11" formula-value="-6.221252923327146e-07" sigma-noise-corrected="1.1132560480229618e-07" coverage-factor="2.13" effective-dof="21.359067790398285">
            <stand-contributions>1.2688088861658967e-12 7.583601680655195e-20 6.502631135552167e-12 3.8483232627705414e-19 1.0748665625791374e-11 2.2732602068086026e-11 1.986719034855756e-11 6.502631135552167e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="6.469061907294899e-07" sigma-noise="1.1132560466417609e-07" sigma-stand="3.565448039981165e-11" sigma-total="1.1132561045541496e-07" unit="rad/s/(m/s^2)" sigma-model="9.824794819040675e-12" formula-value="6.463500559138833e-07" sigma-noise-corrected="1.1132560474584821e-07" coverage-factor="2.13" effective-dof="21.359068428545626">
            <stand-contributions>1.3181292294845093e-12 2.83295841646547e-20 6.4713529149808956e-12 7.689482599013676e-20 1.0748666902619375e-11 2.7273901294802876e-11 1.917831544367446e-11 6.471352914980895e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5703016750519536" sigma-noise="8.729835649697216e-07" sigma-stand="1.0647694858770262e-05" sigma-total="1.0754794348824708e-05" unit="rad" sigma-model="1.8020534350213667e-06" formula-value="1.570300132265671" sigma-noise-corrected="1.5139998943293218e-06" coverage-factor="2.0">
            <stand-contributions>3.689225531986504e-27 1.769924594009027e-15 8.043161541064517e-07 3.2619761907260795e-15 1.2729750848878752e-13 1.3243250682180325e-06 1.053404837651023e-05 8.043161541064517e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5705563591925538" sigma-noise="8.729835398345824e-07" sigma-stand="6.119939686751238e-06" sigma-total="6.311475589351343e-06" unit="rad" sigma-model="1.8282290837406662e-06" formula-value="1.5705615822081578" sigma-noise-corrected="1.5430691317970964e-06" coverage-factor="2.0">
            <stand-contributions>2.0514079191315086e-27 1.329902106375412e-14 8.20387607459971e-07 5.909672115943936e-14 6.143383167535492e-14 5.886609738554896e-06 1.4566129790321317e-06 8.20387607459971e-08</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.045927934718091444"/>
      <normalised-error channel="G1" parameter="beta" value="0.6327289188209207"/>
      <normalised-error channel="G1" parameter="tau" value="0.00810446285380343"/>
      <normalised-error channel="G1" parameter="rho" value="0.008104462013249415"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.008104462071841602"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.9996503706152678"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.2922294408675637"/>
      <normalised-error channel="G2" parameter="mu" value="0.04791586310147262"/>
      <normalised-error channel="G2" parameter="beta" value="0.6319355108903918"/>
      <normalised-error channel="G2" parameter="tau" value="0.008455254255139691"/>
      <normalised-error channel="G2" parameter="rho" value="0.008455253776304524"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.00845525377111233"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.9111964530018395"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.9111961402555866"/>
      <normalised-error channel="G3" parameter="mu" value="0.05396812422023442"/>
      <normalised-error channel="G3" parameter="beta" value="0.6331884104870461"/>
      <normalised-error channel="G3" parameter="tau" value="0.00952323813647902"/>
      <normalised-error channel="G3" parameter="rho" value="0.009523237470017805"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.009523237420552947"/>
      <normalised-error channel="G3" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.29303087537452777"/>
      <normalised-error channel="G4" parameter="mu" value="0.04982588467333341"/>
      <normalised-error channel="G4" parameter="beta" value="0.6312681786478612"/>
      <normalised-error channel="G4" parameter="tau" value="0.008792297421163182"/>
      <normalised-error channel="G4" parameter="rho" value="0.008792296966091852"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.008792296966868238"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.9107338336029959"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.9107336934485849"/>
    </table>
  </canonical>
  <noise>
    <channels>
      <noise-channel channel="G1" averaging-time="10.0" budget-value="0.2990159518136188">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.4593383689710056 3.1730641633960825 2.2171806341336704 1.6013384999801101 1.0664811577351874 0.694339861208771</sigma-of-mean>
        <allan-deviation>4.471373537737147 3.1829156025813274 2.181281896516049 1.5425602364656041 1.076162727343773 0.7475398795340469</allan-deviation>
      </noise-channel>
      <noise-channel channel="G2" averaging-time="10.0" budget-value="0.34422809656423803">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.452521492499889 3.155843654122192 2.2757664741255392 1.62327931484122 1.1450960470383071 0.7832705501719159</sigma-of-mean>
        <allan-deviation>4.402631302869581 3.1708535519076104 2.208799014641819 1.529407746044173 1.1238837431648938 0.8605702414105951</allan-deviation>
      </noise-channel>
      <noise-channel channel="G3" averaging-time="10.0" budget-value="0.3302689828720116">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.418386770805919 3.1725099059394664 2.241993704176683 1.5645844960425705 1.1802821290353265 0.8294216516918351</sigma-of-mean>
        <allan-deviation>4.4293629853371845 3.1051409340361453 2.2039712890351795 1.51098256469239 1.224922290465234 0.8256724571800291</allan-deviation>
      </noise-channel>
      <noise-channel channel="G4" averaging-time="10.0" budget-value="0.3000860077708409">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.338918539785652 3.0780556927597873 2.163042576864761 1.543376109720313 1.11130348233833 0.81757229949355</sigma-of-mean>
        <allan-deviation>4.397767062112191 3.0260664838658773 2.075025636946193 1.5039371523220812 1.077365302975623 0.7502150194271022</allan-deviation>
      </noise-channel>
    </channels>
  </noise>
  <budget monte-carlo-runs="0">
    <entries>
      <budget-entry position="S01" channel="G1" sigma-stand="0.00013977913261738577" sigma-channel="0.16896456839799018" sigma-noise="0.2990159518136188" total="0.3434524484570308">
        <stand>7.651089236608058e-07 1.1693936518358531e-05 0.0 2.8116797392675374e-05 8.435320757945475e-05 6.61769659232148e-05 8.435320757945475e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 5.842945824743481e-05 0.09872822020885984 0.07526546502955145 0.07114641621057122 6.714082783115914e-05 6.267541248505394e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00016699880928908482" sigma-channel="0.1736673653201697" sigma-noise="0.34422809656423803" total="0.3855559156984755">
        <stand>1.9892371582682874e-06 1.1248395884821639e-05 0.0 5.848531368608437e-05 4.4728419889703304e-08 0.00015600507335114406 4.4728419889703304e-08 0.0</stand>
        <channel-parameters>0.09188934965130247 8.061710895884346e-05 7.71649748555594e-05 0.10435110505495433 0.10405541987127236 3.313110192466703e-08 7.220512696510598e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00014204246449540643" sigma-channel="0.1693975434635474" sigma-noise="0.3302689828720116" total="0.3711780555944266">
        <stand>1.2204331998750634e-06 1.1681762448311976e-05 0.0 2.81299864184198e-05 8.442090945970155e-05 7.066139430359349e-05 8.442090945970155e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 6.525566561974748e-05 0.09856383457864193 0.07146616408082619 0.07556920972466648 6.946624555889806e-05 4.416700207984123e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.00017560196534797487" sigma-channel="0.17390233103860694" sigma-noise="0.3000860077708409" total="0.34683376945815503">
        <stand>3.0742522462410164e-07 1.1262017542877019e-05 0.0 5.845848169522886e-05 5.910091628663822e-08 0.0001652020629917149 5.910091628663822e-08 0.0</stand>
        <channel-parameters>0.09205845812580668 7.550356869133283e-05 3.448781071211607e-05 0.10446063286399099 0.10418840859007342 4.37758903029457e-08 7.638771399753401e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="7.189315645895248e-05" sigma-channel="0.16896456494485462" sigma-noise="0.2990159518136188" total="0.3434524258389134">
        <stand>7.651089236608058e-07 3.7371719257068144e-06 0.0 6.943976615476205e-05 3.585058304688792e-08 1.8226091347500102e-05 3.585058304688792e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 1.4217188308549036e-05 0.09872822020885984 0.07526546502955145 0.07114641621057122 2.8535225785344503e-08 0.000102377025339532</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.00022985091303392505" sigma-channel="0.1736673698126114" sigma-noise="0.34422809656423803" total="0.38555595006861315">
        <stand>1.9892371582682874e-06 1.3093546323842976e-08 0.0 5.407788780225537e-10 0.00011939408060042534 0.00015594098890760573 0.00011939408060042534 0.0</stand>
        <channel-parameters>0.09188934965130247 1.5576943685625402e-05 7.71649748555594e-05 0.10435110505495433 0.10405541987127236 8.84372276804979e-05 7.217545531720239e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="2.738003301427053e-05" sigma-channel="0.16939754771074117" sigma-noise="0.3302689828720116" total="0.3711780313641853">
        <stand>1.2204331998750634e-06 1.964374033624355e-05 0.0 1.3220057272865633e-05 2.3440658904515278e-08 1.3694130240456953e-05 2.3440658904515278e-08 0.0</stand>
        <channel-parameters>0.09034693765266817 0.00011044323884205784 0.09856383457864193 0.07146616408082619 0.07556920972466648 1.9288285069953158e-08 1.660735538531536e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.000236252257641513" sigma-channel="0.17390233745688835" sigma-noise="0.3000860077708409" total="0.3468338086864369">
        <stand>3.0742522462410164e-07 1.609879507412466e-09 0.0 3.8476296066638486e-08 0.00011940238353509263 0.00016523067166753064 0.00011940238353509263 0.0</stand>
        <channel-parameters>0.09205845812580668 1.0452835545706143e-05 3.448781071211607e-05 0.10446063286399099 0.10418840859007342 8.844102548582981e-05 7.640094974226712e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00016029153057186128" sigma-channel="0.1689645683975201" sigma-noise="0.2990159518136188" total="0.3434524574175288">
        <stand>7.651089236608058e-07 1.1687176053055933e-05 0.0 2.8151907454467898e-05 8.435320757945475e-05 0.00010262914861821501 8.435320757945475e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 5.839189329080067e-05 0.09872822020885984 0.07526546502955145 0.07114641621057122 6.714082783115914e-05 6.270914496174528e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.00016686531371453003" sigma-channel="0.1736673536142057" sigma-noise="0.34422809656423803" total="0.3855559103679165">
        <stand>1.9892371582682874e-06 1.1266148388544816e-05 0.0 5.84425907237255e-05 4.4728419889688686e-08 0.0001558769044640674 4.4728419889688686e-08 0.0</stand>
        <channel-parameters>0.09188934965130247 4.941450804388104e-05 7.71649748555594e-05 0.10435110505495433 0.10405541987127236 3.3131101924656194e-08 7.214580589266047e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00015746611117223295" sigma-channel="0.16939754346922475" sigma-noise="0.3302689828720116" total="0.3711780618197918">
        <stand>1.2204331998750634e-06 1.1686182732383418e-05 0.0 2.810702994428049e-05 8.442090945970155e-05 9.804965478450741e-05 8.442090945970155e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 6.52807525909691e-05 0.09856383457864193 0.07146616408082619 0.07556920972466648 6.946624555889806e-05 4.415170167722607e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00017566163545660885" sigma-channel="0.17390232320996016" sigma-noise="0.3000860077708409" total="0.3468337655630905">
        <stand>3.0742522462410164e-07 1.125409244287002e-05 0.0 5.8477554145772674e-05 5.910091628662359e-08 0.00016525928034334637 5.910091628662359e-08 0.0</stand>
        <channel-parameters>0.09205845812580668 5.453353278892427e-05 3.448781071211607e-05 0.10446063286399099 0.10418840859007342 4.377589030293486e-08 7.641417239081872e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="2.9868706501323955e-05" sigma-channel="0.1689645660509359" sigma-noise="0.2990159518136188" total="0.343452420157327">
        <stand>7.651089236608058e-07 1.964394064570765e-05 0.0 1.31710613076188e-05 3.585058304689825e-08 1.8226091347500122e-05 3.585058304689825e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 0.00010260416322968644 0.09872822020885984 0.07526546502955145 0.07114641621057122 2.853522578535273e-08 2.3007532107267213e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.00022985091677923055" sigma-channel="0.1736673698169968" sigma-noise="0.34422809656423803" total="0.38555595007059074">
        <stand>1.9892371582682874e-06 4.6589573993353325e-09 0.0 4.3263741236894465e-08 0.00011939408060042534 0.00015594098890760573 0.00011939408060042534 0.0</stand>
        <channel-parameters>0.09188934965130247 1.5625657229336994e-05 7.71649748555594e-05 0.10435110505495433 0.10405541987127236 8.84372276804979e-05 7.217547754056406e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="7.090257074963362e-05" sigma-channel="0.16939752726398608" sigma-noise="0.3302689828720116" total="0.37117802779480435">
        <stand>1.2204331998750634e-06 3.7242048444518426e-06 0.0 6.945707363556593e-05 2.344065890452562e-08 1.3694130240456974e-05 2.344065890452562e-08 0.0</stand>
        <channel-parameters>0.09034693765266817 2.009317936865875e-05 0.09856383457864193 0.07146616408082619 0.07556920972466648 1.9288285069961668e-08 7.171134837175196e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.00023625225549213244" sigma-channel="0.1739023374607633" sigma-noise="0.3000860077708409" total="0.3468338086883783">
        <stand>3.0742522462410164e-07 9.534979514408847e-09 0.0 1.940384552280878e-08 0.00011940238353509263 0.00016523067166753064 0.00011940238353509263 0.0</stand>
        <channel-parameters>0.09205845812580668 1.051720035670241e-05 3.448781071211607e-05 0.10446063286399099 0.10418840859007342 8.844102548582981e-05 7.640093664608562e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.00013977913261738577" sigma-channel="0.1689645759541668" sigma-noise="0.2990159518136188" total="0.343452452174361">
        <stand>7.651089236608056e-07 1.1693936518358534e-05 0.0 2.811679739267537e-05 8.435320757945475e-05 6.61769659232148e-05 8.435320757945473e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 7.72492970297208e-05 0.09872822020885984 0.07526546502955146 0.0711464162105712 6.714082783115913e-05 6.267541248505394e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00016699880928908485" sigma-channel="0.17366735868926597" sigma-noise="0.34422809656423803" total="0.3855559127116933">
        <stand>1.989237158268288e-06 1.1248395884821635e-05 0.0 5.848531368608438e-05 4.4728419889703304e-08 0.00015600507335114408 4.472841988970297e-08 0.0</stand>
        <channel-parameters>0.09188934965130247 6.477634710478177e-05 7.716497485557701e-05 0.10435110505495433 0.10405541987127236 3.3131101924666776e-08 7.220512696510598e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00014204246449540643" sigma-channel="0.16939754824312914" sigma-noise="0.3302689828720116" total="0.37117805777572316">
        <stand>1.2204331998750634e-06 1.1681762448311976e-05 0.0 2.8129986418419797e-05 8.442090945970155e-05 7.066139430359347e-05 8.442090945970154e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 7.666551199626159e-05 0.09856383457864193 0.07146616408082618 0.07556920972466648 6.946624555889805e-05 4.4167002079841235e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.0001756019653479749" sigma-channel="0.1739023224790567" sigma-noise="0.3000860077708409" total="0.34683376516639963">
        <stand>3.0742522462410153e-07 1.1262017542877017e-05 0.0 5.8458481695228865e-05 5.910091628663822e-08 0.00016520206299171493 5.9100916286640834e-08 0.0</stand>
        <channel-parameters>0.09205845812580668 5.218943836478126e-05 3.4487810712098437e-05 0.10446063286399099 0.10418840859007342 4.377589030294764e-08 7.638771399753401e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="2.9868706501323952e-05" sigma-channel="0.16896457852743882" sigma-noise="0.2990159518136188" total="0.3434524262952572">
        <stand>7.651089236608056e-07 1.964394064570765e-05 0.0 1.31710613076188e-05 3.585058304688793e-08 1.8226091347500115e-05 3.5850583046893925e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 0.00012142400201197244 0.09872822020885984 0.07526546502955146 0.0711464162105712 2.8535225785349278e-08 2.3007532107267213e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.00022985091677923055" sigma-channel="0.17366736911417363" sigma-noise="0.34422809656423803" total="0.3855559497540155">
        <stand>1.989237158268288e-06 4.6589573993346e-09 0.0 4.326374123691366e-08 0.00011939408060042534 0.00015594098890760573 0.00011939408060042534 0.0</stand>
        <channel-parameters>0.09188934965130247 2.1510462472467068e-07 7.716497485557701e-05 0.10435110505495433 0.10405541987127236 8.84372276804979e-05 7.217547754056406e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="7.090257074963362e-05" sigma-channel="0.16939752900162885" sigma-noise="0.3302689828720116" total="0.37117802858782645">
        <stand>1.2204331998750634e-06 3.7242048444518426e-06 0.0 6.945707363556593e-05 2.3440658904494615e-08 1.369413024045697e-05 2.34406589045215e-08 0.0</stand>
        <channel-parameters>0.09034693765266817 3.150302574517285e-05 0.09856383457864193 0.07146616408082618 0.07556920972466648 1.9288285069958276e-08 7.171134837175196e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.00023625225549213244" sigma-channel="0.1739023376135787" sigma-noise="0.3000860077708409" total="0.34683380876499986">
        <stand>3.0742522462410153e-07 9.534979514409578e-09 0.0 1.9403845522827973e-08 0.00011940238353509263 0.00016523067166753064 0.00011940238353509263 0.0</stand>
        <channel-parameters>0.09205845812580668 1.2796929969849144e-05 3.4487810712098437e-05 0.10446063286399099 0.10418840859007342 8.844102548582981e-05 7.640093664608562e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.0001602915305718613" sigma-channel="0.1689645759495126" sigma-noise="0.2990159518136188" total="0.3434524611328004">
        <stand>7.651089236608056e-07 1.1687176053055933e-05 0.0 2.815190745446789e-05 8.435320757945475e-05 0.00010262914861821502 8.435320757945476e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 7.721173207308668e-05 0.09872822020885984 0.07526546502955146 0.0711464162105712 6.714082783115914e-05 6.270914496174526e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.00016686531371453" sigma-channel="0.17366735884390658" sigma-noise="0.34422809656423803" total="0.3855559127235498">
        <stand>1.989237158268288e-06 1.1266148388544816e-05 0.0 5.844259072372549e-05 4.4728419889717935e-08 0.00015587690446406739 4.472841988971828e-08 0.0</stand>
        <channel-parameters>0.09188934965130247 6.525526989794272e-05 7.716497485557701e-05 0.10435110505495433 0.10405541987127236 3.313110192467812e-08 7.214580589266046e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00015746611117223297" sigma-channel="0.16939754825049624" sigma-noise="0.3302689828720116" total="0.3711780640018595">
        <stand>1.2204331998750634e-06 1.1686182732383417e-05 0.0 2.810702994428051e-05 8.442090945970155e-05 9.804965478450744e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 7.669059896748317e-05 0.09856383457864193 0.07146616408082618 0.07556920972466648 6.946624555889807e-05 4.415170167722607e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00017566163545660885" sigma-channel="0.1739023320837702" sigma-noise="0.3000860077708409" total="0.34683377001241567">
        <stand>3.0742522462410153e-07 1.1254092442870024e-05 0.0 5.847755414577267e-05 5.9100916286652844e-08 0.00016525928034334637 5.910091628665023e-08 0.0</stand>
        <channel-parameters>0.09205845812580668 7.784766311547583e-05 3.4487810712098437e-05 0.10446063286399099 0.10418840859007342 4.3775890302954594e-08 7.64141723908187e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="7.18931564589525e-05" sigma-channel="0.16896456757652095" sigma-noise="0.2990159518136188" total="0.34345242713358576">
        <stand>7.651089236608056e-07 3.7371719257068144e-06 0.0 6.943976615476205e-05 3.58505830468776e-08 1.8226091347500136e-05 3.585058304685094e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 3.303702709083504e-05 0.09872822020885984 0.07526546502955146 0.0711464162105712 2.8535225785315065e-08 0.000102377025339532</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.00022985091303392505" sigma-channel="0.17366736911423158" sigma-noise="0.34422809656423803" total="0.3855559497540394">
        <stand>1.989237158268288e-06 1.3093546323847755e-08 0.0 5.407788780320011e-10 0.00011939408060042534 0.00015594098890760573 0.00011939408060042534 0.0</stand>
        <channel-parameters>0.09188934965130247 2.638181684362852e-07 7.716497485557701e-05 0.10435110505495433 0.10405541987127236 8.84372276804979e-05 7.217545531720239e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="2.7380033014270546e-05" sigma-channel="0.16939755553395155" sigma-noise="0.3302689828720116" total="0.3711780349345278">
        <stand>1.2204331998750634e-06 1.964374033624355e-05 0.0 1.3220057272865633e-05 2.3440658904484275e-08 1.3694130240456989e-05 2.3440658904478045e-08 0.0</stand>
        <channel-parameters>0.09034693765266817 0.00012185308521857193 0.09856383457864193 0.07146616408082618 0.07556920972466648 1.928828506992252e-08 1.660735538531536e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.000236252257641513" sigma-channel="0.1739023376183328" sigma-noise="0.3000860077708409" total="0.34683380876738507">
        <stand>3.0742522462410153e-07 1.6098795074172486e-09 0.0 3.847629606664793e-08 0.00011940238353509263 0.00016523067166753064 0.00011940238353509263 0.0</stand>
        <channel-parameters>0.09205845812580668 1.286129478084544e-05 3.4487810712098437e-05 0.10446063286399099 0.10418840859007342 8.844102548582981e-05 7.640094974226712e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.411178551608491e-05" sigma-channel="0.16896590013338614" sigma-noise="0.2990159518136188" total="0.3434530794373158">
        <stand>1.3186212109349321e-06 1.9641736192799587e-05 0.0 1.3212087875223359e-05 3.585058304688792e-08 4.509764752266983e-05 1.8226091347500115e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 0.00012348171961660602 0.09866990986495498 0.07526467902244827 0.07123122339596227 1.4507034128427562e-05 2.120406734220618e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0001969019644064502" sigma-channel="0.17366737943847788" sigma-noise="0.34422809656423803" total="0.3855559361696435">
        <stand>3.8482913697287576e-07 1.5296474410763357e-10 0.0 4.628983843075474e-08 0.00011939408060042534 1.4060399957999475e-05 0.00015594098890760573 0.0</stand>
        <channel-parameters>0.09188934965130247 6.423662947650051e-06 5.385811603487712e-05 0.10435113374694704 0.1040554066348784 0.00011550814472032373 5.525734518763383e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.00022833842111474073" sigma-channel="0.1693939506981017" sigma-noise="0.3302689828720116" total="0.37117645900414886">
        <stand>1.5676717442822757e-06 3.7394261499758934e-06 0.0 6.944685143738288e-05 2.3440658904515278e-08 0.00021705206455473007 1.3694130240456952e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 2.1505909484530576e-05 0.09864023251517315 0.07138275504323362 0.07554033747864206 1.1268296208692341e-05 7.089302014428945e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.00020389198309320747" sigma-channel="0.1739023506474779" sigma-noise="0.3000860077708409" total="0.3468337947670329">
        <stand>2.990965804976888e-06 1.088340728758543e-08 0.0 5.691434577613652e-09 0.00011940238353509263 2.211490182795226e-06 0.00016523067166753064 0.0</stand>
        <channel-parameters>0.09205845812580668 2.321980491527995e-05 7.124626204072572e-05 0.10446061067759593 0.10418841117391581 0.0001223859156856279 5.521444272934023e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00017082781127115604" sigma-channel="0.16896589082566066" sigma-noise="0.2990159518136188" total="0.3434531130789974">
        <stand>1.3186212109349321e-06 1.1687031903284781e-05 0.0 2.810018082892198e-05 8.440305727071492e-05 0.00012945085510212458 6.612711623195463e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 7.928089788350595e-05 0.09866990986495498 0.07526467902244827 0.07123122339596227 5.2633793702731566e-05 6.088224896366942e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.00016746912305035748" sigma-channel="0.17366738040250607" sigma-noise="0.34422809656423803" total="0.3855559226960653">
        <stand>3.8482913697287576e-07 1.1263467411205264e-05 0.0 5.844904273160837e-05 6.408444353832593e-08 1.4105128377889172e-05 0.00015589626048771602 0.0</stand>
        <channel-parameters>0.09188934965130247 5.862704260964706e-05 5.385811603487712e-05 0.10435113374694704 0.1040554066348784 0.00011547501361839905 2.721483058580428e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00018778686280469892" sigma-channel="0.16939397201934117" sigma-noise="0.3302689828720116" total="0.37117644600339106">
        <stand>1.5676717442822757e-06 1.169523911092435e-05 0.0 2.8128824916164198e-05 8.435552454405044e-05 0.0001326311550950285 9.81150397001585e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 6.665849415332054e-05 0.09864023251517315 0.07138275504323362 0.07554033747864206 8.073454176759041e-05 4.332731586424192e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00017560854556885507" sigma-channel="0.17390234532071264" sigma-noise="0.3000860077708409" total="0.34683377662252973">
        <stand>2.990965804976888e-06 1.126624098293985e-05 0.0 5.8448317615071884e-05 2.8608675815726508e-08 2.1523892665085956e-06 0.000165171570751244 0.0</stand>
        <channel-parameters>0.09205845812580668 4.17831674537553e-05 7.124626204072572e-05 0.10446061067759593 0.10418841117391581 0.00012234213979532498 1.2736547477473362e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0002255724962320932" sigma-channel="0.16896588722026848" sigma-noise="0.2990159518136188" total="0.3434531428973797">
        <stand>1.3186212109349321e-06 3.725567148467378e-06 0.0 6.944755959485986e-05 3.585058304689826e-08 0.00021380406268157933 1.8226091347500105e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 3.504251119377172e-05 0.09866990986495498 0.07526467902244827 0.07123122339596227 1.4507034128427554e-05 0.00010052669810844135</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.00019690836819651403" sigma-channel="0.17366737943746674" sigma-noise="0.34422809656423803" total="0.38555593617245854">
        <stand>3.8482913697287576e-07 1.2237584299966517e-08 0.0 1.647089183763124e-08 0.00011939408060042534 1.4149856797778867e-05 0.00015594098890760573 0.0</stand>
        <channel-parameters>0.09188934965130247 6.353868835780332e-06 5.385811603487712e-05 0.10435113374694704 0.1040554066348784 0.00011550814472032373 5.526223659890775e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.543965442601769e-05" sigma-channel="0.16939397211483279" sigma-noise="0.3302689828720116" total="0.37117640268436936">
        <stand>1.5676717442822757e-06 1.964663178780136e-05 0.0 1.3166245130915169e-05 2.344065890450495e-08 4.821024563532693e-05 1.3694130240456962e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 0.0001117859918508889 0.09864023251517315 0.07138275504323362 0.07554033747864206 1.126829620869235e-05 1.5746311181579207e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.00020389073778021745" sigma-channel="0.17390235065132797" sigma-noise="0.3000860077708409" total="0.34683379476823123">
        <stand>2.990965804976888e-06 5.488572845070633e-09 0.0 3.370917628013312e-08 0.00011940238353509263 2.0932883502219644e-06 0.00016523067166753064 0.0</stand>
        <channel-parameters>0.09205845812580668 2.3250961657466528e-05 7.124626204072572e-05 0.10446061067759593 0.10418841117391581 0.0001223859156856279 5.52134574310105e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.0001879725368981554" sigma-channel="0.1689659023250104" sigma-noise="0.2990159518136188" total="0.34345312769166036">
        <stand>1.3186212109349321e-06 1.1680271437982182e-05 0.0 2.8135290890714522e-05 8.440305727071492e-05 0.00012945085510212458 0.00010257929892695488 0.0</stand>
        <channel-parameters>0.08986127804837765 7.92433329268718e-05 0.09866990986495498 0.07526467902244827 0.07123122339596227 8.16478619595867e-05 6.0848516486978095e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0001675619731644" sigma-channel="0.17366738523009956" sigma-noise="0.34422809656423803" total="0.3855559249109175">
        <stand>3.8482913697287576e-07 1.1251076862161189e-05 0.0 5.84788616782015e-05 6.408444353834055e-08 1.4105128377889172e-05 0.00015598571732749545 0.0</stand>
        <channel-parameters>0.09188934965130247 7.140457439307745e-05 5.385811603487712e-05 0.10435113374694704 0.1040554066348784 0.0001155412758222484 3.2106241859714775e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00017504516776152012" sigma-channel="0.16939396276359703" sigma-noise="0.3302689828720116" total="0.37117643555171814">
        <stand>1.5676717442822757e-06 1.1690818826852908e-05 0.0 2.8151781390303504e-05 8.435552454405044e-05 0.00013263115509502848 7.07267792192446e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 6.663340718209893e-05 0.09864023251517315 0.07138275504323362 0.07554033747864206 5.8197949350205726e-05 4.331201546162675e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00017573178748059087" sigma-channel="0.17390236275680215" sigma-noise="0.3000860077708409" total="0.3468337854274014">
        <stand>2.990965804976888e-06 1.1249869002807193e-05 0.0 5.848771822592965e-05 2.8608675815711886e-08 2.1523892665085956e-06 0.00016528977258381728 0.0</stand>
        <channel-parameters>0.09205845812580668 8.825393402650181e-05 7.124626204072572e-05 0.10446061067759593 0.10418841117391581 0.00012242969157593087 1.3721845807223992e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.00022557249623209315" sigma-channel="0.16896588436524693" sigma-noise="0.2990159518136188" total="0.3434531414928177">
        <stand>1.3186212109349326e-06 3.725567148467378e-06 0.0 6.944755959485986e-05 3.585058304687759e-08 0.00021380406268157928 1.82260913475001e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 1.6222672411485726e-05 0.09866990986495498 0.07526467902244827 0.07123122339596227 1.4507034128427549e-05 0.00010052669810844133</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.00019690836819651403" sigma-channel="0.17366737958035336" sigma-noise="0.34422809656423803" total="0.38555593623681944">
        <stand>3.8482913697287565e-07 1.2237584299967164e-08 0.0 1.647089183761921e-08 0.00011939408060042534 1.4149856797778882e-05 0.00015594098890760573 0.0</stand>
        <channel-parameters>0.09188934965130247 9.486893018281339e-06 5.385811603489471e-05 0.10435113374694704 0.1040554066348784 0.00011550814472032373 5.5262236598907736e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.5439654426017706e-05" sigma-channel="0.16939398002865194" sigma-noise="0.3302689828720116" total="0.3711764062960033">
        <stand>1.5676717442822752e-06 1.964663178780136e-05 0.0 1.3166245130915175e-05 2.3440658904504945e-08 4.821024563532695e-05 1.3694130240456967e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 0.000123195838227403 0.09864023251517315 0.07138275504323362 0.07554033747864206 1.1268296208692353e-05 1.5746311181579214e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.00020389073778021745" sigma-channel="0.17390234909699812" sigma-noise="0.3000860077708409" total="0.3468337939888908">
        <stand>2.990965804976888e-06 5.48857284507128e-09 0.0 3.370917628014515e-08 0.00011940238353509263 2.0932883502219474e-06 0.00016523067166753066 0.0</stand>
        <channel-parameters>0.09205845812580668 6.316866908503319e-08 7.124626204074335e-05 0.10446061067759593 0.10418841117391581 0.0001223859156856279 5.521345743101048e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00017082781127115604" sigma-channel="0.1689658830432581" sigma-noise="0.2990159518136188" total="0.3434531092503509">
        <stand>1.3186212109349326e-06 1.1687031903284785e-05 0.0 2.8100180828921998e-05 8.440305727071489e-05 0.00012945085510212458 6.612711623195466e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 6.046105910121994e-05 0.09866990986495498 0.07526467902244827 0.07123122339596227 5.26337937027316e-05 6.088224896366942e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.00016746912305035748" sigma-channel="0.17366738647251106" sigma-noise="0.34422809656423803" total="0.3855559254302002">
        <stand>3.8482913697287565e-07 1.1263467411205264e-05 0.0 5.844904273160837e-05 6.408444353831131e-08 1.4105128377889172e-05 0.00015589626048771602 0.0</stand>
        <channel-parameters>0.09188934965130247 7.446780446370873e-05 5.385811603489471e-05 0.10435113374694704 0.1040554066348784 0.00011547501361839905 2.7214830585805556e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00018778686280469895" sigma-channel="0.1693939768935138" sigma-noise="0.3302689828720116" total="0.3711764482278196">
        <stand>1.5676717442822752e-06 1.1695239110924346e-05 0.0 2.8128824916164198e-05 8.435552454405046e-05 0.0001326311550950285 9.811503970015852e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 7.806834052983463e-05 0.09864023251517315 0.07138275504323362 0.07554033747864206 8.073454176759041e-05 4.332731586424193e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.0001756085455688551" sigma-channel="0.17390235248515037" sigma-noise="0.3000860077708409" total="0.34683378021477657">
        <stand>2.990965804976888e-06 1.126624098293985e-05 0.0 5.8448317615071884e-05 2.8608675815741122e-08 2.1523892665085926e-06 0.00016517157075124402 0.0</stand>
        <channel-parameters>0.09205845812580668 6.509729778030686e-05 7.124626204074335e-05 0.10446061067759593 0.10418841117391581 0.00012234213979532498 1.2736547477470646e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.4111785516084874e-05" sigma-channel="0.16896588742778715" sigma-noise="0.2990159518136188" total="0.3434530731866427">
        <stand>1.3186212109349326e-06 1.9641736192799587e-05 0.0 1.3212087875223348e-05 3.585058304686726e-08 4.50976475226698e-05 1.8226091347500088e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 0.00010466188083432003 0.09866990986495498 0.07526467902244827 0.07123122339596227 1.450703412842754e-05 2.120406734220617e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0001969019644064502" sigma-channel="0.17366737957499834" sigma-noise="0.34422809656423803" total="0.38555593623113693">
        <stand>3.8482913697287565e-07 1.5296474411103773e-10 0.0 4.6289838430752465e-08 0.00011939408060042534 1.4060399957999461e-05 0.00015594098890760573 0.0</stand>
        <channel-parameters>0.09188934965130247 9.417098906411635e-06 5.385811603489471e-05 0.10435113374694704 0.1040554066348784 0.00011550814472032373 5.525734518763384e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.00022833842111474073" sigma-channel="0.16939395253093822" sigma-noise="0.3302689828720116" total="0.37117645984060116">
        <stand>1.5676717442822752e-06 3.7394261499758934e-06 0.0 6.944685143738288e-05 2.3440658904515275e-08 0.00021705206455473007 1.3694130240456975e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 3.2915755861044666e-05 0.09864023251517315 0.07138275504323362 0.07554033747864206 1.1268296208692363e-05 7.089302014428948e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.00020389198309320747" sigma-channel="0.17390234909732505" sigma-noise="0.3000860077708409" total="0.3468337939897868">
        <stand>2.990965804976888e-06 1.0883407287588836e-08 0.0 5.691434577611374e-09 0.00011940238353509263 2.2114901827952387e-06 0.00016523067166753066 0.0</stand>
        <channel-parameters>0.09205845812580668 9.43254112716244e-08 7.124626204074335e-05 0.10446061067759593 0.10418841117391581 0.0001223859156856279 5.5214442729340246e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00018797253689815534" sigma-channel="0.16896589454679245" sigma-noise="0.2990159518136188" total="0.34345312386507243">
        <stand>1.3186212109349326e-06 1.1680271437982183e-05 0.0 2.8135290890714495e-05 8.440305727071489e-05 0.00012945085510212455 0.00010257929892695484 0.0</stand>
        <channel-parameters>0.08986127804837765 6.0423494144585805e-05 0.09866990986495498 0.07526467902244827 0.07123122339596227 8.164786195958667e-05 6.084851648697808e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0001675619731644" sigma-channel="0.1736673794395016" sigma-noise="0.34422809656423803" total="0.385555922302637">
        <stand>3.8482913697287565e-07 1.1251076862161189e-05 0.0 5.84788616782015e-05 6.408444353829669e-08 1.4105128377889172e-05 0.00015598571732749545 0.0</stand>
        <channel-parameters>0.09188934965130247 5.5563812539015756e-05 5.385811603489471e-05 0.10435113374694704 0.1040554066348784 0.0001155412758222484 3.210624185968643e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00017504516776152015" sigma-channel="0.16939396763608017" sigma-noise="0.3302689828720116" total="0.3711764377753755">
        <stand>1.5676717442822752e-06 1.1690818826852901e-05 0.0 2.8151781390303507e-05 8.435552454405046e-05 0.0001326311550950285 7.072677921924459e-05 0.0</stand>
        <channel-parameters>0.09034693765266817 7.8043253558613e-05 0.09864023251517315 0.07138275504323362 0.07554033747864206 5.8197949350205706e-05 4.331201546162677e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.00017573178748059087" sigma-channel="0.17390235248788224" sigma-noise="0.3000860077708409" total="0.3468337802785679">
        <stand>2.990965804976888e-06 1.1249869002807193e-05 0.0 5.848771822592965e-05 2.8608675815755743e-08 2.1523892665085926e-06 0.00016528977258381728 0.0</stand>
        <channel-parameters>0.09205845812580668 6.493980369995023e-05 7.124626204074335e-05 0.10446061067759593 0.10418841117391581 0.00012242969157593087 1.3721845807253754e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.00020841705427985152" sigma-channel="0.1718775000339889" sigma-noise="0.2990159518136188" total="0.3448948504901266">
        <stand>2.545993994065557e-06 7.953118905131158e-06 0.0 4.134177392939056e-05 8.435320757945475e-05 0.00012948670568517143 0.0001333286221303737 0.0</stand>
        <channel-parameters>0.08986127804837765 4.408069241363083e-05 4.193526125856636e-05 0.10650489030023033 0.10061569225920221 0.00010612274648820127 3.968718350978033e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.00014032975234106888" sigma-channel="0.17062176215760194" sigma-noise="0.34422809656423803" total="0.38419368537033904">
        <stand>2.7249562997815426e-06 1.6543159146229656e-05 0.0 3.976664650167425e-05 4.4728419889703304e-08 0.0001334992089783145 2.812635468056476e-06 0.0</stand>
        <channel-parameters>0.09188934965130247 9.287263252301839e-05 0.14376408249414874 1.691726393551965e-05 9.483357585581737e-05 2.0833669644244337e-06 6.178814080285223e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.00021157718082735234" sigma-channel="0.17257344851481451" sigma-noise="0.3302689828720116" total="0.37263821723558077">
        <stand>1.9232941231886154e-06 7.956849553701242e-06 0.0 4.129873473118086e-05 8.442090945970155e-05 0.000132607714436124 0.000135205811855014 0.0</stand>
        <channel-parameters>0.09034693765266817 4.3517008006239914e-05 2.7388854958414773e-05 0.10104910915854132 0.10680865014682021 0.00011125490340510927 2.756132616380724e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="0.00012672942735803938" sigma-channel="0.17086088814081818" sigma-noise="0.3000860077708409" total="0.34531879650036157">
        <stand>1.4252331589773108e-06 1.653556944777449e-05 0.0 3.9814803382548795e-05 5.910091628663822e-08 0.00011724999426858402 2.1262835998159978e-05 0.0</stand>
        <channel-parameters>0.09205845812580668 0.00010161505760020117 0.14393979044877833 7.673379640136293e-05 2.660699114757509e-05 1.574932563939648e-05 5.421864428409661e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.0002084328826100391" sigma-channel="0.17187750003838037" sigma-noise="0.2990159518136188" total="0.34489485050188035">
        <stand>2.545993994065557e-06 7.94841874296547e-06 0.0 4.13173639255394e-05 8.440305727071489e-05 0.00012945085510212458 0.00013336447271342056 0.0</stand>
        <channel-parameters>0.08986127804837765 4.405457566278239e-05 4.193526125856636e-05 0.10650489030023033 0.10061569225920221 0.00010615128171398659 3.9658878489469644e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.0001303833927898221" sigma-channel="0.17062177506181758" sigma-noise="0.34422809656423803" total="0.3841936875969112">
        <stand>2.7249562997815426e-06 1.653289954198947e-05 0.0 3.981992912686591e-05 6.408444353832593e-08 1.4105128377889168e-05 0.00012220671606848183 0.0</stand>
        <channel-parameters>0.09188934965130247 9.281337869522773e-05 0.14376408249414874 1.691726393551965e-05 9.483357585581737e-05 9.052059464492235e-05 6.528361021262289e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.00021159006806158629" sigma-channel="0.1725734493823989" sigma-noise="0.3302689828720116" total="0.3726382176446874">
        <stand>1.9232941231886154e-06 7.956521011107346e-06 0.0 4.134637900718395e-05 8.435552454405046e-05 0.0001326311550950285 0.0001352292525139185 0.0</stand>
        <channel-parameters>0.09034693765266817 4.679806291363878e-05 2.7388854958414773e-05 0.10104910915854132 0.10680865014682021 0.00011127419169017921 2.7539968175670408e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00010722767096477996" sigma-channel="0.17086089426860157" sigma-noise="0.3000860077708409" total="0.3453187929260162">
        <stand>1.4252331589773108e-06 1.6532694435484838e-05 0.0 3.982973458249227e-05 2.8608675815726494e-08 2.152389266508597e-06 9.813954753693264e-05 0.0</stand>
        <channel-parameters>0.09205845812580668 0.00010159845356579633 0.14393979044877833 7.673379640136293e-05 2.660699114757509e-05 7.269169984643333e-05 9.953123441694865e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.00020836815358797362" sigma-channel="0.17187750009352737" sigma-noise="0.2990159518136188" total="0.3448948504902506">
        <stand>2.545993994065557e-06 7.96305013920105e-06 0.0 4.131787354069264e-05 8.435320757945476e-05 0.00012941500451907768 0.0001333286221303737 0.0</stand>
        <channel-parameters>0.08986127804837765 4.4358516009203456e-05 4.193526125856636e-05 0.10650489030023033 0.10061569225920221 0.00010612274648820127 3.9635447256454836e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="0.00011384533311171484" sigma-channel="0.1706217578909127" sigma-noise="0.34422809656423803" total="0.3841936747146984">
        <stand>2.7249562997815426e-06 1.6531074526673798e-05 0.0 3.982940723194265e-05 4.47284198897033e-08 0.00010528895222253621 2.8126354680564906e-06 0.0</stand>
        <channel-parameters>0.09188934965130247 9.280283841114869e-05 0.14376408249414874 1.691726393551965e-05 9.483357585581737e-05 2.083366964424445e-06 4.873144098368934e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.00021160937362076578" sigma-channel="0.1725734493677319" sigma-noise="0.3302689828720116" total="0.3726382176488574">
        <stand>1.9232941231886154e-06 7.950356084124226e-06 0.0 4.13143618371172e-05 8.442090945970154e-05 0.00013265459575393298 0.000135205811855014 0.0</stand>
        <channel-parameters>0.09034693765266817 4.676307436011841e-05 2.7388854958414773e-05 0.10104910915854132 0.10680865014682021 0.00011125490340510927 2.758538279890301e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.00013071456529027486" sigma-channel="0.17086088880261976" sigma-noise="0.3000860077708409" total="0.3453187983133266">
        <stand>1.4252331589773108e-06 1.6540964282217007e-05 0.0 3.9786785640846285e-05 5.910091628663822e-08 0.00012155477280160124 2.126283599815996e-05 0.0</stand>
        <channel-parameters>0.09205845812580668 0.00010164621434238775 0.14393979044877833 7.673379640136293e-05 2.660699114757509e-05 1.5749325639396468e-05 5.6209255876254114e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00020838265393435687" sigma-channel="0.17187750008652317" sigma-noise="0.2990159518136188" total="0.34489485049552077">
        <stand>2.545993994065557e-06 7.958349977035366e-06 0.0 4.129346353684148e-05 8.440305727071487e-05 0.00012945085510212458 0.0001332927715473268 0.0</stand>
        <channel-parameters>0.08986127804837765 4.4332399258355023e-05 4.193526125856636e-05 0.10650489030023033 0.10061569225920221 0.00010609421126241593 3.971061474279514e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.0001251134417755431" sigma-channel="0.1706217729286075" sigma-noise="0.34422809656423803" total="0.3841936848972312">
        <stand>2.7249562997815426e-06 1.6541334130913984e-05 0.0 3.977612460675098e-05 6.408444353832593e-08 1.410512837788914e-05 0.00011658144513236887 0.0</stand>
        <channel-parameters>0.09188934965130247 9.286209223893934e-05 0.14376408249414874 1.691726393551965e-05 9.483357585581737e-05 8.635386071607348e-05 6.528338797900587e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00021155729960881166" sigma-channel="0.17257344851163825" sigma-noise="0.3302689828720116" total="0.37263821722282214">
        <stand>1.9232941231886154e-06 7.96301448068436e-06 0.0 4.133075190124761e-05 8.435552454405046e-05 0.0001326311550950285 0.0001351823711961095 0.0</stand>
        <channel-parameters>0.09034693765266817 4.355199655976029e-05 2.7388854958414773e-05 0.10104910915854132 0.10680865014682021 0.00011123561512003932 2.7564024810766183e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00014713554260673166" sigma-channel="0.17086091061121947" sigma-noise="0.3000860077708409" total="0.34531881571035805">
        <stand>1.4252331589773108e-06 1.654383929450666e-05 0.0 3.977185444090281e-05 2.8608675815726488e-08 2.1523892665086265e-06 0.00014066521953325263 0.0</stand>
        <channel-parameters>0.09205845812580668 0.0001016628183767926 0.14393979044877833 7.673379640136293e-05 2.660699114757509e-05 0.0001041903511252263 9.952992479879976e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.00020836815358797362" sigma-channel="0.1718775059809371" sigma-noise="0.2990159518136188" total="0.34489485342422677">
        <stand>2.545993994065557e-06 7.963050139201052e-06 0.0 4.131787354069264e-05 8.435320757945475e-05 0.00012941500451907765 0.0001333286221303737 0.0</stand>
        <channel-parameters>0.08986127804837765 6.317835479148947e-05 4.1935261258566346e-05 0.10650489030023035 0.1006156922592022 0.00010612274648820127 3.9635447256454816e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="0.0001138453331117148" sigma-channel="0.17062175001030683" sigma-noise="0.34422809656423803" total="0.3841936712148938">
        <stand>2.7249562997815426e-06 1.6531074526673798e-05 0.0 3.982940723194263e-05 4.4728419889688686e-08 0.00010528895222253617 2.8126354680564567e-06 0.0</stand>
        <channel-parameters>0.09188934965130247 7.696207655708702e-05 0.14376408249414874 1.691726393551965e-05 9.483357585579188e-05 2.0833669644244197e-06 4.873144098368933e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.0002116093736207658" sigma-channel="0.17257345283669998" sigma-noise="0.3302689828720116" total="0.3726382192553802">
        <stand>1.923294123188615e-06 7.950356084124225e-06 0.0 4.13143618371172e-05 8.442090945970155e-05 0.000132654595753933 0.000135205811855014 0.0</stand>
        <channel-parameters>0.09034693765266817 5.8172920736632484e-05 2.7388854958438924e-05 0.10104910915854133 0.1068086501468202 0.00011125490340510927 2.758538279890301e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.00013071456529027483" sigma-channel="0.1708608765235146" sigma-noise="0.3000860077708409" total="0.345318792237727">
        <stand>1.4252331589773114e-06 1.6540964282217007e-05 0.0 3.978678564084627e-05 5.910091628662359e-08 0.00012155477280160122 2.1262835998159998e-05 0.0</stand>
        <channel-parameters>0.09205845812580668 7.83320840158362e-05 0.14393979044877833 7.673379640136293e-05 2.660699114754957e-05 1.5749325639396495e-05 5.6209255876254094e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00020843288261003913" sigma-channel="0.17187749624494114" sigma-noise="0.2990159518136188" total="0.34489484861142927">
        <stand>2.545993994065557e-06 7.94841874296547e-06 0.0 4.13173639255394e-05 8.440305727071492e-05 0.00012945085510212458 0.0001333644727134206 0.0</stand>
        <channel-parameters>0.08986127804837765 2.523473688049639e-05 4.1935261258566346e-05 0.10650489030023035 0.1006156922592022 0.0001061512817139866 3.965887848946963e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.00013038339278982207" sigma-channel="0.17062176718023392" sigma-noise="0.34422809656423803" total="0.38419368409667204">
        <stand>2.7249562997815426e-06 1.6532899541989474e-05 0.0 3.981992912686591e-05 6.408444353831131e-08 1.4105128377889173e-05 0.0001222067160684818 0.0</stand>
        <channel-parameters>0.09188934965130247 7.697261684116608e-05 0.14376408249414874 1.691726393551965e-05 9.483357585579188e-05 9.052059464492234e-05 6.528361021262291e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00021159006806158629" sigma-channel="0.17257345285368028" sigma-noise="0.3302689828720116" total="0.37263821925228147">
        <stand>1.923294123188615e-06 7.956521011107346e-06 0.0 4.134637900718397e-05 8.435552454405044e-05 0.0001326311550950285 0.0001352292525139185 0.0</stand>
        <channel-parameters>0.09034693765266817 5.820790929015288e-05 2.7388854958438924e-05 0.10104910915854133 0.1068086501468202 0.00011127419169017921 2.7539968175670408e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00010722767096477995" sigma-channel="0.17086088199601376" sigma-noise="0.3000860077708409" total="0.345318786853641">
        <stand>1.4252331589773114e-06 1.6532694435484838e-05 0.0 3.982973458249226e-05 2.860867581574113e-08 2.1523892665085918e-06 9.813954753693263e-05 0.0</stand>
        <channel-parameters>0.09205845812580668 7.828432323924478e-05 0.14393979044877833 7.673379640136293e-05 2.660699114754957e-05 7.26916998464333e-05 9.95312344169484e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.00020841705427985152" sigma-channel="0.17187749623769" sigma-noise="0.2990159518136188" total="0.34489484859825037">
        <stand>2.545993994065557e-06 7.953118905131158e-06 0.0 4.1341773929390575e-05 8.435320757945473e-05 0.00012948670568517146 0.0001333286221303737 0.0</stand>
        <channel-parameters>0.08986127804837765 2.5260853631344835e-05 4.1935261258566346e-05 0.10650489030023035 0.1006156922592022 0.00010612274648820127 3.968718350978034e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0001403297523410689" sigma-channel="0.17062175427051648" sigma-noise="0.34422809656423803" total="0.3841936818676568">
        <stand>2.7249562997815426e-06 1.6543159146229656e-05 0.0 3.976664650167426e-05 4.472841988968869e-08 0.00013349920897831453 2.812635468056471e-06 0.0</stand>
        <channel-parameters>0.09188934965130247 7.703187066895672e-05 0.14376408249414874 1.691726393551965e-05 9.483357585579188e-05 2.0833669644244307e-06 6.178814080285225e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.00021157718082735232" sigma-channel="0.17257344601483504" sigma-noise="0.3302689828720116" total="0.37263821607780884">
        <stand>1.923294123188615e-06 7.956849553701242e-06 0.0 4.1298734731180854e-05 8.442090945970157e-05 0.00013260771443612398 0.000135205811855014 0.0</stand>
        <channel-parameters>0.09034693765266817 3.210716162972582e-05 2.7388854958438924e-05 0.10104910915854133 0.1068086501468202 0.00011125490340510927 2.7561326163807245e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="0.0001267294273580394" sigma-channel="0.17086087586596432" sigma-noise="0.3000860077708409" total="0.3453187904268654">
        <stand>1.4252331589773114e-06 1.653556944777449e-05 0.0 3.98148033825488e-05 5.910091628662359e-08 0.00011724999426858405 2.126283599815998e-05 0.0</stand>
        <channel-parameters>0.09205845812580668 7.830092727364962e-05 0.14393979044877833 7.673379640136293e-05 2.660699114754957e-05 1.574932563939648e-05 5.421864428409663e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00020838265393435687" sigma-channel="0.17187750597107324" sigma-noise="0.2990159518136188" total="0.34489485342807186">
        <stand>2.545993994065557e-06 7.958349977035364e-06 0.0 4.129346353684146e-05 8.440305727071492e-05 0.00012945085510212458 0.00013329277154732678 0.0</stand>
        <channel-parameters>0.08986127804837765 6.315223804064103e-05 4.1935261258566346e-05 0.10650489030023035 0.1006156922592022 0.0001060942112624159 3.971061474279516e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.00012511344177554312" sigma-channel="0.17062176504250112" sigma-noise="0.34422809656423803" total="0.3841936813949836">
        <stand>2.7249562997815426e-06 1.654133413091398e-05 0.0 3.977612460675099e-05 6.40844435383113e-08 1.4105128377889204e-05 0.00011658144513236887 0.0</stand>
        <channel-parameters>0.09188934965130247 7.702133038487767e-05 0.14376408249414874 1.691726393551965e-05 9.483357585579188e-05 8.635386071607348e-05 6.528338797900616e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00021155729960881163" sigma-channel="0.1725734460093455" sigma-noise="0.3302689828720116" total="0.37263821606397884">
        <stand>1.923294123188615e-06 7.963014480684367e-06 0.0 4.1330751901247616e-05 8.435552454405042e-05 0.0001326311550950285 0.0001351823711961095 0.0</stand>
        <channel-parameters>0.09034693765266817 3.214215018324622e-05 2.7388854958438924e-05 0.10104910915854133 0.1068086501468202 0.00011123561512003932 2.7564024810766172e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00014713554260673166" sigma-channel="0.1708608983298502" sigma-noise="0.3000860077708409" total="0.34531880963363765">
        <stand>1.4252331589773114e-06 1.654383929450666e-05 0.0 3.977185444090282e-05 2.8608675815741135e-08 2.152389266508562e-06 0.00014066521953325263 0.0</stand>
        <channel-parameters>0.09205845812580668 7.834868805024104e-05 0.14393979044877833 7.673379640136293e-05 2.660699114754957e-05 0.00010419035112522631 9.95299247987968e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="0.12402920550534695" sigma-channel="0.2110179349377502" sigma-noise="0.2990159518136188" total="0.38642250467937883">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 0.12341363262625545 2.8134352423571627e-05 3.6152546417116224e-21 9.446852848822903e-05 3.6152546417116224e-21 0.012341363262625546</stand>
        <channel-parameters>0.08986127804837765 0.094099012193128 0.09872822020885984 0.07526546502955146 0.07114641621057123 4.705484541444366e-21 0.08440930781525638</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="0.2540680093962954" sigma-channel="0.20973349292890256" sigma-noise="0.34422809656423803" total="0.47647840865981794">
        <stand>1.989237158268287e-06 8.876251861589081e-09 1.1614505611999078e-05 2.1361481179437345e-08 6.9970918364586715e-22 0.2540680091203786 6.9970918364586715e-22 1.1614505611999084e-06</stand>
        <channel-parameters>0.09188934965130247 5.861329711350763e-05 7.716497485555939e-05 0.1043511050549543 0.10405541987127234 5.1828650191896045e-22 0.11759163471986378</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="0.12395903078894634" sigma-channel="0.20338990060705958" sigma-noise="0.3302689828720116" total="0.40719883844431287">
        <stand>1.2204331998750638e-06 1.1683972590347697e-05 0.1233438367232573 2.8118508181350147e-05 9.419397949868991e-22 3.6156466630652396e-05 3.651138062473028e-21 0.012334383672325729</stand>
        <channel-parameters>0.09034693765266817 0.09606333741589614 0.0985638345786419 0.0714661640808262 0.07556920972466649 1.1146399234585901e-21 0.05868364488143249</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="0.2540949869460737" sigma-channel="0.20987586446828943" sigma-noise="0.3000860077708409" total="0.4457171221046801">
        <stand>3.0742522462410164e-07 3.962550003498824e-09 0.0001239263691420506 9.536225271912675e-09 3.825596666243202e-21 0.2540949564232008 8.41867452370313e-21 1.2392636914205061e-05</stand>
        <channel-parameters>0.09205845812580668 4.361510616433003e-05 3.448781071211607e-05 0.10446063286399099 0.10418840859007342 6.23568965764329e-21 0.11749837181530101</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="0.12402913355381091" sigma-channel="0.2109157306578453" sigma-noise="0.2990159518136188" total="0.3863666792673071">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 0.1234135833282432 2.8134352423571634e-05 3.6152546417116224e-21 5.8016345793228796e-05 5.911793570441586e-21 0.012341358332824322</stand>
        <channel-parameters>0.08986127804837765 0.09398219084158975 0.09872822020885984 0.07526546502955146 0.07114641621057123 2.8775573144189373e-21 0.08428392325780956</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="0.25375618865068567" sigma-channel="0.20965260456381318" sigma-noise="0.34422809656423803" total="0.47627660066725025">
        <stand>1.989237158268287e-06 8.876251861589081e-09 0.00017579289114841933 2.1361481179434285e-08 6.9970918364586715e-22 0.25375612714256335 6.9970918364586715e-22 1.757928911484193e-05</stand>
        <channel-parameters>0.09188934965130247 8.981589802847003e-05 7.716497485555939e-05 0.1043511050549543 0.10405541987127234 5.1828650191896045e-22 0.11744728378700602</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="0.12395907419716755" sigma-channel="0.20330280680312526" sigma-noise="0.3302689828720116" total="0.4071553565620387">
        <stand>1.2204331998750638e-06 1.1683972590347697e-05 0.12334386895642592 2.8118508181350158e-05 5.947676991202991e-21 6.354472711156634e-05 5.947676991202991e-21 0.012334386895642596</stand>
        <channel-parameters>0.09034693765266817 0.09593280099768542 0.0985638345786419 0.0714661640808262 0.07556920972466649 1.1146399234585901e-21 0.05859532617767543</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="0.2537644983061841" sigma-channel="0.2097903536855976" sigma-noise="0.3000860077708409" total="0.4454885241619122">
        <stand>3.0742522462410164e-07 3.9625500034985655e-09 4.026343373099163e-05 9.536225271911144e-09 3.825596666243202e-21 0.25376449507986565 7.674811912167251e-22 4.026343373099162e-06</stand>
        <channel-parameters>0.09205845812580668 2.264507026192148e-05 3.448781071211607e-05 0.10446063286399099 0.10418840859007342 5.684712614831868e-22 0.11734556992891265</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="0.49611669503065076" sigma-channel="0.5328818333348381" sigma-noise="0.2990159518136188" total="0.7870866298098566">
        <stand>7.651089236608057e-07 1.1690556285707233e-05 0.49365445655741685 2.8134352423571627e-05 2.9783239231966716e-21 0.00032319583991041577 6.817849944667079e-22 0.049365445655741684</stand>
        <channel-parameters>0.08986127804837765 0.3762208167452046 0.09872822020885984 0.07526546502955145 0.07114641621057122 4.198520349574032e-21 0.33744915442485535</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="1.0158042561166383" sigma-channel="0.5012000153683185" sigma-noise="0.34422809656423803" total="1.1838719206967103">
        <stand>1.989237158268287e-06 8.876251861589185e-09 0.00029272755434424033 2.136148117943206e-08 2.7988367345834686e-21 1.0158042135147916 2.7988367345834686e-21 2.927275543442404e-05</stand>
        <channel-parameters>0.09188934965130247 0.00028125708982647404 7.716497485555939e-05 0.10435110505495429 0.10405541987127231 2.0731460076758418e-21 0.4701500124801685</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="0.49583617138514163" sigma-channel="0.4808678203107056" sigma-noise="0.3302689828720116" total="0.7656141133179023">
        <stand>1.2204331998750638e-06 1.1683972590347699e-05 0.4933753952431658 2.8118508181350144e-05 7.714935463702221e-21 0.00018570825724398046 5.418396534972258e-21 0.04933753952431657</stand>
        <channel-parameters>0.09034693765266819 0.3840575450362685 0.0985638345786419 0.0714661640808262 0.07556920972466649 4.4585596938343604e-21 0.23460210147009436</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="1.0158841646025563" sigma-channel="0.5009196667958616" sigma-noise="0.3000860077708409" total="1.1717477375838845">
        <stand>3.074252246241017e-07 3.962550003498246e-09 0.0002494188185311681 9.536225271910749e-09 6.116230950052953e-21 1.0158841336778002 1.5231530925930267e-21 2.4941881853116813e-05</stand>
        <channel-parameters>0.09205845812580668 0.00014300537080370724 3.448781071211607e-05 0.10446063286399099 0.10418840859007342 1.128195413630491e-21 0.4697642844316215</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="0.4961166230802911" sigma-channel="0.5327199588831442" sigma-noise="0.2990159518136188" total="0.7869769994911254">
        <stand>7.651089236608057e-07 1.1690556285707233e-05 0.49365440726057785 2.8134352423571627e-05 7.571401780656599e-21 0.00028674365721541556 5.2748628519266346e-21 0.049365440726057794</stand>
        <channel-parameters>0.08986127804837765 0.3761039953936663 0.09872822020885984 0.07526546502955145 0.07114641621057122 4.198520349574032e-21 0.33732376986740853</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="1.0154924353541113" sigma-channel="0.5010646281490374" sigma-noise="0.34422809656423803" total="1.183547054538938">
        <stand>1.989237158268287e-06 8.876251861588927e-09 0.0004569020326974332 2.1361481179438182e-08 1.7942411228764586e-21 1.0154923315369762 6.387318980336385e-21 4.569020326974332e-05</stand>
        <channel-parameters>0.09188934965130247 0.0003124596907414365 7.716497485555939e-05 0.10435110505495429 0.10405541987127231 4.731195885853342e-21 0.47000566154731077</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="0.4958362147925933" sigma-channel="0.48072047902152687" sigma-noise="0.3302689828720116" total="0.7655216077275978">
        <stand>1.2204331998750638e-06 1.1683972590347699e-05 0.4933754274755673 2.8118508181350147e-05 8.253186775123306e-22 0.00021309651772489436 8.253186775123306e-22 0.04933754274755672</stand>
        <channel-parameters>0.09034693765266819 0.3839270086180578 0.0985638345786419 0.0714661640808262 0.07556920972466649 6.791183639615251e-22 0.23451378276633733</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="1.0155536759469739" sigma-channel="0.5007763658917446" sigma-noise="0.3000860077708409" total="1.1713999528021992">
        <stand>3.074252246241017e-07 3.962550003498764e-09 8.523292311306772e-05 9.536225271910749e-09 7.663002622326826e-21 1.0155536723344654 7.663002622326826e-21 8.523292311306772e-06</stand>
        <channel-parameters>0.09205845812580668 0.0001220353349012987 3.448781071211607e-05 0.10446063286399099 0.10418840859007342 5.675965505495986e-21 0.46961148254523316</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="1.4883500097476112" sigma-channel="1.5253713602397216" sigma-noise="0.2990159518136188" total="2.1520581027459036">
        <stand>7.651089236608057e-07 1.1690556285707228e-05 1.4809633203704053 2.8134352423571637e-05 9.042622031874231e-21 0.000933135337036247 9.042622031874231e-21 0.14809633203704056</stand>
        <channel-parameters>0.0898612780483777 1.1285456288840758 0.09872822020885991 0.07526546502955145 0.07114641621057122 8.5684088766817e-21 1.0122220787171188</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="3.047100938641425" sigma-channel="1.4209585627454557" sigma-noise="0.34422809656423803" total="3.379710098480833">
        <stand>1.989237158268288e-06 8.876251861589784e-09 0.0010423738127908378 2.1361481179433183e-08 1.4665245692039334e-21 3.047100758566559 7.264290159999412e-22 0.00010423738127908376</stand>
        <channel-parameters>0.09188934965130242 0.0008749738703943847 7.716497485555938e-05 0.10435110505495428 0.1040554198712723 5.380783365358733e-22 1.4103056865076478</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="1.4875085545646796" sigma-channel="1.3605570613756632" sigma-noise="0.3302689828720116" total="2.042761566656666">
        <stand>1.2204331998750638e-06 1.1683972590347697e-05 1.4801262179651717 2.8118508181350144e-05 9.365572818726882e-21 0.0005845130322128554 9.365572818726882e-21 0.14801262179651717</stand>
        <channel-parameters>0.09034693765266821 1.1520420986905948 0.09856383457864194 0.07146616408082619 0.07556920972466648 7.706517086693828e-21 0.7037179857065261</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="3.0473219962200675" sigma-channel="1.4198302223117636" sigma-noise="0.3000860077708409" total="3.3752245585881204">
        <stand>3.0742522462410174e-07 3.962550003497903e-09 0.0005840538876111129 9.536225271916873e-09 4.926050771595549e-21 3.0473219396900664 4.495449722458681e-21 5.840538876111129e-05</stand>
        <channel-parameters>0.09205845812580664 0.0004080460765087133 3.448781071211606e-05 0.10446063286399092 0.10418840859007335 3.3297675616114014e-21 1.4091400514084766</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="1.488349937807313" sigma-channel="1.5252017261733153" sigma-noise="0.2990159518136188" total="2.1519378202755064">
        <stand>7.651089236608057e-07 1.1690556285707233e-05 1.480963271083578 2.8134352423571637e-05 9.150272294158448e-21 0.0008966831543412467 8.396720458168929e-21 0.14809632710835785</stand>
        <channel-parameters>0.0898612780483777 1.128428807532537 0.09872822020885991 0.07526546502955145 0.07114641621057122 7.368831633946261e-21 1.0120966941596723</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="3.046789117865554" sigma-channel="1.4208153136739563" sigma-noise="0.34422809656423803" total="3.3793687379122486">
        <stand>1.989237158268288e-06 8.87625186158976e-09 0.001206514948334183 2.1361481179433474e-08 1.2089629065122032e-22 3.046788876588744 1.8365723458059294e-21 0.0001206514948334183</stand>
        <channel-parameters>0.09188934965130242 0.0009061764713093468 7.716497485555938e-05 0.10435110505495428 0.1040554198712723 1.3603803964228231e-21 1.4101613355747902</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="1.487508597965553" sigma-channel="1.3604008498527673" sigma-noise="0.3302689828720116" total="2.0426575587574365">
        <stand>1.2204331998750638e-06 1.1683972590347695e-05 1.4801262501910275 2.8118508181350147e-05 7.750818884463627e-21 0.0006119012926937692 9.79617386786375e-21 0.1480126250191027</stand>
        <channel-parameters>0.09034693765266821 1.1519115622723843 0.09856383457864194 0.07146616408082619 0.07556920972466648 8.060839711369407e-21 0.7036296670027689</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="3.046991507569063" sigma-channel="1.4196785651507409" sigma-noise="0.3000860077708409" total="3.3748623805432865">
        <stand>3.0742522462410174e-07 3.962550003498e-09 0.0004199013373215947 9.536225271916155e-09 1.9904785801653958e-21 3.0469914783467305 9.139759573232256e-22 4.1990133732159464e-05</stand>
        <channel-parameters>0.09205845812580664 0.00038707604060630476 3.448781071211606e-05 0.10446063286399092 0.10418840859007335 6.76979542132022e-22 1.4089872495220876</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="2.9766999828726632" sigma-channel="3.036587987008272" sigma-noise="0.2990159518136188" total="4.262747931829428">
        <stand>7.651089236608057e-07 1.1690556285707233e-05 2.9619266160804996 2.8134352423571634e-05 9.257922556442665e-21 0.0018480445827249936 9.257922556442665e-21 0.29619266160804986</stand>
        <channel-parameters>0.08986127804837762 2.2570328470923813 0.09872822020885984 0.07526546502955146 0.07114641621057123 7.368831633946261e-21 2.0243814651555145</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="6.0940459652373145" sigma-channel="2.825881247352332" sigma-noise="0.34422809656423803" total="6.726179750276304">
        <stand>1.989237158268288e-06 8.876251861589748e-09 0.002166874469345896 2.1361481179432825e-08 3.763554091577119e-22 6.09404557614421 5.34046223050608e-23 0.00021668744693458954</stand>
        <channel-parameters>0.09188934965130245 0.0017655490412462505 7.716497485555942e-05 0.1043511050549543 0.10405541987127234 3.955771272941008e-23 2.8205391975488667</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="2.975017130278121" sigma-channel="2.7051710584244035" sigma-noise="0.3302689828720116" total="4.0345699872269645">
        <stand>1.2204331998750638e-06 1.1683972590347697e-05 2.9602524520543203 2.811850818135014e-05 8.612020982737363e-21 0.0011827201946661675 1.0334425179284836e-20 0.29602524520543205</stand>
        <channel-parameters>0.09034693765266816 2.304018929172084 0.09856383457864192 0.07146616408082618 0.07556920972466645 7.086452493511566e-21 1.4073918120611735</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="6.0944787464309895" sigma-channel="2.823564195031272" sigma-noise="0.3000860077708409" total="6.723484034800817">
        <stand>3.0742522462410174e-07 3.962550003497818e-09 0.0010859752201713589 9.536225271915437e-09 1.818700720231401e-21 6.094478648708464 1.818700720231401e-21 0.00010859752201713586</stand>
        <channel-parameters>0.0920584581258067 0.0008056071350662221 3.448781071211606e-05 0.10446063286399099 0.10418840859007342 1.3471067493540348e-21 2.818203701873758</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="2.97669991096633" sigma-channel="3.0364175669047753" sigma-noise="0.2990159518136188" total="4.2626264837531656">
        <stand>7.651089236608057e-07 1.1690556285707234e-05 2.9619265668274686 2.8134352423571634e-05 8.612020982737363e-21 0.0018115924000299938 8.612020982737363e-21 0.29619265668274675</stand>
        <channel-parameters>0.08986127804837762 2.256916025740843 0.09872822020885984 0.07526546502955146 0.07114641621057123 6.1692543912108226e-21 2.024256080598068</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="6.093734144419406" sigma-channel="2.825737188982576" sigma-noise="0.34422809656423803" total="6.725836711259522">
        <stand>1.989237158268288e-06 8.876251861589796e-09 0.0023309030529041455 2.136148117943182e-08 1.964196777849913e-21 6.093733694166395 2.8253988761236496e-21 0.00023309030529041448</stand>
        <channel-parameters>0.09188934965130245 0.001796751642161213 7.716497485555942e-05 0.1043511050549543 0.10405541987127234 2.0928210380228845e-21 2.8203948466160083</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="2.975017173656786" sigma-channel="2.7050139307180867" sigma-noise="0.3302689828720116" total="4.034464667087697">
        <stand>1.2204331998750638e-06 1.1683972590347697e-05 2.960252484258078 2.8118508181350144e-05 8.396720458168929e-21 0.0012101084551470814 8.612020982737363e-21 0.29602524842580785</stand>
        <channel-parameters>0.09034693765266816 2.3038883927538736 0.09856383457864192 0.07146616408082618 0.07556920972466645 7.086452493511566e-21 1.4073034933574164</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="6.094148257798624" sigma-channel="2.823411677347069" sigma-noise="0.3000860077708409" total="6.723120413905259">
        <stand>3.0742522462410174e-07 3.962550003498085e-09 0.0009219352296940561 9.536225271915293e-09 5.76517615592428e-22 6.094148187365129 3.612170910239939e-22 9.21935229694056e-05</stand>
        <channel-parameters>0.0920584581258067 0.0007846370991638136 3.448781071211606e-05 0.10446063286399099 0.10418840859007342 2.6755253125898636e-22 2.81805089998737</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="0.12402895118365505" sigma-channel="0.21102632792155818" sigma-noise="0.2990159518136188" total="0.38642700636314087">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 0.12341337956663269 2.8134352423571634e-05 5.911793570441586e-21 9.446852848825102e-05 2.1987575042406518e-17 0.01234133795666327</stand>
        <channel-parameters>0.08986127804837765 0.09411783203191028 0.09872822020885984 0.07526546502955149 0.07114641621057122 1.7500982270963098e-17 0.08440930781525638</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="0.2540680093963017" sigma-channel="0.20973349795406152" sigma-noise="0.34422809656423803" total="0.4764784108717665">
        <stand>1.989237158268287e-06 8.876251861591412e-09 1.1614639797280152e-05 2.1361481179443476e-08 6.9970918364586715e-22 0.2540680091203786 9.894187469298957e-21 1.1614639797280148e-06</stand>
        <channel-parameters>0.09188934965130247 7.445405896758623e-05 7.716497485557701e-05 0.1043511050549543 0.10405541987127234 7.328793065246854e-21 0.11759163471986378</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="0.1239592853148198" sigma-channel="0.20339528985445762" sigma-noise="0.3302689828720116" total="0.40720160780386516">
        <stand>1.2204331998750634e-06 1.1683972590347697e-05 0.12334408998598569 2.8118508181350158e-05 1.3545991337430644e-21 3.615646663063041e-05 2.2005992208112313e-17 0.01233440899859857</stand>
        <channel-parameters>0.09034693765266817 0.09607474726227265 0.0985638345786419 0.07146616408082618 0.07556920972466649 1.8105871357479356e-17 0.05868364488143249</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="0.2540949869459863" sigma-channel="0.20987586091821978" sigma-noise="0.3000860077708409" total="0.4457171204330007">
        <stand>3.0742522462410153e-07 3.962550003496754e-09 0.00012392619183928033 9.536225271906545e-09 3.825596666243202e-21 0.2540949564232008 9.962520155319211e-21 1.2392619183928032e-05</stand>
        <channel-parameters>0.09205845812580668 2.0300975837761527e-05 3.4487810712098437e-05 0.10446063286399099 0.10418840859007342 7.379211979472116e-21 0.11749837181530104</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="0.1240288792320731" sigma-channel="0.21090734537649228" sigma-noise="0.2990159518136188" total="0.3863620202042736">
        <stand>7.651089236608057e-07 1.1690556285707236e-05 0.12341333026862047 2.8134352423571627e-05 1.3187157129816587e-21 5.8016345793250765e-05 2.1948175046410496e-17 0.012341333026862049</stand>
        <channel-parameters>0.08986127804837765 0.09396337100280747 0.09872822020885984 0.07526546502955149 0.07114641621057122 1.7469621894474443e-17 0.08428392325780958</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="0.25375618865077954" sigma-channel="0.20965259837601788" sigma-noise="0.34422809656423803" total="0.47627659794348937">
        <stand>1.989237158268287e-06 8.876251861591154e-09 0.0001757930253337004 2.1361481179441948e-08 6.9970918364586715e-22 0.25375612714256335 1.3087382647626242e-20 1.7579302533370035e-05</stand>
        <channel-parameters>0.09188934965130247 7.397513617442527e-05 7.716497485557701e-05 0.1043511050549543 0.10405541987127234 9.694047084490018e-21 0.11744728378700602</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="0.12395932872301842" sigma-channel="0.20329742307065715" sigma-noise="0.3302689828720116" total="0.40715274584846434">
        <stand>1.2204331998750634e-06 1.1683972590347694e-05 0.12334412221915433 2.8118508181350147e-05 3.651138062473028e-21 6.354472711154435e-05 2.1966520445274766e-17 0.012334412221915432</stand>
        <channel-parameters>0.09034693765266817 0.0959213911513089 0.0985638345786419 0.07146616408082618 0.07556920972466649 1.8075281504215698e-17 0.05859532617767541</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="0.2537644983062125" sigma-channel="0.20979035749761482" sigma-noise="0.3000860077708409" total="0.4454885259570912">
        <stand>3.0742522462410153e-07 3.962550003496237e-09 4.0263611033761895e-05 9.536225271908075e-09 3.825596666243202e-21 0.25376449507986565 1.3024244997863682e-20 4.026361103376185e-06</stand>
        <channel-parameters>0.09205845812580668 4.595920058845612e-05 3.4487810712098437e-05 0.10446063286399099 0.10418840859007342 9.647023364916446e-21 0.11734556992891265</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="0.4961156777437753" sigma-channel="0.5328951205281577" sigma-noise="0.2990159518136188" total="0.7870949844998948">
        <stand>7.651089236608056e-07 1.1690556285707233e-05 0.4936534443189259 2.8134352423571634e-05 7.571401780656599e-21 0.0003231958399105037 8.789913041162032e-17 0.04936534443189258</stand>
        <channel-parameters>0.08986127804837765 0.37623963658398685 0.09872822020885984 0.07526546502955148 0.0711464162105712 6.996320058032524e-17 0.33744915442485535</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="1.0158042561167946" sigma-channel="0.501200024507966" sigma-noise="0.34422809656423803" total="1.1838719245661746">
        <stand>1.989237158268287e-06 8.876251861591004e-09 0.0002927280910853646 2.136148117944127e-08 1.7942411228764586e-21 1.0158042135147916 3.5080774518690837e-20 2.9272809108536454e-05</stand>
        <channel-parameters>0.09188934965130247 0.0002970978516806035 7.716497485557698e-05 0.10435110505495429 0.10405541987127231 2.5984926787958518e-20 0.4701500124801685</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="0.4958371894886361" sigma-channel="0.4808769331291852" sigma-noise="0.3302689828720116" total="0.7656204962924084">
        <stand>1.2204331998750634e-06 1.1683972590347699e-05 0.49337640829407925 2.8118508181350147e-05 1.4712202512176328e-21 0.00018570825724389253 8.79706460691978e-17 0.049337640829407926</stand>
        <channel-parameters>0.09034693765266819 0.38406895488264503 0.0985638345786419 0.07146616408082615 0.07556920972466649 7.238716736088818e-17 0.23460210147009433</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="1.0158841646023804" sigma-channel="0.500919660682563" sigma-noise="0.3000860077708409" total="1.1717477349703098">
        <stand>3.074252246241016e-07 3.962550003496431e-09 0.00024941810932008717 9.536225271904601e-09 7.663002622326826e-21 1.0158841336778002 5.835068228881919e-20 2.4941810932008712e-05</stand>
        <channel-parameters>0.09205845812580668 0.00011969124047708795 3.4487810712098437e-05 0.10446063286399099 0.10418840859007342 4.322019399138968e-20 0.4697642844316215</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="0.49611560579336966" sigma-channel="0.5327066721128315" sigma-noise="0.2990159518136188" total="0.7869673641671898">
        <stand>7.651089236608056e-07 1.1690556285707233e-05 0.49365339502208694 2.8134352423571634e-05 6.817849944667079e-22 0.0002867436572155035 8.785865391300145e-17 0.04936533950220869</stand>
        <channel-parameters>0.08986127804837765 0.37608517555488413 0.09872822020885984 0.07526546502955148 0.0711464162105712 6.992729894713194e-17 0.3373237698674084</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="1.015492435354355" sigma-channel="0.5010646185212678" sigma-noise="0.34422809656423803" total="1.1835470504631496">
        <stand>1.989237158268287e-06 8.876251861591521e-09 0.00045690256943855737 2.1361481179439737e-08 2.7988367345834686e-21 1.0154923315369762 4.3260442332136967e-20 4.569025694385573e-05</stand>
        <channel-parameters>0.09188934965130247 0.0002966189288874425 7.716497485557698e-05 0.10435110505495429 0.10405541987127231 3.2043720005157754e-20 0.47000566154731066</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="0.4958372328960653" sigma-channel="0.48071136660629793" sigma-noise="0.3302689828720116" total="0.7655165449275636">
        <stand>1.2204331998750634e-06 1.1683972590347699e-05 0.49337644052648083 2.8118508181350144e-05 5.418396534972258e-21 0.00021309651772480654 8.79275859642841e-17 0.04933764405264808</stand>
        <channel-parameters>0.09034693765266819 0.38391559877168124 0.0985638345786419 0.07146616408082615 0.07556920972466649 7.234795565709076e-17 0.23451378276633733</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="1.0155536759469135" sigma-channel="0.5007763721159241" sigma-noise="0.3000860077708409" total="1.171399955462999">
        <stand>3.074252246241016e-07 3.962550003496431e-09 8.523221390198673e-05 9.536225271904601e-09 6.116230950052953e-21 1.0155536723344654 7.059758165899708e-20 8.523221390198676e-06</stand>
        <channel-parameters>0.09205845812580668 0.00014534946522778256 3.4487810712098437e-05 0.10446063286399099 0.10418840859007342 5.229141357735295e-20 0.46961148254523316</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="1.4883469578869322" sigma-channel="1.5253852841454034" sigma-noise="0.2990159518136188" total="2.1520658613475665">
        <stand>7.651089236608054e-07 1.1690556285707234e-05 1.4809602836549327 2.8134352423571637e-05 1.0011474392432185e-20 0.0009331353370365109 2.636574529875535e-16 0.14809602836549324</stand>
        <channel-parameters>0.0898612780483777 1.128564448722858 0.09872822020885991 0.07526546502955146 0.0711464162105712 2.0985781294404322e-16 1.012222078717119</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="3.0471009386419814" sigma-channel="1.4209585725879081" sigma-noise="0.34422809656423803" total="3.379710102619476">
        <stand>1.989237158268288e-06 8.876251861591955e-09 0.0010423754230142108 2.1361481179438784e-08 1.2089629065122032e-22 3.047100758566559 1.3832070507754827e-19 0.00010423754230142101</stand>
        <channel-parameters>0.09188934965130242 0.0008908146322486495 7.716497485557698e-05 0.10435110505495428 0.1040554198712723 1.0245650057651651e-19 1.4103056865076475</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="1.4875116088751466" sigma-channel="1.3605667225961746" sigma-noise="0.3302689828720116" total="2.042770225507934">
        <stand>1.2204331998750636e-06 1.1683972590347692e-05 1.480129257117912 2.8118508181350147e-05 1.0334425179284836e-20 0.0005845130322125917 2.638696316545157e-16 0.14801292571179123</stand>
        <channel-parameters>0.09034693765266821 1.1520535085369716 0.09856383457864194 0.07146616408082614 0.07556920972466648 2.171249182716668e-16 0.703717985706526</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="3.0473219962196554" sigma-channel="1.419830215802911" sigma-noise="0.3000860077708409" total="3.3752245558497185">
        <stand>3.0742522462410164e-07 3.962550003495708e-09 0.0005840517599778698 9.536225271910703e-09 1.9904785801653958e-21 3.0473219396900664 1.830956450287157e-19 5.8405175997786996e-05</stand>
        <channel-parameters>0.09205845812580664 0.0003847319461819584 3.448781071209844e-05 0.10446063286399092 0.10418840859007335 1.3561845357609537e-19 1.4091400514084762</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="1.4883468859465878" sigma-channel="1.525187802265602" sigma-noise="0.2990159518136188" total="2.1519258408517907">
        <stand>7.651089236608054e-07 1.1690556285707233e-05 1.4809602343681052 2.8134352423571637e-05 1.0765026228421704e-20 0.0008966831543415104 2.636082568176896e-16 0.14809602343681055</stand>
        <channel-parameters>0.0898612780483777 1.128409987693755 0.09872822020885991 0.07526546502955146 0.0711464162105712 2.0981308584970697e-16 1.0120966941596723</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="3.046789117866198" sigma-channel="1.4208153036592406" sigma-noise="0.34422809656423803" total="3.379368733702261">
        <stand>1.989237158268288e-06 8.87625186159187e-09 0.0012065165585575554 2.1361481179438566e-08 1.4665245692039334e-21 3.046788876588744 1.377368285573075e-19 0.00012065165585575555</stand>
        <channel-parameters>0.09188934965130242 0.0008903357094554886 7.716497485557698e-05 0.10435110505495428 0.1040554198712723 1.0202401329994341e-19 1.4101613355747897</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="1.4875116522759968" sigma-channel="1.3603911886447906" sigma-noise="0.3302689828720116" total="2.042653348673378">
        <stand>1.2204331998750636e-06 1.1683972590347697e-05 1.4801292893437674 2.8118508181350144e-05 7.64316862217941e-21 0.0006119012926935055 2.6381935898202897e-16 0.14801292893437676</stand>
        <channel-parameters>0.09034693765266821 1.1519001524260075 0.09856383457864194 0.07146616408082614 0.07556920972466648 2.170798307176768e-16 0.7036296670027689</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="3.046991507568767" sigma-channel="1.4196785716987839" sigma-noise="0.3000860077708409" total="3.374862383297536">
        <stand>3.0742522462410164e-07 3.962550003495732e-09 0.00041989920968835164 9.53622527191027e-09 4.926050771595549e-21 3.0469914783467305 1.8522678381487356e-19 4.198992096883517e-05</stand>
        <channel-parameters>0.09205845812580664 0.00041039017093265297 3.448781071209844e-05 0.10446063286399092 0.10418840859007335 1.3719690449610437e-19 1.408987249522088</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="2.97669387915128" sigma-channel="3.0366019754300613" sigma-noise="0.2990159518136188" total="4.262753634307459">
        <stand>7.651089236608054e-07 1.1690556285707234e-05 2.9619205426495534 2.8134352423571634e-05 8.612020982737363e-21 0.0018480445827255216 5.272821802953726e-16 0.2961920542649553</stand>
        <channel-parameters>0.08986127804837762 2.2570516669311638 0.09872822020885984 0.07526546502955149 0.07114641621057122 4.196882069796811e-16 2.0243814651555145</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="6.094045965238471" sigma-channel="2.8258812572936938" sigma-noise="0.34422809656423803" total="6.726179754454033">
        <stand>1.989237158268288e-06 8.876251861591955e-09 0.002166877689792641 2.1361481179439142e-08 1.964196777849913e-21 6.09404557614421 2.802225685386042e-19 0.0002166877689792641</stand>
        <channel-parameters>0.09188934965130245 0.001781389803100719 7.716497485557702e-05 0.1043511050549543 0.10405541987127234 2.0740614935865808e-19 2.820539197548867</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="2.9750232388990456" sigma-channel="2.7051807763015123" sigma-noise="0.3302689828720116" total="4.03458100742914">
        <stand>1.2204331998750634e-06 1.1683972590347697e-05 2.9602585303598015 2.8118508181350144e-05 1.0119124654716402e-20 0.0011827201946656403 5.277052458261496e-16 0.2960258530359801</stand>
        <channel-parameters>0.09034693765266816 2.3040303390184604 0.09856383457864192 0.07146616408082615 0.07556920972466645 4.342246796369816e-16 1.407391812061173</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="6.094478746430224" sigma-channel="2.823564188475637" sigma-noise="0.3000860077708409" total="6.723484032047049">
        <stand>3.074252246241015e-07 3.962550003495732e-09 0.001085970964904873 9.536225271910415e-09 5.76517615592428e-22 6.094478648708464 3.706825346915196e-19 0.0001085970964904873</stand>
        <channel-parameters>0.0920584581258067 0.0007822930047392643 3.448781071209843e-05 0.10446063286399099 0.10418840859007342 2.7456356001611577e-19 2.8182037018737573</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="2.9766938072449" sigma-channel="3.0364035784741463" sigma-noise="0.2990159518136188" total="4.262612256926466">
        <stand>7.651089236608054e-07 1.1690556285707233e-05 2.961920493396522 2.8134352423571634e-05 9.257922556442665e-21 0.001811592400030521 5.272326611747219e-16 0.29619204933965215</stand>
        <channel-parameters>0.08986127804837762 2.256897205902061 0.09872822020885984 0.07526546502955149 0.07114641621057122 4.1965153418968893e-16 2.024256080598068</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="6.09373414442065" sigma-channel="2.8257371789545913" sigma-noise="0.34422809656423803" total="6.725836707047574">
        <stand>1.989237158268288e-06 8.87625186159198e-09 0.0023309062733508907 2.1361481179438857e-08 3.763554091577119e-22 6.093733694166395 2.80077598117032e-19 0.00023309062733508905</stand>
        <channel-parameters>0.09188934965130245 0.001780910880307557 7.716497485557702e-05 0.1043511050549543 0.10405541987127234 2.0745824406302026e-19 2.8203948466160087</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="2.9750232822776876" sigma-channel="2.7050042128403122" sigma-noise="0.3302689828720116" total="4.034462655995895">
        <stand>1.2204331998750634e-06 1.1683972590347697e-05 2.960258562563559 2.811850818135014e-05 8.612020982737363e-21 0.0012101084551465542 5.276574491096955e-16 0.2960258562563559</stand>
        <channel-parameters>0.09034693765266816 2.303876982907497 0.09856383457864192 0.07146616408082615 0.07556920972466645 4.341867671161413e-16 1.4073034933574164</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="6.094148257797974" sigma-channel="2.823411683922414" sigma-noise="0.3000860077708409" total="6.723120416666022">
        <stand>3.074252246241015e-07 3.962550003495756e-09 0.0009219309744275702 9.536225271910557e-09 1.818700720231401e-21 6.094148187365129 3.7610205258339064e-19 9.219309744275705e-05</stand>
        <channel-parameters>0.0920584581258067 0.0008079512294899588 3.448781071209843e-05 0.10446063286399099 0.10418840859007342 2.7857778239430646e-19 2.81805089998737</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="0.21827824285146838" sigma-channel="0.21102274584219366" sigma-noise="0.2990159518136188" total="0.42612971030439556">
        <stand>1.318621210934932e-06 1.1683651670633481e-05 0.12339862274560594 2.8117735859818245e-05 1.82842498708813e-21 0.17962708357232962 9.446852848824003e-05 0.012339862274560591</stand>
        <channel-parameters>0.08986127804837765 0.09406432186563916 0.098669909864955 0.07526467902244828 0.07123122339596227 7.519210458852445e-05 0.08445731147035217</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="0.2540680469432516" sigma-channel="0.2560795987717517" sigma-noise="0.34422809656423803" total="0.49861840704981797">
        <stand>3.8482913697287576e-07 6.195274522037133e-09 6.517838882145076e-05 1.4909473296569733e-08 2.117121824922935e-21 0.000122181474040246 0.2540680091203785 6.517838882145079e-06</stand>
        <channel-parameters>0.09188934965130247 4.5410102894827994e-05 5.385811603487712e-05 0.10435113374694702 0.10405540663487838 0.18819249878984107 2.118519673720934e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="0.21818793215897556" sigma-channel="0.20340938966942906" sigma-noise="0.3302689828720116" total="0.44503814959260796">
        <stand>1.5676717442822757e-06 1.169302896888863e-05 0.12338158624713257 2.814030315323385e-05 2.5664398976088127e-22 0.17952917734549798 3.6156466630663394e-05 0.012338158624713257</stand>
        <channel-parameters>0.09034693765266817 0.09613912434039798 0.09864023251517318 0.07138275504323362 0.07554033747864207 2.9751562800999066e-05 0.058637383756300676</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="0.25409497800584796" sigma-channel="0.25624998828523743" sigma-noise="0.3000860077708409" total="0.4693398836704781">
        <stand>2.9909658049768876e-06 8.185990066327767e-09 8.625745768991998e-05 1.9700305428881814e-08 1.0890618201086623e-20 5.868888532889115e-05 0.25409495642320074 8.625745768991994e-06</stand>
        <channel-parameters>0.09205845812580668 4.520604275739343e-05 7.124626204072572e-05 0.10446061067759593 0.10418841117391581 0.18820745324770186 1.3432993190682384e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="0.21799890952416603" sigma-channel="0.21090341541748733" sigma-noise="0.2990159518136188" total="0.42592759317458073">
        <stand>1.318621210934932e-06 1.1683651670633481e-05 0.12328256039471418 2.811773585981825e-05 2.7646528703717973e-21 0.1793681818621254 5.8016345793239774e-05 0.012328256039471413</stand>
        <channel-parameters>0.08986127804837765 0.09390579763482876 0.098669909864955 0.07526467902244828 0.07123122339596227 4.6178036331669326e-05 0.08433558070490149</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="0.25375618018587937" sigma-channel="0.2559098758035902" sigma-noise="0.34422809656423803" total="0.49837239688868784">
        <stand>3.8482913697287576e-07 6.195274522036097e-09 6.526651111717272e-05 1.4909473296572794e-08 6.710199682382862e-21 0.00015039173079602433 0.25375612714256335 6.526651111717275e-06</stand>
        <channel-parameters>0.09188934965130247 5.818763467825837e-05 5.385811603487712e-05 0.10435113374694702 0.10405540663487838 0.18796148250040046 2.6076608011120768e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="0.21803606536201295" sigma-channel="0.2033214626813884" sigma-noise="0.3302689828720116" total="0.4449235260499947">
        <stand>1.5676717442822757e-06 1.1693028968888628e-05 0.12349758323593699 2.814030315323385e-05 2.5664398976088127e-22 0.17926391503530792 6.35447271115773e-05 0.012349758323593696</stand>
        <channel-parameters>0.09034693765266817 0.09600583243906258 0.09864023251517318 0.07138275504323362 0.07554033747864207 5.228815521838374e-05 0.0585507444249748</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="0.2537645177092075" sigma-channel="0.25607027747176464" sigma-noise="0.3000860077708409" total="0.4690629270284472">
        <stand>2.9909658049768876e-06 8.185990066328285e-09 8.621811799917363e-05 1.9700305428878754e-08 5.9207644256319365e-22 6.299366386190836e-05 0.25376449507986565 8.621811799917366e-06</stand>
        <channel-parameters>0.09205845812580668 9.16768093301399e-05 7.124626204072572e-05 0.10446061067759593 0.10418841117391581 0.18796268141633057 1.441829152043082e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="0.8726939541850708" sigma-channel="0.5328653216077434" sigma-noise="0.2990159518136188" total="1.0653406629253868">
        <stand>1.3186212109349317e-06 1.1683651670633483e-05 0.49342039607503674 2.811773585981825e-05 7.31369994835252e-21 0.718119981724012 0.0003231958399104597 0.04934203960750367</stand>
        <channel-parameters>0.08986127804837765 0.3760195011163411 0.098669909864955 0.07526467902244827 0.07123122339596227 0.00025724731596881513 0.3376466497332326</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="1.0158043861493704" sigma-channel="0.772205582643484" sigma-noise="0.34422809656423803" total="1.321610001191842">
        <stand>3.8482913697287576e-07 6.19527452203638e-09 0.0002608457397779711 1.4909473296572407e-08 1.0765026228421704e-20 0.0005310412812946515 1.015804213514791 2.6084573977797105e-05</stand>
        <channel-parameters>0.09188934965130247 0.00020080670925445753 5.385811603487712e-05 0.10435113374694706 0.1040554066348784 0.7524234707252032 9.207790385969584e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="0.872523788764373" sigma-channel="0.48101645578124674" sigma-noise="0.3302689828720116" total="1.0496438413763982">
        <stand>1.5676717442822752e-06 1.169302896888863e-05 0.4937003418520084 2.814030315323385e-05 3.566501898416402e-21 0.7177188159167072 0.00018570825724402445 0.049370034185200834</stand>
        <channel-parameters>0.09034693765266819 0.3843565595095889 0.09864023251517315 0.07138275504323362 0.0755403374786421 0.0001528111398300733 0.23441957602821384</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="1.0158842214769004" sigma-channel="0.7722966523924157" sigma-noise="0.3000860077708409" total="1.3109212344004888">
        <stand>2.9909658049768876e-06 8.185990066327328e-09 0.00034497082075544966 1.9700305428883148e-08 1.1410927802127005e-20 0.00024121270911509044 1.0158841336778002 3.449708207554497e-05</stand>
        <channel-parameters>0.09205845812580668 0.0002505303208886934 7.124626204072574e-05 0.10446061067759593 0.10418841117391581 0.7524626552437504 5.520992025735686e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="0.8724146224298763" sigma-channel="0.5326763149043258" sigma-noise="0.2990159518136188" total="1.0650173094032418">
        <stand>1.3186212109349317e-06 1.1683651670633483e-05 0.4933043364862436 2.8117735859818245e-05 2.7206220908925918e-21 0.7178610800138079 0.0002867436572154596 0.049330433648624356</stand>
        <channel-parameters>0.08986127804837765 0.37586097688553066 0.098669909864955 0.07526467902244827 0.07123122339596227 0.00022823324771196007 0.337524918967782</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="1.015492519391541" sigma-channel="0.771980489632085" sigma-noise="0.34422809656423803" total="1.3212387807572903">
        <stand>3.8482913697287576e-07 6.195274522036898e-09 0.0002609338599765232 1.4909473296569343e-08 8.46848729969174e-21 0.00055925153805043 1.0154923315369762 2.6093385997652318e-05</stand>
        <channel-parameters>0.09188934965130247 0.00021358424103788795 5.385811603487712e-05 0.10435113374694706 0.1040554066348784 0.7521924544357628 9.696931513361567e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="0.8723719203650159" sigma-channel="0.48086773676052585" sigma-noise="0.3302689828720116" total="1.049449450305182">
        <stand>1.5676717442822752e-06 1.169302896888863e-05 0.4938163360802698 2.8140303153233837e-05 1.0265759590435251e-21 0.7174535536065169 0.00021309651772493833 0.04938163360802697</stand>
        <channel-parameters>0.09034693765266819 0.38422326760825337 0.09864023251517315 0.07138275504323362 0.0755403374786421 0.00017534773224745797 0.23433293669688804</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="1.0155537611802272" sigma-channel="0.7720581851969843" sigma-noise="0.3000860077708409" total="1.3105246641085424">
        <stand>2.9909658049768876e-06 8.185990066327328e-09 0.00034493148200092505 1.9700305428880087e-08 2.2247720872071522e-21 0.0002455174876481076 1.0155536723344654 3.449314820009251e-05</stand>
        <channel-parameters>0.09205845812580668 0.0002970010874614399 7.124626204072574e-05 0.10446061067759593 0.10418841117391581 0.7522178834123793 5.6195218587103184e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="2.6178025211464084" sigma-channel="1.525289847088734" sigma-noise="0.2990159518136188" total="3.0444719898188373">
        <stand>1.3186212109349315e-06 1.1683651670633481e-05 1.480145116850829 2.811773585981825e-05 4.972516998089322e-22 2.154101043461832 0.0009331353370363788 0.14801451168508287</stand>
        <channel-parameters>0.0898612780483777 1.1278999791182127 0.09866990986495501 0.07526467902244824 0.07123122339596226 0.0007427278796495901 1.012818218434247</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="3.047101291425799" sigma-channel="2.2637110140860965" sigma-noise="0.34422809656423803" total="3.8115229000975073">
        <stand>3.848291369728759e-07 6.195274522036738e-09 0.0007826253484807958 1.490947329656882e-08 1.270273094953761e-20 0.0016213341006397328 3.047100758566559 7.826253484807961e-05</stand>
        <channel-parameters>0.09188934965130242 0.000615197659546803 5.385811603487712e-05 0.10435113374694699 0.10405540663487833 2.2570393958861694 2.8112512285300793e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="2.617419479653604" sigma-channel="1.3610319005303226" sigma-noise="0.3302689828720116" total="2.9685636539880087">
        <stand>1.5676717442822765e-06 1.1693028968888631e-05 1.4812170315631377 2.814030315323385e-05 8.998100658751803e-22 2.1528911854399317 0.0005845130322129874 0.14812170315631373</stand>
        <channel-parameters>0.09034693765266821 1.152936386627431 0.0986402325151732 0.07138275504323364 0.07554033747864211 0.00048097001190760473 0.7031720887533156</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="3.0473222041159755" sigma-channel="2.2638326006279077" sigma-noise="0.3000860077708409" total="3.8080391635885005">
        <stand>2.990965804976888e-06 8.185990066327444e-09 0.001034873119517097 1.9700305428879564e-08 1.5071036719790386e-20 0.0007279429058782883 3.0473219396900664 0.00010348731195170966</stand>
        <channel-parameters>0.09205845812580664 0.0007980617292388267 7.124626204072575e-05 0.10446061067759586 0.10418841117391578 2.2571431938998803 1.6661505910181772e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="2.617523202851753" sigma-channel="1.5250917789089808" sigma-noise="0.2990159518136188" total="3.044132584333682">
        <stand>1.3186212109349315e-06 1.1683651670633481e-05 1.4800290808330123 2.811773585981825e-05 1.4257352120103042e-21 2.1538421417516282 0.0008966831543413787 0.14800290808330116</stand>
        <channel-parameters>0.0898612780483777 1.1277414548874023 0.09866990986495501 0.07526467902244824 0.07123122339596226 0.000713713811392735 1.0126964876687963</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="3.0467894246679377" sigma-channel="2.263480682227086" sigma-noise="0.34422809656423803" total="3.8111367831065595">
        <stand>3.848291369728759e-07 6.195274522036998e-09 0.000782713450782687 1.490947329656819e-08 1.485573619522195e-20 0.0016495443573955116 3.0467888765887436 7.827134507826868e-05</stand>
        <channel-parameters>0.09188934965130242 0.0006279751913302332 5.385811603487712e-05 0.10435113374694699 0.10405540663487833 2.2568083795967286 2.8601653412692867e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="2.617267597787086" sigma-channel="1.3608742347607647" sigma-noise="0.3302689828720116" total="2.968357451909927">
        <stand>1.5676717442822765e-06 1.169302896888863e-05 1.4813330022336966 2.814030315323385e-05 9.916124013631613e-23 2.1526259231297407 0.0006119012926939012 0.14813330022336968</stand>
        <channel-parameters>0.09034693765266821 1.1528030947260957 0.0986402325151732 0.07138275504323364 0.07554033747864211 0.0005035066043249893 0.7030854494219896</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="3.046991743819302" sigma-channel="2.2635885690127306" sigma-noise="0.3000860077708409" total="3.80762964437561">
        <stand>2.990965804976888e-06 8.185990066327682e-09 0.001034833788752027 1.970030542887978e-08 1.6147539342632557e-20 0.0007322476844113055 3.04699147834673 0.00010348337887520265</stand>
        <channel-parameters>0.09205845812580664 0.0008445324958115733 7.124626204072575e-05 0.10446061067759586 0.10418841117391578 2.2568984220685087 1.6760035743155745e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="5.2354653598781535" sigma-channel="3.0364097019175187" sigma-noise="0.2990159518136188" total="6.0596445400552925">
        <stand>1.3186212109349321e-06 1.1683651670633481e-05 2.9602321759096566 2.811773585981825e-05 4.1840629286248416e-22 4.3080726360685615 0.0018480445827252574 0.29602321759096556</stand>
        <channel-parameters>0.08986127804837762 2.25572069612102 0.09866990986495498 0.07526467902244828 0.07123122339596227 0.0014709487251707528 2.025575571485769</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="6.094046649423082" sigma-channel="4.517303000443702" sigma-noise="0.34422809656423803" total="7.593544886653835">
        <stand>3.848291369728759e-07 6.1952745220369295e-09 0.001565294778318521 1.490947329656754e-08 1.420983462151665e-20 0.0032567733296573562 6.094045576144209 0.00015652947783185208</stand>
        <channel-parameters>0.09188934965130245 0.0012367840849853212 5.385811603487712e-05 0.10435113374694707 0.10405540663487842 4.513963283627618 5.646959513429748e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="5.2347630364188635" sigma-channel="2.7061262445662173" sigma-noise="0.3302689828720116" total="5.902113257133805">
        <stand>1.567671744282275e-06 1.1693028968888628e-05 2.9624920882222434 2.814030315323385e-05 1.2344562547582213e-21 4.305649739724765 0.0011827201946664318 0.2962492088222243</stand>
        <channel-parameters>0.09034693765266816 2.3058061273041943 0.0986402325151731 0.07138275504323363 0.07554033747864207 0.0009732083200239017 1.406300857840969</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="6.094479178080224" sigma-channel="4.517512730167323" sigma-noise="0.3000860077708409" total="7.59214392193253">
        <stand>2.9909658049768885e-06 8.185990066327193e-09 0.002069726560167057 1.970030542887835e-08 1.3779233572379782e-20 0.0014580382010230852 6.0944786487084635 0.00020697265601670562</stand>
        <channel-parameters>0.0920584581258067 0.0016193588417640265 7.124626204072572e-05 0.10446061067759593 0.10418841117391578 4.514164001884074 3.337227673685074e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="5.235186087021916" sigma-channel="3.0362107158144354" sigma-noise="0.2990159518136188" total="6.059303542158393">
        <stand>1.3186212109349321e-06 1.1683651670633481e-05 2.960116219458026 2.811773585981825e-05 1.6269486905376396e-21 4.307813734358358 0.0018115924000302575 0.2960116219458025</stand>
        <channel-parameters>0.08986127804837762 2.25556217189021 0.09866990986495498 0.07526467902244828 0.07123122339596227 0.0014419346569138978 2.0254538407203175</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="6.093734782665205" sigma-channel="4.517072158473747" sigma-noise="0.34422809656423803" total="7.593157279339516">
        <stand>3.848291369728759e-07 6.1952745220367905e-09 0.0015653828202084447 1.490947329656953e-08 1.3348632523242915e-20 0.0032849835864131333 6.093733694166397 0.00015653828202084443</stand>
        <channel-parameters>0.09188934965130245 0.0012495616167687515 5.385811603487712e-05 0.10435113374694707 0.10405540663487842 4.513732267338179 5.695873626168936e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="5.234611109097362" sigma-channel="2.705967654773258" sigma-noise="0.3302689828720116" total="5.901905795013329">
        <stand>1.567671744282275e-06 1.1693028968888628e-05 2.9626079793714255 2.814030315323384e-05 7.721593520288811e-23 4.305384477414576 0.0012101084551473453 0.29626079793714244</stand>
        <channel-parameters>0.09034693765266816 2.305672835402859 0.0986402325151731 0.07138275504323363 0.07554033747864207 0.0009957449124412862 1.406214218509643</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="6.094148717783559" sigma-channel="4.517268156687467" sigma-noise="0.3000860077708409" total="7.5917331226766285">
        <stand>2.9909658049768885e-06 8.185990066327342e-09 0.002069687256371191 1.9700305428880272e-08 1.4640435670653516e-20 0.0014623429795561024 6.0941481873651275 0.00020696872563711908</stand>
        <channel-parameters>0.0920584581258067 0.001665829608336773 7.124626204072572e-05 0.10446061067759593 0.10418841117391578 4.513919230052702 3.347080656982506e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="0.2182119946297825" sigma-channel="0.21101435748834735" sigma-noise="0.2990159518136188" total="0.42609162524688593">
        <stand>1.3186212109349321e-06 1.1683651670633483e-05 0.12328256039471418 2.811773585981825e-05 1.8355999191202563e-21 0.17962708357232962 9.446852848821802e-05 0.012328256039471417</stand>
        <channel-parameters>0.08986127804837765 0.09404550202685688 0.098669909864955 0.07526467902244828 0.07123122339596227 7.519210458850696e-05 0.08445731147035217</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="0.2540680469660999" sigma-channel="0.2560796020707083" sigma-noise="0.34422809656423803" total="0.4986184087557328">
        <stand>3.8482913697287565e-07 6.195274522038332e-09 6.526651111719411e-05 1.4909473296569528e-08 6.710199682382862e-21 0.00012218147404024604 0.2540680091203785 6.526651111719409e-06</stand>
        <channel-parameters>0.09188934965130247 6.125086474890658e-05 5.38581160348947e-05 0.10435113374694702 0.10405540663487838 0.18819249878984107 2.1185196751622687e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="0.21825420351615435" sigma-channel="0.20341478265149074" sigma-noise="0.3302689828720116" total="0.4450731088270075">
        <stand>1.5676717442822752e-06 1.1693028968888625e-05 0.12349758323593699 2.814030315323385e-05 2.4946686757856155e-22 0.17952917734549806 3.615646663064139e-05 0.01234975832359369</stand>
        <channel-parameters>0.09034693765266817 0.0961505341867745 0.09864023251517318 0.07138275504323362 0.07554033747864207 2.9751562800980976e-05 0.05863738375630068</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="0.25409497799236286" sigma-channel="0.2562499934587553" sigma-noise="0.3000860077708409" total="0.46933988648781244">
        <stand>2.9909658049768876e-06 8.185990066328748e-09 8.621811799919503e-05 1.9700305428878376e-08 5.9207644256319365e-22 5.868888532889115e-05 0.25409495642320074 8.621811799919502e-06</stand>
        <channel-parameters>0.09205845812580668 6.852017308396195e-05 7.124626204074335e-05 0.10446061067759593 0.10418841117391581 0.18820745324770186 1.3432993176289112e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="0.2180652224811235" sigma-channel="0.2109117957177644" sigma-noise="0.2990159518136188" total="0.42596568672563084">
        <stand>1.3186212109349321e-06 1.1683651670633483e-05 0.12339862274560594 2.811773585981825e-05 1.8355999191202563e-21 0.1793681818621253 5.801634579321782e-05 0.012339862274560595</stand>
        <channel-parameters>0.08986127804837765 0.09392461747361107 0.098669909864955 0.07526467902244828 0.07123122339596227 4.617803633165185e-05 0.08433558070490146</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="0.25375618016300294" sigma-channel="0.25590987269205884" sigma-noise="0.34422809656423803" total="0.49837239527929567">
        <stand>3.8482913697287565e-07 6.195274522038332e-09 6.517838882147214e-05 1.4909473296569528e-08 2.117121824922935e-21 0.00015039173079602438 0.25375612714256335 6.517838882147214e-06</stand>
        <channel-parameters>0.09188934965130247 4.2346872824213625e-05 5.38581160348947e-05 0.10435113374694702 0.10405540663487838 0.18796148250040046 2.6076608025502752e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="0.21796972768227896" sigma-channel="0.20331607534448684" sigma-noise="0.3302689828720116" total="0.4448885587725144">
        <stand>1.5676717442822752e-06 1.1693028968888625e-05 0.12338158624713257 2.814030315323385e-05 4.343610989881365e-21 0.179263915035308 6.354472711155533e-05 0.012338158624713252</stand>
        <channel-parameters>0.09034693765266817 0.09599442259268605 0.09864023251517318 0.07138275504323362 0.07554033747864207 5.2288155218365665e-05 0.0585507444249748</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="0.25376451772271014" sigma-channel="0.2560702701863007" sigma-noise="0.3000860077708409" total="0.46906292305848035">
        <stand>2.9909658049768876e-06 8.185990066329782e-09 8.625745768994134e-05 1.9700305428881437e-08 1.0890618201086623e-20 6.299366386190833e-05 0.25376449507986565 8.625745768994134e-06</stand>
        <channel-parameters>0.09205845812580668 6.836267900360527e-05 7.124626204074335e-05 0.10446061067759593 0.10418841117391581 0.18796268141633057 1.441829150606739e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="0.8726276832737971" sigma-channel="0.5328520414463381" sigma-noise="0.2990159518136188" total="1.0652797337452398">
        <stand>1.3186212109349321e-06 1.1683651670633483e-05 0.4933043364862436 2.8117735859818245e-05 2.749321819021099e-21 0.718119981724012 0.0003231958399103718 0.04933043364862436</stand>
        <channel-parameters>0.08986127804837765 0.37600068127755887 0.098669909864955 0.07526467902244827 0.07123122339596227 0.00025724731596874514 0.3376466497332326</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="1.0158043861722286" sigma-channel="0.7722055869252404" sigma-noise="0.34422809656423803" total="1.321610003711205">
        <stand>3.848291369728757e-07 6.195274522038591e-09 0.0002609338599766087 1.4909473296574643e-08 8.46848729969174e-21 0.0005310412812946515 1.015804213514791 2.609338599766086e-05</stand>
        <channel-parameters>0.09188934965130247 0.0002166474711085869 5.38581160348947e-05 0.10435113374694706 0.1040554066348784 0.7524234707252032 9.207790391731304e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="0.8725900834051679" sigma-channel="0.48102557287646597" sigma-noise="0.3302689828720116" total="1.0497031277773174">
        <stand>1.567671744282275e-06 1.1693028968888628e-05 0.4938163360802698 2.814030315323385e-05 5.5909453277741726e-21 0.7177188159167073 0.00018570825724393647 0.049381633608026956</stand>
        <channel-parameters>0.09034693765266819 0.38436796935596534 0.09864023251517315 0.07138275504323362 0.0755403374786421 0.00015281113983000086 0.23441957602821387</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="1.015884221463409" sigma-channel="0.7722966603073418" sigma-noise="0.3000860077708409" total="1.3109212390529155">
        <stand>2.9909658049768876e-06 8.1859900663297e-09 0.0003449314820010106 1.970030542887857e-08 2.2247720872071522e-21 0.00024121270911509033 1.0158841336778002 3.449314820010105e-05</stand>
        <channel-parameters>0.09205845812580668 0.0002738444512153128 7.124626204074335e-05 0.10446061067759593 0.10418841117391581 0.7524626552437504 5.520992019983176e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="0.8724809095245831" sigma-channel="0.5326895945109289" sigma-noise="0.2990159518136188" total="1.0650782511271488">
        <stand>1.3186212109349321e-06 1.1683651670633483e-05 0.49342039607503674 2.8117735859818245e-05 2.749321819021099e-21 0.7178610800138079 0.00028674365721537164 0.04934203960750369</stand>
        <channel-parameters>0.08986127804837765 0.37587979672431304 0.098669909864955 0.07526467902244827 0.07123122339596227 0.00022823324771189008 0.337524918967782</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="1.0154925193686757" sigma-channel="0.7719804854119365" sigma-noise="0.34422809656423803" total="1.3212387782739454">
        <stand>3.848291369728757e-07 6.195274522038074e-09 0.0002608457397780566 1.490947329656852e-08 1.0765026228421704e-20 0.00055925153805043 1.0154923315369762 2.608457397780565e-05</stand>
        <channel-parameters>0.09188934965130247 0.00019774347918389396 5.38581160348947e-05 0.10435113374694706 0.1040554066348784 0.7521924544357628 9.696931519119992e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="0.8723056091439767" sigma-channel="0.4808586201062217" sigma-noise="0.3302689828720116" total="1.0493901511458057">
        <stand>1.567671744282275e-06 1.1693028968888625e-05 0.4937003418520084 2.814030315323385e-05 3.595210387145681e-21 0.717453553606517 0.0002130965177248504 0.04937003418520081</stand>
        <channel-parameters>0.09034693765266819 0.3842118577618769 0.09864023251517315 0.07138275504323362 0.0755403374786421 0.0001753477322473856 0.23433293669688812</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="1.015553761193723" sigma-channel="0.7720581765803438" sigma-noise="0.3000860077708409" total="1.310524659042753">
        <stand>2.9909658049768876e-06 8.185990066329183e-09 0.00034497082075553515 1.9700305428884693e-08 1.1410927802127005e-20 0.00024551748764810755 1.0155536723344654 3.449708207555351e-05</stand>
        <channel-parameters>0.09205845812580668 0.0002736869571349561 7.124626204074335e-05 0.10446061067759593 0.10418841117391581 0.7522178834123793 5.6195218529612497e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="2.6177362583014907" sigma-channel="1.5252759305104835" sigma-noise="0.2990159518136188" total="3.044408041255297">
        <stand>1.3186212109349317e-06 1.1683651670633483e-05 1.4800290808330123 2.8117735859818238e-05 6.26453039991845e-22 2.1541010434618317 0.000933135337036115 0.14800290808330116</stand>
        <channel-parameters>0.0898612780483777 1.1278811592794304 0.09866990986495501 0.07526467902244824 0.07123122339596226 0.0007427278796493802 1.012818218434247</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="3.047101291448655" sigma-channel="2.2637110184464873" sigma-noise="0.34422809656423803" total="3.81152290270547">
        <stand>3.8482913697287576e-07 6.195274522038306e-09 0.0007827134507829434 1.4909473296570306e-08 1.485573619522195e-20 0.0016213341006397334 3.047100758566559 7.827134507829429e-05</stand>
        <channel-parameters>0.09188934965130242 0.0006310384214010679 5.385811603489473e-05 0.10435113374694699 0.10405540663487833 2.2570393958861694 2.811251230258229e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="2.617485766355427" sigma-channel="1.3610415658772048" sigma-noise="0.3302689828720116" total="2.968626531270992">
        <stand>1.5676717442822765e-06 1.1693028968888623e-05 1.4813330022336966 2.8140303153233868e-05 6.686090509058793e-23 2.15289118543993 0.0005845130322127235 0.14813330022336968</stand>
        <channel-parameters>0.09034693765266821 1.1529477964738075 0.0986402325151732 0.07138275504323364 0.07554033747864211 0.0004809700119073876 0.7031720887533158</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="3.0473222041024854" sigma-channel="2.2638326089668146" sigma-noise="0.3000860077708409" total="3.808039168535083">
        <stand>2.990965804976888e-06 8.185990066328905e-09 0.0010348337887522837 1.9700305428882e-08 1.6147539342632557e-20 0.0007279429058782883 3.0473219396900664 0.00010348337887522838</stand>
        <channel-parameters>0.09205845812580664 0.0008213758595655816 7.124626204074337e-05 0.10446061067759586 0.10418841117391578 2.2571431938998803 1.6661505892927795e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="2.617589471090052" sigma-channel="1.5251056954436584" sigma-noise="0.2990159518136188" total="3.044196537819986">
        <stand>1.3186212109349317e-06 1.1683651670633483e-05 1.480145116850829 2.8117735859818238e-05 2.9543899618880386e-21 2.1538421417516274 0.0008966831543411151 0.14801451168508287</stand>
        <channel-parameters>0.0898612780483777 1.1277602747261848 0.09866990986495501 0.07526467902244824 0.07123122339596226 0.0007137138113925254 1.0126964876687965</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="3.0467894246450795" sigma-channel="2.263480677887689" sigma-noise="0.34422809656423803" total="3.811136780511065">
        <stand>3.8482913697287576e-07 6.195274522038481e-09 0.0007826253484810526 1.4909473296570405e-08 1.270273094953761e-20 0.001649544357395512 3.0467888765887436 7.826253484810522e-05</stand>
        <channel-parameters>0.09188934965130242 0.0006121344294763746 5.385811603489473e-05 0.10435113374694699 0.10405540663487833 2.2568083795967286 2.860165342996987e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="2.617201305559636" sigma-channel="1.360864569438655" sigma-noise="0.3302689828720116" total="2.968294569483263">
        <stand>1.5676717442822765e-06 1.1693028968888623e-05 1.4812170315631377 2.814030315323386e-05 5.714715095478552e-22 2.1526259231297407 0.0006119012926936373 0.14812170315631373</stand>
        <channel-parameters>0.09034693765266821 1.152791684879719 0.0986402325151732 0.07138275504323364 0.07554033747864211 0.0005035066043247722 0.70308544942199</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="3.0469917438327934" sigma-channel="2.2635885604344197" sigma-noise="0.3000860077708409" total="3.8076296392867066">
        <stand>2.990965804976888e-06 8.185990066328921e-09 0.0010348731195173534 1.9700305428881983e-08 1.5071036719790386e-20 0.0007322476844113053 3.04699147834673 0.00010348731195173532</stand>
        <channel-parameters>0.09205845812580664 0.0008212183654852251 7.124626204074337e-05 0.10446061067759586 0.10418841117391578 2.2568984220685087 1.6760035725906528e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="5.235399141122462" sigma-channel="3.0363957208594115" sigma-noise="0.2990159518136188" total="6.059580322098071">
        <stand>1.3186212109349328e-06 1.1683651670633483e-05 2.960116219458026 2.8117735859818245e-05 1.7238759774771396e-21 4.3080726360685615 0.0018480445827247303 0.2960116219458025</stand>
        <channel-parameters>0.08986127804837762 2.255701876282238 0.09866990986495498 0.07526467902244828 0.07123122339596227 0.0014709487251703332 2.025575571485769</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="6.094046649445923" sigma-channel="4.51730300480849" sigma-noise="0.34422809656423803" total="7.593544889268722">
        <stand>3.8482913697287576e-07 6.19527452203837e-09 0.0015653828202089569 1.4909473296569935e-08 1.3348632523242915e-20 0.003256773329657356 6.094045576144209 0.00015653828202089566</stand>
        <channel-parameters>0.09188934965130245 0.0012526248468397892 5.3858116034894704e-05 0.10435113374694707 0.10405540663487842 4.513963283627618 5.646959516885884e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="5.2348292790481405" sigma-channel="2.7061359665485423" sigma-noise="0.3302689828720116" total="5.902176467310563">
        <stand>1.5676717442822748e-06 1.1693028968888625e-05 2.9626079793714255 2.8140303153233854e-05 7.947617020201961e-22 4.3056497397247675 0.0011827201946659038 0.29626079793714244</stand>
        <channel-parameters>0.09034693765266816 2.3058175371505705 0.0986402325151731 0.07138275504323363 0.07554033747864207 0.0009732083200234672 1.406300857840969</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="6.094479178066742" sigma-channel="4.517512738584724" sigma-noise="0.3000860077708409" total="7.592143926930269">
        <stand>2.9909658049768885e-06 8.185990066329178e-09 0.0020696872563717044 1.9700305428882555e-08 1.4640435670653516e-20 0.0014580382010230847 6.0944786487084635 0.00020696872563717044</stand>
        <channel-parameters>0.0920584581258067 0.001642672972090985 7.124626204074335e-05 0.10446061067759593 0.10418841117391578 4.514164001884074 3.337227670234479e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="5.235252308472449" sigma-channel="3.036224696858496" sigma-noise="0.2990159518136188" total="6.059367762615055">
        <stand>1.3186212109349328e-06 1.1683651670633485e-05 2.9602321759096566 2.8117735859818238e-05 1.6671072844756971e-21 4.307813734358358 0.0018115924000297304 0.29602321759096556</stand>
        <channel-parameters>0.08986127804837762 2.255580991728992 0.09866990986495498 0.07526467902244828 0.07123122339596227 0.0014419346569134782 2.0254538407203175</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="6.093734782642363" sigma-channel="4.517072154119479" sigma-noise="0.34422809656423803" total="7.593157276730885">
        <stand>3.8482913697287576e-07 6.1952745220383944e-09 0.0015652947783190338 1.490947329657121e-08 1.420983462151665e-20 0.0032849835864131333 6.093733694166397 0.00015652947783190336</stand>
        <channel-parameters>0.09188934965130245 0.001233720854915096 5.3858116034894704e-05 0.10435113374694707 0.10405540663487842 4.513732267338179 5.695873629624653e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="5.234544863707169" sigma-channel="2.705957932796365" sigma-noise="0.3302689828720116" total="5.901842582217353">
        <stand>1.5676717442822748e-06 1.1693028968888625e-05 2.9624920882222434 2.8140303153233854e-05 1.089117887953602e-21 4.305384477414577 0.0012101084551468177 0.2962492088222243</stand>
        <channel-parameters>0.09034693765266816 2.3056614255564822 0.0986402325151731 0.07138275504323363 0.07554033747864207 0.000995744912440852 1.4062142185096431</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="6.094148717797041" sigma-channel="4.517268148150096" sigma-noise="0.3000860077708409" total="7.591733117607505">
        <stand>2.9909658049768885e-06 8.185990066328855e-09 0.0020697265601675703 1.9700305428881897e-08 1.3779233572379782e-20 0.0014623429795561022 6.0941481873651275 0.000206972656016757</stand>
        <channel-parameters>0.0920584581258067 0.0016425154780106285 7.124626204074335e-05 0.10446061067759593 0.10418841117391578 4.513919230052702 3.3470806535323416e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="0.25395884691101744" sigma-channel="0.22351772478247575" sigma-noise="0.2990159518136188" total="0.4515150148724985">
        <stand>2.5459939940655564e-06 4.9656170349477505e-09 5.484207219033413e-06 1.19501943489612e-08 5.911793570441586e-21 0.17962708357232962 0.1795249473884155 5.484207219033411e-07</stand>
        <channel-parameters>0.08986127804837765 4.0083085664188866e-05 4.1935261258566367e-05 0.10650489030023033 0.1006156922592022 0.1428926525722215 3.589482778034081e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="0.17544791201857218" sigma-channel="0.21967091823063617" sigma-noise="0.34422809656423803" total="0.44444376991044193">
        <stand>2.724956299781542e-06 1.6537116836451725e-05 0.17457712258469846 3.9798026866808434e-05 4.467906393632055e-24 0.0001221814740402616 9.793532112661939e-05 0.017457712258469843</stand>
        <channel-parameters>0.09188934965130247 0.13836014809793531 0.14376408249414874 1.691726393551965e-05 9.483357585581735e-05 7.254235929353656e-05 5.654988693712525e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="0.2539927795365304" sigma-channel="0.22724257657275693" sigma-noise="0.3302689828720116" total="0.47458310306144585">
        <stand>1.9232941231886154e-06 3.246734788506781e-09 9.23998714494574e-05 7.813552968174527e-09 1.0540754848662917e-20 0.17952917734549798 0.17967080428252255 9.239987144945739e-06</stand>
        <channel-parameters>0.09034693765266817 2.5052848550194794e-05 2.7388854958414763e-05 0.10104910915854132 0.10680865014682021 0.14784318588764164 1.6281498511227587e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="0.1754600200256224" sigma-channel="0.2198659001778201" sigma-noise="0.3000860077708409" total="0.41131356013172743">
        <stand>1.4252331589773108e-06 1.653826686499575e-05 0.1745891993605337 3.980079451169754e-05 1.5944293404726156e-24 5.8688885328875584e-05 0.00010442543771975648 0.01745891993605337</stand>
        <channel-parameters>0.09205845812580668 0.13837477284129937 0.14393979044877833 7.673379640136295e-05 2.6606991147575094e-05 7.734764185865339e-05 2.713885849653155e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="0.25358724653699327" sigma-channel="0.22338209792013713" sigma-noise="0.2990159518136188" total="0.45123895301316785">
        <stand>2.5459939940655564e-06 4.9656170349477505e-09 0.00011057814367271275 1.1950194348956609e-08 1.3187157129816587e-21 0.17936818186212536 0.1792582901441547 1.1057814367271273e-05</stand>
        <channel-parameters>0.08986127804837765 3.980526206861624e-05 4.1935261258566367e-05 0.10650489030023033 0.1006156922592022 0.14268040707924504 3.584309152701532e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="0.17544784232046415" sigma-channel="0.21955401995950247" sigma-noise="0.34422809656423803" total="0.4443859758357845">
        <stand>2.724956299781542e-06 1.6537116836451725e-05 0.17457703446240275 3.979802686680845e-05 2.2251925960442e-24 0.0001503917307960399 9.231005019050644e-05 0.017457703446240275</stand>
        <channel-parameters>0.09188934965130247 0.13817447262700114 0.14376408249414874 1.691726393551965e-05 9.483357585581735e-05 6.837562536468767e-05 6.960658675628813e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="0.2536139836168612" sigma-channel="0.22709787575620316" sigma-noise="0.3302689828720116" total="0.4743111836192634">
        <stand>1.9232941231886154e-06 3.246734788506781e-09 2.3597117354950157e-05 7.813552968168402e-09 1.3545991337430644e-21 0.179263915035308 0.17940039265881247 2.3597117354950153e-06</stand>
        <channel-parameters>0.09034693765266817 2.829891490407328e-05 2.7388854958414763e-05 0.10104910915854132 0.10680865014682021 0.14762067608083143 1.6257441876131816e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="0.17546009151685268" sigma-channel="0.21973804606473835" sigma-noise="0.3000860077708409" total="0.4112452609615004">
        <stand>1.4252331589773108e-06 1.653826686499575e-05 0.17458923870022441 3.980079451169754e-05 4.730724416786882e-25 6.299366386189281e-05 0.00014695110971607643 0.017458923870022448</stand>
        <channel-parameters>0.09205845812580668 0.13817151156935678 0.14393979044877833 7.673379640136295e-05 2.6606991147575094e-05 0.00010884629313744633 2.912947008868903e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="1.0152779618184011" sigma-channel="0.5965492690884371" sigma-noise="0.2990159518136188" total="1.2149365866756503">
        <stand>2.5459939940655564e-06 4.965617034947468e-09 0.00015215807851073044 1.1950194348958844e-08 5.2748628519266346e-21 0.718119981724012 0.7176998036872709 1.521580785107304e-05</stand>
        <channel-parameters>0.08986127804837765 0.00015991560726339655 4.1935261258566367e-05 0.10650489030023033 0.1006156922592022 0.5712522420494214 0.000143501706741375</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="0.7017915213864759" sigma-channel="0.5788783984078443" sigma-noise="0.34422809656423803" total="0.9726790437227553">
        <stand>2.724956299781542e-06 1.653711683645173e-05 0.6983083581543016 3.979802686680845e-05 4.4153427890010895e-24 0.0005310412812947138 0.00038330337810230813 0.06983083581543016</stand>
        <channel-parameters>0.09188934965130247 0.55316207918534 0.14376408249414874 1.691726393551965e-05 9.483357585581737e-05 0.0002839193362808728 0.00024578459747724534</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="1.0154028991442252" sigma-channel="0.6157180116648665" sigma-noise="0.3302689828720116" total="1.2325702083558354">
        <stand>1.923294123188615e-06 3.246734788506696e-09 0.00019560262231972992 7.813552968171171e-09 8.253186775123306e-22 0.7177188159167072 0.718277599694525 1.9560262231972996e-05</stand>
        <channel-parameters>0.09034693765266819 0.00010508049373159692 2.738885495841477e-05 0.10104910915854132 0.10680865014682021 0.5910389788403512 6.50899090922667e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="0.7018401625864252" sigma-channel="0.5789796123601036" sigma-noise="0.3000860077708409" total="0.9580441625561094">
        <stand>1.4252331589773108e-06 1.653826686499575e-05 0.698356856452139 3.9800794511697534e-05 1.8922897667147526e-24 0.00024121270911502818 0.0004814902588735059 0.0698356856452139</stand>
        <channel-parameters>0.09205845812580668 0.5531941994572837 0.14393979044877836 7.673379640136292e-05 2.6606991147575094e-05 0.000356638544352803 0.00011154135137436242</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="1.0149063614345488" sigma-channel="0.596346027040524" sigma-noise="0.2990159518136188" total="1.214526263975521">
        <stand>2.5459939940655564e-06 4.965617034947468e-09 0.0002682176673039868 1.1950194348955781e-08 5.2748628519266346e-21 0.7178610800138079 0.7174331464430103 2.682176673039868e-05</stand>
        <channel-parameters>0.08986127804837765 0.00015963778366782393 4.1935261258566367e-05 0.10650489030023033 0.1006156922592022 0.5710399965564451 0.00014344997048804954</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="0.7017914516904733" sigma-channel="0.5787009777074669" sigma-noise="0.34422809656423803" total="0.9725734140565628">
        <stand>2.724956299781542e-06 1.653711683645173e-05 0.698308270034103 3.9798026866808455e-05 2.1726289914132346e-24 0.0005592515380504922 0.0003776781071661952 0.06983082700341031</stand>
        <channel-parameters>0.09188934965130247 0.5529764037144059 0.14376408249414874 1.691726393551965e-05 9.483357585581737e-05 0.000279752602352024 0.0002588412972964082</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="1.0150241032155582" sigma-channel="0.6155044241520568" sigma-noise="0.3302689828720116" total="1.2321514628107277">
        <stand>1.923294123188615e-06 3.2467347885072137e-09 7.960839405829889e-05 7.813552968171171e-09 5.418396534972258e-21 0.7174535536065169 0.718007188070815 7.960839405829887e-06</stand>
        <channel-parameters>0.09034693765266819 0.0001083265600854754 2.738885495841477e-05 0.10104910915854132 0.10680865014682021 0.590816469033541 6.506585245717092e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="0.7018402340767173" sigma-channel="0.5787854272854834" sigma-noise="0.3000860077708409" total="0.9579268745925975">
        <stand>1.4252331589773108e-06 1.653826686499575e-05 0.6983568957908936 3.980079451169754e-05 4.1350035643026075e-24 0.0002455174876480454 0.000524015930869826 0.06983568957908935</stand>
        <channel-parameters>0.09205845812580668 0.5529909381853411 0.14393979044877836 7.673379640136292e-05 2.6606991147575094e-05 0.000388137195631596 0.00011353196296651993</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="3.045462280581728" sigma-channel="1.722143130695748" sigma-noise="0.2990159518136188" total="3.511413960855031">
        <stand>2.545993994065556e-06 4.965617034947815e-09 0.000572545609813786 1.1950194348956332e-08 8.719671245021581e-21 2.154101043461832 2.152832753817552 5.7254560981378596e-05</stand>
        <channel-parameters>0.0898612780483777 0.00047946899819461706 4.1935261258566346e-05 0.10650489030023033 0.10061569225920217 1.7135444806552877 0.0004304533839707994</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="2.1053744905185034" sigma-channel="1.6680501821399387" sigma-noise="0.34422809656423803" total="2.7080410148163137">
        <stand>2.7249562997815414e-06 1.6537116836451732e-05 2.0949249863337576 3.979802686680845e-05 4.573033602893985e-24 0.0016213341006399197 0.0011442848633708114 0.20949249863337574</stand>
        <channel-parameters>0.09188934965130242 1.659300562085086 0.14376408249414876 1.691726393551965e-05 9.483357585581733e-05 0.0008475912749137697 0.0007504104922508991</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="3.0458298970356736" sigma-channel="1.78127380487417" sigma-noise="0.3302689828720116" total="3.543881167682483">
        <stand>1.9232941231886163e-06 3.246734788506619e-09 0.0004708018598465781 7.813552968172511e-09 7.750818884463627e-21 2.152891185439931 2.154562387459866 4.70801859846578e-05</stand>
        <channel-parameters>0.09034693765266821 0.0003184875475486693 2.7388854958414753e-05 0.10104910915854137 0.10680865014682023 1.772894426714244 0.00019524567064170428</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="2.105520554852981" sigma-channel="1.6681530326681469" sigma-noise="0.3000860077708409" total="2.7029618864068694">
        <stand>1.42523315897731e-06 1.6538266864995752e-05 2.0950706086991655 3.980079451169754e-05 6.202505346453911e-24 0.0007279429058781017 0.0014869964486168372 0.2095070608699167</stand>
        <channel-parameters>0.09205845812580664 1.659379337099908 0.14393979044877836 7.67337964013629e-05 2.6606991147575088e-05 0.0011014142843372018 0.0003366146657152447</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="3.0450906801923976" sigma-channel="1.7219319449832382" sigma-noise="0.2990159518136188" total="3.5109880964177824">
        <stand>2.545993994065556e-06 4.965617034947937e-09 0.0006885816276303658 1.1950194348955328e-08 8.396720458168929e-21 2.153842141751628 2.152566096573291 6.885816276303657e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004791911745990443 4.1935261258566346e-05 0.10650489030023033 0.10061569225920217 1.713332235162311 0.0004304016477174741</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="2.1053744208404868" sigma-channel="1.6678654845358853" sigma-noise="0.34422809656423803" total="2.7079271978581287">
        <stand>2.7249562997815414e-06 1.6537116836451722e-05 2.0949248982314557 3.9798026866808455e-05 6.78070499739453e-24 0.0016495443573956983 0.0011386595924346985 0.20949248982314553</stand>
        <channel-parameters>0.09188934965130242 1.6591148866141516 0.14376408249414876 1.691726393551965e-05 9.483357585581733e-05 0.0008434245409849208 0.0007634671920700616</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="3.0454511011096757" sigma-channel="1.7810523424979838" sigma-noise="0.3302689828720116" total="3.5434442929182626">
        <stand>1.9232941231886163e-06 3.24673478850628e-09 0.00035483118928750825 7.81355296817323e-09 1.0657375966137486e-20 2.1526259231297407 2.1542919758361547 3.548311892875084e-05</stand>
        <channel-parameters>0.09034693765266821 0.00032173361390254777 2.7388854958414753e-05 0.10104910915854137 0.10680865014682023 1.7726719169074332 0.0001952216140066085</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="2.1055206263352444" sigma-channel="1.6679508620843984" sigma-noise="0.3000860077708409" total="2.7028371756935505">
        <stand>1.42523315897731e-06 1.653826686499575e-05 2.0950706480299313 3.980079451169754e-05 6.623014183501635e-24 0.0007322476844111188 0.0015295221206131574 0.20950706480299314</stand>
        <channel-parameters>0.09205845812580664 1.659176075827966 0.14393979044877836 7.67337964013629e-05 2.6606991147575088e-05 0.0011329129356159946 0.00033860527730740215</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="6.090738760134818" sigma-channel="3.4312905584432936" sigma-noise="0.2990159518136188" total="6.997161144357739">
        <stand>2.5459939940655577e-06 4.965617034947912e-09 0.0012031490116289436 1.1950194348955973e-08 1.1410927802127005e-20 4.3080726360685615 4.305532179012973 0.00012031490116289437</stand>
        <channel-parameters>0.08986127804837762 0.0009587990845914478 4.193526125856634e-05 0.10650489030023033 0.10061569225920224 3.426982838564087 0.0008608808998149363</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="4.210748945429655" sigma-channel="3.322892438689068" sigma-noise="0.34422809656423803" total="5.3749896579433685">
        <stand>2.7249562997815426e-06 1.653711683645173e-05 4.189849928586158 3.979802686680845e-05 3.364070696381783e-24 0.0032567733296577296 0.002285757091273566 0.4189849928586158</stand>
        <channel-parameters>0.09188934965130245 3.3185082864347044 0.1437640824941487 1.691726393551965e-05 9.483357585581737e-05 0.0016930991828631148 0.0015073493344113789</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="6.091470395265368" sigma-channel="3.549874895410476" sigma-noise="0.3302689828720116" total="7.058094711075169">
        <stand>1.9232941231886146e-06 3.246734788506486e-09 0.0008835786237249277 7.8135529681733e-09 9.473223081011098e-21 4.3056497397247675 4.308989569107874 8.835786237249277e-05</stand>
        <channel-parameters>0.09034693765266816 0.0006385981282742777 2.7388854958414773e-05 0.10104910915854129 0.10680865014682023 3.5456775985250815 0.0003904793129658607</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="4.2110411446355345" sigma-channel="3.3230533217277163" sigma-noise="0.3000860077708409" total="5.3726718225589405">
        <stand>1.425233158977311e-06 1.653826686499575e-05 4.1901412370772 3.980079451169754e-05 5.676869300144258e-24 0.0014580382010227122 0.0029952557332318347 0.41901412370772</stand>
        <channel-parameters>0.0920584581258067 3.318657043563846 0.14393979044877833 7.673379640136295e-05 2.6606991147575088e-05 0.0022185778943138 0.0006742246372265682</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="6.090367159728796" sigma-channel="3.431078579333983" sigma-noise="0.2990159518136188" total="6.996733730627922">
        <stand>2.5459939940655577e-06 4.965617034947888e-09 0.0013191054632593596 1.1950194348956261e-08 8.181419933600494e-21 4.307813734358358 4.305265521768711 0.00013191054632593594</stand>
        <channel-parameters>0.08986127804837762 0.0009585212609958751 4.193526125856634e-05 0.10650489030023033 0.10061569225920224 3.4267705930711103 0.0008608291635616108</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="4.210748875812352" sigma-channel="3.3227070120362807" sigma-noise="0.34422809656423803" total="5.374874972076494">
        <stand>2.7249562997815426e-06 1.6537116836451735e-05 4.189849840544269 3.9798026866808455e-05 7.35890464833515e-24 0.0032849835864135063 0.0022801318203374537 0.41898498405442686</stand>
        <channel-parameters>0.09188934965130245 3.318322610963771 0.1437640824941487 1.691726393551965e-05 9.483357585581737e-05 0.001688932448934266 0.0015204060342305422</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="6.091091599350204" sigma-channel="3.54965264929385" sigma-noise="0.3302689828720116" total="7.05765601339147">
        <stand>1.9232941231886146e-06 3.2467347885064374e-09 0.000767687474543245 7.813552968171722e-09 9.688523605579533e-21 4.3053844774145755 4.308719157484164 7.67687474543245e-05</stand>
        <channel-parameters>0.09034693765266816 0.0006418441946281562 2.7388854958414773e-05 0.10104910915854129 0.10680865014682023 3.5454550887182714 0.0003904552563307649</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="4.211041216090692" sigma-channel="3.3228503509640497" sigma-noise="0.3000860077708409" total="5.372546341407984">
        <stand>1.425233158977311e-06 1.653826686499575e-05 4.190141276380995 3.980079451169754e-05 6.307632555715842e-24 0.0014623429795557292 0.003037781405228155 0.41901412763809953</stand>
        <channel-parameters>0.0920584581258067 3.3184537822919027 0.14393979044877833 7.673379640136295e-05 2.6606991147575088e-05 0.0022500765455925934 0.0006762152488187258</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="0.2539588711657803" sigma-channel="0.22351772894970842" sigma-noise="0.2990159518136188" total="0.4515150305777617">
        <stand>2.5459939940655564e-06 4.965617034947236e-09 0.00011057814367271275 1.1950194348966654e-08 1.3187157129816587e-21 0.1796270835723296 0.1795249473884155 1.1057814367271273e-05</stand>
        <channel-parameters>0.08986127804837765 5.8902924446474855e-05 4.193526125856633e-05 0.10650489030023035 0.1006156922592022 0.1428926525722215 3.589482778036149e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="0.17544782345679902" sigma-channel="0.21966094124105986" sigma-noise="0.34422809656423803" total="0.4444388038041625">
        <stand>2.724956299781542e-06 1.653711683645173e-05 0.17457703446240275 3.979802686680845e-05 3.40787370024092e-24 0.00012218147404023045 9.793532112658828e-05 0.017457703446240275</stand>
        <channel-parameters>0.09188934965130247 0.13834430733608125 0.14376408249414874 1.691726393551965e-05 9.48335758557919e-05 7.254235929351349e-05 5.654988693711085e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="0.25399276366851703" sigma-channel="0.22724257560129787" sigma-noise="0.3302689828720116" total="0.47458309410386273">
        <stand>1.9232941231886154e-06 3.246734788509757e-09 2.3597117354919932e-05 7.81355296817387e-09 1.3545991337430644e-21 0.17952917734549806 0.17967080428252255 2.359711735491995e-06</stand>
        <channel-parameters>0.09034693765266817 1.364300217370424e-05 2.738885495843892e-05 0.10104910915854133 0.1068086501468202 0.14784318588764164 1.6281498511227577e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="0.17546005956151184" sigma-channel="0.21985122794648193" sigma-noise="0.3000860077708409" total="0.4113057342060118">
        <stand>1.425233158977311e-06 1.6538266864995752e-05 0.17458923870022441 3.980079451169754e-05 2.7858710454411633e-24 5.8688885328906714e-05 0.00010442543771972538 0.017458923870022448</stand>
        <channel-parameters>0.09205845812580668 0.1383514587109728 0.14393979044877833 7.673379640136295e-05 2.660699114754957e-05 7.734764185863035e-05 2.7138858496545947e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="0.2535872222466857" sigma-channel="0.2233820953593435" sigma-noise="0.2990159518136188" total="0.4512389380948027">
        <stand>2.5459939940655564e-06 4.965617034947236e-09 5.484207219033422e-06 1.1950194348963593e-08 5.911793570441586e-21 0.17936818186212536 0.1792582901441547 5.484207219033423e-07</stand>
        <channel-parameters>0.08986127804837765 2.098542328633023e-05 4.193526125856633e-05 0.10650489030023035 0.1006156922592022 0.14268040707924504 3.5843091527035966e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="0.1754479308822278" sigma-channel="0.21956398955461193" sigma-noise="0.34422809656423803" total="0.44439093647849204">
        <stand>2.724956299781542e-06 1.653711683645173e-05 0.17457712258469846 3.979802686680845e-05 1.1651599026530653e-24 0.00015039173079600882 9.231005019047533e-05 0.017457712258469843</stand>
        <channel-parameters>0.09188934965130247 0.1381903133888552 0.14376408249414874 1.691726393551965e-05 9.48335758557919e-05 6.837562536466463e-05 6.960658675627375e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="0.25361399950857394" sigma-channel="0.2270978774646232" sigma-noise="0.3302689828720116" total="0.47431119293453855">
        <stand>1.9232941231886154e-06 3.2467347885102747e-09 9.239987144948761e-05 7.813552968170807e-09 1.0540754848662917e-20 0.179263915035308 0.17940039265881247 9.239987144948763e-06</stand>
        <channel-parameters>0.09034693765266817 3.970876128061089e-05 2.738885495843892e-05 0.10104910915854133 0.1068086501468202 0.14762067608083143 1.6257441876131812e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="0.1754600519809704" sigma-channel="0.21975270676183725" sigma-noise="0.3000860077708409" total="0.4112530778367015">
        <stand>1.425233158977311e-06 1.653826686499575e-05 0.1745891993605337 3.980079451169754e-05 6.149941741822946e-24 6.299366386192386e-05 0.00014695110971604537 0.01745891993605337</stand>
        <channel-parameters>0.09205845812580668 0.13819482569968333 0.14393979044877833 7.673379640136295e-05 2.660699114754957e-05 0.00010884629313742333 2.9129470088703395e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="1.015277986085904" sigma-channel="0.5965492744302912" sigma-noise="0.2990159518136188" total="1.2149366095780307">
        <stand>2.5459939940655564e-06 4.965617034946962e-09 0.0002682176673039868 1.195019434896382e-08 5.2748628519266346e-21 0.718119981724012 0.7176998036872709 2.682176673039867e-05</stand>
        <channel-parameters>0.08986127804837765 0.0001787354460456825 4.193526125856634e-05 0.10650489030023035 0.1006156922592022 0.5712522420494214 0.0001435017067414577</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="0.7017914328268111" sigma-channel="0.5788632613809883" sigma-noise="0.34422809656423803" total="0.9726699712800747">
        <stand>2.724956299781542e-06 1.653711683645173e-05 0.698308270034103 3.979802686680845e-05 1.7521201543655115e-25 0.0005310412812945893 0.0003833033781021837 0.06983082700341031</stand>
        <channel-parameters>0.09188934965130247 0.5531462384234859 0.14376408249414874 1.691726393551965e-05 9.48335758557919e-05 0.00028391933628078066 0.00024578459747718776</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="1.0154028832677102" sigma-channel="0.6157180098233417" sigma-noise="0.3302689828720116" total="1.2325701943566982">
        <stand>1.923294123188615e-06 3.246734788510322e-09 7.960839405841978e-05 7.813552968173134e-09 5.418396534972258e-21 0.7177188159167072 0.718277599694525 7.960839405841978e-06</stand>
        <channel-parameters>0.09034693765266819 9.367064735517695e-05 2.738885495843892e-05 0.10104910915854134 0.10680865014682021 0.5910389788403512 6.508990909226665e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="0.7018402021213725" sigma-channel="0.5789573365878358" sigma-noise="0.3000860077708409" total="0.9580307296545819">
        <stand>1.4252331589773114e-06 1.653826686499575e-05 0.6983568957908936 3.980079451169754e-05 6.658056586588945e-24 0.00024121270911515254 0.00048149025887338155 0.06983568957908935</stand>
        <channel-parameters>0.09205845812580668 0.5531708853269571 0.14393979044877836 7.673379640136292e-05 2.660699114754957e-05 0.0003566385443527109 0.00011154135137441995</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="1.0149063371581597" sigma-channel="0.5963460222995447" sigma-noise="0.2990159518136188" total="1.2145262413613325">
        <stand>2.5459939940655564e-06 4.965617034946962e-09 0.00015215807851073036 1.195019434896535e-08 5.2748628519266346e-21 0.7178610800138079 0.7174331464430103 1.5215807851073032e-05</stand>
        <channel-parameters>0.08986127804837765 0.00014081794488553793 4.193526125856634e-05 0.10650489030023035 0.1006156922592022 0.5710399965564451 0.00014344997048813216</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="0.7017915402501358" sigma-channel="0.5787161143302924" sigma-noise="0.34422809656423803" total="0.9725824846337962">
        <stand>2.724956299781542e-06 1.653711683645173e-05 0.6983083581543016 3.979802686680845e-05 4.660639610612261e-24 0.0005592515380503679 0.00037767810716607083 0.06983083581543016</stand>
        <channel-parameters>0.09188934965130247 0.5529922444762599 0.14376408249414874 1.691726393551965e-05 9.48335758557919e-05 0.00027975260235193187 0.0002588412972963507</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="1.015024119097998" sigma-channel="0.6155044262659031" sigma-noise="0.3302689828720116" total="1.2321514769503377">
        <stand>1.923294123188615e-06 3.2467347885098044e-09 0.00019560262231985086 7.813552968170071e-09 8.253186775123306e-22 0.7174535536065171 0.718007188070815 1.956026223198508e-05</stand>
        <channel-parameters>0.09034693765266819 0.00011973640646208355 2.738885495843892e-05 0.10104910915854134 0.10680865014682021 0.590816469033541 6.506585245717091e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="0.7018401945417717" sigma-channel="0.5788077024255921" sigma-noise="0.3000860077708409" total="0.9579403045709404">
        <stand>1.4252331589773114e-06 1.653826686499575e-05 0.698356856452139 3.980079451169754e-05 1.191441704968548e-24 0.00024551748764816973 0.0005240159308697015 0.0698356856452139</stand>
        <channel-parameters>0.09205845812580668 0.5530142523156676 0.14393979044877836 7.673379640136292e-05 2.660699114754957e-05 0.0003881371956315038 0.00011353196296657742</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="3.0454623048472635" sigma-channel="1.7221431360382904" sigma-noise="0.2990159518136188" total="3.5114139845208237">
        <stand>2.545993994065556e-06 4.96561703494642e-09 0.0006885816276303656 1.1950194348967312e-08 8.396720458168929e-21 2.1541010434618326 2.152832753817552 6.885816276303654e-05</stand>
        <channel-parameters>0.0898612780483777 0.000498288836976903 4.1935261258566326e-05 0.10650489030023035 0.10061569225920214 1.7135444806552877 0.0004304533839710476</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="2.1053744019768255" sigma-channel="1.6680344244702852" sigma-noise="0.34422809656423803" total="2.708031239882847">
        <stand>2.7249562997815414e-06 1.6537116836451735e-05 2.0949248982314557 3.9798026866808434e-05 8.25248592706156e-24 0.0016213341006395465 0.0011442848633704385 0.20949248982314553</stand>
        <channel-parameters>0.09188934965130242 1.6592847213232318 0.14376408249414876 1.691726393551965e-05 9.483357585579186e-05 0.0008475912749134934 0.0007504104922507263</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="3.04582988116041" sigma-channel="1.781273802870659" sigma-noise="0.3302689828720116" total="3.5438811530312706">
        <stand>1.9232941231886163e-06 3.246734788510912e-09 0.00035483118928787097 7.813552968169138e-09 1.0657375966137486e-20 2.1528911854399317 2.154562387459866 3.54831189287871e-05</stand>
        <channel-parameters>0.09034693765266821 0.0003070777011724375 2.738885495843892e-05 0.10104910915854137 0.10680865014682021 1.772894426714244 0.00019524567064170426</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="2.1055205943798994" sigma-channel="1.6681298411608227" sigma-noise="0.3000860077708409" total="2.7029476044475884">
        <stand>1.4252331589773101e-06 1.653826686499575e-05 2.0950706480299313 3.980079451169754e-05 6.833268602025496e-24 0.0007279429058784749 0.0014869964486164643 0.20950706480299314</stand>
        <channel-parameters>0.09205845812580664 1.6593560229695816 0.14393979044877836 7.67337964013629e-05 2.6606991147549555e-05 0.0011014142843369257 0.0003366146657154173</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="3.0450906559239015" sigma-channel="1.7219319398487685" sigma-noise="0.2990159518136188" total="3.5109880728514877">
        <stand>2.545993994065556e-06 4.965617034946554e-09 0.0005725456098137859 1.1950194348969394e-08 8.719671245021581e-21 2.153842141751628 2.152566096573291 5.7254560981378576e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004603713358167583 4.1935261258566326e-05 0.10650489030023035 0.10061569225920214 1.713332235162311 0.000430401647717722</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="2.105374509382164" sigma-channel="1.6678812421886235" sigma-noise="0.34422809656423803" total="2.707936972173668">
        <stand>2.7249562997815414e-06 1.6537116836451725e-05 2.0949249863337576 3.979802686680845e-05 7.201213834442253e-24 0.0016495443573953249 0.0011386595924343253 0.20949249863337574</stand>
        <channel-parameters>0.09188934965130242 1.6591307273760052 0.14376408249414876 1.691726393551965e-05 9.483357585579186e-05 0.0008434245409846444 0.000763467192069889</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="3.0454511169869143" sigma-channel="1.7810523445956334" sigma-noise="0.3302689828720116" total="3.543444307618473">
        <stand>1.9232941231886163e-06 3.246734788510888e-09 0.00047080185984694074 7.813552968169783e-09 7.750818884463627e-21 2.1526259231297407 2.1542919758361547 4.708018598469407e-05</stand>
        <channel-parameters>0.09034693765266821 0.00033314346027934404 2.738885495843892e-05 0.10104910915854137 0.10680865014682021 1.7726719169074332 0.00019522161400660842</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="2.1055205868083267" sigma-channel="1.6679740535650336" sigma-noise="0.3000860077708409" total="2.702851456684161">
        <stand>1.4252331589773101e-06 1.6538266864995742e-05 2.0950706086991655 3.980079451169754e-05 7.56915906685901e-24 0.0007322476844114922 0.001529522120612784 0.2095070608699167</stand>
        <channel-parameters>0.09205845812580664 1.6591993899582924 0.14393979044877836 7.67337964013629e-05 2.6606991147549555e-05 0.0011329129356157182 0.0003386052773075747</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="6.090738784384453" sigma-channel="3.4312905637536972" sigma-noise="0.2990159518136188" total="6.997161168070175">
        <stand>2.5459939940655577e-06 4.965617034946675e-09 0.0013191054632593591 1.195019434896846e-08 8.181419933600494e-21 4.308072636068561 4.305532179012973 0.0001319105463259359</stand>
        <channel-parameters>0.08986127804837762 0.0009776189233737336 4.193526125856634e-05 0.10650489030023035 0.10061569225920221 3.426982838564087 0.0008608808998154325</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="4.21074885694869" sigma-channel="3.3228766188272703" sigma-noise="0.34422809656423803" total="5.374979808586065">
        <stand>2.7249562997815426e-06 1.653711683645173e-05 4.189849840544269 3.9798026866808455e-05 7.253777439073218e-24 0.0032567733296569824 0.00228575709127282 0.41898498405442686</stand>
        <channel-parameters>0.09188934965130245 3.3184924456728493 0.1437640824941487 1.691726393551965e-05 9.483357585579189e-05 0.0016930991828625619 0.0015073493344110336</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="6.091470379400495" sigma-channel="3.5498748933762596" sigma-noise="0.3302689828720116" total="7.05809469635992">
        <stand>1.9232941231886146e-06 3.246734788510633e-09 0.0007676874745439703 7.81355296817043e-09 9.688523605579533e-21 4.3056497397247675 4.308989569107874 7.676874745439702e-05</stand>
        <channel-parameters>0.09034693765266816 0.0006271882818983281 2.738885495843892e-05 0.10104910915854132 0.10680865014682021 3.5456775985250815 0.00039047931296586053</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="4.211041184135347" sigma-channel="3.323030038441348" sigma-noise="0.3000860077708409" total="5.372657452595258">
        <stand>1.4252331589773118e-06 1.6538266864995752e-05 4.190141276380995 3.9800794511697534e-05 6.307632555715842e-24 0.0014580382010234583 0.0029952557332310883 0.41901412763809953</stand>
        <channel-parameters>0.0920584581258067 3.318633729433519 0.14393979044877833 7.673379640136295e-05 2.660699114754957e-05 0.002218577894313247 0.0006742246372269133</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="6.09036713547768" sigma-channel="3.431078574128004" sigma-noise="0.2990159518136188" total="6.996733706965406">
        <stand>2.5459939940655577e-06 4.965617034946602e-09 0.0012031490116289436 1.1950194348968317e-08 1.1410927802127005e-20 4.307813734358357 4.305265521768711 0.00012031490116289433</stand>
        <channel-parameters>0.08986127804837762 0.0009397014222135889 4.193526125856634e-05 0.10650489030023035 0.10061569225920221 3.4267705930711103 0.0008608291635621068</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="4.210748964293316" sigma-channel="3.3227228318959248" sigma-noise="0.34422809656423803" total="5.374884821125375">
        <stand>2.7249562997815426e-06 1.653711683645173e-05 4.189849928586158 3.9798026866808455e-05 3.784579533429505e-24 0.003284983586412761 0.002280131820336707 0.4189849928586158</stand>
        <channel-parameters>0.09188934965130245 3.318338451725626 0.1437640824941487 1.691726393551965e-05 9.483357585579189e-05 0.001688932448933713 0.0015204060342301966</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="6.091091615216063" sigma-channel="3.5496526513753035" sigma-noise="0.3302689828720116" total="7.057656028131327">
        <stand>1.9232941231886146e-06 3.2467347885106576e-09 0.000883578623725653 7.813552968168278e-09 9.473223081011098e-21 4.3053844774145755 4.308719157484164 8.83578623725653e-05</stand>
        <channel-parameters>0.09034693765266816 0.0006532540410052348 2.738885495843892e-05 0.10104910915854132 0.10680865014682021 3.5454550887182714 0.0003904552563307648</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="4.21104117659088" sigma-channel="3.322873634246928" sigma-noise="0.3000860077708409" total="5.372560710887978">
        <stand>1.4252331589773118e-06 1.653826686499575e-05 4.1901412370772 3.980079451169754e-05 6.728141392763565e-24 0.0014623429795564754 0.0030377814052274087 0.41901412370772</stand>
        <channel-parameters>0.0920584581258067 3.31847709642223 0.14393979044877833 7.673379640136295e-05 2.660699114754957e-05 0.0022500765455920405 0.0006762152488190708</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="0.2539588472049644" sigma-channel="0.20928062606505451" sigma-noise="0.2990159518136188" total="0.4446391975060904">
        <stand>3.9139229180161103e-07 4.882300140133666e-09 3.0503297675974672e-05 1.1749684910037822e-08 1.82842498708813e-21 0.2539588365692637 6.679933710274906e-05 3.050329767597888e-06</stand>
        <channel-parameters>0.08986127804837765 2.842748204158768e-05 4.123163958845027e-05 0.10644088563215688 0.1006761944551142 5.316884704623375e-05 0.11940673161290082</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="0.17965324841327307" sigma-channel="0.23392483238950137" sigma-noise="0.34422809656423803" total="0.4533090549924366">
        <stand>1.1344877916480759e-06 1.0657178508692677e-08 0.00011231593975381778 2.5647437870092475e-08 4.413660753652899e-21 1.7144619142922353e-05 0.17965321213158528 1.1231593975381778e-05</stand>
        <channel-parameters>0.09188934965130247 7.683638074711223e-05 9.264731606064903e-05 2.028830260617148e-08 0.14715657666083629 0.13307219206273777 0.08314982734103088</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="0.17537274065411013" sigma-channel="0.21465980542130852" sigma-noise="0.3302689828720116" total="0.43117517469743194">
        <stand>1.9714879126733953e-06 1.6530036326344503e-05 0.17450236351810325 3.978098699617894e-05 1.4430899621392945e-23 0.00010014536756871145 2.5566482738287216e-05 0.01745023635181032</stand>
        <channel-parameters>0.09034693765266817 0.13591002712518052 0.13944433311960355 5.897909609395279e-05 2.0415760951948043e-05 2.1037531807483876e-05 3.271155528603332e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="0.17967230655222785" sigma-channel="0.23409222098990204" sigma-noise="0.3000860077708409" total="0.4208716166833112">
        <stand>1.8975497419567385e-06 2.986423108360865e-09 3.139025633700387e-05 7.187090003514377e-09 4.001001414896734e-21 0.00011533924393634091 0.17967226675214548 3.1390256337003887e-06</stand>
        <channel-parameters>0.09205845812580668 5.95347654148872e-06 2.5992150200375542e-05 1.5688150409679148e-08 0.1473446622972038 0.13308276646130004 0.08308390498753822</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="0.2535872491242177" sigma-channel="0.20918097760847432" sigma-noise="0.2990159518136188" total="0.44438014554053773">
        <stand>3.9139229180161103e-07 4.882300140133666e-09 0.00013358518218331068 1.1749684910039352e-08 1.82842498708813e-21 0.2535872102686483 4.102375153006348e-05 1.3358518218330645e-05</stand>
        <channel-parameters>0.08986127804837765 5.0120438304625946e-05 4.123163958845027e-05 0.10644088563215688 0.1006761944551142 3.265280263200215e-05 0.1192319946923449</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="0.17943271848945053" sigma-channel="0.23379567600305007" sigma-noise="0.34422809656423803" total="0.4531550518823286">
        <stand>1.1344877916480759e-06 1.0657178508693711e-08 0.00011233476039137722 2.5647437870089414e-08 4.413660753652899e-21 4.106995021888387e-05 0.17943267827014225 1.123347603913772e-05</stand>
        <channel-parameters>0.09188934965130247 0.00010137357241735528 9.264731606064903e-05 2.028830260617148e-08 0.14715657666083629 0.13290883887790972 0.08304775235878646</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="0.17537267861185102" sigma-channel="0.21453875061062488" sigma-noise="0.3302689828720116" total="0.43111489531721886">
        <stand>1.9714879126733953e-06 1.6530036326344503e-05 0.17450229994172922 3.978098699617894e-05 1.9209807342424878e-23 9.650425306029662e-05 4.493290744924496e-05 0.017450229994172922</stand>
        <channel-parameters>0.09034693765266817 0.13571874621824662 0.13944433311960355 5.897909609395279e-05 2.0415760951948043e-05 3.69733091306539e-05 3.152405965179085e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="0.17943865947274473" sigma-channel="0.23395552935481195" sigma-noise="0.3000860077708409" total="0.42069589288333575">
        <stand>1.8975497419567385e-06 2.9864231083613826e-09 3.1304972785309164e-05 7.187090003514377e-09 8.59407927235666e-21 0.00014845337307165638 0.17943859529535328 3.1304972785309173e-06</stand>
        <channel-parameters>0.09205845812580668 4.398429632414183e-05 2.5992150200375542e-05 1.5688150409679148e-08 0.1473446622972038 0.132909686639494 0.08297585843420607</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="1.015277940210159" sigma-channel="0.5073634162309619" sigma-noise="0.2990159518136188" total="1.1737195028821579">
        <stand>3.913922918016111e-07 4.882300140134401e-09 0.00012412148160683732 1.1749684910035626e-08 1.105861148148719e-20 1.0152779068261315 0.00022853397005196785 1.2412148160682047e-05</stand>
        <channel-parameters>0.08986127804837765 0.00014624936256094016 4.1231639588450275e-05 0.10644088563215684 0.1006761944551142 0.0001819013215635876 0.47736482107076944</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="0.718282197255131" sigma-channel="0.6509146266091539" sigma-noise="0.34422809656423803" total="1.0286457837815852">
        <stand>1.1344877916480759e-06 1.065717850869386e-08 0.00044929199019556095 2.5647437870092805e-08 8.46848729969174e-21 0.00010446647318563172 0.7182820477341764 4.4929199019556094e-05</stand>
        <channel-parameters>0.09188934965130247 0.00034415131049381345 9.264731606064903e-05 2.0288302606171482e-08 0.14715657666083629 0.5320437384737089 0.33244619689075683</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="0.7014908486318314" sigma-channel="0.5681901172905588" sigma-noise="0.3302689828720116" total="0.9612528393446643">
        <stand>1.971487912673395e-06 1.65300363263445e-05 0.6980093587070955 3.978098699617894e-05 1.5084878469009874e-22 0.0003951197985122282 0.00013131556801958548 0.06980093587070954</stand>
        <channel-parameters>0.09034693765266819 0.5433531871403213 0.13944433311960355 5.897909609395279e-05 2.0415760951948043e-05 0.00010805379321469055 0.00012906497769276973</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="0.7183387526601465" sigma-channel="0.6508644310465861" sigma-noise="0.3000860077708409" total="1.014734784677638">
        <stand>1.8975497419567383e-06 2.9864231083601307e-09 0.00012543309900566742 7.187090003515692e-09 6.81784994466708e-21 0.0005110281694483368 0.7183385598233938 1.254330990056674e-05</stand>
        <channel-parameters>0.09205845812580668 8.086013583993451e-05 2.599215020037554e-05 1.5688150409679144e-08 0.14734466229720378 0.5320714461124912 0.33217355012015465</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="1.0149063421097593" sigma-channel="0.5071990141135685" sigma-noise="0.2990159518136188" total="1.1733270058305962">
        <stand>3.913922918016111e-07 4.882300140133884e-09 0.00028820605642250664 1.174968491004022e-08 7.31369994835252e-21 1.014906280525516 0.00020275838447928227 2.8820605642248983e-05</stand>
        <channel-parameters>0.08986127804837765 0.0001679423188239131 4.1231639588450275e-05 0.10644088563215684 0.1006761944551142 0.00016138527714935598 0.4771900841502135</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="0.7180616673308439" sigma-channel="0.650728987191136" sigma-noise="0.34422809656423803" total="1.028374326461426">
        <stand>1.1344877916480759e-06 1.065717850869386e-08 0.00044931081038521924 2.5647437870089745e-08 8.46848729969174e-21 0.00012839180426159317 0.7180615138727335 4.493108103852192e-05</stand>
        <channel-parameters>0.09188934965130247 0.00036868850216405653 9.264731606064903e-05 2.0288302606171482e-08 0.14715657666083629 0.5318803852888809 0.3323441219085124</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="0.701490786591091" sigma-channel="0.5680072034638947" sigma-noise="0.3302689828720116" total="0.9611446862498771">
        <stand>1.971487912673395e-06 1.65300363263445e-05 0.6980092951322344 3.978098699617894e-05 1.070633020325046e-22 0.00039147868400380445 0.0001506819927305432 0.06980092951322343</stand>
        <channel-parameters>0.09034693765266819 0.5431619062333873 0.13944433311960355 5.897909609395279e-05 2.0415760951948043e-05 0.00012398957053786058 0.00012787748205852744</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="0.7181051055797104" sigma-channel="0.650667806758884" sigma-noise="0.3000860077708409" total="1.0144432707016715">
        <stand>1.8975497419567383e-06 2.986423108360648e-09 0.00012534781748358497 7.187090003515692e-09 1.1410927802127005e-20 0.0005441422985836523 0.7181048883666014 1.2534781748358492e-05</stand>
        <channel-parameters>0.09205845812580668 0.00011889095562258761 2.599215020037554e-05 1.5688150409679144e-08 0.14734466229720378 0.531898366290685 0.33206550356682246</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="3.0454622133787863" sigma-channel="1.442197975185242" sigma-noise="0.2990159518136188" total="3.382925602520019">
        <stand>3.9139229180161076e-07 4.882300140134454e-09 0.0005364656819116823 1.1749684910034025e-08 1.2720392320693615e-22 3.045462094177779 0.0006598263245832179 5.3646568191168704e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004604410439458228 4.123163958845028e-05 0.10644088563215691 0.10067619445511423 0.0005251879202765311 1.4319197262917525</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="2.15462606157224" sigma-channel="1.8898925688949415" sigma-noise="0.34422809656423803" total="2.886624390119861">
        <stand>1.1344877916480757e-06 1.0657178508693187e-08 0.0013478947926874724 2.564743787009189e-08 1.3994534096948215e-20 0.00033732475063285645 2.154625609341087 0.00013478947926874723</stand>
        <channel-parameters>0.09188934965130242 0.0010569911231516833 9.264731606064898e-05 2.0288302606171482e-08 0.14715657666083629 1.595967862236299 0.9972365156900258</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="2.1044724801290724" sigma-channel="1.6383156507740808" sigma-noise="0.3302689828720116" total="2.6873704977615613">
        <stand>1.9714879126733945e-06 1.6530036326344503e-05 2.0940280125399693 3.978098699617894e-05 4.0027184926480116e-23 0.0011817182810282504 0.000413313128769714 0.2094028012539969</stand>
        <channel-parameters>0.09034693765266821 1.6298682805140294 0.13944433311960355 5.8979096093952815e-05 2.0415760951948033e-05 0.00034009715696724154 0.0003860074374440517</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="2.1547826103791388" sigma-channel="1.8895425543099618" sigma-noise="0.3000860077708409" total="2.8815812975865165">
        <stand>1.897549741956737e-06 2.9864231083610422e-09 0.0003762140068348479 7.1870900035155886e-09 1.3133331998674478e-20 0.0015661986374803257 2.154782008013389 3.762140068348478e-05</stand>
        <channel-parameters>0.09205845812580664 0.00028061122730245664 2.5992150200375525e-05 1.5688150409679134e-08 0.14734466229720372 1.5960412585156676 0.9964126038071316</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="3.0450906152704333" sigma-channel="1.4420244834929403" sigma-noise="0.2990159518136188" total="3.382517110916093">
        <stand>3.9139229180161076e-07 4.882300140134346e-09 0.0007005169321763499 1.1749684910033954e-08 2.7995375826452143e-21 3.0450904678771638 0.0006340507390105324 7.005169321763547e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004821340002087996 4.123163958845028e-05 0.10644088563215691 0.10067619445511423 0.0005046718758622995 1.4317449893711962</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="2.1544055316479223" sigma-channel="1.889700773370092" sigma-noise="0.34422809656423803" total="2.886334213173334">
        <stand>1.1344877916480757e-06 1.065717850869333e-08 0.001347913609054868 2.5647437870092068e-08 1.3563933047811348e-20 0.0003612500817088181 2.1544050754796435 0.0001347913609054868</stand>
        <channel-parameters>0.09188934965130242 0.0010815283148219266 9.264731606064898e-05 2.0288302606171482e-08 0.14715657666083629 1.595804509051471 0.9971344407077813</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="2.1044724181013077" sigma-channel="1.6381253593580523" sigma-noise="0.3302689828720116" total="2.687254445073713">
        <stand>1.9714879126733945e-06 1.6530036326344503e-05 2.09402794897802 3.978098699617895e-05 2.5072839408970472e-23 0.0011780771665199311 0.0004326795534806718 0.2094027948978019</stand>
        <channel-parameters>0.09034693765266821 1.6296769996070959 0.13944433311960355 5.8979096093952815e-05 2.0415760951948033e-05 0.0003560329342904117 0.0003848199418098709</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="2.154548963298649" sigma-channel="1.8893393887813477" sigma-noise="0.3000860077708409" total="2.881273359699111">
        <stand>1.897549741956737e-06 2.9864231083611754e-09 0.00037612874263290926 7.187090003515688e-09 1.3563933047811348e-20 0.0015993127666156415 2.1545483365565965 3.761287426329092e-05</stand>
        <channel-parameters>0.09205845812580664 0.00031864204708510974 2.5992150200375525e-05 1.5688150409679134e-08 0.14734466229720372 1.5958681786938615 0.9963045572537995</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="6.090738625998374" sigma-channel="2.868905428650442" sigma-noise="0.2990159518136188" total="6.739222945429802">
        <stand>3.9139229180161103e-07 4.882300140134296e-09 0.0011550132341309662 1.1749684910034025e-08 2.3291984484073364e-21 6.09073837520525 0.0013067648563800931 0.00011550132341309762</stand>
        <channel-parameters>0.08986127804837762 0.0009317285660232537 4.123163958845028e-05 0.1064408856321568 0.10067619445511417 0.0010401178183459465 2.8637520841232265</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="4.309141858131911" sigma-channel="3.767725387131745" sigma-noise="0.34422809656423803" total="5.734365800051984">
        <stand>1.1344877916480759e-06 1.0657178508693213e-08 0.002695799000009858 2.564743787009223e-08 1.3779233572379782e-20 0.0006866121668036938 4.309140951751452 0.0002695799000009858</stand>
        <channel-parameters>0.09188934965130245 0.002126250842138489 9.264731606064903e-05 2.028830260617148e-08 0.14715657666083623 3.191854047880184 1.9944219938889298</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="4.208944928525013" sigma-channel="3.263873051272043" sigma-noise="0.3302689828720116" total="5.336399751445128">
        <stand>1.9714879126733953e-06 1.65300363263445e-05 4.188055993277172 3.978098699617895e-05 2.0184424178290695e-23 0.0023616160048026157 0.0008363094698949072 0.4188055993277172</stand>
        <channel-parameters>0.09034693765266816 3.259640920574593 0.13944433311960355 5.897909609395281e-05 2.0415760951948043e-05 0.0006881622025960684 0.0007714211270711142</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="4.309448397120363" sigma-channel="3.7669829914204347" sigma-noise="0.3000860077708409" total="5.731627862758882">
        <stand>1.8975497419567385e-06 2.9864231083612155e-09 0.0007523853523357889 7.1870900035132485e-09 1.2487430424969176e-20 0.00314895433952831 4.309447180298382 7.523853523357887e-05</stand>
        <channel-parameters>0.0920584581258067 0.0005802378644962397 2.599215020037555e-05 1.5688150409679148e-08 0.14734466229720383 3.1919959771204325 1.992771184337598</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="6.090367027866843" sigma-channel="2.868731005387107" sigma-noise="0.2990159518136188" total="6.73881285204122">
        <stand>3.9139229180161103e-07 4.882300140134151e-09 0.0013189519940450978 1.1749684910034885e-08 4.1840629286248416e-22 6.0903667489046365 0.0012809892708074075 0.00013189519940451076</stand>
        <channel-parameters>0.08986127804837762 0.000953421522285963 4.123163958845028e-05 0.1064408856321568 0.10067619445511417 0.001019601773931715 2.8635773472026713</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="4.308921328207581" sigma-channel="3.7675329825576123" sigma-noise="0.34422809656423803" total="5.734073662746746">
        <stand>1.1344877916480759e-06 1.065717850869302e-08 0.0026958178034748232 2.5647437870093e-08 1.2918031474106045e-20 0.0007105374978796552 4.308920417890008 0.00026958178034748234</stand>
        <channel-parameters>0.09188934965130245 0.0021507880338087313 9.264731606064903e-05 2.028830260617148e-08 0.14715657666083623 3.1916906946953554 1.9943199189066856</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="4.20894486654105" sigma-channel="3.2636820215243354" sigma-noise="0.3302689828720116" total="5.336282866214154">
        <stand>1.9714879126733953e-06 1.6530036326344503e-05 4.188055929758807 3.978098699617894e-05 2.1288259875540967e-23 0.0023579748902938014 0.0008556758946058652 0.4188055929758807</stand>
        <channel-parameters>0.09034693765266816 3.2594496396676598 0.13944433311960355 5.897909609395281e-05 2.0415760951948043e-05 0.0007040979799192386 0.0007702336314367276</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="4.309214750039878" sigma-channel="3.7667791786293723" sigma-noise="0.3000860077708409" total="5.731318238815295">
        <stand>1.8975497419567385e-06 2.986423108361061e-09 0.0007523001465997256 7.187090003515455e-09 1.420983462151665e-20 0.003182068468663624 4.30921350884159 7.523001465997255e-05</stand>
        <channel-parameters>0.0920584581258067 0.0006182686842788931 2.599215020037555e-05 1.5688150409679148e-08 0.14734466229720383 3.1918228972986267 1.992663137784265</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="0.17535172404712598" sigma-channel="0.2127399444576922" sigma-noise="0.2990159518136188" total="0.4067149499749988">
        <stand>1.4734197083354044e-06 1.6528060950793073e-05 0.1744814540649671 3.977623308108932e-05 9.313394680529877e-23 7.222118825016041e-05 6.679933710273351e-05 0.017448145406496706</stand>
        <channel-parameters>0.08986127804837765 0.13304215956423274 0.13958155636873862 5.557909527094511e-07 5.996773588334919e-05 5.316884704622139e-05 3.394371003994775e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="0.17965328070298817" sigma-channel="0.2341881127705687" sigma-noise="0.34422809656423803" total="0.4534449866242052">
        <stand>1.6787183763514508e-06 1.8957372570032736e-09 2.013888435040506e-05 4.562258526248211e-09 1.3599816468572752e-20 0.0001556460785155518 0.17965321213158528 2.0138884350405068e-06</stand>
        <channel-parameters>0.09188934965130247 1.4156872383085827e-06 1.64804379202495e-05 0.14757476830563868 9.35954393716389e-09 0.13307219206273777 0.08314985730142344</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="0.2539927886293862" sigma-channel="0.1914801357209049" sigma-noise="0.3302689828720116" total="0.4585352550227096">
        <stand>2.455347294396854e-07 6.403826679282452e-09 0.00014965717023616152 1.541137241473424e-08 4.343610989881365e-21 0.2539927428112566 2.5566482738271654e-05 1.4965717023616369e-05</stand>
        <channel-parameters>0.09034693765266817 5.92943714287726e-05 5.4021498989879584e-05 0.10100943939779139 0.10685058552948815 2.1037531807471075e-05 0.08295849492552226</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="0.17967229270867527" sigma-channel="0.23433473641106772" sigma-noise="0.3000860077708409" total="0.42100654806769655">
        <stand>2.3323146640357384e-06 8.590315064892632e-09 9.052094256607839e-05 2.0673349116902095e-08 4.001001414896734e-21 3.234062634368569e-05 0.17967226675214548 9.052094256607838e-06</stand>
        <channel-parameters>0.09205845812580668 7.446310187861861e-05 7.476527984601864e-05 0.14772962804218226 1.8270524716004202e-09 0.13308276646130004 0.0830838859904171</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="0.17535176717948514" sigma-channel="0.21262999484548173" sigma-noise="0.2990159518136188" total="0.4066574681472877">
        <stand>1.4734197083354044e-06 1.6528060950793073e-05 0.17448150253581976 3.977623308108932e-05 6.609873282343893e-23 7.770517897324358e-05 4.102375153004795e-05 0.01744815025358198</stand>
        <channel-parameters>0.08986127804837765 0.13286628067456657 0.13958155636873862 5.557909527094511e-07 5.996773588334919e-05 3.2652802631989794e-05 3.652733113747589e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="0.17943276150145376" sigma-channel="0.2340590967203771" sigma-noise="0.34422809656423803" total="0.4532910313714963">
        <stand>1.6787183763514508e-06 1.8957372570032736e-09 2.0244687458603103e-05 4.562258526245149e-09 1.1303277539842788e-20 0.0001716160751416392 0.17943267827014225 2.0244687458603105e-06</stand>
        <channel-parameters>0.09188934965130247 3.028494041910749e-05 1.64804379202495e-05 0.14757476830563868 9.35954393716389e-09 0.13290883887790972 0.08304778923667916</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="0.2536139685364264" sigma-channel="0.19142656801750335" sigma-noise="0.3302689828720116" total="0.45830314970232144">
        <stand>2.455347294396854e-07 6.403826679282711e-09 1.4450920899507052e-05 1.5411372414735767e-08 2.4946686757856155e-22 0.25361396414009096 4.493290744922942e-05 1.445092089950486e-06</stand>
        <channel-parameters>0.09034693765266817 4.593610424934342e-05 5.4021498989879584e-05 0.10100943939779139 0.10685058552948815 3.697330913064113e-05 0.08283478091249205</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="0.1794386281768703" sigma-channel="0.2341981801625643" sigma-noise="0.3000860077708409" total="0.4208308697485193">
        <stand>2.3323146640357384e-06 8.590315064892116e-09 9.049129373857667e-05 2.0673349116902095e-08 4.001001414896734e-21 5.936687929459565e-05 0.17943859529535328 9.049129373857667e-06</stand>
        <channel-parameters>0.09205845812580668 6.918071113427477e-05 7.476527984601864e-05 0.14772962804218226 1.8270524716004202e-09 0.132909686639494 0.08297583804366267</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="0.7014069391693779" sigma-channel="0.5572080884321846" sigma-noise="0.2990159518136188" total="0.94438503141897">
        <stand>1.4734197083354044e-06 1.6528060950793073e-05 0.6979258889667241 3.977623308108932e-05 1.7293425923587602e-22 0.00029711073908530593 0.0002285339700519057 0.06979258889667239</stand>
        <channel-parameters>0.08986127804837765 0.5319048199224319 0.13958155636873862 5.557909527094513e-07 5.996773588334919e-05 0.0001819013215635381 0.00013965027180607467</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="0.7182823432975607" sigma-channel="0.6510092684026868" sigma-noise="0.34422809656423803" total="1.028705776548122">
        <stand>1.6787183763514512e-06 1.8957372570032935e-09 8.071424332288967e-05 4.562258526248285e-09 1.0765026228421704e-20 0.0006465393090013383 0.7182820477341764 8.071424332288966e-06</stand>
        <channel-parameters>0.09188934965130247 4.896662872443266e-05 1.64804379202495e-05 0.1475747683056387 9.35954393716389e-09 0.5320437384737089 0.33244632710857736</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="1.0154028735145442" sigma-channel="0.3738626115889235" sigma-noise="0.3302689828720116" total="1.1313239363387468">
        <stand>2.455347294396854e-07 6.4038266792827404e-09 0.0003524645914859769 1.541137241473729e-08 8.188288244605607e-21 1.015402803238278 0.00013131556801952328 3.524645914859855e-05</stand>
        <channel-parameters>0.09034693765266819 0.0002171400849459551 5.4021498989879564e-05 0.10100943939779138 0.10685058552948813 0.00010805379321463936 0.3316484086825437</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="0.718338672065214" sigma-channel="0.65095171223288" sigma-noise="0.3000860077708409" total="1.0147907131537883">
        <stand>2.332314664035738e-06 8.590315064890806e-09 0.00036203929667026375 2.0673349116900166e-08 9.114388873397044e-21 0.00016990188480110768 0.7183385598233938 3.620392966702637e-05</stand>
        <channel-parameters>0.09205845812580668 0.0002899288213979587 7.476527984601865e-05 0.1477296280421823 1.82705247160042e-09 0.5320714461124912 0.33217347204153674</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="0.7014069823005792" sigma-channel="0.5570401931411769" sigma-noise="0.2990159518136188" total="0.9442860112454112">
        <stand>1.4734197083354044e-06 1.6528060950793073e-05 0.6979259374364234 3.977623308108932e-05 1.5225924141436297e-22 0.0003025947298083074 0.00020275838447922012 0.06979259374364234</stand>
        <channel-parameters>0.08986127804837765 0.5317289410327656 0.13958155636873862 5.557909527094513e-07 5.996773588334919e-05 0.00016138527714930652 0.0001422338929036193</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="0.7180618240958074" sigma-channel="0.6508236488667837" sigma-noise="0.34422809656423803" total="1.0284343380169252">
        <stand>1.6787183763514512e-06 1.8957372570027757e-09 8.082004391314279e-05 4.5622585262452235e-09 6.1719483709617775e-21 0.0006625093056274257 0.7180615138727335 8.082004391314282e-06</stand>
        <channel-parameters>0.09188934965130247 7.783588190523158e-05 1.64804379202495e-05 0.1475747683056387 9.35954393716389e-09 0.5318803852888809 0.3323442590438331</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="1.0150240534036523" sigma-channel="0.37375286836778254" sigma-noise="0.3302689828720116" total="1.1309476719320124">
        <stand>2.455347294396854e-07 6.4038266792824815e-09 0.0001883604058606412 1.5411372414732693e-08 5.5909453277741726e-21 1.0150240245671123 0.00015068199273048102 1.8836040586064996e-05</stand>
        <channel-parameters>0.09034693765266819 0.00020378181776650617 5.4021498989879564e-05 0.10100943939779138 0.10685058552948813 0.0001239895705378094 0.33152469466951345</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="0.7181050075327675" sigma-channel="0.6507551054500973" sigma-noise="0.3000860077708409" total="1.0144991972263184">
        <stand>2.332314664035738e-06 8.59031506489184e-09 0.0003620096485483567 2.0673349116897103e-08 9.114388873397044e-21 0.00019692813775201766 0.7181048883666014 3.620096485483567e-05</stand>
        <channel-parameters>0.09205845812580668 0.0002846464306536148 7.476527984601865e-05 0.1477296280421823 1.82705247160042e-09 0.531898366290685 0.33206542409478235</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="2.10422085678326" sigma-channel="1.6041514518117912" sigma-noise="0.2990159518136188" total="2.6627913613181486">
        <stand>1.4734197083354046e-06 1.6528060950793076e-05 2.0937777153747934 3.977623308108932e-05 1.4370889506105928e-22 0.0008968162079787886 0.0006598263245830315 0.20937777153747933</stand>
        <channel-parameters>0.0898612780483777 1.5955385808776292 0.1395815563687386 5.557909527094512e-07 5.9967735883349215e-05 0.0005251879202763826 0.0004215344365157152</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="2.154626510564324" sigma-channel="1.8899250975759865" sigma-noise="0.34422809656423803" total="2.8866460221056607">
        <stand>1.67871837635145e-06 1.8957372570037203e-09 0.00024224854130264122 4.562258526247195e-09 1.2487430424969176e-20 0.001955587923630102 2.154625609341087 2.4224854130264136e-05</stand>
        <channel-parameters>0.09188934965130242 0.00017576913935409688 1.648043792024951e-05 0.14757476830563876 9.359543937163889e-09 1.595967862236299 0.9972369132609875</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="3.0458297913848207" sigma-channel="1.009679597760088" sigma-noise="0.3302689828720116" total="3.2257727150665136">
        <stand>2.4553472943968533e-07 6.4038266792816535e-09 0.0008932729245656778 1.5411372414739344e-08 4.6676480912297234e-23 3.045829631043669 0.00041331312876952754 8.932729245655926e-05</stand>
        <channel-parameters>0.09034693765266821 0.0006380619876583578 5.402149898987955e-05 0.10100943939779145 0.1068505855294882 0.0003400971569670881 0.9948215120346006</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="2.1547823513126176" sigma-channel="1.889572666507748" sigma-noise="0.3000860077708409" total="2.8816008494587475">
        <stand>2.3323146640357384e-06 8.590315064891881e-09 0.0010860882388782098 2.067334911689881e-08 1.485573619522195e-20 0.0005367319073542331 2.154782008013389 0.00010860882388782099</stand>
        <channel-parameters>0.09205845812580664 0.0008645040734495324 7.476527984601867e-05 0.14772962804218231 1.8270524716004196e-09 1.5960412585156676 0.9964123681778556</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="2.1042208999045684" sigma-channel="1.6039765114338214" sigma-noise="0.2990159518136188" total="2.662686009326974">
        <stand>1.4734197083354046e-06 1.6528060950793073e-05 2.093777763834649 3.977623308108932e-05 3.138047196468631e-23 0.0009023001987019258 0.0006340507390103458 0.20937777638346483</stand>
        <channel-parameters>0.0898612780483777 1.595362701987964 0.1395815563687386 5.557909527094512e-07 5.9967735883349215e-05 0.0005046718758621512 0.00042411805761332066</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="2.154405991362555" sigma-channel="1.8897332980031394" sigma-noise="0.34422809656423803" total="2.886355850491227">
        <stand>1.67871837635145e-06 1.8957372570033336e-09 0.00024235432040545617 4.562258526247141e-09 1.3348632523242915e-20 0.00197155792025619 2.1544050754796435 2.423543204054563e-05</stand>
        <channel-parameters>0.09188934965130242 0.00020463839253489596 1.648043792024951e-05 0.14757476830563876 9.359543937163889e-09 1.595804509051471 0.9971348451962437</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="3.04545097128177" sigma-channel="1.0095577016397517" sigma-noise="0.3302689828720116" total="3.225376872935708">
        <stand>2.4553472943968533e-07 6.40382667928164e-09 0.0007292020674741763 1.5411372414739774e-08 3.175262228547355e-21 3.0454508523725035 0.00043267955348048534 7.292020674740914e-05</stand>
        <channel-parameters>0.09034693765266821 0.0006247037204789852 5.402149898987955e-05 0.10100943939779145 0.1068505855294882 0.0003560329342902582 0.9946977980215707</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="2.154548686780136" sigma-channel="1.8893694950550433" sigma-noise="0.3000860077708409" total="2.8812928946239396">
        <stand>2.3323146640357384e-06 8.590315064891777e-09 0.0010860585967776512 2.0673349116897814e-08 1.6147539342632557e-20 0.0005637581603051431 2.1545483365565965 0.00010860585967776514</stand>
        <channel-parameters>0.09205845812580664 0.0008592216827051886 7.476527984601867e-05 0.14772962804218231 1.8270524716004196e-09 1.5958681786938615 0.9963043202311013</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="4.20844173441993" sigma-channel="3.195304692116008" sigma-noise="0.2990159518136188" total="5.292481879695481">
        <stand>1.4734197083354046e-06 1.6528060950793073e-05 4.187555454996129 3.977623308108933e-05 2.0520831247928872e-22 0.001796374411319556 0.0013067648563797206 0.4187555454996128</stand>
        <channel-parameters>0.08986127804837762 3.1909892223104253 0.13958155636873862 5.557909527094513e-07 5.996773588334917e-05 0.00104011781834565 0.0008443606835803762</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="4.309142761504027" sigma-channel="3.7677415831235983" sigma-noise="0.34422809656423803" total="5.7343771203754565">
        <stand>1.6787183763514508e-06 1.8957372570032393e-09 0.00048455000842318683 4.562258526247486e-09 1.3779233572379782e-20 0.003919160845573247 4.309140951751452 4.845500084231871e-05</stand>
        <channel-parameters>0.09188934965130245 0.00036597290529859347 1.64804379202495e-05 0.14757476830563865 9.35954393716389e-09 3.191854047880184 1.9944227924896034</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="6.091470171007284" sigma-channel="1.997052285726374" sigma-noise="0.3302689828720116" total="6.418980002869907">
        <stand>2.4553472943968533e-07 6.403826679281896e-09 0.0017044541686881119 1.5411372414738484e-08 1.5735440682325787e-21 6.091469872751754 0.000836309469894534 0.00017044541686879423</stand>
        <channel-parameters>0.09034693765266816 0.001269444841727182 5.402149898987958e-05 0.10100943939779136 0.10685058552948813 0.0006881622025957613 1.9895811670626868</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="4.309447870293255" sigma-channel="3.76699817078911" sigma-noise="0.3000860077708409" total="5.731637442961951">
        <stand>2.332314664035738e-06 8.59031506489211e-09 0.0021721616465433095 2.0673349116897596e-08 1.2487430424969176e-20 0.0010869769411839209 4.309447180298382 0.0002172161646543309</stand>
        <channel-parameters>0.0920584581258067 0.0017263669515268924 7.476527984601865e-05 0.1477296280421823 1.82705247160042e-09 3.1919959771204325 1.992770712382334</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="4.2084417775078435" sigma-channel="3.1951290448464884" sigma-noise="0.2990159518136188" total="5.292375869808759">
        <stand>1.4734197083354046e-06 1.652806095079308e-05 4.187555503422756 3.977623308108933e-05 8.178896880578209e-23 0.001801858402041953 0.0012809892708070345 0.4187555503422755</stand>
        <channel-parameters>0.08986127804837762 3.1908133434207575 0.13958155636873862 5.557909527094513e-07 5.996773588334917e-05 0.001019601773931418 0.0008469443046776904</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="4.308922242302248" sigma-channel="3.7675491720038843" sigma-noise="0.34422809656423803" total="5.734084986825573">
        <stand>1.6787183763514508e-06 1.895737257003409e-09 0.00048465571499300785 4.5622585262458885e-09 1.3779233572379782e-20 0.0039351308421993365 4.308920417890008 4.846557149930081e-05</stand>
        <channel-parameters>0.09188934965130245 0.00039484215847939216 1.64804379202495e-05 0.14757476830563865 9.35954393716389e-09 3.1916906946953554 1.9943207244248593</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="6.091091350934393" sigma-channel="1.9969290316731991" sigma-noise="0.3302689828720116" total="6.418582164622834">
        <stand>2.4553472943968533e-07 6.4038266792817255e-09 0.0015404958153915967 1.541137241473877e-08 4.8568770679011986e-21 6.091091094080587 0.0008556758946054919 0.00015404958153914268</stand>
        <channel-parameters>0.09034693765266816 0.001256086574547477 5.402149898987958e-05 0.10100943939779136 0.10685058552948813 0.0007040979799189315 1.9894574530496563</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="4.309214205760781" sigma-channel="3.7667943496282352" sigma-noise="0.3000860077708409" total="5.731327800395084">
        <stand>2.332314664035738e-06 8.590315064891931e-09 0.002172132024768413 2.067334911689959e-08 1.420983462151665e-20 0.001114003194134831 4.30921350884159 0.00021721320247684124</stand>
        <channel-parameters>0.0920584581258067 0.0017210845607825483 7.476527984601865e-05 0.1477296280421823 1.82705247160042e-09 3.1918228972986267 1.9926626644355798</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="0.1998036734767565" sigma-channel="0.2153882028918981" sigma-noise="0.2990159518136188" total="0.41919461508804257">
        <stand>2.3413033263308734e-06 8.269982846944788e-06 0.08726268619041264 1.9902441446460333e-05 5.911793570441586e-21 0.1269487295416542 0.12694330769050677 0.008726268619041263</stand>
        <channel-parameters>0.08986127804837765 0.0665702903626331 0.06984104671177029 0.022089609449267442 0.12145415164987614 0.1010403636155512 0.05966101247529742</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="0.21839243600090774" sigma-channel="0.2147560553421968" sigma-noise="0.34422809656423803" total="0.4607693586522325">
        <stand>5.202319940127677e-07 1.1687230998446391e-05 0.12343645449620637 2.8126349827166483e-05 6.9970918364586715e-22 0.17973960748041454 6.925072968631472e-05 0.012343645449620634</stand>
        <channel-parameters>0.09188934965130247 0.09779067237696924 0.10160199374568434 0.07379933632071596 0.07364535047476194 5.1295194179730654e-05 0.08318982912975573</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="0.19983512238367704" sigma-channel="0.2136577573358054" sigma-noise="0.3302689828720116" total="0.4412043907931767">
        <stand>2.2229509083397593e-06 8.25952046164694e-06 0.08715197924132734 1.9877262795593154e-05 3.651138062473028e-21 0.12697186520458223 0.12704644408941265 0.008715197924132733</stand>
        <channel-parameters>0.09034693765266817 0.06791168532765054 0.06967578896523681 0.12198671956580687 0.022089620162978062 0.1045409192933747 0.04150711599840932</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="0.21836249796803886" sigma-channel="0.2149327062270772" sigma-noise="0.3000860077708409" total="0.42887044755354503">
        <stand>1.2251744925242811e-06 1.1697122595289541e-05 0.123540835929031 2.8150154825390345e-05 7.674811912167251e-22 0.17963076744334924 7.383993514001329e-05 0.012354083592903096</stand>
        <channel-parameters>0.09205845812580668 0.09787175224407377 0.10180518847372463 0.07381056287738477 0.0736911442189431 5.469304206704226e-05 0.0830647054181011</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="0.1996202058168038" sigma-channel="0.21526530446731074" sigma-noise="0.2990159518136188" total="0.4190440517615678">
        <stand>2.3413033263308734e-06 8.26998284694479e-06 0.0873447198068099 1.9902441446460326e-05 5.911793570441586e-21 0.12679143397228065 0.12675475254483745 0.00873447198068099</stand>
        <channel-parameters>0.08986127804837765 0.06647969330935934 0.06984104671177029 0.022089609449267442 0.12145415164987614 0.10089028338819125 0.05957238878752627</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="0.21816104336224343" sigma-channel="0.21465329344549328" sigma-noise="0.34422809656423803" total="0.4606118319063657">
        <stand>5.202319940127677e-07 1.1687230998446391e-05 0.12332030053459643 2.812634982716649e-05 6.9970918364586715e-22 0.1795390212828225 6.527306246137766e-05 0.012332030053459642</stand>
        <channel-parameters>0.09188934965130247 0.09764387788007234 0.10160199374568434 0.07379933632071596 0.07364535047476194 4.8348868363241555e-05 0.08309699008724344</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="0.19964291264079168" sigma-channel="0.21353712304045247" sigma-noise="0.3302689828720116" total="0.44105894904355497">
        <stand>2.2229509083397593e-06 8.25952046164694e-06 0.08723402429100027 1.987726279559315e-05 5.947676991202991e-21 0.1268036628509646 0.12685523419657563 0.008723402429100028</stand>
        <channel-parameters>0.09034693765266817 0.06781236071249719 0.06967578896523681 0.12198671956580687 0.022089620162978062 0.10438358110009868 0.041444648233467274</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="0.2181014597301124" sigma-channel="0.21482266109456657" sigma-noise="0.3000860077708409" total="0.4286824401768727">
        <stand>1.2251744925242811e-06 1.1697122595289541e-05 0.12342476402337989 2.8150154825390345e-05 3.825596666243202e-21 0.17939405204846479 0.000103910126183126 0.012342476402337986</stand>
        <channel-parameters>0.09205845812580668 0.09772285379471841 0.10180518847372463 0.07381056287738477 0.0736911442189431 7.696595198450709e-05 0.08295525059310227</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="0.7989394099772777" sigma-channel="0.5648692761544758" sigma-noise="0.2990159518136188" total="1.0231285449038778">
        <stand>2.3413033263308734e-06 8.26998284694479e-06 0.3491737961623809 1.9902441446460326e-05 9.867940709386561e-21 0.5075589748125564 0.5074903980435231 0.034917379616238094</stand>
        <channel-parameters>0.08986127804837765 0.26614526587062176 0.0698410467117703 0.02208960944926744 0.12145415164987614 0.4039363341211648 0.23851111436953296</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="0.873222645567734" sigma-channel="0.5413952135145126" sigma-noise="0.34422809656423803" total="1.0835679712934374">
        <stand>5.202319940127677e-07 1.1687230998446391e-05 0.4935715856602713 2.8126349827166483e-05 1.7942411228764586e-21 0.71865755062527 0.00027103641790785323 0.04935715856602712</stand>
        <channel-parameters>0.09188934965130247 0.39094249776253165 0.10160199374568434 0.07379933632071595 0.07364535047476192 0.0002007612879941889 0.33262005795525446</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="0.7990520895136046" sigma-channel="0.5516293221243705" sigma-noise="0.3302689828720116" total="1.0256006785444145">
        <stand>2.2229509083397593e-06 8.25952046164694e-06 0.34873098551608933 1.9877262795593154e-05 8.253186775123306e-22 0.5076351572879024 0.5078989615183951 0.03487309855160893</stand>
        <channel-parameters>0.09034693765266819 0.2714977543878721 0.06967578896523681 0.12198671956580687 0.022089620162978062 0.4179276698835847 0.1659347623462242</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="0.8730584205656234" sigma-channel="0.5413793548278528" sigma-noise="0.3000860077708409" total="1.0702215768775194">
        <stand>1.2251744925242811e-06 1.1697122595289541e-05 0.4939892344764843 2.8150154825390345e-05 3.0699247648669003e-21 0.7181679966810702 0.00034046502712472226 0.04939892344764842</stand>
        <channel-parameters>0.09205845812580668 0.3912636613022621 0.10180518847372463 0.07381056287738479 0.07369114421894309 0.0002521815331443663 0.33209463943490614</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="0.7987559414363254" sigma-channel="0.564681850773417" sigma-noise="0.2990159518136188" total="1.0228818045168888">
        <stand>2.3413033263308734e-06 8.269982846944788e-06 0.34925582782650927 1.9902441446460323e-05 6.817849944667079e-22 0.5074016792431831 0.5073018428978538 0.03492558278265092</stand>
        <channel-parameters>0.08986127804837765 0.26605466881734796 0.0698410467117703 0.02208960944926744 0.12145415164987614 0.40378625389380496 0.2384224906817618</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="0.8729912545048678" sigma-channel="0.5412321771105724" sigma-noise="0.34422809656423803" total="1.0833000426687296">
        <stand>5.202319940127677e-07 1.1687230998446391e-05 0.49345543446293993 2.812634982716649e-05 7.391914592043397e-21 0.7184569644276783 0.00026705875068291625 0.04934554344629399</stand>
        <channel-parameters>0.09188934965130247 0.3907957032656347 0.10160199374568434 0.07379933632071595 0.07364535047476192 0.0001978149621776999 0.3325272189127421</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="0.7988598788891907" sigma-channel="0.5514424463295352" sigma-noise="0.3302689828720116" total="1.0253504175451766">
        <stand>2.2229509083397593e-06 8.25952046164694e-06 0.3488130286132212 1.9877262795593154e-05 5.418396534972258e-21 0.5074669549342847 0.5077077516255579 0.03488130286132211</stand>
        <channel-parameters>0.09034693765266819 0.27139842977271883 0.06967578896523681 0.12198671956580687 0.022089620162978062 0.41777033169030864 0.16587229458128216</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="0.8727973839024056" sigma-channel="0.5412046155461407" sigma-noise="0.3000860077708409" total="1.0699202406231831">
        <stand>1.2251744925242811e-06 1.1697122595289541e-05 0.49387316533315917 2.8150154825390345e-05 3.0699247648669003e-21 0.7179312812861858 0.0003705352181678349 0.04938731653331589</stand>
        <channel-parameters>0.09205845812580668 0.39111476285290675 0.10180518847372463 0.07381056287738479 0.07369114421894309 0.0002744544430618311 0.3319851846099074</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="2.3966347503350534" sigma-channel="1.6265071264187805" sigma-noise="0.2990159518136188" total="2.911836894168979">
        <stand>2.3413033263308726e-06 8.269982846944788e-06 1.04760342848133 1.9902441446460326e-05 8.181419933600494e-21 1.5225196288682963 1.5222826389849 0.10476034284813303</stand>
        <channel-parameters>0.0898612780483777 0.7983452005585913 0.06984104671177029 0.02208960944926745 0.12145415164987607 1.2116589221361347 0.7154447194208275</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="2.6194365373619783" sigma-channel="1.5493084368073335" sigma-noise="0.34422809656423803" total="3.062727116165189">
        <stand>5.202319940127678e-07 1.168723099844639e-05 1.4805985939886919 2.8126349827166497e-05 6.99516450428887e-22 2.1557720656782178 0.0008091315864986229 0.14805985939886912</stand>
        <channel-parameters>0.09188934965130242 1.1726806987906981 0.1016019937456843 0.07379933632071593 0.07364535047476192 0.0005993375381660776 0.9977673348232506</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="2.396964046328465" sigma-channel="1.5845970231311586" sigma-noise="0.3302689828720116" total="2.892310834982086">
        <stand>2.2229509083397597e-06 8.25952046164694e-06 1.04627500797662 1.987726279559315e-05 1.0119124654716402e-20 1.5227372695100894 1.5235056746623488 0.10462750079766198</stand>
        <channel-parameters>0.09034693765266821 0.8143939385484631 0.06967578896523681 0.12198671956580687 0.022089620162978066 1.2536256714574785 0.49774181927373057</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="2.6189142159579517" sigma-channel="1.549037557015301" sigma-noise="0.3000860077708409" total="3.057495811223693">
        <stand>1.225174492524281e-06 1.169712259528954e-05 1.4818516224996694 2.815015482539034e-05 5.439281807212295e-22 2.1542672746483262 0.0010514652724172796 0.14818516224996695</stand>
        <channel-parameters>0.09205845812580664 1.1736420854574305 0.1018051884737247 0.07381056287738477 0.07369114421894309 0.0007788175093505637 0.9961744634797196</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="2.3964512744372026" sigma-channel="1.6263118743463412" sigma-noise="0.2990159518136188" total="2.9115768172642476">
        <stand>2.3413033263308726e-06 8.26998284694479e-06 1.0476854434853407 1.9902441446460326e-05 9.79617386786375e-21 1.5223623332989222 1.5220940838392307 0.104768544348534</stand>
        <channel-parameters>0.0898612780483777 0.7982546035053176 0.06984104671177029 0.02208960944926745 0.12145415164987607 1.2115088419087745 0.7153560957330566</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="2.6192051597660493" sigma-channel="1.5491375372550562" sigma-noise="0.34422809656423803" total="3.0624427767293865">
        <stand>5.202319940127678e-07 1.1687230998446391e-05 1.480482466380942 2.812634982716649e-05 1.6799328040056526e-22 2.155571479480627 0.0008051539192736858 0.14804824663809416</stand>
        <channel-parameters>0.09188934965130242 1.1725339042938012 0.1016019937456843 0.07379933632071593 0.07364535047476192 0.0005963912123495887 0.9976744957807389</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="2.396771828356357" sigma-channel="1.5844018787781269" sigma-noise="0.3302689828720116" total="2.8920446247811675">
        <stand>2.2229509083397597e-06 8.259520461646938e-06 1.046357034411312 1.987726279559315e-05 9.79617386786375e-21 1.5225690671564724 1.5233144647695112 0.10463570344113118</stand>
        <channel-parameters>0.09034693765266821 0.8142946139333097 0.06967578896523681 0.12198671956580687 0.022089620162978066 1.2534683332642023 0.4976793515087886</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="2.6186531927662124" sigma-channel="1.5488543647508648" sigma-noise="0.3000860077708409" total="3.0571794188847217">
        <stand>1.225174492524281e-06 1.1697122595289541e-05 1.4817355769292613 2.8150154825390335e-05 2.3443367665410546e-22 2.1540305592534414 0.001081535463460392 0.1481735576929261</stand>
        <channel-parameters>0.09205845812580664 1.1734931870080758 0.1018051884737247 0.07381056287738477 0.07369114421894309 0.0008010904192680284 0.9960650086547209</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="4.793177772373625" sigma-channel="3.239890574060013" sigma-noise="0.2990159518136188" total="5.79317310538003">
        <stand>2.3413033263308743e-06 8.26998284694479e-06 2.0952478925836115 1.9902441446460323e-05 9.688523605579533e-21 3.044960609951905 3.0444710003969657 0.20952478925836115</stand>
        <channel-parameters>0.08986127804837762 1.5966451025905466 0.06984104671177029 0.02208960944926744 0.12145415164987614 2.423242804158589 1.4308451269977696</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="5.238757362906608" sigma-channel="3.0841509677034966" sigma-noise="0.34422809656423803" total="6.088929206474555">
        <stand>5.202319940127679e-07 1.1687230998446393e-05 2.9611390843590137 2.812634982716649e-05 1.3460487873897607e-21 4.311443838257641 0.001616274339384777 0.2961139084359014</stand>
        <channel-parameters>0.09188934965130245 2.3452880003329466 0.10160199374568431 0.07379933632071593 0.0736453504747619 0.001197201913423911 1.9954882501252456</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="4.793831993208722" sigma-channel="3.155632183000788" sigma-noise="0.3302689828720116" total="5.748731795322264">
        <stand>2.222950908339759e-06 8.25952046164694e-06 2.0925910572934505 1.987726279559315e-05 8.181419933600494e-21 3.0453904378433707 3.0469157443782784 0.20925910572934506</stand>
        <channel-parameters>0.09034693765266816 1.628738214789349 0.06967578896523681 0.1219867195658069 0.022089620162978055 2.5071726738183187 0.9954524046649902</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="5.237697897143746" sigma-channel="3.083561180880067" sigma-noise="0.3000860077708409" total="6.08538252125816">
        <stand>1.2251744925242814e-06 1.1697122595289543e-05 2.963645182427766 2.815015482539035e-05 9.20914353134513e-23 4.308416191599209 0.002117965640356115 0.29636451824277654</stand>
        <channel-parameters>0.0920584581258067 2.3472097216901844 0.10180518847372459 0.07381056287738476 0.07369114421894307 0.0015687714736598594 1.9922941995469394</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="4.792994271645533" sigma-channel="3.2396945369248282" sigma-noise="0.2990159518136188" total="5.792911644419106">
        <stand>2.3413033263308743e-06 8.269982846944788e-06 2.0953298513497294 1.9902441446460323e-05 1.0119124654716402e-20 3.0448033143825324 3.0442824452512958 0.20953298513497293</stand>
        <channel-parameters>0.08986127804837762 1.5965545055372719 0.06984104671177029 0.02208960944926744 0.12145415164987614 2.423092723931229 1.4307565033099987</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="5.238526030770115" sigma-channel="3.083979271254424" sigma-noise="0.34422809656423803" total="6.088643207073913">
        <stand>5.202319940127679e-07 1.1687230998446391e-05 2.961023036380254 2.8126349827166494e-05 7.800438927235258e-22 4.311243252060048 0.00161229667215984 0.29610230363802537</stand>
        <channel-parameters>0.09188934965130245 2.3451412058360503 0.10160199374568431 0.07379933632071593 0.0736453504747619 0.0011942555876074219 1.9953954110827334</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="4.793639750437753" sigma-channel="3.155436205964142" sigma-noise="0.3302689828720116" total="5.748463908552755">
        <stand>2.222950908339759e-06 8.25952046164694e-06 2.092673027482412 1.987726279559315e-05 1.1410927802127005e-20 3.0452222354897525 3.04672453448544 0.20926730274824118</stand>
        <channel-parameters>0.09034693765266816 1.6286388901741966 0.06967578896523681 0.1219867195658069 0.022089620162978055 2.5070153356250424 0.995389936900048</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="5.237436919427095" sigma-channel="3.08337713174341" sigma-noise="0.3000860077708409" total="6.08506463676402">
        <stand>1.2251744925242814e-06 1.1697122595289541e-05 2.9635292164300946 2.815015482539035e-05 5.76517615592428e-22 4.308179476204325 0.0021480358313992276 0.29635292164300936</stand>
        <channel-parameters>0.0920584581258067 2.3470608232408288 0.10180518847372459 0.07381056287738476 0.07369114421894307 0.0015910443835773246 1.9921847447219412</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="0.23681986873600214" sigma-channel="0.21539636757252206" sigma-noise="0.2990159518136188" total="0.4380522626703105">
        <stand>8.678836179954707e-07 8.258078103848284e-06 0.08723584355270238 1.9873791634628995e-05 7.293305269755704e-21 0.17962708357232968 0.1270101070276095 0.008723584355270233</stand>
        <channel-parameters>0.08986127804837765 0.06648127912099082 0.06974050965696835 0.022090165240220144 0.12151411938575946 0.1010935324625974 0.05969495618533737</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="0.21835671822875424" sigma-channel="0.2385856735353993" sigma-noise="0.34422809656423803" total="0.4723301414013403">
        <stand>2.198950370364218e-06 1.1689126735703398e-05 0.12339856088822798 2.813091208569274e-05 3.0949450406712398e-21 0.00012218147404025704 0.17972246286127155 0.012339856088822794</stand>
        <channel-parameters>0.09188934965130247 0.09780000844513459 0.10161847418360459 0.0737754319849227 0.07364534111521799 0.13312348725691747 3.997182833229719e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="0.23676647968491965" sigma-channel="0.21762613984374152" sigma-noise="0.3302689828720116" total="0.46097408136791196">
        <stand>2.468485637779445e-06 8.265924288326225e-06 0.08720264349619623 1.9892674168007883e-05 6.342394619578454e-21 0.17952917734549803 0.12707201057215095 0.008720264349619623</stand>
        <channel-parameters>0.09034693765266817 0.06796527477589108 0.06972981046422666 0.020977280168015516 0.12894020569246623 0.10456195682518216 0.041451378927112946</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="0.21837253495703637" sigma-channel="0.2387685602528427" sigma-noise="0.3000860077708409" total="0.4413032987057978">
        <stand>1.1071401715114568e-06 1.1688532280224655e-05 0.12339222170401973 2.812948147627345e-05 1.51607452716939e-21 5.868888532888016e-05 0.17974610668728555 0.012339222170401969</stand>
        <channel-parameters>0.09205845812580668 0.09780894620735844 0.10173042319387861 0.07391906516479754 0.07369114604599555 0.1331374595033671 1.9180572315985828e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="0.2364653650208789" sigma-channel="0.21526039163308844" sigma-noise="0.2990159518136188" total="0.4377938378957526">
        <stand>8.678836179954707e-07 8.258078103848284e-06 0.08711978120181062 1.9873791634628995e-05 2.7002274122957775e-21 0.17936818186212536 0.12679577629636757 0.00871197812018106</stand>
        <channel-parameters>0.08986127804837765 0.0663771774458161 0.06974050965696835 0.022090165240220144 0.12151411938575946 0.10092293619082329 0.05960891611866376</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="0.21817193448028066" sigma-channel="0.23843810226905252" sigma-noise="0.34422809656423803" total="0.4721702066763355">
        <stand>2.198950370364218e-06 1.1689126735703398e-05 0.12339847276593227 2.813091208569274e-05 7.688022898131167e-21 0.00015039173079603533 0.1794979513326036 0.012339847276593225</stand>
        <channel-parameters>0.09188934965130247 0.09766624243956444 0.10161847418360459 0.0737754319849227 0.07364534111521799 0.13295718774627294 4.920085056426308e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="0.23651637266976513" sigma-channel="0.21751495704050094" sigma-noise="0.3302689828720116" total="0.4607931771679213">
        <stand>2.468485637779445e-06 8.265924288326225e-06 0.08731864048500063 1.9892674168007883e-05 1.749316762118527e-21 0.17926391503530795 0.12690016710402488 0.008731864048500062</stand>
        <channel-parameters>0.09034693765266817 0.06786400173993479 0.06972981046422666 0.020977280168015516 0.12894020569246623 0.10442055440922934 0.04139013267902478</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="0.21820500163079068" sigma-channel="0.23861614656093091" sigma-noise="0.3000860077708409" total="0.44113796050229254">
        <stand>1.1071401715114568e-06 1.1688532280224655e-05 0.12339226104371047 2.8129481476273447e-05 6.1091523846293166e-21 6.299366386189738e-05 0.17954250542153638 0.012339226104371045</stand>
        <channel-parameters>0.09205845812580668 0.0976420160184209 0.10173042319387861 0.07391906516479754 0.07369114604599555 0.13298665259147854 2.058745056037847e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="0.9467477133998817" sigma-channel="0.5648816889240652" sigma-noise="0.2990159518136188" total="1.142292911099694">
        <stand>8.678836179954707e-07 8.258078103848284e-06 0.34876927930342255 1.9873791634628988e-05 1.6147539342632556e-21 0.7181199817240121 0.5077189320135751 0.03487692793034226</stand>
        <channel-parameters>0.08986127804837765 0.2657689639712012 0.06974050965696835 0.022090165240220144 0.12151411938575946 0.4041182354427284 0.2386507646413391</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="0.8731496526526765" sigma-channel="0.6824962813880383" sigma-noise="0.34422809656423803" total="1.1604673508980028">
        <stand>2.198950370364219e-06 1.1689126735703398e-05 0.49359411136841974 2.8130912085692736e-05 5.490163376495069e-21 0.0005310412812946954 0.7185530841520842 0.04935941113684197</stand>
        <channel-parameters>0.09188934965130247 0.39099938477218316 0.10161847418360459 0.07377543198492273 0.07364534111521799 0.5322444997617031 0.00017373084667713759</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="0.9466906541339491" sigma-channel="0.5532912443511427" sigma-noise="0.3302689828720116" total="1.1451777140459527">
        <stand>2.468485637779445e-06 8.265924288326225e-06 0.3489845708482629 1.9892674168007886e-05 2.1888886664457466e-21 0.7177188159167072 0.5080302770864146 0.03489845708482629</stand>
        <channel-parameters>0.09034693765266819 0.27170918954962986 0.06972981046422666 0.020977280168015516 0.12894020569246623 0.4180357236767995 0.16571364633631952</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="0.8732388030770779" sigma-channel="0.6826099014217157" sigma-noise="0.3000860077708409" total="1.1482830212009116">
        <stand>1.1071401715114568e-06 1.1688532280224655e-05 0.4935689458260829 2.8129481476273447e-05 8.360837037407523e-21 0.0002412127091150464 0.7186790248505184 0.0493568945826083</stand>
        <channel-parameters>0.09205845812580668 0.39098538954602746 0.10173042319387861 0.07391906516479754 0.07369114604599555 0.5323236276456357 7.883260663053225e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="0.9463932107104314" sigma-channel="0.564674319100912" sigma-noise="0.2990159518136188" total="1.1418965519563853">
        <stand>8.678836179954707e-07 8.258078103848284e-06 0.3486532197146293 1.987379163462899e-05 1.6147539342632556e-21 0.717861080013808 0.5075046012823332 0.03486532197146293</stand>
        <channel-parameters>0.08986127804837765 0.2656648622960265 0.06974050965696835 0.022090165240220144 0.12151411938575946 0.40394763917095433 0.2385647245746654</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="0.8729648688959516" sigma-channel="0.6822899633570821" sigma-noise="0.34422809656423803" total="1.1602069810549205">
        <stand>2.198950370364219e-06 1.1689126735703398e-05 0.49359402324822116 2.813091208569274e-05 3.1936244477651055e-21 0.0005592515380504739 0.7183285726234163 0.04935940232482212</stand>
        <channel-parameters>0.09188934965130247 0.39086561876661297 0.10161847418360459 0.07377543198492273 0.07364534111521799 0.5320782002510586 0.00018295986890910353</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="0.9464405460630343" sigma-channel="0.5531163351843885" sigma-noise="0.3302689828720116" total="1.1448864522419753">
        <stand>2.468485637779445e-06 8.265924288326225e-06 0.34910056507652437 1.9892674168007883e-05 6.997267048474108e-21 0.717453553606517 0.5078584336182886 0.034910056507652436</stand>
        <channel-parameters>0.09034693765266819 0.27160791651367366 0.06972981046422666 0.020977280168015516 0.12894020569246623 0.41789432126084664 0.16565240008823132</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="0.8730712697432437" sigma-channel="0.6823966864342568" sigma-noise="0.3000860077708409" total="1.14802887235791">
        <stand>1.1071401715114568e-06 1.1688532280224655e-05 0.4935689851648375 2.8129481476273447e-05 3.7677591799475966e-21 0.00024551748764806364 0.7184754235847693 0.04935689851648375</stand>
        <channel-parameters>0.09205845812580668 0.3908184593570899 0.10173042319387861 0.07391906516479754 0.07369114604599555 0.5321728207337469 8.023948487492494e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="2.839888632154712" sigma-channel="1.6265237604901672" sigma-noise="0.2990159518136188" total="3.286328882799109">
        <stand>8.678836179954707e-07 8.258078103848284e-06 1.0461917665359861 1.9873791634628995e-05 7.427868097610975e-21 2.1541010434618317 1.5229424653094834 0.10461917665359863</stand>
        <channel-parameters>0.0898612780483777 0.7972027902384289 0.06974050965696836 0.022090165240220144 0.12151411938575946 1.212184110056411 0.7158662538573437</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="2.619264166259809" sigma-channel="1.9885357415993508" sigma-noise="0.34422809656423803" total="3.3065559349170264">
        <stand>2.198950370364219e-06 1.1689126735703398e-05 1.4807822459761124 2.813091208569274e-05 9.473223081011098e-21 0.0016213341006398652 2.155434740927585 0.1480782245976112</stand>
        <channel-parameters>0.09188934965130242 1.1728643883109793 0.10161847418360458 0.0737754319849227 0.07364534111521799 1.596567199774465 0.0005304215622633786</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="2.839821840121108" sigma-channel="1.5855209462162438" sigma-noise="0.3302689828720116" total="3.2691806856713503">
        <stand>2.468485637779445e-06 8.265924288326225e-06 1.0470697185519013 1.989267416800788e-05 5.920764425631937e-21 2.152891185439931 1.5239189877911181 0.10470697185519014</stand>
        <channel-parameters>0.09034693765266821 0.8150262956129332 0.06972981046422665 0.020977280168015516 0.12894020569246628 1.2539657686144454 0.4970796927608702</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="2.619548869363803" sigma-channel="1.9887149774498682" sigma-noise="0.3000860077708409" total="3.3025861309856026">
        <stand>1.1071401715114568e-06 1.1688532280224655e-05 1.4807068768209988 2.8129481476273447e-05 9.903824130147969e-21 0.0007279429058781563 2.155833473285806 0.14807068768209977</stand>
        <channel-parameters>0.09205845812580664 1.1727892384491445 0.10173042319387864 0.07391906516479754 0.07369114604599555 1.596820076025018 0.00023790469813598944</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="2.8395341382353902" sigma-channel="1.6263077310122451" sigma-noise="0.2990159518136188" total="3.285915625452577">
        <stand>8.678836179954707e-07 8.258078103848285e-06 1.0460757305181698 1.9873791634628988e-05 6.351365474768805e-21 2.153842141751628 1.5227281345782413 0.10460757305181695</stand>
        <channel-parameters>0.0898612780483777 0.7970986885632538 0.06974050965696836 0.022090165240220144 0.12151411938575946 1.2120135137846368 0.71578021379067</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="2.6190793825127425" sigma-channel="1.9883233277276622" sigma-noise="0.34422809656423803" total="3.3062818164750523">
        <stand>2.198950370364219e-06 1.1689126735703398e-05 1.4807821578738103 2.8130912085692732e-05 1.0549725703853269e-20 0.0016495443573956436 2.1552102293989166 0.14807821578738095</stand>
        <channel-parameters>0.09188934965130242 1.172730622305409 0.10161847418360458 0.0737754319849227 0.07364534111521799 1.5964009002638204 0.0005396505844953445</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="2.8395717232748714" sigma-channel="1.58533785307958" sigma-noise="0.3302689828720116" total="3.268874619968852">
        <stand>2.468485637779445e-06 8.265924288326225e-06 1.0471856892224602 1.9892674168007883e-05 6.0284146879161544e-21 2.152625923129741 1.523747144322992 0.10471856892224606</stand>
        <channel-parameters>0.09034693765266821 0.8149250225769767 0.06972981046422665 0.020977280168015516 0.12894020569246628 1.2538243661984927 0.4970184465127821</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="2.619381336024988" sigma-channel="1.9884954468003937" sigma-noise="0.3000860077708409" total="3.3023210530658265">
        <stand>1.1071401715114568e-06 1.1688532280224653e-05 1.480706916151763 2.8129481476273447e-05 9.473223081011098e-21 0.0007322476844111733 2.1556298720200564 0.14807069161517633</stand>
        <channel-parameters>0.09205845812580664 1.1726223082602074 0.10173042319387864 0.07391906516479754 0.07369114604599555 1.596669269113129 0.00023931157638038212</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="5.679600002365388" sigma-channel="3.2399132854120727" sigma-noise="0.2990159518136188" total="6.545556112607818">
        <stand>8.678836179954707e-07 8.258078103848282e-06 2.0923254752799707 1.9873791634629002e-05 7.320217835326758e-21 4.308072636068561 3.045777765253346 0.20923254752799714</stand>
        <channel-parameters>0.08986127804837762 1.59435352963927 0.06974050965696832 0.022090165240220148 0.12151411938575943 2.4242829219769355 1.4316894876813502</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="5.2384359391407385" sigma-channel="3.965771495647835" sigma-noise="0.34422809656423803" total="6.579289294949601">
        <stand>2.198950370364218e-06 1.1689126735703398e-05 2.9615644478708676 2.8130912085692736e-05 7.750818884463627e-21 0.0032567733296576203 4.310757226090837 0.2961564447870867</stand>
        <channel-parameters>0.09188934965130245 2.3456618936191735 0.10161847418360459 0.0737754319849227 0.073645341115218 3.193051249793608 0.0010654576356427404</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="5.67951863314037" sigma-channel="3.156684143205222" sigma-noise="0.3302689828720116" total="6.5062019861974205">
        <stand>2.4684856377794457e-06 8.265924288326223e-06 2.094197462199771 1.9892674168007883e-05 5.382513114210852e-21 4.3056497397247675 3.047752053848173 0.2094197462199771</stand>
        <channel-parameters>0.09034693765266816 1.6300019547078881 0.06972981046422666 0.020977280168015516 0.12894020569246617 2.5078608360209147 0.9941287623976965</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="5.2390139708404" sigma-channel="3.9660964603549482" sigma-noise="0.3000860077708409" total="6.577783831318933">
        <stand>1.1071401715114572e-06 1.1688532280224655e-05 2.9614137733208636 2.8129481476273447e-05 8.612020982737363e-21 0.0014580382010228215 4.311565145938737 0.2961413773320863</stand>
        <channel-parameters>0.0920584581258067 2.345495011803821 0.10173042319387864 0.07391906516479756 0.07369114604599554 3.193564748594092 0.00047651283539417523</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="5.6792455380509095" sigma-channel="3.2396963873196354" sigma-noise="0.2990159518136188" total="6.545141182810502">
        <stand>8.678836179954707e-07 8.258078103848284e-06 2.0922095188283403 1.9873791634628995e-05 5.5978136387792865e-21 4.307813734358357 3.045563434522104 0.20922095188283404</stand>
        <channel-parameters>0.08986127804837762 1.5942494279640957 0.06974050965696832 0.022090165240220148 0.12151411938575943 2.424112325705161 1.4316034476146762</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="5.238251155428117" sigma-channel="3.9655584821849135" sigma-noise="0.34422809656423803" total="6.579013773008607">
        <stand>2.198950370364218e-06 1.1689126735703398e-05 2.961564359828978 2.8130912085692732e-05 9.257922556442665e-21 0.0032849835864133974 4.310532714562169 0.29615643598289776</stand>
        <channel-parameters>0.09188934965130245 2.3455281276136035 0.10161847418360459 0.0737754319849227 0.073645341115218 3.1928849502829637 0.0010746866578747061</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="5.6792684866775325" sigma-channel="3.15650022255604" sigma-noise="0.3302689828720116" total="6.505894388922414">
        <stand>2.4684856377794457e-06 8.265924288326225e-06 2.0943133533489533 1.9892674168007883e-05 7.750818884463627e-21 4.305384477414576 3.0475802103800476 0.20943133533489522</stand>
        <channel-parameters>0.09034693765266816 1.6299006816719324 0.06972981046422666 0.020977280168015516 0.12894020569246617 2.5077194336049624 0.9940675161496084</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="5.23884643748615" sigma-channel="3.965876308417218" sigma-noise="0.3000860077708409" total="6.577517654958149">
        <stand>1.1071401715114572e-06 1.1688532280224655e-05 2.9614138126246594 2.8129481476273447e-05 9.257922556442665e-21 0.0014623429795558392 4.311361544672989 0.296141381262466</stand>
        <channel-parameters>0.0920584581258067 2.345328081614883 0.10173042319387864 0.07391906516479756 0.07369114604599554 3.1934139416822034 0.00047791971363856777</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="0.24314173404599637" sigma-channel="0.2114653366992322" sigma-noise="0.2990159518136188" total="0.4395975783591375">
        <stand>1.1503598497714371e-06 6.85328170329973e-09 1.3880922996140123e-06 1.6493025480261076e-08 2.7002274122957775e-21 0.21991708583050362 0.10370331813130775 1.3880922996088772e-07</stand>
        <channel-parameters>0.08986127804837765 5.005898930155879e-05 5.787682712616938e-05 0.02541799210472561 0.1402922655639666 0.08254252360961688 0.09747446421320662</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="0.20628395537448907" sigma-channel="0.22927989150565065" sigma-noise="0.34422809656423803" total="0.4621853755345635">
        <stand>6.469488502239397e-07 9.539007307331011e-06 0.10073392662714 2.2956460479437335e-05 7.688022898131167e-21 0.10378260921333231 0.14674277644213846 0.010073392662713999</stand>
        <channel-parameters>0.09188934965130247 0.07981641269020873 0.0829265855110007 9.750621557422371e-06 0.1202075938951502 0.10869487218644884 0.06792419882112824</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="0.1913675224833024" sigma-channel="0.21893484831159207" sigma-noise="0.3302689828720116" total="0.44003590480088123">
        <stand>2.720127519791938e-06 1.3494843639867261e-05 0.14243701313685697 3.2476528711400926e-05 4.04585569084849e-21 0.07324942160045055 0.10375386216377311 0.014243701313685698</stand>
        <channel-parameters>0.09034693765266817 0.1109578550586778 0.11384000825912008 0.05838888660436262 0.06164933351503295 0.08537448024287378 3.610900059613535e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="0.20626369207103268" sigma-channel="0.2294617347321142" sigma-noise="0.3000860077708409" total="0.4304056347596835">
        <stand>7.264841284544342e-07 9.545934422177985e-06 0.10080700025783108 2.2973131190874863e-05 1.0702230242089245e-20 0.10364328079462191 0.14676208154523893 0.010080700025783108</stand>
        <channel-parameters>0.09205845812580668 0.0798812602573406 0.08308245426093093 4.428946868708659e-05 0.12032177453711865 0.10870628047790284 0.06782205572519052</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="0.24279093417638936" sigma-channel="0.21134527824462276" sigma-noise="0.2990159518136188" total="0.43934588173049405">
        <stand>1.1503598497714371e-06 6.853281703299472e-09 0.00014348675082684662 1.6493025480262608e-08 1.8928504451641497e-21 0.21961171264648519 0.10352831782206094 1.4348675082684146e-05</stand>
        <channel-parameters>0.08986127804837765 6.019867816873821e-05 5.787682712616938e-05 0.02541799210472561 0.1402922655639666 0.0824032323369943 0.09733182198495069</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="0.2060691641025199" sigma-channel="0.22915099110988998" sigma-noise="0.34422809656423803" total="0.4620256049017138">
        <stand>6.469488502239397e-07 9.539007307331011e-06 0.10066685424003688 2.2956460479437335e-05 7.688022898131167e-21 0.103680614014494 0.14655946354660226 0.01006668542400369</stand>
        <channel-parameters>0.09188934965130247 0.07969541720813833 0.0829265855110007 9.750621557422371e-06 0.1202075938951502 0.10855908920459761 0.06784839323628274</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="0.1912907316995073" sigma-channel="0.21880749934239246" sigma-noise="0.3302689828720116" total="0.43993916266901845">
        <stand>2.720127519791938e-06 1.3494843639867261e-05 0.14248434516253466 3.247652871140093e-05 4.04585569084849e-21 0.07315441212475268 0.10361355255959345 0.01424843451625347</stand>
        <channel-parameters>0.09034693765266817 0.11079530700283062 0.11384000825912008 0.05838888660436262 0.06164933351503295 0.08525902565371335 3.5125525366163123e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="0.20603408279349622" sigma-channel="0.22932857334902654" sigma-noise="0.3000860077708409" total="0.43022465048704295">
        <stand>7.264841284544342e-07 9.545934422177985e-06 0.10074003535033958 2.2973131190874856e-05 8.40569131335928e-21 0.10348749464629381 0.14659584180788218 0.010074003535033958</stand>
        <channel-parameters>0.09205845812580668 0.07974203746973862 0.08308245426093093 4.428946868708659e-05 0.12032177453711865 0.1085831471499655 0.0677326868036752</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="0.9720406954546195" sigma-channel="0.5377090249366923" sigma-noise="0.2990159518136188" total="1.150393258219672">
        <stand>1.1503598497714371e-06 6.853281703299548e-09 0.00021870204784980835 1.6493025480262565e-08 2.9783239231966716e-21 0.879210283545987 0.4145507720613607 2.1870204784978782e-05</stand>
        <channel-parameters>0.08986127804837765 0.00021544549050703734 5.787682712616938e-05 0.025417992104725607 0.14029226556396662 0.3299611575295336 0.3896838935104425</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="0.8248136230831633" sigma-channel="0.627852329712709" sigma-noise="0.34422809656423803" total="1.0922495334004447">
        <stand>6.469488502239397e-07 9.539007307331015e-06 0.4028350971297974 2.2956460479437335e-05 5.490163376495069e-21 0.41497744405507175 0.5866961364252495 0.04028350971297974</stand>
        <channel-parameters>0.09188934965130247 0.31908415753772934 0.0829265855110007 9.750621557422371e-06 0.1202075938951502 0.43457581427301856 0.27158308690724475</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="0.7653548305474824" sigma-channel="0.5844694809909478" sigma-noise="0.3302689828720116" total="1.0180619784175746">
        <stand>2.7201275197919373e-06 1.3494843639867258e-05 0.5698190511491578 3.247652871140094e-05 2.4041891910141806e-21 0.2928551721882554 0.4148049842488229 0.056981905114915764</stand>
        <channel-parameters>0.09034693765266819 0.4435875981509405 0.11384000825912012 0.05838888660436262 0.06164933351503295 0.34132473908775457 0.00014296078953959072</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="0.8247103398982051" sigma-channel="0.6278968906416154" sigma-noise="0.3000860077708409" total="1.0790983560696692">
        <stand>7.264841284544342e-07 9.545934422177985e-06 0.40312755287325824 2.2973131190874867e-05 8.360837037407523e-21 0.4143394439559956 0.5867989665749205 0.040312755287325815</stand>
        <channel-parameters>0.09205845812580668 0.3193162068479594 0.08308245426093094 4.428946868708659e-05 0.12032177453711865 0.43464042191970537 0.27115416951848914</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="0.971689895569219" sigma-channel="0.5375201833813108" sigma-noise="0.2990159518136188" total="1.150008582634322">
        <stand>1.1503598497714371e-06 6.853281703299807e-09 0.00036079732465603404 1.6493025480259504e-08 1.6147539342632556e-21 0.8789049103619684 0.414375771752114 3.6079732465601353e-05</stand>
        <channel-parameters>0.08986127804837765 0.00022558517937415137 5.787682712616938e-05 0.025417992104725607 0.14029226556396662 0.32982186625691107 0.38954125128218664</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="0.8245988325957163" sigma-channel="0.6276640663897242" sigma-noise="0.34422809656423803" total="1.0919791194978687">
        <stand>6.469488502239397e-07 9.539007307331015e-06 0.40276802633890996 2.2956460479437335e-05 5.490163376495069e-21 0.41487544885623334 0.5865128235297132 0.040276802633890996</stand>
        <channel-parameters>0.09188934965130247 0.31896316205565894 0.0829265855110007 9.750621557422371e-06 0.1202075938951502 0.4344400312911674 0.2715072813223992</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="0.7652780389091918" sigma-channel="0.5842786921177536" sigma-noise="0.3302689828720116" total="1.0178947234104538">
        <stand>2.7201275197919373e-06 1.3494843639867261e-05 0.5698663820484089 3.247652871140093e-05 2.4041891910141806e-21 0.29276016271255756 0.4146646746446433 0.056986638204840886</stand>
        <channel-parameters>0.09034693765266819 0.4434250500950932 0.11384000825912012 0.05838888660436262 0.06164933351503295 0.341209284498594 0.0001419773143096053</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="0.8244807314035804" sigma-channel="0.627702264349527" sigma-noise="0.3000860077708409" total="1.078809631577855">
        <stand>7.264841284544342e-07 9.545934422177985e-06 0.40306058955942453 2.297313119087487e-05 3.7677591799475966e-21 0.4141836578076674 0.5866327268375637 0.04030605895594245</stand>
        <channel-parameters>0.09205845812580668 0.3191769840603575 0.08308245426093094 4.428946868708659e-05 0.12032177453711865 0.4345172885917681 0.27106480059697374</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="2.915771279206292" sigma-channel="1.5408910934840003" sigma-noise="0.2990159518136188" total="3.311416321464521">
        <stand>1.1503598497714371e-06 6.853281703300296e-09 0.0007982158496866966 1.6493025480257853e-08 8.719671245021581e-21 2.6373254774539414 1.2434773158748356 7.98215849686746e-05</stand>
        <channel-parameters>0.0898612780483777 0.000656476160388146 5.78768271261694e-05 0.025417992104725604 0.1402922655639666 0.9897441813159784 1.1689090383030714</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="2.4742260734264057" sigma-channel="1.8190423457154528" sigma-noise="0.34422809656423803" total="3.0901784253329554">
        <stand>6.469488502239399e-07 9.539007307331013e-06 1.2084382137876757 2.2956460479437328e-05 8.612020982737363e-21 1.244830336966377 1.7599050963802119 0.12084382137876754</stand>
        <channel-parameters>0.09188934965130242 0.9571314771311175 0.0829265855110007 9.750621557422368e-06 0.12020759389515023 1.3035916598372042 0.8146734551368885</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="2.2959876905277894" sigma-channel="1.6873399135144918" sigma-noise="0.3302689828720116" total="2.8684060137716796">
        <stand>2.7201275197919385e-06 1.3494843639867258e-05 1.709504489153029 3.247652871140094e-05 6.997267048474108e-21 0.8784705070890682 1.2442746431422893 0.1709504489153029</stand>
        <channel-parameters>0.09034693765266821 1.330600246396974 0.11384000825912013 0.05838888660436261 0.061649333515032954 1.0238587626741031 0.0004278988933887919</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="2.473901405340021" sigma-channel="1.8189884722413996" sigma-noise="0.3000860077708409" total="3.08528099815078">
        <stand>7.264841284544346e-07 9.545934422177983e-06 1.2093156885060254 2.2973131190874867e-05 8.289070195884712e-21 1.2428625457196583 1.7602306599874042 0.12093156885060251</stand>
        <channel-parameters>0.09205845812580664 0.9578093977562763 0.08308245426093094 4.428946868708656e-05 0.12032177453711866 1.3037981324311787 0.8133731396339521</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="2.9154204793113268" sigma-channel="1.5406934211938619" sigma-noise="0.2990159518136188" total="3.3110154528085394">
        <stand>1.1503598497714371e-06 6.8532817032999575e-09 0.0009402822678308307 1.6493025480258283e-08 6.351365474768805e-21 2.6370201042699235 1.2433023155655882 9.402822678308802e-05</stand>
        <channel-parameters>0.0898612780483777 0.0006666158492554307 5.78768271261694e-05 0.025417992104725604 0.1402922655639666 0.9896048900433554 1.1687663960748158</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="2.474011289658385" sigma-channel="1.8188474241781802" sigma-noise="0.34422809656423803" total="3.0898917127079035">
        <stand>6.469488502239399e-07 9.539007307331013e-06 1.2083711566184467 2.2956460479437328e-05 1.0119124654716402e-20 1.2447283417675385 1.7597217834846766 0.12083711566184464</stand>
        <channel-parameters>0.09188934965130242 0.9570104816490471 0.0829265855110007 9.750621557422368e-06 0.12020759389515023 1.3034558768553535 0.814597649552043</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="2.2959108916600877" sigma-channel="1.687141674933705" sigma-noise="0.3302689828720116" total="2.868227929364896">
        <stand>2.7201275197919385e-06 1.3494843639867258e-05 1.7095518104396707 3.2476528711400946e-05 8.073769671316279e-21 0.8783754976133705 1.2441343335381094 0.1709551810439671</stand>
        <channel-parameters>0.09034693765266821 1.3304376983411268 0.11384000825912013 0.05838888660436261 0.061649333515032954 1.0237433080849425 0.00042691541815880374</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="2.473671803559767" sigma-channel="1.818786943081417" sigma-noise="0.3000860077708409" total="3.084978079032316">
        <stand>7.264841284544346e-07 9.545934422177985e-06 1.2092487387920223 2.2973131190874867e-05 1.3025681736390261e-20 1.2427067595713308 1.760064420250048 0.1209248738792022</stand>
        <channel-parameters>0.09205845812580664 0.9576701749686746 0.08308245426093094 4.428946868708656e-05 0.12032177453711866 1.3036749991032412 0.8132837707124365</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="5.831367157115383" sigma-channel="3.067827103004744" sigma-noise="0.2990159518136188" total="6.595893919284439">
        <stand>1.1503598497714378e-06 6.853281703300357e-09 0.0016675136160936817 1.6493025480259e-08 8.181419933600494e-21 5.274498268315876 2.4868671315950466 0.00016675136160937805</stand>
        <channel-parameters>0.08986127804837762 0.001318022165209981 5.78768271261694e-05 0.025417992104725604 0.14029226556396657 1.9794187169956454 2.3377467554920153</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="4.948344743256987" sigma-channel="3.6256916690712973" sigma-noise="0.34422809656423803" total="6.144123107470773">
        <stand>6.469488502239397e-07 9.539007307331013e-06 2.416842876000103 2.2956460479437338e-05 1.1195627277558573e-20 2.489609676333335 3.519718536312656 0.2416842876000102</stand>
        <channel-parameters>0.09188934965130245 1.9142024565212006 0.0829265855110007 9.750621557422376e-06 0.12020759389515023 2.6071154281834827 1.6293090074813545</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="4.591936991368234" sigma-channel="3.361963547634738" sigma-noise="0.3302689828720116" total="5.700680821565791">
        <stand>2.720127519791938e-06 1.3494843639867261e-05 3.4190326551735413 3.247652871140093e-05 5.167212589642418e-21 1.7568935094402875 2.4884791314824883 0.3419032655173541</stand>
        <channel-parameters>0.09034693765266816 2.661119218766025 0.11384000825912007 0.05838888660436261 0.06164933351503295 2.047659798053626 0.0008553060491625283</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="4.9476879979877495" sigma-channel="3.6255453028396336" sigma-noise="0.3000860077708409" total="6.141192626879114">
        <stand>7.264841284544341e-07 9.545934422177985e-06 2.4185978792012564 2.2973131190874867e-05 8.181419933600494e-21 2.485647198365153 3.5203782001061317 0.24185978792012564</stand>
        <channel-parameters>0.0920584581258067 1.9155491841187515 0.08308245426093093 4.42894686870866e-05 0.12032177453711865 2.607534698198389 1.6267015948071462</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="5.831016357191002" sigma-channel="3.06762853784384" sigma-noise="0.2990159518136188" total="6.595491425471036">
        <stand>1.1503598497714378e-06 6.85328170330009e-09 0.0018094826189413728 1.6493025480258138e-08 6.0284146879161544e-21 5.274192895131857 2.4866921312858006 0.0001809482618941471</stand>
        <channel-parameters>0.08986127804837762 0.0013281618540771413 5.78768271261694e-05 0.025417992104725604 0.14029226556396657 1.9792794257230224 2.3376041132637595</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="4.948129982171621" sigma-channel="3.625496086474271" sigma-noise="0.34422809656423803" total="6.143834728894506">
        <stand>6.469488502239397e-07 9.539007307331015e-06 2.4167758648121414 2.295646047943734e-05 9.257922556442665e-21 2.489507681134497 3.51953522341712 0.24167758648121412</stand>
        <channel-parameters>0.09188934965130245 1.9140814610391295 0.0829265855110007 9.750621557422376e-06 0.12020759389515023 2.606979645201632 1.6292332018965086</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="4.591860168098368" sigma-channel="3.3617645650376495" sigma-noise="0.3302689828720116" total="5.7005015915407355">
        <stand>2.720127519791938e-06 1.3494843639867258e-05 3.4190799440118584 3.247652871140093e-05 7.535518359895193e-21 1.75679849996459 2.4883388218783087 0.3419079944011859</stand>
        <channel-parameters>0.09034693765266816 2.6609566707101773 0.11384000825912007 0.05838888660436261 0.06164933351503295 2.0475443434644656 0.0008543225739326378</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="4.947458418873284" sigma-channel="3.6253430882187163" sigma-noise="0.3000860077708409" total="6.14088828475451">
        <stand>7.264841284544341e-07 9.545934422177983e-06 2.4185309753948387 2.2973131190874863e-05 1.0119124654716402e-20 2.485491412216825 3.520211960368775 0.24185309753948386</stand>
        <channel-parameters>0.0920584581258067 1.91540996133115 0.08308245426093093 4.42894686870866e-05 0.12032177453711865 2.6074115648704512 1.6266122258856306</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="0.19133898368333116" sigma-channel="0.21638859935654903" sigma-noise="0.2990159518136188" total="0.415746523794804">
        <stand>2.672972471956304e-06 1.3497972156019422e-05 0.14247018984010212 3.248405776081798e-05 3.1308284614326454e-21 0.0733355800966325 0.10359423527060249 0.014247018984010216</stand>
        <channel-parameters>0.08986127804837765 0.10865531645084724 0.1139920748700219 0.06149017328343696 0.05804153355923623 0.08245569924596664 4.8438811673127974e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="0.20628093508705697" sigma-channel="0.22943972575170843" sigma-noise="0.34422809656423803" total="0.4622633387990531">
        <stand>2.025864385773374e-07 9.546160994157018e-06 0.10080921765843202 2.2973676456279824e-05 5.355600548639798e-21 0.10386257306818422 0.1466296904741072 0.010080921765843203</stand>
        <channel-parameters>0.09188934965130247 0.07987799342858987 0.08298877550658229 0.12050406093964244 5.475983258420443e-05 0.10861110748511729 0.06792422328368633</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="0.24317531670604692" sigma-channel="0.2012903397473253" sigma-noise="0.3302689828720116" total="0.4568693867813787">
        <stand>9.099361126672547e-07 7.1032057926214135e-09 0.00014613409059470884 1.7094489793539883e-08 2.4041891910141806e-21 0.21995001898966476 0.10371211227228881 1.4613409059470953e-05</stand>
        <channel-parameters>0.09034693765266817 6.0631054366433016e-05 5.9921332004870866e-05 0.1408145922837787 0.025577134840905402 0.08534012609728985 0.0677447275931473</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="0.2062699632480116" sigma-channel="0.22960573192013853" sigma-noise="0.3000860077708409" total="0.43048542591911254">
        <stand>2.7271856968263104e-06 9.555386789314742e-06 0.10090656577629344 2.2995879144159828e-05 2.0632966937808263e-21 0.10372854380748196 0.14664150143608343 0.01009065657762934</stand>
        <channel-parameters>0.09205845812580668 0.07994692011867054 0.08316472235806689 0.12057643392015824 1.5360061719277775e-05 0.10861696711420629 0.06782204021410607</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="0.1912691297089531" sigma-channel="0.21627242551603823" sigma-noise="0.2990159518136188" total="0.41565392029573717">
        <stand>2.672972471956304e-06 1.3497972156019422e-05 0.14251757995527156 3.2484057760817975e-05 3.1308284614326454e-21 0.07324793164083256 0.10346132631633868 0.014251757995527158</stand>
        <channel-parameters>0.08986127804837765 0.10850413940302561 0.1139920748700219 0.06149017328343696 0.05804153355923623 0.08234991053358082 5.051845952587779e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="0.2060684557586035" sigma-channel="0.229311979793721" sigma-noise="0.34422809656423803" total="0.4621051557815492">
        <stand>2.025864385773374e-07 9.546160994157018e-06 0.1007420950519761 2.297367645627983e-05 3.059061619909834e-21 0.1037559848548598 0.14645287308194943 0.010074209505197608</stand>
        <channel-parameters>0.09188934965130247 0.07975346083310773 0.08298877550658229 0.12050406093964244 5.475983258420443e-05 0.10848013583317702 0.06784842334695604</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="0.24281630642866245" sigma-channel="0.20119640946778253" sigma-noise="0.3302689828720116" total="0.45663700561572845">
        <stand>9.099361126672547e-07 7.1032057926211554e-09 4.017508486985359e-06 1.7094489793539883e-08 2.4041891910141806e-21 0.21963421934776461 0.10354017742898657 4.017508486986043e-07</stand>
        <channel-parameters>0.09034693765266817 5.609192422622916e-05 5.9921332004870866e-05 0.1408145922837787 0.025577134840905402 0.08519864849273186 0.06764370163539052</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="0.20602288187700954" sigma-channel="0.229464769324606" sigma-noise="0.3000860077708409" total="0.4302919012460542">
        <stand>2.7271856968263104e-06 9.555386789314742e-06 0.10083953451256186 2.2995879144159828e-05 4.3598356225107904e-21 0.10360747972494053 0.14642615728237762 0.010083953451256185</stand>
        <channel-parameters>0.09205845812580668 0.07983443631140909 0.08316472235806689 0.12057643392015824 1.5360061719277775e-05 0.10845746227667911 0.0677326701548662</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="0.7652510862918622" sigma-channel="0.5706103329319518" sigma-noise="0.2990159518136188" total="1.000307910874743">
        <stand>2.672972471956304e-06 1.3497972156019422e-05 0.5699518450970672 3.2484057760817975e-05 3.3371581308107287e-21 0.29321084770283007 0.41417757765101426 0.05699518450970671</stand>
        <channel-parameters>0.08986127804837765 0.4343945002316566 0.1139920748700219 0.06149017328343696 0.05804153355923623 0.32966411391528794 0.0001968747184716185</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="0.824805010721773" sigma-channel="0.6278131257374373" sigma-noise="0.34422809656423803" total="1.0922204946915224">
        <stand>2.025864385773374e-07 9.546160994157014e-06 0.4031361859253388 2.297367645627983e-05 7.64316862217941e-21 0.4152904099527502 0.5862535358081921 0.04031361859253388</stand>
        <channel-parameters>0.09188934965130247 0.31932517482113637 0.08298877550658228 0.12050406093964244 5.475983258420443e-05 0.43424797246255864 0.27158319322964986</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="0.9721627112810123" sigma-channel="0.46730630964548625" sigma-noise="0.3302689828720116" total="1.1280749643915713">
        <stand>9.099361126672547e-07 7.103205792622235e-09 0.00037135979814347035 1.7094489793540475e-08 4.306010491368682e-22 0.8793263764958089 0.4145905468242018 3.713597981434732e-05</stand>
        <channel-parameters>0.09034693765266819 0.0002357155222554148 5.992133200487088e-05 0.14081459228377874 0.0255771348409054 0.3411482879823224 0.2708273714359541</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="0.8247092145613092" sigma-channel="0.6278257079112634" sigma-noise="0.3000860077708409" total="1.0790560783186625">
        <stand>2.72718569682631e-06 9.555386789314742e-06 0.40352571541195786 2.2995879144159828e-05 5.956647846393343e-21 0.4147325791061157 0.5862429895137748 0.04035257154119579</stand>
        <channel-parameters>0.09205845812580668 0.31961895476378993 0.08316472235806689 0.12057643392015825 1.5360061719277775e-05 0.4342286112005344 0.27115410576756444</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="0.7651812314628296" sigma-channel="0.5704341298319356" sigma-noise="0.2990159518136188" total="1.0001539645969986">
        <stand>2.672972471956304e-06 1.3497972156019425e-05 0.5699992340844275 3.2484057760817975e-05 3.3371581308107287e-21 0.2931231992470302 0.4140446686967504 0.05699992340844277</stand>
        <channel-parameters>0.08986127804837765 0.43424332318383485 0.1139920748700219 0.06149017328343696 0.05804153355923623 0.32955832520290196 0.000198954366324407</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="0.8245925321792839" sigma-channel="0.6276264065061302" sigma-noise="0.34422809656423803" total="1.0919527154295097">
        <stand>2.025864385773374e-07 9.546160994157014e-06 0.40306906491629363 2.297367645627983e-05 7.64316862217941e-21 0.41518382173942586 0.5860767184160344 0.040306906491629366</stand>
        <channel-parameters>0.09188934965130247 0.31920064222565414 0.08298877550658228 0.12050406093964244 5.475983258420443e-05 0.43411700081061844 0.2715073932929197</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="0.9718037009898591" sigma-channel="0.467144479003037" sigma-noise="0.3302689828720116" total="1.1276985406428082">
        <stand>9.099361126672547e-07 7.103205792621201e-09 0.00022924659818330634 1.709448979353741e-08 4.306010491368682e-22 0.8790105768539085 0.4144186119808996 2.292465981833092e-05</stand>
        <channel-parameters>0.09034693765266819 0.0002311763921152323 5.992133200487088e-05 0.14081459228377874 0.0255771348409054 0.34100681037776437 0.27072634547819724</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="0.824462133973917" sigma-channel="0.6276195284061257" sigma-noise="0.3000860077708409" total="1.0787472803457694">
        <stand>2.72718569682631e-06 9.555386789314743e-06 0.4034586857434632 2.2995879144159828e-05 1.3635699889334158e-21 0.4146115150235743 0.5860276453600692 0.04034586857434633</stand>
        <channel-parameters>0.09205845812580668 0.31950647095652857 0.08316472235806689 0.12057643392015825 1.5360061719277775e-05 0.43406910636300716 0.2710647357083246</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="2.295683395594583" sigma-channel="1.6443872129129176" sigma-noise="0.2990159518136188" total="2.8396447133821496">
        <stand>2.6729724719563043e-06 1.3497972156019425e-05 1.709902929090765 3.2484057760817975e-05 8.612020982737363e-21 0.8795448946526906 1.2423998239987788 0.17099029290907652</stand>
        <channel-parameters>0.0898612780483777 1.3030323236471482 0.11399207487002194 0.061490173283436964 0.058041533559236254 0.9888865530334775 0.0005927038032676822</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="2.4742025484374657" sigma-channel="1.8187425319647292" sigma-noise="0.34422809656423803" total="3.0899831117234546">
        <stand>2.025864385773375e-07 9.546160994157016e-06 1.2093414299510425 2.2973676456279834e-05 9.903824130147969e-21 1.2457646416449266 1.7585837900324184 0.12093414299510422</stand>
        <channel-parameters>0.09188934965130242 0.9578509918679265 0.08298877550658228 0.1205040609396424 5.475983258420441e-05 1.3026129457357356 0.8146737797522193</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="2.9161291164128933" sigma-channel="1.3174820146121355" sigma-noise="0.3302689828720116" total="3.2169310660107104">
        <stand>9.099361126672548e-07 7.103205792620841e-09 0.0009719517633191609 1.709448979354081e-08 1.0549725703853269e-20 2.6376633298455263 1.2435997056293033 9.71951763319059e-05</stand>
        <channel-parameters>0.09034693765266821 0.0007026074366260188 5.992133200487089e-05 0.14081459228377877 0.025577134840905392 1.0233033863424092 0.8123810883501053</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="2.4738805568913707" sigma-channel="1.8185903834979467" sigma-noise="0.3000860077708409" total="3.0850295954457567">
        <stand>2.72718569682631e-06 9.555386789314743e-06 1.2105101097607254 2.2995879144159828e-05 1.1949179113548092e-20 1.2440766732358062 1.758513624387619 0.12105101097607257</stand>
        <channel-parameters>0.09205845812580664 0.9587443804841083 0.08316472235806686 0.12057643392015822 1.5360061719277782e-05 1.3025263287640758 0.8133729472434533</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="2.295613533524701" sigma-channel="1.6442038010163846" sigma-noise="0.2990159518136188" total="2.8394820256549425">
        <stand>2.6729724719563043e-06 1.3497972156019422e-05 1.7099503084537186 3.248405776081797e-05 7.212567573042541e-21 0.8794572461968903 1.242266915044515 0.1709950308453719</stand>
        <channel-parameters>0.0898612780483777 1.3028811465993264 0.11399207487002194 0.061490173283436964 0.058041533559236254 0.9887807643210916 0.0005947834511203922</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="2.4739900766245357" sigma-channel="1.8185491891791752" sigma-noise="0.34422809656423803" total="3.089699181986031">
        <stand>2.025864385773375e-07 9.546160994157016e-06 1.209274322573855 2.2973676456279838e-05 1.1087977015274355e-20 1.245658053431602 1.758406972640261 0.12092743225738543</stand>
        <channel-parameters>0.09188934965130242 0.9577264592724445 0.08298877550658228 0.1205040609396424 5.475983258420441e-05 1.3024819740837956 0.814597979815489</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="2.915770106129868" sigma-channel="1.3173098308720157" sigma-noise="0.3302689828720116" total="3.21653510836738">
        <stand>9.099361126672548e-07 7.103205792620793e-09 0.0008298674256611688 1.7094489793541385e-08 7.966119409032062e-21 2.6373475302036264 1.2434277707860009 8.298674256610663e-05</stand>
        <channel-parameters>0.09034693765266821 0.0006980683064859257 5.992133200487089e-05 0.14081459228377877 0.025577134840905392 1.023161908737851 0.8122800623923486</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="2.473633483031669" sigma-channel="1.8183768701010676" sigma-noise="0.3000860077708409" total="3.0847056038062663">
        <stand>2.72718569682631e-06 9.555386789314742e-06 1.2104430937055377 2.2995879144159828e-05 1.0334425179284836e-20 1.2439556091532642 1.7582982802339129 0.12104430937055376</stand>
        <channel-parameters>0.09205845812580664 0.9586318966768468 0.08316472235806686 0.12057643392015822 1.5360061719277782e-05 1.3023668239265487 0.8132835771842138</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="4.591331870111152" sigma-channel="3.2757864279210454" sigma-noise="0.2990159518136188" total="5.648054143002623">
        <stand>2.672972471956304e-06 1.3497972156019422e-05 3.4198295641070806 3.2484057760817975e-05 7.750818884463627e-21 1.7590459650774808 2.484733193520426 0.3419829564107081</stand>
        <channel-parameters>0.08986127804837762 2.6059890587703847 0.1139920748700219 0.06149017328343696 0.058041533559236254 1.9777202117107633 0.0011864474304616422</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="4.948298849268702" sigma-channel="3.6250570000991664" sigma-noise="0.34422809656423803" total="6.143711641842102">
        <stand>2.0258643857733735e-07 9.546160994157018e-06 2.4186492832056437 2.2973676456279838e-05 1.0549725703853269e-20 2.491475989183191 3.517079171368758 0.24186492832056428</stand>
        <channel-parameters>0.09188934965130245 1.9156397174381121 0.08298877550658229 0.12050406093964242 5.4759832584204415e-05 2.6051604056455018 1.6293096595360734</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="5.832078726331314" sigma-channel="2.6185196597367475" sigma-noise="0.3302689828720116" total="6.40147366468077">
        <stand>9.099361126672547e-07 7.103205792621108e-09 0.001872812644017377 1.70944897935416e-08 7.320217835326758e-21 5.275168759870101 2.4871134438369555 0.00018728126440171718</stand>
        <channel-parameters>0.09034693765266816 0.001402945308182089 5.9921332004870866e-05 0.1408145922837787 0.025577134840905392 2.0465360338825396 1.6247116637213324</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="4.94763756496468" sigma-channel="3.6247093585252377" sigma-noise="0.3000860077708409" total="6.140658516811524">
        <stand>2.7271856968263096e-06 9.555386789314738e-06 2.4209866885173192 2.2995879144159828e-05 8.827321507305798e-21 2.488092814430341 3.5169195766983843 0.2420986688517319</stand>
        <channel-parameters>0.0920584581258067 1.9174325190645862 0.08316472235806689 0.12057643392015824 1.536006171927777e-05 2.604972905109388 1.6267012094572875</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="4.591261983600268" sigma-channel="3.2756022939181966" sigma-noise="0.2990159518136188" total="5.647890538016315">
        <stand>2.672972471956304e-06 1.3497972156019425e-05 3.4198769109818863 3.2484057760817975e-05 5.5978136387792865e-21 1.7589583166216811 2.4846002845661626 0.3419876910981888</stand>
        <channel-parameters>0.08986127804837762 2.6058378817225636 0.1139920748700219 0.06149017328343696 0.058041533559236254 1.9776144229983765 0.001188527078314514</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="4.948086400172582" sigma-channel="3.6248629995823958" sigma-noise="0.34422809656423803" total="6.143426061391037">
        <stand>2.0258643857733735e-07 9.546160994157014e-06 2.418582221844151 2.2973676456279834e-05 9.688523605579533e-21 2.491369400969867 3.5169023539766 0.24185822218441508</stand>
        <channel-parameters>0.09188934965130245 1.91551518484263 0.08298877550658229 0.12050406093964242 5.4759832584204415e-05 2.6050294339935607 1.6292338595993432</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="5.83171971607861" sigma-channel="2.61834640026851" sigma-noise="0.3302689828720116" total="6.401075715826705">
        <stand>9.099361126672547e-07 7.103205792620962e-09 0.0017308257339432832 1.7094489793539876e-08 8.612020982737363e-21 5.274852960228203 2.486941508993653 0.00017308257339430783</stand>
        <channel-parameters>0.09034693765266816 0.0013984061780418044 5.9921332004870866e-05 0.1408145922837787 0.025577134840905392 2.0463945562779813 1.6246106377635756</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="4.947390513815904" sigma-channel="3.624495116745935" sigma-noise="0.3000860077708409" total="6.140333000706929">
        <stand>2.7271856968263096e-06 9.555386789314742e-06 2.420919718415207 2.2995879144159838e-05 9.257922556442665e-21 2.4879717503477994 3.5167042325446793 0.24209197184152068</stand>
        <channel-parameters>0.0920584581258067 1.9173200352573245 0.08316472235806689 0.12057643392015824 1.536006171927777e-05 2.604813400271861 1.626611839398047</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="0.243165017141292" sigma-channel="0.2167649292939073" sigma-noise="0.2990159518136188" total="0.4421841240615971">
        <stand>1.789500785886402e-06 1.1194810396602358e-09 5.9340882165314055e-05 2.694129631778064e-09 3.1397993166229968e-21 0.21999421906101957 0.10359423527060246 5.934088216530435e-06</stand>
        <channel-parameters>0.08986127804837765 7.090610281848232e-06 9.454158373821418e-06 0.14839924627442475 0.0241112715428647 0.08245569924596663 0.09751591199016962</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="0.20623396602181962" sigma-channel="0.2292609452883441" sigma-noise="0.34422809656423803" total="0.4621536673443504">
        <stand>2.499559656193741e-06 9.55641040696038e-06 0.10091734549531851 2.2998342570098308e-05 3.0500907647194828e-21 0.10366305155657105 0.14662969047410726 0.010091734549531847</stand>
        <channel-parameters>0.09188934965130247 0.07993897914058953 0.08307787794459194 9.783752216852164e-06 0.1200980895140531 0.1086111074851173 0.06785890063623667</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="0.1913634946719709" sigma-channel="0.21893294825468362" sigma-noise="0.3302689828720116" total="0.4400332078058093">
        <stand>4.99298760284394e-07 1.3498592646275525e-05 0.14247678244707873 3.248555102521994e-05 4.709698974934495e-21 0.07321989996906819 0.10371211227228877 0.014247678244707867</stand>
        <channel-parameters>0.09034693765266817 0.11098019611850977 0.11387163418468621 0.05829257414374879 0.06168267231306151 0.08534012609728979 1.7308745499594776e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="0.20629433488118193" sigma-channel="0.2294298619873535" sigma-noise="0.3000860077708409" total="0.43040332972160716">
        <stand>2.3722016244414963e-06 9.550811230692346e-06 0.1008582951811014 2.2984867659704242e-05 2.4221309013948834e-22 0.10382438235590098 0.14664150143608345 0.01008582951811014</stand>
        <channel-parameters>0.09205845812580668 0.07988670402119448 0.08312489926447005 4.431508732942142e-05 0.12029105143011597 0.1086169671142063 0.06785339297970747</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="0.2428052009832402" sigma-channel="0.21666053982451955" sigma-noise="0.2990159518136188" total="0.44193517011046796">
        <stand>1.789500785886402e-06 1.1194810396599769e-09 8.279802802034779e-05 2.6941296317795954e-09 3.1397993166229968e-21 0.21965908279446325 0.10346132631633866 8.279802802035747e-06</stand>
        <channel-parameters>0.08986127804837765 2.5101159614829934e-05 9.454158373821418e-06 0.14839924627442475 0.0241112715428647 0.08234991053358079 0.09737321002203413</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="0.2059984253000794" sigma-channel="0.22914584643213257" sigma-noise="0.34422809656423803" total="0.46199150709450193">
        <stand>2.499559656193741e-06 9.55641040696038e-06 0.1008503667919689 2.2998342570098308e-05 5.346629693449446e-21 0.10351039618687027 0.14645287308194946 0.010085036679196887</stand>
        <channel-parameters>0.09188934965130247 0.07986386639264965 0.08307787794459194 9.783752216852164e-06 0.1200980895140531 0.10848013583317706 0.06776801847308052</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="0.19126106778870097" sigma-channel="0.21880403706589577" sigma-noise="0.3302689828720116" total="0.43992454322908725">
        <stand>4.99298760284394e-07 1.3498592646275522e-05 0.14252408815448442 3.248555102521994e-05 4.709698974934495e-21 0.07310252807233009 0.10354017742898652 0.014252408815448437</stand>
        <channel-parameters>0.09034693765266817 0.11083457125298282 0.11387163418468621 0.05829257414374879 0.06168267231306151 0.08519864849273182 1.6353048479119168e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="0.2060507486625792" sigma-channel="0.2293047730967882" sigma-noise="0.3000860077708409" total="0.43021994613130166">
        <stand>2.3722016244414963e-06 9.550811230692346e-06 0.10079119967592388 2.2984867659704242e-05 4.350864767320439e-21 0.10371034794726723 0.14642615728237765 0.010079119967592386</stand>
        <channel-parameters>0.09205845812580668 0.07981814174749259 0.08312489926447005 4.431508732942142e-05 0.12029105143011597 0.10845746227667914 0.06776632261846932</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="0.9721203039554346" sigma-channel="0.5397590890582004" sigma-noise="0.2990159518136188" total="1.1514201227277336">
        <stand>1.7895007858864024e-06 1.1194810396608915e-09 2.415347204329734e-05 2.6941296317770717e-09 3.373041551572134e-21 0.8794741718442436 0.4141775776510142 2.415347204325862e-06</stand>
        <channel-parameters>0.08986127804837765 1.9925213717652486e-05 9.454158373821418e-06 0.1483992462744247 0.024111271542864698 0.3296641139152878 0.3898495950084752</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="0.8245825386818015" sigma-channel="0.6277862245658922" sigma-noise="0.34422809656423803" total="1.09203703660538">
        <stand>2.499559656193741e-06 9.55641040696038e-06 0.4035689131292566 2.29983425700983e-05 5.31074627268804e-21 0.41442322317173313 0.5862535358081923 0.04035689131292564</stand>
        <channel-parameters>0.09188934965130247 0.31964324744044836 0.08307787794459194 9.783752216852167e-06 0.1200980895140531 0.43424797246255886 0.27129927930021247</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="0.7653002406440883" sigma-channel="0.5844536135217782" sigma-noise="0.3302689828720116" total="1.018011829860477">
        <stand>4.99298760284394e-07 1.3498592646275525e-05 0.5699780889123237 3.248555102521994e-05 3.911292862993219e-21 0.2927035420311656 0.41459054682420177 0.05699780889123234</stand>
        <channel-parameters>0.09034693765266819 0.4437023471757487 0.11387163418468621 0.058292574143748783 0.06168267231306149 0.3411482879823223 6.780143646767011e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="0.8248119436849102" sigma-channel="0.6277322947861969" sigma-noise="0.3000860077708409" total="1.0790802511503328">
        <stand>2.3722016244414963e-06 9.550811230692346e-06 0.4033325366682564 2.298486765970424e-05 3.6242254969019735e-21 0.4151264778106532 0.5862429895137752 0.040333253666825636</stand>
        <channel-parameters>0.09205845812580668 0.3194439726742251 0.08312489926447005 4.431508732942142e-05 0.12029105143011597 0.4342286112005346 0.2712829663769727</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="0.971760487782269" sigma-channel="0.5395914139438993" sigma-noise="0.2990159518136188" total="1.151037740065813">
        <stand>1.7895007858864024e-06 1.1194810396598565e-09 0.00011798205546343251 2.6941296317786024e-09 5.81311416334772e-21 0.8791390355776874 0.4140446686967503 1.179820554634712e-05</stand>
        <channel-parameters>0.08986127804837765 5.211698361427083e-05 9.454158373821418e-06 0.1483992462744247 0.024111271542864698 0.3295583252029019 0.38970689304033973</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="0.824346998744062" sigma-channel="0.6276181126808484" sigma-noise="0.34422809656423803" total="1.0917625438563328">
        <stand>2.499559656193741e-06 9.55641040696038e-06 0.40350193601989304 2.2998342570098298e-05 5.31074627268804e-21 0.41427056780203225 0.5860767184160347 0.04035019360198929</stand>
        <channel-parameters>0.09188934965130247 0.31956813469250844 0.08307787794459194 9.783752216852167e-06 0.1200980895140531 0.43411700081061855 0.2712083971370563</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="0.7651978129007344" sigma-channel="0.5842604809312775" sigma-noise="0.3302689828720116" total="1.0178239550597286">
        <stand>4.99298760284394e-07 1.3498592646275525e-05 0.570025393493929 3.248555102521993e-05 5.059562327358201e-21 0.2925861701344275 0.4144186119808994 0.05700253934939288</stand>
        <channel-parameters>0.09034693765266819 0.4435567223102217 0.11387163418468621 0.058292574143748783 0.06168267231306149 0.34100681037776426 6.684573944718446e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="0.8245683582502228" sigma-channel="0.6275494430650691" sigma-noise="0.3000860077708409" total="1.078787695971078">
        <stand>2.3722016244414963e-06 9.550811230692346e-06 0.4032654427598447 2.2984867659704246e-05 1.32768656817201e-21 0.41501244340201954 0.5860276453600693 0.04032654427598446</stand>
        <channel-parameters>0.09205845812580668 0.3193754104005232 0.08312489926447005 4.431508732942142e-05 0.12029105143011597 0.4340691063630074 0.27119589601573446</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="2.9160010885155843" sigma-channel="1.5414557889903724" sigma-noise="0.2990159518136188" total="3.311881464828566">
        <stand>1.789500785886403e-06 1.1194810396607743e-09 6.968954479521628e-05 2.6941296317764736e-09 2.583606294821209e-21 2.638087379266175 1.2423998239987784 6.968954479516593e-06</stand>
        <channel-parameters>0.0898612780483777 9.196741104944436e-05 9.454158373821418e-06 0.14839924627442466 0.024111271542864694 0.9888865530334772 1.1694060830572905</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="2.473512070268982" sigma-channel="1.818860518523384" sigma-noise="0.34422809656423803" total="3.0894997216497266">
        <stand>2.4995596561937414e-06 9.55641040696038e-06 1.2106397554770898 2.2998342570098308e-05 8.289070195884712e-21 1.2431170141454986 1.758583790032419 0.121063975547709</stand>
        <channel-parameters>0.09188934965130242 0.958854629573405 0.08307787794459194 9.783752216852169e-06 0.12009808951405306 1.302612945735736 0.8138069557374812</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="2.295798280354405" sigma-channel="1.6872878381018879" sigma-noise="0.3302689828720116" total="2.8682237698150574">
        <stand>4.992987602843944e-07 1.3498592646275528e-05 1.7099815761222092 3.248555102521993e-05 5.490163376495069e-21 0.8779932541967588 1.2435997056293029 0.17099815761222084</stand>
        <channel-parameters>0.09034693765266821 1.330961416661719 0.11387163418468622 0.05829257414374876 0.0616826723130615 1.0233033863424088 0.00020244861238249206</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="2.4741922393892426" sigma-channel="1.818490103812968" sigma-noise="0.3000860077708409" total="3.085220430889744">
        <stand>2.372201624441496e-06 9.550811230692342e-06 1.2099305092831811 2.2984867659704242e-05 1.0765026228421704e-20 1.245265399023326 1.7585136243876196 0.12099305092831811</stand>
        <channel-parameters>0.09205845812580664 0.9582633557489735 0.08312489926447003 4.431508732942143e-05 0.1202910514301159 1.3025263287640763 0.8137618287696798</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="2.915641272340126" sigma-channel="1.5412796659772834" sigma-noise="0.2990159518136188" total="3.311482685620929">
        <stand>1.789500785886403e-06 1.1194810396607135e-09 0.00021179620546518926 2.694129631775971e-09 8.181419933600494e-21 2.637752242999619 1.2422669150445145 2.117962054651389e-05</stand>
        <channel-parameters>0.0898612780483777 0.00012415918094622484 9.454158373821418e-06 0.14839924627442466 0.024111271542864694 0.9887807643210913 1.1692633810891548</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="2.4732765370554124" sigma-channel="1.8186864602438415" sigma-noise="0.34422809656423803" total="3.0892086772970395">
        <stand>2.4995596561937414e-06 9.55641040696038e-06 1.2105727919703586 2.29983425700983e-05 1.2918031474106045e-20 1.242964358775798 1.7584069726402614 0.12105727919703586</stand>
        <channel-parameters>0.09188934965130242 0.9587795168254653 0.08307787794459194 9.783752216852169e-06 0.12009808951405306 1.302481974083796 0.813716073574325</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="2.2956958453826646" sigma-channel="1.6870871638017682" sigma-noise="0.3302689828720116" total="2.868023729647165">
        <stand>4.992987602843944e-07 1.3498592646275525e-05 1.7100288710965488 3.2485551025219944e-05 9.150272294158448e-21 0.8778758823000207 1.2434277707860002 0.1710028871096549</stand>
        <channel-parameters>0.09034693765266821 1.3308157917961922 0.11387163418468622 0.05829257414374876 0.0616826723130615 1.0231619087378507 0.00020149291536200858</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="2.4739486606846177" sigma-channel="1.8183007634566126" sigma-noise="0.3000860077708409" total="3.0849134921663453">
        <stand>2.372201624441496e-06 9.550811230692344e-06 1.2098634290011225 2.298486765970424e-05 1.0765026228421704e-20 1.2451513646146917 1.7582982802339135 0.12098634290011225</stand>
        <channel-parameters>0.09205845812580664 0.9581947934752714 0.08312489926447003 4.431508732942143e-05 0.1202910514301159 1.3023668239265493 0.8136747584084414</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="5.8318222675998515" sigma-channel="3.067859940621635" sigma-noise="0.2990159518136188" total="6.596311553859737">
        <stand>1.789500785886402e-06 1.1194810396608713e-09 0.00021048114137084086 2.6941296317764017e-09 3.875409442231813e-21 5.276007190399074 2.484733193520425 2.1048114137074018e-05</stand>
        <channel-parameters>0.08986127804837762 0.00020003070704732961 9.454158373821418e-06 0.14839924627442475 0.024111271542864694 1.9777202117107626 2.3387408151305125</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="4.946906362117378" sigma-channel="3.6253377445641046" sigma-noise="0.34422809656423803" total="6.142755839212787">
        <stand>2.499559656193741e-06 9.55641040696038e-06 2.421246006242293 2.2998342570098308e-05 1.0549725703853269e-20 2.4861577006061473 3.5170791713687595 0.24212460062422925</stand>
        <channel-parameters>0.09188934965130245 1.9176717027728403 0.08307787794459198 9.783752216852169e-06 0.12009808951405311 2.6051604056455027 1.6275684703933844</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="4.591545352150099" sigma-channel="3.3618577497760787" sigma-noise="0.3302689828720116" total="5.700302961389681">
        <stand>4.992987602843939e-07 1.3498592646275528e-05 3.4199868159467277 3.2485551025219944e-05 6.243715212484588e-21 1.7559278224451482 2.4871134438369547 0.3419986815946727</stand>
        <channel-parameters>0.09034693765266816 2.6618500208906744 0.11387163418468622 0.0582925741437488 0.06168267231306148 2.0465360338825387 0.0004044193762546816</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="4.948262677529377" sigma-channel="3.6245514299381196" sigma-noise="0.3000860077708409" total="6.141068979107506">
        <stand>2.3722016244414967e-06 9.550811230692344e-06 2.4198274554267742 2.298486765970424e-05 9.257922556442665e-21 2.4904737808423345 3.5169195766983856 0.24198274554267749</stand>
        <channel-parameters>0.0920584581258067 1.916492430361096 0.08312489926447007 4.4315087329421416e-05 0.12029105143011597 2.604972905109389 1.62748012235874</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="5.831462451419558" sigma-channel="3.0676829585139997" sigma-noise="0.2990159518136188" total="6.595911127032595">
        <stand>1.789500785886402e-06 1.1194810396608229e-09 0.00035249035914997024 2.694129631777263e-09 9.042622031874231e-21 5.2756720541325155 2.4846002845661617 3.524903591498696e-05</stand>
        <channel-parameters>0.08986127804837762 0.00023222247694401426 9.454158373821418e-06 0.14839924627442475 0.024111271542864694 1.977614422998376 2.3385981131623765</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="4.946670851602687" sigma-channel="3.625163095892843" sigma-noise="0.34422809656423803" total="6.142463102728683">
        <stand>2.499559656193741e-06 9.556410406960379e-06 2.421179088652605 2.29983425700983e-05 1.0549725703853269e-20 2.486005045236445 3.516902353976601 0.24211790886526044</stand>
        <channel-parameters>0.09188934965130245 1.9175965900249003 0.08307787794459198 9.783752216852169e-06 0.12009808951405311 2.6050294339935616 1.6274775882302277</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="4.591442892780776" sigma-channel="3.361656322268203" sigma-noise="0.3302689828720116" total="5.700101636616684">
        <stand>4.992987602843939e-07 1.3498592646275525e-05 3.420034078490786 3.248555102521993e-05 6.459015737053022e-21 1.7558104505484102 2.486941508993652 0.3420034078490786</stand>
        <channel-parameters>0.09034693765266816 2.6617043960251476 0.11387163418468622 0.0582925741437488 0.06168267231306148 2.0463945562779804 0.0004034636792342977</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="4.9480191215436795" sigma-channel="3.624361445235405" sigma-noise="0.3000860077708409" total="6.140760598242745">
        <stand>2.3722016244414967e-06 9.550811230692344e-06 2.419760421141832 2.2984867659704252e-05 8.396720458168929e-21 2.4903597464337013 3.5167042325446802 0.24197604211418328</stand>
        <channel-parameters>0.0920584581258067 1.9164238680873935 0.08312489926447007 4.4315087329421416e-05 0.12029105143011597 2.6048134002718624 1.6273930519975026</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="1.1249694867782928e-07" sigma-stand="1.8625556150087106e-07" bound="7.389177919475939e-10" sigma-canonical="5.815266959983741e-07" sigma-bias-instability="3.932538175764593e-07" sigma-total="4.4943883086609915e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="7.01088202021122e-07" sigma-stand="7.466873942060838e-06" bound="5.9818431131533417e-05" sigma-canonical="7.615863439759821e-06" sigma-bias-instability="1.3483644966349228e-06" sigma-total="7.619961807609401e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="6.551332026210573e-07" sigma-stand="6.689781198615752e-06" bound="5.981842069226382e-05" sigma-bias-instability="1.2599817693094557e-06" sigma-total="6.838854147993034e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="7.250285616892249e-07" sigma-stand="8.030852820599746e-06" bound="3.594316292805864e-08" sigma-bias-instability="1.3944076751480022e-06" sigma-total="8.183192299213778e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.773298319179196e-08" sigma-stand="2.9571123732297345e-08" bound="4.410123932651068e-11" sigma-canonical="1.0261644626788603e-07" sigma-bias-instability="6.22063814968823e-08" sigma-total="7.112344163921538e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.841310982416289e-08" sigma-stand="3.728710425809348e-08" bound="7.359410130481402e-11" sigma-canonical="1.0261643845453228e-07" sigma-bias-instability="6.447794067900108e-08" sigma-total="7.672532562039345e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7464705296167813e-08" sigma-stand="3.524964197562303e-08" bound="6.52887067780197e-11" sigma-canonical="1.0261644360299785e-07" sigma-bias-instability="6.093047721956355e-08" sigma-total="7.252638309398415e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.0256030582638544e-06" sigma-stand="1.1361127498775814e-05" bound="5.084632362391554e-08" sigma-canonical="1.1567239515589351e-05" sigma-bias-instability="1.9724861221588805e-06" sigma-total="1.1576604907254524e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="6.551684574603787e-07" sigma-stand="6.689414897305344e-06" bound="5.98184206954553e-05" sigma-canonical="7.407157604811138e-06" sigma-bias-instability="1.260049573005778e-06" sigma-total="6.838511702291204e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="1.1293840557857185e-07" sigma-stand="2.091654345129857e-07" bound="8.898117244965487e-10" sigma-canonical="6.066972909776687e-07" sigma-bias-instability="3.930384187221821e-07" sigma-total="4.593304486328655e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="7.279269565793016e-07" sigma-stand="7.762477000080603e-06" bound="8.900087879193215e-05" sigma-canonical="7.973377665609453e-06" sigma-bias-instability="1.3937458871171965e-06" sigma-total="7.920129697722838e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="6.875060083384442e-07" sigma-stand="6.5658111347955366e-06" bound="9.55419250256974e-08" sigma-bias-instability="1.3163527804054607e-06" sigma-total="6.731665842255369e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="6.747018415583279e-07" sigma-stand="1.0674257031256776e-05" bound="6.668451397985614e-08" sigma-bias-instability="1.291836924283237e-06" sigma-total="1.0773292365070135e-05"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8213172157929304e-08" sigma-stand="3.12268005617886e-08" bound="1.2127211970368014e-10" sigma-canonical="1.0705806970313014e-07" sigma-bias-instability="6.366736697283834e-08" sigma-total="7.321452267572438e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7802570331109863e-08" sigma-stand="3.828801371561066e-08" bound="7.467089086546196e-11" sigma-canonical="1.0705806237611595e-07" sigma-bias-instability="6.217230883937139e-08" sigma-total="7.51551694236603e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7815824601019777e-08" sigma-stand="3.8615492818734526e-08" bound="6.253259246371515e-11" sigma-canonical="1.0705806370232038e-07" sigma-bias-instability="6.170717423132428e-08" sigma-total="7.494221269393538e-08"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="6.747018415583277e-07" sigma-stand="1.0674257031256774e-05" bound="6.668451397985613e-08" sigma-canonical="1.0760791894729707e-05" sigma-bias-instability="1.2918369242832366e-06" sigma-total="1.0773292365070132e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="6.875059692963509e-07" sigma-stand="6.565810884784098e-06" bound="9.554191832121554e-08" sigma-canonical="6.327924698512122e-06" sigma-bias-instability="1.316352705652414e-06" sigma-total="6.731665579798649e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="1.115988400026087e-07" sigma-stand="1.8751104821998667e-07" bound="4.3521061792714743e-10" sigma-canonical="6.833293344917758e-07" sigma-bias-instability="3.956274186544792e-07" sigma-total="4.518138429549195e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="6.499246373086642e-07" sigma-stand="7.652758494557051e-06" bound="5.93633130903962e-05" sigma-canonical="7.845321266487256e-06" sigma-bias-instability="1.2598731176190445e-06" sigma-total="7.782955407985776e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="6.955175621419517e-07" sigma-stand="4.501317761995784e-06" bound="5.9363295271549806e-05" sigma-bias-instability="1.348254592738514e-06" sigma-total="4.750094390698684e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="7.191952747414343e-07" sigma-stand="8.319497505162009e-06" bound="2.3319601062157446e-08" sigma-bias-instability="1.3941536250171134e-06" sigma-total="8.466105652054886e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.7604510689605154e-08" sigma-stand="2.979908885684316e-08" bound="5.851888444601687e-11" sigma-canonical="1.205805842549397e-07" sigma-bias-instability="6.204427150147077e-08" sigma-total="7.104502881600286e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7326336376031962e-08" sigma-stand="3.451971954164201e-08" bound="5.850692362184428e-11" sigma-canonical="1.2058057926925983e-07" sigma-bias-instability="6.170203146951468e-08" sigma-total="7.279391222426508e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.8252483074895926e-08" sigma-stand="3.745499234234138e-08" bound="6.363717557992046e-11" sigma-canonical="1.205805734667105e-07" sigma-bias-instability="6.472126345737465e-08" sigma-total="7.697318710618078e-08"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.0167244106626237e-06" sigma-stand="1.1760684959611002e-05" bound="3.296612356395865e-08" sigma-canonical="1.2044205031052558e-05" sigma-bias-instability="1.970911201101502e-06" sigma-total="1.196795430343403e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="6.955010276748153e-07" sigma-stand="4.501715924713174e-06" bound="5.936329526977671e-05" sigma-canonical="5.071695022933802e-06" sigma-bias-instability="1.3482225408230559e-06" sigma-total="4.750460184644882e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="1.1167566443642942e-07" sigma-stand="2.091722760261534e-07" bound="1.3063728895816329e-09" sigma-canonical="6.308814505306041e-07" sigma-bias-instability="3.943448080093066e-07" sigma-total="4.601438065313671e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="7.196877054017034e-07" sigma-stand="7.763076429590206e-06" bound="8.878476820039728e-05" sigma-canonical="7.959668761078536e-06" sigma-bias-instability="1.3934545695344813e-06" sigma-total="7.91991298451706e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="6.799276772648313e-07" sigma-stand="6.560372521072966e-06" bound="4.2545457298305884e-08" sigma-bias-instability="1.3164714686814514e-06" sigma-total="6.725614201648226e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="6.671558761261654e-07" sigma-stand="1.067445353064234e-05" bound="8.789204556920704e-08" sigma-bias-instability="1.291742794968635e-06" sigma-total="1.077300582888758e-05"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.800953445152911e-08" sigma-stand="3.12322396409692e-08" bound="6.331804653667559e-11" sigma-canonical="1.1132561675346254e-07" sigma-bias-instability="6.381954062568546e-08" sigma-total="7.329890783514622e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7603523452614444e-08" sigma-stand="3.8287767400343254e-08" bound="1.0347073298981066e-10" sigma-canonical="1.1132560961397976e-07" sigma-bias-instability="6.231803750598392e-08" sigma-total="7.522881741092807e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7616629507957766e-08" sigma-stand="3.861577426072186e-08" bound="9.383444747419079e-11" sigma-canonical="1.1132561045541496e-07" sigma-bias-instability="6.187400987901434e-08" sigma-total="7.503277121021213e-08"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="6.671558761261653e-07" sigma-stand="1.0674453530642339e-05" bound="8.789204556920701e-08" sigma-canonical="1.0754794348824708e-05" sigma-bias-instability="1.2917427949686348e-06" sigma-total="1.0773005828887579e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="6.799275886081309e-07" sigma-stand="6.560371592957849e-06" bound="4.254545208653271e-08" sigma-canonical="6.311475589351343e-06" sigma-bias-instability="1.3164712970249354e-06" sigma-total="6.725613253773167e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.956448828767105e-05" current="1e-10" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.003333332181604043" current="1e-05" limiting-channel="G3" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.3941318815453876" current="4.84813681109536e-06" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.00482554957106874" current="1.454441043328608e-05" limiting-channel="G1" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088768436892846" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333173315658335" current="1e-06" limiting-channel="G3" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
