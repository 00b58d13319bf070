<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="cc622609c6fac0695336e4f9e722b97a45fab7a2edaf23aced42ac0e24d8c785">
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.539230920810948" noise-sigma="4.474242306928127" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.42330590765468745" quantisation-floor="7.019006644447716e-173" adequacy-chi2="49.76840382325527" adequacy-dof="105" adequacy-p="0.9999990507390265" adequate="true">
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
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.507770415930626" noise-sigma="4.494261649280592" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.3082688466072247" quantisation-floor="2.0282212012046805e-174" adequacy-chi2="51.6733034362302" adequacy-dof="105" adequacy-p="0.9999972832325998" adequate="true">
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
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.504468905299224" noise-sigma="4.439053123112602" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.5792385510965925" bias-instability-data="0.5792385510965925" quantisation-floor="3.428423988478659e-170" adequacy-chi2="51.1509588231012" adequacy-dof="105" adequacy-p="0.9999979489678873" adequate="true">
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
        <row>0.010728927902942465 0.000642692498486872 0.00021781598393709356 0.0003238287217518132 2.2536383101932104e-05 -4.141606219534242e-05 3.298790014141473e-05 -0.004040328169042401 0.003709533003099439 0.004332848528958796 -0.003856784480602673 -0.0008469346248435427 -0.004372714531323197 -1.20638993594935e-05 -4.0811452338819693e-05 4.577638569628347e-05 3.192205865008709e-05 -5.912758922311294e-05 -2.2177685000777968e-05 3.774049146828941e-06 -2.662453402449723e-06 6.0225268709779186e-05 -8.224193435517559e-06</row>
        <row>0.000642692498486872 0.0002796456252984796 -4.759681607112704e-06 -2.1852592697319484e-05 1.1788136972116474e-05 4.9414784906094586e-06 2.484699150226532e-06 -0.00020912902279462994 0.000776135945424462 0.0011290042805781639 9.742424231743449e-05 -0.0010886696573121296 -0.00010285059787933695 -1.2953515396528887e-06 -3.487596933117842e-06 3.862141582715396e-06 2.259251084635365e-06 -4.914064405547116e-06 -2.2217914012828244e-06 4.1618496631171043e-07 -1.335492763523923e-07 5.0908407960999836e-06 -6.100694557581845e-07</row>
        <row>0.00021781598393709356 -4.759681607112704e-06 0.00026072971520730643 3.047163002897656e-07 5.10353833926228e-06 6.625826780930723e-06 1.523239037881235e-06 -9.745306861914477e-05 0.0015583220817885226 -0.00045061845220242255 -5.561014377449557e-05 0.0007827060952142917 8.55041451240396e-05 -1.0965048084477305e-08 -6.338216295597544e-07 2.2028629914904998e-08 2.3380360265386786e-07 -5.28303250995759e-08 1.0678297241278876e-07 -3.936918771445054e-07 7.440203709302217e-08 -3.936384742678869e-07 -1.964333771376556e-08</row>
        <row>0.0003238287217518132 -2.1852592697319484e-05 3.047163002897656e-07 0.0003065096075304162 1.956307163726302e-06 5.094889313049871e-08 1.924665097121744e-06 -0.00011031372016608458 -0.00028304428612608787 0.0015207883951381196 -6.864046845399515e-05 0.0008962243847142901 1.8799541689484342e-06 -3.4253115281976953e-07 -1.389568175403188e-06 9.919109954029803e-07 1.178807241698548e-06 -1.8217909773476728e-06 -5.65569956811994e-07 1.4554225540125718e-07 -5.995891660675791e-07 1.9855027665367495e-06 -8.296487016898926e-07</row>
        <row>2.2536383101932104e-05 1.1788136972116473e-05 5.10353833926228e-06 1.956307163726302e-06 1.925978054252409 0.7581955091448124 0.3550230621620983 4.6601116980582064e-05 0.00018029560444394934 1.556285057469554e-05 0.00010364197548435512 -6.870572266368258e-08 4.595424912779706e-05 -0.23139388488620838 -0.5005671212778148 0.6066610204319483 0.3249257358213798 -0.7677845356676342 -0.36629245772951874 0.06306998614507313 -0.014722519478869016 0.7949528210417919 -0.08648848630771792</row>
        <row>-4.141606219534242e-05 4.9414784906094586e-06 6.625826780930723e-06 5.094889313049871e-08 0.7581955091448124 1.4566295289257372 -0.14002161576715233 8.491718885920887e-05 0.0001507872050885628 -7.1301171892393725e-06 4.779708068292631e-05 2.164818717062862e-06 -2.035608223508222e-05 0.06267023389945361 0.06099899604303043 -0.1904564181726886 -0.11226683227476705 0.2474643246638511 0.10812642626543158 -0.11923355475382262 0.013189851311498073 -0.35565825280635516 0.03532670591874594</row>
        <row>3.298790014141473e-05 2.484699150226532e-06 1.523239037881235e-06 1.924665097121744e-06 0.3550230621620983 -0.14002161576715233 2.8991554108833832 -1.674206861027848e-05 1.7329017675031167e-05 0.00015786608802445683 2.6791906290719678e-05 0.00015619136736623828 3.554631606564867e-05 -0.08821535991108521 -0.36050606703230015 0.29190087886128563 0.3080763059032066 -0.5317713058019115 -0.18279336871499716 0.03524657769108308 -0.16077844549634285 0.5485115474702997 -0.20764546733421957</row>
        <row>-0.004040328169042401 -0.00020912902279462994 -9.745306861914477e-05 -0.00011031372016608458 4.6601116980582064e-05 8.491718885920887e-05 -1.674206861027848e-05 0.06462127026773795 -0.03910515380033284 -0.04772055565988401 -0.011898754597049768 0.03737608772331417 -0.006940127881478602 1.2796744123476764e-05 3.2011582270788194e-05 -2.5143405234259688e-05 -1.8367722383039836e-05 2.5877190575846594e-05 1.1185091170627473e-05 -5.960939296934657e-06 2.901235251406177e-06 -2.940139001927988e-05 4.208134085332272e-06</row>
        <row>0.003709533003099439 0.000776135945424462 0.0015583220817885226 -0.00028304428612608787 0.00018029560444394934 0.0001507872050885628 1.7329017675031167e-05 -0.03910515380033284 0.42106941949825816 0.12558355223468506 -0.03135444191603502 -0.0947821473472051 -0.029719217259323073 -8.697539012686247e-06 -2.4887301220756692e-05 1.9045923771747303e-05 4.771047709541488e-05 -2.1963226730227278e-05 -3.760202569256724e-07 -6.095370719039035e-07 -3.527061954712103e-06 2.657393953376016e-05 -3.7671745529533323e-06</row>
        <row>0.004332848528958796 0.0011290042805781639 -0.0004506184522024225 0.0015207883951381196 1.556285057469554e-05 -7.1301171892393725e-06 0.00015786608802445683 -0.04772055565988401 0.12558355223468506 0.6427004445033292 0.00670257115681816 -0.21849055379244164 -0.08876466308273862 -7.165575656100645e-06 -1.0468412921727285e-05 3.924049383111196e-05 1.1170629583051342e-05 3.695009099945055e-05 -1.8787538204316385e-05 3.6892514798323067e-06 -2.2483093670420407e-05 2.0068377641388967e-05 -3.7377754396816493e-06</row>
        <row>-0.003856784480602673 9.742424231743449e-05 -5.561014377449557e-05 -6.864046845399515e-05 0.00010364197548435512 4.779708068292631e-05 2.6791906290719678e-05 -0.011898754597049768 -0.03135444191603502 0.00670257115681816 0.11349315461264854 -0.01864109746115788 -0.019989309904689674 -1.118133736134199e-05 -3.7344966778068564e-05 2.6100476230171503e-05 2.4605508897852263e-05 -3.8132073542224075e-05 -8.260270004903939e-06 1.8889511353986693e-05 -3.639399053687512e-06 4.026720205429404e-05 -6.534937358049392e-06</row>
        <row>-0.0008469346248435427 -0.0010886696573121296 0.0007827060952142917 0.0008962243847142901 -6.870572266368258e-08 2.1648187170628626e-06 0.00015619136736623828 0.03737608772331417 -0.0947821473472051 -0.21849055379244164 -0.01864109746115788 0.6463327778451566 -5.606318353519233e-05 2.082565140313741e-06 -4.385537758847775e-06 9.06203311883825e-06 1.5056509088640482e-07 -1.9343739666778633e-05 -1.2613618802846616e-06 -4.7656046124052375e-06 4.900442917019439e-05 3.6788994277298377e-06 -2.4333451563941523e-06</row>
        <row>-0.004372714531323197 -0.00010285059787933695 8.55041451240396e-05 1.879954168948436e-06 4.595424912779706e-05 -2.035608223508222e-05 3.554631606564867e-05 -0.006940127881478601 -0.029719217259323073 -0.08876466308273862 -0.019989309904689674 -5.606318353519222e-05 0.16104072408618736 -1.340256572081251e-05 -4.192326240959828e-05 5.1868296673886275e-05 3.321162450177365e-05 -6.996706427020762e-05 -2.6979221319823105e-05 1.4114771233374692e-06 -6.048798587476021e-06 7.352982347070987e-05 -9.246896613931734e-06</row>
        <row>-1.20638993594935e-05 -1.2953515396528887e-06 -1.0965048084477307e-08 -3.4253115281976953e-07 -0.23139388488620838 0.06267023389945361 -0.08821535991108521 1.2796744123476764e-05 -8.697539012686247e-06 -7.165575656100645e-06 -1.118133736134199e-05 2.082565140313741e-06 -1.340256572081251e-05 0.0726810104209001 0.12471213561134219 -0.18037759008956739 -0.0951372850240473 0.2060485881498566 0.10640945540994808 -0.015840099095337637 0.017984297742848373 -0.21287098214343633 0.021470476580542037</row>
        <row>-4.0811452338819693e-05 -3.487596933117842e-06 -6.338216295597544e-07 -1.3895681754031882e-06 -0.5005671212778148 0.06099899604303043 -0.36050606703230015 3.2011582270788194e-05 -2.4887301220756692e-05 -1.0468412921727286e-05 -3.7344966778068564e-05 -4.385537758847775e-06 -4.192326240959828e-05 0.12471213561134219 0.8349327241812623 -0.35822928324842573 -0.4690890821335445 0.39647965104861227 0.09079091936741898 -0.05412915141120417 0.1415882052505504 -0.7054587729460099 0.08994645725314822</row>
        <row>4.577638569628347e-05 3.862141582715396e-06 2.2028629914904972e-08 9.919109954029803e-07 0.6066610204319483 -0.1904564181726886 0.2919008788612856 -2.5143405234259688e-05 1.9045923771747303e-05 3.924049383111195e-05 2.6100476230171503e-05 9.062033118838256e-06 5.1868296673886275e-05 -0.18037759008956739 -0.35822928324842573 7.88176616691233 0.9680429178044647 -5.1411780314148725 -6.3167977919622915 0.006905708860591227 -3.2033116798209056 4.868519183215943 -0.17878615591409025</row>
        <row>3.192205865008709e-05 2.259251084635365e-06 2.3380360265386786e-07 1.178807241698548e-06 0.3249257358213798 -0.11226683227476705 0.3080763059032066 -1.8367722383039836e-05 4.771047709541488e-05 1.1170629583051343e-05 2.4605508897852263e-05 1.5056509088640514e-07 3.321162450177365e-05 -0.0951372850240473 -0.4690890821335445 0.9680429178044647 0.6466246161615228 -0.7510634626337023 -0.7244414209661801 0.027724653519538636 -0.37106271365625804 0.8655322678574674 -0.07748166151519079</row>
        <row>-5.912758922311294e-05 -4.914064405547116e-06 -5.283032509957589e-08 -1.8217909773476728e-06 -0.7677845356676342 0.2474643246638511 -0.5317713058019115 2.5877190575846594e-05 -2.1963226730227278e-05 3.695009099945056e-05 -3.8132073542224075e-05 -1.9343739666778633e-05 -6.996706427020762e-05 0.2060485881498566 0.39647965104861227 -5.1411780314148725 -0.7510634626337023 4.525759094164656 4.13307901351026 -0.021194586840948344 1.68095469117897 -3.4736016639243354 0.1869419279482756</row>
        <row>-2.2177685000777968e-05 -2.2217914012828244e-06 1.0678297241278879e-07 -5.655699568119938e-07 -0.36629245772951874 0.10812642626543159 -0.18279336871499713 1.1185091170627473e-05 -3.7602025692567496e-07 -1.8787538204316388e-05 -8.260270004903937e-06 -1.2613618802846659e-06 -2.6979221319823105e-05 0.10640945540994808 0.09079091936741898 -6.3167977919622915 -0.7244414209661801 4.13307901351026 5.572599174379092 0.013473193425119847 2.6477676812281583 -3.858998502573287 0.09948649061726343</row>
        <row>3.774049146828941e-06 4.1618496631171043e-07 -3.936918771445054e-07 1.4554225540125718e-07 0.06306998614507313 -0.11923355475382262 0.03524657769108308 -5.960939296934657e-06 -6.095370719039035e-07 3.6892514798323067e-06 1.8889511353986693e-05 -4.7656046124052375e-06 1.4114771233374692e-06 -0.015840099095337637 -0.05412915141120417 0.006905708860591227 0.027724653519538636 -0.021194586840948344 0.013473193425119847 0.0722087574118842 -0.0033449478658218344 0.05009902623822718 -0.008872681538625847</row>
        <row>-2.662453402449723e-06 -1.335492763523923e-07 7.440203709302217e-08 -5.995891660675791e-07 -0.014722519478869017 0.013189851311498076 -0.16077844549634285 2.901235251406177e-06 -3.527061954712104e-06 -2.248309367042041e-05 -3.6393990536875118e-06 4.900442917019439e-05 -6.04879858747602e-06 0.017984297742848373 0.14158820525055044 -3.2033116798209056 -0.37106271365625804 1.68095469117897 2.6477676812281583 -0.003344947865821834 2.0318656838159987 -2.0418066620242876 0.04305578057494898</row>
        <row>6.0225268709779186e-05 5.0908407960999836e-06 -3.936384742678869e-07 1.9855027665367495e-06 0.7949528210417919 -0.35565825280635516 0.5485115474702997 -2.940139001927988e-05 2.6573939533760163e-05 2.006837764138897e-05 4.026720205429404e-05 3.67889942772984e-06 7.352982347070987e-05 -0.21287098214343633 -0.70545877294601 4.868519183215942 0.8655322678574674 -3.4736016639243354 -3.858998502573287 0.05009902623822718 -2.0418066620242876 3.877740488898606 -0.19144124912808025</row>
        <row>-8.224193435517559e-06 -6.100694557581845e-07 -1.964333771376556e-08 -8.296487016898926e-07 -0.08648848630771792 0.03532670591874594 -0.20764546733421957 4.208134085332272e-06 -3.7671745529533323e-06 -3.7377754396816493e-06 -6.534937358049392e-06 -2.4333451563941523e-06 -9.246896613931734e-06 0.021470476580542037 0.08994645725314822 -0.17878615591409025 -0.07748166151519079 0.1869419279482756 0.09948649061726343 -0.008872681538625847 0.04305578057494898 -0.19144124912808025 0.10929421719750042</row>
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
        <physical-parameter name="mu" value="3.6656530377541872e-06" sigma="5.179934385520427e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.000876119253568e-06" sigma="3.913897289585872e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="0.00038740546194106353" sigma="4.831194138925184e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.00019641425358462534" sigma="8.515033268309064e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="4.928876219795113e-07" sigma="8.14740802417388e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="2.9691947600268996e-07" sigma="8.293933038908393e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-3.833407299912732e-07" sigma="8.753619938604031e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="3.141870317718883" sigma="1.2037126338650066e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7857855881337259" sigma="4.831549969604783e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.497042728513304" noise-sigma="4.444320995633394" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.5469383927973316" bias-instability-data="0.5469383927973316" quantisation-floor="1.3612115373404845e-170" adequacy-chi2="43.81012883209667" adequacy-dof="105" adequacy-p="0.9999999789753731" adequate="true">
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
        <row>0.010118659918185672 0.0006971353678381354 0.00019505819182497167 0.00027466486424841625 -1.615232343233887e-05 2.7742948194783545e-06 -1.4592787103602478e-05 -0.0034096487184525496 0.0017082363421677502 0.0035980936450777205 -0.003253762874796335 -0.0004900479740462533 -0.003940220710811328 -2.7982638521092267e-06 -7.656660031095313e-07 3.738549356349257e-06 1.1191456235456607e-05 -8.718824774564079e-06 -4.862179717261322e-06 -6.804941980588317e-07 -6.155425054889723e-06 7.94131963943621e-06 1.5662657803482992e-06</row>
        <row>0.0006971353678381354 0.0002912609441796844 -9.533561061573375e-07 -1.9610634819749133e-05 6.186953538441066e-07 3.5791138081941686e-08 -5.867576210857792e-06 0.0002405384866622481 0.00027921564690098474 0.0007554154123278384 0.00019678134448429868 -0.0007523702646193655 -0.00023826694533799682 -6.661389828473877e-07 -2.2628455223213635e-08 4.328682165608566e-07 2.9477019505627216e-07 -5.597478318518199e-07 -9.342367002157878e-07 -4.601682072993753e-09 -3.829108315942397e-07 6.992076931156324e-07 1.6227959736955281e-07</row>
        <row>0.00019505819182497167 -9.533561061573375e-07 0.00024275042933838168 -3.204606897870957e-07 -1.1951312291525876e-06 3.384064548275596e-06 2.510804143268179e-07 -5.6747734938385246e-05 0.0014004389422391439 -0.0003319412998876548 1.867757947508486e-05 0.00072045255806269 3.7391322642878155e-06 -1.4148587771761556e-07 -5.296617472399371e-07 3.9233638693070604e-07 7.384215342482145e-07 -8.373809899544065e-07 -3.6552312367669357e-07 -5.13889264216754e-07 -4.331518175404517e-07 5.847432137331397e-08 6.179018432345285e-08</row>
        <row>0.00027466486424841625 -1.9610634819749133e-05 -3.204606897870957e-07 0.0002584877087351018 -2.7080799741602247e-07 3.176837884864985e-06 1.254458214365654e-05 -0.00018025966434940909 -0.00015037381458158318 0.0015611398981418552 -3.5279961600423914e-05 0.0007514305122287577 -5.058902967401196e-05 9.649925120244819e-08 3.220585490539894e-09 -5.718737978293641e-07 5.599428994127049e-08 -1.1608282411166006e-07 -6.099910340580047e-08 -2.7381263316218616e-09 -4.1182361780180825e-07 -8.351602291817395e-08 -4.383938549736824e-07</row>
        <row>-1.615232343233887e-05 6.186953538441066e-07 -1.1951312291525876e-06 -2.7080799741602247e-07 1.8296230847788024 -0.2829232020756529 0.3822371510690416 5.801336493215604e-06 -3.673292004865501e-05 -0.0001327281976606122 8.041492500889065e-06 4.486837525297024e-05 -1.2766890216171216e-05 0.14651707399346336 0.0700119191239942 -0.15380004170485412 -1.071027882910221 0.682257022319632 0.21432295606299526 0.07137335164451834 0.5884115472502317 -0.6109164918034616 -0.09428911113245207</row>
        <row>2.7742948194783545e-06 3.579113808194169e-08 3.384064548275596e-06 3.176837884864985e-06 -0.2829232020756529 4.663599941246592 -0.0847793132860543 -1.4930766607140303e-07 2.240507685415351e-05 1.878046894299212e-05 -5.858804572606985e-07 -0.0003536533911479607 3.2650608020381133e-06 -0.03700670609577775 -0.10687131395893992 0.039440207879900095 0.17904370628482957 -0.12675491090638327 -0.05530841561481078 -0.1179232831998746 -0.09945700408346043 0.01164901626652954 0.0215662940394797</row>
        <row>-1.4592787103602478e-05 -5.867576210857792e-06 2.510804143268179e-07 1.254458214365654e-05 0.3822371510690416 -0.0847793132860543 2.531546890668518 -4.09937447563763e-06 -1.1319022880854952e-05 -1.5252884953545013e-05 -3.96780035258548e-06 2.8576090612072135e-05 -0.000170808756771711 0.10239193964500197 0.0212295208285675 -0.17174610877491475 -0.2909701103053993 0.22687124906650294 0.13365180433665694 0.021728036248003332 0.08689554168977343 -0.20514483564376645 -0.1318135862400539</row>
        <row>-0.0034096487184525496 0.00024053848666224806 -5.674773493838524e-05 -0.00018025966434940909 5.801336493215604e-06 -1.4930766607140303e-07 -4.09937447563763e-06 0.1552830789974512 -0.031149946014184898 -0.09779438030030237 -0.048039284904926816 0.06723198364572239 -0.0074998058946321835 -1.3315788509670518e-06 2.619156074902419e-06 -3.7366059594958025e-05 -1.0605950546390571e-05 1.2666575314173272e-05 2.5052743957505294e-05 4.515987171094782e-08 1.866570751360549e-05 -2.2848203828399033e-05 1.32540668380575e-06</row>
        <row>0.0017082363421677502 0.00027921564690098474 0.0014004389422391439 -0.00015037381458158318 -3.673292004865501e-05 2.240507685415351e-05 -1.1319022880854952e-05 -0.031149946014184898 0.3263447917289536 0.10638701220801167 -0.001206006333876264 -0.08673700681546016 -0.0123301926339545 -6.774229503302552e-06 -2.9618265029153842e-05 2.357988574511216e-05 2.7621118806133238e-05 -9.266176632818855e-05 -4.685033548500123e-05 -5.444819787258802e-06 -1.743548301202491e-05 4.355151742679921e-05 5.354033186149522e-06</row>
        <row>0.0035980936450777205 0.0007554154123278384 -0.0003319412998876548 0.0015611398981418552 -0.0001327281976606122 1.878046894299212e-05 -1.5252884953545013e-05 -0.09779438030030237 0.10638701220801167 0.6547124549766379 0.02007792765354319 -0.16315652357146107 -0.048705295696256576 -2.7740047061035114e-05 -1.3690980773973796e-05 1.4214605859317271e-05 0.00010055956350930069 -0.00010776235654444393 -0.00016967361878030053 -5.30208716463096e-06 -7.215224563681241e-05 0.00011991647813265225 1.584336808288087e-05</row>
        <row>-0.003253762874796335 0.00019678134448429868 1.867757947508486e-05 -3.527996160042391e-05 8.041492500889065e-06 -5.858804572606985e-07 -3.96780035258548e-06 -0.048039284904926816 -0.001206006333876264 0.02007792765354319 0.14028354686000194 -0.039706412777972176 -0.01433193457019473 -8.089530709915241e-07 4.077962312930663e-08 6.9585520661463005e-06 -1.0908140932149329e-05 7.838252375687436e-06 -5.995806873965478e-07 -1.279912972453928e-07 -2.267631425683978e-05 1.2470379646863685e-06 1.4190892192430684e-06</row>
        <row>-0.0004900479740462533 -0.0007523702646193655 0.0007204525580626901 0.0007514305122287577 4.486837525297024e-05 -0.0003536533911479607 2.8576090612072135e-05 0.06723198364572239 -0.08673700681546016 -0.16315652357146107 -0.039706412777972176 0.5839626035059817 -0.0034806916698753533 1.1237250688919922e-05 6.452755986708534e-06 -6.966390450347094e-05 -3.592771412359279e-05 4.772145084289259e-05 9.975510536861686e-05 -6.585502440301822e-07 2.981764850148264e-05 -0.00018013967330885553 -4.440467934330972e-06</row>
        <row>-0.003940220710811328 -0.00023826694533799682 3.7391322642878155e-06 -5.058902967401196e-05 -1.2766890216171216e-05 3.2650608020381133e-06 -0.000170808756771711 -0.0074998058946321835 -0.0123301926339545 -0.04870529569625657 -0.01433193457019473 -0.0034806916698753533 0.09304707297954908 -1.9619646527803466e-06 2.2897299846797365e-07 -1.1952231860063897e-05 1.0109349676992354e-05 1.0356162675942689e-05 1.3513789578511174e-05 -6.233585324685153e-07 -3.788375631574512e-06 -6.0805255913427526e-06 -1.4385358042832818e-05</row>
        <row>-2.7982638521092267e-06 -6.661389828473877e-07 -1.4148587771761556e-07 9.649925120244819e-08 0.14651707399346334 -0.03700670609577775 0.10239193964500197 -1.3315788509670518e-06 -6.774229503302552e-06 -2.7740047061035114e-05 -8.089530709915241e-07 1.1237250688919922e-05 -1.9619646527803466e-06 0.131069437227269 0.009138521840664828 -0.1509767768813185 -0.20167156543399928 0.17993806191447084 0.14597281158008601 0.009059532439203101 0.15382840150611046 -0.1708787261658002 -0.025828397022129707</row>
        <row>-7.656660031095313e-07 -2.2628455223213638e-08 -5.296617472399371e-07 3.220585490539894e-09 0.07001191912399418 -0.10687131395893992 0.0212295208285675 2.619156074902419e-06 -2.9618265029153842e-05 -1.3690980773973796e-05 4.077962312930662e-08 6.452755986708534e-06 2.2897299846797362e-07 0.009138521840664828 0.3056271778038122 0.26930237618027786 -0.04429082004079515 -0.24771549866515713 -0.2653886612652263 -0.025035170100847864 0.024600943811925145 0.05226110971490924 -0.005336702482681962</row>
        <row>3.738549356349257e-06 4.328682165608566e-07 3.92336386930706e-07 -5.718737978293642e-07 -0.1538000417048541 0.03944020787990008 -0.17174610877491478 -3.7366059594958025e-05 2.357988574511216e-05 1.421460585931727e-05 6.9585520661463005e-06 -6.966390450347093e-05 -1.1952231860063897e-05 -0.1509767768813185 0.26930237618027786 7.776644487473269 0.6767250585574079 -4.909544921652901 -6.306841087026086 -0.06426651528705772 -3.3855566746336585 4.182048944195206 -0.009783455452103294</row>
        <row>1.1191456235456607e-05 2.9477019505627216e-07 7.384215342482145e-07 5.5994289941270486e-08 -1.071027882910221 0.17904370628482957 -0.2909701103053993 -1.0605950546390571e-05 2.7621118806133238e-05 0.00010055956350930069 -1.0908140932149329e-05 -3.592771412359279e-05 1.0109349676992354e-05 -0.20167156543399928 -0.04429082004079515 0.6767250585574079 0.9640878201796768 -0.7455202155907398 -0.6998934330960567 -0.04489077397502958 -0.6730604984859978 0.7006471289871201 0.07240120200569845</row>
        <row>-8.718824774564079e-06 -5.597478318518199e-07 -8.373809899544065e-07 -1.1608282411165998e-07 0.682257022319632 -0.12675491090638324 0.22687124906650297 1.2666575314173272e-05 -9.266176632818855e-05 -0.00010776235654444393 7.838252375687436e-06 4.772145084289259e-05 1.0356162675942689e-05 0.17993806191447084 -0.24771549866515713 -4.909544921652901 -0.7455202155907398 4.191879293430146 4.246075687909487 0.08599341532974192 2.191311356670524 -2.949844556372952 -0.02961236775032627</row>
        <row>-4.862179717261322e-06 -9.342367002157878e-07 -3.655231236766935e-07 -6.099910340580037e-08 0.21432295606299526 -0.05530841561481077 0.13365180433665697 2.505274395750529e-05 -4.685033548500124e-05 -0.00016967361878030056 -5.99580687396547e-07 9.975510536861686e-05 1.3513789578511176e-05 0.14597281158008601 -0.2653886612652263 -6.306841087026086 -0.6998934330960567 4.246075687909487 5.630354157119301 0.06797905570013447 2.7612334298641144 -3.5148643798311148 -0.006593253785243024</row>
        <row>-6.804941980588317e-07 -4.601682072993754e-09 -5.13889264216754e-07 -2.7381263316218616e-09 0.07137335164451834 -0.1179232831998746 0.021728036248003332 4.515987171094781e-08 -5.444819787258802e-06 -5.30208716463096e-06 -1.279912972453928e-07 -6.585502440301822e-07 -6.233585324685153e-07 0.009059532439203101 -0.025035170100847867 -0.06426651528705772 -0.04489077397502958 0.08599341532974192 0.06797905570013447 0.08641664616952925 0.02476951249128854 -0.05397138010496823 -0.005459417769422802</row>
        <row>-6.155425054889723e-06 -3.8291083159423965e-07 -4.3315181754045166e-07 -4.1182361780180825e-07 0.5884115472502317 -0.09945700408346043 0.08689554168977343 1.866570751360549e-05 -1.743548301202491e-05 -7.215224563681241e-05 -2.267631425683978e-05 2.981764850148264e-05 -3.788375631574512e-06 0.15382840150611046 0.02460094381192515 -3.3855566746336585 -0.6730604984859978 2.191311356670524 2.7612334298641144 0.02476951249128854 2.1725286669071053 -2.1665260302891234 -0.02029291925717902</row>
        <row>7.94131963943621e-06 6.992076931156324e-07 5.847432137331397e-08 -8.351602291817402e-08 -0.6109164918034616 0.011649016266529533 -0.20514483564376648 -2.2848203828399033e-05 4.355151742679922e-05 0.00011991647813265225 1.2470379646863681e-06 -0.00018013967330885553 -6.0805255913427526e-06 -0.17087872616580022 0.05226110971490924 4.182048944195206 0.7006471289871201 -2.949844556372952 -3.5148643798311148 -0.05397138010496823 -2.1665260302891234 2.950163859772751 0.024155913682122953</row>
        <row>1.5662657803482992e-06 1.6227959736955281e-07 6.179018432345285e-08 -4.383938549736824e-07 -0.09428911113245207 0.0215662940394797 -0.1318135862400539 1.32540668380575e-06 5.354033186149522e-06 1.584336808288087e-05 1.4190892192430684e-06 -4.440467934330972e-06 -1.4385358042832818e-05 -0.025828397022129707 -0.005336702482681962 -0.009783455452103294 0.07240120200569845 -0.02961236775032627 -0.0065932537852430246 -0.005459417769422802 -0.02029291925717902 0.024155913682122953 0.061678054459233224</row>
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
        <physical-parameter name="mu" value="-7.356965142023234e-06" sigma="5.027955110121941e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998387067297351e-06" sigma="3.975353126687064e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-0.00023959886244575958" sigma="6.760658789625013e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.0004949726270973064" sigma="1.079410425905974e-05" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-3.565816965197758e-07" sigma="8.036183137919473e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.827054295852444e-07" sigma="8.182087091393895e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="4.7417008381837623e-07" sigma="8.152924403867735e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.5703013541677993" sigma="1.079410425905974e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5705567279618013" sigma="6.760657837548027e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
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
        <coefficients>-1.063125 -0.028641455470020095 0.08180542741739529 -0.12023078924877953 141477.10819291818 -141394.87482325936 60.09093820113374</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.315074494432622e-06" sigma-noise="5.812949309422499e-07" sigma-stand="3.2697247728751284e-10" sigma-total="5.813002311204834e-07" unit="rad/s" sigma-model="2.4607012357038966e-09">
            <stand-contributions>4.154255144899879e-28 2.5950467361187007e-28 3.9863059057129785e-11 1.0329142250470751e-27 4.973495165891834e-11 3.136100563178073e-10 6.694186994097005e-11 3.986305905712978e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.999482181712049e-06" sigma-noise="4.356697491159987e-12" sigma-stand="3.98151956634035e-11" sigma-total="1.99292438872289e-09" unit="rad/s per reading unit" sigma-model="1.992521866516842e-09">
            <stand-contributions>2.0908944599839546e-34 4.479791190813538e-33 3.74961166910098e-11 2.5063906630003895e-33 0.0 1.2854236325854487e-11 7.721353896844448e-15 3.74961166910098e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="3.905741699720086e-07" sigma-noise="1.0257554934500018e-07" sigma-stand="5.926423059704871e-11" sigma-total="1.026083386160589e-07" unit="rad/s/(m/s^2)" sigma-model="2.593128972922362e-09">
            <stand-contributions>7.958298082465493e-13 8.421833149199675e-12 4.8991536050578726e-11 2.0267882561053652e-11 7.600455361716144e-12 2.1979210498977105e-11 8.054589969077214e-12 4.8991536050578724e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-5.580172214488181e-07" sigma-noise="1.0257554933501671e-07" sigma-stand="3.64877862767917e-11" sigma-total="1.0257581339817191e-07" unit="rad/s/(m/s^2)" sigma-model="2.298729161702728e-10">
            <stand-contributions>1.1370100034411172e-12 6.112132501196179e-28 1.227768919610938e-11 1.8499322060414408e-27 9.309551831113135e-12 2.5773894548365814e-11 2.066047655864253e-11 1.2277689196109378e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="2.9180891115494566e-07" sigma-noise="1.0257554936409311e-07" sigma-stand="3.843858783433402e-11" sigma-total="1.025756354724066e-07" unit="rad/s/(m/s^2)" sigma-model="1.2723088265084045e-10">
            <stand-contributions>5.94586758836915e-13 1.4736998018722836e-27 1.1756400480254916e-11 3.975909704876325e-27 9.307687479820162e-12 2.6791848229580243e-11 2.3089829833294672e-11 1.1756400480254915e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00042498665286494486" sigma-noise="1.2327461329392608e-06" sigma-stand="1.2597049755832216e-05" sigma-total="1.2659127888481288e-05" unit="rad" sigma-model="2.1952976503314403e-07">
            <stand-contributions>1.4448541119493837e-28 8.926186784257319e-32 2.124933008463254e-09 1.5707674850376845e-30 0.0 5.145215810198083e-06 1.1498365634163252e-05 2.124933008463254e-10</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7851074997769949" sigma-noise="8.714297466838971e-07" sigma-stand="3.59594414228713e-06" sigma-total="6.308251664858098e-06" unit="rad" sigma-model="5.109191226537746e-06">
            <stand-contributions>9.668878535102676e-29 1.463435417147908e-28 2.4999993518063246e-06 8.022750139431963e-28 0.0 2.572608629346026e-06 1.5453288069813517e-09 2.4999993518063244e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>1.031666666666667 -0.12336622256160977 0.03347548647620672 0.11793106786767467 -108.3049387740348 -75.40960147372867 200170.85101132642</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-5.153929441956819e-06" sigma-noise="6.063327997914532e-07" sigma-stand="1.356332925337105e-10" sigma-total="6.06340252434593e-07" unit="rad/s" sigma-model="3.0032021432919106e-09">
            <stand-contributions>2.6520448661914927e-28 2.596183138832004e-27 4.074538629879313e-11 1.0913296339986389e-26 4.9734951658918344e-11 8.60550786885749e-11 8.270767612041257e-11 4.074538629879312e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.995731284610809e-06" sigma-noise="4.729192736605518e-12" sigma-stand="3.969171949216084e-11" sigma-total="3.003270460873658e-09" unit="rad/s per reading unit" sigma-model="3.003004439439957e-09">
            <stand-contributions>2.701998259511078e-34 2.2549330817277125e-33 3.949472016038105e-11 3.6738731722095907e-33 0.0 3.404662643301474e-14 1.3686465289994415e-14 3.949472016038104e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.894222546880216e-07" sigma-noise="1.0699374223515878e-07" sigma-stand="5.211760024373578e-11" sigma-total="1.0704408040456942e-07" unit="rad/s/(m/s^2)" sigma-model="3.2820048647234194e-09">
            <stand-contributions>1.2010005678517729e-12 8.421833149199674e-12 4.389099729415201e-11 2.0267882561053652e-11 1.002189678952184e-14 1.3067764018147795e-11 1.0799866615742139e-11 4.3890997294152e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="5.539772538277272e-07" sigma-noise="1.0699374223474313e-07" sigma-stand="3.7670467771845314e-11" sigma-total="1.0699402578126061e-07" unit="rad/s/(m/s^2)" sigma-model="2.4342642063952066e-10">
            <stand-contributions>1.1287782080373264e-12 2.137801178426845e-28 4.3806043489602584e-12 7.50019759597369e-28 1.0748666658805957e-11 2.477347606047193e-11 2.5867923369281947e-11 4.380604348960258e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="3.1715803983118115e-07" sigma-noise="1.0699374223388336e-07" sigma-stand="3.7485856415293746e-11" sigma-total="1.06993844684561e-07" unit="rad/s/(m/s^2)" sigma-model="1.432409992100929e-10">
            <stand-contributions>6.462378759987865e-13 4.947121121179573e-28 2.513093790895215e-12 4.603587266267739e-28 1.0748664467880669e-11 2.4774013620456353e-11 2.5867111788526992e-11 2.5130937908952143e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5704196006256002" sigma-noise="9.466468789876296e-07" sigma-stand="1.1498366215229046e-05" sigma-total="1.1771602350559269e-05" unit="rad" sigma-model="2.3371041839581608e-06">
            <stand-contributions>1.1195510652277705e-29 2.8903848792515383e-31 1.8836306682618594e-09 4.729558132496767e-31 0.0 2.782304411595451e-09 1.1498365722778073e-05 1.8836306682618588e-10</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5713373891922071" sigma-noise="9.466467404228976e-07" sigma-stand="1.1498362188518317e-05" sigma-total="1.2402239418649278e-05" unit="rad" sigma-model="4.550502118227939e-06">
            <stand-contributions>1.1947226882819043e-28 6.126710836953512e-32 2.7053112665962673e-09 6.492226684941143e-31 0.0 1.149836186708565e-05 1.4823120022381128e-12 2.7053112665962664e-10</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.5639583333333337 -0.02258178180243864 -0.12436093430439285 -0.12275026613279962 141292.201980034 141401.85177807717 -39.11232726483328</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="2.8212742282644218e-06" sigma-noise="6.808867779943992e-07" sigma-stand="3.2327798384357774e-10" sigma-total="6.808880656288858e-07" unit="rad/s" sigma-model="1.2841182175850605e-09">
            <stand-contributions>8.151028954574699e-28 1.1102792097094954e-27 2.1159557329391915e-11 3.831678377525317e-27 4.973495165891833e-11 3.1112876225448944e-10 6.915040552595019e-11 2.1159557329391912e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.002628849526862e-06" sigma-noise="4.995517650724185e-12" sigma-stand="3.984025396695574e-11" sigma-total="1.7524393737823128e-09" unit="rad/s per reading unit" sigma-model="1.7519793257198541e-09">
            <stand-contributions>5.966165173670137e-34 3.562428459742557e-35 3.7519717466228715e-11 1.816053689528954e-33 0.0 1.286232172125076e-11 5.035622045551365e-15 3.751971746622871e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="5.198135495213655e-07" sigma-noise="1.2014956879574036e-07" sigma-stand="6.005338932898176e-11" sigma-total="1.201720683374652e-07" unit="rad/s/(m/s^2)" sigma-model="2.324547330662671e-09">
            <stand-contributions>1.0591666045637227e-12 8.421833149199672e-12 4.9966100748968037e-11 2.0267882561053646e-11 7.600453964450724e-12 2.188424425615561e-11 8.081399351289227e-12 4.996610074896803e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.7998340453408425e-07" sigma-noise="1.2014956882263784e-07" sigma-stand="3.955689394237436e-11" sigma-total="1.2014962054055374e-07" unit="rad/s/(m/s^2)" sigma-model="1.0422583846730778e-10">
            <stand-contributions>3.667322862855647e-13 1.753156698946546e-27 1.1849538917629188e-11 3.3711952523913185e-27 9.309227374412696e-12 2.751686440237124e-11 2.406154892490165e-11 1.1849538917629186e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.886917370682177e-07" sigma-noise="1.201495687887099e-07" sigma-stand="3.769056633502791e-11" sigma-total="1.20149642295012e-07" unit="rad/s/(m/s^2)" sigma-model="1.2744774462808532e-10">
            <stand-contributions>1.4032710178741778e-12 1.774676899540496e-27 1.2861876929978958e-11 2.5414724116858867e-27 9.308013131134543e-12 2.6463469473459627e-11 2.1553958781158668e-11 1.2861876929978958e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.141869257649609" sigma-noise="1.4116558026013035e-06" sigma-stand="1.2594201380311718e-05" sigma-total="1.2712450720502778e-05" unit="rad" sigma-model="9.998613945683132e-07">
            <stand-contributions>1.1257205502066266e-28 9.737831156939658e-32 1.3830202285379496e-09 1.0386930313671995e-31 0.0 5.138237899429969e-06 1.1498365873672429e-05 1.3830202285379496e-10</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7857860569463284" sigma-noise="9.9857850761738e-07" sigma-stand="3.5934478523900685e-06" sigma-total="3.8119166119598333e-06" unit="rad" sigma-model="7.878335819277993e-07">
            <stand-contributions>1.47727196890864e-29 5.172696461688347e-28 2.4999991520557903e-06 8.729297823268877e-28 0.0 2.569118669563821e-06 1.005814570866139e-09 2.49999915205579e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>1.7572916666666665 -0.0034044505113064965 -0.17966337490891515 0.10915298433437244 47.00641244219129 -99.36043097227027 200244.8978485999</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-8.775711245571919e-06" sigma-noise="6.359390387972838e-07" sigma-stand="1.4151005090344478e-10" sigma-total="6.359736058468425e-07" unit="rad/s" sigma-model="6.6291962052179734e-09">
            <stand-contributions>1.6774158047896186e-29 3.368262588635509e-27 6.937808487898438e-11 7.000533001446955e-27 4.9734951658918344e-11 7.530545332736504e-11 8.378046276579232e-11 6.937808487898436e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.993884289122136e-06" sigma-noise="4.609092503570003e-12" sigma-stand="3.9677035820891035e-11" sigma-total="4.504058904579686e-09" unit="rad/s per reading unit" sigma-model="4.50388178186532e-09">
            <stand-contributions>8.607741217618023e-34 3.0984121747375445e-34 3.948011943320984e-11 4.635561606376459e-33 0.0 1.4765928430573735e-14 1.8020391487737085e-14 3.948011943320984e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.455384951462344e-07" sigma-noise="1.1221807166819253e-07" sigma-stand="5.2178315403514604e-11" sigma-total="1.1233909296170885e-07" unit="rad/s/(m/s^2)" sigma-model="5.212818427230061e-09">
            <stand-contributions>1.1115834823753295e-12 8.421833149199675e-12 4.423765993179073e-11 2.0267882561053652e-11 8.344095003667246e-15 1.0750628284404792e-11 1.2145381981321236e-11 4.423765993179072e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-6.221252923327146e-07" sigma-noise="1.1221807166660225e-07" sigma-stand="3.796440958549479e-11" sigma-total="1.1221937699383135e-07" unit="rad/s/(m/s^2)" sigma-model="5.399287143420932e-10">
            <stand-contributions>1.2676359323453365e-12 1.9782319052056625e-28 4.9229192870548256e-12 8.239479177094996e-30 1.0748665654051851e-11 2.491966700342955e-11 2.605164854215375e-11 4.922919287054825e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="6.463500559138833e-07" sigma-noise="1.1221807166672784e-07" sigma-stand="3.7992860003458416e-11" sigma-total="1.122187894090361e-07" unit="rad/s/(m/s^2)" sigma-model="3.995552193557558e-10">
            <stand-contributions>1.316996055051353e-12 6.342290951230475e-28 5.111488173004033e-12 8.669921163343412e-28 1.0748666906045006e-11 2.4920916249115896e-11 2.6052801024546783e-11 5.111488173004032e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.570300132265671" sigma-noise="9.22947422030136e-07" sigma-stand="1.1498365816660732e-05" sigma-total="1.1638021515076771e-05" unit="rad" sigma-model="1.5424968031751973e-06">
            <stand-contributions>3.359657403446048e-30 5.290406908381339e-32 2.4809722389022552e-09 1.7838506394769974e-31 0.0 1.2071097327593792e-09 1.1498365482965943e-05 2.480972238902255e-10</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5705615822081578" sigma-noise="9.229473966006178e-07" sigma-stand="1.1498364060552142e-05" sigma-total="1.266256754978349e-05" unit="rad" sigma-model="5.222682164074399e-06">
            <stand-contributions>3.1866928021868006e-30 2.735947553919213e-31 1.173722746085569e-09 5.467497984459726e-32 0.0 1.1498364000047793e-05 8.470739779813371e-13 1.1737227460855687e-10</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.045868527831316196"/>
      <normalised-error channel="G1" parameter="beta" value="0.632159360036811"/>
      <normalised-error channel="G1" parameter="tau" value="0.008093979889491135"/>
      <normalised-error channel="G1" parameter="rho" value="0.008093979049865248"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.008093979108379761"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.998749722016676"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.2919598676250959"/>
      <normalised-error channel="G2" parameter="mu" value="0.047844197012534506"/>
      <normalised-error channel="G2" parameter="beta" value="0.6313643336172168"/>
      <normalised-error channel="G2" parameter="tau" value="0.008442608025824748"/>
      <normalised-error channel="G2" parameter="rho" value="0.008442607547459255"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.00844260754227514"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.9103768369008086"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.9103765193374392"/>
      <normalised-error channel="G3" parameter="mu" value="0.053727068727812986"/>
      <normalised-error channel="G3" parameter="beta" value="0.633329199016493"/>
      <normalised-error channel="G3" parameter="tau" value="0.009480701384838676"/>
      <normalised-error channel="G3" parameter="rho" value="0.009480700716536814"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.009480700666518578"/>
      <normalised-error channel="G3" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.29429452032148556"/>
      <normalised-error channel="G4" parameter="mu" value="0.050180350894229994"/>
      <normalised-error channel="G4" parameter="beta" value="0.6311456744840103"/>
      <normalised-error channel="G4" parameter="tau" value="0.00885484667357927"/>
      <normalised-error channel="G4" parameter="rho" value="0.008854846222980045"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.008854846223749727"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.9102252725886154"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.910225134302209"/>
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
      <budget-entry position="S01" channel="G3" sigma-stand="0.00014204246449538909" sigma-channel="0.19370383042840897" sigma-noise="0.3302689828720116" total="0.3828822209844858">
        <stand>1.2204331998208919e-06 1.1681762448311986e-05 0.0 2.812998641841983e-05 8.442090945970157e-05 7.06613943035595e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 6.562011842172207e-05 0.11303250770988367 0.08142653160444237 0.08593955452018341 6.986774455047989e-05 4.4920927502062285e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.00017560196534746795" sigma-channel="0.18932296073639196" sigma-noise="0.3000860077708409" total="0.3548166094729569">
        <stand>3.0742522461906894e-07 1.1262017542877031e-05 0.0 5.8458481695228865e-05 5.9100916286585214e-08 0.00016520206299117609 5.9100916286585214e-08 0.0</stand>
        <channel-parameters>0.10059155168310281 7.582159176119714e-05 3.781098124030822e-05 0.11361417407993701 0.11320922915326656 4.386162334523928e-08 7.678574099371467e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="7.189315645895508e-05" sigma-channel="0.1689645649448544" sigma-noise="0.2990159518136188" total="0.34345242583891333">
        <stand>7.651089236081011e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.5850583046888e-08 1.8226091347511984e-05 3.5850583046888e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 1.4217188308390748e-05 0.09872822020885953 0.07526546502955135 0.0711464162105711 2.853522578534457e-08 0.00010237702533938929</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.00022985091303357093" sigma-channel="0.17366736981261108" sigma-noise="0.34422809656423803" total="0.38555595006861304">
        <stand>1.989237158272112e-06 1.3093546323842984e-08 0.0 5.40778878022554e-10 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 1.5576943685677536e-05 7.716497485555923e-05 0.10435110505495407 0.10405541987127213 8.843722768049802e-05 7.217545531696074e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="2.7380033014285162e-05" sigma-channel="0.19370383407894937" sigma-noise="0.3302689828720116" total="0.38288219746269797">
        <stand>1.2204331998208919e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.3440658904515285e-08 1.3694130240491043e-05 2.3440658904515285e-08 0.0</stand>
        <channel-parameters>0.10358053792969352 0.00011106006417789882 0.11303250770988367 0.08142653160444237 0.08593955452018341 1.9399766940646215e-08 1.6890840947572167e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.00023625225764113626" sigma-channel="0.18932296658828154" sigma-noise="0.3000860077708409" total="0.3548166477953902">
        <stand>3.0742522461906894e-07 1.6098795074001229e-09 0.0 3.847629606663021e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.10059155168310281 1.049686317129263e-05 3.781098124030822e-05 0.11361417407993701 0.11320922915326656 8.861423311517722e-05 7.679904570482272e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00016029153057186892" sigma-channel="0.16896456839751986" sigma-noise="0.2990159518136188" total="0.34345245741752867">
        <stand>7.651089236081011e-07 1.168717605305595e-05 0.0 2.8151907454467935e-05 8.435320757945492e-05 0.000102629148618227 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 5.8391893290642456e-05 0.09872822020885953 0.07526546502955135 0.0711464162105711 6.714082783115929e-05 6.270914496160253e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0001668653137140423" sigma-channel="0.17366735361420543" sigma-noise="0.34422809656423803" total="0.38555591036791637">
        <stand>1.989237158272112e-06 1.1266148388544821e-05 0.0 5.8442590723725524e-05 4.4728419889688706e-08 0.00015587690446354526 4.4728419889688706e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 4.941450804382893e-05 7.716497485555923e-05 0.10435110505495407 0.10405541987127213 3.3131101924656234e-08 7.214580589241883e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00015746611117225382" sigma-channel="0.1937038304333485" sigma-noise="0.3302689828720116" total="0.38288222701953756">
        <stand>1.2204331998208919e-06 1.168618273238343e-05 0.0 2.8107029944280522e-05 8.442090945970157e-05 9.804965478454158e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 6.564534550364322e-05 0.11303250770988367 0.08142653160444237 0.08593955452018341 6.986774455047989e-05 4.490536592341161e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00017566163545610207" sigma-channel="0.18932295348471637" sigma-noise="0.3000860077708409" total="0.354816605633146">
        <stand>3.0742522461906894e-07 1.125409244287002e-05 0.0 5.847755414577272e-05 5.910091628657059e-08 0.00016525928034280768 5.910091628657059e-08 0.0</stand>
        <channel-parameters>0.10059155168310281 5.476322950129399e-05 3.781098124030822e-05 0.11361417407993701 0.11320922915326656 4.3861623345228436e-08 7.681233725151008e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="2.98687065013299e-05" sigma-channel="0.16896456605093566" sigma-noise="0.2990159518136188" total="0.3434524201573269">
        <stand>7.651089236081011e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.585058304689833e-08 1.8226091347512004e-05 3.585058304689833e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00010260416322952832 0.09872822020885953 0.07526546502955135 0.0711464162105711 2.853522578535279e-08 2.300753210712443e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.00022985091677887642" sigma-channel="0.17366736981699646" sigma-noise="0.34422809656423803" total="0.38555595007059057">
        <stand>1.989237158272112e-06 4.658957399335336e-09 0.0 4.326374123689449e-08 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 1.5625657229389123e-05 7.716497485555923e-05 0.10435110505495407 0.10405541987127213 8.843722768049802e-05 7.217547754032242e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="7.090257074963932e-05" sigma-channel="0.19370381628941954" sigma-noise="0.3302689828720116" total="0.3828821940487346">
        <stand>1.2204331998208919e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904525624e-08 1.3694130240491062e-05 2.3440658904525624e-08 0.0</stand>
        <channel-parameters>0.10358053792969352 2.0205399747466476e-05 0.11303250770988367 0.08142653160444237 0.08593955452018341 1.939976694065477e-08 7.293545247790174e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0002362522554917557" sigma-channel="0.18932296659187092" sigma-noise="0.3000860077708409" total="0.35481664779730404">
        <stand>3.0742522461906894e-07 9.534979514411194e-09 0.0 1.9403845522765147e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.10059155168310281 1.0561499088610505e-05 3.781098124030822e-05 0.11361417407993701 0.11320922915326656 8.861423311517722e-05 7.679903254040205e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0001397791326173801" sigma-channel="0.16896457595416656" sigma-noise="0.2990159518136188" total="0.3434524521743608">
        <stand>7.651089236081007e-07 1.1693936518358548e-05 0.0 2.8116797392675408e-05 8.435320757945492e-05 6.617696592320302e-05 8.435320757945491e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 7.724929702948493e-05 0.09872822020885953 0.07526546502955135 0.07114641621057109 6.714082783115928e-05 6.26754124849112e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00016699880928859717" sigma-channel="0.17366735868926567" sigma-noise="0.34422809656423803" total="0.38555591271169315">
        <stand>1.9892371582721126e-06 1.1248395884821644e-05 0.0 5.848531368608441e-05 4.472841988970333e-08 0.00015600507335062196 4.472841988970299e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 6.477634710475938e-05 7.716497485557685e-05 0.10435110505495407 0.10405541987127213 3.3131101924666815e-08 7.220512696486434e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00014204246449538906" sigma-channel="0.19370383465505975" sigma-noise="0.3302689828720116" total="0.3828822231227895">
        <stand>1.2204331998208914e-06 1.168176244831199e-05 0.0 2.8129986418419827e-05 8.442090945970157e-05 7.066139430355948e-05 8.442090945970154e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 7.709368877430993e-05 0.11303250770988367 0.08142653160444237 0.08593955452018343 6.986774455047986e-05 4.492092750206229e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.000175601965347468" sigma-channel="0.1893229528076571" sigma-noise="0.3000860077708409" total="0.35481660524234454">
        <stand>3.0742522461906873e-07 1.126201754287703e-05 0.0 5.845848169522887e-05 5.9100916286585214e-08 0.00016520206299117614 5.910091628658782e-08 0.0</stand>
        <channel-parameters>0.10059155168310281 5.240926168818897e-05 3.78109812402889e-05 0.11361417407993701 0.11320922915326656 4.386162334524122e-08 7.678574099371467e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="2.98687065013299e-05" sigma-channel="0.16896457852743857" sigma-noise="0.2990159518136188" total="0.343452426295257">
        <stand>7.651089236081007e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.5850583046888e-08 1.8226091347512e-05 3.5850583046894004e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00012142400201173664 0.09872822020885953 0.07526546502955135 0.07114641621057109 2.8535225785349347e-08 2.300753210712443e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.00022985091677887642" sigma-channel="0.17366736911417333" sigma-noise="0.34422809656423803" total="0.3855559497540154">
        <stand>1.9892371582721126e-06 4.658957399334603e-09 0.0 4.326374123691368e-08 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 2.1510462474707375e-07 7.716497485557685e-05 0.10435110505495407 0.10405541987127213 8.843722768049802e-05 7.217547754032242e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="7.090257074963932e-05" sigma-channel="0.19370381782604124" sigma-noise="0.3302689828720116" total="0.3828821948261264">
        <stand>1.2204331998208914e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904494618e-08 1.3694130240491057e-05 2.3440658904521505e-08 0.0</stand>
        <channel-parameters>0.10358053792969352 3.167897010005432e-05 0.11303250770988367 0.08142653160444237 0.08593955452018343 1.939976694065136e-08 7.293545247790174e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0002362522554917557" sigma-channel="0.18932296673342425" sigma-noise="0.3000860077708409" total="0.354816647872834">
        <stand>3.0742522461906873e-07 9.534979514411927e-09 0.0 1.9403845522784347e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.10059155168310281 1.285083098439765e-05 3.78109812402889e-05 0.11361417407993701 0.11320922915326656 8.861423311517722e-05 7.679903254040205e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00016029153057186892" sigma-channel="0.16896457594951236" sigma-noise="0.2990159518136188" total="0.34345246113280026">
        <stand>7.651089236081007e-07 1.1687176053055946e-05 0.0 2.8151907454467928e-05 8.435320757945492e-05 0.00010262914861822701 8.435320757945495e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 7.721173207285079e-05 0.09872822020885953 0.07526546502955135 0.07114641621057109 6.71408278311593e-05 6.270914496160251e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0001668653137140423" sigma-channel="0.17366735884390627" sigma-noise="0.34422809656423803" total="0.3855559127235496">
        <stand>1.9892371582721126e-06 1.1266148388544825e-05 0.0 5.8442590723725524e-05 4.4728419889717955e-08 0.00015587690446354526 4.4728419889718306e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 6.525526989796514e-05 7.716497485557685e-05 0.10435110505495407 0.10405541987127213 3.313110192467816e-08 7.214580589241882e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00015746611117225384" sigma-channel="0.19370383466149355" sigma-noise="0.3302689828720116" total="0.38288222915859715">
        <stand>1.2204331998208914e-06 1.168618273238343e-05 0.0 2.810702994428054e-05 8.442090945970157e-05 9.80496547845416e-05 8.442090945970158e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 7.711891585623103e-05 0.11303250770988367 0.08142653160444237 0.08593955452018343 6.98677445504799e-05 4.490536592341162e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00017566163545610202" sigma-channel="0.18932296170455098" sigma-noise="0.3000860077708409" total="0.35481661001908327">
        <stand>3.0742522461906873e-07 1.1254092442870022e-05 0.0 5.8477554145772715e-05 5.910091628659983e-08 0.00016525928034280765 5.910091628659723e-08 0.0</stand>
        <channel-parameters>0.10059155168310281 7.817555957430217e-05 3.78109812402889e-05 0.11361417407993701 0.11320922915326656 4.386162334524821e-08 7.681233725151007e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="7.189315645895508e-05" sigma-channel="0.1689645675765207" sigma-noise="0.2990159518136188" total="0.34345242713358565">
        <stand>7.651089236081007e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.585058304687768e-08 1.822609134751202e-05 3.585058304685101e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 3.3037027090599074e-05 0.09872822020885953 0.07526546502955135 0.07114641621057109 2.853522578531513e-08 0.00010237702533938929</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.00022985091303357093" sigma-channel="0.17366736911423128" sigma-noise="0.34422809656423803" total="0.38555594975403923">
        <stand>1.9892371582721126e-06 1.3093546323847765e-08 0.0 5.407788780320013e-10 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 2.6381816845868826e-07 7.716497485557685e-05 0.10435110505495407 0.10405541987127213 8.843722768049802e-05 7.217545531696074e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="2.738003301428518e-05" sigma-channel="0.19370384099712348" sigma-noise="0.3302689828720116" total="0.3828822009626697">
        <stand>1.2204331998208914e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.344065890448428e-08 1.3694130240491077e-05 2.3440658904478048e-08 0.0</stand>
        <channel-parameters>0.10358053792969352 0.00012253363453048667 0.11303250770988367 0.08142653160444237 0.08593955452018343 1.9399766940615397e-08 1.6890840947572167e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.00023625225764113626" sigma-channel="0.18932296673782797" sigma-noise="0.3000860077708409" total="0.35481664787518513">
        <stand>3.0742522461906873e-07 1.6098795074049058e-09 0.0 3.8476296066639664e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.10059155168310281 1.2915466901715552e-05 3.78109812402889e-05 0.11361417407993701 0.11320922915326656 8.861423311517722e-05 7.679904570482272e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.411178551577432e-05" sigma-channel="0.16896590013338586" sigma-noise="0.2990159518136188" total="0.3434530794373156">
        <stand>1.3186212108923668e-06 1.9641736192799624e-05 0.0 1.3212087875223348e-05 3.5850583046888e-08 4.509764752229359e-05 1.8226091347511997e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00012348171961640815 0.09866990986495477 0.07526467902244809 0.07123122339596209 1.4507034128437018e-05 2.120406734202927e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0001969019644060387" sigma-channel="0.17366737943847757" sigma-noise="0.34422809656423803" total="0.3855559361696434">
        <stand>3.848291369724828e-07 1.5296474410763365e-10 0.0 4.628983843075477e-08 0.00011939408060042542 1.4060399958026777e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09188934965130245 6.423662947688846e-06 5.3858116034877e-05 0.10435113374694678 0.10405540663487815 0.00011550814471993704 5.5257345187633864e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.000228338421114375" sigma-channel="0.19370047076197994" sigma-noise="0.3302689828720116" total="0.38288056304696416">
        <stand>1.5676717442356598e-06 3.7394261499758883e-06 0.0 6.94468514373829e-05 2.3440658904515285e-08 0.0002170520645543435 1.369413024049104e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 2.1626019959107886e-05 0.11312012047765888 0.0813314976996152 0.08590672014265889 1.1333424380370468e-05 7.210315548583597e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.00020389198309277054" sigma-channel="0.1893229788021805" sigma-noise="0.3000860077708409" total="0.3548166342412836">
        <stand>2.9909658049777397e-06 1.0883407287583089e-08 0.0 5.691434577570013e-09 0.00011940238353509269 2.2114901827591716e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.10059155168310281 2.3317607360522987e-05 7.811139709457265e-05 0.1136141499494212 0.11320923196082266 0.00012262560280107697 5.5502143953124565e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00017082781127086626" sigma-channel="0.16896589082566038" sigma-noise="0.2990159518136188" total="0.34345311307899723">
        <stand>1.3186212108923668e-06 1.1687031903284808e-05 0.0 2.810018082892204e-05 8.440305727071502e-05 0.0001294508551017485 6.612711623194293e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 7.928089788330803e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 5.263379370272228e-05 6.088224896349258e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.00016746912304987374" sigma-channel="0.17366738040250573" sigma-noise="0.34422809656423803" total="0.3855559226960652">
        <stand>3.848291369724828e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353832595e-08 1.4105128377916473e-05 0.0001558962604871939 0.0</stand>
        <channel-parameters>0.09188934965130245 5.8627042609608265e-05 5.3858116034877e-05 0.10435113374694678 0.10405540663487815 0.00011547501361801237 2.7214830585799573e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00018778686280444338" sigma-channel="0.1937004894342404" sigma-noise="0.3302689828720116" total="0.38288055045703645">
        <stand>1.5676717442356598e-06 1.1695239110924351e-05 0.0 2.8128824916164198e-05 8.435552454405053e-05 0.00013263115509464196 9.81150397001926e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 6.703078175074133e-05 0.11312012047765888 0.0813314976996152 0.08590672014265889 8.120116893085034e-05 4.4066907943566686e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.000175608545568348" sigma-channel="0.18932297385195518" sigma-noise="0.3000860077708409" total="0.3548166164744128">
        <stand>2.9909658049777397e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.860867581577954e-08 2.1523892664725937e-06 0.0001651715707507053 0.0</stand>
        <channel-parameters>0.10059155168310281 4.195915928310962e-05 7.811139709457265e-05 0.1136141499494212 0.11320923196082266 0.00012258174117773174 1.2802912727519653e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0002255724962317377" sigma-channel="0.16896588722026823" sigma-noise="0.2990159518136188" total="0.3434531428973796">
        <stand>1.3186212108923668e-06 3.7255671484673943e-06 0.0 6.944755959485998e-05 3.585058304689834e-08 0.00021380406268120346 1.8226091347511987e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 3.504251119357378e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 1.450703412843701e-05 0.00010052669810826458</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.00019690836819610252" sigma-channel="0.17366737943746643" sigma-noise="0.34422809656423803" total="0.38555593617245837">
        <stand>3.848291369724828e-07 1.2237584299966524e-08 0.0 1.6470891837631246e-08 0.00011939408060042542 1.4149856797806168e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09188934965130245 6.353868835819126e-06 5.3858116034877e-05 0.10435113374694678 0.10405540663487815 0.00011550814471993704 5.52622365989078e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.5439654425688644e-05" sigma-channel="0.19370048941452242" sigma-noise="0.3302689828720116" total="0.38288050840999194">
        <stand>1.5676717442356598e-06 1.9646631787801367e-05 0.0 1.316624513091521e-05 2.3440658904504955e-08 4.821024563494037e-05 1.369413024049105e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 0.00011241031646045362 0.11312012047765888 0.0813314976996152 0.08590672014265889 1.1333424380370478e-05 1.6015098822646736e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.00020389073777978052" sigma-channel="0.18932297880574622" sigma-noise="0.3000860077708409" total="0.3548166342424706">
        <stand>2.9909658049777397e-06 5.488572845058291e-09 0.0 3.370917628014143e-08 0.00011940238353509269 2.093288350186016e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.10059155168310281 2.3348895335748894e-05 7.811139709457265e-05 0.1136141499494212 0.11320923196082266 0.00012262560280107697 5.550115352078422e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00018797253689790277" sigma-channel="0.16896590232501016" sigma-noise="0.2990159518136188" total="0.34345312769166025">
        <stand>1.3186212108923668e-06 1.1680271437982209e-05 0.0 2.813529089071458e-05 8.440305727071502e-05 0.00012945085510174853 0.00010257929892696694 0.0</stand>
        <channel-parameters>0.08986127804837768 7.92433329266739e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 8.164786195959632e-05 6.0848516486801255e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0001675619731639162" sigma-channel="0.17366738523009922" sigma-noise="0.34422809656423803" total="0.38555592491091734">
        <stand>3.848291369724828e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353834059e-08 1.4105128377916473e-05 0.0001559857173269733 0.0</stand>
        <channel-parameters>0.09188934965130245 7.140457439311625e-05 5.3858116034877e-05 0.10435113374694678 0.10405540663487815 0.00011554127582186171 3.210624185971953e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.0001750451677612131" sigma-channel="0.19370048124604253" sigma-noise="0.3302689828720116" total="0.38288054027734597">
        <stand>1.5676717442356598e-06 1.169081882685291e-05 0.0 2.8151781390303507e-05 8.435552454405053e-05 0.00013263115509464193 7.072677921921053e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 6.700555466882019e-05 0.11312012047765888 0.0813314976996152 0.08590672014265889 5.853432017010941e-05 4.405134636491601e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00017573178748008365" sigma-channel="0.18932299000279726" sigma-noise="0.3000860077708409" total="0.3548166251531932">
        <stand>2.9909658049777397e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815764922e-08 2.1523892664725937e-06 0.00016528977258327846 0.0</stand>
        <channel-parameters>0.10059155168310281 8.862566197938151e-05 7.811139709457265e-05 0.1136141499494212 0.11320923196082266 0.0001226694644244222 1.3793345067871237e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.00022557249623173767" sigma-channel="0.16896588436524668" sigma-noise="0.2990159518136188" total="0.3434531414928176">
        <stand>1.318621210892367e-06 3.7255671484673943e-06 0.0 6.944755959485995e-05 3.5850583046877666e-08 0.00021380406268120344 1.822609134751198e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 1.6222672411365467e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 1.4507034128437008e-05 0.00010052669810826456</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.00019690836819610252" sigma-channel="0.17366737958035305" sigma-noise="0.34422809656423803" total="0.3855559362368193">
        <stand>3.848291369724827e-07 1.223758429996717e-08 0.0 1.6470891837619216e-08 0.00011939408060042542 1.4149856797806182e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09188934965130245 9.486893018317077e-06 5.3858116034894595e-05 0.10435113374694678 0.10405540663487815 0.00011550814471993704 5.526223659890778e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.543965442568868e-05" sigma-channel="0.1937004964127962" sigma-noise="0.3302689828720116" total="0.3828805119504413">
        <stand>1.5676717442356596e-06 1.9646631787801367e-05 0.0 1.3166245130915218e-05 2.344065890450495e-08 4.82102456349404e-05 1.3694130240491053e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 0.00012388388681304146 0.11312012047765888 0.0813314976996152 0.08590672014265889 1.133342438037048e-05 1.6015098822646746e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.00020389073777978052" sigma-channel="0.1893229773659662" sigma-noise="0.3000860077708409" total="0.35481663347423315">
        <stand>2.9909658049777397e-06 5.488572845058937e-09 0.0 3.370917628015346e-08 0.00011940238353509269 2.0932883501859985e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.10059155168310281 6.343473725926557e-08 7.811139709459197e-05 0.1136141499494212 0.11320923196082266 0.00012262560280107697 5.550115352078421e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.0001708278112708663" sigma-channel="0.16896588304325783" sigma-noise="0.2990159518136188" total="0.3434531092503508">
        <stand>1.318621210892367e-06 1.1687031903284812e-05 0.0 2.8100180828922063e-05 8.440305727071501e-05 0.0001294508551017485 6.612711623194296e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 6.04610591010997e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 5.26337937027223e-05 6.088224896349258e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.00016746912304987374" sigma-channel="0.17366738647251076" sigma-noise="0.34422809656423803" total="0.38555592543020006">
        <stand>3.848291369724827e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353831135e-08 1.4105128377916473e-05 0.0001558962604871939 0.0</stand>
        <channel-parameters>0.09188934965130245 7.446780446374448e-05 5.3858116034894595e-05 0.10435113374694678 0.10405540663487815 0.00011547501361801237 2.7214830585800844e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.0001877868628044434" sigma-channel="0.1937004937445227" sigma-noise="0.3302689828720116" total="0.382880552637622">
        <stand>1.5676717442356596e-06 1.169523911092435e-05 0.0 2.8128824916164198e-05 8.435552454405056e-05 0.00013263115509464196 9.811503970019264e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 7.850435210332917e-05 0.11312012047765888 0.0813314976996152 0.08590672014265889 8.120116893085038e-05 4.40669079435667e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.000175608545568348" sigma-channel="0.18932298048839363" sigma-noise="0.3000860077708409" total="0.35481662001548225">
        <stand>2.9909658049777397e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.8608675815794158e-08 2.152389266472591e-06 0.0001651715707507053 0.0</stand>
        <channel-parameters>0.10059155168310281 6.53714893561178e-05 7.811139709459197e-05 0.1136141499494212 0.11320923196082266 0.00012258174117773174 1.2802912727516923e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.4111785515774284e-05" sigma-channel="0.16896588742778687" sigma-noise="0.2990159518136188" total="0.3434530731866426">
        <stand>1.318621210892367e-06 1.9641736192799624e-05 0.0 1.3212087875223338e-05 3.585058304686733e-08 4.509764752229356e-05 1.822609134751197e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00010466188083419983 0.09866990986495477 0.07526467902244809 0.07123122339596209 1.4507034128436998e-05 2.1204067342029257e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0001969019644060387" sigma-channel="0.17366737957499803" sigma-noise="0.34422809656423803" total="0.38555593623113676">
        <stand>3.848291369724827e-07 1.5296474411103784e-10 0.0 4.6289838430752485e-08 0.00011939408060042542 1.4060399958026761e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09188934965130245 9.417098906447373e-06 5.3858116034894595e-05 0.10435113374694678 0.10405540663487815 0.00011550814471993704 5.525734518763389e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.00022833842111437503" sigma-channel="0.19370047238277657" sigma-noise="0.3302689828720116" total="0.38288056386693026">
        <stand>1.5676717442356596e-06 3.7394261499758883e-06 0.0 6.944685143738293e-05 2.3440658904515278e-08 0.00021705206455434353 1.3694130240491063e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 3.3099590311695714e-05 0.11312012047765888 0.0813314976996152 0.08590672014265889 1.133342438037049e-05 7.210315548583597e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.00020389198309277054" sigma-channel="0.18932297736626963" sigma-noise="0.3000860077708409" total="0.3548166334751106">
        <stand>2.9909658049777397e-06 1.0883407287586492e-08 0.0 5.691434577567734e-09 0.00011940238353509269 2.2114901827591834e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.10059155168310281 9.472271248518683e-08 7.811139709459197e-05 0.1136141499494212 0.11320923196082266 0.00012262560280107697 5.550214395312458e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00018797253689790275" sigma-channel="0.1689658945467922" sigma-noise="0.2990159518136188" total="0.3434531238650723">
        <stand>1.318621210892367e-06 1.1680271437982212e-05 0.0 2.813529089071456e-05 8.440305727071501e-05 0.0001294508551017485 0.00010257929892696691 0.0</stand>
        <channel-parameters>0.08986127804837768 6.042349414446559e-05 0.09866990986495477 0.07526467902244809 0.07123122339596209 8.16478619595963e-05 6.084851648680124e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0001675619731639162" sigma-channel="0.17366737943950128" sigma-noise="0.34422809656423803" total="0.38555592230263686">
        <stand>3.848291369724827e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353829673e-08 1.4105128377916473e-05 0.0001559857173269733 0.0</stand>
        <channel-parameters>0.09188934965130245 5.556381253898004e-05 5.3858116034894595e-05 0.10435113374694678 0.10405540663487815 0.00011554127582186171 3.2106241859691183e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00017504516776121313" sigma-channel="0.19370048555483071" sigma-noise="0.3302689828720116" total="0.3828805424571756">
        <stand>1.5676717442356596e-06 1.1690818826852905e-05 0.0 2.8151781390303507e-05 8.435552454405056e-05 0.000132631155094642 7.07267792192105e-05 0.0</stand>
        <channel-parameters>0.10358053792969352 7.8479125021408e-05 0.11312012047765888 0.0813314976996152 0.08590672014265889 5.85343201701094e-05 4.405134636491603e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.00017573178748008365" sigma-channel="0.18932298049066829" sigma-noise="0.3000860077708409" total="0.3548166200777132">
        <stand>2.9909658049777397e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815808776e-08 2.152389266472591e-06 0.00016528977258327846 0.0</stand>
        <channel-parameters>0.10059155168310281 6.521333190637333e-05 7.811139709459197e-05 0.1136141499494212 0.11320923196082266 0.0001226694644244222 1.3793345067901154e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.00020841705427942378" sigma-channel="0.1718775000339887" sigma-noise="0.2990159518136188" total="0.34489485049012647">
        <stand>2.5459939940672213e-06 7.953118905131169e-06 0.0 4.1341773929390615e-05 8.435320757945492e-05 0.00012948670568479538 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08986127804837768 4.408069241358581e-05 4.1935261258566265e-05 0.10650489030023014 0.100615692259202 0.00010612274648795966 3.968718350978032e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0001403297523410963" sigma-channel="0.17062176215760166" sigma-noise="0.34422809656423803" total="0.38419368537033893">
        <stand>2.7249562998547042e-06 1.6543159146229663e-05 0.0 3.976664650167427e-05 4.472841988970333e-08 0.00013349920897834188 2.812635468053671e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 9.28726325227713e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585581715e-05 2.0833669644223576e-06 6.178814080286492e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0002115771808268975" sigma-channel="0.1968207840416928" sigma-noise="0.3302689828720116" total="0.3844685511755197">
        <stand>1.9232941231933906e-06 7.956849553701249e-06 0.0 4.12987347311809e-05 8.442090945970157e-05 0.00013260771443573743 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.10358053792969352 4.376005043560101e-05 3.1409400542161386e-05 0.11513250481994522 0.12146597597041853 0.00011189793126917719 2.803179469211047e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="0.00012672942735807461" sigma-channel="0.18714306036666187" sigma-noise="0.3000860077708409" total="0.3536582434548769">
        <stand>1.425233159052797e-06 1.6535569447774494e-05 0.0 3.9814803382548836e-05 5.9100916286585214e-08 0.00011724999426862006 2.1262835998166137e-05 0.0</stand>
        <channel-parameters>0.10059155168310281 0.0001020430629660048 0.15780951600011356 8.345772625664536e-05 2.891067248896698e-05 1.5780169960154167e-05 5.4501156785216136e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00020843288260961139" sigma-channel="0.17187750003838015" sigma-noise="0.2990159518136188" total="0.34489485050188023">
        <stand>2.5459939940672213e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071501e-05 0.0001294508551017485 0.00013336447271311701 0.0</stand>
        <channel-parameters>0.08986127804837768 4.4054575662737424e-05 4.1935261258566265e-05 0.10650489030023014 0.100615692259202 0.000106151281713745 3.965887848946975e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.00013038339278982402" sigma-channel="0.1706217750618173" sigma-noise="0.34422809656423803" total="0.3841936875969111">
        <stand>2.7249562998547042e-06 1.653289954198948e-05 0.0 3.981992912686594e-05 6.408444353832595e-08 1.410512837791647e-05 0.0001222067160684791 0.0</stand>
        <channel-parameters>0.09188934965130245 9.281337869498064e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585581715e-05 9.052059464492039e-05 6.528361021274926e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.00021159006806113144" sigma-channel="0.19682078481085072" sigma-noise="0.3302689828720116" total="0.38446855157636656">
        <stand>1.9232941231933906e-06 7.956521011107348e-06 0.0 4.1346379007183954e-05 8.435552454405056e-05 0.00013263115509464196 0.00013522925251358578 0.0</stand>
        <channel-parameters>0.10358053792969352 4.705943003028802e-05 3.1409400542161386e-05 0.11513250481994522 0.12146597597041853 0.00011191733103611782 2.8010072125680646e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00010722767096477468" sigma-channel="0.18714306593194766" sigma-noise="0.3000860077708409" total="0.35365823994928197">
        <stand>1.425233159052797e-06 1.653269443548485e-05 0.0 3.982973458249227e-05 2.8608675815779536e-08 2.152389266472595e-06 9.813954753692655e-05 0.0</stand>
        <channel-parameters>0.10059155168310281 0.0001020263889949588 0.15780951600011356 8.345772625664536e-05 2.891067248896698e-05 7.283406315502307e-05 1.0004985339485796e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.00020836815358754593" sigma-channel="0.17187750009352715" sigma-noise="0.2990159518136188" total="0.3448948504902505">
        <stand>2.5459939940672213e-06 7.96305013920106e-06 0.0 4.131787354069269e-05 8.435320757945494e-05 0.00012941500451870165 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08986127804837768 4.4358516009248545e-05 4.1935261258566265e-05 0.10650489030023014 0.100615692259202 0.00010612274648795966 3.963544725645499e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="0.00011384533311169134" sigma-channel="0.17062175789091244" sigma-noise="0.34422809656423803" total="0.3841936747146983">
        <stand>2.7249562998547042e-06 1.6531074526673808e-05 0.0 3.9829407231942674e-05 4.4728419889703324e-08 0.00010528895222250897 2.812635468053685e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 9.28028384109016e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585581715e-05 2.083366964422368e-06 4.873144098367676e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.00021160937362031096" sigma-channel="0.19682078479799" sigma-noise="0.3302689828720116" total="0.38446855158040794">
        <stand>1.9232941231933906e-06 7.950356084124235e-06 0.0 4.131436183711724e-05 8.442090945970155e-05 0.00013265459575354646 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.10358053792969352 4.7024246065744734e-05 3.1409400542161386e-05 0.11513250481994522 0.12146597597041853 0.00011189793126917719 2.8056261971078755e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.00013071456529024328" sigma-channel="0.18714306097716335" sigma-noise="0.3000860077708409" total="0.35365824522841405">
        <stand>1.425233159052797e-06 1.654096428221702e-05 0.0 3.978678564084628e-05 5.9100916286585214e-08 0.0001215547728015653 2.126283599816612e-05 0.0</stand>
        <channel-parameters>0.10059155168310281 0.00010207435094123072 0.15780951600011356 8.345772625664536e-05 2.891067248896698e-05 1.5780169960154154e-05 5.650214068869265e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00020838265393392915" sigma-channel="0.17187750008652294" sigma-noise="0.2990159518136188" total="0.34489485049552066">
        <stand>2.5459939940672213e-06 7.958349977035385e-06 0.0 4.129346353684157e-05 8.4403057270715e-05 0.0001294508551017485 0.00013329277154702323 0.0</stand>
        <channel-parameters>0.08986127804837768 4.433239925840016e-05 4.1935261258566265e-05 0.10650489030023014 0.100615692259202 0.00010609421126217432 3.9710614742795084e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.00012511344177555043" sigma-channel="0.17062177292860722" sigma-noise="0.34422809656423803" total="0.3841936848972311">
        <stand>2.7249562998547042e-06 1.654133413091399e-05 0.0 3.9776124606751004e-05 6.408444353832597e-08 1.4105128377916441e-05 0.00011658144513237175 0.0</stand>
        <channel-parameters>0.09188934965130245 9.286209223869224e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585581715e-05 8.635386071607566e-05 6.528338797913223e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00021155729960835678" sigma-channel="0.19682078403888115" sigma-noise="0.3302689828720116" total="0.38446855116314005">
        <stand>1.9232941231933906e-06 7.963014480684362e-06 0.0 4.1330751901247616e-05 8.435552454405056e-05 0.00013263115509464196 0.00013518237119577675 0.0</stand>
        <channel-parameters>0.10358053792969352 4.379523440014429e-05 3.1409400542161386e-05 0.11513250481994522 0.12146597597041853 0.00011187853150223655 2.803453940464893e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00014713554260673773" sigma-channel="0.187143080911353" sigma-noise="0.3000860077708409" total="0.353658262227397">
        <stand>1.425233159052797e-06 1.6543839294506663e-05 0.0 3.977185444090285e-05 2.860867581577953e-08 2.1523892664726246e-06 0.00014066521953325878 0.0</stand>
        <channel-parameters>0.10059155168310281 0.00010209102491227672 0.15780951600011356 8.345772625664536e-05 2.891067248896698e-05 0.00010439440307533136 1.0004853695279264e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.00020836815358754593" sigma-channel="0.1718775059809369" sigma-noise="0.2990159518136188" total="0.3448948534242267">
        <stand>2.5459939940672213e-06 7.963050139201062e-06 0.0 4.131787354069269e-05 8.435320757945492e-05 0.00012941500451870162 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08986127804837768 6.317835479145687e-05 4.193526125856626e-05 0.10650489030023017 0.100615692259202 0.00010612274648795966 3.963544725645496e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="0.0001138453331116913" sigma-channel="0.17062175001030655" sigma-noise="0.34422809656423803" total="0.3841936712148936">
        <stand>2.7249562998547042e-06 1.6531074526673808e-05 0.0 3.9829407231942654e-05 4.4728419889688706e-08 0.00010528895222250893 2.812635468053652e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 7.696207655676539e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585579167e-05 2.0833669644223436e-06 4.8731440983676745e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.00021160937362031099" sigma-channel="0.1968207878736682" sigma-noise="0.3302689828720116" total="0.3844685531549383">
        <stand>1.9232941231933906e-06 7.950356084124231e-06 0.0 4.131436183711724e-05 8.442090945970157e-05 0.00013265459575354646 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.10358053792969352 5.8497816418332555e-05 3.140940054218908e-05 0.11513250481994522 0.12146597597041851 0.00011189793126917719 2.8056261971078755e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0001307145652902432" sigma-channel="0.1871430496717489" sigma-noise="0.3000860077708409" total="0.35365823924600065">
        <stand>1.4252331590527977e-06 1.654096428221702e-05 0.0 3.978678564084626e-05 5.910091628657059e-08 0.00012155477280156525 2.1262835998166158e-05 0.0</stand>
        <channel-parameters>0.10059155168310281 7.866202086822257e-05 0.15780951600011356 8.345772625664536e-05 2.8910672488939256e-05 1.578016996015418e-05 5.650214068869264e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.0002084328826096114" sigma-channel="0.17187749624494092" sigma-noise="0.2990159518136188" total="0.3448948486114291">
        <stand>2.5459939940672213e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071502e-05 0.0001294508551017485 0.00013336447271311704 0.0</stand>
        <channel-parameters>0.08986127804837768 2.5234736880529088e-05 4.193526125856626e-05 0.10650489030023017 0.100615692259202 0.00010615128171374502 3.9658878489469746e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.000130383392789824" sigma-channel="0.17062176718023364" sigma-noise="0.34422809656423803" total="0.38419368409667193">
        <stand>2.7249562998547042e-06 1.6532899541989484e-05 0.0 3.9819929126865926e-05 6.408444353831135e-08 1.4105128377916475e-05 0.00012220671606847906 0.0</stand>
        <channel-parameters>0.09188934965130245 7.697261684084444e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585579167e-05 9.052059464492036e-05 6.528361021274928e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00021159006806113144" sigma-channel="0.19682078788857996" sigma-noise="0.3302689828720116" total="0.3844685531519469">
        <stand>1.9232941231933906e-06 7.956521011107346e-06 0.0 4.134637900718397e-05 8.435552454405053e-05 0.00013263115509464196 0.00013522925251358578 0.0</stand>
        <channel-parameters>0.10358053792969352 5.853300038287585e-05 3.140940054218908e-05 0.11513250481994522 0.12146597597041851 0.00011191733103611782 2.8010072125680646e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00010722767096477465" sigma-channel="0.18714305463253375" sigma-noise="0.3000860077708409" total="0.3536582339700436">
        <stand>1.4252331590527977e-06 1.653269443548485e-05 0.0 3.982973458249226e-05 2.8608675815794168e-08 2.15238926647259e-06 9.813954753692653e-05 0.0</stand>
        <channel-parameters>0.10059155168310281 7.861405892195068e-05 0.15780951600011356 8.345772625664536e-05 2.8910672488939256e-05 7.283406315502304e-05 1.0004985339485768e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0002084170542794238" sigma-channel="0.17187749623768978" sigma-noise="0.2990159518136188" total="0.34489484859825026">
        <stand>2.5459939940672213e-06 7.953118905131169e-06 0.0 4.134177392939062e-05 8.435320757945491e-05 0.0001294867056847954 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08986127804837768 2.5260853631377497e-05 4.193526125856626e-05 0.10650489030023017 0.100615692259202 0.00010612274648795966 3.968718350978033e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.00014032975234109634" sigma-channel="0.17062175427051623" sigma-noise="0.34422809656423803" total="0.3841936818676567">
        <stand>2.7249562998547042e-06 1.6543159146229663e-05 0.0 3.976664650167429e-05 4.472841988968871e-08 0.00013349920897834193 2.812635468053666e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 7.70318706686351e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585579167e-05 2.0833669644223538e-06 6.178814080286493e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0002115771808268975" sigma-channel="0.1968207818251453" sigma-noise="0.3302689828720116" total="0.3844685500408037">
        <stand>1.9232941231933906e-06 7.956849553701249e-06 0.0 4.1298734731180895e-05 8.442090945970158e-05 0.00013260771443573743 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.10358053792969352 3.228648008301318e-05 3.140940054218908e-05 0.11513250481994522 0.12146597597041851 0.00011189793126917719 2.803179469211048e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="0.00012672942735807467" sigma-channel="0.18714304906516166" sigma-noise="0.3000860077708409" total="0.3536582374745348">
        <stand>1.4252331590527977e-06 1.6535569447774494e-05 0.0 3.981480338254885e-05 5.910091628657059e-08 0.00011724999426862012 2.126283599816614e-05 0.0</stand>
        <channel-parameters>0.10059155168310281 7.863073289299665e-05 0.15780951600011356 8.345772625664536e-05 2.8910672488939256e-05 1.5780169960154167e-05 5.450115678521616e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00020838265393392913" sigma-channel="0.171877505971073" sigma-noise="0.2990159518136188" total="0.34489485342807175">
        <stand>2.5459939940672213e-06 7.958349977035381e-06 0.0 4.129346353684155e-05 8.440305727071504e-05 0.0001294508551017485 0.0001332927715470232 0.0</stand>
        <channel-parameters>0.08986127804837768 6.315223804060847e-05 4.193526125856626e-05 0.10650489030023017 0.100615692259202 0.00010609421126217432 3.971061474279512e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0001251134417755505" sigma-channel="0.17062176504250084" sigma-noise="0.34422809656423803" total="0.38419368139498344">
        <stand>2.7249562998547042e-06 1.654133413091399e-05 0.0 3.977612460675102e-05 6.408444353831134e-08 1.4105128377916506e-05 0.00011658144513237177 0.0</stand>
        <channel-parameters>0.09188934965130245 7.702133038455604e-05 0.14376408249414843 1.6917263935519603e-05 9.483357585579167e-05 8.635386071607567e-05 6.528338797913253e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00021155729960835678" sigma-channel="0.19682078182028262" sigma-noise="0.3302689828720116" total="0.38446855002737407">
        <stand>1.9232941231933906e-06 7.963014480684367e-06 0.0 4.133075190124763e-05 8.435552454405052e-05 0.00013263115509464196 0.00013518237119577675 0.0</stand>
        <channel-parameters>0.10358053792969352 3.232166404755649e-05 3.140940054218908e-05 0.11513250481994522 0.12146597597041851 0.00011187853150223653 2.8034539404648924e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00014713554260673776" sigma-channel="0.18714306960385382" sigma-noise="0.3000860077708409" total="0.3536582562438801">
        <stand>1.4252331590527977e-06 1.6543839294506663e-05 0.0 3.9771854440902853e-05 2.8608675815794174e-08 2.1523892664725603e-06 0.0001406652195332588 0.0</stand>
        <channel-parameters>0.10059155168310281 7.867869483926854e-05 0.15780951600011356 8.345772625664536e-05 2.8910672488939256e-05 0.00010439440307533139 1.0004853695278965e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="0.12402920550534713" sigma-channel="0.21101793493774995" sigma-noise="0.2990159518136188" total="0.3864225046793788">
        <stand>7.651089236081012e-07 1.1690556285707246e-05 0.12341363262625563 2.8134352423571664e-05 3.489662669046702e-21 9.446852848824106e-05 8.082740526506629e-21 0.012341363262625558</stand>
        <channel-parameters>0.08986127804837767 0.0940990121931279 0.09872822020885953 0.07526546502955135 0.07114641621057112 2.7775925441909843e-21 0.08440930781525638</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="0.25406800939629504" sigma-channel="0.20973349292890228" sigma-noise="0.34422809656423803" total="0.4764784086598176">
        <stand>1.989237158272112e-06 8.876251861589336e-09 1.1614505611999094e-05 2.136148117943584e-08 6.996916624443234e-22 0.2540680091203782 6.996916624443234e-22 1.1614505611999107e-06</stand>
        <channel-parameters>0.09188934965130244 5.8613297113455505e-05 7.716497485555924e-05 0.10435110505495408 0.10405541987127215 5.18273523666753e-22 0.11759163471986364</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="0.12395903078894649" sigma-channel="0.22453293087362228" sigma-noise="0.3302689828720116" total="0.4181608295956795">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.12334383672325745 2.8118508181350178e-05 3.642167207282676e-21 3.615646663061832e-05 3.642167207282676e-21 0.012334383672325745</stand>
        <channel-parameters>0.10358053792969352 0.09659985102232586 0.11303250770988367 0.0814265316044424 0.08593955452018343 1.1136579009576011e-21 0.0596853676533609</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="0.2540949869460732" sigma-channel="0.22314410160350823" sigma-noise="0.3000860077708409" total="0.452116317479698">
        <stand>3.0742522461906894e-07 3.9625500035055585e-09 0.00012392636914212817 9.536225271932573e-09 3.788784621799982e-21 0.2540949564232003 8.042932356599445e-22 1.2392636914212817e-05</stand>
        <channel-parameters>0.10059155168310281 4.3798814169153445e-05 3.781098124030822e-05 0.113614174079937 0.11320922915326655 5.969045689676999e-22 0.11811061063711842</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="0.12402913355381114" sigma-channel="0.21091573065784533" sigma-noise="0.2990159518136188" total="0.3863666792673072">
        <stand>7.651089236081012e-07 1.169055628570725e-05 0.12341358332824341 2.8134352423571664e-05 5.786201597776666e-21 5.801634579321708e-05 3.489662669046702e-21 0.012341358332824336</stand>
        <channel-parameters>0.08986127804837767 0.09398219084158999 0.09872822020885953 0.07526546502955135 0.07114641621057112 9.49665317165555e-22 0.08428392325780987</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="0.2537561886506863" sigma-channel="0.20965260456381316" sigma-noise="0.34422809656423803" total="0.4762766006672506">
        <stand>1.989237158272112e-06 8.876251861588818e-09 0.0001757928911484194 2.136148117943584e-08 3.893386195015603e-21 0.25375612714256396 3.893386195015603e-21 1.7579289114841943e-05</stand>
        <channel-parameters>0.09188934965130244 8.981589802852216e-05 7.716497485555924e-05 0.10435110505495408 0.10405541987127215 2.883897423097841e-21 0.11744728378700636</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="0.12395907419716773" sigma-channel="0.22445262143015537" sigma-noise="0.3302689828720116" total="0.4181177255151959">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.1233438689564261 2.8118508181350178e-05 3.642167207282676e-21 6.354472711160041e-05 3.642167207282676e-21 0.012334386895642608</stand>
        <channel-parameters>0.10358053792969352 0.09646858555840052 0.11303250770988367 0.0814265316044424 0.08593955452018343 3.0143007185919072e-21 0.05959554135993543</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="0.2537644983061847" sigma-channel="0.2230628367657195" sigma-noise="0.3000860077708409" total="0.4518905418421598">
        <stand>3.0742522461906894e-07 3.9625500035053e-09 4.026343373091411e-05 9.53622527192951e-09 8.042932356599445e-22 0.25376449507986626 8.042932356599445e-22 4.026343373091413e-06</stand>
        <channel-parameters>0.10059155168310281 2.2740451909250305e-05 3.781098124030822e-05 0.113614174079937 0.11320922915326655 5.969045689676999e-22 0.11795701255887321</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="0.4961166950306515" sigma-channel="0.5328818333348383" sigma-noise="0.2990159518136188" total="0.7870866298098572">
        <stand>7.651089236081011e-07 1.1690556285707246e-05 0.4936544565574176 2.8134352423571664e-05 1.7941710380702838e-22 0.0003231958399104283 1.7941710380702838e-22 0.049365445655741746</stand>
        <channel-parameters>0.0898612780483777 0.37622081674520474 0.09872822020885953 0.07526546502955134 0.0711464162105711 5.62658849568765e-21 0.33744915442485574</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="1.0158042561166383" sigma-channel="0.5012000153683185" sigma-noise="0.34422809656423803" total="1.1838719206967103">
        <stand>1.989237158272112e-06 8.87625186158891e-09 0.0002927275543442406 2.1361481179435218e-08 2.7987666497772936e-21 1.0158042135147916 2.7987666497772936e-21 2.9272755434424055e-05</stand>
        <channel-parameters>0.09188934965130244 0.000281257089826422 7.716497485555923e-05 0.10435110505495405 0.1040554198712721 2.073094094667012e-21 0.47015001248016863</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="0.4958361713851423" sigma-channel="0.49356530513885405" sigma-noise="0.3302689828720116" total="0.7736522606042068">
        <stand>1.2204331998208916e-06 1.1683972590347712e-05 0.4933753952431664 2.8118508181350178e-05 5.382513114210852e-21 0.0001857082572439464 5.382513114210852e-21 0.04933753952431662</stand>
        <channel-parameters>0.10358053792969352 0.38620250589341554 0.11303250770988363 0.0814265316044424 0.08593955452018343 4.4546316038304045e-21 0.2386067311733054</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="1.0158841646025563" sigma-channel="0.5087508312429886" sigma-noise="0.3000860077708409" total="1.1751168691838725">
        <stand>3.074252246190689e-07 3.962550003505522e-09 0.0002494188185314784 9.536225271932158e-09 5.968982772280076e-21 1.0158841336778002 1.375904914820149e-21 2.494188185314783e-05</stand>
        <channel-parameters>0.10059155168310281 0.00014360771328675908 3.781098124030823e-05 0.113614174079937 0.11320922915326655 1.0211249998234475e-21 0.4722120454311059</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="0.49611662308029175" sigma-channel="0.5327199588831449" sigma-noise="0.2990159518136188" total="0.7869769994911263">
        <stand>7.651089236081011e-07 1.169055628570725e-05 0.4936544072605785 2.8134352423571664e-05 4.7724949612669555e-21 0.00028674365721540433 4.7724949612669555e-21 0.04936544072605783</stand>
        <channel-parameters>0.0898612780483777 0.37610399539366696 0.09872822020885953 0.07526546502955134 0.0711464162105711 3.79866126866222e-21 0.3373237698674092</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="1.0154924353541124" sigma-channel="0.5010646281490378" sigma-noise="0.34422809656423803" total="1.183547054538939">
        <stand>1.989237158272112e-06 8.876251861589169e-09 0.0004569020326974335 2.136148117943675e-08 1.0980466922602488e-20 1.0154923315369773 6.38738906514256e-21 4.569020326974334e-05</stand>
        <channel-parameters>0.09188934965130244 0.0003124596907414887 7.716497485555923e-05 0.10435110505495405 0.1040554198712721 4.731247798862175e-21 0.4700056615473114</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="0.49583621479259393" sigma-channel="0.49341917202059477" sigma-noise="0.3302689828720116" total="0.7735590683746456">
        <stand>1.2204331998208916e-06 1.1683972590347712e-05 0.4933754274755679 2.8118508181350178e-05 7.894352567509249e-22 0.00021309651772492854 1.5071036719790386e-21 0.04933754274755678</stand>
        <channel-parameters>0.10358053792969352 0.3860712404294901 0.11303250770988363 0.0814265316044424 0.08593955452018343 6.533459685617927e-22 0.23851690487987995</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="1.0155536759469745" sigma-channel="0.5086082623715079" sigma-noise="0.3000860077708409" total="1.1747694434831961">
        <stand>3.074252246190689e-07 3.962550003505263e-09 8.523292311337789e-05 9.536225271929097e-09 3.217172942639778e-21 1.0155536723344663 3.217172942639778e-21 8.523292311337785e-06</stand>
        <channel-parameters>0.10059155168310281 0.00012254935102685595 3.781098124030823e-05 0.113614174079937 0.11320922915326655 2.3876182758707997e-21 0.4720584473528606</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="1.4883500097476137" sigma-channel="1.5253713602397234" sigma-noise="0.2990159518136188" total="2.1520581027459063">
        <stand>7.651089236081009e-07 1.169055628570725e-05 1.4809633203704076 2.8134352423571675e-05 9.150272294158448e-21 0.0009331353370362607 9.257922556442665e-21 0.14809633203704076</stand>
        <channel-parameters>0.08986127804837768 1.1285456288840765 0.09872822020885957 0.07526546502955132 0.07114641621057108 7.368831633946261e-21 1.0122220787171206</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="3.047100938641426" sigma-channel="1.4209585627454564" sigma-noise="0.34422809656423803" total="3.379710098480834">
        <stand>1.989237158272111e-06 8.87625186158993e-09 0.0010423738127908382 2.136148117943369e-08 2.3506443990967705e-22 3.0471007585665597 1.3414231901822357e-22 0.00010423738127908381</stand>
        <channel-parameters>0.09188934965130244 0.0008749738703943325 7.716497485555923e-05 0.10435110505495405 0.1040554198712721 9.936149890300648e-23 1.4103056865076486</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="1.4875085545646813" sigma-channel="1.375448417148599" sigma-noise="0.3302689828720116" total="2.0527098307327822">
        <stand>1.2204331998208914e-06 1.1683972590347705e-05 1.4801262179651737 2.8118508181350175e-05 9.150272294158448e-21 0.0005845130322128212 9.257922556442665e-21 0.1480126217965173</stand>
        <channel-parameters>0.10358053792969354 1.1584762522163208 0.11303250770988371 0.08142653160444238 0.08593955452018343 9.087448471814026e-21 0.7157303672264909</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="3.0473219962200684" sigma-channel="1.4290787664759474" sigma-noise="0.3000860077708409" total="3.379125490640873">
        <stand>3.0742522461906883e-07 3.962550003504585e-09 0.0005840538876120435 9.536225271933955e-09 9.654882898615716e-22 3.0473219396900673 1.1807888144300056e-21 5.8405388761204334e-05</stand>
        <channel-parameters>0.10059155168310277 0.000409764777600374 3.781098124030822e-05 0.11361417407993692 0.11320922915326646 8.763199876235454e-22 1.4164825382150728</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="1.4883499378073157" sigma-channel="1.525201726173317" sigma-noise="0.2990159518136188" total="2.1519378202755095">
        <stand>7.651089236081009e-07 1.169055628570725e-05 1.4809632710835805 2.8134352423571675e-05 1.0872676490705921e-20 0.0008966831543412367 1.1410927802127005e-20 0.148096327108358</stand>
        <channel-parameters>0.08986127804837768 1.1284288075325384 0.09872822020885957 0.07526546502955132 0.07114641621057108 8.054304344080798e-21 1.0120966941596738</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="3.0467891178655564" sigma-channel="1.4208153136739574" sigma-noise="0.34422809656423803" total="3.379368737912251">
        <stand>1.989237158272111e-06 8.876251861589796e-09 0.0012065149483341839 2.1361481179432898e-08 2.314901147947714e-21 3.0467888765887463 3.906527096173345e-22 0.00012065149483341835</stand>
        <channel-parameters>0.09188934965130244 0.0009061764713093994 7.716497485555923e-05 0.10435110505495405 0.1040554198712721 2.8936311122536995e-22 1.4101613355747913</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="1.4875085979655542" sigma-channel="1.375291116410858" sigma-noise="0.3302689828720116" total="2.0526044638330556">
        <stand>1.2204331998208914e-06 1.1683972590347705e-05 1.4801262501910288 2.8118508181350188e-05 8.719671245021581e-21 0.0006119012926938036 9.79617386786375e-21 0.14801262501910284</stand>
        <channel-parameters>0.10358053792969354 1.1583449867523958 0.11303250770988371 0.08142653160444238 0.08593955452018343 8.107429518971336e-21 0.7156405409330651</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="3.046991507569065" sigma-channel="1.4289265165076936" sigma-noise="0.3000860077708409" total="3.378763064915422">
        <stand>3.0742522461906883e-07 3.962550003504693e-09 0.00041990133732252514 9.536225271935387e-09 3.286697070365002e-21 3.046991478346732 3.286697070365002e-21 4.1990133732252515e-05</stand>
        <channel-parameters>0.10059155168310277 0.0003887064153404709 3.781098124030822e-05 0.11361417407993692 0.11320922915326646 2.4392154641259377e-21 1.4163289401368269</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="2.9766999828726672" sigma-channel="3.0365879870082755" sigma-noise="0.2990159518136188" total="4.262747931829433">
        <stand>7.651089236081009e-07 1.169055628570725e-05 2.9619266160805036 2.8134352423571668e-05 1.0119124654716402e-20 0.0018480445827250098 9.257922556442665e-21 0.2961926616080503</stand>
        <channel-parameters>0.08986127804837771 2.257032847092384 0.09872822020885952 0.07526546502955135 0.07114641621057112 7.368831633946261e-21 2.0243814651555176</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="6.094045965237318" sigma-channel="2.8258812473523336" sigma-noise="0.34422809656423803" total="6.726179750276308">
        <stand>1.989237158272112e-06 8.8762518615897e-09 0.002166874469345897 2.1361481179433974e-08 1.507944689653134e-21 6.094045576144214 2.6920975747795215e-21 0.0002166874469345897</stand>
        <channel-parameters>0.09188934965130242 0.0017655490412461987 7.716497485555923e-05 0.10435110505495403 0.10405541987127209 1.9940824952258544e-21 2.8205391975488685</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="2.9750171302781245" sigma-channel="2.730281522565412" sigma-noise="0.3302689828720116" total="4.051449335602965">
        <stand>1.2204331998208919e-06 1.1683972590347705e-05 2.960252452054324 2.811850818135017e-05 9.903824130147969e-21 0.0011827201946661334 8.396720458168929e-21 0.2960252452054323</stand>
        <channel-parameters>0.1035805379296935 2.3168868717006794 0.11303250770988361 0.08142653160444235 0.08593955452018338 8.37470741520116e-21 1.4314158213062684</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="6.094478746430992" sigma-channel="2.839207603976522" sigma-noise="0.3000860077708409" total="6.730068545062303">
        <stand>3.0742522461906894e-07 3.962550003504706e-09 0.0010859752201732202 9.536225271934815e-09 5.853483011704301e-22 6.094478648708467 1.2312498748757322e-21 0.000108597522017322</stand>
        <channel-parameters>0.10059155168310284 0.0008090003740707965 3.781098124030822e-05 0.11361417407993701 0.11320922915326656 9.137695597442098e-22 2.832888277391022</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="2.976699910966334" sigma-channel="3.036417566904779" sigma-noise="0.2990159518136188" total="4.262626483753171">
        <stand>7.651089236081009e-07 1.1690556285707248e-05 2.961926566827472 2.8134352423571675e-05 1.1195627277558573e-20 0.0018115924000299856 1.0334425179284836e-20 0.29619265668274714</stand>
        <channel-parameters>0.08986127804837771 2.2569160257408454 0.09872822020885952 0.07526546502955135 0.07114641621057112 7.540199811479896e-21 2.0242560805980716</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="6.093734144419409" sigma-channel="2.825737188982578" sigma-noise="0.34422809656423803" total="6.725836711259526">
        <stand>1.989237158272112e-06 8.876251861589773e-09 0.002330903052904147 2.1361481179433543e-08 3.0133663262839818e-21 6.093733694166398 1.6139129165891602e-21 0.00023309030529041465</stand>
        <channel-parameters>0.09188934965130242 0.0017967516421612654 7.716497485555923e-05 0.10435110505495403 0.10405541987127209 1.1954527673659526e-21 2.8203948466160105</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="2.9750171736567905" sigma-channel="2.730123038572837" sigma-noise="0.3302689828720116" total="4.051342566402689">
        <stand>1.2204331998208919e-06 1.1683972590347707e-05 2.960252484258082 2.8118508181350185e-05 8.396720458168929e-21 0.0012101084551471158 7.750818884463627e-21 0.2960252484258081</stand>
        <channel-parameters>0.1035805379296935 2.3167556062367534 0.11303250770988361 0.08142653160444235 0.08593955452018338 6.4146695095157826e-21 1.431325995012843</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="6.0941482577986275" sigma-channel="2.8390543418629557" sigma-noise="0.3000860077708409" total="6.729704611358569">
        <stand>3.0742522461906894e-07 3.962550003504851e-09 0.0009219352296959174 9.536225271935677e-09 1.1908810265191511e-21 6.094148187365133 1.406181551087585e-21 9.21935229695917e-05</stand>
        <channel-parameters>0.10059155168310284 0.0007879420118108939 3.781098124030822e-05 0.11361417407993701 0.11320922915326656 1.0435947430958463e-21 2.8327346793127766</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="0.12402895118365524" sigma-channel="0.2110263279215579" sigma-noise="0.2990159518136188" total="0.38642700636314076">
        <stand>7.651089236081008e-07 1.169055628570725e-05 0.12341337956663287 2.8134352423571664e-05 3.489662669046702e-21 9.446852848826304e-05 2.1987440479578665e-17 0.012341337956663286</stand>
        <channel-parameters>0.08986127804837767 0.09411783203191013 0.09872822020885953 0.07526546502955135 0.07114641621057112 1.7497219311398092e-17 0.08440930781525638</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="0.2540680093963013" sigma-channel="0.2097334979540612" sigma-noise="0.34422809656423803" total="0.4764784108717662">
        <stand>1.989237158272112e-06 8.87625186159089e-09 1.1614639797280152e-05 2.1361481179440442e-08 3.893386195015603e-21 0.2540680091203782 1.448724780555734e-20 1.1614639797280135e-06</stand>
        <channel-parameters>0.09188934965130244 7.445405896760866e-05 7.716497485557686e-05 0.10435110505495408 0.10405541987127215 1.0730951033759245e-20 0.11759163471986364</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="0.12395928531481995" sigma-channel="0.22453786733803982" sigma-noise="0.3302689828720116" total="0.4181635557192774">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.12334408998598584 2.8118508181350178e-05 3.642167207282676e-21 3.615646663059633e-05 2.2003695669183582e-17 0.012334408998598579</stand>
        <channel-parameters>0.10358053792969352 0.09661132459267846 0.11303250770988367 0.0814265316044424 0.08593955452018344 1.8208618504869048e-17 0.0596853676533609</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="0.2540949869459858" sigma-channel="0.22314409823634013" sigma-noise="0.3000860077708409" total="0.4521163158177675">
        <stand>3.0742522461906873e-07 3.962550003503488e-09 0.00012392619183935796 9.53622527192338e-09 8.042932356599445e-22 0.2540949564232003 1.4592401296621584e-20 1.2392619183935792e-05</stand>
        <channel-parameters>0.10059155168310281 2.038648409612828e-05 3.7810981240288904e-05 0.113614174079937 0.11320922915326655 1.082972057948069e-20 0.11811061063711842</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="0.12402887923207329" sigma-channel="0.2109073453764923" sigma-noise="0.2990159518136188" total="0.38636202020427374">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.12341333026862066 2.8134352423571664e-05 1.0379279455236593e-20 5.8016345793239035e-05 2.195059717731189e-17 0.012341333026862064</stand>
        <channel-parameters>0.08986127804837767 0.09396337100280779 0.09872822020885953 0.07526546502955135 0.07114641621057112 1.7469721859244677e-17 0.08428392325780985</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="0.25375618865078015" sigma-channel="0.20965259837601785" sigma-noise="0.34422809656423803" total="0.4762765979434897">
        <stand>1.989237158272112e-06 8.876251861591407e-09 0.0001757930253337005 2.1361481179438907e-08 6.996916624443234e-22 0.25375612714256396 1.7680478026287715e-20 1.7579302533370042e-05</stand>
        <channel-parameters>0.09188934965130244 7.397513617440289e-05 7.716497485557686e-05 0.10435110505495408 0.10405541987127215 1.3096231009506826e-20 0.11744728378700636</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="0.12395932872301857" sigma-channel="0.22444769038754891" sigma-noise="0.3302689828720116" total="0.4181151539290097">
        <stand>1.2204331998208916e-06 1.1683972590347709e-05 0.12334412221915449 2.8118508181350178e-05 8.235245064742603e-21 6.354472711157847e-05 2.1966529416129955e-17 0.012334412221915449</stand>
        <channel-parameters>0.10358053792969352 0.0964571119880479 0.11303250770988367 0.0814265316044424 0.08593955452018344 1.81778592736446e-17 0.05959554135993543</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="0.2537644983062131" sigma-channel="0.22306284038118304" sigma-noise="0.3000860077708409" total="0.45189054362684594">
        <stand>3.0742522461906873e-07 3.962550003503229e-09 4.0263611033684354e-05 9.536225271926442e-09 3.788784621799982e-21 0.25376449507986626 1.2987441714021234e-20 4.0263611033684375e-06</stand>
        <channel-parameters>0.10059155168310281 4.615278198224147e-05 3.7810981240288904e-05 0.113614174079937 0.11320922915326655 9.638603129541464e-21 0.11795701255887321</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="0.4961156777437759" sigma-channel="0.532895120528158" sigma-noise="0.2990159518136188" total="0.7870949844998953">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.49365344431892655 2.8134352423571664e-05 4.7724949612669555e-21 0.00032319583991051627 8.790322112158712e-17 0.04936534443189265</stand>
        <channel-parameters>0.0898612780483777 0.37623963658398696 0.09872822020885953 0.07526546502955134 0.0711464162105711 6.996828450292541e-17 0.33744915442485574</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="1.0158042561167946" sigma-channel="0.501200024507966" sigma-noise="0.34422809656423803" total="1.1838719245661746">
        <stand>1.989237158272112e-06 8.876251861590984e-09 0.0002927280910853648 2.136148117944443e-08 1.0980466922602488e-20 1.0158042135147916 3.967378229134459e-20 2.9272809108536478e-05</stand>
        <channel-parameters>0.09188934965130244 0.00029709785168062594 7.716497485557685e-05 0.10435110505495405 0.1040554198712721 2.93870458217143e-20 0.47015001248016863</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="0.4958371894886367" sigma-channel="0.49357428297237715" sigma-noise="0.3302689828720116" total="0.7736586407059638">
        <stand>1.2204331998208914e-06 1.1683972590347712e-05 0.49337640829407986 2.8118508181350178e-05 3.803642600709002e-21 0.00018570825724385846 8.79706460691978e-17 0.049337640829407975</stand>
        <channel-parameters>0.10358053792969352 0.386213979463768 0.11303250770988363 0.0814265316044424 0.08593955452018343 7.280174732596005e-17 0.23860673117330533</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="1.0158841646023804" sigma-channel="0.5087508251729786" sigma-noise="0.3000860077708409" total="1.1751168665557925">
        <stand>3.0742522461906873e-07 3.96255000350319e-09 0.00024941810932039736 9.53622527192601e-09 3.217172942639778e-21 1.0158841336778002 6.309097328164892e-20 2.494181093203974e-05</stand>
        <channel-parameters>0.10059155168310281 0.00012019538321368291 3.7810981240288904e-05 0.113614174079937 0.11320922915326655 4.682283592940434e-20 0.4722120454311059</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="0.4961156057933704" sigma-channel="0.5327066721128322" sigma-noise="0.2990159518136188" total="0.7869673641671907">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.49365339502208766 2.8134352423571664e-05 4.7724949612669555e-21 0.0002867436572154922 8.78614887032416e-17 0.04936533950220874</stand>
        <channel-parameters>0.0898612780483777 0.3760851755548846 0.09872822020885953 0.07526546502955134 0.0711464162105711 6.992587087898584e-17 0.3373237698674092</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="1.0154924353543562" sigma-channel="0.5010646185212685" sigma-noise="0.34422809656423803" total="1.183547050463151">
        <stand>1.989237158272112e-06 8.876251861590984e-09 0.0004569025694385576 2.1361481179439837e-08 2.7987666497772936e-21 1.0154923315369773 4.326051241694314e-20 4.569025694385577e-05</stand>
        <channel-parameters>0.09188934965130244 0.0002966189288874202 7.716497485557685e-05 0.10435110505495405 0.1040554198712721 3.204378489641881e-20 0.4700056615473114</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="0.4958372328960659" sigma-channel="0.4934101946839523" sigma-noise="0.3302689828720116" total="0.7735539947485219">
        <stand>1.2204331998208914e-06 1.1683972590347712e-05 0.49337644052648144 2.8118508181350178e-05 5.382513114210852e-21 0.00021309651772484067 8.792762184770487e-17 0.049337644052648136</stand>
        <channel-parameters>0.10358053792969352 0.3860597668591375 0.11303250770988363 0.0814265316044424 0.08593955452018343 7.276420963031177e-17 0.23851690487987995</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="1.0155536759469146" sigma-channel="0.5086082685515776" sigma-noise="0.3000860077708409" total="1.1747694461587626">
        <stand>3.0742522461906873e-07 3.962550003503707e-09 8.523221390229692e-05 9.53622527192601e-09 5.968982772280076e-21 1.0155536723344663 6.126421280870743e-20 8.523221390229689e-06</stand>
        <channel-parameters>0.10059155168310281 0.0001459616810997961 3.7810981240288904e-05 0.113614174079937 0.11320922915326655 4.546710940534168e-20 0.47205844735286073</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="1.4883469578869342" sigma-channel="1.5253852841454052" sigma-noise="0.2990159518136188" total="2.152065861347569">
        <stand>7.651089236081007e-07 1.169055628570725e-05 1.4809602836549347 2.8134352423571675e-05 1.0765026228421704e-20 0.0009331353370365245 2.6365863714043866e-16 0.14809602836549343</stand>
        <channel-parameters>0.08986127804837768 1.1285644487228585 0.09872822020885957 0.07526546502955132 0.07114641621057108 2.098573845235994e-16 1.012222078717121</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="3.0471009386419823" sigma-channel="1.4209585725879088" sigma-noise="0.34422809656423803" total="3.3797101026194767">
        <stand>1.9892371582721117e-06 8.876251861592137e-09 0.0010423754230142114 2.136148117943821e-08 2.314901147947714e-21 3.0471007585665597 1.3839450437845014e-19 0.00010423754230142112</stand>
        <channel-parameters>0.09188934965130244 0.0008908146322486723 7.716497485557686e-05 0.10435110505495405 0.1040554198712721 1.0251116497481589e-19 1.4103056865076482</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="1.4875116088751488" sigma-channel="1.3754580808173664" sigma-noise="0.3302689828720116" total="2.0527185193473163">
        <stand>1.2204331998208912e-06 1.1683972590347709e-05 1.4801292571179145 2.8118508181350185e-05 1.0872676490705921e-20 0.0005845130322125576 2.6386898575294197e-16 0.14801292571179134</stand>
        <channel-parameters>0.10358053792969354 1.1584877257866737 0.11303250770988371 0.08142653160444238 0.08593955452018343 2.183807415040591e-16 0.7157303672264906</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="3.0473219962196563" sigma-channel="1.4290787599546273" sigma-noise="0.3000860077708409" total="3.379125487882545">
        <stand>3.074252246190687e-07 3.962550003502523e-09 0.0005840517599788005 9.536225271928929e-09 3.286697070365002e-21 3.0473219396900673 1.8688789884842132e-19 5.8405175997880035e-05</stand>
        <channel-parameters>0.10059155168310277 0.00038635244752716183 3.781098124028891e-05 0.11361417407993692 0.11320922915326646 1.3869846936591818e-19 1.4164825382150723</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="1.4883468859465903" sigma-channel="1.525187802265604" sigma-noise="0.2990159518136188" total="2.151925840851794">
        <stand>7.651089236081007e-07 1.169055628570725e-05 1.4809602343681076 2.8134352423571675e-05 9.257922556442665e-21 0.0008966831543415004 2.6360610381244393e-16 0.14809602343681072</stand>
        <channel-parameters>0.08986127804837768 1.1284099876937563 0.09872822020885957 0.07526546502955132 0.07114641621057108 2.098123146929081e-16 1.0120966941596738</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="3.0467891178662003" sigma-channel="1.4208153036592417" sigma-noise="0.34422809656423803" total="3.3793687337022633">
        <stand>1.9892371582721117e-06 8.876251861592089e-09 0.001206516558557556 2.1361481179438424e-08 2.3506443990967705e-22 3.0467888765887463 1.3929123947345442e-19 0.0001206516558557556</stand>
        <channel-parameters>0.09188934965130244 0.0008903357094554666 7.716497485557686e-05 0.10435110505495405 0.1040554198712721 1.031753919228117e-19 1.410161335574791</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="1.4875116522759995" sigma-channel="1.3752814527597146" sigma-noise="0.3302689828720116" total="2.052600202428388">
        <stand>1.2204331998208912e-06 1.1683972590347705e-05 1.48012928934377 2.8118508181350178e-05 1.0011474392432185e-20 0.00061190129269354 2.638181748291438e-16 0.1480129289343769</stand>
        <channel-parameters>0.10358053792969354 1.158333513182043 0.11303250770988371 0.08142653160444238 0.08593955452018343 2.1833405696485096e-16 0.7156405409330652</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="3.0469915075687686" sigma-channel="1.4289265230682773" sigma-noise="0.3000860077708409" total="3.378763067689718">
        <stand>3.074252246190687e-07 3.9625500035025715e-09 0.00041989920968928243 9.5362252719285e-09 9.654882898615716e-22 3.046991478346732 1.8429399008709244e-19 4.198992096892822e-05</stand>
        <channel-parameters>0.10059155168310277 0.00041211874541327505 3.781098124028891e-05 0.11361417407993692 0.11320922915326646 1.3677332729909028e-19 1.416328940136827</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="2.9766938791512842" sigma-channel="3.036601975430065" sigma-noise="0.2990159518136188" total="4.262753634307464">
        <stand>7.651089236081005e-07 1.1690556285707248e-05 2.961920542649558 2.8134352423571675e-05 1.0334425179284836e-20 0.0018480445827255374 5.272806731917006e-16 0.2961920542649556</stand>
        <channel-parameters>0.08986127804837771 2.257051666931166 0.09872822020885952 0.07526546502955135 0.0711464162105711 4.196876928751485e-16 2.024381465155517</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="6.094045965238474" sigma-channel="2.825881257293696" sigma-noise="0.34422809656423803" total="6.726179754454037">
        <stand>1.989237158272113e-06 8.876251861592028e-09 0.0021668776897926425 2.1361481179438566e-08 3.0133663262839818e-21 6.094045576144214 2.817292517017462e-19 0.00021668776897926418</stand>
        <channel-parameters>0.09188934965130242 0.0017813898031007413 7.716497485557686e-05 0.10435110505495403 0.10405541987127209 2.0868165198564195e-19 2.8205391975488694</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="2.9750232388990483" sigma-channel="2.730291258917771" sigma-noise="0.3302689828720116" total="4.051460382573114">
        <stand>1.2204331998208919e-06 1.168397259034771e-05 2.960258530359804 2.8118508181350175e-05 1.0549725703853269e-20 0.001182720194665606 5.277056764271987e-16 0.29602585303598045</stand>
        <channel-parameters>0.1035805379296935 2.3168983452710314 0.11303250770988361 0.08142653160444234 0.08593955452018341 4.3673368610691027e-16 1.4314158213062684</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="6.094478746430227" sigma-channel="2.8392075974019706" sigma-noise="0.3000860077708409" total="6.730068542288009">
        <stand>3.074252246190688e-07 3.9625500035025715e-09 0.001085970964906734 9.536225271929074e-09 1.1908810265191511e-21 6.094478648708467 3.6709832761894335e-19 0.00010859709649067342</stand>
        <channel-parameters>0.10059155168310284 0.0007855880439973803 3.78109812402889e-05 0.11361417407993701 0.11320922915326656 2.7244126806108567e-19 2.8328882773910213</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="2.976693807244905" sigma-channel="3.0364035784741508" sigma-noise="0.2990159518136188" total="4.262612256926473">
        <stand>7.651089236081005e-07 1.1690556285707248e-05 2.961920493396527 2.8134352423571668e-05 1.0980326752990138e-20 0.0018115924000305132 5.272337376773447e-16 0.29619204933965265</stand>
        <channel-parameters>0.08986127804837771 2.2568972059020638 0.09872822020885952 0.07526546502955135 0.0711464162105711 4.1965102008515634e-16 2.024256080598071</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="6.093734144420654" sigma-channel="2.825737178954593" sigma-noise="0.34422809656423803" total="6.725836707047579">
        <stand>1.989237158272113e-06 8.876251861591832e-09 0.0023309062733508925 2.1361481179438712e-08 1.507944689653134e-21 6.093733694166398 2.812083463798533e-19 0.00023309062733508918</stand>
        <channel-parameters>0.09188934965130242 0.0017809108803075353 7.716497485557686e-05 0.10435110505495403 0.10405541987127209 2.082958085475037e-19 2.8203948466160105</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="2.975023282277691" sigma-channel="2.7301133022204307" sigma-noise="0.3302689828720116" total="4.051340491010671">
        <stand>1.2204331998208919e-06 1.1683972590347705e-05 2.9602585625635625 2.8118508181350175e-05 9.473223081011098e-21 0.0012101084551465883 5.276550808039252e-16 0.2960258562563562</stand>
        <channel-parameters>0.1035805379296935 2.316744132666401 0.11303250770988361 0.08142653160444234 0.08593955452018341 4.36695019904589e-16 1.431325995012843</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="6.094148257797977" sigma-channel="2.8390543484572737" sigma-noise="0.3000860077708409" total="6.729704614139919">
        <stand>3.074252246190688e-07 3.962550003502475e-09 0.0009219309744294313 9.536225271929648e-09 5.853483011704301e-22 6.094148187365133 3.697555229602479e-19 9.219309744294312e-05</stand>
        <channel-parameters>0.10059155168310284 0.0008113543418834932 3.78109812402889e-05 0.11361417407993701 0.11320922915326656 2.744133001130063e-19 2.8327346793127766</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="0.21827824285146843" sigma-channel="0.21102274584219338" sigma-noise="0.2990159518136188" total="0.4261297103043954">
        <stand>1.318621210892367e-06 1.1683651670633507e-05 0.12339862274560619 2.8117735859818313e-05 2.7647054339764284e-21 0.1796270835723295 9.446852848825204e-05 0.012339862274560617</stand>
        <channel-parameters>0.08986127804837767 0.09406432186563914 0.09866990986495477 0.07526467902244807 0.07123122339596209 7.519210458853404e-05 0.08445731147035204</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="0.2540680469432512" sigma-channel="0.25607959877175135" sigma-noise="0.34422809656423803" total="0.49861840704981764">
        <stand>3.848291369724828e-07 6.195274522036615e-09 6.517838882145082e-05 1.4909473296569733e-08 1.124945240870068e-20 0.0001221814740402188 0.25406800912037814 6.517838882145081e-06</stand>
        <channel-parameters>0.09188934965130244 4.5410102894789207e-05 5.385811603487699e-05 0.10435113374694674 0.10405540663487815 0.18819249878984093 2.1185196737205117e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="0.21818793215897542" sigma-channel="0.22455034429648396" sigma-noise="0.3302689828720116" total="0.455089476818342">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.12338158624713257 2.814030315323385e-05 4.849726227521194e-21 0.1795291773454978 3.615646663062932e-05 0.012338158624713257</stand>
        <channel-parameters>0.10358053792969352 0.09667606121669606 0.11312012047765892 0.08133149769961517 0.08590672014265886 2.9923520020862015e-05 0.05963831685637774</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="0.2540949780058475" sigma-channel="0.26721545590653634" sigma-noise="0.3000860077708409" total="0.4754155758733315">
        <stand>2.990965804977739e-06 8.185990066320006e-09 8.625745768984251e-05 1.9700305428860354e-08 3.965117994135328e-21 5.8688885329039956e-05 0.2540949564232003 8.625745768984251e-06</stand>
        <channel-parameters>0.10059155168310281 4.539645182987731e-05 7.811139709457264e-05 0.1136141499494212 0.11320923196082266 0.1885760487792828 1.3502987351452407e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="0.21799890952416665" sigma-channel="0.21090341541748736" sigma-noise="0.2990159518136188" total="0.42592759317458107">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.12328256039471443 2.8117735859818316e-05 1.8283724234834988e-21 0.17936818186212597 5.8016345793228065e-05 0.012328256039471443</stand>
        <channel-parameters>0.08986127804837767 0.09390579763482916 0.09866990986495477 0.07526467902244807 0.07123122339596209 4.617803633166001e-05 0.08433558070490171</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="0.25375618018588" sigma-channel="0.25590987580359037" sigma-noise="0.34422809656423803" total="0.4983723968886883">
        <stand>3.848291369724828e-07 6.195274522036615e-09 6.526651111717276e-05 1.4909473296569733e-08 4.3598356225107904e-21 0.00015039173079605173 0.25375612714256396 6.526651111717276e-06</stand>
        <channel-parameters>0.09188934965130244 5.818763467829718e-05 5.385811603487699e-05 0.10435113374694674 0.10405540663487815 0.18796148250040104 2.6076608011125e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="0.21803606536201342" sigma-channel="0.22446928089538906" sigma-noise="0.3302689828720116" total="0.45497668611870035">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 0.12349758323593699 2.814030315323385e-05 4.33642948739866e-21 0.1792639150353085 6.35447271116114e-05 0.012349758323593696</stand>
        <channel-parameters>0.10358053792969352 0.0965420248802765 0.11312012047765892 0.08133149769961517 0.08590672014265886 5.259036878160295e-05 0.05955019860206925</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="0.2537645177092081" sigma-channel="0.26704244874480176" sigma-noise="0.3000860077708409" total="0.4751417808819261">
        <stand>2.990965804977739e-06 8.185990066320522e-09 8.62181179990961e-05 1.9700305428860354e-08 1.6685790654053643e-21 6.299366386198514e-05 0.25376449507986626 8.621811799909609e-06</stand>
        <channel-parameters>0.10059155168310281 9.206295452614919e-05 7.811139709457264e-05 0.1136141499494212 0.11320923196082266 0.1883307975736806 1.4493419691805377e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="0.872693954185072" sigma-channel="0.5328653216077435" sigma-noise="0.2990159518136188" total="1.0653406629253879">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.49342039607503796 2.8117735859818313e-05 2.7204118364740682e-21 0.7181199817240126 0.0003231958399104722 0.04934203960750377</stand>
        <channel-parameters>0.0898612780483777 0.37601950111634147 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.00025724731596882516 0.33764664973323266</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="1.0158043861493709" sigma-channel="0.7722055826434848" sigma-noise="0.34422809656423803" total="1.3216100011918428">
        <stand>3.848291369724828e-07 6.195274522036898e-09 0.00026084573977797125 1.4909473296572407e-08 5.956647846393343e-21 0.0005310412812946245 1.0158042135147916 2.608457397779712e-05</stand>
        <channel-parameters>0.09188934965130244 0.00020080670925441877 5.385811603487699e-05 0.10435113374694678 0.10405540663487817 0.752423470725204 9.207790385969065e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="0.8725237887643731" sigma-channel="0.4937096540865763" sigma-noise="0.3302689828720116" total="1.055521001944223">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 0.4937003418520084 2.814030315323386e-05 3.566484377214858e-21 0.7177188159167074 0.00018570825724399038 0.049370034185200834</stand>
        <channel-parameters>0.10358053792969352 0.3865031903621549 0.11312012047765888 0.08133149769961517 0.08590672014265886 0.00015369435322455945 0.23842109004404818</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="1.0158842214769004" sigma-channel="0.7773436865386576" sigma-noise="0.3000860077708409" total="1.313900898282317">
        <stand>2.9909658049777397e-06 8.185990066321113e-09 0.00034497082075513974 1.9700305428861595e-08 4.377777332891493e-21 0.00024121270911557765 1.0158841336778002 3.4497082075513966e-05</stand>
        <channel-parameters>0.10059155168310281 0.0002515855613639171 7.811139709457265e-05 0.1136141499494212 0.11320923196082266 0.7539363183087279 5.549759791634229e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="0.8724146224298779" sigma-channel="0.5326763149043265" sigma-noise="0.2990159518136188" total="1.0650173094032436">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.4933043364862447 2.8117735859818313e-05 7.313489693933995e-21 0.7178610800138091 0.0002867436572154483 0.04933043364862445</stand>
        <channel-parameters>0.0898612780483777 0.3758609768855316 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.0002282332477119511 0.33752491896778236</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="1.0154925193915418" sigma-channel="0.771980489632086" sigma-noise="0.34422809656423803" total="1.3212387807572916">
        <stand>3.848291369724828e-07 6.19527452203638e-09 0.00026093385997652335 1.4909473296566282e-08 5.956647846393343e-21 0.0005592515380504576 1.015492331536977 2.6093385997652335e-05</stand>
        <channel-parameters>0.09188934965130244 0.00021358424103792677 5.385811603487699e-05 0.10435113374694678 0.10405540663487817 0.7521924544357639 9.696931513361879e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="0.8723719203650169" sigma-channel="0.49356218079020314" sigma-noise="0.3302689828720116" total="1.0553264872990924">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.4938163360802698 2.814030315323386e-05 1.0265934802450687e-21 0.7174535536065181 0.00021309651772497245 0.04938163360802697</stand>
        <channel-parameters>0.10358053792969352 0.3863691540257353 0.11312012047765888 0.08133149769961517 0.08590672014265886 0.0001763612019853004 0.2383329717897397</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="1.015553761180228" sigma-channel="0.7771058391407433" sigma-noise="0.3000860077708409" total="1.3135046780022475">
        <stand>2.9909658049777397e-06 8.185990066320077e-09 0.00034493148200061513 1.9700305428861595e-08 4.377777332891493e-21 0.0002455174876485228 1.0155536723344663 3.4493148200061506e-05</stand>
        <channel-parameters>0.10059155168310281 0.00029825206406018906 7.811139709457265e-05 0.1136141499494212 0.11320923196082266 0.7536910671031256 5.648803025669211e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="2.617802521146412" sigma-channel="1.5252898470887357" sigma-noise="0.2990159518136188" total="3.0444719898188413">
        <stand>1.318621210892367e-06 1.1683651670633508e-05 1.480145116850832 2.8117735859818316e-05 1.3792689855165307e-21 2.1541010434618344 0.0009331353370363927 0.1480145116850832</stand>
        <channel-parameters>0.08986127804837768 1.1278999791182145 0.09866990986495477 0.0752646790224481 0.07123122339596205 0.0007427278796496013 1.0128182184342476</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="3.047101291425801" sigma-channel="2.263711014086099" sigma-noise="0.34422809656423803" total="3.8115229000975104">
        <stand>3.8482913697248305e-07 6.195274522036768e-09 0.0007826253484807961 1.4909473296568813e-08 1.0549725703853269e-20 0.001621334100639707 3.0471007585665606 7.826253484807963e-05</stand>
        <channel-parameters>0.09188934965130244 0.0006151976595467642 5.385811603487698e-05 0.10435113374694671 0.10405540663487813 2.257039395886172 2.811251228530045e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="2.617419479653605" sigma-channel="1.3759168685036278" sigma-noise="0.3302689828720116" total="2.9754175442364876">
        <stand>1.5676717442356607e-06 1.1693028968888633e-05 1.4812170315631377 2.8140303153233854e-05 3.2124246970214476e-22 2.1528911854399335 0.0005845130322129531 0.14812170315631376</stand>
        <channel-parameters>0.10358053792969354 1.1593755347500452 0.11312012047765894 0.08133149769961517 0.08590672014265889 0.0004837499084344192 0.715175151877836</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="3.0473222041159764" sigma-channel="2.2694744325298766" sigma-noise="0.3000860077708409" total="3.8113958634160396">
        <stand>2.99096580497774e-06 8.185990066320651e-09 0.0010348731195161669 1.9700305428859867e-08 1.3348632523242915e-20 0.0007279429058796779 3.0473219396900677 0.00010348731195161666</stand>
        <channel-parameters>0.10059155168310277 0.000801423186788023 7.811139709457266e-05 0.11361414994942129 0.11320923196082266 2.2615637037205825 1.6748322608937314e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="2.617523202851757" sigma-channel="1.525091778908983" sigma-noise="0.2990159518136188" total="3.044132584333687">
        <stand>1.318621210892367e-06 1.1683651670633508e-05 1.4800290808330157 2.8117735859818316e-05 8.81386522452027e-22 2.153842141751631 0.0008966831543413686 0.14800290808330158</stand>
        <channel-parameters>0.08986127804837768 1.1277414548874045 0.09866990986495477 0.0752646790224481 0.07123122339596205 0.0007137138113927272 1.0126964876687972</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="3.0467894246679403" sigma-channel="2.263480682227089" sigma-noise="0.34422809656423803" total="3.8111367831065635">
        <stand>3.8482913697248305e-07 6.195274522037174e-09 0.0007827134507826872 1.4909473296568506e-08 1.4640435670653516e-20 0.0016495443573955398 3.046788876588746 7.82713450782687e-05</stand>
        <channel-parameters>0.09188934965130244 0.0006279751913302723 5.385811603487698e-05 0.10435113374694671 0.10405540663487813 2.2568083795967318 2.860165341269314e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="2.6172675977870887" sigma-channel="1.3757581329351143" sigma-noise="0.3302689828720116" total="2.975210533695157">
        <stand>1.5676717442356607e-06 1.1693028968888633e-05 1.4813330022336966 2.814030315323385e-05 2.4723291438174553e-22 2.1526259231297438 0.0006119012926939353 0.1481333002233697</stand>
        <channel-parameters>0.10358053792969354 1.1592414984136254 0.11312012047765894 0.08133149769961517 0.08590672014265889 0.0005064167571951602 0.7150870336235273</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="3.046991743819303" sigma-channel="2.269230053252023" sigma-noise="0.3000860077708409" total="3.8109861366246163">
        <stand>2.99096580497774e-06 8.185990066320625e-09 0.0010348337887510974 1.9700305428860486e-08 1.1841528851263874e-20 0.0007322476844126233 3.0469914783467313 0.0001034833788751097</stand>
        <channel-parameters>0.10059155168310277 0.000848089689484295 7.811139709457266e-05 0.11361414994942129 0.11320923196082266 2.2613184525149785 1.6847365842971655e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="5.235465359878162" sigma-channel="3.0364097019175227" sigma-noise="0.2990159518136188" total="6.059644540055302">
        <stand>1.3186212108923666e-06 1.1683651670633507e-05 2.960232175909663 2.8117735859818316e-05 1.1168714711987518e-21 4.308072636068568 0.0018480445827252733 0.2960232175909662</stand>
        <channel-parameters>0.08986127804837771 2.255720696121024 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.0014709487251707656 2.0255755714857706</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="6.0940466494230865" sigma-channel="4.517303000443708" sigma-noise="0.34422809656423803" total="7.593544886653842">
        <stand>3.848291369724828e-07 6.1952745220369055e-09 0.0015652947783185217 1.490947329656788e-08 1.5501637768927253e-20 0.0032567733296573306 6.094045576144214 0.0001565294778318522</stand>
        <channel-parameters>0.09188934965130242 0.0012367840849852826 5.3858116034877e-05 0.10435113374694681 0.10405540663487815 4.513963283627624 5.646959513429733e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="5.234763036418868" sigma-channel="2.7312254590233094" sigma-noise="0.3302689828720116" total="5.913663344875297">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 2.9624920882222434 2.814030315323385e-05 1.934288086814894e-21 4.305649739724771 0.0011827201946663975 0.29624920882222433</stand>
        <channel-parameters>0.1035805379296935 2.3186840513318803 0.11312012047765883 0.08133149769961519 0.08590672014265886 0.0009788332412492091 1.4303062446285182</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="6.094479178080226" sigma-channel="4.526965658433281" sigma-noise="0.3000860077708409" total="7.597772445707197">
        <stand>2.99096580497774e-06 8.185990066320564e-09 0.0020697265601651972 1.9700305428859057e-08 1.2918031474106045e-20 0.0014580382010258286 6.094478648708466 0.00020697265601651968</stand>
        <channel-parameters>0.10059155168310284 0.0016261796249241814 7.811139709457264e-05 0.1136141499494212 0.11320923196082266 4.523004781838362 3.354616683489174e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="5.235186087021924" sigma-channel="3.03621071581444" sigma-noise="0.2990159518136188" total="6.059303542158402">
        <stand>1.3186212108923666e-06 1.1683651670633508e-05 2.960116219458032 2.8117735859818316e-05 4.440573319223953e-22 4.307813734358363 0.0018115924000302493 0.29601162194580327</stand>
        <channel-parameters>0.08986127804837771 2.2555621718902144 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.0014419346569138915 2.0254538407203198</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="6.093734782665207" sigma-channel="4.517072158473751" sigma-noise="0.34422809656423803" total="7.593157279339519">
        <stand>3.848291369724828e-07 6.195274522036936e-09 0.0015653828202084454 1.490947329656754e-08 1.2056829375832309e-20 0.0032849835864131633 6.093733694166398 0.00015653828202084451</stand>
        <channel-parameters>0.09188934965130242 0.0012495616167687903 5.3858116034877e-05 0.10435113374694681 0.10405540663487815 4.513732267338184 5.695873626168979e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="5.234611109097366" sigma-channel="2.7310655302693942" sigma-noise="0.3302689828720116" total="5.913454996460066">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 2.9626079793714255 2.814030315323384e-05 5.147553801510437e-22 4.305384477414581 0.0012101084551473793 0.2962607979371425</stand>
        <channel-parameters>0.1035805379296935 2.31855001499546 0.11312012047765883 0.08133149769961519 0.08590672014265886 0.0010015000900099498 1.430218126374209</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="6.094148717783564" sigma-channel="4.526720638827299" sigma-noise="0.3000860077708409" total="7.597361380670787">
        <stand>2.99096580497774e-06 8.1859900663205e-09 0.002069687256369331 1.970030542885999e-08 1.2918031474106045e-20 0.0014623429795587739 6.094148187365132 0.00020696872563693303</stand>
        <channel-parameters>0.10059155168310284 0.0016728461276204543 7.811139709457264e-05 0.1136141499494212 0.11320923196082266 4.522759530632759 3.364521006892632e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="0.21821199462978255" sigma-channel="0.21101435748834707" sigma-noise="0.2990159518136188" total="0.4260916252468858">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.12328256039471443 2.8117735859818313e-05 6.428625212975552e-21 0.1796270835723295 9.44685284882301e-05 0.012328256039471448</stand>
        <channel-parameters>0.08986127804837767 0.09404550202685694 0.09866990986495477 0.07526467902244807 0.07123122339596209 7.519210458851654e-05 0.08445731147035203</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="0.2540680469660995" sigma-channel="0.256079602070708" sigma-noise="0.34422809656423803" total="0.4986184087557325">
        <stand>3.848291369724828e-07 6.195274522038332e-09 6.526651111719414e-05 1.4909473296572592e-08 4.3598356225107904e-21 0.0001221814740402188 0.25406800912037814 6.526651111719415e-06</stand>
        <channel-parameters>0.09188934965130244 6.125086474894233e-05 5.38581160348946e-05 0.10435113374694674 0.10405540663487815 0.18819249878984093 2.1185196751621605e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="0.21825420351615418" sigma-channel="0.22455528427202925" sigma-noise="0.3302689828720116" total="0.4551236909833148">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.12349758323593699 2.814030315323385e-05 4.842549105338874e-21 0.1795291773454979 3.6156466630607314e-05 0.012349758323593694</stand>
        <channel-parameters>0.10358053792969352 0.09668753478704865 0.11312012047765892 0.08133149769961517 0.08590672014265886 2.9923520020843804e-05 0.05963831685637775</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="0.2540949779923624" sigma-channel="0.26721546090963505" sigma-noise="0.3000860077708409" total="0.4754155786782013">
        <stand>2.990965804977739e-06 8.18599006632253e-09 8.62181179991175e-05 1.970030542886307e-08 1.6685790654053643e-21 5.868888532903993e-05 0.2540949564232003 8.621811799911752e-06</stand>
        <channel-parameters>0.10059155168310281 6.88087819029025e-05 7.811139709459196e-05 0.1136141499494212 0.11320923196082266 0.1885760487792828 1.3502987336986305e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="0.21806522248112412" sigma-channel="0.2109117957177644" sigma-noise="0.2990159518136188" total="0.4259656867256311">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.12339862274560619 2.8117735859818306e-05 2.757530501944301e-21 0.1793681818621259 5.801634579320612e-05 0.012339862274560623</stand>
        <channel-parameters>0.08986127804837767 0.09392461747361136 0.09866990986495477 0.07526467902244807 0.07123122339596209 4.617803633164254e-05 0.08433558070490171</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="0.2537561801630036" sigma-channel="0.25590987269205906" sigma-noise="0.34422809656423803" total="0.4983723952792961">
        <stand>3.848291369724828e-07 6.195274522038849e-09 6.517838882147218e-05 1.4909473296569528e-08 1.124945240870068e-20 0.00015039173079605173 0.25375612714256396 6.51783888214722e-06</stand>
        <channel-parameters>0.09188934965130244 4.2346872824177894e-05 5.38581160348946e-05 0.10435113374694674 0.10405540663487815 0.18796148250040104 2.6076608025505975e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="0.21796972768227943" sigma-channel="0.22446434646488292" sigma-noise="0.3302689828720116" total="0.4549424645678914">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.12338158624713257 2.814030315323385e-05 4.842549105338874e-21 0.17926391503530856 6.354472711158943e-05 0.012338158624713252</stand>
        <channel-parameters>0.10358053792969352 0.0965305513099239 0.11312012047765892 0.08133149769961517 0.08590672014265886 5.2590368781584774e-05 0.05955019860206926</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="0.25376451772271075" sigma-channel="0.2670424416997057" sigma-noise="0.3000860077708409" total="0.47514177692960435">
        <stand>2.990965804977739e-06 8.185990066322013e-09 8.62574576898639e-05 1.9700305428860006e-08 3.965117994135328e-21 6.299366386198513e-05 0.25376449507986626 8.625745768986389e-06</stand>
        <channel-parameters>0.10059155168310281 6.865062445315802e-05 7.811139709459196e-05 0.1136141499494212 0.11320923196082266 0.1883307975736806 1.4493419677370273e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="0.8726276832737981" sigma-channel="0.5328520414463385" sigma-noise="0.2990159518136188" total="1.0652797337452407">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.4933043364862447 2.8117735859818306e-05 2.7491115646025753e-21 0.7181199817240126 0.00032319583991038443 0.04933043364862448</stand>
        <channel-parameters>0.0898612780483777 0.3760006812775593 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.00025724731596875523 0.33764664973323266</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="1.015804386172229" sigma-channel="0.7722055869252411" sigma-noise="0.34422809656423803" total="1.321610003711206">
        <stand>3.8482913697248263e-07 6.195274522038591e-09 0.0002609338599766088 1.4909473296574643e-08 5.956647846393343e-21 0.0005310412812946246 1.0158042135147916 2.609338599766088e-05</stand>
        <channel-parameters>0.09188934965130244 0.0002166474711086227 5.38581160348946e-05 0.10435113374694678 0.10405540663487817 0.752423470725204 9.207790391730978e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="0.8725900834051681" sigma-channel="0.49371863628287505" sigma-noise="0.3302689828720116" total="1.055580004792329">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.4938163360802698 2.814030315323386e-05 5.590962848975717e-21 0.7177188159167076 0.0001857082572439024 0.04938163360802696</stand>
        <channel-parameters>0.10358053792969352 0.38651466393250744 0.11312012047765888 0.08133149769961517 0.08590672014265886 0.00015369435322448664 0.23842109004404818</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="1.015884221463409" sigma-channel="0.777343694468577" sigma-noise="0.3000860077708409" total="1.313900902963467">
        <stand>2.9909658049777397e-06 8.18599006632294e-09 0.0003449314820007006 1.9700305428863282e-08 4.377777332891493e-21 0.0002412127091155776 1.0158841336778002 3.449314820007006e-05</stand>
        <channel-parameters>0.10059155168310281 0.00027499789143699326 7.811139709459196e-05 0.1136141499494212 0.11320923196082266 0.7539363183087279 5.549759785851758e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="0.8724809095245848" sigma-channel="0.5326895945109297" sigma-noise="0.2990159518136188" total="1.0650782511271506">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.49342039607503796 2.8117735859818306e-05 2.7491115646025753e-21 0.7178610800138091 0.00028674365721536037 0.049342039607503795</stand>
        <channel-parameters>0.0898612780483777 0.3758797967243138 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.00022823324771188114 0.33752491896778236</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="1.0154925193686766" sigma-channel="0.7719804854119375" sigma-noise="0.34422809656423803" total="1.3212387782739468">
        <stand>3.8482913697248263e-07 6.195274522038074e-09 0.0002608457397780567 1.490947329656852e-08 5.956647846393343e-21 0.0005592515380504576 1.015492331536977 2.6084573977805666e-05</stand>
        <channel-parameters>0.09188934965130244 0.00019774347918385826 5.38581160348946e-05 0.10435113374694678 0.10405540663487817 0.7521924544357639 9.696931519120004e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="0.8723056091439777" sigma-channel="0.49355319912921475" sigma-noise="0.3302689828720116" total="1.0552674718582211">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.4937003418520084 2.814030315323386e-05 9.9788499151579e-22 0.7174535536065182 0.00021309651772488458 0.04937003418520083</stand>
        <channel-parameters>0.10358053792969352 0.3863576804553826 0.11312012047765888 0.08133149769961517 0.08590672014265886 0.00017636120198522768 0.23833297178973972</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="1.015553761193724" sigma-channel="0.7771058305078044" sigma-noise="0.3000860077708409" total="1.3135046729051956">
        <stand>2.9909658049777397e-06 8.185990066321905e-09 0.0003449708207552252 1.9700305428860218e-08 4.377777332891493e-21 0.0002455174876485228 1.0155536723344663 3.4497082075522524e-05</stand>
        <channel-parameters>0.10059155168310281 0.00027483973398724883 7.811139709459196e-05 0.1136141499494212 0.11320923196082266 0.7536910671031256 5.64880301989028e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="2.6177362583014947" sigma-channel="1.5252759305104855" sigma-noise="0.2990159518136188" total="3.0444080412553016">
        <stand>1.318621210892367e-06 1.168365167063351e-05 1.4800290808330157 2.8117735859818306e-05 1.1973989134933907e-22 2.1541010434618344 0.0009331353370361289 0.14800290808330158</stand>
        <channel-parameters>0.08986127804837768 1.1278811592794327 0.09866990986495477 0.0752646790224481 0.07123122339596205 0.0007427278796493915 1.0128182184342476</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="3.0471012914486573" sigma-channel="2.26371101844649" sigma-noise="0.34422809656423803" total="3.8115229027054736">
        <stand>3.848291369724829e-07 6.195274522038458e-09 0.0007827134507829438 1.4909473296569892e-08 1.4640435670653516e-20 0.001621334100639707 3.0471007585665606 7.827134507829435e-05</stand>
        <channel-parameters>0.09188934965130244 0.0006310384214011036 5.385811603489462e-05 0.10435113374694671 0.10405540663487813 2.257039395886172 2.8112512302582156e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="2.6174857663554287" sigma-channel="1.3759265363812117" sigma-noise="0.3302689828720116" total="2.975480326205935">
        <stand>1.5676717442356607e-06 1.1693028968888625e-05 1.4813330022336966 2.8140303153233865e-05 8.212011951495717e-22 2.152891185439932 0.0005845130322126892 0.1481333002233697</stand>
        <channel-parameters>0.10358053792969354 1.1593870083203974 0.11312012047765894 0.08133149769961517 0.08590672014265889 0.0004837499084342008 0.7151751518778361</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="3.0473222041024868" sigma-channel="2.2694744409182737" sigma-noise="0.3000860077708409" total="3.8113958684000786">
        <stand>2.99096580497774e-06 8.185990066321846e-09 0.001034833788751354 1.9700305428862792e-08 1.1841528851263874e-20 0.0007279429058796778 3.0473219396900677 0.00010348337887513535</stand>
        <channel-parameters>0.10059155168310277 0.0008248355168612357 7.811139709459195e-05 0.11361414994942129 0.11320923196082266 2.2615637037205825 1.6748322591593433e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="2.617589471090056" sigma-channel="1.5251056954436604" sigma-noise="0.2990159518136188" total="3.0441965378199902">
        <stand>1.318621210892367e-06 1.1683651670633512e-05 1.480145116850832 2.8117735859818313e-05 8.423843278158508e-22 2.15384214175163 0.0008966831543411051 0.1480145116850832</stand>
        <channel-parameters>0.08986127804837768 1.1277602747261868 0.09866990986495477 0.0752646790224481 0.07123122339596205 0.0007137138113925175 1.0126964876687972</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="3.0467894246450817" sigma-channel="2.263480677887692" sigma-noise="0.34422809656423803" total="3.8111367805110685">
        <stand>3.848291369724829e-07 6.19527452203876e-09 0.0007826253484810529 1.490947329657004e-08 1.0549725703853269e-20 0.00164954435739554 3.046788876588746 7.826253484810528e-05</stand>
        <channel-parameters>0.09188934965130244 0.000612134429476339 5.385811603489462e-05 0.10435113374694671 0.10405540663487813 2.2568083795967318 2.860165342997017e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="2.617201305559638" sigma-channel="1.3757484650876335" sigma-noise="0.3302689828720116" total="2.9751477465936658">
        <stand>1.5676717442356607e-06 1.169302896888863e-05 1.4812170315631377 2.814030315323386e-05 1.6857148005150588e-22 2.1526259231297433 0.0006119012926936714 0.14812170315631376</stand>
        <channel-parameters>0.10358053792969354 1.1592300248432728 0.11312012047765894 0.08133149769961517 0.08590672014265889 0.0005064167571949418 0.7150870336235279</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="3.0469917438327943" sigma-channel="2.2692300446228026" sigma-noise="0.3000860077708409" total="3.8109861314971827">
        <stand>2.99096580497774e-06 8.18599006632249e-09 0.0010348731195164234 1.9700305428861522e-08 1.3348632523242915e-20 0.0007322476844126229 3.0469914783467313 0.00010348731195164234</stand>
        <channel-parameters>0.10059155168310277 0.0008246773594114905 7.811139709459195e-05 0.11361414994942129 0.11320923196082266 2.2613184525149785 1.6847365825632668e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="5.23539914112247" sigma-channel="3.0363957208594154" sigma-noise="0.2990159518136188" total="6.05958032209808">
        <stand>1.3186212108923668e-06 1.1683651670633514e-05 2.960116219458032 2.811773585981831e-05 3.4713004498289517e-22 4.308072636068567 0.0018480445827247461 0.29601162194580327</stand>
        <channel-parameters>0.08986127804837771 2.255701876282242 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.001470948725170346 2.0255755714857706</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="6.094046649445928" sigma-channel="4.517303004808496" sigma-noise="0.34422809656423803" total="7.593544889268729">
        <stand>3.8482913697248263e-07 6.195274522038382e-09 0.0015653828202089578 1.490947329656981e-08 1.2056829375832309e-20 0.00325677332965733 6.094045576144214 0.0001565382820208958</stand>
        <channel-parameters>0.09188934965130242 0.0012526248468398248 5.3858116034894595e-05 0.10435113374694681 0.10405540663487815 4.513963283627624 5.646959516885863e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="5.234829279048144" sigma-channel="2.7312351995604307" sigma-noise="0.3302689828720116" total="5.9137264814281805">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 2.9626079793714255 2.814030315323386e-05 9.492986996352343e-23 4.305649739724772 0.0011827201946658695 0.2962607979371425</stand>
        <channel-parameters>0.1035805379296935 2.3186955249022327 0.11312012047765883 0.08133149769961519 0.08590672014265886 0.0009788332412487722 1.4303062446285184</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="6.094479178066745" sigma-channel="4.526965666904015" sigma-noise="0.3000860077708409" total="7.597772450743485">
        <stand>2.99096580497774e-06 8.185990066322196e-09 0.002069687256369845 1.9700305428860665e-08 1.2918031474106045e-20 0.0014580382010258282 6.094478648708466 0.00020696872563698447</stand>
        <channel-parameters>0.10059155168310284 0.0016495919549975979 7.811139709459196e-05 0.1136141499494212 0.11320923196082266 4.523004781838362 3.3546166800206123e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="5.2352523084724565" sigma-channel="3.0362246968585014" sigma-noise="0.2990159518136188" total="6.059367762615064">
        <stand>1.3186212108923668e-06 1.1683651670633512e-05 2.960232175909663 2.8117735859818306e-05 5.086054384092208e-22 4.307813734358363 0.001811592400029722 0.2960232175909662</stand>
        <channel-parameters>0.08986127804837771 2.255580991728997 0.09866990986495477 0.07526467902244807 0.07123122339596209 0.001441934656913472 2.02545384072032</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="6.093734782642365" sigma-channel="4.517072154119484" sigma-noise="0.34422809656423803" total="7.5931572767308895">
        <stand>3.8482913697248263e-07 6.195274522038389e-09 0.0015652947783190345 1.490947329657101e-08 1.5501637768927253e-20 0.0032849835864131637 6.093733694166398 0.00015652947783190344</stand>
        <channel-parameters>0.09188934965130242 0.0012337208549150606 5.3858116034894595e-05 0.10435113374694681 0.10405540663487815 4.513732267338184 5.695873629624683e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="5.234544863707173" sigma-channel="2.7310557897384427" sigma-noise="0.3302689828720116" total="5.9133918572909">
        <stand>1.5676717442356596e-06 1.1693028968888625e-05 2.9624920882222434 2.814030315323385e-05 1.1430481463049726e-21 4.305384477414582 0.0012101084551468517 0.29624920882222433</stand>
        <channel-parameters>0.1035805379296935 2.3185385414251076 0.11312012047765883 0.08133149769961519 0.08590672014265886 0.001001500090009513 1.4302181263742098</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="6.0941487177970455" sigma-channel="4.526720630235835" sigma-noise="0.3000860077708409" total="7.597361375562566">
        <stand>2.99096580497774e-06 8.185990066322036e-09 0.0020697265601657107 1.970030542886228e-08 1.2918031474106045e-20 0.0014623429795587734 6.094148187365132 0.00020697265601657102</stand>
        <channel-parameters>0.10059155168310284 0.001649433797547854 7.811139709459196e-05 0.1136141499494212 0.11320923196082266 4.522759530632759 3.3645210034244925e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="0.2539588469110174" sigma-channel="0.2235177247824756" sigma-noise="0.2990159518136188" total="0.4515150148724984">
        <stand>2.5459939940672213e-06 4.965617034947226e-09 5.484207219033387e-06 1.1950194348958175e-08 5.786201597776666e-21 0.17962708357232945 0.1795249473884156 5.48420721903336e-07</stand>
        <channel-parameters>0.08986127804837767 4.0083085664234016e-05 4.1935261258566265e-05 0.10650489030023012 0.10061569225920199 0.14289265257222158 3.589482778034076e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="0.1754479120185723" sigma-channel="0.21967091823063578" sigma-noise="0.34422809656423803" total="0.4444437699104418">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680846e-05 3.504240308731023e-26 0.00012218147404023435 9.793532112661663e-05 0.017457712258469853</stand>
        <channel-parameters>0.09188934965130244 0.1383601480979351 0.14376408249414838 1.6917263935519603e-05 9.483357585581715e-05 7.254235929353455e-05 5.654988693711266e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="0.25399277953653004" sigma-channel="0.2466767286030266" sigma-noise="0.3302689828720116" total="0.4841893653709225">
        <stand>1.9232941231933906e-06 3.2467347885062686e-09 9.239987144945748e-05 7.813552968171436e-09 1.345628278552713e-21 0.17952917734549786 0.17967080428252222 9.239987144945747e-06</stand>
        <channel-parameters>0.10358053792969352 2.5192768674564825e-05 3.140940054216139e-05 0.11513250481994519 0.12146597597041851 0.14869768564602845 1.6559421735880192e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="0.17546002002562247" sigma-channel="0.23309168979146772" sigma-noise="0.3000860077708409" total="0.4185326349725608">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 1.4016961234924092e-24 5.868888532902438e-05 0.00010442543771963761 0.017458919936053377</stand>
        <channel-parameters>0.10059155168310281 0.13895761112041002 0.15780951600011356 8.345772625664536e-05 2.891067248896698e-05 7.749912361274376e-05 2.7280268649734667e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="0.2535872465369942" sigma-channel="0.22338209792013736" sigma-noise="0.2990159518136188" total="0.4512389530131685">
        <stand>2.5459939940672213e-06 4.965617034946708e-09 0.0001105781436727129 1.1950194348958175e-08 3.399954117143188e-21 0.1793681818621259 0.17925829014415548 1.1057814367271295e-05</stand>
        <channel-parameters>0.08986127804837767 3.980526206857125e-05 4.1935261258566265e-05 0.10650489030023012 0.10061569225920199 0.14268040707924567 3.584309152701542e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="0.17544784232046426" sigma-channel="0.21955401995950238" sigma-noise="0.34422809656423803" total="0.4443859758357845">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680846e-05 4.4503851920884e-24 0.00015039173079606726 9.23100501905093e-05 0.017457703446240282</stand>
        <channel-parameters>0.09188934965130244 0.1381744726270014 0.14376408249414838 1.6917263935519603e-05 9.483357585581715e-05 6.837562536468984e-05 6.960658675630081e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="0.2536139836168619" sigma-channel="0.24654188861035278" sigma-noise="0.3302689828720116" total="0.48392205629924184">
        <stand>1.9232941231933906e-06 3.2467347885062686e-09 2.359711735495021e-05 7.813552968169904e-09 5.93870613601264e-21 0.17926391503530856 0.17940039265881286 2.3597117354950217e-06</stand>
        <channel-parameters>0.10358053792969352 2.845696430470855e-05 3.140940054216139e-05 0.11513250481994519 0.12146597597041851 0.14847388978349005 1.65349544569119e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="0.1754600915168528" sigma-channel="0.2329700757143336" sigma-noise="0.3000860077708409" total="0.4184649471022464">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169755e-05 2.523053022286337e-24 6.29936638619696e-05 0.0001469511097159699 0.01745892387002245</stand>
        <channel-parameters>0.10059155168310281 0.13875349370650275 0.15780951600011356 8.345772625664536e-05 2.891067248896698e-05 0.0001090594635330521 2.9281252553211173e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="1.0152779618184022" sigma-channel="0.5965492690884381" sigma-noise="0.2990159518136188" total="1.2149365866756516">
        <stand>2.5459939940672217e-06 4.9656170349479565e-09 0.0001521580785107308 1.1950194348957456e-08 4.7724949612669555e-21 0.7181199817240126 0.7176998036872722 1.521580785107308e-05</stand>
        <channel-parameters>0.0898612780483777 0.0001599156072634419 4.1935261258566265e-05 0.10650489030023012 0.10061569225920199 0.5712522420494225 0.00014350170674137507</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="0.7017915213864765" sigma-channel="0.578878398407844" sigma-noise="0.34422809656423803" total="0.9726790437227556">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680847e-05 8.830685578002179e-24 0.0005310412812946868 0.0003833033781023055 0.06983083581543019</stand>
        <channel-parameters>0.09188934965130244 0.5531620791853398 0.1437640824941484 1.6917263935519603e-05 9.483357585581716e-05 0.0002839193362808711 0.0002457845974772329</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="1.0154028991442252" sigma-channel="0.6261910462385776" sigma-noise="0.3302689828720116" total="1.2378351566453327">
        <stand>1.9232941231933906e-06 3.2467347885067165e-09 0.00019560262231973 7.81355296816952e-09 9.97559097167078e-21 0.7177188159167074 0.7182775996945248 1.9560262231973002e-05</stand>
        <channel-parameters>0.10358053792969352 0.00010566736814347492 3.1409400542161386e-05 0.11513250481994519 0.12146597597041851 0.594455048790306 6.620098602506833e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="0.7018401625864257" sigma-channel="0.5861995090497805" sigma-noise="0.3000860077708409" total="0.9624245894039621">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169756e-05 4.48542759517571e-24 0.0002412127091155154 0.0004814902588730488 0.06983568564521395</stand>
        <channel-parameters>0.10059155168310281 0.5555242683607793 0.15780951600011356 8.345772625664534e-05 2.8910672488966988e-05 0.0003573370043314375 0.00011212255045415339</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="1.014906361434551" sigma-channel="0.5963460270405253" sigma-noise="0.2990159518136188" total="1.2145262639755234">
        <stand>2.5459939940672217e-06 4.965617034946922e-09 0.0002682176673039873 1.195019434896205e-08 1.7941710380702838e-22 0.7178610800138093 0.717433146443012 2.6821766730398728e-05</stand>
        <channel-parameters>0.0898612780483777 0.00015963778366777912 4.1935261258566265e-05 0.10650489030023012 0.10061569225920199 0.5710399965564465 0.0001434499704880497</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="0.7017914516904739" sigma-channel="0.578700977707467" sigma-noise="0.34422809656423803" total="0.9725734140565633">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680848e-05 2.102544185238614e-24 0.0005592515380505197 0.0003776781071661983 0.06983082700341033</stand>
        <channel-parameters>0.09188934965130244 0.5529764037144062 0.1437640824941484 1.6917263935519603e-05 9.483357585581716e-05 0.0002797526023520264 0.00025884129729642104</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="1.0150241032155596" sigma-channel="0.6259785970865444" sigma-noise="0.3302689828720116" total="1.2374169609175">
        <stand>1.9232941231933906e-06 3.246734788506199e-09 7.960839405829884e-05 7.813552968172583e-09 7.894352567509249e-22 0.7174535536065181 0.7180071880708156 7.960839405829884e-06</stand>
        <channel-parameters>0.10358053792969352 0.00010893156377361863 3.1409400542161386e-05 0.11513250481994519 0.12146597597041851 0.5942312529277679 6.617651874610004e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="0.7018402340767177" sigma-channel="0.5860060970025871" sigma-noise="0.3000860077708409" total="0.9623068491665787">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.364070696381783e-24 0.00024551748764846057 0.0005240159308693811 0.0698356895790894</stand>
        <channel-parameters>0.10059155168310281 0.5553201509468719 0.15780951600011356 8.345772625664534e-05 2.8910672488966988e-05 0.00038889734425174584 0.00011412353435762991</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="3.045462280581733" sigma-channel="1.7221431306957515" sigma-noise="0.2990159518136188" total="3.511413960855037">
        <stand>2.5459939940672213e-06 4.965617034948046e-09 0.0005725456098137872 1.195019434895418e-08 7.535518359895193e-21 2.1541010434618344 2.1528327538175565 5.725456098137872e-05</stand>
        <channel-parameters>0.08986127804837768 0.000479468998194663 4.193526125856625e-05 0.10650489030023012 0.10061569225920192 1.7135444806552913 0.0004304533839707998</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="2.105374490518505" sigma-channel="1.6680501821399385" sigma-noise="0.34422809656423803" total="2.7080410148163145">
        <stand>2.7249562998547034e-06 1.653711683645174e-05 2.094924986333759 3.979802686680847e-05 5.256360463096535e-24 0.0016213341006398934 0.001144284863370809 0.20949249863337588</stand>
        <channel-parameters>0.09188934965130244 1.6593005620850858 0.14376408249414843 1.6917263935519603e-05 9.483357585581714e-05 0.0008475912749137684 0.000750410492250887</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="3.0458298970356754" sigma-channel="1.7939709093811098" sigma-noise="0.3302689828720116" total="3.550280127881369">
        <stand>1.9232941231933906e-06 3.246734788506486e-09 0.0004708018598465783 7.813552968172368e-09 1.0119124654716402e-20 2.1528911854399335 2.154562387459866 4.708018598465782e-05</stand>
        <channel-parameters>0.10358053792969354 0.00032026630006056845 3.140940054216137e-05 0.11513250481994527 0.12146597597041853 1.7831413505083802 0.00019857849079623664</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="2.1055205548529834" sigma-channel="1.6768447891847635" sigma-noise="0.3000860077708409" total="2.708334703463431">
        <stand>1.425233159052797e-06 1.653826686499576e-05 2.0950706086991677 3.980079451169756e-05 6.5178869742397045e-24 0.0007279429058794913 0.0014869964486154792 0.20950706086991674</stand>
        <channel-parameters>0.10059155168310277 1.6663686876684303 0.15780951600011361 8.345772625664531e-05 2.891067248896699e-05 0.0011035713529146212 0.00033836863526593667</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="3.045090680192403" sigma-channel="1.721931944983242" sigma-noise="0.2990159518136188" total="3.5109880964177886">
        <stand>2.5459939940672213e-06 4.965617034947742e-09 0.0006885816276303671 1.1950194348955973e-08 9.903824130147969e-21 2.1538421417516305 2.1525660965732953 6.885816276303672e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004791911745990001 4.193526125856625e-05 0.10650489030023012 0.10061569225920192 1.7133322351623148 0.0004304016477174745</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="2.1053744208404876" sigma-channel="1.6678654845358853" sigma-noise="0.34422809656423803" total="2.7079271978581296">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 2.0949248982314566 3.979802686680847e-05 5.571742090882327e-24 0.0016495443573957263 0.0011386595924347022 0.20949248982314567</stand>
        <channel-parameters>0.09188934965130244 1.6591148866141519 0.14376408249414843 1.6917263935519603e-05 9.483357585581714e-05 0.000843424540984924 0.0007634671920700752</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="3.0454511011096783" sigma-channel="1.7937484652450313" sigma-noise="0.3302689828720116" total="3.5498427524140235">
        <stand>1.9232941231933906e-06 3.2467347885059526e-09 0.00035483118928750825 7.813552968173804e-09 9.79617386786375e-21 2.1526259231297438 2.1542919758361556 3.5483118928750846e-05</stand>
        <channel-parameters>0.10358053792969354 0.0003235304956907121 3.140940054216137e-05 0.11513250481994527 0.12146597597041853 1.7829175546458416 0.0001985540235172684</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="2.105520626335245" sigma-channel="1.6766419686260094" sigma-noise="0.3000860077708409" total="2.708209188918224">
        <stand>1.425233159052797e-06 1.653826686499576e-05 2.0950706480299317 3.980079451169756e-05 7.46403185759708e-24 0.0007322476844124366 0.001529522120611811 0.20950706480299322</stand>
        <channel-parameters>0.10059155168310277 1.666164570254523 0.15780951600011361 8.345772625664531e-05 2.891067248896699e-05 0.0011351316928349291 0.0003403696191694132</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="6.090738760134828" sigma-channel="3.431290558443301" sigma-noise="0.2990159518136188" total="6.997161144357752">
        <stand>2.5459939940672213e-06 4.965617034947985e-09 0.0012031490116289464 1.1950194348956405e-08 6.889616786189891e-21 4.308072636068567 4.305532179012982 0.00012031490116289462</stand>
        <channel-parameters>0.08986127804837771 0.0009587990845914944 4.193526125856625e-05 0.10650489030023014 0.10061569225920201 3.426982838564094 0.0008608808998149368</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="4.210748945429658" sigma-channel="3.3228924386890686" sigma-noise="0.34422809656423803" total="5.374989657943371">
        <stand>2.7249562998547042e-06 1.6537116836451735e-05 4.1898499285861615 3.979802686680847e-05 3.784579533429505e-24 0.003256773329657703 0.0022857570912735653 0.41898499285861596</stand>
        <channel-parameters>0.09188934965130242 3.318508286434705 0.14376408249414843 1.691726393551961e-05 9.483357585581714e-05 0.001693099182863115 0.0015073493344113676</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="6.091470395265371" sigma-channel="3.571598125865756" sigma-noise="0.3302689828720116" total="7.069045363422811">
        <stand>1.9232941231933906e-06 3.2467347885062674e-09 0.0008835786237249277 7.813552968173588e-09 7.535518359895193e-21 4.305649739724772 4.308989569107874 8.835786237249279e-05</stand>
        <channel-parameters>0.1035805379296935 0.0006421646979362087 3.140940054216139e-05 0.11513250481994522 0.12146597597041855 3.5661708030854906 0.0003971447479529892</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="4.211041144635536" sigma-channel="3.3378864668791133" sigma-noise="0.3000860077708409" total="5.381858898154794">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 5.8871237186681195e-24 0.001458038201025455 0.0029952557332291233 0.4190141237077201</stand>
        <channel-parameters>0.10059155168310284 3.332635316629907 0.1578095160001135 8.345772625664537e-05 2.891067248896699e-05 0.002222922875789396 0.0006777377624836116</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="6.0903671597288085" sigma-channel="3.4310785793339917" sigma-noise="0.2990159518136188" total="6.996733730627937">
        <stand>2.5459939940672213e-06 4.965617034947912e-09 0.0013191054632593622 1.1950194348955831e-08 9.257922556442665e-21 4.307813734358363 4.305265521768723 0.0001319105463259362</stand>
        <channel-parameters>0.08986127804837771 0.0009585212609958314 4.193526125856625e-05 0.10650489030023014 0.10061569225920201 3.426770593071119 0.0008608291635616114</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="4.210748875812355" sigma-channel="3.322707012036281" sigma-noise="0.34422809656423803" total="5.374874972076497">
        <stand>2.7249562998547042e-06 1.653711683645174e-05 4.189849840544271 3.979802686680847e-05 7.043523020549357e-24 0.0032849835864135367 0.0022801318203374576 0.4189849840544271</stand>
        <channel-parameters>0.09188934965130242 3.3183226109637713 0.14376408249414843 1.691726393551961e-05 9.483357585581714e-05 0.0016889324489342702 0.0015204060342305559</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="6.091091599350208" sigma-channel="3.571374670685535" sigma-noise="0.3302689828720116" total="7.068606051488243">
        <stand>1.9232941231933906e-06 3.2467347885064374e-09 0.000767687474543245 7.81355296817201e-09 8.396720458168929e-21 4.305384477414581 4.308719157484165 7.676874745432452e-05</stand>
        <channel-parameters>0.1035805379296935 0.0006454288935663524 3.140940054216139e-05 0.11513250481994522 0.12146597597041855 3.5659470072229515 0.00039712028067402086</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="4.2110412160906945" sigma-channel="3.337682692177126" sigma-noise="0.3000860077708409" total="5.3817325731899">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 4.190141276380998 3.980079451169756e-05 5.466614881620397e-24 0.0014623429795584007 0.0030377814052254567 0.41901412763809975</stand>
        <channel-parameters>0.10059155168310284 3.3324311992160003 0.1578095160001135 8.345772625664537e-05 2.891067248896699e-05 0.0022544832157097047 0.0006797387463870882</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="0.2539588711657803" sigma-channel="0.2235177289497083" sigma-noise="0.2990159518136188" total="0.45151503057776166">
        <stand>2.5459939940672213e-06 4.9656170349472434e-09 0.0001105781436727129 1.1950194348965087e-08 3.399954117143188e-21 0.17962708357232945 0.1795249473884156 1.1057814367271291e-05</stand>
        <channel-parameters>0.08986127804837767 5.890292444644232e-05 4.193526125856626e-05 0.10650489030023018 0.10061569225920199 0.14289265257222158 3.589482778036144e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="0.17544782345679913" sigma-channel="0.21966094124105942" sigma-noise="0.34422809656423803" total="0.44443880380416234">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680847e-05 1.14763870110941e-24 0.00012218147404020324 9.793532112658554e-05 0.017457703446240282</stand>
        <channel-parameters>0.09188934965130244 0.13834430733608094 0.14376408249414838 1.6917263935519603e-05 9.483357585579167e-05 7.254235929351151e-05 5.654988693709826e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="0.25399276366851664" sigma-channel="0.24667672769807863" sigma-noise="0.3302689828720116" total="0.48418935658594986">
        <stand>1.9232941231933906e-06 3.2467347885102693e-09 2.3597117354920003e-05 7.813552968170837e-09 5.93870613601264e-21 0.17952917734549786 0.17967080428252222 2.3597117354919995e-06</stand>
        <channel-parameters>0.10358053792969352 1.3719198322000661e-05 3.140940054218908e-05 0.11513250481994519 0.12146597597041847 0.14869768564602845 1.6559421735880178e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="0.17546005956151195" sigma-channel="0.23307773328883993" sigma-noise="0.3000860077708409" total="0.4185248789692605">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169756e-05 2.5843772276891296e-24 5.868888532905552e-05 0.00010442543771960655 0.01745892387002245</stand>
        <channel-parameters>0.10059155168310281 0.138934198790337 0.15780951600011356 8.345772625664536e-05 2.8910672488939256e-05 7.749912361272067e-05 2.728026864974913e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="0.25358722224668667" sigma-channel="0.22338209535934375" sigma-noise="0.2990159518136188" total="0.4512389380948034">
        <stand>2.5459939940672213e-06 4.965617034946726e-09 5.484207219033387e-06 1.1950194348965087e-08 5.786201597776666e-21 0.17936818186212597 0.17925829014415548 5.48420721903336e-07</stand>
        <channel-parameters>0.08986127804837767 2.0985423286362924e-05 4.193526125856626e-05 0.10650489030023018 0.10061569225920199 0.14268040707924567 3.584309152703607e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="0.1754479308822279" sigma-channel="0.2195639895546119" sigma-noise="0.34422809656423803" total="0.44439093647849204">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680847e-05 1.14763870110941e-24 0.00015039173079603622 9.231005019047824e-05 0.017457712258469853</stand>
        <channel-parameters>0.09188934965130244 0.13819031338885557 0.14376408249414838 1.6917263935519603e-05 9.483357585579167e-05 6.837562536466682e-05 6.960658675628643e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="0.25361399950857466" sigma-channel="0.246541890201662" sigma-noise="0.3302689828720116" total="0.48392206543849264">
        <stand>1.9232941231933906e-06 3.2467347885102693e-09 9.239987144948769e-05 7.813552968170837e-09 1.345628278552713e-21 0.17926391503530856 0.17940039265881286 9.239987144948768e-06</stand>
        <channel-parameters>0.10358053792969352 3.993053465732003e-05 3.140940054218908e-05 0.11513250481994519 0.12146597597041847 0.14847388978349005 1.65349544569119e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="0.1754600519809705" sigma-channel="0.23298402050712924" sigma-noise="0.3000860077708409" total="0.41847269410640464">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 4.827091025276984e-24 6.299366386200066e-05 0.0001469511097159388 0.017458919936053377</stand>
        <channel-parameters>0.10059155168310281 0.13877690603657578 0.15780951600011356 8.345772625664536e-05 2.8910672488939256e-05 0.00010905946353302906 2.9281252553225606e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="1.0152779860859054" sigma-channel="0.5965492744302922" sigma-noise="0.2990159518136188" total="1.2149366095780323">
        <stand>2.5459939940672217e-06 4.965617034946473e-09 0.0002682176673039873 1.1950194348965208e-08 1.7941710380702838e-22 0.7181199817240126 0.7176998036872722 2.682176673039872e-05</stand>
        <channel-parameters>0.0898612780483777 0.0001787354460456502 4.193526125856626e-05 0.10650489030023018 0.10061569225920199 0.5712522420494225 0.0001435017067414577</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="0.7017914328268118" sigma-channel="0.5788632613809881" sigma-noise="0.34422809656423803" total="0.972669971280075">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680847e-05 6.833268602025496e-24 0.0005310412812945625 0.00038330337810218106 0.06983082700341033</stand>
        <channel-parameters>0.09188934965130244 0.5531462384234856 0.1437640824941484 1.6917263935519603e-05 9.483357585579167e-05 0.00028391933628077893 0.0002457845974771753</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="1.0154028832677102" sigma-channel="0.6261910444075699" sigma-noise="0.3302689828720116" total="1.2378351426954783">
        <stand>1.9232941231933906e-06 3.246734788510819e-09 7.960839405841973e-05 7.813552968171722e-09 7.894352567509249e-22 0.7177188159167074 0.7182775996945248 7.960839405841974e-06</stand>
        <channel-parameters>0.10358053792969352 9.41937977909817e-05 3.140940054218908e-05 0.11513250481994519 0.12146597597041849 0.594455048790306 6.620098602506829e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="0.701840202121373" sigma-channel="0.5861773219114433" sigma-noise="0.3000860077708409" total="0.9624111045166107">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.609367517992954e-24 0.00024121270911563975 0.00048149025887292445 0.0698356895790894</stand>
        <channel-parameters>0.10059155168310281 0.5555008560307062 0.15780951600011356 8.345772625664534e-05 2.8910672488939256e-05 0.00035733700433134523 0.00011212255045421123</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="1.014906337158162" sigma-channel="0.596346022299546" sigma-noise="0.2990159518136188" total="1.214526241361335">
        <stand>2.5459939940672217e-06 4.96561703494699e-09 0.00015215807851073072 1.1950194348968269e-08 4.7724949612669555e-21 0.7178610800138091 0.717433146443012 1.5215807851073073e-05</stand>
        <channel-parameters>0.0898612780483777 0.0001408179448855708 4.193526125856626e-05 0.10650489030023018 0.10061569225920199 0.5710399965564465 0.00014344997048813232</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="0.7017915402501363" sigma-channel="0.5787161143302926" sigma-noise="0.34422809656423803" total="0.9725824846337967">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680846e-05 4.59055480443764e-24 0.0005592515380503953 0.000377678107166074 0.06983083581543019</stand>
        <channel-parameters>0.09188934965130244 0.5529922444762602 0.1437640824941484 1.6917263935519603e-05 9.483357585579167e-05 0.00027975260235193436 0.0002588412972963635</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="1.0150241190979994" sigma-channel="0.6259785991883021" sigma-noise="0.3302689828720116" total="1.2374169750087203">
        <stand>1.9232941231933906e-06 3.246734788510819e-09 0.00019560262231985094 7.813552968171722e-09 9.97559097167078e-21 0.7174535536065181 0.7180071880708156 1.956026223198509e-05</stand>
        <channel-parameters>0.10358053792969352 0.00012040513412630109 3.140940054218908e-05 0.11513250481994519 0.12146597597041849 0.5942312529277679 6.617651874610002e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="0.7018401945417722" sigma-channel="0.5860282834042083" sigma-noise="0.3000860077708409" total="0.9623203311184675">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169757e-05 4.7307244167868816e-24 0.00024551748764858487 0.0005240159308692567 0.06983568564521395</stand>
        <channel-parameters>0.10059155168310281 0.555343563276945 0.15780951600011356 8.345772625664534e-05 2.8910672488939256e-05 0.0003888973442516536 0.0001141235343576877</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="3.045462304847269" sigma-channel="1.7221431360382937" sigma-noise="0.2990159518136188" total="3.5114139845208303">
        <stand>2.5459939940672213e-06 4.965617034946639e-09 0.0006885816276303671 1.1950194348968606e-08 9.903824130147969e-21 2.1541010434618353 2.1528327538175565 6.88581627630367e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004982888369768711 4.1935261258566245e-05 0.10650489030023018 0.10061569225920192 1.7135444806552913 0.00043045338397104785</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="2.1053744019768263" sigma-channel="1.668034424470285" sigma-noise="0.34422809656423803" total="2.7080312398828474">
        <stand>2.7249562998547034e-06 1.653711683645174e-05 2.0949248982314566 3.979802686680846e-05 5.046106044572674e-24 0.0016213341006395203 0.001144284863370436 0.20949248982314567</stand>
        <channel-parameters>0.09188934965130244 1.6592847213232316 0.14376408249414843 1.6917263935519603e-05 9.483357585579162e-05 0.0008475912749134922 0.0007504104922507142</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="3.0458298811604108" sigma-channel="1.793970907369496" sigma-noise="0.3302689828720116" total="3.5502801132453037">
        <stand>1.9232941231933906e-06 3.2467347885108276e-09 0.00035483118928787097 7.81355296816957e-09 9.79617386786375e-21 2.1528911854399335 2.154562387459866 3.548311892878711e-05</stand>
        <channel-parameters>0.10358053792969354 0.00030879272970826447 3.140940054218908e-05 0.11513250481994527 0.12146597597041851 1.7831413505083802 0.00019857849079623664</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="2.1055205943799" sigma-channel="1.67682152312545" sigma-noise="0.3000860077708409" total="2.708320329251044">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 2.0950706480299317 3.980079451169756e-05 6.307632555715842e-24 0.0007279429058798646 0.001486996448615106 0.20950706480299322</stand>
        <channel-parameters>0.10059155168310277 1.6663452753383574 0.15780951600011361 8.345772625664531e-05 2.8910672488939256e-05 0.0011035713529143443 0.00033836863526611014</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="3.045090655923907" sigma-channel="1.721931939848772" sigma-noise="0.2990159518136188" total="3.5109880728514944">
        <stand>2.5459939940672213e-06 4.965617034946542e-09 0.0005725456098137872 1.1950194348966953e-08 7.535518359895193e-21 2.153842141751631 2.1525660965732953 5.725456098137869e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004603713358167918 4.1935261258566245e-05 0.10650489030023018 0.10061569225920192 1.7133322351623148 0.00043040164771772246</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="2.1053745093821656" sigma-channel="1.6678812421886238" sigma-noise="0.34422809656423803" total="2.7079369721736697">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 2.094924986333759 3.979802686680846e-05 7.35890464833515e-24 0.001649544357395353 0.0011386595924343288 0.20949249863337588</stand>
        <channel-parameters>0.09188934965130244 1.6591307273760054 0.14376408249414843 1.6917263935519603e-05 9.483357585579162e-05 0.0008434245409846475 0.0007634671920699023</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="3.045451116986917" sigma-channel="1.7937484673511637" sigma-noise="0.3302689828720116" total="3.5498427670995265">
        <stand>1.9232941231933906e-06 3.2467347885107544e-09 0.0004708018598469408 7.813552968170215e-09 1.0119124654716402e-20 2.1526259231297433 2.1542919758361556 4.708018598469409e-05</stand>
        <channel-parameters>0.10358053792969354 0.0003350040660435838 3.140940054218908e-05 0.11513250481994527 0.12146597597041851 1.7829175546458416 0.0001985540235172683</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="2.105520586808329" sigma-channel="1.6766652346535929" sigma-noise="0.3000860077708409" total="2.7082235621583237">
        <stand>1.4252331590527973e-06 1.6538266864995762e-05 2.0950706086991677 3.980079451169756e-05 5.99225092793005e-24 0.0007322476844128093 0.0015295221206114377 0.20950706086991674</stand>
        <channel-parameters>0.10059155168310277 1.6661879825845962 0.15780951600011361 8.345772625664531e-05 2.8910672488939256e-05 0.001135131692834652 0.0003403696191695867</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="6.090738784384465" sigma-channel="3.4312905637537043" sigma-noise="0.2990159518136188" total="6.997161168070188">
        <stand>2.5459939940672213e-06 4.965617034946457e-09 0.001319105463259362 1.1950194348968029e-08 9.257922556442665e-21 4.308072636068568 4.305532179012982 0.00013191054632593615</stand>
        <channel-parameters>0.08986127804837771 0.0009776189233737023 4.1935261258566245e-05 0.10650489030023014 0.10061569225920201 3.426982838564094 0.0008608808998154327</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="4.210748856948693" sigma-channel="3.322876618827271" sigma-noise="0.34422809656423803" total="5.374979808586068">
        <stand>2.7249562998547042e-06 1.6537116836451735e-05 4.189849840544271 3.979802686680847e-05 6.938395811287426e-24 0.003256773329656957 0.0022857570912728185 0.4189849840544271</stand>
        <channel-parameters>0.09188934965130242 3.31849244567285 0.14376408249414843 1.691726393551961e-05 9.483357585579169e-05 0.001693099182862562 0.001507349334411022</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="6.091470379400499" sigma-channel="3.5715981238212646" sigma-noise="0.3302689828720116" total="7.069045348718916">
        <stand>1.9232941231933906e-06 3.2467347885108516e-09 0.0007676874745439706 7.813552968170286e-09 8.396720458168929e-21 4.305649739724772 4.308989569107874 7.676874745439705e-05</stand>
        <channel-parameters>0.1035805379296935 0.0006306911275841886 3.140940054218908e-05 0.11513250481994522 0.12146597597041851 3.5661708030854906 0.000397144747952989</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="4.2110411841353494" sigma-channel="3.337863091381487" sigma-noise="0.3000860077708409" total="5.381844431359073">
        <stand>1.4252331590527977e-06 1.653826686499576e-05 4.190141276380998 3.980079451169756e-05 6.5178869742397045e-24 0.0014580382010262016 0.002995255733228377 0.41901412763809975</stand>
        <channel-parameters>0.10059155168310284 3.3326119042998337 0.1578095160001135 8.345772625664537e-05 2.8910672488939256e-05 0.0022229228757888416 0.0006777377624839585</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="6.090367135477693" sigma-channel="3.431078574128013" sigma-noise="0.2990159518136188" total="6.996733706965421">
        <stand>2.5459939940672213e-06 4.965617034946481e-09 0.0012031490116289464 1.1950194348967886e-08 6.889616786189891e-21 4.307813734358363 4.305265521768723 0.00012031490116289459</stand>
        <channel-parameters>0.08986127804837771 0.000939701422213623 4.1935261258566245e-05 0.10650489030023014 0.10061569225920201 3.426770593071119 0.0008608291635621073</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="4.210748964293319" sigma-channel="3.3227228318959243" sigma-noise="0.34422809656423803" total="5.374884821125376">
        <stand>2.7249562998547042e-06 1.653711683645174e-05 4.1898499285861615 3.979802686680847e-05 4.7307244167868816e-24 0.0032849835864127894 0.0022801318203367117 0.41898499285861596</stand>
        <channel-parameters>0.09188934965130242 3.3183384517256256 0.14376408249414843 1.691726393551961e-05 9.483357585579169e-05 0.0016889324489337174 0.0015204060342302102</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="6.091091615216067" sigma-channel="3.5713746727775013" sigma-noise="0.3302689828720116" total="7.068606066216973">
        <stand>1.9232941231933906e-06 3.2467347885107304e-09 0.0008835786237256534 7.813552968168708e-09 7.535518359895193e-21 4.305384477414582 4.308719157484165 8.835786237256533e-05</stand>
        <channel-parameters>0.1035805379296935 0.0006569024639195077 3.140940054218908e-05 0.11513250481994522 0.12146597597041851 3.5659470072229515 0.00039712028067402075</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="4.211041176590881" sigma-channel="3.337706067670616" sigma-noise="0.3000860077708409" total="5.381747039500184">
        <stand>1.4252331590527977e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 6.307632555715842e-24 0.0014623429795591466 0.00303778140522471 0.4190141237077201</stand>
        <channel-parameters>0.10059155168310284 3.332454611546073 0.1578095160001135 8.345772625664537e-05 2.8910672488939256e-05 0.002254483215709151 0.0006797387463874351</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="0.25395884720496437" sigma-channel="0.20928062606505424" sigma-noise="0.2990159518136188" total="0.4446391975060902">
        <stand>3.913922918087805e-07 4.8823001401258855e-09 3.050329767605219e-05 1.1749684910019508e-08 6.421450280943426e-21 0.25395883656926366 6.679933710275757e-05 3.050329767606217e-06</stand>
        <channel-parameters>0.08986127804837767 2.842748204154248e-05 4.123163958838702e-05 0.10644088563215667 0.10067619445511398 5.316884704624053e-05 0.1194067316129007</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="0.17965324841327276" sigma-channel="0.23392483238950101" sigma-noise="0.34422809656423803" total="0.4533090549924363">
        <stand>1.1344877916510587e-06 1.0657178508693195e-08 0.00011231593975381787 2.5647437870092475e-08 4.3598356225107904e-21 1.7144619142905043e-05 0.17965321213158497 1.1231593975381785e-05</stand>
        <channel-parameters>0.09188934965130244 7.683638074706339e-05 9.264731606064881e-05 2.0288302606171422e-08 0.14715657666083592 0.13307219206273763 0.08314982734103075</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="0.17537274065411024" sigma-channel="0.2344778853249983" sigma-noise="0.3302689828720116" total="0.4413763449918108">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.17450236351810336 3.978098699617897e-05 2.1163421314542424e-23 0.00010014536756863215 2.5566482738263113e-05 0.01745023635181033</stand>
        <channel-parameters>0.10358053792969352 0.13666908443845288 0.15991405697457128 6.71991185459462e-05 2.3217411003619113e-05 2.1159123923722953e-05 3.326993760703092e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="0.17967230655222757" sigma-channel="0.2459813890082775" sigma-noise="0.3000860077708409" total="0.4275986360362722">
        <stand>1.8975497419608995e-06 2.9864231083505097e-09 3.1390256336894246e-05 7.187090003489863e-09 1.6685790654053643e-21 0.00011533924393636206 0.1796722667521452 3.1390256336894243e-06</stand>
        <channel-parameters>0.10059155168310281 5.978552745274579e-06 2.8496697335188223e-05 1.706285136103113e-08 0.16010202923959518 0.133343402861196 0.08351682325964431</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="0.25358724912421865" sigma-channel="0.20918097760847432" sigma-noise="0.2990159518136188" total="0.44438014554053823">
        <stand>3.913922918087805e-07 4.8823001401258855e-09 0.00013358518218323345 1.1749684910017978e-08 7.357783291436355e-21 0.25358721026864917 4.10237515300552e-05 1.3358518218322344e-05</stand>
        <channel-parameters>0.08986127804837767 5.0120438304545945e-05 4.123163958838702e-05 0.10644088563215667 0.10067619445511398 3.265280263199556e-05 0.11923199469234529</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="0.179432718489451" sigma-channel="0.23379567600305018" sigma-noise="0.34422809656423803" total="0.45315505188232885">
        <stand>1.1344877916510587e-06 1.0657178508692677e-08 0.00011233476039137728 2.5647437870095535e-08 8.952913479970716e-21 4.106995021890122e-05 0.17943267827014273 1.123347603913773e-05</stand>
        <channel-parameters>0.09188934965130244 0.00010137357241740416 9.264731606064881e-05 2.0288302606171422e-08 0.14715657666083592 0.13290883887791016 0.08304775235878671</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="0.1753726786118511" sigma-channel="0.2343658255377022" sigma-noise="0.3302689828720116" total="0.44131679962446185">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.1745022999417293 3.978098699617897e-05 2.593356843480253e-23 9.650425306013694e-05 4.4932907449269085e-05 0.01745022999417293</stand>
        <channel-parameters>0.10358053792969352 0.13647673522791914 0.15991405697457128 6.71991185459462e-05 2.3217411003619113e-05 3.718700639057275e-05 3.2062171564874814e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="0.1794386594727452" sigma-channel="0.24585055943100795" sigma-noise="0.3000860077708409" total="0.427425247436036">
        <stand>1.8975497419608995e-06 2.9864231083510276e-09 3.130497278519953e-05 7.18709000348374e-09 3.965117994135328e-21 0.00014845337307163535 0.17943859529535372 3.1304972785199554e-06</stand>
        <channel-parameters>0.10059155168310281 4.416955936773366e-05 2.8496697335188223e-05 1.706285136103113e-08 0.16010202923959518 0.13316998407062056 0.08340821371728133</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="1.0152779402101606" sigma-channel="0.5073634162309621" sigma-noise="0.2990159518136188" total="1.1737195028821594">
        <stand>3.913922918087805e-07 4.882300140125529e-09 0.00012412148160652765 1.1749684910017495e-08 1.872666020985859e-21 1.015277906826133 0.0002285339700519767 1.2412148160648773e-05</stand>
        <channel-parameters>0.0898612780483777 0.00014624936256063238 4.123163958838701e-05 0.10644088563215667 0.10067619445511398 0.00018190132156359465 0.4773648210707698</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="0.718282197255131" sigma-channel="0.6509146266091541" sigma-noise="0.34422809656423803" total="1.0286457837815852">
        <stand>1.1344877916510585e-06 1.0657178508693342e-08 0.0004492919901955612 2.5647437870089745e-08 3.660108917663379e-21 0.00010446647318561444 0.7182820477341764 4.492919901955612e-05</stand>
        <channel-parameters>0.09188934965130244 0.0003441513104937646 9.264731606064881e-05 2.028830260617143e-08 0.14715657666083592 0.5320437384737092 0.33244619689075694</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="0.7014908486318319" sigma-channel="0.5786545694737844" sigma-noise="0.3302689828720116" total="0.9674751276050519">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.6980093587070959 3.9780986996178975e-05 7.119740247264256e-23 0.0003951197985118297 0.00013131556801956136 0.06980093587070958</stand>
        <channel-parameters>0.10358053792969352 0.5463878139380108 0.15991405697457128 6.71991185459462e-05 2.3217411003619113e-05 0.00010867831939516652 0.00013126810136488917</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="0.7183387526601465" sigma-channel="0.6568511609234468" sigma-noise="0.3000860077708409" total="1.0185851084910167">
        <stand>1.8975497419609e-06 2.986423108350271e-09 0.00012543309900522892 7.1870900034850036e-09 6.674316261621457e-21 0.0005110281694483581 0.7183385598233938 1.2543309900522888e-05</stand>
        <channel-parameters>0.10059155168310281 8.120072091478693e-05 2.8496697335188223e-05 1.7062851361031125e-08 0.16010202923959516 0.533113483258921 0.33390437872503287</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="1.0149063421097613" sigma-channel="0.5071990141135692" sigma-noise="0.2990159518136188" total="1.1733270058305982">
        <stand>3.913922918087805e-07 4.882300140126047e-09 0.0002882060564221973 1.1749684910019025e-08 1.1906567551393922e-20 1.0149062805255182 0.0002027583844792743 2.8820605642215736e-05</stand>
        <channel-parameters>0.0898612780483777 0.00016794231882371992 4.123163958838701e-05 0.10644088563215667 0.10067619445511398 0.0001613852771493497 0.4771900841502143</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="0.7180616673308448" sigma-channel="0.6507289871911371" sigma-noise="0.34422809656423803" total="1.0283743264614273">
        <stand>1.1344877916510585e-06 1.0657178508692824e-08 0.0004493108103852195 2.5647437870092805e-08 1.0549725703853269e-20 0.0001283918042616106 0.7180615138727344 4.4931081038521956e-05</stand>
        <channel-parameters>0.09188934965130244 0.00036868850216410543 9.264731606064881e-05 2.028830260617143e-08 0.14715657666083592 0.531880385288882 0.33234412190851287</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="0.7014907865910914" sigma-channel="0.5784729524073126" sigma-noise="0.3302689828720116" total="0.9673664669536226">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.6980092951322349 3.978098699617897e-05 6.785085297780444e-23 0.0003914786840032445 0.00015068199273056735 0.06980092951322348</stand>
        <channel-parameters>0.10358053792969352 0.5461954647274769 0.15991405697457128 6.71991185459462e-05 2.3217411003619113e-05 0.00012470620186201634 0.00013006033532273354</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="0.7181051055797112" sigma-channel="0.6566552085705798" sigma-noise="0.3000860077708409" total="1.0182939740872283">
        <stand>1.8975497419609e-06 2.986423108350788e-09 0.00012534781748314643 7.187090003488064e-09 8.97085519035142e-21 0.0005441422985836314 0.7181048883666022 1.2534781748314644e-05</stand>
        <channel-parameters>0.10059155168310281 0.00011939172753724602 2.8496697335188223e-05 1.7062851361031125e-08 0.16010202923959516 0.5329400644683455 0.3337957691826698</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="3.045462213378792" sigma-channel="1.4421979751852432" sigma-noise="0.2990159518136188" total="3.3829256025200247">
        <stand>3.913922918087807e-07 4.88230014012673e-09 0.0005364656819107535 1.174968491001644e-08 3.848496876660759e-21 3.0454620941777844 0.0006598263245832277 5.364656819108001e-05</stand>
        <channel-parameters>0.08986127804837768 0.00046044104394501686 4.123163958838703e-05 0.10644088563215669 0.10067619445511403 0.000525187920276539 1.4319197262917538</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="2.1546260615722406" sigma-channel="1.889892568894943" sigma-noise="0.34422809656423803" total="2.886624390119863">
        <stand>1.1344877916510583e-06 1.0657178508693056e-08 0.0013478947926874735 2.56474378700916e-08 1.3133331998674478e-20 0.0003373247506328394 2.1546256093410876 0.00013478947926874737</stand>
        <channel-parameters>0.09188934965130244 0.0010569911231516347 9.264731606064876e-05 2.028830260617143e-08 0.1471565766608359 1.5959678622363005 0.9972365156900266</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="2.1044724801290733" sigma-channel="1.6500084702932816" sigma-noise="0.3302689828720116" total="2.6945147935588514">
        <stand>1.971487912602127e-06 1.6530036326344513e-05 2.09402801253997 3.978098699617897e-05 8.042231508537699e-23 0.0011817182810267817 0.00041331312876969 0.20940280125399705</stand>
        <channel-parameters>0.10358053792969354 1.6389710926034984 0.15991405697457128 6.719911854594619e-05 2.3217411003619103e-05 0.0003420628406523493 0.00039259653805259786</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="2.154782610379139" sigma-channel="1.896390840786905" sigma-noise="0.3000860077708409" total="2.8860765636193095">
        <stand>1.8975497419609004e-06 2.9864231083506677e-09 0.0003762140068335325 7.187090003490109e-09 1.3133331998674478e-20 0.0015661986374803476 2.1547820080133895 3.762140068335323e-05</stand>
        <channel-parameters>0.10059155168310277 0.00028179316936681985 2.8496697335188223e-05 1.7062851361031122e-08 0.16010202923959516 1.599167030986187 1.0016045266327351</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="3.045090615270439" sigma-channel="1.4420244834929428" sigma-noise="0.2990159518136188" total="3.382517110916099">
        <stand>3.913922918087807e-07 4.882300140126669e-09 0.0007005169321754216 1.174968491001558e-08 1.3523564199454765e-21 3.045090467877169 0.0006340507390105255 7.005169321754683e-05</stand>
        <channel-parameters>0.08986127804837768 0.00048213400020810426 4.123163958838703e-05 0.10644088563215669 0.10067619445511403 0.0005046718758622942 1.4317449893711987</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="2.1544055316479236" sigma-channel="1.8897007733700943" sigma-noise="0.34422809656423803" total="2.8863342131733365">
        <stand>1.1344877916510583e-06 1.0657178508693337e-08 0.0013479136090548689 2.5647437870091184e-08 1.3779233572379782e-20 0.00036125008170883536 2.154405075479645 0.00013479136090548686</stand>
        <channel-parameters>0.09188934965130244 0.0010815283148219758 9.264731606064876e-05 2.028830260617143e-08 0.1471565766608359 1.595804509051473 0.9971344407077827</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="2.104472418101308" sigma-channel="1.6498174110250512" sigma-noise="0.3302689828720116" total="2.694397752618919">
        <stand>1.971487912602127e-06 1.653003632634451e-05 2.0940279489780207 3.978098699617897e-05 7.11448388680116e-23 0.0011780771665185488 0.00043267955348069606 0.20940279489780206</stand>
        <channel-parameters>0.10358053792969354 1.6387787433929648 0.15991405697457128 6.719911854594619e-05 2.3217411003619103e-05 0.00035809072311919916 0.0003913887720103295</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="2.15454896329865" sigma-channel="1.896187244717578" sigma-noise="0.3000860077708409" total="2.885768340380213">
        <stand>1.8975497419609004e-06 2.986423108350743e-09 0.00037612874263159374 7.187090003489361e-09 1.3563933047811348e-20 0.001599312766615621 2.1545483365565974 3.761287426315937e-05</stand>
        <channel-parameters>0.10059155168310277 0.000319984175989279 2.8496697335188223e-05 1.7062851361031122e-08 0.16010202923959516 1.5989936121956114 1.0014959170903721</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="6.090738625998383" sigma-channel="2.8689054286504456" sigma-noise="0.2990159518136188" total="6.739222945429812">
        <stand>3.913922918087805e-07 4.882300140126415e-09 0.0011550132341291086 1.1749684910015795e-08 9.823086433434804e-22 6.09073837520526 0.0013067648563801042 0.00011550132341292023</stand>
        <channel-parameters>0.08986127804837771 0.0009317285660215297 4.123163958838703e-05 0.10644088563215669 0.10067619445511403 0.0010401178183459554 2.86375208412323</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="4.3091418581319125" sigma-channel="3.7677253871317484" sigma-noise="0.34422809656423803" total="5.734365800051989">
        <stand>1.1344877916510585e-06 1.0657178508693122e-08 0.0026957990000098598 2.5647437870092428e-08 1.2487430424969176e-20 0.0006866121668036768 4.309140951751454 0.00026957990000098594</stand>
        <channel-parameters>0.09188934965130242 0.00212625084213844 9.264731606064883e-05 2.028830260617143e-08 0.1471565766608359 3.1918540478801876 1.9944219938889312</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="4.208944928525015" sigma-channel="3.2833789002132816" sigma-noise="0.3302689828720116" total="5.348352271005486">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 4.188055993277174 3.9780986996178975e-05 3.7025803102051995e-22 0.00236161600479983 0.0008363094698948831 0.4188055993277174</stand>
        <channel-parameters>0.1035805379296935 3.2778460106017304 0.15991405697457128 6.71991185459462e-05 2.3217411003619103e-05 0.0006921396225381235 0.0007845891930839464</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="4.309448397120364" sigma-channel="3.7785138262349136" sigma-noise="0.3000860077708409" total="5.739212823597981">
        <stand>1.8975497419608993e-06 2.986423108350235e-09 0.0007523853523331579 7.1870900034891486e-09 1.4640435670653516e-20 0.003148954339528332 4.309447180298383 7.523853523331577e-05</stand>
        <channel-parameters>0.10059155168310284 0.0005826818420448692 2.8496697335188223e-05 1.706285136103113e-08 0.16010202923959518 3.1982473525770865 2.0031547484942895</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="6.090367027866854" sigma-channel="2.8687310053871102" sigma-noise="0.2990159518136188" total="6.738812852041232">
        <stand>3.913922918087805e-07 4.882300140126366e-09 0.0013189519940432408 1.1749684910015653e-08 2.8258193849606973e-22 6.090366748904648 0.0012809892708074018 0.00013189519940433341</stand>
        <channel-parameters>0.08986127804837771 0.0009534215222846958 4.123163958838703e-05 0.10644088563215669 0.10067619445511403 0.0010196017739317106 2.8635773472026744</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="4.308921328207585" sigma-channel="3.767532982557617" sigma-noise="0.34422809656423803" total="5.734073662746752">
        <stand>1.1344877916510585e-06 1.0657178508693148e-08 0.002695817803474825 2.564743787009341e-08 1.420983462151665e-20 0.0007105374978796728 4.308920417890011 0.00026958178034748256</stand>
        <channel-parameters>0.09188934965130242 0.0021507880338087807 9.264731606064883e-05 2.028830260617143e-08 0.1471565766608359 3.19169069469536 1.9943199189066878</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="4.208944866541053" sigma-channel="3.2831868782829647" sigma-noise="0.3302689828720116" total="5.348234341197012">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 4.188055929758809 3.9780986996178975e-05 3.0818041395134986e-22 0.002357974890290875 0.0008556758946058891 0.41880559297588094</stand>
        <channel-parameters>0.1035805379296935 3.2776536613911977 0.15991405697457128 6.71991185459462e-05 2.3217411003619103e-05 0.0007081675050049734 0.0007833814270419085</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="4.309214750039881" sigma-channel="3.778309466820678" sigma-noise="0.3000860077708409" total="5.738902839488387">
        <stand>1.8975497419608993e-06 2.9864231083503865e-09 0.0007523001465970944 7.187090003491086e-09 1.2056829375832309e-20 0.0031820684686636055 4.309213508841592 7.523001465970945e-05</stand>
        <channel-parameters>0.10059155168310284 0.0006208728486673284 2.8496697335188223e-05 1.706285136103113e-08 0.16010202923959518 3.198073933786511 2.0030461389519263</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="0.17535172404712632" sigma-channel="0.21273994445769193" sigma-noise="0.2990159518136188" total="0.40671494997499874">
        <stand>1.4734197082680377e-06 1.65280609507931e-05 0.17448145406496743 3.977623308108939e-05 5.707531402845654e-23 7.222118825000041e-05 6.679933710274202e-05 0.017448145406496737</stand>
        <channel-parameters>0.08986127804837767 0.13304215956423274 0.1395815563687382 5.557909527639507e-07 5.9967735883304e-05 5.3168847046228165e-05 3.394371003987091e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="0.1796532807029879" sigma-channel="0.2341881127705683" sigma-noise="0.34422809656423803" total="0.4534449866242049">
        <stand>1.6787183763538769e-06 1.895737257003791e-09 2.013888435040508e-05 4.562258526248211e-09 6.656374551240753e-21 0.00015564607851553062 0.17965321213158497 2.0138884350405068e-06</stand>
        <channel-parameters>0.09188934965130244 1.4156872382618902e-06 1.6480437920249462e-05 0.1475747683056383 9.359543937163871e-09 0.13307219206273763 0.08314985730142332</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="0.25399278862938585" sigma-channel="0.2141463649713069" sigma-noise="0.3302689828720116" total="0.4684534164177578">
        <stand>2.455347294450283e-07 6.403826679275467e-09 0.0001496571702360841 1.541137241471583e-08 4.3436066095809795e-21 0.2539927428112563 2.5566482738247554e-05 1.4965717023608053e-05</stand>
        <channel-parameters>0.10358053792969352 5.962553041098135e-05 6.19515822123629e-05 0.11508730621345797 0.12151366613574173 2.1159123923710078e-05 0.08437458647300039</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="0.179672292708675" sigma-channel="0.2463545166329688" sigma-noise="0.3000860077708409" total="0.42781338535919683">
        <stand>2.332314664032782e-06 8.590315064892629e-09 9.052094256607836e-05 2.0673349116895997e-08 6.261656922865291e-21 3.2340626343496415e-05 0.1796722667521452 9.052094256607838e-06</stand>
        <channel-parameters>0.10059155168310281 7.477674247416866e-05 8.196949981188047e-05 0.16067468879881336 1.9852419739537185e-09 0.133343402861196 0.0835168041635365</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="0.17535176717948556" sigma-channel="0.21262999484548173" sigma-noise="0.2990159518136188" total="0.4066574681472879">
        <stand>1.4734197082680377e-06 1.65280609507931e-05 0.17448150253582018 3.977623308108938e-05 2.590509648229409e-23 7.77051789731644e-05 4.1023751530039674e-05 0.017448150253582005</stand>
        <channel-parameters>0.08986127804837767 0.132866280674567 0.1395815563687382 5.557909527639507e-07 5.9967735883304e-05 3.26528026319832e-05 3.652733113744059e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="0.17943276150145424" sigma-channel="0.2340590967203772" sigma-noise="0.34422809656423803" total="0.4532910313714965">
        <stand>1.6787183763538769e-06 1.895737257003791e-09 2.0244687458603127e-05 4.562258526248211e-09 8.952913479970716e-21 0.00017161607514166059 0.17943267827014273 2.0244687458603105e-06</stand>
        <channel-parameters>0.09188934965130244 3.0284940419154184e-05 1.6480437920249462e-05 0.1475747683056383 9.359543937163871e-09 0.13290883887791016 0.08304778923667942</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="0.2536139685364271" sigma-channel="0.21409681916647857" sigma-noise="0.3302689828720116" total="0.46822547352884675">
        <stand>2.455347294450283e-07 6.403826679274691e-09 1.4450920899584535e-05 1.541137241471583e-08 2.494712478789475e-22 0.25361396414009163 4.4932907449253526e-05 1.4450920899588099e-06</stand>
        <channel-parameters>0.10358053792969352 4.619265732793461e-05 6.19515822123629e-05 0.11508730621345797 0.12151366613574173 3.71870063905599e-05 0.08424876067662253</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="0.17943862817687076" sigma-channel="0.24622387940583218" sigma-noise="0.3000860077708409" total="0.42764007311230345">
        <stand>2.332314664032782e-06 8.590315064892629e-09 9.049129373857678e-05 2.0673349116899058e-08 3.965117994135328e-21 5.936687929446601e-05 0.17943859529535372 9.049129373857678e-06</stand>
        <channel-parameters>0.10059155168310281 6.947210215729426e-05 8.196949981188047e-05 0.16067468879881336 1.9852419739537185e-09 0.13316998407062056 0.08340819322049066</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="0.7014069391693791" sigma-channel="0.5572080884321851" sigma-noise="0.2990159518136188" total="0.9443850314189712">
        <stand>1.4734197082680373e-06 1.65280609507931e-05 0.6979258889667255 3.977623308108939e-05 9.913495833400065e-23 0.000297110739084747 0.00022853397005191458 0.06979258889667253</stand>
        <channel-parameters>0.0898612780483777 0.5319048199224323 0.13958155636873823 5.557909527639508e-07 5.9967735883304e-05 0.00018190132156354518 0.00013965027180583867</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="0.7182823432975607" sigma-channel="0.651009268402687" sigma-noise="0.34422809656423803" total="1.0287057765481222">
        <stand>1.6787183763538773e-06 1.8957372570038105e-09 8.071424332288974e-05 4.5622585262452235e-09 3.660108917663379e-21 0.0006465393090013174 0.7182820477341764 8.07142433228897e-06</stand>
        <channel-parameters>0.09188934965130244 4.8966628724385995e-05 1.648043792024947e-05 0.1475747683056383 9.359543937163871e-09 0.5320437384737092 0.3324463271085774</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="1.0154028735145444" sigma-channel="0.3905347889518132" sigma-noise="0.3302689828720116" total="1.1369423987038851">
        <stand>2.4553472944502826e-07 6.403826679274721e-09 0.000352464591485667 1.5411372414720302e-08 3.595192865944137e-21 1.0154028032382783 0.00013131556801949918 3.5246459148565266e-05</stand>
        <channel-parameters>0.10358053792969352 0.00021835281201932203 6.195158221236293e-05 0.11508730621345797 0.12151366613574173 0.00010867831939511503 0.3373096071974347</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="0.718338672065214" sigma-channel="0.6569910007974831" sigma-noise="0.3000860077708409" total="1.0186752352801822">
        <stand>2.332314664032782e-06 8.590315064891304e-09 0.00036203929667026386 2.0673349116900266e-08 4.377777332891493e-21 0.00016990188480044008 0.7183385598233938 3.620392966702638e-05</stand>
        <channel-parameters>0.10059155168310281 0.000291150009421363 8.19694998118805e-05 0.1606746887988134 1.9852419739537194e-09 0.533113483258921 0.3339043002395773</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="0.7014069823005804" sigma-channel="0.5570401931411777" sigma-noise="0.2990159518136188" total="0.9442860112454127">
        <stand>1.4734197082680373e-06 1.65280609507931e-05 0.6979259374364246 3.977623308108939e-05 1.2962184901996055e-22 0.000302594729807914 0.0002027583844792122 0.06979259374364245</stand>
        <channel-parameters>0.0898612780483777 0.5317289410327665 0.13958155636873823 5.557909527639508e-07 5.9967735883304e-05 0.00016138527714930028 0.00014223389290340637</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="0.7180618240958083" sigma-channel="0.6508236488667848" sigma-noise="0.34422809656423803" total="1.0284343380169265">
        <stand>1.6787183763538773e-06 1.8957372570027757e-09 8.082004391314287e-05 4.5622585262452235e-09 8.253186775123305e-21 0.0006625093056274473 0.7180615138727344 8.082004391314288e-06</stand>
        <channel-parameters>0.09188934965130244 7.783588190527829e-05 1.648043792024947e-05 0.1475747683056383 9.359543937163871e-09 0.531880385288882 0.3323442590438336</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="1.0150240534036534" sigma-channel="0.39042611435296676" sigma-noise="0.3302689828720116" total="1.1365667515830522">
        <stand>2.4553472944502826e-07 6.40382667927498e-09 0.00018836040586033136 1.541137241471571e-08 1.0184040706435644e-20 1.0150240245671134 0.00015068199273050517 1.88360405860317e-05</stand>
        <channel-parameters>0.10358053792969352 0.00020491993893634035 6.195158221236293e-05 0.11508730621345797 0.12151366613574173 0.00012470620186196487 0.3371837814010569</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="0.7181050075327684" sigma-channel="0.6567950813044009" sigma-noise="0.3000860077708409" total="1.0183841086393353">
        <stand>2.332314664032782e-06 8.590315064891822e-09 0.00036200964854835694 2.0673349116900266e-08 8.97085519035142e-21 0.00019692813775140967 0.7181048883666022 3.6200964854835696e-05</stand>
        <channel-parameters>0.10059155168310281 0.0002858453691044887 8.19694998118805e-05 0.1606746887988134 1.9852419739537194e-09 0.5329400644683455 0.33379568929653136</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="2.1042208567832636" sigma-channel="1.604151451811793" sigma-noise="0.2990159518136188" total="2.6627913613181526">
        <stand>1.4734197082680381e-06 1.65280609507931e-05 2.093777715374797 3.977623308108938e-05 4.768570212121176e-22 0.0008968162079773561 0.0006598263245830414 0.20937777153747972</stand>
        <channel-parameters>0.08986127804837768 1.5955385808776312 0.1395815563687382 5.557909527639506e-07 5.9967735883304e-05 0.0005251879202763907 0.0004215344365150506</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="2.1546265105643245" sigma-channel="1.889925097575988" sigma-noise="0.34422809656423803" total="2.8866460221056625">
        <stand>1.6787183763538773e-06 1.8957372570036413e-09 0.0002422485413026414 4.562258526246886e-09 1.5071036719790386e-20 0.001955587923630082 2.1546256093410876 2.422485413026415e-05</stand>
        <channel-parameters>0.09188934965130244 0.00017576913935405026 1.6480437920249473e-05 0.14757476830563834 9.359543937163871e-09 1.5959678622363005 0.9972369132609883</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="3.045829791384822" sigma-channel="1.030769334903296" sigma-noise="0.3302689828720116" total="3.232435945368694">
        <stand>2.455347294450282e-07 6.403826679274206e-09 0.0008932729245647481 1.5411372414719323e-08 2.388122249198649e-21 3.0458296310436705 0.0004133131287695036 8.932729245647055e-05</stand>
        <channel-parameters>0.10358053792969354 0.0006416255629750482 6.195158221236289e-05 0.115087306213458 0.12151366613574179 0.00034206284065219496 1.0118029957959263</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="2.154782351312618" sigma-channel="1.896439327417636" sigma-noise="0.3000860077708409" total="2.886108230154308">
        <stand>2.3323146640327822e-06 8.590315064891622e-09 0.0010860882388782102 2.0673349116898453e-08 1.270273094953761e-20 0.0005367319073522897 2.1547820080133895 0.00010860882388782107</stand>
        <channel-parameters>0.10059155168310277 0.0008681453879472147 8.196949981188051e-05 0.16067468879881344 1.985241973953718e-09 1.599167030986187 1.0016042897756858</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="2.1042208999045724" sigma-channel="1.6039765114338231" sigma-noise="0.2990159518136188" total="2.6626860093269786">
        <stand>1.4734197082680381e-06 1.6528060950793103e-05 2.0937777638346526 3.977623308108939e-05 4.366458636694291e-22 0.0009023001987005015 0.0006340507390103391 0.20937777638346525</stand>
        <channel-parameters>0.08986127804837768 1.595362701987966 0.1395815563687382 5.557909527639506e-07 5.9967735883304e-05 0.0005046718758621458 0.0004241180576126201</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="2.154405991362556" sigma-channel="1.8897332980031414" sigma-noise="0.34422809656423803" total="2.886355850491229">
        <stand>1.6787183763538773e-06 1.89573725700322e-09 0.00024235432040545633 4.562258526247141e-09 1.3779233572379782e-20 0.001971557920256212 2.154405075479645 2.423543204054564e-05</stand>
        <channel-parameters>0.09188934965130244 0.00020463839253494266 1.6480437920249473e-05 0.14757476830563834 9.359543937163871e-09 1.595804509051473 0.9971348451962446</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="3.045450971281772" sigma-channel="1.0306458217730954" sigma-noise="0.3302689828720116" total="3.232039608276288">
        <stand>2.455347294450282e-07 6.403826679274049e-09 0.0007292020674732467 1.5411372414718102e-08 1.674939261565711e-21 3.0454508523725052 0.0004326795534805095 7.29202067473204e-05</stand>
        <channel-parameters>0.10358053792969354 0.0006281926898918858 6.195158221236289e-05 0.115087306213458 0.12151366613574179 0.00035809072311904477 1.0116771699995486</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="2.154548686780137" sigma-channel="1.896235727346836" sigma-noise="0.3000860077708409" total="2.885799991238554">
        <stand>2.3323146640327822e-06 8.590315064891883e-09 0.0010860585967776514 2.0673349116899266e-08 1.2272129900400742e-20 0.0005637581603032593 2.1545483365565974 0.00010860585967776521</stand>
        <channel-parameters>0.10059155168310277 0.0008628407476303401 8.196949981188051e-05 0.16067468879881344 1.985241973953718e-09 1.5989936121956114 1.00149567883264</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="4.208441734419937" sigma-channel="3.1953046921160118" sigma-noise="0.2990159518136188" total="5.2924818796954884">
        <stand>1.473419708268037e-06 1.6528060950793103e-05 4.1875554549961365 3.9776233081089395e-05 5.544409016474225e-22 0.0017963744113159324 0.0013067648563797314 0.4187555454996137</stand>
        <channel-parameters>0.08986127804837771 3.190989222310429 0.13958155636873823 5.557909527639507e-07 5.9967735883303976e-05 0.0010401178183456587 0.0008443606835789061</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="4.309142761504029" sigma-channel="3.767741583123602" sigma-noise="0.34422809656423803" total="5.73437712037546">
        <stand>1.6787183763538777e-06 1.8957372570032637e-09 0.00048455000842318727 4.562258526246732e-09 1.2918031474106045e-20 0.003919160845573228 4.309140951751454 4.8455000842318744e-05</stand>
        <channel-parameters>0.09188934965130242 0.0003659729052985469 1.6480437920249462e-05 0.1475747683056383 9.359543937163868e-09 3.1918540478801876 1.9944227924896047</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="6.091470171007288" sigma-channel="2.0330932813602343" sigma-noise="0.3302689828720116" total="6.430284187812464">
        <stand>2.455347294450282e-07 6.403826679274281e-09 0.0017044541686862525 1.5411372414717384e-08 1.2720392320693615e-23 6.091469872751757 0.0008363094698945099 0.00017044541686861666</stand>
        <channel-parameters>0.1035805379296935 0.0012765346894085094 6.195158221236295e-05 0.1150873062134579 0.12151366613574174 0.0006921396225378147 2.023543078693664</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="4.309447870293256" sigma-channel="3.7785382361625786" sigma-noise="0.3000860077708409" total="5.739228498759875">
        <stand>2.3323146640327822e-06 8.590315064891765e-09 0.002172161646543311 2.067334911689659e-08 1.2918031474106045e-20 0.0010869769411800644 4.309447180298383 0.00021721616465433108</stand>
        <channel-parameters>0.10059155168310284 0.0017336384557359921 8.196949981188047e-05 0.16067468879881333 1.9852419739537194e-09 3.1982473525770865 2.0031542740798485</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="4.2084417775078515" sigma-channel="3.195129044846494" sigma-noise="0.2990159518136188" total="5.292375869808769">
        <stand>1.473419708268037e-06 1.6528060950793103e-05 4.187555503422764 3.977623308108939e-05 4.921004665550976e-22 0.0018018584020397395 0.0012809892708070293 0.41875555034227624</stand>
        <channel-parameters>0.08986127804837771 3.1908133434207633 0.13958155636873823 5.557909527639507e-07 5.9967735883303976e-05 0.001019601773931414 0.0008469443046764856</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="4.308922242302252" sigma-channel="3.7675491720038887" sigma-noise="0.34422809656423803" total="5.734084986825579">
        <stand>1.6787183763538777e-06 1.895737257003436e-09 0.0004846557149930081 4.562258526246732e-09 1.5071036719790386e-20 0.00393513084219936 4.308920417890011 4.846557149930084e-05</stand>
        <channel-parameters>0.09188934965130242 0.0003948421584794389 1.6480437920249462e-05 0.1475747683056383 9.359543937163868e-09 3.19169069469536 1.994320724424861</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="6.0910913509343985" sigma-channel="2.0329680437810214" sigma-noise="0.3302689828720116" total="6.42988573098387">
        <stand>2.455347294450282e-07 6.403826679274353e-09 0.0015404958153897369 1.541137241471968e-08 1.2184243553457768e-22 6.091091094080593 0.0008556758946055163 0.00015404958153896522</stand>
        <channel-parameters>0.1035805379296935 0.0012631018163253586 6.195158221236295e-05 0.1150873062134579 0.12151366613574174 0.0007081675050046648 2.0234172528972856</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="4.3092142057607825" sigma-channel="3.7783338688267443" sigma-noise="0.3000860077708409" total="5.738918496329569">
        <stand>2.3323146640327822e-06 8.590315064891813e-09 0.0021721320247684137 2.0673349116897453e-08 1.3779233572379782e-20 0.001114003194131034 4.309213508841592 0.00021721320247684135</stand>
        <channel-parameters>0.10059155168310284 0.0017283338154191177 8.196949981188047e-05 0.16067468879881333 1.9852419739537194e-09 3.198073933786511 2.003045663136803</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="0.1998036734767565" sigma-channel="0.21538820289189792" sigma-noise="0.2990159518136188" total="0.4191946150880425">
        <stand>2.341303326294783e-06 8.2699828469448e-06 0.08726268619041275 1.9902441446460353e-05 8.082740526506629e-21 0.1269487295416541 0.12694330769050682 0.008726268619041275</stand>
        <channel-parameters>0.08986127804837767 0.06657029036263307 0.06984104671177009 0.022089609449267363 0.1214541516498759 0.10104036361555123 0.059661012475297426</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="0.21839243600090752" sigma-channel="0.21475605534219647" sigma-noise="0.34422809656423803" total="0.46076935865223223">
        <stand>5.202319940617963e-07 1.16872309984464e-05 0.12343645449620644 2.812634982716651e-05 6.996916624443234e-22 0.17973960748041423 6.925072968631279e-05 0.012343645449620645</stand>
        <channel-parameters>0.09188934965130244 0.09779067237696912 0.10160199374568413 0.07379933632071575 0.07364535047476178 5.1295194179729244e-05 0.08318982912975562</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="0.19983512238367684" sigma-channel="0.23358865644674906" sigma-noise="0.3302689828720116" total="0.45119323754463514">
        <stand>2.222950908304831e-06 8.25952046164695e-06 0.08715197924132745 1.9877262795593178e-05 1.345628278552713e-21 0.12697186520458206 0.12704644408941246 0.008715197924132742</stand>
        <channel-parameters>0.10358053792969352 0.06829097199615465 0.07990384289606307 0.13898822755917808 0.025120973518752487 0.10514514186705223 0.042215637484705686</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="0.21836249796803853" sigma-channel="0.22817576954810467" sigma-noise="0.3000860077708409" total="0.43565809344892537">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.12354083592903108 2.815015482539037e-05 8.042932356599445e-22 0.17963076744334877 7.383993513992922e-05 0.012354083592903107</stand>
        <channel-parameters>0.10059155168310281 0.09828399070691056 0.11161491530068557 0.08027833940665383 0.0800714565597422 5.48001558425856e-05 0.0834975236486356</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="0.19962020581680445" sigma-channel="0.21526530446731085" sigma-noise="0.2990159518136188" total="0.4190440517615681">
        <stand>2.341303326294783e-06 8.2699828469448e-06 0.08734471980681002 1.9902441446460353e-05 8.082740526506629e-21 0.1267914339722811 0.12675475254483795 0.008734471980681</stand>
        <channel-parameters>0.08986127804837767 0.06647969330935947 0.06984104671177009 0.022089609449267363 0.1214541516498759 0.10089028338819166 0.05957238878752648</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="0.21816104336224387" sigma-channel="0.21465329344549322" sigma-noise="0.34422809656423803" total="0.4606118319063659">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 0.12332030053459651 2.812634982716651e-05 6.996916624443234e-22 0.17953902128282298 6.527306246137968e-05 0.01233203005345965</stand>
        <channel-parameters>0.09188934965130244 0.0976438778800725 0.10160199374568413 0.07379933632071575 0.07364535047476178 4.8348868363243086e-05 0.08309699008724368</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="0.19964291264079215" sigma-channel="0.23347679878339925" sigma-noise="0.3302689828720116" total="0.4510502291155121">
        <stand>2.222950908304831e-06 8.25952046164695e-06 0.08723402429100038 1.987726279559317e-05 8.235245064742603e-21 0.12680366285096503 0.12685523419657588 0.008723402429100037</stand>
        <channel-parameters>0.10358053792969352 0.06819109265316338 0.07990384289606307 0.13898822755917808 0.025120973518752487 0.10498689429504988 0.0421521034025168</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="0.21810145973011275" sigma-channel="0.22807115909894182" sigma-noise="0.3000860077708409" total="0.435472516249857">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.12342476402337996 2.8150154825390372e-05 3.788784621799982e-21 0.17939405204846515 0.00010391012618305065 0.012342476402337996</stand>
        <channel-parameters>0.10059155168310281 0.09813446509326681 0.11161491530068557 0.08027833940665383 0.0800714565597422 7.71166862167881e-05 0.08338749849664395</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="0.7989394099772789" sigma-channel="0.5648692761544765" sigma-noise="0.2990159518136188" total="1.0231285449038792">
        <stand>2.3413033262947835e-06 8.269982846944801e-06 0.3491737961623815 1.9902441446460353e-05 2.117121824922935e-21 0.5075589748125569 0.507490398043524 0.03491737961623813</stand>
        <channel-parameters>0.0898612780483777 0.2661452658706218 0.06984104671177009 0.022089609449267363 0.12145415164987586 0.40393633412116564 0.23851111436953323</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="0.8732226455677342" sigma-channel="0.5413952135145126" sigma-noise="0.34422809656423803" total="1.0835679712934376">
        <stand>5.202319940617963e-07 1.16872309984464e-05 0.4935715856602716 2.812634982716651e-05 1.7943112076826332e-21 0.71865755062527 0.00027103641790785144 0.04935715856602715</stand>
        <channel-parameters>0.09188934965130244 0.3909424977625316 0.10160199374568413 0.07379933632071575 0.07364535047476176 0.00020076128799418773 0.33262005795525457</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="0.7990520895136048" sigma-channel="0.5628230728234866" sigma-noise="0.3302689828720116" total="1.0316645065649215">
        <stand>2.2229509083048306e-06 8.25952046164695e-06 0.3487309855160897 1.9877262795593168e-05 7.894352567509249e-22 0.5076351572879026 0.507898961518395 0.03487309855160897</stand>
        <channel-parameters>0.10358053792969352 0.2730140689701317 0.07990384289606309 0.13898822755917808 0.025120973518752487 0.42034319611020543 0.1687672488155394</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="0.8730584205656231" sigma-channel="0.5488637497989454" sigma-noise="0.3000860077708409" total="1.0740270171758908">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.4939892344764848 2.815015482539037e-05 1.375904914820149e-21 0.7181679966810696 0.00034046502712439905 0.049398923447648464</stand>
        <channel-parameters>0.10059155168310281 0.3929116744071766 0.11161491530068557 0.08027833940665384 0.0800714565597422 0.00025267541893164616 0.3338250568665549</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="0.7987559414363271" sigma-channel="0.5646818507734181" sigma-noise="0.2990159518136188" total="1.0228818045168906">
        <stand>2.3413033262947835e-06 8.2699828469448e-06 0.3492558278265097 1.9902441446460353e-05 9.365572818726882e-21 0.507401679243184 0.5073018428978552 0.03492558278265096</stand>
        <channel-parameters>0.0898612780483777 0.26605466881734835 0.06984104671177009 0.022089609449267363 0.12145415164987586 0.4037862538938061 0.23842249068176233</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="0.8729912545048687" sigma-channel="0.5412321771105728" sigma-noise="0.34422809656423803" total="1.0833000426687305">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 0.49345543446294043 2.81263498271665e-05 1.7943112076826332e-21 0.7184569644276789 0.0002670587506829183 0.04934554344629402</stand>
        <channel-parameters>0.09188934965130244 0.3907957032656349 0.10160199374568413 0.07379933632071575 0.07364535047476176 0.00019781496217770154 0.3325272189127426</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="0.7988598788891917" sigma-channel="0.5626373893553981" sigma-noise="0.3302689828720116" total="1.0314143391706483">
        <stand>2.2229509083048306e-06 8.25952046164695e-06 0.34881302861322167 1.987726279559317e-05 1.5071036719790386e-21 0.5074669549342856 0.5077077516255583 0.034881302861322155</stand>
        <channel-parameters>0.10358053792969352 0.27291418962714026 0.07990384289606309 0.13898822755917808 0.025120973518752487 0.420184948538203 0.16870371473335052</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="0.872797383902406" sigma-channel="0.5486898058637683" sigma-noise="0.3000860077708409" total="1.0737259373161965">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.49387316533315945 2.8150154825390372e-05 1.375904914820149e-21 0.7179312812861861 0.0003705352181675204 0.049387316533315934</stand>
        <channel-parameters>0.10059155168310281 0.39276214879353294 0.11161491530068557 0.08027833940665384 0.0800714565597422 0.00027499194930584865 0.33371503171456335</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="2.396634750335057" sigma-channel="1.6265071264187834" sigma-noise="0.2990159518136188" total="2.911836894168984">
        <stand>2.341303326294784e-06 8.269982846944798e-06 1.0476034284813316 1.990244144646035e-05 1.3671583310095564e-20 1.5225196288682976 1.5222826389849036 0.10476034284813314</stand>
        <channel-parameters>0.08986127804837768 0.7983452005585918 0.06984104671177009 0.02208960944926737 0.12145415164987582 1.2116589221361371 0.7154447194208289</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="2.6194365373619797" sigma-channel="1.5493084368073344" sigma-noise="0.34422809656423803" total="3.06272711616519">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 1.4805985939886923 2.812634982716651e-05 1.2451266664983072e-21 2.155772065678219 0.0008091315864986211 0.1480598593988692</stand>
        <channel-parameters>0.09188934965130244 1.1726806987906984 0.10160199374568413 0.07379933632071572 0.07364535047476174 0.0005993375381660769 0.9977673348232519</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="2.3969640463284665" sigma-channel="1.598062121490842" sigma-noise="0.3302689828720116" total="2.899709775922835">
        <stand>2.22295090830483e-06 8.259520461646948e-06 1.046275007976621 1.987726279559317e-05 9.042622031874231e-21 1.5227372695100911 1.5235056746623485 0.10462750079766207</stand>
        <channel-parameters>0.10358053792969354 0.8189423275674036 0.07990384289606307 0.13898822755917803 0.025120973518752487 1.2608713407586143 0.5062382123644293</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="2.6189142159579517" sigma-channel="1.557956718957563" sigma-noise="0.3000860077708409" total="3.062024235820401">
        <stand>1.2251744925740994e-06 1.1697122595289552e-05 1.4818516224996703 2.8150154825390365e-05 2.0756316196675596e-21 2.154267274648326 0.0010514652724163184 0.14818516224996703</stand>
        <channel-parameters>0.10059155168310277 1.1785854976078858 0.11161491530068564 0.08027833940665383 0.0800714565597422 0.0007803427871691407 1.001365145447673</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="2.3964512744372075" sigma-channel="1.6263118743463447" sigma-noise="0.2990159518136188" total="2.9115768172642538">
        <stand>2.341303326294784e-06 8.2699828469448e-06 1.0476854434853418 1.990244144646035e-05 9.580873343295317e-21 1.522362333298925 1.5220940838392345 0.10476854434853414</stand>
        <channel-parameters>0.08986127804837768 0.7982546035053185 0.06984104671177009 0.02208960944926737 0.12145415164987582 1.2115088419087778 0.7153560957330579</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="2.619205159766051" sigma-channel="1.549137537255057" sigma-noise="0.34422809656423803" total="3.0624427767293882">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 1.4804824663809428 2.8126349827166507e-05 8.204127410801072e-22 2.155571479480628 0.0008051539192736881 0.14804824663809424</stand>
        <channel-parameters>0.09188934965130244 1.1725339042938014 0.10160199374568413 0.07379933632071572 0.07364535047476174 0.0005963912123495908 0.99767449578074</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="2.396771828356359" sigma-channel="1.5978659536827138" sigma-noise="0.3302689828720116" total="2.8994427747738643">
        <stand>2.22295090830483e-06 8.259520461646948e-06 1.046357034411313 1.987726279559317e-05 9.365572818726882e-21 1.5225690671564742 1.5233144647695116 0.10463570344113128</stand>
        <channel-parameters>0.10358053792969354 0.8188424482244128 0.07990384289606307 0.13898822755917803 0.025120973518752487 1.2607130931866113 0.5061746782822404</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="2.618653192766213" sigma-channel="1.55777289737349" sigma-noise="0.3000860077708409" total="3.0617074575857046">
        <stand>1.2251744925740994e-06 1.1697122595289552e-05 1.4817355769292622 2.8150154825390362e-05 5.887123718668119e-22 2.1540305592534414 0.00108153546345944 0.14817355769292623</stand>
        <channel-parameters>0.10059155168310277 1.1784359719942428 0.11161491530068564 0.08027833940665383 0.0800714565597422 0.0008026593175433437 1.0012551202956814</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="4.793177772373633" sigma-channel="3.239890574060018" sigma-noise="0.2990159518136188" total="5.793173105380039">
        <stand>2.341303326294783e-06 8.269982846944803e-06 2.0952478925836147 1.9902441446460343e-05 1.0334425179284836e-20 3.0449606099519086 3.0444710003969715 0.20952478925836135</stand>
        <channel-parameters>0.08986127804837771 1.5966451025905475 0.06984104671177006 0.02208960944926737 0.12145415164987589 2.4232428041585945 1.4308451269977718</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="5.238757362906609" sigma-channel="3.084150967703498" sigma-noise="0.34422809656423803" total="6.088929206474557">
        <stand>5.202319940617964e-07 1.1687230998446398e-05 2.9611390843590155 2.81263498271665e-05 9.966059438031031e-22 4.311443838257642 0.001616274339384776 0.2961139084359015</stand>
        <channel-parameters>0.09188934965130242 2.3452880003329475 0.1016019937456841 0.07379933632071575 0.07364535047476174 0.001197201913423911 1.9954882501252469</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="4.793831993208725" sigma-channel="3.17858398994032" sigma-noise="0.3302689828720116" total="5.761362595885089">
        <stand>2.222950908304831e-06 8.25952046164695e-06 2.092591057293453 1.9877262795593168e-05 8.827321507305798e-21 3.0453904378433734 3.0469157443782784 0.20925910572934525</stand>
        <channel-parameters>0.1035805379296935 1.6378347154633117 0.07990384289606309 0.13898822755917806 0.025120973518752487 2.5216635577312267 1.0124446576877641</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="5.237697897143748" sigma-channel="3.0987168295025103" sigma-noise="0.3000860077708409" total="6.093076141264441">
        <stand>1.2251744925740994e-06 1.1697122595289552e-05 2.963645182427768 2.815015482539037e-05 3.364070696381782e-23 4.308416191599209 0.0021179656403541984 0.29636451824277676</stand>
        <channel-parameters>0.10059155168310284 2.35709623240895 0.11161491530068557 0.08027833940665383 0.08007145655974217 0.0015718438395253835 2.0026752783193498</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="4.792994271645542" sigma-channel="3.239694536924834" sigma-noise="0.2990159518136188" total="5.792911644419116">
        <stand>2.341303326294783e-06 8.2699828469448e-06 2.0953298513497325 1.990244144646035e-05 7.104917310758325e-21 3.0448033143825364 3.044282445251303 0.20953298513497318</stand>
        <channel-parameters>0.08986127804837771 1.5965545055372734 0.06984104671177006 0.02208960944926737 0.12145415164987589 2.423092723931235 1.4307565033100011</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="5.238526030770119" sigma-channel="3.0839792712544267" sigma-noise="0.34422809656423803" total="6.088643207073917">
        <stand>5.202319940617964e-07 1.1687230998446396e-05 2.9610230363802557 2.812634982716651e-05 4.835851626048813e-22 4.311243252060052 0.001612296672159843 0.2961023036380256</stand>
        <channel-parameters>0.09188934965130242 2.3451412058360512 0.1016019937456841 0.07379933632071575 0.07364535047476174 0.001194255587607425 1.9953954110827357</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="4.793639750437757" sigma-channel="3.1783867456138872" sigma-noise="0.3302689828720116" total="5.761093816517685">
        <stand>2.222950908304831e-06 8.259520461646948e-06 2.0926730274824146 1.987726279559317e-05 1.0334425179284836e-20 3.045222235489757 3.046724534485441 0.2092673027482414</stand>
        <channel-parameters>0.1035805379296935 1.6377348361203206 0.07990384289606309 0.13898822755917806 0.025120973518752487 2.5215053101592235 1.0123811236055753</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="5.237436919427097" sigma-channel="3.0985319931759387" sigma-noise="0.3000860077708409" total="6.092757800025592">
        <stand>1.2251744925740994e-06 1.1697122595289553e-05 2.9635292164300973 2.8150154825390372e-05 2.0857238317567054e-22 4.308179476204326 0.002148035831397319 0.2963529216430096</stand>
        <channel-parameters>0.10059155168310284 2.3569467067953065 0.11161491530068557 0.08027833940665383 0.08007145655974217 0.0015941603698995856 2.002565253167359</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="0.23681986873600214" sigma-channel="0.2153963675725219" sigma-noise="0.2990159518136188" total="0.4380522626703104">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.08723584355270254 1.9873791634629036e-05 1.1787703720121766e-20 0.1796270835723295 0.1270101070276096 0.008723584355270255</stand>
        <channel-parameters>0.08986127804837767 0.06648127912099076 0.06974050965696818 0.02209016524022013 0.1215141193857592 0.10109353246259749 0.059694956185337295</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="0.21835671822875408" sigma-channel="0.238585673535399" sigma-noise="0.34422809656423803" total="0.47233014140134005">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 0.12339856088822805 2.813091208569276e-05 3.059061619909834e-21 0.0001221814740402298 0.1797224628612713 0.012339856088822803</stand>
        <channel-parameters>0.09188934965130244 0.09780000844513444 0.1016184741836044 0.07377543198492252 0.07364534111521782 0.1331234872569174 3.99718283322883e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="0.23676647968491935" sigma-channel="0.23812764548830995" sigma-noise="0.3302689828720116" total="0.47099972664058803">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.08720264349619625 1.9892674168007883e-05 2.8437610953414e-21 0.1795291773454978 0.12707201057215067 0.008720264349619623</stand>
        <channel-parameters>0.10358053792969352 0.06834486074138935 0.07996579447827544 0.023900921345720142 0.14663463965449425 0.10516630099097594 0.04215894898829472</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="0.21837253495703604" sigma-channel="0.25075027383661197" sigma-noise="0.3000860077708409" total="0.44789940378676435">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.12339222170401978 2.8129481476273467e-05 3.812613455899353e-21 5.868888532902894e-05 0.1797461066872851 0.01233922217040198</stand>
        <channel-parameters>0.10059155168310281 0.09822092012947291 0.11153294580087375 0.08039634939215949 0.08007145854498414 0.13339820301703859 1.928051490089867e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="0.2364653650208797" sigma-channel="0.21526039163308855" sigma-noise="0.2990159518136188" total="0.43779383789575305">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.08711978120181083 1.987379163462904e-05 2.6015480052019117e-21 0.17936818186212597 0.12679577629636804 0.008711978120181079</stand>
        <channel-parameters>0.08986127804837767 0.0663771774458164 0.06974050965696818 0.02209016524022013 0.1215141193857592 0.10092293619082367 0.059608916118663924</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="0.21817193448028108" sigma-channel="0.23843810226905263" sigma-noise="0.34422809656423803" total="0.47217020667633575">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.12339847276593231 2.813091208569276e-05 5.355600548639798e-21 0.00015039173079606273 0.17949795133260407 0.012339847276593228</stand>
        <channel-parameters>0.09188934965130244 0.09766624243956461 0.1016184741836044 0.07377543198492252 0.07364534111521782 0.13295718774627338 4.920085056427205e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="0.2365163726697658" sigma-channel="0.23802462894360116" sigma-noise="0.3302689828720116" total="0.4708219616499592">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.08731864048500063 1.9892674168007883e-05 2.8437610953414e-21 0.17926391503530856 0.12690016710402519 0.008731864048500064</stand>
        <channel-parameters>0.10358053792969352 0.06824302209566761 0.07996579447827544 0.023900921345720142 0.14663463965449425 0.10502408130144046 0.042096657274105734</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="0.21820500163079104" sigma-channel="0.2506042838498831" sigma-noise="0.3000860077708409" total="0.4477360180736496">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.12339226104371055 2.8129481476273467e-05 3.812613455899353e-21 6.299366386197417e-05 0.17954250542153677 0.012339226104371055</stand>
        <channel-parameters>0.10059155168310281 0.09805328682607305 0.11153294580087375 0.08039634939215949 0.08007145854498414 0.13324710075683732 2.0694723846667852e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="0.9467477133998826" sigma-channel="0.5648816889240658" sigma-noise="0.2990159518136188" total="1.142292911099695">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.34876927930342333 1.987379163462904e-05 1.0406192020807647e-20 0.7181199817240124 0.507718932013576 0.03487692793034234</stand>
        <channel-parameters>0.0898612780483777 0.2657689639712014 0.06974050965696818 0.02209016524022013 0.12151411938575919 0.40411823544272923 0.23865076464133914</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="0.8731496526526769" sigma-channel="0.6824962813880384" sigma-noise="0.34422809656423803" total="1.1604673508980032">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.49359411136841996 2.8130912085692753e-05 5.346629693449446e-21 0.0005310412812946687 0.7185530841520844 0.049359411136841995</stand>
        <channel-parameters>0.09188934965130244 0.39099938477218305 0.10161847418360438 0.07377543198492252 0.07364534111521782 0.5322444997617034 0.0001737308466771288</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="0.9466906541339494" sigma-channel="0.5648323241342125" sigma-noise="0.3302689828720116" total="1.1507981361032584">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.34898457084826295 1.9892674168007886e-05 6.781966523905674e-21 0.7177188159167076 0.5080302770864145 0.0348984570848263</stand>
        <channel-parameters>0.10358053792969352 0.2732266849969748 0.07996579447827544 0.02390092134572015 0.14663463965449425 0.42045187442960047 0.16854235838189538</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="0.873238803077078" sigma-channel="0.6885294501451161" sigma-noise="0.3000860077708409" total="1.151811800155071">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.49356894582608346 2.8129481476273474e-05 3.7677591799475966e-21 0.00024121270911553363 0.718679024850518 0.04935689458260834</stand>
        <channel-parameters>0.10059155168310281 0.39263223056279184 0.11153294580087374 0.08039634939215949 0.08007145854498414 0.5333661586778525 7.924337302224843e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="0.9463932107104334" sigma-channel="0.5646743191009131" sigma-noise="0.2990159518136188" total="1.1418965519563875">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.3486532197146301 1.987379163462904e-05 1.220036305887793e-21 0.7178610800138093 0.5075046012823345 0.03486532197146301</stand>
        <channel-parameters>0.0898612780483777 0.2656648622960271 0.06974050965696818 0.02209016524022013 0.12151411938575919 0.40394763917095544 0.23856472457466574</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="0.8729648688959523" sigma-channel="0.682289963357083" sigma-noise="0.34422809656423803" total="1.1602069810549216">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.49359402324822144 2.8130912085692753e-05 3.0500907647194828e-21 0.0005592515380505015 0.718328572623417 0.04935940232482214</stand>
        <channel-parameters>0.09188934965130244 0.39086561876661324 0.10161847418360438 0.07377543198492252 0.07364534111521782 0.5320782002510596 0.00018295986890911258</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="0.9464405460630354" sigma-channel="0.5646586120290623" sigma-noise="0.3302689828720116" total="1.1505071301030676">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.3491005650765245 1.9892674168007883e-05 2.1888886664457466e-21 0.7174535536065182 0.507858433618289 0.03491005650765244</stand>
        <channel-parameters>0.10358053792969352 0.273124846351253 0.07996579447827544 0.02390092134572015 0.14663463965449425 0.42030965474006504 0.1684800666677064</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="0.8730712697432442" sigma-channel="0.6883168113131072" sigma-noise="0.3000860077708409" total="1.1515576784717148">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.493568985164838 2.8129481476273467e-05 3.7677591799475966e-21 0.00024551748764847884 0.7184754235847697 0.04935689851648379</stand>
        <channel-parameters>0.10059155168310281 0.392464597259392 0.11153294580087374 0.08039634939215949 0.08007145854498414 0.5332150564176512 8.065758196801762e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="2.839888632154716" sigma-channel="1.62652376049017" sigma-noise="0.2990159518136188" total="3.286328882799114">
        <stand>8.678836180267464e-07 8.2580781038483e-06 1.0461917665359886 1.987379163462904e-05 3.4448083930949455e-21 2.154101043461834 1.5229424653094863 0.10461917665359884</stand>
        <channel-parameters>0.08986127804837768 0.79720279023843 0.0697405096569682 0.022090165240220137 0.12151411938575918 1.2121841100564137 0.715866253857344</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="2.61926416625981" sigma-channel="1.9885357415993519" sigma-noise="0.34422809656423803" total="3.3065559349170277">
        <stand>2.1989503704156736e-06 1.1689126735703405e-05 1.4807822459761133 2.813091208569276e-05 8.719671245021581e-21 0.0016213341006398394 2.155434740927586 0.1480782245976113</stand>
        <channel-parameters>0.09188934965130244 1.1728643883109793 0.10161847418360437 0.0737754319849225 0.0736453411152178 1.5965671997744666 0.0005304215622633701</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="2.8398218401211097" sigma-channel="1.5991122162263314" sigma-noise="0.3302689828720116" total="3.2757938831313007">
        <stand>2.468485637749859e-06 8.265924288326226e-06 1.0470697185519018 1.9892674168007883e-05 8.073769671316279e-21 2.152891185439933 1.5239189877911181 0.10470697185519014</stand>
        <channel-parameters>0.10358053792969354 0.8195782163452024 0.07996579447827543 0.023900921345720142 0.1466346396544943 1.2612134035992661 0.505564783431497</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="2.619548869363803" sigma-channel="1.995572765081938" sigma-noise="0.3000860077708409" total="3.3067202106894067">
        <stand>1.1071401714586826e-06 1.1688532280224663e-05 1.4807068768209997 2.812948147627347e-05 1.0765026228421704e-20 0.0007279429058795459 2.1558334732858055 0.14807068768209997</stand>
        <channel-parameters>0.10059155168310277 1.1777290583849753 0.11153294580087375 0.0803963493921595 0.08007145854498413 1.599947373773356 0.00023914432801251453</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="2.8395341382353947" sigma-channel="1.6263077310122485" sigma-noise="0.2990159518136188" total="3.2859156254525823">
        <stand>8.678836180267464e-07 8.258078103848299e-06 1.0460757305181716 1.987379163462904e-05 6.889616786189891e-21 2.1538421417516305 1.5227281345782449 0.10460757305181717</stand>
        <channel-parameters>0.08986127804837768 0.7970986885632557 0.0697405096569682 0.022090165240220137 0.12151411938575918 1.21201351378464 0.7157802137906705</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="2.619079382512745" sigma-channel="1.988323327727664" sigma-noise="0.34422809656423803" total="3.3062818164750554">
        <stand>2.1989503704156736e-06 1.1689126735703405e-05 1.4807821578738112 2.8130912085692753e-05 1.0119124654716402e-20 0.0016495443573956718 2.1552102293989193 0.14807821578738103</stand>
        <channel-parameters>0.09188934965130244 1.1727306223054093 0.10161847418360437 0.0737754319849225 0.0736453411152178 1.5964009002638226 0.0005396505844953539</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="2.8395717232748736" sigma-channel="1.5989281601558847" sigma-noise="0.3302689828720116" total="3.2754872055938535">
        <stand>2.468485637749859e-06 8.265924288326226e-06 1.0471856892224602 1.9892674168007883e-05 6.351365474768805e-21 2.1526259231297438 1.5237471443229922 0.10471856892224607</stand>
        <channel-parameters>0.10358053792969354 0.8194763776994806 0.07996579447827543 0.023900921345720142 0.1466346396544943 1.2610711839097306 0.5055024917173082</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="2.6193813360249893" sigma-channel="1.9953526875703187" sigma-noise="0.3000860077708409" total="3.3064546788622393">
        <stand>1.1071401714586826e-06 1.1688532280224663e-05 1.4807069161517645 2.8129481476273474e-05 9.042622031874231e-21 0.0007322476844124911 2.155629872020057 0.14807069161517647</stand>
        <channel-parameters>0.10059155168310277 1.1775614250815758 0.11153294580087375 0.0803963493921595 0.08007145854498413 1.5997962715131544 0.0002405585369582837</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="5.679600002365397" sigma-channel="3.2399132854120785" sigma-noise="0.2990159518136188" total="6.545556112607829">
        <stand>8.678836180267458e-07 8.2580781038483e-06 2.092325475279975 1.987379163462904e-05 6.889616786189891e-21 4.308072636068567 3.0457777652533524 0.20923254752799755</stand>
        <channel-parameters>0.08986127804837771 1.5943535296392723 0.0697405096569682 0.022090165240220137 0.12151411938575925 2.424282921976941 1.4316894876813508</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="5.238435939140741" sigma-channel="3.9657714956478376" sigma-noise="0.34422809656423803" total="6.5792892949496045">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 2.9615644478708694 2.8130912085692753e-05 8.612020982737363e-21 0.003256773329657594 4.310757226090839 0.29615644478708686</stand>
        <channel-parameters>0.09188934965130242 2.3456618936191735 0.10161847418360437 0.07377543198492252 0.07364534111521784 3.1930512497936117 0.0010654576356427321</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="5.679518633140373" sigma-channel="3.179695204354912" sigma-noise="0.3302689828720116" total="6.517397570950664">
        <stand>2.4684856377498597e-06 8.265924288326226e-06 2.0941974621997717 1.9892674168007883e-05 7.535518359895193e-21 4.305649739724772 3.047752053848173 0.20941974621997714</stand>
        <channel-parameters>0.1035805379296935 1.6391055133675445 0.07996579447827544 0.023900921345720142 0.14663463965449422 2.5223556973537646 1.0110984210058995</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="5.239013970840402" sigma-channel="3.9776958760806327" sigma-noise="0.3000860077708409" total="6.5847842395411575">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 2.9614137733208667 2.812948147627347e-05 9.688523605579533e-21 0.0014580382010255645 4.311565145938737 0.29614137733208656</stand>
        <channel-parameters>0.10059155168310284 2.355374300118251 0.11153294580087375 0.08039634939215949 0.08007145854498415 3.1998191964166116 0.00047899576049791363</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="5.679245538050919" sigma-channel="3.239696387319642" sigma-noise="0.2990159518136188" total="6.545141182810514">
        <stand>8.678836180267458e-07 8.2580781038483e-06 2.0922095188283447 1.9873791634629042e-05 6.889616786189891e-21 4.307813734358364 3.0455634345221108 0.2092209518828345</stand>
        <channel-parameters>0.08986127804837771 1.5942494279640989 0.0697405096569682 0.022090165240220137 0.12151411938575925 2.424112325705167 1.4316034476146784</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="5.238251155428119" sigma-channel="3.965558482184917" sigma-noise="0.34422809656423803" total="6.579013773008612">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 2.9615643598289796 2.813091208569275e-05 1.0119124654716402e-20 0.003284983586413427 4.3105327145621715 0.2961564359828979</stand>
        <channel-parameters>0.09188934965130242 2.345528127613604 0.10161847418360437 0.07377543198492252 0.07364534111521784 3.1928849502829677 0.0010746866578747161</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="5.679268486677536" sigma-channel="3.1795100809885817" sigma-noise="0.3302689828720116" total="6.517089265916486">
        <stand>2.4684856377498597e-06 8.265924288326228e-06 2.0943133533489533 1.9892674168007886e-05 5.81311416334772e-21 4.305384477414581 3.047580210380048 0.20943133533489522</stand>
        <channel-parameters>0.1035805379296935 1.6390036747218226 0.07996579447827544 0.023900921345720142 0.14663463965449422 2.5222134776642298 1.0110361292917112</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="5.238846437486153" sigma-channel="3.9774750604753675" sigma-noise="0.3000860077708409" total="6.584517557446766">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 2.9614138126246616 2.8129481476273467e-05 9.042622031874231e-21 0.0014623429795585102 4.31136154467299 0.2961413812624662</stand>
        <channel-parameters>0.10059155168310284 2.3552066668148517 0.11153294580087375 0.08039634939215949 0.08007145854498415 3.1996680941564115 0.0004804099694436829</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="0.24314173404599634" sigma-channel="0.211465336699232" sigma-noise="0.2990159518136188" total="0.43959757835913743">
        <stand>1.1503598497665445e-06 6.853281703293507e-09 1.388092299536548e-06 1.6493025480247338e-08 1.9915298522580155e-21 0.21991708583050354 0.10370331813130781 1.3880922995394928e-07</stand>
        <channel-parameters>0.08986127804837767 5.005898930152915e-05 5.787682712611872e-05 0.025417992104725555 0.1402922655639663 0.08254252360961692 0.09747446421320657</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="0.20628395537448885" sigma-channel="0.2292798915056503" sigma-noise="0.34422809656423803" total="0.46218537553456324">
        <stand>6.469488502637444e-07 9.539007307331016e-06 0.10073392662714006 2.295646047943734e-05 3.059061619909834e-21 0.1037826092133321 0.14674277644213823 0.010073392662714004</stand>
        <channel-parameters>0.09188934965130244 0.0798164126902086 0.08292658551100053 9.75062155742235e-06 0.12020759389514993 0.10869487218644876 0.06792419882112814</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="0.19136752248330238" sigma-channel="0.23861373280751827" sigma-noise="0.3302689828720116" total="0.45015068942860464">
        <stand>2.720127519736506e-06 1.349484363986727e-05 0.14243701313685708 3.247652871140095e-05 4.04585569084849e-21 0.0732494216004505 0.10375386216377291 0.01424370131368571</stand>
        <channel-parameters>0.10358053792969352 0.11157755452551503 0.1305511465361609 0.06652665050080538 0.0701094569871993 0.08586792518794803 3.672537690064612e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="0.20626369207103235" sigma-channel="0.24177400707201965" sigma-noise="0.3000860077708409" total="0.43709380368780776">
        <stand>7.264841284142499e-07 9.545934422177998e-06 0.1008070002578312 2.297313119087489e-05 1.0702230242089245e-20 0.10364328079462168 0.14676208154523857 0.01008070002578312</stand>
        <channel-parameters>0.10059155168310281 0.08021772228221409 0.0910880990874082 4.817040896041845e-05 0.13073945105826415 0.10891917666531467 0.06817545037099627</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="0.2427909341763902" sigma-channel="0.21134527824462285" sigma-noise="0.2990159518136188" total="0.4393458817304945">
        <stand>1.1503598497665445e-06 6.853281703293247e-09 0.0001434867508267694 1.6493025480244277e-08 1.9915298522580155e-21 0.21961171264648593 0.10352831782206132 1.4348675082677233e-05</stand>
        <channel-parameters>0.08986127804837767 6.0198678168666144e-05 5.787682712611872e-05 0.025417992104725555 0.1402922655639663 0.08240323233699463 0.09733182198495098</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="0.20606916410252035" sigma-channel="0.22915099110989004" sigma-noise="0.34422809656423803" total="0.462025604901714">
        <stand>6.469488502637444e-07 9.539007307331018e-06 0.10066685424003696 2.295646047943734e-05 7.625226911798707e-22 0.10368061401449427 0.14655946354660263 0.010066685424003694</stand>
        <channel-parameters>0.09188934965130244 0.07969541720813847 0.08292658551100053 9.75062155742235e-06 0.12020759389514993 0.10855908920459797 0.06784839323628294</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="0.1912907316995076" sigma-channel="0.23849556663854296" sigma-noise="0.3302689828720116" total="0.4500554192404373">
        <stand>2.720127519736506e-06 1.349484363986727e-05 0.14248434516253475 3.247652871140095e-05 4.04585569084849e-21 0.07315441212475303 0.10361355255959365 0.014248434516253477</stand>
        <channel-parameters>0.10358053792969352 0.11141409863900134 0.1305511465361609 0.06652665050080538 0.0701094569871993 0.08575180329770166 3.572511386657127e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="0.20603408279349664" sigma-channel="0.24164676340189584" sigma-noise="0.3000860077708409" total="0.43691511028460717">
        <stand>7.264841284142499e-07 9.545934422177998e-06 0.10074003535033973 2.2973131190874897e-05 3.812613455899353e-21 0.10348749464629406 0.1465958418078825 0.01007400353503397</stand>
        <channel-parameters>0.10059155168310281 0.08007791308447215 0.0910880990874082 4.817040896041845e-05 0.13073945105826415 0.10879580218648988 0.06808561578240545</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="0.9720406954546205" sigma-channel="0.5377090249366928" sigma-noise="0.2990159518136188" total="1.1503932582196732">
        <stand>1.1503598497665445e-06 6.85328170329302e-09 0.0002187020478494988 1.6493025480245892e-08 1.220036305887793e-21 0.8792102835459877 0.4145507720613615 2.187020478495107e-05</stand>
        <channel-parameters>0.0898612780483777 0.00021544549050680066 5.787682712611872e-05 0.02541799210472555 0.14029226556396632 0.32996115752953414 0.38968389351044286</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="0.8248136230831635" sigma-channel="0.6278523297127091" sigma-noise="0.34422809656423803" total="1.092249533400445">
        <stand>6.469488502637444e-07 9.539007307331018e-06 0.4028350971297977 2.295646047943734e-05 3.0500907647194828e-21 0.41497744405507175 0.5866961364252496 0.04028350971297976</stand>
        <channel-parameters>0.09188934965130244 0.3190841575377293 0.08292658551100053 9.75062155742235e-06 0.12020759389514993 0.4345758142730189 0.27158308690724486</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="0.7653548305474828" sigma-channel="0.594929308939311" sigma-noise="0.3302689828720116" total="1.0241027782037726">
        <stand>2.720127519736506e-06 1.3494843639867266e-05 0.5698190511491582 3.247652871140096e-05 2.4041891910141806e-21 0.29285517218825574 0.41480498424882273 0.056981905114915805</stand>
        <channel-parameters>0.10358053792969352 0.44606503427228966 0.1305511465361609 0.06652665050080538 0.0701094569871993 0.34329751791642243 0.0001454011130514681</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="0.824710339898205" sigma-channel="0.6342537876573217" sigma-noise="0.3000860077708409" total="1.082809597275769">
        <stand>7.264841284142497e-07 9.545934422177998e-06 0.4031275528732588 2.2973131190874897e-05 8.360837037407523e-21 0.41433944395599526 0.5867989665749201 0.04031275528732586</stand>
        <channel-parameters>0.10059155168310281 0.3206611753322434 0.09108809908740823 4.8170408960418455e-05 0.13073945105826415 0.4354916449430216 0.2725670496010989</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="0.971689895569221" sigma-channel="0.5375201833813117" sigma-noise="0.2990159518136188" total="1.150008582634324">
        <stand>1.1503598497665445e-06 6.85328170329328e-09 0.0003607973246557249 1.649302548024436e-08 5.81311416334772e-21 0.8789049103619702 0.41437577175211493 3.6079732465573666e-05</stand>
        <channel-parameters>0.0898612780483777 0.00022558517937398362 5.787682712611872e-05 0.02541799210472555 0.14029226556396632 0.32982186625691196 0.3895412512821873</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="0.8245988325957172" sigma-channel="0.6276640663897248" sigma-noise="0.34422809656423803" total="1.0919791194978699">
        <stand>6.469488502637444e-07 9.53900730733102e-06 0.4027680263389102 2.2956460479437345e-05 7.535518359895193e-22 0.41487544885623384 0.5865128235297139 0.040276802633891017</stand>
        <channel-parameters>0.09188934965130244 0.3189631620556591 0.08292658551100053 9.75062155742235e-06 0.12020759389514993 0.4344400312911681 0.27150728132239954</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="0.7652780389091924" sigma-channel="0.5947397497415269" sigma-noise="0.3302689828720116" total="1.0239352752037731">
        <stand>2.720127519736506e-06 1.3494843639867266e-05 0.5698663820484092 3.247652871140096e-05 2.4041891910141806e-21 0.2927601627125584 0.41466467464464357 0.056986638204840935</stand>
        <channel-parameters>0.10358053792969352 0.4459015783857759 0.1305511465361609 0.06652665050080538 0.0701094569871993 0.34318139602617626 0.00014440085001740291</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="0.8244807314035809" sigma-channel="0.6340597907338567" sigma-noise="0.3000860077708409" total="1.0825210883585996">
        <stand>7.264841284142497e-07 9.545934422177998e-06 0.4030605895594249 2.2973131190874897e-05 3.7677591799475966e-21 0.41418365780766764 0.5866327268375641 0.040306058955942504</stand>
        <channel-parameters>0.10059155168310281 0.32052136613450155 0.09108809908740823 4.8170408960418455e-05 0.13073945105826415 0.43536827046419674 0.272477215012508</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="2.915771279206298" sigma-channel="1.5408910934840025" sigma-noise="0.2990159518136188" total="3.3114163214645274">
        <stand>1.150359849766544e-06 6.853281703293699e-09 0.0007982158496857678 1.649302548024242e-08 1.8300544588316895e-21 2.6373254774539463 1.2434773158748385 7.98215849685859e-05</stand>
        <channel-parameters>0.08986127804837768 0.0006564761603876203 5.787682712611871e-05 0.02541799210472555 0.1402922655639663 0.9897441813159807 1.1689090383030725</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="2.4742260734264065" sigma-channel="1.8190423457154536" sigma-noise="0.34422809656423803" total="3.0901784253329567">
        <stand>6.469488502637443e-07 9.539007307331016e-06 1.2084382137876766 2.2956460479437345e-05 9.257922556442665e-21 1.2448303369663771 1.7599050963802125 0.12084382137876762</stand>
        <channel-parameters>0.09188934965130244 0.9571314771311175 0.08292658551100053 9.750621557422347e-06 0.12020759389514993 1.3035916598372055 0.8146734551368889</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="2.2959876905277907" sigma-channel="1.6993769558537566" sigma-noise="0.3302689828720116" total="2.875503280156229">
        <stand>2.720127519736506e-06 1.349484363986727e-05 1.70950448915303 3.247652871140096e-05 7.858469146747844e-21 0.87847050708907 1.2442746431422893 0.170950448915303</stand>
        <channel-parameters>0.10358053792969354 1.338031646930355 0.13055114653616098 0.06652665050080536 0.0701094569871993 1.0297764318590212 0.00043520307612036343</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="2.4739014053400217" sigma-channel="1.8263883771957905" sigma-noise="0.3000860077708409" total="3.089649539957412">
        <stand>7.264841284142493e-07 9.545934422177998e-06 1.2093156885060274 2.29731311908749e-05 9.903824130147969e-21 1.242862545719658 1.7602306599874042 0.12093156885060272</stand>
        <channel-parameters>0.10059155168310277 0.9618437167989884 0.09108809908740823 4.817040896041842e-05 0.13073945105826418 1.3063515603502396 0.8176113142147057</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="2.9154204793113316" sigma-channel="1.540693421193865" sigma-noise="0.2990159518136188" total="3.311015452808545">
        <stand>1.150359849766544e-06 6.8532817032937735e-09 0.0009402822678299025 1.6493025480243427e-08 9.688523605579533e-21 2.6370201042699275 1.2433023155655916 9.402822678299938e-05</stand>
        <channel-parameters>0.08986127804837768 0.0006666158492547179 5.787682712611871e-05 0.02541799210472555 0.1402922655639663 0.9896048900433583 1.1687663960748176</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="2.474011289658386" sigma-channel="1.8188474241781822" sigma-noise="0.34422809656423803" total="3.089891712707906">
        <stand>6.469488502637443e-07 9.539007307331016e-06 1.2083711566184474 2.295646047943734e-05 1.1949179113548092e-20 1.2447283417675397 1.7597217834846772 0.12083711566184471</stand>
        <channel-parameters>0.09188934965130244 0.9570104816490478 0.08292658551100053 9.750621557422347e-06 0.12020759389514993 1.3034558768553552 0.8145976495520441</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="2.2959108916600894" sigma-channel="1.699177889436419" sigma-noise="0.3302689828720116" total="2.8753243162190145">
        <stand>2.720127519736506e-06 1.349484363986727e-05 1.7095518104396719 3.247652871140096e-05 8.073769671316279e-21 0.8783754976133723 1.2441343335381099 0.17095518104396715</stand>
        <channel-parameters>0.10358053792969354 1.337868191043841 0.13055114653616098 0.06652665050080536 0.0701094569871993 1.029660309968775 0.00043420281308625204</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="2.473671803559768" sigma-channel="1.8261862877481265" sigma-noise="0.3000860077708409" total="3.0893462352649563">
        <stand>7.264841284142493e-07 9.545934422177998e-06 1.2092487387920237 2.2973131190874904e-05 1.1195627277558573e-20 1.242706759571331 1.7600644202500486 0.12092487387920241</stand>
        <channel-parameters>0.10059155168310277 0.9617039076012467 0.09108809908740823 4.817040896041842e-05 0.13073945105826418 1.3062281858714149 0.8175214796261149</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="5.831367157115392" sigma-channel="3.067827103004748" sigma-noise="0.2990159518136188" total="6.595893919284448">
        <stand>1.1503598497665447e-06 6.853281703293566e-09 0.0016675136160918252 1.6493025480243066e-08 1.0334425179284836e-20 5.274498268315883 2.4868671315950523 0.00016675136160920076</stand>
        <channel-parameters>0.08986127804837771 0.001318022165208714 5.7876827126118715e-05 0.025417992104725545 0.14029226556396635 1.9794187169956494 2.3377467554920175</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="4.94834474325699" sigma-channel="3.6256916690713" sigma-noise="0.34422809656423803" total="6.144123107470777">
        <stand>6.469488502637447e-07 9.539007307331016e-06 2.416842876000105 2.2956460479437352e-05 9.257922556442665e-21 2.489609676333336 3.5197185363126575 0.24168428760001037</stand>
        <channel-parameters>0.09188934965130242 1.9142024565212004 0.08292658551100052 9.75062155742235e-06 0.12020759389514996 2.607115428183486 1.6293090074813559</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="4.591936991368237" sigma-channel="3.3822345574192196" sigma-noise="0.3302689828720116" total="5.712659059942582">
        <stand>2.720127519736507e-06 1.3494843639867266e-05 3.419032655173543 3.247652871140096e-05 7.104917310758325e-21 1.7568935094402913 2.4884791314824883 0.3419032655173542</stand>
        <channel-parameters>0.1035805379296935 2.6759815659174535 0.1305511465361609 0.06652665050080536 0.07010945698719932 2.0594948027729196 0.0008699060207236579</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="4.947687997987751" sigma-channel="3.6380646383966275" sigma-noise="0.3000860077708409" total="6.1485919079610305">
        <stand>7.2648412841425e-07 9.545934422177998e-06 2.41859787920126 2.2973131190874904e-05 7.966119409032062e-21 2.485647198365153 3.5203782001061317 0.24185978792012602</stand>
        <channel-parameters>0.10059155168310284 1.923617528999106 0.09108809908740818 4.8170408960418476e-05 0.13073945105826415 2.612641433461068 1.635177711135116</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="5.831016357191012" sigma-channel="3.0676285378438455" sigma-noise="0.2990159518136188" total="6.595491425471047">
        <stand>1.1503598497665447e-06 6.853281703293833e-09 0.0018094826189395162 1.6493025480241346e-08 7.750818884463627e-21 5.274192895131866 2.486692131285806 0.0001809482618939698</stand>
        <channel-parameters>0.08986127804837771 0.0013281618540759766 5.7876827126118715e-05 0.025417992104725545 0.14029226556396635 1.979279425723027 2.3376041132637626</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="4.948129982171624" sigma-channel="3.6254960864742736" sigma-noise="0.34422809656423803" total="6.143834728894509">
        <stand>6.469488502637447e-07 9.539007307331021e-06 2.4167758648121427 2.2956460479437355e-05 1.1841528851263874e-20 2.4895076811344983 3.519535223417123 0.24167758648121423</stand>
        <channel-parameters>0.09188934965130242 1.9140814610391295 0.08292658551100052 9.75062155742235e-06 0.12020759389514996 2.606979645201635 1.62923320189651</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="4.591860168098371" sigma-channel="3.382034524532006" sigma-noise="0.3302689828720116" total="5.712478877820218">
        <stand>2.720127519736507e-06 1.3494843639867266e-05 3.4190799440118607 3.247652871140096e-05 7.535518359895193e-21 1.7567984999645938 2.488338821878309 0.34190799440118613</stand>
        <channel-parameters>0.1035805379296935 2.6758181100309395 0.1305511465361609 0.06652665050080536 0.07010945698719932 2.059378680882673 0.0008689057576895421</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="4.947458418873285" sigma-channel="3.6378617372790285" sigma-noise="0.3000860077708409" total="6.148287114156167">
        <stand>7.2648412841425e-07 9.545934422178e-06 2.4185309753948414 2.2973131190874897e-05 9.688523605579533e-21 2.485491412216825 3.5202119603687745 0.2418530975394842</stand>
        <channel-parameters>0.10059155168310284 1.9234777198013633 0.09108809908740818 4.8170408960418476e-05 0.13073945105826415 2.612518058982242 1.6350878765465247</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="0.19133898368333133" sigma-channel="0.21638859935654883" sigma-noise="0.2990159518136188" total="0.415746523794804">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.14247018984010237 3.2484057760818036e-05 5.337658838259095e-21 0.07333558009663234 0.10359423527060255 0.014247018984010238</stand>
        <channel-parameters>0.08986127804837767 0.10865531645084721 0.11399207487002161 0.061490173283436804 0.05804153355923616 0.0824556992459667 4.843881167305608e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="0.20628093508705675" sigma-channel="0.2294397257517081" sigma-noise="0.34422809656423803" total="0.46226333879905285">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.1008092176584321 2.2973676456279848e-05 7.616256056608356e-21 0.10386257306818406 0.14662969047410698 0.01008092176584321</stand>
        <channel-parameters>0.09188934965130244 0.07987799342858977 0.08298877550658215 0.12050406093964211 5.4759832584204287e-05 0.1086111074851172 0.06792422328368623</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="0.2431753167060466" sigma-channel="0.22233033201435212" sigma-noise="0.3302689828720116" total="0.4665218239654081">
        <stand>9.099361126656497e-07 7.103205792614689e-09 0.00014613409059464116 1.7094489793524537e-08 6.988296193283756e-21 0.21995001898966451 0.10371211227228865 1.4613409059464023e-05</stand>
        <channel-parameters>0.10358053792969352 6.096967872098935e-05 6.871748091758019e-05 0.16044017468174188 0.02908707901192459 0.08583337248326972 0.06890112195899241</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="0.20626996324801136" sigma-channel="0.242007566362326" sigma-noise="0.3000860077708409" total="0.43722599645354204">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 0.10090656577629348 2.299587914415984e-05 4.306010491368681e-21 0.10372854380748164 0.14664150143608323 0.010090656577629345</stand>
        <channel-parameters>0.10059155168310281 0.08028365870465255 0.09117829435968686 0.13114214970513724 1.6689963600669413e-05 0.10882968838555514 0.06817543477908952</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="0.19126912970895363" sigma-channel="0.21627242551603829" sigma-noise="0.2990159518136188" total="0.4156539202957374">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.1425175799552718 3.248405776081803e-05 3.0411199095291314e-21 0.07324793164083278 0.10346132631633911 0.014251757995527177</stand>
        <channel-parameters>0.08986127804837767 0.10850413940302592 0.11399207487002161 0.061490173283436804 0.05804153355923616 0.08234991053358115 5.051845952585855e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="0.20606845575860397" sigma-channel="0.22931197979372106" sigma-noise="0.34422809656423803" total="0.4621051557815494">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.10074209505197615 2.2973676456279838e-05 7.616256056608356e-21 0.10375598485486011 0.14645287308194982 0.010074209505197617</stand>
        <channel-parameters>0.09188934965130244 0.07975346083310786 0.08298877550658215 0.12050406093964211 5.4759832584204287e-05 0.10848013583317738 0.06784842334695626</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="0.24281630642866306" sigma-channel="0.2222436055020165" sigma-noise="0.3302689828720116" total="0.46629344827212343">
        <stand>9.099361126656497e-07 7.103205792615465e-09 4.01750848691755e-06 1.7094489793523005e-08 2.395218335823829e-21 0.21963421934776522 0.1035401774289867 4.0175084869166965e-07</stand>
        <channel-parameters>0.10358053792969352 5.64051975453579e-05 6.871748091758019e-05 0.16044017468174188 0.02908707901192459 0.08569107717055599 0.06879837150026728</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="0.20602288187700993" sigma-channel="0.2418729756581146" sigma-noise="0.3000860077708409" total="0.4370349828909128">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 0.10083953451256192 2.299587914415984e-05 2.8706736609124542e-22 0.1036074797249407 0.146426157282378 0.010083953451256188</stand>
        <channel-parameters>0.10059155168310281 0.0801707011125583 0.09117829435968686 0.13114214970513724 1.6689963600669413e-05 0.10866987116523293 0.06808559904684591</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="0.7652510862918632" sigma-channel="0.5706103329319525" sigma-noise="0.2990159518136188" total="1.000307910874744">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.5699518450970682 3.2484057760818036e-05 1.6147539342632556e-21 0.29321084770283 0.414177577651015 0.0569951845097068</stand>
        <channel-parameters>0.0898612780483777 0.434394500231657 0.11399207487002162 0.0614901732834368 0.05804153355923616 0.32966411391528855 0.00019687471847144611</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="0.8248050107217731" sigma-channel="0.6278131257374374" sigma-noise="0.34422809656423803" total="1.0922204946915226">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.40313618592533895 2.2973676456279838e-05 7.499634939133788e-21 0.4152904099527503 0.5862535358081921 0.04031361859253391</stand>
        <channel-parameters>0.09188934965130244 0.3193251748211362 0.08298877550658212 0.12050406093964211 5.47598325842043e-05 0.434247972462559 0.27158319322965</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="0.9721627112810122" sigma-channel="0.4805417413684258" sigma-noise="0.3302689828720116" total="1.1336217638392272">
        <stand>9.099361126656497e-07 7.103205792615255e-09 0.00037135979814319946 1.709448979352196e-08 3.9471762837546245e-22 0.8793263764958089 0.4145905468242017 3.7135979814319594e-05</stand>
        <channel-parameters>0.10358053792969352 0.0002370319931204884 6.871748091758019e-05 0.16044017468174193 0.029087079011924588 0.34312004696400833 0.275450362147882</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="0.8247092145613092" sigma-channel="0.6342204552777072" sigma-noise="0.3000860077708409" total="1.0827892161149533">
        <stand>2.7271856968674783e-06 9.555386789314745e-06 0.4035257154119579 2.299587914415984e-05 1.2630964108014798e-20 0.4147325791061151 0.5862429895137752 0.0403525715411958</stand>
        <channel-parameters>0.10059155168310281 0.32096519843046883 0.09117829435968687 0.13114214970513727 1.6689963600669406e-05 0.43507902771173734 0.2725669855179927</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="0.765181231462831" sigma-channel="0.5704341298319368" sigma-noise="0.2990159518136188" total="1.0001539645970003">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.5699992340844285 3.2484057760818036e-05 5.2748628519266346e-21 0.2931231992470304 0.41404466869675155 0.05699992340844286</stand>
        <channel-parameters>0.0898612780483777 0.4342433231838356 0.11399207487002162 0.0614901732834368 0.05804153355923616 0.32955832520290296 0.00019895436632421027</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="0.8245925321792847" sigma-channel="0.6276264065061309" sigma-noise="0.34422809656423803" total="1.0919527154295108">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.4030690649162938 2.2973676456279838e-05 6.100181529438965e-22 0.41518382173942636 0.586076718416035 0.04030690649162939</stand>
        <channel-parameters>0.09188934965130244 0.3192006422256543 0.08298877550658212 0.12050406093964211 5.47598325842043e-05 0.4341170008106192 0.27150739329292</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="0.9718037009898601" sigma-channel="0.4803812442311778" sigma-noise="0.3302689828720116" total="1.133245857752852">
        <stand>9.099361126656497e-07 7.103205792615513e-09 0.00022924659818303526 1.709448979352502e-08 4.98779548583539e-21 0.8790105768539095 0.4144186119808998 2.292465981830317e-05</stand>
        <channel-parameters>0.10358053792969352 0.00023246751194490117 6.871748091758019e-05 0.16044017468174193 0.029087079011924588 0.3429777516512945 0.2753476116891568</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="0.8244621339739177" sigma-channel="0.6340150491912974" sigma-noise="0.3000860077708409" total="1.0824807180812555">
        <stand>2.7271856968674783e-06 9.555386789314745e-06 0.4034586857434635 2.299587914415984e-05 1.1482694643649817e-21 0.41461151502357424 0.58602764536007 0.040345868574346334</stand>
        <channel-parameters>0.10059155168310281 0.32085224083837455 0.09117829435968687 0.13114214970513727 1.6689963600669406e-05 0.4349192104914151 0.27247714978574905</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="2.295683395594587" sigma-channel="1.6443872129129198" sigma-noise="0.2990159518136188" total="2.839644713382154">
        <stand>2.672972471902261e-06 1.3497972156019447e-05 1.7099029290907688 3.2484057760818036e-05 6.889616786189891e-21 0.8795448946526906 1.2423998239987815 0.17099029290907683</stand>
        <channel-parameters>0.08986127804837768 1.3030323236471493 0.11399207487002166 0.06149017328343678 0.05804153355923616 0.9888865530334798 0.0005927038032671031</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="2.4742025484374666" sigma-channel="1.8187425319647306" sigma-noise="0.34422809656423803" total="3.089983111723456">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 1.209341429951043 2.297367645627984e-05 8.181419933600494e-21 1.2457646416449273 1.758583790032419 0.12093414299510431</stand>
        <channel-parameters>0.09188934965130244 0.9578509918679267 0.08298877550658212 0.12050406093964212 5.475983258420429e-05 1.302612945735737 0.8146737797522198</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="2.9161291164128946" sigma-channel="1.3339011304968513" sigma-noise="0.3302689828720116" total="3.2236902535105854">
        <stand>9.099361126656503e-07 7.1032057926148515e-09 0.0009719517633183479 1.7094489793528253e-08 5.490163376495069e-21 2.637663329845528 1.2435997056293033 9.719517633182823e-05</stand>
        <channel-parameters>0.10358053792969354 0.0007065314981859625 6.871748091758023e-05 0.160440174681742 0.029087079011924588 1.0292178455793113 0.8262483359849208</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="2.4738805568913707" sigma-channel="1.8260053197334052" sigma-noise="0.3000860077708409" total="3.0894064234929814">
        <stand>2.7271856968674775e-06 9.555386789314747e-06 1.210510109760726 2.299587914415983e-05 1.0657375966137486e-20 1.2440766732358046 1.7585136243876198 0.12105101097607263</stand>
        <channel-parameters>0.10059155168310277 0.9627826376993122 0.09117829435968684 0.13114214970513718 1.6689963600669406e-05 1.3050772659148893 0.8176111208217341</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="2.295613533524705" sigma-channel="1.6442038010163875" sigma-noise="0.2990159518136188" total="2.839482025654948">
        <stand>2.672972471902261e-06 1.3497972156019447e-05 1.7099503084537213 3.2484057760818036e-05 6.243715212484588e-21 0.8794572461968907 1.2422669150445178 0.17099503084537226</stand>
        <channel-parameters>0.08986127804837768 1.3028811465993282 0.11399207487002166 0.06149017328343678 0.05804153355923616 0.9887807643210942 0.0005947834511198714</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="2.473990076624537" sigma-channel="1.8185491891791774" sigma-noise="0.34422809656423803" total="3.0896991819860338">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 1.2092743225738551 2.2973676456279848e-05 9.580873343295317e-21 1.2456580534316026 1.7584069726402625 0.12092743225738552</stand>
        <channel-parameters>0.09188934965130244 0.957726459272445 0.08298877550658212 0.12050406093964212 5.475983258420429e-05 1.3024819740837976 0.8145979798154899</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="2.9157701061298704" sigma-channel="1.333727689513817" sigma-noise="0.3302689828720116" total="3.223293728877927">
        <stand>9.099361126656503e-07 7.103205792614608e-09 0.000829867425660356 1.7094489793526886e-08 3.3371581308107287e-21 2.6373475302036287 1.2434277707860013 8.298674256602899e-05</stand>
        <channel-parameters>0.10358053792969354 0.0007019670170102007 6.871748091758023e-05 0.160440174681742 0.029087079011924588 1.0290755502665974 0.8261455855261958</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="2.4736334830316697" sigma-channel="1.8257913127791574" sigma-noise="0.3000860077708409" total="3.089082086681264">
        <stand>2.7271856968674775e-06 9.555386789314747e-06 1.2104430937055382 2.2995879144159838e-05 8.289070195884712e-21 1.2439556091532633 1.7582982802339147 0.12104430937055381</stand>
        <channel-parameters>0.10059155168310277 0.9626696801072178 0.09117829435968684 0.13114214970513718 1.6689963600669406e-05 1.304917448694567 0.8175212850894911</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="4.591331870111159" sigma-channel="3.27578642792105" sigma-noise="0.2990159518136188" total="5.648054143002632">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 3.419829564107087 3.2484057760818036e-05 8.396720458168929e-21 1.7590459650774812 2.4847331935204315 0.34198295641070864</stand>
        <channel-parameters>0.08986127804837771 2.605989058770388 0.1139920748700216 0.06149017328343678 0.05804153355923615 1.977720211710767 0.0011864474304606003</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="4.948298849268704" sigma-channel="3.6250570000991686" sigma-noise="0.34422809656423803" total="6.1437116418421045">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 2.418649283205645 2.297367645627985e-05 9.688523605579533e-21 2.4914759891831917 3.51707917136876 0.24186492832056444</stand>
        <channel-parameters>0.09188934965130242 1.9156397174381121 0.08298877550658211 0.12050406093964211 5.475983258420428e-05 2.6051604056455044 1.629309659536075</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="5.832078726331318" sigma-channel="2.64665035154752" sigma-noise="0.3302689828720116" total="6.413031884726619">
        <stand>9.099361126656495e-07 7.103205792614729e-09 0.0018728126440157506 1.709448979352624e-08 5.382513114210852e-21 5.275168759870105 2.487113443836955 0.00018728126440156192</stand>
        <channel-parameters>0.1035805379296935 0.001410780755783955 6.871748091758021e-05 0.16044017468174188 0.029087079011924578 2.0583645435022655 1.652445296740479</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="4.9476375649646815" sigma-channel="3.637239193413705" sigma-noise="0.3000860077708409" total="6.148062949939132">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 2.42098668851732 2.299587914415984e-05 1.2056829375832309e-20 2.4880928144303387 3.516919576698388 0.2420986688517321</stand>
        <channel-parameters>0.10059155168310284 1.9255087966025777 0.0911782943596869 0.13114214970513718 1.6689963600669413e-05 2.6100746232196177 1.6351773237773475</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="4.591261983600277" sigma-channel="3.275602293918202" sigma-noise="0.2990159518136188" total="5.647890538016326">
        <stand>2.6729724719022615e-06 1.3497972156019446e-05 3.4198769109818934 3.248405776081803e-05 6.674316261621457e-21 1.7589583166216818 2.4846002845661683 0.34198769109818933</stand>
        <channel-parameters>0.08986127804837771 2.6058378817225667 0.1139920748700216 0.06149017328343678 0.05804153355923615 1.9776144229983819 0.0011885270783133753</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="4.948086400172585" sigma-channel="3.6248629995823993" sigma-noise="0.34422809656423803" total="6.143426061391041">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 2.418582221844152 2.297367645627985e-05 8.612020982737363e-21 2.491369400969868 3.5169023539766027 0.24185822218441522</stand>
        <channel-parameters>0.09188934965130242 1.9155151848426306 0.08298877550658211 0.12050406093964211 5.475983258420428e-05 2.605029433993564 1.629233859599345</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="5.831719716078614" sigma-channel="2.6464755300241842" sigma-noise="0.3302689828720116" total="6.412633248437347">
        <stand>9.099361126656495e-07 7.1032057926148275e-09 0.0017308257339416567 1.7094489793525953e-08 7.104917310758325e-21 5.274852960228206 2.486941508993653 0.00017308257339415255</stand>
        <channel-parameters>0.1035805379296935 0.0014062162746083635 6.871748091758021e-05 0.16044017468174188 0.029087079011924578 2.0582222481895522 1.6523425462817536</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="4.947390513815905" sigma-channel="3.6370243235858433" sigma-noise="0.3000860077708409" total="6.147737017684678">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 2.4209197184152083 2.2995879144159845e-05 8.827321507305798e-21 2.4879717503477976 3.516704232544682 0.2420919718415208</stand>
        <channel-parameters>0.10059155168310284 1.925395839010483 0.0911782943596869 0.13114214970513718 1.6689963600669413e-05 2.609914805999295 1.6350874880451032</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="0.24316501714129188" sigma-channel="0.21676492929390712" sigma-noise="0.2990159518136188" total="0.4421841240615969">
        <stand>1.7895007858932167e-06 1.1194810396532345e-09 5.934088216538194e-05 2.694129631768926e-09 3.0500907647194828e-21 0.21999421906101946 0.1035942352706025 5.934088216537382e-06</stand>
        <channel-parameters>0.08986127804837767 7.090610281884637e-06 9.454158373770876e-06 0.14839924627442447 0.024111271542864653 0.08245569924596667 0.09751591199016958</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="0.2062339660218194" sigma-channel="0.22926094528834376" sigma-noise="0.34422809656423803" total="0.4621536673443502">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.10091734549531856 2.2998342570098315e-05 3.0142073439580772e-21 0.10366305155657092 0.14662969047410704 0.010091734549531854</stand>
        <channel-parameters>0.09188934965130244 0.07993897914058934 0.08307787794459182 9.783752216852135e-06 0.12009808951405279 0.10861110748511722 0.06785890063623659</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="0.19136349467197086" sigma-channel="0.23861222451361058" sigma-noise="0.3302689828720116" total="0.45014817763456094">
        <stand>4.992987602234471e-07 1.3498592646275532e-05 0.14247678244707881 3.248555102521995e-05 4.7007281197441436e-21 0.07321989996906816 0.1037121122722886 0.014247678244707884</stand>
        <channel-parameters>0.10358053792969352 0.1116000203601352 0.13058741498787715 0.06641691479973716 0.07014737086060417 0.0858333724832697 1.760420370697094e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="0.20629433488118173" sigma-channel="0.24174389251125158" sigma-noise="0.3000860077708409" total="0.4370916085106209">
        <stand>2.3722016244884753e-06 9.55081123069234e-06 0.10085829518110138 2.2984867659704225e-05 2.5925771500115603e-21 0.10382438235590086 0.1466415014360833 0.010085829518110136</stand>
        <channel-parameters>0.10059155168310281 0.08022318897534804 0.09113463399929203 4.819827248000589e-05 0.1307060678891763 0.10882968838555518 0.06820695091189326</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="0.2428052009832411" sigma-channel="0.21666053982451958" sigma-noise="0.2990159518136188" total="0.44193517011046846">
        <stand>1.7895007858932167e-06 1.1194810396540106e-09 8.279802802028016e-05 2.6941296317643327e-09 3.0500907647194828e-21 0.21965908279446406 0.10346132631633907 8.279802802028827e-06</stand>
        <channel-parameters>0.08986127804837767 2.510115961476453e-05 9.454158373770876e-06 0.14839924627442447 0.024111271542864653 0.08234991053358114 0.09737321002203439</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="0.20599842530007983" sigma-channel="0.22914584643213265" sigma-noise="0.34422809656423803" total="0.4619915070945022">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.10085036679196895 2.2998342570098315e-05 7.607285201418004e-21 0.10351039618687051 0.14645287308194987 0.010085036679196894</stand>
        <channel-parameters>0.09188934965130244 0.07986386639264988 0.08307787794459182 9.783752216852135e-06 0.12009808951405279 0.1084801358331774 0.0677680184730807</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="0.19126106778870125" sigma-channel="0.23849260568246394" sigma-noise="0.3302689828720116" total="0.450041242625827">
        <stand>4.992987602234471e-07 1.3498592646275533e-05 0.1425240881544845 3.248555102521995e-05 4.7007281197441436e-21 0.07310252807233039 0.1035401774289867 0.014252408815448451</stand>
        <channel-parameters>0.10358053792969352 0.11145358217993628 0.13058741498787715 0.06641691479973716 0.07014737086060417 0.08569107717055598 1.66321930530936e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="0.2060507486625796" sigma-channel="0.24162445114653655" sigma-noise="0.3000860077708409" total="0.4369106298502197">
        <stand>2.3722016244884753e-06 9.55081123069234e-06 0.10079119967592383 2.2984867659704236e-05 6.593578564908293e-21 0.10371034794726751 0.14642615728237807 0.01007911996759238</stand>
        <channel-parameters>0.10059155168310281 0.0801543379154987 0.09113463399929203 4.819827248000589e-05 0.1307060678891763 0.10866987116523294 0.06811942686049308</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="0.9721203039554359" sigma-channel="0.5397590890582009" sigma-noise="0.2990159518136188" total="1.151420122727735">
        <stand>1.7895007858932167e-06 1.1194810396533245e-09 2.415347204356858e-05 2.6941296317650147e-09 3.0142073439580772e-21 0.8794741718442448 0.4141775776510149 2.4153472043536143e-06</stand>
        <channel-parameters>0.0898612780483777 1.9925213717414642e-05 9.454158373770876e-06 0.1483992462744245 0.024111271542864653 0.32966411391528844 0.3898495950084756</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="0.8245825386818019" sigma-channel="0.6277862245658923" sigma-noise="0.34422809656423803" total="1.0920370366053802">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.40356891312925686 2.2998342570098315e-05 7.46375151837238e-21 0.4144232231717332 0.5862535358081924 0.04035689131292568</stand>
        <channel-parameters>0.09188934965130244 0.31964324744044814 0.0830778779445918 9.783752216852139e-06 0.12009808951405279 0.43424797246255914 0.2712992793002126</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="0.7653002406440886" sigma-channel="0.5949136099450306" sigma-noise="0.3302689828720116" total="1.0240528612698865">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 0.5699780889123239 3.248555102521995e-05 1.5788705135018498e-21 0.292703542031166 0.41459054682420166 0.056997808891232384</stand>
        <channel-parameters>0.10358053792969352 0.4461804241702425 0.13058741498787715 0.06641691479973715 0.07014737086060417 0.3431200469640083 6.895879884705925e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="0.8248119436849103" sigma-channel="0.6340909251653075" sigma-noise="0.3000860077708409" total="1.082791603163839">
        <stand>2.372201624488475e-06 9.55081123069234e-06 0.40333253666825625 2.2984867659704236e-05 1.1841528851263873e-21 0.4151264778106533 0.5862429895137754 0.04033325366682562</stand>
        <channel-parameters>0.10059155168310281 0.3207894793116181 0.091134633999292 4.819827248000589e-05 0.1307060678891763 0.4350790277117374 0.27269651757047275</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="0.9717604877822712" sigma-channel="0.5395914139439003" sigma-noise="0.2990159518136188" total="1.1510377400658154">
        <stand>1.7895007858932167e-06 1.1194810396533245e-09 0.00011798205546316154 2.694129631766546e-09 1.5788705135018498e-21 0.8791390355776892 0.41404466869675144 1.1798205546319392e-05</stand>
        <channel-parameters>0.0898612780483777 5.2116983614105164e-05 9.454158373770876e-06 0.1483992462744245 0.024111271542864653 0.3295583252029028 0.3897068930403404</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="0.8243469987440627" sigma-channel="0.6276181126808492" sigma-noise="0.34422809656423803" total="1.0917625438563339">
        <stand>2.499559656238417e-06 9.556410406960384e-06 0.40350193601989326 2.299834257009831e-05 2.870673660912454e-21 0.4142705678020327 0.5860767184160351 0.040350193601989326</stand>
        <channel-parameters>0.09188934965130244 0.31956813469250867 0.0830778779445918 9.783752216852139e-06 0.12009808951405279 0.4341170008106193 0.27120839713705663</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="0.7651978129007351" sigma-channel="0.5947217167796531" sigma-noise="0.3302689828720116" total="1.0238648418247007">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 0.5700253934939293 3.248555102521995e-05 2.7271399778668317e-21 0.2925861701344283 0.41441861198089963 0.057002539349392936</stand>
        <channel-parameters>0.10358053792969352 0.44603398599004346 0.13058741498787715 0.06641691479973715 0.07014737086060417 0.34297775165129446 6.798678819319694e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="0.8245683582502235" sigma-channel="0.6339087983917636" sigma-noise="0.3000860077708409" total="1.0824994014620977">
        <stand>2.372201624488475e-06 9.55081123069234e-06 0.4032654427598445 2.298486765970423e-05 1.1841528851263873e-21 0.41501244340202004 0.5860276453600701 0.04032654427598445</stand>
        <channel-parameters>0.10059155168310281 0.3207206282517687 0.091134633999292 4.819827248000589e-05 0.1307060678891763 0.43491921049141513 0.27260899351907253</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="2.916001088515589" sigma-channel="1.5414557889903746" sigma-noise="0.2990159518136188" total="3.3118814648285713">
        <stand>1.7895007858932161e-06 1.1194810396546019e-09 6.968954479440283e-05 2.694129631761618e-09 1.0549725703853269e-20 2.6380873792661794 1.2423998239987812 6.968954479438914e-06</stand>
        <channel-parameters>0.08986127804837768 9.196741104890556e-05 9.454158373770876e-06 0.14839924627442455 0.02411127154286464 0.9888865530334796 1.1694060830572914</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="2.4735120702689835" sigma-channel="1.8188605185233848" sigma-noise="0.34422809656423803" total="3.089499721649728">
        <stand>2.499559656238416e-06 9.55641040696039e-06 1.210639755477091 2.2998342570098325e-05 9.150272294158448e-21 1.243117014145499 1.7585837900324197 0.12106397554770904</stand>
        <channel-parameters>0.09188934965130244 0.9588546295734046 0.0830778779445918 9.783752216852139e-06 0.12009808951405275 1.3026129457357374 0.8138069557374815</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="2.2957982803544064" sigma-channel="1.699324574535238" sigma-noise="0.3302689828720116" total="2.875321087243115">
        <stand>4.992987602234472e-07 1.3498592646275537e-05 1.7099815761222097 3.248555102521996e-05 7.750818884463627e-21 0.8779932541967602 1.2435997056293029 0.17099815761222092</stand>
        <channel-parameters>0.10358053792969354 1.3383948343305283 0.13058741498787715 0.06641691479973713 0.07014737086060414 1.0292178455793108 0.0002059043858873091</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="2.474192239389244" sigma-channel="1.8258923144835009" sigma-noise="0.3000860077708409" total="3.0895892273251664">
        <stand>2.3722016244884745e-06 9.550811230692339e-06 1.209930509283181 2.2984867659704236e-05 8.181419933600494e-21 1.245265399023327 1.758513624387621 0.12099305092831801</stand>
        <channel-parameters>0.10059155168310277 0.9622995868750048 0.09113463399929199 4.819827248000589e-05 0.13070606788917624 1.3050772659148895 0.818002028660018</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="2.9156412723401313" sigma-channel="1.5412796659772858" sigma-noise="0.2990159518136188" total="3.3114826856209345">
        <stand>1.7895007858932161e-06 1.1194810396545775e-09 0.00021179620546437594 2.6941296317608284e-09 7.212567573042541e-21 2.637752242999624 1.2422669150445174 2.1179620546436232e-05</stand>
        <channel-parameters>0.08986127804837768 0.0001241591809455185 9.454158373770876e-06 0.14839924627442455 0.02411127154286464 0.9887807643210939 1.1692633810891562</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="2.4732765370554146" sigma-channel="1.8186864602438435" sigma-noise="0.34422809656423803" total="3.0892086772970426">
        <stand>2.499559656238416e-06 9.556410406960387e-06 1.2105727919703595 2.2998342570098315e-05 1.1195627277558573e-20 1.2429643587757986 1.7584069726402631 0.12105727919703595</stand>
        <channel-parameters>0.09188934965130244 0.9587795168254655 0.0830778779445918 9.783752216852139e-06 0.12009808951405275 1.302481974083798 0.8137160735743257</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="2.295695845382667" sigma-channel="1.6991230564482076" sigma-noise="0.3302689828720116" total="2.8751202020973747">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 1.71002887109655 3.248555102521996e-05 8.504370720453146e-21 0.8778758823000223 1.2434277707860009 0.171002887109655</stand>
        <channel-parameters>0.10358053792969354 1.3382483961503295 0.13058741498787715 0.06641691479973713 0.07014737086060414 1.0290755502665971 0.00020493237523339132</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="2.4739486606846195" sigma-channel="1.8257025864018483" sigma-noise="0.3000860077708409" total="3.089282039852862">
        <stand>2.3722016244884745e-06 9.550811230692339e-06 1.209863429001122 2.2984867659704236e-05 8.504370720453146e-21 1.2451513646146934 1.7582982802339153 0.12098634290011213</stand>
        <channel-parameters>0.10059155168310277 0.9622307358151555 0.09113463399929199 4.819827248000589e-05 0.13070606788917624 1.3049174486945676 0.8179145046086178</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="5.8318222675998586" sigma-channel="3.0678599406216396" sigma-noise="0.2990159518136188" total="6.596311553859746">
        <stand>1.7895007858932174e-06 1.1194810396544927e-09 0.00021048114136921404 2.694129631760326e-09 4.306010491368681e-21 5.2760071903990795 2.4847331935204306 2.1048114136918672e-05</stand>
        <channel-parameters>0.08986127804837771 0.00020003070704607354 9.454158373770874e-06 0.14839924627442444 0.02411127154286466 1.9777202117107664 2.3387408151305156</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="4.946906362117381" sigma-channel="3.6253377445641073" sigma-noise="0.34422809656423803" total="6.14275583921279">
        <stand>2.499559656238417e-06 9.556410406960386e-06 2.421246006242294 2.2998342570098315e-05 9.257922556442665e-21 2.486157700606148 3.5170791713687612 0.24212460062422944</stand>
        <channel-parameters>0.09188934965130242 1.9176717027728405 0.0830778779445918 9.78375221685214e-06 0.12009808951405282 2.6051604056455058 1.6275684703933855</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="4.591545352150103" sigma-channel="3.382127965577093" sigma-noise="0.3302689828720116" total="5.712281146568083">
        <stand>4.99298760223447e-07 1.3498592646275537e-05 3.4199868159467304 3.248555102521995e-05 7.104917310758325e-21 1.755927822445152 2.4871134438369547 0.3419986815946729</stand>
        <channel-parameters>0.1035805379296935 2.6767164495709577 0.13058741498787715 0.06641691479973716 0.07014737086060416 2.058364543502264 0.0004113227664476492</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="4.948262677529381" sigma-channel="3.63707483521254" sigma-noise="0.3000860077708409" total="6.148468792701675">
        <stand>2.3722016244884757e-06 9.55081123069234e-06 2.4198274554267734 2.2984867659704225e-05 9.903824130147969e-21 2.490473780842337 3.5169195766983887 0.24198274554267732</stand>
        <channel-parameters>0.10059155168310284 1.9245647482200854 0.09113463399929203 4.819827248000589e-05 0.13070606788917633 2.6100746232196186 1.6359602952943357</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="5.8314624514195685" sigma-channel="3.0676829585140055" sigma-noise="0.2990159518136188" total="6.595911127032608">
        <stand>1.7895007858932174e-06 1.1194810396542501e-09 0.0003524903591483437 2.6941296317613305e-09 8.827321507305798e-21 5.275672054132524 2.4846002845661666 3.5249035914831636e-05</stand>
        <channel-parameters>0.08986127804837771 0.0002322224769428127 9.454158373770874e-06 0.14839924627442444 0.02411127154286466 1.9776144229983805 2.33859811316238</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="4.946670851602691" sigma-channel="3.625163095892846" sigma-noise="0.34422809656423803" total="6.142463102728687">
        <stand>2.499559656238417e-06 9.556410406960387e-06 2.421179088652606 2.2998342570098325e-05 8.827321507305798e-21 2.4860050452364466 3.5169023539766036 0.24211790886526055</stand>
        <channel-parameters>0.09188934965130242 1.9175965900249001 0.0830778779445918 9.78375221685214e-06 0.12009808951405282 2.6050294339935642 1.6274775882302293</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="4.591442892780781" sigma-channel="3.3819254690497993" sigma-noise="0.3302689828720116" total="5.712078896244532">
        <stand>4.99298760223447e-07 1.3498592646275533e-05 3.420034078490789 3.248555102521995e-05 6.889616786189891e-21 1.7558104505484136 2.4869415089936524 0.3420034078490789</stand>
        <channel-parameters>0.1035805379296935 2.6765700113907576 0.13058741498787715 0.06641691479973716 0.07014737086060416 2.0582222481895514 0.0004103507557937302</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="4.948019121543683" sigma-channel="3.6368843447029335" sigma-noise="0.3000860077708409" total="6.148160096806771">
        <stand>2.3722016244884757e-06 9.550811230692339e-06 2.419760421141831 2.298486765970423e-05 9.042622031874231e-21 2.490359746433704 3.516704232544684 0.24197604211418308</stand>
        <channel-parameters>0.10059155168310284 1.9244958971602355 0.09113463399929203 4.819827248000589e-05 0.13070606788917633 2.609914805999296 1.6358727712429355</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="1.124969486778291e-07" sigma-stand="1.8625556150087093e-07" bound="7.389177919445193e-10" sigma-canonical="5.812950229015865e-07" sigma-bias-instability="3.9325381757645873e-07" sigma-total="4.494388308660985e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="7.010882020211217e-07" sigma-stand="7.466873942060836e-06" bound="5.98184311315315e-05" sigma-canonical="8.011399254439637e-06" sigma-bias-instability="1.3483644966349232e-06" sigma-total="7.619961807609399e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="6.551332026210569e-07" sigma-stand="6.6897811986157486e-06" bound="5.98184206922619e-05" sigma-bias-instability="1.2599817693094555e-06" sigma-total="6.83885414799303e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="7.250285616892245e-07" sigma-stand="8.03085282059975e-06" bound="3.594316292805088e-08" sigma-bias-instability="1.394407675148002e-06" sigma-total="8.183192299213783e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.773298319179184e-08" sigma-stand="2.957112373229731e-08" bound="4.410123932449369e-11" sigma-canonical="1.0257556646530203e-07" sigma-bias-instability="6.220638149688201e-08" sigma-total="7.112344163921507e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.8413109824162782e-08" sigma-stand="3.7287104258093435e-08" bound="7.359410130421018e-11" sigma-canonical="1.0257555582466514e-07" sigma-bias-instability="6.447794067900081e-08" sigma-total="7.672532562039317e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.74647052961677e-08" sigma-stand="3.524964197562299e-08" bound="6.528870677726488e-11" sigma-canonical="1.025755565662236e-07" sigma-bias-instability="6.093047721956328e-08" sigma-total="7.252638309398387e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.0256030582638534e-06" sigma-stand="1.1361127498775814e-05" bound="5.0846323623904535e-08" sigma-canonical="1.265722424464342e-05" sigma-bias-instability="1.9724861221588793e-06" sigma-total="1.1576604907254526e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="6.551684574603784e-07" sigma-stand="6.689414897305342e-06" bound="5.98184206954534e-05" sigma-canonical="3.7000275779856945e-06" sigma-bias-instability="1.2600495730057782e-06" sigma-total="6.838511702291201e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="1.129384055785718e-07" sigma-stand="2.091654345129854e-07" bound="8.898117245007835e-10" sigma-canonical="6.063328149616615e-07" sigma-bias-instability="3.9303841872218184e-07" sigma-total="4.593304486328652e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="7.279269565793016e-07" sigma-stand="7.762477000080598e-06" bound="8.900087879193696e-05" sigma-canonical="8.001323829684674e-06" sigma-bias-instability="1.393745887117197e-06" sigma-total="7.920129697722834e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="6.875060083384445e-07" sigma-stand="6.5658111347955366e-06" bound="9.554192502567897e-08" sigma-bias-instability="1.3163527804054622e-06" sigma-total="6.73166584225537e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="6.74701841558328e-07" sigma-stand="1.0674257031256777e-05" bound="6.668451397983841e-08" sigma-bias-instability="1.291836924283238e-06" sigma-total="1.0773292365070137e-05"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.821317215792921e-08" sigma-stand="3.122680056178856e-08" bound="1.2127211970694166e-10" sigma-canonical="1.0699375492863055e-07" sigma-bias-instability="6.366736697283816e-08" sigma-total="7.321452267572418e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.780257033110976e-08" sigma-stand="3.828801371561063e-08" bound="7.467089086557355e-11" sigma-canonical="1.069937488662716e-07" sigma-bias-instability="6.217230883937117e-08" sigma-total="7.515516942366006e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.781582460101968e-08" sigma-stand="3.861549281873449e-08" bound="6.25325924638376e-11" sigma-canonical="1.0699374880057296e-07" sigma-bias-instability="6.170717423132407e-08" sigma-total="7.494221269393517e-08"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="6.747018415583282e-07" sigma-stand="1.0674257031256779e-05" bound="6.668451397983842e-08" sigma-canonical="1.153726856465679e-05" sigma-bias-instability="1.2918369242832383e-06" sigma-total="1.0773292365070139e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="6.875059692963512e-07" sigma-stand="6.565810884784099e-06" bound="9.554191832119713e-08" sigma-canonical="1.1537264540154266e-05" sigma-bias-instability="1.316352705652416e-06" sigma-total="6.7316655797986505e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="1.1159884000260867e-07" sigma-stand="1.8751104821998659e-07" bound="4.3521061792193656e-10" sigma-canonical="6.808868547389127e-07" sigma-bias-instability="4.697898552421954e-07" sigma-total="5.179934385520427e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="6.499246373086644e-07" sigma-stand="7.65275849455705e-06" bound="5.936331309039743e-05" sigma-canonical="8.026224704669613e-06" sigma-bias-instability="1.505252651476632e-06" sigma-total="7.82642320316077e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="6.955175621419522e-07" sigma-stand="4.501317761995782e-06" bound="5.9363295271551046e-05" sigma-bias-instability="1.6108477688094714e-06" sigma-total="4.831194138925184e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="7.191952747414348e-07" sigma-stand="8.319497505162007e-06" bound="2.3319601062153628e-08" sigma-bias-instability="1.6656863386612915e-06" sigma-total="8.515033268309064e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.7604510689605062e-08" sigma-stand="2.9799088856843143e-08" bound="5.851888444390238e-11" sigma-canonical="1.201495838037399e-07" sigma-bias-instability="7.375717767050772e-08" sigma-total="8.14740802417388e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7326336376031873e-08" sigma-stand="3.4519719541641995e-08" bound="5.850692362114105e-11" sigma-canonical="1.2014957533430423e-07" sigma-bias-instability="7.339699963854513e-08" sigma-total="8.293933038908391e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.8252483074895827e-08" sigma-stand="3.745499234234136e-08" bound="6.363717557933006e-11" sigma-canonical="1.2014957470041966e-07" sigma-bias-instability="7.698413221689519e-08" sigma-total="8.753619938604033e-08"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.016724410662625e-06" sigma-stand="1.1760684959611009e-05" bound="3.296612356395326e-08" sigma-canonical="1.2673069103925202e-05" sigma-bias-instability="2.3547762624430554e-06" sigma-total="1.2037126338650067e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="6.955010276748159e-07" sigma-stand="4.501715924713172e-06" bound="5.936329526977795e-05" sigma-canonical="3.7296147929407064e-06" sigma-bias-instability="1.6108094742939278e-06" sigma-total="4.831549969604782e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="1.1167566443642938e-07" sigma-stand="2.0917227602615334e-07" bound="1.3063728895859537e-09" sigma-canonical="6.359390545417915e-07" sigma-bias-instability="4.4337211325108637e-07" sigma-total="5.027955110121942e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="7.196877054017035e-07" sigma-stand="7.763076429590206e-06" bound="8.878476820040288e-05" sigma-canonical="7.998552747379343e-06" sigma-bias-instability="1.5720138111120637e-06" sigma-total="7.953271871833155e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="6.79927677264832e-07" sigma-stand="6.560372521072962e-06" bound="4.2545457298375976e-08" sigma-bias-instability="1.4851659867415406e-06" sigma-total="6.760658789625013e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="6.671558761261657e-07" sigma-stand="1.0674453530642342e-05" bound="8.7892045569189e-08" sigma-bias-instability="1.4572685457935332e-06" sigma-total="1.079410425905974e-05"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8009534451529022e-08" sigma-stand="3.123223964096917e-08" bound="6.33180465400294e-11" sigma-canonical="1.122180837989323e-07" sigma-bias-instability="7.182080352144768e-08" sigma-total="8.036183137919474e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7603523452614345e-08" sigma-stand="3.828776740034326e-08" bound="1.0347073298968421e-10" sigma-canonical="1.1221807808845718e-07" sigma-bias-instability="7.013428367543171e-08" sigma-total="8.182087091393894e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7616629507957674e-08" sigma-stand="3.8615774260721864e-08" bound="9.383444747422223e-11" sigma-canonical="1.1221807809821142e-07" sigma-bias-instability="6.960958250515897e-08" sigma-total="8.152924403867735e-08"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="6.671558761261657e-07" sigma-stand="1.0674453530642342e-05" bound="8.789204556918898e-08" sigma-canonical="1.1535347779654678e-05" sigma-bias-instability="1.4572685457935332e-06" sigma-total="1.079410425905974e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="6.799275886081315e-07" sigma-stand="6.5603715929578445e-06" bound="4.25454520866028e-08" sigma-canonical="1.1535346027141492e-05" sigma-bias-instability="1.4851657930887156e-06" sigma-total="6.760657837548027e-06"/>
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
