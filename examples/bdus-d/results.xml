<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="6cd9237827d416b44e6a80dd1905b492e0cba42f770debf66f4ae3d766281f5d" test-date="2026-11-20">
    <service-file path="service.xml" sha256="776f1c2c2999bde111676e9e64e2895f033761fe098bdabb60bec0a311dee7ea"/>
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
        <physical-parameter name="delta_1" value="-0.00029539460270926334" sigma="1.4245393698410589e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.0003004355381025764" sigma="1.5765217252536133e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="3.686258439938175e-07" sigma="6.475564836222906e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.195276330339906e-07" sigma="6.712948832533694e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.806842302593003e-07" sigma="6.345442524216166e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="0.0004250055441525902" sigma="2.2300990447528323e-06" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7851028139521605" sigma="1.4246160289151668e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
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
        <physical-parameter name="delta_1" value="0.0005367471909985837" sigma="1.4860332689644688e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.00037462843695628637" sigma="1.458357269519975e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-6.81297316122278e-07" sigma="6.623632241859977e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="4.194952447612144e-07" sigma="6.468566776092793e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="2.83111216125807e-07" sigma="6.424243081478782e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57042169835794" sigma="1.4583572695199753e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5713330739482299" sigma="1.4860331845756063e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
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
        <physical-parameter name="delta_1" value="0.00038740546194106353" sigma="1.521807317650008e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="0.00019641425358462534" sigma="1.5736146575443002e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="4.928876219795113e-07" sigma="6.426631560611763e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="2.9691947600268996e-07" sigma="6.389854450929859e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-3.833407299912732e-07" sigma="6.704366032028735e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="3.141870317718883" sigma="2.224614776391067e-06" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7857855881337259" sigma="1.5217711398833885e-06" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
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
        <physical-parameter name="delta_1" value="-0.00023959886244575958" sigma="1.4854063887794894e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-0.0004949726270973064" sigma="1.4575044313440223e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-3.565816965197776e-07" sigma="6.621974455462426e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.827054295852147e-07" sigma="6.466945720218389e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="4.7417008381834654e-07" sigma="6.422615260715727e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.5703013541677993" sigma="1.4575044313440223e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.5705567279618013" sigma="1.485406195095318e-06" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.00013977913261738014" sigma-channel="0.15163869924889148" sigma-noise="0.2990159518136188" total="0.33526833147063867">
        <stand>7.651089236081011e-07 1.1693936518358548e-05 0.0 2.811679739267541e-05 8.435320757945492e-05 6.617696592320302e-05 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 7.796213418702435e-05 0.08988897336886871 0.06585221105322166 0.06224708599978397 8.712059842313943e-05 8.140852755291915e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00016699880928859712" sigma-channel="0.1507281152799671" sigma-noise="0.34422809656423803" total="0.37578181846477315">
        <stand>1.989237158272112e-06 1.1248395884821644e-05 0.0 5.8485313686084405e-05 4.472841988970333e-08 0.0001560050733506219 4.472841988970333e-08 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00010709692910768184 6.981027137056682e-05 0.08981446268331975 0.08919903830675356 4.5184738582903775e-08 9.213130078146383e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00014204246449538909" sigma-channel="0.15136821094058744" sigma-noise="0.3302689828720116" total="0.3633042203260637">
        <stand>1.2204331998208919e-06 1.1681762448311986e-05 0.0 2.812998641841983e-05 8.442090945970157e-05 7.06613943035595e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 8.799210482020533e-05 0.08915948875043112 0.06273305393878774 0.0658207960657089 9.102956306196566e-05 5.007112794881227e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.0001756019653474679" sigma-channel="0.15070061226364584" sigma-noise="0.3000860077708409" total="0.33580100868301327">
        <stand>3.0742522461906873e-07 1.1262017542877031e-05 0.0 5.8458481695228865e-05 5.9100916286585214e-08 0.00016520206299117603 5.9100916286585214e-08 0.0</stand>
        <channel-parameters>0.08181315400749889 0.000100313706905237 3.115701017006115e-05 0.08979820793692118 0.08918264230077867 5.970462788441622e-08 9.745742240370175e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="7.189315645895508e-05" sigma-channel="0.1516386918206838" sigma-noise="0.2990159518136188" total="0.3352683066809606">
        <stand>7.651089236081011e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.5850583046888e-08 1.8226091347511984e-05 3.5850583046888e-08 0.0</stand>
        <channel-parameters>0.08187205790184236 1.896992332138585e-05 0.08988897336886871 0.06585221105322166 0.06224708599978397 3.7026739569107465e-08 0.0001329765941330507</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.00022985091303357093" sigma-channel="0.15072812688621484" sigma-noise="0.34422809656423803" total="0.37578185630802813">
        <stand>1.989237158272112e-06 1.3093546323842984e-08 0.0 5.40778878022554e-10 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.08182807441522186 2.0693409316748752e-05 6.981027137056682e-05 0.08981446268331975 0.08919903830675356 0.00012061213728496294 9.209344076192509e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="2.7380033014285162e-05" sigma-channel="0.15136822414253737" sigma-noise="0.3302689828720116" total="0.3633041990908511">
        <stand>1.2204331998208919e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.3440658904515285e-08 1.3694130240491043e-05 2.3440658904515285e-08 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00014892397398120919 0.08915948875043112 0.06273305393878774 0.0658207960657089 2.5275644998602743e-08 1.8827381919264603e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.00023625225764113624" sigma-channel="0.15070062780106494" sigma-noise="0.3000860077708409" total="0.3358010528491618">
        <stand>3.0742522461906873e-07 1.6098795074001229e-09 0.0 3.847629606663021e-08 0.00011940238353509269 0.00016523067166699184 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.08181315400749889 1.3887591003177928e-05 3.115701017006115e-05 0.08979820793692118 0.08918264230077867 0.00012062207027225354 9.74743089093685e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00016029153057186892" sigma-channel="0.15163869924665882" sigma-noise="0.2990159518136188" total="0.3352683406490953">
        <stand>7.651089236081011e-07 1.168717605305595e-05 0.0 2.8151907454467935e-05 8.435320757945492e-05 0.000102629148618227 8.435320757945492e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 7.791201145308685e-05 0.08988897336886871 0.06585221105322166 0.06224708599978397 8.712059842313943e-05 8.145234236241587e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0001668653137140423" sigma-channel="0.150728091480903" sigma-noise="0.34422809656423803" total="0.37578180885953855">
        <stand>1.989237158272112e-06 1.1266148388544821e-05 0.0 5.8442590723725524e-05 4.4728419889688706e-08 0.00015587690446354526 4.4728419889688706e-08 0.0</stand>
        <channel-parameters>0.08182807441522186 6.56453962837992e-05 6.981027137056682e-05 0.08981446268331975 0.08919903830675356 4.5184738582889005e-08 9.205560909864449e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00015746611117225382" sigma-channel="0.15136821095451888" sigma-noise="0.3302689828720116" total="0.36330422668950746">
        <stand>1.2204331998208919e-06 1.168618273238343e-05 0.0 2.8107029944280522e-05 8.442090945970157e-05 9.804965478454158e-05 8.442090945970157e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 8.802593261707775e-05 0.08915948875043112 0.06273305393878774 0.0658207960657089 9.102956306196566e-05 5.005378222958892e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00017566163545610202" sigma-channel="0.15070059631540064" sigma-noise="0.3000860077708409" total="0.33580100155697673">
        <stand>3.0742522461906873e-07 1.125409244287002e-05 0.0 5.847755414577272e-05 5.910091628657059e-08 0.00016525928034280763 5.910091628657059e-08 0.0</stand>
        <channel-parameters>0.08181315400749889 7.245301009610836e-05 3.115701017006115e-05 0.08979820793692118 0.08918264230077867 5.970462788440145e-08 9.749117870658796e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="2.98687065013299e-05" sigma-channel="0.15163869707397173" sigma-noise="0.2990159518136188" total="0.3352683026792658">
        <stand>7.651089236081011e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.585058304689833e-08 1.8226091347512004e-05 3.585058304689833e-08 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00013690422231872536 0.08988897336886871 0.06585221105322166 0.06224708599978397 3.702673956911814e-08 2.9884275782284305e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.00022985091677887642" sigma-channel="0.15072812689513063" sigma-noise="0.34422809656423803" total="0.37578185631160654">
        <stand>1.989237158272112e-06 4.658957399335336e-09 0.0 4.326374123689449e-08 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.08182807441522186 2.075812350713387e-05 6.981027137056682e-05 0.08981446268331975 0.08919903830675356 0.00012061213728496294 9.209346911818322e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="7.090257074963932e-05" sigma-channel="0.15136817396870939" sigma-noise="0.3302689828720116" total="0.3633041840732214">
        <stand>1.2204331998208919e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904525624e-08 1.3694130240491062e-05 2.3440658904525624e-08 0.0</stand>
        <channel-parameters>0.0818235238901119 2.7094063456073883e-05 0.08915948875043112 0.06273305393878774 0.0658207960657089 2.527564499861389e-08 8.12975282591366e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.00023625225549175566" sigma-channel="0.15070062780895888" sigma-noise="0.3000860077708409" total="0.3358010528527029">
        <stand>3.0742522461906873e-07 9.534979514411194e-09 0.0 1.9403845522765147e-08 0.00011940238353509269 0.00016523067166699184 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.08181315400749889 1.39731058059507e-05 3.115701017006115e-05 0.08979820793692118 0.08918264230077867 0.00012062207027225354 9.74742922009212e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0001397791326173801" sigma-channel="0.15163871423853834" sigma-noise="0.2990159518136188" total="0.3352683382503146">
        <stand>7.651089236081007e-07 1.1693936518358548e-05 0.0 2.8116797392675408e-05 8.435320757945492e-05 6.617696592320302e-05 8.435320757945491e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00010307335103773131 0.08988897336886871 0.06585221105322167 0.06224708599978396 8.712059842313942e-05 8.140852755291915e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00016699880928859717" sigma-channel="0.15072810179666463" sigma-noise="0.34422809656423803" total="0.375781813056548">
        <stand>1.9892371582721126e-06 1.1248395884821644e-05 0.0 5.848531368608441e-05 4.472841988970333e-08 0.00015600507335062196 4.472841988970299e-08 0.0</stand>
        <channel-parameters>0.08182807441522186 8.605304684481016e-05 6.981027137058274e-05 0.08981446268331975 0.08919903830675356 4.518473858290344e-08 9.213130078146384e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00014204246449538906" sigma-channel="0.1513682206661175" sigma-noise="0.3302689828720116" total="0.36330422437813914">
        <stand>1.2204331998208914e-06 1.168176244831199e-05 0.0 2.8129986418419827e-05 8.442090945970157e-05 7.066139430355948e-05 8.442090945970154e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00010337738039436081 0.08915948875043112 0.06273305393878774 0.06582079606570893 9.102956306196564e-05 5.007112794881229e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.00017560196534746793" sigma-channel="0.1507005948284453" sigma-noise="0.3000860077708409" total="0.3358010008584529">
        <stand>3.074252246190685e-07 1.126201754287703e-05 0.0 5.845848169522887e-05 5.9100916286585214e-08 0.00016520206299117606 5.910091628658782e-08 0.0</stand>
        <channel-parameters>0.08181315400749889 6.933865662787869e-05 3.1157010170045226e-05 0.08979820793692118 0.08918264230077867 5.970462788441885e-08 9.745742240370176e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="2.98687065013299e-05" sigma-channel="0.15163872182436847" sigma-noise="0.2990159518136188" total="0.335268313873638">
        <stand>7.651089236081007e-07 1.9643940645707683e-05 0.0 1.3171061307618856e-05 3.5850583046888e-08 1.8226091347512e-05 3.5850583046894004e-08 0.0</stand>
        <channel-parameters>0.08187205790184236 0.0001620154391694323 0.08988897336886871 0.06585221105322167 0.06224708599978396 3.7026739569113666e-08 2.9884275782284305e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.00022985091677887642" sigma-channel="0.15072812546600775" sigma-noise="0.34422809656423803" total="0.3757818557383777">
        <stand>1.9892371582721126e-06 4.658957399334603e-09 0.0 4.326374123691368e-08 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.08182807441522186 2.857587557377902e-07 6.981027137058274e-05 0.08981446268331975 0.08919903830675356 0.00012061213728496294 9.209346911818322e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="7.090257074963932e-05" sigma-channel="0.15136817750447892" sigma-noise="0.3302689828720116" total="0.3633041855463753">
        <stand>1.2204331998208914e-06 3.7242048444518523e-06 0.0 6.945707363556597e-05 2.3440658904494618e-08 1.3694130240491057e-05 2.3440658904521505e-08 0.0</stand>
        <channel-parameters>0.0818235238901119 4.247933903022935e-05 0.08915948875043112 0.06273305393878774 0.06582079606570893 2.527564499860945e-08 8.12975282591366e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.00023625225549175566" sigma-channel="0.15070062812023305" sigma-noise="0.3000860077708409" total="0.3358010529923963">
        <stand>3.074252246190685e-07 9.534979514411927e-09 0.0 1.9403845522784347e-08 0.00011940238353509269 0.00016523067166699184 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.08181315400749889 1.7001944471407592e-05 3.1157010170045226e-05 0.08979820793692118 0.08918264230077867 0.00012062207027225354 9.74742922009212e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00016029153057186892" sigma-channel="0.1516387142280054" sigma-noise="0.2990159518136188" total="0.3352683474250169">
        <stand>7.651089236081007e-07 1.1687176053055946e-05 0.0 2.8151907454467928e-05 8.435320757945492e-05 0.00010262914861822701 8.435320757945495e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 0.0001030232283037938 0.08988897336886871 0.06585221105322167 0.06224708599978396 8.712059842313946e-05 8.145234236241583e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0001668653137140423" sigma-channel="0.1507281021149952" sigma-noise="0.34422809656423803" total="0.37578181312492986">
        <stand>1.9892371582721126e-06 1.1266148388544825e-05 0.0 5.8442590723725524e-05 4.4728419889717955e-08 0.00015587690446354526 4.4728419889718306e-08 0.0</stand>
        <channel-parameters>0.08182807441522186 8.668927854667089e-05 6.981027137058274e-05 0.08981446268331975 0.08919903830675356 4.51847385829189e-08 9.205560909864447e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00015746611117225384" sigma-channel="0.15136822068348726" sigma-noise="0.3302689828720116" total="0.36330423074301543">
        <stand>1.2204331998208914e-06 1.168618273238343e-05 0.0 2.810702994428054e-05 8.442090945970157e-05 9.80496547845416e-05 8.442090945970158e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00010341120819123316 0.08915948875043112 0.06273305393878774 0.06582079606570893 9.102956306196568e-05 5.0053782229588933e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.000175661635456102" sigma-channel="0.15070061439072618" sigma-noise="0.3000860077708409" total="0.3358010096688122">
        <stand>3.074252246190685e-07 1.1254092442870022e-05 0.0 5.8477554145772715e-05 5.910091628659983e-08 0.0001652592803428076 5.910091628659723e-08 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00010342806037346667 3.1157010170045226e-05 0.08979820793692118 0.08918264230077867 5.970462788442837e-08 9.749117870658794e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="7.189315645895508e-05" sigma-channel="0.15163869704128047" sigma-noise="0.2990159518136188" total="0.33526830904218724">
        <stand>7.651089236081007e-07 3.737171925706814e-06 0.0 6.94397661547622e-05 3.585058304687768e-08 1.822609134751202e-05 3.585058304685101e-08 0.0</stand>
        <channel-parameters>0.08187205790184236 4.40811401720928e-05 0.08988897336886871 0.06585221105322167 0.06224708599978396 3.702673956906926e-08 0.0001329765941330507</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.00022985091303357093" sigma-channel="0.150728125466127" sigma-noise="0.34422809656423803" total="0.3757818557384232">
        <stand>1.9892371582721126e-06 1.3093546323847765e-08 0.0 5.407788780320013e-10 0.00011939408060042542 0.00015594098890708358 0.00011939408060042542 0.0</stand>
        <channel-parameters>0.08182807441522186 3.50472946122945e-07 6.981027137058274e-05 0.08981446268331975 0.08919903830675356 0.00012061213728496294 9.209344076192509e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="2.738003301428518e-05" sigma-channel="0.15136824006126548" sigma-noise="0.3302689828720116" total="0.36330420572328115">
        <stand>1.2204331998208914e-06 1.9643740336243565e-05 0.0 1.3220057272865612e-05 2.344065890448428e-08 1.3694130240491077e-05 2.3440658904478048e-08 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00016430924955536467 0.08915948875043112 0.06273305393878774 0.06582079606570893 2.5275644998562592e-08 1.8827381919264603e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.00023625225764113624" sigma-channel="0.15070062812991586" sigma-noise="0.3000860077708409" total="0.3358010529967433">
        <stand>3.074252246190685e-07 1.6098795074049058e-09 0.0 3.8476296066639664e-08 0.00011940238353509269 0.00016523067166699184 0.00011940238353509269 0.0</stand>
        <channel-parameters>0.08181315400749889 1.7087459274180404e-05 3.1157010170045226e-05 0.08979820793692118 0.08918264230077867 0.00012062207027225354 9.74743089093685e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.411178551577432e-05" sigma-channel="0.1516374419897244" sigma-noise="0.2990159518136188" total="0.33526773805464305">
        <stand>1.3186212108923668e-06 1.9641736192799624e-05 0.0 1.3212087875223348e-05 3.5850583046888e-08 4.509764752229359e-05 1.8226091347511997e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00016476104148762391 0.08983588361459889 0.06585152334996183 0.062321285101349516 1.882403800251918e-05 2.754177167742e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0001969019644060387" sigma-channel="0.15072814783768818" sigma-noise="0.34422809656423803" total="0.37578184600270664">
        <stand>3.848291369724828e-07 1.5296474410763365e-10 0.0 4.628983843075477e-08 0.00011939408060042542 1.4060399958026777e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.08182807441522186 8.533605139214848e-06 4.8724822407317434e-05 0.08981448737837121 0.08919902696016907 0.00015753189662190867 7.050650423126272e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.000228338421114375" sigma-channel="0.15136763761349076" sigma-noise="0.3302689828720116" total="0.36330402544210366">
        <stand>1.5676717442356598e-06 3.7394261499758883e-06 0.0 6.94468514373829e-05 2.3440658904515285e-08 0.0002170520645543435 1.369413024049104e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 2.8999018301919965e-05 0.08922859727275902 0.0626598374212711 0.0657956483339217 1.4766136734177238e-05 8.03698081184689e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.00020389198309277048" sigma-channel="0.15070065989576473" sigma-noise="0.3000860077708409" total="0.3358010460448283">
        <stand>2.990965804977571e-06 1.0883407287583089e-08 0.0 5.691434577570013e-09 0.00011940238353509269 2.21149018275917e-06 0.00016523067166699184 0.0</stand>
        <channel-parameters>0.08181315400749889 3.0849729953729307e-05 6.436536460679925e-05 0.08979818886467872 0.08918264451248238 0.0001669184910625333 7.044401496357882e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00017082781127086626" sigma-channel="0.15163742170830374" sigma-noise="0.2990159518136188" total="0.33526776803547254">
        <stand>1.3186212108923668e-06 1.1687031903284808e-05 0.0 2.810018082892204e-05 8.440305727071502e-05 0.0001294508551017485 6.612711623194293e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00010578410590576249 0.08983588361459889 0.06585152334996183 0.062321285101349516 6.829656042062025e-05 7.907940364048474e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.00016746912304987374" sigma-channel="0.15072815118040206" sigma-noise="0.34422809656423803" total="0.37578183307393626">
        <stand>3.848291369724828e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353832595e-08 1.4105128377916473e-05 0.0001558962604871939 0.0</stand>
        <channel-parameters>0.08182807441522186 7.78839170399379e-05 4.8724822407317434e-05 0.08981448737837121 0.08919902696016907 0.00015748671188332578 3.4725203705229616e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00018778686280444338" sigma-channel="0.1513676844075628" sigma-noise="0.3302689828720116" total="0.36330402171477055">
        <stand>1.5676717442356598e-06 1.1695239110924351e-05 0.0 2.8128824916164198e-05 8.435552454405053e-05 0.00013263115509464196 9.81150397001926e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 8.988370816531593e-05 0.08922859727275902 0.0626598374212711 0.0657956483339217 0.00010579569979614288 4.911919474168386e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00017560854556834793" sigma-channel="0.15070065043227784" sigma-noise="0.3000860077708409" total="0.33580102581575605">
        <stand>2.990965804977571e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.860867581577954e-08 2.1523892664725925e-06 0.00016517157075070525 0.0</stand>
        <channel-parameters>0.08181315400749889 5.5512931192116295e-05 6.436536460679925e-05 0.08979818886467872 0.08918264451248238 0.00016685878643464888 1.624961688897092e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0002255724962317377" sigma-channel="0.15163741340455705" sigma-noise="0.2990159518136188" total="0.33526779664319084">
        <stand>1.3186212108923668e-06 3.7255671484673943e-06 0.0 6.944755959485998e-05 3.585058304689834e-08 0.00021380406268120346 1.8226091347511987e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 4.675704758996358e-05 0.08983588361459889 0.06585152334996183 0.062321285101349516 1.882403800251917e-05 0.00013057322079405278</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.00019690836819610252" sigma-channel="0.15072814783538696" sigma-noise="0.34422809656423803" total="0.37578184600513914">
        <stand>3.848291369724828e-07 1.2237584299966524e-08 0.0 1.6470891837631246e-08 0.00011939408060042542 1.4149856797806168e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.08182807441522186 8.440886172390372e-06 4.8724822407317434e-05 0.08981448737837121 0.08919902696016907 0.00015753189662190867 7.051274550667165e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.5439654425688644e-05" sigma-channel="0.15136768960388217" sigma-noise="0.3302689828720116" total="0.363303979577551">
        <stand>1.5676717442356598e-06 1.9646631787801367e-05 0.0 1.316624513091521e-05 2.3440658904504955e-08 4.821024563494037e-05 1.369413024049105e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00015073457023183945 0.08922859727275902 0.0626598374212711 0.0657956483339217 1.4766136734177251e-05 1.7851235645675467e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.00020389073777978047" sigma-channel="0.15070065990365666" sigma-noise="0.3000860077708409" total="0.3358010460476139">
        <stand>2.990965804977571e-06 5.488572845058291e-09 0.0 3.370917628014143e-08 0.00011940238353509269 2.093288350186014e-06 0.00016523067166699184 0.0</stand>
        <channel-parameters>0.08181315400749889 3.089112466338345e-05 6.436536460679925e-05 0.08979818886467872 0.08918264451248238 0.0001669184910625333 7.04427578944706e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00018797253689790277" sigma-channel="0.1516374432805372" sigma-noise="0.2990159518136188" total="0.33526778696638476">
        <stand>1.3186212108923668e-06 1.1680271437982209e-05 0.0 2.813529089071458e-05 8.440305727071502e-05 0.00012945085510174853 0.00010257929892696694 0.0</stand>
        <channel-parameters>0.08187205790184236 0.000105733983171825 0.08983588361459889 0.06585152334996183 0.062321285101349516 0.00010594463642565862 7.903558883098803e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0001675619731639162" sigma-channel="0.15072816100167832" sigma-noise="0.34422809656423803" total="0.3757818370546947">
        <stand>3.848291369724828e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353834059e-08 1.4105128377916473e-05 0.0001559857173269733 0.0</stand>
        <channel-parameters>0.08182807441522186 9.485840835154315e-05 4.8724822407317434e-05 0.08981448737837121 0.08919902696016907 0.00015757708136049159 4.09664791141442e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.0001750451677612131" sigma-channel="0.1513676666217192" sigma-noise="0.3302689828720116" total="0.363304007941872">
        <stand>1.5676717442356598e-06 1.169081882685291e-05 0.0 2.8151781390303507e-05 8.435552454405053e-05 0.00013263115509464193 7.072677921921053e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 8.984988036844352e-05 0.08922859727275902 0.0626598374212711 0.0657956483339217 7.62634263277884e-05 4.910184902246051e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.0001757317874800836" sigma-channel="0.1507006859551065" sigma-noise="0.3000860077708409" total="0.3358010418221509">
        <stand>2.990965804977571e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815764922e-08 2.1523892664725925e-06 0.0001652897725832784 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00011725378580922906 6.436536460679925e-05 0.08979818886467872 0.08918264451248238 0.0001669781956904177 1.7506685997203297e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.00022557249623173767" sigma-channel="0.15163740774078482" sigma-noise="0.2990159518136188" total="0.33526779408153784">
        <stand>1.318621210892367e-06 3.7255671484673943e-06 0.0 6.944755959485995e-05 3.5850583046877666e-08 0.00021380406268120344 1.822609134751198e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 2.1645830739256645e-05 0.08983588361459889 0.06585152334996183 0.062321285101349516 1.8824038002519166e-05 0.00013057322079405276</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.00019690836819610252" sigma-channel="0.15072814812593305" sigma-noise="0.34422809656423803" total="0.37578184612167875">
        <stand>3.848291369724827e-07 1.223758429996717e-08 0.0 1.6470891837619216e-08 0.00011939408060042542 1.4149856797806182e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.08182807441522186 1.2602996090481296e-05 4.872482240733336e-05 0.08981448737837121 0.08919902696016907 0.00015753189662190867 7.051274550667162e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.543965442568868e-05" sigma-channel="0.15136770570669864" sigma-noise="0.3302689828720116" total="0.36330398628666066">
        <stand>1.5676717442356596e-06 1.9646631787801367e-05 0.0 1.3166245130915218e-05 2.344065890450495e-08 4.82102456349404e-05 1.3694130240491053e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00016611984580599493 0.08922859727275902 0.0626598374212711 0.0657956483339217 1.4766136734177253e-05 1.7851235645675477e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.00020389073777978047" sigma-channel="0.15070065673759703" sigma-noise="0.3000860077708409" total="0.335801044626751">
        <stand>2.990965804977571e-06 5.488572845058937e-09 0.0 3.370917628015346e-08 0.00011940238353509269 2.0932883501859972e-06 0.00016523067166699184 0.0</stand>
        <channel-parameters>0.08181315400749889 8.39256139748497e-08 6.436536460681517e-05 0.08979818886467872 0.08918264451248238 0.0001669184910625333 7.044275789447059e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.0001708278112708663" sigma-channel="0.15163740626962702" sigma-noise="0.2990159518136188" total="0.3352677610527523">
        <stand>1.318621210892367e-06 1.1687031903284812e-05 0.0 2.8100180828922063e-05 8.440305727071501e-05 0.0001294508551017485 6.612711623194296e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 8.067288905505554e-05 0.08983588361459889 0.06585152334996183 0.062321285101349516 6.829656042062028e-05 7.907940364048474e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.00016746912304987374" sigma-channel="0.15072816352316867" sigma-noise="0.34422809656423803" total="0.3757818380246877">
        <stand>3.848291369724827e-07 1.1263467411205271e-05 0.0 5.84490427316084e-05 6.408444353831135e-08 1.4105128377916473e-05 0.0001558962604871939 0.0</stand>
        <channel-parameters>0.08182807441522186 9.892779930280959e-05 4.872482240733336e-05 0.08981448737837121 0.08919902696016907 0.00015748671188332578 3.4725203705231244e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.0001877868628044434" sigma-channel="0.15136769432539254" sigma-noise="0.3302689828720116" total="0.36330402584695426">
        <stand>1.5676717442356596e-06 1.169523911092435e-05 0.0 2.8128824916164198e-05 8.435552454405056e-05 0.00013263115509464196 9.811503970019264e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00010526898373947138 0.08922859727275902 0.0626598374212711 0.0657956483339217 0.00010579569979614292 4.9119194741683874e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00017560854556834793" sigma-channel="0.15070066502572912" sigma-noise="0.3000860077708409" total="0.33580103236499953">
        <stand>2.990965804977571e-06 1.1266240982939848e-05 0.0 5.844831761507193e-05 2.8608675815794158e-08 2.15238926647259e-06 0.00016517157075070525 0.0</stand>
        <channel-parameters>0.08181315400749889 8.648798146947462e-05 6.436536460681517e-05 0.08979818886467872 0.08918264451248238 0.00016685878643464888 1.6249616888967454e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.4111785515774284e-05" sigma-channel="0.15163741678444592" sigma-noise="0.2990159518136188" total="0.3352677266546088">
        <stand>1.318621210892367e-06 1.9641736192799624e-05 0.0 1.3212087875223338e-05 3.585058304686733e-08 4.509764752229356e-05 1.822609134751197e-05 0.0</stand>
        <channel-parameters>0.08187205790184236 0.00013964982463691698 0.08983588361459889 0.06585152334996183 0.062321285101349516 1.8824038002519153e-05 2.7541771677419982e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0001969019644060387" sigma-channel="0.15072814811528934" sigma-noise="0.34422809656423803" total="0.375781846114054">
        <stand>3.848291369724827e-07 1.5296474411103784e-10 0.0 4.6289838430752485e-08 0.00011939408060042542 1.4060399958026761e-05 0.00015594098890708358 0.0</stand>
        <channel-parameters>0.08182807441522186 1.251027712365684e-05 4.872482240733336e-05 0.08981448737837121 0.08919902696016907 0.00015753189662190867 7.050650423126275e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.00022833842111437503" sigma-channel="0.1513676413428958" sigma-noise="0.3302689828720116" total="0.3633040269959297">
        <stand>1.5676717442356596e-06 3.7394261499758883e-06 0.0 6.944685143738293e-05 2.3440658904515278e-08 0.00021705206455434353 1.3694130240491063e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 4.4384293876075405e-05 0.08922859727275902 0.0626598374212711 0.0657956483339217 1.4766136734177267e-05 8.036980811846891e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.00020389198309277048" sigma-channel="0.15070065673821337" sigma-noise="0.3000860077708409" total="0.33580104462778365">
        <stand>2.990965804977571e-06 1.0883407287586492e-08 0.0 5.691434577567734e-09 0.00011940238353509269 2.211490182759182e-06 0.00016523067166699184 0.0</stand>
        <channel-parameters>0.08181315400749889 1.2532032362901463e-07 6.436536460681517e-05 0.08979818886467872 0.08918264451248238 0.0001669184910625333 7.044401496357883e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00018797253689790275" sigma-channel="0.151637427850163" sigma-noise="0.2990159518136188" total="0.335267779987419">
        <stand>1.318621210892367e-06 1.1680271437982212e-05 0.0 2.813529089071456e-05 8.440305727071501e-05 0.0001294508551017485 0.00010257929892696691 0.0</stand>
        <channel-parameters>0.08187205790184236 8.062276632111807e-05 0.08983588361459889 0.06585152334996183 0.062321285101349516 0.0001059446364256586 7.903558883098802e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0001675619731639162" sigma-channel="0.15072814922705874" sigma-noise="0.34422809656423803" total="0.37578183233183016">
        <stand>3.848291369724827e-07 1.1251076862161195e-05 0.0 5.8478861678201534e-05 6.408444353829673e-08 1.4105128377916473e-05 0.0001559857173269733 0.0</stand>
        <channel-parameters>0.08182807441522186 7.381452608867145e-05 4.872482240733336e-05 0.08981448737837121 0.08919902696016907 0.00015757708136049159 4.096647911410803e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00017504516776121313" sigma-channel="0.15136767653611177" sigma-noise="0.3302689828720116" total="0.3633040120726233">
        <stand>1.5676717442356596e-06 1.1690818826852905e-05 0.0 2.8151781390303507e-05 8.435552454405056e-05 0.000132631155094642 7.07267792192105e-05 0.0</stand>
        <channel-parameters>0.0818235238901119 0.00010523515594259895 0.08922859727275902 0.0626598374212711 0.0657956483339217 7.626342632778839e-05 4.910184902246053e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.0001757317874800836" sigma-channel="0.15070066503804672" sigma-noise="0.3000860077708409" total="0.3358010324349999">
        <stand>2.990965804977571e-06 1.1249869002807205e-05 0.0 5.8487718225929655e-05 2.8608675815808776e-08 2.15238926647259e-06 0.0001652897725832784 0.0</stand>
        <channel-parameters>0.08181315400749889 8.627873553187074e-05 6.436536460681517e-05 0.08979818886467872 0.08918264451248238 0.0001669781956904177 1.7506685997241268e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.00020841705427942378" sigma-channel="0.15210439780061372" sigma-noise="0.2990159518136188" total="0.3354792552557613">
        <stand>2.5459939940672213e-06 7.953118905131169e-06 0.0 4.1341773929390615e-05 8.435320757945492e-05 0.00012948670568479538 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08187205790184236 5.881664763107922e-05 3.8180750898916245e-05 0.09318460347647152 0.08803020563185822 0.00013770275820232652 5.154932443454644e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0001403297523410963" sigma-channel="0.15366168654157228" sigma-noise="0.34422809656423803" total="0.37696805709168274">
        <stand>2.7249562998547042e-06 1.6543159146229663e-05 0.0 3.976664650167427e-05 4.472841988970333e-08 0.00013349920897834188 2.812635468053671e-06 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00012337795127838685 0.1300617233536753 1.4560602589119033e-05 8.129383146014148e-05 2.8413299344443096e-06 7.883957863277862e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0002115771808268975" sigma-channel="0.1523733150460891" sigma-noise="0.3302689828720116" total="0.3637241715233554">
        <stand>1.9232941231933906e-06 7.956849553701249e-06 0.0 4.12987347311809e-05 8.442090945970157e-05 0.00013260771443573743 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.0818235238901119 5.8679244071468194e-05 2.4775581388359746e-05 0.08870098593986189 0.09303035462434875 0.00014579001879202783 3.124565000575874e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="0.00012672942735807442" sigma-channel="0.15363384769752794" sigma-noise="0.3000860077708409" total="0.33712755342531137">
        <stand>1.4252331590528043e-06 1.6535569447774494e-05 0.0 3.9814803382548836e-05 5.9100916286585214e-08 0.00011724999426862006 2.1262835998164935e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00013500531540308603 0.1300382199472347 6.596319796387365e-05 2.2774911396736678e-05 2.148003433452617e-05 6.917354953626045e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00020843288260961139" sigma-channel="0.1521043978082126" sigma-noise="0.2990159518136188" total="0.3354792552690403">
        <stand>2.5459939940672213e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071501e-05 0.0001294508551017485 0.00013336447271311701 0.0</stand>
        <channel-parameters>0.08187205790184236 5.878180018091882e-05 3.8180750898916245e-05 0.09318460347647152 0.08803020563185822 0.00013773978494189564 5.151255929915314e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.00013038339278982402" sigma-channel="0.15366171604462006" sigma-noise="0.34422809656423803" total="0.37696806554646634">
        <stand>2.7249562998547042e-06 1.653289954198948e-05 0.0 3.981992912686594e-05 6.408444353832595e-08 1.410512837791647e-05 0.0001222067160684791 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00012329923469978204 0.1300617233536753 1.4560602589119033e-05 8.129383146014148e-05 0.00012345346721940727 8.329967941940515e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.00021159006806113144" sigma-channel="0.1523733168333259" sigma-noise="0.3302689828720116" total="0.3637241722795711">
        <stand>1.9232941231933906e-06 7.956521011107348e-06 0.0 4.1346379007183954e-05 8.435552454405056e-05 0.00013263115509464196 0.00013522925251358578 0.0</stand>
        <channel-parameters>0.0818235238901119 6.31034871560592e-05 2.4775581388359746e-05 0.08870098593986189 0.09303035462434875 0.00014581529443702642 3.122143693929802e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00010722767096477577" sigma-channel="0.1536338625979807" sigma-noise="0.3000860077708409" total="0.33712755344882417">
        <stand>1.4252331590528043e-06 1.653269443548485e-05 0.0 3.982973458249227e-05 2.8608675815779536e-08 2.1523892664725937e-06 9.813954753692776e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00013498325535652667 0.1300382199472347 6.596319796387365e-05 2.2774911396736678e-05 9.914203593772737e-05 1.2698452469878813e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.00020836815358754593" sigma-channel="0.1521043979216498" sigma-noise="0.2990159518136188" total="0.3354792552802623">
        <stand>2.5459939940672213e-06 7.96305013920106e-06 0.0 4.131787354069269e-05 8.435320757945494e-05 0.00012941500451870165 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08187205790184236 5.9187346266581103e-05 3.8180750898916245e-05 0.09318460347647152 0.08803020563185822 0.00013770275820232652 5.148212468208635e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="0.00011384533311169134" sigma-channel="0.1536616788225431" sigma-noise="0.34422809656423803" total="0.3769680450164983">
        <stand>2.7249562998547042e-06 1.6531074526673808e-05 0.0 3.9829407231942674e-05 4.4728419889703324e-08 0.00010528895222250897 2.812635468053685e-06 0.0</stand>
        <channel-parameters>0.08182807441522186 0.0001232852323115624 0.1300617233536753 1.4560602589119033e-05 8.129383146014148e-05 2.8413299344443236e-06 6.217967110515576e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.00021160937362031096" sigma-channel="0.1523733168001669" sigma-noise="0.3302689828720116" total="0.3637241722769111">
        <stand>1.9232941231933906e-06 7.950356084124235e-06 0.0 4.131436183711724e-05 8.442090945970155e-05 0.00013265459575354646 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.0818235238901119 6.305630785845131e-05 2.4775581388359746e-05 0.08870098593986189 0.09303035462434875 0.00014579001879202783 3.12729224670347e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0001307145652902431" sigma-channel="0.1536338488983869" sigma-noise="0.3000860077708409" total="0.33712755549416473">
        <stand>1.4252331590528043e-06 1.654096428221702e-05 0.0 3.978678564084628e-05 5.9100916286585214e-08 0.0001215547728015653 2.1262835998164924e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00013504671011274017 0.1300382199472347 6.596319796387365e-05 2.2774911396736678e-05 2.1480034334526156e-05 7.171322332178897e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00020838265393392915" sigma-channel="0.1521043979076546" sigma-noise="0.2990159518136188" total="0.3354792552829235">
        <stand>2.5459939940672213e-06 7.958349977035385e-06 0.0 4.129346353684157e-05 8.4403057270715e-05 0.0001294508551017485 0.00013329277154702323 0.0</stand>
        <channel-parameters>0.08187205790184236 5.91524988164207e-05 3.8180750898916245e-05 0.09318460347647152 0.08803020563185822 0.00013766573146275742 5.157975905161323e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.00012511344177555043" sigma-channel="0.15366171163612646" sigma-noise="0.34422809656423803" total="0.3769680619635512">
        <stand>2.7249562998547042e-06 1.654133413091399e-05 0.0 3.9776124606751004e-05 6.408444353832597e-08 1.4105128377916441e-05 0.00011658144513237175 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00012336394889016718 0.1300617233536753 1.4560602589119033e-05 8.129383146014148e-05 0.00011777080735051863 8.329939585682347e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00021155729960835678" sigma-channel="0.1523733150407111" sigma-noise="0.3302689828720116" total="0.3637241715095381">
        <stand>1.9232941231933906e-06 7.963014480684362e-06 0.0 4.1330751901247616e-05 8.435552454405056e-05 0.00013263115509464196 0.00013518237119577675 0.0</stand>
        <channel-parameters>0.0818235238901119 5.872642336907608e-05 2.4775581388359746e-05 0.08870098593986189 0.09303035462434875 0.00014576474314702923 3.1248709400573986e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00014713554260673662" sigma-channel="0.15363389640223757" sigma-noise="0.3000860077708409" total="0.33712758390918196">
        <stand>1.4252331590528043e-06 1.6543839294506663e-05 0.0 3.977185444090285e-05 2.860867581577953e-08 2.152389266472623e-06 0.00014066521953325762 0.0</stand>
        <channel-parameters>0.08181315400749889 0.0001350687701592995 0.1300382199472347 6.596319796387365e-05 2.2774911396736678e-05 0.0001421021046067797 1.2698285385406136e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.00020836815358754593" sigma-channel="0.15210440976583606" sigma-noise="0.2990159518136188" total="0.33547926065034955">
        <stand>2.5459939940672213e-06 7.963050139201062e-06 0.0 4.131787354069269e-05 8.435320757945492e-05 0.00012941500451870162 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08187205790184236 8.429856311728805e-05 3.818075089891624e-05 0.09318460347647153 0.08803020563185822 0.00013770275820232652 5.148212468208631e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="0.0001138453331116913" sigma-channel="0.15366166337967174" sigma-noise="0.34422809656423803" total="0.3769680387215948">
        <stand>2.7249562998547042e-06 1.6531074526673808e-05 0.0 3.9829407231942654e-05 4.4728419889688706e-08 0.00010528895222250893 2.812635468053652e-06 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00010224135004869072 0.1300617233536753 1.4560602589119033e-05 8.129383146011965e-05 2.84132993444429e-06 6.217967110515573e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.00021160937362031099" sigma-channel="0.1523733239437536" sigma-noise="0.3302689828720116" total="0.3637241752695416">
        <stand>1.9232941231933906e-06 7.950356084124231e-06 0.0 4.131436183711724e-05 8.442090945970157e-05 0.00013265459575354646 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.0818235238901119 7.844158343260674e-05 2.4775581388381593e-05 0.08870098593986189 0.09303035462434874 0.00014579001879202783 3.12729224670347e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.000130714565290243" sigma-channel="0.153633824793334" sigma-noise="0.3000860077708409" total="0.33712754450914806">
        <stand>1.425233159052805e-06 1.654096428221702e-05 0.0 3.978678564084626e-05 5.910091628657059e-08 0.00012155477280156525 2.1262835998164955e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00010407165983538185 0.1300382199472347 6.596319796387365e-05 2.2774911396714838e-05 2.148003433452619e-05 7.171322332178894e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.0002084328826096114" sigma-channel="0.1521043901766387" sigma-noise="0.2990159518136188" total="0.33547925180892796">
        <stand>2.5459939940672213e-06 7.948418742965488e-06 0.0 4.131736392553949e-05 8.440305727071502e-05 0.0001294508551017485 0.00013336447271311704 0.0</stand>
        <channel-parameters>0.08187205790184236 3.367058333021185e-05 3.818075089891624e-05 0.09318460347647153 0.08803020563185822 0.00013773978494189567 5.151255929915313e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.000130383392789824" sigma-channel="0.1536617005998348" sigma-noise="0.34422809656423803" total="0.3769680592507816">
        <stand>2.7249562998547042e-06 1.6532899541989484e-05 0.0 3.9819929126865926e-05 6.408444353831135e-08 1.4105128377916475e-05 0.00012220671606847906 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00010225535243691039 0.1300617233536753 1.4560602589119033e-05 8.129383146011965e-05 0.00012345346721940725 8.329967941940519e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00021159006806113144" sigma-channel="0.15237332398167633" sigma-noise="0.3302689828720116" total="0.36372417527419715">
        <stand>1.9232941231933906e-06 7.956521011107346e-06 0.0 4.134637900718397e-05 8.435552454405053e-05 0.00013263115509464196 0.00013522925251358578 0.0</stand>
        <channel-parameters>0.0818235238901119 7.848876273021464e-05 2.4775581388381593e-05 0.08870098593986189 0.09303035462434874 0.00014581529443702642 3.122143693929802e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00010722767096477576" sigma-channel="0.15363383850572346" sigma-noise="0.3000860077708409" total="0.3371275424696376">
        <stand>1.425233159052805e-06 1.653269443548485e-05 0.0 3.982973458249226e-05 2.8608675815794168e-08 2.1523892664725882e-06 9.813954753692775e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.0001040082050791684 0.1300382199472347 6.596319796387365e-05 2.2774911396714838e-05 9.914203593772736e-05 1.269845246987878e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0002084170542794238" sigma-channel="0.15210439016328678" sigma-noise="0.2990159518136188" total="0.3354792517930405">
        <stand>2.5459939940672213e-06 7.953118905131169e-06 0.0 4.134177392939062e-05 8.435320757945491e-05 0.0001294867056847954 0.0001333286221300701 0.0</stand>
        <channel-parameters>0.08187205790184236 3.370543078037228e-05 3.818075089891624e-05 0.09318460347647153 0.08803020563185822 0.00013770275820232652 5.154932443454645e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.00014032975234109634" sigma-channel="0.15366167108600387" sigma-noise="0.34422809656423803" total="0.37696805079160356">
        <stand>2.7249562998547042e-06 1.6543159146229663e-05 0.0 3.976664650167429e-05 4.472841988968871e-08 0.00013349920897834193 2.812635468053666e-06 0.0</stand>
        <channel-parameters>0.08182807441522186 0.00010233406901551519 0.1300617233536753 1.4560602589119033e-05 8.129383146011965e-05 2.8413299344443045e-06 7.883957863277864e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0002115771808268975" sigma-channel="0.15237330989792386" sigma-noise="0.3302689828720116" total="0.36372416936665797">
        <stand>1.9232941231933906e-06 7.956849553701249e-06 0.0 4.1298734731180895e-05 8.442090945970158e-05 0.00013260771443573743 0.00013520581185468128 0.0</stand>
        <channel-parameters>0.0818235238901119 4.329396849731276e-05 2.4775581388381593e-05 0.08870098593986189 0.09303035462434874 0.00014579001879202783 3.124565000575875e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="0.00012672942735807448" sigma-channel="0.15363382360082067" sigma-noise="0.3000860077708409" total="0.33712754244409787">
        <stand>1.425233159052805e-06 1.6535569447774494e-05 0.0 3.981480338254885e-05 5.910091628657059e-08 0.00011724999426862012 2.126283599816494e-05 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00010403026512572769 0.1300382199472347 6.596319796387365e-05 2.2774911396714838e-05 2.1480034334526176e-05 6.917354953626049e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00020838265393392913" sigma-channel="0.15210440974608783" sigma-noise="0.2990159518136188" total="0.3354792606504024">
        <stand>2.5459939940672213e-06 7.958349977035381e-06 0.0 4.129346353684155e-05 8.440305727071504e-05 0.0001294508551017485 0.0001332927715470232 0.0</stand>
        <channel-parameters>0.08187205790184236 8.426371566712764e-05 3.818075089891624e-05 0.09318460347647153 0.08803020563185822 0.00013766573146275742 5.157975905161327e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0001251134417755505" sigma-channel="0.15366169618247819" sigma-noise="0.34422809656423803" total="0.37696805566425373">
        <stand>2.7249562998547042e-06 1.654133413091399e-05 0.0 3.977612460675102e-05 6.408444353831134e-08 1.4105128377916506e-05 0.00011658144513237177 0.0</stand>
        <channel-parameters>0.08182807441522186 0.0001023200666272955 0.1300617233536753 1.4560602589119033e-05 8.129383146011965e-05 0.00011777080735051865 8.329939585682385e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00021155729960835678" sigma-channel="0.1523733098877821" sigma-noise="0.3302689828720116" total="0.363724169350845">
        <stand>1.9232941231933906e-06 7.963014480684367e-06 0.0 4.133075190124763e-05 8.435552454405052e-05 0.00013263115509464196 0.00013518237119577675 0.0</stand>
        <channel-parameters>0.0818235238901119 4.3341147794920674e-05 2.4775581388381593e-05 0.08870098593986189 0.09303035462434874 0.0001457647431470292 3.124870940057398e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00014713554260673662" sigma-channel="0.15363387229274444" sigma-noise="0.3000860077708409" total="0.33712757292213935">
        <stand>1.425233159052805e-06 1.6543839294506663e-05 0.0 3.9771854440902853e-05 2.8608675815794174e-08 2.1523892664725586e-06 0.00014066521953325762 0.0</stand>
        <channel-parameters>0.08181315400749889 0.00010409371988194115 0.1300382199472347 6.596319796387365e-05 2.2774911396714838e-05 0.0001421021046067797 1.2698285385405757e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="0.12402920550534713" sigma-channel="0.22534227805131635" sigma-noise="0.2990159518136188" total="0.39442733872622066">
        <stand>7.651089236081012e-07 1.1690556285707246e-05 0.12341363262625563 2.8134352423571664e-05 3.489662669046702e-21 9.446852848824106e-05 8.082740526506629e-21 0.012341363262625558</stand>
        <channel-parameters>0.08187205790184235 0.12555584178823045 0.08988897336886871 0.06585221105322167 0.062247085999783985 3.604148659502619e-21 0.10963848802200458</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="0.25406800939629504" sigma-channel="0.2126777791378131" sigma-noise="0.34422809656423803" total="0.4777817217117317">
        <stand>1.989237158272112e-06 8.876251861589336e-09 1.1614505611999094e-05 2.136148117943584e-08 6.996916624443234e-22 0.2540680091203782 6.996916624443234e-22 1.1614505611999107e-06</stand>
        <channel-parameters>0.08182807441522184 7.786565664278359e-05 6.981027137056683e-05 0.08981446268331976 0.08919903830675358 7.068299066710849e-22 0.15004295017764654</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="0.12395903078894649" sigma-channel="0.21004128788678073" sigma-noise="0.3302689828720116" total="0.41056154834395486">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.12334383672325745 2.8118508181350178e-05 3.642167207282676e-21 3.615646663061832e-05 3.642167207282676e-21 0.012334383672325745</stand>
        <channel-parameters>0.0818235238901119 0.12953381403772313 0.08915948875043112 0.06273305393878777 0.06582079606570893 1.4509670059755774e-21 0.06652831645798353</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="0.2540949869460732" sigma-channel="0.21256271067537585" sigma-noise="0.3000860077708409" total="0.4469885685569932">
        <stand>3.0742522461906873e-07 3.9625500035055585e-09 0.00012392636914212817 9.536225271932573e-09 3.788784621799982e-21 0.2540949564232003 8.042932356599445e-22 1.2392636914212817e-05</stand>
        <channel-parameters>0.08181315400749889 5.794683684825918e-05 3.115701017006115e-05 0.08979820793692117 0.08918264230077866 8.125090330609595e-22 0.14990746357664272</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="0.12402913355381114" sigma-channel="0.22517624128571012" sigma-noise="0.2990159518136188" total="0.3943324803369282">
        <stand>7.651089236081012e-07 1.169055628570725e-05 0.12341358332824341 2.8134352423571664e-05 5.786201597776666e-21 5.801634579321708e-05 3.489662669046702e-21 0.012341358332824336</stand>
        <channel-parameters>0.08187205790184235 0.12539996764259037 0.08988897336886871 0.06585221105322167 0.062247085999783985 1.2322667653312297e-21 0.10947562715208926</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="0.2537561886506863" sigma-channel="0.21254789564391452" sigma-noise="0.34422809656423803" total="0.4775581573854827">
        <stand>1.989237158272112e-06 8.876251861588818e-09 0.0001757928911484194 2.136148117943584e-08 3.893386195015603e-21 0.25375612714256396 3.893386195015603e-21 1.7579289114841943e-05</stand>
        <channel-parameters>0.08182807441522184 0.00011931718946666619 6.981027137056683e-05 0.08981446268331976 0.08919903830675358 3.9331064647013015e-21 0.14985876326776645</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="0.12395907419716773" sigma-channel="0.2099010737600166" sigma-noise="0.3302689828720116" total="0.4104898462675295">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.1233438689564261 2.8118508181350178e-05 3.642167207282676e-21 6.354472711160041e-05 3.642167207282676e-21 0.012334386895642608</stand>
        <channel-parameters>0.0818235238901119 0.12935779600028585 0.08915948875043112 0.06273305393878777 0.06582079606570893 3.9272840295072294e-21 0.06642819154780513</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="0.2537644983061847" sigma-channel="0.21242526455513722" sigma-noise="0.3000860077708409" total="0.4467354090306149">
        <stand>3.0742522461906873e-07 3.9625500035053e-09 4.026343373091411e-05 9.53622527192951e-09 8.042932356599445e-22 0.25376449507986626 8.042932356599445e-22 4.026343373091413e-06</stand>
        <channel-parameters>0.08181315400749889 3.0086140039130553e-05 3.115701017006115e-05 0.08979820793692117 0.08918264230077866 8.125090330609595e-22 0.14971251497553245</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="0.4961166950306515" sigma-channel="0.6834494478873828" sigma-noise="0.2990159518136188" total="0.8959048288432814">
        <stand>7.651089236081011e-07 1.1690556285707246e-05 0.4936544565574176 2.8134352423571664e-05 1.7941710380702838e-22 0.0003231958399104283 1.7941710380702838e-22 0.049365445655741746</stand>
        <channel-parameters>0.08187205790184238 0.5019895559344617 0.08988897336886871 0.06585221105322166 0.062247085999783965 7.300948955496309e-21 0.4383096607831453</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="1.0158042561166383" sigma-channel="0.6185416071014396" sigma-noise="0.34422809656423803" total="1.2381215566028025">
        <stand>1.989237158272112e-06 8.87625186158891e-09 0.0002927275543442406 2.1361481179435218e-08 2.7987666497772936e-21 1.0158042135147916 2.7987666497772936e-21 2.9272755434424055e-05</stand>
        <channel-parameters>0.08182807441522184 0.00037363992580695827 6.981027137056682e-05 0.08981446268331973 0.08919903830675355 2.8273196266843398e-21 0.599895520345766</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="0.4958361713851423" sigma-channel="0.6015307853957301" sigma-noise="0.3302689828720116" total="0.8466229359520053">
        <stand>1.2204331998208916e-06 1.1683972590347712e-05 0.4933753952431664 2.8118508181350178e-05 5.382513114210852e-21 0.0001857082572439464 5.382513114210852e-21 0.04933753952431662</stand>
        <channel-parameters>0.0818235238901119 0.5178712290947367 0.08915948875043109 0.06273305393878777 0.06582079606570893 5.8038680239023094e-21 0.2659630784666665</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="1.0158841646025563" sigma-channel="0.6179935661133292" sigma-noise="0.3000860077708409" total="1.2263720054320975">
        <stand>3.0742522461906873e-07 3.962550003505522e-09 0.0002494188185314784 9.536225271932158e-09 5.968982772280076e-21 1.0158841336778002 1.375904914820149e-21 2.494188185314783e-05</stand>
        <channel-parameters>0.08181315400749889 0.00018999630217934378 3.115701017006116e-05 0.08979820793692117 0.08918264230077866 1.389959684302262e-21 0.5993374314049055</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="0.49611662308029175" sigma-channel="0.6832305154677905" sigma-noise="0.2990159518136188" total="0.8957377855164865">
        <stand>7.651089236081011e-07 1.169055628570725e-05 0.4936544072605785 2.8134352423571664e-05 4.7724949612669555e-21 0.00028674365721540433 4.7724949612669555e-21 0.04936544072605783</stand>
        <channel-parameters>0.08187205790184238 0.5018336817888217 0.08988897336886871 0.06585221105322166 0.062247085999783965 4.929067061324919e-21 0.43814679991322997</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="1.0154924353541124" sigma-channel="0.6183630006155669" sigma-noise="0.34422809656423803" total="1.2377765021424312">
        <stand>1.989237158272112e-06 8.876251861589169e-09 0.0004569020326974335 2.136148117943675e-08 1.0980466922602488e-20 1.0154923315369773 6.38738906514256e-21 4.569020326974334e-05</stand>
        <channel-parameters>0.08182807441522184 0.00041509145863084096 6.981027137056682e-05 0.08981446268331973 0.08919903830675355 6.452553116060433e-21 0.599711333435886</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="0.49583621479259393" sigma-channel="0.6013349801671989" sigma-noise="0.3302689828720116" total="0.8464838517773661">
        <stand>1.2204331998208916e-06 1.1683972590347712e-05 0.4933754274755679 2.8118508181350178e-05 7.894352567509249e-22 0.00021309651772492854 1.5071036719790386e-21 0.04933754274755678</stand>
        <channel-parameters>0.0818235238901119 0.5176952110572993 0.08915948875043109 0.06273305393878777 0.06582079606570893 8.512339768390053e-22 0.26586295355648815</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="1.0155536759469745" sigma-channel="0.6178044965554197" sigma-noise="0.3000860077708409" total="1.2260029676772195">
        <stand>3.0742522461906873e-07 3.962550003505263e-09 8.523292311337789e-05 9.536225271929097e-09 3.217172942639778e-21 1.0155536723344663 3.217172942639778e-21 8.523292311337785e-06</stand>
        <channel-parameters>0.08181315400749889 0.00016213560537021518 3.115701017006116e-05 0.08979820793692117 0.08918264230077866 3.250036132243838e-21 0.5991424828037951</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="1.4883500097476137" sigma-channel="2.0047634270776435" sigma-noise="0.2990159518136188" total="2.5146913706263887">
        <stand>7.651089236081009e-07 1.169055628570725e-05 1.4809633203704076 2.8134352423571675e-05 9.150272294158448e-21 0.0009331353370362607 9.257922556442665e-21 0.14809633203704076</stand>
        <channel-parameters>0.08187205790184236 1.505812793657745 0.08988897336886875 0.06585221105322164 0.06224708599978395 9.561648885878414e-21 1.3147661214795203</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="3.047100938641426" sigma-channel="1.8058042779811982" sigma-noise="0.34422809656423803" total="3.558686021990264">
        <stand>1.989237158272111e-06 8.87625186158993e-09 0.0010423738127908382 2.136148117943369e-08 2.3506443990967705e-22 3.0471007585665597 1.3414231901822357e-22 0.00010423738127908381</stand>
        <channel-parameters>0.08182807441522184 0.0011623713102447573 6.981027137056682e-05 0.08981446268331973 0.08919903830675355 1.3551083701792522e-22 1.799502374127418</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="1.4875085545646813" sigma-channel="1.7528686128167823" sigma-noise="0.3302689828720116" total="2.322564891396719">
        <stand>1.2204331998208914e-06 1.1683972590347705e-05 1.4801262179651737 2.8118508181350175e-05 9.150272294158448e-21 0.0005845130322128212 9.257922556442665e-21 0.1480126217965173</stand>
        <channel-parameters>0.08182352389011191 1.5534376692467726 0.08915948875043114 0.06273305393878775 0.06582079606570891 1.183989076876071e-20 0.7977891104898213</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="3.0473219962200684" sigma-channel="1.8041225449142846" sigma-noise="0.3000860077708409" total="3.554023229774181">
        <stand>3.074252246190687e-07 3.962550003504585e-09 0.0005840538876120435 9.536225271933955e-09 9.654882898615716e-22 3.0473219396900673 1.1807888144300056e-21 5.8405388761204334e-05</stand>
        <channel-parameters>0.08181315400749885 0.0005421282097289028 3.115701017006115e-05 0.08979820793692112 0.08918264230077859 1.1928504870173446e-21 1.7978173456136064</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="1.4883499378073157" sigma-channel="2.0045395398680816" sigma-noise="0.2990159518136188" total="2.5145128442114957">
        <stand>7.651089236081009e-07 1.169055628570725e-05 1.4809632710835805 2.8134352423571675e-05 1.0872676490705921e-20 0.0008966831543412367 1.1410927802127005e-20 0.148096327108358</stand>
        <channel-parameters>0.08187205790184236 1.5056569195121048 0.08988897336886875 0.06585221105322164 0.06224708599978395 1.0451104596192684e-20 1.314603260609605</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="3.0467891178655564" sigma-channel="1.8056207610733668" sigma-noise="0.34422809656423803" total="3.558325904695546">
        <stand>1.989237158272111e-06 8.876251861589796e-09 0.0012065149483341839 2.1361481179432898e-08 2.314901147947714e-21 3.0467888765887463 3.906527096173345e-22 0.00012065149483341835</stand>
        <channel-parameters>0.08182807441522184 0.00120382284306864 6.981027137056682e-05 0.08981446268331973 0.08919903830675355 3.9463814291427127e-22 1.799318187217538</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="1.4875085979655542" sigma-channel="1.7526670509768467" sigma-noise="0.3302689828720116" total="2.3224128017319914">
        <stand>1.2204331998208914e-06 1.1683972590347705e-05 1.4801262501910288 2.8118508181350188e-05 8.719671245021581e-21 0.0006119012926938036 9.79617386786375e-21 0.14801262501910284</stand>
        <channel-parameters>0.08182352389011191 1.5532616512093358 0.08915948875043114 0.06273305393878775 0.06582079606570891 1.0563039803502202e-20 0.7976889855796425</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="3.046991507569065" sigma-channel="1.803928269551722" sigma-noise="0.3000860077708409" total="3.5536412397631976">
        <stand>3.074252246190687e-07 3.962550003504693e-09 0.00041990133732252514 9.536225271935387e-09 3.286697070365002e-21 3.046991478346732 3.286697070365002e-21 4.1990133732252515e-05</stand>
        <channel-parameters>0.08181315400749885 0.0005142675129197741 3.115701017006115e-05 0.08979820793692112 0.08918264230077859 3.3202704439200733e-21 1.7976223970124956</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="2.9766999828726672" sigma-channel="4.000803056884976" sigma-noise="0.2990159518136188" total="4.99565595567322">
        <stand>7.651089236081009e-07 1.169055628570725e-05 2.9619266160805036 2.8134352423571668e-05 1.0119124654716402e-20 0.0018480445827250098 9.257922556442665e-21 0.2961926616080503</stand>
        <channel-parameters>0.08187205790184239 3.0115476502426706 0.08988897336886868 0.06585221105322167 0.062247085999783985 9.561648885878414e-21 2.629450812524083</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="6.094045965237318" sigma-channel="3.60206839786236" sigma-noise="0.34422809656423803" total="7.087368055333954">
        <stand>1.989237158272112e-06 8.8762518615897e-09 0.002166874469345897 2.1361481179433974e-08 1.507944689653134e-21 6.094045576144214 2.6920975747795215e-21 0.0002166874469345897</stand>
        <channel-parameters>0.08182807441522183 0.0023454683869014565 6.981027137056682e-05 0.08981446268331972 0.08919903830675353 2.7195623153252583e-21 3.598912654799896</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="2.9750171302781245" sigma-channel="3.495818921508567" sigma-noise="0.3302689828720116" total="4.602233637971124">
        <stand>1.2204331998208919e-06 1.1683972590347705e-05 2.960252452054324 2.811850818135017e-05 9.903824130147969e-21 0.0011827201946661334 8.396720458168929e-21 0.2960252452054323</stand>
        <channel-parameters>0.08182352389011188 3.1067873294748267 0.08915948875043107 0.06273305393878773 0.06582079606570888 1.0911271884936341e-20 1.5955281585245529</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="6.094478746430992" sigma-channel="3.5986941630094704" sigma-noise="0.3000860077708409" total="7.084018808673319">
        <stand>3.0742522461906873e-07 3.962550003504706e-09 0.0010859752201732202 9.536225271934815e-09 5.853483011704301e-22 6.094478648708467 1.2312498748757322e-21 0.000108597522017322</stand>
        <channel-parameters>0.08181315400749892 0.0010703260710532413 3.115701017006115e-05 0.08979820793692118 0.08918264230077867 1.2438270035565473e-21 3.595537216926657</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="2.976699910966334" sigma-channel="4.000578687724196" sigma-noise="0.2990159518136188" total="4.995476227153827">
        <stand>7.651089236081009e-07 1.1690556285707248e-05 2.961926566827472 2.8134352423571675e-05 1.1195627277558573e-20 0.0018115924000299856 1.0334425179284836e-20 0.29619265668274714</stand>
        <channel-parameters>0.08187205790184239 3.011391776097029 0.08988897336886868 0.06585221105322167 0.062247085999783985 9.78401281345698e-21 2.6292879516541685</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="6.093734144419409" sigma-channel="3.6018843995562433" sigma-noise="0.34422809656423803" total="7.087006422537927">
        <stand>1.989237158272112e-06 8.876251861589773e-09 0.002330903052904147 2.1361481179433543e-08 3.0133663262839818e-21 6.093733694166398 1.6139129165891602e-21 0.00023309030529041465</stand>
        <channel-parameters>0.08182807441522183 0.0023869199197253392 6.981027137056682e-05 0.08981446268331972 0.08919903830675353 1.6303780328363545e-21 3.598728467890015</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="2.9750171736567905" sigma-channel="3.495616793577437" sigma-noise="0.3302689828720116" total="4.602080133172472">
        <stand>1.2204331998208919e-06 1.1683972590347707e-05 2.960252484258082 2.8118508181350185e-05 8.396720458168929e-21 0.0012101084551471158 7.750818884463627e-21 0.2960252484258081</stand>
        <channel-parameters>0.08182352389011188 3.1066113114373883 0.08915948875043107 0.06273305393878773 0.06582079606570888 8.357569954419325e-21 1.5954280336143742</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="6.0941482577986275" sigma-channel="3.5984993772568847" sigma-noise="0.3000860077708409" total="7.083635533270192">
        <stand>3.0742522461906873e-07 3.962550003504851e-09 0.0009219352296959174 9.536225271935677e-09 1.1908810265191511e-21 6.094148187365133 1.406181551087585e-21 9.21935229695917e-05</stand>
        <channel-parameters>0.08181315400749892 0.0010424653742441127 3.115701017006115e-05 0.08979820793692118 0.08918264230077867 1.4205455942257836e-21 3.5953422683255463</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="0.12402895118365524" sigma-channel="0.2253562704427592" sigma-noise="0.2990159518136188" total="0.39443525298658577">
        <stand>7.651089236081008e-07 1.169055628570725e-05 0.12341337956663287 2.8134352423571664e-05 3.489662669046702e-21 9.446852848826304e-05 2.1987440479578665e-17 0.012341337956663286</stand>
        <channel-parameters>0.08187205790184235 0.12558095300508118 0.08988897336886871 0.06585221105322167 0.062247085999783985 2.27040426278818e-17 0.10963848802200458</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="0.2540680093963013" sigma-channel="0.212677787883523" sigma-noise="0.34422809656423803" total="0.4777817256047643">
        <stand>1.989237158272112e-06 8.87625186159089e-09 1.1614639797280152e-05 2.1361481179440442e-08 3.893386195015603e-21 0.2540680091203782 1.448724780555734e-20 1.1614639797280135e-06</stand>
        <channel-parameters>0.08182807441522184 9.890953890567777e-05 6.981027137058277e-05 0.08981446268331976 0.08919903830675358 1.4635046498267807e-20 0.15004295017764654</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="0.12395928531481995" sigma-channel="0.21005077643440048" sigma-noise="0.3302689828720116" total="0.41056647956666964">
        <stand>1.2204331998208916e-06 1.1683972590347707e-05 0.12334408998598584 2.8118508181350178e-05 3.642167207282676e-21 3.615646663059633e-05 2.2003695669183582e-17 0.012334408998598579</stand>
        <channel-parameters>0.0818235238901119 0.12954919931329728 0.08915948875043112 0.06273305393878777 0.06582079606570893 2.3723716818462363e-17 0.06652831645798353</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="0.2540949869459858" sigma-channel="0.21256270448812256" sigma-noise="0.3000860077708409" total="0.4469885656146327">
        <stand>3.074252246190684e-07 3.962550003503488e-09 0.00012392619183935796 9.53622527192338e-09 8.042932356599445e-22 0.2540949564232003 1.4592401296621584e-20 1.2392619183935792e-05</stand>
        <channel-parameters>0.08181315400749889 2.6971786570878377e-05 3.115701017004523e-05 0.08979820793692117 0.08918264230077866 1.4741461623542006e-20 0.14990746357664272</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="0.12402887923207329" sigma-channel="0.22516225789099836" sigma-noise="0.2990159518136188" total="0.3943244155529062">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.12341333026862066 2.8134352423571664e-05 1.0379279455236593e-20 5.8016345793239035e-05 2.195059717731189e-17 0.012341333026862064</stand>
        <channel-parameters>0.08187205790184235 0.12537485642573964 0.08988897336886871 0.06585221105322167 0.062247085999783985 2.2668362482669092e-17 0.10947562715208924</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="0.25375618865078015" sigma-channel="0.21254788487234488" sigma-noise="0.34422809656423803" total="0.47755815259140566">
        <stand>1.989237158272112e-06 8.876251861591407e-09 0.0001757930253337005 2.1361481179438907e-08 6.996916624443234e-22 0.25375612714256396 1.7680478026287715e-20 1.7579302533370042e-05</stand>
        <channel-parameters>0.08182807441522184 9.827330720381703e-05 6.981027137058277e-05 0.08981446268331976 0.08919903830675358 1.7860854007554426e-20 0.14985876326776645</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="0.12395932872301857" sigma-channel="0.20989159247486872" sigma-noise="0.3302689828720116" total="0.4104850750227234">
        <stand>1.2204331998208916e-06 1.1683972590347709e-05 0.12334412221915449 2.8118508181350178e-05 8.235245064742603e-21 6.354472711157847e-05 2.1966529416129955e-17 0.012334412221915449</stand>
        <channel-parameters>0.0818235238901119 0.12934241072471167 0.08915948875043112 0.06273305393878777 0.06582079606570893 2.3683641109757317e-17 0.06642819154780513</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="0.2537644983062131" sigma-channel="0.21242527120051696" sigma-noise="0.3000860077708409" total="0.4467354121905475">
        <stand>3.074252246190684e-07 3.962550003503229e-09 4.0263611033684354e-05 9.536225271926442e-09 3.788784621799982e-21 0.25376449507986626 1.2987441714021234e-20 4.0263611033684375e-06</stand>
        <channel-parameters>0.08181315400749889 6.106119031646637e-05 3.115701017004523e-05 0.08979820793692117 0.08918264230077866 1.312010749454634e-20 0.14971251497553245</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="0.4961156777437759" sigma-channel="0.6834678921392966" sigma-noise="0.2990159518136188" total="0.8959183359701394">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.49365344431892655 2.8134352423571664e-05 4.7724949612669555e-21 0.00032319583991051627 8.790322112158712e-17 0.04936534443189265</stand>
        <channel-parameters>0.08187205790184238 0.5020146671513124 0.08988897336886871 0.06585221105322166 0.062247085999783965 9.078944977956318e-17 0.4383096607831453</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="1.0158042561167946" sigma-channel="0.6185416201713073" sigma-noise="0.34422809656423803" total="1.2381215631323843">
        <stand>1.989237158272112e-06 8.876251861590984e-09 0.0002927280910853648 2.136148117944443e-08 1.0980466922602488e-20 1.0158042135147916 3.967378229134459e-20 2.9272809108536478e-05</stand>
        <channel-parameters>0.08182807441522184 0.0003946838080699199 6.981027137058274e-05 0.08981446268331973 0.08919903830675355 4.007853364482741e-20 0.599895520345766</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="0.4958371894886367" sigma-channel="0.6015440309725079" sigma-noise="0.3302689828720116" total="0.8466329433266561">
        <stand>1.2204331998208914e-06 1.1683972590347712e-05 0.49337640829407986 2.8118508181350178e-05 3.803642600709002e-21 0.00018570825724385846 8.79706460691978e-17 0.049337640829407975</stand>
        <channel-parameters>0.0818235238901119 0.5178866143703107 0.08915948875043109 0.06273305393878777 0.06582079606570893 9.485222819010051e-17 0.26596307846666645</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="1.0158841646023804" sigma-channel="0.6179935573666068" sigma-noise="0.3000860077708409" total="1.226372001024302">
        <stand>3.074252246190684e-07 3.96255000350319e-09 0.00024941810932039736 9.53622527192601e-09 3.217172942639778e-21 1.0158841336778002 6.309097328164892e-20 2.494181093203974e-05</stand>
        <channel-parameters>0.08181315400749889 0.0001590212519018955 3.115701017004523e-05 0.08979820793692117 0.08918264230077866 6.37354430239433e-20 0.5993374314049055</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="0.4961156057933704" sigma-channel="0.6832120714596186" sigma-noise="0.2990159518136188" total="0.8957231538476998">
        <stand>7.651089236081008e-07 1.1690556285707246e-05 0.49365339502208766 2.8134352423571664e-05 4.7724949612669555e-21 0.0002867436572154922 8.78614887032416e-17 0.04936533950220874</stand>
        <channel-parameters>0.08187205790184238 0.5018085705719708 0.08988897336886871 0.06585221105322166 0.062247085999783965 9.073441470748748e-17 0.43814679991322997</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="1.0154924353543562" sigma-channel="0.6183629868474189" sigma-noise="0.34422809656423803" total="1.2377764952644">
        <stand>1.989237158272112e-06 8.876251861590984e-09 0.0004569025694385576 2.1361481179439837e-08 2.7987666497772936e-21 1.0154923315369773 4.326051241694314e-20 4.569025694385577e-05</stand>
        <channel-parameters>0.08182807441522184 0.0003940475763680592 6.981027137058274e-05 0.08981446268331973 0.08919903830675355 4.370183783937135e-20 0.599711333435886</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="0.4958372328960659" sigma-channel="0.6013217348827673" sigma-noise="0.3302689828720116" total="0.8464750388616086">
        <stand>1.2204331998208914e-06 1.1683972590347712e-05 0.49337644052648144 2.8118508181350178e-05 5.382513114210852e-21 0.00021309651772484067 8.792762184770487e-17 0.049337644052648136</stand>
        <channel-parameters>0.0818235238901119 0.5176798257817252 0.08915948875043109 0.06273305393878777 0.06582079606570893 9.480332092888576e-17 0.26586295355648815</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="1.0155536759469146" sigma-channel="0.6178045054609642" sigma-noise="0.3000860077708409" total="1.2260029721648307">
        <stand>3.074252246190684e-07 3.962550003503707e-09 8.523221390229692e-05 9.53622527192601e-09 5.968982772280076e-21 1.0155536723344663 6.126421280870743e-20 8.523221390229689e-06</stand>
        <channel-parameters>0.08181315400749889 0.0001931106556474835 3.115701017004523e-05 0.08979820793692117 0.08918264230077866 6.189002232450675e-20 0.5991424828037952</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="1.4883469578869342" sigma-channel="2.0047822886193574" sigma-noise="0.2990159518136188" total="2.514704601191194">
        <stand>7.651089236081007e-07 1.169055628570725e-05 1.4809602836549347 2.8134352423571675e-05 1.0765026228421704e-20 0.0009331353370365245 2.6365863714043866e-16 0.14809602836549343</stand>
        <channel-parameters>0.08187205790184236 1.5058379048745958 0.08988897336886875 0.06585221105322164 0.06224708599978395 2.7230675453075026e-16 1.314766121479521</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="3.0471009386419823" sigma-channel="1.8058042916494716" sigma-noise="0.34422809656423803" total="3.5586860289265103">
        <stand>1.9892371582721117e-06 8.876251861592137e-09 0.0010423754230142114 2.136148117943821e-08 2.314901147947714e-21 3.0471007585665597 1.3839450437845014e-19 0.00010423754230142112</stand>
        <channel-parameters>0.08182807441522184 0.0011834151925078993 6.981027137058277e-05 0.08981446268331973 0.08919903830675355 1.3980640311173483e-19 1.7995023741274174</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="1.4875116088751488" sigma-channel="1.7528822476618886" sigma-noise="0.3302689828720116" total="2.32257713795556">
        <stand>1.2204331998208912e-06 1.1683972590347709e-05 1.4801292571179145 2.8118508181350185e-05 1.0872676490705921e-20 0.0005845130322125576 2.6386898575294197e-16 0.14801292571179134</stand>
        <channel-parameters>0.08182352389011191 1.553453054522347 0.08915948875043114 0.06273305393878775 0.06582079606570893 2.8452476329617006e-16 0.7977891104898212</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="3.0473219962196563" sigma-channel="1.8041225358723696" sigma-noise="0.3000860077708409" total="3.554023225183896">
        <stand>3.0742522461906836e-07 3.962550003502523e-09 0.0005840517599788005 9.536225271928929e-09 3.286697070365002e-21 3.0473219396900673 1.8688789884842132e-19 5.8405175997880035e-05</stand>
        <channel-parameters>0.08181315400749885 0.0005111531594512744 3.115701017004523e-05 0.08979820793692112 0.08918264230077859 1.8879694525781971e-19 1.797817345613606</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="1.4883468859465903" sigma-channel="2.0045206783094796" sigma-noise="0.2990159518136188" total="2.514496001610703">
        <stand>7.651089236081007e-07 1.169055628570725e-05 1.4809602343681076 2.8134352423571675e-05 9.257922556442665e-21 0.0008966831543415004 2.6360610381244393e-16 0.14809602343681072</stand>
        <channel-parameters>0.08187205790184236 1.5056318082952544 0.08988897336886875 0.06585221105322164 0.06224708599978395 2.722482728177971e-16 1.314603260609605</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="3.0467891178662003" sigma-channel="1.8056207471658594" sigma-noise="0.34422809656423803" total="3.558325897638935">
        <stand>1.9892371582721117e-06 8.876251861592089e-09 0.001206516558557556 2.1361481179438424e-08 2.3506443990967705e-22 3.0467888765887463 1.3929123947345442e-19 0.0001206516558557556</stand>
        <channel-parameters>0.08182807441522184 0.0011827789608060387 6.981027137058277e-05 0.08981446268331973 0.08919903830675355 1.4071228668521673e-19 1.7993181872175377</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="1.4875116522759995" sigma-channel="1.7526534161377987" sigma-noise="0.3302689828720116" total="2.3224044681759644">
        <stand>1.2204331998208912e-06 1.1683972590347705e-05 1.48012928934377 2.8118508181350178e-05 1.0011474392432185e-20 0.00061190129269354 2.638181748291438e-16 0.1480129289343769</stand>
        <channel-parameters>0.08182352389011191 1.553246265933761 0.08915948875043114 0.06273305393878775 0.06582079606570893 2.844639387592796e-16 0.7976889855796426</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="3.0469915075687686" sigma-channel="1.8039282786480866" sigma-noise="0.3000860077708409" total="3.553641244380514">
        <stand>3.0742522461906836e-07 3.9625500035025715e-09 0.00041989920968928243 9.5362252719285e-09 9.654882898615716e-22 3.046991478346732 1.8429399008709244e-19 4.198992096892822e-05</stand>
        <channel-parameters>0.08181315400749885 0.0005452425631968626 3.115701017004523e-05 0.08979820793692112 0.08918264230077859 1.8617643370447632e-19 1.7976223970124958</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="2.9766938791512842" sigma-channel="4.000821959030786" sigma-noise="0.2990159518136188" total="4.995667456654682">
        <stand>7.651089236081005e-07 1.1690556285707248e-05 2.961920542649558 2.8134352423571675e-05 1.0334425179284836e-20 0.0018480445827255374 5.272806731917006e-16 0.2961920542649556</stand>
        <channel-parameters>0.08187205790184239 3.011572761459521 0.08988897336886868 0.06585221105322167 0.06224708599978397 5.445783755609432e-16 2.6294508125240825</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="6.094045965238474" sigma-channel="3.602068411626448" sigma-noise="0.34422809656423803" total="7.087368062330378">
        <stand>1.989237158272113e-06 8.876251861592028e-09 0.0021668776897926425 2.1361481179438566e-08 3.0133663262839818e-21 6.094045576144214 2.817292517017462e-19 0.00021668776897926418</stand>
        <channel-parameters>0.08182807441522183 0.0023665122691648678 6.981027137058277e-05 0.08981446268331972 0.08919903830675353 2.8460344945543153e-19 3.598912654799897</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="2.9750232388990483" sigma-channel="3.4958325946435784" sigma-noise="0.3302689828720116" total="4.6022479727638705">
        <stand>1.2204331998208919e-06 1.168397259034771e-05 2.960258530359804 2.8118508181350175e-05 1.0549725703853269e-20 0.001182720194665606 5.277056764271987e-16 0.29602585303598045</stand>
        <channel-parameters>0.08182352389011188 3.1068027147504003 0.08915948875043107 0.06273305393878773 0.0658207960657089 5.69013310455871e-16 1.5955281585245529</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="6.094478746430227" sigma-channel="3.5986941539301553" sigma-noise="0.3000860077708409" total="7.084018804060352">
        <stand>3.074252246190685e-07 3.9625500035025715e-09 0.001085970964906734 9.536225271929074e-09 1.1908810265191511e-21 6.094478648708467 3.6709832761894335e-19 0.00010859709649067342</stand>
        <channel-parameters>0.08181315400749892 0.0010393510207753428 3.1157010170045226e-05 0.08979820793692118 0.08918264230077867 3.7084821056243716e-19 3.5955372169266564</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="2.976693807244905" sigma-channel="4.00055978556499" sigma-noise="0.2990159518136188" total="4.995457452467088">
        <stand>7.651089236081005e-07 1.1690556285707248e-05 2.961920493396527 2.8134352423571668e-05 1.0980326752990138e-20 0.0018115924000305132 5.272337376773447e-16 0.29619204933965265</stand>
        <channel-parameters>0.08187205790184239 3.011366664880179 0.08988897336886868 0.06585221105322167 0.06224708599978397 5.445307896804414e-16 2.6292879516541676</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="6.093734144420654" sigma-channel="3.6018843856722222" sigma-noise="0.34422809656423803" total="7.0870064154826125">
        <stand>1.989237158272113e-06 8.876251861591832e-09 0.0023309062733508925 2.1361481179438712e-08 1.507944689653134e-21 6.093733694166398 2.812083463798533e-19 0.00023309062733508918</stand>
        <channel-parameters>0.08182807441522183 0.002365876037463007 6.981027137058277e-05 0.08981446268331972 0.08919903830675353 2.84077229864974e-19 3.598728467890015</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="2.975023282277691" sigma-channel="3.4956031204407427" sigma-noise="0.3302689828720116" total="4.602073696365226">
        <stand>1.2204331998208919e-06 1.1683972590347705e-05 2.9602585625635625 2.8118508181350175e-05 9.473223081011098e-21 0.0012101084551465883 5.276550808039252e-16 0.2960258562563562</stand>
        <channel-parameters>0.08182352389011188 3.106595926161815 0.08915948875043107 0.06273305393878773 0.0658207960657089 5.689629328814236e-16 1.5954280336143742</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="6.094148257797977" sigma-channel="3.5984993863634984" sigma-noise="0.3000860077708409" total="7.083635537895808">
        <stand>3.074252246190685e-07 3.962550003502475e-09 0.0009219309744294313 9.536225271929648e-09 5.853483011704301e-22 6.094148187365133 3.697555229602479e-19 9.219309744294312e-05</stand>
        <channel-parameters>0.08181315400749892 0.0010734404245209307 3.1157010170045226e-05 0.08979820793692118 0.08918264230077867 3.7353254896253073e-19 3.5953422683255463</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="0.21827824285146843" sigma-channel="0.22534599525814586" sigma-noise="0.2990159518136188" total="0.4334013709256274">
        <stand>1.318621210892367e-06 1.1683651670633507e-05 0.12339862274560619 2.8117735859818313e-05 2.7647054339764284e-21 0.1796270835723295 9.446852848825204e-05 0.012339862274560617</stand>
        <channel-parameters>0.08187205790184235 0.12550955465759808 0.08983588361459889 0.06585152334996182 0.06232128510134951 9.756777448323672e-05 0.10970083953631551</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="0.2540680469432512" sigma-channel="0.2976462794407936" sigma-noise="0.34422809656423803" total="0.521187934057134">
        <stand>3.848291369724828e-07 6.195274522036615e-09 6.517838882145082e-05 1.4909473296569733e-08 1.124945240870068e-20 0.0001221814740402188 0.25406800912037814 6.517838882145081e-06</stand>
        <channel-parameters>0.08182807441522184 6.032568809897945e-05 4.872482240731743e-05 0.08981448737837118 0.08919902696016907 0.25666000727707 2.7031594773868398e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="0.21818793215897542" sigma-channel="0.21008734235037452" sigma-noise="0.3302689828720116" total="0.4481297426002499">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.12338158624713257 2.814030315323385e-05 4.849726227521194e-21 0.1795291773454978 3.615646663062932e-05 0.012338158624713257</stand>
        <channel-parameters>0.0818235238901119 0.12963600671235828 0.08922859727275906 0.06265983742127108 0.06579564833392167 3.8986873990286e-05 0.06647587127025384</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="0.2540949780058475" sigma-channel="0.2976586649102741" sigma-noise="0.3000860077708409" total="0.4931699004438533">
        <stand>2.9909658049775708e-06 8.185990066320006e-09 8.625745768984251e-05 1.9700305428860354e-08 3.965117994135328e-21 5.8688885329039956e-05 0.2540949564232003 8.625745768984251e-06</stand>
        <channel-parameters>0.08181315400749889 6.006054815813825e-05 6.436536460679923e-05 0.08979818886467872 0.08918264451248238 0.2566905180791178 1.7138160353626835e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="0.21799890952416665" sigma-channel="0.2251512727320849" sigma-noise="0.2990159518136188" total="0.4331595082710385">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.12328256039471443 2.8117735859818316e-05 1.8283724234834988e-21 0.17936818186212597 5.8016345793228065e-05 0.012328256039471443</stand>
        <channel-parameters>0.08187205790184235 0.12529803656852048 0.08983588361459889 0.06585152334996182 0.06232128510134951 5.991969847819837e-05 0.10954272454384399</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="0.25375618018588" sigma-channel="0.29737464706214756" sigma-noise="0.34422809656423803" total="0.5208808521745678">
        <stand>3.848291369724828e-07 6.195274522036615e-09 6.526651111717276e-05 1.4909473296569733e-08 4.3598356225107904e-21 0.00015039173079605173 0.25375612714256396 6.526651111717276e-06</stand>
        <channel-parameters>0.08182807441522184 7.730017941058466e-05 4.872482240731743e-05 0.08981448737837118 0.08919902696016907 0.25634494348382614 3.327287018278288e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="0.21803606536201342" sigma-channel="0.2099454167015207" sigma-noise="0.3302689828720116" total="0.4479892909878946">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 0.12349758323593699 2.814030315323385e-05 4.33642948739866e-21 0.1792639150353085 6.35447271116114e-05 0.012349758323593696</stand>
        <channel-parameters>0.0818235238901119 0.1294562731238245 0.08922859727275906 0.06265983742127108 0.06579564833392167 6.851914745864047e-05 0.06637765022648968</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="0.2537645177092081" sigma-channel="0.2973708423766837" sigma-noise="0.3000860077708409" total="0.4928259940423665">
        <stand>2.9909658049775708e-06 8.185990066320522e-09 8.62181179990961e-05 1.9700305428860354e-08 1.6685790654053643e-21 6.299366386198514e-05 0.25376449507986626 8.621811799909609e-06</stand>
        <channel-parameters>0.08181315400749889 0.000121801402775251 6.436536460679923e-05 0.08979818886467872 0.08918264451248238 0.25635668109699267 1.8395229461860974e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="0.872693954185072" sigma-channel="0.6834165635347194" sigma-noise="0.2990159518136188" total="1.148069456271608">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.49342039607503796 2.8117735859818313e-05 2.7204118364740682e-21 0.7181199817240126 0.0003231958399104722 0.04934203960750377</stand>
        <channel-parameters>0.08187205790184238 0.5017209414967758 0.08983588361459889 0.06585152334996183 0.06232128510134951 0.00033379898392538947 0.4385661856565547</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="1.0158043861493709" sigma-channel="1.0371781993766231" sigma-noise="0.34422809656423803" total="1.4920087635958017">
        <stand>3.848291369724828e-07 6.195274522036898e-09 0.00026084573977797125 1.4909473296572407e-08 5.956647846393343e-21 0.0005310412812946245 1.0158042135147916 2.608457397779712e-05</stand>
        <channel-parameters>0.08182807441522184 0.00026676448936332564 4.872482240731743e-05 0.08981448737837121 0.08919902696016908 1.0261674334184143 1.1748829220883302e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="0.8725237887643731" sigma-channel="0.6017864310180359" sigma-noise="0.3302689828720116" total="1.110190196121581">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 0.4937003418520084 2.814030315323386e-05 3.566484377214858e-21 0.7177188159167074 0.00018570825724399038 0.049370034185200834</stand>
        <channel-parameters>0.0818235238901119 0.5182744264666325 0.08922859727275902 0.06265983742127108 0.06579564833392168 0.0002002459061636757 0.2657561535153691</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="1.0158842214769004" sigma-channel="1.0372671094551886" sigma-noise="0.3000860077708409" total="1.4825637995928174">
        <stand>2.9909658049775708e-06 8.185990066321113e-09 0.00034497082075513974 1.9700305428861595e-08 4.377777332891493e-21 0.00024121270911557765 1.0158841336778002 3.4497082075513966e-05</stand>
        <channel-parameters>0.08181315400749889 0.00033285347455822207 6.436536460679925e-05 0.08979818886467872 0.08918264451248238 1.0262613168432837 7.043824507686262e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="0.8724146224298779" sigma-channel="0.6831597993512051" sigma-noise="0.2990159518136188" total="1.147704284351178">
        <stand>1.318621210892367e-06 1.168365167063351e-05 0.4933043364862447 2.8117735859818313e-05 7.313489693933995e-21 0.7178610800138091 0.0002867436572154483 0.04933043364862445</stand>
        <channel-parameters>0.08187205790184238 0.5015094234076983 0.08983588361459889 0.06585152334996183 0.06232128510134951 0.000296150907920351 0.43840807066408327</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="1.0154925193915418" sigma-channel="1.0368664858426535" sigma-noise="0.34422809656423803" total="1.491579749416072">
        <stand>3.848291369724828e-07 6.19527452203638e-09 0.00026093385997652335 1.4909473296566282e-08 5.956647846393343e-21 0.0005592515380504576 1.015492331536977 2.6093385997652335e-05</stand>
        <channel-parameters>0.08182807441522184 0.00028373898067493087 4.872482240731743e-05 0.08981448737837121 0.08919902696016908 1.0258523696251702 1.2372956761775804e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="0.8723719203650169" sigma-channel="0.601588276872108" sigma-noise="0.3302689828720116" total="1.1099634333430144">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.4938163360802698 2.814030315323386e-05 1.0265934802450687e-21 0.7174535536065181 0.00021309651772497245 0.04938163360802697</stand>
        <channel-parameters>0.0818235238901119 0.5180946928780986 0.08922859727275902 0.06265983742127108 0.06579564833392168 0.00022977817963203018 0.26565793247160496</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="1.015553761180228" sigma-channel="1.0369368373995247" sigma-noise="0.3000860077708409" total="1.482106291283887">
        <stand>2.9909658049775708e-06 8.185990066320077e-09 0.00034493148200061513 1.9700305428861595e-08 4.377777332891493e-21 0.0002455174876485228 1.0155536723344663 3.4493148200061506e-05</stand>
        <channel-parameters>0.08181315400749889 0.0003945943291753349 6.436536460679925e-05 0.08979818886467872 0.08918264451248238 1.0259274798611584 7.169531418509276e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="2.617802521146412" sigma-channel="2.0046246290720777" sigma-noise="0.2990159518136188" total="3.3107129870530727">
        <stand>1.318621210892367e-06 1.1683651670633508e-05 1.480145116850832 2.8117735859818316e-05 1.3792689855165307e-21 2.1541010434618344 0.0009331353370363927 0.1480145116850832</stand>
        <channel-parameters>0.08187205790184236 1.50495130640125 0.08983588361459889 0.06585152334996185 0.062321285101349475 0.0009637488757711297 1.3155404419771928</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="3.047101291425801" sigma-channel="3.081875447732257" sigma-noise="0.34422809656423803" total="4.3475597221899">
        <stand>3.8482913697248305e-07 6.195274522036768e-09 0.0007826253484807961 1.4909473296568813e-08 1.0549725703853269e-20 0.001621334100639707 3.0471007585665606 7.826253484807963e-05</stand>
        <channel-parameters>0.08182807441522184 0.0008172679594015819 4.872482240731742e-05 0.08981448737837114 0.08919902696016904 3.0781872364619995 3.5870615203542967e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="2.617419479653605" sigma-channel="1.7536560371748549" sigma-noise="0.3302689828720116" total="3.1678497171168454">
        <stand>1.5676717442356607e-06 1.1693028968888633e-05 1.4812170315631377 2.8140303153233854e-05 3.2124246970214476e-22 2.1528911854399335 0.0005845130322129531 0.14812170315631376</stand>
        <channel-parameters>0.08182352389011191 1.5546435458113634 0.08922859727275909 0.06265983742127108 0.0657956483339217 0.0006302699919593814 0.797170239502343</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="3.0473222041159764" sigma-channel="3.082136739497135" sigma-noise="0.3000860077708409" total="4.34462784467394">
        <stand>2.990965804977573e-06 8.185990066320651e-09 0.0010348731195161669 1.9700305428859867e-08 1.3348632523242915e-20 0.0007279429058796779 3.0473219396900677 0.00010348731195161666</stand>
        <channel-parameters>0.08181315400749885 0.0010603012782917788 6.436536460679926e-05 0.08979818886467877 0.08918264451248238 3.078450113547727 2.125718043388135e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="2.617523202851757" sigma-channel="2.0043620530957686" sigma-noise="0.2990159518136188" total="3.3103331398511253">
        <stand>1.318621210892367e-06 1.1683651670633508e-05 1.4800290808330157 2.8117735859818316e-05 8.81386522452027e-22 2.153842141751631 0.0008966831543413686 0.14800290808330158</stand>
        <channel-parameters>0.08187205790184236 1.504739788312172 0.08983588361459889 0.06585152334996185 0.062321285101349475 0.0009261007997660913 1.3153823269847211</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="3.0467894246679403" sigma-channel="3.081560765576362" sigma-noise="0.34422809656423803" total="4.347118072087784">
        <stand>3.8482913697248305e-07 6.195274522037174e-09 0.0007827134507826872 1.4909473296568506e-08 1.4640435670653516e-20 0.0016495443573955398 3.046788876588746 7.82713450782687e-05</stand>
        <channel-parameters>0.08182807441522184 0.0008342424507131874 4.872482240731742e-05 0.08981448737837114 0.08919902696016904 3.077872172668755 3.6494742744435315e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="2.6172675977870887" sigma-channel="1.7534520625490153" sigma-noise="0.3302689828720116" total="3.1676113106141837">
        <stand>1.5676717442356607e-06 1.1693028968888633e-05 1.4813330022336966 2.814030315323385e-05 2.4723291438174553e-22 2.1526259231297438 0.0006119012926939353 0.1481333002233697</stand>
        <channel-parameters>0.08182352389011191 1.5544638122228298 0.08922859727275909 0.06265983742127108 0.0657956483339217 0.000659802265427736 0.7970720184585787</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="3.046991743819303" sigma-channel="3.081803323730091" sigma-noise="0.3000860077708409" total="4.344159530348382">
        <stand>2.990965804977573e-06 8.185990066320625e-09 0.0010348337887510974 1.9700305428860486e-08 1.1841528851263874e-20 0.0007322476844126233 3.0469914783467313 0.0001034833788751097</stand>
        <channel-parameters>0.08181315400749885 0.001122042132908892 6.436536460679926e-05 0.08979818886467877 0.08918264451248238 3.0781162765655994 2.138288734470355e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="5.235465359878162" sigma-channel="4.000505623081522" sigma-noise="0.2990159518136188" total="6.595722349692265">
        <stand>1.3186212108923666e-06 1.1683651670633507e-05 2.960232175909663 2.8117735859818316e-05 1.1168714711987518e-21 4.308072636068568 0.0018480445827252733 0.2960232175909662</stand>
        <channel-parameters>0.08187205790184239 3.009796853757961 0.08983588361459889 0.06585152334996183 0.062321285101349516 0.0019086737135397402 2.63100182645815</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="6.0940466494230865" sigma-channel="6.158062087151151" sigma-noise="0.34422809656423803" total="8.670503227438266">
        <stand>3.848291369724828e-07 6.1952745220369055e-09 0.0015652947783185217 1.490947329656788e-08 1.5501637768927253e-20 0.0032567733296573306 6.094045576144214 0.0001565294778318522</stand>
        <channel-parameters>0.08182807441522183 0.0016430231644589668 4.8724822407317434e-05 0.08981448737837124 0.08919902696016907 6.156216941027377 7.205329417753222e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="5.234763036418868" sigma-channel="3.497397050822779" sigma-noise="0.3302689828720116" total="6.304253150025661">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 2.9624920882222434 2.814030315323385e-05 1.934288086814894e-21 4.305649739724771 0.0011827201946663975 0.29624920882222433</stand>
        <channel-parameters>0.08182352389011188 3.10919722482846 0.08922859727275899 0.06265983742127108 0.06579564833392167 0.0012753061206529405 1.5942913684828046</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="6.094479178080226" sigma-channel="6.1585777836471385" sigma-noise="0.3000860077708409" total="8.669533342766805">
        <stand>2.9909658049775708e-06 8.185990066320564e-09 0.0020697265601651972 1.9700305428859057e-08 1.2918031474106045e-20 0.0014580382010258286 6.094478648708466 0.00020697265601651968</stand>
        <channel-parameters>0.08181315400749892 0.0021514729838921134 6.436536460679923e-05 0.08979818886467872 0.08918264451248238 6.156733308604389 4.257721432317373e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="5.235186087021924" sigma-channel="4.0002424817906626" sigma-noise="0.2990159518136188" total="6.595341069141886">
        <stand>1.3186212108923666e-06 1.1683651670633508e-05 2.960116219458032 2.8117735859818316e-05 4.440573319223953e-22 4.307813734358363 0.0018115924000302493 0.29601162194580327</stand>
        <channel-parameters>0.08187205790184239 3.0095853356688838 0.08983588361459889 0.06585152334996183 0.062321285101349516 0.0018710256375347018 2.630843711465678</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="6.093734782665207" sigma-channel="6.157747122318173" sigma-noise="0.34422809656423803" total="8.670060334642761">
        <stand>3.848291369724828e-07 6.195274522036936e-09 0.0015653828202084454 1.490947329656754e-08 1.2056829375832309e-20 0.0032849835864131633 6.093733694166398 0.00015653828202084451</stand>
        <channel-parameters>0.08182807441522183 0.0016599976557705718 4.8724822407317434e-05 0.08981448737837124 0.08919902696016907 6.155901877234132 7.267742171842427e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="5.234611109097366" sigma-channel="3.4971925038491993" sigma-noise="0.3302689828720116" total="6.304013521044502">
        <stand>1.5676717442356596e-06 1.1693028968888631e-05 2.9626079793714255 2.814030315323384e-05 5.147553801510437e-22 4.305384477414581 0.0012101084551473793 0.2962607979371425</stand>
        <channel-parameters>0.08182352389011188 3.1090174912399258 0.08922859727275899 0.06265983742127108 0.06579564833392167 0.0013048383941212946 1.5941931474390398</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="6.094148717783564" sigma-channel="6.15824406853315" sigma-noise="0.3000860077708409" total="8.669063975663498">
        <stand>2.9909658049775708e-06 8.1859900663205e-09 0.002069687256369331 1.970030542885999e-08 1.2918031474106045e-20 0.0014623429795587739 6.094148187365132 0.00020696872563693303</stand>
        <channel-parameters>0.08181315400749892 0.0022132138385092277 6.436536460679923e-05 0.08979818886467872 0.08918264451248238 6.1563994716222625 4.2702921233996226e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="0.21821199462978255" sigma-channel="0.2253320101853481" sigma-noise="0.2990159518136188" total="0.43336073755415644">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.12328256039471443 2.8117735859818313e-05 6.428625212975552e-21 0.1796270835723295 9.44685284882301e-05 0.012328256039471448</stand>
        <channel-parameters>0.08187205790184235 0.12548444344074738 0.08983588361459889 0.06585152334996182 0.06232128510134951 9.756777448321402e-05 0.1097008395363155</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="0.2540680469660995" sigma-channel="0.29764628444979" sigma-noise="0.34422809656423803" total="0.5211879369288701">
        <stand>3.848291369724828e-07 6.195274522038332e-09 6.526651111719414e-05 1.4909473296572592e-08 4.3598356225107904e-21 0.0001221814740402188 0.25406800912037814 6.526651111719415e-06</stand>
        <channel-parameters>0.08182807441522184 8.13695703618736e-05 4.8724822407333365e-05 0.08981448737837118 0.08919902696016907 0.25666000727707 2.703159479226335e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="0.21825420351615418" sigma-channel="0.21009683630156206" sigma-noise="0.3302689828720116" total="0.44816646351964945">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.12349758323593699 2.814030315323385e-05 4.842549105338874e-21 0.1795291773454979 3.6156466630607314e-05 0.012349758323593694</stand>
        <channel-parameters>0.0818235238901119 0.12965139198793244 0.08922859727275906 0.06265983742127108 0.06579564833392167 3.898687399026227e-05 0.06647587127025385</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="0.2540949779923624" sigma-channel="0.29765867277198155" sigma-noise="0.3000860077708409" total="0.49316990518193415">
        <stand>2.9909658049775708e-06 8.18599006632253e-09 8.62181179991175e-05 1.970030542886307e-08 1.6685790654053643e-21 5.8688885329039956e-05 0.2540949564232003 8.621811799911752e-06</stand>
        <channel-parameters>0.08181315400749889 9.103559843551906e-05 6.436536460681516e-05 0.08979818886467872 0.08918264451248238 0.2566905180791178 1.713816033526628e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="0.21806522248112412" sigma-channel="0.22516524824178658" sigma-noise="0.2990159518136188" total="0.43320014971203774">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.12339862274560619 2.8117735859818306e-05 2.757530501944301e-21 0.1793681818621259 5.801634579320612e-05 0.012339862274560623</stand>
        <channel-parameters>0.08187205790184235 0.1253231477853712 0.08983588361459889 0.06585152334996182 0.06232128510134951 5.99196984781757e-05 0.10954272454384398</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="0.2537561801630036" sigma-channel="0.29737464233654837" sigma-noise="0.34422809656423803" total="0.5208808494655445">
        <stand>3.848291369724828e-07 6.195274522038849e-09 6.517838882147218e-05 1.4909473296569528e-08 1.124945240870068e-20 0.00015039173079605173 0.25375612714256396 6.51783888214722e-06</stand>
        <channel-parameters>0.08182807441522184 5.625629714773548e-05 4.8724822407333365e-05 0.08981448737837118 0.08919902696016907 0.25634494348382614 3.327287020113252e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="0.21796972768227943" sigma-channel="0.20993593020206963" sigma-noise="0.3302689828720116" total="0.44795256224628116">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.12338158624713257 2.814030315323385e-05 4.842549105338874e-21 0.17926391503530856 6.354472711158943e-05 0.012338158624713252</stand>
        <channel-parameters>0.0818235238901119 0.12944088784825034 0.08922859727275906 0.06265983742127108 0.06579564833392167 6.85191474586168e-05 0.0663776502264897</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="0.25376451772271075" sigma-channel="0.29737083130270703" sigma-noise="0.3000860077708409" total="0.49282598736728994">
        <stand>2.9909658049775708e-06 8.185990066322013e-09 8.62574576898639e-05 1.9700305428860006e-08 3.965117994135328e-21 6.299366386198513e-05 0.25376449507986626 8.625745768986389e-06</stand>
        <channel-parameters>0.08181315400749889 9.082635249791518e-05 6.436536460681516e-05 0.08979818886467872 0.08918264451248238 0.25635668109699267 1.839522944353976e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="0.8726276832737981" sigma-channel="0.6833981286903391" sigma-noise="0.2990159518136188" total="1.1480081077031894">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.4933043364862447 2.8117735859818306e-05 2.7491115646025753e-21 0.7181199817240126 0.00032319583991038443 0.04933043364862448</stand>
        <channel-parameters>0.08187205790184238 0.5016958302799251 0.08983588361459889 0.06585152334996183 0.06232128510134951 0.00033379898392529866 0.4385661856565547</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="1.015804386172229" sigma-channel="1.037178205002641" sigma-noise="0.34422809656423803" total="1.492008767522322">
        <stand>3.8482913697248263e-07 6.195274522038591e-09 0.0002609338599766088 1.4909473296574643e-08 5.956647846393343e-21 0.0005310412812946246 1.0158042135147916 2.609338599766088e-05</stand>
        <channel-parameters>0.08182807441522184 0.00028780837162628727 4.8724822407333365e-05 0.08981448737837121 0.08919902696016908 1.0261674334184143 1.1748829228235307e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="0.8725900834051681" sigma-channel="0.6017996812759877" sigma-noise="0.3302689828720116" total="1.1102494814627168">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 0.4938163360802698 2.814030315323386e-05 5.590962848975717e-21 0.7177188159167076 0.0001857082572439024 0.04938163360802696</stand>
        <channel-parameters>0.0818235238901119 0.5182898117422066 0.08922859727275902 0.06265983742127108 0.06579564833392168 0.00020024590616358085 0.2657561535153691</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="1.015884221463409" sigma-channel="1.037267119857408" sigma-noise="0.3000860077708409" total="1.4825638068614249">
        <stand>2.9909658049775708e-06 8.18599006632294e-09 0.0003449314820007006 1.9700305428863282e-08 4.377777332891493e-21 0.0002412127091155776 1.0158841336778002 3.449314820007006e-05</stand>
        <channel-parameters>0.08181315400749889 0.0003638285248356703 6.436536460681516e-05 0.08979818886467872 0.08918264451248238 1.0262613168432837 7.043824500347078e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="0.8724809095245848" sigma-channel="0.6831782337749935" sigma-noise="0.2990159518136188" total="1.1477656450808111">
        <stand>1.3186212108923675e-06 1.1683651670633512e-05 0.49342039607503796 2.8117735859818306e-05 2.7491115646025753e-21 0.7178610800138091 0.00028674365721536037 0.049342039607503795</stand>
        <channel-parameters>0.08187205790184238 0.501534534624549 0.08983588361459889 0.06585152334996183 0.06232128510134951 0.00029615090792026026 0.43840807066408327</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="1.0154925193686766" sigma-channel="1.0368664802975351" sigma-noise="0.34422809656423803" total="1.4915797455458355">
        <stand>3.8482913697248263e-07 6.195274522038074e-09 0.0002608457397780567 1.490947329656852e-08 5.956647846393343e-21 0.0005592515380504576 1.015492331536977 2.6084573977805666e-05</stand>
        <channel-parameters>0.08182807441522184 0.00026269509841214916 4.8724822407333365e-05 0.08981448737837121 0.08919902696016908 1.0258523696251702 1.2372956769122976e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="0.8723056091439777" sigma-channel="0.6015750269479375" sigma-noise="0.3302689828720116" total="1.1099041354273669">
        <stand>1.5676717442356596e-06 1.169302896888863e-05 0.4937003418520084 2.814030315323386e-05 9.9788499151579e-22 0.7174535536065182 0.00021309651772488458 0.04937003418520083</stand>
        <channel-parameters>0.0818235238901119 0.5180793076025243 0.08922859727275902 0.06265983742127108 0.06579564833392168 0.00022977817963193542 0.26565793247160496</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="1.015553761193724" sigma-channel="1.0369368260749658" sigma-noise="0.3000860077708409" total="1.4821062833700505">
        <stand>2.9909658049775708e-06 8.185990066321905e-09 0.0003449708207552252 1.9700305428860218e-08 4.377777332891493e-21 0.0002455174876485228 1.0155536723344663 3.4497082075522524e-05</stand>
        <channel-parameters>0.08181315400749889 0.0003636192788980666 6.436536460681516e-05 0.08979818886467872 0.08918264451248238 1.0259274798611584 7.169531411174584e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="2.6177362583014947" sigma-channel="2.0046057771531363" sigma-noise="0.2990159518136188" total="3.310649177919799">
        <stand>1.318621210892367e-06 1.168365167063351e-05 1.4800290808330157 2.8117735859818306e-05 1.1973989134933907e-22 2.1541010434618344 0.0009331353370361289 0.14800290808330158</stand>
        <channel-parameters>0.08187205790184236 1.5049261951843997 0.08983588361459889 0.06585152334996185 0.062321285101349475 0.0009637488757708575 1.3155404419771928</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="3.0471012914486573" sigma-channel="3.081875453384631" sigma-noise="0.34422809656423803" total="4.3475597262127454">
        <stand>3.848291369724829e-07 6.195274522038458e-09 0.0007827134507829438 1.4909473296569892e-08 1.4640435670653516e-20 0.001621334100639707 3.0471007585665606 7.827134507829435e-05</stand>
        <channel-parameters>0.08182807441522184 0.0008383118416647235 4.8724822407333386e-05 0.08981448737837114 0.08919902696016904 3.0781872364619995 3.5870615225593845e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="2.6174857663554287" sigma-channel="1.753669676477091" sigma-noise="0.3302689828720116" total="3.1679120367074343">
        <stand>1.5676717442356607e-06 1.1693028968888625e-05 1.4813330022336966 2.8140303153233865e-05 8.212011951495717e-22 2.152891185439932 0.0005845130322126892 0.1481333002233697</stand>
        <channel-parameters>0.08182352389011191 1.5546589310869372 0.08922859727275909 0.06265983742127108 0.0657956483339217 0.0006302699919590968 0.7971702395023431</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="3.0473222041024868" sigma-channel="3.0821367503086643" sigma-noise="0.3000860077708409" total="4.344627852334321">
        <stand>2.990965804977573e-06 8.185990066321846e-09 0.001034833788751354 1.9700305428862792e-08 1.1841528851263874e-20 0.0007279429058796778 3.0473219396900677 0.00010348337887513535</stand>
        <channel-parameters>0.08181315400749885 0.0010912763285694073 6.436536460681514e-05 0.08979818886467877 0.08918264451248238 3.078450113547727 2.125718041186828e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="2.617589471090056" sigma-channel="2.0043809049716863" sigma-noise="0.2990159518136188" total="3.3103969536621496">
        <stand>1.318621210892367e-06 1.1683651670633512e-05 1.480145116850832 2.8117735859818313e-05 8.423843278158508e-22 2.15384214175163 0.0008966831543411051 0.1480145116850832</stand>
        <channel-parameters>0.08187205790184236 1.504764899529023 0.08983588361459889 0.06585152334996185 0.062321285101349475 0.0009261007997658191 1.3153823269847211</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="3.0467894246450817" sigma-channel="3.0815607599512003" sigma-noise="0.34422809656423803" total="4.34711806808423">
        <stand>3.848291369724829e-07 6.19527452203876e-09 0.0007826253484810529 1.490947329657004e-08 1.0549725703853269e-20 0.00164954435739554 3.046788876588746 7.826253484810528e-05</stand>
        <channel-parameters>0.08182807441522184 0.0008131985684505852 4.8724822407333386e-05 0.08981448737837114 0.08919902696016904 3.077872172668755 3.649474276648022e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="2.617201305559638" sigma-channel="1.753438423266087" sigma-noise="0.3302689828720116" total="3.167548986054714">
        <stand>1.5676717442356607e-06 1.169302896888863e-05 1.4812170315631377 2.814030315323386e-05 1.6857148005150588e-22 2.1526259231297433 0.0006119012926936714 0.14812170315631376</stand>
        <channel-parameters>0.08182352389011191 1.5544484269472552 0.08922859727275909 0.06265983742127108 0.0657956483339217 0.0006598022654274515 0.7970720184585793</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="3.0469917438327943" sigma-channel="3.081803312608166" sigma-noise="0.3000860077708409" total="4.344159522467806">
        <stand>2.990965804977573e-06 8.18599006632249e-09 0.0010348731195164234 1.9700305428861522e-08 1.3348632523242915e-20 0.0007322476844126229 3.0469914783467313 0.00010348731195164234</stand>
        <channel-parameters>0.08181315400749885 0.0010910670826318031 6.436536460681514e-05 0.08979818886467877 0.08918264451248238 3.0781162765655994 2.138288732269669e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="5.23539914112247" sigma-channel="4.000486730588481" sigma-noise="0.2990159518136188" total="6.595658328621899">
        <stand>1.3186212108923668e-06 1.1683651670633514e-05 2.960116219458032 2.811773585981831e-05 3.4713004498289517e-22 4.308072636068567 0.0018480445827247461 0.29601162194580327</stand>
        <channel-parameters>0.08187205790184239 3.0097717425411106 0.08983588361459889 0.06585152334996183 0.062321285101349516 0.0019086737135391959 2.63100182645815</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="6.094046649445928" sigma-channel="6.158062092801794" sigma-noise="0.34422809656423803" total="8.670503231467581">
        <stand>3.8482913697248263e-07 6.195274522038382e-09 0.0015653828202089578 1.490947329656981e-08 1.2056829375832309e-20 0.00325677332965733 6.094045576144214 0.0001565382820208958</stand>
        <channel-parameters>0.08182807441522183 0.001664067046722378 4.872482240733336e-05 0.08981448737837124 0.08919902696016907 6.156216941027377 7.205329422163128e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="5.234829279048144" sigma-channel="3.4974107283893345" sigma-noise="0.3302689828720116" total="6.304315742797138">
        <stand>1.5676717442356596e-06 1.1693028968888628e-05 2.9626079793714255 2.814030315323386e-05 9.492986996352343e-23 4.305649739724772 0.0011827201946658695 0.2962607979371425</stand>
        <channel-parameters>0.08182352389011188 3.109212610104034 0.08922859727275899 0.06265983742127108 0.06579564833392167 0.0012753061206523713 1.5942913684828048</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="6.094479178066745" sigma-channel="6.158577794546036" sigma-noise="0.3000860077708409" total="8.66953335049958">
        <stand>2.9909658049775708e-06 8.185990066322196e-09 0.002069687256369845 1.9700305428860665e-08 1.2918031474106045e-20 0.0014580382010258282 6.094478648708466 0.00020696872563698447</stand>
        <channel-parameters>0.08181315400749892 0.0021824480341700123 6.436536460681516e-05 0.08979818886467872 0.08918264451248238 6.156733308604389 4.257721427915031e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="5.2352523084724565" sigma-channel="4.000261374267097" sigma-noise="0.2990159518136188" total="6.595405092582143">
        <stand>1.3186212108923668e-06 1.1683651670633512e-05 2.960232175909663 2.8117735859818306e-05 5.086054384092208e-22 4.307813734358363 0.001811592400029722 0.2960232175909662</stand>
        <channel-parameters>0.08187205790184239 3.009610446885735 0.08983588361459889 0.06585152334996183 0.062321285101349516 0.0018710256375341573 2.6308437114656784</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="6.093734782642365" sigma-channel="6.157747116681148" sigma-noise="0.34422809656423803" total="8.670060330623116">
        <stand>3.8482913697248263e-07 6.195274522038389e-09 0.0015652947783190345 1.490947329657101e-08 1.5501637768927253e-20 0.0032849835864131637 6.093733694166398 0.00015652947783190344</stand>
        <channel-parameters>0.08182807441522183 0.00163895377350824 4.872482240733336e-05 0.08981448737837124 0.08919902696016907 6.155901877234132 7.267742176251789e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="5.234544863707173" sigma-channel="3.497178826287555" sigma-noise="0.3302689828720116" total="6.303950925748428">
        <stand>1.5676717442356596e-06 1.1693028968888625e-05 2.9624920882222434 2.814030315323385e-05 1.1430481463049726e-21 4.305384477414582 0.0012101084551468517 0.29624920882222433</stand>
        <channel-parameters>0.08182352389011188 3.1090021059643513 0.08922859727275899 0.06265983742127108 0.06579564833392167 0.0013048383941207256 1.5941931474390403</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="6.0941487177970455" sigma-channel="6.158244057478914" sigma-noise="0.3000860077708409" total="8.669063967820376">
        <stand>2.9909658049775708e-06 8.185990066322036e-09 0.0020697265601657107 1.970030542886228e-08 1.2918031474106045e-20 0.0014623429795587734 6.094148187365132 0.00020697265601657102</stand>
        <channel-parameters>0.08181315400749892 0.002182238788232409 6.436536460681516e-05 0.08979818886467872 0.08918264451248238 6.1563994716222625 4.270292118997817e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="0.2539588469110174" sigma-channel="0.23982143759219898" sigma-noise="0.2990159518136188" total="0.45980425975861394">
        <stand>2.5459939940672213e-06 4.965617034947226e-09 5.484207219033387e-06 1.1950194348958175e-08 5.786201597776666e-21 0.17962708357232945 0.1795249473884156 5.48420721903336e-07</stand>
        <channel-parameters>0.08187205790184235 5.348266092011317e-05 3.8180750898916245e-05 0.0931846034764715 0.0880302056318582 0.18541465460728662 4.6623467808315595e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="0.1754479120185723" sigma-channel="0.23957614511085257" sigma-noise="0.34422809656423803" total="0.4546115722263253">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680846e-05 3.504240308731023e-26 0.00012218147404023435 9.793532112661663e-05 0.017457712258469853</stand>
        <channel-parameters>0.08182807441522184 0.18380647933837682 0.13006172335367527 1.4560602589119033e-05 8.129383146014148e-05 9.893445585717194e-05 7.215574380329168e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="0.25399277953653004" sigma-channel="0.2464775325694384" sigma-noise="0.3302689828720116" total="0.4840879126414169">
        <stand>1.9232941231933906e-06 3.2467347885062686e-09 9.239987144945748e-05 7.813552968171436e-09 1.345628278552713e-21 0.17952917734549786 0.17967080428252222 9.239987144945747e-06</stand>
        <channel-parameters>0.0818235238901119 3.378178514822191e-05 2.477558138835975e-05 0.08870098593986188 0.09303035462434874 0.1937358281675134 1.8457965376105257e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="0.17546002002562247" sigma-channel="0.23958715508615205" sigma-noise="0.3000860077708409" total="0.4221845989250542">
        <stand>1.4252331590528043e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 1.4016961234924092e-24 5.868888532902438e-05 0.00010442543771963883 0.017458919936053377</stand>
        <channel-parameters>0.08181315400749889 0.18384411023824457 0.13003821994723472 6.596319796387365e-05 2.2774911396736678e-05 0.00010549213603535065 3.46244580136471e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="0.2535872465369942" sigma-channel="0.23960857516752007" sigma-noise="0.2990159518136188" total="0.4594880850892956">
        <stand>2.5459939940672213e-06 4.965617034946708e-09 0.0001105781436727129 1.1950194348958175e-08 3.399954117143188e-21 0.1793681818621259 0.17925829014415548 1.1057814367271295e-05</stand>
        <channel-parameters>0.08187205790184235 5.311196228461125e-05 3.8180750898916245e-05 0.0931846034764715 0.0880302056318582 0.185139249090882 4.655626805585549e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="0.17544784232046426" sigma-channel="0.2393869569459158" sigma-noise="0.34422809656423803" total="0.4545118733267269">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680846e-05 4.4503851920884e-24 0.00015039173079606726 9.23100501905093e-05 0.017457703446240282</stand>
        <channel-parameters>0.08182807441522184 0.18355981615478684 0.13006172335367527 1.4560602589119033e-05 8.129383146014148e-05 9.325179598828334e-05 8.881565133091455e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="0.2536139836168619" sigma-channel="0.24624841196280364" sigma-noise="0.3302689828720116" total="0.48377260580517545">
        <stand>1.9232941231933906e-06 3.2467347885062686e-09 2.359711735495021e-05 7.813552968169904e-09 5.93870613601264e-21 0.17926391503530856 0.17940039265881286 2.3597117354950217e-06</stand>
        <channel-parameters>0.0818235238901119 3.8158848935205014e-05 2.477558138835975e-05 0.08870098593986188 0.09303035462434874 0.1934442481299293 1.843069291482929e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="0.1754600915168528" sigma-channel="0.23938001995459074" sigma-noise="0.3000860077708409" total="0.4220671151942589">
        <stand>1.4252331590528043e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169755e-05 2.523053022286337e-24 6.299366386196959e-05 0.0001469511097159687 0.01745892387002245</stand>
        <channel-parameters>0.08181315400749889 0.18357405821272868 0.13003821994723472 6.596319796387365e-05 2.2774911396736678e-05 0.00014845220470440299 3.7164131799175596e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="1.0152779618184022" sigma-channel="0.7566906298791242" sigma-noise="0.2990159518136188" total="1.3010690175928405">
        <stand>2.5459939940672217e-06 4.9656170349479565e-09 0.0001521580785107308 1.1950194348957456e-08 4.7724949612669555e-21 0.7181199817240126 0.7176998036872722 1.521580785107308e-05</stand>
        <channel-parameters>0.08187205790184238 0.00021337459572719978 3.8180750898916245e-05 0.0931846034764715 0.0880302056318582 0.7412455101545395 0.0001863930716045723</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="0.7017915213864765" sigma-channel="0.7507498702634829" sigma-noise="0.34422809656423803" total="1.083803344548641">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680847e-05 8.830685578002179e-24 0.0005310412812946868 0.0003833033781023055 0.06983083581543019</stand>
        <channel-parameters>0.08182807441522184 0.7348559225781222 0.13006172335367527 1.4560602589119033e-05 8.12938314601415e-05 0.00038721383362535486 0.0003136128365046011</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="1.0154028991442252" sigma-channel="0.7893523181252446" sigma-noise="0.3302689828720116" total="1.3278545593428177">
        <stand>1.9232941231933906e-06 3.2467347885067165e-09 0.00019560262231973 7.81355296816952e-09 9.97559097167078e-21 0.7177188159167074 0.7182775996945248 1.9560262231973002e-05</stand>
        <channel-parameters>0.0818235238901119 0.00014169273627336233 2.4775581388359746e-05 0.08870098593986188 0.09303035462434874 0.7745059426136771 7.379095281250709e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="0.7018401625864257" sigma-channel="0.7508571747243215" sigma-noise="0.3000860077708409" total="1.0707089813362787">
        <stand>1.425233159052804e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169756e-05 4.48542759517571e-24 0.0002412127091155154 0.00048149025887305017 0.06983568564521395</stand>
        <channel-parameters>0.08181315400749889 0.7349713629147044 0.13003821994723472 6.596319796387362e-05 2.277491139673668e-05 0.000486408647144981 0.0001423073427328811</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="1.014906361434551" sigma-channel="0.7564208476813329" sigma-noise="0.2990159518136188" total="1.3006221437167176">
        <stand>2.5459939940672217e-06 4.965617034946922e-09 0.0002682176673039873 1.195019434896205e-08 1.7941710380702838e-22 0.7178610800138093 0.717433146443012 2.6821766730398728e-05</stand>
        <channel-parameters>0.08187205790184238 0.00021300389709169785 3.8180750898916245e-05 0.0931846034764715 0.0880302056318582 0.740970104638135 0.00018632587185211214</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="0.7017914516904739" sigma-channel="0.7505084350620148" sigma-noise="0.34422809656423803" total="1.083636071395418">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680848e-05 2.102544185238614e-24 0.0005592515380505197 0.0003776781071661983 0.06983082700341033</stand>
        <channel-parameters>0.08182807441522184 0.7346092593945324 0.13006172335367527 1.4560602589119033e-05 8.12938314601415e-05 0.0003815311737564663 0.00033027274403222396</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="1.0150241032155596" sigma-channel="0.7890662250156413" sigma-noise="0.3302689828720116" total="1.327394831471141">
        <stand>1.9232941231933906e-06 3.246734788506199e-09 7.960839405829884e-05 7.813552968172583e-09 7.894352567509249e-22 0.7174535536065181 0.7180071880708156 7.960839405829884e-06</stand>
        <channel-parameters>0.0818235238901119 0.00014606980006034542 2.4775581388359746e-05 0.08870098593986188 0.09303035462434874 0.7742143625760934 7.376368035123111e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="0.7018402340767177" sigma-channel="0.7505928677517045" sigma-noise="0.3000860077708409" total="1.0705236939687186">
        <stand>1.425233159052804e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.364070696381783e-24 0.00024551748764846057 0.0005240159308693799 0.0698356895790894</stand>
        <channel-parameters>0.08181315400749889 0.7347013108891886 0.13003821994723472 6.596319796387362e-05 2.277491139673668e-05 0.0005293687158140334 0.0001448470165184096</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="3.045462280581733" sigma-channel="2.228657851441826" sigma-noise="0.2990159518136188" total="3.785652765465738">
        <stand>2.5459939940672213e-06 4.965617034948046e-09 0.0005725456098137872 1.195019434895418e-08 7.535518359895193e-21 2.1541010434618344 2.1528327538175565 5.725456098137872e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006397530885460975 3.818075089891623e-05 0.0931846034764715 0.08803020563185814 2.223461124947214 0.0005591120150612567</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="2.105374490518505" sigma-channel="2.209670943257603" sigma-noise="0.34422809656423803" total="3.071439467947763">
        <stand>2.7249562998547034e-06 1.653711683645174e-05 2.094924986333759 3.979802686680847e-05 5.256360463096535e-24 0.0016213341006398934 0.001144284863370809 0.20949249863337588</stand>
        <channel-parameters>0.08182807441522184 2.2043211045507767 0.1300617233536753 1.4560602589119033e-05 8.129383146014147e-05 0.0011559588410071757 0.0009574984170414263</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="3.0458298970356754" sigma-channel="2.328217780486278" sigma-noise="0.3302689828720116" total="3.8479547029683334">
        <stand>1.9232941231933906e-06 3.246734788506486e-09 0.0004708018598465783 7.813552968172368e-09 1.0119124654716402e-20 2.1528911854399335 2.154562387459866 4.708018598465782e-05</stand>
        <channel-parameters>0.08182352389011191 0.00042945527260707003 2.4775581388359733e-05 0.08870098593986195 0.09303035462434875 2.323226247803448 0.00022134558597624522</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="2.1055205548529834" sigma-channel="2.209991200282158" sigma-noise="0.3000860077708409" total="3.06713702404911">
        <stand>1.4252331590528034e-06 1.653826686499576e-05 2.0950706086991677 3.980079451169756e-05 6.5178869742397045e-24 0.0007279429058794913 0.0014869964486154802 0.20950706086991674</stand>
        <channel-parameters>0.08181315400749885 2.204644036718597 0.13003821994723477 6.596319796387361e-05 2.2774911396736688e-05 0.0015021860101039957 0.0004294617019841718</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="3.045090680192403" sigma-channel="2.2283830880648714" sigma-noise="0.2990159518136188" total="3.7851920660921774">
        <stand>2.5459939940672213e-06 4.965617034947742e-09 0.0006885816276303671 1.1950194348955973e-08 9.903824130147969e-21 2.1538421417516305 2.1525660965732953 6.885816276303672e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006393823899105953 3.818075089891623e-05 0.0931846034764715 0.08803020563185814 2.2231857194308082 0.0005590448153087966</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="2.1053744208404876" sigma-channel="2.2094248816542144" sigma-noise="0.34422809656423803" total="3.0712624020207713">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 2.0949248982314566 3.979802686680847e-05 5.571742090882327e-24 0.0016495443573957263 0.0011386595924347022 0.20949248982314567</stand>
        <channel-parameters>0.08182807441522184 2.2040744413671867 0.1300617233536753 1.4560602589119033e-05 8.129383146014147e-05 0.0011502761811382875 0.0009741583245690492</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="3.0454511011096783" sigma-channel="2.3279268264626913" sigma-noise="0.3302689828720116" total="3.847478826408551">
        <stand>1.9232941231933906e-06 3.2467347885059526e-09 0.00035483118928750825 7.813552968173804e-09 9.79617386786375e-21 2.1526259231297438 2.1542919758361556 3.5483118928750846e-05</stand>
        <channel-parameters>0.08182352389011191 0.00043383233639405306 2.4775581388359733e-05 0.08870098593986195 0.09303035462434875 2.322934667765864 0.0002213183135149693</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="2.105520626335245" sigma-channel="2.209721831855491" sigma-noise="0.3000860077708409" total="3.0669429884107386">
        <stand>1.4252331590528034e-06 1.653826686499576e-05 2.0950706480299317 3.980079451169756e-05 7.46403185759708e-24 0.0007322476844124366 0.0015295221206118093 0.20950706480299322</stand>
        <channel-parameters>0.08181315400749885 2.204373984693081 0.13003821994723477 6.596319796387361e-05 2.2774911396736688e-05 0.0015451460787730472 0.00043200137576970035</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="6.090738760134828" sigma-channel="4.449385510203925" sigma-noise="0.2990159518136188" total="7.548744306310844">
        <stand>2.5459939940672213e-06 4.965617034947985e-09 0.0012031490116289464 1.1950194348956405e-08 6.889616786189891e-21 4.308072636068567 4.305532179012982 0.00012031490116289462</stand>
        <channel-parameters>0.08187205790184239 0.0012793208277744436 3.818075089891623e-05 0.09318460347647152 0.08803020563185823 4.446784547136224 0.001118190430246283</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="4.210748945429658" sigma-channel="4.411197073000068" sigma-noise="0.34422809656423803" total="6.107991427690905">
        <stand>2.7249562998547042e-06 1.6537116836451735e-05 4.1898499285861615 3.979802686680847e-05 3.784579533429505e-24 0.003256773329657703 0.0022857570912735653 0.41898499285861596</stand>
        <channel-parameters>0.08182807441522183 4.408518877509759 0.1300617233536753 1.456060258911904e-05 8.129383146014147e-05 0.002309076352079908 0.0019233267878466635</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="6.091470395265371" sigma-channel="4.648804635743673" sigma-noise="0.3302689828720116" total="7.669841831403932">
        <stand>1.9232941231933906e-06 3.2467347885062674e-09 0.0008835786237249277 7.813552968173588e-09 7.535518359895193e-21 4.305649739724772 4.308989569107874 8.835786237249279e-05</stand>
        <channel-parameters>0.08182352389011188 0.0008610990771076316 2.477558138835975e-05 0.08870098593986189 0.09303035462434876 4.6463067055881035 0.00044267753572185256</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="4.211041144635536" sigma-channel="4.4118299861860955" sigma-noise="0.3000860077708409" total="6.10632155727849">
        <stand>1.425233159052805e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 5.8871237186681195e-24 0.001458038201025455 0.0029952557332291246 0.4190141237077201</stand>
        <channel-parameters>0.08181315400749892 4.409153047424437 0.13003821994723466 6.596319796387365e-05 2.2774911396736688e-05 0.0030258520545425162 0.0008601932408611078</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="6.0903671597288085" sigma-channel="4.449110265566941" sigma-noise="0.2990159518136188" total="7.548282243988714">
        <stand>2.5459939940672213e-06 4.965617034947912e-09 0.0013191054632593622 1.1950194348955831e-08 9.257922556442665e-21 4.307813734358363 4.305265521768723 0.0001319105463259362</stand>
        <channel-parameters>0.08187205790184239 0.0012789501291389416 3.818075089891623e-05 0.09318460347647152 0.08803020563185823 4.446509141619821 0.001118123230493823</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="4.210748875812355" sigma-channel="4.410950563907507" sigma-noise="0.34422809656423803" total="6.10781335298118">
        <stand>2.7249562998547042e-06 1.653711683645174e-05 4.189849840544271 3.979802686680847e-05 7.043523020549357e-24 0.0032849835864135367 0.0022801318203374576 0.4189849840544271</stand>
        <channel-parameters>0.08182807441522183 4.408272214326169 0.1300617233536753 1.456060258911904e-05 8.129383146014147e-05 0.002303393692211019 0.0019399866953742865</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="6.091091599350208" sigma-channel="4.648513213200138" sigma-noise="0.3302689828720116" total="7.669364352149287">
        <stand>1.9232941231933906e-06 3.2467347885064374e-09 0.000767687474543245 7.81355296817201e-09 8.396720458168929e-21 4.305384477414581 4.308719157484165 7.676874745432452e-05</stand>
        <channel-parameters>0.08182352389011188 0.0008654761408946147 2.477558138835975e-05 0.08870098593986189 0.09303035462434876 4.646015125550519 0.00044265026326057653</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="4.2110412160906945" sigma-channel="4.4115601281994605" sigma-noise="0.3000860077708409" total="6.106126636452414">
        <stand>1.425233159052805e-06 1.6538266864995756e-05 4.190141276380998 3.980079451169756e-05 5.466614881620397e-24 0.0014623429795584007 0.003037781405225456 0.41901412763809975</stand>
        <channel-parameters>0.08181315400749892 4.408882995398922 0.13003821994723466 6.596319796387365e-05 2.2774911396736688e-05 0.00306881212321157 0.0008627329146466366</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="0.2539588711657803" sigma-channel="0.2398214445069323" sigma-noise="0.2990159518136188" total="0.4598042767615297">
        <stand>2.5459939940672213e-06 4.9656170349472434e-09 0.0001105781436727129 1.1950194348965087e-08 3.399954117143188e-21 0.17962708357232945 0.1795249473884156 1.1057814367271291e-05</stand>
        <channel-parameters>0.08187205790184235 7.85938777708201e-05 3.818075089891624e-05 0.09318460347647155 0.0880302056318582 0.18541465460728662 4.662346780834246e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="0.17544782345679913" sigma-channel="0.23956000030305677" sigma-noise="0.34422809656423803" total="0.4546030300879737">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457703446240286 3.979802686680847e-05 1.14763870110941e-24 0.00012218147404020324 9.793532112658554e-05 0.017457703446240282</stand>
        <channel-parameters>0.08182807441522184 0.1837854354561139 0.13006172335367527 1.4560602589119033e-05 8.129383146011965e-05 9.893445585714054e-05 7.215574380327332e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="0.25399276366851664" sigma-channel="0.24647753094093816" sigma-noise="0.3302689828720116" total="0.4840879034865726">
        <stand>1.9232941231933906e-06 3.2467347885102693e-09 2.3597117354920003e-05 7.813552968170837e-09 5.93870613601264e-21 0.17952917734549786 0.17967080428252222 2.3597117354919995e-06</stand>
        <channel-parameters>0.0818235238901119 1.8396509574098193e-05 2.4775581388381593e-05 0.08870098593986188 0.09303035462434871 0.1937358281675134 1.8457965376105244e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="0.17546005956151195" sigma-channel="0.23956338760464618" sigma-noise="0.3000860077708409" total="0.42217112791116407">
        <stand>1.4252331590528051e-06 1.6538266864995756e-05 0.17458923870022452 3.980079451169756e-05 2.5843772276891296e-24 5.868888532905552e-05 0.00010442543771960774 0.01745892387002245</stand>
        <channel-parameters>0.08181315400749889 0.18381313518796716 0.13003821994723472 6.596319796387365e-05 2.2774911396714838e-05 0.00010549213603531923 3.462445801366546e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="0.25358722224668667" sigma-channel="0.23960857091717386" sigma-noise="0.2990159518136188" total="0.45948806946727705">
        <stand>2.5459939940672213e-06 4.965617034946726e-09 5.484207219033387e-06 1.1950194348965087e-08 5.786201597776666e-21 0.17936818186212597 0.17925829014415548 5.48420721903336e-07</stand>
        <channel-parameters>0.08187205790184235 2.8000745433904293e-05 3.818075089891624e-05 0.09318460347647155 0.0880302056318582 0.185139249090882 4.6556268055882314e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="0.1754479308822279" sigma-channel="0.23940309359110098" sigma-noise="0.34422809656423803" total="0.45452040673228616">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.17457712258469857 3.979802686680847e-05 1.14763870110941e-24 0.00015039173079603622 9.231005019047824e-05 0.017457712258469853</stand>
        <channel-parameters>0.08182807441522184 0.18358086003704974 0.13006172335367527 1.4560602589119033e-05 8.129383146011965e-05 9.325179598825195e-05 8.881565133089621e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="0.25361399950857466" sigma-channel="0.24624841482754395" sigma-noise="0.3302689828720116" total="0.48377261559448215">
        <stand>1.9232941231933906e-06 3.2467347885102693e-09 9.239987144948769e-05 7.813552968170837e-09 1.345628278552713e-21 0.17926391503530856 0.17940039265881286 9.239987144948768e-06</stand>
        <channel-parameters>0.0818235238901119 5.354412450939218e-05 2.4775581388381593e-05 0.08870098593986188 0.09303035462434871 0.1934442481299293 1.843069291482929e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="0.1754600519809705" sigma-channel="0.23940377470766733" sigma-noise="0.3000860077708409" total="0.4220805719827502">
        <stand>1.4252331590528051e-06 1.6538266864995756e-05 0.17458919936053377 3.980079451169756e-05 4.827091025276984e-24 6.299366386200066e-05 0.00014695110971593763 0.017458919936053377</stand>
        <channel-parameters>0.08181315400749889 0.18360503326300606 0.13003821994723472 6.596319796387365e-05 2.2774911396714838e-05 0.00014845220470437154 3.716413179919392e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="1.0152779860859054" sigma-channel="0.7566906373767488" sigma-noise="0.2990159518136188" total="1.3010690408903312">
        <stand>2.5459939940672217e-06 4.965617034946473e-09 0.0002682176673039873 1.1950194348965208e-08 1.7941710380702838e-22 0.7181199817240126 0.7176998036872722 2.682176673039872e-05</stand>
        <channel-parameters>0.08187205790184238 0.0002384858125779067 3.818075089891624e-05 0.09318460347647155 0.0880302056318582 0.7412455101545395 0.0001863930716046796</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="0.7017914328268118" sigma-channel="0.7507292719086233" sigma-noise="0.34422809656423803" total="1.0837890188379837">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983082700341036 3.979802686680847e-05 6.833268602025496e-24 0.0005310412812945625 0.00038330337810218106 0.06983082700341033</stand>
        <channel-parameters>0.08182807441522184 0.7348348786958593 0.13006172335367527 1.4560602589119033e-05 8.129383146011965e-05 0.00038721383362522914 0.0003136128365045276</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="1.0154028832677102" sigma-channel="0.7893523155134472" sigma-noise="0.3302689828720116" total="1.327854545649535">
        <stand>1.9232941231933906e-06 3.246734788510819e-09 7.960839405841973e-05 7.813552968171722e-09 7.894352567509249e-22 0.7177188159167074 0.7182775996945248 7.960839405841974e-06</stand>
        <channel-parameters>0.0818235238901119 0.00012630746069933375 2.4775581388381593e-05 0.08870098593986188 0.09303035462434872 0.7745059426136771 7.379095281250703e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="0.701840202121373" sigma-channel="0.7508268550369029" sigma-noise="0.3000860077708409" total="1.0706877451517867">
        <stand>1.4252331590528051e-06 1.6538266864995756e-05 0.698356895790894 3.980079451169756e-05 3.609367517992954e-24 0.00024121270911563975 0.0004814902588729257 0.0698356895790894</stand>
        <channel-parameters>0.08181315400749889 0.7349403878644271 0.13003821994723472 6.596319796387362e-05 2.2774911396714838e-05 0.0004864086471448553 0.00014230734273295453</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="1.014906337158162" sigma-channel="0.7564208410269678" sigma-noise="0.2990159518136188" total="1.3006221209032032">
        <stand>2.5459939940672217e-06 4.96561703494699e-09 0.00015215807851073072 1.1950194348968269e-08 4.7724949612669555e-21 0.7178610800138091 0.717433146443012 1.5215807851073073e-05</stand>
        <channel-parameters>0.08187205790184238 0.0001878926802409909 3.818075089891624e-05 0.09318460347647155 0.0880302056318582 0.740970104638135 0.00018632587185221945</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="0.7017915402501363" sigma-channel="0.7505290331516876" sigma-noise="0.34422809656423803" total="1.0836503947466194">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 0.6983083581543021 3.979802686680846e-05 4.59055480443764e-24 0.0005592515380503953 0.000377678107166074 0.06983083581543019</stand>
        <channel-parameters>0.08182807441522184 0.734630303276795 0.13006172335367527 1.4560602589119033e-05 8.129383146011965e-05 0.00038153117375634075 0.0003302727440321505</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="1.0150241190979994" sigma-channel="0.7890662280137134" sigma-noise="0.3302689828720116" total="1.327394845398223">
        <stand>1.9232941231933906e-06 3.246734788510819e-09 0.00019560262231985094 7.813552968171722e-09 9.97559097167078e-21 0.7174535536065181 0.7180071880708156 1.956026223198509e-05</stand>
        <channel-parameters>0.0818235238901119 0.00016145507563462776 2.4775581388381593e-05 0.08870098593986188 0.09303035462434872 0.7742143625760934 7.376368035123109e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="0.7018401945417722" sigma-channel="0.7506231870248006" sigma-noise="0.3000860077708409" total="1.0705449264900295">
        <stand>1.4252331590528051e-06 1.6538266864995756e-05 0.6983568564521394 3.980079451169757e-05 4.7307244167868816e-24 0.00024551748764858487 0.0005240159308692556 0.06983568564521395</stand>
        <channel-parameters>0.08181315400749889 0.7347322859394659 0.13003821994723472 6.596319796387362e-05 2.2774911396714838e-05 0.0005293687158139078 0.00014484701651848298</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="3.045462304847269" sigma-channel="2.22865785879166" sigma-noise="0.2990159518136188" total="3.7856527893136835">
        <stand>2.5459939940672213e-06 4.965617034946639e-09 0.0006885816276303671 1.1950194348968606e-08 9.903824130147969e-21 2.1541010434618353 2.1528327538175565 6.88581627630367e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006648643053968042 3.8180750898916225e-05 0.09318460347647155 0.08803020563185814 2.223461124947214 0.0005591120150615789</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="2.1053744019768263" sigma-channel="2.20964995032521" sigma-noise="0.34422809656423803" total="3.0714243044450433">
        <stand>2.7249562998547034e-06 1.653711683645174e-05 2.0949248982314566 3.979802686680846e-05 5.046106044572674e-24 0.0016213341006395203 0.001144284863370436 0.20949248982314567</stand>
        <channel-parameters>0.08182807441522184 2.2043000606685137 0.1300617233536753 1.4560602589119033e-05 8.129383146011961e-05 0.001155958841006799 0.0009574984170412059</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="3.0458298811604108" sigma-channel="2.3282177776991952" sigma-noise="0.3302689828720116" total="3.8479546887160114">
        <stand>1.9232941231933906e-06 3.2467347885108276e-09 0.00035483118928787097 7.81355296816957e-09 9.79617386786375e-21 2.1528911854399335 2.154562387459866 3.548311892878711e-05</stand>
        <channel-parameters>0.08182352389011191 0.0004140699970332952 2.477558138838159e-05 0.08870098593986195 0.09303035462434874 2.323226247803448 0.00022134558597624522</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="2.1055205943799" sigma-channel="2.2099603001783237" sigma-noise="0.3000860077708409" total="3.067114786535058">
        <stand>1.4252331590528045e-06 1.6538266864995756e-05 2.0950706480299317 3.980079451169756e-05 6.307632555715842e-24 0.0007279429058798646 0.0014869964486151073 0.20950706480299322</stand>
        <channel-parameters>0.08181315400749885 2.20461306166832 0.13003821994723477 6.596319796387361e-05 2.2774911396714838e-05 0.0015021860101036187 0.000429461701984392</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="3.045090655923907" sigma-channel="2.228383081001282" sigma-noise="0.2990159518136188" total="3.7851920424103795">
        <stand>2.5459939940672213e-06 4.965617034946542e-09 0.0005725456098137872 1.1950194348966953e-08 7.535518359895193e-21 2.153842141751631 2.1525660965732953 5.725456098137869e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006142711730598885 3.8180750898916225e-05 0.09318460347647155 0.08803020563185814 2.2231857194308082 0.0005590448153091187</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="2.1053745093821656" sigma-channel="2.209445874576172" sigma-noise="0.34422809656423803" total="3.071277564776928">
        <stand>2.7249562998547034e-06 1.6537116836451735e-05 2.094924986333759 3.979802686680846e-05 7.35890464833515e-24 0.001649544357395353 0.0011386595924343288 0.20949249863337588</stand>
        <channel-parameters>0.08182807441522184 2.2040954852494488 0.1300617233536753 1.4560602589119033e-05 8.129383146011961e-05 0.0011502761811379104 0.0009741583245688287</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="3.045451116986917" sigma-channel="2.3279268293807314" sigma-noise="0.3302689828720116" total="3.8474788407416614">
        <stand>1.9232941231933906e-06 3.2467347885107544e-09 0.0004708018598469408 7.813552968170215e-09 1.0119124654716402e-20 2.1526259231297433 2.1542919758361556 4.708018598469409e-05</stand>
        <channel-parameters>0.08182352389011191 0.00044921761196858916 2.477558138838159e-05 0.08870098593986195 0.09303035462434874 2.322934667765864 0.0002213183135149692</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="2.105520586808329" sigma-channel="2.2097527319427064" sigma-noise="0.3000860077708409" total="3.066965224755864">
        <stand>1.4252331590528045e-06 1.6538266864995762e-05 2.0950706086991677 3.980079451169756e-05 5.99225092793005e-24 0.0007322476844128093 0.0015295221206114366 0.20950706086991674</stand>
        <channel-parameters>0.08181315400749885 2.204404959743359 0.13003821994723477 6.596319796387361e-05 2.2774911396714838e-05 0.0015451460787726707 0.0004320013757699205</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="6.090738784384465" sigma-channel="4.449385517494952" sigma-noise="0.2990159518136188" total="7.548744330174255">
        <stand>2.5459939940672213e-06 4.965617034946457e-09 0.001319105463259362 1.1950194348968029e-08 9.257922556442665e-21 4.308072636068568 4.305532179012982 0.00013191054632593615</stand>
        <channel-parameters>0.08187205790184239 0.0013044320446251503 3.8180750898916225e-05 0.09318460347647152 0.08803020563185823 4.446784547136224 0.0011181904302469273</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="4.210748856948693" sigma-channel="4.411176041894359" sigma-noise="0.34422809656423803" total="6.107976178026708">
        <stand>2.7249562998547042e-06 1.6537116836451735e-05 4.189849840544271 3.979802686680847e-05 6.938395811287426e-24 0.003256773329656957 0.0022857570912728185 0.4189849840544271</stand>
        <channel-parameters>0.08182807441522183 4.408497833627496 0.1300617233536753 1.456060258911904e-05 8.129383146011966e-05 0.0023090763520791538 0.0019233267878462224</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="6.091470379400499" sigma-channel="4.648804632919314" sigma-noise="0.3302689828720116" total="7.669841817091995">
        <stand>1.9232941231933906e-06 3.2467347885108516e-09 0.0007676874745439706 7.813552968170286e-09 8.396720458168929e-21 4.305649739724772 4.308989569107874 7.676874745439705e-05</stand>
        <channel-parameters>0.08182352389011188 0.0008457138015342374 2.477558138838159e-05 0.08870098593986189 0.09303035462434874 4.6463067055881035 0.0004426775357218523</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="4.2110411841353494" sigma-channel="4.4117990299304894" sigma-noise="0.3000860077708409" total="6.106299218597094">
        <stand>1.4252331590528051e-06 1.653826686499576e-05 4.190141276380998 3.980079451169756e-05 6.5178869742397045e-24 0.0014580382010262016 0.0029952557332283795 0.41901412763809975</stand>
        <channel-parameters>0.08181315400749892 4.409122072374159 0.13003821994723466 6.596319796387365e-05 2.2774911396714838e-05 0.0030258520545417638 0.0008601932408615484</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="6.090367135477693" sigma-channel="4.449110258419285" sigma-noise="0.2990159518136188" total="7.5482822202086135">
        <stand>2.5459939940672213e-06 4.965617034946481e-09 0.0012031490116289464 1.1950194348967886e-08 6.889616786189891e-21 4.307813734358363 4.305265521768723 0.00012031490116289459</stand>
        <channel-parameters>0.08187205790184239 0.0012538389122882345 3.8180750898916225e-05 0.09318460347647152 0.08803020563185823 4.446509141619821 0.001118123230494467</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="4.210748964293319" sigma-channel="4.410971595011889" sigma-noise="0.34422809656423803" total="6.1078286022745605">
        <stand>2.7249562998547042e-06 1.653711683645174e-05 4.1898499285861615 3.979802686680847e-05 4.7307244167868816e-24 0.0032849835864127894 0.0022801318203367117 0.41898499285861596</stand>
        <channel-parameters>0.08182807441522183 4.408293258208432 0.1300617233536753 1.456060258911904e-05 8.129383146011966e-05 0.002303393692210265 0.0019399866953738456</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="6.091091615216067" sigma-channel="4.648513216090081" sigma-noise="0.3302689828720116" total="7.6693643665017595">
        <stand>1.9232941231933906e-06 3.2467347885107304e-09 0.0008835786237256534 7.813552968168708e-09 7.535518359895193e-21 4.305384477414582 4.308719157484165 8.835786237256533e-05</stand>
        <channel-parameters>0.08182352389011188 0.0008808614164695312 2.477558138838159e-05 0.08870098593986189 0.09303035462434874 4.646015125550519 0.00044265026326057637</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="4.211041176590881" sigma-channel="4.411591084452819" sigma-noise="0.3000860077708409" total="6.106148974552402">
        <stand>1.4252331590528051e-06 1.6538266864995756e-05 4.190141237077202 3.980079451169756e-05 6.307632555715842e-24 0.0014623429795591466 0.003037781405224709 0.4190141237077201</stand>
        <channel-parameters>0.08181315400749892 4.408913970449199 0.13003821994723466 6.596319796387365e-05 2.2774911396714838e-05 0.003068812123210816 0.0008627329146470768</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="0.25395884720496437" sigma-channel="0.2172314161141246" sigma-noise="0.2990159518136188" total="0.44843630947953667">
        <stand>3.913922918087805e-07 4.8823001401258855e-09 3.050329767605219e-05 1.1749684910019508e-08 6.421450280943426e-21 0.25395883656926366 6.679933710275757e-05 3.050329767606217e-06</stand>
        <channel-parameters>0.08187205790184235 3.793064724548015e-05 3.754012525572426e-05 0.09312860370408307 0.08808313992697385 6.899083496237648e-05 0.15509632589738548</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="0.17965324841327276" sigma-channel="0.25846161245588006" sigma-noise="0.34422809656423803" total="0.4664447204578191">
        <stand>1.1344877916510587e-06 1.0657178508693195e-08 0.00011231593975381787 2.5647437870092475e-08 4.3598356225107904e-21 1.7144619142905043e-05 0.17965321213158497 1.1231593975381785e-05</stand>
        <channel-parameters>0.08182807441522184 0.00010207436768732061 8.381696861892529e-05 1.746203834037284e-08 0.12614648170080126 0.1814860316050048 0.10609636842562518</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="0.17537274065411024" sigma-channel="0.23704833831352481" sigma-noise="0.3302689828720116" total="0.44274723478419403">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.17450236351810336 3.978098699617897e-05 2.1163421314542424e-23 0.00010014536756863215 2.5566482738263113e-05 0.01745023635181033</stand>
        <channel-parameters>0.0818235238901119 0.1832639241261864 0.12613942530988692 5.177189603089818e-05 1.778213167819081e-05 2.7567882975796668e-05 3.708434788427216e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="0.17967230655222757" sigma-channel="0.2584213961257805" sigma-noise="0.3000860077708409" total="0.4348739676932115">
        <stand>1.8975497419607803e-06 2.9864231083505097e-09 3.1390256336894246e-05 7.187090003489863e-09 1.6685790654053643e-21 0.00011533924393636292 0.1796722667521452 3.1390256336894243e-06</stand>
        <channel-parameters>0.08181315400749889 7.909762560721326e-06 2.3481852614263873e-05 1.3486111983145805e-08 0.12612330383394044 0.18150760600003224 0.10600059616402883</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="0.25358724912421865" sigma-channel="0.2170694292131515" sigma-noise="0.2990159518136188" total="0.4481474862769134">
        <stand>3.913922918087805e-07 4.8823001401258855e-09 0.00013358518218323345 1.1749684910017978e-08 7.357783291436355e-21 0.25358721026864917 4.10237515300552e-05 1.3358518218322344e-05</stand>
        <channel-parameters>0.08187205790184235 6.687545039481202e-05 3.754012525572426e-05 0.09312860370408307 0.08808313992697385 4.236962512058732e-05 0.15486936168849458</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="0.179432718489451" sigma-channel="0.2582517730283761" sigma-noise="0.34422809656423803" total="0.4662435642462562">
        <stand>1.1344877916510587e-06 1.0657178508692677e-08 0.00011233476039137728 2.5647437870095535e-08 8.952913479970716e-21 4.106995021890122e-05 0.17943267827014273 1.123347603913773e-05</stand>
        <channel-parameters>0.08182807441522184 0.00013467114411302894 8.381696861892529e-05 1.746203834037284e-08 0.12614648170080126 0.18126324786029577 0.10596612419939502</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="0.1753726786118511" sigma-channel="0.23684899244006183" sigma-noise="0.3302689828720116" total="0.4426405117820568">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.1745022999417293 3.978098699617897e-05 2.593356843480253e-23 9.650425306013694e-05 4.4932907449269085e-05 0.01745022999417293</stand>
        <channel-parameters>0.0818235238901119 0.1830059969492405 0.12613942530988692 5.177189603089818e-05 1.778213167819081e-05 4.8450353809125666e-05 3.5738111032278114e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="0.1794386594727452" sigma-channel="0.25819910766817533" sigma-noise="0.3000860077708409" total="0.4346454000376157">
        <stand>1.8975497419607803e-06 2.9864231083510276e-09 3.130497278519953e-05 7.18709000348374e-09 3.965117994135328e-21 0.00014845337307163448 0.17943859529535372 3.1304972785199554e-06</stand>
        <channel-parameters>0.08181315400749889 5.843734125898148e-05 2.3481852614263873e-05 1.3486111983145805e-08 0.12612330383394044 0.18127154760616077 0.10586274757508302</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="1.0152779402101606" sigma-channel="0.6384280151017034" sigma-noise="0.2990159518136188" total="1.2360380923673395">
        <stand>3.913922918087805e-07 4.882300140125529e-09 0.00012412148160652765 1.1749684910017495e-08 1.872666020985859e-21 1.015277906826133 0.0002285339700519767 1.2412148160648773e-05</stand>
        <channel-parameters>0.08187205790184238 0.00019513979370586141 3.754012525572425e-05 0.09312860370408307 0.08808313992697385 0.00023603152508682216 0.6200448572762057</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="0.718282197255131" sigma-channel="0.8538477806655099" sigma-noise="0.34422809656423803" total="1.1676807482806737">
        <stand>1.1344877916510585e-06 1.0657178508693342e-08 0.0004492919901955612 2.5647437870089745e-08 3.660108917663379e-21 0.00010446647318561444 0.7182820477341764 4.492919901955612e-05</stand>
        <channel-parameters>0.08182807441522184 0.0004571926353878448 8.381696861892529e-05 1.7462038340372844e-08 0.12614648170080126 0.7256099508029554 0.4241901073631555</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="0.7014908486318319" sigma-channel="0.7479370742499051" sigma-noise="0.3302689828720116" total="1.07730073739835">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.6980093587070959 3.9780986996178975e-05 7.119740247264256e-23 0.0003951197985118297 0.00013131556801956136 0.06980093587070958</stand>
        <channel-parameters>0.0818235238901119 0.7326688057393266 0.12613942530988692 5.177189603089818e-05 1.778213167819081e-05 0.00014159523815318018 0.00014631803625909717</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="0.7183387526601465" sigma-channel="0.8537033195516961" sigma-noise="0.3000860077708409" total="1.1553664065770484">
        <stand>1.89754974196078e-06 2.986423108350271e-09 0.00012543309900522892 7.1870900034850036e-09 6.674316261621457e-21 0.000511028169448359 0.7183385598233938 1.2543309900522888e-05</stand>
        <channel-parameters>0.08181315400749889 0.00010743041829027557 2.3481852614263873e-05 1.3486111983145803e-08 0.12612330383394038 0.725676336409322 0.4237956117726967</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="1.0149063421097613" sigma-channel="0.6382075887002618" sigma-noise="0.2990159518136188" total="1.2356190144895889">
        <stand>3.913922918087805e-07 4.882300140126047e-09 0.0002882060564221973 1.1749684910019025e-08 1.1906567551393922e-20 1.0149062805255182 0.0002027583844792743 2.8820605642215736e-05</stand>
        <channel-parameters>0.08187205790184238 0.00022408459685530543 3.754012525572425e-05 0.09312860370408307 0.08808313992697385 0.000209410315245033 0.6198178930673147</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="0.7180616673308448" sigma-channel="0.8535937705861277" sigma-noise="0.34422809656423803" total="1.1673593558701767">
        <stand>1.1344877916510585e-06 1.0657178508692824e-08 0.0004493108103852195 2.5647437870092805e-08 1.0549725703853269e-20 0.0001283918042616106 0.7180615138727344 4.4931081038521956e-05</stand>
        <channel-parameters>0.08182807441522184 0.0004897894118135532 8.381696861892529e-05 1.7462038340372844e-08 0.12614648170080126 0.7253871670582468 0.4240598631369253</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="0.7014907865910914" sigma-channel="0.7476844181392202" sigma-noise="0.3302689828720116" total="1.077125300904071">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 0.6980092951322349 3.978098699617897e-05 6.785085297780444e-23 0.0003914786840032445 0.00015068199273056735 0.06980092951322348</stand>
        <channel-parameters>0.0818235238901119 0.7324108785623805 0.12613942530988692 5.177189603089818e-05 1.778213167819081e-05 0.0001624777089865092 0.00014497179940710367</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="0.7181051055797112" sigma-channel="0.8534342404156061" sigma-noise="0.3000860077708409" total="1.1550223190195295">
        <stand>1.89754974196078e-06 2.986423108350788e-09 0.00012534781748314643 7.187090003488064e-09 8.97085519035142e-21 0.0005441422985836305 0.7181048883666022 1.2534781748314644e-05</stand>
        <channel-parameters>0.08181315400749889 0.0001579579969885357 2.3481852614263873e-05 1.3486111983145803e-08 0.12612330383394038 0.7254402780154504 0.42365776318375076</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="3.045462213378792" sigma-channel="1.8661167601124644" sigma-noise="0.2990159518136188" total="3.5842213094240845">
        <stand>3.913922918087807e-07 4.88230014012673e-09 0.0005364656819107535 1.174968491001644e-08 3.848496876660759e-21 3.0454620941777844 0.0006598263245832277 5.364656819108001e-05</stand>
        <channel-parameters>0.08187205790184236 0.0006143641842670712 3.7540125255724266e-05 0.09312860370408309 0.08808313992697388 0.0006814733654186772 1.8599076076197258</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="2.1546260615722406" sigma-channel="2.5257341171333128" sigma-noise="0.34422809656423803" total="3.337699698613064">
        <stand>1.1344877916510583e-06 1.0657178508693056e-08 0.0013478947926874735 2.56474378700916e-08 1.3133331998674478e-20 0.0003373247506328394 2.1546256093410876 0.00013478947926874737</stand>
        <channel-parameters>0.08182807441522184 0.0014041746825892427 8.381696861892525e-05 1.7462038340372844e-08 0.12614648170080126 2.176607068664158 1.272440077863236</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="2.1044724801290733" sigma-channel="2.202885621695838" sigma-noise="0.3302689828720116" total="3.0644064813503746">
        <stand>1.971487912602127e-06 1.6530036326344513e-05 2.09402801253997 3.978098699617897e-05 8.042231508537699e-23 0.0011817182810267817 0.00041331312876969 0.20940280125399705</stand>
        <channel-parameters>0.08182352389011191 2.1977484900410333 0.12613942530988692 5.177189603089817e-05 1.7782131678190802e-05 0.0004456681852928694 0.0004376078719253939</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="2.154782610379139" sigma-channel="2.5252924893059023" sigma-noise="0.3000860077708409" total="3.333202944106011">
        <stand>1.89754974196078e-06 2.9864231083506677e-09 0.0003762140068335325 7.187090003490109e-09 1.3133331998674478e-20 0.0015661986374803484 2.1547820080133895 3.762140068335323e-05</stand>
        <channel-parameters>0.08181315400749885 0.00037281883356908666 2.3481852614263873e-05 1.3486111983145798e-08 0.12612330383394038 2.176792950834094 1.2712489867291437</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="3.045090615270439" sigma-channel="1.8658905513980042" sigma-noise="0.2990159518136188" total="3.583787792886662">
        <stand>3.913922918087807e-07 4.882300140126669e-09 0.0007005169321754216 1.174968491001558e-08 1.3523564199454765e-21 3.045090467877169 0.0006340507390105255 7.005169321754683e-05</stand>
        <channel-parameters>0.08187205790184236 0.000643308987416515 3.7540125255724266e-05 0.09312860370408309 0.08808313992697388 0.0006548521555768884 1.8596806434108353</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="2.1544055316479236" sigma-channel="2.5254765309460447" sigma-noise="0.34422809656423803" total="3.337362414485229">
        <stand>1.1344877916510583e-06 1.0657178508693337e-08 0.0013479136090548689 2.5647437870091184e-08 1.3779233572379782e-20 0.00036125008170883536 2.154405075479645 0.00013479136090548686</stand>
        <channel-parameters>0.08182807441522184 0.0014367714590149516 8.381696861892525e-05 1.7462038340372844e-08 0.12614648170080126 2.1763842849194486 1.272309833637006</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="2.104472418101308" sigma-channel="2.2026283001328872" sigma-noise="0.3302689828720116" total="3.064221465257166">
        <stand>1.971487912602127e-06 1.653003632634451e-05 2.0940279489780207 3.978098699617897e-05 7.11448388680116e-23 0.0011780771665185488 0.00043267955348069606 0.20940279489780206</stand>
        <channel-parameters>0.08182352389011191 2.197490562864088 0.12613942530988692 5.177189603089817e-05 1.7782131678190802e-05 0.0004665506561261985 0.0004362616350732747</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="2.15454896329865" sigma-channel="2.525019621952537" sigma-noise="0.3000860077708409" total="3.3328451717048693">
        <stand>1.89754974196078e-06 2.986423108350743e-09 0.00037612874263159374 7.187090003489361e-09 1.3563933047811348e-20 0.0015993127666156205 2.1545483365565974 3.761287426315937e-05</stand>
        <channel-parameters>0.08181315400749885 0.00042334641226734695 2.3481852614263873e-05 1.3486111983145798e-08 0.12612330383394038 2.1765568924402223 1.2711111381401978</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="6.090738625998383" sigma-channel="3.7228106266898684" sigma-noise="0.2990159518136188" total="7.144636205704436">
        <stand>3.913922918087805e-07 4.882300140126415e-09 0.0011550132341291086 1.1749684910015795e-08 9.823086433434804e-22 6.09073837520526 0.0013067648563801042 0.00011550132341292023</stand>
        <channel-parameters>0.08187205790184239 0.0012432007701088006 3.7540125255724266e-05 0.09312860370408309 0.08808313992697388 0.00134963612591646 3.7197017331350066</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="4.3091418581319125" sigma-channel="5.044621276376353" sigma-noise="0.34422809656423803" total="6.6434479269455995">
        <stand>1.1344877916510585e-06 1.0657178508693122e-08 0.0026957990000098598 2.5647437870092428e-08 1.2487430424969176e-20 0.0006866121668036768 4.309140951751454 0.00026957990000098594</stand>
        <channel-parameters>0.08182807441522183 0.00282464775339134 8.38169686189253e-05 1.7462038340372844e-08 0.12614648170080126 4.353102745455962 2.544815033613357</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="4.208944928525015" sigma-channel="4.397939042906158" sigma-noise="0.3302689828720116" total="6.096405731045309">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 4.188055993277174 3.9780986996178975e-05 3.7025803102051995e-22 0.00236161600479983 0.0008363094698948831 0.4188055993277174</stand>
        <channel-parameters>0.08182352389011188 4.395368016493594 0.12613942530988692 5.177189603089818e-05 1.7782131678190802e-05 0.0009017776060024034 0.0008745426254245999</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="4.309448397120364" sigma-channel="5.043731660333496" sigma-noise="0.3000860077708409" total="6.640830231300421">
        <stand>1.8975497419607797e-06 2.986423108350235e-09 0.0007523853523331579 7.1870900034891486e-09 1.4640435670653516e-20 0.0031489543395283328 4.309447180298383 7.523853523331577e-05</stand>
        <channel-parameters>0.08181315400749892 0.0007709014564873036 2.3481852614263873e-05 1.3486111983145805e-08 0.12612330383394044 4.353467872471252 2.542429049163815</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="6.090367027866854" sigma-channel="3.7225838522513386" sigma-noise="0.2990159518136188" total="7.144201257706081">
        <stand>3.913922918087805e-07 4.882300140126366e-09 0.0013189519940432408 1.1749684910015653e-08 2.8258193849606973e-22 6.090366748904648 0.0012809892708074018 0.00013189519940433341</stand>
        <channel-parameters>0.08187205790184239 0.0012721455732583493 3.7540125255724266e-05 0.09312860370408309 0.08808313992697388 0.001323014916074671 3.719474768926115</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="4.308921328207585" sigma-channel="5.044363347131641" sigma-noise="0.34422809656423803" total="6.6431090291392625">
        <stand>1.1344877916510585e-06 1.0657178508693148e-08 0.002695817803474825 2.564743787009341e-08 1.420983462151665e-20 0.0007105374978796728 4.308920417890011 0.00026958178034748256</stand>
        <channel-parameters>0.08182807441522183 0.0028572445298170484 8.38169686189253e-05 1.7462038340372844e-08 0.12614648170080126 4.352879961711252 2.544684789387128</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="4.208944866541053" sigma-channel="4.397681270585944" sigma-noise="0.3302689828720116" total="6.096219734252695">
        <stand>1.9714879126021276e-06 1.653003632634451e-05 4.188055929758809 3.9780986996178975e-05 3.0818041395134986e-22 0.002357974890290875 0.0008556758946058891 0.41880559297588094</stand>
        <channel-parameters>0.08182352389011188 4.39511008931665 0.12613942530988692 5.177189603089818e-05 1.7782131678190802e-05 0.0009226600768357325 0.0008731963885727376</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="4.309214750039881" sigma-channel="5.043458429575042" sigma-noise="0.3000860077708409" total="6.640471090583308">
        <stand>1.8975497419607797e-06 2.9864231083503865e-09 0.0007523001465970944 7.187090003491086e-09 1.2056829375832309e-20 0.003182068468663605 4.309213508841592 7.523001465970945e-05</stand>
        <channel-parameters>0.08181315400749892 0.0008214290351855638 2.3481852614263873e-05 1.3486111983145805e-08 0.12612330383394044 4.353231814077381 2.5422912005748692</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="0.17535172404712632" sigma-channel="0.23316520803709123" sigma-noise="0.2990159518136188" total="0.417761631560731">
        <stand>1.4734197082680377e-06 1.65280609507931e-05 0.17448145406496743 3.977623308108939e-05 5.707531402845654e-23 7.222118825000041e-05 6.679933710274202e-05 0.017448145406496737</stand>
        <channel-parameters>0.08187205790184235 0.17751748873970893 0.12708466512079233 4.862796384571943e-07 5.246668787493648e-05 6.899083496236043e-05 4.4089178586489276e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="0.1796532807029879" sigma-channel="0.25888750647937847" sigma-noise="0.34422809656423803" total="0.4666808596275352">
        <stand>1.6787183763538769e-06 1.895737257003791e-09 2.013888435040508e-05 4.562258526248211e-09 6.656374551240753e-21 0.00015564607851553062 0.17965321213158497 2.0138884350405068e-06</stand>
        <channel-parameters>0.08182807441522184 1.8806895676709045e-06 1.4909663946265235e-05 0.12701684868604138 8.023246835365602e-09 0.1814860316050048 0.10609640665407316</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="0.25399278862938585" sigma-channel="0.17906224727458803" sigma-noise="0.3302689828720116" total="0.4534900507420981">
        <stand>2.455347294450283e-07 6.403826679275467e-09 0.0001496571702360841 1.541137241471583e-08 4.3436066095809795e-21 0.2539927428112563 2.5566482738247554e-05 1.4965717023608053e-05</stand>
        <channel-parameters>0.0818235238901119 7.995377100914604e-05 4.88671047758378e-05 0.08866616379328568 0.09306688035064095 2.7567882975779893e-05 0.09404816306884524</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="0.179672292708675" sigma-channel="0.25884739070561114" sigma-noise="0.3000860077708409" total="0.4351272417375592">
        <stand>2.3323146640326624e-06 8.590315064892629e-09 9.052094256607836e-05 2.0673349116895997e-08 6.261656922865291e-21 3.234062634349727e-05 0.1796722667521452 9.052094256607838e-06</stand>
        <channel-parameters>0.08181315400749889 9.893134730681039e-05 6.754451895977209e-05 0.1269938300550813 1.563910700283199e-09 0.18150760600003224 0.10600057192701005</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="0.17535176717948556" sigma-channel="0.23298658558041913" sigma-noise="0.2990159518136188" total="0.4176619814543752">
        <stand>1.4734197082680377e-06 1.65280609507931e-05 0.17448150253582018 3.977623308108938e-05 2.590509648229409e-23 7.77051789731644e-05 4.1023751530039674e-05 0.017448150253582005</stand>
        <channel-parameters>0.08187205790184235 0.1772828144160355 0.12708466512079233 4.862796384571943e-07 5.246668787493648e-05 4.236962512057129e-05 4.744502070972126e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="0.17943276150145424" sigma-channel="0.25867800433889093" sigma-noise="0.34422809656423803" total="0.46647980480726864">
        <stand>1.6787183763538769e-06 1.895737257003791e-09 2.0244687458603127e-05 4.562258526248211e-09 8.952913479970716e-21 0.00017161607514166059 0.17943267827014273 2.0244687458603105e-06</stand>
        <channel-parameters>0.08182807441522184 4.0232453867258566e-05 1.4909663946265235e-05 0.12701684868604138 8.023246835365602e-09 0.18126324786029577 0.10596617125433931</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="0.2536139685364271" sigma-channel="0.17898862047249536" sigma-noise="0.3302689828720116" total="0.4532489077127003">
        <stand>2.455347294450283e-07 6.403826679274691e-09 1.4450920899584535e-05 1.541137241471583e-08 2.494712478789475e-22 0.25361396414009163 4.4932907449253526e-05 1.4450920899588099e-06</stand>
        <channel-parameters>0.0818235238901119 6.194120405881433e-05 4.88671047758378e-05 0.08866616379328568 0.09306688035064095 4.8450353809108915e-05 0.09390791129979154</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="0.17943862817687076" sigma-channel="0.258625458605095" sigma-noise="0.3000860077708409" total="0.4348987941815132">
        <stand>2.3323146640326624e-06 8.590315064892629e-09 9.049129373857678e-05 2.0673349116899058e-08 3.965117994135328e-21 5.9366879294465154e-05 0.17943859529535372 9.049129373857678e-06</stand>
        <channel-parameters>0.08181315400749889 9.1913186363148e-05 6.754451895977209e-05 0.1269938300550813 1.563910700283199e-09 0.18127154760616077 0.10586272156030006</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="0.7014069391693791" sigma-channel="0.7256398532525135" sigma-noise="0.2990159518136188" total="1.0525851178799228">
        <stand>1.4734197082680373e-06 1.65280609507931e-05 0.6979258889667255 3.977623308108939e-05 9.913495833400065e-23 0.000297110739084747 0.00022853397005191458 0.06979258889667253</stand>
        <channel-parameters>0.08187205790184238 0.7097179434733256 0.12708466512079236 4.862796384571944e-07 5.246668787493648e-05 0.00023603152508675797 0.00018139047753080575</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="0.7182823432975607" sigma-channel="0.8539767601737897" sigma-noise="0.34422809656423803" total="1.1677751556160954">
        <stand>1.6787183763538773e-06 1.8957372570038105e-09 8.071424332288974e-05 4.5622585262452235e-09 3.660108917663379e-21 0.0006465393090013174 0.7182820477341764 8.07142433228897e-06</stand>
        <channel-parameters>0.08182807441522184 6.50504047200651e-05 1.4909663946265238e-05 0.12701684868604138 8.023246835365602e-09 0.7256099508029554 0.4241902735166918</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="1.0154028735145444" sigma-channel="0.4056858401256281" sigma-noise="0.3302689828720116" total="1.1422353511721408">
        <stand>2.4553472944502826e-07 6.403826679274721e-09 0.000352464591485667 1.5411372414720302e-08 3.595192865944137e-21 1.0154028032382783 0.00013131556801949918 3.5246459148565266e-05</stand>
        <channel-parameters>0.0818235238901119 0.000292796233611042 4.886710477583781e-05 0.08866616379328568 0.09306688035064095 0.0001415952381531131 0.3759822746218003</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="0.718338672065214" sigma-channel="0.8538323953389709" sigma-noise="0.3000860077708409" total="1.1554617341887792">
        <stand>2.332314664032663e-06 8.590315064891304e-09 0.00036203929667026386 2.0673349116900266e-08 4.377777332891493e-21 0.00016990188480044095 0.7183385598233938 3.620392966702638e-05</stand>
        <channel-parameters>0.08181315400749889 0.000385198147811748 6.75445189597721e-05 0.12699383005508133 1.5639107002831994e-09 0.725676336409322 0.4237955121579753</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="0.7014069823005804" sigma-channel="0.72541032244799" sigma-noise="0.2990159518136188" total="1.0524269239111606">
        <stand>1.4734197082680373e-06 1.65280609507931e-05 0.6979259374364246 3.977623308108939e-05 1.2962184901996055e-22 0.000302594729807914 0.0002027583844792122 0.06979259374364245</stand>
        <channel-parameters>0.08187205790184238 0.709483269149652 0.12708466512079236 4.862796384571944e-07 5.246668787493648e-05 0.00020941031524496893 0.00018474631965403516</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="0.7180618240958083" sigma-channel="0.8537227785338091" sigma-noise="0.34422809656423803" total="1.1674537884967975">
        <stand>1.6787183763538773e-06 1.8957372570027757e-09 8.082004391314287e-05 4.5622585262452235e-09 8.253186775123305e-21 0.0006625093056274473 0.7180615138727344 8.082004391314288e-06</stand>
        <channel-parameters>0.08182807441522184 0.00010340216901965275 1.4909663946265238e-05 0.12701684868604138 8.023246835365602e-09 0.7253871670582468 0.424060038116958</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="1.0150240534036534" sigma-channel="0.40555585597661126" sigma-noise="0.3302689828720116" total="1.1418524345782242">
        <stand>2.4553472944502826e-07 6.40382667927498e-09 0.00018836040586033136 1.541137241471571e-08 1.0184040706435644e-20 1.0150240245671134 0.00015068199273050517 1.88360405860317e-05</stand>
        <channel-parameters>0.0818235238901119 0.0002747836666607975 4.886710477583781e-05 0.08866616379328568 0.09306688035064095 0.00016247770898644216 0.3758420228527467</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="0.7181050075327684" sigma-channel="0.8535633450334276" sigma-noise="0.3000860077708409" total="1.1551176554308797">
        <stand>2.332314664032663e-06 8.590315064891822e-09 0.00036200964854835694 2.0673349116900266e-08 8.97085519035142e-21 0.0001969281377514088 0.7181048883666022 3.6200964854835696e-05</stand>
        <channel-parameters>0.08181315400749889 0.0003781799868680856 6.75445189597721e-05 0.12699383005508133 1.5639107002831994e-09 0.7254402780154504 0.4236576617912652</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="2.1042208567832636" sigma-channel="2.1342799924360434" sigma-noise="0.2990159518136188" total="3.0120270648972416">
        <stand>1.4734197082680381e-06 1.65280609507931e-05 2.093777715374797 3.977623308108938e-05 4.768570212121176e-22 0.0008968162079773561 0.0006598263245830414 0.20937777153747972</stand>
        <channel-parameters>0.08187205790184236 2.1289191560963032 0.12708466512079233 4.862796384571942e-07 5.246668787493648e-05 0.0006814733654184848 0.0005475272747156037</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="2.1546265105643245" sigma-channel="2.525777611440702" sigma-noise="0.34422809656423803" total="3.3377329019779176">
        <stand>1.6787183763538773e-06 1.8957372570036413e-09 0.0002422485413026414 4.562258526246886e-09 1.5071036719790386e-20 0.001955587923630082 2.1546256093410876 2.422485413026415e-05</stand>
        <channel-parameters>0.08182807441522184 0.0002335029784597829 1.4909663946265242e-05 0.12701684868604143 8.023246835365602e-09 2.176607068664158 1.2724405851503415</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="3.045829791384822" sigma-channel="1.1380539649773835" sigma-noise="0.3302689828720116" total="3.2682294207009646">
        <stand>2.455347294450282e-07 6.403826679274206e-09 0.0008932729245647481 1.5411372414719323e-08 2.388122249198649e-21 3.0458296310436705 0.0004133131287695036 8.932729245647055e-05</stand>
        <channel-parameters>0.08182352389011191 0.0008603761338829671 4.8867104775837784e-05 0.08866616379328571 0.093066880350641 0.00044566818529266834 1.127806572096347</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="2.154782351312618" sigma-channel="2.5253361997090162" sigma-noise="0.3000860077708409" total="3.3332358925148027">
        <stand>2.3323146640326636e-06 8.590315064891622e-09 0.0010860882388782102 2.0673349116898453e-08 1.270273094953761e-20 0.0005367319073522905 2.1547820080133895 0.00010860882388782107</stand>
        <channel-parameters>0.08181315400749885 0.0011485762824915815 6.754451895977212e-05 0.12699383005508136 1.5639107002831986e-09 2.176792950834094 1.2712486861072156</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="2.1042208999045724" sigma-channel="2.1340459001554075" sigma-noise="0.2990159518136188" total="3.011861225057409">
        <stand>1.4734197082680381e-06 1.6528060950793103e-05 2.0937777638346526 3.977623308108939e-05 4.366458636694291e-22 0.0009023001987005015 0.0006340507390103391 0.20937777638346525</stand>
        <channel-parameters>0.08187205790184236 2.1286844817726305 0.12708466512079233 4.862796384571942e-07 5.246668787493648e-05 0.0006548521555766959 0.0005508831168388353</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="2.154405991362556" sigma-channel="2.5255200196131464" sigma-noise="0.34422809656423803" total="3.337395620472632">
        <stand>1.6787183763538773e-06 1.89573725700322e-09 0.00024235432040545633 4.562258526247141e-09 1.3779233572379782e-20 0.001971557920256212 2.154405075479645 2.423543204054564e-05</stand>
        <channel-parameters>0.08182807441522184 0.0002718547427593707 1.4909663946265242e-05 0.12701684868604143 8.023246835365602e-09 2.1763842849194486 1.2723103497506079</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="3.045450971281772" sigma-channel="1.1379149711275445" sigma-noise="0.3302689828720116" total="3.2678279791085396">
        <stand>2.455347294450282e-07 6.403826679274049e-09 0.0007292020674732467 1.5411372414718102e-08 1.674939261565711e-21 3.0454508523725052 0.0004326795534805095 7.29202067473204e-05</stand>
        <channel-parameters>0.08182352389011191 0.0008423635669324802 4.8867104775837784e-05 0.08866616379328571 0.093066880350641 0.00046655065612599743 1.1276663203272939</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="2.154548686780137" sigma-channel="2.525063325052242" sigma-noise="0.3000860077708409" total="3.3328781032749664">
        <stand>2.3323146640326636e-06 8.590315064891883e-09 0.0010860585967776514 2.0673349116899266e-08 1.2272129900400742e-20 0.0005637581603032584 2.1545483365565974 0.00010860585967776521</stand>
        <channel-parameters>0.08181315400749885 0.0011415581215479193 6.754451895977212e-05 0.12699383005508136 1.5639107002831986e-09 2.1765568924402223 1.2711108357405057</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="4.208441734419937" sigma-channel="4.260404261837564" sigma-noise="0.2990159518136188" total="5.99595170475298">
        <stand>1.473419708268037e-06 1.6528060950793103e-05 4.1875554549961365 3.9776233081089395e-05 5.544409016474225e-22 0.0017963744113159324 0.0013067648563797314 0.4187555454996137</stand>
        <channel-parameters>0.08187205790184239 4.257720975030769 0.12708466512079233 4.862796384571943e-07 5.2466687874936464e-05 0.0013496361259160749 0.0010967324704928493</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="4.309142761504029" sigma-channel="5.044642861915871" sigma-noise="0.34422809656423803" total="6.64346490363015">
        <stand>1.6787183763538777e-06 1.8957372570032637e-09 0.00048455000842318727 4.562258526246732e-09 1.2918031474106045e-20 0.003919160845573228 4.309140951751454 4.8455000842318744e-05</stand>
        <channel-parameters>0.08182807441522183 0.00048618183906935997 1.4909663946265235e-05 0.12701684868604138 8.0232468353656e-09 4.353102745455962 2.544816052600816</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="6.091470171007288" sigma-channel="2.2606849128053415" sigma-noise="0.3302689828720116" total="6.505826828336622">
        <stand>2.455347294450282e-07 6.403826679274281e-09 0.0017044541686862525 1.5411372414717384e-08 1.2720392320693615e-23 6.091469872751757 0.0008363094698945099 0.00017044541686861666</stand>
        <channel-parameters>0.08182352389011188 0.001711745984290683 4.886710477583783e-05 0.08866616379328564 0.09306688035064097 0.0009017776060020011 2.255543018308168</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="4.309447870293256" sigma-channel="5.043753663226984" sigma-noise="0.3000860077708409" total="6.64084660070917">
        <stand>2.3323146640326624e-06 8.590315064891765e-09 0.002172161646543311 2.067334911689659e-08 1.2918031474106045e-20 0.001086976941180065 4.309447180298383 0.00021721616465433108</stand>
        <channel-parameters>0.08181315400749892 0.002293643484511332 6.754451895977208e-05 0.12699383005508127 1.5639107002831994e-09 4.353467872471252 2.542428447031076</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="4.2084417775078515" sigma-channel="4.2601697278392905" sigma-noise="0.2990159518136188" total="5.995785089886957">
        <stand>1.473419708268037e-06 1.6528060950793103e-05 4.187555503422764 3.977623308108939e-05 4.921004665550976e-22 0.0018018584020397395 0.0012809892708070293 0.41875555034227624</stand>
        <channel-parameters>0.08187205790184239 4.257486300707096 0.12708466512079233 4.862796384571943e-07 5.2466687874936464e-05 0.001323014916074286 0.001100088312616094</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="4.308922242302252" sigma-channel="5.044384923685159" sigma-noise="0.34422809656423803" total="6.643126005953329">
        <stand>1.6787183763538777e-06 1.895737257003436e-09 0.0004846557149930081 4.562258526246732e-09 1.5071036719790386e-20 0.00393513084219936 4.308920417890011 4.846557149930084e-05</stand>
        <channel-parameters>0.08182807441522183 0.0005245336033689472 1.4909663946265235e-05 0.12701684868604138 8.0232468353656e-09 4.352879961711252 2.5446858172010827</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="6.0910913509343985" sigma-channel="2.260544974915695" sigma-noise="0.3302689828720116" total="6.505423508895616">
        <stand>2.455347294450282e-07 6.403826679274353e-09 0.0015404958153897369 1.541137241471968e-08 1.2184243553457768e-22 6.091091094080593 0.0008556758946055163 0.00015404958153896522</stand>
        <channel-parameters>0.08182352389011188 0.0016937334173402114 4.886710477583783e-05 0.08866616379328564 0.09306688035064097 0.0009226600768353305 2.2554027665391136</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="4.3092142057607825" sigma-channel="5.043480421617779" sigma-noise="0.3000860077708409" total="6.64048744042425">
        <stand>2.3323146640326624e-06 8.590315064891813e-09 0.0021721320247684137 2.0673349116897453e-08 1.3779233572379782e-20 0.0011140031941310334 4.309213508841592 0.00021721320247684135</stand>
        <channel-parameters>0.08181315400749892 0.0022866253235676696 6.754451895977208e-05 0.12699383005508127 1.5639107002831994e-09 4.353231814077381 2.5422905966643663</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="0.1998036734767565" sigma-channel="0.23129181339334853" sigma-noise="0.2990159518136188" total="0.42758385179587205">
        <stand>2.341303326294783e-06 8.2699828469448e-06 0.08726268619041275 1.9902441446460353e-05 8.082740526506629e-21 0.1269487295416541 0.12694330769050682 0.008726268619041275</stand>
        <channel-parameters>0.08187205790184235 0.08882440580154921 0.06358810049089547 0.019326920028531775 0.10626209197108262 0.1311079596041739 0.07749315058914981</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="0.21839243600090752" sigma-channel="0.2265152197944519" sigma-noise="0.34422809656423803" total="0.46636614731901127">
        <stand>5.202319940617963e-07 1.16872309984464e-05 0.12343645449620644 2.812634982716651e-05 6.996916624443234e-22 0.17973960748041423 6.925072968631279e-05 0.012343645449620645</stand>
        <channel-parameters>0.08182807441522184 0.12991139030163848 0.09191816323990996 0.06351871151283042 0.06313072828151818 6.995722462960743e-05 0.10614740935559404</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="0.19983512238367684" sigma-channel="0.22775126071996982" sigma-noise="0.3302689828720116" total="0.4481989669164219">
        <stand>2.222950908304831e-06 8.25952046164695e-06 0.08715197924132745 1.9877262795593178e-05 1.345628278552713e-21 0.12697186520458206 0.12704644408941246 0.008715197924132742</stand>
        <channel-parameters>0.0818235238901119 0.09157353736457416 0.06302776012094798 0.10708003650066723 0.019240063369906708 0.13699191785604042 0.04705567546084911</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="0.21836249796803853" sigma-channel="0.22648710583455398" sigma-noise="0.3000860077708409" total="0.4347760362393439">
        <stand>1.2251744925741038e-06 1.1697122595289552e-05 0.12354083592903108 2.815015482539037e-05 8.042932356599445e-22 0.17963076744334877 7.383993513993007e-05 0.012354083592903107</stand>
        <channel-parameters>0.08181315400749889 0.13003197648899356 0.09197293847129014 0.0634502787460076 0.06307775542930441 7.459420475245017e-05 0.10597610085646308</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="0.19962020581680445" sigma-channel="0.23109649260415882" sigma-noise="0.2990159518136188" total="0.4273925068403654">
        <stand>2.341303326294783e-06 8.2699828469448e-06 0.08734471980681002 1.9902441446460353e-05 8.082740526506629e-21 0.1267914339722811 0.12675475254483795 0.008734471980681</stand>
        <channel-parameters>0.08187205790184235 0.08870352260604922 0.06358810049089547 0.019326920028531775 0.10626209197108262 0.13091321849594795 0.07737803808104339</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="0.21816104336224387" sigma-channel="0.226347917212402" sigma-noise="0.34422809656423803" total="0.46617657913234295">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 0.12332030053459651 2.812634982716651e-05 6.996916624443234e-22 0.17953902128282298 6.527306246137968e-05 0.01233203005345965</stand>
        <channel-parameters>0.08182807441522184 0.12971637909334088 0.09191816323990996 0.06351871151283042 0.06313072828151818 6.593897730113964e-05 0.10602894987619872</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="0.19964291264079215" sigma-channel="0.2275588248671886" sigma-noise="0.3302689828720116" total="0.44801552695185454">
        <stand>2.222950908304831e-06 8.25952046164695e-06 0.08723402429100038 1.987726279559317e-05 8.235245064742603e-21 0.12680366285096503 0.12685523419657588 0.008723402429100037</stand>
        <channel-parameters>0.0818235238901119 0.09143960597540202 0.06302776012094798 0.10708003650066723 0.019240063369906708 0.13678573963420612 0.046984857173353954</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="0.21810145973011275" sigma-channel="0.22630825814946903" sigma-noise="0.3000860077708409" total="0.4345518225745853">
        <stand>1.2251744925741038e-06 1.1697122595289552e-05 0.12342476402337996 2.8150154825390372e-05 3.788784621799982e-21 0.17939405204846515 0.00010391012618304981 0.012342476402337996</stand>
        <channel-parameters>0.08181315400749889 0.1298341506687559 0.09197293847129014 0.0634502787460076 0.06307775542930441 0.00010497156062857683 0.1058364555580794</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="0.7989394099772789" sigma-channel="0.7205676094807113" sigma-noise="0.2990159518136188" total="1.1166612736575912">
        <stand>2.3413033262947835e-06 8.269982846944801e-06 0.3491737961623815 1.9902441446460353e-05 2.117121824922935e-21 0.5075589748125569 0.507490398043524 0.03491737961623813</stand>
        <channel-parameters>0.08187205790184238 0.3551162984129468 0.06358810049089547 0.019326920028531775 0.10626209197108258 0.5241397267543567 0.3097999335944395</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="0.8732226455677342" sigma-channel="0.6877630838653073" sigma-noise="0.34422809656423803" total="1.1636274449859239">
        <stand>5.202319940617963e-07 1.16872309984464e-05 0.4935715856602716 2.812634982716651e-05 1.7943112076826332e-21 0.71865755062527 0.00027103641790785144 0.04935715856602715</stand>
        <channel-parameters>0.08182807441522184 0.5193530443941076 0.09191816323990996 0.06351871151283042 0.06313072828151815 0.000273801527525728 0.42441194820328326</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="0.7990520895136048" sigma-channel="0.7013171228584814" sigma-noise="0.3302689828720116" total="1.1132868227091657">
        <stand>2.2229509083048306e-06 8.25952046164695e-06 0.3487309855160897 1.9877262795593168e-05 7.894352567509249e-22 0.5076351572879026 0.507898961518395 0.03487309855160897</stand>
        <channel-parameters>0.0818235238901119 0.36609325237453844 0.06302776012094799 0.10708003650066723 0.019240063369906708 0.5476584040914103 0.18811647441215365</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="0.8730584205656231" sigma-channel="0.6876766054973944" sigma-noise="0.3000860077708409" total="1.151165379747324">
        <stand>1.225174492574104e-06 1.1697122595289552e-05 0.4939892344764848 2.815015482539037e-05 1.375904914820149e-21 0.7181679966810696 0.0003404650271243999 0.049398923447648464</stand>
        <channel-parameters>0.08181315400749889 0.5198311672256177 0.09197293847129014 0.0634502787460076 0.06307775542930441 0.0003439428528239906 0.4236949354782768</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="0.7987559414363271" sigma-channel="0.720316891123198" sigma-noise="0.2990159518136188" total="1.116368226463037">
        <stand>2.3413033262947835e-06 8.2699828469448e-06 0.3492558278265097 1.9902441446460353e-05 9.365572818726882e-21 0.507401679243184 0.5073018428978552 0.03492558278265096</stand>
        <channel-parameters>0.08187205790184238 0.35499541521744693 0.06358810049089547 0.019326920028531775 0.10626209197108258 0.5239449856461309 0.3096848210863332</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="0.8729912545048687" sigma-channel="0.6875427251010453" sigma-noise="0.34422809656423803" total="1.1633235627913647">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 0.49345543446294043 2.81263498271665e-05 1.7943112076826332e-21 0.7184569644276789 0.0002670587506829183 0.04934554344629402</stand>
        <channel-parameters>0.08182807441522184 0.5191580331858099 0.09191816323990996 0.06351871151283042 0.06313072828151815 0.0002697832801972602 0.4242934887238879</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="0.7988598788891917" sigma-channel="0.7010672113828306" sigma-noise="0.3302689828720116" total="1.1129914384317003">
        <stand>2.2229509083048306e-06 8.25952046164695e-06 0.34881302861322167 1.987726279559317e-05 1.5071036719790386e-21 0.5074669549342856 0.5077077516255583 0.034881302861322155</stand>
        <channel-parameters>0.0818235238901119 0.3659593209853661 0.06302776012094799 0.10708003650066723 0.019240063369906708 0.5474522258695759 0.18804565612465854</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="0.872797383902406" sigma-channel="0.6874410433904542" sigma-noise="0.3000860077708409" total="1.1508266913590774">
        <stand>1.225174492574104e-06 1.1697122595289552e-05 0.49387316533315945 2.8150154825390372e-05 1.375904914820149e-21 0.7179312812861861 0.00037053521816751955 0.049387316533315934</stand>
        <channel-parameters>0.08181315400749889 0.5196333414053802 0.09197293847129014 0.0634502787460076 0.06307775542930441 0.00037432020870011734 0.4235552901798932</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="2.396634750335057" sigma-channel="2.119571201681442" sigma-noise="0.2990159518136188" total="3.213386180487788">
        <stand>2.341303326294784e-06 8.269982846944798e-06 1.0476034284813316 1.990244144646035e-05 1.3671583310095564e-20 1.5225196288682976 1.5222826389849036 0.10476034284813314</stand>
        <channel-parameters>0.08187205790184236 1.0652280120433402 0.06358810049089547 0.01932692002853178 0.10626209197108254 1.5722244391548441 0.9292846882752124</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="2.6194365373619797" sigma-channel="2.01765558632717" sigma-noise="0.34422809656423803" total="3.324285610588896">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 1.4805985939886923 2.812634982716651e-05 1.2451266664983072e-21 2.155772065678219 0.0008091315864986211 0.1480598593988692</stand>
        <channel-parameters>0.08182807441522184 1.5578641219740255 0.09191816323990996 0.06351871151283041 0.06313072828151814 0.0008173863352487161 1.2731173851304545</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="2.3969640463284665" sigma-channel="2.0604680535464994" sigma-noise="0.3302689828720116" total="3.178056456409223">
        <stand>2.22295090830483e-06 8.259520461646948e-06 1.046275007976621 1.987726279559317e-05 9.042622031874231e-21 1.5227372695100911 1.5235056746623485 0.10462750079766207</stand>
        <channel-parameters>0.08182352389011191 1.098145825734443 0.06302776012094798 0.1070800365006672 0.019240063369906708 1.6427690340523968 0.564278604948966</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="2.6189142159579517" sigma-channel="2.017390118525749" sigma-noise="0.3000860077708409" total="3.3194316038942318">
        <stand>1.2251744925741038e-06 1.1697122595289552e-05 1.4818516224996703 2.8150154825390365e-05 2.0756316196675596e-21 2.154267274648326 0.0010514652724163194 0.14818516224996703</stand>
        <channel-parameters>0.08181315400749885 1.5592956758566152 0.0919729384712902 0.0634502787460076 0.06307775542930441 0.0010622059143480988 1.2709451611364468</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="2.3964512744372075" sigma-channel="2.1193155287524412" sigma-noise="0.2990159518136188" total="3.2130806962480665">
        <stand>2.341303326294784e-06 8.2699828469448e-06 1.0476854434853418 1.990244144646035e-05 9.580873343295317e-21 1.522362333298925 1.5220940838392345 0.10476854434853414</stand>
        <channel-parameters>0.08187205790184236 1.0651071288478406 0.06358810049089547 0.01932692002853178 0.10626209197108254 1.5720296980466184 0.929169575767106</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="2.619205159766051" sigma-channel="2.0174302671893263" sigma-noise="0.34422809656423803" total="3.323966536290782">
        <stand>5.202319940617963e-07 1.1687230998446396e-05 1.4804824663809428 2.8126349827166507e-05 8.204127410801072e-22 2.155571479480628 0.0008051539192736881 0.14804824663809424</stand>
        <channel-parameters>0.08182807441522184 1.5576691107657274 0.09191816323990996 0.06351871151283041 0.06313072828151814 0.0008133680879202483 1.2729989256510592</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="2.396771828356359" sigma-channel="2.0602128977051133" sigma-noise="0.3302689828720116" total="3.1777460537494964">
        <stand>2.22295090830483e-06 8.259520461646948e-06 1.046357034411313 1.987726279559317e-05 9.365572818726882e-21 1.5225690671564742 1.5233144647695116 0.10463570344113128</stand>
        <channel-parameters>0.08182352389011191 1.0980118943452712 0.06302776012094798 0.1070800365006672 0.019240063369906708 1.6425628558305618 0.5642077866614706</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="2.618653192766213" sigma-channel="2.017149254143914" sigma-noise="0.3000860077708409" total="3.319079280393566">
        <stand>1.2251744925741038e-06 1.1697122595289552e-05 1.4817355769292622 2.8150154825390362e-05 5.887123718668119e-22 2.1540305592534414 0.001081535463459439 0.14817355769292623</stand>
        <channel-parameters>0.08181315400749885 1.5590978500363784 0.0919729384712902 0.0634502787460076 0.06307775542930441 0.0010925832702242252 1.2708055158380631</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="4.793177772373633" sigma-channel="4.231076644402868" sigma-noise="0.2990159518136188" total="6.400466644536716">
        <stand>2.341303326294783e-06 8.269982846944803e-06 2.0952478925836147 1.9902441446460343e-05 1.0334425179284836e-20 3.0449606099519086 3.0444710003969715 0.20952478925836135</stand>
        <channel-parameters>0.08187205790184239 2.1303955824889313 0.06358810049089544 0.01932692002853178 0.1062620919710826 3.1443515077555757 1.8585118202963709</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="5.238757362906609" sigma-channel="4.02657824273168" sigma-noise="0.34422809656423803" total="6.61637393401496">
        <stand>5.202319940617964e-07 1.1687230998446398e-05 2.9611390843590155 2.81263498271665e-05 9.966059438031031e-22 4.311443838257642 0.001616274339384776 0.2961139084359015</stand>
        <channel-parameters>0.08182807441522183 3.1156307383439006 0.09191816323990994 0.06351871151283042 0.06313072828151814 0.0016327635468331987 2.5461755405212103</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="4.793831993208725" sigma-channel="4.112608810504775" sigma-noise="0.3302689828720116" total="6.324828377782305">
        <stand>2.222950908304831e-06 8.25952046164695e-06 2.092591057293453 1.9877262795593168e-05 8.827321507305798e-21 3.0453904378433734 3.0469157443782784 0.20925910572934525</stand>
        <channel-parameters>0.08182352389011188 2.1962246857742995 0.06302776012094799 0.10708003650066722 0.019240063369906708 3.2854349789938757 1.1285218007541842</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="5.237697897143748" sigma-channel="4.026041266027018" sigma-noise="0.3000860077708409" total="6.6130582297116">
        <stand>1.2251744925741038e-06 1.1697122595289552e-05 2.963645182427768 2.815015482539037e-05 3.364070696381782e-23 4.308416191599209 0.0021179656403541992 0.29636451824277676</stand>
        <channel-parameters>0.08181315400749892 3.1184924388031123 0.09197293847129014 0.0634502787460076 0.06307775542930437 0.0021396005066342608 2.541820499623701</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="4.792994271645542" sigma-channel="4.2308204917768935" sigma-noise="0.2990159518136188" total="6.400159893401511">
        <stand>2.341303326294783e-06 8.2699828469448e-06 2.0953298513497325 1.990244144646035e-05 7.104917310758325e-21 3.0448033143825364 3.044282445251303 0.20953298513497318</stand>
        <channel-parameters>0.08187205790184239 2.1302746992934307 0.06358810049089544 0.01932692002853178 0.1062620919710826 3.144156766647349 1.858396707788265</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="5.238526030770119" sigma-channel="4.026352441193999" sigma-noise="0.34422809656423803" total="6.616053350618422">
        <stand>5.202319940617964e-07 1.1687230998446396e-05 2.9610230363802557 2.812634982716651e-05 4.835851626048813e-22 4.311243252060052 0.001612296672159843 0.2961023036380256</stand>
        <channel-parameters>0.08182807441522183 3.115435727135604 0.09191816323990994 0.06351871151283042 0.06313072828151814 0.001628745299504731 2.5460570810418157</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="4.793639750437757" sigma-channel="4.112353145902125" sigma-noise="0.3302689828720116" total="6.324516428521265">
        <stand>2.222950908304831e-06 8.259520461646948e-06 2.0926730274824146 1.987726279559317e-05 1.0334425179284836e-20 3.045222235489757 3.046724534485441 0.2092673027482414</stand>
        <channel-parameters>0.08182352389011188 2.196090754385128 0.06302776012094799 0.10708003650066722 0.019240063369906708 3.2852288007720407 1.128450982466689</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="5.237436919427097" sigma-channel="4.0257998859963795" sigma-noise="0.3000860077708409" total="6.612704576731543">
        <stand>1.2251744925741038e-06 1.1697122595289553e-05 2.9635292164300973 2.8150154825390372e-05 2.0857238317567054e-22 4.308179476204326 0.002148035831397319 0.2963529216430096</stand>
        <channel-parameters>0.08181315400749892 3.118294612982875 0.09197293847129014 0.0634502787460076 0.06307775542930437 0.0021699778625103878 2.541680854325318</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="0.23681986873600214" sigma-channel="0.23129913054224777" sigma-noise="0.2990159518136188" total="0.4460868496792317">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.08723584355270254 1.9873791634629036e-05 1.1787703720121766e-20 0.1796270835723295 0.1270101070276096 0.008723584355270255</stand>
        <channel-parameters>0.08187205790184235 0.08870563854658507 0.06349656462989692 0.019327406308170238 0.10631455865895756 0.1311769504391363 0.0775372397677363</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="0.21835671822875408" sigma-channel="0.27019954954061576" sigma-noise="0.34422809656423803" total="0.4890607686492769">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 0.12339856088822805 2.813091208569276e-05 3.059061619909834e-21 0.0001221814740402298 0.1797224628612713 0.012339856088822803</stand>
        <channel-parameters>0.08182807441522184 0.12992379293233758 0.09193307290385624 0.06349813717321093 0.06313072025827132 0.18155598882963442 5.1002701520892074e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="0.23676647968491935" sigma-channel="0.23023304720646287" sigma-noise="0.3302689828720116" total="0.4670580509697652">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.08720264349619625 1.9892674168007883e-05 2.8437610953414e-21 0.1795291773454978 0.12707201057215067 0.008720264349619623</stand>
        <channel-parameters>0.0818235238901119 0.09164579849779624 0.06307662722572382 0.01841387270738158 0.1123069437205477 0.1370194857390162 0.04699248760799614</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="0.21837253495703604" sigma-channel="0.270213428827578" sigma-noise="0.3000860077708409" total="0.4590789400551496">
        <stand>1.107140171458558e-06 1.1688532280224665e-05 0.12339222170401978 2.8129481476273467e-05 3.812613455899353e-21 5.868888532902894e-05 0.1797461066872851 0.01233922217040198</stand>
        <channel-parameters>0.08181315400749889 0.12994853266682546 0.09190539395233042 0.06354355130907366 0.06307775699321508 0.1815822002047847 2.4471070546959455e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="0.2364653650208797" sigma-channel="0.23108292852870596" sigma-noise="0.2990159518136188" total="0.44578663971777494">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.08711978120181083 1.987379163462904e-05 2.6015480052019117e-21 0.17936818186212597 0.12679577629636804 0.008711978120181079</stand>
        <channel-parameters>0.08187205790184235 0.0885667362015609 0.06349656462989692 0.019327406308170238 0.10631455865895756 0.13095558812106856 0.07742548310175312</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="0.21817193448028108" sigma-channel="0.2699617577162595" sigma-noise="0.34422809656423803" total="0.48884693523469985">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.12339847276593231 2.813091208569276e-05 5.355600548639798e-21 0.00015039173079606273 0.17949795133260407 0.012339847276593228</stand>
        <channel-parameters>0.08182807441522184 0.12974608960607673 0.09193307290385624 0.06349813717321093 0.06313072025827132 0.18132918683759686 6.277862185945011e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="0.2365163726697658" sigma-channel="0.23005429752574064" sigma-noise="0.3302689828720116" total="0.46684320215489766">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.08731864048500063 1.9892674168007883e-05 2.8437610953414e-21 0.17926391503530856 0.12690016710402519 0.008731864048500064</stand>
        <channel-parameters>0.0818235238901119 0.09150923981724791 0.06307662722572382 0.01841387270738158 0.1123069437205477 0.13683418998801528 0.04692305412643758</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="0.21820500163079104" sigma-channel="0.2699686129828563" sigma-noise="0.3000860077708409" total="0.4588551915282445">
        <stand>1.107140171458558e-06 1.1688532280224665e-05 0.12339226104371055 2.8129481476273467e-05 3.812613455899353e-21 6.299366386197417e-05 0.17954250542153677 0.012339226104371055</stand>
        <channel-parameters>0.08181315400749889 0.1297267499572541 0.09190539395233042 0.06354355130907366 0.06307775699321508 0.18137651916678935 2.6266002220617494e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="0.9467477133998826" sigma-channel="0.720569753780201" sigma-noise="0.2990159518136188" total="1.2267691479368765">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.34876927930342333 1.987379163462904e-05 1.0406192020807647e-20 0.7181199817240124 0.507718932013576 0.03487692793034234</stand>
        <channel-parameters>0.08187205790184238 0.35461420066880395 0.06349656462989692 0.019327406308170238 0.10631455865895754 0.5243757582794436 0.30998132407197043</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="0.8731496526526769" sigma-channel="0.9054713600364609" sigma-noise="0.34422809656423803" total="1.3041325401346318">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.49359411136841996 2.8130912085692753e-05 5.346629693449446e-21 0.0005310412812946687 0.7185530841520844 0.049359411136841995</stand>
        <channel-parameters>0.08182807441522184 0.5194286167399591 0.09193307290385623 0.06349813717321093 0.06313072025827132 0.7258837523304812 0.00022167468659140533</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="0.9466906541339494" sigma-channel="0.702308456561167" sigma-noise="0.3302689828720116" total="1.2241478521115032">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.34898457084826295 1.9892674168007886e-05 6.781966523905674e-21 0.7177188159167076 0.5080302770864145 0.0348984570848263</stand>
        <channel-parameters>0.0818235238901119 0.36637835597036245 0.06307662722572382 0.018413872707381585 0.1123069437205477 0.5477999993295634 0.1878658002096467</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="0.873238803077078" sigma-channel="0.9055949651240656" sigma-noise="0.3000860077708409" total="1.2933289837150432">
        <stand>1.107140171458558e-06 1.1688532280224665e-05 0.49356894582608346 2.8129481476273474e-05 3.7677591799475966e-21 0.00024121270911553363 0.718679024850518 0.04935689458260834</stand>
        <channel-parameters>0.08181315400749889 0.5194614566029448 0.09190539395233041 0.06354355130907366 0.06307775699321508 0.7260202792621457 0.00010057667969832484</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="0.9463932107104334" sigma-channel="0.720292231204858" sigma-noise="0.2990159518136188" total="1.2263325597291623">
        <stand>8.67883618026746e-07 8.2580781038483e-06 0.3486532197146301 1.987379163462904e-05 1.220036305887793e-21 0.7178610800138093 0.5075046012823345 0.03486532197146301</stand>
        <channel-parameters>0.08187205790184238 0.35447529832377983 0.06349656462989692 0.019327406308170238 0.10631455865895754 0.5241543959613759 0.3098695674059872</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="0.8729648688959523" sigma-channel="0.9051876049060114" sigma-noise="0.34422809656423803" total="1.3038118134402092">
        <stand>2.1989503704156736e-06 1.1689126735703403e-05 0.49359402324822144 2.8130912085692753e-05 3.0500907647194828e-21 0.0005592515380505015 0.718328572623417 0.04935940232482214</stand>
        <channel-parameters>0.08182807441522184 0.5192509134136982 0.09193307290385623 0.06349813717321093 0.06313072025827132 0.7256569503384439 0.0002334506069299634</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="0.9464405460630354" sigma-channel="0.7020741152426025" sigma-noise="0.3302689828720116" total="1.2238199914910253">
        <stand>2.4684856377498597e-06 8.265924288326225e-06 0.3491005650765245 1.9892674168007883e-05 2.1888886664457466e-21 0.7174535536065182 0.507858433618289 0.03491005650765244</stand>
        <channel-parameters>0.0818235238901119 0.3662417972898141 0.06307662722572382 0.018413872707381585 0.1123069437205477 0.5476147035785625 0.18779636672808817</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="0.8730712697432442" sigma-channel="0.9053028556050071" sigma-noise="0.3000860077708409" total="1.2930113357884772">
        <stand>1.107140171458558e-06 1.1688532280224665e-05 0.493568985164838 2.8129481476273467e-05 3.7677591799475966e-21 0.00024551748764847884 0.7184754235847697 0.04935689851648379</stand>
        <channel-parameters>0.08181315400749889 0.5192396738933734 0.09190539395233041 0.06354355130907366 0.06307775699321508 0.7258145982241504 0.0001023716113719829</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="2.839888632154716" sigma-channel="2.119551297088925" sigma-noise="0.2990159518136188" total="3.55624460399899">
        <stand>8.678836180267464e-07 8.2580781038483e-06 1.0461917665359886 1.987379163462904e-05 3.4448083930949455e-21 2.154101043461834 1.5229424653094863 0.10461917665359884</stand>
        <channel-parameters>0.08187205790184236 1.0637036996613878 0.06349656462989692 0.01932740630817024 0.10631455865895753 1.572905912520263 0.9298322155499281</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="2.61926416625981" sigma-channel="2.6817986012422295" sigma-noise="0.34422809656423803" total="3.7644496932143636">
        <stand>2.1989503704156736e-06 1.1689126735703405e-05 1.4807822459761133 2.813091208569276e-05 8.719671245021581e-21 0.0016213341006398394 2.155434740927586 0.1480782245976113</stand>
        <channel-parameters>0.08182807441522184 1.5581081468936162 0.09193307290385622 0.06349813717321091 0.06313072025827131 2.1774244549994064 0.0006767999801127739</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="2.8398218401211097" sigma-channel="2.061344639059225" sigma-noise="0.3302689828720116" total="3.524600318568669">
        <stand>2.468485637749859e-06 8.265924288326226e-06 1.0470697185519018 1.9892674168007883e-05 8.073769671316279e-21 2.152891185439933 1.5239189877911181 0.10470697185519014</stand>
        <channel-parameters>0.08182352389011191 1.0989985092305388 0.06307662722572381 0.01841387270738158 0.11230694372054773 1.6432147022376893 0.5635279671473814</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="2.619548869363803" sigma-channel="2.6821782945370183" sigma-noise="0.3000860077708409" total="3.761139228309759">
        <stand>1.1071401714585583e-06 1.1688532280224663e-05 1.4807068768209997 2.812948147627347e-05 1.0765026228421704e-20 0.0007279429058795459 2.1558334732858055 0.14807068768209997</stand>
        <channel-parameters>0.08181315400749885 1.5581625870992626 0.09190539395233042 0.06354355130907369 0.06307775699321506 2.177855156748442 0.00030352497076863264</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="2.8395341382353947" sigma-channel="2.1192682901900324" sigma-noise="0.2990159518136188" total="3.5557928437196975">
        <stand>8.678836180267464e-07 8.258078103848299e-06 1.0460757305181716 1.987379163462904e-05 6.889616786189891e-21 2.1538421417516305 1.5227281345782449 0.10460757305181717</stand>
        <channel-parameters>0.08187205790184236 1.0635647973163638 0.06349656462989692 0.01932740630817024 0.10631455865895753 1.572684550202195 0.9297204588839447</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="2.619079382512745" sigma-channel="2.681511213161785" sigma-noise="0.34422809656423803" total="3.764116387770172">
        <stand>2.1989503704156736e-06 1.1689126735703405e-05 1.4807821578738112 2.8130912085692753e-05 1.0119124654716402e-20 0.0016495443573956718 2.1552102293989193 0.14807821578738103</stand>
        <channel-parameters>0.08182807441522184 1.557930443567355 0.09193307290385622 0.06349813717321091 0.06313072025827131 2.177197653007369 0.0006885759004513321</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="2.8395717232748736" sigma-channel="2.061105142002045" sigma-noise="0.3302689828720116" total="3.524258727598872">
        <stand>2.468485637749859e-06 8.265924288326226e-06 1.0471856892224602 1.9892674168007883e-05 6.351365474768805e-21 2.1526259231297438 1.5237471443229922 0.10471856892224607</stand>
        <channel-parameters>0.08182352389011191 1.0988619505499904 0.06307662722572381 0.01841387270738158 0.11230694372054773 1.6430294064866882 0.5634585336658231</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="2.6193813360249893" sigma-channel="2.681882447500463" sigma-noise="0.3000860077708409" total="3.76081156903493">
        <stand>1.1071401714585583e-06 1.1688532280224663e-05 1.4807069161517645 2.8129481476273474e-05 9.042622031874231e-21 0.0007322476844124911 2.155629872020057 0.14807069161517647</stand>
        <channel-parameters>0.08181315400749885 1.5579408043896916 0.09190539395233042 0.06354355130907369 0.06307775699321506 2.177649475710446 0.0003053199024422907</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="5.679600002365397" sigma-channel="4.231023231250746" sigma-noise="0.2990159518136188" total="7.088640512093383">
        <stand>8.678836180267458e-07 8.2580781038483e-06 2.092325475279975 1.987379163462904e-05 6.889616786189891e-21 4.308072636068567 3.0457777652533524 0.20923254752799755</stand>
        <channel-parameters>0.08187205790184239 2.127337948150263 0.06349656462989692 0.01932740630817024 0.10631455865895759 3.1457011438814924 1.859608552766864</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="5.238435939140741" sigma-channel="5.356971015607326" sigma-noise="0.34422809656423803" total="7.500456154995012">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 2.9615644478708694 2.8130912085692753e-05 8.612020982737363e-21 0.003256773329657594 4.310757226090839 0.29615644478708686</stand>
        <channel-parameters>0.08182807441522183 3.1161274421241023 0.09193307290385622 0.06349813717321093 0.06313072025827134 4.354735509002795 0.0013594879203948271</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="5.679518633140373" sigma-channel="4.113964330804212" sigma-noise="0.3302689828720116" total="7.020734435966465">
        <stand>2.4684856377498597e-06 8.265924288326226e-06 2.0941974621997717 1.9892674168007883e-05 7.535518359895193e-21 4.305649739724772 3.047752053848173 0.20941974621997714</stand>
        <channel-parameters>0.08182352389011188 2.197928739120804 0.06307662722572382 0.01841387270738158 0.11230694372054767 3.2863367565998782 1.1270212175539835</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="5.239013970840402" sigma-channel="5.357729450504816" sigma-noise="0.3000860077708409" total="7.499505574604727">
        <stand>1.107140171458558e-06 1.1688532280224665e-05 2.9614137733208667 2.812948147627347e-05 9.688523605579533e-21 0.0014580382010255645 4.311565145938737 0.29614137733208656</stand>
        <channel-parameters>0.08181315400749892 3.11621428284374 0.09190539395233042 0.06354355130907366 0.06307775699321508 4.355607472977886 0.0006079474073740943</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="5.679245538050919" sigma-channel="4.2307396933646" sigma-noise="0.2990159518136188" total="7.08818726995281">
        <stand>8.678836180267458e-07 8.2580781038483e-06 2.0922095188283447 1.9873791634629042e-05 6.889616786189891e-21 4.307813734358364 3.0455634345221108 0.2092209518828345</stand>
        <channel-parameters>0.08187205790184239 2.12719904580524 0.06349656462989692 0.01932740630817024 0.10631455865895759 3.1454797815634246 1.8594967961008821</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="5.238251155428119" sigma-channel="5.3566832797387045" sigma-noise="0.34422809656423803" total="7.5001215929637075">
        <stand>2.1989503704156736e-06 1.1689126735703406e-05 2.9615643598289796 2.813091208569275e-05 1.0119124654716402e-20 0.003284983586413427 4.3105327145621715 0.2961564359828979</stand>
        <channel-parameters>0.08182807441522183 3.1159497387978417 0.09193307290385622 0.06349813717321093 0.06313072025827134 4.3545087070107575 0.0013712638407333854</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="5.679268486677536" sigma-channel="4.113724332760701" sigma-noise="0.3302689828720116" total="7.020391444268855">
        <stand>2.4684856377498597e-06 8.265924288326228e-06 2.0943133533489533 1.9892674168007886e-05 5.81311416334772e-21 4.305384477414581 3.047580210380048 0.20943133533489522</stand>
        <channel-parameters>0.08182352389011188 2.197792180440256 0.06307662722572382 0.01841387270738158 0.11230694372054767 3.286151460848878 1.1269517840724255</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="5.238846437486153" sigma-channel="5.357433245674442" sigma-noise="0.3000860077708409" total="7.499176927468706">
        <stand>1.107140171458558e-06 1.1688532280224665e-05 2.9614138126246616 2.8129481476273467e-05 9.042622031874231e-21 0.0014623429795585102 4.31136154467299 0.2961413812624662</stand>
        <channel-parameters>0.08181315400749892 3.1159925001341695 0.09190539395233042 0.06354355130907366 0.06307775699321508 4.355401791939892 0.0006097423390477524</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="0.24314173404599634" sigma-channel="0.22308075989519022" sigma-noise="0.2990159518136188" total="0.4453015469424218">
        <stand>1.1503598497665445e-06 6.853281703293507e-09 1.388092299536548e-06 1.6493025480247338e-08 1.9915298522580155e-21 0.21991708583050354 0.10370331813130781 1.3880922995394928e-07</stand>
        <channel-parameters>0.08187205790184235 6.679345929712668e-05 5.269505072823596e-05 0.022239030609487575 0.12274384550612408 0.10710553153008054 0.12660870173797792</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="0.20628395537448885" sigma-channel="0.2523334076296303" sigma-noise="0.34422809656423803" total="0.47404451406504394">
        <stand>6.469488502637444e-07 9.539007307331016e-06 0.10073392662714006 2.295646047943734e-05 3.059061619909834e-21 0.1037826092133321 0.14674277644213823 0.010073392662714004</stand>
        <channel-parameters>0.08182807441522184 0.10603323291922043 0.07502273472121002 8.392310129797775e-06 0.10304510602024317 0.14823984412634894 0.08666898120647971</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="0.19136752248330238" sigma-channel="0.24023238134904248" sigma-noise="0.3302689828720116" total="0.45101078341580936">
        <stand>2.720127519736506e-06 1.349484363986727e-05 0.14243701313685708 3.247652871140095e-05 4.04585569084849e-21 0.0732494216004505 0.10375386216377291 0.01424370131368571</stand>
        <channel-parameters>0.0818235238901119 0.14961789325484184 0.102978105297127 0.05125380968586185 0.05369658123545724 0.1118759416263821 4.093595453202041e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="0.20626369207103235" sigma-channel="0.2523228805066621" sigma-noise="0.3000860077708409" total="0.44301598024653027">
        <stand>7.264841284141485e-07 9.545934422177998e-06 0.1008070002578312 2.297313119087489e-05 1.0702230242089245e-20 0.10364328079462168 0.14676208154523857 0.01008070002578312</stand>
        <channel-parameters>0.08181315400749889 0.106129888527899 0.07505842843910232 3.807285873671674e-05 0.10299239545694672 0.14826124562454054 0.08652913390407545</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="0.2427909341763902" sigma-channel="0.2228889012267685" sigma-noise="0.2990159518136188" total="0.44501397668761455">
        <stand>1.1503598497665445e-06 6.853281703293247e-09 0.0001434867508267694 1.6493025480244277e-08 1.9915298522580155e-21 0.21961171264648593 0.10352831782206132 1.4348675082677233e-05</stand>
        <channel-parameters>0.08187205790184235 8.032279548793856e-05 5.269505072823596e-05 0.022239030609487575 0.12274384550612408 0.10692478995423207 0.12642342503522067</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="0.20606916410252035" sigma-channel="0.25212390154501263" sigma-noise="0.34422809656423803" total="0.4738395768489891">
        <stand>6.469488502637444e-07 9.539007307331018e-06 0.10066685424003696 2.295646047943734e-05 7.625226911798707e-22 0.10368061401449427 0.14655946354660263 0.010066685424003694</stand>
        <channel-parameters>0.08182807441522184 0.10587249477401824 0.07502273472121002 8.392310129797775e-06 0.10304510602024317 0.14805466107530268 0.08657225584317293</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="0.1912907316995076" sigma-channel="0.2400254741920904" sigma-noise="0.3302689828720116" total="0.4508680220891519">
        <stand>2.720127519736506e-06 1.349484363986727e-05 0.14248434516253475 3.247652871140095e-05 4.04585569084849e-21 0.07315441212475303 0.10361355255959365 0.014248434516253477</stand>
        <channel-parameters>0.0818235238901119 0.14939871005545843 0.102978105297127 0.05125380968586185 0.05369658123545724 0.11172464827922933 3.9821010982394685e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="0.20603408279349664" sigma-channel="0.25210735862405137" sigma-noise="0.3000860077708409" total="0.4427863769412906">
        <stand>7.264841284141485e-07 9.545934422177998e-06 0.10074003535033973 2.2973131190874897e-05 3.812613455899353e-21 0.10348749464629406 0.1465958418078825 0.01007400353503397</stand>
        <channel-parameters>0.08181315400749889 0.10594491774900645 0.07505842843910232 3.807285873671674e-05 0.10299239545694672 0.14809330776025564 0.08641511472117173</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="0.9720406954546205" sigma-channel="0.6795379571209171" sigma-noise="0.2990159518136188" total="1.223129383273485">
        <stand>1.1503598497665445e-06 6.85328170329302e-09 0.0002187020478494988 1.6493025480245892e-08 1.220036305887793e-21 0.8792102835459877 0.4145507720613615 2.187020478495107e-05</stand>
        <channel-parameters>0.08187205790184238 0.00028746784147469593 5.269505072823596e-05 0.02223903060948757 0.1227438455061241 0.42815101375654935 0.5061568918977757</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="0.8248136230831635" sigma-channel="0.8209640183229614" sigma-noise="0.34422809656423803" total="1.2135865913352855">
        <stand>6.469488502637444e-07 9.539007307331018e-06 0.4028350971297977 2.295646047943734e-05 3.0500907647194828e-21 0.41497744405507175 0.5866961364252496 0.04028350971297976</stand>
        <channel-parameters>0.08182807441522184 0.4238918244590785 0.07502273472121002 8.392310129797775e-06 0.10304510602024317 0.5926816019288265 0.34653083678095875</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="0.7653548305474828" sigma-channel="0.7619981941686782" sigma-noise="0.3302689828720116" total="1.1293745462006861">
        <stand>2.720127519736506e-06 1.3494843639867266e-05 0.5698190511491582 3.247652871140096e-05 2.4041891910141806e-21 0.29285517218825574 0.41480498424882273 0.056981905114915805</stand>
        <channel-parameters>0.0818235238901119 0.5981427982202924 0.10297810529712702 0.05125380968586185 0.053696581235457244 0.44727682648479905 0.00016207140280363847</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="0.824710339898205" sigma-channel="0.820973736968032" sigma-noise="0.3000860077708409" total="1.2017473251836717">
        <stand>7.264841284141485e-07 9.545934422177998e-06 0.4031275528732588 2.2973131190874897e-05 8.360837037407523e-21 0.41433944395599526 0.5867989665749201 0.04031275528732586</stand>
        <channel-parameters>0.08181315400749889 0.4242420979432571 0.07505842843910233 3.8072858736716756e-05 0.10299239545694672 0.592793075701735 0.34594550684194625</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="0.971689895569221" sigma-channel="0.6792860830215147" sigma-noise="0.2990159518136188" total="1.2227106669924166">
        <stand>1.1503598497665445e-06 6.85328170329328e-09 0.0003607973246557249 1.649302548024436e-08 5.81311416334772e-21 0.8789049103619702 0.41437577175211493 3.6079732465573666e-05</stand>
        <channel-parameters>0.08187205790184238 0.00030099717766556916 5.269505072823596e-05 0.02223903060948757 0.1227438455061241 0.427970272180701 0.5059716151950185</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="0.8245988325957172" sigma-channel="0.8207065077591232" sigma-noise="0.34422809656423803" total="1.2132664130604762">
        <stand>6.469488502637444e-07 9.53900730733102e-06 0.4027680263389102 2.2956460479437345e-05 7.535518359895193e-22 0.41487544885623384 0.5865128235297139 0.040276802633891017</stand>
        <channel-parameters>0.08182807441522184 0.4237310863138763 0.07502273472121002 8.392310129797775e-06 0.10304510602024317 0.5924964188777802 0.3464341114176519</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="0.7652780389091924" sigma-channel="0.7617373384352056" sigma-noise="0.3302689828720116" total="1.1291465142532937">
        <stand>2.720127519736506e-06 1.3494843639867266e-05 0.5698663820484092 3.247652871140096e-05 2.4041891910141806e-21 0.2927601627125584 0.41466467464464357 0.056986638204840935</stand>
        <channel-parameters>0.0818235238901119 0.5979236150209088 0.10297810529712702 0.05125380968586185 0.053696581235457244 0.4471255331376466 0.00016095645925402353</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="0.8244807314035809" sigma-channel="0.8207088483573954" sigma-noise="0.3000860077708409" total="1.2014087989888151">
        <stand>7.264841284141485e-07 9.545934422177998e-06 0.4030605895594249 2.2973131190874897e-05 3.7677591799475966e-21 0.41418365780766764 0.5866327268375641 0.040306058955942504</stand>
        <channel-parameters>0.08181315400749889 0.4240571271643646 0.07505842843910233 3.8072858736716756e-05 0.10299239545694672 0.59262513783745 0.3458314876590425</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="2.915771279206298" sigma-channel="1.9941941536723706" sigma-noise="0.2990159518136188" total="3.5451294778363738">
        <stand>1.150359849766544e-06 6.853281703293699e-09 0.0007982158496857678 1.649302548024242e-08 1.8300544588316895e-21 2.6373254774539463 1.2434773158748385 7.98215849685859e-05</stand>
        <channel-parameters>0.08187205790184236 0.0008759328606150081 5.2695050728235946e-05 0.02223903060948757 0.12274384550612408 1.2842722996938003 1.5182853989905691</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="2.4742260734264065" sigma-channel="2.4250832120750325" sigma-noise="0.34422809656423803" total="3.4815680706221226">
        <stand>6.469488502637443e-07 9.539007307331016e-06 1.2084382137876766 2.2956460479437345e-05 9.257922556442665e-21 1.2448303369663771 1.7599050963802125 0.12084382137876762</stand>
        <channel-parameters>0.08182807441522184 1.271514735232033 0.07502273472121002 8.392310129797772e-06 0.10304510602024317 1.7778596227354324 1.039495784979569</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="2.2959876905277907" sigma-channel="2.245462051187693" sigma-noise="0.3302689828720116" total="3.2284263812926715">
        <stand>2.720127519736506e-06 1.349484363986727e-05 1.70950448915303 3.247652871140096e-05 7.858469146747844e-21 0.87847050708907 1.2442746431422893 0.170950448915303</stand>
        <channel-parameters>0.08182352389011191 1.7942092114614934 0.10297810529712709 0.051253809685861844 0.053696581235457244 1.341679186107245 0.0004850992648613276</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="2.4739014053400217" sigma-channel="2.4251184285863805" sigma-noise="0.3000860077708409" total="3.477274675384798">
        <stand>7.264841284141488e-07 9.545934422177998e-06 1.2093156885060274 2.29731311908749e-05 9.903824130147969e-21 1.242862545719658 1.7602306599874042 0.12093156885060272</stand>
        <channel-parameters>0.08181315400749885 1.2725413230508789 0.07505842843910233 3.807285873671672e-05 0.10299239545694673 1.7782112892409194 1.0377225013429348</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="2.9154204793113316" sigma-channel="1.9939367002984303" sigma-noise="0.2990159518136188" total="3.5446961330167515">
        <stand>1.150359849766544e-06 6.8532817032937735e-09 0.0009402822678299025 1.6493025480243427e-08 9.688523605579533e-21 2.6370201042699275 1.2433023155655916 9.402822678299938e-05</stand>
        <channel-parameters>0.08187205790184236 0.0008894621968057675 5.2695050728235946e-05 0.02223903060948757 0.12274384550612408 1.2840915581179515 1.5181001222878128</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="2.474011289658386" sigma-channel="2.4248217136481887" sigma-noise="0.34422809656423803" total="3.4812332853173067">
        <stand>6.469488502637443e-07 9.539007307331016e-06 1.2083711566184474 2.295646047943734e-05 1.1949179113548092e-20 1.2447283417675397 1.7597217834846772 0.12083711566184471</stand>
        <channel-parameters>0.08182807441522184 1.2713539970868315 0.07502273472121002 8.392310129797772e-06 0.10304510602024317 1.7776744396843869 1.0393990596162626</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="2.2959108916600894" sigma-channel="2.2451965165379435" sigma-noise="0.3302689828720116" total="3.2281870796725607">
        <stand>2.720127519736506e-06 1.349484363986727e-05 1.7095518104396719 3.247652871140096e-05 8.073769671316279e-21 0.8783754976133723 1.2441343335381099 0.17095518104396715</stand>
        <channel-parameters>0.08182352389011191 1.7939900282621097 0.10297810529712709 0.051253809685861844 0.053696581235457244 1.3415278927600924 0.0004839843213116611</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="2.473671803559768" sigma-channel="2.424849439369768" sigma-noise="0.3000860077708409" total="3.4769237275784977">
        <stand>7.264841284141488e-07 9.545934422177998e-06 1.2092487387920237 2.2973131190874904e-05 1.1195627277558573e-20 1.242706759571331 1.7600644202500486 0.12092487387920241</stand>
        <channel-parameters>0.08181315400749885 1.2723563522719867 0.07505842843910233 3.807285873671672e-05 0.10299239545694673 1.7780433513766345 1.037608482160031</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="5.831367157115392" sigma-channel="3.979877321455382" sigma-noise="0.2990159518136188" total="7.066376508109224">
        <stand>1.1503598497665447e-06 6.853281703293566e-09 0.0016675136160918252 1.6493025480243066e-08 1.0334425179284836e-20 5.274498268315883 2.4868671315950523 0.00016675136160920076</stand>
        <channel-parameters>0.08187205790184239 0.0017586303893252953 5.269505072823595e-05 0.022239030609487568 0.12274384550612412 2.568454228599675 3.0364781596297603</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="4.94834474325699" sigma-channel="4.842934898595284" sigma-noise="0.34422809656423803" total="6.932432986521791">
        <stand>6.469488502637447e-07 9.539007307331016e-06 2.416842876000105 2.2956460479437352e-05 9.257922556442665e-21 2.489609676333336 3.5197185363126575 0.24168428760001037</stand>
        <channel-parameters>0.08182807441522183 2.5429491013914656 0.07502273472121 8.392310129797775e-06 0.1030451060202432 3.555626653945342 2.0789432072774856</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="4.591936991368237" sigma-channel="4.4831659850399115" sigma-noise="0.3302689828720116" total="6.426020555768723">
        <stand>2.720127519736507e-06 1.3494843639867266e-05 3.419032655173543 3.247652871140096e-05 7.104917310758325e-21 1.7568935094402913 2.4884791314824883 0.3419032655173542</stand>
        <channel-parameters>0.08182352389011188 3.588308831323295 0.102978105297127 0.051253809685861844 0.05369658123545726 2.683282725540914 0.0009696410579478071</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="4.947687997987751" sigma-channel="4.843004144185377" sigma-noise="0.3000860077708409" total="6.9299608424643075">
        <stand>7.264841284141482e-07 9.545934422177998e-06 2.41859787920126 2.2973131190874904e-05 7.966119409032062e-21 2.485647198365153 3.5203782001061317 0.24185978792012602</stand>
        <channel-parameters>0.08181315400749892 2.5449901607123118 0.0750584284391023 3.807285873671677e-05 0.10299239545694672 3.5563386095496976 2.075387993094418</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="5.831016357191012" sigma-channel="3.9796193258082773" sigma-noise="0.2990159518136188" total="7.06594171187499">
        <stand>1.1503598497665447e-06 6.853281703293833e-09 0.0018094826189395162 1.6493025480241346e-08 7.750818884463627e-21 5.274192895131866 2.486692131285806 0.0001809482618939698</stand>
        <channel-parameters>0.08187205790184239 0.001772159725516275 5.269505072823595e-05 0.022239030609487568 0.12274384550612412 2.5682734870238266 3.036292882927004</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="4.948129982171624" sigma-channel="4.842673016735206" sigma-noise="0.34422809656423803" total="6.932096742685091">
        <stand>6.469488502637447e-07 9.539007307331021e-06 2.4167758648121427 2.2956460479437355e-05 1.1841528851263874e-20 2.4895076811344983 3.519535223417123 0.24167758648121423</stand>
        <channel-parameters>0.08182807441522183 2.5427883632462622 0.07502273472121 8.392310129797775e-06 0.1030451060202432 3.555441470894296 2.078846481914178</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="4.591860168098371" sigma-channel="4.48289999871947" sigma-noise="0.3302689828720116" total="6.425780092948617">
        <stand>2.720127519736507e-06 1.3494843639867266e-05 3.4190799440118607 3.247652871140096e-05 7.535518359895193e-21 1.7567984999645938 2.488338821878309 0.34190799440118613</stand>
        <channel-parameters>0.08182352389011188 3.5880896481239115 0.102978105297127 0.051253809685861844 0.05369658123545726 2.6831314321937607 0.0009685261143981358</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="4.947458418873285" sigma-channel="4.84273476069895" sigma-noise="0.3000860077708409" total="6.929608674450664">
        <stand>7.264841284141482e-07 9.545934422178e-06 2.4185309753948414 2.2973131190874897e-05 9.688523605579533e-21 2.485491412216825 3.5202119603687745 0.2418530975394842</stand>
        <channel-parameters>0.08181315400749892 2.544805189933418 0.0750584284391023 3.807285873671677e-05 0.10299239545694672 3.556170671685411 2.0752739739115134</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="0.19133898368333133" sigma-channel="0.2354016867758369" sigma-noise="0.2990159518136188" total="0.42595199289695046">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.14247018984010237 3.2484057760818036e-05 5.337658838259095e-21 0.07333558009663234 0.10359423527060255 0.014247018984010238</stand>
        <channel-parameters>0.08187205790184235 0.14497824582635727 0.10378623822628136 0.053799758855807206 0.05078142404710899 0.10699286996835633 6.291673526147094e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="0.20628093508705675" sigma-channel="0.2525926952987811" sigma-noise="0.34422809656423803" total="0.4741812695192965">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.1008092176584321 2.2973676456279848e-05 7.616256056608356e-21 0.10386257306818406 0.14662969047410698 0.01008092176584321</stand>
        <channel-parameters>0.08182807441522184 0.10611504071483573 0.07507899729987623 0.10371722924019149 4.694156643058611e-05 0.1481256044569064 0.08666901241987676</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="0.2431753167060466" sigma-channel="0.20217472745763632" sigma-noise="0.3302689828720116" total="0.4572597250195655">
        <stand>9.099361126656497e-07 7.103205792614689e-09 0.00014613409059464116 1.7094489793524537e-08 6.988296193283756e-21 0.21995001898966451 0.10371211227228865 1.4613409059464023e-05</stand>
        <channel-parameters>0.0818235238901119 8.175618224876021e-05 5.4204012553224287e-05 0.12360715769095994 0.022277689318734025 0.11183092346199577 0.07680066029952394</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="0.20626996324801136" sigma-channel="0.2525800962460069" sigma-noise="0.3000860077708409" total="0.44316544858305373">
        <stand>2.7271856968673843e-06 9.555386789314745e-06 0.10090656577629348 2.299587914415984e-05 4.306010491368681e-21 0.10372854380748164 0.14664150143608323 0.010090656577629345</stand>
        <channel-parameters>0.08181315400749889 0.10621712392880833 0.07513275116026677 0.10365194416878949 1.3147824297932411e-05 0.14813943379826577 0.08652911411463247</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="0.19126912970895363" sigma-channel="0.23521511819727817" sigma-noise="0.2990159518136188" total="0.42581753280857804">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.1425175799552718 3.248405776081803e-05 3.0411199095291314e-21 0.07324793164083278 0.10346132631633911 0.014251757995527177</stand>
        <channel-parameters>0.08187205790184235 0.14477653104683008 0.10378623822628136 0.053799758855807206 0.05078142404710899 0.10685560064613975 6.56179710860616e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="0.20606845575860397" sigma-channel="0.2523853124087265" sigma-noise="0.34422809656423803" total="0.47397841389943546">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.10074209505197615 2.2973676456279838e-05 7.616256056608356e-21 0.10375598485486011 0.14645287308194982 0.010074209505197617</stand>
        <channel-parameters>0.08182807441522184 0.1059496036417112 0.07507899729987623 0.10371722924019149 4.694156643058611e-05 0.1479469831762702 0.08657229426337405</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="0.24281630642866306" sigma-channel="0.20202873368179977" sigma-noise="0.3302689828720116" total="0.4570043423732898">
        <stand>9.099361126656497e-07 7.103205792615465e-09 4.01750848691755e-06 1.7094489793523005e-08 2.395218335823829e-21 0.21963421934776522 0.1035401774289867 4.0175084869166965e-07</stand>
        <channel-parameters>0.0818235238901119 7.563552419881889e-05 5.4204012553224287e-05 0.12360715769095994 0.022277689318734025 0.11164552918276957 0.07668612946385968</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="0.20602288187700993" sigma-channel="0.25235065776965065" sigma-noise="0.3000860077708409" total="0.4429197380943018">
        <stand>2.7271856968673843e-06 9.555386789314745e-06 0.10083953451256192 2.299587914415984e-05 2.8706736609124542e-22 0.1036074797249407 0.146426157282378 0.010083953451256188</stand>
        <channel-parameters>0.08181315400749889 0.10606767844075063 0.07513275116026677 0.10365194416878949 1.3147824297932411e-05 0.14792188991955987 0.08641509348019036</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="0.7652510862918632" sigma-channel="0.7361246268109328" sigma-noise="0.2990159518136188" total="1.1031315563918096">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.5699518450970682 3.2484057760818036e-05 1.6147539342632556e-21 0.29321084770283 0.414177577651015 0.0569951845097068</stand>
        <channel-parameters>0.08187205790184238 0.5796104111361384 0.10378623822628137 0.05379975885580719 0.05078142404710899 0.42776557589010056 0.00025571879478279323</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="0.8248050107217731" sigma-channel="0.8208965730822968" sigma-noise="0.34422809656423803" total="1.2135351135728383">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.40313618592533895 2.2973676456279838e-05 7.499634939133788e-21 0.4152904099527503 0.5862535358081921 0.04031361859253391</stand>
        <channel-parameters>0.08182807441522184 0.42421200724965613 0.0750789972998762 0.10371722924019149 4.694156643058612e-05 0.5922344859066712 0.34653097244475306</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="0.9721627112810122" sigma-channel="0.5626614686443044" sigma-noise="0.3302689828720116" total="1.170797107337359">
        <stand>9.099361126656497e-07 7.103205792615255e-09 0.00037135979814319946 1.709448979352196e-08 3.9471762837546245e-22 0.8793263764958089 0.4145905468242017 3.7135979814319594e-05</stand>
        <channel-parameters>0.0818235238901119 0.0003178437419200996 5.4204012553224287e-05 0.12360715769095998 0.02227768931873402 0.4470456024291439 0.30703084494459937</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="0.8247092145613092" sigma-channel="0.8208660941688808" sigma-noise="0.3000860077708409" total="1.201673019252012">
        <stand>2.7271856968673847e-06 9.555386789314745e-06 0.4035257154119579 2.299587914415984e-05 1.2630964108014798e-20 0.4147325791061151 0.5862429895137752 0.0403525715411958</stand>
        <channel-parameters>0.08181315400749889 0.4246443274831468 0.07513275116026678 0.1036519441687895 1.3147824297932405e-05 0.5922314193750043 0.3459454255068667</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="0.765181231462831" sigma-channel="0.7358860353099087" sigma-noise="0.2990159518136188" total="1.1029238928349114">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 0.5699992340844285 3.2484057760818036e-05 5.2748628519266346e-21 0.2931231992470304 0.41404466869675155 0.05699992340844286</stand>
        <channel-parameters>0.08187205790184238 0.5794086963566111 0.10378623822628137 0.05379975885580719 0.05078142404710899 0.42762830656788386 0.0002584200306073341</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="0.8245925321792847" sigma-channel="0.8206413884905204" sigma-noise="0.34422809656423803" total="1.2132180822480896">
        <stand>2.0258643861759598e-07 9.546160994157023e-06 0.4030690649162938 2.2973676456279838e-05 6.100181529438965e-22 0.41518382173942636 0.586076718416035 0.04030690649162939</stand>
        <channel-parameters>0.08182807441522184 0.42404657017653163 0.0750789972998762 0.10371722924019149 4.694156643058612e-05 0.5920558646260351 0.3464342542882503</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="0.9718037009898601" sigma-channel="0.5624516721807961" sigma-noise="0.3302689828720116" total="1.1703981877309433">
        <stand>9.099361126656497e-07 7.103205792615513e-09 0.00022924659818303526 1.709448979352502e-08 4.98779548583539e-21 0.8790105768539095 0.4144186119808998 2.292465981830317e-05</stand>
        <channel-parameters>0.0818235238901119 0.00031172308387021754 5.4204012553224287e-05 0.12360715769095998 0.02227768931873402 0.44686020814991756 0.30691631410893505</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="0.8244621339739177" sigma-channel="0.8205837814535494" sigma-noise="0.3000860077708409" total="1.20131060296714">
        <stand>2.7271856968673847e-06 9.555386789314745e-06 0.4034586857434635 2.299587914415984e-05 1.1482694643649817e-21 0.41461151502357424 0.58602764536007 0.040345868574346334</stand>
        <channel-parameters>0.08181315400749889 0.424494881995089 0.07513275116026678 0.1036519441687895 1.3147824297932405e-05 0.5920138754962985 0.3458314048724246</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="2.295683395594587" sigma-channel="2.1661669315793883" sigma-noise="0.2990159518136188" total="3.1704655758603906">
        <stand>2.672972471902261e-06 1.3497972156019447e-05 1.7099029290907688 3.2484057760818036e-05 6.889616786189891e-21 0.8795448946526906 1.2423998239987815 0.17099029290907683</stand>
        <channel-parameters>0.08187205790184236 1.7386295186288876 0.1037862382262814 0.053799758855807185 0.05078142404710899 1.2831594583480845 0.0007698576201729212</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="2.4742025484374666" sigma-channel="2.4246369185713292" sigma-noise="0.34422809656423803" total="3.4812405001748674">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 1.209341429951043 2.297367645627984e-05 8.181419933600494e-21 1.2457646416449273 1.758583790032419 0.12093414299510431</stand>
        <channel-parameters>0.08182807441522184 1.2724705846758437 0.0750789972998762 0.1037172292401915 4.6941566430586114e-05 1.776524836439377 1.039496199177756</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="2.9161291164128946" sigma-channel="1.6336530201843855" sigma-noise="0.3302689828720116" total="3.3588255112458474">
        <stand>9.099361126656503e-07 7.1032057926148515e-09 0.0009719517633183479 1.7094489793528253e-08 5.490163376495069e-21 2.637663329845528 1.2435997056293033 9.719517633182823e-05</stand>
        <channel-parameters>0.08182352389011191 0.00094741056771053 5.4204012553224314e-05 0.12360715769096002 0.02227768931873402 1.3409514130082054 0.9209780039981339</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="2.4738805568913707" sigma-channel="2.4245295510310982" sigma-noise="0.3000860077708409" total="3.4768491721166246">
        <stand>2.7271856968673843e-06 9.555386789314747e-06 1.210510109760726 2.299587914415983e-05 1.0657375966137486e-20 1.2440766732358046 1.7585136243876198 0.12105101097607263</stand>
        <channel-parameters>0.08181315400749885 1.2737835369613824 0.07513275116026676 0.10365194416878944 1.3147824297932405e-05 1.7764767142463065 1.0377222558861576</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="2.295613533524705" sigma-channel="2.1659237169780168" sigma-noise="0.2990159518136188" total="3.1702488202834576">
        <stand>2.672972471902261e-06 1.3497972156019447e-05 1.7099503084537213 3.2484057760818036e-05 6.243715212484588e-21 0.8794572461968907 1.2422669150445178 0.17099503084537226</stand>
        <channel-parameters>0.08187205790184236 1.7384278038493606 0.1037862382262814 0.053799758855807185 0.05078142404710899 1.283022189025868 0.0007725588559974676</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="2.473990076624537" sigma-channel="2.4243777554901063" sigma-noise="0.34422809656423803" total="3.480908988039786">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 1.2092743225738551 2.2973676456279848e-05 9.580873343295317e-21 1.2456580534316026 1.7584069726402625 0.12092743225738552</stand>
        <channel-parameters>0.08182807441522184 1.2723051476027196 0.0750789972998762 0.1037172292401915 4.6941566430586114e-05 1.7763462151587417 1.0393994810212535</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="2.9157701061298704" sigma-channel="1.6334362724280334" sigma-noise="0.3302689828720116" total="3.35840839817487">
        <stand>9.099361126656503e-07 7.103205792614608e-09 0.000829867425660356 1.7094489793526886e-08 3.3371581308107287e-21 2.6373475302036287 1.2434277707860013 8.298674256602899e-05</stand>
        <channel-parameters>0.08182352389011191 0.000941289909660414 5.4204012553224314e-05 0.12360715769096002 0.02227768931873402 1.3407660187289792 0.9208634731624697</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="2.4736334830316697" sigma-channel="2.4242428379410876" sigma-noise="0.3000860077708409" total="3.476473436939205">
        <stand>2.7271856968673843e-06 9.555386789314747e-06 1.2104430937055382 2.2995879144159838e-05 8.289070195884712e-21 1.2439556091532633 1.7582982802339147 0.12104430937055381</stand>
        <channel-parameters>0.08181315400749885 1.2736340914733246 0.07513275116026676 0.10365194416878944 1.3147824297932405e-05 1.7762591703676007 1.0376082352517162</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="4.591331870111159" sigma-channel="4.324259436821925" sigma-noise="0.2990159518136188" total="6.31418708606903">
        <stand>2.6729724719022615e-06 1.3497972156019447e-05 3.419829564107087 3.2484057760818036e-05 8.396720458168929e-21 1.7590459650774812 2.4847331935204315 0.34198295641070864</stand>
        <channel-parameters>0.08187205790184239 3.4771581798680113 0.10378623822628134 0.053799758855807185 0.05078142404710898 2.5662502820350612 0.0015410658582581287</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="4.948298849268704" sigma-channel="4.84199650394462" sigma-noise="0.34422809656423803" total="6.931744703056377">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 2.418649283205645 2.297367645627985e-05 9.688523605579533e-21 2.4914759891831917 3.51707917136876 0.24186492832056444</stand>
        <channel-parameters>0.08182807441522183 2.544858450815125 0.07507899729987619 0.10371722924019149 4.6941566430586093e-05 3.552960362238437 2.0789440392772613</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="5.832078726331318" sigma-channel="3.256865094057604" sigma-noise="0.3302689828720116" total="6.688003447372353">
        <stand>9.099361126656495e-07 7.103205792614729e-09 0.0018728126440157506 1.709448979352624e-08 5.382513114210852e-21 5.275168759870105 2.487113443836955 0.00018728126440156192</stand>
        <channel-parameters>0.08182352389011188 0.0018917608063958827 5.420401255322431e-05 0.12360715769095992 0.02227768931873401 2.6818101288767973 1.8418987425784357</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="4.9476375649646815" sigma-channel="4.841770106301791" sigma-noise="0.3000860077708409" total="6.929062479772219">
        <stand>2.7271856968673843e-06 9.555386789314745e-06 2.42098668851732 2.299587914415984e-05 1.2056829375832309e-20 2.4880928144303387 3.516919576698388 0.2420986688517321</stand>
        <channel-parameters>0.08181315400749892 2.547492351178737 0.0751327511602668 0.10365194416878945 1.314782429793241e-05 3.552844656553261 2.0753875014550953</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="4.591261983600277" sigma-channel="4.324015774895263" sigma-noise="0.2990159518136188" total="6.313969398329012">
        <stand>2.6729724719022615e-06 1.3497972156019446e-05 3.4198769109818934 3.248405776081803e-05 6.674316261621457e-21 1.7589583166216818 2.4846002845661683 0.34198769109818933</stand>
        <channel-parameters>0.08187205790184239 3.476956465088484 0.10378623822628134 0.053799758855807185 0.05078142404710898 2.566113012712845 0.0015437670940826836</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="4.948086400172585" sigma-channel="4.841736958266554" sigma-noise="0.34422809656423803" total="6.931411745025785">
        <stand>2.0258643861759595e-07 9.546160994157023e-06 2.418582221844152 2.297367645627985e-05 8.612020982737363e-21 2.491369400969868 3.5169023539766027 0.24185822218441522</stand>
        <channel-parameters>0.08182807441522183 2.544693013742001 0.07507899729987619 0.10371722924019149 4.6941566430586093e-05 3.5527817409577995 2.0788473211207585</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="5.831719716078614" sigma-channel="3.2566476586119806" sigma-noise="0.3302689828720116" total="6.6875844981794605">
        <stand>9.099361126656495e-07 7.1032057926148275e-09 0.0017308257339416567 1.7094489793525953e-08 7.104917310758325e-21 5.274852960228206 2.486941508993653 0.00017308257339415255</stand>
        <channel-parameters>0.08182352389011188 0.0018856401483459948 5.420401255322431e-05 0.12360715769095992 0.02227768931873401 2.6816247345975714 1.8417842117427712</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="4.947390513815905" sigma-channel="4.841482970046352" sigma-noise="0.3000860077708409" total="6.928685435023319">
        <stand>2.7271856968673843e-06 9.555386789314745e-06 2.4209197184152083 2.2995879144159845e-05 8.827321507305798e-21 2.4879717503477976 3.516704232544682 0.2420919718415208</stand>
        <channel-parameters>0.08181315400749892 2.5473429056906784 0.0751327511602668 0.10365194416878945 1.314782429793241e-05 3.5526271126745543 2.0752734808206528</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="0.24316501714129188" sigma-channel="0.22692988808295358" sigma-noise="0.2990159518136188" total="0.44725489276884495">
        <stand>1.7895007858932167e-06 1.1194810396532345e-09 5.934088216538194e-05 2.694129631768926e-09 3.0500907647194828e-21 0.21999421906101946 0.1035942352706025 5.934088216537382e-06</stand>
        <channel-parameters>0.08187205790184235 9.460965869728059e-06 8.60771710952708e-06 0.12983934241242634 0.02109531966938117 0.10699286996835629 0.1266625378813573</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="0.2062339660218194" sigma-channel="0.2523086043958262" sigma-noise="0.34422809656423803" total="0.4740095600908244">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.10091734549531856 2.2998342570098315e-05 3.0142073439580772e-21 0.10366305155657092 0.14662969047410704 0.010091734549531854</stand>
        <channel-parameters>0.08182807441522184 0.10619605803930875 0.07515960725781216 8.420825519006764e-06 0.10295123598928924 0.14812560445690642 0.08658566293026292</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="0.19136349467197086" sigma-channel="0.24023091677579037" sigma-noise="0.3302689828720116" total="0.45100829428661204">
        <stand>4.992987602234471e-07 1.3498592646275532e-05 0.14247678244707881 3.248555102521995e-05 4.7007281197441436e-21 0.07321989996906816 0.1037121122722886 0.014247678244707884</stand>
        <channel-parameters>0.0818235238901119 0.14964801840734565 0.10300671367429486 0.05116926653366713 0.05372561933489093 0.11183092346199573 1.962253197484024e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="0.20629433488118173" sigma-channel="0.25226876192678777" sigma-noise="0.3000860077708409" total="0.4429994276610125">
        <stand>2.372201624488384e-06 9.55081123069234e-06 0.10085829518110138 2.2984867659704225e-05 2.5925771500115603e-21 0.10382438235590086 0.1466415014360833 0.010085829518110136</stand>
        <channel-parameters>0.08181315400749889 0.10613712108844067 0.0750967741438491 3.809488146535981e-05 0.1029660972544954 0.1481394337982658 0.08656911478438489</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="0.2428052009832411" sigma-channel="0.22676176875191142" sigma-noise="0.2990159518136188" total="0.4469740538677965">
        <stand>1.7895007858932167e-06 1.1194810396540106e-09 8.279802802028016e-05 2.6941296317643327e-09 3.0500907647194828e-21 0.21965908279446406 0.10346132631633907 8.279802802028827e-06</stand>
        <channel-parameters>0.08187205790184235 3.3492351851942795e-05 8.60771710952708e-06 0.12983934241242634 0.02109531966938117 0.10685560064613973 0.12647718358300966</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="0.20599842530007983" sigma-channel="0.25212198543815656" sigma-noise="0.34422809656423803" total="0.4738077977741913">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.10085036679196895 2.2998342570098315e-05 7.607285201418004e-21 0.10351039618687051 0.14645287308194987 0.010085036679196894</stand>
        <channel-parameters>0.08182807441522184 0.10609627345579985 0.07515960725781216 8.420825519006764e-06 0.10295123598928924 0.14794698317627022 0.08646970036276462</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="0.19126106778870125" sigma-channel="0.24002235267680597" sigma-noise="0.3302689828720116" total="0.4508537755009891">
        <stand>4.992987602234471e-07 1.3498592646275533e-05 0.1425240881544845 3.248555102521995e-05 4.7007281197441436e-21 0.07310252807233039 0.1035401774289867 0.014252408815448451</stand>
        <channel-parameters>0.0818235238901119 0.14945165479186218 0.10300671367429486 0.05116926653366713 0.05372561933489093 0.11164552918276956 1.853907995093297e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="0.2060507486625796" sigma-channel="0.2520646203384476" sigma-noise="0.3000860077708409" total="0.44276980013390305">
        <stand>2.372201624488384e-06 9.55081123069234e-06 0.10079119967592383 2.2984867659704236e-05 6.593578564908293e-21 0.10371034794726751 0.14642615728237807 0.01007911996759238</stand>
        <channel-parameters>0.08181315400749889 0.10604602955531123 0.0750967741438491 3.809488146535981e-05 0.1029660972544954 0.1479218899195599 0.08645802816416867</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="0.9721203039554359" sigma-channel="0.6807366700162596" sigma-noise="0.2990159518136188" total="1.2238589946175333">
        <stand>1.7895007858932167e-06 1.1194810396533245e-09 2.415347204356858e-05 2.6941296317650147e-09 3.0142073439580772e-21 0.8794741718442448 0.4141775776510149 2.4153472043536143e-06</stand>
        <channel-parameters>0.08187205790184238 2.658611310356661e-05 8.60771710952708e-06 0.1298393424124264 0.02109531966938117 0.4277655758901004 0.5063721200779079</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="0.8245825386818019" sigma-channel="0.8208731470411195" sigma-noise="0.34422809656423803" total="1.2133680682696224">
        <stand>2.499559656238417e-06 9.556410406960386e-06 0.40356891312925686 2.2998342570098315e-05 7.46375151837238e-21 0.4144232231717332 0.5862535358081924 0.04035689131292568</stand>
        <channel-parameters>0.08182807441522184 0.42463455528197164 0.07515960725781215 8.420825519006766e-06 0.10295123598928924 0.5922344859066714 0.34616870786980425</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="0.7653002406440886" sigma-channel="0.7619841973107705" sigma-noise="0.3302689828720116" total="1.1293281083584843">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 0.5699780889123239 3.248555102521995e-05 1.5788705135018498e-21 0.292703542031166 0.41459054682420166 0.056997808891232384</stand>
        <channel-parameters>0.0818235238901119 0.5982975282061574 0.10300671367429486 0.05116926653366711 0.05372561933489093 0.44704560242914376 7.686494986349056e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="0.8248119436849103" sigma-channel="0.8207255449778175" sigma-noise="0.3000860077708409" total="1.2016475251438152">
        <stand>2.3722016244883834e-06 9.55081123069234e-06 0.40333253666825625 2.2984867659704236e-05 1.1841528851263873e-21 0.4151264778106533 0.5862429895137754 0.04033325366682562</stand>
        <channel-parameters>0.08181315400749889 0.42441184705406854 0.07509677414384909 3.809488146535981e-05 0.1029660972544954 0.5922314193750045 0.3461098292072152</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="0.9717604877822712" sigma-channel="0.6805125396004396" sigma-noise="0.2990159518136188" total="1.2234485283849426">
        <stand>1.7895007858932167e-06 1.1194810396533245e-09 0.00011798205546316154 2.694129631766546e-09 1.5788705135018498e-21 0.8791390355776892 0.41404466869675144 1.1798205546319392e-05</stand>
        <channel-parameters>0.08187205790184238 6.953943082529265e-05 8.60771710952708e-06 0.1298393424124264 0.02109531966938117 0.42762830656788364 0.5061867657795602</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="0.8243469987440627" sigma-channel="0.820643758454072" sigma-noise="0.34422809656423803" total="1.213052816283037">
        <stand>2.499559656238417e-06 9.556410406960384e-06 0.40350193601989326 2.299834257009831e-05 2.870673660912454e-21 0.4142705678020327 0.5860767184160351 0.040350193601989326</stand>
        <channel-parameters>0.08182807441522184 0.4245347706984626 0.07515960725781215 8.420825519006766e-06 0.10295123598928924 0.5920558646260352 0.34605274530230595</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="0.7651978129007351" sigma-channel="0.7617212499265255" sigma-noise="0.3302689828720116" total="1.1290812887055608">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 0.5700253934939293 3.248555102521995e-05 2.7271399778668317e-21 0.2925861701344283 0.41441861198089963 0.057002539349392936</stand>
        <channel-parameters>0.0818235238901119 0.5981011645906739 0.10300671367429486 0.05116926653366711 0.05372561933489093 0.44686020814991745 7.578149783960007e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="0.8245683582502235" sigma-channel="0.820474617833057" sigma-noise="0.3000860077708409" total="1.2013089477713927">
        <stand>2.3722016244883834e-06 9.55081123069234e-06 0.4032654427598445 2.298486765970423e-05 1.1841528851263873e-21 0.41501244340202004 0.5860276453600701 0.04032654427598445</stand>
        <channel-parameters>0.08181315400749889 0.424320755520939 0.07509677414384909 3.809488146535981e-05 0.1029660972544954 0.5920138754962986 0.345998742586999</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="2.916001088515589" sigma-channel="1.994406155397484" sigma-noise="0.2990159518136188" total="3.5454377445317635">
        <stand>1.7895007858932161e-06 1.1194810396546019e-09 6.968954479440283e-05 2.694129631761618e-09 1.0549725703853269e-20 2.6380873792661794 1.2423998239987812 6.968954479438914e-06</stand>
        <channel-parameters>0.08187205790184236 0.00012271165703238733 8.60771710952708e-06 0.12983934241242642 0.02109531966938116 1.2831594583480843 1.5189310059353758</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="2.4735120702689835" sigma-channel="2.4248329233871067" sigma-noise="0.34422809656423803" total="3.4808863311766807">
        <stand>2.499559656238416e-06 9.55641040696039e-06 1.210639755477091 2.2998342570098325e-05 9.150272294158448e-21 1.243117014145499 1.7585837900324197 0.12106397554770904</stand>
        <channel-parameters>0.08182807441522184 1.2738038812624053 0.07515960725781215 8.420825519006766e-06 0.10295123598928921 1.7765248364393778 1.0383901610419142</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="2.2957982803544064" sigma-channel="2.245416549003965" sigma-noise="0.3302689828720116" total="3.2282600303672004">
        <stand>4.992987602234472e-07 1.3498592646275537e-05 1.7099815761222097 3.248555102521996e-05 7.750818884463627e-21 0.8779932541967602 1.2435997056293029 0.17099815761222092</stand>
        <channel-parameters>0.08182352389011191 1.7946962210029884 0.10300671367429486 0.0511692665336671 0.05372561933489091 1.340951413008205 0.00022951139756657415</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="2.474192239389244" sigma-channel="2.4243759383291095" sigma-noise="0.3000860077708409" total="3.4769638393090823">
        <stand>2.3722016244883834e-06 9.550811230692339e-06 1.209930509283181 2.2984867659704236e-05 8.181419933600494e-21 1.245265399023327 1.758513624387621 0.12099305092831801</stand>
        <channel-parameters>0.08181315400749885 1.2731444496290758 0.07509677414384908 3.809488146535981e-05 0.10296609725449538 1.776476714246307 1.0382184010014295</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="2.9156412723401313" sigma-channel="1.9941766773867389" sigma-noise="0.2990159518136188" total="3.545012720575964">
        <stand>1.7895007858932161e-06 1.1194810396545775e-09 0.00021179620546437594 2.6941296317608284e-09 7.212567573042541e-21 2.637752242999624 1.2422669150445174 2.1179620546436232e-05</stand>
        <channel-parameters>0.08187205790184236 0.00016566497475400987 8.60771710952708e-06 0.12983934241242642 0.02109531966938116 1.2830221890258675 1.518745651637028</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="2.4732765370554146" sigma-channel="2.4245999815663137" sigma-noise="0.34422809656423803" total="3.480556691367694">
        <stand>2.499559656238416e-06 9.556410406960387e-06 1.2105727919703595 2.2998342570098315e-05 1.1195627277558573e-20 1.2429643587757986 1.7584069726402631 0.12105727919703595</stand>
        <channel-parameters>0.08182807441522184 1.273704096678897 0.07515960725781215 8.420825519006766e-06 0.10295123598928921 1.7763462151587421 1.0382741984744162</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="2.295695845382667" sigma-channel="2.245148884919605" sigma-noise="0.3302689828720116" total="3.2280010116185367">
        <stand>4.992987602234472e-07 1.3498592646275533e-05 1.71002887109655 3.248555102521996e-05 8.504370720453146e-21 0.8778758823000223 1.2434277707860009 0.171002887109655</stand>
        <channel-parameters>0.08182352389011191 1.7944998573875055 0.10300671367429486 0.0511692665336671 0.05372561933489091 1.3407660187289787 0.0002284279455426218</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="2.4739486606846195" sigma-channel="2.4241211243122014" sigma-noise="0.3000860077708409" total="3.4766128362387025">
        <stand>2.3722016244883834e-06 9.550811230692339e-06 1.209863429001122 2.2984867659704236e-05 8.504370720453146e-21 1.2451513646146934 1.7582982802339153 0.12098634290011213</stand>
        <channel-parameters>0.08181315400749885 1.2730533580959464 0.07509677414384908 3.809488146535981e-05 0.10296609725449538 1.7762591703676016 1.0381073143812132</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="5.8318222675998586" sigma-channel="3.979659459494571" sigma-noise="0.2990159518136188" total="7.066629388460752">
        <stand>1.7895007858932174e-06 1.1194810396544927e-09 0.00021048114136921404 2.694129631760326e-09 4.306010491368681e-21 5.2760071903990795 2.4847331935204306 2.1048114136918672e-05</stand>
        <channel-parameters>0.08187205790184239 0.00026689997292552716 8.607717109527078e-06 0.12983934241242634 0.021095319669381177 2.5662502820350603 3.037769334721578</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="4.946906362117381" sigma-channel="4.842447508852351" sigma-noise="0.34422809656423803" total="6.931065820926245">
        <stand>2.499559656238417e-06 9.556410406960386e-06 2.421246006242294 2.2998342570098315e-05 9.257922556442665e-21 2.486157700606148 3.5170791713687612 0.24212460062422944</stand>
        <channel-parameters>0.08182807441522183 2.547557870233058 0.07515960725781215 8.42082551900677e-06 0.10295123598928926 3.552960362238439 2.07672234080008</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="4.591545352150103" sigma-channel="4.4830736411503835" sigma-noise="0.3302689828720116" total="6.425676275216165">
        <stand>4.99298760223447e-07 1.3498592646275537e-05 3.4199868159467304 3.248555102521995e-05 7.104917310758325e-21 1.755927822445152 2.4871134438369547 0.3419986815946729</stand>
        <channel-parameters>0.08182352389011188 3.589294260198236 0.10300671367429486 0.051169266533667115 0.053725619334890916 2.681810128876796 0.00045848106912116084</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="4.948262677529381" sigma-channel="4.841523978722004" sigma-noise="0.3000860077708409" total="6.929336878405481">
        <stand>2.3722016244883843e-06 9.55081123069234e-06 2.4198274554267734 2.2984867659704225e-05 9.903824130147969e-21 2.490473780842337 3.5169195766983887 0.24198274554267732</stand>
        <channel-parameters>0.08181315400749892 2.5462433534915876 0.0750967741438491 3.809488146535981e-05 0.10296609725449545 3.552844656553262 2.0763812586927504</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="5.8314624514195685" sigma-channel="3.9794294602915503" sigma-noise="0.2990159518136188" total="7.066202918908544">
        <stand>1.7895007858932174e-06 1.1194810396542501e-09 0.0003524903591483437 2.6941296317613305e-09 8.827321507305798e-21 5.275672054132524 2.4846002845661666 3.5249035914831636e-05</stand>
        <channel-parameters>0.08187205790184239 0.000309853290647318 8.607717109527078e-06 0.12983934241242634 0.021095319669381177 2.5661130127128433 3.03758398042323</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="4.946670851602691" sigma-channel="4.842214225385833" sigma-noise="0.34422809656423803" total="6.930734744678146">
        <stand>2.499559656238417e-06 9.556410406960387e-06 2.421179088652606 2.2998342570098325e-05 8.827321507305798e-21 2.4860050452364466 3.5169023539766036 0.24211790886526055</stand>
        <channel-parameters>0.08182807441522183 2.5474580856495477 0.07515960725781215 8.42082551900677e-06 0.10295123598928926 3.5527817409578004 2.076606378232581</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="4.591442892780781" sigma-channel="4.4828055217471885" sigma-noise="0.3302689828720116" total="6.425416000892201">
        <stand>4.99298760223447e-07 1.3498592646275533e-05 3.420034078490789 3.248555102521995e-05 6.889616786189891e-21 1.7558104505484136 2.4869415089936524 0.3420034078490789</stand>
        <channel-parameters>0.08182352389011188 3.5890978965827514 0.10300671367429486 0.051169266533667115 0.053725619334890916 2.6816247345975706 0.0004573976170972071</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="4.948019121543683" sigma-channel="4.841268790979813" sigma-noise="0.3000860077708409" total="6.9289846547482625">
        <stand>2.3722016244883843e-06 9.550811230692339e-06 2.419760421141831 2.298486765970423e-05 9.042622031874231e-21 2.490359746433704 3.516704232544684 0.24197604211418308</stand>
        <channel-parameters>0.08181315400749892 2.5461522619584573 0.0750967741438491 3.809488146535981e-05 0.10296609725449545 3.552627112674555 2.076270172072534</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="4.0948070044482447e-07" sigma-stand="4.5689779490867093e-10" bound="7.389177919445211e-10" sigma-canonical="5.812949577021718e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="1.524465161481726e-06" sigma-stand="1.0052339372745375e-05" bound="5.981843113153165e-05" sigma-canonical="1.0722902344235434e-05"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="1.4245393698410589e-06" sigma-stand="8.768136170183485e-06" bound="5.981842069226205e-05"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="1.5765217252536133e-06" sigma-stand="1.0500509828541627e-05" bound="3.594316292805097e-08"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.475564836222904e-08" sigma-stand="6.519508429653043e-11" bound="4.410123932449381e-11" sigma-canonical="1.0257557842010234e-07"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.712948832533697e-08" sigma-stand="1.791282078288566e-11" bound="7.359410130421036e-11" sigma-canonical="1.0257556088392535e-07"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.345442524216164e-08" sigma-stand="4.3422188047838853e-11" bound="6.528870677726505e-11" sigma-canonical="1.025755623546407e-07"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="2.2300990447528323e-06" sigma-stand="1.485510919527908e-05" bound="5.084632362390467e-08" sigma-canonical="1.0361037793446805e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="1.4246160289151668e-06" sigma-stand="8.76749337545229e-06" bound="5.9818420695453546e-05" sigma-canonical="3.7411248787516154e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="4.0903676517154845e-07" sigma-stand="1.8385424700851266e-10" bound="8.898117245007859e-10" sigma-canonical="6.063328267760164e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="1.57340250149979e-06" sigma-stand="1.0403298826588657e-05" bound="8.900087879193722e-05" sigma-canonical="1.0094364072428472e-05"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="1.4860332689644688e-06" sigma-stand="8.459853389656365e-06" bound="9.554192502567925e-08"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="1.458357269519975e-06" sigma-stand="1.4620237330336836e-05" bound="6.668451397983859e-08"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.623632241859977e-08" sigma-stand="5.14562175016242e-11" bound="1.21272119706942e-10" sigma-canonical="1.0699376135241125e-07"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.468566776092792e-08" sigma-stand="1.752009967118578e-11" bound="7.467089086557376e-11" sigma-canonical="1.0699375545554767e-07"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.424243081478783e-08" sigma-stand="1.5272291440900628e-11" bound="6.253259246383777e-11" sigma-canonical="1.0699375535316911e-07"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.4583572695199753e-06" sigma-stand="1.4620237330336838e-05" bound="6.66845139798386e-08" sigma-canonical="7.33356049498244e-06"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.4860331845756063e-06" sigma-stand="8.459853095027967e-06" bound="9.554191832119741e-08" sigma-canonical="7.333557822120602e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="4.0918904346032847e-07" sigma-stand="4.640692595462205e-10" bound="4.352106179219377e-10" sigma-canonical="5.990303688712703e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="1.4220490247632212e-06" sigma-stand="1.0397908576294772e-05" bound="5.936331309039759e-05" sigma-canonical="1.0727305760644489e-05"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="1.521807317650008e-06" sigma-stand="5.165261027493973e-06" bound="5.93632952715512e-05"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="1.5736146575443002e-06" sigma-stand="1.098201399532447e-05" bound="2.331960106215369e-08"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.426631560611762e-08" sigma-stand="7.174436922511847e-11" bound="5.851888444390254e-11" sigma-canonical="1.0570517692443856e-07"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.389854450929859e-08" sigma-stand="3.1519033131851874e-11" bound="5.850692362114122e-11" sigma-canonical="1.0570516134433793e-07"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.704366032028735e-08" sigma-stand="6.469785055082494e-12" bound="6.363717557933024e-11" sigma-canonical="1.0570515991092082e-07"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="2.2246147763910667e-06" sigma-stand="1.5524397272897175e-05" bound="3.296612356395336e-08" sigma-canonical="1.0363122962506402e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="1.5217711398833885e-06" sigma-stand="5.1660142621524765e-06" bound="5.9363295269778104e-05" sigma-canonical="3.7489453262110125e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="4.089337776208029e-07" sigma-stand="1.6504287445643418e-10" bound="1.3063728895859648e-09" sigma-canonical="5.812174394091183e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.572268271709436e-06" sigma-stand="1.040423279180771e-05" bound="8.878476820040315e-05" sigma-canonical="1.0087653807666893e-05"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="1.4854063887794894e-06" sigma-stand="8.451165471827715e-06" bound="4.25454572983761e-08"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="1.4575044313440223e-06" sigma-stand="1.4620511546906467e-05" bound="8.789204556918926e-08"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.621974455462426e-08" sigma-stand="5.547076083651732e-11" bound="6.331804654002992e-11" sigma-canonical="1.0256188966346223e-07"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.466945720218389e-08" sigma-stand="2.6388372012933766e-11" bound="1.0347073298967922e-10" sigma-canonical="1.0256188332181802e-07"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.422615260715726e-08" sigma-stand="1.4291832130119684e-11" bound="9.383444747421723e-11" sigma-canonical="1.0256188333888601e-07"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.4575044313440223e-06" sigma-stand="1.4620511546906467e-05" bound="8.789204556918926e-08" sigma-canonical="7.324320660405673e-06"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="1.4854061950953176e-06" sigma-stand="8.451164259886972e-06" bound="4.2545452086602925e-08" sigma-canonical="7.324320949589438e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9549853411942726e-05" current="1e-10" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333319382653943" current="1e-05" limiting-channel="G3" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.39383705761495075" current="4.84813681109536e-06" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.004825549114756678" current="1.454441043328608e-05" limiting-channel="G1" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088761707177146" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333170882261006" current="1e-06" limiting-channel="G3" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
