<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="896e3d6e13121fa3b46a0f302e8a09fb1f61713a1f381becaccdd53c0916d2a9">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="fd28512b8801bdb793e809b3a70018c70bf5d2ed95bc844f77c539a4a682a040" test-date="2026-11-20">
    <service-file path="service.xml" sha256="927946161835b0d9e987d105788e1b516ea8342f33cb9f2770363be518baec87"/>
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
      <plan-position index="1" name="S01" kind="static" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="2" name="S02" kind="static" psi-i="1.5707963267948966" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="3" name="S03" kind="static" psi-i="3.141592653589793" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="4" name="S04" kind="static" psi-i="4.71238898038469" psi-m="0.0" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="5" name="S05" kind="static" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="6" name="S06" kind="static" psi-i="1.5707963267948966" psi-m="3.141592653589793" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="7" name="S07" kind="static" psi-i="3.141592653589793" psi-m="3.141592653589793" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="8" name="S08" kind="static" psi-i="4.71238898038469" psi-m="3.141592653589793" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="9" name="S09" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="10" name="S10" kind="static" psi-i="1.5707963267948966" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="11" name="S11" kind="static" psi-i="3.141592653589793" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="12" name="S12" kind="static" psi-i="4.71238898038469" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="13" name="S13" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="14" name="S14" kind="static" psi-i="1.5707963267948966" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="15" name="S15" kind="static" psi-i="3.141592653589793" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="16" name="S16" kind="static" psi-i="4.71238898038469" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="17" name="S17" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="18" name="S18" kind="static" psi-i="1.5707963267948966" psi-m="1.5707963267948966" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="19" name="S19" kind="static" psi-i="3.141592653589793" psi-m="1.5707963267948966" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="20" name="S20" kind="static" psi-i="4.71238898038469" psi-m="1.5707963267948966" psi-o="0.0" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="21" name="S21" kind="static" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="22" name="S22" kind="static" psi-i="1.5707963267948966" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="23" name="S23" kind="static" psi-i="3.141592653589793" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="24" name="S24" kind="static" psi-i="4.71238898038469" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.0" total-angle="0.0" duration="10.0"/>
      <plan-position index="25" name="D001" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="26" name="D002" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="27" name="D003" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="28" name="D004" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="29" name="D005" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="30" name="D006" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="31" name="D007" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="32" name="D008" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="33" name="D009" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="34" name="D010" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="35" name="D011" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="36" name="D012" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="37" name="D013" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="38" name="D014" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="39" name="D015" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="40" name="D016" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="41" name="D017" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="42" name="D018" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="43" name="D019" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="44" name="D020" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="45" name="D021" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="46" name="D022" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="47" name="D023" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="48" name="D024" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="49" name="D025" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="50" name="D026" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="51" name="D027" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="52" name="D028" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="53" name="D029" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="54" name="D030" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="55" name="D031" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="56" name="D032" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="57" name="D033" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="58" name="D034" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="59" name="D035" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="60" name="D036" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="61" name="D037" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="62" name="D038" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="63" name="D039" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="64" name="D040" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="65" name="D041" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="66" name="D042" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="67" name="D043" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="68" name="D044" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="69" name="D045" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="70" name="D046" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="71" name="D047" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="72" name="D048" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="73" name="D049" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="74" name="D050" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="75" name="D051" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="76" name="D052" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="77" name="D053" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="78" name="D054" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="79" name="D055" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="80" name="D056" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="81" name="D057" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="82" name="D058" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="83" name="D059" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="84" name="D060" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="85" name="D061" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="86" name="D062" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="87" name="D063" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="88" name="D064" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="89" name="D065" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="90" name="D066" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="91" name="D067" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="92" name="D068" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="93" name="D069" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="94" name="D070" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="95" name="D071" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="96" name="D072" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="97" name="D073" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="98" name="D074" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="99" name="D075" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="100" name="D076" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="101" name="D077" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="102" name="D078" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="103" name="D079" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="104" name="D080" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="105" name="D081" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="106" name="D082" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="107" name="D083" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="108" name="D084" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="109" name="D085" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="110" name="D086" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="111" name="D087" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="112" name="D088" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="113" name="D089" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="114" name="D090" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="115" name="D091" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="116" name="D092" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="117" name="D093" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="118" name="D094" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="119" name="D095" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="120" name="D096" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="121" name="D097" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="122" name="D098" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-0.08726646259971647" total-angle="0.0" duration="72.0"/>
      <plan-position index="123" name="D099" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="124" name="D100" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="125" name="D101" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="126" name="D102" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="127" name="D103" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="128" name="D104" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
    </plan>
    <protocol language="en" operator="Demo operator" organisation="strapcal example">
      <approvers>
        <approver role="QA engineer" name="Demo QA"/>
      </approvers>
    </protocol>
    <certificate number="SC-2025-0001-0017" issued="2025-02-05" test-start="2025-02-03" test-end="2025-02-04" location="Room 101, rate-table hall" decision-rule="simple">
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.539230920810948" noise-sigma="4.5125485940958106" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.4758114601916085" quantisation-floor="7.85494011952222e-176" adequacy-chi2="49.63568414884712" adequacy-dof="105" adequacy-p="0.999999120234238" adequate="true">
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
        <row>0.00808374977171554 0.0004793269308462779 0.00013602048903710746 0.000262586035764363 3.101137046788519e-05 7.907687905025209e-05 1.830450090629351e-05 -0.0031811778716862374 0.00012449387914256077 0.0038168755003324464 -0.0031001350397897335 -0.0001111909709420279 -0.00374195902495795 -1.4230493870791828e-05 3.265835886577718e-05 4.5997851345290245e-05 3.010073617745001e-05 -5.663531652616792e-05 -2.0039077700965666e-05 -1.3120354357561965e-05 1.372838827600476e-06 4.6029311096050575e-05 -4.566615853330826e-06</row>
        <row>0.0004793269308462779 0.0002094238330323616 1.6057325958519315e-06 -1.7514636941240065e-05 1.2891835629274204e-05 -1.993395126328755e-06 1.2928151708565317e-06 -0.0001401338232856909 8.805804692330219e-05 0.0007626600853086413 0.00011748512890044912 -0.0006654018978629011 -0.00010127171986910828 -1.4946553504834613e-06 3.0647943231427137e-06 3.962927890270205e-06 2.152349182938123e-06 -5.078460849389568e-06 -1.9481426554634116e-06 -1.2498747328719884e-06 4.880457230645585e-07 3.916092486859033e-06 -3.107651348778533e-07</row>
        <row>0.00013602048903710746 1.6057325958519315e-06 0.0001986650087285127 -2.171936094112449e-07 -1.985978141544853e-06 8.437727541633222e-06 -1.0688241758530187e-06 -3.824229316302476e-05 0.0013194213978455266 -0.0001729000362958941 2.3344761641786026e-05 0.0005775612947890372 7.981539857670347e-05 -6.328698984690357e-07 1.043390686819814e-06 2.1576135695240393e-06 1.321650089045585e-06 -2.517273456297622e-06 -1.0109089651267284e-06 -1.01546451665639e-06 -7.242230685817123e-08 1.747467633645587e-06 -2.0734485215044584e-07</row>
        <row>0.000262586035764363 -1.7514636941240062e-05 -2.171936094112449e-07 0.00024040393583905377 1.8011726877927489e-06 1.951792614294421e-06 1.616300278995781e-06 -0.0001404175619716128 -0.00019632511304168692 0.0015591370041610952 -8.697891049265223e-05 0.0008079163609194559 -1.4468316610414748e-05 -4.5123933005982463e-07 1.163736418033814e-06 1.603174039004361e-06 1.3142214723163035e-06 -2.3515356908779775e-06 -9.556090594368883e-07 -5.00327248528688e-07 -7.480805761891109e-07 2.0151496601825624e-06 -7.155539991378898e-07</row>
        <row>3.101137046788519e-05 1.2891835629274204e-05 -1.985978141544853e-06 1.8011726877927489e-06 2.0968323791397068 -0.2257785241188133 0.18964169852009918 7.526920667077724e-05 -0.00020612562477470708 0.00010249353320720129 0.0001262994024540299 -0.00016000058548029683 3.016637150531395e-05 -0.2736411096373604 0.45041253722672103 0.6729342882553698 0.3688618384257083 -0.8007986056589992 -0.34923560820246763 -0.19541794229491818 0.037009534294001604 0.6459226625536786 -0.04498612113876951</row>
        <row>7.907687905025209e-05 -1.993395126328755e-06 8.437727541633222e-06 1.951792614294421e-06 -0.2257785241188133 2.0947048778621022 0.250469118216769 -0.00014538949340707217 0.00023202399436949114 0.00011352433006374503 -6.171164116360668e-05 -0.00015433456140918244 3.7574800939589604e-05 -0.19592398329801475 0.3427252306819245 0.6255285443363363 0.41964797598733894 -0.7631252335502424 -0.2618566375353181 -0.2786510574781004 0.01298524711757288 0.5214195391781499 -0.062137605308494055</row>
        <row>1.830450090629351e-05 1.2928151708565317e-06 -1.0688241758530187e-06 1.616300278995781e-06 0.18964169852009918 0.250469118216769 2.6773423520697315 -1.0839244746756145e-05 -5.2917374692030685e-06 0.0002598868714717009 9.872818786002352e-06 -0.0002518722959624477 1.295182501977172e-05 -0.046804812993271376 0.1580082304942549 0.10502653068775875 0.17489744045113134 -0.28192925600435537 -0.0738430123045146 -0.06221237084684415 -0.1265599230343801 0.22508362408224325 -0.15327469662245383</row>
        <row>-0.0031811778716862374 -0.0001401338232856909 -3.824229316302476e-05 -0.0001404175619716128 7.526920667077724e-05 -0.00014538949340707217 -1.0839244746756145e-05 0.05896844067885365 0.009669290193279893 -0.03481535817213885 -0.013252542622815559 0.018320950283243695 -0.0061225915566777206 1.7768527511075677e-05 -4.025017588966349e-05 -2.702993569698847e-05 -1.2831832767650384e-05 4.535271273233867e-05 8.192304577051699e-06 1.3749239725937999e-05 -1.2682336464610127e-05 -2.3379672788987334e-05 2.7684515557345935e-06</row>
        <row>0.00012449387914256077 8.805804692330219e-05 0.0013194213978455266 -0.00019632511304168692 -0.00020612562477470708 0.00023202399436949114 -5.2917374692030685e-06 0.009669290193279893 0.42078451542007045 0.11449181085074694 0.018078426965764748 -0.10971524856774402 -0.030008690885841724 -4.774195262795081e-06 2.708787216238337e-05 5.437427572647964e-05 -4.530367360351066e-05 -5.849691197375106e-05 -4.4185454357005366e-05 -3.3474953748799115e-06 3.55244388410297e-06 3.951884018477942e-05 1.572857684684789e-08</row>
        <row>0.0038168755003324464 0.0007626600853086413 -0.0001729000362958941 0.0015591370041610952 0.00010249353320720129 0.00011352433006374503 0.0002598868714717009 -0.03481535817213885 0.11449181085074694 0.6557476274593488 0.004989043272933728 -0.07065436902968486 -0.10975136523630084 -3.3224185876778486e-05 8.078314537816284e-05 0.00018845785051647997 4.478632960362857e-05 -0.00026177729672569305 -8.754562373055512e-05 -2.8575760641066372e-05 7.042683594478205e-06 0.00014458115188461826 -1.1357865488042672e-05</row>
        <row>-0.0031001350397897335 0.00011748512890044912 2.3344761641786026e-05 -8.697891049265223e-05 0.0001262994024540299 -6.171164116360668e-05 9.872818786002352e-06 -0.013252542622815559 0.018078426965764748 0.004989043272933728 0.11164245231063394 -0.02052310429664709 -0.020959913293003653 -9.435645524942114e-06 2.577444035761571e-05 1.7748169041855177e-05 2.104078870423503e-05 -2.9270560049842408e-05 -5.661539138487916e-06 -3.099290564837277e-05 7.17167799070961e-06 1.6565950494477723e-05 -2.3934501226561826e-06</row>
        <row>-0.0001111909709420279 -0.0006654018978629011 0.0005775612947890372 0.0008079163609194559 -0.00016000058548029683 -0.00015433456140918244 -0.0002518722959624477 0.018320950283243695 -0.10971524856774402 -0.07065436902968486 -0.020523104296647086 0.6364548089873354 -0.005245173288060729 4.489071111546531e-05 -0.00010651374566886353 -0.00025531324782389277 -7.757549352107332e-05 0.0003146777836292596 0.00015805517511031976 4.3040642456658275e-05 -8.485865025189148e-05 -0.00023320086837406079 9.817839538819536e-06</row>
        <row>-0.00374195902495795 -0.00010127171986910828 7.981539857670347e-05 -1.4468316610414746e-05 3.016637150531395e-05 3.7574800939589604e-05 1.295182501977172e-05 -0.0061225915566777206 -0.030008690885841724 -0.10975136523630083 -0.020959913293003653 -0.005245173288060729 0.16460019132472276 -9.265154252443477e-06 1.792938388520252e-05 6.2290294805893e-06 2.029132943890827e-05 -3.504045975889372e-06 1.3920860080984484e-05 -5.082954445590897e-06 8.424352551706561e-07 -1.089702698584621e-05 -3.756025355958161e-06</row>
        <row>-1.4230493870791828e-05 -1.4946553504834613e-06 -6.328698984690357e-07 -4.5123933005982463e-07 -0.2736411096373604 -0.19592398329801475 -0.046804812993271376 1.7768527511075677e-05 -4.774195262795081e-06 -3.3224185876778486e-05 -9.435645524942114e-06 4.489071111546531e-05 -9.265154252443477e-06 0.08325752635418131 -0.11279561116242666 -0.19673019527689706 -0.1056119179281988 0.21432894055612314 0.10207875420218607 0.0487214426753769 0.004864289186074925 -0.17567218030053983 0.011122837169923315</row>
        <row>3.265835886577718e-05 3.0647943231427137e-06 1.043390686819814e-06 1.163736418033814e-06 0.45041253722672103 0.3427252306819245 0.1580082304942549 -4.025017588966349e-05 2.708787216238337e-05 8.078314537816284e-05 2.577444035761571e-05 -0.00010651374566886353 1.792938388520252e-05 -0.11279561116242666 0.6528863338620267 0.9578239400678998 0.37003906387695135 -0.9335432031472717 -0.7377381266205743 -0.12395488438185337 -0.1034812475296454 0.5485425145813607 -0.03952653053373651</row>
        <row>4.5997851345290245e-05 3.962927890270205e-06 2.1576135695240393e-06 1.6031740390043609e-06 0.6729342882553699 0.6255285443363363 0.10502653068775872 -2.702993569698847e-05 5.437427572647964e-05 0.00018845785051647997 1.7748169041855177e-05 -0.00025531324782389277 6.229029480589299e-06 -0.19673019527689706 0.9578239400678998 9.66532013259617 1.1486232984156954 -6.668242063706188 -8.096196327366151 -0.19677326434679832 -3.6074289390432175 5.086243141409456 -0.1312531853086426</row>
        <row>3.010073617745001e-05 2.152349182938123e-06 1.321650089045585e-06 1.3142214723163035e-06 0.3688618384257083 0.41964797598733894 0.17489744045113134 -1.2831832767650384e-05 -4.530367360351066e-05 4.478632960362857e-05 2.104078870423503e-05 -7.757549352107332e-05 2.029132943890827e-05 -0.1056119179281988 0.37003906387695135 1.1486232984156954 0.6143190727203052 -0.8983665618270515 -0.902470605391442 -0.10513087497680398 -0.3387569839775224 0.705595110043646 -0.044241448634927495</row>
        <row>-5.663531652616792e-05 -5.078460849389568e-06 -2.517273456297622e-06 -2.351535690877977e-06 -0.8007986056589992 -0.7631252335502424 -0.28192925600435537 4.535271273233867e-05 -5.8496911973751064e-05 -0.00026177729672569305 -2.9270560049842408e-05 0.0003146777836292596 -3.504045975889372e-06 0.21432894055612314 -0.9335432031472717 -6.668242063706188 -0.8983665618270515 5.769141909322492 5.671648603815819 0.23108279615198093 2.3287927403784456 -3.8412312269809297 0.12423270130062292</row>
        <row>-2.0039077700965666e-05 -1.9481426554634116e-06 -1.0109089651267284e-06 -9.55609059436888e-07 -0.34923560820246763 -0.2618566375353181 -0.07384301230451457 8.192304577051699e-06 -4.418545435700537e-05 -8.754562373055512e-05 -5.661539138487915e-06 0.00015805517511031976 1.3920860080984486e-05 0.10207875420218607 -0.7377381266205743 -8.096196327366151 -0.902470605391442 5.671648603815819 7.367015783160155 0.10577347179871988 3.0779835585600943 -4.160754512972065 0.0720023629395381</row>
        <row>-1.3120354357561965e-05 -1.2498747328719884e-06 -1.01546451665639e-06 -5.00327248528688e-07 -0.19541794229491818 -0.2786510574781004 -0.06221237084684415 1.3749239725937999e-05 -3.3474953748799115e-06 -2.8575760641066372e-05 -3.099290564837277e-05 4.3040642456658275e-05 -5.082954445590897e-06 0.0487214426753769 -0.12395488438185337 -0.19677326434679832 -0.10513087497680398 0.23108279615198093 0.10577347179871988 0.11211226730094295 -0.003296204488499094 -0.16878223661995578 0.015463152418236942</row>
        <row>1.372838827600476e-06 4.880457230645585e-07 -7.242230685817122e-08 -7.480805761891109e-07 0.037009534294001604 0.012985247117572884 -0.1265599230343801 -1.2682336464610127e-05 3.5524438841029696e-06 7.042683594478203e-06 7.17167799070961e-06 -8.485865025189148e-05 8.424352551706563e-07 0.004864289186074925 -0.1034812475296454 -3.6074289390432175 -0.3387569839775224 2.3287927403784456 3.0779835585600943 -0.003296204488499094 2.0191522330461322 -1.9753151502132602 0.03482880611678837</row>
        <row>4.6029311096050575e-05 3.916092486859033e-06 1.747467633645587e-06 2.015149660182562e-06 0.6459226625536786 0.5214195391781499 0.22508362408224325 -2.3379672788987334e-05 3.9518840184779426e-05 0.00014458115188461826 1.6565950494477723e-05 -0.00023320086837406079 -1.089702698584621e-05 -0.17567218030053983 0.5485425145813607 5.086243141409456 0.705595110043646 -3.8412312269809297 -4.160754512972065 -0.16878223661995578 -1.9753151502132602 3.3899492654712944 -0.11040192941091713</row>
        <row>-4.566615853330826e-06 -3.107651348778533e-07 -2.0734485215044584e-07 -7.155539991378898e-07 -0.04498612113876951 -0.062137605308494055 -0.15327469662245383 2.7684515557345935e-06 1.5728576846847836e-08 -1.1357865488042672e-05 -2.3934501226561826e-06 9.817839538819536e-06 -3.756025355958161e-06 0.011122837169923315 -0.03952653053373651 -0.1312531853086426 -0.044241448634927495 0.12423270130062292 0.0720023629395381 0.015463152418236942 0.03482880611678837 -0.11040192941091713 0.09547404037441971</row>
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
        <physical-parameter name="mu" value="6.1763387802645065e-06" sigma="4.496808808950238e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.0014738341929525e-06" sigma="3.811381332568651e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-0.00029539460270926334" sigma="6.839393738653374e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.0003004355381025764" sigma="8.183744603475748e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="3.686258439938175e-07" sigma="7.116144671621907e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.195276330339906e-07" sigma="7.676331079375559e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.806842302593003e-07" sigma="7.256253458386257e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="0.0004250055441525902" sigma="1.1577386118210888e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7851028139521605" sigma="6.839051378046408e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.507770415930626" noise-sigma="4.477157638345158" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.3479956722832946" quantisation-floor="4.193356299125301e-173" adequacy-chi2="51.72242572159897" adequacy-dof="105" adequacy-p="0.9999972112211724" adequate="true">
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
        <row>0.008439774365245536 0.0005944719223190124 0.00016494225072170393 0.00022758593795162797 -2.4364130114293694e-05 4.313124534228585e-06 -1.7527563587682565e-05 -0.002971794323215734 0.0015016322126020368 0.003173159109516627 -0.002829834774320396 -0.0004664021688029834 -0.0034645434730623 -4.340112915777382e-06 -1.1360916675463136e-06 5.35812788506862e-06 1.6767712524300995e-05 -1.2918820734374118e-05 -7.188870221833309e-06 -1.0676974906163757e-06 -9.3198470162854e-06 1.1692589359150074e-05 2.3536972112779604e-06</row>
        <row>0.0005944719223190124 0.00024676188474585526 -6.39680976078331e-07 -1.6448963037521784e-05 1.3843551920693537e-06 -1.0615070352091889e-07 -5.622748761603006e-06 0.000230872996107833 0.0002347612460117422 0.0006580691006169222 0.00018863159351060362 -0.0006634676487071856 -0.00022133311304096986 -5.282387660713683e-07 1.6057154109925893e-08 3.7950528541848635e-07 -2.3139644838049223e-07 -1.9537609535886223e-07 -8.033189895783132e-07 3.1425010307267635e-08 -7.23985415521957e-08 3.9280973529763555e-07 9.780141731007446e-08</row>
        <row>0.00016494225072170393 -6.39680976078331e-07 0.0002038588499109667 -6.283640815786618e-08 -4.43018420618901e-07 4.601522102876398e-06 4.943920304955849e-07 -5.04998282736875e-05 0.001231544842252056 -0.00029208929783214603 1.9338669937779937e-05 0.0006356225008443714 -1.539910552335185e-06 -2.2612674269892726e-09 -4.807557552874976e-07 3.778761560550015e-07 2.2420846577409167e-07 -5.664854583826048e-07 -2.4769470887814123e-07 -4.780171793175542e-07 -1.3214665603758335e-07 -2.426397512411904e-07 -4.72232452171912e-09</row>
        <row>0.00022758593795162797 -1.644896303752178e-05 -6.283640815786618e-08 0.00021442240599304748 -9.250503075191874e-08 -4.115134431408583e-07 1.253177258117266e-05 -0.00016313045061572035 -0.00012313997315102399 0.0013801251336000675 -2.8755373722029253e-05 0.0006536065338236562 -4.815639808241644e-05 1.1371380680323416e-07 4.526380259984285e-09 -5.185555541076864e-07 -5.4119863382778785e-08 -9.082944893863041e-08 -1.2258028145674906e-07 1.7934183242515782e-09 -3.137822881872961e-07 -1.48072319133374e-07 -4.4900400676381877e-07</row>
        <row>-2.4364130114293694e-05 1.3843551920693537e-06 -4.43018420618901e-07 -9.250503075191874e-08 1.8129731450623956 -0.2813428804795285 0.38537229910058596 8.742150009032276e-06 -5.691747901891308e-05 -0.00018052175169740918 3.3689808488231926e-06 6.875237985802745e-05 -2.2268784216770963e-05 0.15097849766198207 0.06976619212930606 -0.15455295815648182 -1.066400115857012 0.6816206553174827 0.21884702746760631 0.07098488613063487 0.5879648314828911 -0.6106692197064945 -0.09544932055893536</row>
        <row>4.313124534228585e-06 -1.0615070352091889e-07 4.601522102876398e-06 -4.115134431408583e-07 -0.2813428804795285 4.644828214934812 -0.08447364472522016 -7.47561696031473e-07 3.201627874241796e-05 2.6030391237716537e-05 2.6760231060092878e-06 -0.0004975947976301211 2.2786498649730284e-06 -0.037160806830546754 -0.10244548797861927 0.03918715032336596 0.17825189815299897 -0.12631954350905916 -0.05543555526168782 -0.11346529670899928 -0.09938786869259382 0.014795141115092766 0.021429526884680025</row>
        <row>-1.7527563587682565e-05 -5.622748761603006e-06 4.943920304955849e-07 1.253177258117266e-05 0.38537229910058596 -0.08447364472522016 2.5105982604803545 -1.0773069699271413e-06 -1.609213934738509e-05 -2.558771388511351e-05 -7.693882855343014e-07 3.826871076248126e-05 -0.000235121653630994 0.10143631436940244 0.021144181392630586 -0.16653818791929406 -0.2920193476931836 0.22673593017274912 0.13268540068039422 0.02158677937133747 0.09226844456017388 -0.2051574509613731 -0.1271516993577901</row>
        <row>-0.002971794323215734 0.000230872996107833 -5.04998282736875e-05 -0.00016313045061572035 8.742150009032276e-06 -7.47561696031473e-07 -1.0773069699271411e-06 0.15449345499216416 -0.031002866241760598 -0.09733419895372655 -0.0480303275254789 0.0670265385519499 -0.007578252104370652 -1.0550978029336099e-07 2.855797595107714e-06 -4.613784471416936e-05 -1.3191574934197398e-05 1.648274178710899e-05 3.105869310041295e-05 1.4721907819403712e-07 2.2352368886997245e-05 -2.7936465536754496e-05 1.4191068815255534e-06</row>
        <row>0.0015016322126020368 0.0002347612460117422 0.001231544842252056 -0.00012313997315102399 -5.691747901891308e-05 3.201627874241796e-05 -1.609213934738509e-05 -0.031002866241760598 0.3233970235783581 0.10590322866635929 -0.0012030435855958368 -0.08634814387489795 -0.012219952488401697 -1.0443618363931096e-05 -2.9711163992196247e-05 2.8018360310893347e-05 4.162721710314343e-05 -0.00012637971815353914 -5.903561297441777e-05 -6.1151737289954466e-06 -2.4476508460501158e-05 5.835505337003048e-05 7.714227370978815e-06</row>
        <row>0.003173159109516627 0.0006580691006169222 -0.00029208929783214603 0.0013801251336000675 -0.00018052175169740918 2.6030391237716537e-05 -2.558771388511351e-05 -0.09733419895372655 0.10590322866635929 0.6499374048851708 0.020032481265759145 -0.16245202241620463 -0.04819892915944187 -3.740535148752862e-05 -1.578522211662555e-05 2.192973749848531e-05 0.00013396417296141863 -0.00013621098187652765 -0.00021917092593524076 -7.447332644811701e-06 -8.896898093093055e-05 0.00014882204857922897 2.286717954976677e-05</row>
        <row>-0.002829834774320396 0.00018863159351060362 1.9338669937779937e-05 -2.8755373722029253e-05 3.3689808488231926e-06 2.6760231060092878e-06 -7.693882855343014e-07 -0.0480303275254789 -0.0012030435855958368 0.020032481265759145 0.13954927793461375 -0.03953307362195623 -0.014374787484288033 -1.7007656086968306e-06 -2.5644597291646323e-07 1.032921098443319e-05 -7.566339080680652e-06 5.540332911985849e-06 -2.8082261889437164e-06 -1.2429469650113913e-07 -3.1597935341828305e-05 5.427095451487787e-06 2.406100378088377e-06</row>
        <row>-0.0004664021688029834 -0.0006634676487071856 0.0006356225008443714 0.0006536065338236562 6.875237985802745e-05 -0.0004975947976301211 3.826871076248126e-05 0.0670265385519499 -0.08634814387489795 -0.16245202241620463 -0.03953307362195623 0.5799742587233888 -0.00346779141474101 1.564502600568865e-05 7.0089415432422476e-06 -7.714388950707535e-05 -5.225453703982799e-05 6.657622118618343e-05 0.00011617000555340159 -9.295116599325062e-08 4.1841564831600973e-05 -0.00022745576749193459 -5.86698974043154e-06</row>
        <row>-0.0034645434730623 -0.00022133311304096986 -1.539910552335185e-06 -4.815639808241644e-05 -2.2268784216770963e-05 2.2786498649730284e-06 -0.000235121653630994 -0.007578252104370652 -0.012219952488401697 -0.048198929159441864 -0.014374787484288033 -0.0034677914147410098 0.09213433498766668 -3.5716441743474294e-06 -1.800192116635297e-07 -1.5952517400237213e-05 1.6496978192914225e-05 9.896502807039512e-06 1.8414024279522586e-05 -1.0387647770321232e-06 -6.737203241315836e-06 -4.098254635885513e-06 -1.9155217257346227e-05</row>
        <row>-4.340112915777382e-06 -5.282387660713683e-07 -2.2612674269892734e-09 1.1371380680323416e-07 0.15097849766198207 -0.037160806830546754 0.10143631436940244 -1.0550978029336101e-07 -1.0443618363931096e-05 -3.740535148752862e-05 -1.7007656086968306e-06 1.564502600568865e-05 -3.5716441743474294e-06 0.12965910425888083 0.00920131020753376 -0.1502750887744515 -0.20227229050074488 0.17940840320225557 0.14453771568893 0.009096517253363051 0.1537761741740594 -0.17031191047143046 -0.02559352106733551</row>
        <row>-1.1360916675463136e-06 1.605715410992589e-08 -4.807557552874976e-07 4.526380259984282e-09 0.06976619212930606 -0.10244548797861927 0.021144181392630582 2.8557975951077143e-06 -2.9711163992196247e-05 -1.578522211662555e-05 -2.5644597291646323e-07 7.0089415432422476e-06 -1.8001921166352976e-07 0.00920131020753376 0.3029328709739339 0.26772692059236525 -0.044192503139133935 -0.24613906930239665 -0.2637073820356098 -0.025936376296795717 0.02463926463458597 0.0510320330161483 -0.005313419742863824</row>
        <row>5.35812788506862e-06 3.795052854184864e-07 3.778761560550014e-07 -5.185555541076864e-07 -0.15455295815648182 0.039187150323365956 -0.1665381879192941 -4.613784471416936e-05 2.801836031089335e-05 2.1929737498485306e-05 1.032921098443319e-05 -7.714388950707535e-05 -1.5952517400237213e-05 -0.1502750887744515 0.26772692059236525 7.734806929002445 0.6733964655789995 -4.884081218219413 -6.27304090394839 -0.06402304315912438 -3.369660321017087 4.16062005739336 -0.010615466593192548</row>
        <row>1.6767712524300995e-05 -2.3139644838049223e-07 2.2420846577409167e-07 -5.4119863382778785e-08 -1.066400115857012 0.17825189815299897 -0.2920193476931836 -1.3191574934197398e-05 4.162721710314343e-05 0.00013396417296141863 -7.566339080680652e-06 -5.225453703982799e-05 1.6496978192914225e-05 -0.20227229050074488 -0.044192503139133935 0.6733964655789995 0.9603396829919255 -0.7427785591135261 -0.6975819685979503 -0.044694770366551353 -0.6709761073973722 0.6981018636340858 0.07266014052291674</row>
        <row>-1.2918820734374118e-05 -1.953760953588622e-07 -5.664854583826048e-07 -9.082944893863033e-08 0.6816206553174827 -0.12631954350905913 0.22673593017274915 1.648274178710899e-05 -0.00012637971815353914 -0.00013621098187652765 5.5403329119858496e-06 6.657622118618343e-05 9.896502807039514e-06 0.17940840320225557 -0.24613906930239665 -4.884081218219413 -0.7427785591135261 4.170599193149047 4.224033784165385 0.08570069762385542 2.1811206152156273 -2.935166359461722 -0.029802965650091</row>
        <row>-7.188870221833309e-06 -8.033189895783132e-07 -2.4769470887814123e-07 -1.2258028145674898e-07 0.21884702746760631 -0.055435555261687815 0.13268540068039428 3.105869310041295e-05 -5.903561297441777e-05 -0.00021917092593524076 -2.8082261889437156e-06 0.00011617000555340159 1.8414024279522586e-05 0.14453771568893 -0.2637073820356097 -6.27304090394839 -0.6975819685979503 4.224033784165385 5.599158084132859 0.06782695287397651 2.7476302921637537 -3.496765761310622 -0.006580092043237108</row>
        <row>-1.0676974906163757e-06 3.142501030726763e-08 -4.780171793175541e-07 1.7934183242515782e-09 0.07098488613063487 -0.11346529670899928 0.02158677937133747 1.4721907819403712e-07 -6.1151737289954466e-06 -7.447332644811701e-06 -1.2429469650113913e-07 -9.295116599325062e-08 -1.0387647770321232e-06 0.009096517253363051 -0.025936376296795717 -0.06402304315912438 -0.044694770366551353 0.08570069762385542 0.06782695287397651 0.08514363599912081 0.02475013813698915 -0.054772448117810804 -0.005424814195812031</row>
        <row>-9.3198470162854e-06 -7.23985415521957e-08 -1.3214665603758335e-07 -3.137822881872961e-07 0.5879648314828911 -0.09938786869259382 0.0922684445601739 2.2352368886997245e-05 -2.4476508460501158e-05 -8.896898093093055e-05 -3.1597935341828305e-05 4.1841564831600973e-05 -6.737203241315836e-06 0.1537761741740594 0.024639264634585975 -3.369660321017087 -0.6709761073973722 2.1811206152156273 2.7476302921637537 0.02475013813698915 2.1615730334759844 -2.156365307862393 -0.02161229024596508</row>
        <row>1.1692589359150074e-05 3.9280973529763555e-07 -2.426397512411904e-07 -1.4807231913337404e-07 -0.6106692197064945 0.01479514111509276 -0.20515745096137314 -2.7936465536754493e-05 5.835505337003048e-05 0.00014882204857922897 5.427095451487787e-06 -0.00022745576749193459 -4.098254635885514e-06 -0.17031191047143046 0.051032033016148295 4.16062005739336 0.6981018636340858 -2.935166359461722 -3.496765761310622 -0.054772448117810804 -2.156365307862393 2.9345083726370174 0.02438111665526646</row>
        <row>2.3536972112779604e-06 9.780141731007446e-08 -4.72232452171912e-09 -4.4900400676381877e-07 -0.09544932055893536 0.021429526884680025 -0.1271516993577901 1.4191068815255534e-06 7.714227370978815e-06 2.286717954976677e-05 2.406100378088377e-06 -5.86698974043154e-06 -1.9155217257346227e-05 -0.02559352106733551 -0.005313419742863823 -0.010615466593192548 0.07266014052291674 -0.029802965650091 -0.006580092043237108 -0.005424814195812031 -0.02161229024596508 0.02438111665526646 0.060206304287650066</row>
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
        <physical-parameter name="mu" value="-4.998892913074224e-06" sigma="4.5922495654148475e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998734351433671e-06" sigma="3.958935411734923e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="0.0005367471909985837" sigma="6.731399125084166e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.00037462843695628637" sigma="1.077313185911533e-05" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-6.81297316122278e-07" sigma="7.319731048081966e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="4.194952447612144e-07" sigma="7.513914929234182e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="2.83111216125807e-07" sigma="7.492612315527385e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57042169835794" sigma="1.0773131859115332e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5713330739482299" sigma="6.731398862647341e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.504468905299224" noise-sigma="4.468628278898436" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.6543053395414251" bias-instability-data="0.6543053395414251" quantisation-floor="1.890902020584306e-172" adequacy-chi2="43.59395587823296" adequacy-dof="105" adequacy-p="0.9999999819922079" adequate="true">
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
        <row>0.013171166837978364 0.0007921627441402814 0.00026166958075515714 0.000392316627809281 2.2411986099139755e-05 -4.144237370588359e-05 3.296133840797696e-05 -0.004676978711849735 0.004010994032951069 0.004948408153105845 -0.004472947095073194 -0.0008808467040360569 -0.005061923326553877 -1.2012146177737959e-05 -4.083065611820479e-05 4.580151694644663e-05 3.200691566141218e-05 -5.91922061546783e-05 -2.2159090213606858e-05 3.786703473454345e-06 -2.6658525261219106e-06 6.0299760098122464e-05 -8.207988383617294e-06</row>
        <row>0.0007921627441402814 0.00034439019287117425 -5.2137942532210106e-06 -2.644702651447477e-05 1.1871755845720557e-05 4.934090512870497e-06 2.469854441573885e-06 -0.00019508392441930307 0.0008409729680359032 0.0012702747011602055 0.00010931506020657805 -0.0012178826686660886 -0.00012746500691163029 -1.3064041359761902e-06 -3.4927257402818043e-06 3.859131491095289e-06 2.239430232316968e-06 -4.9087759433886e-06 -2.2467639800454734e-06 4.179108862336158e-07 -1.3155470498015365e-07 5.10247357313315e-06 -6.071527999114769e-07</row>
        <row>0.00026166958075515714 -5.2137942532210106e-06 0.0003172945597399429 -6.785177442118924e-08 5.0954917935436714e-06 6.727163972440633e-06 1.5174559761450403e-06 -0.00010653570073824027 0.001803969952915601 -0.0005084695052655234 -5.6534702355071575e-05 0.0009060578037183399 9.30438758110954e-05 -9.076881484120378e-09 -6.763993292891906e-07 1.968502930476924e-08 2.349780763090899e-07 -5.836878799470501e-08 1.1689197011492543e-07 -4.102831205403629e-07 7.65290936507572e-08 -4.2651367475381185e-07 -1.8278630806623694e-08</row>
        <row>0.000392316627809281 -2.6447026514474765e-05 -6.785177442118924e-08 0.0003705923996479499 1.9392159881288574e-06 4.4952662893353424e-08 2.0357883988594984e-06 -0.00013517733629787727 -0.00032256729998880013 0.0017834589724855334 -7.804158120760322e-05 0.0010384162162747962 -1.6647929631781113e-06 -3.3905591928654763e-07 -1.383968412886793e-06 9.376706409651044e-07 1.1831353751911788e-06 -1.8303532211176462e-06 -5.532835547443964e-07 1.469605441052864e-07 -6.249919489934451e-07 1.9780035089620333e-06 -8.475275536795016e-07</row>
        <row>2.2411986099139755e-05 1.1871755845720557e-05 5.0954917935436714e-06 1.9392159881288574e-06 1.9535506435028338 0.7563630213417519 0.34935522966563476 4.690427291991732e-05 0.00018051295580576778 1.603169157128545e-05 0.0001039240588221546 -7.4647757653091e-07 4.607397166464198e-05 -0.23814677007721616 -0.5001183201233169 0.6080491461131676 0.3181728505851238 -0.7677845357343673 -0.37304534312869475 0.06351878731339865 -0.013334394019991456 0.795401622334466 -0.08510036078360139</row>
        <row>-4.144237370588359e-05 4.934090512870497e-06 6.727163972440633e-06 4.4952662893353424e-08 0.7563630213417519 1.4831793207372703 -0.14074598754521844 8.493334667031799e-05 0.00015202912129696296 -7.509055145737146e-06 4.7852985024076434e-05 2.808634909877489e-06 -2.0247396178461532e-05 0.06311903348476802 0.054496605608756854 -0.1902790107046014 -0.11181803270927239 0.24746432473057967 0.10857522601466241 -0.12573594505182908 0.01336725899558322 -0.36216064327578074 0.035504113534572224</row>
        <row>3.296133840797696e-05 2.469854441573885e-06 1.5174559761450403e-06 2.0357883988594984e-06 0.34935522966563476 -0.14074598754521844 2.930052043031898 -1.6779868292620333e-05 1.7055508951180915e-05 0.0001591496124516516 2.683291076702058e-05 0.00015696172156678758 3.5633738491787066e-05 -0.08682720931615635 -0.36032863436307383 0.28433389094557937 0.309464456442293 -0.5317713057530526 -0.18140521793788184 0.03542401039443188 -0.16834543309360248 0.5486889800818802 -0.21521245493324587</row>
        <row>-0.004676978711849735 -0.00019508392441930307 -0.00010653570073824027 -0.0001351773362978773 4.690427291991732e-05 8.493334667031799e-05 -1.6779868292620333e-05 0.06583332469564657 -0.03935009797583238 -0.04842612685848994 -0.011931196390620997 0.037713488362941 -0.006827617385494603 1.2724368384964029e-05 3.2030258537398626e-05 -2.527898687383932e-05 -1.8532598693901978e-05 2.596239197000833e-05 1.121667338124334e-05 -5.96617866353266e-06 3.0086130595392753e-06 -2.9525638662120415e-05 4.213895945323376e-06</row>
        <row>0.004010994032951069 0.0008409729680359032 0.001803969952915601 -0.00032256729998880013 0.00018051295580576778 0.00015202912129696296 1.7055508951180915e-05 -0.03935009797583238 0.42553952834337827 0.1263824220639509 -0.03136584569734274 -0.09528027183381604 -0.029877971857926754 -8.741723119968914e-06 -2.560184984349492e-05 1.9224451180611614e-05 4.7679138334319994e-05 -2.20870352871988e-05 -5.856069660170387e-07 -8.795931980687995e-07 -3.4954324528763187e-06 2.638367690520473e-05 -3.7056471317680887e-06</row>
        <row>0.004948408153105845 0.0012702747011602055 -0.0005084695052655234 0.0017834589724855334 1.603169157128545e-05 -7.509055145737146e-06 0.0001591496124516516 -0.04842612685848994 0.1263824220639509 0.6496972671006647 0.006797447377680351 -0.21957957074314288 -0.08941185191064673 -7.260691908890366e-06 -1.0459190107201629e-05 3.865104223036291e-05 1.1110824430821346e-05 3.673360977803079e-05 -1.9156375863280984e-05 3.774072787623449e-06 -2.2954160966934224e-05 2.0480695761570235e-05 -4.015669285449562e-06</row>
        <row>-0.004472947095073194 0.00010931506020657805 -5.6534702355071575e-05 -7.804158120760322e-05 0.0001039240588221546 4.7852985024076434e-05 2.683291076702058e-05 -0.011931196390620997 -0.03136584569734274 0.006797447377680351 0.11461399408490298 -0.018930055868651978 -0.01992955786799569 -1.1248851644790649e-05 -3.7357818404696986e-05 2.6080429643062695e-05 2.4453626895987816e-05 -3.806599245553904e-05 -8.309400529080845e-06 1.8875672130456616e-05 -3.6845778055179277e-06 4.022237634811437e-05 -6.546326704770791e-06</row>
        <row>-0.0008808467040360569 -0.0012178826686660886 0.0009060578037183399 0.0010384162162747962 -7.4647757653091e-07 2.808634909877489e-06 0.00015696172156678758 0.037713488362941 -0.09528027183381604 -0.21957957074314288 -0.018930055868651978 0.6519999527099214 -8.750115895187171e-05 2.230562646258234e-06 -4.4804426582095855e-06 8.375193999791365e-06 2.963600399990576e-07 -1.943622058495317e-05 -5.189681815906548e-07 -4.906137275722987e-06 4.889060169262895e-05 2.9577287646332734e-06 -2.6022351322706357e-06</row>
        <row>-0.005061923326553877 -0.00012746500691163029 9.30438758110954e-05 -1.6647929631781113e-06 4.607397166464198e-05 -2.0247396178461532e-05 3.5633738491787066e-05 -0.006827617385494602 -0.029877971857926754 -0.08941185191064673 -0.01992955786799569 -8.75011589518716e-05 0.16226989356841487 -1.3435403936170385e-05 -4.193351539779279e-05 5.1841359624138574e-05 3.3186598055591246e-05 -6.987153304649274e-05 -2.704949348769748e-05 1.3858860048300872e-06 -6.080163747847532e-06 7.341534067762461e-05 -9.268836010245856e-06</row>
        <row>-1.2012146177737959e-05 -1.3064041359761902e-06 -9.076881484120378e-09 -3.3905591928654763e-07 -0.23814677007721616 0.06311903348476802 -0.08682720931615635 1.2724368384964029e-05 -8.741723119968914e-06 -7.260691908890366e-06 -1.1248851644790649e-05 2.230562646258234e-06 -1.3435403936170385e-05 0.0746210135607152 0.12460226059077101 -0.1812909703407515 -0.09377081627104412 0.20633535526971067 0.10834945846017853 -0.01594997412438699 0.017931218924458304 -0.21326762431756163 0.021130630613014484</row>
        <row>-4.083065611820479e-05 -3.4927257402818043e-06 -6.763993292891906e-07 -1.383968412886793e-06 -0.5001183201233169 0.054496605608756854 -0.36032863436307383 3.2030258537398626e-05 -2.560184984349492e-05 -1.0459190107201629e-05 -3.7357818404696986e-05 -4.4804426582095855e-06 -4.193351539779279e-05 0.12460226059077101 0.8391055394544273 -0.35569181801773025 -0.4691989572194932 0.3938987466595772 0.08810014008625239 -0.052824008230460434 0.14154476661091858 -0.7035800957013237 0.08990301832923574</row>
        <row>4.580151694644663e-05 3.859131491095289e-06 1.9685029304769214e-08 9.376706409651044e-07 0.6080491461131676 -0.1902790107046014 0.2843338909455793 -2.5278986873839315e-05 1.9224451180611617e-05 3.8651042230362903e-05 2.6080429643062695e-05 8.37519399979137e-06 5.1841359624138574e-05 -0.1812909703407515 -0.3556918180177303 7.943839805343957 0.9728648798213436 -5.178744523179498 -6.367035115589924 0.006575502841222836 -3.2274115592406156 4.899876743050547 -0.17750714598773756</row>
        <row>3.200691566141218e-05 2.239430232316968e-06 2.349780763090899e-07 1.1831353751911788e-06 0.3181728505851238 -0.11181803270927239 0.309464456442293 -1.8532598693901978e-05 4.7679138334319994e-05 1.1110824430821346e-05 2.4453626895987816e-05 2.963600399990579e-07 3.3186598055591246e-05 -0.09377081627104412 -0.4691989572194932 0.9728648798213436 0.6508587568298104 -0.753644366394049 -0.7276632260238349 0.02761477850318204 -0.3739834636878221 0.8680032967421023 -0.07782150745469654</row>
        <row>-5.91922061546783e-05 -4.9087759433886e-06 -5.836878799470499e-08 -1.8303532211176462e-06 -0.7677845357343673 0.24746432473057967 -0.5317713057530526 2.596239197000833e-05 -2.20870352871988e-05 3.67336097780308e-05 -3.806599245553904e-05 -1.943622058495317e-05 -6.987153304649274e-05 0.20633535526971067 0.3938987466595772 -5.178744523179498 -0.753644366394049 4.55586964302239 4.16548369740257 -0.020907819708031048 1.6958665804664206 -3.4936753617586542 0.18722869504841633</row>
        <row>-2.2159090213606858e-05 -2.2467639800454734e-06 1.1689197011492545e-07 -5.532835547443963e-07 -0.37304534312869475 0.10857522601466241 -0.1814052179378818 1.121667338124334e-05 -5.856069660170415e-07 -1.9156375863280987e-05 -8.309400529080845e-06 -5.189681815906591e-07 -2.704949348769748e-05 0.10834945846017853 0.08810014008625239 -6.367035115589924 -0.7276632260238349 4.16548369740257 5.6189880807487205 0.013650085489880419 2.6685052176482755 -3.885347568258651 0.09943341168969229</row>
        <row>3.786703473454345e-06 4.179108862336158e-07 -4.102831205403629e-07 1.469605441052864e-07 0.06351878731339865 -0.12573594505182908 0.03542401039443188 -5.96617866353266e-06 -8.795931980687995e-07 3.774072787623449e-06 1.8875672130456616e-05 -4.906137275722987e-06 1.3858860048300872e-06 -0.01594997412438699 -0.052824008230460434 0.006575502841222835 0.02761477850318204 -0.020907819708031048 0.013650085489880419 0.07408743497135349 -0.003388386858375658 0.051404169470880764 -0.008916120477712878</row>
        <row>-2.6658525261219106e-06 -1.3155470498015363e-07 7.652909365075722e-08 -6.249919489934451e-07 -0.01333439401999146 0.013367258995583223 -0.16834543309360248 3.008613059539275e-06 -3.4954324528763195e-06 -2.2954160966934224e-05 -3.6845778055179277e-06 4.889060169262894e-05 -6.080163747847532e-06 0.017931218924458304 0.14154476661091858 -3.2274115592406156 -0.3739834636878221 1.6958665804664206 2.6685052176482755 -0.0033883868583756576 2.048630118839623 -2.0567619910412196 0.04490832463006467</row>
        <row>6.0299760098122464e-05 5.10247357313315e-06 -4.265136747538119e-07 1.978003508962033e-06 0.795401622334466 -0.36216064327578074 0.5486889800818802 -2.9525638662120415e-05 2.638367690520473e-05 2.0480695761570235e-05 4.022237634811437e-05 2.957728764633276e-06 7.341534067762461e-05 -0.21326762431756163 -0.7035800957013237 4.899876743050547 0.8680032967421023 -3.4936753617586542 -3.885347568258651 0.051404169470880764 -2.0567619910412196 3.899406098181774 -0.19177145517290964</row>
        <row>-8.207988383617294e-06 -6.071527999114769e-07 -1.8278630806623694e-08 -8.475275536795016e-07 -0.08510036078360139 0.035504113534572224 -0.21521245493324587 4.213895945323376e-06 -3.7056471317680887e-06 -4.015669285449562e-06 -6.546326704770791e-06 -2.6022351322706357e-06 -9.268836010245856e-06 0.021130630613014484 0.08990301832923574 -0.17750714598773756 -0.07782150745469654 0.18722869504841633 0.09943341168969229 -0.008916120477712878 0.04490832463006467 -0.19177145517290964 0.11143352852444299</row>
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
        <physical-parameter name="mu" value="3.6656530377541872e-06" sigma="5.739290675231266e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.000876119253568e-06" sigma="3.9340043924305875e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="0.00038740546194106353" sigma="4.905409448264028e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.00019641425358462534" sigma="8.560282342585495e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="4.928876219795113e-07" sigma="9.024172019550018e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="2.9691947600268996e-07" sigma="9.148615861308419e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-3.833407299912732e-07" sigma="9.645044688675234e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="3.141870317718883" sigma="1.210109775617437e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7857855881337259" sigma="4.905756394227196e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.497042728513304" noise-sigma="4.497274427468846" condition-number="13.997208811617483" rank="23" n-samples="56280" dof="56257" bias-instability="0.616453878323241" bias-instability-data="0.616453878323241" quantisation-floor="1.188193138321491e-174" adequacy-chi2="37.0448732136469" adequacy-dof="105" adequacy-p="0.9999999999159319" adequate="true">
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
        <row>0.012257823993944265 0.0008281077069640679 0.0002334811242317526 0.00033466885149570206 -1.626117798945173e-05 2.751341894346115e-06 -1.4616073463625467e-05 -0.003967354769163005 0.00197245064609664 0.00413758818614668 -0.003793514365975445 -0.0005198002480928675 -0.004543997421361812 -2.7529247240466574e-06 -7.825032735154966e-07 3.7605404285590895e-06 1.126578492924363e-05 -8.775430015341713e-06 -4.845897477599839e-06 -6.694088115371108e-07 -6.158406758553822e-06 8.006577779678337e-06 1.580461960899904e-06</row>
        <row>0.0008281077069640679 0.00034797553661440345 -1.349856155427511e-06 -2.363494223648363e-05 6.92935376577864e-07 2.9253820256945983e-08 -5.8808035959908135e-06 0.00025282965644122114 0.0003360304593291473 0.0008791929067077832 0.00020718528951833688 -0.0008655793603114337 -0.0002598476944556257 -6.760684601995812e-07 -2.7106747578505022e-08 4.3028311323566064e-07 2.7715925403647787e-07 -5.551157493614029e-07 -9.563628963857777e-07 -3.073243201199991e-09 -3.8111243635531936e-07 7.094173949700366e-07 1.6488612784182988e-07</row>
        <row>0.0002334811242317526 -1.349856155427511e-06 0.0002922914676902926 -6.459527679305501e-07 -1.2022417260714786e-06 3.4737870882408765e-06 2.4599066353790485e-07 -6.470824375838727e-05 0.0016156283805976608 -0.00038261154852868974 1.7863780324939262e-05 0.000828508528049033 1.0339342646141848e-05 -1.398151633340745e-07 -5.671986839511889e-07 3.90289401730332e-07 7.394671906089744e-07 -8.422332134958805e-07 -3.5665108361912917e-07 -5.286614434918915e-07 -4.3128233483028057e-07 2.9437548505338986e-08 6.299203446212117e-08</row>
        <row>0.00033466885149570206 -2.3634942236483624e-05 -6.459527679305501e-07 0.00031461657693981746 -2.8598652183879435e-07 3.1715572907388034e-06 1.2643023974495416e-05 -0.00020204807467470807 -0.00018499453074353992 0.0017912551345240506 -4.352206873704594e-05 0.0008760021980542014 -5.370035370065003e-05 9.959484281641989e-08 8.132432942115335e-09 -6.196677844380522e-07 5.98376214580775e-08 -1.2358476397916468e-07 -5.018420419393365e-08 -1.489163152020076e-09 -4.3435423981259883e-07 -9.007925732536942e-08 -4.543328311455932e-07</row>
        <row>-1.626117798945173e-05 6.92935376577864e-07 -1.2022417260714786e-06 -2.8598652183879435e-07 1.853932536636453 -0.2845388224519053 0.37723999781870726 6.068287090141162e-06 -3.654127265446776e-05 -0.00013231500111233764 8.289873555402586e-06 4.427102026790408e-05 -1.2661610242913276e-05 0.140562279915164 0.07040767820670962 -0.15257594954496473 -1.0769826770265474 0.6822570222613239 0.2083681618018037 0.0717691107375565 0.5896356392298354 -0.6105207326032376 -0.0930650190985285</row>
        <row>2.751341894346115e-06 2.925382025694599e-08 3.4737870882408765e-06 3.1715572907388034e-06 -0.2845388224519053 4.6870076516971215 -0.08541825666637817 -1.351446215572644e-07 2.349920652023591e-05 1.844668576808835e-05 -5.366945822326494e-07 -0.0003530861588599529 3.360764297635869e-06 -0.03661094701245553 -0.11260521937920827 0.03959667078239866 0.17943946534774213 -0.12675491084457033 -0.05491265638404734 -0.12365718849984841 -0.09930054097172304 0.005915110811817247 0.02172275695839513</row>
        <row>-1.4616073463625467e-05 -5.8808035959908135e-06 2.4599066353790485e-07 1.2643023974495416e-05 0.37723999781870726 -0.08541825666637817 2.5587870121416825 -4.132767286268299e-06 -1.155999377587997e-05 -1.41221366394041e-05 -3.9317564028518155e-06 2.9254960263859837e-05 -0.00017073177869994448 0.10361603219182616 0.0213860360531238 -0.17841879286245543 -0.2897460177662749 0.22687124911730017 0.13487589702834332 0.02188455148672299 0.08022285789010807 -0.20498832050956256 -0.13848627003858052</row>
        <row>-0.003967354769163005 0.0002528296564412211 -6.470824375838727e-05 -0.00020204807467470807 6.068287090141162e-06 -1.351446215572644e-07 -4.132767286268299e-06 0.15637924265281528 -0.031372599811404084 -0.0984348045371175 -0.04807599459364194 0.06754252640711167 -0.007404163838784998 -1.3953386306401407e-06 2.6363715415238304e-06 -3.748975323970348e-05 -1.0753533326735632e-05 1.2743504375887798e-05 2.5084067497689345e-05 4.0559299939029486e-08 1.8763501280708233e-05 -2.2961119829917272e-05 1.3305204546220562e-06</row>
        <row>0.00197245064609664 0.0003360304593291473 0.0016156283805976608 -0.00018499453074353992 -3.654127265446776e-05 2.349920652023591e-05 -1.155999377587997e-05 -0.031372599811404084 0.33037555293648585 0.10712290158413507 -0.0012168816319372533 -0.08720197554889293 -0.01247515681946532 -6.813239821818214e-06 -3.025807875589814e-05 2.374118459089885e-05 2.7594312676064806e-05 -9.277439431462552e-05 -4.704118178453851e-05 -5.68294190373262e-06 -1.7408808764446127e-05 4.338845150653932e-05 5.408273170357206e-06</row>
        <row>0.00413758818614668 0.0008791929067077832 -0.00038261154852868974 0.0017912551345240506 -0.00013231500111233764 1.844668576808835e-05 -1.41221366394041e-05 -0.0984348045371175 0.10712290158413507 0.6610311286059921 0.02016452409135384 -0.16415377287209285 -0.049291856678172194 -2.7823992954141644e-05 -1.368630952103217e-05 1.3691037360482946e-05 0.0001005085525356229 -0.0001079595583297996 -0.00017000757208033242 -5.227326844523049e-06 -7.25725422468583e-05 0.0001202904983848053 1.5598317786048102e-05</row>
        <row>-0.003793514365975445 0.00020718528951833688 1.7863780324939262e-05 -4.352206873704594e-05 8.289873555402586e-06 -5.366945822326494e-07 -3.9317564028518155e-06 -0.04807599459364194 -0.0012168816319372533 0.02016452409135384 0.14129699466148565 -0.03996802176086785 -0.014284354668204585 -8.684260945967131e-07 2.955474642794633e-08 6.941354834359715e-06 -1.1044011880184409e-05 7.897815501044127e-06 -6.423186812129774e-07 -1.4017617628277652e-07 -2.2717345230230097e-05 1.20716706324228e-06 1.409076942672393e-06</row>
        <row>-0.0005198002480928675 -0.0008655793603114337 0.000828508528049033 0.0008760021980542014 4.427102026790408e-05 -0.0003530861588599529 2.9254960263859837e-05 0.06754252640711167 -0.08720197554889293 -0.16415377287209285 -0.03996802176086784 0.5890952517123168 -0.0035111426641475183 1.1367803800952347e-05 6.37186946678475e-06 -7.028351134600272e-05 -3.5799783931236685e-05 4.763841287807583e-05 0.00010042662361536505 -7.824713135409416e-07 2.9719488639668666e-05 -0.0001807915910426516 -4.589422198161071e-06</row>
        <row>-0.004543997421361812 -0.0002598476944556257 1.0339342646141848e-05 -5.370035370065003e-05 -1.2661610242913276e-05 3.360764297635869e-06 -0.00017073177869994448 -0.007404163838784998 -0.012475156819465318 -0.049291856678172194 -0.014284354668204585 -0.0035111426641475183 0.09415893633272814 -1.990843533734794e-06 2.2049071703448884e-07 -1.1975425805447337e-05 1.0088143642024626e-05 1.0442802712073112e-05 1.3450275229164585e-05 -6.459085679737434e-07 -3.8164539354465576e-06 -6.18337561092896e-06 -1.4404677774312651e-05</row>
        <row>-2.7529247240466574e-06 -6.760684601995812e-07 -1.3981516333407453e-07 9.959484281641989e-08 0.140562279915164 -0.03661094701245553 0.10361603219182616 -1.3953386306401407e-06 -6.813239821818214e-06 -2.7823992954141644e-05 -8.684260945967131e-07 1.1367803800952347e-05 -1.990843533734794e-06 0.13278967177913453 0.00904161392204621 -0.1518007316683117 -0.20047554729720746 0.18020017005604527 0.14769304605148897 0.008962624513484195 0.15379077120834614 -0.1712377422550563 -0.026128135487056045</row>
        <row>-7.825032735154966e-07 -2.7106747578505025e-08 -5.671986839511889e-07 8.132432942115335e-09 0.07040767820670962 -0.11260521937920827 0.0213860360531238 2.6363715415238304e-06 -3.025807875589814e-05 -1.3686309521032171e-05 2.9554746427946324e-08 6.37186946678475e-06 2.2049071703448882e-07 0.00904161392204621 0.3093901900140724 0.27162303704865287 -0.044387728017294084 -0.2500744722156561 -0.2678445426189676 -0.023893240104909466 0.024562631593973944 0.05392725583600146 -0.005375014922673492</row>
        <row>3.7605404285590895e-06 4.302831132356607e-07 3.9028940173033196e-07 -6.196677844380522e-07 -0.1525759495449647 0.03959667078239865 -0.17841879286245546 -3.748975323970348e-05 2.374118459089885e-05 1.3691037360482942e-05 6.941354834359714e-06 -7.028351134600272e-05 -1.1975425805447337e-05 -0.1518007316683117 0.27162303704865287 7.833321109205681 0.6811432664744287 -4.943881087350585 -6.352747641036311 -0.06456693586836373 -3.407643547929786 4.210711472458816 -0.008673758907826935</row>
        <row>1.126578492924363e-05 2.7715925403647787e-07 7.394671906089744e-07 5.98376214580775e-08 -1.0769826770265474 0.17943946534774213 -0.2897460177662749 -1.0753533326735632e-05 2.7594312676064806e-05 0.0001005085525356229 -1.1044011880184409e-05 -3.5799783931236685e-05 1.0088143642024626e-05 -0.20047554729720746 -0.044387728017294084 0.6811432664744287 0.967904920371916 -0.7478791885795639 -0.7028911451280027 -0.04498768188873577 -0.6757192102223781 0.7029091941886616 0.07210146355527632</row>
        <row>-8.775430015341713e-06 -5.551157493614027e-07 -8.422332134958804e-07 -1.235847639791646e-07 0.6822570222613239 -0.12675491084457033 0.22687124911730017 1.2743504375887798e-05 -9.277439431462552e-05 -0.00010795955832979959 7.897815501044127e-06 4.763841287807583e-05 1.0442802712073114e-05 0.18020017005604527 -0.25007447221565604 -4.943881087350585 -0.7478791885795639 4.219400649424755 4.275693907315185 0.08625552348304352 2.204940979182511 -2.968192125780381 -0.02935025962685353</row>
        <row>-4.845897477599839e-06 -9.563628963857777e-07 -3.566510836191291e-07 -5.018420419393356e-08 0.2083681618018037 -0.054912656384047326 0.13487589702834335 2.5084067497689345e-05 -4.704118178453851e-05 -0.00017000757208033242 -6.423186812129766e-07 0.00010042662361536505 1.3450275229164587e-05 0.14769304605148897 -0.2678445426189676 -6.352747641036311 -0.7028911451280027 4.275693907315185 5.672701153291361 0.06814425589304839 2.780198638979935 -3.5389441819785725 -0.006630884174261744</row>
        <row>-6.694088115371108e-07 -3.0732432011999928e-09 -5.286614434918915e-07 -1.489163152020076e-09 0.0717691107375565 -0.12365718849984841 0.02188455148672299 4.055929993902948e-08 -5.68294190373262e-06 -5.227326844523049e-06 -1.4017617628277652e-07 -7.824713135409416e-07 -6.459085679737434e-07 0.008962624513484195 -0.023893240104909466 -0.06456693586836373 -0.04498768188873577 0.08625552348304352 0.06814425589304839 0.08808279257305367 0.024731199968633447 -0.052829450062532264 -0.005497730212008605</row>
        <row>-6.158406758553822e-06 -3.8111243635531936e-07 -4.3128233483028057e-07 -4.3435423981259883e-07 0.5896356392298354 -0.09930054097172304 0.08022285789010808 1.8763501280708233e-05 -1.7408808764446127e-05 -7.25725422468583e-05 -2.2717345230230097e-05 2.9719488639668663e-05 -3.8164539354465576e-06 0.15379077120834614 0.024562631593973948 -3.407643547929786 -0.6757192102223781 2.204940979182511 2.780198638979935 0.024731199968633447 2.1877922036521262 -2.180193965977716 -0.01865900652855135</row>
        <row>8.006577779678337e-06 7.094173949700366e-07 2.943754850533896e-08 -9.007925732536947e-08 -0.6105207326032376 0.00591511081181724 -0.2049883205095626 -2.2961119829917272e-05 4.338845150653932e-05 0.0001202904983848053 1.2071670632422795e-06 -0.0001807915910426516 -6.18337561092896e-06 -0.1712377422550563 0.053927255836001456 4.210711472458816 0.7029091941886616 -2.968192125780381 -3.5389441819785725 -0.052829450062532264 -2.180193965977716 2.9699154683454956 0.02385549311623945</row>
        <row>1.580461960899904e-06 1.6488612784182988e-07 6.299203446212117e-08 -4.543328311455931e-07 -0.0930650190985285 0.02172275695839513 -0.13848627003858052 1.3305204546220562e-06 5.408273170357206e-06 1.5598317786048102e-05 1.4090769426723932e-06 -4.589422198161071e-06 -1.4404677774312651e-05 -0.026128135487056045 -0.005375014922673492 -0.008673758907826935 0.07210146355527632 -0.02935025962685353 -0.006630884174261744 -0.005497730212008605 -0.01865900652855135 0.02385549311623945 0.06357407546448557</row>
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
        <physical-parameter name="mu" value="-7.356965142023234e-06" sigma="5.533967203747978e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998387067297351e-06" sigma="3.996680205052703e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-0.00023959886244575958" sigma="6.805432500166813e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.0004949726270973064" sigma="1.0821159193046437e-05" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-3.565816965197758e-07" sigma="8.865856118401559e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.827054295852444e-07" sigma="8.962086605046816e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="4.7417008381837623e-07" sigma="8.924376803742974e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.5703013541677993" sigma="1.0821159193046437e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5705567279618013" sigma="6.805431542715848e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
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
          <canonical-parameter name="mu" value="5.315074494432622e-06" sigma-noise="5.812949309422499e-07" sigma-stand="1.7638258006852383e-10" sigma-total="5.812949577021718e-07" unit="rad/s" sigma-model="0.0">
            <stand-contributions>4.154255144899879e-28 2.5950467361187007e-28 5.315074494432622e-11 1.0329142250470751e-27 7.033584316001257e-11 1.197831545384978e-10 9.467010036113566e-11 5.315074494432621e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.999482181712049e-06" sigma-noise="4.356697491159987e-12" sigma-stand="5.343163570533093e-11" sigma-total="5.360895920624345e-11" unit="rad/s per reading unit" sigma-model="0.0">
            <stand-contributions>2.0908944599839546e-34 4.479791190813538e-33 4.999482181712049e-11 2.5063906630003895e-33 0.0 1.8178628779357917e-11 1.091964340079977e-14 4.9994821817120485e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="3.905741699720086e-07" sigma-noise="1.0257554934500018e-07" sigma-stand="7.723205291479389e-11" sigma-total="1.0257557842010234e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>7.958298082465493e-13 8.421833149199675e-12 6.531871753449629e-11 2.0267882561053652e-11 1.0748667052750277e-11 3.04623607710004e-11 1.1390910373623284e-11 6.531871753449628e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-5.580172214488181e-07" sigma-noise="1.0257554933501671e-07" sigma-stand="4.867516233750795e-11" sigma-total="1.0257556088392535e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.1370100034411172e-12 6.112132501196179e-28 5.580172214488163e-12 1.8499322060414408e-27 1.3165694459175476e-11 3.618677711290755e-11 2.921832615432367e-11 5.580172214488163e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="2.9180891115494566e-07" sigma-noise="1.0257554936409311e-07" sigma-stand="5.162388283829958e-11" sigma-total="1.025755623546407e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>5.94586758836915e-13 1.4736998018722836e-27 2.9180891115494718e-12 3.975909704876325e-27 1.3163057868291927e-11 3.76367476474803e-11 3.265395050313222e-11 2.9180891115494715e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00042498665286494486" sigma-noise="1.2327461329392608e-06" sigma-stand="1.0287440941699565e-05" sigma-total="1.036103779344681e-05" unit="rad" sigma-model="0.0">
            <stand-contributions>1.4448541119493837e-28 8.926186784257319e-32 6.13054961476459e-22 1.5707674850376845e-30 0.0 7.2764339801186e-06 7.2722039067900065e-06 6.133260120195802e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7851074997769949" sigma-noise="8.714297466838971e-07" sigma-stand="3.6382173595057165e-06" sigma-total="3.741124878751618e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>9.668878535102676e-29 1.463435417147908e-28 1.2767324174413686e-21 8.022750139431963e-28 0.0 3.6382167031289526e-06 2.1854249571588623e-09 1.2767324174413684e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>1.031666666666667 -0.12336622256160977 0.03347548647620672 0.11793106786767467 -108.3049387740348 -75.40960147372867 200170.85101132642</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-5.153929441956819e-06" sigma-noise="6.063327997914532e-07" sigma-stand="1.8089569434729418e-10" sigma-total="6.063328267760164e-07" unit="rad/s" sigma-model="0.0">
            <stand-contributions>2.6520448661914927e-28 2.596183138832004e-27 5.15392944195682e-11 1.0913296339986389e-26 7.033584316001257e-11 1.0682761891908878e-10 1.1696631728184884e-10 5.153929441956819e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.995731284610809e-06" sigma-noise="4.729192736605518e-12" sigma-stand="5.020648947396907e-11" sigma-total="5.0428730394882335e-11" unit="rad/s per reading unit" sigma-model="0.0">
            <stand-contributions>2.701998259511078e-34 2.2549330817277125e-33 4.99573128461081e-11 3.6738731722095907e-33 0.0 2.779908534761285e-14 1.935558483405872e-14 4.99573128461081e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.894222546880216e-07" sigma-noise="1.0699374223515878e-07" sigma-stand="6.395977746040298e-11" sigma-total="1.0699376135241125e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.2010005678517729e-12 8.421833149199674e-12 5.551875328789598e-11 2.0267882561053652e-11 1.4173102360445165e-14 1.6163745490990455e-11 1.527331783980295e-11 5.551875328789598e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="5.539772538277272e-07" sigma-noise="1.0699374223474313e-07" sigma-stand="5.3189161309991285e-11" sigma-total="1.0699375545554767e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.1287782080373264e-12 2.137801178426845e-28 5.539772538277266e-12 7.50019759597369e-28 1.5200910166310887e-11 3.503498510462627e-11 3.6582768059266457e-11 5.539772538277264e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="3.1715803983118115e-07" sigma-noise="1.0699374223388336e-07" sigma-stand="5.298455557041507e-11" sigma-total="1.0699375535316911e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>6.462378759987865e-13 4.947121121179573e-28 3.171580398311801e-12 4.603587266267739e-28 1.5200907067874628e-11 3.5035745659403e-11 3.658162031075584e-11 3.1715803983118006e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5704196006256002" sigma-noise="9.466468789876296e-07" sigma-stand="7.27220525150866e-06" sigma-total="7.333560494982444e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>1.1195510652277705e-29 2.8903848792515383e-31 3.1079510714994216e-26 4.729558132496767e-31 0.0 3.9347726335287814e-09 7.272204187014723e-06 2.3997103240638188e-26</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5713373891922071" sigma-noise="9.466467404228976e-07" sigma-stand="7.2722025741334405e-06" sigma-total="7.3335578221206066e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>1.1947226882819043e-28 6.126710836953512e-32 6.12468296118223e-22 6.492226684941143e-31 0.0 7.272202574133138e-06 2.096305737233557e-12 6.119261950319802e-23</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.5639583333333337 -0.02258178180243864 -0.12436093430439285 -0.12275026613279962 141292.201980034 141401.85177807717 -39.11232726483328</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="2.8212742282644218e-06" sigma-noise="5.990303444736217e-07" sigma-stand="1.7096743626489888e-10" sigma-total="5.990303688712703e-07" unit="rad/s" sigma-model="0.0">
            <stand-contributions>8.151028954574699e-28 1.1102792097094954e-27 2.8212742282644214e-11 3.831678377525317e-27 7.033584316001257e-11 1.1796295115746166e-10 9.779344133839816e-11 2.8212742282644212e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.002628849526862e-06" sigma-noise="4.6226337365330596e-12" sigma-stand="5.3465263728827335e-11" sigma-total="5.366472927589585e-11" unit="rad/s per reading unit" sigma-model="0.0">
            <stand-contributions>5.966165173670137e-34 3.562428459742557e-35 5.002628849526862e-11 1.816053689528954e-33 0.0 1.819006703836238e-11 7.121444991803687e-15 5.002628849526861e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="5.198135495213655e-07" sigma-noise="1.0570514793643625e-07" sigma-stand="7.82838615937359e-11" sigma-total="1.0570517692443856e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.0591666045637227e-12 8.421833149199672e-12 6.661111132998983e-11 2.0267882561053646e-11 1.074866507671857e-11 3.029792780051775e-11 1.1428824565546357e-11 6.6611111329989814e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.7998340453408425e-07" sigma-noise="1.0570514796261541e-07" sigma-stand="5.3188665117111156e-11" sigma-total="1.0570516134433793e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>3.667322862855647e-13 1.753156698946546e-27 1.7998340453408674e-12 3.3711952523913185e-27 1.3165235608109313e-11 3.8657316329587815e-11 3.4028168821299675e-11 1.799834045340867e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.886917370682177e-07" sigma-noise="1.0570514792959352e-07" sigma-stand="5.0328680599533984e-11" sigma-total="1.0570515991092082e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.4032710178741778e-12 1.774676899540496e-27 6.886917370682146e-12 2.5414724116858867e-27 1.316351840879733e-11 3.7157482409098617e-11 3.0481900831145256e-11 6.886917370682146e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.141869257649609" sigma-noise="1.306284592254708e-06" sigma-stand="1.0280463904905536e-05" sigma-total="1.036312296250641e-05" unit="rad" sigma-model="0.0">
            <stand-contributions>1.1257205502066266e-28 9.737831156939658e-32 6.128431729585049e-22 1.0386930313671995e-31 0.0 7.266565724073305e-06 7.272204664184623e-06 6.128431729585048e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7857860569463284" sigma-noise="9.240409144024862e-07" sigma-stand="3.6332821865951486e-06" sigma-total="3.7489453262110142e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>1.47727196890864e-29 5.172696461688347e-28 1.9342380887600974e-21 8.729297823268877e-28 0.0 3.6332819081518743e-06 1.4224366073513684e-09 1.9342380887600973e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>1.7572916666666665 -0.0034044505113064965 -0.17966337490891515 0.10915298433437244 47.00641244219129 -99.36043097227027 200244.8978485999</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-8.775711245571919e-06" sigma-noise="5.812174066310042e-07" sigma-stand="1.9519841713116827e-10" sigma-total="5.812174394091183e-07" unit="rad/s" sigma-model="0.0">
            <stand-contributions>1.6774158047896186e-29 3.368262588635509e-27 8.775711245571922e-11 7.000533001446955e-27 7.033584316001257e-11 1.0648302888513095e-10 1.1848346670527765e-10 8.775711245571922e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.993884289122136e-06" sigma-noise="4.355650510684085e-12" sigma-stand="5.018792389042772e-11" sigma-total="5.037657586421082e-11" unit="rad/s per reading unit" sigma-model="0.0">
            <stand-contributions>8.607741217618023e-34 3.0984121747375445e-34 4.993884289122138e-11 4.635561606376459e-33 0.0 1.2056330846322557e-14 2.5484682041230454e-14 4.993884289122137e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.455384951462344e-07" sigma-noise="1.0256186932634884e-07" sigma-stand="6.458811922265182e-11" sigma-total="1.0256188966346223e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.1115834823753295e-12 8.421833149199675e-12 5.595759088331386e-11 2.0267882561053652e-11 1.18003323199158e-14 1.5201642883200206e-11 1.71761639181863e-11 5.5957590883313854e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-6.221252923327146e-07" sigma-noise="1.0256186932479493e-07" sigma-stand="5.3582850816790366e-11" sigma-total="1.0256188332181802e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.2676359323453365e-12 1.9782319052056625e-28 6.2212529233271525e-12 8.239479177094996e-30 1.5200908745374e-11 3.52417304167812e-11 3.68425946904911e-11 6.221252923327152e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="6.463500559138833e-07" sigma-noise="1.0256186932491766e-07" sigma-stand="5.361527559764665e-11" sigma-total="1.0256188333888601e-07" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.316996055051353e-12 6.342290951230475e-28 6.463500559138825e-12 8.669921163343412e-28 1.5200910515959706e-11 3.524349766930561e-11 3.6844224546721725e-11 6.463500559138824e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.570300132265671" sigma-noise="8.721969470099322e-07" sigma-stand="7.272203629029651e-06" sigma-total="7.324320660405678e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>3.359657403446048e-30 5.290406908381339e-32 1.0645897202925856e-24 1.7838506394769974e-31 0.0 1.7071109553408763e-09 7.272203428662059e-06 1.0645897202925854e-25</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5705615822081578" sigma-noise="8.721969229787171e-07" sigma-stand="7.272203923168084e-06" sigma-total="7.324320949589444e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>3.1866928021868006e-30 2.735947553919213e-31 6.129482886540591e-22 5.467497984459726e-32 0.0 7.272203923167986e-06 1.1979435079945353e-12 6.129482886540591e-23</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.05418834613951076"/>
      <normalised-error channel="G1" parameter="beta" value="0.9995895132937099"/>
      <normalised-error channel="G1" parameter="tau" value="0.009562100746342445"/>
      <normalised-error channel="G1" parameter="rho" value="0.009562099111619114"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.009562099248719275"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.9658564810801402"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.34874785544724246"/>
      <normalised-error channel="G2" parameter="mu" value="0.056522377594613094"/>
      <normalised-error channel="G2" parameter="beta" value="0.9409971429603413"/>
      <normalised-error channel="G2" parameter="tau" value="0.00997396398869711"/>
      <normalised-error channel="G2" parameter="rho" value="0.009973963438991179"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.009973963429447445"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.6836348901219205"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.6836346409576012"/>
      <normalised-error channel="G3" parameter="mu" value="0.05584164208956794"/>
      <normalised-error channel="G3" parameter="beta" value="1.0"/>
      <normalised-error channel="G3" parameter="tau" value="0.009853842081414467"/>
      <normalised-error channel="G3" parameter="rho" value="0.009853840629036678"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.00985384049541346"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.9660508606481442"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.3494768779654676"/>
      <normalised-error channel="G4" parameter="mu" value="0.054181119880207344"/>
      <normalised-error channel="G4" parameter="beta" value="0.9403716117308502"/>
      <normalised-error channel="G4" parameter="tau" value="0.009560824679737694"/>
      <normalised-error channel="G4" parameter="rho" value="0.009560824088569292"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.00956082409016037"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.6827735522629154"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.6827735792206411"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.00013977913261738014" sigma-channel="0.16905266425792898" sigma-noise="0.2990159518136188" total="0.34349579658259916">
        <stand>7.651089236081011e-07 1.1693936518358548e-05 0.0 2.811679739267541e-05 8.435320757945492e-05 6.617696592320302e-05 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08990967378870335 5.8433710752318655e-05 0.0987809760025195 0.07530272745514856 0.07118187984236714 6.71453586198267e-05 6.268035864893609e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00016699880928859712" sigma-channel="0.17362944833769497" sigma-noise="0.34422809656423803" total="0.38553883809921535">
        <stand>1.989237158272112e-06 1.1248395884821644e-05 0.0 5.8485313686084405e-05 4.472841988970333e-08 0.0001560050733506219 4.472841988970333e-08 0.0</stand>
        <channel-parameters>0.09186824589103759 8.061452234819421e-05 7.71468339384505e-05 0.1043288614964736 0.10403307994240218 3.313060832076512e-08 7.220226610590666e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00014204246449538909" sigma-channel="0.21419355061611164" sigma-noise="0.3302689828720116" total="0.3936451426715585">
        <stand>1.2204331998208919e-06 1.1681762448311986e-05 0.0 2.812998641841983e-05 8.442090945970157e-05 7.06613943035595e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 6.595723265139253e-05 0.12519623300424196 0.08981746718632516 0.09469120771585575 7.023905731503639e-05 4.561085546340414e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.00017560196534746795" sigma-channel="0.20760760328213318" sigma-noise="0.3000860077708409" total="0.36490075340624195">
        <stand>3.0742522461906894e-07 1.1262017542877031e-05 0.0 5.8458481695228865e-05 5.9100916286585214e-08 0.00016520206299117609 5.9100916286585214e-08 0.0</stand>
        <channel-parameters>0.11071505926291172 7.6228361418575e-05 4.171466896894807e-05 0.12444502928064015 0.12392140152136576 4.39715605198e-08 7.729426874514901e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="7.189315645895508e-05" sigma-channel="0.1690526608064697" sigma-noise="0.2990159518136188" total="0.34349577396727554">
        <stand>7.651089236081011e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.5850583046888e-08 1.8226091347511984e-05 3.5850583046888e-08 0.0</stand>
        <channel-parameters>0.08990967378870335 1.4218223037562965e-05 0.0987809760025195 0.07530272745514856 0.07118187984236714 2.8537151395763546e-08 0.00010238510464097873</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.00022985091303357093" sigma-channel="0.17362945283160372" sigma-noise="0.34422809656423803" total="0.3855388724710943">
        <stand>1.989237158272112e-06 1.3093546323842984e-08 0.0 5.40778878022554e-10 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09186824589103759 1.5576443897360236e-05 7.71468339384505e-05 0.1043288614964736 0.10403307994240218 8.843591009798115e-05 7.21725956336315e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="2.7380033014285162e-05" sigma-channel="0.21419355386386424" sigma-noise="0.3302689828720116" total="0.39364511976374283">
        <stand>1.2204331998208919e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.3440658904515285e-08 1.3694130240491043e-05 2.3440658904515285e-08 0.0</stand>
        <channel-parameters>0.11476570381607284 0.00011163061980752856 0.12519623300424196 0.08981746718632516 0.09469120771585575 1.9502867178686368e-08 1.7150262649400852e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.00023625225764113626" sigma-channel="0.20760760856751398" sigma-noise="0.3000860077708409" total="0.3649007906405418">
        <stand>3.0742522461906894e-07 1.6098795074001229e-09 0.0 3.847629606663021e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.11071505926291172 1.0553177017211045e-05 4.171466896894807e-05 0.12444502928064015 0.12392140152136576 8.883634068146283e-05 7.730766156916365e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00016029153057186892" sigma-channel="0.1690526642574592" sigma-noise="0.2990159518136188" total="0.3434958055419664">
        <stand>7.651089236081011e-07 1.168717605305595e-05 0.0 2.8151907454467935e-05 8.435320757945492e-05 0.000102629148618227 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08990967378870335 5.839614306170114e-05 0.0987809760025195 0.07530272745514856 0.07118187984236714 6.71453586198267e-05 6.271409378769786e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0001668653137140423" sigma-channel="0.1736294366299264" sigma-noise="0.34422809656423803" total="0.3855388327687587">
        <stand>1.989237158272112e-06 1.1266148388544821e-05 0.0 5.8442590723725524e-05 4.4728419889688706e-08 0.00015587690446354526 4.4728419889688706e-08 0.0</stand>
        <channel-parameters>0.09186824589103759 4.9412922572742696e-05 7.71468339384505e-05 0.1043288614964736 0.10403307994240218 3.3130608320754286e-08 7.214294738383749e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00015746611117225382" sigma-channel="0.21419355062055728" sigma-noise="0.3302689828720116" total="0.39364514854159005">
        <stand>1.2204331998208919e-06 1.168618273238343e-05 0.0 2.8107029944280522e-05 8.442090945970157e-05 9.804965478454158e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 6.598258933393759e-05 0.12519623300424196 0.08981746718632516 0.09469120771585575 7.023905731503639e-05 4.5595054878819465e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00017566163545610207" sigma-channel="0.20760759659801445" sigma-noise="0.3000860077708409" total="0.3649007496320818">
        <stand>3.0742522461906894e-07 1.125409244287002e-05 0.0 5.847755414577272e-05 5.910091628657059e-08 0.00016525928034280768 5.910091628657059e-08 0.0</stand>
        <channel-parameters>0.11071505926291172 5.5057024706376286e-05 4.171466896894807e-05 0.12444502928064015 0.12392140152136576 4.3971560519789124e-08 7.732104114157379e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="2.98687065013299e-05" sigma-channel="0.1690526619117742" sigma-noise="0.2990159518136188" total="0.34349576828630746">
        <stand>7.651089236081011e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.585058304689833e-08 1.8226091347512004e-05 3.585058304689833e-08 0.0</stand>
        <channel-parameters>0.08990967378870335 0.00010261163077645683 0.0987809760025195 0.07530272745514856 0.07118187984236714 2.853715139577177e-08 2.3009347795655193e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.00022985091677887642" sigma-channel="0.1736294528359898" sigma-noise="0.34422809656423803" total="0.38553887247307184">
        <stand>1.989237158272112e-06 4.658957399335336e-09 0.0 4.326374123689449e-08 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09186824589103759 1.5625155878091268e-05 7.71468339384505e-05 0.1043288614964736 0.10403307994240218 8.843591009798115e-05 7.217261785611265e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="7.090257074963932e-05" sigma-channel="0.21419353785305467" sigma-noise="0.3302689828720116" total="0.3936451164850081">
        <stand>1.2204331998208919e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904525624e-08 1.3694130240491062e-05 2.3440658904525624e-08 0.0</stand>
        <channel-parameters>0.11476570381607284 2.030920217780156e-05 0.12519623300424196 0.08981746718632516 0.09469120771585575 1.950286717869497e-08 7.405564769282276e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0002362522554917557" sigma-channel="0.20760760857082244" sigma-noise="0.3000860077708409" total="0.36490079064242276">
        <stand>3.0742522461906894e-07 9.534979514411194e-09 0.0 1.9403845522765147e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.11071505926291172 1.0618159694987662e-05 4.171466896894807e-05 0.12444502928064015 0.12392140152136576 8.883634068146283e-05 7.730764831755917e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0001397791326173801" sigma-channel="0.16905267181126732" sigma-noise="0.2990159518136188" total="0.34349580030000126">
        <stand>7.651089236081007e-07 1.1693936518358548e-05 0.0 2.8116797392675408e-05 8.435320757945492e-05 6.617696592320302e-05 8.435320757945491e-05 0.0</stand>
        <channel-parameters>0.08990967378870335 7.725491924531522e-05 0.0987809760025195 0.07530272745514857 0.07118187984236712 6.71453586198267e-05 6.268035864893609e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00016699880928859717" sigma-channel="0.1736294417057688" sigma-noise="0.34422809656423803" total="0.38553883511249243">
        <stand>1.9892371582721126e-06 1.1248395884821644e-05 0.0 5.848531368608441e-05 4.472841988970333e-08 0.00015600507335062196 4.472841988970299e-08 0.0</stand>
        <channel-parameters>0.09186824589103759 6.477426874701645e-05 7.714683393846811e-05 0.1043288614964736 0.10403307994240218 3.3130608320764874e-08 7.220226610590668e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00014204246449538906" sigma-channel="0.214193554477816" sigma-noise="0.3302689828720116" total="0.393645144772822">
        <stand>1.2204331998208914e-06 1.168176244831199e-05 0.0 2.8129986418419827e-05 8.442090945970157e-05 7.066139430355948e-05 8.442090945970154e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 7.748974687552485e-05 0.12519623300424196 0.08981746718632516 0.09469120771585578 7.023905731503637e-05 4.5610855463404154e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.000175601965347468" sigma-channel="0.20760759597391842" sigma-noise="0.3000860077708409" total="0.3649007492482869">
        <stand>3.0742522461906873e-07 1.126201754287703e-05 0.0 5.845848169522887e-05 5.9100916286585214e-08 0.00016520206299117614 5.910091628658782e-08 0.0</stand>
        <channel-parameters>0.11071505926291172 5.269042826521725e-05 4.171466896892674e-05 0.12444502928064015 0.12392140152136576 4.397156051980195e-08 7.729426874514903e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="2.98687065013299e-05" sigma-channel="0.16905267438359062" sigma-noise="0.2990159518136188" total="0.3434957744243564">
        <stand>7.651089236081007e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.5850583046888e-08 1.8226091347512e-05 3.5850583046894004e-08 0.0</stand>
        <channel-parameters>0.08990967378870335 0.00012143283926945339 0.0987809760025195 0.07530272745514857 0.07118187984236712 2.8537151395768324e-08 2.3009347795655193e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.00022985091677887642" sigma-channel="0.17362945213305828" sigma-noise="0.34422809656423803" total="0.3855388721565029">
        <stand>1.9892371582721126e-06 4.658957399334603e-09 0.0 4.326374123691368e-08 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09186824589103759 2.1509772308647747e-07 7.714683393846811e-05 0.1043288614964736 0.10403307994240218 8.843591009798115e-05 7.217261785611265e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="7.090257074963932e-05" sigma-channel="0.21419353925699808" sigma-noise="0.3302689828720116" total="0.3936451172489338">
        <stand>1.2204331998208914e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904494618e-08 1.3694130240491057e-05 2.3440658904521505e-08 0.0</stand>
        <channel-parameters>0.11476570381607284 3.1841716401933865e-05 0.12519623300424196 0.08981746718632516 0.09469120771585578 1.9502867178691543e-08 7.405564769282276e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0002362522554917557" sigma-channel="0.20760760870129752" sigma-noise="0.3000860077708409" total="0.3649007907166556">
        <stand>3.0742522461906873e-07 9.534979514411927e-09 0.0 1.9403845522784347e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.11071505926291172 1.2919773458370078e-05 4.171466896892674e-05 0.12444502928064015 0.12392140152136576 8.883634068146283e-05 7.730764831755917e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00016029153057186892" sigma-channel="0.169052671806615" sigma-noise="0.2990159518136188" total="0.34349580925730994">
        <stand>7.651089236081007e-07 1.1687176053055946e-05 0.0 2.8151907454467928e-05 8.435320757945492e-05 0.00010262914861822701 8.435320757945495e-05 0.0</stand>
        <channel-parameters>0.08990967378870335 7.721735155469771e-05 0.0987809760025195 0.07530272745514857 0.07118187984236712 6.714535861982673e-05 6.271409378769783e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0001668653137140423" sigma-channel="0.17362944186043364" sigma-noise="0.34422809656423803" total="0.38553883512434517">
        <stand>1.9892371582721126e-06 1.1266148388544825e-05 0.0 5.8442590723725524e-05 4.4728419889717955e-08 0.00015587690446354526 4.4728419889718306e-08 0.0</stand>
        <channel-parameters>0.09186824589103759 6.525317617392046e-05 7.714683393846811e-05 0.1043288614964736 0.10403307994240218 3.313060832077621e-08 7.214294738383748e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00015746611117225384" sigma-channel="0.21419355448362687" sigma-noise="0.3302689828720116" total="0.3936451506435964">
        <stand>1.2204331998208914e-06 1.168618273238343e-05 0.0 2.810702994428054e-05 8.442090945970157e-05 9.80496547845416e-05 8.442090945970158e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 7.751510355806987e-05 0.12519623300424196 0.08981746718632516 0.09469120771585578 7.02390573150364e-05 4.559505487881948e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00017566163545610202" sigma-channel="0.20760760417454688" sigma-noise="0.3000860077708409" total="0.3649007539426942">
        <stand>3.0742522461906873e-07 1.1254092442870022e-05 0.0 5.8477554145772715e-05 5.910091628659983e-08 0.00016525928034280765 5.910091628659723e-08 0.0</stand>
        <channel-parameters>0.11071505926291172 7.859495785973405e-05 4.171466896892674e-05 0.12444502928064015 0.12392140152136576 4.397156051980895e-08 7.732104114157378e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="7.189315645895508e-05" sigma-channel="0.1690526634371475" sigma-noise="0.2990159518136188" total="0.3434957752619729">
        <stand>7.651089236081007e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.585058304687768e-08 1.822609134751202e-05 3.585058304685101e-08 0.0</stand>
        <channel-parameters>0.08990967378870335 3.303943153055952e-05 0.0987809760025195 0.07530272745514857 0.07118187984236712 2.8537151395734102e-08 0.00010238510464097873</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.00022985091303357093" sigma-channel="0.17362945213311623" sigma-noise="0.34422809656423803" total="0.38553887215652677">
        <stand>1.9892371582721126e-06 1.3093546323847765e-08 0.0 5.407788780320013e-10 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09186824589103759 2.638097038175399e-07 7.714683393846811e-05 0.1043288614964736 0.10403307994240218 8.843591009798115e-05 7.21725956336315e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="2.738003301428518e-05" sigma-channel="0.21419356018469468" sigma-noise="0.3302689828720116" total="0.39364512320308725">
        <stand>1.2204331998208914e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.344065890448428e-08 1.3694130240491077e-05 2.3440658904478048e-08 0.0</stand>
        <channel-parameters>0.11476570381607284 0.00012316313403166088 0.12519623300424196 0.08981746718632516 0.09469120771585578 1.9502867178655385e-08 1.7150262649400852e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.00023625225764113626" sigma-channel="0.20760760870535658" sigma-noise="0.3000860077708409" total="0.3649007907189663">
        <stand>3.0742522461906873e-07 1.6098795074049058e-09 0.0 3.8476296066639664e-08 0.00011940238353509269 0.0001652306716669919 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.11071505926291172 1.2984756136146722e-05 4.171466896892674e-05 0.12444502928064015 0.12392140152136576 8.883634068146283e-05 7.730766156916365e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.411178551577432e-05" sigma-channel="0.16905399417360115" sigma-noise="0.2990159518136188" total="0.3434964269292152">
        <stand>1.3186212108923668e-06 1.9641736192799624e-05 0.0 1.3212087875223348e-05 3.5850583046888e-08 4.509764752229359e-05 1.8226091347511997e-05 0.0</stand>
        <channel-parameters>0.08990967378870335 0.00012349070663513162 0.09872263450026443 0.0753019410589089 0.07126672930073484 1.4508013090239398e-05 2.1205740706286645e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0001969019644060387" sigma-channel="0.17362946245981706" sigma-noise="0.34422809656423803" total="0.3855388585716192">
        <stand>3.848291369724828e-07 1.5296474410763365e-10 0.0 4.628983843075477e-08 0.00011939408060042542 1.4060399958026777e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09186824589103759 6.423456843605765e-06 5.3845454388573734e-05 0.1043288901823503 0.10403306670884996 0.00011550642382121565 5.525515582134366e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.000228338421114375" sigma-channel="0.21419035851812665" sigma-noise="0.3302689828720116" total="0.3936434463672313">
        <stand>1.5676717442356598e-06 3.7394261499758883e-06 0.0 6.94468514373829e-05 2.3440658904515285e-08 0.0002170520645543435 1.369413024049104e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 2.1737120628151164e-05 0.12529327401227375 0.08971264011755269 0.09465502965000756 1.1393655967430316e-05 7.321056768404522e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.00020389198309277054" sigma-channel="0.20760761982240541" sigma-noise="0.3000860077708409" total="0.36490077752740724">
        <stand>2.9909658049777397e-06 1.0883407287583089e-08 0.0 5.691434577570013e-09 0.00011940238353509269 2.2114901827591716e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.11071505926291172 2.344270226998868e-05 8.617578718186125e-05 0.12444500284975887 0.12392140459458063 0.00012293295832676383 5.586971715224988e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00017082781127086626" sigma-channel="0.16905398486940976" sigma-noise="0.2990159518136188" total="0.3434964605660037">
        <stand>1.3186212108923668e-06 1.1687031903284808e-05 0.0 2.810018082892204e-05 8.440305727071502e-05 0.0001294508551017485 6.612711623194293e-05 0.0</stand>
        <channel-parameters>0.08990967378870335 7.928666795936386e-05 0.09872263450026443 0.0753019410589089 0.07126672930073484 5.2637345529587314e-05 6.088705361618873e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.00016746912304987374" sigma-channel="0.17362946342412566" sigma-noise="0.34422809656423803" total="0.38553884509747566">
        <stand>3.848291369724828e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353832595e-08 1.4105128377916473e-05 0.0001558962604871939 0.0</stand>
        <channel-parameters>0.09186824589103759 5.8625161553120845e-05 5.3845454388573734e-05 0.1043288901823503 0.10403306670884996 0.00011547329321289489 2.7213752299601134e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00018778686280444338" sigma-channel="0.21419037542646213" sigma-noise="0.3302689828720116" total="0.3936434341336684">
        <stand>1.5676717442356598e-06 1.1695239110924351e-05 0.0 2.8128824916164198e-05 8.435552454405053e-05 0.00013263115509464196 9.81150397001926e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 6.737514306702066e-05 0.12529327401227375 0.08971264011755269 0.09465502965000756 8.16327132824667e-05 4.4743719257374676e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.000175608545568348" sigma-channel="0.20760761524096813" sigma-noise="0.3000860077708409" total="0.3649007602133001">
        <stand>2.9909658049777397e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.860867581577954e-08 2.1523892664725937e-06 0.0001651715707507053 0.0</stand>
        <channel-parameters>0.11071505926291172 4.2184262877600345e-05 8.617578718186125e-05 0.12444500284975887 0.12392140459458063 0.00012288898676624403 1.2887702381651775e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0002255724962317377" sigma-channel="0.16905398126568436" sigma-noise="0.2990159518136188" total="0.3434964903805187">
        <stand>1.3186212108923668e-06 3.7255671484673943e-06 0.0 6.944755959485998e-05 3.585058304689834e-08 0.00021380406268120346 1.8226091347511987e-05 0.0</stand>
        <channel-parameters>0.08990967378870335 3.504506159297858e-05 0.09872263450026443 0.0753019410589089 0.07126672930073484 1.4508013090239392e-05 0.00010053463138732905</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.00019690836819610252" sigma-channel="0.17362946245880576" sigma-noise="0.34422809656423803" total="0.3855388585744344">
        <stand>3.848291369724828e-07 1.2237584299966524e-08 0.0 1.6470891837631246e-08 0.00011939408060042542 1.4149856797806168e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09186824589103759 6.353664971089441e-06 5.3845454388573734e-05 0.1043288901823503 0.10403306670884996 0.00011550642382121565 5.5260047038813657e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.5439654425688644e-05" sigma-channel="0.2141903753218182" sigma-noise="0.3302689828720116" total="0.3936433931890255">
        <stand>1.5676717442356598e-06 1.9646631787801367e-05 0.0 1.316624513091521e-05 2.3440658904504955e-08 4.821024563494037e-05 1.369413024049105e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 0.00011298780882334509 0.12529327401227375 0.08971264011755269 0.09465502965000756 1.1393655967430327e-05 1.6261070246119457e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.00020389073777978052" sigma-channel="0.20760761982569145" sigma-noise="0.3000860077708409" total="0.364900777528581">
        <stand>2.9909658049777397e-06 5.488572845058291e-09 0.0 3.370917628014143e-08 0.00011940238353509269 2.093288350186016e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.11071505926291172 2.3474158099761912e-05 8.617578718186125e-05 0.12444500284975887 0.12392140459458063 0.00012293295832676383 5.5868720160588445e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00018797253689790277" sigma-channel="0.16905399636431798" sigma-noise="0.2990159518136188" total="0.34349647517758586">
        <stand>1.3186212108923668e-06 1.1680271437982209e-05 0.0 2.813529089071458e-05 8.440305727071502e-05 0.00012945085510174853 0.00010257929892696694 0.0</stand>
        <channel-parameters>0.08990967378870335 7.924910026874635e-05 0.09872263450026443 0.0753019410589089 0.07126672930073484 8.165337171006611e-05 6.085331847742696e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0001675619731639162" sigma-channel="0.17362946825246506" sigma-noise="0.34422809656423803" total="0.38553884731228705">
        <stand>3.848291369724828e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353834059e-08 1.4105128377916473e-05 0.0001559857173269733 0.0</stand>
        <channel-parameters>0.09186824589103759 7.140228336781606e-05 5.3845454388573734e-05 0.1043288901823503 0.10403306670884996 0.00011553955442953641 3.2104969769585736e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.0001750451677612131" sigma-channel="0.21419036794258584" sigma-noise="0.3302689828720116" total="0.3936434241893343">
        <stand>1.5676717442356598e-06 1.169081882685291e-05 0.0 2.8151781390303507e-05 8.435552454405053e-05 0.00013263115509464193 7.072677921921053e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 6.734978638447561e-05 0.12529327401227375 0.08971264011755269 0.09465502965000756 5.8845401347606065e-05 4.472791867279001e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00017573178748008365" sigma-channel="0.207607630127513" sigma-noise="0.3000860077708409" total="0.36490076874222194">
        <stand>2.9909658049777397e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815764922e-08 2.1523892664725937e-06 0.00016528977258327846 0.0</stand>
        <channel-parameters>0.11071505926291172 8.910112324735095e-05 8.617578718186125e-05 0.12444500284975887 0.12392140459458063 0.00012297692988728364 1.3884694043102155e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.00022557249623173767" sigma-channel="0.16905397841173517" sigma-noise="0.2990159518136188" total="0.3434964889759295">
        <stand>1.318621210892367e-06 3.7255671484673943e-06 0.0 6.944755959485995e-05 3.5850583046877666e-08 0.00021380406268120344 1.822609134751198e-05 0.0</stand>
        <channel-parameters>0.08990967378870335 1.6223853099982038e-05 0.09872263450026443 0.0753019410589089 0.07126672930073484 1.4508013090239388e-05 0.00010053463138732904</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.00019690836819610252" sigma-channel="0.1736294626017144" sigma-noise="0.34422809656423803" total="0.385538858638794">
        <stand>3.848291369724827e-07 1.223758429996717e-08 0.0 1.6470891837619216e-08 0.00011939408060042542 1.4149856797806182e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09186824589103759 9.486588630088315e-06 5.3845454388591325e-05 0.1043288901823503 0.10403306670884996 0.00011550642382121565 5.5260047038813636e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.543965442568868e-05" sigma-channel="0.21419038171581667" sigma-noise="0.3302689828720116" total="0.39364339666814635">
        <stand>1.5676717442356596e-06 1.9646631787801367e-05 0.0 1.3166245130915218e-05 2.344065890450495e-08 4.82102456349404e-05 1.3694130240491053e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 0.0001245203230474774 0.12529327401227375 0.08971264011755269 0.09465502965000756 1.1393655967430328e-05 1.6261070246119464e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.00020389073777978052" sigma-channel="0.20760761849859172" sigma-noise="0.3000860077708409" total="0.3649007767735373">
        <stand>2.9909658049777397e-06 5.488572845058937e-09 0.0 3.370917628015346e-08 0.00011940238353509269 2.0932883501859985e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.11071505926291172 6.377505359583202e-08 8.617578718188257e-05 0.12444500284975887 0.12392140459458063 0.00012293295832676383 5.586872016058843e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.0001708278112708663" sigma-channel="0.16905397708993034" sigma-noise="0.2990159518136188" total="0.3434964567372831">
        <stand>1.318621210892367e-06 1.1687031903284812e-05 0.0 2.8100180828922063e-05 8.440305727071501e-05 0.0001294508551017485 6.612711623194296e-05 0.0</stand>
        <channel-parameters>0.08990967378870335 6.0465459466367295e-05 0.09872263450026443 0.0753019410589089 0.07126672930073484 5.2637345529587335e-05 6.088705361618873e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.00016746912304987374" sigma-channel="0.17362946949506664" sigma-noise="0.34422809656423803" total="0.3855388478315562">
        <stand>3.848291369724827e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353831135e-08 1.4105128377916473e-05 0.0001558962604871939 0.0</stand>
        <channel-parameters>0.09186824589103759 7.44654151542986e-05 5.3845454388591325e-05 0.1043288901823503 0.10403306670884996 0.00011547329321289489 2.7213752299602408e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.0001877868628044434" sigma-channel="0.21419037936456733" sigma-noise="0.3302689828720116" total="0.39364343627648135">
        <stand>1.5676717442356596e-06 1.169523911092435e-05 0.0 2.8128824916164198e-05 8.435552454405056e-05 0.00013263115509464196 9.811503970019264e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 7.890765729115295e-05 0.12529327401227375 0.08971264011755269 0.09465502965000756 8.163271328246672e-05 4.474371925737469e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.000175608545568348" sigma-channel="0.20760762135802452" sigma-noise="0.3000860077708409" total="0.3649007636935545">
        <stand>2.9909658049777397e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.8608675815794158e-08 2.152389266472591e-06 0.0001651715707507053 0.0</stand>
        <channel-parameters>0.11071505926291172 6.572219603095811e-05 8.617578718188257e-05 0.12444500284975887 0.12392140459458063 0.00012288898676624403 1.2887702381649027e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.4111785515774284e-05" sigma-channel="0.1690539814727745" sigma-noise="0.2990159518136188" total="0.3434964206784212">
        <stand>1.318621210892367e-06 1.9641736192799624e-05 0.0 1.3212087875223338e-05 3.585058304686733e-08 4.509764752229356e-05 1.822609134751197e-05 0.0</stand>
        <channel-parameters>0.08990967378870335 0.00010466949814213506 0.09872263450026443 0.0753019410589089 0.07126672930073484 1.4508013090239378e-05 2.1205740706286634e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0001969019644060387" sigma-channel="0.17362946259635859" sigma-noise="0.34422809656423803" total="0.3855388586331114">
        <stand>3.848291369724827e-07 1.5296474411103784e-10 0.0 4.6289838430752485e-08 0.00011939408060042542 1.4060399958026761e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.09186824589103759 9.416796757572004e-06 5.3845454388591325e-05 0.1043288901823503 0.10403306670884996 0.00011550642382121565 5.525515582134369e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.00022833842111437503" sigma-channel="0.21419035999897337" sigma-noise="0.3302689828720116" total="0.3936434471729937">
        <stand>1.5676717442356596e-06 3.7394261499758883e-06 0.0 6.944685143738293e-05 2.3440658904515278e-08 0.00021705206455434353 1.3694130240491063e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 3.326963485228345e-05 0.12529327401227375 0.08971264011755269 0.09465502965000756 1.1393655967430338e-05 7.321056768404524e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.00020389198309277054" sigma-channel="0.20760761849887205" sigma-noise="0.3000860077708409" total="0.3649007767743927">
        <stand>2.9909658049777397e-06 1.0883407287586492e-08 0.0 5.691434577567734e-09 0.00011940238353509269 2.2114901827591834e-06 0.0001652306716669919 0.0</stand>
        <channel-parameters>0.11071505926291172 9.523088336908035e-08 8.617578718188257e-05 0.12444500284975887 0.12392140459458063 0.00012293295832676383 5.5869717152249894e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00018797253689790275" sigma-channel="0.1690539885890216" sigma-noise="0.2990159518136188" total="0.34349647135092387">
        <stand>1.318621210892367e-06 1.1680271437982212e-05 0.0 2.813529089071456e-05 8.440305727071501e-05 0.0001294508551017485 0.00010257929892696691 0.0</stand>
        <channel-parameters>0.08990967378870335 6.04278917757498e-05 0.09872263450026443 0.0753019410589089 0.07126672930073484 8.16533717100661e-05 6.0853318477426954e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0001675619731639162" sigma-channel="0.17362946246097422" sigma-noise="0.34422809656423803" total="0.3855388447040584">
        <stand>3.848291369724827e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353829673e-08 1.4105128377916473e-05 0.0001559857173269733 0.0</stand>
        <channel-parameters>0.09186824589103759 5.55620297666383e-05 5.3845454388591325e-05 0.1043288901823503 0.10403306670884996 0.00011553955442953641 3.210496976955739e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00017504516776121313" sigma-channel="0.2141903718793259" sigma-noise="0.3302689828720116" total="0.39364342633140437">
        <stand>1.5676717442356596e-06 1.1690818826852905e-05 0.0 2.8151781390303507e-05 8.435552454405056e-05 0.000132631155094642 7.07267792192105e-05 0.0</stand>
        <channel-parameters>0.11476570381607284 7.888230060860788e-05 0.12529327401227375 0.08971264011755269 0.09465502965000756 5.884540134760605e-05 4.472791867279002e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.00017573178748008365" sigma-channel="0.2076076213598238" sigma-noise="0.3000860077708409" total="0.36490076375390923">
        <stand>2.9909658049777397e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815808776e-08 2.152389266472591e-06 0.00016528977258327846 0.0</stand>
        <channel-parameters>0.11071505926291172 6.556319009399318e-05 8.617578718188257e-05 0.12444500284975887 0.12392140459458063 0.00012297692988728364 1.3884694043132271e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.00020841705427942378" sigma-channel="0.1719648349901791" sigma-noise="0.2990159518136188" total="0.3449383819609996">
        <stand>2.5459939940672213e-06 7.953118905131169e-06 0.0 4.1341773929390615e-05 8.435320757945492e-05 0.00012948670568479538 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08990967378870335 4.4083900613222926e-05 4.1957669522235495e-05 0.10655761874014602 0.10066584514185208 0.00010612990784942442 3.969031550862233e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0001403297523410963" sigma-channel="0.17058191885870697" sigma-noise="0.34422809656423803" total="0.3841759924802645">
        <stand>2.7249562998547042e-06 1.6543159146229663e-05 0.0 3.976664650167427e-05 4.472841988970333e-08 0.00013349920897834188 2.812635468053671e-06 0.0</stand>
        <channel-parameters>0.09186824589103759 9.286965269196056e-05 0.14373028461747417 1.691365783906781e-05 9.481321578863639e-05 2.083335925368324e-06 6.178569267814685e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0002115771808268975" sigma-channel="0.2172816251058549" sigma-noise="0.3302689828720116" total="0.3953339732692573">
        <stand>1.9232941231933906e-06 7.956849553701249e-06 0.0 4.12987347311809e-05 8.442090945970157e-05 0.00013260771443573743 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.11476570381607284 4.3984861607048916e-05 3.478944870349146e-05 0.1269968125865831 0.13383546174099364 0.00011249261384373335 2.8462327186431597e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="0.00012672942735807461" sigma-channel="0.20632351577985572" sigma-noise="0.3000860077708409" total="0.36417169204092364">
        <stand>1.425233159052797e-06 1.6535569447774494e-05 0.0 3.9814803382548836e-05 5.9100916286585214e-08 0.00011724999426862006 2.1262835998166137e-05 0.0</stand>
        <channel-parameters>0.11071505926291172 0.00010259050625750417 0.17410211277661589 9.14137630433025e-05 3.16462807895959e-05 1.5819722242244874e-05 5.4862100761947774e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00020843288260961139" sigma-channel="0.1719648349945687" sigma-noise="0.2990159518136188" total="0.344938381972752">
        <stand>2.5459939940672213e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071501e-05 0.0001294508551017485 0.00013336447271311701 0.0</stand>
        <channel-parameters>0.08990967378870335 4.405778196159336e-05 4.1957669522235495e-05 0.10655761874014602 0.10066584514185208 0.00010615844500082018 3.966200825456064e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.00013038339278982402" sigma-channel="0.1705819317661003" sigma-noise="0.34422809656423803" total="0.3841759947070118">
        <stand>2.7249562998547042e-06 1.653289954198948e-05 0.0 3.981992912686594e-05 6.408444353832595e-08 1.410512837791647e-05 0.0001222067160684791 0.0</stand>
        <channel-parameters>0.09186824589103759 9.281040076533687e-05 0.14373028461747417 1.691365783906781e-05 9.481321578863639e-05 9.051924602334948e-05 6.528102359308779e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.00021159006806113144" sigma-channel="0.217281625809706" sigma-noise="0.3302689828720116" total="0.39533397366300194">
        <stand>1.9232941231933906e-06 7.956521011107348e-06 0.0 4.1346379007183954e-05 8.435552454405056e-05 0.00013263115509464196 0.00013522925251358578 0.0</stand>
        <channel-parameters>0.11476570381607284 4.730119130541153e-05 3.478944870349146e-05 0.1269968125865831 0.13383546174099364 0.00011251211671091202 2.844027098917967e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00010722767096477468" sigma-channel="0.20632352079355443" sigma-noise="0.3000860077708409" total="0.3641716886171451">
        <stand>1.425233159052797e-06 1.653269443548485e-05 0.0 3.982973458249227e-05 2.8608675815779536e-08 2.152389266472595e-06 9.813954753692655e-05 0.0</stand>
        <channel-parameters>0.11071505926291172 0.00010257374283350245 0.17410211277661589 9.14137630433025e-05 3.16462807895959e-05 7.301661843921797e-05 1.0071245202736171e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.00020836815358754593" sigma-channel="0.17196483504969584" sigma-noise="0.2990159518136188" total="0.34493838196112786">
        <stand>2.5459939940672213e-06 7.96305013920106e-06 0.0 4.131787354069269e-05 8.435320757945494e-05 0.00012941500451870165 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08990967378870335 4.436174442893009e-05 4.1957669522235495e-05 0.10655761874014602 0.10066584514185208 0.00010612990784942442 3.9638575172420084e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="0.00011384533311169134" sigma-channel="0.17058191459135874" sigma-noise="0.34422809656423803" total="0.38417598182428303">
        <stand>2.7249562998547042e-06 1.6531074526673808e-05 0.0 3.9829407231942674e-05 4.4728419889703324e-08 0.00010528895222250897 2.812635468053685e-06 0.0</stand>
        <channel-parameters>0.09186824589103759 9.279986081944424e-05 0.14373028461747417 1.691365783906781e-05 9.481321578863639e-05 2.0833359253683346e-06 4.8729510182010476e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.00021160937362031096" sigma-channel="0.21728162579805588" sigma-noise="0.3302689828720116" total="0.395333973666932">
        <stand>1.9232941231933906e-06 7.950356084124235e-06 0.0 4.131436183711724e-05 8.442090945970155e-05 0.00013265459575354646 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.11476570381607284 4.726582658814501e-05 3.478944870349146e-05 0.1269968125865831 0.13383546174099364 0.00011249261384373335 2.8487170251494174e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.00013071456529024328" sigma-channel="0.20632351634092286" sigma-noise="0.3000860077708409" total="0.36417169376740666">
        <stand>1.425233159052797e-06 1.654096428221702e-05 0.0 3.978678564084628e-05 5.9100916286585214e-08 0.0001215547728015653 2.126283599816612e-05 0.0</stand>
        <channel-parameters>0.11071505926291172 0.0001026219620872774 0.17410211277661589 9.14137630433025e-05 3.16462807895959e-05 1.581972224224486e-05 5.687633655089056e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00020838265393392915" sigma-channel="0.17196483504269455" sigma-noise="0.2990159518136188" total="0.344938381966397">
        <stand>2.5459939940672213e-06 7.958349977035385e-06 0.0 4.129346353684157e-05 8.4403057270715e-05 0.0001294508551017485 0.00013329277154702323 0.0</stand>
        <channel-parameters>0.08990967378870335 4.4335625777300524e-05 4.1957669522235495e-05 0.10655761874014602 0.10066584514185208 0.00010610137069802866 3.971374859076289e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.00012511344177555043" sigma-channel="0.17058192963245464" sigma-noise="0.34422809656423803" total="0.3841759920072354">
        <stand>2.7249562998547042e-06 1.654133413091399e-05 0.0 3.9776124606751004e-05 6.408444353832597e-08 1.4105128377916441e-05 0.00011658144513237175 0.0</stand>
        <channel-parameters>0.09186824589103759 9.285911274606791e-05 0.14373028461747417 1.691365783906781e-05 9.481321578863639e-05 8.635257417261282e-05 6.5280801368275946e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00021155729960835678" sigma-channel="0.21728162510328553" sigma-noise="0.3302689828720116" total="0.3953339732572055">
        <stand>1.9232941231933906e-06 7.963014480684362e-06 0.0 4.1330751901247616e-05 8.435552454405056e-05 0.00013263115509464196 0.00013518237119577675 0.0</stand>
        <channel-parameters>0.11476570381607284 4.402022632431544e-05 3.478944870349146e-05 0.1269968125865831 0.13383546174099364 0.00011247311097655467 2.8465114054242253e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00014713554260673773" sigma-channel="0.20632353444880794" sigma-noise="0.3000860077708409" total="0.3641717102908428">
        <stand>1.425233159052797e-06 1.6543839294506663e-05 0.0 3.977185444090285e-05 2.860867581577953e-08 2.1523892664726246e-06 0.00014066521953325878 0.0</stand>
        <channel-parameters>0.11071505926291172 0.00010263872551127911 0.17410211277661589 9.14137630433025e-05 3.16462807895959e-05 0.00010465606292370769 1.0071112686691567e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.00020836815358754593" sigma-channel="0.17196484093497214" sigma-noise="0.2990159518136188" total="0.34493838489516077">
        <stand>2.5459939940672213e-06 7.963050139201062e-06 0.0 4.131787354069269e-05 8.435320757945492e-05 0.00012941500451870162 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08990967378870335 6.318295292192665e-05 4.195766952223549e-05 0.10655761874014603 0.10066584514185208 0.00010612990784942442 3.963857517242005e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="0.0001138453331116913" sigma-channel="0.17058190670941797" sigma-noise="0.34422809656423803" total="0.3841759783245418">
        <stand>2.7249562998547042e-06 1.6531074526673808e-05 0.0 3.9829407231942654e-05 4.4728419889688706e-08 0.00010528895222250893 2.812635468053652e-06 0.0</stand>
        <channel-parameters>0.09186824589103759 7.695960721826648e-05 0.14373028461747417 1.691365783906781e-05 9.481321578861091e-05 2.08333592536831e-06 4.8729510182010456e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.00021160937362031099" sigma-channel="0.21728162861280495" sigma-noise="0.3302689828720116" total="0.39533397521396135">
        <stand>1.9232941231933906e-06 7.950356084124231e-06 0.0 4.131436183711724e-05 8.442090945970157e-05 0.00013265459575354646 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.11476570381607284 5.879834081227729e-05 3.4789448703522134e-05 0.1269968125865831 0.13383546174099364 0.00011249261384373335 2.8487170251494174e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0001307145652902432" sigma-channel="0.20632350597617227" sigma-noise="0.3000860077708409" total="0.36417168789519916">
        <stand>1.4252331590527977e-06 1.654096428221702e-05 0.0 3.978678564084626e-05 5.910091628657059e-08 0.00012155477280156525 2.1262835998166158e-05 0.0</stand>
        <channel-parameters>0.11071505926291172 7.908402893391966e-05 0.17410211277661589 9.14137630433025e-05 3.164628078956555e-05 1.5819722242244888e-05 5.6876336550890545e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.0002084328826096114" sigma-channel="0.1719648312025041" sigma-noise="0.2990159518136188" total="0.34493838008226435">
        <stand>2.5459939940672213e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071502e-05 0.0001294508551017485 0.00013336447271311704 0.0</stand>
        <channel-parameters>0.08990967378870335 2.523657346859679e-05 4.195766952223549e-05 0.10655761874014603 0.10066584514185208 0.0001061584450008202 3.966200825456063e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.000130383392789824" sigma-channel="0.1705819238831816" sigma-noise="0.34422809656423803" total="0.38417599120683615">
        <stand>2.7249562998547042e-06 1.6532899541989484e-05 0.0 3.9819929126865926e-05 6.408444353831135e-08 1.4105128377916475e-05 0.00012220671606847906 0.0</stand>
        <channel-parameters>0.09186824589103759 7.697014716415912e-05 0.14373028461747417 1.691365783906781e-05 9.481321578861091e-05 9.051924602334946e-05 6.528102359308782e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00021159006806113144" sigma-channel="0.21728162862633213" sigma-noise="0.3302689828720116" total="0.3953339752110629">
        <stand>1.9232941231933906e-06 7.956521011107346e-06 0.0 4.134637900718397e-05 8.435552454405053e-05 0.00013263115509464196 0.00013522925251358578 0.0</stand>
        <channel-parameters>0.11476570381607284 5.883370552954382e-05 3.4789448703522134e-05 0.1269968125865831 0.13383546174099364 0.00011251211671091202 2.844027098917967e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00010722767096477465" sigma-channel="0.20632351043430502" sigma-noise="0.3000860077708409" total="0.3641716827480541">
        <stand>1.4252331590527977e-06 1.653269443548485e-05 0.0 3.982973458249226e-05 2.8608675815794168e-08 2.15238926647259e-06 9.813954753692653e-05 0.0</stand>
        <channel-parameters>0.11071505926291172 7.903580968014474e-05 0.17410211277661589 9.14137630433025e-05 3.164628078956555e-05 7.301661843921795e-05 1.0071245202736146e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0002084170542794238" sigma-channel="0.17196483119525585" sigma-noise="0.2990159518136188" total="0.3449383800690867">
        <stand>2.5459939940672213e-06 7.953118905131169e-06 0.0 4.134177392939062e-05 8.435320757945491e-05 0.0001294867056847954 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08990967378870335 2.5262692120226382e-05 4.195766952223549e-05 0.10655761874014603 0.10066584514185208 0.00010612990784942442 3.969031550862234e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.00014032975234109634" sigma-channel="0.17058191097028555" sigma-noise="0.34422809656423803" total="0.38417598897764577">
        <stand>2.7249562998547042e-06 1.6543159146229663e-05 0.0 3.976664650167429e-05 4.472841988968871e-08 0.00013349920897834193 2.812635468053666e-06 0.0</stand>
        <channel-parameters>0.09186824589103759 7.70293990907828e-05 0.14373028461747417 1.691365783906781e-05 9.481321578861091e-05 2.0833359253683206e-06 6.178569267814686e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0002115771808268975" sigma-channel="0.21728162307735108" sigma-noise="0.3302689828720116" total="0.3953339721543604">
        <stand>1.9232941231933906e-06 7.956849553701249e-06 0.0 4.1298734731180895e-05 8.442090945970158e-05 0.00013260771443573743 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.11476570381607284 3.245234738291663e-05 3.4789448703522134e-05 0.1269968125865831 0.13383546174099364 0.00011249261384373335 2.8462327186431603e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="0.00012672942735807467" sigma-channel="0.20632350541869368" sigma-noise="0.3000860077708409" total="0.36417168617074924">
        <stand>1.4252331590527977e-06 1.6535569447774494e-05 0.0 3.981480338254885e-05 5.910091628657059e-08 0.00011724999426862012 2.126283599816614e-05 0.0</stand>
        <channel-parameters>0.11071505926291172 7.905257310414643e-05 0.17410211277661589 9.14137630433025e-05 3.164628078956555e-05 1.5819722242244878e-05 5.4862100761947794e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00020838265393392913" sigma-channel="0.17196484092511222" sigma-noise="0.2990159518136188" total="0.3449383848990048">
        <stand>2.5459939940672213e-06 7.958349977035381e-06 0.0 4.129346353684155e-05 8.440305727071504e-05 0.0001294508551017485 0.0001332927715470232 0.0</stand>
        <channel-parameters>0.08990967378870335 6.315683427029707e-05 4.195766952223549e-05 0.10655761874014603 0.10066584514185208 0.00010610137069802866 3.971374859076292e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0001251134417755505" sigma-channel="0.17058192174501244" sigma-noise="0.34422809656423803" total="0.3841759885050512">
        <stand>2.7249562998547042e-06 1.654133413091399e-05 0.0 3.977612460675102e-05 6.408444353831134e-08 1.4105128377916506e-05 0.00011658144513237177 0.0</stand>
        <channel-parameters>0.09186824589103759 7.701885914489016e-05 0.14373028461747417 1.691365783906781e-05 9.481321578861091e-05 8.635257417261285e-05 6.528080136827624e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00021155729960835678" sigma-channel="0.2172816230729047" sigma-noise="0.3302689828720116" total="0.39533397214127697">
        <stand>1.9232941231933906e-06 7.963014480684367e-06 0.0 4.133075190124763e-05 8.435552454405052e-05 0.00013263115509464196 0.00013518237119577675 0.0</stand>
        <channel-parameters>0.11476570381607284 3.248771210018318e-05 3.4789448703522134e-05 0.1269968125865831 0.13383546174099364 0.00011247311097655464 2.8465114054242243e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00014713554260673776" sigma-channel="0.20632352408214585" sigma-noise="0.3000860077708409" total="0.36417170441755203">
        <stand>1.4252331590527977e-06 1.6543839294506663e-05 0.0 3.9771854440902853e-05 2.8608675815794174e-08 2.1523892664725603e-06 0.0001406652195332588 0.0</stand>
        <channel-parameters>0.11071505926291172 7.910079235792135e-05 0.17410211277661589 9.14137630433025e-05 3.164628078956555e-05 0.00010465606292370772 1.0071112686691267e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="0.12402920550534713" sigma-channel="0.21109419772672816" sigma-noise="0.2990159518136188" total="0.3864641556097836">
        <stand>7.651089236081012e-07 1.1690556285707246e-05 0.12341363262625563 2.8134352423571664e-05 3.489662669046702e-21 9.446852848824106e-05 8.082740526506629e-21 0.012341363262625558</stand>
        <channel-parameters>0.08990967378870333 0.09410586073384361 0.0987809760025195 0.07530272745514857 0.07118187984236714 2.7777799813321163e-21 0.08441596915604584</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="0.25406800939629504" sigma-channel="0.20969948469613586" sigma-noise="0.34422809656423803" total="0.4764634400923739">
        <stand>1.989237158272112e-06 8.876251861589336e-09 1.1614505611999094e-05 2.136148117943584e-08 6.996916624443234e-22 0.2540680091203782 6.996916624443234e-22 1.1614505611999107e-06</stand>
        <channel-parameters>0.09186824589103758 5.861141649799416e-05 7.714683393845052e-05 0.10432886149647361 0.1040330799424022 5.18265802165846e-22 0.11758697558974815</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="0.12395903078894649" sigma-channel="0.24285619540183315" sigma-noise="0.3302689828720116" total="0.4282786172650947">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.12334383672325745 2.8118508181350178e-05 3.642167207282676e-21 3.615646663061832e-05 3.642167207282676e-21 0.012334383672325745</stand>
        <channel-parameters>0.11476570381607284 0.09709611931849664 0.12519623300424196 0.08981746718632519 0.09469120771585578 1.1195764460120503e-21 0.06060205852144532</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="0.2540949869460732" sigma-channel="0.23924132112745028" sigma-noise="0.3000860077708409" total="0.46027414025314745">
        <stand>3.0742522461906894e-07 3.9625500035055585e-09 0.00012392636914212817 9.536225271932573e-09 3.788784621799982e-21 0.2540949564232003 8.042932356599445e-22 1.2392636914212817e-05</stand>
        <channel-parameters>0.11071505926291172 4.403378719226348e-05 4.171466896894806e-05 0.12444502928064013 0.12392140152136573 5.98400683265116e-22 0.1188928199701344</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="0.12402913355381114" sigma-channel="0.21099201489750943" sigma-noise="0.2990159518136188" total="0.3864083277565642">
        <stand>7.651089236081012e-07 1.169055628570725e-05 0.12341358332824341 2.8134352423571664e-05 5.786201597776666e-21 5.801634579321708e-05 3.489662669046702e-21 0.012341358332824336</stand>
        <channel-parameters>0.08990967378870333 0.0939890308800296 0.0987809760025195 0.07530272745514857 0.07118187984236714 9.497294023577673e-22 0.0842905747036092</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="0.2537561886506863" sigma-channel="0.20961858961994542" sigma-noise="0.34422809656423803" total="0.4762616285793095">
        <stand>1.989237158272112e-06 8.876251861588818e-09 0.0001757928911484194 2.136148117943584e-08 3.893386195015603e-21 0.25375612714256396 3.893386195015603e-21 1.7579289114841943e-05</stand>
        <channel-parameters>0.09186824589103758 8.981301627344566e-05 7.714683393845052e-05 0.10432886149647361 0.1040330799424022 2.8838544573364217e-21 0.1174426303762584</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="0.12395907419716773" sigma-channel="0.24278072648062335" sigma-noise="0.3302689828720116" total="0.42823583954824623">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.1233438689564261 2.8118508181350178e-05 3.642167207282676e-21 6.354472711160041e-05 3.642167207282676e-21 0.012334386895642608</stand>
        <channel-parameters>0.11476570381607284 0.09696417949651132 0.12519623300424196 0.08981746718632519 0.09469120771585578 3.0303202472059494e-21 0.060510852611103096</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="0.2537644983061847" sigma-channel="0.23916451853068235" sigma-noise="0.3000860077708409" total="0.46005184445282243">
        <stand>3.0742522461906894e-07 3.9625500035053e-09 4.026343373091411e-05 9.53622527192951e-09 8.042932356599445e-22 0.25376449507986626 8.042932356599445e-22 4.026343373091413e-06</stand>
        <channel-parameters>0.11071505926291172 2.286245048006477e-05 4.171466896894806e-05 0.12444502928064013 0.12392140152136573 5.98400683265116e-22 0.11873820466024769</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="0.4961166950306515" sigma-channel="0.532945966754701" sigma-noise="0.2990159518136188" total="0.7871300515208676">
        <stand>7.651089236081011e-07 1.1690556285707246e-05 0.4936544565574176 2.8134352423571664e-05 1.7941710380702838e-22 0.0003231958399104283 1.7941710380702838e-22 0.049365445655741746</stand>
        <channel-parameters>0.08990967378870336 0.37624819815465343 0.0987809760025195 0.07530272745514854 0.07118187984236712 5.626968188405419e-21 0.3374757849455284</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="1.0158042561166383" sigma-channel="0.5011694039414085" sigma-noise="0.34422809656423803" total="1.1838589614712987">
        <stand>1.989237158272112e-06 8.87625186158891e-09 0.0002927275543442406 2.1361481179435218e-08 2.7987666497772936e-21 1.0158042135147916 2.7987666497772936e-21 2.9272755434424055e-05</stand>
        <channel-parameters>0.09186824589103758 0.0002812480656551539 7.71468339384505e-05 0.10432886149647357 0.10403307994240217 2.073063208663384e-21 0.47013138453875797</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="0.4958361713851423" sigma-channel="0.505235707822433" sigma-noise="0.3302689828720116" total="0.7811493009406231">
        <stand>1.2204331998208916e-06 1.1683972590347712e-05 0.4933753952431664 2.8118508181350178e-05 5.382513114210852e-21 0.0001857082572439464 5.382513114210852e-21 0.04933753952431662</stand>
        <channel-parameters>0.11476570381607284 0.38818656754100866 0.1251962330042419 0.08981746718632519 0.09469120771585578 4.4783057840482014e-21 0.2422714252202679</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="1.0158841646025563" sigma-channel="0.5186987856487322" sigma-noise="0.3000860077708409" total="1.1794577899117646">
        <stand>3.074252246190689e-07 3.962550003505522e-09 0.0002494188185314784 9.536225271932158e-09 5.968982772280076e-21 1.0158841336778002 1.375904914820149e-21 2.494188185314783e-05</stand>
        <channel-parameters>0.11071505926291172 0.00014437814370075588 4.171466896894807e-05 0.12444502928064013 0.12392140152136573 1.0236844034385464e-21 0.47533935691570756</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="0.49611662308029175" sigma-channel="0.532784087249781" sigma-noise="0.2990159518136188" total="0.7870204106388721">
        <stand>7.651089236081011e-07 1.169055628570725e-05 0.4936544072605785 2.8134352423571664e-05 4.7724949612669555e-21 0.00028674365721540433 4.7724949612669555e-21 0.04936544072605783</stand>
        <channel-parameters>0.08990967378870336 0.37613136830083954 0.0987809760025195 0.07530272745514854 0.07118187984236712 3.798917609431069e-21 0.33735039049309173</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="1.0154924353541124" sigma-channel="0.5010340191810406" sigma-noise="0.34422809656423803" total="1.1835340962990344">
        <stand>1.989237158272112e-06 8.876251861589169e-09 0.0004569020326974335 2.136148117943675e-08 1.0980466922602488e-20 1.0154923315369773 6.38738906514256e-21 4.569020326974334e-05</stand>
        <channel-parameters>0.09186824589103758 0.00031244966543060544 7.71468339384505e-05 0.10432886149647357 0.10403307994240217 4.731177310341151e-21 0.46998703932526825</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="0.49583621479259393" sigma-channel="0.5050906042290416" sigma-noise="0.3302689828720116" total="0.7810554854987057">
        <stand>1.2204331998208916e-06 1.1683972590347712e-05 0.4933754274755679 2.8118508181350178e-05 7.894352567509249e-22 0.00021309651772492854 1.5071036719790386e-21 0.04933754274755678</stand>
        <channel-parameters>0.11476570381607284 0.3880546277190232 0.1251962330042419 0.08981746718632519 0.09469120771585578 6.568181816604028e-22 0.24218021930992575</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="1.0155536759469745" sigma-channel="0.5185570932793134" sigma-noise="0.3000860077708409" total="1.179110825910586">
        <stand>3.074252246190689e-07 3.962550003505263e-09 8.523292311337789e-05 9.536225271929097e-09 3.217172942639778e-21 1.0155536723344663 3.217172942639778e-21 8.523292311337785e-06</stand>
        <channel-parameters>0.11071505926291172 0.00012320680698855714 4.171466896894807e-05 0.12444502928064013 0.12392140152136573 2.393602733060464e-21 0.4751847416058208</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="1.4883500097476137" sigma-channel="1.5254948972341287" sigma-noise="0.2990159518136188" total="2.1521456671057586">
        <stand>7.651089236081009e-07 1.169055628570725e-05 1.4809633203704076 2.8134352423571675e-05 9.150272294158448e-21 0.0009331353370362607 9.257922556442665e-21 0.14809633203704076</stand>
        <channel-parameters>0.08990967378870335 1.1286277646101464 0.09878097600251955 0.07530272745514853 0.07118187984236711 7.369328896490346e-21 1.0123019603841483</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="3.047100938641426" sigma-channel="1.4208984697185156" sigma-noise="0.34422809656423803" total="3.3796848335284335">
        <stand>1.989237158272111e-06 8.87625186158993e-09 0.0010423738127908382 2.136148117943369e-08 2.3506443990967705e-22 3.0471007585665597 1.3414231901822357e-22 0.00010423738127908381</stand>
        <channel-parameters>0.09186824589103758 0.0008749457967409131 7.71468339384505e-05 0.10432886149647357 0.10403307994240217 9.936001856517548e-23 1.4102498084027841</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="1.4875085545646813" sigma-channel="1.389207436148639" sigma-noise="0.3302689828720116" total="2.061954558568422">
        <stand>1.2204331998208914e-06 1.1683972590347705e-05 1.4801262179651737 2.8118508181350175e-05 9.150272294158448e-21 0.0005845130322128212 9.257922556442665e-21 0.1480126217965173</stand>
        <channel-parameters>0.11476570381607287 1.1644277628010402 0.12519623300424199 0.08981746718632518 0.09469120771585576 9.13574379945833e-21 0.7267230697504616</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="3.0473219962200684" sigma-channel="1.4408982158432946" sigma-noise="0.3000860077708409" total="3.384141047463432">
        <stand>3.0742522461906883e-07 3.962550003504585e-09 0.0005840538876120435 9.536225271933955e-09 9.654882898615716e-22 3.0473219396900673 1.1807888144300056e-21 5.8405388761204334e-05</stand>
        <channel-parameters>0.11071505926291168 0.0004119630943900688 4.171466896894806e-05 0.12444502928064005 0.12392140152136565 8.785164440267232e-22 1.4258634554372362</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="1.4883499378073157" sigma-channel="1.525325251192939" sigma-noise="0.2990159518136188" total="2.1520253713041693">
        <stand>7.651089236081009e-07 1.169055628570725e-05 1.4809632710835805 2.8134352423571675e-05 1.0872676490705921e-20 0.0008966831543412367 1.1410927802127005e-20 0.148096327108358</stand>
        <channel-parameters>0.08990967378870335 1.1285109347563322 0.09878097600251955 0.07530272745514853 0.07118187984236711 8.054847863605726e-21 1.0121765659317117</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="3.0467891178655564" sigma-channel="1.4207552259406198" sigma-noise="0.34422809656423803" total="3.3793434751806144">
        <stand>1.989237158272111e-06 8.876251861589796e-09 0.0012065149483341839 2.1361481179432898e-08 2.314901147947714e-21 3.0467888765887463 3.906527096173345e-22 0.00012065149483341835</stand>
        <channel-parameters>0.09186824589103758 0.0009061473965163647 7.71468339384505e-05 0.10432886149647357 0.10403307994240217 2.8935880014748594e-22 1.4101054631892944</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="1.4875085979655542" sigma-channel="1.3890491332978638" sigma-noise="0.3302689828720116" total="2.061847939297248">
        <stand>1.2204331998208914e-06 1.1683972590347705e-05 1.4801262501910288 2.8118508181350188e-05 8.719671245021581e-21 0.0006119012926938036 9.79617386786375e-21 0.14801262501910284</stand>
        <channel-parameters>0.11476570381607287 1.1642958229790554 0.12519623300424199 0.08981746718632518 0.09469120771585576 8.150516526967726e-21 0.7266318638401191</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="3.046991507569065" sigma-channel="1.4407452081096266" sigma-noise="0.3000860077708409" total="3.383778304491696">
        <stand>3.0742522461906883e-07 3.962550003504693e-09 0.00041990133732252514 9.536225271935387e-09 3.286697070365002e-21 3.046991478346732 3.286697070365002e-21 4.1990133732252515e-05</stand>
        <channel-parameters>0.11071505926291168 0.00039079175767787013 4.171466896894806e-05 0.12444502928064005 0.12392140152136565 2.445329247333643e-21 1.425708840127349</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="2.9766999828726672" sigma-channel="3.0368214913024643" sigma-noise="0.2990159518136188" total="4.2629142728314005">
        <stand>7.651089236081009e-07 1.169055628570725e-05 2.9619266160805036 2.8134352423571668e-05 1.0119124654716402e-20 0.0018480445827250098 9.257922556442665e-21 0.2961926616080503</stand>
        <channel-parameters>0.08990967378870338 2.257197114293386 0.09878097600251948 0.07530272745514857 0.07118187984236714 7.369328896490346e-21 2.0245412235420783</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="6.094045965237318" sigma-channel="2.8257673751693506" sigma-noise="0.34422809656423803" total="6.726131909757714">
        <stand>1.989237158272112e-06 8.8762518615897e-09 0.002166874469345897 2.1361481179433974e-08 1.507944689653134e-21 6.094045576144214 2.6920975747795215e-21 0.0002166874469345897</stand>
        <channel-parameters>0.09186824589103756 0.0017654923933695522 7.71468339384505e-05 0.10432886149647355 0.10403307994240214 1.99405278637697e-21 2.8204274441988235</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="2.9750171302781245" sigma-channel="2.7534546991168534" sigma-noise="0.3302689828720116" total="4.067101831351692">
        <stand>1.2204331998208919e-06 1.1683972590347705e-05 2.960252452054324 2.811850818135017e-05 9.903824130147969e-21 0.0011827201946661334 8.396720458168929e-21 0.2960252452054323</stand>
        <channel-parameters>0.11476570381607282 2.3287895556910883 0.12519623300424187 0.08981746718632515 0.09469120771585574 8.419214874010617e-21 1.4534005365457519</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="6.094478746430992" sigma-channel="2.859196919804629" sigma-noise="0.3000860077708409" total="6.738525790481119">
        <stand>3.0742522461906894e-07 3.962550003504706e-09 0.0010859752201732202 9.536225271934815e-09 5.853483011704301e-22 6.094478648708467 1.2312498748757322e-21 0.000108597522017322</stand>
        <channel-parameters>0.11071505926291177 0.0008133405204240382 4.171466896894806e-05 0.12444502928064015 0.12392140152136576 9.16059881805643e-22 2.851649603219528</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="2.976699910966334" sigma-channel="3.0366510584713877" sigma-noise="0.2990159518136188" total="4.26279281109244">
        <stand>7.651089236081009e-07 1.1690556285707248e-05 2.961926566827472 2.8134352423571675e-05 1.1195627277558573e-20 0.0018115924000299856 1.0334425179284836e-20 0.29619265668274714</stand>
        <channel-parameters>0.08990967378870338 2.257080284439571 0.09878097600251948 0.07530272745514857 0.07118187984236714 7.54070863826919e-21 2.024415829089642</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="6.093734144419409" sigma-channel="2.825623322410438" sigma-noise="0.34422809656423803" total="6.725788873097118">
        <stand>1.989237158272112e-06 8.876251861589773e-09 0.002330903052904147 2.1361481179433543e-08 3.0133663262839818e-21 6.093733694166398 1.6139129165891602e-21 0.00023309030529041465</stand>
        <channel-parameters>0.09186824589103756 0.0017966939931450038 7.71468339384505e-05 0.10432886149647355 0.10403307994240214 1.195434956906406e-21 2.820283098985333</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="2.9750171736567905" sigma-channel="2.753294965712613" sigma-noise="0.3302689828720116" total="4.0669937242167675">
        <stand>1.2204331998208919e-06 1.1683972590347707e-05 2.960252484258082 2.8118508181350185e-05 8.396720458168929e-21 0.0012101084551471158 7.750818884463627e-21 0.2960252484258081</stand>
        <channel-parameters>0.11476570381607282 2.328657615869102 0.12519623300424187 0.08981746718632515 0.09469120771585574 6.448760329029409e-21 1.4533093306354095</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="6.0941482577986275" sigma-channel="2.8590427067046766" sigma-noise="0.3000860077708409" total="6.738161455386113">
        <stand>3.0742522461906894e-07 3.962550003504851e-09 0.0009219352296959174 9.536225271935677e-09 1.1908810265191511e-21 6.094148187365133 1.406181551087585e-21 9.21935229695917e-05</stand>
        <channel-parameters>0.11071505926291177 0.00079216918371184 4.171466896894806e-05 0.12444502928064015 0.12392140152136576 1.0462104661058982e-21 2.8514949879096414</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="0.12402895118365524" sigma-channel="0.2111025888997562" sigma-noise="0.2990159518136188" total="0.3864686574754819">
        <stand>7.651089236081008e-07 1.169055628570725e-05 0.12341337956663287 2.8134352423571664e-05 3.489662669046702e-21 9.446852848826304e-05 2.1987440479578665e-17 0.012341337956663286</stand>
        <channel-parameters>0.08990967378870333 0.09412468194233663 0.0987809760025195 0.07530272745514857 0.07118187984236714 1.7498400056490584e-17 0.08441596915604584</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="0.2540680093963013" sigma-channel="0.20969948972178726" sigma-noise="0.34422809656423803" total="0.47646344230425003">
        <stand>1.989237158272112e-06 8.87625186159089e-09 1.1614639797280152e-05 2.1361481179440442e-08 3.893386195015603e-21 0.2540680091203782 1.448724780555734e-20 1.1614639797280135e-06</stand>
        <channel-parameters>0.09186824589103758 7.445167009918886e-05 7.714683393846812e-05 0.10432886149647361 0.1040330799424022 1.0730791158626994e-20 0.11758697558974815</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="0.12395928531481995" sigma-channel="0.24286080643612823" sigma-noise="0.3302689828720116" total="0.4282813056460445">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.12334408998598584 2.8118508181350178e-05 3.642167207282676e-21 3.615646663059633e-05 2.2003695669183582e-17 0.012334408998598579</stand>
        <channel-parameters>0.11476570381607284 0.09710765183272077 0.12519623300424196 0.08981746718632519 0.09469120771585579 1.8305388373701907e-17 0.06060205852144532</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="0.2540949869459858" sigma-channel="0.23924131795305217" sigma-noise="0.3000860077708409" total="0.46027413860311045">
        <stand>3.0742522461906873e-07 3.962550003503488e-09 0.00012392619183935796 9.53622527192338e-09 8.042932356599445e-22 0.2540949564232003 1.4592401296621584e-20 1.2392619183935792e-05</stand>
        <channel-parameters>0.11071505926291172 2.0495854038888637e-05 4.171466896892675e-05 0.12444502928064013 0.12392140152136573 1.0856864784163196e-20 0.1188928199701344</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="0.12402887923207329" sigma-channel="0.21098363142778692" sigma-noise="0.2990159518136188" total="0.38640366852946006">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.12341333026862066 2.8134352423571664e-05 1.0379279455236593e-20 5.8016345793239035e-05 2.195059717731189e-17 0.012341333026862064</stand>
        <channel-parameters>0.08990967378870333 0.0939702096715366 0.0987809760025195 0.07530272745514857 0.07118187984236714 1.7470900748757653e-17 0.08429057470360919</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="0.25375618865078015" sigma-channel="0.20961858343154316" sigma-noise="0.34422809656423803" total="0.4762616258556378">
        <stand>1.989237158272112e-06 8.876251861591407e-09 0.0001757930253337005 2.1361481179438907e-08 6.996916624443234e-22 0.25375612714256396 1.7680478026287715e-20 1.7579302533370042e-05</stand>
        <channel-parameters>0.09186824589103758 7.397276267228484e-05 7.714683393846812e-05 0.10432886149647361 0.1040330799424022 1.3096035895238011e-20 0.1174426303762584</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="0.12395932872301857" sigma-channel="0.24277612074069307" sigma-noise="0.3302689828720116" total="0.42823330209907084">
        <stand>1.2204331998208916e-06 1.1683972590347709e-05 0.12334412221915449 2.8118508181350178e-05 8.235245064742603e-21 6.354472711157847e-05 2.1966529416129955e-17 0.012334412221915449</stand>
        <channel-parameters>0.11476570381607284 0.09695264698228716 0.12519623300424196 0.08981746718632519 0.09469120771585579 1.8274465672263054e-17 0.060510852611103096</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="0.2537644983062131" sigma-channel="0.23916452193901389" sigma-noise="0.3000860077708409" total="0.4600518462247079">
        <stand>3.0742522461906873e-07 3.962550003503229e-09 4.0263611033684354e-05 9.536225271926442e-09 3.788784621799982e-21 0.25376449507986626 1.2987441714021234e-20 4.0263611033684375e-06</stand>
        <channel-parameters>0.11071505926291172 4.640038363340543e-05 4.171466896892675e-05 0.12444502928064013 0.12392140152136573 9.662761852223325e-21 0.11873820466024769</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="0.4961156777437759" sigma-channel="0.5329592542830136" sigma-noise="0.2990159518136188" total="0.7871384070594424">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.49365344431892655 2.8134352423571664e-05 4.7724949612669555e-21 0.00032319583991051627 8.790322112158712e-17 0.04936534443189265</stand>
        <channel-parameters>0.08990967378870336 0.37626701936314644 0.0987809760025195 0.07530272745514854 0.07118187984236712 6.997300609365857e-17 0.3374757849455284</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="1.0158042561167946" sigma-channel="0.5011694130810276" sigma-noise="0.34422809656423803" total="1.1838589653405571">
        <stand>1.989237158272112e-06 8.876251861590984e-09 0.0002927280910853648 2.136148117944443e-08 1.0980466922602488e-20 1.0158042135147916 3.967378229134459e-20 2.9272809108536478e-05</stand>
        <channel-parameters>0.09186824589103758 0.00029708831925639935 7.714683393846811e-05 0.10432886149647357 0.10403307994240217 2.9386607998652536e-20 0.47013138453875797</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="0.4958371894886367" sigma-channel="0.5052445686259845" sigma-noise="0.3302689828720116" total="0.7811556782443309">
        <stand>1.2204331998208914e-06 1.1683972590347712e-05 0.49337640829407986 2.8118508181350178e-05 3.803642600709002e-21 0.00018570825724385846 8.79706460691978e-17 0.049337640829407975</stand>
        <channel-parameters>0.11476570381607284 0.38819810005523264 0.1251962330042419 0.08981746718632519 0.09469120771585578 7.318865287498081e-17 0.24227142522026787</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="1.0158841646023804" sigma-channel="0.5186987796310856" sigma-noise="0.3000860077708409" total="1.1794577872651886">
        <stand>3.0742522461906873e-07 3.96255000350319e-09 0.00024941810932039736 9.53622527192601e-09 3.217172942639778e-21 1.0158841336778002 6.309097328164892e-20 2.494181093203974e-05</stand>
        <channel-parameters>0.11071505926291172 0.00012084021054732975 4.171466896892675e-05 0.12444502928064013 0.12392140152136573 4.6940195249338347e-20 0.47533935691570756</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="0.4961156057933704" sigma-channel="0.5327708001448774" sigma-noise="0.2990159518136188" total="0.7870107745372614">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.49365339502208766 2.8134352423571664e-05 4.7724949612669555e-21 0.0002867436572154922 8.78614887032416e-17 0.04936533950220874</stand>
        <channel-parameters>0.08990967378870336 0.3761125470923464 0.0987809760025195 0.07530272745514854 0.07118187984236712 6.993058960756831e-17 0.33735039049309173</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="1.0154924353543562" sigma-channel="0.5010340095533009" sigma-noise="0.34422809656423803" total="1.1835340922234632">
        <stand>1.989237158272112e-06 8.876251861590984e-09 0.0004569025694385576 2.1361481179439837e-08 2.7987666497772936e-21 1.0154923315369773 4.326051241694314e-20 4.569025694385577e-05</stand>
        <channel-parameters>0.09186824589103758 0.00029660941182949534 7.714683393846811e-05 0.10432886149647357 0.10403307994240217 3.2043307491915515e-20 0.46998703932526825</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="0.4958372328960659" sigma-channel="0.5050817440003444" sigma-noise="0.3302689828720116" total="0.7810504021481393">
        <stand>1.2204331998208914e-06 1.1683972590347712e-05 0.49337644052648144 2.8118508181350178e-05 5.382513114210852e-21 0.00021309651772484067 8.792762184770487e-17 0.049337644052648136</stand>
        <channel-parameters>0.11476570381607284 0.3880430952047991 0.1251962330042419 0.08981746718632519 0.09469120771585578 7.315091568490724e-17 0.24218021930992575</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="1.0155536759469146" sigma-channel="0.518557099406027" sigma-noise="0.3000860077708409" total="1.1791108286049807">
        <stand>3.0742522461906873e-07 3.962550003503707e-09 8.523221390229692e-05 9.53622527192601e-09 5.968982772280076e-21 1.0155536723344663 6.126421280870743e-20 8.523221390229689e-06</stand>
        <channel-parameters>0.11071505926291172 0.00014674474014184652 4.171466896892675e-05 0.12444502928064013 0.12392140152136573 4.558107065807787e-20 0.4751847416058209</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="1.4883469578869342" sigma-channel="1.5255088220389095" sigma-noise="0.2990159518136188" total="2.15215342682831">
        <stand>7.651089236081007e-07 1.169055628570725e-05 1.4809602836549347 2.8134352423571675e-05 1.0765026228421704e-20 0.0009331353370365245 2.6365863714043866e-16 0.14809602836549343</stand>
        <channel-parameters>0.08990967378870335 1.1286465858186394 0.09878097600251955 0.07530272745514853 0.07118187984236711 2.0987154609250297e-16 1.0123019603841488</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="3.0471009386419823" sigma-channel="1.4208984795607524" sigma-noise="0.34422809656423803" total="3.3796848376668414">
        <stand>1.9892371582721117e-06 8.876251861592137e-09 0.0010423754230142114 2.136148117943821e-08 2.314901147947714e-21 3.0471007585665597 1.3839450437845014e-19 0.00010423754230142112</stand>
        <channel-parameters>0.09186824589103758 0.0008907860503422944 7.714683393846812e-05 0.10432886149647357 0.10403307994240217 1.0250963771166781e-19 1.4102498084027837</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="1.4875116088751488" sigma-channel="1.389217102667236" sigma-noise="0.3302689828720116" total="2.0619632746314362">
        <stand>1.2204331998208912e-06 1.1683972590347709e-05 1.4801292571179145 2.8118508181350185e-05 1.0872676490705921e-20 0.0005845130322125576 2.6386898575294197e-16 0.14801292571179134</stand>
        <channel-parameters>0.11476570381607287 1.1644392953152647 0.12519623300424199 0.08981746718632518 0.09469120771585578 2.1954132794313019e-16 0.7267230697504615</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="3.0473219962196563" sigma-channel="1.4408982093058837" sigma-noise="0.3000860077708409" total="3.3841410446795646">
        <stand>3.074252246190687e-07 3.962550003502523e-09 0.0005840517599788005 9.536225271928929e-09 3.286697070365002e-21 3.0473219396900673 1.8688789884842132e-19 5.8405175997880035e-05</stand>
        <channel-parameters>0.11071505926291168 0.00038842516123650594 4.1714668968926756e-05 0.12444502928064005 0.12392140152136565 1.3904611080449345e-19 1.4258634554372358</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="1.4883468859465903" sigma-channel="1.525311326386145" sigma-noise="0.2990159518136188" total="2.152013390931334">
        <stand>7.651089236081007e-07 1.169055628570725e-05 1.4809602343681076 2.8134352423571675e-05 9.257922556442665e-21 0.0008966831543415004 2.6360610381244393e-16 0.14809602343681072</stand>
        <channel-parameters>0.08990967378870335 1.1284921135478394 0.09878097600251955 0.07530272745514853 0.07118187984236711 2.0982647322041516e-16 1.0121765659317117</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="3.0467891178662003" sigma-channel="1.4207552159261234" sigma-noise="0.34422809656423803" total="3.3793434709708663">
        <stand>1.9892371582721117e-06 8.876251861592089e-09 0.001206516558557556 2.1361481179438424e-08 2.3506443990967705e-22 3.0467888765887463 1.3929123947345442e-19 0.0001206516558557556</stand>
        <channel-parameters>0.09186824589103758 0.0008903071429153904 7.714683393846812e-05 0.10432886149647357 0.10403307994240217 1.0317385476367483e-19 1.4101054631892942</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="1.4875116522759995" sigma-channel="1.3890394668015251" sigma-noise="0.3302689828720116" total="2.061843630597736">
        <stand>1.2204331998208912e-06 1.1683972590347705e-05 1.48012928934377 2.8118508181350178e-05 1.0011474392432185e-20 0.00061190129269354 2.638181748291438e-16 0.1480129289343769</stand>
        <channel-parameters>0.11476570381607287 1.1642842904648307 0.12519623300424199 0.08981746718632518 0.09469120771585578 2.1949439529851336e-16 0.7266318638401192</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="3.0469915075687686" sigma-channel="1.440745214686395" sigma-noise="0.3000860077708409" total="3.3837783072916854">
        <stand>3.074252246190687e-07 3.9625500035025715e-09 0.00041989920968928243 9.5362252719285e-09 9.654882898615716e-22 3.046991478346732 1.8429399008709244e-19 4.198992096892822e-05</stand>
        <channel-parameters>0.11071505926291168 0.0004143296908310227 4.1714668968926756e-05 0.12444502928064005 0.12392140152136565 1.3711614345617087e-19 1.4257088401273492</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="2.9766938791512842" sigma-channel="3.0368354806847466" sigma-noise="0.2990159518136188" total="4.262919976537383">
        <stand>7.651089236081005e-07 1.1690556285707248e-05 2.961920542649558 2.8134352423571675e-05 1.0334425179284836e-20 0.0018480445827255374 5.272806731917006e-16 0.2961920542649556</stand>
        <channel-parameters>0.08990967378870338 2.257215935501879 0.09878097600251948 0.07530272745514857 0.07118187984236714 4.197160141858049e-16 2.024541223542078</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="6.094045965238474" sigma-channel="2.8257673851104754" sigma-noise="0.34422809656423803" total="6.7261319139352045">
        <stand>1.989237158272113e-06 8.876251861592028e-09 0.0021668776897926425 2.1361481179438566e-08 3.0133663262839818e-21 6.094045576144214 2.817292517017462e-19 0.00021668776897926418</stand>
        <channel-parameters>0.09186824589103756 0.0017813326469711364 7.714683393846812e-05 0.10432886149647355 0.10403307994240214 2.0867854294091657e-19 2.8204274441988244</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="2.9750232388990483" sigma-channel="2.7534644529790153" sigma-noise="0.3302689828720116" total="4.067112903136048">
        <stand>1.2204331998208919e-06 1.168397259034771e-05 2.960258530359804 2.8118508181350175e-05 1.0549725703853269e-20 0.001182720194665606 5.277056764271987e-16 0.29602585303598045</stand>
        <channel-parameters>0.11476570381607282 2.328801088205312 0.12519623300424187 0.08981746718632513 0.09469120771585575 4.390547112581679e-16 1.4534005365457519</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="6.094478746430227" sigma-channel="2.859196913205804" sigma-noise="0.3000860077708409" total="6.738525787680506">
        <stand>3.074252246190688e-07 3.9625500035025715e-09 0.001085970964906734 9.536225271929074e-09 1.1908810265191511e-21 6.094478648708467 3.6709832761894335e-19 0.00010859709649067342</stand>
        <channel-parameters>0.11071505926291177 0.0007898025872702703 4.171466896892674e-05 0.12444502928064015 0.12392140152136576 2.731241297739006e-19 2.8516496032195278</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="2.976693807244905" sigma-channel="3.036637069080268" sigma-noise="0.2990159518136188" total="4.262778583370426">
        <stand>7.651089236081005e-07 1.1690556285707248e-05 2.961920493396527 2.8134352423571668e-05 1.0980326752990138e-20 0.0018115924000305132 5.272337376773447e-16 0.29619204933965265</stand>
        <channel-parameters>0.08990967378870338 2.257061463231079 0.09878097600251948 0.07530272745514857 0.07118187984236714 4.1967933892106426e-16 2.0244158290896417</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="6.093734144420654" sigma-channel="2.8256233123826924" sigma-noise="0.34422809656423803" total="6.72578886888541">
        <stand>1.989237158272113e-06 8.876251861591832e-09 0.0023309062733508925 2.1361481179438712e-08 1.507944689653134e-21 6.093733694166398 2.812083463798533e-19 0.00023309062733508918</stand>
        <channel-parameters>0.09186824589103756 0.001780853739544232 7.714683393846812e-05 0.10432886149647355 0.10403307994240214 2.0829270525126887e-19 2.820283098985333</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="2.975023282277691" sigma-channel="2.753285211850974" sigma-noise="0.3302689828720116" total="4.066991589484653">
        <stand>1.2204331998208919e-06 1.1683972590347705e-05 2.9602585625635625 2.8118508181350175e-05 9.473223081011098e-21 0.0012101084551465883 5.276550808039252e-16 0.2960258562563562</stand>
        <channel-parameters>0.11476570381607282 2.3286460833548785 0.12519623300424187 0.08981746718632513 0.09469120771585575 4.3901583956396235e-16 1.4533093306354095</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="6.094148257797977" sigma-channel="2.8590427133233405" sigma-noise="0.3000860077708409" total="6.738161458193863">
        <stand>3.074252246190688e-07 3.962550003502475e-09 0.0009219309744294313 9.536225271929648e-09 5.853483011704301e-22 6.094148187365133 3.697555229602479e-19 9.219309744294312e-05</stand>
        <channel-parameters>0.11071505926291177 0.0008157071168647869 4.171466896892674e-05 0.12444502928064015 0.12392140152136576 2.7510110463494224e-19 2.8514949879096414</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="0.21827824285146843" sigma-channel="0.21109900677204005" sigma-noise="0.2990159518136188" total="0.4261674804598197">
        <stand>1.318621210892367e-06 1.1683651670633507e-05 0.12339862274560619 2.8117735859818313e-05 2.7647054339764284e-21 0.1796270835723295 9.446852848825204e-05 0.012339862274560617</stand>
        <channel-parameters>0.08990967378870333 0.09407116788158744 0.09872263450026443 0.07530194105890889 0.07126672930073484 7.519717869241917e-05 0.08446397659945246</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="0.2540680469432512" sigma-channel="0.25605182515494584" sigma-noise="0.34422809656423803" total="0.49860414369214323">
        <stand>3.848291369724828e-07 6.195274522036615e-09 6.517838882145082e-05 1.4909473296569733e-08 1.124945240870068e-20 0.0001221814740402188 0.25406800912037814 6.517838882145081e-06</stand>
        <channel-parameters>0.09186824589103758 4.5408645905576674e-05 5.384545438857373e-05 0.10432889018235025 0.10403306670884996 0.1881896950028757 2.118435735276798e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="0.21818793215897542" sigma-channel="0.24287211404328557" sigma-noise="0.3302689828720116" total="0.4644033145521008">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.12338158624713257 2.814030315323385e-05 4.849726227521194e-21 0.1795291773454978 3.615646663062932e-05 0.012338158624713257</stand>
        <channel-parameters>0.11476570381607284 0.09717272103213845 0.1252932740122738 0.08971264011755267 0.09465502965000754 3.008254884046532e-05 0.06055428508443117</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="0.2540949780058475" sigma-channel="0.2807851854910873" sigma-noise="0.3000860077708409" total="0.48317304384547116">
        <stand>2.990965804977739e-06 8.185990066320006e-09 8.625745768984251e-05 1.9700305428860354e-08 3.965117994135328e-21 5.8688885329039956e-05 0.2540949564232003 8.625745768984251e-06</stand>
        <channel-parameters>0.11071505926291172 4.5639995901270184e-05 8.617578718186123e-05 0.12444500284975887 0.12392140459458063 0.18904870611413424 1.3592413379079628e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="0.21799890952416665" sigma-channel="0.21097970151395387" sigma-noise="0.2990159518136188" total="0.42596537235278553">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.12328256039471443 2.8117735859818316e-05 1.8283724234834988e-21 0.17936818186212597 5.8016345793228065e-05 0.012328256039471443</stand>
        <channel-parameters>0.08990967378870333 0.09391263211335932 0.09872263450026443 0.07530194105890889 0.07126672930073484 4.618115251194038e-05 0.08434223622735881</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="0.25375618018588" sigma-channel="0.2558820888242752" sigma-noise="0.34422809656423803" total="0.49835812908774896">
        <stand>3.848291369724828e-07 6.195274522036615e-09 6.526651111717276e-05 1.4909473296569733e-08 4.3598356225107904e-21 0.00015039173079605173 0.25375612714256396 6.526651111717276e-06</stand>
        <channel-parameters>0.09186824589103758 5.818576772027188e-05 5.384545438857373e-05 0.10432889018235025 0.10403306670884996 0.18795868215523326 2.6075574822752514e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="0.21803606536201342" sigma-channel="0.2427959490353701" sigma-noise="0.3302689828720116" total="0.4642921490977931">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 0.12349758323593699 2.814030315323385e-05 4.33642948739866e-21 0.1792639150353085 6.35447271116114e-05 0.012349758323593696</stand>
        <channel-parameters>0.11476570381607284 0.09703799610268694 0.1252932740122738 0.08971264011755267 0.09465502965000754 5.286986077532595e-05 0.06046481344650099</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="0.2537645177092081" sigma-channel="0.2806197178714174" sigma-noise="0.3000860077708409" total="0.48290316686294577">
        <stand>2.990965804977739e-06 8.185990066320522e-09 8.62181179990961e-05 1.9700305428860354e-08 1.6685790654053643e-21 6.299366386198514e-05 0.25376449507986626 8.621811799909609e-06</stand>
        <channel-parameters>0.11071505926291172 9.255685627102078e-05 8.617578718186123e-05 0.12444500284975887 0.12392140459458063 0.18880284019748067 1.4589405040531404e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="0.872693954185072" sigma-channel="0.5329294557276008" sigma-noise="0.2990159518136188" total="1.0653727431712798">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.49342039607503796 2.8117735859818313e-05 2.7204118364740682e-21 0.7181199817240126 0.0003231958399104722 0.04934203960750377</stand>
        <channel-parameters>0.08990967378870336 0.37604686787400743 0.09872263450026443 0.0753019410589089 0.07126672930073484 0.0002572646754989586 0.3376732958396693</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="1.0158043861493709" sigma-channel="0.7721861331509718" sigma-noise="0.34422809656423803" total="1.3215986371115813">
        <stand>3.848291369724828e-07 6.195274522036898e-09 0.00026084573977797125 1.4909473296572407e-08 5.956647846393343e-21 0.0005310412812946245 1.0158042135147916 2.608457397779712e-05</stand>
        <channel-parameters>0.09186824589103758 0.0002008002663443495 5.384545438857373e-05 0.1043288901823503 0.10403306670884999 0.7524122607400393 9.207425561603909e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="0.8725237887643731" sigma-channel="0.5053763144173122" sigma-noise="0.3302689828720116" total="1.0610280779418966">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 0.4937003418520084 2.814030315323386e-05 3.566484377214858e-21 0.7177188159167074 0.00018570825724399038 0.049370034185200834</stand>
        <channel-parameters>0.11476570381607284 0.38848879673437653 0.12529327401227375 0.08971264011755267 0.09465502965000754 0.00015451116326415222 0.24208293288082935</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="1.0158842214769004" sigma-channel="0.7838201004997859" sigma-noise="0.3000860077708409" total="1.3177428859428775">
        <stand>2.9909658049777397e-06 8.185990066321113e-09 0.00034497082075513974 1.9700305428861595e-08 4.377777332891493e-21 0.00024121270911557765 1.0158841336778002 3.4497082075513966e-05</stand>
        <channel-parameters>0.11071505926291172 0.0002529352741597067 8.617578718186125e-05 0.12444500284975887 0.12392140459458063 0.7558260255815566 5.58651410084994e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="0.8724146224298779" sigma-channel="0.5327404433166474" sigma-noise="0.2990159518136188" total="1.065049385152486">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.4933043364862447 2.8117735859818313e-05 7.313489693933995e-21 0.7178610800138091 0.0002867436572154483 0.04933043364862445</stand>
        <channel-parameters>0.08990967378870336 0.37588833210577943 0.09872263450026443 0.0753019410589089 0.07126672930073484 0.00022824864931847972 0.3375515554675757</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="1.0154925193915418" sigma-channel="0.7719610411764516" sigma-noise="0.34422809656423803" total="1.3212274174034728">
        <stand>3.848291369724828e-07 6.19527452203638e-09 0.00026093385997652335 1.4909473296566282e-08 5.956647846393343e-21 0.0005592515380504576 1.015492331536977 2.6093385997652335e-05</stand>
        <channel-parameters>0.09186824589103758 0.0002135773881590447 5.384545438857373e-05 0.1043288901823503 0.10403306670884999 0.7521812478923966 9.696547308603187e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="0.8723719203650169" sigma-channel="0.5052299036345249" sigma-noise="0.3302689828720116" total="1.0608334572472777">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.4938163360802698 2.814030315323386e-05 1.0265934802450687e-21 0.7174535536065181 0.00021309651772497245 0.04938163360802697</stand>
        <channel-parameters>0.11476570381607284 0.38835407180492504 0.12529327401227375 0.08971264011755267 0.09465502965000754 0.00017729847519901287 0.2419934612428992</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="1.015553761180228" sigma-channel="0.7835830349205964" sigma-noise="0.3000860077708409" total="1.3173471169447033">
        <stand>2.9909658049777397e-06 8.185990066320077e-09 0.00034493148200061513 1.9700305428861595e-08 4.377777332891493e-21 0.0002455174876485228 1.0155536723344663 3.4493148200061506e-05</stand>
        <channel-parameters>0.11071505926291172 0.0002998521345294573 8.617578718186125e-05 0.12444500284975887 0.12392140459458063 0.755580159664903 5.6862132669948e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="2.617802521146412" sigma-channel="1.5254133835286943" sigma-noise="0.2990159518136188" total="3.0445338838331186">
        <stand>1.318621210892367e-06 1.1683651670633508e-05 1.480145116850832 2.8117735859818316e-05 1.3792689855165307e-21 2.1541010434618344 0.0009331353370363927 0.1480145116850832</stand>
        <channel-parameters>0.08990967378870335 1.1279820678537944 0.09872263450026443 0.07530194105890892 0.0712667293007348 0.0007427780003163967 1.0128981471469143</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="3.047101291425801" sigma-channel="2.2636745780307184" sigma-noise="0.34422809656423803" total="3.8115012603822622">
        <stand>3.8482913697248305e-07 6.195274522036768e-09 0.0007826253484807961 1.4909473296568813e-08 1.0549725703853269e-20 0.001621334100639707 3.0471007585665606 7.826253484807963e-05</stand>
        <channel-parameters>0.09186824589103758 0.0006151779208477436 5.384545438857372e-05 0.10432889018235023 0.10403306670884993 2.2570057693724754 2.811139843181144e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="2.617419479653605" sigma-channel="1.3896701042021364" sigma-noise="0.3302689828720116" total="2.9818023630064143">
        <stand>1.5676717442356607e-06 1.1693028968888633e-05 1.4812170315631377 2.8140303153233854e-05 3.2124246970214476e-22 2.1528911854399335 0.0005845130322129531 0.14812170315631376</stand>
        <channel-parameters>0.11476570381607287 1.165331665273678 0.12529327401227386 0.08971264011755267 0.09465502965000756 0.00048632080172731723 0.7261593270045579</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="3.0473222041159764" sigma-channel="2.2767176926509785" sigma-noise="0.3000860077708409" total="3.81571325963942">
        <stand>2.99096580497774e-06 8.185990066320651e-09 0.0010348731195161669 1.9700305428859867e-08 1.3348632523242915e-20 0.0007279429058796779 3.0473219396900677 0.00010348731195161666</stand>
        <channel-parameters>0.11071505926291168 0.0008057226828488704 8.617578718186127e-05 0.12444500284975896 0.12392140459458063 2.267232210828017 1.6859241468694324e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="2.617523202851757" sigma-channel="1.5252153015681957" sigma-noise="0.2990159518136188" total="3.044194470306404">
        <stand>1.318621210892367e-06 1.1683651670633508e-05 1.4800290808330157 2.8117735859818316e-05 8.81386522452027e-22 2.153842141751631 0.0008966831543413686 0.14800290808330158</stand>
        <channel-parameters>0.08990967378870335 1.127823532085566 0.09872263450026443 0.07530194105890892 0.0712667293007348 0.0007137619741359178 1.0127764067748206</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="3.0467894246679403" sigma-channel="2.2634442493274034" sigma-noise="0.34422809656423803" total="3.8111151452751897">
        <stand>3.8482913697248305e-07 6.195274522037174e-09 0.0007827134507826872 1.4909473296568506e-08 1.4640435670653516e-20 0.0016495443573955398 3.046788876588746 7.82713450782687e-05</stand>
        <channel-parameters>0.09186824589103758 0.0006279550426624389 5.384545438857372e-05 0.10432889018235023 0.10403306670884993 2.2567747565248326 2.86005201788106e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="2.6172675977870887" sigma-channel="1.3895103841176404" sigma-noise="0.3302689828720116" total="2.9815946047449615">
        <stand>1.5676717442356607e-06 1.1693028968888633e-05 1.4813330022336966 2.814030315323385e-05 2.4723291438174553e-22 2.1526259231297438 0.0006119012926939353 0.1481333002233697</stand>
        <channel-parameters>0.11476570381607287 1.1651969403442266 0.12529327401227386 0.08971264011755267 0.09465502965000756 0.0005091081136621778 0.7260698553666275</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="3.046991743819303" sigma-channel="2.2764728682840967" sigma-noise="0.3000860077708409" total="3.8153032669758327">
        <stand>2.99096580497774e-06 8.185990066320625e-09 0.0010348337887510974 1.9700305428860486e-08 1.1841528851263874e-20 0.0007322476844126233 3.0469914783467313 0.0001034833788751097</stand>
        <channel-parameters>0.11071505926291168 0.0008526395432186211 8.617578718186127e-05 0.12444500284975896 0.12392140459458063 2.266986344911362 1.6958940634838538e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="5.235465359878162" sigma-channel="3.036643203667198" sigma-noise="0.2990159518136188" total="6.059761548138785">
        <stand>1.3186212108923666e-06 1.1683651670633507e-05 2.960232175909663 2.8117735859818316e-05 1.1168714711987518e-21 4.308072636068568 0.0018480445827252733 0.2960232175909662</stand>
        <channel-parameters>0.08990967378870338 2.255884867823475 0.09872263450026443 0.0753019410589089 0.07126672930073484 0.0014710479875425539 2.0257354241077823</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="6.0940466494230865" sigma-channel="4.5172343412689395" sigma-noise="0.34422809656423803" total="7.593504042387046">
        <stand>3.848291369724828e-07 6.1952745220369055e-09 0.0015652947783185217 1.490947329656788e-08 1.5501637768927253e-20 0.0032567733296573306 6.094045576144214 0.0001565294778318522</stand>
        <channel-parameters>0.09186824589103756 0.0012367444026028349 5.3845454388573734e-05 0.10432889018235032 0.10403306670884996 4.51389603232113 5.646735773712256e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="5.234763036418868" sigma-channel="2.7543884206741422" sigma-noise="0.3302689828720116" total="5.924396781145604">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 2.9624920882222434 2.814030315323385e-05 1.934288086814894e-21 4.305649739724771 0.0011827201946663975 0.29624920882222433</stand>
        <channel-parameters>0.11476570381607282 2.3305959680826303 0.12529327401227372 0.08971264011755269 0.09465502965000754 0.0009840352594220649 1.4522739181901512</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="6.094479178080226" sigma-channel="4.539092014275618" sigma-noise="0.3000860077708409" total="7.605003903889462">
        <stand>2.99096580497774e-06 8.185990066320564e-09 0.0020697265601651972 1.9700305428859057e-08 1.2918031474106045e-20 0.0014580382010258286 6.094478648708466 0.00020697265601651968</stand>
        <channel-parameters>0.11071505926291177 0.0016349037958826155 8.617578718186123e-05 0.12444500284975887 0.12392140459458063 4.534341488697706 3.37683325204607e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="5.235186087021924" sigma-channel="3.036444202905232" sigma-noise="0.2990159518136188" total="6.059420541812865">
        <stand>1.3186212108923666e-06 1.1683651670633508e-05 2.960116219458032 2.8117735859818316e-05 4.440573319223953e-22 4.307813734358363 0.0018115924000302493 0.29601162194580327</stand>
        <channel-parameters>0.08990967378870338 2.255726332055247 0.09872263450026443 0.0753019410589089 0.07126672930073484 0.001442031961362075 2.0256136837356884</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="6.093734782665207" sigma-channel="4.517003502668656" sigma-noise="0.34422809656423803" total="7.593116437079634">
        <stand>3.848291369724828e-07 6.195274522036936e-09 0.0015653828202084454 1.490947329656754e-08 1.2056829375832309e-20 0.0032849835864131633 6.093733694166398 0.00015653828202084451</stand>
        <channel-parameters>0.09186824589103756 0.00124952152441753 5.3845454388573734e-05 0.10432889018235032 0.10403306670884996 4.513665019473486 5.695647948412148e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="5.234611109097366" sigma-channel="2.7542272582448506" sigma-noise="0.3302689828720116" total="5.924187611360043">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 2.9626079793714255 2.814030315323384e-05 5.147553801510437e-22 4.305384477414581 0.0012101084551473793 0.2962607979371425</stand>
        <channel-parameters>0.11476570381607282 2.3304612431531786 0.12529327401227372 0.08971264011755269 0.09465502965000754 0.0010068225713569254 1.4521844465522205</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="6.094148717783564" sigma-channel="4.538846422833444" sigma-noise="0.3000860077708409" total="7.6045924977339086">
        <stand>2.99096580497774e-06 8.1859900663205e-09 0.002069687256369331 1.970030542885999e-08 1.2918031474106045e-20 0.0014623429795587739 6.094148187365132 0.00020696872563693303</stand>
        <channel-parameters>0.11071505926291177 0.0016818206562523672 8.617578718186123e-05 0.12444500284975887 0.12392140459458063 4.534095622781051 3.3868031686605153e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="0.21821199462978255" sigma-channel="0.2110906202280242" sigma-noise="0.2990159518136188" total="0.4261293981733302">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.12328256039471443 2.8117735859818313e-05 6.428625212975552e-21 0.1796270835723295 9.44685284882301e-05 0.012328256039471448</stand>
        <channel-parameters>0.08990967378870333 0.09405234667309444 0.09872263450026443 0.07530194105890889 0.07126672930073484 7.519717869240167e-05 0.08446397659945244</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="0.2540680469660995" sigma-channel="0.2560518284540486" sigma-noise="0.34422809656423803" total="0.49860414539799813">
        <stand>3.848291369724828e-07 6.195274522038332e-09 6.526651111719414e-05 1.4909473296572592e-08 4.3598356225107904e-21 0.0001221814740402188 0.25406800912037814 6.526651111719415e-06</stand>
        <channel-parameters>0.09186824589103758 6.124889950677136e-05 5.384545438859133e-05 0.10432889018235025 0.10403306670884996 0.1881896950028757 2.11843573671839e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="0.21825420351615418" sigma-channel="0.2428767284126427" sigma-noise="0.3302689828720116" total="0.4644368671888705">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.12349758323593699 2.814030315323385e-05 4.842549105338874e-21 0.1795291773454979 3.6156466630607314e-05 0.012349758323593694</stand>
        <channel-parameters>0.11476570381607284 0.09718425354636259 0.1252932740122738 0.08971264011755267 0.09465502965000754 3.0082548840447012e-05 0.06055428508443118</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="0.2540949779923624" sigma-channel="0.2807851903036215" sigma-noise="0.3000860077708409" total="0.4831730466350759">
        <stand>2.990965804977739e-06 8.18599006632253e-09 8.62181179991175e-05 1.970030542886307e-08 1.6685790654053643e-21 5.868888532903993e-05 0.2540949564232003 8.621811799911752e-06</stand>
        <channel-parameters>0.11071505926291172 6.917792905464506e-05 8.617578718188255e-05 0.12444500284975887 0.12392140459458063 0.18904870611413424 1.3592413364517722e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="0.21806522248112412" sigma-channel="0.21098808000361824" sigma-noise="0.2990159518136188" total="0.42600346312953813">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.12339862274560619 2.8117735859818306e-05 2.757530501944301e-21 0.1793681818621259 5.801634579320612e-05 0.012339862274560623</stand>
        <channel-parameters>0.08990967378870333 0.09393145332185232 0.09872263450026443 0.07530194105890889 0.07126672930073484 4.618115251192291e-05 0.0843422362273588</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="0.2537561801630036" sigma-channel="0.2558820857126057" sigma-noise="0.34422809656423803" total="0.4983581274784133">
        <stand>3.848291369724828e-07 6.195274522038849e-09 6.517838882147218e-05 1.4909473296569528e-08 1.124945240870068e-20 0.00015039173079605173 0.25375612714256396 6.51783888214722e-06</stand>
        <channel-parameters>0.09186824589103758 4.234551411911104e-05 5.384545438859133e-05 0.10432889018235025 0.10403306670884996 0.18795868215523326 2.6075574837132917e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="0.21796972768227943" sigma-channel="0.24279134007794484" sigma-noise="0.3302689828720116" total="0.4642585896351778">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.12338158624713257 2.814030315323385e-05 4.842549105338874e-21 0.17926391503530856 6.354472711158943e-05 0.012338158624713252</stand>
        <channel-parameters>0.11476570381607284 0.09702646358846281 0.1252932740122738 0.08971264011755267 0.09465502965000754 5.286986077530768e-05 0.06046481344650101</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="0.25376451772271075" sigma-channel="0.2806197110950583" sigma-noise="0.3000860077708409" total="0.48290316293223334">
        <stand>2.990965804977739e-06 8.185990066322013e-09 8.62574576898639e-05 1.9700305428860006e-08 3.965117994135328e-21 6.299366386198513e-05 0.25376449507986626 8.625745768986389e-06</stand>
        <channel-parameters>0.11071505926291172 6.901892311768011e-05 8.617578718188255e-05 0.12444500284975887 0.12392140459458063 0.18880284019748067 1.4589405026000701e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="0.8726276832737981" sigma-channel="0.5329161752314786" sigma-noise="0.2990159518136188" total="1.065311814858987">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.4933043364862447 2.8117735859818306e-05 2.7491115646025753e-21 0.7181199817240126 0.00032319583991038443 0.04933043364862448</stand>
        <channel-parameters>0.08990967378870336 0.37602804666551454 0.09872263450026443 0.0753019410589089 0.07126672930073484 0.0002572646754988886 0.3376732958396693</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="1.015804386172229" sigma-channel="0.7721861374325611" sigma-noise="0.34422809656423803" total="1.3215986396308055">
        <stand>3.8482913697248263e-07 6.195274522038591e-09 0.0002609338599766088 1.4909473296574643e-08 5.956647846393343e-21 0.0005310412812946246 1.0158042135147916 2.609338599766088e-05</stand>
        <channel-parameters>0.09186824589103758 0.00021664051994559497 5.384545438859133e-05 0.1043288901823503 0.10403306670884999 0.7524122607400393 9.207425567365592e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="0.8725900834051681" sigma-channel="0.505385179652286" sigma-noise="0.3302689828720116" total="1.0610868176150925">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.4938163360802698 2.814030315323386e-05 5.590962848975717e-21 0.7177188159167076 0.0001857082572439024 0.04938163360802696</stand>
        <channel-parameters>0.11476570381607284 0.3885003292486006 0.12529327401227375 0.08971264011755267 0.09465502965000754 0.00015451116326407904 0.24208293288082935</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="1.015884221463409" sigma-channel="0.783820108448792" sigma-noise="0.3000860077708409" total="1.317742890660706">
        <stand>2.9909658049777397e-06 8.18599006632294e-09 0.0003449314820007006 1.9700305428863282e-08 4.377777332891493e-21 0.0002412127091155776 1.0158841336778002 3.449314820007006e-05</stand>
        <channel-parameters>0.11071505926291172 0.00027647320731313276 8.617578718188255e-05 0.12444500284975887 0.12392140459458063 0.7558260255815566 5.586514095029174e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="0.8724809095245848" sigma-channel="0.5327537232575603" sigma-noise="0.2990159518136188" total="1.065110326007895">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.49342039607503796 2.8117735859818306e-05 2.7491115646025753e-21 0.7178610800138091 0.00028674365721536037 0.049342039607503795</stand>
        <channel-parameters>0.08990967378870336 0.37590715331427244 0.09872263450026443 0.0753019410589089 0.07126672930073484 0.00022824864931840974 0.3375515554675757</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="1.0154925193686766" sigma-channel="0.7719610369564677" sigma-noise="0.34422809656423803" total="1.3212274149202647">
        <stand>3.8482913697248263e-07 6.195274522038074e-09 0.0002608457397780567 1.490947329656852e-08 5.956647846393343e-21 0.0005592515380504576 1.015492331536977 2.6084573977805666e-05</stand>
        <channel-parameters>0.09186824589103758 0.00019773713455793467 5.384545438859133e-05 0.1043288901823503 0.10403306670884999 0.7521812478923966 9.696547314361084e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="0.8723056091439777" sigma-channel="0.5052210390134559" sigma-noise="0.3302689828720116" total="1.0607747051345047">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.4937003418520084 2.814030315323386e-05 9.9788499151579e-22 0.7174535536065182 0.00021309651772488458 0.04937003418520083</stand>
        <channel-parameters>0.11476570381607284 0.3883425392907008 0.12529327401227375 0.08971264011755267 0.09465502965000754 0.00017729847519893974 0.24199346124289925</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="1.015553761193724" sigma-channel="0.7835830262669093" sigma-noise="0.3000860077708409" total="1.3173471118077302">
        <stand>2.9909658049777397e-06 8.185990066321905e-09 0.0003449708207552252 1.9700305428860218e-08 4.377777332891493e-21 0.0002455174876485228 1.0155536723344663 3.4497082075522524e-05</stand>
        <channel-parameters>0.11071505926291172 0.00027631420137616785 8.617578718188255e-05 0.12444500284975887 0.12392140459458063 0.755580159664903 5.686213261177597e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="2.6177362583014947" sigma-channel="1.5253994660518755" sigma-noise="0.2990159518136188" total="3.0444699355547367">
        <stand>1.318621210892367e-06 1.168365167063351e-05 1.4800290808330157 2.8117735859818306e-05 1.1973989134933907e-22 2.1541010434618344 0.0009331353370361289 0.14800290808330158</stand>
        <channel-parameters>0.08990967378870335 1.1279632466453018 0.09872263450026443 0.07530194105890892 0.0712667293007348 0.0007427780003161869 1.0128981471469143</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="3.0471012914486573" sigma-channel="2.2636745823908995" sigma-noise="0.34422809656423803" total="3.8115012629900735">
        <stand>3.848291369724829e-07 6.195274522038458e-09 0.0007827134507829438 1.4909473296569892e-08 1.4640435670653516e-20 0.001621334100639707 3.0471007585665606 7.827134507829435e-05</stand>
        <channel-parameters>0.09186824589103758 0.0006310181744491245 5.384545438859136e-05 0.10432889018235023 0.10403306670884993 2.2570057693724754 2.811139844909247e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="2.6174857663554287" sigma-channel="1.3896797750036467" sigma-noise="0.3302689828720116" total="2.981865056499835">
        <stand>1.5676717442356607e-06 1.1693028968888625e-05 1.4813330022336966 2.8140303153233865e-05 8.212011951495717e-22 2.152891185439932 0.0005845130322126892 0.1481333002233697</stand>
        <channel-parameters>0.11476570381607287 1.1653431977879019 0.12529327401227386 0.08971264011755267 0.09465502965000756 0.0004863208017270976 0.726159327004558</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="3.0473222041024868" sigma-channel="2.276717701102647" sigma-noise="0.3000860077708409" total="3.8157132646714955">
        <stand>2.99096580497774e-06 8.185990066321846e-09 0.001034833788751354 1.9700305428862792e-08 1.1841528851263874e-20 0.0007279429058796778 3.0473219396900677 0.00010348337887513535</stand>
        <channel-parameters>0.11071505926291168 0.0008292606160024337 8.617578718188254e-05 0.12444500284975896 0.12392140459458063 2.267232210828017 1.685924145123558e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="2.617589471090056" sigma-channel="1.52522921900142" sigma-noise="0.2990159518136188" total="3.0442584235074728">
        <stand>1.318621210892367e-06 1.1683651670633512e-05 1.480145116850832 2.8117735859818313e-05 8.423843278158508e-22 2.15384214175163 0.0008966831543411051 0.1480145116850832</stand>
        <channel-parameters>0.08990967378870335 1.1278423532940594 0.09872263450026443 0.07530194105890892 0.0712667293007348 0.000713761974135708 1.0127764067748206</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="3.0467894246450817" sigma-channel="2.2634442449882153" sigma-noise="0.34422809656423803" total="3.8111151426798453">
        <stand>3.848291369724829e-07 6.19527452203876e-09 0.0007826253484810529 1.490947329657004e-08 1.0549725703853269e-20 0.00164954435739554 3.046788876588746 7.826253484810528e-05</stand>
        <channel-parameters>0.09186824589103758 0.000612114789061464 5.384545438859136e-05 0.10432889018235023 0.10403306670884993 2.2567747565248326 2.860052019608694e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="2.617201305559638" sigma-channel="1.389500713351085" sigma-noise="0.3302689828720116" total="2.9815319061303973">
        <stand>1.5676717442356607e-06 1.169302896888863e-05 1.4812170315631377 2.814030315323386e-05 1.6857148005150588e-22 2.1526259231297433 0.0006119012926936714 0.14812170315631376</stand>
        <channel-parameters>0.11476570381607287 1.1651854078300021 0.12529327401227386 0.08971264011755267 0.09465502965000756 0.0005091081136619583 0.726069855366628</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="3.0469917438327943" sigma-channel="2.2764728595897887" sigma-noise="0.3000860077708409" total="3.815303261798984">
        <stand>2.99096580497774e-06 8.18599006632249e-09 0.0010348731195164234 1.9700305428861522e-08 1.3348632523242915e-20 0.0007322476844126229 3.0469914783467313 0.00010348731195164234</stand>
        <channel-parameters>0.11071505926291168 0.000829101610065468 8.617578718188254e-05 0.12444500284975896 0.12392140459458063 2.266986344911362 1.695894061738472e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="5.23539914112247" sigma-channel="3.036629221649155" sigma-noise="0.2990159518136188" total="6.05969733040178">
        <stand>1.3186212108923668e-06 1.1683651670633514e-05 2.960116219458032 2.811773585981831e-05 3.4713004498289517e-22 4.308072636068567 0.0018480445827247461 0.29601162194580327</stand>
        <channel-parameters>0.08990967378870338 2.255866046614982 0.09872263450026443 0.0753019410589089 0.07126672930073484 0.0014710479875421343 2.0257354241077823</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="6.094046649445928" sigma-channel="4.517234345633513" sigma-noise="0.34422809656423803" total="7.593504045001781">
        <stand>3.8482913697248263e-07 6.195274522038382e-09 0.0015653828202089578 1.490947329656981e-08 1.2056829375832309e-20 0.00325677332965733 6.094045576144214 0.0001565382820208958</stand>
        <channel-parameters>0.09186824589103756 0.0012525846562044189 5.3845454388591325e-05 0.10432889018235032 0.10403306670884996 4.51389603232113 5.646735777168249e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="5.234829279048144" sigma-channel="2.7543981787931644" sigma-noise="0.3302689828720116" total="5.924459849569928">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 2.9626079793714255 2.814030315323386e-05 9.492986996352343e-23 4.305649739724772 0.0011827201946658695 0.2962607979371425</stand>
        <channel-parameters>0.11476570381607282 2.3306075005968543 0.12529327401227372 0.08971264011755269 0.09465502965000754 0.0009840352594216257 1.4522739181901514</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="6.094479178066745" sigma-channel="4.539092022814611" sigma-noise="0.3000860077708409" total="7.605003908975207">
        <stand>2.99096580497774e-06 8.185990066322196e-09 0.002069687256369845 1.9700305428860665e-08 1.2918031474106045e-20 0.0014580382010258282 6.094478648708466 0.00020696872563698447</stand>
        <channel-parameters>0.11071505926291177 0.0016584417290363839 8.617578718188255e-05 0.12444500284975887 0.12392140459458063 4.534341488697706 3.3768332485545365e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="5.2352523084724565" sigma-channel="3.036458184909226" sigma-noise="0.2990159518136188" total="6.05948476204928">
        <stand>1.3186212108923668e-06 1.1683651670633512e-05 2.960232175909663 2.8117735859818306e-05 5.086054384092208e-22 4.307813734358363 0.001811592400029722 0.2960232175909662</stand>
        <channel-parameters>0.08990967378870338 2.2557451532637405 0.09872263450026443 0.0753019410589089 0.07126672930073484 0.0014420319613616553 2.025613683735689</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="6.093734782642365" sigma-channel="4.517003498314602" sigma-noise="0.34422809656423803" total="7.593116434471157">
        <stand>3.8482913697248263e-07 6.195274522038389e-09 0.0015652947783190345 1.490947329657101e-08 1.5501637768927253e-20 0.0032849835864131637 6.093733694166398 0.00015652947783190344</stand>
        <channel-parameters>0.09186824589103756 0.0012336812708167587 5.3845454388591325e-05 0.10432889018235032 0.10403306670884996 4.513665019473486 5.695647951867714e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="5.234544863707173" sigma-channel="2.7542175001326736" sigma-noise="0.3302689828720116" total="5.924124540322184">
        <stand>1.5676717442356596e-06 1.1693028968888625e-05 2.9624920882222434 2.814030315323385e-05 1.1430481463049726e-21 4.305384477414582 0.0012101084551468517 0.29624920882222433</stand>
        <channel-parameters>0.11476570381607282 2.3304497106389546 0.12529327401227372 0.08971264011755269 0.09465502965000754 0.0010068225713564863 1.452184446552221</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="6.0941487177970455" sigma-channel="4.538846414172749" sigma-noise="0.3000860077708409" total="7.6045924925755255">
        <stand>2.99096580497774e-06 8.185990066322036e-09 0.0020697265601657107 1.970030542886228e-08 1.2918031474106045e-20 0.0014623429795587734 6.094148187365132 0.00020697265601657102</stand>
        <channel-parameters>0.11071505926291177 0.0016582827230994194 8.617578718188255e-05 0.12444500284975887 0.12392140459458063 4.534095622781051 3.386803165169407e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="0.2539588469110174" sigma-channel="0.22359105207968893" sigma-noise="0.2990159518136188" total="0.4515513192688957">
        <stand>2.5459939940672213e-06 4.965617034947226e-09 5.484207219033387e-06 1.1950194348958175e-08 5.786201597776666e-21 0.17962708357232945 0.1795249473884156 5.48420721903336e-07</stand>
        <channel-parameters>0.08990967378870333 4.008600291743131e-05 4.1957669522235495e-05 0.106557618740146 0.10066584514185206 0.14290229523573714 3.589766049733149e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="0.1754479120185723" sigma-channel="0.21963717629474638" sigma-noise="0.34422809656423803" total="0.44442709357851323">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680846e-05 3.504240308731023e-26 0.00012218147404023435 9.793532112661663e-05 0.017457712258469853</stand>
        <channel-parameters>0.09186824589103758 0.13835570879411566 0.14373028461747414 1.691365783906781e-05 9.481321578863639e-05 7.254127852080066e-05 5.654764635867454e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="0.25399277953653004" sigma-channel="0.26373838285857015" sigma-noise="0.3302689828720116" total="0.4931002613027691">
        <stand>1.9232941231933906e-06 3.2467347885062686e-09 9.239987144945748e-05 7.813552968171436e-09 1.345628278552713e-21 0.17952917734549786 0.17967080428252222 9.239987144945747e-06</stand>
        <channel-parameters>0.11476570381607284 2.5322193018946694e-05 3.4789448703491465e-05 0.12699681258658307 0.13383546174099364 0.14948794085028064 1.681375326273282e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="0.17546002002562247" sigma-channel="0.24917130812872254" sigma-noise="0.3000860077708409" total="0.42769635430035147">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 1.4016961234924092e-24 5.868888532902438e-05 0.00010442543771963761 0.017458919936053377</stand>
        <channel-parameters>0.11071505926291172 0.13970309454475596 0.17410211277661589 9.14137630433025e-05 3.16462807895959e-05 7.769337165992285e-05 2.7460937267311856e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="0.2535872465369942" sigma-channel="0.22345545141867101" sigma-noise="0.2990159518136188" total="0.45127527055439315">
        <stand>2.5459939940672213e-06 4.965617034946708e-09 0.0001105781436727129 1.1950194348958175e-08 3.399954117143188e-21 0.1793681818621259 0.17925829014415548 1.1057814367271295e-05</stand>
        <channel-parameters>0.08990967378870333 3.980815910172413e-05 4.1957669522235495e-05 0.106557618740146 0.10066584514185206 0.1426900354200383 3.584592016112923e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="0.17544784232046426" sigma-channel="0.21952026755978024" sigma-noise="0.34422809656423803" total="0.44436930104212014">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680846e-05 4.4503851920884e-24 0.00015039173079606726 9.23100501905093e-05 0.017457703446240282</stand>
        <channel-parameters>0.09186824589103758 0.1381700392806042 0.14373028461747414 1.691365783906781e-05 9.481321578863639e-05 6.837460667006402e-05 6.960382885481091e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="0.2536139836168619" sigma-channel="0.2636109258556658" sigma-noise="0.3302689828720116" total="0.49283706634526625">
        <stand>1.9232941231933906e-06 3.2467347885062686e-09 2.359711735495021e-05 7.813552968169904e-09 5.93870613601264e-21 0.17926391503530856 0.17940039265881286 2.3597117354950217e-06</stand>
        <channel-parameters>0.11476570381607284 2.860315800004278e-05 3.4789448703491465e-05 0.12699681258658307 0.13383546174099364 0.14926295562259315 1.6788910197670234e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="0.1754600915168528" sigma-channel="0.24905632155215315" sigma-noise="0.3000860077708409" total="0.42762940390019144">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169755e-05 2.523053022286337e-24 6.29936638619696e-05 0.0001469511097159699 0.01745892387002245</stand>
        <channel-parameters>0.11071505926291172 0.13949788207641114 0.17410211277661589 9.14137630433025e-05 3.16462807895959e-05 0.0001093328161444126 2.9475173056254627e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="1.0152779618184022" sigma-channel="0.5966113508773809" sigma-noise="0.2990159518136188" total="1.214967070824912">
        <stand>2.5459939940672217e-06 4.9656170349479565e-09 0.0001521580785107308 1.1950194348957456e-08 4.7724949612669555e-21 0.7181199817240126 0.7176998036872722 1.521580785107308e-05</stand>
        <channel-parameters>0.08990967378870336 0.00015992724594616445 4.1957669522235495e-05 0.106557618740146 0.10066584514185206 0.5712907912194003 0.0001435130314850226</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="0.7017915213864765" sigma-channel="0.5788496958811203" sigma-noise="0.34422809656423803" total="0.9726619620278409">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680847e-05 8.830685578002179e-24 0.0005310412812946868 0.0003833033781023055 0.06983083581543019</stand>
        <channel-parameters>0.09186824589103758 0.5531443309061953 0.14373028461747417 1.691365783906781e-05 9.48132157886364e-05 0.00028391510630709765 0.00024577485917890276</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="1.0154028991442252" sigma-channel="0.635888464522685" sigma-noise="0.3302689828720116" total="1.2427690002373044">
        <stand>1.9232941231933906e-06 3.2467347885067165e-09 0.00019560262231973 7.81355296816952e-09 9.97559097167078e-21 0.7177188159167074 0.7182775996945248 1.9560262231973002e-05</stand>
        <channel-parameters>0.11476570381607284 0.00010621021954743094 3.478944870349146e-05 0.12699681258658307 0.13383546174099364 0.5976142855595912 6.721774845333741e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="0.7018401625864257" sigma-channel="0.5953963918298858" sigma-noise="0.3000860077708409" total="0.9680537636325931">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169756e-05 4.48542759517571e-24 0.0002412127091155154 0.0004814902588730488 0.06983568564521395</stand>
        <channel-parameters>0.11071505926291172 0.5585045594765067 0.17410211277661589 9.141376304330247e-05 3.164628078959591e-05 0.0003582326533664259 0.00011286510275266155</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="1.014906361434551" sigma-channel="0.5964081025524492" sigma-noise="0.2990159518136188" total="1.214556744952469">
        <stand>2.5459939940672217e-06 4.965617034946922e-09 0.0002682176673039873 1.195019434896205e-08 1.7941710380702838e-22 0.7178610800138093 0.717433146443012 2.6821766730398728e-05</stand>
        <channel-parameters>0.08990967378870336 0.00015964940213045726 4.1957669522235495e-05 0.106557618740146 0.10066584514185206 0.5710785314037015 0.0001434612911488203</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="0.7017914516904739" sigma-channel="0.578672277767665" sigma-noise="0.34422809656423803" total="0.9725563372817426">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680848e-05 2.102544185238614e-24 0.0005592515380505197 0.0003776781071661983 0.06983082700341033</stand>
        <channel-parameters>0.09186824589103758 0.552958661392684 0.14373028461747417 1.691365783906781e-05 9.48132157886364e-05 0.00027974843445636104 0.00025883104167503913</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="1.0150241032155596" sigma-channel="0.6356770263770185" sigma-noise="0.3302689828720116" total="1.242351324311844">
        <stand>1.9232941231933906e-06 3.246734788506199e-09 7.960839405829884e-05 7.813552968172583e-09 7.894352567509249e-22 0.7174535536065181 0.7180071880708156 7.960839405829884e-06</stand>
        <channel-parameters>0.11476570381607284 0.000109491184528527 3.478944870349146e-05 0.12699681258658307 0.13383546174099364 0.597389300331904 6.719290538827483e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="0.7018402340767177" sigma-channel="0.5952039192126424" sigma-noise="0.3000860077708409" total="0.9679354480928947">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.364070696381783e-24 0.00024551748764846057 0.0005240159308693811 0.0698356895790894</stand>
        <channel-parameters>0.11071505926291172 0.5582993470081618 0.17410211277661589 9.141376304330247e-05 3.164628078959591e-05 0.0003898720978509157 0.00011487933854160433</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="3.045462280581733" sigma-channel="1.7222669046082764" sigma-noise="0.2990159518136188" total="3.5114746663750926">
        <stand>2.5459939940672213e-06 4.965617034948046e-09 0.0005725456098137872 1.195019434895418e-08 7.535518359895193e-21 2.1541010434618344 2.1528327538175565 5.725456098137872e-05</stand>
        <channel-parameters>0.08990967378870335 0.00047950389402278624 4.195766952223548e-05 0.106557618740146 0.10066584514185199 1.7136601138425018 0.0004304873541188655</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="2.105374490518505" sigma-channel="1.6679931473537257" sigma-noise="0.34422809656423803" total="2.7080058839318055">
        <stand>2.7249562998547034e-06 1.653711683645174e-05 2.094924986333759 3.979802686680847e-05 5.256360463096535e-24 0.0016213341006398934 0.001144284863370809 0.20949249863337588</stand>
        <channel-parameters>0.09186824589103758 1.6592473232050746 0.14373028461747417 1.691365783906781e-05 9.481321578863636e-05 0.0008475786470705562 0.0007503807600328449</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="3.0458298970356754" sigma-channel="1.8057381500472907" sigma-noise="0.3302689828720116" total="3.556240659637629">
        <stand>1.9232941231933906e-06 3.246734788506486e-09 0.0004708018598465783 7.813552968172368e-09 1.0119124654716402e-20 2.1528911854399335 2.154562387459866 4.708018598465782e-05</stand>
        <channel-parameters>0.11476570381607287 0.00032191162362338885 3.478944870349144e-05 0.12699681258658316 0.13383546174099364 1.7926178714510865 0.00020162840229494958</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="2.1055205548529834" sigma-channel="1.6879659876600992" sigma-noise="0.3000860077708409" total="2.715234353507187">
        <stand>1.425233159052797e-06 1.653826686499576e-05 2.0950706086991677 3.980079451169756e-05 6.5178869742397045e-24 0.0007279429058794913 0.0014869964486154792 0.20950706086991674</stand>
        <channel-parameters>0.11071505926291168 1.675308465961175 0.17410211277661597 9.141376304330244e-05 3.1646280789595915e-05 0.001106337404583768 0.00034060954404692737</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="3.045090680192403" sigma-channel="1.7220557055718058" sigma-noise="0.2990159518136188" total="3.5110487953211424">
        <stand>2.5459939940672213e-06 4.965617034947742e-09 0.0006885816276303671 1.1950194348955973e-08 9.903824130147969e-21 2.1538421417516305 2.1525660965732953 6.885816276303672e-05</stand>
        <channel-parameters>0.08990967378870335 0.0004792260502070789 4.195766952223548e-05 0.106557618740146 0.10066584514185199 1.7134478540268023 0.0004304356137826632</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="2.1053744208404876" sigma-channel="1.6678084552862908" sigma-noise="0.34422809656423803" total="2.707892072797234">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 2.0949248982314566 3.979802686680847e-05 5.571742090882327e-24 0.0016495443573957263 0.0011386595924347022 0.20949248982314567</stand>
        <channel-parameters>0.09186824589103758 1.6590616536915632 0.14373028461747417 1.691365783906781e-05 9.481321578863636e-05 0.0008434119752198198 0.0007634369425289812</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="3.0454511011096783" sigma-channel="1.8055148003236479" sigma-noise="0.3302689828720116" total="3.5558028213731436">
        <stand>1.9232941231933906e-06 3.2467347885059526e-09 0.00035483118928750825 7.813552968173804e-09 9.79617386786375e-21 2.1526259231297438 2.1542919758361556 3.5483118928750846e-05</stand>
        <channel-parameters>0.11476570381607287 0.0003251925886044849 3.478944870349144e-05 0.12699681258658316 0.13383546174099364 1.7923928862233989 0.00020160355922988705</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="2.105520626335245" sigma-channel="1.687762335645473" sigma-noise="0.3000860077708409" total="2.715107810310019">
        <stand>1.425233159052797e-06 1.653826686499576e-05 2.0950706480299317 3.980079451169756e-05 7.46403185759708e-24 0.0007322476844124366 0.001529522120611811 0.20950706480299322</stand>
        <channel-parameters>0.11071505926291168 1.67510325349283 0.17410211277661597 9.141376304330244e-05 3.1646280789595915e-05 0.0011379768490682573 0.0003426237798358702</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="6.090738760134828" sigma-channel="3.431525902911969" sigma-noise="0.2990159518136188" total="6.997276556347015">
        <stand>2.5459939940672213e-06 4.965617034947985e-09 0.0012031490116289464 1.1950194348956405e-08 6.889616786189891e-21 4.308072636068567 4.305532179012982 0.00012031490116289462</stand>
        <channel-parameters>0.08990967378870338 0.0009588688661377187 4.195766952223548e-05 0.10655761874014602 0.10066584514185209 3.4272140977771532 0.0008609488380696296</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="4.210748945429658" sigma-channel="3.3227840586774304" sigma-noise="0.34422809656423803" total="5.374922656606518">
        <stand>2.7249562998547042e-06 1.6537116836451735e-05 4.1898499285861615 3.979802686680847e-05 3.784579533429505e-24 0.003256773329657703 0.0022857570912735653 0.41898499285861596</stand>
        <channel-parameters>0.09186824589103756 3.3184018116533935 0.1437302846174742 1.6913657839067818e-05 9.481321578863636e-05 0.0016930739582157446 0.0015072896113137574</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="6.091470395265371" sigma-channel="3.5917016285037775" sigma-noise="0.3302689828720116" total="7.079223810958264">
        <stand>1.9232941231933906e-06 3.2467347885062674e-09 0.0008835786237249277 7.813552968173588e-09 7.535518359895193e-21 4.305649739724772 4.308989569107874 8.835786237249279e-05</stand>
        <channel-parameters>0.11476570381607282 0.0006454637297373258 3.4789448703491465e-05 0.1269968125865831 0.13383546174099367 3.5851232502883286 0.000403244383057368</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="4.211041144635536" sigma-channel="3.3568617870923743" sigma-noise="0.3000860077708409" total="5.393648133825029">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 5.8871237186681195e-24 0.001458038201025455 0.0029952557332291233 0.4190141237077201</stand>
        <channel-parameters>0.11071505926291177 3.3505143256881773 0.1741021127766158 9.141376304330251e-05 3.1646280789595915e-05 0.0022284945314097796 0.0006822262059883262</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="6.0903671597288085" sigma-channel="3.431313909732347" sigma-noise="0.2990159518136188" total="6.996849135637043">
        <stand>2.5459939940672213e-06 4.965617034947912e-09 0.0013191054632593622 1.1950194348955831e-08 9.257922556442665e-21 4.307813734358363 4.305265521768723 0.0001319105463259362</stand>
        <channel-parameters>0.08990967378870338 0.0009585910223220114 4.195766952223548e-05 0.10655761874014602 0.10066584514185209 3.4270018379614555 0.0008608970977334274</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="4.210748875812355" sigma-channel="3.3225986378754464" sigma-noise="0.34422809656423803" total="5.374807976665866">
        <stand>2.7249562998547042e-06 1.653711683645174e-05 4.189849840544271 3.979802686680847e-05 7.043523020549357e-24 0.0032849835864135367 0.0022801318203374576 0.4189849840544271</stand>
        <channel-parameters>0.09186824589103756 3.3182161421398826 0.1437302846174742 1.6913657839067818e-05 9.481321578863636e-05 0.0016889072863650078 0.0015203457938098939</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="6.091091599350208" sigma-channel="3.5914770559617595" sigma-noise="0.3302689828720116" total="7.078783929194459">
        <stand>1.9232941231933906e-06 3.2467347885064374e-09 0.000767687474543245 7.81355296817201e-09 8.396720458168929e-21 4.305384477414581 4.308719157484165 7.676874745432452e-05</stand>
        <channel-parameters>0.11476570381607282 0.0006487446947184218 3.4789448703491465e-05 0.1269968125865831 0.13383546174099367 3.5848982650606405 0.00040321953999230534</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="4.2110412160906945" sigma-channel="3.3566569842468668" sigma-noise="0.3000860077708409" total="5.393520728204138">
        <stand>1.425233159052797e-06 1.6538266864995756e-05 4.190141276380998 3.980079451169756e-05 5.466614881620397e-24 0.0014623429795584007 0.0030377814052254567 0.41901412763809975</stand>
        <channel-parameters>0.11071505926291177 3.3503091132198333 0.1741021127766158 9.141376304330251e-05 3.1646280789595915e-05 0.00226013397589427 0.0006842404417772691</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="0.2539588711657803" sigma-channel="0.22359105624616138" sigma-noise="0.2990159518136188" total="0.45155133497319644">
        <stand>2.5459939940672213e-06 4.9656170349472434e-09 0.0001105781436727129 1.1950194348965087e-08 3.399954117143188e-21 0.17962708357232945 0.1795249473884156 1.1057814367271291e-05</stand>
        <channel-parameters>0.08990967378870333 5.890721141042785e-05 4.195766952223549e-05 0.10655761874014606 0.10066584514185206 0.14290229523573714 3.589766049735217e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="0.17544782345679913" sigma-channel="0.21962719841270611" sigma-noise="0.34422809656423803" total="0.4444221276023289">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680847e-05 1.14763870110941e-24 0.00012218147404020324 9.793532112658554e-05 0.017457703446240282</stand>
        <channel-parameters>0.09186824589103758 0.13833986854051442 0.14373028461747414 1.691365783906781e-05 9.481321578861091e-05 7.254127852077763e-05 5.654764635866014e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="0.25399276366851664" sigma-channel="0.2637383820034458" sigma-noise="0.3302689828720116" total="0.49310025267188773">
        <stand>1.9232941231933906e-06 3.2467347885102693e-09 2.3597117354920003e-05 7.813552968170837e-09 5.93870613601264e-21 0.17952917734549786 0.17967080428252222 2.3597117354919995e-06</stand>
        <channel-parameters>0.11476570381607284 1.3789678794838188e-05 3.4789448703522134e-05 0.12699681258658307 0.1338354617409936 0.14948794085028064 1.6813753262732808e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="0.17546005956151195" sigma-channel="0.24915811185753448" sigma-noise="0.3000860077708409" total="0.4276886826484682">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169756e-05 2.5843772276891296e-24 5.868888532905552e-05 0.00010442543771960655 0.01745892387002245</stand>
        <channel-parameters>0.11071505926291172 0.13967955661160258 0.17410211277661589 9.14137630433025e-05 3.164628078956555e-05 7.769337165989969e-05 2.7460937267326415e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="0.25358722224668667" sigma-channel="0.2234554488583454" sigma-noise="0.2990159518136188" total="0.45127525563704407">
        <stand>2.5459939940672213e-06 4.965617034946726e-09 5.484207219033387e-06 1.1950194348965087e-08 5.786201597776666e-21 0.17936818186212597 0.17925829014415548 5.48420721903336e-07</stand>
        <channel-parameters>0.08990967378870333 2.0986950608727564e-05 4.195766952223549e-05 0.10655761874014606 0.10066584514185206 0.1426900354200383 3.584592016114988e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="0.1754479308822279" sigma-channel="0.2195302380478729" sigma-noise="0.34422809656423803" total="0.44437426155488474">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680847e-05 1.14763870110941e-24 0.00015039173079603622 9.231005019047824e-05 0.017457712258469853</stand>
        <channel-parameters>0.09186824589103758 0.1381858795342054 0.14373028461747414 1.691365783906781e-05 9.481321578861091e-05 6.8374606670041e-05 6.960382885479654e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="0.25361399950857466" sigma-channel="0.2636109273592672" sigma-noise="0.3302689828720116" total="0.49283707532739585">
        <stand>1.9232941231933906e-06 3.2467347885102693e-09 9.239987144948769e-05 7.813552968170837e-09 1.345628278552713e-21 0.17926391503530856 0.17940039265881286 9.239987144948768e-06</stand>
        <channel-parameters>0.11476570381607284 4.0135672224198846e-05 3.4789448703522134e-05 0.12699681258658307 0.1338354617409936 0.14926295562259315 1.6788910197670234e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="0.1754600519809705" sigma-channel="0.24906950604754993" sigma-noise="0.3000860077708409" total="0.4276370666158122">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 4.827091025276984e-24 6.299366386200066e-05 0.0001469511097159388 0.017458919936053377</stand>
        <channel-parameters>0.11071505926291172 0.13952142000956452 0.17410211277661589 9.14137630433025e-05 3.164628078956555e-05 0.00010933281614438949 2.947517305626916e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="1.0152779860859054" sigma-channel="0.5966113562194566" sigma-noise="0.2990159518136188" total="1.2149670937271">
        <stand>2.5459939940672217e-06 4.965617034946473e-09 0.0002682176673039873 1.1950194348965208e-08 1.7941710380702838e-22 0.7181199817240126 0.7176998036872722 2.682176673039872e-05</stand>
        <channel-parameters>0.08990967378870336 0.000178748454439161 4.195766952223549e-05 0.10655761874014606 0.10066584514185206 0.5712907912194003 0.00014351303148510522</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="0.7017914328268118" sigma-channel="0.5788345590750608" sigma-noise="0.34422809656423803" total="0.9726528900039149">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680847e-05 6.833268602025496e-24 0.0005310412812945625 0.00038330337810218106 0.06983082700341033</stand>
        <channel-parameters>0.09186824589103758 0.5531284906525942 0.14373028461747417 1.691365783906781e-05 9.481321578861091e-05 0.00028391510630700544 0.0002457748591788452</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="1.0154028832677102" sigma-channel="0.6358884627010268" sigma-noise="0.3302689828720116" total="1.242768986333328">
        <stand>1.9232941231933906e-06 3.246734788510819e-09 7.960839405841973e-05 7.813552968171722e-09 7.894352567509249e-22 0.7177188159167074 0.7182775996945248 7.960839405841974e-06</stand>
        <channel-parameters>0.11476570381607284 9.467770532339374e-05 3.4789448703522134e-05 0.12699681258658307 0.13383546174099362 0.5976142855595912 6.721774845333736e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="0.701840202121373" sigma-channel="0.5953743124053199" sigma-noise="0.3000860077708409" total="0.9680402126181114">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.609367517992954e-24 0.00024121270911563975 0.00048149025887292445 0.0698356895790894</stand>
        <channel-parameters>0.11071505926291172 0.5584810215433532 0.17410211277661589 9.141376304330247e-05 3.164628078956555e-05 0.0003582326533663334 0.00011286510275271977</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="1.014906337158162" sigma-channel="0.5964080978112734" sigma-noise="0.2990159518136188" total="1.2145567223385092">
        <stand>2.5459939940672217e-06 4.96561703494699e-09 0.00015215807851073072 1.1950194348968269e-08 4.7724949612669555e-21 0.7178610800138091 0.717433146443012 1.5215807851073073e-05</stand>
        <channel-parameters>0.08990967378870336 0.0001408281936374607 4.195766952223549e-05 0.10655761874014606 0.10066584514185206 0.5710785314037015 0.00014346129114890292</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="0.7017915402501363" sigma-channel="0.5786874141698486" sigma-noise="0.34422809656423803" total="0.9725654074402826">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680846e-05 4.59055480443764e-24 0.0005592515380503953 0.000377678107166074 0.06983083581543019</stand>
        <channel-parameters>0.09186824589103758 0.552974501646285 0.14373028461747417 1.691365783906781e-05 9.481321578861091e-05 0.000279748434456269 0.0002588310416749816</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="1.0150241190979994" sigma-channel="0.6356770284680302" sigma-noise="0.3302689828720116" total="1.2423513383580056">
        <stand>1.9232941231933906e-06 3.246734788510819e-09 0.00019560262231985094 7.813552968171722e-09 9.97559097167078e-21 0.7174535536065181 0.7180071880708156 1.956026223198509e-05</stand>
        <channel-parameters>0.11476570381607284 0.00012102369875275441 3.4789448703522134e-05 0.12699681258658307 0.13383546174099362 0.597389300331904 6.71929053882748e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="0.7018401945417722" sigma-channel="0.5952259977735708" sigma-noise="0.3000860077708409" total="0.967948996156211">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169757e-05 4.7307244167868816e-24 0.00024551748764858487 0.0005240159308692567 0.06983568564521395</stand>
        <channel-parameters>0.11071505926291172 0.5583228849413152 0.17410211277661589 9.141376304330247e-05 3.164628078956555e-05 0.0003898720978508232 0.0001148793385416625</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="3.045462304847269" sigma-channel="1.7222669099512122" sigma-noise="0.2990159518136188" total="3.5114746900408584">
        <stand>2.5459939940672213e-06 4.965617034946639e-09 0.0006885816276303671 1.1950194348968606e-08 9.903824130147969e-21 2.1541010434618353 2.1528327538175565 6.88581627630367e-05</stand>
        <channel-parameters>0.08990967378870335 0.0004983251025157826 4.1957669522235475e-05 0.10655761874014606 0.10066584514185199 1.7136601138425018 0.00043048735411911355</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="2.1053744019768263" sigma-channel="1.6679773901564516" sigma-noise="0.34422809656423803" total="2.7079961094943705">
        <stand>2.7249562998547034e-06 1.653711683645174e-05 2.0949248982314566 3.979802686680846e-05 5.046106044572674e-24 0.0016213341006395203 0.001144284863370436 0.20949248982314567</stand>
        <channel-parameters>0.09186824589103758 1.6592314829514734 0.14373028461747417 1.691365783906781e-05 9.481321578861086e-05 0.0008475786470702799 0.000750380760032672</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="3.0458298811604108" sigma-channel="1.8057381480281989" sigma-noise="0.3302689828720116" total="3.556240645015641">
        <stand>1.9232941231933906e-06 3.2467347885108276e-09 0.00035483118928787097 7.81355296816957e-09 9.79617386786375e-21 2.1528911854399335 2.154562387459866 3.548311892878711e-05</stand>
        <channel-parameters>0.11476570381607287 0.0003103791093995419 3.478944870352213e-05 0.12699681258658316 0.13383546174099364 1.7926178714510865 0.00020162840229494958</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="2.1055205943799" sigma-channel="1.687942626232895" sigma-noise="0.3000860077708409" total="2.7152198612399197">
        <stand>1.4252331590527973e-06 1.6538266864995756e-05 2.0950706480299317 3.980079451169756e-05 6.307632555715842e-24 0.0007279429058798646 0.001486996448615106 0.20950706480299322</stand>
        <channel-parameters>0.11071505926291168 1.6752849280280215 0.17410211277661597 9.141376304330244e-05 3.164628078956555e-05 0.0011063374045834902 0.00034060954404710204</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="3.045090655923907" sigma-channel="1.7220557004369577" sigma-noise="0.2990159518136188" total="3.511048771754889">
        <stand>2.5459939940672213e-06 4.965617034946542e-09 0.0005725456098137872 1.1950194348966953e-08 7.535518359895193e-21 2.153842141751631 2.1525660965732953 5.725456098137869e-05</stand>
        <channel-parameters>0.08990967378870335 0.00046040484171408236 4.1957669522235475e-05 0.10655761874014606 0.10066584514185199 1.7134478540268023 0.0004304356137829112</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="2.1053745093821656" sigma-channel="1.667824212466657" sigma-noise="0.34422809656423803" total="2.70790184661676">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 2.094924986333759 3.979802686680846e-05 7.35890464833515e-24 0.001649544357395353 0.0011386595924343288 0.20949249863337588</stand>
        <channel-parameters>0.09186824589103758 1.6590774939451638 0.14373028461747417 1.691365783906781e-05 9.481321578861086e-05 0.0008434119752195433 0.0007634369425288084</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="3.045451116986917" sigma-channel="1.8055148024376086" sigma-noise="0.3302689828720116" total="3.5558028360449754">
        <stand>1.9232941231933906e-06 3.2467347885107544e-09 0.0004708018598469408 7.813552968170215e-09 1.0119124654716402e-20 2.1526259231297433 2.1542919758361556 4.708018598469409e-05</stand>
        <channel-parameters>0.11476570381607287 0.0003367251028289025 3.478944870352213e-05 0.12699681258658316 0.13383546174099364 1.7923928862233989 0.00020160355922988694</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="2.105520586808329" sigma-channel="1.6877856970345224" sigma-noise="0.3000860077708409" total="2.7151223016003976">
        <stand>1.4252331590527973e-06 1.6538266864995762e-05 2.0950706086991677 3.980079451169756e-05 5.99225092793005e-24 0.0007322476844128093 0.0015295221206114377 0.20950706086991674</stand>
        <channel-parameters>0.11071505926291168 1.6751267914259838 0.17410211277661597 9.141376304330244e-05 3.164628078956555e-05 0.0011379768490679795 0.0003426237798360448</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="6.090738784384465" sigma-channel="3.431525908222781" sigma-noise="0.2990159518136188" total="6.99727658005944">
        <stand>2.5459939940672213e-06 4.965617034946457e-09 0.001319105463259362 1.1950194348968029e-08 9.257922556442665e-21 4.308072636068568 4.305532179012982 0.00013191054632593615</stand>
        <channel-parameters>0.08990967378870338 0.0009776900746307148 4.1957669522235475e-05 0.10655761874014602 0.10066584514185209 3.4272140977771532 0.0008609488380701257</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="4.210748856948693" sigma-channel="3.322768239314815" sigma-noise="0.34422809656423803" total="5.374912807754024">
        <stand>2.7249562998547042e-06 1.6537116836451735e-05 4.189849840544271 3.979802686680847e-05 6.938395811287426e-24 0.003256773329656957 0.0022857570912728185 0.4189849840544271</stand>
        <channel-parameters>0.09186824589103756 3.3183859713997923 0.1437302846174742 1.6913657839067818e-05 9.481321578861093e-05 0.0016930739582151915 0.0015072896113134118</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="6.091470379400499" sigma-channel="3.5917016264497876" sigma-noise="0.3302689828720116" total="7.079223796264886">
        <stand>1.9232941231933906e-06 3.2467347885108516e-09 0.0007676874745439706 7.813552968170286e-09 8.396720458168929e-21 4.305649739724772 4.308989569107874 7.676874745439705e-05</stand>
        <channel-parameters>0.11476570381607282 0.0006339312155137641 3.478944870352213e-05 0.1269968125865831 0.13383546174099364 3.5851232502883286 0.00040324438305736776</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="4.2110411841353494" sigma-channel="3.3568382936672103" sigma-noise="0.3000860077708409" total="5.393633543018517">
        <stand>1.4252331590527977e-06 1.653826686499576e-05 4.190141276380998 3.980079451169756e-05 6.5178869742397045e-24 0.0014580382010262016 0.002995255733228377 0.41901412763809975</stand>
        <channel-parameters>0.11071505926291177 3.3504907877550236 0.1741021127766158 9.141376304330251e-05 3.164628078956555e-05 0.0022284945314092245 0.0006822262059886755</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="6.090367135477693" sigma-channel="3.4313139045259673" sigma-noise="0.2990159518136188" total="6.996849111974546">
        <stand>2.5459939940672213e-06 4.965617034946481e-09 0.0012031490116289464 1.1950194348967886e-08 6.889616786189891e-21 4.307813734358363 4.305265521768723 0.00012031490116289459</stand>
        <channel-parameters>0.08990967378870338 0.0009397698138290146 4.1957669522235475e-05 0.10655761874014602 0.10066584514185209 3.4270018379614555 0.0008608970977339233</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="4.210748964293319" sigma-channel="3.3226144572359098" sigma-noise="0.34422809656423803" total="5.374817825209946">
        <stand>2.7249562998547042e-06 1.653711683645174e-05 4.1898499285861615 3.979802686680847e-05 4.7307244167868816e-24 0.0032849835864127894 0.0022801318203367117 0.41898499285861596</stand>
        <channel-parameters>0.09186824589103756 3.3182319823934843 0.1437302846174742 1.6913657839067818e-05 9.481321578861093e-05 0.001688907286364455 0.0015203457938095482</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="6.091091615216067" sigma-channel="3.5914770580634454" sigma-noise="0.3302689828720116" total="7.078783943912884">
        <stand>1.9232941231933906e-06 3.2467347885107304e-09 0.0008835786237256534 7.813552968168708e-09 7.535518359895193e-21 4.305384477414582 4.308719157484165 8.835786237256533e-05</stand>
        <channel-parameters>0.11476570381607282 0.0006602772089431245 3.478944870352213e-05 0.1269968125865831 0.13383546174099364 3.5848982650606405 0.0004032195399923052</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="4.211041176590881" sigma-channel="3.3566804776670667" sigma-noise="0.3000860077708409" total="5.393535318522996">
        <stand>1.4252331590527977e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 6.307632555715842e-24 0.0014623429795591466 0.00303778140522471 0.4190141237077201</stand>
        <channel-parameters>0.11071505926291177 3.350332651152987 0.1741021127766158 9.141376304330251e-05 3.164628078956555e-05 0.002260133975893715 0.0006842404417776182</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="0.25395884720496437" sigma-channel="0.20935772980692735" sigma-noise="0.2990159518136188" total="0.4446754935259973">
        <stand>3.913922918087805e-07 4.8823001401258855e-09 3.050329767605219e-05 1.1749684910019508e-08 6.421450280943426e-21 0.25395883656926366 6.679933710275757e-05 3.050329767606217e-06</stand>
        <channel-parameters>0.08990967378870333 2.8429550998098654e-05 4.125367186918562e-05 0.10649358238464218 0.10072637749567943 5.3172434979506155e-05 0.1194161548501291</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="0.17965324841327276" sigma-channel="0.233894370075452" sigma-noise="0.34422809656423803" total="0.45329333602279215">
        <stand>1.1344877916510587e-06 1.0657178508693195e-08 0.00011231593975381787 2.5647437870092475e-08 4.3598356225107904e-21 1.7144619142905043e-05 0.17965321213158497 1.1231593975381785e-05</stand>
        <channel-parameters>0.09186824589103758 7.683391544153131e-05 9.262553535918227e-05 2.0283977936631484e-08 0.14712498323245501 0.13307020948596152 0.0831465328391252</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="0.17537274065411024" sigma-channel="0.25182239465376155" sigma-noise="0.3302689828720116" total="0.4508300318978337">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.17450236351810336 3.978098699617897e-05 2.1163421314542424e-23 0.00010014536756863215 2.5566482738263113e-05 0.01745023635181033</stand>
        <channel-parameters>0.11476570381607284 0.1373712028470808 0.17712282902745352 7.412393118094216e-05 2.5581755691458297e-05 2.1271574280468544e-05 3.3780921273299515e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="0.17967230655222757" sigma-channel="0.26059223553630073" sigma-noise="0.3000860077708409" total="0.436167471303679">
        <stand>1.8975497419608995e-06 2.9864231083505097e-09 3.1390256336894246e-05 7.187090003489863e-09 1.6685790654053643e-21 0.00011533924393636206 0.1796722667521452 3.1390256336894243e-06</stand>
        <channel-parameters>0.11071505926291172 6.010626641315567e-06 3.1438758187487625e-05 1.8689455382043708e-08 0.1752513288728885 0.133677622067847 0.08406992884656107</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="0.25358724912421865" sigma-channel="0.20925810234059375" sigma-noise="0.2990159518136188" total="0.4444164553125585">
        <stand>3.913922918087805e-07 4.8823001401258855e-09 0.00013358518218323345 1.1749684910017978e-08 7.357783291436355e-21 0.25358721026864917 4.10237515300552e-05 1.3358518218322344e-05</stand>
        <channel-parameters>0.08990967378870333 5.0124086077826646e-05 4.125367186918562e-05 0.10649358238464218 0.10072637749567943 3.265500610420321e-05 0.11924140413983644</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="0.179432718489451" sigma-channel="0.23376520250222815" sigma-noise="0.34422809656423803" total="0.45313933048198396">
        <stand>1.1344877916510587e-06 1.0657178508692677e-08 0.00011233476039137728 2.5647437870095535e-08 8.952913479970716e-21 4.106995021890122e-05 0.17943267827014273 1.123347603913773e-05</stand>
        <channel-parameters>0.09186824589103758 0.00010137031983280222 9.262553535918227e-05 2.0283977936631484e-08 0.14712498323245501 0.13290685873485236 0.08304446190122176</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="0.1753726786118511" sigma-channel="0.2517169813818287" sigma-noise="0.3302689828720116" total="0.45077113501952254">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.1745022999417293 3.978098699617897e-05 2.593356843480253e-23 9.650425306013694e-05 4.4932907449269085e-05 0.01745022999417293</stand>
        <channel-parameters>0.11476570381607284 0.13717786546923655 0.17712282902745352 7.412393118094216e-05 2.5581755691458297e-05 3.738463707462163e-05 3.2554605490308154e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="0.1794386594727452" sigma-channel="0.2604678371090093" sigma-noise="0.3000860077708409" total="0.4359969480873259">
        <stand>1.8975497419608995e-06 2.9864231083510276e-09 3.130497278519953e-05 7.18709000348374e-09 3.965117994135328e-21 0.00014845337307163535 0.17943859529535372 3.1304972785199554e-06</stand>
        <channel-parameters>0.11071505926291172 4.440652137437594e-05 3.1438758187487625e-05 1.8689455382043708e-08 0.1752513288728885 0.13350376861091867 0.08396060001744449</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="1.0152779402101606" sigma-channel="0.5074284506038936" sigma-noise="0.2990159518136188" total="1.1737476167382233">
        <stand>3.913922918087805e-07 4.882300140125529e-09 0.00012412148160652765 1.1749684910017495e-08 1.872666020985859e-21 1.015277906826133 0.0002285339700519767 1.2412148160648773e-05</stand>
        <channel-parameters>0.08990967378870336 0.00014626000661194387 4.125367186918561e-05 0.10649358238464218 0.10072637749567943 0.00018191359660507016 0.47740249333507756</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="0.718282197255131" sigma-channel="0.6508912992500366" sigma-noise="0.34422809656423803" total="1.0286310226691096">
        <stand>1.1344877916510585e-06 1.0657178508693342e-08 0.0004492919901955612 2.5647437870089745e-08 3.660108917663379e-21 0.00010446647318561444 0.7182820477341764 4.492919901955612e-05</stand>
        <channel-parameters>0.09186824589103758 0.0003441402683530315 9.262553535918227e-05 2.028397793663149e-08 0.14712498323245501 0.5320358118171823 0.3324330249496456</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="0.7014908486318319" sigma-channel="0.5883524737583619" sigma-noise="0.3302689828720116" total="0.9733065524998302">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.6980093587070959 3.9780986996178975e-05 7.119740247264256e-23 0.0003951197985118297 0.00013131556801956136 0.06980093587070958</stand>
        <channel-parameters>0.11476570381607284 0.5491948053215567 0.17712282902745352 7.412393118094216e-05 2.5581755691458297e-05 0.00010925589131310382 0.00013328421141871064</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="0.7183387526601465" sigma-channel="0.6645157104364197" sigma-noise="0.3000860077708409" total="1.0235444812268766">
        <stand>1.8975497419609e-06 2.986423108350271e-09 0.00012543309900522892 7.1870900034850036e-09 6.674316261621457e-21 0.0005110281694483581 0.7183385598233938 1.2543309900522888e-05</stand>
        <channel-parameters>0.11071505926291172 8.163634866485281e-05 3.1438758187487625e-05 1.8689455382043705e-08 0.17525132887288847 0.5344497080859957 0.33611572214256946</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="1.0149063421097613" sigma-channel="0.5072640436137495" sigma-noise="0.2990159518136188" total="1.173355117872246">
        <stand>3.913922918087805e-07 4.882300140126047e-09 0.0002882060564221973 1.1749684910019025e-08 1.1906567551393922e-20 1.0149062805255182 0.0002027583844792743 2.8820605642215736e-05</stand>
        <channel-parameters>0.08990967378870336 0.00016795454169175593 4.125367186918561e-05 0.10649358238464218 0.10072637749567943 0.00016139616772976723 0.4772277426247848</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="0.7180616673308448" sigma-channel="0.6507056612870844" sigma-noise="0.34422809656423803" total="1.0283595665842045">
        <stand>1.1344877916510585e-06 1.0657178508692824e-08 0.0004493108103852195 2.5647437870092805e-08 1.0549725703853269e-20 0.0001283918042616106 0.7180615138727344 4.4931081038521956e-05</stand>
        <channel-parameters>0.09186824589103758 0.0003686766727443025 9.262553535918227e-05 2.028397793663149e-08 0.14712498323245501 0.5318724610660733 0.3323309540117421</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="0.7014907865910914" sigma-channel="0.5881720109329277" sigma-noise="0.3302689828720116" total="0.9731974307222483">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.6980092951322349 3.978098699617897e-05 6.785085297780444e-23 0.0003914786840032445 0.00015068199273056735 0.06980092951322348</stand>
        <channel-parameters>0.11476570381607284 0.5490014679437124 0.17712282902745352 7.412393118094216e-05 2.5581755691458297e-05 0.00012536895410725693 0.0001320578956357198</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="0.7181051055797112" sigma-channel="0.6643205951967572" sigma-noise="0.3000860077708409" total="1.0232538335731087">
        <stand>1.8975497419609e-06 2.986423108350788e-09 0.00012534781748314643 7.187090003488064e-09 8.97085519035142e-21 0.0005441422985836314 0.7181048883666022 1.2534781748314644e-05</stand>
        <channel-parameters>0.11071505926291172 0.00012003224339791319 3.1438758187487625e-05 1.8689455382043705e-08 0.17525132887288847 0.5342758546290673 0.3360063933134528</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="3.045462213378792" sigma-channel="1.442320582611051" sigma-noise="0.2990159518136188" total="3.3829778739419116">
        <stand>3.913922918087807e-07 4.88230014012673e-09 0.0005364656819107535 1.174968491001644e-08 3.848496876660759e-21 3.0454620941777844 0.0006598263245832277 5.364656819108001e-05</stand>
        <channel-parameters>0.08990967378870335 0.00046047455491567585 4.1253671869185625e-05 0.1064935823846422 0.10072637749567948 0.0005252233609399075 1.4320327292949397</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="2.1546260615722406" sigma-channel="1.8898481545171135" sigma-noise="0.34422809656423803" total="2.8865953119206513">
        <stand>1.1344877916510583e-06 1.0657178508693056e-08 0.0013478947926874735 2.56474378700916e-08 1.3133331998674478e-20 0.0003373247506328394 2.1546256093410876 0.00013478947926874737</stand>
        <channel-parameters>0.09186824589103758 0.0010569572094503656 9.262553535918221e-05 2.028397793663149e-08 0.14712498323245501 1.595944084700438 0.9971970039110333</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="2.1044724801290733" sigma-channel="1.660855596506884" sigma-noise="0.3302689828720116" total="2.7011707337960265">
        <stand>1.971487912602127e-06 1.6530036326344513e-05 2.09402801253997 3.978098699617897e-05 8.042231508537699e-23 0.0011817182810267817 0.00041331312876969 0.20940280125399705</stand>
        <channel-parameters>0.11476570381607287 1.6473910785868255 0.17712282902745352 7.412393118094215e-05 2.5581755691458287e-05 0.00034388073673346446 0.0003986263184732284</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="2.154782610379139" sigma-channel="1.9051733306822556" sigma-noise="0.3000860077708409" total="2.891854963513056">
        <stand>1.8975497419609004e-06 2.9864231083506677e-09 0.0003762140068335325 7.187090003490109e-09 1.3133331998674478e-20 0.0015661986374803476 2.1547820080133895 3.762140068335323e-05</stand>
        <channel-parameters>0.11071505926291168 0.00028330494072761875 3.1438758187487625e-05 1.8689455382043698e-08 0.17525132887288847 1.6031752708010583 1.0082378375985914</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="3.045090615270439" sigma-channel="1.4421470782852888" sigma-noise="0.2990159518136188" total="3.3825693769757184">
        <stand>3.913922918087807e-07 4.882300140126669e-09 0.0007005169321754216 1.174968491001558e-08 1.3523564199454765e-21 3.045090467877169 0.0006340507390105255 7.005169321754683e-05</stand>
        <channel-parameters>0.08990967378870335 0.00048216908999548774 4.1253671869185625e-05 0.1064935823846422 0.10072637749567948 0.0005047059320646048 1.4318579785846473</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="2.1544055316479236" sigma-channel="1.8896563628624972" sigma-noise="0.34422809656423803" total="2.8863051375359">
        <stand>1.1344877916510583e-06 1.0657178508693337e-08 0.0013479136090548689 2.5647437870091184e-08 1.3779233572379782e-20 0.00036125008170883536 2.154405075479645 0.00013479136090548686</stand>
        <channel-parameters>0.09186824589103758 0.0010814936138416368 9.262553535918221e-05 2.028397793663149e-08 0.14712498323245501 1.5957807339493286 0.9970949329731299</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="2.104472418101308" sigma-channel="1.6606638298132885" sigma-noise="0.3302689828720116" total="2.7010527790560888">
        <stand>1.971487912602127e-06 1.653003632634451e-05 2.0940279489780207 3.978098699617897e-05 7.11448388680116e-23 0.0011780771665185488 0.00043267955348069606 0.20940279489780206</stand>
        <channel-parameters>0.11476570381607287 1.6471977412089815 0.17712282902745352 7.412393118094215e-05 2.5581755691458287e-05 0.0003599937995276176 0.0003974000026901231</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="2.15454896329865" sigma-channel="1.9049691838190403" sigma-noise="0.3000860077708409" total="2.8915463749715844">
        <stand>1.8975497419609004e-06 2.986423108350743e-09 0.00037612874263159374 7.187090003489361e-09 1.3563933047811348e-20 0.001599312766615621 2.1545483365565974 3.761287426315937e-05</stand>
        <channel-parameters>0.11071505926291168 0.0003217008354606792 3.1438758187487625e-05 1.8689455382043698e-08 0.17525132887288847 1.6030014173441298 1.008128508769475</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="6.090738625998383" sigma-channel="2.8691362548404094" sigma-noise="0.2990159518136188" total="6.739321211999568">
        <stand>3.913922918087805e-07 4.882300140126415e-09 0.0011550132341291086 1.1749684910015795e-08 9.823086433434804e-22 6.09073837520526 0.0013067648563801042 0.00011550132341292023</stand>
        <channel-parameters>0.08990967378870338 0.0009317963773712099 4.1253671869185625e-05 0.1064935823846422 0.10072637749567948 0.0010401880074421637 2.8639780832347332</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="4.3091418581319125" sigma-channel="3.7676415237125127" sigma-noise="0.34422809656423803" total="5.734310698520925">
        <stand>1.1344877916510585e-06 1.0657178508693122e-08 0.0026957990000098598 2.5647437870092428e-08 1.2487430424969176e-20 0.0006866121668036768 4.309140951751454 0.00026957990000098594</stand>
        <channel-parameters>0.09186824589103756 0.002126182621096367 9.262553535918228e-05 2.028397793663149e-08 0.14712498323245501 3.1918064940253212 1.9943429723531148</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="4.208944928525015" sigma-channel="3.3014386646298433" sigma-noise="0.3302689828720116" total="5.359458206639608">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 4.188055993277174 3.9780986996178975e-05 3.7025803102051995e-22 0.00236161600479983 0.0008363094698948831 0.4188055993277174</stand>
        <channel-parameters>0.11476570381607282 3.2946854884847294 0.17712282902745352 7.412393118094216e-05 2.5581755691458287e-05 0.0006958180048640055 0.0007966394790547873</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="4.309448397120364" sigma-channel="3.793290294397042" sigma-noise="0.3000860077708409" total="5.748951935533111">
        <stand>1.8975497419608993e-06 2.986423108350235e-09 0.0007523853523331579 7.1870900034891486e-09 1.4640435670653516e-20 0.003148954339528332 4.309447180298383 7.523853523331577e-05</stand>
        <channel-parameters>0.11071505926291177 0.0005858078288217678 3.1438758187487625e-05 1.8689455382043708e-08 0.1752513288728885 3.2062636148736527 2.0164210107826253</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="6.090367027866854" sigma-channel="2.8689618180809364" sigma-noise="0.2990159518136188" total="6.738911112870759">
        <stand>3.913922918087805e-07 4.882300140126366e-09 0.0013189519940432408 1.1749684910015653e-08 2.8258193849606973e-22 6.090366748904648 0.0012809892708074018 0.00013189519940433341</stand>
        <channel-parameters>0.08990967378870338 0.0009534909124511006 4.1253671869185625e-05 0.1064935823846422 0.10072637749567948 0.0010196705785668607 2.8638033325244403</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="4.308921328207585" sigma-channel="3.7674491232600227" sigma-noise="0.34422809656423803" total="5.734018563930464">
        <stand>1.1344877916510585e-06 1.0657178508693148e-08 0.002695817803474825 2.564743787009341e-08 1.420983462151665e-20 0.0007105374978796728 4.308920417890011 0.00026958178034748256</stand>
        <channel-parameters>0.09186824589103756 0.0021507190254876378 9.262553535918228e-05 2.028397793663149e-08 0.14712498323245501 3.191643143274212 1.994240901415212</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="4.208944866541053" sigma-channel="3.3012457258914694" sigma-noise="0.3302689828720116" total="5.359339309406178">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 4.188055929758809 3.9780986996178975e-05 3.0818041395134986e-22 0.002357974890290875 0.0008556758946058891 0.41880559297588094</stand>
        <channel-parameters>0.11476570381607282 3.294492151106886 0.17712282902745352 7.412393118094216e-05 2.5581755691458287e-05 0.0007119310676581587 0.000795413163271916</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="4.309214750039881" sigma-channel="3.7930852350403783" sigma-noise="0.3000860077708409" total="5.748641489456655">
        <stand>1.8975497419608993e-06 2.9864231083503865e-09 0.0007523001465970944 7.187090003491086e-09 1.2056829375832309e-20 0.0031820684686636055 4.309213508841592 7.523001465970945e-05</stand>
        <channel-parameters>0.11071505926291177 0.0006242037235548282 3.1438758187487625e-05 1.8689455382043708e-08 0.1752513288728885 3.2060897614167243 2.0163116819535087</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="0.17535172404712632" sigma-channel="0.21281538446630033" sigma-noise="0.2990159518136188" total="0.4067544153796528">
        <stand>1.4734197082680377e-06 1.65280609507931e-05 0.17448145406496743 3.977623308108939e-05 5.707531402845654e-23 7.222118825000041e-05 6.679933710274202e-05 0.017448145406496737</stand>
        <channel-parameters>0.08990967378870333 0.1330518423932598 0.1396561422953451 5.560661137427188e-07 5.9997627391805454e-05 5.317243497949378e-05 3.3946388780238366e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="0.1796532807029879" sigma-channel="0.23415771416338757" sigma-noise="0.34422809656423803" total="0.4534292875783474">
        <stand>1.6787183763538769e-06 1.895737257003791e-09 2.013888435040508e-05 4.562258526248211e-09 6.656374551240753e-21 0.00015564607851553062 0.17965321213158497 2.0138884350405068e-06</stand>
        <channel-parameters>0.09186824589103758 1.4156418157478905e-06 1.6476563490706962e-05 0.14754331115923508 9.357534512320166e-09 0.13307020948596152 0.0831465627983307</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="0.25399278862938585" sigma-channel="0.23356398232546893" sigma-noise="0.3302689828720116" total="0.4776422003579426">
        <stand>2.455347294450283e-07 6.403826679275467e-09 0.0001496571702360841 1.541137241471583e-08 4.3436066095809795e-21 0.2539927428112563 2.5566482738247554e-05 1.4965717023608053e-05</stand>
        <channel-parameters>0.11476570381607284 5.993184827868176e-05 6.861835483246769e-05 0.1269469563017206 0.13388800843355955 2.12715742804556e-05 0.08567047214748268</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="0.179672292708675" sigma-channel="0.2610908243698482" sigma-noise="0.3000860077708409" total="0.43646553517678793">
        <stand>2.332314664032782e-06 8.590315064892629e-09 9.052094256607836e-05 2.0673349116895997e-08 6.261656922865291e-21 3.2340626343496415e-05 0.1796722667521452 9.052094256607838e-06</stand>
        <channel-parameters>0.11071505926291172 7.51779066967802e-05 9.043220879329317e-05 0.17599182948914288 2.1730910952350475e-09 0.133677622067847 0.08406990962398575</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="0.17535176717948556" sigma-channel="0.21270545784650693" sigma-noise="0.2990159518136188" total="0.40669693076007474">
        <stand>1.4734197082680377e-06 1.65280609507931e-05 0.17448150253582018 3.977623308108938e-05 2.590509648229409e-23 7.77051789731644e-05 4.1023751530039674e-05 0.017448150253582005</stand>
        <channel-parameters>0.08990967378870333 0.13287595070310115 0.1396561422953451 5.560661137427188e-07 5.9997627391805454e-05 3.265500610419085e-05 3.6530213769784505e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="0.17943276150145424" sigma-channel="0.23402868699268614" sigma-noise="0.34422809656423803" total="0.45327532990423913">
        <stand>1.6787183763538769e-06 1.895737257003791e-09 2.0244687458603127e-05 4.562258526248211e-09 8.952913479970716e-21 0.00017161607514166059 0.17943267827014273 2.0244687458603105e-06</stand>
        <channel-parameters>0.09186824589103758 3.028396872279853e-05 1.6476563490706962e-05 0.14754331115923508 9.357534512320166e-09 0.13290685873485236 0.08304449877765332</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="0.2536139685364271" sigma-channel="0.233517150204961" sigma-noise="0.3302689828720116" total="0.4774179568511801">
        <stand>2.455347294450283e-07 6.403826679274691e-09 1.4450920899584535e-05 1.541137241471583e-08 2.494712478789475e-22 0.25361396414009163 4.4932907449253526e-05 1.4450920899588099e-06</stand>
        <channel-parameters>0.11476570381607284 4.6429965678880575e-05 6.861835483246769e-05 0.1269469563017206 0.13388800843355955 3.7384637074608704e-05 0.0855427138278911</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="0.17943862817687076" sigma-channel="0.2609666579752568" sigma-noise="0.3000860077708409" total="0.43629511791517117">
        <stand>2.332314664032782e-06 8.590315064892629e-09 9.049129373857678e-05 2.0673349116899058e-08 3.965117994135328e-21 5.936687929446601e-05 0.17943859529535372 9.049129373857678e-06</stand>
        <channel-parameters>0.11071505926291172 6.984480790687607e-05 9.043220879329317e-05 0.17599182948914288 2.1730910952350475e-09 0.13350376861091867 0.08396057938491004</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="0.7014069391693791" sigma-channel="0.5572715361440218" sigma-noise="0.2990159518136188" total="0.9444224683637505">
        <stand>1.4734197082680373e-06 1.65280609507931e-05 0.6979258889667255 3.977623308108939e-05 9.913495833400065e-23 0.000297110739084747 0.00022853397005191458 0.06979258889667253</stand>
        <channel-parameters>0.08990967378870336 0.5319435320378012 0.13965614229534512 5.560661137427189e-07 5.9997627391805454e-05 0.00018191359660502072 0.0001396612926052732</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="0.7182823432975607" sigma-channel="0.6509859550306102" sigma-noise="0.34422809656423803" total="1.028691023001751">
        <stand>1.6787183763538773e-06 1.8957372570038105e-09 8.071424332288974e-05 4.5622585262452235e-09 3.660108917663379e-21 0.0006465393090013174 0.7182820477341764 8.07142433228897e-06</stand>
        <channel-parameters>0.09186824589103758 4.896505762356751e-05 1.6476563490706965e-05 0.14754331115923508 9.357534512320166e-09 0.5320358118171823 0.3324331551623067</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="1.0154028735145444" sigma-channel="0.4056011984809122" sigma-noise="0.3302689828720116" total="1.14220529187973">
        <stand>2.4553472944502826e-07 6.403826679274721e-09 0.000352464591485667 1.5411372414720302e-08 3.595192865944137e-21 1.0154028032382783 0.00013131556801949918 3.5246459148565266e-05</stand>
        <channel-parameters>0.11476570381607284 0.00021947456921499184 6.861835483246772e-05 0.1269469563017206 0.13388800843355955 0.00010925589131305205 0.34249025111054326</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="0.718338672065214" sigma-channel="0.664711409776934" sigma-noise="0.3000860077708409" total="1.0236714893616483">
        <stand>2.332314664032782e-06 8.590315064891304e-09 0.00036203929667026386 2.0673349116900266e-08 4.377777332891493e-21 0.00016990188480044008 0.7183385598233938 3.620392966702638e-05</stand>
        <channel-parameters>0.11071505926291172 0.00029271197860226457 9.043220879329319e-05 0.17599182948914294 2.173091095235048e-09 0.5344497080859957 0.3361156431373295</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="0.7014069823005804" sigma-channel="0.5571036355337571" sigma-noise="0.2990159518136188" total="0.944323437697032">
        <stand>1.4734197082680373e-06 1.65280609507931e-05 0.6979259374364246 3.977623308108939e-05 1.2962184901996055e-22 0.000302594729807914 0.0002027583844792122 0.06979259374364245</stand>
        <channel-parameters>0.08990967378870336 0.5317676403476425 0.13965614229534512 5.560661137427189e-07 5.9997627391805454e-05 0.00016139616772971782 0.00014224511759481737</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="0.7180618240958083" sigma-channel="0.6508003369546667" sigma-noise="0.34422809656423803" total="1.0284195857082583">
        <stand>1.6787183763538773e-06 1.8957372570027757e-09 8.082004391314287e-05 4.5622585262452235e-09 8.253186775123305e-21 0.0006625093056274473 0.7180615138727344 8.082004391314288e-06</stand>
        <channel-parameters>0.09186824589103758 7.783338453061815e-05 1.6476563490706965e-05 0.14754331115923508 9.357534512320166e-09 0.5318724610660733 0.3323310911416294</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="1.0150240534036534" sigma-channel="0.4054933225216043" sigma-noise="0.3302689828720116" total="1.1418302258413489">
        <stand>2.4553472944502826e-07 6.40382667927498e-09 0.00018836040586033136 1.541137241471571e-08 1.0184040706435644e-20 1.0150240245671134 0.00015068199273050517 1.88360405860317e-05</stand>
        <channel-parameters>0.11476570381607284 0.00020597268661525604 6.861835483246772e-05 0.1269469563017206 0.13388800843355955 0.00012536895410720519 0.34236249279095177</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="0.7181050075327684" sigma-channel="0.6645163431445686" sigma-noise="0.3000860077708409" total="1.0233808598023066">
        <stand>2.332314664032782e-06 8.590315064891822e-09 0.00036200964854835694 2.0673349116900266e-08 8.97085519035142e-21 0.00019692813775140967 0.7181048883666022 3.6200964854835696e-05</stand>
        <channel-parameters>0.11071505926291172 0.0002873788798123605 9.043220879329319e-05 0.17599182948914294 2.173091095235048e-09 0.5342758546290673 0.33600631289825367</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="2.1042208567832636" sigma-channel="1.6042761546718114" sigma-noise="0.2990159518136188" total="2.6628664882057587">
        <stand>1.4734197082680381e-06 1.65280609507931e-05 2.093777715374797 3.977623308108938e-05 4.768570212121176e-22 0.0008968162079773561 0.0006598263245830414 0.20937777153747972</stand>
        <channel-parameters>0.08990967378870335 1.5956547044232452 0.1396561422953451 5.560661137427188e-07 5.9997627391805454e-05 0.0005252233609397592 0.00042156770280533067</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="2.1546265105643245" sigma-channel="1.889880687614051" sigma-noise="0.34422809656423803" total="2.8866169465149674">
        <stand>1.6787183763538773e-06 1.8957372570036413e-09 0.0002422485413026414 4.562258526246886e-09 1.5071036719790386e-20 0.001955587923630082 2.1546256093410876 2.422485413026415e-05</stand>
        <channel-parameters>0.09186824589103758 0.00017576349977775315 1.647656349070697e-05 0.14754331115923516 9.357534512320166e-09 1.595944084700438 0.9971974014662427</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="3.045829791384822" sigma-channel="1.0500699327072835" sigma-noise="0.3302689828720116" total="3.2386422437049913">
        <stand>2.455347294450282e-07 6.403826679274206e-09 0.0008932729245647481 1.5411372414719323e-08 2.388122249198649e-21 3.0458296310436705 0.0004133131287695036 8.932729245647055e-05</stand>
        <channel-parameters>0.11476570381607287 0.0006449218250453039 6.861835483246767e-05 0.12694695630172065 0.1338880084335596 0.0003438807367333093 1.027342995012038</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="2.154782351312618" sigma-channel="1.9052416444250078" sigma-noise="0.3000860077708409" total="2.8918997764859498">
        <stand>2.3323146640327822e-06 8.590315064891622e-09 0.0010860882388782102 2.0673349116898453e-08 1.270273094953761e-20 0.0005367319073522897 2.1547820080133895 0.00010860882388782107</stand>
        <channel-parameters>0.11071505926291168 0.0008728028370168897 9.04322087932932e-05 0.17599182948914296 2.1730910952350467e-09 1.6031752708010583 1.0082375991729124</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="2.1042208999045724" sigma-channel="1.6041012024290768" sigma-noise="0.2990159518136188" total="2.662761123846565">
        <stand>1.4734197082680381e-06 1.6528060950793103e-05 2.0937777638346526 3.977623308108939e-05 4.366458636694291e-22 0.0009023001987005015 0.0006340507390103391 0.20937777638346525</stand>
        <channel-parameters>0.08990967378870335 1.595478812733087 0.1396561422953451 5.560661137427188e-07 5.9997627391805454e-05 0.0005047059320644564 0.0004241515277948766</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="2.154405991362556" sigma-channel="1.8896888919121404" sigma-noise="0.34422809656423803" total="2.8863267774628794">
        <stand>1.6787183763538773e-06 1.89573725700322e-09 0.00024235432040545633 4.562258526247141e-09 1.3779233572379782e-20 0.001971557920256212 2.154405075479645 2.423543204054564e-05</stand>
        <channel-parameters>0.09186824589103758 0.00020463182668480388 1.647656349070697e-05 0.14754331115923516 9.357534512320166e-09 1.5957807339493286 0.9970953374455656</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="3.045450971281772" sigma-channel="1.0499449370215812" sigma-noise="0.3302689828720116" total="3.2382454493607575">
        <stand>2.455347294450282e-07 6.403826679274049e-09 0.0007292020674732467 1.5411372414718102e-08 1.674939261565711e-21 3.0454508523725052 0.0004326795534805095 7.29202067473204e-05</stand>
        <channel-parameters>0.11476570381607287 0.0006314199424453864 6.861835483246767e-05 0.12694695630172065 0.1338880084335596 0.00035999379952746243 1.027215236692447</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="2.154548686780137" sigma-channel="1.9050374956171021" sigma-noise="0.3000860077708409" total="2.8915911736400313">
        <stand>2.3323146640327822e-06 8.590315064891883e-09 0.0010860585967776514 2.0673349116899266e-08 1.2272129900400742e-20 0.0005637581603032593 2.1545483365565974 0.00010860585967776521</stand>
        <channel-parameters>0.11071505926291168 0.0008674697382269853 9.04322087932932e-05 0.17599182948914296 2.1730910952350467e-09 1.6030014173441298 1.008128268933837</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="4.208441734419937" sigma-channel="3.195541239303771" sigma-noise="0.2990159518136188" total="5.292624697022978">
        <stand>1.473419708268037e-06 1.6528060950793103e-05 4.1875554549961365 3.9776233081089395e-05 5.544409016474225e-22 0.0017963744113159324 0.0013067648563797314 0.4187555454996137</stand>
        <channel-parameters>0.08990967378870338 3.19122146300141 0.13965614229534512 5.560661137427189e-07 5.999762739180544e-05 0.0010401880074418668 0.0008444273181054544</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="4.309142761504029" sigma-channel="3.7676577218993974" sigma-noise="0.34422809656423803" total="5.734322020158527">
        <stand>1.6787183763538777e-06 1.8957372570032637e-09 0.00048455000842318727 4.562258526246732e-09 1.2918031474106045e-20 0.003919160845573228 4.309140951751454 4.8455000842318744e-05</stand>
        <channel-parameters>0.09186824589103756 0.0003659611630090319 1.6476563490706962e-05 0.14754331115923508 9.357534512320163e-09 3.1918064940253212 1.9943437709221468</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="6.091470171007288" sigma-channel="2.0660800683757254" sigma-noise="0.3302689828720116" total="6.440789803607808">
        <stand>2.455347294450282e-07 6.403826679274281e-09 0.0017044541686862525 1.5411372414717384e-08 1.2720392320693615e-23 6.091469872751757 0.0008363094698945099 0.00017044541686861666</stand>
        <channel-parameters>0.11476570381607282 0.0012830927087906431 6.861835483246773e-05 0.12694695630172054 0.13388800843355958 0.000695818004863695 2.054622110864281</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="4.309447870293256" sigma-channel="3.793324680183407" sigma-noise="0.3000860077708409" total="5.748974229210239">
        <stand>2.3323146640327822e-06 8.590315064891765e-09 0.002172161646543311 2.067334911689659e-08 1.2918031474106045e-20 0.0010869769411800644 4.309447180298383 0.00021721616465433108</stand>
        <channel-parameters>0.11071505926291177 0.0017429391246388272 9.043220879329317e-05 0.17599182948914285 2.173091095235048e-09 3.2062636148736527 2.0164205332262872</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="4.2084417775078515" sigma-channel="3.195365579470173" sigma-noise="0.2990159518136188" total="5.292518674560837">
        <stand>1.473419708268037e-06 1.6528060950793103e-05 4.187555503422764 3.977623308108939e-05 4.921004665550976e-22 0.0018018584020397395 0.0012809892708070293 0.41875555034227624</stand>
        <channel-parameters>0.08990967378870338 3.191045571311252 0.13965614229534512 5.560661137427189e-07 5.999762739180544e-05 0.001019670578566564 0.0008470111430950104</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="4.308922242302252" sigma-channel="3.767465314901693" sigma-noise="0.34422809656423803" total="5.734029889323792">
        <stand>1.6787183763538777e-06 1.895737257003436e-09 0.0004846557149930081 4.562258526246732e-09 1.5071036719790386e-20 0.00393513084219936 4.308920417890011 4.846557149930084e-05</stand>
        <channel-parameters>0.09186824589103756 0.0003948294899160822 1.6476563490706962e-05 0.14754331115923508 9.357534512320163e-09 3.191643143274212 1.9942417069014695</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="6.0910913509343985" sigma-channel="2.0659530157634722" sigma-noise="0.3302689828720116" total="6.440390773067837">
        <stand>2.455347294450282e-07 6.403826679274353e-09 0.0015404958153897369 1.541137241471968e-08 1.2184243553457768e-22 6.091091094080593 0.0008556758946055163 0.00015404958153896522</stand>
        <channel-parameters>0.11476570381607282 0.0012695908261907373 6.861835483246773e-05 0.12694695630172054 0.13388800843355958 0.0007119310676578485 2.054494352544689</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="4.3092142057607825" sigma-channel="3.793119613378953" sigma-noise="0.3000860077708409" total="5.748663765136248">
        <stand>2.3323146640327822e-06 8.590315064891813e-09 0.0021721320247684137 2.0673349116897453e-08 1.3779233572379782e-20 0.001114003194131034 4.309213508841592 0.00021721320247684135</stand>
        <channel-parameters>0.11071505926291177 0.0017376060258489233 9.043220879329317e-05 0.17599182948914285 2.173091095235048e-09 3.2060897614167243 2.016311202987212</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="0.1998036734767565" sigma-channel="0.21546175955133418" sigma-noise="0.2990159518136188" total="0.41923241430353125">
        <stand>2.341303326294783e-06 8.2699828469448e-06 0.08726268619041275 1.9902441446460353e-05 8.082740526506629e-21 0.1269487295416541 0.12694330769050682 0.008726268619041275</stand>
        <channel-parameters>0.08990967378870333 0.06657513535870029 0.06987836653624913 0.02210054557287002 0.1215146916678223 0.10104718200831178 0.05966572075150805</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="0.21839243600090752" sigma-channel="0.21472219244182442" sigma-noise="0.34422809656423803" total="0.4607535767562448">
        <stand>5.202319940617963e-07 1.16872309984464e-05 0.12343645449620644 2.812634982716651e-05 6.996916624443234e-22 0.17973960748041423 6.925072968631279e-05 0.012343645449620645</stand>
        <channel-parameters>0.09186824589103758 0.09778753475019321 0.10157810786546358 0.07378360519978122 0.07362953936282504 5.129442995800019e-05 0.0831865330429283</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="0.19983512238367684" sigma-channel="0.2509911478582261" sigma-noise="0.3302689828720116" total="0.46044351823931906">
        <stand>2.222950908304831e-06 8.25952046164695e-06 0.08715197924132745 1.9877262795593178e-05 1.345628278552713e-21 0.12697186520458206 0.12704644408941246 0.008715197924132742</stand>
        <channel-parameters>0.11476570381607284 0.06864180736450884 0.08850250548121853 0.15331084748550075 0.027679167465663828 0.10570393668084693 0.042864015653327266</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="0.21836249796803853" sigma-channel="0.244260326047345" sigma-noise="0.3000860077708409" total="0.44429370855261735">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.12354083592903108 2.815015482539037e-05 8.042932356599445e-22 0.17963076744334877 7.383993513992922e-05 0.012354083592903107</stand>
        <channel-parameters>0.11071505926291172 0.09881126722929609 0.12313828128855299 0.0879312847975574 0.08764804064964435 5.493750995397817e-05 0.08405050142031396</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="0.19962020581680445" sigma-channel="0.21533888566284037" sigma-noise="0.2990159518136188" total="0.4190818555937033">
        <stand>2.341303326294783e-06 8.2699828469448e-06 0.08734471980681002 1.9902441446460353e-05 8.082740526506629e-21 0.1267914339722811 0.12675475254483795 0.008734471980681</stand>
        <channel-parameters>0.08990967378870333 0.0664845317117591 0.06987836653624913 0.02210054557287002 0.1215146916678223 0.10089709165325769 0.05957709006980952</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="0.21816104336224387" sigma-channel="0.21461942147004565" sigma-noise="0.34422809656423803" total="0.46059604793927433">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 0.12332030053459651 2.812634982716651e-05 6.996916624443234e-22 0.17953902128282298 6.527306246137968e-05 0.01233203005345965</stand>
        <channel-parameters>0.09186824589103758 0.09764074496321763 0.10157810786546358 0.07378360519978122 0.07362953936282504 4.834814803736521e-05 0.0830936976788173</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="0.19964291264079215" sigma-channel="0.2508857324142743" sigma-noise="0.3302689828720116" total="0.4603026660188478">
        <stand>2.222950908304831e-06 8.25952046164695e-06 0.08723402429100038 1.987726279559317e-05 8.235245064742603e-21 0.12680366285096503 0.12685523419657588 0.008723402429100037</stand>
        <channel-parameters>0.11476570381607284 0.06854141490528763 0.08850250548121853 0.15331084748550075 0.027679167465663828 0.10554484810068233 0.04279950576894021</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="0.21810145973011275" sigma-channel="0.24416146034491623" sigma-noise="0.3000860077708409" total="0.44411110942421744">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.12342476402337996 2.8150154825390372e-05 3.788784621799982e-21 0.17939405204846515 0.00010391012618305065 0.012342476402337996</stand>
        <channel-parameters>0.11071505926291172 0.09866093943673183 0.12313828128855299 0.0879312847975574 0.08764804064964435 7.730997570193616e-05 0.08393974760643251</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="0.7989394099772789" sigma-channel="0.5649316049733409" sigma-noise="0.2990159518136188" total="1.0231629579649577">
        <stand>2.3413033262947835e-06 8.269982846944801e-06 0.3491737961623815 1.9902441446460353e-05 2.117121824922935e-21 0.5075589748125569 0.507490398043524 0.03491737961623813</stand>
        <channel-parameters>0.08990967378870336 0.26616463596438933 0.06987836653624914 0.02210054557287002 0.12151469166782225 0.40396359250066605 0.23852993698348435</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="0.8732226455677342" sigma-channel="0.5413657004226367" sigma-noise="0.34422809656423803" total="1.0835532256380593">
        <stand>5.202319940617963e-07 1.16872309984464e-05 0.4935715856602716 2.812634982716651e-05 1.7943112076826332e-21 0.71865755062527 0.00027103641790785144 0.04935715856602715</stand>
        <channel-parameters>0.09186824589103758 0.39092995432030947 0.10157810786546358 0.07378360519978122 0.07362953936282503 0.0002007582969510483 0.33260687912554676</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="0.7990520895136048" sigma-channel="0.5731615229048715" sigma-noise="0.3302689828720116" total="1.0373408187003936">
        <stand>2.2229509083048306e-06 8.25952046164695e-06 0.3487309855160897 1.9877262795593168e-05 7.894352567509249e-22 0.5076351572879026 0.507898961518395 0.03487309855160897</stand>
        <channel-parameters>0.11476570381607284 0.2744166407692036 0.08850250548121855 0.15331084748550075 0.027679167465663828 0.42257711385314084 0.17135929778672845</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="0.8730584205656231" sigma-channel="0.5583865957932334" sigma-noise="0.3000860077708409" total="1.078924560913291">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.4939892344764848 2.815015482539037e-05 1.375904914820149e-21 0.7181679966810696 0.00034046502712439905 0.049398923447648464</stand>
        <channel-parameters>0.11071505926291172 0.39501957722833797 0.12313828128855299 0.0879312847975574 0.08764804064964435 0.00025330873843784965 0.33603587496043363</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="0.7987559414363271" sigma-channel="0.5647441736715684" sigma-noise="0.2990159518136188" total="1.0229162111897632">
        <stand>2.3413033262947835e-06 8.2699828469448e-06 0.3492558278265097 1.9902441446460353e-05 9.365572818726882e-21 0.507401679243184 0.5073018428978552 0.03492558278265096</stand>
        <channel-parameters>0.08990967378870336 0.26607403231744825 0.06987836653624914 0.02210054557287002 0.12151469166782225 0.403813502145612 0.2384413063017859</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="0.8729912545048687" sigma-channel="0.541202666451806" sigma-noise="0.34422809656423803" total="1.0832852990236541">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 0.49345543446294043 2.81263498271665e-05 1.7943112076826332e-21 0.7184569644276789 0.0002670587506829183 0.04934554344629402</stand>
        <channel-parameters>0.09186824589103758 0.39078316453333384 0.10157810786546358 0.07378360519978122 0.07362953936282503 0.00019781201503041328 0.33251404376143573</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="0.7988598788891917" sigma-channel="0.5729768835145611" sigma-noise="0.3302689828720116" total="1.0370907463612942">
        <stand>2.2229509083048306e-06 8.25952046164695e-06 0.34881302861322167 1.987726279559317e-05 1.5071036719790386e-21 0.5074669549342856 0.5077077516255583 0.034881302861322155</stand>
        <channel-parameters>0.11476570381607284 0.2743162483099822 0.08850250548121855 0.15331084748550075 0.027679167465663828 0.4224180252729761 0.1712947879023414</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="0.872797383902406" sigma-channel="0.5582136129740864" sigma-noise="0.3000860077708409" total="1.0786238098226406">
        <stand>1.2251744925740992e-06 1.1697122595289552e-05 0.49387316533315945 2.8150154825390372e-05 1.375904914820149e-21 0.7179312812861861 0.0003705352181675204 0.049387316533315934</stand>
        <channel-parameters>0.11071505926291172 0.3948692494357738 0.12313828128855299 0.0879312847975574 0.08764804064964435 0.00027568120418580764 0.33592512114655226</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="2.396634750335057" sigma-channel="1.6266303384730445" sigma-noise="0.2990159518136188" total="2.911905720313334">
        <stand>2.341303326294784e-06 8.269982846944798e-06 1.0476034284813316 1.990244144646035e-05 1.3671583310095564e-20 1.5225196288682976 1.5222826389849036 0.10476034284813314</stand>
        <channel-parameters>0.08990967378870335 0.7984033042462267 0.06987836653624913 0.02210054557287003 0.12151469166782222 1.2117406871469438 0.7155011802687546</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="2.6194365373619797" sigma-channel="1.5492501796772755" sigma-noise="0.34422809656423803" total="3.062697646677064">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 1.4805985939886923 2.812634982716651e-05 1.2451266664983072e-21 2.155772065678219 0.0008091315864986211 0.1480598593988692</stand>
        <channel-parameters>0.09186824589103758 1.1726430731739532 0.10157810786546358 0.07378360519978121 0.07362953936282501 0.0005993286089325098 0.9977278020125294</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="2.3969640463284665" sigma-channel="1.6105274092426807" sigma-noise="0.3302689828720116" total="2.906598144973018">
        <stand>2.22295090830483e-06 8.259520461646948e-06 1.046275007976621 1.987726279559317e-05 9.042622031874231e-21 1.5227372695100911 1.5235056746623485 0.10462750079766207</stand>
        <channel-parameters>0.11476570381607287 0.8231495298483893 0.08850250548121853 0.15331084748550072 0.027679167465663828 1.2675722529792581 0.5140133834757984</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="2.6189142159579517" sigma-channel="1.5693633040918364" sigma-noise="0.3000860077708409" total="3.0678436177283452">
        <stand>1.2251744925740994e-06 1.1697122595289552e-05 1.4818516224996703 2.8150154825390365e-05 2.0756316196675596e-21 2.154267274648326 0.0010514652724163184 0.14818516224996703</stand>
        <channel-parameters>0.11071505926291168 1.1849084038924493 0.12313828128855307 0.0879312847975574 0.08764804064964435 0.0007822986810615066 1.0079968710674196</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="2.3964512744372075" sigma-channel="1.6264350734768405" sigma-noise="0.2990159518136188" total="2.9116456340747128">
        <stand>2.341303326294784e-06 8.2699828469448e-06 1.0476854434853418 1.990244144646035e-05 9.580873343295317e-21 1.522362333298925 1.5220940838392345 0.10476854434853414</stand>
        <channel-parameters>0.08990967378870335 0.7983127005992858 0.06987836653624913 0.02210054557287003 0.12151469166782222 1.21159059679189 0.7154125495870561</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="2.619205159766051" sigma-channel="1.549079285566568" sigma-noise="0.34422809656423803" total="3.062413310508686">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 1.4804824663809428 2.8126349827166507e-05 8.204127410801072e-22 2.155571479480628 0.0008051539192736881 0.14804824663809424</stand>
        <channel-parameters>0.09186824589103758 1.1724962833869772 0.10157810786546358 0.07378360519978121 0.07362953936282501 0.0005963823270118748 0.9976349666484184</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="2.396771828356359" sigma-channel="1.6103302981165768" sigma-noise="0.3302689828720116" total="2.9063304126135105">
        <stand>2.22295090830483e-06 8.259520461646948e-06 1.046357034411313 1.987726279559317e-05 9.365572818726882e-21 1.5225690671564742 1.5233144647695116 0.10463570344113128</stand>
        <channel-parameters>0.11476570381607287 0.8230491373891684 0.08850250548121853 0.15331084748550072 0.027679167465663828 1.267413164399093 0.5139488735914113</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="2.618653192766213" sigma-channel="1.5691786776126322" sigma-noise="0.3000860077708409" total="3.0675263451710815">
        <stand>1.2251744925740994e-06 1.1697122595289552e-05 1.4817355769292622 2.8150154825390362e-05 5.887123718668119e-22 2.1540305592534414 0.00108153546345944 0.14817355769292623</stand>
        <channel-parameters>0.11071505926291168 1.1847580760998857 0.12313828128855307 0.0879312847975574 0.08764804064964435 0.0008046711468094652 1.007886117253538</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="4.793177772373633" sigma-channel="3.2401245074141563" sigma-noise="0.2990159518136188" total="5.793303938217076">
        <stand>2.341303326294783e-06 8.269982846944803e-06 2.0952478925836147 1.9902441446460343e-05 1.0334425179284836e-20 3.0449606099519086 3.0444710003969715 0.20952478925836135</stand>
        <channel-parameters>0.08990967378870338 1.5967613066689834 0.0698783665362491 0.02210054557287003 0.12151469166782229 2.423406329116361 1.4309580451966595</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="5.238757362906609" sigma-channel="3.0840404212396177" sigma-noise="0.34422809656423803" total="6.0888732134699834">
        <stand>5.202319940617964e-07 1.1687230998446398e-05 2.9611390843590155 2.81263498271665e-05 9.966059438031031e-22 4.311443838257642 0.001616274339384776 0.2961139084359015</stand>
        <channel-parameters>0.09186824589103756 2.3452127514544174 0.10157810786546353 0.07378360519978122 0.07362953936282501 0.0011971840769047022 1.9954091863430024</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="4.793831993208725" sigma-channel="3.1998025891583586" sigma-noise="0.3302689828720116" total="5.7730961701450445">
        <stand>2.222950908304831e-06 8.25952046164695e-06 2.092591057293453 1.9877262795593168e-05 8.827321507305798e-21 3.0453904378433734 3.0469157443782784 0.20925910572934525</stand>
        <channel-parameters>0.11476570381607282 1.646248863467168 0.08850250548121855 0.15331084748550075 0.027679167465663828 2.5350649616684335 1.0279945120094032</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="5.237697897143748" sigma-channel="3.1180956343277466" sigma-noise="0.3000860077708409" total="6.102954305794664">
        <stand>1.2251744925740994e-06 1.1697122595289552e-05 2.963645182427768 2.815015482539037e-05 3.364070696381782e-23 4.308416191599209 0.0021179656403541984 0.29636451824277676</stand>
        <channel-parameters>0.11071505926291177 2.369741643888617 0.12313828128855299 0.0879312847975574 0.08764804064964431 0.0015757835949969934 2.015938365227898</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="4.792994271645542" sigma-channel="3.2399284566075215" sigma-noise="0.2990159518136188" total="5.793042467598625">
        <stand>2.341303326294783e-06 8.2699828469448e-06 2.0953298513497325 1.990244144646035e-05 7.104917310758325e-21 3.0448033143825364 3.044282445251303 0.20953298513497318</stand>
        <channel-parameters>0.08990967378870338 1.596670703022042 0.0698783665362491 0.02210054557287003 0.12151469166782229 2.4232562387613066 1.4308694145149614</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="5.238526030770119" sigma-channel="3.083868730559484" sigma-noise="0.34422809656423803" total="6.088587217478529">
        <stand>5.202319940617964e-07 1.1687230998446396e-05 2.9610230363802557 2.812634982716651e-05 4.835851626048813e-22 4.311243252060052 0.001612296672159843 0.2961023036380256</stand>
        <channel-parameters>0.09186824589103756 2.3450659616674425 0.10157810786546353 0.07378360519978122 0.07362953936282501 0.0011942377949840674 1.995316350978892</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="4.793639750437757" sigma-channel="3.199604174863681" sigma-noise="0.3302689828720116" total="5.772826563636688">
        <stand>2.222950908304831e-06 8.259520461646948e-06 2.0926730274824146 1.987726279559317e-05 1.0334425179284836e-20 3.045222235489757 3.046724534485441 0.2092673027482414</stand>
        <channel-parameters>0.11476570381607282 1.6461484710079468 0.08850250548121855 0.15331084748550075 0.027679167465663828 2.534905873088268 1.0279300021250162</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="5.237436919427097" sigma-channel="3.1179097916556087" sigma-noise="0.3000860077708409" total="6.1026353787474275">
        <stand>1.2251744925740994e-06 1.1697122595289553e-05 2.9635292164300973 2.8150154825390372e-05 2.0857238317567054e-22 4.308179476204326 0.002148035831397319 0.2963529216430096</stand>
        <channel-parameters>0.11071505926291177 2.369591316096053 0.12313828128855299 0.0879312847975574 0.08764804064964431 0.0015981560607449508 2.015827611414017</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="0.23681986873600214" sigma-channel="0.2154699212546006" sigma-noise="0.2990159518136188" total="0.43808843471678804">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.08723584355270254 1.9873791634629036e-05 1.1787703720121766e-20 0.1796270835723295 0.1270101070276096 0.008723584355270255</stand>
        <channel-parameters>0.08990967378870333 0.066486117638806 0.06977777575909604 0.02210110163898377 0.12157468929521412 0.1011003544432913 0.059699667140288286</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="0.21835671822875408" sigma-channel="0.23855523550352561" sigma-noise="0.34422809656423803" total="0.47231476712676734">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 0.12339856088822805 2.813091208569276e-05 3.059061619909834e-21 0.0001221814740402298 0.1797224628612713 0.012339856088822803</stand>
        <channel-parameters>0.09186824589103758 0.09779687051880954 0.1015945844289543 0.07375970595945383 0.07362953000529052 0.13312150391591954 3.9970244597615354e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="0.23676647968491935" sigma-channel="0.2560163411090851" sigma-noise="0.3302689828720116" total="0.48029192567082146">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.08720264349619625 1.9892674168007883e-05 2.8437610953414e-21 0.1795291773454978 0.12707201057215067 0.008720264349619623</stand>
        <channel-parameters>0.11476570381607284 0.06869597295567546 0.08857112383605101 0.026363891183780196 0.16156717589922343 0.10572520825512738 0.04280645649415542</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="0.21837253495703604" sigma-channel="0.265463695893408" sigma-noise="0.3000860077708409" total="0.45629940819684495">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.12339222170401978 2.8129481476273467e-05 3.812613455899353e-21 5.868888532902894e-05 0.1797461066872851 0.01233922217040198</stand>
        <channel-parameters>0.11071505926291172 0.098747858289176 0.12304784907975978 0.08806054469158546 0.0876480428227354 0.13373255957780097 1.940820367178457e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="0.2364653650208797" sigma-channel="0.21533397252431968" sigma-noise="0.2990159518136188" total="0.4378300218310375">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.08711978120181083 1.987379163462904e-05 2.6015480052019117e-21 0.17936818186212597 0.12679577629636804 0.008711978120181079</stand>
        <channel-parameters>0.08990967378870333 0.06638200838709554 0.06977777575909604 0.02210110163898377 0.12157468929521412 0.10092974665936191 0.05961362028357931</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="0.21817193448028108" sigma-channel="0.23840765168027137" sigma-noise="0.34422809656423803" total="0.47215483036691264">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.12339847276593231 2.813091208569276e-05 5.355600548639798e-21 0.00015039173079606273 0.17949795133260407 0.012339847276593228</stand>
        <channel-parameters>0.09186824589103758 0.09766310880513986 0.1015945844289543 0.07375970595945383 0.07362953000529052 0.1329552068828897 4.919890116400121e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="0.2365163726697658" sigma-channel="0.2559193056981656" sigma-noise="0.3302689828720116" total="0.4801169509788295">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.08731864048500063 1.9892674168007883e-05 2.8437610953414e-21 0.17926391503530856 0.12690016710402519 0.008731864048500064</stand>
        <channel-parameters>0.11476570381607284 0.06859361112807859 0.08857112383605101 0.026363891183780196 0.16156717589922343 0.10558223273775696 0.04274320805895089</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="0.21820500163079104" sigma-channel="0.265324753634356" sigma-noise="0.3000860077708409" total="0.45613842163061247">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.12339226104371055 2.8129481476273467e-05 3.812613455899353e-21 6.299366386197417e-05 0.17954250542153677 0.012339226104371055</stand>
        <channel-parameters>0.11071505926291172 0.09857932566224831 0.12304784907975978 0.08806054469158546 0.0876480428227354 0.1335810785866206 2.083177847749003e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="0.9467477133998826" sigma-channel="0.5649440170565829" sigma-noise="0.2990159518136188" total="1.142323734619455">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.34876927930342333 1.987379163462904e-05 1.0406192020807647e-20 0.7181199817240124 0.507718932013576 0.03487692793034234</stand>
        <channel-parameters>0.08990967378870336 0.2657883066776583 0.06977777575909604 0.02210110163898377 0.1215746892952141 0.4041455060972711 0.2386695982760897</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="0.8731496526526769" sigma-channel="0.6824731068058182" sigma-noise="0.34422809656423803" total="1.1604537215696775">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.49359411136841996 2.8130912085692753e-05 5.346629693449446e-21 0.0005310412812946687 0.7185530841520844 0.049359411136841995</stand>
        <channel-parameters>0.09186824589103758 0.3909868395047337 0.10159458442895428 0.07375970595945383 0.07362953000529052 0.5322365701141333 0.0001737239632400402</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="0.9466906541339494" sigma-channel="0.5754879814784698" sigma-noise="0.3302689828720116" total="1.1560654014795364">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.34898457084826295 1.9892674168007886e-05 6.781966523905674e-21 0.7177188159167076 0.5080302770864145 0.0348984570848263</stand>
        <channel-parameters>0.11476570381607284 0.2746303490813065 0.08857112383605101 0.0263638911837802 0.16156717589922343 0.42268636974445384 0.17113095332381484</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="0.873238803077078" sigma-channel="0.6961044090938171" sigma-noise="0.3000860077708409" total="1.156355900066749">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.49356894582608346 2.8129481476273474e-05 3.7677591799475966e-21 0.00024121270911553363 0.718679024850518 0.04935689458260834</stand>
        <channel-parameters>0.11071505926291172 0.39473863421631245 0.12304784907975976 0.08806054469158546 0.0876480428227354 0.5347030168244334 7.976817689569644e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="0.9463932107104334" sigma-channel="0.5647366407792144" sigma-noise="0.2990159518136188" total="1.1419273716644147">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.3486532197146301 1.987379163462904e-05 1.220036305887793e-21 0.7178610800138093 0.5075046012823345 0.03486532197146301</stand>
        <channel-parameters>0.08990967378870336 0.26568419742594784 0.06977777575909604 0.02210110163898377 0.1215746892952141 0.40397489831334177 0.23858355141938067</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="0.8729648688959523" sigma-channel="0.6822667905500179" sigma-noise="0.34422809656423803" total="1.1601933538329667">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.49359402324822144 2.8130912085692753e-05 3.0500907647194828e-21 0.0005592515380505015 0.718328572623417 0.04935940232482214</stand>
        <channel-parameters>0.09186824589103758 0.390853077791064 0.10159458442895428 0.07375970595945383 0.07362953000529052 0.5320702730811037 0.00018295261980642608</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="0.9464405460630354" sigma-channel="0.575315316398542" sigma-noise="0.3302689828720116" total="1.155774641338944">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.3491005650765245 1.9892674168007883e-05 2.1888886664457466e-21 0.7174535536065182 0.507858433618289 0.03491005650765244</stand>
        <channel-parameters>0.11476570381607284 0.2745279872537096 0.08857112383605101 0.0263638911837802 0.16156717589922343 0.4225433942270835 0.17106770488861034</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="0.8730712697432442" sigma-channel="0.6958924863618141" sigma-noise="0.3000860077708409" total="1.1561018150170639">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 0.493568985164838 2.8129481476273467e-05 3.7677591799475966e-21 0.00024551748764847884 0.7184754235847697 0.04935689851648379</stand>
        <channel-parameters>0.11071505926291172 0.39457010158938477 0.12304784907975976 0.08806054469158546 0.0876480428227354 0.534551535833253 8.119175170140192e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="2.839888632154716" sigma-channel="1.6266469716726553" sigma-noise="0.2990159518136188" total="3.2863898662411324">
        <stand>8.678836180267464e-07 8.2580781038483e-06 1.0461917665359886 1.987379163462904e-05 3.4448083930949455e-21 2.154101043461834 1.5229424653094863 0.10461917665359884</stand>
        <channel-parameters>0.08990967378870335 0.7972608107812644 0.06977777575909604 0.022101101638983774 0.12157468929521408 1.212265910507884 0.7159227479715601</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="2.61926416625981" sigma-channel="1.9884910835791896" sigma-noise="0.34422809656423803" total="3.3065290781408345">
        <stand>2.1989503704156736e-06 1.1689126735703405e-05 1.4807822459761133 2.813091208569276e-05 8.719671245021581e-21 0.0016213341006398394 2.155434740927586 0.1480782245976113</stand>
        <channel-parameters>0.09186824589103758 1.1728267568005313 0.10159458442895426 0.07375970595945382 0.07362953000529049 1.5965434133093703 0.0005304005462865063</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="2.8398218401211097" sigma-channel="1.611695203279326" sigma-noise="0.3302689828720116" total="3.281954770095064">
        <stand>2.468485637749859e-06 8.265924288326226e-06 1.0470697185519018 1.9892674168007883e-05 8.073769671316279e-21 2.152891185439933 1.5239189877911181 0.10470697185519014</stand>
        <channel-parameters>0.11476570381607287 0.8237886854163226 0.08857112383605098 0.026363891183780196 0.16156717589922348 1.2679161337159912 0.5133296115362399</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="2.619548869363803" sigma-channel="2.004366122632746" sigma-noise="0.3000860077708409" total="3.312034336265681">
        <stand>1.1071401714586826e-06 1.1688532280224663e-05 1.4807068768209997 2.812948147627347e-05 1.0765026228421704e-20 0.0007279429058795459 2.1558334732858055 0.14807068768209997</stand>
        <channel-parameters>0.11071505926291168 1.1840473700220093 0.12304784907975978 0.08806054469158547 0.08764804282273539 1.6039575694821198 0.00024072810549279484</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="2.8395341382353947" sigma-channel="1.6264309279964853" sigma-noise="0.2990159518136188" total="3.285976601436282">
        <stand>8.678836180267464e-07 8.258078103848299e-06 1.0460757305181716 1.987379163462904e-05 6.889616786189891e-21 2.1538421417516305 1.5227281345782449 0.10460757305181717</stand>
        <channel-parameters>0.08990967378870335 0.7971567015295541 0.06977777575909604 0.022101101638983774 0.12157468929521408 1.2120953027239545 0.7158367011148509</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="2.619079382512745" sigma-channel="1.9882786739782348" sigma-noise="0.34422809656423803" total="3.30625496290958">
        <stand>2.1989503704156736e-06 1.1689126735703405e-05 1.4807821578738112 2.8130912085692753e-05 1.0119124654716402e-20 0.0016495443573956718 2.1552102293989193 0.14807821578738103</stand>
        <channel-parameters>0.09186824589103758 1.1726929950868614 0.10159458442895426 0.07375970595945382 0.07362953000529049 1.5963771162763405 0.0005396292028528923</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="2.8395717232748736" sigma-channel="1.6115102598628903" sigma-noise="0.3302689828720116" total="3.2816475268244316">
        <stand>2.468485637749859e-06 8.265924288326226e-06 1.0471856892224602 1.9892674168007883e-05 6.351365474768805e-21 2.1526259231297438 1.5237471443229922 0.10471856892224607</stand>
        <channel-parameters>0.11476570381607287 0.8236863235887255 0.08857112383605098 0.026363891183780196 0.16156717589922348 1.2677731581986207 0.5132663631010356</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="2.6193813360249893" sigma-channel="2.0041453455781975" sigma-noise="0.3000860077708409" total="3.311768222834843">
        <stand>1.1071401714586826e-06 1.1688532280224663e-05 1.4807069161517645 2.8129481476273474e-05 9.042622031874231e-21 0.0007322476844124911 2.155629872020057 0.14807069161517647</stand>
        <channel-parameters>0.11071505926291168 1.183878837395082 0.12304784907975978 0.08806054469158547 0.08764804282273539 1.6038060884909389 0.0002421516802985003</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="5.679600002365397" sigma-channel="3.2401472166835137" sigma-noise="0.2990159518136188" total="6.545671906847298">
        <stand>8.678836180267458e-07 8.2580781038483e-06 2.092325475279975 1.987379163462904e-05 6.889616786189891e-21 4.308072636068567 3.0457777652533524 0.20923254752799755</stand>
        <channel-parameters>0.08990967378870338 1.5944695669366733 0.06977777575909604 0.022101101638983774 0.12157468929521414 2.4244465171238034 1.4318024725147653</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="5.238435939140741" sigma-channel="3.9656869910890826" sigma-noise="0.34422809656423803" total="6.57923835882534">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 2.9615644478708694 2.8130912085692753e-05 8.612020982737363e-21 0.003256773329657594 4.310757226090839 0.29615644478708686</stand>
        <channel-parameters>0.09186824589103756 2.3455866327442276 0.10159458442895426 0.07375970595945383 0.07362953000529053 3.1930036781022264 0.0010654154208562057</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="5.679518633140373" sigma-channel="3.2009693098754877" sigma-noise="0.3302689828720116" total="6.527803154814087">
        <stand>2.4684856377498597e-06 8.265924288326226e-06 2.0941974621997717 1.9892674168007883e-05 7.535518359895193e-21 4.305649739724772 3.047752053848173 0.20941974621997714</stand>
        <channel-parameters>0.11476570381607282 1.6475261899188471 0.08857112383605101 0.026363891183780196 0.16156717589922337 2.5357607796732973 1.0266275988548776</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="5.239013970840402" sigma-channel="3.992560942428315" sigma-noise="0.3000860077708409" total="6.5937744788341695">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 2.9614137733208667 2.812948147627347e-05 9.688523605579533e-21 0.0014580382010255645 4.311565145938737 0.29614137733208656</stand>
        <channel-parameters>0.11071505926291177 2.368010473730555 0.12304784907975978 0.08806054469158546 0.08764804282273542 3.2078393984686495 0.0004821679983884424</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="5.679245538050919" sigma-channel="3.2399303035660045" sigma-noise="0.2990159518136188" total="6.545256969201101">
        <stand>8.678836180267458e-07 8.2580781038483e-06 2.0922095188283447 1.9873791634629042e-05 6.889616786189891e-21 4.307813734358364 3.0455634345221108 0.2092209518828345</stand>
        <channel-parameters>0.08990967378870338 1.5943654576849637 0.06977777575909604 0.022101101638983774 0.12157468929521414 2.424275909339874 1.4317164256580572</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="5.238251155428119" sigma-channel="3.965473982153785" sigma-noise="0.34422809656423803" total="6.578962840216295">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 2.9615643598289796 2.813091208569275e-05 1.0119124654716402e-20 0.003284983586413427 4.3105327145621715 0.2961564359828979</stand>
        <channel-parameters>0.09186824589103756 2.345452871030558 0.10159458442895426 0.07375970595945383 0.07362953000529053 3.1928373810691966 0.0010746440774225918</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="5.679268486677536" sigma-channel="3.2007830762962217" sigma-noise="0.3302689828720116" total="6.527494193511026">
        <stand>2.4684856377498597e-06 8.265924288326228e-06 2.0943133533489533 1.9892674168007886e-05 5.81311416334772e-21 4.305384477414581 3.047580210380048 0.20943133533489522</stand>
        <channel-parameters>0.11476570381607282 1.64742382809125 0.08857112383605101 0.026363891183780196 0.16156717589922337 2.535617804155928 1.0265643504196735</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="5.238846437486153" sigma-channel="3.9923392772025195" sigma-noise="0.3000860077708409" total="6.593507148090091">
        <stand>1.1071401714586826e-06 1.1688532280224665e-05 2.9614138126246616 2.8129481476273467e-05 9.042622031874231e-21 0.0014623429795585102 4.31136154467299 0.2961413812624662</stand>
        <channel-parameters>0.11071505926291177 2.3678419411036282 0.12304784907975978 0.08806054469158546 0.08764804282273542 3.20768791747747 0.0004835915731941479</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="0.24314173404599634" sigma-channel="0.21153953317790686" sigma-noise="0.2990159518136188" total="0.4396332748678438">
        <stand>1.1503598497665445e-06 6.853281703293507e-09 1.388092299536548e-06 1.6493025480247338e-08 1.9915298522580155e-21 0.21991708583050354 0.10370331813130781 1.3880922995394928e-07</stand>
        <channel-parameters>0.08990967378870333 5.006263260254187e-05 5.790775382512231e-05 0.02543057604397659 0.14036219562530722 0.08254809373352857 0.09748215661871491</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="0.20628395537448885" sigma-channel="0.22924839661549884" sigma-noise="0.34422809656423803" total="0.4621697524286499">
        <stand>6.469488502637444e-07 9.539007307331016e-06 0.10073392662714006 2.295646047943734e-05 3.059061619909834e-21 0.1037826092133321 0.14674277644213823 0.010073392662714004</stand>
        <channel-parameters>0.09186824589103758 0.07981385176995387 0.08290709008167291 9.748543107743075e-06 0.12018178621400687 0.1086932527953052 0.06792150757798783</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="0.19136752248330238" sigma-channel="0.2558561895740552" sigma-noise="0.3302689828720116" total="0.4595231435434621">
        <stand>2.720127519736506e-06 1.349484363986727e-05 0.14243701313685708 3.247652871140095e-05 4.04585569084849e-21 0.0732494216004505 0.10375386216377291 0.01424370131368571</stand>
        <channel-parameters>0.11476570381607284 0.11215076868981515 0.14460009860758802 0.07338216586946236 0.07724905244722433 0.08632427105818334 3.728943169255599e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="0.20626369207103235" sigma-channel="0.2568536549130734" sigma-noise="0.3000860077708409" total="0.4456120765518132">
        <stand>7.264841284142499e-07 9.545934422177998e-06 0.1008070002578312 2.297313119087489e-05 1.0702230242089245e-20 0.10364328079462168 0.14676208154523857 0.01008070002578312</stand>
        <channel-parameters>0.11071505926291172 0.08064807641552138 0.10049223203949306 5.2762500824254614e-05 0.14311038181648655 0.10919217765398793 0.06862695488253084</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="0.2427909341763902" sigma-channel="0.21141949915107938" sigma-noise="0.2990159518136188" total="0.439381590167979">
        <stand>1.1503598497665445e-06 6.853281703293247e-09 0.0001434867508267694 1.6493025480244277e-08 1.9915298522580155e-21 0.21961171264648593 0.10352831782206132 1.4348675082677233e-05</stand>
        <channel-parameters>0.08990967378870333 6.020305943780874e-05 5.790775382512231e-05 0.02543057604397659 0.14036219562530722 0.08240879306127064 0.09733950313354325</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="0.20606916410252035" sigma-channel="0.22911948490169848" sigma-noise="0.34422809656423803" total="0.4620099795672919">
        <stand>6.469488502637444e-07 9.539007307331018e-06 0.10066685424003696 2.295646047943734e-05 7.625226911798707e-22 0.10368061401449427 0.14655946354660263 0.010066685424003694</stand>
        <channel-parameters>0.09186824589103758 0.07969286017003993 0.08290709008167291 9.748543107743075e-06 0.12018178621400687 0.10855747183641792 0.0678457049966563</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="0.1912907316995076" sigma-channel="0.2557448410195254" sigma-noise="0.3302689828720116" total="0.45942917712042236">
        <stand>2.720127519736506e-06 1.349484363986727e-05 0.14248434516253475 3.247652871140095e-05 4.04585569084849e-21 0.07315441212475303 0.10361355255959365 0.014248434516253477</stand>
        <channel-parameters>0.11476570381607284 0.1119864730714236 0.14460009860758802 0.07338216586946236 0.07724905244722433 0.08620753203709397 3.6273805898309434e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="0.20603408279349664" sigma-channel="0.25673283625835835" sigma-noise="0.3000860077708409" total="0.4454361958189519">
        <stand>7.264841284142499e-07 9.545934422177998e-06 0.10074003535033973 2.2973131190874897e-05 3.812613455899353e-21 0.10348749464629406 0.1465958418078825 0.01007400353503397</stand>
        <channel-parameters>0.11071505926291172 0.08050751716574094 0.10049223203949306 5.2762500824254614e-05 0.14311038181648655 0.10906849394261357 0.06853652534778534</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="0.9720406954546205" sigma-channel="0.5377719079140809" sigma-noise="0.2990159518136188" total="1.150422651898187">
        <stand>1.1503598497665445e-06 6.85328170329302e-09 0.0002187020478494988 1.6493025480245892e-08 1.220036305887793e-21 0.8792102835459877 0.4145507720613615 2.187020478495107e-05</stand>
        <channel-parameters>0.08990967378870336 0.00021546117066304635 5.790775382512231e-05 0.025430576043976586 0.14036219562530722 0.32998342392572727 0.3897146462471021</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="0.8248136230831635" sigma-channel="0.627827386925765" sigma-noise="0.34422809656423803" total="1.092235195853827">
        <stand>6.469488502637444e-07 9.539007307331018e-06 0.4028350971297977 2.295646047943734e-05 3.0500907647194828e-21 0.41497744405507175 0.5866961364252496 0.04028350971297976</stand>
        <channel-parameters>0.09186824589103758 0.3190739196799447 0.08290709008167291 9.748543107743075e-06 0.12018178621400687 0.4345693397428899 0.2715723264399541</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="0.7653548305474828" sigma-channel="0.604620196841132" sigma-noise="0.3302689828720116" total="1.0297626911662165">
        <stand>2.720127519736506e-06 1.3494843639867266e-05 0.5698190511491582 3.247652871140096e-05 2.4041891910141806e-21 0.29285517218825574 0.41480498424882273 0.056981905114915805</stand>
        <channel-parameters>0.11476570381607284 0.44835663133167336 0.14460009860758805 0.07338216586946236 0.07724905244722434 0.3451219757010992 0.00014763428807884995</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="0.824710339898205" sigma-channel="0.6423798528520311" sigma-noise="0.3000860077708409" total="1.0875893674292016">
        <stand>7.264841284142497e-07 9.545934422177998e-06 0.4031275528732588 2.2973131190874897e-05 8.360837037407523e-21 0.41433944395599526 0.5867989665749201 0.04031275528732586</stand>
        <channel-parameters>0.11071505926291172 0.3223814667874148 0.10049223203949309 5.276250082425463e-05 0.14311038181648655 0.4365831850488903 0.2743721752280051</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="0.971689895569221" sigma-channel="0.5375830605945623" sigma-noise="0.2990159518136188" total="1.1500379731246029">
        <stand>1.1503598497665445e-06 6.85328170329328e-09 0.0003607973246557249 1.649302548024436e-08 5.81311416334772e-21 0.8789049103619702 0.41437577175211493 3.6079732465573666e-05</stand>
        <channel-parameters>0.08990967378870336 0.0002256015974983592 5.790775382512231e-05 0.025430576043976586 0.14036219562530722 0.3298441232534694 0.3895719927619305</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="0.8245988325957172" sigma-channel="0.6276391254673376" sigma-noise="0.34422809656423803" total="1.091964783772747">
        <stand>6.469488502637444e-07 9.53900730733102e-06 0.4027680263389102 2.2956460479437345e-05 7.535518359895193e-22 0.41487544885623384 0.5865128235297139 0.040276802633891017</stand>
        <channel-parameters>0.09186824589103758 0.3189529280800307 0.08290709008167291 9.748543107743075e-06 0.12018178621400687 0.43443355878400264 0.2714965238586225</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="0.7652780389091924" sigma-channel="0.604431731701107" sigma-noise="0.3302689828720116" total="1.0295949670483104">
        <stand>2.720127519736506e-06 1.3494843639867266e-05 0.5698663820484092 3.247652871140096e-05 2.4041891910141806e-21 0.2927601627125584 0.41466467464464357 0.056986638204840935</stand>
        <channel-parameters>0.11476570381607284 0.4481923357132817 0.14460009860758805 0.07338216586946236 0.07724905244722434 0.34500523668001004 0.00014661866228461322</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="0.8244807314035809" sigma-channel="0.6421866333352203" sigma-noise="0.3000860077708409" total="1.0873011360934235">
        <stand>7.264841284142497e-07 9.545934422177998e-06 0.4030605895594249 2.2973131190874897e-05 3.7677591799475966e-21 0.41418365780766764 0.5866327268375641 0.040306058955942504</stand>
        <channel-parameters>0.11071505926291172 0.3222409075376344 0.10049223203949309 5.276250082425463e-05 0.14311038181648655 0.4364595013375159 0.2742817456932596</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="2.915771279206298" sigma-channel="1.5410133702945716" sigma-noise="0.2990159518136188" total="3.3114732219225282">
        <stand>1.150359849766544e-06 6.853281703293699e-09 0.0007982158496857678 1.649302548024242e-08 1.8300544588316895e-21 2.6373254774539463 1.2434773158748385 7.98215849685859e-05</stand>
        <channel-parameters>0.08990967378870335 0.0006565239388244872 5.790775382512229e-05 0.025430576043976586 0.14036219562530722 0.9898109711049244 1.1690012852561342</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="2.4742260734264065" sigma-channel="1.8189941528991347" sigma-noise="0.34422809656423803" total="3.090150056739726">
        <stand>6.469488502637443e-07 9.539007307331016e-06 1.2084382137876766 2.2956460479437345e-05 9.257922556442665e-21 1.2448303369663771 1.7599050963802125 0.12084382137876762</stand>
        <channel-parameters>0.09186824589103758 0.9571007674399198 0.08290709008167291 9.748543107743071e-06 0.12018178621400687 1.303572238269782 0.8146411767385304</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="2.2959876905277907" sigma-channel="1.7105393473683703" sigma-noise="0.3302689828720116" total="2.8821141432979123">
        <stand>2.720127519736506e-06 1.349484363986727e-05 1.70950448915303 3.247652871140096e-05 7.858469146747844e-21 0.87847050708907 1.2442746431422893 0.170950448915303</stand>
        <channel-parameters>0.11476570381607287 1.3449055983766283 0.14460009860758813 0.07338216586946236 0.07724905244722434 1.0352491880822088 0.00044188723844233783</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="2.4739014053400217" sigma-channel="1.8358718375793657" sigma-noise="0.3000860077708409" total="3.095264961101103">
        <stand>7.264841284142493e-07 9.545934422177998e-06 1.2093156885060274 2.29731311908749e-05 9.903824130147969e-21 1.242862545719658 1.7602306599874042 0.12093156885060272</stand>
        <channel-parameters>0.11071505926291168 0.9670038411124641 0.10049223203949309 5.2762500824254586e-05 0.14311038181648658 1.3096258714352962 0.8230260961492698</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="2.9154204793113316" sigma-channel="1.5408156845374574" sigma-noise="0.2990159518136188" total="3.311072346588572">
        <stand>1.150359849766544e-06 6.8532817032937735e-09 0.0009402822678299025 1.6493025480243427e-08 9.688523605579533e-21 2.6370201042699275 1.2433023155655916 9.402822678299938e-05</stand>
        <channel-parameters>0.08990967378870335 0.0006666643656597147 5.790775382512229e-05 0.025430576043976586 0.14036219562530722 0.9896716704326662 1.1688586317709633</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="2.474011289658386" sigma-channel="1.818799235872765" sigma-noise="0.34422809656423803" total="3.089863347177791">
        <stand>6.469488502637443e-07 9.539007307331016e-06 1.2083711566184474 2.295646047943734e-05 1.1949179113548092e-20 1.2447283417675397 1.7597217834846772 0.12083711566184471</stand>
        <channel-parameters>0.09186824589103758 0.9569797758400063 0.08290709008167291 9.748543107743071e-06 0.12018178621400687 1.3034364573108952 0.8145653741571992</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="2.2959108916600894" sigma-channel="1.7103395178947303" sigma-noise="0.3302689828720116" total="2.8819343660054293">
        <stand>2.720127519736506e-06 1.349484363986727e-05 1.7095518104396719 3.247652871140096e-05 8.073769671316279e-21 0.8783754976133723 1.2441343335381099 0.17095518104396715</stand>
        <channel-parameters>0.11476570381607287 1.3447413027582364 0.14460009860758813 0.07338216586946236 0.07724905244722434 1.0351324490611193 0.00044087161264805416</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="2.473671803559768" sigma-channel="1.835669031734675" sigma-noise="0.3000860077708409" total="3.0949611625763898">
        <stand>7.264841284142493e-07 9.545934422177998e-06 1.2092487387920237 2.2973131190874904e-05 1.1195627277558573e-20 1.242706759571331 1.7600644202500486 0.12092487387920241</stand>
        <channel-parameters>0.11071505926291168 0.9668632818626839 0.10049223203949309 5.2762500824254586e-05 0.14311038181648658 1.309502187723922 0.8229356666145243</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="5.831367157115392" sigma-channel="3.0680585925378017" sigma-noise="0.2990159518136188" total="6.5960015909464484">
        <stand>1.1503598497665447e-06 6.853281703293566e-09 0.0016675136160918252 1.6493025480243066e-08 1.0334425179284836e-20 5.274498268315883 2.4868671315950523 0.00016675136160920076</stand>
        <channel-parameters>0.08990967378870338 0.0013181180910665127 5.79077538251223e-05 0.025430576043976583 0.14036219562530725 1.979552291873719 2.337931243769683</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="4.94834474325699" sigma-channel="3.6256004675190545" sigma-noise="0.34422809656423803" total="6.1440692892136">
        <stand>6.469488502637447e-07 9.539007307331016e-06 2.416842876000105 2.2956460479437352e-05 9.257922556442665e-21 2.489609676333336 3.5197185363126575 0.24168428760001037</stand>
        <channel-parameters>0.09186824589103756 1.9141410390798832 0.08290709008167288 9.748543107743075e-06 0.1201817862140069 2.6070765860601206 1.6292444521863956</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="4.591936991368237" sigma-channel="3.400999510689148" sigma-noise="0.3302689828720116" total="5.723789007768465">
        <stand>2.720127519736507e-06 1.3494843639867266e-05 3.419032655173543 3.247652871140096e-05 7.104917310758325e-21 1.7568935094402913 2.4884791314824883 0.3419032655173542</stand>
        <channel-parameters>0.11476570381607282 2.689729048944061 0.14460009860758802 0.07338216586946236 0.07724905244722435 2.070440006653873 0.0008832666639875203</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="4.947687997987751" sigma-channel="3.654099845659742" sigma-noise="0.3000860077708409" total="6.158093359112253">
        <stand>7.2648412841425e-07 9.545934422177998e-06 2.41859787920126 2.2973131190874904e-05 7.966119409032062e-21 2.485647198365153 3.5203782001061317 0.24185978792012602</stand>
        <channel-parameters>0.11071505926291177 1.933937402600038 0.10049223203949305 5.276250082425465e-05 0.14311038181648655 2.619189901014906 1.6460069775311668</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="5.831016357191012" sigma-channel="3.067860013075081" sigma-noise="0.2990159518136188" total="6.595599090082202">
        <stand>1.1503598497665447e-06 6.853281703293833e-09 0.0018094826189395162 1.6493025480241346e-08 7.750818884463627e-21 5.274192895131866 2.486692131285806 0.0001809482618939698</stand>
        <channel-parameters>0.08990967378870338 0.0013282585179019053 5.79077538251223e-05 0.025430576043976583 0.14036219562530725 1.979412991201461 2.337788590284512</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="4.948129982171624" sigma-channel="3.625404889710197" sigma-noise="0.34422809656423803" total="6.143780913839994">
        <stand>6.469488502637447e-07 9.539007307331021e-06 2.4167758648121427 2.2956460479437355e-05 1.1841528851263874e-20 2.4895076811344983 3.519535223417123 0.24167758648121423</stand>
        <channel-parameters>0.09186824589103756 1.9140200474799685 0.08290709008167288 9.748543107743075e-06 0.1201817862140069 2.6069408051012335 1.6291686496050635</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="4.591860168098371" sigma-channel="3.400798507242344" sigma-noise="0.3302689828720116" total="5.723607943533298">
        <stand>2.720127519736507e-06 1.3494843639867266e-05 3.4190799440118607 3.247652871140096e-05 7.535518359895193e-21 1.7567984999645938 2.488338821878309 0.34190799440118613</stand>
        <channel-parameters>0.11476570381607282 2.6895647533256692 0.14460009860758802 0.07338216586946236 0.07724905244722435 2.070323267632783 0.0008822510381932321</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="4.947458418873285" sigma-channel="3.653896066140348" sigma-noise="0.3000860077708409" total="6.1577879860138">
        <stand>7.2648412841425e-07 9.545934422178e-06 2.4185309753948414 2.2973131190874897e-05 9.688523605579533e-21 2.485491412216825 3.5202119603687745 0.2418530975394842</stand>
        <channel-parameters>0.11071505926291177 1.9337968433502568 0.10049223203949305 5.276250082425465e-05 0.14311038181648655 2.619066217303531 1.6459165479964208</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="0.19133898368333133" sigma-channel="0.2164632925234606" sigma-noise="0.2990159518136188" total="0.415785405138362">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.14247018984010237 3.2484057760818036e-05 5.337658838259095e-21 0.07333558009663234 0.10359423527060255 0.014247018984010238</stand>
        <channel-parameters>0.08990967378870333 0.10866322440164658 0.11405298696149853 0.061520615837748184 0.05807046493322033 0.08246126351080786 4.844263432532444e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="0.20628093508705675" sigma-channel="0.22940827220153484" sigma-noise="0.34422809656423803" total="0.462247727954527">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.1008092176584321 2.2973676456279848e-05 7.616256056608356e-21 0.10386257306818406 0.14662969047410698 0.01008092176584321</stand>
        <channel-parameters>0.09186824589103758 0.07987543053250883 0.08296926545684472 0.1204783742051774 5.474807605324824e-05 0.1086094893419425 0.06792153203957668</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="0.2431753167060466" sigma-channel="0.2405371165147498" sigma-noise="0.3302689828720116" total="0.475468127347806">
        <stand>9.099361126656497e-07 7.103205792614689e-09 0.00014613409059464116 1.7094489793524537e-08 6.988296193283756e-21 0.21995001898966451 0.10371211227228865 1.4613409059464023e-05</stand>
        <channel-parameters>0.11476570381607284 6.128290196364167e-05 7.611234968353842e-05 0.1769733997126245 0.0320491612499434 0.08628953472284143 0.0699593550198559</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="0.20626996324801136" sigma-channel="0.2571729388891567" sigma-noise="0.3000860077708409" total="0.44579909185087296">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 0.10090656577629348 2.299587914415984e-05 4.306010491368681e-21 0.10372854380748164 0.14664150143608323 0.010090656577629345</stand>
        <channel-parameters>0.11071505926291172 0.08071436657540246 0.10059173926734721 0.14364394928839977 1.8269214411269193e-05 0.10910246507590374 0.0686269391873638</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="0.19126912970895363" sigma-channel="0.2163471423089906" sigma-noise="0.2990159518136188" total="0.41569280172248774">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.1425175799552718 3.248405776081803e-05 3.0411199095291314e-21 0.07324793164083278 0.10346132631633911 0.014251757995527177</stand>
        <channel-parameters>0.08990967378870333 0.10851203635113628 0.11405298696149853 0.061520615837748184 0.05807046493322033 0.0823554676596021 5.0522446297978475e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="0.20606845575860397" sigma-channel="0.22928051512666828" sigma-noise="0.34422809656423803" total="0.4620895427725285">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.10074209505197615 2.2973676456279838e-05 7.616256056608356e-21 0.10375598485486011 0.14645287308194982 0.010074209505197617</stand>
        <channel-parameters>0.09186824589103758 0.07975090193267187 0.08296926545684472 0.1204783742051774 5.474807605324824e-05 0.10847851964128455 0.0678457351061366</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="0.24281630642866306" sigma-channel="0.24045550525313172" sigma-noise="0.3302689828720116" total="0.4752433163354435">
        <stand>9.099361126656497e-07 7.103205792615465e-09 4.01750848691755e-06 1.7094489793523005e-08 2.395218335823829e-21 0.21963421934776522 0.1035401774289867 4.0175084869166965e-07</stand>
        <channel-parameters>0.11476570381607284 5.669497140095671e-05 7.611234968353842e-05 0.1769733997126245 0.0320491612499434 0.08614648318039268 0.06985502644557401</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="0.20602288187700993" sigma-channel="0.25704525387456423" sigma-noise="0.3000860077708409" total="0.4456111561172911">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 0.10083953451256192 2.299587914415984e-05 2.8706736609124542e-22 0.1036074797249407 0.146426157282378 0.010083953451256188</stand>
        <channel-parameters>0.11071505926291172 0.08060080298546554 0.10059173926734721 0.14364394928839977 1.8269214411269193e-05 0.10894224728094912 0.06853650850139148</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="0.7652510862918632" sigma-channel="0.5706732717702304" sigma-noise="0.2990159518136188" total="1.0003438147071337">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.5699518450970682 3.2484057760818036e-05 1.6147539342632556e-21 0.29321084770283 0.414177577651015 0.0569951845097068</stand>
        <channel-parameters>0.08990967378870336 0.43442611553082094 0.11405298696149854 0.06152061583774818 0.05807046493322033 0.3296863602664229 0.00019689025526029692</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="0.8248050107217731" sigma-channel="0.6277881874439133" sigma-noise="0.34422809656423803" total="1.0922061602417819">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.40313618592533895 2.2973676456279838e-05 7.499634939133788e-21 0.4152904099527503 0.5862535358081921 0.04031361859253391</stand>
        <channel-parameters>0.09186824589103758 0.3193149292302799 0.08296926545684469 0.1204783742051774 5.474807605324825e-05 0.43424150281678303 0.27157243275814663</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="0.9721627112810122" sigma-channel="0.49267174060880226" sigma-noise="0.3302689828720116" total="1.1388166587502435">
        <stand>9.099361126656497e-07 7.103205792615255e-09 0.00037135979814319946 1.709448979352196e-08 3.9471762837546245e-22 0.8793263764958089 0.4145905468242017 3.7135979814319594e-05</stand>
        <channel-parameters>0.11476570381607284 0.0002382497120105173 7.611234968353842e-05 0.17697339971262452 0.03204916124994339 0.3449435615776926 0.2796809272180008</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="0.8247092145613092" sigma-channel="0.6423869566349257" sigma-noise="0.3000860077708409" total="1.0875927099318268">
        <stand>2.7271856968674783e-06 9.555386789314745e-06 0.4035257154119579 2.299587914415984e-05 1.2630964108014798e-20 0.4147325791061151 0.5862429895137752 0.0403525715411958</stand>
        <channel-parameters>0.11071505926291172 0.3226871209167045 0.10059173926734723 0.1436439492883998 1.8269214411269183e-05 0.4361695336111831 0.2743721107204967</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="0.765181231462831" sigma-channel="0.5704970631069162" sigma-noise="0.2990159518136188" total="1.000189859694446">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.5699992340844285 3.2484057760818036e-05 5.2748628519266346e-21 0.2931231992470304 0.41404466869675155 0.05699992340844286</stand>
        <channel-parameters>0.08990967378870336 0.43427492748031055 0.11405298696149854 0.06152061583774818 0.05807046493322033 0.32958056441521705 0.0001989700672329126</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="0.8245925321792847" sigma-channel="0.6276014701569312" sigma-noise="0.34422809656423803" total="1.0919383828464062">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.4030690649162938 2.2973676456279838e-05 6.100181529438965e-22 0.41518382173942636 0.586076718416035 0.04030690649162939</stand>
        <channel-parameters>0.09186824589103758 0.31919040063044296 0.08296926545684469 0.1204783742051774 5.474807605324825e-05 0.43411053311612513 0.27149663582470657</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="0.9718037009898601" sigma-channel="0.4925123616070372" sigma-noise="0.3302689828720116" total="1.1384412416285012">
        <stand>9.099361126656497e-07 7.103205792615513e-09 0.00022924659818303526 1.709448979352502e-08 4.98779548583539e-21 0.8790105768539095 0.4144186119808998 2.292465981830317e-05</stand>
        <channel-parameters>0.11476570381607284 0.0002336617814478768 7.611234968353842e-05 0.17697339971262452 0.03204916124994339 0.3448005100352438 0.2795765986437188</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="0.8244621339739177" sigma-channel="0.6421825053868213" sigma-noise="0.3000860077708409" total="1.0872845959736401">
        <stand>2.7271856968674783e-06 9.555386789314745e-06 0.4034586857434635 2.299587914415984e-05 1.1482694643649817e-21 0.41461151502357424 0.58602764536007 0.040345868574346334</stand>
        <channel-parameters>0.11071505926291172 0.3225735573267675 0.10059173926734723 0.1436439492883998 1.8269214411269183e-05 0.4360093158162284 0.2742816800345244</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="2.295683395594587" sigma-channel="1.6445115204335543" sigma-noise="0.2990159518136188" total="2.839716699441403">
        <stand>2.672972471902261e-06 1.3497972156019447e-05 1.7099029290907688 3.2484057760818036e-05 6.889616786189891e-21 0.8795448946526906 1.2423998239987815 0.17099029290907683</stand>
        <channel-parameters>0.08990967378870335 1.3031271585419522 0.11405298696149857 0.06152061583774817 0.05807046493322033 0.9889532849480626 0.000592750577753507</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="2.4742025484374666" sigma-channel="1.8186943302508904" sigma-noise="0.34422809656423803" total="3.0899547407762182">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 1.209341429951043 2.297367645627984e-05 8.181419933600494e-21 1.2457646416449273 1.758583790032419 0.12093414299510431</stand>
        <channel-parameters>0.09186824589103758 0.9578202590910027 0.08296926545684469 0.12047837420517742 5.4748076053248245e-05 1.302593538749691 0.8146415013409997</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="2.9161291164128946" sigma-channel="1.3490421180120789" sigma-noise="0.3302689828720116" total="3.2299847152593273">
        <stand>9.099361126656503e-07 7.1032057926148515e-09 0.0009719517633183479 1.7094489793528253e-08 5.490163376495069e-21 2.637663329845528 1.2435997056293033 9.719517633182823e-05</stand>
        <channel-parameters>0.11476570381607287 0.0007101612054689964 7.611234968353847e-05 0.1769733997126246 0.03204916124994339 1.0346876331906292 0.8389384530797205</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="2.4738805568913707" sigma-channel="1.8355054275745617" sigma-noise="0.3000860077708409" total="3.095030984736772">
        <stand>2.7271856968674775e-06 9.555386789314747e-06 1.210510109760726 2.299587914415983e-05 1.0657375966137486e-20 1.2440766732358046 1.7585136243876198 0.12105101097607263</stand>
        <channel-parameters>0.11071505926291168 0.9679477991601764 0.10059173926734719 0.1436439492883997 1.8269214411269183e-05 1.3083483830385942 0.8230259014755177</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="2.295613533524705" sigma-channel="1.6443280963787954" sigma-noise="0.2990159518136188" total="2.8395540007686946">
        <stand>2.672972471902261e-06 1.3497972156019447e-05 1.7099503084537213 3.2484057760818036e-05 6.243715212484588e-21 0.8794572461968907 1.2422669150445178 0.17099503084537226</stand>
        <channel-parameters>0.08990967378870335 1.302975970491442 0.11405298696149857 0.06152061583774817 0.05807046493322033 0.9888474890968567 0.0005948303897261269</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="2.473990076624537" sigma-channel="1.8185009920354234" sigma-noise="0.34422809656423803" total="3.0896708141377682">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 1.2092743225738551 2.2973676456279848e-05 9.580873343295317e-21 1.2456580534316026 1.7584069726402625 0.12092743225738552</stand>
        <channel-parameters>0.09186824589103758 0.957695730491166 0.08296926545684469 0.12047837420517742 5.4748076053248245e-05 1.3024625690490335 0.8145657044075596</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="2.9157701061298704" sigma-channel="1.3488675187705494" sigma-noise="0.3302689828720116" total="3.229587666567069">
        <stand>9.099361126656503e-07 7.103205792614608e-09 0.000829867425660356 1.7094489793526886e-08 3.3371581308107287e-21 2.6373475302036287 1.2434277707860013 8.298674256602899e-05</stand>
        <channel-parameters>0.11476570381607287 0.0007055732749061804 7.611234968353847e-05 0.1769733997126246 0.03204916124994339 1.0345445816481804 0.8388341245054387</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="2.4736334830316697" sigma-channel="1.8352907887215892" sigma-noise="0.3000860077708409" total="3.094706205700558">
        <stand>2.7271856968674775e-06 9.555386789314747e-06 1.2104430937055382 2.2995879144159838e-05 8.289070195884712e-21 1.2439556091532633 1.7582982802339147 0.12104430937055381</stand>
        <channel-parameters>0.11071505926291168 0.9678342355702393 0.10059173926734719 0.1436439492883997 1.8269214411269183e-05 1.3081881652436396 0.8229354707895458</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="4.591331870111159" sigma-channel="3.2760224191047334" sigma-noise="0.2990159518136188" total="5.648191017610353">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 3.419829564107087 3.2484057760818036e-05 8.396720458168929e-21 1.7590459650774812 2.4847331935204315 0.34198295641070864</stand>
        <channel-parameters>0.08990967378870338 2.6061787230586493 0.11405298696149851 0.06152061583774817 0.058070464933220316 1.9778536719705224 0.0011865410614933338</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="4.948298849268704" sigma-channel="3.6249657769562127" sigma-noise="0.34422809656423803" total="6.143657816662804">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 2.418649283205645 2.297367645627985e-05 9.688523605579533e-21 2.4914759891831917 3.51707917136876 0.24186492832056444</stand>
        <channel-parameters>0.09186824589103756 1.9155782538820865 0.08296926545684467 0.1204783742051774 5.474807605324823e-05 2.6051215926490534 1.6292451042152793</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="5.832078726331318" sigma-channel="2.672570626130273" sigma-noise="0.3302689828720116" total="6.423772538223002">
        <stand>9.099361126656495e-07 7.103205792614729e-09 0.0018728126440157506 1.709448979352624e-08 5.382513114210852e-21 5.275168759870105 2.487113443836955 0.00018728126440156192</stand>
        <channel-parameters>0.11476570381607282 0.0014180284456564954 7.611234968353845e-05 0.17697339971262446 0.03204916124994338 2.069303740610034 1.6778247418723</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="4.9476375649646815" sigma-channel="3.6532865268827712" sigma-noise="0.3000860077708409" total="6.15757026219049">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 2.42098668851732 2.299587914415984e-05 1.2056829375832309e-20 2.4880928144303387 3.516919576698388 0.2420986688517321</stand>
        <channel-parameters>0.11071505926291177 1.9358388165253848 0.10059173926734725 0.14364394928839974 1.826921441126919e-05 2.6166166571797116 1.64600658760805</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="4.591261983600277" sigma-channel="3.2758382722413044" sigma-noise="0.2990159518136188" total="5.648027401436102">
        <stand>2.6729724719022615e-06 1.3497972156019446e-05 3.4198769109818934 3.248405776081803e-05 6.674316261621457e-21 1.7589583166216818 2.4846002845661683 0.34198769109818933</stand>
        <channel-parameters>0.08990967378870338 2.6060275350081388 0.11405298696149851 0.06152061583774817 0.058070464933220316 1.977747876119317 0.0011886208734659604</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="4.948086400172585" sigma-channel="3.624771781284709" sigma-noise="0.34422809656423803" total="6.1433722394491985">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 2.418582221844152 2.297367645627985e-05 8.612020982737363e-21 2.491369400969868 3.5169023539766027 0.24185822218441522</stand>
        <channel-parameters>0.09186824589103756 1.9154537252822499 0.08296926545684467 0.1204783742051774 5.474807605324823e-05 2.6049906229483946 1.6291693072818394</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="5.831719716078614" sigma-channel="2.6723943656769227" sigma-noise="0.3302689828720116" total="6.423373264387576">
        <stand>9.099361126656495e-07 7.1032057926148275e-09 0.0017308257339416567 1.7094489793525953e-08 7.104917310758325e-21 5.274852960228206 2.486941508993653 0.00017308257339415255</stand>
        <channel-parameters>0.11476570381607282 0.0014134405150938504 7.611234968353845e-05 0.17697339971262446 0.03204916124994338 2.0691606890675853 1.6777204132980177</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="4.947390513815905" sigma-channel="3.65307085292969" sigma-noise="0.3000860077708409" total="6.157243796113639">
        <stand>2.7271856968674775e-06 9.555386789314745e-06 2.4209197184152083 2.2995879144159845e-05 8.827321507305798e-21 2.4879717503477976 3.516704232544682 0.2420919718415208</stand>
        <channel-parameters>0.11071505926291177 1.9357252529354474 0.10059173926734725 0.14364394928839974 1.826921441126919e-05 2.6164564393847565 1.645916156922077</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="0.24316501714129188" sigma-channel="0.2168422100602085" sigma-noise="0.2990159518136188" total="0.442222013319243">
        <stand>1.7895007858932167e-06 1.1194810396532345e-09 5.934088216538194e-05 2.694129631768926e-09 3.0500907647194828e-21 0.21999421906101946 0.1035942352706025 5.934088216537382e-06</stand>
        <channel-parameters>0.08990967378870333 7.091126337601726e-06 9.459210238651457e-06 0.14847271577163426 0.024123290043608237 0.08246126351080783 0.09752360766661776</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="0.2062339660218194" sigma-channel="0.2292294466584952" sigma-noise="0.34422809656423803" total="0.46213804260273494">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.10091734549531856 2.2998342570098315e-05 3.0142073439580772e-21 0.10366305155657092 0.14662969047410704 0.010091734549531854</stand>
        <channel-parameters>0.09186824589103758 0.07993641428777369 0.08305834694752763 9.781666705017072e-06 0.12007230534269027 0.10860948934194253 0.06785621198029342</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="0.19136349467197086" sigma-channel="0.2558550038897953" sigma-noise="0.3302689828720116" total="0.4595208060097276">
        <stand>4.992987602234471e-07 1.3498592646275532e-05 0.14247678244707881 3.248555102521995e-05 4.7007281197441436e-21 0.07321989996906816 0.1037121122722886 0.014247678244707884</stand>
        <channel-parameters>0.11476570381607284 0.11217334993953534 0.1446402700027359 0.07326112199671408 0.07729082727933673 0.0862895347228414 1.787458174789718e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="0.20629433488118173" sigma-channel="0.2568254646534535" sigma-noise="0.3000860077708409" total="0.4456100133057746">
        <stand>2.3722016244884753e-06 9.55081123069234e-06 0.10085829518110138 2.2984867659704225e-05 2.5925771500115603e-21 0.10382438235590086 0.1466415014360833 0.010085829518110136</stand>
        <channel-parameters>0.11071505926291172 0.08065357243651354 0.10054357131663046 5.279302057708477e-05 0.14307383983902117 0.10910246507590378 0.0686586640415778</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="0.2428052009832411" sigma-channel="0.21673784225721462" sigma-noise="0.2990159518136188" total="0.44197307308232">
        <stand>1.7895007858932167e-06 1.1194810396540106e-09 8.279802802028016e-05 2.6941296317643327e-09 3.0500907647194828e-21 0.21965908279446406 0.10346132631633907 8.279802802028827e-06</stand>
        <channel-parameters>0.08990967378870333 2.5102986481058093e-05 9.459210238651457e-06 0.14847271577163426 0.024123290043608237 0.08235546765960208 0.097380894436852</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="0.20599842530007983" sigma-channel="0.2291143376398067" sigma-noise="0.34422809656423803" total="0.46197587967606957">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.10085036679196895 2.2998342570098315e-05 7.607285201418004e-21 0.10351039618687051 0.14645287308194987 0.010085036679196894</stand>
        <channel-parameters>0.09186824589103758 0.07986130394983677 0.08305834694752763 9.781666705017072e-06 0.12007230534269027 0.10847851964128458 0.06776533341800439</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="0.19126106778870125" sigma-channel="0.2557422837703234" sigma-noise="0.3302689828720116" total="0.45941540331931396">
        <stand>4.992987602234471e-07 1.3498592646275533e-05 0.1425240881544845 3.248555102521995e-05 4.7007281197441436e-21 0.07310252807233039 0.1035401774289867 0.014252408815448451</stand>
        <channel-parameters>0.11476570381607284 0.11202615945355737 0.1446402700027359 0.07326112199671408 0.07729082727933673 0.08614648318039267 1.6887642254253533e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="0.2060507486625796" sigma-channel="0.2567121603869938" sigma-noise="0.3000860077708409" total="0.44543198849522286">
        <stand>2.3722016244884753e-06 9.55081123069234e-06 0.10079119967592383 2.2984867659704236e-05 6.593578564908293e-21 0.10371034794726751 0.14642615728237807 0.01007911996759238</stand>
        <channel-parameters>0.11071505926291172 0.08058435200269863 0.10054357131663046 5.279302057708477e-05 0.14307383983902117 0.10894224728094913 0.06857056034598225</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="0.9721203039554359" sigma-channel="0.5398236955513793" sigma-noise="0.2990159518136188" total="1.1514504101697831">
        <stand>1.7895007858932167e-06 1.1194810396533245e-09 2.415347204356858e-05 2.6941296317650147e-09 3.0142073439580772e-21 0.8794741718442448 0.4141775776510149 2.4153472043536143e-06</stand>
        <channel-parameters>0.08990967378870336 1.9926663877562263e-05 9.459210238651457e-06 0.14847271577163432 0.024123290043608237 0.3296863602664228 0.3898803608218225</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="0.8245825386818019" sigma-channel="0.6277612769791355" sigma-noise="0.34422809656423803" total="1.092022695019494">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.40356891312925686 2.2998342570098315e-05 7.46375151837238e-21 0.4144232231717332 0.5862535358081924 0.04035689131292568</stand>
        <channel-parameters>0.09186824589103758 0.3196329916441894 0.08305834694752762 9.781666705017074e-06 0.12007230534269027 0.4342415028167832 0.2712885300777402</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="0.7653002406440886" sigma-channel="0.6046046555950241" sigma-noise="0.3302689828720116" total="1.0297129934813831">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 0.5699780889123239 3.248555102521995e-05 1.5788705135018498e-21 0.292703542031166 0.41459054682420166 0.056997808891232384</stand>
        <channel-parameters>0.11476570381607284 0.4484726140291745 0.1446402700027359 0.07326112199671406 0.07729082727933673 0.34494356157769257 7.001791775111461e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="0.8248119436849103" sigma-channel="0.6422191539021482" sigma-noise="0.3000860077708409" total="1.087571513117143">
        <stand>2.372201624488475e-06 9.55081123069234e-06 0.40333253666825625 2.2984867659704236e-05 1.1841528851263873e-21 0.4151264778106533 0.5862429895137754 0.04033325366682562</stand>
        <channel-parameters>0.11071505926291172 0.3225104590953318 0.10054357131663043 5.279302057708477e-05 0.14307383983902117 0.4361695336111832 0.27450250062291787</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="0.9717604877822712" sigma-channel="0.5396560155217569" sigma-noise="0.2990159518136188" total="1.151068025853668">
        <stand>1.7895007858932167e-06 1.1194810396533245e-09 0.00011798205546316154 2.694129631766546e-09 1.5788705135018498e-21 0.8791390355776892 0.41404466869675144 1.1798205546319392e-05</stand>
        <channel-parameters>0.08990967378870336 5.2120776696263446e-05 9.459210238651457e-06 0.14847271577163432 0.024123290043608237 0.3295805644152169 0.3897376475920567</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="0.8243469987440627" sigma-channel="0.6275931666784977" sigma-noise="0.34422809656423803" total="1.0917482034169448">
        <stand>2.499559656238417e-06 9.556410406960384e-06 0.40350193601989326 2.299834257009831e-05 2.870673660912454e-21 0.4142705678020327 0.5860767184160351 0.040350193601989326</stand>
        <channel-parameters>0.09186824589103758 0.3195578813062524 0.08305834694752762 9.781666705017074e-06 0.12007230534269027 0.4341105331161252 0.2711976515154511</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="0.7651978129007351" sigma-channel="0.604413865110349" sigma-noise="0.3302689828720116" total="1.029524848778801">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 0.5700253934939293 3.248555102521995e-05 2.7271399778668317e-21 0.2925861701344283 0.41441861198089963 0.057002539349392936</stand>
        <channel-parameters>0.11476570381607284 0.4483254235431964 0.1446402700027359 0.07326112199671406 0.07729082727933673 0.34480051003524376 6.903097825748624e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="0.8245683582502235" sigma-channel="0.6420379253775996" sigma-noise="0.3000860077708409" total="1.087279764876769">
        <stand>2.372201624488475e-06 9.55081123069234e-06 0.4032654427598445 2.298486765970423e-05 1.1841528851263873e-21 0.41501244340202004 0.5860276453600701 0.04032654427598445</stand>
        <channel-parameters>0.11071505926291172 0.3224412386615168 0.10054357131663043 5.279302057708477e-05 0.14307383983902117 0.43600931581622854 0.2744143969273223</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="2.916001088515589" sigma-channel="1.5415786953299415" sigma-noise="0.2990159518136188" total="3.3119386711650125">
        <stand>1.7895007858932161e-06 1.1194810396546019e-09 6.968954479440283e-05 2.694129631761618e-09 1.0549725703853269e-20 2.6380873792661794 1.2423998239987812 6.968954479438914e-06</stand>
        <channel-parameters>0.08990967378870335 9.197410445135909e-05 9.459210238651457e-06 0.14847271577163434 0.024123290043608223 0.9889532849480623 1.1694983692357015</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="2.4735120702689835" sigma-channel="1.8188123141408723" sigma-noise="0.34422809656423803" total="3.089471342851567">
        <stand>2.499559656238416e-06 9.55641040696039e-06 1.210639755477091 2.2998342570098325e-05 9.150272294158448e-21 1.243117014145499 1.7585837900324197 0.12106397554770904</stand>
        <channel-parameters>0.09186824589103758 0.9588238645946308 0.08305834694752762 9.781666705017074e-06 0.12007230534269023 1.3025935387496914 0.8137747116709312</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="2.2957982803544064" sigma-channel="1.710486687029048" sigma-noise="0.3302689828720116" total="2.881931999827402">
        <stand>4.992987602234472e-07 1.3498592646275537e-05 1.7099815761222097 3.248555102521996e-05 7.750818884463627e-21 0.8779932541967602 1.2435997056293029 0.17099815761222092</stand>
        <channel-parameters>0.11476570381607287 1.3452706516015451 0.1446402700027359 0.07326112199671404 0.07729082727933669 1.034687633190629 0.00020906681375970903</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="2.474192239389244" sigma-channel="1.8353787026504096" sigma-noise="0.3000860077708409" total="3.095204974094043">
        <stand>2.3722016244884745e-06 9.550811230692339e-06 1.209930509283181 2.2984867659704236e-05 8.181419933600494e-21 1.245265399023327 1.758513624387621 0.12099305092831801</stand>
        <channel-parameters>0.11071505926291168 0.9674621568521803 0.10054357131663041 5.279302057708477e-05 0.14307383983902114 1.3083483830385945 0.823419398173158</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="2.9156412723401313" sigma-channel="1.5414025601138" sigma-noise="0.2990159518136188" total="3.311539886629415">
        <stand>1.7895007858932161e-06 1.1194810396545775e-09 0.00021179620546437594 2.6941296317608284e-09 7.212567573042541e-21 2.637752242999624 1.2422669150445174 2.1179620546436232e-05</stand>
        <channel-parameters>0.08990967378870335 0.00012416821726998268 9.459210238651457e-06 0.14847271577163434 0.024123290043608223 0.9888474890968564 1.1693556560059357</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="2.4732765370554146" sigma-channel="1.81863825980641" sigma-noise="0.34422809656423803" total="3.089180300863766">
        <stand>2.499559656238416e-06 9.556410406960387e-06 1.2105727919703595 2.2998342570098315e-05 1.1195627277558573e-20 1.2429643587757986 1.7584069726402631 0.12105727919703595</stand>
        <channel-parameters>0.09186824589103758 0.9587487542566943 0.08305834694752762 9.781666705017074e-06 0.12007230534269023 1.302462569049034 0.8136838331086423</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="2.295695845382667" sigma-channel="1.7102843912095351" sigma-noise="0.3302689828720116" total="2.8817303333881745">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 1.71002887109655 3.248555102521996e-05 8.504370720453146e-21 0.8778758823000223 1.2434277707860009 0.171002887109655</stand>
        <channel-parameters>0.11476570381607287 1.3451234611155676 0.1446402700027359 0.07326112199671404 0.07729082727933669 1.03454458164818 0.00020807987426602433</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="2.4739486606846195" sigma-channel="1.8351884780849745" sigma-noise="0.3000860077708409" total="3.094897468068839">
        <stand>2.3722016244884745e-06 9.550811230692339e-06 1.209863429001122 2.2984867659704236e-05 8.504370720453146e-21 1.2451513646146934 1.7582982802339153 0.12098634290011213</stand>
        <channel-parameters>0.11071505926291168 0.9673929364183653 0.10054357131663041 5.279302057708477e-05 0.14307383983902114 1.3081881652436402 0.8233312944775625</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="5.8318222675998586" sigma-channel="3.068091745632691" sigma-noise="0.2990159518136188" total="6.596419366590636">
        <stand>1.7895007858932174e-06 1.1194810396544927e-09 0.00021048114136921404 2.694129631760326e-09 4.306010491368681e-21 5.2760071903990795 2.4847331935204306 2.1048114136918672e-05</stand>
        <channel-parameters>0.08990967378870338 0.0002000452653119859 9.459210238651453e-06 0.14847271577163426 0.024123290043608244 1.9778536719705218 2.3389253818565203</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="4.946906362117381" sigma-channel="3.625246520215245" sigma-noise="0.34422809656423803" total="6.142702000777378">
        <stand>2.499559656238417e-06 9.556410406960386e-06 2.421246006242294 2.2998342570098315e-05 9.257922556442665e-21 2.486157700606148 3.5170791713687612 0.24212460062422944</stand>
        <channel-parameters>0.09186824589103756 1.9176101740202942 0.08305834694752762 9.781666705017076e-06 0.1200723053426903 2.6051215926490547 1.6275039840607182</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="4.591545352150103" sigma-channel="3.4008921875529463" sigma-noise="0.3302689828720116" total="5.723411045282104">
        <stand>4.99298760223447e-07 1.3498592646275537e-05 3.4199868159467304 3.248555102521995e-05 7.104917310758325e-21 1.755927822445152 2.4871134438369547 0.3419986815946729</stand>
        <channel-parameters>0.11476570381607282 2.690467707960102 0.1446402700027359 0.07326112199671407 0.0772908272793367 2.0693037406100325 0.00041764015777256546</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="4.948262677529381" sigma-channel="3.653115216676599" sigma-noise="0.3000860077708409" total="6.157970925897929">
        <stand>2.3722016244884757e-06 9.55081123069234e-06 2.4198274554267734 2.2984867659704225e-05 9.903824130147969e-21 2.490473780842337 3.5169195766983887 0.24198274554267732</stand>
        <channel-parameters>0.11071505926291177 1.9348897034874535 0.10054357131663046 5.279302057708477e-05 0.14307383983902122 2.6166166571797125 1.646794744498518</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="5.8314624514195685" sigma-channel="3.0679147505235336" sigma-noise="0.2990159518136188" total="6.596018934041593">
        <stand>1.7895007858932174e-06 1.1194810396542501e-09 0.0003524903591483437 2.6941296317613305e-09 8.827321507305798e-21 5.275672054132524 2.4846002845661666 3.5249035914831636e-05</stand>
        <channel-parameters>0.08990967378870338 0.0002322393781307357 9.459210238651453e-06 0.14847271577163426 0.024123290043608244 1.9777478761193157 2.338782668626754</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="4.946670851602691" sigma-channel="3.6250718757364173" sigma-noise="0.34422809656423803" total="6.142409266795488">
        <stand>2.499559656238417e-06 9.556410406960387e-06 2.421179088652606 2.2998342570098325e-05 8.827321507305798e-21 2.4860050452364466 3.5169023539766036 0.24211790886526055</stand>
        <channel-parameters>0.09186824589103756 1.9175350636823565 0.08305834694752762 9.781666705017076e-06 0.1200723053426903 2.604990622948395 1.6274131054984289</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="4.591442892780781" sigma-channel="3.400688703186663" sigma-noise="0.3302689828720116" total="5.7232079373980325">
        <stand>4.99298760223447e-07 1.3498592646275533e-05 3.420034078490789 3.248555102521995e-05 6.889616786189891e-21 1.7558104505484136 2.4869415089936524 0.3420034078490789</stand>
        <channel-parameters>0.11476570381607282 2.690320517474123 0.1446402700027359 0.07326112199671407 0.0772908272793367 2.069160689067585 0.00041665321827887947</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="4.948019121543683" sigma-channel="3.6529240783542707" sigma-noise="0.3000860077708409" total="6.157661825842839">
        <stand>2.3722016244884757e-06 9.550811230692339e-06 2.419760421141831 2.298486765970423e-05 9.042622031874231e-21 2.490359746433704 3.516704232544684 0.24197604211418308</stand>
        <channel-parameters>0.11071505926291177 1.9348204830536382 0.10054357131663046 5.279302057708477e-05 0.14307383983902122 2.6164564393847574 1.6467066408029225</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="1.1346009285418907e-07" sigma-stand="1.862555688659662e-07" bound="7.389177919445211e-10" sigma-canonical="5.812949577021718e-07" sigma-bias-instability="3.9325381757645873e-07" sigma-total="4.496808808950237e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="7.070905783240124e-07" sigma-stand="7.4668739203642495e-06" bound="5.981843113153165e-05" sigma-canonical="1.0722902344235442e-05" sigma-bias-instability="1.3483644966349232e-06" sigma-total="7.620516389612709e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="6.60742134563305e-07" sigma-stand="6.689781198585759e-06" bound="5.981842069226205e-05" sigma-bias-instability="1.2599817693094555e-06" sigma-total="6.839393738653374e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="7.312359037113217e-07" sigma-stand="8.030852820437581e-06" bound="3.594316292805097e-08" sigma-bias-instability="1.394407675148002e-06" sigma-total="8.183744603475748e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.7884804371756247e-08" sigma-stand="2.957112396229927e-08" bound="4.410123932449381e-11" sigma-canonical="1.0257557842010234e-07" sigma-bias-instability="6.220638149688201e-08" sigma-total="7.116144671621907e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.8570753917662666e-08" sigma-stand="3.728710432232009e-08" bound="7.359410130421036e-11" sigma-canonical="1.0257556088392535e-07" sigma-bias-instability="6.447794067900081e-08" sigma-total="7.67633107937556e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7614229611231738e-08" sigma-stand="3.524964235610536e-08" bound="6.528870677726505e-11" sigma-canonical="1.025755623546407e-07" sigma-bias-instability="6.093047721956328e-08" sigma-total="7.256253458386258e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.0343837729804159e-06" sigma-stand="1.136112749854642e-05" bound="5.084632362390467e-08" sigma-canonical="1.036103779344681e-05" sigma-bias-instability="1.9724861221588793e-06" sigma-total="1.1577386118210888e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="6.607776912374192e-07" sigma-stand="6.689414897275349e-06" bound="5.9818420695453546e-05" sigma-canonical="3.741124878751618e-06" sigma-bias-instability="1.2600495730057782e-06" sigma-total="6.839051378046407e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="1.1250859087822933e-07" sigma-stand="2.0916543475796983e-07" bound="8.898117245007859e-10" sigma-canonical="6.063328267760164e-07" sigma-bias-instability="3.9303841872218184e-07" sigma-total="4.5922495654148475e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="7.251566526679745e-07" sigma-stand="7.762477015933541e-06" bound="8.900087879193722e-05" sigma-canonical="1.0094364072428482e-05" sigma-bias-instability="1.393745887117197e-06" sigma-total="7.919875579304337e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="6.848895362230127e-07" sigma-stand="6.565811135105464e-06" bound="9.554192502567925e-08" sigma-bias-instability="1.3163527804054622e-06" sigma-total="6.731399125084165e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="6.721340988284366e-07" sigma-stand="1.0674257031200638e-05" bound="6.668451397983859e-08" sigma-bias-instability="1.291836924283238e-06" sigma-total="1.077313185911533e-05"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.814385748066559e-08" sigma-stand="3.1226800670141744e-08" bound="1.21272119706942e-10" sigma-canonical="1.0699376135241125e-07" sigma-bias-instability="6.366736697283816e-08" sigma-total="7.319731048081967e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7734818299433795e-08" sigma-stand="3.828801365760244e-08" bound="7.467089086557376e-11" sigma-canonical="1.0699375545554767e-07" sigma-bias-instability="6.217230883937117e-08" sigma-total="7.513914929234181e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7748022126980726e-08" sigma-stand="3.861549287584558e-08" bound="6.253259246383777e-11" sigma-canonical="1.0699375535316911e-07" sigma-bias-instability="6.170717423132407e-08" sigma-total="7.492612315527385e-08"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="6.721340988284367e-07" sigma-stand="1.067425703120064e-05" bound="6.66845139798386e-08" sigma-canonical="7.333560494982444e-06" sigma-bias-instability="1.2918369242832383e-06" sigma-total="1.0773131859115332e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="6.848894973295038e-07" sigma-stand="6.565810885094028e-06" bound="9.554191832119741e-08" sigma-canonical="7.3335578221206066e-06" sigma-bias-instability="1.316352705652416e-06" sigma-total="6.7313988626473415e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="1.123423663779545e-07" sigma-stand="1.8751104063216332e-07" bound="4.352106179219377e-10" sigma-canonical="5.990303688712703e-07" sigma-bias-instability="5.306725703346748e-07" sigma-total="5.739290675231267e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="6.542547549856471e-07" sigma-stand="7.652758501156314e-06" bound="5.936331309039759e-05" sigma-canonical="1.0727305760644496e-05" sigma-bias-instability="1.7003268262367592e-06" sigma-total="7.866630363596725e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="7.00151442314512e-07" sigma-stand="4.501317762380689e-06" bound="5.93632952715512e-05" sigma-bias-instability="1.8196066099624436e-06" sigma-total="4.905409448264028e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="7.239869074840497e-07" sigma-stand="8.31949750536608e-06" bound="2.331960106215369e-08" sigma-bias-instability="1.8815520191534102e-06" sigma-total="8.560282342585495e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.772180060070515e-08" sigma-stand="2.9799088018180503e-08" bound="5.851888444390254e-11" sigma-canonical="1.0570517692443856e-07" sigma-bias-instability="8.331578602279716e-08" sigma-total="9.024172019550015e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.744177295300159e-08" sigma-stand="3.451971927882597e-08" bound="5.850692362114122e-11" sigma-canonical="1.0570516134433793e-07" sigma-bias-instability="8.290893048969688e-08" sigma-total="9.148615861308417e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.8374090096809505e-08" sigma-stand="3.745499255842486e-08" bound="6.363717557933024e-11" sigma-canonical="1.0570515991092082e-07" sigma-bias-instability="8.696093979607683e-08" sigma-total="9.645044688675237e-08"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.023498328884068e-06" sigma-stand="1.1760684959899505e-05" bound="3.296612356395336e-08" sigma-canonical="1.036312296250641e-05" sigma-bias-instability="2.6599449898923604e-06" sigma-total="1.210109775617437e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="7.001347976866211e-07" sigma-stand="4.5017159250980454e-06" bound="5.9363295269778104e-05" sigma-canonical="3.7489453262110142e-06" sigma-bias-instability="1.8195633526448012e-06" sigma-total="4.905756394227197e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="1.1300626357412073e-07" sigma-stand="2.0917227627166566e-07" bound="1.3063728895859574e-09" sigma-canonical="5.812174394091183e-07" sigma-bias-instability="4.997243973971339e-07" sigma-total="5.533967203747978e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="7.28262678696442e-07" sigma-stand="7.763076445439089e-06" bound="8.878476820040313e-05" sigma-canonical="1.0087653807666898e-05" sigma-bias-instability="1.771815662238254e-06" sigma-total="7.995939792661405e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="6.880289156646809e-07" sigma-stand="6.5603725213834515e-06" bound="4.254545729837609e-08" sigma-bias-instability="1.6739295403967708e-06" sigma-total="6.805432500166813e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="6.751049403915009e-07" sigma-stand="1.0674453530586363e-05" bound="8.789204556918925e-08" sigma-bias-instability="1.6424863543009186e-06" sigma-total="1.0821159193046437e-05"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8224115409093576e-08" sigma-stand="3.1232239748360066e-08" bound="6.331804654002958e-11" sigma-canonical="1.0256188966346223e-07" sigma-bias-instability="8.094917719826949e-08" sigma-total="8.865856118401557e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7813266848765898e-08" sigma-stand="3.828776734343966e-08" bound="1.0347073298968452e-10" sigma-canonical="1.0256188332181802e-07" sigma-bias-instability="7.904830186452618e-08" sigma-total="8.962086605046818e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.782652906083349e-08" sigma-stand="3.8615774317300707e-08" bound="9.383444747422252e-11" sigma-canonical="1.0256188333888601e-07" sigma-bias-instability="7.845691154408975e-08" sigma-total="8.924376803742976e-08"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="6.751049403915009e-07" sigma-stand="1.0674453530586363e-05" bound="8.789204556918925e-08" sigma-canonical="7.324320660405678e-06" sigma-bias-instability="1.6424863543009186e-06" sigma-total="1.0821159193046437e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="6.880288259516489e-07" sigma-stand="6.560371593268335e-06" bound="4.254545208660291e-08" sigma-canonical="7.324320949589444e-06" sigma-bias-instability="1.6739293221308073e-06" sigma-total="6.805431542715848e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.956446027775325e-05" current="1e-10" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333321773916257" current="1e-05" limiting-channel="G3" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.39413131685719954" current="4.84813681109536e-06" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.004825549568963975" current="1.454441043328608e-05" limiting-channel="G1" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088768413137443" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333173273533976" current="1e-06" limiting-channel="G3" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
