<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="a3a532e41e23f2c082685489a623f639eb4785497e183cae30e3f0a49da402b8">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="fd28512b8801bdb793e809b3a70018c70bf5d2ed95bc844f77c539a4a682a040" test-date="2026-11-20">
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.53923092081107" noise-sigma="4.474242306928127" condition-number="13.997208811617389" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.42330590765592463" quantisation-floor="7.019006644447716e-173" adequacy-chi2="49.768403823472795" adequacy-dof="105" adequacy-p="0.9999990507390264" adequate="true">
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
      <coefficients>-1.2349037473845008 -0.03823595583507633 0.06599645351536108 -0.1272716671408025 141421.4324390856 -141337.9068539633 60.069397628647465 7.328907438582853 -14.376046928132157 -0.38857821487801675 7.127266279435512 0.004684624420809921 0.04644733843822034 12.684511594058488 -38.20181435620852 0.34369024948268595 38.92779886381362 -1.079153986913732 0.006067744455036714 -13.006402548851618 0.15195802813464626 0.3490097848437783 -0.00154857099100797</coefficients>
      <covariance>
        <row>0.008075049623420613 0.0004787224318601684 0.00013584809647452126 0.000262320529444861 3.101188466941955e-05 7.907686611076575e-05 1.8304582518927845e-05 -0.003178822182108367 0.000123188439112551 0.003814224309003695 -0.003097865234543706 -0.00011100137260842047 -0.003739366960426217 -1.4230690209905056e-05 3.26584502393185e-05 4.5997792008624097e-05 3.0100430657893823e-05 -5.66350763449066e-05 -2.003913701949863e-05 -1.3120401883079432e-05 1.3728569915283097e-06 4.602902992638823e-05 -4.56667679060795e-06</row>
        <row>0.0004787224318601684 0.00020918662591313877 1.6055709495113475e-06 -1.7498228196330614e-05 1.2890123531839096e-05 -1.9932734651670157e-06 1.2931602341379566e-06 -0.0001401683357992113 8.779330410200908e-05 0.0007621026168451823 0.00011745869236376522 -0.0006648976779076909 -0.00010115444677742735 -1.4942645212902324e-06 3.064792541966158e-06 3.962865892283919e-06 2.1527731135865955e-06 -5.078479545692422e-06 -1.947696343661414e-06 -1.2499046916284282e-06 4.879660446632355e-07 3.916021828432633e-06 -3.1084879192177674e-07</row>
        <row>0.00013584809647452126 1.6055709495113475e-06 0.00019846954362858903 -2.170626420913272e-07 -1.985862137755983e-06 8.436018784497466e-06 -1.0687688115580008e-06 -3.820286206360429e-05 0.0013185098690280733 -0.00017269631413210438 2.3353672921818326e-05 0.0005771050872937722 7.97939942414696e-05 -6.329004615887852e-07 1.0438860985224582e-06 2.157613993373512e-06 1.3216219671322152e-06 -2.5172522155586864e-06 -1.0109697680307165e-06 -1.0150661268930152e-06 -7.243866949745532e-08 1.747926055038668e-06 -2.0735865774999306e-07</row>
        <row>0.000262320529444861 -1.7498228196330614e-05 -2.170626420913272e-07 0.00024017767573389066 1.8015251123626756e-06 1.9518487888668904e-06 1.6143272002788044e-06 -0.00014031443136968165 -0.00019618095835773042 0.0015581428293504126 -8.693461514666995e-05 0.0008073738083965918 -1.4446547171000436e-05 -4.513247047474126e-07 1.1637069466507083e-06 1.603769992124969e-06 1.3141320966282503e-06 -2.3515020127998714e-06 -9.557280601025204e-07 -5.003413760261277e-07 -7.475936542692562e-07 2.015169131657783e-06 -7.150958837260354e-07</row>
        <row>3.101188466941955e-05 1.2890123531839096e-05 -1.985862137755983e-06 1.8015251123626756e-06 2.0965099197210395 -0.2257570991302704 0.18970808714850157 7.526604635821807e-05 -0.00020612820105691483 0.00010248825430720022 0.00012629647854500145 -0.00015999295343108356 3.016528423183736e-05 -0.2735605886249694 0.45040718623081316 0.6729177106659955 0.36894235944079984 -0.8007986056603574 -0.349155087190183 -0.19542329328864674 0.03699295668982053 0.6459173115615955 -0.045002698741751265</row>
        <row>7.907686611076575e-05 -1.9932734651670157e-06 8.436018784497466e-06 1.9518487888668904e-06 -0.2257570991302704 2.094394375853063 0.2504774903886545 -0.00014538957298896967 0.0002320106696110358 0.00011352829023336292 -6.171215455464967e-05 -0.00015434152872701096 3.757371947961665e-05 -0.19592933377168265 0.3428027653424086 0.6255264537270546 0.41964262551279957 -0.7631252335487714 -0.2618619880087147 -0.27857352282030456 0.012983156522488448 0.5214970738354142 -0.06213969590446655</row>
        <row>1.8304582518927845e-05 1.2931602341379566e-06 -1.0687688115580008e-06 1.6143272002788044e-06 0.18970808714850157 0.2504774903886545 2.676981008658961 -1.08387184874702e-05 -5.28884042570775e-06 0.0002598729950300485 9.872479296721357e-06 -0.0002518808316546124 1.2950941840932481e-05 -0.04682136548364961 0.15800611474573423 0.1051167602191376 0.17488088801690288 -0.28192925600801166 -0.0738595648243253 -0.06221448654156034 -0.12646969350863121 0.22508150841753513 -0.1531844670965679</row>
        <row>-0.003178822182108367 -0.0001401683357992113 -3.820286206360429e-05 -0.00014031443136968165 7.526604635821807e-05 -0.00014538957298896967 -1.08387184874702e-05 0.058915297126224495 0.009681628179293177 -0.03478114571139103 -0.013240696675881403 0.018298515280695683 -0.006118881963769 1.7769302565060014e-05 -4.025145436247724e-05 -2.7022470088299162e-05 -1.2826765924646915e-05 4.53491549290884e-05 8.187014761330224e-06 1.3749274438782743e-05 -1.2688010843938899e-05 -2.337345086955038e-05 2.768335901823689e-06</row>
        <row>0.000123188439112551 8.779330410200908e-05 0.0013185098690280733 -0.00019618095835773042 -0.00020612820105691483 0.0002320106696110358 -5.28884042570775e-06 0.009681628179293177 0.42060540348813547 0.11443782621779572 0.01807972166742965 -0.10967293876716382 -0.029999765740792297 -4.773599910542345e-06 2.7110131550407777e-05 5.4366682333475983e-05 -4.5304471794584796e-05 -5.849055367544379e-05 -4.417442678518579e-05 -3.344299886834126e-06 3.5537980902315414e-06 3.951444652074238e-05 1.5027188724990547e-08</row>
        <row>0.003814224309003695 0.0007621026168451823 -0.00017269631413210438 0.0015581428293504126 0.00010248825430720022 0.00011352829023336292 0.0002598729950300485 -0.03478114571139103 0.11443782621779572 0.6554537824650006 0.004983763406257611 -0.07058914042309276 -0.10972121623506412 -3.322295119192466e-05 8.078793181511214e-05 0.00018847022769164336 4.478460156509169e-05 -0.00026176579731275684 -8.752891116012789e-05 -2.857672008358671e-05 7.055234854717873e-06 0.00014456148141837205 -1.1354552375307561e-05</row>
        <row>-0.003097865234543706 0.00011745869236376522 2.335367292181833e-05 -8.693461514666995e-05 0.00012629647854500145 -6.171215455464967e-05 9.872479296721357e-06 -0.013240696675881403 0.01807972166742965 0.004983763406257611 0.11159362274378162 -0.020510039560073946 -0.0209533979830475 -9.434928228865948e-06 2.5774440905086042e-05 1.774772858749703e-05 2.104534240939772e-05 -2.9273175099942913e-05 -5.661782110929559e-06 -3.0992767313779685e-05 7.1739017644674666e-06 1.6566969826776897e-05 -2.3933585846622196e-06</row>
        <row>-0.00011100137260842047 -0.0006648976779076909 0.0005771050872937722 0.0008073738083965918 -0.00015999295343108356 -0.00015434152872701096 -0.0002518808316546124 0.018298515280695683 -0.10967293876716382 -0.07058914042309276 -0.020510039560073946 0.6361959438704075 -0.005240939372666965 4.488888033725763e-05 -0.00010651657680787126 -0.0002552853393175747 -7.75763353227943e-05 0.00031468098937976796 0.00015802247058226208 4.3042314582909044e-05 -8.486042572586699e-05 -0.00023316966934563033 9.819888044570233e-06</row>
        <row>-0.003739366960426217 -0.00010115444677742734 7.97939942414696e-05 -1.4446547171000433e-05 3.016528423183736e-05 3.757371947961665e-05 1.2950941840932481e-05 -0.006118881963769 -0.029999765740792297 -0.10972121623506412 -0.0209533979830475 -0.005240939372666965 0.16454598462052278 -9.264873505643873e-06 1.7928709389878252e-05 6.228559373637861e-06 2.0290407738331238e-05 -3.508578362682834e-06 1.3923886429170392e-05 -5.0826790031905255e-06 8.434034269242252e-07 -1.0892984581000853e-05 -3.755801499453477e-06</row>
        <row>-1.4230690209905056e-05 -1.4942645212902324e-06 -6.329004615887852e-07 -4.513247047474126e-07 -0.2735605886249694 -0.19592933377168265 -0.04682136548364961 1.7769302565060014e-05 -4.773599910542345e-06 -3.322295119192466e-05 -9.434928228865948e-06 4.488888033725763e-05 -9.264873505643873e-06 0.08322094194796355 -0.11279427485559607 -0.1966931068571223 -0.10561554716274775 0.21431246297261866 0.10204216979966435 0.04872277898185225 0.004851944852952915 -0.17565436641021487 0.011126970421310244</row>
        <row>3.26584502393185e-05 3.064792541966158e-06 1.0438860985224582e-06 1.1637069466507083e-06 0.45040718623081316 0.3428027653424086 0.15800611474573423 -4.025145436247724e-05 2.7110131550407777e-05 8.078793181511214e-05 2.5774440905086042e-05 -0.00010651657680787126 1.7928709389878252e-05 -0.11279427485559607 0.6527186746022388 0.9576761701262151 0.3700404001861916 -0.9333949048839816 -0.7375884920549431 -0.1239577677761217 -0.10348071922390933 0.5485066760259082 -0.03952600221933601</row>
        <row>4.5997792008624097e-05 3.962865892283919e-06 2.157613993373512e-06 1.603769992124969e-06 0.6729177106659955 0.6255264537270546 0.10511676021913756 -2.7022470088299162e-05 5.4366682333475983e-05 0.00018847022769164336 1.774772858749703e-05 -0.0002552853393175747 6.228559373637862e-06 -0.19669310685712227 0.9576761701262151 9.661837309176589 1.1483308351478543 -6.6660835002456515 -8.093325094548788 -0.19675625846231612 -3.605960248555991 5.084439374293671 -0.13124276097228768</row>
        <row>3.0100430657893823e-05 2.1527731135865955e-06 1.3216219671322152e-06 1.3141320966282503e-06 0.36894235944079984 0.41964262551279957 0.17488088801690288 -1.2826765924646915e-05 -4.5304471794584796e-05 4.478460156509169e-05 2.104534240939772e-05 -7.75763353227943e-05 2.0290407738331238e-05 -0.10561554716274775 0.3700404001861916 1.1483308351478543 0.6141506676251638 -0.8982182635808774 -0.9022105932856409 -0.10512953867032762 -0.33860455248485816 0.7054481480993235 -0.04423731539794609</row>
        <row>-5.66350763449066e-05 -5.078479545692422e-06 -2.5172522155586864e-06 -2.3515020127998714e-06 -0.8007986056603574 -0.7631252335487714 -0.28192925600801166 4.53491549290884e-05 -5.849055367544379e-05 -0.00026176579731275684 -2.9273175099942913e-05 0.00031468098937976796 -3.5085783626828346e-06 0.21431246297261866 -0.9333949048839816 -6.6660835002456515 -0.8982182635808774 5.767411762977575 5.669786636857245 0.2310663185673393 2.3279359060449085 -3.8400777961259034 0.1242162237177262</row>
        <row>-2.003913701949863e-05 -1.947696343661414e-06 -1.0109697680307165e-06 -9.557280601025204e-07 -0.349155087190183 -0.2618619880087147 -0.07385956482432528 8.187014761330224e-06 -4.4174426785185786e-05 -8.752891116012789e-05 -5.661782110929559e-06 0.00015802247058226208 1.392388642917039e-05 0.10204216979966435 -0.7375884920549431 -8.093325094548788 -0.9022105932856409 5.669786636857245 7.364425173263396 0.10575833052131496 3.0767765894293433 -4.159245477764385 0.07199001861528821</row>
        <row>-1.3120401883079432e-05 -1.2499046916284282e-06 -1.0150661268930152e-06 -5.003413760261277e-07 -0.19542329328864674 -0.27857352282030456 -0.06221448654156034 1.3749274438782743e-05 -3.344299886834126e-06 -2.857672008358671e-05 -3.0992767313779685e-05 4.3042314582909044e-05 -5.0826790031905255e-06 0.04872277898185225 -0.1239577677761217 -0.19675625846231612 -0.10512953867032762 0.2310663185673393 0.10575833052131496 0.11207642873461465 -0.003295676185973243 -0.1687851200151679 0.015463680719373362</row>
        <row>1.3728569915283097e-06 4.879660446632354e-07 -7.243866949745531e-08 -7.475936542692563e-07 0.036992956689820514 0.012983156522488446 -0.12646969350863121 -1.2688010843938899e-05 3.5537980902315418e-06 7.0552348547178785e-06 7.173901764467467e-06 -8.486042572586699e-05 8.434034269242247e-07 0.004851944852952914 -0.10348071922390933 -3.605960248555991 -0.33860455248485816 2.3279359060449085 3.0767765894293433 -0.003295676185973243 2.018272867833367 -1.9744577875616438 0.03480627528760029</row>
        <row>4.602902992638823e-05 3.916021828432633e-06 1.747926055038668e-06 2.015169131657783e-06 0.6459173115615955 0.5214970738354142 0.22508150841753513 -2.337345086955038e-05 3.951444652074238e-05 0.00014456148141837205 1.6566969826776897e-05 -0.00023316966934563033 -1.0892984581000853e-05 -0.17565436641021487 0.5485066760259082 5.084439374293671 0.7054481480993235 -3.8400777961259034 -4.159245477764385 -0.1687851200151679 -1.9744577875616438 3.3887764736037327 -0.11038492353308642</row>
        <row>-4.56667679060795e-06 -3.1084879192177674e-07 -2.0735865774999306e-07 -7.150958837260354e-07 -0.045002698741751265 -0.06213969590446655 -0.1531844670965679 2.768335901823689e-06 1.5027188724990547e-08 -1.1354552375307563e-05 -2.3933585846622196e-06 9.819888044570233e-06 -3.755801499453477e-06 0.011126970421310244 -0.03952600221933601 -0.13124276097228768 -0.04423731539794609 0.1242162237177262 0.07199001861528821 0.015463680719373362 0.03480627528760029 -0.11038492353308642 0.09543503195696605</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="14.54281071769996" rms-held-out="15.459991944327303" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="13.711478918090554" rms-held-out="17.46799881301498" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.538303300165213" rms-held-out="4.558546639277347" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.5877550570415995" rms="4.2271806215346395" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.8494092093914487" rms="4.8944122226268405" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.1421747500801791" rms="4.249375090476288" flagged="false"/>
        <position-residual position="S04" samples="200" mean="1.025010459793691" rms="4.710684286033873" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9575625003146797" rms="4.2795473992011" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.6097968865918446" rms="4.399002982824301" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.38763268934823536" rms="4.597851030845969" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.20039827923343267" rms="4.418929108994587" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.11567309476412646" rms="4.364089855267914" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.9349887044262477" rms="4.247187761025485" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.6894196627993843" rms="4.600782484692623" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.08508148650652103" rms="4.451181175749438" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.2746121733881548" rms="4.376001239233482" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.5297961472655697" rms="4.7685908775714285" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.2791342524077578" rms="4.6671930462395945" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.6897259562864475" rms="4.14865302173793" flagged="false"/>
        <position-residual position="S17" samples="200" mean="-0.034828093849945674" rms="4.510965860669001" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.2982555048639304" rms="4.886978242859448" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.11391840499957961" rms="4.600407851810277" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.377654183307345" rms="4.60532546973279" flagged="false"/>
        <position-residual position="S21" samples="200" mean="0.7308890666731989" rms="4.281424859527774" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.17693702472974904" rms="4.449503535308203" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.020364438321945677" rms="4.555040033890827" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.5775383462399848" rms="4.464339317455339" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.07361680102258106" rms="4.538842237428911" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.24294103454121796" rms="4.476194854714494" flagged="false"/>
        <position-residual position="D003" samples="360" mean="0.5229211647238117" rms="4.4835457079941525" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.39326254891057033" rms="4.327796885564655" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.583494987746235" rms="4.3454038687049525" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.18212429498089477" rms="4.230109825826089" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.13070708775194362" rms="4.571805170410898" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.3330347268492915" rms="4.498030085454771" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="0.3642718831597449" rms="4.663321446794258" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.7598340781605657" rms="4.484561429923416" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.05362977389449952" rms="4.4560398945634665" flagged="false"/>
        <position-residual position="D012" samples="360" mean="0.21059587659692625" rms="4.494172261991544" flagged="false"/>
        <position-residual position="D013" samples="120" mean="1.4606925071857404" rms="4.87364021258743" flagged="false"/>
        <position-residual position="D014" samples="120" mean="1.0071076618332881" rms="5.0473273118132465" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.46622401889180765" rms="4.736407359718663" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.3731608383823186" rms="4.0252030640775125" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.19449039896426257" rms="4.604137730845946" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.606249611470048" rms="4.529119103208947" flagged="false"/>
        <position-residual position="D019" samples="360" mean="-0.6427234600123484" rms="4.313915700925071" flagged="false"/>
        <position-residual position="D020" samples="360" mean="0.17540673476469237" rms="4.405447818996774" flagged="false"/>
        <position-residual position="D021" samples="120" mean="1.0095533375861123" rms="4.620097666909942" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.1271873099321965" rms="4.470462704357803" flagged="false"/>
        <position-residual position="D023" samples="60" mean="2.5410117335850373" rms="5.550435274691038" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-2.959327452874277" rms="5.342706743466744" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.028526300304292818" rms="4.671390648152698" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.03362476083566435" rms="4.474905095286478" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.1361705511517357" rms="4.252716102133935" flagged="false"/>
        <position-residual position="D028" samples="360" mean="0.0025734480877872556" rms="4.629826760420018" flagged="false"/>
        <position-residual position="D029" samples="120" mean="1.7516103133093566" rms="4.663953107473053" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-1.8624243838712573" rms="5.12051978502316" flagged="false"/>
        <position-residual position="D031" samples="60" mean="2.1811531868879683" rms="5.366959371990544" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-2.6113090763101354" rms="4.824065647708927" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="0.6646481400555482" rms="4.50322375339365" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.3769597021650508" rms="4.475657430811187" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.03327426628903751" rms="4.509282990453779" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.7999472657121345" rms="4.787992733574281" flagged="false"/>
        <position-residual position="D037" samples="120" mean="1.0283566425622013" rms="4.848469990332001" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-1.4494694626170457" rms="4.595130618226693" flagged="false"/>
        <position-residual position="D039" samples="60" mean="2.8834684246371864" rms="5.476087556447205" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-1.293523972657411" rms="4.858021974213573" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="0.17736758595059143" rms="4.358304052880166" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="-0.37824483938913955" rms="4.429660169155275" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.0863214708754505" rms="4.344124944592827" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.3776714006980235" rms="4.63918936957449" flagged="false"/>
        <position-residual position="D045" samples="120" mean="2.164568687141127" rms="5.109991113693604" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-1.3075817517368975" rms="4.599151432347927" flagged="false"/>
        <position-residual position="D047" samples="60" mean="1.5455006065155885" rms="5.150774817844016" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-2.394126750970983" rms="5.3370214662549404" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.017970920892459663" rms="4.573460512368807" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.01678639979949903" rms="4.544570326598217" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.22829981401959643" rms="4.413103210733663" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.5528769490566106" rms="4.648555207386249" flagged="false"/>
        <position-residual position="D053" samples="120" mean="-0.48308298581226694" rms="4.902915774800674" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.13180535335840204" rms="4.962228088844139" flagged="false"/>
        <position-residual position="D055" samples="60" mean="1.2374844115620647" rms="4.564407721671264" flagged="false"/>
        <position-residual position="D056" samples="60" mean="1.1588506800129466" rms="4.271403799628096" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="-0.1403281894963584" rms="4.517742407902352" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.348813947828603" rms="4.573521827027887" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.03298069574520923" rms="4.447892661520915" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.7536598371225409" rms="4.792644022080729" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.19536599959246814" rms="4.313687365444805" flagged="false"/>
        <position-residual position="D062" samples="120" mean="0.19017554126912728" rms="4.224352940751215" flagged="false"/>
        <position-residual position="D063" samples="60" mean="-0.1301242167246528" rms="4.92029811420536" flagged="false"/>
        <position-residual position="D064" samples="60" mean="-0.14846000709803775" rms="4.423489278214815" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="-0.1477165866035648" rms="4.490179137282054" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="-0.005391590453655226" rms="4.6392026048679575" flagged="false"/>
        <position-residual position="D067" samples="360" mean="0.5531364223643322" rms="4.47303984729885" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.1287881695316173" rms="4.452814440389443" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.5599002936214674" rms="4.709533745559439" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.15743784728692845" rms="4.645528656845676" flagged="false"/>
        <position-residual position="D071" samples="60" mean="-0.07122310984414071" rms="5.091804714295784" flagged="false"/>
        <position-residual position="D072" samples="60" mean="-0.23896225728094578" rms="4.157051052556745" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="0.5451801141462056" rms="4.556000124717918" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.3333598871522554" rms="4.523836941375286" flagged="false"/>
        <position-residual position="D075" samples="360" mean="-0.37372351146041183" rms="4.177204853666061" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.17614366507041268" rms="4.362038681712541" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.7811988506582566" rms="4.181633405272447" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.10510376782622188" rms="4.637403946196074" flagged="false"/>
        <position-residual position="D079" samples="60" mean="-0.17129273078171536" rms="3.8591613802597537" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.03666569973574951" rms="3.7331908290285005" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="0.2276509068903394" rms="4.584460444406509" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="-0.21661255864305762" rms="4.597457361731251" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.2169371732581027" rms="4.483204167625088" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.6642368013977915" rms="4.865080346505125" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.17093488675935475" rms="4.641022127190026" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-1.2090025633064272" rms="3.928624952345469" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.38395704957909516" rms="4.301674927692676" flagged="false"/>
        <position-residual position="D088" samples="60" mean="-0.1483222061895617" rms="3.9354972931638295" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.5143629209978826" rms="4.589584765240284" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="0.3777956127687503" rms="4.524412087622985" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.6440829420898808" rms="4.501729631645495" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.9570152262458578" rms="4.530560638165435" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.3619306969922036" rms="5.028390024574738" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.30682255764259025" rms="4.633503208104051" flagged="false"/>
        <position-residual position="D095" samples="60" mean="0.052200129139237106" rms="4.499103919481039" flagged="false"/>
        <position-residual position="D096" samples="60" mean="0.10890848533017561" rms="3.7085652601188186" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="0.7189665608335992" rms="4.485921405038901" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.23236279358674983" rms="4.471526009076804" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.4342582935109571" rms="4.5368454264131515" flagged="false"/>
        <position-residual position="D100" samples="360" mean="0.24957155689350063" rms="4.6459139397510985" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.3639628600725704" rms="5.156021567081682" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.995285248192662" rms="5.259141972044285" flagged="false"/>
        <position-residual position="D103" samples="60" mean="-0.740514998117078" rms="4.400762212192526" flagged="false"/>
        <position-residual position="D104" samples="60" mean="-0.3940295284317372" rms="4.834478646868442" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="6.176338780290415e-06" sigma="4.494388308660992e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.001473834192961e-06" sigma="3.8111039598308116e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-0.00029539460270940933" sigma="6.838854147993032e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.00030043553810273695" sigma="8.183192299213782e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="3.6862584401065864e-07" sigma="7.112344163921538e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.195276330324053e-07" sigma="7.672532562039343e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.806842302602867e-07" sigma="7.252638309398415e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="0.0004250055441525902" sigma="1.1576604907254526e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7851028139521601" sigma="6.838511702291202e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.507770415930318" noise-sigma="4.494261649280592" condition-number="13.997208811617389" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.3082688466012123" quantisation-floor="2.0282212012046805e-174" adequacy-chi2="51.67330343578221" adequacy-dof="105" adequacy-p="0.9999972832326005" adequate="true">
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
      <coefficients>1.000031720352801 -0.0993887168369457 0.019292497803178356 0.136293963272643 -107.3766057215375 -74.94464556240243 200050.5959055856 0.03245997259767236 0.20327380025640596 0.42612380400854927 0.07186212967102722 0.08191212588 -11.673870966275874 -0.2223698982776337 -0.015739756585693317 0.05619319301177537 0.5074561846573751 -0.2845097341089591 -0.21564069219835483 -0.11692039088516311 -0.5052760192037052 0.2668906693193307 27.414296883161384</coefficients>
      <covariance>
        <row>0.008443652341484618 0.0005947413651623016 0.00016501908994563837 0.00022770427738739822 -2.436431594753826e-05 4.313085538697976e-06 -1.7527570754110918e-05 -0.002972844347103823 0.0015022140820613473 0.003174340805323166 -0.0028308465169549143 -0.0004664866867475693 -0.0034656988567098447 -4.340025344126864e-06 -1.1361321198644367e-06 5.358154649184748e-06 1.6767848788266645e-05 -1.2918927796542184e-05 -7.188843739817429e-06 -1.0676760112889988e-06 -9.319854806703818e-06 1.1692714999712561e-05 2.3537246906235742e-06</row>
        <row>0.0005947413651623016 0.000246867616886652 -6.396093866017181e-07 -1.6456276847066335e-05 1.385117582573665e-06 -1.0620470757121772e-07 -5.622884110043018e-06 0.00023088838091345768 0.00023487924958930548 0.0006583175863993668 0.00018864337915308502 -0.0006636923995131279 -0.00022138538429041765 -5.284129861186536e-07 1.605808865179091e-08 3.795328420359817e-07 -2.315854233229599e-07 -1.953677615210353e-07 -8.035179405024699e-07 3.143850465366609e-08 -7.236310465447354e-08 3.928413707056064e-07 9.78386359571765e-08</row>
        <row>0.00016501908994563837 -6.396093866017181e-07 0.00020394597727908657 -6.289277402907378e-08 -4.4307293042972925e-07 4.602286658726047e-06 4.943662088549218e-07 -5.0517403575077156e-05 0.001231951149173256 -0.00029218009821231687 1.933469908755424e-05 0.000635825857335929 -1.5303679586823602e-06 -2.2476450941668024e-09 -4.809766029716023e-07 3.778760192230526e-07 2.2422099837492667e-07 -5.664949263470106e-07 -2.476676064083483e-07 -4.78194781475794e-07 -1.3213930964582808e-07 -2.428441133712114e-07 -4.716117694353773e-09</row>
        <row>0.00022770427738739822 -1.6456276847066335e-05 -6.289277402907378e-08 0.0002145232598062564 -9.266187934192633e-08 -4.1153760900555744e-07 1.2532658498535576e-05 -0.0001631764171402245 -0.00012320421980688853 0.0013805682788197945 -2.8775114583694117e-05 0.000653848376526024 -4.816609813677752e-05 1.1375185439136474e-07 4.539243698659273e-09 -5.188212080802119e-07 -5.4080032858897346e-08 -9.084446012587625e-08 -1.2252724490489904e-07 1.7994434840647402e-09 -3.139993411328601e-07 -1.480812717836314e-07 -4.492082169811112e-07</row>
        <row>-2.436431594753826e-05 1.385117582573665e-06 -4.4307293042972925e-07 -9.266187934192633e-08 1.8131168827212836 -0.2813524334900674 0.38534275389813205 8.743543251479201e-06 -5.6916344403686615e-05 -0.00018051939550428294 3.370268751040376e-06 6.874897431119189e-05 -2.2268315221472488e-05 0.1509426055466274 0.06976857757038728 -0.15454558004036645 -1.0664360079725257 0.6816206553174827 0.21881113535055532 0.07098727157175301 0.5879722095969148 -0.6106668342644871 -0.09544194244340956</row>
        <row>4.313085538697976e-06 -1.0620470757121772e-07 4.602286658726047e-06 -4.1153760900555744e-07 -0.2813524334900674 4.644966620799149 -0.08447721175517289 -7.475106660957285e-07 3.202223208989231e-05 2.602862529570929e-05 2.6762674639573343e-06 -0.0004975916873378401 2.2791231644601575e-06 -0.037158421417923415 -0.10248004873431818 0.039188093247144846 0.17825428356775935 -0.1263195435092632 -0.055433169847675025 -0.11349985746438535 -0.09938692576777507 0.014760580359649719 0.02143046989566305</row>
        <row>-1.7527570754110918e-05 -5.622884110043018e-06 4.943662088549218e-07 1.2532658498535576e-05 0.38534275389813205 -0.08447721175517289 2.5107593171302693 -1.0775281115619306e-06 -1.6093424117267734e-05 -2.5581457292225535e-05 -7.692227548143156e-07 3.827249671358753e-05 -0.00023512126001333858 0.1014436919760243 0.02114507216150715 -0.1665784058965046 -0.29201197008669655 0.22673593016820584 0.1326927782832321 0.021587670112729773 0.09222822658022707 -0.20515656022003675 -0.12719191733991697</row>
        <row>-0.002972844347103823 0.00023088838091345768 -5.0517403575077156e-05 -0.0001631764171402245 8.743543251479201e-06 -7.475106660957284e-07 -1.0775281115619306e-06 0.15451714335131947 -0.031008365807922336 -0.09734944889886638 -0.048035607772494104 0.06703653879989291 -0.007579905629763702 -1.0585533199509333e-07 2.8563675145944346e-06 -4.614117372305084e-05 -1.3193833529119445e-05 1.648432765356672e-05 3.1061050926237775e-05 1.4720364801932312e-07 2.2354896936167848e-05 -2.7939238876251643e-05 1.4191571733623925e-06</row>
        <row>0.0015022140820613473 0.00023487924958930548 0.001231951149173256 -0.00012320421980688853 -5.6916344403686615e-05 3.202223208989231e-05 -1.6093424117267734e-05 -0.031008365807922336 0.32347686143752347 0.10592729196360916 -0.0012036206836876712 -0.08636700314398921 -0.012223930799504871 -1.0443883655912514e-05 -2.972108609163339e-05 2.802174743106295e-05 4.1627572966505824e-05 -0.00012638255232011076 -5.904052834955704e-05 -6.116598237466664e-06 -2.4477109665078616e-05 5.8357011666326586e-05 7.714542442973634e-06</row>
        <row>0.003174340805323166 0.0006583175863993668 -0.00029218009821231687 0.0013805682788197945 -0.00018051939550428294 2.602862529570929e-05 -2.5581457292225538e-05 -0.09734944889886638 0.10592729196360916 0.6500683841854397 0.020034834747149517 -0.16248109758746462 -0.0482123678424011 -3.740590188354003e-05 -1.578735622194983e-05 2.1924220503612764e-05 0.00013396494317832213 -0.00013621610765758815 -0.00021917837549017657 -7.446905559027331e-06 -8.897457552381335e-05 0.0001488308159667638 2.2865702826545818e-05</row>
        <row>-0.0028308465169549143 0.00018864337915308502 1.933469908755424e-05 -2.8775114583694117e-05 3.370268751040376e-06 2.6762674639573343e-06 -7.692227548143155e-07 -0.048035607772494104 -0.001203620683687671 0.020034834747149517 0.13957104336753295 -0.03953889712998664 -0.014377691637247033 -1.7010854063781787e-06 -2.56446175972803e-07 1.0329406229933347e-05 -7.56836893955501e-06 5.5414985530197235e-06 -2.808117949143037e-06 -1.2435632333264544e-07 -3.1598927655048844e-05 5.426641120075682e-06 2.406058499483096e-06</row>
        <row>-0.0004664866867475693 -0.0006636923995131279 0.000635825857335929 0.000653848376526024 6.874897431119189e-05 -0.0004975916873378401 3.827249671358753e-05 0.06703653879989291 -0.08636700314398921 -0.16248109758746462 -0.03953889712998664 0.5800896460243029 -0.003469678647014287 1.564584205087434e-05 7.010203255017573e-06 -7.715632961886208e-05 -5.225416182789322e-05 6.657479224673301e-05 0.00011618458335585036 -9.369675203030866e-08 4.18423561481316e-05 -0.00022746967448908812 -5.8679029441081575e-06</row>
        <row>-0.0034656988567098447 -0.00022138538429041765 -1.5303679586823602e-06 -4.816609813677751e-05 -2.2268315221472488e-05 2.2791231644601575e-06 -0.00023512126001333858 -0.007579905629763702 -0.012223930799504871 -0.0482123678424011 -0.014377691637247033 -0.003469678647014287 0.09215849723975068 -3.5717692725819643e-06 -1.7971251401091415e-07 -1.595230796804265e-05 1.649738906749291e-05 9.898523088252523e-06 1.8412675354618653e-05 -1.0388815101274767e-06 -6.737634907165235e-06 -4.100050472262711e-06 -1.915531714929182e-05</row>
        <row>-4.340025344126864e-06 -5.284129861186536e-07 -2.2476450941668024e-09 1.1375185439136474e-07 0.1509426055466274 -0.037158421417923415 0.1014436919760243 -1.0585533199509333e-07 -1.0443883655912514e-05 -3.740590188354003e-05 -1.7010854063781787e-06 1.564584205087434e-05 -3.5717692725819643e-06 0.12967541149227937 0.009200714556497541 -0.15029162066406768 -0.20227067280102864 0.1794157479677908 0.1445540229208262 0.00909592160223726 0.1537816765825947 -0.17031985088849053 -0.025595363425142344</row>
        <row>-1.1361321198644367e-06 1.6058088651790912e-08 -4.809766029716023e-07 4.539243698659273e-09 0.06976857757038728 -0.10248004873431818 0.02114507216150715 2.8563675145944346e-06 -2.972108609163339e-05 -1.578735622194983e-05 -2.5644617597280304e-07 7.010203255017573e-06 -1.7971251401091407e-07 0.009200714556497541 0.3030076039002358 0.26779278803150447 -0.04419309879168518 -0.24620517219844273 -0.26377408058093926 -0.02593509104049277 0.024639029184865404 0.05104800780097549 -0.005313655218132946</row>
        <row>5.358154649184748e-06 3.795328420359817e-07 3.778760192230525e-07 -5.188212080802119e-07 -0.15454558004036645 0.039188093247144846 -0.16657840589650463 -4.614117372305084e-05 2.802174743106295e-05 2.1924220503612743e-05 1.0329406229933347e-05 -7.715632961886208e-05 -1.595230796804265e-05 -0.15029162066406768 0.26779278803150447 7.7363593727776125 0.6735268290042864 -4.885043382530539 -6.274320735544587 -0.06403062337862318 -3.3703149793519063 4.161424073786546 -0.01062011316156326</row>
        <row>1.6767848788266645e-05 -2.315854233229599e-07 2.2422099837492667e-07 -5.4080032858897327e-08 -1.0664360079725257 0.17825428356775935 -0.29201197008669655 -1.3193833529119445e-05 4.1627572966505824e-05 0.00013396494317832213 -7.56836893955501e-06 -5.225416182789322e-05 1.649738906749291e-05 -0.20227067280102864 -0.04419309879168518 0.6735268290042864 0.9604147483594273 -0.74284466200224 -0.6976978671505947 -0.04469536601811723 -0.6710440526475707 0.69816737087304 0.0726582981653199</row>
        <row>-1.2918927796542184e-05 -1.9536776152103536e-07 -5.664949263470106e-07 -9.084446012587637e-08 0.6816206553174827 -0.1263195435092632 0.22673593016820584 1.648432765356672e-05 -0.00012638255232011076 -0.00013621610765758815 5.541498553019724e-06 6.657479224673301e-05 9.898523088252523e-06 0.1794157479677908 -0.24620517219844273 -4.885043382530539 -0.74284466200224 4.17137039357794 4.224863742695211 0.08570804239018036 2.1815025430264603 -2.935680493062289 -0.029795620884440013</row>
        <row>-7.188843739817429e-06 -8.0351794050247e-07 -2.476676064083482e-07 -1.225272449048991e-07 0.21881113535055532 -0.055433169847675025 0.13269277828323212 3.1061050926237775e-05 -5.9040528349557034e-05 -0.00021917837549017654 -2.8081179491430364e-06 0.00011618458335585037 1.8412675354618653e-05 0.1445540229208262 -0.26377408058093926 -6.274320735544587 -0.6976978671505947 4.224863742695211 5.600312830065389 0.0678337019885858 2.7481682900828663 -3.4974384030248005 -0.0065745896359577635</row>
        <row>-1.0676760112889988e-06 3.143850465366609e-08 -4.781947814757941e-07 1.7994434840647402e-09 0.07098727157175301 -0.11349985746438535 0.021587670112729773 1.4720364801932312e-07 -6.116598237466664e-06 -7.446905559027331e-06 -1.2435632333264544e-07 -9.369675203030866e-08 -1.0388815101274767e-06 0.00909592160223726 -0.02593509104049277 -0.06403062337862318 -0.04469536601811723 0.08570804239018036 0.0678337019885858 0.08515961078921565 0.024749902682716343 -0.054771162861070366 -0.005425049671158955</row>
        <row>-9.319854806703818e-06 -7.23631046544736e-08 -1.3213930964582808e-07 -3.1399934113286016e-07 0.5879722095969148 -0.09938692576777507 0.09222822658022709 2.2354896936167848e-05 -2.4477109665078616e-05 -8.897457552381333e-05 -3.1598927655048844e-05 4.1842356148131606e-05 -6.737634907165236e-06 0.15378167658259467 0.024639029184865404 -3.3703149793519063 -0.6710440526475707 2.1815025430264603 2.7481682900828663 0.024749902682716343 2.161965004270648 -2.1567474711374794 -0.021602247283646108</row>
        <row>1.1692714999712561e-05 3.9284137070560646e-07 -2.428441133712114e-07 -1.4808127178363128e-07 -0.6106668342644871 0.014760580359649719 -0.20515656022003675 -2.7939238876251643e-05 5.835701166632658e-05 0.0001488308159667638 5.426641120075682e-06 -0.00022746967448908812 -4.100050472262711e-06 -0.17031985088849053 0.05104800780097549 4.161424073786546 0.69816737087304 -2.935680493062289 -3.4974384030248005 -0.054771162861070366 -2.1567474711374794 2.935031136275008 0.024373536413972937</row>
        <row>2.3537246906235742e-06 9.78386359571765e-08 -4.716117694353773e-09 -4.492082169811112e-07 -0.09544194244340956 0.02143046989566305 -0.12719191733991697 1.4191571733623925e-06 7.714542442973634e-06 2.2865702826545818e-05 2.406058499483096e-06 -5.8679029441081575e-06 -1.915531714929182e-05 -0.025595363425142344 -0.005313655218132946 -0.01062011316156326 0.0726582981653199 -0.029795620884440013 -0.0065745896359577635 -0.005425049671158955 -0.021602247283646108 0.024373536413972937 0.06022369201828756</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="12.767716034675281" rms-held-out="13.60815313478125" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.080358750841595" rms-held-out="14.758870091798178" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.506849224438279" rms-held-out="4.520082560992754" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.08804327552199886" rms="4.220148293409207" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.6739643055731981" rms="3.9108346788360615" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.9448213279878308" rms="5.047837392569282" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.022813707337270284" rms="4.771320096707247" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.43797987178563424" rms="4.665214503973996" flagged="false"/>
        <position-residual position="S06" samples="200" mean="-0.5428771475151599" rms="4.480456516616826" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.08511527249195794" rms="4.210299230412414" flagged="false"/>
        <position-residual position="S08" samples="200" mean="-0.30902774776232134" rms="4.490531499598579" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.6744457215218636" rms="4.7607407019579595" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.16778416341026237" rms="4.251814498010384" flagged="false"/>
        <position-residual position="S11" samples="200" mean="-0.25674203593061573" rms="4.335192207159194" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.42508043839654874" rms="4.457868703664051" flagged="false"/>
        <position-residual position="S13" samples="200" mean="0.3616785935878375" rms="4.197286195276621" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.3621524350803256" rms="4.459924818450933" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.46549083814658565" rms="4.495848832022537" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.08501703607668265" rms="5.184817055251155" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.19430254968071559" rms="4.414901299101989" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.13321603024481554" rms="4.395511518664715" flagged="false"/>
        <position-residual position="S19" samples="200" mean="-0.6518852088740115" rms="4.425576722366102" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.39063337091894645" rms="4.234898987045093" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.048178149210711396" rms="4.593701789848941" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.766847326269744" rms="4.620371177925757" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.1443659035492857" rms="4.4803952408361924" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.7406967266230584" rms="4.403113289574787" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.13102722367088138" rms="4.550711429869248" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.5350207499304602" rms="4.407175589390798" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.24043176910602426" rms="4.074184495500277" flagged="false"/>
        <position-residual position="D004" samples="360" mean="-0.047357363591984836" rms="4.328627894348108" flagged="false"/>
        <position-residual position="D005" samples="120" mean="0.3952165248679904" rms="4.017511271939553" flagged="false"/>
        <position-residual position="D006" samples="120" mean="-0.346209647321885" rms="4.608595971729314" flagged="false"/>
        <position-residual position="D007" samples="60" mean="0.5872978985534303" rms="4.153098758056769" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.14327115310024396" rms="4.400644216514457" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="1.0038309449198106" rms="4.5403632508323435" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.11553638211527684" rms="4.542734205988416" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.623100238395196" rms="4.721763538496339" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.4245025131214959" rms="4.5776186403668815" flagged="false"/>
        <position-residual position="D013" samples="120" mean="1.1335191712313701" rms="4.537407872628916" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-1.1833715975488985" rms="4.703152968988188" flagged="false"/>
        <position-residual position="D015" samples="60" mean="0.4778515424248724" rms="4.667405009603342" flagged="false"/>
        <position-residual position="D016" samples="60" mean="0.14178671213821303" rms="3.945913666375816" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.42936914068461274" rms="4.503631803071423" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.517759636168238" rms="4.475188307172977" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.7617956997456616" rms="4.502898937462935" flagged="false"/>
        <position-residual position="D020" samples="360" mean="0.616734126312231" rms="4.6424917399751315" flagged="false"/>
        <position-residual position="D021" samples="120" mean="0.09784541017118897" rms="4.619263787272974" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.9156267152632864" rms="4.619451376744957" flagged="false"/>
        <position-residual position="D023" samples="60" mean="0.5498887187907542" rms="4.782436267272593" flagged="false"/>
        <position-residual position="D024" samples="60" mean="0.0575553337063468" rms="4.243512876386916" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.2256674861289154" rms="4.353747802546353" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.27354764826422073" rms="4.479076936018648" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.7011780205534315" rms="4.101420156504288" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.6204149758519151" rms="4.527763513154333" flagged="false"/>
        <position-residual position="D029" samples="120" mean="-0.4555382639884584" rms="4.014216891013845" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-1.1232832785968583" rms="4.41551183310955" flagged="false"/>
        <position-residual position="D031" samples="60" mean="-0.3304335786984325" rms="4.442422090041072" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-0.4213609459799841" rms="5.107196741362043" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.09656354716935311" rms="4.399219063762185" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.7120413980919693" rms="4.464942536921761" flagged="false"/>
        <position-residual position="D035" samples="360" mean="-0.3380294431553921" rms="4.526299161928739" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.23868756971205585" rms="4.361703979155829" flagged="false"/>
        <position-residual position="D037" samples="120" mean="-0.5412840119970497" rms="4.261045626105622" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.7835078299976885" rms="4.88053405010708" flagged="false"/>
        <position-residual position="D039" samples="60" mean="0.2558976440341212" rms="4.081648598113152" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-0.827317034243606" rms="4.531215274928287" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="-0.5421176148302038" rms="4.601627249269919" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="0.2506467377061199" rms="4.2734932179205405" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.6560224238201044" rms="4.620841104045731" flagged="false"/>
        <position-residual position="D044" samples="360" mean="0.5519376679003472" rms="4.45199912495119" flagged="false"/>
        <position-residual position="D045" samples="120" mean="-0.6021676278032828" rms="4.53613394339602" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-0.9158391238306649" rms="5.303732571126626" flagged="false"/>
        <position-residual position="D047" samples="60" mean="1.281257217633538" rms="5.0822053542253744" flagged="false"/>
        <position-residual position="D048" samples="60" mean="0.2193479342968203" rms="4.080420468046395" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="0.3413352981551263" rms="4.508260057463162" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.6564941464984955" rms="4.62387143489527" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.30632985511893196" rms="4.451866583637603" flagged="false"/>
        <position-residual position="D052" samples="360" mean="0.005825477503918819" rms="4.762320658255652" flagged="false"/>
        <position-residual position="D053" samples="120" mean="1.234909355592663" rms="4.675789242211755" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.6769364239741265" rms="4.616932919918617" flagged="false"/>
        <position-residual position="D055" samples="60" mean="0.12600245355196193" rms="4.390306694295903" flagged="false"/>
        <position-residual position="D056" samples="60" mean="0.5949563967298559" rms="4.660634180836548" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4889000249557392" rms="4.4896777545662525" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="0.1261396695437469" rms="4.366579960530353" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.09078605482210911" rms="4.434021059162371" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.2265231639084071" rms="4.71963608250436" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.5274855742414459" rms="4.317177229620698" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-1.0971060450366146" rms="4.786560830065764" flagged="false"/>
        <position-residual position="D063" samples="60" mean="-0.9818691892985285" rms="5.113183033691281" flagged="false"/>
        <position-residual position="D064" samples="60" mean="-0.5790556503123696" rms="4.662110111405563" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.6135544200114964" rms="4.533562618335799" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.2453793058575684" rms="4.515435443158896" flagged="false"/>
        <position-residual position="D067" samples="360" mean="0.19835738644906087" rms="4.694373933643745" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.5767375806099153" rms="4.36886503375424" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.371567175432574" rms="4.702655438943948" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.3173491783963982" rms="4.801509635618968" flagged="false"/>
        <position-residual position="D071" samples="60" mean="-0.1183383742463775" rms="4.724647975339323" flagged="false"/>
        <position-residual position="D072" samples="60" mean="-0.30043587659019977" rms="4.473281713239454" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.06422016013311804" rms="4.443498741531233" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.6715137325900287" rms="4.564431366744543" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.6060181982174981" rms="4.603051711901346" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.4731165105695254" rms="4.734888483892914" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.44192179609672166" rms="4.0854276929235365" flagged="false"/>
        <position-residual position="D078" samples="120" mean="1.1244620158395264" rms="4.416344357918783" flagged="false"/>
        <position-residual position="D079" samples="60" mean="0.5226400522515178" rms="4.577293613828257" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.35695948294596747" rms="4.027570641435567" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.3452878909447463" rms="4.589064079175966" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.4975960796309664" rms="4.6452592325035775" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.0331310218462022" rms="4.3716237422756485" flagged="false"/>
        <position-residual position="D084" samples="360" mean="-0.18231679801101563" rms="4.251003398588421" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.19372624627430923" rms="4.428704813703839" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-1.3034246982715558" rms="4.458099040735635" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.6800455847405829" rms="4.018473354887375" flagged="false"/>
        <position-residual position="D088" samples="60" mean="-0.40014507237356156" rms="4.279866971996358" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.2918956817866274" rms="4.573310281509326" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="-0.5096832224207901" rms="4.674542298877937" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.4088039788912283" rms="4.621079114113842" flagged="false"/>
        <position-residual position="D092" samples="360" mean="0.2798783524121973" rms="4.479922804681387" flagged="false"/>
        <position-residual position="D093" samples="120" mean="-0.3735557771578897" rms="4.617472515731418" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.9039487995469244" rms="4.373971411721612" flagged="false"/>
        <position-residual position="D095" samples="60" mean="0.7692538114788476" rms="3.9795776988879035" flagged="false"/>
        <position-residual position="D096" samples="60" mean="0.45399612686014734" rms="5.1077153008482465" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="0.2658486181499029" rms="4.51819345765327" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.9736650052363984" rms="4.558476305968732" flagged="false"/>
        <position-residual position="D099" samples="360" mean="-0.7625111035085865" rms="4.256829514772643" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-1.0019253782447777" rms="4.790325198317148" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.006914485653396696" rms="4.1865011571753" flagged="false"/>
        <position-residual position="D102" samples="120" mean="0.41919459505879786" rms="4.592710227283337" flagged="false"/>
        <position-residual position="D103" samples="60" mean="-0.2525698335375637" rms="4.78839625105879" flagged="false"/>
        <position-residual position="D104" samples="60" mean="-0.34697981242788956" rms="4.309374468000764" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-4.998892913050865e-06" sigma="4.593304486328659e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998734351433678e-06" sigma="3.9590624387817175e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="0.0005367471909985245" sigma="6.731665842255375e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.0003746284369564609" sigma="1.0773292365070133e-05" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-6.812973161040007e-07" sigma="7.321452267572444e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="4.194952447606002e-07" sigma="7.515516942366035e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="2.8311121612509434e-07" sigma="7.494221269393547e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57042169835794" sigma="1.0773292365070135e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5713330739482299" sigma="6.731665579798656e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.504468905299144" noise-sigma="4.439053123112602" condition-number="13.997208811617389" rank="23" n-samples="56280" dof="56257" bias-instability="0.5792385510993796" bias-instability-data="0.5792385510993796" quantisation-floor="3.428423988478659e-170" adequacy-chi2="51.15095882282679" adequacy-dof="105" adequacy-p="0.9999979489678876" adequate="true">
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
      <coefficients>-0.7330021680970873 -0.06105201280800409 -0.07833323552290705 -0.09618646676259524 141341.78904096724 141451.34465103995 -39.27596543060518 4.808799508490346 9.627930389185295 -0.12322578114474785 4.930965197624402 -0.03981988601455994 0.007068087567419774 -11.309943015787772 -34.374441159736456 0.7415069518419322 -33.38954920781357 -1.103061359879776 -0.21279398464491622 -11.267907724109417 0.04738741600527353 0.5060327266452495 0.035359999918522116</coefficients>
      <covariance>
        <row>0.01072892790302739 0.0006426924984920695 0.00021781598393861816 0.000323828721754194 2.2536383102098495e-05 -4.141606219539203e-05 3.2987900141519076e-05 -0.004040328169064536 0.0037095330031099273 0.004332848528980275 -0.003856784480624097 -0.0008469346248448275 -0.004372714531347174 -1.2063899359532781e-05 -4.081145233895431e-05 4.577638569644407e-05 3.192205865019652e-05 -5.912758922332448e-05 -2.2177685000865236e-05 3.7740491468421057e-06 -2.6624534024616745e-06 6.0225268709991744e-05 -8.224193435546072e-06</row>
        <row>0.0006426924984920695 0.0002796456253007322 -4.7596816071285985e-06 -2.18525926974793e-05 1.178813697212131e-05 4.941478490611068e-06 2.4846991502250725e-06 -0.00020912902279413963 0.0007761359454267213 0.0011290042805830775 9.742424231784654e-05 -0.0010886696573166271 -0.00010285059788019356 -1.2953515396533396e-06 -3.4875969331173967e-06 3.862141582715478e-06 2.259251084633991e-06 -4.914064405547574e-06 -2.221791401284285e-06 4.1618496631161307e-07 -1.3354927635270597e-07 5.090840796100336e-06 -6.100694557578999e-07</row>
        <row>0.00021781598393861816 -4.7596816071285985e-06 0.0002607297152092749 3.047163002768475e-07 5.103538339269009e-06 6.625826780932252e-06 1.5232390378818718e-06 -9.745306861946099e-05 0.0015583220817970672 -0.00045061845220442334 -5.5610143774526394e-05 0.0007827060952185696 8.550414512430413e-05 -1.0965048086141938e-08 -6.338216295662526e-07 2.2028629920983035e-08 2.33803602657911e-07 -5.2830325107271586e-08 1.0678297240917825e-07 -3.936918771446058e-07 7.440203709266046e-08 -3.9363847426080313e-07 -1.9643337714751723e-08</row>
        <row>0.000323828721754194 -2.18525926974793e-05 3.047163002768475e-07 0.000306509607532646 1.9563071637227656e-06 5.094889313049338e-08 1.9246650970883713e-06 -0.00011031372016694927 -0.00028304428612746426 0.001520788395147256 -6.864046845432143e-05 0.0008962243847192308 1.87995416882544e-06 -3.4253115281902356e-07 -1.3895681754012711e-06 9.919109954011198e-07 1.1788072416976834e-06 -1.8217909773462339e-06 -5.655699568123088e-07 1.4554225540106933e-07 -5.995891660687668e-07 1.985502766534755e-06 -8.296487016901043e-07</row>
        <row>2.2536383102098495e-05 1.178813697212131e-05 5.103538339269009e-06 1.9563071637227656e-06 1.9259780542533598 0.7581955091447489 0.35502306216190166 4.660111698033838e-05 0.00018029560444354312 1.55628505745895e-05 0.00010364197548441973 -6.870572278919762e-08 4.5954249127832744e-05 -0.2313938848864341 -0.5005671212777995 0.6066610204319688 0.32492573582114065 -0.7677845356676315 -0.36629245772974495 0.06306998614508853 -0.014722519478815685 0.7949528210418122 -0.08648848630766963</row>
        <row>-4.141606219539203e-05 4.941478490611068e-06 6.625826780932252e-06 5.094889313049338e-08 0.7581955091447489 1.4566295289266558 -0.14002161576717712 8.49171888591241e-05 0.00015078720508833734 -7.130117189280266e-06 4.7797080683067286e-05 2.1648187171321503e-06 -2.0356082235138654e-05 0.06267023389946792 0.060998996042805786 -0.19045641817269351 -0.1122668322747499 0.2474643246638629 0.10812642626546087 -0.11923355475404744 0.013189851311511699 -0.35565825280659313 0.03532670591875221</row>
        <row>3.2987900141519076e-05 2.4846991502250725e-06 1.5232390378818718e-06 1.9246650970883713e-06 0.35502306216190166 -0.14002161576717712 2.899155410884452 -1.6742068610366778e-05 1.732901767494173e-05 0.0001578660880241653 2.6791906290664296e-05 0.0001561913673664246 3.554631606576899e-05 -0.08821535991103266 -0.3605060670322822 0.2919008788610099 0.30807630590324286 -0.5317713058019351 -0.18279336871494203 0.0352465776910832 -0.16077844549659115 0.5485115474703249 -0.20764546733448802</row>
        <row>-0.004040328169064536 -0.00020912902279413963 -9.745306861946099e-05 -0.00011031372016694927 4.660111698033838e-05 8.49171888591241e-05 -1.6742068610366778e-05 0.06462127026777896 -0.03910515380034126 -0.047720555659908 -0.011898754597050485 0.037376087723325485 -0.006940127881474625 1.2796744123495418e-05 3.20115822708874e-05 -2.5143405234380943e-05 -1.8367722383108676e-05 2.587719057605415e-05 1.1185091170731543e-05 -5.960939296941376e-06 2.901235251440657e-06 -2.940139001947644e-05 4.208134085354025e-06</row>
        <row>0.0037095330031099273 0.0007761359454267213 0.0015583220817970672 -0.00028304428612746426 0.00018029560444354312 0.00015078720508833734 1.732901767494173e-05 -0.03910515380034126 0.42106941949840937 0.1255835522347131 -0.0313544419160353 -0.09478214734722469 -0.029719217259328617 -8.697539012650026e-06 -2.488730122072309e-05 1.9045923771385807e-05 4.771047709522992e-05 -2.1963226729793018e-05 -3.7602025659985315e-07 -6.09537071931808e-07 -3.527061954581879e-06 2.6573939533495462e-05 -3.767174552934126e-06</row>
        <row>0.004332848528980275 0.0011290042805830775 -0.00045061845220442334 0.001520788395147256 1.55628505745895e-05 -7.130117189280266e-06 0.0001578660880241653 -0.047720555659908 0.12558355223471313 0.6427004445035606 0.006702571156820532 -0.21849055379247592 -0.08876466308276201 -7.165575656076239e-06 -1.046841292165029e-05 3.924049383139374e-05 1.1170629583067576e-05 3.695009099916674e-05 -1.8787538204355907e-05 3.6892514798334803e-06 -2.2483093670711136e-05 2.0068377641594562e-05 -3.737775439690593e-06</row>
        <row>-0.003856784480624097 9.742424231784654e-05 -5.5610143774526394e-05 -6.864046845432143e-05 0.00010364197548441973 4.7797080683067286e-05 2.6791906290664296e-05 -0.011898754597050485 -0.0313544419160353 0.006702571156820532 0.11349315461268605 -0.018641097461166024 -0.01998930990468737 -1.1181337361331421e-05 -3.734496677804155e-05 2.610047623001305e-05 2.4605508897808414e-05 -3.813207354211888e-05 -8.260270004724427e-06 1.8889511353970094e-05 -3.639399053624778e-06 4.0267202054154365e-05 -6.534937358044448e-06</row>
        <row>-0.0008469346248448275 -0.0010886696573166271 0.0007827060952185696 0.0008962243847192308 -6.870572278919762e-08 2.1648187171321503e-06 0.0001561913673664246 0.037376087723325485 -0.09478214734722469 -0.21849055379247592 -0.018641097461166024 0.6463327778453505 -5.606318353459824e-05 2.0825651403313906e-06 -4.385537758749082e-06 9.062033119153481e-06 1.505650908773999e-07 -1.9343739666745673e-05 -1.2613618811316183e-06 -4.765604612435348e-06 4.900442917017937e-05 3.6788994277502545e-06 -2.4333451563974664e-06</row>
        <row>-0.004372714531347174 -0.00010285059788019356 8.550414512430413e-05 1.8799541688254433e-06 4.5954249127832744e-05 -2.0356082235138654e-05 3.554631606576899e-05 -0.006940127881474625 -0.029719217259328617 -0.08876466308276201 -0.01998930990468737 -5.6063183534598186e-05 0.16104072408622971 -1.3402565720827065e-05 -4.1923262409656435e-05 5.186829667385633e-05 3.321162450180306e-05 -6.996706427022101e-05 -2.697922131971406e-05 1.411477123347808e-06 -6.048798587414035e-06 7.352982347070466e-05 -9.246896613913988e-06</row>
        <row>-1.2063899359532781e-05 -1.2953515396533396e-06 -1.0965048086141938e-08 -3.4253115281902356e-07 -0.2313938848864341 0.06267023389946792 -0.08821535991103266 1.2796744123495418e-05 -8.697539012650026e-06 -7.165575656076239e-06 -1.1181337361331421e-05 2.082565140331391e-06 -1.3402565720827065e-05 0.07268101042096355 0.12471213561133282 -0.1803775900895888 -0.09513728502399395 0.2060485881498595 0.10640945541001298 -0.015840099095340947 0.01798429774284639 -0.21287098214344471 0.021470476580529134</row>
        <row>-4.081145233895431e-05 -3.4875969331173967e-06 -6.338216295662526e-07 -1.3895681754012711e-06 -0.5005671212777995 0.060998996042805786 -0.3605060670322822 3.20115822708874e-05 -2.488730122072309e-05 -1.046841292165029e-05 -3.734496677804155e-05 -4.385537758749083e-06 -4.1923262409656435e-05 0.12471213561133282 0.8349327241814034 -0.35822928324833114 -0.46908908213354394 0.3964796510485313 0.09079091936733463 -0.05412915141115884 0.14158820525055163 -0.7054587729459576 0.0899464572531467</row>
        <row>4.577638569644407e-05 3.862141582715478e-06 2.2028629920983002e-08 9.919109954011198e-07 0.6066610204319688 -0.19045641817269351 0.2919008788610099 -2.5143405234380943e-05 1.9045923771385803e-05 3.924049383139372e-05 2.610047623001305e-05 9.062033119153476e-06 5.186829667385634e-05 -0.1803775900895888 -0.35822928324833114 7.881766166914341 0.9680429178046108 -5.141178031416111 -6.316797791963949 0.006905708860579516 -3.203311679821674 4.868519183216969 -0.1787861559140439</row>
        <row>3.192205865019652e-05 2.259251084633991e-06 2.33803602657911e-07 1.1788072416976834e-06 0.32492573582114065 -0.1122668322747499 0.30807630590324286 -1.8367722383108676e-05 4.771047709522992e-05 1.1170629583067576e-05 2.4605508897808414e-05 1.5056509087739948e-07 3.321162450180306e-05 -0.09513728502399395 -0.46908908213354394 0.9680429178046108 0.6466246161616584 -0.7510634626337847 -0.724441420966287 0.027724653519534497 -0.37106271365635785 0.8655322678575519 -0.07748166151520157</row>
        <row>-5.912758922332448e-05 -4.914064405547574e-06 -5.2830325107271566e-08 -1.8217909773462339e-06 -0.7677845356676315 0.2474643246638629 -0.5317713058019351 2.587719057605415e-05 -2.1963226729793018e-05 3.695009099916675e-05 -3.813207354211888e-05 -1.9343739666745673e-05 -6.996706427022101e-05 0.2060485881498595 0.3964796510485313 -5.141178031416111 -0.7510634626337847 4.5257590941656805 4.133079013511355 -0.02119458684093981 1.6809546911794597 -3.473601663925038 0.1869419279482865</row>
        <row>-2.2177685000865236e-05 -2.221791401284285e-06 1.0678297240917829e-07 -5.655699568123089e-07 -0.36629245772974495 0.10812642626546087 -0.182793368714942 1.1185091170731545e-05 -3.7602025659985166e-07 -1.8787538204355897e-05 -8.260270004724427e-06 -1.261361881131614e-06 -2.6979221319714065e-05 0.10640945541001297 0.09079091936733463 -6.316797791963949 -0.724441420966287 4.133079013511355 5.572599174380638 0.013473193425124994 2.6477676812288244 -3.858998502574172 0.0994864906172624</row>
        <row>3.7740491468421057e-06 4.1618496631161307e-07 -3.936918771446058e-07 1.4554225540106933e-07 0.06306998614508853 -0.11923355475404744 0.0352465776910832 -5.960939296941376e-06 -6.09537071931808e-07 3.6892514798334803e-06 1.8889511353970094e-05 -4.765604612435348e-06 1.411477123347808e-06 -0.015840099095340947 -0.05412915141115884 0.006905708860579516 0.027724653519534497 -0.021194586840939812 0.013473193425124994 0.07220875741194861 -0.003344947865823367 0.050099026238274065 -0.008872681538627358</row>
        <row>-2.6624534024616745e-06 -1.3354927635270605e-07 7.440203709266046e-08 -5.995891660687669e-07 -0.014722519478815695 0.013189851311511699 -0.16077844549659115 2.901235251440657e-06 -3.527061954581879e-06 -2.248309367071113e-05 -3.6393990536247775e-06 4.900442917017937e-05 -6.048798587414035e-06 0.017984297742846385 0.14158820525055163 -3.203311679821674 -0.37106271365635785 1.6809546911794597 2.6477676812288244 -0.003344947865823367 2.0318656838165348 -2.0418066620247646 0.04305578057501351</row>
        <row>6.0225268709991744e-05 5.090840796100336e-06 -3.936384742608032e-07 1.985502766534755e-06 0.7949528210418122 -0.35565825280659313 0.5485115474703249 -2.940139001947644e-05 2.6573939533495462e-05 2.0068377641594555e-05 4.026720205415436e-05 3.678899427750253e-06 7.352982347070466e-05 -0.21287098214344471 -0.7054587729459576 4.868519183216969 0.8655322678575519 -3.473601663925038 -3.858998502574172 0.050099026238274065 -2.0418066620247646 3.877740488899359 -0.1914412491280938</row>
        <row>-8.224193435546072e-06 -6.100694557578999e-07 -1.9643337714751723e-08 -8.296487016901043e-07 -0.08648848630766963 0.03532670591875221 -0.20764546733448802 4.208134085354025e-06 -3.767174552934126e-06 -3.737775439690593e-06 -6.534937358044448e-06 -2.4333451563974664e-06 -9.246896613913988e-06 0.021470476580529134 0.0899464572531467 -0.1787861559140439 -0.07748166151520157 0.1869419279482865 0.0994864906172624 -0.008872681538627358 0.04305578057501351 -0.1914412491280938 0.10929421719757436</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="13.216867896308763" rms-held-out="13.950205596774357" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.737360539499477" rms-held-out="15.422427915931564" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.5035483884917005" rms-held-out="4.521420264421685" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="0.6702693805842639" rms="4.455472594747812" flagged="false"/>
        <position-residual position="S02" samples="200" mean="-0.3806964904426433" rms="4.201051037280473" flagged="false"/>
        <position-residual position="S03" samples="200" mean="-0.36295394200329234" rms="4.4177042187108615" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.4330119124485159" rms="4.382039972013298" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9757349212484225" rms="4.4767659796491115" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.5279924198230126" rms="4.683842012215033" flagged="false"/>
        <position-residual position="S07" samples="200" mean="1.0889582426167568" rms="4.224405881797223" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.8117007274535961" rms="4.427169871480957" flagged="false"/>
        <position-residual position="S09" samples="200" mean="1.3922881739947965" rms="4.627033753869295" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.2341821448040715" rms="4.555868882764849" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.8175708424088608" rms="4.506220376585807" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.33095882262892395" rms="4.422288292533169" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-1.2015666058743282" rms="4.781512554448888" flagged="false"/>
        <position-residual position="S14" samples="200" mean="-1.0448135550576687" rms="4.62612260590143" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.3387161578003153" rms="4.199122364918054" flagged="false"/>
        <position-residual position="S16" samples="200" mean="-0.03803687683882906" rms="4.371752715330504" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.4861081697598175" rms="4.617388455903103" flagged="false"/>
        <position-residual position="S18" samples="200" mean="0.10189535033908115" rms="4.2781021098637595" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.6463908864038874" rms="4.576439246622421" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.10560370541335828" rms="4.340628081579556" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.09038656584570415" rms="4.499327142060841" flagged="false"/>
        <position-residual position="S22" samples="200" mean="0.1391089693950791" rms="4.708901284308915" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.11989614957914796" rms="4.918266980012768" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.9145993860731858" rms="4.419871834907144" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.022681872336761444" rms="4.491852700776912" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.2442719398477493" rms="4.503120093581096" flagged="false"/>
        <position-residual position="D003" samples="360" mean="0.31146438995347125" rms="4.7589484914708695" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.22502974208327942" rms="4.488744081223195" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.14539117951062508" rms="4.688313024946784" flagged="false"/>
        <position-residual position="D006" samples="120" mean="-0.7946850744192488" rms="4.075855636863547" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.1847823392599821" rms="4.5563808206654715" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.22413563402369618" rms="4.439814740524687" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="-0.09182652520030388" rms="4.5926264072194" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.5080036757171911" rms="4.474775510603866" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.034406783801387064" rms="4.53151520704679" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.49994043118931586" rms="4.733094823009917" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.913303739100229" rms="4.45008319017964" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-0.49330725174513645" rms="3.8525433289257616" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.17248518683481961" rms="4.698643648439692" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.011608330358285457" rms="4.785401011830472" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.9745468301571236" rms="4.531473875246623" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.3442041091111605" rms="4.467034085030548" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.4181012005574303" rms="4.490431790043765" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.22216969773580786" rms="4.5200264201138545" flagged="false"/>
        <position-residual position="D021" samples="120" mean="1.8864147529529873" rms="4.990950496460669" flagged="false"/>
        <position-residual position="D022" samples="120" mean="-1.5885700901562814" rms="4.702968799715662" flagged="false"/>
        <position-residual position="D023" samples="60" mean="1.714133299072273" rms="4.1243083022739295" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-1.9139983881032094" rms="4.628898915391326" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="0.3016674780883477" rms="4.410711028537904" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.4636814846944617" rms="4.609725942812212" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.02639730724331457" rms="4.608841220778538" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.010279525122314226" rms="4.36535129792229" flagged="false"/>
        <position-residual position="D029" samples="120" mean="0.9801942872582003" rms="4.601717564188372" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.3506640615814831" rms="4.133609946883442" flagged="false"/>
        <position-residual position="D031" samples="60" mean="1.6234467930044048" rms="5.100379289373524" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-2.5601079037296586" rms="5.456549085764657" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.044547797134261824" rms="4.4353667875171725" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.07653311965365761" rms="4.508216645125747" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.35711487929463104" rms="4.478763157000162" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.04856205393907764" rms="4.466431119557747" flagged="false"/>
        <position-residual position="D037" samples="120" mean="1.397578678072506" rms="5.407412176984156" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.7139290308704886" rms="4.813385617102442" flagged="false"/>
        <position-residual position="D039" samples="60" mean="2.1447513214345975" rms="5.404512541319292" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-2.557649900500678" rms="5.362831847773192" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="0.39655542613077066" rms="4.309169391870976" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="-0.5679867316724208" rms="4.4750759553179655" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.9738330621264293" rms="4.2224242253358915" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.8038221481524168" rms="4.326516976393983" flagged="false"/>
        <position-residual position="D045" samples="120" mean="1.0112551395696912" rms="4.6529732484070925" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-1.227233582024958" rms="4.3751976226054845" flagged="false"/>
        <position-residual position="D047" samples="60" mean="2.0092412260346606" rms="5.074324655199534" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-2.6216837464387055" rms="5.085231982656667" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.10045370107036433" rms="4.454611828323154" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="-0.6326007314200979" rms="4.509754288624048" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.5588143691129517" rms="4.202865854891643" flagged="false"/>
        <position-residual position="D052" samples="360" mean="1.1542614172503818" rms="5.0283800539162" flagged="false"/>
        <position-residual position="D053" samples="120" mean="-0.4458040797908325" rms="4.096201701979367" flagged="false"/>
        <position-residual position="D054" samples="120" mean="0.7677970963413827" rms="4.8274935636640235" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.01611164555652067" rms="4.4316078052999694" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.36605269473511726" rms="4.69084945169953" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4103374389273471" rms="4.615009965556375" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.3924891682855458" rms="4.532860159058908" flagged="false"/>
        <position-residual position="D059" samples="360" mean="1.0306547360585938" rms="4.52280072031141" flagged="false"/>
        <position-residual position="D060" samples="360" mean="-0.6762896877288647" rms="4.388598031868179" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.4955333760303091" rms="4.312140781928474" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-0.09474367648311954" rms="3.763886972738395" flagged="false"/>
        <position-residual position="D063" samples="60" mean="0.1471362625439383" rms="4.387588467842435" flagged="false"/>
        <position-residual position="D064" samples="60" mean="0.34366996807000305" rms="4.415528227825355" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.13636294012030703" rms="4.522095116881242" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.023014289701677626" rms="4.539792222374799" flagged="false"/>
        <position-residual position="D067" samples="360" mean="-0.2291645660516224" rms="4.709153699545221" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.10334554132714402" rms="4.26850792845964" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.25327748742711265" rms="4.706991569423027" flagged="false"/>
        <position-residual position="D070" samples="120" mean="-1.128808835404925" rms="5.12352034561244" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.6913285910268314" rms="4.758140076308508" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.9012662883033045" rms="3.2326629014647636" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.6201980879013718" rms="4.420659111600217" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.25038124578532006" rms="4.4963371384189" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.4580933855904732" rms="4.358689025836918" flagged="false"/>
        <position-residual position="D076" samples="360" mean="-0.4442971502940054" rms="4.548382409457717" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.20848530266084708" rms="4.163030351374388" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.5819064341922058" rms="4.2238911982410805" flagged="false"/>
        <position-residual position="D079" samples="60" mean="0.1347656339930836" rms="4.019205531110864" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.3568296214216389" rms="4.712442902183424" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.1455961989940988" rms="4.471379046001129" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.6525377125617524" rms="4.577177936402272" flagged="false"/>
        <position-residual position="D083" samples="360" mean="0.6063429191781324" rms="4.287298850108971" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.3208997333640582" rms="4.34409769244844" flagged="false"/>
        <position-residual position="D085" samples="120" mean="0.4528296445205342" rms="4.265748208381814" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.6014246800041292" rms="4.432264573071474" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.17950236989418045" rms="4.371784095817221" flagged="false"/>
        <position-residual position="D088" samples="60" mean="0.09058013721369207" rms="4.483420094314456" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.46348905526908624" rms="4.547252158119467" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="-0.15741722810813386" rms="4.545408494260723" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.1803673428604533" rms="4.217239689035043" flagged="false"/>
        <position-residual position="D092" samples="360" mean="0.29322827659461836" rms="4.306083488515286" flagged="false"/>
        <position-residual position="D093" samples="120" mean="1.0110462006826992" rms="4.193572973359695" flagged="false"/>
        <position-residual position="D094" samples="120" mean="-0.8301084179360174" rms="4.284959524202303" flagged="false"/>
        <position-residual position="D095" samples="60" mean="-0.5311436308794271" rms="4.507435866568392" flagged="false"/>
        <position-residual position="D096" samples="60" mean="-0.07459711846985329" rms="4.5740029956488275" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="-0.2868999307938793" rms="4.509861876040407" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="0.4830423608491401" rms="4.614283972877826" flagged="false"/>
        <position-residual position="D099" samples="360" mean="-0.474301820868277" rms="4.7762533000226535" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.44450898563081864" rms="4.316868541031192" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.021987094456562772" rms="4.691588594192615" flagged="false"/>
        <position-residual position="D102" samples="120" mean="0.23252707306528464" rms="4.719020141959275" flagged="false"/>
        <position-residual position="D103" samples="60" mean="0.47684552770806476" rms="3.957913728784647" flagged="false"/>
        <position-residual position="D104" samples="60" mean="0.4220154269132763" rms="4.503612509189309" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="3.665653037797814e-06" sigma="5.179934385540928e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.000876119253569e-06" sigma="3.9138972895865685e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="0.00038740546194179136" sigma="4.83119413892777e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.00019641425358474384" sigma="8.515033268310636e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="4.928876219972129e-07" sigma="8.14740802420603e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="2.9691947600286773e-07" sigma="8.293933038939668e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-3.833407299893284e-07" sigma="8.753619938636631e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="3.141870317718883" sigma="1.203712633865228e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7857855881337268" sigma="4.831549969607367e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.497042728513022" noise-sigma="4.444320995633394" condition-number="13.997208811617389" rank="23" n-samples="56280" dof="56257" bias-instability="0.5469383928076814" bias-instability-data="0.5469383928076814" quantisation-floor="1.3612115373404845e-170" adequacy-chi2="43.8101288313197" adequacy-dof="105" adequacy-p="0.9999999789753731" adequate="true">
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
      <coefficients>1.471867833152221 0.01535416884648809 -0.1495129993607643 0.07133935241508679 47.93522942030709 -99.02646313991954 200064.50787692965 -0.055145107912760505 0.13485921934203432 0.09508109067931556 -0.14796232427844208 -0.03819019483646745 -8.550759230706209 -0.2285617454489531 -0.33807291766606384 0.11000499347834151 0.4100771078500324 -0.24273518008910352 -0.1778655981888905 -0.09077581012491859 -0.712178572871898 0.4497873342555212 41.134067184619155</coefficients>
      <covariance>
        <row>0.010118659918483458 0.0006971353678563563 0.00019505819183031724 0.00027466486425676466 -1.6152323432413526e-05 2.7742948195186952e-06 -1.4592787103617808e-05 -0.003409648718530193 0.0017082363422045313 0.0035980936451528176 -0.003253762874871453 -0.0004900479740504587 -0.003940220710895355 -2.798263852115228e-06 -7.656660031136183e-07 3.738549356365968e-06 1.1191456235507912e-05 -8.718824774605234e-06 -4.862179717280192e-06 -6.804941980601468e-07 -6.155425054917657e-06 7.941319639476448e-06 1.5662657803531948e-06</row>
        <row>0.0006971353678563563 0.0002912609441875799 -9.533561062129292e-07 -1.9610634820309415e-05 6.18695353818847e-07 3.579113808827598e-08 -5.867576210868947e-06 0.00024053848666397474 0.0002792156469088951 0.0007554154123450567 0.0001967813444857409 -0.0007523702646351157 -0.00023826694534099662 -6.661389828550023e-07 -2.2628455225096394e-08 4.328682165666008e-07 2.9477019507791857e-07 -5.597478318688955e-07 -9.342367002275171e-07 -4.601682074404225e-09 -3.829108316084914e-07 6.992076931329099e-07 1.6227959737259708e-07</row>
        <row>0.00019505819183031724 -9.533561062129292e-07 0.00024275042934528032 -3.2046068983257935e-07 -1.195131229150823e-06 3.3840645482041723e-06 2.510804143264727e-07 -5.6747734939492684e-05 0.001400438942269097 -0.0003319412998947023 1.8677579474972063e-05 0.0007204525580777217 3.7391322652091874e-06 -1.4148587771699465e-07 -5.296617472445755e-07 3.923363869305042e-07 7.384215342466038e-07 -8.373809899543578e-07 -3.6552312367534033e-07 -5.138892642186169e-07 -4.3315181753966604e-07 5.847432136923082e-08 6.179018432344308e-08</row>
        <row>0.00027466486425676466 -1.9610634820309415e-05 -3.2046068983257956e-07 0.00025848770874291674 -2.7080799742991127e-07 3.1768378848673033e-06 1.2544582143668464e-05 -0.00018025966435244195 -0.0001503738145864058 0.0015611398981738782 -3.527996160156838e-05 0.0007514305122460906 -5.058902967444313e-05 9.649925120107267e-08 3.2205854907950065e-09 -5.718737978341425e-07 5.599428994948896e-08 -1.1608282411871947e-07 -6.099910340736425e-08 -2.7381263319906146e-09 -4.118236178097586e-07 -8.351602291313039e-08 -4.383938549751908e-07</row>
        <row>-1.6152323432413526e-05 6.18695353818847e-07 -1.195131229150823e-06 -2.7080799742991127e-07 1.8296230847821426 -0.28292320207587524 0.3822371510683532 5.801336493243906e-06 -3.67329200486865e-05 -0.00013272819766062496 8.041492500916981e-06 4.4868375253036155e-05 -1.2766890216071392e-05 0.14651707399265357 0.07001191912404796 -0.15380004170469672 -1.0710278829110467 0.6822570223196205 0.21432295606216695 0.07137335164457262 0.5884115472503977 -0.6109164918033865 -0.09428911113228367</row>
        <row>2.7742948195186952e-06 3.579113808827598e-08 3.3840645482041723e-06 3.1768378848673033e-06 -0.28292320207587524 4.6635999412497995 -0.08477931328614083 -1.4930766608253392e-07 2.2405076853547015e-05 1.8780468942630668e-05 -5.858804575246388e-07 -0.00035365339114673766 3.2650608023065634e-06 -0.03700670609572482 -0.10687131395971236 0.03944020787991602 0.1790437062848756 -0.12675491090640828 -0.05530841561474306 -0.11792328320066747 -0.09945700408342156 0.011649016265752037 0.021566294039492465</row>
        <row>-1.4592787103617808e-05 -5.867576210868947e-06 2.510804143264727e-07 1.2544582143668464e-05 0.3822371510683532 -0.08477931328614083 2.531546890672255 -4.099374475675509e-06 -1.1319022880861149e-05 -1.52528849532338e-05 -3.967800352599415e-06 2.8576090611922824e-05 -0.0001708087567716227 0.10239193964517362 0.02122952082859 -0.17174610877581456 -0.29097011030523146 0.22687124906648826 0.13365180433680549 0.021728036248024916 0.08689554168885082 -0.20514483564372749 -0.1318135862409687</row>
        <row>-0.003409648718530193 0.00024053848666397474 -5.6747734939492684e-05 -0.00018025966435244195 5.801336493243906e-06 -1.493076660825339e-07 -4.099374475675509e-06 0.15528307899759822 -0.031149946014215193 -0.09779438030038826 -0.048039284904930084 0.06723198364576324 -0.007499805894618461 -1.3315788509795799e-06 2.6191560748887184e-06 -3.736605959490849e-05 -1.0605950546400573e-05 1.266657531416287e-05 2.5052743957540053e-05 4.515987171434206e-08 1.8665707513599118e-05 -2.2848203828398006e-05 1.3254066838011795e-06</row>
        <row>0.0017082363422045313 0.0002792156469088951 0.001400438942269097 -0.0001503738145864058 -3.67329200486865e-05 2.2405076853547015e-05 -1.1319022880861149e-05 -0.031149946014215193 0.32634479172948505 0.10638701220810579 -0.0012060063338776136 -0.08673700681552 -0.012330192633973088 -6.774229503322376e-06 -2.9618265029245925e-05 2.3579885745292642e-05 2.7621118806173546e-05 -9.26617663283782e-05 -4.685033548515934e-05 -5.44481978730561e-06 -1.7435483012163057e-05 4.355151742689343e-05 5.354033186163327e-06</row>
        <row>0.0035980936451528176 0.0007554154123450567 -0.0003319412998947023 0.0015611398981738782 -0.00013272819766062496 1.8780468942630668e-05 -1.5252884953233801e-05 -0.09779438030038826 0.1063870122081058 0.6547124549774628 0.020077927653554144 -0.16315652357158802 -0.0487052956963336 -2.7740047061043778e-05 -1.369098077397772e-05 1.4214605859027078e-05 0.00010055956350930143 -0.00010776235654441445 -0.00016967361878008627 -5.302087164629374e-06 -7.21522456368543e-05 0.00011991647813280297 1.5843368082828086e-05</row>
        <row>-0.003253762874871453 0.0001967813444857409 1.8677579474972063e-05 -3.527996160156838e-05 8.041492500916981e-06 -5.858804575246388e-07 -3.967800352599415e-06 -0.048039284904930084 -0.0012060063338776136 0.020077927653554144 0.14028354686013333 -0.039706412778005455 -0.014331934570186533 -8.089530710008753e-07 4.077962313372613e-08 6.9585520660719675e-06 -1.090814093216796e-05 7.838252375711933e-06 -5.995806873475312e-07 -1.2799129726303654e-07 -2.267631425679015e-05 1.2470379646134214e-06 1.4190892192406612e-06</row>
        <row>-0.0004900479740504587 -0.0007523702646351157 0.0007204525580777217 0.0007514305122460906 4.4868375253036155e-05 -0.00035365339114673766 2.8576090611922824e-05 0.06723198364576324 -0.08673700681552 -0.16315652357158802 -0.039706412778005455 0.5839626035066519 -0.003480691669878155 1.1237250688974375e-05 6.452755986693754e-06 -6.966390450383536e-05 -3.592771412373485e-05 4.7721450843015325e-05 9.975510536892344e-05 -6.585502440332052e-07 2.9817648501635695e-05 -0.00018013967330897244 -4.440467934357865e-06</row>
        <row>-0.003940220710895355 -0.00023826694534099662 3.7391322652091874e-06 -5.058902967444313e-05 -1.2766890216071392e-05 3.2650608023065634e-06 -0.0001708087567716227 -0.007499805894618461 -0.012330192633973088 -0.04870529569633359 -0.014331934570186533 -0.003480691669878155 0.09304707297969471 -1.9619646527711686e-06 2.2897299847159416e-07 -1.1952231860168741e-05 1.0109349676928874e-05 1.0356162676036166e-05 1.3513789578600338e-05 -6.233585324662285e-07 -3.7883756314890538e-06 -6.080525591485229e-06 -1.4385358042811677e-05</row>
        <row>-2.798263852115228e-06 -6.661389828550023e-07 -1.4148587771699465e-07 9.649925120107267e-08 0.14651707399265357 -0.03700670609572482 0.10239193964517362 -1.3315788509795799e-06 -6.774229503322376e-06 -2.7740047061043778e-05 -8.089530710008753e-07 1.1237250688974375e-05 -1.9619646527711686e-06 0.13106943722750802 0.009138521840651715 -0.15097677688143352 -0.20167156543384182 0.17993806191450862 0.14597281158032197 0.009059532439190172 0.1538284015061077 -0.17087872616584907 -0.02582839702217165</row>
        <row>-7.656660031136183e-07 -2.262845522509639e-08 -5.296617472445755e-07 3.22058549079501e-09 0.07001191912404796 -0.10687131395971236 0.02122952082859 2.6191560748887184e-06 -2.9618265029245925e-05 -1.369098077397772e-05 4.077962313372609e-08 6.452755986693754e-06 2.2897299847159424e-07 0.009138521840651715 0.3056271778043079 0.269302376180571 -0.04429082004081051 -0.24771549866545892 -0.26538866126553895 -0.02503517010068796 0.024600943811921745 0.05226110971513414 -0.0053367024826871485</row>
        <row>3.738549356365968e-06 4.328682165666008e-07 3.923363869305042e-07 -5.718737978341425e-07 -0.15380004170469672 0.03944020787991602 -0.1717461087758146 -3.736605959490849e-05 2.357988574529264e-05 1.4214605859027059e-05 6.9585520660719675e-06 -6.966390450383536e-05 -1.1952231860168741e-05 -0.15097677688143352 0.269302376180571 7.776644487480493 0.6767250585579835 -4.9095449216572735 -6.306841087031932 -0.0642665152870962 -3.3855566746364416 4.18204894419885 -0.009783455451945353</row>
        <row>1.1191456235507912e-05 2.9477019507791857e-07 7.384215342466038e-07 5.5994289949488975e-08 -1.0710278829110467 0.1790437062848756 -0.29097011030523146 -1.0605950546400573e-05 2.7621118806173546e-05 0.00010055956350930143 -1.090814093216796e-05 -3.592771412373485e-05 1.0109349676928874e-05 -0.20167156543384182 -0.04429082004081051 0.6767250585579835 0.9640878201801932 -0.7455202155910393 -0.6998934330964247 -0.04489077397504322 -0.6730604984863461 0.7006471289874017 0.07240120200565786</row>
        <row>-8.718824774605234e-06 -5.597478318688955e-07 -8.373809899543578e-07 -1.1608282411871957e-07 0.6822570223196205 -0.12675491090640828 0.22687124906648826 1.266657531416287e-05 -9.26617663283782e-05 -0.00010776235654441444 7.838252375711933e-06 4.7721450843015325e-05 1.0356162676036166e-05 0.17993806191450862 -0.24771549866545892 -4.9095449216572735 -0.7455202155910393 4.191879293433642 4.246075687913253 0.08599341532977399 2.1913113566722466 -2.949844556375276 -0.02961236775029172</row>
        <row>-4.862179717280192e-06 -9.342367002275172e-07 -3.655231236753403e-07 -6.09991034073643e-08 0.21432295606216692 -0.05530841561474306 0.1336518043368055 2.5052743957540053e-05 -4.685033548515934e-05 -0.00016967361878008627 -5.995806873475308e-07 9.975510536892344e-05 1.3513789578600337e-05 0.14597281158032197 -0.26538866126553895 -6.306841087031932 -0.6998934330964247 4.246075687913253 5.630354157124704 0.06797905570015342 2.76123342986651 -3.5148643798341714 -0.006593253785249758</row>
        <row>-6.804941980601468e-07 -4.6016820744042244e-09 -5.138892642186169e-07 -2.7381263319906146e-09 0.07137335164457262 -0.11792328320066747 0.021728036248024912 4.5159871714342044e-08 -5.44481978730561e-06 -5.302087164629374e-06 -1.2799129726303654e-07 -6.585502440332051e-07 -6.233585324662285e-07 0.009059532439190172 -0.02503517010068796 -0.0642665152870962 -0.04489077397504322 0.08599341532977399 0.06797905570015342 0.08641664616975472 0.024769512491283237 -0.05397138010480735 -0.005459417769428038</row>
        <row>-6.155425054917657e-06 -3.8291083160849145e-07 -4.33151817539666e-07 -4.1182361780975866e-07 0.5884115472503977 -0.09945700408342156 0.08689554168885083 1.8665707513599118e-05 -1.7435483012163057e-05 -7.21522456368543e-05 -2.267631425679015e-05 2.98176485016357e-05 -3.788375631489054e-06 0.1538284015061077 0.024600943811921745 -3.3855566746364416 -0.6730604984863461 2.1913113566722466 2.76123342986651 0.024769512491283237 2.1725286669090527 -2.166526030290844 -0.020292919256954423</row>
        <row>7.941319639476448e-06 6.992076931329099e-07 5.847432136923079e-08 -8.351602291313028e-08 -0.6109164918033865 0.011649016265752037 -0.20514483564372749 -2.2848203828398006e-05 4.355151742689343e-05 0.00011991647813280297 1.2470379646134214e-06 -0.00018013967330897246 -6.0805255914852286e-06 -0.17087872616584907 0.05226110971513414 4.18204894419885 0.7006471289874017 -2.949844556375276 -3.5148643798341714 -0.05397138010480735 -2.166526030290844 2.950163859775262 0.024155913682082426</row>
        <row>1.5662657803531948e-06 1.6227959737259708e-07 6.179018432344308e-08 -4.383938549751908e-07 -0.09428911113228367 0.021566294039492465 -0.1318135862409687 1.3254066838011795e-06 5.354033186163327e-06 1.5843368082828086e-05 1.4190892192406612e-06 -4.440467934357865e-06 -1.4385358042811677e-05 -0.02582839702217165 -0.0053367024826871485 -0.009783455451945353 0.07240120200565786 -0.02961236775029172 -0.006593253785249758 -0.005459417769428038 -0.020292919256954423 0.024155913682082426 0.06167805445949126</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="17.66921971277878" rms-held-out="18.899311287774687" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="17.40292573469877" rms-held-out="21.545464220562245" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.496123729291885" rms-held-out="4.507307370558672" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="1.8114486271364711" rms="4.35514880672918" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.7000152610102819" rms="4.754957556660971" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.05545496448413445" rms="4.720611745641229" flagged="false"/>
        <position-residual position="S04" samples="200" mean="-0.2281116976872568" rms="4.755211346157161" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.40481573528521597" rms="4.230206942873424" flagged="false"/>
        <position-residual position="S06" samples="200" mean="-0.12062396705098188" rms="4.244352146255907" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.48580939887830077" rms="4.777215273780164" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.09624907291715235" rms="4.149802872913051" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.03352063807968131" rms="4.3260719634764815" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.26605683273700986" rms="4.267398064189239" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.9945866620963506" rms="4.30747056036602" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.5370504960488951" rms="4.789156839706374" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.9833223278069504" rms="4.56303602882595" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.34520753064065524" rms="4.350280823028673" flagged="false"/>
        <position-residual position="S15" samples="200" mean="-0.2722563024559602" rms="4.197204247380268" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.37421386770662846" rms="4.22308074973519" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.15043763828902534" rms="4.5653292852776755" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.04746586967108968" rms="4.104126339281435" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.016503662502653782" rms="4.51195881750665" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.385592829224489" rms="4.518426919841609" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.2802392669502858" rms="4.464261870314152" flagged="false"/>
        <position-residual position="S22" samples="200" mean="1.2437302661953407" rms="4.50524860302407" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.8858267582040948" rms="4.362876235415162" flagged="false"/>
        <position-residual position="S24" samples="200" mean="0.7668572253708756" rms="4.239981722142622" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.2093588504607462" rms="4.543804390440771" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="0.01491304235267199" rms="4.560353870457844" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.29848521542481876" rms="4.38190574453484" flagged="false"/>
        <position-residual position="D004" samples="360" mean="-0.29727371719329554" rms="4.605308932973298" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.615368195401345" rms="4.5924588578400565" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.538309182063756" rms="4.5693629221920435" flagged="false"/>
        <position-residual position="D007" samples="60" mean="0.25587116696810597" rms="4.33166406296443" flagged="false"/>
        <position-residual position="D008" samples="60" mean="0.03018204726609497" rms="4.168531581856365" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="-0.2529478777928853" rms="4.4816966267639" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.015448834818576174" rms="4.439615382596081" flagged="false"/>
        <position-residual position="D011" samples="360" mean="0.26263717838024014" rms="4.370344092267753" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.42469471371968837" rms="4.873842672511882" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.7509265571148944" rms="4.896861644539708" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-0.4944453352887379" rms="3.9627015328189064" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.8824586146157145" rms="4.043527067698532" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.4901585247907718" rms="4.840136233320256" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.822626050056134" rms="4.5659490721205644" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.2094871126964719" rms="4.445729271404756" flagged="false"/>
        <position-residual position="D019" samples="360" mean="-0.10312518766539469" rms="4.377635063959127" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.3221504206835917" rms="4.504136724357175" flagged="false"/>
        <position-residual position="D021" samples="120" mean="-0.7083025962678704" rms="4.901370904430449" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.2992969386125708" rms="3.8817011641755306" flagged="false"/>
        <position-residual position="D023" samples="60" mean="-0.8331340697766052" rms="4.942026770614349" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-0.668877170954147" rms="4.841740228137585" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.1467438812344195" rms="4.443771734921357" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="-0.14797027856844203" rms="4.377873455521921" flagged="false"/>
        <position-residual position="D027" samples="360" mean="-0.010096043964097134" rms="4.429079512106221" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-1.0633179401813422" rms="4.391029837975937" flagged="false"/>
        <position-residual position="D029" samples="120" mean="0.7891219964701435" rms="4.4988828151177325" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.26855225944994743" rms="5.028721906169681" flagged="false"/>
        <position-residual position="D031" samples="60" mean="0.4375439017613303" rms="4.060435785666744" flagged="false"/>
        <position-residual position="D032" samples="60" mean="1.1398042275262696" rms="4.805111003146875" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.018386825500783743" rms="4.54600431164018" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.17218854944439954" rms="4.568754601498559" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.353247445251327" rms="4.362234636510601" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.8454618473624578" rms="4.491876478126772" flagged="false"/>
        <position-residual position="D037" samples="120" mean="0.11305349381291308" rms="4.4654302294847925" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.5051801873196382" rms="4.9573746271833095" flagged="false"/>
        <position-residual position="D039" samples="60" mean="-0.26349123782711104" rms="4.554022903575033" flagged="false"/>
        <position-residual position="D040" samples="60" mean="0.1674938943469897" rms="4.913749199684859" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="-0.20604445621938794" rms="4.665544904342529" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="0.2453140893667296" rms="4.4210183521887405" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.15417147892003413" rms="4.341640562839034" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.029114164120983332" rms="4.460264828141125" flagged="false"/>
        <position-residual position="D045" samples="120" mean="-0.3923831528809387" rms="4.806143308529773" flagged="false"/>
        <position-residual position="D046" samples="120" mean="0.35486572139780037" rms="3.9789610392050982" flagged="false"/>
        <position-residual position="D047" samples="60" mean="-0.026938727241940796" rms="4.544395648885653" flagged="false"/>
        <position-residual position="D048" samples="60" mean="0.03343986038817093" rms="4.3937258121958545" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.2839564889855716" rms="4.488384174123068" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="-0.11233372890682247" rms="4.554223728479042" flagged="false"/>
        <position-residual position="D051" samples="360" mean="0.29828772540476933" rms="4.491004652619907" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.047194899187672945" rms="4.459802998672265" flagged="false"/>
        <position-residual position="D053" samples="120" mean="0.6857564712317625" rms="4.1740382931700655" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.7375505575028711" rms="4.815493419098624" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.6169161979103563" rms="4.635350164128918" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.25191288467490836" rms="5.3711458213737" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4946046177884913" rms="4.545517563194088" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.06737332325814016" rms="4.568320732564977" flagged="false"/>
        <position-residual position="D059" samples="360" mean="-0.015970547316413786" rms="4.3892046026624145" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.26443826356273803" rms="4.507718018849692" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.5230223099178062" rms="4.514402373190314" flagged="false"/>
        <position-residual position="D062" samples="120" mean="0.14647768645272663" rms="4.57915738621722" flagged="false"/>
        <position-residual position="D063" samples="60" mean="0.5302014087062616" rms="5.521887547571675" flagged="false"/>
        <position-residual position="D064" samples="60" mean="0.6175741997503508" rms="4.11453691907354" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.3082881466980325" rms="4.624629130939457" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="-0.5306888383674959" rms="4.271618818120476" flagged="false"/>
        <position-residual position="D067" samples="360" mean="-0.568298343627248" rms="4.573432060682816" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.3883388451504288" rms="4.63516669354986" flagged="false"/>
        <position-residual position="D069" samples="120" mean="0.44056924039614387" rms="4.437943847555115" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.7621916652133223" rms="4.888175994331827" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.3745120624662377" rms="4.436082992918608" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.26888854044955224" rms="4.492695818052509" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="0.04453052927601675" rms="4.415321445015885" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="0.6101468210526946" rms="4.560248083489519" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.4962955038572545" rms="4.458628632405705" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.13359474900789792" rms="4.215936359706308" flagged="false"/>
        <position-residual position="D077" samples="120" mean="-0.4031567411730066" rms="4.345802888779813" flagged="false"/>
        <position-residual position="D078" samples="120" mean="0.019493392028380185" rms="4.633041569176976" flagged="false"/>
        <position-residual position="D079" samples="60" mean="-0.33874702028697357" rms="4.38219524270914" flagged="false"/>
        <position-residual position="D080" samples="60" mean="-0.4354514022124931" rms="3.779873166417532" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.23638205686074798" rms="4.589122707684039" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="-0.11527197914801945" rms="4.475638211054689" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.7525882268309942" rms="4.7268232890766315" flagged="false"/>
        <position-residual position="D084" samples="360" mean="-0.21053833076439332" rms="4.399355956123211" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.13080505396646913" rms="4.735687917299951" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.10707220644690096" rms="4.37786251747858" flagged="false"/>
        <position-residual position="D087" samples="60" mean="0.6096560487349052" rms="4.816284630343425" flagged="false"/>
        <position-residual position="D088" samples="60" mean="0.5887247354839928" rms="4.5266269065726705" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.06501949432094989" rms="4.490566889832946" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="0.43416223876556614" rms="4.4617458684528435" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.005622803335427307" rms="4.336662623884763" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.14434368425281718" rms="4.588434222167696" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.37008396789315157" rms="4.517233570382046" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.175388511037454" rms="3.9864803483046054" flagged="false"/>
        <position-residual position="D095" samples="60" mean="-0.9231596954923589" rms="5.83886367217709" flagged="false"/>
        <position-residual position="D096" samples="60" mean="-0.8711735694378149" rms="4.514166558431111" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="-0.08919214202251169" rms="4.44548739439437" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.9799102395954833" rms="4.535117719443487" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.3294373299140716" rms="4.5699815870627996" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.059734343325544614" rms="4.337181932314676" flagged="false"/>
        <position-residual position="D101" samples="120" mean="1.0656242107506841" rms="4.322417586545828" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.7134857858472969" rms="4.070442375844352" flagged="false"/>
        <position-residual position="D103" samples="60" mean="0.274567891668994" rms="3.789706689798646" flagged="false"/>
        <position-residual position="D104" samples="60" mean="0.7318318043544423" rms="4.246929962753217" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-7.356965141999043e-06" sigma="5.02795511019593e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998387067297355e-06" sigma="3.975353126690004e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-0.00023959886244540661" sigma="6.760658789631191e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.0004949726270975146" sigma="1.079410425906346e-05" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-3.5658169650093824e-07" sigma="8.03618313804096e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.827054295860752e-07" sigma="8.182087091507684e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="4.7417008381750024e-07" sigma="8.152924403980228e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.5703013541677988" sigma="1.0794104259063461e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5705567279618018" sigma="6.760657837554205e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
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
        <coefficients>-1.2349037473845008 -0.03823595583507633 0.06599645351536108 -0.1272716671408025 141421.4324390856 -141337.9068539633 60.069397628647465 7.328907438582853 -14.376046928132157 -0.38857821487801675 7.127266279435512 0.004684624420809921 0.04644733843822034 12.684511594058488 -38.20181435620852 0.34369024948268595 38.92779886381362 -1.079153986913732 0.006067744455036714 -13.006402548851618 0.15195802813464626 0.3490097848437783 -0.00154857099100797</coefficients>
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
        <coefficients>1.000031720352801 -0.0993887168369457 0.019292497803178356 0.136293963272643 -107.3766057215375 -74.94464556240243 200050.5959055856 0.03245997259767236 0.20327380025640596 0.42612380400854927 0.07186212967102722 0.08191212588 -11.673870966275874 -0.2223698982776337 -0.015739756585693317 0.05619319301177537 0.5074561846573751 -0.2845097341089591 -0.21564069219835483 -0.11692039088516311 -0.5052760192037052 0.2668906693193307 27.414296883161384</coefficients>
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
        <coefficients>-0.7330021680970873 -0.06105201280800409 -0.07833323552290705 -0.09618646676259524 141341.78904096724 141451.34465103995 -39.27596543060518 4.808799508490346 9.627930389185295 -0.12322578114474785 4.930965197624402 -0.03981988601455994 0.007068087567419774 -11.309943015787772 -34.374441159736456 0.7415069518419322 -33.38954920781357 -1.103061359879776 -0.21279398464491622 -11.267907724109417 0.04738741600527353 0.5060327266452495 0.035359999918522116</coefficients>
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
        <coefficients>1.471867833152221 0.01535416884648809 -0.1495129993607643 0.07133935241508679 47.93522942030709 -99.02646313991954 200064.50787692965 -0.055145107912760505 0.13485921934203432 0.09508109067931556 -0.14796232427844208 -0.03819019483646745 -8.550759230706209 -0.2285617454489531 -0.33807291766606384 0.11000499347834151 0.4100771078500324 -0.24273518008910352 -0.1778655981888905 -0.09077581012491859 -0.712178572871898 0.4497873342555212 41.134067184619155</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="15">
        <pinv>
          <row>3.537944903968464e-06 -2.1267524636199377e-09 3.535107730918051e-06 1.7583361048507395e-09</row>
          <row>-3.5352060485042404e-06 1.1792317244454472e-09 3.537198769850022e-06 5.767069155402982e-10</row>
          <row>-1.0115724978907807e-09 2.4991942266146894e-06 2.0631212029203282e-09 2.4993680927411585e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="7">
        <pinv>
          <row>3.537946019856144e-06 -3.6829425501861824e-10 3.535108546622208e-06 0.0</row>
          <row>-3.5352056825104277e-06 1.7559786881158347e-09 3.5371990373883074e-06 0.0</row>
          <row>5.745941293094985e-10 4.998735882431295e-06 3.222595173063706e-09 0.0</row>
        </pinv>
      </mask-table>
      <mask-table mask="13">
        <pinv>
          <row>3.5379462535694103e-06 0.0 3.5351087174645696e-06 -3.682686814160169e-10</row>
          <row>-3.5352067968246392e-06 0.0 3.5371982228343388e-06 1.7558567565388396e-09</row>
          <row>-2.5975186524288334e-09 0.0 9.038083963688335e-10 4.9983887804051755e-06</row>
        </pinv>
      </mask-table>
    </masks>
    <limits step-tolerance="0.4497042728513022" false-alarm="1e-06">
      <residual-sigma>4.53923092081107 4.507770415930318 4.504468905299144 4.497042728513022</residual-sigma>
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
        <coefficients>-1.063125025705867 -0.028983160301807705 0.08215580358774763 -0.12023074753221942 141421.46769876737 -141337.82235737971 60.0977309932081</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.317192923534465e-06" sigma-noise="5.815266035866019e-07" sigma-stand="3.276126300821831e-10" sigma-total="5.815266959983741e-07" unit="rad/s" sigma-model="9.922830362102813e-12" formula-value="5.315074494432622e-06">
            <stand-contributions>7.940933880509067e-28 2.6164480165791204e-19 3.8595060491937376e-11 1.1731218254605588e-18 4.973495166608833e-11 3.144026780491642e-10 6.71040350972335e-11 3.8595060491937365e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.00147470426076e-06" sigma-noise="4.360170870012108e-12" sigma-stand="3.7262135324846416e-11" sigma-total="3.809054834506307e-11" unit="rad/s per reading unit" sigma-model="9.333643821824705e-12" formula-value="4.999482181712049e-06">
            <stand-contributions>1.135959703518257e-33 2.4613860925630545e-19 3.6303408475513605e-11 1.1033946434512751e-18 9.408270669690864e-20 6.355700994627215e-12 4.117639156685264e-12 3.63034084755136e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="3.9317655100356073e-07" sigma-noise="1.0261643039792194e-07" sigma-stand="5.662255070274842e-11" sigma-total="1.0261644626788603e-07" unit="rad/s/(m/s^2)" sigma-model="1.2365638608516394e-11" formula-value="3.905741699720086e-07">
            <stand-contributions>8.011323923817806e-13 8.421832823504843e-12 4.7432989182167115e-11 2.0267884031257548e-11 7.600455307605565e-12 1.7356769078199046e-11 9.609648415194462e-12 4.743298918216711e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-5.582625530595497e-07" sigma-noise="1.0261643038792725e-07" sigma-stand="4.0030635900752836e-11" sigma-total="1.0261643845453229e-07" unit="rad/s/(m/s^2)" sigma-model="1.2325249852816127e-11" formula-value="-5.580172214488181e-07">
            <stand-contributions>1.1375098885429388e-12 3.921262273220983e-21 6.514006294718764e-12 8.145069018436183e-20 9.309552314499096e-12 3.480204314233854e-11 1.6138503955038964e-11 6.514006294718763e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="2.919007981747557e-07" sigma-noise="1.026164304170387e-07" sigma-stand="5.165367992560338e-11" sigma-total="1.0261644360299783e-07" unit="rad/s/(m/s^2)" sigma-model="1.2034253785554857e-11" formula-value="2.9180891115494566e-07">
            <stand-contributions>5.947739868590877e-13 1.765119465521603e-20 5.776736832688427e-12 1.8470664128122758e-19 9.307687010505138e-12 4.7748590727917514e-11 1.635492416537172e-11 5.776736832688426e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.0004252062637513099" sigma-noise="1.2332437434814528e-06" sigma-stand="1.1333954817976467e-05" sigma-total="1.1567239515589353e-05" unit="rad" sigma-model="2.7096661675637536e-06" formula-value="0.00042498665286494486">
            <stand-contributions>1.6278914455043587e-26 9.434944075445542e-15 1.1213067923163114e-06 6.750766274969967e-14 2.1030103124143945e-13 3.895608518342998e-06 1.0583612987823475e-05 1.1213067923163113e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7851023904161707" sigma-noise="8.717770513360141e-07" sigma-stand="7.258701861221295e-06" sigma-total="7.407157604811136e-06" unit="rad" sigma-model="1.7726337124658212e-06" formula-value="0.7851074997769949">
            <stand-contributions>4.6322114302969555e-28 5.46700566997178e-16 7.865911625740994e-07 4.2183093653404325e-16 8.643527498713379e-14 7.165707275076715e-06 8.464508517333132e-07 7.865911625740992e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>1.0316666871736693 -0.12336023219547526 0.03347863616488046 0.1171925610962023 -107.32951524887386 -74.89673124846232 200050.59844872978</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-5.1570276439601e-06" sigma-noise="6.066972749674607e-07" sigma-stand="1.3869949281265027e-10" sigma-total="6.066972909776691e-07" unit="rad/s" sigma-model="9.88672192725491e-12" formula-value="-5.153929441956819e-06">
            <stand-contributions>0.0 2.478536431649303e-19 3.746406975265424e-11 1.3614584117474751e-18 4.973495166875468e-11 9.193083565390969e-11 8.303681868491135e-11 3.7464069752654235e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.9987342889670854e-06" sigma-noise="4.734880014013834e-12" sigma-stand="3.8967302215025124e-11" sigma-total="3.985679633596625e-11" unit="rad/s per reading unit" sigma-model="9.583252011516798e-12" formula-value="4.995731284610809e-06">
            <stand-contributions>1.4136387421560533e-32 2.4023905458421755e-19 3.631412292363734e-11 1.3196852232044969e-18 6.168958095685768e-20 1.1841709852326768e-11 6.806017245073215e-12 3.631412292363734e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.860825312049011e-07" sigma-noise="1.0705805767898631e-07" sigma-stand="5.03485618378465e-11" sigma-total="1.0705806970313023e-07" unit="rad/s/(m/s^2)" sigma-model="1.087728616081547e-11" formula-value="-5.894222546880216e-07">
            <stand-contributions>1.1941955825160589e-12 8.421832874135119e-12 4.038748276607882e-11 2.0267884063066523e-11 9.94483051647633e-15 1.505782182117629e-11 1.3328121922323474e-11 4.038748276607882e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="5.543015632431298e-07" sigma-noise="1.0705805767856989e-07" sigma-stand="3.123238602542732e-11" sigma-total="1.0705806237611604e-07" unit="rad/s/(m/s^2)" sigma-model="1.0333498962836843e-11" formula-value="5.539772538277272e-07">
            <stand-contributions>1.1294390174807438e-12 1.9080612610744564e-20 5.872190767767757e-12 7.18288104536772e-20 1.0748666667854997e-11 2.0983633330062524e-11 1.9583466261689843e-11 5.872190767767755e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="3.1732163076503086e-07" sigma-noise="1.070580576777085e-07" sigma-stand="3.5612972200188924e-11" sigma-total="1.0705806370232043e-07" unit="rad/s/(m/s^2)" sigma-model="9.798262254677762e-12" formula-value="3.1715803983118115e-07">
            <stand-contributions>6.465712071597447e-13 4.6356160490063083e-20 5.053022670876082e-12 1.5511749127720037e-19 1.0748664509368303e-11 2.7631239171365253e-11 1.9054086155778926e-11 5.053022670876081e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5704219378736441" sigma-noise="9.472159194218247e-07" sigma-stand="1.0647413074816914e-05" sigma-total="1.0760791894729773e-05" unit="rad" sigma-model="1.8083712421321545e-06" formula-value="1.5704196006256002">
            <stand-contributions>1.819797347616661e-27 2.021999572793601e-15 8.041152067788969e-07 2.6378747672005673e-15 1.2734350538266815e-13 1.3226641427096959e-06 1.0533987728915454e-05 8.041152067788969e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5713328385487282" sigma-noise="9.472157830962099e-07" sigma-stand="6.125921220930857e-06" sigma-total="6.327924698511984e-06" unit="rad" sigma-model="1.8343596598954397e-06" formula-value="1.5713373891922071">
            <stand-contributions>2.9778502051909e-27 1.3661297052819031e-14 8.19790013062637e-07 5.817753458102692e-14 6.141108163403162e-14 5.892977195106218e-06 1.456349669837792e-06 8.197900130626369e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.5639583506095756 -0.022277106123988182 -0.12405739100397394 -0.12275121868684431 141341.812941681 141451.2783523018 -39.267433581802194</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="2.82028627102301e-06" sigma-noise="6.806483233857198e-07" sigma-stand="3.2847453424051393e-10" sigma-total="6.80648402755759e-07" unit="rad/s" sigma-model="5.676938504228554e-12" formula-value="2.8212742282644218e-06">
            <stand-contributions>1.0587911840678755e-27 1.1589009751844516e-19 2.0468939129163015e-11 5.105603199307625e-19 4.9734951666310166e-11 3.165656160832635e-10 6.917367777798195e-11 2.0468939129163015e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.000876869674148e-06" sigma-noise="4.992019284574225e-12" sigma-stand="3.8502998876315026e-11" sigma-total="3.9476288860624854e-11" unit="rad/s per reading unit" sigma-model="1.0066237021915643e-11" formula-value="5.002628849526862e-06">
            <stand-contributions>3.256417816752337e-32 2.0544191515517016e-19 3.629512728650715e-11 9.0544116559656e-19 8.376405859775842e-20 1.1577574724534655e-11 4.234508067785251e-12 3.629512728650714e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="5.174800319804793e-07" sigma-noise="1.201074909945194e-07" sigma-stand="5.963016380439848e-11" sigma-total="1.2010750606061494e-07" unit="rad/s/(m/s^2)" sigma-model="1.3678058775583511e-11" formula-value="5.198135495213655e-07">
            <stand-contributions>1.05441185384061e-12 8.421832869239735e-12 4.8374796560901983e-11 2.02678837999675e-11 7.600453966893806e-12 2.3587928799080724e-11 9.759653226952742e-12 4.8374796560901975e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.7992048010543456e-07" sigma-noise="1.2010749102138892e-07" sigma-stand="4.833663766747533e-11" sigma-total="1.2010750107800048e-07" unit="rad/s/(m/s^2)" sigma-model="1.4677888443825606e-11" formula-value="1.7998340453408425e-07">
            <stand-contributions>3.666040721335895e-13 3.8831632180602597e-20 6.409286894086856e-12 2.0789462079413104e-19 9.309229552716136e-12 4.3847534385164303e-11 1.689788057278604e-11 6.409286894086855e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.884574611611942e-07" sigma-noise="1.2010749098749622e-07" sigma-stand="3.0651299054073087e-11" sigma-total="1.2010749525852176e-07" unit="rad/s/(m/s^2)" sigma-model="1.4621918295680155e-11" formula-value="-6.886917370682177e-07">
            <stand-contributions>1.402793659757596e-12 2.1630428091029553e-20 8.788459035454595e-12 1.345749503365893e-19 9.308010919560687e-12 2.215358624743216e-11 1.679596589688272e-11 8.788459035454594e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.141870257532511" sigma-noise="1.4111625347710996e-06" sigma-stand="1.1812875910038919e-05" sigma-total="1.2121432302028052e-05" unit="rad" sigma-model="3.0817931768337126e-06" formula-value="3.141869257649609">
            <stand-contributions>1.2738581433316627e-26 1.3693022882772106e-14 1.4922494929817464e-06 7.1173460690294e-14 1.2094416554172769e-13 5.028830906773198e-06 1.058328022601042e-05 1.4922494929817462e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7857852692243239" sigma-noise="9.982287936034508e-07" sigma-stand="4.809794909058102e-06" sigma-total="5.1571251529538e-06" unit="rad" sigma-model="2.1224164349849463e-06" formula-value="0.7857860569463284">
            <stand-contributions>7.477712737479371e-27 1.28437223173611e-15 9.779963790021196e-07 6.630649143797153e-15 8.74039925457544e-14 4.635701593708366e-06 8.2362377016225e-07 9.779963790021193e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>1.757291682182878 -0.0033982933445758355 -0.17966092952245316 0.10804488416009124 48.00899644840009 -98.96224371132084 200064.463639032</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-8.783625960529352e-06" sigma-noise="6.365125794303654e-07" sigma-stand="1.4109389185849305e-10" sigma-total="6.36512595352008e-07" unit="rad/s" sigma-model="1.8323256612338168e-11" formula-value="-8.775711245571919e-06">
            <stand-contributions>0.0 4.2566749847150477e-19 6.3757330642568e-11 2.3091556790369946e-18 4.9734951669437044e-11 7.847234881764361e-11 8.467800299065016e-11 6.375733064256799e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.998388172883445e-06" sigma-noise="4.617409948175185e-12" sigma-stand="3.893863837382891e-11" sigma-total="3.997193718520031e-11" unit="rad/s per reading unit" sigma-model="1.0426986452512602e-11" formula-value="4.993884289122136e-06">
            <stand-contributions>1.3126645462877638e-32 2.4222333669298734e-19 3.6281587270500146e-11 1.3140566385605902e-18 6.171530545708128e-20 1.1848816006415575e-11 6.804851727873442e-12 3.628158727050014e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.404903181065077e-07" sigma-noise="1.1231927889100912e-07" sigma-stand="5.1540107940965595e-11" sigma-total="1.1231929094252083e-07" unit="rad/s/(m/s^2)" sigma-model="1.1855614212940782e-11" formula-value="-5.455384951462344e-07">
            <stand-contributions>1.1012973700965568e-12 8.421832875966364e-12 4.065735292451997e-11 2.0267884037423814e-11 8.357248877568699e-15 1.779592759442848e-11 1.3682463931500928e-11 4.065735292451997e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-6.227009499169556e-07" sigma-noise="1.1231927888941458e-07" sigma-stand="3.2731134897195017e-11" sigma-total="1.1231928386145287e-07" unit="rad/s/(m/s^2)" sigma-model="1.1571137249081837e-11" formula-value="-6.221252923327146e-07">
            <stand-contributions>1.268808886165899e-12 7.58360166330796e-20 6.502631135552166e-12 3.8483232627705414e-19 1.0748665625791374e-11 2.2732602068086553e-11 1.986719034855756e-11 6.502631135552165e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="6.469061907294891e-07" sigma-noise="1.1231927888954048e-07" sigma-stand="3.56544803998121e-11" sigma-total="1.1231928468107202e-07" unit="rad/s/(m/s^2)" sigma-model="1.0708765415719008e-11" formula-value="6.463500559138833e-07">
            <stand-contributions>1.3181292294845077e-12 2.832958433812705e-20 6.4713529149808996e-12 7.68948254768203e-20 1.0748666902619375e-11 2.727390129480347e-11 1.917831544367446e-11 6.471352914980899e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5703016750519536" sigma-noise="9.237798108939238e-07" sigma-stand="1.0647694858770332e-05" sigma-total="1.0778580450496866e-05" unit="rad" sigma-model="1.9655548007038965e-06" formula-value="1.570300132265671">
            <stand-contributions>1.5236666883226772e-26 1.769924594017657e-15 8.043161541064523e-07 3.261976190745329e-15 1.2729750848879005e-13 1.3243250682180306e-06 1.05340483765103e-05 8.043161541064522e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5705563591925538" sigma-noise="9.237797842962477e-07" sigma-stand="6.119939686751083e-06" sigma-total="6.353463956873342e-06" unit="rad" sigma-model="1.994671739036154e-06" formula-value="1.5705615822081578">
            <stand-contributions>7.279189390466644e-28 1.3299021063748699e-14 8.203876074599718e-07 5.909672115944309e-14 6.143383167536831e-14 5.886609738554734e-06 1.4566129790321344e-06 8.203876074599716e-08</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.04588699557050494"/>
      <normalised-error channel="G1" parameter="beta" value="0.6321649182241413"/>
      <normalised-error channel="G1" parameter="tau" value="0.008097238714444286"/>
      <normalised-error channel="G1" parameter="rho" value="0.008097237874639522"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.00809723793317948"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.9987593043326511"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.2919689539921525"/>
      <normalised-error channel="G2" parameter="mu" value="0.047873151958389766"/>
      <normalised-error channel="G2" parameter="beta" value="0.6313722175199349"/>
      <normalised-error channel="G2" parameter="tau" value="0.00844771742806578"/>
      <normalised-error channel="G2" parameter="rho" value="0.008447716949657432"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.008447716944469866"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.910384232589607"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.9103839201221287"/>
      <normalised-error channel="G3" parameter="mu" value="0.053708471783266876"/>
      <normalised-error channel="G3" parameter="beta" value="0.6333283478831508"/>
      <normalised-error channel="G3" parameter="tau" value="0.009477419760200955"/>
      <normalised-error channel="G3" parameter="rho" value="0.009477419092015809"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.009477419042016025"/>
      <normalised-error channel="G3" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.2942885532058143"/>
      <normalised-error channel="G4" parameter="mu" value="0.05022581225874662"/>
      <normalised-error channel="G4" parameter="beta" value="0.6311558307665849"/>
      <normalised-error channel="G4" parameter="tau" value="0.008862868805529634"/>
      <normalised-error channel="G4" parameter="rho" value="0.008862868354872856"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.00886286835564275"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.910234240558403"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.9102341005589776"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.00013977913261738583" sigma-channel="0.16896456839799018" sigma-noise="0.2990159518136188" total="0.3434524484570308">
        <stand>7.651089236608747e-07 1.1693936518358531e-05 0.0 2.8116797392675374e-05 8.435320757945475e-05 6.61769659232149e-05 8.435320757945475e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 5.842945824743445e-05 0.09872822020885984 0.07526546502955143 0.0711464162105712 6.714082783115914e-05 6.267541248505358e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00016699880928908447" sigma-channel="0.17366736532016971" sigma-noise="0.34422809656423803" total="0.3855559156984755">
        <stand>1.9892371582683157e-06 1.1248395884821628e-05 0.0 5.8485313686084323e-05 4.4728419889703264e-08 0.00015600507335114368 4.4728419889703264e-08 0.0</stand>
        <channel-parameters>0.09188934965130248 8.061710895884374e-05 7.716497485555939e-05 0.10435110505495435 0.10405541987127238 3.313110192466701e-08 7.220512696510587e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00014204246449540735" sigma-channel="0.19370383042915948" sigma-noise="0.3302689828720116" total="0.3828822209848655">
        <stand>1.2204331998751757e-06 1.1681762448311974e-05 0.0 2.8129986418419797e-05 8.442090945970162e-05 7.066139430359517e-05 8.442090945970162e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 6.562011842187394e-05 0.11303250771032956 0.08142653160474946 0.08593955452050352 6.986774455049278e-05 4.492092750219503e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.0001756019653479741" sigma-channel="0.18932296073906058" sigma-noise="0.3000860077708409" total="0.3548166094743809">
        <stand>3.0742522462387876e-07 1.1262017542877017e-05 0.0 5.845848169522884e-05 5.910091628663819e-08 0.0001652020629917141 5.910091628663819e-08 0.0</stand>
        <channel-parameters>0.10059155168458297 7.582159176119577e-05 3.781098124080972e-05 0.11361417408151699 0.11320922915482852 4.386162334529373e-08 7.678574099403491e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="7.189315645895245e-05" sigma-channel="0.16896456494485462" sigma-noise="0.2990159518136188" total="0.3434524258389134">
        <stand>7.651089236608747e-07 3.7371719257068144e-06 0.0 6.943976615476205e-05 3.585058304688792e-08 1.822609134749999e-05 3.585058304688792e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 1.4217188308548675e-05 0.09872822020885984 0.07526546502955143 0.0711464162105712 2.853522578534451e-08 0.00010237702533953163</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.00022985091303392467" sigma-channel="0.1736673698126114" sigma-noise="0.34422809656423803" total="0.38555595006861315">
        <stand>1.9892371582683157e-06 1.3093546323842964e-08 0.0 5.407788780225531e-10 0.00011939408060042524 0.00015594098890760535 0.00011939408060042524 0.0</stand>
        <channel-parameters>0.09188934965130248 1.5576943685625758e-05 7.716497485555939e-05 0.10435110505495435 0.10405541987127238 8.843722768049786e-05 7.217545531720228e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="2.7380033014269712e-05" sigma-channel="0.19370383407969988" sigma-noise="0.3302689828720116" total="0.3828821974630777">
        <stand>1.2204331998751757e-06 1.9643740336243554e-05 0.0 1.3220057272865665e-05 2.3440658904515294e-08 1.3694130240455278e-05 2.3440658904515294e-08 0.0</stand>
        <channel-parameters>0.10358053793010347 0.00011106006417805879 0.11303250771032956 0.08142653160474946 0.08593955452050352 1.939976694064979e-08 1.689084094768995e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.00023625225764151243" sigma-channel="0.18932296659095013" sigma-noise="0.3000860077708409" total="0.35481664779681416">
        <stand>3.0742522462387876e-07 1.6098795074124652e-09 0.0 3.8476296066638466e-08 0.00011940238353509261 0.00016523067166752982 0.00011940238353509261 0.0</stand>
        <channel-parameters>0.10059155168458297 1.0496863171243038e-05 3.781098124080972e-05 0.11361417408151699 0.11320922915482852 8.861423311520772e-05 7.679904570514294e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00016029153057186123" sigma-channel="0.16896456839752008" sigma-noise="0.2990159518136188" total="0.3434524574175287">
        <stand>7.651089236608747e-07 1.1687176053055933e-05 0.0 2.8151907454467898e-05 8.435320757945475e-05 0.0001026291486182149 8.435320757945475e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 5.83918932908003e-05 0.09872822020885984 0.07526546502955143 0.0711464162105712 6.714082783115914e-05 6.27091449617449e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.00016686531371452965" sigma-channel="0.17366735361420574" sigma-noise="0.34422809656423803" total="0.38555591036791653">
        <stand>1.9892371582683157e-06 1.1266148388544806e-05 0.0 5.844259072372544e-05 4.4728419889688646e-08 0.00015587690446406703 4.4728419889688646e-08 0.0</stand>
        <channel-parameters>0.09188934965130248 4.9414508043880624e-05 7.716497485555939e-05 0.10435110505495435 0.10405541987127238 3.313110192465618e-08 7.214580589266038e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00015746611117223197" sigma-channel="0.193703830434099" sigma-noise="0.3302689828720116" total="0.38288222701991725">
        <stand>1.2204331998751757e-06 1.1686182732383418e-05 0.0 2.8107029944280488e-05 8.442090945970162e-05 9.804965478450573e-05 8.442090945970162e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 6.564534550379509e-05 0.11303250771032956 0.08142653160474946 0.08593955452050352 6.986774455049278e-05 4.490536592354436e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.0001756616354566081" sigma-channel="0.18932295348738495" sigma-noise="0.3000860077708409" total="0.35481660563456985">
        <stand>3.0742522462387876e-07 1.1254092442870019e-05 0.0 5.847755414577266e-05 5.9100916286623575e-08 0.00016525928034334558 5.9100916286623575e-08 0.0</stand>
        <channel-parameters>0.10059155168458297 5.47632295013917e-05 3.781098124080972e-05 0.11361417408151699 0.11320922915482852 4.386162334528288e-08 7.681233725183029e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="2.986870650132389e-05" sigma-channel="0.1689645660509359" sigma-noise="0.2990159518136188" total="0.343452420157327">
        <stand>7.651089236608747e-07 1.964394064570765e-05 0.0 1.31710613076188e-05 3.585058304689825e-08 1.8226091347500014e-05 3.585058304689825e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 0.0001026041632296861 0.09872822020885984 0.07526546502955143 0.0711464162105712 2.8535225785352732e-08 2.300753210726686e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.0002298509167792302" sigma-channel="0.1736673698169968" sigma-noise="0.34422809656423803" total="0.38555595007059074">
        <stand>1.9892371582683157e-06 4.658957399335328e-09 0.0 4.326374123689443e-08 0.00011939408060042524 0.00015594098890760535 0.00011939408060042524 0.0</stand>
        <channel-parameters>0.09188934965130248 1.562565722933735e-05 7.716497485555939e-05 0.10435110505495435 0.10405541987127238 8.843722768049786e-05 7.217547754056396e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="7.090257074963331e-05" sigma-channel="0.19370381629017006" sigma-noise="0.3302689828720116" total="0.3828821940491143">
        <stand>1.2204331998751757e-06 3.724204844451835e-06 0.0 6.945707363556594e-05 2.3440658904525638e-08 1.3694130240455298e-05 2.3440658904525638e-08 0.0</stand>
        <channel-parameters>0.10358053793010347 2.0205399747610214e-05 0.11303250771032956 0.08142653160474946 0.08593955452050352 1.9399766940658348e-08 7.293545247804946e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.00023625225549213185" sigma-channel="0.1893229665945395" sigma-noise="0.3000860077708409" total="0.3548166477987279">
        <stand>3.0742522462387876e-07 9.534979514408843e-09 0.0 1.9403845522808776e-08 0.00011940238353509261 0.00016523067166752982 0.00011940238353509261 0.0</stand>
        <channel-parameters>0.10059155168458297 1.0561499088561016e-05 3.781098124080972e-05 0.11361417408151699 0.11320922915482852 8.861423311520772e-05 7.679903254072227e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0001397791326173858" sigma-channel="0.1689645759541668" sigma-noise="0.2990159518136188" total="0.343452452174361">
        <stand>7.651089236608744e-07 1.1693936518358534e-05 0.0 2.811679739267537e-05 8.435320757945475e-05 6.61769659232149e-05 8.435320757945473e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 7.724929702972168e-05 0.09872822020885984 0.07526546502955145 0.07114641621057119 6.714082783115914e-05 6.267541248505358e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00016699880928908447" sigma-channel="0.17366735868926597" sigma-noise="0.34422809656423803" total="0.3855559127116933">
        <stand>1.9892371582683157e-06 1.1248395884821625e-05 0.0 5.8485313686084323e-05 4.4728419889703264e-08 0.00015600507335114368 4.472841988970293e-08 0.0</stand>
        <channel-parameters>0.09188934965130248 6.477634710478158e-05 7.7164974855577e-05 0.10435110505495435 0.10405541987127238 3.313110192466676e-08 7.220512696510589e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00014204246449540733" sigma-channel="0.19370383465581026" sigma-noise="0.3302689828720116" total="0.38288222312316916">
        <stand>1.2204331998751754e-06 1.1681762448311976e-05 0.0 2.8129986418419797e-05 8.442090945970162e-05 7.066139430359514e-05 8.442090945970161e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 7.709368877460039e-05 0.11303250771032956 0.08142653160474944 0.08593955452050353 6.986774455049278e-05 4.4920927502195046e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.0001756019653479741" sigma-channel="0.18932295281032568" sigma-noise="0.3000860077708409" total="0.35481660524376846">
        <stand>3.0742522462387866e-07 1.1262017542877016e-05 0.0 5.8458481695228845e-05 5.910091628663819e-08 0.0001652020629917141 5.910091628664081e-08 0.0</stand>
        <channel-parameters>0.10059155168458297 5.240926168824732e-05 3.7810981240790395e-05 0.11361417408151699 0.11320922915482852 4.386162334529567e-08 7.678574099403492e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="2.9868706501323887e-05" sigma-channel="0.1689645785274388" sigma-noise="0.2990159518136188" total="0.34345242629525713">
        <stand>7.651089236608744e-07 1.964394064570765e-05 0.0 1.31710613076188e-05 3.585058304688793e-08 1.8226091347500007e-05 3.5850583046893925e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 0.0001214240020119733 0.09872822020885984 0.07526546502955145 0.07114641621057119 2.8535225785349284e-08 2.300753210726686e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.0002298509167792302" sigma-channel="0.17366736911417366" sigma-noise="0.34422809656423803" total="0.3855559497540155">
        <stand>1.9892371582683157e-06 4.658957399334596e-09 0.0 4.326374123691362e-08 0.00011939408060042524 0.00015594098890760535 0.00011939408060042524 0.0</stand>
        <channel-parameters>0.09188934965130248 2.1510462472480737e-07 7.7164974855577e-05 0.10435110505495435 0.10405541987127238 8.843722768049786e-05 7.217547754056396e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="7.090257074963331e-05" sigma-channel="0.19370381782679175" sigma-noise="0.3302689828720116" total="0.3828821948265061">
        <stand>1.2204331998751754e-06 3.724204844451835e-06 0.0 6.945707363556594e-05 2.344065890449463e-08 1.3694130240455293e-05 2.3440658904521518e-08 0.0</stand>
        <channel-parameters>0.10358053793010347 3.167897010033665e-05 0.11303250771032956 0.08142653160474944 0.08593955452050353 1.939976694065494e-08 7.293545247804946e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.00023625225549213185" sigma-channel="0.18932296673609283" sigma-noise="0.3000860077708409" total="0.35481664787425793">
        <stand>3.0742522462387866e-07 9.534979514409575e-09 0.0 1.9403845522827966e-08 0.00011940238353509261 0.00016523067166752982 0.00011940238353509261 0.0</stand>
        <channel-parameters>0.10059155168458297 1.2850830984387427e-05 3.7810981240790395e-05 0.11361417408151699 0.11320922915482852 8.861423311520772e-05 7.679903254072227e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00016029153057186123" sigma-channel="0.1689645759495126" sigma-noise="0.2990159518136188" total="0.3434524611328004">
        <stand>7.651089236608744e-07 1.1687176053055933e-05 0.0 2.815190745446789e-05 8.435320757945475e-05 0.00010262914861821493 8.435320757945476e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 7.721173207308755e-05 0.09872822020885984 0.07526546502955145 0.07114641621057119 6.714082783115916e-05 6.27091449617449e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.00016686531371452962" sigma-channel="0.1736673588439066" sigma-noise="0.34422809656423803" total="0.3855559127235498">
        <stand>1.9892371582683157e-06 1.1266148388544806e-05 0.0 5.8442590723725436e-05 4.472841988971789e-08 0.000155876904464067 4.472841988971823e-08 0.0</stand>
        <channel-parameters>0.09188934965130248 6.525526989794279e-05 7.7164974855577e-05 0.10435110505495435 0.10405541987127238 3.31311019246781e-08 7.214580589266037e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.000157466111172232" sigma-channel="0.19370383466224406" sigma-noise="0.3302689828720116" total="0.38288222915897685">
        <stand>1.2204331998751754e-06 1.1686182732383415e-05 0.0 2.810702994428051e-05 8.442090945970162e-05 9.804965478450575e-05 8.442090945970163e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 7.71189158565215e-05 0.11303250771032956 0.08142653160474944 0.08593955452050353 6.986774455049279e-05 4.490536592354436e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00017566163545660804" sigma-channel="0.1893229617072196" sigma-noise="0.3000860077708409" total="0.35481661002050724">
        <stand>3.0742522462387866e-07 1.125409244287002e-05 0.0 5.8477554145772654e-05 5.910091628665283e-08 0.00016525928034334553 5.910091628665022e-08 0.0</stand>
        <channel-parameters>0.10059155168458297 7.817555957434017e-05 3.7810981240790395e-05 0.11361417408151699 0.11320922915482852 4.386162334530265e-08 7.681233725183027e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="7.189315645895247e-05" sigma-channel="0.16896456757652092" sigma-noise="0.2990159518136188" total="0.34345242713358576">
        <stand>7.651089236608744e-07 3.7371719257068144e-06 0.0 6.943976615476205e-05 3.58505830468776e-08 1.8226091347500024e-05 3.585058304685094e-08 0.0</stand>
        <channel-parameters>0.08986127804837765 3.303702709083591e-05 0.09872822020885984 0.07526546502955145 0.07114641621057119 2.853522578531507e-08 0.00010237702533953163</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.00022985091303392467" sigma-channel="0.17366736911423158" sigma-noise="0.34422809656423803" total="0.3855559497540394">
        <stand>1.9892371582683157e-06 1.3093546323847745e-08 0.0 5.407788780320006e-10 0.00011939408060042524 0.00015594098890760535 0.00011939408060042524 0.0</stand>
        <channel-parameters>0.09188934965130248 2.6381816843642183e-07 7.7164974855577e-05 0.10435110505495435 0.10405541987127238 8.843722768049786e-05 7.217545531720228e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="2.738003301426973e-05" sigma-channel="0.193703840997874" sigma-noise="0.3302689828720116" total="0.3828822009630494">
        <stand>1.2204331998751754e-06 1.9643740336243554e-05 0.0 1.3220057272865665e-05 2.344065890448429e-08 1.3694130240455314e-05 2.344065890447806e-08 0.0</stand>
        <channel-parameters>0.10358053793010347 0.00012253363453078523 0.11303250771032956 0.08142653160474944 0.08593955452050353 1.9399766940618974e-08 1.689084094768995e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.00023625225764151243" sigma-channel="0.1893229667404966" sigma-noise="0.3000860077708409" total="0.3548166478766091">
        <stand>3.0742522462387866e-07 1.6098795074172484e-09 0.0 3.847629606664792e-08 0.00011940238353509261 0.00016523067166752982 0.00011940238353509261 0.0</stand>
        <channel-parameters>0.10059155168458297 1.2915466901705437e-05 3.7810981240790395e-05 0.11361417408151699 0.11320922915482852 8.861423311520772e-05 7.679904570514294e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.411178551608528e-05" sigma-channel="0.16896590013338614" sigma-noise="0.2990159518136188" total="0.3434530794373158">
        <stand>1.3186212109348273e-06 1.9641736192799587e-05 0.0 1.3212087875223359e-05 3.585058304688792e-08 4.509764752267032e-05 1.8226091347500003e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 0.00012348171961660626 0.09866990986495498 0.07526467902244825 0.07123122339596226 1.4507034128427476e-05 2.1204067342206402e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.00019690196440644986" sigma-channel="0.1736673794384779" sigma-noise="0.34422809656423803" total="0.3855559361696435">
        <stand>3.8482913697278815e-07 1.5296474410763345e-10 0.0 4.62898384307547e-08 0.00011939408060042524 1.4060399957999678e-05 0.00015594098890760535 0.0</stand>
        <channel-parameters>0.09188934965130248 6.423662947650637e-06 5.3858116034877106e-05 0.10435113374694706 0.10405540663487842 0.00011550814472032349 5.525734518763384e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.00022833842111474143" sigma-channel="0.19370047076273048" sigma-noise="0.3302689828720116" total="0.38288056304734386">
        <stand>1.5676717442814945e-06 3.7394261499759052e-06 0.0 6.944685143738289e-05 2.3440658904515294e-08 0.0002170520645547309 1.3694130240455276e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 2.162601995921961e-05 0.11312012047810535 0.08133149769992178 0.08590672014297875 1.1333424380342955e-05 7.210315548600323e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.00020389198309320677" sigma-channel="0.18932297880484905" sigma-noise="0.3000860077708409" total="0.3548166342427075">
        <stand>2.9909658049775725e-06 1.0883407287585427e-08 0.0 5.6914345776136495e-09 0.00011940238353509261 2.2114901827936352e-06 0.00016523067166752982 0.0</stand>
        <channel-parameters>0.10059155168458297 2.331760736050104e-05 7.811139709582352e-05 0.11361414995100118 0.11320923196238462 0.00012262560280151848 5.550214395317525e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00017082781127115645" sigma-channel="0.16896589082566066" sigma-noise="0.2990159518136188" total="0.3434531130789974">
        <stand>1.3186212109348273e-06 1.1687031903284781e-05 0.0 2.810018082892198e-05 8.440305727071492e-05 0.00012945085510212507 6.612711623195474e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 7.928089788350618e-05 0.09866990986495498 0.07526467902244825 0.07123122339596226 5.263379370273167e-05 6.088224896366963e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.0001674691230503571" sigma-channel="0.17366738040250607" sigma-noise="0.34422809656423803" total="0.3855559226960653">
        <stand>3.8482913697278815e-07 1.1263467411205254e-05 0.0 5.8449042731608314e-05 6.408444353832587e-08 1.4105128377889373e-05 0.00015589626048771564 0.0</stand>
        <channel-parameters>0.09188934965130248 5.8627042609646395e-05 5.3858116034877106e-05 0.10435113374694706 0.10405540663487842 0.00011547501361839881 2.7214830585804245e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00018778686280469865" sigma-channel="0.19370048943499094" sigma-noise="0.3302689828720116" total="0.38288055045741615">
        <stand>1.5676717442814945e-06 1.169523911092436e-05 0.0 2.8128824916164222e-05 8.435552454405044e-05 0.00013263115509502932 9.811503970015689e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 6.70307817508611e-05 0.11312012047810535 0.08133149769992178 0.08590672014297875 8.120116893083573e-05 4.4066907943718935e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00017560854556885428" sigma-channel="0.1893229738546238" sigma-noise="0.3000860077708409" total="0.35481661647583673">
        <stand>2.9909658049775725e-06 1.1266240982939846e-05 0.0 5.844831761507187e-05 2.8608675815726494e-08 2.1523892665070044e-06 0.00016517157075124318 0.0</stand>
        <channel-parameters>0.10059155168458297 4.1959159283179734e-05 7.811139709582352e-05 0.11361414995100118 0.11320923196238462 0.00012258174117817317 1.2802912727498335e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.00022557249623209364" sigma-channel="0.16896588722026848" sigma-noise="0.2990159518136188" total="0.3434531428973797">
        <stand>1.3186212109348273e-06 3.725567148467378e-06 0.0 6.944755959485986e-05 3.585058304689826e-08 0.0002138040626815798 1.8226091347499993e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 3.504251119377195e-05 0.09866990986495498 0.07526467902244825 0.07123122339596226 1.4507034128427469e-05 0.00010052669810844153</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.00019690836819651368" sigma-channel="0.17366737943746677" sigma-noise="0.34422809656423803" total="0.38555593617245854">
        <stand>3.8482913697278815e-07 1.2237584299966507e-08 0.0 1.6470891837631223e-08 0.00011939408060042524 1.414985679777907e-05 0.00015594098890760535 0.0</stand>
        <channel-parameters>0.09188934965130248 6.353868835780917e-06 5.3858116034877106e-05 0.10435113374694706 0.10405540663487842 0.00011550814472032349 5.526223659890776e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.54396544260179e-05" sigma-channel="0.19370048941527296" sigma-noise="0.3302689828720116" total="0.38288050841037163">
        <stand>1.5676717442814945e-06 1.9646631787801367e-05 0.0 1.3166245130915147e-05 2.3440658904504965e-08 4.821024563532768e-05 1.3694130240455285e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 0.00011241031646058142 0.11312012047810535 0.08133149769992178 0.08590672014297875 1.1333424380342963e-05 1.601509882278396e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.00020389073778021675" sigma-channel="0.18932297880841484" sigma-noise="0.3000860077708409" total="0.35481663424389454">
        <stand>2.9909658049775725e-06 5.488572845070632e-09 0.0 3.3709176280133116e-08 0.00011940238353509261 2.0932883502203736e-06 0.00016523067166752982 0.0</stand>
        <channel-parameters>0.10059155168458297 2.3348895335726915e-05 7.811139709582352e-05 0.11361414995100118 0.11320923196238462 0.00012262560280151848 5.5501153520834896e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.0001879725368981557" sigma-channel="0.1689659023250104" sigma-noise="0.2990159518136188" total="0.34345312769166036">
        <stand>1.3186212109348273e-06 1.1680271437982182e-05 0.0 2.8135290890714522e-05 8.440305727071492e-05 0.00012945085510212507 0.00010257929892695476 0.0</stand>
        <channel-parameters>0.08986127804837765 7.924333292687201e-05 0.09866990986495498 0.07526467902244825 0.07123122339596226 8.164786195958663e-05 6.0848516486978305e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0001675619731643996" sigma-channel="0.17366738523009959" sigma-noise="0.34422809656423803" total="0.3855559249109175">
        <stand>3.8482913697278815e-07 1.1251076862161178e-05 0.0 5.8478861678201446e-05 6.408444353834048e-08 1.4105128377889373e-05 0.00015598571732749504 0.0</stand>
        <channel-parameters>0.09188934965130248 7.140457439307798e-05 5.3858116034877106e-05 0.10435113374694706 0.10405540663487842 0.00011554127582224815 3.2106241859714814e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00017504516776152145" sigma-channel="0.19370048124679307" sigma-noise="0.3302689828720116" total="0.3828805402777256">
        <stand>1.5676717442814945e-06 1.1690818826852917e-05 0.0 2.8151781390303524e-05 8.435552454405044e-05 0.0001326311550950293 7.072677921924635e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 6.700555466893994e-05 0.11312012047810535 0.08133149769992178 0.08590672014297875 5.853432017014984e-05 4.4051346365068255e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00017573178748059008" sigma-channel="0.18932299000546585" sigma-noise="0.3000860077708409" total="0.35481662515461704">
        <stand>2.9909658049775725e-06 1.1249869002807188e-05 0.0 5.8487718225929635e-05 2.860867581571188e-08 2.1523892665070044e-06 0.00016528977258381647 0.0</stand>
        <channel-parameters>0.10059155168458297 8.862566197940773e-05 7.811139709582352e-05 0.11361414995100118 0.11320923196238462 0.00012266946442486377 1.3793345067867546e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.00022557249623209364" sigma-channel="0.16896588436524693" sigma-noise="0.2990159518136188" total="0.3434531414928177">
        <stand>1.3186212109348275e-06 3.725567148467378e-06 0.0 6.944755959485986e-05 3.585058304687759e-08 0.0002138040626815798 1.822609134749999e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 1.6222672411484716e-05 0.09866990986495498 0.07526467902244825 0.07123122339596226 1.4507034128427464e-05 0.00010052669810844152</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.00019690836819651368" sigma-channel="0.1736673795803534" sigma-noise="0.34422809656423803" total="0.38555593623681944">
        <stand>3.848291369727881e-07 1.2237584299967154e-08 0.0 1.6470891837619193e-08 0.00011939408060042524 1.4149856797779085e-05 0.00015594098890760535 0.0</stand>
        <channel-parameters>0.09188934965130248 9.486893018281244e-06 5.3858116034894704e-05 0.10435113374694706 0.10405540663487842 0.00011550814472032349 5.526223659890774e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.543965442601791e-05" sigma-channel="0.19370049641354675" sigma-noise="0.3302689828720116" total="0.38288051195082107">
        <stand>1.567671744281494e-06 1.9646631787801367e-05 0.0 1.3166245130915153e-05 2.344065890450496e-08 4.821024563532769e-05 1.369413024045529e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 0.00012388388681330783 0.11312012047810535 0.08133149769992178 0.08590672014297875 1.1333424380342967e-05 1.6015098822783973e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.00020389073778021675" sigma-channel="0.1893229773686348" sigma-noise="0.3000860077708409" total="0.354816633475657">
        <stand>2.9909658049775725e-06 5.488572845071278e-09 0.0 3.3709176280145147e-08 0.00011940238353509261 2.0932883502203567e-06 0.00016523067166752982 0.0</stand>
        <channel-parameters>0.10059155168458297 6.3434737221533e-08 7.811139709584286e-05 0.11361414995100118 0.11320923196238462 0.00012262560280151848 5.550115352083488e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00017082781127115645" sigma-channel="0.1689658830432581" sigma-noise="0.2990159518136188" total="0.3434531092503509">
        <stand>1.3186212109348275e-06 1.1687031903284785e-05 0.0 2.8100180828921998e-05 8.440305727071489e-05 0.00012945085510212507 6.612711623195476e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 6.0461059101218923e-05 0.09866990986495498 0.07526467902244825 0.07123122339596226 5.263379370273169e-05 6.088224896366963e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.0001674691230503571" sigma-channel="0.1736673864725111" sigma-noise="0.34422809656423803" total="0.3855559254302002">
        <stand>3.848291369727881e-07 1.1263467411205254e-05 0.0 5.8449042731608314e-05 6.408444353831126e-08 1.4105128377889373e-05 0.00015589626048771564 0.0</stand>
        <channel-parameters>0.09188934965130248 7.446780446370858e-05 5.3858116034894704e-05 0.10435113374694706 0.10405540663487842 0.00011547501361839881 2.721483058580552e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00018778686280469868" sigma-channel="0.19370049374527323" sigma-noise="0.3302689828720116" total="0.3828805526380017">
        <stand>1.567671744281494e-06 1.1695239110924356e-05 0.0 2.8128824916164222e-05 8.435552454405045e-05 0.00013263115509502932 9.811503970015692e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 7.850435210358752e-05 0.11312012047810535 0.08133149769992178 0.08590672014297875 8.120116893083576e-05 4.406690794371894e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00017560854556885428" sigma-channel="0.18932298049106225" sigma-noise="0.3000860077708409" total="0.35481662001690617">
        <stand>2.9909658049775725e-06 1.1266240982939846e-05 0.0 5.844831761507187e-05 2.860867581574111e-08 2.152389266507002e-06 0.00016517157075124318 0.0</stand>
        <channel-parameters>0.10059155168458297 6.53714893561282e-05 7.811139709584286e-05 0.11361414995100118 0.11320923196238462 0.00012258174117817317 1.2802912727495605e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.411178551608524e-05" sigma-channel="0.16896588742778715" sigma-noise="0.2990159518136188" total="0.3434530731866427">
        <stand>1.3186212109348275e-06 1.9641736192799587e-05 0.0 1.3212087875223348e-05 3.585058304686726e-08 4.509764752267029e-05 1.822609134749998e-05 0.0</stand>
        <channel-parameters>0.08986127804837765 0.00010466188083431901 0.09866990986495498 0.07526467902244825 0.07123122339596226 1.4507034128427455e-05 2.1204067342206392e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.00019690196440644986" sigma-channel="0.17366737957499837" sigma-noise="0.34422809656423803" total="0.38555593623113693">
        <stand>3.848291369727881e-07 1.529647441110376e-10 0.0 4.628983843075242e-08 0.00011939408060042524 1.4060399957999663e-05 0.00015594098890760535 0.0</stand>
        <channel-parameters>0.09188934965130248 9.41709890641154e-06 5.3858116034894704e-05 0.10435113374694706 0.10405540663487842 0.00011550814472032349 5.5257345187633844e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.00022833842111474143" sigma-channel="0.1937004723835271" sigma-noise="0.3302689828720116" total="0.38288056386730995">
        <stand>1.567671744281494e-06 3.7394261499759052e-06 0.0 6.94468514373829e-05 2.344065890451529e-08 0.0002170520645547309 1.36941302404553e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 3.309959031194603e-05 0.11312012047810535 0.08133149769992178 0.08590672014297875 1.1333424380342977e-05 7.210315548600325e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.00020389198309320677" sigma-channel="0.18932297736893822" sigma-noise="0.3000860077708409" total="0.3548166334765345">
        <stand>2.9909658049775725e-06 1.0883407287588831e-08 0.0 5.6914345776113714e-09 0.00011940238353509261 2.2114901827936475e-06 0.00016523067166752982 0.0</stand>
        <channel-parameters>0.10059155168458297 9.472271244742072e-08 7.811139709584286e-05 0.11361414995100118 0.11320923196238462 0.00012262560280151848 5.550214395317527e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00018797253689815564" sigma-channel="0.16896589454679245" sigma-noise="0.2990159518136188" total="0.34345312386507243">
        <stand>1.3186212109348275e-06 1.1680271437982183e-05 0.0 2.8135290890714495e-05 8.440305727071489e-05 0.00012945085510212504 0.00010257929892695473 0.0</stand>
        <channel-parameters>0.08986127804837765 6.042349414458479e-05 0.09866990986495498 0.07526467902244825 0.07123122339596226 8.16478619595866e-05 6.084851648697829e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0001675619731643996" sigma-channel="0.1736673794395016" sigma-noise="0.34422809656423803" total="0.385555922302637">
        <stand>3.848291369727881e-07 1.1251076862161178e-05 0.0 5.8478861678201446e-05 6.408444353829662e-08 1.4105128377889373e-05 0.00015598571732749504 0.0</stand>
        <channel-parameters>0.09188934965130248 5.556381253901579e-05 5.3858116034894704e-05 0.10435113374694706 0.10405540663487842 0.00011554127582224815 3.2106241859686465e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00017504516776152147" sigma-channel="0.19370048555558125" sigma-noise="0.3302689828720116" total="0.3828805424575553">
        <stand>1.567671744281494e-06 1.1690818826852912e-05 0.0 2.8151781390303527e-05 8.435552454405045e-05 0.00013263115509502935 7.072677921924632e-05 0.0</stand>
        <channel-parameters>0.10358053793010347 7.847912502166635e-05 0.11312012047810535 0.08133149769992178 0.08590672014297875 5.853432017014981e-05 4.405134636506827e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.00017573178748059008" sigma-channel="0.18932298049333687" sigma-noise="0.3000860077708409" total="0.3548166200791371">
        <stand>2.9909658049775725e-06 1.1249869002807188e-05 0.0 5.8487718225929635e-05 2.860867581575573e-08 2.152389266507002e-06 0.00016528977258381647 0.0</stand>
        <channel-parameters>0.10059155168458297 6.521333190645927e-05 7.811139709584286e-05 0.11361414995100118 0.11320923196238462 0.00012266946442486377 1.3793345067897464e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.00020841705427985133" sigma-channel="0.17187750003398888" sigma-noise="0.2990159518136188" total="0.3448948504901265">
        <stand>2.5459939940655407e-06 7.953118905131158e-06 0.0 4.134177392939056e-05 8.435320757945475e-05 0.00012948670568517192 0.00013332862213037296 0.0</stand>
        <channel-parameters>0.08986127804837765 4.408069241363151e-05 4.193526125856636e-05 0.10650489030023032 0.1006156922592022 0.00010612274648820069 3.968718350978032e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.00014032975234106894" sigma-channel="0.17062176215760191" sigma-noise="0.34422809656423803" total="0.38419368537033904">
        <stand>2.7249562997815744e-06 1.6543159146229643e-05 0.0 3.9766646501674215e-05 4.4728419889703264e-08 0.00013349920897831458 2.8126354680558503e-06 0.0</stand>
        <channel-parameters>0.09188934965130248 9.287263252301843e-05 0.1437640824941487 1.691726393551965e-05 9.483357585581738e-05 2.083366964423971e-06 6.178814080285233e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0002115771808273494" sigma-channel="0.1968207840424416" sigma-noise="0.3302689828720116" total="0.38446855117590306">
        <stand>1.923294123188381e-06 7.95684955370124e-06 0.0 4.1298734731180854e-05 8.442090945970162e-05 0.00013260771443612482 0.00013520581185500852 0.0</stand>
        <channel-parameters>0.10358053793010347 4.376005043569627e-05 3.1409400542285344e-05 0.1151325048203793 0.12146597597087085 0.0001118979312694686 2.8031794692125453e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="0.00012672942735804163" sigma-channel="0.18714306036946912" sigma-noise="0.3000860077708409" total="0.35365824345636243">
        <stand>1.4252331589774194e-06 1.6535569447774487e-05 0.0 3.981480338254878e-05 5.910091628663819e-08 0.00011724999426858557 2.1262835998164863e-05 0.0</stand>
        <channel-parameters>0.10059155168458297 0.00010204306296633587 0.15780951600249912 8.345772625780595e-05 2.8910672489466416e-05 1.5780169960158667e-05 5.450115678524991e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.0002084328826100389" sigma-channel="0.17187750003838034" sigma-noise="0.2990159518136188" total="0.3448948505018803">
        <stand>2.5459939940655407e-06 7.94841874296547e-06 0.0 4.13173639255394e-05 8.440305727071489e-05 0.00012945085510212507 0.0001333644727134198 0.0</stand>
        <channel-parameters>0.08986127804837765 4.405457566278307e-05 4.193526125856636e-05 0.10650489030023032 0.1006156922592022 0.00010615128171398601 3.965887848946963e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.00013038339278982142" sigma-channel="0.17062177506181755" sigma-noise="0.34422809656423803" total="0.38419368759691114">
        <stand>2.7249562997815744e-06 1.6532899541989457e-05 0.0 3.981992912686588e-05 6.408444353832587e-08 1.4105128377889372e-05 0.0001222067160684811 0.0</stand>
        <channel-parameters>0.09188934965130248 9.281337869522777e-05 0.1437640824941487 1.691726393551965e-05 9.483357585581738e-05 9.052059464492183e-05 6.528361021262389e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.0002115900680615833" sigma-channel="0.19682078481159954" sigma-noise="0.3302689828720116" total="0.38446855157674986">
        <stand>1.923294123188381e-06 7.956521011107355e-06 0.0 4.134637900718398e-05 8.435552454405045e-05 0.00013263115509502932 0.00013522925251391302 0.0</stand>
        <channel-parameters>0.10358053793010347 4.705943003020892e-05 3.1409400542285344e-05 0.1151325048203793 0.12146597597087085 0.00011191733103640924 2.8010072125695567e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00010722767096477541" sigma-channel="0.18714306593475488" sigma-noise="0.3000860077708409" total="0.35365823995076745">
        <stand>1.4252331589774194e-06 1.6532694435484834e-05 0.0 3.9829734582492254e-05 2.8608675815726488e-08 2.1523892665070057e-06 9.813954753692771e-05 0.0</stand>
        <channel-parameters>0.10059155168458297 0.00010202638899528981 0.15780951600249912 8.345772625780595e-05 2.8910672489466416e-05 7.283406315504904e-05 1.0004985339654887e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.00020836815358797346" sigma-channel="0.17187750009352734" sigma-noise="0.2990159518136188" total="0.3448948504902506">
        <stand>2.5459939940655407e-06 7.96305013920105e-06 0.0 4.131787354069264e-05 8.435320757945476e-05 0.00012941500451907817 0.00013332862213037296 0.0</stand>
        <channel-parameters>0.08986127804837765 4.435851600920277e-05 4.193526125856636e-05 0.10650489030023032 0.1006156922592022 0.00010612274648820069 3.963544725645482e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="0.00011384533311171453" sigma-channel="0.17062175789091266" sigma-noise="0.34422809656423803" total="0.3841936747146984">
        <stand>2.7249562997815744e-06 1.6531074526673784e-05 0.0 3.982940723194261e-05 4.472841988970326e-08 0.0001052889522225359 2.812635468055865e-06 0.0</stand>
        <channel-parameters>0.09188934965130248 9.280283841114873e-05 0.1437640824941487 1.691726393551965e-05 9.483357585581738e-05 2.083366964423982e-06 4.8731440983689254e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.00021160937362076285" sigma-channel="0.19682078479873882" sigma-noise="0.3302689828720116" total="0.3844685515807913">
        <stand>1.923294123188381e-06 7.950356084124226e-06 0.0 4.13143618371172e-05 8.442090945970161e-05 0.00013265459575393382 0.00013520581185500852 0.0</stand>
        <channel-parameters>0.10358053793010347 4.7024246065665554e-05 3.1409400542285344e-05 0.1151325048203793 0.12146597597087085 0.0001118979312694686 2.8056261971093822e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.00013071456529027415" sigma-channel="0.1871430609799706" sigma-noise="0.3000860077708409" total="0.3536582452298995">
        <stand>1.4252331589774194e-06 1.6540964282217003e-05 0.0 3.978678564084628e-05 5.910091628663819e-08 0.00012155477280159962 2.126283599816485e-05 0.0</stand>
        <channel-parameters>0.10059155168458297 0.00010207435094156174 0.15780951600249912 8.345772625780595e-05 2.8910672489466416e-05 1.5780169960158656e-05 5.6502140688760245e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00020838265393435668" sigma-channel="0.17187750008652314" sigma-noise="0.2990159518136188" total="0.34489485049552077">
        <stand>2.5459939940655407e-06 7.958349977035366e-06 0.0 4.129346353684148e-05 8.440305727071487e-05 0.00012945085510212507 0.00013329277154732605 0.0</stand>
        <channel-parameters>0.08986127804837765 4.4332399258354346e-05 4.193526125856636e-05 0.10650489030023032 0.1006156922592022 0.00010609421126241535 3.971061474279512e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.00012511344177554358" sigma-channel="0.17062177292860747" sigma-noise="0.34422809656423803" total="0.3841936848972312">
        <stand>2.7249562997815744e-06 1.654133413091397e-05 0.0 3.977612460675094e-05 6.408444353832589e-08 1.4105128377889341e-05 0.00011658144513236939 0.0</stand>
        <channel-parameters>0.09188934965130248 9.286209223893938e-05 0.1437640824941487 1.691726393551965e-05 9.483357585581738e-05 8.635386071607389e-05 6.528338797900687e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00021155729960880865" sigma-channel="0.19682078403962994" sigma-noise="0.3302689828720116" total="0.38446855116352335">
        <stand>1.923294123188381e-06 7.963014480684367e-06 0.0 4.133075190124764e-05 8.435552454405046e-05 0.00013263115509502932 0.00013518237119610399 0.0</stand>
        <channel-parameters>0.10358053793010347 4.3795234400239646e-05 3.1409400542285344e-05 0.1151325048203793 0.12146597597087085 0.00011187853150252796 2.803453940466394e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00014713554260673627" sigma-channel="0.18714308091416026" sigma-noise="0.3000860077708409" total="0.35365826222888247">
        <stand>1.4252331589774194e-06 1.6543839294506656e-05 0.0 3.9771854440902806e-05 2.860867581572648e-08 2.1523892665070354e-06 0.00014066521953325748 0.0</stand>
        <channel-parameters>0.10059155168458297 0.0001020910249126078 0.15780951600249912 8.345772625780595e-05 2.8910672489466416e-05 0.00010439440307536638 1.000485369544835e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.00020836815358797346" sigma-channel="0.1718775059809371" sigma-noise="0.2990159518136188" total="0.34489485342422677">
        <stand>2.5459939940655407e-06 7.963050139201052e-06 0.0 4.131787354069264e-05 8.435320757945475e-05 0.00012941500451907817 0.00013332862213037296 0.0</stand>
        <channel-parameters>0.08986127804837765 6.317835479149002e-05 4.1935261258566346e-05 0.10650489030023033 0.10061569225920218 0.00010612274648820069 3.96354472564548e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="0.00011384533311171449" sigma-channel="0.1706217500103068" sigma-noise="0.34422809656423803" total="0.38419367121489373">
        <stand>2.7249562997815744e-06 1.6531074526673784e-05 0.0 3.98294072319426e-05 4.4728419889688646e-08 0.00010528895222253586 2.8126354680558312e-06 0.0</stand>
        <channel-parameters>0.09188934965130248 7.696207655708656e-05 0.1437640824941487 1.691726393551965e-05 9.48335758557919e-05 2.083366964423957e-06 4.873144098368924e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.00021160937362076285" sigma-channel="0.19682078787441706" sigma-noise="0.3302689828720116" total="0.38446855315532164">
        <stand>1.92329412318838e-06 7.950356084124223e-06 0.0 4.13143618371172e-05 8.442090945970162e-05 0.00013265459575393382 0.00013520581185500852 0.0</stand>
        <channel-parameters>0.10358053793010347 5.849781641839194e-05 3.140940054231304e-05 0.11513250482037933 0.12146597597087085 0.0001118979312694686 2.8056261971093822e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0001307145652902741" sigma-channel="0.18714304967455617" sigma-noise="0.3000860077708409" total="0.35365823924748613">
        <stand>1.4252331589774196e-06 1.6540964282217003e-05 0.0 3.978678564084626e-05 5.9100916286623575e-08 0.00012155477280159956 2.1262835998164884e-05 0.0</stand>
        <channel-parameters>0.10059155168458297 7.866202086861329e-05 0.15780951600249912 8.345772625780595e-05 2.8910672489438687e-05 1.578016996015868e-05 5.6502140688760225e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00020843288261003894" sigma-channel="0.1718774962449411" sigma-noise="0.2990159518136188" total="0.3448948486114292">
        <stand>2.5459939940655407e-06 7.94841874296547e-06 0.0 4.13173639255394e-05 8.440305727071492e-05 0.00012945085510212507 0.00013336447271341983 0.0</stand>
        <channel-parameters>0.08986127804837765 2.5234736880495823e-05 4.1935261258566346e-05 0.10650489030023033 0.10061569225920218 0.00010615128171398604 3.965887848946962e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.00013038339278982142" sigma-channel="0.1706217671802339" sigma-noise="0.34422809656423803" total="0.38419368409667204">
        <stand>2.7249562997815744e-06 1.6532899541989457e-05 0.0 3.981992912686588e-05 6.408444353831126e-08 1.4105128377889377e-05 0.0001222067160684811 0.0</stand>
        <channel-parameters>0.09188934965130248 7.697261684116562e-05 0.1437640824941487 1.691726393551965e-05 9.48335758557919e-05 9.052059464492183e-05 6.5283610212623905e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.0002115900680615833" sigma-channel="0.19682078788932877" sigma-noise="0.3302689828720116" total="0.38446855315233025">
        <stand>1.92329412318838e-06 7.956521011107351e-06 0.0 4.134637900718399e-05 8.435552454405044e-05 0.00013263115509502932 0.00013522925251391302 0.0</stand>
        <channel-parameters>0.10358053793010347 5.853300038293535e-05 3.140940054231304e-05 0.11513250482037933 0.12146597597087085 0.00011191733103640924 2.8010072125695567e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00010722767096477541" sigma-channel="0.187143054635341" sigma-noise="0.3000860077708409" total="0.3536582339715291">
        <stand>1.4252331589774196e-06 1.6532694435484834e-05 0.0 3.9829734582492254e-05 2.8608675815741122e-08 2.1523892665070006e-06 9.813954753692771e-05 0.0</stand>
        <channel-parameters>0.10059155168458297 7.861405892234136e-05 0.15780951600249912 8.345772625780595e-05 2.8910672489438687e-05 7.283406315504902e-05 1.000498533965486e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.00020841705427985136" sigma-channel="0.17187749623769" sigma-noise="0.2990159518136188" total="0.34489484859825037">
        <stand>2.5459939940655407e-06 7.953118905131158e-06 0.0 4.1341773929390575e-05 8.435320757945473e-05 0.00012948670568517195 0.00013332862213037296 0.0</stand>
        <channel-parameters>0.08986127804837765 2.5260853631344273e-05 4.1935261258566346e-05 0.10650489030023033 0.10061569225920218 0.00010612274648820069 3.9687183509780323e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.000140329752341069" sigma-channel="0.17062175427051646" sigma-noise="0.34422809656423803" total="0.3841936818676568">
        <stand>2.7249562997815744e-06 1.6543159146229643e-05 0.0 3.976664650167423e-05 4.472841988968865e-08 0.00013349920897831464 2.812635468055846e-06 0.0</stand>
        <channel-parameters>0.09188934965130248 7.703187066895626e-05 0.1437640824941487 1.691726393551965e-05 9.48335758557919e-05 2.083366964423968e-06 6.178814080285235e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.00021157718082734936" sigma-channel="0.19682078182589416" sigma-noise="0.3302689828720116" total="0.38446855004118713">
        <stand>1.92329412318838e-06 7.95684955370124e-06 0.0 4.1298734731180854e-05 8.442090945970163e-05 0.0001326077144361248 0.00013520581185500852 0.0</stand>
        <channel-parameters>0.10358053793010347 3.228648008296986e-05 3.140940054231304e-05 0.11513250482037933 0.12146597597087085 0.0001118979312694686 2.8031794692125463e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="0.00012672942735804168" sigma-channel="0.1871430490679689" sigma-noise="0.3000860077708409" total="0.35365823747602027">
        <stand>1.4252331589774196e-06 1.6535569447774487e-05 0.0 3.9814803382548795e-05 5.9100916286623575e-08 0.00011724999426858562 2.1262835998164867e-05 0.0</stand>
        <channel-parameters>0.10059155168458297 7.863073289338741e-05 0.15780951600249912 8.345772625780595e-05 2.8910672489438687e-05 1.578016996015867e-05 5.450115678524992e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00020838265393435668" sigma-channel="0.1718775059710732" sigma-noise="0.2990159518136188" total="0.3448948534280718">
        <stand>2.5459939940655407e-06 7.958349977035364e-06 0.0 4.129346353684146e-05 8.440305727071492e-05 0.00012945085510212507 0.00013329277154732603 0.0</stand>
        <channel-parameters>0.08986127804837765 6.315223804064158e-05 4.1935261258566346e-05 0.10650489030023033 0.10061569225920218 0.00010609421126241532 3.9710614742795145e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.00012511344177554363" sigma-channel="0.1706217650425011" sigma-noise="0.34422809656423803" total="0.38419368139498355">
        <stand>2.7249562997815744e-06 1.6541334130913967e-05 0.0 3.9776124606750956e-05 6.408444353831125e-08 1.4105128377889407e-05 0.00011658144513236941 0.0</stand>
        <channel-parameters>0.09188934965130248 7.70213303848772e-05 0.1437640824941487 1.691726393551965e-05 9.48335758557919e-05 8.63538607160739e-05 6.528338797900715e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00021155729960880868" sigma-channel="0.19682078182103147" sigma-noise="0.3302689828720116" total="0.38446855002775737">
        <stand>1.92329412318838e-06 7.963014480684372e-06 0.0 4.133075190124765e-05 8.435552454405042e-05 0.00013263115509502932 0.000135182371196104 0.0</stand>
        <channel-parameters>0.10358053793010347 3.232166404751324e-05 3.140940054231304e-05 0.11513250482037933 0.12146597597087085 0.00011187853150252796 2.8034539404663927e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00014713554260673627" sigma-channel="0.18714306960666108" sigma-noise="0.3000860077708409" total="0.3536582562453656">
        <stand>1.4252331589774196e-06 1.6543839294506653e-05 0.0 3.9771854440902806e-05 2.860867581574113e-08 2.1523892665069714e-06 0.00014066521953325748 0.0</stand>
        <channel-parameters>0.10059155168458297 7.867869483965933e-05 0.15780951600249912 8.345772625780595e-05 2.8910672489438687e-05 0.00010439440307536641 1.0004853695448054e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="0.12402920550534695" sigma-channel="0.21101793493775017" sigma-noise="0.2990159518136188" total="0.38642250467937883">
        <stand>7.651089236608745e-07 1.1690556285707236e-05 0.12341363262625545 2.8134352423571627e-05 3.6152546417116224e-21 9.446852848822892e-05 3.6152546417116224e-21 0.012341363262625546</stand>
        <channel-parameters>0.08986127804837765 0.094099012193128 0.09872822020885984 0.07526546502955145 0.07114641621057122 4.705484541444366e-21 0.08440930781525635</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="0.2540680093962952" sigma-channel="0.20973349292890264" sigma-noise="0.34422809656423803" total="0.47647840865981783">
        <stand>1.9892371582683157e-06 8.876251861589088e-09 1.1614505611999069e-05 2.1361481179438847e-08 5.2928133229081094e-21 0.25406800912037836 6.997354654481826e-22 1.1614505611999084e-06</stand>
        <channel-parameters>0.09188934965130248 5.8613297113507194e-05 7.716497485555942e-05 0.10435110505495437 0.1040554198712724 5.183059692972724e-22 0.11759163471986382</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="0.12395903078894634" sigma-channel="0.22453293087428566" sigma-noise="0.3302689828720116" total="0.4181608295960357">
        <stand>1.2204331998751757e-06 1.1683972590347694e-05 0.1233438367232573 2.8118508181350147e-05 3.606283786521271e-21 3.6156466630654104e-05 1.3097448577913073e-21 0.012334383672325729</stand>
        <channel-parameters>0.10358053793010344 0.09659985102234311 0.11303250771032955 0.08142653160474947 0.08593955452050353 1.0839603569322645e-21 0.059685367653392996</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="0.2540949869460736" sigma-channel="0.22314410160582962" sigma-noise="0.3000860077708409" total="0.45211631748084397">
        <stand>3.074252246238788e-07 3.962550003498305e-09 0.0001239263691420506 9.536225271912686e-09 5.360576569878196e-21 0.2540949564232007 7.674987124182687e-22 1.2392636914205056e-05</stand>
        <channel-parameters>0.10059155168458296 4.379881416906678e-05 3.781098124080972e-05 0.11361417408151701 0.11320922915482855 5.695975892965785e-22 0.11811061063722653</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="0.12402913355381091" sigma-channel="0.2109157306578453" sigma-noise="0.2990159518136188" total="0.3863666792673071">
        <stand>7.651089236608745e-07 1.1690556285707236e-05 0.1234135833282432 2.8134352423571634e-05 3.6152546417116224e-21 5.8016345793228905e-05 5.911793570441586e-21 0.012341358332824322</stand>
        <channel-parameters>0.08986127804837765 0.09398219084158975 0.09872822020885984 0.07526546502955145 0.07114641621057122 2.8775573144189377e-21 0.08428392325780953</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="0.2537561886506854" sigma-channel="0.20965260456381324" sigma-noise="0.34422809656423803" total="0.47627660066725014">
        <stand>1.9892371582683157e-06 8.876251861588572e-09 0.00017579289114841914 2.1361481179434255e-08 6.997354654481826e-22 0.25375612714256307 6.997354654481826e-22 1.7579289114841916e-05</stand>
        <channel-parameters>0.09188934965130248 8.98158980284703e-05 7.716497485555942e-05 0.10435110505495437 0.1040554198712724 5.183059692972724e-22 0.11744728378700603</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="0.12395907419716755" sigma-channel="0.22445262143081876" sigma-noise="0.3302689828720116" total="0.41811772551555193">
        <stand>1.2204331998751757e-06 1.1683972590347694e-05 0.12334386895642592 2.8118508181350147e-05 3.606283786521271e-21 6.354472711156467e-05 1.3097448577913073e-21 0.012334386895642596</stand>
        <channel-parameters>0.10358053793010344 0.09646858555841746 0.11303250771032955 0.08142653160474947 0.08593955452050353 2.98460317456692e-21 0.05959554135996724</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="0.25376449830618397" sigma-channel="0.22306283676804128" sigma-noise="0.3000860077708409" total="0.4518905418433055">
        <stand>3.074252246238788e-07 3.962550003498564e-09 4.026343373099163e-05 9.536225271909626e-09 5.360576569878196e-21 0.25376449507986554 5.360576569878196e-21 4.026343373099161e-06</stand>
        <channel-parameters>0.10059155168458296 2.2740451909262736e-05 3.781098124080972e-05 0.11361417408151701 0.11320922915482855 3.978340864992002e-21 0.11795701255898063</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="0.49611669503065076" sigma-channel="0.532881833334838" sigma-noise="0.2990159518136188" total="0.7870866298098566">
        <stand>7.651089236608745e-07 1.1690556285707233e-05 0.49365445655741685 2.8134352423571627e-05 2.9783239231966716e-21 0.0003231958399104156 6.817849944667079e-22 0.049365445655741684</stand>
        <channel-parameters>0.08986127804837765 0.3762208167452046 0.09872822020885984 0.07526546502955143 0.0711464162105712 4.198520349574033e-21 0.3374491544248552</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="1.0158042561166376" sigma-channel="0.5012000153683186" sigma-noise="0.34422809656423803" total="1.1838719206967097">
        <stand>1.989237158268316e-06 8.876251861589472e-09 0.00029272755434424017 2.1361481179435003e-08 1.7941359956671964e-21 1.0158042135147907 6.387213853127124e-21 2.9272755434424007e-05</stand>
        <channel-parameters>0.09188934965130248 0.00028125708982647333 7.716497485555939e-05 0.10435110505495435 0.10405541987127238 4.731118016340096e-21 0.4701500124801686</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="0.49583617138514163" sigma-channel="0.493565305139264" sigma-noise="0.3302689828720116" total="0.7736522606044678">
        <stand>1.2204331998751757e-06 1.1683972590347697e-05 0.4933753952431658 2.8118508181350144e-05 7.535518359895193e-21 0.00018570825724398228 5.238979431165229e-21 0.04933753952431657</stand>
        <channel-parameters>0.10358053793010345 0.38620250589348404 0.11303250771032955 0.08142653160474946 0.08593955452050352 4.335841427729058e-21 0.23860673117343328</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="1.015884164602556" sigma-channel="0.508750831244382" sigma-noise="0.3000860077708409" total="1.1751168691844756">
        <stand>3.0742522462387887e-07 3.962550003499273e-09 0.00024941881853116803 9.536225271910797e-09 1.0709238722706707e-20 1.0158841336778 1.523083007786852e-21 2.4941881853116803e-05</stand>
        <channel-parameters>0.10059155168458296 0.00014360771328656102 3.781098124080972e-05 0.11361417408151701 0.11320922915482855 1.1303529185091084e-21 0.4722120454315372</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="0.4961166230802911" sigma-channel="0.532719958883144" sigma-noise="0.2990159518136188" total="0.7869769994911253">
        <stand>7.651089236608745e-07 1.1690556285707233e-05 0.49365440726057785 2.8134352423571627e-05 7.571401780656599e-21 0.0002867436572154157 5.2748628519266346e-21 0.049365440726057794</stand>
        <channel-parameters>0.08986127804837765 0.3761039953936663 0.09872822020885984 0.07526546502955143 0.0711464162105712 4.198520349574033e-21 0.3373237698674084</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="1.0154924353541104" sigma-channel="0.5010646281490375" sigma-noise="0.34422809656423803" total="1.183547054538937">
        <stand>1.989237158268316e-06 8.876251861588696e-09 0.0004569020326974329 2.1361481179435003e-08 6.387213853127124e-21 1.0154923315369753 1.7941359956671964e-21 4.5690203269743287e-05</stand>
        <channel-parameters>0.09188934965130248 0.00031245969074143655 7.716497485555939e-05 0.10435110505495435 0.10405541987127238 1.3289470695755034e-21 0.4700056615473108</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="0.4958362147925933" sigma-channel="0.4934191720210045" sigma-noise="0.3302689828720116" total="0.7735590683749066">
        <stand>1.2204331998751757e-06 1.1683972590347697e-05 0.4933754274755673 2.8118508181350147e-05 3.947176283754625e-21 0.00021309651772489284 6.243715212484588e-21 0.04933754274755672</stand>
        <channel-parameters>0.10358053793010345 0.3860712404295583 0.11303250771032955 0.08142653160474946 0.08593955452050352 5.345557924597469e-22 0.23851690488000762</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="1.0155536759469734" sigma-channel="0.5086082623729011" sigma-noise="0.3000860077708409" total="1.1747694434837985">
        <stand>3.0742522462387887e-07 3.962550003498497e-09 8.523292311306767e-05 9.536225271909267e-09 7.663072707133002e-21 1.015553672334465 7.663072707133002e-21 8.523292311306768e-06</stand>
        <channel-parameters>0.10059155168458296 0.00012254935102675701 3.781098124080972e-05 0.11361417408151701 0.11320922915482855 5.687133632881737e-21 0.47205844735329144</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="1.4883500097476112" sigma-channel="1.5253713602397214" sigma-noise="0.2990159518136188" total="2.1520581027459036">
        <stand>7.651089236608747e-07 1.1690556285707228e-05 1.4809633203704053 2.8134352423571637e-05 9.042622031874231e-21 0.000933135337036247 9.042622031874231e-21 0.14809633203704056</stand>
        <channel-parameters>0.0898612780483777 1.1285456288840758 0.09872822020885991 0.07526546502955143 0.0711464162105712 8.5684088766817e-21 1.0122220787171186</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="3.0471009386414227" sigma-channel="1.420958562745456" sigma-noise="0.34422809656423803" total="3.3797100984808313">
        <stand>1.9892371582683166e-06 8.876251861589639e-09 0.0010423738127908369 2.136148117943254e-08 2.7855556638133777e-21 3.0471007585665566 1.4060764238783231e-21 0.00010423738127908365</stand>
        <channel-parameters>0.09188934965130248 0.0008749738703943835 7.716497485555938e-05 0.10435110505495433 0.10405541987127236 1.0415047396768896e-21 1.410305686507648</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="1.4875085545646796" sigma-channel="1.3754484171490775" sigma-noise="0.3302689828720116" total="2.0527098307331015">
        <stand>1.2204331998751752e-06 1.1683972590347692e-05 1.4801262179651717 2.8118508181350144e-05 1.0872676490705921e-20 0.0005845130322128575 1.0119124654716402e-20 0.14801262179651717</stand>
        <channel-parameters>0.10358053793010348 1.1584762522165264 0.1130325077103296 0.08142653160474944 0.0859395545205035 8.374707415202701e-21 0.7157303672268744</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="3.047321996220067" sigma-channel="1.4290787664775826" sigma-noise="0.3000860077708409" total="3.379125490641563">
        <stand>3.07425224623879e-07 3.9625500034978425e-09 0.0005840538876111127 9.536225271915151e-09 3.63403736976642e-21 3.047321939690066 4.495239468040157e-21 5.840538876111127e-05</stand>
        <channel-parameters>0.10059155168458295 0.0004097647775998792 3.781098124080972e-05 0.11361417408151693 0.11320922915482846 3.336132716416998e-21 1.4164825382163657</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="1.488349937807313" sigma-channel="1.5252017261733148" sigma-noise="0.2990159518136188" total="2.151937820275506">
        <stand>7.651089236608747e-07 1.1690556285707233e-05 1.480963271083578 2.8134352423571637e-05 9.150272294158448e-21 0.0008966831543412469 8.396720458168929e-21 0.14809632710835785</stand>
        <channel-parameters>0.0898612780483777 1.128428807532537 0.09872822020885991 0.07526546502955143 0.0711464162105712 7.368831633946261e-21 1.0120966941596719</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="3.0467891178655515" sigma-channel="1.4208153136739563" sigma-noise="0.34422809656423803" total="3.379368737912246">
        <stand>1.9892371582683166e-06 8.876251861589832e-09 0.001206514948334182 2.1361481179433256e-08 1.163863333738835e-21 3.0467888765887414 3.365121968474402e-22 0.00012065149483341816</stand>
        <channel-parameters>0.09188934965130248 0.0009061764713093462 7.716497485555938e-05 0.10435110505495433 0.10405541987127236 2.492603119032317e-22 1.4101613355747902</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="1.487508597965553" sigma-channel="1.375291116411336" sigma-noise="0.3302689828720116" total="2.052604463833375">
        <stand>1.2204331998751752e-06 1.1683972590347692e-05 1.4801262501910275 2.8118508181350158e-05 9.473223081011098e-21 0.0006119012926937679 9.79617386786375e-21 0.1480126250191027</stand>
        <channel-parameters>0.10358053793010348 1.1583449867526008 0.1130325077103296 0.08142653160474944 0.0859395545205035 8.107429518972827e-21 0.7156405409334484</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="3.046991507569062" sigma-channel="1.428926516509329" sigma-noise="0.3000860077708409" total="3.3787630649161113">
        <stand>3.07425224623879e-07 3.962550003497733e-09 0.0004199013373215945 9.536225271916011e-09 1.8695822895141756e-21 3.046991478346729 1.8695822895141756e-21 4.1990133732159443e-05</stand>
        <channel-parameters>0.10059155168458295 0.00038870641534007505 3.781098124080972e-05 0.11361417408151693 0.11320922915482846 1.387506647071092e-21 1.4163289401381198</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="2.9766999828726632" sigma-channel="3.0365879870082715" sigma-noise="0.2990159518136188" total="4.262747931829428">
        <stand>7.651089236608747e-07 1.1690556285707233e-05 2.9619266160804996 2.8134352423571634e-05 9.257922556442665e-21 0.0018480445827249936 9.257922556442665e-21 0.29619266160804986</stand>
        <channel-parameters>0.08986127804837762 2.2570328470923813 0.09872822020885984 0.07526546502955145 0.07114641621057122 7.368831633946261e-21 2.024381465155514</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="6.094045965237308" sigma-channel="2.825881247352332" sigma-noise="0.34422809656423803" total="6.726179750276299">
        <stand>1.9892371582683153e-06 8.876251861589602e-09 0.002166874469345894 2.1361481179433256e-08 2.3950080814053052e-21 6.094045576144204 1.641456245415786e-21 0.00021668744693458932</stand>
        <channel-parameters>0.09188934965130248 0.0017655490412462488 7.716497485555938e-05 0.10435110505495433 0.10405541987127236 1.2158545798366323e-21 2.8205391975488667</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="2.975017130278121" sigma-channel="2.7302815225662154" sigma-noise="0.3302689828720116" total="4.051449335603504">
        <stand>1.220433199875176e-06 1.1683972590347695e-05 2.9602524520543203 2.811850818135014e-05 8.612020982737363e-21 0.0011827201946661705 9.473223081011098e-21 0.29602524520543205</stand>
        <channel-parameters>0.10358053793010344 2.3168868717010893 0.11303250771032955 0.08142653160474944 0.0859395545205035 7.840151622742954e-21 1.4314158213070356</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="6.094478746430986" sigma-channel="2.8392076039792813" sigma-noise="0.3000860077708409" total="6.730068545063461">
        <stand>3.0742522462387876e-07 3.962550003497769e-09 0.0010859752201713587 9.5362252719163e-09 1.222839698134778e-21 6.094478648708461 7.922386489979097e-22 0.00010859752201713583</stand>
        <channel-parameters>0.10059155168458295 0.0008090003740698562 3.781098124080972e-05 0.11361417408151701 0.11320922915482855 5.879582822946329e-22 2.8328882773936086</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="2.97669991096633" sigma-channel="3.0364175669047744" sigma-noise="0.2990159518136188" total="4.2626264837531656">
        <stand>7.651089236608747e-07 1.1690556285707234e-05 2.9619265668274686 2.8134352423571634e-05 8.612020982737363e-21 0.001811592400029994 8.612020982737363e-21 0.29619265668274675</stand>
        <channel-parameters>0.08986127804837762 2.256916025740843 0.09872822020885984 0.07526546502955145 0.07114641621057122 6.169254391210823e-21 2.024256080598067</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="6.0937341444193995" sigma-channel="2.8257371889825764" sigma-noise="0.34422809656423803" total="6.725836711259516">
        <stand>1.9892371582683153e-06 8.87625186158965e-09 0.0023309030529041434 2.1361481179433113e-08 9.152374838343687e-22 6.093733694166389 9.152374838343687e-22 0.0002330903052904143</stand>
        <channel-parameters>0.09188934965130248 0.0017967516421612112 7.716497485555938e-05 0.10435110505495433 0.10405541987127236 6.779319823272524e-22 2.8203948466160087</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="2.975017173656786" sigma-channel="2.7301230385736406" sigma-noise="0.3302689828720116" total="4.051342566403228">
        <stand>1.220433199875176e-06 1.1683972590347697e-05 2.960252484258078 2.8118508181350144e-05 1.0119124654716402e-20 0.0012101084551470803 9.473223081011098e-21 0.29602524842580785</stand>
        <channel-parameters>0.10358053793010344 2.316755606237164 0.11303250771032955 0.08142653160474944 0.0859395545205035 7.127410566129957e-21 1.4313259950136101</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="6.094148257798622" sigma-channel="2.839054341865715" sigma-noise="0.3000860077708409" total="6.729704611359728">
        <stand>3.0742522462387876e-07 3.962550003497939e-09 0.0009219352296940559 9.536225271915583e-09 3.0781246871893306e-22 6.0941481873651275 5.231129932873672e-22 9.219352296940558e-05</stand>
        <channel-parameters>0.10059155168458295 0.000787942011810052 3.781098124080972e-05 0.11361417408151701 0.11320922915482855 3.8822723098435417e-22 2.8327346793153634</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="0.12402895118365505" sigma-channel="0.21102632792155815" sigma-noise="0.2990159518136188" total="0.3864270063631408">
        <stand>7.651089236608742e-07 1.1690556285707236e-05 0.12341337956663269 2.8134352423571634e-05 5.911793570441586e-21 9.44685284882509e-05 2.1987575042406518e-17 0.01234133795666327</stand>
        <channel-parameters>0.08986127804837765 0.09411783203191028 0.09872822020885984 0.07526546502955148 0.0711464162105712 1.75009822709631e-17 0.08440930781525635</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="0.2540680093963015" sigma-channel="0.20973349795406157" sigma-noise="0.34422809656423803" total="0.4764784108717664">
        <stand>1.9892371582683157e-06 8.87625186159116e-09 1.1614639797280152e-05 2.1361481179438847e-08 6.997354654481826e-22 0.25406800912037836 9.894213751101273e-21 1.1614639797280148e-06</stand>
        <channel-parameters>0.09188934965130248 7.44540589675863e-05 7.716497485557701e-05 0.10435110505495437 0.1040554198712724 7.328812532625168e-21 0.1175916347198638</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="0.1239592853148198" sigma-channel="0.22453786733870326" sigma-noise="0.3302689828720116" total="0.4181635557196336">
        <stand>1.2204331998751752e-06 1.1683972590347694e-05 0.12334408998598569 2.8118508181350147e-05 3.606283786521271e-21 3.615646663063212e-05 2.20013542759789e-17 0.01233440899859857</stand>
        <channel-parameters>0.10358053793010344 0.09661132459269584 0.11303250771032955 0.08142653160474947 0.08593955452050354 1.8208581382942366e-17 0.059685367653392996</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="0.2540949869459862" sigma-channel="0.22314409823866152" sigma-noise="0.3000860077708409" total="0.4521163158189135">
        <stand>3.074252246238786e-07 3.962550003496493e-09 0.0001239261918392803 9.536225271908089e-09 5.360576569878196e-21 0.2540949564232007 9.962528915919983e-21 1.2392619183928028e-05</stand>
        <channel-parameters>0.10059155168458296 2.0386484096101324e-05 3.781098124079038e-05 0.11361417408151701 0.11320922915482855 7.393670324117675e-21 0.11811061063722653</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="0.1240288792320731" sigma-channel="0.21090734537649228" sigma-noise="0.2990159518136188" total="0.3863620202042736">
        <stand>7.651089236608742e-07 1.1690556285707236e-05 0.12341333026862047 2.8134352423571627e-05 1.3187157129816587e-21 5.8016345793250873e-05 2.1948175046410496e-17 0.012341333026862049</stand>
        <channel-parameters>0.08986127804837765 0.09396337100280747 0.09872822020885984 0.07526546502955148 0.0711464162105712 1.7469621894474446e-17 0.08428392325780955</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="0.25375618865077926" sigma-channel="0.20965259837601793" sigma-noise="0.34422809656423803" total="0.47627659794348925">
        <stand>1.9892371582683157e-06 8.876251861591419e-09 0.00017579302533370024 2.1361481179443443e-08 5.2928133229081094e-21 0.25375612714256307 8.494274128063616e-21 1.757930253337002e-05</stand>
        <channel-parameters>0.09188934965130248 7.397513617442506e-05 7.716497485557701e-05 0.10435110505495437 0.1040554198712724 6.291853425784065e-21 0.11744728378700603</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="0.12395932872301842" sigma-channel="0.22444769038821227" sigma-noise="0.3302689828720116" total="0.41811515392936577">
        <stand>1.2204331998751752e-06 1.1683972590347694e-05 0.12334412221915433 2.8118508181350158e-05 3.606283786521271e-21 6.354472711154273e-05 2.1966565299550717e-17 0.012334412221915432</stand>
        <channel-parameters>0.10358053793010344 0.09645711198806471 0.11303250771032955 0.08142653160474947 0.08593955452050354 1.8179789614009602e-17 0.05959554135996724</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="0.2537644983062124" sigma-channel="0.22306284038350485" sigma-noise="0.3000860077708409" total="0.45189054362799164">
        <stand>3.074252246238786e-07 3.962550003495976e-09 4.026361103376186e-05 9.536225271908089e-09 5.360576569878196e-21 0.25376449507986554 1.7617314094722835e-20 4.0263611033761836e-06</stand>
        <channel-parameters>0.10059155168458296 4.615278198219418e-05 3.781098124079038e-05 0.11361417408151701 0.11320922915482855 1.3074653384911537e-20 0.11795701255898063</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="0.4961156777437753" sigma-channel="0.5328951205281577" sigma-noise="0.2990159518136188" total="0.7870949844998948">
        <stand>7.651089236608744e-07 1.1690556285707233e-05 0.4936534443189259 2.8134352423571634e-05 7.571401780656599e-21 0.00032319583991050364 8.789913041162032e-17 0.04936534443189258</stand>
        <channel-parameters>0.08986127804837765 0.37623963658398685 0.09872822020885984 0.07526546502955146 0.07114641621057119 6.996320058032525e-17 0.3374491544248552</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="1.0158042561167937" sigma-channel="0.501200024507966" sigma-noise="0.34422809656423803" total="1.183871924566174">
        <stand>1.989237158268316e-06 8.876251861591291e-09 0.00029272809108536437 2.1361481179442656e-08 6.387213853127124e-21 1.0158042135147907 3.967395750336002e-20 2.9272809108536434e-05</stand>
        <channel-parameters>0.09188934965130248 0.0002970978516806033 7.7164974855577e-05 0.10435110505495435 0.10405541987127238 2.9387175604236367e-20 0.4701500124801686</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="0.4958371894886361" sigma-channel="0.4935742829727873" sigma-noise="0.3302689828720116" total="0.773658640706225">
        <stand>1.2204331998751752e-06 1.1683972590347697e-05 0.49337640829407925 2.8118508181350147e-05 2.9424405024352656e-21 0.00018570825724389438 8.797279907444348e-17 0.049337640829407926</stand>
        <channel-parameters>0.10358053793010345 0.38621397946383673 0.11303250771032955 0.08142653160474946 0.08593955452050354 7.280733046425024e-17 0.23860673117343328</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="1.0158841646023802" sigma-channel="0.508750825174372" sigma-noise="0.3000860077708409" total="1.1751168665563954">
        <stand>3.0742522462387866e-07 3.962550003496682e-09 0.00024941810932008706 9.53622527190618e-09 7.663072707133002e-21 1.0158841336778 6.294379518868221e-20 2.494181093200871e-05</stand>
        <channel-parameters>0.10059155168458296 0.00012019538321354458 3.781098124079039e-05 0.11361417408151701 0.11320922915482855 4.671360801073517e-20 0.4722120454315372</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="0.49611560579336966" sigma-channel="0.5327066721128314" sigma-noise="0.2990159518136188" total="0.7869673641671897">
        <stand>7.651089236608744e-07 1.1690556285707233e-05 0.49365339502208694 2.8134352423571634e-05 6.817849944667079e-22 0.0002867436572155036 8.785865391300145e-17 0.04936533950220869</stand>
        <channel-parameters>0.08986127804837765 0.37608517555488413 0.09872822020885984 0.07526546502955146 0.07114641621057119 6.992729894713195e-17 0.3373237698674083</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="1.0154924353543542" sigma-channel="0.501064618521268" sigma-noise="0.34422809656423803" total="1.183547050463149">
        <stand>1.989237158268316e-06 8.87625186159155e-09 0.000456902569438557 2.1361481179441127e-08 1.7941359956671964e-21 1.0154923315369753 4.785341506238763e-20 4.56902569438557e-05</stand>
        <channel-parameters>0.09188934965130248 0.00029661892888744213 7.7164974855577e-05 0.10435110505495435 0.10405541987127238 3.5445813082409107e-20 0.4700056615473108</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="0.4958372328960653" sigma-channel="0.493410194684362" sigma-noise="0.3302689828720116" total="0.7735539947487828">
        <stand>1.2204331998751752e-06 1.1683972590347697e-05 0.49337644052648083 2.8118508181350144e-05 7.535518359895193e-21 0.00021309651772480502 8.792776538138791e-17 0.04933764405264808</stand>
        <channel-parameters>0.10358053793010345 0.3860597668592056 0.11303250771032955 0.08142653160474946 0.08593955452050354 7.276625876086292e-17 0.23851690488000762</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="1.015553675946913" sigma-channel="0.5086082685529708" sigma-noise="0.3000860077708409" total="1.1747694461593643">
        <stand>3.0742522462387866e-07 3.962550003496682e-09 8.523221390198673e-05 9.536225271903119e-09 1.0709238722706707e-20 1.015553672334465 6.141139090167413e-20 8.523221390198672e-06</stand>
        <channel-parameters>0.10059155168458296 0.00014596168109963744 3.781098124079039e-05 0.11361417408151701 0.11320922915482855 4.5576311317395356e-20 0.47205844735329155</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="1.4883469578869322" sigma-channel="1.5253852841454034" sigma-noise="0.2990159518136188" total="2.1520658613475665">
        <stand>7.651089236608745e-07 1.1690556285707234e-05 1.4809602836549327 2.8134352423571637e-05 1.0011474392432185e-20 0.0009331353370365109 2.636574529875535e-16 0.14809602836549324</stand>
        <channel-parameters>0.0898612780483777 1.128564448722858 0.09872822020885991 0.07526546502955145 0.07114641621057119 2.0985781294404327e-16 1.0122220787171188</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="3.047100938641979" sigma-channel="1.4209585725879081" sigma-noise="0.34422809656423803" total="3.379710102619474">
        <stand>1.9892371582683174e-06 8.876251861592003e-09 0.0010423754230142095 2.1361481179439215e-08 1.163863333738835e-21 3.0471007585665566 1.4101900515767427e-19 0.00010423754230142094</stand>
        <channel-parameters>0.09188934965130248 0.0008908146322486488 7.716497485557701e-05 0.10435110505495433 0.10405541987127236 1.0445517737302398e-19 1.4103056865076475</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="1.4875116088751466" sigma-channel="1.375458080817845" sigma-noise="0.3302689828720116" total="2.0527185193476356">
        <stand>1.220433199875175e-06 1.1683972590347692e-05 1.480129257117912 2.8118508181350158e-05 9.473223081011098e-21 0.0005845130322125939 2.6386941635399114e-16 0.14801292571179123</stand>
        <channel-parameters>0.10358053793010348 1.158487725786879 0.1130325077103296 0.08142653160474944 0.08593955452050352 2.1838074150409925e-16 0.7157303672268743</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="3.0473219962196554" sigma-channel="1.4290787599562627" sigma-noise="0.3000860077708409" total="3.3791254878832357">
        <stand>3.074252246238787e-07 3.962550003495732e-09 0.0005840517599778697 9.53622527190984e-09 1.8695822895141756e-21 3.047321939690066 1.8238256716829203e-19 5.840517599778698e-05</stand>
        <channel-parameters>0.10059155168458295 0.00038635244752672663 3.781098124079038e-05 0.11361417408151693 0.11320922915482846 1.3535484673512488e-19 1.4164825382163657</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="1.4883468859465878" sigma-channel="1.5251878022656018" sigma-noise="0.2990159518136188" total="2.1519258408517907">
        <stand>7.651089236608745e-07 1.1690556285707233e-05 1.4809602343681052 2.8134352423571637e-05 1.0765026228421704e-20 0.0008966831543415106 2.636082568176896e-16 0.14809602343681055</stand>
        <channel-parameters>0.0898612780483777 1.128409987693755 0.09872822020885991 0.07526546502955145 0.07114641621057119 2.09813085849707e-16 1.0120966941596719</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="3.0467891178661954" sigma-channel="1.4208153036592408" sigma-noise="0.34422809656423803" total="3.379368733702259">
        <stand>1.9892371582683174e-06 8.876251861592137e-09 0.0012065165585575545 2.1361481179440005e-08 2.7855556638133777e-21 3.0467888765887414 1.3967421789679564e-19 0.00012065165585575544</stand>
        <channel-parameters>0.09188934965130248 0.0008903357094554876 7.716497485557701e-05 0.10435110505495433 0.10405541987127236 1.0345907055957001e-19 1.41016133557479</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="1.4875116522759968" sigma-channel="1.375281452760192" sigma-noise="0.3302689828720116" total="2.0526002024287058">
        <stand>1.220433199875175e-06 1.1683972590347697e-05 1.4801292893437674 2.8118508181350144e-05 1.0011474392432185e-20 0.0006119012926935044 2.638182824794061e-16 0.14801292893437676</stand>
        <channel-parameters>0.10358053793010348 1.1583335131822476 0.1130325077103296 0.08142653160474944 0.08593955452050352 2.1833450242805147e-16 0.7156405409334482</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="3.046991507568766" sigma-channel="1.4289265230699126" sigma-noise="0.3000860077708409" total="3.3787630676904072">
        <stand>3.074252246238787e-07 3.962550003495635e-09 0.00041989920968835153 9.536225271908979e-09 3.63403736976642e-21 3.046991478346729 1.8575147371629986e-19 4.198992096883516e-05</stand>
        <channel-parameters>0.10059155168458295 0.0004121187454128195 3.781098124079038e-05 0.11361417408151693 0.11320922915482846 1.378549957738897e-19 1.4163289401381203</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="2.97669387915128" sigma-channel="3.0366019754300613" sigma-noise="0.2990159518136188" total="4.262753634307459">
        <stand>7.651089236608745e-07 1.1690556285707234e-05 2.9619205426495534 2.8134352423571634e-05 8.612020982737363e-21 0.0018480445827255213 5.272821802953726e-16 0.2961920542649553</stand>
        <channel-parameters>0.08986127804837762 2.2570516669311638 0.09872822020885984 0.07526546502955148 0.0711464162105712 4.1968820697968115e-16 2.024381465155514</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="6.094045965238465" sigma-channel="2.8258812572936933" sigma-noise="0.34422809656423803" total="6.7261797544540265">
        <stand>1.9892371582683157e-06 8.87625186159205e-09 0.002166877689792639 2.1361481179439e-08 9.152374838343687e-22 6.094045576144204 2.7852781279809265e-19 0.0002166877689792639</stand>
        <channel-parameters>0.09188934965130248 0.0017813898031007168 7.716497485557701e-05 0.10435110505495433 0.10405541987127236 2.0631029169873497e-19 2.8205391975488667</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="2.9750232388990456" sigma-channel="2.7302912589185753" sigma-noise="0.3302689828720116" total="4.051460382573654">
        <stand>1.2204331998751757e-06 1.1683972590347697e-05 2.9602585303598015 2.8118508181350144e-05 8.396720458168929e-21 0.0011827201946656431 5.277069682303461e-16 0.2960258530359801</stand>
        <channel-parameters>0.10358053793010344 2.3168983452714422 0.11303250771032955 0.08142653160474944 0.08593955452050352 4.367351115891038e-16 1.4314158213070352</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="6.09447874643022" sigma-channel="2.8392075974047297" sigma-noise="0.3000860077708409" total="6.7300685422891675">
        <stand>3.0742522462387866e-07 3.96255000349578e-09 0.0010859709649048727 9.53622527190984e-09 3.0781246871893306e-22 6.094478648708461 3.6914872870838803e-19 0.00010859709649048729</stand>
        <channel-parameters>0.10059155168458295 0.0007855880439964997 3.781098124079039e-05 0.11361417408151701 0.11320922915482855 2.7396296900834975e-19 2.832888277393608</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="2.9766938072449" sigma-channel="3.0364035784741454" sigma-noise="0.2990159518136188" total="4.262612256926466">
        <stand>7.651089236608745e-07 1.1690556285707233e-05 2.961920493396522 2.8134352423571634e-05 9.257922556442665e-21 0.0018115924000305214 5.272326611747219e-16 0.29619204933965215</stand>
        <channel-parameters>0.08986127804837762 2.256897205902061 0.09872822020885984 0.07526546502955148 0.0711464162105712 4.19651534189689e-16 2.024256080598067</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="6.093734144420644" sigma-channel="2.8257371789545918" sigma-noise="0.34422809656423803" total="6.725836707047569">
        <stand>1.9892371582683157e-06 8.876251861592003e-09 0.002330906273350889 2.1361481179439426e-08 2.3950080814053052e-21 6.093733694166389 2.815570533329752e-19 0.00023309062733508886</stand>
        <channel-parameters>0.09188934965130248 0.001780910880307556 7.716497485557701e-05 0.10435110505495433 0.10405541987127236 2.0855410172294354e-19 2.820394846616009</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="2.9750232822776876" sigma-channel="2.7301133022212345" sigma-noise="0.3302689828720116" total="4.05134049101121">
        <stand>1.2204331998751757e-06 1.1683972590347695e-05 2.960258562563559 2.811850818135014e-05 9.473223081011098e-21 0.0012101084551465534 5.276570185086463e-16 0.2960258562563559</stand>
        <channel-parameters>0.10358053793010344 2.3167441326668112 0.11303250771032955 0.08142653160474944 0.08593955452050352 4.366951980899335e-16 1.4313259950136104</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="6.094148257797972" sigma-channel="2.839054348460033" sigma-noise="0.3000860077708409" total="6.7297046141410775">
        <stand>3.0742522462387866e-07 3.962550003495611e-09 0.00092193097442757 9.536225271908835e-09 1.222839698134778e-21 6.0941481873651275 3.732760229440114e-19 9.2193097442757e-05</stand>
        <channel-parameters>0.10059155168458295 0.0008113543418825921 3.781098124079039e-05 0.11361417408151701 0.11320922915482855 2.770260319280535e-19 2.8327346793153634</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="0.21827824285146838" sigma-channel="0.21102274584219363" sigma-noise="0.2990159518136188" total="0.4261297103043955">
        <stand>1.3186212109348275e-06 1.1683651670633481e-05 0.12339862274560594 2.8117735859818245e-05 1.82842498708813e-21 0.17962708357232962 9.44685284882399e-05 0.012339862274560591</stand>
        <channel-parameters>0.08986127804837765 0.09406432186563916 0.098669909864955 0.07526467902244827 0.07123122339596226 7.519210458852437e-05 0.08445731147035213</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="0.25406804694325136" sigma-channel="0.2560795987717516" sigma-noise="0.34422809656423803" total="0.49861840704981786">
        <stand>3.848291369727881e-07 6.195274522037133e-09 6.517838882145072e-05 1.490947329656667e-08 9.078505452635637e-21 0.0001221814740402457 0.2540680091203783 6.517838882145071e-06</stand>
        <channel-parameters>0.09188934965130248 4.541010289482736e-05 5.385811603487709e-05 0.10435113374694704 0.10405540663487839 0.18819249878984098 2.11851967372072e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="0.2181879321589756" sigma-channel="0.22455034429714738" sigma-noise="0.3302689828720116" total="0.45508947681866946">
        <stand>1.5676717442814943e-06 1.1693028968888638e-05 0.12338158624713265 2.814030315323387e-05 2.5665494051184605e-22 0.17952917734549798 3.6156466630665115e-05 0.01233815862471326</stand>
        <channel-parameters>0.10358053793010344 0.09667606121671345 0.11312012047810535 0.08133149769992178 0.08590672014297876 2.9923520020897147e-05 0.05963831685640972</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="0.2540949780058479" sigma-channel="0.2672154559084731" sigma-noise="0.3000860077708409" total="0.4754155758744203">
        <stand>2.990965804977571e-06 8.185990066327767e-09 8.625745768991996e-05 1.9700305428875693e-08 4.0189431252774365e-21 5.868888532889274e-05 0.2540949564232007 8.625745768991994e-06</stand>
        <channel-parameters>0.10059155168458296 4.539645183001165e-05 7.811139709582352e-05 0.11361414995100118 0.11320923196238465 0.18857604877934808 1.3502987351443404e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="0.21799890952416603" sigma-channel="0.2109034154174873" sigma-noise="0.2990159518136188" total="0.42592759317458073">
        <stand>1.3186212109348275e-06 1.1683651670633481e-05 0.12328256039471418 2.811773585981825e-05 2.7646528703717973e-21 0.1793681818621254 5.801634579323989e-05 0.012328256039471413</stand>
        <channel-parameters>0.08986127804837765 0.09390579763482876 0.098669909864955 0.07526467902244827 0.07123122339596226 4.6178036331669414e-05 0.08433558070490145</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="0.2537561801858791" sigma-channel="0.2559098758035901" sigma-noise="0.34422809656423803" total="0.4983723968886877">
        <stand>3.848291369727881e-07 6.195274522036615e-09 6.526651111717266e-05 1.4909473296569733e-08 4.48542759517571e-21 0.00015039173079602446 0.25375612714256307 6.526651111717269e-06</stand>
        <channel-parameters>0.09188934965130248 5.818763467825891e-05 5.385811603487709e-05 0.10435113374694704 0.10405540663487839 0.18796148250040032 2.6076608011120825e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="0.21803606536201298" sigma-channel="0.2244692808960525" sigma-noise="0.3302689828720116" total="0.4549766861190274">
        <stand>1.5676717442814943e-06 1.1693028968888638e-05 0.12349758323593704 2.814030315323387e-05 2.5665494051184605e-22 0.17926391503530792 6.354472711157565e-05 0.012349758323593706</stand>
        <channel-parameters>0.10358053793010344 0.09654202488029365 0.11312012047810535 0.08133149769992178 0.08590672014297876 5.259036878158304e-05 0.05955019860210092</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="0.25376451770920744" sigma-channel="0.2670424487467391" sigma-noise="0.3000860077708409" total="0.47514178088301456">
        <stand>2.990965804977571e-06 8.185990066327767e-09 8.621811799917362e-05 1.9700305428878754e-08 5.7413473218249085e-22 6.299366386190673e-05 0.2537644950798656 8.621811799917362e-06</stand>
        <channel-parameters>0.10059155168458296 9.20629545262396e-05 7.811139709582352e-05 0.11361414995100118 0.11320923196238465 0.18833079757374502 1.4493419691808979e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="0.8726939541850708" sigma-channel="0.5328653216077432" sigma-noise="0.2990159518136188" total="1.0653406629253868">
        <stand>1.3186212109348275e-06 1.1683651670633483e-05 0.49342039607503674 2.811773585981825e-05 7.31369994835252e-21 0.718119981724012 0.00032319583991045957 0.04934203960750367</stand>
        <channel-parameters>0.08986127804837765 0.3760195011163411 0.098669909864955 0.07526467902244825 0.07123122339596226 0.0002572473159688151 0.3376466497332325</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="1.0158043861493695" sigma-channel="0.7722055826434836" sigma-noise="0.34422809656423803" total="1.3216100011918408">
        <stand>3.84829136972788e-07 6.19527452203638e-09 0.0002608457397779708 1.4909473296566282e-08 8.755554665782986e-21 0.000531041281294651 1.0158042135147902 2.608457397779708e-05</stand>
        <channel-parameters>0.09188934965130248 0.00020080670925445672 5.38581160348771e-05 0.10435113374694704 0.1040554066348784 0.7524234707252028 9.207790385969474e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="0.8725237887643731" sigma-channel="0.4937096540869864" sigma-noise="0.3302689828720116" total="1.0555210019444148">
        <stand>1.5676717442814943e-06 1.1693028968888638e-05 0.49370034185200873 2.814030315323387e-05 3.566458095412543e-21 0.7177188159167072 0.00018570825724402624 0.04937003418520086</stand>
        <channel-parameters>0.10358053793010345 0.386503190362224 0.11312012047810531 0.08133149769992178 0.08590672014297877 0.0001536943532246174 0.2384210900441756</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="1.0158842214769002" sigma-channel="0.7773436865395595" sigma-noise="0.3000860077708409" total="1.3139008982828506">
        <stand>2.990965804977572e-06 8.185990066327328e-09 0.0003449708207554495 1.9700305428880087e-08 4.593077857459927e-21 0.00024121270911509188 1.0158841336778 3.4497082075544954e-05</stand>
        <channel-parameters>0.10059155168458296 0.00025158556136438854 7.811139709582352e-05 0.1136141499510012 0.11320923196238465 0.7539363183089877 5.549759791633209e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="0.8724146224298763" sigma-channel="0.5326763149043257" sigma-noise="0.2990159518136188" total="1.0650173094032418">
        <stand>1.3186212109348275e-06 1.1683651670633483e-05 0.4933043364862436 2.8117735859818245e-05 2.7206220908925918e-21 0.7178610800138079 0.00028674365721545963 0.049330433648624356</stand>
        <channel-parameters>0.08986127804837765 0.37586097688553066 0.098669909864955 0.07526467902244825 0.07123122339596226 0.00022823324771196015 0.33752491896778186</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="1.01549251939154" sigma-channel="0.7719804896320844" sigma-noise="0.34422809656423803" total="1.3212387807572894">
        <stand>3.84829136972788e-07 6.195274522036898e-09 0.00026093385997652297 1.4909473296566282e-08 4.162476808323059e-21 0.0005592515380504297 1.0154923315369753 2.60933859976523e-05</stand>
        <channel-parameters>0.09188934965130248 0.0002135842410378883 5.38581160348771e-05 0.10435113374694704 0.1040554066348784 0.7521924544357623 9.69693151336159e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="0.8723719203650161" sigma-channel="0.49356218079061304" sigma-noise="0.3302689828720116" total="1.0553264872992836">
        <stand>1.5676717442814943e-06 1.169302896888864e-05 0.49381633608027015 2.8140303153233865e-05 1.0266197620473842e-21 0.7174535536065169 0.00021309651772493686 0.04938163360802701</stand>
        <channel-parameters>0.10358053793010345 0.38636915402580424 0.11312012047810531 0.08133149769992178 0.08590672014297877 0.00017636120198530336 0.2383329717898669</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="1.0155537611802268" sigma-channel="0.7771058391416447" sigma-noise="0.3000860077708409" total="1.3135046780027797">
        <stand>2.990965804977572e-06 8.185990066327328e-09 0.00034493148200092494 1.9700305428880087e-08 4.593077857459927e-21 0.0002455174876481059 1.015553672334465 3.4493148200092494e-05</stand>
        <channel-parameters>0.10059155168458296 0.0002982520640606165 7.811139709582352e-05 0.1136141499510012 0.11320923196238465 0.7536910671033846 5.648803025669332e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="2.6178025211464084" sigma-channel="1.525289847088734" sigma-noise="0.2990159518136188" total="3.0444719898188373">
        <stand>1.318621210934828e-06 1.1683651670633481e-05 1.480145116850829 2.811773585981825e-05 4.972516998089322e-22 2.154101043461832 0.0009331353370363788 0.14801451168508287</stand>
        <channel-parameters>0.0898612780483777 1.1278999791182127 0.09866990986495501 0.07526467902244822 0.07123122339596225 0.0007427278796495902 1.0128182184342467</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="3.047101291425797" sigma-channel="2.2637110140860957" sigma-noise="0.34422809656423803" total="3.8115229000975055">
        <stand>3.8482913697278815e-07 6.195274522036551e-09 0.0007826253484807949 1.490947329656981e-08 1.1841528851263874e-20 0.0016213341006397317 3.0471007585665566 7.826253484807951e-05</stand>
        <channel-parameters>0.09188934965130248 0.0006151976595468019 5.3858116034877106e-05 0.10435113374694702 0.10405540663487833 2.2570393958861685 2.811251228530074e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="2.6174194796536043" sigma-channel="1.375916868504107" sigma-noise="0.3302689828720116" total="2.9754175442367083">
        <stand>1.5676717442814951e-06 1.169302896888864e-05 1.4812170315631383 2.814030315323387e-05 1.4549080125804899e-21 2.1528911854399317 0.0005845130322129894 0.14812170315631387</stand>
        <channel-parameters>0.10358053793010348 1.1593755347502528 0.1131201204781054 0.0813314976999218 0.0859067201429788 0.0004837499084345382 0.715175151878218</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="3.0473222041159733" sigma-channel="2.269474432530873" sigma-noise="0.3000860077708409" total="3.8113958634166307">
        <stand>2.9909658049775737e-06 8.185990066327469e-09 0.0010348731195170967 1.970030542887905e-08 1.3348632523242915e-20 0.0007279429058782896 3.047321939690064 0.00010348731195170963</stand>
        <channel-parameters>0.10059155168458295 0.0008014231867893933 7.811139709582355e-05 0.11361414995100112 0.11320923196238462 2.261563703721359 1.6748322608935657e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="2.617523202851753" sigma-channel="1.5250917789089808" sigma-noise="0.2990159518136188" total="3.044132584333682">
        <stand>1.318621210934828e-06 1.1683651670633481e-05 1.4800290808330123 2.811773585981825e-05 1.4257352120103042e-21 2.1538421417516282 0.000896683154341379 0.14800290808330116</stand>
        <channel-parameters>0.0898612780483777 1.1277414548874023 0.09866990986495501 0.07526467902244822 0.07123122339596225 0.0007137138113927355 1.012696487668796</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="3.046789424667935" sigma-channel="2.2634806822270845" sigma-noise="0.34422809656423803" total="3.8111367831065563">
        <stand>3.8482913697278815e-07 6.195274522036989e-09 0.000782713450782686 1.49094732965693e-08 1.5071036719790386e-20 0.0016495443573955105 3.0467888765887405 7.82713450782686e-05</stand>
        <channel-parameters>0.09188934965130248 0.0006279751913302331 5.3858116034877106e-05 0.10435113374694702 0.10405540663487833 2.2568083795967273 2.860165341269282e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="2.617267597787087" sigma-channel="1.3757581329355928" sigma-noise="0.3302689828720116" total="2.975210533695377">
        <stand>1.5676717442814951e-06 1.1693028968888638e-05 1.4813330022336975 2.8140303153233878e-05 5.433499810702888e-22 2.1526259231297407 0.0006119012926938998 0.14813330022336976</stand>
        <channel-parameters>0.10358053793010348 1.1592414984138324 0.1131201204781054 0.0813314976999218 0.0859067201429788 0.000506416757195224 0.7150870336239091</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="3.046991743819301" sigma-channel="2.2692300532530214" sigma-noise="0.3000860077708409" total="3.810986136625209">
        <stand>2.9909658049775737e-06 8.1859900663278e-09 0.0010348337887520268 1.9700305428879515e-08 1.5716938293495687e-20 0.0007322476844113037 3.0469914783467296 0.00010348337887520264</stand>
        <channel-parameters>0.10059155168458295 0.0008480896894856215 7.811139709582355e-05 0.11361414995100112 0.11320923196238462 2.2613184525157566 1.6847365842971629e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="5.2354653598781535" sigma-channel="3.0364097019175182" sigma-noise="0.2990159518136188" total="6.0596445400552925">
        <stand>1.3186212109348273e-06 1.1683651670633481e-05 2.9602321759096566 2.811773585981825e-05 4.1840629286248416e-22 4.3080726360685615 0.0018480445827252574 0.29602321759096556</stand>
        <channel-parameters>0.08986127804837762 2.25572069612102 0.09866990986495498 0.07526467902244827 0.07123122339596226 0.001470948725170753 2.0255755714857684</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="6.094046649423077" sigma-channel="4.517303000443701" sigma-noise="0.34422809656423803" total="7.59354488665383">
        <stand>3.8482913697278815e-07 6.195274522036854e-09 0.0015652947783185195 1.49094732965686e-08 1.420983462151665e-20 0.0032567733296573523 6.094045576144204 0.00015652947783185197</stand>
        <channel-parameters>0.09188934965130248 0.0012367840849853194 5.3858116034877106e-05 0.10435113374694709 0.10405540663487843 4.513963283627616 5.64695951342975e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="5.234763036418864" sigma-channel="2.7312254590241145" sigma-noise="0.3302689828720116" total="5.9136633448756655">
        <stand>1.5676717442814943e-06 1.1693028968888636e-05 2.962492088222245 2.8140303153233868e-05 6.491605171924221e-22 4.305649739724765 0.001182720194666434 0.2962492088222245</stand>
        <channel-parameters>0.10358053793010344 2.3186840513322946 0.1131201204781053 0.08133149769992179 0.08590672014297875 0.0009788332412494194 1.4303062446292825</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="6.0944791780802205" sigma-channel="4.526965658434947" sigma-noise="0.3000860077708409" total="7.597772445708186">
        <stand>2.9909658049775725e-06 8.185990066327568e-09 0.002069726560167057 1.9700305428878856e-08 1.2918031474106045e-20 0.0014580382010230869 6.094478648708461 0.00020697265601670557</stand>
        <channel-parameters>0.10059155168458295 0.0016261796249269003 7.811139709582352e-05 0.11361414995100118 0.11320923196238461 4.5230047818399175 3.354616683488929e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="5.235186087021916" sigma-channel="3.036210715814435" sigma-noise="0.2990159518136188" total="6.059303542158392">
        <stand>1.3186212109348273e-06 1.1683651670633481e-05 2.960116219458026 2.811773585981825e-05 1.6269486905376396e-21 4.307813734358358 0.0018115924000302575 0.2960116219458025</stand>
        <channel-parameters>0.08986127804837762 2.25556217189021 0.09866990986495498 0.07526467902244827 0.07123122339596226 0.001441934656913898 2.025453840720317</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="6.093734782665199" sigma-channel="4.517072158473743" sigma-noise="0.34422809656423803" total="7.593157279339508">
        <stand>3.8482913697278815e-07 6.195274522036769e-09 0.0015653828202084425 1.4909473296569045e-08 1.3348632523242915e-20 0.0032849835864131316 6.09373369416639 0.00015653828202084432</stand>
        <channel-parameters>0.09188934965130248 0.0012495616167687508 5.3858116034877106e-05 0.10435113374694709 0.10405540663487843 4.513732267338176 5.695873626168938e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="5.234611109097362" sigma-channel="2.7310655302702" sigma-noise="0.3302689828720116" total="5.913454996460434">
        <stand>1.5676717442814943e-06 1.1693028968888636e-05 2.962607979371427 2.814030315323387e-05 2.454720336266082e-22 4.305384477414576 0.0012101084551473444 0.29626079793714266</stand>
        <channel-parameters>0.10358053793010344 2.318550014995875 0.1131201204781053 0.08133149769992179 0.08590672014297875 0.0010015000900101053 1.4302181263749731</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="6.0941487177835585" sigma-channel="4.526720638828965" sigma-noise="0.3000860077708409" total="7.597361380671775">
        <stand>2.9909658049775725e-06 8.185990066327553e-09 0.0020696872563711905 1.9700305428879157e-08 1.420983462151665e-20 0.0014623429795561007 6.094148187365127 0.000206968725637119</stand>
        <channel-parameters>0.10059155168458295 0.0016728461276231288 7.811139709582352e-05 0.11361414995100118 0.11320923196238461 4.522759530634315 3.364521006892548e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="0.2182119946297825" sigma-channel="0.2110143574883473" sigma-noise="0.2990159518136188" total="0.4260916252468859">
        <stand>1.3186212109348275e-06 1.1683651670633483e-05 0.12328256039471418 2.811773585981825e-05 1.8355999191202563e-21 0.17962708357232962 9.44685284882179e-05 0.012328256039471417</stand>
        <channel-parameters>0.08986127804837765 0.09404550202685687 0.098669909864955 0.07526467902244827 0.07123122339596226 7.519210458850688e-05 0.08445731147035214</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="0.2540680469660997" sigma-channel="0.25607960207070823" sigma-noise="0.34422809656423803" total="0.49861840875573266">
        <stand>3.848291369727881e-07 6.195274522038332e-09 6.526651111719404e-05 1.4909473296572592e-08 4.48542759517571e-21 0.0001221814740402457 0.2540680091203783 6.5266511117194045e-06</stand>
        <channel-parameters>0.09188934965130248 6.125086474890645e-05 5.385811603489472e-05 0.10435113374694704 0.10405540663487839 0.18819249878984098 2.1185196751622743e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="0.21825420351615438" sigma-channel="0.2245552842726927" sigma-noise="0.3302689828720116" total="0.45512369098364225">
        <stand>1.567671744281494e-06 1.1693028968888635e-05 0.12349758323593704 2.814030315323387e-05 2.4947781832952632e-22 0.17952917734549806 3.61564666306431e-05 0.012349758323593701</stand>
        <channel-parameters>0.10358053793010344 0.09668753478706615 0.11312012047810535 0.08133149769992178 0.08590672014297876 2.9923520020878932e-05 0.059638316856409725</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="0.2540949779923628" sigma-channel="0.26721546091157183" sigma-noise="0.3000860077708409" total="0.47541557867929013">
        <stand>2.990965804977571e-06 8.185990066329266e-09 8.621811799919502e-05 1.9700305428878376e-08 5.7413473218249085e-22 5.868888532889273e-05 0.2540949564232007 8.621811799919499e-06</stand>
        <channel-parameters>0.10059155168458296 6.880878190297711e-05 7.811139709584286e-05 0.11361414995100118 0.11320923196238465 0.18857604877934808 1.3502987336977244e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="0.2180652224811235" sigma-channel="0.21091179571776436" sigma-noise="0.2990159518136188" total="0.4259656867256308">
        <stand>1.3186212109348275e-06 1.1683651670633483e-05 0.12339862274560594 2.811773585981825e-05 1.8355999191202563e-21 0.1793681818621253 5.8016345793217934e-05 0.012339862274560595</stand>
        <channel-parameters>0.08986127804837765 0.09392461747361107 0.098669909864955 0.07526467902244827 0.07123122339596226 4.6178036331651945e-05 0.08433558070490144</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="0.25375618016300266" sigma-channel="0.2559098726920587" sigma-noise="0.34422809656423803" total="0.49837239527929544">
        <stand>3.848291369727881e-07 6.195274522038332e-09 6.517838882147211e-05 1.4909473296572592e-08 9.078505452635637e-21 0.00015039173079602446 0.25375612714256307 6.517838882147211e-06</stand>
        <channel-parameters>0.09188934965130248 4.2346872824213666e-05 5.385811603489472e-05 0.10435113374694704 0.10405540663487839 0.18796148250040032 2.6076608025503808e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="0.21796972768227896" sigma-channel="0.22446434646554633" sigma-noise="0.3302689828720116" total="0.4549424645682185">
        <stand>1.567671744281494e-06 1.1693028968888635e-05 0.12338158624713265 2.814030315323387e-05 2.4947781832952632e-22 0.17926391503530795 6.354472711155368e-05 0.01233815862471326</stand>
        <channel-parameters>0.10358053793010344 0.09653055130994093 0.11312012047810535 0.08133149769992178 0.08590672014297876 5.259036878156485e-05 0.05955019860210092</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="0.2537645177227101" sigma-channel="0.2670424417016431" sigma-noise="0.3000860077708409" total="0.4751417769306928">
        <stand>2.990965804977571e-06 8.185990066329266e-09 8.625745768994134e-05 1.9700305428878376e-08 4.0189431252774365e-21 6.299366386190672e-05 0.2537644950798656 8.625745768994134e-06</stand>
        <channel-parameters>0.10059155168458296 6.865062445330817e-05 7.811139709584286e-05 0.11361414995100118 0.11320923196238465 0.18833079757374502 1.4493419677371802e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="0.8726276832737971" sigma-channel="0.5328520414463381" sigma-noise="0.2990159518136188" total="1.0652797337452398">
        <stand>1.3186212109348275e-06 1.1683651670633483e-05 0.4933043364862436 2.8117735859818245e-05 2.749321819021099e-21 0.718119981724012 0.00032319583991037175 0.04933043364862436</stand>
        <channel-parameters>0.08986127804837765 0.37600068127755887 0.098669909864955 0.07526467902244825 0.07123122339596226 0.00025724731596874514 0.3376466497332325</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="1.0158043861722277" sigma-channel="0.77220558692524" sigma-noise="0.34422809656423803" total="1.3216100037112042">
        <stand>3.84829136972788e-07 6.195274522038591e-09 0.00026093385997660846 1.490947329656852e-08 4.162476808323059e-21 0.000531041281294651 1.0158042135147902 2.609338599766084e-05</stand>
        <channel-parameters>0.09188934965130248 0.00021664747110858656 5.385811603489472e-05 0.10435113374694704 0.1040554066348784 0.7524234707252028 9.20779039173122e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="0.8725900834051681" sigma-channel="0.49371863628328533" sigma-noise="0.3302689828720116" total="1.0555800047925208">
        <stand>1.5676717442814936e-06 1.1693028968888638e-05 0.49381633608027015 2.8140303153233878e-05 5.5909891307780325e-21 0.7177188159167073 0.00018570825724393826 0.049381633608027</stand>
        <channel-parameters>0.10358053793010345 0.3865146639325768 0.11312012047810531 0.08133149769992178 0.08590672014297877 0.0001536943532245446 0.23842109004417564</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="1.0158842214634087" sigma-channel="0.7773436944694789" sigma-noise="0.3000860077708409" total="1.3139009029640005">
        <stand>2.990965804977572e-06 8.185990066329183e-09 0.00034493148200101054 1.970030542888163e-08 4.593077857459927e-21 0.00024121270911509182 1.0158841336778 3.449314820010105e-05</stand>
        <channel-parameters>0.10059155168458296 0.00027499789143740504 7.811139709584285e-05 0.1136141499510012 0.11320923196238465 0.7539363183089877 5.549759785850395e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="0.8724809095245831" sigma-channel="0.5326895945109288" sigma-noise="0.2990159518136188" total="1.0650782511271488">
        <stand>1.3186212109348275e-06 1.1683651670633483e-05 0.49342039607503674 2.8117735859818245e-05 2.749321819021099e-21 0.7178610800138079 0.0002867436572153717 0.04934203960750369</stand>
        <channel-parameters>0.08986127804837765 0.37587979672431304 0.098669909864955 0.07526467902244825 0.07123122339596226 0.00022823324771189014 0.33752491896778186</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="1.0154925193686748" sigma-channel="0.7719804854119361" sigma-noise="0.34422809656423803" total="1.3212387782739445">
        <stand>3.84829136972788e-07 6.195274522038591e-09 0.0002608457397780563 1.4909473296571583e-08 8.755554665782986e-21 0.0005592515380504297 1.0154923315369753 2.6084573977805633e-05</stand>
        <channel-parameters>0.09188934965130248 0.00019774347918389385 5.385811603489472e-05 0.10435113374694704 0.1040554066348784 0.7521924544357623 9.696931519119882e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="0.8723056091439769" sigma-channel="0.4935531991296246" sigma-noise="0.3302689828720116" total="1.055267471858412">
        <stand>1.5676717442814936e-06 1.1693028968888638e-05 0.49370034185200873 2.8140303153233878e-05 9.979112733181053e-22 0.717453553606517 0.0002130965177248489 0.049370034185200855</stand>
        <channel-parameters>0.10358053793010345 0.38635768045545144 0.11312012047810531 0.08133149769992178 0.08590672014297877 0.00017636120198523058 0.2383329717898669</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="1.0155537611937226" sigma-channel="0.7771058305087057" sigma-noise="0.3000860077708409" total="1.3135046729057278">
        <stand>2.990965804977572e-06 8.185990066328665e-09 0.0003449708207555351 1.970030542888163e-08 4.593077857459927e-21 0.0002455174876481058 1.015553672334465 3.4497082075553505e-05</stand>
        <channel-parameters>0.10059155168458296 0.0002748397339877361 7.811139709584285e-05 0.1136141499510012 0.11320923196238465 0.7536910671033846 5.6488030198907416e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="2.6177362583014907" sigma-channel="1.5252759305104833" sigma-noise="0.2990159518136188" total="3.0444080412552967">
        <stand>1.3186212109348282e-06 1.1683651670633483e-05 1.4800290808330123 2.8117735859818238e-05 6.26453039991845e-22 2.1541010434618317 0.0009331353370361148 0.14800290808330116</stand>
        <channel-parameters>0.0898612780483777 1.1278811592794304 0.09866990986495501 0.07526467902244822 0.07123122339596225 0.0007427278796493802 1.0128182184342467</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="3.0471012914486533" sigma-channel="2.2637110184464864" sigma-noise="0.34422809656423803" total="3.8115229027054682">
        <stand>3.8482913697278815e-07 6.195274522038214e-09 0.0007827134507829428 1.490947329657056e-08 1.5071036719790386e-20 0.0016213341006397319 3.0471007585665566 7.827134507829422e-05</stand>
        <channel-parameters>0.09188934965130248 0.000631038421401067 5.385811603489468e-05 0.10435113374694702 0.10405540663487833 2.2570393958861685 2.81125123025824e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="2.6174857663554274" sigma-channel="1.3759265363816908" sigma-noise="0.3302689828720116" total="2.975480326206155">
        <stand>1.567671744281495e-06 1.1693028968888633e-05 1.4813330022336975 2.8140303153233885e-05 9.080099881976111e-22 2.15289118543993 0.0005845130322127256 0.14813330022336976</stand>
        <channel-parameters>0.10358053793010348 1.159387008320605 0.1131201204781054 0.0813314976999218 0.0859067201429788 0.00048374990843431985 0.7151751518782182</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="3.0473222041024832" sigma-channel="2.26947444091927" sigma-noise="0.3000860077708409" total="3.8113958684006692">
        <stand>2.9909658049775737e-06 8.185990066328943e-09 0.0010348337887522837 1.9700305428881295e-08 1.5716938293495687e-20 0.0007279429058782896 3.047321939690064 0.00010348337887522835</stand>
        <channel-parameters>0.10059155168458295 0.0008248355168625458 7.811139709584283e-05 0.11361414995100112 0.11320923196238462 2.261563703721359 1.6748322591591678e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="2.617589471090052" sigma-channel="1.5251056954436584" sigma-noise="0.2990159518136188" total="3.044196537819986">
        <stand>1.3186212109348282e-06 1.1683651670633483e-05 1.480145116850829 2.8117735859818238e-05 2.9543899618880386e-21 2.1538421417516274 0.0008966831543411152 0.14801451168508287</stand>
        <channel-parameters>0.0898612780483777 1.1277602747261848 0.09866990986495501 0.07526467902244822 0.07123122339596225 0.0007137138113925255 1.0126964876687963</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="3.0467894246450764" sigma-channel="2.2634806778876877" sigma-noise="0.34422809656423803" total="3.8111367805110614">
        <stand>3.8482913697278815e-07 6.195274522038327e-09 0.0007826253484810519 1.490947329657101e-08 1.1841528851263874e-20 0.0016495443573955105 3.0467888765887405 7.826253484810515e-05</stand>
        <channel-parameters>0.09188934965130248 0.0006121344294763741 5.385811603489468e-05 0.10435113374694702 0.10405540663487833 2.2568083795967273 2.8601653429969825e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="2.6172013055596364" sigma-channel="1.3757484650881122" sigma-noise="0.3302689828720116" total="2.9751477465938856">
        <stand>1.567671744281495e-06 1.1693028968888635e-05 1.4812170315631383 2.8140303153233878e-05 1.803430993086106e-21 2.1526259231297407 0.0006119012926936361 0.14812170315631387</stand>
        <channel-parameters>0.10358053793010348 1.15923002484348 0.1131201204781054 0.0813314976999218 0.0859067201429788 0.0005064167571950058 0.7150870336239096</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="3.0469917438327925" sigma-channel="2.2692300446238005" sigma-noise="0.3000860077708409" total="3.810986131497775">
        <stand>2.9909658049775737e-06 8.185990066328956e-09 0.001034873119517353 1.9700305428880785e-08 1.3348632523242915e-20 0.0007322476844113035 3.0469914783467296 0.0001034873119517353</stand>
        <channel-parameters>0.10059155168458295 0.0008246773594128771 7.811139709584283e-05 0.11361414995100112 0.11320923196238462 2.2613184525157566 1.6847365825632433e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="5.235399141122462" sigma-channel="3.0363957208594106" sigma-noise="0.2990159518136188" total="6.05958032209807">
        <stand>1.3186212109348275e-06 1.1683651670633483e-05 2.960116219458026 2.8117735859818245e-05 1.7238759774771396e-21 4.3080726360685615 0.0018480445827247303 0.2960116219458025</stand>
        <channel-parameters>0.08986127804837762 2.255701876282238 0.09866990986495498 0.07526467902244827 0.07123122339596226 0.0014709487251703334 2.025575571485768</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="6.094046649445918" sigma-channel="4.517303004808488" sigma-noise="0.34422809656423803" total="7.593544889268717">
        <stand>3.8482913697278815e-07 6.195274522038209e-09 0.001565382820208956 1.4909473296569773e-08 1.3348632523242915e-20 0.0032567733296573515 6.094045576144204 0.00015653828202089555</stand>
        <channel-parameters>0.09188934965130248 0.0012526248468397879 5.385811603489471e-05 0.10435113374694709 0.10405540663487843 4.513963283627616 5.646959516885882e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="5.234829279048141" sigma-channel="2.7312351995612363" sigma-noise="0.3302689828720116" total="5.91372648142855">
        <stand>1.5676717442814934e-06 1.1693028968888635e-05 2.962607979371427 2.8140303153233878e-05 1.287808313458651e-23 4.3056497397247675 0.0011827201946659062 0.29626079793714266</stand>
        <channel-parameters>0.10358053793010344 2.3186955249026475 0.1131201204781053 0.08133149769992179 0.08590672014297875 0.0009788332412489825 1.4303062446292825</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="6.09447917806674" sigma-channel="4.526965666905681" sigma-noise="0.3000860077708409" total="7.597772450744473">
        <stand>2.9909658049775725e-06 8.185990066328918e-09 0.0020696872563717044 1.97003054288803e-08 1.420983462151665e-20 0.0014580382010230865 6.094478648708461 0.0002069687256371704</stand>
        <channel-parameters>0.10059155168458295 0.0016495919550002579 7.811139709584285e-05 0.11361414995100118 0.11320923196238461 4.5230047818399175 3.354616680020371e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="5.235252308472449" sigma-channel="3.0362246968584956" sigma-noise="0.2990159518136188" total="6.059367762615055">
        <stand>1.3186212109348275e-06 1.1683651670633485e-05 2.9602321759096566 2.8117735859818238e-05 1.6671072844756971e-21 4.307813734358358 0.0018115924000297304 0.29602321759096556</stand>
        <channel-parameters>0.08986127804837762 2.255580991728992 0.09866990986495498 0.07526467902244827 0.07123122339596226 0.0014419346569134784 2.025453840720317</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="6.093734782642357" sigma-channel="4.517072154119475" sigma-noise="0.34422809656423803" total="7.593157276730878">
        <stand>3.8482913697278815e-07 6.1952745220386335e-09 0.001565294778319033 1.4909473296571298e-08 1.420983462151665e-20 0.0032849835864131316 6.09373369416639 0.00015652947783190317</stand>
        <channel-parameters>0.09188934965130248 0.0012337208549150949 5.385811603489471e-05 0.10435113374694709 0.10405540663487843 4.513732267338176 5.695873629624653e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="5.23454486370717" sigma-channel="2.731055789739248" sigma-noise="0.3302689828720116" total="5.91339185729127">
        <stand>1.5676717442814934e-06 1.1693028968888635e-05 2.962492088222245 2.8140303153233878e-05 1.116293271547811e-21 4.305384477414577 0.0012101084551468168 0.2962492088222245</stand>
        <channel-parameters>0.10358053793010344 2.3185385414255224 0.1131201204781053 0.08133149769992179 0.08590672014297875 0.0010015000900096686 1.4302181263749734</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="6.09414871779704" sigma-channel="4.526720630237501" sigma-noise="0.3000860077708409" total="7.597361375563555">
        <stand>2.9909658049775725e-06 8.18599006632897e-09 0.00206972656016757 1.9700305428882254e-08 1.2918031474106045e-20 0.0014623429795560998 6.094148187365127 0.00020697265601675696</stand>
        <channel-parameters>0.10059155168458295 0.0016494337975505888 7.811139709584285e-05 0.11361414995100118 0.11320923196238461 4.522759530634315 3.364521003424417e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="0.25395884691101744" sigma-channel="0.22351772478247575" sigma-noise="0.2990159518136188" total="0.4515150148724985">
        <stand>2.5459939940655407e-06 4.9656170349477505e-09 5.484207219033413e-06 1.19501943489612e-08 5.911793570441586e-21 0.17962708357232962 0.1795249473884155 5.484207219033411e-07</stand>
        <channel-parameters>0.08986127804837765 4.0083085664188195e-05 4.1935261258566367e-05 0.10650489030023032 0.10061569225920218 0.14289265257222153 3.58948277803408e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="0.17544791201857204" sigma-channel="0.21967091823063606" sigma-noise="0.34422809656423803" total="0.4444437699104418">
        <stand>2.7249562997815744e-06 1.6537116836451712e-05 0.17457712258469832 3.9798026866808414e-05 4.494188195947538e-24 0.00012218147404026124 9.793532112661868e-05 0.01745771225846983</stand>
        <channel-parameters>0.09188934965130248 0.13836014809793518 0.14376408249414868 1.691726393551965e-05 9.483357585581738e-05 7.254235929353603e-05 5.654988693712516e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="0.25399277953653043" sigma-channel="0.2466767286036408" sigma-noise="0.3302689828720116" total="0.48418936537123564">
        <stand>1.923294123188381e-06 3.2467347885067802e-09 9.23998714494574e-05 7.813552968171471e-09 1.3097448577913073e-21 0.17952917734549798 0.17967080428252266 9.23998714494574e-06</stand>
        <channel-parameters>0.10358053793010344 2.5192768674656853e-05 3.140940054228534e-05 0.1151325048203793 0.12146597597087083 0.14869768564605615 1.6559421735889062e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="0.17546002002562236" sigma-channel="0.2330916897937828" sigma-noise="0.3000860077708409" total="0.41853263497385007">
        <stand>1.4252331589774194e-06 1.6538266864995745e-05 0.17458919936053366 3.980079451169753e-05 3.854664339604126e-24 5.868888532887716e-05 0.00010442543771975158 0.017458919936053363</stand>
        <channel-parameters>0.10059155168458296 0.13895761112051278 0.1578095160024991 8.345772625780597e-05 2.8910672489466416e-05 7.749912361285506e-05 2.728026864969116e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="0.25358724653699327" sigma-channel="0.22338209792013713" sigma-noise="0.2990159518136188" total="0.45123895301316785">
        <stand>2.5459939940655407e-06 4.9656170349477505e-09 0.00011057814367271275 1.1950194348956609e-08 1.3187157129816587e-21 0.17936818186212536 0.1792582901441547 1.1057814367271273e-05</stand>
        <channel-parameters>0.08986127804837765 3.980526206861692e-05 4.1935261258566367e-05 0.10650489030023032 0.10061569225920218 0.14268040707924506 3.5843091527015305e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="0.17544784232046398" sigma-channel="0.21955401995950236" sigma-noise="0.34422809656423803" total="0.4443859758357844">
        <stand>2.7249562997815744e-06 1.6537116836451715e-05 0.17457703446240258 3.9798026866808414e-05 8.760600771827558e-27 0.00015039173079604 9.231005019050697e-05 0.017457703446240258</stand>
        <channel-parameters>0.09188934965130248 0.138174472627001 0.14376408249414868 1.691726393551965e-05 9.483357585581738e-05 6.837562536468809e-05 6.960658675628823e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="0.2536139836168613" sigma-channel="0.2465418886109669" sigma-noise="0.3302689828720116" total="0.4839220562995544">
        <stand>1.923294123188381e-06 3.246734788505745e-09 2.359711735495014e-05 7.813552968174533e-09 5.902822715251234e-21 0.179263915035308 0.1794003926588126 2.359711735495012e-06</stand>
        <channel-parameters>0.10358053793010344 2.8456964304626116e-05 3.140940054228534e-05 0.1151325048203793 0.12146597597087083 0.14847388978351717 1.6534954456920696e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="0.17546009151685268" sigma-channel="0.23297007571664943" sigma-noise="0.3000860077708409" total="0.4184649471035356">
        <stand>1.4252331589774194e-06 1.6538266864995742e-05 0.17458923870022441 3.980079451169753e-05 2.7333074408101985e-24 6.299366386189118e-05 0.00014695110971608128 0.017458923870022437</stand>
        <channel-parameters>0.10059155168458296 0.1387534937066049 0.1578095160024991 8.345772625780597e-05 2.8910672489466416e-05 0.00010905946353317236 2.9281252553201476e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="1.0152779618184011" sigma-channel="0.5965492690884372" sigma-noise="0.2990159518136188" total="1.2149365866756503">
        <stand>2.5459939940655403e-06 4.965617034947468e-09 0.00015215807851073044 1.1950194348958844e-08 5.2748628519266346e-21 0.718119981724012 0.7176998036872709 1.521580785107304e-05</stand>
        <channel-parameters>0.08986127804837765 0.0001599156072633959 4.1935261258566367e-05 0.10650489030023032 0.10061569225920218 0.5712522420494215 0.00014350170674137496</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="0.7017915213864753" sigma-channel="0.5788783984078436" sigma-noise="0.34422809656423803" total="0.9726790437227544">
        <stand>2.7249562997815735e-06 1.6537116836451715e-05 0.6983083581543009 3.9798026866808414e-05 3.504240308731023e-26 0.0005310412812947131 0.00038330337810230715 0.06983083581543009</stand>
        <channel-parameters>0.09188934965130248 0.5531620791853393 0.1437640824941487 1.691726393551965e-05 9.483357585581738e-05 0.0002839193362808722 0.0002457845974772453</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="1.0154028991442252" sigma-channel="0.6261910462389173" sigma-noise="0.3302689828720116" total="1.2378351566455046">
        <stand>1.923294123188381e-06 3.246734788506175e-09 0.00019560262231973 7.813552968172727e-09 5.238979431165229e-21 0.7177188159167069 0.7182775996945254 1.9560262231973002e-05</stand>
        <channel-parameters>0.10358053793010345 0.00010566736814358128 3.1409400542285344e-05 0.1151325048203793 0.12146597597087085 0.5944550487904159 6.620098602510371e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="0.7018401625864251" sigma-channel="0.5861995090510652" sigma-noise="0.3000860077708409" total="0.9624245894047443">
        <stand>1.4252331589774194e-06 1.6538266864995742e-05 0.6983568564521389 3.980079451169753e-05 2.8033922469848186e-25 0.00024121270911502962 0.0004814902588735009 0.06983568564521388</stand>
        <channel-parameters>0.10059155168458296 0.5555242683611893 0.1578095160024991 8.345772625780595e-05 2.8910672489466416e-05 0.0003573370043318962 0.00011212255045403013</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="1.0149063614345488" sigma-channel="0.596346027040524" sigma-noise="0.2990159518136188" total="1.214526263975521">
        <stand>2.5459939940655403e-06 4.965617034947468e-09 0.0002682176673039868 1.1950194348955781e-08 5.2748628519266346e-21 0.7178610800138079 0.7174331464430103 2.682176673039868e-05</stand>
        <channel-parameters>0.08986127804837765 0.0001596377836678246 4.1935261258566367e-05 0.10650489030023032 0.10061569225920218 0.5710399965564451 0.0001434499704880495</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="0.7017914516904729" sigma-channel="0.5787009777074662" sigma-noise="0.34422809656423803" total="0.9725734140565621">
        <stand>2.7249562997815735e-06 1.6537116836451712e-05 0.6983082700341026 3.9798026866808414e-05 2.277756200675165e-24 0.0005592515380504918 0.0003776781071661955 0.06983082700341024</stand>
        <channel-parameters>0.09188934965130248 0.5529764037144053 0.1437640824941487 1.691726393551965e-05 9.483357585581738e-05 0.0002797526023520243 0.00025884129729640835</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="1.015024103215559" sigma-channel="0.6259785970868835" sigma-noise="0.3302689828720116" total="1.2374169609176713">
        <stand>1.923294123188381e-06 3.2467347885072095e-09 7.9608394058299e-05 7.813552968171196e-09 5.238979431165229e-21 0.717453553606517 0.7180071880708156 7.9608394058299e-06</stand>
        <channel-parameters>0.10358053793010345 0.00010893156377355057 3.1409400542285344e-05 0.1151325048203793 0.12146597597087085 0.5942312529278773 6.617651874613533e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="0.701840234076717" sigma-channel="0.5860060970038716" sigma-noise="0.3000860077708409" total="0.9623068491673605">
        <stand>1.4252331589774194e-06 1.6538266864995742e-05 0.6983568957908933 3.980079451169753e-05 1.9623745728893733e-24 0.00024551748764804375 0.0005240159308698306 0.06983568957908932</stand>
        <channel-parameters>0.10059155168458296 0.5553201509472814 0.1578095160024991 8.345772625780595e-05 2.8910672489466416e-05 0.0003888973442522135 0.00011412353435754044</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="3.045462280581728" sigma-channel="1.7221431306957482" sigma-noise="0.2990159518136188" total="3.511413960855031">
        <stand>2.5459939940655403e-06 4.965617034947815e-09 0.000572545609813786 1.1950194348956332e-08 8.719671245021581e-21 2.154101043461832 2.152832753817552 5.7254560981378596e-05</stand>
        <channel-parameters>0.0898612780483777 0.00047946899819461625 4.1935261258566346e-05 0.10650489030023032 0.10061569225920214 1.713544480655288 0.0004304533839707993</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="2.1053744905185026" sigma-channel="1.6680501821399374" sigma-noise="0.34422809656423803" total="2.7080410148163123">
        <stand>2.7249562997815744e-06 1.6537116836451712e-05 2.0949249863337567 3.979802686680842e-05 2.890998254703094e-24 0.0016213341006399182 0.00114428486337081 0.20949249863337552</stand>
        <channel-parameters>0.09188934965130248 1.6593005620850847 0.1437640824941487 1.6917263935519657e-05 9.483357585581738e-05 0.0008475912749137688 0.0007504104922508989</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="3.0458298970356745" sigma-channel="1.7939709093815195" sigma-noise="0.3302689828720116" total="3.5502801278815754">
        <stand>1.923294123188381e-06 3.246734788506462e-09 0.00047080185984657835 7.813552968174305e-09 9.580873343295317e-21 2.152891185439931 2.154562387459867 4.7080185984657826e-05</stand>
        <channel-parameters>0.10358053793010348 0.0003202663000607132 3.140940054228533e-05 0.11513250482037939 0.12146597597087087 1.7831413505087097 0.0001985784907963427</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="2.1055205548529807" sigma-channel="1.676844789186299" sigma-noise="0.3000860077708409" total="2.7083347034643794">
        <stand>1.4252331589774186e-06 1.6538266864995745e-05 2.095070608699165 3.980079451169753e-05 7.043523020549357e-24 0.000727942905878103 0.0014869964486168322 0.2095070608699166</stand>
        <channel-parameters>0.10059155168458295 1.66636868766966 0.15780951600249912 8.345772625780594e-05 2.8910672489466416e-05 0.001103571352916006 0.00033836863526560056</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="3.0450906801923976" sigma-channel="1.7219319449832386" sigma-noise="0.2990159518136188" total="3.5109880964177824">
        <stand>2.5459939940655403e-06 4.965617034947937e-09 0.0006885816276303658 1.1950194348955328e-08 8.396720458168929e-21 2.153842141751628 2.152566096573291 6.885816276303657e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004791911745990451 4.1935261258566346e-05 0.10650489030023032 0.10061569225920214 1.7133322351623115 0.00043040164771747396</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="2.1053744208404854" sigma-channel="1.667865484535883" sigma-noise="0.34422809656423803" total="2.707927197858126">
        <stand>2.7249562997815744e-06 1.6537116836451712e-05 2.0949248982314543 3.9798026866808414e-05 6.044814532561015e-24 0.001649544357395697 0.0011386595924346985 0.20949248982314533</stand>
        <channel-parameters>0.09188934965130248 1.6591148866141494 0.1437640824941487 1.6917263935519657e-05 9.483357585581738e-05 0.000843424540984921 0.0007634671920700619</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="3.045451101109677" sigma-channel="1.7937484652454407" sigma-noise="0.3302689828720116" total="3.549842752414229">
        <stand>1.923294123188381e-06 3.2467347885060734e-09 0.0003548311892875086 7.813552968172727e-09 9.903824130147969e-21 2.1526259231297407 2.1542919758361565 3.548311892875086e-05</stand>
        <channel-parameters>0.10358053793010348 0.00032353049569068244 3.140940054228533e-05 0.11513250482037939 0.12146597597087087 1.7829175546461706 0.00019855402351737436</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="2.1055206263352435" sigma-channel="1.6766419686275444" sigma-noise="0.3000860077708409" total="2.708209188919173">
        <stand>1.4252331589774186e-06 1.6538266864995745e-05 2.095070648029931 3.9800794511697534e-05 7.35890464833515e-24 0.0007322476844111171 0.001529522120613162 0.2095070648029931</stand>
        <channel-parameters>0.10059155168458295 1.6661645702557524 0.15780951600249912 8.345772625780594e-05 2.8910672489466416e-05 0.0011351316928363232 0.00034036961916911104</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="6.090738760134818" sigma-channel="3.4312905584432944" sigma-noise="0.2990159518136188" total="6.99716114435774">
        <stand>2.5459939940655416e-06 4.965617034947912e-09 0.0012031490116289436 1.1950194348955973e-08 1.1410927802127005e-20 4.3080726360685615 4.305532179012973 0.00012031490116289437</stand>
        <channel-parameters>0.08986127804837762 0.0009587990845914471 4.193526125856634e-05 0.10650489030023032 0.10061569225920221 3.4269828385640873 0.000860880899814936</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="4.2107489454296525" sigma-channel="3.3228924386890646" sigma-noise="0.34422809656423803" total="5.374989657943365">
        <stand>2.7249562997815744e-06 1.6537116836451712e-05 4.189849928586155 3.979802686680842e-05 2.838434650072129e-24 0.0032567733296577257 0.002285757091273564 0.4189849928586154</stand>
        <channel-parameters>0.09188934965130248 3.318508286434701 0.14376408249414868 1.6917263935519647e-05 9.483357585581738e-05 0.0016930991828631135 0.0015073493344113795</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="6.09147039526537" sigma-channel="3.5715981258664544" sigma-noise="0.3302689828720116" total="7.069045363423164">
        <stand>1.9232941231883804e-06 3.2467347885062674e-09 0.0008835786237249286 7.813552968173875e-09 8.181419933600494e-21 4.3056497397247675 4.308989569107878 8.83578623724928e-05</stand>
        <channel-parameters>0.10358053793010344 0.0006421646979364111 3.140940054228535e-05 0.1151325048203793 0.12146597597087087 3.5661708030861488 0.0003971447479532013</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="4.211041144635533" sigma-channel="3.3378864668817267" sigma-noise="0.3000860077708409" total="5.381858898156413">
        <stand>1.4252331589774196e-06 1.6538266864995742e-05 4.190141237077198 3.980079451169753e-05 7.148650229811287e-24 0.0014580382010227137 0.002995255733231829 0.41901412370771995</stand>
        <channel-parameters>0.10059155168458295 3.332635316632367 0.15780951600249907 8.345772625780598e-05 2.8910672489466406e-05 0.00222292287579217 0.0006777377624829565</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="6.090367159728796" sigma-channel="3.4310785793339833" sigma-noise="0.2990159518136188" total="6.996733730627922">
        <stand>2.5459939940655416e-06 4.965617034947888e-09 0.0013191054632593596 1.1950194348956261e-08 8.181419933600494e-21 4.307813734358358 4.305265521768711 0.00013191054632593594</stand>
        <channel-parameters>0.08986127804837762 0.0009585212609958758 4.193526125856634e-05 0.10650489030023032 0.10061569225920221 3.4267705930711108 0.0008608291635616105</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="4.210748875812349" sigma-channel="3.322707012036277" sigma-noise="0.34422809656423803" total="5.374874972076489">
        <stand>2.7249562997815744e-06 1.6537116836451712e-05 4.189849840544265 3.9798026866808414e-05 6.202505346453911e-24 0.0032849835864135046 0.0022801318203374524 0.41898498405442647</stand>
        <channel-parameters>0.09188934965130248 3.3183226109637673 0.14376408249414868 1.6917263935519647e-05 9.483357585581738e-05 0.0016889324489342656 0.001520406034230542</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="6.091091599350206" sigma-channel="3.5713746706862337" sigma-noise="0.3302689828720116" total="7.068606051488594">
        <stand>1.9232941231883804e-06 3.2467347885063646e-09 0.0007676874745432457 7.813552968171722e-09 9.257922556442665e-21 4.3053844774145755 4.308719157484168 7.676874745432456e-05</stand>
        <channel-parameters>0.10358053793010344 0.0006454288935663803 3.140940054228535e-05 0.1151325048203793 0.12146597597087087 3.5659470072236097 0.0003971202806742329</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="4.211041216090691" sigma-channel="3.337682692179738" sigma-noise="0.3000860077708409" total="5.381732573191518">
        <stand>1.4252331589774196e-06 1.6538266864995742e-05 4.190141276380994 3.9800794511697534e-05 7.56915906685901e-24 0.0014623429795557268 0.003037781405228159 0.4190141276380994</stand>
        <channel-parameters>0.10059155168458295 3.3324311992184588 0.15780951600249907 8.345772625780598e-05 2.8910672489466406e-05 0.0022544832157124876 0.0006797387463864669</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="0.2539588711657803" sigma-channel="0.22351772894970842" sigma-noise="0.2990159518136188" total="0.4515150305777617">
        <stand>2.5459939940655407e-06 4.965617034947236e-09 0.00011057814367271275 1.1950194348966654e-08 1.3187157129816587e-21 0.1796270835723296 0.1795249473884155 1.1057814367271273e-05</stand>
        <channel-parameters>0.08986127804837765 5.890292444647544e-05 4.193526125856633e-05 0.10650489030023033 0.10061569225920218 0.14289265257222153 3.5894827780361474e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="0.17544782345679885" sigma-channel="0.21966094124105973" sigma-noise="0.34422809656423803" total="0.4444388038041624">
        <stand>2.7249562997815744e-06 1.6537116836451712e-05 0.17457703446240258 3.9798026866808414e-05 1.051272092619307e-24 0.00012218147404023015 9.793532112658758e-05 0.017457703446240258</stand>
        <channel-parameters>0.09188934965130248 0.1383443073360811 0.14376408249414868 1.691726393551965e-05 9.483357585579192e-05 7.254235929351299e-05 5.654988693711076e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="0.2539927636685171" sigma-channel="0.24667672769869284" sigma-noise="0.3302689828720116" total="0.484189356586263">
        <stand>1.92329412318838e-06 3.246734788510793e-09 2.3597117354919915e-05 7.8135529681754e-09 5.902822715251234e-21 0.17952917734549803 0.17967080428252266 2.359711735491992e-06</stand>
        <channel-parameters>0.10358053793010344 1.3719198321954093e-05 3.140940054231303e-05 0.1151325048203793 0.12146597597087083 0.14869768564605615 1.655942173588905e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="0.17546005956151184" sigma-channel="0.23307773329115516" sigma-noise="0.3000860077708409" total="0.41852487897054974">
        <stand>1.4252331589774194e-06 1.6538266864995742e-05 0.17458923870022441 3.9800794511697534e-05 6.1587023425947736e-24 5.8688885328908306e-05 0.00010442543771972046 0.017458923870022437</stand>
        <channel-parameters>0.10059155168458296 0.13893419879043983 0.1578095160024991 8.345772625780597e-05 2.8910672489438694e-05 7.749912361283196e-05 2.7280268649705634e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="0.2535872222466857" sigma-channel="0.22338209535934353" sigma-noise="0.2990159518136188" total="0.4512389380948027">
        <stand>2.5459939940655407e-06 4.965617034947236e-09 5.484207219033422e-06 1.1950194348963593e-08 5.911793570441586e-21 0.17936818186212536 0.1792582901441547 5.484207219033423e-07</stand>
        <channel-parameters>0.08986127804837765 2.0985423286329673e-05 4.193526125856633e-05 0.10650489030023033 0.10061569225920218 0.14268040707924506 3.584309152703595e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="0.17544793088222765" sigma-channel="0.2195639895546118" sigma-noise="0.34422809656423803" total="0.44439093647849187">
        <stand>2.7249562997815744e-06 1.6537116836451715e-05 0.17457712258469832 3.9798026866808414e-05 1.191441704968548e-24 0.0001503917307960089 9.231005019047588e-05 0.01745771225846983</stand>
        <channel-parameters>0.09188934965130248 0.13819031338885504 0.14376408249414868 1.691726393551965e-05 9.483357585579192e-05 6.837562536466506e-05 6.960658675627386e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="0.25361399950857405" sigma-channel="0.24654189020227615" sigma-noise="0.3302689828720116" total="0.4839220654388052">
        <stand>1.92329412318838e-06 3.246734788509758e-09 9.239987144948765e-05 7.813552968170807e-09 1.3097448577913073e-21 0.179263915035308 0.1794003926588126 9.239987144948765e-06</stand>
        <channel-parameters>0.10358053793010344 3.9930534657376185e-05 3.140940054231303e-05 0.1151325048203793 0.12146597597087083 0.14847388978351717 1.653495445692069e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="0.1754600519809704" sigma-channel="0.23298402050944492" sigma-noise="0.3000860077708409" total="0.4184726941076938">
        <stand>1.4252331589774194e-06 1.6538266864995742e-05 0.17458919936053366 3.980079451169753e-05 6.1587023425947736e-24 6.299366386192227e-05 0.0001469511097160502 0.017458919936053363</stand>
        <channel-parameters>0.10059155168458296 0.13877690603667786 0.1578095160024991 8.345772625780597e-05 2.8910672489438694e-05 0.0001090594635331493 2.9281252553215916e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="1.015277986085904" sigma-channel="0.5965492744302913" sigma-noise="0.2990159518136188" total="1.2149366095780307">
        <stand>2.5459939940655403e-06 4.965617034946962e-09 0.0002682176673039868 1.195019434896382e-08 5.2748628519266346e-21 0.718119981724012 0.7176998036872709 2.682176673039867e-05</stand>
        <channel-parameters>0.08986127804837765 0.00017873544604568307 4.193526125856634e-05 0.10650489030023033 0.10061569225920218 0.5712522420494215 0.00014350170674145765</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="0.7017914328268107" sigma-channel="0.5788632613809876" sigma-noise="0.34422809656423803" total="0.9726699712800739">
        <stand>2.7249562997815735e-06 1.6537116836451712e-05 0.6983082700341026 3.9798026866808414e-05 4.765766819874192e-24 0.0005310412812945889 0.0003833033781021827 0.06983082700341024</stand>
        <channel-parameters>0.09188934965130248 0.5531462384234852 0.1437640824941487 1.691726393551965e-05 9.483357585579192e-05 0.00028391933628078 0.0002457845974771877</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="1.0154028832677104" sigma-channel="0.6261910444079096" sigma-noise="0.3302689828720116" total="1.2378351426956504">
        <stand>1.92329412318838e-06 3.2467347885098085e-09 7.960839405841987e-05 7.813552968171603e-09 5.238979431165229e-21 0.7177188159167072 0.7182775996945254 7.960839405841984e-06</stand>
        <channel-parameters>0.10358053793010345 9.419379779094951e-05 3.1409400542313025e-05 0.1151325048203793 0.12146597597087085 0.5944550487904159 6.620098602510367e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="0.7018402021213723" sigma-channel="0.5861773219127283" sigma-noise="0.3000860077708409" total="0.9624111045173929">
        <stand>1.4252331589774196e-06 1.6538266864995742e-05 0.6983568957908933 3.980079451169753e-05 5.571742090882327e-24 0.00024121270911515414 0.0004814902588733765 0.06983568957908932</stand>
        <channel-parameters>0.10059155168458296 0.5555008560311164 0.1578095160024991 8.345772625780595e-05 2.8910672489438697e-05 0.0003573370043318039 0.00011212255045408796</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="1.0149063371581597" sigma-channel="0.5963460222995447" sigma-noise="0.2990159518136188" total="1.2145262413613325">
        <stand>2.5459939940655403e-06 4.965617034946962e-09 0.00015215807851073036 1.195019434896535e-08 5.2748628519266346e-21 0.7178610800138079 0.7174331464430103 1.5215807851073032e-05</stand>
        <channel-parameters>0.08986127804837765 0.00014081794488553733 4.193526125856634e-05 0.10650489030023033 0.10061569225920218 0.5710399965564451 0.0001434499704881321</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="0.7017915402501351" sigma-channel="0.5787161143302918" sigma-noise="0.34422809656423803" total="0.9725824846337953">
        <stand>2.7249562997815735e-06 1.6537116836451712e-05 0.6983083581543009 3.9798026866808414e-05 4.765766819874192e-24 0.0005592515380503676 0.0003776781071660711 0.06983083581543009</stand>
        <channel-parameters>0.09188934965130248 0.5529922444762594 0.1437640824941487 1.691726393551965e-05 9.483357585579192e-05 0.0002797526023519322 0.00025884129729635084</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="1.0150241190979985" sigma-channel="0.6259785991886413" sigma-noise="0.3302689828720116" total="1.237416975008891">
        <stand>1.92329412318838e-06 3.2467347885098085e-09 0.00019560262231985094 7.813552968173134e-09 5.238979431165229e-21 0.7174535536065171 0.7180071880708156 1.9560262231985088e-05</stand>
        <channel-parameters>0.10358053793010345 0.0001204051341263716 3.1409400542313025e-05 0.1151325048203793 0.12146597597087085 0.5942312529278773 6.617651874613532e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="0.7018401945417716" sigma-channel="0.5860282834054927" sigma-noise="0.3000860077708409" total="0.9623203311192492">
        <stand>1.4252331589774196e-06 1.6538266864995742e-05 0.6983568564521389 3.980079451169753e-05 2.2076713945005447e-24 0.0002455174876481681 0.0005240159308697063 0.06983568564521388</stand>
        <channel-parameters>0.10059155168458296 0.5553435632773543 0.1578095160024991 8.345772625780595e-05 2.8910672489438697e-05 0.00038889734425212125 0.00011412353435759823</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="3.0454623048472635" sigma-channel="1.7221431360382904" sigma-noise="0.2990159518136188" total="3.5114139845208237">
        <stand>2.5459939940655403e-06 4.96561703494642e-09 0.0006885816276303656 1.1950194348967312e-08 8.396720458168929e-21 2.1541010434618326 2.152832753817552 6.885816276303654e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004982888369769035 4.1935261258566326e-05 0.10650489030023033 0.10061569225920212 1.713544480655288 0.0004304533839710474</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="2.105374401976824" sigma-channel="1.6680344244702832" sigma-noise="0.34422809656423803" total="2.7080312398828448">
        <stand>2.7249562997815744e-06 1.6537116836451712e-05 2.0949248982314543 3.9798026866808414e-05 5.939687323299085e-24 0.0016213341006395454 0.0011442848633704363 0.20949248982314533</stand>
        <channel-parameters>0.09188934965130248 1.6592847213232296 0.1437640824941487 1.6917263935519657e-05 9.483357585579183e-05 0.0008475912749134921 0.0007504104922507261</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="3.0458298811604108" sigma-channel="1.7939709073699057" sigma-noise="0.3302689828720116" total="3.550280113245511">
        <stand>1.92329412318838e-06 3.246734788510633e-09 0.0003548311892878713 7.813552968169497e-09 9.903824130147969e-21 2.1528911854399317 2.154562387459867 3.5483118928787126e-05</stand>
        <channel-parameters>0.10358053793010348 0.00030879272970827065 3.1409400542313025e-05 0.11513250482037939 0.12146597597087087 1.7831413505087097 0.0001985784907963427</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="2.1055205943798985" sigma-channel="1.6768215231269854" sigma-noise="0.3000860077708409" total="2.7083203292519933">
        <stand>1.4252331589774188e-06 1.6538266864995742e-05 2.095070648029931 3.980079451169753e-05 7.674286276120941e-24 0.0007279429058784763 0.001486996448616459 0.2095070648029931</stand>
        <channel-parameters>0.10059155168458295 1.666345275339587 0.15780951600249912 8.345772625780594e-05 2.891067248943868e-05 0.0011035713529157288 0.0003383686352657741</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="3.0450906559239015" sigma-channel="1.721931939848769" sigma-noise="0.2990159518136188" total="3.510988072851488">
        <stand>2.5459939940655403e-06 4.965617034946554e-09 0.0005725456098137859 1.1950194348969394e-08 8.719671245021581e-21 2.153842141751628 2.152566096573291 5.7254560981378576e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004603713358167577 4.1935261258566326e-05 0.10650489030023033 0.10061569225920212 1.7133322351623115 0.0004304016477177218</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="2.105374509382163" sigma-channel="1.667881242188622" sigma-noise="0.34422809656423803" total="2.707936972173666">
        <stand>2.7249562997815744e-06 1.653711683645171e-05 2.0949249863337567 3.97980268668084e-05 7.516595462228045e-24 0.0016495443573953236 0.001138659592434325 0.20949249863337552</stand>
        <channel-parameters>0.09188934965130248 1.6591307273760036 0.1437640824941487 1.6917263935519657e-05 9.483357585579183e-05 0.0008434245409846445 0.0007634671920698893</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="3.045451116986916" sigma-channel="1.793748467351573" sigma-noise="0.3302689828720116" total="3.549842767099732">
        <stand>1.92329412318838e-06 3.2467347885105604e-09 0.000470801859846941 7.813552968170359e-09 9.580873343295317e-21 2.1526259231297407 2.1542919758361565 4.7080185984694107e-05</stand>
        <channel-parameters>0.10358053793010348 0.0003350040660436926 3.1409400542313025e-05 0.11513250482037939 0.12146597597087087 1.7829175546461706 0.00019855402351737428</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="2.105520586808326" sigma-channel="1.6766652346551278" sigma-noise="0.3000860077708409" total="2.708223562159272">
        <stand>1.4252331589774188e-06 1.6538266864995742e-05 2.095070608699165 3.9800794511697534e-05 6.307632555715842e-24 0.0007322476844114904 0.0015295221206127886 0.2095070608699166</stand>
        <channel-parameters>0.10059155168458295 1.6661879825858255 0.15780951600249912 8.345772625780594e-05 2.891067248943868e-05 0.001135131692836046 0.00034036961916928445</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="6.090738784384453" sigma-channel="3.4312905637536977" sigma-noise="0.2990159518136188" total="6.997161168070176">
        <stand>2.5459939940655416e-06 4.965617034946675e-09 0.0013191054632593591 1.195019434896846e-08 8.181419933600494e-21 4.308072636068561 4.305532179012973 0.0001319105463259359</stand>
        <channel-parameters>0.08986127804837762 0.0009776189233737342 4.193526125856634e-05 0.10650489030023033 0.1006156922592022 3.4269828385640873 0.0008608808998154322</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="4.210748856948687" sigma-channel="3.322876618827268" sigma-noise="0.34422809656423803" total="5.374979808586061">
        <stand>2.7249562997815744e-06 1.653711683645171e-05 4.189849840544265 3.979802686680842e-05 7.35890464833515e-24 0.0032567733296569794 0.0022857570912728172 0.41898498405442647</stand>
        <channel-parameters>0.09188934965130248 3.318492445672847 0.14376408249414868 1.6917263935519647e-05 9.483357585579194e-05 0.0016930991828625608 0.0015073493344110336</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="6.091470379400499" sigma-channel="3.571598123821963" sigma-noise="0.3302689828720116" total="7.069045348719269">
        <stand>1.92329412318838e-06 3.2467347885105604e-09 0.0007676874745439709 7.813552968169856e-09 9.257922556442665e-21 4.3056497397247675 4.308989569107878 7.676874745439708e-05</stand>
        <channel-parameters>0.10358053793010344 0.0006306911275842524 3.140940054231304e-05 0.1151325048203793 0.12146597597087087 3.5661708030861488 0.0003971447479532011</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="4.211041184135346" sigma-channel="3.3378630913841003" sigma-noise="0.3000860077708409" total="5.381844431360691">
        <stand>1.4252331589774196e-06 1.6538266864995745e-05 4.190141276380994 3.980079451169753e-05 7.148650229811287e-24 0.00145803820102346 0.0029952557332310827 0.4190141276380994</stand>
        <channel-parameters>0.10059155168458295 3.332611904302294 0.15780951600249907 8.345772625780598e-05 2.8910672489438694e-05 0.0022229228757916163 0.0006777377624833034</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="6.09036713547768" sigma-channel="3.4310785741280045" sigma-noise="0.2990159518136188" total="6.996733706965406">
        <stand>2.5459939940655416e-06 4.965617034946602e-09 0.0012031490116289436 1.1950194348968317e-08 1.1410927802127005e-20 4.307813734358357 4.305265521768711 0.00012031490116289433</stand>
        <channel-parameters>0.08986127804837762 0.0009397014222135883 4.193526125856634e-05 0.10650489030023033 0.1006156922592022 3.4267705930711108 0.0008608291635621065</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="4.210748964293313" sigma-channel="3.32272283189592" sigma-noise="0.34422809656423803" total="5.374884821125369">
        <stand>2.7249562997815744e-06 1.6537116836451715e-05 4.189849928586155 3.9798026866808414e-05 4.205088370477228e-24 0.0032849835864127586 0.0022801318203367056 0.4189849928586154</stand>
        <channel-parameters>0.09188934965130248 3.318338451725621 0.14376408249414868 1.6917263935519647e-05 9.483357585579194e-05 0.0016889324489337127 0.0015204060342301968</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="6.091091615216065" sigma-channel="3.5713746727782" sigma-noise="0.3302689828720116" total="7.068606066217325">
        <stand>1.92329412318838e-06 3.2467347885107304e-09 0.0008835786237256538 7.813552968168564e-09 8.181419933600494e-21 4.3053844774145755 4.308719157484168 8.835786237256535e-05</stand>
        <channel-parameters>0.10358053793010344 0.0006569024639196744 3.140940054231304e-05 0.1151325048203793 0.12146597597087087 3.5659470072236097 0.0003971202806742328</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="4.211041176590879" sigma-channel="3.337706067673228" sigma-noise="0.3000860077708409" total="5.3817470395018026">
        <stand>1.4252331589774196e-06 1.6538266864995745e-05 4.190141237077198 3.980079451169753e-05 6.0973781371919804e-24 0.0014623429795564728 0.0030377814052274135 0.41901412370771995</stand>
        <channel-parameters>0.10059155168458295 3.3324546115485316 0.15780951600249907 8.345772625780598e-05 2.8910672489438694e-05 0.0022544832157119343 0.0006797387463868138</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="0.2539588472049644" sigma-channel="0.20928062606505443" sigma-noise="0.2990159518136188" total="0.4446391975060903">
        <stand>3.91392291801488e-07 4.882300140133666e-09 3.0503297675974672e-05 1.1749684910037822e-08 1.82842498708813e-21 0.2539588365692637 6.679933710274898e-05 3.050329767597888e-06</stand>
        <channel-parameters>0.08986127804837765 2.8427482041587955e-05 4.123163958845027e-05 0.10644088563215685 0.10067619445511419 5.316884704623371e-05 0.11940673161290076</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="0.17965324841327293" sigma-channel="0.23392483238950135" sigma-noise="0.34422809656423803" total="0.4533090549924365">
        <stand>1.134487791648158e-06 1.0657178508693195e-08 0.00011231593975381769 2.5647437870086353e-08 1.13750443813656e-20 1.7144619142922624e-05 0.17965321213158514 1.1231593975381771e-05</stand>
        <channel-parameters>0.09188934965130248 7.683638074711157e-05 9.264731606064902e-05 2.028830260617148e-08 0.14715657666083626 0.1330721920627377 0.0831498273410309</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="0.17537274065411024" sigma-channel="0.23447788532562402" sigma-noise="0.3302689828720116" total="0.4413763449921432">
        <stand>1.9714879126729222e-06 1.6530036326344503e-05 0.17450236351810336 3.9780986996178955e-05 1.2571462107572546e-24 0.00010014536756881131 2.5566482738288415e-05 0.01745023635181033</stand>
        <channel-parameters>0.10358053793010344 0.13666908443847742 0.1599140569752023 6.719911854629533e-05 2.3217411003814402e-05 2.1159123923747795e-05 3.3269937607104366e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="0.17967230655222782" sigma-channel="0.2459813890103715" sigma-noise="0.3000860077708409" total="0.4275986360374769">
        <stand>1.8975497419573805e-06 2.986423108360865e-09 3.139025633700386e-05 7.187090003514377e-09 4.0189431252774365e-21 0.00011533924393633854 0.17967226675214545 3.139025633700385e-06</stand>
        <channel-parameters>0.10059155168458296 5.9785527454184764e-06 2.8496697335718103e-05 1.7062851361268407e-08 0.16010202924180408 0.13334340286124216 0.08351682325972076</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="0.2535872491242177" sigma-channel="0.20918097760847426" sigma-noise="0.2990159518136188" total="0.4443801455405377">
        <stand>3.91392291801488e-07 4.882300140133666e-09 0.00013358518218331068 1.1749684910039352e-08 1.82842498708813e-21 0.2535872102686483 4.102375153006355e-05 1.3358518218330645e-05</stand>
        <channel-parameters>0.08986127804837765 5.012043830462567e-05 4.123163958845027e-05 0.10644088563215685 0.10067619445511419 3.265280263200221e-05 0.11923199469234486</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="0.17943271848945036" sigma-channel="0.23379567600305004" sigma-noise="0.34422809656423803" total="0.4531550518823285">
        <stand>1.134487791648158e-06 1.0657178508693195e-08 0.00011233476039137707 2.5647437870092475e-08 4.48542759517571e-21 4.1069950218883554e-05 0.1794326782701421 1.1233476039137712e-05</stand>
        <channel-parameters>0.09188934965130248 0.00010137357241735574 9.264731606064902e-05 2.028830260617148e-08 0.14715657666083626 0.13290883887790966 0.08304775235878648</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="0.1753726786118511" sigma-channel="0.2343658255383279" sigma-noise="0.3302689828720116" total="0.4413167996247941">
        <stand>1.9714879126729222e-06 1.6530036326344503e-05 0.1745022999417293 3.9780986996178955e-05 3.014084695547271e-23 9.65042530603964e-05 4.493290744924381e-05 0.01745022999417293</stand>
        <channel-parameters>0.10358053793010344 0.13647673522794318 0.1599140569752023 6.719911854629533e-05 2.3217411003814402e-05 3.718700639055867e-05 3.206217156498219e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="0.17943865947274468" sigma-channel="0.2458505594331025" sigma-noise="0.3000860077708409" total="0.4274252474372405">
        <stand>1.8975497419573805e-06 2.9864231083613826e-09 3.130497278530916e-05 7.1870900035113145e-09 6.315482054007399e-21 0.00014845337307165863 0.17943859529535322 3.1304972785309143e-06</stand>
        <channel-parameters>0.10059155168458296 4.416955936780117e-05 2.8496697335718103e-05 1.7062851361268407e-08 0.16010202924180408 0.1331699840706661 0.08340821371735732</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="1.015277940210159" sigma-channel="0.5073634162309618" sigma-noise="0.2990159518136188" total="1.1737195028821579">
        <stand>3.91392291801488e-07 4.882300140134401e-09 0.00012412148160683732 1.1749684910035626e-08 1.105861148148719e-20 1.0152779068261315 0.00022853397005196782 1.2412148160682047e-05</stand>
        <channel-parameters>0.08986127804837765 0.00014624936256094043 4.1231639588450275e-05 0.10644088563215683 0.10067619445511419 0.0001819013215635876 0.4773648210707693</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="0.7182821972551303" sigma-channel="0.6509146266091536" sigma-noise="0.34422809656423803" total="1.0286457837815843">
        <stand>1.134487791648158e-06 1.0657178508693342e-08 0.00044929199019556047 2.5647437870092805e-08 6.459015737053022e-21 0.00010446647318563188 0.7182820477341757 4.4929199019556053e-05</stand>
        <channel-parameters>0.09188934965130248 0.0003441513104938125 9.264731606064902e-05 2.028830260617148e-08 0.14715657666083626 0.5320437384737086 0.33244619689075683</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="0.7014908486318319" sigma-channel="0.578654569474124" sigma-noise="0.3302689828720116" total="0.967475127605255">
        <stand>1.9714879126729227e-06 1.6530036326344506e-05 0.6980093587070959 3.978098699617897e-05 1.3177695680983014e-22 0.00039511979851262796 0.00013131556801958676 0.06980093587070958</stand>
        <channel-parameters>0.10358053793010345 0.5463878139381082 0.1599140569752023 6.719911854629532e-05 2.3217411003814402e-05 0.00010867831939520751 0.00013126810136524124</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="0.7183387526601464" sigma-channel="0.6568511609245159" sigma-noise="0.3000860077708409" total="1.018585108491706">
        <stand>1.89754974195738e-06 2.986423108360648e-09 0.0001254330990056674 7.18709000351263e-09 1.1482694643649816e-20 0.0005110281694483343 0.7183385598233936 1.2543309900566736e-05</stand>
        <channel-parameters>0.10059155168458296 8.120072091524797e-05 2.849669733571811e-05 1.70628513612684e-08 0.16010202924180406 0.5331134832591046 0.3339043787253379</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="1.0149063421097593" sigma-channel="0.5071990141135683" sigma-noise="0.2990159518136188" total="1.1733270058305962">
        <stand>3.91392291801488e-07 4.882300140133884e-09 0.00028820605642250664 1.174968491004022e-08 7.31369994835252e-21 1.014906280525516 0.00020275838447928233 2.8820605642248983e-05</stand>
        <channel-parameters>0.08986127804837765 0.00016794231882391285 4.1231639588450275e-05 0.10644088563215683 0.10067619445511419 0.00016138527714935606 0.47719008415021336</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="0.7180616673308433" sigma-channel="0.6507289871911359" sigma-noise="0.34422809656423803" total="1.0283743264614256">
        <stand>1.134487791648158e-06 1.0657178508692824e-08 0.0004493108103852188 2.5647437870089745e-08 6.459015737053022e-21 0.00012839180426159284 0.718061513872733 4.493108103852189e-05</stand>
        <channel-parameters>0.09188934965130248 0.0003686885021640567 9.264731606064902e-05 2.028830260617148e-08 0.14715657666083626 0.5318803852888807 0.3323441219085125</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="0.7014907865910914" sigma-channel="0.5784729524076522" sigma-noise="0.3302689828720116" total="0.9673664669538257">
        <stand>1.9714879126729227e-06 1.6530036326344506e-05 0.6980092951322349 3.9780986996178955e-05 9.249442294895536e-23 0.0003914786840042037 0.00015068199273054212 0.06980092951322348</stand>
        <channel-parameters>0.10358053793010345 0.5461954647275741 0.1599140569752023 6.719911854629532e-05 2.3217411003814402e-05 0.00012470620186201837 0.00013006033532310564</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="0.7181051055797104" sigma-channel="0.6566552085716485" sigma-noise="0.3000860077708409" total="1.0182939740879169">
        <stand>1.89754974195738e-06 2.9864231083611655e-09 0.00012534781748358494 7.187090003515692e-09 6.889616786189891e-21 0.0005441422985836545 0.7181048883666014 1.2534781748358492e-05</stand>
        <channel-parameters>0.10059155168458296 0.00011939172753763068 2.849669733571811e-05 1.70628513612684e-08 0.16010202924180406 0.5329400644685285 0.33379576918297443</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="3.0454622133787863" sigma-channel="1.4421979751852414" sigma-noise="0.2990159518136188" total="3.3829256025200185">
        <stand>3.913922918014882e-07 4.882300140134454e-09 0.0005364656819116823 1.1749684910034025e-08 1.2720392320693615e-22 3.045462094177779 0.0006598263245832178 5.3646568191168704e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004604410439458231 4.123163958845028e-05 0.1064408856321569 0.10067619445511422 0.0005251879202765311 1.431919726291752</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="2.1546260615722383" sigma-channel="1.8898925688949406" sigma-noise="0.34422809656423803" total="2.88662439011986">
        <stand>1.1344877916481583e-06 1.0657178508693167e-08 0.001347894792687471 2.5647437870092736e-08 1.2272129900400742e-20 0.00033732475063285645 2.1546256093410854 0.00013478947926874715</stand>
        <channel-parameters>0.09188934965130248 0.0010569911231516817 9.264731606064893e-05 2.028830260617148e-08 0.14715657666083623 1.5959678622362978 0.9972365156900261</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="2.1044724801290733" sigma-channel="1.650008470293658" sigma-noise="0.3302689828720116" total="2.6945147935590823">
        <stand>1.971487912672922e-06 1.653003632634451e-05 2.09402801253997 3.9780986996178955e-05 1.0213108379796567e-22 0.0011817182810294725 0.0004133131287697156 0.20940280125399705</stand>
        <channel-parameters>0.10358053793010348 1.63897109260379 0.1599140569752023 6.71991185462953e-05 2.3217411003814402e-05 0.0003420628406524333 0.0003925965380535796</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="2.1547826103791383" sigma-channel="1.8963908407881174" sigma-noise="0.3000860077708409" total="2.8860765636201053">
        <stand>1.8975497419573793e-06 2.9864231083610377e-09 0.0003762140068348478 7.187090003515051e-09 1.528633724435882e-20 0.001566198637480323 2.1547820080133886 3.762140068348477e-05</stand>
        <channel-parameters>0.10059155168458295 0.0002817931693681266 2.8496697335718096e-05 1.7062851361268397e-08 0.16010202924180403 1.5991670309867374 1.00160452663365</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="3.0450906152704333" sigma-channel="1.4420244834929397" sigma-noise="0.2990159518136188" total="3.3825171109160928">
        <stand>3.913922918014882e-07 4.882300140134346e-09 0.0007005169321763499 1.1749684910033954e-08 2.7995375826452143e-21 3.0450904678771638 0.0006340507390105324 7.005169321763547e-05</stand>
        <channel-parameters>0.0898612780483777 0.0004821340002087994 4.123163958845028e-05 0.1064408856321569 0.10067619445511422 0.0005046718758622997 1.4317449893711958</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="2.154405531647921" sigma-channel="1.8897007733700917" sigma-noise="0.34422809656423803" total="2.886334213173333">
        <stand>1.1344877916481583e-06 1.0657178508693096e-08 0.0013479136090548665 2.5647437870092134e-08 1.3563933047811348e-20 0.00036125008170881747 2.154405075479642 0.00013479136090548667</stand>
        <channel-parameters>0.09188934965130248 0.0010815283148219261 9.264731606064893e-05 2.028830260617148e-08 0.14715657666083623 1.5958045090514703 0.9971344407077818</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="2.1044724181013086" sigma-channel="1.6498174110254273" sigma-noise="0.3302689828720116" total="2.69439775261915">
        <stand>1.971487912672922e-06 1.6530036326344503e-05 2.0940279489780207 3.9780986996178955e-05 7.203842014673801e-23 0.0011780771665211528 0.000432679553480671 0.20940279489780206</stand>
        <channel-parameters>0.10358053793010348 1.6387787433932561 0.1599140569752023 6.71991185462953e-05 2.3217411003814402e-05 0.0003580907231192443 0.00039138877201149146</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="2.154548963298648" sigma-channel="1.89618724471879" sigma-noise="0.3000860077708409" total="2.885768340381008">
        <stand>1.8975497419573793e-06 2.9864231083610497e-09 0.00037612874263290915 7.187090003514616e-09 1.2487430424969176e-20 0.0015993127666156434 2.154548336556596 3.7612874263290904e-05</stand>
        <channel-parameters>0.10059155168458295 0.00031998417599050927 2.8496697335718096e-05 1.7062851361268397e-08 0.16010202924180403 1.5989936121961617 1.0014959170912865</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="6.090738625998374" sigma-channel="2.868905428650441" sigma-noise="0.2990159518136188" total="6.739222945429802">
        <stand>3.9139229180148805e-07 4.882300140134296e-09 0.0011550132341309662 1.1749684910034025e-08 2.3291984484073364e-21 6.09073837520525 0.001306764856380093 0.00011550132341309762</stand>
        <channel-parameters>0.08986127804837762 0.000931728566023254 4.123163958845028e-05 0.10644088563215678 0.10067619445511415 0.0010401178183459465 2.863752084123225</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="4.309141858131906" sigma-channel="3.7677253871317427" sigma-noise="0.34422809656423803" total="5.73436580005198">
        <stand>1.1344877916481583e-06 1.0657178508693144e-08 0.0026957990000098554 2.564743787009178e-08 1.3779233572379782e-20 0.0006866121668036934 4.309140951751448 0.00026957990000098556</stand>
        <channel-parameters>0.09188934965130248 0.002126250842138486 9.264731606064903e-05 2.028830260617148e-08 0.14715657666083626 3.1918540478801813 1.9944219938889303</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="4.208944928525015" sigma-channel="3.283378900213908" sigma-noise="0.3302689828720116" total="5.34835227100587">
        <stand>1.971487912672922e-06 1.6530036326344503e-05 4.188055993277174 3.9780986996178955e-05 3.9112578205901316e-22 0.0023616160048050166 0.000836309469894909 0.4188055993277174</stand>
        <channel-parameters>0.10358053793010344 3.2778460106023144 0.1599140569752023 6.719911854629533e-05 2.32174110038144e-05 0.0006921396225382723 0.0007845891930862023</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="4.309448397120361" sigma-channel="3.778513826236948" sigma-noise="0.3000860077708409" total="5.739212823599319">
        <stand>1.8975497419573801e-06 2.986423108361246e-09 0.0007523853523357886 7.187090003513338e-09 1.2487430424969176e-20 0.0031489543395283063 4.30944718029838 7.523853523357885e-05</stand>
        <channel-parameters>0.10059155168458295 0.0005826818420474444 2.8496697335718113e-05 1.706285136126841e-08 0.1601020292418041 3.1982473525781874 2.0031547484961187</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="6.090367027866843" sigma-channel="2.8687310053871062" sigma-noise="0.2990159518136188" total="6.738812852041219">
        <stand>3.9139229180148805e-07 4.882300140134151e-09 0.0013189519940450978 1.1749684910034885e-08 4.1840629286248416e-22 6.0903667489046365 0.0012809892708074075 0.00013189519940451076</stand>
        <channel-parameters>0.08986127804837762 0.0009534215222859627 4.123163958845028e-05 0.10644088563215678 0.10067619445511415 0.001019601773931715 2.8635773472026704</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="4.3089213282075765" sigma-channel="3.7675329825576114" sigma-noise="0.34422809656423803" total="5.7340736627467415">
        <stand>1.1344877916481583e-06 1.0657178508693188e-08 0.0026958178034748215 2.564743787009327e-08 1.2918031474106045e-20 0.0007105374978796542 4.308920417890003 0.00026958178034748213</stand>
        <channel-parameters>0.09188934965130248 0.0021507880338087295 9.264731606064903e-05 2.028830260617148e-08 0.14715657666083626 3.1916906946953545 1.9943199189066858</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="4.208944866541053" sigma-channel="3.28318687828359" sigma-noise="0.3302689828720116" total="5.348234341197395">
        <stand>1.971487912672922e-06 1.6530036326344503e-05 4.188055929758809 3.978098699617895e-05 4.1146789705119677e-22 0.0023579748902961806 0.0008556758946058642 0.41880559297588094</stand>
        <channel-parameters>0.10358053793010344 3.2776536613917804 0.1599140569752023 6.719911854629533e-05 2.32174110038144e-05 0.000708167505005083 0.0007833814270439345</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="4.309214750039876" sigma-channel="3.778309466822712" sigma-noise="0.3000860077708409" total="5.738902839489723">
        <stand>1.8975497419573801e-06 2.9864231083610307e-09 0.0007523001465997253 7.187090003515564e-09 1.3348632523242915e-20 0.003182068468663626 4.309213508841588 7.523001465997253e-05</stand>
        <channel-parameters>0.10059155168458295 0.0006208728486698273 2.8496697335718113e-05 1.706285136126841e-08 0.1601020292418041 3.1980739337876116 2.003046138953755</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="0.17535172404712598" sigma-channel="0.2127399444576922" sigma-noise="0.2990159518136188" total="0.4067149499749988">
        <stand>1.4734197083353787e-06 1.6528060950793073e-05 0.1744814540649671 3.977623308108932e-05 9.313394680529877e-23 7.222118825016041e-05 6.679933710273345e-05 0.017448145406496706</stand>
        <channel-parameters>0.08986127804837765 0.13304215956423274 0.13958155636873862 5.55790952709451e-07 5.9967735883349174e-05 5.316884704622133e-05 3.39437100399479e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="0.17965328070298806" sigma-channel="0.23418811277056867" sigma-noise="0.34422809656423803" total="0.4534449866242052">
        <stand>1.6787183763514088e-06 1.8957372570032736e-09 2.013888435040506e-05 4.562258526248211e-09 4.48542759517571e-21 0.00015564607851555108 0.17965321213158514 2.0138884350405055e-06</stand>
        <channel-parameters>0.09188934965130248 1.4156872383084785e-06 1.6480437920249493e-05 0.14757476830563868 9.359543937163894e-09 0.1330721920627377 0.08314985730142344</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="0.2539927886293863" sigma-channel="0.214146364972013" sigma-noise="0.3302689828720116" total="0.4684534164180808">
        <stand>2.455347294390537e-07 6.403826679289446e-09 0.0001496571702362488 1.5411372414749548e-08 4.8425556757894534e-21 0.2539927428112567 2.5566482738272854e-05 1.4965717023624702e-05</stand>
        <channel-parameters>0.10358053793010344 5.962553041114775e-05 6.195158221275207e-05 0.11508730621389185 0.12151366613619427 2.1159123923734913e-05 0.0843745864730457</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="0.17967229270867524" sigma-channel="0.24635451663508134" sigma-noise="0.3000860077708409" total="0.42781338536041347">
        <stand>2.332314664036064e-06 8.590315064891598e-09 9.052094256607835e-05 2.0673349116899035e-08 8.612020982737363e-21 3.2340626343681095e-05 0.17967226675214545 9.052094256607833e-06</stand>
        <channel-parameters>0.10059155168458296 7.47767424741725e-05 8.196949981311958e-05 0.1606746888010477 1.985241973981109e-09 0.13334340286124216 0.08351680416361293</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="0.17535176717948514" sigma-channel="0.21262999484548173" sigma-noise="0.2990159518136188" total="0.4066574681472877">
        <stand>1.4734197083353787e-06 1.6528060950793073e-05 0.17448150253581976 3.977623308108932e-05 6.609873282343893e-23 7.770517897324358e-05 4.102375153004802e-05 0.01744815025358198</stand>
        <channel-parameters>0.08986127804837765 0.13286628067456657 0.13958155636873862 5.55790952709451e-07 5.9967735883349174e-05 3.265280263198986e-05 3.652733113747571e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="0.1794327615014536" sigma-channel="0.23405909672037709" sigma-noise="0.34422809656423803" total="0.4532910313714962">
        <stand>1.6787183763514088e-06 1.8957372570032736e-09 2.0244687458603103e-05 4.562258526248211e-09 6.781966523905674e-21 0.00017161607514163963 0.1794326782701421 2.0244687458603088e-06</stand>
        <channel-parameters>0.09188934965130248 3.028494041910756e-05 1.6480437920249493e-05 0.14757476830563868 9.359543937163894e-09 0.13290883887790966 0.08304778923667919</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="0.25361396853642654" sigma-channel="0.21409681916718462" sigma-noise="0.3302689828720116" total="0.46822547352916927">
        <stand>2.455347294390537e-07 6.4038266792891875e-09 1.445092089941987e-05 1.541137241475108e-08 2.4947781832952632e-22 0.2536139641400911 4.4932907449228264e-05 1.44509208994216e-06</stand>
        <channel-parameters>0.10358053793010344 4.619265732802308e-05 6.195158221275207e-05 0.11508730621389185 0.12151366613619427 3.718700639054583e-05 0.08424876067666744</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="0.17943862817687023" sigma-channel="0.2462238794079453" sigma-noise="0.3000860077708409" total="0.4276400731135199">
        <stand>2.332314664036064e-06 8.590315064892632e-09 9.049129373857665e-05 2.0673349116902095e-08 6.315482054007399e-21 5.936687929460021e-05 0.17943859529535322 9.049129373857665e-06</stand>
        <channel-parameters>0.10059155168458296 6.947210215739683e-05 8.196949981311958e-05 0.1606746888010477 1.985241973981109e-09 0.1331699840706661 0.08340819322056664</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="0.7014069391693779" sigma-channel="0.5572080884321846" sigma-noise="0.2990159518136188" total="0.94438503141897">
        <stand>1.4734197083353785e-06 1.6528060950793073e-05 0.6979258889667241 3.977623308108932e-05 1.7293425923587602e-22 0.00029711073908530593 0.0002285339700519056 0.06979258889667239</stand>
        <channel-parameters>0.08986127804837765 0.5319048199224319 0.13958155636873862 5.557909527094512e-07 5.9967735883349174e-05 0.00018190132156353808 0.00013965027180607483</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="0.7182823432975599" sigma-channel="0.6510092684026865" sigma-noise="0.34422809656423803" total="1.0287057765481211">
        <stand>1.6787183763514093e-06 1.8957372570027757e-09 8.071424332288961e-05 4.5622585262452235e-09 1.1052093594512949e-20 0.0006465393090013372 0.7182820477341757 8.071424332288963e-06</stand>
        <channel-parameters>0.09188934965130248 4.8966628724432554e-05 1.6480437920249493e-05 0.1475747683056387 9.359543937163894e-09 0.5320437384737086 0.33244632710857736</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="1.0154028735145444" sigma-channel="0.3905347889523466" sigma-noise="0.3302689828720116" total="1.1369423987040683">
        <stand>2.455347294390537e-07 6.403826679288469e-09 0.00035246459148632555 1.541137241475413e-08 3.595166584141821e-21 1.0154028032382783 0.00013131556801952455 3.524645914863186e-05</stand>
        <channel-parameters>0.10358053793010345 0.0002183528120199123 6.195158221275207e-05 0.11508730621389185 0.12151366613619427 0.000108678319395156 0.3373096071976153</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="0.7183386720652137" sigma-channel="0.6569910007985601" sigma-noise="0.3000860077708409" total="1.0186752352808766">
        <stand>2.332314664036064e-06 8.590315064890806e-09 0.0003620392966702637 2.0673349116897103e-08 2.2965389287299634e-21 0.00016990188480110307 0.7183385598233936 3.620392966702636e-05</stand>
        <channel-parameters>0.10059155168458296 0.0002911500094215265 8.196949981311958e-05 0.16067468880104774 1.9852419739811094e-09 0.5331134832591046 0.33390430023988227</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="0.7014069823005792" sigma-channel="0.5570401931411769" sigma-noise="0.2990159518136188" total="0.9442860112454112">
        <stand>1.4734197083353785e-06 1.6528060950793073e-05 0.6979259374364234 3.977623308108932e-05 1.5225924141436297e-22 0.0003025947298083074 0.0002027583844792202 0.06979259374364234</stand>
        <channel-parameters>0.08986127804837765 0.5317289410327656 0.13958155636873862 5.557909527094512e-07 5.9967735883349174e-05 0.0001613852771493066 0.00014223389290361906</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="0.7180618240958069" sigma-channel="0.6508236488667836" sigma-noise="0.34422809656423803" total="1.0284343380169247">
        <stand>1.6787183763514093e-06 1.8957372570027757e-09 8.082004391314276e-05 4.562258526248285e-09 8.755554665782986e-21 0.0006625093056274257 0.718061513872733 8.082004391314274e-06</stand>
        <channel-parameters>0.09188934965130248 7.783588190523156e-05 1.6480437920249493e-05 0.1475747683056387 9.359543937163894e-09 0.5318803852888807 0.33234425904383313</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="1.015024053403653" sigma-channel="0.39042611435349983" sigma-noise="0.3302689828720116" total="1.136566751583235">
        <stand>2.455347294390537e-07 6.4038266792887276e-09 0.00018836040586099 1.5411372414748006e-08 1.018406698823796e-20 1.015024024567113 0.00015068199273047994 1.8836040586098302e-05</stand>
        <channel-parameters>0.10358053793010345 0.00020491993893676693 6.195158221275207e-05 0.11508730621389185 0.12151366613619427 0.00012470620186196693 0.3371837814012371</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="0.7181050075327675" sigma-channel="0.6567950813054775" sigma-noise="0.3000860077708409" total="1.018384108640029">
        <stand>2.332314664036064e-06 8.59031506489184e-09 0.00036200964854835667 2.0673349116897103e-08 9.186155714919854e-21 0.0001969281377520222 0.7181048883666014 3.6200964854835655e-05</stand>
        <channel-parameters>0.10059155168458296 0.00028584536910475084 8.196949981311958e-05 0.16067468880104774 1.9852419739811094e-09 0.5329400644685285 0.333795689296836</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="2.10422085678326" sigma-channel="1.6041514518117912" sigma-noise="0.2990159518136188" total="2.6627913613181486">
        <stand>1.4734197083353785e-06 1.6528060950793076e-05 2.0937777153747934 3.977623308108932e-05 1.4370889506105928e-22 0.0008968162079787886 0.0006598263245830314 0.20937777153747933</stand>
        <channel-parameters>0.0898612780483777 1.5955385808776292 0.1395815563687386 5.557909527094511e-07 5.996773588334921e-05 0.0005251879202763828 0.00042153443651571517</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="2.1546265105643223" sigma-channel="1.8899250975759856" sigma-noise="0.34422809656423803" total="2.886646022105659">
        <stand>1.6787183763514078e-06 1.89573725700383e-09 0.00024224854130264103 4.562258526247056e-09 1.3779233572379782e-20 0.0019555879236300994 2.1546256093410854 2.4224854130264116e-05</stand>
        <channel-parameters>0.09188934965130248 0.0001757691393540966 1.6480437920249503e-05 0.14757476830563876 9.359543937163894e-09 1.5959678622362978 0.9972369132609878</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="3.045829791384821" sigma-channel="1.0307693349039704" sigma-noise="0.3302689828720116" total="3.232435945368908">
        <stand>2.455347294390537e-07 6.403826679288298e-09 0.0008932729245667239 1.5411372414753985e-08 6.699231410216534e-23 3.0458296310436697 0.00041331312876952895 8.932729245667028e-05</stand>
        <channel-parameters>0.10358053793010348 0.0006416255629765147 6.195158221275204e-05 0.1150873062138919 0.12151366613619433 0.0003420628406522789 1.0118029957964676</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="2.154782351312617" sigma-channel="1.8964393274188511" sigma-noise="0.3000860077708409" total="2.8861082301551058">
        <stand>2.3323146640360636e-06 8.590315064891794e-09 0.0010860882388782098 2.0673349116898542e-08 1.2487430424969176e-20 0.0005367319073542284 2.1547820080133886 0.00010860882388782095</stand>
        <channel-parameters>0.10059155168458295 0.0008681453879478038 8.196949981311958e-05 0.16067468880104777 1.9852419739811086e-09 1.5991670309867374 1.0016042897766004</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="2.1042208999045684" sigma-channel="1.6039765114338214" sigma-noise="0.2990159518136188" total="2.662686009326974">
        <stand>1.4734197083353785e-06 1.6528060950793073e-05 2.093777763834649 3.977623308108932e-05 3.138047196468631e-23 0.0009023001987019258 0.000634050739010346 0.20937777638346483</stand>
        <channel-parameters>0.0898612780483777 1.595362701987964 0.1395815563687386 5.557909527094511e-07 5.996773588334921e-05 0.0005046718758621513 0.0004241180576133202</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="2.1544059913625535" sigma-channel="1.889733298003139" sigma-noise="0.34422809656423803" total="2.8863558504912254">
        <stand>1.6787183763514078e-06 1.8957372570033597e-09 0.00024235432040545604 4.562258526246984e-09 1.162622832669544e-20 0.001971557920256188 2.154405075479642 2.4235432040545606e-05</stand>
        <channel-parameters>0.09188934965130248 0.00020463839253489582 1.6480437920249503e-05 0.14757476830563876 9.359543937163894e-09 1.5958045090514703 0.9971348451962437</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="3.0454509712817712" sigma-channel="1.0306458217737693" sigma-noise="0.3302689828720116" total="3.2320396082765024">
        <stand>2.455347294390537e-07 6.4038266792884314e-09 0.0007292020674752228 1.541137241475334e-08 2.7246081642437735e-21 3.0454508523725043 0.0004326795534804845 7.29202067475202e-05</stand>
        <channel-parameters>0.10358053793010348 0.0006281926898934715 6.195158221275204e-05 0.1150873062138919 0.12151366613619433 0.0003580907231190899 1.0116771700000895</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="2.1545486867801356" sigma-channel="1.8962357273480508" sigma-noise="0.3000860077708409" total="2.885799991239351">
        <stand>2.3323146640360636e-06 8.590315064892002e-09 0.0010860585967776507 2.0673349116897874e-08 1.3563933047811348e-20 0.0005637581603051474 2.154548336556596 0.00010860585967776509</stand>
        <channel-parameters>0.10059155168458295 0.0008628407476310282 8.196949981311958e-05 0.16067468880104777 1.9852419739811086e-09 1.5989936121961617 1.0014956788335545</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="4.20844173441993" sigma-channel="3.195304692116008" sigma-noise="0.2990159518136188" total="5.292481879695481">
        <stand>1.473419708335378e-06 1.6528060950793073e-05 4.187555454996129 3.977623308108933e-05 2.0520831247928872e-22 0.001796374411319556 0.0013067648563797201 0.4187555454996128</stand>
        <channel-parameters>0.08986127804837762 3.1909892223104253 0.13958155636873862 5.557909527094512e-07 5.996773588334916e-05 0.0010401178183456498 0.000844360683580376</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="4.309142761504023" sigma-channel="3.767741583123596" sigma-noise="0.34422809656423803" total="5.734377120375452">
        <stand>1.6787183763514095e-06 1.895737257003333e-09 0.00048455000842318645 4.562258526246714e-09 1.0334425179284836e-20 0.003919160845573244 4.309140951751448 4.8455000842318656e-05</stand>
        <channel-parameters>0.09188934965130248 0.0003659729052985929 1.6480437920249496e-05 0.14757476830563868 9.359543937163894e-09 3.1918540478801813 1.9944227924896039</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="6.091470171007286" sigma-channel="2.0330932813613845" sigma-noise="0.3302689828720116" total="6.430284187812825">
        <stand>2.4553472943905376e-07 6.403826679288493e-09 0.0017044541686902035 1.5411372414753555e-08 1.5738068862557335e-21 6.091469872751756 0.000836309469894536 0.00017044541686901627</stand>
        <channel-parameters>0.10358053793010344 0.0012765346894116816 6.19515822127521e-05 0.11508730621389185 0.12151366613619427 0.0006921396225379635 2.023543078694747</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="4.309447870293253" sigma-channel="3.7785382361646147" sigma-noise="0.3000860077708409" total="5.739228498761213">
        <stand>2.332314664036065e-06 8.590315064892091e-09 0.0021721616465433086 2.0673349116898426e-08 1.2056829375832309e-20 0.001086976941183916 4.30944718029838 0.00021721616465433086</stand>
        <channel-parameters>0.10059155168458295 0.0017336384557372192 8.196949981311956e-05 0.1606746888010477 1.98524197398111e-09 3.1982473525781874 2.003154274081678</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="4.2084417775078435" sigma-channel="3.1951290448464884" sigma-noise="0.2990159518136188" total="5.292375869808759">
        <stand>1.473419708335378e-06 1.652806095079308e-05 4.187555503422756 3.977623308108933e-05 8.178896880578209e-23 0.001801858402041953 0.001280989270807035 0.4187555503422755</stand>
        <channel-parameters>0.08986127804837762 3.1908133434207575 0.13958155636873862 5.557909527094512e-07 5.996773588334916e-05 0.0010196017739314183 0.00084694430467769</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="4.308922242302244" sigma-channel="3.7675491720038834" sigma-noise="0.34422809656423803" total="5.734084986825569">
        <stand>1.6787183763514095e-06 1.895737257003415e-09 0.00048465571499300736 4.562258526245368e-09 1.3779233572379782e-20 0.003935130842199334 4.308920417890003 4.846557149930076e-05</stand>
        <channel-parameters>0.09188934965130248 0.00039484215847939206 1.6480437920249496e-05 0.14757476830563868 9.359543937163894e-09 3.1916906946953545 1.9943207244248595</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="6.091091350934396" sigma-channel="2.032968043782171" sigma-noise="0.3302689828720116" total="6.429885730984231">
        <stand>2.4553472943905376e-07 6.4038266792885414e-09 0.001540495815393689 1.5411372414752982e-08 6.330234905707157e-22 6.09109109408059 0.0008556758946054911 0.00015404958153936472</stand>
        <channel-parameters>0.10358053793010344 0.0012631018163282504 6.19515822127521e-05 0.11508730621389185 0.12151366613619427 0.0007081675050047742 2.023417252898368</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="4.309214205760779" sigma-channel="3.7783338688287795" sigma-noise="0.3000860077708409" total="5.738918496330906">
        <stand>2.332314664036065e-06 8.590315064891628e-09 0.0021721320247684124 2.0673349116898545e-08 1.3348632523242915e-20 0.0011140031941348353 4.309213508841588 0.00021721320247684118</stand>
        <channel-parameters>0.10059155168458295 0.001728333815420444 8.196949981311956e-05 0.1606746888010477 1.98524197398111e-09 3.1980739337876116 2.0030456631386317</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="0.1998036734767565" sigma-channel="0.21538820289189808" sigma-noise="0.2990159518136188" total="0.41919461508804257">
        <stand>2.341303326330912e-06 8.269982846944788e-06 0.08726268619041264 1.9902441446460333e-05 5.911793570441586e-21 0.1269487295416542 0.12694330769050677 0.008726268619041263</stand>
        <channel-parameters>0.08986127804837765 0.0665702903626331 0.06984104671177029 0.02208960944926744 0.12145415164987611 0.10104036361555117 0.0596610124752974</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="0.21839243600090755" sigma-channel="0.21475605534219672" sigma-noise="0.34422809656423803" total="0.46076935865223234">
        <stand>5.202319940127704e-07 1.1687230998446381e-05 0.12343645449620627 2.8126349827166467e-05 6.997354654481826e-22 0.1797396074804144 6.925072968631422e-05 0.012343645449620624</stand>
        <channel-parameters>0.09188934965130248 0.09779067237696913 0.10160199374568428 0.07379933632071593 0.07364535047476194 5.1295194179730295e-05 0.08318982912975574</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="0.1998351223836771" sigma-channel="0.23358865644737703" sigma-noise="0.3302689828720116" total="0.4511932375449604">
        <stand>2.2229509083396733e-06 8.25952046164694e-06 0.08715197924132734 1.987726279559315e-05 3.606283786521271e-21 0.1269718652045822 0.12704644408941276 0.008715197924132733</stand>
        <channel-parameters>0.10358053793010344 0.06829097199616682 0.07990384289637832 0.1389882275597022 0.02512097351884597 0.10514514186707184 0.04221563748472837</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="0.21836249796803875" sigma-channel="0.22817576955042226" sigma-noise="0.3000860077708409" total="0.4356580934501393">
        <stand>1.2251744925242e-06 1.1697122595289538e-05 0.12354083592903092 2.8150154825390335e-05 5.360576569878196e-21 0.17963076744334916 7.38399351400098e-05 0.012354083592903095</stand>
        <channel-parameters>0.10059155168458296 0.09828399070698318 0.11161491530237279 0.08027833940777022 0.080071456560847 5.480015584266428e-05 0.08349752364871205</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="0.1996202058168038" sigma-channel="0.21526530446731074" sigma-noise="0.2990159518136188" total="0.4190440517615678">
        <stand>2.341303326330912e-06 8.26998284694479e-06 0.0873447198068099 1.9902441446460326e-05 5.911793570441586e-21 0.12679143397228065 0.12675475254483745 0.00873447198068099</stand>
        <channel-parameters>0.08986127804837765 0.06647969330935934 0.06984104671177029 0.02208960944926744 0.12145415164987611 0.1008902833881913 0.05957238878752625</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="0.2181610433622432" sigma-channel="0.21465329344549322" sigma-noise="0.34422809656423803" total="0.46061183190636557">
        <stand>5.202319940127704e-07 1.1687230998446383e-05 0.12332030053459633 2.8126349827166467e-05 3.893342392011744e-21 0.17953902128282231 6.527306246137803e-05 0.012332030053459633</stand>
        <channel-parameters>0.09188934965130248 0.09764387788007224 0.10160199374568428 0.07379933632071593 0.07364535047476194 4.8348868363241846e-05 0.08309699008724346</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="0.19964291264079173" sigma-channel="0.23347679878402722" sigma-noise="0.3302689828720116" total="0.451050229115837">
        <stand>2.2229509083396733e-06 8.259520461646942e-06 0.08723402429100027 1.987726279559315e-05 3.606283786521271e-21 0.1268036628509646 0.12685523419657574 0.008723402429100028</stand>
        <channel-parameters>0.10358053793010344 0.06819109265317537 0.07990384289637832 0.1389882275597022 0.02512097351884597 0.10498689429506906 0.042152103402539304</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="0.2181014597301123" sigma-channel="0.22807115910126005" sigma-noise="0.3000860077708409" total="0.435472516251071">
        <stand>1.2251744925242e-06 1.1697122595289538e-05 0.1234247640233798 2.8150154825390335e-05 7.674987124182687e-22 0.1793940520484647 0.0001039101261831294 0.01234247640233798</stand>
        <channel-parameters>0.10059155168458296 0.09813446509333902 0.11161491530237279 0.08027833940777022 0.080071456560847 7.711668621687316e-05 0.08338749849671995</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="0.7989394099772777" sigma-channel="0.5648692761544758" sigma-noise="0.2990159518136188" total="1.0231285449038778">
        <stand>2.341303326330912e-06 8.26998284694479e-06 0.3491737961623809 1.9902441446460326e-05 9.867940709386561e-21 0.5075589748125564 0.5074903980435231 0.034917379616238094</stand>
        <channel-parameters>0.08986127804837765 0.26614526587062176 0.0698410467117703 0.022089609449267435 0.12145415164987611 0.40393633412116486 0.23851111436953285</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="0.8732226455677333" sigma-channel="0.5413952135145124" sigma-noise="0.34422809656423803" total="1.0835679712934367">
        <stand>5.202319940127704e-07 1.1687230998446383e-05 0.4935715856602709 2.8126349827166467e-05 1.7941359956671964e-21 0.7186575506252694 0.00027103641790785264 0.04935715856602708</stand>
        <channel-parameters>0.09188934965130248 0.3909424977625312 0.10160199374568431 0.07379933632071593 0.07364535047476192 0.00020076128799418854 0.3326200579552545</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="0.7990520895136048" sigma-channel="0.5628230728238491" sigma-noise="0.3302689828720116" total="1.031664506565119">
        <stand>2.2229509083396733e-06 8.25952046164694e-06 0.34873098551608933 1.9877262795593154e-05 7.535518359895193e-21 0.5076351572879024 0.5078989615183954 0.03487309855160893</stand>
        <channel-parameters>0.10358053793010345 0.27301406897018016 0.07990384289637832 0.1389882275597022 0.02512097351884597 0.4203431961102832 0.16876724881562985</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="0.873058420565623" sigma-channel="0.5488637498002773" sigma-noise="0.3000860077708409" total="1.0740270171765713">
        <stand>1.2251744925242e-06 1.1697122595289541e-05 0.493989234476484 2.815015482539033e-05 3.069994849673075e-21 0.7181679966810699 0.00034046502712471857 0.04939892344764842</stand>
        <channel-parameters>0.10059155168458296 0.3929116744074665 0.11161491530237277 0.08027833940777024 0.080071456560847 0.00025267541893197044 0.33382505686686004</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="0.7987559414363254" sigma-channel="0.564681850773417" sigma-noise="0.2990159518136188" total="1.0228818045168888">
        <stand>2.341303326330912e-06 8.269982846944788e-06 0.34925582782650927 1.9902441446460323e-05 6.817849944667079e-22 0.5074016792431831 0.5073018428978538 0.03492558278265092</stand>
        <channel-parameters>0.08986127804837765 0.26605466881734796 0.0698410467117703 0.022089609449267435 0.12145415164987611 0.403786253893805 0.23842249068176172</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="0.872991254504867" sigma-channel="0.5412321771105723" sigma-noise="0.34422809656423803" total="1.083300042668729">
        <stand>5.202319940127704e-07 1.1687230998446381e-05 0.4934554344629396 2.8126349827166467e-05 2.7989418617927304e-21 0.7184569644276776 0.0002670587506829164 0.04934554344629396</stand>
        <channel-parameters>0.09188934965130248 0.39079570326563434 0.10160199374568431 0.07379933632071593 0.07364535047476192 0.0001978149621777001 0.3325272189127422</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="0.7988598788891911" sigma-channel="0.5626373893557602" sigma-noise="0.3302689828720116" total="1.0314143391708452">
        <stand>2.2229509083396733e-06 8.259520461646942e-06 0.3488130286132212 1.9877262795593154e-05 5.238979431165229e-21 0.5074669549342847 0.5077077516255584 0.03488130286132211</stand>
        <channel-parameters>0.10358053793010345 0.27291418962718866 0.07990384289637832 0.1389882275597022 0.02512097351884597 0.4201849485382803 0.16870371473344078</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="0.8727973839024054" sigma-channel="0.5486898058650999" sigma-noise="0.3000860077708409" total="1.0737259373168764">
        <stand>1.2251744925242e-06 1.1697122595289538e-05 0.49387316533315895 2.8150154825390335e-05 1.523083007786852e-21 0.7179312812861857 0.0003705352181678382 0.04938731653331589</stand>
        <channel-parameters>0.10059155168458296 0.3927621487938223 0.11161491530237277 0.08027833940777024 0.080071456560847 0.00027499194930617933 0.333715031714868</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="2.3966347503350534" sigma-channel="1.626507126418781" sigma-noise="0.2990159518136188" total="2.9118368941689794">
        <stand>2.341303326330911e-06 8.269982846944788e-06 1.04760342848133 1.9902441446460326e-05 8.181419933600494e-21 1.5225196288682963 1.5222826389849 0.10476034284813303</stand>
        <channel-parameters>0.0898612780483777 0.7983452005585913 0.06984104671177029 0.022089609449267442 0.12145415164987605 1.211658922136135 0.7154447194208273</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="2.6194365373619757" sigma-channel="1.5493084368073329" sigma-noise="0.34422809656423803" total="3.0627271161651857">
        <stand>5.202319940127702e-07 1.1687230998446378e-05 1.4805985939886905 2.812634982716647e-05 4.372240633203698e-22 2.1557720656782156 0.0008091315864986215 0.14805985939886898</stand>
        <channel-parameters>0.09188934965130248 1.1726806987906968 0.1016019937456843 0.07379933632071592 0.07364535047476192 0.000599337538166077 0.9977673348232511</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="2.3969640463284656" sigma-channel="1.5980621214912751" sigma-noise="0.3302689828720116" total="2.899709775923073">
        <stand>2.2229509083396733e-06 8.259520461646938e-06 1.04627500797662 1.9877262795593148e-05 9.688523605579533e-21 1.5227372695100894 1.5235056746623497 0.10462750079766196</stand>
        <channel-parameters>0.10358053793010348 0.8189423275675489 0.07990384289637834 0.13898822755970214 0.025120973518845974 1.2608713407588468 0.5062382123647005</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="2.61891421595795" sigma-channel="1.5579567189591397" sigma-noise="0.3000860077708409" total="3.0620242358212013">
        <stand>1.2251744925242e-06 1.1697122595289536e-05 1.481851622499668 2.815015482539033e-05 4.516264909892542e-22 2.154267274648325 0.001051465272417276 0.1481851622499669</stand>
        <channel-parameters>0.10059155168458295 1.1785854976087553 0.11161491530237284 0.08027833940777024 0.080071456560847 0.0007803427871701205 1.0013651454485881</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="2.3964512744372026" sigma-channel="1.6263118743463412" sigma-noise="0.2990159518136188" total="2.9115768172642476">
        <stand>2.341303326330911e-06 8.26998284694479e-06 1.0476854434853407 1.9902441446460326e-05 9.79617386786375e-21 1.5223623332989222 1.5220940838392307 0.104768544348534</stand>
        <channel-parameters>0.0898612780483777 0.7982546035053176 0.06984104671177029 0.022089609449267442 0.12145415164987605 1.2115088419087747 0.7153560957330563</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="2.6192051597660475" sigma-channel="1.5491375372550553" sigma-noise="0.34422809656423803" total="3.0624427767293843">
        <stand>5.202319940127702e-07 1.1687230998446381e-05 1.480482466380941 2.812634982716646e-05 9.429910670795184e-23 2.155571479480625 0.0008051539192736854 0.14804824663809407</stand>
        <channel-parameters>0.09188934965130248 1.1725339042938 0.1016019937456843 0.07379933632071592 0.07364535047476192 0.0005963912123495887 0.997674495780739</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="2.3967718283563575" sigma-channel="1.5978659536831465" sigma-noise="0.3302689828720116" total="2.8994427747741014">
        <stand>2.2229509083396733e-06 8.259520461646938e-06 1.046357034411312 1.987726279559315e-05 1.0442075441569052e-20 1.5225690671564722 1.523314464769512 0.10463570344113116</stand>
        <channel-parameters>0.10358053793010348 0.8188424482245574 0.07990384289637834 0.13898822755970214 0.025120973518845974 1.2607130931868438 0.5061746782825116</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="2.618653192766211" sigma-channel="1.5577728973750655" sigma-noise="0.3000860077708409" total="3.061707457586505">
        <stand>1.2251744925242e-06 1.169712259528954e-05 1.4817355769292606 2.8150154825390328e-05 2.413720724653929e-22 2.1540305592534406 0.001081535463460395 0.14817355769292603</stand>
        <channel-parameters>0.10059155168458295 1.1784359719951114 0.11161491530237284 0.08027833940777024 0.080071456560847 0.0008026593175443294 1.001255120296596</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="4.793177772373625" sigma-channel="3.239890574060013" sigma-noise="0.2990159518136188" total="5.79317310538003">
        <stand>2.341303326330912e-06 8.26998284694479e-06 2.0952478925836115 1.9902441446460323e-05 9.688523605579533e-21 3.044960609951905 3.0444710003969657 0.20952478925836115</stand>
        <channel-parameters>0.08986127804837762 1.5966451025905466 0.06984104671177029 0.022089609449267435 0.12145415164987611 2.423242804158589 1.4308451269977691</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="5.238757362906602" sigma-channel="3.0841509677034953" sigma-noise="0.34422809656423803" total="6.088929206474549">
        <stand>5.202319940127703e-07 1.168723099844638e-05 2.9611390843590106 2.8126349827166463e-05 1.2646803274210263e-21 4.311443838257636 0.001616274339384775 0.296113908435901</stand>
        <channel-parameters>0.09188934965130248 2.345288000332945 0.10160199374568431 0.07379933632071595 0.07364535047476192 0.0011972019134239098 1.995488250125246</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="4.793831993208723" sigma-channel="3.178583989941056" sigma-noise="0.3302689828720116" total="5.761362595885494">
        <stand>2.222950908339673e-06 8.25952046164694e-06 2.0925910572934505 1.987726279559315e-05 1.0334425179284836e-20 3.0453904378433707 3.04691574437828 0.20925910572934506</stand>
        <channel-parameters>0.10358053793010344 1.637834715463602 0.07990384289637834 0.13898822755970217 0.02512097351884597 2.5216635577316917 1.0124446576883068</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="5.237697897143745" sigma-channel="3.098716829505182" sigma-noise="0.3000860077708409" total="6.093076141265797">
        <stand>1.2251744925242005e-06 1.1697122595289538e-05 2.963645182427765 2.8150154825390335e-05 8.494278508364e-22 4.308416191599208 0.002117965640356111 0.29636451824277643</stand>
        <channel-parameters>0.10059155168458295 2.3570962324106888 0.11161491530237279 0.08027833940777021 0.08007145656084698 0.0015718438395273446 2.00267527832118</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="4.792994271645533" sigma-channel="3.2396945369248282" sigma-noise="0.2990159518136188" total="5.792911644419106">
        <stand>2.341303326330912e-06 8.269982846944788e-06 2.0953298513497294 1.9902441446460323e-05 1.0119124654716402e-20 3.0448033143825324 3.0442824452512958 0.20953298513497293</stand>
        <channel-parameters>0.08986127804837762 1.5965545055372719 0.06984104671177029 0.022089609449267435 0.12145415164987611 2.4230927239312297 1.4307565033099983</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="5.23852603077011" sigma-channel="3.0839792712544227" sigma-noise="0.34422809656423803" total="6.088643207073908">
        <stand>5.202319940127703e-07 1.1687230998446383e-05 2.9610230363802508 2.8126349827166467e-05 2.1551077898695794e-22 4.311243252060045 0.001612296672159839 0.29610230363802503</stand>
        <channel-parameters>0.09188934965130248 2.345141205836048 0.10160199374568431 0.07379933632071595 0.07364535047476192 0.0011942555876074212 1.9953954110827337</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="4.793639750437754" sigma-channel="3.1783867456146244" sigma-noise="0.3302689828720116" total="5.76109381651809">
        <stand>2.222950908339673e-06 8.259520461646938e-06 2.092673027482412 1.987726279559315e-05 8.827321507305798e-21 3.0452222354897525 3.0467245344854432 0.20926730274824115</stand>
        <channel-parameters>0.10358053793010344 1.6377348361206108 0.07990384289637834 0.13898822755970217 0.02512097351884597 2.5215053101596894 1.0123811236061175</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="5.237436919427093" sigma-channel="3.098531993178609" sigma-noise="0.3000860077708409" total="6.092757800026947">
        <stand>1.2251744925242005e-06 1.1697122595289536e-05 2.963529216430093 2.815015482539034e-05 6.0385069000053e-22 4.308179476204324 0.0021480358313992302 0.2963529216430093</stand>
        <channel-parameters>0.10059155168458295 2.356946706797044 0.11161491530237279 0.08027833940777021 0.08007145656084698 0.0015941603699015537 2.0025652531691884</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="0.23681986873600214" sigma-channel="0.21539636757252206" sigma-noise="0.2990159518136188" total="0.4380522626703105">
        <stand>8.678836179955339e-07 8.258078103848284e-06 0.08723584355270238 1.9873791634628995e-05 7.293305269755704e-21 0.17962708357232968 0.1270101070276095 0.008723584355270233</stand>
        <channel-parameters>0.08986127804837765 0.0664812791209908 0.06974050965696835 0.02209016524022014 0.12151411938575944 0.10109353246259739 0.05969495618533735</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="0.21835671822875405" sigma-channel="0.23858567353539925" sigma-noise="0.34422809656423803" total="0.47233014140134016">
        <stand>2.1989503703641795e-06 1.1689126735703388e-05 0.12339856088822788 2.8130912085692712e-05 5.4453091005433116e-21 0.00012218147404025672 0.1797224628612714 0.012339856088822786</stand>
        <channel-parameters>0.09188934965130248 0.0978000084451345 0.10161847418360462 0.07377543198492274 0.07364534111521798 0.1331234872569174 3.997182833229713e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="0.23676647968491973" sigma-channel="0.23812764548895576" sigma-noise="0.3302689828720116" total="0.4709997266409148">
        <stand>2.4684856377787274e-06 8.265924288326231e-06 0.08720264349619632 1.98926741680079e-05 2.870673660912454e-21 0.17952917734549803 0.12707201057215103 0.008720264349619632</stand>
        <channel-parameters>0.10358053793010344 0.06834486074140163 0.07996579447859108 0.0239009213458103 0.1466346396550403 0.10516630099099557 0.04215894898831731</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="0.21837253495703626" sigma-channel="0.25075027383871995" sigma-noise="0.3000860077708409" total="0.4478994037879446">
        <stand>1.1071401715118644e-06 1.1688532280224651e-05 0.12339222170401966 2.8129481476273437e-05 6.118123239819668e-21 5.868888532888172e-05 0.17974610668728547 0.012339222170401964</stand>
        <channel-parameters>0.10059155168458296 0.0982209201295455 0.11153294580255972 0.0803963493932775 0.08007145854608895 0.13339820301708483 1.9280514900867913e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="0.2364653650208789" sigma-channel="0.2152603916330884" sigma-noise="0.2990159518136188" total="0.43779383789575255">
        <stand>8.678836179955339e-07 8.258078103848284e-06 0.08711978120181062 1.9873791634628995e-05 2.7002274122957775e-21 0.17936818186212536 0.12679577629636757 0.00871197812018106</stand>
        <channel-parameters>0.08986127804837765 0.0663771774458161 0.06974050965696835 0.02209016524022014 0.12151411938575944 0.1009229361908233 0.05960891611866373</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="0.21817193448028044" sigma-channel="0.2384381022690525" sigma-noise="0.34422809656423803" total="0.4721702066763354">
        <stand>2.1989503703641795e-06 1.1689126735703388e-05 0.12339847276593215 2.8130912085692715e-05 5.4453091005433116e-21 0.0001503917307960354 0.17949795133260343 0.012339847276593215</stand>
        <channel-parameters>0.09188934965130248 0.09766624243956433 0.10161847418360462 0.07377543198492274 0.07364534111521798 0.13295718774627288 4.920085056426316e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="0.23651637266976525" sigma-channel="0.23802462894424695" sigma-noise="0.3302689828720116" total="0.4708219616502854">
        <stand>2.4684856377787274e-06 8.265924288326231e-06 0.08731864048500071 1.9892674168007896e-05 6.315482054007399e-21 0.17926391503530795 0.126900167104025 0.008731864048500071</stand>
        <channel-parameters>0.10358053793010344 0.06824302209567976 0.07996579447859108 0.0239009213458103 0.1466346396550403 0.10502408130145963 0.04209665727412813</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="0.21820500163079062" sigma-channel="0.2506042838519918" sigma-noise="0.3000860077708409" total="0.44773601807482966">
        <stand>1.1071401715118644e-06 1.1688532280224651e-05 0.1233922610437104 2.8129481476273437e-05 3.821584311089705e-21 6.299366386189575e-05 0.17954250542153635 0.012339226104371041</stand>
        <channel-parameters>0.10059155168458296 0.09805328682614518 0.11153294580255972 0.0803963493932775 0.08007145854608895 0.13324710075688295 2.0694723846661008e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="0.9467477133998817" sigma-channel="0.5648816889240651" sigma-noise="0.2990159518136188" total="1.1422929110996938">
        <stand>8.678836179955339e-07 8.258078103848284e-06 0.34876927930342255 1.9873791634628988e-05 1.6147539342632556e-21 0.7181199817240121 0.5077189320135751 0.03487692793034226</stand>
        <channel-parameters>0.08986127804837765 0.2657689639712012 0.06974050965696835 0.02209016524022014 0.12151411938575944 0.40411823544272846 0.23865076464133902</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="0.8731496526526757" sigma-channel="0.6824962813880379" sigma-noise="0.34422809656423803" total="1.160467350898002">
        <stand>2.1989503703641803e-06 1.1689126735703388e-05 0.49359411136841924 2.8130912085692712e-05 1.1123860436035761e-21 0.000531041281294695 0.7185530841520836 0.04935941113684193</stand>
        <channel-parameters>0.09188934965130248 0.39099938477218277 0.10161847418360462 0.07377543198492274 0.07364534111521798 0.5322444997617028 0.00017373084667713753</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="0.9466906541339494" sigma-channel="0.5648323241345864" sigma-noise="0.3302689828720116" total="1.150798136103442">
        <stand>2.4684856377787283e-06 8.265924288326231e-06 0.3489845708482634 1.9892674168007896e-05 2.2965389287299634e-21 0.7177188159167069 0.508030277086415 0.034898457084826334</stand>
        <channel-parameters>0.10358053793010345 0.2732266849970237 0.07996579447859108 0.0239009213458103 0.1466346396550403 0.42045187442967835 0.16854235838198545</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="0.8732388030770779" sigma-channel="0.6885294501461723" sigma-noise="0.3000860077708409" total="1.151811800155702">
        <stand>1.1071401715118644e-06 1.1688532280224651e-05 0.49356894582608285 2.8129481476273437e-05 6.1001815294389656e-21 0.0002412127091150479 0.7186790248505184 0.04935689458260827</stand>
        <channel-parameters>0.10059155168458296 0.39263223056308144 0.11153294580255971 0.0803963493932775 0.08007145854608896 0.5333661586780366 7.924337302216128e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="0.9463932107104314" sigma-channel="0.564674319100912" sigma-noise="0.2990159518136188" total="1.1418965519563853">
        <stand>8.678836179955339e-07 8.258078103848284e-06 0.3486532197146293 1.987379163462899e-05 1.6147539342632556e-21 0.717861080013808 0.5075046012823332 0.03486532197146293</stand>
        <channel-parameters>0.08986127804837765 0.2656648622960265 0.06974050965696835 0.02209016524022014 0.12151411938575944 0.4039476391709544 0.23856472457466532</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="0.8729648688959508" sigma-channel="0.6822899633570818" sigma-noise="0.34422809656423803" total="1.1602069810549198">
        <stand>2.1989503703641803e-06 1.1689126735703388e-05 0.4935940232482207 2.8130912085692715e-05 5.7054639010635025e-21 0.0005592515380504737 0.7183285726234158 0.04935940232482206</stand>
        <channel-parameters>0.09188934965130248 0.3908656187666126 0.10161847418360462 0.07377543198492274 0.07364534111521798 0.5320782002510583 0.0001829598689091036</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="0.9464405460630345" sigma-channel="0.5646586120294359" sigma-noise="0.3302689828720116" total="1.1505071301032501">
        <stand>2.4684856377787283e-06 8.26592428832623e-06 0.3491005650765247 1.98926741680079e-05 2.2965389287299634e-21 0.717453553606517 0.507858433618289 0.03491005650765247</stand>
        <channel-parameters>0.10358053793010345 0.27312484635130185 0.07996579447859108 0.0239009213458103 0.1466346396550403 0.42030965474014237 0.16848006666779627</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="0.8730712697432433" sigma-channel="0.6883168113141628" sigma-noise="0.3000860077708409" total="1.1515576784723451">
        <stand>1.1071401715118644e-06 1.1688532280224651e-05 0.49356898516483727 2.8129481476273437e-05 3.803642600709002e-21 0.00024551748764806196 0.718475423584769 0.04935689851648373</stand>
        <channel-parameters>0.10059155168458296 0.3924645972596812 0.11153294580255971 0.0803963493932775 0.08007145854608896 0.5332150564178346 8.065758196795437e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="2.839888632154712" sigma-channel="1.6265237604901672" sigma-noise="0.2990159518136188" total="3.286328882799109">
        <stand>8.678836179955344e-07 8.258078103848284e-06 1.0461917665359861 1.9873791634628995e-05 7.427868097610975e-21 2.1541010434618317 1.5229424653094834 0.10461917665359863</stand>
        <channel-parameters>0.0898612780483777 0.7972027902384289 0.06974050965696836 0.02209016524022014 0.12151411938575944 1.2121841100564112 0.7158662538573434</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="2.619264166259806" sigma-channel="1.988535741599349" sigma-noise="0.34422809656423803" total="3.306555934917023">
        <stand>2.1989503703641808e-06 1.1689126735703388e-05 1.4807822459761109 2.8130912085692712e-05 1.1410927802127005e-20 0.0016213341006398635 2.155434740927583 0.14807822459761108</stand>
        <channel-parameters>0.09188934965130248 1.172864388310978 0.10161847418360458 0.07377543198492274 0.07364534111521796 1.596567199774464 0.0005304215622633788</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="2.8398218401211093" sigma-channel="1.5991122162267695" sigma-noise="0.3302689828720116" total="3.2757938831315143">
        <stand>2.4684856377787287e-06 8.265924288326228e-06 1.0470697185519027 1.9892674168007896e-05 6.674316261621457e-21 2.152891185439931 1.523918987791119 0.10470697185519025</stand>
        <channel-parameters>0.10358053793010348 0.8195782163453489 0.07996579447859108 0.0239009213458103 0.14663463965504034 1.261213403599499 0.5055647834317671</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="2.619548869363802" sigma-channel="1.9955727650831512" sigma-noise="0.3000860077708409" total="3.3067202106901377">
        <stand>1.1071401715118646e-06 1.1688532280224651e-05 1.4807068768209977 2.812948147627344e-05 1.0226774917000619e-20 0.0007279429058781578 2.1558334732858055 0.14807068768209974</stand>
        <channel-parameters>0.10059155168458295 1.177729058385844 0.11153294580255972 0.0803963493932775 0.08007145854608895 1.5999473737739078 0.00023914432801227693</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="2.8395341382353902" sigma-channel="1.626307731012245" sigma-noise="0.2990159518136188" total="3.285915625452577">
        <stand>8.678836179955344e-07 8.258078103848285e-06 1.0460757305181698 1.9873791634628988e-05 6.351365474768805e-21 2.153842141751628 1.5227281345782413 0.10460757305181695</stand>
        <channel-parameters>0.0898612780483777 0.7970986885632538 0.06974050965696836 0.02209016524022014 0.12151411938575944 1.212013513784637 0.7157802137906697</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="2.6190793825127408" sigma-channel="1.9883233277276606" sigma-noise="0.34422809656423803" total="3.30628181647505">
        <stand>2.1989503703641808e-06 1.1689126735703388e-05 1.4807821578738094 2.8130912085692712e-05 7.750818884463627e-21 0.001649544357395642 2.155210229398915 0.14807821578738087</stand>
        <channel-parameters>0.09188934965130248 1.172730622305408 0.10161847418360458 0.07377543198492274 0.07364534111521796 1.5964009002638193 0.0005396505844953447</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="2.8395717232748723" sigma-channel="1.5989281601563226" sigma-noise="0.3302689828720116" total="3.2754872055940663">
        <stand>2.4684856377787287e-06 8.26592428832623e-06 1.0471856892224611 1.9892674168007896e-05 6.674316261621457e-21 2.152625923129741 1.523747144322993 0.10471856892224615</stand>
        <channel-parameters>0.10358053793010348 0.8194763776996272 0.07996579447859108 0.0239009213458103 0.14663463965504034 1.2610711839099633 0.505502491717578</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="2.6193813360249876" sigma-channel="1.9953526875715313" sigma-noise="0.3000860077708409" total="3.30645467886297">
        <stand>1.1071401715118646e-06 1.168853228022465e-05 1.4807069161517625 2.8129481476273433e-05 1.0442075441569052e-20 0.0007322476844111717 2.155629872020056 0.1480706916151763</stand>
        <channel-parameters>0.10059155168458295 1.177561425082444 0.11153294580255972 0.0803963493932775 0.08007145854608895 1.5997962715137055 0.0002405585369580701</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="5.679600002365388" sigma-channel="3.239913285412073" sigma-noise="0.2990159518136188" total="6.545556112607818">
        <stand>8.678836179955337e-07 8.258078103848282e-06 2.0923254752799707 1.9873791634629002e-05 7.320217835326758e-21 4.308072636068561 3.045777765253346 0.20923254752799714</stand>
        <channel-parameters>0.08986127804837762 1.59435352963927 0.06974050965696832 0.022090165240220144 0.1215141193857594 2.424282921976936 1.4316894876813497</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="5.238435939140733" sigma-channel="3.9657714956478323" sigma-noise="0.34422809656423803" total="6.579289294949595">
        <stand>2.1989503703641795e-06 1.1689126735703386e-05 2.961564447870865 2.8130912085692705e-05 9.688523605579533e-21 0.003256773329657616 4.310757226090833 0.2961564447870865</stand>
        <channel-parameters>0.09188934965130248 2.3456618936191718 0.10161847418360458 0.07377543198492273 0.073645341115218 3.1930512497936063 0.0010654576356427404</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="5.679518633140372" sigma-channel="3.1796952043556517" sigma-noise="0.3302689828720116" total="6.517397570951024">
        <stand>2.4684856377787274e-06 8.26592428832623e-06 2.094197462199773 1.9892674168007896e-05 4.951912065073984e-21 4.3056497397247675 3.0477520538481753 0.20941974621997733</stand>
        <channel-parameters>0.10358053793010344 1.6391055133678374 0.07996579447859108 0.023900921345810296 0.14663463965504026 2.5223556973542305 1.0110984210064398</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="5.239013970840399" sigma-channel="3.9776958760826777" sigma-noise="0.3000860077708409" total="6.584784239542391">
        <stand>1.107140171511864e-06 1.1688532280224653e-05 2.9614137733208623 2.8129481476273433e-05 1.0549725703853269e-20 0.001458038201022823 4.311565145938737 0.29614137733208623</stand>
        <channel-parameters>0.10059155168458295 2.3553743001199883 0.11153294580255974 0.0803963493932775 0.08007145854608896 3.1998191964177143 0.00047899576049745057</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="5.6792455380509095" sigma-channel="3.2396963873196354" sigma-noise="0.2990159518136188" total="6.545141182810502">
        <stand>8.678836179955337e-07 8.258078103848284e-06 2.0922095188283403 1.9873791634628995e-05 5.5978136387792865e-21 4.307813734358357 3.045563434522104 0.20922095188283404</stand>
        <channel-parameters>0.08986127804837762 1.5942494279640957 0.06974050965696832 0.022090165240220144 0.1215141193857594 2.4241123257051616 1.4316034476146755</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="5.238251155428111" sigma-channel="3.9655584821849104" sigma-noise="0.34422809656423803" total="6.579013773008602">
        <stand>2.1989503703641795e-06 1.1689126735703388e-05 2.961564359828975 2.8130912085692712e-05 1.0980326752990138e-20 0.0032849835864133953 4.310532714562164 0.2961564359828976</stand>
        <channel-parameters>0.09188934965130248 2.3455281276136013 0.10161847418360458 0.07377543198492273 0.073645341115218 3.1928849502829615 0.0010746866578747064</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="5.679268486677534" sigma-channel="3.1795100809893206" sigma-noise="0.3302689828720116" total="6.5170892659168445">
        <stand>2.4684856377787274e-06 8.26592428832623e-06 2.094313353348955 1.9892674168007896e-05 8.396720458168929e-21 4.305384477414576 3.0475802103800493 0.20943133533489547</stand>
        <channel-parameters>0.10358053793010344 1.6390036747221162 0.07996579447859108 0.023900921345810296 0.14663463965504026 2.5222134776646947 1.0110361292922505</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="5.238846437486148" sigma-channel="3.9774750604774107" sigma-noise="0.3000860077708409" total="6.584517557447996">
        <stand>1.107140171511864e-06 1.1688532280224651e-05 2.9614138126246585 2.8129481476273433e-05 9.473223081011098e-21 0.0014623429795558363 4.311361544672987 0.29614138126246586</stand>
        <channel-parameters>0.10059155168458295 2.355206666816588 0.11153294580255974 0.0803963493932775 0.08007145854608896 3.199668094157513 0.0004804099694432435</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="0.24314173404599637" sigma-channel="0.21146533669923218" sigma-noise="0.2990159518136188" total="0.4395975783591375">
        <stand>1.1503598497715286e-06 6.85328170329973e-09 1.3880922996140123e-06 1.6493025480261076e-08 2.7002274122957775e-21 0.21991708583050362 0.10370331813130775 1.3880922996088772e-07</stand>
        <channel-parameters>0.08986127804837765 5.005898930155898e-05 5.787682712616938e-05 0.025417992104725607 0.14029226556396657 0.08254252360961689 0.09747446421320659</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="0.2062839553744889" sigma-channel="0.2292798915056506" sigma-noise="0.34422809656423803" total="0.4621853755345634">
        <stand>6.469488502238916e-07 9.539007307331004e-06 0.1007339266271399 2.295646047943731e-05 5.4453091005433116e-21 0.10378260921333221 0.14674277644213835 0.010073392662713992</stand>
        <channel-parameters>0.09188934965130248 0.07981641269020864 0.0829265855110007 9.750621557422374e-06 0.12020759389515018 0.1086948721864488 0.06792419882112824</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="0.19136752248330252" sigma-channel="0.23861373280813983" sigma-noise="0.3302689828720116" total="0.4501506894289342">
        <stand>2.720127519791417e-06 1.3494843639867265e-05 0.14243701313685705 3.2476528711400946e-05 1.7224041965474727e-21 0.0732494216004505 0.10375386216377319 0.014243701313685705</stand>
        <channel-parameters>0.10358053793010344 0.11157755452553504 0.13055114653667604 0.06652665050105631 0.0701094569874603 0.08586792518796403 3.672537690071784e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="0.2062636920710326" sigma-channel="0.24177400707418395" sigma-noise="0.3000860077708409" total="0.437093803689005">
        <stand>7.264841284548958e-07 9.545934422177981e-06 0.10080700025783106 2.2973131190874856e-05 3.821584311089705e-21 0.10364328079462187 0.14676208154523887 0.010080700025783105</stand>
        <channel-parameters>0.10059155168458296 0.08021772228227332 0.0910880990887851 4.817040896108833e-05 0.13073945106006804 0.10891917666535245 0.06817545037105872</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="0.24279093417638936" sigma-channel="0.21134527824462276" sigma-noise="0.2990159518136188" total="0.43934588173049405">
        <stand>1.1503598497715286e-06 6.853281703299472e-09 0.00014348675082684662 1.6493025480262608e-08 1.8928504451641497e-21 0.21961171264648519 0.10352831782206094 1.4348675082684146e-05</stand>
        <channel-parameters>0.08986127804837765 6.0198678168738006e-05 5.787682712616938e-05 0.025417992104725607 0.14029226556396657 0.08240323233699431 0.09733182198495065</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="0.20606916410251971" sigma-channel="0.22915099110988993" sigma-noise="0.34422809656423803" total="0.4620256049017137">
        <stand>6.469488502238916e-07 9.539007307331004e-06 0.1006668542400368 2.295646047943731e-05 7.741848029273275e-21 0.1036806140144939 0.1465594635466021 0.010066685424003678</stand>
        <channel-parameters>0.09188934965130248 0.07969541720813826 0.0829265855110007 9.750621557422374e-06 0.12020759389515018 0.10855908920459757 0.06784839323628275</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="0.19129073169950736" sigma-channel="0.23849556663916452" sigma-noise="0.3302689828720116" total="0.4500554192407666">
        <stand>2.720127519791417e-06 1.3494843639867265e-05 0.14248434516253475 3.2476528711400946e-05 6.315482054007399e-21 0.0731544121247526 0.10361355255959351 0.014248434516253475</stand>
        <channel-parameters>0.10358053793010344 0.111414098639021 0.13055114653667604 0.06652665050105631 0.0701094569874603 0.08575180329771731 3.572511386665678e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="0.20603408279349614" sigma-channel="0.24164676340406074" sigma-noise="0.3000860077708409" total="0.43691511028580426">
        <stand>7.264841284548958e-07 9.545934422177981e-06 0.10074003535033957 2.2973131190874856e-05 3.0680324751001856e-21 0.10348749464629378 0.14659584180788213 0.010074003535033954</stand>
        <channel-parameters>0.10059155168458296 0.08007791308453105 0.0910880990887851 4.817040896108833e-05 0.13073945106006804 0.10879580218652714 0.06808561578246748</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="0.9720406954546195" sigma-channel="0.5377090249366923" sigma-noise="0.2990159518136188" total="1.150393258219672">
        <stand>1.1503598497715288e-06 6.853281703299548e-09 0.00021870204784980835 1.6493025480262565e-08 2.9783239231966716e-21 0.879210283545987 0.4145507720613607 2.1870204784978782e-05</stand>
        <channel-parameters>0.08986127804837765 0.00021544549050703753 5.787682712616938e-05 0.025417992104725604 0.1402922655639666 0.32996115752953364 0.3896838935104424</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="0.8248136230831625" sigma-channel="0.6278523297127087" sigma-noise="0.34422809656423803" total="1.092249533400444">
        <stand>6.469488502238916e-07 9.539007307331006e-06 0.4028350971297971 2.2956460479437308e-05 5.7054639010635025e-21 0.4149774440550713 0.586696136425249 0.040283509712979705</stand>
        <channel-parameters>0.09188934965130248 0.31908415753772906 0.0829265855110007 9.750621557422374e-06 0.12020759389515018 0.4345758142730183 0.2715830869072447</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="0.7653548305474828" sigma-channel="0.5949293089396506" sigma-noise="0.3302689828720116" total="1.0241027782039698">
        <stand>2.720127519791417e-06 1.3494843639867261e-05 0.5698190511491581 3.247652871140095e-05 4.593077857459927e-21 0.29285517218825513 0.4148049842488233 0.056981905114915805</stand>
        <channel-parameters>0.10358053793010345 0.4460650342723692 0.13055114653667607 0.06652665050105629 0.0701094569874603 0.3432975179164861 0.00014540111305178888</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="0.8247103398982049" sigma-channel="0.6342537876584556" sigma-noise="0.3000860077708409" total="1.0828095972764331">
        <stand>7.264841284548958e-07 9.545934422177983e-06 0.4031275528732581 2.2973131190874863e-05 3.803642600709002e-21 0.4143394439559954 0.5867989665749203 0.0403127552873258</stand>
        <channel-parameters>0.10059155168458296 0.32066117533247984 0.09108809908878511 4.817040896108834e-05 0.13073945106006807 0.4354916449431718 0.27256704960134803</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="0.971689895569219" sigma-channel="0.5375201833813107" sigma-noise="0.2990159518136188" total="1.1500085826343218">
        <stand>1.1503598497715288e-06 6.853281703299807e-09 0.00036079732465603404 1.6493025480259504e-08 1.6147539342632556e-21 0.8789049103619684 0.414375771752114 3.6079732465601353e-05</stand>
        <channel-parameters>0.08986127804837765 0.0002255851793741512 5.787682712616938e-05 0.025417992104725604 0.1402922655639666 0.3298218662569111 0.3895412512821865</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="0.8245988325957155" sigma-channel="0.6276640663897237" sigma-noise="0.34422809656423803" total="1.0919791194978679">
        <stand>6.469488502238916e-07 9.539007307331006e-06 0.40276802633890957 2.2956460479437314e-05 3.40892497233354e-21 0.41487544885623306 0.5865128235297127 0.04027680263389096</stand>
        <channel-parameters>0.09188934965130248 0.3189631620556586 0.0829265855110007 9.750621557422374e-06 0.12020759389515018 0.43444003129116704 0.2715072813223992</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="0.765278038909192" sigma-channel="0.5947397497418659" sigma-noise="0.3302689828720116" total="1.0239352752039697">
        <stand>2.720127519791417e-06 1.3494843639867265e-05 0.5698663820484092 3.247652871140095e-05 3.4448083930949455e-21 0.2927601627125573 0.41466467464464357 0.056986638204840914</stand>
        <channel-parameters>0.10358053793010345 0.4459015783858551 0.13055114653667607 0.06652665050105629 0.0701094569874603 0.34318139602623937 0.00014440085001771226</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="0.82448073140358" sigma-channel="0.6340597907349903" sigma-noise="0.3000860077708409" total="1.082521088359263">
        <stand>7.264841284548958e-07 9.545934422177981e-06 0.40306058955942436 2.2973131190874863e-05 1.5071036719790386e-21 0.4141836578076673 0.5866327268375635 0.04030605895594243</stand>
        <channel-parameters>0.10059155168458296 0.3205213661347376 0.09108809908878511 4.817040896108834e-05 0.13073945106006807 0.4353682704643465 0.2724772150127568</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="2.915771279206292" sigma-channel="1.540891093484" sigma-noise="0.2990159518136188" total="3.311416321464521">
        <stand>1.150359849771529e-06 6.853281703300296e-09 0.0007982158496866966 1.6493025480257853e-08 8.719671245021581e-21 2.6373254774539414 1.2434773158748356 7.98215849686746e-05</stand>
        <channel-parameters>0.0898612780483777 0.0006564761603881465 5.78768271261694e-05 0.025417992104725597 0.14029226556396657 0.9897441813159785 1.168909038303071</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="2.474226073426403" sigma-channel="1.8190423457154514" sigma-noise="0.34422809656423803" total="3.0901784253329527">
        <stand>6.469488502238914e-07 9.539007307331004e-06 1.2084382137876746 2.295646047943731e-05 8.934971769590014e-21 1.2448303369663756 1.7599050963802103 0.12084382137876742</stand>
        <channel-parameters>0.09188934965130248 0.9571314771311165 0.0829265855110007 9.750621557422373e-06 0.12020759389515027 1.3035916598372033 0.8146734551368887</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="2.2959876905277907" sigma-channel="1.6993769558541445" sigma-noise="0.3302689828720116" total="2.875503280156458">
        <stand>2.7201275197914168e-06 1.3494843639867266e-05 1.70950448915303 3.247652871140095e-05 5.81311416334772e-21 0.8784705070890675 1.2442746431422904 0.17095044891530295</stand>
        <channel-parameters>0.10358053793010348 1.3380316469305933 0.13055114653667615 0.06652665050105627 0.07010945698746032 1.0297764318592115 0.0004352030761212857</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="2.4739014053400203" sigma-channel="1.8263883771970992" sigma-noise="0.3000860077708409" total="3.089649539958185">
        <stand>7.264841284548964e-07 9.54593442217798e-06 1.2093156885060254 2.2973131190874863e-05 7.858469146747844e-21 1.242862545719658 1.7602306599874036 0.1209315688506025</stand>
        <channel-parameters>0.10059155168458295 0.9618437167996969 0.09108809908878511 4.81704089610883e-05 0.130739451060068 1.3063515603506897 0.8176113142154529</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="2.9154204793113268" sigma-channel="1.5406934211938614" sigma-noise="0.2990159518136188" total="3.311015452808539">
        <stand>1.150359849771529e-06 6.8532817032999575e-09 0.0009402822678308307 1.6493025480258283e-08 6.351365474768805e-21 2.6370201042699235 1.2433023155655882 9.402822678308802e-05</stand>
        <channel-parameters>0.0898612780483777 0.0006666158492554306 5.78768271261694e-05 0.025417992104725597 0.14029226556396657 0.9896048900433555 1.1687663960748154</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="2.4740112896583826" sigma-channel="1.8188474241781794" sigma-noise="0.34422809656423803" total="3.0898917127079013">
        <stand>6.469488502238914e-07 9.539007307331004e-06 1.2083711566184459 2.2956460479437308e-05 1.0334425179284836e-20 1.2447283417675374 1.7597217834846748 0.12083711566184453</stand>
        <channel-parameters>0.09188934965130248 0.9570104816490462 0.0829265855110007 9.750621557422373e-06 0.12020759389515027 1.3034558768553528 0.8145976495520432</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="2.295910891660088" sigma-channel="1.6991778894368068" sigma-noise="0.3302689828720116" total="2.875324316219243">
        <stand>2.7201275197914168e-06 1.3494843639867265e-05 1.7095518104396712 3.247652871140096e-05 6.781966523905674e-21 0.8783754976133697 1.2441343335381103 0.1709551810439671</stand>
        <channel-parameters>0.10358053793010348 1.337868191044079 0.13055114653667615 0.06652665050105627 0.07010945698746032 1.029660309968965 0.0004342028130872152</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="2.4736718035597662" sigma-channel="1.826186287749435" sigma-noise="0.3000860077708409" total="3.0893462352657286">
        <stand>7.264841284548964e-07 9.545934422177981e-06 1.2092487387920219 2.2973131190874863e-05 1.2272129900400742e-20 1.2427067595713304 1.7600644202500475 0.12092487387920217</stand>
        <channel-parameters>0.10059155168458295 0.9617039076019551 0.09108809908878511 4.81704089610883e-05 0.130739451060068 1.3062281858718647 0.8175214796268614</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="5.831367157115383" sigma-channel="3.0678271030047433" sigma-noise="0.2990159518136188" total="6.595893919284438">
        <stand>1.1503598497715288e-06 6.853281703300357e-09 0.0016675136160936817 1.6493025480259e-08 8.181419933600494e-21 5.274498268315876 2.4868671315950466 0.00016675136160937805</stand>
        <channel-parameters>0.08986127804837762 0.0013180221652099814 5.78768271261694e-05 0.025417992104725597 0.14029226556396654 1.9794187169956456 2.3377467554920144</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="4.948344743256984" sigma-channel="3.625691669071295" sigma-noise="0.34422809656423803" total="6.144123107470769">
        <stand>6.469488502238913e-07 9.539007307331004e-06 2.416842876000101 2.2956460479437314e-05 9.042622031874231e-21 2.489609676333333 3.519718536312653 0.24168428760001004</stand>
        <channel-parameters>0.09188934965130248 1.9142024565211981 0.08292658551100067 9.750621557422378e-06 0.12020759389515016 2.6071154281834814 1.6293090074813548</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="4.591936991368236" sigma-channel="3.382234557419871" sigma-noise="0.3302689828720116" total="5.712659059942967">
        <stand>2.7201275197914168e-06 1.3494843639867265e-05 3.419032655173543 3.2476528711400946e-05 5.5978136387792865e-21 1.7568935094402862 2.48847913148249 0.3419032655173542</stand>
        <channel-parameters>0.10358053793010344 2.67598156591793 0.13055114653667604 0.06652665050105633 0.07010945698746032 2.0594948027732998 0.0008699060207254824</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="4.947687997987748" sigma-channel="3.6380646383988346" sigma-noise="0.3000860077708409" total="6.1485919079623335">
        <stand>7.264841284548955e-07 9.545934422177981e-06 2.418597879201256 2.2973131190874856e-05 8.612020982737363e-21 2.485647198365153 3.5203782001061303 0.24185978792012558</stand>
        <channel-parameters>0.10059155168458295 1.9236175290005233 0.0910880990887851 4.817040896108835e-05 0.13073945106006804 2.612641433461968 1.6351777111366095</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="5.831016357191002" sigma-channel="3.0676285378438397" sigma-noise="0.2990159518136188" total="6.595491425471036">
        <stand>1.1503598497715288e-06 6.85328170330009e-09 0.0018094826189413728 1.6493025480258138e-08 6.0284146879161544e-21 5.274192895131857 2.4866921312858006 0.0001809482618941471</stand>
        <channel-parameters>0.08986127804837762 0.0013281618540771413 5.78768271261694e-05 0.025417992104725597 0.14029226556396654 1.9792794257230228 2.3376041132637586</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="4.948129982171616" sigma-channel="3.6254960864742687" sigma-noise="0.34422809656423803" total="6.1438347288945">
        <stand>6.469488502238913e-07 9.539007307331004e-06 2.4167758648121396 2.2956460479437314e-05 1.1410927802127005e-20 2.4895076811344934 3.519535223417116 0.2416775864812139</stand>
        <channel-parameters>0.09188934965130248 1.9140814610391272 0.08292658551100067 9.750621557422378e-06 0.12020759389515016 2.6069796452016303 1.629233201896509</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="4.59186016809837" sigma-channel="3.3820345245326564" sigma-noise="0.3302689828720116" total="5.712478877820603">
        <stand>2.7201275197914168e-06 1.3494843639867261e-05 3.41907994401186 3.2476528711400946e-05 6.674316261621457e-21 1.7567984999645885 2.4883388218783113 0.341907994401186</stand>
        <channel-parameters>0.10358053793010344 2.6758181100314156 0.13055114653667604 0.06652665050105633 0.07010945698746032 2.0593786808830528 0.0008689057576915134</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="4.947458418873282" sigma-channel="3.6378617372812365" sigma-noise="0.3000860077708409" total="6.148287114157472">
        <stand>7.264841284548955e-07 9.545934422177981e-06 2.4185309753948383 2.2973131190874856e-05 1.0765026228421704e-20 2.485491412216824 3.520211960368773 0.24185309753948375</stand>
        <channel-parameters>0.10059155168458295 1.923477719802781 0.0910880990887851 4.817040896108835e-05 0.13073945106006804 2.612518058983142 1.6350878765480186</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="0.19133898368333116" sigma-channel="0.21638859935654903" sigma-noise="0.2990159518136188" total="0.415746523794804">
        <stand>2.6729724719562755e-06 1.3497972156019422e-05 0.14247018984010212 3.248405776081798e-05 3.1308284614326454e-21 0.0733355800966325 0.10359423527060249 0.014247018984010216</stand>
        <channel-parameters>0.08986127804837765 0.10865531645084724 0.1139920748700219 0.06149017328343694 0.058041533559236226 0.08245569924596666 4.8438811673128096e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="0.20628093508705678" sigma-channel="0.22943972575170837" sigma-noise="0.34422809656423803" total="0.462263338799053">
        <stand>2.0258643857739016e-07 9.54616099415701e-06 0.10080921765843193 2.297367645627981e-05 1.0002503537241834e-20 0.10386257306818415 0.14662969047410707 0.010080921765843194</stand>
        <channel-parameters>0.09188934965130248 0.07987799342858978 0.08298877550658229 0.12050406093964244 5.475983258420444e-05 0.10861110748511722 0.06792422328368633</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="0.243175316706047" sigma-channel="0.22233033201501146" sigma-noise="0.3302689828720116" total="0.4665218239657225">
        <stand>9.09936112667635e-07 7.103205792626595e-09 0.000146134090594767 1.7094489793550593e-08 6.961383627712702e-21 0.21995001898966485 0.10371211227228888 1.4613409059476512e-05</stand>
        <channel-parameters>0.10358053793010344 6.096967872115488e-05 6.871748091795262e-05 0.16044017468234684 0.029087079012032918 0.08583337248328571 0.0689011219590294</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="0.20626996324801153" sigma-channel="0.24200756636450296" sigma-noise="0.3000860077708409" total="0.4372259964547471">
        <stand>2.727185696826639e-06 9.555386789314737e-06 0.10090656577629341 2.299587914415982e-05 2.0812384041615294e-21 0.10372854380748195 0.14664150143608334 0.010090656577629338</stand>
        <channel-parameters>0.10059155168458296 0.0802836587047119 0.09117829436106518 0.13114214970696095 1.668996360095763e-05 0.10882968838559277 0.06817543477915196</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="0.1912691297089531" sigma-channel="0.2162724255160382" sigma-noise="0.2990159518136188" total="0.41565392029573717">
        <stand>2.6729724719562755e-06 1.3497972156019422e-05 0.14251757995527156 3.2484057760817975e-05 3.1308284614326454e-21 0.07324793164083256 0.10346132631633868 0.014251757995527158</stand>
        <channel-parameters>0.08986127804837765 0.10850413940302561 0.1139920748700219 0.06149017328343694 0.058041533559236226 0.08234991053358082 5.051845952587764e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="0.2060684557586033" sigma-channel="0.22931197979372095" sigma-noise="0.34422809656423803" total="0.46210515578154904">
        <stand>2.0258643857739016e-07 9.54616099415701e-06 0.100742095051976 2.2973676456279807e-05 5.409425679781906e-21 0.10375598485485972 0.1464528730819493 0.010074209505197601</stand>
        <channel-parameters>0.09188934965130248 0.07975346083310766 0.08298877550658229 0.12050406093964244 5.475983258420444e-05 0.10848013583317695 0.06784842334695607</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="0.24281630642866248" sigma-channel="0.22224360550267583" sigma-noise="0.3302689828720116" total="0.46629344827243735">
        <stand>9.09936112667635e-07 7.103205792627113e-09 4.017508487043498e-06 1.7094489793552125e-08 2.2247720872071522e-21 0.21963421934776461 0.10354017742898664 4.0175084870415735e-07</stand>
        <channel-parameters>0.10358053793010344 5.640519754540557e-05 6.871748091795262e-05 0.16044017468234684 0.029087079012032918 0.08569107717057169 0.06879837150030393</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="0.20602288187700946" sigma-channel="0.24187297566029228" sigma-noise="0.3000860077708409" total="0.4370349828921178">
        <stand>2.727185696826639e-06 9.555386789314738e-06 0.10083953451256183 2.2995879144159824e-05 8.97085519035142e-21 0.1036074797249405 0.14642615728237754 0.010083953451256183</stand>
        <channel-parameters>0.10059155168458296 0.08017070111261734 0.09117829436106518 0.13114214970696095 1.668996360095763e-05 0.10866987116527003 0.06808559904690796</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="0.7652510862918622" sigma-channel="0.570610332931952" sigma-noise="0.2990159518136188" total="1.000307910874743">
        <stand>2.6729724719562755e-06 1.3497972156019422e-05 0.5699518450970672 3.2484057760817975e-05 3.3371581308107287e-21 0.29321084770283007 0.41417757765101426 0.05699518450970671</stand>
        <channel-parameters>0.08986127804837765 0.4343945002316566 0.1139920748700219 0.06149017328343694 0.058041533559236226 0.329664113915288 0.0001968747184716185</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="0.8248050107217725" sigma-channel="0.627813125737437" sigma-noise="0.34422809656423803" total="1.0922204946915217">
        <stand>2.0258643857739013e-07 9.54616099415701e-06 0.4031361859253385 2.297367645627981e-05 1.0155008075477808e-20 0.4152904099527499 0.5862535358081916 0.04031361859253386</stand>
        <channel-parameters>0.09188934965130248 0.3193251748211359 0.08298877550658228 0.12050406093964244 5.475983258420444e-05 0.4342479724625585 0.2715831932296499</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="0.9721627112810125" sigma-channel="0.4805417413688525" sigma-noise="0.3302689828720116" total="1.1336217638394084">
        <stand>9.09936112667635e-07 7.103205792627179e-09 0.00037135979814370296 1.709448979355423e-08 4.880145223551172e-21 0.8793263764958091 0.4145905468242021 3.7135979814369535e-05</stand>
        <channel-parameters>0.10358053793010345 0.00023703199312098341 6.871748091795262e-05 0.16044017468234686 0.029087079012032915 0.3431200469640718 0.2754503621480294</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="0.8247092145613091" sigma-channel="0.6342204552788467" sigma-noise="0.3000860077708409" total="1.0827892161156205">
        <stand>2.72718569682664e-06 9.555386789314738e-06 0.4035257154119577 2.299587914415982e-05 3.73187575918619e-21 0.4147325791061156 0.5862429895137747 0.04035257154119578</stand>
        <channel-parameters>0.10059155168458296 0.32096519843070576 0.09117829436106521 0.13114214970696095 1.6689963600957635e-05 0.435079027711887 0.2725669855182418</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="0.7651812314628296" sigma-channel="0.5704341298319356" sigma-noise="0.2990159518136188" total="1.0001539645969986">
        <stand>2.6729724719562755e-06 1.3497972156019425e-05 0.5699992340844275 3.2484057760817975e-05 3.3371581308107287e-21 0.2931231992470302 0.4140446686967504 0.05699992340844277</stand>
        <channel-parameters>0.08986127804837765 0.43424332318383485 0.1139920748700219 0.06149017328343694 0.058041533559236226 0.329558325202902 0.00019895436632440684</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="0.8245925321792832" sigma-channel="0.62762640650613" sigma-noise="0.34422809656423803" total="1.0919527154295092">
        <stand>2.0258643857739013e-07 9.546160994157008e-06 0.4030690649162933 2.297367645627981e-05 3.2653912892879167e-21 0.4151838217394255 0.5860767184160339 0.04030690649162934</stand>
        <channel-parameters>0.09188934965130248 0.3192006422256538 0.08298877550658228 0.12050406093964244 5.475983258420444e-05 0.4341170008106182 0.2715073932929197</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="0.9718037009898596" sigma-channel="0.4803812442316043" sigma-noise="0.3302689828720116" total="1.1332458577530322">
        <stand>9.09936112667635e-07 7.103205792627438e-09 0.00022924659818353895 1.709448979355117e-08 4.880145223551172e-21 0.8790105768539088 0.4144186119808999 2.2924659818353122e-05</stand>
        <channel-parameters>0.10358053793010345 0.0002324675119452586 6.871748091795262e-05 0.16044017468234686 0.029087079012032915 0.34297775165135774 0.27534761168930394</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="0.8244621339739169" sigma-channel="0.6340150491924366" sigma-noise="0.3000860077708409" total="1.0824807180819223">
        <stand>2.72718569682664e-06 9.555386789314738e-06 0.40345868574346316 2.299587914415982e-05 1.062149254537608e-20 0.41461151502357424 0.586027645360069 0.040345868574346314</stand>
        <channel-parameters>0.10059155168458296 0.3208522408386112 0.09117829436106521 0.13114214970696095 1.6689963600957635e-05 0.43491921049156423 0.27247714978599785</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="2.295683395594583" sigma-channel="1.6443872129129178" sigma-noise="0.2990159518136188" total="2.8396447133821496">
        <stand>2.672972471956276e-06 1.3497972156019425e-05 1.709902929090765 3.2484057760817975e-05 8.612020982737363e-21 0.8795448946526906 1.2423998239987788 0.17099029290907652</stand>
        <channel-parameters>0.0898612780483777 1.3030323236471482 0.11399207487002194 0.06149017328343695 0.05804153355923624 0.9888865530334776 0.0005927038032676821</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="2.4742025484374635" sigma-channel="1.8187425319647283" sigma-noise="0.34422809656423803" total="3.089983111723452">
        <stand>2.0258643857739032e-07 9.54616099415701e-06 1.2093414299510414 2.2973676456279807e-05 9.150272294158448e-21 1.2457646416449255 1.7585837900324166 0.12093414299510413</stand>
        <channel-parameters>0.09188934965130248 0.9578509918679257 0.08298877550658228 0.12050406093964244 5.475983258420443e-05 1.3026129457357347 0.8146737797522194</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="2.9161291164128937" sigma-channel="1.333901130497379" sigma-noise="0.3302689828720116" total="3.2236902535108025">
        <stand>9.099361126676346e-07 7.103205792626493e-09 0.0009719517633198589 1.7094489793555093e-08 6.566665999337239e-21 2.6376633298455268 1.2435997056293042 9.71951763319725e-05</stand>
        <channel-parameters>0.10358053793010348 0.0007065314981871869 6.871748091795261e-05 0.16044017468234695 0.029087079012032915 1.0292178455795014 0.8262483359853627</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="2.4738805568913693" sigma-channel="1.8260053197347168" sigma-noise="0.3000860077708409" total="3.089406423493756">
        <stand>2.72718569682664e-06 9.555386789314738e-06 1.210510109760725 2.2995879144159824e-05 1.2379780162684959e-20 1.2440766732358055 1.7585136243876185 0.12105101097607254</stand>
        <channel-parameters>0.10059155168458295 0.9627826377000229 0.09117829436106518 0.13114214970696092 1.6689963600957635e-05 1.3050772659153382 0.8176111208224813</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="2.295613533524701" sigma-channel="1.6442038010163846" sigma-noise="0.2990159518136188" total="2.8394820256549425">
        <stand>2.672972471956276e-06 1.3497972156019422e-05 1.7099503084537186 3.248405776081797e-05 7.212567573042541e-21 0.8794572461968903 1.242266915044515 0.1709950308453719</stand>
        <channel-parameters>0.0898612780483777 1.3028811465993264 0.11399207487002194 0.06149017328343695 0.05804153355923624 0.9887807643210917 0.0005947834511203918</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="2.4739900766245335" sigma-channel="1.8185491891791745" sigma-noise="0.34422809656423803" total="3.089699181986029">
        <stand>2.0258643857739032e-07 9.546160994157008e-06 1.2092743225738538 2.2973676456279817e-05 8.719671245021581e-21 1.245658053431601 1.7584069726402596 0.12092743225738535</stand>
        <channel-parameters>0.09188934965130248 0.9577264592724436 0.08298877550658228 0.12050406093964244 5.475983258420443e-05 1.3024819740837952 0.814597979815489</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="2.915770106129869" sigma-channel="1.3337276895143442" sigma-noise="0.3302689828720116" total="3.223293728878144">
        <stand>9.099361126676346e-07 7.103205792626177e-09 0.0008298674256618668 1.709448979355466e-08 6.351365474768805e-21 2.637347530203627 1.243427770786002 8.298674256617329e-05</stand>
        <channel-parameters>0.10358053793010348 0.0007019670170115446 6.871748091795261e-05 0.16044017468234695 0.029087079012032915 1.0290755502667872 0.8261455855266375</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="2.473633483031668" sigma-channel="1.825791312780468" sigma-noise="0.3000860077708409" total="3.089082086682037">
        <stand>2.72718569682664e-06 9.555386789314737e-06 1.2104430937055373 2.299587914415982e-05 8.181419933600494e-21 1.2439556091532638 1.7582982802339122 0.12104430937055373</stand>
        <channel-parameters>0.10059155168458295 0.962669680107928 0.09117829436106518 0.13114214970696092 1.6689963600957635e-05 1.3049174486950152 0.8175212850902377</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="4.591331870111152" sigma-channel="3.275786427921046" sigma-noise="0.2990159518136188" total="5.648054143002623">
        <stand>2.672972471956274e-06 1.3497972156019422e-05 3.4198295641070806 3.2484057760817975e-05 7.750818884463627e-21 1.7590459650774808 2.484733193520426 0.3419829564107081</stand>
        <channel-parameters>0.08986127804837762 2.6059890587703847 0.1139920748700219 0.06149017328343694 0.05804153355923624 1.9777202117107637 0.0011864474304616422</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="4.9482988492686975" sigma-channel="3.625057000099164" sigma-noise="0.34422809656423803" total="6.1437116418420965">
        <stand>2.0258643857739016e-07 9.54616099415701e-06 2.4186492832056414 2.297367645627982e-05 9.688523605579533e-21 2.4914759891831886 3.5170791713687555 0.2418649283205641</stand>
        <channel-parameters>0.09188934965130248 1.9156397174381106 0.08298877550658228 0.12050406093964244 5.475983258420443e-05 2.6051604056455 1.6293096595360739</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="5.832078726331316" sigma-channel="2.646650351548421" sigma-noise="0.3302689828720116" total="6.41303188472699">
        <stand>9.099361126676351e-07 7.103205792626395e-09 0.0018728126440187725 1.709448979355423e-08 6.889616786189891e-21 5.275168759870103 2.4871134438369573 0.00018728126440185037</stand>
        <channel-parameters>0.10358053793010344 0.00141078075578665 6.871748091795261e-05 0.16044017468234684 0.029087079012032904 2.0583645435026456 1.6524452967413625</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="4.947637564964679" sigma-channel="3.6372391934159136" sigma-noise="0.3000860077708409" total="6.148062949940437">
        <stand>2.7271856968266386e-06 9.555386789314737e-06 2.420986688517319 2.2995879144159824e-05 1.0980326752990138e-20 2.4880928144303405 3.5169195766983834 0.24209866885173184</stand>
        <channel-parameters>0.10059155168458295 1.9255087966039985 0.09117829436106518 0.13114214970696092 1.6689963600957628e-05 2.6100746232205143 1.6351773237788414</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="4.591261983600268" sigma-channel="3.2756022939181966" sigma-noise="0.2990159518136188" total="5.647890538016315">
        <stand>2.672972471956274e-06 1.3497972156019425e-05 3.4198769109818863 3.2484057760817975e-05 5.5978136387792865e-21 1.7589583166216811 2.4846002845661626 0.3419876910981888</stand>
        <channel-parameters>0.08986127804837762 2.6058378817225636 0.1139920748700219 0.06149017328343694 0.05804153355923624 1.9776144229983768 0.0011885270783145135</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="4.948086400172578" sigma-channel="3.6248629995823944" sigma-noise="0.34422809656423803" total="6.1434260613910325">
        <stand>2.0258643857739016e-07 9.546160994157008e-06 2.418582221844149 2.2973676456279817e-05 9.903824130147969e-21 2.4913694009698646 3.5169023539765973 0.24185822218441488</stand>
        <channel-parameters>0.09188934965130248 1.9155151848426286 0.08298877550658228 0.12050406093964244 5.475983258420443e-05 2.6050294339935594 1.6292338595993434</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="5.831719716078612" sigma-channel="2.646475530025085" sigma-noise="0.3302689828720116" total="6.412633248437718">
        <stand>9.099361126676351e-07 7.10320579262625e-09 0.0017308257339446792 1.7094489793555093e-08 6.0284146879161544e-21 5.274852960228204 2.4869415089936546 0.00017308257339444105</stand>
        <channel-parameters>0.10358053793010344 0.001406216274610809 6.871748091795261e-05 0.16044017468234684 0.029087079012032904 2.0582222481899315 1.6523425462826373</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="4.947390513815902" sigma-channel="3.6370243235880517" sigma-noise="0.3000860077708409" total="6.147737017685983">
        <stand>2.7271856968266386e-06 9.555386789314737e-06 2.4209197184152065 2.2995879144159828e-05 7.104917310758325e-21 2.4879717503477985 3.5167042325446785 0.24209197184152062</stand>
        <channel-parameters>0.10059155168458295 1.9253958390119033 0.09117829436106518 0.13114214970696092 1.6689963600957628e-05 2.609914806000192 1.635087488046597</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="0.243165017141292" sigma-channel="0.21676492929390728" sigma-noise="0.2990159518136188" total="0.442184124061597">
        <stand>1.789500785886293e-06 1.1194810396602358e-09 5.9340882165314055e-05 2.694129631778064e-09 3.1397993166229968e-21 0.21999421906101957 0.10359423527060246 5.934088216530435e-06</stand>
        <channel-parameters>0.08986127804837765 7.090610281847971e-06 9.454158373821418e-06 0.14839924627442472 0.024111271542864698 0.08245569924596664 0.09751591199016958</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="0.20623396602181943" sigma-channel="0.2292609452883441" sigma-noise="0.34422809656423803" total="0.46215366734435037">
        <stand>2.499559656193826e-06 9.55641040696037e-06 0.10091734549531842 2.2998342570098284e-05 3.103915895861591e-21 0.10366305155657096 0.14662969047410712 0.010091734549531842</stand>
        <channel-parameters>0.09188934965130248 0.07993897914058946 0.08307787794459198 9.783752216852164e-06 0.12009808951405311 0.10861110748511726 0.06785890063623669</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="0.19136349467197095" sigma-channel="0.2386122245142321" sigma-noise="0.3302689828720116" total="0.45014817763489046">
        <stand>4.992987602841432e-07 1.3498592646275528e-05 0.1424767824470788 3.248555102521995e-05 2.3772766254431264e-21 0.07321989996906812 0.10371211227228884 0.014247678244707873</stand>
        <channel-parameters>0.10358053793010344 0.11160002036015523 0.13058741498839238 0.06641691479998749 0.0701473708608655 0.08583337248328568 1.7604203707032358e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="0.20629433488118185" sigma-channel="0.2417438925134162" sigma-noise="0.3000860077708409" total="0.43709160851181816">
        <stand>2.3722016244420837e-06 9.550811230692342e-06 0.10085829518110138 2.298486765970424e-05 4.3688064777011414e-21 0.10382438235590094 0.1466415014360834 0.010085829518110136</stand>
        <channel-parameters>0.10059155168458296 0.08022318897540752 0.09113463400066975 4.8198272480676147e-05 0.13070606789097966 0.1088296883855928 0.06820695091195565</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="0.2428052009832402" sigma-channel="0.21666053982451952" sigma-noise="0.2990159518136188" total="0.44193517011046796">
        <stand>1.789500785886293e-06 1.1194810396599769e-09 8.279802802034779e-05 2.6941296317795954e-09 3.1397993166229968e-21 0.21965908279446325 0.10346132631633866 8.279802802035747e-06</stand>
        <channel-parameters>0.08986127804837765 2.510115961482967e-05 9.454158373821418e-06 0.14839924627442472 0.024111271542864698 0.0823499105335808 0.09737321002203408</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="0.20599842530007925" sigma-channel="0.22914584643213254" sigma-noise="0.34422809656423803" total="0.4619915070945019">
        <stand>2.499559656193826e-06 9.55641040696037e-06 0.10085036679196879 2.2998342570098284e-05 7.696993753321518e-21 0.10351039618687018 0.14645287308194938 0.010085036679196878</stand>
        <channel-parameters>0.09188934965130248 0.07986386639264956 0.08307787794459198 9.783752216852164e-06 0.12009808951405311 0.10848013583317699 0.06776801847308052</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="0.19126106778870103" sigma-channel="0.23849260568308553" sigma-noise="0.3302689828720116" total="0.45004124262615636">
        <stand>4.992987602841432e-07 1.3498592646275528e-05 0.14252408815448447 3.248555102521995e-05 6.970354482903052e-21 0.07310252807233003 0.10354017742898661 0.014252408815448446</stand>
        <channel-parameters>0.10358053793010344 0.11145358217995598 0.13058741498839238 0.06641691479998749 0.0701473708608655 0.08569107717057166 1.663219305316902e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="0.20605074866257914" sigma-channel="0.24162445114870168" sigma-noise="0.3000860077708409" total="0.43691062985141693">
        <stand>2.3722016244420837e-06 9.550811230692342e-06 0.10079119967592383 2.2984867659704236e-05 1.1258423263891032e-20 0.1037103479472672 0.1464261572823776 0.01007911996759238</stand>
        <channel-parameters>0.10059155168458296 0.08015433791555766 0.09113463400066975 4.8198272480676147e-05 0.13070606789097966 0.10866987116527006 0.0681194268605551</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="0.9721203039554346" sigma-channel="0.5397590890582002" sigma-noise="0.2990159518136188" total="1.1514201227277334">
        <stand>1.789500785886293e-06 1.1194810396608915e-09 2.415347204329734e-05 2.6941296317770717e-09 3.373041551572134e-21 0.8794741718442436 0.4141775776510142 2.415347204325862e-06</stand>
        <channel-parameters>0.08986127804837765 1.9925213717652753e-05 9.454158373821418e-06 0.14839924627442466 0.024111271542864694 0.3296641139152878 0.3898495950084751</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="0.8245825386818009" sigma-channel="0.6277862245658917" sigma-noise="0.34422809656423803" total="1.092037036605379">
        <stand>2.4995596561938256e-06 9.55641040696037e-06 0.4035689131292563 2.2998342570098284e-05 3.229507868526511e-21 0.41442322317173275 0.5862535358081917 0.040356891312925615</stand>
        <channel-parameters>0.09188934965130248 0.319643247440448 0.08307787794459198 9.783752216852167e-06 0.12009808951405311 0.43424797246255853 0.27129927930021247</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="0.7653002406440884" sigma-channel="0.5949136099453701" sigma-noise="0.3302689828720116" total="1.0240528612700834">
        <stand>4.992987602841432e-07 1.3498592646275528e-05 0.5699780889123238 3.248555102521995e-05 1.4712202512176328e-21 0.29270354203116533 0.414590546824202 0.05699780889123236</stand>
        <channel-parameters>0.10358053793010345 0.44618042417032205 0.1305874149883924 0.06641691479998747 0.07014737086086549 0.3431200469640717 6.895879884733949e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="0.8248119436849097" sigma-channel="0.6340909251664419" sigma-noise="0.3000860077708409" total="1.0827916031645028">
        <stand>2.3722016244420837e-06 9.55081123069234e-06 0.40333253666825625 2.2984867659704236e-05 8.289070195884712e-21 0.41512647781065304 0.5862429895137748 0.04033325366682562</stand>
        <channel-parameters>0.10059155168458296 0.3207894793118553 0.09113463400066973 4.8198272480676147e-05 0.1307060678909796 0.4350790277118871 0.2726965175707218</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="0.971760487782269" sigma-channel="0.5395914139438991" sigma-noise="0.2990159518136188" total="1.151037740065813">
        <stand>1.789500785886293e-06 1.1194810396598565e-09 0.00011798205546343251 2.6941296317786024e-09 5.81311416334772e-21 0.8791390355776874 0.4140446686967503 1.179820554634712e-05</stand>
        <channel-parameters>0.08986127804837765 5.211698361427057e-05 9.454158373821418e-06 0.14839924627442466 0.024111271542864694 0.3295583252029019 0.38970689304033956</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="0.8243469987440613" sigma-channel="0.6276181126808481" sigma-noise="0.34422809656423803" total="1.091762543856332">
        <stand>2.4995596561938256e-06 9.55641040696037e-06 0.40350193601989265 2.2998342570098284e-05 5.5260467972564745e-21 0.4142705678020319 0.586076718416034 0.040350193601989263</stand>
        <channel-parameters>0.09188934965130248 0.3195681346925081 0.08307787794459198 9.783752216852167e-06 0.12009808951405311 0.4341170008106183 0.2712083971370563</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="0.7651978129007347" sigma-channel="0.5947217167799924" sigma-noise="0.3302689828720116" total="1.0238648418248975">
        <stand>4.992987602841432e-07 1.3498592646275528e-05 0.5700253934939292 3.248555102521995e-05 2.6194897155826145e-21 0.2925861701344273 0.41441861198089974 0.057002539349392915</stand>
        <channel-parameters>0.10358053793010345 0.4460339859901228 0.1305874149883924 0.06641691479998747 0.07014737086086549 0.34297775165135763 6.79867881934651e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="0.8245683582502226" sigma-channel="0.6339087983928974" sigma-noise="0.3000860077708409" total="1.082499401462761">
        <stand>2.3722016244420837e-06 9.550811230692342e-06 0.4032654427598445 2.298486765970424e-05 3.695992338424785e-21 0.4150124434020195 0.5860276453600692 0.04032654427598445</stand>
        <channel-parameters>0.10059155168458296 0.3207206282520054 0.09113463400066973 4.8198272480676147e-05 0.1307060678909796 0.4349192104915643 0.2726089935193212</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="2.9160010885155843" sigma-channel="1.5414557889903722" sigma-noise="0.2990159518136188" total="3.311881464828566">
        <stand>1.789500785886292e-06 1.1194810396607743e-09 6.968954479521628e-05 2.6941296317764736e-09 2.583606294821209e-21 2.638087379266175 1.2423998239987784 6.968954479516593e-06</stand>
        <channel-parameters>0.0898612780483777 9.19674110494446e-05 9.454158373821418e-06 0.14839924627442463 0.024111271542864687 0.9888865530334773 1.16940608305729</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="2.4735120702689803" sigma-channel="1.8188605185233828" sigma-noise="0.34422809656423803" total="3.0894997216497244">
        <stand>2.4995596561938252e-06 9.556410406960374e-06 1.210639755477089 2.299834257009829e-05 9.150272294158448e-21 1.2431170141454977 1.7585837900324175 0.12106397554770888</stand>
        <channel-parameters>0.09188934965130248 0.9588546295734038 0.08307787794459198 9.783752216852167e-06 0.12009808951405303 1.3026129457357354 0.8138069557374812</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="2.2957982803544055" sigma-channel="1.699324574535626" sigma-noise="0.3302689828720116" total="2.8753210872433437">
        <stand>4.99298760284143e-07 1.3498592646275533e-05 1.7099815761222097 3.2485551025219944e-05 6.781966523905674e-21 0.877993254196758 1.2435997056293036 0.17099815761222092</stand>
        <channel-parameters>0.10358053793010348 1.3383948343307668 0.13058741498839244 0.06641691479998746 0.07014737086086548 1.0292178455795007 0.00020590438588811045</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="2.4741922393892417" sigma-channel="1.8258923144848105" sigma-noise="0.3000860077708409" total="3.0895892273259387">
        <stand>2.372201624442085e-06 9.550811230692339e-06 1.209930509283181 2.2984867659704236e-05 8.396720458168929e-21 1.2452653990233256 1.758513624387619 0.12099305092831804</stand>
        <channel-parameters>0.10059155168458295 0.9622995868757162 0.09113463400066972 4.819827248067616e-05 0.13070606789097955 1.3050772659153385 0.8180020286607645</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="2.915641272340126" sigma-channel="1.541279665977283" sigma-noise="0.2990159518136188" total="3.3114826856209287">
        <stand>1.789500785886292e-06 1.1194810396607135e-09 0.00021179620546518926 2.694129631775971e-09 8.181419933600494e-21 2.637752242999619 1.2422669150445145 2.117962054651389e-05</stand>
        <channel-parameters>0.0898612780483777 0.00012415918094622457 9.454158373821418e-06 0.14839924627442463 0.024111271542864687 0.9887807643210914 1.1692633810891544</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="2.4732765370554106" sigma-channel="1.8186864602438408" sigma-noise="0.34422809656423803" total="3.0892086772970377">
        <stand>2.4995596561938252e-06 9.556410406960374e-06 1.2105727919703575 2.2998342570098284e-05 1.1087977015274355e-20 1.2429643587757964 1.75840697264026 0.12105727919703578</stand>
        <channel-parameters>0.09188934965130248 0.9587795168254646 0.08307787794459198 9.783752216852167e-06 0.12009808951405303 1.3024819740837954 0.8137160735743251</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="2.2956958453826655" sigma-channel="1.699123056448595" sigma-noise="0.3302689828720116" total="2.8751202020976026">
        <stand>4.99298760284143e-07 1.3498592646275532e-05 1.7100288710965494 3.248555102521996e-05 8.719671245021581e-21 0.8778758823000198 1.2434277707860013 0.17100288710965494</stand>
        <channel-parameters>0.10358053793010348 1.3382483961505673 0.13058741498839244 0.06641691479998746 0.07014737086086548 1.0290755502667868 0.00020493237523422998</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="2.4739486606846173" sigma-channel="1.8257025864031566" sigma-noise="0.3000860077708409" total="3.089282039853634">
        <stand>2.372201624442085e-06 9.55081123069234e-06 1.209863429001122 2.2984867659704236e-05 1.1841528851263874e-20 1.2451513646146917 1.7582982802339129 0.1209863429001122</stand>
        <channel-parameters>0.10059155168458295 0.9622307358158658 0.09113463400066972 4.819827248067616e-05 0.13070606789097955 1.3049174486950157 0.8179145046093641</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="5.8318222675998515" sigma-channel="3.0678599406216347" sigma-noise="0.2990159518136188" total="6.596311553859737">
        <stand>1.7895007858862929e-06 1.1194810396608713e-09 0.00021048114137084086 2.6941296317764017e-09 3.875409442231813e-21 5.276007190399074 2.484733193520425 2.1048114137074018e-05</stand>
        <channel-parameters>0.08986127804837762 0.00020003070704732994 9.454158373821418e-06 0.14839924627442472 0.024111271542864687 1.977720211710763 2.3387408151305116</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="4.946906362117374" sigma-channel="3.625337744564102" sigma-noise="0.34422809656423803" total="6.142755839212781">
        <stand>2.4995596561938252e-06 9.556410406960374e-06 2.4212460062422907 2.299834257009829e-05 8.827321507305798e-21 2.4861577006061446 3.517079171368756 0.24212460062422902</stand>
        <channel-parameters>0.09188934965130248 1.9176717027728376 0.08307787794459197 9.78375221685217e-06 0.12009808951405314 2.605160405645501 1.6275684703933846</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="4.591545352150101" sigma-channel="3.382127965577745" sigma-noise="0.3302689828720116" total="5.7122811465684675">
        <stand>4.992987602841433e-07 1.3498592646275533e-05 3.4199868159467295 3.248555102521995e-05 5.5978136387792865e-21 1.755927822445147 2.487113443836957 0.3419986815946729</stand>
        <channel-parameters>0.10358053793010344 2.676716449571434 0.13058741498839244 0.0664169147999875 0.07014737086086548 2.0583645435026456 0.00041132276644921756</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="4.948262677529376" sigma-channel="3.637074835214748" sigma-noise="0.3000860077708409" total="6.148468792702978">
        <stand>2.3722016244420833e-06 9.550811230692342e-06 2.4198274554267734 2.2984867659704236e-05 1.0549725703853269e-20 2.490473780842334 3.5169195766983847 0.2419827455426774</stand>
        <channel-parameters>0.10059155168458295 1.9245647482215074 0.09113463400066978 4.819827248067617e-05 0.13070606789097963 2.610074623220515 1.6359602952958288</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="5.831462451419558" sigma-channel="3.0676829585139997" sigma-noise="0.2990159518136188" total="6.595911127032595">
        <stand>1.7895007858862929e-06 1.1194810396608229e-09 0.00035249035914997024 2.694129631777263e-09 9.042622031874231e-21 5.2756720541325155 2.4846002845661617 3.524903591498696e-05</stand>
        <channel-parameters>0.08986127804837762 0.0002322224769440141 9.454158373821418e-06 0.14839924627442472 0.024111271542864687 1.9776144229983765 2.3385981131623756</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="4.946670851602683" sigma-channel="3.6251630958928414" sigma-noise="0.34422809656423803" total="6.142463102728678">
        <stand>2.4995596561938252e-06 9.55641040696037e-06 2.421179088652602 2.2998342570098284e-05 9.903824130147969e-21 2.486005045236443 3.516902353976598 0.24211790886526022</stand>
        <channel-parameters>0.09188934965130248 1.9175965900248988 0.08307787794459197 9.78375221685217e-06 0.12009808951405314 2.6050294339935602 1.627477588230228</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="4.591442892780779" sigma-channel="3.3819254690504503" sigma-noise="0.3302689828720116" total="5.7120788962449165">
        <stand>4.992987602841433e-07 1.3498592646275532e-05 3.4200340784907874 3.2485551025219944e-05 7.104917310758325e-21 1.7558104505484091 2.4869415089936537 0.3420034078490788</stand>
        <channel-parameters>0.10358053793010344 2.676570011391234 0.13058741498839244 0.0664169147999875 0.07014737086086548 2.0582222481899306 0.0004103507557954597</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="4.948019121543679" sigma-channel="3.636884344705142" sigma-noise="0.3000860077708409" total="6.148160096808074">
        <stand>2.3722016244420833e-06 9.55081123069234e-06 2.419760421141831 2.298486765970424e-05 1.0765026228421704e-20 2.4903597464337 3.51670423254468 0.24197604211418322</stand>
        <channel-parameters>0.10059155168458295 1.9244958971616575 0.09113463400066978 4.819827248067617e-05 0.13070606789097963 2.609914806000193 1.635872771244429</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="1.1249694867782928e-07" sigma-stand="1.8625556150087106e-07" bound="7.389177919476384e-10" sigma-canonical="5.815266955791839e-07" sigma-bias-instability="3.932538175764593e-07" sigma-total="4.4943883086609915e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="7.010882020211222e-07" sigma-stand="7.466873942060838e-06" bound="5.981843113153309e-05" sigma-canonical="8.0114370397409e-06" sigma-bias-instability="1.3483644966349234e-06" sigma-total="7.6199618076094e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="6.551332026210574e-07" sigma-stand="6.68978119861575e-06" bound="5.981842069226349e-05" sigma-bias-instability="1.2599817693094561e-06" sigma-total="6.838854147993032e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="7.250285616892248e-07" sigma-stand="8.03085282059975e-06" bound="3.594316292807104e-08" sigma-bias-instability="1.394407675148002e-06" sigma-total="8.183192299213782e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.773298319179196e-08" sigma-stand="2.9571123732297342e-08" bound="4.410123932650968e-11" sigma-canonical="1.0261644752251557e-07" sigma-bias-instability="6.22063814968823e-08" sigma-total="7.112344163921538e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.841310982416289e-08" sigma-stand="3.7287104258093475e-08" bound="7.359410130481174e-11" sigma-canonical="1.0261643687965515e-07" sigma-bias-instability="6.447794067900108e-08" sigma-total="7.672532562039343e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7464705296167813e-08" sigma-stand="3.524964197562303e-08" bound="6.528870677802005e-11" sigma-canonical="1.0261643762153305e-07" sigma-bias-instability="6.093047721956355e-08" sigma-total="7.252638309398414e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.025603058263854e-06" sigma-stand="1.1361127498775818e-05" bound="5.084632362393306e-08" sigma-canonical="1.2657294091855052e-05" sigma-bias-instability="1.9724861221588797e-06" sigma-total="1.1576604907254526e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="6.55168457460379e-07" sigma-stand="6.689414897305342e-06" bound="5.981842069545498e-05" sigma-canonical="3.7001276487123664e-06" sigma-bias-instability="1.2600495730057788e-06" sigma-total="6.838511702291202e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="1.1293840557857194e-07" sigma-stand="2.09165434512986e-07" bound="8.89811724496552e-10" sigma-canonical="6.066972901406757e-07" sigma-bias-instability="3.9303841872218247e-07" sigma-total="4.5933044863286597e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="7.279269565793018e-07" sigma-stand="7.762477000080601e-06" bound="8.900087879192962e-05" sigma-canonical="8.001391129884105e-06" sigma-bias-instability="1.3937458871171965e-06" sigma-total="7.920129697722838e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="6.875060083384448e-07" sigma-stand="6.565811134795541e-06" bound="9.554192502566055e-08" sigma-bias-instability="1.3163527804054622e-06" sigma-total="6.731665842255374e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="6.747018415583284e-07" sigma-stand="1.0674257031256772e-05" bound="6.668451397986398e-08" sigma-bias-instability="1.2918369242832383e-06" sigma-total="1.0773292365070133e-05"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8213172157929317e-08" sigma-stand="3.122680056178861e-08" bound="1.2127211970367826e-10" sigma-canonical="1.0705807037598815e-07" sigma-bias-instability="6.36673669728384e-08" sigma-total="7.321452267572444e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.780257033110988e-08" sigma-stand="3.828801371561073e-08" bound="7.467089086545806e-11" sigma-canonical="1.0705806431311082e-07" sigma-bias-instability="6.217230883937144e-08" sigma-total="7.515516942366038e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.781582460101979e-08" sigma-stand="3.8615492818734606e-08" bound="6.253259246371434e-11" sigma-canonical="1.070580642473687e-07" sigma-bias-instability="6.170717423132433e-08" sigma-total="7.494221269393546e-08"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="6.747018415583286e-07" sigma-stand="1.0674257031256776e-05" bound="6.668451397986398e-08" sigma-canonical="1.1537315265537217e-05" sigma-bias-instability="1.2918369242832385e-06" sigma-total="1.0773292365070135e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="6.875059692963517e-07" sigma-stand="6.565810884784105e-06" bound="9.554191832117874e-08" sigma-canonical="1.1537311305631413e-05" sigma-bias-instability="1.3163527056524162e-06" sigma-total="6.7316655797986555e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="1.1159884000260864e-07" sigma-stand="1.875110482199866e-07" bound="4.352106179271105e-10" sigma-canonical="6.806484001059069e-07" sigma-bias-instability="4.6978985524445586e-07" sigma-total="5.179934385540929e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="6.499246373086639e-07" sigma-stand="7.65275849455705e-06" bound="5.9363313090396654e-05" sigma-canonical="8.026181204111023e-06" sigma-bias-instability="1.505252651483873e-06" sigma-total="7.826423203162163e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="6.955175621419518e-07" sigma-stand="4.501317761995784e-06" bound="5.936329527155027e-05" sigma-bias-instability="1.6108477688172205e-06" sigma-total="4.831194138927769e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="7.191952747414342e-07" sigma-stand="8.319497505162012e-06" bound="2.33196010621674e-08" sigma-bias-instability="1.665686338669304e-06" sigma-total="8.515033268310636e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.760451068960515e-08" sigma-stand="2.9799088856843156e-08" bound="5.851888444600327e-11" sigma-canonical="1.2010750599913106e-07" sigma-bias-instability="7.375717767086284e-08" sigma-total="8.14740802420603e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7326336376031956e-08" sigma-stand="3.4519719541642015e-08" bound="5.850692362184145e-11" sigma-canonical="1.2010749753120904e-07" sigma-bias-instability="7.339699963889852e-08" sigma-total="8.293933038939665e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.825248307489592e-08" sigma-stand="3.7454992342341386e-08" bound="6.36371755799044e-11" sigma-canonical="1.2010749689756093e-07" sigma-bias-instability="7.698413221726583e-08" sigma-total="8.753619938636633e-08"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.0167244106626233e-06" sigma-stand="1.1760684959611006e-05" bound="3.2966123563972716e-08" sigma-canonical="1.2673017449697127e-05" sigma-bias-instability="2.3547762624543806e-06" sigma-total="1.2037126338652281e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="6.955010276748151e-07" sigma-stand="4.501715924713174e-06" bound="5.936329526977716e-05" sigma-canonical="3.7295239700234064e-06" sigma-bias-instability="1.610809474301676e-06" sigma-total="4.831549969607367e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="1.1167566443642946e-07" sigma-stand="2.0917227602615364e-07" bound="1.3063728895815642e-09" sigma-canonical="6.365125951803078e-07" sigma-bias-instability="4.4337211325947676e-07" sigma-total="5.02795511019593e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="7.196877054017035e-07" sigma-stand="7.763076429590203e-06" bound="8.878476820039649e-05" sigma-canonical="7.998648856783018e-06" sigma-bias-instability="1.5720138111418102e-06" sigma-total="7.95327187183903e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="6.799276772648318e-07" sigma-stand="6.560372521072968e-06" bound="4.254545729831024e-08" sigma-bias-instability="1.4851659867696438e-06" sigma-total="6.760658789631191e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="6.671558761261656e-07" sigma-stand="1.0674453530642339e-05" bound="8.789204556921965e-08" sigma-bias-instability="1.4572685458211082e-06" sigma-total="1.079410425906346e-05"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8009534451529115e-08" sigma-stand="3.123223964096921e-08" bound="6.331804653667986e-11" sigma-canonical="1.1231929102685339e-07" sigma-bias-instability="7.182080352280698e-08" sigma-total="8.036183138040961e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.760352345261445e-08" sigma-stand="3.828776740034334e-08" bound="1.0347073298982429e-10" sigma-canonical="1.1231928531567219e-07" sigma-bias-instability="7.013428367675916e-08" sigma-total="8.182087091507683e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.761662950795777e-08" sigma-stand="3.861577426072195e-08" bound="9.383444747421147e-11" sigma-canonical="1.1231928532542906e-07" sigma-bias-instability="6.960958250647645e-08" sigma-total="8.152924403980228e-08"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="6.671558761261657e-07" sigma-stand="1.067445353064234e-05" bound="8.789204556921965e-08" sigma-canonical="1.1535414413908453e-05" sigma-bias-instability="1.4572685458211086e-06" sigma-total="1.0794104259063461e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="6.799275886081314e-07" sigma-stand="6.5603715929578505e-06" bound="4.2545452086537055e-08" sigma-canonical="1.1535412639693293e-05" sigma-bias-instability="1.4851657931168186e-06" sigma-total="6.760657837554205e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9564488287671047e-05" current="1e-10" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333321816040435" current="1e-05" limiting-channel="G3" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.3941318815453875" current="4.84813681109536e-06" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.004825549571068741" current="1.454441043328608e-05" limiting-channel="G1" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088768436892837" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.003333317331565834" current="1e-06" limiting-channel="G3" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
