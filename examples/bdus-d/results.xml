<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="ed1bbedab80432977f81c0e13d6bb8e6839791ef094c8262c054ea4e9f20da4b">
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.539230920810948" noise-sigma="4.474242306928127" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.4780113337387795" quantisation-floor="7.019006644447716e-173" adequacy-chi2="49.76840382325527" adequacy-dof="105" adequacy-p="0.9999990507390265" adequate="true">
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
      <coefficients>-1.2349037473793227 -0.0382359558324383 0.0659964535132373 -0.1272716671408874 141421.4324390858 -141337.90685396353 60.06939762861545 7.3289074385794235 -14.376046928131226 -0.3885782148606766 7.127266279439959 0.004684624404031398 0.04644733843684653 12.684511594001574 -38.20181435612707 0.34369024966458156 38.92779886376367 -1.0791539869989504 0.00606774426943477 -13.006402548791986 0.15195802810353176 0.3490097849198549 -0.0015485709859351872</coefficients>
      <covariance>
        <row>0.008075049623420616 0.00047872243186016726 0.00013584809647452107 0.00026232052944486124 3.101188466925468e-05 7.907686611060053e-05 1.8304582518867845e-05 -0.0031788221821083653 0.00012318843911253863 0.0038142243090036635 -0.0030978652345437013 -0.00011100137260841728 -0.0037393669604262065 -1.4230690209862589e-05 3.2658450239225146e-05 4.5997792008479044e-05 3.0100430657802554e-05 -5.663507634473816e-05 -2.0039137019431245e-05 -1.3120401883039349e-05 1.3728569915282396e-06 4.6029029926250906e-05 -4.566676790594499e-06</row>
        <row>0.00047872243186016726 0.00020918662591313782 1.6055709495114037e-06 -1.7498228196330593e-05 1.2890123531840368e-05 -1.9932734651645584e-06 1.2931602341381076e-06 -0.00014016833579921166 8.779330410200556e-05 0.0007621026168451769 0.00011745869236376479 -0.000664897677907688 -0.00010115444677742685 -1.4942645212906341e-06 3.0647925419671577e-06 3.962865892284363e-06 2.1527731135877927e-06 -5.0784795456941e-06 -1.9476963436607085e-06 -1.2499046916290042e-06 4.879660446639299e-07 3.916021828433743e-06 -3.1084879192194636e-07</row>
        <row>0.00013584809647452107 1.6055709495114037e-06 0.00019846954362858805 -2.1706264209137327e-07 -1.985862137746781e-06 8.436018784506587e-06 -1.0687688115563358e-06 -3.820286206360382e-05 0.0013185098690280679 -0.00017269631413210327 2.335367292181839e-05 0.0005771050872937712 7.979399424146866e-05 -6.329004615910557e-07 1.0438860985273615e-06 2.1576139933812133e-06 1.3216219671369575e-06 -2.5172522155675464e-06 -1.0109697680339135e-06 -1.0150661268951567e-06 -7.243866949774739e-08 1.7479260550457463e-06 -2.073586577507229e-07</row>
        <row>0.00026232052944486124 -1.7498228196330593e-05 -2.1706264209137327e-07 0.00024017767573388985 1.8015251123610383e-06 1.951848788863685e-06 1.614327200311361e-06 -0.00014031443136968135 -0.0001961809583577272 0.0015581428293504097 -8.693461514666976e-05 0.0008073738083965877 -1.4446547171000162e-05 -4.513247047468071e-07 1.1637069466493869e-06 1.6037699921195466e-06 1.3141320966269092e-06 -2.351502012795788e-06 -9.55728060097996e-07 -5.003413760254333e-07 -7.475936542687864e-07 2.0151691316547333e-06 -7.150958837261559e-07</row>
        <row>3.101188466925468e-05 1.2890123531840368e-05 -1.985862137746781e-06 1.8015251123610383e-06 2.0965099197210453 -0.2257570991302708 0.18970808714850176 7.526604635803805e-05 -0.0002061282010568772 0.00010248825430723434 0.00012629647854502606 -0.0001599929534310949 3.016528423179818e-05 -0.27356058862497323 0.4504071862308155 0.6729177106660068 0.36894235944080134 -0.8007986056603601 -0.3491550871901877 -0.19542329328864605 0.036992956689817044 0.6459173115615977 -0.04500269874175116</row>
        <row>7.907686611060053e-05 -1.9932734651645584e-06 8.436018784506587e-06 1.951848788863685e-06 -0.2257570991302708 2.094394375853069 0.2504774903886546 -0.00014538957298898859 0.0002320106696111449 0.00011352829023295198 -6.171215455479665e-05 -0.0001543415287265015 3.757371947967787e-05 -0.19592933377168348 0.342802765342407 0.6255264537270497 0.419642625512802 -0.7631252335487672 -0.26186198800870786 -0.27857352282030656 0.012983156522489133 0.5214970738354106 -0.06213969590446662</row>
        <row>1.8304582518867845e-05 1.2931602341381076e-06 -1.0687688115563358e-06 1.6143272003113608e-06 0.18970808714850176 0.2504774903886546 2.67698100865897 -1.0838718487492666e-05 -5.288840425465546e-06 0.00025987299503011795 9.872479296400992e-06 -0.00025188083165465975 1.2950941841273225e-05 -0.04682136548365021 0.15800611474573664 0.10511676021913725 0.17488088801690158 -0.28192925600801255 -0.07385956482432382 -0.062214486541560844 -0.12646969350863196 0.2250815084175337 -0.15318446709656913</row>
        <row>-0.0031788221821083653 -0.00014016833579921166 -3.820286206360382e-05 -0.00014031443136968135 7.526604635803805e-05 -0.00014538957298898859 -1.0838718487492666e-05 0.05891529712622418 0.009681628179293394 -0.03478114571139065 -0.013240696675881378 0.018298515280695593 -0.00611888196376897 1.7769302565085886e-05 -4.025145436255017e-05 -2.70224700883012e-05 -1.282676592468752e-05 4.534915492918218e-05 8.187014761294697e-06 1.3749274438805958e-05 -1.2688010843974843e-05 -2.337345086959835e-05 2.7683359018323555e-06</row>
        <row>0.00012318843911253863 8.779330410200556e-05 0.0013185098690280679 -0.0001961809583577272 -0.0002061282010568772 0.0002320106696111449 -5.288840425465546e-06 0.009681628179293394 0.42060540348813436 0.11443782621779605 0.01807972166742976 -0.10967293876716272 -0.029999765740792286 -4.773599910548576e-06 2.7110131550429566e-05 5.436668233401311e-05 -4.530447179460763e-05 -5.8490553675521085e-05 -4.417442678553605e-05 -3.3442998868579513e-06 3.553798090028679e-06 3.951444652100454e-05 1.5027188728151516e-08</row>
        <row>0.0038142243090036635 0.0007621026168451769 -0.00017269631413210327 0.0015581428293504097 0.00010248825430723434 0.00011352829023295198 0.00025987299503011795 -0.03478114571139065 0.11443782621779605 0.6554537824650002 0.004983763406257704 -0.0705891404230927 -0.10972121623506342 -3.322295119186039e-05 8.078793181494829e-05 0.00018847022769088084 4.478460156490748e-05 -0.00026176579731206344 -8.752891115918913e-05 -2.8576720083534547e-05 7.0552348551364084e-06 0.00014456148141804042 -1.1354552375297583e-05</row>
        <row>-0.0030978652345437013 0.00011745869236376479 2.335367292181839e-05 -8.693461514666976e-05 0.00012629647854502606 -6.171215455479665e-05 9.872479296400992e-06 -0.013240696675881378 0.01807972166742976 0.004983763406257704 0.11159362274378137 -0.020510039560073925 -0.020953397983047455 -9.434928228847982e-06 2.5774440905050287e-05 1.7747728587577e-05 2.1045342409365722e-05 -2.927317509993185e-05 -5.661782111028629e-06 -3.099276731377094e-05 7.173901764446432e-06 1.6566969826789098e-05 -2.3933585846562417e-06</row>
        <row>-0.00011100137260841728 -0.000664897677907688 0.0005771050872937712 0.0008073738083965877 -0.0001599929534310949 -0.0001543415287265015 -0.00025188083165465975 0.018298515280695593 -0.10967293876716272 -0.0705891404230927 -0.020510039560073922 0.6361959438704057 -0.005240939372666923 4.4888880337195944e-05 -0.00010651657680775726 -0.0002552853393182181 -7.757633532270121e-05 0.00031468098937996637 0.00015802247058301888 4.304231458285918e-05 -8.486042572557721e-05 -0.00023316966934573154 9.819888044545056e-06</row>
        <row>-0.0037393669604262065 -0.00010115444677742685 7.979399424146866e-05 -1.444654717100016e-05 3.016528423179818e-05 3.757371947967787e-05 1.2950941841273225e-05 -0.00611888196376897 -0.029999765740792286 -0.10972121623506342 -0.020953397983047455 -0.005240939372666923 0.16454598462052208 -9.264873505647229e-06 1.792870938990738e-05 6.2285593737748495e-06 2.0290407738366034e-05 -3.5085783627849554e-06 1.392388642897892e-05 -5.082679003196646e-06 8.434034268333904e-07 -1.0892984580917349e-05 -3.755801499440469e-06</row>
        <row>-1.4230690209862589e-05 -1.4942645212906341e-06 -6.329004615910557e-07 -4.513247047468071e-07 -0.27356058862497323 -0.19592933377168348 -0.04682136548365021 1.7769302565085886e-05 -4.773599910548576e-06 -3.322295119186039e-05 -9.434928228847982e-06 4.4888880337195944e-05 -9.264873505647229e-06 0.08322094194796444 -0.11279427485559708 -0.19669310685712416 -0.10561554716274905 0.21431246297261997 0.1020421697996645 0.048722778981852795 0.004851944852953154 -0.17565436641021587 0.011126970421310368</row>
        <row>3.2658450239225146e-05 3.0647925419671577e-06 1.0438860985273615e-06 1.1637069466493869e-06 0.4504071862308155 0.342802765342407 0.15800611474573664 -4.025145436255017e-05 2.7110131550429566e-05 8.078793181494829e-05 2.5774440905050287e-05 -0.00010651657680775726 1.792870938990738e-05 -0.11279427485559708 0.6527186746022372 0.9576761701262163 0.37004040018619283 -0.9333949048839796 -0.7375884920549423 -0.12395776777612169 -0.10348071922391074 0.5485066760259073 -0.039526002219335894</row>
        <row>4.5997792008479044e-05 3.962865892284363e-06 2.1576139933812133e-06 1.6037699921195464e-06 0.6729177106660068 0.6255264537270496 0.10511676021913723 -2.7022470088301198e-05 5.436668233401311e-05 0.00018847022769088084 1.7747728587577e-05 -0.0002552853393182181 6.228559373774849e-06 -0.19669310685712416 0.9576761701262163 9.661837309176597 1.148330835147855 -6.666083500245662 -8.093325094548792 -0.19675625846231673 -3.6059602485559976 5.084439374293676 -0.13124276097228701</row>
        <row>3.0100430657802554e-05 2.1527731135877927e-06 1.3216219671369575e-06 1.3141320966269092e-06 0.36894235944080134 0.419642625512802 0.17488088801690158 -1.282676592468752e-05 -4.530447179460763e-05 4.478460156490748e-05 2.1045342409365722e-05 -7.757633532270121e-05 2.0290407738366034e-05 -0.10561554716274905 0.37004040018619283 1.148330835147855 0.6141506676251642 -0.898218263580877 -0.902210593285639 -0.1051295386703281 -0.33860455248485766 0.7054481480993223 -0.04423731539794609</row>
        <row>-5.663507634473816e-05 -5.0784795456941e-06 -2.5172522155675464e-06 -2.351502012795788e-06 -0.8007986056603601 -0.763125233548767 -0.28192925600801255 4.534915492918218e-05 -5.8490553675521085e-05 -0.00026176579731206344 -2.927317509993185e-05 0.00031468098937996637 -3.508578362784955e-06 0.21431246297261997 -0.9333949048839796 -6.666083500245662 -0.898218263580877 5.76741176297758 5.669786636857252 0.231066318567339 2.3279359060449165 -3.8400777961259025 0.12421622371772556</row>
        <row>-2.0039137019431245e-05 -1.9476963436607085e-06 -1.0109697680339135e-06 -9.55728060097996e-07 -0.3491550871901877 -0.26186198800870786 -0.07385956482432379 8.187014761294697e-06 -4.417442678553606e-05 -8.752891115918913e-05 -5.661782111028628e-06 0.00015802247058301888 1.3923886428978922e-05 0.1020421697996645 -0.7375884920549423 -8.093325094548792 -0.902210593285639 5.669786636857252 7.364425173263397 0.10575833052131454 3.0767765894293495 -4.159245477764386 0.0719900186152877</row>
        <row>-1.3120401883039349e-05 -1.2499046916290042e-06 -1.0150661268951567e-06 -5.003413760254333e-07 -0.19542329328864605 -0.27857352282030656 -0.062214486541560844 1.3749274438805958e-05 -3.3442998868579513e-06 -2.8576720083534547e-05 -3.099276731377094e-05 4.304231458285918e-05 -5.082679003196646e-06 0.048722778981852795 -0.12395776777612169 -0.19675625846231673 -0.1051295386703281 0.231066318567339 0.10575833052131454 0.11207642873461471 -0.0032956761859729384 -0.1687851200151676 0.015463680719373363</row>
        <row>1.3728569915282396e-06 4.879660446639299e-07 -7.243866949774738e-08 -7.475936542687864e-07 0.036992956689817044 0.012983156522489136 -0.12646969350863196 -1.2688010843974845e-05 3.5537980900286782e-06 7.055234855136406e-06 7.173901764446433e-06 -8.486042572557721e-05 8.434034268333906e-07 0.004851944852953155 -0.10348071922391072 -3.6059602485559976 -0.33860455248485766 2.3279359060449165 3.0767765894293495 -0.0032956761859729384 2.0182728678333697 -1.9744577875616471 0.034806275287600316</row>
        <row>4.6029029926250906e-05 3.916021828433743e-06 1.7479260550457463e-06 2.0151691316547333e-06 0.6459173115615977 0.5214970738354106 0.2250815084175337 -2.337345086959835e-05 3.951444652100454e-05 0.00014456148141804042 1.6566969826789098e-05 -0.00023316966934573154 -1.089298458091735e-05 -0.17565436641021587 0.5485066760259073 5.084439374293676 0.7054481480993223 -3.8400777961259025 -4.159245477764386 -0.1687851200151676 -1.9744577875616471 3.3887764736037287 -0.11038492353308582</row>
        <row>-4.566676790594499e-06 -3.1084879192194636e-07 -2.073586577507229e-07 -7.150958837261559e-07 -0.04500269874175116 -0.06213969590446662 -0.15318446709656913 2.7683359018323555e-06 1.5027188728151463e-08 -1.1354552375297583e-05 -2.3933585846562417e-06 9.819888044545056e-06 -3.755801499440469e-06 0.011126970421310368 -0.039526002219335894 -0.13124276097228701 -0.04423731539794609 0.12421622371772556 0.0719900186152877 0.015463680719373363 0.034806275287600316 -0.11038492353308582 0.09543503195696579</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="14.542810717693815" rms-held-out="15.459991944320299" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="13.7114789180843" rms-held-out="17.46799881300849" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.538303300165033" rms-held-out="4.558546639277422" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.5877550570208943" rms="4.227180621531761" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.8494092094121619" rms="4.894412222630436" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.14217475010088076" rms="4.249375090476981" flagged="false"/>
        <position-residual position="S04" samples="200" mean="1.0250104598143839" rms="4.710684286038375" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9575625002836201" rms="4.279547399194151" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.6097968865607939" rms="4.399002982819997" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.38763268931717576" rms="4.5978510308433505" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.2003982792023633" rms="4.4189291089931775" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.11567309473812415" rms="4.364089855267225" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.9349887044522589" rms="4.247187761031211" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.6894196627733651" rms="4.600782484688723" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.08508148648051339" rms="4.451181175748941" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.27461217337249266" rms="4.376001239232499" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.5297961472812247" rms="4.768590877573167" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.2791342524234022" rms="4.66719304624053" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.6897259563020999" rms="4.1486530217405315" flagged="false"/>
        <position-residual position="S17" samples="200" mean="-0.034828093855947095" rms="4.510965860669047" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.29825550486993" rms="4.886978242859815" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.11391840499356132" rms="4.600407851810129" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.3776541833133633" rms="4.605325469733283" flagged="false"/>
        <position-residual position="S21" samples="200" mean="0.7308890666688592" rms="4.281424859527033" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.17693702473410555" rms="4.449503535308376" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.020364438326301304" rms="4.5550400338908466" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.5775383462443209" rms="4.4643393174559" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.07361680094800249" rms="4.538842237427712" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.24294103459033067" rms="4.4761948547171215" flagged="false"/>
        <position-residual position="D003" samples="360" mean="0.5229211647529155" rms="4.483545707997529" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.3932625489978818" rms="4.327796885572572" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.5834949877753388" rms="4.345403868708856" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.1821242950973101" rms="4.230109825831102" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.13070708775194362" rms="4.5718051704108955" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.33303472673287615" rms="4.498030085446157" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="0.36427188322340953" rms="4.6633214467992286" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.7598340781223669" rms="4.484561429916961" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.05362977393815527" rms="4.456039894564027" flagged="false"/>
        <position-residual position="D012" samples="360" mean="0.21059587649506284" rms="4.494172261986795" flagged="false"/>
        <position-residual position="D013" samples="120" mean="1.4606925072148442" rms="4.873640212596154" flagged="false"/>
        <position-residual position="D014" samples="120" mean="1.0071076617168728" rms="5.047327311790018" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.46622401889180765" rms="4.736407359718662" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.37316083849873394" rms="4.025203064088304" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.19449039903338416" rms="4.604137730848878" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.6062496114300302" rms="4.529119103203598" flagged="false"/>
        <position-residual position="D019" samples="360" mean="-0.6427234600341762" rms="4.313915700928309" flagged="false"/>
        <position-residual position="D020" samples="360" mean="0.175406734655553" rms="4.405447818992395" flagged="false"/>
        <position-residual position="D021" samples="120" mean="1.0095533376152162" rms="4.620097666916302" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.1271873098157812" rms="4.470462704354479" flagged="false"/>
        <position-residual position="D023" samples="60" mean="2.5410117335850373" rms="5.550435274691038" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-2.959327452990692" rms="5.3427067435312265" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.02852630038432835" rms="4.671390648153228" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.03362476078655163" rms="4.474905095286074" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.13617055115901167" rms="4.252716102134207" flagged="false"/>
        <position-residual position="D028" samples="360" mean="0.0025734481823747046" rms="4.62982676042006" flagged="false"/>
        <position-residual position="D029" samples="120" mean="1.751610313251149" rms="4.66395310745119" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-1.8624243837839458" rms="5.1205197849914" flagged="false"/>
        <position-residual position="D031" samples="60" mean="2.1811531868879683" rms="5.366959371990539" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-2.6113090762519278" rms="4.824065647677422" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="0.6646481400522868" rms="4.50322375339317" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.3769597021738793" rms="4.475657430811931" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.03327426629418184" rms="4.509282990453813" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.7999472657289459" rms="4.787992733577099" flagged="false"/>
        <position-residual position="D037" samples="120" mean="1.0283566425854431" rms="4.848469990336932" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-1.449469462649283" rms="4.595130618236866" flagged="false"/>
        <position-residual position="D039" samples="60" mean="2.883468424657636" rms="5.476087556457974" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-1.2935239726778178" rms="4.858021974219008" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="0.17736758594351443" rms="4.358304052879864" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="-0.378244839390645" rms="4.429660169155403" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.08632147086029107" rms="4.34412494459253" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.3776714006912343" rms="4.639189369573934" flagged="false"/>
        <position-residual position="D045" samples="120" mean="2.164568687110531" rms="5.109991113680643" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-1.3075817517120072" rms="4.5991514323408484" flagged="false"/>
        <position-residual position="D047" samples="60" mean="1.5455006064968586" rms="5.150774817838394" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-2.3941267509489137" rms="5.337021466245039" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.017970920888787045" rms="4.573460512368792" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.016786399795848617" rms="4.5445703265982" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.22829981401245192" rms="4.41310321073329" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.5528769490637373" rms="4.648555207387095" flagged="false"/>
        <position-residual position="D053" samples="120" mean="-0.4830829857870924" rms="4.902915774798194" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.13180535336903176" rms="4.962228088844423" flagged="false"/>
        <position-residual position="D055" samples="60" mean="1.2374844115015122" rms="4.564407721654846" flagged="false"/>
        <position-residual position="D056" samples="60" mean="1.1588506801317067" rms="4.271403799660316" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="-0.1403281894963584" rms="4.517742407902351" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.3488139477740333" rms="4.573521827023725" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.03298069565789774" rms="4.447892661520269" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.7536598372680601" rms="4.792644022103612" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.19536599938874133" rms="4.313687365435578" flagged="false"/>
        <position-residual position="D062" samples="120" mean="0.19017554150195792" rms="4.2243529407616975" flagged="false"/>
        <position-residual position="D063" samples="60" mean="-0.13012421649182215" rms="4.920298114199199" flagged="false"/>
        <position-residual position="D064" samples="60" mean="-0.14846000709803775" rms="4.423489278214809" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="-0.14771658659810782" rms="4.4901791372818725" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="-0.005391590431827353" rms="4.639202604867934" flagged="false"/>
        <position-residual position="D067" samples="360" mean="0.5531364223352284" rms="4.473039847295251" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.12878816957527306" rms="4.4528144403907035" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.5599002937233308" rms="4.70953374557155" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.15743784738879185" rms="4.645528656849125" flagged="false"/>
        <position-residual position="D071" samples="60" mean="-0.0712231099314522" rms="5.091804714297006" flagged="false"/>
        <position-residual position="D072" samples="60" mean="-0.2389622571936343" rms="4.157051052551727" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="0.5451801141425676" rms="4.5560001247174835" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.3333598871868162" rms="4.523836941377833" flagged="false"/>
        <position-residual position="D075" samples="360" mean="-0.3737235114167561" rms="4.177204853662157" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.17614366497582523" rms="4.362038681708724" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.78119885076012" rms="4.181633405291475" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.10510376800084487" rms="4.637403946200029" flagged="false"/>
        <position-residual position="D079" samples="60" mean="-0.17129273066530004" rms="3.8591613802545868" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.03666569973574951" rms="3.7331908290285005" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="0.22765090689034206" rms="4.584460444406505" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="-0.21661255865129547" rms="4.597457361731631" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.21693717324545858" rms="4.483204167624469" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.6642368013815059" rms="4.865080346502903" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.17093488672725243" rms="4.641022127188843" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-1.2090025633676333" rms="3.9286249523643053" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.3839570494968143" rms="4.301674927685334" flagged="false"/>
        <position-residual position="D088" samples="60" mean="-0.1483222061844458" rms="3.9354972931636434" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.5143629209997016" rms="4.589584765240487" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="0.37779561281058704" rms="4.5244120876264775" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.6440829420462251" rms="4.501729631639248" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.9570152261367184" rms="4.530560638142382" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.3619306968175806" rms="5.028390024562168" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.30682255781721324" rms="4.6335032081156164" flagged="false"/>
        <position-residual position="D095" samples="60" mean="0.052200129081029445" rms="4.499103919480362" flagged="false"/>
        <position-residual position="D096" samples="60" mean="0.10890848544659093" rms="3.70856526012224" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="0.7189665608308715" rms="4.485921405038465" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.23236279359131728" rms="4.471526009077037" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.4342582935035759" rms="4.536845426412448" flagged="false"/>
        <position-residual position="D100" samples="360" mean="0.2495715568899639" rms="4.6459139397509075" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.3639628600409388" rms="5.156021567079452" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.9952852482192363" rms="5.259141972049311" flagged="false"/>
        <position-residual position="D103" samples="60" mean="-0.7405149978171046" rms="4.400762212142048" flagged="false"/>
        <position-residual position="D104" samples="60" mean="-0.3940295286152775" rms="4.8344786468834045" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="6.1763387802645065e-06" sigma="4.494388308660985e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.0014738341929525e-06" sigma="3.8111039598308045e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-0.00029539460270926334" sigma="6.83885414799303e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.0003004355381025764" sigma="8.183192299213782e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="3.686258439938175e-07" sigma="7.112344163921507e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.195276330339906e-07" sigma="7.672532562039317e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.806842302593003e-07" sigma="7.252638309398387e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="0.0004250055441525902" sigma="1.1576604907254526e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7851028139521605" sigma="6.838511702291201e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.507770415930626" noise-sigma="4.494261649280592" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.34664923250700347" quantisation-floor="2.0282212012046805e-174" adequacy-chi2="51.6733034362302" adequacy-dof="105" adequacy-p="0.9999972832325998" adequate="true">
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
      <coefficients>1.0000317203574758 -0.09938871683713356 0.019292497803164454 0.1362939632762996 -107.37660572154951 -74.94464556236763 200050.59590558588 0.03245997259394974 0.2032738002591305 0.4261238040343367 0.07186212967416603 0.08191212588085117 -11.673870966282005 -0.22236989826481318 -0.01573975665520007 0.05619319191209332 0.5074561845634776 -0.28450973343191666 -0.21564069124747756 -0.11692039088423686 -0.5052760187721453 0.26689066873261125 27.414296883071135</coefficients>
      <covariance>
        <row>0.008443652341484616 0.0005947413651622988 0.00016501908994563848 0.00022770427738739852 -2.436431594748638e-05 4.313085538702186e-06 -1.7527570754086605e-05 -0.002972844347103782 0.0015022140820612861 0.0031743408053230373 -0.002830846516954922 -0.0004664866867474587 -0.0034656988567098364 -4.340025344116408e-06 -1.1361321198635547e-06 5.358154649193948e-06 1.6767848788232564e-05 -1.2918927796526334e-05 -7.188843739820573e-06 -1.0676760112870833e-06 -9.319854806688813e-06 1.1692714999700972e-05 2.3537246906204533e-06</row>
        <row>0.0005947413651622988 0.0002468676168866504 -6.396093866016832e-07 -1.6456276847066234e-05 1.3851175826105758e-06 -1.0620470757465657e-07 -5.62288411003047e-06 0.0002308883809134386 0.00023487924958929513 0.0006583175863993725 0.00018864337915309982 -0.0006636923995131314 -0.00022138538429041586 -5.284129861121566e-07 1.605808865321157e-08 3.795328420308897e-07 -2.3158542334778124e-07 -1.953677615035817e-07 -8.035179404944528e-07 3.14385046552563e-08 -7.23631046400929e-08 3.9284137069009803e-07 9.78386359543856e-08</row>
        <row>0.00016501908994563848 -6.396093866016832e-07 0.00020394597727908592 -6.289277402911708e-08 -4.4307293043188743e-07 4.602286658804341e-06 4.943662088538925e-07 -5.0517403575076425e-05 0.0012319511491732545 -0.000292180098212327 1.9334699087555157e-05 0.0006358258573359414 -1.5303679586844507e-06 -2.247645094480997e-09 -4.809766029722053e-07 3.778760192247166e-07 2.2422099837634968e-07 -5.664949263487654e-07 -2.476676064096587e-07 -4.781947814761918e-07 -1.3213930964719154e-07 -2.4284411336990777e-07 -4.716117694220359e-09</row>
        <row>0.00022770427738739852 -1.6456276847066234e-05 -6.289277402911708e-08 0.00021452325980625555 -9.266187932762914e-08 -4.1153760900636116e-07 1.2532658498542311e-05 -0.00016317641714022043 -0.00012320421980688292 0.0013805682788197945 -2.8775114583695005e-05 0.0006538483765260283 -4.816609813677756e-05 1.1375185439376334e-07 4.5392436992532975e-09 -5.188212080802528e-07 -5.408003286844577e-08 -9.084446011878781e-08 -1.225272449019032e-07 1.7994434847568381e-09 -3.1399934112752983e-07 -1.4808127178872856e-07 -4.4920821698222483e-07</row>
        <row>-2.436431594748638e-05 1.3851175826105758e-06 -4.4307293043188743e-07 -9.266187932762913e-08 1.8131168827212862 -0.2813524334900675 0.38534275389813377 8.743543251693697e-06 -5.6916344403693486e-05 -0.00018051939550421705 3.370268751023419e-06 6.874897431094303e-05 -2.2268315221583727e-05 0.15094260554661576 0.06976857757038839 -0.15454558004034535 -1.066436007972516 0.6816206553174985 0.21881113535056904 0.07098727157175314 0.5879722095969172 -0.6106668342645174 -0.09544194244341002</row>
        <row>4.313085538702186e-06 -1.0620470757465657e-07 4.602286658804341e-06 -4.1153760900636116e-07 -0.2813524334900675 4.644966620799166 -0.08447721175517382 -7.475106660393549e-07 3.202223209013849e-05 2.6028625295390426e-05 2.6762674638461875e-06 -0.0004975916873378744 2.279123164536197e-06 -0.03715842141792124 -0.10248004873434155 0.03918809324714367 0.17825428356777112 -0.12631954350922173 -0.055433169847689964 -0.11349985746437719 -0.09938692576779765 0.01476058035962811 0.02143046989567579</row>
        <row>-1.7527570754086605e-05 -5.62288411003047e-06 4.943662088538925e-07 1.2532658498542311e-05 0.38534275389813377 -0.08447721175517382 2.5107593171302742 -1.0775281116451683e-06 -1.6093424117090328e-05 -2.5581457291275004e-05 -7.692227547221765e-07 3.827249671350882e-05 -0.00023512126001355905 0.10144369197602021 0.02114507216150559 -0.16657840589652953 -0.2920119700866961 0.22673593016822902 0.1326927782832628 0.021587670112729985 0.09222822658023976 -0.20515656022006312 -0.12719191733991983</row>
        <row>-0.002972844347103782 0.00023088838091343857 -5.0517403575076425e-05 -0.00016317641714022043 8.743543251693697e-06 -7.475106660393549e-07 -1.0775281116451683e-06 0.15451714335131392 -0.031008365807920164 -0.09734944889886232 -0.0480356077724936 0.06703653879989051 -0.007579905629763135 -1.0585533194587486e-07 2.8563675146009097e-06 -4.614117372323675e-05 -1.3193833529258513e-05 1.6484327653773904e-05 3.106105092639239e-05 1.4720364802605102e-07 2.2354896936314913e-05 -2.7939238876420785e-05 1.4191571733536886e-06</row>
        <row>0.0015022140820612861 0.00023487924958929513 0.0012319511491732547 -0.00012320421980688292 -5.6916344403693486e-05 3.202223209013849e-05 -1.6093424117090328e-05 -0.031008365807920164 0.3234768614375216 0.10592729196360717 -0.0012036206836875869 -0.08636700314398488 -0.012223930799504852 -1.0443883655916389e-05 -2.9721086091620136e-05 2.8021747431129225e-05 4.162757296649362e-05 -0.0001263825523200992 -5.90405283494162e-05 -6.116598237473504e-06 -2.4477109665156062e-05 5.835701166629598e-05 7.714542442977954e-06</row>
        <row>0.0031743408053230373 0.0006583175863993725 -0.000292180098212327 0.0013805682788197945 -0.00018051939550421705 2.6028625295390426e-05 -2.5581457291275004e-05 -0.09734944889886232 0.10592729196360717 0.6500683841854448 0.020034834747149795 -0.16248109758746496 -0.048212367842399996 -3.740590188354837e-05 -1.578735622196133e-05 2.192422050396114e-05 0.00013396494317829285 -0.00013621610765732862 -0.00021917837549001158 -7.446905559019107e-06 -8.897457552369677e-05 0.00014883081596687157 2.2865702826568017e-05</row>
        <row>-0.002830846516954922 0.00018864337915309982 1.9334699087555157e-05 -2.8775114583695e-05 3.3702687510234196e-06 2.6762674638461875e-06 -7.692227547221765e-07 -0.0480356077724936 -0.0012036206836875867 0.020034834747149795 0.1395710433675349 -0.039538897129987954 -0.014377691637247478 -1.7010854063871285e-06 -2.5644617595437663e-07 1.0329406229825871e-05 -7.5683689395490395e-06 5.541498553037959e-06 -2.80811794901394e-06 -1.2435632332186443e-07 -3.1598927655020255e-05 5.426641120011999e-06 2.4060584994854537e-06</row>
        <row>-0.0004664866867474587 -0.0006636923995131314 0.0006358258573359414 0.0006538483765260283 6.874897431094303e-05 -0.0004975916873378744 3.827249671350882e-05 0.06703653879989051 -0.08636700314398488 -0.16248109758746496 -0.039538897129987954 0.5800896460243012 -0.0034696786470152243 1.5645842050835075e-05 7.010203255019633e-06 -7.71563296184832e-05 -5.225416182768929e-05 6.657479224678824e-05 0.00011618458335576561 -9.369675203379447e-08 4.1842356147959984e-05 -0.0002274696744888164 -5.867902944082577e-06</row>
        <row>-0.0034656988567098364 -0.00022138538429041586 -1.5303679586844507e-06 -4.816609813677756e-05 -2.2268315221583727e-05 2.279123164536197e-06 -0.00023512126001355905 -0.0075799056297631345 -0.012223930799504852 -0.048212367842399996 -0.014377691637247478 -0.0034696786470152243 0.09215849723975005 -3.5717692725960547e-06 -1.79712514023711e-07 -1.595230796824371e-05 1.6497389067544595e-05 9.898523088335033e-06 1.8412675354813522e-05 -1.038881510130782e-06 -6.737634907125909e-06 -4.100050472356028e-06 -1.915531714930232e-05</row>
        <row>-4.340025344116408e-06 -5.284129861121566e-07 -2.247645094480997e-09 1.1375185439376334e-07 0.15094260554661576 -0.03715842141792124 0.10144369197602021 -1.0585533194587489e-07 -1.0443883655916389e-05 -3.740590188354837e-05 -1.7010854063871285e-06 1.5645842050835075e-05 -3.5717692725960547e-06 0.12967541149227182 0.009200714556497304 -0.15029162066405669 -0.2022706728010155 0.17941574796778442 0.1445540229208228 0.009095921602236705 0.15378167658258743 -0.17031985088848758 -0.02559536342514125</row>
        <row>-1.1361321198635547e-06 1.6058088653211568e-08 -4.809766029722053e-07 4.539243699253294e-09 0.06976857757038839 -0.10248004873434155 0.02114507216150559 2.8563675146009097e-06 -2.9721086091620136e-05 -1.578735622196133e-05 -2.5644617595437663e-07 7.010203255019633e-06 -1.7971251402371102e-07 0.009200714556497304 0.30300760390023446 0.26779278803150997 -0.04419309879168243 -0.24620517219844293 -0.263774080580943 -0.025935091040493775 0.02463902918486278 0.05104800780097769 -0.00531365521813308</row>
        <row>5.358154649193948e-06 3.7953284203088975e-07 3.778760192247165e-07 -5.188212080802531e-07 -0.15454558004034533 0.03918809324714366 -0.16657840589652956 -4.614117372323675e-05 2.8021747431129225e-05 2.1924220503961138e-05 1.0329406229825871e-05 -7.715632961848319e-05 -1.595230796824371e-05 -0.15029162066405669 0.26779278803150997 7.736359372777684 0.6735268290042631 -4.8850433825305695 -6.2743207355446335 -0.06403062337862354 -3.3703149793519462 4.161424073786576 -0.01062011316156456</row>
        <row>1.6767848788232564e-05 -2.3158542334778124e-07 2.2422099837634965e-07 -5.408003286844577e-08 -1.066436007972516 0.17825428356777112 -0.2920119700866961 -1.3193833529258513e-05 4.162757296649362e-05 0.00013396494317829285 -7.5683689395490395e-06 -5.225416182768929e-05 1.649738906754459e-05 -0.2022706728010155 -0.04419309879168243 0.6735268290042631 0.9604147483594073 -0.7428446620022425 -0.6976978671505968 -0.04469536601811672 -0.6710440526475627 0.6981673708730503 0.07265829816531917</row>
        <row>-1.2918927796526334e-05 -1.9536776150358167e-07 -5.664949263487654e-07 -9.084446011878773e-08 0.6816206553174985 -0.12631954350922173 0.22673593016822904 1.6484327653773904e-05 -0.0001263825523200992 -0.00013621610765732862 5.541498553037959e-06 6.657479224678824e-05 9.898523088335033e-06 0.17941574796778442 -0.24620517219844293 -4.8850433825305695 -0.7428446620022425 4.171370393577978 4.224863742695245 0.0857080423901825 2.1815025430264914 -2.9356804930623217 -0.0297956208844414</row>
        <row>-7.188843739820573e-06 -8.035179404944528e-07 -2.4766760640965864e-07 -1.225272449019031e-07 0.21881113535056904 -0.05543316984768996 0.13269277828326284 3.106105092639239e-05 -5.904052834941621e-05 -0.00021917837549001158 -2.8081179490139393e-06 0.00011618458335576561 1.8412675354813522e-05 0.1445540229208228 -0.263774080580943 -6.2743207355446335 -0.6976978671505968 4.224863742695245 5.600312830065433 0.06783370198858765 2.748168290082909 -3.4974384030248378 -0.006574589635958894</row>
        <row>-1.0676760112870833e-06 3.14385046552563e-08 -4.781947814761918e-07 1.799443484756839e-09 0.07098727157175314 -0.11349985746437719 0.021587670112729985 1.4720364802605102e-07 -6.1165982374735036e-06 -7.446905559019106e-06 -1.2435632332186443e-07 -9.369675203379452e-08 -1.038881510130782e-06 0.009095921602236705 -0.025935091040493775 -0.06403062337862354 -0.04469536601811672 0.0857080423901825 0.06783370198858765 0.08515961078921704 0.02474990268271631 -0.054771162861072746 -0.005425049671158988</row>
        <row>-9.319854806688813e-06 -7.236310464009289e-08 -1.3213930964719154e-07 -3.1399934112752983e-07 0.5879722095969172 -0.09938692576779765 0.09222822658023977 2.2354896936314913e-05 -2.4477109665156062e-05 -8.897457552369677e-05 -3.1598927655020255e-05 4.184235614795998e-05 -6.737634907125908e-06 0.15378167658258743 0.024639029184862785 -3.3703149793519462 -0.6710440526475627 2.1815025430264914 2.748168290082909 0.02474990268271631 2.16196500427068 -2.1567474711375225 -0.021602247283646334</row>
        <row>1.1692714999700972e-05 3.928413706900981e-07 -2.4284411336990777e-07 -1.4808127178872864e-07 -0.6106668342645174 0.014760580359628107 -0.20515656022006312 -2.7939238876420785e-05 5.835701166629598e-05 0.00014883081596687157 5.426641120011998e-06 -0.0002274696744888164 -4.100050472356028e-06 -0.17031985088848758 0.05104800780097769 4.161424073786576 0.6981673708730503 -2.9356804930623217 -3.4974384030248378 -0.054771162861072746 -2.1567474711375225 2.9350311362750507 0.024373536413975456</row>
        <row>2.3537246906204533e-06 9.78386359543856e-08 -4.716117694220359e-09 -4.4920821698222483e-07 -0.09544194244341002 0.02143046989567579 -0.12719191733991983 1.4191571733536886e-06 7.714542442977954e-06 2.2865702826568017e-05 2.4060584994854537e-06 -5.867902944082577e-06 -1.915531714930232e-05 -0.02559536342514125 -0.00531365521813308 -0.01062011316156456 0.07265829816531917 -0.029795620884441404 -0.0065745896359588945 -0.005425049671158988 -0.021602247283646334 0.024373536413975456 0.06022369201828735</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="12.767716034664028" rms-held-out="13.608153134770173" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.080358750831396" rms-held-out="14.758870091783807" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.506849224438527" rms-held-out="4.520082560992975" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.08804327552852698" rms="4.220148293409343" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.6739643055666786" rms="3.910834678834938" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.9448213279813231" rms="5.047837392568064" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.02281370733075372" rms="4.771320096707217" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.43797987178281517" rms="4.665214503973731" flagged="false"/>
        <position-residual position="S06" samples="200" mean="-0.542877147517993" rms="4.480456516617169" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.08511527248911221" rms="4.210299230412356" flagged="false"/>
        <position-residual position="S08" samples="200" mean="-0.3090277477651515" rms="4.490531499598775" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.6744457215170497" rms="4.760740701957277" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.16778416340546087" rms="4.251814498010194" flagged="false"/>
        <position-residual position="S11" samples="200" mean="-0.25674203593542855" rms="4.335192207159479" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.4250804384013751" rms="4.457868703664511" flagged="false"/>
        <position-residual position="S13" samples="200" mean="0.36167859358330046" rms="4.19728619527623" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.3621524350757763" rms="4.459924818450563" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.46549083814204995" rms="4.495848832022067" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.08501703607215827" rms="5.184817055251082" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.19430254971191374" rms="4.414901299103362" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.13321603021361916" rms="4.39551151866377" flagged="false"/>
        <position-residual position="S19" samples="200" mean="-0.6518852088428115" rms="4.425576722361506" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.3906333709501464" rms="4.234898987047971" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.048178149251260294" rms="4.593701789849367" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.7668473263102911" rms="4.620371177932487" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.1443659035898346" rms="4.480395240837499" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.7406967266636091" rms="4.403113289581609" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.1310272236654635" rms="4.55071142986909" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.5350207499379316" rms="4.407175589391707" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.24043176910849695" rms="4.074184495500418" flagged="false"/>
        <position-residual position="D004" samples="360" mean="-0.047357363601697955" rms="4.328627894348227" flagged="false"/>
        <position-residual position="D005" samples="120" mean="0.39521652486332925" rms="4.017511271939097" flagged="false"/>
        <position-residual position="D006" samples="120" mean="-0.34620964732211235" rms="4.608595971729333" flagged="false"/>
        <position-residual position="D007" samples="60" mean="0.5872978984706663" rms="4.153098758045056" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.14327115299786897" rms="4.400644216511136" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="1.0038309449159257" rms="4.5403632508314775" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.11553638211707806" rms="4.542734205988458" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.6231002384011717" rms="4.721763538497127" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.42450251312024534" rms="4.5776186403667705" flagged="false"/>
        <position-residual position="D013" samples="120" mean="1.1335191712348518" rms="4.537407872629793" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-1.1833715975498507" rms="4.703152968988435" flagged="false"/>
        <position-residual position="D015" samples="60" mean="0.4778515425309706" rms="4.667405009614228" flagged="false"/>
        <position-residual position="D016" samples="60" mean="0.14178671205920068" rms="3.9459136663729697" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.42936914067677634" rms="4.503631803070675" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.5177596361700001" rms="4.475188307173184" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.7617956997282249" rms="4.502898937459978" flagged="false"/>
        <position-residual position="D020" samples="360" mean="0.6167341263192263" rms="4.642491739976064" flagged="false"/>
        <position-residual position="D021" samples="120" mean="0.09784541012537318" rms="4.619263787272004" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.9156267152925608" rms="4.619451376750764" flagged="false"/>
        <position-residual position="D023" samples="60" mean="0.549888718690795" rms="4.782436267261099" flagged="false"/>
        <position-residual position="D024" samples="60" mean="0.05755533376913036" rms="4.2435128763877685" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.22566748613048748" rms="4.3537478025464305" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.27354764825659217" rms="4.479076936018181" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.7011780205607501" rms="4.1014201565055375" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.6204149758690143" rms="4.527763513156663" flagged="false"/>
        <position-residual position="D029" samples="120" mean="-0.45553826395888564" rms="4.014216891010482" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-1.1232832786423614" rms="4.415511833121129" flagged="false"/>
        <position-residual position="D031" samples="60" mean="-0.3304335786353647" rms="4.442422090036375" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-0.4213609460796306" rms="5.107196741370263" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.09656354726757854" rms="4.399219063764336" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.712041398153815" rms="4.464942536931644" flagged="false"/>
        <position-residual position="D035" samples="360" mean="-0.33802944312628824" rms="4.526299161926558" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.23868756959564053" rms="4.361703979149478" flagged="false"/>
        <position-residual position="D037" samples="120" mean="-0.5412840120261535" rms="4.26104562610932" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.7835078298812732" rms="4.8805340500883965" flagged="false"/>
        <position-residual position="D039" samples="60" mean="0.25589764420874417" rms="4.081648598124135" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-0.8273170343018137" rms="4.5312152749389005" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="-0.5421176147356164" rms="4.601627249258753" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="0.2506467377606896" rms="4.273493217923743" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.6560224237764487" rms="4.620841104039511" flagged="false"/>
        <position-residual position="D044" samples="360" mean="0.5519376677839318" rms="4.4519991249367585" flagged="false"/>
        <position-residual position="D045" samples="120" mean="-0.602167627774179" rms="4.536133943392159" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-0.915839123976184" rms="5.303732571151766" flagged="false"/>
        <position-residual position="D047" samples="60" mean="1.281257217458915" rms="5.082205354181328" flagged="false"/>
        <position-residual position="D048" samples="60" mean="0.21934793435502797" rms="4.0804204680495255" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="0.3413352981476585" rms="4.508260057462599" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.656494146493749" rms="4.623871434894599" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.3063298551285243" rms="4.451866583638266" flagged="false"/>
        <position-residual position="D052" samples="360" mean="0.0058254775010695425" rms="4.762320658255647" flagged="false"/>
        <position-residual position="D053" samples="120" mean="1.23490935562927" rms="4.675789242221422" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.6769364240252287" rms="4.6169329199261115" flagged="false"/>
        <position-residual position="D055" samples="60" mean="0.12600245399357846" rms="4.390306694308578" flagged="false"/>
        <position-residual position="D056" samples="60" mean="0.5949563962668094" rms="4.660634180777436" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.48890002495277995" rms="4.489677754565931" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="0.12613966953501432" rms="4.366579960530103" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.09078605482815671" rms="4.43402105916249" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.22652316389096327" rms="4.719636082503526" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.5274855742771258" rms="4.317177229625054" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-1.0971060450804089" rms="4.786560830075799" flagged="false"/>
        <position-residual position="D063" samples="60" mean="-0.981869189187222" rms="5.1131830336699196" flagged="false"/>
        <position-residual position="D064" samples="60" mean="-0.5790556504208624" rms="4.662110111419053" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.6135544200114964" rms="4.5335626183357975" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.24537930589394819" rms="4.5154354431608725" flagged="false"/>
        <position-residual position="D067" samples="360" mean="0.19835738639812917" rms="4.694373933641596" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.5767375806826749" rms="4.3688650337638455" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.37156717557809316" rms="4.702655438955449" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.3173491784837097" rms="4.801509635624736" flagged="false"/>
        <position-residual position="D071" samples="60" mean="-0.1183383739553392" rms="4.724647975332026" flagged="false"/>
        <position-residual position="D072" samples="60" mean="-0.3004358769976534" rms="4.473281713266822" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.06422016012948006" rms="4.4434987415311795" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.6715137325500109" rms="4.564431366738657" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.6060181981592905" rms="4.6030517118936825" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.4731165106713888" rms="4.734888483903094" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.441921796038514" rms="4.085427692917237" flagged="false"/>
        <position-residual position="D078" samples="120" mean="1.1244620160432532" rms="4.416344357970654" flagged="false"/>
        <position-residual position="D079" samples="60" mean="0.5226400526589714" rms="4.5772936138747715" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.35695948265492916" rms="4.027570641409775" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.3452878909465653" rms="4.589064079176105" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.4975960796637082" rms="4.645259232507083" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.03313102190440986" rms="4.371623742276088" flagged="false"/>
        <position-residual position="D084" samples="360" mean="-0.1823167979309801" rms="4.25100339858499" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.19372624646348413" rms="4.4287048137121126" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-1.303424698053277" rms="4.458099040671817" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.6800455854390748" rms="4.018473355005576" flagged="false"/>
        <position-residual position="D088" samples="60" mean="-0.4001450718205888" rms="4.279866971944665" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.2918956817848084" rms="4.573310281509212" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="-0.5096832223898673" rms="4.674542298874566" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.4088039788402966" rms="4.621079114109333" flagged="false"/>
        <position-residual position="D092" samples="360" mean="0.279878352463129" rms="4.479922804684562" flagged="false"/>
        <position-residual position="D093" samples="120" mean="-0.3735557772888569" rms="4.617472515742011" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.9039487997360993" rms="4.373971411760707" flagged="false"/>
        <position-residual position="D095" samples="60" mean="0.769253811071394" rms="3.979577698809134" flagged="false"/>
        <position-residual position="D096" samples="60" mean="0.45399612723849714" rms="5.107715300881886" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="0.26584861813898897" rms="4.518193457652629" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.9736650052782352" rms="4.558476305977667" flagged="false"/>
        <position-residual position="D099" samples="360" mean="-0.7625111034722067" rms="4.25682951476613" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-1.0019253783320892" rms="4.790325198335409" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.0069144857552601025" rms="4.186501157175472" flagged="false"/>
        <position-residual position="D102" samples="120" mean="0.41919459497148637" rms="4.592710227275362" flagged="false"/>
        <position-residual position="D103" samples="60" mean="-0.2525698337703943" rms="4.788396251071086" flagged="false"/>
        <position-residual position="D104" samples="60" mean="-0.3469798121950589" rms="4.30937446798199" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-4.998892913074224e-06" sigma="4.593304486328651e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998734351433671e-06" sigma="3.9590624387817104e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="0.0005367471909985837" sigma="6.731665842255371e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.00037462843695628637" sigma="1.0773292365070137e-05" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-6.81297316122278e-07" sigma="7.321452267572418e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="4.194952447612144e-07" sigma="7.515516942366005e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="2.83111216125807e-07" sigma="7.494221269393517e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57042169835794" sigma="1.0773292365070139e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5713330739482299" sigma="6.731665579798651e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.504468905299224" noise-sigma="4.439053123112602" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.6555312682281283" bias-instability-data="0.6555312682281283" quantisation-floor="3.428423988478659e-170" adequacy-chi2="43.550154069511834" adequacy-dof="105" adequacy-p="0.9999999825513116" adequate="true">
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
      <coefficients>-0.7330021680883636 -0.06105201280528895 -0.07833323552061636 -0.09618646676284512 141341.7890409674 141451.3446510399 -39.2759654305815 4.808799508497372 9.627930389201051 -0.12322578114664409 4.930965197619948 -0.039819886018095024 0.007068087569090702 -11.309943015833257 -34.37444115971074 0.741506952639957 -33.38954920779249 -1.1030613603779726 -0.2127939853427263 -11.267907724094977 0.047387415602076176 0.5060327271197731 0.035359999907524364</coefficients>
      <covariance>
        <row>0.013206745009203722 0.0007942841607207758 0.0002622958394711862 0.00039329759380850044 2.241025330798014e-05 -4.144266269418984e-05 3.296094625128692e-05 -0.004686185019854487 0.00401520543441378 0.004957018811169332 -0.004481864986292321 -0.0008812872445900478 -0.00507185706291363 -1.2011401634015758e-05 -4.0830918321695224e-05 4.580190530771174e-05 3.200814917455474e-05 -5.919313970292617e-05 -2.2158813962238716e-05 3.7868856163078126e-06 -2.665898569517214e-06 6.030083268365947e-05 -8.207756050477227e-06</row>
        <row>0.0007942841607207758 0.00034532827182024583 -5.2217936423616815e-06 -2.6513925489299385e-05 1.1871873598316193e-05 4.934055178490009e-06 2.4698645301886035e-06 -0.00019486724433191526 0.0008418912190937911 0.0012722904977846754 0.00010950066753616856 -0.0012197308308515781 -0.00012780056320296583 -1.306291500367783e-06 -3.492816092769245e-06 3.859031305684283e-06 2.2394165871355247e-06 -4.908698790031478e-06 -2.246849538829242e-06 4.1791746444839154e-07 -1.3158186659094125e-07 5.102620262232245e-06 -6.071670694173452e-07</row>
        <row>0.0002622958394711862 -5.2217936423616815e-06 0.00031812328466089703 -7.421129543008105e-08 5.095451813478774e-06 6.7275903815838805e-06 1.517398581369319e-06 -0.00010666250417925156 0.0018075201216945867 -0.0005093141056636487 -5.654379616654876e-05 0.000907841691031516 9.315796012468629e-05 -9.067930099089544e-09 -6.767519793181488e-07 1.964477314171389e-08 2.3497655369520017e-07 -5.844829622061733e-08 1.1701993705159133e-07 -4.102606643089569e-07 7.655329389824746e-08 -4.2672686071385496e-07 -1.826566014260257e-08</row>
        <row>0.00039329759380850044 -2.6513925489299385e-05 -7.421129543008105e-08 0.0003715275196810011 1.9391907211726292e-06 4.488989933781685e-08 2.0361791466627317e-06 -0.00013552821455381527 -0.00032314044995992465 0.0017872399895993265 -7.817012668488119e-05 0.0010404595936335608 -1.7093188510127654e-06 -3.390621187950882e-07 -1.3838942446244472e-06 9.371940576788698e-07 1.1831408531111453e-06 -1.8304754814666497e-06 -5.531631373356092e-07 1.469741441596852e-07 -6.250533397410226e-07 1.9778886261760102e-06 -8.474808975788977e-07</row>
        <row>2.241025330798014e-05 1.1871873598316193e-05 5.095451813478774e-06 1.9391907211726292e-06 1.9537777216944905 0.7563479270497403 0.34930844791422444 4.690706094530164e-05 0.0001805147626090491 1.6035684994653628e-05 0.00010392666778600291 -7.522800928812342e-07 4.6075195712176203e-05 -0.2382011822602144 -0.5001147043420546 0.6080603566820548 0.3181184384036335 -0.7677845357317836 -0.37309975531068706 0.0635224030927749 -0.013323183431600522 0.7954052381106238 -0.08508915019781162</row>
        <row>-4.144266269418984e-05 4.934055178490009e-06 6.7275903815838805e-06 4.488989933781685e-08 0.7563479270497403 1.4833979879543113 -0.14075205524231968 8.493350203428026e-05 0.0001520402802948649 -7.512559366290026e-06 4.785349432077033e-05 2.8143710011201803e-06 -2.0246413510065974e-05 0.06312265084978888 0.05444421027239054 -0.19027755581115952 -0.11181441534536299 0.24746432473266614 0.10857884338341904 -0.12578834038597453 0.013368713908104327 -0.36221303861287896 0.03550556844470773</row>
        <row>3.296094625128692e-05 2.4698645301886035e-06 1.517398581369319e-06 2.0361791466627313e-06 0.34930844791422444 -0.14075205524231968 2.93030650632583 -1.678013064738853e-05 1.7053022899003454e-05 0.00015916106741288666 2.6833343482654532e-05 0.00015696843435659575 3.5634567710872e-05 -0.08681602379858816 -0.3603272044907396 0.2842729178658705 0.30947564200698036 -0.5317713057507417 -0.18139403244386748 0.03542544021724094 -0.1684064061702069 0.5486904098785259 -0.21527342800960325</row>
        <row>-0.004686185019854487 -0.00019486724433191526 -0.00010666250417925156 -0.00013552821455381527 4.690706094530164e-05 8.493350203428026e-05 -1.678013064738853e-05 0.06581296856340255 -0.03934473993324196 -0.04841172643886491 -0.011922536375150169 0.037701872661616787 -0.006822778230182983 1.2723716910050883e-05 3.2029587073735994e-05 -2.527552157387404e-05 -1.8531512860557654e-05 2.596109955979734e-05 1.121310287807278e-05 -5.966242489799567e-06 3.006061506032221e-06 -2.952294924213161e-05 4.21390996278627e-06</row>
        <row>0.00401520543441378 0.0008418912190937911 0.0018075201216945867 -0.00032314044995992465 0.0001805147626090491 0.0001520402802948649 1.7053022899003454e-05 -0.03934473993324196 0.42547759885405173 0.12635424600535333 -0.0313650354738099 -0.09525596987346663 -0.02987377624321228 -8.742025822998093e-06 -2.559691107496693e-05 1.922163491249846e-05 4.767797345600195e-05 -2.2084232063556425e-05 -5.806560060201675e-07 -8.817884626938117e-07 -3.4938300071868203e-06 2.637695688127687e-05 -3.7051265931565903e-06</row>
        <row>0.004957018811169332 0.0012722904977846754 -0.0005093141056636487 0.0017872399895993265 1.6035684994653628e-05 -7.512559366290026e-06 0.00015916106741288666 -0.04841172643886491 0.12635424600535333 0.6495898290905788 0.006794981983163629 -0.21954767226038488 -0.08939960266468043 -7.261380042698855e-06 -1.0455303731340533e-05 3.8650456474187575e-05 1.1108442029841569e-05 3.673880853974209e-05 -1.9149760435379605e-05 3.7747966893325985e-06 -2.2952558257646792e-05 2.0472531483106335e-05 -4.017909025096083e-06</row>
        <row>-0.004481864986292321 0.00010950066753616856 -5.654379616654876e-05 -7.817012668488119e-05 0.00010392666778600291 4.785349432077033e-05 2.6833343482654532e-05 -0.011922536375150169 -0.0313650354738099 0.006794981983163629 0.11459541480268677 -0.018924895261628334 -0.019923449232188827 -1.12494638175681e-05 -3.7358040825631243e-05 2.6079742606980326e-05 2.4454538530905698e-05 -3.806688246053551e-05 -8.310441530084406e-06 1.8875539847455975e-05 -3.6836264432771526e-06 4.022239261391956e-05 -6.5464494346456035e-06</row>
        <row>-0.0008812872445900478 -0.0012197308308515781 0.000907841691031516 0.0010404595936335608 -7.522800928812342e-07 2.8143710011201807e-06 0.00015696843435659575 0.037701872661616787 -0.09525596987346663 -0.21954767226038488 -0.018924895261628334 0.6518966903704376 -8.475001860570007e-05 2.231703759454821e-06 -4.484292537510546e-06 8.385011567153707e-06 2.982329289833562e-07 -1.943532850299921e-05 -5.315561084901303e-07 -4.9072723950279795e-06 4.8887245668299554e-05 2.9695126963768445e-06 -2.60356886906594e-06</row>
        <row>-0.00507185706291363 -0.00012780056320296583 9.315796012468629e-05 -1.7093188510127654e-06 4.6075195712176203e-05 -2.0246413510065974e-05 3.5634567710872e-05 -0.006822778230182983 -0.02987377624321228 -0.08939960266468043 -0.019923449232188827 -8.475001860569996e-05 0.1622490065345946 -1.34357548177984e-05 -4.193421820246235e-05 5.184052631181907e-05 3.318544651149805e-05 -6.98734050837551e-05 -2.704835595943793e-05 1.3856567786174365e-06 -6.079954088532435e-06 7.341650270682332e-05 -9.269042379566355e-06</row>
        <row>-1.2011401634015758e-05 -1.306291500367783e-06 -9.067930099089544e-09 -3.390621187950882e-07 -0.2382011822602144 0.06312265084978888 -0.08681602379858815 1.2723716910050883e-05 -8.742025822998093e-06 -7.261380042698855e-06 -1.12494638175681e-05 2.231703759454821e-06 -1.34357548177984e-05 0.07462617298815541 0.12460139560629363 -0.18127793451109175 -0.09374994555428294 0.20632749962551072 0.108354617888912 -0.015950839108332213 0.017920687820819212 -0.21326063365701262 0.02112795515381756</row>
        <row>-4.0830918321695224e-05 -3.492816092769245e-06 -6.767519793181488e-07 -1.3838942446244472e-06 -0.5001147043420546 0.05444421027239054 -0.3603272044907396 3.2029587073735994e-05 -2.559691107496693e-05 -1.0455303731340533e-05 -3.7358040825631243e-05 -4.484292537510546e-06 -4.193421820246235e-05 0.12460139560629363 0.8390473709346216 -0.35576286082929975 -0.4691998222032072 0.3939694474608577 0.08816997590157122 -0.052803620301071226 0.14154442459709582 -0.7035754190589976 0.0899026763172089</row>
        <row>4.580190530771174e-05 3.859031305684283e-06 1.9644773141713865e-08 9.371940576788698e-07 0.6080603566820548 -0.19027755581115954 0.28427291786587044 -2.527552157387404e-05 1.922163491249846e-05 3.865045647418757e-05 2.6079742606980326e-05 8.385011567153712e-06 5.184052631181907e-05 -0.18127793451109175 -0.35576286082929975 7.942204704134281 0.9727208027511186 -5.177715433764531 -6.365670908917639 0.006583016486246562 -3.2266860393064674 4.8990162079960475 -0.17747685058209284</row>
        <row>3.200814917455474e-05 2.2394165871355247e-06 2.3497655369520014e-07 1.1831408531111453e-06 0.3181184384036335 -0.11181441534536299 0.30947564200698036 -1.8531512860557654e-05 4.767797345600195e-05 1.110844202984157e-05 2.4454538530905698e-05 2.982329289833565e-07 3.318544651149805e-05 -0.09374994555428294 -0.4691998222032072 0.9727208027511186 0.6508010710976091 -0.7535736655954491 -0.7275166649955834 0.027613913519483193 -0.37391543835855445 0.8679317309591049 -0.07782418292571404</row>
        <row>-5.919313970292617e-05 -4.908698790031478e-06 -5.844829622061731e-08 -1.8304754814666497e-06 -0.7677845357317836 0.24746432473266616 -0.5317713057507416 2.596109955979734e-05 -2.2084232063556425e-05 3.673880853974209e-05 -3.806688246053551e-05 -1.943532850299921e-05 -6.98734050837551e-05 0.20632749962551072 0.3939694474608577 -5.177715433764531 -0.7535736655954491 4.555044800349237 4.16459600958517 -0.02091567535262953 1.6954580869601426 -3.4931254666510347 0.1872208394033254</row>
        <row>-2.2158813962238716e-05 -2.246849538829242e-06 1.1701993705159136e-07 -5.531631373356091e-07 -0.37309975531068706 0.10857884338341905 -0.18139403244386743 1.1213102878072778e-05 -5.806560060201701e-07 -1.914976043537961e-05 -8.310441530084406e-06 -5.315561084901336e-07 -2.7048355959437926e-05 0.108354617888912 0.08816997590157122 -6.365670908917639 -0.7275166649955834 4.16459600958517 5.6177756152906 0.013641364861027724 2.6679251523335368 -3.884629641780482 0.09942288059203674</row>
        <row>3.7868856163078126e-06 4.1791746444839154e-07 -4.102606643089569e-07 1.469741441596852e-07 0.0635224030927749 -0.12578834038597453 0.03542544021724094 -5.966242489799567e-06 -8.817884626938117e-07 3.7747966893325985e-06 1.8875539847455975e-05 -4.9072723950279795e-06 1.3856567786174365e-06 -0.015950839108332213 -0.052803620301071226 0.006583016486246562 0.027613913519483193 -0.02091567535262953 0.013641364861027724 0.0740921116104422 -0.0033887288578549083 0.051424557399689035 -0.008916462477370974</row>
        <row>-2.665898569517214e-06 -1.3158186659094125e-07 7.655329389824747e-08 -6.250533397410226e-07 -0.013323183431600525 0.013368713908104329 -0.1684064061702069 3.0060615060322205e-06 -3.493830007186821e-06 -2.2952558257646795e-05 -3.6836264432771526e-06 4.8887245668299554e-05 -6.079954088532435e-06 0.017920687820819212 0.14154442459709582 -3.2266860393064674 -0.37391543835855445 1.6954580869601426 2.6679251523335368 -0.0033887288578549083 2.0482362094407374 -2.056353839524202 0.04492290874614448</row>
        <row>6.030083268365947e-05 5.102620262232245e-06 -4.2672686071385496e-07 1.9778886261760102e-06 0.7954052381106238 -0.36221303861287896 0.5486904098785259 -2.952294924213161e-05 2.637695688127687e-05 2.0472531483106335e-05 4.022239261391956e-05 2.969512696376847e-06 7.341650270682332e-05 -0.21326063365701262 -0.7035754190589976 4.8990162079960475 0.8679317309591049 -3.4931254666510347 -3.884629641780482 0.051424557399689035 -2.056353839524202 3.898868735351444 -0.19176394152151738</row>
        <row>-8.207756050477227e-06 -6.071670694173452e-07 -1.826566014260257e-08 -8.474808975788976e-07 -0.08508915019781162 0.03550556844470773 -0.21527342800960325 4.21390996278627e-06 -3.7051265931565903e-06 -4.017909025096083e-06 -6.5464494346456035e-06 -2.60356886906594e-06 -9.269042379566355e-06 0.02112795515381756 0.0899026763172089 -0.17747685058209284 -0.07782418292571404 0.1872208394033254 0.09942288059203674 -0.008916462477370974 0.04492290874614448 -0.19176394152151738 0.11144025699526233</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="13.216867896315943" rms-held-out="13.950205596780142" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.737360539508988" rms-held-out="15.422427915934092" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.5035483884918355" rms-held-out="4.521420264420231" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="0.670269380602182" rms="4.455472594750508" flagged="false"/>
        <position-residual position="S02" samples="200" mean="-0.3806964904247234" rms="4.201051037278849" flagged="false"/>
        <position-residual position="S03" samples="200" mean="-0.36295394198537423" rms="4.417704218709389" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.43301191246643134" rms="4.382039972015069" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9757349212130588" rms="4.476765979641403" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.5279924197876498" rms="4.683842012211047" flagged="false"/>
        <position-residual position="S07" samples="200" mean="1.0889582425813895" rms="4.2244058817881065" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.8117007274182271" rms="4.427169871474472" flagged="false"/>
        <position-residual position="S09" samples="200" mean="1.392288174008566" rms="4.627033753873437" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.23418214479030652" rms="4.555868882764141" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.8175708424226187" rms="4.5062203765883035" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.33095882261516074" rms="4.42228829253214" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-1.2015666059055334" rms="4.78151255445673" flagged="false"/>
        <position-residual position="S14" samples="200" mean="-1.044813555088881" rms="4.6261226059084795" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.3387161577690976" rms="4.199122364915536" flagged="false"/>
        <position-residual position="S16" samples="200" mean="-0.038036876870041425" rms="4.371752715330775" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.4861081697486451" rms="4.617388455901927" flagged="false"/>
        <position-residual position="S18" samples="200" mean="0.10189535032790609" rms="4.278102109863494" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.6463908863927035" rms="4.576439246620842" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.10560370540217878" rms="4.340628081579284" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.09038656585196847" rms="4.4993271420609675" flagged="false"/>
        <position-residual position="S22" samples="200" mean="0.13910896938880768" rms="4.7089012843087295" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.1198961495728712" rms="4.918266980012614" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.9145993860794537" rms="4.419871834908441" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.022681872265820857" rms="4.491852700776553" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.244271939902319" rms="4.503120093584056" flagged="false"/>
        <position-residual position="D003" samples="360" mean="0.31146439000440296" rms="4.758948491474203" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.225029742156039" rms="4.488744081226843" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.14539117951062508" rms="4.688313024946787" flagged="false"/>
        <position-residual position="D006" samples="120" mean="-0.7946850743610412" rms="4.075855636852194" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.1847823392599821" rms="4.5563808206654475" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.22413563396548852" rms="4.439814740521748" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="-0.09182652514755318" rms="4.5926264072183445" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.5080036756808113" rms="4.474775510599737" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.03440678386687068" rms="4.531515207047287" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.4999404312693514" rms="4.73309482301837" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.9133037390711252" rms="4.450083190173664" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-0.4933072518033441" rms="3.8525433289332183" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.17248518689302728" rms="4.698643648441832" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.011608330416493118" rms="4.7854010118306" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.974546830100735" rms="4.531473875234495" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.34420410918755806" rms="4.467034085036434" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.4181012006738456" rms="4.490431790054605" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.22216969774308382" rms="4.5200264201142115" flagged="false"/>
        <position-residual position="D021" samples="120" mean="1.8864147530985065" rms="4.99095049651567" flagged="false"/>
        <position-residual position="D022" samples="120" mean="-1.5885700902435929" rms="4.702968799745156" flagged="false"/>
        <position-residual position="D023" samples="60" mean="1.714133299072273" rms="4.124308302273925" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-1.9139983878703788" rms="4.628898915295063" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="0.3016674781283655" rms="4.410711028540639" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.46368148475448834" rms="4.609725942818251" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.026397307112347335" rms="4.608841220777786" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.010279525129590183" rms="4.365351297922306" flagged="false"/>
        <position-residual position="D029" samples="120" mean="0.9801942870835774" rms="4.6017175641511745" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.3506640614941716" rms="4.133609946876034" flagged="false"/>
        <position-residual position="D031" samples="60" mean="1.6234467930626124" rms="5.100379289392039" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-2.560107904020697" rms="5.456549085901202" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.04454779714750057" rms="4.435366787517305" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.07653311966276721" rms="4.508216645125902" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.35711487927542684" rms="4.478763156998632" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.04856205394266233" rms="4.466431119557787" flagged="false"/>
        <position-residual position="D037" samples="120" mean="1.39757867804731" rms="5.407412176977643" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.7139290308712987" rms="4.813385617102566" flagged="false"/>
        <position-residual position="D039" samples="60" mean="2.1447513214675666" rms="5.404512541332373" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-2.5576499005706523" rms="5.362831847806564" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="0.3965554261265296" rms="4.309169391870584" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="-0.567986731680783" rms="4.475075955319025" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.9738330621277704" rms="4.2224242253362005" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.8038221481666845" rms="4.326516976396633" flagged="false"/>
        <position-residual position="D045" samples="120" mean="1.0112551395737839" rms="4.6529732484079815" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-1.2272335820452511" rms="4.375197622611174" flagged="false"/>
        <position-residual position="D047" samples="60" mean="2.009241225969575" rms="5.074324655173753" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-2.621683746400848" rms="5.085231982637146" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.10045370104489848" rms="4.454611828322578" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="-0.632600731390994" rms="4.509754288619965" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.5588143690838479" rms="4.202865854887775" flagged="false"/>
        <position-residual position="D052" samples="360" mean="1.1542614172940375" rms="5.02838005392622" flagged="false"/>
        <position-residual position="D053" samples="120" mean="-0.44580407987814397" rms="4.0962017019888695" flagged="false"/>
        <position-residual position="D054" samples="120" mean="0.7677970963704865" rms="4.827493563668652" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.016111645789351314" rms="4.431607805300818" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.36605269461870193" rms="4.690849451690449" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4103374389146497" rms="4.615009965555247" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.3924891682800613" rms="4.5328601590584325" flagged="false"/>
        <position-residual position="D059" samples="360" mean="1.0306547360075555" rms="4.5228007202997755" flagged="false"/>
        <position-residual position="D060" samples="360" mean="-0.6762896876705575" rms="4.3885980318591935" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.4955333758966276" rms="4.312140781913111" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-0.09474367636400416" rms="3.763886972735398" flagged="false"/>
        <position-residual position="D063" samples="60" mean="0.1471362624932624" rms="4.387588467840743" flagged="false"/>
        <position-residual position="D064" samples="60" mean="0.34366996820799045" rms="4.415528227836099" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.13636294012212602" rms="4.5220951168813" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.02301428971986752" rms="4.539792222374891" flagged="false"/>
        <position-residual position="D067" samples="360" mean="-0.22916456608800218" rms="4.709153699546992" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.10334554137807572" rms="4.2685079284608705" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.2532774875871837" rms="4.706991569431641" flagged="false"/>
        <position-residual position="D070" samples="120" mean="-1.128808835244854" rms="5.123520345577171" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.6913285906193778" rms="4.758140076249314" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.9012662886816543" rms="3.2326629015702335" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.6201980878940958" rms="4.420659111599193" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.25038124578350107" rms="4.496337138418796" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.4580933856050251" rms="4.358689025838447" flagged="false"/>
        <position-residual position="D076" samples="360" mean="-0.44429715028672945" rms="4.548382409457009" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.2084853026899509" rms="4.163030351375841" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.581906434163102" rms="4.223891198237072" flagged="false"/>
        <position-residual position="D079" samples="60" mean="0.1347656337893568" rms="4.019205531104033" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.3568296216544695" rms="4.712442902201075" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.14559619898500387" rms="4.471379046000831" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.6525377125853993" rms="4.577177936405643" flagged="false"/>
        <position-residual position="D083" samples="360" mean="0.6063429191781324" rms="4.287298850108969" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.32089973340771394" rms="4.3440976924516645" flagged="false"/>
        <position-residual position="D085" samples="120" mean="0.45282964446232654" rms="4.265748208375641" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.6014246800041292" rms="4.432264573071473" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.1795023693703115" rms="4.37178409579571" flagged="false"/>
        <position-residual position="D088" samples="60" mean="0.09058013698086143" rms="4.483420094309761" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.4634890552880204" rms="4.547252158121391" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="-0.15741722810826264" rms="4.5454084942607285" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.18036734280018507" rms="4.217239689032465" flagged="false"/>
        <position-residual position="D092" samples="360" mean="0.29322827663307294" rms="4.306083488517907" flagged="false"/>
        <position-residual position="D093" samples="120" mean="1.011046200601669" rms="4.193572973340162" flagged="false"/>
        <position-residual position="D094" samples="120" mean="-0.8301084178694538" rms="4.284959524189407" flagged="false"/>
        <position-residual position="D095" samples="60" mean="-0.5311436304510835" rms="4.507435866517919" flagged="false"/>
        <position-residual position="D096" samples="60" mean="-0.07459711878144049" rms="4.57400299565391" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="-0.2868999307793274" rms="4.509861876039482" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="0.48304236087460595" rms="4.614283972880489" flagged="false"/>
        <position-residual position="D099" samples="360" mean="-0.4743018208537251" rms="4.77625330002121" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.4445089856017148" rms="4.316868541028196" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.021987094456562772" rms="4.691588594192612" flagged="false"/>
        <position-residual position="D102" samples="120" mean="0.23252707306528464" rms="4.719020141959273" flagged="false"/>
        <position-residual position="D103" samples="60" mean="0.4768455278244801" rms="3.9579137287987067" flagged="false"/>
        <position-residual position="D104" samples="60" mean="0.4220154269132763" rms="4.503612509189318" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="3.6656530377541872e-06" sigma="5.747036980592041e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.000876119253568e-06" sigma="3.934169563786015e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="0.00038740546194106353" sigma="4.906016020835093e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.00019641425358462534" sigma="8.56065401885311e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="4.928876219795113e-07" sigma="9.036293929337951e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="2.9691947600268996e-07" sigma="9.160505534716138e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-3.833407299912732e-07" sigma="9.65743174716432e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="3.141870317718883" sigma="1.2101623217795155e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7857855881337259" sigma="4.906362895069585e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.497042728513304" noise-sigma="4.444320995633394" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.6187902772414627" bias-instability-data="0.6187902772414627" quantisation-floor="1.3612115373404845e-170" adequacy-chi2="36.9684135355275" adequacy-dof="105" adequacy-p="0.9999999999217175" adequate="true">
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
      <coefficients>1.471867833157062 0.015354168846246656 -0.14951299936077084 0.07133935241885558 47.935229420377745 -99.02646313987796 200064.50787692983 -0.05514510791518539 0.13485921934067938 0.09508109069609763 -0.14796232427529238 -0.03819019482710005 -8.550759230714254 -0.2285617454605455 -0.3380729177144051 0.11000499272471799 0.4100771077716652 -0.24273517961966481 -0.17786559756742762 -0.09077581013069373 -0.7121785726127202 0.44978733385142317 41.13406718455923</coefficients>
      <covariance>
        <row>0.012321767977478857 0.0008319204623252303 0.00023460668309808978 0.00033643190569443556 -1.6264469548721064e-05 2.7506434477754605e-06 -1.4616752687026625e-05 -0.003983901123756508 0.0019800196772777803 0.004153063814439504 -0.0038095423535609487 -0.000520592009451496 -0.004561851154014474 -2.7515864109848127e-06 -7.829738438080128e-07 3.761239675770166e-06 1.1268002130552809e-05 -8.777107845579342e-06 -4.845400860989806e-06 -6.690808740930268e-07 -6.158488265371571e-06 8.008506034843365e-06 1.5808807958652038e-06</row>
        <row>0.0008319204623252303 0.0003496615289291188 -1.3642349989459875e-06 -2.3755177940025635e-05 6.931483211645979e-07 2.9190828997110335e-08 -5.880766155700584e-06 0.00025321909936431723 0.00033768080681769634 0.0008828158645709086 0.0002075188882923602 -0.0008689010315414089 -0.0002604507738153585 -6.758660589735594e-07 -2.726898041035845e-08 4.3010276774037604e-07 2.771346959778659e-07 -5.549770879758087e-07 -9.565167081469173e-07 -3.061261435010549e-09 -3.8116154336371123e-07 7.096812009078652e-07 1.6486020379224959e-07</row>
        <row>0.00023460668309808978 -1.3642349989459875e-06 0.0002937809251305424 -6.573775824461466e-07 -1.2023212231518647e-06 3.4745458869406404e-06 2.458874738233242e-07 -6.493614466916917e-05 0.0016220090527569089 -0.00038412952106796035 1.784743866109458e-05 0.0008317147004349983 1.0544388983863413e-05 -1.3979908819934303e-07 -5.678325223556616e-07 3.9021682207018957e-07 7.394644433014233e-07 -8.423761114354743e-07 -3.5642110430591145e-07 -5.286211136508695e-07 -4.312390649029689e-07 2.9054357057177147e-08 6.301512241612604e-08</row>
        <row>0.00033643190569443556 -2.3755177940025635e-05 -6.573775824461466e-07 0.00031629725645975404 -2.860267851308771e-07 3.17145063573262e-06 1.2643732924659448e-05 -0.00020267869425126946 -0.00018602462249062818 0.0017980507071299946 -4.375309175911166e-05 0.0008796747439764972 -5.378036946147986e-05 9.958368257489505e-08 8.265462529659694e-09 -6.205244129918865e-07 5.984744528708368e-08 -1.2380450016560918e-07 -4.996779527997116e-08 -1.4649873030258493e-09 -4.344646457055399e-07 -9.028600362052104e-08 -4.5424904233948456e-07</row>
        <row>-1.6264469548721064e-05 6.931483211645979e-07 -1.2023212231518647e-06 -2.860267851308771e-07 1.8543406764172476 -0.2845659476171109 0.3771561010297031 6.0733612575384424e-06 -3.653805937125831e-05 -0.0001323077851456253 8.294621717970531e-06 4.426058697015185e-05 -1.2659352660587978e-05 0.14046448372407616 0.07041417778740205 -0.15255584617384393 -1.0770804732184993 0.6822570222625945 0.2082703656094133 0.07177561031854394 0.5896557426008919 -0.6105142330217354 -0.0930449157260985</row>
        <row>2.7506434477754605e-06 2.9190828997110335e-08 3.4745458869406404e-06 3.17145063573262e-06 -0.2845659476171109 4.687400651828373 -0.08542877086325025 -1.348030896918092e-07 2.351922691750107e-05 1.844042712136419e-05 -5.357212506452732e-07 -0.0003530758530123482 3.3625708447790297e-06 -0.03660444741941062 -0.11269938792039008 0.03959924024318194 0.17944596494258608 -0.12675491084519755 -0.05490615678937862 -0.12375135703819058 -0.0992979715111638 0.0058209422731738195 0.021725326548964044</row>
        <row>-1.4616752687026625e-05 -5.880766155700584e-06 2.458874738233242e-07 1.2643732924659448e-05 0.3771561010297031 -0.08542877086325025 2.559244346324807 -4.133216675087448e-06 -1.156441884404085e-05 -1.410147651421386e-05 -3.930957192823821e-06 2.9267006234835896e-05 -0.000170730289353617 0.10363613505365908 0.021388553351921188 -0.1785283778546251 -0.2897259149044984 0.22687124911199968 0.13489599988635945 0.02188706875766201 0.08011327289596461 -0.2049858032389647 -0.13859585503521388</row>
        <row>-0.003983901123756508 0.00025321909936431723 -6.493614466916917e-05 -0.00020267869425126946 6.0733612575384424e-06 -1.348030896918092e-07 -4.133216675087448e-06 0.15634265684635307 -0.03136296986448167 -0.09840892279808114 -0.048060430060017124 0.06752164966722057 -0.0073954664896489315 -1.3965097298603057e-06 2.635164732837679e-06 -3.7483528544475405e-05 -1.0751582005687202e-05 1.2741181530395554e-05 2.507765008083109e-05 4.044462985102809e-08 1.8758911957875646e-05 -2.295628610084333e-05 1.3305422049611412e-06</row>
        <row>0.0019800196772777803 0.00033768080681769634 0.0016220090527569089 -0.00018602462249062818 -3.653805937125831e-05 2.3519226917501072e-05 -1.156441884404085e-05 -0.03136296986448167 0.33026424786678477 0.1070722611931429 -0.0012154254118426871 -0.08715829788801092 -0.012467616070971719 -6.813784178295558e-06 -3.0249202310527022e-05 2.3736116255151933e-05 2.7592218759488937e-05 -9.276935611938067e-05 -4.703228380835018e-05 -5.686887384454486e-06 -1.7405935402867658e-05 4.337637372142634e-05 5.4092020523041205e-06</row>
        <row>0.004153063814439504 0.0008828158645709086 -0.00038412952106796035 0.0017980507071299946 -0.0001323077851456253 1.844042712136419e-05 -1.410147651421386e-05 -0.09840892279808114 0.1070722611931429 0.6608380316664534 0.02016009313531874 -0.1640964421031672 -0.049269841201494025 -2.782522986798919e-05 -1.3679324964947825e-05 1.3689984387845721e-05 0.00010050427052608657 -0.00010795021467513275 -0.0001699956823880196 -5.226026126870029e-06 -7.256966192353416e-05 0.00012027582450395298 1.5594292169188244e-05</row>
        <row>-0.0038095423535609487 0.0002075188882923602 1.784743866109458e-05 -4.375309175911166e-05 8.294621717970531e-06 -5.357212506452732e-07 -3.930957192823821e-06 -0.048060430060017124 -0.0012154254118426871 0.02016009313531874 0.14126360237014224 -0.03995874666486246 -0.014273375696736946 -8.69526526709285e-07 2.915506073520154e-08 6.940117125070382e-06 -1.1042373612718839e-05 7.89621589410015e-06 -6.441898279149547e-07 -1.4041381969893078e-07 -2.271563827240179e-05 1.2071964287747906e-06 1.4088534562143022e-06</row>
        <row>-0.000520592009451496 -0.0008689010315414089 0.0008317147004349983 0.0008796747439764972 4.426058697015185e-05 -0.0003530758530123482 2.9267006234835896e-05 0.06752164966722057 -0.08715829788801094 -0.1640964421031672 -0.03995874666486246 0.5889096597252136 -0.003506198071207295 1.1369854702731637e-05 6.364949889876008e-06 -7.026586646146306e-05 -3.579641782921024e-05 4.764001621936491e-05 0.00010040399949946143 -7.845116932629286e-07 2.9713456825354348e-05 -0.00018077041220441412 -4.591819392968646e-06</row>
        <row>-0.004561851154014474 -0.0002604507738153585 1.0544388983863413e-05 -5.378036946147985e-05 -1.2659352660587978e-05 3.3625708447790297e-06 -0.000170730289353617 -0.0073954664896489315 -0.012467616070971719 -0.049269841201494025 -0.014273375696736946 -0.0035061980712072947 0.09412139633992216 -1.991474162124483e-06 2.192318454612478e-07 -1.1976923395337078e-05 1.0086073971450353e-05 1.043943811543295e-05 1.3452319714037777e-05 -6.463162436743539e-07 -3.816077004405969e-06 -6.181282781037207e-06 -1.4405048565844207e-05</row>
        <row>-2.7515864109848127e-06 -6.758660589735594e-07 -1.3979908819934303e-07 9.958368257489505e-08 0.14046448372407616 -0.03660444741941062 0.10363613505365908 -1.3965097298603057e-06 -6.813784178295558e-06 -2.782522986798919e-05 -8.695265267092849e-07 1.1369854702731637e-05 -1.991474162124483e-06 0.13279894475134196 0.009040059287883139 -0.15177730249161786 -0.200438036631938 0.18018605121048878 0.14770231902565625 0.008961069879356336 0.15377184384835624 -0.17122517804382884 -0.026132944001723342</row>
        <row>-7.829738438080128e-07 -2.7268980410358453e-08 -5.678325223556616e-07 8.265462529659694e-09 0.07041417778740205 -0.11269938792039008 0.021388553351921184 2.635164732837679e-06 -3.0249202310527022e-05 -1.3679324964947826e-05 2.9155060735201534e-08 6.364949889876008e-06 2.1923184546124778e-07 0.009040059287883139 0.309285644524606 0.2714953528513433 -0.044389282651027394 -0.24994740260216453 -0.26771902764213523 -0.023856597128614206 0.024562017004041207 0.05393566112408841 -0.005375629541732272</row>
        <row>3.761239675770166e-06 4.301027677403761e-07 3.902168220701895e-07 -6.205244129918865e-07 -0.1525558461738439 0.039599240243181934 -0.17852837785462516 -3.7483528544475405e-05 2.3736116255151933e-05 1.368998438784572e-05 6.940117125070382e-06 -7.026586646146305e-05 -1.197692339533708e-05 -0.15177730249161786 0.2714953528513433 7.830382363488857 0.6808843187386284 -4.942031518576767 -6.350295770414551 -0.06455343160900687 -3.40633958053633 4.20916484427828 -0.008619309348781128</row>
        <row>1.1268002130552809e-05 2.771346959778659e-07 7.394644433014233e-07 5.984744528708368e-08 -1.0770804732184993 0.17944596494258608 -0.2897259149044984 -1.0751582005687202e-05 2.7592218759488937e-05 0.00010050427052608657 -1.1042373612718839e-05 -3.579641782921024e-05 1.0086073971450353e-05 -0.200438036631938 -0.044389282651027394 0.6808843187386284 0.9678012425730067 -0.7477521189711434 -0.7026277329313236 -0.04498923652337174 -0.675596949125027 0.702780569943612 0.07209665504050985</row>
        <row>-8.777107845579342e-06 -5.549770879758087e-07 -8.423761114354743e-07 -1.2380450016560908e-07 0.6822570222625945 -0.12675491084519755 0.22687124911199968 1.2741181530395554e-05 -9.276935611938068e-05 -0.00010795021467513274 7.89621589410015e-06 4.764001621936491e-05 1.043943811543295e-05 0.18018605121048878 -0.24994740260216453 -4.942031518576767 -0.7477521189711434 4.217918170615353 4.274098477760235 0.08624140463702044 2.2042067992162546 -2.967203806588212 -0.029364378472628315</row>
        <row>-4.845400860989806e-06 -9.565167081469173e-07 -3.564211043059114e-07 -4.996779527997107e-08 0.2082703656094133 -0.054906156789378616 0.13489599988635947 2.507765008083109e-05 -4.7032283808350186e-05 -0.0001699956823880196 -6.441898279149539e-07 0.00010040399949946143 1.3452319714037777e-05 0.14770231902565625 -0.26771902764213523 -6.350295770414551 -0.7026277329313236 4.274098477760235 5.670522005186386 0.06812858241251987 2.7791560953163024 -3.537653862240267 -0.0066498115347535195</row>
        <row>-6.690808740930268e-07 -3.061261435010551e-09 -5.286211136508695e-07 -1.4649873030258493e-09 0.07177561031854394 -0.12375135703819057 0.02188706875766201 4.0444629851028084e-08 -5.686887384454486e-06 -5.226026126870029e-06 -1.4041381969893075e-07 -7.845116932629286e-07 -6.463162436743539e-07 0.008961069879356336 -0.023856597128614206 -0.06455343160900687 -0.04498923652337174 0.08624140463702044 0.06812858241251987 0.08809119785571382 0.02473058538236344 -0.05279280708709636 -0.005498344830967852</row>
        <row>-6.158488265371571e-06 -3.8116154336371123e-07 -4.312390649029689e-07 -4.344646457055399e-07 0.5896557426008919 -0.09929797151116379 0.08011327289596462 1.8758911957875642e-05 -1.7405935402867658e-05 -7.256966192353416e-05 -2.271563827240179e-05 2.9713456825354344e-05 -3.816077004405969e-06 0.15377184384835624 0.02456201700404121 -3.40633958053633 -0.6755969491250271 2.2042067992162546 2.7791560953163024 0.02473058538236344 2.1870842355354725 -2.179460400589919 -0.018632794661501768</row>
        <row>8.008506034843365e-06 7.096812009078652e-07 2.9054357057177147e-08 -9.028600362052111e-08 -0.6105142330217354 0.0058209422731738125 -0.20498580323896473 -2.2956286100843325e-05 4.337637372142634e-05 0.00012027582450395298 1.2071964287747902e-06 -0.00018077041220441412 -6.181282781037207e-06 -0.17122517804382884 0.0539356611240884 4.20916484427828 0.702780569943612 -2.967203806588212 -3.537653862240267 -0.05279280708709636 -2.179460400589919 2.968949673270187 0.023868997343198056</row>
        <row>1.5808807958652038e-06 1.6486020379224959e-07 6.301512241612604e-08 -4.5424904233948456e-07 -0.0930449157260985 0.021725326548964044 -0.13859585503521388 1.3305422049611412e-06 5.4092020523041205e-06 1.5594292169188244e-05 1.4088534562143022e-06 -4.591819392968646e-06 -1.4405048565844207e-05 -0.026132944001723342 -0.005375629541732272 -0.008619309348781128 0.07209665504050985 -0.029364378472628315 -0.0066498115347535195 -0.005498344830967852 -0.018632794661501768 0.023868997343198056 0.06358616848510946</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="17.66921971276842" rms-held-out="18.89931128776357" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="17.402925734686544" rms-held-out="21.545464220548755" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.4961237292921865" rms-held-out="4.507307370558221" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="1.8114486271292503" rms="4.355148806726177" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.7000152610030652" rms="4.7549575566599085" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.05545496447692688" rms="4.720611745641144" flagged="false"/>
        <position-residual position="S04" samples="200" mean="-0.22811169769447015" rms="4.755211346157507" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.4048157352827557" rms="4.230206942873188" flagged="false"/>
        <position-residual position="S06" samples="200" mean="-0.12062396705345058" rms="4.244352146255976" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.4858093988758263" rms="4.7772152737799125" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.09624907291468698" rms="4.1498028729129945" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.03352063807477634" rms="4.326071963476443" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.2660568327321089" rms="4.267398064188933" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.9945866620914399" rms="4.3074705603648855" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.5370504960439817" rms="4.789156839705823" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.9833223278117216" rms="4.563036028826978" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.34520753063587506" rms="4.350280823028294" flagged="false"/>
        <position-residual position="S15" samples="200" mean="-0.27225630246073723" rms="4.197204247380578" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.3742138677018625" rms="4.223080749734768" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.15043763832116852" rms="4.565329285278735" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.04746586963895005" rms="4.104126339281063" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.01650366253479163" rms="4.511958817506768" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.38559282919234583" rms="4.518426919838866" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.28023926699210655" rms="4.464261870316777" flagged="false"/>
        <position-residual position="S22" samples="200" mean="1.24373026615352" rms="4.505248603012524" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.8858267581622687" rms="4.362876235406669" flagged="false"/>
        <position-residual position="S24" samples="200" mean="0.7668572253290513" rms="4.239981722135058" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.20935885044736047" rms="4.543804390440155" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="0.014913042351609729" rms="4.560353870457838" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.29848521545588014" rms="4.381905744536955" flagged="false"/>
        <position-residual position="D004" samples="360" mean="-0.2972737171760471" rms="4.605308932972184" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.6153681954665444" rms="4.592458857848793" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.5383091821198533" rms="4.5693629221986525" flagged="false"/>
        <position-residual position="D007" samples="60" mean="0.2558711669300351" rms="4.331664062962181" flagged="false"/>
        <position-residual position="D008" samples="60" mean="0.030182047311043902" rms="4.168531581856691" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="-0.25294787778914696" rms="4.481696626763691" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.01544883482716397" rms="4.43961538259611" flagged="false"/>
        <position-residual position="D011" samples="360" mean="0.2626371784022066" rms="4.370344092269071" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.42469471374603174" rms="4.873842672514177" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.7509265571757382" rms="4.896861644549041" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-0.494445335349198" rms="3.962701532826448" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.8824586145660476" rms="4.043527067687683" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.4901585248241389" rms="4.840136233323633" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.822626050047619" rms="4.565949072119031" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.20948711269773845" rms="4.445729271404817" flagged="false"/>
        <position-residual position="D019" samples="360" mean="-0.10312518768500922" rms="4.377635063959586" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.3221504206746104" rms="4.504136724356534" flagged="false"/>
        <position-residual position="D021" samples="120" mean="-0.708302596313203" rms="4.901370904436999" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.29929693864117723" rms="3.8817011641777355" flagged="false"/>
        <position-residual position="D023" samples="60" mean="-0.8331340698293275" rms="4.942026770623228" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-0.668877170938913" rms="4.841740228135485" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.14674388123563809" rms="4.4437717349213965" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="-0.14797027857692058" rms="4.377873455522206" flagged="false"/>
        <position-residual position="D027" samples="360" mean="-0.010096043954938239" rms="4.429079512106201" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-1.0633179402007684" rms="4.391029837980642" flagged="false"/>
        <position-residual position="D029" samples="120" mean="0.789121996498892" rms="4.498882815122778" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.26855225949513795" rms="5.028721906172093" flagged="false"/>
        <position-residual position="D031" samples="60" mean="0.43754390177673486" rms="4.0604357856684" flagged="false"/>
        <position-residual position="D032" samples="60" mean="1.1398042274737463" rms="4.805111003134421" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.018386825595371192" rms="4.546004311640563" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.17218854951352114" rms="4.568754601501164" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.35324744530953467" rms="4.362234636515315" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.8454618472605944" rms="4.4918764781076" flagged="false"/>
        <position-residual position="D037" samples="120" mean="0.11305349387112074" rms="4.465430229486269" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.5051801872614305" rms="4.957374627177375" flagged="false"/>
        <position-residual position="D039" samples="60" mean="-0.26349123765248805" rms="4.554022903564923" flagged="false"/>
        <position-residual position="D040" samples="60" mean="0.16749389428878203" rms="4.913749199682875" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="-0.20604445614299038" rms="4.665544904339155" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="0.24531408943221322" rms="4.421018352192374" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.15417147881817073" rms="4.341640562835416" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.029114164208294824" rms="4.460264828141695" flagged="false"/>
        <position-residual position="D045" samples="120" mean="-0.3923831529682502" rms="4.8061433085369" flagged="false"/>
        <position-residual position="D046" samples="120" mean="0.35486572136869654" rms="3.9789610392025057" flagged="false"/>
        <position-residual position="D047" samples="60" mean="-0.026938727241940796" rms="4.54439564888565" flagged="false"/>
        <position-residual position="D048" samples="60" mean="0.03343986038817093" rms="4.393725812195873" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="-0.28395648899900416" rms="4.488384174123921" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="-0.11233372890653825" rms="4.554223728479038" flagged="false"/>
        <position-residual position="D051" samples="360" mean="0.2982877253726848" rms="4.491004652617768" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.04719489916867481" rms="4.459802998672063" flagged="false"/>
        <position-residual position="D053" samples="120" mean="0.6857564712009605" rms="4.174038293165001" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.7375505574844681" rms="4.815493419095805" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.6169161976137048" rms="4.635350164089436" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.25191288498177755" rms="5.371145821388091" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4946046177802117" rms="4.545517563193189" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.06737332326278533" rms="4.568320732565043" flagged="false"/>
        <position-residual position="D059" samples="360" mean="-0.015970547329658302" rms="4.389204602662459" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.26443826356278066" rms="4.507718018849695" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.5230223099032258" rms="4.514402373188627" flagged="false"/>
        <position-residual position="D062" samples="120" mean="0.14647768645208714" rms="4.5791573862172" flagged="false"/>
        <position-residual position="D063" samples="60" mean="0.530201408768562" rms="5.521887547577662" flagged="false"/>
        <position-residual position="D064" samples="60" mean="0.6175741996659099" rms="4.114536919060865" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.3082881466980325" rms="4.6246291309394545" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="-0.5306888383329351" rms="4.271618818116183" flagged="false"/>
        <position-residual position="D067" samples="360" mean="-0.5682983436636277" rms="4.573432060687335" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.3883388452231884" rms="4.635166693555958" flagged="false"/>
        <position-residual position="D069" samples="120" mean="0.4405692403088324" rms="4.43794384754645" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.7621916653006338" rms="4.888175994345437" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.374512062757276" rms="4.4360829929431755" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.2688885401003063" rms="4.4926958180316126" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="0.04453052928693069" rms="4.415321445015996" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="0.6101468210854364" rms="4.560248083493899" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.49629550384997856" rms="4.458628632404893" flagged="false"/>
        <position-residual position="D076" samples="360" mean="0.13359474908793345" rms="4.215936359708844" flagged="false"/>
        <position-residual position="D077" samples="120" mean="-0.4031567411730066" rms="4.345802888779814" flagged="false"/>
        <position-residual position="D078" samples="120" mean="0.019493392144795507" rms="4.633041569177468" flagged="false"/>
        <position-residual position="D079" samples="60" mean="-0.33874701987951994" rms="4.382195242677647" flagged="false"/>
        <position-residual position="D080" samples="60" mean="-0.4354514025035314" rms="3.779873166451051" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.23638205686074798" rms="4.589122707684043" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="-0.11527197911527765" rms="4.475638211053843" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.7525882268964779" rms="4.72682328908706" flagged="false"/>
        <position-residual position="D084" samples="360" mean="-0.21053833070618566" rms="4.399355956120424" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.13080505411198828" rms="4.73568791730397" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.10707220631593373" rms="4.377862517475378" flagged="false"/>
        <position-residual position="D087" samples="60" mean="0.6096560485020746" rms="4.816284630313959" flagged="false"/>
        <position-residual position="D088" samples="60" mean="0.588724735804135" rms="4.526626906614307" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.06501949431549292" rms="4.490566889832867" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="0.434162238792851" rms="4.461745868455501" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.005622803306323476" rms="4.336662623884731" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.14434368420188548" rms="4.588434222166089" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.3700839678058401" rms="4.517233570374893" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.17538851118297316" rms="3.986480348311008" flagged="false"/>
        <position-residual position="D095" samples="60" mean="-0.9231596956960857" rms="5.838863672209274" flagged="false"/>
        <position-residual position="D096" samples="60" mean="-0.8711735692049842" rms="4.514166558386176" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="-0.08919214204615855" rms="4.445487394394846" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.9799102396282251" rms="4.535117719450558" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.3294373298995197" rms="4.56998158706175" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.05973434336920036" rms="4.337181932315277" flagged="false"/>
        <position-residual position="D101" samples="120" mean="1.0656242107506841" rms="4.32241758654583" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.713485785832745" rms="4.070442375841803" flagged="false"/>
        <position-residual position="D103" samples="60" mean="0.2745678914070595" rms="3.789706689779649" flagged="false"/>
        <position-residual position="D104" samples="60" mean="0.7318318045581691" rms="4.246929962788338" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-7.356965142023234e-06" sigma="5.548382633738837e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998387067297351e-06" sigma="3.997037293745244e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-0.00023959886244575958" sigma="6.806181707381004e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.0004949726270973064" sigma="1.0821612850570974e-05" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-3.565816965197758e-07" sigma="8.889505247959439e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.827054295852444e-07" sigma="8.984390011556192e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="4.7417008381837623e-07" sigma="8.946372679164201e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.5703013541677993" sigma="1.0821612850570974e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5705567279618013" sigma="6.806180749840063e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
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
        <coefficients>-1.2349037473793227 -0.0382359558324383 0.0659964535132373 -0.1272716671408874 141421.4324390858 -141337.90685396353 60.06939762861545 7.3289074385794235 -14.376046928131226 -0.3885782148606766 7.127266279439959 0.004684624404031398 0.04644733843684653 12.684511594001574 -38.20181435612707 0.34369024966458156 38.92779886376367 -1.0791539869989504 0.00606774426943477 -13.006402548791986 0.15195802810353176 0.3490097849198549 -0.0015485709859351872</coefficients>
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
        <coefficients>1.0000317203574758 -0.09938871683713356 0.019292497803164454 0.1362939632762996 -107.37660572154951 -74.94464556236763 200050.59590558588 0.03245997259394974 0.2032738002591305 0.4261238040343367 0.07186212967416603 0.08191212588085117 -11.673870966282005 -0.22236989826481318 -0.01573975665520007 0.05619319191209332 0.5074561845634776 -0.28450973343191666 -0.21564069124747756 -0.11692039088423686 -0.5052760187721453 0.26689066873261125 27.414296883071135</coefficients>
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
        <coefficients>-0.7330021680883636 -0.06105201280528895 -0.07833323552061636 -0.09618646676284512 141341.7890409674 141451.3446510399 -39.2759654305815 4.808799508497372 9.627930389201051 -0.12322578114664409 4.930965197619948 -0.039819886018095024 0.007068087569090702 -11.309943015833257 -34.37444115971074 0.741506952639957 -33.38954920779249 -1.1030613603779726 -0.2127939853427263 -11.267907724094977 0.047387415602076176 0.5060327271197731 0.035359999907524364</coefficients>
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
        <coefficients>1.471867833157062 0.015354168846246656 -0.14951299936077084 0.07133935241885558 47.935229420377745 -99.02646313987796 200064.50787692983 -0.05514510791518539 0.13485921934067938 0.09508109069609763 -0.14796232427529238 -0.03819019482710005 -8.550759230714254 -0.2285617454605455 -0.3380729177144051 0.11000499272471799 0.4100771077716652 -0.24273517961966481 -0.17786559756742762 -0.09077581013069373 -0.7121785726127202 0.44978733385142317 41.13406718455923</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="15">
        <pinv>
          <row>3.537944903968455e-06 -2.1267524636211826e-09 3.5351077309180487e-06 1.7583361048515309e-09</row>
          <row>-3.5352060485042366e-06 1.1792317244437579e-09 3.537198769850022e-06 5.767069155393828e-10</row>
          <row>-1.011572497890986e-09 2.499194226614687e-06 2.063121202919618e-09 2.4993680927411534e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="7">
        <pinv>
          <row>3.5379460198561333e-06 -3.6829425501841967e-10 3.535108546622207e-06 0.0</row>
          <row>-3.535205682510422e-06 1.755978688116483e-09 3.537199037388307e-06 0.0</row>
          <row>5.745941293107813e-10 4.998735882431286e-06 3.2225951730649004e-09 0.0</row>
        </pinv>
      </mask-table>
      <mask-table mask="13">
        <pinv>
          <row>3.5379462535694022e-06 0.0 3.5351087174645696e-06 -3.6826868141512666e-10</row>
          <row>-3.5352067968246337e-06 0.0 3.5371982228343367e-06 1.7558567565382148e-09</row>
          <row>-2.5975186524312694e-09 0.0 9.038083963689067e-10 4.998388780405168e-06</row>
        </pinv>
      </mask-table>
    </masks>
    <limits step-tolerance="0.44970427285133047" false-alarm="1e-06">
      <residual-sigma>4.539230920810948 4.507770415930626 4.504468905299224 4.497042728513304</residual-sigma>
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
        <coefficients>-1.063125025705867 -0.028983160301806254 0.08215580358774618 -0.12023074753221956 141421.4676987676 -141337.82235737995 60.097730993185856</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.3171929235344544e-06" sigma-noise="5.815266035866008e-07" sigma-stand="3.276126300821827e-10" sigma-total="5.815266959983731e-07" unit="rad/s" sigma-model="9.922830362102793e-12" formula-value="5.315074494432622e-06">
            <stand-contributions>6.617444900424222e-28 2.616448002701333e-19 3.859506049193751e-11 1.1731218295670904e-18 4.9734951666088314e-11 3.1440267804916377e-10 6.71040350972334e-11 3.85950604919375e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.001474704260751e-06" sigma-noise="4.360170870012093e-12" sigma-stand="3.726213532484656e-11" sigma-total="3.809054834506321e-11" unit="rad/s per reading unit" sigma-model="9.333643821824685e-12" formula-value="4.999482181712049e-06">
            <stand-contributions>1.1107161545511847e-32 2.461386092563293e-19 3.630340847551375e-11 1.1033946434513377e-18 9.408270669693374e-20 6.355700994627215e-12 4.117639156685255e-12 3.630340847551374e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="3.9317655100354966e-07" sigma-noise="1.0261643039792175e-07" sigma-stand="5.662255070274856e-11" sigma-total="1.0261644626788584e-07" unit="rad/s/(m/s^2)" sigma-model="1.2365638608516371e-11" formula-value="3.905741699720086e-07">
            <stand-contributions>8.011323923817582e-13 8.421832823504841e-12 4.7432989182167277e-11 2.0267884031257544e-11 7.600455307605565e-12 1.735676907819908e-11 9.609648415194453e-12 4.743298918216727e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-5.58262553059549e-07" sigma-noise="1.0261643038792707e-07" sigma-stand="4.003063590075285e-11" sigma-total="1.026164384545321e-07" unit="rad/s/(m/s^2)" sigma-model="1.2325249852816103e-11" formula-value="-5.580172214488181e-07">
            <stand-contributions>1.1375098885429378e-12 3.921262403325243e-21 6.514006294718751e-12 8.145069352091876e-20 9.309552314499093e-12 3.480204314233857e-11 1.613850395503893e-11 6.51400629471875e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="2.9190079817475576e-07" sigma-noise="1.0261643041703853e-07" sigma-stand="5.165367992560337e-11" sigma-total="1.0261644360299766e-07" unit="rad/s/(m/s^2)" sigma-model="1.2034253785554834e-11" formula-value="2.9180891115494566e-07">
            <stand-contributions>5.94773986859088e-13 1.7651194741952203e-20 5.776736832688403e-12 1.8470664333449339e-19 9.307687010505135e-12 4.774859072791752e-11 1.6354924165371692e-11 5.776736832688402e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.0004252062637508658" sigma-noise="1.2332437434814502e-06" sigma-stand="1.133395481797648e-05" sigma-total="1.1567239515589365e-05" unit="rad" sigma-model="2.709666167563752e-06" formula-value="0.00042498665286494486">
            <stand-contributions>8.999725064576942e-27 9.434944075451106e-15 1.1213067923163092e-06 6.750766274970858e-14 2.1030103124144765e-13 3.895608518342984e-06 1.0583612987823493e-05 1.1213067923163091e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7851023904161711" sigma-noise="8.717770513360124e-07" sigma-stand="7.258701861221316e-06" sigma-total="7.407157604811156e-06" unit="rad" sigma-model="1.77263371246582e-06" formula-value="0.7851074997769949">
            <stand-contributions>2.6469779601696887e-27 5.467005669963089e-16 7.86591162574095e-07 4.218309365683452e-16 8.643527498714446e-14 7.165707275076737e-06 8.46450851733312e-07 7.865911625740949e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>1.0316666871736693 -0.12336023219547562 0.033478636164880435 0.11719256109620482 -107.3295152489301 -74.89673124846638 200050.5984487302</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-5.157027643960089e-06" sigma-noise="6.066972749674594e-07" sigma-stand="1.3869949281265014e-10" sigma-total="6.066972909776679e-07" unit="rad/s" sigma-model="9.886721927254887e-12" formula-value="-5.153929441956819e-06">
            <stand-contributions>3.308722450212111e-28 2.4785364038937275e-19 3.746406975265438e-11 1.3614584076409434e-18 4.9734951668754685e-11 9.193083565390954e-11 8.303681868491125e-11 3.746406975265438e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.998734288967075e-06" sigma-noise="4.734880014013815e-12" sigma-stand="3.8967302215025234e-11" sigma-total="3.9856796335966357e-11" unit="rad/s per reading unit" sigma-model="9.583252011516775e-12" formula-value="4.995731284610809e-06">
            <stand-contributions>1.2116903504194743e-32 2.4023905458431283e-19 3.631412292363747e-11 1.319685223204309e-18 6.168958095687863e-20 1.1841709852326744e-11 6.806017245073176e-12 3.6314122923637464e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.860825312049128e-07" sigma-noise="1.0705805767898606e-07" sigma-stand="5.0348561837846547e-11" sigma-total="1.0705806970312998e-07" unit="rad/s/(m/s^2)" sigma-model="1.0877286160815442e-11" formula-value="-5.894222546880216e-07">
            <stand-contributions>1.194195582516082e-12 8.421832874135116e-12 4.038748276607893e-11 2.026788406306652e-11 9.944830516479988e-15 1.5057821821176183e-11 1.3328121922323444e-11 4.038748276607893e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="5.543015632431298e-07" sigma-noise="1.0705805767856965e-07" sigma-stand="3.123238602542683e-11" sigma-total="1.0705806237611579e-07" unit="rad/s/(m/s^2)" sigma-model="1.0333498962836816e-11" formula-value="5.539772538277272e-07">
            <stand-contributions>1.1294390174807436e-12 1.9080612263799867e-20 5.872190767767748e-12 7.18288084004114e-20 1.0748666667854998e-11 2.0983633330061823e-11 1.9583466261689818e-11 5.872190767767747e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="3.1732163076503155e-07" sigma-noise="1.0705805767770831e-07" sigma-stand="3.5612972200188207e-11" sigma-total="1.0705806370232024e-07" unit="rad/s/(m/s^2)" sigma-model="9.798262254677735e-12" formula-value="3.1715803983118115e-07">
            <stand-contributions>6.465712071597459e-13 4.635616057679926e-20 5.0530226708760625e-12 1.5511749025056747e-19 1.0748664509368305e-11 2.7631239171364355e-11 1.9054086155778894e-11 5.053022670876062e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5704219378736441" sigma-noise="9.472159194218229e-07" sigma-stand="1.0647413074816824e-05" sigma-total="1.0760791894729685e-05" unit="rad" sigma-model="1.8083712421321536e-06" formula-value="1.5704196006256002">
            <stand-contributions>1.3565762045869655e-27 2.0219995727974173e-15 8.04115206778896e-07 2.6378747672108335e-15 1.2734350538266303e-13 1.3226641427096967e-06 1.0533987728915364e-05 8.041152067788958e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5713328385487282" sigma-noise="9.47215783096208e-07" sigma-stand="6.125921220931077e-06" sigma-total="6.327924698512196e-06" unit="rad" sigma-model="1.8343596598954384e-06" formula-value="1.5713373891922071">
            <stand-contributions>1.0836066024444663e-26 1.3661297052820852e-14 8.197900130626352e-07 5.817753458101241e-14 6.141108163403474e-14 5.892977195106447e-06 1.4563496698377876e-06 8.19790013062635e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.5639583506095756 -0.022277106123986916 -0.1240573910039743 -0.12275121868684402 141341.81294168122 141451.27835230174 -39.26743358175395</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="2.820286271023008e-06" sigma-noise="7.492967840741959e-07" sigma-stand="3.2847453424051413e-10" sigma-total="7.492968561951376e-07" unit="rad/s" sigma-model="6.255468348510734e-12" formula-value="2.8212742282644218e-06">
            <stand-contributions>1.0587911840678755e-27 1.158901002940027e-19 2.046893912916303e-11 5.105603199307625e-19 4.973495166631016e-11 3.165656160832637e-10 6.917367777798189e-11 2.046893912916303e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.000876869674145e-06" sigma-noise="5.317727357543171e-12" sigma-stand="3.8502998876315226e-11" sigma-total="3.97025935015967e-11" unit="rad/s per reading unit" sigma-model="1.1092074905748845e-11" formula-value="5.002628849526862e-06">
            <stand-contributions>2.4738677987730935e-32 2.0544191515521783e-19 3.6295127286507174e-11 9.054411655967166e-19 8.376405859775529e-20 1.1577574724535246e-11 4.234508067785255e-12 3.629512728650717e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="5.174800319804755e-07" sigma-noise="1.322212273864517e-07" sigma-stand="5.963016380439878e-11" sigma-total="1.3222124114839306e-07" unit="rad/s/(m/s^2)" sigma-model="1.5075718007647363e-11" formula-value="5.198135495213655e-07">
            <stand-contributions>1.0544118538406024e-12 8.421832869239735e-12 4.8374796560902016e-11 2.026788379996749e-11 7.600453966893804e-12 2.3587928799081428e-11 9.759653226952744e-12 4.837479656090201e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.799204801054292e-07" sigma-noise="1.322212274141484e-07" sigma-stand="4.8336637667475794e-11" sigma-total="1.3222123664227336e-07" unit="rad/s/(m/s^2)" sigma-model="1.6178548639447314e-11" formula-value="1.7998340453408425e-07">
            <stand-contributions>3.666040721335781e-13 3.8831632267338766e-20 6.409286894086868e-12 2.0789462105078928e-19 9.309229552716134e-12 4.384753438516481e-11 1.6897880572786057e-11 6.409286894086867e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.884574611611971e-07" sigma-noise="1.3222122737921232e-07" sigma-stand="3.065129905407316e-11" sigma-total="1.3222123135602144e-07" unit="rad/s/(m/s^2)" sigma-model="1.613734191842243e-11" formula-value="-6.886917370682177e-07">
            <stand-contributions>1.4027936597576022e-12 2.1630428611446596e-20 8.788459035454569e-12 1.345749513632222e-19 9.308010919560687e-12 2.215358624743225e-11 1.6795965896882735e-11 8.788459035454568e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.141870257532511" sigma-noise="1.5032349014117024e-06" sigma-stand="1.181287591003879e-05" sigma-total="1.2193396662304341e-05" unit="rad" sigma-model="3.400173852982791e-06" formula-value="3.141869257649609">
            <stand-contributions>1.1183481881716935e-26 1.3693022882763605e-14 1.4922494929817472e-06 7.11734606903022e-14 1.2094416554172945e-13 5.028830906773191e-06 1.0583280226010277e-05 1.492249492981747e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.785785269224323" sigma-noise="1.063358986059113e-06" sigma-stand="4.809794909058201e-06" sigma-total="5.235958854650309e-06" unit="rad" sigma-model="2.3407381200348263e-06" formula-value="0.7857860569463284">
            <stand-contributions>7.543887186483614e-27 1.2843722317227635e-15 9.779963790021179e-07 6.6306491437685675e-15 8.740399254576156e-14 4.635701593708469e-06 8.236237701622478e-07 9.779963790021178e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>1.757291682182878 -0.003398293344575523 -0.17966092952245302 0.10804488416009286 48.008996448450944 -98.9622437112955 200064.46363903227</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-8.78362596052934e-06" sigma-noise="7.016707302106296e-07" sigma-stand="1.4109389185849302e-10" sigma-total="7.016707447162456e-07" unit="rad/s" sigma-model="2.0162025809755617e-11" formula-value="-8.775711245571919e-06">
            <stand-contributions>0.0 4.2566749847150477e-19 6.375733064256815e-11 2.3091556790369946e-18 4.9734951669437044e-11 7.847234881764353e-11 8.467800299065008e-11 6.375733064256814e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.998388172883439e-06" sigma-noise="4.929524767760337e-12" sigma-stand="3.893863837382897e-11" sigma-total="4.021424482391407e-11" unit="rad/s per reading unit" sigma-model="1.1473351840698404e-11" formula-value="4.993884289122136e-06">
            <stand-contributions>5.099196891348621e-32 2.4222333669299793e-19 3.628158727050022e-11 1.3140566385610209e-18 6.171530545707668e-20 1.184881600641556e-11 6.804851727873415e-12 3.628158727050021e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.404903181065149e-07" sigma-noise="1.2381711371955697e-07" sigma-stand="5.154010794096565e-11" sigma-total="1.2381712471485375e-07" unit="rad/s/(m/s^2)" sigma-model="1.3045739299203592e-11" formula-value="-5.455384951462344e-07">
            <stand-contributions>1.1012973700965717e-12 8.421832875966366e-12 4.0657352924520055e-11 2.0267884037423817e-11 8.357248877568644e-15 1.7795927594428455e-11 1.368246393150091e-11 4.065735292452005e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-6.227009499169553e-07" sigma-noise="1.2381711371790832e-07" sigma-stand="3.2731134897194635e-11" sigma-total="1.238171182859399e-07" unit="rad/s/(m/s^2)" sigma-model="1.2729094317540494e-11" formula-value="-6.221252923327146e-07">
            <stand-contributions>1.2688088861658983e-12 7.58360162861349e-20 6.502631135552157e-12 3.8483232627705414e-19 1.0748665625791374e-11 2.2732602068086023e-11 1.986719034855754e-11 6.502631135552157e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="6.46906190729487e-07" sigma-noise="1.238171137180385e-07" sigma-stand="3.565448039981164e-11" sigma-total="1.2381711901415862e-07" unit="rad/s/(m/s^2)" sigma-model="1.1764214567202035e-11" formula-value="6.463500559138833e-07">
            <stand-contributions>1.3181292294845035e-12 2.832958399118235e-20 6.4713529149809166e-12 7.689482701676965e-20 1.0748666902619375e-11 2.727390129480287e-11 1.917831544367444e-11 6.471352914980916e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.570301675051954" sigma-noise="9.862229061030715e-07" sigma-stand="1.0647694858770276e-05" sigma-total="1.0809584295073517e-05" unit="rad" sigma-model="2.16064385050932e-06" formula-value="1.570300132265671">
            <stand-contributions>3.970466940254533e-27 1.7699245940133637e-15 8.043161541064511e-07 3.261976190721588e-15 1.2729750848877536e-13 1.324325068218032e-06 1.0534048376510244e-05 8.04316154106451e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5705563591925538" sigma-noise="9.8622287770752e-07" sigma-stand="6.1199396867512325e-06" sigma-total="6.407918022069728e-06" unit="rad" sigma-model="2.1932165244605414e-06" formula-value="1.5705615822081578">
            <stand-contributions>5.9557004103818e-28 1.3299021063756419e-14 8.203876074599704e-07 5.90967211594318e-14 6.143383167535511e-14 5.88660973855489e-06 1.4566129790321308e-06 8.203876074599703e-08</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.04584871011181739"/>
      <normalised-error channel="G1" parameter="beta" value="0.6316374763299962"/>
      <normalised-error channel="G1" parameter="tau" value="0.008090482846154571"/>
      <normalised-error channel="G1" parameter="rho" value="0.008090482007050492"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.008090482065541608"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.9979259972570981"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.29172535196096433"/>
      <normalised-error channel="G2" parameter="mu" value="0.047833209365531835"/>
      <normalised-error channel="G2" parameter="beta" value="0.630845437009471"/>
      <normalised-error channel="G2" parameter="tau" value="0.008440669140580939"/>
      <normalised-error channel="G2" parameter="rho" value="0.00844066866257175"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.008440668657388514"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.909624660569404"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.9096243483626306"/>
      <normalised-error channel="G3" parameter="mu" value="0.059076039839882556"/>
      <normalised-error channel="G3" parameter="beta" value="0.6334590736333895"/>
      <normalised-error channel="G3" parameter="tau" value="0.010424583077733269"/>
      <normalised-error channel="G3" parameter="rho" value="0.010424582471531075"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.010424582425822948"/>
      <normalised-error channel="G3" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.2954588550478208"/>
      <normalised-error channel="G4" parameter="mu" value="0.055321103576150193"/>
      <normalised-error channel="G4" parameter="beta" value="0.6312167566238519"/>
      <normalised-error channel="G4" parameter="tau" value="0.009761985996015951"/>
      <normalised-error channel="G4" parameter="rho" value="0.00976198558753295"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.009761985588232025"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.9098822822182444"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.9098821423748129"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.00013977913261738014" sigma-channel="0.16896456839798993" sigma-noise="0.2990159518136188" total="0.34345244845703066">
        <stand>7.651089236081011e-07 1.1693936518358548e-05 0.0 2.811679739267541e-05 8.435320757945492e-05 6.617696592320302e-05 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 5.8429458247276604e-05 0.09872822020885953 0.07526546502955135 0.0711464162105711 6.714082783115929e-05 6.26754124849112e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00016699880928859712" sigma-channel="0.17366736532016938" sigma-noise="0.34422809656423803" total="0.3855559156984754">
        <stand>1.989237158272112e-06 1.1248395884821644e-05 0.0 5.8485313686084405e-05 4.472841988970333e-08 0.0001560050733506219 4.472841988970333e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 8.06171089588956e-05 7.716497485555923e-05 0.10435110505495407 0.10405541987127213 3.313110192466707e-08 7.220512696486433e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00014204246449538909" sigma-channel="0.21447755263233537" sigma-noise="0.3302689828720116" total="0.3937997483576278">
        <stand>1.2204331998208919e-06 1.1681762448311986e-05 0.0 2.812998641841983e-05 8.442090945970157e-05 7.06613943035595e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 6.596000190237207e-05 0.12536440549020283 0.08993419526490486 0.09481281892308588 7.024210728039019e-05 4.5616494353727596e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.00017560196534746795" sigma-channel="0.20812935732344187" sigma-noise="0.3000860077708409" total="0.36519785360234575">
        <stand>3.0742522461906894e-07 1.1262017542877031e-05 0.0 5.8458481695228865e-05 5.9100916286585214e-08 0.00016520206299117609 5.9100916286585214e-08 0.0</stand>
        <channel-parameters>0.1110034608972144 7.623517214260519e-05 4.182594029996631e-05 0.12475472814859728 0.12422683009860205 4.397340394793368e-08 7.730277803900368e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="7.189315645895508e-05" sigma-channel="0.1689645649448544" sigma-noise="0.2990159518136188" total="0.34345242583891333">
        <stand>7.651089236081011e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.5850583046888e-08 1.8226091347511984e-05 3.5850583046888e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 1.4217188308390748e-05 0.09872822020885953 0.07526546502955135 0.0711464162105711 2.853522578534457e-08 0.00010237702533938929</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.00022985091303357093" sigma-channel="0.17366736981261108" sigma-noise="0.34422809656423803" total="0.38555595006861304">
        <stand>1.989237158272112e-06 1.3093546323842984e-08 0.0 5.40778878022554e-10 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 1.5576943685677536e-05 7.716497485555923e-05 0.10435110505495407 0.10405541987127213 8.843722768049802e-05 7.217545531696074e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="2.7380033014285162e-05" sigma-channel="0.21447755587534667" sigma-noise="0.3302689828720116" total="0.3937997254585658">
        <stand>1.2204331998208919e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.3440658904515285e-08 1.3694130240491043e-05 2.3440658904515285e-08 0.0</stand>
        <channel-parameters>0.11492060278129518 0.00011163530668098918 0.12536440549020283 0.08993419526490486 0.09481281892308588 1.9503714044681847e-08 1.715238294399116e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.00023625225764113626" sigma-channel="0.2081293625947169" sigma-noise="0.3000860077708409" total="0.36519789080586645">
        <stand>3.0742522461906894e-07 1.6098795074001229e-09 0.0 3.847629606663021e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.1110034608972144 1.055411990480522e-05 4.182594029996631e-05 0.12475472814859728 0.12422683009860205 8.884006498434791e-05 7.731617233742873e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00016029153057186892" sigma-channel="0.16896456839751986" sigma-noise="0.2990159518136188" total="0.34345245741752867">
        <stand>7.651089236081011e-07 1.168717605305595e-05 0.0 2.8151907454467935e-05 8.435320757945492e-05 0.000102629148618227 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 5.8391893290642456e-05 0.09872822020885953 0.07526546502955135 0.0711464162105711 6.714082783115929e-05 6.270914496160253e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0001668653137140423" sigma-channel="0.17366735361420543" sigma-noise="0.34422809656423803" total="0.38555591036791637">
        <stand>1.989237158272112e-06 1.1266148388544821e-05 0.0 5.8442590723725524e-05 4.4728419889688706e-08 0.00015587690446354526 4.4728419889688706e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 4.941450804382893e-05 7.716497485555923e-05 0.10435110505495407 0.10405541987127213 3.3131101924656234e-08 7.214580589241883e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00015746611117225382" sigma-channel="0.21447755263677493" sigma-noise="0.3302689828720116" total="0.3937997542253548">
        <stand>1.2204331998208919e-06 1.168618273238343e-05 0.0 2.8107029944280522e-05 8.442090945970157e-05 9.804965478454158e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 6.598535964953151e-05 0.12536440549020283 0.08993419526490486 0.09481281892308588 7.024210728039019e-05 4.560069181570963e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00017566163545610207" sigma-channel="0.20812935065488833" sigma-noise="0.3000860077708409" total="0.3651978498305772">
        <stand>3.0742522461906894e-07 1.125409244287002e-05 0.0 5.847755414577272e-05 5.910091628657059e-08 0.00016525928034280768 5.910091628657059e-08 0.0</stand>
        <channel-parameters>0.1110034608972144 5.5061943849254606e-05 4.182594029996631e-05 0.12475472814859728 0.12422683009860205 4.39734039479228e-08 7.732955338279043e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="2.98687065013299e-05" sigma-channel="0.16896456605093566" sigma-noise="0.2990159518136188" total="0.3434524201573269">
        <stand>7.651089236081011e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.585058304689833e-08 1.8226091347512004e-05 3.585058304689833e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00010260416322952832 0.09872822020885953 0.07526546502955135 0.0711464162105711 2.853522578535279e-08 2.300753210712443e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.00022985091677887642" sigma-channel="0.17366736981699646" sigma-noise="0.34422809656423803" total="0.38555595007059057">
        <stand>1.989237158272112e-06 4.658957399335336e-09 0.0 4.326374123689449e-08 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 1.5625657229389123e-05 7.716497485555923e-05 0.10435110505495407 0.10405541987127213 8.843722768049802e-05 7.217547754032242e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="7.090257074963932e-05" sigma-channel="0.21447753988637114" sigma-noise="0.3302689828720116" total="0.39379972218146314">
        <stand>1.2204331998208919e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904525624e-08 1.3694130240491062e-05 2.3440658904525624e-08 0.0</stand>
        <channel-parameters>0.11492060278129518 2.0310054870914416e-05 0.12536440549020283 0.08993419526490486 0.09481281892308588 1.950371404469045e-08 7.406480322544608e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0002362522554917557" sigma-channel="0.20812936259801768" sigma-noise="0.3000860077708409" total="0.36519789080774623">
        <stand>3.0742522461906894e-07 9.534979514411194e-09 0.0 1.9403845522765147e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.1110034608972144 1.0619108388545351e-05 4.182594029996631e-05 0.12475472814859728 0.12422683009860205 8.884006498434791e-05 7.73161590843654e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0001397791326173801" sigma-channel="0.16896457595416656" sigma-noise="0.2990159518136188" total="0.3434524521743608">
        <stand>7.651089236081007e-07 1.1693936518358548e-05 0.0 2.8116797392675408e-05 8.435320757945492e-05 6.617696592320302e-05 8.435320757945491e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 7.724929702948493e-05 0.09872822020885953 0.07526546502955135 0.07114641621057109 6.714082783115928e-05 6.26754124849112e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00016699880928859717" sigma-channel="0.17366735868926567" sigma-noise="0.34422809656423803" total="0.38555591271169315">
        <stand>1.9892371582721126e-06 1.1248395884821644e-05 0.0 5.848531368608441e-05 4.472841988970333e-08 0.00015600507335062196 4.472841988970299e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 6.477634710475938e-05 7.716497485557685e-05 0.10435110505495407 0.10405541987127213 3.3131101924666815e-08 7.220512696486434e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00014204246449538906" sigma-channel="0.21447755648925" sigma-noise="0.3302689828720116" total="0.3937997504582427">
        <stand>1.2204331998208914e-06 1.168176244831199e-05 0.0 2.8129986418419827e-05 8.442090945970157e-05 7.066139430355948e-05 8.442090945970154e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 7.749300032550773e-05 0.12536440549020283 0.08993419526490484 0.09481281892308589 7.024210728039016e-05 4.56164943537276e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.000175601965347468" sigma-channel="0.20812935003224514" sigma-noise="0.3000860077708409" total="0.3651978494470309">
        <stand>3.0742522461906873e-07 1.126201754287703e-05 0.0 5.845848169522887e-05 5.9100916286585214e-08 0.00016520206299117614 5.910091628658782e-08 0.0</stand>
        <channel-parameters>0.1110034608972144 5.269513596139841e-05 4.182594029994493e-05 0.12475472814859728 0.12422683009860205 4.397340394793562e-08 7.730277803900369e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="2.98687065013299e-05" sigma-channel="0.16896457852743857" sigma-noise="0.2990159518136188" total="0.343452426295257">
        <stand>7.651089236081007e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.5850583046888e-08 1.8226091347512e-05 3.5850583046894004e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00012142400201173664 0.09872822020885953 0.07526546502955135 0.07114641621057109 2.8535225785349347e-08 2.300753210712443e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.00022985091677887642" sigma-channel="0.17366736911417333" sigma-noise="0.34422809656423803" total="0.3855559497540154">
        <stand>1.9892371582721126e-06 4.658957399334603e-09 0.0 4.326374123691368e-08 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 2.1510462474707375e-07 7.716497485557685e-05 0.10435110505495407 0.10405541987127213 8.843722768049802e-05 7.217547754032242e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="7.090257074963932e-05" sigma-channel="0.21447754128857324" sigma-noise="0.3302689828720116" total="0.39379972294515303">
        <stand>1.2204331998208914e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904494618e-08 1.3694130240491057e-05 2.3440658904521505e-08 0.0</stand>
        <channel-parameters>0.11492060278129518 3.184305329405005e-05 0.12536440549020283 0.08993419526490484 0.09481281892308589 1.9503714044687022e-08 7.406480322544608e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0002362522554917557" sigma-channel="0.20812936272818888" sigma-noise="0.3000860077708409" total="0.3651978908819319">
        <stand>3.0742522461906873e-07 9.534979514411927e-09 0.0 1.9403845522784347e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.1110034608972144 1.2920927792661408e-05 4.182594029994493e-05 0.12475472814859728 0.12422683009860205 8.884006498434791e-05 7.73161590843654e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00016029153057186892" sigma-channel="0.16896457594951236" sigma-noise="0.2990159518136188" total="0.34345246113280026">
        <stand>7.651089236081007e-07 1.1687176053055946e-05 0.0 2.8151907454467928e-05 8.435320757945492e-05 0.00010262914861822701 8.435320757945495e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 7.721173207285079e-05 0.09872822020885953 0.07526546502955135 0.07114641621057109 6.71408278311593e-05 6.270914496160251e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0001668653137140423" sigma-channel="0.17366735884390627" sigma-noise="0.34422809656423803" total="0.3855559127235496">
        <stand>1.9892371582721126e-06 1.1266148388544825e-05 0.0 5.8442590723725524e-05 4.4728419889717955e-08 0.00015587690446354526 4.4728419889718306e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 6.525526989796514e-05 7.716497485557685e-05 0.10435110505495407 0.10405541987127213 3.313110192467816e-08 7.214580589241882e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00015746611117225384" sigma-channel="0.2144775564950531" sigma-noise="0.3302689828720116" total="0.39379975632671227">
        <stand>1.2204331998208914e-06 1.168618273238343e-05 0.0 2.810702994428054e-05 8.442090945970157e-05 9.80496547845416e-05 8.442090945970158e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 7.751835807266711e-05 0.12536440549020283 0.08993419526490484 0.09481281892308589 7.02421072803902e-05 4.5600691815709636e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00017566163545610202" sigma-channel="0.20812935821377787" sigma-noise="0.3000860077708409" total="0.36519785413845246">
        <stand>3.0742522461906873e-07 1.1254092442870022e-05 0.0 5.8477554145772715e-05 5.910091628659983e-08 0.00016525928034280765 5.910091628659723e-08 0.0</stand>
        <channel-parameters>0.1110034608972144 7.860198003046138e-05 4.182594029994493e-05 0.12475472814859728 0.12422683009860205 4.397340394794262e-08 7.732955338279042e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="7.189315645895508e-05" sigma-channel="0.1689645675765207" sigma-noise="0.2990159518136188" total="0.34345242713358565">
        <stand>7.651089236081007e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.585058304687768e-08 1.822609134751202e-05 3.585058304685101e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 3.3037027090599074e-05 0.09872822020885953 0.07526546502955135 0.07114641621057109 2.853522578531513e-08 0.00010237702533938929</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.00022985091303357093" sigma-channel="0.17366736911423128" sigma-noise="0.34422809656423803" total="0.38555594975403923">
        <stand>1.9892371582721126e-06 1.3093546323847765e-08 0.0 5.407788780320013e-10 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 2.6381816845868826e-07 7.716497485557685e-05 0.10435110505495407 0.10405541987127213 8.843722768049802e-05 7.217545531696074e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="2.738003301428518e-05" sigma-channel="0.21447756218833738" sigma-noise="0.3302689828720116" total="0.3937997288968486">
        <stand>1.2204331998208914e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.344065890448428e-08 1.3694130240491077e-05 2.3440658904478048e-08 0.0</stand>
        <channel-parameters>0.11492060278129518 0.00012316830510412482 0.12536440549020283 0.08993419526490484 0.09481281892308589 1.9503714044650864e-08 1.715238294399116e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.00023625225764113626" sigma-channel="0.2081293627322385" sigma-noise="0.3000860077708409" total="0.36519789088424115">
        <stand>3.0742522461906873e-07 1.6098795074049058e-09 0.0 3.8476296066639664e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.1110034608972144 1.2985916276401566e-05 4.182594029994493e-05 0.12475472814859728 0.12422683009860205 8.884006498434791e-05 7.731617233742873e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.411178551577432e-05" sigma-channel="0.16896590013338586" sigma-noise="0.2990159518136188" total="0.3434530794373156">
        <stand>1.3186212108923668e-06 1.9641736192799624e-05 0.0 1.3212087875223348e-05 3.5850583046888e-08 4.509764752229359e-05 1.8226091347511997e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00012348171961640815 0.09866990986495477 0.07526467902244809 0.07123122339596209 1.4507034128437018e-05 2.120406734202927e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0001969019644060387" sigma-channel="0.17366737943847757" sigma-noise="0.34422809656423803" total="0.3855559361696434">
        <stand>3.848291369724828e-07 1.5296474410763365e-10 0.0 4.628983843075477e-08 0.00011939408060042542 1.4060399958026777e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09188934965130245 6.423662947688846e-06 5.3858116034877e-05 0.10435113374694678 0.10405540663487815 0.00011550814471993704 5.5257345187633864e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.000228338421114375" sigma-channel="0.21447436194715097" sigma-noise="0.3302689828720116" total="0.39379805118662686">
        <stand>1.5676717442356598e-06 3.7394261499758883e-06 0.0 6.94468514373829e-05 2.3440658904515285e-08 0.0002170520645543435 1.369413024049104e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 2.1738033273211796e-05 0.12546157685061962 0.08982923196135863 0.09477659439401931 1.1394150710060444e-05 7.321961873905162e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.00020389198309277054" sigma-channel="0.20812937382477265" sigma-noise="0.3000860077708409" total="0.3651978777053255">
        <stand>2.9909658049777397e-06 1.0883407287583089e-08 0.0 5.691434577570013e-09 0.00011940238353509269 2.2114901827591716e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.1110034608972144 2.344479678930815e-05 8.640565582946837e-05 0.12475470165193907 0.12422683317939148 0.00012293811206866558 5.5875867826142575e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00017082781127086626" sigma-channel="0.16896589082566038" sigma-noise="0.2990159518136188" total="0.34345311307899723">
        <stand>1.3186212108923668e-06 1.1687031903284808e-05 0.0 2.810018082892204e-05 8.440305727071502e-05 0.0001294508551017485 6.612711623194293e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 7.928089788330803e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 5.263379370272228e-05 6.088224896349258e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.00016746912304987374" sigma-channel="0.17366738040250573" sigma-noise="0.34422809656423803" total="0.3855559226960652">
        <stand>3.848291369724828e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353832595e-08 1.4105128377916473e-05 0.0001558962604871939 0.0</stand>
        <channel-parameters>0.09188934965130245 5.8627042609608265e-05 5.3858116034877e-05 0.10435113374694678 0.10405540663487815 0.00011547501361801237 2.7214830585799573e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00018778686280444338" sigma-channel="0.21447437883328013" sigma-noise="0.3302689828720116" total="0.3937980389579668">
        <stand>1.5676717442356598e-06 1.1695239110924351e-05 0.0 2.8128824916164198e-05 8.435552454405053e-05 0.00013263115509464196 9.81150397001926e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 6.73779718497551e-05 0.12546157685061962 0.08982923196135863 0.09477659439401931 8.163625799045062e-05 4.4749250943263756e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.000175608545568348" sigma-channel="0.20812936925369513" sigma-noise="0.3000860077708409" total="0.3651978604046626">
        <stand>2.9909658049777397e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.860867581577954e-08 2.1523892664725937e-06 0.0001651715707507053 0.0</stand>
        <channel-parameters>0.1110034608972144 4.218803188650372e-05 8.640565582946837e-05 0.12475470165193907 0.12422683317939148 0.00012289413866471764 1.2889121183439506e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0002255724962317377" sigma-channel="0.16896588722026823" sigma-noise="0.2990159518136188" total="0.3434531428973796">
        <stand>1.3186212108923668e-06 3.7255671484673943e-06 0.0 6.944755959485998e-05 3.585058304689834e-08 0.00021380406268120346 1.8226091347511987e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 3.504251119357378e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 1.450703412843701e-05 0.00010052669810826458</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.00019690836819610252" sigma-channel="0.17366737943746643" sigma-noise="0.34422809656423803" total="0.38555593617245837">
        <stand>3.848291369724828e-07 1.2237584299966524e-08 0.0 1.6470891837631246e-08 0.00011939408060042542 1.4149856797806168e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09188934965130245 6.353868835819126e-06 5.3858116034877e-05 0.10435113374694678 0.10405540663487815 0.00011550814471993704 5.52622365989078e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.5439654425688644e-05" sigma-channel="0.21447437872806072" sigma-noise="0.3302689828720116" total="0.39379799802900983">
        <stand>1.5676717442356598e-06 1.9646631787801367e-05 0.0 1.316624513091521e-05 2.3440658904504955e-08 4.821024563494037e-05 1.369413024049105e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 0.00011299255267913896 0.12546157685061962 0.08982923196135863 0.09477659439401931 1.1394150710060454e-05 1.6263080609457924e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.00020389073777978052" sigma-channel="0.20812937382805102" sigma-noise="0.3000860077708409" total="0.36519787770649864">
        <stand>2.9909658049777397e-06 5.488572845058291e-09 0.0 3.370917628014143e-08 0.00011940238353509269 2.093288350186016e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.1110034608972144 2.3476255429544202e-05 8.640565582946837e-05 0.12475470165193907 0.12422683317939148 0.00012293811206866558 5.587487072472274e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00018797253689790277" sigma-channel="0.16896590232501016" sigma-noise="0.2990159518136188" total="0.34345312769166025">
        <stand>1.3186212108923668e-06 1.1680271437982209e-05 0.0 2.813529089071458e-05 8.440305727071502e-05 0.00012945085510174853 0.00010257929892696694 0.0</stand>
        <channel-parameters>0.08986127804837768 7.92433329266739e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 8.164786195959632e-05 6.0848516486801255e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0001675619731639162" sigma-channel="0.17366738523009922" sigma-noise="0.34422809656423803" total="0.38555592491091734">
        <stand>3.848291369724828e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353834059e-08 1.4105128377916473e-05 0.0001559857173269733 0.0</stand>
        <channel-parameters>0.09188934965130245 7.140457439311625e-05 5.3858116034877e-05 0.10435113374694678 0.10405540663487815 0.00011554127582186171 3.210624185971953e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.0001750451677612131" sigma-channel="0.21447437135866423" sigma-noise="0.3302689828720116" total="0.39379802901718297">
        <stand>1.5676717442356598e-06 1.169081882685291e-05 0.0 2.8151781390303507e-05 8.435552454405053e-05 0.00013263115509464193 7.072677921921053e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 6.735261410259568e-05 0.12546157685061962 0.08982923196135863 0.09477659439401931 5.884795657032973e-05 4.473344840524579e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00017573178748008365" sigma-channel="0.20812938410556994" sigma-noise="0.3000860077708409" total="0.3651978689281554">
        <stand>2.9909658049777397e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815764922e-08 2.1523892664725937e-06 0.00016528977258327846 0.0</stand>
        <channel-parameters>0.1110034608972144 8.910908410535608e-05 8.640565582946837e-05 0.12475470165193907 0.12422683317939148 0.0001229820854726135 1.3886222603286669e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.00022557249623173767" sigma-channel="0.16896588436524668" sigma-noise="0.2990159518136188" total="0.3434531414928176">
        <stand>1.318621210892367e-06 3.7255671484673943e-06 0.0 6.944755959485995e-05 3.5850583046877666e-08 0.00021380406268120344 1.822609134751198e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 1.6222672411365467e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 1.4507034128437008e-05 0.00010052669810826456</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.00019690836819610252" sigma-channel="0.17366737958035305" sigma-noise="0.34422809656423803" total="0.3855559362368193">
        <stand>3.848291369724827e-07 1.223758429996717e-08 0.0 1.6470891837619216e-08 0.00011939408060042542 1.4149856797806182e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09188934965130245 9.486893018317077e-06 5.3858116034894595e-05 0.10435113374694678 0.10405540663487815 0.00011550814471993704 5.526223659890778e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.543965442568868e-05" sigma-channel="0.21447438511412856" sigma-noise="0.3302689828720116" total="0.39379800150705685">
        <stand>1.5676717442356596e-06 1.9646631787801367e-05 0.0 1.3166245130915218e-05 2.344065890450495e-08 4.82102456349404e-05 1.3694130240491053e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 0.0001245255511022746 0.12546157685061962 0.08982923196135863 0.09477659439401931 1.1394150710060456e-05 1.6263080609457934e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.00020389073777978052" sigma-channel="0.2081293725040416" sigma-noise="0.3000860077708409" total="0.3651978769519344">
        <stand>2.9909658049777397e-06 5.488572845058937e-09 0.0 3.370917628015346e-08 0.00011940238353509269 2.0932883501859985e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.1110034608972144 6.378075166256162e-08 8.640565582948974e-05 0.12475470165193907 0.12422683317939148 0.00012293811206866558 5.5874870724722725e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.0001708278112708663" sigma-channel="0.16896588304325783" sigma-noise="0.2990159518136188" total="0.3434531092503508">
        <stand>1.318621210892367e-06 1.1687031903284812e-05 0.0 2.8100180828922063e-05 8.440305727071501e-05 0.0001294508551017485 6.612711623194296e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 6.04610591010997e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 5.26337937027223e-05 6.088224896349258e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.00016746912304987374" sigma-channel="0.17366738647251076" sigma-noise="0.34422809656423803" total="0.38555592543020006">
        <stand>3.848291369724827e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353831135e-08 1.4105128377916473e-05 0.0001558962604871939 0.0</stand>
        <channel-parameters>0.09188934965130245 7.446780446374448e-05 5.3858116034894595e-05 0.10435113374694678 0.10405540663487815 0.00011547501361801237 2.7214830585800844e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.0001877868628044434" sigma-channel="0.21447438276650083" sigma-noise="0.3302689828720116" total="0.3937980411001183">
        <stand>1.5676717442356596e-06 1.169523911092435e-05 0.0 2.8128824916164198e-05 8.435552454405056e-05 0.00013263115509464196 9.811503970019264e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 7.891097027289072e-05 0.12546157685061962 0.08982923196135863 0.09477659439401931 8.163625799045065e-05 4.474925094326376e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.000175608545568348" sigma-channel="0.20812937535650722" sigma-noise="0.3000860077708409" total="0.3651978638827072">
        <stand>2.9909658049777397e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.8608675815794158e-08 2.152389266472591e-06 0.0001651715707507053 0.0</stand>
        <channel-parameters>0.1110034608972144 6.57280680677105e-05 8.640565582948974e-05 0.12475470165193907 0.12422683317939148 0.00012289413866471764 1.2889121183436758e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.4111785515774284e-05" sigma-channel="0.16896588742778687" sigma-noise="0.2990159518136188" total="0.3434530731866426">
        <stand>1.318621210892367e-06 1.9641736192799624e-05 0.0 1.3212087875223338e-05 3.585058304686733e-08 4.509764752229356e-05 1.822609134751197e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00010466188083419983 0.09866990986495477 0.07526467902244809 0.07123122339596209 1.4507034128436998e-05 2.1204067342029257e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0001969019644060387" sigma-channel="0.17366737957499803" sigma-noise="0.34422809656423803" total="0.38555593623113676">
        <stand>3.848291369724827e-07 1.5296474411103784e-10 0.0 4.6289838430752485e-08 0.00011939408060042542 1.4060399958026761e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09188934965130245 9.417098906447373e-06 5.3858116034894595e-05 0.10435113374694678 0.10405540663487815 0.00011550814471993704 5.525734518763389e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.00022833842111437503" sigma-channel="0.214474363426161" sigma-noise="0.3302689828720116" total="0.3937980519921406">
        <stand>1.5676717442356596e-06 3.7394261499758883e-06 0.0 6.944685143738293e-05 2.3440658904515278e-08 0.00021705206455434353 1.3694130240491063e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 3.327103169634741e-05 0.12546157685061962 0.08982923196135863 0.09477659439401931 1.1394150710060466e-05 7.321961873905163e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.00020389198309277054" sigma-channel="0.20812937250432129" sigma-noise="0.3000860077708409" total="0.3651978769527891">
        <stand>2.9909658049777397e-06 1.0883407287586492e-08 0.0 5.691434577567734e-09 0.00011940238353509269 2.2114901827591834e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.1110034608972144 9.523939189863167e-08 8.640565582948974e-05 0.12475470165193907 0.12422683317939148 0.00012293811206866558 5.587586782614259e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00018797253689790275" sigma-channel="0.1689658945467922" sigma-noise="0.2990159518136188" total="0.3434531238650723">
        <stand>1.318621210892367e-06 1.1680271437982212e-05 0.0 2.813529089071456e-05 8.440305727071501e-05 0.0001294508551017485 0.00010257929892696691 0.0</stand>
        <channel-parameters>0.08986127804837768 6.042349414446559e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 8.16478619595963e-05 6.084851648680124e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0001675619731639162" sigma-channel="0.17366737943950128" sigma-noise="0.34422809656423803" total="0.38555592230263686">
        <stand>3.848291369724827e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353829673e-08 1.4105128377916473e-05 0.0001559857173269733 0.0</stand>
        <channel-parameters>0.09188934965130245 5.556381253898004e-05 5.3858116034894595e-05 0.10435113374694678 0.10405540663487815 0.00011554127582186171 3.2106241859691183e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00017504516776121313" sigma-channel="0.2144743752905215" sigma-noise="0.3302689828720116" total="0.3937980311585919">
        <stand>1.5676717442356596e-06 1.1690818826852905e-05 0.0 2.8151781390303507e-05 8.435552454405056e-05 0.000132631155094642 7.07267792192105e-05 0.0</stand>
        <channel-parameters>0.11492060278129518 7.888561252573127e-05 0.12546157685061962 0.08982923196135863 0.09477659439401931 5.884795657032972e-05 4.473344840524581e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.00017573178748008365" sigma-channel="0.2081293753582974" sigma-noise="0.3000860077708409" total="0.3651978639430102">
        <stand>2.9909658049777397e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815808776e-08 2.152389266472591e-06 0.00016528977258327846 0.0</stand>
        <channel-parameters>0.1110034608972144 6.556904792414929e-05 8.640565582948974e-05 0.12475470165193907 0.12422683317939148 0.0001229820854726135 1.3886222603316788e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.00020841705427942378" sigma-channel="0.1718775000339887" sigma-noise="0.2990159518136188" total="0.34489485049012647">
        <stand>2.5459939940672213e-06 7.953118905131169e-06 0.0 4.1341773929390615e-05 8.435320757945492e-05 0.00012948670568479538 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08986127804837768 4.408069241358581e-05 4.1935261258566265e-05 0.10650489030023014 0.100615692259202 0.00010612274648795966 3.968718350978032e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0001403297523410963" sigma-channel="0.17062176215760166" sigma-noise="0.34422809656423803" total="0.38419368537033893">
        <stand>2.7249562998547042e-06 1.6543159146229663e-05 0.0 3.976664650167427e-05 4.472841988970333e-08 0.00013349920897834188 2.812635468053671e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 9.28726325227713e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585581715e-05 2.0833669644223576e-06 6.178814080286492e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0002115771808268975" sigma-channel="0.2175657802698671" sigma-noise="0.3302689828720116" total="0.3954902205575413">
        <stand>1.9232941231933906e-06 7.956849553701249e-06 0.0 4.12987347311809e-05 8.442090945970157e-05 0.00013260771443573743 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.11492060278129518 4.398670833584869e-05 3.483618036572507e-05 0.12716185947983633 0.13400734561981545 0.00011249749857009353 2.8465845996585973e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="0.00012672942735807461" sigma-channel="0.20687015556299237" sigma-noise="0.3000860077708409" total="0.36448167221802197">
        <stand>1.425233159052797e-06 1.6535569447774494e-05 0.0 3.9814803382548836e-05 5.9100916286585214e-08 0.00011724999426862006 2.1262835998166137e-05 0.0</stand>
        <channel-parameters>0.1110034608972144 0.00010259967234232134 0.1745665195261016 9.164125898342855e-05 3.172427924989189e-05 1.582038545548324e-05 5.486814050777171e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00020843288260961139" sigma-channel="0.17187750003838015" sigma-noise="0.2990159518136188" total="0.34489485050188023">
        <stand>2.5459939940672213e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071501e-05 0.0001294508551017485 0.00013336447271311701 0.0</stand>
        <channel-parameters>0.08986127804837768 4.4054575662737424e-05 4.1935261258566265e-05 0.10650489030023014 0.100615692259202 0.000106151281713745 3.965887848946975e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.00013038339278982402" sigma-channel="0.1706217750618173" sigma-noise="0.34422809656423803" total="0.3841936875969111">
        <stand>2.7249562998547042e-06 1.653289954198948e-05 0.0 3.981992912686594e-05 6.408444353832595e-08 1.410512837791647e-05 0.0001222067160684791 0.0</stand>
        <channel-parameters>0.09188934965130245 9.281337869498064e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585581715e-05 9.052059464492039e-05 6.528361021274926e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.00021159006806113144" sigma-channel="0.2175657809728575" sigma-noise="0.3302689828720116" total="0.3954902209511626">
        <stand>1.9232941231933906e-06 7.956521011107348e-06 0.0 4.1346379007183954e-05 8.435552454405056e-05 0.00013263115509464196 0.00013522925251358578 0.0</stand>
        <channel-parameters>0.11492060278129518 4.7303177272152264e-05 3.483618036572507e-05 0.12716185947983633 0.13400734561981545 0.0001125170022841382 2.8443787072516583e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00010722767096477468" sigma-channel="0.20687016056286964" sigma-noise="0.3000860077708409" total="0.36448166879682997">
        <stand>1.425233159052797e-06 1.653269443548485e-05 0.0 3.982973458249227e-05 2.8608675815779536e-08 2.152389266472595e-06 9.813954753692655e-05 0.0</stand>
        <channel-parameters>0.1110034608972144 0.00010258290742056928 0.1745665195261016 9.164125898342855e-05 3.172427924989189e-05 7.301967952886468e-05 1.0072353941926072e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.00020836815358754593" sigma-channel="0.17187750009352715" sigma-noise="0.2990159518136188" total="0.3448948504902505">
        <stand>2.5459939940672213e-06 7.96305013920106e-06 0.0 4.131787354069269e-05 8.435320757945494e-05 0.00012941500451870165 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08986127804837768 4.4358516009248545e-05 4.1935261258566265e-05 0.10650489030023014 0.100615692259202 0.00010612274648795966 3.963544725645499e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="0.00011384533311169134" sigma-channel="0.17062175789091244" sigma-noise="0.34422809656423803" total="0.3841936747146983">
        <stand>2.7249562998547042e-06 1.6531074526673808e-05 0.0 3.9829407231942674e-05 4.4728419889703324e-08 0.00010528895222250897 2.812635468053685e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 9.28028384109016e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585581715e-05 2.083366964422368e-06 4.873144098367676e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.00021160937362031096" sigma-channel="0.21756578096122262" sigma-noise="0.3302689828720116" total="0.3954902209550911">
        <stand>1.9232941231933906e-06 7.950356084124235e-06 0.0 4.131436183711724e-05 8.442090945970155e-05 0.00013265459575354646 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.11492060278129518 4.726781107007848e-05 3.483618036572507e-05 0.12716185947983633 0.13400734561981545 0.00011249749857009353 2.8490692133007723e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.00013071456529024328" sigma-channel="0.2068701561226995" sigma-noise="0.3000860077708409" total="0.36448167394310627">
        <stand>1.425233159052797e-06 1.654096428221702e-05 0.0 3.978678564084628e-05 5.9100916286585214e-08 0.0001215547728015653 2.126283599816612e-05 0.0</stand>
        <channel-parameters>0.1110034608972144 0.0001026311309825574 0.1745665195261016 9.164125898342855e-05 3.172427924989189e-05 1.5820385455483227e-05 5.688259804309361e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00020838265393392915" sigma-channel="0.17187750008652294" sigma-noise="0.2990159518136188" total="0.34489485049552066">
        <stand>2.5459939940672213e-06 7.958349977035385e-06 0.0 4.129346353684157e-05 8.4403057270715e-05 0.0001294508551017485 0.00013329277154702323 0.0</stand>
        <channel-parameters>0.08986127804837768 4.433239925840016e-05 4.1935261258566265e-05 0.10650489030023014 0.100615692259202 0.00010609421126217432 3.9710614742795084e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.00012511344177555043" sigma-channel="0.17062177292860722" sigma-noise="0.34422809656423803" total="0.3841936848972311">
        <stand>2.7249562998547042e-06 1.654133413091399e-05 0.0 3.9776124606751004e-05 6.408444353832597e-08 1.4105128377916441e-05 0.00011658144513237175 0.0</stand>
        <channel-parameters>0.09188934965130245 9.286209223869224e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585581715e-05 8.635386071607566e-05 6.528338797913223e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00021155729960835678" sigma-channel="0.2175657802673009" sigma-noise="0.3302689828720116" total="0.3954902205454941">
        <stand>1.9232941231933906e-06 7.963014480684362e-06 0.0 4.1330751901247616e-05 8.435552454405056e-05 0.00013263115509464196 0.00013518237119577675 0.0</stand>
        <channel-parameters>0.11492060278129518 4.402207453792247e-05 3.483618036572507e-05 0.12716185947983633 0.13400734561981545 0.00011247799485604885 2.8468633208938336e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00014713554260673773" sigma-channel="0.20687017418318515" sigma-noise="0.3000860077708409" total="0.3644816904527447">
        <stand>1.425233159052797e-06 1.6543839294506663e-05 0.0 3.977185444090285e-05 2.860867581577953e-08 2.1523892664726246e-06 0.00014066521953325878 0.0</stand>
        <channel-parameters>0.1110034608972144 0.00010264789590430946 0.1745665195261016 9.164125898342855e-05 3.172427924989189e-05 0.00010466045043983112 1.0072221411292833e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.00020836815358754593" sigma-channel="0.1718775059809369" sigma-noise="0.2990159518136188" total="0.3448948534242267">
        <stand>2.5459939940672213e-06 7.963050139201062e-06 0.0 4.131787354069269e-05 8.435320757945492e-05 0.00012941500451870162 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08986127804837768 6.317835479145687e-05 4.193526125856626e-05 0.10650489030023017 0.100615692259202 0.00010612274648795966 3.963544725645496e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="0.0001138453331116913" sigma-channel="0.17062175001030655" sigma-noise="0.34422809656423803" total="0.3841936712148936">
        <stand>2.7249562998547042e-06 1.6531074526673808e-05 0.0 3.9829407231942654e-05 4.4728419889688706e-08 0.00010528895222250893 2.812635468053652e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 7.696207655676539e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585579167e-05 2.0833669644223436e-06 4.8731440983676745e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.00021160937362031099" sigma-channel="0.2175657837725315" sigma-noise="0.3302689828720116" total="0.3954902225016392">
        <stand>1.9232941231933906e-06 7.950356084124231e-06 0.0 4.131436183711724e-05 8.442090945970157e-05 0.00013265459575354646 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.11492060278129518 5.880080949321409e-05 3.483618036575579e-05 0.12716185947983633 0.13400734561981545 0.00011249749857009353 2.8490692133007723e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0001307145652902432" sigma-channel="0.20687014578348972" sigma-noise="0.3000860077708409" total="0.3644816680748444">
        <stand>1.4252331590527977e-06 1.654096428221702e-05 0.0 3.978678564084626e-05 5.910091628657059e-08 0.00012155477280156525 2.1262835998166158e-05 0.0</stand>
        <channel-parameters>0.1110034608972144 7.909109480135064e-05 0.1745665195261016 9.164125898342855e-05 3.172427924986146e-05 1.5820385455483254e-05 5.68825980430936e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.0002084328826096114" sigma-channel="0.17187749624494092" sigma-noise="0.2990159518136188" total="0.3448948486114291">
        <stand>2.5459939940672213e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071502e-05 0.0001294508551017485 0.00013336447271311704 0.0</stand>
        <channel-parameters>0.08986127804837768 2.5234736880529088e-05 4.193526125856626e-05 0.10650489030023017 0.100615692259202 0.00010615128171374502 3.9658878489469746e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.000130383392789824" sigma-channel="0.17062176718023364" sigma-noise="0.34422809656423803" total="0.38419368409667193">
        <stand>2.7249562998547042e-06 1.6532899541989484e-05 0.0 3.9819929126865926e-05 6.408444353831135e-08 1.4105128377916475e-05 0.00012220671606847906 0.0</stand>
        <channel-parameters>0.09188934965130245 7.697261684084444e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585579167e-05 9.052059464492036e-05 6.528361021274928e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00021159006806113144" sigma-channel="0.21756578378604113" sigma-noise="0.3302689828720116" total="0.39549022249874194">
        <stand>1.9232941231933906e-06 7.956521011107346e-06 0.0 4.134637900718397e-05 8.435552454405053e-05 0.00013263115509464196 0.00013522925251358578 0.0</stand>
        <channel-parameters>0.11492060278129518 5.883617569528788e-05 3.483618036575579e-05 0.12716185947983633 0.13400734561981545 0.0001125170022841382 2.8443787072516583e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00010722767096477465" sigma-channel="0.2068701502291475" sigma-noise="0.3000860077708409" total="0.36448166293168255">
        <stand>1.4252331590527977e-06 1.653269443548485e-05 0.0 3.982973458249226e-05 2.8608675815794168e-08 2.15238926647259e-06 9.813954753692653e-05 0.0</stand>
        <channel-parameters>0.1110034608972144 7.904287123936255e-05 0.1745665195261016 9.164125898342855e-05 3.172427924986146e-05 7.301967952886466e-05 1.0072353941926046e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0002084170542794238" sigma-channel="0.17187749623768978" sigma-noise="0.2990159518136188" total="0.34489484859825026">
        <stand>2.5459939940672213e-06 7.953118905131169e-06 0.0 4.134177392939062e-05 8.435320757945491e-05 0.0001294867056847954 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08986127804837768 2.5260853631377497e-05 4.193526125856626e-05 0.10650489030023017 0.100615692259202 0.00010612274648795966 3.968718350978033e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.00014032975234109634" sigma-channel="0.17062175427051623" sigma-noise="0.34422809656423803" total="0.3841936818676567">
        <stand>2.7249562998547042e-06 1.6543159146229663e-05 0.0 3.976664650167429e-05 4.472841988968871e-08 0.00013349920897834193 2.812635468053666e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 7.70318706686351e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585579167e-05 2.0833669644223538e-06 6.178814080286493e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0002115771808268975" sigma-channel="0.21756577824384254" sigma-noise="0.3302689828720116" total="0.3954902194429913">
        <stand>1.9232941231933906e-06 7.956849553701249e-06 0.0 4.1298734731180895e-05 8.442090945970158e-05 0.00013260771443573743 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.11492060278129518 3.245370991271308e-05 3.483618036575579e-05 0.12716185947983633 0.13400734561981545 0.00011249749857009353 2.8465845996585983e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="0.00012672942735807467" sigma-channel="0.2068701452273623" sigma-noise="0.3000860077708409" total="0.36448166635179186">
        <stand>1.4252331590527977e-06 1.6535569447774494e-05 0.0 3.981480338254885e-05 5.910091628657059e-08 0.00011724999426862012 2.126283599816614e-05 0.0</stand>
        <channel-parameters>0.1110034608972144 7.905963616111458e-05 0.1745665195261016 9.164125898342855e-05 3.172427924986146e-05 1.582038545548324e-05 5.4868140507771735e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00020838265393392913" sigma-channel="0.171877505971073" sigma-noise="0.2990159518136188" total="0.34489485342807175">
        <stand>2.5459939940672213e-06 7.958349977035381e-06 0.0 4.129346353684155e-05 8.440305727071504e-05 0.0001294508551017485 0.0001332927715470232 0.0</stand>
        <channel-parameters>0.08986127804837768 6.315223804060847e-05 4.193526125856626e-05 0.10650489030023017 0.100615692259202 0.00010609421126217432 3.971061474279512e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0001251134417755505" sigma-channel="0.17062176504250084" sigma-noise="0.34422809656423803" total="0.38419368139498344">
        <stand>2.7249562998547042e-06 1.654133413091399e-05 0.0 3.977612460675102e-05 6.408444353831134e-08 1.4105128377916506e-05 0.00011658144513237177 0.0</stand>
        <channel-parameters>0.09188934965130245 7.702133038455604e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585579167e-05 8.635386071607567e-05 6.528338797913253e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00021155729960835678" sigma-channel="0.21756577823940162" sigma-noise="0.3302689828720116" total="0.39549021942991286">
        <stand>1.9232941231933906e-06 7.963014480684367e-06 0.0 4.133075190124763e-05 8.435552454405052e-05 0.00013263115509464196 0.00013518237119577675 0.0</stand>
        <channel-parameters>0.11492060278129518 3.2489076114786884e-05 3.483618036575579e-05 0.12716185947983633 0.13400734561981545 0.00011247799485604883 2.8468633208938326e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00014713554260673776" sigma-channel="0.2068701638420686" sigma-noise="0.3000860077708409" total="0.3644816845834004">
        <stand>1.4252331590527977e-06 1.6543839294506663e-05 0.0 3.9771854440902853e-05 2.8608675815794174e-08 2.1523892664725603e-06 0.0001406652195332588 0.0</stand>
        <channel-parameters>0.1110034608972144 7.910785972310267e-05 0.1745665195261016 9.164125898342855e-05 3.172427924986146e-05 0.00010466045043983115 1.0072221411292532e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="0.12402920550534713" sigma-channel="0.21101793493774995" sigma-noise="0.2990159518136188" total="0.3864225046793788">
        <stand>7.651089236081012e-07 1.1690556285707246e-05 0.12341363262625563 2.8134352423571664e-05 3.489662669046702e-21 9.446852848824106e-05 8.082740526506629e-21 0.012341363262625558</stand>
        <channel-parameters>0.08986127804837767 0.0940990121931279 0.09872822020885953 0.07526546502955135 0.07114641621057112 2.7775925441909843e-21 0.08440930781525638</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="0.25406800939629504" sigma-channel="0.20973349292890228" sigma-noise="0.34422809656423803" total="0.4764784086598176">
        <stand>1.989237158272112e-06 8.876251861589336e-09 1.1614505611999094e-05 2.136148117943584e-08 6.996916624443234e-22 0.2540680091203782 6.996916624443234e-22 1.1614505611999107e-06</stand>
        <channel-parameters>0.09188934965130244 5.8613297113455505e-05 7.716497485555924e-05 0.10435110505495408 0.10405541987127215 5.18273523666753e-22 0.11759163471986364</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="0.12395903078894649" sigma-channel="0.24311021146295966" sigma-noise="0.3302689828720116" total="0.4284227086406754">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.12334383672325745 2.8118508181350178e-05 3.642167207282676e-21 3.615646663061832e-05 3.642167207282676e-21 0.012334383672325745</stand>
        <channel-parameters>0.11492060278129518 0.0971001959528963 0.12536440549020283 0.08993419526490488 0.09481281892308589 1.1196250609778797e-21 0.06060955078086264</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="0.2540949869460732" sigma-channel="0.23970071899481882" sigma-noise="0.3000860077708409" total="0.4605130933400259">
        <stand>3.0742522461906894e-07 3.9625500035055585e-09 0.00012392636914212817 9.536225271932573e-09 3.788784621799982e-21 0.2540949564232003 8.042932356599445e-22 1.2392636914212817e-05</stand>
        <channel-parameters>0.1110034608972144 4.4037721449369225e-05 4.182594029996631e-05 0.12475472814859727 0.12422683009860204 5.984257701313018e-22 0.11890590883116849</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="0.12402913355381114" sigma-channel="0.21091573065784533" sigma-noise="0.2990159518136188" total="0.3863666792673072">
        <stand>7.651089236081012e-07 1.169055628570725e-05 0.12341358332824341 2.8134352423571664e-05 5.786201597776666e-21 5.801634579321708e-05 3.489662669046702e-21 0.012341358332824336</stand>
        <channel-parameters>0.08986127804837767 0.09398219084158999 0.09872822020885953 0.07526546502955135 0.07114641621057112 9.49665317165555e-22 0.08428392325780987</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="0.2537561886506863" sigma-channel="0.20965260456381316" sigma-noise="0.34422809656423803" total="0.4762766006672506">
        <stand>1.989237158272112e-06 8.876251861588818e-09 0.0001757928911484194 2.136148117943584e-08 3.893386195015603e-21 0.25375612714256396 3.893386195015603e-21 1.7579289114841943e-05</stand>
        <channel-parameters>0.09188934965130244 8.981589802852216e-05 7.716497485555924e-05 0.10435110505495408 0.10405541987127215 2.883897423097841e-21 0.11744728378700636</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="0.12395907419716773" sigma-channel="0.24303481137779517" sigma-noise="0.3302689828720116" total="0.4283799396150251">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.1233438689564261 2.8118508181350178e-05 3.642167207282676e-21 6.354472711160041e-05 3.642167207282676e-21 0.012334386895642608</stand>
        <channel-parameters>0.11492060278129518 0.09696825059134441 0.12536440549020283 0.08993419526490488 0.09481281892308589 3.030451831713461e-21 0.060518333594693205</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="0.2537644983061847" sigma-channel="0.2396240467596071" sigma-noise="0.3000860077708409" total="0.46029090415288587">
        <stand>3.0742522461906894e-07 3.9625500035053e-09 4.026343373091411e-05 9.53622527192951e-09 8.042932356599445e-22 0.25376449507986626 8.042932356599445e-22 4.026343373091413e-06</stand>
        <channel-parameters>0.1110034608972144 2.286449315601865e-05 4.182594029996631e-05 0.12475472814859727 0.12422683009860204 5.984257701313018e-22 0.11875127649974669</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="0.4961166950306515" sigma-channel="0.5328818333348383" sigma-noise="0.2990159518136188" total="0.7870866298098572">
        <stand>7.651089236081011e-07 1.1690556285707246e-05 0.4936544565574176 2.8134352423571664e-05 1.7941710380702838e-22 0.0003231958399104283 1.7941710380702838e-22 0.049365445655741746</stand>
        <channel-parameters>0.0898612780483777 0.37622081674520474 0.09872822020885953 0.07526546502955134 0.0711464162105711 5.62658849568765e-21 0.33744915442485574</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="1.0158042561166383" sigma-channel="0.5012000153683185" sigma-noise="0.34422809656423803" total="1.1838719206967103">
        <stand>1.989237158272112e-06 8.87625186158891e-09 0.0002927275543442406 2.1361481179435218e-08 2.7987666497772936e-21 1.0158042135147916 2.7987666497772936e-21 2.9272755434424055e-05</stand>
        <channel-parameters>0.09188934965130244 0.000281257089826422 7.716497485555923e-05 0.10435110505495405 0.1040554198712721 2.073094094667012e-21 0.47015001248016863</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="0.4958361713851423" sigma-channel="0.5053830543973302" sigma-noise="0.3302689828720116" total="0.7812446105882358">
        <stand>1.2204331998208916e-06 1.1683972590347712e-05 0.4933753952431664 2.8118508181350178e-05 5.382513114210852e-21 0.0001857082572439464 5.382513114210852e-21 0.04933753952431662</stand>
        <channel-parameters>0.11492060278129518 0.38820286576925744 0.1253644054902028 0.08993419526490488 0.09481281892308589 4.478500243911519e-21 0.24230137734419638</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="1.0158841646025563" sigma-channel="0.5189557730152489" sigma-noise="0.3000860077708409" total="1.179570829707114">
        <stand>3.074252246190689e-07 3.962550003505522e-09 0.0002494188185314784 9.536225271932158e-09 5.968982772280076e-21 1.0158841336778002 1.375904914820149e-21 2.494188185314783e-05</stand>
        <channel-parameters>0.1110034608972144 0.00014439104335745105 4.1825940299966315e-05 0.12475472814859727 0.12422683009860204 1.0237273195553953e-21 0.47539168682754124</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="0.49611662308029175" sigma-channel="0.5327199588831449" sigma-noise="0.2990159518136188" total="0.7869769994911263">
        <stand>7.651089236081011e-07 1.169055628570725e-05 0.4936544072605785 2.8134352423571664e-05 4.7724949612669555e-21 0.00028674365721540433 4.7724949612669555e-21 0.04936544072605783</stand>
        <channel-parameters>0.0898612780483777 0.37610399539366696 0.09872822020885953 0.07526546502955134 0.0711464162105711 3.79866126866222e-21 0.3373237698674092</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="1.0154924353541124" sigma-channel="0.5010646281490378" sigma-noise="0.34422809656423803" total="1.183547054538939">
        <stand>1.989237158272112e-06 8.876251861589169e-09 0.0004569020326974335 2.136148117943675e-08 1.0980466922602488e-20 1.0154923315369773 6.38738906514256e-21 4.569020326974334e-05</stand>
        <channel-parameters>0.09188934965130244 0.0003124596907414887 7.716497485555923e-05 0.10435110505495405 0.1040554198712721 4.731247798862175e-21 0.4700056615473114</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="0.49583621479259393" sigma-channel="0.5052379737979686" sigma-noise="0.3302689828720116" total="0.7811507940946084">
        <stand>1.2204331998208916e-06 1.1683972590347712e-05 0.4933754274755679 2.8118508181350178e-05 7.894352567509249e-22 0.00021309651772492854 1.5071036719790386e-21 0.04933754274755678</stand>
        <channel-parameters>0.11492060278129518 0.38807092040770547 0.1253644054902028 0.08993419526490488 0.09481281892308589 6.568467024403561e-22 0.242210160158027</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="1.0155536759469745" sigma-channel="0.5188141196431759" sigma-noise="0.3000860077708409" total="1.1792238852441792">
        <stand>3.074252246190689e-07 3.962550003505263e-09 8.523292311337789e-05 9.536225271929097e-09 3.217172942639778e-21 1.0155536723344663 3.217172942639778e-21 8.523292311337785e-06</stand>
        <channel-parameters>0.1110034608972144 0.00012321781506410048 4.1825940299966315e-05 0.12475472814859727 0.12422683009860204 2.3937030805252074e-21 0.47523705449611947</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="1.4883500097476137" sigma-channel="1.5253713602397234" sigma-noise="0.2990159518136188" total="2.1520581027459063">
        <stand>7.651089236081009e-07 1.169055628570725e-05 1.4809633203704076 2.8134352423571675e-05 9.150272294158448e-21 0.0009331353370362607 9.257922556442665e-21 0.14809633203704076</stand>
        <channel-parameters>0.08986127804837768 1.1285456288840765 0.09872822020885957 0.07526546502955132 0.07114641621057108 7.368831633946261e-21 1.0122220787171206</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="3.047100938641426" sigma-channel="1.4209585627454564" sigma-noise="0.34422809656423803" total="3.379710098480834">
        <stand>1.989237158272111e-06 8.87625186158993e-09 0.0010423738127908382 2.136148117943369e-08 2.3506443990967705e-22 3.0471007585665597 1.3414231901822357e-22 0.00010423738127908381</stand>
        <channel-parameters>0.09188934965130244 0.0008749738703943325 7.716497485555923e-05 0.10435110505495405 0.1040554198712721 9.936149890300648e-23 1.4103056865076486</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="1.4875085545646813" sigma-channel="1.3893392297538583" sigma-noise="0.3302689828720116" total="2.062043354608109">
        <stand>1.2204331998208914e-06 1.1683972590347705e-05 1.4801262179651737 2.8118508181350175e-05 9.150272294158448e-21 0.0005845130322128212 9.257922556442665e-21 0.1480126217965173</stand>
        <channel-parameters>0.1149206027812952 1.1644766519462202 0.1253644054902029 0.08993419526490487 0.09481281892308589 9.136140497579498e-21 0.7268129148464199</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="3.0473219962200684" sigma-channel="1.4411288106344984" sigma-noise="0.3000860077708409" total="3.3842392364529004">
        <stand>3.0742522461906883e-07 3.962550003504585e-09 0.0005840538876120435 9.536225271933955e-09 9.654882898615716e-22 3.0473219396900673 1.1807888144300056e-21 5.8405388761204334e-05</stand>
        <channel-parameters>0.11100346089721434 0.0004119999017790025 4.182594029996631e-05 0.12475472814859719 0.12422683009860196 8.785532742394713e-22 1.4260204281512023</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="1.4883499378073157" sigma-channel="1.525201726173317" sigma-noise="0.2990159518136188" total="2.1519378202755095">
        <stand>7.651089236081009e-07 1.169055628570725e-05 1.4809632710835805 2.8134352423571675e-05 1.0872676490705921e-20 0.0008966831543412367 1.1410927802127005e-20 0.148096327108358</stand>
        <channel-parameters>0.08986127804837768 1.1284288075325384 0.09872822020885957 0.07526546502955132 0.07114641621057108 8.054304344080798e-21 1.0120966941596738</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="3.0467891178655564" sigma-channel="1.4208153136739574" sigma-noise="0.34422809656423803" total="3.379368737912251">
        <stand>1.989237158272111e-06 8.876251861589796e-09 0.0012065149483341839 2.1361481179432898e-08 2.314901147947714e-21 3.0467888765887463 3.906527096173345e-22 0.00012065149483341835</stand>
        <channel-parameters>0.09188934965130244 0.0009061764713093994 7.716497485555923e-05 0.10435110505495405 0.1040554198712721 2.8936311122536995e-22 1.4101613355747913</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="1.4875085979655542" sigma-channel="1.389180920837725" sigma-noise="0.3302689828720116" total="2.0619367257237338">
        <stand>1.2204331998208914e-06 1.1683972590347705e-05 1.4801262501910288 2.8118508181350188e-05 8.719671245021581e-21 0.0006119012926938036 9.79617386786375e-21 0.14801262501910284</stand>
        <channel-parameters>0.1149206027812952 1.1643447065846686 0.1253644054902029 0.08993419526490487 0.09481281892308589 8.150870443918964e-21 0.7267216976602501</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="3.046991507569065" sigma-channel="1.4409757936990508" sigma-noise="0.3000860077708409" total="3.383876489661591">
        <stand>3.0742522461906883e-07 3.962550003504693e-09 0.00041990133732252514 9.536225271935387e-09 3.286697070365002e-21 3.046991478346732 3.286697070365002e-21 4.1990133732252515e-05</stand>
        <channel-parameters>0.11100346089721434 0.00039082667348565195 4.182594029996631e-05 0.12475472814859719 0.12422683009860196 2.4454317633389276e-21 1.42586579581978</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="2.9766999828726672" sigma-channel="3.0365879870082755" sigma-noise="0.2990159518136188" total="4.262747931829433">
        <stand>7.651089236081009e-07 1.169055628570725e-05 2.9619266160805036 2.8134352423571668e-05 1.0119124654716402e-20 0.0018480445827250098 9.257922556442665e-21 0.2961926616080503</stand>
        <channel-parameters>0.08986127804837771 2.257032847092384 0.09872822020885952 0.07526546502955135 0.07114641621057112 7.368831633946261e-21 2.0243814651555176</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="6.094045965237318" sigma-channel="2.8258812473523336" sigma-noise="0.34422809656423803" total="6.726179750276308">
        <stand>1.989237158272112e-06 8.8762518615897e-09 0.002166874469345897 2.1361481179433974e-08 1.507944689653134e-21 6.094045576144214 2.6920975747795215e-21 0.0002166874469345897</stand>
        <channel-parameters>0.09188934965130242 0.0017655490412461987 7.716497485555923e-05 0.10435110505495403 0.10405541987127209 1.9940824952258544e-21 2.8205391975488685</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="2.9750171302781245" sigma-channel="2.7536543482921414" sigma-noise="0.3302689828720116" total="4.067236997811145">
        <stand>1.2204331998208919e-06 1.1683972590347705e-05 2.960252452054324 2.811850818135017e-05 9.903824130147969e-21 0.0011827201946661334 8.396720458168929e-21 0.2960252452054323</stand>
        <channel-parameters>0.11492060278129515 2.3288873312116647 0.12536440549020278 0.08993419526490484 0.09481281892308585 8.419580458553655e-21 1.4535802210997546</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="6.094478746430992" sigma-channel="2.8595479561466317" sigma-noise="0.3000860077708409" total="6.738674744804151">
        <stand>3.0742522461906894e-07 3.962550003504706e-09 0.0010859752201732202 9.536225271934815e-09 5.853483011704301e-22 6.094478648708467 1.2312498748757322e-21 0.000108597522017322</stand>
        <channel-parameters>0.11100346089721443 0.0008134131894113297 4.182594029996631e-05 0.12475472814859728 0.12422683009860205 9.160982859591068e-22 2.8519635401366927</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="2.976699910966334" sigma-channel="3.036417566904779" sigma-noise="0.2990159518136188" total="4.262626483753171">
        <stand>7.651089236081009e-07 1.1690556285707248e-05 2.961926566827472 2.8134352423571675e-05 1.1195627277558573e-20 0.0018115924000299856 1.0334425179284836e-20 0.29619265668274714</stand>
        <channel-parameters>0.08986127804837771 2.2569160257408454 0.09872822020885952 0.07526546502955135 0.07114641621057112 7.540199811479896e-21 2.0242560805980716</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="6.093734144419409" sigma-channel="2.825737188982578" sigma-noise="0.34422809656423803" total="6.725836711259526">
        <stand>1.989237158272112e-06 8.876251861589773e-09 0.002330903052904147 2.1361481179433543e-08 3.0133663262839818e-21 6.093733694166398 1.6139129165891602e-21 0.00023309030529041465</stand>
        <channel-parameters>0.09188934965130242 0.0017967516421612654 7.716497485555923e-05 0.10435110505495403 0.10405541987127209 1.1954527673659526e-21 2.8203948466160105</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="2.9750171736567905" sigma-channel="2.7534946051955913" sigma-noise="0.3302689828720116" total="4.067128879866162">
        <stand>1.2204331998208919e-06 1.1683972590347707e-05 2.960252484258082 2.8118508181350185e-05 8.396720458168929e-21 0.0012101084551471158 7.750818884463627e-21 0.2960252484258081</stand>
        <channel-parameters>0.11492060278129515 2.328755385850112 0.12536440549020278 0.08993419526490484 0.09481281892308585 6.4490403512325866e-21 1.453489003913585</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="6.0941482577986275" sigma-channel="2.8593937280259243" sigma-noise="0.3000860077708409" total="6.738310403355123">
        <stand>3.0742522461906894e-07 3.962550003504851e-09 0.0009219352296959174 9.536225271935677e-09 1.1908810265191511e-21 6.094148187365133 1.406181551087585e-21 9.21935229695917e-05</stand>
        <channel-parameters>0.11100346089721443 0.0007922399611179796 4.182594029996631e-05 0.12475472814859728 0.12422683009860205 1.0462543265871767e-21 2.8518089078052706</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="0.12402895118365524" sigma-channel="0.2110263279215579" sigma-noise="0.2990159518136188" total="0.38642700636314076">
        <stand>7.651089236081008e-07 1.169055628570725e-05 0.12341337956663287 2.8134352423571664e-05 3.489662669046702e-21 9.446852848826304e-05 2.1987440479578665e-17 0.012341337956663286</stand>
        <channel-parameters>0.08986127804837767 0.09411783203191013 0.09872822020885953 0.07526546502955135 0.07114641621057112 1.7497219311398092e-17 0.08440930781525638</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="0.2540680093963013" sigma-channel="0.2097334979540612" sigma-noise="0.34422809656423803" total="0.4764784108717662">
        <stand>1.989237158272112e-06 8.87625186159089e-09 1.1614639797280152e-05 2.1361481179440442e-08 3.893386195015603e-21 0.2540680091203782 1.448724780555734e-20 1.1614639797280135e-06</stand>
        <channel-parameters>0.09188934965130244 7.445405896760866e-05 7.716497485557686e-05 0.10435110505495408 0.10405541987127215 1.0730951033759245e-20 0.11759163471986364</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="0.12395928531481995" sigma-channel="0.2431148180662558" sigma-noise="0.3302689828720116" total="0.4284253963369383">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.12334408998598584 2.8118508181350178e-05 3.642167207282676e-21 3.615646663059633e-05 2.2003695669183582e-17 0.012334408998598579</stand>
        <channel-parameters>0.11492060278129518 0.09711172895131943 0.12536440549020283 0.08993419526490488 0.0948128189230859 1.8306183242005408e-17 0.06060955078086264</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="0.2540949869459858" sigma-channel="0.2397007158259384" sigma-noise="0.3000860077708409" total="0.46051309169055027">
        <stand>3.0742522461906873e-07 3.962550003503488e-09 0.00012392619183935796 9.53622527192338e-09 8.042932356599445e-22 0.2540949564232003 1.4592401296621584e-20 1.2392619183935792e-05</stand>
        <channel-parameters>0.1110034608972144 2.0497685268145363e-05 4.1825940299944936e-05 0.12475472814859727 0.12422683009860204 1.0857319938580052e-20 0.11890590883116849</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="0.12402887923207329" sigma-channel="0.2109073453764923" sigma-noise="0.2990159518136188" total="0.38636202020427374">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.12341333026862066 2.8134352423571664e-05 1.0379279455236593e-20 5.8016345793239035e-05 2.195059717731189e-17 0.012341333026862064</stand>
        <channel-parameters>0.08986127804837767 0.09396337100280779 0.09872822020885953 0.07526546502955135 0.07114641621057112 1.7469721859244677e-17 0.08428392325780985</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="0.25375618865078015" sigma-channel="0.20965259837601785" sigma-noise="0.34422809656423803" total="0.4762765979434897">
        <stand>1.989237158272112e-06 8.876251861591407e-09 0.0001757930253337005 2.1361481179438907e-08 6.996916624443234e-22 0.25375612714256396 1.7680478026287715e-20 1.7579302533370042e-05</stand>
        <channel-parameters>0.09188934965130244 7.397513617440289e-05 7.716497485557686e-05 0.10435110505495408 0.10405541987127215 1.3096231009506826e-20 0.11744728378700636</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="0.12395932872301857" sigma-channel="0.24303021006674913" sigma-noise="0.3302689828720116" total="0.4283774028002209">
        <stand>1.2204331998208916e-06 1.1683972590347709e-05 0.12334412221915449 2.8118508181350178e-05 8.235245064742603e-21 6.354472711157847e-05 2.1966529416129955e-17 0.012334412221915449</stand>
        <channel-parameters>0.11492060278129518 0.09695671759292125 0.12536440549020283 0.08993419526490488 0.0948128189230859 1.8275259197821198e-17 0.060518333594693205</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="0.2537644983062131" sigma-channel="0.23962405016201038" sigma-noise="0.3000860077708409" total="0.46029090592416755">
        <stand>3.0742522461906873e-07 3.962550003503229e-09 4.0263611033684354e-05 9.536225271926442e-09 3.788784621799982e-21 0.25376449507986626 1.2987441714021234e-20 4.0263611033684375e-06</stand>
        <channel-parameters>0.1110034608972144 4.640452933720833e-05 4.1825940299944936e-05 0.12475472814859727 0.12422683009860204 9.663166946034797e-21 0.11875127649974669</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="0.4961156777437759" sigma-channel="0.532895120528158" sigma-noise="0.2990159518136188" total="0.7870949844998953">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.49365344431892655 2.8134352423571664e-05 4.7724949612669555e-21 0.00032319583991051627 8.790322112158712e-17 0.04936534443189265</stand>
        <channel-parameters>0.0898612780483777 0.37623963658398696 0.09872822020885953 0.07526546502955134 0.0711464162105711 6.996828450292541e-17 0.33744915442485574</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="1.0158042561167946" sigma-channel="0.501200024507966" sigma-noise="0.34422809656423803" total="1.1838719245661746">
        <stand>1.989237158272112e-06 8.876251861590984e-09 0.0002927280910853648 2.136148117944443e-08 1.0980466922602488e-20 1.0158042135147916 3.967378229134459e-20 2.9272809108536478e-05</stand>
        <channel-parameters>0.09188934965130244 0.00029709785168062594 7.716497485557685e-05 0.10435110505495405 0.1040554198712721 2.93870458217143e-20 0.47015001248016863</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="0.4958371894886367" sigma-channel="0.5053919133613659" sigma-noise="0.3302689828720116" total="0.7812509875951299">
        <stand>1.2204331998208914e-06 1.1683972590347712e-05 0.49337640829407986 2.8118508181350178e-05 3.803642600709002e-21 0.00018570825724385846 8.79706460691978e-17 0.049337640829407975</stand>
        <channel-parameters>0.11492060278129518 0.3882143987676805 0.1253644054902028 0.08993419526490488 0.09481281892308589 7.319183091956302e-17 0.24230137734419635</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="1.0158841646023804" sigma-channel="0.5189557669995074" sigma-noise="0.3000860077708409" total="1.1795708270603187">
        <stand>3.0742522461906873e-07 3.96255000350319e-09 0.00024941810932039736 9.53622527192601e-09 3.217172942639778e-21 1.0158841336778002 6.309097328164892e-20 2.494181093203974e-05</stand>
        <channel-parameters>0.1110034608972144 0.0001208510071761759 4.1825940299944936e-05 0.12475472814859727 0.12422683009860204 4.6942163132113033e-20 0.47539168682754124</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="0.4961156057933704" sigma-channel="0.5327066721128322" sigma-noise="0.2990159518136188" total="0.7869673641671907">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.49365339502208766 2.8134352423571664e-05 4.7724949612669555e-21 0.0002867436572154922 8.78614887032416e-17 0.04936533950220874</stand>
        <channel-parameters>0.0898612780483777 0.3760851755548846 0.09872822020885953 0.07526546502955134 0.0711464162105711 6.992587087898584e-17 0.3373237698674092</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="1.0154924353543562" sigma-channel="0.5010646185212685" sigma-noise="0.34422809656423803" total="1.183547050463151">
        <stand>1.989237158272112e-06 8.876251861590984e-09 0.0004569025694385576 2.1361481179439837e-08 2.7987666497772936e-21 1.0154923315369773 4.326051241694314e-20 4.569025694385577e-05</stand>
        <channel-parameters>0.09188934965130244 0.0002966189288874202 7.716497485557685e-05 0.10435110505495405 0.1040554198712721 3.204378489641881e-20 0.4700056615473114</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="0.4958372328960659" sigma-channel="0.5052291154098908" sigma-noise="0.3302689828720116" total="0.7811457108831882">
        <stand>1.2204331998208914e-06 1.1683972590347712e-05 0.49337644052648144 2.8118508181350178e-05 5.382513114210852e-21 0.00021309651772484067 8.792762184770487e-17 0.049337644052648136</stand>
        <channel-parameters>0.11492060278129518 0.38805938740928236 0.1253644054902028 0.08993419526490488 0.09481281892308589 7.3154092090841e-17 0.242210160158027</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="1.0155536759469146" sigma-channel="0.5188141257679485" sigma-noise="0.3000860077708409" total="1.179223887938797">
        <stand>3.0742522461906873e-07 3.962550003503707e-09 8.523221390229692e-05 9.53622527192601e-09 5.968982772280076e-21 1.0155536723344663 6.126421280870743e-20 8.523221390229689e-06</stand>
        <channel-parameters>0.1110034608972144 0.00014675785124523887 4.1825940299944936e-05 0.12475472814859727 0.12422683009860204 4.5582981562012613e-20 0.4752370544961195</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="1.4883469578869342" sigma-channel="1.5253852841454052" sigma-noise="0.2990159518136188" total="2.152065861347569">
        <stand>7.651089236081007e-07 1.169055628570725e-05 1.4809602836549347 2.8134352423571675e-05 1.0765026228421704e-20 0.0009331353370365245 2.6365863714043866e-16 0.14809602836549343</stand>
        <channel-parameters>0.08986127804837768 1.1285644487228585 0.09872822020885957 0.07526546502955132 0.07114641621057108 2.098573845235994e-16 1.012222078717121</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="3.0471009386419823" sigma-channel="1.4209585725879088" sigma-noise="0.34422809656423803" total="3.3797101026194767">
        <stand>1.9892371582721117e-06 8.876251861592137e-09 0.0010423754230142114 2.136148117943821e-08 2.314901147947714e-21 3.0471007585665597 1.3839450437845014e-19 0.00010423754230142112</stand>
        <channel-parameters>0.09188934965130244 0.0008908146322486723 7.716497485557686e-05 0.10435110505495405 0.1040554198712721 1.0251116497481589e-19 1.4103056865076482</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="1.4875116088751488" sigma-channel="1.3893488961671348" sigma-noise="0.3302689828720116" total="2.062052070842655">
        <stand>1.2204331998208912e-06 1.1683972590347709e-05 1.4801292571179145 2.8118508181350185e-05 1.0872676490705921e-20 0.0005845130322125576 2.6386898575294197e-16 0.14801292571179134</stand>
        <channel-parameters>0.1149206027812952 1.1644881849446436 0.1253644054902029 0.08993419526490487 0.09481281892308589 2.1955086100734755e-16 0.7268129148464197</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="3.0473219962196563" sigma-channel="1.4411288040969656" sigma-noise="0.3000860077708409" total="3.3842392336686165">
        <stand>3.074252246190687e-07 3.962550003502523e-09 0.0005840517599788005 9.536225271928929e-09 3.286697070365002e-21 3.0473219396900673 1.8688789884842132e-19 5.8405175997880035e-05</stand>
        <channel-parameters>0.11100346089721434 0.0003884598655975906 4.182594029994494e-05 0.12475472814859719 0.12422683009860196 1.390519400611654e-19 1.426020428151202</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="1.4883468859465903" sigma-channel="1.525187802265604" sigma-noise="0.2990159518136188" total="2.151925840851794">
        <stand>7.651089236081007e-07 1.169055628570725e-05 1.4809602343681076 2.8134352423571675e-05 9.257922556442665e-21 0.0008966831543415004 2.6360610381244393e-16 0.14809602343681072</stand>
        <channel-parameters>0.08986127804837768 1.1284099876937563 0.09872822020885957 0.07526546502955132 0.07114641621057108 2.098123146929081e-16 1.0120966941596738</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="3.0467891178662003" sigma-channel="1.4208153036592417" sigma-noise="0.34422809656423803" total="3.3793687337022633">
        <stand>1.9892371582721117e-06 8.876251861592089e-09 0.001206516558557556 2.1361481179438424e-08 2.3506443990967705e-22 3.0467888765887463 1.3929123947345442e-19 0.0001206516558557556</stand>
        <channel-parameters>0.09188934965130244 0.0008903357094554666 7.716497485557686e-05 0.10435110505495405 0.1040554198712721 1.031753919228117e-19 1.410161335574791</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="1.4875116522759995" sigma-channel="1.389171254446776" sigma-noise="0.3302689828720116" total="2.061932416662927">
        <stand>1.2204331998208912e-06 1.1683972590347705e-05 1.48012928934377 2.8118508181350178e-05 1.0011474392432185e-20 0.00061190129269354 2.638181748291438e-16 0.1480129289343769</stand>
        <channel-parameters>0.1149206027812952 1.164333173586245 0.1253644054902029 0.08993419526490487 0.09481281892308589 2.1950392632479138e-16 0.7267216976602503</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="3.0469915075687686" sigma-channel="1.440975800275942" sigma-noise="0.3000860077708409" total="3.3838764924620004">
        <stand>3.074252246190687e-07 3.9625500035025715e-09 0.00041989920968928243 9.5362252719285e-09 9.654882898615716e-22 3.046991478346732 1.8429399008709244e-19 4.198992096892822e-05</stand>
        <channel-parameters>0.11100346089721434 0.00041436670966665356 4.182594029994494e-05 0.12475472814859719 0.12422683009860196 1.3712189180245288e-19 1.4258657958197802</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="2.9766938791512842" sigma-channel="3.036601975430065" sigma-noise="0.2990159518136188" total="4.262753634307464">
        <stand>7.651089236081005e-07 1.1690556285707248e-05 2.961920542649558 2.8134352423571675e-05 1.0334425179284836e-20 0.0018480445827255374 5.272806731917006e-16 0.2961920542649556</stand>
        <channel-parameters>0.08986127804837771 2.257051666931166 0.09872822020885952 0.07526546502955135 0.0711464162105711 4.196876928751485e-16 2.024381465155517</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="6.094045965238474" sigma-channel="2.825881257293696" sigma-noise="0.34422809656423803" total="6.726179754454037">
        <stand>1.989237158272113e-06 8.876251861592028e-09 0.0021668776897926425 2.1361481179438566e-08 3.0133663262839818e-21 6.094045576144214 2.817292517017462e-19 0.00021668776897926418</stand>
        <channel-parameters>0.09188934965130242 0.0017813898031007413 7.716497485557686e-05 0.10435110505495403 0.10405541987127209 2.0868165198564195e-19 2.8205391975488694</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="2.9750232388990483" sigma-channel="2.7536641022661175" sigma-noise="0.3302689828720116" total="4.0672480697820435">
        <stand>1.2204331998208919e-06 1.168397259034771e-05 2.960258530359804 2.8118508181350175e-05 1.0549725703853269e-20 0.001182720194665606 5.277056764271987e-16 0.29602585303598045</stand>
        <channel-parameters>0.11492060278129515 2.3288988642100876 0.12536440549020278 0.08993419526490483 0.09481281892308588 4.3907377617317315e-16 1.4535802210997546</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="6.094478746430227" sigma-channel="2.8595479495474385" sigma-noise="0.3000860077708409" total="6.7386747420031">
        <stand>3.074252246190688e-07 3.9625500035025715e-09 0.001085970964906734 9.536225271929074e-09 1.1908810265191511e-21 6.094478648708467 3.6709832761894335e-19 0.00010859709649067342</stand>
        <channel-parameters>0.11100346089721443 0.0007898731532297127 4.182594029994493e-05 0.12475472814859728 0.12422683009860205 2.7313558000898117e-19 2.8519635401366923</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="2.976693807244905" sigma-channel="3.0364035784741508" sigma-noise="0.2990159518136188" total="4.262612256926473">
        <stand>7.651089236081005e-07 1.1690556285707248e-05 2.961920493396527 2.8134352423571668e-05 1.0980326752990138e-20 0.0018115924000305132 5.272337376773447e-16 0.29619204933965265</stand>
        <channel-parameters>0.08986127804837771 2.2568972059020638 0.09872822020885952 0.07526546502955135 0.0711464162105711 4.1965102008515634e-16 2.024256080598071</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="6.093734144420654" sigma-channel="2.825737178954593" sigma-noise="0.34422809656423803" total="6.725836707047579">
        <stand>1.989237158272113e-06 8.876251861591832e-09 0.0023309062733508925 2.1361481179438712e-08 1.507944689653134e-21 6.093733694166398 2.812083463798533e-19 0.00023309062733508918</stand>
        <channel-parameters>0.09188934965130242 0.0017809108803075353 7.716497485557686e-05 0.10435110505495403 0.10405541987127209 2.082958085475037e-19 2.8203948466160105</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="2.975023282277691" sigma-channel="2.7534848512221473" sigma-noise="0.3302689828720116" total="4.067126744650515">
        <stand>1.2204331998208919e-06 1.1683972590347705e-05 2.9602585625635625 2.8118508181350175e-05 9.473223081011098e-21 0.0012101084551465883 5.276550808039252e-16 0.2960258562563562</stand>
        <channel-parameters>0.11492060278129515 2.328743852851689 0.12536440549020278 0.08993419526490483 0.09481281892308588 4.3903490279105596e-16 1.453489003913585</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="6.094148257797977" sigma-channel="2.859393734644958" sigma-noise="0.3000860077708409" total="6.738310406163314">
        <stand>3.074252246190688e-07 3.962550003502475e-09 0.0009219309744294313 9.536225271929648e-09 5.853483011704301e-22 6.094148187365133 3.697555229602479e-19 9.219309744294312e-05</stand>
        <channel-parameters>0.11100346089721443 0.0008157799972987754 4.182594029994493e-05 0.12475472814859728 0.12422683009860205 2.7511263775111766e-19 2.8518089078052706</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="0.21827824285146843" sigma-channel="0.21102274584219338" sigma-noise="0.2990159518136188" total="0.4261297103043954">
        <stand>1.318621210892367e-06 1.1683651670633507e-05 0.12339862274560619 2.8117735859818313e-05 2.7647054339764284e-21 0.1796270835723295 9.446852848825204e-05 0.012339862274560617</stand>
        <channel-parameters>0.08986127804837767 0.09406432186563914 0.09866990986495477 0.07526467902244807 0.07123122339596209 7.519210458853404e-05 0.08445731147035204</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="0.2540680469432512" sigma-channel="0.25607959877175135" sigma-noise="0.34422809656423803" total="0.49861840704981764">
        <stand>3.848291369724828e-07 6.195274522036615e-09 6.517838882145082e-05 1.4909473296569733e-08 1.124945240870068e-20 0.0001221814740402188 0.25406800912037814 6.517838882145081e-06</stand>
        <channel-parameters>0.09188934965130244 4.5410102894789207e-05 5.385811603487699e-05 0.10435113374694674 0.10405540663487815 0.18819249878984093 2.1185196737205117e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="0.21818793215897542" sigma-channel="0.2431261106167968" sigma-noise="0.3302689828720116" total="0.4645361992899732">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.12338158624713257 2.814030315323385e-05 4.849726227521194e-21 0.1795291773454978 3.615646663062932e-05 0.012338158624713257</stand>
        <channel-parameters>0.11492060278129518 0.09717680088270353 0.12546157685061968 0.08982923196135861 0.09477659439401927 3.008385510417706e-05 0.06056177143759725</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="0.2540949780058475" sigma-channel="0.28117650953319256" sigma-noise="0.3000860077708409" total="0.4834005579443437">
        <stand>2.990965804977739e-06 8.185990066320006e-09 8.625745768984251e-05 1.9700305428860354e-08 3.965117994135328e-21 5.8688885329039956e-05 0.2540949564232003 8.625745768984251e-06</stand>
        <channel-parameters>0.1110034608972144 4.5644073667222874e-05 8.640565582946835e-05 0.12475470165193907 0.12422683317939148 0.18905663163916372 1.3593909762207567e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="0.21799890952416665" sigma-channel="0.21090341541748736" sigma-noise="0.2990159518136188" total="0.42592759317458107">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.12328256039471443 2.8117735859818316e-05 1.8283724234834988e-21 0.17936818186212597 5.8016345793228065e-05 0.012328256039471443</stand>
        <channel-parameters>0.08986127804837767 0.09390579763482916 0.09866990986495477 0.07526467902244807 0.07123122339596209 4.617803633166001e-05 0.08433558070490171</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="0.25375618018588" sigma-channel="0.25590987580359037" sigma-noise="0.34422809656423803" total="0.4983723968886883">
        <stand>3.848291369724828e-07 6.195274522036615e-09 6.526651111717276e-05 1.4909473296569733e-08 4.3598356225107904e-21 0.00015039173079605173 0.25375612714256396 6.526651111717276e-06</stand>
        <channel-parameters>0.09188934965130244 5.818763467829718e-05 5.385811603487699e-05 0.10435113374694674 0.10405540663487815 0.18796148250040104 2.6076608011125e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="0.21803606536201342" sigma-channel="0.24305001517659455" sigma-noise="0.3302689828720116" total="0.4644250603953281">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 0.12349758323593699 2.814030315323385e-05 4.33642948739866e-21 0.1792639150353085 6.35447271116114e-05 0.012349758323593696</stand>
        <channel-parameters>0.11492060278129518 0.09704207029675117 0.12546157685061968 0.08982923196135861 0.09477659439401927 5.287215652429794e-05 0.060472288738248725</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="0.2537645177092081" sigma-channel="0.2810112584787967" sigma-noise="0.3000860077708409" total="0.4831307999909189">
        <stand>2.990965804977739e-06 8.185990066320522e-09 8.62181179990961e-05 1.9700305428860354e-08 1.6685790654053643e-21 6.299366386198514e-05 0.25376449507986626 8.621811799909609e-06</stand>
        <channel-parameters>0.1110034608972144 9.256512588607522e-05 8.640565582946835e-05 0.12475470165193907 0.12422683317939148 0.18881075541502637 1.4591011182056127e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="0.872693954185072" sigma-channel="0.5328653216077435" sigma-noise="0.2990159518136188" total="1.0653406629253879">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.49342039607503796 2.8117735859818313e-05 2.7204118364740682e-21 0.7181199817240126 0.0003231958399104722 0.04934203960750377</stand>
        <channel-parameters>0.0898612780483777 0.37601950111634147 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.00025724731596882516 0.33764664973323266</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="1.0158043861493709" sigma-channel="0.7722055826434848" sigma-noise="0.34422809656423803" total="1.3216100011918428">
        <stand>3.848291369724828e-07 6.195274522036898e-09 0.00026084573977797125 1.4909473296572407e-08 5.956647846393343e-21 0.0005310412812946245 1.0158042135147916 2.608457397779712e-05</stand>
        <channel-parameters>0.09188934965130244 0.00020080670925441877 5.385811603487699e-05 0.10435113374694678 0.10405540663487817 0.752423470725204 9.207790385969065e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="0.8725237887643731" sigma-channel="0.5055236159842161" sigma-noise="0.3302689828720116" total="1.0610982467824581">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 0.4937003418520084 2.814030315323386e-05 3.566484377214858e-21 0.7177188159167074 0.00018570825724399038 0.049370034185200834</stand>
        <channel-parameters>0.11492060278129518 0.3885051076518856 0.12546157685061962 0.08982923196135861 0.09477659439401928 0.00015451787254688954 0.24211286170136617</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="1.0158842214769004" sigma-channel="0.7839890066665228" sigma-noise="0.3000860077708409" total="1.3178433617389929">
        <stand>2.9909658049777397e-06 8.185990066321113e-09 0.00034497082075513974 1.9700305428861595e-08 4.377777332891493e-21 0.00024121270911557765 1.0158841336778002 3.4497082075513966e-05</stand>
        <channel-parameters>0.1110034608972144 0.0002529578729971701 8.640565582946837e-05 0.12475470165193907 0.12422683317939148 0.755857712220449 5.5871291178606335e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="0.8724146224298779" sigma-channel="0.5326763149043265" sigma-noise="0.2990159518136188" total="1.0650173094032436">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.4933043364862447 2.8117735859818313e-05 7.313489693933995e-21 0.7178610800138091 0.0002867436572154483 0.04933043364862445</stand>
        <channel-parameters>0.0898612780483777 0.3758609768855316 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.0002282332477119511 0.33752491896778236</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="1.0154925193915418" sigma-channel="0.771980489632086" sigma-noise="0.34422809656423803" total="1.3212387807572916">
        <stand>3.848291369724828e-07 6.19527452203638e-09 0.00026093385997652335 1.4909473296566282e-08 5.956647846393343e-21 0.0005592515380504576 1.015492331536977 2.6093385997652335e-05</stand>
        <channel-parameters>0.09188934965130244 0.00021358424103792677 5.385811603487699e-05 0.10435113374694678 0.10405540663487817 0.7521924544357639 9.696931513361879e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="0.8723719203650169" sigma-channel="0.5053772285852668" sigma-noise="0.3302689828720116" total="1.060903629770954">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.4938163360802698 2.814030315323386e-05 1.0265934802450687e-21 0.7174535536065181 0.00021309651772497245 0.04938163360802697</stand>
        <channel-parameters>0.11492060278129518 0.38837037706593325 0.12546157685061962 0.08982923196135861 0.09477659439401928 0.00017730617396701043 0.24202337900201767</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="1.015553761180228" sigma-channel="0.7837519723026101" sigma-noise="0.3000860077708409" total="1.3174476111008666">
        <stand>2.9909658049777397e-06 8.185990066320077e-09 0.00034493148200061513 1.9700305428861595e-08 4.377777332891493e-21 0.0002455174876485228 1.0155536723344663 3.4493148200061506e-05</stand>
        <channel-parameters>0.1110034608972144 0.00029987892521602245 8.640565582946837e-05 0.12475470165193907 0.12422683317939148 0.7556118359963115 5.686839259845172e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="2.617802521146412" sigma-channel="1.5252898470887357" sigma-noise="0.2990159518136188" total="3.0444719898188413">
        <stand>1.318621210892367e-06 1.1683651670633508e-05 1.480145116850832 2.8117735859818316e-05 1.3792689855165307e-21 2.1541010434618344 0.0009331353370363927 0.1480145116850832</stand>
        <channel-parameters>0.08986127804837768 1.1278999791182145 0.09866990986495477 0.0752646790224481 0.07123122339596205 0.0007427278796496013 1.0128182184342476</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="3.047101291425801" sigma-channel="2.263711014086099" sigma-noise="0.34422809656423803" total="3.8115229000975104">
        <stand>3.8482913697248305e-07 6.195274522036768e-09 0.0007826253484807961 1.4909473296568813e-08 1.0549725703853269e-20 0.001621334100639707 3.0471007585665606 7.826253484807963e-05</stand>
        <channel-parameters>0.09188934965130244 0.0006151976595467642 5.385811603487698e-05 0.10435113374694671 0.10405540663487813 2.257039395886172 2.811251228530045e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="2.617419479653605" sigma-channel="1.389801844261723" sigma-noise="0.3302689828720116" total="2.981863762788426">
        <stand>1.5676717442356607e-06 1.1693028968888633e-05 1.4812170315631377 2.8140303153233854e-05 3.2124246970214476e-22 2.1528911854399335 0.0005845130322129531 0.14812170315631376</stand>
        <channel-parameters>0.1149206027812952 1.1653805923697045 0.1254615768506197 0.08982923196135861 0.09477659439401931 0.00048634191906078944 0.7262491024047499</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="3.0473222041159764" sigma-channel="2.276859980914489" sigma-noise="0.3000860077708409" total="3.8157981603391997">
        <stand>2.99096580497774e-06 8.185990066320651e-09 0.0010348731195161669 1.9700305428859867e-08 1.3348632523242915e-20 0.0007279429058796779 3.0473219396900677 0.00010348731195161666</stand>
        <channel-parameters>0.11100346089721434 0.0008057946712103623 8.640565582946839e-05 0.12475470165193915 0.12422683317939148 2.2673272604372103 1.6861097495566083e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="2.617523202851757" sigma-channel="1.525091778908983" sigma-noise="0.2990159518136188" total="3.044132584333687">
        <stand>1.318621210892367e-06 1.1683651670633508e-05 1.4800290808330157 2.8117735859818316e-05 8.81386522452027e-22 2.153842141751631 0.0008966831543413686 0.14800290808330158</stand>
        <channel-parameters>0.08986127804837768 1.1277414548874045 0.09866990986495477 0.0752646790224481 0.07123122339596205 0.0007137138113927272 1.0126964876687972</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="3.0467894246679403" sigma-channel="2.263480682227089" sigma-noise="0.34422809656423803" total="3.8111367831065635">
        <stand>3.8482913697248305e-07 6.195274522037174e-09 0.0007827134507826872 1.4909473296568506e-08 1.4640435670653516e-20 0.0016495443573955398 3.046788876588746 7.82713450782687e-05</stand>
        <channel-parameters>0.09188934965130244 0.0006279751913302723 5.385811603487698e-05 0.10435113374694671 0.10405540663487813 2.2568083795967318 2.860165341269314e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="2.6172675977870887" sigma-channel="1.389642118272755" sigma-noise="0.3302689828720116" total="2.98165599899638">
        <stand>1.5676717442356607e-06 1.1693028968888633e-05 1.4813330022336966 2.814030315323385e-05 2.4723291438174553e-22 2.1526259231297438 0.0006119012926939353 0.1481333002233697</stand>
        <channel-parameters>0.1149206027812952 1.165245861783752 0.1254615768506197 0.08982923196135861 0.09477659439401931 0.0005091302204809103 0.7261596197054012</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="3.046991743819303" sigma-channel="2.2766151513228428" sigma-noise="0.3000860077708409" total="3.815388164550963">
        <stand>2.99096580497774e-06 8.185990066320625e-09 0.0010348337887510974 1.9700305428860486e-08 1.1841528851263874e-20 0.0007322476844126233 3.0469914783467313 0.0001034833788751097</stand>
        <channel-parameters>0.11100346089721434 0.0008527157234292148 8.640565582946839e-05 0.12475470165193915 0.12422683317939148 2.2670813842130713 1.6960807637549974e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="5.235465359878162" sigma-channel="3.0364097019175227" sigma-noise="0.2990159518136188" total="6.059644540055302">
        <stand>1.3186212108923666e-06 1.1683651670633507e-05 2.960232175909663 2.8117735859818316e-05 1.1168714711987518e-21 4.308072636068568 0.0018480445827252733 0.2960232175909662</stand>
        <channel-parameters>0.08986127804837771 2.255720696121024 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.0014709487251707656 2.0255755714857706</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="6.0940466494230865" sigma-channel="4.517303000443708" sigma-noise="0.34422809656423803" total="7.593544886653842">
        <stand>3.848291369724828e-07 6.1952745220369055e-09 0.0015652947783185217 1.490947329656788e-08 1.5501637768927253e-20 0.0032567733296573306 6.094045576144214 0.0001565294778318522</stand>
        <channel-parameters>0.09188934965130242 0.0012367840849852826 5.3858116034877e-05 0.10435113374694681 0.10405540663487815 4.513963283627624 5.646959513429733e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="5.234763036418868" sigma-channel="2.7545879833290656" sigma-noise="0.3302689828720116" total="5.924489565051616">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 2.9624920882222434 2.814030315323385e-05 1.934288086814894e-21 4.305649739724771 0.0011827201946663975 0.29624920882222433</stand>
        <channel-parameters>0.11492060278129515 2.3306938194464326 0.1254615768506196 0.08982923196135863 0.09477659439401927 0.0009840779888316395 1.452453463459826</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="6.094479178080226" sigma-channel="4.539305802203741" sigma-noise="0.3000860077708409" total="7.6051315064260265">
        <stand>2.99096580497774e-06 8.185990066320564e-09 0.0020697265601651972 1.9700305428859057e-08 1.2918031474106045e-20 0.0014580382010258286 6.094478648708466 0.00020697265601651968</stand>
        <channel-parameters>0.11100346089721443 0.0016350498685301503 8.640565582946835e-05 0.12475470165193907 0.12422683317939148 4.53453158276235 3.3772050062124054e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="5.235186087021924" sigma-channel="3.03621071581444" sigma-noise="0.2990159518136188" total="6.059303542158402">
        <stand>1.3186212108923666e-06 1.1683651670633508e-05 2.960116219458032 2.8117735859818316e-05 4.440573319223953e-22 4.307813734358363 0.0018115924000302493 0.29601162194580327</stand>
        <channel-parameters>0.08986127804837771 2.2555621718902144 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.0014419346569138915 2.0254538407203198</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="6.093734782665207" sigma-channel="4.517072158473751" sigma-noise="0.34422809656423803" total="7.593157279339519">
        <stand>3.848291369724828e-07 6.195274522036936e-09 0.0015653828202084454 1.490947329656754e-08 1.2056829375832309e-20 0.0032849835864131633 6.093733694166398 0.00015653828202084451</stand>
        <channel-parameters>0.09188934965130242 0.0012495616167687903 5.3858116034877e-05 0.10435113374694681 0.10405540663487815 4.513732267338184 5.695873626168979e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="5.234611109097366" sigma-channel="2.7544268113401547" sigma-noise="0.3302689828720116" total="5.924280388668514">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 2.9626079793714255 2.814030315323384e-05 5.147553801510437e-22 4.305384477414581 0.0012101084551473793 0.2962607979371425</stand>
        <channel-parameters>0.11492060278129515 2.33055908886048 0.1254615768506196 0.08982923196135863 0.09477659439401927 0.0010068662902517603 1.4523639807604771</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="6.094148717783564" sigma-channel="4.53906020173848" sigma-noise="0.3000860077708409" total="7.604720094883773">
        <stand>2.99096580497774e-06 8.1859900663205e-09 0.002069687256369331 1.970030542885999e-08 1.2918031474106045e-20 0.0014623429795587739 6.094148187365132 0.00020696872563693303</stand>
        <channel-parameters>0.11100346089721443 0.0016819709207490038 8.640565582946835e-05 0.12475470165193907 0.12422683317939148 4.5342857065382125 3.387176020410819e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="0.21821199462978255" sigma-channel="0.21101435748834707" sigma-noise="0.2990159518136188" total="0.4260916252468858">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.12328256039471443 2.8117735859818313e-05 6.428625212975552e-21 0.1796270835723295 9.44685284882301e-05 0.012328256039471448</stand>
        <channel-parameters>0.08986127804837767 0.09404550202685694 0.09866990986495477 0.07526467902244807 0.07123122339596209 7.519210458851654e-05 0.08445731147035203</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="0.2540680469660995" sigma-channel="0.256079602070708" sigma-noise="0.34422809656423803" total="0.4986184087557325">
        <stand>3.848291369724828e-07 6.195274522038332e-09 6.526651111719414e-05 1.4909473296572592e-08 4.3598356225107904e-21 0.0001221814740402188 0.25406800912037814 6.526651111719415e-06</stand>
        <channel-parameters>0.09188934965130244 6.125086474894233e-05 5.38581160348946e-05 0.10435113374694674 0.10405540663487815 0.18819249878984093 2.1185196751621605e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="0.21825420351615418" sigma-channel="0.24313072055263535" sigma-noise="0.3302689828720116" total="0.46456974253197725">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.12349758323593699 2.814030315323385e-05 4.842549105338874e-21 0.1795291773454979 3.6156466630607314e-05 0.012349758323593694</stand>
        <channel-parameters>0.11492060278129518 0.09718833388112667 0.12546157685061968 0.08982923196135861 0.09477659439401927 3.008385510415875e-05 0.06056177143759726</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="0.2540949779923624" sigma-channel="0.2811765143398878" sigma-noise="0.3000860077708409" total="0.4834005607331351">
        <stand>2.990965804977739e-06 8.18599006632253e-09 8.62181179991175e-05 1.970030542886307e-08 1.6685790654053643e-21 5.868888532903993e-05 0.2540949564232003 8.621811799911752e-06</stand>
        <channel-parameters>0.1110034608972144 6.918410984844677e-05 8.640565582948974e-05 0.12475470165193907 0.12422683317939148 0.18905663163916372 1.3593909747644058e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="0.21806522248112412" sigma-channel="0.2109117957177644" sigma-noise="0.2990159518136188" total="0.4259656867256311">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.12339862274560619 2.8117735859818306e-05 2.757530501944301e-21 0.1793681818621259 5.801634579320612e-05 0.012339862274560623</stand>
        <channel-parameters>0.08986127804837767 0.09392461747361136 0.09866990986495477 0.07526467902244807 0.07123122339596209 4.617803633164254e-05 0.08433558070490171</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="0.2537561801630036" sigma-channel="0.25590987269205906" sigma-noise="0.34422809656423803" total="0.4983723952792961">
        <stand>3.848291369724828e-07 6.195274522038849e-09 6.517838882147218e-05 1.4909473296569528e-08 1.124945240870068e-20 0.00015039173079605173 0.25375612714256396 6.51783888214722e-06</stand>
        <channel-parameters>0.09188934965130244 4.2346872824177894e-05 5.38581160348946e-05 0.10435113374694674 0.10405540663487815 0.18796148250040104 2.6076608025505975e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="0.21796972768227943" sigma-channel="0.24304541065049035" sigma-noise="0.3302689828720116" total="0.4643915103352619">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.12338158624713257 2.814030315323385e-05 4.842549105338874e-21 0.17926391503530856 6.354472711158943e-05 0.012338158624713252</stand>
        <channel-parameters>0.11492060278129518 0.09703053729832803 0.12546157685061968 0.08982923196135861 0.09477659439401927 5.287215652427967e-05 0.060472288738248746</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="0.25376451772271075" sigma-channel="0.2810112517106701" sigma-noise="0.3000860077708409" total="0.48313079606135517">
        <stand>2.990965804977739e-06 8.185990066322013e-09 8.62574576898639e-05 1.9700305428860006e-08 3.965117994135328e-21 6.299366386198513e-05 0.25376449507986626 8.625745768986389e-06</stand>
        <channel-parameters>0.1110034608972144 6.902508970488555e-05 8.640565582948974e-05 0.12475470165193907 0.12422683317939148 0.18881075541502637 1.4591011167523824e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="0.8726276832737981" sigma-channel="0.5328520414463385" sigma-noise="0.2990159518136188" total="1.0652797337452407">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.4933043364862447 2.8117735859818306e-05 2.7491115646025753e-21 0.7181199817240126 0.00032319583991038443 0.04933043364862448</stand>
        <channel-parameters>0.0898612780483777 0.3760006812775593 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.00025724731596875523 0.33764664973323266</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="1.015804386172229" sigma-channel="0.7722055869252411" sigma-noise="0.34422809656423803" total="1.321610003711206">
        <stand>3.8482913697248263e-07 6.195274522038591e-09 0.0002609338599766088 1.4909473296574643e-08 5.956647846393343e-21 0.0005310412812946246 1.0158042135147916 2.609338599766088e-05</stand>
        <channel-parameters>0.09188934965130244 0.0002166474711086227 5.38581160348946e-05 0.10435113374694678 0.10405540663487817 0.752423470725204 9.207790391730978e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="0.8725900834051681" sigma-channel="0.505532479380262" sigma-noise="0.3302689828720116" total="1.061156982926045">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.4938163360802698 2.814030315323386e-05 5.590962848975717e-21 0.7177188159167076 0.0001857082572439024 0.04938163360802696</stand>
        <channel-parameters>0.11492060278129518 0.38851664065030866 0.12546157685061962 0.08982923196135861 0.09477659439401928 0.00015451787254681636 0.24211286170136617</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="1.015884221463409" sigma-channel="0.7839890146152364" sigma-noise="0.3000860077708409" total="1.3178433664573066">
        <stand>2.9909658049777397e-06 8.18599006632294e-09 0.0003449314820007006 1.9700305428863282e-08 4.377777332891493e-21 0.0002412127091155776 1.0158841336778002 3.449314820007006e-05</stand>
        <channel-parameters>0.1110034608972144 0.0002764979091784452 8.640565582948974e-05 0.12475470165193907 0.12422683317939148 0.755857712220449 5.587129112039227e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="0.8724809095245848" sigma-channel="0.5326895945109297" sigma-noise="0.2990159518136188" total="1.0650782511271506">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.49342039607503796 2.8117735859818306e-05 2.7491115646025753e-21 0.7178610800138091 0.00028674365721536037 0.049342039607503795</stand>
        <channel-parameters>0.0898612780483777 0.3758797967243138 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.00022823324771188114 0.33752491896778236</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="1.0154925193686766" sigma-channel="0.7719804854119375" sigma-noise="0.34422809656423803" total="1.3212387782739468">
        <stand>3.8482913697248263e-07 6.195274522038074e-09 0.0002608457397780567 1.490947329656852e-08 5.956647846393343e-21 0.0005592515380504576 1.015492331536977 2.6084573977805666e-05</stand>
        <channel-parameters>0.09188934965130244 0.00019774347918385826 5.38581160348946e-05 0.10435113374694678 0.10405540663487817 0.7521924544357639 9.696931519120004e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="0.8723056091439777" sigma-channel="0.5053683658042343" sigma-noise="0.3302689828720116" total="1.0608448811899889">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.4937003418520084 2.814030315323386e-05 9.9788499151579e-22 0.7174535536065182 0.00021309651772488458 0.04937003418520083</stand>
        <channel-parameters>0.11492060278129518 0.38835884406751 0.12546157685061962 0.08982923196135861 0.09477659439401928 0.00017730617396693733 0.2420233790020177</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="1.015553761193724" sigma-channel="0.7837519636492422" sigma-noise="0.3000860077708409" total="1.3174476059633655">
        <stand>2.9909658049777397e-06 8.185990066321905e-09 0.0003449708207552252 1.9700305428860218e-08 4.377777332891493e-21 0.0002455174876485228 1.0155536723344663 3.4497082075522524e-05</stand>
        <channel-parameters>0.1110034608972144 0.000276338889034884 8.640565582948974e-05 0.12475470165193907 0.12422683317939148 0.7556118359963115 5.6868392540273284e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="2.6177362583014947" sigma-channel="1.5252759305104855" sigma-noise="0.2990159518136188" total="3.0444080412553016">
        <stand>1.318621210892367e-06 1.168365167063351e-05 1.4800290808330157 2.8117735859818306e-05 1.1973989134933907e-22 2.1541010434618344 0.0009331353370361289 0.14800290808330158</stand>
        <channel-parameters>0.08986127804837768 1.1278811592794327 0.09866990986495477 0.0752646790224481 0.07123122339596205 0.0007427278796493915 1.0128182184342476</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="3.0471012914486573" sigma-channel="2.26371101844649" sigma-noise="0.34422809656423803" total="3.8115229027054736">
        <stand>3.848291369724829e-07 6.195274522038458e-09 0.0007827134507829438 1.4909473296569892e-08 1.4640435670653516e-20 0.001621334100639707 3.0471007585665606 7.827134507829435e-05</stand>
        <channel-parameters>0.09188934965130244 0.0006310384214011036 5.385811603489462e-05 0.10435113374694671 0.10405540663487813 2.257039395886172 2.8112512302582156e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="2.6174857663554287" sigma-channel="1.3898115149585444" sigma-noise="0.3302689828720116" total="2.981926455369405">
        <stand>1.5676717442356607e-06 1.1693028968888625e-05 1.4813330022336966 2.8140303153233865e-05 8.212011951495717e-22 2.152891185439932 0.0005845130322126892 0.1481333002233697</stand>
        <channel-parameters>0.1149206027812952 1.1653921253681272 0.1254615768506197 0.08982923196135861 0.09477659439401931 0.00048634191906056983 0.72624910240475</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="3.0473222041024868" sigma-channel="2.2768599893671397" sigma-noise="0.3000860077708409" total="3.8157981653720645">
        <stand>2.99096580497774e-06 8.185990066321846e-09 0.001034833788751354 1.9700305428862792e-08 1.1841528851263874e-20 0.0007279429058796778 3.0473219396900677 0.00010348337887513535</stand>
        <channel-parameters>0.11100346089721434 0.0008293347073917748 8.640565582948971e-05 0.12475470165193915 0.12422683317939148 2.2673272604372103 1.6861097478105417e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="2.617589471090056" sigma-channel="1.5251056954436604" sigma-noise="0.2990159518136188" total="3.0441965378199902">
        <stand>1.318621210892367e-06 1.1683651670633512e-05 1.480145116850832 2.8117735859818313e-05 8.423843278158508e-22 2.15384214175163 0.0008966831543411051 0.1480145116850832</stand>
        <channel-parameters>0.08986127804837768 1.1277602747261868 0.09866990986495477 0.0752646790224481 0.07123122339596205 0.0007137138113925175 1.0126964876687972</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="3.0467894246450817" sigma-channel="2.263480677887692" sigma-noise="0.34422809656423803" total="3.8111367805110685">
        <stand>3.848291369724829e-07 6.19527452203876e-09 0.0007826253484810529 1.490947329657004e-08 1.0549725703853269e-20 0.00164954435739554 3.046788876588746 7.826253484810528e-05</stand>
        <channel-parameters>0.09188934965130244 0.000612134429476339 5.385811603489462e-05 0.10435113374694671 0.10405540663487813 2.2568083795967318 2.860165342997017e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="2.617201305559638" sigma-channel="1.3896324476109596" sigma-noise="0.3302689828720116" total="2.981593301294396">
        <stand>1.5676717442356607e-06 1.169302896888863e-05 1.4812170315631377 2.814030315323386e-05 1.6857148005150588e-22 2.1526259231297433 0.0006119012926936714 0.14812170315631376</stand>
        <channel-parameters>0.1149206027812952 1.1652343287853286 0.1254615768506197 0.08982923196135861 0.09477659439401931 0.0005091302204806909 0.7261596197054018</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="3.0469917438327943" sigma-channel="2.276615142627525" sigma-noise="0.3000860077708409" total="3.815388159373303">
        <stand>2.99096580497774e-06 8.18599006632249e-09 0.0010348731195164234 1.9700305428861522e-08 1.3348632523242915e-20 0.0007322476844126229 3.0469914783467313 0.00010348731195164234</stand>
        <channel-parameters>0.11100346089721434 0.0008291756872482128 8.640565582948971e-05 0.12475470165193915 0.12422683317939148 2.2670813842130713 1.6960807620094234e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="5.23539914112247" sigma-channel="3.0363957208594154" sigma-noise="0.2990159518136188" total="6.05958032209808">
        <stand>1.3186212108923668e-06 1.1683651670633514e-05 2.960116219458032 2.811773585981831e-05 3.4713004498289517e-22 4.308072636068567 0.0018480445827247461 0.29601162194580327</stand>
        <channel-parameters>0.08986127804837771 2.255701876282242 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.001470948725170346 2.0255755714857706</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="6.094046649445928" sigma-channel="4.517303004808496" sigma-noise="0.34422809656423803" total="7.593544889268729">
        <stand>3.8482913697248263e-07 6.195274522038382e-09 0.0015653828202089578 1.490947329656981e-08 1.2056829375832309e-20 0.00325677332965733 6.094045576144214 0.0001565382820208958</stand>
        <channel-parameters>0.09188934965130242 0.0012526248468398248 5.3858116034894595e-05 0.10435113374694681 0.10405540663487815 4.513963283627624 5.646959516885863e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="5.234829279048144" sigma-channel="2.7545977415604965" sigma-noise="0.3302689828720116" total="5.924552632869187">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 2.9626079793714255 2.814030315323386e-05 9.492986996352343e-23 4.305649739724772 0.0011827201946658695 0.2962607979371425</stand>
        <channel-parameters>0.11492060278129515 2.3307053524448555 0.1254615768506196 0.08982923196135863 0.09477659439401927 0.0009840779888312004 1.4524534634598265</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="6.094479178066745" sigma-channel="4.5393058107438575" sigma-noise="0.3000860077708409" total="7.605131511512598">
        <stand>2.99096580497774e-06 8.185990066322196e-09 0.002069687256369845 1.9700305428860665e-08 1.2918031474106045e-20 0.0014580382010258282 6.094478648708466 0.00020696872563698447</stand>
        <channel-parameters>0.11100346089721443 0.0016585899047117678 8.640565582948974e-05 0.12475470165193907 0.12422683317939148 4.53453158276235 3.3772050027204877e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="5.2352523084724565" sigma-channel="3.0362246968585014" sigma-noise="0.2990159518136188" total="6.059367762615064">
        <stand>1.3186212108923668e-06 1.1683651670633512e-05 2.960232175909663 2.8117735859818306e-05 5.086054384092208e-22 4.307813734358363 0.001811592400029722 0.2960232175909662</stand>
        <channel-parameters>0.08986127804837771 2.255580991728997 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.001441934656913472 2.02545384072032</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="6.093734782642365" sigma-channel="4.517072154119484" sigma-noise="0.34422809656423803" total="7.5931572767308895">
        <stand>3.8482913697248263e-07 6.195274522038389e-09 0.0015652947783190345 1.490947329657101e-08 1.5501637768927253e-20 0.0032849835864131637 6.093733694166398 0.00015652947783190344</stand>
        <channel-parameters>0.09188934965130242 0.0012337208549150606 5.3858116034894595e-05 0.10435113374694681 0.10405540663487815 4.513732267338184 5.695873629624683e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="5.234544863707173" sigma-channel="2.7544170531155787" sigma-noise="0.3302689828720116" total="5.924217318237436">
        <stand>1.5676717442356596e-06 1.1693028968888625e-05 2.9624920882222434 2.814030315323385e-05 1.1430481463049726e-21 4.305384477414582 0.0012101084551468517 0.29624920882222433</stand>
        <channel-parameters>0.11492060278129515 2.3305475558620565 0.1254615768506196 0.08982923196135863 0.09477659439401927 0.0010068662902513212 1.4523639807604776</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="6.0941487177970455" sigma-channel="4.539060193076645" sigma-noise="0.3000860077708409" total="7.604720089724553">
        <stand>2.99096580497774e-06 8.185990066322036e-09 0.0020697265601657107 1.970030542886228e-08 1.2918031474106045e-20 0.0014623429795587734 6.094148187365132 0.00020697265601657102</stand>
        <channel-parameters>0.11100346089721443 0.0016584308845682071 8.640565582948974e-05 0.12475470165193907 0.12422683317939148 4.5342857065382125 3.387176016919326e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="0.2539588469110174" sigma-channel="0.2235177247824756" sigma-noise="0.2990159518136188" total="0.4515150148724984">
        <stand>2.5459939940672213e-06 4.965617034947226e-09 5.484207219033387e-06 1.1950194348958175e-08 5.786201597776666e-21 0.17962708357232945 0.1795249473884156 5.48420721903336e-07</stand>
        <channel-parameters>0.08986127804837767 4.0083085664234016e-05 4.1935261258566265e-05 0.10650489030023012 0.10061569225920199 0.14289265257222158 3.589482778034076e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="0.1754479120185723" sigma-channel="0.21967091823063578" sigma-noise="0.34422809656423803" total="0.4444437699104418">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680846e-05 3.504240308731023e-26 0.00012218147404023435 9.793532112661663e-05 0.017457712258469853</stand>
        <channel-parameters>0.09188934965130244 0.1383601480979351 0.14376408249414838 1.6917263935519603e-05 9.483357585581715e-05 7.254235929353455e-05 5.654988693711266e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="0.25399277953653004" sigma-channel="0.2639762100456692" sigma-noise="0.3302689828720116" total="0.49322750589771525">
        <stand>1.9232941231933906e-06 3.2467347885062686e-09 9.239987144945748e-05 7.813552968171436e-09 1.345628278552713e-21 0.17952917734549786 0.17967080428252222 9.239987144945747e-06</stand>
        <channel-parameters>0.11492060278129518 2.5323256185259216e-05 3.483618036572508e-05 0.1271618594798363 0.13400734561981545 0.14949443201143559 1.6815831954518163e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="0.17546002002562247" sigma-channel="0.24963112102412874" sigma-noise="0.3000860077708409" total="0.42796439953691967">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 1.4016961234924092e-24 5.868888532902438e-05 0.00010442543771963761 0.017458919936053377</stand>
        <channel-parameters>0.1110034608972144 0.13971557650298516 0.17456651952610164 9.164125898342855e-05 3.172427924989189e-05 7.769662881398845e-05 2.7463960430458692e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="0.2535872465369942" sigma-channel="0.22338209792013736" sigma-noise="0.2990159518136188" total="0.4512389530131685">
        <stand>2.5459939940672213e-06 4.965617034946708e-09 0.0001105781436727129 1.1950194348958175e-08 3.399954117143188e-21 0.1793681818621259 0.17925829014415548 1.1057814367271295e-05</stand>
        <channel-parameters>0.08986127804837767 3.980526206857125e-05 4.1935261258566265e-05 0.10650489030023012 0.10061569225920199 0.14268040707924567 3.584309152701542e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="0.17544784232046426" sigma-channel="0.21955401995950238" sigma-noise="0.34422809656423803" total="0.4443859758357845">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680846e-05 4.4503851920884e-24 0.00015039173079606726 9.23100501905093e-05 0.017457703446240282</stand>
        <channel-parameters>0.09188934965130244 0.1381744726270014 0.14376408249414838 1.6917263935519603e-05 9.483357585581715e-05 6.837562536468984e-05 6.960658675630081e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="0.2536139836168619" sigma-channel="0.2638488568675734" sigma-noise="0.3302689828720116" total="0.4929643729557464">
        <stand>1.9232941231933906e-06 3.2467347885062686e-09 2.359711735495021e-05 7.813552968169904e-09 5.93870613601264e-21 0.17926391503530856 0.17940039265881286 2.3597117354950217e-06</stand>
        <channel-parameters>0.11492060278129518 2.8604358919489e-05 3.483618036572508e-05 0.1271618594798363 0.13400734561981545 0.14926943701429538 1.6790985818096406e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="0.1754600915168528" sigma-channel="0.24951632583069444" sigma-noise="0.3000860077708409" total="0.4278974791126875">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169755e-05 2.523053022286337e-24 6.29936638619696e-05 0.0001469511097159699 0.01745892387002245</stand>
        <channel-parameters>0.1110034608972144 0.13951034569966023 0.17456651952610164 9.164125898342855e-05 3.172427924989189e-05 0.00010933739972495493 2.9478417965780582e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="1.0152779618184022" sigma-channel="0.5965492690884381" sigma-noise="0.2990159518136188" total="1.2149365866756516">
        <stand>2.5459939940672217e-06 4.9656170349479565e-09 0.0001521580785107308 1.1950194348957456e-08 4.7724949612669555e-21 0.7181199817240126 0.7176998036872722 1.521580785107308e-05</stand>
        <channel-parameters>0.0898612780483777 0.0001599156072634419 4.1935261258566265e-05 0.10650489030023012 0.10061569225920199 0.5712522420494225 0.00014350170674137507</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="0.7017915213864765" sigma-channel="0.578878398407844" sigma-noise="0.34422809656423803" total="0.9726790437227556">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680847e-05 8.830685578002179e-24 0.0005310412812946868 0.0003833033781023055 0.06983083581543019</stand>
        <channel-parameters>0.09188934965130244 0.5531620791853398 0.1437640824941484 1.6917263935519603e-05 9.483357585581716e-05 0.0002839193362808711 0.0002457845974772329</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="1.0154028991442252" sigma-channel="0.6360100001515798" sigma-noise="0.3302689828720116" total="1.242831190842354">
        <stand>1.9232941231933906e-06 3.2467347885067165e-09 0.00019560262231973 7.81355296816952e-09 9.97559097167078e-21 0.7177188159167074 0.7182775996945248 1.9560262231973002e-05</stand>
        <channel-parameters>0.11492060278129518 0.00010621467884238157 3.483618036572507e-05 0.1271618594798363 0.13400734561981545 0.5976402355500319 6.722605861344001e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="0.7018401625864257" sigma-channel="0.5956328341588755" sigma-noise="0.3000860077708409" total="0.9681992041967996">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169756e-05 4.48542759517571e-24 0.0002412127091155154 0.0004814902588730488 0.06983568564521395</stand>
        <channel-parameters>0.1110034608972144 0.5585544598069533 0.17456651952610164 9.164125898342852e-05 3.172427924989189e-05 0.00035824767162240343 0.00011287752802481758</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="1.014906361434551" sigma-channel="0.5963460270405253" sigma-noise="0.2990159518136188" total="1.2145262639755234">
        <stand>2.5459939940672217e-06 4.965617034946922e-09 0.0002682176673039873 1.195019434896205e-08 1.7941710380702838e-22 0.7178610800138093 0.717433146443012 2.6821766730398728e-05</stand>
        <channel-parameters>0.0898612780483777 0.00015963778366777912 4.1935261258566265e-05 0.10650489030023012 0.10061569225920199 0.5710399965564465 0.0001434499704880497</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="0.7017914516904739" sigma-channel="0.578700977707467" sigma-noise="0.34422809656423803" total="0.9725734140565633">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680848e-05 2.102544185238614e-24 0.0005592515380505197 0.0003776781071661983 0.06983082700341033</stand>
        <channel-parameters>0.09188934965130244 0.5529764037144062 0.1437640824941484 1.6917263935519603e-05 9.483357585581716e-05 0.0002797526023520264 0.00025884129729642104</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="1.0150241032155596" sigma-channel="0.6357985840608745" sigma-noise="0.3302689828720116" total="1.2424135264273635">
        <stand>1.9232941231933906e-06 3.246734788506199e-09 7.960839405829884e-05 7.813552968172583e-09 7.894352567509249e-22 0.7174535536065181 0.7180071880708156 7.960839405829884e-06</stand>
        <channel-parameters>0.11492060278129518 0.00010949578157661134 3.483618036572507e-05 0.1271618594798363 0.13400734561981545 0.597415240552892 6.720121247701826e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="0.7018402340767177" sigma-channel="0.5954404035814824" sigma-noise="0.3000860077708409" total="0.9680808852807609">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.364070696381783e-24 0.00024551748764846057 0.0005240159308693811 0.0698356895790894</stand>
        <channel-parameters>0.1110034608972144 0.5583492290036284 0.17456651952610164 9.164125898342852e-05 3.172427924989189e-05 0.00038988844253336994 0.00011489198556013948</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="3.045462280581733" sigma-channel="1.7221431306957515" sigma-noise="0.2990159518136188" total="3.511413960855037">
        <stand>2.5459939940672213e-06 4.965617034948046e-09 0.0005725456098137872 1.195019434895418e-08 7.535518359895193e-21 2.1541010434618344 2.1528327538175565 5.725456098137872e-05</stand>
        <channel-parameters>0.08986127804837768 0.000479468998194663 4.193526125856625e-05 0.10650489030023012 0.10061569225920192 1.7135444806552913 0.0004304533839707998</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="2.105374490518505" sigma-channel="1.6680501821399385" sigma-noise="0.34422809656423803" total="2.7080410148163145">
        <stand>2.7249562998547034e-06 1.653711683645174e-05 2.094924986333759 3.979802686680847e-05 5.256360463096535e-24 0.0016213341006398934 0.001144284863370809 0.20949249863337588</stand>
        <channel-parameters>0.09188934965130244 1.6593005620850858 0.14376408249414843 1.6917263935519603e-05 9.483357585581714e-05 0.0008475912749137684 0.000750410492250887</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="3.0458298970356754" sigma-channel="1.8058496372130137" sigma-noise="0.3302689828720116" total="3.556297270328514">
        <stand>1.9232941231933906e-06 3.246734788506486e-09 0.0004708018598465783 7.813552968172368e-09 1.0119124654716402e-20 2.1528911854399335 2.154562387459866 4.708018598465782e-05</stand>
        <channel-parameters>0.1149206027812952 0.0003219251392613745 3.483618036572505e-05 0.12716185947983638 0.13400734561981545 1.792695711652956 0.00020165332970389823</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="2.1055205548529834" sigma-channel="1.6881814462223996" sigma-noise="0.3000860077708409" total="2.715368301784826">
        <stand>1.425233159052797e-06 1.653826686499576e-05 2.0950706086991677 3.980079451169756e-05 6.5178869742397045e-24 0.0007279429058794913 0.0014869964486154792 0.20950706086991674</stand>
        <channel-parameters>0.11100346089721434 1.6754581486175348 0.1745665195261017 9.164125898342849e-05 3.17242792498919e-05 0.0011063837857781772 0.00034064704160977457</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="3.045090680192403" sigma-channel="1.721931944983242" sigma-noise="0.2990159518136188" total="3.5109880964177886">
        <stand>2.5459939940672213e-06 4.965617034947742e-09 0.0006885816276303671 1.1950194348955973e-08 9.903824130147969e-21 2.1538421417516305 2.1525660965732953 6.885816276303672e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004791911745990001 4.193526125856625e-05 0.10650489030023012 0.10061569225920192 1.7133322351623148 0.0004304016477174745</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="2.1053744208404876" sigma-channel="1.6678654845358853" sigma-noise="0.34422809656423803" total="2.7079271978581296">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 2.0949248982314566 3.979802686680847e-05 5.571742090882327e-24 0.0016495443573957263 0.0011386595924347022 0.20949248982314567</stand>
        <channel-parameters>0.09188934965130244 1.6591148866141519 0.14376408249414843 1.6917263935519603e-05 9.483357585581714e-05 0.000843424540984924 0.0007634671920700752</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="3.0454511011096783" sigma-channel="1.8056262818826527" sigma-noise="0.3302689828720116" total="3.555859429184854">
        <stand>1.9232941231933906e-06 3.2467347885059526e-09 0.00035483118928750825 7.813552968173804e-09 9.79617386786375e-21 2.1526259231297438 2.1542919758361556 3.5483118928750846e-05</stand>
        <channel-parameters>0.1149206027812952 0.0003252062419956042 3.483618036572505e-05 0.12716185947983638 0.13400734561981545 1.7924707166558156 0.00020162848356747654</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="2.105520626335245" sigma-channel="1.6879777838102565" sigma-noise="0.3000860077708409" total="2.715241742206389">
        <stand>1.425233159052797e-06 1.653826686499576e-05 2.0950706480299317 3.980079451169756e-05 7.46403185759708e-24 0.0007322476844124366 0.001529522120611811 0.20950706480299322</stand>
        <channel-parameters>0.11100346089721434 1.67525291781421 0.1745665195261017 9.164125898342849e-05 3.17242792498919e-05 0.0011380245566891432 0.00034266149914509653</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="6.090738760134828" sigma-channel="3.431290558443301" sigma-noise="0.2990159518136188" total="6.997161144357752">
        <stand>2.5459939940672213e-06 4.965617034947985e-09 0.0012031490116289464 1.1950194348956405e-08 6.889616786189891e-21 4.308072636068567 4.305532179012982 0.00012031490116289462</stand>
        <channel-parameters>0.08986127804837771 0.0009587990845914944 4.193526125856625e-05 0.10650489030023014 0.10061569225920201 3.426982838564094 0.0008608808998149368</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="4.210748945429658" sigma-channel="3.3228924386890686" sigma-noise="0.34422809656423803" total="5.374989657943371">
        <stand>2.7249562998547042e-06 1.6537116836451735e-05 4.1898499285861615 3.979802686680847e-05 3.784579533429505e-24 0.003256773329657703 0.0022857570912735653 0.41898499285861596</stand>
        <channel-parameters>0.09188934965130242 3.318508286434705 0.14376408249414843 1.691726393551961e-05 9.483357585581714e-05 0.001693099182863115 0.0015073493344113676</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="6.091470395265371" sigma-channel="3.5918742194690654" sigma-noise="0.3302689828720116" total="7.079311377946888">
        <stand>1.9232941231933906e-06 3.2467347885062674e-09 0.0008835786237249277 7.813552968173588e-09 7.535518359895193e-21 4.305649739724772 4.308989569107874 8.835786237249279e-05</stand>
        <channel-parameters>0.11492060278129515 0.0006454908298898638 3.483618036572508e-05 0.12716185947983633 0.13400734561981548 3.585278925807341 0.00040329423633958566</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="4.211041144635536" sigma-channel="3.357194216898463" sigma-noise="0.3000860077708409" total="5.393855035487114">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 5.8871237186681195e-24 0.001458038201025455 0.0029952557332291233 0.4190141237077201</stand>
        <channel-parameters>0.11100346089721443 3.350813681833407 0.17456651952610155 9.164125898342855e-05 3.17242792498919e-05 0.0022285879570118367 0.0006823013119872101</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="6.0903671597288085" sigma-channel="3.4310785793339917" sigma-noise="0.2990159518136188" total="6.996733730627937">
        <stand>2.5459939940672213e-06 4.965617034947912e-09 0.0013191054632593622 1.1950194348955831e-08 9.257922556442665e-21 4.307813734358363 4.305265521768723 0.0001319105463259362</stand>
        <channel-parameters>0.08986127804837771 0.0009585212609958314 4.193526125856625e-05 0.10650489030023014 0.10061569225920201 3.426770593071119 0.0008608291635616114</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="4.210748875812355" sigma-channel="3.322707012036281" sigma-noise="0.34422809656423803" total="5.374874972076497">
        <stand>2.7249562998547042e-06 1.653711683645174e-05 4.189849840544271 3.979802686680847e-05 7.043523020549357e-24 0.0032849835864135367 0.0022801318203374576 0.4189849840544271</stand>
        <channel-parameters>0.09188934965130242 3.3183226109637713 0.14376408249414843 1.691726393551961e-05 9.483357585581714e-05 0.0016889324489342702 0.0015204060342305559</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="6.091091599350208" sigma-channel="3.591649638215357" sigma-noise="0.3302689828720116" total="7.078871491729067">
        <stand>1.9232941231933906e-06 3.2467347885064374e-09 0.000767687474543245 7.81355296817201e-09 8.396720458168929e-21 4.305384477414581 4.308719157484165 7.676874745432452e-05</stand>
        <channel-parameters>0.11492060278129515 0.0006487719326240935 3.483618036572508e-05 0.12716185947983633 0.13400734561981548 3.5850539308102003 0.0004032693902031639</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="4.2110412160906945" sigma-channel="3.3569893977359166" sigma-noise="0.3000860077708409" total="5.393727611975394">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 4.190141276380998 3.980079451169756e-05 5.466614881620397e-24 0.0014623429795584007 0.0030377814052254567 0.41901412763809975</stand>
        <channel-parameters>0.11100346089721443 3.350608451030083 0.17456651952610155 9.164125898342855e-05 3.17242792498919e-05 0.0022602287279228036 0.0006843157695225322</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="0.2539588711657803" sigma-channel="0.2235177289497083" sigma-noise="0.2990159518136188" total="0.45151503057776166">
        <stand>2.5459939940672213e-06 4.9656170349472434e-09 0.0001105781436727129 1.1950194348965087e-08 3.399954117143188e-21 0.17962708357232945 0.1795249473884156 1.1057814367271291e-05</stand>
        <channel-parameters>0.08986127804837767 5.890292444644232e-05 4.193526125856626e-05 0.10650489030023018 0.10061569225920199 0.14289265257222158 3.589482778036144e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="0.17544782345679913" sigma-channel="0.21966094124105942" sigma-noise="0.34422809656423803" total="0.44443880380416234">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680847e-05 1.14763870110941e-24 0.00012218147404020324 9.793532112658554e-05 0.017457703446240282</stand>
        <channel-parameters>0.09188934965130244 0.13834430733608094 0.14376408249414838 1.6917263935519603e-05 9.483357585579167e-05 7.254235929351151e-05 5.654988693709826e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="0.25399276366851664" sigma-channel="0.2639762091912435" sigma-noise="0.3302689828720116" total="0.4932274972690221">
        <stand>1.9232941231933906e-06 3.2467347885102693e-09 2.3597117354920003e-05 7.813552968170837e-09 5.93870613601264e-21 0.17952917734549786 0.17967080428252222 2.3597117354919995e-06</stand>
        <channel-parameters>0.11492060278129518 1.3790257762147386e-05 3.483618036575579e-05 0.1271618594798363 0.1340073456198154 0.14949443201143559 1.681583195451815e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="0.17546005956151195" sigma-channel="0.24961794670745252" sigma-noise="0.3000860077708409" total="0.4279567313170983">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169756e-05 2.5843772276891296e-24 5.868888532905552e-05 0.00010442543771960655 0.01745892387002245</stand>
        <channel-parameters>0.1110034608972144 0.13969203646680395 0.17456651952610164 9.164125898342855e-05 3.172427924986146e-05 7.769662881396529e-05 2.7463960430473254e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="0.25358722224668667" sigma-channel="0.22338209535934375" sigma-noise="0.2990159518136188" total="0.4512389380948034">
        <stand>2.5459939940672213e-06 4.965617034946726e-09 5.484207219033387e-06 1.1950194348965087e-08 5.786201597776666e-21 0.17936818186212597 0.17925829014415548 5.48420721903336e-07</stand>
        <channel-parameters>0.08986127804837767 2.0985423286362924e-05 4.193526125856626e-05 0.10650489030023018 0.10061569225920199 0.14268040707924567 3.584309152703607e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="0.1754479308822279" sigma-channel="0.2195639895546119" sigma-noise="0.34422809656423803" total="0.44439093647849204">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680847e-05 1.14763870110941e-24 0.00015039173079603622 9.231005019047824e-05 0.017457712258469853</stand>
        <channel-parameters>0.09188934965130244 0.13819031338885557 0.14376408249414838 1.6917263935519603e-05 9.483357585579167e-05 6.837562536466682e-05 6.960658675628643e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="0.25361399950857466" sigma-channel="0.2638488583699451" sigma-noise="0.3302689828720116" total="0.492964381935624">
        <stand>1.9232941231933906e-06 3.2467347885102693e-09 9.239987144948769e-05 7.813552968170837e-09 1.345628278552713e-21 0.17926391503530856 0.17940039265881286 9.239987144948768e-06</stand>
        <channel-parameters>0.11492060278129518 4.013735734264839e-05 3.483618036575579e-05 0.1271618594798363 0.1340073456198154 0.14926943701429538 1.6790985818096406e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="0.1754600519809705" sigma-channel="0.2495294883723233" sigma-noise="0.3000860077708409" total="0.42790513839910765">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 4.827091025276984e-24 6.299366386200066e-05 0.0001469511097159388 0.017458919936053377</stand>
        <channel-parameters>0.1110034608972144 0.13953388573584147 0.17456651952610164 9.164125898342855e-05 3.172427924986146e-05 0.00010933739972493182 2.9478417965795114e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="1.0152779860859054" sigma-channel="0.5965492744302922" sigma-noise="0.2990159518136188" total="1.2149366095780323">
        <stand>2.5459939940672217e-06 4.965617034946473e-09 0.0002682176673039873 1.1950194348965208e-08 1.7941710380702838e-22 0.7181199817240126 0.7176998036872722 2.682176673039872e-05</stand>
        <channel-parameters>0.0898612780483777 0.0001787354460456502 4.193526125856626e-05 0.10650489030023018 0.10061569225920199 0.5712522420494225 0.0001435017067414577</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="0.7017914328268118" sigma-channel="0.5788632613809881" sigma-noise="0.34422809656423803" total="0.972669971280075">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680847e-05 6.833268602025496e-24 0.0005310412812945625 0.00038330337810218106 0.06983082700341033</stand>
        <channel-parameters>0.09188934965130244 0.5531462384234856 0.1437640824941484 1.6917263935519603e-05 9.483357585579167e-05 0.00028391933628077893 0.0002457845974771753</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="1.0154028832677102" sigma-channel="0.6360099983301167" sigma-noise="0.3302689828720116" total="1.242831176938995">
        <stand>1.9232941231933906e-06 3.246734788510819e-09 7.960839405841973e-05 7.813552968171722e-09 7.894352567509249e-22 0.7177188159167074 0.7182775996945248 7.960839405841974e-06</stand>
        <channel-parameters>0.11492060278129518 9.468168041934105e-05 3.483618036575579e-05 0.1271618594798363 0.13400734561981542 0.5976402355500319 6.722605861343997e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="0.701840202121373" sigma-channel="0.5956107595551658" sigma-noise="0.3000860077708409" total="0.9681856527915979">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.609367517992954e-24 0.00024121270911563975 0.00048149025887292445 0.0698356895790894</stand>
        <channel-parameters>0.1110034608972144 0.5585309197707721 0.17456651952610164 9.164125898342852e-05 3.172427924986146e-05 0.00035824767162231095 0.0001128775280248758</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="1.014906337158162" sigma-channel="0.596346022299546" sigma-noise="0.2990159518136188" total="1.214526241361335">
        <stand>2.5459939940672217e-06 4.96561703494699e-09 0.00015215807851073072 1.1950194348968269e-08 4.7724949612669555e-21 0.7178610800138091 0.717433146443012 1.5215807851073073e-05</stand>
        <channel-parameters>0.0898612780483777 0.0001408179448855708 4.193526125856626e-05 0.10650489030023018 0.10061569225920199 0.5710399965564465 0.00014344997048813232</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="0.7017915402501363" sigma-channel="0.5787161143302926" sigma-noise="0.34422809656423803" total="0.9725824846337967">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680846e-05 4.59055480443764e-24 0.0005592515380503953 0.000377678107166074 0.06983083581543019</stand>
        <channel-parameters>0.09188934965130244 0.5529922444762602 0.1437640824941484 1.6917263935519603e-05 9.483357585579167e-05 0.00027975260235193436 0.0002588412972963635</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="1.0150241190979994" sigma-channel="0.635798586151662" sigma-noise="0.3302689828720116" total="1.2424135404729115">
        <stand>1.9232941231933906e-06 3.246734788510819e-09 0.00019560262231985094 7.813552968171722e-09 9.97559097167078e-21 0.7174535536065181 0.7180071880708156 1.956026223198509e-05</stand>
        <channel-parameters>0.11492060278129518 0.00012102877999984207 3.483618036575579e-05 0.1271618594798363 0.13400734561981542 0.597415240552892 6.720121247701823e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="0.7018401945417722" sigma-channel="0.595462477317855" sigma-noise="0.3000860077708409" total="0.9680944337345354">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169757e-05 4.7307244167868816e-24 0.00024551748764858487 0.0005240159308692567 0.06983568564521395</stand>
        <channel-parameters>0.1110034608972144 0.5583727690398096 0.17456651952610164 9.164125898342852e-05 3.172427924986146e-05 0.00038988844253327746 0.00011489198556019766</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="3.045462304847269" sigma-channel="1.7221431360382937" sigma-noise="0.2990159518136188" total="3.5114139845208303">
        <stand>2.5459939940672213e-06 4.965617034946639e-09 0.0006885816276303671 1.1950194348968606e-08 9.903824130147969e-21 2.1541010434618353 2.1528327538175565 6.88581627630367e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004982888369768711 4.1935261258566245e-05 0.10650489030023018 0.10061569225920192 1.7135444806552913 0.00043045338397104785</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="2.1053744019768263" sigma-channel="1.668034424470285" sigma-noise="0.34422809656423803" total="2.7080312398828474">
        <stand>2.7249562998547034e-06 1.653711683645174e-05 2.0949248982314566 3.979802686680846e-05 5.046106044572674e-24 0.0016213341006395203 0.001144284863370436 0.20949248982314567</stand>
        <channel-parameters>0.09188934965130244 1.6592847213232316 0.14376408249414843 1.6917263935519603e-05 9.483357585579162e-05 0.0008475912749134922 0.0007504104922507142</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="3.0458298811604108" sigma-channel="1.805849635193877" sigma-noise="0.3302689828720116" total="3.556297255706673">
        <stand>1.9232941231933906e-06 3.2467347885108276e-09 0.00035483118928787097 7.81355296816957e-09 9.79617386786375e-21 2.1528911854399335 2.154562387459866 3.548311892878711e-05</stand>
        <channel-parameters>0.1149206027812952 0.00031039214083852416 3.483618036575578e-05 0.12716185947983638 0.13400734561981545 1.792695711652956 0.00020165332970389823</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="2.1055205943799" sigma-channel="1.6881580836026018" sigma-noise="0.3000860077708409" total="2.7153538076373285">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 2.0950706480299317 3.980079451169756e-05 6.307632555715842e-24 0.0007279429058798646 0.001486996448615106 0.20950706480299322</stand>
        <channel-parameters>0.11100346089721434 1.6754346085813536 0.1745665195261017 9.164125898342849e-05 3.172427924986146e-05 0.0011063837857778994 0.00034064704160994923</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="3.045090655923907" sigma-channel="1.721931939848772" sigma-noise="0.2990159518136188" total="3.5109880728514944">
        <stand>2.5459939940672213e-06 4.965617034946542e-09 0.0005725456098137872 1.1950194348966953e-08 7.535518359895193e-21 2.153842141751631 2.1525660965732953 5.725456098137869e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004603713358167918 4.1935261258566245e-05 0.10650489030023018 0.10061569225920192 1.7133322351623148 0.00043040164771772246</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="2.1053745093821656" sigma-channel="1.6678812421886238" sigma-noise="0.34422809656423803" total="2.7079369721736697">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 2.094924986333759 3.979802686680846e-05 7.35890464833515e-24 0.001649544357395353 0.0011386595924343288 0.20949249863337588</stand>
        <channel-parameters>0.09188934965130244 1.6591307273760054 0.14376408249414843 1.6917263935519603e-05 9.483357585579162e-05 0.0008434245409846475 0.0007634671920699023</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="3.045451116986917" sigma-channel="1.8056262839966604" sigma-noise="0.3302689828720116" total="3.555859443856543">
        <stand>1.9232941231933906e-06 3.2467347885107544e-09 0.0004708018598469408 7.813552968170215e-09 1.0119124654716402e-20 2.1526259231297433 2.1542919758361556 4.708018598469409e-05</stand>
        <channel-parameters>0.1149206027812952 0.00033673924041902514 3.483618036575578e-05 0.12716185947983638 0.13400734561981545 1.7924707166558156 0.00020162848356747643</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="2.105520586808329" sigma-channel="1.6880011463917066" sigma-noise="0.3000860077708409" total="2.7152562353769203">
        <stand>1.4252331590527973e-06 1.6538266864995762e-05 2.0950706086991677 3.980079451169756e-05 5.99225092793005e-24 0.0007322476844128093 0.0015295221206114377 0.20950706086991674</stand>
        <channel-parameters>0.11100346089721434 1.6752764578503914 0.1745665195261017 9.164125898342849e-05 3.172427924986146e-05 0.0011380245566888654 0.00034266149914527114</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="6.090738784384465" sigma-channel="3.4312905637537043" sigma-noise="0.2990159518136188" total="6.997161168070188">
        <stand>2.5459939940672213e-06 4.965617034946457e-09 0.001319105463259362 1.1950194348968029e-08 9.257922556442665e-21 4.308072636068568 4.305532179012982 0.00013191054632593615</stand>
        <channel-parameters>0.08986127804837771 0.0009776189233737023 4.1935261258566245e-05 0.10650489030023014 0.10061569225920201 3.426982838564094 0.0008608808998154327</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="4.210748856948693" sigma-channel="3.322876618827271" sigma-noise="0.34422809656423803" total="5.374979808586068">
        <stand>2.7249562998547042e-06 1.6537116836451735e-05 4.189849840544271 3.979802686680847e-05 6.938395811287426e-24 0.003256773329656957 0.0022857570912728185 0.4189849840544271</stand>
        <channel-parameters>0.09188934965130242 3.31849244567285 0.14376408249414843 1.691726393551961e-05 9.483357585579169e-05 0.001693099182862562 0.001507349334411022</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="6.091470379400499" sigma-channel="3.591874217415002" sigma-noise="0.3302689828720116" total="7.079311363253604">
        <stand>1.9232941231933906e-06 3.2467347885108516e-09 0.0007676874745439706 7.813552968170286e-09 8.396720458168929e-21 4.305649739724772 4.308989569107874 7.676874745439705e-05</stand>
        <channel-parameters>0.11492060278129515 0.0006339578314672989 3.483618036575578e-05 0.12716185947983633 0.13400734561981545 3.585278925807341 0.00040329423633958544</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="4.2110411841353494" sigma-channel="3.357170721601748" sigma-noise="0.3000860077708409" total="5.3938404426274875">
        <stand>1.4252331590527977e-06 1.653826686499576e-05 4.190141276380998 3.980079451169756e-05 6.5178869742397045e-24 0.0014580382010262016 0.002995255733228377 0.41901412763809975</stand>
        <channel-parameters>0.11100346089721443 3.350790141797226 0.17456651952610155 9.164125898342855e-05 3.172427924986146e-05 0.002228587957011281 0.0006823013119875594</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="6.090367135477693" sigma-channel="3.431078574128013" sigma-noise="0.2990159518136188" total="6.996733706965421">
        <stand>2.5459939940672213e-06 4.965617034946481e-09 0.0012031490116289464 1.1950194348967886e-08 6.889616786189891e-21 4.307813734358363 4.305265521768723 0.00012031490116289459</stand>
        <channel-parameters>0.08986127804837771 0.000939701422213623 4.1935261258566245e-05 0.10650489030023014 0.10061569225920201 3.426770593071119 0.0008608291635621073</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="4.210748964293319" sigma-channel="3.3227228318959243" sigma-noise="0.34422809656423803" total="5.374884821125376">
        <stand>2.7249562998547042e-06 1.653711683645174e-05 4.1898499285861615 3.979802686680847e-05 4.7307244167868816e-24 0.0032849835864127894 0.0022801318203367117 0.41898499285861596</stand>
        <channel-parameters>0.09188934965130242 3.3183384517256256 0.14376408249414843 1.691726393551961e-05 9.483357585579169e-05 0.0016889324489337174 0.0015204060342302102</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="6.091091615216067" sigma-channel="3.5916496403171183" sigma-noise="0.3302689828720116" total="7.078871506447399">
        <stand>1.9232941231933906e-06 3.2467347885107304e-09 0.0008835786237256534 7.813552968168708e-09 7.535518359895193e-21 4.305384477414582 4.308719157484165 8.835786237256533e-05</stand>
        <channel-parameters>0.11492060278129515 0.0006603049310477996 3.483618036575578e-05 0.12716185947983633 0.13400734561981545 3.5850539308102003 0.0004032693902031637</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="4.211041176590881" sigma-channel="3.357012893027642" sigma-noise="0.3000860077708409" total="5.393742204347328">
        <stand>1.4252331590527977e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 6.307632555715842e-24 0.0014623429795591466 0.00303778140522471 0.4190141237077201</stand>
        <channel-parameters>0.11100346089721443 3.350631991066264 0.17456651952610155 9.164125898342855e-05 3.172427924986146e-05 0.0022602287279222485 0.0006843157695228813</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="0.25395884720496437" sigma-channel="0.20928062606505424" sigma-noise="0.2990159518136188" total="0.4446391975060902">
        <stand>3.913922918087805e-07 4.8823001401258855e-09 3.050329767605219e-05 1.1749684910019508e-08 6.421450280943426e-21 0.25395883656926366 6.679933710275757e-05 3.050329767606217e-06</stand>
        <channel-parameters>0.08986127804837767 2.842748204154248e-05 4.123163958838702e-05 0.10644088563215667 0.10067619445511398 5.316884704624053e-05 0.1194067316129007</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="0.17965324841327276" sigma-channel="0.23392483238950101" sigma-noise="0.34422809656423803" total="0.4533090549924363">
        <stand>1.1344877916510587e-06 1.0657178508693195e-08 0.00011231593975381787 2.5647437870092475e-08 4.3598356225107904e-21 1.7144619142905043e-05 0.17965321213158497 1.1231593975381785e-05</stand>
        <channel-parameters>0.09188934965130244 7.683638074706339e-05 9.264731606064881e-05 2.0288302606171422e-08 0.14715657666083592 0.13307219206273763 0.08314982734103075</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="0.17537274065411024" sigma-channel="0.2520635265599532" sigma-noise="0.3302689828720116" total="0.4509647665102975">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.17450236351810336 3.978098699617897e-05 2.1163421314542424e-23 0.00010014536756863215 2.5566482738263113e-05 0.01745023635181033</stand>
        <channel-parameters>0.11492060278129518 0.13737697045319092 0.1773607530109728 7.422026371329441e-05 2.5614610148252634e-05 2.127249794839713e-05 3.378509762360363e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="0.17967230655222757" sigma-channel="0.26101129273720947" sigma-noise="0.3000860077708409" total="0.4364179702280694">
        <stand>1.8975497419608995e-06 2.9864231083505097e-09 3.1390256336894246e-05 7.187090003489863e-09 1.6685790654053643e-21 0.00011533924393636206 0.1796722667521452 3.1390256336894243e-06</stand>
        <channel-parameters>0.1110034608972144 6.0111636687229605e-06 3.152261915427815e-05 1.873596670682713e-08 0.1756832701145084 0.13368322626033985 0.08407918407001438</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="0.25358724912421865" sigma-channel="0.20918097760847432" sigma-noise="0.2990159518136188" total="0.44438014554053823">
        <stand>3.913922918087805e-07 4.8823001401258855e-09 0.00013358518218323345 1.1749684910017978e-08 7.357783291436355e-21 0.25358721026864917 4.10237515300552e-05 1.3358518218322344e-05</stand>
        <channel-parameters>0.08986127804837767 5.0120438304545945e-05 4.123163958838702e-05 0.10644088563215667 0.10067619445511398 3.265280263199556e-05 0.11923199469234529</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="0.179432718489451" sigma-channel="0.23379567600305018" sigma-noise="0.34422809656423803" total="0.45315505188232885">
        <stand>1.1344877916510587e-06 1.0657178508692677e-08 0.00011233476039137728 2.5647437870095535e-08 8.952913479970716e-21 4.106995021890122e-05 0.17943267827014273 1.123347603913773e-05</stand>
        <channel-parameters>0.09188934965130244 0.00010137357241740416 9.264731606064881e-05 2.0288302606171422e-08 0.14715657666083592 0.13290883887791016 0.08304775235878671</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="0.1753726786118511" sigma-channel="0.25195820532659197" sigma-noise="0.3302689828720116" total="0.45090588228831724">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.1745022999417293 3.978098699617897e-05 2.593356843480253e-23 9.650425306013694e-05 4.4932907449269085e-05 0.01745022999417293</stand>
        <channel-parameters>0.11492060278129518 0.13718362495796965 0.1773607530109728 7.422026371329441e-05 2.5614610148252634e-05 3.7386260414287625e-05 3.255863023064722e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="0.1794386594727452" sigma-channel="0.2608870789121445" sigma-noise="0.3000860077708409" total="0.4362475358286033">
        <stand>1.8975497419608995e-06 2.9864231083510276e-09 3.130497278519953e-05 7.18709000348374e-09 3.965117994135328e-21 0.00014845337307163535 0.17943859529535372 3.1304972785199554e-06</stand>
        <channel-parameters>0.1110034608972144 4.4410488933911434e-05 3.152261915427815e-05 1.873596670682713e-08 0.1756832701145084 0.1335093655149198 0.08396984320493253</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="1.0152779402101606" sigma-channel="0.5073634162309621" sigma-noise="0.2990159518136188" total="1.1737195028821594">
        <stand>3.913922918087805e-07 4.882300140125529e-09 0.00012412148160652765 1.1749684910017495e-08 1.872666020985859e-21 1.015277906826133 0.0002285339700519767 1.2412148160648773e-05</stand>
        <channel-parameters>0.0898612780483777 0.00014624936256063238 4.123163958838701e-05 0.10644088563215667 0.10067619445511398 0.00018190132156359465 0.4773648210707698</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="0.718282197255131" sigma-channel="0.6509146266091541" sigma-noise="0.34422809656423803" total="1.0286457837815852">
        <stand>1.1344877916510585e-06 1.0657178508693342e-08 0.0004492919901955612 2.5647437870089745e-08 3.660108917663379e-21 0.00010446647318561444 0.7182820477341764 4.492919901955612e-05</stand>
        <channel-parameters>0.09188934965130244 0.0003441513104937646 9.264731606064881e-05 2.028830260617143e-08 0.14715657666083592 0.5320437384737092 0.33244619689075694</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="0.7014908486318319" sigma-channel="0.5884758951633209" sigma-noise="0.3302689828720116" total="0.9733811642670063">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.6980093587070959 3.9780986996178975e-05 7.119740247264256e-23 0.0003951197985118297 0.00013131556801956136 0.06980093587070958</stand>
        <channel-parameters>0.11492060278129518 0.5492178635699317 0.1773607530109728 7.422026371329441e-05 2.5614610148252634e-05 0.00010926063549242428 0.00013330068940497954</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="0.7183387526601465" sigma-channel="0.6647145872202062" sigma-noise="0.3000860077708409" total="1.0236736091628549">
        <stand>1.8975497419609e-06 2.986423108350271e-09 0.00012543309900522892 7.1870900034850036e-09 6.674316261621457e-21 0.0005110281694483581 0.7183385598233938 1.2543309900522888e-05</stand>
        <channel-parameters>0.1110034608972144 8.164364257267453e-05 3.152261915427815e-05 1.8735966706827126e-08 0.17568327011450838 0.5344721139232295 0.3361527249824348</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="1.0149063421097613" sigma-channel="0.5071990141135692" sigma-noise="0.2990159518136188" total="1.1733270058305982">
        <stand>3.913922918087805e-07 4.882300140126047e-09 0.0002882060564221973 1.1749684910019025e-08 1.1906567551393922e-20 1.0149062805255182 0.0002027583844792743 2.8820605642215736e-05</stand>
        <channel-parameters>0.0898612780483777 0.00016794231882371992 4.123163958838701e-05 0.10644088563215667 0.10067619445511398 0.0001613852771493497 0.4771900841502143</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="0.7180616673308448" sigma-channel="0.6507289871911371" sigma-noise="0.34422809656423803" total="1.0283743264614273">
        <stand>1.1344877916510585e-06 1.0657178508692824e-08 0.0004493108103852195 2.5647437870092805e-08 1.0549725703853269e-20 0.0001283918042616106 0.7180615138727344 4.4931081038521956e-05</stand>
        <channel-parameters>0.09188934965130244 0.00036868850216410543 9.264731606064881e-05 2.028830260617143e-08 0.14715657666083592 0.531880385288882 0.33234412190851287</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="0.7014907865910914" sigma-channel="0.5882954550449111" sigma-noise="0.3302689828720116" total="0.9732720416954348">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.6980092951322349 3.978098699617897e-05 6.785085297780444e-23 0.0003914786840032445 0.00015068199273056735 0.06980092951322348</stand>
        <channel-parameters>0.11492060278129518 0.5490245180747103 0.1773607530109728 7.422026371329441e-05 2.5614610148252634e-05 0.0001253743979583148 0.00013207422201202363</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="0.7181051055797112" sigma-channel="0.6645195064790633" sigma-noise="0.3000860077708409" total="1.023382982666151">
        <stand>1.8975497419609e-06 2.986423108350788e-09 0.00012534781748314643 7.187090003488064e-09 8.97085519035142e-21 0.0005441422985836314 0.7181048883666022 1.2534781748314644e-05</stand>
        <channel-parameters>0.1110034608972144 0.00012004296783786301 3.152261915427815e-05 1.8735966706827126e-08 0.17568327011450838 0.5342982531778093 0.33604338411735285</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="3.045462213378792" sigma-channel="1.4421979751852432" sigma-noise="0.2990159518136188" total="3.3829256025200247">
        <stand>3.913922918087807e-07 4.88230014012673e-09 0.0005364656819107535 1.174968491001644e-08 3.848496876660759e-21 3.0454620941777844 0.0006598263245832277 5.364656819108001e-05</stand>
        <channel-parameters>0.08986127804837768 0.00046044104394501686 4.123163958838703e-05 0.10644088563215669 0.10067619445511403 0.000525187920276539 1.4319197262917538</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="2.1546260615722406" sigma-channel="1.889892568894943" sigma-noise="0.34422809656423803" total="2.886624390119863">
        <stand>1.1344877916510583e-06 1.0657178508693056e-08 0.0013478947926874735 2.56474378700916e-08 1.3133331998674478e-20 0.0003373247506328394 2.1546256093410876 0.00013478947926874737</stand>
        <channel-parameters>0.09188934965130244 0.0010569911231516347 9.264731606064876e-05 2.028830260617143e-08 0.1471565766608359 1.5959678622363005 0.9972365156900266</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="2.1044724801290733" sigma-channel="1.6609603019295553" sigma-noise="0.3302689828720116" total="2.7012351147676585">
        <stand>1.971487912602127e-06 1.6530036326344513e-05 2.09402801253997 3.978098699617897e-05 8.042231508537699e-23 0.0011817182810267817 0.00041331312876969 0.20940280125399705</stand>
        <channel-parameters>0.1149206027812952 1.6474602452145735 0.1773607530109728 7.422026371329441e-05 2.5614610148252624e-05 0.00034389566894316327 0.00039867560082207</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="2.154782610379139" sigma-channel="1.90534518792654" sigma-noise="0.3000860077708409" total="2.8919681871014764">
        <stand>1.8975497419609004e-06 2.9864231083506677e-09 0.0003762140068335325 7.187090003490109e-09 1.3133331998674478e-20 0.0015661986374803476 2.1547820080133895 3.762140068335323e-05</stand>
        <channel-parameters>0.11100346089721434 0.00028333025298321206 3.152261915427815e-05 1.8735966706827123e-08 0.17568327011450838 1.6032424810242678 1.0083488340822222</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="3.045090615270439" sigma-channel="1.4420244834929428" sigma-noise="0.2990159518136188" total="3.382517110916099">
        <stand>3.913922918087807e-07 4.882300140126669e-09 0.0007005169321754216 1.174968491001558e-08 1.3523564199454765e-21 3.045090467877169 0.0006340507390105255 7.005169321754683e-05</stand>
        <channel-parameters>0.08986127804837768 0.00048213400020810426 4.123163958838703e-05 0.10644088563215669 0.10067619445511403 0.0005046718758622942 1.4317449893711987</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="2.1544055316479236" sigma-channel="1.8897007733700943" sigma-noise="0.34422809656423803" total="2.8863342131733365">
        <stand>1.1344877916510583e-06 1.0657178508693337e-08 0.0013479136090548689 2.5647437870091184e-08 1.3779233572379782e-20 0.00036125008170883536 2.154405075479645 0.00013479136090548686</stand>
        <channel-parameters>0.09188934965130244 0.0010815283148219758 9.264731606064876e-05 2.028830260617143e-08 0.1471565766608359 1.595804509051473 0.9971344407077827</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="2.104472418101308" sigma-channel="1.6607685312230005" sigma-noise="0.3302689828720116" total="2.7011171529382216">
        <stand>1.971487912602127e-06 1.653003632634451e-05 2.0940279489780207 3.978098699617897e-05 7.11448388680116e-23 0.0011780771665185488 0.00043267955348069606 0.20940279489780206</stand>
        <channel-parameters>0.1149206027812952 1.6472668997193525 0.1773607530109728 7.422026371329441e-05 2.5614610148252624e-05 0.00036000943140905383 0.00039744913342899964</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="2.15454896329865" sigma-channel="1.9051410344744477" sigma-noise="0.3000860077708409" total="2.891659594168978">
        <stand>1.8975497419609004e-06 2.986423108350743e-09 0.00037612874263159374 7.187090003489361e-09 1.3563933047811348e-20 0.001599312766615621 2.1545483365565974 3.761287426315937e-05</stand>
        <channel-parameters>0.11100346089721434 0.0003217295782484006 3.152261915427815e-05 1.8735966706827123e-08 0.17568327011450838 1.6030686202788478 1.0082394932171403</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="6.090738625998383" sigma-channel="2.8689054286504456" sigma-noise="0.2990159518136188" total="6.739222945429812">
        <stand>3.913922918087805e-07 4.882300140126415e-09 0.0011550132341291086 1.1749684910015795e-08 9.823086433434804e-22 6.09073837520526 0.0013067648563801042 0.00011550132341292023</stand>
        <channel-parameters>0.08986127804837771 0.0009317285660215297 4.123163958838703e-05 0.10644088563215669 0.10067619445511403 0.0010401178183459554 2.86375208412323</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="4.3091418581319125" sigma-channel="3.7677253871317484" sigma-noise="0.34422809656423803" total="5.734365800051989">
        <stand>1.1344877916510585e-06 1.0657178508693122e-08 0.0026957990000098598 2.5647437870092428e-08 1.2487430424969176e-20 0.0006866121668036768 4.309140951751454 0.00026957990000098594</stand>
        <channel-parameters>0.09188934965130242 0.00212625084213844 9.264731606064883e-05 2.028830260617143e-08 0.1471565766608359 3.1918540478801876 1.9944219938889312</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="4.208944928525015" sigma-channel="3.3015948716301735" sigma-noise="0.3302689828720116" total="5.359554431926074">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 4.188055993277174 3.9780986996178975e-05 3.7025803102051995e-22 0.00236161600479983 0.0008363094698948831 0.4188055993277174</stand>
        <channel-parameters>0.11492060278129515 3.2948238176815368 0.1773607530109728 7.422026371329441e-05 2.5614610148252624e-05 0.0006958482191192719 0.000796737967947488</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="4.309448397120364" sigma-channel="3.7935503215050184" sigma-noise="0.3000860077708409" total="5.749123510700908">
        <stand>1.8975497419608993e-06 2.986423108350235e-09 0.0007523853523331579 7.1870900034891486e-09 1.4640435670653516e-20 0.003148954339528332 4.309447180298383 7.523853523331577e-05</stand>
        <channel-parameters>0.11100346089721443 0.0005858601685990183 3.152261915427815e-05 1.873596670682713e-08 0.1756832701145084 3.2063980316758256 2.016642997731904</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="6.090367027866854" sigma-channel="2.8687310053871102" sigma-noise="0.2990159518136188" total="6.738812852041232">
        <stand>3.913922918087805e-07 4.882300140126366e-09 0.0013189519940432408 1.1749684910015653e-08 2.8258193849606973e-22 6.090366748904648 0.0012809892708074018 0.00013189519940433341</stand>
        <channel-parameters>0.08986127804837771 0.0009534215222846958 4.123163958838703e-05 0.10644088563215669 0.10067619445511403 0.0010196017739317106 2.8635773472026744</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="4.308921328207585" sigma-channel="3.767532982557617" sigma-noise="0.34422809656423803" total="5.734073662746752">
        <stand>1.1344877916510585e-06 1.0657178508693148e-08 0.002695817803474825 2.564743787009341e-08 1.420983462151665e-20 0.0007105374978796728 4.308920417890011 0.00026958178034748256</stand>
        <channel-parameters>0.09188934965130242 0.0021507880338087807 9.264731606064883e-05 2.028830260617143e-08 0.1471565766608359 3.19169069469536 1.9943199189066878</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="4.208944866541053" sigma-channel="3.3014019258193983" sigma-noise="0.3302689828720116" total="5.359435526847359">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 4.188055929758809 3.9780986996178975e-05 3.0818041395134986e-22 0.002357974890290875 0.0008556758946058891 0.41880559297588094</stand>
        <channel-parameters>0.11492060278129515 3.2946304721863164 0.1773607530109728 7.422026371329441e-05 2.5614610148252624e-05 0.0007119619815851623 0.0007955115005546516</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="4.309214750039881" sigma-channel="3.793345251088797" sigma-noise="0.3000860077708409" total="5.748813057317053">
        <stand>1.8975497419608993e-06 2.9864231083503865e-09 0.0007523001465970944 7.187090003491086e-09 1.2056829375832309e-20 0.0031820684686636055 4.309213508841592 7.523001465970945e-05</stand>
        <channel-parameters>0.11100346089721443 0.000624259493864207 3.152261915427815e-05 1.873596670682713e-08 0.1756832701145084 3.206224170930406 2.016533656866822</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="0.17535172404712632" sigma-channel="0.21273994445769193" sigma-noise="0.2990159518136188" total="0.40671494997499874">
        <stand>1.4734197082680377e-06 1.65280609507931e-05 0.17448145406496743 3.977623308108939e-05 5.707531402845654e-23 7.222118825000041e-05 6.679933710274202e-05 0.017448145406496737</stand>
        <channel-parameters>0.08986127804837767 0.13304215956423274 0.1395815563687382 5.557909527639507e-07 5.9967735883304e-05 5.3168847046228165e-05 3.394371003987091e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="0.1796532807029879" sigma-channel="0.2341881127705683" sigma-noise="0.34422809656423803" total="0.4534449866242049">
        <stand>1.6787183763538769e-06 1.895737257003791e-09 2.013888435040508e-05 4.562258526248211e-09 6.656374551240753e-21 0.00015564607851553062 0.17965321213158497 2.0138884350405068e-06</stand>
        <channel-parameters>0.09188934965130244 1.4156872382618902e-06 1.6480437920249462e-05 0.1475747683056383 9.359543937163871e-09 0.13307219206273763 0.08314985730142332</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="0.25399278862938585" sigma-channel="0.23383223917696452" sigma-noise="0.3302689828720116" total="0.4777734335451879">
        <stand>2.455347294450283e-07 6.403826679275467e-09 0.0001496571702360841 1.541137241471583e-08 4.3436066095809795e-21 0.2539927428112563 2.5566482738247554e-05 1.4965717023608053e-05</stand>
        <channel-parameters>0.11492060278129518 5.993436455055795e-05 6.871052788782098e-05 0.12711193840102541 0.13405995979770416 2.127249794838419e-05 0.08568106362601316</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="0.179672292708675" sigma-channel="0.26151437996736004" sigma-noise="0.3000860077708409" total="0.43671903525807726">
        <stand>2.332314664032782e-06 8.590315064892629e-09 9.052094256607836e-05 2.0673349116895997e-08 6.261656922865291e-21 3.2340626343496415e-05 0.1796722667521452 9.052094256607838e-06</stand>
        <channel-parameters>0.1110034608972144 7.518462356654035e-05 9.067343118551304e-05 0.17642980978194814 2.1784471040702774e-09 0.13368322626033985 0.08407916484532285</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="0.17535176717948556" sigma-channel="0.21262999484548173" sigma-noise="0.2990159518136188" total="0.4066574681472879">
        <stand>1.4734197082680377e-06 1.65280609507931e-05 0.17448150253582018 3.977623308108938e-05 2.590509648229409e-23 7.77051789731644e-05 4.1023751530039674e-05 0.017448150253582005</stand>
        <channel-parameters>0.08986127804837767 0.132866280674567 0.1395815563687382 5.557909527639507e-07 5.9967735883304e-05 3.26528026319832e-05 3.652733113744059e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="0.17943276150145424" sigma-channel="0.2340590967203772" sigma-noise="0.34422809656423803" total="0.4532910313714965">
        <stand>1.6787183763538769e-06 1.895737257003791e-09 2.0244687458603127e-05 4.562258526248211e-09 8.952913479970716e-21 0.00017161607514166059 0.17943267827014273 2.0244687458603105e-06</stand>
        <channel-parameters>0.09188934965130244 3.0284940419154184e-05 1.6480437920249462e-05 0.1475747683056383 9.359543937163871e-09 0.13290883887791016 0.08304778923667942</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="0.2536139685364271" sigma-channel="0.2337854492257645" sigma-noise="0.3302689828720116" total="0.4775492459985687">
        <stand>2.455347294450283e-07 6.403826679274691e-09 1.4450920899584535e-05 1.541137241471583e-08 2.494712478789475e-22 0.25361396414009163 4.4932907449253526e-05 1.4450920899588099e-06</stand>
        <channel-parameters>0.11492060278129518 4.643191506673037e-05 6.871052788782098e-05 0.12711193840102541 0.13405995979770416 3.73862604142747e-05 0.08555328951160378</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="0.17943862817687076" sigma-channel="0.2613903995833605" sigma-noise="0.3000860077708409" total="0.43654870786223543">
        <stand>2.332314664032782e-06 8.590315064892629e-09 9.049129373857678e-05 2.0673349116899058e-08 3.965117994135328e-21 5.936687929446601e-05 0.17943859529535372 9.049129373857678e-06</stand>
        <channel-parameters>0.1110034608972144 6.985104828385313e-05 9.067343118551304e-05 0.17642980978194814 2.1784471040702774e-09 0.1335093655149198 0.08396982257012665</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="0.7014069391693791" sigma-channel="0.5572080884321851" sigma-noise="0.2990159518136188" total="0.9443850314189712">
        <stand>1.4734197082680373e-06 1.65280609507931e-05 0.6979258889667255 3.977623308108939e-05 9.913495833400065e-23 0.000297110739084747 0.00022853397005191458 0.06979258889667253</stand>
        <channel-parameters>0.0898612780483777 0.5319048199224323 0.13958155636873823 5.557909527639508e-07 5.9967735883304e-05 0.00018190132156354518 0.00013965027180583867</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="0.7182823432975607" sigma-channel="0.651009268402687" sigma-noise="0.34422809656423803" total="1.0287057765481222">
        <stand>1.6787183763538773e-06 1.8957372570038105e-09 8.071424332288974e-05 4.5622585262452235e-09 3.660108917663379e-21 0.0006465393090013174 0.7182820477341764 8.07142433228897e-06</stand>
        <channel-parameters>0.09188934965130244 4.8966628724385995e-05 1.648043792024947e-05 0.1475747683056383 9.359543937163871e-09 0.5320437384737092 0.3324463271085774</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="1.0154028735145444" sigma-channel="0.4057892371365271" sigma-noise="0.3302689828720116" total="1.1422720786068228">
        <stand>2.4553472944502826e-07 6.403826679274721e-09 0.000352464591485667 1.5411372414720302e-08 3.595192865944137e-21 1.0154028032382783 0.00013131556801949918 3.5246459148565266e-05</stand>
        <channel-parameters>0.11492060278129518 0.00021948378397645702 6.871052788782099e-05 0.12711193840102541 0.13405995979770416 0.00010926063549237252 0.3425325933324385</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="0.718338672065214" sigma-channel="0.6649123114977837" sigma-noise="0.3000860077708409" total="1.0238019543962504">
        <stand>2.332314664032782e-06 8.590315064891304e-09 0.00036203929667026386 2.0673349116900266e-08 4.377777332891493e-21 0.00016990188480044008 0.7183385598233938 3.620392966702638e-05</stand>
        <channel-parameters>0.1110034608972144 0.00029273813134213055 9.067343118551305e-05 0.1764298097819482 2.1784471040702782e-09 0.5344721139232295 0.33615264596849714</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="0.7014069823005804" sigma-channel="0.5570401931411777" sigma-noise="0.2990159518136188" total="0.9442860112454127">
        <stand>1.4734197082680373e-06 1.65280609507931e-05 0.6979259374364246 3.977623308108939e-05 1.2962184901996055e-22 0.000302594729807914 0.0002027583844792122 0.06979259374364245</stand>
        <channel-parameters>0.0898612780483777 0.5317289410327665 0.13958155636873823 5.557909527639508e-07 5.9967735883304e-05 0.00016138527714930028 0.00014223389290340637</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="0.7180618240958083" sigma-channel="0.6508236488667848" sigma-noise="0.34422809656423803" total="1.0284343380169265">
        <stand>1.6787183763538773e-06 1.8957372570027757e-09 8.082004391314287e-05 4.5622585262452235e-09 8.253186775123305e-21 0.0006625093056274473 0.7180615138727344 8.082004391314288e-06</stand>
        <channel-parameters>0.09188934965130244 7.783588190527829e-05 1.648043792024947e-05 0.1475747683056383 9.359543937163871e-09 0.531880385288882 0.3323442590438336</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="1.0150240534036534" sigma-channel="0.4056813845132188" sigma-noise="0.3302689828720116" total="1.1418970250315297">
        <stand>2.4553472944502826e-07 6.40382667927498e-09 0.00018836040586033136 1.541137241471571e-08 1.0184040706435644e-20 1.0150240245671134 0.00015068199273050517 1.88360405860317e-05</stand>
        <channel-parameters>0.11492060278129518 0.00020598133449269482 6.871052788782099e-05 0.12711193840102541 0.13405995979770416 0.00012537439795826306 0.3424048192180292</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="0.7181050075327684" sigma-channel="0.6647172799317543" sigma-noise="0.3000860077708409" total="1.0235113463676642">
        <stand>2.332314664032782e-06 8.590315064891822e-09 0.00036200964854835694 2.0673349116900266e-08 8.97085519035142e-21 0.00019692813775140967 0.7181048883666022 3.6200964854835696e-05</stand>
        <channel-parameters>0.1110034608972144 0.0002874045560594434 9.067343118551305e-05 0.1764298097819482 2.1784471040702782e-09 0.5342982531778093 0.3360433036933009</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="2.1042208567832636" sigma-channel="1.604151451811793" sigma-noise="0.2990159518136188" total="2.6627913613181526">
        <stand>1.4734197082680381e-06 1.65280609507931e-05 2.093777715374797 3.977623308108938e-05 4.768570212121176e-22 0.0008968162079773561 0.0006598263245830414 0.20937777153747972</stand>
        <channel-parameters>0.08986127804837768 1.5955385808776312 0.1395815563687382 5.557909527639506e-07 5.9967735883304e-05 0.0005251879202763907 0.0004215344365150506</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="2.1546265105643245" sigma-channel="1.889925097575988" sigma-noise="0.34422809656423803" total="2.8866460221056625">
        <stand>1.6787183763538773e-06 1.8957372570036413e-09 0.0002422485413026414 4.562258526246886e-09 1.5071036719790386e-20 0.001955587923630082 2.1546256093410876 2.422485413026415e-05</stand>
        <channel-parameters>0.09188934965130244 0.00017576913935405026 1.6480437920249473e-05 0.14757476830563834 9.359543937163871e-09 1.5959678622363005 0.9972369132609883</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="3.045829791384822" sigma-channel="1.0502530240766355" sigma-noise="0.3302689828720116" total="3.238701612331204">
        <stand>2.455347294450282e-07 6.403826679274206e-09 0.0008932729245647481 1.5411372414719323e-08 2.388122249198649e-21 3.0458296310436705 0.0004133131287695036 8.932729245647055e-05</stand>
        <channel-parameters>0.1149206027812952 0.000644948902445673 6.871052788782095e-05 0.12711193840102544 0.13405995979770421 0.00034389566894300807 1.027470005882906</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="2.154782351312618" sigma-channel="1.9054142225573647" sigma-noise="0.3000860077708409" total="2.892013477339285">
        <stand>2.3323146640327822e-06 8.590315064891622e-09 0.0010860882388782102 2.0673349116898453e-08 1.270273094953761e-20 0.0005367319073522897 2.1547820080133895 0.00010860882388782107</stand>
        <channel-parameters>0.11100346089721434 0.0008728808187437046 9.067343118551308e-05 0.17642980978194822 2.178447104070277e-09 1.6032424810242678 1.008348595630295</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="2.1042208999045724" sigma-channel="1.6039765114338231" sigma-noise="0.2990159518136188" total="2.6626860093269786">
        <stand>1.4734197082680381e-06 1.6528060950793103e-05 2.0937777638346526 3.977623308108939e-05 4.366458636694291e-22 0.0009023001987005015 0.0006340507390103391 0.20937777638346525</stand>
        <channel-parameters>0.08986127804837768 1.595362701987966 0.1395815563687382 5.557909527639506e-07 5.9967735883304e-05 0.0005046718758621458 0.0004241180576126201</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="2.154405991362556" sigma-channel="1.8897332980031414" sigma-noise="0.34422809656423803" total="2.886355850491229">
        <stand>1.6787183763538773e-06 1.89573725700322e-09 0.00024235432040545633 4.562258526247141e-09 1.3779233572379782e-20 0.001971557920256212 2.154405075479645 2.423543204054564e-05</stand>
        <channel-parameters>0.09188934965130244 0.00020463839253494266 1.6480437920249473e-05 0.14757476830563834 9.359543937163871e-09 1.595804509051473 0.9971348451962446</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="3.045450971281772" sigma-channel="1.0501280192796834" sigma-noise="0.3302689828720116" total="3.238304815239707">
        <stand>2.455347294450282e-07 6.403826679274049e-09 0.0007292020674732467 1.5411372414718102e-08 1.674939261565711e-21 3.0454508523725052 0.0004326795534805095 7.29202067473204e-05</stand>
        <channel-parameters>0.1149206027812952 0.0006314464529617291 6.871052788782095e-05 0.12711193840102544 0.13405995979770421 0.0003600094314088986 1.027342231768497</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="2.154548686780137" sigma-channel="1.9052100672365555" sigma-noise="0.3000860077708409" total="2.891704870152792">
        <stand>2.3323146640327822e-06 8.590315064891883e-09 0.0010860585967776514 2.0673349116899266e-08 1.2272129900400742e-20 0.0005637581603032593 2.1545483365565974 0.00010860585967776521</stand>
        <channel-parameters>0.11100346089721434 0.0008675472434610171 9.067343118551308e-05 0.17642980978194822 2.178447104070277e-09 1.6030686202788478 1.0082392533550988</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="4.208441734419937" sigma-channel="3.1953046921160118" sigma-noise="0.2990159518136188" total="5.2924818796954884">
        <stand>1.473419708268037e-06 1.6528060950793103e-05 4.1875554549961365 3.9776233081089395e-05 5.544409016474225e-22 0.0017963744113159324 0.0013067648563797314 0.4187555454996137</stand>
        <channel-parameters>0.08986127804837771 3.190989222310429 0.13958155636873823 5.557909527639507e-07 5.9967735883303976e-05 0.0010401178183456587 0.0008443606835789061</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="4.309142761504029" sigma-channel="3.767741583123602" sigma-noise="0.34422809656423803" total="5.73437712037546">
        <stand>1.6787183763538777e-06 1.8957372570032637e-09 0.00048455000842318727 4.562258526246732e-09 1.2918031474106045e-20 0.003919160845573228 4.309140951751454 4.8455000842318744e-05</stand>
        <channel-parameters>0.09188934965130242 0.0003659729052985469 1.6480437920249462e-05 0.1475747683056383 9.359543937163868e-09 3.1918540478801876 1.9944227924896047</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="6.091470171007288" sigma-channel="2.066362573687672" sigma-noise="0.3302689828720116" total="6.4408804313739605">
        <stand>2.455347294450282e-07 6.403826679274281e-09 0.0017044541686862525 1.5411372414717384e-08 1.2720392320693615e-23 6.091469872751757 0.0008363094698945099 0.00017044541686861666</stand>
        <channel-parameters>0.11492060278129515 0.0012831465801493682 6.871052788782102e-05 0.12711193840102533 0.1340599597977042 0.0006958482191189614 2.054876124708608</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="4.309447870293256" sigma-channel="3.7935850701170257" sigma-noise="0.3000860077708409" total="5.749146044679133">
        <stand>2.3323146640327822e-06 8.590315064891765e-09 0.002172161646543311 2.067334911689659e-08 1.2918031474106045e-20 0.0010869769411800644 4.309447180298383 0.00021721616465433108</stand>
        <channel-parameters>0.11100346089721443 0.0017430948498460654 9.067343118551303e-05 0.1764298097819481 2.1784471040702782e-09 3.2063980316758256 2.016642520122992</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="4.2084417775078515" sigma-channel="3.195129044846494" sigma-noise="0.2990159518136188" total="5.292375869808769">
        <stand>1.473419708268037e-06 1.6528060950793103e-05 4.187555503422764 3.977623308108939e-05 4.921004665550976e-22 0.0018018584020397395 0.0012809892708070293 0.41875555034227624</stand>
        <channel-parameters>0.08986127804837771 3.1908133434207633 0.13958155636873823 5.557909527639507e-07 5.9967735883303976e-05 0.001019601773931414 0.0008469443046764856</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="4.308922242302252" sigma-channel="3.7675491720038887" sigma-noise="0.34422809656423803" total="5.734084986825579">
        <stand>1.6787183763538777e-06 1.895737257003436e-09 0.0004846557149930081 4.562258526246732e-09 1.5071036719790386e-20 0.00393513084219936 4.308920417890011 4.846557149930084e-05</stand>
        <channel-parameters>0.09188934965130242 0.0003948421584794389 1.6480437920249462e-05 0.1475747683056383 9.359543937163868e-09 3.19169069469536 1.994320724424861</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="6.0910913509343985" sigma-channel="2.0662355070333684" sigma-noise="0.3302689828720116" total="6.440481396370972">
        <stand>2.455347294450282e-07 6.403826679274353e-09 0.0015404958153897369 1.541137241471968e-08 1.2184243553457768e-22 6.091091094080593 0.0008556758946055163 0.00015404958153896522</stand>
        <channel-parameters>0.11492060278129515 0.0012696441306654358 6.871052788782102e-05 0.12711193840102533 0.1340599597977042 0.0007119619815848521 2.054748350594198</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="4.3092142057607825" sigma-channel="3.7933799922715457" sigma-noise="0.3000860077708409" total="5.748835573310167">
        <stand>2.3323146640327822e-06 8.590315064891813e-09 0.0021721320247684137 2.0673349116897453e-08 1.3779233572379782e-20 0.001114003194131034 4.309213508841592 0.00021721320247684135</stand>
        <channel-parameters>0.11100346089721443 0.0017377612745633783 9.067343118551303e-05 0.1764298097819481 2.1784471040702782e-09 3.206224170930406 2.016533177847796</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="0.1998036734767565" sigma-channel="0.21538820289189792" sigma-noise="0.2990159518136188" total="0.4191946150880425">
        <stand>2.341303326294783e-06 8.2699828469448e-06 0.08726268619041275 1.9902441446460353e-05 8.082740526506629e-21 0.1269487295416541 0.12694330769050682 0.008726268619041275</stand>
        <channel-parameters>0.08986127804837767 0.06657029036263307 0.06984104671177009 0.022089609449267363 0.1214541516498759 0.10104036361555123 0.059661012475297426</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="0.21839243600090752" sigma-channel="0.21475605534219647" sigma-noise="0.34422809656423803" total="0.46076935865223223">
        <stand>5.202319940617963e-07 1.16872309984464e-05 0.12343645449620644 2.812634982716651e-05 6.996916624443234e-22 0.17973960748041423 6.925072968631279e-05 0.012343645449620645</stand>
        <channel-parameters>0.09188934965130244 0.09779067237696912 0.10160199374568413 0.07379933632071575 0.07364535047476178 5.1295194179729244e-05 0.08318982912975562</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="0.19983512238367684" sigma-channel="0.2512331855234645" sigma-noise="0.3302689828720116" total="0.4605754994500682">
        <stand>2.222950908304831e-06 8.25952046164695e-06 0.08715197924132745 1.9877262795593178e-05 1.345628278552713e-21 0.12697186520458206 0.12704644408941246 0.008715197924132742</stand>
        <channel-parameters>0.11492060278129518 0.06864468932884606 0.08862138834217521 0.15351009247885247 0.027714715612654674 0.10570852662491736 0.042869314950624716</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="0.21836249796803853" sigma-channel="0.24471983760939553" sigma-noise="0.3000860077708409" total="0.444546500940286">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.12354083592903108 2.815015482539037e-05 8.042932356599445e-22 0.17963076744334877 7.383993513992922e-05 0.012354083592903107</stand>
        <channel-parameters>0.1110034608972144 0.09882009565299099 0.12346674513105588 0.08815011410329372 0.08786406642101649 5.493981310970532e-05 0.08405975450501</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="0.19962020581680445" sigma-channel="0.21526530446731085" sigma-noise="0.2990159518136188" total="0.4190440517615681">
        <stand>2.341303326294783e-06 8.2699828469448e-06 0.08734471980681002 1.9902441446460353e-05 8.082740526506629e-21 0.1267914339722811 0.12675475254483795 0.008734471980681</stand>
        <channel-parameters>0.08986127804837767 0.06647969330935947 0.06984104671177009 0.022089609449267363 0.1214541516498759 0.10089028338819166 0.05957238878752648</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="0.21816104336224387" sigma-channel="0.21465329344549322" sigma-noise="0.34422809656423803" total="0.4606118319063659">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 0.12332030053459651 2.812634982716651e-05 6.996916624443234e-22 0.17953902128282298 6.527306246137968e-05 0.01233203005345965</stand>
        <channel-parameters>0.09188934965130244 0.0976438778800725 0.10160199374568413 0.07379933632071575 0.07364535047476178 4.8348868363243086e-05 0.08309699008724368</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="0.19964291264079215" sigma-channel="0.2511278608447432" sigma-noise="0.3302689828720116" total="0.4604346816948836">
        <stand>2.222950908304831e-06 8.25952046164695e-06 0.08723402429100038 1.987726279559317e-05 8.235245064742603e-21 0.12680366285096503 0.12685523419657588 0.008723402429100037</stand>
        <channel-parameters>0.11492060278129518 0.06854429265459178 0.08862138834217521 0.15351009247885247 0.027714715612654674 0.1055494311367065 0.042804797090852</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="0.21810145973011275" sigma-channel="0.24462113840633826" sigma-noise="0.3000860077708409" total="0.44436399511150776">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.12342476402337996 2.8150154825390372e-05 3.788784621799982e-21 0.17939405204846515 0.00010391012618305065 0.012342476402337996</stand>
        <channel-parameters>0.1110034608972144 0.09866975442919076 0.12346674513105588 0.08815011410329372 0.08786406642101649 7.731321678281976e-05 0.0839489884982873</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="0.7989394099772789" sigma-channel="0.5648692761544765" sigma-noise="0.2990159518136188" total="1.0231285449038792">
        <stand>2.3413033262947835e-06 8.269982846944801e-06 0.3491737961623815 1.9902441446460353e-05 2.117121824922935e-21 0.5075589748125569 0.507490398043524 0.03491737961623813</stand>
        <channel-parameters>0.0898612780483777 0.2661452658706218 0.06984104671177009 0.022089609449267363 0.12145415164987586 0.40393633412116564 0.23851111436953323</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="0.8732226455677342" sigma-channel="0.5413952135145126" sigma-noise="0.34422809656423803" total="1.0835679712934376">
        <stand>5.202319940617963e-07 1.16872309984464e-05 0.4935715856602716 2.812634982716651e-05 1.7943112076826332e-21 0.71865755062527 0.00027103641790785144 0.04935715856602715</stand>
        <channel-parameters>0.09188934965130244 0.3909424977625316 0.10160199374568413 0.07379933632071575 0.07364535047476176 0.00020076128799418773 0.33262005795525457</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="0.7990520895136048" sigma-channel="0.5732913405652332" sigma-noise="0.3302689828720116" total="1.0374125524450017">
        <stand>2.2229509083048306e-06 8.25952046164695e-06 0.3487309855160897 1.9877262795593168e-05 7.894352567509249e-22 0.5076351572879026 0.507898961518395 0.03487309855160897</stand>
        <channel-parameters>0.11492060278129518 0.2744281623040028 0.08862138834217523 0.15351009247885247 0.027714715612654674 0.4225954632673532 0.17138048301283976</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="0.8730584205656231" sigma-channel="0.5586320172065038" sigma-noise="0.3000860077708409" total="1.0790515967406697">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.4939892344764848 2.815015482539037e-05 1.375904914820149e-21 0.7181679966810696 0.00034046502712439905 0.049398923447648464</stand>
        <channel-parameters>0.1110034608972144 0.39505487077626367 0.12346674513105588 0.08815011410329374 0.08786406642101649 0.00025331935794849295 0.336072869009956</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="0.7987559414363271" sigma-channel="0.5646818507734181" sigma-noise="0.2990159518136188" total="1.0228818045168906">
        <stand>2.3413033262947835e-06 8.2699828469448e-06 0.3492558278265097 1.9902441446460353e-05 9.365572818726882e-21 0.507401679243184 0.5073018428978552 0.03492558278265096</stand>
        <channel-parameters>0.0898612780483777 0.26605466881734835 0.06984104671177009 0.022089609449267363 0.12145415164987586 0.4037862538938061 0.23842249068176233</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="0.8729912545048687" sigma-channel="0.5412321771105728" sigma-noise="0.34422809656423803" total="1.0833000426687305">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 0.49345543446294043 2.81263498271665e-05 1.7943112076826332e-21 0.7184569644276789 0.0002670587506829183 0.04934554344629402</stand>
        <channel-parameters>0.09188934965130244 0.3907957032656349 0.10160199374568413 0.07379933632071575 0.07364535047476176 0.00019781496217770154 0.3325272189127426</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="0.7988598788891917" sigma-channel="0.5731067240085731" sigma-noise="0.3302689828720116" total="1.0371624869083946">
        <stand>2.2229509083048306e-06 8.25952046164695e-06 0.34881302861322167 1.987726279559317e-05 1.5071036719790386e-21 0.5074669549342856 0.5077077516255583 0.034881302861322155</stand>
        <channel-parameters>0.11492060278129518 0.27432776562974837 0.08862138834217523 0.15351009247885247 0.027714715612654674 0.42243636777914223 0.17131596515306707</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="0.872797383902406" sigma-channel="0.5584590767377531" sigma-noise="0.3000860077708409" total="1.07875086363697">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.49387316533315945 2.8150154825390372e-05 1.375904914820149e-21 0.7179312812861861 0.0003705352181675204 0.049387316533315934</stand>
        <channel-parameters>0.1110034608972144 0.3949045295524635 0.12346674513105588 0.08815011410329374 0.08786406642101649 0.0002756927616216074 0.3359621030032333</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="2.396634750335057" sigma-channel="1.6265071264187834" sigma-noise="0.2990159518136188" total="2.911836894168984">
        <stand>2.341303326294784e-06 8.269982846944798e-06 1.0476034284813316 1.990244144646035e-05 1.3671583310095564e-20 1.5225196288682976 1.5222826389849036 0.10476034284813314</stand>
        <channel-parameters>0.08986127804837768 0.7983452005585918 0.06984104671177009 0.02208960944926737 0.12145415164987582 1.2116589221361371 0.7154447194208289</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="2.6194365373619797" sigma-channel="1.5493084368073344" sigma-noise="0.34422809656423803" total="3.06272711616519">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 1.4805985939886923 2.812634982716651e-05 1.2451266664983072e-21 2.155772065678219 0.0008091315864986211 0.1480598593988692</stand>
        <channel-parameters>0.09188934965130244 1.1726806987906984 0.10160199374568413 0.07379933632071572 0.07364535047476174 0.0005993375381660769 0.9977673348232519</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="2.3969640463284665" sigma-channel="1.6106458469352698" sigma-noise="0.3302689828720116" total="2.9066637722117914">
        <stand>2.22295090830483e-06 8.259520461646948e-06 1.046275007976621 1.987726279559317e-05 9.042622031874231e-21 1.5227372695100911 1.5235056746623485 0.10462750079766207</stand>
        <channel-parameters>0.1149206027812952 0.823184090237754 0.08862138834217521 0.15351009247885242 0.027714715612654674 1.267627294313849 0.5140769311787466</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="2.6189142159579517" sigma-channel="1.5695850394821735" sigma-noise="0.3000860077708409" total="3.067957052954417">
        <stand>1.2251744925740994e-06 1.1697122595289552e-05 1.4818516224996703 2.8150154825390365e-05 2.0756316196675596e-21 2.154267274648326 0.0010514652724163184 0.14818516224996703</stand>
        <channel-parameters>0.11100346089721434 1.1850142711049905 0.12346674513105596 0.08815011410329372 0.08786406642101649 0.000782331477518593 1.0081078410231452</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="2.3964512744372075" sigma-channel="1.6263118743463447" sigma-noise="0.2990159518136188" total="2.9115768172642538">
        <stand>2.341303326294784e-06 8.2699828469448e-06 1.0476854434853418 1.990244144646035e-05 9.580873343295317e-21 1.522362333298925 1.5220940838392345 0.10476854434853414</stand>
        <channel-parameters>0.08986127804837768 0.7982546035053185 0.06984104671177009 0.02208960944926737 0.12145415164987582 1.2115088419087778 0.7153560957330579</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="2.619205159766051" sigma-channel="1.549137537255057" sigma-noise="0.34422809656423803" total="3.0624427767293882">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 1.4804824663809428 2.8126349827166507e-05 8.204127410801072e-22 2.155571479480628 0.0008051539192736881 0.14804824663809424</stand>
        <channel-parameters>0.09188934965130244 1.1725339042938014 0.10160199374568413 0.07379933632071572 0.07364535047476174 0.0005963912123495908 0.99767449578074</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="2.396771828356359" sigma-channel="1.6104487300315096" sigma-noise="0.3302689828720116" total="2.9063960346639095">
        <stand>2.22295090830483e-06 8.259520461646948e-06 1.046357034411313 1.987726279559317e-05 9.365572818726882e-21 1.5225690671564742 1.5233144647695116 0.10463570344113128</stand>
        <channel-parameters>0.1149206027812952 0.8230836935635001 0.08862138834217521 0.15351009247885242 0.027714715612654674 1.2674681988256375 0.5140124133189738</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="2.618653192766213" sigma-channel="1.5694004031457323" sigma-noise="0.3000860077708409" total="3.0676397737411265">
        <stand>1.2251744925740994e-06 1.1697122595289552e-05 1.4817355769292622 2.8150154825390362e-05 5.887123718668119e-22 2.1540305592534414 0.00108153546345944 0.14817355769292623</stand>
        <channel-parameters>0.11100346089721434 1.184863929881191 0.12346674513105596 0.08815011410329372 0.08786406642101649 0.0008047048811917079 1.0079970750164227</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="4.793177772373633" sigma-channel="3.239890574060018" sigma-noise="0.2990159518136188" total="5.793173105380039">
        <stand>2.341303326294783e-06 8.269982846944803e-06 2.0952478925836147 1.9902441446460343e-05 1.0334425179284836e-20 3.0449606099519086 3.0444710003969715 0.20952478925836135</stand>
        <channel-parameters>0.08986127804837771 1.5966451025905475 0.06984104671177006 0.02208960944926737 0.12145415164987589 2.4232428041585945 1.4308451269977718</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="5.238757362906609" sigma-channel="3.084150967703498" sigma-noise="0.34422809656423803" total="6.088929206474557">
        <stand>5.202319940617964e-07 1.1687230998446398e-05 2.9611390843590155 2.81263498271665e-05 9.966059438031031e-22 4.311443838257642 0.001616274339384776 0.2961139084359015</stand>
        <channel-parameters>0.09188934965130242 2.3452880003329475 0.1016019937456841 0.07379933632071575 0.07364535047476174 0.001197201913423911 1.9954882501252469</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="4.793831993208725" sigma-channel="3.1999849010636803" sigma-noise="0.3302689828720116" total="5.773197220535115">
        <stand>2.222950908304831e-06 8.25952046164695e-06 2.092591057293453 1.9877262795593168e-05 8.827321507305798e-21 3.0453904378433734 3.0469157443782784 0.20925910572934525</stand>
        <channel-parameters>0.11492060278129515 1.6463179821383807 0.08862138834217524 0.15351009247885244 0.027714715612654674 2.535175040883592 1.0281216034276068</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="5.237697897143748" sigma-channel="3.11843553092845" sigma-noise="0.3000860077708409" total="6.103127971324285">
        <stand>1.2251744925740994e-06 1.1697122595289552e-05 2.963645182427768 2.815015482539037e-05 3.364070696381782e-23 4.308416191599209 0.0021179656403541984 0.29636451824277676</stand>
        <channel-parameters>0.11100346089721443 2.3699533715980814 0.12346674513105588 0.08815011410329372 0.08786406642101645 0.0015758496568737442 2.016160299042929</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="4.792994271645542" sigma-channel="3.239694536924834" sigma-noise="0.2990159518136188" total="5.792911644419116">
        <stand>2.341303326294783e-06 8.2699828469448e-06 2.0953298513497325 1.990244144646035e-05 7.104917310758325e-21 3.0448033143825364 3.044282445251303 0.20953298513497318</stand>
        <channel-parameters>0.08986127804837771 1.5965545055372734 0.06984104671177006 0.02208960944926737 0.12145415164987589 2.423092723931235 1.4307565033100011</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="5.238526030770119" sigma-channel="3.0839792712544267" sigma-noise="0.34422809656423803" total="6.088643207073917">
        <stand>5.202319940617964e-07 1.1687230998446396e-05 2.9610230363802557 2.812634982716651e-05 4.835851626048813e-22 4.311243252060052 0.001612296672159843 0.2961023036380256</stand>
        <channel-parameters>0.09188934965130242 2.3451412058360512 0.1016019937456841 0.07379933632071575 0.07364535047476174 0.001194255587607425 1.9953954110827357</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="4.793639750437757" sigma-channel="3.199786477666294" sigma-noise="0.3302689828720116" total="5.77292760743458">
        <stand>2.222950908304831e-06 8.259520461646948e-06 2.0926730274824146 1.987726279559317e-05 1.0334425179284836e-20 3.045222235489757 3.046724534485441 0.2092673027482414</stand>
        <channel-parameters>0.11492060278129515 1.6462175854641268 0.08862138834217524 0.15351009247885244 0.027714715612654674 2.53501594539538 1.0280570855678342</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="5.237436919427097" sigma-channel="3.118249672334218" sigma-noise="0.3000860077708409" total="6.102809034866674">
        <stand>1.2251744925740994e-06 1.1697122595289553e-05 2.9635292164300973 2.8150154825390372e-05 2.0857238317567054e-22 4.308179476204326 0.002148035831397319 0.2963529216430096</stand>
        <channel-parameters>0.11100346089721443 2.369803030374281 0.12346674513105588 0.08815011410329372 0.08786406642101645 0.001598223060546858 2.0160495330362065</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="0.23681986873600214" sigma-channel="0.2153963675725219" sigma-noise="0.2990159518136188" total="0.4380522626703104">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.08723584355270254 1.9873791634629036e-05 1.1787703720121766e-20 0.1796270835723295 0.1270101070276096 0.008723584355270255</stand>
        <channel-parameters>0.08986127804837767 0.06648127912099076 0.06974050965696818 0.02209016524022013 0.1215141193857592 0.10109353246259749 0.059694956185337295</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="0.21835671822875408" sigma-channel="0.238585673535399" sigma-noise="0.34422809656423803" total="0.47233014140134005">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 0.12339856088822805 2.813091208569276e-05 3.059061619909834e-21 0.0001221814740402298 0.1797224628612713 0.012339856088822803</stand>
        <channel-parameters>0.09188934965130244 0.09780000844513444 0.1016184741836044 0.07377543198492252 0.07364534111521782 0.1331234872569174 3.99718283322883e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="0.23676647968491935" sigma-channel="0.2562650111720963" sigma-noise="0.3302689828720116" total="0.4804245236254464">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.08720264349619625 1.9892674168007883e-05 2.8437610953414e-21 0.1795291773454978 0.12707201057215067 0.008720264349619623</stand>
        <channel-parameters>0.11492060278129518 0.06869885719418505 0.08869009887006304 0.026398154077827102 0.1617746754103589 0.10572979912286574 0.04281174867538845</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="0.21837253495703604" sigma-channel="0.26588644589784854" sigma-noise="0.3000860077708409" total="0.45654548316196564">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.12339222170401978 2.8129481476273467e-05 3.812613455899353e-21 5.868888532902894e-05 0.1797461066872851 0.01233922217040198</stand>
        <channel-parameters>0.1110034608972144 0.09875668104751507 0.12337607169987044 0.08827969567865437 0.08786406859946355 0.13373816607344954 1.9410340312843676e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="0.2364653650208797" sigma-channel="0.21526039163308855" sigma-noise="0.2990159518136188" total="0.43779383789575305">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.08711978120181083 1.987379163462904e-05 2.6015480052019117e-21 0.17936818186212597 0.12679577629636804 0.008711978120181079</stand>
        <channel-parameters>0.08986127804837767 0.0663771774458164 0.06974050965696818 0.02209016524022013 0.1215141193857592 0.10092293619082367 0.059608916118663924</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="0.21817193448028108" sigma-channel="0.23843810226905263" sigma-noise="0.34422809656423803" total="0.47217020667633575">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.12339847276593231 2.813091208569276e-05 5.355600548639798e-21 0.00015039173079606273 0.17949795133260407 0.012339847276593228</stand>
        <channel-parameters>0.09188934965130244 0.09766624243956461 0.1016184741836044 0.07377543198492252 0.07364534111521782 0.13295718774627338 4.920085056427205e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="0.2365163726697658" sigma-channel="0.2561680599202466" sigma-noise="0.3302689828720116" total="0.48024959189100797">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.08731864048500063 1.9892674168007883e-05 2.8437610953414e-21 0.17926391503530856 0.12690016710402519 0.008731864048500064</stand>
        <channel-parameters>0.11492060278129518 0.06859649106887009 0.08869009887006304 0.026398154077827102 0.1617746754103589 0.10558681739712081 0.04274849242075178</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="0.21820500163079104" sigma-channel="0.2657477070979319" sigma-noise="0.3000860077708409" total="0.4563845731664721">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.12339226104371055 2.8129481476273467e-05 3.812613455899353e-21 6.299366386197417e-05 0.17954250542153677 0.012339226104371055</stand>
        <channel-parameters>0.1110034608972144 0.09858813336281635 0.12337607169987044 0.08827969567865437 0.08786406859946355 0.1335866787317026 2.0834071839306606e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="0.9467477133998826" sigma-channel="0.5648816889240658" sigma-noise="0.2990159518136188" total="1.142292911099695">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.34876927930342333 1.987379163462904e-05 1.0406192020807647e-20 0.7181199817240124 0.507718932013576 0.03487692793034234</stand>
        <channel-parameters>0.0898612780483777 0.2657689639712014 0.06974050965696818 0.02209016524022013 0.12151411938575919 0.40411823544272923 0.23865076464133914</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="0.8731496526526769" sigma-channel="0.6824962813880384" sigma-noise="0.34422809656423803" total="1.1604673508980032">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.49359411136841996 2.8130912085692753e-05 5.346629693449446e-21 0.0005310412812946687 0.7185530841520844 0.049359411136841995</stand>
        <channel-parameters>0.09188934965130244 0.39099938477218305 0.10161847418360438 0.07377543198492252 0.07364534111521782 0.5322444997617034 0.0001737308466771288</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="0.9466906541339494" sigma-channel="0.5756223390598436" sigma-noise="0.3302689828720116" total="1.1561322903961309">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.34898457084826295 1.9892674168007886e-05 6.781966523905674e-21 0.7177188159167076 0.5080302770864145 0.0348984570848263</stand>
        <channel-parameters>0.11492060278129518 0.27464187958876773 0.08869009887006304 0.02639815407782711 0.1617746754103589 0.4227047239028455 0.17115211031959876</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="0.873238803077078" sigma-channel="0.6963006191330795" sigma-noise="0.3000860077708409" total="1.1564740254171033">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.49356894582608346 2.8129481476273474e-05 3.7677591799475966e-21 0.00024121270911553363 0.718679024850518 0.04935689458260834</stand>
        <channel-parameters>0.1110034608972144 0.3947739026630122 0.12337607169987042 0.08827969567865437 0.08786406859946355 0.5347254332811778 7.977695854106907e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="0.9463932107104334" sigma-channel="0.5646743191009131" sigma-noise="0.2990159518136188" total="1.1418965519563875">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.3486532197146301 1.987379163462904e-05 1.220036305887793e-21 0.7178610800138093 0.5075046012823345 0.03486532197146301</stand>
        <channel-parameters>0.0898612780483777 0.2656648622960271 0.06974050965696818 0.02209016524022013 0.12151411938575919 0.40394763917095544 0.23856472457466574</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="0.8729648688959523" sigma-channel="0.682289963357083" sigma-noise="0.34422809656423803" total="1.1602069810549216">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.49359402324822144 2.8130912085692753e-05 3.0500907647194828e-21 0.0005592515380505015 0.718328572623417 0.04935940232482214</stand>
        <channel-parameters>0.09188934965130244 0.39086561876661324 0.10161847418360438 0.07377543198492252 0.07364534111521782 0.5320782002510596 0.00018295986890911258</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="0.9464405460630354" sigma-channel="0.5754496964234139" sigma-noise="0.3302689828720116" total="1.1558415381847154">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.3491005650765245 1.9892674168007883e-05 2.1888886664457466e-21 0.7174535536065182 0.507858433618289 0.03491005650765244</stand>
        <channel-parameters>0.11492060278129518 0.27453951346345273 0.08869009887006304 0.02639815407782711 0.1617746754103589 0.42256174217710063 0.17108885406496213</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="0.8730712697432442" sigma-channel="0.6960887293065335" sigma-noise="0.3000860077708409" total="1.1562199501731953">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.493568985164838 2.8129481476273467e-05 3.7677591799475966e-21 0.00024551748764847884 0.7184754235847697 0.04935689851648379</stand>
        <channel-parameters>0.1110034608972144 0.3946053549783135 0.12337607169987042 0.08827969567865437 0.08786406859946355 0.5345739459394309 8.120069006753202e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="2.839888632154716" sigma-channel="1.62652376049017" sigma-noise="0.2990159518136188" total="3.286328882799114">
        <stand>8.678836180267464e-07 8.2580781038483e-06 1.0461917665359886 1.987379163462904e-05 3.4448083930949455e-21 2.154101043461834 1.5229424653094863 0.10461917665359884</stand>
        <channel-parameters>0.08986127804837768 0.79720279023843 0.0697405096569682 0.022090165240220137 0.12151411938575918 1.2121841100564137 0.715866253857344</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="2.61926416625981" sigma-channel="1.9885357415993519" sigma-noise="0.34422809656423803" total="3.3065559349170277">
        <stand>2.1989503704156736e-06 1.1689126735703405e-05 1.4807822459761133 2.813091208569276e-05 8.719671245021581e-21 0.0016213341006398394 2.155434740927586 0.1480782245976113</stand>
        <channel-parameters>0.09188934965130244 1.1728643883109793 0.10161847418360437 0.0737754319849225 0.0736453411152178 1.5965671997744666 0.0005304215622633701</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="2.8398218401211097" sigma-channel="1.6118153613393553" sigma-noise="0.3302689828720116" total="3.282013778722703">
        <stand>2.468485637749859e-06 8.265924288326226e-06 1.0470697185519018 1.9892674168007883e-05 8.073769671316279e-21 2.152891185439933 1.5239189877911181 0.10470697185519014</stand>
        <channel-parameters>0.1149206027812952 0.8238232726409881 0.08869009887006303 0.026398154077827102 0.16177467541035892 1.2679711899827917 0.5133930747041596</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="2.619548869363803" sigma-channel="2.004537649125638" sigma-noise="0.3000860077708409" total="3.312138142923263">
        <stand>1.1071401714586826e-06 1.1688532280224663e-05 1.4807068768209997 2.812948147627347e-05 1.0765026228421704e-20 0.0007279429058795459 2.1558334732858055 0.14807068768209997</stand>
        <channel-parameters>0.11100346089721434 1.1841531603043376 0.12337607169987044 0.0882796956786544 0.08786406859946355 1.6040248125017864 0.0002407546071496702</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="2.8395341382353947" sigma-channel="1.6263077310122485" sigma-noise="0.2990159518136188" total="3.2859156254525823">
        <stand>8.678836180267464e-07 8.258078103848299e-06 1.0460757305181716 1.987379163462904e-05 6.889616786189891e-21 2.1538421417516305 1.5227281345782449 0.10460757305181717</stand>
        <channel-parameters>0.08986127804837768 0.7970986885632557 0.0697405096569682 0.022090165240220137 0.12151411938575918 1.21201351378464 0.7157802137906705</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="2.619079382512745" sigma-channel="1.988323327727664" sigma-noise="0.34422809656423803" total="3.3062818164750554">
        <stand>2.1989503704156736e-06 1.1689126735703405e-05 1.4807821578738112 2.8130912085692753e-05 1.0119124654716402e-20 0.0016495443573956718 2.1552102293989193 0.14807821578738103</stand>
        <channel-parameters>0.09188934965130244 1.1727306223054093 0.10161847418360437 0.0737754319849225 0.0736453411152178 1.5964009002638226 0.0005396505844953539</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="2.8395717232748736" sigma-channel="1.6116304125688177" sigma-noise="0.3302689828720116" total="3.2817065315756504">
        <stand>2.468485637749859e-06 8.265924288326226e-06 1.0471856892224602 1.9892674168007883e-05 6.351365474768805e-21 2.1526259231297438 1.5237471443229922 0.10471856892224607</stand>
        <channel-parameters>0.1149206027812952 0.823720906515673 0.08869009887006303 0.026398154077827102 0.16177467541035892 1.2678282082570467 0.5133298184495231</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="2.6193813360249893" sigma-channel="2.004316863010827" sigma-noise="0.3000860077708409" total="3.3118720209158843">
        <stand>1.1071401714586826e-06 1.1688532280224663e-05 1.4807069161517645 2.8129481476273474e-05 9.042622031874231e-21 0.0007322476844124911 2.155629872020057 0.14807069161517647</stand>
        <channel-parameters>0.11100346089721434 1.1839846126196392 0.12337607169987044 0.0882796956786544 0.08786406859946355 1.603873325160039 0.00024217833867613313</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="5.679600002365397" sigma-channel="3.2399132854120785" sigma-noise="0.2990159518136188" total="6.545556112607829">
        <stand>8.678836180267458e-07 8.2580781038483e-06 2.092325475279975 1.987379163462904e-05 6.889616786189891e-21 4.308072636068567 3.0457777652533524 0.20923254752799755</stand>
        <channel-parameters>0.08986127804837771 1.5943535296392723 0.0697405096569682 0.022090165240220137 0.12151411938575925 2.424282921976941 1.4316894876813508</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="5.238435939140741" sigma-channel="3.9657714956478376" sigma-noise="0.34422809656423803" total="6.5792892949496045">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 2.9615644478708694 2.8130912085692753e-05 8.612020982737363e-21 0.003256773329657594 4.310757226090839 0.29615644478708686</stand>
        <channel-parameters>0.09188934965130242 2.3456618936191735 0.10161847418360437 0.07377543198492252 0.07364534111521784 3.1930512497936117 0.0010654576356427321</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="5.679518633140373" sigma-channel="3.201152460833473" sigma-noise="0.3302689828720116" total="6.527892966550248">
        <stand>2.4684856377498597e-06 8.265924288326226e-06 2.0941974621997717 1.9892674168007883e-05 7.535518359895193e-21 4.305649739724772 3.047752053848173 0.20941974621997714</stand>
        <channel-parameters>0.11492060278129515 1.6475953622193191 0.08869009887006304 0.026398154077827102 0.16177467541035884 2.535870889102711 1.0267545212810008</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="5.239013970840402" sigma-channel="3.9928222025603968" sigma-noise="0.3000860077708409" total="6.593932676330568">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 2.9614137733208667 2.812948147627347e-05 9.688523605579533e-21 0.0014580382010255645 4.311565145938737 0.29614137733208656</stand>
        <channel-parameters>0.11100346089721443 2.368222046766326 0.12337607169987044 0.08827969567865437 0.08786406859946357 3.2079738813326992 0.0004822210800625718</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="5.679245538050919" sigma-channel="3.239696387319642" sigma-noise="0.2990159518136188" total="6.545141182810514">
        <stand>8.678836180267458e-07 8.2580781038483e-06 2.0922095188283447 1.9873791634629042e-05 6.889616786189891e-21 4.307813734358364 3.0455634345221108 0.2092209518828345</stand>
        <channel-parameters>0.08986127804837771 1.5942494279640989 0.0697405096569682 0.022090165240220137 0.12151411938575925 2.424112325705167 1.4316034476146784</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="5.238251155428119" sigma-channel="3.965558482184917" sigma-noise="0.34422809656423803" total="6.579013773008612">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 2.9615643598289796 2.813091208569275e-05 1.0119124654716402e-20 0.003284983586413427 4.3105327145621715 0.2961564359828979</stand>
        <channel-parameters>0.09188934965130242 2.345528127613604 0.10161847418360437 0.07377543198492252 0.07364534111521784 3.1928849502829677 0.0010746866578747161</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="5.679268486677536" sigma-channel="3.200966218633781" sigma-noise="0.3302689828720116" total="6.527584000045538">
        <stand>2.4684856377498597e-06 8.265924288326228e-06 2.0943133533489533 1.9892674168007886e-05 5.81311416334772e-21 4.305384477414581 3.047580210380048 0.20943133533489522</stand>
        <channel-parameters>0.11492060278129515 1.6474929960940041 0.08869009887006304 0.026398154077827102 0.16177467541035884 2.535727907376967 1.0266912650263647</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="5.238846437486153" sigma-channel="3.9926005237732105" sigma-noise="0.3000860077708409" total="6.59366533500566">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 2.9614138126246616 2.8129481476273467e-05 9.042622031874231e-21 0.0014623429795585102 4.31136154467299 0.2961413812624662</stand>
        <channel-parameters>0.11100346089721443 2.3680534990816278 0.12337607169987044 0.08827969567865437 0.08786406859946357 3.2078223939909534 0.00048364481158903483</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="0.24314173404599634" sigma-channel="0.211465336699232" sigma-noise="0.2990159518136188" total="0.43959757835913743">
        <stand>1.1503598497665445e-06 6.853281703293507e-09 1.388092299536548e-06 1.6493025480247338e-08 1.9915298522580155e-21 0.21991708583050354 0.10370331813130781 1.3880922995394928e-07</stand>
        <channel-parameters>0.08986127804837767 5.005898930152915e-05 5.787682712611872e-05 0.025417992104725555 0.1402922655639663 0.08254252360961692 0.09747446421320657</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="0.20628395537448885" sigma-channel="0.2292798915056503" sigma-noise="0.34422809656423803" total="0.46218537553456324">
        <stand>6.469488502637444e-07 9.539007307331016e-06 0.10073392662714006 2.295646047943734e-05 3.059061619909834e-21 0.1037826092133321 0.14674277644213823 0.010073392662714004</stand>
        <channel-parameters>0.09188934965130244 0.0798164126902086 0.08292658551100053 9.75062155742235e-06 0.12020759389514993 0.10869487218644876 0.06792419882112814</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="0.19136752248330238" sigma-channel="0.2560961262511238" sigma-noise="0.3302689828720116" total="0.45965678020621203">
        <stand>2.720127519736506e-06 1.349484363986727e-05 0.14243701313685708 3.247652871140095e-05 4.04585569084849e-21 0.0732494216004505 0.10375386216377291 0.01424370131368571</stand>
        <channel-parameters>0.11492060278129518 0.11215547740201497 0.14479433574611444 0.07347753439289433 0.07734826282537981 0.08632801948599521 3.7294041801561885e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="0.20626369207103235" sigma-channel="0.2572857777279932" sigma-noise="0.3000860077708409" total="0.44586129474054276">
        <stand>7.264841284142499e-07 9.545934422177998e-06 0.1008070002578312 2.297313119087489e-05 1.0702230242089245e-20 0.10364328079462168 0.14676208154523857 0.01008070002578312</stand>
        <channel-parameters>0.1110034608972144 0.08065528202484853 0.10076028892912947 5.289380769018824e-05 0.14346310539586293 0.10919675533851596 0.06863450999541212</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="0.2427909341763902" sigma-channel="0.21134527824462285" sigma-noise="0.2990159518136188" total="0.4393458817304945">
        <stand>1.1503598497665445e-06 6.853281703293247e-09 0.0001434867508267694 1.6493025480244277e-08 1.9915298522580155e-21 0.21961171264648593 0.10352831782206132 1.4348675082677233e-05</stand>
        <channel-parameters>0.08986127804837767 6.0198678168666144e-05 5.787682712611872e-05 0.025417992104725555 0.1402922655639663 0.08240323233699463 0.09733182198495098</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="0.20606916410252035" sigma-channel="0.22915099110989004" sigma-noise="0.34422809656423803" total="0.462025604901714">
        <stand>6.469488502637444e-07 9.539007307331018e-06 0.10066685424003696 2.295646047943734e-05 7.625226911798707e-22 0.10368061401449427 0.14655946354660263 0.010066685424003694</stand>
        <channel-parameters>0.09188934965130244 0.07969541720813847 0.08292658551100053 9.75062155742235e-06 0.12020759389514993 0.10855908920459797 0.06784839323628294</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="0.1912907316995076" sigma-channel="0.2559848726078818" sigma-noise="0.3302689828720116" total="0.4595628358402359">
        <stand>2.720127519736506e-06 1.349484363986727e-05 0.14248434516253475 3.247652871140095e-05 4.04585569084849e-21 0.07315441212475303 0.10361355255959365 0.014248434516253477</stand>
        <channel-parameters>0.11492060278129518 0.1119911748855808 0.14479433574611444 0.07347753439289433 0.07734826282537981 0.08621127539578927 3.627829044504719e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="0.20603408279349664" sigma-channel="0.25716514450751016" sigma-noise="0.3000860077708409" total="0.4456855022120051">
        <stand>7.264841284142499e-07 9.545934422177998e-06 0.10074003535033973 2.2973131190874897e-05 3.812613455899353e-21 0.10348749464629406 0.1465958418078825 0.01007400353503397</stand>
        <channel-parameters>0.1110034608972144 0.08051471021661553 0.10076028892912947 5.289380769018824e-05 0.14346310539586293 0.10907306644192574 0.06854407050531681</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="0.9720406954546205" sigma-channel="0.5377090249366928" sigma-noise="0.2990159518136188" total="1.1503932582196732">
        <stand>1.1503598497665445e-06 6.85328170329302e-09 0.0002187020478494988 1.6493025480245892e-08 1.220036305887793e-21 0.8792102835459877 0.4145507720613615 2.187020478495107e-05</stand>
        <channel-parameters>0.0898612780483777 0.00021544549050680066 5.787682712611872e-05 0.02541799210472555 0.14029226556396632 0.32996115752953414 0.38968389351044286</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="0.8248136230831635" sigma-channel="0.6278523297127091" sigma-noise="0.34422809656423803" total="1.092249533400445">
        <stand>6.469488502637444e-07 9.539007307331018e-06 0.4028350971297977 2.295646047943734e-05 3.0500907647194828e-21 0.41497744405507175 0.5866961364252496 0.04028350971297976</stand>
        <channel-parameters>0.09188934965130244 0.3190841575377293 0.08292658551100053 9.75062155742235e-06 0.12020759389514993 0.4345758142730189 0.27158308690724486</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="0.7653548305474828" sigma-channel="0.6047428710054777" sigma-noise="0.3302689828720116" total="1.0298347234977208">
        <stand>2.720127519736506e-06 1.3494843639867266e-05 0.5698190511491582 3.247652871140096e-05 2.4041891910141806e-21 0.29285517218825574 0.41480498424882273 0.056981905114915805</stand>
        <channel-parameters>0.11492060278129518 0.44837545583340865 0.14479433574611444 0.07347753439289433 0.07734826282537982 0.3451369618086718 0.00014765254017147132</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="0.824710339898205" sigma-channel="0.642590054316161" sigma-noise="0.3000860077708409" total="1.0877135352200509">
        <stand>7.264841284142497e-07 9.545934422177998e-06 0.4031275528732588 2.2973131190874897e-05 8.360837037407523e-21 0.41433944395599526 0.5867989665749201 0.04031275528732586</stand>
        <channel-parameters>0.1110034608972144 0.3224102703870446 0.1007602889291295 5.2893807690188254e-05 0.14346310539586293 0.43660148800917864 0.2744023807465056</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="0.971689895569221" sigma-channel="0.5375201833813117" sigma-noise="0.2990159518136188" total="1.150008582634324">
        <stand>1.1503598497665445e-06 6.85328170329328e-09 0.0003607973246557249 1.649302548024436e-08 5.81311416334772e-21 0.8789049103619702 0.41437577175211493 3.6079732465573666e-05</stand>
        <channel-parameters>0.0898612780483777 0.00022558517937398362 5.787682712611872e-05 0.02541799210472555 0.14029226556396632 0.32982186625691196 0.3895412512821873</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="0.8245988325957172" sigma-channel="0.6276640663897248" sigma-noise="0.34422809656423803" total="1.0919791194978699">
        <stand>6.469488502637444e-07 9.53900730733102e-06 0.4027680263389102 2.2956460479437345e-05 7.535518359895193e-22 0.41487544885623384 0.5865128235297139 0.040276802633891017</stand>
        <channel-parameters>0.09188934965130244 0.3189631620556591 0.08292658551100053 9.75062155742235e-06 0.12020759389514993 0.4344400312911681 0.27150728132239954</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="0.7652780389091924" sigma-channel="0.6045544280913966" sigma-noise="0.3302689828720116" total="1.0296670017092555">
        <stand>2.720127519736506e-06 1.3494843639867266e-05 0.5698663820484092 3.247652871140096e-05 2.4041891910141806e-21 0.2927601627125584 0.41466467464464357 0.056986638204840935</stand>
        <channel-parameters>0.11492060278129518 0.4482111533169744 0.14479433574611444 0.07347753439289433 0.07734826282537982 0.3450202177184661 0.00014663678881496645</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="0.8244807314035809" sigma-channel="0.6423968698708983" sigma-noise="0.3000860077708409" total="1.087425320164816">
        <stand>7.264841284142497e-07 9.545934422177998e-06 0.4030605895594249 2.2973131190874897e-05 3.7677591799475966e-21 0.41418365780766764 0.5866327268375641 0.040306058955942504</stand>
        <channel-parameters>0.1110034608972144 0.32226969857881166 0.1007602889291295 5.2893807690188254e-05 0.14346310539586293 0.4364777991125883 0.27431194125641023</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="2.915771279206298" sigma-channel="1.5408910934840025" sigma-noise="0.2990159518136188" total="3.3114163214645274">
        <stand>1.150359849766544e-06 6.853281703293699e-09 0.0007982158496857678 1.649302548024242e-08 1.8300544588316895e-21 2.6373254774539463 1.2434773158748385 7.98215849685859e-05</stand>
        <channel-parameters>0.08986127804837768 0.0006564761603876203 5.787682712611871e-05 0.02541799210472555 0.1402922655639663 0.9897441813159807 1.1689090383030725</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="2.4742260734264065" sigma-channel="1.8190423457154536" sigma-noise="0.34422809656423803" total="3.0901784253329567">
        <stand>6.469488502637443e-07 9.539007307331016e-06 1.2084382137876766 2.2956460479437345e-05 9.257922556442665e-21 1.2448303369663771 1.7599050963802125 0.12084382137876762</stand>
        <channel-parameters>0.09188934965130244 0.9571314771311175 0.08292658551100053 9.750621557422347e-06 0.12020759389514993 1.3035916598372055 0.8146734551368889</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="2.2959876905277907" sigma-channel="1.710646356519275" sigma-noise="0.3302689828720116" total="2.8821776546866644">
        <stand>2.720127519736506e-06 1.349484363986727e-05 1.70950448915303 3.247652871140096e-05 7.858469146747844e-21 0.87847050708907 1.2442746431422893 0.170950448915303</stand>
        <channel-parameters>0.1149206027812952 1.3449620649837917 0.14479433574611453 0.07347753439289431 0.07734826282537982 1.0352941413358099 0.0004419418691579338</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="2.4739014053400217" sigma-channel="1.8360567637489162" sigma-noise="0.3000860077708409" total="3.09537464858639">
        <stand>7.264841284142493e-07 9.545934422177998e-06 1.2093156885060274 2.29731311908749e-05 9.903824130147969e-21 1.242862545719658 1.7602306599874042 0.12093156885060272</stand>
        <channel-parameters>0.11100346089721434 0.9670902393529008 0.1007602889291295 5.289380769018821e-05 0.14346310539586296 1.3096807751309452 0.8231167027494213</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="2.9154204793113316" sigma-channel="1.540693421193865" sigma-noise="0.2990159518136188" total="3.311015452808545">
        <stand>1.150359849766544e-06 6.8532817032937735e-09 0.0009402822678299025 1.6493025480243427e-08 9.688523605579533e-21 2.6370201042699275 1.2433023155655916 9.402822678299938e-05</stand>
        <channel-parameters>0.08986127804837768 0.0006666158492547179 5.787682712611871e-05 0.02541799210472555 0.1402922655639663 0.9896048900433583 1.1687663960748176</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="2.474011289658386" sigma-channel="1.8188474241781822" sigma-noise="0.34422809656423803" total="3.089891712707906">
        <stand>6.469488502637443e-07 9.539007307331016e-06 1.2083711566184474 2.295646047943734e-05 1.1949179113548092e-20 1.2447283417675397 1.7597217834846772 0.12083711566184471</stand>
        <channel-parameters>0.09188934965130244 0.9570104816490478 0.08292658551100053 9.750621557422347e-06 0.12020759389514993 1.3034558768553552 0.8145976495520441</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="2.2959108916600894" sigma-channel="1.7104465225640855" sigma-noise="0.3302689828720116" total="2.8819978712765058">
        <stand>2.720127519736506e-06 1.349484363986727e-05 1.7095518104396719 3.247652871140096e-05 8.073769671316279e-21 0.8783754976133723 1.2441343335381099 0.17095518104396715</stand>
        <channel-parameters>0.1149206027812952 1.3447977624673573 0.14479433574611453 0.07347753439289431 0.07734826282537982 1.035177397245604 0.00044092611780138194</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="2.473671803559768" sigma-channel="1.8358539487796375" sigma-noise="0.3000860077708409" total="3.095070843298464">
        <stand>7.264841284142493e-07 9.545934422177998e-06 1.2092487387920237 2.2973131190874904e-05 1.1195627277558573e-20 1.242706759571331 1.7600644202500486 0.12092487387920241</stand>
        <channel-parameters>0.11100346089721434 0.9669496675446682 0.1007602889291295 5.289380769018821e-05 0.14346310539586296 1.309557086234355 0.8230262632593259</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="5.831367157115392" sigma-channel="3.067827103004748" sigma-noise="0.2990159518136188" total="6.595893919284448">
        <stand>1.1503598497665447e-06 6.853281703293566e-09 0.0016675136160918252 1.6493025480243066e-08 1.0334425179284836e-20 5.274498268315883 2.4868671315950523 0.00016675136160920076</stand>
        <channel-parameters>0.08986127804837771 0.001318022165208714 5.7876827126118715e-05 0.025417992104725545 0.14029226556396635 1.9794187169956494 2.3377467554920175</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="4.94834474325699" sigma-channel="3.6256916690713" sigma-noise="0.34422809656423803" total="6.144123107470777">
        <stand>6.469488502637447e-07 9.539007307331016e-06 2.416842876000105 2.2956460479437352e-05 9.257922556442665e-21 2.489609676333336 3.5197185363126575 0.24168428760001037</stand>
        <channel-parameters>0.09188934965130242 1.9142024565212004 0.08292658551100052 9.75062155742235e-06 0.12020759389514996 2.607115428183486 1.6293090074813559</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="4.591936991368237" sigma-channel="3.401161361654196" sigma-noise="0.3302689828720116" total="5.723885178945565">
        <stand>2.720127519736507e-06 1.3494843639867266e-05 3.419032655173543 3.247652871140096e-05 7.104917310758325e-21 1.7568935094402913 2.4884791314824883 0.3419032655173542</stand>
        <channel-parameters>0.11492060278129515 2.6898419787093664 0.14479433574611444 0.07347753439289431 0.07734826282537985 2.070529910626517 0.0008833758626375782</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="4.947687997987751" sigma-channel="3.6543815891685085" sigma-noise="0.3000860077708409" total="6.158260544727353">
        <stand>7.2648412841425e-07 9.545934422177998e-06 2.41859787920126 2.2973131190874904e-05 7.966119409032062e-21 2.485647198365153 3.5203782001061317 0.24185978792012602</stand>
        <channel-parameters>0.11100346089721443 1.9341101928016853 0.10076028892912946 5.2893807690188274e-05 0.14346310539586293 2.6192997058135963 1.646188185753795</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="5.831016357191012" sigma-channel="3.0676285378438455" sigma-noise="0.2990159518136188" total="6.595491425471047">
        <stand>1.1503598497665447e-06 6.853281703293833e-09 0.0018094826189395162 1.6493025480241346e-08 7.750818884463627e-21 5.274192895131866 2.486692131285806 0.0001809482618939698</stand>
        <channel-parameters>0.08986127804837771 0.0013281618540759766 5.7876827126118715e-05 0.025417992104725545 0.14029226556396635 1.979279425723027 2.3376041132637626</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="4.948129982171624" sigma-channel="3.6254960864742736" sigma-noise="0.34422809656423803" total="6.143834728894509">
        <stand>6.469488502637447e-07 9.539007307331021e-06 2.4167758648121427 2.2956460479437355e-05 1.1841528851263874e-20 2.4895076811344983 3.519535223417123 0.24167758648121423</stand>
        <channel-parameters>0.09188934965130242 1.9140814610391295 0.08292658551100052 9.75062155742235e-06 0.12020759389514996 2.606979645201635 1.62923320189651</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="4.591860168098371" sigma-channel="3.4009603506902613" sigma-noise="0.3302689828720116" total="5.723704107602256">
        <stand>2.720127519736507e-06 1.3494843639867266e-05 3.4190799440118607 3.247652871140096e-05 7.535518359895193e-21 1.7567984999645938 2.488338821878309 0.34190799440118613</stand>
        <channel-parameters>0.11492060278129515 2.689677676192932 0.14479433574611444 0.07347753439289431 0.07734826282537985 2.070413166536311 0.0008823601112810218</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="4.947458418873285" sigma-channel="3.654177795665809" sigma-noise="0.3000860077708409" total="6.157955162298359">
        <stand>7.2648412841425e-07 9.545934422178e-06 2.4185309753948414 2.2973131190874897e-05 9.688523605579533e-21 2.485491412216825 3.5202119603687745 0.2418530975394842</stand>
        <channel-parameters>0.11100346089721443 1.9339696209934516 0.10076028892912946 5.2893807690188274e-05 0.14346310539586293 2.619176016917005 1.6460977462636992</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="0.19133898368333133" sigma-channel="0.21638859935654883" sigma-noise="0.2990159518136188" total="0.415746523794804">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.14247018984010237 3.2484057760818036e-05 5.337658838259095e-21 0.07333558009663234 0.10359423527060255 0.014247018984010238</stand>
        <channel-parameters>0.08986127804837767 0.10865531645084721 0.11399207487002161 0.061490173283436804 0.05804153355923616 0.0824556992459667 4.843881167305608e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="0.20628093508705675" sigma-channel="0.2294397257517081" sigma-noise="0.34422809656423803" total="0.46226333879905285">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.1008092176584321 2.2973676456279848e-05 7.616256056608356e-21 0.10386257306818406 0.14662969047410698 0.01008092176584321</stand>
        <channel-parameters>0.09188934965130244 0.07987799342858977 0.08298877550658215 0.12050406093964211 5.4759832584204287e-05 0.1086111074851172 0.06792422328368623</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="0.2431753167060466" sigma-channel="0.24078961603276475" sigma-noise="0.3302689828720116" total="0.4755959155539558">
        <stand>9.099361126656497e-07 7.103205792614689e-09 0.00014613409059464116 1.7094489793524537e-08 6.988296193283756e-21 0.21995001898966451 0.10371211227228865 1.4613409059464023e-05</stand>
        <channel-parameters>0.11492060278129518 6.128547496025585e-05 7.621458920585832e-05 0.17720339690086978 0.0320903217471462 0.08629328164230989 0.06996800412599627</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="0.20626996324801136" sigma-channel="0.257608122366329" sigma-noise="0.3000860077708409" total="0.44605028248761674">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 0.10090656577629348 2.299587914415984e-05 4.306010491368681e-21 0.10372854380748164 0.14664150143608323 0.010090656577629345</stand>
        <channel-parameters>0.1110034608972144 0.08072157810751185 0.10086006158643476 0.14400142735514673 1.831424247015454e-05 0.10910703899939421 0.06863449429851722</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="0.19126912970895363" sigma-channel="0.21627242551603829" sigma-noise="0.2990159518136188" total="0.4156539202957374">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.1425175799552718 3.248405776081803e-05 3.0411199095291314e-21 0.07324793164083278 0.10346132631633911 0.014251757995527177</stand>
        <channel-parameters>0.08986127804837767 0.10850413940302592 0.11399207487002161 0.061490173283436804 0.05804153355923616 0.08234991053358115 5.051845952585855e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="0.20606845575860397" sigma-channel="0.22931197979372106" sigma-noise="0.34422809656423803" total="0.4621051557815494">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.10074209505197615 2.2973676456279838e-05 7.616256056608356e-21 0.10375598485486011 0.14645287308194982 0.010074209505197617</stand>
        <channel-parameters>0.09188934965130244 0.07975346083310786 0.08298877550658215 0.12050406093964211 5.4759832584204287e-05 0.10848013583317738 0.06784842334695626</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="0.24281630642866306" sigma-channel="0.24070807843789185" sigma-noise="0.3302689828720116" total="0.47537115892766757">
        <stand>9.099361126656497e-07 7.103205792615465e-09 4.01750848691755e-06 1.7094489793523005e-08 2.395218335823829e-21 0.21963421934776522 0.1035401774289867 4.0175084869166965e-07</stand>
        <channel-parameters>0.11492060278129518 5.6697351770762675e-05 7.621458920585832e-05 0.17720339690086978 0.0320903217471462 0.0861502238881854 0.0698636626535264</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="0.20602288187700993" sigma-channel="0.25748063581080627" sigma-noise="0.3000860077708409" total="0.44586244261463265">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 0.10083953451256192 2.299587914415984e-05 2.8706736609124542e-22 0.1036074797249407 0.146426157282378 0.010083953451256188</stand>
        <channel-parameters>0.1110034608972144 0.08060800437108541 0.10086006158643476 0.14400142735514673 1.831424247015454e-05 0.10894681448759835 0.06854405365706835</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="0.7652510862918632" sigma-channel="0.5706103329319525" sigma-noise="0.2990159518136188" total="1.000307910874744">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.5699518450970682 3.2484057760818036e-05 1.6147539342632556e-21 0.29321084770283 0.414177577651015 0.0569951845097068</stand>
        <channel-parameters>0.0898612780483777 0.434394500231657 0.11399207487002162 0.0614901732834368 0.05804153355923616 0.32966411391528855 0.00019687471847144611</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="0.8248050107217731" sigma-channel="0.6278131257374374" sigma-noise="0.34422809656423803" total="1.0922204946915226">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.40313618592533895 2.2973676456279838e-05 7.499634939133788e-21 0.4152904099527503 0.5862535358081921 0.04031361859253391</stand>
        <channel-parameters>0.09188934965130244 0.3193251748211362 0.08298877550658212 0.12050406093964211 5.47598325842043e-05 0.434247972462559 0.27158319322965</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="0.9721627112810122" sigma-channel="0.4928232926337496" sigma-noise="0.3302689828720116" total="1.1388822309681244">
        <stand>9.099361126656497e-07 7.103205792615255e-09 0.00037135979814319946 1.709448979352196e-08 3.9471762837546245e-22 0.8793263764958089 0.4145905468242017 3.7135979814319594e-05</stand>
        <channel-parameters>0.11492060278129518 0.00023825971505676168 7.621458920585832e-05 0.17720339690086984 0.03209032174714619 0.34495853993805287 0.2797155042952803</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="0.8247092145613092" sigma-channel="0.6425986010960802" sigma-noise="0.3000860077708409" total="1.0877177312027289">
        <stand>2.7271856968674783e-06 9.555386789314745e-06 0.4035257154119579 2.299587914415984e-05 1.2630964108014798e-20 0.4147325791061151 0.5862429895137752 0.0403525715411958</stand>
        <channel-parameters>0.1110034608972144 0.32271595182540774 0.10086006158643479 0.14400142735514673 1.831424247015453e-05 0.4361878192298832 0.27440231623189554</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="0.765181231462831" sigma-channel="0.5704341298319368" sigma-noise="0.2990159518136188" total="1.0001539645970003">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.5699992340844285 3.2484057760818036e-05 5.2748628519266346e-21 0.2931231992470304 0.41404466869675155 0.05699992340844286</stand>
        <channel-parameters>0.0898612780483777 0.4342433231838356 0.11399207487002162 0.0614901732834368 0.05804153355923616 0.32955832520290296 0.00019895436632421027</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="0.8245925321792847" sigma-channel="0.6276264065061309" sigma-noise="0.34422809656423803" total="1.0919527154295108">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.4030690649162938 2.2973676456279838e-05 6.100181529438965e-22 0.41518382173942636 0.586076718416035 0.04030690649162939</stand>
        <channel-parameters>0.09188934965130244 0.3192006422256543 0.08298877550658212 0.12050406093964211 5.47598325842043e-05 0.4341170008106192 0.27150739329292</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="0.9718037009898601" sigma-channel="0.4926639393202981" sigma-noise="0.3302689828720116" total="1.1385068253688675">
        <stand>9.099361126656497e-07 7.103205792615513e-09 0.00022924659818303526 1.709448979352502e-08 4.98779548583539e-21 0.8790105768539095 0.4144186119808998 2.292465981830317e-05</stand>
        <channel-parameters>0.11492060278129518 0.00023367159186731297 7.621458920585832e-05 0.17720339690086984 0.03209032174714619 0.3448154821839283 0.27961116282281034</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="0.8244621339739177" sigma-channel="0.6423941893918135" sigma-noise="0.3000860077708409" total="1.0874096362369758">
        <stand>2.7271856968674783e-06 9.555386789314745e-06 0.4034586857434635 2.299587914415984e-05 1.1482694643649817e-21 0.41461151502357424 0.58602764536007 0.040345868574346334</stand>
        <channel-parameters>0.1110034608972144 0.32260237808898123 0.10086006158643479 0.14400142735514673 1.831424247015453e-05 0.4360275947180873 0.2743118755904467</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="2.295683395594587" sigma-channel="1.6443872129129198" sigma-noise="0.2990159518136188" total="2.839644713382154">
        <stand>2.672972471902261e-06 1.3497972156019447e-05 1.7099029290907688 3.2484057760818036e-05 6.889616786189891e-21 0.8795448946526906 1.2423998239987815 0.17099029290907683</stand>
        <channel-parameters>0.08986127804837768 1.3030323236471493 0.11399207487002166 0.06149017328343678 0.05804153355923616 0.9888865530334798 0.0005927038032671031</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="2.4742025484374666" sigma-channel="1.8187425319647306" sigma-noise="0.34422809656423803" total="3.089983111723456">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 1.209341429951043 2.297367645627984e-05 8.181419933600494e-21 1.2457646416449273 1.758583790032419 0.12093414299510431</stand>
        <channel-parameters>0.09188934965130244 0.9578509918679267 0.08298877550658212 0.12050406093964212 5.475983258420429e-05 1.302612945735737 0.8146737797522198</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="2.9161291164128946" sigma-channel="1.3491854313414435" sigma-noise="0.3302689828720116" total="3.230044574426545">
        <stand>9.099361126656503e-07 7.1032057926148515e-09 0.0009719517633183479 1.7094489793528253e-08 5.490163376495069e-21 2.637663329845528 1.2435997056293033 9.719517633182823e-05</stand>
        <channel-parameters>0.1149206027812952 0.0007101910219809213 7.621458920585836e-05 0.1772033969008699 0.03209032174714619 1.034732562060034 0.839042171413371</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="2.4738805568913707" sigma-channel="1.8356909077552395" sigma-noise="0.3000860077708409" total="3.09514098719917">
        <stand>2.7271856968674775e-06 9.555386789314747e-06 1.210510109760726 2.299587914415983e-05 1.0657375966137486e-20 1.2440766732358046 1.7585136243876198 0.12105101097607263</stand>
        <channel-parameters>0.11100346089721434 0.9680342817397967 0.10086006158643475 0.14400142735514665 1.831424247015453e-05 1.3084032331778532 0.8231165080542375</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="2.295613533524705" sigma-channel="1.6442038010163875" sigma-noise="0.2990159518136188" total="2.839482025654948">
        <stand>2.672972471902261e-06 1.3497972156019447e-05 1.7099503084537213 3.2484057760818036e-05 6.243715212484588e-21 0.8794572461968907 1.2422669150445178 0.17099503084537226</stand>
        <channel-parameters>0.08986127804837768 1.3028811465993282 0.11399207487002166 0.06149017328343678 0.05804153355923616 0.9887807643210942 0.0005947834511198714</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="2.473990076624537" sigma-channel="1.8185491891791774" sigma-noise="0.34422809656423803" total="3.0896991819860338">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 1.2092743225738551 2.2973676456279848e-05 9.580873343295317e-21 1.2456580534316026 1.7584069726402625 0.12092743225738552</stand>
        <channel-parameters>0.09188934965130244 0.957726459272445 0.08298877550658212 0.12050406093964212 5.475983258420429e-05 1.3024819740837976 0.8145979798154899</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="2.9157701061298704" sigma-channel="1.3490108250776454" sigma-noise="0.3302689828720116" total="3.2296475224124035">
        <stand>9.099361126656503e-07 7.103205792614608e-09 0.000829867425660356 1.7094489793526886e-08 3.3371581308107287e-21 2.6373475302036287 1.2434277707860013 8.298674256602899e-05</stand>
        <channel-parameters>0.1149206027812952 0.0007056028987912972 7.621458920585836e-05 0.1772033969008699 0.03209032174714619 1.0345895043059095 0.8389378299409013</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="2.4736334830316697" sigma-channel="1.8354762613873363" sigma-noise="0.3000860077708409" total="3.094816202386123">
        <stand>2.7271856968674775e-06 9.555386789314747e-06 1.2104430937055382 2.2995879144159838e-05 8.289070195884712e-21 1.2439556091532633 1.7582982802339147 0.12104430937055381</stand>
        <channel-parameters>0.11100346089721434 0.96792070800337 0.10086006158643475 0.14400142735514665 1.831424247015453e-05 1.3082430086660572 0.8230260674127892</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="4.591331870111159" sigma-channel="3.27578642792105" sigma-noise="0.2990159518136188" total="5.648054143002632">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 3.419829564107087 3.2484057760818036e-05 8.396720458168929e-21 1.7590459650774812 2.4847331935204315 0.34198295641070864</stand>
        <channel-parameters>0.08986127804837771 2.605989058770388 0.1139920748700216 0.06149017328343678 0.05804153355923615 1.977720211710767 0.0011864474304606003</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="4.948298849268704" sigma-channel="3.6250570000991686" sigma-noise="0.34422809656423803" total="6.1437116418421045">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 2.418649283205645 2.297367645627985e-05 9.688523605579533e-21 2.4914759891831917 3.51707917136876 0.24186492832056444</stand>
        <channel-parameters>0.09188934965130242 1.9156397174381121 0.08298877550658211 0.12050406093964211 5.475983258420428e-05 2.6051604056455044 1.629309659536075</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="5.832078726331318" sigma-channel="2.6727928122008273" sigma-noise="0.3302689828720116" total="6.423864980533607">
        <stand>9.099361126656495e-07 7.103205792614729e-09 0.0018728126440157506 1.709448979352624e-08 5.382513114210852e-21 5.275168759870105 2.487113443836955 0.00018728126440156192</stand>
        <channel-parameters>0.11492060278129515 0.001418087982366941 7.621458920585836e-05 0.17720339690086978 0.03209032174714618 2.069393595243006 1.6780321720905071</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="4.9476375649646815" sigma-channel="3.653568611944913" sigma-noise="0.3000860077708409" total="6.157737627448783">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 2.42098668851732 2.299587914415984e-05 1.2056829375832309e-20 2.4880928144303387 3.516919576698388 0.2420986688517321</stand>
        <channel-parameters>0.11100346089721443 1.9360117766113805 0.1008600615864348 0.14400142735514668 1.8314242470154538e-05 2.616726354099809 1.6461877957877515</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="4.591261983600277" sigma-channel="3.275602293918202" sigma-noise="0.2990159518136188" total="5.647890538016326">
        <stand>2.6729724719022615e-06 1.3497972156019446e-05 3.4198769109818934 3.248405776081803e-05 6.674316261621457e-21 1.7589583166216818 2.4846002845661683 0.34198769109818933</stand>
        <channel-parameters>0.08986127804837771 2.6058378817225667 0.1139920748700216 0.06149017328343678 0.05804153355923615 1.9776144229983819 0.0011885270783133753</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="4.948086400172585" sigma-channel="3.6248629995823993" sigma-noise="0.34422809656423803" total="6.143426061391041">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 2.418582221844152 2.297367645627985e-05 8.612020982737363e-21 2.491369400969868 3.5169023539766027 0.24185822218441522</stand>
        <channel-parameters>0.09188934965130242 1.9155151848426306 0.08298877550658211 0.12050406093964211 5.475983258420428e-05 2.605029433993564 1.629233859599345</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="5.831719716078614" sigma-channel="2.672616540586725" sigma-noise="0.3302689828720116" total="6.4234657017038">
        <stand>9.099361126656495e-07 7.1032057926148275e-09 0.0017308257339416567 1.7094489793525953e-08 7.104917310758325e-21 5.274852960228206 2.486941508993653 0.00017308257339415255</stand>
        <channel-parameters>0.11492060278129515 0.001413499859177488 7.621458920585836e-05 0.17720339690086978 0.03209032174714618 2.0692505374888817 1.677927830618037</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="4.947390513815905" sigma-channel="3.653352925299091" sigma-noise="0.3000860077708409" total="6.15741115283419">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 2.4209197184152083 2.2995879144159845e-05 8.827321507305798e-21 2.4879717503477976 3.516704232544682 0.2420919718415208</stand>
        <channel-parameters>0.11100346089721443 1.9358982028749536 0.1008600615864348 0.14400142735514668 1.8314242470154538e-05 2.6165661295880125 1.646097355146302</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="0.24316501714129188" sigma-channel="0.21676492929390712" sigma-noise="0.2990159518136188" total="0.4421841240615969">
        <stand>1.7895007858932167e-06 1.1194810396532345e-09 5.934088216538194e-05 2.694129631768926e-09 3.0500907647194828e-21 0.21999421906101946 0.1035942352706025 5.934088216537382e-06</stand>
        <channel-parameters>0.08986127804837767 7.090610281884637e-06 9.454158373770876e-06 0.14839924627442447 0.024111271542864653 0.08245569924596667 0.09751591199016958</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="0.2062339660218194" sigma-channel="0.22926094528834376" sigma-noise="0.34422809656423803" total="0.4621536673443502">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.10091734549531856 2.2998342570098315e-05 3.0142073439580772e-21 0.10366305155657092 0.14662969047410704 0.010091734549531854</stand>
        <channel-parameters>0.09188934965130244 0.07993897914058934 0.08307787794459182 9.783752216852135e-06 0.12009808951405279 0.10861110748511722 0.06785890063623659</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="0.19136349467197086" sigma-channel="0.2560949447369467" sigma-noise="0.3302689828720116" total="0.45965444505650366">
        <stand>4.992987602234471e-07 1.3498592646275532e-05 0.14247678244707881 3.248555102521995e-05 4.7007281197441436e-21 0.07321989996906816 0.1037121122722886 0.014247678244707884</stand>
        <channel-parameters>0.11492060278129518 0.11217805959982145 0.14483456110233786 0.07335633320977944 0.07739009130859549 0.08629328164230986 1.7876791590379413e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="0.20629433488118173" sigma-channel="0.25725764064326917" sigma-noise="0.3000860077708409" total="0.4458592360075675">
        <stand>2.3722016244884753e-06 9.55081123069234e-06 0.10085829518110138 2.2984867659704225e-05 2.5925771500115603e-21 0.10382438235590086 0.1466415014360833 0.010085829518110136</stand>
        <channel-parameters>0.1110034608972144 0.08066077853688998 0.10081176515065218 5.29244033956937e-05 0.14342647335353345 0.10910703899939425 0.06866622264530721</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="0.2428052009832411" sigma-channel="0.21666053982451958" sigma-noise="0.2990159518136188" total="0.44193517011046846">
        <stand>1.7895007858932167e-06 1.1194810396540106e-09 8.279802802028016e-05 2.6941296317643327e-09 3.0500907647194828e-21 0.21965908279446406 0.10346132631633907 8.279802802028827e-06</stand>
        <channel-parameters>0.08986127804837767 2.510115961476453e-05 9.454158373770876e-06 0.14839924627442447 0.024111271542864653 0.08234991053358114 0.09737321002203439</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="0.20599842530007983" sigma-channel="0.22914584643213265" sigma-noise="0.34422809656423803" total="0.4619915070945022">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.10085036679196895 2.2998342570098315e-05 7.607285201418004e-21 0.10351039618687051 0.14645287308194987 0.010085036679196894</stand>
        <channel-parameters>0.09188934965130244 0.07986386639264988 0.08307787794459182 9.783752216852135e-06 0.12009808951405279 0.1084801358331774 0.0677680184730807</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="0.19126106778870125" sigma-channel="0.2559823206767164" sigma-noise="0.3302689828720116" total="0.45954906767180426">
        <stand>4.992987602234471e-07 1.3498592646275533e-05 0.1425240881544845 3.248555102521995e-05 4.7007281197441436e-21 0.07310252807233039 0.1035401774289867 0.014252408815448451</stand>
        <channel-parameters>0.11492060278129518 0.11203086293396931 0.14483456110233786 0.07335633320977944 0.07739009130859549 0.08615022388818538 1.688973008096772e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="0.2060507486625796" sigma-channel="0.2571445120541372" sigma-noise="0.3000860077708409" total="0.4456813022371603">
        <stand>2.3722016244884753e-06 9.55081123069234e-06 0.10079119967592383 2.2984867659704236e-05 6.593578564908293e-21 0.10371034794726751 0.14642615728237807 0.01007911996759238</stand>
        <channel-parameters>0.1110034608972144 0.08059155191848362 0.10081176515065218 5.29244033956937e-05 0.14342647335353345 0.10894681448759838 0.0685781092504125</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="0.9721203039554359" sigma-channel="0.5397590890582009" sigma-noise="0.2990159518136188" total="1.151420122727735">
        <stand>1.7895007858932167e-06 1.1194810396533245e-09 2.415347204356858e-05 2.6941296317650147e-09 3.0142073439580772e-21 0.8794741718442448 0.4141775776510149 2.4153472043536143e-06</stand>
        <channel-parameters>0.0898612780483777 1.9925213717414642e-05 9.454158373770876e-06 0.1483992462744245 0.024111271542864653 0.32966411391528844 0.3898495950084756</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="0.8245825386818019" sigma-channel="0.6277862245658923" sigma-noise="0.34422809656423803" total="1.0920370366053802">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.40356891312925686 2.2998342570098315e-05 7.46375151837238e-21 0.4144232231717332 0.5862535358081924 0.04035689131292568</stand>
        <channel-parameters>0.09188934965130244 0.31964324744044814 0.0830778779445918 9.783752216852139e-06 0.12009808951405279 0.43424797246255914 0.2712992793002126</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="0.7653002406440886" sigma-channel="0.6047273326644373" sigma-noise="0.3302689828720116" total="1.0297850291437811">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 0.5699780889123239 3.248555102521995e-05 1.5788705135018498e-21 0.292703542031166 0.41459054682420166 0.056997808891232384</stand>
        <channel-parameters>0.11492060278129518 0.44849144340050767 0.14483456110233786 0.07335633320977943 0.07739009130859549 0.34495853993805276 7.002657409739148e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="0.8248119436849103" sigma-channel="0.6424294109561429" sigma-noise="0.3000860077708409" total="1.0876956847237087">
        <stand>2.372201624488475e-06 9.55081123069234e-06 0.40333253666825625 2.2984867659704236e-05 1.1841528851263873e-21 0.4151264778106533 0.5862429895137754 0.04033325366682562</stand>
        <channel-parameters>0.1110034608972144 0.3225392742199504 0.10081176515065216 5.29244033956937e-05 0.14342647335353345 0.43618781922988326 0.2745327204888868</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="0.9717604877822712" sigma-channel="0.5395914139439003" sigma-noise="0.2990159518136188" total="1.1510377400658154">
        <stand>1.7895007858932167e-06 1.1194810396533245e-09 0.00011798205546316154 2.694129631766546e-09 1.5788705135018498e-21 0.8791390355776892 0.41404466869675144 1.1798205546319392e-05</stand>
        <channel-parameters>0.0898612780483777 5.2116983614105164e-05 9.454158373770876e-06 0.1483992462744245 0.024111271542864653 0.3295583252029028 0.3897068930403404</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="0.8243469987440627" sigma-channel="0.6276181126808492" sigma-noise="0.34422809656423803" total="1.0917625438563339">
        <stand>2.499559656238417e-06 9.556410406960384e-06 0.40350193601989326 2.299834257009831e-05 2.870673660912454e-21 0.4142705678020327 0.5860767184160351 0.040350193601989326</stand>
        <channel-parameters>0.09188934965130244 0.31956813469250867 0.0830778779445918 9.783752216852139e-06 0.12009808951405279 0.4341170008106193 0.27120839713705663</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="0.7651978129007351" sigma-channel="0.6045365646413083" sigma-noise="0.3302689828720116" total="1.0295968880604178">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 0.5700253934939293 3.248555102521995e-05 2.7271399778668317e-21 0.2925861701344283 0.41441861198089963 0.057002539349392936</stand>
        <channel-parameters>0.11492060278129518 0.4483442467346554 0.14483456110233786 0.07335633320977943 0.07739009130859549 0.3448154821839282 6.903951258799505e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="0.8245683582502235" sigma-channel="0.6422482181386977" sigma-noise="0.3000860077708409" total="1.0874039558460518">
        <stand>2.372201624488475e-06 9.55081123069234e-06 0.4032654427598445 2.298486765970423e-05 1.1841528851263873e-21 0.41501244340202004 0.5860276453600701 0.04032654427598445</stand>
        <channel-parameters>0.1110034608972144 0.32247004760154396 0.10081176515065216 5.29244033956937e-05 0.14342647335353345 0.43602759471808733 0.27444460709399204</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="2.916001088515589" sigma-channel="1.5414557889903746" sigma-noise="0.2990159518136188" total="3.3118814648285713">
        <stand>1.7895007858932161e-06 1.1194810396546019e-09 6.968954479440283e-05 2.694129631761618e-09 1.0549725703853269e-20 2.6380873792661794 1.2423998239987812 6.968954479438914e-06</stand>
        <channel-parameters>0.08986127804837768 9.196741104890556e-05 9.454158373770876e-06 0.14839924627442455 0.02411127154286464 0.9888865530334796 1.1694060830572914</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="2.4735120702689835" sigma-channel="1.8188605185233848" sigma-noise="0.34422809656423803" total="3.089499721649728">
        <stand>2.499559656238416e-06 9.55641040696039e-06 1.210639755477091 2.2998342570098325e-05 9.150272294158448e-21 1.243117014145499 1.7585837900324197 0.12106397554770904</stand>
        <channel-parameters>0.09188934965130244 0.9588546295734046 0.0830778779445918 9.783752216852139e-06 0.12009808951405275 1.3026129457357374 0.8138069557374815</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="2.2957982803544064" sigma-channel="1.710593694546553" sigma-noise="0.3302689828720116" total="2.881995512305317">
        <stand>4.992987602234472e-07 1.3498592646275537e-05 1.7099815761222097 3.248555102521996e-05 7.750818884463627e-21 0.8779932541967602 1.2435997056293029 0.17099815761222092</stand>
        <channel-parameters>0.1149206027812952 1.3453271335356705 0.14483456110233786 0.07335633320977941 0.07739009130859546 1.0347325620600338 0.00020909266078277157</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="2.474192239389244" sigma-channel="1.8355636850708195" sigma-noise="0.3000860077708409" total="3.0953146676007868">
        <stand>2.3722016244884745e-06 9.550811230692339e-06 1.209930509283181 2.2984867659704236e-05 8.181419933600494e-21 1.245265399023327 1.758513624387621 0.12099305092831801</stand>
        <channel-parameters>0.11100346089721434 0.9675485960414446 0.10081176515065214 5.29244033956937e-05 0.14342647335353342 1.3084032331778535 0.8235100480717655</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="2.9156412723401313" sigma-channel="1.5412796659772858" sigma-noise="0.2990159518136188" total="3.3114826856209345">
        <stand>1.7895007858932161e-06 1.1194810396545775e-09 0.00021179620546437594 2.6941296317608284e-09 7.212567573042541e-21 2.637752242999624 1.2422669150445174 2.1179620546436232e-05</stand>
        <channel-parameters>0.08986127804837768 0.0001241591809455185 9.454158373770876e-06 0.14839924627442455 0.02411127154286464 0.9887807643210939 1.1692633810891562</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="2.4732765370554146" sigma-channel="1.8186864602438435" sigma-noise="0.34422809656423803" total="3.0892086772970426">
        <stand>2.499559656238416e-06 9.556410406960387e-06 1.2105727919703595 2.2998342570098315e-05 1.1195627277558573e-20 1.2429643587757986 1.7584069726402631 0.12105727919703595</stand>
        <channel-parameters>0.09188934965130244 0.9587795168254655 0.0830778779445918 9.783752216852139e-06 0.12009808951405275 1.302481974083798 0.8137160735743257</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="2.295695845382667" sigma-channel="1.7103913941472686" sigma-noise="0.3302689828720116" total="2.8817938400807903">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 1.71002887109655 3.248555102521996e-05 8.504370720453146e-21 0.8778758823000223 1.2434277707860009 0.171002887109655</stand>
        <channel-parameters>0.1149206027812952 1.3451799368698187 0.14483456110233786 0.07335633320977941 0.07739009130859546 1.0345895043059092 0.0002081055992733188</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="2.4739486606846195" sigma-channel="1.835373454878705" sigma-noise="0.3000860077708409" total="3.095007157768211">
        <stand>2.3722016244884745e-06 9.550811230692339e-06 1.209863429001122 2.2984867659704236e-05 8.504370720453146e-21 1.2451513646146934 1.7582982802339153 0.12098634290011213</stand>
        <channel-parameters>0.11100346089721434 0.9674793694230382 0.10081176515065214 5.29244033956937e-05 0.14342647335353342 1.308243008666058 0.8234219346768707</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="5.8318222675998586" sigma-channel="3.0678599406216396" sigma-noise="0.2990159518136188" total="6.596311553859746">
        <stand>1.7895007858932174e-06 1.1194810396544927e-09 0.00021048114136921404 2.694129631760326e-09 4.306010491368681e-21 5.2760071903990795 2.4847331935204306 2.1048114136918672e-05</stand>
        <channel-parameters>0.08986127804837771 0.00020003070704607354 9.454158373770874e-06 0.14839924627442444 0.02411127154286466 1.9777202117107664 2.3387408151305156</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="4.946906362117381" sigma-channel="3.6253377445641073" sigma-noise="0.34422809656423803" total="6.14275583921279">
        <stand>2.499559656238417e-06 9.556410406960386e-06 2.421246006242294 2.2998342570098315e-05 9.257922556442665e-21 2.486157700606148 3.5170791713687612 0.24212460062422944</stand>
        <channel-parameters>0.09188934965130242 1.9176717027728405 0.0830778779445918 9.78375221685214e-06 0.12009808951405282 2.6051604056455058 1.6275684703933855</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="4.591545352150103" sigma-channel="3.401054032851598" sigma-noise="0.3302689828720116" total="5.7235072164080165">
        <stand>4.99298760223447e-07 1.3498592646275537e-05 3.4199868159467304 3.248555102521995e-05 7.104917310758325e-21 1.755927822445152 2.4871134438369547 0.3419986815946729</stand>
        <channel-parameters>0.11492060278129515 2.6905806687384155 0.14483456110233786 0.07335633320977944 0.07739009130859548 2.0693935952430045 0.00041769179081080647</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="4.948262677529381" sigma-channel="3.6533970502675768" sigma-noise="0.3000860077708409" total="6.158138123231234">
        <stand>2.3722016244884757e-06 9.55081123069234e-06 2.4198274554267734 2.2984867659704225e-05 9.903824130147969e-21 2.490473780842337 3.5169195766983887 0.24198274554267732</stand>
        <channel-parameters>0.11100346089721443 1.9350625787736864 0.10081176515065218 5.29244033956937e-05 0.1434264733535335 2.6167263540998094 1.6469760394460835</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="5.8314624514195685" sigma-channel="3.0676829585140055" sigma-noise="0.2990159518136188" total="6.595911127032608">
        <stand>1.7895007858932174e-06 1.1194810396542501e-09 0.0003524903591483437 2.6941296317613305e-09 8.827321507305798e-21 5.275672054132524 2.4846002845661666 3.5249035914831636e-05</stand>
        <channel-parameters>0.08986127804837771 0.0002322224769428127 9.454158373770874e-06 0.14839924627442444 0.02411127154286466 1.9776144229983805 2.33859811316238</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="4.946670851602691" sigma-channel="3.625163095892846" sigma-noise="0.34422809656423803" total="6.142463102728687">
        <stand>2.499559656238417e-06 9.556410406960387e-06 2.421179088652606 2.2998342570098325e-05 8.827321507305798e-21 2.4860050452364466 3.5169023539766036 0.24211790886526055</stand>
        <channel-parameters>0.09188934965130242 1.9175965900249001 0.0830778779445918 9.78375221685214e-06 0.12009808951405282 2.6050294339935642 1.6274775882302293</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="4.591442892780781" sigma-channel="3.4008505408320047" sigma-noise="0.3302689828720116" total="5.723304101634981">
        <stand>4.99298760223447e-07 1.3498592646275533e-05 3.420034078490789 3.248555102521995e-05 6.889616786189891e-21 1.7558104505484136 2.4869415089936524 0.3420034078490789</stand>
        <channel-parameters>0.11492060278129515 2.6904334720725624 0.14483456110233786 0.07335633320977944 0.07739009130859548 2.0692505374888808 0.0004167047293013525</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="4.948019121543683" sigma-channel="3.6532059017730005" sigma-noise="0.3000860077708409" total="6.157829016785936">
        <stand>2.3722016244884757e-06 9.550811230692339e-06 2.419760421141831 2.298486765970423e-05 9.042622031874231e-21 2.490359746433704 3.516704232544684 0.24197604211418308</stand>
        <channel-parameters>0.11100346089721443 1.9349933521552796 0.10081176515065218 5.29244033956937e-05 0.1434264733535335 2.6165661295880134 1.6468879260511888</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="1.124969486778291e-07" sigma-stand="1.8625556150087093e-07" bound="7.389177919445193e-10" sigma-canonical="5.815266955791828e-07" sigma-bias-instability="3.9325381757645873e-07" sigma-total="4.494388308660985e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="7.010882020211217e-07" sigma-stand="7.466873942060836e-06" bound="5.98184311315315e-05" sigma-canonical="8.0114370397409e-06" sigma-bias-instability="1.3483644966349232e-06" sigma-total="7.619961807609399e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="6.551332026210569e-07" sigma-stand="6.6897811986157486e-06" bound="5.98184206922619e-05" sigma-bias-instability="1.2599817693094555e-06" sigma-total="6.83885414799303e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="7.250285616892245e-07" sigma-stand="8.03085282059975e-06" bound="3.594316292805088e-08" sigma-bias-instability="1.394407675148002e-06" sigma-total="8.183192299213783e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.773298319179184e-08" sigma-stand="2.957112373229731e-08" bound="4.410123932449369e-11" sigma-canonical="1.0261644752251539e-07" sigma-bias-instability="6.220638149688201e-08" sigma-total="7.112344163921507e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.8413109824162782e-08" sigma-stand="3.7287104258093435e-08" bound="7.359410130421018e-11" sigma-canonical="1.0261643687965497e-07" sigma-bias-instability="6.447794067900081e-08" sigma-total="7.672532562039317e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.74647052961677e-08" sigma-stand="3.524964197562299e-08" bound="6.528870677726488e-11" sigma-canonical="1.0261643762153288e-07" sigma-bias-instability="6.093047721956328e-08" sigma-total="7.252638309398387e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.0256030582638534e-06" sigma-stand="1.1361127498775814e-05" bound="5.0846323623904535e-08" sigma-canonical="1.2657294091855045e-05" sigma-bias-instability="1.9724861221588793e-06" sigma-total="1.1576604907254526e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="6.551684574603784e-07" sigma-stand="6.689414897305342e-06" bound="5.98184206954534e-05" sigma-canonical="3.7001276487123643e-06" sigma-bias-instability="1.2600495730057782e-06" sigma-total="6.838511702291201e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="1.129384055785718e-07" sigma-stand="2.091654345129854e-07" bound="8.898117245007835e-10" sigma-canonical="6.066972901406745e-07" sigma-bias-instability="3.9303841872218184e-07" sigma-total="4.593304486328652e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="7.279269565793016e-07" sigma-stand="7.762477000080598e-06" bound="8.900087879193696e-05" sigma-canonical="8.001391129884103e-06" sigma-bias-instability="1.393745887117197e-06" sigma-total="7.920129697722834e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="6.875060083384445e-07" sigma-stand="6.5658111347955366e-06" bound="9.554192502567897e-08" sigma-bias-instability="1.3163527804054622e-06" sigma-total="6.73166584225537e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="6.74701841558328e-07" sigma-stand="1.0674257031256777e-05" bound="6.668451397983841e-08" sigma-bias-instability="1.291836924283238e-06" sigma-total="1.0773292365070137e-05"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.821317215792921e-08" sigma-stand="3.122680056178856e-08" bound="1.2127211970694166e-10" sigma-canonical="1.070580703759879e-07" sigma-bias-instability="6.366736697283816e-08" sigma-total="7.321452267572418e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.780257033110976e-08" sigma-stand="3.828801371561063e-08" bound="7.467089086557355e-11" sigma-canonical="1.0705806431311058e-07" sigma-bias-instability="6.217230883937117e-08" sigma-total="7.515516942366006e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.781582460101968e-08" sigma-stand="3.861549281873449e-08" bound="6.25325924638376e-11" sigma-canonical="1.070580642473685e-07" sigma-bias-instability="6.170717423132407e-08" sigma-total="7.494221269393517e-08"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="6.747018415583282e-07" sigma-stand="1.0674257031256779e-05" bound="6.668451397983842e-08" sigma-canonical="1.1537315265537217e-05" sigma-bias-instability="1.2918369242832383e-06" sigma-total="1.0773292365070139e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="6.875059692963512e-07" sigma-stand="6.565810884784099e-06" bound="9.554191832119713e-08" sigma-canonical="1.1537311305631413e-05" sigma-bias-instability="1.316352705652416e-06" sigma-total="6.7316655797986505e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="1.1159884000260867e-07" sigma-stand="1.8751104821998659e-07" bound="4.3521061792193656e-10" sigma-canonical="7.492968537654962e-07" sigma-bias-instability="5.316668564697624e-07" sigma-total="5.747036980592042e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="6.499246373086644e-07" sigma-stand="7.65275849455705e-06" bound="5.936331309039743e-05" sigma-canonical="8.034541451139493e-06" sigma-bias-instability="1.7035126162755747e-06" sigma-total="7.8669606484338e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="6.955175621419522e-07" sigma-stand="4.501317761995782e-06" bound="5.9363295271551046e-05" sigma-bias-instability="1.8230158866515672e-06" sigma-total="4.906016020835093e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="7.191952747414348e-07" sigma-stand="8.319497505162007e-06" bound="2.3319601062153628e-08" sigma-bias-instability="1.8850773588631875e-06" sigma-total="8.560654018853109e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.7604510689605062e-08" sigma-stand="2.9799088856843146e-08" bound="5.851888444390238e-11" sigma-canonical="1.3222124101638326e-07" sigma-bias-instability="8.347188930664347e-08" sigma-total="9.036293929337949e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7326336376031873e-08" sigma-stand="3.4519719541641995e-08" bound="5.850692362114105e-11" sigma-canonical="1.3222123332755717e-07" sigma-bias-instability="8.306427147521052e-08" sigma-total="9.16050553471614e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.8252483074895827e-08" sigma-stand="3.745499234234136e-08" bound="6.363717557933006e-11" sigma-canonical="1.3222123274781357e-07" sigma-bias-instability="8.712387276372372e-08" sigma-total="9.65743174716432e-08"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.016724410662625e-06" sigma-stand="1.1760684959611009e-05" bound="3.296612356395326e-08" sigma-canonical="1.2683599912864196e-05" sigma-bias-instability="2.664928753085317e-06" sigma-total="1.2101623217795155e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="6.955010276748159e-07" sigma-stand="4.501715924713173e-06" bound="5.936329526977795e-05" sigma-canonical="3.747481908139495e-06" sigma-bias-instability="1.8229725482855468e-06" sigma-total="4.906362895069585e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="1.1167566443642938e-07" sigma-stand="2.0917227602615334e-07" bound="1.3063728895859537e-09" sigma-canonical="7.016707444980098e-07" sigma-bias-instability="5.016183842508843e-07" sigma-total="5.548382633738837e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="7.196877054017035e-07" sigma-stand="7.763076429590206e-06" bound="8.878476820040288e-05" sigma-canonical="8.006100799312708e-06" sigma-bias-instability="1.778530954885616e-06" sigma-total="7.996654200504842e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="6.79927677264832e-07" sigma-stand="6.560372521072962e-06" bound="4.2545457298375976e-08" sigma-bias-instability="1.6802738384941408e-06" sigma-total="6.806181707381005e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="6.671558761261657e-07" sigma-stand="1.0674453530642342e-05" bound="8.7892045569189e-08" sigma-bias-instability="1.6487114807480435e-06" sigma-total="1.0821612850570974e-05"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8009534451529022e-08" sigma-stand="3.1232239640969185e-08" bound="6.33180465400294e-11" sigma-canonical="1.2381712472844942e-07" sigma-bias-instability="8.125597966425672e-08" sigma-total="8.889505247959439e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7603523452614345e-08" sigma-stand="3.828776740034326e-08" bound="1.0347073298968421e-10" sigma-canonical="1.2381711954741446e-07" sigma-bias-instability="7.934789989360484e-08" sigma-total="8.98439001155619e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7616629507957674e-08" sigma-stand="3.8615774260721864e-08" bound="9.383444747422223e-11" sigma-canonical="1.2381711955628125e-07" sigma-bias-instability="7.875426816670883e-08" sigma-total="8.946372679164203e-08"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="6.671558761261657e-07" sigma-stand="1.0674453530642342e-05" bound="8.789204556918898e-08" sigma-canonical="1.154058283546e-05" sigma-bias-instability="1.6487114807480435e-06" sigma-total="1.0821612850570974e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="6.799275886081315e-07" sigma-stand="6.5603715929578445e-06" bound="4.25454520866028e-08" sigma-canonical="1.1540581061741865e-05" sigma-bias-instability="1.6802736194009358e-06" sigma-total="6.806180749840062e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9564488287671057e-05" current="1e-10" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333321816040417" current="1e-05" limiting-channel="G3" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.39413188154538736" current="4.84813681109536e-06" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.004825549571068739" current="1.454441043328608e-05" limiting-channel="G1" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088768436892837" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.003333317331565832" current="1e-06" limiting-channel="G3" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
