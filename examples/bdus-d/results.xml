<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="0bdc0272ac2f6956f7eb105e675aec9a65f775bb908adfef3095ad719fd6a765" test-date="2026-11-20">
    <service-file path="service.xml" sha256="927946161835b0d9e987d105788e1b516ea8342f33cb9f2770363be518baec87"/>
    <raw-files>
      <file-hash path="bdus_d_run.txt" sha256="8862ad49d1fd30c02f8e01b64135026ccf7f62758e47c37582a2670b43d6f467"/>
    </raw-files>
    <device id="bdus_d" type="DTG rate-sensor unit" model="BDUS-D" serial="0001" description="DTG1 spin axis along (1,1,0)/sqrt(2) senses G1 = (1,-1,0)/sqrt(2) and G2 = z; DTG2 spin axis along (1,-1,0)/sqrt(2) senses G3 = (1,1,0)/sqrt(2) and G4 = z."/>
    <stand name="three-axis rate table" latitude="0.9731222870834544" g="9.81552" earth-rate="7.292115e-05" gravity-convention="gravity" dynamic-kinematics="instantaneous">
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
    <position-quality position="S01" source="bdus_d_run.txt line 1" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S02" source="bdus_d_run.txt line 207" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S03" source="bdus_d_run.txt line 413" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S04" source="bdus_d_run.txt line 619" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S05" source="bdus_d_run.txt line 825" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S06" source="bdus_d_run.txt line 1031" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S07" source="bdus_d_run.txt line 1237" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S08" source="bdus_d_run.txt line 1443" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S09" source="bdus_d_run.txt line 1649" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S10" source="bdus_d_run.txt line 1855" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S11" source="bdus_d_run.txt line 2061" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S12" source="bdus_d_run.txt line 2267" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S13" source="bdus_d_run.txt line 2473" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S14" source="bdus_d_run.txt line 2679" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S15" source="bdus_d_run.txt line 2885" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S16" source="bdus_d_run.txt line 3091" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S17" source="bdus_d_run.txt line 3297" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S18" source="bdus_d_run.txt line 3503" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S19" source="bdus_d_run.txt line 3709" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S20" source="bdus_d_run.txt line 3915" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S21" source="bdus_d_run.txt line 4121" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S22" source="bdus_d_run.txt line 4327" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S23" source="bdus_d_run.txt line 4533" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S24" source="bdus_d_run.txt line 4739" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="D001" source="bdus_d_run.txt line 4945" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D002" source="bdus_d_run.txt line 6391" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D003" source="bdus_d_run.txt line 7837" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D004" source="bdus_d_run.txt line 8203" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D005" source="bdus_d_run.txt line 8569" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D006" source="bdus_d_run.txt line 8695" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D007" source="bdus_d_run.txt line 8821" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D008" source="bdus_d_run.txt line 8887" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D009" source="bdus_d_run.txt line 8953" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D010" source="bdus_d_run.txt line 10399" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D011" source="bdus_d_run.txt line 11845" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D012" source="bdus_d_run.txt line 12211" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D013" source="bdus_d_run.txt line 12577" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D014" source="bdus_d_run.txt line 12703" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D015" source="bdus_d_run.txt line 12829" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D016" source="bdus_d_run.txt line 12895" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D017" source="bdus_d_run.txt line 12961" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D018" source="bdus_d_run.txt line 14407" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D019" source="bdus_d_run.txt line 15853" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D020" source="bdus_d_run.txt line 16219" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D021" source="bdus_d_run.txt line 16585" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D022" source="bdus_d_run.txt line 16711" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D023" source="bdus_d_run.txt line 16837" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D024" source="bdus_d_run.txt line 16903" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D025" source="bdus_d_run.txt line 16969" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D026" source="bdus_d_run.txt line 18415" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D027" source="bdus_d_run.txt line 19861" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D028" source="bdus_d_run.txt line 20227" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D029" source="bdus_d_run.txt line 20593" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D030" source="bdus_d_run.txt line 20719" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D031" source="bdus_d_run.txt line 20845" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D032" source="bdus_d_run.txt line 20911" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D033" source="bdus_d_run.txt line 20977" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D034" source="bdus_d_run.txt line 22423" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D035" source="bdus_d_run.txt line 23869" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D036" source="bdus_d_run.txt line 24235" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D037" source="bdus_d_run.txt line 24601" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D038" source="bdus_d_run.txt line 24727" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D039" source="bdus_d_run.txt line 24853" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D040" source="bdus_d_run.txt line 24919" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D041" source="bdus_d_run.txt line 24985" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D042" source="bdus_d_run.txt line 26431" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D043" source="bdus_d_run.txt line 27877" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D044" source="bdus_d_run.txt line 28243" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D045" source="bdus_d_run.txt line 28609" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D046" source="bdus_d_run.txt line 28735" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D047" source="bdus_d_run.txt line 28861" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D048" source="bdus_d_run.txt line 28927" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D049" source="bdus_d_run.txt line 28993" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D050" source="bdus_d_run.txt line 30439" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D051" source="bdus_d_run.txt line 31885" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D052" source="bdus_d_run.txt line 32251" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D053" source="bdus_d_run.txt line 32617" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D054" source="bdus_d_run.txt line 32743" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D055" source="bdus_d_run.txt line 32869" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D056" source="bdus_d_run.txt line 32935" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D057" source="bdus_d_run.txt line 33001" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D058" source="bdus_d_run.txt line 34447" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D059" source="bdus_d_run.txt line 35893" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D060" source="bdus_d_run.txt line 36259" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D061" source="bdus_d_run.txt line 36625" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D062" source="bdus_d_run.txt line 36751" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D063" source="bdus_d_run.txt line 36877" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D064" source="bdus_d_run.txt line 36943" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D065" source="bdus_d_run.txt line 37009" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D066" source="bdus_d_run.txt line 38455" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D067" source="bdus_d_run.txt line 39901" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D068" source="bdus_d_run.txt line 40267" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D069" source="bdus_d_run.txt line 40633" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D070" source="bdus_d_run.txt line 40759" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D071" source="bdus_d_run.txt line 40885" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D072" source="bdus_d_run.txt line 40951" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D073" source="bdus_d_run.txt line 41017" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D074" source="bdus_d_run.txt line 42463" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D075" source="bdus_d_run.txt line 43909" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D076" source="bdus_d_run.txt line 44275" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D077" source="bdus_d_run.txt line 44641" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D078" source="bdus_d_run.txt line 44767" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D079" source="bdus_d_run.txt line 44893" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D080" source="bdus_d_run.txt line 44959" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D081" source="bdus_d_run.txt line 45025" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D082" source="bdus_d_run.txt line 46471" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D083" source="bdus_d_run.txt line 47917" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D084" source="bdus_d_run.txt line 48283" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D085" source="bdus_d_run.txt line 48649" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D086" source="bdus_d_run.txt line 48775" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D087" source="bdus_d_run.txt line 48901" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D088" source="bdus_d_run.txt line 48967" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D089" source="bdus_d_run.txt line 49033" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D090" source="bdus_d_run.txt line 50479" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D091" source="bdus_d_run.txt line 51925" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D092" source="bdus_d_run.txt line 52291" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D093" source="bdus_d_run.txt line 52657" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D094" source="bdus_d_run.txt line 52783" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D095" source="bdus_d_run.txt line 52909" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D096" source="bdus_d_run.txt line 52975" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D097" source="bdus_d_run.txt line 53041" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D098" source="bdus_d_run.txt line 54487" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D099" source="bdus_d_run.txt line 55933" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D100" source="bdus_d_run.txt line 56299" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D101" source="bdus_d_run.txt line 56665" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D102" source="bdus_d_run.txt line 56791" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D103" source="bdus_d_run.txt line 56917" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D104" source="bdus_d_run.txt line 56983" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
  </quality>
  <fits>
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.539230920810948" noise-sigma="4.5125485940958106" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257">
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
        <row>0.006703025518578812 0.0004144096162960476 0.00012129833961654585 0.00018922027707642933 -3.3962479889076765e-07 -7.147996940155836e-08 -7.229784532066489e-08 -0.0017524463655552193 0.0008408048208575909 0.0017160191676361817 -0.0016954674590760718 -9.70563383467044e-05 -0.0018995437980981835 1.4273675340696285e-07 -5.403230758662351e-08 6.726620777722255e-08 2.330913422153743e-07 -1.779286603773548e-07 5.0633712346104924e-08 3.488046430123924e-08 -9.641997601176862e-09 2.0537543283664184e-07 4.4700559328254e-08</row>
        <row>0.0004144096162960476 0.00017807953561717815 -1.143359639214685e-06 -1.2612394343884363e-05 3.112978030207708e-07 -2.5700558533350794e-08 -5.762843188115507e-08 3.765004069352675e-05 0.0001799086682452307 0.00039087360826584906 3.171415926633069e-05 -0.0003571843176608102 -6.927028126882661e-05 -5.0688821970527e-08 -1.2914524830434381e-08 -4.0591285282339885e-09 -7.486260445205678e-08 1.450669364152126e-08 -8.923526657970407e-08 6.116784249916045e-09 9.668309155528742e-09 3.3620382885952446e-08 1.223928789398534e-08</row>
        <row>0.00012129833961654585 -1.143359639214685e-06 0.000154899584498714 -9.533452952344519e-07 -2.7497214990283126e-08 3.5655779518112456e-07 -1.7910334623706735e-08 -2.533827975162289e-05 0.0006763218710091808 -0.00015864293548007545 -2.8630068245293157e-06 0.0003395261869750125 2.037774204023232e-05 6.5629535403714405e-09 -1.367657057105892e-07 -5.967210877783613e-09 4.6097711018007195e-09 -1.528846017770405e-08 2.918141867533268e-08 -6.51851314577796e-08 6.352893464111945e-09 -1.0999573864015802e-07 4.269710358650239e-09</row>
        <row>0.00018922027707642933 -1.2612394343884363e-05 -9.533452952344519e-07 0.00017576596425697378 -6.377199555173601e-08 -1.8507112054338187e-08 3.963298473354607e-07 -6.90843077278369e-05 -0.00010867069997394945 0.0007243172952450718 -2.6428238418246932e-05 0.00039234883624631784 -1.0258399042813759e-05 1.3765545255079412e-08 1.5920348532583395e-08 -1.7219191527185014e-07 1.6162173400743723e-08 -2.3684076164966188e-08 3.807842862139148e-08 4.417833815063277e-09 -9.267866914805794e-08 -2.0163545831892893e-08 -7.191224936519273e-08</row>
        <row>-3.3962479889076765e-07 3.1129780302077074e-07 -2.7497214990283126e-08 -6.377199555173601e-08 0.08866263548530348 -0.005892570456544045 -0.018225857061445416 9.50417378532375e-07 6.991593225797007e-07 1.496113242622036e-06 8.832478491332348e-07 -2.1628559857332484e-06 3.6476502561895446e-07 -0.02180413505652048 0.001449115491489329 0.004482148472018342 -0.0218041351859003 -2.659661416836734e-10 -0.021804135794171967 0.001449115524417986 0.004482147694133358 0.001449115960082566 0.0044821479316170965</row>
        <row>-7.147996940155836e-08 -2.570055853335079e-08 3.5655779518112456e-07 -1.8507112054338187e-08 -0.005892570456544045 0.08537375951645194 -0.002329620998537886 4.7573997055686185e-08 3.925849418046654e-06 -1.1916517014916016e-06 1.735830190889348e-07 2.0381893873330016e-06 3.4044825085241157e-07 0.0014491155338234908 -0.020995326951705983 0.0005729055869324343 0.001449115462587234 2.60616158881961e-10 0.001449116117338686 -0.020995326512723955 0.0005729064241146637 -0.020995327100042913 0.0005729061724926551</row>
        <row>-7.229784532066489e-08 -5.762843188115507e-08 -1.7910334623706735e-08 3.963298473354607e-07 -0.018225857061445413 -0.002329620998537886 0.0993514842615305 -1.2579047075743436e-07 -8.633061127322279e-07 4.061540957566084e-06 1.2428238566995456e-07 2.4497594267709336e-06 2.730320646282786e-07 0.0044821479408111 0.0005729062156193037 -0.024432764294240777 0.004482147908073143 2.047442396088001e-10 0.0044821484984591715 0.0005729061730818666 -0.0244327631915078 0.0005729057682592188 -0.024432763220014225</row>
        <row>-0.0017524463655552193 3.765004069352674e-05 -2.533827975162289e-05 -6.90843077278369e-05 9.50417378532375e-07 4.757399705568619e-08 -1.2579047075743425e-07 0.006154186494722015 -0.0013362536009936857 -0.0037722468531818315 -0.0007683585348092767 0.002155665850077871 7.076192928632673e-05 -2.2860374329988367e-07 1.214462371729443e-07 -7.766500093498951e-07 -7.11943567049572e-07 4.2230526195693837e-07 3.864986767809238e-07 -1.5308314616048113e-08 6.010105412251042e-07 -6.757008718948145e-07 2.1164752110844986e-08</row>
        <row>0.0008408048208575909 0.0001799086682452307 0.0006763218710091809 -0.00010867069997394945 6.991593225797007e-07 3.925849418046654e-06 -8.63306112732228e-07 -0.0013362536009936853 0.02171914683619052 0.005154094994814476 -0.00010392410303962606 -0.0037146059373552526 -0.0009198350618221012 -1.4661787500051374e-07 -3.1028256190250434e-06 8.932211100319235e-07 -3.331180712305269e-08 -6.824817070406365e-07 -1.1706034781804243e-06 -8.705497003434807e-07 2.1820398015898233e-09 -2.2851303066073489e-07 1.971141970759756e-07</row>
        <row>0.0017160191676361817 0.00039087360826584906 -0.00015864293548007545 0.0007243172952450718 1.496113242622036e-06 -1.1916517014916016e-06 4.061540957566084e-06 -0.0037722468531818315 0.005154094994814476 0.034777078391396266 0.0005465905600316218 -0.006541734731696843 -0.003388734042401531 -3.129369768667193e-07 -2.537773260544174e-07 -2.212980013318167e-06 -5.1731624577625955e-08 -1.2154423780994366e-06 -1.904071578204421e-06 2.7086621394808924e-07 -1.922563626713233e-06 2.185734144972245e-06 -8.972357328243192e-07</row>
        <row>-0.0016954674590760718 3.171415926633069e-05 -2.863006824529316e-06 -2.642823841824693e-05 8.832478491332349e-07 1.735830190889348e-07 1.2428238566995456e-07 -0.0007683585348092767 -0.000103924103039626 0.000546590560031622 0.005672825896924945 -0.0014900637373776132 -0.00022563821666986373 -2.1291773098419924e-07 -3.2651326652609515e-08 -2.5512757608178888e-08 -6.492422149151749e-07 3.191759059376888e-07 -1.1064316887430997e-07 -4.3138506857086786e-08 -2.4359432178739746e-07 -1.72812554263082e-07 -3.4345803025326466e-08</row>
        <row>-9.70563383467044e-05 -0.0003571843176608102 0.0003395261869750125 0.00039234883624631784 -2.1628559857332484e-06 2.038189387333002e-06 2.4497594267709345e-06 0.002155665850077871 -0.0037146059373552535 -0.006541734731696843 -0.0014900637373776128 0.02937627804214494 -0.00032499129793471635 4.816880839152844e-07 -7.694677015537927e-08 -3.359641177791109e-06 4.188244094668738e-07 -4.2039507515142774e-07 3.778389587847752e-06 -4.535538149698679e-07 -1.8612159592494446e-07 -3.6373351698527804e-06 -5.473387107161606e-07</row>
        <row>-0.0018995437980981835 -6.927028126882661e-05 2.037774204023232e-05 -1.0258399042813759e-05 3.6476502561895446e-07 3.404482508524115e-07 2.730320646282786e-07 7.07619292863269e-05 -0.0009198350618221012 -0.0033887340424015302 -0.00022563821666986357 -0.00032499129793471624 0.006259197669740688 -9.961171824350133e-08 1.3033516524779826e-08 -4.1146154742867297e-08 -1.0149260084235717e-08 5.049648383042849e-07 -3.5363139551128735e-07 -8.091245595203687e-08 -1.3567801889092867e-07 -5.246978456576819e-07 -6.864828658461932e-08</row>
        <row>1.4273675340696285e-07 -5.0688821970527e-08 6.56295354037144e-09 1.3765545255079412e-08 -0.02180413505652048 0.0014491155338234908 0.0044821479408111 -2.286037432998837e-07 -1.4661787500051377e-07 -3.129369768667192e-07 -2.1291773098419924e-07 4.816880839152843e-07 -9.961171824350133e-08 0.007043000346121292 -0.0003562857130167641 -0.004466284359429236 0.0036787155751804262 0.001682142054697397 0.007042999923268514 -0.00035628574503575197 0.000580142110076563 -0.0020384278936685643 -0.0011020000685940223</row>
        <row>-5.403230758662351e-08 -1.2914524830434384e-08 -1.367657057105892e-07 1.5920348532583392e-08 0.0014491154914893288 -0.020995326951705983 0.0005729062156193032 1.2144623717294436e-07 -3.1028256190250426e-06 -2.5377732605441777e-07 -3.265132665260953e-08 -7.694677015537927e-08 1.3033516524779786e-08 -0.0003562857130167641 0.020301282944468937 0.014998421720205192 -0.0003562860007714532 -0.015139279889148781 -0.01549556501809967 0.0034798584647510447 -0.00014085592017716936 0.006844141780673364 -0.00014085714983016483</row>
        <row>6.726620777722255e-08 -4.05912852823394e-09 -5.96721087778364e-09 -1.7219191527185024e-07 0.0044821484720183585 0.0005729055869324261 -0.024432764294240808 -7.766500093498942e-07 8.932211100319241e-07 -2.21298001331817e-06 -2.5512757608179113e-08 -3.3596411777911052e-06 -4.114615474286787e-08 -0.004466284359429236 0.014998421720205185 0.3592569742107833 0.02917655641318536 -0.2203606068790559 -0.2937947147710192 -0.001822999102458598 -0.14622671011545765 0.1840536956820445 0.002642859662775482</row>
        <row>2.330913422153743e-07 -7.486260445205678e-08 4.609771101800716e-09 1.6162173400743723e-08 -0.0218041351859003 0.0014491154625872332 0.0044821479080731415 -7.11943567049572e-07 -3.3311807123052515e-08 -5.173162457762536e-08 -6.492422149151752e-07 4.18824409466874e-07 -1.0149260084235803e-08 0.0036787155751804262 -0.0003562860007714536 0.02917655641318536 0.020500139300580877 -0.015139277288301417 -0.023235557121393097 -0.0003562856951144475 -0.01624127869123136 0.01478299220829193 -0.0011020000018156979</row>
        <row>-1.779286603773548e-07 1.4506693641521287e-08 -1.5288460177704034e-08 -2.3684076164966105e-08 -2.659661420410543e-10 2.606161640517125e-10 2.0474426136198132e-10 4.223052619569381e-07 -6.824817070406374e-07 -1.2154423780994337e-06 3.19175905937689e-07 -4.203950751514286e-07 5.049648383042852e-07 0.0016821420546973978 -0.015139279889148777 -0.2203606068790559 -0.015139277288301419 0.1766249225341207 0.19008205087877716 0.0016821421395531596 0.08747138353050751 -0.11774994238963896 0.0016821419936808866</row>
        <row>5.0633712346104924e-08 -8.923526657970406e-08 2.9181418675332704e-08 3.807842862139157e-08 -0.02180413579417197 0.0014491161173386946 0.004482148498459202 3.864986767809225e-07 -1.170603478180427e-06 -1.9040715782044243e-06 -1.1064316887430936e-07 3.7783895878477484e-06 -3.536313955112864e-07 0.007042999923268515 -0.015495565018099667 -0.2937947147710192 -0.0232355571213931 0.1900820508787772 0.2677750193983029 0.0013258562494608572 0.12253543807101469 -0.1542722815490376 0.0005801417206010551</row>
        <row>3.488046430123924e-08 6.116784249916044e-09 -6.518513145777957e-08 4.417833815063277e-09 0.0014491155244179858 -0.020995326512723955 0.0005729061730818667 -1.5308314616048123e-08 -8.705497003434806e-07 2.7086621394808924e-07 -4.313850685708678e-08 -4.535538149698679e-07 -8.091245595203687e-08 -0.000356285745035752 0.0034798584647510447 -0.001822999102458598 -0.0003562856951144475 0.0016821421395531596 0.0013258562494608576 0.006844143218207746 -0.00014085737555031582 0.003479858674082832 -0.00014085716546008323</row>
        <row>-9.641997601176862e-09 9.668309155528752e-09 6.352893464111954e-09 -9.267866914805794e-08 0.0044821476941333555 0.0005729064241146667 -0.02443276319150779 6.010105412251039e-07 2.1820398015891087e-09 -1.9225636267132356e-06 -2.435943217873973e-07 -1.8612159592494655e-07 -1.3567801889092844e-07 0.0005801421100765631 -0.00014085592017716575 -0.14622671011545765 -0.01624127869123137 0.08747138353050751 0.12253543807101469 -0.0001408573755503158 0.093478534055551 -0.08761224403586276 0.006007143396367206</row>
        <row>2.0537543283664184e-07 3.362038288595246e-08 -1.0999573864015803e-07 -2.0163545831892956e-08 0.001449115960082573 -0.020995327100042916 0.0005729057682592014 -6.75700871894814e-07 -2.2851303066073361e-07 2.1857341449722463e-06 -1.7281255426308226e-07 -3.637335169852779e-06 -5.246978456576821e-07 -0.0020384278936685647 0.006844141780673359 0.1840536956820445 0.01478299220829193 -0.11774994238963896 -0.15427228154903758 0.003479858674082832 -0.08761224403586276 0.12291194785339475 -0.0018229991721930093</row>
        <row>4.4700559328254e-08 1.223928789398534e-08 4.269710358650239e-09 -7.191224936519272e-08 0.0044821479316170965 0.0005729061724926551 -0.024432763220014225 2.116475211084498e-08 1.9711419707597555e-07 -8.972357328243192e-07 -3.434580302532645e-08 -5.473387107161606e-07 -6.864828658461933e-08 -0.0011020000685940223 -0.0001408571498301647 0.002642859662775482 -0.0011020000018156979 0.0016821419936808861 0.0005801417206010548 -0.00014085716546008323 0.006007143396367206 -0.0018229991721930093 0.0076892861080175975</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="14.542810717693815" rms-held-out="15.459991944320185" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="13.7114789180843" rms-held-out="17.46799881300849" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.538303300165033" rms-held-out="4.558546639277421" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.5877550570208854" rms="4.227180621531759" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.8494092094121743" rms="4.894412222630438" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.14217475010088965" rms="4.249375090476982" flagged="false"/>
        <position-residual position="S04" samples="200" mean="1.025010459814391" rms="4.710684286038377" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9575625002836095" rms="4.279547399194148" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.6097968865607886" rms="4.399002982819996" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.3876326893171669" rms="4.59785103084335" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.20039827920235087" rms="4.418929108993177" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.1156730947381206" rms="4.364089855267225" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.9349887044522678" rms="4.247187761031213" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.6894196627733518" rms="4.600782484688721" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.08508148648050451" rms="4.451181175748941" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.27461217337247845" rms="4.376001239232499" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.5297961472812336" rms="4.7685908775731685" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.2791342524234075" rms="4.667193046240531" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.6897259563021096" rms="4.148653021740533" flagged="false"/>
        <position-residual position="S17" samples="200" mean="-0.034828093855941766" rms="4.510965860669047" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.2982555048699256" rms="4.886978242859814" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.11391840499355776" rms="4.600407851810129" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.377654183313366" rms="4.605325469733284" flagged="false"/>
        <position-residual position="S21" samples="200" mean="0.7308890666688646" rms="4.281424859527034" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.17693702473411088" rms="4.449503535308377" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.02036443832630619" rms="4.5550400338908466" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.5775383462443173" rms="4.4643393174559" flagged="false"/>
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
        <position-residual position="D039" samples="60" mean="2.883468424657636" rms="5.476087556457974" flagged="true"/>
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
      <flagged-positions>
        <item>D039</item>
      </flagged-positions>
      <parameters>
        <physical-parameter name="mu" value="6.1763387802645065e-06" sigma="4.0948070044482447e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.0014738341929525e-06" sigma="7.624572616289587e-12" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="0.0004250055441525902" sigma="2.2300990447528323e-06" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7851028139521605" sigma="1.4246160289151668e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="3.687880512902225e-07" sigma="6.47560138819928e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.196406703837528e-07" sigma="6.71300908177068e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.80372717768842e-07" sigma="6.345341496025822e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.507770415930626" noise-sigma="4.477157638345158" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257">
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
      <coefficients>1.0000317203574758 -0.09938871683713356 0.019292497803164454 0.1362939632762996 -107.37660572154951 -74.94464556236763 200050.59590558588 0.03245997259394985 0.2032738002591305 0.42612380403433664 0.07186212967416569 0.08191212588085127 -11.673870966282005 -0.22236989826481318 -0.01573975665520007 0.05619319191209332 0.5074561845634776 -0.28450973343191666 -0.21564069124747756 -0.11692039088423686 -0.5052760187721453 0.26689066873261125 27.414296883071135</coefficients>
      <covariance>
        <row>0.0066958324065271605 0.00041390984665384443 0.00012115580406181054 0.00018900076001492484 -3.3928051445464426e-07 -7.140937956858381e-08 -7.222813756426267e-08 -0.0017504987072060605 0.0008397255065432564 0.0017138272571527527 -0.001693590812404309 -9.689962952972525e-05 -0.0018974007251998882 1.4257441799518054e-07 -5.39568364632877e-08 6.721657153198285e-08 2.328386853283759e-07 -1.777300708783498e-07 5.058468279903839e-08 3.4841057950204885e-08 -9.627547148185694e-09 2.0514282710142945e-07 4.46496103363826e-08</row>
        <row>0.00041390984665384443 0.0001778834172042852 -1.143492756273581e-06 -1.2598828059592742e-05 3.0988370744482064e-07 -2.560139144105155e-08 -5.7343662543438034e-08 3.7621500813966345e-05 0.00017968978613074494 0.000390412702274653 3.169229545993667e-05 -0.0003567674368510025 -6.917332840181264e-05 -5.0365681435293564e-08 -1.2916010910465631e-08 -4.110255200659404e-09 -7.451209375521356e-08 1.4491233889626324e-08 -8.886625430766692e-08 6.092001319552499e-09 9.602563384658635e-09 3.356195244787215e-08 1.2170252312760902e-08</row>
        <row>0.00012115580406181054 -1.143492756273581e-06 0.0001547379754536882 -9.532361823445506e-07 -2.7396087754441837e-08 3.551398090786949e-07 -1.7864224156553032e-08 -2.530567692078511e-05 0.0006755682262499932 -0.00015847449457901723 -2.855637426131094e-06 0.00033914899903918607 2.0360046452678606e-05 6.537681150903651e-09 -1.3635610596355095e-07 -5.966943585746505e-09 4.586520243536624e-09 -1.5270899041807074e-08 2.913114284795974e-08 -6.485574634795199e-08 6.339281812075178e-09 -1.0961671795223312e-07 4.2582129839941735e-09</row>
        <row>0.00018900076001492484 -1.259882805959274e-05 -9.532361823445506e-07 0.0001755788940132999 -6.3481006184454e-08 -1.8460289991858125e-08 3.946985229171997e-07 -6.899904098381329e-05 -0.00010855151037526681 0.0007234953174723696 -2.6391616053562813e-05 0.0003919002597101825 -1.024040059305756e-05 1.3694956496936268e-08 1.5895987451361962e-08 -1.716991856404161e-07 1.6088276881890782e-08 -2.3656231681894773e-08 3.7980038815744006e-08 4.4061587509899905e-09 -9.227608550716232e-08 -2.0147441645545716e-08 -7.153348297105806e-08</row>
        <row>-3.3928051445464426e-07 3.098837074448206e-07 -2.7396087754441834e-08 -6.348100618445399e-08 0.0883960218916759 -0.005874851161155609 -0.018171050869420703 9.478332825564512e-07 6.970548674715266e-07 1.4917431286291187e-06 8.808591515304574e-07 -2.1565390659531215e-06 3.6389482234539937e-07 -0.02173756011811743 0.00144469088220539 0.004468463049966639 -0.02173756024721759 -2.645031557594833e-10 -0.0217375608527193 0.001444690915090762 0.004468462275836076 0.0014446913489120881 0.00446846251219817</row>
        <row>-7.140937956858381e-08 -2.5601391441051546e-08 3.551398090786949e-07 -1.8460289991858122e-08 -0.005874851161155608 0.08511703576111952 -0.002322615695502721 4.747907466686281e-08 3.914807487879086e-06 -1.1883718597885047e-06 1.7312955122113373e-07 2.0324219645571764e-06 3.3952525021935067e-07 0.0014446909244571083 -0.020931221561211577 0.0005711563251237822 0.001444690853483471 2.5938787589620053e-10 0.0014446915056901195 -0.02093122112352038 0.0005711571588436271 -0.02093122170873621 0.0005711569082626086</row>
        <row>-7.222813756426267e-08 -5.734366254343803e-08 -1.7864224156553032e-08 3.9469852291719967e-07 -0.018171050869420703 -0.002322615695502721 0.09905272869013482 -1.253646885917013e-07 -8.60893115762919e-07 4.050068898185219e-06 1.2399376243062936e-07 2.4427016311721544e-06 2.723021683842499e-07 0.004468462521354463 0.0005711569513311449 -0.024358163316495617 0.004468462488768079 2.036795916020656e-10 0.004468463076766803 0.0005711569088504387 -0.024358162217912847 0.0005711565055552428 -0.024358162246077876</row>
        <row>-0.0017504987072060605 3.7621500813966345e-05 -2.530567692078511e-05 -6.89990409838133e-05 9.478332825564512e-07 4.7479074666862814e-08 -1.2536468859170118e-07 0.00611024788964354 -0.0013260526655185603 -0.003743960322513468 -0.000758564418290824 0.002137116807485044 7.382898639145114e-05 -2.2796284068847215e-07 1.2038917881176177e-07 -7.704751787487653e-07 -7.077542327746889e-07 4.1936369800649535e-07 3.821251936429573e-07 -1.5279630183343203e-08 5.963213474740148e-07 -6.705566509492571e-07 2.1071460775829086e-08</row>
        <row>0.0008397255065432564 0.00017968978613074494 0.0006755682262499933 -0.00010855151037526681 6.970548674715266e-07 3.914807487879086e-06 -8.608931157629191e-07 -0.00132605266551856 0.02157105873366167 0.005109461025795462 -0.00010285365446539644 -0.003679624585117663 -0.0009124558353846865 -1.4612582608831785e-07 -3.084421697022635e-06 8.86938539927989e-07 -3.397191125487235e-08 -6.772247284245026e-07 -1.1614861739259653e-06 -8.6790762540906e-07 3.2972586209733028e-09 -2.3214558550714853e-07 1.9652987029258956e-07</row>
        <row>0.0017138272571527527 0.000390412702274653 -0.0001584744945790172 0.0007234953174723696 1.4917431286291187e-06 -1.1883718597885047e-06 4.050068898185218e-06 -0.003743960322513468 0.005109461025795463 0.034534130040481406 0.0005422251944836576 -0.006487804322873382 -0.0033638071464520045 -3.119161616242844e-07 -2.4981993963250416e-07 -2.2027468883325315e-06 -5.316036064733633e-08 -1.2059347719486962e-06 -1.8902537844108368e-06 2.7007295676615216e-07 -1.9121865689772097e-06 2.16947078697327e-06 -8.9449669357114e-07</row>
        <row>-0.001693590812404309 3.169229545993667e-05 -2.8556374261310943e-06 -2.639161605356281e-05 8.808591515304574e-07 1.7312955122113373e-07 1.2399376243062936e-07 -0.000758564418290824 -0.00010285365446539639 0.0005422251944836577 0.00563245405578652 -0.0014792619192442863 -0.0002202514177206781 -2.1232460036290602e-07 -3.2650900922654434e-08 -2.587493319765961e-08 -6.454771564657247e-07 3.170138014831918e-07 -1.1084398629391624e-07 -4.302414728122178e-08 -2.417537412805168e-07 -1.719697830891095e-07 -3.42681361953635e-08</row>
        <row>-9.689962952972525e-05 -0.0003567674368510025 0.00033914899903918607 0.0003919002597101825 -2.1565390659531215e-06 2.0324219645571764e-06 2.4427016311721552e-06 0.002137116807485044 -0.003679624585117664 -0.006487804322873382 -0.001479261919244286 0.02916225074811043 -0.00032149071970845664 4.801744130423661e-07 -7.928750824240167e-08 -3.3365665403397277e-06 4.1812841865323025e-07 -4.177445887678947e-07 3.7513497841322123e-06 -4.52171291448083e-07 -1.875893982818016e-07 -3.6115400751299605e-06 -5.456448820035149e-07</row>
        <row>-0.0018974007251998882 -6.917332840181264e-05 2.0360046452678606e-05 -1.0240400593057558e-05 3.6389482234539937e-07 3.395252502193506e-07 2.723021683842499e-07 7.38289863914513e-05 -0.0009124558353846865 -0.0033638071464520036 -0.00022025141772067798 -0.00032149071970845653 0.006214380069478918 -9.937960895453261e-08 1.2475878703369667e-08 -4.153490313569801e-08 -1.0911303985291235e-08 5.012174979251079e-07 -3.511292551725433e-07 -8.068468133236916e-08 -1.3487761619936234e-07 -5.213555710757125e-07 -6.846327712557025e-08</row>
        <row>1.4257441799518054e-07 -5.0365681435293564e-08 6.537681150903649e-09 1.3694956496936268e-08 -0.02173756011811743 0.0014446909244571083 0.004468462521354463 -2.2796284068847215e-07 -1.4612582608831785e-07 -3.119161616242843e-07 -2.1232460036290602e-07 4.80174413042366e-07 -9.937960895453261e-08 0.007012752686292371 -0.0003551808629233589 -0.0044356200011688544 0.0036757149492128998 0.0016685185398167138 0.007012752266237678 -0.0003551808947739154 0.0005699359219759358 -0.002023699528087607 -0.0010985827411023783</row>
        <row>-5.39568364632877e-08 -1.2916010910465635e-08 -1.3635610596355095e-07 1.5895987451361962e-08 0.0014446908822053897 -0.020931221561211577 0.0005711569513311444 1.2038917881176182e-07 -3.0844216970226347e-06 -2.4981993963250453e-07 -3.265090092265444e-08 -7.928750824240167e-08 1.2475878703369621e-08 -0.0003551808629233589 0.020162663806535242 0.014876246884792523 -0.00035518114893009844 -0.015016668246503233 -0.015371848529053152 0.0034774744993892226 -0.00014041912625196846 0.006814510790499058 -0.00014042034865508997</row>
        <row>6.721657153198285e-08 -4.110255200659356e-09 -5.966943585746531e-09 -1.7169918564041622e-07 0.004468463049966656 0.0005711563251237741 -0.024358163316495644 -7.704751787487645e-07 8.869385399279898e-07 -2.2027468883325345e-06 -2.5874933197659834e-08 -3.3365665403397234e-06 -4.1534903135698576e-08 -0.0044356200011688544 0.014876246884792516 0.35637740777825877 0.028934750473276625 -0.21857592642814583 -0.29142080585060104 -0.0018089387865289734 -0.14501241030979495 0.1825623576036684 0.002651478403179612</row>
        <row>2.328386853283759e-07 -7.451209375521356e-08 4.586520243536621e-09 1.6088276881890782e-08 -0.02173756024721759 0.0014446908534834703 0.004468462488768078 -7.077542327746889e-07 -3.3971911254872184e-08 -5.316036064733575e-08 -6.454771564657248e-07 4.181284186532305e-07 -1.0911303985291321e-08 0.0036757149492128998 -0.0003551811489300988 0.028934750473276625 0.02036090350636417 -0.015016665660007086 -0.02302058150790062 -0.00035518084509624664 -0.016115249727829635 0.01466148542634234 -0.0010985826746881147</row>
        <row>-1.777300708783498e-07 1.4491233889626352e-08 -1.5270899041807057e-08 -2.365623168189469e-08 -2.645031561119275e-10 2.5938788099453935e-10 2.0367961305475782e-10 4.193636980064951e-07 -6.772247284245034e-07 -1.2059347719486932e-06 3.1701380148319193e-07 -4.177445887678956e-07 5.012174979251082e-07 0.0016685185398167147 -0.01501666824650323 -0.21857592642814583 -0.015016665660007087 0.17519445342061088 0.18854259369201562 0.0016685186239368127 0.08676296076964649 -0.1167962963482573 0.001668518478932917</row>
        <row>5.058468279903839e-08 -8.886625430766691e-08 2.9131142847959764e-08 3.79800388157441e-08 -0.021737560852719304 0.0014446915056901281 0.004468463076766832 3.82125193642956e-07 -1.161486173925968e-06 -1.8902537844108398e-06 -1.1084398629391563e-07 3.751349784132209e-06 -3.5112925517254235e-07 0.00701275226623768 -0.015371848529053149 -0.29142080585060104 -0.023020581507900623 0.18854259369201565 0.2656331269108673 0.0013133375847515848 0.12153752706256768 -0.15302462508905149 0.000569935534323704</row>
        <row>3.4841057950204885e-08 6.092001319552498e-09 -6.485574634795198e-08 4.4061587509899905e-09 0.0014446909150907618 -0.02093122112352038 0.0005711569088504388 -1.5279630183343213e-08 -8.679076254090599e-07 2.7007295676615216e-07 -4.3024147281221774e-08 -4.52171291448083e-07 -8.068468133236916e-08 -0.00035518089477391547 0.0034774744993892226 -0.0018089387865289738 -0.00035518084509624664 0.0016685186239368127 0.0013133375847515848 0.006814512218913586 -0.00014042057319054864 0.0034774747075984754 -0.00014042036416580763</row>
        <row>-9.627547148185694e-09 9.602563384658645e-09 6.339281812075187e-09 -9.227608550716232e-08 0.004468462275836074 0.0005711571588436301 -0.024358162217912836 5.963213474740146e-07 3.297258620972588e-09 -1.912186568977212e-06 -2.4175374128051663e-07 -1.875893982818037e-07 -1.3487761619936213e-07 0.000569935921975936 -0.00014041912625196494 -0.14501241030979495 -0.016115249727829635 0.08676296076964649 0.12153752706256768 -0.00014042057319054861 0.09275148296582686 -0.08690338445445467 0.005988515108337201</row>
        <row>2.0514282710142945e-07 3.3561952447872156e-08 -1.0961671795223314e-07 -2.0147441645545782e-08 0.001444691348912095 -0.020931221708736212 0.0005711565055552257 -6.705566509492566e-07 -2.3214558550714726e-07 2.169470786973271e-06 -1.7196978308910975e-07 -3.6115400751299593e-06 -5.213555710757128e-07 -0.002023699528087608 0.006814510790499052 0.18256235760366837 0.01466148542634234 -0.11679629634825728 -0.15302462508905146 0.003477474707598476 -0.08690338445445467 0.12194229430277503 -0.0018089388559581383</row>
        <row>4.46496103363826e-08 1.2170252312760902e-08 4.258212983994173e-09 -7.153348297105805e-08 0.00446846251219817 0.0005711569082626086 -0.024358162246077873 2.1071460775829083e-08 1.9652987029258954e-07 -8.9449669357114e-07 -3.4268136195363494e-08 -5.456448820035149e-07 -6.846327712557025e-08 -0.0010985827411023783 -0.00014042034865508984 0.002651478403179612 -0.0010985826746881147 0.0016685184789329169 0.0005699355343237038 -0.00014042036416580763 0.0059885151083372 -0.0018089388559581383 0.007657034301233336</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="12.767716034664028" rms-held-out="13.608153134770173" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.080358750831396" rms-held-out="14.75887009178372" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.506849224438527" rms-held-out="4.52008256099296" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.0880432755285323" rms="4.220148293409343" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.6739643055666793" rms="3.910834678834938" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.9448213279813285" rms="5.047837392568065" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.022813707330754385" rms="4.771320096707217" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.4379798717828187" rms="4.665214503973732" flagged="false"/>
        <position-residual position="S06" samples="200" mean="-0.5428771475179935" rms="4.480456516617169" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.08511527248910511" rms="4.210299230412356" flagged="false"/>
        <position-residual position="S08" samples="200" mean="-0.30902774776515207" rms="4.490531499598775" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.6744457215170496" rms="4.760740701957277" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.1677841634054662" rms="4.251814498010194" flagged="false"/>
        <position-residual position="S11" samples="200" mean="-0.25674203593542866" rms="4.335192207159479" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.4250804384013822" rms="4.457868703664511" flagged="false"/>
        <position-residual position="S13" samples="200" mean="0.3616785935833007" rms="4.19728619527623" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.3621524350757692" rms="4.459924818450562" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.46549083814204995" rms="4.495848832022067" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.0850170360721636" rms="5.184817055251082" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.19430254971192795" rms="4.414901299103362" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.13321603021360673" rms="4.395511518663769" flagged="false"/>
        <position-residual position="S19" samples="200" mean="-0.6518852088427991" rms="4.4255767223615035" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.3906333709501606" rms="4.2348989870479725" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.048178149251274505" rms="4.593701789849367" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.766847326310307" rms="4.6203711779324905" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.1443659035898488" rms="4.4803952408375" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.7406967266636197" rms="4.4031132895816105" flagged="false"/>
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
        <physical-parameter name="mu" value="-4.998892913074224e-06" sigma="4.090367651715484e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998734351433671e-06" sigma="7.865021132878668e-12" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57042169835794" sigma="1.4583572695199753e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5713330739482299" sigma="1.4860331845756063e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-6.815277072587993e-07" sigma="6.62390076597379e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="4.194171024257381e-07" sigma="6.468530243070304e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="2.826721289060634e-07" sigma="6.424002983611629e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.504468905299224" noise-sigma="4.468628278898436" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257">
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
        <row>0.006695080451444341 0.00041385760162832626 0.00012114090364956949 0.00018897781209349963 -3.392445235747831e-07 -7.140200023355894e-08 -7.222085043994678e-08 -0.0017502951024818841 0.0008396126769531157 0.0017135981187468355 -0.0016933946311140197 -9.688324746997087e-05 -0.0018971766921878686 1.4255744774125778e-07 -5.3948946846889274e-08 6.721138264758455e-08 2.3281227302880046e-07 -1.7770931068691956e-07 5.05795573377832e-08 3.4836938480670296e-08 -9.626036523646868e-09 2.051185109134388e-07 4.464428421979674e-08</row>
        <row>0.00041385760162832626 0.00017786291533578233 -1.1435066720930938e-06 -1.2597409864470129e-05 3.0973588041970377e-07 -2.5591024690392397e-08 -5.731389326563591e-08 3.761851730594584e-05 0.00017966690458554672 0.00039036451998577815 3.1690009856677645e-05 -0.00035672385687593553 -6.916319312230893e-05 -5.033190090105624e-08 -1.29161662626171e-08 -4.115599891652937e-09 -7.44754519931805e-08 1.4489617754783288e-08 -8.882767842401759e-08 6.089410556288948e-09 9.595690439231864e-09 3.355584423426581e-08 1.2163035456437194e-08</row>
        <row>0.00012114090364956949 -1.1435066720930938e-06 0.00015472108113284848 -9.532247758779791e-07 -2.7385516093878745e-08 3.5499157534489056e-07 -1.785940385069676e-08 -2.530226867909685e-05 0.0006754894415733134 -0.0001584568860681535 -2.8548670423885536e-06 0.0003391095684862507 2.03581965875703e-05 6.535039220459798e-09 -1.363132871377777e-07 -5.966915643514484e-09 4.584089640353182e-09 -1.5269063232034756e-08 2.912588710278789e-08 -6.482131301704301e-08 6.337858874289541e-09 -1.0957709580666771e-07 4.257011068988592e-09</row>
        <row>0.00018897781209349963 -1.2597409864470129e-05 -9.532247758779791e-07 0.00017555933802424194 -6.345058667587372e-08 -1.8455395297097755e-08 3.9452798717700403e-07 -6.899012735072881e-05 -0.00010853905050756212 0.0007234093893845392 -2.638778761698747e-05 0.0003918533663205122 -1.023851906727569e-05 1.368757727427235e-08 1.5893440787454063e-08 -1.7164767656504622e-07 1.6080551871831838e-08 -2.3653320869380846e-08 3.7969753321242744e-08 4.404938260650189e-09 -9.223400013259043e-08 -2.014575814267638e-08 -7.149388740891117e-08</row>
        <row>-3.392445235747831e-07 3.0973588041970366e-07 -2.7385516093878745e-08 -6.345058667587371e-08 0.08836815058292423 -0.005872998817672616 -0.01816532152802201 9.475631457798188e-07 6.968348714942925e-07 1.4912862847198514e-06 8.806094413506592e-07 -2.1558787064449807e-06 3.638038528498685e-07 -0.021730600492998135 0.0014442283414557594 0.0044670324003954365 -0.021730600622069062 -2.643502178247079e-10 -0.021730601227281203 0.0014442283743366065 0.004467031626657353 0.0014442288079652421 0.004467031862902193</row>
        <row>-7.140200023355894e-08 -2.559102469039239e-08 3.5499157534489056e-07 -1.845539529709775e-08 -0.005872998817672616 0.08509019831839425 -0.0023218833736389495 4.746915164992152e-08 3.913653184226645e-06 -1.1880289909965582e-06 1.730821465003898e-07 2.0318190484841456e-06 3.3942876138218367e-07 0.0014442283836988592 -0.020924520098218612 0.0005709734604194995 0.0014442283127526754 2.5925947338729324e-10 0.001444228964693295 -0.020924519660662357 0.000570974293777393 -0.020924520245658326 0.0005709740433051977</row>
        <row>-7.222085043994678e-08 -5.73138932656359e-08 -1.785940385069676e-08 3.9452798717700403e-07 -0.01816532152802201 -0.00232188337363895 0.09902149731645143 -1.253201780847889e-07 -8.606408653707562e-07 4.04886962959328e-06 1.2396359027283842e-07 2.441963821829565e-06 2.722258663349162e-07 0.004467031872054545 0.000570974086367659 -0.02435036466356265 0.004467031839484006 2.0356829520151894e-10 0.004467032427233165 0.0005709740438928833 -0.024350363565413733 0.0005709736407573645 -0.024350363593543076</row>
        <row>-0.0017502951024818841 3.761851730594584e-05 -2.530226867909685e-05 -6.899012735072881e-05 9.475631457798188e-07 4.746915164992153e-08 -1.2532017808478876e-07 0.0061056546263684106 -0.001324986277948764 -0.0037410032991335085 -0.0007575405588479442 0.002135177723711713 7.414961106168215e-05 -2.278958418744981e-07 1.2027867581920162e-07 -7.698296729895436e-07 -7.073162872541678e-07 4.1905619216645134e-07 3.8166799752928573e-07 -1.5276631563995227e-08 5.958311475368892e-07 -6.700188832821638e-07 2.106170826633883e-08</row>
        <row>0.0008396126769531157 0.00017966690458554672 0.0006754894415733134 -0.00010853905050756211 6.968348714942924e-07 3.913653184226646e-06 -8.606408653707562e-07 -0.0013249862779487636 0.021555577867994346 0.00510479507041631 -0.00010274175168388702 -0.0036759676970516816 -0.0009116844242364874 -1.4607438817412096e-07 -3.082497783896557e-06 8.862817712736293e-07 -3.4040917361484846e-08 -6.766751732719777e-07 -1.1605330672279852e-06 -8.676314276156902e-07 3.4138416039255436e-09 -2.3252532630094775e-07 1.9646878581460016e-07</row>
        <row>0.0017135981187468355 0.0003903645199857782 -0.0001584568860681535 0.0007234093893845392 1.4912862847198514e-06 -1.1880289909965582e-06 4.048869629593279e-06 -0.0037410032991335085 0.0051047950704163104 0.034508732653923097 0.0005417688469683422 -0.006482166534285893 -0.0033612013332833006 -3.1180944742260696e-07 -2.4940624152613936e-07 -2.2016771357288153e-06 -5.3309718163514524e-08 -1.2049408637877836e-06 -1.8888092969342306e-06 2.699900310775688e-07 -1.9111017699009154e-06 2.1677706445838247e-06 -8.942103593011215e-07</row>
        <row>-0.0016933946311140197 3.1690009856677645e-05 -2.854867042388554e-06 -2.638778761698747e-05 8.806094413506592e-07 1.730821465003898e-07 1.2396359027283842e-07 -0.0007575405588479442 -0.00010274175168388697 0.0005417688469683423 0.005628233655641377 -0.0014781327164749257 -0.0002196882913824701 -2.1226259554743052e-07 -3.2650856417605526e-08 -2.5912794386728756e-08 -6.450835639819921e-07 3.167877789462883e-07 -1.1086497938818576e-07 -4.3012192335473225e-08 -2.415613302826693e-07 -1.718816812962594e-07 -3.426001704371707e-08</row>
        <row>-9.688324746997087e-05 -0.00035672385687593553 0.0003391095684862507 0.0003918533663205122 -2.1558787064449807e-06 2.031819048484146e-06 2.4419638218295655e-06 0.002135177723711713 -0.0036759676970516825 -0.006482166534285893 -0.0014781327164749255 0.02913987671716865 -0.00032112477551474167 4.800161765936032e-07 -7.953220482010635e-08 -3.334154358965214e-06 4.180556610170143e-07 -4.174675116566625e-07 3.748523091360525e-06 -4.520267649091026e-07 -1.8774283971784315e-07 -3.608843502012602e-06 -5.454678121760531e-07</row>
        <row>-0.0018971766921878686 -6.916319312230893e-05 2.03581965875703e-05 -1.0238519067275689e-05 3.638038528498685e-07 3.3942876138218367e-07 2.722258663349162e-07 7.414961106168234e-05 -0.0009116844242364874 -0.0033612013332832997 -0.00021968829138247 -0.00032112477551474156 0.006209694917617719 -9.935534466414533e-08 1.2417584241783257e-08 -4.157554219815496e-08 -1.0990966693256231e-08 5.008257576567869e-07 -3.508676858918015e-07 -8.066087018056637e-08 -1.3479394353196834e-07 -5.210061756621498e-07 -6.844393656725519e-08</row>
        <row>1.4255744774125778e-07 -5.033190090105624e-08 6.5350392204597975e-09 1.368757727427235e-08 -0.021730600492998138 0.0014442283836988592 0.004467031872054545 -2.2789584187449812e-07 -1.4607438817412096e-07 -3.1180944742260686e-07 -2.1226259554743052e-07 4.800161765936031e-07 -9.935534466414533e-08 0.007009590649973679 -0.0003550653638684959 -0.0044324144039406006 0.0036754012691351087 0.001667094361910568 0.007009590230211492 -0.0003550653957014449 0.0005688689853060538 -0.002022159851063157 -0.001098225499791726</row>
        <row>-5.3948946846889274e-08 -1.2916166262617102e-08 -1.363132871377777e-07 1.589344078745406e-08 0.0014442283414557592 -0.020924520098218616 0.0005709740863676584 1.2027867581920167e-07 -3.0824977838965567e-06 -2.4940624152613973e-07 -3.265085641760553e-08 -7.953220482010635e-08 1.2417584241783218e-08 -0.0003550653638684959 0.020148172809509646 0.01486347494577343 -0.0003550656496925079 -0.015003850644436408 -0.015358915428317466 0.0034772252839094394 -0.00014037346459539466 0.0068114132197243295 -0.00014037468624062728</row>
        <row>6.721138264758455e-08 -4.115599891652889e-09 -5.96691564351451e-09 -1.7164767656504633e-07 0.004467032400395453 0.0005709734604194914 -0.02435036466356268 -7.698296729895427e-07 8.862817712736299e-07 -2.2016771357288187e-06 -2.5912794386728978e-08 -3.33415435896521e-06 -4.157554219815553e-08 -0.0044324144039406006 0.014863474945773426 0.3560763830479745 0.028909472512323887 -0.21838935912227964 -0.2911726416532354 -0.0018074689462215503 -0.14488546957755305 0.1824064557853477 0.0026523793909034024</row>
        <row>2.3281227302880046e-07 -7.44754519931805e-08 4.5840896403531785e-09 1.6080551871831838e-08 -0.021730600622069062 0.001444228312752675 0.004467031839484005 -7.073162872541677e-07 -3.4040917361484674e-08 -5.330971816351394e-08 -6.450835639819923e-07 4.180556610170145e-07 -1.0990966693256317e-08 0.0036754012691351087 -0.00035506564969250824 0.028909472512323887 0.020346348045192447 -0.01500384805944051 -0.02299810834133695 -0.00035506534604924536 -0.01610207488515627 0.014648783324438749 -0.0010982254334155207</row>
        <row>-1.7770931068691956e-07 1.4489617754783317e-08 -1.5269063232034736e-08 -2.3653320869380763e-08 -2.64350218176636e-10 2.592594784781667e-10 2.035683166227986e-10 4.190561921664511e-07 -6.766751732719785e-07 -1.2049408637877807e-06 3.167877789462884e-07 -4.1746751165666337e-07 5.008257576567873e-07 0.0016670943619105688 -0.015003850644436404 -0.21838935912227966 -0.015003848059440512 0.17504491473513012 0.18838166158807287 0.0016670944459537614 0.08668890351987904 -0.1166966038948549 0.0016670943010406447</row>
        <row>5.05795573377832e-08 -8.882767842401758e-08 2.9125887102787917e-08 3.796975332124283e-08 -0.02173060122728121 0.0014442289646933036 0.004467032427233194 3.8166799752928446e-07 -1.1605330672279877e-06 -1.8888092969342336e-06 -1.1086497938818516e-07 3.7485230913605216e-06 -3.5086768589180053e-07 0.0070095902302114935 -0.015358915428317459 -0.2911726416532354 -0.022998108341336955 0.1883816615880729 0.26540921729689015 0.0013120289059084561 0.1214332072285911 -0.1528941973117609 0.0005688685978444241</row>
        <row>3.4836938480670296e-08 6.089410556288947e-09 -6.4821313017043e-08 4.404938260650189e-09 0.0014442283743366063 -0.020924519660662357 0.0005709740438928834 -1.5276631563995237e-08 -8.676314276156901e-07 2.699900310775688e-07 -4.3012192335473225e-08 -4.5202676490910264e-07 -8.066087018056637e-08 -0.0003550653957014449 0.0034772252839094394 -0.0018074689462215508 -0.00035506534604924536 0.0016670944459537614 0.0013120289059084563 0.006811414647185485 -0.00014037491065224032 0.0034772254920013446 -0.00014037470173888393</row>
        <row>-9.626036523646868e-09 9.595690439231874e-09 6.337858874289551e-09 -9.223400013259041e-08 0.004467031626657352 0.0005709742937773959 -0.024350363565413726 5.958311475368892e-07 3.413841603924842e-09 -1.9111017699009175e-06 -2.4156133028266914e-07 -1.8774283971784522e-07 -1.3479394353196812e-07 0.0005688689853060539 -0.00014037346459539114 -0.14488546957755305 -0.016102074885156272 0.08668890351987904 0.1214332072285911 -0.00014037491065224032 0.09267547834384104 -0.08682928154024766 0.005986567740387446</row>
        <row>2.051185109134388e-07 3.355584423426582e-08 -1.0957709580666773e-07 -2.0145758142676443e-08 0.001444228807965249 -0.02092452024565833 0.0005709736407573474 -6.700188832821631e-07 -2.3252532630094648e-07 2.1677706445838264e-06 -1.7188168129625963e-07 -3.6088435020126006e-06 -5.2100617566215e-07 -0.0020221598510631574 0.0068114132197243235 0.18240645578534767 0.014648783324438749 -0.11669660389485487 -0.1528941973117609 0.0034772254920013446 -0.08682928154024766 0.12184092845295555 -0.0018074690156188052</row>
        <row>4.464428421979674e-08 1.2163035456437194e-08 4.257011068988592e-09 -7.149388740891116e-08 0.004467031862902193 0.0005709740433051977 -0.024350363593543072 2.1061708266338826e-08 1.964687858146001e-07 -8.942103593011215e-07 -3.4260017043717064e-08 -5.454678121760531e-07 -6.84439365672552e-08 -0.001098225499791726 -0.00014037468624062717 0.002652379390903403 -0.0010982254334155207 0.0016670943010406445 0.0005688685978444237 -0.00014037470173888393 0.005986567740387445 -0.0018074690156188052 0.007653662754972498</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="13.216867896315943" rms-held-out="13.950205596780142" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.737360539508988" rms-held-out="15.422427915934092" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.5035483884918355" rms-held-out="4.521420264420231" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="0.6702693806021909" rms="4.45547259475051" flagged="false"/>
        <position-residual position="S02" samples="200" mean="-0.3806964904247181" rms="4.201051037278849" flagged="false"/>
        <position-residual position="S03" samples="200" mean="-0.36295394198536535" rms="4.417704218709388" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.43301191246644377" rms="4.382039972015069" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9757349212130482" rms="4.476765979641401" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.5279924197876373" rms="4.683842012211045" flagged="false"/>
        <position-residual position="S07" samples="200" mean="1.0889582425813806" rms="4.224405881788104" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.8117007274182217" rms="4.4271698714744705" flagged="false"/>
        <position-residual position="S09" samples="200" mean="1.392288174008582" rms="4.627033753873443" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.23418214479029587" rms="4.55586888276414" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.8175708424226258" rms="4.506220376588305" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.3309588226151501" rms="4.422288292532139" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-1.2015666059055405" rms="4.781512554456731" flagged="false"/>
        <position-residual position="S14" samples="200" mean="-1.0448135550888917" rms="4.626122605908482" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.3387161577690825" rms="4.199122364915534" flagged="false"/>
        <position-residual position="S16" samples="200" mean="-0.03803687687005208" rms="4.371752715330776" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.48610816974865134" rms="4.617388455901927" flagged="false"/>
        <position-residual position="S18" samples="200" mean="0.10189535032790253" rms="4.278102109863494" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.6463908863926999" rms="4.576439246620842" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.10560370540218234" rms="4.340628081579284" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.09038656585196403" rms="4.4993271420609675" flagged="false"/>
        <position-residual position="S22" samples="200" mean="0.13910896938881212" rms="4.7089012843087295" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.11989614957286676" rms="4.918266980012614" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.9145993860794581" rms="4.4198718349084425" flagged="false"/>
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
        <physical-parameter name="mu" value="3.6656530377541872e-06" sigma="4.091890434603284e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.000876119253568e-06" sigma="7.1114910083462174e-12" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="3.141870317718883" sigma="2.2246147763910663e-06" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7857855881337259" sigma="1.5217711398833885e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="4.928167709559087e-07" sigma="6.426530349297179e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="2.971981677180273e-07" sigma="6.389908369552592e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-3.8321583705558246e-07" sigma="6.704411677117197e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.497042728513305" noise-sigma="4.497274427468846" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257">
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
      <coefficients>1.47186783315707 0.015354168846246638 -0.1495129993607624 0.07133935241885594 47.935229420377745 -99.02646313987796 200064.50787692983 -0.05514510791518724 0.13485921934071804 0.09508109069608875 -0.1479623242752932 -0.03819019482708099 -8.550759230714252 -0.2285617454605455 -0.3380729177144051 0.11000499272471799 0.4100771077716652 -0.24273517961966481 -0.17786559756742762 -0.09077581013069373 -0.7121785726127202 0.44978733385142317 41.13406718455923</coefficients>
      <covariance>
        <row>0.006693391071966941 0.00041374022537019164 0.00012110742764652094 0.00018892625615832417 -3.39163664684139e-07 -7.138542145454312e-08 -7.220447882607006e-08 -0.00174983767403917 0.0008393591884158585 0.00171308332507194 -0.001692953880525006 -9.684644272434322e-05 -0.001896673368543394 1.4251932152952202e-07 -5.393122164450339e-08 6.719972504327629e-08 2.3275293385034e-07 -1.776626698141461e-07 5.056804222304487e-08 3.4827683476683336e-08 -9.622642679849202e-09 2.0506388096292895e-07 4.463231830286903e-08</row>
        <row>0.00041374022537019164 0.000177816854824073 -1.1435379360614257e-06 -1.2594223677170075e-05 3.0940376491421203e-07 -2.5567734235668374e-08 -5.72470121338702e-08 3.7611814409275996e-05 0.0001796154977744854 0.0003902562712727113 3.168487490736021e-05 -0.0003566259479486793 -6.914042270213025e-05 -5.0256007882204385e-08 -1.2916515284443611e-08 -4.127607538763539e-09 -7.43931307984592e-08 1.4485986866318121e-08 -8.874101193602019e-08 6.083590019413479e-09 9.580249340130911e-09 3.354212121949285e-08 1.2146821710106887e-08</row>
        <row>0.00012110742764652094 -1.1435379360614257e-06 0.00015468312551613231 -9.531991495460666e-07 -2.7361765278430617e-08 3.546585461075477e-07 -1.784857431316927e-08 -2.5294611554763602e-05 0.0006753124400223464 -0.0001584173259168088 -2.853136260172825e-06 0.00033902098185596707 2.0354040589131914e-05 6.529103728866567e-09 -1.362170882461678e-07 -5.966852867114127e-09 4.578628927034489e-09 -1.5264938811009312e-08 2.911407928575915e-08 -6.474395339290423e-08 6.334662031888185e-09 -1.0948807873490622e-07 4.254310787295708e-09</row>
        <row>0.00018892625615832417 -1.2594223677170073e-05 -9.531991495460666e-07 0.00017551540257207247 -6.33822447034843e-08 -1.8444398633779377e-08 3.9414485314914486e-07 -6.897010154181274e-05 -0.00010851105755256737 0.0007232163390928002 -2.6379186462039937e-05 0.0003917480133121413 -1.0234291938402291e-05 1.3670998747692215e-08 1.5887719326371955e-08 -1.7153195372891157e-07 1.6063196482188936e-08 -2.3646781294031274e-08 3.794664542062161e-08 4.402196246692793e-09 -9.213944904872264e-08 -2.0141975901871595e-08 -7.14049300607724e-08</row>
        <row>-3.39163664684139e-07 3.0940376491421203e-07 -2.7361765278430617e-08 -6.33822447034843e-08 0.08830553352229233 -0.005868837251195094 -0.018152449706288085 9.469562431376786e-07 6.963406176518207e-07 1.4902599165998334e-06 8.800484301111747e-07 -2.154395110115562e-06 3.635994762822641e-07 -0.021714964655013172 0.0014431891745324407 0.004463818232315239 -0.02171496478401842 -2.6400661989681453e-10 -0.021714965388580008 0.001443189207403122 0.0044638174594589216 0.0014431896405988497 0.0044638176954403305</row>
        <row>-7.138542145454312e-08 -2.556773423566837e-08 3.546585461075477e-07 -1.8444398633779377e-08 -0.005868837251195094 0.08502990399230766 -0.002320238103122434 4.744685810931316e-08 3.911059868554371e-06 -1.1872586850118125e-06 1.7297564471034087e-07 2.0304645074169405e-06 3.392119847886976e-07 0.001443189216756178 -0.020909464260034205 0.0005705626275311868 0.0014431891458716731 2.589709979605679e-10 0.0014431897972146182 -0.020909463822781117 0.0005705634600759022 -0.02090946440728314 0.0005705632098481945</row>
        <row>-7.220447882607006e-08 -5.7247012133870196e-08 -1.784857431316927e-08 3.941448531491448e-07 -0.018152449706288085 -0.002320238103122434 0.09895133136777015 -1.2522017857866868e-07 -8.600741471645463e-07 4.046175293464163e-06 1.238958040109652e-07 2.4403062228717503e-06 2.720544423773246e-07 0.0044638177045838254 0.0005705632528970075 -0.024332843824196922 0.004463817672048885 2.0331825120382822e-10 0.00446381825923736 0.0005705632104355558 -0.024332842727022727 0.0005705628076587753 -0.024332842755071887</row>
        <row>-0.00174983767403917 3.7611814409275996e-05 -2.5294611554763602e-05 -6.897010154181274e-05 9.469562431376786e-07 4.7446858109313164e-08 -1.2522017857866857e-07 0.006095335173932225 -0.001322590478895696 -0.0037343599041669293 -0.0007552403055880578 0.0021308212822081295 7.486994230248661e-05 -2.2774531902556205e-07 1.2003041433113177e-07 -7.683794478270457e-07 -7.063323771889364e-07 4.1836533433834373e-07 3.806408381294346e-07 -1.526989471746975e-08 5.947298401150447e-07 -6.68810707845686e-07 2.1039797796202483e-08</row>
        <row>0.0008393591884158585 0.0001796154977744854 0.0006753124400223464 -0.00010851105755256737 6.963406176518206e-07 3.911059868554371e-06 -8.600741471645463e-07 -0.0013225904788956955 0.021520797789571694 0.0050943123043042035 -0.00010249034536073644 -0.0036677519514693056 -0.0009099513338003953 -1.4595882521219686e-07 -3.0781754255193643e-06 8.848062423339016e-07 -3.4195949893334135e-08 -6.75440515487773e-07 -1.1583917705839047e-06 -8.670109079935972e-07 3.675762699099407e-09 -2.3337847074857982e-07 1.9633155040538377e-07</row>
        <row>0.00171308332507194 0.0003902562712727113 -0.0001584173259168088 0.0007232163390928002 1.4902599165998334e-06 -1.1872586850118125e-06 4.046175293464163e-06 -0.0037343599041669293 0.0050943123043042035 0.034451673629239954 0.0005407435940715259 -0.0064695003996254104 -0.0033553469845466156 -3.1156969801951087e-07 -2.4847680690072056e-07 -2.1992737766241235e-06 -5.364527214591578e-08 -1.2027079005592215e-06 -1.8855640399313914e-06 2.698037261244634e-07 -1.9086646066467975e-06 2.1639510206102527e-06 -8.935670665692848e-07</row>
        <row>-0.001692953880525006 3.168487490736021e-05 -2.8531362601728253e-06 -2.6379186462039937e-05 8.800484301111747e-07 1.7297564471034084e-07 1.2389580401096518e-07 -0.0007552403055880578 -0.00010249034536073639 0.0005407435940715259 0.005618751895953169 -0.0014755957936879575 -0.0002184231439013398 -2.1212329246250217e-07 -3.265075643036164e-08 -2.5997855206536724e-08 -6.441992996427132e-07 3.162799855368162e-07 -1.1091214351199631e-07 -4.2985333763116335e-08 -2.41129050219117e-07 -1.7168374745132134e-07 -3.424177615609124e-08</row>
        <row>-9.684644272434322e-05 -0.0003566259479486793 0.0003390209818559671 0.00039174801331214124 -2.1543951101155615e-06 2.030464507416941e-06 2.4403062228717507e-06 0.0021308212822081295 -0.0036677519514693065 -0.0064695003996254104 -0.001475595793687957 0.02908961011273526 -0.00032030262719117715 4.796606747621449e-07 -8.008195225317696e-08 -3.328735032993521e-06 4.1789220011322393e-07 -4.1684501651557244e-07 3.74217250358406e-06 -4.517020644389924e-07 -1.8808756883658178e-07 -3.6027852474866878e-06 -5.450699983445949e-07</row>
        <row>-0.001896673368543394 -6.914042270213025e-05 2.0354040589131914e-05 -1.023429193840229e-05 3.635994762822641e-07 3.392119847886976e-07 2.720544423773246e-07 7.486994230248678e-05 -0.0009099513338003951 -0.0033553469845466147 -0.0002184231439013397 -0.00032030262719117704 0.006199169023739675 -9.930083130935787e-08 1.2286617021399675e-08 -4.166684392569717e-08 -1.1169940872731941e-08 4.999456545962541e-07 -3.5028003140963905e-07 -8.060737486933304e-08 -1.3460596037932475e-07 -5.20221206646504e-07 -6.840048511244703e-08</row>
        <row>1.4251932152952202e-07 -5.0256007882204385e-08 6.529103728866566e-09 1.3670998747692215e-08 -0.021714964655013175 0.001443189216756178 0.0044638177045838254 -2.2774531902556208e-07 -1.4595882521219686e-07 -3.1156969801951076e-07 -2.1212329246250217e-07 4.796606747621448e-07 -9.930083130935787e-08 0.007002486662799917 -0.0003548058779797735 -0.0044252125506730935 0.0036746965399591285 0.0016638947333931452 0.007002486243694891 -0.00035480590977316466 0.000566471952617577 -0.0020187007365144822 -0.001097422903795656</row>
        <row>-5.393122164450339e-08 -1.2916515284443615e-08 -1.362170882461678e-07 1.5887719326371952e-08 0.0014431891745324405 -0.02090946426003421 0.000570563252897007 1.2003041433113182e-07 -3.078175425519364e-06 -2.4847680690072093e-07 -3.2650756430361645e-08 -8.008195225317696e-08 1.2286617021399635e-08 -0.0003548058779797735 0.020115616618931978 0.014834780875930112 -0.0003548061633932608 -0.014975053985731759 -0.0153298592845913 0.0034766653840874744 -0.00014027087885951447 0.006804454064029816 -0.00014027209880203645</row>
        <row>6.719972504327629e-08 -4.127607538763492e-09 -5.9668528671141535e-09 -1.7153195372891165e-07 0.004463818232315255 0.0005705626275311788 -0.024332843824196954 -7.683794478270449e-07 8.848062423339025e-07 -2.199273776624127e-06 -2.5997855206536946e-08 -3.328735032993517e-06 -4.166684392569774e-08 -0.0044252125506730935 0.014834780875930108 0.3554000860015799 0.028852681795112484 -0.21797020778613543 -0.29061510369434174 -0.0018041667302951606 -0.14460027825057703 0.18205619905010118 0.0026544035944824967</row>
        <row>2.3275293385034e-07 -7.43931307984592e-08 4.578628927034486e-09 1.6063196482188933e-08 -0.02171496478401842 0.0014431891458716725 0.0044638176720488846 -7.063323771889364e-07 -3.419594989333397e-08 -5.3645272145915185e-08 -6.441992996427133e-07 4.1789220011322414e-07 -1.1169940872732027e-08 0.0036746965399591285 -0.0003548061633932612 0.028852681795112484 0.020313647026275996 -0.014975051404106397 -0.022947619013912627 -0.0003548058601781855 -0.016072475632037446 0.014620246154112945 -0.0010974228375049543</row>
        <row>-1.776626698141461e-07 1.4485986866318149e-08 -1.5264938811009296e-08 -2.3646781294031195e-08 -2.6400662024758326e-10 2.5897100303466934e-10 2.033182725545348e-10 4.1836533433834347e-07 -6.754405154877738e-07 -1.2027079005592186e-06 3.162799855368163e-07 -4.1684501651557334e-07 4.999456545962543e-07 0.0016638947333931459 -0.014975053985731755 -0.21797020778613543 -0.014975051404106399 0.17470895372881387 0.1880201035643724 0.0016638948172635602 0.08652252284001087 -0.1164726298986978 0.001663894672554391</row>
        <row>5.056804222304487e-08 -8.874101193602019e-08 2.911407928575917e-08 3.79466454206217e-08 -0.02171496538858001 0.0014431897972146269 0.00446381825923739 3.806408381294333e-07 -1.1583917705839075e-06 -1.8855640399313943e-06 -1.1091214351199572e-07 3.7421725035840566e-06 -3.5028003140963815e-07 0.007002486243694893 -0.015329859284591296 -0.29061510369434174 -0.02294761901391263 0.18802010356437243 0.2649061708845601 0.0013090887632980761 0.12119883713038654 -0.15260117181692487 0.0005664715655841632</row>
        <row>3.4827683476683336e-08 6.083590019413478e-09 -6.47439533929042e-08 4.402196246692794e-09 0.0014431892074031217 -0.020909463822781114 0.0005705632104355559 -1.5269894717469758e-08 -8.670109079935971e-07 2.698037261244634e-07 -4.298533376311633e-08 -4.517020644389924e-07 -8.060737486933304e-08 -0.00035480590977316466 0.003476665384087474 -0.001804166730295161 -0.0003548058601781855 0.0016638948172635602 0.0013090887632980764 0.006804455489349076 -0.00014027232293541183 0.0034766655919157403 -0.00014027211427229753</row>
        <row>-9.622642679849202e-09 9.580249340130921e-09 6.334662031888194e-09 -9.213944904872264e-08 0.00446381745945892 0.0005705634600759052 -0.02433284272702272 5.947298401150445e-07 3.6757626990987054e-09 -1.9086646066468e-06 -2.411290502191168e-07 -1.8808756883658385e-07 -1.3460596037932454e-07 0.0005664719526175771 -0.00014027087885951095 -0.14460027825057703 -0.016072475632037446 0.08652252284001087 0.12119883713038654 -0.0001402723229354118 0.09250472260123872 -0.08666279826839117 0.005982192687243409</row>
        <row>2.0506388096292895e-07 3.354212121949286e-08 -1.0948807873490622e-07 -2.0141975901871658e-08 0.0014431896405988566 -0.020909464407283147 0.0005705628076587584 -6.688107078456856e-07 -2.3337847074857855e-07 2.163951020610254e-06 -1.716837474513216e-07 -3.6027852474866865e-06 -5.202212066465042e-07 -0.002018700736514483 0.006804454064029811 0.18205619905010115 0.014620246154112945 -0.1164726298986978 -0.15260117181692484 0.0034766655919157403 -0.08666279826839117 0.12161319492164917 -0.001804166799620725</row>
        <row>4.463231830286903e-08 1.2146821710106887e-08 4.254310787295708e-09 -7.140493006077238e-08 0.0044638176954403305 0.0005705632098481945 -0.024332842755071884 2.1039797796202477e-08 1.9633155040538374e-07 -8.935670665692848e-07 -3.4241776156091236e-08 -5.45069998344595e-07 -6.840048511244703e-08 -0.001097422903795656 -0.00014027209880203634 0.0026544035944824967 -0.0010974228375049543 0.001663894672554391 0.0005664715655841629 -0.00014027211427229753 0.005982192687243408 -0.001804166799620725 0.007646088072401288</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="17.66921971276842" rms-held-out="18.89931128776357" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="17.402925734686544" rms-held-out="21.545464220548755" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.4961237292921865" rms-held-out="4.507307370558221" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="1.811448627129236" rms="4.355148806726171" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.700015261003057" rms="4.754957556659907" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.05545496447692422" rms="4.720611745641144" flagged="false"/>
        <position-residual position="S04" samples="200" mean="-0.2281116976944786" rms="4.755211346157507" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.40481573528275483" rms="4.230206942873188" flagged="false"/>
        <position-residual position="S06" samples="200" mean="-0.12062396705345813" rms="4.244352146255977" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.4858093988758103" rms="4.777215273779911" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.09624907291467921" rms="4.1498028729129945" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.03352063807485184" rms="4.326071963476444" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.2660568327321906" rms="4.267398064188939" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.9945866620915158" rms="4.307470560364903" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.537050496044051" rms="4.789156839705831" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.9833223278118133" rms="4.563036028826998" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.3452075306357756" rms="4.350280823028286" flagged="false"/>
        <position-residual position="S15" samples="200" mean="-0.2722563024608289" rms="4.197204247380585" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.374213867701779" rms="4.22308074973476" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.15043763832117918" rms="4.565329285278735" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.04746586963894117" rms="4.104126339281063" flagged="false"/>
        <position-residual position="S19" samples="200" mean="0.016503662534802288" rms="4.511958817506768" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.38559282919233695" rms="4.518426919838865" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.28023926699212964" rms="4.464261870316779" flagged="false"/>
        <position-residual position="S22" samples="200" mean="1.2437302661534915" rms="4.505248603012517" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.8858267581622439" rms="4.362876235406665" flagged="false"/>
        <position-residual position="S24" samples="200" mean="0.7668572253290264" rms="4.239981722135053" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.20935885044735247" rms="4.543804390440154" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="0.014913042351601735" rms="4.560353870457838" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.29848521545588724" rms="4.381905744536956" flagged="false"/>
        <position-residual position="D004" samples="360" mean="-0.2972737171760542" rms="4.605308932972184" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.6153681954665515" rms="4.5924588578487935" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.5383091821198462" rms="4.569362922198652" flagged="false"/>
        <position-residual position="D007" samples="60" mean="0.2558711669300209" rms="4.33166406296218" flagged="false"/>
        <position-residual position="D008" samples="60" mean="0.030182047311043902" rms="4.168531581856691" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="-0.2529478777891545" rms="4.481696626763692" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.015448834827171964" rms="4.43961538259611" flagged="false"/>
        <position-residual position="D011" samples="360" mean="0.26263717840220124" rms="4.37034409226907" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.42469471374603884" rms="4.8738426725141775" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.7509265571757311" rms="4.89686164454904" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-0.4944453353492051" rms="3.9627015328264488" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.8824586145660618" rms="4.043527067687687" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.4901585248241247" rms="4.840136233323632" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.8226260500476936" rms="4.565949072119045" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.20948711269766207" rms="4.445729271404813" flagged="false"/>
        <position-residual position="D019" samples="360" mean="-0.10312518768493462" rms="4.377635063959584" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.32215042067453936" rms="4.504136724356529" flagged="false"/>
        <position-residual position="D021" samples="120" mean="-0.708302596313132" rms="4.901370904436988" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.2992969386412625" rms="3.881701164177742" flagged="false"/>
        <position-residual position="D023" samples="60" mean="-0.8331340698292422" rms="4.9420267706232135" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-0.6688771709388561" rms="4.841740228135477" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.14674388123572868" rms="4.4437717349214" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="-0.14797027857701117" rms="4.377873455522209" flagged="false"/>
        <position-residual position="D027" samples="360" mean="-0.01009604395503061" rms="4.429079512106201" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-1.0633179402008537" rms="4.391029837980663" flagged="false"/>
        <position-residual position="D029" samples="120" mean="0.7891219964987926" rms="4.498882815122761" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.2685522594952232" rms="5.028721906172097" flagged="false"/>
        <position-residual position="D031" samples="60" mean="0.4375439017766496" rms="4.060435785668391" flagged="false"/>
        <position-residual position="D032" samples="60" mean="1.1398042274736326" rms="4.805111003134394" flagged="false"/>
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
        <position-residual position="D049" samples="1440" mean="-0.28395648899895354" rms="4.488384174123918" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="-0.11233372890648852" rms="4.554223728479037" flagged="false"/>
        <position-residual position="D051" samples="360" mean="0.29828772537273274" rms="4.491004652617771" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.04719489916862507" rms="4.459802998672062" flagged="false"/>
        <position-residual position="D053" samples="120" mean="0.685756471200996" rms="4.174038293165007" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.7375505574844254" rms="4.815493419095799" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.6169161976137332" rms="4.63535016408944" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.251912884981806" rms="5.371145821388093" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.4946046177801442" rms="4.545517563193182" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.06737332326285106" rms="4.568320732565044" flagged="false"/>
        <position-residual position="D059" samples="360" mean="-0.01597054732972225" rms="4.389204602662459" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.2644382635627096" rms="4.507718018849691" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.523022309903169" rms="4.51440237318862" flagged="false"/>
        <position-residual position="D062" samples="120" mean="0.14647768645205872" rms="4.579157386217199" flagged="false"/>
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
        <physical-parameter name="mu" value="-7.356965142023274e-06" sigma="4.089337776208029e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998387067297351e-06" sigma="7.858805395634404e-12" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="1.5703013541677993" sigma="1.4575044313440221e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5705567279618013" sigma="1.485406195095318e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-3.569699356942831e-07" sigma="6.621878319275229e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.825200848084228e-07" sigma="6.46711098244473e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="4.7410569302057247e-07" sigma="6.422547967384893e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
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
        <coefficients>1.0000317203574758 -0.09938871683713356 0.019292497803164454 0.1362939632762996 -107.37660572154951 -74.94464556236763 200050.59590558588 0.03245997259394985 0.2032738002591305 0.42612380403433664 0.07186212967416569 0.08191212588085127 -11.673870966282005 -0.22236989826481318 -0.01573975665520007 0.05619319191209332 0.5074561845634776 -0.28450973343191666 -0.21564069124747756 -0.11692039088423686 -0.5052760187721453 0.26689066873261125 27.414296883071135</coefficients>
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
        <coefficients>1.47186783315707 0.015354168846246638 -0.1495129993607624 0.07133935241885594 47.935229420377745 -99.02646313987796 200064.50787692983 -0.05514510791518724 0.13485921934071804 0.09508109069608875 -0.1479623242752932 -0.03819019482708099 -8.550759230714252 -0.2285617454605455 -0.3380729177144051 0.11000499272471799 0.4100771077716652 -0.24273517961966481 -0.17786559756742762 -0.09077581013069373 -0.7121785726127202 0.44978733385142317 41.13406718455923</coefficients>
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
          <canonical-parameter name="mu" value="5.315074494432622e-06" sigma-noise="5.812949309422499e-07" sigma-stand="1.7638258006852383e-10" sigma-total="5.812949577021718e-07" unit="rad/s">
            <stand-contributions>4.154256332557281e-28 2.595023813535191e-28 5.315074494432618e-11 1.032907943022522e-27 7.033584316001257e-11 1.197831545384978e-10 9.467010036113566e-11 5.3150744944326165e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.999482181712049e-06" sigma-noise="4.356697491159983e-12" sigma-stand="5.343163570533088e-11" sigma-total="5.360895920624341e-11" unit="rad/s per reading unit">
            <stand-contributions>9.032370580813653e-35 1.4780936214176938e-33 4.9994821817120446e-11 9.55827760793475e-34 0.0 1.8178628779357904e-11 1.0919643400799762e-14 4.9994821817120445e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="3.905741699720086e-07" sigma-noise="1.0257554934500018e-07" sigma-stand="7.723205291479407e-11" sigma-total="1.0257557842010234e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>7.958298082465493e-13 8.421833149199675e-12 6.531871753449647e-11 2.0267882561053652e-11 1.0748667052750277e-11 3.046236077100046e-11 1.1390910373623284e-11 6.5318717534496456e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-5.580172214488181e-07" sigma-noise="1.0257554933501671e-07" sigma-stand="4.8675162337508036e-11" sigma-total="1.0257556088392535e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>1.1370100034411172e-12 6.112159784634116e-28 5.58017221448816e-12 1.8499298032970505e-27 1.3165694459175476e-11 3.618677711290762e-11 2.9218326154323727e-11 5.58017221448816e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="2.9180891115494566e-07" sigma-noise="1.0257554936409311e-07" sigma-stand="5.162388283829966e-11" sigma-total="1.025755623546407e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>5.94586758836915e-13 1.473703104192143e-27 2.9180891115494673e-12 3.9759116066104826e-27 1.3163057868291927e-11 3.763674764748036e-11 3.265395050313228e-11 2.918089111549467e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00042498665286494486" sigma-noise="1.2327461329392601e-06" sigma-stand="1.028744094169956e-05" sigma-total="1.0361037793446805e-05" unit="rad">
            <stand-contributions>9.398942821139886e-29 8.474871930646284e-33 6.136084225097808e-22 1.2115325002958437e-31 0.0 7.276433980118597e-06 7.272203906790001e-06 6.13879473052902e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7851074997769949" sigma-noise="8.714297466838966e-07" sigma-stand="3.638217359505714e-06" sigma-total="3.7411248787516154e-06" unit="rad">
            <stand-contributions>8.698293442682537e-29 3.895566250862872e-28 1.6622621075886991e-21 8.049514994790266e-29 0.0 3.63821670312895e-06 2.1854249571588607e-09 1.662262107588699e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>1.031666666666667 -0.12336622256160977 0.03347548647620672 0.11793106786767467 -108.3049387740348 -75.40960147372867 200170.85101132642</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-5.153929441956819e-06" sigma-noise="6.063327997914532e-07" sigma-stand="1.8089569434729416e-10" sigma-total="6.063328267760164e-07" unit="rad/s">
            <stand-contributions>2.6520482923342332e-28 2.5961853906591164e-27 5.1539294419568156e-11 1.0913293827289798e-26 7.033584316001257e-11 1.0682761891908878e-10 1.1696631728184884e-10 5.153929441956815e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.995731284610809e-06" sigma-noise="4.729192736605514e-12" sigma-stand="5.0206489473969027e-11" sigma-total="5.042873039488229e-11" unit="rad/s per reading unit">
            <stand-contributions>3.9692785863143685e-34 3.10596921217479e-36 4.9957312846108056e-11 6.186569763218423e-33 0.0 2.7799085347612826e-14 1.9355584834058702e-14 4.995731284610806e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.894222546880216e-07" sigma-noise="1.0699374223515878e-07" sigma-stand="6.395977746040316e-11" sigma-total="1.0699376135241125e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>1.2010005678517729e-12 8.421833149199674e-12 5.551875328789618e-11 2.0267882561053652e-11 1.4173102360445165e-14 1.6163745490990455e-11 1.527331783980295e-11 5.551875328789618e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="5.539772538277272e-07" sigma-noise="1.0699374223474313e-07" sigma-stand="5.3189161309991395e-11" sigma-total="1.0699375545554767e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>1.1287782080373264e-12 2.137803244403536e-28 5.5397725382772616e-12 7.500200213365972e-28 1.5200910166310887e-11 3.503498510462635e-11 3.658276805926654e-11 5.53977253827726e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="3.1715803983118115e-07" sigma-noise="1.0699374223388336e-07" sigma-stand="5.298455557041518e-11" sigma-total="1.0699375535316911e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>6.462378759987865e-13 4.947122154167919e-28 3.1715803983117986e-12 4.603588574963881e-28 1.5200907067874628e-11 3.503574565940309e-11 3.658162031075592e-11 3.171580398311798e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5704196006256002" sigma-noise="9.466468789876288e-07" sigma-stand="7.272205251508656e-06" sigma-total="7.33356049498244e-06" unit="rad">
            <stand-contributions>3.0043641062601226e-29 1.449215527241594e-31 3.674267388682338e-27 3.6880279921144354e-31 0.0 3.934772633528778e-09 7.272204187014718e-06 2.673762757326938e-26</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5713373891922071" sigma-noise="9.46646740422897e-07" sigma-stand="7.272202574133436e-06" sigma-total="7.333557822120602e-06" unit="rad">
            <stand-contributions>1.0555014151392878e-28 2.728231215701713e-31 6.1300989688944215e-22 9.17243638201723e-31 0.0 7.272202574133134e-06 2.096305737233555e-12 6.13009896889442e-23</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.5639583333333337 -0.02258178180243864 -0.12436093430439285 -0.12275026613279962 141292.201980034 141401.85177807717 -39.11232726483328</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="2.8212742282644218e-06" sigma-noise="5.990303444736217e-07" sigma-stand="1.7096743626489888e-10" sigma-total="5.990303688712703e-07" unit="rad/s">
            <stand-contributions>8.151028851147624e-28 1.1102780640463376e-27 2.82127422826442e-11 3.831679151685125e-27 7.033584316001257e-11 1.1796295115746166e-10 9.779344133839816e-11 2.82127422826442e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.002628849526862e-06" sigma-noise="4.622633736533056e-12" sigma-stand="5.34652637288273e-11" sigma-total="5.366472927589582e-11" unit="rad/s per reading unit">
            <stand-contributions>5.811080023841623e-34 3.6110855512420225e-33 5.0026288495268585e-11 3.261479724143477e-33 0.0 1.8190067038362366e-11 7.121444991803684e-15 5.002628849526858e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="5.198135495213655e-07" sigma-noise="1.0570514793643625e-07" sigma-stand="7.828386159373608e-11" sigma-total="1.0570517692443856e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>1.0591666045637227e-12 8.421833149199672e-12 6.661111132999002e-11 2.0267882561053646e-11 1.074866507671857e-11 3.02979278005178e-11 1.1428824565546357e-11 6.661111132999002e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.7998340453408425e-07" sigma-noise="1.0570514796261541e-07" sigma-stand="5.318866511711125e-11" sigma-total="1.0570516134433793e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>3.667322862855647e-13 1.7531573513754986e-27 1.7998340453408633e-12 3.371197140034763e-27 1.3165235608109313e-11 3.8657316329587886e-11 3.4028168821299733e-11 1.799834045340863e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.886917370682177e-07" sigma-noise="1.0570514792959352e-07" sigma-stand="5.032868059953406e-11" sigma-total="1.0570515991092082e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>1.4032710178741778e-12 1.7746790530766902e-27 6.8869173706821326e-12 2.5414735255975478e-27 1.316351840879733e-11 3.715748240909868e-11 3.048190083114531e-11 6.886917370682132e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.141869257649609" sigma-noise="1.306284592254707e-06" sigma-stand="1.0280463904905528e-05" sigma-total="1.0363122962506402e-05" unit="rad">
            <stand-contributions>1.4115603564175117e-28 7.628230384503353e-32 6.123227770915351e-22 1.7365350025381605e-31 0.0 7.2665657240732995e-06 7.272204664184617e-06 6.125938276346564e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7857860569463284" sigma-noise="9.240409144024855e-07" sigma-stand="3.633282186595147e-06" sigma-total="3.7489453262110125e-06" unit="rad">
            <stand-contributions>1.884051001104892e-29 4.20016070397649e-28 1.7647024895713406e-21 1.5070893073922338e-28 0.0 3.633281908151872e-06 1.4224366073513672e-09 1.7647024895713405e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>1.7572916666666665 -0.0034044505113064965 -0.17966337490891515 0.10915298433437244 47.00641244219129 -99.36043097227027 200244.8978485999</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-8.775711245571919e-06" sigma-noise="5.812174066310042e-07" sigma-stand="1.9519841713116825e-10" sigma-total="5.812174394091183e-07" unit="rad/s">
            <stand-contributions>1.6775438159627184e-29 3.3682698462618884e-27 8.775711245571916e-11 7.00052875412182e-27 7.033584316001257e-11 1.0648302888513095e-10 1.1848346670527765e-10 8.775711245571915e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.993884289122136e-06" sigma-noise="4.355650510684083e-12" sigma-stand="5.018792389042769e-11" sigma-total="5.0376575864210786e-11" unit="rad/s per reading unit">
            <stand-contributions>2.207182562622315e-34 1.3553015128237763e-33 4.993884289122135e-11 6.75922417412245e-33 0.0 1.205633084632255e-14 2.5484682041230442e-14 4.993884289122134e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.455384951462344e-07" sigma-noise="1.0256186932634884e-07" sigma-stand="6.458811922265199e-11" sigma-total="1.0256188966346223e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>1.1115834823753295e-12 8.421833149199675e-12 5.595759088331406e-11 2.0267882561053652e-11 1.18003323199158e-14 1.5201642883200206e-11 1.71761639181863e-11 5.595759088331406e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-6.221252923327146e-07" sigma-noise="1.0256186932479493e-07" sigma-stand="5.358285081679047e-11" sigma-total="1.0256188332181802e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>1.2676359323453365e-12 1.9782298237772496e-28 6.221252923327147e-12 8.239744634915964e-30 1.5200908745374e-11 3.524173041678128e-11 3.684259469049118e-11 6.221252923327146e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="6.463500559138833e-07" sigma-noise="1.0256186932491766e-07" sigma-stand="5.361527559764677e-11" sigma-total="1.0256188333888601e-07" unit="rad/s/(m/s^2)">
            <stand-contributions>1.316996055051353e-12 6.342279797769087e-28 6.463500559138821e-12 8.669923817921623e-28 1.5200910515959706e-11 3.5243497669305705e-11 3.684422454672181e-11 6.463500559138819e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.570300132265671" sigma-noise="8.721969470099317e-07" sigma-stand="7.272203629029646e-06" sigma-total="7.324320660405673e-06" unit="rad">
            <stand-contributions>6.985630559919535e-29 1.7918725062034304e-32 3.45181092291158e-26 3.9077982989489787e-32 0.0 1.7071109553408753e-09 7.272203428662054e-06 3.4518109229115796e-27</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5705615822081578" sigma-noise="8.721969229787164e-07" sigma-stand="7.272203923168079e-06" sigma-total="7.324320949589438e-06" unit="rad">
            <stand-contributions>8.51815914909055e-31 2.910874274028108e-31 6.128534607375677e-22 1.6340650331319202e-31 0.0 7.2722039231679806e-06 1.1979435079945345e-12 6.128534607375677e-23</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.0541883461395108"/>
      <normalised-error channel="G1" parameter="beta" value="0.9995895132937098"/>
      <normalised-error channel="G1" parameter="tau" value="0.009562100746342452"/>
      <normalised-error channel="G1" parameter="rho" value="0.009562099111619121"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.009562099248719282"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.9658564810801403"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.34874785544724246"/>
      <normalised-error channel="G2" parameter="mu" value="0.05652237759461313"/>
      <normalised-error channel="G2" parameter="beta" value="0.940997142960341"/>
      <normalised-error channel="G2" parameter="tau" value="0.009973963988697116"/>
      <normalised-error channel="G2" parameter="rho" value="0.009973963438991186"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.009973963429447452"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.6836348901219205"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.6836346409576012"/>
      <normalised-error channel="G3" parameter="mu" value="0.055841642089567975"/>
      <normalised-error channel="G3" parameter="beta" value="1.0"/>
      <normalised-error channel="G3" parameter="tau" value="0.009853842081414472"/>
      <normalised-error channel="G3" parameter="rho" value="0.009853840629036683"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.009853840495413466"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.966050860648144"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.34947687796546767"/>
      <normalised-error channel="G4" parameter="mu" value="0.05418111988020738"/>
      <normalised-error channel="G4" parameter="beta" value="0.9403716117308503"/>
      <normalised-error channel="G4" parameter="tau" value="0.0095608246797377"/>
      <normalised-error channel="G4" parameter="rho" value="0.009560824088569297"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.009560824090160376"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.6827735522629154"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.682773579220641"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.00013978102521251977" sigma-channel="0.15163885069092584" sigma-noise="0.2990159518136188" total="0.3352683999672565">
        <stand>7.647191166487661e-07 1.1693936518358548e-05 0.0 2.811679739267541e-05 8.435320757945492e-05 6.618096787849463e-05 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 7.796018910661658e-05 0.08988948016567556 0.06585280277135173 0.06224609706976078 8.712059842313943e-05 8.141422787622091e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00016699263742084877" sigma-channel="0.15072583979808998" sigma-noise="0.34422809656423803" total="0.3757809057597509">
        <stand>1.987774336742672e-06 1.1248395884821644e-05 0.0 5.8485313686084405e-05 4.472841988970333e-08 0.00015599848517775034 4.472841988970333e-08 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00010708937545952087 6.981310169043093e-05 0.08981395505488028 0.0891957043151228 4.5184738582903775e-08 9.212741166858748e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00014204092432584483" sigma-channel="0.1513677982224805" sigma-noise="0.3302689828720116" total="0.36330404836948743">
        <stand>1.2210402561057791e-06 1.1681762448311986e-05 0.0 2.812998641841983e-05 8.442090945970157e-05 7.065828773914501e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 8.799523149203683e-05 0.08915808341649252 0.06273358505859015 0.065821244349578 9.102956306196564e-05 5.0068465969937354e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.00017559152995386292" sigma-channel="0.1507014268245402" sigma-noise="0.3000860077708409" total="0.3358013742365847">
        <stand>3.070833769249327e-07 1.1262017542877031e-05 0.0 5.8458481695228865e-05 5.9100916286585214e-08 0.0001651909712552531 5.9100916286585214e-08 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00010031547224856945 3.115655741883767e-05 0.08980050275683163 0.08918170805896886 5.97046278844162e-08 9.74508801257593e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="7.189213785459712e-05" sigma-channel="0.1516388432654208" sigma-noise="0.2990159518136188" total="0.335268375177795">
        <stand>7.647191166487661e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.5850583046888e-08 1.8222089392220368e-05 3.5850583046888e-08 0.0</stand>
        <channel-parameters>0.08187205790184236 1.8967978240978077e-05 0.08988948016567556 0.06585280277135173 0.06224609706976078 3.7026739569107465e-08 0.00013298229445635244</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.000229846430722182" sigma-channel="0.15072585140884404" sigma-noise="0.34422809656423803" total="0.37578094360483616">
        <stand>1.987774336742672e-06 1.3093546323842984e-08 0.0 5.40778878022554e-10 0.00011939408060042542 0.00015593440073421205 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.08182807441522186 2.0685855668587786e-05 6.981310169043093e-05 0.08981395505488028 0.0891957043151228 0.00012061213728496294 9.208955164904874e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="2.7381613959393966e-05" sigma-channel="0.1513678114262745" sigma-noise="0.3302689828720116" total="0.3633040271357394">
        <stand>1.2210402561057791e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.3440658904515285e-08 1.3697236804905525e-05 2.3440658904515285e-08 0.0</stand>
        <channel-parameters>0.0818235238901119 0.0001489271006530407 0.08915808341649252 0.06273358505859015 0.065821244349578 2.5275644998602737e-08 1.8824719940389688e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.00023624449996463212" sigma-channel="0.1507014423608622" sigma-noise="0.3000860077708409" total="0.3358014184022295">
        <stand>3.070833769249327e-07 1.6098795074001229e-09 0.0 3.847629606663021e-08 0.00011940238353509269 0.0001652195799310689 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.08181315400749889 1.3889356346510378e-05 3.115655741883767e-05 0.08980050275683163 0.08918170805896886 0.00012062207027225351 9.746776663142605e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.0001602889664269554" sigma-channel="0.15163885068869545" sigma-noise="0.2990159518136188" total="0.3352684091436973">
        <stand>7.647191166487661e-07 1.168717605305595e-05 0.0 2.8151907454467935e-05 8.435320757945492e-05 0.00010262514666293538 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 7.791006637267906e-05 0.08988948016567556 0.06585280277135173 0.06224609706976078 8.712059842313943e-05 8.145804268571762e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.00016685914196904275" sigma-channel="0.15072581600732554" sigma-noise="0.34422809656423803" total="0.37578089615796834">
        <stand>1.987774336742672e-06 1.1266148388544821e-05 0.0 5.8442590723725524e-05 4.4728419889688706e-08 0.0001558703162906737 4.4728419889688706e-08 0.0</stand>
        <channel-parameters>0.08182807441522186 6.565294993196017e-05 6.981310169043093e-05 0.08981395505488028 0.0891957043151228 4.5184738582889005e-08 9.205171998576814e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00015746805026611578" sigma-channel="0.15136779823641303" sigma-noise="0.3302689828720116" total="0.36330405473437727">
        <stand>1.2210402561057791e-06 1.168618273238343e-05 0.0 2.8107029944280522e-05 8.442090945970157e-05 9.805276134895608e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 8.802905928890925e-05 0.08915808341649252 0.06273358505859015 0.065821244349578 9.102956306196564e-05 5.0051120250714015e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00017565119999441502" sigma-channel="0.15070141087435593" sigma-noise="0.3000860077708409" total="0.33580136710964514">
        <stand>3.070833769249327e-07 1.125409244287002e-05 0.0 5.847755414577272e-05 5.910091628657059e-08 0.0001652481886068847 5.910091628657059e-08 0.0</stand>
        <channel-parameters>0.08181315400749889 7.245124475277591e-05 3.115655741883767e-05 0.08980050275683163 0.08918170805896886 5.970462788440143e-08 9.748463642864549e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="2.986625466534412e-05" sigma-channel="0.15163884851331533" sigma-noise="0.2990159518136188" total="0.33526837117366404">
        <stand>7.647191166487661e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.585058304689833e-08 1.8222089392220388e-05 3.585058304689833e-08 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00013690227723831761 0.08988948016567556 0.06585280277135173 0.06224609706976078 3.702673956911814e-08 2.9889976105586066e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.00022984643446756056" sigma-channel="0.15072585141775674" sigma-noise="0.34422809656423803" total="0.3757809436084133">
        <stand>1.987774336742672e-06 4.658957399335336e-09 0.0 4.326374123689449e-08 0.00011939408060042542 0.00015593440073421205 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.08182807441522186 2.0750569858972906e-05 6.981310169043093e-05 0.08981395505488028 0.0891957043151228 0.00012061213728496294 9.208958000530688e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="7.090318126900613e-05" sigma-channel="0.15136776124869458" sigma-noise="0.3302689828720116" total="0.3633040121165964">
        <stand>1.2210402561057791e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904525624e-08 1.3697236804905545e-05 2.3440658904525624e-08 0.0</stand>
        <channel-parameters>0.0818235238901119 2.7097190127905388e-05 0.08915808341649252 0.06273358505859015 0.065821244349578 2.5275644998613887e-08 8.129486628026169e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.000236244497815181" sigma-channel="0.1507014423687571" sigma-noise="0.3000860077708409" total="0.3358014184057711">
        <stand>3.070833769249327e-07 9.534979514411194e-09 0.0 1.9403845522765147e-08 0.00011940238353509269 0.0001652195799310689 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.08181315400749889 1.397487114928315e-05 3.115655741883767e-05 0.08980050275683163 0.08918170805896886 0.00012062207027225351 9.746774992297876e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.00013978102521251974" sigma-channel="0.15163886568023563" sigma-noise="0.2990159518136188" total="0.33526840674678543">
        <stand>7.647191166487658e-07 1.1693936518358548e-05 0.0 2.8116797392675408e-05 8.435320757945492e-05 6.618096787849463e-05 8.435320757945491e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00010307140595732353 0.08988948016567556 0.06585280277135173 0.06224609706976077 8.712059842313942e-05 8.141422787622092e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.0001669926374208488" sigma-channel="0.15072582631563858" sigma-noise="0.34422809656423803" total="0.3757809003519356">
        <stand>1.987774336742672e-06 1.1248395884821644e-05 0.0 5.848531368608441e-05 4.472841988970333e-08 0.00015599848517775037 4.472841988970299e-08 0.0</stand>
        <channel-parameters>0.08182807441522186 8.60454931966492e-05 6.981310169044687e-05 0.08981395505488028 0.0891957043151228 4.518473858290344e-08 9.212741166858749e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.0001420409243258448" sigma-channel="0.1513678079483549" sigma-noise="0.3302689828720116" total="0.3633040524216972">
        <stand>1.221040256105779e-06 1.168176244831199e-05 0.0 2.8129986418419827e-05 8.442090945970157e-05 7.065828773914498e-05 8.442090945970154e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00010338050706619231 0.08915808341649252 0.06273358505859014 0.06582124434957802 9.102956306196561e-05 5.006846596993737e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.00017559152995386292" sigma-channel="0.15070140938907106" sigma-noise="0.3000860077708409" total="0.33580136641187">
        <stand>3.0708337692493254e-07 1.126201754287703e-05 0.0 5.845848169522887e-05 5.9100916286585214e-08 0.00016519097125525313 5.910091628658782e-08 0.0</stand>
        <channel-parameters>0.08181315400749889 6.934042197121113e-05 3.1156557418821744e-05 0.08980050275683163 0.08918170805896886 5.970462788441884e-08 9.745088012575931e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="2.9866254665344116e-05" sigma-channel="0.15163887326336525" sigma-noise="0.2990159518136188" total="0.33526838236788825">
        <stand>7.647191166487658e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.5850583046888e-08 1.822208939222038e-05 3.5850583046894004e-08 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00016201349408902455 0.08988948016567556 0.06585280277135173 0.06224609706976077 3.7026739569113666e-08 2.9889976105586066e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.00022984643446756056" sigma-channel="0.15072584998966687" sigma-noise="0.34422809656423803" total="0.375780943035606">
        <stand>1.987774336742672e-06 4.658957399334603e-09 0.0 4.326374123691368e-08 0.00011939408060042542 0.00015593440073421205 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.08182807441522186 2.9331240389875496e-07 6.981310169044687e-05 0.08981395505488028 0.0891957043151228 0.00012061213728496294 9.208958000530688e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="7.090318126900613e-05" sigma-channel="0.15136776478479155" sigma-noise="0.3302689828720116" total="0.36330401358988346">
        <stand>1.221040256105779e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904494618e-08 1.369723680490554e-05 2.3440658904521505e-08 0.0</stand>
        <channel-parameters>0.0818235238901119 4.2482465702060856e-05 0.08915808341649252 0.06273358505859014 0.06582124434957802 2.5275644998609443e-08 8.129486628026169e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.000236244497815181" sigma-channel="0.15070144267966673" sigma-noise="0.3000860077708409" total="0.33580141854530154">
        <stand>3.0708337692493254e-07 9.534979514411927e-09 0.0 1.9403845522784347e-08 0.00011940238353509269 0.0001652195799310689 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.08181315400749889 1.7000179128075142e-05 3.1156557418821744e-05 0.08980050275683163 0.08918170805896886 0.00012062207027225351 9.746774992297876e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00016028896642695544" sigma-channel="0.15163886566970497" sigma-noise="0.2990159518136188" total="0.3352684159194719">
        <stand>7.647191166487658e-07 1.1687176053055946e-05 0.0 2.8151907454467928e-05 8.435320757945492e-05 0.0001026251466629354 8.435320757945495e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00010302128322338603 0.08988948016567556 0.06585280277135173 0.06224609706976077 8.712059842313946e-05 8.14580426857176e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.00016685914196904275" sigma-channel="0.15072582664263293" sigma-noise="0.34422809656423803" total="0.3757809004237931">
        <stand>1.987774336742672e-06 1.1266148388544825e-05 0.0 5.8442590723725524e-05 4.4728419889717955e-08 0.0001558703162906737 4.4728419889718306e-08 0.0</stand>
        <channel-parameters>0.08182807441522186 8.669683219483184e-05 6.981310169044687e-05 0.08981395505488028 0.0891957043151228 4.51847385829189e-08 9.205171998576812e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.0001574680502661158" sigma-channel="0.15136780796572571" sigma-noise="0.3302689828720116" total="0.3633040587880196">
        <stand>1.221040256105779e-06 1.168618273238343e-05 0.0 2.810702994428054e-05 8.442090945970157e-05 9.805276134895609e-05 8.442090945970158e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00010341433486306467 0.08915808341649252 0.06273358505859014 0.06582124434957802 9.102956306196565e-05 5.0051120250714015e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00017565119999441497" sigma-channel="0.15070142894922092" sigma-noise="0.3000860077708409" total="0.33580137522130893">
        <stand>3.0708337692493254e-07 1.1254092442870022e-05 0.0 5.8477554145772715e-05 5.910091628659983e-08 0.00016524818860688467 5.910091628659723e-08 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00010342629503013423 3.1156557418821744e-05 0.08980050275683163 0.08918170805896886 5.970462788442835e-08 9.748463642864548e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="7.189213785459713e-05" sigma-channel="0.15163884848569015" sigma-noise="0.2990159518136188" total="0.3352683775388755">
        <stand>7.647191166487658e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.585058304687768e-08 1.8222089392220405e-05 3.585058304685101e-08 0.0</stand>
        <channel-parameters>0.08187205790184236 4.407919509168503e-05 0.08988948016567556 0.06585280277135173 0.06224609706976077 3.702673956906926e-08 0.00013298229445635244</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.000229846430722182" sigma-channel="0.15072584998978938" sigma-noise="0.34422809656423803" total="0.37578094303565285">
        <stand>1.987774336742672e-06 1.3093546323847765e-08 0.0 5.407788780320013e-10 0.00011939408060042542 0.00015593440073421205 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.08182807441522186 3.580265942839098e-07 6.981310169044687e-05 0.08981395505488028 0.0891957043151228 0.00012061213728496294 9.208955164904874e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="2.7381613959393983e-05" sigma-channel="0.15136782734536383" sigma-noise="0.3302689828720116" total="0.36330403376830506">
        <stand>1.221040256105779e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.344065890448428e-08 1.3697236804905559e-05 2.3440658904478048e-08 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00016431237622719616 0.08915808341649252 0.06273358505859014 0.06582124434957802 2.5275644998562585e-08 1.8824719940389688e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.00023624449996463212" sigma-channel="0.15070144268934849" sigma-noise="0.3000860077708409" total="0.33580141854964807">
        <stand>3.0708337692493254e-07 1.6098795074049058e-09 0.0 3.8476296066639664e-08 0.00011940238353509269 0.0001652195799310689 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.08181315400749889 1.7085693930847954e-05 3.1156557418821744e-05 0.08980050275683163 0.08918170805896886 0.00012062207027225351 9.746776663142605e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.410815060093579e-05" sigma-channel="0.15163759210871838" sigma-noise="0.2990159518136188" total="0.3352678059510433">
        <stand>1.3199290702647449e-06 1.9641736192799624e-05 0.0 1.3212087875223348e-05 3.5850583046888e-08 4.5094865061672874e-05 1.822208939222038e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 0.0001647675675169326 0.0898363901120841 0.0658521150619125 0.0623202949925126 1.8819904754360956e-05 2.754007238876041e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.00019689600342582476" sigma-channel="0.150725872356457" sigma-noise="0.34422809656423803" total="0.3757809332974327">
        <stand>3.858499560632885e-07 1.5296474410763365e-10 0.0 4.628983843075477e-08 0.00011939408060042542 1.404995826835618e-05 0.00015593440073421205 0.0</stand>
        <channel-parameters>0.08182807441522186 8.528333882200405e-06 4.872679785921051e-05 0.08981397974979216 0.08919569296896242 0.00015752524123659273 7.050650654139628e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.00022834271954892744" sigma-channel="0.15136722294690297" sigma-noise="0.3302689828720116" total="0.36330385267757365">
        <stand>1.5666647104123255e-06 3.7394261499758883e-06 0.0 6.94468514373829e-05 2.3440658904515285e-08 0.0002170563977509856 1.3697236804905523e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 2.899383152704063e-05 0.08922719084953029 0.06266036792119706 0.06579609644651783 1.476948648725481e-05 8.037141260987488e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.00020388295783181485" sigma-channel="0.15070147444538623" sigma-noise="0.3000860077708409" total="0.3358014115933926">
        <stand>2.9902599872152486e-06 1.0883407287583089e-08 0.0 5.691434577570013e-09 0.00011940238353509269 2.209050057655089e-06 0.0001652195799310689 0.0</stand>
        <channel-parameters>0.08181315400749889 3.084608502441717e-05 6.436442929569537e-05 0.08980048368410176 0.08918171027064939 0.00016690728602532774 7.044401425102047e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00017082726208049267" sigma-channel="0.15163757182657678" sigma-noise="0.2990159518136188" total="0.33526783593183834">
        <stand>1.3199290702647449e-06 1.1687031903284808e-05 0.0 2.810018082892204e-05 8.440305727071502e-05 0.00012944807264112778 6.613111818723454e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00010579063193507118 0.0898363901120841 0.0658521150619125 0.0623202949925126 6.830069366877847e-05 7.907770435182513e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.0001674621133524708" sigma-channel="0.1507258757022445" sigma-noise="0.34422809656423803" total="0.37578092036984295">
        <stand>3.858499560632885e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353832595e-08 1.4094686688245877e-05 0.00015588967231432234 0.0</stand>
        <channel-parameters>0.08182807441522186 7.788918829695236e-05 4.872679785921051e-05 0.08981397974979216 0.08919569296896242 0.00015748005649800982 3.472751383879318e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00018779153801253362" sigma-channel="0.15136726974070014" sigma-noise="0.3302689828720116" total="0.36330384894978573">
        <stand>1.5666647104123255e-06 1.1695239110924351e-05 0.0 2.8128824916164198e-05 8.435552454405053e-05 0.00013263548829128407 9.811814626460707e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 8.987852139043659e-05 0.08922719084953029 0.06266036792119706 0.06579609644651783 0.00010579904954922043 4.912079923308982e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00017559807117638934" sigma-channel="0.1507014649840441" sigma-noise="0.3000860077708409" total="0.3358013913652843">
        <stand>2.9902599872152486e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.860867581577954e-08 2.1499491413685112e-06 0.00016516047901478232 0.0</stand>
        <channel-parameters>0.08181315400749889 5.5516576121428425e-05 6.436442929569537e-05 0.08980048368410176 0.08918171027064939 0.00016684758139744332 1.6250329447320934e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.00022556954326338567" sigma-channel="0.1516375635173462" sigma-noise="0.2990159518136188" total="0.3352678645353599">
        <stand>1.3199290702647449e-06 3.7255671484673943e-06 0.0 6.944755959485998e-05 3.585058304689834e-08 0.00021380128022058275 1.822208939222037e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 4.676357361927225e-05 0.0898363901120841 0.0658521150619125 0.0623202949925126 1.8819904754360946e-05 0.00013057152150539318</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0001969024026658797" sigma-channel="0.15072587235415685" sigma-noise="0.34422809656423803" total="0.37578093329986306">
        <stand>3.858499560632885e-07 1.2237584299966524e-08 0.0 1.6470891837631246e-08 0.00011939408060042542 1.4139415108135572e-05 0.00015593440073421205 0.0</stand>
        <channel-parameters>0.08182807441522186 8.435614915375929e-06 4.872679785921051e-05 0.08981397974979216 0.08919569296896242 0.00015752524123659273 7.051274319653809e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.544416152516581e-05" sigma-channel="0.1513672749326027" sigma-noise="0.3302689828720116" total="0.36330380680897123">
        <stand>1.5666647104123255e-06 1.9646631787801367e-05 0.0 1.316624513091521e-05 2.3440658904504955e-08 4.8214578831582474e-05 1.3697236804905533e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00015072938345696014 0.08922719084953029 0.06266036792119706 0.06579609644651783 1.4769486487254822e-05 1.7852840137081426e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.0002038817138783778" sigma-channel="0.1507014744532778" sigma-noise="0.3000860077708409" total="0.33580141159617893">
        <stand>2.9902599872152486e-06 5.488572845058291e-09 0.0 3.370917628014143e-08 0.00011940238353509269 2.090848225081934e-06 0.0001652195799310689 0.0</stand>
        <channel-parameters>0.08181315400749889 3.088747973407131e-05 6.436442929569537e-05 0.08980048368410176 0.08918171027064939 0.00016690728602532774 7.044275860702896e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00018796844597722854" sigma-channel="0.15163759339403782" sigma-noise="0.2990159518136188" total="0.33526785485858407">
        <stand>1.3199290702647449e-06 1.1680271437982209e-05 0.0 2.813529089071458e-05 8.440305727071502e-05 0.0001294480726411278 0.00010257529697167532 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00010574050920113367 0.0898363901120841 0.0658521150619125 0.0623202949925126 0.00010594050317750039 7.903388954232844e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.00016755496383352166" sigma-channel="0.1507258855176238" sigma-noise="0.34422809656423803" total="0.3757809243481847">
        <stand>3.858499560632885e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353834059e-08 1.4094686688245877e-05 0.00015597912915410174 0.0</stand>
        <channel-parameters>0.08182807441522186 9.48531370945287e-05 4.872679785921051e-05 0.08981397974979216 0.08919569296896242 0.00015757042597517562 4.0964168980580644e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00017504718686044797" sigma-channel="0.15136725195077985" sigma-noise="0.3302689828720116" total="0.36330383517375864">
        <stand>1.5666647104123255e-06 1.169081882685291e-05 0.0 2.8151781390303507e-05 8.435552454405053e-05 0.00013263548829128404 7.072367265479605e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 8.984469359356419e-05 0.08922719084953029 0.06266036792119706 0.06579609644651783 7.626007657471082e-05 4.9103453513866456e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00017572131297328734" sigma-channel="0.15070150050249329" sigma-noise="0.3000860077708409" total="0.3358014073697786">
        <stand>2.9902599872152486e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815764922e-08 2.1499491413685112e-06 0.00016527868084735548 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00011725014087991695 6.436442929569537e-05 0.08980048368410176 0.08918171027064939 0.00016696699065321216 1.7505973438853285e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.00022556954326338565" sigma-channel="0.15163755785249886" sigma-noise="0.2990159518136188" total="0.3352678619732186">
        <stand>1.3199290702647455e-06 3.7255671484673943e-06 0.0 6.944755959485995e-05 3.5850583046877666e-08 0.00021380128022058272 1.8222089392220364e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 2.1652356768565322e-05 0.0898363901120841 0.0658521150619125 0.0623202949925126 1.8819904754360943e-05 0.00013057152150539316</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0001969024026658797" sigma-channel="0.1507258726454433" sigma-noise="0.34422809656423803" total="0.37578093341669816">
        <stand>3.858499560632883e-07 1.223758429996717e-08 0.0 1.6470891837619216e-08 0.00011939408060042542 1.4139415108135587e-05 0.00015593440073421205 0.0</stand>
        <channel-parameters>0.08182807441522186 1.260826734749574e-05 4.872679785922643e-05 0.08981397974979216 0.08919569296896242 0.00015752524123659273 7.051274319653806e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.5444161525165855e-05" sigma-channel="0.1513672910349361" sigma-noise="0.3302689828720116" total="0.3633038135178644">
        <stand>1.5666647104123251e-06 1.9646631787801367e-05 0.0 1.3166245130915218e-05 2.344065890450495e-08 4.821457883158253e-05 1.3697236804905538e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.0001661146590311156 0.08922719084953029 0.06266036792119706 0.06579609644651783 1.4769486487254825e-05 1.7852840137081436e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.0002038817138783778" sigma-channel="0.15070147128798447" sigma-noise="0.3000860077708409" total="0.33580141017565374">
        <stand>2.9902599872152486e-06 5.488572845058937e-09 0.0 3.370917628015346e-08 0.00011940238353509269 2.0908482250819164e-06 0.0001652195799310689 0.0</stand>
        <channel-parameters>0.08181315400749889 8.757054328698333e-08 6.43644292957113e-05 0.08980048368410176 0.08918171027064939 0.00016690728602532774 7.044275860702892e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00017082726208049267" sigma-channel="0.1516375563868346" sigma-noise="0.2990159518136188" total="0.3352678289486307">
        <stand>1.3199290702647455e-06 1.1687031903284812e-05 0.0 2.8100180828922063e-05 8.440305727071501e-05 0.00012944807264112778 6.613111818723458e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 8.067941508436422e-05 0.0898363901120841 0.0658521150619125 0.0623202949925126 6.830069366877851e-05 7.907770435182513e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.0001674621133524708" sigma-channel="0.15072588804593343" sigma-noise="0.34422809656423803" total="0.3757809253209016">
        <stand>3.858499560632883e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353831135e-08 1.4094686688245877e-05 0.00015588967231432234 0.0</stand>
        <channel-parameters>0.08182807441522186 9.893307055982404e-05 4.872679785922643e-05 0.08981397974979216 0.08919569296896242 0.00015748005649800982 3.47275138387948e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00018779153801253367" sigma-channel="0.15136727965802987" sigma-noise="0.3302689828720116" total="0.3633038530817518">
        <stand>1.5666647104123251e-06 1.169523911092435e-05 0.0 2.8128824916164198e-05 8.435552454405056e-05 0.0001326354882912841 9.811814626460711e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00010526379696459204 0.08922719084953029 0.06266036792119706 0.06579609644651783 0.00010579904954922047 4.912079923308982e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00017559807117638934" sigma-channel="0.15070147957816568" sigma-noise="0.3000860077708409" total="0.3358013979148569">
        <stand>2.9902599872152486e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.8608675815794158e-08 2.149949141368509e-06 0.00016516047901478232 0.0</stand>
        <channel-parameters>0.08181315400749889 8.649162639878676e-05 6.43644292957113e-05 0.08980048368410176 0.08918171027064939 0.00016684758139744332 1.625032944731747e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.410815060093576e-05" sigma-channel="0.15163756690238414" sigma-noise="0.2990159518136188" total="0.3352677945505225">
        <stand>1.3199290702647455e-06 1.9641736192799624e-05 0.0 1.3212087875223338e-05 3.585058304686733e-08 4.509486506167285e-05 1.8222089392220354e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00013965635066622565 0.0898363901120841 0.0658521150619125 0.0623202949925126 1.8819904754360933e-05 2.754007238876039e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.00019689600342582476" sigma-channel="0.15072587263479834" sigma-noise="0.34422809656423803" total="0.3757809334090754">
        <stand>3.858499560632883e-07 1.5296474411103784e-10 0.0 4.6289838430752485e-08 0.00011939408060042542 1.4049958268356166e-05 0.00015593440073421205 0.0</stand>
        <channel-parameters>0.08182807441522186 1.2515548380671286e-05 4.872679785922643e-05 0.08981397974979216 0.08919569296896242 0.00015752524123659273 7.05065065413963e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.00022834271954892752" sigma-channel="0.15136722667579106" sigma-noise="0.3302689828720116" total="0.36330385423118067">
        <stand>1.5666647104123251e-06 3.7394261499758883e-06 0.0 6.944685143738293e-05 2.3440658904515278e-08 0.0002170563977509857 1.3697236804905549e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 4.437910710119607e-05 0.08922719084953029 0.06266036792119706 0.06579609644651783 1.4769486487254839e-05 8.037141260987488e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.00020388295783181485" sigma-channel="0.15070147128860115" sigma-noise="0.3000860077708409" total="0.33580141017668574">
        <stand>2.9902599872152486e-06 1.0883407287586492e-08 0.0 5.691434577567734e-09 0.00011940238353509269 2.2090500576551014e-06 0.0001652195799310689 0.0</stand>
        <channel-parameters>0.08181315400749889 1.2896525294114824e-07 6.43644292957113e-05 0.08980048368410176 0.08918171027064939 0.00016690728602532774 7.04440142510205e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.0001879684459772285" sigma-channel="0.15163757796259816" sigma-noise="0.2990159518136188" total="0.33526784787913094">
        <stand>1.3199290702647455e-06 1.1680271437982212e-05 0.0 2.813529089071456e-05 8.440305727071501e-05 0.00012944807264112778 0.0001025752969716753 0.0</stand>
        <channel-parameters>0.08187205790184236 8.062929235042673e-05 0.0898363901120841 0.0658521150619125 0.0623202949925126 0.00010594050317750038 7.90338895423284e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.00016755496383352166" sigma-channel="0.15072587374356244" sigma-noise="0.34422809656423803" total="0.37578091962560395">
        <stand>3.858499560632883e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353829673e-08 1.4094686688245877e-05 0.00015597912915410174 0.0</stand>
        <channel-parameters>0.08182807441522186 7.380925483165701e-05 4.872679785922643e-05 0.08981397974979216 0.08919569296896242 0.00015757042597517562 4.0964168980544473e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00017504718686044802" sigma-channel="0.15136726186467242" sigma-noise="0.3302689828720116" total="0.3633038393042923">
        <stand>1.5666647104123251e-06 1.1690818826852905e-05 0.0 2.8151781390303507e-05 8.435552454405056e-05 0.0001326354882912841 7.072367265479602e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00010522996916771961 0.08922719084953029 0.06266036792119706 0.06579609644651783 7.62600765747108e-05 4.910345351386648e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.00017572131297328734" sigma-channel="0.1507014795862957" sigma-noise="0.3000860077708409" total="0.33580139798297404">
        <stand>2.9902599872152486e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815808776e-08 2.149949141368509e-06 0.00016527868084735548 0.0</stand>
        <channel-parameters>0.08181315400749889 8.62750906025586e-05 6.43644292957113e-05 0.08980048368410176 0.08918171027064939 0.00016696699065321216 1.7505973438891253e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.0002084212910595314" sigma-channel="0.15210410137854546" sigma-noise="0.2990159518136188" total="0.33547912086240744">
        <stand>2.545433342817748e-06 7.953118905131169e-06 0.0 4.1341773929390615e-05 8.435320757945492e-05 0.0001294839232241747 0.0001333379576924913 0.0</stand>
        <channel-parameters>0.08187205790184236 5.88194451998112e-05 3.8180966163168517e-05 0.09318544079109525 0.08802880708103612 0.00013771240003822215 5.1549323712339293e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0001403199831098865" sigma-channel="0.15366614979223872" sigma-noise="0.34422809656423803" total="0.37696987644360497">
        <stand>2.7258792655259923e-06 1.6543159146229663e-05 0.0 3.976664650167427e-05 4.472841988970333e-08 0.00013348876728867129 2.819922123289112e-06 0.0</stand>
        <channel-parameters>0.08182807441522186 0.0001233731853122008 0.13006699644991088 1.456052029306393e-05 8.1290792941354e-05 2.84869092803114e-06 7.883341216694848e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0002115753072411426" sigma-channel="0.15237413904148278" sigma-noise="0.3302689828720116" total="0.3637245167156826">
        <stand>1.923729335256904e-06 7.956849553701249e-06 0.0 4.12987347311809e-05 8.442090945970157e-05 0.00013261204763237954 0.00013519862359934087 0.0</stand>
        <channel-parameters>0.0818235238901119 5.867700249134853e-05 2.477519087506877e-05 0.08870173691318724 0.0930309882236032 0.00014578226782432322 3.124564956024901e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="0.00012673085725151234" sigma-channel="0.15363224828743918" sigma-noise="0.3000860077708409" total="0.3371268245548027">
        <stand>1.4267870483771193e-06 1.6535569447774494e-05 0.0 3.9814803382548836e-05 5.9100916286585214e-08 0.00011725243439372414 2.1257797837398334e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00013499729092842928 0.13003633032551365 6.596488367301552e-05 2.2774672815843663e-05 2.1474944709310652e-05 6.917498912756878e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00020843712115225073" sigma-channel="0.15210410138614655" sigma-noise="0.2990159518136188" total="0.33547912087568876">
        <stand>2.545433342817748e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071501e-05 0.00012944807264112778 0.00013337380827553821 0.0</stand>
        <channel-parameters>0.08187205790184236 5.87845977496508e-05 3.8180966163168517e-05 0.09318544079109525 0.08802880708103612 0.00013774942677779127 5.151256002136028e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.0001303891126670942" sigma-channel="0.15366617930303916" sigma-noise="0.34422809656423803" total="0.37696988490747224">
        <stand>2.7258792655259923e-06 1.653289954198948e-05 0.0 3.981992912686594e-05 6.408444353832595e-08 1.4094686688245873e-05 0.00012221400272371453 0.0</stand>
        <channel-parameters>0.08182807441522186 0.000123294468733596 0.13006699644991088 1.456052029306393e-05 8.1290792941354e-05 0.00012346082821299408 8.323801476110377e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.00021158819427319553" sigma-channel="0.1523741408305002" sigma-noise="0.3302689828720116" total="0.3637245174726474">
        <stand>1.923729335256904e-06 7.956521011107348e-06 0.0 4.1346379007183954e-05 8.435552454405056e-05 0.00013263548829128407 0.00013522206425824537 0.0</stand>
        <channel-parameters>0.0818235238901119 6.310572873617885e-05 2.477519087506877e-05 0.08870173691318724 0.0930309882236032 0.00014580754346932181 3.12214364937883e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00010723225384663508" sigma-channel="0.1536322631913842" sigma-noise="0.3000860077708409" total="0.33712682458075655">
        <stand>1.4267870483771193e-06 1.653269443548485e-05 0.0 3.982973458249227e-05 2.8608675815779536e-08 2.149949141368513e-06 9.814458569769435e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00013497523088186995 0.13003633032551365 6.596488367301552e-05 2.2774672815843663e-05 9.914712556294286e-05 1.2684056556795678e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.00020837239231938595" sigma-channel="0.15210410149741185" sigma-noise="0.2990159518136188" total="0.33547912088592524">
        <stand>2.545433342817748e-06 7.96305013920106e-06 0.0 4.131787354069269e-05 8.435320757945494e-05 0.0001294122220580809 0.0001333379576924913 0.0</stand>
        <channel-parameters>0.08187205790184236 5.918454869784912e-05 3.8180966163168517e-05 0.09318544079109525 0.08802880708103612 0.00013771240003822215 5.1482125404293496e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="0.00011385519242840844" sigma-channel="0.1536661420790956" sigma-noise="0.34422809656423803" total="0.3769698643774009">
        <stand>2.7258792655259923e-06 1.6531074526673808e-05 0.0 3.9829407231942674e-05 4.4728419889703324e-08 0.00010529939391217955 2.8199221232891264e-06 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00012328046634537635 0.13006699644991088 1.456052029306393e-05 8.1290792941354e-05 2.8486909280311544e-06 6.218583757098589e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.00021160750127960612" sigma-channel="0.15237414079734216" sigma-noise="0.3302689828720116" total="0.36372451746998846">
        <stand>1.923729335256904e-06 7.950356084124235e-06 0.0 4.131436183711724e-05 8.442090945970155e-05 0.00013265892895018857 0.00013519862359934087 0.0</stand>
        <channel-parameters>0.0818235238901119 6.305854943857098e-05 2.477519087506877e-05 0.08870173691318724 0.0930309882236032 0.00014578226782432322 3.1272922912544424e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.00013071149365377459" sigma-channel="0.15363224948698834" sigma-noise="0.3000860077708409" total="0.33712682662132953">
        <stand>1.4267870483771193e-06 1.654096428221702e-05 0.0 3.978678564084628e-05 5.9100916286585214e-08 0.00012155233267646123 2.125779783739832e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00013503868563808345 0.13003633032551365 6.596488367301552e-05 2.2774672815843663e-05 2.147494470931064e-05 7.171178373048065e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00020838689028605486" sigma-channel="0.15210410148341444" sigma-noise="0.2990159518136188" total="0.33547912088858417">
        <stand>2.545433342817748e-06 7.958349977035385e-06 0.0 4.129346353684157e-05 8.4403057270715e-05 0.00012944807264112778 0.00013330210710944443 0.0</stand>
        <channel-parameters>0.08187205790184236 5.914970124768871e-05 3.8180966163168517e-05 0.09318544079109525 0.08802880708103612 0.00013767537329865306 5.157975832940609e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.00012510549534549135" sigma-channel="0.15366617488311632" sigma-noise="0.34422809656423803" total="0.37696988131524756">
        <stand>2.7258792655259923e-06 1.654133413091399e-05 0.0 3.9776124606751004e-05 6.408444353832597e-08 1.4094686688245844e-05 0.0001165741584771363 0.0</stand>
        <channel-parameters>0.08182807441522186 0.0001233591829239811 0.13006699644991088 1.456052029306393e-05 8.1290792941354e-05 0.00011776344635693181 8.323773119852209e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00021155542712312324" sigma-channel="0.1523741390361056" sigma-noise="0.3302689828720116" total="0.3637245167018664">
        <stand>1.923729335256904e-06 7.963014480684362e-06 0.0 4.1330751901247616e-05 8.435552454405056e-05 0.00013263548829128407 0.00013517518294043637 0.0</stand>
        <channel-parameters>0.0818235238901119 5.872418178895642e-05 2.477519087506877e-05 0.08870173691318724 0.0930309882236032 0.00014575699217932463 3.1248709846083704e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00014713070539170643" sigma-channel="0.1536322969879964" sigma-noise="0.3000860077708409" total="0.3371268550339673">
        <stand>1.4267870483771193e-06 1.6543839294506663e-05 0.0 3.977185444090285e-05 2.860867581577953e-08 2.149949141368542e-06 0.000140660181372491 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00013506074568464277 0.13003633032551365 6.596488367301552e-05 2.2774672815843663e-05 0.00014209701498156413 1.2683889472322999e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.00020837239231938592" sigma-channel="0.15210411334115936" sigma-noise="0.2990159518136188" total="0.3354791262558053">
        <stand>2.545433342817748e-06 7.963050139201062e-06 0.0 4.131787354069269e-05 8.435320757945492e-05 0.0001294122220580809 0.0001333379576924913 0.0</stand>
        <channel-parameters>0.08187205790184236 8.429576554855607e-05 3.818096616316851e-05 0.09318544079109527 0.08802880708103612 0.00013771240003822215 5.1482125404293455e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="0.00011385519242840839" sigma-channel="0.15366612663732546" sigma-noise="0.34422809656423803" total="0.3769698580827939">
        <stand>2.7258792655259923e-06 1.6531074526673808e-05 0.0 3.9829407231942654e-05 4.4728419889688706e-08 0.00010529939391217951 2.8199221232890934e-06 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00010223658408250467 0.13006699644991088 1.456052029306393e-05 8.129079294133216e-05 2.848690928031121e-06 6.218583757098588e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.00021160750127960614" sigma-channel="0.15237414794111656" sigma-noise="0.3302689828720116" total="0.36372452046271087">
        <stand>1.9237293352569035e-06 7.950356084124231e-06 0.0 4.131436183711724e-05 8.442090945970157e-05 0.0001326589289501886 0.00013519862359934087 0.0</stand>
        <channel-parameters>0.0818235238901119 7.84438250127264e-05 2.4775190875090618e-05 0.08870173691318724 0.09303098822360319 0.00014578226782432322 3.1272922912544424e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.00013071149365377453" sigma-channel="0.15363222538330235" sigma-noise="0.3000860077708409" total="0.33712681563702634">
        <stand>1.4267870483771195e-06 1.654096428221702e-05 0.0 3.978678564084626e-05 5.910091628657059e-08 0.00012155233267646117 2.1257797837398354e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00010406363536072516 0.13003633032551365 6.596488367301552e-05 2.277467281582182e-05 2.1474944709310672e-05 7.171178373048062e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00020843712115225073" sigma-channel="0.15210409375409592" sigma-noise="0.2990159518136188" total="0.3354791174153656">
        <stand>2.545433342817748e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071502e-05 0.00012944807264112778 0.00013337380827553821 0.0</stand>
        <channel-parameters>0.08187205790184236 3.367338089894384e-05 3.818096616316851e-05 0.09318544079109527 0.08802880708103612 0.00013774942677779127 5.1512560021360276e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.00013038911266709417" sigma-channel="0.15366616385935516" sigma-noise="0.34422809656423803" total="0.3769698786120839">
        <stand>2.7258792655259923e-06 1.6532899541989484e-05 0.0 3.9819929126865926e-05 6.408444353831135e-08 1.4094686688245878e-05 0.0001222140027237145 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00010225058647072435 0.13006699644991088 1.456052029306393e-05 8.129079294133216e-05 0.00012346082821299405 8.32380147611038e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00021158819427319553" sigma-channel="0.15237414797903828" sigma-noise="0.3302689828720116" total="0.3637245204673654">
        <stand>1.9237293352569035e-06 7.956521011107346e-06 0.0 4.134637900718397e-05 8.435552454405053e-05 0.0001326354882912841 0.00013522206425824537 0.0</stand>
        <channel-parameters>0.0818235238901119 7.849100431033431e-05 2.4775190875090618e-05 0.08870173691318724 0.09303098822360319 0.00014580754346932181 3.12214364937883e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00010723225384663507" sigma-channel="0.153632239100494" sigma-noise="0.3000860077708409" total="0.3371268136022835">
        <stand>1.4267870483771195e-06 1.653269443548485e-05 0.0 3.982973458249226e-05 2.8608675815794168e-08 2.1499491413685074e-06 9.814458569769434e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.0001040001806045117 0.13003633032551365 6.596488367301552e-05 2.277467281582182e-05 9.914712556294285e-05 1.2684056556795647e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.00020842129105953138" sigma-channel="0.15210409374074177" sigma-noise="0.2990159518136188" total="0.3354791173994759">
        <stand>2.545433342817748e-06 7.953118905131169e-06 0.0 4.134177392939062e-05 8.435320757945491e-05 0.0001294839232241747 0.0001333379576924913 0.0</stand>
        <channel-parameters>0.08187205790184236 3.370822834910428e-05 3.818096616316851e-05 0.09318544079109527 0.08802880708103612 0.00013771240003822215 5.154932371233931e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.00014031998310988652" sigma-channel="0.1536661343377719" sigma-noise="0.34422809656423803" total="0.3769698701438222">
        <stand>2.7258792655259923e-06 1.6543159146229663e-05 0.0 3.976664650167429e-05 4.472841988968871e-08 0.0001334887672886713 2.8199221232891082e-06 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00010232930304932914 0.13006699644991088 1.456052029306393e-05 8.129079294133216e-05 2.848690928031135e-06 7.88334121669485e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0002115753072411426" sigma-channel="0.1523741338935717" sigma-noise="0.3302689828720116" total="0.363724514559082">
        <stand>1.9237293352569035e-06 7.956849553701249e-06 0.0 4.1298734731180895e-05 8.442090945970158e-05 0.00013261204763237954 0.00013519862359934087 0.0</stand>
        <channel-parameters>0.0818235238901119 4.3291726917193095e-05 2.4775190875090618e-05 0.08870173691318724 0.09303098822360319 0.00014578226782432322 3.124564956024903e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="0.00012673085725151237" sigma-channel="0.15363222419209896" sigma-noise="0.3000860077708409" total="0.3371268135743028">
        <stand>1.4267870483771195e-06 1.6535569447774494e-05 0.0 3.981480338254885e-05 5.910091628657059e-08 0.00011725243439372417 2.1257797837398337e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00010402224065107101 0.13003633032551365 6.596488367301552e-05 2.277467281582182e-05 2.1474944709310656e-05 6.917498912756879e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00020838689028605483" sigma-channel="0.1521041133214089" sigma-noise="0.2990159518136188" total="0.3354791262558558">
        <stand>2.545433342817748e-06 7.958349977035381e-06 0.0 4.129346353684155e-05 8.440305727071504e-05 0.00012944807264112778 0.0001333021071094444 0.0</stand>
        <channel-parameters>0.08187205790184236 8.426091809839566e-05 3.818096616316851e-05 0.09318544079109527 0.08802880708103612 0.00013767537329865303 5.157975832940613e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.00012510549534549138" sigma-channel="0.15366615943056958" sigma-noise="0.34422809656423803" total="0.37696987501624657">
        <stand>2.7258792655259923e-06 1.654133413091399e-05 0.0 3.977612460675102e-05 6.408444353831134e-08 1.4094686688245909e-05 0.00011657415847713633 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00010231530066110945 0.13006699644991088 1.456052029306393e-05 8.129079294133216e-05 0.00011776344635693183 8.323773119852244e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.0002115554271231232" sigma-channel="0.15237413388343082" sigma-noise="0.3302689828720116" total="0.36372451454327015">
        <stand>1.9237293352569035e-06 7.963014480684367e-06 0.0 4.133075190124763e-05 8.435552454405052e-05 0.0001326354882912841 0.00013517518294043634 0.0</stand>
        <channel-parameters>0.0818235238901119 4.333890621480101e-05 2.4775190875090618e-05 0.08870173691318724 0.09303098822360319 0.0001457569921793246 3.12487098460837e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00014713070539170645" sigma-channel="0.1536322728798702" sigma-noise="0.3000860077708409" total="0.33712684404763815">
        <stand>1.4267870483771195e-06 1.6543839294506663e-05 0.0 3.9771854440902853e-05 2.8608675815794174e-08 2.149949141368478e-06 0.00014066018137249103 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00010408569540728445 0.13003633032551365 6.596488367301552e-05 2.277467281582182e-05 0.00014209701498156416 1.2683889472322624e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="0.12402920550229664" sigma-channel="0.22534238164894396" sigma-noise="0.2990159518136188" total="0.3944273979121552">
        <stand>7.647191166487663e-07 1.1690556285707246e-05 0.12341363262625563 2.8134352423571664e-05 3.489662669046702e-21 9.446452653294947e-05 8.082740526506629e-21 0.012341363262625558</stand>
        <channel-parameters>0.08187205790184235 0.12555583984315005 0.08988948016567556 0.06585280277135173 0.06224609706976079 3.604148659502619e-21 0.10963849372232788</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="0.2540680028081107" sigma-channel="0.2126761637382615" sigma-noise="0.34422809656423803" total="0.4777809991382708">
        <stand>1.9877743367426716e-06 8.876251861589336e-09 1.1614505611999094e-05 2.136148117943584e-08 6.996916624443234e-22 0.2540680025322053 6.996916624443234e-22 1.1614505611999107e-06</stand>
        <channel-parameters>0.08182807441522184 7.787321029094456e-05 6.981310169043094e-05 0.0898139550548803 0.08919570431512282 7.068299066710849e-22 0.1500429462885337</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="0.12395903078804638" sigma-channel="0.21004099154223857" sigma-noise="0.3302689828720116" total="0.41056139673533804">
        <stand>1.221040256105779e-06 1.1683972590347707e-05 0.12334383672325745 2.8118508181350178e-05 3.642167207282676e-21 3.615336006620384e-05 3.642167207282676e-21 0.012334383672325745</stand>
        <channel-parameters>0.0818235238901119 0.12953381716439497 0.08915808341649252 0.06273358505859017 0.06582124434957802 1.450967005975577e-21 0.06652831379600467</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="0.2540949758543382" sigma-channel="0.21256328356428605" sigma-noise="0.3000860077708409" total="0.4469888346859337">
        <stand>3.0708337692493265e-07 3.9625500035055585e-09 0.00012392636914212817 9.536225271932573e-09 3.788784621799982e-21 0.25409494533146443 8.042932356599445e-22 1.2392636914212817e-05</stand>
        <channel-parameters>0.08181315400749889 5.794860219159164e-05 3.115655741883767e-05 0.08980050275683162 0.08918170805896884 8.125090330609593e-22 0.14990745703436475</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="0.12402913355568077" sigma-channel="0.22517634158063263" sigma-noise="0.2990159518136188" total="0.39433253760907816">
        <stand>7.647191166487663e-07 1.169055628570725e-05 0.12341358332824341 2.8134352423571664e-05 5.786201597776666e-21 5.8020347748508676e-05 3.489662669046702e-21 0.012341358332824336</stand>
        <channel-parameters>0.08187205790184235 0.12539996958767075 0.08988948016567556 0.06585280277135173 0.06224609706976079 1.2322667653312297e-21 0.10947562145176595</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="0.2537561952388461" sigma-channel="0.2125462847377298" sigma-noise="0.34422809656423803" total="0.4775574439186828">
        <stand>1.9877743367426716e-06 8.876251861588818e-09 0.0001757928911484194 2.136148117943584e-08 3.893386195015603e-21 0.25375613373073685 3.893386195015603e-21 1.7579289114841943e-05</stand>
        <channel-parameters>0.08182807441522184 0.00011930963581850525 6.981310169043094e-05 0.0898139550548803 0.08919570431512282 3.9331064647013015e-21 0.14985876715687935</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="0.12395907419876626" sigma-channel="0.20990077504724414" sigma-noise="0.3302689828720116" total="0.41048969352343323">
        <stand>1.221040256105779e-06 1.1683972590347707e-05 0.1233438689564261 2.8118508181350178e-05 3.642167207282676e-21 6.35478336760149e-05 3.642167207282676e-21 0.012334386895642608</stand>
        <channel-parameters>0.0818235238901119 0.12935779287361404 0.08915808341649252 0.06273358505859017 0.06582124434957802 3.927284029507229e-21 0.06642819420978399</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="0.2537645093979201" sigma-channel="0.21242584704167028" sigma-noise="0.3000860077708409" total="0.4467356923071844">
        <stand>3.0708337692493265e-07 3.9625500035053e-09 4.026343373091411e-05 9.53622527192951e-09 8.042932356599445e-22 0.25376450617160223 8.042932356599445e-22 4.026343373091413e-06</stand>
        <channel-parameters>0.08181315400749889 3.00843746957981e-05 3.115655741883767e-05 0.08980050275683162 0.08918170805896884 8.125090330609593e-22 0.14971252151781034</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="0.49611669502804384" sigma-channel="0.6834494837148581" sigma-noise="0.2990159518136188" total="0.8959048561731651">
        <stand>7.647191166487662e-07 1.1690556285707246e-05 0.4936544565574176 2.8134352423571664e-05 1.7941710380702838e-22 0.00032319183795513666 1.7941710380702838e-22 0.049365445655741746</stand>
        <channel-parameters>0.08187205790184238 0.5019895539893814 0.08988948016567556 0.06585280277135172 0.062246097069760774 7.300948955496309e-21 0.43830966648346864</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="1.015804249528463" sigma-channel="0.6185410488435482" sigma-noise="0.34422809656423803" total="1.2381212723028383">
        <stand>1.9877743367426716e-06 8.87625186158891e-09 0.0002927275543442406 2.1361481179435218e-08 2.7987666497772936e-21 1.0158042069266187 2.7987666497772936e-21 2.9272755434424055e-05</stand>
        <channel-parameters>0.08182807441522184 0.00037364747945511917 6.981310169043093e-05 0.08981395505488027 0.08919570431512279 2.8273196266843398e-21 0.5998955164566532</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="0.49583617138398023" sigma-channel="0.60153068305477" sigma-noise="0.3302689828720116" total="0.8466228632374483">
        <stand>1.2210402561057791e-06 1.1683972590347712e-05 0.4933753952431664 2.8118508181350178e-05 5.382513114210852e-21 0.00018570515067953193 5.382513114210852e-21 0.04933753952431662</stand>
        <channel-parameters>0.0818235238901119 0.5178712322214085 0.08915808341649249 0.06273358505859017 0.06582124434957802 5.803868023902308e-21 0.2659630758046876</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="1.0158841535108207" sigma-channel="0.6179937584048175" sigma-noise="0.3000860077708409" total="1.226372093143655">
        <stand>3.0708337692493265e-07 3.962550003505522e-09 0.0002494188185314784 9.536225271932158e-09 5.968982772280076e-21 1.0158841225860644 1.375904914820149e-21 2.494188185314783e-05</stand>
        <channel-parameters>0.08181315400749889 0.0001899980675226762 3.1156557418837675e-05 0.08980050275683162 0.08918170805896884 1.3899596843022615e-21 0.5993374248626274</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="0.4961166230826042" sigma-channel="0.6832305468520739" sigma-noise="0.2990159518136188" total="0.8957378094563582">
        <stand>7.647191166487662e-07 1.169055628570725e-05 0.4936544072605785 2.8134352423571664e-05 4.7724949612669555e-21 0.00028674765917069596 4.7724949612669555e-21 0.04936544072605783</stand>
        <channel-parameters>0.08187205790184238 0.501833683733902 0.08988948016567556 0.06585280277135172 0.062246097069760774 4.929067061324919e-21 0.43814679421290664</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="1.0154924419422815" sigma-channel="0.6183624497315712" sigma-noise="0.34422809656423803" total="1.2377762323393378">
        <stand>1.9877743367426716e-06 8.876251861589169e-09 0.0004569020326974335 2.136148117943675e-08 1.0980466922602488e-20 1.01549233812515 6.38738906514256e-21 4.569020326974334e-05</stand>
        <channel-parameters>0.08182807441522184 0.00041508390498267995 6.981310169043093e-05 0.08981395505488027 0.08919570431512279 6.452553116060433e-21 0.5997113373249989</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="0.4958362147939306" sigma-channel="0.601334874762712" sigma-noise="0.3302689828720116" total="0.8464837768996949">
        <stand>1.2210402561057791e-06 1.1683972590347712e-05 0.4933754274755679 2.8118508181350178e-05 7.894352567509249e-22 0.00021309962428934303 1.5071036719790386e-21 0.04933754274755678</stand>
        <channel-parameters>0.0818235238901119 0.5176952079306277 0.08915808341649249 0.06273358505859017 0.06582124434957802 8.512339768390051e-22 0.265862956218467</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="1.0155536870387103" sigma-channel="0.6178047015961209" sigma-noise="0.3000860077708409" total="1.2260030801886397">
        <stand>3.0708337692493265e-07 3.962550003505263e-09 8.523292311337789e-05 9.536225271929097e-09 3.217172942639778e-21 1.015553683426202 3.217172942639778e-21 8.523292311337785e-06</stand>
        <channel-parameters>0.08181315400749889 0.00016213384002688276 3.1156557418837675e-05 0.08980050275683162 0.08918170805896884 3.250036132243837e-21 0.5991424893460731</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="1.4883500097451043" sigma-channel="2.004763440809856" sigma-noise="0.2990159518136188" total="2.514691381572504">
        <stand>7.647191166487663e-07 1.169055628570725e-05 1.4809633203704076 2.8134352423571675e-05 9.150272294158448e-21 0.0009331313350809693 9.257922556442665e-21 0.14809633203704076</stand>
        <channel-parameters>0.08187205790184236 1.5058127917126645 0.08988948016567562 0.0658528027713517 0.06224609706976076 9.561648885878414e-21 1.314766127179844</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="3.0471009320532523" sigma-channel="1.8058040841811007" sigma-noise="0.34422809656423803" total="3.558685918008104">
        <stand>1.987774336742671e-06 8.87625186158993e-09 0.0010423738127908382 2.136148117943369e-08 2.3506443990967705e-22 3.047100751978387 1.3414231901822357e-22 0.00010423738127908381</stand>
        <channel-parameters>0.08182807441522184 0.0011623788638929187 6.981310169043093e-05 0.08981395505488027 0.08919570431512279 1.3551083701792522e-22 1.7995023702383048</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="1.4875085545634612" sigma-channel="1.7528685787360379" sigma-noise="0.3302689828720116" total="2.3225648656747757">
        <stand>1.2210402561057795e-06 1.1683972590347705e-05 1.4801262179651737 2.8118508181350175e-05 9.150272294158448e-21 0.0005845099256484069 9.257922556442665e-21 0.1480126217965173</stand>
        <channel-parameters>0.08182352389011191 1.5534376723734442 0.08915808341649255 0.06273358505859015 0.065821244349578 1.1839890768760707e-20 0.7977891078278422</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="3.0473219851283324" sigma-channel="1.8041226064371298" sigma-noise="0.3000860077708409" total="3.5540232514945402">
        <stand>3.0708337692493265e-07 3.962550003504585e-09 0.0005840538876120435 9.536225271933955e-09 9.654882898615716e-22 3.0473219285983313 1.1807888144300056e-21 5.8405388761204334e-05</stand>
        <channel-parameters>0.08181315400749885 0.0005421299750722351 3.115655741883767e-05 0.08980050275683155 0.08918170805896877 1.1928504870173442e-21 1.7978173390713286</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="1.4883499378097265" sigma-channel="2.004539549046814" sigma-noise="0.2990159518136188" total="2.5145128515300983">
        <stand>7.647191166487663e-07 1.169055628570725e-05 1.4809632710835805 2.8134352423571675e-05 1.0872676490705921e-20 0.0008966871562965282 1.1410927802127005e-20 0.148096327108358</stand>
        <channel-parameters>0.08187205790184236 1.505656921457185 0.08988948016567562 0.0658528027713517 0.06224609706976076 1.0451104596192684e-20 1.314603254909282</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="3.0467891244537264" sigma-channel="1.8056205749951462" sigma-noise="0.34422809656423803" total="3.558325815913931">
        <stand>1.987774336742671e-06 8.876251861589796e-09 0.0012065149483341839 2.1361481179432898e-08 2.314901147947714e-21 3.046788883176918 3.906527096173345e-22 0.00012065149483341835</stand>
        <channel-parameters>0.08182807441522184 0.0012038152894204791 6.981310169043093e-05 0.08981395505488027 0.08919570431512279 3.9463814291427127e-22 1.7993181911066503</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="1.4875085979668328" sigma-channel="1.752667013773222" sigma-noise="0.3302689828720116" total="2.322412773656162">
        <stand>1.2210402561057795e-06 1.1683972590347705e-05 1.4801262501910288 2.8118508181350188e-05 8.719671245021581e-21 0.000611904399258218 9.79617386786375e-21 0.14801262501910284</stand>
        <channel-parameters>0.08182352389011191 1.553261648082664 0.08915808341649255 0.06273358505859015 0.065821244349578 1.05630398035022e-20 0.7976889882416216</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="3.0469915186608008" sigma-channel="1.8039283441196825" sigma-noise="0.3000860077708409" total="3.5536412871263576">
        <stand>3.0708337692493265e-07 3.962550003504693e-09 0.00041990133732252514 9.536225271935387e-09 3.286697070365002e-21 3.046991489438468 3.286697070365002e-21 4.1990133732252515e-05</stand>
        <channel-parameters>0.08181315400749885 0.0005142657475764415 3.115655741883767e-05 0.08980050275683155 0.08918170805896877 3.3202704439200726e-21 1.7976224035547732</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="2.976699982870183" sigma-channel="4.000803064907162" sigma-noise="0.2990159518136188" total="4.995655962096358">
        <stand>7.647191166487661e-07 1.169055628570725e-05 2.9619266160805036 2.8134352423571668e-05 1.0119124654716402e-20 0.001848040580769718 9.257922556442665e-21 0.2961926616080503</stand>
        <channel-parameters>0.08187205790184239 3.011547648297589 0.08988948016567555 0.06585280277135173 0.06224609706976079 9.561648885878414e-21 2.6294508182244063</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="6.0940459586491444" sigma-channel="3.6020682987653516" sigma-noise="0.34422809656423803" total="7.087367999304292">
        <stand>1.9877743367426725e-06 8.8762518615897e-09 0.002166874469345897 2.1361481179433974e-08 1.507944689653134e-21 6.09404556955604 2.6920975747795215e-21 0.0002166874469345897</stand>
        <channel-parameters>0.08182807441522183 0.0023454759405496174 6.981310169043093e-05 0.08981395505488025 0.08919570431512278 2.7195623153252583e-21 3.5989126509107834</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="2.97501713027689" sigma-channel="3.4958189052017112" sigma-noise="0.3302689828720116" total="4.6022336255837715">
        <stand>1.2210402561057791e-06 1.1683972590347705e-05 2.960252452054324 2.811850818135017e-05 9.903824130147969e-21 0.0011827170881017195 8.396720458168929e-21 0.2960252452054323</stand>
        <channel-parameters>0.08182352389011188 3.1067873326014985 0.08915808341649248 0.06273358505859014 0.06582124434957799 1.0911271884936338e-20 1.5955281558625745</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="6.094478735339256" sigma-channel="3.5986941905846126" sigma-noise="0.3000860077708409" total="7.084018813139167">
        <stand>3.0708337692493265e-07 3.962550003504706e-09 0.0010859752201732202 9.536225271934815e-09 5.853483011704301e-22 6.094478637616731 1.2312498748757322e-21 0.000108597522017322</stand>
        <channel-parameters>0.08181315400749892 0.0010703278363965736 3.115655741883767e-05 0.08980050275683163 0.08918170805896886 1.243827003556547e-21 3.595537210384379</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="2.976699910968769" sigma-channel="4.00057869118214" sigma-noise="0.2990159518136188" total="4.995476229924539">
        <stand>7.647191166487661e-07 1.1690556285707248e-05 2.961926566827472 2.8134352423571675e-05 1.1195627277558573e-20 0.0018115964019852775 1.0334425179284836e-20 0.29619265668274714</stand>
        <channel-parameters>0.08187205790184239 3.0113917780421096 0.08988948016567555 0.06585280277135173 0.06224609706976079 9.78401281345698e-21 2.6292879459538443</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="6.093734151007582" sigma-channel="3.601884308215858" sigma-noise="0.34422809656423803" total="7.087006381780108">
        <stand>1.9877743367426725e-06 8.876251861589773e-09 0.002330903052904147 2.1361481179433543e-08 3.0133663262839818e-21 6.093733700754572 1.6139129165891602e-21 0.00023309030529041465</stand>
        <channel-parameters>0.08182807441522183 0.0023869123660771774 6.981310169043093e-05 0.08981395505488025 0.08919570431512278 1.6303780328363545e-21 3.5987284717791286</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="2.9750171736580544" sigma-channel="3.495616774142008" sigma-noise="0.3302689828720116" total="4.602080118410657">
        <stand>1.2210402561057791e-06 1.1683972590347707e-05 2.960252484258082 2.8118508181350185e-05 8.396720458168929e-21 0.0012101115617115304 7.750818884463627e-21 0.2960252484258081</stand>
        <channel-parameters>0.08182352389011188 3.1066113083107174 0.08915808341649248 0.06273358505859014 0.06582124434957799 8.357569954419323e-21 1.595428036276353</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="6.094148268890363" sigma-channel="3.5984994179059133" sigma-noise="0.3000860077708409" total="7.083635563462342">
        <stand>3.0708337692493265e-07 3.962550003504851e-09 0.0009219352296959174 9.536225271935677e-09 1.1908810265191511e-21 6.094148198456868 1.406181551087585e-21 9.21935229695917e-05</stand>
        <channel-parameters>0.08181315400749892 0.0010424636089007798 3.115655741883767e-05 0.08980050275683163 0.08918170805896886 1.4205455942257833e-21 3.595342274867824</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="0.12402895118060474" sigma-channel="0.2253563740337377" sigma-noise="0.2990159518136188" total="0.39443531217120903">
        <stand>7.647191166487657e-07 1.169055628570725e-05 0.12341337956663287 2.8134352423571664e-05 3.489662669046702e-21 9.446452653297145e-05 2.1987440479578665e-17 0.012341337956663286</stand>
        <channel-parameters>0.08187205790184235 0.12558095106000078 0.08988948016567556 0.06585280277135173 0.06224609706976079 2.27040426278818e-17 0.10963849372232788</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="0.2540680028081169" sigma-channel="0.21267617248478526" sigma-noise="0.34422809656423803" total="0.4777810030316419">
        <stand>1.9877743367426716e-06 8.87625186159089e-09 1.1614639797280152e-05 2.1361481179440442e-08 3.893386195015603e-21 0.2540680025322053 1.448724780555734e-20 1.1614639797280135e-06</stand>
        <channel-parameters>0.08182807441522184 9.891709255383873e-05 6.981310169044688e-05 0.0898139550548803 0.08919570431512282 1.4635046498267807e-20 0.1500429462885337</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="0.12395928531391984" sigma-channel="0.21005048010347405" sigma-noise="0.3302689828720116" total="0.41056632795999093">
        <stand>1.221040256105779e-06 1.1683972590347707e-05 0.12334408998598584 2.8118508181350178e-05 3.642167207282676e-21 3.6153360066181844e-05 2.2003695669183582e-17 0.012334408998598579</stand>
        <channel-parameters>0.0818235238901119 0.12954920243996915 0.08915808341649252 0.06273358505859017 0.06582124434957802 2.3723716818462357e-17 0.06652831379600467</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="0.2540949758542509" sigma-channel="0.2125632773767922" sigma-noise="0.3000860077708409" total="0.4469888317434526">
        <stand>3.070833769249326e-07 3.962550003503488e-09 0.00012392619183935796 9.53622527192338e-09 8.042932356599445e-22 0.25409494533146443 1.4592401296621584e-20 1.2392619183935792e-05</stand>
        <channel-parameters>0.08181315400749889 2.6973551914210827e-05 3.1156557418821744e-05 0.08980050275683162 0.08918170805896884 1.4741461623542e-20 0.14990745703436478</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="0.12402887923394292" sigma-channel="0.22516235819193264" sigma-noise="0.2990159518136188" total="0.39432447282610367">
        <stand>7.647191166487657e-07 1.1690556285707246e-05 0.12341333026862066 2.8134352423571664e-05 1.0379279455236593e-20 5.8020347748530665e-05 2.195059717731189e-17 0.012341333026862064</stand>
        <channel-parameters>0.08187205790184235 0.12537485837082002 0.08988948016567556 0.06585280277135173 0.06224609706976079 2.2668362482669092e-17 0.10947562145176595</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="0.25375619523894" sigma-channel="0.2125462739668264" sigma-noise="0.34422809656423803" total="0.4775574391249315">
        <stand>1.9877743367426716e-06 8.876251861591407e-09 0.0001757930253337005 2.1361481179438907e-08 6.996916624443234e-22 0.25375613373073685 1.7680478026287715e-20 1.7579302533370042e-05</stand>
        <channel-parameters>0.08182807441522184 9.826575355565607e-05 6.981310169044688e-05 0.0898139550548803 0.08919570431512282 1.7860854007554426e-20 0.14985876715687935</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="0.12395932872461708" sigma-channel="0.2098912937488319" sigma-noise="0.3302689828720116" total="0.4104849222769689">
        <stand>1.221040256105779e-06 1.1683972590347709e-05 0.12334412221915449 2.8118508181350178e-05 8.235245064742603e-21 6.354783367599294e-05 2.1966529416129955e-17 0.012334412221915449</stand>
        <channel-parameters>0.0818235238901119 0.12934240759803986 0.08915808341649252 0.06273358505859017 0.06582124434957802 2.368364110975731e-17 0.066428194209784</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="0.25376450939794853" sigma-channel="0.21242585368677439" sigma-noise="0.3000860077708409" total="0.44673569546699265">
        <stand>3.070833769249326e-07 3.962550003503229e-09 4.0263611033684354e-05 9.536225271926442e-09 3.788784621799982e-21 0.25376450617160223 1.2987441714021234e-20 4.0263611033684375e-06</stand>
        <channel-parameters>0.08181315400749889 6.105942497313391e-05 3.1156557418821744e-05 0.08980050275683162 0.08918170805896884 1.3120107494546337e-20 0.14971252151781034</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="0.49611567774116827" sigma-channel="0.6834679279657335" sigma-noise="0.2990159518136188" total="0.8959183632995565">
        <stand>7.647191166487657e-07 1.1690556285707246e-05 0.49365344431892655 2.8134352423571664e-05 4.7724949612669555e-21 0.00032319183795522465 8.790322112158712e-17 0.04936534443189265</stand>
        <channel-parameters>0.08187205790184238 0.5020146652062318 0.08988948016567556 0.06585280277135172 0.062246097069760774 9.078944977956318e-17 0.43830966648346864</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="1.0158042495286193" sigma-channel="0.6185410619136849" sigma-noise="0.34422809656423803" total="1.2381212788325497">
        <stand>1.9877743367426716e-06 8.876251861590984e-09 0.0002927280910853648 2.136148117944443e-08 1.0980466922602488e-20 1.0158042069266187 3.967378229134459e-20 2.9272809108536478e-05</stand>
        <channel-parameters>0.08182807441522184 0.00039469136171808085 6.981310169044687e-05 0.08981395505488027 0.08919570431512279 4.007853364482741e-20 0.5998955164566533</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="0.4958371894874747" sigma-channel="0.6015439286338814" sigma-noise="0.3302689828720116" total="0.8466328706130156">
        <stand>1.2210402561057791e-06 1.1683972590347712e-05 0.49337640829407986 2.8118508181350178e-05 3.803642600709002e-21 0.00018570515067944403 8.79706460691978e-17 0.049337640829407975</stand>
        <channel-parameters>0.0818235238901119 0.5178866174969826 0.08915808341649249 0.06273358505859017 0.06582124434957802 9.48522281901005e-17 0.2659630758046876</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="1.0158841535106449" sigma-channel="0.6179937496580092" sigma-noise="0.3000860077708409" total="1.2263720887358154">
        <stand>3.070833769249326e-07 3.96255000350319e-09 0.00024941810932039736 9.53622527192601e-09 3.217172942639778e-21 1.0158841225860644 6.309097328164892e-20 2.494181093203974e-05</stand>
        <channel-parameters>0.08181315400749889 0.00015902301724522795 3.1156557418821744e-05 0.08980050275683162 0.08918170805896884 6.373544302394329e-20 0.5993374248626274</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="0.49611560579568287" sigma-channel="0.6832121028446777" sigma-noise="0.2990159518136188" total="0.895723177787908">
        <stand>7.647191166487657e-07 1.1690556285707246e-05 0.49365339502208766 2.8134352423571664e-05 4.7724949612669555e-21 0.00028674765917078383 8.78614887032416e-17 0.04936533950220874</stand>
        <channel-parameters>0.08187205790184238 0.5018085725170512 0.08988948016567556 0.06585280277135172 0.062246097069760774 9.073441470748748e-17 0.43814679421290664</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="1.0154924419425253" sigma-channel="0.6183624359636678" sigma-noise="0.34422809656423803" total="1.2377762254614333">
        <stand>1.9877743367426716e-06 8.876251861590984e-09 0.0004569025694385576 2.1361481179439837e-08 2.7987666497772936e-21 1.01549233812515 4.326051241694314e-20 4.569025694385577e-05</stand>
        <channel-parameters>0.08182807441522184 0.00039404002271989824 6.981310169044687e-05 0.08981395505488027 0.08919570431512279 4.370183783937135e-20 0.5997113373249988</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="0.49583723289740256" sigma-channel="0.6013216294760386" sigma-noise="0.3302689828720116" total="0.8464749639832145">
        <stand>1.2210402561057791e-06 1.1683972590347712e-05 0.49337644052648144 2.8118508181350178e-05 5.382513114210852e-21 0.0002130996242892551 8.792762184770487e-17 0.049337644052648136</stand>
        <channel-parameters>0.0818235238901119 0.5176798226550535 0.08915808341649249 0.06273358505859017 0.06582124434957802 9.480332092888575e-17 0.265862956218467</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="1.0155536870386501" sigma-channel="0.6178047105015739" sigma-noise="0.3000860077708409" total="1.2260030846762056">
        <stand>3.070833769249326e-07 3.962550003503707e-09 8.523221390229692e-05 9.53622527192601e-09 5.968982772280076e-21 1.015553683426202 6.126421280870743e-20 8.523221390229689e-06</stand>
        <channel-parameters>0.08181315400749889 0.00019310889030415104 3.1156557418821744e-05 0.08980050275683162 0.08918170805896884 6.189002232450674e-20 0.5991424893460732</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="1.4883469578844248" sigma-channel="2.004782302351416" sigma-noise="0.2990159518136188" total="2.514704612137233">
        <stand>7.647191166487658e-07 1.169055628570725e-05 1.4809602836549347 2.8134352423571675e-05 1.0765026228421704e-20 0.0009331313350812331 2.6365863714043866e-16 0.14809602836549343</stand>
        <channel-parameters>0.08187205790184236 1.5058379029295155 0.08988948016567562 0.0658528027713517 0.06224609706976076 2.7230675453075026e-16 1.3147661271798439</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="3.0471009320538087" sigma-channel="1.8058040978494654" sigma-noise="0.34422809656423803" total="3.558685924944396">
        <stand>1.987774336742671e-06 8.876251861592137e-09 0.0010423754230142114 2.136148117943821e-08 2.314901147947714e-21 3.047100751978387 1.3839450437845014e-19 0.00010423754230142112</stand>
        <channel-parameters>0.08182807441522184 0.0011834227461560603 6.981310169044688e-05 0.08981395505488027 0.08919570431512279 1.3980640311173483e-19 1.7995023702383062</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="1.4875116088739286" sigma-channel="1.7528822135814368" sigma-noise="0.3302689828720116" total="2.3225771122337737">
        <stand>1.2210402561057795e-06 1.1683972590347709e-05 1.4801292571179145 2.8118508181350185e-05 1.0872676490705921e-20 0.0005845099256481432 2.6386898575294197e-16 0.14801292571179134</stand>
        <channel-parameters>0.08182352389011191 1.5534530576490186 0.08915808341649255 0.06273358505859015 0.06582124434957802 2.8452476329617e-16 0.7977891078278424</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="3.0473219851279203" sigma-channel="1.8041225973951849" sigma-noise="0.3000860077708409" total="3.55402324690424">
        <stand>3.070833769249326e-07 3.962550003502523e-09 0.0005840517599788005 9.536225271928929e-09 3.286697070365002e-21 3.0473219285983313 1.8688789884842132e-19 5.8405175997880035e-05</stand>
        <channel-parameters>0.08181315400749885 0.0005111549247946069 3.115655741882175e-05 0.08980050275683155 0.08918170805896877 1.8879694525781967e-19 1.7978173390713281</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="1.4883468859490012" sigma-channel="2.004520687488274" sigma-noise="0.2990159518136188" total="2.5144960089293353">
        <stand>7.647191166487658e-07 1.169055628570725e-05 1.4809602343681076 2.8134352423571675e-05 9.257922556442665e-21 0.0008966871562967921 2.6360610381244393e-16 0.14809602343681072</stand>
        <channel-parameters>0.08187205790184236 1.5056318102403343 0.08988948016567562 0.0658528027713517 0.06224609706976076 2.722482728177971e-16 1.314603254909282</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="3.046789124454371" sigma-channel="1.8056205610877263" sigma-noise="0.34422809656423803" total="3.5583258088573655">
        <stand>1.987774336742671e-06 8.876251861592089e-09 0.001206516558557556 2.1361481179438424e-08 2.3506443990967705e-22 3.046788883176918 1.3929123947345442e-19 0.0001206516558557556</stand>
        <channel-parameters>0.08182807441522184 0.0011827714071578773 6.981310169044688e-05 0.08981395505488027 0.08919570431512279 1.4071228668521673e-19 1.7993181911066511</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="1.487511652277278" sigma-channel="1.7526533789339125" sigma-noise="0.3302689828720116" total="2.322404440100055">
        <stand>1.2210402561057795e-06 1.1683972590347705e-05 1.48012928934377 2.8118508181350178e-05 1.0011474392432185e-20 0.0006119043992579542 2.638181748291438e-16 0.1480129289343769</stand>
        <channel-parameters>0.08182352389011191 1.5532462628070896 0.08915808341649255 0.06273358505859015 0.06582124434957802 2.8446393875927954e-16 0.7976889882416216</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="3.0469915186605045" sigma-channel="1.8039283532160169" sigma-noise="0.3000860077708409" total="3.553641291743659">
        <stand>3.070833769249326e-07 3.9625500035025715e-09 0.00041989920968928243 9.5362252719285e-09 9.654882898615716e-22 3.046991489438468 1.8429399008709244e-19 4.198992096892822e-05</stand>
        <channel-parameters>0.08181315400749885 0.0005452407978535299 3.115655741882175e-05 0.08980050275683155 0.08918170805896877 1.8617643370447627e-19 1.7976224035547739</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="2.9766938791487996" sigma-channel="4.000821967052923" sigma-noise="0.2990159518136188" total="4.9956674630777975">
        <stand>7.647191166487658e-07 1.1690556285707248e-05 2.961920542649558 2.8134352423571675e-05 1.0334425179284836e-20 0.0018480405807702455 5.272806731917006e-16 0.2961920542649556</stand>
        <channel-parameters>0.08187205790184239 3.0115727595144404 0.08988948016567555 0.06585280277135173 0.06224609706976078 5.445783755609432e-16 2.6294508182244067</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="6.094045958650301" sigma-channel="3.602068312529483" sigma-noise="0.34422809656423803" total="7.087368006300738">
        <stand>1.9877743367426725e-06 8.876251861592028e-09 0.0021668776897926425 2.1361481179438566e-08 3.0133663262839818e-21 6.09404556955604 2.817292517017462e-19 0.00021668776897926418</stand>
        <channel-parameters>0.08182807441522183 0.0023665198228130287 6.981310169044688e-05 0.08981395505488025 0.08919570431512278 2.8460344945543153e-19 3.5989126509107834</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="2.975023238897813" sigma-channel="3.4958325783368003" sigma-noise="0.3302689828720116" total="4.602247960376566">
        <stand>1.221040256105779e-06 1.168397259034771e-05 2.960258530359804 2.8118508181350175e-05 1.0549725703853269e-20 0.0011827170881011917 5.277056764271987e-16 0.29602585303598045</stand>
        <channel-parameters>0.08182352389011188 3.1068027178770725 0.08915808341649248 0.06273358505859013 0.065821244349578 5.690133104558709e-16 1.5955281558625745</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="6.09447873533849" sigma-channel="3.5986941815052838" sigma-noise="0.3000860077708409" total="7.084018808526193">
        <stand>3.0708337692493254e-07 3.9625500035025715e-09 0.001085970964906734 9.536225271929074e-09 1.1908810265191511e-21 6.094478637616731 3.6709832761894335e-19 0.00010859709649067342</stand>
        <channel-parameters>0.08181315400749892 0.0010393527861186753 3.1156557418821744e-05 0.08980050275683163 0.08918170805896886 3.7084821056243706e-19 3.59553721038438</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="2.9766938072473406" sigma-channel="4.0005597890229385" sigma-noise="0.2990159518136188" total="4.995457455237801">
        <stand>7.647191166487658e-07 1.1690556285707248e-05 2.961920493396527 2.8134352423571668e-05 1.0980326752990138e-20 0.0018115964019858048 5.272337376773447e-16 0.29619204933965265</stand>
        <channel-parameters>0.08187205790184239 3.011366666825259 0.08988948016567555 0.06585280277135173 0.06224609706976078 5.445307896804414e-16 2.6292879459538447</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="6.093734151008825" sigma-channel="3.6018842943318807" sigma-noise="0.34422809656423803" total="7.087006374724814">
        <stand>1.9877743367426725e-06 8.876251861591832e-09 0.0023309062733508925 2.1361481179438712e-08 1.507944689653134e-21 6.093733700754572 2.812083463798533e-19 0.00023309062733508918</stand>
        <channel-parameters>0.08182807441522183 0.002365868483814846 6.981310169044688e-05 0.08981395505488025 0.08919570431512278 2.84077229864974e-19 3.598728471779129</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="2.975023282278955" sigma-channel="3.4956031010052504" sigma-noise="0.3302689828720116" total="4.602073681603401">
        <stand>1.221040256105779e-06 1.1683972590347705e-05 2.9602585625635625 2.8118508181350175e-05 9.473223081011098e-21 0.0012101115617110026 5.276550808039252e-16 0.2960258562563562</stand>
        <channel-parameters>0.08182352389011188 3.1065959230351434 0.08915808341649248 0.06273358505859013 0.065821244349578 5.689629328814234e-16 1.595428036276353</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="6.094148268889713" sigma-channel="3.598499427012512" sigma-noise="0.3000860077708409" total="7.08363556808795">
        <stand>3.0708337692493254e-07 3.962550003502475e-09 0.0009219309744294313 9.536225271929648e-09 5.853483011704301e-22 6.094148198456868 3.697555229602479e-19 9.219309744294312e-05</stand>
        <channel-parameters>0.08181315400749892 0.0010734386591775983 3.1156557418821744e-05 0.08980050275683163 0.08918170805896886 3.7353254896253063e-19 3.595342274867824</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="0.2182782405599821" sigma-channel="0.22534609907617836" sigma-noise="0.2990159518136188" total="0.43340142375148766">
        <stand>1.3199290702647449e-06 1.1683651670633507e-05 0.12339862274560619 2.8117735859818313e-05 2.7647054339764284e-21 0.17962708078986886 9.446452653296047e-05 0.012339862274560617</stand>
        <channel-parameters>0.08187205790184235 0.12550956118362738 0.0898363901120841 0.06585211506191249 0.06232029499251259 9.75636412350785e-05 0.10970083783702683</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="0.2540680403601025" sigma-channel="0.2976451214088045" sigma-noise="0.34422809656423803" total="0.521187269506003">
        <stand>3.858499560632884e-07 6.195274522036615e-09 6.517838882145082e-05 1.4909473296569733e-08 1.124945240870068e-20 0.0001221919157298894 0.2540680025322053 6.517838882145081e-06</stand>
        <channel-parameters>0.08182807441522184 6.03309593559939e-05 4.87267978592105e-05 0.08981397974979213 0.08919569296896242 0.2566600006216847 2.7033904907432562e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="0.21818793572389" sigma-channel="0.21008704089026767" sigma-noise="0.3302689828720116" total="0.44812960300876625">
        <stand>1.5666647104123262e-06 1.169302896888863e-05 0.12338158624713257 2.814030315323385e-05 4.849726227521194e-21 0.17952918167869447 3.615336006621484e-05 0.012338158624713257</stand>
        <channel-parameters>0.0818235238901119 0.1296360015255834 0.08922719084953032 0.06266036792119704 0.06579609644651781 3.898352423720842e-05 0.06647587287474524</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="0.2540949669146679" sigma-channel="0.2976590676514175" sigma-noise="0.3000860077708409" total="0.49317013780876723">
        <stand>2.9902599872152486e-06 8.185990066320006e-09 8.625745768984251e-05 1.9700305428860354e-08 3.965117994135328e-21 5.869132545414403e-05 0.2540949453314644 8.625745768984251e-06</stand>
        <channel-parameters>0.08181315400749889 6.006419308745039e-05 6.436442929569536e-05 0.08980048368410176 0.08918171027064939 0.2566905068740805 1.7138872911977595e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="0.21799891181463135" sigma-channel="0.2251513710278196" sigma-noise="0.2990159518136188" total="0.4331595605167623">
        <stand>1.3199290702647449e-06 1.168365167063351e-05 0.12328256039471443 2.8117735859818316e-05 1.8283724234834988e-21 0.17936818464458656 5.802034774851968e-05 0.012328256039471443</stand>
        <channel-parameters>0.08187205790184235 0.12529803004249115 0.0898363901120841 0.06585211506191249 0.06232029499251259 5.992383172635659e-05 0.10954272624313269</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="0.2537561867678649" sigma-channel="0.2973734994512661" sigma-noise="0.34422809656423803" total="0.5208802002025975">
        <stand>3.858499560632884e-07 6.195274522036615e-09 6.526651111717276e-05 1.4909473296569733e-08 4.3598356225107904e-21 0.00015038128910638114 0.25375613373073685 6.526651111717276e-06</stand>
        <channel-parameters>0.08182807441522184 7.729490815357022e-05 4.87267978592105e-05 0.08981397974979213 0.08919569296896242 0.2563449501392115 3.327056004921601e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="0.21803606180026341" sigma-channel="0.2099451204249885" sigma-noise="0.3302689828720116" total="0.44798915040762355">
        <stand>1.5666647104123262e-06 1.1693028968888631e-05 0.12349758323593699 2.814030315323385e-05 4.33642948739866e-21 0.17926391070211187 6.354783367602588e-05 0.012349758323593696</stand>
        <channel-parameters>0.0818235238901119 0.12945627831059936 0.08922719084953032 0.06266036792119704 0.06579609644651781 6.852249721171804e-05 0.06637764862199827</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="0.25376452880032907" sigma-channel="0.2973712648371778" sigma-noise="0.3000860077708409" total="0.49282625466583774">
        <stand>2.9902599872152486e-06 8.185990066320522e-09 8.62181179990961e-05 1.9700305428860354e-08 1.6685790654053643e-21 6.299122373688105e-05 0.25376450617160223 8.621811799909609e-06</stand>
        <channel-parameters>0.08181315400749889 0.00012179775784593885 6.436442929569536e-05 0.08980048368410176 0.08918171027064939 0.25635669230202984 1.8394516903511577e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="0.8726939518939685" sigma-channel="0.6834166005404593" sigma-noise="0.2990159518136188" total="1.1480694765586246">
        <stand>1.3199290702647447e-06 1.168365167063351e-05 0.49342039607503796 2.8117735859818313e-05 2.7204118364740682e-21 0.7181199789415521 0.00032319183795518063 0.04934203960750377</stand>
        <channel-parameters>0.08187205790184238 0.5017209480228052 0.0898363901120841 0.0658521150619125 0.06232029499251259 0.0003337948506772312 0.43856618395726615</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="1.0158043795666576" sigma-channel="1.037177862111937" sigma-noise="0.34422809656423803" total="1.4920085246626873">
        <stand>3.858499560632883e-07 6.195274522036898e-09 0.00026084573977797125 1.4909473296572407e-08 5.956647846393343e-21 0.0005310517229842952 1.0158042069266182 2.608457397779712e-05</stand>
        <channel-parameters>0.08182807441522184 0.00026676976062034 4.87267978592105e-05 0.08981397974979216 0.08919569296896243 1.0261674267630287 1.1749060234239748e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="0.872523792328102" sigma-channel="0.6017863229572913" sigma-noise="0.3302689828720116" total="1.1101901403473116">
        <stand>1.566664710412326e-06 1.1693028968888631e-05 0.4937003418520084 2.814030315323386e-05 3.566484377214858e-21 0.7177188202499039 0.0001857051506795759 0.049370034185200834</stand>
        <channel-parameters>0.0818235238901119 0.5182744212798575 0.08922719084953029 0.06266036792119704 0.06579609644651782 0.00020024255641059807 0.2657561551198605</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="1.0158842103857428" sigma-channel="1.037267216715305" sigma-noise="0.3000860077708409" total="1.4825638670368373">
        <stand>2.9902599872152486e-06 8.185990066321113e-09 0.00034497082075513974 1.9700305428861595e-08 4.377777332891493e-21 0.00024121514924068172 1.0158841225860644 3.4497082075513966e-05</stand>
        <channel-parameters>0.08181315400749889 0.0003328571194875343 6.436442929569537e-05 0.08980048368410176 0.08918171027064939 1.0262613056382461 7.043895763521749e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="0.8724146247207262" sigma-channel="0.6831598289724755" sigma-noise="0.2990159518136188" total="1.1477043037243138">
        <stand>1.3199290702647447e-06 1.168365167063351e-05 0.4933043364862447 2.8117735859818313e-05 7.313489693933995e-21 0.7178610827962699 0.0002867476591707398 0.04933043364862445</stand>
        <channel-parameters>0.08187205790184238 0.5015094168816691 0.0898363901120841 0.0658521150619125 0.06232029499251259 0.0002961550411685092 0.438408072363372</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="1.0154925259739638" sigma-channel="1.0368661616451806" sigma-noise="0.34422809656423803" total="1.4915795285327664">
        <stand>3.858499560632883e-07 6.19527452203638e-09 0.00026093385997652335 1.4909473296566282e-08 5.956647846393343e-21 0.0005592410963607871 1.0154923381251502 2.6093385997652335e-05</stand>
        <channel-parameters>0.08182807441522184 0.00028373370941791644 4.87267978592105e-05 0.08981397974979216 0.08919569296896243 1.0258523762805558 1.2372725748419224e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="0.8723719168020792" sigma-channel="0.6015881762962044" sigma-noise="0.3302689828720116" total="1.1099633760316778">
        <stand>1.566664710412326e-06 1.169302896888863e-05 0.4938163360802698 2.814030315323386e-05 1.0265934802450687e-21 0.7174535492733216 0.00021309962428938694 0.04938163360802697</stand>
        <channel-parameters>0.0818235238901119 0.5180946980648734 0.08922719084953029 0.06266036792119704 0.06579609644651782 0.00022978152938510775 0.2656579308671136</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="1.015553772271371" sigma-channel="1.0369369668669945" sigma-noise="0.3000860077708409" total="1.4821063894639195">
        <stand>2.9902599872152486e-06 8.185990066320077e-09 0.00034493148200061513 1.9700305428861595e-08 4.377777332891493e-21 0.00024551504752341876 1.015553683426202 3.4493148200061506e-05</stand>
        <channel-parameters>0.08181315400749889 0.0003945906842460228 6.436442929569537e-05 0.08980048368410176 0.08918171027064939 1.0259274910661953 7.16946016267419e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="2.6178025188553935" sigma-channel="2.0046246442093807" sigma-noise="0.2990159518136188" total="3.3107129944071314">
        <stand>1.3199290702647444e-06 1.1683651670633508e-05 1.480145116850832 2.8117735859818316e-05 1.3792689855165307e-21 2.1541010406793735 0.0009331313350811012 0.1480145116850832</stand>
        <channel-parameters>0.08187205790184236 1.5049513129272791 0.0898363901120841 0.06585211506191252 0.06232029499251255 0.0009637447425229714 1.3155404402779043</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="3.0471012848431847" sigma-channel="3.0818753297983505" sigma-noise="0.34422809656423803" total="4.34755963397593">
        <stand>3.8584995606328864e-07 6.195274522036768e-09 0.0007826253484807961 1.4909473296568813e-08 1.0549725703853269e-20 0.001621344542329377 3.0471007519783875 7.826253484807963e-05</stand>
        <channel-parameters>0.08182807441522184 0.0008172732306585966 4.872679785921049e-05 0.0898139797497921 0.08919569296896239 3.078187229806614 3.587084621689906e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="2.6174194832170694" sigma-channel="1.75365599751275" sigma-noise="0.3302689828720116" total="3.167849698105019">
        <stand>1.566664710412327e-06 1.1693028968888633e-05 1.4812170315631377 2.8140303153233854e-05 3.2124246970214476e-22 2.152891189773129 0.0005845099256485387 0.14812170315631376</stand>
        <channel-parameters>0.08182352389011191 1.5546435406245882 0.08922719084953035 0.06266036792119704 0.06579609644651783 0.0006302666422063039 0.7971702411068345</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="3.0473221930248235" sigma-channel="3.0821367681347973" sigma-noise="0.3000860077708409" total="4.344627857210543">
        <stand>2.9902599872152486e-06 8.185990066320651e-09 0.0010348731195161669 1.9700305428859867e-08 1.3348632523242915e-20 0.0007279453460047819 3.0473219285983313 0.00010348731195161666</stand>
        <channel-parameters>0.08181315400749885 0.0010603049232210913 6.436442929569538e-05 0.08980048368410182 0.08918171027064939 3.0784501023426882 2.125725168971642e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="2.6175232051426907" sigma-channel="2.0043620606701427" sigma-noise="0.2990159518136188" total="3.3103331462487775">
        <stand>1.3199290702647444e-06 1.1683651670633508e-05 1.4800290808330157 2.8117735859818316e-05 8.81386522452027e-22 2.153842144534092 0.0008966871562966603 0.14800290808330158</stand>
        <channel-parameters>0.08187205790184236 1.504739781786143 0.0898363901120841 0.06585211506191252 0.06232029499251255 0.0009261049330142496 1.3153823286840103</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="3.0467894312504584" sigma-channel="3.081560660923106" sigma-noise="0.34422809656423803" total="4.3471180025152965">
        <stand>3.8584995606328864e-07 6.195274522037174e-09 0.0007827134507826872 1.4909473296568506e-08 1.4640435670653516e-20 0.001649533915705869 3.0467888831769185 7.82713450782687e-05</stand>
        <channel-parameters>0.08182807441522184 0.000834237179456173 4.872679785921049e-05 0.0898139797497921 0.08919569296896239 3.07787217932414 3.6494511731079123e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="2.617267594223886" sigma-channel="1.7534520306228072" sigma-noise="0.3302689828720116" total="3.167611289997093">
        <stand>1.566664710412327e-06 1.1693028968888633e-05 1.4813330022336966 2.814030315323385e-05 2.4723291438174553e-22 2.152625918796546 0.0006119043992583497 0.1481333002233697</stand>
        <channel-parameters>0.08182352389011191 1.5544638174096044 0.08922719084953035 0.06266036792119704 0.06579609644651783 0.0006598056151808135 0.7970720168540878</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="3.0469917549104513" sigma-channel="3.081803374752748" sigma-noise="0.3000860077708409" total="4.344159574323846">
        <stand>2.9902599872152486e-06 8.185990066320625e-09 0.0010348337887510974 1.9700305428860486e-08 1.1841528851263874e-20 0.0007322452442875189 3.0469914894384678 0.0001034833788751097</stand>
        <channel-parameters>0.08181315400749885 0.0011220384879795796 6.436442929569538e-05 0.08980048368410182 0.08918171027064939 3.078116287770636 2.1382816088868404e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="5.235465357587165" sigma-channel="4.000505632561829" sigma-noise="0.2990159518136188" total="6.595722353623841">
        <stand>1.3199290702647453e-06 1.1683651670633507e-05 2.960232175909663 2.8117735859818316e-05 1.1168714711987518e-21 4.308072633286106 0.0018480405807699814 0.2960232175909662</stand>
        <channel-parameters>0.08187205790184239 3.009796860283991 0.0898363901120841 0.0658521150619125 0.0623202949925126 0.0019086695802915817 2.6310018247588607</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="6.094046642840495" sigma-channel="6.158062024803822" sigma-noise="0.34422809656423803" total="8.670503178530684">
        <stand>3.8584995606328827e-07 6.1952745220369055e-09 0.0015652947783185217 1.490947329656788e-08 1.5501637768927253e-20 0.003256783771347001 6.094045569556041 0.0001565294778318522</stand>
        <channel-parameters>0.08182807441522183 0.0016430284357159812 4.872679785921051e-05 0.08981397974979219 0.08919569296896242 6.156216934371991 7.205352519088843e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="5.234763039982267" sigma-channel="3.497397028995119" sigma-noise="0.3302689828720116" total="6.304253140875261">
        <stand>1.5666647104123253e-06 1.1693028968888631e-05 2.9624920882222434 2.814030315323385e-05 1.934288086814894e-21 4.305649744057967 0.001182717088101983 0.29624920882222433</stand>
        <channel-parameters>0.08182352389011188 3.1091972196416853 0.08922719084953025 0.06266036792119706 0.06579609644651781 0.0012753027708998625 1.5942913700872956</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="6.094479166989075" sigma-channel="6.158577792379168" sigma-noise="0.3000860077708409" total="8.669533341172958">
        <stand>2.9902599872152486e-06 8.185990066320564e-09 0.0020697265601651972 1.9700305428859057e-08 1.2918031474106045e-20 0.0014580406411509328 6.09447863761673 0.00020697265601651968</stand>
        <channel-parameters>0.08181315400749892 0.002151476628821426 6.436442929569536e-05 0.08980048368410176 0.08918171027064939 6.15673329739935 4.2577285579008725e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="5.235186089312878" sigma-channel="4.0002424836906405" sigma-noise="0.2990159518136188" total="6.595341072112762">
        <stand>1.3199290702647453e-06 1.1683651670633508e-05 2.960116219458032 2.8117735859818316e-05 4.440573319223953e-22 4.307813737140823 0.001811596401985541 0.29601162194580327</stand>
        <channel-parameters>0.08187205790184239 3.0095853291428543 0.0898363901120841 0.0658521150619125 0.0623202949925126 0.00187102977078286 2.6308437131649667</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="6.093734789247751" sigma-channel="6.157747073271951" sigma-noise="0.34422809656423803" total="8.670060304435134">
        <stand>3.8584995606328827e-07 6.195274522036936e-09 0.0015653828202084454 1.490947329656754e-08 1.2056829375832309e-20 0.0032849731447234924 6.093733700754573 0.00015653828202084451</stand>
        <channel-parameters>0.08182807441522183 0.0016599923845135576 4.872679785921051e-05 0.08981397974979219 0.08919569296896242 6.155901883889518 7.267719070506797e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="5.234611105534098" sigma-channel="3.497192489782268" sigma-noise="0.3302689828720116" total="6.30401351028198">
        <stand>1.5666647104123253e-06 1.1693028968888631e-05 2.9626079793714255 2.814030315323384e-05 5.147553801510437e-22 4.305384473081385 0.001210111561711794 0.2962607979371425</stand>
        <channel-parameters>0.08182352389011188 3.1090174964267008 0.08922719084953025 0.06266036792119706 0.06579609644651781 0.0013048417438743722 1.5941931458345493</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="6.094148728874713" sigma-channel="6.158244099667041" sigma-noise="0.3000860077708409" total="8.669064005576903">
        <stand>2.9902599872152486e-06 8.1859900663205e-09 0.002069687256369331 1.970030542885999e-08 1.2918031474106045e-20 0.0014623405394336697 6.094148198456868 0.00020696872563693303</stand>
        <channel-parameters>0.08181315400749892 0.002213210193579915 6.436442929569536e-05 0.08980048368410176 0.08918171027064939 6.156399482827299 4.27028499781612e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="0.21821199233760047" sigma-channel="0.22533211400909675" sigma-noise="0.2990159518136188" total="0.43336079038459163">
        <stand>1.3199290702647453e-06 1.1683651670633512e-05 0.12328256039471443 2.8117735859818313e-05 6.428625212975552e-21 0.1796270807898688 9.446452653293845e-05 0.012328256039471448</stand>
        <channel-parameters>0.08187205790184235 0.12548444996677668 0.0898363901120841 0.06585211506191249 0.06232029499251259 9.756364123505579e-05 0.10970083783702683</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="0.25406804038295083" sigma-channel="0.29764512641819313" sigma-noise="0.34422809656423803" total="0.5211872723779556">
        <stand>3.858499560632883e-07 6.195274522038332e-09 6.526651111719414e-05 1.4909473296572592e-08 4.3598356225107904e-21 0.00012219191572988941 0.2540680025322053 6.526651111719415e-06</stand>
        <channel-parameters>0.08182807441522184 8.137484161888806e-05 4.8726797859226435e-05 0.08981397974979213 0.08919569296896242 0.2566600006216847 2.703390492582209e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="0.21825420707998622" sigma-channel="0.2100965348546979" sigma-noise="0.3302689828720116" total="0.4481663239394253">
        <stand>1.5666647104123247e-06 1.1693028968888628e-05 0.12349758323593699 2.814030315323385e-05 4.842549105338874e-21 0.17952918167869447 3.615336006619283e-05 0.012349758323593694</stand>
        <channel-parameters>0.0818235238901119 0.12965138680115754 0.08922719084953032 0.06266036792119704 0.06579609644651781 3.89835242371847e-05 0.06647587287474524</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="0.2540949669011828" sigma-channel="0.2976590755134936" sigma-noise="0.3000860077708409" total="0.49317014254707475">
        <stand>2.9902599872152486e-06 8.18599006632253e-09 8.62181179991175e-05 1.970030542886307e-08 1.6685790654053643e-21 5.869132545414402e-05 0.2540949453314644 8.621811799911752e-06</stand>
        <channel-parameters>0.08181315400749889 9.10392433648312e-05 6.436442929571128e-05 0.08980048368410176 0.08918171027064939 0.2566905068740805 1.7138872893618394e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="0.21806522477089235" sigma-channel="0.22516534653069245" sigma-noise="0.2990159518136188" total="0.4332002019524818">
        <stand>1.3199290702647453e-06 1.1683651670633512e-05 0.12339862274560619 2.8117735859818306e-05 2.757530501944301e-21 0.17936818464458654 5.802034774849772e-05 0.012339862274560623</stand>
        <channel-parameters>0.08187205790184235 0.12532314125934188 0.0898363901120841 0.06585211506191249 0.06232029499251259 5.992383172633391e-05 0.10954272624313266</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="0.25375618674498845" sigma-channel="0.2973734947260217" sigma-noise="0.34422809656423803" total="0.5208801974937837">
        <stand>3.858499560632883e-07 6.195274522038849e-09 6.517838882147218e-05 1.4909473296569528e-08 1.124945240870068e-20 0.00015038128910638114 0.25375613373073685 6.51783888214722e-06</stand>
        <channel-parameters>0.08182807441522184 5.6251025890721025e-05 4.8726797859226435e-05 0.08981397974979213 0.08919569296896242 0.2563449501392115 3.327056006757378e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="0.2179697241194454" sigma-channel="0.20993563391176925" sigma-noise="0.3302689828720116" total="0.44795242165430543">
        <stand>1.5666647104123247e-06 1.1693028968888628e-05 0.12338158624713257 2.814030315323385e-05 4.842549105338874e-21 0.1792639107021119 6.354783367600392e-05 0.012338158624713252</stand>
        <channel-parameters>0.0818235238901119 0.12944089303502518 0.08922719084953032 0.06266036792119704 0.06579609644651781 6.852249721169435e-05 0.0663776486219983</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="0.2537645288138317" sigma-channel="0.2973712537635965" sigma-noise="0.3000860077708409" total="0.49282624799099384">
        <stand>2.9902599872152486e-06 8.185990066322013e-09 8.62574576898639e-05 1.9700305428860006e-08 3.965117994135328e-21 6.299122373688104e-05 0.25376450617160223 8.625745768986389e-06</stand>
        <channel-parameters>0.08181315400749889 9.082270756860305e-05 6.436442929571128e-05 0.08980048368410176 0.08918171027064939 0.25635669230202984 1.839451688518901e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="0.8726276809825205" sigma-channel="0.6833981656968375" sigma-noise="0.2990159518136188" total="1.1480081279911472">
        <stand>1.3199290702647449e-06 1.1683651670633512e-05 0.4933043364862447 2.8117735859818306e-05 2.7491115646025753e-21 0.7181199789415519 0.0003231918379550927 0.04933043364862448</stand>
        <channel-parameters>0.08187205790184238 0.5016958368059545 0.0898363901120841 0.0658521150619125 0.06232029499251259 0.0003337948506771403 0.438566183957266</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="1.015804379589516" sigma-channel="1.0371778677380636" sigma-noise="0.34422809656423803" total="1.4920085285892826">
        <stand>3.8584995606328827e-07 6.195274522038591e-09 0.0002609338599766088 1.4909473296574643e-08 5.956647846393343e-21 0.0005310517229842952 1.0158042069266182 2.609338599766088e-05</stand>
        <channel-parameters>0.08182807441522184 0.0002878136428833016 4.8726797859226435e-05 0.08981397974979216 0.08919569296896243 1.0261674267630287 1.1749060241591482e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="0.8725900869686263" sigma-channel="0.6017995732174898" sigma-noise="0.3302689828720116" total="1.1102494256913538">
        <stand>1.5666647104123247e-06 1.1693028968888628e-05 0.4938163360802698 2.814030315323386e-05 5.590962848975717e-21 0.7177188202499042 0.00018570515067948794 0.04938163360802696</stand>
        <channel-parameters>0.0818235238901119 0.5182898065554316 0.08922719084953029 0.06266036792119704 0.06579609644651782 0.00020024255641050325 0.26575615511986056</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="1.0158842103722514" sigma-channel="1.0372672271176322" sigma-noise="0.3000860077708409" total="1.4825638743055207">
        <stand>2.9902599872152486e-06 8.18599006632294e-09 0.0003449314820007006 1.9700305428863282e-08 4.377777332891493e-21 0.00024121514924068158 1.0158841225860644 3.449314820007006e-05</stand>
        <channel-parameters>0.08181315400749889 0.00036383216976498264 6.436442929571128e-05 0.08980048368410176 0.08918171027064939 1.0262613056382461 7.043895756181616e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="0.8724809118152588" sigma-channel="0.6831782633952248" sigma-noise="0.2990159518136188" total="1.1477656644527683">
        <stand>1.3199290702647449e-06 1.1683651670633512e-05 0.49342039607503796 2.8117735859818306e-05 2.7491115646025753e-21 0.7178610827962696 0.00028674765917065205 0.049342039607503795</stand>
        <channel-parameters>0.08187205790184238 0.5015345280985197 0.0898363901120841 0.0658521150619125 0.06232029499251259 0.00029615504116841854 0.4384080723633718</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="1.0154925259510985" sigma-channel="1.0368661561001675" sigma-noise="0.34422809656423803" total="1.4915795246626034">
        <stand>3.8584995606328827e-07 6.195274522038074e-09 0.0002608457397780567 1.490947329656852e-08 5.956647846393343e-21 0.0005592410963607871 1.0154923381251502 2.6084573977805666e-05</stand>
        <channel-parameters>0.08182807441522184 0.0002626898271551347 4.8726797859226435e-05 0.08981397974979216 0.08919569296896243 1.0258523762805558 1.237272575576707e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="0.8723056055807692" sigma-channel="0.6015749263696862" sigma-noise="0.3302689828720116" total="1.1099040781128968">
        <stand>1.5666647104123247e-06 1.169302896888863e-05 0.4937003418520084 2.814030315323386e-05 9.9788499151579e-22 0.7174535492733217 0.0002130996242892991 0.04937003418520083</stand>
        <channel-parameters>0.0818235238901119 0.5180793127892993 0.08922719084953029 0.06266036792119704 0.06579609644651782 0.00022978152938501296 0.26565793086711365</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="1.0155537722848669" sigma-channel="1.0369369555425458" sigma-noise="0.3000860077708409" total="1.4821063815501598">
        <stand>2.9902599872152486e-06 8.185990066321905e-09 0.0003449708207552252 1.9700305428860218e-08 4.377777332891493e-21 0.00024551504752341865 1.015553683426202 3.4497082075522524e-05</stand>
        <channel-parameters>0.08181315400749889 0.0003636156339687545 6.436442929571128e-05 0.08980048368410176 0.08918171027064939 1.0259274910661953 7.169460155339093e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="2.617736256010418" sigma-channel="2.0046057922905" sigma-noise="0.2990159518136188" total="3.31064918527395">
        <stand>1.3199290702647447e-06 1.168365167063351e-05 1.4800290808330157 2.8117735859818306e-05 1.1973989134933907e-22 2.1541010406793735 0.0009331313350808377 0.14800290808330158</stand>
        <channel-parameters>0.08187205790184236 1.5049262017104286 0.0898363901120841 0.06585211506191252 0.06232029499251255 0.0009637447425226992 1.3155404402779045</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="3.047101284866041" sigma-channel="3.0818753354507606" sigma-noise="0.34422809656423803" total="4.3475596379988">
        <stand>3.8584995606328864e-07 6.195274522038458e-09 0.0007827134507829438 1.4909473296569892e-08 1.4640435670653516e-20 0.001621344542329377 3.0471007519783875 7.827134507829435e-05</stand>
        <channel-parameters>0.08182807441522184 0.0008383171129217379 4.8726797859226455e-05 0.0898139797497921 0.08919569296896239 3.078187229806614 3.5870846238949973e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="2.617485769918805" sigma-channel="1.7536696368152496" sigma-noise="0.3302689828720116" total="3.1679120176959588">
        <stand>1.566664710412326e-06 1.1693028968888625e-05 1.4813330022336966 2.8140303153233865e-05 8.212011951495717e-22 2.15289118977313 0.0005845099256482747 0.1481333002233697</stand>
        <channel-parameters>0.08182352389011191 1.5546589259001624 0.08922719084953035 0.06266036792119704 0.06579609644651783 0.0006302666422060193 0.7971702411068348</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="3.0473221930113334" sigma-channel="3.082136778946363" sigma-noise="0.3000860077708409" total="4.34462786487095">
        <stand>2.9902599872152486e-06 8.185990066321846e-09 0.001034833788751354 1.9700305428862792e-08 1.1841528851263874e-20 0.0007279453460047818 3.0473219285983313 0.00010348337887513535</stand>
        <channel-parameters>0.08181315400749885 0.0010912799734987193 6.436442929571127e-05 0.08980048368410182 0.08918171027064939 3.0784501023426882 2.1257251667703452e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="2.6175894733809315" sigma-channel="2.0043809125459067" sigma-noise="0.2990159518136188" total="3.3103969600596286">
        <stand>1.3199290702647447e-06 1.1683651670633512e-05 1.480145116850832 2.8117735859818313e-05 8.423843278158508e-22 2.1538421445340914 0.0008966871562963968 0.1480145116850832</stand>
        <channel-parameters>0.08187205790184236 1.504764893002994 0.0898363901120841 0.06585211506191252 0.06232029499251255 0.0009261049330139774 1.31538232868401</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="3.0467894312276003" sigma-channel="3.08156065529798" sigma-noise="0.34422809656423803" total="4.347117998511767">
        <stand>3.8584995606328864e-07 6.19527452203876e-09 0.0007826253484810529 1.490947329657004e-08 1.0549725703853269e-20 0.001649533915705869 3.0467888831769185 7.826253484810528e-05</stand>
        <channel-parameters>0.08182807441522184 0.0008131932971935709 4.8726797859226455e-05 0.0898139797497921 0.08919569296896239 3.07787217932414 3.649451175312393e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="2.6172013019963467" sigma-channel="1.7534383913395848" sigma-noise="0.3302689828720116" total="3.1675489654371938">
        <stand>1.566664710412326e-06 1.169302896888863e-05 1.4812170315631377 2.814030315323386e-05 1.6857148005150588e-22 2.1526259187965477 0.0006119043992580858 0.14812170315631376</stand>
        <channel-parameters>0.08182352389011191 1.5544484321340302 0.08922719084953035 0.06266036792119704 0.06579609644651783 0.0006598056151805289 0.7970720168540876</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="3.046991754923943" sigma-channel="3.08180336363086" sigma-noise="0.3000860077708409" total="4.344159566443297">
        <stand>2.9902599872152486e-06 8.18599006632249e-09 0.0010348731195164234 1.9700305428861522e-08 1.3348632523242915e-20 0.0007322452442875188 3.0469914894384678 0.00010348731195164234</stand>
        <channel-parameters>0.08181315400749885 0.0010910634377024912 6.436442929571127e-05 0.08980048368410182 0.08918171027064939 3.078116287770636 2.1382816066861456e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="5.235399138831444" sigma-channel="4.0004867400687925" sigma-noise="0.2990159518136188" total="6.595658332553489">
        <stand>1.3199290702647455e-06 1.1683651670633514e-05 2.960116219458032 2.811773585981831e-05 3.4713004498289517e-22 4.308072633286106 0.0018480405807694545 0.29601162194580327</stand>
        <channel-parameters>0.08187205790184239 3.0097717490671405 0.0898363901120841 0.0658521150619125 0.0623202949925126 0.0019086695802910374 2.631001824758862</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="6.094046642863336" sigma-channel="6.158062030454483" sigma-noise="0.34422809656423803" total="8.670503182560013">
        <stand>3.858499560632882e-07 6.195274522038382e-09 0.0015653828202089578 1.490947329656981e-08 1.2056829375832309e-20 0.003256783771347001 6.094045569556041 0.0001565382820208958</stand>
        <channel-parameters>0.08182807441522183 0.0016640723179793925 4.872679785922643e-05 0.08981397974979219 0.08919569296896242 6.156216934371991 7.205352523498749e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="5.234829282611496" sigma-channel="3.497410706561737" sigma-noise="0.3302689828720116" total="6.304315733646814">
        <stand>1.5666647104123247e-06 1.1693028968888628e-05 2.9626079793714255 2.814030315323386e-05 9.492986996352343e-23 4.305649744057967 0.0011827170881014552 0.2962607979371425</stand>
        <channel-parameters>0.08182352389011188 3.1092126049172593 0.08922719084953025 0.06266036792119706 0.06579609644651781 0.0012753027708992933 1.5942913700872963</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="6.094479166975593" sigma-channel="6.158577803278084" sigma-noise="0.3000860077708409" total="8.669533348905745">
        <stand>2.9902599872152486e-06 8.185990066322196e-09 0.002069687256369845 1.9700305428860665e-08 1.2918031474106045e-20 0.0014580406411509323 6.09447863761673 0.00020696872563698447</stand>
        <channel-parameters>0.08181315400749892 0.0021824516790993256 6.436442929571128e-05 0.08980048368410176 0.08918171027064939 6.15673329739935 4.257728553498531e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="5.235252310763382" sigma-channel="4.000261376167026" sigma-noise="0.2990159518136188" total="6.595405095552967">
        <stand>1.3199290702647455e-06 1.1683651670633512e-05 2.960232175909663 2.8117735859818306e-05 5.086054384092208e-22 4.307813737140823 0.0018115964019850136 0.2960232175909662</stand>
        <channel-parameters>0.08187205790184239 3.0096104403597055 0.0898363901120841 0.0658521150619125 0.0623202949925126 0.0018710297707823155 2.630843713164967</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="6.09373478922491" sigma-channel="6.1577470676349435" sigma-noise="0.34422809656423803" total="8.670060300415502">
        <stand>3.858499560632882e-07 6.195274522038389e-09 0.0015652947783190345 1.490947329657101e-08 1.5501637768927253e-20 0.0032849731447234924 6.093733700754573 0.00015652947783190344</stand>
        <channel-parameters>0.08182807441522183 0.0016389485022512255 4.872679785922643e-05 0.08981397974979219 0.08919569296896242 6.155901883889518 7.267719074916165e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="5.234544860143861" sigma-channel="3.497178812220546" sigma-noise="0.3302689828720116" total="6.303950914985786">
        <stand>1.5666647104123247e-06 1.1693028968888625e-05 2.9624920882222434 2.814030315323385e-05 1.1430481463049726e-21 4.305384473081386 0.0012101115617112663 0.29624920882222433</stand>
        <channel-parameters>0.08182352389011188 3.1090021111511263 0.08922719084953025 0.06266036792119706 0.06579609644651781 0.001304841743873803 1.5941931458345493</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="6.094148728888196" sigma-channel="6.158244088612823" sigma-noise="0.3000860077708409" total="8.669063997733794">
        <stand>2.9902599872152486e-06 8.185990066322036e-09 0.0020697265601657107 1.970030542886228e-08 1.2918031474106045e-20 0.0014623405394336695 6.094148198456868 0.00020697265601657102</stand>
        <channel-parameters>0.08181315400749892 0.0021822351433030966 6.436442929571128e-05 0.08980048368410176 0.08918171027064939 6.156399482827299 4.2702849934143135e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="0.2539588515423177" sigma-channel="0.23982125703712776" sigma-noise="0.2990159518136188" total="0.45980416814396696">
        <stand>2.545433342817747e-06 4.965617034947226e-09 5.484207219033387e-06 1.1950194348958175e-08 5.786201597776666e-21 0.17962708078986886 0.17952495672397803 5.48420721903336e-07</stand>
        <channel-parameters>0.08187205790184235 5.347986335138117e-05 3.8180966163168517e-05 0.09318544079109524 0.08802880708103611 0.18541466424912253 4.662346708610844e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="0.17544791202992607" sigma-channel="0.23957900417141864" sigma-noise="0.34422809656423803" total="0.4546130789359977">
        <stand>2.7258792655259923e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680846e-05 3.504240308731023e-26 0.00012219191572990495 9.79426077818521e-05 0.017457712258469853</stand>
        <channel-parameters>0.08182807441522184 0.18380647457241067 0.13006699644991085 1.456052029306393e-05 8.1290792941354e-05 9.89418168507588e-05 7.216191026912184e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="0.2539927775144902" sigma-channel="0.24647803587968717" sigma-noise="0.3302689828720116" total="0.4840881678454316">
        <stand>1.9237293352569035e-06 3.2467347885062686e-09 9.239987144945748e-05 7.813552968171436e-09 1.345628278552713e-21 0.17952918167869447 0.17967079709426687 9.239987144945747e-06</stand>
        <channel-parameters>0.0818235238901119 3.377954356810225e-05 2.4775190875068774e-05 0.08870173691318722 0.09303098822360319 0.1937358204165456 1.8457965821614972e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="0.17546002002944985" sigma-channel="0.23958612332653348" sigma-noise="0.3000860077708409" total="0.42218401341028183">
        <stand>1.426787048377119e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 1.4016961234924092e-24 5.8691325454128454e-05 0.00010443047588040542 0.017458919936053377</stand>
        <channel-parameters>0.08181315400749889 0.1838441022137699 0.13003633032551365 6.596488367301552e-05 2.2774672815843663e-05 0.00010549722566056614 3.462589760495542e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="0.25358724190587234" sigma-channel="0.23960837954221237" sigma-noise="0.2990159518136188" total="0.4594879805210107">
        <stand>2.545433342817747e-06 4.965617034946708e-09 0.0001105781436727129 1.1950194348958175e-08 3.399954117143188e-21 0.17936818464458656 0.17925828080859307 1.1057814367271295e-05</stand>
        <channel-parameters>0.08187205790184235 5.3114759853343244e-05 3.8180966163168517e-05 0.09318544079109524 0.08802880708103611 0.1851392394490461 4.655626877806265e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="0.17544784230769478" sigma-channel="0.23938982556974747" sigma-noise="0.34422809656423803" total="0.45451338420444587">
        <stand>2.7258792655259923e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680846e-05 4.4503851920884e-24 0.0001503812891063967 9.230276353527385e-05 0.017457703446240282</stand>
        <channel-parameters>0.08182807441522184 0.183559820920753 0.13006699644991085 1.456052029306393e-05 8.1290792941354e-05 9.32444349946965e-05 8.880948486508444e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="0.2536139856387965" sigma-channel="0.24624892792894643" sigma-noise="0.3302689828720116" total="0.48377286950082704">
        <stand>1.9237293352569035e-06 3.2467347885062686e-09 2.359711735495021e-05 7.813552968169904e-09 5.93870613601264e-21 0.17926391070211187 0.17940039984706818 2.3597117354950217e-06</stand>
        <channel-parameters>0.0818235238901119 3.816109051532468e-05 2.4775190875068774e-05 0.08870173691318722 0.09303098822360319 0.19344425588089695 1.8430692469319568e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="0.1754600915117699" sigma-channel="0.23937899961296777" sigma-noise="0.3000860077708409" total="0.42206653649497616">
        <stand>1.426787048377119e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169755e-05 2.523053022286337e-24 6.299122373686552e-05 0.00014694607155520207 0.01745892387002245</stand>
        <channel-parameters>0.08181315400749889 0.18357406623720335 0.13003633032551365 6.596488367301552e-05 2.2774672815843663e-05 0.00014844711507918743 3.716269220786727e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="1.0152779664496359" sigma-channel="0.756690579736863" sigma-noise="0.2990159518136188" total="1.3010689920444736">
        <stand>2.5454333428177475e-06 4.9656170349479565e-09 0.0001521580785107308 1.1950194348957456e-08 4.7724949612669555e-21 0.7181199789415519 0.7176998130228347 1.521580785107308e-05</stand>
        <channel-parameters>0.08187205790184238 0.00021337179815846777 3.8180966163168517e-05 0.09318544079109524 0.08802880708103611 0.7412455197963755 0.00018639307088236508</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="0.7017915213983612" sigma-channel="0.7507507791463721" sigma-noise="0.34422809656423803" total="1.0838039741391197">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680847e-05 8.830685578002179e-24 0.0005310517229843573 0.000383310664757541 0.06983083581543019</stand>
        <channel-parameters>0.08182807441522184 0.7348559178121561 0.13006699644991085 1.456052029306393e-05 8.129079294135402e-05 0.00038722119461894166 0.0003136190029704312</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="1.0154028971222246" sigma-channel="0.7893524695823425" sigma-noise="0.3302689828720116" total="1.3278546478313291">
        <stand>1.9237293352569035e-06 3.2467347885067165e-09 0.00019560262231973 7.81355296816952e-09 9.97559097167078e-21 0.7177188202499041 0.7182775925062694 1.9560262231973002e-05</stand>
        <channel-parameters>0.0818235238901119 0.00014169049469324262 2.477519087506877e-05 0.08870173691318722 0.09303098822360319 0.7745059348627095 7.379095325801679e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="0.7018401625907239" sigma-channel="0.7508568396189286" sigma-noise="0.3000860077708409" total="1.0707087463394236">
        <stand>1.426787048377119e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169756e-05 4.48542759517571e-24 0.0002412151492406194 0.00048149529703381657 0.06983568564521395</stand>
        <channel-parameters>0.08181315400749889 0.7349713548902298 0.13003633032551365 6.59648836730155e-05 2.2774672815843667e-05 0.00048641373677019633 0.00014230878232418946</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="1.0149063568033618" sigma-channel="0.7564207786294721" sigma-noise="0.2990159518136188" total="1.300622099943444">
        <stand>2.5454333428177475e-06 4.965617034946922e-09 0.0002682176673039873 1.195019434896205e-08 1.7941710380702838e-22 0.7178610827962697 0.7174331371074496 2.6821766730398728e-05</stand>
        <channel-parameters>0.08187205790184238 0.00021300669466042983 3.8180966163168517e-05 0.09318544079109524 0.08802880708103611 0.740970094996299 0.0001863258725743193</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="0.7017914516782353" sigma-channel="0.7505093535560146" sigma-noise="0.34422809656423803" total="1.08363670752146">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680848e-05 2.102544185238614e-24 0.000559241096360849 0.00037767082051096276 0.06983082700341033</stand>
        <channel-parameters>0.08182807441522184 0.7346092641604985 0.13006699644991085 1.456052029306393e-05 8.129079294135402e-05 0.0003815238127628794 0.00033026657756639376</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="1.0150241052375335" sigma-channel="0.789066391741488" sigma-noise="0.3302689828720116" total="1.3273949321270215">
        <stand>1.9237293352569035e-06 3.246734788506199e-09 7.960839405829884e-05 7.813552968172583e-09 7.894352567509249e-22 0.7174535492733214 0.7180071952590708 7.960839405829884e-06</stand>
        <channel-parameters>0.0818235238901119 0.00014607204164046508 2.477519087506877e-05 0.08870173691318722 0.09303098822360319 0.7742143703270608 7.37636799057214e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="0.7018402340721056" sigma-channel="0.750592548232927" sigma-noise="0.3000860077708409" total="1.0705234699365669">
        <stand>1.426787048377119e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.364070696381783e-24 0.00024551504752335653 0.0005240108927086134 0.0698356895790894</stand>
        <channel-parameters>0.08181315400749889 0.7347013189136634 0.13003633032551365 6.59648836730155e-05 2.2774672815843667e-05 0.0005293636261888178 0.00014484557692710128</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="3.0454622852129516" sigma-channel="2.22865784082912" sigma-noise="0.2990159518136188" total="3.7856527629436134">
        <stand>2.545433342817746e-06 4.965617034948046e-09 0.0005725456098137872 1.195019434895418e-08 7.535518359895193e-21 2.1541010406793735 2.152832763153119 5.725456098137872e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006397502909773655 3.8180966163168496e-05 0.09318544079109524 0.08802880708103605 2.22346113458905 0.0005591120143390495</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="2.105374490530507" sigma-channel="2.2096712488914756" sigma-noise="0.34422809656423803" total="3.0714396878367065">
        <stand>2.725879265525992e-06 1.653711683645174e-05 2.094924986333759 3.979802686680847e-05 5.256360463096535e-24 0.0016213445423295641 0.0011442921500260446 0.20949249863337588</stand>
        <channel-parameters>0.08182807441522184 2.2043210997848113 0.13006699644991088 1.456052029306393e-05 8.129079294135398e-05 0.0011559662020007627 0.0009575045835072564</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="3.045829895013683" sigma-channel="2.3282178266796763" sigma-noise="0.3302689828720116" total="3.8479547293173044">
        <stand>1.9237293352569027e-06 3.246734788506486e-09 0.0004708018598465783 7.813552968172368e-09 1.0119124654716402e-20 2.15289118977313 2.15456238027161 4.708018598465782e-05</stand>
        <channel-parameters>0.08182352389011191 0.0004294530310269504 2.4775190875068757e-05 0.08870173691318729 0.0930309882236032 2.323226240052479 0.00022134558642175495</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="2.105520554857386" sigma-channel="2.209991081094351" sigma-noise="0.3000860077708409" total="3.0671369381726947">
        <stand>1.4267870483771199e-06 1.653826686499576e-05 2.0950706086991677 3.980079451169756e-05 6.5178869742397045e-24 0.0007279453460045953 0.0014870014867762466 0.20950706086991674</stand>
        <channel-parameters>0.08181315400749885 2.2046440286941236 0.1300363303255137 6.596488367301549e-05 2.277467281584367e-05 0.0015021910997292105 0.0004294631415754801</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="3.045090675561201" sigma-channel="2.2283830582125765" sigma-noise="0.2990159518136188" total="3.785192044792128">
        <stand>2.545433342817746e-06 4.965617034947742e-09 0.0006885816276303671 1.1950194348955973e-08 9.903824130147969e-21 2.1538421445340923 2.152566087237734 6.885816276303672e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006393851874793273 3.8180966163168496e-05 0.09318544079109524 0.08802880708103605 2.2231857097889733 0.0005590448160310037</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="2.105374420828367" sigma-channel="2.2094251968184286" sigma-noise="0.34422809656423803" total="3.0712626287373688">
        <stand>2.725879265525992e-06 1.6537116836451735e-05 2.0949248982314566 3.979802686680847e-05 5.571742090882327e-24 0.0016495339157060558 0.0011386523057794664 0.20949248982314567</stand>
        <channel-parameters>0.08182807441522184 2.204074446133152 0.13006699644991088 1.456052029306393e-05 8.129079294135398e-05 0.0011502688201447003 0.0009741521581032187</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="3.0454511031316613" sigma-channel="2.3279268881323585" sigma-noise="0.3302689828720116" total="3.84747886532243">
        <stand>1.9237293352569027e-06 3.2467347885059526e-09 0.00035483118928750825 7.813552968173804e-09 9.79617386786375e-21 2.1526259187965473 2.154291983024411 3.5483118928750846e-05</stand>
        <channel-parameters>0.08182352389011191 0.0004338345779741728 2.4775190875068757e-05 0.08870173691318729 0.0930309882236032 2.3229346755168314 0.00022131831306945954</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="2.1055206263307373" sigma-channel="2.2097217286566635" sigma-noise="0.3000860077708409" total="3.066942914053246">
        <stand>1.4267870483771199e-06 1.653826686499576e-05 2.0950706480299317 3.980079451169756e-05 7.46403185759708e-24 0.0007322452442873324 0.0015295170824510432 0.20950706480299322</stand>
        <channel-parameters>0.08181315400749885 2.204373992717556 0.1300363303255137 6.596488367301549e-05 2.277467281584367e-05 0.0015451409891478318 0.00043199993617839194</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="6.090738764766044" sigma-channel="4.449385509705664" sigma-noise="0.2990159518136188" total="7.548744309753876">
        <stand>2.545433342817748e-06 4.965617034947985e-09 0.0012031490116289464 1.1950194348956405e-08 6.889616786189891e-21 4.308072633286106 4.305532188348545 0.00012031490116289462</stand>
        <channel-parameters>0.08187205790184239 0.0012793180302057116 3.8180966163168496e-05 0.09318544079109525 0.08802880708103615 4.446784556778062 0.0011181904295240756</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="4.210748945441691" sigma-channel="4.4111972237209764" sigma-noise="0.34422809656423803" total="6.1079915365499815">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 4.1898499285861615 3.979802686680847e-05 3.784579533429505e-24 0.003256783771347374 0.0022857643779288003 0.41898499285861596</stand>
        <channel-parameters>0.08182807441522183 4.408518872743792 0.13006699644991088 1.4560520293063937e-05 8.129079294135398e-05 0.0023090837130734943 0.0019233329543124934</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="6.091470393243382" sigma-channel="4.648804655004797" sigma-noise="0.3302689828720116" total="7.6698418414725">
        <stand>1.9237293352569044e-06 3.2467347885062674e-09 0.0008835786237249277 7.813552968173588e-09 7.535518359895193e-21 4.305649744057968 4.308989561919621 8.835786237249279e-05</stand>
        <channel-parameters>0.08182352389011188 0.0008610968355275118 2.4775190875068774e-05 0.08870173691318724 0.09303098822360321 4.646306697837136 0.00044267753616736223</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="4.211041144639965" sigma-channel="4.411829922474291" sigma-noise="0.3000860077708409" total="6.106321511249634">
        <stand>1.4267870483771193e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 5.8871237186681195e-24 0.0014580406411505594 0.002995260771389891 0.4190141237077201</stand>
        <channel-parameters>0.08181315400749892 4.409153039399962 0.1300363303255136 6.596488367301553e-05 2.277467281584367e-05 0.003025857144167732 0.0008601946804524162</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="6.090367155097601" sigma-channel="4.449110245797263" sigma-noise="0.2990159518136188" total="7.548282228599353">
        <stand>2.545433342817748e-06 4.965617034947912e-09 0.0013191054632593622 1.1950194348955831e-08 9.257922556442665e-21 4.307813737140823 4.305265512433161 0.0001319105463259362</stand>
        <channel-parameters>0.08187205790184239 0.001278952926707674 3.8180966163168496e-05 0.09318544079109525 0.08802880708103615 4.446509131977986 0.0011181232312160302</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="4.210748875800263" sigma-channel="4.410950724150152" sigma-noise="0.34422809656423803" total="6.107813468697138">
        <stand>2.725879265525993e-06 1.653711683645174e-05 4.189849840544271 3.979802686680847e-05 7.043523020549357e-24 0.0032849731447238653 0.0022801245336822227 0.4189849840544271</stand>
        <channel-parameters>0.08182807441522183 4.408272219092135 0.13006699644991088 1.4560520293063937e-05 8.129079294135398e-05 0.0023033863312174325 0.0019399805289084563</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="6.091091601372195" sigma-channel="4.648513247957393" sigma-noise="0.3302689828720116" total="7.669364374822049">
        <stand>1.9237293352569044e-06 3.2467347885064374e-09 0.000767687474543245 7.81355296817201e-09 8.396720458168929e-21 4.305384473081386 4.308719164672421 7.676874745432452e-05</stand>
        <channel-parameters>0.08182352389011188 0.0008654783824747343 2.4775190875068774e-05 0.08870173691318724 0.09303098822360321 4.646015133301486 0.00044265026281506685</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="4.211041216086214" sigma-channel="4.411560080515865" sigma-noise="0.3000860077708409" total="6.1061266019988345">
        <stand>1.4267870483771193e-06 1.6538266864995756e-05 4.190141276380998 3.980079451169756e-05 5.466614881620397e-24 0.0014623405394332965 0.0030377763670646884 0.41901412763809975</stand>
        <channel-parameters>0.08181315400749892 4.408883003423395 0.1300363303255136 6.596488367301553e-05 2.277467281584367e-05 0.0030688070335863522 0.0008627314750553279</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="0.2539588757970801" sigma-channel="0.23982126395157335" sigma-noise="0.2990159518136188" total="0.45980418514673327">
        <stand>2.545433342817747e-06 4.9656170349472434e-09 0.0001105781436727129 1.1950194348965087e-08 3.399954117143188e-21 0.1796270807898688 0.17952495672397803 1.1057814367271291e-05</stand>
        <channel-parameters>0.08187205790184235 7.859108020208811e-05 3.818096616316851e-05 0.09318544079109528 0.08802880708103611 0.18541466424912253 4.662346708613532e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="0.1754478234681529" sigma-channel="0.23956285955672152" sigma-noise="0.34422809656423803" total="0.4546045368261782">
        <stand>2.7258792655259923e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680847e-05 1.14763870110941e-24 0.00012219191572987383 9.7942607781821e-05 0.017457703446240282</stand>
        <channel-parameters>0.08182807441522184 0.18378543069014774 0.13006699644991085 1.456052029306393e-05 8.129079294133216e-05 9.894181685072737e-05 7.216191026910345e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="0.25399276164647666" sigma-channel="0.24647803425133014" sigma-noise="0.3302689828720116" total="0.4840881586906634">
        <stand>1.9237293352569035e-06 3.2467347885102693e-09 2.3597117354920003e-05 7.813552968170837e-09 5.93870613601264e-21 0.17952918167869447 0.17967079709426687 2.3597117354919995e-06</stand>
        <channel-parameters>0.0818235238901119 1.8394267993978534e-05 2.4775190875090618e-05 0.08870173691318722 0.09303098822360316 0.1937358204165456 1.8457965821614965e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="0.17546005956533933" sigma-channel="0.23956235574370216" sigma-noise="0.3000860077708409" total="0.4221705423782973">
        <stand>1.4267870483771195e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169756e-05 2.5843772276891296e-24 5.86913254541596e-05 0.00010443047588037433 0.01745892387002245</stand>
        <channel-parameters>0.08181315400749889 0.18381312716349252 0.13003633032551365 6.596488367301552e-05 2.277467281582182e-05 0.00010549722566053472 3.4625897604973775e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="0.25358721761556435" sigma-channel="0.2396083752915695" sigma-noise="0.2990159518136188" total="0.4594879648988356">
        <stand>2.545433342817747e-06 4.965617034946726e-09 5.484207219033387e-06 1.1950194348965087e-08 5.786201597776666e-21 0.17936818464458656 0.17925828080859307 5.48420721903336e-07</stand>
        <channel-parameters>0.08187205790184235 2.800354300263629e-05 3.818096616316851e-05 0.09318544079109528 0.08802880708103611 0.1851392394490461 4.655626877808946e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="0.17544793086945842" sigma-channel="0.23940596202199818" sigma-noise="0.34422809656423803" total="0.45452191758185995">
        <stand>2.7258792655259923e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680847e-05 1.14763870110941e-24 0.00015038128910636563 9.230276353524279e-05 0.017457712258469853</stand>
        <channel-parameters>0.08182807441522184 0.18358086480301591 0.13006699644991085 1.456052029306393e-05 8.129079294133216e-05 9.32444349946651e-05 8.880948486506608e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="0.2536140015305091" sigma-channel="0.2462489307938208" sigma-noise="0.3302689828720116" total="0.48377287929019974">
        <stand>1.9237293352569035e-06 3.2467347885102693e-09 9.239987144948769e-05 7.813552968170837e-09 1.345628278552713e-21 0.17926391070211187 0.17940039984706818 9.239987144948768e-06</stand>
        <channel-parameters>0.0818235238901119 5.3546366089511826e-05 2.4775190875090618e-05 0.08870173691318722 0.09303098822360316 0.19344425588089695 1.8430692469319568e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="0.1754600519758876" sigma-channel="0.239402754468326" sigma-noise="0.3000860077708409" total="0.42207999330250656">
        <stand>1.4267870483771195e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 4.827091025276984e-24 6.299122373689656e-05 0.000146946071555171 0.017458919936053377</stand>
        <channel-parameters>0.08181315400749889 0.1836050412874807 0.13003633032551365 6.596488367301552e-05 2.277467281582182e-05 0.000148447115079156 3.71626922078856e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="1.015277990717139" sigma-channel="0.7566905872343953" sigma-noise="0.2990159518136188" total="1.3010690153419109">
        <stand>2.5454333428177475e-06 4.965617034946473e-09 0.0002682176673039873 1.1950194348965208e-08 1.7941710380702838e-22 0.7181199789415521 0.7176998130228347 2.682176673039872e-05</stand>
        <channel-parameters>0.08187205790184238 0.00023848301500917473 3.818096616316851e-05 0.09318544079109528 0.08802880708103611 0.7412455197963755 0.00018639307088247245</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="0.7017914328386965" sigma-channel="0.7507301808165837" sigma-noise="0.34422809656423803" total="1.083789648436877">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680847e-05 6.833268602025496e-24 0.0005310517229842329 0.0003833106647574166 0.06983082700341033</stand>
        <channel-parameters>0.08182807441522184 0.7348348739298932 0.13006699644991085 1.456052029306393e-05 8.129079294133216e-05 0.00038722119461881606 0.00031361900297035775</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="1.0154028812457097" sigma-channel="0.7893524669705891" sigma-noise="0.3302689828720116" total="1.3278546341380735">
        <stand>1.9237293352569035e-06 3.246734788510819e-09 7.960839405841973e-05 7.813552968171722e-09 7.894352567509249e-22 0.7177188202499041 0.7182775925062694 7.960839405841974e-06</stand>
        <channel-parameters>0.0818235238901119 0.0001263052191192141 2.4775190875090618e-05 0.08870173691318722 0.09303098822360317 0.7745059348627095 7.379095325801676e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="0.7018402021256712" sigma-channel="0.7508265199183088" sigma-noise="0.3000860077708409" total="1.0706875101505027">
        <stand>1.4267870483771193e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.609367517992954e-24 0.00024121514924074384 0.00048149529703369226 0.0698356895790894</stand>
        <channel-parameters>0.08181315400749889 0.7349403798399523 0.13003633032551365 6.59648836730155e-05 2.277467281582182e-05 0.0004864137367700707 0.00014230878232426283</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="1.0149063325269727" sigma-channel="0.7564207719750136" sigma-noise="0.2990159518136188" total="1.3006220771298749">
        <stand>2.5454333428177475e-06 4.96561703494699e-09 0.00015215807851073072 1.1950194348968269e-08 4.7724949612669555e-21 0.7178610827962697 0.7174331371074496 1.5215807851073073e-05</stand>
        <channel-parameters>0.08187205790184238 0.0001878954778097229 3.818096616316851e-05 0.09318544079109528 0.08802880708103611 0.740970094996299 0.00018632587257442666</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="0.7017915402378977" sigma-channel="0.7505299516206138" sigma-noise="0.34422809656423803" total="1.083651030864346">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680846e-05 4.59055480443764e-24 0.0005592410963607249 0.0003776708205108385 0.06983083581543019</stand>
        <channel-parameters>0.08182807441522184 0.7346303080427616 0.13006699644991085 1.456052029306393e-05 8.129079294133216e-05 0.0003815238127627539 0.00033026657756632036</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="1.0150241211199733" sigma-channel="0.7890663947396032" sigma-noise="0.3302689828720116" total="1.3273949460541283">
        <stand>1.9237293352569035e-06 3.246734788510819e-09 0.00019560262231985094 7.813552968171722e-09 9.97559097167078e-21 0.7174535492733214 0.7180071952590708 1.956026223198509e-05</stand>
        <channel-parameters>0.0818235238901119 0.00016145731721474736 2.4775190875090618e-05 0.08870173691318722 0.09303098822360317 0.7742143703270608 7.376367990572137e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="0.7018401945371601" sigma-channel="0.75062286751926" sigma-noise="0.3000860077708409" total="1.0705447024625532">
        <stand>1.4267870483771193e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169757e-05 4.7307244167868816e-24 0.0002455150475234809 0.0005240108927084889 0.06983568564521395</stand>
        <channel-parameters>0.08181315400749889 0.7347322939639405 0.13003633032551365 6.59648836730155e-05 2.277467281582182e-05 0.0005293636261886922 0.00014484557692717465</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="3.0454623094784865" sigma-channel="2.2286578481789223" sigma-noise="0.2990159518136188" total="3.7856527867915393">
        <stand>2.545433342817746e-06 4.965617034946639e-09 0.0006885816276303671 1.1950194348968606e-08 9.903824130147969e-21 2.1541010406793735 2.152832763153119 6.88581627630367e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006648615078280723 3.818096616316849e-05 0.09318544079109528 0.08802880708103605 2.22346113458905 0.0005591120143393717</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="2.1053744019888287" sigma-channel="2.209650255962032" sigma-noise="0.34422809656423803" total="3.071424524335106">
        <stand>2.725879265525992e-06 1.653711683645174e-05 2.0949248982314566 3.979802686680846e-05 5.046106044572674e-24 0.0016213445423291907 0.0011442921500256717 0.20949248982314567</stand>
        <channel-parameters>0.08182807441522184 2.2043000559025487 0.13006699644991088 1.456052029306393e-05 8.129079294133212e-05 0.001155966202000386 0.0009575045835070358</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="3.0458298791384184" sigma-channel="2.328217823892609" sigma-noise="0.3302689828720116" total="3.8479547150649913">
        <stand>1.9237293352569027e-06 3.2467347885108276e-09 0.00035483118928787097 7.81355296816957e-09 9.79617386786375e-21 2.1528911897731295 2.15456238027161 3.548311892878711e-05</stand>
        <channel-parameters>0.08182352389011191 0.0004140677554531756 2.4775190875090614e-05 0.08870173691318729 0.09303098822360319 2.323226240052479 0.00022134558642175495</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="2.105520594384302" sigma-channel="2.2099601809889617" sigma-noise="0.3000860077708409" total="3.0671147006581005">
        <stand>1.42678704837712e-06 1.6538266864995756e-05 2.0950706480299317 3.980079451169756e-05 6.307632555715842e-24 0.0007279453460049687 0.0014870014867758735 0.20950706480299322</stand>
        <channel-parameters>0.08181315400749885 2.204613053643846 0.1300363303255137 6.596488367301549e-05 2.277467281582182e-05 0.0015021910997288334 0.0004294631415757005</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="3.045090651292704" sigma-channel="2.2283830511489553" sigma-noise="0.2990159518136188" total="3.7851920211103103">
        <stand>2.545433342817746e-06 4.965617034946542e-09 0.0005725456098137872 1.1950194348966953e-08 7.535518359895193e-21 2.1538421445340914 2.152566087237734 5.725456098137869e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006142739706286204 3.818096616316849e-05 0.09318544079109528 0.08802880708103605 2.2231857097889733 0.0005590448160313257</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="2.1053745093700447" sigma-channel="2.2094461897374393" sigma-noise="0.34422809656423803" total="3.0712777914924407">
        <stand>2.725879265525992e-06 1.6537116836451735e-05 2.094924986333759 3.979802686680846e-05 7.35890464833515e-24 0.0016495339157056824 0.0011386523057790934 0.20949249863337588</stand>
        <channel-parameters>0.08182807441522184 2.204095490015416 0.13006699644991088 1.456052029306393e-05 8.129079294133212e-05 0.0011502688201443234 0.0009741521581029987</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="3.0454511190089004" sigma-channel="2.327926891050413" sigma-noise="0.3302689828720116" total="3.847478879655549">
        <stand>1.9237293352569027e-06 3.2467347885107544e-09 0.0004708018598469408 7.813552968170215e-09 1.0119124654716402e-20 2.1526259187965473 2.154291983024411 4.708018598469409e-05</stand>
        <channel-parameters>0.08182352389011191 0.0004492198535487088 2.4775190875090614e-05 0.08870173691318729 0.09303098822360319 2.3229346755168314 0.00022131831306945943</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="2.105520586803822" sigma-channel="2.2097526287454334" sigma-noise="0.3000860077708409" total="3.066965150398991">
        <stand>1.42678704837712e-06 1.6538266864995762e-05 2.0950706086991677 3.980079451169756e-05 5.99225092793005e-24 0.0007322452442877054 0.00152951708245067 0.20950706086991674</stand>
        <channel-parameters>0.08181315400749885 2.204404967767833 0.1300363303255137 6.596488367301549e-05 2.277467281582182e-05 0.0015451409891474547 0.0004319999361786121</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="6.090738789015679" sigma-channel="4.449385516996675" sigma-noise="0.2990159518136188" total="7.548744333617277">
        <stand>2.545433342817748e-06 4.965617034946457e-09 0.001319105463259362 1.1950194348968029e-08 9.257922556442665e-21 4.3080726332861055 4.305532188348545 0.00013191054632593615</stand>
        <channel-parameters>0.08187205790184239 0.0013044292470564187 3.818096616316849e-05 0.09318544079109525 0.08802880708103615 4.446784556778062 0.00111819042952472</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="4.210748856960725" sigma-channel="4.41117619261601" sigma-noise="0.34422809656423803" total="6.107976286886071">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 4.189849840544271 3.979802686680847e-05 6.938395811287426e-24 0.0032567837713466277 0.0022857643779280543 0.4189849840544271</stand>
        <channel-parameters>0.08182807441522183 4.408497828861529 0.13006699644991088 1.4560520293063937e-05 8.129079294133217e-05 0.0023090837130727406 0.0019233329543120528</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="6.09147037737851" sigma-channel="4.648804652180446" sigma-noise="0.3302689828720116" total="7.6698418271605675">
        <stand>1.923729335256904e-06 3.2467347885108516e-09 0.0007676874745439706 7.813552968170286e-09 8.396720458168929e-21 4.305649744057968 4.308989561919621 7.676874745439705e-05</stand>
        <channel-parameters>0.08182352389011188 0.0008457115599541178 2.4775190875090614e-05 0.08870173691318724 0.09303098822360319 4.646306697837136 0.000442677536167362</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="4.211041184139778" sigma-channel="4.411798966218293" sigma-noise="0.3000860077708409" total="6.106299172568109">
        <stand>1.4267870483771195e-06 1.653826686499576e-05 4.190141276380998 3.980079451169756e-05 6.5178869742397045e-24 0.001458040641151306 0.0029952607713891453 0.41901412763809975</stand>
        <channel-parameters>0.08181315400749892 4.409122064349685 0.1300363303255136 6.596488367301553e-05 2.277467281582182e-05 0.003025857144166978 0.0008601946804528567</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="6.090367130846486" sigma-channel="4.449110238649591" sigma-noise="0.2990159518136188" total="7.5482822048192455">
        <stand>2.545433342817748e-06 4.965617034946481e-09 0.0012031490116289464 1.1950194348967886e-08 6.889616786189891e-21 4.307813737140823 4.305265512433161 0.00012031490116289459</stand>
        <channel-parameters>0.08187205790184239 0.001253841709856967 3.818096616316849e-05 0.09318544079109525 0.08802880708103615 4.446509131977986 0.0011181232312166744</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="4.210748964281229" sigma-channel="4.410971755253792" sigma-noise="0.34422809656423803" total="6.107828717990249">
        <stand>2.725879265525993e-06 1.653711683645174e-05 4.1898499285861615 3.979802686680847e-05 4.7307244167868816e-24 0.003284973144723119 0.002280124533681476 0.41898499285861596</stand>
        <channel-parameters>0.08182807441522183 4.408293262974398 0.13006699644991088 1.4560520293063937e-05 8.129079294133217e-05 0.0023033863312166784 0.0019399805289080157</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="6.091091617238053" sigma-channel="4.648513250847344" sigma-noise="0.3302689828720116" total="7.669364389174525">
        <stand>1.923729335256904e-06 3.2467347885107304e-09 0.0008835786237256534 7.813552968168708e-09 7.535518359895193e-21 4.305384473081386 4.308719164672421 8.835786237256533e-05</stand>
        <channel-parameters>0.08182352389011188 0.0008808636580496509 2.4775190875090614e-05 0.08870173691318724 0.09303098822360319 4.646015133301486 0.00044265026281506675</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="4.2110411765864" sigma-channel="4.411591036769614" sigma-noise="0.3000860077708409" total="6.10614894009899">
        <stand>1.4267870483771195e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 6.307632555715842e-24 0.0014623405394340425 0.003037776367063942 0.4190141237077201</stand>
        <channel-parameters>0.08181315400749892 4.408913978473673 0.1300363303255136 6.596488367301553e-05 2.277467281582182e-05 0.0030688070335855985 0.0008627314750557685</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="0.2539588518379645" sigma-channel="0.21723120945863855" sigma-noise="0.2990159518136188" total="0.4484362119953344">
        <stand>3.9259272318412704e-07 4.8823001401258855e-09 3.050329767605219e-05 1.1749684910019508e-08 6.421450280943426e-21 0.25395884120300644 6.679650729303285e-05 3.050329767606217e-06</stand>
        <channel-parameters>0.08187205790184235 3.7924657266353585e-05 3.754033690810937e-05 0.09312944051551822 0.08808174053517562 6.898791231457547e-05 0.1550963287265442</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="0.17965324375493383" sigma-channel="0.25845930683698837" sigma-noise="0.34422809656423803" total="0.46644344110145286">
        <stand>1.1327315925264524e-06 1.0657178508693195e-08 0.00011231593975381787 2.5647437870092475e-08 4.3598356225107904e-21 1.714685008914902e-05 0.17965320747304325 1.1231593975381785e-05</stand>
        <channel-parameters>0.08182807441522184 0.00010208343626473818 8.382036681272362e-05 1.7461939645496672e-08 0.12614176672492008 0.1814860268989367 0.1060963656739736</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="0.17537274064913477" sigma-channel="0.23704727921439298" sigma-noise="0.3302689828720116" total="0.44274666773793814">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 0.17450236351810336 3.978098699617897e-05 2.1163421314542424e-23 0.00010013722067180866 2.556428606549944e-05 0.01745023635181033</stand>
        <channel-parameters>0.0818235238901119 0.18326392266947356 0.12613743709732683 5.177233434973432e-05 1.778225278646154e-05 2.7565514342680207e-05 3.708133103420188e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="0.17967229871257953" sigma-channel="0.25842074384203567" sigma-noise="0.3000860077708409" total="0.4348735768385734">
        <stand>1.8972923762574162e-06 2.9864231083505097e-09 3.1390256336894246e-05 7.187090003489863e-09 1.6685790654053643e-21 0.00011534453188301373 0.17967225890910352 3.1390256336894243e-06</stand>
        <channel-parameters>0.08181315400749889 7.911091628713386e-06 2.348151139290012e-05 1.3486456624748396e-08 0.12612198261648608 0.18150759807687442 0.10600059153844359</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="0.2535872444909363" sigma-channel="0.21706921836792195" sigma-noise="0.2990159518136188" total="0.44814738152796435">
        <stand>3.9259272318412704e-07 4.8823001401258855e-09 0.00013358518218323345 1.1749684910017978e-08 7.357783291436355e-21 0.25358720563490644 4.102658133977991e-05 1.3358518218322344e-05</stand>
        <channel-parameters>0.08187205790184235 6.688144037393857e-05 3.754033690810937e-05 0.09312944051551822 0.08808174053517562 4.237254776838831e-05 0.15486935885933586</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="0.1794327231474699" sigma-channel="0.2582494743976428" sigma-noise="0.34422809656423803" total="0.4662422928339017">
        <stand>1.1327315925264524e-06 1.0657178508692677e-08 0.00011233476039137728 2.5647437870095535e-08 8.952913479970716e-21 4.106771927265724e-05 0.17943268292868442 1.123347603913773e-05</stand>
        <channel-parameters>0.08182807441522184 0.00013466207553561131 8.382036681272362e-05 1.7461939645496672e-08 0.12614176672492008 0.18126325256636383 0.10596612695104662</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="0.175372678616894" sigma-channel="0.23684793470392604" sigma-noise="0.3302689828720116" total="0.4426399458093369">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 0.1745022999417293 3.978098699617897e-05 2.593356843480253e-23 9.651239995696044e-05 4.493510412203275e-05 0.01745022999417293</stand>
        <channel-parameters>0.0818235238901119 0.18300599840595327 0.12613743709732683 5.177233434973432e-05 1.778225278646154e-05 4.845272244224212e-05 3.57411278823484e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="0.17943866731140662" sigma-channel="0.2581984697503762" sigma-noise="0.3000860077708409" total="0.43464502432188357">
        <stand>1.8972923762574162e-06 2.9864231083510276e-09 3.130497278519953e-05 7.18709000348374e-09 3.965117994135328e-21 0.00014844808512498364 0.17943860313839544 3.1304972785199554e-06</stand>
        <channel-parameters>0.08181315400749889 5.843601219098943e-05 2.348151139290012e-05 1.3486456624748396e-08 0.12612198261648608 0.18127155552931853 0.10586275220066824</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="1.0152779448432665" sigma-channel="0.6384279468433243" sigma-noise="0.2990159518136188" total="1.2360380609167154">
        <stand>3.9259272318412704e-07 4.882300140125529e-09 0.00012412148160652765 1.1749684910017495e-08 1.872666020985859e-21 1.0152779114598756 0.00022853114024225203 1.2412148160648773e-05</stand>
        <channel-parameters>0.08187205790184238 0.00019513380372674892 3.7540336908109365e-05 0.09312944051551822 0.08808174053517562 0.0002360286024390212 0.6200448601053644</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="0.718282192596912" sigma-channel="0.8538470787320679" sigma-noise="0.34422809656423803" total="1.1676802321377853">
        <stand>1.132731592526452e-06 1.0657178508693342e-08 0.0004492919901955612 2.5647437870089745e-08 3.660108917663379e-21 0.00010446870413185839 0.7182820430756347 4.492919901955612e-05</stand>
        <channel-parameters>0.08182807441522184 0.0004572017039652625 8.382036681272362e-05 1.7461939645496676e-08 0.12614176672492008 0.7256099460968874 0.4241901046115038</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="0.7014908486268311" sigma-channel="0.7479367375128738" sigma-noise="0.3302689828720116" total="1.0773005036088612">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 0.6980093587070959 3.9780986996178975e-05 7.119740247264256e-23 0.00039511165161496594 0.0001313133713467977 0.06980093587070958</stand>
        <channel-parameters>0.0818235238901119 0.7326688042826138 0.12613743709732683 5.177233434973432e-05 1.778225278646154e-05 0.00014159286952006368 0.00014631501940903435</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="0.7183387448208681" sigma-channel="0.8537031153293736" sigma-noise="0.3000860077708409" total="1.1553662508026359">
        <stand>1.8972923762574162e-06 2.986423108350271e-09 0.00012543309900522892 7.1870900034850036e-09 6.674316261621457e-21 0.0005110334573950098 0.7183385519803521 1.2543309900522888e-05</stand>
        <channel-parameters>0.08181315400749889 0.00010743174735826759 2.348151139290012e-05 1.3486456624748394e-08 0.12612198261648602 0.725676328486164 0.4237956071471115</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="1.014906337476585" sigma-channel="0.6382075149279997" sigma-noise="0.2990159518136188" total="1.2356189725800235">
        <stand>3.9259272318412704e-07 4.882300140126047e-09 0.0002882060564221973 1.1749684910019025e-08 1.1906567551393922e-20 1.0149062758917757 0.000202761214288999 2.8820605642215736e-05</stand>
        <channel-parameters>0.08187205790184238 0.0002240905868344179 3.7540336908109365e-05 0.09312944051551822 0.08808174053517562 0.000209413237892834 0.6198178902381558</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="0.7180616719889835" sigma-channel="0.8535930791678755" sigma-noise="0.34422809656423803" total="1.1673588531583372">
        <stand>1.132731592526452e-06 1.0657178508692824e-08 0.0004493108103852195 2.5647437870092805e-08 1.0549725703853269e-20 0.00012838957331536666 0.7180615185312759 4.4931081038521956e-05</stand>
        <channel-parameters>0.08182807441522184 0.0004897803432361356 8.382036681272362e-05 1.7461939645496676e-08 0.12614176672492008 0.7253871717643146 0.4240598658885769</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="0.701490786596109" sigma-channel="0.7476840841449525" sigma-noise="0.3302689828720116" total="1.0771250690658987">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 0.6980092951322349 3.978098699617897e-05 6.785085297780444e-23 0.00039148683090010845 0.00015068418940333101 0.06980092951322348</stand>
        <channel-parameters>0.0818235238901119 0.7324108800190933 0.12613743709732683 5.177233434973432e-05 1.778225278646154e-05 0.0001624800776196256 0.00014497481625716648</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="0.7181051134187428" sigma-channel="0.8534340541936072" sigma-noise="0.3000860077708409" total="1.1550221862957106">
        <stand>1.8972923762574162e-06 2.986423108350788e-09 0.00012534781748314643 7.187090003488064e-09 8.97085519035142e-21 0.0005441370106369797 0.7181048962096438 1.2534781748314644e-05</stand>
        <channel-parameters>0.08181315400749889 0.00015795666792054367 2.348151139290012e-05 1.3486456624748394e-08 0.12612198261648602 0.7254402859386079 0.42365776780933606</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="3.045462218011922" sigma-channel="1.8661167386378676" sigma-noise="0.2990159518136188" total="3.584221302180089">
        <stand>3.9259272318412704e-07 4.88230014012673e-09 0.0005364656819107535 1.174968491001644e-08 3.848496876660759e-21 3.0454620988115275 0.000659823494773503 5.364656819108001e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006143581942880152 3.754033690810938e-05 0.09312944051551823 0.08808174053517566 0.0006814704427708762 1.8599076104488839</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="2.1546260569140485" sigma-channel="2.5257338762140167" sigma-noise="0.34422809656423803" total="3.3376995132953926">
        <stand>1.132731592526452e-06 1.0657178508693056e-08 0.0013478947926874735 2.56474378700916e-08 1.3133331998674478e-20 0.00033732698157908336 2.154625604682546 0.00013478947926874737</stand>
        <channel-parameters>0.08182807441522184 0.0014041837511666606 8.382036681272358e-05 1.7461939645496676e-08 0.12614176672492006 2.17660706395809 1.272440075111585</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="2.104472480124067" sigma-channel="2.2028855063953183" sigma-noise="0.3302689828720116" total="3.064406398461766">
        <stand>1.971205085772368e-06 1.6530036326344513e-05 2.09402801253997 3.978098699617897e-05 8.042231508537699e-23 0.0011817101341301604 0.0004133109320969264 0.20940280125399705</stand>
        <channel-parameters>0.08182352389011191 2.1977484885843213 0.12613743709732683 5.177233434973431e-05 1.778225278646153e-05 0.00044566581665975293 0.0004376048550752714</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="2.1547826025399424" sigma-channel="2.5252924141612207" sigma-noise="0.3000860077708409" total="3.3332028821073663">
        <stand>1.8972923762574158e-06 2.9864231083506677e-09 0.0003762140068335325 7.187090003490109e-09 1.3133331998674478e-20 0.0015662039254269993 2.1547820001703473 3.762140068335323e-05</stand>
        <channel-parameters>0.08181315400749885 0.00037282016263707877 2.348151139290012e-05 1.3486456624748391e-08 0.12612198261648602 2.176792942910935 1.2712489821035589</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="3.045090610637287" sigma-channel="1.8658905242871047" sigma-noise="0.2990159518136188" total="3.5837877748347173">
        <stand>3.9259272318412704e-07 4.882300140126669e-09 0.0007005169321754216 1.174968491001558e-08 1.3523564199454765e-21 3.0450904632434272 0.0006340535688202502 7.005169321754683e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006433149773955709 3.754033690810938e-05 0.09312944051551823 0.08808174053517566 0.0006548550782246894 1.8596806405816761</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="2.1544055363060894" sigma-channel="2.525476300876155" sigma-noise="0.34422809656423803" total="3.337362243391879">
        <stand>1.132731592526452e-06 1.0657178508693337e-08 0.0013479136090548689 2.5647437870091184e-08 1.3779233572379782e-20 0.0003612478507625916 2.154405080138187 0.00013479136090548686</stand>
        <channel-parameters>0.08182807441522184 0.0014367623904375337 8.382036681272358e-05 1.7461939645496676e-08 0.12614176672492006 2.176384289625517 1.272309836388658</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="2.1044724181063206" sigma-channel="2.2026281877278753" sigma-noise="0.3302689828720116" total="3.0642213844614687">
        <stand>1.971205085772368e-06 1.653003632634451e-05 2.0940279489780207 3.978098699617897e-05 7.11448388680116e-23 0.0011780853134151703 0.0004326817501534597 0.20940279489780206</stand>
        <channel-parameters>0.08182352389011191 2.197490564320801 0.12613743709732683 5.177233434973431e-05 1.778225278646153e-05 0.00046655302475931485 0.0004362646519233972</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="2.1545489711377632" sigma-channel="2.5250195651168696" sigma-noise="0.3000860077708409" total="3.3328451337128793">
        <stand>1.8972923762574158e-06 2.986423108350743e-09 0.00037612874263159374 7.187090003489361e-09 1.3563933047811348e-20 0.0015993074786689696 2.1545483443996387 3.761287426315937e-05</stand>
        <channel-parameters>0.08181315400749885 0.0004233450831993549 2.348151139290012e-05 1.3486456624748391e-08 0.12612198261648602 2.176556900363379 1.2711111427657835</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="6.0907386306315185" sigma-channel="3.7228106173372115" sigma-noise="0.2990159518136188" total="7.144636204780813">
        <stand>3.9259272318412704e-07 4.882300140126415e-09 0.0011550132341291086 1.1749684910015795e-08 9.823086433434804e-22 6.090738379839003 0.0013067620265703795 0.00011550132341292023</stand>
        <channel-parameters>0.08187205790184239 0.0012431947801299702 3.754033690810938e-05 0.09312944051551823 0.08808174053517566 0.0013496332032686589 3.7197017359641653</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="4.309141853473726" sigma-channel="5.044621153031304" sigma-noise="0.34422809656423803" total="6.6434478302635975">
        <stand>1.1327315925264524e-06 1.0657178508693122e-08 0.0026957990000098598 2.5647437870092428e-08 1.2487430424969176e-20 0.0006866143977499208 4.309140947092911 0.00026957990000098594</stand>
        <channel-parameters>0.08182807441522183 0.002824656821968758 8.382036681272364e-05 1.7461939645496676e-08 0.12614176672492006 4.353102740749892 2.5448150308617055</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="4.208944928520007" sigma-channel="4.397938984424775" sigma-noise="0.3302689828720116" total="6.0964056888534595">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 4.188055993277174 3.9780986996178975e-05 3.7025803102051995e-22 0.0023616078579025623 0.0008363072732221196 0.4188055993277174</stand>
        <channel-parameters>0.08182352389011188 4.3953680150368815 0.12613743709732683 5.177233434973432e-05 1.778225278646153e-05 0.0009017752373692869 0.0008745396085744772</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="4.309448389281187" sigma-channel="5.043731618125093" sigma-noise="0.3000860077708409" total="6.640830194155909">
        <stand>1.8972923762574158e-06 2.986423108350235e-09 0.0007523853523331579 7.1870900034891486e-09 1.4640435670653516e-20 0.003148959627474983 4.30944717245534 7.523853523331577e-05</stand>
        <channel-parameters>0.08181315400749892 0.0007709027855552956 2.348151139290012e-05 1.3486456624748396e-08 0.12612198261648608 4.353467864548093 2.54242904453823</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="6.090367023233707" sigma-channel="3.722583837250494" sigma-noise="0.2990159518136188" total="7.14420124593997">
        <stand>3.9259272318412704e-07 4.882300140126366e-09 0.0013189519940432408 1.1749684910015653e-08 2.8258193849606973e-22 6.090366744270905 0.0012809921006171265 0.00013189519940433341</stand>
        <channel-parameters>0.08187205790184239 0.00127215156323718 3.754033690810938e-05 0.09312944051551823 0.08808174053517566 0.001323017838722472 3.719474766096957</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="4.308921332865759" sigma-channel="5.044363234668471" sigma-noise="0.34422809656423803" total="6.643108946763166">
        <stand>1.1327315925264524e-06 1.0657178508693148e-08 0.002695817803474825 2.564743787009341e-08 1.420983462151665e-20 0.0007105352669334291 4.308920422548554 0.00026958178034748256</stand>
        <channel-parameters>0.08182807441522183 0.0028572354612396308 8.382036681272364e-05 1.7461939645496676e-08 0.12614176672492006 4.352879966417321 2.544684792138779</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="4.208944866546063" sigma-channel="4.397681215015122" sigma-noise="0.3302689828720116" total="6.096219694168563">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 4.188055929758809 3.9780986996178975e-05 3.0818041395134986e-22 0.002357983037188142 0.0008556780912786528 0.41880559297588094</stand>
        <channel-parameters>0.08182352389011188 4.395110090773361 0.12613743709732683 5.177233434973432e-05 1.778225278646153e-05 0.0009226624454688487 0.0008731994054228603</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="4.3092147578790145" sigma-channel="5.043458405705387" sigma-noise="0.3000860077708409" total="6.640471077541296">
        <stand>1.8972923762574158e-06 2.9864231083503865e-09 0.0007523001465970944 7.187090003491086e-09 1.2056829375832309e-20 0.0031820631807169537 4.309213516684633 7.523001465970945e-05</stand>
        <channel-parameters>0.08181315400749892 0.0008214277061175719 2.348151139290012e-05 1.3486456624748396e-08 0.12612198261648608 4.353231822000537 2.5422912052004545</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="0.17535172404252486" sigma-channel="0.23316560102800218" sigma-noise="0.2990159518136188" total="0.41776185089885803">
        <stand>1.4740688693547855e-06 1.65280609507931e-05 0.17448145406496743 3.977623308108939e-05 5.707531402845654e-23 7.221261951372278e-05 6.679650729301732e-05 0.017448145406496737</stand>
        <channel-parameters>0.08187205790184235 0.177517491978929 0.12708538162805758 4.862840079456861e-07 5.2465854327758744e-05 6.898791231455941e-05 4.408394627068989e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="0.17965327605530612" sigma-channel="0.25888714983702593" sigma-noise="0.34422809656423803" total="0.4666806599939418">
        <stand>1.6784058334322176e-06 1.895737257003791e-09 2.013888435040508e-05 4.562258526248211e-09 6.656374551240753e-21 0.0001556586143484329 0.17965320747304325 2.0138884350405068e-06</stand>
        <channel-parameters>0.08182807441522184 1.8823034619279294e-06 1.4910268429204577e-05 0.12701613079091895 8.022946950542757e-09 0.1814860268989367 0.10609640390568857</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="0.25399278661033264" sigma-channel="0.17906294803302458" sigma-noise="0.3302689828720116" total="0.453490326308812">
        <stand>2.443933953840588e-07 6.403826679275467e-09 0.0001496571702360841 1.541137241471583e-08 4.3436066095809795e-21 0.2539927407924249 2.556428606548387e-05 1.4965717023608053e-05</stand>
        <channel-parameters>0.0818235238901119 7.99478925145918e-05 4.8866334531393997e-05 0.08866691447179466 0.09306751419866015 2.7565514342663422e-05 0.09404816232108867</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="0.1796722848659555" sigma-channel="0.2588489754893329" sigma-noise="0.3000860077708409" total="0.4351281812531469">
        <stand>2.3315738526839853e-06 8.590315064892629e-09 9.052094256607836e-05 2.0673349116895997e-08 6.261656922865291e-21 3.2342463432132e-05 0.17967225890910352 9.052094256607838e-06</stand>
        <channel-parameters>0.08181315400749889 9.893517294728544e-05 6.754353745148769e-05 0.12699707542017719 1.5638943173781254e-09 0.18150759807687442 0.10600056730041708</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="0.17535176718395043" sigma-channel="0.23298697394328233" sigma-noise="0.2990159518136188" total="0.41766219809887806">
        <stand>1.4740688693547855e-06 1.65280609507931e-05 0.17448150253582018 3.977623308108938e-05 2.590509648229409e-23 7.771374770944202e-05 4.1026581339764376e-05 0.017448150253582005</stand>
        <channel-parameters>0.08187205790184235 0.17728281117681544 0.12708538162805758 4.862840079456861e-07 5.2465854327758744e-05 4.23725477683723e-05 4.745025302552065e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="0.17943276614800155" sigma-channel="0.25867765625996486" sigma-noise="0.34422809656423803" total="0.46647961357374484">
        <stand>1.6784058334322176e-06 1.895737257003791e-09 2.0244687458603127e-05 4.562258526248211e-09 8.952913479970716e-21 0.00017160353930875829 0.17943268292868442 2.0244687458603105e-06</stand>
        <channel-parameters>0.08182807441522184 4.023083997300154e-05 1.4910268429204577e-05 0.12701613079091895 8.022946950542757e-09 0.18126325256636383 0.10596617400272389</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="0.2536139705556465" sigma-channel="0.17898932231006992" sigma-noise="0.3302689828720116" total="0.4532491859996348">
        <stand>2.443933953840588e-07 6.403826679274691e-09 1.4450920899584535e-05 1.541137241471583e-08 2.494712478789475e-22 0.253613966158923 4.4935104122017204e-05 1.4450920899588099e-06</stand>
        <channel-parameters>0.0818235238901119 6.194708255336855e-05 4.8866334531393997e-05 0.08866691447179466 0.09306751419866015 4.845272244222537e-05 0.09390791204754809</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="0.1794386360192936" sigma-channel="0.25862705964986116" sigma-noise="0.3000860077708409" total="0.43489974952790966">
        <stand>2.3315738526839853e-06 8.590315064892629e-09 9.049129373857678e-05 2.0673349116899058e-08 3.965117994135328e-21 5.936504220583042e-05 0.17943860313839544 9.049129373857678e-06</stand>
        <channel-parameters>0.08181315400749889 9.190936072267295e-05 6.754353745148769e-05 0.12699707542017719 1.5638943173781254e-09 0.18127155552931853 0.10586272618689298</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="0.701406939164829" sigma-channel="0.7256399819039149" sigma-noise="0.2990159518136188" total="1.0525852065676642">
        <stand>1.4740688693547855e-06 1.65280609507931e-05 0.6979258889667255 3.977623308108939e-05 9.913495833400065e-23 0.00029710217034848964 0.00022853114024218993 0.06979258889667253</stand>
        <channel-parameters>0.08187205790184238 0.7097179467125455 0.1270853816280576 4.862840079456863e-07 5.2465854327758744e-05 0.00023602860243895706 0.00018138524521500634</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="0.7182823386503041" sigma-channel="0.8539766480337141" sigma-noise="0.34422809656423803" total="1.1677750707512498">
        <stand>1.6784058334322176e-06 1.8957372570038105e-09 8.071424332288974e-05 4.5622585262452235e-09 3.660108917663379e-21 0.0006465518448342197 0.7182820430756347 8.07142433228897e-06</stand>
        <channel-parameters>0.08182807441522184 6.505201861432213e-05 1.491026842920458e-05 0.12701613079091895 8.022946950542757e-09 0.7256099460968874 0.42419027076830734</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="1.0154028714954288" sigma-channel="0.40568614890455656" sigma-noise="0.3302689828720116" total="1.1422354590457633">
        <stand>2.443933953840588e-07 6.403826679274721e-09 0.000352464591485667 1.5411372414720302e-08 3.595192865944137e-21 1.015402801219447 0.0001313133713467355 3.5246459148565266e-05</stand>
        <channel-parameters>0.0818235238901119 0.000292790355116546 4.886633453139401e-05 0.08866691447179466 0.09306751419866015 0.0001415928695199966 0.3759822738740439</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="0.7183386642226056" sigma-channel="0.8538328690121759" sigma-noise="0.3000860077708409" total="1.1554620793355885">
        <stand>2.3315738526839853e-06 8.590315064891304e-09 0.00036203929667026386 2.0673349116900266e-08 4.377777332891493e-21 0.00016990372188907562 0.7183385519803521 3.620392966702638e-05</stand>
        <channel-parameters>0.08181315400749889 0.00038520197345222307 6.754353745148772e-05 0.1269970754201772 1.5638943173781258e-09 0.725676328486164 0.4237955075313822</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="0.7014069823050965" sigma-channel="0.7254104448072877" sigma-noise="0.2990159518136188" total="1.0524270082532343">
        <stand>1.4740688693547855e-06 1.65280609507931e-05 0.6979259374364246 3.977623308108939e-05 1.2962184901996055e-22 0.0003026032985441715 0.00020276121428893692 0.06979259374364245</stand>
        <channel-parameters>0.08187205790184238 0.709483265910432 0.1270853816280576 4.862840079456863e-07 5.2465854327758744e-05 0.00020941323789276984 0.0001847515519698345</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="0.7180618287427811" sigma-channel="0.8537226770893093" sigma-noise="0.34422809656423803" total="1.1674537171717783">
        <stand>1.6784058334322176e-06 1.8957372570027757e-09 8.082004391314287e-05 4.5622585262452235e-09 8.253186775123305e-21 0.000662496769794545 0.7180615185312759 8.082004391314288e-06</stand>
        <channel-parameters>0.08182807441522184 0.00010340055512539572 1.491026842920458e-05 0.12701613079091895 8.022946950542757e-09 0.7253871717643146 0.4240600408653426</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="1.0150240554228107" sigma-channel="0.4055561662507078" sigma-noise="0.3302689828720116" total="1.1418525465743177">
        <stand>2.443933953840588e-07 6.40382667927498e-09 0.00018836040586033136 1.541137241471571e-08 1.0184040706435644e-20 1.0150240265859451 0.0001506841894032689 1.88360405860317e-05</stand>
        <channel-parameters>0.0818235238901119 0.0002747895451552935 4.886633453139401e-05 0.08866691447179466 0.09306751419866015 0.00016248007761955854 0.3758420236005033</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="0.7181050153753025" sigma-channel="0.8535638369158955" sigma-noise="0.3000860077708409" total="1.1551180237783454">
        <stand>2.3315738526839853e-06 8.590315064891822e-09 0.00036200964854835694 2.0673349116900266e-08 8.97085519035142e-21 0.00019692630066277407 0.7181048962096438 3.6200964854835696e-05</stand>
        <channel-parameters>0.08181315400749889 0.00037817616122761056 6.754353745148772e-05 0.1269970754201772 1.5638943173781258e-09 0.7254402859386079 0.42365766641785807</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="2.1042208567787246" sigma-channel="2.1342800383290284" sigma-noise="0.2990159518136188" total="3.0120270974131946">
        <stand>1.4740688693547853e-06 1.65280609507931e-05 2.093777715374797 3.977623308108938e-05 4.768570212121176e-22 0.0008968076392410178 0.0006598234947733166 0.20937777153747972</stand>
        <channel-parameters>0.08187205790184236 2.1289191593355237 0.12708538162805758 4.86284007945686e-07 5.2465854327758744e-05 0.0006814704427706837 0.0005475220423999028</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="2.1546265059171623" sigma-channel="2.525777569899218" sigma-noise="0.34422809656423803" total="3.337732867542134">
        <stand>1.678405833432217e-06 1.8957372570036413e-09 0.0002422485413026414 4.562258526246886e-09 1.5071036719790386e-20 0.001955600459462984 2.154625604682546 2.422485413026415e-05</stand>
        <channel-parameters>0.08182807441522184 0.00023350459235403997 1.4910268429204584e-05 0.127016130790919 8.022946950542757e-09 2.17660706395809 1.2724405824019571</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="3.045829789365691" sigma-channel="1.1380540745513112" sigma-noise="0.3302689828720116" total="3.2682294569747707">
        <stand>2.4439339538405883e-07 6.403826679274206e-09 0.0008932729245647481 1.5411372414719323e-08 2.388122249198649e-21 3.045829629024838 0.00041331093209673986 8.932729245647055e-05</stand>
        <channel-parameters>0.08182352389011191 0.0008603702553882962 4.886633453139398e-05 0.08866691447179469 0.0930675141986602 0.00044566581665955165 1.127806571348591</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="2.1547823434700337" sigma-channel="2.525336353756742" sigma-noise="0.3000860077708409" total="3.3332360041550384">
        <stand>2.3315738526839853e-06 8.590315064891622e-09 0.0010860882388782102 2.0673349116898453e-08 1.270273094953761e-20 0.0005367337444409255 2.1547820001703473 0.00010860882388782107</stand>
        <channel-parameters>0.08181315400749885 0.0011485801081320564 6.754353745148773e-05 0.12699707542017727 1.563894317378125e-09 2.176792942910935 1.2712486814806223</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="2.1042208999090994" sigma-channel="2.1340459395954285" sigma-noise="0.2990159518136188" total="3.011861253005689">
        <stand>1.4740688693547853e-06 1.6528060950793103e-05 2.0937777638346526 3.977623308108939e-05 4.366458636694291e-22 0.0009023087674368398 0.0006340535688200637 0.20937777638346525</stand>
        <channel-parameters>0.08187205790184236 2.1286844785334096 0.12708538162805758 4.86284007945686e-07 5.2465854327758744e-05 0.0006548550782244967 0.0005508883491545361</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="2.154405996009624" sigma-channel="2.5255199889478037" sigma-noise="0.34422809656423803" total="3.3373956002669765">
        <stand>1.678405833432217e-06 1.89573725700322e-09 0.00024235432040545633 4.562258526247141e-09 1.3779233572379782e-20 0.00197154538442331 2.154405080138187 2.423543204054564e-05</stand>
        <channel-parameters>0.08182807441522184 0.00027185312886511364 1.4910268429204584e-05 0.127016130790919 8.022946950542757e-09 2.176384289625517 1.2723103524989925</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="3.0454509733009147" sigma-channel="1.137915082207687" sigma-noise="0.3302689828720116" total="3.2678280196703327">
        <stand>2.4439339538405883e-07 6.403826679274049e-09 0.0007292020674732467 1.5411372414718102e-08 1.674939261565711e-21 3.045450854391336 0.0004326817501532732 7.29202067473204e-05</stand>
        <channel-parameters>0.08182352389011191 0.000842369445427151 4.886633453139398e-05 0.08866691447179469 0.0930675141986602 0.00046655302475911374 1.1276663210750504</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="2.1545486946226955" sigma-channel="2.525063497431394" sigma-noise="0.3000860077708409" total="3.332878238943131">
        <stand>2.3315738526839853e-06 8.590315064891883e-09 0.0010860585967776514 2.0673349116899266e-08 1.2272129900400742e-20 0.0005637563232146239 2.1545483443996387 0.00010860585967776521</stand>
        <channel-parameters>0.08181315400749885 0.001141554295907444 6.754353745148773e-05 0.12699707542017727 1.563894317378125e-09 2.176556900363379 1.2711108403670988</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="4.208441734415401" sigma-channel="4.260404286445397" sigma-noise="0.2990159518136188" total="5.995951722234813">
        <stand>1.4740688693547853e-06 1.6528060950793103e-05 4.1875554549961365 3.9776233081089395e-05 5.544409016474225e-22 0.0017963658425799171 0.0013067620265700066 0.4187555454996137</stand>
        <channel-parameters>0.08187205790184239 4.257720978269989 0.1270853816280576 4.862840079456861e-07 5.246585432775873e-05 0.0013496332032682738 0.0010967272381771482</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="4.30914275685689" sigma-channel="5.0446428383931226" sigma-noise="0.34422809656423803" total="6.643464882754138">
        <stand>1.6784058334322182e-06 1.8957372570032637e-09 0.00048455000842318727 4.562258526246732e-09 1.2918031474106045e-20 0.00391917338140613 4.309140947092911 4.8455000842318744e-05</stand>
        <channel-parameters>0.08182807441522183 0.00048618345296361687 1.4910268429204577e-05 0.12701613079091895 8.022946950542753e-09 4.353102740749892 2.5448160498524315</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="6.091470168988154" sigma-channel="2.26068496759037" sigma-noise="0.3302689828720116" total="6.505826845483129">
        <stand>2.443933953840588e-07 6.403826679274281e-09 0.0017044541686862525 1.5411372414717384e-08 1.2720392320693615e-23 6.091469870732926 0.0008363072732217464 0.00017044541686861666</stand>
        <channel-parameters>0.08182352389011188 0.0017117401057960121 4.8866334531394024e-05 0.08866691447179462 0.09306751419866016 0.0009017752373688845 2.2555430175604108</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="4.309447862450677" sigma-channel="5.043753735772026" sigma-noise="0.3000860077708409" total="6.640846650718175">
        <stand>2.3315738526839857e-06 8.590315064891765e-09 0.002172161646543311 2.067334911689659e-08 1.2918031474106045e-20 0.0010869787782686994 4.30944717245534 0.00021721616465433108</stand>
        <channel-parameters>0.08181315400749892 0.0022936473101518064 6.754353745148769e-05 0.12699707542017719 1.5638943173781258e-09 4.353467864548093 2.5424284424044834</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="4.208441777512382" sigma-channel="4.26016974597847" sigma-noise="0.2990159518136188" total="5.995785102778521">
        <stand>1.4740688693547853e-06 1.6528060950793103e-05 4.187555503422764 3.977623308108939e-05 4.921004665550976e-22 0.0018018669707757552 0.001280992100616754 0.41875555034227624</stand>
        <channel-parameters>0.08187205790184239 4.257486297467875 0.1270853816280576 4.862840079456861e-07 5.246585432775873e-05 0.0013230178387220871 0.001100093544931795</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="4.3089222469493444" sigma-channel="5.044384911055943" sigma-noise="0.34422809656423803" total="6.64312599937771">
        <stand>1.6784058334322182e-06 1.895737257003436e-09 0.0004846557149930081 4.562258526246732e-09 1.5071036719790386e-20 0.003935118306366457 4.308920422548554 4.846557149930084e-05</stand>
        <channel-parameters>0.08182807441522183 0.0005245319894746903 1.4910268429204577e-05 0.12701613079091895 8.022946950542753e-09 4.352879966417321 2.544685819949467</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="6.091091352953539" sigma-channel="2.2605450312070423" sigma-noise="0.3302689828720116" total="6.505423530346624">
        <stand>2.443933953840588e-07 6.403826679274353e-09 0.0015404958153897369 1.541137241471968e-08 1.2184243553457768e-22 6.091091096099425 0.0008556780912782798 0.00015404958153896522</stand>
        <channel-parameters>0.08182352389011188 0.0016937392958348825 4.8866334531394024e-05 0.08866691447179462 0.09306751419866016 0.0009226624454684465 2.255402767286871</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="4.309214213603346" sigma-channel="5.043480512505663" sigma-noise="0.3000860077708409" total="6.640487514543291">
        <stand>2.3315738526839857e-06 8.590315064891813e-09 0.0021721320247684137 2.0673349116897453e-08 1.3779233572379782e-20 0.0011140013570423983 4.309213516684633 0.00021721320247684135</stand>
        <channel-parameters>0.08181315400749892 0.0022866214979271947 6.754353745148769e-05 0.12699707542017719 1.5638943173781258e-09 4.353231822000537 2.5422906012909583</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="0.19980367821866707" sigma-channel="0.23129115479261103" sigma-noise="0.2990159518136188" total="0.4275834977568856">
        <stand>2.3406312508501e-06 8.2699828469448e-06 0.08726268619041275 1.9902441446460353e-05 8.082740526506629e-21 0.12694873040396706 0.12694331429174632 0.008726268619041275</stand>
        <channel-parameters>0.08187205790184235 0.08882440244798984 0.0635884590025691 0.019327093691477885 0.10626040376718697 0.13110796642198144 0.07749315462039774</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="0.21839243824512805" sigma-channel="0.2265159695274186" sigma-noise="0.34422809656423803" total="0.46636651251760874">
        <stand>5.219190003698992e-07 1.16872309984464e-05 0.12343645449620644 2.812634982716651e-05 6.996916624443234e-22 0.17973961020526208 6.925588212964193e-05 0.012343645449620645</stand>
        <channel-parameters>0.08182807441522184 0.12991138159035562 0.09192188988067762 0.06351835250712647 0.06312836864487041 6.996242963808895e-05 0.10614741096592575</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="0.19983511970332796" sigma-channel="0.22775142094722597" sigma-noise="0.3302689828720116" total="0.44819904714048314">
        <stand>2.2236879033218008e-06 8.25952046164695e-06 0.08715197924132745 1.9877262795593178e-05 1.345628278552713e-21 0.12697186607194205 0.12704643900654833 0.008715197924132742</stand>
        <channel-parameters>0.0818235238901119 0.09157354116050154 0.06302676667592476 0.10708094307741199 0.01924019440767235 0.13699191237527858 0.047055673578860806</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="0.21836249009797098" sigma-channel="0.22648682816884289" sigma-noise="0.3000860077708409" total="0.4347758876428298">
        <stand>1.2260315354298836e-06 1.1697122595289552e-05 0.12354083592903108 2.815015482539037e-05 8.042932356599445e-22 0.17963075787487806 7.384349765757284e-05 0.012354083592903107</stand>
        <channel-parameters>0.08181315400749889 0.13003197206311937 0.09197160198681384 0.0634519002367515 0.06307709465188326 7.459780366095375e-05 0.1059760952124292</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="0.19962020107743486" sigma-channel="0.23109582559123104" sigma-noise="0.2990159518136188" total="0.4273921439648752">
        <stand>2.3406312508501e-06 8.2699828469448e-06 0.08734471980681002 1.9902441446460353e-05 8.082740526506629e-21 0.12679143310996813 0.12675474594359848 0.008734471980681</stand>
        <channel-parameters>0.08187205790184235 0.08870352595960859 0.0635884590025691 0.019327093691477885 0.10626040376718697 0.13091321167814043 0.07737803404979546</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="0.21816104111825052" sigma-channel="0.22634867597896063" sigma-noise="0.34422809656423803" total="0.4661769464950684">
        <stand>5.219190003698992e-07 1.1687230998446396e-05 0.12332030053459651 2.812634982716651e-05 6.996916624443234e-22 0.17953901855797516 6.526791001805052e-05 0.01233203005345965</stand>
        <channel-parameters>0.08182807441522184 0.12971638780462372 0.09192188988067762 0.06351835250712647 0.06312836864487041 6.593377229265811e-05 0.10602894826586705</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="0.1996429153196007" sigma-channel="0.22755898954877188" sigma-noise="0.3302689828720116" total="0.448015611791688">
        <stand>2.2236879033218008e-06 8.25952046164695e-06 0.08723402429100038 1.987726279559317e-05 8.235245064742603e-21 0.12680366198360504 0.12685523927943998 0.008723402429100037</stand>
        <channel-parameters>0.0818235238901119 0.09143960217947462 0.06302676667592476 0.10708094307741199 0.01924019440767235 0.1367857451149679 0.04698485905534224</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="0.21810146759873325" sigma-channel="0.2263079906261571" sigma-noise="0.3000860077708409" total="0.4345516872016622">
        <stand>1.2260315354298836e-06 1.1697122595289552e-05 0.12342476402337996 2.8150154825390372e-05 3.788784621799982e-21 0.17939406161693583 0.00010390656366540702 0.012342476402337996</stand>
        <channel-parameters>0.08181315400749889 0.12983415509463012 0.09197160198681384 0.0634519002367515 0.06307709465188326 0.00010496796172007321 0.10583646120211326</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="0.7989394147182376" sigma-channel="0.7205674018587116" sigma-noise="0.2990159518136188" total="1.116661143073734">
        <stand>2.3406312508501e-06 8.269982846944801e-06 0.3491737961623815 1.9902441446460353e-05 2.117121824922935e-21 0.5075589756748699 0.5074904046447635 0.03491737961623813</stand>
        <channel-parameters>0.08187205790184238 0.35511629505938747 0.06358845900256911 0.019327093691477885 0.10626040376718691 0.5241397335721643 0.3097999376256875</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="0.8732226478118695" sigma-channel="0.687763326604732" sigma-noise="0.34422809656423803" total="1.1636275901413726">
        <stand>5.219190003698991e-07 1.16872309984464e-05 0.4935715856602716 2.812634982716651e-05 1.7943112076826332e-21 0.7186575533501177 0.00027104157035118053 0.04935715856602715</stand>
        <channel-parameters>0.08182807441522184 0.5193530356828246 0.09192188988067762 0.06351835250712647 0.06312836864487038 0.0002738067325342095 0.424411949813615</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="0.799052086833833" sigma-channel="0.7013171727899414" sigma-noise="0.3302689828720116" total="1.1132868522402">
        <stand>2.2236879033218008e-06 8.25952046164695e-06 0.3487309855160897 1.9877262795593168e-05 7.894352567509249e-22 0.5076351581552627 0.5078989564355308 0.03487309855160897</stand>
        <channel-parameters>0.0818235238901119 0.3660932561704657 0.06302676667592477 0.10708094307741199 0.01924019440767235 0.5476583986106484 0.1881164725301654</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="0.8730584126960979" sigma-channel="0.6876765089329374" sigma-noise="0.3000860077708409" total="1.1511653160938542">
        <stand>1.2260315354298836e-06 1.1697122595289552e-05 0.4939892344764848 2.815015482539037e-05 1.375904914820149e-21 0.718167987112599 0.00034046858964204273 0.049398923447648464</stand>
        <channel-parameters>0.08181315400749889 0.5198311627997437 0.09197160198681384 0.06345190023675151 0.06307709465188326 0.0003439464517324942 0.42369492983424295</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="0.7987559366960033" sigma-channel="0.720316673347901" sigma-noise="0.2990159518136188" total="1.1163680825557045">
        <stand>2.3406312508501e-06 8.2699828469448e-06 0.3492558278265097 1.9902441446460353e-05 9.365572818726882e-21 0.5074016783808708 0.5073018362966156 0.03492558278265096</stand>
        <channel-parameters>0.08187205790184238 0.35499541857100625 0.06358845900256911 0.019327093691477885 0.10626040376718691 0.5239449788283234 0.3096848170550852</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="0.8729912522607899" sigma-channel="0.687542979084461" sigma-noise="0.34422809656423803" total="1.1633237112155999">
        <stand>5.219190003698991e-07 1.1687230998446396e-05 0.49345543446294043 2.81263498271665e-05 1.7943112076826332e-21 0.7184569617028309 0.0002670535982395893 0.04934554344629402</stand>
        <channel-parameters>0.08182807441522184 0.5191580418970927 0.09192188988067762 0.06351835250712647 0.06312836864487038 0.0002697780751887788 0.42429348711355624</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="0.7988598815685787" sigma-channel="0.7010672669394762" sigma-noise="0.3302689828720116" total="1.1129914753496828">
        <stand>2.2236879033218008e-06 8.25952046164695e-06 0.34881302861322167 1.987726279559317e-05 1.5071036719790386e-21 0.5074669540669257 0.5077077567084225 0.034881302861322155</stand>
        <channel-parameters>0.0818235238901119 0.3659593171894389 0.06302676667592477 0.10708094307741199 0.01924019440767235 0.5474522313503376 0.1880456580066468</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="0.8727973917715698" sigma-channel="0.6874409604375169" sigma-noise="0.3000860077708409" total="1.1508266477755682">
        <stand>1.2260315354298836e-06 1.1697122595289552e-05 0.49387316533315945 2.8150154825390372e-05 1.375904914820149e-21 0.7179312908546569 0.0003705316556498769 0.049387316533315934</stand>
        <channel-parameters>0.08181315400749889 0.5196333458312543 0.09197160198681384 0.06345190023675151 0.06307709465188326 0.0003743166097916137 0.42355529582392704</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="2.3966347550758034" sigma-channel="2.119571134524399" sigma-noise="0.2990159518136188" total="3.2133861397263335">
        <stand>2.3406312508501006e-06 8.269982846944798e-06 1.0476034284813316 1.990244144646035e-05 1.3671583310095564e-20 1.5225196297306103 1.5222826455861425 0.10476034284813314</stand>
        <channel-parameters>0.08187205790184236 1.0652280086897807 0.0635884590025691 0.01932709369147789 0.10626040376718689 1.572224445972651 0.9292846923064602</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="2.6194365396060966" sigma-channel="2.017655665265322" sigma-noise="0.34422809656423803" total="3.32428566026824">
        <stand>5.219190003698989e-07 1.1687230998446396e-05 1.4805985939886923 2.812634982716651e-05 1.2451266664983072e-21 2.155772068403067 0.0008091367389419505 0.1480598593988692</stand>
        <channel-parameters>0.08182807441522184 1.5578641132627424 0.09192188988067762 0.06351835250712644 0.06312836864487037 0.0008173915402571978 1.2731173867407861</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="2.3969640436488224" sigma-channel="2.0604680686336696" sigma-noise="0.3302689828720116" total="3.178056464169822">
        <stand>2.2236879033218008e-06 8.259520461646948e-06 1.046275007976621 1.987726279559317e-05 9.042622031874231e-21 1.5227372703774509 1.523505669579484 0.10462750079766207</stand>
        <channel-parameters>0.08182352389011191 1.0981458295303708 0.06302676667592476 0.10708094307741195 0.01924019440767235 1.6427690285716336 0.5642786030669774</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="2.6189142080885466" sigma-channel="2.0173900809598977" sigma-noise="0.3000860077708409" total="3.31943157485484">
        <stand>1.2260315354298833e-06 1.1697122595289552e-05 1.4818516224996703 2.8150154825390365e-05 2.0756316196675596e-21 2.1542672650798544 0.0010514688349339623 0.14818516224996703</stand>
        <channel-parameters>0.08181315400749885 1.559295671430741 0.09197160198681391 0.0634519002367515 0.06307709465188326 0.0010622095132566017 1.2709451554924127</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="2.396451269696672" sigma-channel="2.1193154513082213" sigma-noise="0.2990159518136188" total="3.213080641630951">
        <stand>2.3406312508501006e-06 8.2699828469448e-06 1.0476854434853418 1.990244144646035e-05 9.580873343295317e-21 1.5223623324366116 1.522094077237995 0.10476854434853414</stand>
        <channel-parameters>0.08187205790184236 1.0651071322014003 0.0635884590025691 0.01932709369147789 0.10626040376718689 1.572029691228811 0.9291695717358582</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="2.6192051575219533" sigma-channel="2.017430357552655" sigma-noise="0.34422809656423803" total="3.323966589367118">
        <stand>5.219190003698989e-07 1.1687230998446396e-05 1.4804824663809428 2.8126349827166507e-05 8.204127410801072e-22 2.15557147675578 0.000805148766830359 0.14804824663809424</stand>
        <channel-parameters>0.08182807441522184 1.5576691194770105 0.09192188988067762 0.06351835250712644 0.06312836864487037 0.0008133628829117669 1.2729989240407273</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="2.396771831035874" sigma-channel="2.0602129185185447" sigma-noise="0.3302689828720116" total="3.1777460692643564">
        <stand>2.2236879033218008e-06 8.259520461646948e-06 1.046357034411313 1.987726279559317e-05 9.365572818726882e-21 1.5225690662891143 1.5233144698523757 0.10463570344113128</stand>
        <channel-parameters>0.08182352389011191 1.0980118905493437 0.06302676667592476 0.10708094307741195 0.01924019440767235 1.6425628613113241 0.5642077885434589</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="2.6186532006354977" sigma-channel="2.0171492305237546" sigma-noise="0.3000860077708409" total="3.3190792722471922">
        <stand>1.2260315354298833e-06 1.1697122595289552e-05 1.4817355769292622 2.8150154825390362e-05 5.887123718668119e-22 2.154030568821913 0.0010815319009417964 0.14817355769292623</stand>
        <channel-parameters>0.08181315400749885 1.5590978544622525 0.09197160198681391 0.0634519002367515 0.06307709465188326 0.0010925796713157215 1.2708055214820972</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="4.793177777114328" sigma-channel="4.231076613334692" sigma-noise="0.2990159518136188" total="6.400466627549074">
        <stand>2.3406312508501e-06 8.269982846944803e-06 2.0952478925836147 1.9902441446460343e-05 1.0334425179284836e-20 3.044960610814222 3.0444710069982115 0.20952478925836135</stand>
        <channel-parameters>0.08187205790184239 2.130395579135372 0.06358845900256907 0.01932709369147789 0.10626040376718696 3.1443515145733834 1.858511824327619</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="5.238757365150722" sigma-channel="4.026578279426398" sigma-noise="0.34422809656423803" total="6.616373958123409">
        <stand>5.219190003698992e-07 1.1687230998446398e-05 2.9611390843590155 2.81263498271665e-05 9.966059438031031e-22 4.31144384098249 0.001616279491828105 0.2961139084359015</stand>
        <channel-parameters>0.08182807441522183 3.1156307296326182 0.09192188988067759 0.06351835250712647 0.06312836864487037 0.0016327687518416796 2.5461755421315426</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="4.793831990529113" sigma-channel="4.112608816629816" sigma-noise="0.3302689828720116" total="6.324828379734024">
        <stand>2.2236879033218008e-06 8.25952046164695e-06 2.092591057293453 1.9877262795593168e-05 8.827321507305798e-21 3.0453904387107333 3.0469157392954136 0.20925910572934525</stand>
        <channel-parameters>0.08182352389011188 2.1962246895702275 0.06302676667592477 0.10708094307741198 0.01924019440767235 3.2854349735131123 1.1285217988721958</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="5.237697889274372" sigma-channel="4.026041243708626" sigma-noise="0.3000860077708409" total="6.613058209891393">
        <stand>1.226031535429884e-06 1.1697122595289552e-05 2.963645182427768 2.815015482539037e-05 3.364070696381782e-23 4.308416182030738 0.002117969202871841 0.29636451824277676</stand>
        <channel-parameters>0.08181315400749892 3.1184924343772384 0.09197160198681384 0.0634519002367515 0.06307709465188321 0.0021396041055427636 2.541820493979668</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="4.792994266904953" sigma-channel="4.230820450408785" sigma-noise="0.2990159518136188" total="6.400159862504994">
        <stand>2.3406312508501e-06 8.2699828469448e-06 2.0953298513497325 1.990244144646035e-05 7.104917310758325e-21 3.0448033135202226 3.0442824386500624 0.20953298513497318</stand>
        <channel-parameters>0.08187205790184239 2.130274702646991 0.06358845900256907 0.01932709369147789 0.10626040376718696 3.144156759829541 1.858396703757017</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="5.2385260285260165" sigma-channel="4.026352489331258" sigma-noise="0.34422809656423803" total="6.616053378136607">
        <stand>5.219190003698992e-07 1.1687230998446396e-05 2.9610230363802557 2.812634982716651e-05 4.835851626048813e-22 4.311243249335203 0.0016122915197165138 0.2961023036380256</stand>
        <channel-parameters>0.08182807441522183 3.1154357358468863 0.09192188988067759 0.06351835250712647 0.06312836864487037 0.0016287400944962492 2.546057079431484</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="4.793639753117305" sigma-channel="4.112353157763176" sigma-noise="0.3302689828720116" total="6.324516438264558">
        <stand>2.2236879033218008e-06 8.259520461646948e-06 2.0926730274824146 1.987726279559317e-05 1.0334425179284836e-20 3.045222234622397 3.046724539568306 0.2092673027482414</stand>
        <channel-parameters>0.08182352389011188 2.1960907505892004 0.06302676667592477 0.10708094307741198 0.01924019440767235 3.285228806252803 1.1284509843486774</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="5.237436927296412" sigma-channel="4.025799877656275" sigma-noise="0.3000860077708409" total="6.612704577886812">
        <stand>1.226031535429884e-06 1.1697122595289553e-05 2.9635292164300973 2.8150154825390372e-05 2.0857238317567054e-22 4.308179485772797 0.0021480322688796753 0.2963529216430096</stand>
        <channel-parameters>0.08181315400749892 3.118294617408749 0.09197160198681384 0.0634519002367515 0.06307709465188321 0.002169974263601883 2.5416808599693526</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="0.23681986864818547" sigma-channel="0.23129847132096912" sigma-noise="0.2990159518136188" total="0.4460865078221548">
        <stand>8.66562381495315e-07 8.2580781038483e-06 0.08723584355270254 1.9873791634629036e-05 1.1787703720121766e-20 0.17962708078986886 0.12701011079903937 0.008723584355270255</stand>
        <channel-parameters>0.08187205790184235 0.08870564513936446 0.06349692262548853 0.019327579975485835 0.10631286962151472 0.131176954334296 0.07753723856666844</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="0.21835671864112555" sigma-channel="0.2702001790051825" sigma-noise="0.34422809656423803" total="0.4890611166044493">
        <stand>2.200324833802117e-06 1.1689126735703406e-05 0.12339856088822805 2.813091208569276e-05 3.059061619909834e-21 0.0001221919157299004 0.17972246335517295 0.012339856088822803</stand>
        <channel-parameters>0.08182807441522184 0.129923785834949 0.09193680014910684 0.06349777828379247 0.06312836062192344 0.18155598932857483 5.10070602371854e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="0.23676647906366963" sigma-channel="0.23023315513468795" sigma-noise="0.3302689828720116" total="0.4670581038573183">
        <stand>2.4680812987058604e-06 8.265924288326225e-06 0.08720264349619625 1.9892674168007883e-05 2.8437610953414e-21 0.17952918167869447 0.12707200329261384 0.008720264349619623</stand>
        <channel-parameters>0.0818235238901119 0.09164579641522907 0.06307563301045616 0.018414028605617357 0.11230770860633253 0.13701947788962124 0.04699248874222786</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="0.21837253143431246" sigma-channel="0.27021319535067506" sigma-noise="0.3000860077708409" total="0.45907880095523146">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 0.12339222170401978 2.8129481476273467e-05 3.812613455899353e-21 5.869132545413303e-05 0.1797461024067611 0.01233922217040198</stand>
        <channel-parameters>0.08181315400749889 0.12994852441531077 0.0919040584493624 0.06354517518342566 0.06307709621577753 0.18158219588053534 2.4472087987880852e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="0.2364653651091903" sigma-channel="0.23108226001995563" sigma-noise="0.2990159518136188" total="0.4457862932293426">
        <stand>8.66562381495315e-07 8.2580781038483e-06 0.08711978120181083 1.987379163462904e-05 2.6015480052019117e-21 0.17936818464458656 0.1267957725249383 0.008711978120181079</stand>
        <channel-parameters>0.08187205790184235 0.08856672960878148 0.06349692262548853 0.019327579975485835 0.10631286962151472 0.13095558422590886 0.077425484302821</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="0.2181719340667467" sigma-channel="0.2699623938895591" sigma-noise="0.34422809656423803" total="0.488847286371976">
        <stand>2.200324833802117e-06 1.1689126735703403e-05 0.12339847276593231 2.813091208569276e-05 5.355600548639798e-21 0.00015038128910639214 0.17949795083870246 0.012339847276593228</stand>
        <channel-parameters>0.08182807441522184 0.12974609670346532 0.09193680014910684 0.06349777828379247 0.06312836062192344 0.18132918633865647 6.277426314315678e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="0.23651637329123515" sigma-channel="0.23005441607661994" sigma-noise="0.3302689828720116" total="0.4668432608901049">
        <stand>2.4680812987058604e-06 8.265924288326225e-06 0.08731864048500063 1.9892674168007883e-05 2.8437610953414e-21 0.1792639107021119 0.126900174383562 0.008731864048500064</stand>
        <channel-parameters>0.0818235238901119 0.09150924189981509 0.06307563301045616 0.018414028605617357 0.11230770860633253 0.13683419783741013 0.04692305299220586</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="0.21820500515216104" sigma-channel="0.2699683930446791" sigma-noise="0.3000860077708409" total="0.45885506380165636">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 0.12339226104371055 2.8129481476273467e-05 3.812613455899353e-21 6.299122373687006e-05 0.17954250970206087 0.012339226104371055</stand>
        <channel-parameters>0.08181315400749889 0.1297267582087688 0.0919040584493624 0.06354517518342566 0.06307709621577753 0.18137652349103864 2.6264984779696094e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="0.9467477133118811" sigma-channel="0.7205695463448424" sigma-noise="0.2990159518136188" total="1.2267690260272683">
        <stand>8.66562381495315e-07 8.2580781038483e-06 0.34876927930342333 1.987379163462904e-05 1.0406192020807647e-20 0.7181199789415519 0.5077189357850058 0.03487692793034234</stand>
        <channel-parameters>0.08187205790184238 0.35461420726158344 0.06349692262548853 0.019327579975485835 0.1063128696215147 0.5243757621746032 0.3099813228709026</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="0.8731496530654843" sigma-channel="0.9054715451213735" sigma-noise="0.34422809656423803" total="1.3041326689172008">
        <stand>2.200324833802117e-06 1.1689126735703403e-05 0.49359411136841996 2.8130912085692753e-05 5.346629693449446e-21 0.0005310517229843392 0.7185530846459862 0.049359411136841995</stand>
        <channel-parameters>0.08182807441522184 0.5194286096425704 0.09193680014910682 0.06349777828379247 0.06312836062192344 0.725883752829422 0.0002216790453076987</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="0.946690653512617" sigma-channel="0.7023084867642847" sigma-noise="0.3302689828720116" total="1.2241478689588927">
        <stand>2.4680812987058604e-06 8.265924288326225e-06 0.34898457084826295 1.9892674168007886e-05 6.781966523905674e-21 0.7177188202499041 0.5080302698068776 0.0348984570848263</stand>
        <channel-parameters>0.0818235238901119 0.3663783538877952 0.06307563301045616 0.01841402860561736 0.11230770860633253 0.5477999914801683 0.1878658013438784</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="0.8732387995548616" sigma-channel="0.9055948893099842" sigma-noise="0.3000860077708409" total="1.2933289282515177">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 0.49356894582608346 2.8129481476273474e-05 3.7677591799475966e-21 0.00024121514924063764 0.718679020569994 0.04935689458260834</stand>
        <channel-parameters>0.08181315400749889 0.5194614483514302 0.09190405844936239 0.06354517518342566 0.06307709621577753 0.7260202749378963 0.00010057769713924626</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="0.9463932107985583" sigma-channel="0.7202920125627279" sigma-noise="0.2990159518136188" total="1.226332431376694">
        <stand>8.66562381495315e-07 8.2580781038483e-06 0.3486532197146301 1.987379163462904e-05 1.220036305887793e-21 0.7178610827962697 0.5075045975109046 0.03486532197146301</stand>
        <channel-parameters>0.08187205790184238 0.35447529173100034 0.06349692262548853 0.019327579975485835 0.1063128696215147 0.5241543920662163 0.3098695686070551</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="0.8729648684828545" sigma-channel="0.9051877973907309" sigma-noise="0.34422809656423803" total="1.3038119467985436">
        <stand>2.200324833802117e-06 1.1689126735703403e-05 0.49359402324822144 2.8130912085692753e-05 3.0500907647194828e-21 0.000559241096360831 0.7183285721295157 0.04935940232482214</stand>
        <channel-parameters>0.08182807441522184 0.5192509205110869 0.09193680014910682 0.06349777828379247 0.06312836062192344 0.7256569498395036 0.00023344624821367002</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="0.9464405466844226" sigma-channel="0.7020741592691365" sigma-noise="0.3302689828720116" total="1.2238200172284677">
        <stand>2.4680812987058604e-06 8.265924288326225e-06 0.3491005650765245 1.9892674168007883e-05 2.1888886664457466e-21 0.7174535492733216 0.5078584408978258 0.03491005650765244</stand>
        <channel-parameters>0.0818235238901119 0.3662417993723814 0.06307563301045616 0.01841402860561736 0.11230770860633253 0.5476147114279573 0.1877963655938564</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="0.8730712732651221" sigma-channel="0.9053027961684307" sigma-noise="0.3000860077708409" total="1.2930112965519682">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 0.493568985164838 2.8129481476273467e-05 3.7677591799475966e-21 0.0002455150475233748 0.7184754278652936 0.04935689851648379</stand>
        <channel-parameters>0.08181315400749889 0.519239682144888 0.09190405844936239 0.06354517518342566 0.06307709621577753 0.7258146025483995 0.0001023705939310615</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="2.8398886320666743" sigma-channel="2.1195512303497774" sigma-noise="0.2990159518136188" total="3.556244564151598">
        <stand>8.665623814953153e-07 8.2580781038483e-06 1.0461917665359886 1.987379163462904e-05 3.4448083930949455e-21 2.154101040679375 1.5229424690809164 0.10461917665359884</stand>
        <channel-parameters>0.08187205790184236 1.0637037062541674 0.06349692262548853 0.01932757997548584 0.10631286962151469 1.5729059164154222 0.9298322143488601</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="2.619264166672714" sigma-channel="2.681798661255463" sigma-noise="0.34422809656423803" total="3.7644497362551594">
        <stand>2.200324833802117e-06 1.1689126735703405e-05 1.4807822459761133 2.813091208569276e-05 8.719671245021581e-21 0.0016213445423295092 2.1554347414214874 0.1480782245976113</stand>
        <channel-parameters>0.08182807441522184 1.5581081397962278 0.09193680014910681 0.06349777828379245 0.06312836062192342 2.1774244554983464 0.0006768043388290674</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="2.8398218394997587" sigma-channel="2.0613446446448602" sigma-noise="0.3302689828720116" total="3.524600321334768">
        <stand>2.4680812987058608e-06 8.265924288326226e-06 1.0470697185519018 1.9892674168007883e-05 8.073769671316279e-21 2.152891189773129 1.523918980511581 0.10470697185519014</stand>
        <channel-parameters>0.08182352389011191 1.098998507147972 0.06307563301045614 0.018414028605617357 0.11230770860633257 1.6432146943882937 0.5635279682816132</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="2.6195488658416997" sigma-channel="2.6821782634035194" sigma-noise="0.3000860077708409" total="3.7611392036544853">
        <stand>1.1055423172541015e-06 1.1688532280224663e-05 1.4807068768209997 2.812948147627347e-05 1.0765026228421704e-20 0.0007279453460046499 2.155833469005282 0.14807068768209997</stand>
        <channel-parameters>0.08181315400749885 1.558162578847748 0.0919040584493624 0.06354517518342567 0.06307709621577753 2.177855152424193 0.000303525988209554</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="2.83953413832348" sigma-channel="2.1192682120966704" sigma-noise="0.2990159518136188" total="3.55579279724605">
        <stand>8.665623814953153e-07 8.258078103848299e-06 1.0460757305181716 1.987379163462904e-05 6.889616786189891e-21 2.1538421445340923 1.5227281308068152 0.10460757305181717</stand>
        <channel-parameters>0.08187205790184236 1.0635647907235843 0.06349692262548853 0.01932757997548584 0.10631286962151469 1.572684546307036 0.9297204600850126</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="2.6190793820997436" sigma-channel="2.6815112806164705" sigma-noise="0.34422809656423803" total="3.764116435536711">
        <stand>2.200324833802117e-06 1.1689126735703405e-05 1.4807821578738112 2.8130912085692753e-05 1.0119124654716402e-20 0.0016495339157060012 2.155210228905017 0.14807821578738103</stand>
        <channel-parameters>0.08182807441522184 1.5579304506647442 0.09193680014910681 0.06349777828379245 0.06312836062192342 2.1771976525084287 0.0006885715417350389</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="2.839571723896242" sigma-channel="2.061105161704037" sigma-noise="0.3302689828720116" total="3.5242587396219096">
        <stand>2.4680812987058608e-06 8.265924288326226e-06 1.0471856892224602 1.9892674168007883e-05 6.351365474768805e-21 2.1526259187965464 1.5237471516025292 0.10471856892224607</stand>
        <channel-parameters>0.08182352389011191 1.098861952632558 0.06307563301045614 0.018414028605617357 0.11230770860633257 1.6430294143360833 0.5634585325315912</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="2.6193813395469805" sigma-channel="2.6818824329735946" sigma-noise="0.3000860077708409" total="3.7608115611286803">
        <stand>1.1055423172541015e-06 1.1688532280224663e-05 1.4807069161517645 2.8129481476273474e-05 9.042622031874231e-21 0.0007322452442873872 2.1556298763005812 0.14807069161517647</stand>
        <channel-parameters>0.08181315400749885 1.5579408126412064 0.0919040584493624 0.06354517518342567 0.06307709621577753 2.1776494800346953 0.00030531888500136934</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="5.679600002277344" sigma-channel="4.231023200658814" sigma-noise="0.2990159518136188" total="7.088640493763312">
        <stand>8.665623814953153e-07 8.2580781038483e-06 2.092325475279975 1.987379163462904e-05 6.889616786189891e-21 4.308072633286106 3.0457777690247823 0.20923254752799755</stand>
        <channel-parameters>0.08187205790184239 2.1273379547430427 0.06349692262548853 0.01932757997548584 0.10631286962151476 3.145701147776652 1.859608551565797</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="5.238435939553669" sigma-channel="5.356971043790203" sigma-noise="0.34422809656423803" total="7.500456175412165">
        <stand>2.2003248338021174e-06 1.1689126735703406e-05 2.9615644478708694 2.8130912085692753e-05 8.612020982737363e-21 0.0032567837713472648 4.31075722658474 0.29615644478708686</stand>
        <channel-parameters>0.08182807441522183 3.1161274350267134 0.09193680014910681 0.06349777828379247 0.06312836062192345 4.354735509501735 0.0013594922791111204</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="5.679518632519017" sigma-channel="4.113964330066951" sigma-noise="0.3302689828720116" total="7.020734435031794">
        <stand>2.4680812987058608e-06 8.265924288326226e-06 2.0941974621997717 1.9892674168007883e-05 7.535518359895193e-21 4.305649744057967 3.0477520465686356 0.20941974621997714</stand>
        <channel-parameters>0.08182352389011188 2.197928737038236 0.06307563301045616 0.018414028605617357 0.1123077086063325 3.286336748750482 1.1270212186882156</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="5.239013967318326" sigma-channel="5.357729430761617" sigma-noise="0.3000860077708409" total="7.4995055580395125">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 2.9614137733208667 2.812948147627347e-05 9.688523605579533e-21 0.0014580406411506687 4.311565141658212 0.29614137733208656</stand>
        <channel-parameters>0.08181315400749892 3.116214274592226 0.0919040584493624 0.06354517518342566 0.06307709621577755 4.355607468653635 0.0006079484248150157</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="5.679245538138993" sigma-channel="4.230739651404406" sigma-noise="0.2990159518136188" total="7.088187244978516">
        <stand>8.665623814953153e-07 8.2580781038483e-06 2.0922095188283447 1.9873791634629042e-05 6.889616786189891e-21 4.307813737140823 3.045563430750681 0.2092209518828345</stand>
        <channel-parameters>0.08187205790184239 2.1271990392124596 0.06349692262548853 0.01932757997548584 0.10631286962151476 3.1454797776682644 1.8594967973019496</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="5.238251155015142" sigma-channel="5.356683315366914" sigma-noise="0.34422809656423803" total="7.500121618121401">
        <stand>2.2003248338021174e-06 1.1689126735703406e-05 2.9615643598289796 2.813091208569275e-05 1.0119124654716402e-20 0.003284973144723756 4.310532714068269 0.2961564359828979</stand>
        <channel-parameters>0.08182807441522183 3.1159497458952305 0.09193680014910681 0.06349777828379247 0.06312836062192345 4.354508706511816 0.001371259482017092</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="5.679268487298902" sigma-channel="4.113724346168223" sigma-noise="0.3302689828720116" total="7.020391452627899">
        <stand>2.4680812987058608e-06 8.265924288326228e-06 2.0943133533489533 1.9892674168007886e-05 5.81311416334772e-21 4.305384473081386 3.0475802176595845 0.20943133533489522</stand>
        <channel-parameters>0.08182352389011188 2.1977921825228233 0.06307563301045616 0.018414028605617357 0.1123077086063325 3.2861514686982716 1.1269517829381936</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="5.23884644100817" sigma-channel="5.357433242559846" sigma-noise="0.3000860077708409" total="7.499176927704074">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 2.9614138126246616 2.8129481476273467e-05 9.042622031874231e-21 0.0014623405394334058 4.311361548953513 0.2961413812624662</stand>
        <channel-parameters>0.08181315400749892 3.115992508385684 0.0919040584493624 0.06354517518342566 0.06307709621577755 4.35540179626414 0.000609741321606831</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="0.2431417382294329" sigma-channel="0.22307970969798283" sigma-noise="0.2990159518136188" total="0.44530102311489334">
        <stand>1.149056009503131e-06 6.853281703293507e-09 1.388092299536548e-06 1.6493025480247338e-08 1.9915298522580155e-21 0.21991708900365275 0.10370332121066732 1.3880922995394928e-07</stand>
        <channel-parameters>0.08187205790184235 6.678695332259779e-05 5.269534782455874e-05 0.02223923043933985 0.12274189545381185 0.10710553471046519 0.12660870404839333</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="0.206283957100866" sigma-channel="0.2523327355906373" sigma-noise="0.34422809656423803" total="0.47404415709096637">
        <stand>6.489156553231847e-07 9.539007307331016e-06 0.10073392662714006 2.295646047943734e-05 3.059061619909834e-21 0.10378261207456117 0.14674277684540724 0.010073392662714004</stand>
        <channel-parameters>0.08182807441522184 0.10603322276312614 0.07502577637012747 8.392262696732237e-06 0.10304125450426739 0.14823984453373207 0.0866689825199763</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="0.19136752125286677" sigma-channel="0.24023185698070015" sigma-noise="0.3302689828720116" total="0.45101050358741657">
        <stand>2.720147862399038e-06 1.349484363986727e-05 0.14243701313685708 3.247652871140095e-05 4.04585569084849e-21 0.07324942680483408 0.10375385622005596 0.01424370131368571</stand>
        <channel-parameters>0.0818235238901119 0.1496178933596177 0.10297648215383251 0.051254243618399226 0.05369694694527286 0.11187593521737793 4.093349154147443e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="0.20626368527427383" sigma-channel="0.25232210961646717" sigma-noise="0.3000860077708409" total="0.44301553801652416">
        <stand>7.253768517776194e-07 9.545934422177998e-06 0.1008070002578312 2.297313119087489e-05 1.0702230242089245e-20 0.1036432722172651 0.14676207805020536 0.01008070002578312</stand>
        <channel-parameters>0.08181315400749889 0.1061298828097869 0.07505733774409908 3.8073831699944896e-05 0.10299131654966782 0.14826124209380576 0.08652912929615249</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="0.24279092999310745" sigma-channel="0.22288784445297835" sigma-noise="0.2990159518136188" total="0.4450134451124117">
        <stand>1.149056009503131e-06 6.853281703293247e-09 0.0001434867508267694 1.6493025480244277e-08 1.9915298522580155e-21 0.21961170947333677 0.10352831474270183 1.4348675082677233e-05</stand>
        <channel-parameters>0.08187205790184235 8.032930146246745e-05 5.269534782455874e-05 0.02223923043933985 0.12274189545381185 0.10692478677384744 0.12642342272480525</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="0.20606916237613107" sigma-channel="0.25212323610232223" sigma-noise="0.34422809656423803" total="0.47383922202509365">
        <stand>6.489156553231847e-07 9.539007307331018e-06 0.10066685424003696 2.295646047943734e-05 7.625226911798707e-22 0.10368061115326523 0.14655946314333362 0.010066685424003694</stand>
        <channel-parameters>0.08182807441522184 0.10587250493011255 0.07502577637012747 8.392262696732237e-06 0.10304125450426739 0.14805466066791956 0.08657225452967636</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="0.1912907329286633" sigma-channel="0.2400249552124825" sigma-noise="0.3302689828720116" total="0.45086774632529714">
        <stand>2.720147862399038e-06 1.349484363986727e-05 0.14248434516253475 3.247652871140095e-05 4.04585569084849e-21 0.07315440692036942 0.10361355850331061 0.014248434516253477</stand>
        <channel-parameters>0.0818235238901119 0.14939870995068258 0.10297648215383251 0.051254243618399226 0.05369694694527286 0.11172465468823345 3.982347397294066e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="0.20603408958851657" sigma-channel="0.2521065991964163" sigma-noise="0.3000860077708409" total="0.4427859477115241">
        <stand>7.253768517776194e-07 9.545934422177998e-06 0.10074003535033973 2.2973131190874897e-05 3.812613455899353e-21 0.10348750322365062 0.14659584530291575 0.01007400353503397</stand>
        <channel-parameters>0.08181315400749889 0.10594492346711858 0.07505733774409908 3.8073831699944896e-05 0.10299131654966782 0.14809331129099038 0.0864151193290947</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="0.9720406996379997" sigma-channel="0.6795376151506575" sigma-noise="0.2990159518136188" total="1.2231291966085918">
        <stand>1.1490560095031311e-06 6.85328170329302e-09 0.0002187020478494988 1.6493025480245892e-08 1.220036305887793e-21 0.8792102867191369 0.41455077514072103 2.187020478495107e-05</stand>
        <channel-parameters>0.08187205790184238 0.00028746133550013893 5.269534782455874e-05 0.022239230439339848 0.12274189545381187 0.4281510169369342 0.5061568942081911</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="0.8248136248095451" sigma-channel="0.8209638084678428" sigma-noise="0.34422809656423803" total="1.2135864505463647">
        <stand>6.489156553231846e-07 9.539007307331018e-06 0.4028350971297977 2.295646047943734e-05 3.0500907647194828e-21 0.4149774469163008 0.5866961368285185 0.04028350971297976</stand>
        <channel-parameters>0.08182807441522184 0.42389181430298417 0.07502577637012747 8.392262696732237e-06 0.10304125450426739 0.5926816023362096 0.3465308380944553</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="0.765354829317527" sigma-channel="0.7619980260934482" sigma-noise="0.3302689828720116" total="1.129374431965451">
        <stand>2.7201478623990387e-06 1.3494843639867266e-05 0.5698190511491582 3.247652871140096e-05 2.4041891910141806e-21 0.2928551773926394 0.4148049783051059 0.056981905114915805</stand>
        <channel-parameters>0.0818235238901119 0.5981427983250681 0.10297648215383252 0.051254243618399226 0.05369694694527287 0.44727682007579506 0.00016206893981309247</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="0.824710333102098" sigma-channel="0.8209734944549602" sigma-noise="0.3000860077708409" total="1.2017471548469765">
        <stand>7.253768517776195e-07 9.545934422177998e-06 0.4031275528732588 2.2973131190874897e-05 8.360837037407523e-21 0.41433943537863877 0.586798963079887 0.04031275528732586</stand>
        <channel-parameters>0.08181315400749889 0.4242420922251451 0.07505733774409909 3.80738316999449e-05 0.10299131654966782 0.592793072171 0.3459455022340233</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="0.9716898913858805" sigma-channel="0.6792857334792762" sigma-noise="0.2990159518136188" total="1.2227104694771314">
        <stand>1.1490560095031311e-06 6.85328170329328e-09 0.0003607973246557249 1.649302548024436e-08 5.81311416334772e-21 0.878904907188821 0.4143757686727555 3.6079732465573666e-05</stand>
        <channel-parameters>0.08187205790184238 0.0003010036836401262 5.269534782455874e-05 0.022239230439339848 0.12274189545381187 0.4279702690003164 0.5059716128846031</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="0.8245988308693324" sigma-channel="0.820706306629988" sigma-noise="0.34422809656423803" total="1.2132662758345936">
        <stand>6.489156553231846e-07 9.53900730733102e-06 0.4027680263389102 2.2956460479437345e-05 7.535518359895193e-22 0.4148754459950048 0.5865128231264448 0.040276802633891017</stand>
        <channel-parameters>0.08182807441522184 0.42373109646997065 0.07502577637012747 8.392262696732237e-06 0.10304125450426739 0.5924964184703968 0.3464341101041553</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="0.7652780401388283" sigma-channel="0.7617371776641508" sigma-noise="0.3302689828720116" total="1.1291464066283812">
        <stand>2.7201478623990387e-06 1.3494843639867266e-05 0.5698663820484092 3.247652871140096e-05 2.4041891910141806e-21 0.29276015750817475 0.4146646805883604 0.056986638204840935</stand>
        <channel-parameters>0.0818235238901119 0.597923614916133 0.10297648215383252 0.051254243618399226 0.05369694694527287 0.44712553954665046 0.00016095892224456953</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="0.8244807381992534" sigma-channel="0.8207086206601588" sigma-noise="0.3000860077708409" total="1.201408648107432">
        <stand>7.253768517776195e-07 9.545934422177998e-06 0.4030605895594249 2.2973131190874897e-05 3.7677591799475966e-21 0.41418366638502424 0.5866327303325973 0.040306058955942504</stand>
        <channel-parameters>0.08181315400749889 0.4240571328824767 0.07505733774409909 3.80738316999449e-05 0.10299131654966782 0.5926251413681846 0.34583149226696536</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="2.915771283389664" sigma-channel="1.9941940396792996" sigma-noise="0.2990159518136188" total="3.5451294171540844">
        <stand>1.1490560095031313e-06 6.853281703293699e-09 0.0007982158496857678 1.649302548024242e-08 1.8300544588316895e-21 2.637325480627096 1.2434773189541974 7.98215849685859e-05</stand>
        <channel-parameters>0.08187205790184236 0.0008759263546405075 5.269534782455873e-05 0.022239230439339848 0.12274189545381185 1.2842723028741845 1.5182854013009852</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="2.4742260751527896" sigma-channel="2.4250831380573703" sigma-noise="0.34422809656423803" total="3.4815680202920634">
        <stand>6.489156553231844e-07 9.539007307331016e-06 1.2084382137876766 2.2956460479437345e-05 9.257922556442665e-21 1.2448303398276062 1.759905096783482 0.12084382137876762</stand>
        <channel-parameters>0.08182807441522184 1.271514725075939 0.07502577637012747 8.392262696732233e-06 0.10304125450426739 1.7778596231428159 1.039495786293066</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="2.295987689297941" sigma-channel="2.24546199165397" sigma-noise="0.3302689828720116" total="3.228426339010637">
        <stand>2.7201478623990374e-06 1.349484363986727e-05 1.70950448915303 3.247652871140096e-05 7.858469146747844e-21 0.8784705122934536 1.2442746371985718 0.170950448915303</stand>
        <channel-parameters>0.08182352389011191 1.794209211566269 0.10297648215383258 0.05125424361839922 0.05369694694527287 1.3416791796982401 0.00048509680187075184</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="2.47390139854406" sigma-channel="2.425118341448137" sigma-noise="0.3000860077708409" total="3.477274609777931">
        <stand>7.253768517776197e-07 9.545934422177998e-06 1.2093156885060274 2.29731311908749e-05 9.903824130147969e-21 1.2428625371423014 1.7602306564923715 0.12093156885060272</stand>
        <channel-parameters>0.08181315400749885 1.2725413173327667 0.07505733774409909 3.807383169994487e-05 0.10299131654966784 1.7782112857101844 1.037722496735012</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="2.915420475127979" sigma-channel="1.9939365786814662" sigma-noise="0.2990159518136188" total="3.5446960611649634">
        <stand>1.1490560095031313e-06 6.8532817032937735e-09 0.0009402822678299025 1.6493025480243427e-08 9.688523605579533e-21 2.637020101096779 1.2433023124862321 9.402822678299938e-05</stand>
        <channel-parameters>0.08187205790184236 0.0008894687027802683 5.269534782455873e-05 0.022239230439339848 0.12274189545381185 1.2840915549375669 1.5181001199773974</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="2.474011287932002" sigma-channel="2.424821648549603" sigma-noise="0.34422809656423803" total="3.481233238746582">
        <stand>6.489156553231844e-07 9.539007307331016e-06 1.2083711566184474 2.295646047943734e-05 1.1949179113548092e-20 1.2447283389063104 1.7597217830814078 0.12083711566184471</stand>
        <channel-parameters>0.08182807441522184 1.2713540072429252 0.07502577637012747 8.392262696732233e-06 0.10304125450426739 1.777674439277003 1.039399058302766</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="2.295910892889832" sigma-channel="2.2451964644901174" sigma-noise="0.3302689828720116" total="3.2281870443480227">
        <stand>2.7201478623990374e-06 1.349484363986727e-05 1.7095518104396719 3.247652871140096e-05 8.073769671316279e-21 0.8783754924089889 1.244134339481827 0.17095518104396715</stand>
        <channel-parameters>0.08182352389011191 1.7939900281573344 0.10297648215383258 0.05125424361839922 0.05369694694527287 1.3415278991690966 0.00048398678430223687</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="2.4736718103555853" sigma-channel="2.4248493673449287" sigma-noise="0.3000860077708409" total="3.4769236821824006">
        <stand>7.253768517776197e-07 9.545934422177998e-06 1.2092487387920237 2.2973131190874904e-05 1.1195627277558573e-20 1.2427067681486872 1.7600644237450818 0.12092487387920241</stand>
        <channel-parameters>0.08181315400749885 1.272356357990098 0.07505733774409909 3.807383169994487e-05 0.10299131654966784 1.7780433549073693 1.037608486767954</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="5.831367161298756" sigma-channel="3.979877266243077" sigma-noise="0.2990159518136188" total="7.066376480465146">
        <stand>1.1490560095031307e-06 6.853281703293566e-09 0.0016675136160918252 1.6493025480243066e-08 1.0334425179284836e-20 5.2744982714890325 2.4868671346744122 0.00016675136160920076</stand>
        <channel-parameters>0.08187205790184239 0.001758623883350795 5.2695347824558736e-05 0.022239230439339844 0.12274189545381188 2.568454231780061 3.0364781619401766</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="4.948344744983373" sigma-channel="4.842934859296333" sigma-noise="0.34422809656423803" total="6.932432960300186">
        <stand>6.489156553231849e-07 9.539007307331016e-06 2.416842876000105 2.2956460479437352e-05 9.257922556442665e-21 2.4896096791945648 3.5197185367159274 0.24168428760001037</stand>
        <channel-parameters>0.08182807441522183 2.5429490912353714 0.07502577637012746 8.392262696732237e-06 0.10304125450426742 3.5556266543527246 2.0789432085909816</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="4.591936990138414" sigma-channel="4.483165953345284" sigma-noise="0.3302689828720116" total="6.426020532777893">
        <stand>2.720147862399038e-06 1.3494843639867266e-05 3.419032655173543 3.247652871140096e-05 7.104917310758325e-21 1.756893514644675 2.4884791255387713 0.3419032655173542</stand>
        <channel-parameters>0.08182352389011188 3.5883088314280704 0.10297648215383251 0.05125424361839922 0.05369694694527288 2.6832827191319084 0.0009696385949572313</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="4.947687991191825" sigma-channel="4.843004096765195" sigma-noise="0.3000860077708409" total="6.929960804472713">
        <stand>7.253768517776197e-07 9.545934422177998e-06 2.41859787920126 2.2973131190874904e-05 7.966119409032062e-21 2.4856471897877963 3.520378196611098 0.24185978792012602</stand>
        <channel-parameters>0.08181315400749892 2.5449901549942 0.07505733774409906 3.8073831699944916e-05 0.10299131654966782 3.556338606018962 2.0753879884864954</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="5.831016353007654" sigma-channel="3.979619262967434" sigma-noise="0.2990159518136188" total="7.065941673030082">
        <stand>1.1490560095031307e-06 6.853281703293833e-09 0.0018094826189395162 1.6493025480241346e-08 7.750818884463627e-21 5.274192891958716 2.4866921282064465 0.0001809482618939698</stand>
        <channel-parameters>0.08187205790184239 0.0017721662314907753 5.2695347824558736e-05 0.022239230439339844 0.12274189545381188 2.5682734838434413 3.036292880616587</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="4.94812998044524" sigma-channel="4.842672986374041" sigma-noise="0.34422809656423803" total="6.932096720242883">
        <stand>6.489156553231849e-07 9.539007307331021e-06 2.4167758648121427 2.2956460479437355e-05 1.1841528851263874e-20 2.489507678273269 3.5195352230138535 0.24167758648121423</stand>
        <channel-parameters>0.08182807441522183 2.5427883734023577 0.07502577637012746 8.392262696732237e-06 0.10304125450426742 3.5554414704869135 2.0788464806006814</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="4.5918601693281405" sigma-channel="4.482899974528424" sigma-noise="0.3302689828720116" total="6.425780076950698">
        <stand>2.720147862399038e-06 1.3494843639867266e-05 3.4190799440118607 3.247652871140096e-05 7.535518359895193e-21 1.7567984947602098 2.4883388278220266 0.34190799440118613</stand>
        <channel-parameters>0.08182352389011188 3.5880896480191358 0.10297648215383251 0.05125424361839922 0.05369694694527288 2.6831314386027643 0.0009685285773887118</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="4.947458425669138" sigma-channel="4.842734728420947" sigma-noise="0.3000860077708409" total="6.929608656745248">
        <stand>7.253768517776197e-07 9.545934422178e-06 2.4185309753948414 2.2973131190874897e-05 9.688523605579533e-21 2.485491420794182 3.520211963863807 0.2418530975394842</stand>
        <channel-parameters>0.08181315400749892 2.5448051956515307 0.07505733774409906 3.8073831699944916e-05 0.10299131654966782 3.556170675216145 2.0752739785194363</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="0.19133898614716402" sigma-channel="0.23540188545684326" sigma-noise="0.2990159518136188" total="0.42595210380448384">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 0.14247018984010237 3.2484057760818036e-05 5.337658838259095e-21 0.07333557564732675 0.10359424297102197 0.014247018984010238</stand>
        <channel-parameters>0.08187205790184235 0.1449782468559923 0.10378682337629652 0.05380024227606294 0.050780617274003806 0.10699287792140481 6.291246267654533e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="0.2062809338291179" sigma-channel="0.2525933533683775" sigma-noise="0.34422809656423803" total="0.4741816195209736">
        <stand>2.0337450332329533e-07 9.546160994157023e-06 0.1008092176584321 2.2973676456279848e-05 7.616256056608356e-21 0.10386258187894219 0.14662968246347124 0.01008092176584321</stand>
        <channel-parameters>0.08182807441522184 0.10611503664546472 0.07508204122984904 0.1037166430337649 4.693981189609128e-05 0.14812559636454625 0.08666901373604087</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="0.24317531509968876" sigma-channel="0.20217538235597624" sigma-noise="0.3302689828720116" total="0.45726001372515745">
        <stand>9.111192778261515e-07 7.103205792614689e-09 0.00014613409059464116 1.7094489793524537e-08 6.988296193283756e-21 0.21995001832486216 0.10371210991572331 1.4613409059464023e-05</stand>
        <channel-parameters>0.0818235238901119 8.175008830117233e-05 5.4203158188315775e-05 0.12360820419204743 0.022277841044774413 0.11183092092095334 0.07680065968924049</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="0.20626995438279636" sigma-channel="0.2525808507872439" sigma-noise="0.3000860077708409" total="0.44316587450449074">
        <stand>2.7274779653537613e-06 9.555386789314745e-06 0.10090656577629348 2.299587914415984e-05 4.306010491368681e-21 0.10372853934376614 0.14664149212348304 0.010090656577629345</stand>
        <channel-parameters>0.08181315400749889 0.10621712241949809 0.07513165938525929 0.10365459302504952 1.314768656656619e-05 0.14813942439053798 0.0865291095058867</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="0.1912691272475392" sigma-channel="0.23521530853923514" sigma-noise="0.2990159518136188" total="0.42581763684498475">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 0.1425175799552718 3.248405776081803e-05 3.0411199095291314e-21 0.07324793609013837 0.10346131861591965 0.014251757995527177</stand>
        <channel-parameters>0.08187205790184235 0.14477653001719507 0.10378682337629652 0.05380024227606294 0.050780617274003806 0.10685559269309126 6.56222436709872e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="0.2060684570155259" sigma-channel="0.2523859830279667" sigma-noise="0.34422809656423803" total="0.473978771539392">
        <stand>2.0337450332329533e-07 9.546160994157023e-06 0.10074209505197615 2.2973676456279838e-05 7.616256056608356e-21 0.10375597604410197 0.14645288109258556 0.010074209505197617</stand>
        <channel-parameters>0.08182807441522184 0.1059496077110822 0.07508204122984904 0.1037166430337649 4.693981189609128e-05 0.1479469912686303 0.08657229294720996</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="0.24281630803487153" sigma-channel="0.20202939233258288" sigma-noise="0.3302689828720116" total="0.4570046343980238">
        <stand>9.111192778261515e-07 7.103205792615465e-09 4.01750848691755e-06 1.7094489793523005e-08 2.395218335823829e-21 0.2196342200125675 0.10354017978555208 4.0175084869166965e-07</stand>
        <channel-parameters>0.0818235238901119 7.564161814640679e-05 5.4203158188315775e-05 0.12360820419204743 0.022277841044774413 0.11164553172381196 0.07668613007414316</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="0.20602289074050786" sigma-channel="0.25235142846235065" sigma-noise="0.3000860077708409" total="0.4429201813147661">
        <stand>2.7274779653537613e-06 9.555386789314745e-06 0.10083953451256192 2.299587914415984e-05 2.8706736609124542e-22 0.10360748418865622 0.14642616659497823 0.010083953451256188</stand>
        <channel-parameters>0.08181315400749889 0.10606767995006086 0.07513165938525929 0.10365459302504952 1.314768656656619e-05 0.1479218993272876 0.08641509808893612</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="0.7652510887547895" sigma-channel="0.736124694418603" sigma-noise="0.2990159518136188" total="1.1031316032152632">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 0.5699518450970682 3.2484057760818036e-05 1.6147539342632556e-21 0.2932108432535244 0.41417758535143445 0.0569951845097068</stand>
        <channel-parameters>0.08187205790184238 0.5796104121657734 0.10378682337629654 0.053800242276062935 0.050780617274003806 0.42776558384314894 0.000255714522197843</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="0.8248050094642154" sigma-channel="0.8208967700345718" sigma-noise="0.34422809656423803" total="1.2135352459466087">
        <stand>2.0337450332329527e-07 9.546160994157023e-06 0.40313618592533895 2.2973676456279838e-05 7.499634939133788e-21 0.4152904187635085 0.5862535277975564 0.04031361859253391</stand>
        <channel-parameters>0.08182807441522184 0.4242120031802852 0.07508204122984903 0.1037166430337649 4.69398118960913e-05 0.5922344778143112 0.3465309737609171</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="0.9721627096747103" sigma-channel="0.5626617021956469" sigma-noise="0.3302689828720116" total="1.1707972182436595">
        <stand>9.111192778261515e-07 7.103205792615255e-09 0.00037135979814319946 1.709448979352196e-08 3.9471762837546245e-22 0.8793263758310067 0.4145905444676363 3.7135979814319594e-05</stand>
        <channel-parameters>0.0818235238901119 0.00031783764797254087 5.4203158188315775e-05 0.12360820419204747 0.02227784104477441 0.4470455998881013 0.3070308443343159</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="0.8247092056967373" sigma-channel="0.8208663192095701" sigma-noise="0.3000860077708409" total="1.2016731668941654">
        <stand>2.7274779653537618e-06 9.555386789314745e-06 0.4035257154119579 2.299587914415984e-05 1.2630964108014798e-20 0.41473257464239954 0.5862429802011749 0.0403525715411958</stand>
        <channel-parameters>0.08181315400749889 0.42464432597383656 0.0751316593852593 0.10365459302504954 1.3147686566566186e-05 0.5922314099672763 0.34594542089812097</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="0.7651812290005094" sigma-channel="0.7358860920761888" sigma-noise="0.2990159518136188" total="1.1029239290018598">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 0.5699992340844285 3.2484057760818036e-05 5.2748628519266346e-21 0.29312320369633593 0.4140446609963322 0.05699992340844286</stand>
        <channel-parameters>0.08187205790184238 0.5794086953269761 0.10378682337629654 0.053800242276062935 0.050780617274003806 0.42762829861483537 0.0002584243031922843</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="0.8245925334365882" sigma-channel="0.820641600277269" sigma-noise="0.34422809656423803" total="1.2132182263588223">
        <stand>2.0337450332329527e-07 9.546160994157023e-06 0.4030690649162938 2.2973676456279838e-05 6.100181529438965e-22 0.41518381292866824 0.5860767264266707 0.04030690649162939</stand>
        <channel-parameters>0.08182807441522184 0.4240465742459025 0.07508204122984903 0.1037166430337649 4.69398118960913e-05 0.5920558727183952 0.3464342529720862</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="0.9718037025961249" sigma-channel="0.5624519105307164" sigma-noise="0.3302689828720116" total="1.170398303607154">
        <stand>9.111192778261515e-07 7.103205792615513e-09 0.00022924659818303526 1.709448979352502e-08 4.98779548583539e-21 0.879010577518712 0.4144186143374651 2.292465981830317e-05</stand>
        <channel-parameters>0.0818235238901119 0.00031172917781777636 5.4203158188315775e-05 0.12360820419204747 0.02227784104477441 0.44686021069095994 0.3069163147192186</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="0.8244621428380601" sigma-channel="0.8205840255957895" sigma-noise="0.3000860077708409" total="1.2013107758177974">
        <stand>2.7274779653537618e-06 9.555386789314745e-06 0.4034586857434635 2.299587914415984e-05 1.1482694643649817e-21 0.41461151948728975 0.58602765467267 0.040345868574346334</stand>
        <channel-parameters>0.08181315400749889 0.42449488350439923 0.0751316593852593 0.10365459302504954 1.3147686566566186e-05 0.592013884904026 0.34583140948117036</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="2.2956833980573115" sigma-channel="2.1661669582448457" sigma-noise="0.2990159518136188" total="3.1704655958623325">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 1.7099029290907688 3.2484057760818036e-05 6.889616786189891e-21 0.8795448902033848 1.2423998316992009 0.17099029290907683</stand>
        <channel-parameters>0.08187205790184236 1.7386295196585229 0.10378682337629656 0.05380024227606293 0.050780617274003806 1.2831594663011328 0.0007698533475880206</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="2.4742025471799938" sigma-channel="2.4246369802522922" sigma-noise="0.34422809656423803" total="3.4812405422411077">
        <stand>2.033745033232954e-07 9.546160994157023e-06 1.209341429951043 2.297367645627984e-05 8.181419933600494e-21 1.2457646504556854 1.7585837820217836 0.12093414299510431</stand>
        <channel-parameters>0.08182807441522184 1.272470580606473 0.07508204122984903 0.10371664303376492 4.6939811896091284e-05 1.7765248283470172 1.0394962004939206</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="2.9161291148066044" sigma-channel="1.633653099001853" sigma-noise="0.3302689828720116" total="3.358825548186214">
        <stand>9.111192778261512e-07 7.1032057926148515e-09 0.0009719517633183479 1.7094489793528253e-08 5.490163376495069e-21 2.6376633291807248 1.2435997032727382 9.719517633182823e-05</stand>
        <channel-parameters>0.08182352389011191 0.0009474044737628546 5.42031581883158e-05 0.12360820419204752 0.02227784104477441 1.3409514104671627 0.9209780033878502</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="2.473880548026942" sigma-channel="2.4245296207837637" sigma-noise="0.3000860077708409" total="3.4768492144503167">
        <stand>2.7274779653537618e-06 9.555386789314747e-06 1.210510109760726 2.299587914415983e-05 1.0657375966137486e-20 1.2440766687720888 1.7585136150750198 0.12105101097607263</stand>
        <channel-parameters>0.08181315400749885 1.2737835354520721 0.07513165938525927 0.10365459302504948 1.3147686566566186e-05 1.7764767048385783 1.0377222512774118</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="2.295613531062182" sigma-channel="2.1659237325738365" sigma-noise="0.2990159518136188" total="3.1702488291554283">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 1.7099503084537213 3.2484057760818036e-05 6.243715212484588e-21 0.8794572506461966 1.2422669073440988 0.17099503084537226</stand>
        <channel-parameters>0.08187205790184236 1.7384278028197253 0.10378682337629656 0.05380024227606293 0.050780617274003806 1.2830221810728202 0.0007725631285823682</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="2.4739900778819255" sigma-channel="2.424377832179688" sigma-noise="0.34422809656423803" total="3.480909042346085">
        <stand>2.033745033232954e-07 9.546160994157023e-06 1.2092743225738551 2.2973676456279848e-05 9.580873343295317e-21 1.245658044620845 1.7584069806508977 0.12092743225738552</stand>
        <channel-parameters>0.08182807441522184 1.2723051516720898 0.07508204122984903 0.10371664303376492 4.6939811896091284e-05 1.7763462232511011 1.0393994797050892</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="2.9157701077361455" sigma-channel="1.6334363561229464" sigma-noise="0.3302689828720116" total="3.3584084402763126">
        <stand>9.111192778261512e-07 7.103205792614608e-09 0.000829867425660356 1.7094489793526886e-08 3.3371581308107287e-21 2.637347530868429 1.2434277731425665 8.298674256602899e-05</stand>
        <channel-parameters>0.08182352389011191 0.0009412960036080893 5.42031581883158e-05 0.12360820419204752 0.02227784104477441 1.3407660212700214 0.920863473772753</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="2.4736334918959555" sigma-channel="2.4242429270204826" sigma-noise="0.3000860077708409" total="3.4764735053640288">
        <stand>2.7274779653537618e-06 9.555386789314747e-06 1.2104430937055382 2.2995879144159838e-05 8.289070195884712e-21 1.2439556136169787 1.7582982895465153 0.12104430937055381</stand>
        <channel-parameters>0.08181315400749885 1.2736340929826355 0.07513165938525927 0.10365459302504948 1.3147686566566186e-05 1.7762591797753284 1.0376082398604616</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="4.591331872573834" sigma-channel="4.324259452952565" sigma-noise="0.2990159518136188" total="6.314187098906792">
        <stand>2.6731788175602558e-06 1.3497972156019447e-05 3.419829564107087 3.2484057760818036e-05 8.396720458168929e-21 1.7590459606281756 2.484733201220851 0.34198295641070864</stand>
        <channel-parameters>0.08187205790184239 3.477158180897647 0.1037868233762965 0.05380024227606293 0.0507806172740038 2.5662502899881097 0.0015410615856731292</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="4.948298848011253" sigma-channel="4.841996531075712" sigma-noise="0.34422809656423803" total="6.931744721110476">
        <stand>2.0337450332329527e-07 9.546160994157023e-06 2.418649283205645 2.297367645627985e-05 9.688523605579533e-21 2.4914759979939505 3.5170791633581246 0.24186492832056444</stand>
        <channel-parameters>0.08182807441522183 2.544858446745754 0.07508204122984902 0.1037166430337649 4.693981189609127e-05 3.552960354146077 2.0789440405934254</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="5.83207872472503" sigma-channel="3.2568651323721904" sigma-noise="0.3302689828720116" total="6.6880034646297375">
        <stand>9.111192778261512e-07 7.103205792614729e-09 0.0018728126440157506 1.709448979352624e-08 5.382513114210852e-21 5.275168759205302 2.48711344148039 0.00018728126440156192</stand>
        <channel-parameters>0.08182352389011188 0.0018917547124484406 5.4203158188315795e-05 0.12360820419204742 0.022277841044774403 2.6818101263357543 1.841898741968152</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="4.947637556100289" sigma-channel="4.841770136394309" sigma-noise="0.3000860077708409" total="6.9290624944702035">
        <stand>2.7274779653537613e-06 9.555386789314745e-06 2.42098668851732 2.299587914415984e-05 1.2056829375832309e-20 2.4880928099666235 3.5169195673857874 0.2420986688517321</stand>
        <channel-parameters>0.08181315400749892 2.5474923496694264 0.07513165938525931 0.1036545930250495 1.3147686566566189e-05 3.552844647145533 2.0753874968463495</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="4.591261981137703" sigma-channel="4.324015779934125" sigma-noise="0.2990159518136188" total="6.313969399989109">
        <stand>2.6731788175602558e-06 1.3497972156019446e-05 3.4198769109818934 3.248405776081803e-05 6.674316261621457e-21 1.7589583210709872 2.4846002768657485 0.34198769109818933</stand>
        <channel-parameters>0.08187205790184239 3.4769564640588495 0.1037868233762965 0.05380024227606293 0.0507806172740038 2.566113004759796 0.0015437713666676832</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="4.948086401429994" sigma-channel="4.841737000422874" sigma-noise="0.34422809656423803" total="6.9314117753704805">
        <stand>2.0337450332329527e-07 9.546160994157023e-06 2.418582221844152 2.297367645627985e-05 8.612020982737363e-21 2.4913693921591094 3.5169023619872384 0.24185822218441522</stand>
        <channel-parameters>0.08182807441522183 2.544693017811372 0.07508204122984902 0.1037166430337649 4.693981189609127e-05 3.55278174905016 2.0788473198045945</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="5.831719717684893" sigma-channel="3.256647701811392" sigma-noise="0.3302689828720116" total="6.687584520616954">
        <stand>9.111192778261512e-07 7.1032057926148275e-09 0.0017308257339416567 1.7094489793525953e-08 7.104917310758325e-21 5.274852960893008 2.4869415113502185 0.00017308257339415255</stand>
        <channel-parameters>0.08182352389011188 0.0018856462422934372 5.4203158188315795e-05 0.12360820419204742 0.022277841044774403 2.6816247371386126 1.8417842123530546</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="4.9473905226802275" sigma-channel="4.841483019487075" sigma-noise="0.3000860077708409" total="6.928685475900004">
        <stand>2.7274779653537613e-06 9.555386789314745e-06 2.4209197184152083 2.2995879144159845e-05 8.827321507305798e-21 2.4879717548115132 3.516704241857283 0.2420919718415208</stand>
        <channel-parameters>0.08181315400749892 2.5473429071999885 0.07513165938525931 0.1036545930250495 1.3147686566566189e-05 3.552627122082281 2.075273485429398</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="0.2431650203364284" sigma-channel="0.2269305294910581" sigma-noise="0.2990159518136188" total="0.4472552199464105">
        <stand>1.7901572418570208e-06 1.1194810396532345e-09 5.934088216538194e-05 2.694129631768926e-09 3.0500907647194828e-21 0.21999421896658589 0.10359424297102195 5.934088216537382e-06</stand>
        <channel-parameters>0.08187205790184235 9.464241490135954e-06 8.607765640101877e-06 0.12984050908992545 0.021094984524456153 0.1069928779214048 0.12666254019093875</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="0.20623395618430584" sigma-channel="0.2523079372507295" sigma-noise="0.34422809656423803" total="0.47400920069908625">
        <stand>2.498658600136517e-06 9.556410406960386e-06 0.10091734549531856 2.2998342570098315e-05 3.0142073439580772e-21 0.10366304331612124 0.14662968246347127 0.010091734549531854</stand>
        <channel-parameters>0.08182807441522184 0.10619606269213935 0.07516265445595685 8.42077792477317e-06 0.10294738798189274 0.1481255963645463 0.0865856571233381</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="0.19136349635662908" sigma-channel="0.2402303919905222" sigma-noise="0.3302689828720116" total="0.45100801547319164">
        <stand>4.98816563281931e-07 1.3498592646275532e-05 0.14247678244707881 3.248555102521995e-05 4.7007281197441436e-21 0.07321990770995099 0.10371210991572327 0.014247678244707884</stand>
        <channel-parameters>0.0818235238901119 0.14964801592376775 0.10300509008007444 0.05116969975043284 0.05372598524247554 0.1118309209209533 1.9620068469863946e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="0.20629432802037903" sigma-channel="0.2522679887977091" sigma-noise="0.3000860077708409" total="0.44299898420342004">
        <stand>2.3728886246912234e-06 9.55081123069234e-06 0.10085829518110138 2.2984867659704225e-05 2.5925771500115603e-21 0.10382438187689294 0.14664149212348307 0.010085829518110136</stand>
        <channel-parameters>0.08181315400749889 0.10613711754068754 0.07509568289163371 3.8095854991385335e-05 0.102965018622706 0.14813942439053804 0.0865691118387588</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="0.24280519778746437" sigma-channel="0.2267624005575325" sigma-noise="0.2990159518136188" total="0.44697437266383505">
        <stand>1.7901572418570208e-06 1.1194810396540106e-09 8.279802802028016e-05 2.6941296317643327e-09 3.0500907647194828e-21 0.21965908288889763 0.10346131861591963 8.279802802028827e-06</stand>
        <channel-parameters>0.08187205790184235 3.349562747235068e-05 8.607765640101877e-06 0.12984050908992545 0.021094984524456153 0.10685559269309122 0.12647718127342827</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="0.20599843513583752" sigma-channel="0.2521213273703695" sigma-noise="0.34422809656423803" total="0.47380745188066564">
        <stand>2.498658600136517e-06 9.556410406960386e-06 0.10085036679196895 2.2998342570098315e-05 7.607285201418004e-21 0.10351040442732021 0.14645288109258559 0.010085036679196894</stand>
        <channel-parameters>0.08182807441522184 0.10609626880296924 0.07516265445595685 8.42077792477317e-06 0.10294738798189274 0.14794699126863034 0.08646970616968948</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="0.19126106610577057" sigma-channel="0.2400218328966789" sigma-noise="0.3302689828720116" total="0.4508534980703935">
        <stand>4.98816563281931e-07 1.3498592646275533e-05 0.1425240881544845 3.248555102521995e-05 4.7007281197441436e-21 0.0731025203314476 0.10354017978555204 0.014252408815448451</stand>
        <channel-parameters>0.0818235238901119 0.1494516572754401 0.10300509008007444 0.05116969975043284 0.05372598524247554 0.11164553172381192 1.8541543455909263e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="0.20605075552151123" sigma-channel="0.25206386264150316" sigma-noise="0.3000860077708409" total="0.44276937197663224">
        <stand>2.3728886246912234e-06 9.55081123069234e-06 0.10079119967592383 2.2984867659704236e-05 6.593578564908293e-21 0.10371034842627541 0.14642616659497829 0.01007911996759238</stand>
        <channel-parameters>0.08181315400749889 0.10604603310306435 0.07509568289163371 3.8095854991385335e-05 0.102965018622706 0.14792189932728766 0.08645803110979475</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="0.9721203071508125" sigma-channel="0.6807368888715538" sigma-noise="0.2990159518136188" total="1.2238591188876753">
        <stand>1.7901572418570208e-06 1.1194810396533245e-09 2.415347204356858e-05 2.6941296317650147e-09 3.0142073439580772e-21 0.8794741717498114 0.4141775853514343 2.4153472043536143e-06</stand>
        <channel-parameters>0.08187205790184238 2.65828374831305e-05 8.607765640101877e-06 0.12984050908992548 0.021094984524456153 0.4277655838431489 0.5063721223874894</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="0.8245825288449461" sigma-channel="0.8208729375740708" sigma-noise="0.34422809656423803" total="1.213367919875109">
        <stand>2.4986586001365172e-06 9.556410406960386e-06 0.40356891312925686 2.2998342570098315e-05 7.46375151837238e-21 0.4144232149312835 0.5862535277975566 0.04035689131292568</stand>
        <channel-parameters>0.08182807441522184 0.4246345599348023 0.07516265445595684 8.420777924773172e-06 0.10294738798189274 0.5922344778143113 0.3461687020628795</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="0.7653002423280993" sigma-channel="0.761984029281414" sigma-noise="0.3302689828720116" total="1.1293279961263245">
        <stand>4.988165632819309e-07 1.3498592646275533e-05 0.5699780889123239 3.248555102521995e-05 1.5788705135018498e-21 0.29270354977204877 0.4145905444676362 0.056997808891232384</stand>
        <channel-parameters>0.0818235238901119 0.5982975257225794 0.10300509008007444 0.051169699750432826 0.05372598524247554 0.44704559988810116 7.686248635851428e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="0.8248119368248087" sigma-channel="0.8207252999414414" sigma-noise="0.3000860077708409" total="1.201647353075145">
        <stand>2.3728886246912234e-06 9.55081123069234e-06 0.40333253666825625 2.2984867659704236e-05 1.1841528851263873e-21 0.4151264773316456 0.5862429802011752 0.04033325366682562</stand>
        <channel-parameters>0.08181315400749889 0.42441184350631544 0.0750956828916337 3.8095854991385335e-05 0.102965018622706 0.5922314099672765 0.3461098262615892</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="0.9717604845867346" sigma-channel="0.6805127450949123" sigma-noise="0.2990159518136188" total="1.2234486401479479">
        <stand>1.7901572418570208e-06 1.1194810396533245e-09 0.00011798205546316154 2.694129631766546e-09 1.5788705135018498e-21 0.8791390356721228 0.4140446609963321 1.1798205546319392e-05</stand>
        <channel-parameters>0.08187205790184238 6.954270644572877e-05 8.607765640101877e-06 0.12984050908992548 0.021094984524456153 0.4276282986148352 0.5061867634699786</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="0.8243470085804794" sigma-channel="0.8206435606903889" sigma-noise="0.34422809656423803" total="1.2130526891781839">
        <stand>2.4986586001365172e-06 9.556410406960384e-06 0.40350193601989326 2.299834257009831e-05 2.870673660912454e-21 0.4142705760424824 0.5860767264266709 0.040350193601989326</stand>
        <channel-parameters>0.08182807441522184 0.42453476604563206 0.07516265445595684 8.420777924773172e-06 0.10294738798189274 0.5920558727183953 0.3460527511092308</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="0.7651978112171562" sigma-channel="0.7617210887224958" sigma-noise="0.3302689828720116" total="1.129081178810197">
        <stand>4.988165632819309e-07 1.3498592646275533e-05 0.5700253934939293 3.248555102521995e-05 2.7271399778668317e-21 0.29258616239354546 0.4144186143374651 0.057002539349392936</stand>
        <channel-parameters>0.0818235238901119 0.5981011670742519 0.10300509008007444 0.051169699750432826 0.05372598524247554 0.44686021069095994 7.578396134457635e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="0.8245683651098573" sigma-channel="0.8204743924552568" sigma-noise="0.3000860077708409" total="1.2013087985504005">
        <stand>2.3728886246912234e-06 9.55081123069234e-06 0.4032654427598445 2.298486765970423e-05 1.1841528851263873e-21 0.415012443881028 0.5860276546726703 0.04032654427598445</stand>
        <channel-parameters>0.08181315400749889 0.4243207590686922 0.0750956828916337 3.8095854991385335e-05 0.102965018622706 0.5920138849040261 0.34599874553262505</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="2.916001091711018" sigma-channel="1.994406234681287" sigma-noise="0.2990159518136188" total="3.5454377917592126">
        <stand>1.7901572418570214e-06 1.1194810396546019e-09 6.968954479440283e-05 2.694129631761618e-09 1.0549725703853269e-20 2.6380873791717447 1.2423998316992002 6.968954479438914e-06</stand>
        <channel-parameters>0.08187205790184236 0.0001227083814120076 8.607765640101877e-06 0.1298405090899255 0.02109498452445614 1.2831594663011323 1.5189310082449567</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="2.4735120604322747" sigma-channel="2.424832848496093" sigma-noise="0.34422809656423803" total="3.4808862720166296">
        <stand>2.4986586001365176e-06 9.55641040696039e-06 1.210639755477091 2.2998342570098325e-05 9.150272294158448e-21 1.2431170059050496 1.7585837820217844 0.12106397554770904</stand>
        <channel-parameters>0.08182807441522184 1.2738038859152367 0.07516265445595684 8.420777924773172e-06 0.10294738798189271 1.7765248283470176 1.0383901552349895</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="2.295798282038273" sigma-channel="2.2454164896479933" sigma-noise="0.3302689828720116" total="3.2282599902796423">
        <stand>4.988165632819307e-07 1.3498592646275537e-05 1.7099815761222097 3.248555102521996e-05 7.750818884463627e-21 0.877993261937643 1.2435997032727377 0.17099815761222092</stand>
        <channel-parameters>0.08182352389011191 1.7946962185194102 0.10300509008007444 0.05116969975043282 0.05372598524247551 1.340951410467162 0.00022950893406156793</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="2.474192232529298" sigma-channel="2.4243758486984435" sigma-noise="0.3000860077708409" total="3.476963771930972">
        <stand>2.3728886246912225e-06 9.550811230692339e-06 1.209930509283181 2.2984867659704236e-05 8.181419933600494e-21 1.245265398544319 1.7585136150750207 0.12099305092831801</stand>
        <channel-parameters>0.08181315400749885 1.273144446081323 0.07509568289163368 3.8095854991385335e-05 0.10296501862270598 1.7764767048385792 1.0382183980558033</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="2.9156412691446474" sigma-channel="1.9941767429277346" sigma-noise="0.2990159518136188" total="3.5450127548165864">
        <stand>1.7901572418570214e-06 1.1194810396545775e-09 0.00021179620546437594 2.6941296317608284e-09 7.212567573042541e-21 2.6377522430940568 1.2422669073440982 2.1179620546436232e-05</stand>
        <channel-parameters>0.08187205790184236 0.0001656682503743896 8.607765640101877e-06 0.1298405090899255 0.02109498452445614 1.2830221810728197 1.5187456493274472</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="2.4732765468919777" sigma-channel="2.4245999186111145" sigma-noise="0.34422809656423803" total="3.4805566545021454">
        <stand>2.4986586001365176e-06 9.556410406960387e-06 1.2105727919703595 2.2998342570098315e-05 1.1195627277558573e-20 1.2429643670162482 1.7584069806508986 0.12105727919703595</stand>
        <channel-parameters>0.08182807441522184 1.2737040920260658 0.07516265445595684 8.420777924773172e-06 0.10294738798189271 1.776346223251102 1.0382742042813409</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="2.295695843698944" sigma-channel="2.245148832562567" sigma-noise="0.3302689828720116" total="3.2280009740055804">
        <stand>4.988165632819307e-07 1.3498592646275533e-05 1.71002887109655 3.248555102521996e-05 8.504370720453146e-21 0.8778758745591398 1.2434277731425658 0.171002887109655</stand>
        <channel-parameters>0.08182352389011191 1.7944998598710833 0.10300509008007444 0.05116969975043282 0.05372598524247551 1.340766021270021 0.00022843040904762797</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="2.47394866754441" sigma-channel="2.424121054709286" sigma-noise="0.3000860077708409" total="3.476612792588422">
        <stand>2.3728886246912225e-06 9.550811230692339e-06 1.209863429001122 2.2984867659704236e-05 8.504370720453146e-21 1.2451513650937016 1.7582982895465158 0.12098634290011213</stand>
        <channel-parameters>0.08181315400749885 1.2730533616436996 0.07509568289163368 3.8095854991385335e-05 0.10296501862270598 1.7762591797753293 1.0381073173268391</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="5.831822270795303" sigma-channel="3.9796595026731403" sigma-noise="0.2990159518136188" total="7.066629415414376">
        <stand>1.7901572418570203e-06 1.1194810396544927e-09 0.00021048114136921404 2.694129631760326e-09 4.306010491368681e-21 5.276007190304647 2.4847332012208505 2.1048114136918672e-05</stand>
        <channel-parameters>0.08187205790184239 0.00026689669730514746 8.607765640101873e-06 0.12984050908992542 0.02109498452445616 2.5662502899881092 3.0377693370311594</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="4.946906352280707" sigma-channel="4.842447468361109" sigma-noise="0.34422809656423803" total="6.931065785615973">
        <stand>2.498658600136517e-06 9.556410406960386e-06 2.421246006242294 2.2998342570098315e-05 9.257922556442665e-21 2.4861576923656976 3.5170791633581255 0.24212460062422944</stand>
        <channel-parameters>0.08182807441522183 2.547557874885887 0.07516265445595684 8.420777924773173e-06 0.10294738798189276 3.552960354146078 2.076722334993155</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="4.591545353833934" sigma-channel="4.483073609666706" sigma-noise="0.3302689828720116" total="6.425676254453796">
        <stand>4.988165632819311e-07 1.3498592646275537e-05 3.4199868159467304 3.248555102521995e-05 7.104917310758325e-21 1.7559278301860348 2.487113441480389 0.3419986815946729</stand>
        <channel-parameters>0.08182352389011188 3.5892942577146583 0.10300509008007444 0.05116969975043283 0.053725985242475516 2.6818101263357534 0.0004584786056161545</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="4.9482626706694735" sigma-channel="4.8415239288235234" sigma-noise="0.3000860077708409" total="6.929336838642757">
        <stand>2.3728886246912225e-06 9.55081123069234e-06 2.4198274554267734 2.2984867659704225e-05 9.903824130147969e-21 2.490473780363329 3.5169195673857887 0.24198274554267732</stand>
        <channel-parameters>0.08181315400749892 2.5462433499438344 0.07509568289163371 3.8095854991385335e-05 0.10296501862270603 3.5528446471455344 2.0763812557471244</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="5.8314624482241" sigma-channel="3.979429489689843" sigma-noise="0.2990159518136188" total="7.066202932827501">
        <stand>1.7901572418570203e-06 1.1194810396542501e-09 0.0003524903591483437 2.6941296317613305e-09 8.827321507305798e-21 5.275672054226959 2.4846002768657476 3.5249035914831636e-05</stand>
        <channel-parameters>0.08187205790184239 0.0003098565662676977 8.607765640101873e-06 0.12984050908992542 0.02109498452445616 2.5661130047597953 3.0375839781136476</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="4.946670861439291" sigma-channel="4.842214196852883" sigma-noise="0.34422809656423803" total="6.9307347317640415">
        <stand>2.498658600136517e-06 9.556410406960387e-06 2.421179088652606 2.2998342570098325e-05 8.827321507305798e-21 2.4860050534768963 3.5169023619872393 0.24211790886526055</stand>
        <channel-parameters>0.08182807441522183 2.547458080996718 0.07516265445595684 8.420777924773173e-06 0.10294738798189276 3.5527817490501614 2.076606384039506</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="4.591442891097022" sigma-channel="4.4828054972793465" sigma-noise="0.3302689828720116" total="6.425415982618605">
        <stand>4.988165632819311e-07 1.3498592646275533e-05 3.420034078490789 3.248555102521995e-05 6.889616786189891e-21 1.7558104428075307 2.4869415113502176 0.3420034078490789</stand>
        <channel-parameters>0.08182352389011188 3.5890978990663296 0.10300509008007444 0.05116969975043283 0.053725985242475516 2.6816247371386117 0.0004574000806022134</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="4.948019128403511" sigma-channel="4.841268761144735" sigma-noise="0.3000860077708409" total="6.928984638801182">
        <stand>2.3728886246912225e-06 9.550811230692339e-06 2.419760421141831 2.298486765970423e-05 9.042622031874231e-21 2.4903597469127114 3.5167042418572843 0.24197604211418308</stand>
        <channel-parameters>0.08181315400749892 2.546152265506211 0.07509568289163371 3.8095854991385335e-05 0.10296501862270603 3.5526271220822827 2.0762701750181605</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="4.0948070044482447e-07" sigma-stand="4.5689779490867093e-10" bound="7.389177919445211e-10" sigma-canonical="5.812949577021718e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="1.524465161481726e-06" sigma-stand="1.0052339372745375e-05" bound="5.981843113153165e-05" sigma-canonical="1.0722902344235434e-05"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="2.2300990447528323e-06" sigma-stand="1.485510919527908e-05" bound="5.084632362390467e-08" sigma-canonical="1.0361037793446805e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="1.4246160289151668e-06" sigma-stand="8.76749337545229e-06" bound="5.9818420695453546e-05" sigma-canonical="3.7411248787516154e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.47560138819928e-08" sigma-stand="6.477152186503459e-11" bound="4.414351680517836e-11" sigma-canonical="1.0257557842010234e-07"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.71300908177068e-08" sigma-stand="2.0377249723464387e-11" bound="7.360854406315398e-11" sigma-canonical="1.0257556088392535e-07"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.345341496025824e-08" sigma-stand="4.6485483822286775e-11" bound="6.526913499097827e-11" sigma-canonical="1.025755623546407e-07"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="4.0903676517154845e-07" sigma-stand="1.8385424700851266e-10" bound="8.898117245007859e-10" sigma-canonical="6.063328267760164e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="1.57340250149979e-06" sigma-stand="1.0403298826588657e-05" bound="8.900087879193722e-05" sigma-canonical="1.0094364072428472e-05"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.4583572695199753e-06" sigma-stand="1.4620237330336838e-05" bound="6.66845139798386e-08" sigma-canonical="7.33356049498244e-06"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.4860331845756063e-06" sigma-stand="8.459853095027967e-06" bound="9.554191832119741e-08" sigma-canonical="7.333557822120602e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.623900765973788e-08" sigma-stand="5.168949927332724e-11" bound="1.213669576914492e-10" sigma-canonical="1.0699376135241125e-07"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.468530243070303e-08" sigma-stand="1.6488811012634326e-11" bound="7.470299897828877e-11" sigma-canonical="1.0699375545554767e-07"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.42400298361163e-08" sigma-stand="1.4360899862712543e-11" bound="6.2532583456096e-11" sigma-canonical="1.0699375535316911e-07"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="4.0918904346032847e-07" sigma-stand="4.640692595462205e-10" bound="4.352106179219377e-10" sigma-canonical="5.990303688712703e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="1.4220490247632212e-06" sigma-stand="1.0397908576294772e-05" bound="5.936331309039759e-05" sigma-canonical="1.0727305760644489e-05"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="2.2246147763910663e-06" sigma-stand="1.552439727289717e-05" bound="3.296612356395336e-08" sigma-canonical="1.0363122962506402e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="1.5217711398833885e-06" sigma-stand="5.1660142621524765e-06" bound="5.9363295269778104e-05" sigma-canonical="3.7489453262110125e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.426530349297179e-08" sigma-stand="7.097411379907381e-11" bound="5.852168965560759e-11" sigma-canonical="1.0570517692443856e-07"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.389908369552593e-08" sigma-stand="3.4980475544582603e-11" bound="6.155209955998861e-11" sigma-canonical="1.0570516134433793e-07"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.704411677117199e-08" sigma-stand="7.969665066553118e-12" bound="6.363056570389058e-11" sigma-canonical="1.0570515991092082e-07"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="4.089337776208029e-07" sigma-stand="1.6504287445643418e-10" bound="1.3063728895859648e-09" sigma-canonical="5.812174394091183e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.572268271709436e-06" sigma-stand="1.040423279180771e-05" bound="8.878476820040315e-05" sigma-canonical="1.0087653807666893e-05"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.4575044313440221e-06" sigma-stand="1.4620511546906464e-05" bound="8.789204556918926e-08" sigma-canonical="7.324320660405673e-06"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="1.4854061950953176e-06" sigma-stand="8.451164259886972e-06" bound="4.2545452086602925e-08" sigma-canonical="7.324320949589438e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.621878319275231e-08" sigma-stand="5.4390123727898756e-11" bound="6.345589667720927e-11" sigma-canonical="1.0256188966346223e-07"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.467110982444731e-08" sigma-stand="2.6450116582062717e-11" bound="1.0347071009017713e-10" sigma-canonical="1.0256188332181802e-07"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.422547967384893e-08" sigma-stand="1.4845979638559475e-11" bound="9.384518142189261e-11" sigma-canonical="1.0256188333888601e-07"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9549850964544888e-05" current="1e-10" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333319382653943" current="1e-05" limiting-channel="G3" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.39383700828437296" current="4.84813681109536e-06" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.004825549114756678" current="1.454441043328608e-05" limiting-channel="G1" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088761707177155" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333170882261006" current="1e-06" limiting-channel="G3" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
