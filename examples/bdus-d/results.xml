<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="0bdc0272ac2f6956f7eb105e675aec9a65f775bb908adfef3095ad719fd6a765" test-date="2026-11-20">
    <service-file path="service.xml" sha256="776f1c2c2999bde111676e9e64e2895f033761fe098bdabb60bec0a311dee7ea"/>
    <raw-files>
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.539230920810948" noise-sigma="4.474242306928127" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.4780113337387799" quantisation-floor="7.019006644447716e-173" adequacy-chi2="49.7684038232553" adequacy-dof="105" adequacy-p="0.9999990507390265" adequate="true">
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
        <row>0.008075049623420616 0.0004787224318601672 0.00013584809647452102 0.00026232052944486113 3.101188466926137e-05 7.907686611060241e-05 1.830458251886742e-05 -0.00317882218210836 0.00012318843911252996 0.0038142243090036497 -0.003097865234543744 -0.00011100137260841374 -0.003739366960426182 -1.4230690209863467e-05 3.265845023922829e-05 4.5997792008489845e-05 3.0100430657805688e-05 -5.66350763447468e-05 -2.0039137019433728e-05 -1.3120401883040062e-05 1.372856991524267e-06 4.6029029926262256e-05 -4.566676790597039e-06</row>
        <row>0.0004787224318601672 0.00020918662591313782 1.6055709495114011e-06 -1.74982281963306e-05 1.2890123531839226e-05 -1.9932734651641684e-06 1.2931602341379926e-06 -0.0001401683357992121 8.779330410200624e-05 0.0007621026168451785 0.00011745869236376755 -0.0006648976779076893 -0.00010115444677742826 -1.4942645212904956e-06 3.064792541966969e-06 3.9628658922843025e-06 2.1527731135874696e-06 -5.078479545693408e-06 -1.9476963436602067e-06 -1.2499046916289021e-06 4.879660446638021e-07 3.916021828433284e-06 -3.1084879192187997e-07</row>
        <row>0.00013584809647452102 1.6055709495114011e-06 0.00019846954362858805 -2.170626420913703e-07 -1.985862137745073e-06 8.436018784507573e-06 -1.0687688115550716e-06 -3.82028620636039e-05 0.0013185098690280679 -0.00017269631413210443 2.3353672921817774e-05 0.00057710508729377 7.979399424147042e-05 -6.329004615914057e-07 1.0438860985281024e-06 2.1576139933813013e-06 1.3216219671376434e-06 -2.517252215568545e-06 -1.0109697680347808e-06 -1.0150661268955247e-06 -7.24386694972555e-08 1.7479260550468625e-06 -2.073586577509154e-07</row>
        <row>0.00026232052944486113 -1.74982281963306e-05 -2.170626420913703e-07 0.00024017767573388985 1.8015251123612268e-06 1.951848788863843e-06 1.614327200312939e-06 -0.00014031443136968178 -0.00019618095835772885 0.0015581428293504043 -8.69346151466712e-05 0.0008073738083965875 -1.4446547170990317e-05 -4.5132470474682377e-07 1.1637069466494112e-06 1.6037699921200254e-06 1.314132096626982e-06 -2.3515020127961745e-06 -9.55728060098495e-07 -5.003413760254876e-07 -7.475936542690092e-07 2.0151691316552957e-06 -7.150958837261637e-07</row>
        <row>3.101188466926137e-05 1.2890123531839226e-05 -1.985862137745073e-06 1.8015251123612268e-06 2.0965099197210466 -0.22575709913027067 0.1897080871485018 7.526604635801687e-05 -0.00020612820105686484 0.00010248825430710916 0.0001262964785450092 -0.000159992953430947 3.0165284231797912e-05 -0.27356058862497323 0.4504071862308158 0.6729177106660201 0.3689423594408016 -0.800798605660363 -0.3491550871901845 -0.19542329328864624 0.03699295668981606 0.6459173115616037 -0.0450026987417511</row>
        <row>7.907686611060241e-05 -1.9932734651641684e-06 8.436018784507573e-06 1.951848788863843e-06 -0.22575709913027067 2.0943943758530694 0.2504774903886543 -0.00014538957298895465 0.00023201066961106966 0.0001135282902328743 -6.171215455483105e-05 -0.00015434152872630629 3.757371947970015e-05 -0.1959293337716835 0.3428027653424072 0.6255264537270534 0.4196426255128021 -0.7631252335487666 -0.2618619880087055 -0.2785735228203067 0.012983156522488205 0.521497073835413 -0.062139695904466524</row>
        <row>1.830458251886742e-05 1.2931602341379926e-06 -1.0687688115550716e-06 1.614327200312939e-06 0.1897080871485018 0.2504774903886543 2.6769810086589696 -1.0838718487479971e-05 -5.288840425475978e-06 0.00025987299503000064 9.872479296394277e-06 -0.00025188083165458147 1.2950941841358122e-05 -0.046821365483650054 0.15800611474573664 0.10511676021914092 0.1748808880169015 -0.28192925600801094 -0.07385956482431304 -0.0622144865415609 -0.1264696935086313 0.22508150841753502 -0.15318446709656902</row>
        <row>-0.00317882218210836 -0.0001401683357992121 -3.82028620636039e-05 -0.00014031443136968178 7.526604635801687e-05 -0.00014538957298895465 -1.0838718487479971e-05 0.058915297126224196 0.009681628179293394 -0.03478114571139065 -0.013240696675881378 0.0182985152806956 -0.0061188819637689575 1.776930256508266e-05 -4.02514543625395e-05 -2.7022470088277745e-05 -1.2826765924679756e-05 4.534915492915199e-05 8.187014761216051e-06 1.3749274438804034e-05 -1.2688010843977564e-05 -2.3373450869588522e-05 2.768335901829424e-06</row>
        <row>0.00012318843911252996 8.779330410200624e-05 0.0013185098690280679 -0.00019618095835772885 -0.00020612820105686484 0.00023201066961106966 -5.288840425475978e-06 0.009681628179293394 0.4206054034881343 0.11443782621779601 0.01807972166742974 -0.10967293876716268 -0.029999765740792286 -4.773599910542354e-06 2.7110131550394885e-05 5.436668233353656e-05 -4.5304471794624505e-05 -5.8490553675327155e-05 -4.4174426785656994e-05 -3.344299886856498e-06 3.5537980902573704e-06 3.951444652080698e-05 1.5027188725561236e-08</row>
        <row>0.0038142243090036497 0.0007621026168451785 -0.00017269631413210443 0.0015581428293504043 0.00010248825430710916 0.0001135282902328743 0.00025987299503000064 -0.03478114571139065 0.11443782621779601 0.6554537824650002 0.0049837634062577215 -0.07058914042309279 -0.10972121623506353 -3.322295119182939e-05 8.07879318148715e-05 0.00018847022769051422 4.478460156481252e-05 -0.00026176579731179494 -8.752891115896235e-05 -2.8576720083512023e-05 7.055234855304267e-06 0.00014456148141765954 -1.135455237529238e-05</row>
        <row>-0.003097865234543744 0.00011745869236376755 2.3353672921817774e-05 -8.69346151466712e-05 0.0001262964785450092 -6.171215455483105e-05 9.872479296394277e-06 -0.013240696675881378 0.01807972166742974 0.0049837634062577215 0.11159362274378135 -0.020510039560073884 -0.02095339798304746 -9.434928228842388e-06 2.577444090503167e-05 1.774772858744731e-05 2.1045342409359332e-05 -2.9273175099870807e-05 -5.6617821109816284e-06 -3.099276731376787e-05 7.1739017644968374e-06 1.656696982669606e-05 -2.3933585846561227e-06</row>
        <row>-0.00011100137260841374 -0.0006648976779076893 0.00057710508729377 0.0008073738083965875 -0.000159992953430947 -0.00015434152872630629 -0.00025188083165458147 0.0182985152806956 -0.10967293876716268 -0.07058914042309279 -0.02051003956007388 0.6361959438704057 -0.005240939372666955 4.488888033715175e-05 -0.00010651657680763281 -0.00025528533931780905 -7.757633532257959e-05 0.00031468098937969337 0.0001580224705827693 4.304231458281319e-05 -8.486042572565305e-05 -0.0002331696693452814 9.819888044528588e-06</row>
        <row>-0.003739366960426182 -0.00010115444677742826 7.979399424147042e-05 -1.4446547170990316e-05 3.0165284231797912e-05 3.757371947970015e-05 1.2950941841358122e-05 -0.0061188819637689575 -0.029999765740792286 -0.10972121623506353 -0.02095339798304746 -0.005240939372666955 0.16454598462052208 -9.264873505651129e-06 1.7928709389911524e-05 6.228559373796407e-06 2.029040773837498e-05 -3.508578362816404e-06 1.3923886428924492e-05 -5.082679003198468e-06 8.434034268418127e-07 -1.089298458094732e-05 -3.7558014994291485e-06</row>
        <row>-1.4230690209863467e-05 -1.4942645212904956e-06 -6.329004615914057e-07 -4.5132470474682377e-07 -0.27356058862497323 -0.1959293337716835 -0.046821365483650054 1.776930256508266e-05 -4.773599910542354e-06 -3.322295119182939e-05 -9.434928228842388e-06 4.488888033715175e-05 -9.264873505651129e-06 0.08322094194796442 -0.11279427485559707 -0.1966931068571261 -0.10561554716274904 0.21431246297262005 0.10204216979966364 0.048722778981852816 0.004851944852953348 -0.17565436641021684 0.011126970421310346</row>
        <row>3.265845023922829e-05 3.064792541966969e-06 1.0438860985281024e-06 1.1637069466494112e-06 0.4504071862308158 0.3428027653424072 0.15800611474573664 -4.02514543625395e-05 2.7110131550394885e-05 8.07879318148715e-05 2.577444090503167e-05 -0.00010651657680763281 1.7928709389911524e-05 -0.11279427485559707 0.6527186746022374 0.9576761701262209 0.37004040018619283 -0.9333949048839798 -0.7375884920549403 -0.1239577677761218 -0.10348071922391114 0.5485066760259097 -0.03952600221933585</row>
        <row>4.5997792008489845e-05 3.9628658922843025e-06 2.1576139933813013e-06 1.6037699921200254e-06 0.6729177106660201 0.6255264537270533 0.10511676021914089 -2.7022470088277745e-05 5.436668233353656e-05 0.00018847022769051422 1.774772858744731e-05 -0.00025528533931780905 6.228559373796407e-06 -0.1966931068571261 0.9576761701262209 9.661837309176612 1.1483308351478596 -6.666083500245671 -8.093325094548787 -0.19675625846231878 -3.6059602485559985 5.084439374293685 -0.13124276097228774</row>
        <row>3.0100430657805688e-05 2.1527731135874696e-06 1.3216219671376434e-06 1.314132096626982e-06 0.3689423594408016 0.4196426255128021 0.1748808880169015 -1.2826765924679756e-05 -4.5304471794624505e-05 4.478460156481252e-05 2.1045342409359332e-05 -7.757633532257959e-05 2.029040773837498e-05 -0.10561554716274904 0.37004040018619283 1.1483308351478596 0.6141506676251642 -0.8982182635808776 -0.9022105932856372 -0.10512953867032816 -0.3386045524848581 0.7054481480993249 -0.044237315397946064</row>
        <row>-5.66350763447468e-05 -5.078479545693408e-06 -2.517252215568545e-06 -2.3515020127961745e-06 -0.800798605660363 -0.7631252335487665 -0.28192925600801094 4.534915492915199e-05 -5.8490553675327155e-05 -0.00026176579731179494 -2.9273175099870807e-05 0.00031468098937969337 -3.5085783628164036e-06 0.21431246297262005 -0.9333949048839798 -6.666083500245671 -0.8982182635808776 5.767411762977582 5.669786636857245 0.23106631856733928 2.3279359060449174 -3.8400777961259056 0.12421622371772559</row>
        <row>-2.0039137019433728e-05 -1.9476963436602067e-06 -1.0109697680347808e-06 -9.55728060098495e-07 -0.3491550871901845 -0.2618619880087055 -0.07385956482431301 8.187014761216051e-06 -4.4174426785657e-05 -8.752891115896235e-05 -5.661782110981628e-06 0.0001580224705827693 1.3923886428924492e-05 0.10204216979966364 -0.7375884920549403 -8.093325094548787 -0.9022105932856372 5.669786636857245 7.36442517326339 0.10575833052131378 3.0767765894293486 -4.1592454777643795 0.07199001861528753</row>
        <row>-1.3120401883040062e-05 -1.2499046916289021e-06 -1.0150661268955247e-06 -5.003413760254876e-07 -0.19542329328864624 -0.2785735228203067 -0.0622144865415609 1.3749274438804034e-05 -3.344299886856498e-06 -2.8576720083512023e-05 -3.099276731376787e-05 4.304231458281319e-05 -5.082679003198468e-06 0.048722778981852816 -0.1239577677761218 -0.19675625846231878 -0.10512953867032816 0.23106631856733928 0.10575833052131378 0.11207642873461475 -0.003295676185972746 -0.16878512001516868 0.015463680719373344</row>
        <row>1.372856991524267e-06 4.879660446638021e-07 -7.24386694972555e-08 -7.475936542690092e-07 0.03699295668981606 0.012983156522488208 -0.1264696935086313 -1.2688010843977566e-05 3.5537980902573695e-06 7.055234855304264e-06 7.1739017644968374e-06 -8.486042572565305e-05 8.434034268418129e-07 0.004851944852953349 -0.10348071922391112 -3.6059602485559985 -0.3386045524848581 2.3279359060449174 3.0767765894293486 -0.003295676185972746 2.01827286783337 -1.9744577875616474 0.034806275287600455</row>
        <row>4.6029029926262256e-05 3.916021828433284e-06 1.7479260550468625e-06 2.0151691316552957e-06 0.6459173115616037 0.521497073835413 0.22508150841753502 -2.3373450869588522e-05 3.951444652080698e-05 0.00014456148141765954 1.656696982669606e-05 -0.0002331696693452814 -1.089298458094732e-05 -0.17565436641021684 0.5485066760259097 5.084439374293685 0.7054481480993249 -3.8400777961259056 -4.1592454777643795 -0.16878512001516868 -1.9744577875616474 3.3887764736037354 -0.11038492353308617</row>
        <row>-4.566676790597039e-06 -3.1084879192187997e-07 -2.073586577509154e-07 -7.150958837261637e-07 -0.0450026987417511 -0.062139695904466524 -0.15318446709656902 2.768335901829424e-06 1.5027188725561183e-08 -1.135455237529238e-05 -2.3933585846561227e-06 9.819888044528588e-06 -3.7558014994291485e-06 0.011126970421310346 -0.03952600221933585 -0.13124276097228774 -0.044237315397946064 0.12421622371772559 0.07199001861528753 0.015463680719373344 0.034806275287600455 -0.11038492353308617 0.09543503195696579</row>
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
        <physical-parameter name="alpha_x" value="0.0004250055441525902" sigma="1.1576604907254526e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7851028139521605" sigma="6.8385117022912024e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="3.687880512902225e-07" sigma="7.112270730849431e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.196406703837528e-07" sigma="7.672704289853917e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.80372717768842e-07" sigma="7.252528813519625e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.507770415930626" noise-sigma="4.494261649280592" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257" bias-instability="0.48481368110953593" bias-instability-data="0.346649232507008" quantisation-floor="2.0282212012046805e-174" adequacy-chi2="51.67330343623037" adequacy-dof="105" adequacy-p="0.9999972832325998" adequate="true">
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
        <row>0.008443652341484616 0.0005947413651622986 0.00016501908994563842 0.00022770427738739838 -2.4364315947477842e-05 4.313085538696793e-06 -1.7527570754073588e-05 -0.002972844347103763 0.0015022140820612857 0.0031743408053230256 -0.0028308465169549738 -0.00046648668674744613 -0.003465698856709822 -4.340025344114281e-06 -1.1361321198638272e-06 5.3581546491971214e-06 1.6767848788226296e-05 -1.2918927796525075e-05 -7.188843739820597e-06 -1.0676760112864385e-06 -9.319854806687168e-06 1.1692714999698079e-05 2.3537246906184272e-06</row>
        <row>0.0005947413651622986 0.0002468676168866504 -6.396093866016847e-07 -1.6456276847066247e-05 1.3851175826098425e-06 -1.0620470757513675e-07 -5.622884110030545e-06 0.0002308883809134372 0.00023487924958929542 0.0006583175863993742 0.0001886433791531034 -0.0006636923995131333 -0.0002213853842904167 -5.28412986112258e-07 1.6058088653257483e-08 3.795328420307987e-07 -2.3158542334735952e-07 -1.9536776150386571e-07 -8.035179404946996e-07 3.14385046552127e-08 -7.236310464027932e-08 3.9284137069012704e-07 9.783863595444784e-08</row>
        <row>0.00016501908994563842 -6.396093866016847e-07 0.00020394597727908592 -6.289277402912015e-08 -4.430729304311703e-07 4.602286658804365e-06 4.943662088545421e-07 -5.05174035750764e-05 0.0012319511491732547 -0.00029218009821232733 1.9334699087554455e-05 0.0006358258573359405 -1.5303679586834207e-06 -2.2476450943343346e-09 -4.809766029722102e-07 3.77876019224206e-07 2.2422099837574122e-07 -5.664949263484165e-07 -2.4766760640898413e-07 -4.781947814761802e-07 -1.3213930964652913e-07 -2.428441133704138e-07 -4.7161176943119745e-09</row>
        <row>0.00022770427738739838 -1.6456276847066244e-05 -6.289277402912015e-08 0.00021452325980625555 -9.266187932863097e-08 -4.1153760900752615e-07 1.2532658498541617e-05 -0.00016317641714022095 -0.00012320421980688355 0.001380568278819793 -2.877511458369596e-05 0.0006538483765260279 -4.81660981367722e-05 1.1375185439365614e-07 4.539243699208544e-09 -5.188212080810156e-07 -5.408003286790462e-08 -9.084446011993688e-08 -1.2252724490211008e-07 1.7994434847308696e-09 -3.1399934112782285e-07 -1.480812717887719e-07 -4.492082169822187e-07</row>
        <row>-2.4364315947477842e-05 1.3851175826098425e-06 -4.430729304311703e-07 -9.266187932863097e-08 1.8131168827212893 -0.28135243349006794 0.3853427538981348 8.74354325175283e-06 -5.691634440366015e-05 -0.00018051939550434658 3.3702687510125467e-06 6.874897431090336e-05 -2.226831522160725e-05 0.1509426055466161 0.06976857757038857 -0.15454558004033953 -1.0664360079725161 0.681620655317497 0.21881113535057403 0.07098727157175323 0.5879722095969171 -0.610666834264515 -0.09544194244341007</row>
        <row>4.313085538696793e-06 -1.0620470757513673e-07 4.602286658804365e-06 -4.1153760900752615e-07 -0.28135243349006794 4.644966620799168 -0.08447721175517402 -7.475106659908335e-07 3.2022232090025203e-05 2.602862529525197e-05 2.6762674637724893e-06 -0.0004975916873377192 2.2791231644831557e-06 -0.03715842141792131 -0.10248004873434191 0.0391880932471501 0.17825428356777157 -0.12631954350921915 -0.05543316984769292 -0.11349985746437721 -0.09938692576779912 0.014760580359631927 0.021430469895675645</row>
        <row>-1.7527570754073588e-05 -5.622884110030545e-06 4.943662088545421e-07 1.2532658498541617e-05 0.3853427538981348 -0.08447721175517402 2.510759317130276 -1.0775281116478196e-06 -1.6093424117050558e-05 -2.558145729128193e-05 -7.692227547148832e-07 3.827249671342827e-05 -0.0002351212600136017 0.10144369197602038 0.02114507216150574 -0.16657840589652637 -0.29201197008669605 0.22673593016823204 0.13269277828327525 0.021587670112729974 0.092228226580242 -0.20515656022006307 -0.12719191733991986</row>
        <row>-0.002972844347103763 0.00023088838091343716 -5.05174035750764e-05 -0.00016317641714022095 8.74354325175283e-06 -7.475106659908335e-07 -1.0775281116478196e-06 0.15451714335131395 -0.03100836580792018 -0.09734944889886231 -0.04803560777249361 0.06703653879989052 -0.007579905629763123 -1.0585533193089149e-07 2.8563675146055625e-06 -4.6141173723189084e-05 -1.3193833529293173e-05 1.648432765373642e-05 3.106105092632877e-05 1.4720364802937115e-07 2.2354896936304203e-05 -2.7939238876384986e-05 1.4191571733490878e-06</row>
        <row>0.0015022140820612857 0.00023487924958929542 0.0012319511491732547 -0.00012320421980688352 -5.691634440366015e-05 3.2022232090025203e-05 -1.6093424117050558e-05 -0.03100836580792018 0.3234768614375216 0.10592729196360716 -0.0012036206836875812 -0.0863670031439849 -0.012223930799504856 -1.0443883655910393e-05 -2.9721086091625662e-05 2.8021747430854332e-05 4.162757296643429e-05 -0.00012638255231999898 -5.904052834921575e-05 -6.11659823747075e-06 -2.4477109665009705e-05 5.835701166618546e-05 7.714542442980354e-06</row>
        <row>0.0031743408053230256 0.0006583175863993742 -0.00029218009821232733 0.001380568278819793 -0.00018051939550434658 2.602862529525197e-05 -2.558145729128193e-05 -0.09734944889886231 0.10592729196360716 0.6500683841854447 0.020034834747149798 -0.16248109758746498 -0.048212367842400086 -3.7405901883566044e-05 -1.5787356221986695e-05 2.192422050341228e-05 0.0001339649431783415 -0.00013621610765729176 -0.0002191783754899962 -7.446905559013096e-06 -8.897457552370518e-05 0.00014883081596663998 2.2865702826572188e-05</row>
        <row>-0.0028308465169549738 0.0001886433791531034 1.9334699087554455e-05 -2.877511458369596e-05 3.3702687510125467e-06 2.6762674637724893e-06 -7.692227547148832e-07 -0.04803560777249361 -0.0012036206836875812 0.020034834747149798 0.1395710433675349 -0.03953889712998792 -0.014377691637247482 -1.7010854063879569e-06 -2.56446175945838e-07 1.0329406229755862e-05 -7.568368939544101e-06 5.541498553132359e-06 -2.8081179489550662e-06 -1.2435632332096475e-07 -3.1598927654978554e-05 5.426641119961015e-06 2.4060584994861055e-06</row>
        <row>-0.00046648668674744613 -0.0006636923995131333 0.0006358258573359405 0.0006538483765260279 6.874897431090336e-05 -0.0004975916873377192 3.827249671342827e-05 0.06703653879989052 -0.0863670031439849 -0.16248109758746498 -0.03953889712998792 0.5800896460243012 -0.0034696786470152507 1.5645842050827022e-05 7.0102032550275174e-06 -7.715632961824807e-05 -5.225416182766621e-05 6.657479224641438e-05 0.00011618458335546108 -9.36967520376976e-08 4.184235614786936e-05 -0.00022746967448863609 -5.867902944089191e-06</row>
        <row>-0.003465698856709822 -0.0002213853842904167 -1.5303679586834207e-06 -4.81660981367722e-05 -2.226831522160725e-05 2.2791231644831557e-06 -0.0002351212600136017 -0.007579905629763123 -0.012223930799504856 -0.048212367842400086 -0.014377691637247482 -0.0034696786470152503 0.09215849723975005 -3.571769272604609e-06 -1.7971251402593191e-07 -1.5952307968245312e-05 1.649738906756434e-05 9.898523088349512e-06 1.841267535476515e-05 -1.0388815101332478e-06 -6.7376349071335205e-06 -4.100050472317885e-06 -1.915531714929483e-05</row>
        <row>-4.340025344114281e-06 -5.28412986112258e-07 -2.2476450943343346e-09 1.1375185439365614e-07 0.1509426055466161 -0.03715842141792131 0.10144369197602038 -1.0585533193089151e-07 -1.0443883655910393e-05 -3.7405901883566044e-05 -1.7010854063879569e-06 1.5645842050827022e-05 -3.571769272604609e-06 0.12967541149227185 0.009200714556497342 -0.15029162066405538 -0.20227067280101543 0.17941574796778392 0.14455402292082345 0.009095921602236707 0.15378167658258723 -0.17031985088848692 -0.02559536342514124</row>
        <row>-1.1361321198638272e-06 1.6058088653257483e-08 -4.809766029722102e-07 4.5392436992085404e-09 0.06976857757038857 -0.10248004873434191 0.02114507216150574 2.8563675146055625e-06 -2.9721086091625662e-05 -1.5787356221986695e-05 -2.56446175945838e-07 7.0102032550275174e-06 -1.7971251402593194e-07 0.009200714556497342 0.3030076039002344 0.26779278803151 -0.0441930987916825 -0.24620517219844268 -0.2637740805809425 -0.025935091040493786 0.024639029184862923 0.05104800780097757 -0.005313655218133089</row>
        <row>5.3581546491971214e-06 3.7953284203079875e-07 3.7787601922420597e-07 -5.188212080810157e-07 -0.1545455800403395 0.03918809324715009 -0.1665784058965264 -4.6141173723189084e-05 2.8021747430854332e-05 2.1924220503412278e-05 1.0329406229755862e-05 -7.715632961824807e-05 -1.5952307968245316e-05 -0.15029162066405538 0.26779278803151 7.736359372777679 0.673526829004259 -4.885043382530566 -6.274320735544627 -0.06403062337862316 -3.3703149793519436 4.1614240737865735 -0.01062011316156505</row>
        <row>1.6767848788226296e-05 -2.3158542334735952e-07 2.242209983757412e-07 -5.408003286790462e-08 -1.0664360079725161 0.17825428356777157 -0.29201197008669605 -1.3193833529293173e-05 4.162757296643429e-05 0.0001339649431783415 -7.568368939544101e-06 -5.225416182766621e-05 1.649738906756434e-05 -0.20227067280101543 -0.0441930987916825 0.673526829004259 0.9604147483594065 -0.7428446620022409 -0.6976978671505994 -0.0446953660181167 -0.6710440526475618 0.6981673708730478 0.07265829816531907</row>
        <row>-1.2918927796525075e-05 -1.953677615038657e-07 -5.664949263484165e-07 -9.08444601199368e-08 0.681620655317497 -0.12631954350921915 0.22673593016823207 1.648432765373642e-05 -0.00012638255231999898 -0.00013621610765729176 5.541498553132359e-06 6.657479224641438e-05 9.898523088349512e-06 0.17941574796778392 -0.24620517219844268 -4.885043382530566 -0.7428446620022409 4.171370393577976 4.224863742695246 0.08570804239018234 2.181502543026491 -2.935680493062319 -0.02979562088444118</row>
        <row>-7.188843739820597e-06 -8.035179404946996e-07 -2.476676064089841e-07 -1.2252724490211e-07 0.21881113535057403 -0.05543316984769291 0.13269277828327528 3.106105092632877e-05 -5.9040528349215755e-05 -0.0002191783754899962 -2.808117948955066e-06 0.00011618458335546108 1.8412675354765153e-05 0.14455402292082345 -0.2637740805809425 -6.274320735544627 -0.6976978671505994 4.224863742695246 5.6003128300654295 0.06783370198858776 2.7481682900829107 -3.497438403024837 -0.006574589635959178</row>
        <row>-1.0676760112864385e-06 3.14385046552127e-08 -4.781947814761802e-07 1.7994434847308704e-09 0.07098727157175323 -0.11349985746437721 0.021587670112729974 1.4720364802937112e-07 -6.11659823747075e-06 -7.446905559013095e-06 -1.2435632332096475e-07 -9.369675203769765e-08 -1.0388815101332478e-06 0.009095921602236707 -0.025935091040493786 -0.06403062337862316 -0.0446953660181167 0.08570804239018234 0.06783370198858776 0.08515961078921704 0.024749902682716228 -0.05477116286107253 -0.005425049671158986</row>
        <row>-9.319854806687168e-06 -7.236310464027932e-08 -1.321393096465291e-07 -3.1399934112782285e-07 0.5879722095969171 -0.09938692576779912 0.09222822658024202 2.2354896936304203e-05 -2.4477109665009705e-05 -8.897457552370518e-05 -3.1598927654978554e-05 4.184235614786935e-05 -6.7376349071335205e-06 0.15378167658258723 0.024639029184862927 -3.3703149793519436 -0.6710440526475618 2.181502543026491 2.7481682900829107 0.024749902682716228 2.16196500427068 -2.156747471137521 -0.0216022472836462</row>
        <row>1.1692714999698079e-05 3.9284137069012704e-07 -2.428441133704138e-07 -1.4808127178877197e-07 -0.610666834264515 0.014760580359631924 -0.20515656022006307 -2.7939238876384986e-05 5.835701166618546e-05 0.00014883081596663998 5.426641119961015e-06 -0.00022746967448863609 -4.100050472317885e-06 -0.17031985088848692 0.05104800780097757 4.1614240737865735 0.6981673708730478 -2.935680493062319 -3.497438403024837 -0.05477116286107253 -2.156747471137521 2.9350311362750494 0.024373536413975144</row>
        <row>2.3537246906184272e-06 9.783863595444784e-08 -4.716117694311975e-09 -4.492082169822187e-07 -0.09544194244341007 0.021430469895675645 -0.12719191733991986 1.4191571733490878e-06 7.714542442980354e-06 2.2865702826572188e-05 2.4060584994861055e-06 -5.867902944089191e-06 -1.915531714929483e-05 -0.02559536342514124 -0.005313655218133089 -0.01062011316156505 0.07265829816531907 -0.029795620884441182 -0.006574589635959179 -0.005425049671158986 -0.0216022472836462 0.024373536413975144 0.06022369201828734</row>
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
        <physical-parameter name="mu" value="-4.998892913074224e-06" sigma="4.593304486328651e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998734351433671e-06" sigma="3.959062438781712e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57042169835794" sigma="1.077329236507014e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5713330739482299" sigma="6.731665579798656e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-6.815277072587993e-07" sigma="7.321754664304259e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="4.194171024257381e-07" sigma="7.515472610828102e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="2.826721289060634e-07" sigma="7.493970213854841e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.504468905299224" noise-sigma="4.439053123112602" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257" bias-instability="0.6555312682281297" bias-instability-data="0.6555312682281297" quantisation-floor="3.428423988478659e-170" adequacy-chi2="43.55015406951178" adequacy-dof="105" adequacy-p="0.9999999825513116" adequate="true">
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
        <row>0.013206745009203769 0.0007942841607207784 0.000262295839471187 0.00039329759380850153 2.241025330798515e-05 -4.1442662694189665e-05 3.296094625129293e-05 -0.004686185019854494 0.004015205434413792 0.004957018811169333 -0.0044818649862923745 -0.0008812872445900441 -0.005071857062913619 -1.201140163401664e-05 -4.083091832169847e-05 4.580190530771204e-05 3.200814917455658e-05 -5.919313970293133e-05 -2.215881396224188e-05 3.7868856163084234e-06 -2.665898569518476e-06 6.030083268366607e-05 -8.207756050480601e-06</row>
        <row>0.0007942841607207784 0.000345328271820247 -5.221793642361688e-06 -2.6513925489299477e-05 1.1871873598315497e-05 4.934055178489787e-06 2.4698645301884535e-06 -0.00019486724433191537 0.0008418912190937919 0.00127229049778468 0.00010950066753617155 -0.001219730830851582 -0.00012780056320296776 -1.3062915003677162e-06 -3.4928160927691374e-06 3.8590313056837015e-06 2.2394165871354417e-06 -4.908698790030628e-06 -2.2468495388286317e-06 4.179174644483881e-07 -1.3158186659053685e-07 5.1026202622317856e-06 -6.071670694172856e-07</row>
        <row>0.000262295839471187 -5.221793642361688e-06 0.00031812328466089806 -7.421129543008549e-08 5.0954518134774845e-06 6.727590381583296e-06 1.517398581368942e-06 -0.00010666250417925184 0.0018075201216945916 -0.0005093141056636502 -5.654379616654962e-05 0.0009078416910315171 9.315796012468819e-05 -9.067930098924109e-09 -6.767519793176748e-07 1.9644773140450684e-08 2.3497655369478578e-07 -5.8448296219761755e-08 1.1701993705154346e-07 -4.102606643089861e-07 7.655329389744941e-08 -4.267268607144496e-07 -1.8265660142609852e-08</row>
        <row>0.00039329759380850153 -2.6513925489299477e-05 -7.421129543008549e-08 0.0003715275196810023 1.939190721173471e-06 4.488989933803288e-08 2.036179146663058e-06 -0.00013552821455381622 -0.00032314044995992693 0.0017872399895993269 -7.817012668488268e-05 0.0010404595936335634 -1.709318851003099e-06 -3.3906211879522103e-07 -1.3838942446248425e-06 9.371940576794247e-07 1.1831408531114388e-06 -1.8304754814675075e-06 -5.531631373365882e-07 1.4697414415971732e-07 -6.250533397413692e-07 1.977888626177222e-06 -8.474808975790559e-07</row>
        <row>2.241025330798515e-05 1.1871873598315497e-05 5.0954518134774845e-06 1.939190721173471e-06 1.9537777216944932 0.7563479270497399 0.34930844791422466 4.690706094529608e-05 0.00018051476260895998 1.6035684994523263e-05 0.0001039266677860487 -7.522800929376339e-07 4.607519571221035e-05 -0.23820118226021464 -0.5001147043420554 0.6080603566820677 0.31811843840363374 -0.7677845357317863 -0.37309975531068373 0.06352240309277497 -0.013323183431601444 0.79540523811063 -0.08508915019781177</row>
        <row>-4.1442662694189665e-05 4.934055178489787e-06 6.727590381583296e-06 4.488989933803288e-08 0.7563479270497399 1.4833979879543109 -0.14075205524231973 8.493350203426599e-05 0.00015204028029486427 -7.512559366282908e-06 4.78534943207908e-05 2.814371001037433e-06 -2.0246413510049385e-05 0.06312265084978891 0.05444421027239054 -0.19027755581115338 -0.11181441534536282 0.24746432473266505 0.10857884338341853 -0.1257883403859747 0.013368713908103362 -0.3622130386128761 0.035505568444707744</row>
        <row>3.296094625129293e-05 2.4698645301884535e-06 1.517398581368942e-06 2.036179146663058e-06 0.34930844791422466 -0.14075205524231973 2.93030650632583 -1.678013064739756e-05 1.7053022898992572e-05 0.00015916106741273759 2.683334348269552e-05 0.00015696843435672136 3.5634567710866135e-05 -0.08681602379858801 -0.36032720449073957 0.2842729178658752 0.30947564200698 -0.531771305750739 -0.1813940324438543 0.03542544021724096 -0.16840640617020525 0.5486904098785278 -0.2152734280096034</row>
        <row>-0.004686185019854494 -0.00019486724433191537 -0.00010666250417925183 -0.00013552821455381622 4.690706094529608e-05 8.493350203426599e-05 -1.678013064739756e-05 0.06581296856340257 -0.03934473993324198 -0.04841172643886493 -0.011922536375150176 0.037701872661616787 -0.006822778230182971 1.2723716910050142e-05 3.2029587073732775e-05 -2.5275521573807623e-05 -1.853151286055087e-05 2.5961099559773675e-05 1.1213102878047792e-05 -5.966242489800953e-06 3.0060615059855617e-06 -2.952294924209671e-05 4.213909962785892e-06</row>
        <row>0.004015205434413792 0.0008418912190937919 0.0018075201216945916 -0.00032314044995992693 0.00018051476260895998 0.00015204028029486427 1.7053022898992572e-05 -0.03934473993324198 0.4254775988540519 0.1263542460053534 -0.0313650354738099 -0.0952559698734666 -0.02987377624321228 -8.742025822985598e-06 -2.5596911074907713e-05 1.9221634912079608e-05 4.76779734559035e-05 -2.208423206320947e-05 -5.806560057015851e-07 -8.817884626924766e-07 -3.493830007217359e-06 2.6376956881069304e-05 -3.7051265931466385e-06</row>
        <row>0.004957018811169333 0.00127229049778468 -0.0005093141056636502 0.0017872399895993269 1.6035684994523263e-05 -7.512559366282908e-06 0.00015916106741273759 -0.04841172643886493 0.1263542460053534 0.6495898290905792 0.006794981983163632 -0.21954767226038496 -0.08939960266468053 -7.261380042673826e-06 -1.045530373128439e-05 3.8650456474172186e-05 1.1108442029748802e-05 3.673880854000837e-05 -1.9149760435307655e-05 3.774796689331045e-06 -2.295255825730981e-05 2.0472531482869948e-05 -4.01790902508857e-06</row>
        <row>-0.0044818649862923745 0.00010950066753617155 -5.654379616654962e-05 -7.817012668488268e-05 0.0001039266677860487 4.78534943207908e-05 2.683334348269552e-05 -0.011922536375150176 -0.0313650354738099 0.006794981983163632 0.11459541480268678 -0.01892489526162832 -0.019923449232188833 -1.1249463817574473e-05 -3.735804082566157e-05 2.6079742607007563e-05 2.4454538530938447e-05 -3.806688246053399e-05 -8.310441530012796e-06 1.887553984746016e-05 -3.6836264432044823e-06 4.022239261386597e-05 -6.546449434649296e-06</row>
        <row>-0.0008812872445900441 -0.001219730830851582 0.0009078416910315171 0.0010404595936335634 -7.522800929376339e-07 2.8143710010374336e-06 0.00015696843435672136 0.037701872661616787 -0.0952559698734666 -0.21954767226038496 -0.01892489526162832 0.6518966903704377 -8.475001860573856e-05 2.2317037594462614e-06 -4.484292537497139e-06 8.385011567165125e-06 2.98232928998846e-07 -1.943532850328603e-05 -5.315561090700615e-07 -4.90727239503451e-06 4.8887245668007335e-05 2.969512696719455e-06 -2.603568869091926e-06</row>
        <row>-0.005071857062913619 -0.00012780056320296776 9.315796012468819e-05 -1.709318851003099e-06 4.607519571221035e-05 -2.0246413510049385e-05 3.5634567710866135e-05 -0.006822778230182971 -0.029873776243212278 -0.08939960266468053 -0.019923449232188833 -8.475001860573845e-05 0.16224900653459462 -1.3435754817803431e-05 -4.193421820247489e-05 5.184052631191803e-05 3.318544651151205e-05 -6.987340508381465e-05 -2.7048355959426678e-05 1.3856567786189217e-06 -6.079954088545849e-06 7.341650270684409e-05 -9.269042379549269e-06</row>
        <row>-1.201140163401664e-05 -1.3062915003677162e-06 -9.067930098924109e-09 -3.3906211879522103e-07 -0.23820118226021464 0.06312265084978891 -0.08681602379858801 1.2723716910050142e-05 -8.742025822985598e-06 -7.261380042673826e-06 -1.1249463817574473e-05 2.231703759446261e-06 -1.3435754817803431e-05 0.07462617298815545 0.12460139560629366 -0.18127793451109284 -0.09374994555428288 0.20632749962551084 0.10835461788891125 -0.015950839108332227 0.01792068782081919 -0.2132606336570131 0.021127955153817567</row>
        <row>-4.083091832169847e-05 -3.4928160927691374e-06 -6.767519793176748e-07 -1.3838942446248425e-06 -0.5001147043420554 0.05444421027239054 -0.36032720449073957 3.2029587073732775e-05 -2.5596911074907713e-05 -1.045530373128439e-05 -3.735804082566157e-05 -4.484292537497139e-06 -4.193421820247489e-05 0.12460139560629366 0.839047370934622 -0.3557628608293041 -0.4691998222032071 0.39396944746085877 0.08816997590156889 -0.05280362030107126 0.14154442459709593 -0.7035754190589998 0.089902676317209</row>
        <row>4.580190530771204e-05 3.8590313056837015e-06 1.9644773140450658e-08 9.371940576794247e-07 0.6080603566820677 -0.1902775558111534 0.2842729178658752 -2.5275521573807623e-05 1.9221634912079608e-05 3.8650456474172186e-05 2.6079742607007563e-05 8.385011567165129e-06 5.184052631191803e-05 -0.18127793451109284 -0.3557628608293041 7.942204704134292 0.9727208027511215 -5.177715433764536 -6.365670908917633 0.0065830164862470415 -3.226686039306469 4.8990162079960555 -0.1774768505820938</row>
        <row>3.200814917455658e-05 2.2394165871354417e-06 2.3497655369478578e-07 1.1831408531114388e-06 0.31811843840363374 -0.11181441534536282 0.30947564200698 -1.853151286055087e-05 4.76779734559035e-05 1.1108442029748802e-05 2.4454538530938447e-05 2.982329289988462e-07 3.318544651151205e-05 -0.09374994555428288 -0.4691998222032071 0.9727208027511215 0.6508010710976088 -0.7535736655954496 -0.7275166649955815 0.02761391351948321 -0.3739154383585544 0.8679317309591064 -0.07782418292571407</row>
        <row>-5.919313970293133e-05 -4.908698790030628e-06 -5.844829621976174e-08 -1.8304754814675075e-06 -0.7677845357317863 0.24746432473266508 -0.5317713057507389 2.5961099559773675e-05 -2.2084232063209473e-05 3.673880854000837e-05 -3.806688246053399e-05 -1.943532850328603e-05 -6.987340508381465e-05 0.20632749962551084 0.39396944746085877 -5.177715433764536 -0.7535736655954496 4.55504480034924 4.164596009585166 -0.020915675352629667 1.6954580869601428 -3.493125466651038 0.18722083940332568</row>
        <row>-2.215881396224188e-05 -2.2468495388286317e-06 1.1701993705154348e-07 -5.531631373365881e-07 -0.37309975531068373 0.10857884338341853 -0.18139403244385427 1.121310287804779e-05 -5.806560057015878e-07 -1.9149760435307658e-05 -8.310441530012796e-06 -5.315561090700649e-07 -2.7048355959426678e-05 0.10835461788891125 0.0881699759015689 -6.365670908917633 -0.7275166649955815 4.164596009585166 5.6177756152905935 0.013641364861027856 2.6679251523335363 -3.884629641780477 0.09942288059203638</row>
        <row>3.7868856163084234e-06 4.179174644483881e-07 -4.102606643089861e-07 1.4697414415971732e-07 0.06352240309277497 -0.1257883403859747 0.03542544021724096 -5.966242489800953e-06 -8.817884626924766e-07 3.774796689331045e-06 1.887553984746016e-05 -4.90727239503451e-06 1.3856567786189217e-06 -0.015950839108332227 -0.05280362030107126 0.0065830164862470415 0.02761391351948321 -0.020915675352629667 0.013641364861027856 0.07409211161044223 -0.0033887288578549686 0.051424557399689326 -0.008916462477370986</row>
        <row>-2.665898569518476e-06 -1.3158186659053682e-07 7.655329389744942e-08 -6.250533397413692e-07 -0.013323183431601444 0.013368713908103364 -0.16840640617020525 3.0060615059855617e-06 -3.4938300072173593e-06 -2.295255825730981e-05 -3.683626443204482e-06 4.888724566800733e-05 -6.079954088545849e-06 0.01792068782081919 0.14154442459709593 -3.226686039306469 -0.3739154383585544 1.6954580869601428 2.6679251523335363 -0.0033887288578549686 2.0482362094407387 -2.0563538395242027 0.044922908746144595</row>
        <row>6.030083268366607e-05 5.1026202622317856e-06 -4.267268607144496e-07 1.977888626177222e-06 0.79540523811063 -0.3622130386128761 0.5486904098785278 -2.9522949242096706e-05 2.6376956881069304e-05 2.0472531482869948e-05 4.022239261386596e-05 2.9695126967194567e-06 7.341650270684409e-05 -0.2132606336570131 -0.7035754190589998 4.8990162079960555 0.8679317309591064 -3.493125466651038 -3.8846296417804766 0.051424557399689326 -2.0563538395242027 3.8988687353514497 -0.19176394152151785</row>
        <row>-8.207756050480601e-06 -6.071670694172856e-07 -1.8265660142609856e-08 -8.474808975790559e-07 -0.08508915019781177 0.035505568444707744 -0.21527342800960336 4.213909962785892e-06 -3.7051265931466385e-06 -4.01790902508857e-06 -6.546449434649296e-06 -2.603568869091926e-06 -9.269042379549269e-06 0.021127955153817567 0.089902676317209 -0.1774768505820938 -0.07782418292571407 0.18722083940332568 0.09942288059203638 -0.008916462477370986 0.044922908746144595 -0.19176394152151785 0.11144025699526239</row>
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
        <physical-parameter name="mu" value="3.6656530377541872e-06" sigma="5.747036980592051e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.000876119253568e-06" sigma="3.9341695637860153e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="3.141870317718883" sigma="1.2101623217795151e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7857855881337259" sigma="4.906362895069589e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="4.928167709559087e-07" sigma="9.036250266918204e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="2.971981677180273e-07" sigma="9.160556834717656e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-3.8321583705558246e-07" sigma="9.657424036228455e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.497042728513305" noise-sigma="4.444320995633394" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257" bias-instability="0.6187902772414691" bias-instability-data="0.6187902772414691" quantisation-floor="1.3612115373404845e-170" adequacy-chi2="36.96841353552742" adequacy-dof="105" adequacy-p="0.9999999999217175" adequate="true">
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
        <row>0.012321767977479064 0.0008319204623252429 0.00023460668309809344 0.00033643190569444115 -1.626446954871128e-05 2.7506434477851205e-06 -1.4616752687024474e-05 -0.003983901123756543 0.0019800196772778054 0.004153063814439544 -0.003809542353561053 -0.0005205920094514873 -0.004561851154014517 -2.7515864109826e-06 -7.829738438076099e-07 3.7612396757681853e-06 1.1268002130546202e-05 -8.777107845575864e-06 -4.845400860988659e-06 -6.690808740922845e-07 -6.158488265367623e-06 8.008506034844456e-06 1.580880795862992e-06</row>
        <row>0.0008319204623252429 0.0003496615289291242 -1.364234998946027e-06 -2.3755177940026034e-05 6.931483211645713e-07 2.9190828996129676e-08 -5.880766155700285e-06 0.00025321909936431674 0.00033768080681770215 0.0008828158645709224 0.0002075188882923647 -0.0008689010315414214 -0.0002604507738153615 -6.758660589735061e-07 -2.7268980410435037e-08 4.301027677396628e-07 2.77134695977724e-07 -5.549770879754928e-07 -9.565167081468479e-07 -3.061261435034797e-09 -3.811615433634911e-07 7.096812009076977e-07 1.6486020379222304e-07</row>
        <row>0.00023460668309809344 -1.364234998946027e-06 0.00029378092513054714 -6.573775824461793e-07 -1.2023212231514255e-06 3.474545886940038e-06 2.458874738232262e-07 -6.493614466916988e-05 0.0016220090527569297 -0.00038412952106796556 1.7847438661093872e-05 0.0008317147004350078 1.054438898386507e-05 -1.397990881992466e-07 -5.678325223555579e-07 3.9021682206952623e-07 7.394644433010914e-07 -8.423761114348625e-07 -3.5642110430507754e-07 -5.286211136509278e-07 -4.312390649023343e-07 2.9054357057234243e-08 6.301512241604538e-08</row>
        <row>0.00033643190569444115 -2.3755177940026034e-05 -6.573775824461793e-07 0.00031629725645975946 -2.860267851299942e-07 3.1714506357326037e-06 1.2643732924660225e-05 -0.0002026786942512721 -0.00018602462249063217 0.0017980507071300145 -4.375309175911349e-05 0.0008796747439765086 -5.378036946147465e-05 9.958368257511761e-08 8.265462529688288e-09 -6.205244129925135e-07 5.984744528640722e-08 -1.2380450016518154e-07 -4.9967795279300325e-08 -1.4649873029970502e-09 -4.344646457050026e-07 -9.028600362086855e-08 -4.542490423396092e-07</row>
        <row>-1.626446954871128e-05 6.931483211645713e-07 -1.2023212231514253e-06 -2.860267851299942e-07 1.8543406764172514 -0.2845659476171112 0.37715610102970304 6.07336125765368e-06 -3.653805937121356e-05 -0.00013230778514559255 8.294621717943995e-06 4.4260586970171205e-05 -1.265935266059921e-05 0.14046448372407588 0.07041417778740237 -0.1525558461738371 -1.0770804732185 0.6822570222625922 0.20827036560941736 0.07177561031854404 0.5896557426008913 -0.6105142330217331 -0.09304491572609835</row>
        <row>2.7506434477851205e-06 2.9190828996129683e-08 3.474545886940038e-06 3.1714506357326037e-06 -0.2845659476171112 4.6874006518283755 -0.08542877086325049 -1.3480308972862637e-07 2.3519226917300454e-05 1.8440427121443763e-05 -5.35721250607677e-07 -0.0003530758530125344 3.362570844844268e-06 -0.036604447419410616 -0.11269938792039082 0.03959924024318527 0.17944596494258683 -0.12675491084519536 -0.05490615678938093 -0.1237513570381912 -0.09929797151116589 0.005820942273178937 0.021725326548963805</row>
        <row>-1.4616752687024474e-05 -5.880766155700285e-06 2.458874738232262e-07 1.2643732924660225e-05 0.37715610102970304 -0.08542877086325049 2.5592443463248085 -4.1332166750572155e-06 -1.156441884403839e-05 -1.410147651418047e-05 -3.93095719279055e-06 2.926700623491556e-05 -0.00017073028935365346 0.10363613505365935 0.021388553351921313 -0.1785283778546218 -0.28972591490449834 0.22687124911200013 0.13489599988636966 0.02188706875766203 0.08011327289596573 -0.20498580323896257 -0.13859585503521443</row>
        <row>-0.003983901123756543 0.00025321909936431674 -6.493614466916988e-05 -0.0002026786942512721 6.07336125765368e-06 -1.3480308972862637e-07 -4.1332166750572155e-06 0.1563426568463532 -0.031362969864481706 -0.0984089227980812 -0.04806043006001715 0.0675216496672206 -0.007395466489648906 -1.3965097298455395e-06 2.6351647328438144e-06 -3.748352854438741e-05 -1.07515820057512e-05 1.2741181530385342e-05 2.5077650080817906e-05 4.044462985818286e-08 1.875891195788107e-05 -2.2956286100868862e-05 1.330542204953331e-06</row>
        <row>0.0019800196772778054 0.00033768080681770215 0.0016220090527569297 -0.00018602462249063217 -3.653805937121356e-05 2.3519226917300454e-05 -1.156441884403839e-05 -0.0313629698644817 0.33026424786678504 0.10707226119314296 -0.001215425411842686 -0.08715829788801098 -0.012467616070971717 -6.813784178285282e-06 -3.024920231055452e-05 2.3736116254982086e-05 2.7592218759456628e-05 -9.276935611920804e-05 -4.7032283808039034e-05 -5.686887384447654e-06 -1.740593540274033e-05 4.33763737212426e-05 5.409202052303612e-06</row>
        <row>0.004153063814439544 0.0008828158645709224 -0.00038412952106796556 0.0017980507071300145 -0.00013230778514559255 1.8440427121443763e-05 -1.4101476514180471e-05 -0.0984089227980812 0.10707226119314296 0.6608380316664539 0.020160093135318753 -0.16409644210316737 -0.04926984120149417 -2.782522986797604e-05 -1.3679324964973846e-05 1.3689984387495261e-05 0.00010050427052605158 -0.00010795021467504999 -0.00016999568238777176 -5.226026126869881e-06 -7.256966192346816e-05 0.00012027582450363401 1.5594292169189938e-05</row>
        <row>-0.003809542353561053 0.0002075188882923647 1.7847438661093872e-05 -4.375309175911349e-05 8.294621717943995e-06 -5.35721250607677e-07 -3.93095719279055e-06 -0.04806043006001715 -0.0012154254118426858 0.020160093135318753 0.1412636023701423 -0.03995874666486245 -0.01427337569673694 -8.695265267129815e-07 2.9155060732082408e-08 6.940117125018644e-06 -1.1042373612700499e-05 7.896215894144723e-06 -6.441898278786728e-07 -1.4041381971059318e-07 -2.271563827238972e-05 1.2071964287069572e-06 1.408853456214193e-06</row>
        <row>-0.0005205920094514873 -0.0008689010315414214 0.0008317147004350078 0.0008796747439765086 4.4260586970171205e-05 -0.0003530758530125344 2.926700623491556e-05 0.0675216496672206 -0.08715829788801098 -0.16409644210316737 -0.03995874666486245 0.588909659725214 -0.0035061980712073303 1.1369854702737258e-05 6.364949889891935e-06 -7.026586646132759e-05 -3.5796417829208096e-05 4.76400162193105e-05 0.00010040399949938069 -7.845116932636574e-07 2.9713456825325704e-05 -0.00018077041220416034 -4.591819392973088e-06</row>
        <row>-0.004561851154014517 -0.0002604507738153615 1.054438898386507e-05 -5.378036946147465e-05 -1.265935266059921e-05 3.362570844844268e-06 -0.00017073028935365346 -0.007395466489648906 -0.012467616070971717 -0.04926984120149417 -0.01427337569673694 -0.0035061980712073303 0.09412139633992227 -1.991474162127015e-06 2.1923184546108504e-07 -1.1976923395250107e-05 1.0086073971458195e-05 1.0439438115402687e-05 1.3452319713974495e-05 -6.463162436738637e-07 -3.816077004434532e-06 -6.18128278107502e-06 -1.440504856583757e-05</row>
        <row>-2.7515864109826e-06 -6.758660589735061e-07 -1.397990881992466e-07 9.958368257511761e-08 0.14046448372407588 -0.036604447419410616 0.10363613505365935 -1.3965097298455395e-06 -6.813784178285282e-06 -2.782522986797604e-05 -8.695265267129815e-07 1.1369854702737258e-05 -1.991474162127015e-06 0.13279894475134216 0.009040059287883194 -0.1517773024916165 -0.20043803663193793 0.18018605121048822 0.14770231902565711 0.00896106987935633 0.15377184384835602 -0.17122517804382836 -0.026132944001723363</row>
        <row>-7.829738438076099e-07 -2.726898041043504e-08 -5.678325223555578e-07 8.265462529688288e-09 0.07041417778740237 -0.11269938792039082 0.021388553351921313 2.6351647328438144e-06 -3.024920231055452e-05 -1.3679324964973846e-05 2.9155060732082395e-08 6.364949889891935e-06 2.1923184546108499e-07 0.009040059287883196 0.3092856445246064 0.27149535285134374 -0.04438928265102758 -0.24994740260216458 -0.26771902764213495 -0.0238565971286141 0.024562017004041377 0.05393566112408843 -0.005375629541732295</row>
        <row>3.7612396757681853e-06 4.3010276773966284e-07 3.902168220695262e-07 -6.205244129925135e-07 -0.1525558461738371 0.039599240243185264 -0.17852837785462183 -3.748352854438741e-05 2.3736116254982086e-05 1.3689984387495258e-05 6.940117125018643e-06 -7.026586646132759e-05 -1.1976923395250107e-05 -0.1517773024916165 0.27149535285134374 7.830382363488862 0.6808843187386239 -4.942031518576767 -6.350295770414547 -0.06455343160900652 -3.4063395805363297 4.209164844278279 -0.008619309348781549</row>
        <row>1.1268002130546202e-05 2.77134695977724e-07 7.394644433010914e-07 5.984744528640722e-08 -1.0770804732185 0.17944596494258683 -0.28972591490449834 -1.07515820057512e-05 2.7592218759456628e-05 0.00010050427052605158 -1.1042373612700499e-05 -3.5796417829208096e-05 1.0086073971458195e-05 -0.20043803663193793 -0.04438928265102758 0.6808843187386239 0.9678012425730069 -0.7477521189711415 -0.7026277329313266 -0.04498923652337175 -0.6755969491250264 0.7027805699436106 0.07209665504050976</row>
        <row>-8.777107845575864e-06 -5.549770879754928e-07 -8.423761114348625e-07 -1.2380450016518146e-07 0.6822570222625922 -0.12675491084519536 0.22687124911200013 1.2741181530385342e-05 -9.276935611920804e-05 -0.00010795021467504999 7.896215894144723e-06 4.76400162193105e-05 1.0439438115402687e-05 0.18018605121048822 -0.24994740260216458 -4.942031518576767 -0.7477521189711415 4.217918170615353 4.274098477760236 0.0862414046370203 2.204206799216254 -2.967203806588209 -0.02936437847262803</row>
        <row>-4.845400860988659e-06 -9.565167081468479e-07 -3.564211043050775e-07 -4.996779527930023e-08 0.20827036560941736 -0.054906156789380926 0.1348959998863697 2.5077650080817906e-05 -4.7032283808039034e-05 -0.00016999568238777176 -6.441898278786721e-07 0.00010040399949938069 1.3452319713974497e-05 0.14770231902565711 -0.26771902764213495 -6.350295770414547 -0.7026277329313266 4.274098477760236 5.670522005186386 0.06812858241252 2.7791560953163055 -3.5376538622402665 -0.006649811534753802</row>
        <row>-6.690808740922845e-07 -3.0612614350347988e-09 -5.286211136509278e-07 -1.4649873029970502e-09 0.07177561031854404 -0.1237513570381912 0.02188706875766203 4.044462985818285e-08 -5.686887384447654e-06 -5.226026126869881e-06 -1.4041381971059318e-07 -7.845116932636574e-07 -6.463162436738637e-07 0.00896106987935633 -0.0238565971286141 -0.06455343160900652 -0.04498923652337175 0.0862414046370203 0.06812858241252 0.08809119785571398 0.024730585382363363 -0.05279280708709608 -0.005498344830967854</row>
        <row>-6.158488265367623e-06 -3.811615433634911e-07 -4.312390649023343e-07 -4.344646457050026e-07 0.5896557426008913 -0.09929797151116587 0.08011327289596573 1.875891195788107e-05 -1.740593540274033e-05 -7.256966192346817e-05 -2.271563827238972e-05 2.9713456825325704e-05 -3.816077004434532e-06 0.15377184384835602 0.02456201700404138 -3.4063395805363297 -0.6755969491250264 2.204206799216254 2.7791560953163055 0.024730585382363363 2.1870842355354734 -2.179460400589919 -0.01863279466150148</row>
        <row>8.008506034844456e-06 7.096812009076977e-07 2.9054357057234243e-08 -9.028600362086862e-08 -0.6105142330217331 0.005820942273178933 -0.20498580323896257 -2.295628610086886e-05 4.33763737212426e-05 0.00012027582450363401 1.207196428706957e-06 -0.0001807704122041603 -6.18128278107502e-06 -0.17122517804382836 0.05393566112408843 4.209164844278279 0.7027805699436106 -2.967203806588209 -3.5376538622402665 -0.05279280708709608 -2.179460400589919 2.9689496732701866 0.023868997343197758</row>
        <row>1.580880795862992e-06 1.6486020379222304e-07 6.301512241604538e-08 -4.542490423396092e-07 -0.09304491572609835 0.021725326548963805 -0.13859585503521443 1.3305422049533307e-06 5.409202052303612e-06 1.5594292169189938e-05 1.408853456214193e-06 -4.591819392973088e-06 -1.440504856583757e-05 -0.026132944001723363 -0.005375629541732295 -0.008619309348781549 0.07209665504050976 -0.02936437847262803 -0.006649811534753802 -0.005498344830967854 -0.01863279466150148 0.023868997343197758 0.06358616848510963</row>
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
        <physical-parameter name="mu" value="-7.356965142023274e-06" sigma="5.548382633738882e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.998387067297351e-06" sigma="3.997037293745245e-11" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="1.5703013541677993" sigma="1.0821612850570974e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5705567279618013" sigma="6.80618074984007e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-3.569699356942831e-07" sigma="8.889354349475828e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.825200848084228e-07" sigma="8.984625956934226e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="4.7410569302057247e-07" sigma="8.946285605957223e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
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
          <canonical-parameter name="mu" value="5.315074494432622e-06" sigma-noise="5.812949309422499e-07" sigma-stand="3.269724772875128e-10" sigma-total="5.813002311204834e-07" unit="rad/s" sigma-model="2.4607012357013555e-09">
            <stand-contributions>4.154256332557281e-28 2.595023813535191e-28 3.986305905712976e-11 1.032907943022522e-27 4.973495165891834e-11 3.136100563178073e-10 6.694186994097005e-11 3.986305905712975e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.999482181712049e-06" sigma-noise="4.356697491159983e-12" sigma-stand="3.981519566340347e-11" sigma-total="1.99292438872289e-09" unit="rad/s per reading unit" sigma-model="1.992521866516842e-09">
            <stand-contributions>9.032370580813653e-35 1.4780936214176938e-33 3.7496116691009765e-11 9.55827760793475e-34 0.0 1.2854236325854479e-11 7.721353896844444e-15 3.7496116691009756e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="3.905741699720086e-07" sigma-noise="1.0257554934500018e-07" sigma-stand="5.926423059704886e-11" sigma-total="1.026083386160589e-07" unit="rad/s/(m/s^2)" sigma-model="2.593128972922415e-09">
            <stand-contributions>7.958298082465493e-13 8.421833149199675e-12 4.899153605057886e-11 2.0267882561053652e-11 7.600455361716144e-12 2.1979210498977144e-11 8.054589969077214e-12 4.899153605057886e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-5.580172214488181e-07" sigma-noise="1.0257554933501671e-07" sigma-stand="3.648778627679177e-11" sigma-total="1.0257581339817191e-07" unit="rad/s/(m/s^2)" sigma-model="2.298729161703787e-10">
            <stand-contributions>1.1370100034411172e-12 6.112159784634116e-28 1.2277689196109413e-11 1.8499298032970505e-27 9.309551831113135e-12 2.577389454836586e-11 2.0660476558642566e-11 1.2277689196109412e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="2.9180891115494566e-07" sigma-noise="1.0257554936409311e-07" sigma-stand="3.843858783433409e-11" sigma-total="1.025756354724066e-07" unit="rad/s/(m/s^2)" sigma-model="1.272308826508934e-10">
            <stand-contributions>5.94586758836915e-13 1.473703104192143e-27 1.1756400480254948e-11 3.9759116066104826e-27 9.307687479820162e-12 2.6791848229580295e-11 2.3089829833294708e-11 1.1756400480254947e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00042498665286494486" sigma-noise="1.2327461329392601e-06" sigma-stand="1.2597049755832206e-05" sigma-total="1.2659127888481277e-05" unit="rad" sigma-model="2.1952976503314403e-07">
            <stand-contributions>9.398942821139886e-29 8.474871930646284e-33 2.1249330084632527e-09 1.2115325002958437e-31 0.0 5.145215810198079e-06 1.1498365634163243e-05 2.1249330084632524e-10</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7851074997769949" sigma-noise="8.714297466838966e-07" sigma-stand="3.5959441422871276e-06" sigma-total="6.308251664858096e-06" unit="rad" sigma-model="5.109191226537746e-06">
            <stand-contributions>8.698293442682537e-29 3.895566250862872e-28 2.499999351806323e-06 8.049514994790266e-29 0.0 2.5726086293460244e-06 1.5453288069813507e-09 2.4999993518063223e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>1.031666666666667 -0.12336622256160977 0.03347548647620672 0.11793106786767467 -108.3049387740348 -75.40960147372867 200170.85101132642</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-5.153929441956819e-06" sigma-noise="6.063327997914532e-07" sigma-stand="1.3563329253371046e-10" sigma-total="6.063402524345929e-07" unit="rad/s" sigma-model="3.0032021432868284e-09">
            <stand-contributions>2.6520482923342332e-28 2.5961853906591164e-27 4.0745386298793096e-11 1.0913293827289798e-26 4.9734951658918344e-11 8.60550786885749e-11 8.270767612041257e-11 4.074538629879309e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.995731284610809e-06" sigma-noise="4.729192736605514e-12" sigma-stand="3.969171949216081e-11" sigma-total="3.003270460873658e-09" unit="rad/s per reading unit" sigma-model="3.003004439439957e-09">
            <stand-contributions>3.9692785863143685e-34 3.10596921217479e-36 3.9494720160381017e-11 6.186569763218423e-33 0.0 3.404662643301471e-14 1.3686465289994404e-14 3.949472016038101e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.894222546880216e-07" sigma-noise="1.0699374223515878e-07" sigma-stand="5.2117600243735916e-11" sigma-total="1.070440804045694e-07" unit="rad/s/(m/s^2)" sigma-model="3.2820048647233136e-09">
            <stand-contributions>1.2010005678517729e-12 8.421833149199674e-12 4.389099729415217e-11 2.0267882561053652e-11 1.002189678952184e-14 1.3067764018147793e-11 1.0799866615742139e-11 4.3890997294152165e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="5.539772538277272e-07" sigma-noise="1.0699374223474313e-07" sigma-stand="3.767046777184539e-11" sigma-total="1.0699402578126062e-07" unit="rad/s/(m/s^2)" sigma-model="2.434264206397324e-10">
            <stand-contributions>1.1287782080373264e-12 2.137803244403536e-28 4.380604348960255e-12 7.500200213365972e-28 1.0748666658805957e-11 2.477347606047199e-11 2.586792336928201e-11 4.3806043489602544e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="3.1715803983118115e-07" sigma-noise="1.0699374223388336e-07" sigma-stand="3.748585641529383e-11" sigma-total="1.06993844684561e-07" unit="rad/s/(m/s^2)" sigma-model="1.432409992102517e-10">
            <stand-contributions>6.462378759987865e-13 4.947122154167919e-28 2.5130937908952124e-12 4.603588574963881e-28 1.0748664467880669e-11 2.4774013620456415e-11 2.586711178852705e-11 2.5130937908952123e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5704196006256002" sigma-noise="9.466468789876288e-07" sigma-stand="1.1498366215229036e-05" sigma-total="1.1771602350559259e-05" unit="rad" sigma-model="2.3371041839581608e-06">
            <stand-contributions>3.0043641062601226e-29 1.449215527241594e-31 1.883630668261858e-09 3.6880279921144354e-31 0.0 2.782304411595449e-09 1.1498365722778065e-05 1.8836306682618578e-10</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5713373891922071" sigma-noise="9.46646740422897e-07" sigma-stand="1.149836218851831e-05" sigma-total="1.2402239418649273e-05" unit="rad" sigma-model="4.550502118227939e-06">
            <stand-contributions>1.0555014151392878e-28 2.728231215701713e-31 2.7053112665962652e-09 9.17243638201723e-31 0.0 1.1498361867085642e-05 1.4823120022381115e-12 2.705311266596265e-10</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.5639583333333337 -0.02258178180243864 -0.12436093430439285 -0.12275026613279962 141292.201980034 141401.85177807717 -39.11232726483328</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="2.8212742282644218e-06" sigma-noise="7.495592886116284e-07" sigma-stand="3.2327798384357774e-10" sigma-total="7.495604582768637e-07" unit="rad/s" sigma-model="1.2841182175842135e-09">
            <stand-contributions>8.151028851147624e-28 1.1102780640463376e-27 2.1159557329391903e-11 3.831679151685125e-27 4.973495165891833e-11 3.1112876225448944e-10 6.915040552595019e-11 2.11595573293919e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.002628849526862e-06" sigma-noise="5.321453977250193e-12" sigma-stand="3.9840253966955724e-11" sigma-total="1.7524403332092017e-09" unit="rad/s per reading unit" sigma-model="1.7519793257198541e-09">
            <stand-contributions>5.811080023841623e-34 3.6110855512420225e-33 3.7519717466228696e-11 3.261479724143477e-33 0.0 1.2862321721250752e-11 5.0356220455513625e-15 3.751971746622869e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="5.198135495213655e-07" sigma-noise="1.3226754904827072e-07" sigma-stand="6.00533893289819e-11" sigma-total="1.3228798757989618e-07" unit="rad/s/(m/s^2)" sigma-model="2.324547330663412e-09">
            <stand-contributions>1.0591666045637227e-12 8.421833149199672e-12 4.996610074896819e-11 2.0267882561053646e-11 7.600453964450724e-12 2.1884244256155648e-11 8.081399351289227e-12 4.996610074896818e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.7998340453408425e-07" sigma-noise="1.3226754907599628e-07" sigma-stand="3.955689394237443e-11" sigma-total="1.3226759605566417e-07" unit="rad/s/(m/s^2)" sigma-model="1.0422583846773129e-10">
            <stand-contributions>3.667322862855647e-13 1.7531573513754986e-27 1.1849538917629222e-11 3.371197140034763e-27 9.309227374412696e-12 2.7516864402371293e-11 2.4061548924901692e-11 1.184953891762922e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.886917370682177e-07" sigma-noise="1.322675490410238e-07" sigma-stand="3.769056633502797e-11" sigma-total="1.322676158128891e-07" unit="rad/s/(m/s^2)" sigma-model="1.274477446276618e-10">
            <stand-contributions>1.4032710178741778e-12 1.7746790530766902e-27 1.2861876929978986e-11 2.5414735255975478e-27 9.308013131134543e-12 2.6463469473459672e-11 2.1553958781158706e-11 1.2861876929978984e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.141869257649609" sigma-noise="1.503760352877948e-06" sigma-stand="1.259420138031171e-05" sigma-total="1.2723007758194643e-05" unit="rad" sigma-model="9.998613945683132e-07">
            <stand-contributions>1.4115603564175117e-28 7.628230384503353e-32 1.3830202285379488e-09 1.7365350025381605e-31 0.0 5.138237899429965e-06 1.149836587367242e-05 1.3830202285379486e-10</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7857860569463284" sigma-noise="1.0637315174307772e-06" sigma-stand="3.593447852390066e-06" sigma-total="3.8295004846370696e-06" unit="rad" sigma-model="7.878335819277993e-07">
            <stand-contributions>1.884051001104892e-29 4.20016070397649e-28 2.4999991520557882e-06 1.5070893073922338e-28 0.0 2.5691186695638194e-06 1.0058145708661383e-09 2.499999152055788e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>1.7572916666666665 -0.0034044505113064965 -0.17966337490891515 0.10915298433437244 47.00641244219129 -99.36043097227027 200244.8978485999</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-8.775711245571919e-06" sigma-noise="7.010384777126796e-07" sigma-stand="1.4151005090344473e-10" sigma-total="7.010698349673397e-07" unit="rad/s" sigma-model="6.6291962052205145e-09">
            <stand-contributions>1.6775438159627184e-29 3.3682698462618884e-27 6.937808487898431e-11 7.00052875412182e-27 4.9734951658918344e-11 7.530545332736504e-11 8.378046276579232e-11 6.937808487898431e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.993884289122136e-06" sigma-noise="4.92064510374282e-12" sigma-stand="3.967703582089101e-11" sigma-total="4.504059234172892e-09" unit="rad/s per reading unit" sigma-model="4.50388178186532e-09">
            <stand-contributions>2.207182562622315e-34 1.3553015128237763e-33 3.9480119433209815e-11 6.75922417412245e-33 0.0 1.4765928430573722e-14 1.8020391487737066e-14 3.948011943320981e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-5.455384951462344e-07" sigma-noise="1.237055461762417e-07" sigma-stand="5.2178315403514734e-11" sigma-total="1.2381533973338742e-07" unit="rad/s/(m/s^2)" sigma-model="5.212818427230961e-09">
            <stand-contributions>1.1115834823753295e-12 8.421833149199675e-12 4.423765993179088e-11 2.0267882561053652e-11 8.344095003667246e-15 1.0750628284404792e-11 1.2145381981321232e-11 4.423765993179088e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-6.221252923327146e-07" sigma-noise="1.2370554617459748e-07" sigma-stand="3.796440958549486e-11" sigma-total="1.2370673028848686e-07" unit="rad/s/(m/s^2)" sigma-model="5.399287143418814e-10">
            <stand-contributions>1.2676359323453365e-12 1.9782298237772496e-28 4.922919287054821e-12 8.239744634915964e-30 1.0748665654051851e-11 2.4919667003429605e-11 2.6051648542153804e-11 4.922919287054821e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="6.463500559138833e-07" sigma-noise="1.237055461747273e-07" sigma-stand="3.79928600034585e-11" sigma-total="1.2370619726682378e-07" unit="rad/s/(m/s^2)" sigma-model="3.9955521935559696e-10">
            <stand-contributions>1.316996055051353e-12 6.342279797769087e-28 5.1114881730040296e-12 8.669923817921623e-28 1.0748666906045006e-11 2.492091624911596e-11 2.605280102454684e-11 5.111488173004029e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.570300132265671" sigma-noise="9.853342517441343e-07" sigma-stand="1.1498365816660722e-05" sigma-total="1.1643135163228917e-05" unit="rad" sigma-model="1.5424968031751973e-06">
            <stand-contributions>6.985630559919535e-29 1.7918725062034304e-32 2.480972238902253e-09 3.9077982989489787e-32 0.0 1.2071097327593784e-09 1.1498365482965932e-05 2.480972238902253e-10</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5705615822081578" sigma-noise="9.853342245957021e-07" sigma-stand="1.1498364060552135e-05" sigma-total="1.2667267605529515e-05" unit="rad" sigma-model="5.222682164074399e-06">
            <stand-contributions>8.51815914909055e-31 2.910874274028108e-31 1.173722746085568e-09 1.6340650331319202e-31 0.0 1.1498364000047786e-05 8.470739779813364e-13 1.173722746085568e-10</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.045830231367292786"/>
      <normalised-error channel="G1" parameter="beta" value="0.6316315587461795"/>
      <normalised-error channel="G1" parameter="tau" value="0.008087222079195064"/>
      <normalised-error channel="G1" parameter="rho" value="0.008087221240270196"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.008087221298735852"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.9979158477982074"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.29171610504767215"/>
      <normalised-error channel="G2" parameter="mu" value="0.04780425102655567"/>
      <normalised-error channel="G2" parameter="beta" value="0.6308371961085315"/>
      <normalised-error channel="G2" parameter="tau" value="0.008435559139588114"/>
      <normalised-error channel="G2" parameter="rho" value="0.008435558661622019"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.008435558656442231"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.909616746803512"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.9096164295052823"/>
      <normalised-error channel="G3" parameter="mu" value="0.059096461284120376"/>
      <normalised-error channel="G3" parameter="beta" value="0.6334600143875112"/>
      <normalised-error channel="G3" parameter="tau" value="0.010428186654364709"/>
      <normalised-error channel="G3" parameter="rho" value="0.010428186048057201"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.010428186002332007"/>
      <normalised-error channel="G3" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.295465596614439"/>
      <normalised-error channel="G4" parameter="mu" value="0.055270998408245856"/>
      <normalised-error channel="G4" parameter="beta" value="0.631205191845074"/>
      <normalised-error channel="G4" parameter="tau" value="0.00975314441658688"/>
      <normalised-error channel="G4" parameter="rho" value="0.00975314400815632"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.0097531440088552"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.9098720641715469"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.9098719260399581"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.00013978102521251977" sigma-channel="0.168964270921896" sigma-noise="0.2990159518136188" total="0.34345230211181765">
        <stand>7.647191166487661e-07 1.1693936518358548e-05 0.0 2.811679739267541e-05 8.435320757945492e-05 6.618096787849463e-05 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 5.842800048838304e-05 0.09872720086610233 0.07526714963287101 0.07114534208567594 6.714082783115929e-05 6.267980109289829e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00016699263742084877" sigma-channel="0.17366490688653224" sigma-noise="0.34422809656423803" total="0.38555480834076916">
        <stand>1.987774336742672e-06 1.1248395884821644e-05 0.0 5.8485313686084405e-05 4.472841988970333e-08 0.00015599848517775034 4.472841988970333e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 8.061142295760778e-05 7.716816198775051e-05 0.10435048952244916 0.10405193402683958 3.3131101924667074e-08 7.220207898999987e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00014204092432584483" sigma-channel="0.21447737628882857" sigma-noise="0.3302689828720116" total="0.3937996523140632">
        <stand>1.2210402561057791e-06 1.1681762448311986e-05 0.0 2.812998641841983e-05 8.442090945970157e-05 7.065828773914501e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 6.596234569537915e-05 0.12536379974261025 0.08993469890789008 0.09481274322018832 7.024210728039016e-05 4.56140692007644e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.00017559152995386292" sigma-channel="0.20813059951201476" sigma-noise="0.3000860077708409" total="0.3651985615325685">
        <stand>3.070833769249327e-07 1.1262017542877031e-05 0.0 5.8458481695228865e-05 5.9100916286585214e-08 0.0001651909712552531 5.9100916286585214e-08 0.0</stand>
        <channel-parameters>0.11100346089721531 7.623651374642983e-05 4.1825230308713615e-05 0.12475800442015902 0.12422562102439087 4.397340394793368e-08 7.72975887343086e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="7.189213785459712e-05" sigma-channel="0.16896426747016702" sigma-noise="0.2990159518136188" total="0.3434522794934021">
        <stand>7.647191166487661e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.5850583046888e-08 1.8222089392220368e-05 3.5850583046888e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 1.4215730549497173e-05 0.09872720086610233 0.07526714963287101 0.07114534208567594 2.853522578534457e-08 0.00010238141394737637</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.000229846430722182" sigma-channel="0.17366491138116755" sigma-noise="0.34422809656423803" total="0.38555484271196605">
        <stand>1.987774336742672e-06 1.3093546323842984e-08 0.0 5.40778878022554e-10 0.00011939408060042542 0.00015593440073421205 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 1.5571257684389703e-05 7.716816198775051e-05 0.10435048952244916 0.10405193402683958 8.843722768049804e-05 7.217240734209628e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="2.7381613959393966e-05" sigma-channel="0.21447737953266358" sigma-noise="0.3302689828720116" total="0.39379962941610813">
        <stand>1.2210402561057791e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.3440658904515285e-08 1.3697236804905525e-05 2.3440658904515285e-08 0.0</stand>
        <channel-parameters>0.11492060278129536 0.00011163765047399623 0.12536379974261025 0.08993469890789008 0.09481274322018832 1.950371404468184e-08 1.7149957791027944e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.00023624449996463212" sigma-channel="0.20813060478283466" sigma-noise="0.3000860077708409" total="0.36519859873577476">
        <stand>3.070833769249327e-07 1.6098795074001229e-09 0.0 3.847629606663021e-08 0.00011940238353509269 0.0001652195799310689 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.11100346089721531 1.0555461508629852e-05 4.1825230308713615e-05 0.12475800442015902 0.12422562102439087 8.884006498434791e-05 7.731098303273366e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.0001602889664269554" sigma-channel="0.16896427092142713" sigma-noise="0.2990159518136188" total="0.34345231107035307">
        <stand>7.647191166487661e-07 1.168717605305595e-05 0.0 2.8151907454467935e-05 8.435320757945492e-05 0.00010262514666293538 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 5.839043553174889e-05 0.09872720086610233 0.07526714963287101 0.07114534208567594 6.714082783115929e-05 6.271353356958963e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.00016685914196904275" sigma-channel="0.173664895184661" sigma-noise="0.34422809656423803" total="0.38555480301211514">
        <stand>1.987774336742672e-06 1.1266148388544821e-05 0.0 5.8442590723725524e-05 4.4728419889688706e-08 0.0001558703162906737 4.4728419889688706e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 4.942019404511678e-05 7.716816198775051e-05 0.10435048952244916 0.10405193402683958 3.313110192465624e-08 7.214275791755437e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00015746805026611578" sigma-channel="0.21447737629326857" sigma-noise="0.3302689828720116" total="0.39379965818312274">
        <stand>1.2210402561057791e-06 1.168618273238343e-05 0.0 2.8107029944280522e-05 8.442090945970157e-05 9.805276134895608e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 6.598770344253858e-05 0.12536379974261025 0.08993469890789008 0.09481274322018832 7.024210728039016e-05 4.559826666274644e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00017565119999441502" sigma-channel="0.20813059284265403" sigma-noise="0.3000860077708409" total="0.36519855776032284">
        <stand>3.070833769249327e-07 1.125409244287002e-05 0.0 5.847755414577272e-05 5.910091628657059e-08 0.0001652481886068847 5.910091628657059e-08 0.0</stand>
        <channel-parameters>0.11100346089721531 5.506060224542999e-05 4.1825230308713615e-05 0.12475800442015902 0.12422562102439087 4.39734039479228e-08 7.732436407809534e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="2.986625466534412e-05" sigma-channel="0.16896426857342617" sigma-noise="0.2990159518136188" total="0.343452273810424">
        <stand>7.647191166487661e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.585058304689833e-08 1.8222089392220388e-05 3.585058304689833e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00010260270547063478 0.09872720086610233 0.07526714963287101 0.07114534208567594 2.853522578535279e-08 2.3011920715111517e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.00022984643446756056" sigma-channel="0.1736649113855514" sigma-noise="0.34422809656423803" total="0.38555484271394286">
        <stand>1.987774336742672e-06 4.658957399335336e-09 0.0 4.326374123689449e-08 0.00011939408060042542 0.00015593440073421205 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 1.561997122810129e-05 7.716816198775051e-05 0.10435048952244916 0.10405193402683958 8.843722768049804e-05 7.217242956545797e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="7.090318126900613e-05" sigma-channel="0.21447736354203337" sigma-noise="0.3302689828720116" total="0.3937996261381107">
        <stand>1.2210402561057791e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904525624e-08 1.3697236804905545e-05 2.3440658904525624e-08 0.0</stand>
        <channel-parameters>0.11492060278129536 2.0312398663921477e-05 0.12536379974261025 0.08993469890789008 0.09481274322018832 1.9503714044690443e-08 7.40623780724829e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.000236244497815181" sigma-channel="0.2081306047861358" sigma-noise="0.3000860077708409" total="0.36519859873765476">
        <stand>3.070833769249327e-07 9.534979514411194e-09 0.0 1.9403845522765147e-08 0.00011940238353509269 0.0001652195799310689 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.11100346089721531 1.0620449992369982e-05 4.1825230308713615e-05 0.12475800442015902 0.12422562102439087 8.884006498434791e-05 7.731096977967031e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.00013978102521251974" sigma-channel="0.16896427847792359" sigma-noise="0.2990159518136188" total="0.3434523058290695">
        <stand>7.647191166487658e-07 1.1693936518358548e-05 0.0 2.8116797392675408e-05 8.435320757945492e-05 6.618096787849463e-05 8.435320757945491e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 7.724783927059138e-05 0.09872720086610233 0.07526714963287102 0.07114534208567592 6.714082783115928e-05 6.26798010928983e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.0001669926374208488" sigma-channel="0.1736649002560533" sigma-noise="0.34422809656423803" total="0.38555480535421194">
        <stand>1.987774336742672e-06 1.1248395884821644e-05 0.0 5.848531368608441e-05 4.472841988970333e-08 0.00015599848517775037 4.472841988970299e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 6.477066110347157e-05 7.716816198776812e-05 0.10435048952244916 0.10405193402683958 3.313110192466682e-08 7.220207898999988e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.0001420409243258448" sigma-channel="0.21447738014587242" sigma-noise="0.3302689828720116" total="0.39379965441474724">
        <stand>1.221040256105779e-06 1.168176244831199e-05 0.0 2.8129986418419827e-05 8.442090945970157e-05 7.065828773914498e-05 8.442090945970154e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 7.749534411851479e-05 0.12536379974261025 0.08993469890789006 0.09481274322018833 7.024210728039015e-05 4.561406920076441e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.00017559152995386292" sigma-channel="0.20813059222070984" sigma-noise="0.3000860077708409" total="0.36519855737717527">
        <stand>3.0708337692493254e-07 1.126201754287703e-05 0.0 5.845848169522887e-05 5.9100916286585214e-08 0.00016519097125525313 5.910091628658782e-08 0.0</stand>
        <channel-parameters>0.11100346089721531 5.2696477565222914e-05 4.1825230308692236e-05 0.12475800442015902 0.12422562102439087 4.397340394793562e-08 7.729758873430861e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="2.9866254665344116e-05" sigma-channel="0.16896428104978867" sigma-noise="0.2990159518136188" total="0.3434522799482769">
        <stand>7.647191166487658e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.5850583046888e-08 1.822208939222038e-05 3.5850583046894004e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00012142254425284311 0.09872720086610233 0.07526714963287102 0.07114534208567592 2.8535225785349347e-08 2.3011920715111517e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.00022984643446756056" sigma-channel="0.17366491068323697" sigma-noise="0.34422809656423803" total="0.3855548423976004">
        <stand>1.987774336742672e-06 4.658957399334603e-09 0.0 4.326374123691368e-08 0.00011939408060042542 0.00015593440073421205 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 2.2079062603491076e-07 7.716816198776812e-05 0.10435048952244916 0.10405193402683958 8.843722768049804e-05 7.217242956545797e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="7.090318126900613e-05" sigma-channel="0.21447736494436265" sigma-noise="0.3302689828720116" total="0.3937996269018694">
        <stand>1.221040256105779e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904494618e-08 1.369723680490554e-05 2.3440658904521505e-08 0.0</stand>
        <channel-parameters>0.11492060278129536 3.184539708705711e-05 0.12536379974261025 0.08993469890789006 0.09481274322018833 1.9503714044687015e-08 7.40623780724829e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.000236244497815181" sigma-channel="0.2081306049161545" sigma-noise="0.3000860077708409" total="0.3651985988117538">
        <stand>3.0708337692493254e-07 9.534979514411927e-09 0.0 1.9403845522784347e-08 0.00011940238353509269 0.0001652195799310689 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.11100346089721531 1.291958618883691e-05 4.1825230308692236e-05 0.12475800442015902 0.12422562102439087 8.884006498434791e-05 7.731096977967031e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00016028896642695544" sigma-channel="0.16896427847327056" sigma-noise="0.2990159518136188" total="0.34345231478554644">
        <stand>7.647191166487658e-07 1.1687176053055946e-05 0.0 2.8151907454467928e-05 8.435320757945492e-05 0.0001026251466629354 8.435320757945495e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 7.721027431395722e-05 0.09872720086610233 0.07526714963287102 0.07114534208567592 6.71408278311593e-05 6.27135335695896e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.00016685914196904275" sigma-channel="0.17366490041495453" sigma-noise="0.34422809656423803" total="0.3855548053679888">
        <stand>1.987774336742672e-06 1.1266148388544825e-05 0.0 5.8442590723725524e-05 4.4728419889717955e-08 0.0001558703162906737 4.4728419889718306e-08 0.0</stand>
        <channel-parameters>0.09188934965130245 6.526095589925299e-05 7.716816198776812e-05 0.10435048952244916 0.10405193402683958 3.3131101924678164e-08 7.214275791755436e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.0001574680502661158" sigma-channel="0.214477380151676" sigma-noise="0.3302689828720116" total="0.3937996602845494">
        <stand>1.221040256105779e-06 1.168618273238343e-05 0.0 2.810702994428054e-05 8.442090945970157e-05 9.805276134895609e-05 8.442090945970158e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 7.752070186567417e-05 0.12536379974261025 0.08993469890789006 0.09481274322018833 7.024210728039017e-05 4.559826666274644e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00017565119999441497" sigma-channel="0.20813060040134673" sigma-noise="0.3000860077708409" total="0.3651985620681033">
        <stand>3.0708337692493254e-07 1.1254092442870022e-05 0.0 5.8477554145772715e-05 5.910091628659983e-08 0.00016524818860688467 5.910091628659723e-08 0.0</stand>
        <channel-parameters>0.11100346089721531 7.86006384266369e-05 4.1825230308692236e-05 0.12475800442015902 0.12422562102439087 4.397340394794262e-08 7.732436407809533e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="7.189213785459713e-05" sigma-channel="0.16896427010167558" sigma-noise="0.2990159518136188" total="0.34345228078799517">
        <stand>7.647191166487658e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.585058304687768e-08 1.8222089392220405e-05 3.585058304685101e-08 0.0</stand>
        <channel-parameters>0.08986127804837768 3.30355693317055e-05 0.09872720086610233 0.07526714963287102 0.07114534208567592 2.853522578531513e-08 0.00010238141394737637</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.000229846430722182" sigma-channel="0.17366491068329648" sigma-noise="0.34422809656423803" total="0.38555484239762494">
        <stand>1.987774336742672e-06 1.3093546323847765e-08 0.0 5.407788780320013e-10 0.00011939408060042542 0.00015593440073421205 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.09188934965130245 2.695041697465253e-07 7.716816198776812e-05 0.10435048952244916 0.10405193402683958 8.843722768049804e-05 7.217240734209628e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="2.7381613959393983e-05" sigma-channel="0.2144773858457855" sigma-noise="0.3302689828720116" total="0.3937996328544604">
        <stand>1.221040256105779e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.344065890448428e-08 1.3697236804905559e-05 2.3440658904478048e-08 0.0</stand>
        <channel-parameters>0.11492060278129536 0.00012317064889713188 0.12536379974261025 0.08993469890789006 0.09481274322018833 1.9503714044650857e-08 1.7149957791027944e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.00023624449996463212" sigma-channel="0.20813060492020372" sigma-noise="0.3000860077708409" total="0.3651985988140629">
        <stand>3.0708337692493254e-07 1.6098795074049058e-09 0.0 3.8476296066639664e-08 0.00011940238353509269 0.0001652195799310689 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.11100346089721531 1.298457467257707e-05 4.1825230308692236e-05 0.12475800442015902 0.12422562102439087 8.884006498434791e-05 7.731098303273366e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.410815060093579e-05" sigma-channel="0.16896560227043544" sigma-noise="0.2990159518136188" total="0.3434529328995566">
        <stand>1.3199290702647449e-06 1.9641736192799624e-05 0.0 1.3212087875223348e-05 3.5850583046888e-08 4.5094865061672874e-05 1.822208939222038e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 0.0001234866106107478 0.09866889112423646 0.07526636360817522 0.07123014799070013 1.450384877723423e-05 2.1202759080832663e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.00019689600342582476" sigma-channel="0.17366492100515676" sigma-noise="0.34422809656423803" total="0.38555482881167746">
        <stand>3.858499560632885e-07 1.5296474410763365e-10 0.0 4.628983843075477e-08 0.00011939408060042542 1.404995826835618e-05 0.00015593440073421205 0.0</stand>
        <channel-parameters>0.09188934965130245 6.419695014111065e-06 5.386034052773399e-05 0.10435051821427263 0.10405192079088903 0.00011550326474815529 5.525734699813138e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.00022834271954892744" sigma-channel="0.21447418458484677" sigma-noise="0.3302689828720116" total="0.39379795459225736">
        <stand>1.5666647104123255e-06 3.7394261499758883e-06 0.0 6.94468514373829e-05 2.3440658904515285e-08 0.0002170563977509856 1.3697236804905523e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 2.1734145200735213e-05 0.12546097063350525 0.08982973501653593 0.09477651872004506 1.1396735515557943e-05 7.322108048509496e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.00020388295783181485" sigma-channel="0.2081306160081601" sigma-noise="0.3000860077708409" total="0.36519858563258134">
        <stand>2.9902599872152486e-06 1.0883407287583089e-08 0.0 5.691434577570013e-09 0.00011940238353509269 2.209050057655089e-06 0.0001652195799310689 0.0</stand>
        <channel-parameters>0.11100346089721531 2.3442026760942234e-05 8.640418910189733e-05 0.12475797792280496 0.12422562410515031 0.00012292985938131533 5.587586726094463e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00017082726208049267" sigma-channel="0.1689655929623726" sigma-noise="0.2990159518136188" total="0.3434529665413942">
        <stand>1.3199290702647449e-06 1.1687031903284808e-05 0.0 2.810018082892204e-05 8.440305727071502e-05 0.00012944807264112778 6.613111818723454e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 7.928578887764767e-05 0.09866889112423646 0.07526636360817522 0.07123014799070013 5.263697905392506e-05 6.0880940702295973e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.0001674621133524708" sigma-channel="0.17366492197068523" sigma-noise="0.34422809656423803" total="0.3855548153387297">
        <stand>3.858499560632885e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353832595e-08 1.4094686688245877e-05 0.00015588967231432234 0.0</stand>
        <channel-parameters>0.09188934965130245 5.863101054318607e-05 5.386034052773399e-05 0.10435051821427263 0.10405192079088903 0.00011547013364623063 2.7216641083272745e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00018779153801253362" sigma-channel="0.21447420147081503" sigma-noise="0.3302689828720116" total="0.3937979423632361">
        <stand>1.5666647104123255e-06 1.1695239110924351e-05 0.0 2.8128824916164198e-05 8.435552454405053e-05 0.00013263548829128407 9.811814626460707e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 6.737408377727853e-05 0.12546097063350525 0.08982973501653593 0.09477651872004506 8.16388427959481e-05 4.475071268930705e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00017559807117638934" sigma-channel="0.20813061143798525" sigma-noise="0.3000860077708409" total="0.365198568332453">
        <stand>2.9902599872152486e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.860867581577954e-08 2.1499491413685112e-06 0.00016516047901478232 0.0</stand>
        <channel-parameters>0.11100346089721531 4.219080191486964e-05 8.640418910189733e-05 0.12475797792280496 0.12422562410515031 0.0001228858859773674 1.2889686381436883e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.00022556954326338567" sigma-channel="0.16896558935412084" sigma-noise="0.2990159518136188" total="0.3434529963567193">
        <stand>1.3199290702647449e-06 3.7255671484673943e-06 0.0 6.944755959485998e-05 3.585058304689834e-08 0.00021380128022058275 1.822208939222037e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 3.504740218791339e-05 0.09866889112423646 0.07526636360817522 0.07123014799070013 1.4503848777234223e-05 0.00010052538984706799</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0001969024026658797" sigma-channel="0.17366492100414604" sigma-noise="0.34422809656423803" total="0.38555482881449016">
        <stand>3.858499560632885e-07 1.2237584299966524e-08 0.0 1.6470891837631246e-08 0.00011939408060042542 1.4139415108135572e-05 0.00015593440073421205 0.0</stand>
        <channel-parameters>0.09188934965130245 6.349900902241345e-06 5.386034052773399e-05 0.10435051821427263 0.10405192079088903 0.00011550326474815529 5.526223478841038e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.544416152516581e-05" sigma-channel="0.21447420136372788" sigma-noise="0.3302689828720116" total="0.393797901431657">
        <stand>1.5666647104123255e-06 1.9646631787801367e-05 0.0 1.316624513091521e-05 2.3440658904504955e-08 4.8214578831582474e-05 1.3697236804905533e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 0.00011298866460666238 0.12546097063350525 0.08982973501653593 0.09477651872004506 1.1396735515557953e-05 1.6264542355501193e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.0002038817138783778" sigma-channel="0.2081306160114383" sigma-noise="0.3000860077708409" total="0.3651985856337552">
        <stand>2.9902599872152486e-06 5.488572845058291e-09 0.0 3.370917628014143e-08 0.00011940238353509269 2.090848225081934e-06 0.0001652195799310689 0.0</stand>
        <channel-parameters>0.11100346089721531 2.3473485401178287e-05 8.640418910189733e-05 0.12475797792280496 0.12422562410515031 0.00012292985938131533 5.58748712899208e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00018796844597722854" sigma-channel="0.16896560445921033" sigma-noise="0.2990159518136188" total="0.3434529811508518">
        <stand>1.3199290702647449e-06 1.1680271437982209e-05 0.0 2.813529089071458e-05 8.440305727071502e-05 0.0001294480726411278 0.00010257529697167532 0.0</stand>
        <channel-parameters>0.08986127804837768 7.924822392101351e-05 0.09866889112423646 0.07526636360817522 0.07123014799070013 8.164467660839352e-05 6.0847208225604655e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.00016755496383352166" sigma-channel="0.1736649267953742" sigma-noise="0.34422809656423803" total="0.3855548175522477">
        <stand>3.858499560632885e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353834059e-08 1.4094686688245877e-05 0.00015597912915410174 0.0</stand>
        <channel-parameters>0.09188934965130245 7.140060645953849e-05 5.386034052773399e-05 0.10435051821427263 0.10405192079088903 0.00011553639585007997 3.2104431362246414e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00017504718686044797" sigma-channel="0.21447419399450024" sigma-noise="0.3302689828720116" total="0.393797932420196">
        <stand>1.5666647104123255e-06 1.169081882685291e-05 0.0 2.8151781390303507e-05 8.435552454405053e-05 0.00013263548829128404 7.072367265479605e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 6.734872603011909e-05 0.12546097063350525 0.08982973501653593 0.09477651872004506 5.884537176483221e-05 4.4734910151289075e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00017572131297328734" sigma-channel="0.20813062628802048" sigma-noise="0.3000860077708409" total="0.36519857685492785">
        <stand>2.9902599872152486e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815764922e-08 2.1499491413685112e-06 0.00016527868084735548 0.0</stand>
        <channel-parameters>0.11100346089721531 8.910631407699019e-05 8.640418910189733e-05 0.12475797792280496 0.12422562410515031 0.00012297383278526327 1.3885657405289318e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.00022556954326338565" sigma-channel="0.16896558649854948" sigma-noise="0.2990159518136188" total="0.34345299495188863">
        <stand>1.3199290702647455e-06 3.7255671484673943e-06 0.0 6.944755959485995e-05 3.5850583046877666e-08 0.00021380128022058272 1.8222089392220364e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 1.6227563405705074e-05 0.09866889112423646 0.07526636360817522 0.07123014799070013 1.450384877723422e-05 0.00010052538984706796</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0001969024026658797" sigma-channel="0.17366492114739662" sigma-noise="0.34422809656423803" total="0.3855548288790143">
        <stand>3.858499560632883e-07 1.223758429996717e-08 0.0 1.6470891837619216e-08 0.00011939408060042542 1.4139415108135587e-05 0.00015593440073421205 0.0</stand>
        <channel-parameters>0.09188934965130245 9.490860951894864e-06 5.386034052775159e-05 0.10435051821427263 0.10405192079088903 0.00011550326474815529 5.526223478841035e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.5444161525165855e-05" sigma-channel="0.21447420774959197" sigma-noise="0.3302689828720116" total="0.393797904909591">
        <stand>1.5666647104123251e-06 1.9646631787801367e-05 0.0 1.3166245130915218e-05 2.344065890450495e-08 4.821457883158253e-05 1.3697236804905538e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 0.000124521663029798 0.12546097063350525 0.08982973501653593 0.09477651872004506 1.1396735515557955e-05 1.6264542355501203e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.0002038817138783778" sigma-channel="0.2081306146877501" sigma-noise="0.3000860077708409" total="0.36519858487937096">
        <stand>2.9902599872152486e-06 5.488572845058937e-09 0.0 3.370917628015346e-08 0.00011940238353509269 2.0908482250819164e-06 0.0001652195799310689 0.0</stand>
        <channel-parameters>0.11100346089721531 6.655078002860758e-08 8.64041891019187e-05 0.12475797792280496 0.12422562410515031 0.00012292985938131533 5.5874871289920774e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00017082726208049267" sigma-channel="0.16896558517941154" sigma-noise="0.2990159518136188" total="0.34345296271247805">
        <stand>1.3199290702647455e-06 1.1687031903284812e-05 0.0 2.8100180828922063e-05 8.440305727071501e-05 0.00012944807264112778 6.613111818723458e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 6.046595009543933e-05 0.09866889112423646 0.07526636360817522 0.07123014799070013 5.2636979053925086e-05 6.0880940702295973e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.0001674621133524708" sigma-channel="0.17366492804113812" sigma-noise="0.34422809656423803" total="0.38555481807303543">
        <stand>3.858499560632883e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353831135e-08 1.4094686688245877e-05 0.00015588967231432234 0.0</stand>
        <channel-parameters>0.09188934965130245 7.447177239732229e-05 5.386034052775159e-05 0.10435051821427263 0.10405192079088903 0.00011547013364623063 2.7216641083274015e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00018779153801253367" sigma-channel="0.2144742054038299" sigma-noise="0.3302689828720116" total="0.3937979445052743">
        <stand>1.5666647104123251e-06 1.169523911092435e-05 0.0 2.8128824916164198e-05 8.435552454405056e-05 0.0001326354882912841 9.811814626460711e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 7.890708220041414e-05 0.12546097063350525 0.08982973501653593 0.09477651872004506 8.163884279594812e-05 4.475071268930705e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00017559807117638934" sigma-channel="0.2081306175410742" sigma-noise="0.3000860077708409" total="0.36519857181066945">
        <stand>2.9902599872152486e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.8608675815794158e-08 2.149949141368509e-06 0.00016516047901478232 0.0</stand>
        <channel-parameters>0.11100346089721531 6.573083809607656e-05 8.64041891019187e-05 0.12475797792280496 0.12422562410515031 0.0001228858859773674 1.2889686381434136e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.410815060093576e-05" sigma-channel="0.16896558956426927" sigma-noise="0.2990159518136188" total="0.3434529266486129">
        <stand>1.3199290702647455e-06 1.9641736192799624e-05 0.0 1.3212087875223338e-05 3.585058304686733e-08 4.509486506167285e-05 1.8222089392220354e-05 0.0</stand>
        <channel-parameters>0.08986127804837768 0.00010466677182853948 0.09866889112423646 0.07526636360817522 0.07123014799070013 1.4503848777234213e-05 2.120275908083265e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.00019689600342582476" sigma-channel="0.1736649211420411" sigma-noise="0.34422809656423803" total="0.38555482887333403">
        <stand>3.858499560632883e-07 1.5296474411103784e-10 0.0 4.6289838430752485e-08 0.00011939408060042542 1.4049958268356166e-05 0.00015593440073421205 0.0</stand>
        <channel-parameters>0.09188934965130245 9.42106684002516e-06 5.386034052775159e-05 0.10435051821427263 0.10405192079088903 0.00011550326474815529 5.525734699813141e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.00022834271954892752" sigma-channel="0.21447418606364893" sigma-noise="0.3302689828720116" total="0.39379795539765744">
        <stand>1.5666647104123251e-06 3.7394261499758883e-06 0.0 6.944685143738293e-05 2.3440658904515278e-08 0.0002170563977509857 1.3697236804905549e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 3.3267143623870824e-05 0.12546097063350525 0.08982973501653593 0.09477651872004506 1.1396735515557965e-05 7.322108048509496e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.00020388295783181485" sigma-channel="0.2081306146880299" sigma-noise="0.3000860077708409" total="0.36519858488022494">
        <stand>2.9902599872152486e-06 1.0883407287586492e-08 0.0 5.691434577567734e-09 0.00011940238353509269 2.2090500576551014e-06 0.0001652195799310689 0.0</stand>
        <channel-parameters>0.11100346089721531 9.800942026467763e-08 8.64041891019187e-05 0.12475797792280496 0.12422562410515031 0.00012292985938131533 5.5875867260944655e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.0001879684459772285" sigma-channel="0.1689655966804339" sigma-noise="0.2990159518136188" total="0.34345297732399427">
        <stand>1.3199290702647455e-06 1.1680271437982212e-05 0.0 2.813529089071456e-05 8.440305727071501e-05 0.00012944807264112778 0.0001025752969716753 0.0</stand>
        <channel-parameters>0.08986127804837768 6.04283851388052e-05 0.09866889112423646 0.07526636360817522 0.07123014799070013 8.164467660839352e-05 6.0847208225604635e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.00016755496383352166" sigma-channel="0.1736649210050562" sigma-noise="0.34422809656423803" total="0.3855548149441227">
        <stand>3.858499560632883e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353829673e-08 1.4094686688245877e-05 0.00015597912915410174 0.0</stand>
        <channel-parameters>0.09188934965130245 5.555984460540227e-05 5.386034052775159e-05 0.10435051821427263 0.10405192079088903 0.00011553639585007997 3.2104431362218065e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00017504718686044802" sigma-channel="0.21447419792615163" sigma-noise="0.3302689828720116" total="0.3937979345614916">
        <stand>1.5666647104123251e-06 1.1690818826852905e-05 0.0 2.8151781390303507e-05 8.435552454405056e-05 0.0001326354882912841 7.072367265479602e-05 0.0</stand>
        <channel-parameters>0.11492060278129536 7.888172445325469e-05 0.12546097063350525 0.08982973501653593 0.09477651872004506 5.884537176483219e-05 4.47349101512891e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.00017572131297328734" sigma-channel="0.20813061754111345" sigma-noise="0.3000860077708409" total="0.36519857186997084">
        <stand>2.9902599872152486e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815808776e-08 2.149949141368509e-06 0.00016527868084735548 0.0</stand>
        <channel-parameters>0.11100346089721531 6.556627789578326e-05 8.64041891019187e-05 0.12475797792280496 0.12422562410515031 0.00012297383278526327 1.3885657405319436e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.0002084212910595314" sigma-channel="0.17187808797219697" sigma-noise="0.2990159518136188" total="0.3448951434906227">
        <stand>2.545433342817748e-06 7.953118905131169e-06 0.0 4.1341773929390615e-05 8.435320757945492e-05 0.0001294839232241747 0.0001333379576924913 0.0</stand>
        <channel-parameters>0.08986127804837768 4.408278907791042e-05 4.193482828808686e-05 0.10650727410921465 0.10061417322527651 0.00010613017711694478 3.968718295376203e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0001403199831098865" sigma-channel="0.17062676536332133" sigma-noise="0.34422809656423803" total="0.3841959073341177">
        <stand>2.7258792655259923e-06 1.6543159146229663e-05 0.0 3.976664650167427e-05 4.472841988970333e-08 0.00013348876728867129 2.819922123289112e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 9.286904494637194e-05 0.1437700203582652 1.69171641461993e-05 9.483039894208383e-05 2.0887643139797675e-06 6.178330802134106e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0002115753072411426" sigma-channel="0.21756613058149388" sigma-noise="0.3302689828720116" total="0.3954904132689279">
        <stand>1.923729335256904e-06 7.956849553701249e-06 0.0 4.12987347311809e-05 8.442090945970157e-05 0.00013261204763237954 0.00013519862359934087 0.0</stand>
        <channel-parameters>0.11492060278129536 4.398502801885594e-05 3.483601204097365e-05 0.12716257160249808 0.13400723862221248 0.00011249151760867043 2.8465845590711542e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="0.00012673085725151234" sigma-channel="0.20686765504125534" sigma-noise="0.3000860077708409" total="0.3644802529943415">
        <stand>1.4267870483771193e-06 1.6535569447774494e-05 0.0 3.9814803382548836e-05 5.9100916286585214e-08 0.00011725243439372414 2.1257797837398334e-05 0.0</stand>
        <channel-parameters>0.11100346089721531 0.00010259357400117061 0.17456355627647738 9.164366563891283e-05 3.1723970484000665e-05 1.581663686590938e-05 5.486928238495904e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00020843712115225073" sigma-channel="0.1718780879765896" sigma-noise="0.2990159518136188" total="0.3448951435023783">
        <stand>2.545433342817748e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071501e-05 0.00012944807264112778 0.00013337380827553821 0.0</stand>
        <channel-parameters>0.08986127804837768 4.405667232706204e-05 4.193482828808686e-05 0.10650727410921465 0.10061417322527651 0.00010615871234273013 3.965887904548806e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.0001303891126670942" sigma-channel="0.17062677827152245" sigma-noise="0.34422809656423803" total="0.3841959095681243">
        <stand>2.7258792655259923e-06 1.653289954198948e-05 0.0 3.981992912686594e-05 6.408444353832595e-08 1.4094686688245873e-05 0.00012221400272371453 0.0</stand>
        <channel-parameters>0.09188934965130245 9.280979111858126e-05 0.1437700203582652 1.69171641461993e-05 9.483039894208383e-05 9.05259919944778e-05 6.52352823975103e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.00021158819427319553" sigma-channel="0.21756613128518767" sigma-noise="0.3302689828720116" total="0.3954904136629364">
        <stand>1.923729335256904e-06 7.956521011107348e-06 0.0 4.1346379007183954e-05 8.435552454405056e-05 0.00013263548829128407 0.00013522206425824537 0.0</stand>
        <channel-parameters>0.11492060278129536 4.730485758914501e-05 3.483601204097365e-05 0.12716257160249808 0.13400723862221248 0.0001125110213227151 2.8443786666642155e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00010723225384663508" sigma-channel="0.20686766004249502" sigma-noise="0.3000860077708409" total="0.36448024957472624">
        <stand>1.4267870483771193e-06 1.653269443548485e-05 0.0 3.982973458249227e-05 2.8608675815779536e-08 2.149949141368513e-06 9.814458569769435e-05 0.0</stand>
        <channel-parameters>0.11100346089721531 0.00010257680907941856 0.17456355627647738 9.164366563891283e-05 3.1723970484000665e-05 7.302342811843854e-05 1.006093517005333e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.00020837239231938595" sigma-channel="0.17187808803065666" sigma-noise="0.2990159518136188" total="0.34489514349020983">
        <stand>2.545433342817748e-06 7.96305013920106e-06 0.0 4.131787354069269e-05 8.435320757945494e-05 0.0001294122220580809 0.0001333379576924913 0.0</stand>
        <channel-parameters>0.08986127804837768 4.4356419344923966e-05 4.193482828808686e-05 0.10650727410921465 0.10061417322527651 0.00010613017711694478 3.96354478124733e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="0.00011385519242840844" sigma-channel="0.17062676109988897" sigma-noise="0.34422809656423803" total="0.38419589668641935">
        <stand>2.7258792655259923e-06 1.6531074526673808e-05 0.0 3.9829407231942674e-05 4.4728419889703324e-08 0.00010529939391217955 2.8199221232891264e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 9.279925083450222e-05 0.1437700203582652 1.69171641461993e-05 9.483039894208383e-05 2.0887643139797777e-06 4.8736273765200704e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.00021160750127960612" sigma-channel="0.21756613127355315" sigma-noise="0.3302689828720116" total="0.3954904136668659">
        <stand>1.923729335256904e-06 7.950356084124235e-06 0.0 4.131436183711724e-05 8.442090945970155e-05 0.00013265892895018857 0.00013519862359934087 0.0</stand>
        <channel-parameters>0.11492060278129536 4.7269491387071235e-05 3.483601204097365e-05 0.12716257160249808 0.13400723862221248 0.00011249151760867043 2.8490692538882205e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.00013071149365377459" sigma-channel="0.20686765560035147" sigma-noise="0.3000860077708409" total="0.36448025471748313">
        <stand>1.4267870483771193e-06 1.654096428221702e-05 0.0 3.978678564084628e-05 5.9100916286585214e-08 0.00012155233267646123 2.125779783739832e-05 0.0</stand>
        <channel-parameters>0.11100346089721531 0.00010262503264140667 0.17456355627647738 9.164366563891283e-05 3.1723970484000665e-05 1.581663686590937e-05 5.68814561659064e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00020838689028605486" sigma-channel="0.1718780880236513" sigma-noise="0.2990159518136188" total="0.3448951434954781">
        <stand>2.545433342817748e-06 7.958349977035385e-06 0.0 4.129346353684157e-05 8.4403057270715e-05 0.00012944807264112778 0.00013330210710944443 0.0</stand>
        <channel-parameters>0.08986127804837768 4.433030259407557e-05 4.193482828808686e-05 0.10650727410921465 0.10061417322527651 0.00010610164189115945 3.97106141867768e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.00012510549534549135" sigma-channel="0.17062677613277893" sigma-noise="0.34422809656423803" total="0.3841959068614459">
        <stand>2.7258792655259923e-06 1.654133413091399e-05 0.0 3.9776124606751004e-05 6.408444353832597e-08 1.4094686688245844e-05 0.0001165741584771363 0.0</stand>
        <channel-parameters>0.09188934965130245 9.285850466229286e-05 0.1437700203582652 1.69171641461993e-05 9.483039894208383e-05 8.634846336651827e-05 6.523506016389329e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00021155542712312324" sigma-channel="0.21756613057892804" sigma-noise="0.3302689828720116" total="0.39549041325688167">
        <stand>1.923729335256904e-06 7.963014480684362e-06 0.0 4.1330751901247616e-05 8.435552454405056e-05 0.00013263548829128407 0.00013517518294043637 0.0</stand>
        <channel-parameters>0.11492060278129536 4.4020394220929726e-05 3.483601204097365e-05 0.12716257160249808 0.13400723862221248 0.00011247201389462576 2.8468633614812814e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00014713070539170643" sigma-channel="0.20686767365975356" sigma-noise="0.3000860077708409" total="0.3644802712255959">
        <stand>1.4267870483771193e-06 1.6543839294506663e-05 0.0 3.977185444090285e-05 2.860867581577953e-08 2.149949141368542e-06 0.000140660181372491 0.0</stand>
        <channel-parameters>0.11100346089721531 0.00010264179756315873 0.17456355627647738 9.164366563891283e-05 3.1723970484000665e-05 0.00010465670185025728 1.006080263942009e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.00020837239231938592" sigma-channel="0.1718780939178167" sigma-noise="0.2990159518136188" total="0.3448951464240691">
        <stand>2.545433342817748e-06 7.963050139201062e-06 0.0 4.131787354069269e-05 8.435320757945492e-05 0.0001294122220580809 0.0001333379576924913 0.0</stand>
        <channel-parameters>0.08986127804837768 6.317625812713229e-05 4.193482828808685e-05 0.10650727410921466 0.10061417322527651 0.00010613017711694478 3.963544781247326e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="0.00011385519242840839" sigma-channel="0.17062675321984727" sigma-noise="0.34422809656423803" total="0.3841958931867829">
        <stand>2.7258792655259923e-06 1.6531074526673808e-05 0.0 3.9829407231942654e-05 4.4728419889688706e-08 0.00010529939391217951 2.8199221232890934e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 7.695848898036601e-05 0.1437700203582652 1.69171641461993e-05 9.483039894205836e-05 2.0887643139797535e-06 4.873627376520069e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.00021160750127960614" sigma-channel="0.21756613408494654" sigma-noise="0.3302689828720116" total="0.39549041521346207">
        <stand>1.9237293352569035e-06 7.950356084124231e-06 0.0 4.131436183711724e-05 8.442090945970157e-05 0.0001326589289501886 0.00013519862359934087 0.0</stand>
        <channel-parameters>0.11492060278129536 5.8802489810206836e-05 3.4836012041004366e-05 0.12716257160249808 0.13400723862221245 0.00011249151760867043 2.8490692538882205e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.00013071149365377453" sigma-channel="0.20686764526171067" sigma-noise="0.3000860077708409" total="0.3644802488495923">
        <stand>1.4267870483771195e-06 1.654096428221702e-05 0.0 3.978678564084626e-05 5.910091628657059e-08 0.00012155233267646117 2.1257797837398354e-05 0.0</stand>
        <channel-parameters>0.11100346089721531 7.908499646019978e-05 0.17456355627647738 9.164366563891283e-05 3.172397048397024e-05 1.5816636865909397e-05 5.688145616590637e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00020843712115225073" sigma-channel="0.17187808418293377" sigma-noise="0.2990159518136188" total="0.34489514161181445">
        <stand>2.545433342817748e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071502e-05 0.00012944807264112778 0.00013337380827553821 0.0</stand>
        <channel-parameters>0.08986127804837768 2.52368335448537e-05 4.193482828808685e-05 0.10650727410921466 0.10061417322527651 0.00010615871234273013 3.965887904548805e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.00013038911266709417" sigma-channel="0.17062677039050297" sigma-noise="0.34422809656423803" total="0.38419590606805337">
        <stand>2.7258792655259923e-06 1.6532899541989484e-05 0.0 3.9819929126865926e-05 6.408444353831135e-08 1.4094686688245878e-05 0.0001222140027237145 0.0</stand>
        <channel-parameters>0.09188934965130245 7.696902926444508e-05 0.1437700203582652 1.69171641461993e-05 9.483039894205836e-05 9.052599199447778e-05 6.523528239751032e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00021158819427319553" sigma-channel="0.21756613409845582" sigma-noise="0.3302689828720116" total="0.39549041521056405">
        <stand>1.9237293352569035e-06 7.956521011107346e-06 0.0 4.134637900718397e-05 8.435552454405053e-05 0.0001326354882912841 0.00013522206425824537 0.0</stand>
        <channel-parameters>0.11492060278129536 5.883785601228064e-05 3.4836012041004366e-05 0.12716257160249808 0.13400723862221245 0.0001125110213227151 2.8443786666642155e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00010723225384663507" sigma-channel="0.20686764970934193" sigma-noise="0.3000860077708409" total="0.36448024370994986">
        <stand>1.4267870483771195e-06 1.653269443548485e-05 0.0 3.982973458249226e-05 2.8608675815794168e-08 2.1499491413685074e-06 9.814458569769434e-05 0.0</stand>
        <channel-parameters>0.11100346089721531 7.903677289821169e-05 0.17456355627647738 9.164366563891283e-05 3.172397048397024e-05 7.302342811843852e-05 1.0060935170053305e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.00020842129105953138" sigma-channel="0.17187808417568148" sigma-noise="0.2990159518136188" total="0.3448951415986337">
        <stand>2.545433342817748e-06 7.953118905131169e-06 0.0 4.134177392939062e-05 8.435320757945491e-05 0.0001294839232241747 0.0001333379576924913 0.0</stand>
        <channel-parameters>0.08986127804837768 2.5262950295702107e-05 4.193482828808685e-05 0.10650727410921466 0.10061417322527651 0.00010613017711694478 3.9687182953762045e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.00014031998310988652" sigma-channel="0.1706267574768002" sigma-noise="0.34422809656423803" total="0.3841959038316037">
        <stand>2.7258792655259923e-06 1.6543159146229663e-05 0.0 3.976664650167429e-05 4.472841988968871e-08 0.0001334887672886713 2.8199221232891082e-06 0.0</stand>
        <channel-parameters>0.09188934965130245 7.702828309223571e-05 0.1437700203582652 1.69171641461993e-05 9.483039894205836e-05 2.0887643139797637e-06 6.178330802134107e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0002115753072411426" sigma-channel="0.21756612855556162" sigma-noise="0.3302689828720116" total="0.3954904121544275">
        <stand>1.9237293352569035e-06 7.956849553701249e-06 0.0 4.1298734731180895e-05 8.442090945970158e-05 0.00013261204763237954 0.00013519862359934087 0.0</stand>
        <channel-parameters>0.11492060278129536 3.245202959572033e-05 3.4836012041004366e-05 0.12716257160249808 0.13400723862221245 0.00011249151760867043 2.8465845590711556e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="0.00012673085725151237" sigma-channel="0.2068676447061943" sigma-noise="0.3000860077708409" total="0.36448024712848237">
        <stand>1.4267870483771195e-06 1.6535569447774494e-05 0.0 3.981480338254885e-05 5.910091628657059e-08 0.00011725243439372417 2.1257797837398337e-05 0.0</stand>
        <channel-parameters>0.11100346089721531 7.905353781996372e-05 0.17456355627647738 9.164366563891283e-05 3.172397048397024e-05 1.5816636865909384e-05 5.486928238495906e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00020838689028605483" sigma-channel="0.17187809390795167" sigma-noise="0.2990159518136188" total="0.3448951464279123">
        <stand>2.545433342817748e-06 7.958349977035381e-06 0.0 4.129346353684155e-05 8.440305727071504e-05 0.00012944807264112778 0.0001333021071094444 0.0</stand>
        <channel-parameters>0.08986127804837768 6.31501413762839e-05 4.193482828808685e-05 0.10650727410921466 0.10061417322527651 0.00010610164189115943 3.9710614186776834e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.00012510549534549138" sigma-channel="0.17062676824723685" sigma-noise="0.34422809656423803" total="0.3841959033593664">
        <stand>2.7258792655259923e-06 1.654133413091399e-05 0.0 3.977612460675102e-05 6.408444353831134e-08 1.4094686688245909e-05 0.00011657415847713633 0.0</stand>
        <channel-parameters>0.09188934965130245 7.701774280815664e-05 0.1437700203582652 1.69171641461993e-05 9.483039894205836e-05 8.634846336651829e-05 6.523506016389357e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.0002115554271231232" sigma-channel="0.21756612855112106" sigma-noise="0.3302689828720116" total="0.3954904121413499">
        <stand>1.9237293352569035e-06 7.963014480684367e-06 0.0 4.133075190124763e-05 8.435552454405052e-05 0.0001326354882912841 0.00013517518294043634 0.0</stand>
        <channel-parameters>0.11492060278129536 3.248739579779414e-05 3.4836012041004366e-05 0.12716257160249808 0.13400723862221245 0.00011247201389462573 2.8468633614812804e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00014713070539170645" sigma-channel="0.20686766331920595" sigma-noise="0.3000860077708409" total="0.36448026535662253">
        <stand>1.4267870483771195e-06 1.6543839294506663e-05 0.0 3.9771854440902853e-05 2.8608675815794174e-08 2.149949141368478e-06 0.00014066018137249103 0.0</stand>
        <channel-parameters>0.11100346089721531 7.910176138195182e-05 0.17456355627647738 9.164366563891283e-05 3.172397048397024e-05 0.0001046567018502573 1.006080263941979e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="0.12402920550229664" sigma-channel="0.21101769784971344" sigma-noise="0.2990159518136188" total="0.386422375209211">
        <stand>7.647191166487663e-07 1.1690556285707246e-05 0.12341363262625563 2.8134352423571664e-05 3.489662669046702e-21 9.446452653294947e-05 8.082740526506629e-21 0.012341363262625558</stand>
        <channel-parameters>0.08986127804837767 0.09409901073536905 0.09872720086610233 0.07526714963287102 0.07114534208567595 2.7775925441909843e-21 0.08440931220386438</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="0.2540680028081107" sigma-channel="0.20973145555211184" sigma-noise="0.34422809656423803" total="0.47647750834971003">
        <stand>1.9877743367426716e-06 8.876251861589336e-09 1.1614505611999094e-05 2.136148117943584e-08 6.996916624443234e-22 0.2540680025322053 6.996916624443234e-22 1.1614505611999107e-06</stand>
        <channel-parameters>0.09188934965130244 5.861898311474337e-05 7.716816198775053e-05 0.10435048952244919 0.1040519340268396 5.182735236667531e-22 0.11759163167188891</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="0.12395903078804638" sigma-channel="0.24311005621991713" sigma-noise="0.3302689828720116" total="0.4284226205471371">
        <stand>1.221040256105779e-06 1.1683972590347707e-05 0.12334383672325745 2.8118508181350178e-05 3.642167207282676e-21 3.615336006620384e-05 3.642167207282676e-21 0.012334383672325745</stand>
        <channel-parameters>0.11492060278129536 0.09710019829668931 0.12536379974261025 0.08993469890789009 0.09481274322018833 1.1196250609778795e-21 0.06060954835570974</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="0.2540949758543382" sigma-channel="0.2397017950008568" sigma-noise="0.3000860077708409" total="0.4605136472905995">
        <stand>3.0708337692493265e-07 3.9625500035055585e-09 0.00012392636914212817 9.536225271932573e-09 3.788784621799982e-21 0.25409494533146443 8.042932356599445e-22 1.2392636914212817e-05</stand>
        <channel-parameters>0.11100346089721531 4.403906305319387e-05 4.182523030871361e-05 0.12475800442015901 0.12422562102439086 5.984257701313018e-22 0.11890590364186389</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="0.12402913355568077" sigma-channel="0.2109154912447884" sigma-noise="0.2990159518136188" total="0.3863665485735116">
        <stand>7.647191166487663e-07 1.169055628570725e-05 0.12341358332824341 2.8134352423571664e-05 5.786201597776666e-21 5.8020347748508676e-05 3.489662669046702e-21 0.012341358332824336</stand>
        <channel-parameters>0.08986127804837767 0.0939821922993489 0.09872720086610233 0.07526714963287102 0.07114534208567595 9.49665317165555e-22 0.0842839188692019</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="0.2537561952388461" sigma-channel="0.20965056981400662" sigma-noise="0.34422809656423803" total="0.47627570850261874">
        <stand>1.9877743367426716e-06 8.876251861588818e-09 0.0001757928911484194 2.136148117943584e-08 3.893386195015603e-21 0.25375613373073685 3.893386195015603e-21 1.7579289114841943e-05</stand>
        <channel-parameters>0.09188934965130244 8.981021202723436e-05 7.716816198775053e-05 0.10435048952244919 0.1040519340268396 2.8838974230978412e-21 0.11744728683498135</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="0.12395907419876626" sigma-channel="0.2430346554237102" sigma-noise="0.3302689828720116" total="0.4283798511373404">
        <stand>1.221040256105779e-06 1.1683972590347707e-05 0.1233438689564261 2.8118508181350178e-05 3.642167207282676e-21 6.35478336760149e-05 3.642167207282676e-21 0.012334386895642608</stand>
        <channel-parameters>0.11492060278129536 0.0969682482475514 0.12536379974261025 0.08993469890789009 0.09481274322018833 3.0304518317134603e-21 0.06051833601984621</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="0.2537645093979201" sigma-channel="0.23962512825624455" sigma-noise="0.3000860077708409" total="0.46029147328799164">
        <stand>3.0708337692493265e-07 3.9625500035053e-09 4.026343373091411e-05 9.53622527192951e-09 8.042932356599445e-22 0.25376450617160223 8.042932356599445e-22 4.026343373091413e-06</stand>
        <channel-parameters>0.11100346089721531 2.286315155219403e-05 4.182523030871361e-05 0.12475800442015901 0.12422562102439086 5.984257701313018e-22 0.11875128168905148</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="0.49611669502804384" sigma-channel="0.5328817407616377" sigma-noise="0.2990159518136188" total="0.7870865671333152">
        <stand>7.647191166487662e-07 1.1690556285707246e-05 0.4936544565574176 2.8134352423571664e-05 1.7941710380702838e-22 0.00032319183795513666 1.7941710380702838e-22 0.049365445655741746</stand>
        <channel-parameters>0.0898612780483777 0.37622081528744605 0.09872720086610233 0.07526714963287101 0.07114534208567592 5.62658849568765e-21 0.3374491588134638</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="1.015804249528463" sigma-channel="0.5011991606641081" sigma-noise="0.34422809656423803" total="1.1838715531993869">
        <stand>1.9877743367426716e-06 8.87625186158891e-09 0.0002927275543442406 2.1361481179435218e-08 2.7987666497772936e-21 1.0158042069266187 2.7987666497772936e-21 2.9272755434424055e-05</stand>
        <channel-parameters>0.09188934965130244 0.0002812627758277099 7.716816198775051e-05 0.10435048952244914 0.10405193402683957 2.0730940946670124e-21 0.4701500094321942</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="0.49583617138398023" sigma-channel="0.505382980197166" sigma-noise="0.3302689828720116" total="0.781244562587802">
        <stand>1.2210402561057791e-06 1.1683972590347712e-05 0.4933753952431664 2.8118508181350178e-05 5.382513114210852e-21 0.00018570515067953193 5.382513114210852e-21 0.04933753952431662</stand>
        <channel-parameters>0.11492060278129536 0.3882028681130504 0.1253637997426102 0.08993469890789009 0.09481274322018833 4.478500243911518e-21 0.2423013749190436</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="1.0158841535108207" sigma-channel="0.5189562664486259" sigma-noise="0.3000860077708409" total="1.1795710372421557">
        <stand>3.0708337692493265e-07 3.962550003505522e-09 0.0002494188185314784 9.536225271932158e-09 5.968982772280076e-21 1.0158841225860644 1.375904914820149e-21 2.494188185314783e-05</stand>
        <channel-parameters>0.11100346089721531 0.0001443923849612757 4.182523030871362e-05 0.12475800442015901 0.12422562102439086 1.0237273195553953e-21 0.475391681638237</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="0.4961166230826042" sigma-channel="0.532719862781653" sigma-noise="0.2990159518136188" total="0.7869769344396278">
        <stand>7.647191166487662e-07 1.169055628570725e-05 0.4936544072605785 2.8134352423571664e-05 4.7724949612669555e-21 0.00028674765917069596 4.7724949612669555e-21 0.04936544072605783</stand>
        <channel-parameters>0.0898612780483777 0.3761039968514259 0.09872720086610233 0.07526714963287101 0.07114534208567592 3.79866126866222e-21 0.3373237654788013</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="1.0154924419422815" sigma-channel="0.5010637789261236" sigma-noise="0.34422809656423803" total="1.1835467006662068">
        <stand>1.9877743367426716e-06 8.876251861589169e-09 0.0004569020326974335 2.136148117943675e-08 1.0980466922602488e-20 1.01549233812515 6.38738906514256e-21 4.569020326974334e-05</stand>
        <channel-parameters>0.09188934965130244 0.00031245400474020095 7.716816198775051e-05 0.10435048952244914 0.10405193402683957 4.731247798862176e-21 0.4700056645952867</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="0.4958362147939306" sigma-channel="0.5052378983010383" sigma-noise="0.3302689828720116" total="0.7811507452650456">
        <stand>1.2210402561057791e-06 1.1683972590347712e-05 0.4933754274755679 2.8118508181350178e-05 7.894352567509249e-22 0.00021309962428934303 1.5071036719790386e-21 0.04933754274755678</stand>
        <channel-parameters>0.11492060278129536 0.3880709180639126 0.1253637997426102 0.08993469890789009 0.09481274322018833 6.568467024403559e-22 0.24221016258318018</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="1.0155536870387103" sigma-channel="0.5188146227189945" sigma-noise="0.3000860077708409" total="1.1792241161309467">
        <stand>3.0708337692493265e-07 3.962550003505263e-09 8.523292311337789e-05 9.536225271929097e-09 3.217172942639778e-21 1.015553683426202 3.217172942639778e-21 8.523292311337785e-06</stand>
        <channel-parameters>0.11100346089721531 0.00012321647346027592 4.182523030871362e-05 0.12475800442015901 0.12422562102439086 2.3937030805252074e-21 0.47523705968542457</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="1.4883500097451043" sigma-channel="1.525371329122077" sigma-noise="0.2990159518136188" total="2.1520580806880907">
        <stand>7.647191166487663e-07 1.169055628570725e-05 1.4809633203704076 2.8134352423571675e-05 9.150272294158448e-21 0.0009331313350809693 9.257922556442665e-21 0.14809633203704076</stand>
        <channel-parameters>0.08986127804837768 1.1285456274263177 0.09872720086610239 0.075267149632871 0.07114534208567591 7.368831633946261e-21 1.0122220831057291</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="3.0471009320532523" sigma-channel="1.4209582592604364" sigma-noise="0.34422809656423803" total="3.3797099649444013">
        <stand>1.987774336742671e-06 8.87625186158993e-09 0.0010423738127908382 2.136148117943369e-08 2.3506443990967705e-22 3.047100751978387 1.3414231901822357e-22 0.00010423738127908381</stand>
        <channel-parameters>0.09188934965130244 0.000874979556395621 7.716816198775051e-05 0.10435048952244914 0.10405193402683957 9.936149890300649e-23 1.4103056834596748</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="1.4875085545634612" sigma-channel="1.3893392032267926" sigma-noise="0.3302689828720116" total="2.062043336734136">
        <stand>1.2210402561057795e-06 1.1683972590347705e-05 1.4801262179651737 2.8118508181350175e-05 9.150272294158448e-21 0.0005845099256484069 9.257922556442665e-21 0.1480126217965173</stand>
        <channel-parameters>0.1149206027812954 1.1644766542900131 0.12536379974261028 0.08993469890789008 0.09481274322018832 9.136140497579495e-21 0.7268129124212673</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="3.0473219851283324" sigma-channel="1.4411289848989102" sigma-noise="0.3000860077708409" total="3.384239300673356">
        <stand>3.0708337692493265e-07 3.962550003504585e-09 0.0005840538876120435 9.536225271933955e-09 9.654882898615716e-22 3.0473219285983313 1.1807888144300056e-21 5.8405388761204334e-05</stand>
        <channel-parameters>0.11100346089721526 0.00041200124338282724 4.182523030871361e-05 0.12475800442015893 0.12422562102439078 8.785532742394713e-22 1.426020422961899</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="1.4883499378097265" sigma-channel="1.5252016913846183" sigma-noise="0.2990159518136188" total="2.1519377956204315">
        <stand>7.647191166487663e-07 1.169055628570725e-05 1.4809632710835805 2.8134352423571675e-05 1.0872676490705921e-20 0.0008966871562965282 1.1410927802127005e-20 0.148096327108358</stand>
        <channel-parameters>0.08986127804837768 1.1284288089902976 0.09872720086610239 0.075267149632871 0.07114534208567591 8.054304344080798e-21 1.0120966897710666</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="3.0467891244537264" sigma-channel="1.4208150162017614" sigma-noise="0.34422809656423803" total="3.379368618783419">
        <stand>1.987774336742671e-06 8.876251861589796e-09 0.0012065149483341839 2.1361481179432898e-08 2.314901147947714e-21 3.046788883176918 3.906527096173345e-22 0.00012065149483341835</stand>
        <channel-parameters>0.09188934965130244 0.0009061707853081118 7.716816198775051e-05 0.10435048952244914 0.10405193402683957 2.8936311122537e-22 1.410161338622767</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="1.4875085979668328" sigma-channel="1.389180892916003" sigma-noise="0.3302689828720116" total="2.0619367069130585">
        <stand>1.2210402561057795e-06 1.1683972590347705e-05 1.4801262501910288 2.8118508181350188e-05 8.719671245021581e-21 0.000611904399258218 9.79617386786375e-21 0.14801262501910284</stand>
        <channel-parameters>0.1149206027812954 1.1643447042408757 0.12536379974261028 0.08993469890789008 0.09481274322018832 8.150870443918961e-21 0.7267217000854038</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="3.0469915186608008" sigma-channel="1.4409759782515557" sigma-noise="0.3000860077708409" total="3.383876578238149">
        <stand>3.0708337692493265e-07 3.962550003504693e-09 0.00041990133732252514 9.536225271935387e-09 3.286697070365002e-21 3.046991489438468 3.286697070365002e-21 4.1990133732252515e-05</stand>
        <channel-parameters>0.11100346089721526 0.0003908253318818274 4.182523030871361e-05 0.12475800442015893 0.12422562102439078 2.4454317633389276e-21 1.4258658010090859</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="2.976699982870183" sigma-channel="3.036587972297997" sigma-noise="0.2990159518136188" total="4.2627479213487645">
        <stand>7.647191166487661e-07 1.169055628570725e-05 2.9619266160805036 2.8134352423571668e-05 1.0119124654716402e-20 0.001848040580769718 9.257922556442665e-21 0.2961926616080503</stand>
        <channel-parameters>0.08986127804837771 2.2570328456346256 0.09872720086610232 0.07526714963287102 0.07114534208567595 7.368831633946261e-21 2.0243814695441262</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="6.0940459586491444" sigma-channel="2.8258810932294773" sigma-noise="0.34422809656423803" total="6.726179679555403">
        <stand>1.9877743367426725e-06 8.8762518615897e-09 0.002166874469345897 2.1361481179433974e-08 1.507944689653134e-21 6.09404556955604 2.6920975747795215e-21 0.0002166874469345897</stand>
        <channel-parameters>0.09188934965130242 0.0017655547272474872 7.716816198775051e-05 0.10435048952244913 0.10405193402683954 1.9940824952258544e-21 2.8205391945008964</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="2.97501713027689" sigma-channel="2.7536543352591063" sigma-noise="0.3302689828720116" total="4.067236988986446">
        <stand>1.2210402561057791e-06 1.1683972590347705e-05 2.960252452054324 2.811850818135017e-05 9.903824130147969e-21 0.0011827170881017195 8.396720458168929e-21 0.2960252452054323</stand>
        <channel-parameters>0.11492060278129534 2.328887333555458 0.1253637997426102 0.08993469890789005 0.09481274322018829 8.419580458553652e-21 1.4535802186746034</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="6.094478735339256" sigma-channel="2.8595480413833094" sigma-noise="0.3000860077708409" total="6.738674770942826">
        <stand>3.0708337692493265e-07 3.962550003504706e-09 0.0010859752201732202 9.536225271934815e-09 5.853483011704301e-22 6.094478637616731 1.2312498748757322e-21 0.000108597522017322</stand>
        <channel-parameters>0.11100346089721534 0.0008134145310151546 4.182523030871361e-05 0.12475800442015902 0.12422562102439087 9.160982859591068e-22 2.851963534947391</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="2.976699910968769" sigma-channel="3.0364175485091898" sigma-noise="0.2990159518136188" total="4.2626264706510515">
        <stand>7.647191166487661e-07 1.1690556285707248e-05 2.961926566827472 2.8134352423571675e-05 1.1195627277558573e-20 0.0018115964019852775 1.0334425179284836e-20 0.29619265668274714</stand>
        <channel-parameters>0.08986127804837771 2.256916027198605 0.09872720086610232 0.07526714963287102 0.07114534208567595 7.540199811479896e-21 2.024256076209464</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="6.093734151007582" sigma-channel="2.825737040929277" sigma-noise="0.34422809656423803" total="6.725836655026651">
        <stand>1.9877743367426725e-06 8.876251861589773e-09 0.002330903052904147 2.1361481179433543e-08 3.0133663262839818e-21 6.093733700754572 1.6139129165891602e-21 0.00023309030529041465</stand>
        <channel-parameters>0.09188934965130242 0.0017967459561599778 7.716816198775051e-05 0.10435048952244913 0.10405193402683954 1.1954527673659528e-21 2.8203948496639883</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="2.9750171736580544" sigma-channel="2.7534945907575983" sigma-noise="0.3302689828720116" total="4.067128870092393">
        <stand>1.2210402561057791e-06 1.1683972590347707e-05 2.960252484258082 2.8118508181350185e-05 8.396720458168929e-21 0.0012101115617115304 7.750818884463627e-21 0.2960252484258081</stand>
        <channel-parameters>0.11492060278129534 2.3287553835063197 0.1253637997426102 0.08993469890789005 0.09481274322018829 6.449040351232585e-21 1.4534890063387391</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="6.094148268890363" sigma-channel="2.8593938236178054" sigma-noise="0.3000860077708409" total="6.738310453950819">
        <stand>3.0708337692493265e-07 3.962550003504851e-09 0.0009219352296959174 9.536225271935677e-09 1.1908810265191511e-21 6.094148198456868 1.406181551087585e-21 9.21935229695917e-05</stand>
        <channel-parameters>0.11100346089721534 0.0007922386195141546 4.182523030871361e-05 0.12475800442015902 0.12422562102439087 1.0462543265871767e-21 2.8518089129945783</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="0.12402895118060474" sigma-channel="0.2110260908428209" sigma-noise="0.2990159518136188" total="0.3864268768944103">
        <stand>7.647191166487657e-07 1.169055628570725e-05 0.12341337956663287 2.8134352423571664e-05 3.489662669046702e-21 9.446452653297145e-05 2.1987440479578665e-17 0.012341337956663286</stand>
        <channel-parameters>0.08986127804837767 0.09411783057415127 0.09872720086610233 0.07526714963287102 0.07114534208567595 1.7497219311398092e-17 0.08440931220386438</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="0.2540680028081169" sigma-channel="0.20973146057774905" sigma-noise="0.34422809656423803" total="0.47647751056185184">
        <stand>1.9877743367426716e-06 8.87625186159089e-09 1.1614639797280152e-05 2.1361481179440442e-08 3.893386195015603e-21 0.2540680025322053 1.448724780555734e-20 1.1614639797280135e-06</stand>
        <channel-parameters>0.09188934965130244 7.445974496889651e-05 7.716816198776815e-05 0.10435048952244919 0.1040519340268396 1.0730951033759246e-20 0.11759163167188891</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="0.12395928531391984" sigma-channel="0.243114662826266" sigma-noise="0.3302689828720116" total="0.42842530824401576">
        <stand>1.221040256105779e-06 1.1683972590347707e-05 0.12334408998598584 2.8118508181350178e-05 3.642167207282676e-21 3.6153360066181844e-05 2.2003695669183582e-17 0.012334408998598579</stand>
        <channel-parameters>0.11492060278129536 0.09711173129511247 0.12536379974261025 0.08993469890789009 0.09481274322018834 1.83061832420054e-17 0.06060954835570974</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="0.2540949758542509" sigma-channel="0.23970179183185888" sigma-noise="0.3000860077708409" total="0.46051364564105735">
        <stand>3.070833769249326e-07 3.962550003503488e-09 0.00012392619183935796 9.53622527192338e-09 8.042932356599445e-22 0.25409494533146443 1.4592401296621584e-20 1.2392619183935792e-05</stand>
        <channel-parameters>0.11100346089721531 2.0499026871969864e-05 4.1825230308692236e-05 0.12475800442015901 0.12422562102439086 1.0857319938580052e-20 0.1189059036418639</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="0.12402887923394292" sigma-channel="0.21090710595378667" sigma-noise="0.2990159518136188" total="0.38636188950883105">
        <stand>7.647191166487657e-07 1.1690556285707246e-05 0.12341333026862066 2.8134352423571664e-05 1.0379279455236593e-20 5.8020347748530665e-05 2.195059717731189e-17 0.012341333026862064</stand>
        <channel-parameters>0.08986127804837767 0.09396337246056669 0.09872720086610233 0.07526714963287102 0.07114534208567595 1.7469721859244677e-17 0.0842839188692019</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="0.25375619523894" sigma-channel="0.20965056362658088" sigma-noise="0.34422809656423803" total="0.4762757057790419">
        <stand>1.9877743367426716e-06 8.876251861591407e-09 0.0001757930253337005 2.1361481179438907e-08 6.996916624443234e-22 0.25375613373073685 1.7680478026287715e-20 1.7579302533370042e-05</stand>
        <channel-parameters>0.09188934965130244 7.396945017311509e-05 7.716816198776815e-05 0.10435048952244919 0.1040519340268396 1.3096231009506828e-20 0.11744728683498135</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="0.12395932872461708" sigma-channel="0.24303005410982267" sigma-noise="0.3302689828720116" total="0.4283773143220753">
        <stand>1.221040256105779e-06 1.1683972590347709e-05 0.12334412221915449 2.8118508181350178e-05 8.235245064742603e-21 6.354783367599294e-05 2.1966529416129955e-17 0.012334412221915449</stand>
        <channel-parameters>0.11492060278129536 0.09695671524912826 0.12536379974261025 0.08993469890789009 0.09481274322018834 1.8275259197821195e-17 0.06051833601984623</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="0.25376450939794853" sigma-channel="0.2396251316585007" sigma-noise="0.3000860077708409" total="0.46029147505920254">
        <stand>3.070833769249326e-07 3.962550003503229e-09 4.0263611033684354e-05 9.536225271926442e-09 3.788784621799982e-21 0.25376450617160223 1.2987441714021234e-20 4.0263611033684375e-06</stand>
        <channel-parameters>0.11100346089721531 4.640318773338384e-05 4.1825230308692236e-05 0.12475800442015901 0.12422562102439086 9.663166946034797e-21 0.11875128168905148</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="0.49611567774116827" sigma-channel="0.5328950279572141" sigma-noise="0.2990159518136188" total="0.7870949218239838">
        <stand>7.647191166487657e-07 1.1690556285707246e-05 0.49365344431892655 2.8134352423571664e-05 4.7724949612669555e-21 0.00032319183795522465 8.790322112158712e-17 0.04936534443189265</stand>
        <channel-parameters>0.0898612780483777 0.3762396351262281 0.09872720086610233 0.07526714963287101 0.07114534208567592 6.996828450292541e-17 0.3374491588134638</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="1.0158042495286193" sigma-channel="0.5011991698039509" sigma-noise="0.34422809656423803" total="1.1838715570689287">
        <stand>1.9877743367426716e-06 8.876251861590984e-09 0.0002927280910853648 2.136148117944443e-08 1.0980466922602488e-20 1.0158042069266187 3.967378229134459e-20 2.9272809108536478e-05</stand>
        <channel-parameters>0.09188934965130244 0.00029710353768191386 7.716816198776812e-05 0.10435048952244914 0.10405193402683957 2.9387045821714305e-20 0.4701500094321943</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="0.4958371894874747" sigma-channel="0.5053918391625558" sigma-noise="0.3302689828720116" total="0.7812509395951224">
        <stand>1.2210402561057791e-06 1.1683972590347712e-05 0.49337640829407986 2.8118508181350178e-05 3.803642600709002e-21 0.00018570515067944403 8.79706460691978e-17 0.049337640829407975</stand>
        <channel-parameters>0.11492060278129536 0.3882144011114735 0.1253637997426102 0.08993469890789009 0.09481274322018833 7.319183091956301e-17 0.2423013749190436</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="1.0158841535106449" sigma-channel="0.5189562604328293" sigma-noise="0.3000860077708409" total="1.179571034595334">
        <stand>3.070833769249326e-07 3.96255000350319e-09 0.00024941810932039736 9.53622527192601e-09 3.217172942639778e-21 1.0158841225860644 6.309097328164892e-20 2.494181093203974e-05</stand>
        <channel-parameters>0.11100346089721531 0.00012085234878000042 4.1825230308692236e-05 0.12475800442015901 0.12422562102439086 4.6942163132113033e-20 0.475391681638237</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="0.49611560579568287" sigma-channel="0.5327065760088918" sigma-noise="0.2990159518136188" total="0.786967299114861">
        <stand>7.647191166487657e-07 1.1690556285707246e-05 0.49365339502208766 2.8134352423571664e-05 4.7724949612669555e-21 0.00028674765917078383 8.78614887032416e-17 0.04936533950220874</stand>
        <channel-parameters>0.0898612780483777 0.3760851770126436 0.09872720086610233 0.07526714963287101 0.07114534208567592 6.992587087898584e-17 0.3373237654788013</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="1.0154924419425253" sigma-channel="0.5010637692985175" sigma-noise="0.34422809656423803" total="1.1835466965904935">
        <stand>1.9877743367426716e-06 8.876251861590984e-09 0.0004569025694385576 2.1361481179439837e-08 2.7987666497772936e-21 1.01549233812515 4.326051241694314e-20 4.569025694385577e-05</stand>
        <channel-parameters>0.09188934965130244 0.00029661324288613247 7.716816198776812e-05 0.10435048952244914 0.10405193402683957 3.204378489641882e-20 0.4700056645952866</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="0.49583723289740256" sigma-channel="0.5052290399116901" sigma-noise="0.3302689828720116" total="0.7811456620533422">
        <stand>1.2210402561057791e-06 1.1683972590347712e-05 0.49337644052648144 2.8118508181350178e-05 5.382513114210852e-21 0.0002130996242892551 8.792762184770487e-17 0.049337644052648136</stand>
        <channel-parameters>0.11492060278129536 0.3880593850654894 0.1253637997426102 0.08993469890789009 0.09481274322018833 7.315409209084098e-17 0.24221016258318018</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="1.0155536870386501" sigma-channel="0.5188146288437003" sigma-noise="0.3000860077708409" total="1.179224118825537">
        <stand>3.070833769249326e-07 3.962550003503707e-09 8.523221390229692e-05 9.53622527192601e-09 5.968982772280076e-21 1.015553683426202 6.126421280870743e-20 8.523221390229689e-06</stand>
        <channel-parameters>0.11100346089721531 0.00014675650964141439 4.1825230308692236e-05 0.12475800442015901 0.12422562102439086 4.5582981562012613e-20 0.4752370596854247</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="1.4883469578844248" sigma-channel="1.5253852530280245" sigma-noise="0.2990159518136188" total="2.1520658392898198">
        <stand>7.647191166487658e-07 1.169055628570725e-05 1.4809602836549347 2.8134352423571675e-05 1.0765026228421704e-20 0.0009331313350812331 2.6365863714043866e-16 0.14809602836549343</stand>
        <channel-parameters>0.08986127804837768 1.1285644472651002 0.09872720086610239 0.075267149632871 0.07114534208567591 2.098573845235994e-16 1.012222083105729</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="3.0471009320538087" sigma-channel="1.4209582691029556" sigma-noise="0.34422809656423803" total="3.379709969083071">
        <stand>1.987774336742671e-06 8.876251861592137e-09 0.0010423754230142114 2.136148117943821e-08 2.314901147947714e-21 3.047100751978387 1.3839450437845014e-19 0.00010423754230142112</stand>
        <channel-parameters>0.09188934965130244 0.0008908203182499604 7.716816198776815e-05 0.10435048952244914 0.10405193402683957 1.025111649748159e-19 1.4103056834596759</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="1.4875116088739286" sigma-channel="1.3893488696402734" sigma-noise="0.3302689828720116" total="2.0620520529687707">
        <stand>1.2210402561057795e-06 1.1683972590347709e-05 1.4801292571179145 2.8118508181350185e-05 1.0872676490705921e-20 0.0005845099256481432 2.6386898575294197e-16 0.14801292571179134</stand>
        <channel-parameters>0.1149206027812954 1.1644881872884363 0.12536379974261028 0.08993469890789008 0.09481274322018833 2.195508610073475e-16 0.7268129124212676</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="3.0473219851279203" sigma-channel="1.4411289783613566" sigma-noise="0.3000860077708409" total="3.3842392978890627">
        <stand>3.070833769249326e-07 3.962550003502523e-09 0.0005840517599788005 9.536225271928929e-09 3.286697070365002e-21 3.0473219285983313 1.8688789884842132e-19 5.8405175997880035e-05</stand>
        <channel-parameters>0.11100346089721526 0.0003884612072014152 4.182523030869224e-05 0.12475800442015893 0.12422562102439078 1.390519400611654e-19 1.4260204229618987</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="1.4883468859490012" sigma-channel="1.5251877674765695" sigma-noise="0.2990159518136188" total="2.1519258161965658">
        <stand>7.647191166487658e-07 1.169055628570725e-05 1.4809602343681076 2.8134352423571675e-05 9.257922556442665e-21 0.0008966871562967921 2.6360610381244393e-16 0.14809602343681072</stand>
        <channel-parameters>0.08986127804837768 1.1284099891515154 0.09872720086610239 0.075267149632871 0.07114534208567591 2.098123146929081e-16 1.0120966897710666</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="3.046789124454371" sigma-channel="1.420815006187108" sigma-noise="0.34422809656423803" total="3.379368614573459">
        <stand>1.987774336742671e-06 8.876251861592089e-09 0.001206516558557556 2.1361481179438424e-08 2.3506443990967705e-22 3.046788883176918 1.3929123947345442e-19 0.0001206516558557556</stand>
        <channel-parameters>0.09188934965130244 0.0008903300234541788 7.716816198776815e-05 0.10435048952244914 0.10405193402683957 1.0317539192281171e-19 1.4101613386227678</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="1.487511652277278" sigma-channel="1.3891712265248792" sigma-noise="0.3302689828720116" total="2.0619323978522255">
        <stand>1.2210402561057795e-06 1.1683972590347705e-05 1.48012928934377 2.8118508181350178e-05 1.0011474392432185e-20 0.0006119043992579542 2.638181748291438e-16 0.1480129289343769</stand>
        <channel-parameters>0.1149206027812954 1.1643331712424525 0.12536379974261028 0.08993469890789008 0.09481274322018833 2.195039263247913e-16 0.7267217000854038</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="3.0469915186605045" sigma-channel="1.440975984828424" sigma-noise="0.3000860077708409" total="3.3838765810385487">
        <stand>3.070833769249326e-07 3.9625500035025715e-09 0.00041989920968928243 9.5362252719285e-09 9.654882898615716e-22 3.046991489438468 1.8429399008709244e-19 4.198992096892822e-05</stand>
        <channel-parameters>0.11100346089721526 0.0004143653680628291 4.182523030869224e-05 0.12475800442015893 0.12422562102439078 1.3712189180245288e-19 1.4258658010090863</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="2.9766938791487996" sigma-channel="3.0366019607198456" sigma-noise="0.2990159518136188" total="4.262753623826804">
        <stand>7.647191166487658e-07 1.1690556285707248e-05 2.961920542649558 2.8134352423571675e-05 1.0334425179284836e-20 0.0018480405807702455 5.272806731917006e-16 0.2961920542649556</stand>
        <channel-parameters>0.08986127804837771 2.2570516654734076 0.09872720086610232 0.07526714963287102 0.07114534208567594 4.196876928751485e-16 2.0243814695441267</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="6.094045958650301" sigma-channel="2.8258811031708713" sigma-noise="0.34422809656423803" total="6.726179683733146">
        <stand>1.9877743367426725e-06 8.876251861592028e-09 0.0021668776897926425 2.1361481179438566e-08 3.0133663262839818e-21 6.09404556955604 2.817292517017462e-19 0.00021668776897926418</stand>
        <channel-parameters>0.09188934965130242 0.0017813954891020298 7.716816198776815e-05 0.10435048952244913 0.10405193402683954 2.0868165198564197e-19 2.8205391945008964</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="2.975023238897813" sigma-channel="2.7536640892331383" sigma-noise="0.3302689828720116" total="4.067248060957374">
        <stand>1.221040256105779e-06 1.168397259034771e-05 2.960258530359804 2.8118508181350175e-05 1.0549725703853269e-20 0.0011827170881011917 5.277056764271987e-16 0.29602585303598045</stand>
        <channel-parameters>0.11492060278129534 2.3288988665538803 0.1253637997426102 0.08993469890789003 0.09481274322018832 4.39073776173173e-16 1.4535802186746034</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="6.09447873533849" sigma-channel="2.8595480347841065" sigma-noise="0.3000860077708409" total="6.738674768141769">
        <stand>3.0708337692493254e-07 3.9625500035025715e-09 0.001085970964906734 9.536225271929074e-09 1.1908810265191511e-21 6.094478637616731 3.6709832761894335e-19 0.00010859709649067342</stand>
        <channel-parameters>0.11100346089721534 0.0007898744948335374 4.1825230308692236e-05 0.12475800442015902 0.12422562102439087 2.7313558000898117e-19 2.8519635349473917</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="2.9766938072473406" sigma-channel="3.0364035600784676" sigma-noise="0.2990159518136188" total="4.262612243824304">
        <stand>7.647191166487658e-07 1.1690556285707248e-05 2.961920493396527 2.8134352423571668e-05 1.0980326752990138e-20 0.0018115964019858048 5.272337376773447e-16 0.29619204933965265</stand>
        <channel-parameters>0.08986127804837771 2.256897207359823 0.09872720086610232 0.07526714963287102 0.07114534208567594 4.1965102008515634e-16 2.024256076209464</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="6.093734151008825" sigma-channel="2.825737030901324" sigma-noise="0.34422809656423803" total="6.725836650814716">
        <stand>1.9877743367426725e-06 8.876251861591832e-09 0.0023309062733508925 2.1361481179438712e-08 1.507944689653134e-21 6.093733700754572 2.812083463798533e-19 0.00023309062733508918</stand>
        <channel-parameters>0.09188934965130242 0.0017809051943062483 7.716816198776815e-05 0.10435048952244913 0.10405193402683954 2.0829580854750373e-19 2.820394849663989</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="2.975023282278955" sigma-channel="2.7534848367841125" sigma-noise="0.3302689828720116" total="4.067126734876747">
        <stand>1.221040256105779e-06 1.1683972590347705e-05 2.9602585625635625 2.8118508181350175e-05 9.473223081011098e-21 0.0012101115617110026 5.276550808039252e-16 0.2960258562563562</stand>
        <channel-parameters>0.11492060278129534 2.3287438505078963 0.1253637997426102 0.08993469890789003 0.09481274322018832 4.390349027910558e-16 1.4534890063387391</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="6.094148268889713" sigma-channel="2.8593938302368285" sigma-noise="0.3000860077708409" total="6.738310456759006">
        <stand>3.0708337692493254e-07 3.962550003502475e-09 0.0009219309744294313 9.536225271929648e-09 5.853483011704301e-22 6.094148198456868 3.697555229602479e-19 9.219309744294312e-05</stand>
        <channel-parameters>0.11100346089721534 0.0008157786556949512 4.1825230308692236e-05 0.12475800442015902 0.12422562102439087 2.7511263775111766e-19 2.8518089129945783</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="0.2182782405599821" sigma-channel="0.21102250899635625" sigma-noise="0.2990159518136188" total="0.42612959184276683">
        <stand>1.3199290702647449e-06 1.1683651670633507e-05 0.12339862274560619 2.8117735859818313e-05 2.7647054339764284e-21 0.17962708078986886 9.446452653296047e-05 0.012339862274560617</stand>
        <channel-parameters>0.08986127804837767 0.09406432675663351 0.09866889112423646 0.07526636360817521 0.07123014799070011 7.518891923733126e-05 0.08445731016209085</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="0.2540680403601025" sigma-channel="0.25607792794106776" sigma-noise="0.34422809656423803" total="0.49861754559507004">
        <stand>3.858499560632884e-07 6.195274522036615e-09 6.517838882145082e-05 1.4909473296569733e-08 1.124945240870068e-20 0.0001221919157298894 0.2540680025322053 6.517838882145081e-06</stand>
        <channel-parameters>0.09188934965130244 4.5414070828367005e-05 5.3860340527733984e-05 0.10435051821427259 0.10405192079088903 0.1881924939098692 2.118700723467876e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="0.21818793572389" sigma-channel="0.24312595296570017" sigma-noise="0.3302689828720116" total="0.4645361184539318">
        <stand>1.5666647104123262e-06 1.169302896888863e-05 0.12338158624713257 2.814030315323385e-05 4.849726227521194e-21 0.17952918167869447 3.615336006621484e-05 0.012338158624713257</stand>
        <channel-parameters>0.11492060278129536 0.09717679699463107 0.1254609706335053 0.08982973501653592 0.09477651872004503 3.0081270298679552e-05 0.060561772899343336</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="0.2540949669146679" sigma-channel="0.2811774234651054" sigma-noise="0.3000860077708409" total="0.4834010837158752">
        <stand>2.9902599872152486e-06 8.185990066320006e-09 8.625745768984251e-05 1.9700305428860354e-08 3.965117994135328e-21 5.869132545414403e-05 0.2540949453314644 8.625745768984251e-06</stand>
        <channel-parameters>0.11100346089721531 4.564684369558882e-05 8.640418910189732e-05 0.12475797792280496 0.12422562410515031 0.18905662338647639 1.3594474960205537e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="0.21799891181463135" sigma-channel="0.2109031751273593" sigma-noise="0.2990159518136188" total="0.42592747536425657">
        <stand>1.3199290702647449e-06 1.168365167063351e-05 0.12328256039471443 2.8117735859818316e-05 1.8283724234834988e-21 0.17936818464458656 5.802034774851968e-05 0.012328256039471443</stand>
        <channel-parameters>0.08986127804837767 0.09390579274383483 0.09866889112423646 0.07526636360817521 0.07123014799070011 4.61812216828628e-05 0.08433558201316296</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="0.2537561867678649" sigma-channel="0.25590821103614103" sigma-noise="0.34422809656423803" total="0.49837154539853495">
        <stand>3.858499560632884e-07 6.195274522036615e-09 6.526651111717276e-05 1.4909473296569733e-08 4.3598356225107904e-21 0.00015038128910638114 0.25375613373073685 6.526651111717276e-06</stand>
        <channel-parameters>0.09188934965130244 5.818366674471941e-05 5.3860340527733984e-05 0.10435051821427259 0.10405192079088903 0.18796148738037285 2.6074797513649278e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="0.21803606180026341" sigma-channel="0.2430498598560234" sigma-noise="0.3302689828720116" total="0.46442497743845995">
        <stand>1.5666647104123262e-06 1.1693028968888631e-05 0.12349758323593699 2.814030315323385e-05 4.33642948739866e-21 0.17926391070211187 6.354783367602588e-05 0.012349758323593696</stand>
        <channel-parameters>0.11492060278129536 0.09704207418482363 0.1254609706335053 0.08982973501653592 0.09477651872004503 5.287474132979543e-05 0.06047228727650272</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="0.25376452880032907" sigma-channel="0.28101218404389494" sigma-noise="0.3000860077708409" total="0.48313134416865783">
        <stand>2.9902599872152486e-06 8.185990066320522e-09 8.62181179990961e-05 1.9700305428860354e-08 1.6685790654053643e-21 6.299122373688105e-05 0.25376450617160223 8.621811799909609e-06</stand>
        <channel-parameters>0.11100346089721531 9.256235585770932e-05 8.640418910189732e-05 0.12475797792280496 0.12422562410515031 0.1888107636677137 1.4590445984059265e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="0.8726939518939685" sigma-channel="0.5328652297785149" sigma-noise="0.2990159518136188" total="1.065340615117168">
        <stand>1.3199290702647447e-06 1.168365167063351e-05 0.49342039607503796 2.8117735859818313e-05 2.7204118364740682e-21 0.7181199789415521 0.00032319183795518063 0.04934203960750377</stand>
        <channel-parameters>0.0898612780483777 0.376019506007336 0.09866889112423646 0.07526636360817521 0.07123014799070011 0.00025724413061762236 0.3376466484249716</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="1.0158043795666576" sigma-channel="0.7722050249976516" sigma-noise="0.34422809656423803" total="1.3216096703046116">
        <stand>3.858499560632883e-07 6.195274522036898e-09 0.00026084573977797125 1.4909473296572407e-08 5.956647846393343e-21 0.0005310517229842952 1.0158042069266182 2.608457397779712e-05</stand>
        <channel-parameters>0.09188934965130244 0.00020081067718799657 5.3860340527733984e-05 0.10435051821427263 0.10405192079088904 0.752423465845232 9.207971435716458e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="0.872523792328102" sigma-channel="0.5055235384473159" sigma-noise="0.3302689828720116" total="1.0610982127730781">
        <stand>1.566664710412326e-06 1.1693028968888631e-05 0.4937003418520084 2.814030315323386e-05 3.566484377214858e-21 0.7177188202499039 0.0001857051506795759 0.049370034185200834</stand>
        <channel-parameters>0.11492060278129536 0.38850510376381303 0.12546097063350525 0.08982973501653592 0.09477651872004504 0.000154515287741392 0.24211286316311242</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="1.0158842103857428" sigma-channel="0.7839893284816134" sigma-noise="0.3000860077708409" total="1.317843544637965">
        <stand>2.9902599872152486e-06 8.185990066321113e-09 0.00034497082075513974 1.9700305428861595e-08 4.377777332891493e-21 0.00024121514924068172 1.0158841225860644 3.4497082075513966e-05</stand>
        <channel-parameters>0.11100346089721531 0.000252960643025536 8.640418910189733e-05 0.12475797792280496 0.12422562410515031 0.7558577039677616 5.587185637660761e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="0.8724146247207262" sigma-channel="0.5326762177999379" sigma-noise="0.2990159518136188" total="1.0650172627123264">
        <stand>1.3199290702647447e-06 1.168365167063351e-05 0.4933043364862447 2.8117735859818313e-05 7.313489693933995e-21 0.7178610827962699 0.0002867476591707398 0.04933043364862445</stand>
        <channel-parameters>0.0898612780483777 0.3758609719945374 0.09866889112423646 0.07526636360817521 0.07123014799070011 0.00022823643306315385 0.3375249202760437</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="1.0154925259739638" sigma-channel="0.7719799413327615" sigma-noise="0.34422809656423803" total="1.321238465453286">
        <stand>3.858499560632883e-07 6.19527452203638e-09 0.00026093385997652335 1.4909473296566282e-08 5.956647846393343e-21 0.0005592410963607871 1.0154923381251502 2.6093385997652335e-05</stand>
        <channel-parameters>0.09188934965130244 0.00021358027310434906 5.3860340527733984e-05 0.10435051821427263 0.10405192079088904 0.752192459315736 9.696750463614396e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="0.8723719168020792" sigma-channel="0.5053771556041151" sigma-noise="0.3302689828720116" total="1.0609035920755254">
        <stand>1.566664710412326e-06 1.169302896888863e-05 0.4938163360802698 2.814030315323386e-05 1.0265934802450687e-21 0.7174535492733216 0.00021309962428938694 0.04938163360802697</stand>
        <channel-parameters>0.11492060278129536 0.3883703809540056 0.12546097063350525 0.08982973501653592 0.09477651872004504 0.00017730875877250792 0.2420233775402719</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="1.015553772271371" sigma-channel="0.7837523101284165" sigma-noise="0.3000860077708409" total="1.3174478206236793">
        <stand>2.9902599872152486e-06 8.185990066320077e-09 0.00034493148200061513 1.9700305428861595e-08 4.377777332891493e-21 0.00024551504752341876 1.015553683426202 3.4493148200061506e-05</stand>
        <channel-parameters>0.11100346089721531 0.0002998761551876566 8.640418910189733e-05 0.12475797792280496 0.12422562410515031 0.7556118442489989 5.686782740045375e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="2.6178025188553935" sigma-channel="1.5252898168387403" sigma-noise="0.2990159518136188" total="3.0444719726935583">
        <stand>1.3199290702647444e-06 1.1683651670633508e-05 1.480145116850832 2.8117735859818316e-05 1.3792689855165307e-21 2.1541010406793735 0.0009331313350811012 0.1480145116850832</stand>
        <channel-parameters>0.08986127804837768 1.1278999840092092 0.09866889112423646 0.07526636360817524 0.07123014799070007 0.0007427246942983984 1.012818217125987</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="3.0471012848431847" sigma-channel="2.26371082061709" sigma-noise="0.34422809656423803" total="3.8115227799314177">
        <stand>3.8584995606328864e-07 6.195274522036768e-09 0.0007826253484807961 1.4909473296568813e-08 1.0549725703853269e-20 0.001621344542329377 3.0471007519783875 7.826253484807963e-05</stand>
        <channel-parameters>0.09188934965130244 0.0006152016274803423 5.386034052773398e-05 0.10435051821427256 0.10405192079088899 2.2570393910062005 2.811269333504758e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="2.6174194832170694" sigma-channel="1.3898018143938298" sigma-noise="0.3302689828720116" total="2.9818637519953866">
        <stand>1.566664710412327e-06 1.1693028968888633e-05 1.4812170315631377 2.8140303153233854e-05 3.2124246970214476e-22 2.152891189773129 0.0005845099256485387 0.14812170315631376</stand>
        <channel-parameters>0.1149206027812954 1.1653805884816317 0.12546097063350534 0.08982973501653592 0.09477651872004506 0.00048633933425529187 0.7262491038664967</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="3.0473221930248235" sigma-channel="2.276860086247002" sigma-noise="0.3000860077708409" total="3.8157982143329026">
        <stand>2.9902599872152486e-06 8.185990066320651e-09 0.0010348731195161669 1.9700305428859867e-08 1.3348632523242915e-20 0.0007279453460047819 3.0473219285983313 0.00010348731195161666</stand>
        <channel-parameters>0.11100346089721526 0.0008057974412387287 8.640418910189736e-05 0.12475797792280505 0.12422562410515031 2.2673272521845225 1.686115401536589e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="2.6175232051426907" sigma-channel="1.5250917431617583" sigma-noise="0.2990159518136188" total="3.044132568394425">
        <stand>1.3199290702647444e-06 1.1683651670633508e-05 1.4800290808330157 2.8117735859818316e-05 8.81386522452027e-22 2.153842144534092 0.0008966871562966603 0.14800290808330158</stand>
        <channel-parameters>0.08986127804837768 1.1277414499964107 0.09866889112423646 0.07526636360817524 0.07123014799070007 0.00071371699674393 1.012696488977059</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="3.0467894312504584" sigma-channel="2.263480498467885" sigma-noise="0.34422809656423803" total="3.811136679232084">
        <stand>3.8584995606328864e-07 6.195274522037174e-09 0.0007827134507826872 1.4909473296568506e-08 1.4640435670653516e-20 0.001649533915705869 3.0467888831769185 7.82713450782687e-05</stand>
        <channel-parameters>0.09188934965130244 0.0006279712233966948 5.386034052773398e-05 0.10435051821427256 0.10405192079088899 2.2568083844767037 2.860147236294598e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="2.617267594223886" sigma-channel="1.3896420933963591" sigma-noise="0.3302689828720116" total="2.9816559842746475">
        <stand>1.566664710412327e-06 1.1693028968888633e-05 1.4813330022336966 2.814030315323385e-05 2.4723291438174553e-22 2.152625918796546 0.0006119043992583497 0.1481333002233697</stand>
        <channel-parameters>0.1149206027812954 1.1652458656718243 0.12546097063350534 0.08982973501653592 0.09477651872004506 0.0005091328052864078 0.7261596182436563</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="3.0469917549104513" sigma-channel="2.276615273101812" sigma-noise="0.3000860077708409" total="3.8153882460730717">
        <stand>2.9902599872152486e-06 8.185990066320625e-09 0.0010348337887510974 1.9700305428860486e-08 1.1841528851263874e-20 0.0007322452442875189 3.0469914894384678 0.0001034833788751097</stand>
        <channel-parameters>0.11100346089721526 0.0008527129534008491 8.640418910189736e-05 0.12475797792280505 0.12422562410515031 2.2670813924657587 1.696075111775014e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="5.235465357587165" sigma-channel="3.036409688101497" sigma-noise="0.2990159518136188" total="6.059644531152874">
        <stand>1.3199290702647453e-06 1.1683651670633507e-05 2.960232175909663 2.8117735859818316e-05 1.1168714711987518e-21 4.308072633286106 0.0018480405807699814 0.2960232175909662</stand>
        <channel-parameters>0.08986127804837771 2.2557207010120197 0.09866889112423646 0.07526636360817521 0.07123014799070013 0.0014709455398195625 2.025575570177509</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="6.094046642840495" sigma-channel="4.5173029010549435" sigma-noise="0.34422809656423803" total="7.593544822246008">
        <stand>3.8584995606328827e-07 6.1952745220369055e-09 0.0015652947783185217 1.490947329656788e-08 1.5501637768927253e-20 0.003256783771347001 6.094045569556041 0.0001565294778318522</stand>
        <channel-parameters>0.09188934965130242 0.0012367880529188609 5.386034052773399e-05 0.10435051821427266 0.10405192079088903 4.513963278747653 5.646977618404458e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="5.234763039982267" sigma-channel="2.754587966999569" sigma-noise="0.3302689828720116" total="5.924489560607776">
        <stand>1.5666647104123253e-06 1.1693028968888631e-05 2.9624920882222434 2.814030315323385e-05 1.934288086814894e-21 4.305649744057967 0.001182717088101983 0.29624920882222433</stand>
        <channel-parameters>0.11492060278129534 2.33069381555836 0.12546097063350523 0.08982973501653592 0.09477651872004503 0.0009840754040261418 1.452453464921573</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="6.094479166989075" sigma-channel="4.5393058509158495" sigma-noise="0.3000860077708409" total="7.605131526612972">
        <stand>2.9902599872152486e-06 8.185990066320564e-09 0.0020697265601651972 1.9700305428859057e-08 1.2918031474106045e-20 0.0014580406411509328 6.09447863761673 0.00020697265601651968</stand>
        <channel-parameters>0.11100346089721534 0.001635052638558517 8.640418910189732e-05 0.12475797792280496 0.12422562410515031 4.534531574509662 3.3772106581923823e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="5.235186089312878" sigma-channel="3.036210696478927" sigma-noise="0.2990159518136188" total="6.0593035344490795">
        <stand>1.3199290702647453e-06 1.1683651670633508e-05 2.960116219458032 2.8117735859818316e-05 4.440573319223953e-22 4.307813737140823 0.001811596401985541 0.29601162194580327</stand>
        <channel-parameters>0.08986127804837771 2.2555621669992205 0.09866889112423646 0.07526636360817521 0.07123014799070013 0.0014419378422650944 2.0254538420285813</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="6.093734789247751" sigma-channel="4.5170720688307" sigma-noise="0.34422809656423803" total="7.593157231294703">
        <stand>3.8584995606328827e-07 6.195274522036936e-09 0.0015653828202084454 1.490947329656754e-08 1.2056829375832309e-20 0.0032849731447234924 6.093733700754573 0.00015653828202084451</stand>
        <channel-parameters>0.09188934965130242 0.001249557648835213 5.386034052773399e-05 0.10435051821427266 0.10405192079088903 4.5137322722181565 5.695855521194256e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="5.234611105534098" sigma-channel="2.7544268000497105" sigma-noise="0.3302689828720116" total="5.924280380270696">
        <stand>1.5666647104123253e-06 1.1693028968888631e-05 2.9626079793714255 2.814030315323384e-05 5.147553801510437e-22 4.305384473081385 0.001210111561711794 0.2962607979371425</stand>
        <channel-parameters>0.11492060278129534 2.3305590927485524 0.12546097063350523 0.08982973501653592 0.09477651872004503 0.0010068688750572577 1.452363979298733</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="6.094148728874713" sigma-channel="4.539060266939661" sigma-noise="0.3000860077708409" total="7.6047201426887145">
        <stand>2.9902599872152486e-06 8.1859900663205e-09 0.002069687256369331 1.970030542885999e-08 1.2918031474106045e-20 0.0014623405394336697 6.094148198456868 0.00020696872563693303</stand>
        <channel-parameters>0.11100346089721534 0.0016819681507206376 8.640418910189732e-05 0.12475797792280496 0.12422562410515031 4.5342857147909 3.387170368430846e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="0.21821199233760047" sigma-channel="0.21101412063265848" sigma-noise="0.2990159518136188" total="0.4260915067744528">
        <stand>1.3199290702647453e-06 1.1683651670633512e-05 0.12328256039471443 2.8117735859818313e-05 6.428625212975552e-21 0.1796270807898688 9.446452653293845e-05 0.012328256039471448</stand>
        <channel-parameters>0.08986127804837767 0.0940455069178513 0.09866889112423646 0.07526636360817521 0.07123014799070011 7.518891923731376e-05 0.08445731016209085</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="0.25406804038295083" sigma-channel="0.2560779312402914" sigma-noise="0.34422809656423803" total="0.49861754730111385">
        <stand>3.858499560632883e-07 6.195274522038332e-09 6.526651111719414e-05 1.4909473296572592e-08 4.3598356225107904e-21 0.00012219191572988941 0.2540680025322053 6.526651111719415e-06</stand>
        <channel-parameters>0.09188934965130244 6.125483268252015e-05 5.3860340527751595e-05 0.10435051821427259 0.10405192079088903 0.1881924939098692 2.1187007249090994e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="0.21825420707998622" sigma-channel="0.24313056290434346" sigma-noise="0.3302689828720116" total="0.4645696617016758">
        <stand>1.5666647104123247e-06 1.1693028968888628e-05 0.12349758323593699 2.814030315323385e-05 4.842549105338874e-21 0.17952918167869447 3.615336006619283e-05 0.012349758323593694</stand>
        <channel-parameters>0.11492060278129536 0.09718832999305418 0.1254609706335053 0.08982973501653592 0.09477651872004503 3.0081270298661246e-05 0.060561772899343336</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="0.2540949669011828" sigma-channel="0.28117742827201686" sigma-noise="0.3000860077708409" total="0.48340108650479835">
        <stand>2.9902599872152486e-06 8.18599006632253e-09 8.62181179991175e-05 1.970030542886307e-08 1.6685790654053643e-21 5.869132545414402e-05 0.2540949453314644 8.621811799911752e-06</stand>
        <channel-parameters>0.11100346089721531 6.918687987681282e-05 8.64041891019187e-05 0.12475797792280496 0.12422562410515031 0.18905662338647639 1.3594474945643103e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="0.21806522477089235" sigma-channel="0.2109115554367475" sigma-noise="0.2990159518136188" total="0.4259655689256262">
        <stand>1.3199290702647453e-06 1.1683651670633512e-05 0.12339862274560619 2.8117735859818306e-05 2.757530501944301e-21 0.17936818464458654 5.802034774849772e-05 0.012339862274560623</stand>
        <channel-parameters>0.08986127804837767 0.09392461258261704 0.09866889112423646 0.07526636360817521 0.07123014799070011 4.6181221682845316e-05 0.08433558201316294</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="0.25375618674498845" sigma-channel="0.25590820792483504" sigma-noise="0.34422809656423803" total="0.4983715437892662">
        <stand>3.858499560632883e-07 6.195274522038849e-09 6.517838882147218e-05 1.4909473296569528e-08 1.124945240870068e-20 0.00015038128910638114 0.25375613373073685 6.51783888214722e-06</stand>
        <channel-parameters>0.09188934965130244 4.2342904890600116e-05 5.3860340527751595e-05 0.10435051821427259 0.10405192079088903 0.18796148738037285 2.6074797528036625e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="0.2179697241194454" sigma-channel="0.2430452553267921" sigma-noise="0.3302689828720116" total="0.4643914273723039">
        <stand>1.5666647104123247e-06 1.1693028968888628e-05 0.12338158624713257 2.814030315323385e-05 4.842549105338874e-21 0.1792639107021119 6.354783367600392e-05 0.012338158624713252</stand>
        <channel-parameters>0.11492060278129536 0.09703054118640048 0.1254609706335053 0.08982973501653592 0.09477651872004503 5.287474132977715e-05 0.06047228727650275</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="0.2537645288138317" sigma-channel="0.2810121772760226" sigma-noise="0.3000860077708409" total="0.4831313402392335">
        <stand>2.9902599872152486e-06 8.185990066322013e-09 8.62574576898639e-05 1.9700305428860006e-08 3.965117994135328e-21 6.299122373688104e-05 0.25376450617160223 8.625745768986389e-06</stand>
        <channel-parameters>0.11100346089721531 6.902231967651953e-05 8.64041891019187e-05 0.12475797792280496 0.12422562410515031 0.1888107636677137 1.459044596952589e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="0.8726276809825205" sigma-channel="0.5328519496146483" sigma-noise="0.2990159518136188" total="1.0652796859342">
        <stand>1.3199290702647449e-06 1.1683651670633512e-05 0.4933043364862447 2.8117735859818306e-05 2.7491115646025753e-21 0.7181199789415519 0.0003231918379550927 0.04933043364862448</stand>
        <channel-parameters>0.0898612780483777 0.37600068616855387 0.09866889112423646 0.07526636360817521 0.07123014799070011 0.00025724413061755237 0.3376466484249715</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="1.015804379589516" sigma-channel="0.7722050292794924" sigma-noise="0.34422809656423803" total="1.3216096728240232">
        <stand>3.8584995606328827e-07 6.195274522038591e-09 0.0002609338599766088 1.4909473296574643e-08 5.956647846393343e-21 0.0005310517229842952 1.0158042069266182 2.609338599766088e-05</stand>
        <channel-parameters>0.09188934965130244 0.00021665143904220046 5.3860340527751595e-05 0.10435051821427263 0.10405192079088904 0.752423465845232 9.207971441478157e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="0.8725900869686263" sigma-channel="0.5055324018446327" sigma-noise="0.3302689828720116" total="1.061156948918505">
        <stand>1.5666647104123247e-06 1.1693028968888628e-05 0.4938163360802698 2.814030315323386e-05 5.590962848975717e-21 0.7177188202499042 0.00018570515067948794 0.04938163360802696</stand>
        <channel-parameters>0.11492060278129536 0.38851663676223613 0.12546097063350525 0.08982973501653592 0.09477651872004504 0.00015451528774131882 0.2421128631631125</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="1.0158842103722514" sigma-channel="0.7839893364304069" sigma-noise="0.3000860077708409" total="1.3178435493563276">
        <stand>2.9902599872152486e-06 8.18599006632294e-09 0.0003449314820007006 1.9700305428863282e-08 4.377777332891493e-21 0.00024121514924068158 1.0158841225860644 3.449314820007006e-05</stand>
        <channel-parameters>0.11100346089721531 0.00027650067920681134 8.64041891019187e-05 0.12475797792280496 0.12422562410515031 0.7558577039677616 5.587185631838602e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="0.8724809118152588" sigma-channel="0.5326894974087888" sigma-noise="0.2990159518136188" total="1.0650782044388185">
        <stand>1.3199290702647449e-06 1.1683651670633512e-05 0.49342039607503796 2.8117735859818306e-05 2.7491115646025753e-21 0.7178610827962696 0.00028674765917065205 0.049342039607503795</stand>
        <channel-parameters>0.0898612780483777 0.3758797918333196 0.09866889112423646 0.07526636360817521 0.07123014799070011 0.00022823643306308397 0.3375249202760436</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="1.0154925259510985" sigma-channel="0.7719799371126915" sigma-noise="0.34422809656423803" total="1.3212384629699878">
        <stand>3.8584995606328827e-07 6.195274522038074e-09 0.0002608457397780567 1.490947329656852e-08 5.956647846393343e-21 0.0005592410963607871 1.0154923381251502 2.6084573977805666e-05</stand>
        <channel-parameters>0.09188934965130244 0.00019773951125028053 5.3860340527751595e-05 0.10435051821427263 0.10405192079088904 0.752192459315736 9.696750469373049e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="0.8723056055807692" sigma-channel="0.5053682928217141" sigma-noise="0.3302689828720116" total="1.0608448434924305">
        <stand>1.5666647104123247e-06 1.169302896888863e-05 0.4937003418520084 2.814030315323386e-05 9.9788499151579e-22 0.7174535492733217 0.0002130996242892991 0.04937003418520083</stand>
        <channel-parameters>0.11492060278129536 0.3883588479555825 0.12546097063350525 0.08982973501653592 0.09477651872004504 0.0001773087587724348 0.24202337754027195</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="1.0155537722848669" sigma-channel="0.7837523014751356" sigma-noise="0.3000860077708409" total="1.3174478154862288">
        <stand>2.9902599872152486e-06 8.185990066321905e-09 0.0003449708207552252 1.9700305428860218e-08 4.377777332891493e-21 0.00024551504752341865 1.015553683426202 3.4497082075522524e-05</stand>
        <channel-parameters>0.11100346089721531 0.0002763361190065181 8.64041891019187e-05 0.12475797792280496 0.12422562410515031 0.7556118442489989 5.686782734227209e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="2.617736256010418" sigma-channel="1.5252759002601535" sigma-noise="0.2990159518136188" total="3.0444080241296283">
        <stand>1.3199290702647447e-06 1.168365167063351e-05 1.4800290808330157 2.8117735859818306e-05 1.1973989134933907e-22 2.1541010406793735 0.0009331313350808377 0.14800290808330158</stand>
        <channel-parameters>0.08986127804837768 1.1278811641704272 0.09866889112423646 0.07526636360817524 0.07123014799070007 0.0007427246942981888 1.012818217125987</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="3.047101284866041" sigma-channel="2.2637108249775086" sigma-noise="0.34422809656423803" total="3.8115227825393974">
        <stand>3.8584995606328864e-07 6.195274522038458e-09 0.0007827134507829438 1.4909473296569892e-08 1.4640435670653516e-20 0.001621344542329377 3.0471007519783875 7.827134507829435e-05</stand>
        <channel-parameters>0.09188934965130244 0.0006310423893346815 5.386034052775162e-05 0.10435051821427256 0.10405192079088899 2.2570393910062005 2.811269335232932e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="2.617485769918805" sigma-channel="1.389811485090827" sigma-noise="0.3302689828720116" total="2.9819264445765796">
        <stand>1.566664710412326e-06 1.1693028968888625e-05 1.4813330022336966 2.8140303153233865e-05 8.212011951495717e-22 2.15289118977313 0.0005845099256482747 0.1481333002233697</stand>
        <channel-parameters>0.1149206027812954 1.1653921214800547 0.12546097063350534 0.08982973501653592 0.09477651872004506 0.00048633933425507226 0.726249103866497</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="3.0473221930113334" sigma-channel="2.2768600946996815" sigma-noise="0.3000860077708409" total="3.815798219365784">
        <stand>2.9902599872152486e-06 8.185990066321846e-09 0.001034833788751354 1.9700305428862792e-08 1.1841528851263874e-20 0.0007279453460047818 3.0473219285983313 0.00010348337887513535</stand>
        <channel-parameters>0.11100346089721526 0.0008293374774201404 8.640418910191868e-05 0.12475797792280505 0.12422562410515031 2.2673272521845225 1.6861153997905306e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="2.6175894733809315" sigma-channel="1.5251056596967012" sigma-noise="0.2990159518136188" total="3.044196521881033">
        <stand>1.3199290702647447e-06 1.1683651670633512e-05 1.480145116850832 2.8117735859818313e-05 8.423843278158508e-22 2.1538421445340914 0.0008966871562963968 0.1480145116850832</stand>
        <channel-parameters>0.08986127804837768 1.127760269835193 0.09866889112423646 0.07526636360817524 0.07123014799070007 0.0007137169967437203 1.0126964889770589</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="3.0467894312276003" sigma-channel="2.263480494128516" sigma-noise="0.34422809656423803" total="3.8111366766366057">
        <stand>3.8584995606328864e-07 6.19527452203876e-09 0.0007826253484810529 1.490947329657004e-08 1.0549725703853269e-20 0.001649533915705869 3.0467888831769185 7.826253484810528e-05</stand>
        <channel-parameters>0.09188934965130244 0.0006121304615427615 5.386034052775162e-05 0.10435051821427256 0.10405192079088899 2.2568083844767037 2.860147238022293e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="2.6172013019963467" sigma-channel="1.3896324227343582" sigma-noise="0.3302689828720116" total="2.98159328657234">
        <stand>1.566664710412326e-06 1.169302896888863e-05 1.4812170315631377 2.814030315323386e-05 1.6857148005150588e-22 2.1526259187965477 0.0006119043992580858 0.14812170315631376</stand>
        <channel-parameters>0.1149206027812954 1.1652343326734012 0.12546097063350534 0.08982973501653592 0.09477651872004506 0.0005091328052861881 0.7261596182436562</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="3.046991754923943" sigma-channel="2.276615264406523" sigma-noise="0.3000860077708409" total="3.815388240895429">
        <stand>2.9902599872152486e-06 8.18599006632249e-09 0.0010348731195164234 1.9700305428861522e-08 1.3348632523242915e-20 0.0007322452442875188 3.0469914894384678 0.00010348731195164234</stand>
        <channel-parameters>0.11100346089721526 0.0008291729172198471 8.640418910191868e-05 0.12475797792280505 0.12422562410515031 2.2670813924657587 1.6960751100294333e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="5.235399138831444" sigma-channel="3.0363957070432965" sigma-noise="0.2990159518136188" total="6.059580313195543">
        <stand>1.3199290702647455e-06 1.1683651670633514e-05 2.960116219458032 2.811773585981831e-05 3.4713004498289517e-22 4.308072633286106 0.0018480405807694545 0.29601162194580327</stand>
        <channel-parameters>0.08986127804837771 2.2557018811732377 0.09866889112423646 0.07526636360817521 0.07123014799070013 0.0014709455398191431 2.0255755701775104</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="6.094046642863336" sigma-channel="4.517302905419744" sigma-noise="0.34422809656423803" total="7.593544824860903">
        <stand>3.858499560632882e-07 6.195274522038382e-09 0.0015653828202089578 1.490947329656981e-08 1.2056829375832309e-20 0.003256783771347001 6.094045569556041 0.0001565382820208958</stand>
        <channel-parameters>0.09188934965130242 0.001252628814773403 5.386034052775159e-05 0.10435051821427266 0.10405192079088903 4.513963278747653 5.646977621860588e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="5.234829282611496" sigma-channel="2.754597725231042" sigma-noise="0.3302689828720116" total="5.924552628425385">
        <stand>1.5666647104123247e-06 1.1693028968888628e-05 2.9626079793714255 2.814030315323386e-05 9.492986996352343e-23 4.305649744057967 0.0011827170881014552 0.2962607979371425</stand>
        <channel-parameters>0.11492060278129534 2.330705348556783 0.12546097063350523 0.08982973501653592 0.09477651872004503 0.0009840754040257025 1.4524534649215737</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="6.094479166975593" sigma-channel="4.539305859455981" sigma-noise="0.3000860077708409" total="7.605131531699551">
        <stand>2.9902599872152486e-06 8.185990066322196e-09 0.002069687256369845 1.9700305428860665e-08 1.2918031474106045e-20 0.0014580406411509323 6.09447863761673 0.00020696872563698447</stand>
        <channel-parameters>0.11100346089721534 0.001658592674740135 8.64041891019187e-05 0.12475797792280496 0.12422562410515031 4.534531574509662 3.377210654700465e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="5.235252310763382" sigma-channel="3.0362246775230477" sigma-noise="0.2990159518136188" total="6.059367754905809">
        <stand>1.3199290702647455e-06 1.1683651670633512e-05 2.960232175909663 2.8117735859818306e-05 5.086054384092208e-22 4.307813737140823 0.0018115964019850136 0.2960232175909662</stand>
        <channel-parameters>0.08986127804837771 2.2555809868380035 0.09866889112423646 0.07526636360817521 0.07123014799070013 0.0014419378422646746 2.0254538420285817</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="6.09373478922491" sigma-channel="4.517072064476446" sigma-noise="0.34422809656423803" total="7.593157228686082">
        <stand>3.858499560632882e-07 6.195274522038389e-09 0.0015652947783190345 1.490947329657101e-08 1.5501637768927253e-20 0.0032849731447234924 6.093733700754573 0.00015652947783190344</stand>
        <channel-parameters>0.09188934965130242 0.0012337168869814832 5.386034052775159e-05 0.10435051821427266 0.10405192079088903 4.5137322722181565 5.695855524649966e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="5.234544860143861" sigma-channel="2.7544170418250777" sigma-noise="0.3302689828720116" total="5.9242173098395225">
        <stand>1.5666647104123247e-06 1.1693028968888625e-05 2.9624920882222434 2.814030315323385e-05 1.1430481463049726e-21 4.305384473081386 0.0012101115617112663 0.29624920882222433</stand>
        <channel-parameters>0.11492060278129534 2.330547559750129 0.12546097063350523 0.08982973501653592 0.09477651872004503 0.0010068688750568184 1.452363979298733</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="6.094148728888196" sigma-channel="4.53906025827784" sigma-noise="0.3000860077708409" total="7.604720137529503">
        <stand>2.9902599872152486e-06 8.185990066322036e-09 0.0020697265601657107 1.970030542886228e-08 1.2918031474106045e-20 0.0014623405394336695 6.094148198456868 0.00020697265601657102</stand>
        <channel-parameters>0.11100346089721534 0.0016584281145398414 8.64041891019187e-05 0.12475797792280496 0.12422562410515031 4.5342857147909 3.3871703649393535e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="0.2539588515423177" sigma-channel="0.22351818163320303" sigma-noise="0.2990159518136188" total="0.45151524363670253">
        <stand>2.545433342817747e-06 4.965617034947226e-09 5.484207219033387e-06 1.1950194348958175e-08 5.786201597776666e-21 0.17962708078986886 0.17952495672397803 5.48420721903336e-07</stand>
        <channel-parameters>0.08986127804837767 4.008098899990942e-05 4.193482828808686e-05 0.10650727410921464 0.1006141732252765 0.14289266000285059 3.589482722432247e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="0.17544791202992607" sigma-channel="0.2196748020658969" sigma-noise="0.34422809656423803" total="0.444445689553392">
        <stand>2.7258792655259923e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680846e-05 3.504240308731023e-26 0.00012219191572990495 9.79426077818521e-05 0.017457712258469853</stand>
        <channel-parameters>0.09188934965130244 0.13836014451035877 0.14377002035826517 1.69171641461993e-05 9.483039894208383e-05 7.254775664309198e-05 5.6554719718636625e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="0.2539927775144902" sigma-channel="0.26397649538360485" sigma-noise="0.3302689828720116" total="0.49322765756985765">
        <stand>1.9237293352569035e-06 3.2467347885062686e-09 9.239987144945748e-05 7.813552968171436e-09 1.345628278552713e-21 0.17952918167869447 0.17967079709426687 9.239987144945747e-06</stand>
        <channel-parameters>0.11492060278129536 2.5321575868266467e-05 3.483601204097365e-05 0.12716257160249805 0.13400723862221245 0.1494944260304741 1.6815832360392624e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="0.17546002002944985" sigma-channel="0.2496290454278063" sigma-noise="0.3000860077708409" total="0.42796318884896384">
        <stand>1.426787048377119e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 1.4016961234924092e-24 5.8691325454128454e-05 0.00010443047588040542 0.017458919936053377</stand>
        <channel-parameters>0.11100346089721531 0.13971557040464402 0.1745635562764774 9.164366563891283e-05 3.1723970484000665e-05 7.770037740356232e-05 2.7465102307645996e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="0.25358724190587234" sigma-channel="0.22338254554964904" sigma-noise="0.2990159518136188" total="0.4512391720060137">
        <stand>2.545433342817747e-06 4.965617034946708e-09 0.0001105781436727129 1.1950194348958175e-08 3.399954117143188e-21 0.17936818464458656 0.17925828080859307 1.1057814367271295e-05</stand>
        <channel-parameters>0.08986127804837767 3.9807358732895874e-05 4.193482828808686e-05 0.10650727410921464 0.1006141732252765 0.14268039964861667 3.584309208303373e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="0.17544784230769478" sigma-channel="0.21955791037495204" sigma-noise="0.34422809656423803" total="0.4443878979482672">
        <stand>2.7258792655259923e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680846e-05 4.4503851920884e-24 0.0001503812891063967 9.230276353527385e-05 0.017457703446240282</stand>
        <channel-parameters>0.09188934965130244 0.13817447621457782 0.14377002035826517 1.69171641461993e-05 9.483039894208383e-05 6.837022801513243e-05 6.9601753974777e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="0.2536139856387965" sigma-channel="0.26384914911599" sigma-noise="0.3302689828720116" total="0.4929645304158715">
        <stand>1.9237293352569035e-06 3.2467347885062686e-09 2.359711735495021e-05 7.813552968169904e-09 5.93870613601264e-21 0.17926391070211187 0.17940039984706818 2.3597117354950217e-06</stand>
        <channel-parameters>0.11492060278129536 2.8606039236481757e-05 3.483601204097365e-05 0.12716257160249805 0.13400723862221245 0.14926944299525677 1.6790985412221965e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="0.1754600915117699" sigma-channel="0.24951425610089187" sigma-noise="0.3000860077708409" total="0.42789627220944715">
        <stand>1.426787048377119e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169755e-05 2.523053022286337e-24 6.299122373686552e-05 0.00014694607155520207 0.01745892387002245</stand>
        <channel-parameters>0.11100346089721531 0.13951035179800142 0.1745635562764774 9.164366563891283e-05 3.1723970484000665e-05 0.00010933365113538106 2.9477276088593328e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="1.0152779664496359" sigma-channel="0.5965494455986767" sigma-noise="0.2990159518136188" total="1.2149366772145784">
        <stand>2.5454333428177475e-06 4.9656170349479565e-09 0.0001521580785107308 1.1950194348957456e-08 4.7724949612669555e-21 0.7181199789415519 0.7176998130228347 1.521580785107308e-05</stand>
        <channel-parameters>0.0898612780483777 0.00015991351059911735 4.193482828808686e-05 0.10650727410921464 0.1006141732252765 0.5712522494800515 0.00014350170618535678</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="0.7017915213983612" sigma-channel="0.5788798696771849" sigma-noise="0.34422809656423803" total="0.9726799193405502">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680847e-05 8.830685578002179e-24 0.0005310517229843573 0.000383310664757541 0.06983083581543019</stand>
        <channel-parameters>0.09188934965130244 0.5531620755977635 0.1437700203582652 1.69171641461993e-05 9.483039894208385e-05 0.00028392473363042856 0.000245789430258757</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="1.0154028971222246" sigma-channel="0.6360101143667373" sigma-noise="0.3302689828720116" total="1.2428312476391599">
        <stand>1.9237293352569035e-06 3.2467347885067165e-09 0.00019560262231973 7.81355296816952e-09 9.97559097167078e-21 0.7177188202499041 0.7182775925062694 1.9560262231973002e-05</stand>
        <channel-parameters>0.11492060278129536 0.00010621299852538879 3.483601204097365e-05 0.12716257160249805 0.13400723862221245 0.5976402295690704 6.722605901931451e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="0.7018401625907239" sigma-channel="0.5956319599882319" sigma-noise="0.3000860077708409" total="0.9681986664133749">
        <stand>1.426787048377119e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169756e-05 4.48542759517571e-24 0.0002412151492406194 0.00048149529703381657 0.06983568564521395</stand>
        <channel-parameters>0.11100346089721531 0.5585544537086122 0.1745635562764774 9.164366563891281e-05 3.1723970484000665e-05 0.00035825142021197727 0.00011287866990200499</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="1.0149063568033618" sigma-channel="0.5963461893787856" sigma-noise="0.2990159518136188" total="1.2145263398154342">
        <stand>2.5454333428177475e-06 4.965617034946922e-09 0.0002682176673039873 1.195019434896205e-08 1.7941710380702838e-22 0.7178610827962697 0.7174331371074496 2.6821766730398728e-05</stand>
        <channel-parameters>0.0898612780483777 0.00015963988033210378 4.193482828808686e-05 0.10650727410921464 0.1006141732252765 0.5710399891258175 0.00014344997104406802</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="0.7017914516782353" sigma-channel="0.5787024562757381" sigma-noise="0.34422809656423803" total="0.9725742938266752">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680848e-05 2.102544185238614e-24 0.000559241096360849 0.00037767082051096276 0.06983082700341033</stand>
        <channel-parameters>0.09188934965130244 0.5529764073019827 0.1437700203582652 1.69171641461993e-05 9.483039894208385e-05 0.000279747205002469 0.00025883646451489733</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="1.0150241052375335" sigma-channel="0.6357987095564731" sigma-noise="0.3302689828720116" total="1.2424135923009878">
        <stand>1.9237293352569035e-06 3.246734788506199e-09 7.960839405829884e-05 7.813552968172583e-09 7.894352567509249e-22 0.7174535492733214 0.7180071952590708 7.960839405829884e-06</stand>
        <channel-parameters>0.11492060278129536 0.00010949746189360408 3.483601204097365e-05 0.12716257160249805 0.13400723862221245 0.597415246533853 6.720121207114387e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="0.7018402340721056" sigma-channel="0.5954395405622283" sigma-noise="0.3000860077708409" total="0.9680803544578243">
        <stand>1.426787048377119e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.364070696381783e-24 0.00024551504752335653 0.0005240108927086134 0.0698356895790894</stand>
        <channel-parameters>0.11100346089721531 0.5583492351019698 0.1745635562764774 9.164366563891281e-05 3.1723970484000665e-05 0.0003898846939437962 0.0001148908436829523</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="3.0454622852129516" sigma-channel="1.7221431967671166" sigma-noise="0.2990159518136188" total="3.5114139972758496">
        <stand>2.545433342817746e-06 4.965617034948046e-09 0.0005725456098137872 1.195019434895418e-08 7.535518359895193e-21 2.1541010406793735 2.152832763153119 5.725456098137872e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004794669015303385 4.193482828808684e-05 0.10650727410921464 0.10061417322527642 1.7135444880859205 0.00043045338341478166</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="2.105374490530507" sigma-channel="1.6680506903525383" sigma-noise="0.34422809656423803" total="2.7080413278652915">
        <stand>2.725879265525992e-06 1.653711683645174e-05 2.094924986333759 3.979802686680847e-05 5.256360463096535e-24 0.0016213445423295641 0.0011442921500260446 0.20949249863337588</stand>
        <channel-parameters>0.09188934965130244 1.6593005584975102 0.1437700203582652 1.69171641461993e-05 9.483039894208381e-05 0.000847596672263326 0.0007504153250324115</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="3.045829895013683" sigma-channel="1.80584967348073" sigma-noise="0.3302689828720116" total="3.5562972870131144">
        <stand>1.9237293352569027e-06 3.246734788506486e-09 0.0004708018598465783 7.813552968172368e-09 1.0119124654716402e-20 2.15289118977313 2.15456238027161 4.708018598465782e-05</stand>
        <channel-parameters>0.1149206027812954 0.0003219234589443817 3.483601204097363e-05 0.12716257160249814 0.13400723862221248 1.7926957056719932 0.00020165333010977287</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="2.105520554857386" sigma-channel="1.6881811337603714" sigma-noise="0.3000860077708409" total="2.7153681075263534">
        <stand>1.4267870483771199e-06 1.653826686499576e-05 2.0950706086991677 3.980079451169756e-05 6.5178869742397045e-24 0.0007279453460045953 0.0014870014867762466 0.20950706086991674</stand>
        <channel-parameters>0.11100346089721526 1.6754581425191946 0.17456355627647746 9.164366563891278e-05 3.172397048400067e-05 0.0011063875343677507 0.0003406481834869622</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="3.045090675561201" sigma-channel="1.7219319962759254" sigma-noise="0.2990159518136188" total="3.51098811755716">
        <stand>2.545433342817746e-06 4.965617034947742e-09 0.0006885816276303671 1.1950194348955973e-08 9.903824130147969e-21 2.1538421445340923 2.152566087237734 6.885816276303672e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004791932712633248 4.193482828808684e-05 0.10650727410921464 0.10061417322527642 1.7133322277316867 0.00043040164827349284</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="2.105374420828367" sigma-channel="1.6678659999328094" sigma-noise="0.34422809656423803" total="2.707927515291813">
        <stand>2.725879265525992e-06 1.6537116836451735e-05 2.0949248982314566 3.979802686680847e-05 5.571742090882327e-24 0.0016495339157060558 0.0011386523057794664 0.20949248982314567</stand>
        <channel-parameters>0.09188934965130244 1.6591148902017283 0.1437700203582652 1.69171641461993e-05 9.483039894208381e-05 0.0008434191436353664 0.0007634623592885516</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="3.0454511031316613" sigma-channel="1.8056263300309734" sigma-noise="0.3302689828720116" total="3.5558594553657894">
        <stand>1.9237293352569027e-06 3.2467347885059526e-09 0.00035483118928750825 7.813552968173804e-09 9.79617386786375e-21 2.1526259187965473 2.154291983024411 3.5483118928750846e-05</stand>
        <channel-parameters>0.1149206027812954 0.00032520792231259695 3.483601204097363e-05 0.12716257160249814 0.13400723862221248 1.7924707226367769 0.00020162848316160223</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="2.1055206263307373" sigma-channel="1.687977483410562" sigma-noise="0.3000860077708409" total="2.715241555454151">
        <stand>1.4267870483771199e-06 1.653826686499576e-05 2.0950706480299317 3.980079451169756e-05 7.46403185759708e-24 0.0007322452442873324 0.0015295170824510432 0.20950706480299322</stand>
        <channel-parameters>0.11100346089721526 1.6752529239125513 0.17456355627647746 9.164366563891278e-05 3.172397048400067e-05 0.0011380208080995695 0.0003426603572679095</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="6.090738764766044" sigma-channel="3.431290595314347" sigma-noise="0.2990159518136188" total="6.997161166469977">
        <stand>2.545433342817748e-06 4.965617034947985e-09 0.0012031490116289464 1.1950194348956405e-08 6.889616786189891e-21 4.308072633286106 4.305532188348545 0.00012031490116289462</stand>
        <channel-parameters>0.08986127804837771 0.0009587969879271701 4.193482828808684e-05 0.10650727410921465 0.10061417322527653 3.4269828459947242 0.0008608808992589186</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="4.210748945441691" sigma-channel="3.32289269201653" sigma-noise="0.34422809656423803" total="5.374989814563318">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 4.1898499285861615 3.979802686680847e-05 3.784579533429505e-24 0.003256783771347374 0.0022857643779288003 0.41898499285861596</stand>
        <channel-parameters>0.09188934965130242 3.3185082828471293 0.14377002035826522 1.6917164146199306e-05 9.483039894208381e-05 0.0016931045802126724 0.0015073541671928926</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="6.091470393243382" sigma-channel="3.591874234717965" sigma-noise="0.3302689828720116" total="7.079311383943975">
        <stand>1.9237293352569044e-06 3.2467347885062674e-09 0.0008835786237249277 7.813552968173588e-09 7.535518359895193e-21 4.305649744057968 4.308989561919621 8.835786237249279e-05</stand>
        <channel-parameters>0.11492060278129534 0.000645489149572871 3.483601204097365e-05 0.12716257160249808 0.13400723862221248 3.5852789198263793 0.0004032942367454605</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="4.211041144639965" sigma-channel="3.35719405673351" sigma-noise="0.3000860077708409" total="5.393854935802159">
        <stand>1.4267870483771193e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 5.8871237186681195e-24 0.0014580406411505594 0.002995260771389891 0.4190141237077201</stand>
        <channel-parameters>0.11100346089721534 3.350813675735067 0.17456355627647732 9.164366563891283e-05 3.172397048400067e-05 0.002228591705601411 0.0006823024538643981</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="6.090367155097601" sigma-channel="3.431078601365429" sigma-noise="0.2990159518136188" total="6.996733737400502">
        <stand>2.545433342817748e-06 4.965617034947912e-09 0.0013191054632593622 1.1950194348955831e-08 9.257922556442665e-21 4.307813737140823 4.305265512433161 0.0001319105463259362</stand>
        <channel-parameters>0.08986127804837771 0.0009585233576601567 4.193482828808684e-05 0.10650727410921465 0.10061417322527653 3.4267705856404906 0.0008608291641176301</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="4.210748875800263" sigma-channel="3.3227072725338664" sigma-noise="0.34422809656423803" total="5.374875133104663">
        <stand>2.725879265525993e-06 1.653711683645174e-05 4.189849840544271 3.979802686680847e-05 7.043523020549357e-24 0.0032849731447238653 0.0022801245336822227 0.4189849840544271</stand>
        <channel-parameters>0.09188934965130242 3.3183226145513482 0.14377002035826522 1.6917164146199306e-05 9.483039894208381e-05 0.0016889270515847133 0.0015204012014490332</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="6.091091601372195" sigma-channel="3.5916496654061456" sigma-noise="0.3302689828720116" total="7.078871507264861">
        <stand>1.9237293352569044e-06 3.2467347885064374e-09 0.000767687474543245 7.81355296817201e-09 8.396720458168929e-21 4.305384473081386 4.308719164672421 7.676874745432452e-05</stand>
        <channel-parameters>0.11492060278129534 0.0006487736129410863 3.483601204097365e-05 0.12716257160249808 0.13400723862221248 3.585053936791161 0.0004032693897972898</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="4.211041216086214" sigma-channel="3.356989249729586" sigma-noise="0.3000860077708409" total="5.393727519854586">
        <stand>1.4267870483771193e-06 1.6538266864995756e-05 4.190141276380998 3.980079451169756e-05 5.466614881620397e-24 0.0014623405394332965 0.0030377763670646884 0.41901412763809975</stand>
        <channel-parameters>0.11100346089721534 3.350608457128424 0.17456355627647732 9.164366563891283e-05 3.172397048400067e-05 0.002260224979333229 0.0006843146276453453</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="0.2539588757970801" sigma-channel="0.2235181858002507" sigma-noise="0.2990159518136188" total="0.4515152593418704">
        <stand>2.545433342817747e-06 4.9656170349472434e-09 0.0001105781436727129 1.1950194348965087e-08 3.399954117143188e-21 0.1796270807898688 0.17952495672397803 1.1057814367271291e-05</stand>
        <channel-parameters>0.08986127804837767 5.890082778211774e-05 4.193482828808685e-05 0.10650727410921469 0.1006141732252765 0.14289266000285059 3.5894827224343155e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="0.1754478234681529" sigma-channel="0.2196648252529797" sigma-noise="0.34422809656423803" total="0.44444072346869007">
        <stand>2.7258792655259923e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680847e-05 1.14763870110941e-24 0.00012219191572987383 9.7942607781821e-05 0.017457703446240282</stand>
        <channel-parameters>0.09188934965130244 0.1383443037485046 0.14377002035826517 1.69171641461993e-05 9.483039894205836e-05 7.254775664306894e-05 5.655471971862221e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="0.25399276164647666" sigma-channel="0.26397649452925354" sigma-noise="0.3302689828720116" total="0.4932276489412065">
        <stand>1.9237293352569035e-06 3.2467347885102693e-09 2.3597117354920003e-05 7.813552968170837e-09 5.93870613601264e-21 0.17952918167869447 0.17967079709426687 2.3597117354919995e-06</stand>
        <channel-parameters>0.11492060278129536 1.3788577445154638e-05 3.4836012041004366e-05 0.12716257160249805 0.1340072386222124 0.1494944260304741 1.6815832360392617e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="0.17546005956533933" sigma-channel="0.2496158710021586" sigma-noise="0.3000860077708409" total="0.4279555206077845">
        <stand>1.4267870483771195e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169756e-05 2.5843772276891296e-24 5.86913254541596e-05 0.00010443047588037433 0.01745892387002245</stand>
        <channel-parameters>0.11100346089721531 0.1396920303684628 0.1745635562764774 9.164366563891283e-05 3.172397048397024e-05 7.770037740353917e-05 2.746510230766056e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="0.25358721761556435" sigma-channel="0.22338254298868393" sigma-noise="0.2990159518136188" total="0.45123915708756834">
        <stand>2.545433342817747e-06 4.965617034946726e-09 5.484207219033387e-06 1.1950194348965087e-08 5.786201597776666e-21 0.17936818464458656 0.17925828080859307 5.48420721903336e-07</stand>
        <channel-parameters>0.08986127804837767 2.0987519950687537e-05 4.193482828808685e-05 0.10650727410921469 0.1006141732252765 0.14268039964861667 3.584309208305437e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="0.17544793086945842" sigma-channel="0.219567879793674" sigma-noise="0.34422809656423803" total="0.4443928585696466">
        <stand>2.7258792655259923e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680847e-05 1.14763870110941e-24 0.00015038128910636563 9.230276353524279e-05 0.017457712258469853</stand>
        <channel-parameters>0.09188934965130244 0.138190316976432 0.14377002035826517 1.69171641461993e-05 9.483039894205836e-05 6.837022801510941e-05 6.96017539747626e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="0.2536140015305091" sigma-channel="0.26384915061843345" sigma-noise="0.3302689828720116" total="0.49296453939578555">
        <stand>1.9237293352569035e-06 3.2467347885102693e-09 9.239987144948769e-05 7.813552968170837e-09 1.345628278552713e-21 0.17926391070211187 0.17940039984706818 9.239987144948768e-06</stand>
        <channel-parameters>0.11492060278129536 4.0139037659641135e-05 3.4836012041004366e-05 0.12716257160249805 0.1340072386222124 0.14926944299525677 1.6790985412221965e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="0.1754600519758876" sigma-channel="0.24952741875227402" sigma-noise="0.3000860077708409" total="0.4279039315178058">
        <stand>1.4267870483771195e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 4.827091025276984e-24 6.299122373689656e-05 0.000146946071555171 0.017458919936053377</stand>
        <channel-parameters>0.11100346089721531 0.13953389183418263 0.1745635562764774 9.164366563891283e-05 3.172397048397024e-05 0.00010933365113535792 2.9477276088607867e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="1.015277990717139" sigma-channel="0.596549450940463" sigma-noise="0.2990159518136188" total="1.2149367001169251">
        <stand>2.5454333428177475e-06 4.965617034946473e-09 0.0002682176673039873 1.1950194348965208e-08 1.7941710380702838e-22 0.7181199789415521 0.7176998130228347 2.682176673039872e-05</stand>
        <channel-parameters>0.0898612780483777 0.00017873334938132567 4.193482828808685e-05 0.10650727410921469 0.1006141732252765 0.5712522494800515 0.00014350170618543942</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="0.7017914328386965" sigma-channel="0.5788647326889002" sigma-noise="0.34422809656423803" total="0.9726708469060954">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680847e-05 6.833268602025496e-24 0.0005310517229842329 0.0003833106647574166 0.06983082700341033</stand>
        <channel-parameters>0.09188934965130244 0.5531462348359095 0.1437700203582652 1.69171641461993e-05 9.483039894205836e-05 0.00028392473363033645 0.00024578943025869944</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="1.0154028812457097" sigma-channel="0.636010112545305" sigma-noise="0.3302689828720116" total="1.2428312337358172">
        <stand>1.9237293352569035e-06 3.246734788510819e-09 7.960839405841973e-05 7.813552968171722e-09 7.894352567509249e-22 0.7177188202499041 0.7182775925062694 7.960839405841974e-06</stand>
        <channel-parameters>0.11492060278129536 9.468000010234831e-05 3.4836012041004366e-05 0.12716257160249805 0.13400723862221242 0.5976402295690704 6.72260590193145e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="0.7018402021256712" sigma-channel="0.5956098853523646" sigma-noise="0.3000860077708409" total="0.9681851150007942">
        <stand>1.4267870483771193e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.609367517992954e-24 0.00024121514924074384 0.00048149529703369226 0.0698356895790894</stand>
        <channel-parameters>0.11100346089721531 0.5585309136724309 0.1745635562764774 9.164366563891281e-05 3.172397048397024e-05 0.00035825142021188473 0.00011287866990206318</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="1.0149063325269727" sigma-channel="0.5963461846377414" sigma-noise="0.2990159518136188" total="1.2145263172012146">
        <stand>2.5454333428177475e-06 4.96561703494699e-09 0.00015215807851073072 1.1950194348968269e-08 4.7724949612669555e-21 0.7178610827962697 0.7174331371074496 1.5215807851073073e-05</stand>
        <channel-parameters>0.0898612780483777 0.00014082004154989547 4.193482828808685e-05 0.10650727410921469 0.1006141732252765 0.5710399891258175 0.0001434499710441507</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="0.7017915402378977" sigma-channel="0.5787175928599896" sigma-noise="0.34422809656423803" total="0.9725833643957621">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680846e-05 4.59055480443764e-24 0.0005592410963607249 0.0003776708205108385 0.06983083581543019</stand>
        <channel-parameters>0.09188934965130244 0.5529922480638371 0.1437700203582652 1.69171641461993e-05 9.483039894205836e-05 0.00027974720500237695 0.0002588364645148398</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="1.0150241211199733" sigma-channel="0.6357987116472906" sigma-noise="0.3302689828720116" total="1.2424136063465507">
        <stand>1.9237293352569035e-06 3.246734788510819e-09 0.00019560262231985094 7.813552968171722e-09 9.97559097167078e-21 0.7174535492733214 0.7180071952590708 1.956026223198509e-05</stand>
        <channel-parameters>0.11492060278129536 0.00012103046031683478 3.4836012041004366e-05 0.12716257160249805 0.13400723862221242 0.597415246533853 6.720121207114384e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="0.7018401945371601" sigma-channel="0.5954616143308338" sigma-noise="0.3000860077708409" total="0.9680939029191757">
        <stand>1.4267870483771193e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169757e-05 4.7307244167868816e-24 0.0002455150475234809 0.0005240108927084889 0.06983568564521395</stand>
        <channel-parameters>0.11100346089721531 0.5583727751381508 0.1745635562764774 9.164366563891281e-05 3.172397048397024e-05 0.0003898846939437036 0.00011489084368301049</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="3.0454623094784865" sigma-channel="1.7221432021096357" sigma-noise="0.2990159518136188" total="3.511414020941631">
        <stand>2.545433342817746e-06 4.965617034946639e-09 0.0006885816276303671 1.1950194348968606e-08 9.903824130147969e-21 2.1541010406793735 2.152832763153119 6.88581627630367e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004982867403125467 4.1934828288086836e-05 0.10650727410921469 0.10061417322527642 1.7135444880859205 0.00043045338341502967</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="2.1053744019888287" sigma-channel="1.66803493268772" sigma-noise="0.34422809656423803" total="2.7080315529329755">
        <stand>2.725879265525992e-06 1.653711683645174e-05 2.0949248982314566 3.979802686680846e-05 5.046106044572674e-24 0.0016213445423291907 0.0011442921500256717 0.20949248982314567</stand>
        <channel-parameters>0.09188934965130244 1.6592847177356564 0.1437700203582652 1.69171641461993e-05 9.48303989420583e-05 0.0008475966722630499 0.0007504153250322387</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="3.0458298791384184" sigma-channel="1.8058496714616044" sigma-noise="0.3302689828720116" total="3.5562972723912787">
        <stand>1.9237293352569027e-06 3.2467347885108276e-09 0.00035483118928787097 7.81355296816957e-09 9.79617386786375e-21 2.1528911897731295 2.15456238027161 3.548311892878711e-05</stand>
        <channel-parameters>0.1149206027812954 0.00031039046052153146 3.483601204100436e-05 0.12716257160249814 0.13400723862221245 1.7926957056719932 0.00020165333010977287</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="2.105520594384302" sigma-channel="1.688157771136334" sigma-noise="0.3000860077708409" total="2.715353613377871">
        <stand>1.42678704837712e-06 1.6538266864995756e-05 2.0950706480299317 3.980079451169756e-05 6.307632555715842e-24 0.0007279453460049687 0.0014870014867758735 0.20950706480299322</stand>
        <channel-parameters>0.11100346089721526 1.6754346024830131 0.17456355627647746 9.164366563891278e-05 3.172397048397024e-05 0.001106387534367473 0.00034064818348713703</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="3.045090651292704" sigma-channel="1.7219319911414328" sigma-noise="0.2990159518136188" total="3.5109880939908535">
        <stand>2.545433342817746e-06 4.965617034946542e-09 0.0005725456098137872 1.1950194348966953e-08 7.535518359895193e-21 2.1538421445340914 2.152566087237734 5.725456098137869e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004603734324811165 4.1934828288086836e-05 0.10650727410921469 0.10061417322527642 1.7133322277316867 0.0004304016482737408</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="2.1053745093700447" sigma-channel="1.6678817575807139" sigma-noise="0.34422809656423803" total="2.7079372896062286">
        <stand>2.725879265525992e-06 1.6537116836451735e-05 2.094924986333759 3.979802686680846e-05 7.35890464833515e-24 0.0016495339157056824 0.0011386523057790934 0.20949249863337588</stand>
        <channel-parameters>0.09188934965130244 1.6591307309635832 0.1437700203582652 1.69171641461993e-05 9.48303989420583e-05 0.00084341914363509 0.0007634623592883792</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="3.0454511190089004" sigma-channel="1.805626332144992" sigma-noise="0.3302689828720116" total="3.5558594700374835">
        <stand>1.9237293352569027e-06 3.2467347885107544e-09 0.0004708018598469408 7.813552968170215e-09 1.0119124654716402e-20 2.1526259187965473 2.154291983024411 4.708018598469409e-05</stand>
        <channel-parameters>0.1149206027812954 0.00033674092073601784 3.483601204100436e-05 0.12716257160249814 0.13400723862221245 1.7924707226367769 0.00020162848316160212</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="2.105520586803822" sigma-channel="1.688000845996254" sigma-noise="0.3000860077708409" total="2.7152560486257316">
        <stand>1.42678704837712e-06 1.6538266864995762e-05 2.0950706086991677 3.980079451169756e-05 5.99225092793005e-24 0.0007322452442877054 0.00152951708245067 0.20950706086991674</stand>
        <channel-parameters>0.11100346089721526 1.675276463948732 0.17456355627647746 9.164366563891278e-05 3.172397048397024e-05 0.0011380208080992917 0.00034266035726808415</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="6.090738789015679" sigma-channel="3.4312906006247386" sigma-noise="0.2990159518136188" total="6.997161190182405">
        <stand>2.545433342817748e-06 4.965617034946457e-09 0.001319105463259362 1.1950194348968029e-08 9.257922556442665e-21 4.3080726332861055 4.305532188348545 0.00013191054632593615</stand>
        <channel-parameters>0.08986127804837771 0.0009776168267093784 4.1934828288086836e-05 0.10650727410921465 0.10061417322527653 3.4269828459947242 0.0008608808992594146</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="4.210748856960725" sigma-channel="3.3228768721559567" sigma-noise="0.34422809656423803" total="5.374979965206312">
        <stand>2.725879265525993e-06 1.6537116836451735e-05 4.189849840544271 3.979802686680847e-05 6.938395811287426e-24 0.0032567837713466277 0.0022857643779280543 0.4189849840544271</stand>
        <channel-parameters>0.09188934965130242 3.3184924420852755 0.14377002035826522 1.6917164146199306e-05 9.483039894205837e-05 0.0016931045802121198 0.0015073541671925474</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="6.09147037737851" sigma-channel="3.5918742326639066" sigma-noise="0.3302689828720116" total="7.079311369250693">
        <stand>1.923729335256904e-06 3.2467347885108516e-09 0.0007676874745439706 7.813552968170286e-09 8.396720458168929e-21 4.305649744057968 4.308989561919621 7.676874745439705e-05</stand>
        <channel-parameters>0.11492060278129534 0.0006339561511503061 3.483601204100436e-05 0.12716257160249808 0.13400723862221245 3.5852789198263793 0.00040329423674546026</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="4.211041184139778" sigma-channel="3.3571705614357175" sigma-noise="0.3000860077708409" total="5.393840342942289">
        <stand>1.4267870483771195e-06 1.653826686499576e-05 4.190141276380998 3.980079451169756e-05 6.5178869742397045e-24 0.001458040641151306 0.0029952607713891453 0.41901412763809975</stand>
        <channel-parameters>0.11100346089721534 3.350790135698886 0.17456355627647732 9.164366563891283e-05 3.172397048397024e-05 0.0022285917056008558 0.0006823024538647475</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="6.090367130846486" sigma-channel="3.4310785961594386" sigma-noise="0.2990159518136188" total="6.9967337137379815">
        <stand>2.545433342817748e-06 4.965617034946481e-09 0.0012031490116289464 1.1950194348967886e-08 6.889616786189891e-21 4.307813737140823 4.305265512433161 0.00012031490116289459</stand>
        <channel-parameters>0.08986127804837771 0.0009397035188779483 4.1934828288086836e-05 0.10650727410921465 0.10061417322527653 3.4267705856404906 0.0008608291641181261</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="4.210748964281229" sigma-channel="3.3227230923922866" sigma-noise="0.34422809656423803" total="5.374884982153259">
        <stand>2.725879265525993e-06 1.653711683645174e-05 4.1898499285861615 3.979802686680847e-05 4.7307244167868816e-24 0.003284973144723119 0.002280124533681476 0.41898499285861596</stand>
        <channel-parameters>0.09188934965130242 3.3183384553132025 0.14377002035826522 1.6917164146199306e-05 9.483039894205837e-05 0.0016889270515841603 0.0015204012014486878</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="6.091091617238053" sigma-channel="3.5916496675079124" sigma-noise="0.3302689828720116" total="7.078871521983197">
        <stand>1.923729335256904e-06 3.2467347885107304e-09 0.0008835786237256534 7.813552968168708e-09 7.535518359895193e-21 4.305384473081386 4.308719164672421 8.835786237256533e-05</stand>
        <channel-parameters>0.11492060278129534 0.0006603066113647925 3.483601204100436e-05 0.12716257160249808 0.13400723862221245 3.585053936791161 0.0004032693897972897</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="4.2110411765864" sigma-channel="3.35701274502239" sigma-noise="0.3000860077708409" total="5.393742112226796">
        <stand>1.4267870483771195e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 6.307632555715842e-24 0.0014623405394340425 0.003037776367063942 0.4190141237077201</stand>
        <channel-parameters>0.11100346089721534 3.350631997164605 0.17456355627647732 9.164366563891283e-05 3.172397048397024e-05 0.002260224979332674 0.0006843146276456949</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="0.2539588518379645" sigma-channel="0.20928110782697865" sigma-noise="0.2990159518136188" total="0.44463942690583463">
        <stand>3.9259272318412704e-07 4.8823001401258855e-09 3.050329767605219e-05 1.1749684910019508e-08 6.421450280943426e-21 0.25395884120300644 6.679650729303285e-05 3.050329767606217e-06</stand>
        <channel-parameters>0.08986127804837767 2.8422992795077813e-05 4.123121388261523e-05 0.10644326800857877 0.10067467450776352 5.316659466280458e-05 0.11940673379103484</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="0.17965324375493383" sigma-channel="0.23392172851976298" sigma-noise="0.34422809656423803" total="0.45330745143840484">
        <stand>1.1327315925264524e-06 1.0657178508693195e-08 0.00011231593975381787 2.5647437870092475e-08 4.3598356225107904e-21 1.714685008914902e-05 0.17965320747304325 1.1231593975381785e-05</stand>
        <channel-parameters>0.09188934965130244 7.6843207109872e-05 9.265114265741769e-05 2.0288182932213808e-08 0.14715164693267663 0.1330721886120765 0.08314982518450692</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="0.17537274064913477" sigma-channel="0.25206292295795996" sigma-noise="0.3302689828720116" total="0.4509644291296291">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 0.17450236351810336 3.978098699617897e-05 2.1163421314542424e-23 0.00010013722067180866 2.556428606549944e-05 0.01745023635181033</stand>
        <channel-parameters>0.11492060278129536 0.13737696936122043 0.17735989602250993 7.422067935625503e-05 2.5614589696374606e-05 2.127067021490179e-05 3.37823491709557e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="0.17967229871257953" sigma-channel="0.26101013766559567" sigma-noise="0.3000860077708409" total="0.43641727618039683">
        <stand>1.8972923762574162e-06 2.9864231083505097e-09 3.1390256336894246e-05 7.187090003489863e-09 1.6685790654053643e-21 0.00011534453188301373 0.17967225890910352 3.1390256336894243e-06</stand>
        <channel-parameters>0.11100346089721531 6.012173717402548e-06 3.152208406089588e-05 1.873645874521168e-08 0.17568156022533984 0.13368322042480865 0.08407918040102158</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="0.2535872444909363" sigma-channel="0.20918145711764463" sigma-noise="0.2990159518136188" total="0.4443803686138388">
        <stand>3.9259272318412704e-07 4.8823001401258855e-09 0.00013358518218323345 1.1749684910017978e-08 7.357783291436355e-21 0.25358720563490644 4.102658133977991e-05 1.3358518218322344e-05</stand>
        <channel-parameters>0.08986127804837767 5.012492755101063e-05 4.123121388261523e-05 0.10644326800857877 0.10067467450776352 3.26550550154315e-05 0.11923199251421121</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="0.1794327231474699" sigma-channel="0.2337925758721748" sigma-noise="0.34422809656423803" total="0.4531534542881711">
        <stand>1.1327315925264524e-06 1.0657178508692677e-08 0.00011233476039137728 2.5647437870095535e-08 8.952913479970716e-21 4.106771927265724e-05 0.17943268292868442 1.123347603913773e-05</stand>
        <channel-parameters>0.09188934965130244 0.00010136674605459558 9.265114265741769e-05 2.0288182932213808e-08 0.14715164693267663 0.1329088423285713 0.08304775451531068</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="0.175372678616894" sigma-channel="0.2519576026633659" sigma-noise="0.3302689828720116" total="0.45090554553303963">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 0.1745022999417293 3.978098699617897e-05 2.593356843480253e-23 9.651239995696044e-05 4.493510412203275e-05 0.01745022999417293</stand>
        <channel-parameters>0.11492060278129536 0.13718362604994008 0.17735989602250993 7.422067935625503e-05 2.5614589696374606e-05 3.738808814778296e-05 3.2561378683295207e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="0.17943866731140662" sigma-channel="0.2608859316303514" sigma-noise="0.3000860077708409" total="0.4362468529502204">
        <stand>1.8972923762574162e-06 2.9864231083510276e-09 3.130497278519953e-05 7.18709000348374e-09 3.965117994135328e-21 0.00014844808512498364 0.17943860313839544 3.1304972785199554e-06</stand>
        <channel-parameters>0.11100346089721531 4.440947888523185e-05 3.152208406089588e-05 1.873645874521168e-08 0.17568156022533984 0.13350937135045102 0.08396984687392547</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="1.0152779448432665" sigma-channel="0.5073636164866208" sigma-noise="0.2990159518136188" total="1.1737195934543114">
        <stand>3.9259272318412704e-07 4.882300140125529e-09 0.00012412148160652765 1.1749684910017495e-08 1.872666020985859e-21 1.0152779114598756 0.00022853114024225203 1.2412148160648773e-05</stand>
        <channel-parameters>0.0898612780483777 0.00014624487331417832 4.1231213882615224e-05 0.10644326800857877 0.10067467450776352 0.00018189906918015874 0.477364823248904</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="0.718282192596912" sigma-channel="0.6509135082128374" sigma-noise="0.34422809656423803" total="1.0286450728215293">
        <stand>1.132731592526452e-06 1.0657178508693342e-08 0.0004492919901955612 2.5647437870089745e-08 3.660108917663379e-21 0.00010446870413185839 0.7182820430756347 4.492919901955612e-05</stand>
        <channel-parameters>0.09188934965130244 0.00034415813685657344 9.265114265741769e-05 2.028818293221381e-08 0.14715164693267663 0.5320437350230482 0.33244619473423326</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="0.7014908486268311" sigma-channel="0.5884756358560965" sigma-noise="0.3302689828720116" total="0.9733810074943634">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 0.6980093587070959 3.9780986996178975e-05 7.119740247264256e-23 0.00039511165161496594 0.0001313133713467977 0.06980093587070958</stand>
        <channel-parameters>0.11492060278129536 0.5492178624779612 0.17735989602250993 7.422067935625503e-05 2.5614589696374606e-05 0.0001092588077589289 0.0001332979409523385</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="0.7183387448208681" sigma-channel="0.6647141287531068" sigma-noise="0.3000860077708409" total="1.0236733059597984">
        <stand>1.8972923762574162e-06 2.986423108350271e-09 0.00012543309900522892 7.1870900034850036e-09 6.674316261621457e-21 0.0005110334573950098 0.7183385519803521 1.2543309900522888e-05</stand>
        <channel-parameters>0.11100346089721531 8.164465262135414e-05 3.152208406089588e-05 1.8736458745211676e-08 0.1756815602253398 0.5344721080876983 0.3361527213134423</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="1.014906337476585" sigma-channel="0.5071992103391691" sigma-noise="0.2990159518136188" total="1.1733270866462673">
        <stand>3.9259272318412704e-07 4.882300140126047e-09 0.0002882060564221973 1.1749684910019025e-08 1.1906567551393922e-20 1.0149062758917757 0.000202761214288999 2.8820605642215736e-05</stand>
        <channel-parameters>0.0898612780483777 0.0001679468080701741 4.1231213882615224e-05 0.10644326800857877 0.10067467450776352 0.00016138752953278563 0.4771900819720802</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="0.7180616719889835" sigma-channel="0.6507278763131601" sigma-noise="0.34422809656423803" total="1.028373626779143">
        <stand>1.132731592526452e-06 1.0657178508692824e-08 0.0004493108103852195 2.5647437870092805e-08 1.0549725703853269e-20 0.00012838957331536666 0.7180615185312759 4.4931081038521956e-05</stand>
        <channel-parameters>0.09188934965130244 0.0003686816758012969 9.265114265741769e-05 2.028818293221381e-08 0.14715164693267663 0.531880388739543 0.3323441240650371</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="0.701490786596109" sigma-channel="0.5882951976986361" sigma-noise="0.3302689828720116" total="0.9732718861458077">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 0.6980092951322349 3.978098699617897e-05 6.785085297780444e-23 0.00039148683090010845 0.00015068418940333101 0.06980092951322348</stand>
        <channel-parameters>0.11492060278129536 0.5490245191666807 0.17735989602250993 7.422067935625503e-05 2.5614589696374606e-05 0.00012537622569181006 0.0001320769704646649</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="0.7181051134187428" sigma-channel="0.6645190609739454" sigma-noise="0.3000860077708409" total="1.0233826988842838">
        <stand>1.8972923762574162e-06 2.986423108350788e-09 0.00012534781748314643 7.187090003488064e-09 8.97085519035142e-21 0.0005441370106369797 0.7181048962096438 1.2534781748314644e-05</stand>
        <channel-parameters>0.11100346089721531 0.00012004195778918345 3.152208406089588e-05 1.8736458745211676e-08 0.1756815602253398 0.5342982590133404 0.3360433877863462</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="3.045462218011922" sigma-channel="1.4421980470750801" sigma-noise="0.2990159518136188" total="3.382925637338822">
        <stand>3.9259272318412704e-07 4.88230014012673e-09 0.0005364656819107535 1.174968491001644e-08 3.848496876660759e-21 3.0454620988115275 0.000659823494773503 5.364656819108001e-05</stand>
        <channel-parameters>0.08986127804837768 0.00046043655469860535 4.123121388261524e-05 0.10644326800857878 0.10067467450776355 0.000525185667893103 1.4319197284698877</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="2.1546260569140485" sigma-channel="1.889892180999889" sigma-noise="0.34422809656423803" total="2.8866241326853994">
        <stand>1.132731592526452e-06 1.0657178508693056e-08 0.0013478947926874735 2.56474378700916e-08 1.3133331998674478e-20 0.00033732698157908336 2.154625604682546 0.00013478947926874737</stand>
        <channel-parameters>0.09188934965130244 0.0010569979495144437 9.265114265741764e-05 2.028818293221381e-08 0.14715164693267663 1.5959678587856398 0.997236513533504</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="2.104472480124067" sigma-channel="1.660960209334671" sigma-noise="0.3302689828720116" total="2.701235057828165">
        <stand>1.971205085772368e-06 1.6530036326344513e-05 2.09402801253997 3.978098699617897e-05 8.042231508537699e-23 0.0011817101341301604 0.0004133109320969264 0.20940280125399705</stand>
        <channel-parameters>0.1149206027812954 1.6474602441226034 0.17735989602250993 7.422067935625501e-05 2.5614589696374595e-05 0.00034389384120966785 0.0003986728523693749</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="2.1547826025399424" sigma-channel="1.9053450234143035" sigma-noise="0.3000860077708409" total="2.891968072873264">
        <stand>1.8972923762574158e-06 2.9864231083506677e-09 0.0003762140068335325 7.187090003490109e-09 1.3133331998674478e-20 0.0015662039254269993 2.1547820001703473 3.762140068335323e-05</stand>
        <channel-parameters>0.11100346089721526 0.0002833312630318917 3.152208406089588e-05 1.8736458745211673e-08 0.1756815602253398 1.6032424751887364 1.0083488304132306</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="3.045090610637287" sigma-channel="1.4420245510704934" sigma-noise="0.2990159518136188" total="3.3825171355545898">
        <stand>3.9259272318412704e-07 4.882300140126669e-09 0.0007005169321754216 1.174968491001558e-08 1.3523564199454765e-21 3.0450904632434272 0.0006340535688202502 7.005169321754683e-05</stand>
        <channel-parameters>0.08986127804837768 0.0004821384894545161 4.123121388261524e-05 0.10644326800857878 0.10067467450776355 0.0005046741282457301 1.4317449871930643</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="2.1544055363060894" sigma-channel="1.8897003935322105" sigma-noise="0.34422809656423803" total="2.8863339679680795">
        <stand>1.132731592526452e-06 1.0657178508693337e-08 0.0013479136090548689 2.5647437870091184e-08 1.3779233572379782e-20 0.0003612478507625916 2.154405080138187 0.00013479136090548686</stand>
        <channel-parameters>0.09188934965130244 0.0010815214884591672 9.265114265741764e-05 2.028818293221381e-08 0.14715164693267663 1.5958045125021345 0.9971344428643077</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="2.1044724181063206" sigma-channel="1.6607684407858292" sigma-noise="0.3302689828720116" total="2.7011170973372796">
        <stand>1.971205085772368e-06 1.653003632634451e-05 2.0940279489780207 3.978098699617897e-05 7.11448388680116e-23 0.0011780853134151703 0.0004326817501534597 0.20940279489780206</stand>
        <channel-parameters>0.1149206027812954 1.647266900811323 0.17735989602250993 7.422067935625501e-05 2.5614589696374595e-05 0.00036001125914254903 0.00039745188188169554</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="2.1545489711377632" sigma-channel="1.9051408836489572" sigma-noise="0.3000860077708409" total="2.891659500639964">
        <stand>1.8972923762574158e-06 2.986423108350743e-09 0.00037612874263159374 7.187090003489361e-09 1.3563933047811348e-20 0.0015993074786689696 2.1545483443996387 3.761287426315937e-05</stand>
        <channel-parameters>0.11100346089721526 0.00032172856819972107 3.152208406089588e-05 1.8736458745211673e-08 0.1756815602253398 1.6030686261143785 1.0082394968861343</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="6.0907386306315185" sigma-channel="2.8689054658753843" sigma-noise="0.2990159518136188" total="6.739222965463879">
        <stand>3.9259272318412704e-07 4.882300140126415e-09 0.0011550132341291086 1.1749684910015795e-08 9.823086433434804e-22 6.090738379839003 0.0013067620265703795 0.00011550132341292023</stand>
        <channel-parameters>0.08986127804837771 0.0009317240767752873 4.123121388261524e-05 0.10644326800857878 0.10067467450776355 0.0010401155659625193 2.8637520863013646</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="4.309141853473726" sigma-channel="3.767725190533041" sigma-noise="0.34422809656423803" total="5.734365667377731">
        <stand>1.1327315925264524e-06 1.0657178508693122e-08 0.0026957990000098598 2.5647437870092428e-08 1.2487430424969176e-20 0.0006866143977499208 4.309140947092911 0.00026957990000098594</stand>
        <channel-parameters>0.09188934965130242 0.0021262576685012495 9.26511426574177e-05 2.028818293221381e-08 0.14715164693267663 3.191854044429526 1.9944219917324089</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="4.208944928520007" sigma-channel="3.301594824502333" sigma-noise="0.3302689828720116" total="5.3595544028904305">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 4.188055993277174 3.9780986996178975e-05 3.7025803102051995e-22 0.0023616078579025623 0.0008363072732221196 0.4188055993277174</stand>
        <channel-parameters>0.11492060278129534 3.294823816589566 0.17735989602250993 7.422067935625503e-05 2.5614589696374595e-05 0.0006958463913857764 0.000796735219494793</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="4.309448389281187" sigma-channel="3.793550235436048" sigma-noise="0.3000860077708409" total="5.7491234480323135">
        <stand>1.8972923762574158e-06 2.986423108350235e-09 0.0007523853523331579 7.1870900034891486e-09 1.4640435670653516e-20 0.003148959627474983 4.30944717245534 7.523853523331577e-05</stand>
        <channel-parameters>0.11100346089721534 0.000585861178647698 3.152208406089588e-05 1.873645874521168e-08 0.17568156022533984 3.206398025840294 2.016642994062913</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="6.090367023233707" sigma-channel="2.868731038270305" sigma-noise="0.2990159518136188" total="6.738812861852377">
        <stand>3.9259272318412704e-07 4.882300140126366e-09 0.0013189519940432408 1.1749684910015653e-08 2.8258193849606973e-22 6.090366744270905 0.0012809921006171265 0.00013189519940433341</stand>
        <channel-parameters>0.08986127804837771 0.0009534260115309389 4.123121388261524e-05 0.10644326800857878 0.10067467450776355 0.0010196040263151466 2.863577345024541</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="4.308921332865759" sigma-channel="3.7675327940709153" sigma-noise="0.34422809656423803" total="5.734073542403312">
        <stand>1.1327315925264524e-06 1.0657178508693148e-08 0.002695817803474825 2.564743787009341e-08 1.420983462151665e-20 0.0007105352669334291 4.308920422548554 0.00026958178034748256</stand>
        <channel-parameters>0.09188934965130242 0.0021507812074459728 9.26511426574177e-05 2.028818293221381e-08 0.14715164693267663 3.191690698146022 1.9943199210632134</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="4.208944866546063" sigma-channel="3.3014018808704337" sigma-noise="0.3302689828720116" total="5.359435499162818">
        <stand>1.9712050857723695e-06 1.653003632634451e-05 4.188055929758809 3.9780986996178975e-05 3.0818041395134986e-22 0.002357983037188142 0.0008556780912786528 0.41880559297588094</stand>
        <channel-parameters>0.11492060278129534 3.2946304732782856 0.17735989602250993 7.422067935625503e-05 2.5614589696374595e-05 0.0007119638093186575 0.0007955142490073479</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="4.3092147578790145" sigma-channel="3.793345178780736" sigma-noise="0.3000860077708409" total="5.748813015480777">
        <stand>1.8972923762574158e-06 2.9864231083503865e-09 0.0007523001465970944 7.187090003491086e-09 1.2056829375832309e-20 0.0031820631807169537 4.309213516684633 7.523001465970945e-05</stand>
        <channel-parameters>0.11100346089721534 0.0006242584838155275 3.152208406089588e-05 1.873645874521168e-08 0.17568156022533984 3.2062241767659363 2.016533660535817</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="0.17535172404252486" sigma-channel="0.2127390004240256" sigma-noise="0.2990159518136188" total="0.40671445617915253">
        <stand>1.4740688693547855e-06 1.65280609507931e-05 0.17448145406496743 3.977623308108939e-05 5.707531402845654e-23 7.221261951372278e-05 6.679650729301732e-05 0.017448145406496737</stand>
        <channel-parameters>0.08986127804837767 0.13304216199189686 0.13958011522609204 5.558033925633155e-07 5.996683052725867e-05 5.31665946627922e-05 3.3939681745037005e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="0.17965327605530612" sigma-channel="0.23418756149972508" sigma-noise="0.34422809656423803" total="0.4534447000713868">
        <stand>1.6784058334322176e-06 1.895737257003791e-09 2.013888435040508e-05 4.562258526248211e-09 6.656374551240753e-21 0.0001556586143484329 0.17965320747304325 2.0138884350405068e-06</stand>
        <channel-parameters>0.09188934965130244 1.4169020955902077e-06 1.6481118609050573e-05 0.14757389781110208 9.359230393533324e-09 0.1330721886120765 0.08314985514745991</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="0.25399278661033264" sigma-channel="0.23383256451936302" sigma-noise="0.3302689828720116" total="0.4777735917012337">
        <stand>2.443933953840588e-07 6.403826679275467e-09 0.0001496571702360841 1.541137241471583e-08 4.3436066095809795e-21 0.2539927407924249 2.556428606548387e-05 1.4965717023608053e-05</stand>
        <channel-parameters>0.11492060278129536 5.992995795620755e-05 6.871019588579304e-05 0.12711265024412272 0.1340598527580916 2.127067021488884e-05 0.08568106294478167</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="0.1796722848659555" sigma-channel="0.2615175016994703" sigma-noise="0.3000860077708409" total="0.436720901382023">
        <stand>2.3315738526839853e-06 8.590315064892629e-09 9.052094256607836e-05 2.0673349116895997e-08 6.261656922865291e-21 3.2342463432132e-05 0.17967225890910352 9.052094256607838e-06</stand>
        <channel-parameters>0.11100346089721531 7.518753092954411e-05 9.067189201287204e-05 0.17643444312913273 2.1784259016922414e-09 0.13368322042480865 0.08407916117553073</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="0.17535176718395043" sigma-channel="0.21262904728992915" sigma-noise="0.2990159518136188" total="0.406656972699303">
        <stand>1.4740688693547855e-06 1.65280609507931e-05 0.17448150253582018 3.977623308108938e-05 2.590509648229409e-23 7.771374770944202e-05 4.1026581339764376e-05 0.017448150253582005</stand>
        <channel-parameters>0.08986127804837767 0.13286627824690295 0.13958011522609204 5.558033925633155e-07 5.996683052725867e-05 3.265505501541916e-05 3.653135943227452e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="0.17943276614800155" sigma-channel="0.2340585505962495" sigma-noise="0.34422809656423803" total="0.4532907512171177">
        <stand>1.6784058334322176e-06 1.895737257003791e-09 2.0244687458603127e-05 4.562258526248211e-09 8.952913479970716e-21 0.00017160353930875829 0.17943268292868442 2.0244687458603105e-06</stand>
        <channel-parameters>0.09188934965130244 3.0283725561825876e-05 1.6481118609050573e-05 0.14757389781110208 9.359230393533324e-09 0.1329088423285713 0.08304779139064297</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="0.2536139705556465" sigma-channel="0.2337857751347027" sigma-noise="0.3302689828720116" total="0.47754940662055817">
        <stand>2.443933953840588e-07 6.403826679274691e-09 1.4450920899584535e-05 1.541137241471583e-08 2.494712478789475e-22 0.253613966158923 4.4935104122017204e-05 1.4450920899588099e-06</stand>
        <channel-parameters>0.11492060278129536 4.643632166108077e-05 6.871019588579304e-05 0.12711265024412272 0.1340598527580916 3.738808814777004e-05 0.08555329019283542</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="0.1794386360192936" sigma-channel="0.26139353111880254" sigma-noise="0.3000860077708409" total="0.43655058614903053">
        <stand>2.3315738526839853e-06 8.590315064892629e-09 9.049129373857678e-05 2.0673349116899058e-08 3.965117994135328e-21 5.936504220583042e-05 0.17943860313839544 9.049129373857678e-06</stand>
        <channel-parameters>0.11100346089721531 6.984814092084938e-05 9.067189201287204e-05 0.17643444312913273 2.1784259016922414e-09 0.13350937135045102 0.0839698262399189</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="0.701406939164829" sigma-channel="0.5572077297408742" sigma-noise="0.2990159518136188" total="0.944384819779817">
        <stand>1.4740688693547855e-06 1.65280609507931e-05 0.6979258889667255 3.977623308108939e-05 9.913495833400065e-23 0.00029710217034848964 0.00022853114024218993 0.06979258889667253</stand>
        <channel-parameters>0.0898612780483777 0.5319048223500965 0.1395801152260921 5.558033925633156e-07 5.996683052725867e-05 0.0001818990691801093 0.0001396462435110048</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="0.7182823386503041" sigma-channel="0.6510090671542774" sigma-noise="0.34422809656423803" total="1.0287056459445876">
        <stand>1.6784058334322176e-06 1.8957372570038105e-09 8.071424332288974e-05 4.5622585262452235e-09 3.660108917663379e-21 0.0006465518448342197 0.7182820430756347 8.07142433228897e-06</stand>
        <channel-parameters>0.09188934965130244 4.896784358171434e-05 1.6481118609050577e-05 0.14757389781110208 9.359230393533324e-09 0.5320437350230482 0.3324463249546143</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="1.0154028714954288" sigma-channel="0.40578942417879166" sigma-noise="0.3302689828720116" total="1.1422721432582652">
        <stand>2.443933953840588e-07 6.403826679274721e-09 0.000352464591485667 1.5411372414720302e-08 3.595192865944137e-21 1.015402801219447 0.0001313133713467355 3.5246459148565266e-05</stand>
        <channel-parameters>0.11492060278129536 0.0002194793773821503 6.871019588579306e-05 0.12711265024412272 0.1340598527580916 0.00010925880775887714 0.3425325926512074</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="0.7183386642226056" sigma-channel="0.6649135343939572" sigma-noise="0.3000860077708409" total="1.023802743108858">
        <stand>2.3315738526839853e-06 8.590315064891304e-09 0.00036203929667026386 2.0673349116900266e-08 4.377777332891493e-21 0.00016990372188907562 0.7183385519803521 3.620392966702638e-05</stand>
        <channel-parameters>0.11100346089721531 0.0002927410387051344 9.067189201287205e-05 0.17643444312913278 2.178425901692242e-09 0.5344721080876983 0.3361526422987052</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="0.7014069823050965" sigma-channel="0.5570398297097044" sigma-noise="0.2990159518136188" total="0.9442857968583255">
        <stand>1.4740688693547855e-06 1.65280609507931e-05 0.6979259374364246 3.977623308108939e-05 1.2962184901996055e-22 0.0003026032985441715 0.00020276121428893692 0.06979259374364245</stand>
        <channel-parameters>0.0898612780483777 0.5317289386051026 0.1395801152260921 5.558033925633156e-07 5.996683052725867e-05 0.0001613875295327362 0.0001422379211982403</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="0.7180618287427811" sigma-channel="0.6508234554018477" sigma-noise="0.34422809656423803" total="1.028434218831164">
        <stand>1.6784058334322176e-06 1.8957372570027757e-09 8.082004391314287e-05 4.5622585262452235e-09 8.253186775123305e-21 0.000662496769794545 0.7180615185312759 8.082004391314288e-06</stand>
        <channel-parameters>0.09188934965130244 7.783466704794998e-05 1.6481118609050577e-05 0.14757389781110208 9.359230393533324e-09 0.531880388739543 0.3323442611977973</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="1.0150240554228107" sigma-channel="0.40568157276105365" sigma-noise="0.3302689828720116" total="1.1418970937051045">
        <stand>2.443933953840588e-07 6.40382667927498e-09 0.00018836040586033136 1.541137241471571e-08 1.0184040706435644e-20 1.0150240265859451 0.0001506841894032689 1.88360405860317e-05</stand>
        <channel-parameters>0.11492060278129536 0.00020598574108700158 6.871019588579306e-05 0.12711265024412272 0.1340598527580916 0.00012537622569175832 0.3424048198992611</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="0.7181050153753025" sigma-channel="0.6647185162779502" sigma-noise="0.3000860077708409" total="1.023512154812909">
        <stand>2.3315738526839853e-06 8.590315064891822e-09 0.00036200964854835694 2.0673349116900266e-08 8.97085519035142e-21 0.00019692630066277407 0.7181048962096438 3.6200964854835696e-05</stand>
        <channel-parameters>0.11100346089721531 0.0002874016486964396 9.067189201287205e-05 0.17643444312913278 2.178425901692242e-09 0.5342982590133404 0.33604330736309335</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="2.1042208567787246" sigma-channel="1.604151328827517" sigma-noise="0.2990159518136188" total="2.6627912872248705">
        <stand>1.4740688693547853e-06 1.65280609507931e-05 2.093777715374797 3.977623308108938e-05 4.768570212121176e-22 0.0008968076392410178 0.0006598234947733166 0.20937777153747972</stand>
        <channel-parameters>0.08986127804837768 1.5955385833052962 0.13958011522609204 5.558033925633154e-07 5.996683052725867e-05 0.0005251856678929547 0.0004215304082202927</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="2.1546265059171623" sigma-channel="1.8899250255532487" sigma-noise="0.34422809656423803" total="2.8866459714827317">
        <stand>1.678405833432217e-06 1.8957372570036413e-09 0.0002422485413026414 4.562258526246886e-09 1.5071036719790386e-20 0.001955600459462984 2.154625604682546 2.422485413026415e-05</stand>
        <channel-parameters>0.09188934965130244 0.00017577035421137866 1.648111860905058e-05 0.14757389781110217 9.359230393533324e-09 1.5959678587856398 0.997236911107026</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="3.045829789365691" sigma-channel="1.0502530958982323" sigma-noise="0.3302689828720116" total="3.2387016337227768">
        <stand>2.4439339538405883e-07 6.403826679274206e-09 0.0008932729245647481 1.5411372414719323e-08 2.388122249198649e-21 3.045829629024838 0.00041331093209673986 8.932729245647055e-05</stand>
        <channel-parameters>0.1149206027812954 0.0006449444958512352 6.871019588579302e-05 0.12711265024412277 0.13405985275809165 0.0003438938412095126 1.0274700052016759</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="2.1547823434700337" sigma-channel="1.9054146447319216" sigma-noise="0.3000860077708409" total="2.892013749647281">
        <stand>2.3315738526839853e-06 8.590315064891622e-09 0.0010860882388782102 2.0673349116898453e-08 1.270273094953761e-20 0.0005367337444409255 2.1547820001703473 0.00010860882388782107</stand>
        <channel-parameters>0.11100346089721526 0.0008728837261067083 9.067189201287208e-05 0.1764344431291328 2.178425901692241e-09 1.6032424751887364 1.0083485919605037</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="2.1042208999090994" sigma-channel="1.6039763836101828" sigma-noise="0.2990159518136188" total="2.662685932330823">
        <stand>1.4740688693547853e-06 1.6528060950793103e-05 2.0937777638346526 3.977623308108939e-05 4.366458636694291e-22 0.0009023087674368398 0.0006340535688200637 0.20937777638346525</stand>
        <channel-parameters>0.08986127804837768 1.5953626995603019 0.13958011522609204 5.558033925633154e-07 5.996683052725867e-05 0.0005046741282455817 0.0004241220859073782</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="2.154405996009624" sigma-channel="1.8897332340742707" sigma-noise="0.34422809656423803" total="2.8863558121048176">
        <stand>1.678405833432217e-06 1.89573725700322e-09 0.00024235432040545633 4.562258526247141e-09 1.3779233572379782e-20 0.00197154538442331 2.154405080138187 2.423543204054564e-05</stand>
        <channel-parameters>0.09188934965130244 0.00020463717767761437 1.648111860905058e-05 0.14757389781110217 9.359230393533324e-09 1.5958045125021345 0.997134847350209</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="3.0454509733009147" sigma-channel="1.0501280924493934" sigma-noise="0.3302689828720116" total="3.2383048408663138">
        <stand>2.4439339538405883e-07 6.403826679274049e-09 0.0007292020674732467 1.5411372414718102e-08 1.674939261565711e-21 3.045450854391336 0.0004326817501532732 7.29202067473204e-05</stand>
        <channel-parameters>0.1149206027812954 0.0006314508595561669 6.871019588579302e-05 0.12711265024412277 0.13405985275809165 0.0003600112591423939 1.0273422324497294</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="2.1545486946226955" sigma-channel="1.9052105031587354" sigma-noise="0.3000860077708409" total="2.891705163205019">
        <stand>2.3315738526839853e-06 8.590315064891883e-09 0.0010860585967776514 2.0673349116899266e-08 1.2272129900400742e-20 0.0005637563232146239 2.1545483443996387 0.00010860585967776521</stand>
        <channel-parameters>0.11100346089721526 0.0008675443360980135 9.067189201287208e-05 0.1764344431291328 2.178425901692241e-09 1.6030686261143785 1.0082392570248924</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="4.208441734415401" sigma-channel="3.195304631584995" sigma-noise="0.2990159518136188" total="5.292481843146638">
        <stand>1.4740688693547853e-06 1.6528060950793103e-05 4.1875554549961365 3.9776233081089395e-05 5.544409016474225e-22 0.0017963658425799171 0.0013067620265700066 0.4187555454996137</stand>
        <channel-parameters>0.08986127804837771 3.190989224738094 0.13958011522609207 5.558033925633156e-07 5.9966830527258655e-05 0.0010401155659622227 0.0008443566552841481</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="4.30914275685689" sigma-channel="3.7677415449649034" sigma-noise="0.34422809656423803" total="5.734377091811364">
        <stand>1.6784058334322182e-06 1.8957372570032637e-09 0.00048455000842318727 4.562258526246732e-09 1.2918031474106045e-20 0.00391917338140613 4.309140947092911 4.8455000842318744e-05</stand>
        <channel-parameters>0.09188934965130242 0.00036597412015587524 1.6481118609050573e-05 0.14757389781110208 9.35923039353332e-09 3.191854044429526 1.9944227903356428</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="6.091470168988154" sigma-channel="2.066362609851458" sigma-noise="0.3302689828720116" total="6.440880441066424">
        <stand>2.443933953840588e-07 6.403826679274281e-09 0.0017044541686862525 1.5411372414717384e-08 1.2720392320693615e-23 6.091469870732926 0.0008363072732217464 0.00017044541686861666</stand>
        <channel-parameters>0.11492060278129534 0.0012831421735549305 6.871019588579308e-05 0.12711265024412266 0.1340598527580916 0.0006958463913854659 2.0548761240273774</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="4.309447862450677" sigma-channel="3.7935852787230004" sigma-noise="0.3000860077708409" total="5.7491461764495435">
        <stand>2.3315738526839857e-06 8.590315064891765e-09 0.002172161646543311 2.067334911689659e-08 1.2918031474106045e-20 0.0010869787782686994 4.30944717245534 0.00021721616465433108</stand>
        <channel-parameters>0.11100346089721534 0.001743097757209069 9.067189201287203e-05 0.1764344431291327 2.178425901692242e-09 3.206398025840294 2.016642516453202</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="4.208441777512382" sigma-channel="3.1951289794668303" sigma-noise="0.2990159518136188" total="5.2923758303411645">
        <stand>1.4740688693547853e-06 1.6528060950793103e-05 4.187555503422764 3.977623308108939e-05 4.921004665550976e-22 0.0018018669707757552 0.001280992100616754 0.41875555034227624</stand>
        <channel-parameters>0.08986127804837771 3.1908133409931003 0.13958011522609207 5.558033925633156e-07 5.9966830527258655e-05 0.00101960402631485 0.0008469483329712439</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="4.3089222469493444" sigma-channel="3.7675491419700466" sigma-noise="0.34422809656423803" total="5.7340849705841">
        <stand>1.6784058334322182e-06 1.895737257003436e-09 0.0004846557149930081 4.562258526246732e-09 1.5071036719790386e-20 0.003935118306366457 4.308920422548554 4.846557149930084e-05</stand>
        <channel-parameters>0.09188934965130242 0.00039484094362211077 1.6481118609050573e-05 0.14757389781110208 9.35923039353332e-09 3.191690698146022 1.994320726578826</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="6.091091352953539" sigma-channel="2.066235544561" sigma-noise="0.3302689828720116" total="6.440481410320193">
        <stand>2.443933953840588e-07 6.403826679274353e-09 0.0015404958153897369 1.541137241471968e-08 1.2184243553457768e-22 6.091091096099425 0.0008556780912782798 0.00015404958153896522</stand>
        <channel-parameters>0.11492060278129534 0.001269648537259874 6.871019588579308e-05 0.12711265024412266 0.1340598527580916 0.0007119638093183472 2.054748351275432</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="4.309214213603346" sigma-channel="3.793380214652736" sigma-noise="0.3000860077708409" total="5.748835725927449">
        <stand>2.3315738526839857e-06 8.590315064891813e-09 0.0021721320247684137 2.0673349116897453e-08 1.3779233572379782e-20 0.0011140013570423983 4.309213516684633 0.00021721320247684135</stand>
        <channel-parameters>0.11100346089721534 0.0017377583672003745 9.067189201287203e-05 0.1764344431291327 2.178425901692242e-09 3.2062241767659363 2.0165331815175893</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="0.19980367821866707" sigma-channel="0.21538698837106818" sigma-noise="0.2990159518136188" total="0.419193993311297">
        <stand>2.3406312508501e-06 8.2699828469448e-06 0.08726268619041275 1.9902441446460353e-05 8.082740526506629e-21 0.12694873040396706 0.12694331429174632 0.008726268619041275</stand>
        <channel-parameters>0.08986127804837767 0.06657028784927632 0.06984032562143776 0.022090103862334416 0.12145231800968913 0.10104036886979938 0.05966101557890506</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="0.21839243824512805" sigma-channel="0.2147570426285262" sigma-noise="0.34422809656423803" total="0.4607698198726139">
        <stand>5.219190003698992e-07 1.16872309984464e-05 0.12343645449620644 2.812634982716651e-05 6.996916624443234e-22 0.17973961020526208 6.925588212964193e-05 0.012343645449620645</stand>
        <channel-parameters>0.09188934965130244 0.09779066581955947 0.10160619019602408 0.07379890100294578 0.07364288336410812 5.129901068220173e-05 0.08318983039180458</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="0.19983511970332796" sigma-channel="0.2512335560252163" sigma-noise="0.3302689828720116" total="0.4605757003872784">
        <stand>2.2236879033218008e-06 8.25952046164695e-06 0.08715197924132745 1.9877262795593178e-05 1.345628278552713e-21 0.12697186607194205 0.12704643900654833 0.008715197924132742</stand>
        <channel-parameters>0.11492060278129536 0.06864469217432154 0.08862096013296838 0.15351095215498578 0.02771469348395625 0.10570852239573895 0.042869313236069635</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="0.21836249009797098" sigma-channel="0.24471930417271068" sigma-noise="0.3000860077708409" total="0.4445462034214254">
        <stand>1.2260315354298836e-06 1.1697122595289552e-05 0.12354083592903108 2.815015482539037e-05 8.042932356599445e-22 0.17963075787487806 7.384349765757284e-05 0.012354083592903107</stand>
        <channel-parameters>0.11100346089721531 0.0988200922894698 0.1234646492951126 0.08815242907536962 0.08786321125811235 5.4942463762812885e-05 0.08405975002818844</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="0.19962020107743486" sigma-channel="0.2152640841586692" sigma-noise="0.2990159518136188" total="0.41904342262571137">
        <stand>2.3406312508501e-06 8.2699828469448e-06 0.08734471980681002 1.9902441446460353e-05 8.082740526506629e-21 0.12679143310996813 0.12675474594359848 0.008734471980681</stand>
        <channel-parameters>0.08986127804837767 0.06647969582271626 0.06984032562143776 0.022090103862334416 0.12145231800968913 0.10089027813394354 0.05957238568391886</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="0.21816104111825052" sigma-channel="0.2146542861952939" sigma-noise="0.34422809656423803" total="0.4606122934834116">
        <stand>5.219190003698992e-07 1.1687230998446396e-05 0.12332030053459651 2.812634982716651e-05 6.996916624443234e-22 0.17953901855797516 6.526791001805052e-05 0.01233203005345965</stand>
        <channel-parameters>0.09188934965130244 0.09764388443748219 0.10160619019602408 0.07379890100294578 0.07364288336410812 4.8345051860770614e-05 0.08309698882519488</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="0.1996429153196007" sigma-channel="0.25112823409009594" sigma-noise="0.3302689828720116" total="0.4604348864300276">
        <stand>2.2236879033218008e-06 8.25952046164695e-06 0.08723402429100038 1.987726279559317e-05 8.235245064742603e-21 0.12680366198360504 0.12685523927943998 0.008723402429100037</stand>
        <channel-parameters>0.11492060278129536 0.06854428980911628 0.08862096013296838 0.15351095215498578 0.02771469348395625 0.10554943536588483 0.04280479880540714</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="0.21810146759873325" sigma-channel="0.2446206105432073" sigma-noise="0.3000860077708409" total="0.444363708386603">
        <stand>1.2260315354298836e-06 1.1697122595289552e-05 0.12342476402337996 2.8150154825390372e-05 3.788784621799982e-21 0.17939406161693583 0.00010390656366540702 0.012342476402337996</stand>
        <channel-parameters>0.11100346089721531 0.09866975779271203 0.1234646492951126 0.08815242907536962 0.08786321125811235 7.73105661297122e-05 0.08394899297510904</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="0.7989394147182376" sigma-channel="0.5648688159632956" sigma-noise="0.2990159518136188" total="1.0231282945345124">
        <stand>2.3406312508501e-06 8.269982846944801e-06 0.3491737961623815 1.9902441446460353e-05 2.117121824922935e-21 0.5075589756748699 0.5074904046447635 0.03491737961623813</stand>
        <channel-parameters>0.0898612780483777 0.2661452633572652 0.06984032562143777 0.022090103862334416 0.12145231800968907 0.4039363393754137 0.23851111747314097</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="0.8732226478118695" sigma-channel="0.54139560217546" sigma-noise="0.34422809656423803" total="1.0835681672930133">
        <stand>5.219190003698991e-07 1.16872309984464e-05 0.4935715856602716 2.812634982716651e-05 1.7943112076826332e-21 0.7186575533501177 0.00027104157035118053 0.04935715856602715</stand>
        <channel-parameters>0.09188934965130244 0.390942491205122 0.10160619019602408 0.07379890100294578 0.0736428833641081 0.00020076510449666018 0.3326200592173038</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="0.799052086833833" sigma-channel="0.5732915012294985" sigma-noise="0.3302689828720116" total="1.0374126391666858">
        <stand>2.2236879033218008e-06 8.25952046164695e-06 0.3487309855160897 1.9877262795593168e-05 7.894352567509249e-22 0.5076351581552627 0.5078989564355308 0.03487309855160897</stand>
        <channel-parameters>0.11492060278129536 0.2744281651494782 0.08862096013296838 0.15351095215498578 0.02771469348395625 0.4225954590381747 0.17138048129828481</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="0.8730584126960979" sigma-channel="0.5586317797218906" sigma-noise="0.3000860077708409" total="1.0790514674261455">
        <stand>1.2260315354298836e-06 1.1697122595289552e-05 0.4939892344764848 2.815015482539037e-05 1.375904914820149e-21 0.718167987112599 0.00034046858964204273 0.049398923447648464</stand>
        <channel-parameters>0.11100346089721531 0.3950548674127426 0.1234646492951126 0.08815242907536963 0.08786321125811235 0.00025332200860160055 0.3360728645331347</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="0.7987559366960033" sigma-channel="0.5646813826612521" sigma-noise="0.2990159518136188" total="1.0228815423940043">
        <stand>2.3406312508501e-06 8.2699828469448e-06 0.3492558278265097 1.9902441446460353e-05 9.365572818726882e-21 0.5074016783808708 0.5073018362966156 0.03492558278265096</stand>
        <channel-parameters>0.0898612780483777 0.2660546713307052 0.06984032562143777 0.022090103862334416 0.12145231800968907 0.4037862486395579 0.2384224875781547</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="0.8729912522607899" sigma-channel="0.5412325738060958" sigma-noise="0.34422809656423803" total="1.083300239055116">
        <stand>5.219190003698991e-07 1.1687230998446396e-05 0.49345543446294043 2.81263498271665e-05 1.7943112076826332e-21 0.7184569617028309 0.0002670535982395893 0.04934554344629402</stand>
        <channel-parameters>0.09188934965130244 0.3907957098230447 0.10160619019602408 0.07379890100294578 0.0736428833641081 0.00019781114567522917 0.33252721765069404</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="0.7988598815685787" sigma-channel="0.5731068892610787" sigma-noise="0.3302689828720116" total="1.0371625802860354">
        <stand>2.2236879033218008e-06 8.25952046164695e-06 0.34881302861322167 1.987726279559317e-05 1.5071036719790386e-21 0.5074669540669257 0.5077077567084225 0.034881302861322155</stand>
        <channel-parameters>0.11492060278129536 0.27432776278427307 0.08862096013296838 0.15351095215498578 0.02771469348395625 0.42243637200832057 0.17131596686762232</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="0.8727973917715698" sigma-channel="0.558458849322195" sigma-noise="0.3000860077708409" total="1.0787507522729085">
        <stand>1.2260315354298836e-06 1.1697122595289552e-05 0.49387316533315945 2.8150154825390372e-05 1.375904914820149e-21 0.7179312908546569 0.0003705316556498769 0.049387316533315934</stand>
        <channel-parameters>0.11100346089721531 0.3949045329159847 0.1234646492951126 0.08815242907536963 0.08786321125811235 0.0002756901109684999 0.3359621074800553</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="2.3966347550758034" sigma-channel="1.6265069692960874" sigma-noise="0.2990159518136188" total="2.9118368103046235">
        <stand>2.3406312508501006e-06 8.269982846944798e-06 1.0476034284813316 1.990244144646035e-05 1.3671583310095564e-20 1.5225196297306103 1.5222826455861425 0.10476034284813314</stand>
        <channel-parameters>0.08986127804837768 0.7983451980452352 0.06984032562143776 0.022090103862334422 0.12145231800968904 1.2116589273903848 0.7154447225244365</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="2.6194365396060966" sigma-channel="1.5493085698563978" sigma-noise="0.34422809656423803" total="3.062727185388584">
        <stand>5.219190003698989e-07 1.1687230998446396e-05 1.4805985939886923 2.812634982716651e-05 1.2451266664983072e-21 2.155772068403067 0.0008091367389419505 0.1480598593988692</stand>
        <channel-parameters>0.09188934965130244 1.1726806922332889 0.10160619019602408 0.07379890100294577 0.07364288336410808 0.0005993413546685496 0.9977673360853015</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="2.3969640436488224" sigma-channel="1.6106459025077298" sigma-noise="0.3302689828720116" total="2.9066638007959513">
        <stand>2.2236879033218008e-06 8.259520461646948e-06 1.046275007976621 1.987726279559317e-05 9.042622031874231e-21 1.5227372703774509 1.523505669579484 0.10462750079766207</stand>
        <channel-parameters>0.1149206027812954 0.8231840930832298 0.08862096013296838 0.15351095215498572 0.02771469348395625 1.2676272900846695 0.5140769294641918</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="2.6189142080885466" sigma-channel="1.5695849513501492" sigma-noise="0.3000860077708409" total="3.067957001147955">
        <stand>1.2260315354298833e-06 1.1697122595289552e-05 1.4818516224996703 2.8150154825390365e-05 2.0756316196675596e-21 2.1542672650798544 0.0010514688349339623 0.14818516224996703</stand>
        <channel-parameters>0.11100346089721526 1.1850142677414695 0.12346464929511268 0.08815242907536962 0.08786321125811235 0.0007823341281717007 1.0081078365463243</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="2.396451269696672" sigma-channel="1.626311709113013" sigma-noise="0.2990159518136188" total="2.9115767210684806">
        <stand>2.3406312508501006e-06 8.2699828469448e-06 1.0476854434853418 1.990244144646035e-05 9.580873343295317e-21 1.5223623324366116 1.522094077237995 0.10476854434853414</stand>
        <channel-parameters>0.08986127804837768 0.7982546060186757 0.06984032562143776 0.022090103862334422 0.12145231800968904 1.2115088366545297 0.7153560926294507</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="2.6192051575219533" sigma-channel="1.5491376786173663" sigma-noise="0.34422809656423803" total="3.0624428463182527">
        <stand>5.219190003698989e-07 1.1687230998446396e-05 1.4804824663809428 2.8126349827166507e-05 8.204127410801072e-22 2.15557147675578 0.000805148766830359 0.14804824663809424</stand>
        <channel-parameters>0.09188934965130244 1.1725339108512116 0.10160619019602408 0.07379890100294577 0.07364288336410808 0.0005963873958471185 0.9976744945186918</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="2.396771831035874" sigma-channel="1.6104487904539393" sigma-noise="0.3302689828720116" total="2.9063960703539573">
        <stand>2.2236879033218008e-06 8.259520461646948e-06 1.046357034411313 1.987726279559317e-05 9.365572818726882e-21 1.5225690662891143 1.5233144698523757 0.10463570344113128</stand>
        <channel-parameters>0.1149206027812954 0.8230836907180245 0.08862096013296838 0.15351095215498572 0.02771469348395625 1.2674682030548161 0.5140124150335293</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="2.6186532006354977" sigma-channel="1.5694003258308322" sigma-noise="0.3000860077708409" total="3.0676397409044465">
        <stand>1.2260315354298833e-06 1.1697122595289552e-05 1.4817355769292622 2.8150154825390362e-05 5.887123718668119e-22 2.154030568821913 0.0010815319009417964 0.14817355769292623</stand>
        <channel-parameters>0.11100346089721526 1.1848639332447122 0.12346464929511268 0.08815242907536962 0.08786321125811235 0.0008047022305386003 1.0079970794932454</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="4.793177777114328" sigma-channel="3.2398904972113423" sigma-noise="0.2990159518136188" total="5.793173066324017">
        <stand>2.3406312508501e-06 8.269982846944803e-06 2.0952478925836147 1.9902441446460343e-05 1.0334425179284836e-20 3.044960610814222 3.0444710069982115 0.20952478925836135</stand>
        <channel-parameters>0.08986127804837771 1.5966451000771915 0.06984032562143773 0.022090103862334422 0.12145231800968911 2.423242809412843 1.4308451301013798</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="5.238757365150722" sigma-channel="3.084151032455917" sigma-noise="0.34422809656423803" total="6.088929241203586">
        <stand>5.219190003698992e-07 1.1687230998446398e-05 2.9611390843590155 2.81263498271665e-05 9.966059438031031e-22 4.31144384098249 0.001616279491828105 0.2961139084359015</stand>
        <channel-parameters>0.09188934965130242 2.3452879937755386 0.10160619019602406 0.07379890100294578 0.07364288336410808 0.0011972057299263832 1.9954882513872978</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="4.793831990529113" sigma-channel="3.199984927816218" sigma-noise="0.3302689828720116" total="5.773197233138549">
        <stand>2.2236879033218008e-06 8.25952046164695e-06 2.092591057293453 1.9877262795593168e-05 8.827321507305798e-21 3.0453904387107333 3.0469157392954136 0.20925910572934525</stand>
        <channel-parameters>0.11492060278129534 1.6463179849838567 0.0886209601329684 0.15351095215498575 0.02771469348395625 2.535175036654412 1.0281216017130526</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="5.237697889274372" sigma-channel="3.118435483844894" sigma-noise="0.3000860077708409" total="6.103127940513126">
        <stand>1.226031535429884e-06 1.1697122595289552e-05 2.963645182427768 2.815015482539037e-05 3.364070696381782e-23 4.308416182030738 0.002117969202871841 0.29636451824277676</stand>
        <channel-parameters>0.11100346089721534 2.369953368234561 0.1234646492951126 0.08815242907536962 0.0878632112581123 0.0015758523075268512 2.0161602945661095</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="4.792994266904953" sigma-channel="3.239694451947443" sigma-noise="0.2990159518136188" total="5.79291159297307">
        <stand>2.3406312508501e-06 8.2699828469448e-06 2.0953298513497325 1.990244144646035e-05 7.104917310758325e-21 3.0448033135202226 3.0442824386500624 0.20953298513497318</stand>
        <channel-parameters>0.08986127804837771 1.5965545080506314 0.06984032562143773 0.022090103862334422 0.12145231800968911 2.4230927186769864 1.4307565002063938</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="5.2385260285260165" sigma-channel="3.083979344347486" sigma-noise="0.34422809656423803" total="6.088643242165758">
        <stand>5.219190003698992e-07 1.1687230998446396e-05 2.9610230363802557 2.812634982716651e-05 4.835851626048813e-22 4.311243249335203 0.0016122915197165138 0.2961023036380256</stand>
        <channel-parameters>0.09188934965130242 2.3451412123934614 0.10160619019602406 0.07379890100294578 0.07364288336410808 0.0011942517711049526 1.995395409820688</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="4.793639753117305" sigma-channel="3.199786509295612" sigma-noise="0.3302689828720116" total="5.772927627190907">
        <stand>2.2236879033218008e-06 8.259520461646948e-06 2.0926730274824146 1.987726279559317e-05 1.0334425179284836e-20 3.045222234622397 3.046724539568306 0.2092673027482414</stand>
        <channel-parameters>0.11492060278129534 1.6462175826186514 0.0886209601329684 0.15351095215498575 0.02771469348395625 2.5350159496245586 1.0280570872823904</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="5.237436927296412" sigma-channel="3.1182496361467082" sigma-noise="0.3000860077708409" total="6.102809023130004">
        <stand>1.226031535429884e-06 1.1697122595289553e-05 2.9635292164300973 2.8150154825390372e-05 2.0857238317567054e-22 4.308179485772797 0.0021480322688796753 0.2963529216430096</stand>
        <channel-parameters>0.11100346089721534 2.369803033737803 0.1234646492951126 0.08815242907536962 0.0878632112581123 0.0015982204098937505 2.0160495375130307</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="0.23681986864818547" sigma-channel="0.21539515288175712" sigma-noise="0.2990159518136188" total="0.438051665343831">
        <stand>8.66562381495315e-07 8.2580781038483e-06 0.08723584355270254 1.9873791634629036e-05 1.1787703720121766e-20 0.17962708078986886 0.12701011079903937 0.008723584355270255</stand>
        <channel-parameters>0.08986127804837767 0.0664812840620116 0.06973978960465435 0.022090659665726983 0.1215122848402164 0.10109353546446216 0.059694955260650114</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="0.21835671864112555" sigma-channel="0.2385865631420493" sigma-noise="0.34422809656423803" total="0.4723305909549932">
        <stand>2.200324833802117e-06 1.1689126735703406e-05 0.12339856088822805 2.813091208569276e-05 3.059061619909834e-21 0.0001221919157299004 0.17972246335517295 0.012339856088822803</stand>
        <channel-parameters>0.09188934965130244 0.09780000310258215 0.10162267131463315 0.07377499680815629 0.0736428740048777 0.13312348762275875 3.9975244344660834e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="0.23676647906366963" sigma-channel="0.25626479380211087" sigma-noise="0.3302689828720116" total="0.48042440737118947">
        <stand>2.4680812987058604e-06 8.265924288326225e-06 0.08720264349619625 1.9892674168007883e-05 2.8437610953414e-21 0.17952918167869447 0.12707200329261384 0.008720264349619623</stand>
        <channel-parameters>0.11492060278129536 0.06869885563306619 0.08868967032885418 0.02639830191086308 0.16177454624204787 0.10572979306595386 0.04281174970871203</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="0.21837253143431246" sigma-channel="0.2658859573477765" sigma-noise="0.3000860077708409" total="0.4565451969516431">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 0.12339222170401978 2.8129481476273467e-05 3.812613455899353e-21 5.869132545413303e-05 0.1797461024067611 0.01233922217040198</stand>
        <channel-parameters>0.11100346089721531 0.09875667477663087 0.1233739774030998 0.08828201405376307 0.08786321343653822 0.13373816288857146 1.9411147342290757e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="0.2364653651091903" sigma-channel="0.21525917082071497" sigma-noise="0.2990159518136188" total="0.4377932376792141">
        <stand>8.66562381495315e-07 8.2580781038483e-06 0.08711978120181083 1.987379163462904e-05 2.6015480052019117e-21 0.17936818464458656 0.1267957725249383 0.008711978120181079</stand>
        <channel-parameters>0.08986127804837767 0.06637717250479556 0.06973978960465435 0.022090659665726983 0.1215122848402164 0.10092293318895898 0.059608917043351146</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="0.2181719340667467" sigma-channel="0.23843899639644475" sigma-noise="0.34422809656423803" total="0.47217065800535196">
        <stand>2.200324833802117e-06 1.1689126735703403e-05 0.12339847276593231 2.813091208569276e-05 5.355600548639798e-21 0.00015038128910639214 0.17949795083870246 0.012339847276593228</stand>
        <channel-parameters>0.09188934965130244 0.09766624778211698 0.10162267131463315 0.07377499680815629 0.0736428740048777 0.13295718738043205 4.9197434551899595e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="0.23651637329123515" sigma-channel="0.25616784795599323" sigma-noise="0.3302689828720116" total="0.4802494791340818">
        <stand>2.4680812987058604e-06 8.265924288326225e-06 0.08731864048500063 1.9892674168007883e-05 2.8437610953414e-21 0.1792639107021119 0.126900174383562 0.008731864048500064</stand>
        <channel-parameters>0.11492060278129536 0.06859649262998894 0.08868967032885418 0.02639830191086308 0.16177454624204787 0.10558682345403261 0.04274849138742828</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="0.21820500515216104" sigma-channel="0.2657472261532458" sigma-noise="0.3000860077708409" total="0.45638429480147563">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 0.12339226104371055 2.8129481476273467e-05 3.812613455899353e-21 6.299122373687006e-05 0.17954250970206087 0.012339226104371055</stand>
        <channel-parameters>0.11100346089721531 0.09858813963370058 0.1233739774030998 0.08828201405376307 0.08786321343653822 0.13358668191658074 2.0833264809859562e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="0.9467477133118811" sigma-channel="0.5648812288091319" sigma-noise="0.2990159518136188" total="1.1422926834928055">
        <stand>8.66562381495315e-07 8.2580781038483e-06 0.34876927930342333 1.987379163462904e-05 1.0406192020807647e-20 0.7181199789415519 0.5077189357850058 0.03487692793034234</stand>
        <channel-parameters>0.0898612780483777 0.2657689689122224 0.06973978960465435 0.022090659665726983 0.12151228484021637 0.4041182384445939 0.23865076371665198</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="0.8731496530654843" sigma-channel="0.6824965902949067" sigma-noise="0.34422809656423803" total="1.1604675328835303">
        <stand>2.200324833802117e-06 1.1689126735703403e-05 0.49359411136841996 2.8130912085692753e-05 5.346629693449446e-21 0.0005310517229843392 0.7185530846459862 0.049359411136841995</stand>
        <channel-parameters>0.09188934965130244 0.39099937942963076 0.10162267131463314 0.07377499680815629 0.0736428740048777 0.5322445001275451 0.00017373426268950149</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="0.946690653512617" sigma-channel="0.5756222386240668" sigma-noise="0.3302689828720116" total="1.156132239881771">
        <stand>2.4680812987058604e-06 8.265924288326225e-06 0.34898457084826295 1.9892674168007886e-05 6.781966523905674e-21 0.7177188202499041 0.5080302698068776 0.0348984570848263</stand>
        <channel-parameters>0.11492060278129536 0.27464187802764883 0.08868967032885418 0.026398301910863082 0.16177454624204787 0.4227047178459336 0.17115211135292244</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="0.8732387995548616" sigma-channel="0.6963004280775584" sigma-noise="0.3000860077708409" total="1.1564739077250503">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 0.49356894582608346 2.8129481476273474e-05 3.7677591799475966e-21 0.00024121514924063764 0.718679020569994 0.04935689458260834</stand>
        <channel-parameters>0.11100346089721531 0.3947738963921281 0.12337397740309979 0.08828201405376307 0.08786321343653822 0.5347254300962998 7.977776557051622e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="0.9463932107985583" sigma-channel="0.5646738506525514" sigma-noise="0.2990159518136188" total="1.1418963203791266">
        <stand>8.66562381495315e-07 8.2580781038483e-06 0.3486532197146301 1.987379163462904e-05 1.220036305887793e-21 0.7178610827962697 0.5075045975109046 0.03486532197146301</stand>
        <channel-parameters>0.0898612780483777 0.2656648573550063 0.06973978960465435 0.022090659665726983 0.12151228484021637 0.40394763616909085 0.238564725499353</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="0.8729648684828545" sigma-channel="0.6822902779071447" sigma-noise="0.34422809656423803" total="1.1602071657234903">
        <stand>2.200324833802117e-06 1.1689126735703403e-05 0.49359402324822144 2.8130912085692753e-05 3.0500907647194828e-21 0.000559241096360831 0.7183285721295157 0.04935940232482214</stand>
        <channel-parameters>0.09188934965130244 0.39086562410916575 0.10162267131463314 0.07377499680815629 0.0736428740048777 0.5320781998852184 0.00018295645289674023</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="0.9464405466844226" sigma-channel="0.5754496057296835" sigma-noise="0.3302689828720116" total="1.155841493540559">
        <stand>2.4680812987058604e-06 8.265924288326225e-06 0.3491005650765245 1.9892674168007883e-05 2.1888886664457466e-21 0.7174535492733216 0.5078584408978258 0.03491005650765244</stand>
        <channel-parameters>0.11492060278129536 0.2745395150245717 0.08868967032885418 0.026398301910863082 0.16177454624204787 0.4225617482340124 0.1710888530316387</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="0.8730712732651221" sigma-channel="0.6960885501964486" sigma-noise="0.3000860077708409" total="1.156219845001467">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 0.493568985164838 2.8129481476273467e-05 3.7677591799475966e-21 0.0002455150475233748 0.7184754278652936 0.04935689851648379</stand>
        <channel-parameters>0.11100346089721531 0.3946053612491977 0.12337397740309979 0.08828201405376307 0.08786321343653822 0.5345739491243089 8.119988303808503e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="2.8398886320666743" sigma-channel="1.6265236035295656" sigma-noise="0.2990159518136188" total="3.28632880503752">
        <stand>8.665623814953153e-07 8.2580781038483e-06 1.0461917665359886 1.987379163462904e-05 3.4448083930949455e-21 2.154101040679375 1.5229424690809164 0.10461917665359884</stand>
        <channel-parameters>0.08986127804837768 0.7972027951794513 0.06973978960465435 0.02209065966572699 0.12151228484021635 1.2121841130582782 0.7158662529326568</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="2.619264166672714" sigma-channel="1.988535845716801" sigma-noise="0.34422809656423803" total="3.306555997859492">
        <stand>2.200324833802117e-06 1.1689126735703405e-05 1.4807822459761133 2.813091208569276e-05 8.719671245021581e-21 0.0016213445423295092 2.1554347414214874 0.1480782245976113</stand>
        <channel-parameters>0.09188934965130244 1.1728643829684273 0.10162267131463312 0.07377499680815627 0.07364287400487769 1.596567200140308 0.0005304249782757431</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="2.8398218394997587" sigma-channel="1.6118153219821991" sigma-noise="0.3302689828720116" total="3.282013758856548">
        <stand>2.4680812987058608e-06 8.265924288326226e-06 1.0470697185519018 1.9892674168007883e-05 8.073769671316279e-21 2.152891189773129 1.523918980511581 0.10470697185519014</stand>
        <channel-parameters>0.1149206027812954 0.8238232710798694 0.08868967032885416 0.02639830191086308 0.16177454624204793 1.2679711839258794 0.5133930757374836</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="2.6195488658416997" sigma-channel="2.004537578591854" sigma-noise="0.3000860077708409" total="3.3121380974499344">
        <stand>1.1055423172541015e-06 1.1688532280224663e-05 1.4807068768209997 2.812948147627347e-05 1.0765026228421704e-20 0.0007279453460046499 2.155833469005282 0.14807068768209997</stand>
        <channel-parameters>0.11100346089721526 1.1841531540334536 0.1233739774030998 0.08828201405376308 0.0878632134365382 1.6040248093169087 0.00024075541417911746</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="2.83953413832348" sigma-channel="1.626307565526398" sigma-noise="0.2990159518136188" total="3.285915543624314">
        <stand>8.665623814953153e-07 8.258078103848299e-06 1.0460757305181716 1.987379163462904e-05 6.889616786189891e-21 2.1538421445340923 1.5227281308068152 0.10460757305181717</stand>
        <channel-parameters>0.08986127804837768 0.7970986836222351 0.06973978960465435 0.02209065966572699 0.12151228484021635 1.2120135107827756 0.7157802147153579</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="2.6190793820997436" sigma-channel="1.9883234375694359" sigma-noise="0.34422809656423803" total="3.306281882204261">
        <stand>2.200324833802117e-06 1.1689126735703405e-05 1.4807821578738112 2.8130912085692753e-05 1.0119124654716402e-20 0.0016495339157060012 2.155210228905017 0.14807821578738103</stand>
        <channel-parameters>0.09188934965130244 1.1727306276479623 0.10162267131463312 0.07377499680815627 0.07364287400487769 1.5964008998979815 0.000539647168482982</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="2.839571723896242" sigma-channel="1.6116303836749233" sigma-noise="0.3302689828720116" total="3.28170651792365">
        <stand>2.4680812987058608e-06 8.265924288326226e-06 1.0471856892224602 1.9892674168007883e-05 6.351365474768805e-21 2.1526259187965464 1.5237471516025292 0.10471856892224607</stand>
        <channel-parameters>0.1149206027812954 0.8237209080767923 0.08868967032885416 0.02639830191086308 0.16177454624204793 1.2678282143139588 0.5133298174161998</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="2.6193813395469805" sigma-channel="2.0043168049756264" sigma-noise="0.3000860077708409" total="3.311871988579039">
        <stand>1.1055423172541015e-06 1.1688532280224663e-05 1.4807069161517645 2.8129481476273474e-05 9.042622031874231e-21 0.0007322452442873872 2.1556298763005812 0.14807069161517647</stand>
        <channel-parameters>0.11100346089721526 1.1839846188905236 0.1233739774030998 0.08828201405376308 0.0878632134365382 1.6038733283449176 0.00024217753164668636</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="5.679600002277344" sigma-channel="3.2399132087480647" sigma-noise="0.2990159518136188" total="6.545556074584343">
        <stand>8.665623814953153e-07 8.2580781038483e-06 2.092325475279975 1.987379163462904e-05 6.889616786189891e-21 4.308072633286106 3.0457777690247823 0.20923254752799755</stand>
        <channel-parameters>0.08986127804837771 1.594353534580294 0.06973978960465435 0.02209065966572699 0.12151228484021642 2.424282924978806 1.4316894867566645</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="5.238435939553669" sigma-channel="3.965771546422682" sigma-noise="0.34422809656423803" total="6.579289325883725">
        <stand>2.2003248338021174e-06 1.1689126735703406e-05 2.9615644478708694 2.8130912085692753e-05 8.612020982737363e-21 0.0032567837713472648 4.31075722658474 0.29615644478708686</stand>
        <channel-parameters>0.09188934965130242 2.345661888276622 0.10162267131463312 0.07377499680815629 0.07364287400487772 3.1930512501594532 0.0010654610516551057</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="5.679518632519017" sigma-channel="3.201152438381695" sigma-noise="0.3302689828720116" total="6.527892954999727">
        <stand>2.4680812987058608e-06 8.265924288326226e-06 2.0941974621997717 1.9892674168007883e-05 7.535518359895193e-21 4.305649744057967 3.0477520465686356 0.20941974621997714</stand>
        <channel-parameters>0.11492060278129534 1.6475953606581997 0.08868967032885418 0.02639830191086308 0.16177454624204785 2.5358708830457983 1.0267545223143255</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="5.239013967318326" sigma-channel="3.99282216401098" sigma-noise="0.3000860077708409" total="6.59393265018939">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 2.9614137733208667 2.812948147627347e-05 9.688523605579533e-21 0.0014580406411506687 4.311565141658212 0.29614137733208656</stand>
        <channel-parameters>0.11100346089721534 2.368222040495443 0.1233739774030998 0.08828201405376307 0.08786321343653822 3.207973878147821 0.00048222188709201943</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="5.679245538138993" sigma-channel="3.239696302112185" sigma-noise="0.2990159518136188" total="6.545141140711178">
        <stand>8.665623814953153e-07 8.2580781038483e-06 2.0922095188283447 1.9873791634629042e-05 6.889616786189891e-21 4.307813737140823 3.045563430750681 0.2092209518828345</stand>
        <channel-parameters>0.08986127804837771 1.594249423023078 0.06973978960465435 0.02209065966572699 0.12151228484021642 2.424112322703302 1.4316034485393656</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="5.238251155015142" sigma-channel="3.965558538691663" sigma-noise="0.34422809656423803" total="6.579013806739735">
        <stand>2.2003248338021174e-06 1.1689126735703406e-05 2.9615643598289796 2.813091208569275e-05 1.0119124654716402e-20 0.003284973144723756 4.310532714068269 0.2961564359828979</stand>
        <channel-parameters>0.09188934965130242 2.345528132956157 0.10162267131463312 0.07377499680815629 0.07364287400487772 3.192884949917126 0.0010746832418623445</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="5.679268487298902" sigma-channel="3.2009662067213824" sigma-noise="0.3302689828720116" total="6.527583994744606">
        <stand>2.4680812987058608e-06 8.265924288326228e-06 2.0943133533489533 1.9892674168007886e-05 5.81311416334772e-21 4.305384473081386 3.0475802176595845 0.20943133533489522</stand>
        <channel-parameters>0.11492060278129534 1.6474929976551231 0.08868967032885418 0.02639830191086308 0.16177454624204785 2.5357279134338775 1.026691263993042</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="5.23884644100817" sigma-channel="3.9926004977782266" sigma-noise="0.3000860077708409" total="6.5936653220635">
        <stand>1.1055423172541011e-06 1.1688532280224665e-05 2.9614138126246616 2.8129481476273467e-05 9.042622031874231e-21 0.0014623405394334058 4.311361548953513 0.2961413812624662</stand>
        <channel-parameters>0.11100346089721534 2.3680535053525125 0.1233739774030998 0.08828201405376307 0.08786321343653822 3.207822397175831 0.0004836440045595883</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="0.2431417382294329" sigma-channel="0.2114640016905084" sigma-noise="0.2990159518136188" total="0.4395969384779628">
        <stand>1.149056009503131e-06 6.853281703293507e-09 1.388092299536548e-06 1.6493025480247338e-08 1.9915298522580155e-21 0.21991708900365275 0.10370332121066732 1.3880922995394928e-07</stand>
        <channel-parameters>0.08986127804837767 5.005411333743382e-05 5.7876229563188736e-05 0.025418561014169776 0.14029014751750565 0.08254252606062921 0.09747446599196667</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="0.206283957100866" sigma-channel="0.22927901689372174" sigma-noise="0.34422809656423803" total="0.46218494243017244">
        <stand>6.489156553231847e-07 9.539007307331016e-06 0.10073392662714006 2.295646047943734e-05 3.059061619909834e-21 0.10378261207456117 0.14674277684540724 0.010073392662714004</stand>
        <channel-parameters>0.09188934965130244 0.07981640504521856 0.08293001061404359 9.750564041744788e-06 0.12020356695477097 0.10869487248515698 0.06792419985054152</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="0.19136752125286677" sigma-channel="0.25609582846206114" sigma-noise="0.3302689828720116" total="0.45965661378190675">
        <stand>2.720147862399038e-06 1.349484363986727e-05 0.14243701313685708 3.247652871140095e-05 4.04585569084849e-21 0.07324942680483408 0.10375385622005596 0.01424370131368571</stand>
        <channel-parameters>0.11492060278129536 0.11215547748055628 0.14479363611514695 0.07347794587647584 0.07734820106698381 0.08632801454054734 3.729179793370959e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="0.20626368527427383" sigma-channel="0.25728432587568806" sigma-noise="0.3000860077708409" total="0.4458604538014928">
        <stand>7.253768517776194e-07 9.545934422177998e-06 0.1008070002578312 2.297313119087489e-05 1.0702230242089245e-20 0.1036432722172651 0.14676207805020536 0.01008070002578312</stand>
        <channel-parameters>0.11100346089721531 0.08065527767926833 0.10075857853306316 5.289519677163229e-05 0.14346170909893696 0.10919675273807392 0.06863450634042896</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="0.24279092999310745" sigma-channel="0.21134393892757045" sigma-noise="0.2990159518136188" total="0.43934523514810425">
        <stand>1.149056009503131e-06 6.853281703293247e-09 0.0001434867508267694 1.6493025480244277e-08 1.9915298522580155e-21 0.21961170947333677 0.10352831474270183 1.4348675082677233e-05</stand>
        <channel-parameters>0.08986127804837767 6.0203554132761527e-05 5.7876229563188736e-05 0.025418561014169776 0.14029014751750565 0.08240322988598235 0.09733182020619091</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="0.20606916237613107" sigma-channel="0.22915012043453759" sigma-noise="0.34422809656423803" total="0.4620251723032001">
        <stand>6.489156553231847e-07 9.539007307331018e-06 0.10066685424003696 2.295646047943734e-05 7.625226911798707e-22 0.10368061115326523 0.14655946314333362 0.010066685424003694</stand>
        <channel-parameters>0.09188934965130244 0.07969542485312858 0.08293001061404359 9.750564041744788e-06 0.12020356695477097 0.1085590889058898 0.06784839220686968</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="0.1912907329286633" sigma-channel="0.25598457795461066" sigma-noise="0.3302689828720116" total="0.4595626722246906">
        <stand>2.720147862399038e-06 1.349484363986727e-05 0.14248434516253475 3.247652871140095e-05 4.04585569084849e-21 0.07315440692036942 0.10361355850331061 0.014248434516253477</stand>
        <channel-parameters>0.11492060278129536 0.11199117480703948 0.14479363611514695 0.07347794587647584 0.07734820106698381 0.08621128034123708 3.628053431289954e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="0.20603408958851657" sigma-channel="0.25716369885444296" sigma-noise="0.3000860077708409" total="0.44568467119804406">
        <stand>7.253768517776194e-07 9.545934422177998e-06 0.10074003535033973 2.2973131190874897e-05 3.812613455899353e-21 0.10348750322365062 0.14659584530291575 0.01007400353503397</stand>
        <channel-parameters>0.11100346089721531 0.08051471456219578 0.10075857853306316 5.289519677163229e-05 0.14346170909893696 0.10907306904236781 0.06854407416030013</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="0.9720406996379997" sigma-channel="0.537708502010888" sigma-noise="0.2990159518136188" total="1.150393017332133">
        <stand>1.1490560095031311e-06 6.85328170329302e-09 0.0002187020478494988 1.6493025480245892e-08 1.220036305887793e-21 0.8792102867191369 0.41455077514072103 2.187020478495107e-05</stand>
        <channel-parameters>0.0898612780483777 0.0002154406145426843 5.7876229563188736e-05 0.025418561014169772 0.14029014751750568 0.3299611599805466 0.38968389528920305</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="0.8248136248095451" sigma-channel="0.6278520078969019" sigma-noise="0.34422809656423803" total="1.0922493497163872">
        <stand>6.489156553231846e-07 9.539007307331018e-06 0.4028350971297977 2.295646047943734e-05 3.0500907647194828e-21 0.4149774469163008 0.5866961368285185 0.04028350971297976</stand>
        <channel-parameters>0.09188934965130244 0.31908414989273925 0.08293001061404359 9.750564041744788e-06 0.12020356695477097 0.4345758145717272 0.27158308793665836</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="0.765354829317527" sigma-channel="0.6047427428247921" sigma-noise="0.3302689828720116" total="1.0298346473129687">
        <stand>2.7201478623990387e-06 1.3494843639867266e-05 0.5698190511491582 3.247652871140096e-05 2.4041891910141806e-21 0.2928551773926394 0.4148049783051059 0.056981905114915805</stand>
        <channel-parameters>0.11492060278129536 0.44837545591194994 0.14479363611514698 0.07347794587647584 0.07734820106698381 0.345136956863224 0.0001476502963036191</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="0.824710333102098" sigma-channel="0.642589468882096" sigma-noise="0.3000860077708409" total="1.0877131842096006">
        <stand>7.253768517776195e-07 9.545934422177998e-06 0.4031275528732588 2.2973131190874897e-05 8.360837037407523e-21 0.41433943537863877 0.586798963079887 0.04031275528732586</stand>
        <channel-parameters>0.11100346089721531 0.3224102660414645 0.10075857853306318 5.2895196771632294e-05 0.14346170909893696 0.4366014854087365 0.27440237709152265</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="0.9716898913858805" sigma-channel="0.5375196546886656" sigma-noise="0.2990159518136188" total="1.1500083319859604">
        <stand>1.1490560095031311e-06 6.85328170329328e-09 0.0003607973246557249 1.649302548024436e-08 5.81311416334772e-21 0.878904907188821 0.4143757686727555 3.6079732465573666e-05</stand>
        <channel-parameters>0.0898612780483777 0.00022559005533810016 5.7876229563188736e-05 0.025418561014169772 0.14029014751750568 0.3298218638058997 0.38954124950342733</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="0.8245988308693324" sigma-channel="0.627663750944578" sigma-noise="0.34422809656423803" total="1.0919789368779627">
        <stand>6.489156553231846e-07 9.53900730733102e-06 0.4027680263389102 2.2956460479437345e-05 7.535518359895193e-22 0.4148754459950048 0.5865128231264448 0.040276802633891017</stand>
        <channel-parameters>0.09188934965130244 0.3189631697006493 0.08293001061404359 9.750564041744788e-06 0.12020356695477097 0.4344400309924598 0.2715072802929865</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="0.7652780401388283" sigma-channel="0.6045543054010744" sigma-noise="0.3302689828720116" total="1.0296669305872723">
        <stand>2.7201478623990387e-06 1.3494843639867266e-05 0.5698663820484092 3.247652871140096e-05 2.4041891910141806e-21 0.29276015750817475 0.4146646805883604 0.056986638204840935</stand>
        <channel-parameters>0.11492060278129536 0.44821115323843314 0.14479363611514698 0.07347794587647584 0.07734820106698381 0.3450202226639137 0.0001466390326828189</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="0.8244807381992534" sigma-channel="0.6423962952780314" sigma-noise="0.3000860077708409" total="1.0874249858764358">
        <stand>7.253768517776195e-07 9.545934422177998e-06 0.4030605895594249 2.2973131190874897e-05 3.7677591799475966e-21 0.41418366638502424 0.5866327303325973 0.040306058955942504</stand>
        <channel-parameters>0.11100346089721531 0.32226970292439194 0.10075857853306318 5.2895196771632294e-05 0.14346170909893696 0.4364778017130304 0.2743119449113937</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="2.915771283389664" sigma-channel="1.540890912951605" sigma-noise="0.2990159518136188" total="3.3114162411414916">
        <stand>1.1490560095031313e-06 6.853281703293699e-09 0.0007982158496857678 1.649302548024242e-08 1.8300544588316895e-21 2.637325480627096 1.2434773189541974 7.98215849685859e-05</stand>
        <channel-parameters>0.08986127804837768 0.0006564712844235463 5.787622956318872e-05 0.025418561014169772 0.14029014751750565 0.9897441837669927 1.1689090400818334</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="2.4742260751527896" sigma-channel="1.8190422324074944" sigma-noise="0.34422809656423803" total="3.090178360016175">
        <stand>6.489156553231844e-07 9.539007307331016e-06 1.2084382137876766 2.2956460479437345e-05 9.257922556442665e-21 1.2448303398276062 1.759905096783482 0.12084382137876762</stand>
        <channel-parameters>0.09188934965130244 0.9571314694861279 0.08293001061404359 9.750564041744785e-06 0.12020356695477097 1.303591660135914 0.8146734561663033</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="2.295987689297941" sigma-channel="1.7106463092507513" sigma-noise="0.3302689828720116" total="2.882177625651866">
        <stand>2.7201478623990374e-06 1.349484363986727e-05 1.70950448915303 3.247652871140096e-05 7.858469146747844e-21 0.8784705122934536 1.2442746371985718 0.170950448915303</stand>
        <channel-parameters>0.1149206027812954 1.3449620650623326 0.14479363611514706 0.07347794587647583 0.07734820106698381 1.0352941363903614 0.00044193962529005473</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="2.47390139854406" sigma-channel="1.8360565550018846" sigma-noise="0.3000860077708409" total="3.095374519334209">
        <stand>7.253768517776197e-07 9.545934422177998e-06 1.2093156885060274 2.29731311908749e-05 9.903824130147969e-21 1.2428625371423014 1.7602306564923715 0.12093156885060272</stand>
        <channel-parameters>0.11100346089721526 0.9670902350073206 0.10075857853306318 5.289519677163225e-05 0.143461709098937 1.3096807725305033 0.823116699094439</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="2.915420475127979" sigma-channel="1.5406932347947526" sigma-noise="0.2990159518136188" total="3.311015362389123">
        <stand>1.1490560095031313e-06 6.8532817032937735e-09 0.0009402822678299025 1.6493025480243427e-08 9.688523605579533e-21 2.637020101096779 1.2433023124862321 9.402822678299938e-05</stand>
        <channel-parameters>0.08986127804837768 0.0006666207252187924 5.787622956318872e-05 0.025418561014169772 0.14029014751750565 0.9896048875923459 1.1687663942960576</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="2.474011287932002" sigma-channel="1.8188473175533393" sigma-noise="0.34422809656423803" total="3.089891648561512">
        <stand>6.489156553231844e-07 9.539007307331016e-06 1.2083711566184474 2.295646047943734e-05 1.1949179113548092e-20 1.2447283389063104 1.7597217830814078 0.12083711566184471</stand>
        <channel-parameters>0.09188934965130244 0.9570104892940378 0.08293001061404359 9.750564041744785e-06 0.12020356695477097 1.3034558765566466 0.8145976485226312</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="2.295910892889832" sigma-channel="1.7104464811540843" sigma-noise="0.3302689828720116" total="2.881997847679607">
        <stand>2.7201478623990374e-06 1.349484363986727e-05 1.7095518104396719 3.247652871140096e-05 8.073769671316279e-21 0.8783754924089889 1.244134339481827 0.17095518104396715</stand>
        <channel-parameters>0.1149206027812954 1.3447977623888165 0.14479363611514706 0.07347794587647583 0.07734820106698381 1.035177402191052 0.0004409283616692618</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="2.4736718103555853" sigma-channel="1.835853751574914" sigma-noise="0.3000860077708409" total="3.095070731757096">
        <stand>7.253768517776197e-07 9.545934422177998e-06 1.2092487387920237 2.2973131190874904e-05 1.1195627277558573e-20 1.2427067681486872 1.7600644237450818 0.12092487387920241</stand>
        <channel-parameters>0.11100346089721526 0.966949671890248 0.10075857853306318 5.289519677163225e-05 0.143461709098937 1.3095570888347976 0.8230262669143099</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="5.831367161298756" sigma-channel="3.0678270137952923" sigma-noise="0.2990159518136188" total="6.595893881490563">
        <stand>1.1490560095031307e-06 6.853281703293566e-09 0.0016675136160918252 1.6493025480243066e-08 1.0334425179284836e-20 5.2744982714890325 2.4868671346744122 0.00016675136160920076</stand>
        <channel-parameters>0.08986127804837771 0.0013180172892446405 5.787622956318873e-05 0.025418561014169765 0.14029014751750568 1.9794187194466624 2.337746757270779</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="4.948344744983373" sigma-channel="3.6256916105443158" sigma-noise="0.34422809656423803" total="6.1441230743239705">
        <stand>6.489156553231849e-07 9.539007307331016e-06 2.416842876000105 2.2956460479437352e-05 9.257922556442665e-21 2.4896096791945648 3.5197185367159274 0.24168428760001037</stand>
        <channel-parameters>0.09188934965130242 1.9142024488762108 0.08293001061404358 9.750564041744788e-06 0.120203566954771 2.607115428482194 1.6293090085107704</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="4.591936990138414" sigma-channel="3.4011613364055275" sigma-noise="0.3302689828720116" total="5.723885162956066">
        <stand>2.720147862399038e-06 1.3494843639867266e-05 3.419032655173543 3.247652871140096e-05 7.104917310758325e-21 1.756893514644675 2.4884791255387713 0.3419032655173542</stand>
        <channel-parameters>0.11492060278129534 2.689841978787907 0.14479363611514695 0.07347794587647583 0.07734820106698384 2.070529905681068 0.0008833736187696993</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="4.947687991191825" sigma-channel="3.6543814813835023" sigma-noise="0.3000860077708409" total="6.1582604753065056">
        <stand>7.253768517776197e-07 9.545934422177998e-06 2.41859787920126 2.2973131190874904e-05 7.966119409032062e-21 2.4856471897877963 3.520378196611098 0.24185978792012602</stand>
        <channel-parameters>0.11100346089721534 1.9341101884561058 0.10075857853306315 5.2895196771632314e-05 0.14346170909893696 2.619299703213154 1.6461881820988136</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="5.831016353007654" sigma-channel="3.067628442758853" sigma-noise="0.2990159518136188" total="6.595491377547604">
        <stand>1.1490560095031307e-06 6.853281703293833e-09 0.0018094826189395162 1.6493025480241346e-08 7.750818884463627e-21 5.274192891958716 2.4866921282064465 0.0001809482618939698</stand>
        <channel-parameters>0.08986127804837771 0.0013281667300400512 5.787622956318873e-05 0.025418561014169765 0.14029014751750568 1.9792794232720146 2.337604111485002</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="4.94812998044524" sigma-channel="3.6254960346619214" sigma-noise="0.34422809656423803" total="6.143834696929481">
        <stand>6.489156553231849e-07 9.539007307331021e-06 2.4167758648121427 2.2956460479437355e-05 1.1841528851263874e-20 2.489507678273269 3.5195352230138535 0.24167758648121423</stand>
        <channel-parameters>0.09188934965130242 1.914081468684121 0.08293001061404358 9.750564041744788e-06 0.120203566954771 2.606979644902928 1.6292332008670984</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="4.5918601693281405" sigma-channel="3.400960331338514" sigma-noise="0.3302689828720116" total="5.723704097090253">
        <stand>2.720147862399038e-06 1.3494843639867266e-05 3.4190799440118607 3.247652871140096e-05 7.535518359895193e-21 1.7567984947602098 2.4883388278220266 0.34190799440118613</stand>
        <channel-parameters>0.11492060278129534 2.689677676114391 0.14479363611514695 0.07347794587647583 0.07734820106698384 2.070413171481758 0.0008823623551489023</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="4.947458425669138" sigma-channel="3.654177699495642" sigma-noise="0.3000860077708409" total="6.1579551106902075">
        <stand>7.253768517776197e-07 9.545934422178e-06 2.4185309753948414 2.2973131190874897e-05 9.688523605579533e-21 2.485491420794182 3.520211963863807 0.2418530975394842</stand>
        <channel-parameters>0.11100346089721534 1.9339696253390326 0.10075857853306315 5.2895196771632314e-05 0.14346170909893696 2.619176019517447 1.646097749918684</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="0.19133898614716402" sigma-channel="0.21638813813477228" sigma-noise="0.2990159518136188" total="0.4157462848712689">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 0.14247018984010237 3.2484057760818036e-05 5.337658838259095e-21 0.07333557564732675 0.10359424297102197 0.014247018984010238</stand>
        <channel-parameters>0.08986127804837767 0.10865531722251696 0.11399089793200277 0.06149154956603865 0.058040657283810485 0.08245570537510573 4.843552226308102e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="0.2062809338291179" sigma-channel="0.22944058867528397" sigma-noise="0.34422809656423803" total="0.4622637665416922">
        <stand>2.0337450332329533e-07 9.546160994157023e-06 0.1008092176584321 2.2973676456279848e-05 7.616256056608356e-21 0.10386258187894219 0.14662968246347124 0.01008092176584321</stand>
        <channel-parameters>0.09188934965130244 0.07987799036537473 0.0829922031782483 0.1205033501262162 5.475799813619786e-05 0.10861110155150298 0.0679242243151902</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="0.24317531509968876" sigma-channel="0.24079034205844974" sigma-noise="0.3302689828720116" total="0.4755962823128155">
        <stand>9.111192778261515e-07 7.103205792614689e-09 0.00014613409059464116 1.7094489793524537e-08 6.988296193283756e-21 0.21995001832486216 0.10371210991572331 1.4613409059464023e-05</stand>
        <channel-parameters>0.11492060278129536 6.128090685956873e-05 7.62142209449971e-05 0.17720438926253537 0.032090296124763405 0.08629327968153835 0.06996800357000743</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="0.20626995438279636" sigma-channel="0.25760956176223193" sigma-noise="0.3000860077708409" total="0.4460511096861561">
        <stand>2.7274779653537613e-06 9.555386789314745e-06 0.10090656577629348 2.299587914415984e-05 4.306010491368681e-21 0.10372853934376614 0.14664149212348304 0.010090656577629345</stand>
        <channel-parameters>0.11100346089721531 0.0807215769604849 0.10085834949673735 0.144005209077798 1.8314064221395794e-05 0.10910703207045373 0.06863449064288141</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="0.1912691272475392" sigma-channel="0.21627195860259346" sigma-noise="0.2990159518136188" total="0.41565367621956817">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 0.1425175799552718 3.248405776081803e-05 3.0411199095291314e-21 0.07324793609013837 0.10346131861591965 0.014251757995527177</stand>
        <channel-parameters>0.08986127804837767 0.10850413863135625 0.11399089793200277 0.06149154956603865 0.058040657283810485 0.08234990440444213 5.0521748935833644e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="0.2060684570155259" sigma-channel="0.2293128503370451" sigma-noise="0.34422809656423803" total="0.46210558833528304">
        <stand>2.0337450332329533e-07 9.546160994157023e-06 0.10074209505197615 2.2973676456279838e-05 7.616256056608356e-21 0.10375597604410197 0.14645288109258556 0.010074209505197617</stand>
        <channel-parameters>0.09188934965130244 0.07975346389632294 0.0829922031782483 0.1205033501262162 5.475799813619786e-05 0.10848014176679162 0.06784842231545242</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="0.24281630803487153" sigma-channel="0.24070880643942694" sigma-noise="0.3302689828720116" total="0.4753715283780595">
        <stand>9.111192778261515e-07 7.103205792615465e-09 4.01750848691755e-06 1.7094489793523005e-08 2.395218335823829e-21 0.2196342200125675 0.10354017978555208 4.0175084869166965e-07</stand>
        <channel-parameters>0.11492060278129536 5.670191987144979e-05 7.62142209449971e-05 0.17720438926253537 0.032090296124763405 0.08615022584895689 0.06986366320951538</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="0.20602289074050786" sigma-channel="0.2574820844536051" sigma-noise="0.3000860077708409" total="0.44586328328702945">
        <stand>2.7274779653537613e-06 9.555386789314745e-06 0.10083953451256192 2.299587914415984e-05 2.8706736609124542e-22 0.10360748418865622 0.14642616659497823 0.010083953451256188</stand>
        <channel-parameters>0.11100346089721531 0.08060800551811237 0.10085834949673735 0.144005209077798 1.8314064221395794e-05 0.10894682141653883 0.0685440573127043</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="0.7652510887547895" sigma-channel="0.5706101611211958" sigma-noise="0.2990159518136188" total="1.0003078147521154">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 0.5699518450970682 3.2484057760818036e-05 1.6147539342632556e-21 0.2932108432535244 0.41417758535143445 0.0569951845097068</stand>
        <channel-parameters>0.0898612780483777 0.4343945010033268 0.11399089793200279 0.061491549566038646 0.058040657283810485 0.3296641200444275 0.00019687142906145213</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="0.8248050094642154" sigma-channel="0.6278134371894569" sigma-noise="0.34422809656423803" total="1.0922206727658763">
        <stand>2.0337450332329527e-07 9.546160994157023e-06 0.40313618592533895 2.2973676456279838e-05 7.499634939133788e-21 0.4152904187635085 0.5862535277975564 0.04031361859253391</stand>
        <channel-parameters>0.09188934965130244 0.3193251717579213 0.08299220317824829 0.1205033501262162 5.475799813619788e-05 0.4342479665289449 0.2715831942611541</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="0.9721627096747103" sigma-channel="0.4928236460972332" sigma-noise="0.3302689828720116" total="1.1388823825496464">
        <stand>9.111192778261515e-07 7.103205792615255e-09 0.00037135979814319946 1.709448979352196e-08 3.9471762837546245e-22 0.8793263758310067 0.4145905444676363 3.7135979814319594e-05</stand>
        <channel-parameters>0.11492060278129536 0.00023825514695609642 7.62142209449971e-05 0.1772043892625354 0.0320902961247634 0.3449585379772812 0.2797155037392916</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="0.8247092056967373" sigma-channel="0.64259917300028" sigma-noise="0.3000860077708409" total="1.0877180623495357">
        <stand>2.7274779653537618e-06 9.555386789314745e-06 0.4035257154119579 2.299587914415984e-05 1.2630964108014798e-20 0.41473257464239954 0.5862429802011749 0.0403525715411958</stand>
        <channel-parameters>0.11100346089721531 0.3227159506783808 0.10085834949673736 0.144005209077798 1.8314064221395787e-05 0.43618781230094256 0.27440231257625997</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="0.7651812290005094" sigma-channel="0.5704339497121743" sigma-noise="0.2990159518136188" total="1.000153859982536">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 0.5699992340844285 3.2484057760818036e-05 5.2748628519266346e-21 0.29312320369633593 0.4140446609963322 0.05699992340844286</stand>
        <channel-parameters>0.0898612780483777 0.4342433224121661 0.11399089793200279 0.061491549566038646 0.058040657283810485 0.3295583190737639 0.00019895765573420433</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="0.8245925334365882" sigma-channel="0.6276267284842136" sigma-noise="0.34422809656423803" total="1.091952901443742">
        <stand>2.0337450332329527e-07 9.546160994157023e-06 0.4030690649162938 2.2973676456279838e-05 6.100181529438965e-22 0.41518381292866824 0.5860767264266707 0.04030690649162939</stand>
        <channel-parameters>0.09188934965130244 0.3192006452888694 0.08299220317824829 0.1205033501262162 5.475799813619788e-05 0.4341170067442335 0.2715073922614163</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="0.9718037025961249" sigma-channel="0.49266429627896124" sigma-noise="0.3302689828720116" total="1.138506981206042">
        <stand>9.111192778261515e-07 7.103205792615513e-09 0.00022924659818303526 1.709448979352502e-08 4.98779548583539e-21 0.879010577518712 0.4144186143374651 2.292465981830317e-05</stand>
        <channel-parameters>0.11492060278129536 0.00023367615996797828 7.62142209449971e-05 0.1772043892625354 0.0320902961247634 0.34481548414469976 0.2796111633787996</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="0.8244621428380601" sigma-channel="0.6423947751605867" sigma-noise="0.3000860077708409" total="1.0874099890044178">
        <stand>2.7274779653537618e-06 9.555386789314745e-06 0.4034586857434635 2.299587914415984e-05 1.1482694643649817e-21 0.41461151948728975 0.58602765467267 0.040345868574346334</stand>
        <channel-parameters>0.11100346089721531 0.32260237923600826 0.10085834949673736 0.144005209077798 1.8314064221395787e-05 0.4360276016470277 0.27431187924608286</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="2.2956833980573115" sigma-channel="1.6443871561577268" sigma-noise="0.2990159518136188" total="2.839644682507209">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 1.7099029290907688 3.2484057760818036e-05 6.889616786189891e-21 0.8795448902033848 1.2423998316992009 0.17099029290907683</stand>
        <channel-parameters>0.08986127804837768 1.3030323244188198 0.11399089793200283 0.06149154956603863 0.058040657283810485 0.9888865591626186 0.0005927005138571473</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="2.4742025471799938" sigma-channel="1.8187426358746697" sigma-noise="0.34422809656423803" total="3.089983171877243">
        <stand>2.033745033232954e-07 9.546160994157023e-06 1.209341429951043 2.297367645627984e-05 8.181419933600494e-21 1.2457646504556854 1.7585837820217836 0.12093414299510431</stand>
        <channel-parameters>0.09188934965130244 0.9578509888047121 0.08299220317824829 0.12050335012621621 5.4757998136197864e-05 1.3026129398021231 0.8146737807837247</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="2.9161291148066044" sigma-channel="1.349185559218208" sigma-noise="0.3302689828720116" total="3.2300446263903244">
        <stand>9.111192778261512e-07 7.1032057926148515e-09 0.0009719517633183479 1.7094489793528253e-08 5.490163376495069e-21 2.6376633291807248 1.2435997032727382 9.719517633182823e-05</stand>
        <channel-parameters>0.1149206027812954 0.0007101864538801685 7.621422094499715e-05 0.17720438926253548 0.0320902961247634 1.0347325600992623 0.8390421708573826</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="2.473880548026942" sigma-channel="1.8356911031668728" sigma-noise="0.3000860077708409" total="3.095141096010315">
        <stand>2.7274779653537618e-06 9.555386789314747e-06 1.210510109760726 2.299587914415983e-05 1.0657375966137486e-20 1.2440766687720888 1.7585136150750198 0.12105101097607263</stand>
        <channel-parameters>0.11100346089721526 0.9680342805927697 0.10085834949673732 0.14400520907779793 1.8314064221395787e-05 1.3084032262489127 0.8231165043986024</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="2.295613531062182" sigma-channel="1.6442037356620134" sigma-noise="0.2990159518136188" total="2.839481985820601">
        <stand>2.673178817560257e-06 1.3497972156019447e-05 1.7099503084537213 3.2484057760818036e-05 6.243715212484588e-21 0.8794572506461966 1.2422669073440988 0.17099503084537226</stand>
        <channel-parameters>0.08986127804837768 1.3028811458276588 0.11399089793200283 0.06149154956603863 0.058040657283810485 0.9887807581919557 0.0005947867405298273</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="2.4739900778819255" sigma-channel="1.8185493039026492" sigma-noise="0.34422809656423803" total="3.089699250517316">
        <stand>2.033745033232954e-07 9.546160994157023e-06 1.2092743225738551 2.2973676456279848e-05 9.580873343295317e-21 1.245658044620845 1.7584069806508977 0.12092743225738552</stand>
        <channel-parameters>0.09188934965130244 0.9577264623356598 0.08299220317824829 0.12050335012621621 5.4757998136197864e-05 1.3024819800174117 0.8145979787839865</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="2.9157701077361455" sigma-channel="1.3490109566750628" sigma-noise="0.3302689828720116" total="3.2296475788302867">
        <stand>9.111192778261512e-07 7.103205792614608e-09 0.000829867425660356 1.7094489793526886e-08 3.3371581308107287e-21 2.637347530868429 1.2434277731425665 8.298674256602899e-05</stand>
        <channel-parameters>0.1149206027812954 0.0007056074668920498 7.621422094499715e-05 0.17720438926253548 0.0320902961247634 1.0345895062666808 0.8389378304968907</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="2.4736334918959555" sigma-channel="1.8354764711880516" sigma-noise="0.3000860077708409" total="3.094816333899988">
        <stand>2.7274779653537618e-06 9.555386789314747e-06 1.2104430937055382 2.2995879144159838e-05 8.289070195884712e-21 1.2439556136169787 1.7582982895465153 0.12104430937055381</stand>
        <channel-parameters>0.11100346089721526 0.9679207091503976 0.10085834949673732 0.14400520907779793 1.8314064221395787e-05 1.308243015594998 0.8230260710684255</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="4.591331872573834" sigma-channel="3.2757864015874314" sigma-noise="0.2990159518136188" total="5.64805412973145">
        <stand>2.6731788175602558e-06 1.3497972156019447e-05 3.419829564107087 3.2484057760818036e-05 8.396720458168929e-21 1.7590459606281756 2.484733201220851 0.34198295641070864</stand>
        <channel-parameters>0.08986127804837771 2.605989059542059 0.11399089793200276 0.06149154956603863 0.05804065728381048 1.977720217839906 0.0011864441410505686</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="4.948298848011253" sigma-channel="3.6250570495226695" sigma-noise="0.34422809656423803" total="6.143711669991336">
        <stand>2.0337450332329527e-07 9.546160994157023e-06 2.418649283205645 2.297367645627985e-05 9.688523605579533e-21 2.4914759979939505 3.5170791633581246 0.24186492832056444</stand>
        <channel-parameters>0.09188934965130242 1.9156397143748978 0.08299220317824826 0.1205033501262162 5.475799813619785e-05 2.605160399711891 1.6293096605675803</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="5.83207872472503" sigma-channel="2.672792875816322" sigma-noise="0.3302689828720116" total="6.423865005543947">
        <stand>9.111192778261512e-07 7.103205792614729e-09 0.0018728126440157506 1.709448979352624e-08 5.382513114210852e-21 5.275168759205302 2.48711344148039 0.00018728126440156192</stand>
        <channel-parameters>0.11492060278129534 0.001418083414266363 7.621422094499713e-05 0.17720438926253534 0.03209029612476339 2.0693935932822334 1.6780321715345194</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="4.947637556100289" sigma-channel="3.6535687065184588" sigma-noise="0.3000860077708409" total="6.157737676439687">
        <stand>2.7274779653537613e-06 9.555386789314745e-06 2.42098668851732 2.299587914415984e-05 1.2056829375832309e-20 2.4880928099666235 3.5169195673857874 0.2420986688517321</stand>
        <channel-parameters>0.11100346089721534 1.9360117754643538 0.10085834949673739 0.14400520907779796 1.831406422139579e-05 2.616726347170869 1.646187792132117</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="4.591261981137703" sigma-channel="3.2756022589566607" sigma-noise="0.2990159518136188" total="5.647890515737844">
        <stand>2.6731788175602558e-06 1.3497972156019446e-05 3.4198769109818934 3.248405776081803e-05 6.674316261621457e-21 1.7589583210709872 2.4846002768657485 0.34198769109818933</stand>
        <channel-parameters>0.08986127804837771 2.605837880950898 0.11399089793200276 0.06149154956603863 0.05804065728381048 1.9776144168692427 0.0011885303677234076</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="4.948086401429994" sigma-channel="3.624863059847494" sigma-noise="0.34422809656423803" total="6.143426097962569">
        <stand>2.0337450332329527e-07 9.546160994157023e-06 2.418582221844152 2.297367645627985e-05 8.612020982737363e-21 2.4913693921591094 3.5169023619872384 0.24185822218441522</stand>
        <channel-parameters>0.09188934965130242 1.9155151879058463 0.08299220317824826 0.1205033501262162 5.475799813619785e-05 2.6050294399271787 1.6292338585678423</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="5.831719717684893" sigma-channel="2.6726166079457268" sigma-noise="0.3302689828720116" total="6.4234657311882195">
        <stand>9.111192778261512e-07 7.1032057926148275e-09 0.0017308257339416567 1.7094489793525953e-08 7.104917310758325e-21 5.274852960893008 2.4869415113502185 0.00017308257339415255</stand>
        <channel-parameters>0.11492060278129534 0.001413504427278066 7.621422094499713e-05 0.17720438926253534 0.03209029612476339 2.069250539449652 1.6779278311740273</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="4.9473905226802275" sigma-channel="3.6533530343136587" sigma-noise="0.3000860077708409" total="6.157411224637737">
        <stand>2.7274779653537613e-06 9.555386789314745e-06 2.4209197184152083 2.2995879144159845e-05 8.827321507305798e-21 2.4879717548115132 3.516704241857283 0.2420919718415208</stand>
        <channel-parameters>0.11100346089721534 1.9358982040219808 0.10085834949673739 0.14400520907779796 1.831406422139579e-05 2.616566136516953 1.6460973588019396</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="0.2431650203364284" sigma-channel="0.21676716587483683" sigma-noise="0.2990159518136188" total="0.44218522222664686">
        <stand>1.7901572418570208e-06 1.1194810396532345e-09 5.934088216538194e-05 2.694129631768926e-09 3.0500907647194828e-21 0.21999421896658589 0.10359424297102195 5.934088216537382e-06</stand>
        <channel-parameters>0.08986127804837767 7.093065226555573e-06 9.454060762086565e-06 0.14840256776938648 0.02411090752569558 0.08245570537510571 0.09751591376828764</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="0.20623395618430584" sigma-channel="0.22926007825209913" sigma-noise="0.34422809656423803" total="0.4621532328436394">
        <stand>2.498658600136517e-06 9.556410406960386e-06 0.10091734549531856 2.2998342570098315e-05 3.0142073439580772e-21 0.10366304331612124 0.14662968246347127 0.010091734549531854</stand>
        <channel-parameters>0.09188934965130244 0.07993898264300306 0.08308130929644124 9.783694505747819e-06 0.12009406624205783 0.10861110155150301 0.06785889608523454</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="0.19136349635662908" sigma-channel="0.25609464647401176" sigma-noise="0.3302689828720116" total="0.4596542795817263">
        <stand>4.98816563281931e-07 1.3498592646275532e-05 0.14247678244707881 3.248555102521995e-05 4.7007281197441436e-21 0.07321990770995099 0.10371210991572327 0.014247678244707884</stand>
        <channel-parameters>0.11492060278129536 0.11217805773809986 0.1448338612770057 0.07335674401461884 0.07739002951680171 0.08629327968153833 1.7874547253863657e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="0.20629432802037903" sigma-channel="0.25725618737877365" sigma-noise="0.3000860077708409" total="0.44585839431133695">
        <stand>2.3728886246912234e-06 9.55081123069234e-06 0.10085829518110138 2.2984867659704225e-05 2.5925771500115603e-21 0.10382438187689294 0.14664149212348307 0.010085829518110136</stand>
        <channel-parameters>0.11100346089721531 0.08066077584071238 0.10081005388078203 5.2925793280633056e-05 0.14342507741313962 0.10910703207045377 0.06866622030885025</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="0.24280519778746437" sigma-channel="0.21666277122166702" sigma-noise="0.2990159518136188" total="0.44193626231060346">
        <stand>1.7901572418570208e-06 1.1194810396540106e-09 8.279802802028016e-05 2.6941296317643327e-09 3.0500907647194828e-21 0.21965908288889763 0.10346131861591963 8.279802802028827e-06</stand>
        <channel-parameters>0.08986127804837767 2.5103614559435463e-05 9.454060762086565e-06 0.14840256776938648 0.02411090752569558 0.08234990440444209 0.09737320824391642</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="0.20599843513583752" sigma-channel="0.22914498483298515" sigma-noise="0.34422809656423803" total="0.46199108413124296">
        <stand>2.498658600136517e-06 9.556410406960386e-06 0.10085036679196895 2.2998342570098315e-05 7.607285201418004e-21 0.10351040442732021 0.14645288109258559 0.010085036679196894</stand>
        <channel-parameters>0.09188934965130244 0.0798638628902362 0.08308130929644124 9.783694505747819e-06 0.12009406624205783 0.10848014176679163 0.06776802302408289</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="0.19126106610577057" sigma-channel="0.25598202523438324" sigma-noise="0.3302689828720116" total="0.45954890240139346">
        <stand>4.98816563281931e-07 1.3498592646275533e-05 0.1425240881544845 3.248555102521995e-05 4.7007281197441436e-21 0.0731025203314476 0.10354017978555204 0.014252408815448451</stand>
        <channel-parameters>0.11492060278129536 0.11203086479569094 0.1448338612770057 0.07335674401461884 0.07739002951680171 0.08615022584895686 1.6891974417483508e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="0.20605075552151123" sigma-channel="0.2571430669637172" sigma-noise="0.3000860077708409" total="0.44568047163672486">
        <stand>2.3728886246912234e-06 9.55081123069234e-06 0.10079119967592383 2.2984867659704236e-05 6.593578564908293e-21 0.10371034842627541 0.14642616659497829 0.01007911996759238</stand>
        <channel-parameters>0.11100346089721531 0.08059155461466123 0.10081005388078203 5.2925793280633056e-05 0.14342507741313962 0.10894682141653887 0.06857811158686959</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="0.9721203071508125" sigma-channel="0.5397599910334036" sigma-noise="0.2990159518136188" total="1.1514205482508875">
        <stand>1.7901572418570208e-06 1.1194810396533245e-09 2.415347204356858e-05 2.6941296317650147e-09 3.0142073439580772e-21 0.8794741717498114 0.4141775853514343 2.4153472043536143e-06</stand>
        <channel-parameters>0.0898612780483777 1.992275877272257e-05 9.454060762086565e-06 0.14840256776938654 0.02411090752569558 0.32966412004442747 0.38984959678659376</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="0.8245825288449461" sigma-channel="0.6277859047185717" sigma-noise="0.34422809656423803" total="1.0920368453050842">
        <stand>2.4986586001365172e-06 9.556410406960386e-06 0.40356891312925686 2.2998342570098315e-05 7.46375151837238e-21 0.4144232149312835 0.5862535277975566 0.04035689131292568</stand>
        <channel-parameters>0.09188934965130244 0.319643250942862 0.08308130929644121 9.78369450574782e-06 0.12009406624205783 0.43424796652894493 0.27129927474921073</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="0.7653002423280993" sigma-channel="0.6047272044793662" sigma-noise="0.3302689828720116" total="1.0297849551203349">
        <stand>4.988165632819309e-07 1.3498592646275533e-05 0.5699780889123239 3.248555102521995e-05 1.5788705135018498e-21 0.29270354977204877 0.4145905444676362 0.056997808891232384</stand>
        <channel-parameters>0.11492060278129536 0.448491441538786 0.1448338612770057 0.07335674401461882 0.07739002951680171 0.3449585379772811 7.002432976087576e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="0.8248119368248087" sigma-channel="0.642428823713445" sigma-noise="0.3000860077708409" total="1.0876953326765606">
        <stand>2.3728886246912234e-06 9.55081123069234e-06 0.40333253666825625 2.2984867659704236e-05 1.1841528851263873e-21 0.4151264773316456 0.5862429802011752 0.04033325366682562</stand>
        <channel-parameters>0.11100346089721531 0.3225392715237729 0.10081005388078201 5.2925793280633056e-05 0.14342507741313962 0.4361878123009427 0.27453271815243</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="0.9717604845867346" sigma-channel="0.5395923061428446" sigma-noise="0.2990159518136188" total="1.1510381556194402">
        <stand>1.7901572418570208e-06 1.1194810396533245e-09 0.00011798205546316154 2.694129631766546e-09 1.5788705135018498e-21 0.8791390356721228 0.4140446609963321 1.1798205546319392e-05</stand>
        <channel-parameters>0.0898612780483777 5.211943855879727e-05 9.454060762086565e-06 0.14840256776938654 0.02411090752569558 0.32955831907376376 0.38970689126222235</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="0.8243470085804794" sigma-channel="0.6276178013242749" sigma-noise="0.34422809656423803" total="1.0917623722948784">
        <stand>2.4986586001365172e-06 9.556410406960384e-06 0.40350193601989326 2.299834257009831e-05 2.870673660912454e-21 0.4142705760424824 0.5860767264266709 0.040350193601989326</stand>
        <channel-parameters>0.09188934965130244 0.3195681311900951 0.08308130929644121 9.78369450574782e-06 0.12009406624205783 0.4341170067442336 0.271208401688059</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="0.7651978112171562" sigma-channel="0.6045364414154195" sigma-noise="0.3302689828720116" total="1.0295968144560563">
        <stand>4.988165632819309e-07 1.3498592646275533e-05 0.5700253934939293 3.248555102521995e-05 2.7271399778668317e-21 0.29258616239354546 0.4144186143374651 0.057002539349392936</stand>
        <channel-parameters>0.11492060278129536 0.44834424859637717 0.1448338612770057 0.07335674401461882 0.07739002951680171 0.34481548414469976 6.904175692451087e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="0.8245683651098573" sigma-channel="0.6422476448452082" sigma-noise="0.3000860077708409" total="1.0874036224461463">
        <stand>2.3728886246912234e-06 9.55081123069234e-06 0.4032654427598445 2.298486765970423e-05 1.1841528851263873e-21 0.415012443881028 0.5860276546726703 0.04032654427598445</stand>
        <channel-parameters>0.11100346089721531 0.3224700502977217 0.10081005388078201 5.2925793280633056e-05 0.14342507741313962 0.4360276016470278 0.27444460943044935</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="2.916001091711018" sigma-channel="1.5414561083482863" sigma-noise="0.2990159518136188" total="3.31188161628146">
        <stand>1.7901572418570214e-06 1.1194810396546019e-09 6.968954479440283e-05 2.694129631761618e-09 1.0549725703853269e-20 2.6380873791717447 1.2423998316992002 6.968954479438914e-06</stand>
        <channel-parameters>0.08986127804837768 9.196495610425577e-05 9.454060762086565e-06 0.14840256776938657 0.024110907525695568 0.9888865591626183 1.1694060848354095</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="2.4735120604322747" sigma-channel="1.8188604051675739" sigma-noise="0.34422809656423803" total="3.0894996470390645">
        <stand>2.4986586001365176e-06 9.55641040696039e-06 1.210639755477091 2.2998342570098325e-05 9.150272294158448e-21 1.2431170059050496 1.7585837820217844 0.12106397554770904</stand>
        <channel-parameters>0.09188934965130244 0.9588546330758191 0.08308130929644121 9.78369450574782e-06 0.12009406624205779 1.3026129398021233 0.8138069511864802</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="2.295798282038273" sigma-channel="1.710593647463795" sigma-noise="0.3302689828720116" total="2.8819954857009558">
        <stand>4.988165632819307e-07 1.3498592646275537e-05 1.7099815761222097 3.248555102521996e-05 7.750818884463627e-21 0.877993261937643 1.2435997032727377 0.17099815761222092</stand>
        <channel-parameters>0.1149206027812954 1.3453271316739488 0.1448338612770057 0.07335674401461881 0.07739002951680167 1.0347325600992618 0.00020909041644622873</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="2.474192232529298" sigma-channel="1.8355634746030038" sigma-noise="0.3000860077708409" total="3.0953145373071225">
        <stand>2.3728886246912225e-06 9.550811230692339e-06 1.209930509283181 2.2984867659704236e-05 8.181419933600494e-21 1.245265398544319 1.7585136150750207 0.12099305092831801</stand>
        <channel-parameters>0.11100346089721526 0.9675485933452674 0.100810053880782 5.2925793280633056e-05 0.1434250774131396 1.3084032262489134 0.8235100457353093</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="2.9156412691446474" sigma-channel="1.5412799748094983" sigma-noise="0.2990159518136188" total="3.3114828265487324">
        <stand>1.7901572418570214e-06 1.1194810396545775e-09 0.00021179620546437594 2.6941296317608284e-09 7.212567573042541e-21 2.6377522430940568 1.2422669073440982 2.1179620546436232e-05</stand>
        <channel-parameters>0.08986127804837768 0.0001241616358901684 9.454060762086565e-06 0.14840256776938657 0.024110907525695568 0.9887807581919553 1.169263379311039</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="2.4732765468919777" sigma-channel="1.8186863557561967" sigma-noise="0.34422809656423803" total="3.089208623658153">
        <stand>2.4986586001365176e-06 9.556410406960387e-06 1.2105727919703595 2.2998342570098315e-05 1.1195627277558573e-20 1.2429643670162482 1.7584069806508986 0.12105727919703595</stand>
        <channel-parameters>0.09188934965130244 0.9587795133230517 0.08308130929644121 9.78369450574782e-06 0.12009406624205779 1.3024819800174123 0.8137160781253286</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="2.295695843698944" sigma-channel="1.7103913523602896" sigma-noise="0.3302689828720116" total="2.8817938139382524">
        <stand>4.988165632819307e-07 1.3498592646275533e-05 1.71002887109655 3.248555102521996e-05 8.504370720453146e-21 0.8778758745591398 1.2434277731425658 0.171002887109655</stand>
        <channel-parameters>0.1149206027812954 1.3451799387315404 0.1448338612770057 0.07335674401461881 0.07739002951680167 1.0345895062666806 0.000208107843609862</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="2.47394866754441" sigma-channel="1.8353732592066339" sigma-noise="0.3000860077708409" total="3.095007047215787">
        <stand>2.3728886246912225e-06 9.550811230692339e-06 1.209863429001122 2.2984867659704236e-05 8.504370720453146e-21 1.2451513650937016 1.7582982895465158 0.12098634290011213</stand>
        <channel-parameters>0.11100346089721526 0.967479372119216 0.100810053880782 5.2925793280633056e-05 0.1434250774131396 1.3082430155949987 0.8234219370133287</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="5.831822270795303" sigma-channel="3.0678601037372317" sigma-noise="0.2990159518136188" total="6.596311632547822">
        <stand>1.7901572418570203e-06 1.1194810396544927e-09 0.00021048114136921404 2.694129631760326e-09 4.306010491368681e-21 5.276007190304647 2.4847332012208505 2.1048114136918672e-05</stand>
        <channel-parameters>0.08986127804837771 0.00020002825210142385 9.454060762086563e-06 0.14840256776938648 0.02411090752569559 1.9777202178399056 2.338740816908634</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="4.946906352280707" sigma-channel="3.6253376854654826" sigma-noise="0.34422809656423803" total="6.1427557964121995">
        <stand>2.498658600136517e-06 9.556410406960386e-06 2.421246006242294 2.2998342570098315e-05 9.257922556442665e-21 2.4861576923656976 3.5170791633581255 0.24212460062422944</stand>
        <channel-parameters>0.09188934965130242 1.917671706275254 0.08308130929644121 9.783694505747822e-06 0.12009406624205786 2.6051603997118917 1.627568465842385</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="4.591545353833934" sigma-channel="3.4010540078378355" sigma-noise="0.3302689828720116" total="5.723507202895013">
        <stand>4.988165632819311e-07 1.3498592646275537e-05 3.4199868159467304 3.248555102521995e-05 7.104917310758325e-21 1.7559278301860348 2.487113441480389 0.3419986815946729</stand>
        <channel-parameters>0.11492060278129534 2.690580666876694 0.1448338612770057 0.07335674401461884 0.07739002951680168 2.069393593282233 0.0004176895464742637</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="4.9482626706694735" sigma-channel="3.653396940800982" sigma-noise="0.3000860077708409" total="6.15813805277657">
        <stand>2.3728886246912225e-06 9.55081123069234e-06 2.4198274554267734 2.2984867659704225e-05 9.903824130147969e-21 2.490473780363329 3.5169195673857887 0.24198274554267732</stand>
        <channel-parameters>0.11100346089721534 1.935062576077509 0.10081005388078203 5.2925793280633056e-05 0.14342507741313967 2.6167263471708697 1.646976037109628</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="5.8314624482241" sigma-channel="3.067683111025592" sigma-noise="0.2990159518136188" total="6.595911195138885">
        <stand>1.7901572418570203e-06 1.1194810396542501e-09 0.0003524903591483437 2.6941296317613305e-09 8.827321507305798e-21 5.275672054226959 2.4846002768657476 3.5249035914831636e-05</stand>
        <channel-parameters>0.08986127804837771 0.00023222493188746255 9.454060762086563e-06 0.14840256776938648 0.02411090752569559 1.977614416869242 2.338598111384262</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="4.946670861439291" sigma-channel="3.625163045700294" sigma-noise="0.34422809656423803" total="6.1424630810276595">
        <stand>2.498658600136517e-06 9.556410406960387e-06 2.421179088652606 2.2998342570098325e-05 8.827321507305798e-21 2.4860050534768963 3.5169023619872393 0.24211790886526055</stand>
        <channel-parameters>0.09188934965130242 1.9175965865224878 0.08308130929644121 9.783694505747822e-06 0.12009406624205786 2.6050294399271796 1.6274775927812328</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="4.591442891097022" sigma-channel="3.4008505211491635" sigma-noise="0.3302689828720116" total="5.7233040885884465">
        <stand>4.988165632819311e-07 1.3498592646275533e-05 3.420034078490789 3.248555102521995e-05 6.889616786189891e-21 1.7558104428075307 2.4869415113502176 0.3420034078490789</stand>
        <channel-parameters>0.11492060278129534 2.6904334739342843 0.1448338612770057 0.07335674401461884 0.07739002951680168 2.0692505394496514 0.0004167069736378959</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="4.948019128403511" sigma-channel="3.6532058071893827" sigma-noise="0.3000860077708409" total="6.1578289661851695">
        <stand>2.3728886246912225e-06 9.550811230692339e-06 2.419760421141831 2.298486765970423e-05 9.042622031874231e-21 2.4903597469127114 3.5167042418572843 0.24197604211418308</stand>
        <channel-parameters>0.11100346089721534 1.9349933548514577 0.10081005388078203 5.2925793280633056e-05 0.14342507741313967 2.6165661365169544 1.6468879283876476</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="1.124969486778291e-07" sigma-stand="1.8625556150087093e-07" bound="7.389177919445193e-10" sigma-canonical="5.812950229015865e-07" sigma-bias-instability="3.9325381757645873e-07" sigma-total="4.494388308660985e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="7.010882020211217e-07" sigma-stand="7.4668739420608375e-06" bound="5.98184311315315e-05" sigma-canonical="8.01139925443963e-06" sigma-bias-instability="1.3483644966349232e-06" sigma-total="7.6199618076094e-06"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.0256030582638534e-06" sigma-stand="1.1361127498775814e-05" bound="5.084632362390454e-08" sigma-canonical="1.265722424464341e-05" sigma-bias-instability="1.9724861221588793e-06" sigma-total="1.1576604907254526e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="6.551684574603784e-07" sigma-stand="6.6894148973053435e-06" bound="5.98184206954534e-05" sigma-canonical="3.700027577985692e-06" sigma-bias-instability="1.2600495730057782e-06" sigma-total="6.8385117022912024e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.7733205217394265e-08" sigma-stand="2.9568560912143202e-08" bound="4.414351680517825e-11" sigma-canonical="1.0257556646530203e-07" sigma-bias-instability="6.22066968516446e-08" sigma-total="7.112270730849435e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.8413232362091602e-08" sigma-stand="3.728955491857067e-08" bound="7.36085440631538e-11" sigma-canonical="1.0257555582466514e-07" sigma-bias-instability="6.447853193047121e-08" sigma-total="7.672704289853916e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7464350800327844e-08" sigma-stand="3.524920260353582e-08" bound="6.526913499097809e-11" sigma-canonical="1.025755565662236e-07" sigma-bias-instability="6.092952967183653e-08" sigma-total="7.252528813519625e-08"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="1.129384055785718e-07" sigma-stand="2.091654345129854e-07" bound="8.898117245007835e-10" sigma-canonical="6.063328149616615e-07" sigma-bias-instability="3.9303841872218184e-07" sigma-total="4.593304486328652e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="7.279269565793016e-07" sigma-stand="7.762477000080601e-06" bound="8.900087879193696e-05" sigma-canonical="8.001323829684668e-06" sigma-bias-instability="1.393745887117197e-06" sigma-total="7.920129697722836e-06"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="6.747018415583282e-07" sigma-stand="1.0674257031256782e-05" bound="6.668451397983841e-08" sigma-canonical="1.153726856465678e-05" sigma-bias-instability="1.2918369242832383e-06" sigma-total="1.077329236507014e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="6.875059692963512e-07" sigma-stand="6.565810884784105e-06" bound="9.554191832119713e-08" sigma-canonical="1.153726454015426e-05" sigma-bias-instability="1.316352705652416e-06" sigma-total="6.731665579798656e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.821388503769693e-08" sigma-stand="3.122819731036566e-08" bound="1.2136695769144884e-10" sigma-canonical="1.0699375492863055e-07" sigma-bias-instability="6.366995540287862e-08" sigma-total="7.321754664304259e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.780246135178597e-08" sigma-stand="3.828776043806845e-08" bound="7.470299897828855e-11" sigma-canonical="1.069937488662716e-07" sigma-bias-instability="6.217196013369681e-08" sigma-total="7.515472610828101e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7815204532143403e-08" sigma-stand="3.86146131589525e-08" bound="6.253258345609582e-11" sigma-canonical="1.0699374880057296e-07" sigma-bias-instability="6.170485470914508e-08" sigma-total="7.493970213854838e-08"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="1.1159884000260867e-07" sigma-stand="1.875110482199867e-07" bound="4.3521061792193656e-10" sigma-canonical="7.495593583250264e-07" sigma-bias-instability="5.316668564697635e-07" sigma-total="5.747036980592051e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="6.499246373086644e-07" sigma-stand="7.65275849455705e-06" bound="5.936331309039743e-05" sigma-canonical="8.034590762145198e-06" sigma-bias-instability="1.7035126162755783e-06" sigma-total="7.8669606484338e-06"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.0167244106626245e-06" sigma-stand="1.1760684959611006e-05" bound="3.296612356395326e-08" sigma-canonical="1.2683658920308958e-05" sigma-bias-instability="2.664928753085322e-06" sigma-total="1.2101623217795151e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="6.955010276748159e-07" sigma-stand="4.501715924713176e-06" bound="5.936329526977795e-05" sigma-canonical="3.7475848501431374e-06" sigma-bias-instability="1.8229725482855504e-06" sigma-total="4.90636289506959e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.7604040008255497e-08" sigma-stand="2.980150998495035e-08" bound="5.852168965560744e-11" sigma-canonical="1.3226756268127977e-07" sigma-bias-instability="8.347065152880128e-08" sigma-total="9.036250266918203e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7326639464174536e-08" sigma-stand="3.451939041093607e-08" bound="6.155209955998844e-11" sigma-canonical="1.3226755499108215e-07" sigma-bias-instability="8.306491077913174e-08" sigma-total="9.160556834717657e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.8252649501287302e-08" sigma-stand="3.745337130484624e-08" bound="6.36305657038904e-11" sigma-canonical="1.3226755441111938e-07" sigma-bias-instability="8.71244492989011e-08" sigma-total="9.657424036228451e-08"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="1.1167566443642938e-07" sigma-stand="2.0917227602615334e-07" bound="1.3063728895859611e-09" sigma-canonical="7.010384919951298e-07" sigma-bias-instability="5.016183842508893e-07" sigma-total="5.548382633738882e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="7.196877054017035e-07" sigma-stand="7.763076429590204e-06" bound="8.87847682004029e-05" sigma-canonical="8.005991362091099e-06" sigma-bias-instability="1.778530954885634e-06" sigma-total="7.996654200504843e-06"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="6.671558761261656e-07" sigma-stand="1.067445353064234e-05" bound="8.789204556918901e-08" sigma-canonical="1.1540506923069366e-05" sigma-bias-instability="1.64871148074806e-06" sigma-total="1.0821612850570974e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="6.799275886081315e-07" sigma-stand="6.560371592957848e-06" bound="4.2545452086602806e-08" sigma-canonical="1.1540505171055408e-05" sigma-bias-instability="1.680273619400953e-06" sigma-total="6.806180749840069e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8009226452522576e-08" sigma-stand="3.123114658369435e-08" bound="6.345589667720909e-11" sigma-canonical="1.237055571805037e-07" sigma-bias-instability="8.125481721537523e-08" sigma-total="8.889354349475828e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7604010493773734e-08" sigma-stand="3.828890626741648e-08" bound="1.0347071009017682e-10" sigma-canonical="1.2370555200010977e-07" sigma-bias-instability="7.934991386247196e-08" sigma-total="8.984625956934223e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7616457599455428e-08" sigma-stand="3.861552788717144e-08" bound="9.384518142189233e-11" sigma-canonical="1.2370555200897413e-07" sigma-bias-instability="7.875343828670222e-08" sigma-total="8.94628560595722e-08"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9564485419022216e-05" current="1e-10" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.003333332181604042" current="1e-05" limiting-channel="G3" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.39413182372871813" current="4.84813681109536e-06" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.0048255495710687385" current="1.454441043328608e-05" limiting-channel="G1" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.002908876843689285" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333173315658327" current="1e-06" limiting-channel="G3" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
