<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="aefbb554f04c50465328fba883b5fd9b087b1c789999591399341c2c7a4a545a">
    <service-file path="service.xml" sha256="1fb0e4a2eb5af3f7b36fc70d01c4f4a04c2d241f62513b3e4fad24f6683922cb"/>
    <raw-files>
      <file-hash path="bdus_d_run.txt" sha256="cd93997429c84f38c26de31a27379297f1c7b126b7c67dbb42ee599fb215f997"/>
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
    <position-quality position="S02" source="bdus_d_run.txt line 206" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S03" source="bdus_d_run.txt line 411" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S04" source="bdus_d_run.txt line 616" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S05" source="bdus_d_run.txt line 821" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S06" source="bdus_d_run.txt line 1026" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S07" source="bdus_d_run.txt line 1231" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S08" source="bdus_d_run.txt line 1436" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S09" source="bdus_d_run.txt line 1641" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S10" source="bdus_d_run.txt line 1846" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S11" source="bdus_d_run.txt line 2051" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S12" source="bdus_d_run.txt line 2256" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S13" source="bdus_d_run.txt line 2461" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S14" source="bdus_d_run.txt line 2666" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S15" source="bdus_d_run.txt line 2871" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S16" source="bdus_d_run.txt line 3076" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S17" source="bdus_d_run.txt line 3281" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S18" source="bdus_d_run.txt line 3486" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S19" source="bdus_d_run.txt line 3691" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S20" source="bdus_d_run.txt line 3896" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S21" source="bdus_d_run.txt line 4101" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S22" source="bdus_d_run.txt line 4306" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S23" source="bdus_d_run.txt line 4511" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="S24" source="bdus_d_run.txt line 4716" frames="200" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="200"/>
    <position-quality position="D001" source="bdus_d_run.txt line 4921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D002" source="bdus_d_run.txt line 6366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D003" source="bdus_d_run.txt line 7811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D004" source="bdus_d_run.txt line 8176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D005" source="bdus_d_run.txt line 8541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D006" source="bdus_d_run.txt line 8666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D007" source="bdus_d_run.txt line 8791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D008" source="bdus_d_run.txt line 8856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D009" source="bdus_d_run.txt line 8921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D010" source="bdus_d_run.txt line 10366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D011" source="bdus_d_run.txt line 11811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D012" source="bdus_d_run.txt line 12176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D013" source="bdus_d_run.txt line 12541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D014" source="bdus_d_run.txt line 12666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D015" source="bdus_d_run.txt line 12791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D016" source="bdus_d_run.txt line 12856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D017" source="bdus_d_run.txt line 12921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D018" source="bdus_d_run.txt line 14366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D019" source="bdus_d_run.txt line 15811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D020" source="bdus_d_run.txt line 16176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D021" source="bdus_d_run.txt line 16541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D022" source="bdus_d_run.txt line 16666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D023" source="bdus_d_run.txt line 16791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D024" source="bdus_d_run.txt line 16856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D025" source="bdus_d_run.txt line 16921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D026" source="bdus_d_run.txt line 18366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D027" source="bdus_d_run.txt line 19811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D028" source="bdus_d_run.txt line 20176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D029" source="bdus_d_run.txt line 20541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D030" source="bdus_d_run.txt line 20666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D031" source="bdus_d_run.txt line 20791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D032" source="bdus_d_run.txt line 20856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D033" source="bdus_d_run.txt line 20921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D034" source="bdus_d_run.txt line 22366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D035" source="bdus_d_run.txt line 23811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D036" source="bdus_d_run.txt line 24176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D037" source="bdus_d_run.txt line 24541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D038" source="bdus_d_run.txt line 24666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D039" source="bdus_d_run.txt line 24791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D040" source="bdus_d_run.txt line 24856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D041" source="bdus_d_run.txt line 24921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D042" source="bdus_d_run.txt line 26366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D043" source="bdus_d_run.txt line 27811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D044" source="bdus_d_run.txt line 28176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D045" source="bdus_d_run.txt line 28541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D046" source="bdus_d_run.txt line 28666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D047" source="bdus_d_run.txt line 28791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D048" source="bdus_d_run.txt line 28856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D049" source="bdus_d_run.txt line 28921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D050" source="bdus_d_run.txt line 30366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D051" source="bdus_d_run.txt line 31811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D052" source="bdus_d_run.txt line 32176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D053" source="bdus_d_run.txt line 32541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D054" source="bdus_d_run.txt line 32666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D055" source="bdus_d_run.txt line 32791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D056" source="bdus_d_run.txt line 32856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D057" source="bdus_d_run.txt line 32921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D058" source="bdus_d_run.txt line 34366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D059" source="bdus_d_run.txt line 35811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D060" source="bdus_d_run.txt line 36176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D061" source="bdus_d_run.txt line 36541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D062" source="bdus_d_run.txt line 36666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D063" source="bdus_d_run.txt line 36791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D064" source="bdus_d_run.txt line 36856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D065" source="bdus_d_run.txt line 36921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D066" source="bdus_d_run.txt line 38366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D067" source="bdus_d_run.txt line 39811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D068" source="bdus_d_run.txt line 40176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D069" source="bdus_d_run.txt line 40541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D070" source="bdus_d_run.txt line 40666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D071" source="bdus_d_run.txt line 40791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D072" source="bdus_d_run.txt line 40856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D073" source="bdus_d_run.txt line 40921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D074" source="bdus_d_run.txt line 42366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D075" source="bdus_d_run.txt line 43811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D076" source="bdus_d_run.txt line 44176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D077" source="bdus_d_run.txt line 44541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D078" source="bdus_d_run.txt line 44666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D079" source="bdus_d_run.txt line 44791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D080" source="bdus_d_run.txt line 44856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D081" source="bdus_d_run.txt line 44921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D082" source="bdus_d_run.txt line 46366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D083" source="bdus_d_run.txt line 47811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D084" source="bdus_d_run.txt line 48176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D085" source="bdus_d_run.txt line 48541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D086" source="bdus_d_run.txt line 48666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D087" source="bdus_d_run.txt line 48791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D088" source="bdus_d_run.txt line 48856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D089" source="bdus_d_run.txt line 48921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D090" source="bdus_d_run.txt line 50366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D091" source="bdus_d_run.txt line 51811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D092" source="bdus_d_run.txt line 52176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D093" source="bdus_d_run.txt line 52541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D094" source="bdus_d_run.txt line 52666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D095" source="bdus_d_run.txt line 52791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D096" source="bdus_d_run.txt line 52856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D097" source="bdus_d_run.txt line 52921" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D098" source="bdus_d_run.txt line 54366" frames="1440" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="1440"/>
    <position-quality position="D099" source="bdus_d_run.txt line 55811" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D100" source="bdus_d_run.txt line 56176" frames="360" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="360"/>
    <position-quality position="D101" source="bdus_d_run.txt line 56541" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D102" source="bdus_d_run.txt line 56666" frames="120" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="120"/>
    <position-quality position="D103" source="bdus_d_run.txt line 56791" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
    <position-quality position="D104" source="bdus_d_run.txt line 56856" frames="60" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="60"/>
  </quality>
  <fits>
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.519473460010873" noise-sigma="4.512970850590119" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257">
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
      <coefficients>-1.146385260843914 -0.030704326142395533 0.08041452858575068 -0.11733295740259392 141421.5810385865 -141337.91099808953 59.90748274182909 7.2184267414273355 -14.308627088539657 -0.22976305918341078 7.101323886865786 0.07057841742061699 0.06684577399455331 12.650439811613792 -38.2543657132103 0.5509157750274667 38.8607627773635 -1.0298797462088967 -0.1988673707251551 -13.003149538774197 0.14100514076054696 0.5021418319992825 0.020874245463512225</coefficients>
      <covariance>
        <row>0.0005162049491073247 3.586536131599101e-05 1.0228890951480882e-05 1.5753375277408934e-05 -2.4707154365366918e-08 -5.065793619849841e-09 -5.002492466070709e-09 -0.00013977133565925843 7.745568075419311e-05 0.00015729979338867788 -0.00013467526888690429 -1.1246017900531132e-05 -0.00015379502341325191 1.1649803642107376e-08 -5.416093493453935e-09 3.5620848478174116e-09 1.813161459992893e-08 -1.4251534174780616e-08 3.5185458903598522e-09 2.8279489161480024e-09 -1.0370192063351455e-09 1.6692668047597385e-08 3.65629251528323e-09</row>
        <row>3.586536131599101e-05 1.4074199681509742e-05 9.552984037973802e-09 -9.735679135881787e-07 1.014808513442629e-07 -7.116605923259813e-09 -2.0436125619620376e-08 2.0481297900294206e-06 1.570780907586168e-05 3.307635860809304e-05 1.5690295084902974e-06 -2.9916944941960863e-05 -6.9577047352207955e-06 -2.3189788000925215e-08 1.0664672834129352e-10 3.6690435444183782e-09 -2.5153974403052392e-08 1.109450316195919e-09 -2.648171747348122e-08 1.7785168943820197e-09 4.718165386876619e-09 4.193189414953546e-09 4.954254630911121e-09</row>
        <row>1.0228890951480882e-05 9.5529840379738e-09 1.1597676814124137e-05 -7.83035400727651e-09 -7.257273243621285e-09 1.0176005025134647e-07 -3.3090616661432286e-09 -2.3397025532928367e-06 5.408440071111215e-05 -1.2087956663820063e-05 -5.288559246386927e-07 2.7068434054558384e-05 1.2699023464389616e-06 1.8136423324653448e-09 -2.9394428316423705e-08 -1.918188837065263e-11 1.668569601131702e-09 -1.2602535866078811e-09 3.607983682725984e-09 -2.363792231155914e-08 9.768236747115593e-10 -2.7199959282711664e-08 8.250951266412857e-10</row>
        <row>1.5753375277408934e-05 -9.735679135881778e-07 -7.830354007276504e-09 1.3424868808070477e-05 -2.088249848604931e-08 -3.360128440383932e-09 1.170700153506806e-07 -6.119064313637159e-06 -8.553496773065307e-06 5.898823642372162e-05 -2.62815951735604e-06 3.219155024192117e-05 -1.2916368845216868e-06 5.0657164858800355e-09 1.7482434031070817e-09 -3.536014349445379e-08 5.303093915370777e-09 -1.9982255056766645e-09 7.060824890844727e-09 8.378467918335852e-10 -2.8890925981371416e-08 -1.1556973718837174e-09 -2.718171019773991e-08</row>
        <row>-2.4707154365366918e-08 1.0148085134426285e-07 -7.257273243621284e-09 -2.0882498486049308e-08 0.019133200698333196 -0.001271603710400388 -0.0039330997990485415 1.8544450888040212e-07 1.5102366461319464e-07 3.1361592244197364e-07 1.714219819766974e-07 -4.5332607502855597e-07 6.244908091420945e-08 -0.004777669587711017 0.00031752671080819073 0.0009821176902269637 -0.004777669607780375 -1.0498940779991194e-10 -0.004777669806562888 0.00031752671391447636 0.000982117420795558 0.0003175268461933591 0.0009821175012890307</row>
        <row>-5.065793619849841e-09 -7.116605923259809e-09 1.0176005025134645e-07 -3.360128440383931e-09 -0.0012716037104003879 0.01842346846600192 -0.0005027270631657592 6.811989934241323e-09 7.924107061403914e-07 -2.3537385588738446e-07 3.254257071754201e-08 4.1389208997405614e-07 6.623801928761248e-08 0.00031752671672464095 -0.004600445481740162 0.0001255336489167237 0.0003175266978780856 8.814623651084727e-11 0.00031752688050280483 -0.004600445389105406 0.0001255338973905364 -0.004600445540033895 0.00012553382268515548</row>
        <row>-5.002492466070709e-09 -2.0436125619620372e-08 -3.3090616661432286e-09 1.1707001535068058e-07 -0.003933099799048541 -0.0005027270631657594 0.021439830690867145 -3.055573993770698e-08 -1.7316579650004985e-07 8.232784066663348e-07 2.071269618729986e-08 5.064941282322155e-07 5.238011736741811e-08 0.0009821175039951998 0.00012553382685551566 -0.005353648552083568 0.0009821174931177261 7.640317100405155e-11 0.0009821176644398315 0.00012553382278428988 -0.005353648254248902 0.00012553371316856085 -0.005353648278749133</row>
        <row>-0.00013977133565925843 2.048129790029417e-06 -2.3397025532928355e-06 -6.119064313637164e-06 1.8544450888040212e-07 6.811989934241331e-09 -3.0555739937706863e-08 0.0031532006224168504 -0.0007320577435708655 -0.0020299485145283485 -0.0007028628752972899 0.0013311495106519268 -0.0002201036276776173 -4.599359742081293e-08 7.585850930995134e-08 -4.431292176897068e-07 -3.006424855655092e-07 2.1109776386506063e-07 3.1385770504402614e-07 -2.058503470860319e-09 3.3651429370960857e-07 -3.691687676113392e-07 6.694939338944658e-09</row>
        <row>7.745568075419311e-05 1.570780907586168e-05 5.408440071111217e-05 -8.553496773065307e-06 1.510236646131946e-07 7.924107061403915e-07 -1.7316579650004996e-07 -0.0007320577435708652 0.010627362799354301 0.0032031025709698293 -7.681944168454439e-05 -0.0025103942524245053 -0.000529561221933513 -3.5311292505181704e-08 -1.320735107754586e-06 4.508610122402069e-07 4.737157120933321e-08 -3.772606848765521e-07 -6.542922652773966e-07 -1.896052984114655e-07 -8.003232394680005e-08 2.6068588618636773e-07 4.19335018436963e-08</row>
        <row>0.00015729979338867788 3.307635860809305e-05 -1.208795666382006e-05 5.898823642372163e-05 3.1361592244197364e-07 -2.353738558873845e-07 8.232784066663343e-07 -0.0020299485145283485 0.0032031025709698298 0.01743489330058817 0.000313275156057726 -0.0038702502814010314 -0.0017888484097888036 -7.325756591656606e-08 -2.839970296379294e-07 -7.343677846929157e-07 1.0253150859555279e-07 -6.823018067748482e-07 -9.916171874947201e-07 5.6927138113584996e-08 -7.446969436932694e-07 1.1671201321336374e-06 -1.965638249672237e-07</row>
        <row>-0.00013467526888690429 1.569029508490298e-06 -5.28855924638693e-07 -2.628159517356039e-06 1.7142198197669743e-07 3.2542570717541996e-08 2.071269618729985e-08 -0.0007028628752972899 -7.681944168454434e-05 0.0003132751560577261 0.0028972361407113307 -0.0007751793576607299 -0.00038657708338874777 -4.256529857732112e-08 -3.0551993104044504e-11 2.5991091254152914e-08 -2.701948463097349e-07 1.5516079992694752e-07 1.441141819053396e-08 -8.206876052456064e-09 -1.320870243727359e-07 -6.04804496086961e-08 -5.57366571248608e-09</row>
        <row>-1.1246017900531132e-05 -2.9916944941960856e-05 2.7068434054558388e-05 3.219155024192117e-05 -4.533260750285558e-07 4.138920899740563e-07 5.06494128232216e-07 0.0013311495106519268 -0.0025103942524245058 -0.0038702502814010314 -0.0007751793576607297 0.015359408783198678 -0.00025121474434946757 1.0862675157975683e-07 1.6798022558367026e-07 -1.6559233285579516e-06 4.994693533983709e-08 -1.9020893583984326e-07 1.940478669124612e-06 -9.921512122681917e-08 1.0533505323987629e-07 -1.8511536401765542e-06 -1.2155556011491553e-07</row>
        <row>-0.00015379502341325191 -6.957704735220793e-06 1.2699023464389614e-06 -1.2916368845216853e-06 6.244908091420945e-08 6.623801928761245e-08 5.23801173674181e-08 -0.00022010362767761713 -0.0005295612219335129 -0.0017888484097888027 -0.0003865770833887476 -0.00025121474434946746 0.0032162806440543053 -1.665704118593924e-08 4.0018200905861866e-08 2.7898056209296535e-08 5.468715492505286e-08 2.689233305182356e-07 -1.7956306212750505e-07 -1.6345968908759215e-08 -5.7439926932671876e-08 -2.398542756041354e-07 -1.3276979102651649e-08</row>
        <row>1.1649803642107376e-08 -2.3189788000925215e-08 1.8136423324653442e-09 5.0657164858800355e-09 -0.004777669587711018 0.00031752671672464095 0.0009821175039952 -4.599359742081296e-08 -3.531129250518171e-08 -7.325756591656595e-08 -4.256529857732112e-08 1.0862675157975676e-07 -1.665704118593924e-08 0.002170686566605005 -7.928822492158265e-05 -0.002200590423386488 0.0002153362777800289 0.0009776749972957232 0.002170686365803839 -7.928823700885253e-05 0.0007324346918597832 -0.0010569632657685046 -0.0002452403565021971</row>
        <row>-5.416093493453935e-09 1.066467283412905e-10 -2.9394428316423702e-08 1.7482434031070788e-09 0.0003175267108081905 -0.004600445481740163 0.00012553382685551507 7.585850930995139e-08 -1.3207351077545858e-06 -2.8399702963792976e-07 -3.05519931040527e-11 1.6798022558367026e-07 4.001820090586182e-08 -7.928822492158264e-05 0.009947834056879093 0.008767728660909146 -7.928835036105904e-05 -0.008799075601398657 -0.008878363561337217 0.00017108237845265357 -3.134598548022829e-05 0.0021264320178936984 -3.134650575862807e-05</row>
        <row>3.5620848478174116e-09 3.6690435444184262e-09 -1.9181888370679106e-11 -3.536014349445389e-08 0.0009821176902269798 0.00012553364891671557 -0.005353648552083598 -4.4312921768970594e-07 4.5086101224020766e-07 -7.343677846929188e-07 2.5991091254152693e-08 -1.6559233285579478e-06 2.7898056209295966e-08 -0.002200590423386488 0.008767728660909142 0.20664858729835572 0.017352909562389794 -0.1280754247562983 -0.170360690150599 -0.0010090214940025489 -0.08714275057612582 0.10702406570647498 -0.0006185134361506466</row>
        <row>1.813161459992893e-08 -2.5153974403052392e-08 1.6685696011316985e-09 5.3030939153707766e-09 -0.004777669607780374 0.00031752669787808496 0.0009821174931177246 -3.0064248556550914e-07 4.7371571209333375e-08 1.0253150859555337e-07 -2.70194846309735e-07 4.994693533983732e-08 5.4687154925052776e-08 0.00021533627778002888 -7.928835036105942e-05 0.017352909562389794 0.009992087645993982 -0.00879907457150113 -0.015427463777201557 -7.928821952463685e-05 -0.00904431547453868 0.008719786615597885 -0.0002452403303758109</row>
        <row>-1.4251534174780616e-08 1.1094503161959472e-09 -1.2602535866078644e-09 -1.9982255056765843e-09 -1.0498940815418855e-10 8.814624163569296e-11 7.640319256827904e-11 2.1109776386506034e-07 -3.7726068487655297e-07 -6.823018067748452e-07 1.5516079992694765e-07 -1.9020893583984416e-07 2.6892333051823594e-07 0.0009776749972957239 -0.008799075601398655 -0.12807542475629832 -0.008799074571501132 0.10265587837873898 0.11047727507077292 0.000977675050089755 0.0508390989311491 -0.06843724979160071 0.0009776749877716906</row>
        <row>3.5185458903598522e-09 -2.648171747348121e-08 3.607983682726009e-09 7.060824890844818e-09 -0.004777669806562891 0.00031752688050281356 0.0009821176644398614 3.138577050440248e-07 -6.542922652773993e-07 -9.91617187494723e-07 1.4411418190534567e-08 1.9404786691246086e-06 -1.795630621275041e-07 0.00217068636580384 -0.008878363561337211 -0.170360690150599 -0.015427463777201562 0.11047727507077293 0.15371031266171292 0.0008983867667761877 0.0716138713855822 -0.08953655035621338 0.0007324345610145912</row>
        <row>2.8279489161480024e-09 1.7785168943820188e-09 -2.3637922311559124e-08 8.378467918335858e-10 0.0003175267139144762 -0.004600445389105405 0.00012553382278429 -2.0585034708603285e-09 -1.8960529841146542e-07 5.692713811358501e-08 -8.20687605245606e-09 -9.921512122681919e-08 -1.6345968908759215e-08 -7.928823700885254e-05 0.00017108237845265347 -0.0010090214940025489 -7.928821952463685e-05 0.000977675050089755 0.0008983867667761878 0.00212643267236884 -3.134659077663313e-05 0.0001710824590099697 -3.1346514312922614e-05</row>
        <row>-1.0370192063351455e-09 4.718165386876629e-09 9.768236747115684e-10 -2.889092598137141e-08 0.0009821174207955558 0.00012553389739053934 -0.0053536482542488936 3.365142937096084e-07 -8.003232394680075e-08 -7.446969436932716e-07 -1.320870243727357e-07 1.053350532398742e-07 -5.743992693267166e-08 0.0007324346918597835 -3.134598548022473e-05 -0.08714275057612582 -0.009044315474538683 0.0508390989311491 0.0716138713855822 -3.134659077663309e-05 0.052175938324681696 -0.050870446827114356 0.001336836463193689</row>
        <row>1.6692668047597385e-08 4.193189414953554e-09 -2.7199959282711678e-08 -1.1556973718837818e-09 0.00031752684619336624 -0.004600445540033899 0.00012553371316854366 -3.6916876761133866e-07 2.60685886186369e-07 1.1671201321336387e-06 -6.048044960869635e-08 -1.8511536401765527e-06 -2.398542756041356e-07 -0.0010569632657685052 0.0021264320178936928 0.10702406570647495 0.008719786615597885 -0.0684372497916007 -0.08953655035621337 0.00017108245900996976 -0.050870446827114356 0.06958600924817956 -0.001009021515908196</row>
        <row>3.65629251528323e-09 4.954254630911121e-09 8.250951266412854e-10 -2.7181710197739903e-08 0.0009821175012890307 0.00012553382268515548 -0.005353648278749131 6.694939338944653e-09 4.1933501843696266e-08 -1.965638249672237e-07 -5.573665712486074e-09 -1.2155556011491553e-07 -1.3276979102651654e-08 -0.0002452403565021971 -3.1346505758627945e-05 -0.0006185134361506465 -0.00024524033037581094 0.0009776749877716904 0.000732434561014591 -3.1346514312922614e-05 0.0013368364631936888 -0.001009021515908196 0.0023145117384717182</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="14.51835712389555" rms-held-out="15.42834511345378" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="13.696931957336636" rms-held-out="17.450509782701065" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.518549876927475" rms-held-out="4.533354805418298" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="0.13265100475183722" rms="4.19742436370945" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.5648087974793423" rms="4.855510681453606" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.11756752453753183" rms="4.243441660118106" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.39040970811261566" rms="4.651399761382433" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.03511946538860755" rms="4.203288400389531" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.19736066641554473" rms="4.403785443530143" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.16520294332959473" rms="4.5743050851998" flagged="false"/>
        <position-residual position="S08" samples="200" mean="-0.0820382813788969" rms="4.415507363781834" flagged="false"/>
        <position-residual position="S09" samples="200" mean="-0.006318139632824682" rms="4.343364469957411" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.4569926807818998" rms="4.151700532346744" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.0624162327216613" rms="4.5360550907266495" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.38190920205329526" rms="4.453496338677396" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.19964571616454752" rms="4.377700128147525" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.19476315098586916" rms="4.746402077888254" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.07408851461765487" rms="4.660889304413724" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.3046796715589455" rms="4.095314969848016" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.06922288223148243" rms="4.519310434947399" flagged="false"/>
        <position-residual position="S18" samples="200" mean="-0.18921045710303463" rms="4.866764900534762" flagged="false"/>
        <position-residual position="S19" samples="200" mean="-0.12204281505186554" rms="4.58135290593355" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.23639052467709298" rms="4.643151459963062" flagged="false"/>
        <position-residual position="S21" samples="200" mean="0.41981331308161085" rms="4.265210219653957" flagged="false"/>
        <position-residual position="S22" samples="200" mean="0.026980954041320615" rms="4.409093214242697" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.011452386475057974" rms="4.578212659669268" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.2236200270404911" rms="4.489919923171636" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="-0.02878076702290855" rms="4.528846334820811" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="-0.26806181924439443" rms="4.489216917692927" flagged="false"/>
        <position-residual position="D003" samples="360" mean="0.09636587217391934" rms="4.429034664622032" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.19254165532038314" rms="4.34341541490998" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.2934048809984233" rms="4.322856129988647" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.596824488369748" rms="4.226509248656657" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.2755039148614742" rms="4.54562935400943" flagged="false"/>
        <position-residual position="D008" samples="60" mean="0.08519345836248249" rms="4.464075682443236" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="0.0642341875427519" rms="4.638217903586988" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.04201431763067376" rms="4.429799073202941" flagged="false"/>
        <position-residual position="D011" samples="360" mean="-0.09384534556011204" rms="4.457931099931141" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.1554726916438085" rms="4.502051850589485" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.9192379412415903" rms="4.732187258014712" flagged="false"/>
        <position-residual position="D014" samples="120" mean="0.08265388308791444" rms="4.886681149933355" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.7458299046847969" rms="4.867759814527623" flagged="false"/>
        <position-residual position="D016" samples="60" mean="0.050763344508595765" rms="4.0519332275849145" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="-0.015838509758395958" rms="4.5836326297385" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.06382580656281789" rms="4.488382579251981" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.08419388782931492" rms="4.210898307626263" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.3641834174559335" rms="4.419474286686711" flagged="false"/>
        <position-residual position="D021" samples="120" mean="0.47494501050096005" rms="4.54642103155527" flagged="false"/>
        <position-residual position="D022" samples="120" mean="-0.1753022841294296" rms="4.477112029412128" flagged="false"/>
        <position-residual position="D023" samples="60" mean="2.169941659842152" rms="5.257542357715101" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-2.587998403061647" rms="5.165843449935888" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="0.08918908455962082" rms="4.6523588780922545" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="-0.11391365967210731" rms="4.468875910407378" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.39409597335907165" rms="4.279513867250452" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.5341091077279998" rms="4.661475617362559" flagged="false"/>
        <position-residual position="D029" samples="120" mean="1.4827529185567982" rms="4.5310404540620315" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-1.2050802792655304" rms="4.935094892140478" flagged="false"/>
        <position-residual position="D031" samples="60" mean="1.8527915239101276" rms="5.223665277644601" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-2.3820960647426546" rms="4.6773849676603625" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="0.17168004511841506" rms="4.446556262197445" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.0731570434854687" rms="4.46546385028939" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.23428644956727496" rms="4.500645420069253" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.1989527674245828" rms="4.69351759775223" flagged="false"/>
        <position-residual position="D037" samples="120" mean="1.5088320554879218" rms="4.952585610977169" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-1.131602788552037" rms="4.562077355103598" flagged="false"/>
        <position-residual position="D039" samples="60" mean="2.6361271367721315" rms="5.329349878185542" flagged="true"/>
        <position-residual position="D040" samples="60" mean="-1.5737502711590992" rms="4.942170539002004" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="0.27562648161880876" rms="4.365734569413924" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="-0.11008917223545689" rms="4.417372380570291" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.031077400458773496" rms="4.345703888421982" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.416227685715306" rms="4.649674432349344" flagged="false"/>
        <position-residual position="D045" samples="120" mean="1.5206457085265868" rms="4.885369059843476" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-1.063885690264577" rms="4.589903134062155" flagged="false"/>
        <position-residual position="D047" samples="60" mean="1.4868395185173995" rms="5.062726580206716" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-2.7365488925470203" rms="5.479920785996352" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="0.05320588938923754" rms="4.556985925079126" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.11127509124026602" rms="4.540383996275799" flagged="false"/>
        <position-residual position="D051" samples="360" mean="0.1813329398531245" rms="4.436603551643096" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.24868187942757203" rms="4.620942805334377" flagged="false"/>
        <position-residual position="D053" samples="120" mean="-0.02731226352980798" rms="4.839595839815267" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.2675779210074225" rms="4.960769375297985" flagged="false"/>
        <position-residual position="D055" samples="60" mean="0.9439662631314718" rms="4.502806154998422" flagged="false"/>
        <position-residual position="D056" samples="60" mean="1.0161085173686217" rms="4.237453319771206" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="-0.004035251124150818" rms="4.497340106475625" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.03744688800725271" rms="4.53462596418685" flagged="false"/>
        <position-residual position="D059" samples="360" mean="-0.06117246262147091" rms="4.408607343167647" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.07223126287863124" rms="4.754025963411145" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.062095732253510505" rms="4.315833263737532" flagged="false"/>
        <position-residual position="D062" samples="120" mean="0.45768278802279383" rms="4.291665031876029" flagged="false"/>
        <position-residual position="D063" samples="60" mean="-0.1605851934873499" rms="4.94983026277057" flagged="false"/>
        <position-residual position="D064" samples="60" mean="-0.2631238978356123" rms="4.354293333341195" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.11683226989771356" rms="4.47172329711667" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.17973251632793108" rms="4.636643984211493" flagged="false"/>
        <position-residual position="D067" samples="360" mean="0.19344534068659414" rms="4.429711591075029" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.10391199849254917" rms="4.451605580210635" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.49286110092361923" rms="4.689510595781952" flagged="false"/>
        <position-residual position="D070" samples="120" mean="-0.411166589561617" rms="4.637554022229725" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.11087700698408298" rms="5.113114981467284" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.09292082744650543" rms="4.194580766508346" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.06985832260761526" rms="4.5279175252325015" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="0.024937280266385642" rms="4.493028373615765" flagged="false"/>
        <position-residual position="D075" samples="360" mean="-0.24173265514400555" rms="4.169691703525424" flagged="false"/>
        <position-residual position="D076" samples="360" mean="-0.06323476673424011" rms="4.411408908851179" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.6834445768326987" rms="4.197217914387173" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.6958077706804033" rms="4.7226444274093735" flagged="false"/>
        <position-residual position="D079" samples="60" mean="0.26087901179562323" rms="3.827946872266362" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.6007553974050097" rms="3.838012007968555" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.05820418292898921" rms="4.566681408211282" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="-0.05420892837609692" rms="4.571805767743624" flagged="false"/>
        <position-residual position="D083" samples="360" mean="0.18219254691101483" rms="4.503951670056762" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.41018844652512243" rms="4.799182512993076" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.038768617352445744" rms="4.629084069777646" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.9688666214304646" rms="3.9263344676421603" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.5777702598974201" rms="4.345520412579773" flagged="false"/>
        <position-residual position="D088" samples="60" mean="-0.35179476252744735" rms="4.019008430527438" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.2216664783663873" rms="4.575684144639556" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="-0.15063313247992483" rms="4.525044599628046" flagged="false"/>
        <position-residual position="D091" samples="360" mean="-0.10019813402323052" rms="4.425864543603697" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.23393192130606622" rms="4.44218787444506" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.7074996172450483" rms="5.065074857160087" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.4516764603322372" rms="4.7099279495027355" flagged="false"/>
        <position-residual position="D095" samples="60" mean="0.08294301963178441" rms="4.600031623958019" flagged="false"/>
        <position-residual position="D096" samples="60" mean="0.15051625669002533" rms="3.750575421072733" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="0.10882270741543132" rms="4.4343918405266685" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.02425693391168382" rms="4.473119515857825" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.1531179352779679" rms="4.512543937836269" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.31300830681889114" rms="4.645043748696034" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.4787843698907075" rms="5.164982625532806" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.6345153273978639" rms="5.271341888827166" flagged="false"/>
        <position-residual position="D103" samples="60" mean="-0.5337509931400177" rms="4.368013555347382" flagged="false"/>
        <position-residual position="D104" samples="60" mean="-0.24231694166530815" rms="4.828036582013806" flagged="false"/>
      </residuals>
      <flagged-positions>
        <item>D039</item>
      </flagged-positions>
      <parameters>
        <physical-parameter name="mu" value="5.7336127893054885e-06" sigma="1.1363414503689331e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.001471132911005e-06" sigma="3.541918612790219e-12" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="0.0004238599448029845" sigma="1.0359711154513092e-06" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7851023029914694" sigma="6.61791246981412e-07" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="3.931038450021334e-07" sigma="1.7912466284981103e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.393547912671288e-07" sigma="1.859936394619981e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="2.903174586057228e-07" sigma="1.7640892902060176e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.478688101782513" noise-sigma="4.474007183319295" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257">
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
      <coefficients>0.9164877710554118 -0.10688834449061035 0.01413466955814229 0.12468528678681173 -107.52102915634948 -75.17114792691615 200050.58985983624 -0.007068711355032218 0.129070549354208 0.21269587191268374 0.12457406597587085 0.043935304814315006 -11.636306927123057 -0.19425554087289074 0.020081633397660115 -0.04791535020767812 0.5602367677116177 -0.08256827542962956 -0.1352447392573504 -0.03901394126112633 -0.3590493764598305 0.20768233852322443 27.424490497643006</coefficients>
      <covariance>
        <row>0.0005069301491564613 3.5220958250994265e-05 1.0045105582010399e-05 1.547032993950291e-05 -2.426323395257321e-08 -4.974775076734908e-09 -4.9126112726440635e-09 -0.00013726002463958228 7.606401268650917e-05 0.00015447354362389928 -0.00013225552033661468 -1.104395752421814e-05 -0.00015103174483937742 1.1440488333460616e-08 -5.3187810136843665e-09 3.4980838644315682e-09 1.780583876517317e-08 -1.3995472839660598e-08 3.455327183705734e-09 2.7771383601587756e-09 -1.0183867896940532e-09 1.639274617149882e-08 3.590598876158433e-09</row>
        <row>3.5220958250994265e-05 1.3821324565259418e-05 9.381342878703211e-09 -9.56075544224567e-07 9.965751625867532e-08 -6.988739856920257e-09 -2.0068943985231813e-08 2.0113304642794905e-06 1.5425582438753862e-05 3.2482066341574505e-05 1.5408383126611708e-06 -2.9379418752106396e-05 -6.832693691355482e-06 -2.2773130537676457e-08 1.0473057648631796e-10 3.6031208039558264e-09 -2.470202584858601e-08 1.0895165093699021e-09 -2.6005912984689397e-08 1.7465617795905992e-09 4.633392778295391e-09 4.117849197764567e-09 4.865240140277507e-09</row>
        <row>1.0045105582010399e-05 9.38134287870321e-09 1.138929808290162e-05 -7.689663827750874e-09 -7.126879767852136e-09 9.993169872022853e-08 -3.249606821644696e-09 -2.297664457447685e-06 5.3112651025400394e-05 -1.1870768936221724e-05 -5.193538210414006e-07 2.6582087863431558e-05 1.2470856527193041e-06 1.781056109018394e-09 -2.8866290330191146e-08 -1.8837241970758067e-11 1.6385899403761233e-09 -1.2376102548781888e-09 3.5431580220244913e-09 -2.321321309272486e-08 9.592728081693379e-10 -2.6711249940705087e-08 8.102704097274633e-10</row>
        <row>1.547032993950291e-05 -9.56075544224566e-07 -7.689663827750869e-09 1.318366040281059e-05 -2.0507296744440196e-08 -3.2997560647458057e-09 1.1496658535741972e-07 -6.009121358821257e-06 -8.399813683455792e-06 5.7928378138305416e-05 -2.5809386338589177e-06 3.161315557693723e-05 -1.2684296802246114e-06 4.974699328652898e-09 1.716832220674068e-09 -3.47248178205872e-08 5.207811730899744e-09 -1.962322824282553e-09 6.933961058051358e-09 8.227929621537898e-10 -2.8371834563639368e-08 -1.134932631161072e-09 -2.66933287421914e-08</row>
        <row>-2.426323395257321e-08 9.965751625867527e-08 -7.1268797678521355e-09 -2.050729674444019e-08 0.018789429083582825 -0.0012487564477944516 -0.00386243268536426 1.8211257507227772e-07 1.483101798247285e-07 3.079810966870388e-07 1.6834199486544675e-07 -4.451810375474725e-07 6.132704065946918e-08 -0.004691827850366243 0.00031182161881537974 0.0009644717046144444 -0.0046918278700750085 -1.0310303349066188e-10 -0.00469182806528594 0.00031182162186585384 0.0009644714400239888 0.00031182175176804457 0.0009644715190712127</row>
        <row>-4.974775076734908e-09 -6.988739856920253e-09 9.99316987202285e-08 -3.2997560647458044e-09 -0.0012487564477944514 0.018092448810497454 -0.0004936944241939504 6.689596989313848e-09 7.78173239430543e-07 -2.3114482741566218e-07 3.19578691686437e-08 4.064555740274491e-07 6.504790210819291e-08 0.0003118216246255274 -0.004517787979905321 0.0001232781504314458 0.0003118216061175935 8.656248821189475e-11 0.00031182178546104283 -0.004517787888934958 0.00012327839444085942 -0.004517788037151673 0.00012327832107773113</row>
        <row>-4.9126112726440635e-09 -2.006894398523181e-08 -3.249606821644696e-09 1.1496658535741968e-07 -0.0038624326853642595 -0.0004936944241939505 0.02105461520430111 -3.000673633794894e-08 -1.7005447778129817e-07 8.084863312728301e-07 2.0340545331496512e-08 4.973938053396041e-07 5.143898902135001e-08 0.0009644715217287592 0.0001232783251731613 -0.005257458038192387 0.0009644715110467243 7.503041367597941e-11 0.000964471679290637 0.00012327832117508438 -0.005257457745709001 0.00012327821352885206 -0.005257457769769029</row>
        <row>-0.00013726002463958228 2.0113304642794867e-06 -2.297664457447684e-06 -6.0091213588212615e-06 1.8211257507227772e-07 6.689596989313856e-09 -3.000673633794882e-08 0.003096546177262018 -0.0007189046555661076 -0.001993475856884595 -0.0006902343397271754 0.0013072323718539814 -0.00021614896370413265 -4.516721748037208e-08 7.449553807219549e-08 -4.3516739002113846e-07 -2.952407572109624e-07 2.0730491078740453e-07 3.082185351128692e-07 -2.021517758260307e-09 3.3046804645808566e-07 -3.6253580821483784e-07 6.574649475084854e-09</row>
        <row>7.606401268650917e-05 1.5425582438753862e-05 5.3112651025400414e-05 -8.399813683455792e-06 1.4831017982472845e-07 7.781732394305432e-07 -1.7005447778129827e-07 -0.0007189046555661073 0.010436417973777347 0.0031455515234271514 -7.543920510371877e-05 -0.002465289290666005 -0.0005200464460607484 -3.467684455082106e-08 -1.2970050874715784e-06 4.4276026523767817e-07 4.6520432825084015e-08 -3.7048233571967833e-07 -6.4253641156011e-07 -1.8619860652400654e-07 -7.859436060395939e-08 2.560020693253066e-07 4.118007078591196e-08</row>
        <row>0.00015447354362389928 3.248206634157451e-05 -1.187076893622172e-05 5.792837813830543e-05 3.079810966870388e-07 -2.311448274156622e-07 8.084863312728296e-07 -0.001993475856884595 0.0031455515234271522 0.017121635653974666 0.000307646452948553 -0.0038007124027312476 -0.001756707665745372 -7.194132656252981e-08 -2.7889437488600145e-07 -7.211731915276158e-07 1.0068929605472288e-07 -6.700426977235058e-07 -9.738005217348203e-07 5.590431216297813e-08 -7.313167636141777e-07 1.1461501554550255e-06 -1.9303210727001798e-07</row>
        <row>-0.00013225552033661468 1.5408383126611715e-06 -5.193538210414009e-07 -2.580938633858917e-06 1.6834199486544677e-07 3.195786916864369e-08 2.03405453314965e-08 -0.0006902343397271754 -7.543920510371871e-05 0.0003076464529485531 0.002845180681611263 -0.000761251491450274 -0.00037963134387148983 -4.180051584938307e-08 -3.0003056824703924e-11 2.5524101985057816e-08 -2.653401792794968e-07 1.523729820611425e-07 1.4152484174196885e-08 -8.059420795121374e-09 -1.297137795418204e-07 -5.9393780308006576e-08 -5.4735220882033405e-09</row>
        <row>-1.104395752421814e-05 -2.937941875210639e-05 2.658208786343156e-05 3.161315557693722e-05 -4.451810375474724e-07 4.0645557402744925e-07 4.973938053396046e-07 0.0013072323718539814 -0.002465289290666006 -0.0038007124027312476 -0.0007612514914502737 0.015083441952438822 -0.00024670109816576127 1.0667502408865735e-07 1.649620774805115e-07 -1.6261708869494355e-06 4.9049524661700834e-08 -1.8679139822841218e-07 1.9056135414342021e-06 -9.743249515345294e-08 1.0344246862149389e-07 -1.8178934404813738e-06 -1.1937153707342667e-07</row>
        <row>-0.00015103174483937742 -6.83269369135548e-06 1.2470856527193037e-06 -1.2684296802246101e-06 6.132704065946918e-08 6.504790210819288e-08 5.1438989021349996e-08 -0.0002161489637041325 -0.0005200464460607483 -0.001756707665745371 -0.0003796313438714897 -0.00024670109816576116 0.0031584928223547587 -1.6357759427715033e-08 3.9299182600366774e-08 2.7396803962864915e-08 5.370457538433195e-08 2.640915091709397e-07 -1.7633680193244676e-07 -1.6052276273897913e-08 -5.6407887560685973e-08 -2.355447461673592e-07 -1.303842787345124e-08</row>
        <row>1.1440488333460616e-08 -2.2773130537676457e-08 1.7810561090183931e-09 4.974699328652898e-09 -0.0046918278503662435 0.0003118216246255274 0.0009644715217287594 -4.51672174803721e-08 -3.467684455082107e-08 -7.194132656252972e-08 -4.180051584938307e-08 1.0667502408865729e-07 -1.6357759427715033e-08 0.0021316852286749764 -7.786363101585115e-05 -0.0021610517944252766 0.00021146727012710527 0.0009601088348004592 0.002131685031481662 -7.786364288594563e-05 0.0007192748311187749 -0.0010379725085850125 -0.0002408340538304198</row>
        <row>-5.3187810136843665e-09 1.0473057648631498e-10 -2.8866290330191143e-08 1.716832220674065e-09 0.0003118216188153795 -0.0045177879799053215 0.00012327832517316072 7.449553807219554e-08 -1.2970050874715781e-06 -2.788943748860018e-07 -3.000305682471197e-11 1.649620774805115e-07 3.9299182600366734e-08 -7.786363101585113e-05 0.009769098515924881 0.00861019640653226 -7.786375420152107e-05 -0.008640980127698487 -0.008718843498492338 0.00016800849309372737 -3.078278331586598e-05 0.002088225813925332 -3.078329424627696e-05</row>
        <row>3.4980838644315682e-09 3.6031208039558735e-09 -1.883724197078407e-11 -3.47248178205873e-08 0.0009644717046144602 0.00012327815043143784 -0.005257458038192417 -4.3516739002113766e-07 4.427602652376789e-07 -7.21173191527619e-07 2.5524101985057598e-08 -1.6261708869494319e-06 2.7396803962864356e-08 -0.0021610517944252766 0.008610196406532255 0.2029356738312625 0.01704112494072952 -0.1257742574674323 -0.16729977156899642 -0.00099089212015757 -0.085577032192063 0.10510113412460587 -0.0006074004307501005</row>
        <row>1.780583876517317e-08 -2.470202584858601e-08 1.6385899403761198e-09 5.2078117308997435e-09 -0.004691827870075008 0.0003118216061175928 0.0009644715110467227 -2.952407572109624e-07 4.652043282508419e-08 1.0068929605472346e-07 -2.653401792794969e-07 4.904952466170106e-08 5.370457538433187e-08 0.00021146727012710521 -7.786375420152145e-05 0.01704112494072952 0.009812556988319449 -0.008640979116305418 -0.015150274183164973 -7.786362571587379e-05 -0.008881813706851436 0.008563115749474378 -0.00024083402817345371</row>
        <row>-1.3995472839660598e-08 1.0895165093699298e-09 -1.2376102548781722e-09 -1.962322824282474e-09 -1.031030338385731e-10 8.65624932446609e-11 7.503043485275634e-11 2.0730491078740427e-07 -3.704823357196792e-07 -6.70042697723503e-07 1.5237298206114262e-07 -1.8679139822841306e-07 2.640915091709401e-07 0.0009601088348004601 -0.008640980127698483 -0.12577425746743232 -0.00864097911630542 0.10081143125092772 0.10849229870204599 0.0009601088866459257 0.04992565849807313 -0.0672076184172754 0.0009601088254475478</row>
        <row>3.455327183705734e-09 -2.6005912984689387e-08 3.5431580220245157e-09 6.933961058051447e-09 -0.004691828065285944 0.0003118217854610514 0.0009644716792906663 3.0821853511286796e-07 -6.425364115601126e-07 -9.738005217348233e-07 1.4152484174197481e-08 1.905613541434199e-06 -1.763368019324458e-07 0.002131685031481663 -0.008718843498492335 -0.16729977156899642 -0.015150274183164978 0.108492298702046 0.15094855610980965 0.0008822451982872353 0.0703271647548985 -0.08792782189616985 0.0007192747026245153</row>
        <row>2.7771383601587756e-09 1.7465617795905984e-09 -2.3213213092724845e-08 8.227929621537903e-10 0.0003118216218658537 -0.004517787888934958 0.0001232783211750845 -2.0215177582603166e-09 -1.8619860652400646e-07 5.590431216297814e-08 -8.05942079512137e-09 -9.743249515345297e-08 -1.6052276273897916e-08 -7.786364288594565e-05 0.00016800849309372726 -0.0009908921201575703 -7.786362571587379e-05 0.0009601088866459257 0.0008822451982872354 0.002088226456641334 -3.078337773673954e-05 0.00016800857220364748 -3.078330264687408e-05</row>
        <row>-1.0183867896940532e-09 4.6333927782954e-09 9.592728081693468e-10 -2.8371834563639365e-08 0.0009644714400239867 0.0001232783944408623 -0.005257457745708992 3.304680464580855e-07 -7.859436060396009e-08 -7.313167636141798e-07 -1.2971377954182025e-07 1.0344246862149184e-07 -5.640788756068576e-08 0.000719274831118775 -3.078278331586248e-05 -0.085577032192063 -0.008881813706851439 0.04992565849807313 0.0703271647548985 -3.078337773673951e-05 0.051238478521076845 -0.0499564431575478 0.001312817145315039</row>
        <row>1.639274617149882e-08 4.117849197764575e-09 -2.67112499407051e-08 -1.1349326311611352e-09 0.00031182175176805156 -0.004517788037151678 0.0001232782135288352 -3.625358082148373e-07 2.560020693253078e-07 1.1461501554550268e-06 -5.939378030800682e-08 -1.8178934404813725e-06 -2.3554474616735938e-07 -0.0010379725085850131 0.002088225813925326 0.10510113412460585 0.008563115749474378 -0.06720761841727539 -0.08792782189616982 0.00016800857220364754 -0.0499564431575478 0.06833573778861321 -0.0009908921416696324</row>
        <row>3.590598876158433e-09 4.865240140277507e-09 8.102704097274631e-10 -2.6693328742191393e-08 0.0009644715190712127 0.00012327832107773116 -0.005257457769769028 6.574649475084849e-09 4.118007078591193e-08 -1.9303210727001798e-07 -5.473522088203335e-09 -1.1937153707342667e-07 -1.3038427873451243e-08 -0.0002408340538304198 -3.078329424627684e-05 -0.0006074004307501004 -0.00024083402817345374 0.0009601088254475474 0.0007192747026245151 -3.078330264687409e-05 0.0013128171453150388 -0.0009908921416696324 0.002272926253103218</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="12.757235776491461" rms-held-out="13.598519328337613" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.070508329874952" rms-held-out="14.746772330648986" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.47777285344587" rms-held-out="4.4851707875717945" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="-0.2281031169115515" rms="4.203383283968376" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.38891351009236397" rms="3.842815207414008" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.35476098937645695" rms="4.9517502319466145" flagged="false"/>
        <position-residual position="S04" samples="200" mean="-0.16225567723382883" rms="4.713419873594394" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.25012761298658326" rms="4.6325304988503175" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.21428013539338275" rms="4.421955560204581" flagged="false"/>
        <position-residual position="S07" samples="200" mean="-0.26773649119697485" rms="4.202672700641637" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.20311094679013733" rms="4.499428192193536" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.027370631472400708" rms="4.683772427378085" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.0407147515494124" rms="4.215522825343702" flagged="false"/>
        <position-residual position="S11" samples="200" mean="-0.0938052729894886" rms="4.310240646325983" flagged="false"/>
        <position-residual position="S12" samples="200" mean="-0.6571493539036339" rms="4.492351307871631" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.6041702706413798" rms="4.184904027086747" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.4763097448384972" rms="4.458345654278964" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.33465382617377726" rms="4.47212401252165" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.08917384985684063" rms="5.175360081723618" flagged="false"/>
        <position-residual position="S17" samples="200" mean="-0.2711042597137432" rms="4.35468397471446" flagged="false"/>
        <position-residual position="S18" samples="200" mean="0.21139238150059292" rms="4.408297487574596" flagged="false"/>
        <position-residual position="S19" samples="200" mean="-0.4772801645891285" rms="4.384620434599811" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.21022319375327747" rms="4.231780806137271" flagged="false"/>
        <position-residual position="S21" samples="200" mean="0.2993047060151586" rms="4.6147977536445515" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.43436783968301107" rms="4.5777915439817605" flagged="false"/>
        <position-residual position="S23" samples="200" mean="-0.1518711967557742" rms="4.501381994499469" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.07319865150099147" rms="4.310491044252564" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.05385317717546023" rms="4.53279904607371" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="0.09874620649855359" rms="4.394463411880094" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.38201240859159213" rms="4.093989688659048" flagged="false"/>
        <position-residual position="D004" samples="360" mean="-0.026265242551716028" rms="4.329990697125111" flagged="false"/>
        <position-residual position="D005" samples="120" mean="0.2507911195145027" rms="4.0436375769465185" flagged="false"/>
        <position-residual position="D006" samples="120" mean="-0.1868861344308641" rms="4.6891328493492885" flagged="false"/>
        <position-residual position="D007" samples="60" mean="0.49814290000603023" rms="4.101145323455256" flagged="false"/>
        <position-residual position="D008" samples="60" mean="0.06250348234331682" rms="4.4110186077029905" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="0.2785568892927319" rms="4.414961435948386" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.014947548612601835" rms="4.542309298766986" flagged="false"/>
        <position-residual position="D011" samples="360" mean="0.02020452739377987" rms="4.682954578484808" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.37165493964171503" rms="4.588756105957282" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.5734052281252247" rms="4.385465344756047" flagged="false"/>
        <position-residual position="D014" samples="120" mean="-1.0639210875829548" rms="4.697122673451806" flagged="false"/>
        <position-residual position="D015" samples="60" mean="0.4142321555935382" rms="4.687150517253103" flagged="false"/>
        <position-residual position="D016" samples="60" mean="0.29986443394918183" rms="3.996637054978299" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="-0.0961656013331309" rms="4.471797021663302" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.05911072911624249" rms="4.435984371965644" flagged="false"/>
        <position-residual position="D019" samples="360" mean="-0.20261617997157444" rms="4.431072385517146" flagged="false"/>
        <position-residual position="D020" samples="360" mean="0.14804755514823853" rms="4.607557369949797" flagged="false"/>
        <position-residual position="D021" samples="120" mean="-0.037657834226067166" rms="4.687679688068032" flagged="false"/>
        <position-residual position="D022" samples="120" mean="1.0263505196349598" rms="4.601119230903392" flagged="false"/>
        <position-residual position="D023" samples="60" mean="-0.023153926332639685" rms="4.707460567241881" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-0.032771466224801316" rms="4.267214381219263" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="0.010595640698080722" rms="4.346072654985434" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="0.02910156654118623" rms="4.4746272195472345" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.17538333822298569" rms="4.060513887684043" flagged="false"/>
        <position-residual position="D028" samples="360" mean="0.00807390645426409" rms="4.456052724869766" flagged="false"/>
        <position-residual position="D029" samples="120" mean="-0.0019039775041562734" rms="3.98934051069025" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.29084942131187574" rms="4.323292577952172" flagged="false"/>
        <position-residual position="D031" samples="60" mean="-0.28610384030227465" rms="4.431984943284604" flagged="false"/>
        <position-residual position="D032" samples="60" mean="0.05697285302983346" rms="5.072827291383086" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.18020231113405316" rms="4.403566119698533" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="0.07411232815866242" rms="4.380019920845277" flagged="false"/>
        <position-residual position="D035" samples="360" mean="0.30088983033783734" rms="4.5607975370142935" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.5614520750386873" rms="4.346913774304587" flagged="false"/>
        <position-residual position="D037" samples="120" mean="-0.2182602924585808" rms="4.258079023689648" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.3497245147591457" rms="4.7865829534924345" flagged="false"/>
        <position-residual position="D039" samples="60" mean="-0.08694879710674286" rms="4.1330676578658565" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-0.6248371581896208" rms="4.513552624058175" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="-0.3516860982235812" rms="4.574397704482441" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="0.12475956713024061" rms="4.253352417309358" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.36947820289060473" rms="4.589681800410066" flagged="false"/>
        <position-residual position="D044" samples="360" mean="0.35763910462264903" rms="4.4361898590023054" flagged="false"/>
        <position-residual position="D045" samples="120" mean="-0.5071667575393803" rms="4.549985370869378" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-0.32324554614024237" rms="5.235006258616335" flagged="false"/>
        <position-residual position="D047" samples="60" mean="0.8949572927667759" rms="4.931706406499835" flagged="false"/>
        <position-residual position="D048" samples="60" mean="0.25442629877943546" rms="4.093489407577544" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="0.27400879976757153" rms="4.467642462373418" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.049731244494623184" rms="4.583668913472924" flagged="false"/>
        <position-residual position="D051" samples="360" mean="0.02894663352995508" rms="4.435737174789133" flagged="false"/>
        <position-residual position="D052" samples="360" mean="0.03328826463175005" rms="4.737860037862756" flagged="false"/>
        <position-residual position="D053" samples="120" mean="1.0680437820994086" rms="4.643412827156944" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.5350972417730304" rms="4.531230724367403" flagged="false"/>
        <position-residual position="D055" samples="60" mean="0.006000160663404586" rms="4.386973417420078" flagged="false"/>
        <position-residual position="D056" samples="60" mean="0.40726483863522844" rms="4.602738267485271" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="0.024407752193265242" rms="4.482847330784034" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.16504302734962906" rms="4.356791329146017" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.36075971277478747" rms="4.461108342803791" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.13325383282667858" rms="4.704891638348923" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.5660736898066254" rms="4.326797260630021" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-0.6719457626274519" rms="4.701380904245377" flagged="false"/>
        <position-residual position="D063" samples="60" mean="-0.987821614240147" rms="5.103314364970014" flagged="false"/>
        <position-residual position="D064" samples="60" mean="-0.6718310874224329" rms="4.6596520374646015" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="-0.035138122617354384" rms="4.477073007047767" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="-0.06840633777392213" rms="4.506013744635138" flagged="false"/>
        <position-residual position="D067" samples="360" mean="0.14933149498392595" rms="4.704211404924753" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.5649730300792726" rms="4.375408521050866" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.2303653009585105" rms="4.680874454718613" flagged="false"/>
        <position-residual position="D070" samples="120" mean="-0.4107966092415154" rms="4.760057365622049" flagged="false"/>
        <position-residual position="D071" samples="60" mean="-0.10288138140458614" rms="4.607026251795671" flagged="false"/>
        <position-residual position="D072" samples="60" mean="-0.06922974775079638" rms="4.463228137798152" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.0808437846153538" rms="4.446682892474345" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="-0.008420738033237285" rms="4.510205896547771" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.17755693740036804" rms="4.539686936290284" flagged="false"/>
        <position-residual position="D076" samples="360" mean="-0.012096295737137552" rms="4.703622825220972" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.48151075941859744" rms="4.083438428591485" flagged="false"/>
        <position-residual position="D078" samples="120" mean="0.43686387690831907" rms="4.213421635254159" flagged="false"/>
        <position-residual position="D079" samples="60" mean="0.4339874762808904" rms="4.520210815906004" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.4504718919051811" rms="4.054119373707866" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.19558752506964083" rms="4.581301616367737" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.36428971528221155" rms="4.629022746243642" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.04268869149382226" rms="4.373036288755521" flagged="false"/>
        <position-residual position="D084" samples="360" mean="-0.20835369075939525" rms="4.23593818838963" flagged="false"/>
        <position-residual position="D085" samples="120" mean="-0.014855319648631848" rms="4.398345829523747" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.7226370440039318" rms="4.2439608851488995" flagged="false"/>
        <position-residual position="D087" samples="60" mean="-0.6240894325892441" rms="4.026344821742346" flagged="false"/>
        <position-residual position="D088" samples="60" mean="-0.44371328517445363" rms="4.246435359117758" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.10708079090545652" rms="4.542046389379896" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="-0.08944026342396683" rms="4.642651865045032" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.030923188773158472" rms="4.577270222481881" flagged="false"/>
        <position-residual position="D092" samples="360" mean="0.3902742824939196" rms="4.52119875296618" flagged="false"/>
        <position-residual position="D093" samples="120" mean="-0.2287722990149632" rms="4.5962777551584155" flagged="false"/>
        <position-residual position="D094" samples="120" mean="0.6633900777960662" rms="4.3950193325665206" flagged="false"/>
        <position-residual position="D095" samples="60" mean="0.6314250833529513" rms="3.96058714674861" flagged="false"/>
        <position-residual position="D096" samples="60" mean="0.3984862331417389" rms="5.166061278178091" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="0.07793785807007225" rms="4.48828599001034" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.31710173339160974" rms="4.444407386088182" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.23246870864386437" rms="4.199782424789113" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.22686166631319793" rms="4.698968556369797" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.621964122648933" rms="4.278600893112549" flagged="false"/>
        <position-residual position="D102" samples="120" mean="0.12605845397047233" rms="4.557555241965472" flagged="false"/>
        <position-residual position="D103" samples="60" mean="-0.615753576887073" rms="4.715360362337463" flagged="false"/>
        <position-residual position="D104" samples="60" mean="-0.4784880852967035" rms="4.3514008380049285" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-4.5812790385722394e-06" sigma="1.125470539106754e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.9987344984390965e-06" sigma="3.626105376400552e-12" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="1.570420566121351" sigma="6.72363859235446e-07" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.571333795898525" sigma="6.851235372326401e-07" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-6.23529134143461e-07" sigma="1.8150771658450245e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="4.2770135704532854e-07" sigma="1.7740772938418918e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.2744824523471926e-07" sigma="1.775347043049523e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.7853981633974483" degree="3" degree-selection="cross-validation" residual-sigma="4.4805171407535545" noise-sigma="4.464028873404619" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257">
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
      <coefficients>-0.681415772528271 -0.04987750067364123 -0.08558207320496757 -0.10033209484266509 141342.1246324567 141451.17525436459 -39.04550462106048 4.773477610546627 9.529100131805421 -0.06224577169462458 4.897809328142882 -0.18475045138221177 -0.04156600534805622 -11.37268528167554 -34.33107885535786 0.39388387093497834 -33.50663666286912 -0.8631310203336544 -0.22621781015483136 -11.233951997640702 0.03880761366247355 0.5160585192102916 -0.06367953060686735</coefficients>
      <covariance>
        <row>0.0005073442812882909 3.52497317034114e-05 1.0053311842766548e-05 1.5482968289635794e-05 -2.428305558839144e-08 -4.97883917552905e-09 -4.916624587264581e-09 -0.0001373721580108437 7.61261525134297e-05 0.00015459973942826938 -0.0001323635653220518 -1.105297978829328e-05 -0.00015115512889646762 1.1449834539896733e-08 -5.323126145106511e-09 3.5009415933129663e-09 1.7820385088723085e-08 -1.40069063182428e-08 3.4581499828924426e-09 2.779407118944167e-09 -1.0192187518350797e-09 1.6406138081468746e-08 3.593532184365891e-09</row>
        <row>3.52497317034114e-05 1.3832615774938786e-05 9.389006884350235e-09 -9.56856601741029e-07 9.973893059106356e-08 -6.9944492465483256e-09 -2.0085339132709237e-08 2.0129736030321806e-06 1.5438184232809127e-05 3.2508602280308174e-05 1.542097086984002e-06 -2.9403420010149483e-05 -6.8382756004395015e-06 -2.2791734846600862e-08 1.0481613521069092e-10 3.6060643418421897e-09 -2.4722205951588776e-08 1.0904065803105232e-09 -2.6027158286832987e-08 1.7479886178923998e-09 4.637177987819962e-09 4.121213238490218e-09 4.869214755467606e-09</row>
        <row>1.0053311842766548e-05 9.389006884350234e-09 1.1398602469912265e-05 -7.6959458310591e-09 -7.132702009666842e-09 1.0001333704356997e-07 -3.25226155938893e-09 -2.2995415142405694e-06 5.315604093904604e-05 -1.188046665661613e-05 -5.197781025828312e-07 2.6603803866580478e-05 1.2481044483872952e-06 1.7825111271595784e-09 -2.888987239247793e-08 -1.8852630890095616e-11 1.6399285720324406e-09 -1.2386213097031578e-09 3.5460525738429457e-09 -2.3232176923226366e-08 9.600564776624907e-10 -2.6733071461678314e-08 8.10932353020237e-10</row>
        <row>1.5482968289635794e-05 -9.568566017410282e-07 -7.695945831059093e-09 1.3194430678354507e-05 -2.05240500003532e-08 -3.3024517714736158e-09 1.1506050629931371e-07 -6.014030457723527e-06 -8.40667583744977e-06 5.7975702217908435e-05 -2.583047109001578e-06 3.163898166665536e-05 -1.26946591270836e-06 4.97876336556531e-09 1.7182347716738944e-09 -3.475318595543845e-08 5.2120662069412135e-09 -1.9639259266742936e-09 6.939625696620937e-09 8.234651356357541e-10 -2.83950126846316e-08 -1.1358598044033971e-09 -2.6715135622598943e-08</row>
        <row>-2.428305558839144e-08 9.973893059106352e-08 -7.1327020096668415e-09 -2.0524050000353198e-08 0.018804778942602244 -0.001249776608403801 -0.0038655880658140123 1.8226135034057288e-07 1.4843134052318973e-07 3.0823269913827686e-07 1.6847952037922035e-07 -4.455447242850565e-07 6.137714124656065e-08 -0.004695660797909574 0.00031207635874743047 0.0009652596213003743 -0.004695660817634441 -1.0318726260808296e-10 -0.0046956610130048475 0.0003120763618003966 0.0009652593564937639 0.0003120764918087098 0.0009652594356055647</row>
        <row>-4.97883917552905e-09 -6.9944492465483215e-09 1.0001333704356996e-07 -3.3024517714736145e-09 -0.0012497766084038008 0.018107229277605944 -0.0004940977435165514 6.695061996804279e-09 7.788089612220253e-07 -2.3133365915174718e-07 3.198397686910216e-08 4.067876243378244e-07 6.51010424203561e-08 0.00031207636456232466 -0.0045214787471054676 0.0001233788614334076 0.00031207634603927086 8.663320467616369e-11 0.00031207652552923325 -0.004521478656060788 0.00012337910564216257 -0.0045214788043985875 0.0001233790322191009</row>
        <row>-4.916624587264581e-09 -2.0085339132709234e-08 -3.25226155938893e-09 1.1506050629931367e-07 -0.003865588065814012 -0.0004940977435165516 0.021071815587221553 -3.003125007758262e-08 -1.7019340229294526e-07 8.091468170783839e-07 2.035716236130767e-08 4.97800146839132e-07 5.1481011651525034e-08 0.0009652594382652824 0.00012337903631787678 -0.005261753072348443 0.0009652594275745208 7.509170911326874e-11 0.0009652595959558789 0.00012337903231653368 -0.005261752779626115 0.00012337892458236073 -0.005261752803705799</row>
        <row>-0.0001373721580108437 2.0129736030321763e-06 -2.2995415142405686e-06 -6.0140304577235315e-06 1.8226135034057288e-07 6.6950619968042874e-09 -3.003125007758251e-08 0.0030990758734575044 -0.000719491958408693 -0.0019951044094726317 -0.0006907982206071129 0.0013083003038557638 -0.0002163255447011014 -4.5204116441885974e-08 7.455639654755934e-08 -4.3552289619734845e-07 -2.954819515537929e-07 2.0747426671304042e-07 3.0847033153734324e-07 -2.0231692194333163e-09 3.3073801942538495e-07 -3.628319786583801e-07 6.580020577213383e-09</row>
        <row>7.61261525134297e-05 1.5438184232809127e-05 5.3156040939046055e-05 -8.406675837449768e-06 1.4843134052318968e-07 7.788089612220254e-07 -1.7019340229294536e-07 -0.0007194919584086927 0.01044494391375416 0.0031481212541096615 -7.550083449957364e-05 -0.002467303287093756 -0.0005204712934361035 -3.470517349433103e-08 -1.2980646643832342e-06 4.431219743465908e-07 4.65584372839854e-08 -3.707849980090531e-07 -6.430613260366712e-07 -1.8635071983979927e-07 -7.865856757638126e-08 2.5621120796679184e-07 4.121371248296202e-08</row>
        <row>0.00015459973942826938 3.250860228030818e-05 -1.1880466656616127e-05 5.797570221790844e-05 3.0823269913827686e-07 -2.313336591517472e-07 8.091468170783834e-07 -0.0019951044094726317 0.0031481212541096624 0.017135623023803802 0.0003078977820155288 -0.0038038173613383327 -0.0017581427926397324 -7.200009839724031e-08 -2.7912221519539913e-07 -7.217623476307252e-07 1.0077155329055103e-07 -6.705900832188978e-07 -9.745960595159404e-07 5.594998269966459e-08 -7.319142064193891e-07 1.1470864927552734e-06 -1.9318980315421095e-07</row>
        <row>-0.0001323635653220518 1.5420970869840025e-06 -5.197781025828315e-07 -2.5830471090015774e-06 1.684795203792204e-07 3.1983976869102155e-08 2.035716236130766e-08 -0.0006907982206071129 -7.550083449957359e-05 0.0003078977820155289 0.0028475050269733937 -0.0007618733891684061 -0.00037994148036269766 -4.1834664413576955e-08 -3.0027567558391584e-11 2.5544953675938105e-08 -2.655569466078712e-07 1.524974618301979e-07 1.4164045921809446e-08 -8.066004868135673e-09 -1.2981974807444514e-07 -5.944230153503816e-08 -5.477993633986869e-09</row>
        <row>-1.105297978829328e-05 -2.9403420010149476e-05 2.660380386658048e-05 3.163898166665535e-05 -4.4554472428505633e-07 4.067876243378246e-07 4.978001468391325e-07 0.0013083003038557638 -0.0024673032870937564 -0.0038038173613383327 -0.0007618733891684059 0.015095764237829592 -0.00024690263846056937 1.0676217131241653e-07 1.65096841800471e-07 -1.6274993729691608e-06 4.9089595239959357e-08 -1.8694399582017998e-07 1.9071703156755265e-06 -9.751209177439671e-08 1.0352697503746309e-07 -1.8193785525568706e-06 -1.1946905660192632e-07</row>
        <row>-0.00015115512889646762 -6.8382756004395e-06 1.248104448387295e-06 -1.2694659127083585e-06 6.137714124656065e-08 6.510104242035608e-08 5.148101165152502e-08 -0.0002163255447011012 -0.0005204712934361034 -0.0017581427926397315 -0.00037994148036269755 -0.00024690263846056926 0.003161073125317735 -1.6371122755571995e-08 3.9331287722337785e-08 2.7419185541173762e-08 5.3748448865382404e-08 2.6430725640923885e-07 -1.7648085873361713e-07 -1.6065390039976117e-08 -5.645396948886954e-08 -2.3573717237841385e-07 -1.3049079502556204e-08</row>
        <row>1.1449834539896733e-08 -2.2791734846600862e-08 1.7825111271595775e-09 4.97876336556531e-09 -0.004695660797909575 0.00031207636456232466 0.0009652594382652825 -4.5204116441886e-08 -3.4705173494331046e-08 -7.200009839724021e-08 -4.1834664413576955e-08 1.0676217131241647e-07 -1.6371122755571995e-08 0.002133426690195089 -7.792724102515569e-05 -0.0021628172467032854 0.00021164002645563624 0.0009608931872782236 0.0021334264928406788 -7.792725290494734e-05 0.000719862436373026 -0.001038820471107021 -0.00024103080109490175</row>
        <row>-5.323126145106511e-09 1.0481613521068795e-10 -2.8889872392477926e-08 1.7182347716738915e-09 0.00031207635874743025 -0.004521478747105469 0.0001233790363178762 7.45563965475594e-08 -1.298064664383234e-06 -2.791222151953995e-07 -3.0027567558399636e-11 1.65096841800471e-07 3.9331287722337745e-08 -7.792724102515566e-05 0.009777079295133191 0.008617230430843581 -7.792736431146106e-05 -0.008648039300500373 -0.008725966281090942 0.00016814574615615848 -3.080793104026048e-05 0.002089931771658368 -3.080844238807157e-05</row>
        <row>3.5009415933129663e-09 3.606064341842237e-09 -1.885263089012164e-11 -3.475318595543855e-08 0.0009652596213003901 0.00012337886143339963 -0.005261753072348473 -4.3552289619734766e-07 4.4312197434659156e-07 -7.217623476307284e-07 2.5544953675937883e-08 -1.627499372969157e-06 2.74191855411732e-08 -0.0021628172467032854 0.008617230430843578 0.203101460347152 0.017055046538038778 -0.12587700764210813 -0.1674364456476042 -0.0009917016207698671 -0.08564694359669404 0.10518699557278598 -0.0006078966411958184</row>
        <row>1.7820385088723085e-08 -2.4722205951588776e-08 1.6399285720324373e-09 5.212066206941213e-09 -0.00469566081763444 0.00031207634603927015 0.0009652594275745192 -2.9548195155379287e-07 4.6558437283985566e-08 1.0077155329055161e-07 -2.655569466078713e-07 4.908959523995958e-08 5.374844886538232e-08 0.00021164002645563618 -7.792736431146142e-05 0.017055046538038778 0.009820573270544987 -0.008648038288281056 -0.015162651066559495 -7.792723572084855e-05 -0.00888906962653002 0.008570111311656534 -0.00024103077541697544</row>
        <row>-1.40069063182428e-08 1.0904065803105511e-09 -1.2386213097031413e-09 -1.9639259266742146e-09 -1.0318726295627841e-10 8.663320971304131e-11 7.509173030734586e-11 2.0747426671304015e-07 -3.70784998009054e-07 -6.705900832188948e-07 1.5249746183019803e-07 -1.8694399582018086e-07 2.6430725640923917e-07 0.0009608931872782245 -0.008648039300500369 -0.12587700764210816 -0.008648038288281057 0.10089378826403142 0.1085809305323353 0.0009608932391660449 0.04996644482617219 -0.0672625230907036 0.0009608931779176714</row>
        <row>3.4581499828924426e-09 -2.602715828683298e-08 3.54605257384297e-09 6.939625696621026e-09 -0.004695661013004852 0.0003120765255292418 0.0009652595959559082 3.0847033153734197e-07 -6.430613260366739e-07 -9.745960595159434e-07 1.4164045921810041e-08 1.9071703156755233e-06 -1.764808587336162e-07 0.00213342649284068 -0.008725966281090939 -0.1674364456476042 -0.0151626510665595 0.10858093053233532 0.1510718722065981 0.0008829659407512041 0.07038461791430112 -0.08799965375779731 0.0007198623077737941</row>
        <row>2.779407118944167e-09 1.7479886178923992e-09 -2.323217692322635e-08 8.234651356357546e-10 0.00031207636180039644 -0.004521478656060788 0.0001233790323165338 -2.023169219433326e-09 -1.863507198397992e-07 5.5949982699664596e-08 -8.066004868135669e-09 -9.751209177439674e-08 -1.606539003997612e-08 -7.792725290494735e-05 0.00016814574615615837 -0.0009917016207698674 -7.792723572084855e-05 0.0009608932391660449 0.0008829659407512042 0.0020899324148994313 -3.080852594674095e-05 0.00016814582533070674 -3.0808450795531485e-05</row>
        <row>-1.0192187518350797e-09 4.6371779878199715e-09 9.600564776624996e-10 -2.8395012684631593e-08 0.0009652593564937618 0.00012337910564216544 -0.0052617527796261065 3.3073801942538484e-07 -7.865856757638196e-08 -7.319142064193912e-07 -1.2981974807444495e-07 1.0352697503746102e-07 -5.6453969488869324e-08 0.0007198624363730261 -3.0807931040256974e-05 -0.08564694359669404 -0.008889069626530023 0.04996644482617219 0.07038461791430112 -3.080852594674092e-05 0.051280337345960214 -0.04999725463490397 0.001313889639748437</row>
        <row>1.6406138081468746e-08 4.121213238490226e-09 -2.6733071461678327e-08 -1.1358598044034604e-09 0.0003120764918087168 -0.004521478804398592 0.00012337892458234384 -3.6283197865837955e-07 2.5621120796679306e-07 1.1470864927552746e-06 -5.9442301535038404e-08 -1.8193785525568693e-06 -2.3573717237841404e-07 -0.0010388204711070216 0.002089931771658362 0.10518699557278596 0.008570111311656534 -0.06726252309070357 -0.0879996537577973 0.0001681458253307068 -0.04999725463490397 0.06839156406925097 -0.0009917016422995035</row>
        <row>3.593532184365891e-09 4.869214755467606e-09 8.109323530202368e-10 -2.6715135622598933e-08 0.0009652594356055647 0.00012337903221910093 -0.005261752803705798 6.580020577213378e-09 4.121371248296199e-08 -1.9318980315421095e-07 -5.477993633986863e-09 -1.1946905660192632e-07 -1.3049079502556209e-08 -0.00024103080109490175 -3.080844238807145e-05 -0.0006078966411958184 -0.00024103077541697546 0.0009608931779176711 0.0007198623077737939 -3.080845079553149e-05 0.0013138896397484365 -0.0009917016422995035 0.002274783100237395</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="13.21230513693336" rms-held-out="13.944323142201428" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="12.741772173157035" rms-held-out="15.429013250822273" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.47960151864124" rms-held-out="4.49454938138012" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="0.17333694616166895" rms="4.447476328987559" flagged="false"/>
        <position-residual position="S02" samples="200" mean="-0.39261251663179664" rms="4.212664784695777" flagged="false"/>
        <position-residual position="S03" samples="200" mean="0.08513253746275673" rms="4.364633151701852" flagged="false"/>
        <position-residual position="S04" samples="200" mean="0.3710819836290207" rms="4.341851775288286" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.9294945646521882" rms="4.494036064131884" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.3167495573843069" rms="4.6621272271467635" flagged="false"/>
        <position-residual position="S07" samples="200" mean="0.35269897273522943" rms="4.115676926748317" flagged="false"/>
        <position-residual position="S08" samples="200" mean="-0.09455603663760748" rms="4.389856585819703" flagged="false"/>
        <position-residual position="S09" samples="200" mean="0.04457464910835185" rms="4.3757384404627215" flagged="false"/>
        <position-residual position="S10" samples="200" mean="-0.006899983743945626" rms="4.551664268130468" flagged="false"/>
        <position-residual position="S11" samples="200" mean="-0.31517022349936497" rms="4.444145842541694" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.06130442556111504" rms="4.373069086190313" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.6519983302549033" rms="4.69415613530858" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.004731492432323847" rms="4.525814555085154" flagged="false"/>
        <position-residual position="S15" samples="200" mean="-0.06674310857988708" rms="4.20359722648863" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.08152708495521743" rms="4.390947695609833" flagged="false"/>
        <position-residual position="S17" samples="200" mean="-0.11616984218336945" rms="4.511127401463284" flagged="false"/>
        <position-residual position="S18" samples="200" mean="0.13961051891521414" rms="4.269012309304317" flagged="false"/>
        <position-residual position="S19" samples="200" mean="-0.09591466735170773" rms="4.49045372133075" flagged="false"/>
        <position-residual position="S20" samples="200" mean="0.2783049711310799" rms="4.318776291608109" flagged="false"/>
        <position-residual position="S21" samples="200" mean="0.298746196942977" rms="4.471803248152572" flagged="false"/>
        <position-residual position="S22" samples="200" mean="-0.22677898913660144" rms="4.697169755279643" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.3190013711587687" rms="4.960820181663631" flagged="false"/>
        <position-residual position="S24" samples="200" mean="-0.3204734431804277" rms="4.276716407219903" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="0.09345082575600827" rms="4.477573128723781" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="0.020401307667270885" rms="4.46326795548075" flagged="false"/>
        <position-residual position="D003" samples="360" mean="0.19270654532738263" rms="4.742044039845348" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.14077435140643502" rms="4.518185314268859" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.2446077091153711" rms="4.6908763919765715" flagged="false"/>
        <position-residual position="D006" samples="120" mean="-0.21015335689298809" rms="4.064140277220751" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.03148593264631927" rms="4.5625318792040295" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.5846334239467978" rms="4.462136712083094" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="0.04727045713661937" rms="4.59338780965247" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.1329513628315908" rms="4.435013189821634" flagged="false"/>
        <position-residual position="D011" samples="360" mean="0.22590008647966897" rms="4.580048298371826" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.14080862739501754" rms="4.7221824961485215" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.4284926543768961" rms="4.277250810992178" flagged="false"/>
        <position-residual position="D014" samples="120" mean="0.054782245482783765" rms="3.809996396565144" flagged="false"/>
        <position-residual position="D015" samples="60" mean="0.2309418172808364" rms="4.651174023167709" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.21108947147149593" rms="4.820159692872763" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="0.15294352682394674" rms="4.407913391147069" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="-0.22310605302482145" rms="4.43226744006116" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.21543419639056083" rms="4.4480809179896195" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.35410111855890136" rms="4.55001744922192" flagged="false"/>
        <position-residual position="D021" samples="120" mean="1.6551087409316096" rms="4.871586354422029" flagged="false"/>
        <position-residual position="D022" samples="120" mean="-1.4800131776428316" rms="4.655954819628841" flagged="false"/>
        <position-residual position="D023" samples="60" mean="1.6963228058302775" rms="4.158995588603898" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-2.234153853962198" rms="4.661721457239261" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="0.16990923665252922" rms="4.408583613988685" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="-0.04550173369716504" rms="4.57171328547131" flagged="false"/>
        <position-residual position="D027" samples="360" mean="0.05897419561370043" rms="4.610671653862606" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.24566602356208023" rms="4.36968785923523" flagged="false"/>
        <position-residual position="D029" samples="120" mean="1.4810548393579666" rms="4.7563749467183785" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.48134984442731366" rms="4.187368844753112" flagged="false"/>
        <position-residual position="D031" samples="60" mean="1.9289770751493052" rms="5.182084190776619" flagged="false"/>
        <position-residual position="D032" samples="60" mean="-2.30226613645209" rms="5.342144535272367" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="0.033763535070587825" rms="4.4344085635102" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.018548116287439242" rms="4.522082715046344" flagged="false"/>
        <position-residual position="D035" samples="360" mean="-0.10825812328680762" rms="4.483885103535805" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.6531386411285496" rms="4.500995806203267" flagged="false"/>
        <position-residual position="D037" samples="120" mean="0.7727096769367918" rms="5.24451942311212" flagged="false"/>
        <position-residual position="D038" samples="120" mean="-0.7669378120530226" rms="4.803070080382458" flagged="false"/>
        <position-residual position="D039" samples="60" mean="2.2430880155669257" rms="5.443900201718499" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-3.0970803601320114" rms="5.696287851575632" flagged="true"/>
        <position-residual position="D041" samples="1440" mean="0.17206306619588418" rms="4.299260930965955" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="-0.17840480945662307" rms="4.412978253146975" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.3923336453773896" rms="4.154520906320036" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.4322372781563413" rms="4.232983999249573" flagged="false"/>
        <position-residual position="D045" samples="120" mean="1.1646301318268328" rms="4.688745072067042" flagged="false"/>
        <position-residual position="D046" samples="120" mean="-0.8624100366431122" rms="4.30154678585816" flagged="false"/>
        <position-residual position="D047" samples="60" mean="2.6177556414724847" rms="5.3780691332447965" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-2.5921179644147543" rms="5.039800191482827" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="0.026717291766544804" rms="4.414572224781158" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="0.06225322024329216" rms="4.4543763158824135" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.19855484923755284" rms="4.132575072085699" flagged="false"/>
        <position-residual position="D052" samples="360" mean="0.26569574694440234" rms="4.900516514081038" flagged="false"/>
        <position-residual position="D053" samples="120" mean="-0.8181724858586676" rms="4.0997727249035485" flagged="false"/>
        <position-residual position="D054" samples="120" mean="0.7582932672230527" rms="4.825040605237558" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.1532864385517314" rms="4.413158315144615" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.5602856723708101" rms="4.802045343478672" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="-0.08281178694827851" rms="4.609012419339533" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.3588532675148137" rms="4.53509787715888" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.5037351742428307" rms="4.397361159284825" flagged="false"/>
        <position-residual position="D060" samples="360" mean="-0.0977635728939319" rms="4.335669865129844" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.48564010768620847" rms="4.324842517320816" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-0.5322431176768418" rms="3.7766551959109753" flagged="false"/>
        <position-residual position="D063" samples="60" mean="0.04427230128078463" rms="4.402006057533707" flagged="false"/>
        <position-residual position="D064" samples="60" mean="0.3160603754330964" rms="4.432454262906466" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.005763162791481591" rms="4.521165466135396" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.11758258361805929" rms="4.55620921467391" flagged="false"/>
        <position-residual position="D067" samples="360" mean="-0.02632965692464495" rms="4.694897657093624" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.3560002562662703" rms="4.2569498040113105" flagged="false"/>
        <position-residual position="D069" samples="120" mean="-0.8420087399863405" rms="4.802777782805857" flagged="false"/>
        <position-residual position="D070" samples="120" mean="-0.37879302668443415" rms="4.9720340018014735" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.5989486244798172" rms="4.783823000840356" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.47240537352627143" rms="3.1392532190873466" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.17042702084836492" rms="4.391067613655203" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="0.06175477543001762" rms="4.492723529377466" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.34934450543369167" rms="4.364185258278533" flagged="false"/>
        <position-residual position="D076" samples="360" mean="-0.6942693967357627" rms="4.576347903986119" flagged="false"/>
        <position-residual position="D077" samples="120" mean="0.6077648877981119" rms="4.211127528723196" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.3022308759682346" rms="4.242595611154191" flagged="false"/>
        <position-residual position="D079" samples="60" mean="-0.049005388224031776" rms="3.9619153102402724" flagged="false"/>
        <position-residual position="D080" samples="60" mean="0.20712986469152384" rms="4.826764168299953" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="-0.014846430967736524" rms="4.471638299906042" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.07803397254065203" rms="4.489811144299169" flagged="false"/>
        <position-residual position="D083" samples="360" mean="0.31892773487925297" rms="4.272592198195246" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.1742071884291363" rms="4.3606963205127585" flagged="false"/>
        <position-residual position="D085" samples="120" mean="0.324138245661743" rms="4.228577397069541" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.167489368643146" rms="4.361957677840712" flagged="false"/>
        <position-residual position="D087" samples="60" mean="0.07785034825792536" rms="4.40115314273218" flagged="false"/>
        <position-residual position="D088" samples="60" mean="0.20461645623436198" rms="4.543016445966489" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.030623324644428074" rms="4.513979594784548" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="0.02986449331022012" rms="4.535302744637012" flagged="false"/>
        <position-residual position="D091" samples="360" mean="0.2757064670023439" rms="4.214368270789037" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.08374440036359942" rms="4.324314371923912" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.7261212883255439" rms="4.13021925229658" flagged="false"/>
        <position-residual position="D094" samples="120" mean="-0.44034829969780276" rms="4.210692852076888" flagged="false"/>
        <position-residual position="D095" samples="60" mean="-0.34015149279221646" rms="4.466420325848488" flagged="false"/>
        <position-residual position="D096" samples="60" mean="-0.038713656932714" rms="4.552901686890762" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="-0.10168464033631608" rms="4.49037442118701" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.003468935585260624" rms="4.583590345849411" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.10116146963264327" rms="4.726331396606659" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.24316186417854624" rms="4.358989175641451" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.31240261491620913" rms="4.6961998527962745" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.35642178769921884" rms="4.622631222955554" flagged="false"/>
        <position-residual position="D103" samples="60" mean="0.44827089842874557" rms="3.905902363956758" flagged="false"/>
        <position-residual position="D104" samples="60" mean="0.6248548857984133" rms="4.479607431040841" flagged="false"/>
      </residuals>
      <flagged-positions>
        <item>D040</item>
      </flagged-positions>
      <parameters>
        <physical-parameter name="mu" value="3.4076738645835693e-06" sigma="1.1264118906511651e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="5.0008731848692125e-06" sigma="3.280547376193611e-12" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="3.1418686887910496" sigma="1.0262226323584006e-06" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.7857838019660921" sigma="7.019971820585443e-07" unit="rad" nominal="0.7853981633974483" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="4.789562239907019e-07" sigma="1.7768466202313446e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="2.657958324094336e-07" sigma="1.7488471143542024e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-4.4395015768440637e-07" sigma="1.8423131491104053e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="5e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="1.5707963267948966" degree="3" degree-selection="cross-validation" residual-sigma="4.483202637262948" noise-sigma="4.500096958003125" condition-number="13.99720881161726" rank="23" n-samples="56280" dof="56257">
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
      <coefficients>1.4204858196859145 -0.0002450824685154694 -0.14179648845037138 0.0681446515300235 47.92757961017995 -99.19805542124958 200064.5494258103 -0.007714731173427311 0.08148074220319979 0.014388377388398441 -0.0889298858709376 -0.020134873763382643 -8.529832823252525 -0.21958614539975468 -0.21236251449956767 0.08134646821905935 0.4458612123109435 -0.1895770735287404 -0.1352663368483565 -0.04561884245213244 -0.6475440165333632 0.4392135613772413 41.126505048742594</coefficients>
      <covariance>
        <row>0.0005079526394608935 3.5291999770983515e-05 1.006536680159202e-05 1.550153396711072e-05 -2.4312173479077916e-08 -4.984809317726801e-09 -4.922520127747832e-09 -0.00013753688141090203 7.621743562972449e-05 0.00015478512047706051 -0.00013252228290237814 -1.1066233452193355e-05 -0.000151336379501602 1.1463564073616134e-08 -5.329509122925729e-09 3.505139583728248e-09 1.784175357026016e-08 -1.4023702045022145e-08 3.4622966617489302e-09 2.7827399150318766e-09 -1.0204409003449125e-09 1.6425810734834156e-08 3.597841200459101e-09</row>
        <row>3.5291999770983515e-05 1.3849202509362573e-05 9.400265272946264e-09 -9.580039715944935e-07 9.985852786610851e-08 -7.00283631331724e-09 -2.0109423527983883e-08 2.0153873662060322e-06 1.5456696209576313e-05 3.2547583450701766e-05 1.5439462206007862e-06 -2.9438677746415317e-05 -6.846475398883021e-06 -2.2819064489750703e-08 1.0494182057825655e-10 3.6103883852860615e-09 -2.4751850428899574e-08 1.0917140903762859e-09 -2.6058367536719888e-08 1.750084636711437e-09 4.642738442979798e-09 4.126154998646275e-09 4.875053446667837e-09</row>
        <row>1.006536680159202e-05 9.400265272946262e-09 1.1412270571090444e-05 -7.70517406465689e-09 -7.141254855772254e-09 1.001332633602818e-07 -3.2561613567692636e-09 -2.3022989019258605e-06 5.321978052007837e-05 -1.1894712562702885e-05 -5.204013701908609e-07 2.663570457405165e-05 1.2496010544779562e-06 1.7846485420314064e-09 -2.8924514332130387e-08 -1.887523714091986e-11 1.6418950157001353e-09 -1.2401065445314764e-09 3.5503046569812396e-09 -2.3260034701898287e-08 9.612076844975473e-10 -2.676512717434188e-08 8.119047446339456e-10</row>
        <row>1.550153396711072e-05 -9.58003971594493e-07 -7.705174064656885e-09 1.3210252162959857e-05 -2.0548660455251627e-08 -3.3064117520999867e-09 1.1519847572546597e-07 -6.021241901144051e-06 -8.416756309702549e-06 5.804522107040654e-05 -2.5861444491647275e-06 3.167692007215163e-05 -1.2709881334001462e-06 4.984733416859088e-09 1.720295112559463e-09 -3.479485861339427e-08 5.218316012428499e-09 -1.966280876620402e-09 6.947947024293385e-09 8.244525553497306e-10 -2.8429061236403946e-08 -1.1372218175775376e-09 -2.6747169828339716e-08</row>
        <row>-2.4312173479077916e-08 9.985852786610846e-08 -7.1412548557722535e-09 -2.0548660455251623e-08 0.018827327814001104 -0.0012512752195869593 -0.0038702233049967257 1.8247990051669336e-07 1.4860932502485464e-07 3.086023019671645e-07 1.6868154471835076e-07 -4.4607897840849014e-07 6.145073877562615e-08 -0.004701291379996602 0.00031245057052101734 0.0009664170672418369 -0.0047012913997451205 -1.0331099478922968e-10 -0.004701291595349797 0.0003124505735776443 0.0009664168021176959 0.0003124507037418509 0.0009664168813243601</row>
        <row>-4.984809317726801e-09 -7.0028363133172355e-09 1.0013326336028177e-07 -3.306411752099986e-09 -0.0012512752195869591 0.018128941714939915 -0.000494690217722764 6.703090067351353e-09 7.797428335724782e-07 -2.3161105209246519e-07 3.2022328959464235e-08 4.0727540469705325e-07 6.517910529139272e-08 0.0003124505763428842 -0.004526900466930644 0.0001235268054261709 0.0003124505577976193 8.673708683277274e-11 0.00031245073750280875 -0.004526900375776793 0.00012352704992775736 -0.004526900524292464 0.00012352697641665388</row>
        <row>-4.922520127747832e-09 -2.010942352798388e-08 -3.2561613567692636e-09 1.1519847572546594e-07 -0.0038702233049967253 -0.0004946902177227642 0.021097082869611157 -3.006726064691786e-08 -1.7039748175343516e-07 8.101170676501555e-07 2.0381572700697033e-08 4.983970606091725e-07 5.154274269950792e-08 0.0009664168839872668 0.0001235269805203446 -0.005268062457517133 0.000966416873283686 7.518175182512853e-11 0.0009664170418669508 0.0001235269765142035 -0.0052680621644438 0.00012352686865084613 -0.005268062188552358</row>
        <row>-0.00013753688141090203 2.015387366206028e-06 -2.3022989019258596e-06 -6.021241901144055e-06 1.8247990051669336e-07 6.703090067351361e-09 -3.0067260646917745e-08 0.00310279198538518 -0.000720354703548755 -0.0019974967456385505 -0.0006916265589931465 0.0013098690909918837 -0.00021658494136312238 -4.5258320844472066e-08 7.4645797364386e-08 -4.3604513311422945e-07 -2.958362649199116e-07 2.0772304977892835e-07 3.0884021931201105e-07 -2.025595208203851e-09 3.3113460845679557e-07 -3.6326705166036186e-07 6.587910701221238e-09</row>
        <row>7.621743562972449e-05 1.5456696209576313e-05 5.321978052007839e-05 -8.416756309702549e-06 1.4860932502485459e-07 7.797428335724784e-07 -1.7039748175343526e-07 -0.0007203547035487548 0.010457468479865704 0.0031518961765122917 -7.559136779501061e-05 -0.0024702618384647916 -0.000521095392251533 -3.474678858038908e-08 -1.2996211779308768e-06 4.436533233427183e-07 4.6614265657084225e-08 -3.7122960750232355e-07 -6.438324229576529e-07 -1.865741735921448e-07 -7.875288731978862e-08 2.5651843165695187e-07 4.1263131979223294e-08</row>
        <row>0.00015478512047706051 3.254758345070177e-05 -1.189471256270288e-05 5.8045221070406546e-05 3.086023019671645e-07 -2.316110520924652e-07 8.10117067650155e-07 -0.0019974967456385505 0.0031518961765122926 0.0171561704049287 0.00030826698324420873 -0.0038083785310690363 -0.0017602509873626308 -7.20864339486669e-08 -2.7945691154860895e-07 -7.226278152018644e-07 1.008923887868229e-07 -6.713941899618702e-07 -9.75764700810738e-07 5.601707250532059e-08 -7.327918471173161e-07 1.148461967887816e-06 -1.9342145767353245e-07</row>
        <row>-0.00013252228290237814 1.5439462206007866e-06 -5.204013701908612e-07 -2.586144449164727e-06 1.686815447183508e-07 3.202232895946423e-08 2.0381572700697023e-08 -0.0006916265589931465 -7.559136779501055e-05 0.0003082669832442088 0.002850919479483408 -0.0007627869540195011 -0.00038039706942364547 -4.188482849531147e-08 -3.006357371200612e-11 2.557558471271268e-08 -2.658753768035365e-07 1.526803220311052e-07 1.4181030075196906e-08 -8.075676840724626e-09 -1.2997541535526231e-07 -5.9513578991532444e-08 -5.484562313914114e-09</row>
        <row>-1.1066233452193355e-05 -2.9438677746415306e-05 2.6635704574051654e-05 3.167692007215163e-05 -4.4607897840849004e-07 4.0727540469705346e-07 4.983970606091731e-07 0.0013098690909918837 -0.0024702618384647925 -0.0038083785310690363 -0.0007627869540195009 0.015113865617670605 -0.00024719870021485427 1.0689019017818118e-07 1.6529480995875034e-07 -1.6294509127439607e-06 4.91484587327697e-08 -1.8716816097167712e-07 1.909457209784474e-06 -9.762901883979674e-08 1.036511145688853e-07 -1.821560175278024e-06 -1.1961231233503983e-07</row>
        <row>-0.000151336379501602 -6.8464753988830195e-06 1.249601054477956e-06 -1.270988133400145e-06 6.145073877562615e-08 6.517910529139269e-08 5.1542742699507916e-08 -0.00021658494136312222 -0.0005210953922515329 -0.00176025098736263 -0.0003803970694236453 -0.00024719870021485416 0.003164863578351123 -1.6390753421946596e-08 3.93784499969654e-08 2.7452063975454567e-08 5.381289880467991e-08 2.646241880973352e-07 -1.766924775035102e-07 -1.6084654101260205e-08 -5.6521663626718496e-08 -2.3601984558611902e-07 -1.3064726696095397e-08</row>
        <row>1.1463564073616134e-08 -2.2819064489750703e-08 1.7846485420314056e-09 4.984733416859088e-09 -0.0047012913799966026 0.0003124505763428842 0.0009664168839872671 -4.5258320844472086e-08 -3.4746788580389085e-08 -7.20864339486668e-08 -4.188482849531147e-08 1.0689019017818111e-07 -1.6390753421946596e-08 0.00213598488905629 -7.802068383252437e-05 -0.0021654106878760855 0.00021189380469753772 0.0009620453974144934 0.002135984691465232 -7.802069572656111e-05 0.0007207256257544162 -0.0010400661241019853 -0.00024131982190996382</row>
        <row>-5.329509122925729e-09 1.0494182057825358e-10 -2.8924514332130383e-08 1.7202951125594603e-09 0.0003124505705210171 -0.0045269004669306456 0.00012352698052034403 7.464579736438605e-08 -1.2996211779308766e-06 -2.794569115486093e-07 -3.006357371201418e-11 1.6529480995875034e-07 3.937844999696536e-08 -7.802068383252434e-05 0.009788803022615197 0.00862756337979196 -7.802080726666275e-05 -0.008658409192464245 -0.008736429615549894 0.00016834737026553585 -3.0844872930256215e-05 0.0020924378156217324 -3.084538489122613e-05</row>
        <row>3.505139583728248e-09 3.6103883852861087e-09 -1.8875237140945916e-11 -3.479485861339437e-08 0.0009664170672418527 0.0001235268054261629 -0.005268062457517163 -4.3604513311422866e-07 4.43653323342719e-07 -7.226278152018676e-07 2.5575584712712458e-08 -1.629450912743957e-06 2.7452063975454005e-08 -0.0021654106878760855 0.008627563379791954 0.20334499996674912 0.01707549729963835 -0.12602794717008975 -0.1676372192324421 -0.0009928907733986238 -0.08574964312444505 0.10531312564021421 -0.0006086255720291966</row>
        <row>1.784175357026016e-08 -2.4751850428899574e-08 1.6418950157001318e-09 5.2183160124284985e-09 -0.00470129139974512 0.0003124505577976187 0.0009664168732836844 -2.9583626491991154e-07 4.661426565708439e-08 1.0089238878682348e-07 -2.6587537680353654e-07 4.914845873276993e-08 5.3812898804679825e-08 0.0002118938046975377 -7.802080726666312e-05 0.01707549729963835 0.009832349151793924 -0.008658408179031173 -0.0151808326506137 -7.802067852185683e-05 -0.008899728538739302 0.008580387759916324 -0.00024131979620124703</row>
        <row>-1.4023702045022145e-08 1.0917140903763138e-09 -1.2401065445314599e-09 -1.966280876620323e-09 -1.0331099513784265e-10 8.67370918756901e-11 7.518177304461953e-11 2.077230497789281e-07 -3.7122960750232445e-07 -6.713941899618674e-07 1.5268032203110534e-07 -1.8716816097167797e-07 2.646241880973355e-07 0.0009620453974144942 -0.008658409192464241 -0.12602794717008978 -0.008658408179031173 0.1010147703326563 0.10871113027817733 0.0009620454493645335 0.05002635975216428 -0.06734317780021996 0.0009620453880427169</row>
        <row>3.4622966617489302e-09 -2.6058367536719878e-08 3.550304656981264e-09 6.947947024293474e-09 -0.004701291595349801 0.0003124507375028173 0.0009664170418669801 3.0884021931200983e-07 -6.438324229576555e-07 -9.757647008107409e-07 1.4181030075197503e-08 1.9094572097844704e-06 -1.7669247750350927e-07 0.0021359846914652332 -0.008736429615549891 -0.1676372192324421 -0.015180832650613704 0.10871113027817735 0.1512530229783657 0.0008840247080735079 0.07046901633784292 -0.08810517442793044 0.0007207254970009807</row>
        <row>2.7827399150318766e-09 1.7500846367114362e-09 -2.326003470189827e-08 8.244525553497311e-10 0.0003124505735776442 -0.004526900375776792 0.0001235269765142036 -2.02559520820386e-09 -1.8657417359214473e-07 5.60170725053206e-08 -8.075676840724623e-09 -9.762901883979678e-08 -1.6084654101260205e-08 -7.802069572656113e-05 0.00016834737026553574 -0.000992890773398624 -7.802067852185683e-05 0.0009620454493645335 0.000884024708073508 0.0020924384596341084 -3.084546855009098e-05 0.00016834744953502258 -3.084539330876746e-05</row>
        <row>-1.0204409003449125e-09 4.642738442979808e-09 9.612076844975564e-10 -2.8429061236403943e-08 0.0009664168021176939 0.00012352704992776023 -0.0052680621644437915 3.311346084567954e-07 -7.875288731978933e-08 -7.327918471173183e-07 -1.2997541535526216e-07 1.0365111456888323e-07 -5.6521663626718285e-08 0.0007207256257544164 -3.084487293025271e-05 -0.08574964312444505 -0.008899728538739306 0.05002635975216428 0.07046901633784292 -3.0845468550090945e-05 0.05134182776473268 -0.0500572065050376 0.0013154651290753475</row>
        <row>1.6425810734834156e-08 4.126154998646283e-09 -2.6765127174341892e-08 -1.1372218175776011e-09 0.0003124507037418579 -0.004526900524292468 0.00012352686865082924 -3.6326705166036133e-07 2.565184316569531e-07 1.148461967887817e-06 -5.951357899153268e-08 -1.8215601752780228e-06 -2.360198455861192e-07 -0.001040066124101986 0.002092437815621727 0.10531312564021418 0.008580387759916324 -0.06734317780021995 -0.08810517442793042 0.00016834744953502266 -0.0500572065050376 0.06847357261546529 -0.0009928907949540765</row>
        <row>3.597841200459101e-09 4.875053446667837e-09 8.119047446339453e-10 -2.674716982833971e-08 0.0009664168813243601 0.0001235269764166539 -0.005268062188552357 6.5879107012212326e-09 4.126313197922326e-08 -1.9342145767353245e-07 -5.484562313914108e-09 -1.1961231233503985e-07 -1.3064726696095402e-08 -0.00024131982190996382 -3.084538489122601e-05 -0.0006086255720291965 -0.00024131979620124706 0.0009620453880427166 0.0007207254970009804 -3.084539330876746e-05 0.001315465129075347 -0.0009928907949540765 0.002277510800028183</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="17.660592619187863" rms-held-out="18.89021193269784" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="17.396041349379285" rms-held-out="21.538048201520365" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.482286466352308" rms-held-out="4.488199000606592" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="200" mean="0.7947146335296882" rms="4.045574291586577" flagged="false"/>
        <position-residual position="S02" samples="200" mean="0.06829001336601626" rms="4.6512969724503215" flagged="false"/>
        <position-residual position="S03" samples="200" mean="-0.15627561966497883" rms="4.711774832194517" flagged="false"/>
        <position-residual position="S04" samples="200" mean="-0.034851027927213174" rms="4.7613222527096" flagged="false"/>
        <position-residual position="S05" samples="200" mean="0.3393137558086412" rms="4.248895012221527" flagged="false"/>
        <position-residual position="S06" samples="200" mean="0.21887938931402617" rms="4.213194534681076" flagged="false"/>
        <position-residual position="S07" samples="200" mean="-0.234695990854334" rms="4.775246821696561" flagged="false"/>
        <position-residual position="S08" samples="200" mean="0.20073834721460648" rms="4.10071894721431" flagged="false"/>
        <position-residual position="S09" samples="200" mean="-0.034345752025968235" rms="4.326462715739296" flagged="false"/>
        <position-residual position="S10" samples="200" mean="0.3631924616855926" rms="4.263837328536966" flagged="false"/>
        <position-residual position="S11" samples="200" mean="0.14172090006366878" rms="4.206849749339149" flagged="false"/>
        <position-residual position="S12" samples="200" mean="0.36418271505126576" rms="4.80606169851596" flagged="false"/>
        <position-residual position="S13" samples="200" mean="-0.672692539166325" rms="4.483627465819393" flagged="false"/>
        <position-residual position="S14" samples="200" mean="0.3658359282145227" rms="4.326862133968748" flagged="false"/>
        <position-residual position="S15" samples="200" mean="0.14837411372949655" rms="4.191991159058547" flagged="false"/>
        <position-residual position="S16" samples="200" mean="0.08484567504807217" rms="4.237817691757677" flagged="false"/>
        <position-residual position="S17" samples="200" mean="0.47545918249630326" rms="4.5825578484313825" flagged="false"/>
        <position-residual position="S18" samples="200" mean="0.012563029741858855" rms="4.096066140788782" flagged="false"/>
        <position-residual position="S19" samples="200" mean="-0.11847416508197739" rms="4.538282839113476" flagged="false"/>
        <position-residual position="S20" samples="200" mean="-0.1405780120538811" rms="4.526492812042565" flagged="false"/>
        <position-residual position="S21" samples="200" mean="-0.23249741234565313" rms="4.469567098360582" flagged="false"/>
        <position-residual position="S22" samples="200" mean="0.8114653932748048" rms="4.440658857025908" flagged="false"/>
        <position-residual position="S23" samples="200" mean="0.6785692402184296" rms="4.31234926852761" flagged="false"/>
        <position-residual position="S24" samples="200" mean="0.6196064348713257" rms="4.194387575574525" flagged="false"/>
        <position-residual position="D001" samples="1440" mean="-0.046934656982291934" rms="4.5469212094175475" flagged="false"/>
        <position-residual position="D002" samples="1440" mean="0.08368620797120574" rms="4.584083923519047" flagged="false"/>
        <position-residual position="D003" samples="360" mean="-0.19259930294894545" rms="4.419843315935515" flagged="false"/>
        <position-residual position="D004" samples="360" mean="0.2623724573294748" rms="4.582380674989957" flagged="false"/>
        <position-residual position="D005" samples="120" mean="-0.23808469025724577" rms="4.581466524714758" flagged="false"/>
        <position-residual position="D006" samples="120" mean="0.49519774913438397" rms="4.587928463234503" flagged="false"/>
        <position-residual position="D007" samples="60" mean="-0.2870373145760823" rms="4.36534307443913" flagged="false"/>
        <position-residual position="D008" samples="60" mean="-0.16316078220393138" rms="4.184863887990045" flagged="false"/>
        <position-residual position="D009" samples="1440" mean="0.0588584743608207" rms="4.4799797962234775" flagged="false"/>
        <position-residual position="D010" samples="1440" mean="-0.17454049302829056" rms="4.429575441172853" flagged="false"/>
        <position-residual position="D011" samples="360" mean="0.5146194717758608" rms="4.410308610501237" flagged="false"/>
        <position-residual position="D012" samples="360" mean="-0.36535358713390664" rms="4.840954947938268" flagged="false"/>
        <position-residual position="D013" samples="120" mean="0.5140353122325436" rms="4.901827650661915" flagged="false"/>
        <position-residual position="D014" samples="120" mean="0.055748976946873086" rms="4.05608596640079" flagged="false"/>
        <position-residual position="D015" samples="60" mean="-0.619582552339935" rms="3.973915659776546" flagged="false"/>
        <position-residual position="D016" samples="60" mean="-0.16013354316685025" rms="4.887939624506454" flagged="false"/>
        <position-residual position="D017" samples="1440" mean="-0.08574602568989231" rms="4.45985998095717" flagged="false"/>
        <position-residual position="D018" samples="1440" mean="0.1029480155686322" rms="4.4179789067240804" flagged="false"/>
        <position-residual position="D019" samples="360" mean="0.24145536147133484" rms="4.35781313523508" flagged="false"/>
        <position-residual position="D020" samples="360" mean="-0.1685176258888461" rms="4.494225770105529" flagged="false"/>
        <position-residual position="D021" samples="120" mean="-0.2014210966291472" rms="4.868695884695155" flagged="false"/>
        <position-residual position="D022" samples="120" mean="0.40885941777382584" rms="3.9262521102339027" flagged="false"/>
        <position-residual position="D023" samples="60" mean="-0.5204731821597477" rms="4.755700272112387" flagged="false"/>
        <position-residual position="D024" samples="60" mean="-0.8785656870900596" rms="4.8010006174849345" flagged="false"/>
        <position-residual position="D025" samples="1440" mean="-0.14692480336297464" rms="4.447115985802625" flagged="false"/>
        <position-residual position="D026" samples="1440" mean="-0.009233698200235452" rms="4.360991610267021" flagged="false"/>
        <position-residual position="D027" samples="360" mean="-0.013525604763039212" rms="4.404559326562927" flagged="false"/>
        <position-residual position="D028" samples="360" mean="-0.0563453650511363" rms="4.27910529371833" flagged="false"/>
        <position-residual position="D029" samples="120" mean="0.39718365885835283" rms="4.46362104012821" flagged="false"/>
        <position-residual position="D030" samples="120" mean="-0.029808431822786474" rms="4.967576147025653" flagged="false"/>
        <position-residual position="D031" samples="60" mean="0.5597267278481581" rms="4.174481456642963" flagged="false"/>
        <position-residual position="D032" samples="60" mean="0.4510627468888231" rms="4.67394216374605" flagged="false"/>
        <position-residual position="D033" samples="1440" mean="-0.029228672345197992" rms="4.537571120626523" flagged="false"/>
        <position-residual position="D034" samples="1440" mean="-0.11467724835893023" rms="4.547874404356355" flagged="false"/>
        <position-residual position="D035" samples="360" mean="-0.13512955428450368" rms="4.385478323306602" flagged="false"/>
        <position-residual position="D036" samples="360" mean="-0.24991821426374372" rms="4.438142157348495" flagged="false"/>
        <position-residual position="D037" samples="120" mean="0.44196682720212266" rms="4.518051607949504" flagged="false"/>
        <position-residual position="D038" samples="120" mean="0.1183897812734358" rms="5.016297396934576" flagged="false"/>
        <position-residual position="D039" samples="60" mean="-0.11947491607861593" rms="4.495353858429752" flagged="false"/>
        <position-residual position="D040" samples="60" mean="-0.3700537027907558" rms="4.8118527398253255" flagged="false"/>
        <position-residual position="D041" samples="1440" mean="-0.09206330606684787" rms="4.663663340235252" flagged="false"/>
        <position-residual position="D042" samples="1440" mean="0.0242763055866817" rms="4.420762894515927" flagged="false"/>
        <position-residual position="D043" samples="360" mean="0.11798888287739828" rms="4.358686204393649" flagged="false"/>
        <position-residual position="D044" samples="360" mean="-0.2019916479184758" rms="4.486358333363619" flagged="false"/>
        <position-residual position="D045" samples="120" mean="0.04389884241390973" rms="4.861349222006535" flagged="false"/>
        <position-residual position="D046" samples="120" mean="0.63816831598524" rms="4.071077779168243" flagged="false"/>
        <position-residual position="D047" samples="60" mean="-0.051788579556159675" rms="4.5555825928176095" flagged="false"/>
        <position-residual position="D048" samples="60" mean="-0.5264916042797267" rms="4.476417081929458" flagged="false"/>
        <position-residual position="D049" samples="1440" mean="0.04297375790057678" rms="4.4893278554671685" flagged="false"/>
        <position-residual position="D050" samples="1440" mean="-0.16228358488114747" rms="4.545738576461577" flagged="false"/>
        <position-residual position="D051" samples="360" mean="-0.09504913637298706" rms="4.5240760767833725" flagged="false"/>
        <position-residual position="D052" samples="360" mean="-0.01975025703048061" rms="4.46889361575119" flagged="false"/>
        <position-residual position="D053" samples="120" mean="0.6901541541311929" rms="4.192042873122098" flagged="false"/>
        <position-residual position="D054" samples="120" mean="-0.5235015513805408" rms="4.766970200777606" flagged="false"/>
        <position-residual position="D055" samples="60" mean="-0.6883285901578375" rms="4.657354955065678" flagged="false"/>
        <position-residual position="D056" samples="60" mean="-0.38678498673820627" rms="5.325958920071085" flagged="false"/>
        <position-residual position="D057" samples="1440" mean="-0.02168123864162297" rms="4.492047728896881" flagged="false"/>
        <position-residual position="D058" samples="1440" mean="-0.12598405882560293" rms="4.586614566472202" flagged="false"/>
        <position-residual position="D059" samples="360" mean="0.23915798438410008" rms="4.385336932625251" flagged="false"/>
        <position-residual position="D060" samples="360" mean="0.13560051062180634" rms="4.487266535420795" flagged="false"/>
        <position-residual position="D061" samples="120" mean="0.9630660212138196" rms="4.576994935222564" flagged="false"/>
        <position-residual position="D062" samples="120" mean="-0.2397356082147155" rms="4.611911120472027" flagged="false"/>
        <position-residual position="D063" samples="60" mean="0.15268052501971852" rms="5.524021509384058" flagged="false"/>
        <position-residual position="D064" samples="60" mean="0.45645511120636684" rms="4.009908951530974" flagged="false"/>
        <position-residual position="D065" samples="1440" mean="0.0125953086080699" rms="4.619252428936629" flagged="false"/>
        <position-residual position="D066" samples="1440" mean="0.08336456469442055" rms="4.23723527151949" flagged="false"/>
        <position-residual position="D067" samples="360" mean="-0.08298364961228799" rms="4.563188178365977" flagged="false"/>
        <position-residual position="D068" samples="360" mean="0.17140475501219044" rms="4.611976873507362" flagged="false"/>
        <position-residual position="D069" samples="120" mean="0.5452694610867184" rms="4.497796273155516" flagged="false"/>
        <position-residual position="D070" samples="120" mean="0.9378948990197387" rms="4.905681948372355" flagged="false"/>
        <position-residual position="D071" samples="60" mean="0.10576189478160813" rms="4.420134755325078" flagged="false"/>
        <position-residual position="D072" samples="60" mean="0.00028594984905794263" rms="4.391214913869794" flagged="false"/>
        <position-residual position="D073" samples="1440" mean="-0.012290724220292759" rms="4.413505456426026" flagged="false"/>
        <position-residual position="D074" samples="1440" mean="0.07829279200268502" rms="4.493232743234174" flagged="false"/>
        <position-residual position="D075" samples="360" mean="0.22603523413272342" rms="4.4330543660904285" flagged="false"/>
        <position-residual position="D076" samples="360" mean="-0.011990133338258602" rms="4.220115147219186" flagged="false"/>
        <position-residual position="D077" samples="120" mean="-0.12339209369383752" rms="4.292203515545828" flagged="false"/>
        <position-residual position="D078" samples="120" mean="-0.08555855343001895" rms="4.629285843742118" flagged="false"/>
        <position-residual position="D079" samples="60" mean="-0.20943423238350078" rms="4.493685253641156" flagged="false"/>
        <position-residual position="D080" samples="60" mean="-0.2125437309150584" rms="3.790691521817357" flagged="false"/>
        <position-residual position="D081" samples="1440" mean="0.029928633866802556" rms="4.592132842849622" flagged="false"/>
        <position-residual position="D082" samples="1440" mean="0.012942568557264167" rms="4.472908698113102" flagged="false"/>
        <position-residual position="D083" samples="360" mean="-0.23938577160879504" rms="4.6503212721900855" flagged="false"/>
        <position-residual position="D084" samples="360" mean="0.052554593232343905" rms="4.360671553850709" flagged="false"/>
        <position-residual position="D085" samples="120" mean="0.10579086169309448" rms="4.751041174790109" flagged="false"/>
        <position-residual position="D086" samples="120" mean="-0.366452726550051" rms="4.418710395449028" flagged="false"/>
        <position-residual position="D087" samples="60" mean="0.46600001005572267" rms="4.760853603751732" flagged="false"/>
        <position-residual position="D088" samples="60" mean="0.576242891518632" rms="4.5377841289235175" flagged="false"/>
        <position-residual position="D089" samples="1440" mean="-0.017484109857832664" rms="4.482226548015567" flagged="false"/>
        <position-residual position="D090" samples="1440" mean="0.15862988410844991" rms="4.452063362338153" flagged="false"/>
        <position-residual position="D091" samples="360" mean="-0.13440498957788805" rms="4.332774803309536" flagged="false"/>
        <position-residual position="D092" samples="360" mean="-0.5920304618048249" rms="4.675420337589089" flagged="false"/>
        <position-residual position="D093" samples="120" mean="0.4969238629564643" rms="4.5934885603921245" flagged="false"/>
        <position-residual position="D094" samples="120" mean="-0.33412651388789527" rms="4.0650837553057775" flagged="false"/>
        <position-residual position="D095" samples="60" mean="-0.601050149067305" rms="5.845170238120753" flagged="false"/>
        <position-residual position="D096" samples="60" mean="-0.3808251336158719" rms="4.429419571702922" flagged="false"/>
        <position-residual position="D097" samples="1440" mean="-0.06333621615522134" rms="4.447235979813458" flagged="false"/>
        <position-residual position="D098" samples="1440" mean="-0.28945367975939007" rms="4.4447005651551175" flagged="false"/>
        <position-residual position="D099" samples="360" mean="0.3751778860896593" rms="4.608672681327572" flagged="false"/>
        <position-residual position="D100" samples="360" mean="-0.3085978628878365" rms="4.388268187892933" flagged="false"/>
        <position-residual position="D101" samples="120" mean="0.2289362958399579" rms="4.220827095218546" flagged="false"/>
        <position-residual position="D102" samples="120" mean="-0.6687329627602594" rms="4.013162592896759" flagged="false"/>
        <position-residual position="D103" samples="60" mean="0.5728937168314587" rms="3.772569883634123" flagged="false"/>
        <position-residual position="D104" samples="60" mean="0.816829953546403" rms="4.2722999953647705" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-7.100136472907994e-06" sigma="1.1265264808431308e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="4.9983860271677435e-06" sigma="3.6287474955728838e-12" unit="rad/s per reading unit" nominal="5e-06" tolerance="5.0000000000000004e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="1.5703004965862126" sigma="6.729924085217791e-07" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="1.570556766248366" sigma="6.858758633862921e-07" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-3.4096435033920224e-07" sigma="1.816677847528485e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-5.001210096511085e-07" sigma="1.7758018010531913e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="5.019689602912757e-07" sigma="1.7770572854217292e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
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
        <coefficients>-1.146385260843914 -0.030704326142395533 0.08041452858575068 -0.11733295740259392 141421.5810385865 -141337.91099808953 59.90748274182909 7.2184267414273355 -14.308627088539657 -0.22976305918341078 7.101323886865786 0.07057841742061699 0.06684577399455331 12.650439811613792 -38.2543657132103 0.5509157750274667 38.8607627773635 -1.0298797462088967 -0.1988673707251551 -13.003149538774197 0.14100514076054696 0.5021418319992825 0.020874245463512225</coefficients>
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
        <coefficients>0.9164877710554118 -0.10688834449061035 0.01413466955814229 0.12468528678681173 -107.52102915634948 -75.17114792691615 200050.58985983624 -0.007068711355032218 0.129070549354208 0.21269587191268374 0.12457406597587085 0.043935304814315006 -11.636306927123057 -0.19425554087289074 0.020081633397660115 -0.04791535020767812 0.5602367677116177 -0.08256827542962956 -0.1352447392573504 -0.03901394126112633 -0.3590493764598305 0.20768233852322443 27.424490497643006</coefficients>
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
        <coefficients>-0.681415772528271 -0.04987750067364123 -0.08558207320496757 -0.10033209484266509 141342.1246324567 141451.17525436459 -39.04550462106048 4.773477610546627 9.529100131805421 -0.06224577169462458 4.897809328142882 -0.18475045138221177 -0.04156600534805622 -11.37268528167554 -34.33107885535786 0.39388387093497834 -33.50663666286912 -0.8631310203336544 -0.22621781015483136 -11.233951997640702 0.03880761366247355 0.5160585192102916 -0.06367953060686735</coefficients>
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
        <coefficients>1.4204858196859145 -0.0002450824685154694 -0.14179648845037138 0.0681446515300235 47.92757961017995 -99.19805542124958 200064.5494258103 -0.007714731173427311 0.08148074220319979 0.014388377388398441 -0.0889298858709376 -0.020134873763382643 -8.529832823252525 -0.21958614539975468 -0.21236251449956767 0.08134646821905935 0.4458612123109435 -0.1895770735287404 -0.1352663368483565 -0.04561884245213244 -0.6475440165333632 0.4392135613772413 41.126505048742594</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="15">
        <pinv>
          <row>3.5379366766230123e-06 -2.1290603721783982e-09 3.535103845598702e-06 1.75943622922912e-09</row>
          <row>-3.5352104558174215e-06 1.1750779173752729e-09 3.5371984969422427e-06 5.739259126897927e-10</row>
          <row>-1.013748442212386e-09 2.4991937057270982e-06 2.0679830635424354e-09 2.499368168458504e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="7">
        <pinv>
          <row>3.537937793716655e-06 -3.6950154416061333e-10 3.5351046630050347e-06 0.0</row>
          <row>-3.535210091422863e-06 1.7490438216387133e-09 3.537198763579172e-06 0.0</row>
          <row>5.731395844265751e-10 4.998736031966151e-06 3.2291501039712993e-09 0.0</row>
        </pinv>
      </mask-table>
      <mask-table mask="13">
        <pinv>
          <row>3.5379380283026283e-06 0.0 3.5351048346576624e-06 -3.6947579881945714e-10</row>
          <row>-3.5352112018408254e-06 0.0 3.5371979510576097e-06 1.7489219554915522e-09</row>
          <row>-2.6004151396460683e-09 0.0 9.069779754210165e-10 4.998387740695492e-06</row>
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
        <coefficients>-1.0914583333333336 -0.04169466514342903 0.09479498685593274 -0.1145643178234722 141477.12410841248 -141394.8867598801 59.99743467206726</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.456725953045005e-06" sigma-noise="3.0535297593328013e-07" sigma-stand="1.782582588440442e-10" sigma-total="3.053530279648741e-07" unit="rad/s">
            <stand-contributions>1.065610755561391e-28 7.51298370121463e-28 5.456725953045001e-11 4.27911486753794e-27 7.033584316001257e-11 1.2121341678266552e-10 9.554486869613705e-11 5.4567259530450005e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.999481690134762e-06" sigma-noise="3.259744215083661e-12" sigma-stand="5.343163044639338e-11" sigma-total="5.353097294564824e-11" unit="rad/s per reading unit">
            <stand-contributions>4.78789161329256e-34 2.0842400739150837e-33 4.999481690134757e-11 4.1824732018752316e-33 0.0 1.817862698674975e-11 1.0902628325964508e-14 4.999481690134757e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="4.82630956290432e-07" sigma-noise="5.388271535648807e-08" sigma-stand="7.8154887263992e-11" sigma-total="5.3882772036846046e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>9.834037448661548e-13 8.421833149199674e-12 6.62392853976807e-11 2.026788256105365e-11 1.0748667049557918e-11 3.082234672010562e-11 1.1332904448915675e-11 6.623928539768069e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-5.378195536685614e-07" sigma-noise="5.3882715346434436e-08" sigma-stand="4.931428400737301e-11" sigma-total="5.388273791302265e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.0958554486538893e-12 3.9527672005738613e-28 5.378195536685604e-12 3.0129780892391194e-27 1.3165692409244053e-11 3.6698758627189027e-11 2.96875248126357e-11 5.378195536685603e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="2.719040612911442e-07" sigma-noise="5.3882715376375806e-08" sigma-stand="5.213270765498024e-11" sigma-total="5.3882740596138324e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>5.540288467470782e-13 9.50058767305612e-28 2.71904061291145e-12 3.5974771016792555e-27 1.3163059921240444e-11 3.80813052155816e-11 3.2963513046866684e-11 2.7190406129114496e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00042432532353942065" sigma-noise="9.223586296249071e-07" sigma-stand="1.0287441090661709e-05" sigma-total="1.032870706504345e-05" unit="rad">
            <stand-contributions>1.4094046162070255e-28 4.852065132904515e-31 6.123343841077485e-22 6.888397729523095e-31 0.0 7.2764341865402025e-06 7.272203910973893e-06 6.120788901751163e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7851074855992155" sigma-noise="6.520164323265668e-07" sigma-stand="3.6382174595906624e-06" sigma-total="3.69618069245731e-06" unit="rad">
            <stand-contributions>8.158926119339333e-30 1.055012376680237e-28 1.784962260903529e-21 1.7880524519809633e-28 0.0 3.6382168052577e-06 2.182019887102038e-09 1.7849623194436207e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>0.9031250000000005 -0.10630159418222868 0.02659929405664366 0.12499910288565556 -108.33478032586451 -75.30018245035299 200170.87488456786</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-4.511769278885709e-06" sigma-noise="3.4916296973429446e-07" sigma-stand="1.783733869814022e-10" sigma-total="3.4916301529620373e-07" unit="rad/s">
            <stand-contributions>1.3362370456057126e-28 1.9976822690584042e-27 4.511769278885705e-11 6.390245747228027e-27 7.033584316001257e-11 1.0604928507788798e-10 1.1647970303894344e-10 4.511769278885705e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.995730689423619e-06" sigma-noise="3.724633809322972e-12" sigma-stand="5.02064834857988e-11" sigma-total="5.034445233611484e-11" unit="rad/s per reading unit">
            <stand-contributions>1.8983436257365398e-34 4.89668186431764e-34 4.995730689423614e-11 3.4624091237490144e-35 0.0 2.7806687479776024e-14 1.932748756764629e-14 4.9957306894236135e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-6.246991435247922e-07" sigma-noise="6.161344534309895e-08" sigma-stand="6.358465923030724e-11" sigma-total="6.161347815255954e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.2728803843806384e-12 8.421833149199674e-12 5.516598439952848e-11 2.026788256105365e-11 1.4169020791975364e-14 1.592155954238502e-11 1.524661850116814e-11 5.516598439952847e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="4.694014733439431e-07" sigma-noise="6.161344534274771e-08" sigma-stand="5.279879608595231e-11" sigma-total="6.161346796534526e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>9.564474899830946e-13 3.4722535118329884e-28 4.694014733439421e-12 6.964840076298497e-28 1.5200910166391372e-11 3.4794997870120805e-11 3.637010334870582e-11 4.69401473343942e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="2.8114446108540254e-07" sigma-noise="6.161344534211393e-08" sigma-stand="5.265759278580376e-11" sigma-total="6.16134678438711e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>5.728569878832754e-13 6.655701888630395e-28 2.811444610854014e-12 3.493993407628887e-28 1.5200907071599187e-11 3.4795603227283325e-11 3.6369067490233266e-11 2.8114446108540135e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5704201472985444" sigma-noise="7.455634793723494e-07" sigma-stand="7.272205255049279e-06" sigma-total="7.310323807694168e-06" unit="rad">
            <stand-contributions>8.306355763235757e-30 5.24279967746817e-32 2.998354621767885e-25 2.9608872338554178e-31 0.0 3.935841942954408e-09 7.272204189976692e-06 2.9983546217678845e-26</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5713375382081236" sigma-noise="7.455633701809298e-07" sigma-stand="7.272202574425987e-06" sigma-total="7.310321129912386e-06" unit="rad">
            <stand-contributions>2.4946929186971878e-29 3.618543473526427e-32 6.126523732784319e-22 5.066281596846043e-31 0.0 7.2722025744256855e-06 2.0938394265448684e-12 6.12110272192189e-23</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.6327083333333335 -0.03404291701660015 -0.09118636998008417 -0.10205720783405174 141292.2517159537 141401.8617252611 -39.3092815069095</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="3.1652042929843816e-06" sigma-noise="3.5310030880335115e-07" sigma-stand="1.7097206526970844e-10" sigma-total="3.531003501959026e-07" unit="rad/s">
            <stand-contributions>4.000406577004969e-28 4.0374773118802555e-27 3.16520429298438e-11 3.633227567284039e-27 7.033584316001257e-11 1.191662547588962e-10 9.524625796559363e-11 3.16520429298438e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="5.002627792665468e-06" sigma-noise="3.771834886775077e-12" sigma-stand="5.346525244225789e-11" sigma-total="5.359813389594321e-11" unit="rad/s per reading unit">
            <stand-contributions>3.457026945095698e-34 4.18884056180019e-34 5.002627792665466e-11 3.653948890667807e-33 0.0 1.8190063206660253e-11 7.157179833475113e-15 5.002627792665466e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="4.4296301628571673e-07" sigma-noise="6.230822992122233e-08" sigma-stand="7.769408222870174e-11" sigma-total="6.230827836079504e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>9.025767688022988e-13 8.421833149199675e-12 6.584260599763356e-11 2.026788256105365e-11 1.0748665083221357e-11 3.055674691434406e-11 1.1224597817798163e-11 6.584260599763355e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="2.183647156204765e-07" sigma-noise="6.230822994260589e-08" sigma-stand="5.170493003679147e-11" sigma-total="6.230825139562527e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>4.4493764083915347e-13 2.055090566315828e-28 2.1836471562047737e-12 1.4436814942188793e-27 1.3165239928557257e-11 3.7764410427493565e-11 3.26942133295905e-11 2.1836471562047735e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-5.038473073271917e-07" sigma-noise="6.230822991195362e-08" sigma-stand="4.9190680131083414e-11" sigma-total="6.23082493293134e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.0266339579099046e-12 2.972941202083667e-28 5.038473073271897e-12 4.935878049526595e-29 1.3163514082474509e-11 3.653461109768444e-11 2.974849660734626e-11 5.038473073271897e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.1418706504988485" sigma-noise="1.0658624090162365e-06" sigma-stand="1.0280465345500814e-05" sigma-total="1.033557112089105e-05" unit="rad">
            <stand-contributions>5.048450382215945e-29 2.7967355132642825e-32 6.123267503944573e-22 2.6080813929017894e-31 0.0 7.266567768054046e-06 7.272204658308319e-06 6.12071262367221e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.7857859163092091" sigma-noise="7.539707216085709e-07" sigma-stand="3.633283213577766e-06" sigma-total="3.7106897955917747e-06" unit="rad">
            <stand-contributions>4.3578239599627067e-29 2.229011598823071e-29 1.8384930541633643e-21 1.5008329295109773e-27 0.0 3.6332829323328703e-06 1.4295749846519783e-09 1.8384930209451188e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>1.5897916666666667 -0.002130969322669293 -0.15336578493846342 0.09024176608032204 47.00442300540264 -99.36838871942487 200244.92371127816</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-7.939234601612462e-06" sigma-noise="3.1220274242974137e-07" sigma-stand="1.9295601440896617e-10" sigma-total="3.1220280205769285e-07" unit="rad/s">
            <stand-contributions>1.0509153723455957e-28 1.856737522113196e-27 7.939234601612456e-11 5.2581509815192894e-27 7.033584316001257e-11 1.078900105742854e-10 1.1949251955599718e-10 7.939234601612456e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="4.993883644049249e-06" sigma-noise="3.329135845961711e-12" sigma-stand="5.0187917408373313e-11" sigma-total="5.0298212684652803e-11" unit="rad/s per reading unit">
            <stand-contributions>6.465331746697999e-35 2.267275571378491e-33 4.993883644049246e-11 3.7656698427090657e-35 0.0 1.2055817242446581e-14 2.5486592776457467e-14 4.9938836440492455e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-4.510343749628146e-07" sigma-noise="5.5091428001578245e-08" sigma-stand="6.528102770520002e-11" sigma-total="5.5091466679202305e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>9.190228840913463e-13 8.421833149199674e-12 5.6902632085148246e-11 2.026788256105365e-11 1.1801011718819659e-14 1.5201193139385963e-11 1.666399088931805e-11 5.690263208514824e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-5.338086784575617e-07" sigma-noise="5.509142800035831e-08" sigma-stand="5.426793917861559e-11" sigma-total="5.509145472873163e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.0876829316379802e-12 3.6918088752249296e-28 5.338086784575616e-12 1.7620884138878797e-28 1.5200908745077086e-11 3.583686186420895e-11 3.7412534682359226e-11 5.338086784575615e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="5.490082025051003e-07" sigma-noise="5.509142800043295e-08" sigma-stand="5.4285849987315996e-11" sigma-total="5.509145474645225e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.1186533214849553e-12 8.163317120021406e-28 5.490082025050989e-12 1.1555219132629882e-27 1.5200910515729194e-11 3.583837029963512e-11 3.7413944548824655e-11 5.490082025050988e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5703000925896977" sigma-noise="6.666426723111583e-07" sigma-stand="7.272203628811402e-06" sigma-total="7.302695260754339e-06" unit="rad">
            <stand-contributions>5.674937900362512e-29 9.849226293270529e-32 9.977393311689215e-25 3.1691017837970316e-31 0.0 1.7070384193027878e-09 7.272203428460837e-06 9.977393311689215e-26</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="1.5705615921734966" sigma-noise="6.666426539450384e-07" sigma-stand="7.272203923144056e-06" sigma-total="7.302695552181447e-06" unit="rad">
            <stand-contributions>1.2386950760174322e-30 7.367491294184681e-32 6.121900966689374e-22 1.4515124024751242e-31 0.0 7.272203923143957e-06 1.1979826208356721e-12 6.12325621940498e-23</stand-contributions>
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
      <canonical-check name="D± +x" channel="G1" value="31.277083333331394" unit="reading units"/>
      <canonical-check name="D± +y" channel="G1" value="31.12625000000582" unit="reading units"/>
      <canonical-check name="D± +z" channel="G1" value="0.8258333333333285" unit="reading units"/>
      <canonical-check name="D± -x" channel="G1" value="31.22708333331393" unit="reading units"/>
      <canonical-check name="D± -y" channel="G1" value="30.80208333331975" unit="reading units"/>
      <canonical-check name="D± -z" channel="G1" value="-0.38458333333333306" unit="reading units"/>
      <canonical-check name="D± +x" channel="G2" value="0.16083333333332828" unit="reading units"/>
      <canonical-check name="D± +y" channel="G2" value="0.6891666666666716" unit="reading units"/>
      <canonical-check name="D± +z" channel="G2" value="-51.295" unit="reading units"/>
      <canonical-check name="D± -x" channel="G2" value="0.22624999999998854" unit="reading units"/>
      <canonical-check name="D± -y" channel="G2" value="0.357916666666674" unit="reading units"/>
      <canonical-check name="D± -z" channel="G2" value="-50.39958333332557" unit="reading units"/>
      <canonical-check name="D± +x" channel="G3" value="20.56250000001164" unit="reading units"/>
      <canonical-check name="D± +y" channel="G3" value="21.260416666662785" unit="reading units"/>
      <canonical-check name="D± +z" channel="G3" value="-0.66083333333333" unit="reading units"/>
      <canonical-check name="D± -x" channel="G3" value="20.581666666662787" unit="reading units"/>
      <canonical-check name="D± -y" channel="G3" value="21.464583333331394" unit="reading units"/>
      <canonical-check name="D± -z" channel="G3" value="-0.18708333333332883" unit="reading units"/>
      <canonical-check name="D± +x" channel="G4" value="-0.4270833333333357" unit="reading units"/>
      <canonical-check name="D± +y" channel="G4" value="-1.2983333333333316" unit="reading units"/>
      <canonical-check name="D± +z" channel="G4" value="-37.68541666668025" unit="reading units"/>
      <canonical-check name="D± -x" channel="G4" value="-0.554583333333333" unit="reading units"/>
      <canonical-check name="D± -y" channel="G4" value="0.1337499999999916" unit="reading units"/>
      <canonical-check name="D± -z" channel="G4" value="-38.207083333343036" unit="reading units"/>
    </checks>
    <table>
      <normalised-error channel="G1" parameter="mu" value="0.028500386734308585"/>
      <normalised-error channel="G1" parameter="beta" value="0.9993754507856031"/>
      <normalised-error channel="G1" parameter="tau" value="0.0050291947376508595"/>
      <normalised-error channel="G1" parameter="rho" value="0.005029191552674538"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.00502919180310544"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.9640387317625894"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.34498619475630604"/>
      <normalised-error channel="G2" parameter="mu" value="0.03258942947310103"/>
      <normalised-error channel="G2" parameter="beta" value="0.9405916623740647"/>
      <normalised-error channel="G2" parameter="tau" value="0.005750746822775308"/>
      <normalised-error channel="G2" parameter="rho" value="0.005750745871942927"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.005750745860605032"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.6823153418877314"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.6823150919546723"/>
      <normalised-error channel="G3" parameter="mu" value="0.03295692400260285"/>
      <normalised-error channel="G3" parameter="beta" value="1.0"/>
      <normalised-error channel="G3" parameter="tau" value="0.005815596596068101"/>
      <normalised-error channel="G3" parameter="rho" value="0.005815594079250855"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.005815593886389864"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.9646793943017045"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.34634041434029456"/>
      <normalised-error channel="G4" parameter="mu" value="0.029139716273593318"/>
      <normalised-error channel="G4" parameter="beta" value="0.9400753303509882"/>
      <normalised-error channel="G4" parameter="tau" value="0.005142009288665572"/>
      <normalised-error channel="G4" parameter="rho" value="0.005142008173258142"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.005142008174912112"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.6816033249168993"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.6816033521174983"/>
    </table>
  </canonical>
  <noise>
    <channels>
      <noise-channel channel="G1" averaging-time="10.0" budget-value="0.2992146101472991">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.471913094946601 3.181850352183945 2.218844298368853 1.5996749052659032 1.0863259544268313 0.6937203105049927</sigma-of-mean>
        <allan-deviation>4.49608924286294 3.1705773610760097 2.1880039761017893 1.574200657668524 1.0801414427026463 0.7480365253682477</allan-deviation>
      </noise-channel>
      <noise-channel channel="G2" averaging-time="10.0" budget-value="0.34240080823206037">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.4358986048668285 3.1511060076543034 2.292002961329812 1.6298032025938118 1.1127624696837477 0.7596719708178911</sigma-of-mean>
        <allan-deviation>4.393306326080916 3.149150978912221 2.2105459498530466 1.5403634420858325 1.1329367803787966 0.8560020205801511</allan-deviation>
      </noise-channel>
      <noise-channel channel="G3" averaging-time="10.0" budget-value="0.3457845038304513">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.4045518223452955 3.1716505369699037 2.244347684584099 1.561299269198755 1.1995613836321086 0.8065606281140829</sigma-of-mean>
        <allan-deviation>4.397913661014881 3.1216352406622168 2.1845343728125144 1.5104715882590396 1.2489421687140416 0.8644612595761283</allan-deviation>
      </noise-channel>
      <noise-channel channel="G4" averaging-time="10.0" budget-value="0.3062696168549336">
        <taus>0.05 0.1 0.2 0.4 0.8 1.6</taus>
        <sigma-of-mean>4.329685316689331 3.065437370464182 2.1881563472655485 1.5662542729511209 1.1254539311087883 0.8054672966413197</sigma-of-mean>
        <allan-deviation>4.439713197342664 3.017608705640698 2.0956592631686455 1.5152025887074871 1.0585493591162791 0.765674042137334</allan-deviation>
      </noise-channel>
    </channels>
  </noise>
  <budget monte-carlo-runs="0">
    <entries>
      <budget-entry position="S01" channel="G1" sigma-stand="0.0001404577513176623" sigma-channel="0.04203414150656694" sigma-noise="0.2992146101472991" total="0.302152729105951">
        <stand>6.140865228479105e-07 1.169393969099274e-05 0.0 2.811687427398163e-05 8.435321005274982e-05 6.76000581812959e-05 8.435321005274982e-05 0.0</stand>
        <channel-parameters>0.022720324809355083 7.741698034382347e-05 0.024864930946610873 0.01824548300863117 0.01730529695556128 8.636441784231408e-05 8.183295087097656e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.0001685437526864733" sigma-channel="0.04148920252354641" sigma-noise="0.34240080823206037" total="0.3449053432624734">
        <stand>2.1377668898122078e-06 1.1248383605898638e-05 0.0 5.848534065080949e-05 4.4863600899463005e-08 0.0001576558317731756 4.4863600899463005e-08 0.0</stand>
        <channel-parameters>0.02251513997144497 0.00010603866129802012 1.9155946614100794e-05 0.024632636865341156 0.024650264168757024 4.514516066807467e-08 9.200231954631564e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.0001417455791943313" sigma-channel="0.041677178850325826" sigma-noise="0.3457845038304513" total="0.34828713788769555">
        <stand>9.975500134728253e-07 1.1681803158391762e-05 0.0 2.8129985829715554e-05 8.44208083604761e-05 7.006645216380803e-05 8.44208083604761e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 8.675206452794505e-05 0.024651215762600636 0.01716949821814811 0.01808707679750411 9.030568311612817e-05 4.884006432381232e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.00017602043766994264" sigma-channel="0.0415318887284185" sigma-noise="0.3062696168549336" total="0.3090728182370815">
        <stand>4.901649370309529e-09 1.1262019248551774e-05 0.0 5.845849535956766e-05 5.920332589242693e-08 0.00016564709078690474 5.920332589242693e-08 0.0</stand>
        <channel-parameters>0.02253782996991481 0.00010049151091330802 8.546310873089218e-06 0.024658318170654826 0.024675734049907635 5.957611359129674e-08 9.656139593168269e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="7.154421960772246e-05" sigma-channel="0.042034116131951786" sigma-noise="0.2992146101472991" total="0.30215270139975575">
        <stand>6.140865228479105e-07 3.737183976436973e-06 0.0 6.943979692822167e-05 3.5753949098070385e-08 1.6803087776486883e-05 3.5753949098070385e-08 0.0</stand>
        <channel-parameters>0.022720324809355083 1.8947163911755405e-05 0.024864930946610873 0.01824548300863117 0.01730529695556128 3.660641957179338e-08 0.00013287828008556448</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.00023097530846522116" sigma-channel="0.04148924590188118" sigma-noise="0.34240080823206037" total="0.3449053846391327">
        <stand>2.1377668898122078e-06 1.3118230809032522e-08 0.0 5.782416790528788e-10 0.00011939407699220463 0.00015759166113492673 0.00011939407699220463 0.0</stand>
        <channel-parameters>0.02251513997144497 2.0399162945658037e-05 1.9155946614100794e-05 0.024632636865341156 0.024650264168757024 0.00012014338306700816 9.196485796560208e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="2.767351794477362e-05" sigma-channel="0.04167722635256153" sigma-noise="0.3457845038304513" total="0.34828711582764244">
        <stand>9.975500134728253e-07 1.9643758545492977e-05 0.0 1.3219941004887847e-05 2.330311541788055e-08 1.4289272667760527e-05 2.330311541788055e-08 0.0</stand>
        <channel-parameters>0.022524491466334312 0.0001472418546686323 0.024651215762600636 0.01716949821814811 0.01808707679750411 2.4927548046684133e-08 1.859422495651819e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.0002365635382335414" sigma-channel="0.04153194364500781" sigma-noise="0.3062696168549336" total="0.3090728660262941">
        <stand>4.901649370309529e-09 1.620167738758135e-09 0.0 3.852492134335309e-08 0.00011940240833227144 0.0001656756948971652 0.00011940240833227144 0.0</stand>
        <channel-parameters>0.02253782996991481 1.4827768871211718e-05 8.546310873089218e-06 0.024658318170654826 0.024675734049907635 0.00012015425374586493 9.657807952719707e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.0001593835826523427" sigma-channel="0.04203414149957556" sigma-noise="0.2992146101472991" total="0.30215273849550484">
        <stand>6.140865228479105e-07 1.1687197448279635e-05 0.0 2.8151889697873573e-05 8.435321005274982e-05 0.00010120623373426968 8.435321005274982e-05 0.0</stand>
        <channel-parameters>0.022720324809355083 7.736743531467868e-05 0.024864930946610873 0.01824548300863117 0.01730529695556128 8.636441784231408e-05 8.18762046808561e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.00016841004584490903" sigma-channel="0.04148911804289977" sigma-noise="0.34240080823206037" total="0.3449053330348625">
        <stand>2.1377668898122078e-06 1.1266159987053469e-05 0.0 5.8442560225310214e-05 4.4863600899448374e-08 0.0001575274904966778 4.4863600899448374e-08 0.0</stand>
        <channel-parameters>0.02251513997144497 6.517599966735085e-05 1.9155946614100794e-05 0.024632636865341156 0.024650264168757024 4.514516066805995e-08 9.192742452749255e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00015783585235827573" sigma-channel="0.04167717890027286" sigma-noise="0.3457845038304513" total="0.3482871448137485">
        <stand>9.975500134728253e-07 1.168619750542425e-05 0.0 2.8107164057996802e-05 8.44208083604761e-05 9.864499749932908e-05 8.44208083604761e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 8.678544993603606e-05 0.024651215762600636 0.01716949821814811 0.01808707679750411 9.030568311612817e-05 4.882337109859228e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00017608010105692466" sigma-channel="0.04153182749363653" sigma-noise="0.3062696168549336" total="0.30907281004260306">
        <stand>4.901649370309529e-09 1.1254095413282868e-05 0.0 5.847756476640796e-05 5.920332589241231e-08 0.00016570429900742567 5.920332589241231e-08 0.0</stand>
        <channel-parameters>0.02253782996991481 7.075106592131902e-05 8.546310873089218e-06 0.024658318170654826 0.024675734049907635 5.9576113591282026e-08 9.659474658644798e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="2.9018690921076746e-05" sigma-channel="0.0420341326265205" sigma-noise="0.2992146101472991" total="0.3021526966177011">
        <stand>6.140865228479105e-07 1.96439531628354e-05 0.0 1.317103295636647e-05 3.5753949098080715e-08 1.6803087776486903e-05 3.5753949098080715e-08 0.0</stand>
        <channel-parameters>0.022720324809355083 0.00013583725174674675 0.024864930946610873 0.01824548300863117 0.01730529695556128 3.660641957180396e-08 3.083087546626816e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.00023097531220858672" sigma-channel="0.04148924593362562" sigma-noise="0.34240080823206037" total="0.3449053846429538">
        <stand>2.1377668898122078e-06 4.65815034579995e-09 0.0 4.3358667178318654e-08 0.00011939407699220463 0.00015759166113492673 0.00011939407699220463 0.0</stand>
        <channel-parameters>0.02251513997144497 2.0463498685011227e-05 1.9155946614100794e-05 0.024632636865341156 0.024650264168757024 0.00012014338306700816 9.196488610820611e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="7.101645555849843e-05" sigma-channel="0.04167704540793948" sigma-noise="0.3457845038304513" total="0.34828710031602345">
        <stand>9.975500134728253e-07 3.7242421183230333e-06 0.0 6.945709089260022e-05 2.3303115417890888e-08 1.4289272667760546e-05 2.3303115417890888e-08 0.0</stand>
        <channel-parameters>0.022524491466334312 2.6295659795348793e-05 0.024651215762600636 0.01716949821814811 0.01808707679750411 2.4927548046695194e-08 7.90692104658864e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.00023656353608361274" sigma-channel="0.04153194367536981" sigma-noise="0.3062696168549336" total="0.3090728660303724">
        <stand>4.901649370309529e-09 9.544003007664203e-09 0.0 1.9455514503029607e-08 0.00011940240833227144 0.0001656756948971652 0.00011940240833227144 0.0</stand>
        <channel-parameters>0.02253782996991481 1.4912676120777276e-05 8.546310873089218e-06 0.024658318170654826 0.024675734049907635 0.00012015425374586493 9.65780629909336e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0001404577513176623" sigma-channel="0.04203419041018506" sigma-noise="0.2992146101472991" total="0.3021527359092083">
        <stand>6.1408652284791e-07 1.169393969099274e-05 0.0 2.8116874273981623e-05 8.435321005274982e-05 6.76000581812959e-05 8.435321005274981e-05 0.0</stand>
        <channel-parameters>0.022720324809355083 0.00010052181079551957 0.024864930946610873 0.018245483008631172 0.017305296955561277 8.636441784231407e-05 8.183295087097656e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00016854375268647332" sigma-channel="0.04148915807188768" sigma-noise="0.34240080823206037" total="0.34490533791531675">
        <stand>2.137766889812208e-06 1.1248383605898634e-05 0.0 5.8485340650809495e-05 4.4863600899463005e-08 0.00015765583177317563 4.486360089946274e-08 0.0</stand>
        <channel-parameters>0.02251513997144497 8.692336810343759e-05 1.9155946614105155e-05 0.024632636865341156 0.024650264168757024 4.51451606680744e-08 9.200231954631565e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.0001417455791943313" sigma-channel="0.04167721082407268" sigma-noise="0.3457845038304513" total="0.34828714171378017">
        <stand>9.97550013472825e-07 1.1681803158391765e-05 0.0 2.812998582971555e-05 8.44208083604761e-05 7.006645216380801e-05 8.44208083604761e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 0.00010095084375271884 0.024651215762600636 0.017169498218148106 0.018087076797504112 9.030568311612817e-05 4.884006432381232e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.00017602043766994267" sigma-channel="0.04153182760437237" sigma-noise="0.3062696168549336" total="0.3090728100234985">
        <stand>4.901649370309695e-09 1.1262019248551773e-05 0.0 5.845849535956766e-05 5.920332589242693e-08 0.00016564709078690476 5.9203325892429405e-08 0.0</stand>
        <channel-parameters>0.02253782996991481 7.08615081455063e-05 8.546310873084849e-06 0.024658318170654826 0.024675734049907635 5.957611359129923e-08 9.65613959316827e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="2.9018690921076742e-05" sigma-channel="0.042034213641870904" sigma-noise="0.2992146101472991" total="0.3021527078882052">
        <stand>6.1408652284791e-07 1.96439531628354e-05 0.0 1.317103295636647e-05 3.575394909807039e-08 1.6803087776486896e-05 3.575394909807663e-08 0.0</stand>
        <channel-parameters>0.022720324809355083 0.00015894208219844282 0.024864930946610873 0.018245483008631172 0.017305296955561277 3.660641957179978e-08 3.083087546626816e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.00023097531220858672" sigma-channel="0.04148924090898446" sigma-noise="0.34240080823206037" total="0.3449053840385313">
        <stand>2.137766889812208e-06 4.658150345799218e-09 0.0 4.3358667178337845e-08 0.00011939407699220463 0.00015759166113492673 0.00011939407699220463 0.0</stand>
        <channel-parameters>0.02251513997144497 1.3482054904287171e-06 1.9155946614105155e-05 0.024632636865341156 0.024650264168757024 0.00012014338306700816 9.196488610820611e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="7.101645555849843e-05" sigma-channel="0.04167705678515839" sigma-noise="0.3457845038304513" total="0.3482871016774547">
        <stand>9.97550013472825e-07 3.7242421183230333e-06 0.0 6.945709089260022e-05 2.3303115417859882e-08 1.4289272667760542e-05 2.3303115417886895e-08 0.0</stand>
        <channel-parameters>0.022524491466334312 4.0494439020122585e-05 0.024651215762600636 0.017169498218148106 0.018087076797504112 2.4927548046690922e-08 7.90692104658864e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.00023656353608361274" sigma-channel="0.04153194360568603" sigma-noise="0.3062696168549336" total="0.3090728660210086">
        <stand>4.901649370309695e-09 9.544003007664934e-09 0.0 1.9455514503048797e-08 0.00011940240833227144 0.0001656756948971652 0.00011940240833227144 0.0</stand>
        <channel-parameters>0.02253782996991481 1.4717326647024433e-05 8.546310873084849e-06 0.024658318170654826 0.024675734049907635 0.00012015425374586493 9.65780629909336e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.0001593835826523427" sigma-channel="0.04203419037596039" sigma-noise="0.2992146101472991" total="0.30215274529497343">
        <stand>6.1408652284791e-07 1.1687197448279635e-05 0.0 2.8151889697873563e-05 8.435321005274982e-05 0.00010120623373426968 8.435321005274984e-05 0.0</stand>
        <channel-parameters>0.022720324809355083 0.00010047226576637478 0.024864930946610873 0.018245483008631172 0.017305296955561277 8.63644178423141e-05 8.187620468085606e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.000168410045844909" sigma-channel="0.04148915247493965" sigma-noise="0.34240080823206037" total="0.3449053371767397">
        <stand>2.137766889812208e-06 1.1266159987053472e-05 0.0 5.844256022531021e-05 4.486360089947762e-08 0.00015752749049667778 4.486360089947788e-08 0.0</stand>
        <channel-parameters>0.02251513997144497 8.429129286193338e-05 1.9155946614105155e-05 0.024632636865341156 0.024650264168757024 4.514516066808964e-08 9.192742452749254e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00015783585235827575" sigma-channel="0.04167721088539356" sigma-noise="0.3457845038304513" total="0.3482871486411941">
        <stand>9.97550013472825e-07 1.168619750542425e-05 0.0 2.8107164057996823e-05 8.44208083604761e-05 9.864499749932911e-05 8.442080836047613e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 0.0001009842291608098 0.024651215762600636 0.017169498218148106 0.018087076797504112 9.03056831161282e-05 4.882337109859229e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00017608010105692464" sigma-channel="0.041531888538890276" sigma-noise="0.3062696168549336" total="0.3090728182455983">
        <stand>4.901649370309695e-09 1.125409541328287e-05 0.0 5.847756476640796e-05 5.920332589244156e-08 0.00016570429900742564 5.920332589243908e-08 0.0</stand>
        <channel-parameters>0.02253782996991481 0.00010038106868912076 8.546310873084849e-06 0.024658318170654826 0.024675734049907635 5.957611359130898e-08 9.659474658644797e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="7.154421960772246e-05" sigma-channel="0.042034132896607" sigma-noise="0.2992146101472991" total="0.30215270373197917">
        <stand>6.1408652284791e-07 3.737183976436973e-06 0.0 6.943979692822167e-05 3.5753949098060055e-08 1.6803087776486917e-05 3.575394909803314e-08 0.0</stand>
        <channel-parameters>0.022720324809355083 4.205199436345147e-05 0.024864930946610873 0.018245483008631172 0.017305296955561277 3.660641957175525e-08 0.00013287828008556448</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.00023097530846522116" sigma-channel="0.04148924090688136" sigma-noise="0.34240080823206037" total="0.3449053840382758">
        <stand>2.137766889812208e-06 1.3118230809037303e-08 0.0 5.782416790623263e-10 0.00011939407699220463 0.00015759166113492673 0.00011939407699220463 0.0</stand>
        <channel-parameters>0.02251513997144497 1.2838697510754888e-06 1.9155946614105155e-05 0.024632636865341156 0.024650264168757024 0.00012014338306700816 9.196485796560208e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="2.767351794477364e-05" sigma-channel="0.04167727893417653" sigma-noise="0.3457845038304513" total="0.34828712211974205">
        <stand>9.97550013472825e-07 1.9643758545492977e-05 0.0 1.3219941004887847e-05 2.3303115417849543e-08 1.428927266776056e-05 2.3303115417843186e-08 0.0</stand>
        <channel-parameters>0.022524491466334312 0.0001614406338934061 0.024651215762600636 0.017169498218148106 0.018087076797504112 2.4927548046644167e-08 1.859422495651819e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.0002365635382335414" sigma-channel="0.04153194363589914" sigma-noise="0.3062696168549336" total="0.3090728660250701">
        <stand>4.901649370309695e-09 1.6201677387629175e-09 0.0 3.852492134336255e-08 0.00011940240833227144 0.0001656756948971652 0.00011940240833227144 0.0</stand>
        <channel-parameters>0.02253782996991481 1.4802233896590033e-05 8.546310873084849e-06 0.024658318170654826 0.024675734049907635 0.00012015425374586493 9.657807952719707e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.27544343445149e-05" sigma-channel="0.042033965047729466" sigma-noise="0.2992146101472991" total="0.30215267651679717">
        <stand>1.6082905717150132e-06 1.9641744897382116e-05 0.0 1.3212130478375954e-05 3.5753949098070385e-08 4.4019770250263676e-05 1.6803087776486893e-05 0.0</stand>
        <channel-parameters>0.022720324809355083 0.0001638428642958023 0.024850219968526925 0.018245340697067392 0.0173259146932637 1.7203718659457073e-05 2.661098534010502e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0001982896475968916" sigma-channel="0.04148932725875761" sigma-noise="0.34240080823206037" total="0.3449053740856132">
        <stand>2.826933911628464e-07 1.6356147413176735e-10 0.0 4.637710591375051e-08 0.00011939407699220463 1.5120350445584216e-05 0.00015759166113492673 0.0</stand>
        <channel-parameters>0.02251513997144497 8.10955358230494e-06 1.3392491756319772e-05 0.024632643658979346 0.024650261010533567 0.000158580691679838 6.967046270426724e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.00022686459732366773" sigma-channel="0.04167710380183031" sigma-noise="0.3457845038304513" total="0.3482871739500687">
        <stand>1.711641464099351e-06 3.739393262409104e-06 0.0 6.944691581285404e-05 2.330311541788055e-08 0.00021546130689297998 1.4289272667760524e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 3.0062055463378757e-05 0.024670235077731827 0.017149560306793977 0.018080189317163577 1.528536097385761e-05 7.723257566219391e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.00020423862015159157" sigma-channel="0.04153205828424985" sigma-noise="0.3062696168549336" total="0.3090728583800398">
        <stand>2.83592976900743e-06 1.0897161436114697e-08 0.0 5.727806737985668e-09 0.00011940240833227144 1.780478618633104e-08 0.0001656756948971652 0.0</stand>
        <channel-parameters>0.02253782996991481 2.9248011933237437e-05 1.7688717572054166e-05 0.02465831291817356 0.024675734655750767 0.00016671891096870132 6.960797185696278e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.0001705735270069583" sigma-channel="0.04203389447440914" sigma-noise="0.2992146101472991" total="0.30215271024039164">
        <stand>1.6082905717150132e-06 1.1687023134562877e-05 0.0 2.8100228972303962e-05 8.44031459577828e-05 0.00012837298030301348 6.755012227626292e-05 0.0</stand>
        <channel-parameters>0.022720324809355083 0.00010538799425506923 0.024850219968526925 0.018245340697067392 0.0173259146932637 6.916069918285699e-05 7.762613627784314e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.00016909823298370596" sigma-channel="0.041489340261928055" sigma-noise="0.34240080823206037" total="0.3449053601026673">
        <stand>2.826933911628464e-07 1.126348579474169e-05 0.0 5.8448995904426696e-05 6.417063824891672e-08 1.5165214046483672e-05 0.00015754679753402726 0.0</stand>
        <channel-parameters>0.02251513997144497 7.754378820323787e-05 1.3392491756319772e-05 0.024632643658979346 0.024650261010533567 0.00015853554651916994 3.4122089673013845e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00018698160618603604" sigma-channel="0.04167727710470279" sigma-noise="0.3457845038304513" total="0.34828717099292444">
        <stand>1.711641464099351e-06 1.1695212139284323e-05 0.0 2.8128858567632658e-05 8.435572483156853e-05 0.00013104049853250387 9.871008102823662e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 9.050522436622687e-05 0.024670235077731827 0.017149560306793977 0.018080189317163577 0.00010559104408998577 4.69800978821095e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00017601137277364152" sigma-channel="0.04153202764594332" sigma-noise="0.3062696168549336" total="0.309072836899095">
        <stand>2.83592976900743e-06 1.1266257505603251e-05 0.0 5.8448295621023666e-05 2.860411026046719e-08 7.700811207875066e-08 0.00016561649157127278 0.0</stand>
        <channel-parameters>0.02253782996991481 5.635276499851443e-05 1.7688717572054166e-05 0.02465831291817356 0.024675734655750767 0.00016665933485511005 1.669758688344649e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0002244420040231" sigma-channel="0.04203386016688467" sigma-noise="0.2992146101472991" total="0.3021527406798465">
        <stand>1.6082905717150132e-06 3.7255591290305354e-06 0.0 6.944760384687584e-05 3.575394909808072e-08 0.00021272619035576335 1.6803087776486883e-05 0.0</stand>
        <channel-parameters>0.022720324809355083 4.68835791851913e-05 0.024850219968526925 0.018245340697067392 0.0173259146932637 1.7203718659457063e-05 0.0001285980334057018</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.00019829650546414467" sigma-channel="0.04148932725204169" sigma-noise="0.34240080823206037" total="0.3449053740887481">
        <stand>2.826933911628464e-07 1.2264435057141469e-08 0.0 1.6468038647453884e-08 0.00011939407699220463 1.5210077647383127e-05 0.00015759166113492673 0.0</stand>
        <channel-parameters>0.02251513997144497 8.017530976590278e-06 1.3392491756319772e-05 0.024632643658979346 0.024650261010533567 0.000158580691679838 6.96771135437443e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.4220410344098245e-05" sigma-channel="0.041677297984697756" sigma-noise="0.3457845038304513" total="0.3482871275204261">
        <stand>1.711641464099351e-06 1.9646636669127057e-05 0.0 1.3166376905869984e-05 2.330311541787022e-08 4.661969017202775e-05 1.4289272667760534e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 0.000150915007860984 0.024670235077731827 0.017149560306793977 0.018080189317163577 1.528536097385762e-05 1.671092687680505e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.00020423866728697826" sigma-channel="0.04153205831323423" sigma-noise="0.3062696168549336" total="0.3090728583839657">
        <stand>2.83592976900743e-06 5.503187935746292e-09 0.0 3.374107719028692e-08 0.00011940240833227144 1.3621143797117028e-07 0.0001656756948971652 0.0</stand>
        <channel-parameters>0.02253782996991481 2.9289034904360713e-05 1.7688717572054166e-05 0.02465831291817356 0.024675734655750767 0.00016671891096870132 6.960801637596442e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.0001864583525816829" sigma-channel="0.04203396496511507" sigma-noise="0.2992146101472991" total="0.30215272943166666">
        <stand>1.6082905717150132e-06 1.1680280891849771e-05 0.0 2.813524439619592e-05 8.44031459577828e-05 0.0001283729803030135 0.00010115629782923673 0.0</stand>
        <channel-parameters>0.022720324809355083 0.0001053384492259244 0.024850219968526925 0.018245340697067392 0.0173259146932637 0.00010356813650177116 7.758288246796364e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.00016919134230082694" sigma-channel="0.04148937388296503" sigma-noise="0.34240080823206037" total="0.34490536419267087">
        <stand>2.826933911628464e-07 1.1251057798210418e-05 0.0 5.8478904971693006e-05 6.417063824893133e-08 1.5165214046483672e-05 0.00015763652473582617 0.0</stand>
        <channel-parameters>0.02251513997144497 9.367087276213312e-05 1.3392491756319772e-05 0.024632643658979346 0.024650261010533567 0.00015862583684050606 4.077292915007891e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00017360315351170144" sigma-channel="0.04167721077318049" sigma-noise="0.3457845038304513" total="0.3482871561300508">
        <stand>1.711641464099351e-06 1.1690817792251838e-05 0.0 2.8151680339351403e-05 8.435572483156853e-05 0.00013104049853250385 7.013153569271559e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 9.04718389581359e-05 0.024670235077731827 0.017149560306793977 0.018080189317163577 7.502032214227058e-05 4.696340465688946e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.0001761348449851102" sigma-channel="0.041532148802439765" sigma-noise="0.3062696168549336" total="0.3090728532500055">
        <stand>2.83592976900743e-06 1.1249857156231391e-05 0.0 5.848776450495195e-05 2.8604110260452567e-08 7.700811207875067e-08 0.00016573489822305766 0.0</stand>
        <channel-parameters>0.02253782996991481 0.00011488981183611262 1.7688717572054166e-05 0.02465831291817356 0.024675734655750767 0.00016677848708229265 1.6653067881826495e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.00022444200402309996" sigma-channel="0.042033840746333276" sigma-noise="0.2992146101472991" total="0.3021527379781647">
        <stand>1.6082905717150135e-06 3.7255591290305354e-06 0.0 6.944760384687582e-05 3.575394909806005e-08 0.00021272619035576332 1.680308777648688e-05 0.0</stand>
        <channel-parameters>0.022720324809355083 2.377874873349524e-05 0.024850219968526925 0.018245340697067392 0.0173259146932637 1.720371865945706e-05 0.00012859803340570177</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.00019829650546414467" sigma-channel="0.041489327961616015" sigma-noise="0.34240080823206037" total="0.34490537417410416">
        <stand>2.826933911628463e-07 1.2264435057142114e-08 0.0 1.6468038647441857e-08 0.00011939407699220463 1.5210077647383142e-05 0.00015759166113492673 0.0</stand>
        <channel-parameters>0.02251513997144497 1.1097762217992242e-05 1.3392491756324134e-05 0.024632643658979346 0.024650261010533567 0.000158580691679838 6.967711354374429e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.422041034409827e-05" sigma-channel="0.04167735181760448" sigma-noise="0.3457845038304513" total="0.3482871339622706">
        <stand>1.7116414640993505e-06 1.9646636669127057e-05 0.0 1.3166376905869995e-05 2.3303115417870212e-08 4.661969017202778e-05 1.4289272667760539e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 0.00016511378708575775 0.024670235077731827 0.017149560306793977 0.018080189317163577 1.5285360973857627e-05 1.671092687680506e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.00020423866728697826" sigma-channel="0.04153204798709764" sigma-noise="0.3062696168549336" total="0.30907285699637815">
        <stand>2.83592976900743e-06 5.503187935746939e-09 0.0 3.374107719029895e-08 0.00011940240833227144 1.3621143797118736e-07 0.0001656756948971652 0.0</stand>
        <channel-parameters>0.02253782996991481 3.4096786344100187e-07 1.7688717572058533e-05 0.02465831291817356 0.024675734655750767 0.00016671891096870132 6.960801637596439e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00017057352700695832" sigma-channel="0.04203384289564155" sigma-noise="0.2992146101472991" total="0.30215270306502934">
        <stand>1.6082905717150135e-06 1.1687023134562877e-05 0.0 2.8100228972303983e-05 8.440314595778279e-05 0.00012837298030301348 6.755012227626296e-05 0.0</stand>
        <channel-parameters>0.022720324809355083 8.228316380337314e-05 0.024850219968526925 0.018245340697067392 0.0173259146932637 6.916069918285702e-05 7.762613627784313e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.00016909823298370596" sigma-channel="0.041489380391962614" sigma-noise="0.34240080823206037" total="0.34490536492998997">
        <stand>2.826933911628463e-07 1.126348579474169e-05 0.0 5.8448995904426696e-05 6.41706382489021e-08 1.5165214046483672e-05 0.00015754679753402726 0.0</stand>
        <channel-parameters>0.02251513997144497 9.66590813978204e-05 1.3392491756324134e-05 0.024632643658979346 0.024650261010533567 0.00015853554651916994 3.412208967301549e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00018698160618603606" sigma-channel="0.041677310357014566" sigma-noise="0.3457845038304513" total="0.3482871749720155">
        <stand>1.7116414640993505e-06 1.1695212139284323e-05 0.0 2.8128858567632664e-05 8.435572483156856e-05 0.00013104049853250387 9.871008102823666e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 0.00010470400359100066 0.024670235077731827 0.017149560306793977 0.018080189317163577 0.00010559104408998581 4.698009788210951e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00017601137277364152" sigma-channel="0.04153207841880334" sigma-noise="0.3062696168549336" total="0.30907284372176214">
        <stand>2.83592976900743e-06 1.1266257505603251e-05 0.0 5.8448295621023666e-05 2.8604110260481803e-08 7.700811207875313e-08 0.00016561649157127278 0.0</stand>
        <channel-parameters>0.02253782996991481 8.598276776631619e-05 1.7688717572058533e-05 0.02465831291817356 0.024675734655750767 0.00016665933485511005 1.6697586883443193e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.2754434344514873e-05" sigma-channel="0.04203388133807931" sigma-noise="0.2992146101472991" total="0.3021526648715418">
        <stand>1.6082905717150135e-06 1.9641744897382116e-05 0.0 1.3212130478375942e-05 3.575394909804971e-08 4.4019770250263656e-05 1.680308777648687e-05 0.0</stand>
        <channel-parameters>0.022720324809355083 0.00014073803384410624 0.024850219968526925 0.018245340697067392 0.0173259146932637 1.7203718659457052e-05 2.6610985340105008e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0001982896475968916" sigma-channel="0.04148932792593455" sigma-noise="0.34240080823206037" total="0.3449053741658692">
        <stand>2.826933911628463e-07 1.635614741351715e-10 0.0 4.6377105913748236e-08 0.00011939407699220463 1.5120350445584203e-05 0.00015759166113492673 0.0</stand>
        <channel-parameters>0.02251513997144497 1.10057396122776e-05 1.3392491756324134e-05 0.024632643658979346 0.024650261010533567 0.000158580691679838 6.967046270426726e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.00022686459732366776" sigma-channel="0.04167711646218878" sigma-noise="0.3457845038304513" total="0.348287175465046">
        <stand>1.7116414640993505e-06 3.739393262409104e-06 0.0 6.944691581285407e-05 2.3303115417880545e-08 0.00021546130689297998 1.4289272667760547e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 4.4260834688152526e-05 0.024670235077731827 0.017149560306793977 0.018080189317163577 1.5285360973857637e-05 7.723257566219392e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.00020423862015159157" sigma-channel="0.041532047987380076" sigma-noise="0.3062696168549336" total="0.309072856996385">
        <stand>2.83592976900743e-06 1.0897161436118102e-08 0.0 5.727806737983389e-09 0.00011940240833227144 1.7804786186318884e-08 0.0001656756948971652 0.0</stand>
        <channel-parameters>0.02253782996991481 3.8199083456429674e-07 1.7688717572058533e-05 0.02465831291817356 0.024675734655750767 0.00016671891096870132 6.96079718569628e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00018645835258168284" sigma-channel="0.042033913413667454" sigma-noise="0.2992146101472991" total="0.3021527222600934">
        <stand>1.6082905717150135e-06 1.1680280891849777e-05 0.0 2.81352443961959e-05 8.440314595778279e-05 0.00012837298030301346 0.00010115629782923669 0.0</stand>
        <channel-parameters>0.022720324809355083 8.223361877422836e-05 0.024850219968526925 0.018245340697067392 0.0173259146932637 0.00010356813650177114 7.758288246796362e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.00016919134230082694" sigma-channel="0.04148933512967521" sigma-noise="0.34240080823206037" total="0.3449053595309603">
        <stand>2.826933911628463e-07 1.1251057798210418e-05 0.0 5.8478904971693006e-05 6.417063824888747e-08 1.5165214046483672e-05 0.00015763652473582617 0.0</stand>
        <channel-parameters>0.02251513997144497 7.455557956755056e-05 1.3392491756324134e-05 0.024632643658979346 0.024650261010533567 0.00015862583684050606 4.077292915004313e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00017360315351170144" sigma-channel="0.04167724401417131" sigma-noise="0.3457845038304513" total="0.348287160107781">
        <stand>1.7116414640993505e-06 1.1690817792251833e-05 0.0 2.8151680339351406e-05 8.435572483156856e-05 0.00013104049853250387 7.013153569271555e-05 0.0</stand>
        <channel-parameters>0.022524491466334312 0.00010467061818290965 0.024670235077731827 0.017149560306793977 0.018080189317163577 7.502032214227055e-05 4.696340465688948e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.0001761348449851102" sigma-channel="0.0415320774066766" sigma-noise="0.3062696168549336" total="0.3090728436560961">
        <stand>2.83592976900743e-06 1.1249857156231391e-05 0.0 5.848776450495195e-05 2.8604110260496424e-08 7.70081120787531e-08 0.00016573489822305766 0.0</stand>
        <channel-parameters>0.02253782996991481 8.525980906831087e-05 1.7688717572058533e-05 0.02465831291817356 0.024675734655750767 0.00016677848708229265 1.665306788186389e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.00020907971550441335" sigma-channel="0.042211008235133796" sigma-noise="0.2992146101472991" total="0.30217742446475737">
        <stand>2.3466591480518786e-06 7.953140651781808e-06 0.0 4.1341785145658574e-05 8.435321005274982e-05 0.00012840873425211155 0.00013539629944189657 0.0</stand>
        <channel-parameters>0.022720324809355083 5.838985468737459e-05 1.0533013494980799e-05 0.025818382788988525 0.024473288013160108 0.0001386245120012696 5.102641747782748e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0001413217061564884" sigma-channel="0.04215726596250299" sigma-noise="0.34240080823206037" total="0.34498633092229325">
        <stand>2.4937057357362348e-06 1.654316677347333e-05 0.0 3.97666030917876e-05 4.4863600899463005e-08 0.0001345592910386883 2.0837842384898333e-06 0.0</stand>
        <channel-parameters>0.02251513997144497 0.00012259922481569913 0.035641013200322674 3.983304257368238e-06 2.251135671439712e-05 2.096861873727822e-06 7.852362211709895e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.00021124590634438405" sigma-channel="0.041836136597949616" sigma-noise="0.3457845038304513" total="0.3483062302623176">
        <stand>2.0066418968533026e-06 7.956849387180324e-06 0.0 4.129887865422273e-05 8.44208083604761e-05 0.00013101719541708598 0.00013623332604798455 0.0</stand>
        <channel-parameters>0.022524491466334312 5.729004131343706e-05 6.8098534776827275e-06 0.024276713640289552 0.025564140974552497 0.00014572999016324606 3.024785853555007e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="0.00012861610223291621" sigma-channel="0.04219809309703321" sigma-noise="0.3062696168549336" total="0.3091630214168497">
        <stand>1.3628930306004697e-06 1.653557331287014e-05 0.0 3.981480941264996e-05 5.920332589242693e-08 0.00011947941644435015 2.015603095621519e-05 0.0</stand>
        <channel-parameters>0.02253782996991481 0.0001335975078161535 0.035674946408425785 1.8133498458573124e-05 6.323642491672174e-06 2.0282948156984766e-05 6.96528875065512e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00020909605589624022" sigma-channel="0.04221100826449249" sigma-noise="0.2992146101472991" total="0.30217742448016505">
        <stand>2.3466591480518786e-06 7.94843236080523e-06 0.0 4.131733292532676e-05 8.440314595778279e-05 0.00012837298030301348 0.00013543205339099462 0.0</stand>
        <channel-parameters>0.022720324809355083 5.835525604956474e-05 1.0533013494980799e-05 0.025818382788988525 0.024473288013160108 0.00013866111842084135 5.099080886461905e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.0001298154283331348" sigma-channel="0.04215737070680698" sigma-noise="0.34240080823206037" total="0.34498633920044536">
        <stand>2.4937057357362348e-06 1.653288629645021e-05 0.0 3.98199941184969e-05 6.417063824891672e-08 1.5165214046483669e-05 0.00012147786123069446 0.0</stand>
        <channel-parameters>0.02251513997144497 0.00012252104564316525 0.035641013200322674 3.983304257368238e-06 2.251135671439712e-05 0.00012224024494073598 8.849848064395188e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.00021125865123170715" sigma-channel="0.04183614579907131" sigma-noise="0.3457845038304513" total="0.3483062313752228">
        <stand>2.0066418968533026e-06 7.956530529763626e-06 0.0 4.134628365388332e-05 8.435572483156856e-05 0.00013104049853250387 0.00013625662916340244 0.0</stand>
        <channel-parameters>0.022524491466334312 6.36095323220073e-05 6.8098534776827275e-06 0.024276713640289552 0.025564140974552497 0.00014575491771129276 3.0224526897539753e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.0001082194522152537" sigma-channel="0.04219814885182173" sigma-noise="0.3062696168549336" total="0.30916302121443656">
        <stand>1.3628930306004697e-06 1.6532688214247113e-05 0.0 3.982979299534701e-05 2.860411026046718e-08 7.700811207874907e-08 9.924637737605626e-05 0.0</stand>
        <channel-parameters>0.02253782996991481 0.00013357556567693233 0.035674946408425785 1.8133498458573124e-05 6.323642491672174e-06 9.987130558888015e-05 4.488512195587971e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.00020903146997060582" sigma-channel="0.04221100840444554" sigma-noise="0.2992146101472991" total="0.3021774244550307">
        <stand>2.3466591480518786e-06 7.963045116569772e-06 0.0 4.131794917959319e-05 8.435321005274984e-05 0.00012833722635391542 0.00013539629944189657 0.0</stand>
        <channel-parameters>0.022720324809355083 5.856943042323644e-05 1.0533013494980799e-05 0.025818382788988525 0.024473288013160108 0.0001386245120012696 5.096063058776928e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="0.00011284449342058345" sigma-channel="0.04215723644253792" sigma-noise="0.34240080823206037" total="0.34498631682476905">
        <stand>2.4937057357362348e-06 1.6531065899890323e-05 0.0 3.982944823634881e-05 4.486360089946299e-08 0.00010422886294572098 2.0837842384898477e-06 0.0</stand>
        <channel-parameters>0.02251513997144497 0.0001225072022099845 0.035641013200322674 3.983304257368238e-06 2.251135671439712e-05 2.096861873727836e-06 6.0823954130912615e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.0002112776095543483" sigma-channel="0.04183614567699277" sigma-noise="0.3457845038304513" total="0.3483062313720589">
        <stand>2.0066418968533026e-06 7.950394019537628e-06 0.0 4.131441406450132e-05 8.44208083604761e-05 0.00013106380164792177 0.00013623332604798455 0.0</stand>
        <channel-parameters>0.022524491466334312 6.356291108416816e-05 6.8098534776827275e-06 0.024276713640289552 0.025564140974552497 0.00014572999016324606 3.027379024983879e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.00012846505536562582" sigma-channel="0.042198093078822205" sigma-noise="0.3062696168549336" total="0.30916302135156337">
        <stand>1.3628930306004697e-06 1.654096728637051e-05 0.0 3.978679614219767e-05 5.920332589242693e-08 0.00011932540022019273 2.0156030956215176e-05 0.0</stand>
        <channel-parameters>0.02253782996991481 0.00013363853078727676 0.035674946408425785 1.8133498458573124e-05 6.323642491672174e-06 2.028294815698475e-05 6.9563100726376e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.0002090454142545775" sigma-channel="0.04221100835221625" sigma-noise="0.2992146101472991" total="0.3021774244573811">
        <stand>2.3466591480518786e-06 7.958336825593198e-06 0.0 4.129349695926139e-05 8.440314595778278e-05 0.00012837298030301348 0.0001353605454927985 0.0</stand>
        <channel-parameters>0.022720324809355083 5.8534831785426614e-05 1.0533013494980799e-05 0.025818382788988525 0.024473288013160108 0.0001385879055816978 5.105659575467727e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.0001259113261637361" sigma-channel="0.04215735894222307" sigma-noise="0.34240080823206037" total="0.3449863363158223">
        <stand>2.4937057357362348e-06 1.6541346376913442e-05 0.0 3.977605720963952e-05 6.417063824891673e-08 1.516521404648364e-05 0.00011731029275371481 0.0</stand>
        <channel-parameters>0.02251513997144497 0.00012258538138251845 0.035641013200322674 3.983304257368238e-06 2.251135671439712e-05 0.00011804652119328035 8.849819921791128e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00021122579724379675" sigma-channel="0.04183613657687427" sigma-noise="0.3457845038304513" total="0.3483062302475907">
        <stand>2.0066418968533026e-06 7.962985897406319e-06 0.0 4.133074824360473e-05 8.435572483156856e-05 0.00013104049853250387 0.00013621002293256668 0.0</stand>
        <channel-parameters>0.022524491466334312 5.73366625512762e-05 6.8098534776827275e-06 0.024276713640289552 0.025564140974552497 0.0001457050626151994 3.0250458611828476e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00014606135124837106" sigma-channel="0.04219826462712395" sigma-noise="0.3062696168549336" total="0.30916305257893756">
        <stand>1.3628930306004697e-06 1.654385238499354e-05 0.0 3.977181255950062e-05 2.860411026046718e-08 7.700811207871982e-08 0.00013955843928848663 0.0</stand>
        <channel-parameters>0.02253782996991481 0.0001336604729264979 0.035674946408425785 1.8133498458573124e-05 6.323642491672174e-06 0.0001404372019028497 4.490165821932981e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.00020903146997060582" sigma-channel="0.042211046786675185" sigma-noise="0.2992146101472991" total="0.30217742981662693">
        <stand>2.3466591480518786e-06 7.963045116569775e-06 0.0 4.131794917959319e-05 8.435321005274982e-05 0.0001283372263539154 0.00013539629944189657 0.0</stand>
        <channel-parameters>0.022720324809355083 8.167426087493251e-05 1.0533013494980797e-05 0.025818382788988528 0.024473288013160108 0.0001386245120012696 5.0960630587769244e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="0.00011284449342058341" sigma-channel="0.042157185227957326" sigma-noise="0.34240080823206037" total="0.34498631056636464">
        <stand>2.4937057357362348e-06 1.6531065899890323e-05 0.0 3.98294482363488e-05 4.4863600899448374e-08 0.00010422886294572094 2.0837842384898142e-06 0.0</stand>
        <channel-parameters>0.02251513997144497 0.00010339190901540197 0.035641013200322674 3.983304257368238e-06 2.251135671439108e-05 2.0968618737278023e-06 6.0823954130912594e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.0002112776095543483" sigma-channel="0.04183616965908059" sigma-noise="0.3457845038304513" total="0.3483062342526229">
        <stand>2.0066418968533018e-06 7.950394019537626e-06 0.0 4.131441406450132e-05 8.44208083604761e-05 0.0001310638016479218 0.00013623332604798455 0.0</stand>
        <channel-parameters>0.022524491466334312 7.776169030894193e-05 6.809853477688766e-06 0.024276713640289556 0.025564140974552493 0.00014572999016324606 3.027379024983879e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.00012846505536562576" sigma-channel="0.04219800964507606" sigma-noise="0.3062696168549336" total="0.30916300996358576">
        <stand>1.3628930306004702e-06 1.654096728637051e-05 0.0 3.978679614219765e-05 5.920332589241231e-08 0.00011932540022019268 2.015603095621521e-05 0.0</stand>
        <channel-parameters>0.02253782996991481 0.00010400852801947506 0.035674946408425785 1.8133498458573124e-05 6.3236424916661296e-06 2.0282948156984787e-05 6.956310072637597e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00020909605589624022" sigma-channel="0.042210982646245634" sigma-noise="0.2992146101472991" total="0.3021774209015664">
        <stand>2.3466591480518786e-06 7.948432360805228e-06 0.0 4.131733292532676e-05 8.44031459577828e-05 0.00012837298030301348 0.00013543205339099464 0.0</stand>
        <channel-parameters>0.022720324809355083 3.5250425597868664e-05 1.0533013494980797e-05 0.025818382788988528 0.024473288013160108 0.00013866111842084138 5.099080886461904e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.0001298154283331348" sigma-channel="0.04215731948611251" sigma-noise="0.34240080823206037" total="0.3449863329412743">
        <stand>2.4937057357362348e-06 1.6532886296450212e-05 0.0 3.981999411849689e-05 6.41706382489021e-08 1.5165214046483672e-05 0.00012147786123069444 0.0</stand>
        <channel-parameters>0.02251513997144497 0.0001034057524485827 0.035641013200322674 3.983304257368238e-06 2.251135671439108e-05 0.00012224024494073596 8.849848064395193e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00021125865123170715" sigma-channel="0.041836169796981834" sigma-noise="0.3457845038304513" total="0.34830623425768736">
        <stand>2.0066418968533018e-06 7.956530529763622e-06 0.0 4.134628365388333e-05 8.435572483156853e-05 0.00013104049853250387 0.00013625662916340247 0.0</stand>
        <channel-parameters>0.022524491466334312 7.780831154678107e-05 6.809853477688766e-06 0.024276713640289556 0.025564140974552493 0.00014575491771129276 3.022452689753975e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00010821945221525369" sigma-channel="0.04219806546239775" sigma-noise="0.3062696168549336" total="0.3091630098324935">
        <stand>1.3628930306004702e-06 1.6532688214247113e-05 0.0 3.9829792995347e-05 2.8604110260481816e-08 7.700811207875472e-08 9.924637737605624e-05 0.0</stand>
        <channel-parameters>0.02253782996991481 0.00010394556290913063 0.035674946408425785 1.8133498458573124e-05 6.3236424916661296e-06 9.987130558888013e-05 4.488512195588301e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.00020907971550441335" sigma-channel="0.04221098259794882" sigma-noise="0.2992146101472991" total="0.30217742088351335">
        <stand>2.3466591480518786e-06 7.953140651781808e-06 0.0 4.134178514565858e-05 8.435321005274981e-05 0.00012840873425211158 0.00013539629944189657 0.0</stand>
        <channel-parameters>0.022720324809355083 3.528502423567852e-05 1.0533013494980797e-05 0.025818382788988528 0.024473288013160108 0.0001386245120012696 5.102641747782749e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.00014132170615648845" sigma-channel="0.04215721470623257" sigma-noise="0.34240080823206037" total="0.3449863246587902">
        <stand>2.4937057357362348e-06 1.654316677347333e-05 0.0 3.976660309178762e-05 4.486360089944839e-08 0.00013455929103868834 2.0837842384898286e-06 0.0</stand>
        <channel-parameters>0.02251513997144497 0.00010348393162111663 0.035641013200322674 3.983304257368238e-06 2.251135671439108e-05 2.096861873727817e-06 7.852362211709896e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.00021124590634438405" sigma-channel="0.041836119563725474" sigma-noise="0.3457845038304513" total="0.34830622821628476">
        <stand>2.0066418968533018e-06 7.956849387180324e-06 0.0 4.129887865422272e-05 8.442080836047611e-05 0.00013101719541708598 0.00013623332604798455 0.0</stand>
        <channel-parameters>0.022524491466334312 4.30912620886633e-05 6.809853477688766e-06 0.024276713640289556 0.025564140974552493 0.00014572999016324606 3.024785853555008e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="0.00012861610223291627" sigma-channel="0.04219800969209203" sigma-noise="0.3062696168549336" total="0.30916301003280366">
        <stand>1.3628930306004702e-06 1.653557331287014e-05 0.0 3.981480941264998e-05 5.920332589241231e-08 0.00011947941644435021 2.0156030956215196e-05 0.0</stand>
        <channel-parameters>0.02253782996991481 0.00010396750504835178 0.035674946408425785 1.8133498458573124e-05 6.3236424916661296e-06 2.028294815698477e-05 6.965288750655122e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.0002090454142545775" sigma-channel="0.04221104671550788" sigma-noise="0.2992146101472991" total="0.3021774298163319">
        <stand>2.3466591480518786e-06 7.958336825593195e-06 0.0 4.129349695926137e-05 8.440314595778282e-05 0.00012837298030301348 0.0001353605454927985 0.0</stand>
        <channel-parameters>0.022720324809355083 8.163966223712268e-05 1.0533013494980797e-05 0.025818382788988528 0.024473288013160108 0.0001385879055816978 5.1056595754677294e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0001259113261637361" sigma-channel="0.042157307692342695" sigma-noise="0.34240080823206037" total="0.34498633005308643">
        <stand>2.4937057357362348e-06 1.6541346376913442e-05 0.0 3.977605720963952e-05 6.41706382489021e-08 1.5165214046483705e-05 0.00011731029275371481 0.0</stand>
        <channel-parameters>0.02251513997144497 0.00010347008818793589 0.035641013200322674 3.983304257368238e-06 2.251135671439108e-05 0.00011804652119328035 8.849819921791165e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00021122579724379672" sigma-channel="0.041836119526827316" sigma-noise="0.3457845038304513" total="0.34830622819965734">
        <stand>2.0066418968533018e-06 7.962985897406324e-06 0.0 4.1330748243604736e-05 8.435572483156852e-05 0.00013104049853250387 0.00013621002293256665 0.0</stand>
        <channel-parameters>0.022524491466334312 4.3137883326502456e-05 6.809853477688766e-06 0.024276713640289556 0.025564140974552493 0.00014570506261519936 3.0250458611828462e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00014606135124837108" sigma-channel="0.04219818117831003" sigma-noise="0.3062696168549336" total="0.3091630411888582">
        <stand>1.3628930306004702e-06 1.6543852384993535e-05 0.0 3.9771812559500624e-05 2.8604110260481816e-08 7.700811207878398e-08 0.00013955843928848666 0.0</stand>
        <channel-parameters>0.02253782996991481 0.00010403047015869619 0.035674946408425785 1.8133498458573124e-05 6.3236424916661296e-06 0.00014043720190284973 4.490165821936721e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="0.12402933453232184" sigma-channel="0.17038681934480557" sigma-noise="0.2992146101472991" total="0.3659840528719389">
        <stand>6.140865228479106e-07 1.1690568569636185e-05 0.12341376223734649 2.813438198592759e-05 5.2748628519266346e-21 9.284001618786694e-05 2.9783239231966716e-21 0.012341376223734647</stand>
        <channel-parameters>0.02272032480935508 0.12444442037315939 0.02486493094661088 0.018245483008631165 0.01730529695556128 5.400629793694989e-21 0.10852836284154972</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="0.2540696524020755" sigma-channel="0.15396080914414365" sigma-noise="0.34240080823206037" total="0.45331405504572553">
        <stand>2.1377668898122078e-06 8.888190577416615e-09 1.1740541112786668e-05 2.139021274963624e-08 3.9427916030683256e-21 0.2540696521191033 3.9427916030683256e-21 1.1740541112786675e-06</stand>
        <channel-parameters>0.022515139971444966 7.741962634414053e-05 1.9155946614100787e-05 0.024632636865341156 0.024650264168757024 3.967536194879662e-21 0.14826527085298014</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="0.12395932494588145" sigma-channel="0.14973723519158258" sigma-noise="0.3457845038304513" total="0.3966788082733048">
        <stand>9.975500134728255e-07 1.1684000331908006e-05 0.12334412967679843 2.8118574943856183e-05 2.0812384041615294e-21 3.5268814298554484e-05 2.0812384041615294e-21 0.01233441296767984</stand>
        <channel-parameters>0.022524491466334312 0.12859407384619478 0.02465121576260064 0.017169498218148102 0.0180870767975041 7.139574958405543e-21 0.06440368470767537</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="0.25409548470124765" sigma-channel="0.15384202076551384" sigma-noise="0.3062696168549336" total="0.42665320918428185">
        <stand>4.901649370309526e-09 3.96191763445314e-09 0.00012391971062620404 9.534703420158741e-09 3.474384181300635e-21 0.2540954541819004 3.474384181300635e-21 1.2391971062620404e-05</stand>
        <channel-parameters>0.022537829969914817 5.8491427946165625e-05 8.546310873089214e-06 0.024658318170654826 0.024675734049907635 3.496261460396241e-21 0.14812996176759924</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="0.12402926451951413" sigma-channel="0.17016950572383727" sigma-noise="0.2992146101472991" total="0.36588290758266756">
        <stand>6.140865228479106e-07 1.1690568569636185e-05 0.12341371307221526 2.8134381985927595e-05 7.571401780656599e-21 5.9233840634893123e-05 6.817849944667079e-22 0.012341371307221525</stand>
        <channel-parameters>0.02272032480935508 0.12428963595750092 0.02486493094661088 0.018245483008631165 0.01730529695556128 5.400629793694989e-21 0.10836465368599786</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="0.2537545303947801" sigma-channel="0.15378371758000006" sigma-noise="0.34240080823206037" total="0.4530773741499003">
        <stand>2.1377668898122078e-06 8.888190577416357e-09 0.0001759189216875551 2.139021274963624e-08 5.243364111851529e-21 0.2537544687968334 6.5028625439160185e-22 1.759189216875551e-05</stand>
        <channel-parameters>0.022515139971444966 0.00011828228797480979 1.9155946614100787e-05 0.024632636865341156 0.024650264168757024 6.543673901820203e-22 0.14808134110890628</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="0.12395936857523655" sigma-channel="0.14954620588343223" sigma-noise="0.3457845038304513" total="0.39660675213739444">
        <stand>9.975500134728255e-07 1.1684000331908006e-05 0.12334416172083151 2.8118574943856183e-05 6.674316261621457e-21 6.384735963407556e-05 4.377777332891493e-21 0.01233441617208315</stand>
        <channel-parameters>0.022524491466334312 0.1284205363317308 0.02465121576260064 0.017169498218148102 0.0180870767975041 4.682947015728367e-21 0.06430602127225293</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="0.2537641060193159" sigma-channel="0.15365603679605722" sigma-noise="0.3062696168549336" total="0.42638888043207895">
        <stand>4.901649370309526e-09 3.961917634452881e-09 4.0270126345352636e-05 9.534703420163332e-09 3.474384181300635e-21 0.25376410279210604 1.1186936761592919e-21 4.027012634535261e-06</stand>
        <channel-parameters>0.022537829969914817 2.875098295417662e-05 8.546310873089214e-06 0.024658318170654826 0.024675734049907635 1.1257377946271191e-21 0.1479368056250811</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="0.4961172148033342" sigma-channel="0.6614829719938885" sigma-noise="0.2992146101472991" total="0.8793300836362221">
        <stand>6.140865228479104e-07 1.1690568569636185e-05 0.49365497520110413 2.8134381985927595e-05 4.306010491368682e-22 0.000320950801422007 2.7271399778668317e-21 0.0493654975201104</stand>
        <channel-parameters>0.022720324809355083 0.49754550486914983 0.024864930946610877 0.018245483008631165 0.017305296955561277 2.7921623423184978e-21 0.433867887632871</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="1.0158058762419457" sigma-channel="0.5942354347341559" sigma-noise="0.34240080823206037" total="1.2256490703212428">
        <stand>2.1377668898122078e-06 8.888190577416164e-09 0.0002932316889048541 2.1390212749634796e-08 1.1178088554813374e-20 1.0158058334930082 6.585010697353446e-21 2.9323168890485415e-05</stand>
        <channel-parameters>0.022515139971444966 0.0003709724978225661 1.9155946614100787e-05 0.024632636865341152 0.024650264168757017 6.6263376093952824e-21 0.5927851887958098</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="0.4958373481001227" sigma-channel="0.5764912106308892" sigma-noise="0.3457845038304513" total="0.8353225214220564">
        <stand>9.975500134728255e-07 1.1684000331908007e-05 0.49337656677362457 2.8118574943856183e-05 8.324953616646118e-21 0.00018394307519749954 3.73187575918619e-21 0.049337656677362465</stand>
        <channel-parameters>0.022524491466334312 0.5141159891130831 0.024651215762600636 0.01716949821814811 0.01808707679750411 6.448648349527587e-21 0.25746824367756777</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="1.0158848205609827" sigma-channel="0.5936846139055623" sigma-noise="0.3062696168549336" total="1.215847222163576">
        <stand>4.901649370309526e-09 3.961917634452928e-09 0.0002493921333196046 9.534703420161856e-09 4.4747747046371675e-21 1.01588478964291 9.067852562097094e-21 2.4939213331960454e-05</stand>
        <channel-parameters>0.02253782996991481 0.00018935504429667897 8.546310873089214e-06 0.02465831817065482 0.02467573404990763 9.124950433531835e-21 0.5922301128566196</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="0.49611714479169966" sigma-channel="0.6612591716757434" sigma-noise="0.2992146101472991" total="0.8791617009442341">
        <stand>6.140865228479104e-07 1.1690568569636185e-05 0.49365492603714284 2.8134381985927595e-05 2.7271399778668317e-21 0.0002873446258690332 5.0236789065967954e-21 0.0493654926037143</stand>
        <channel-parameters>0.022720324809355083 0.4973907204534914 0.024864930946610877 0.018245483008631165 0.017305296955561277 2.7921623423184978e-21 0.43370417847731924</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="1.0154907542175662" sigma-channel="0.5940519809371186" sigma-noise="0.34240080823206037" total="1.2252989600234894">
        <stand>2.1377668898122078e-06 8.888190577416682e-09 0.00045740616229651313 2.1390212749634796e-08 1.9919328398935194e-21 1.0154906501707386 2.6011450175664074e-21 4.5740616229651304e-05</stand>
        <channel-parameters>0.022515139971444966 0.00041183515945323533 1.9155946614100787e-05 0.024632636865341152 0.024650264168757017 2.617469560728081e-21 0.5926012590517361</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="0.49583739172871294" sigma-channel="0.5762928320740339" sigma-noise="0.3457845038304513" total="0.835185650275144">
        <stand>9.975500134728255e-07 1.1684000331908007e-05 0.49337659881689505 2.8118574943856183e-05 1.435336830456227e-21 0.00021252162053302066 1.435336830456227e-21 0.04933765988168952</stand>
        <channel-parameters>0.022524491466334312 0.5139424515986192 0.024651215762600636 0.01716949821814811 0.01808707679750411 3.992020406850411e-21 0.2573705802421454</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="1.0155534418633136" sigma-channel="0.5934919223972763" sigma-noise="0.3062696168549336" total="1.2154762578675509">
        <stand>4.901649370309526e-09 3.9619176344526685e-09 8.52062038038012e-05 9.534703420160326e-09 1.1830315282275936e-22 1.0155534382531155 4.4747747046371675e-21 8.520620380380119e-06</stand>
        <channel-parameters>0.02253782996991481 0.00015961459930469003 8.546310873089214e-06 0.02465831817065482 0.02467573404990763 4.5029511785084764e-21 0.5920369567141017</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="1.4883515711389235" sigma-channel="1.9806601215398834" sigma-noise="0.2992146101472991" total="2.4955428866873213">
        <stand>6.140865228479105e-07 1.1690568569636185e-05 1.480964876434359 2.813438198592759e-05 9.473223081011098e-21 0.0009292462287130471 9.580873343295317e-21 0.1480964876434359</stand>
        <channel-parameters>0.022720324809355086 1.4924817301917916 0.024864930946610873 0.01824548300863116 0.017305296955561277 1.1572778129346405e-20 1.3014399537430612</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="3.047102497754555" sigma-channel="1.778655963020665" sigma-noise="0.34240080823206037" total="3.5448115577684782">
        <stand>2.137766889812207e-06 8.888190577416936e-09 0.0010438862115106412 2.1390212749632215e-08 2.2996577026047342e-22 3.047102317156756 6.985177419408985e-22 0.00010438862115106413</stand>
        <channel-parameters>0.02251513997144497 0.0011537801550983676 1.9155946614100787e-05 0.02463263686534117 0.024650264168757034 7.029015740419543e-22 1.7781716366433555</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="1.487512084887283" sigma-channel="1.7252527779536098" sigma-noise="0.3457845038304513" total="2.304073842916418">
        <stand>9.975500134728259e-07 1.1684000331908006e-05 1.4801297323673983 2.8118574943856187e-05 9.903824130147969e-21 0.00058040777092802 1.0334425179284836e-20 0.14801297323673984</stand>
        <channel-parameters>0.02252449146633431 1.542174429824786 0.024651215762600653 0.017169498218148112 0.018087076797504112 1.0594208002795322e-20 0.7723070675972807</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="3.0473230740533985" sigma-channel="1.7769826693933881" sigma-noise="0.3062696168549336" total="3.5408539087614406">
        <stand>4.901649370309527e-09 3.961917634452136e-09 0.0005839737978752568 9.534703420163626e-09 5.229447897525481e-21 3.0473230175389356 3.291743176409574e-21 5.8397379787525664e-05</stand>
        <channel-parameters>0.02253782996991481 0.000538324687898048 8.546310873089211e-06 0.02465831817065484 0.024675734049907652 3.312470413359637e-21 1.7764971824273412</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="1.4883515011373232" sigma-channel="1.9804359183575346" sigma-noise="0.2992146101472991" total="2.495364903292497">
        <stand>6.140865228479105e-07 1.1690568569636186e-05 1.4809648272803824 2.813438198592759e-05 8.504370720453146e-21 0.0008956400531600732 9.473223081011098e-21 0.14809648272803824</stand>
        <channel-parameters>0.022720324809355086 1.4923269457761326 0.024864930946610873 0.01824548300863116 0.017305296955561277 8.817354765216309e-21 1.3012762445875092</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="3.0467873757168036" sigma-channel="1.7784721103446741" sigma-noise="0.34240080823206037" total="3.54444843009164">
        <stand>2.137766889812207e-06 8.888190577416948e-09 0.00120802734209346 2.139021274963178e-08 2.0912430102429566e-21 3.046787133834485 2.1316118585995377e-21 0.000120802734209346</stand>
        <channel-parameters>0.02251513997144497 0.0011946428167290365 1.9155946614100787e-05 0.02463263686534117 0.024650264168757034 2.144989655513837e-21 1.7779877068992818</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="1.4875121285093333" sigma-channel="1.7250539368183166" sigma-noise="0.3457845038304513" total="2.3039249858630404">
        <stand>9.975500134728259e-07 1.1684000331908006e-05 1.480129764404161 2.8118574943856173e-05 1.0765026228421704e-20 0.0006089863162635408 9.903824130147969e-21 0.14801297644041608</stand>
        <channel-parameters>0.02252449146633431 1.5420008923103212 0.024651215762600653 0.017169498218148112 0.018087076797504112 9.67297252429138e-21 0.7722094041618587</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="3.0469916953603047" sigma-channel="1.7767895572667867" sigma-noise="0.3062696168549336" total="3.540471804804472">
        <stand>4.901649370309527e-09 3.961917634451917e-09 0.0004198212134949606 9.534703420162693e-09 5.500255588584215e-22 3.0469916661491405 9.806266079952897e-22 4.198212134949604e-05</stand>
        <channel-parameters>0.02253782996991481 0.0005085842429060588 8.546310873089211e-06 0.02465831817065484 0.024675734049907652 9.868013546186348e-22 1.7763040262848229</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="2.9767031066499037" sigma-channel="3.960539028101673" sigma-noise="0.2992146101472991" total="4.963482664539217">
        <stand>6.140865228479106e-07 1.1690568569636186e-05 2.961929728274876 2.8134381985927598e-05 8.612020982737363e-21 0.001841689369649607 9.473223081011098e-21 0.29619297282748763</stand>
        <channel-parameters>0.022720324809355086 2.984886068175753 0.024864930946610873 0.018245483008631172 0.017305296955561284 9.699090241737939e-21 2.6027980529083465</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="6.0940474328324825" sigma-channel="3.5564940773693934" sigma-noise="0.34240080823206037" total="7.064226960499904">
        <stand>2.137766889812208e-06 8.888190577416826e-09 0.002169899264303539 2.139021274963178e-08 1.2403959420815204e-21 6.094047042652375 1.0250954175130863e-21 0.00021698992643035393</stand>
        <channel-parameters>0.022515139971444966 0.0023279916410120696 1.9155946614100794e-05 0.024632636865341152 0.024650264168757017 1.031528820600963e-21 3.556251308414674</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="2.9750241910257027" sigma-channel="3.4496509375863886" sigma-noise="0.3457845038304513" total="4.568416295771223">
        <stand>9.975500134728253e-07 1.1684000331908006e-05 2.960259480764162 2.8118574943856177e-05 1.0119124654716402e-20 0.0011751048145238001 1.0980326752990138e-20 0.29602594807641613</stand>
        <channel-parameters>0.022524491466334316 3.084262090892339 0.02465121576260063 0.017169498218148106 0.018087076797504105 9.903281393917366e-21 1.544565303476851</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="6.094480457076634" sigma-channel="3.5531406796050464" sigma-noise="0.3062696168549336" total="7.061253557900445">
        <stand>4.9016493703095295e-09 3.961917634452378e-09 0.0010858150236425698 9.53470342016341e-09 3.4078036154347455e-21 6.094480359382973 2.3313009925925754e-21 0.00010858150236425693</stand>
        <channel-parameters>0.022537829969914804 0.0010617791533001015 8.54631087308922e-06 0.024658318170654826 0.024675734049907635 2.3459805789046793e-21 3.5528977867834226</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="2.976703036682178" sigma-channel="3.960314787039167" sigma-noise="0.2992146101472991" total="4.963303694512314">
        <stand>6.140865228479106e-07 1.1690568569636186e-05 2.9619296791546055 2.8134381985927595e-05 9.473223081011098e-21 0.0018080831940966338 9.688523605579533e-21 0.2961929679154605</stand>
        <channel-parameters>0.022720324809355086 2.9847312837600946 0.024864930946610873 0.018245483008631172 0.017305296955561284 8.156053157825087e-21 2.602634343752795</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="6.093732310752636" sigma-channel="3.5563101871649665" sigma-noise="0.34240080823206037" total="7.063862536595821">
        <stand>2.137766889812208e-06 8.888190577416802e-09 0.002333927842904664 2.139021274963164e-08 1.859700331843554e-22 6.093731859330104 1.5364341633631172e-21 0.0002333927842904664</stand>
        <channel-parameters>0.022515139971444966 0.0023688543026427382 1.9155946614100794e-05 0.024632636865341152 0.024650264168757017 1.5460766806566579e-21 3.5560673786706007</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="2.9750242346256757" sigma-channel="3.4494520529182746" sigma-noise="0.3457845038304513" total="4.568266146480682">
        <stand>9.975500134728253e-07 1.1684000331908006e-05 2.960259512778957 2.8118574943856183e-05 9.688523605579533e-21 0.001203683359859321 8.827321507305798e-21 0.29602595127789566</stand>
        <channel-parameters>0.022524491466334316 3.084088553377874 0.02465121576260063 0.017169498218148106 0.018087076797504105 9.442663654665395e-21 1.5444676400414283</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="6.094149078402177" sigma-channel="3.5529475279041094" sigma-noise="0.3062696168549336" total="7.060870357402017">
        <stand>4.9016493703095295e-09 3.961917634452305e-09 0.0009217749990978651 9.534703420163123e-09 5.550716649029941e-22 6.09414900799318 1.8468748123135987e-21 9.217749990978647e-05</stand>
        <channel-parameters>0.022537829969914804 0.0010320387083081121 8.54631087308922e-06 0.024658318170654826 0.024675734049907635 1.858504094976434e-21 3.5527046306409047</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="0.12402908021062001" sigma-channel="0.1704036950149244" sigma-noise="0.2992146101472991" total="0.36599182359477916">
        <stand>6.140865228479099e-07 1.1690568569636185e-05 0.12341350917771635 2.8134381985927595e-05 7.571401780656599e-21 9.284001618788893e-05 2.1986938111688004e-17 0.01234135091777163</stand>
        <channel-parameters>0.02272032480935508 0.12446752520361112 0.02486493094661088 0.018245483008631165 0.01730529695556128 2.251351724742865e-17 0.10852836284154971</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="0.2540696524020818" sigma-channel="0.1539608199429698" sigma-noise="0.34240080823206037" total="0.4533140587133763">
        <stand>2.1377668898122078e-06 8.88819057741817e-09 1.1740675703610755e-05 2.1390212749640844e-08 5.243364111851529e-21 0.2540696521191033 1.3137239226618713e-20 1.1740675703610745e-06</stand>
        <channel-parameters>0.022515139971444966 9.653491953874535e-05 1.915594661410515e-05 0.024632636865341156 0.024650264168757024 1.3219687312877594e-20 0.14826527085298014</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="0.12395957947145063" sigma-channel="0.14974942925484877" sigma-noise="0.3457845038304513" total="0.3966834909523753">
        <stand>9.975500134728255e-07 1.1684000331908006e-05 0.12334438293922353 2.8118574943856183e-05 4.377777332891493e-21 3.526881429853249e-05 2.200441333759881e-17 0.01233443829392235</stand>
        <channel-parameters>0.022524491466334312 0.12860827262541955 0.02465121576260064 0.017169498218148102 0.01808707679750411 2.3540771607544653e-17 0.06440368470767537</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="0.2540954847011602" sigma-channel="0.15384201235342546" sigma-noise="0.3062696168549336" total="0.42665320615101077">
        <stand>4.9016493703096975e-09 3.9619176344510695e-09 0.00012391953301620502 9.534703420152615e-09 3.474384181300635e-21 0.2540954541819004 1.2669537033213156e-20 1.2391953301620497e-05</stand>
        <channel-parameters>0.022537829969914817 2.8861425178341594e-05 8.546310873084849e-06 0.024658318170654826 0.024675734049907635 1.2749313760029808e-20 0.14812996176759924</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="0.12402901019777002" sigma-channel="0.17015263098229444" sigma-noise="0.2992146101472991" total="0.3658749733535154">
        <stand>6.140865228479099e-07 1.1690568569636185e-05 0.12341346001258509 2.8134381985927595e-05 2.9783239231966716e-21 5.92338406349151e-05 2.194650646734509e-17 0.012341346001258512</stand>
        <channel-parameters>0.02272032480935508 0.1242665311270492 0.02486493094661088 0.018245483008631165 0.01730529695556128 2.247212160375487e-17 0.10836465368599786</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="0.2537545303948743" sigma-channel="0.15378370406554276" sigma-noise="0.34240080823206037" total="0.4530773695628703">
        <stand>2.1377668898122078e-06 8.88819057741817e-09 0.00017591905627837925 2.1390212749639312e-08 3.9427916030683256e-21 0.2537544687968334 9.844374693310345e-21 1.7591905627837917e-05</stand>
        <channel-parameters>0.022515139971444966 9.916699478024951e-05 1.915594661410515e-05 0.024632636865341156 0.024650264168757024 9.906157069339109e-21 0.14808134110890628</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="0.12395962310078225" sigma-channel="0.14953401307411177" sigma-noise="0.3457845038304513" total="0.39660223437924297">
        <stand>9.975500134728255e-07 1.1684000331908006e-05 0.12334441498325659 2.8118574943856183e-05 6.674316261621457e-21 6.38473596340536e-05 2.1963497267075616e-17 0.012334441498325658</stand>
        <channel-parameters>0.022524491466334312 0.12840633755250602 0.02465121576260064 0.017169498218148102 0.01808707679750411 2.3492090070227464e-17 0.06430602127225295</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="0.25376410601934435" sigma-channel="0.15365604519703013" sigma-noise="0.3062696168549336" total="0.4263888834595206">
        <stand>4.9016493703096975e-09 3.961917634450552e-09 4.0270303955351684e-05 9.534703420154147e-09 3.474384181300635e-21 0.25376410279210604 1.4910349780433523e-20 4.027030395535167e-06</stand>
        <channel-parameters>0.022537829969914817 5.838098572195604e-05 8.546310873084849e-06 0.024658318170654826 0.024675734049907635 1.5004236312992376e-20 0.14793680562508113</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="0.4961161975164258" sigma-channel="0.6615003508546043" sigma-noise="0.2992146101472991" total="0.8793425831520512">
        <stand>6.140865228479097e-07 1.1690568569636185e-05 0.49365396296258346 2.8134381985927595e-05 9.616756764056722e-21 0.00032095080142209494 8.789887922767499e-17 0.04936539629625834</stand>
        <channel-parameters>0.022720324809355083 0.49756860969960154 0.024864930946610877 0.018245483008631165 0.017305296955561277 8.999227402840172e-17 0.433867887632871</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="1.0158058762421027" sigma-channel="0.5942354469750032" sigma-noise="0.34240080823206037" total="1.2256490762561427">
        <stand>2.1377668898122078e-06 8.8881905774185e-09 0.00029323222726815036 2.1390212749640943e-08 1.9919328398935194e-21 1.0158058334930082 5.264635726585604e-20 2.9323222726815032e-05</stand>
        <channel-parameters>0.022515139971444966 0.00039008779101723767 1.9155946614105155e-05 0.024632636865341152 0.024650264168757017 5.297676088644903e-20 0.5927851887958098</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="0.4958383662023995" sigma-channel="0.5765038731657615" sigma-noise="0.3457845038304513" total="0.8353318647475748">
        <stand>9.975500134728255e-07 1.1684000331908009e-05 0.49337757982332503 2.8118574943856183e-05 1.435336830456227e-21 0.00018394307519741164 8.797584916520821e-17 0.0493377579823325</stand>
        <channel-parameters>0.022524491466334312 0.514130187892308 0.024651215762600636 0.01716949821814811 0.018087076797504115 9.410854161288887e-17 0.25746824367756777</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="1.0158848205608066" sigma-channel="0.5936846051945028" sigma-noise="0.3062696168549336" total="1.215847217909916">
        <stand>4.901649370309697e-09 3.9619176344511125e-09 0.00024939142287960835 9.534703420154201e-09 1.1830315282275936e-22 1.01588478964291 5.999280433989364e-20 2.493914228796083e-05</stand>
        <channel-parameters>0.02253782996991481 0.00015972504152878802 8.546310873084849e-06 0.02465831817065482 0.02467573404990763 6.037056317593019e-20 0.5922301128566198</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="0.49611612750474915" sigma-channel="0.6612417926920491" sigma-noise="0.2992146101472991" total="0.8791480553914134">
        <stand>6.140865228479097e-07 1.1690568569636188e-05 0.4936539137986223 2.8134381985927595e-05 2.7271399778668317e-21 0.00028734462586912116 8.785890509694678e-17 0.04936539137986222</stand>
        <channel-parameters>0.022720324809355083 0.4973676156230397 0.024864930946610877 0.018245483008631165 0.017305296955561277 8.994660747851353e-17 0.4337041784773192</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="1.015490754217811" sigma-channel="0.5940519679927081" sigma-noise="0.34240080823206037" total="1.2252989537479564">
        <stand>2.1377668898122078e-06 8.88819057741876e-09 0.00045740670065980946 2.1390212749639415e-08 1.1178088554813374e-20 1.0154906501707386 3.4881786232759544e-20 4.574067006598096e-05</stand>
        <channel-parameters>0.022515139971444966 0.0003927198662587419 1.9155946614105155e-05 0.024632636865341152 0.024650264168757017 3.510070106490747e-20 0.5926012590517361</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="0.4958384098309663" sigma-channel="0.5762801695275546" sigma-noise="0.3457845038304513" total="0.8351775173839869">
        <stand>9.975500134728255e-07 1.1684000331908007e-05 0.4933776118665955 2.8118574943856183e-05 6.0284146879161544e-21 0.00021252162053293276 8.792930836848066e-17 0.049337761186659536</stand>
        <channel-parameters>0.022524491466334312 0.5139282528193944 0.024651215762600636 0.01716949821814811 0.018087076797504115 9.405380487154109e-17 0.2573705802421455</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="1.0155534418632535" sigma-channel="0.5934919311056501" sigma-noise="0.3062696168549336" total="1.2154762621196196">
        <stand>4.901649370309697e-09 3.9619176344513714e-09 8.520549336380496e-05 9.534703420157262e-09 4.4747747046371675e-21 1.0155534382531155 6.436297747131519e-20 8.520549336380495e-06</stand>
        <channel-parameters>0.02253782996991481 0.00018924460207240252 8.546310873084849e-06 0.02465831817065482 0.02467573404990763 6.476821886970127e-20 0.5920369567141017</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="1.4883485192781496" sigma-channel="1.9806775317216267" sigma-noise="0.2992146101472991" total="2.4955548846759386">
        <stand>6.140865228479097e-07 1.1690568569636188e-05 1.4809618397187971 2.8134381985927595e-05 9.365572818726882e-21 0.0009292462287133109 2.6365680708597983e-16 0.14809618397187965</stand>
        <channel-parameters>0.022720324809355086 1.492504835022243 0.024864930946610873 0.01824548300863116 0.017305296955561277 2.6994485917418118e-16 1.3014399537430614</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="3.047102497755114" sigma-channel="1.778655975523107" sigma-noise="0.34240080823206037" total="3.5448115640422238">
        <stand>2.137766889812207e-06 8.888190577419228e-09 0.0010438878266005303 2.1390212749637955e-08 2.0912430102429566e-21 3.047102317156756 1.3819712804306089e-19 0.00010438878266005304</stand>
        <channel-parameters>0.02251513997144497 0.0011728954482932174 1.9155946614105155e-05 0.02463263686534117 0.024650264168757034 1.3906444030989828e-19 1.7781716366433555</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="1.4875151391940953" sigma-channel="1.7252654700151984" sigma-noise="0.3457845038304513" total="2.3040853183959276">
        <stand>9.975500134728259e-07 1.1684000331908006e-05 1.480132771516499 2.8118574943856177e-05 1.0765026228421704e-20 0.000580407770927756 2.638676939497946e-16 0.14801327715164994</stand>
        <channel-parameters>0.02252449146633431 1.5421886286040105 0.024651215762600653 0.017169498218148112 0.01808707679750412 2.822615989729106e-16 0.7723070675972811</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="3.047323074052986" sigma-channel="1.7769826606642125" sigma-noise="0.3062696168549336" total="3.540853904380336">
        <stand>4.901649370309695e-09 3.961917634450159e-09 0.000583971666555268 9.534703420157525e-09 5.500255588584215e-22 3.0473230175389356 1.8535272621156937e-19 5.8397166655526785e-05</stand>
        <channel-parameters>0.02253782996991481 0.0005086946851299788 8.546310873084845e-06 0.02465831817065484 0.024675734049907652 1.8651984334970458e-19 1.7764971824273412</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="1.488348449276507" sigma-channel="1.980418508127099" sigma-noise="0.2992146101472991" total="2.495349265478031">
        <stand>6.140865228479097e-07 1.1690568569636188e-05 1.4809617905648205 2.813438198592759e-05 9.473223081011098e-21 0.0008956400531603368 2.6360782621664046e-16 0.14809617905648204</stand>
        <channel-parameters>0.022720324809355086 1.492303840945681 0.024864930946610873 0.01824548300863116 0.017305296955561277 2.698874361512728e-16 1.3012762445875095</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="3.04678737571745" sigma-channel="1.7784720976071955" sigma-noise="0.34240080823206037" total="3.544448423701004">
        <stand>2.137766889812207e-06 8.88819057741901e-09 0.0012080289571833492 2.139021274963695e-08 2.2996577026047342e-22 3.046787133834485 1.4216005588700325e-19 0.0001208028957183349</stand>
        <channel-parameters>0.02251513997144497 0.0011755275235347216 1.9155946614105155e-05 0.02463263686534117 0.024650264168757034 1.4305213333184098e-19 1.7779877068992818</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="1.4875151828161228" sigma-channel="1.7250412447456176" sigma-noise="0.3457845038304513" total="2.3039174547433907">
        <stand>9.975500134728259e-07 1.1684000331908006e-05 1.4801328035532624 2.8118574943856187e-05 9.903824130147969e-21 0.0006089863162632771 2.638173136270456e-16 0.14801328035532618</stand>
        <channel-parameters>0.02252449146633431 1.5419866935310966 0.024651215762600653 0.017169498218148112 0.01808707679750412 2.822027550567211e-16 0.7722094041618587</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="3.0469916953600085" sigma-channel="1.7767895659950694" sigma-noise="0.3062696168549336" total="3.540471809184515">
        <stand>4.901649370309695e-09 3.961917634450171e-09 0.0004198190821749719 9.534703420158387e-09 5.229447897525481e-21 3.0469916661491405 1.8446871150888577e-19 4.198190821749718e-05</stand>
        <channel-parameters>0.02253782996991481 0.0005382142456735932 8.546310873084845e-06 0.02465831817065484 0.024675734049907652 1.8563015645086853e-19 1.776304026284823</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="2.9766970029283337" sigma-channel="3.960556441236941" sigma-noise="0.2992146101472991" total="4.963492898593847">
        <stand>6.1408652284791e-07 1.1690568569636186e-05 2.9619236548437526 2.8134381985927595e-05 8.612020982737363e-21 0.0018416893696501348 5.272843333006183e-16 0.2961923654843753</stand>
        <channel-parameters>0.022720324809355086 2.984909173006205 0.024864930946610873 0.018245483008631172 0.01730529695556128 5.398529058922176e-16 2.6027980529083465</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="6.094047432833644" sigma-channel="3.556494089933154" sigma-noise="0.34240080823206037" total="7.064226966826148">
        <stand>2.137766889812208e-06 8.888190577419132e-09 0.0021699024944833167 2.139021274963695e-08 1.859700331843554e-22 6.094047042652375 2.8298331418103174e-19 0.00021699024944833167</stand>
        <channel-parameters>0.022515139971444966 0.0023471069342071863 1.9155946614105155e-05 0.024632636865341152 0.024650264168757017 2.847592910278374e-19 3.556251308414674</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="2.9750302996393185" sigma-channel="3.449663632429292" sigma-noise="0.3457845038304513" total="4.568429859784053">
        <stand>9.97550013472825e-07 1.1684000331908006e-05 2.9602655590623645 2.8118574943856183e-05 1.0119124654716402e-20 0.0011751048145232728 5.277061070282478e-16 0.29602655590623633</stand>
        <channel-parameters>0.022524491466334316 3.0842762896715645 0.02465121576260063 0.017169498218148102 0.018087076797504112 5.644891122331165e-16 1.544565303476851</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="6.094480457075868" sigma-channel="3.5531406708743054" sigma-noise="0.3062696168549336" total="7.061253553506576">
        <stand>4.901649370309695e-09 3.961917634450219e-09 0.0010858107610025923 9.534703420159393e-09 5.550716649029941e-22 6.094480359382973 3.7220120235651745e-19 0.00010858107610025919</stand>
        <channel-parameters>0.022537829969914804 0.0010321491505317648 8.54631087308485e-06 0.024658318170654826 0.024675734049907635 3.7454485497487166e-19 3.5528977867834226</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="2.9766969329605657" sigma-channel="3.96029737387919" sigma-noise="0.2992146101472991" total="4.963286139562865">
        <stand>6.1408652284791e-07 1.1690568569636186e-05 2.9619236057234817 2.8134381985927598e-05 9.473223081011098e-21 0.0018080831940971611 5.272326611747219e-16 0.2961923605723482</stand>
        <channel-parameters>0.022720324809355086 2.9847081789296435 0.024864930946610873 0.018245483008631172 0.01730529695556128 5.398033082716633e-16 2.602634343752795</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="6.093732310753886" sigma-channel="3.5563101744836634" sigma-noise="0.34240080823206037" total="7.063862530212481">
        <stand>2.137766889812208e-06 8.888190577419276e-09 0.0023339310730844417 2.139021274963781e-08 1.2403959420815204e-21 6.093731859330104 2.818126175786909e-19 0.0002333931073084442</stand>
        <channel-parameters>0.022515139971444966 0.00234973900944869 1.9155946614105155e-05 0.024632636865341152 0.024650264168757017 2.8358124724297306e-19 3.5560673786706007</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="2.975030343239267" sigma-channel="3.449439358069475" sigma-noise="0.3457845038304513" total="4.568260538901254">
        <stand>9.97550013472825e-07 1.1684000331908006e-05 2.960265591077159 2.8118574943856183e-05 9.257922556442665e-21 0.0012036833598587935 5.276550808039252e-16 0.2960265591077159</stand>
        <channel-parameters>0.022524491466334316 3.08407435459865 0.02465121576260063 0.017169498218148102 0.018087076797504112 5.644400564438862e-16 1.5444676400414283</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="6.094149078401526" sigma-channel="3.5529475366344037" sigma-noise="0.3062696168549336" total="7.0608703617944375">
        <stand>4.901649370309695e-09 3.9619176344500976e-09 0.0009217707364578879 9.534703420158099e-09 3.4078036154347455e-21 6.09414900799318 3.738510687786742e-19 9.217707364578874e-05</stand>
        <channel-parameters>0.022537829969914804 0.0010616687110753791 8.54631087308485e-06 0.024658318170654826 0.024675734049907635 3.762051101699172e-19 3.5527046306409047</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="0.2182775124535888" sigma-channel="0.17039165726157837" sigma-noise="0.2992146101472991" total="0.40768587445835547">
        <stand>1.6082905717150135e-06 1.1683652013206324e-05 0.12339862642315999 2.8117736684249944e-05 6.8764145608267465e-22 0.17962619430584936 9.28400161878779e-05 0.012339862642315997</stand>
        <channel-parameters>0.02272032480935508 0.12439881142702033 0.024850219968526925 0.018245340697067392 0.0173259146932637 9.505357230060399e-05 0.1085882920745747</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="0.2540696895727469" sigma-channel="0.25900869759286493" sigma-noise="0.34240080823206037" total="0.49887395809594265">
        <stand>2.826933911628464e-07 6.213998265635565e-09 6.537599016500137e-05 1.495453363315659e-08 5.543988507637177e-21 0.00012130469626361767 0.2540696521191033 6.5375990165001345e-06</stand>
        <channel-parameters>0.022515139971444966 6.0346970837227485e-05 1.3392491756319769e-05 0.02463264365897935 0.024650261010533563 0.25566416952358473 2.659962661630323e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="0.21818688916150814" sigma-channel="0.14980348635585627" sigma-noise="0.3457845038304513" total="0.43544635285602845">
        <stand>1.7116414640993512e-06 1.169301496576808e-05 0.12338143828314531 2.8140269453492025e-05 5.224793828365447e-21 0.17952801263482565 3.5268814298565495e-05 0.01233814382831453</stand>
        <channel-parameters>0.022524491466334312 0.12869694170953405 0.024670235077731827 0.017149560306793977 0.018080189317163577 3.772736165150199e-05 0.06435220599606385</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="0.2540954763364929" sigma-channel="0.25904639165127497" sigma-noise="0.3062696168549336" total="0.4748374693836648">
        <stand>2.8359297690074307e-06 8.200174685929823e-09 8.640719702767327e-05 1.973444196414682e-08 7.39198467684957e-21 6.090857326818108e-05 0.2540954541819004 8.640719702767328e-06</stand>
        <channel-parameters>0.022537829969914817 6.10164187999851e-05 1.768871757205417e-05 0.02465831291817356 0.02467573465575077 0.25569542611303586 1.760586514173278e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="0.21799995394020472" sigma-channel="0.1701388961991403" sigma-noise="0.2992146101472991" total="0.4074317204678514">
        <stand>1.6082905717150135e-06 1.1683652013206324e-05 0.12328256395031496 2.8117736684249944e-05 6.8764145608267465e-22 0.17936944834524335 5.92338406349041e-05 0.012328256395031495</stand>
        <channel-parameters>0.02272032480935508 0.12418808498353931 0.024850219968526925 0.018245340697067392 0.0173259146932637 6.064613498168982e-05 0.10843308305582885</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="0.25375452263176584" sigma-channel="0.2586956409050153" sigma-noise="0.34240080823206037" total="0.49855100627448357">
        <stand>2.826933911628464e-07 6.213998265636083e-09 6.546423098677046e-05 1.4954533633153525e-08 5.543988507637177e-21 0.000151635124356585 0.25375446879683333 6.546423098677041e-06</stand>
        <channel-parameters>0.022515139971444966 7.647405539612271e-05 1.3392491756319769e-05 0.02463264365897935 0.024650261010533563 0.25534700814022493 3.325046609336592e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="0.21803763896771094" sigma-channel="0.14960767363784902" sigma-noise="0.3457845038304513" total="0.4353042511935926">
        <stand>1.7116414640993512e-06 1.169301496576808e-05 0.12349743554736439 2.8140269453492025e-05 6.317159709055205e-22 0.17926593163776064 6.384735963408652e-05 0.012349743554736435</stand>
        <channel-parameters>0.022524491466334312 0.1285159646462097 0.024670235077731827 0.017149560306793977 0.018080189317163577 6.829808359921722e-05 0.06425826249352484</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="0.2537641249251826" sigma-channel="0.2587172930563971" sigma-noise="0.3062696168549336" total="0.47448071302629485">
        <stand>2.8359297690074307e-06 8.200174685929823e-09 8.636786361500611e-05 1.97344419641407e-08 2.7989068193896432e-21 6.075455704402358e-05 0.25376410279210604 8.636786361500613e-06</stand>
        <channel-parameters>0.022537829969914817 0.00011955346563758325 1.768871757205417e-05 0.02465831291817356 0.02467573465575077 0.25536198829109846 1.7561346140110862e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="0.8726936955002194" sigma-channel="0.6614483924007541" sigma-noise="0.2992146101472991" total="1.1351817673399145">
        <stand>1.6082905717150139e-06 1.1683652013206323e-05 0.4934204106023217 2.8117736684249937e-05 6.435589890589155e-21 0.7181196582824884 0.0003209508014220509 0.049342041060232156</stand>
        <channel-parameters>0.022720324809355083 0.49727915604285977 0.024850219968526925 0.018245340697067396 0.0173259146932637 0.0003286031332240447 0.43412035477018</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="1.015806006161811" sigma-channel="1.0230226149514288" sigma-noise="0.34240080823206037" total="1.481781166817299">
        <stand>2.826933911628464e-07 6.2139982656352485e-09 0.0002616363229426544 1.4954533633153588e-08 3.803642600709002e-21 0.0005307144271939217 1.015805833493008 2.6163632294265438e-05</stand>
        <channel-parameters>0.022515139971444966 0.0002655785101872528 1.3392491756319769e-05 0.02463264365897935 0.024650261010533563 1.022180936019299 1.1637476568080907e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="0.8725235434438781" sigma-channel="0.5767588869737605" sigma-noise="0.3457845038304513" total="1.1015966006920788">
        <stand>1.7116414640993512e-06 1.1693014965768082e-05 0.4936997504091846 2.814026945349204e-05 2.066213973837845e-21 0.717718929043705 0.00018394307519754356 0.04936997504091845</stand>
        <channel-parameters>0.022524491466334312 0.5145163012431496 0.02467023507773183 0.017149560306793977 0.018080189317163577 0.00019676552952758086 0.2572679087304469</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="1.0158848781696066" sigma-channel="1.0231248952670358" sigma-noise="0.3062696168549336" total="1.4739768367302544">
        <stand>2.83592976900743e-06 8.200174685929893e-09 0.00034556978752365626 1.9734441964142275e-08 1.1195627277558573e-20 0.00024340326873648806 1.01588478964291 3.455697875236563e-05</stand>
        <channel-parameters>0.02253782996991481 0.0003318712454563377 1.7688717572054166e-05 0.024658312918173563 0.02467573465575077 1.0222815477192373 7.035668206449201e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="0.8724161385591954" sigma-channel="0.6611880854579889" sigma-noise="0.2992146101472991" total="1.134816719164702">
        <stand>1.6082905717150139e-06 1.1683652013206323e-05 0.49330435089157815 2.8117736684249937e-05 2.7505658243306986e-21 0.7178629123218826 0.00028734462586907714 0.04933043508915779</stand>
        <channel-parameters>0.022720324809355083 0.49706842959937886 0.024850219968526925 0.018245340697067396 0.0173259146932637 0.0002941956959051306 0.43396514575143436</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="1.0154908392202968" sigma-channel="1.0227057189045528" sigma-noise="0.34240080823206037" total="1.4813463286815778">
        <stand>2.826933911628464e-07 6.213998265635766e-09 0.00026172456166443297 1.4954533633153588e-08 8.396720458168929e-21 0.0005610448552868891 1.0154906501707386 2.6172456166443296e-05</stand>
        <channel-parameters>0.022515139971444966 0.00028170559474614804 1.3392491756319769e-05 0.02463264365897935 0.024650261010533563 1.0218637746359396 1.230256051578725e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="0.8723742916484102" sigma-channel="0.5765555477584541" sigma-noise="0.3457845038304513" total="1.101371929671983">
        <stand>1.7116414640993512e-06 1.169301496576808e-05 0.4938157449128541 2.814026945349203e-05 6.659291831297772e-21 0.7174568480466402 0.00021252162053306454 0.04938157449128542</stand>
        <channel-parameters>0.022524491466334312 0.5143353241798254 0.02467023507773183 0.017149560306793977 0.018080189317163577 0.000227336251475296 0.2571739652279079</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="1.0155535267582771" sigma-channel="1.0227917530517727" sigma-noise="0.3062696168549336" total="1.4735172255628235">
        <stand>2.83592976900743e-06 8.200174685929893e-09 0.0003455304550470615 1.9734441964142275e-08 2.8706736609124542e-22 0.00024324925251233059 1.0155534382531155 3.4553045504706156e-05</stand>
        <channel-parameters>0.02253782996991481 0.00039040829229393577 1.7688717572054166e-05 0.024658312918173563 0.02467573465575077 1.0219481098972998 7.031216306286388e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="2.617803520027956" sigma-channel="1.9805196685721322" sigma-noise="0.2992146101472991" total="3.2961921682446587">
        <stand>1.6082905717150135e-06 1.1683652013206324e-05 1.4801451603107207 2.811773668424994e-05 3.663683242778285e-23 2.1541022288868605 0.0009292462287131793 0.14801451603107202</stand>
        <channel-parameters>0.022720324809355086 1.4916267416850983 0.024850219968526915 0.018245340697067392 0.01732591469326369 0.0009514019623532203 1.3022058552917946</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="3.047102851238522" sigma-channel="3.0665064342471653" sigma-noise="0.34240080823206037" total="4.336535000525554">
        <stand>2.826933911628465e-07 6.213998265636096e-09 0.0007849972165101081 1.4954533633154482e-08 1.4640435670653516e-20 0.0016224737096747328 3.0471023171567566 7.849972165101077e-05</stand>
        <channel-parameters>0.02251513997144497 0.0008128626151206538 1.3392491756319772e-05 0.02463264365897935 0.02465026101053357 3.0662256466745395 3.557751365194968e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="2.6174213606097605" sigma-channel="1.7260526947676234" sigma-noise="0.3457845038304513" total="3.1543175818519122">
        <stand>1.7116414640993514e-06 1.1693014965768082e-05 1.4812152575101019 2.8140269453492035e-05 8.928191064592618e-22 2.1528947061340493 0.0005804077709281518 0.14812152575101023</stand>
        <channel-parameters>0.02252449146633431 1.5433679266661242 0.024670235077731813 0.017149560306793977 0.018080189317163584 0.0006208673105304579 0.771709782688802</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="3.0473232830869286" sigma-channel="3.0667926180381357" sigma-noise="0.3062696168549336" total="4.3341893396465005">
        <stand>2.83592976900743e-06 8.200174685929309e-09 0.0010366700261002842 1.9734441964142907e-08 1.420983462151665e-20 0.0007300557899853066 3.047323017538936 0.0001036670026100284</stand>
        <channel-parameters>0.02253782996991481 0.0010541507832066111 1.7688717572054162e-05 0.024658312918173556 0.024675734655750754 3.0665112053357753 2.1102552719185577e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="2.617525976547489" sigma-channel="1.9802588929802194" sigma-noise="0.2992146101472991" total="3.295815059139959">
        <stand>1.6082905717150135e-06 1.1683652013206324e-05 1.4800291241709786 2.8117736684249944e-05 1.0391298999495541e-21 2.153845482926253 0.000895640053160205 0.14800291241709784</stand>
        <channel-parameters>0.022720324809355086 1.4914160152416172 0.024850219968526915 0.018245340697067392 0.01732591469326369 0.0009169945250343056 1.3020506462730488</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="3.0467876842969694" sigma-channel="3.0661893062257763" sigma-noise="0.34240080823206037" total="4.336089294315209">
        <stand>2.826933911628465e-07 6.213998265636359e-09 0.0007850854373111541 1.495453363315583e-08 1.2056829375832309e-20 0.0016528041377677 3.046787133834485 7.85085437311154e-05</stand>
        <channel-parameters>0.02251513997144497 0.0008289896996795488 1.3392491756319772e-05 0.02463264365897935 0.02465026101053357 3.0659084852911778 3.624259759965684e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="2.617272095347177" sigma-channel="1.7258488818428146" sigma-noise="0.3457845038304513" total="3.154082197269178">
        <stand>1.7116414640993514e-06 1.1693014965768082e-05 1.4813312284560136 2.8140269453492025e-05 2.063515708800122e-21 2.152632625136985 0.0006089863162636726 0.14813312284560134</stand>
        <channel-parameters>0.02252449146633431 1.5431869496027997 0.024670235077731813 0.017149560306793977 0.018080189317163584 0.0006514380324781728 0.7716158391862629</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="3.0469919316756" sigma-channel="3.0664592314980808" sigma-noise="0.3062696168549336" total="4.333720471874538">
        <stand>2.83592976900743e-06 8.20017468592972e-09 0.0010366307016118693 1.973444196414198e-08 1.1410927802127005e-20 0.0007299017737611494 3.046991666149141 0.00010366307016118692</stand>
        <channel-parameters>0.02253782996991481 0.001112687830044209 1.7688717572054162e-05 0.024658312918173556 0.024675734655750754 3.0661777675138366 2.1098100819022232e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="5.235468245071199" sigma-channel="3.96023979383368" sigma-noise="0.2992146101472991" total="6.571389225478759">
        <stand>1.608290571715013e-06 1.1683652013206324e-05 2.9602322627684354 2.811773668424994e-05 2.0393627324721936e-21 4.3080760847934165 0.0018416893696498707 0.2960232262768435</stand>
        <channel-parameters>0.022720324809355086 2.983148120148456 0.02485021996852693 0.018245340697067396 0.017325914693263705 0.0018856002060469825 2.6043341060742162</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="6.09404811894901" sigma-channel="6.132433278657509" sigma-noise="0.34240080823206037" total="8.652248187998888">
        <stand>2.826933911628464e-07 6.213998265635932e-09 0.0015700385736673503 1.4954533633154025e-08 1.2487430424969176e-20 0.0032601126333959484 6.094047042652376 0.00015700385736673508</stand>
        <channel-parameters>0.022515139971444966 0.001633788772520755 1.3392491756319772e-05 0.02463264365897935 0.02465026101053357 6.132292712657397 7.14875692777526e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="5.23476810669198" sigma-channel="3.4512486327096354" sigma-noise="0.3457845038304513" total="6.279608361889213">
        <stand>1.7116414640993514e-06 1.1693014965768082e-05 2.9624885402539434 2.8140269453492025e-05 9.244361146447876e-22 4.305658371769569 0.0011751048145240636 0.2962488540253943</stand>
        <channel-parameters>0.022524491466334316 3.0866453648005865 0.024670235077731827 0.017149560306793977 0.018080189317163577 0.0012570199820347728 1.543372593626334</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="6.0944808904662064" sigma-channel="6.1329966886943295" sigma-noise="0.3062696168549336" total="8.651597932521012">
        <stand>2.83592976900743e-06 8.200174685929785e-09 0.002073320376473911 1.973444196414173e-08 1.3348632523242915e-20 0.0014600345718585345 6.094480359382973 0.00020733203764739108</stand>
        <channel-parameters>0.022537829969914804 0.0021375700898320213 1.7688717572054166e-05 0.024658312918173553 0.02467573465575077 6.132855691760579 4.2202879488289955e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="5.235190747029167" sigma-channel="3.959978974176021" sigma-noise="0.2992146101472991" total="6.571010958491971">
        <stand>1.608290571715013e-06 1.1683652013206324e-05 2.9601163061949625 2.8117736684249937e-05 1.6207461851911856e-21 4.307819338832809 0.0018080831940968975 0.29601163061949626</stand>
        <channel-parameters>0.022720324809355086 2.9829373937049746 0.02485021996852693 0.018245340697067396 0.017325914693263705 0.0018511927687280688 2.6041788970554696</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="6.093732952007437" sigma-channel="6.132116128862381" sigma-noise="0.34240080823206037" total="8.651801420612554">
        <stand>2.826933911628464e-07 6.213998265636032e-09 0.0015701267339751736 1.4954533633155713e-08 1.4640435670653516e-20 0.0032904430614889156 6.093731859330103 0.0001570126733975174</stand>
        <channel-parameters>0.022515139971444966 0.00164991585707965 1.3392491756319772e-05 0.02463264365897935 0.02465026101053357 6.131975551274034 7.215265322545933e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="5.234618795974413" sigma-channel="3.451044775204628" sigma-noise="0.3457845038304513" total="6.27937185574521">
        <stand>1.7116414640993514e-06 1.1693014965768082e-05 2.9626044316782885 2.8140269453492035e-05 4.441624591316572e-23 4.305396290772502 0.0012036833598595847 0.29626044316782885</stand>
        <channel-parameters>0.022524491466334316 3.086464387737262 0.024670235077731827 0.017149560306793977 0.018080189317163577 0.001287590703982488 1.5432786501237947</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="6.094149539054889" sigma-channel="6.132663279221259" sigma-noise="0.3062696168549336" total="8.651128167983655">
        <stand>2.83592976900743e-06 8.20017468592951e-09 0.0020732810789503963 1.973444196414164e-08 1.2487430424969176e-20 0.0014598805556343768 6.09414900799318 0.00020732810789503953</stand>
        <channel-parameters>0.022537829969914804 0.002196107136669619 1.7688717572054166e-05 0.024658312918173553 0.02467573465575077 6.132522253938643 4.219842758812685e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="0.2182112639385922" sigma-channel="0.17037478971751527" sigma-noise="0.2992146101472991" total="0.407643358349631">
        <stand>1.6082905717150139e-06 1.1683652013206324e-05 0.12328256395031496 2.8117736684249944e-05 9.866622238970401e-21 0.17962619430584942 9.284001618785589e-05 0.012328256395031496</stand>
        <channel-parameters>0.02272032480935508 0.1243757065965686 0.024850219968526925 0.018245340697067392 0.0173259146932637 9.505357230058148e-05 0.10858829207457467</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="0.25406968959569515" sigma-channel="0.25900870275194743" sigma-noise="0.34240080823206037" total="0.4988739607861566">
        <stand>2.8269339116284623e-07 6.213998265637774e-09 6.546423098679182e-05 1.495453363315902e-08 5.543988507637177e-21 0.0001213046962636177 0.2540696521191033 6.54642309867918e-06</stand>
        <channel-parameters>0.022515139971444966 7.94622640318323e-05 1.3392491756324141e-05 0.02463264365897935 0.024650261010533563 0.25566416952358473 2.6599626634477715e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="0.21825316091336147" sigma-channel="0.14981568477599075" sigma-noise="0.3457845038304513" total="0.43548375944786283">
        <stand>1.7116414640993503e-06 1.1693014965768079e-05 0.12349743554736439 2.814026945349204e-05 3.968539008736726e-21 0.17952801263482568 3.526881429854348e-05 0.012349743554736435</stand>
        <channel-parameters>0.022524491466334312 0.1287111404887588 0.024670235077731827 0.017149560306793977 0.018080189317163577 3.772736165147845e-05 0.06435220599606388</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="0.25409547632298657" sigma-channel="0.25904640032495363" sigma-noise="0.3062696168549336" total="0.474837474108341">
        <stand>2.8359297690074307e-06 8.200174685931314e-09 8.636786361502754e-05 1.9734441964139373e-08 2.7989068193896432e-21 6.090857326818108e-05 0.2540954541819004 8.636786361502754e-06</stand>
        <channel-parameters>0.022537829969914817 9.064642156780913e-05 1.7688717572058536e-05 0.02465831291817356 0.02467573465575077 0.25569542611303586 1.760586512359095e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="0.21806626665117199" sigma-channel="0.17015576165087787" sigma-noise="0.2992146101472991" total="0.40747424802037563">
        <stand>1.6082905717150139e-06 1.1683652013206326e-05 0.12339862642315999 2.8117736684249944e-05 8.505689190869306e-21 0.1793694483452433 5.923384063488215e-05 0.012339862642315997</stand>
        <channel-parameters>0.02272032480935508 0.12421118981399104 0.024850219968526925 0.018245340697067392 0.0173259146932637 6.064613498166734e-05 0.10843308305582885</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="0.2537545226087891" sigma-channel="0.2586956359604914" sigma-noise="0.34240080823206037" total="0.4985510036970999">
        <stand>2.8269339116284623e-07 6.2139982656382925e-09 6.53759901650227e-05 1.495453363315902e-08 5.543988507637177e-21 0.00015163512435658501 0.25375446879683333 6.537599016502271e-06</stand>
        <channel-parameters>0.022515139971444966 5.7358762201562474e-05 1.3392491756324141e-05 0.02463264365897935 0.024650261010533563 0.25534700814022493 3.325046611150179e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="0.21797130168881512" sigma-channel="0.14959547678093987" sigma-noise="0.3457845038304513" total="0.4352668355417221">
        <stand>1.7116414640993503e-06 1.1693014965768079e-05 0.12338143828314531 2.814026945349204e-05 6.245388487232007e-22 0.17926593163776067 6.384735963406457e-05 0.012338143828314527</stand>
        <channel-parameters>0.022524491466334312 0.1285017658669849 0.024670235077731827 0.017149560306793977 0.018080189317163577 6.829808359919372e-05 0.06425826249352487</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="0.25376412493870654" sigma-channel="0.25871728106106034" sigma-noise="0.3062696168549336" total="0.4744807064929016">
        <stand>2.8359297690074307e-06 8.200174685931314e-09 8.640719702769468e-05 1.9734441964142434e-08 7.39198467684957e-21 6.075455704402357e-05 0.25376410279210604 8.640719702769464e-06</stand>
        <channel-parameters>0.022537829969914817 8.992346286980383e-05 1.7688717572058536e-05 0.02465831291817356 0.02467573465575077 0.25536198829109846 1.756134612200996e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="0.8726274244977195" sigma-channel="0.6614310222859223" sigma-noise="0.2992146101472991" total="1.135120699376645">
        <stand>1.6082905717150139e-06 1.1683652013206326e-05 0.49330435089157815 2.8117736684249937e-05 2.7218660962021915e-21 0.7181196582824884 0.00032095080142196305 0.04933043508915781</stand>
        <channel-parameters>0.022720324809355083 0.4972560512124082 0.024850219968526925 0.018245340697067396 0.0173259146932637 0.0003286031332239547 0.43412035477018</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="1.0158060061847694" sigma-channel="1.0230226200923789" sigma-noise="0.34240080823206037" total="1.4817811703823527">
        <stand>2.8269339116284623e-07 6.213998265637357e-09 0.0002617245616645184 1.4954533633157195e-08 8.396720458168929e-21 0.0005307144271939218 1.015805833493008 2.6172456166451834e-05</stand>
        <channel-parameters>0.022515139971444966 0.0002846938033819245 1.3392491756324134e-05 0.02463264365897935 0.024650261010533563 1.022180936019299 1.1637476575345063e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="0.8725898381813212" sigma-channel="0.5767715534867806" sigma-noise="0.3457845038304513" total="1.101655741916743">
        <stand>1.7116414640993505e-06 1.1693014965768079e-05 0.4938157449128541 2.814026945349203e-05 2.498155394892803e-21 0.717718929043705 0.00018394307519745555 0.0493815744912854</stand>
        <channel-parameters>0.022524491466334312 0.5145305000223744 0.02467023507773183 0.017149560306793977 0.018080189317163577 0.00019676552952748672 0.2572679087304469</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="1.015884878156094" sigma-channel="1.023124905307173" sigma-noise="0.3062696168549336" total="1.4739768436900567">
        <stand>2.83592976900743e-06 8.200174685931205e-09 0.00034553045504714713 1.9734441964143095e-08 2.8706736609124542e-22 0.00024340326873648806 1.01588478964291 3.45530455047147e-05</stand>
        <channel-parameters>0.02253782996991481 0.0003615012482242286 1.7688717572058536e-05 0.024658312918173563 0.02467573465575077 1.0222815477192373 7.03566819919718e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="0.8724824256103064" sigma-channel="0.661205455398707" sigma-noise="0.2992146101472991" total="1.1348777996654333">
        <stand>1.6082905717150139e-06 1.1683652013206326e-05 0.4934204106023217 2.8117736684249937e-05 6.464289618717663e-21 0.7178629123218826 0.00028734462586898926 0.04934204106023217</stand>
        <channel-parameters>0.022720324809355083 0.49709153442983056 0.024850219968526925 0.018245340697067396 0.0173259146932637 0.0002941956959050406 0.4339651457514342</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="1.0154908391973314" sigma-channel="1.022705713817862" sigma-noise="0.34240080823206037" total="1.4813463251540373">
        <stand>2.8269339116284623e-07 6.213998265637357e-09 0.00026163632294273987 1.495453363316026e-08 3.803642600709002e-21 0.0005610448552868891 1.0154906501707386 2.6163632294273983e-05</stand>
        <channel-parameters>0.022515139971444966 0.0002625903015516546 1.3392491756324134e-05 0.02463264365897935 0.024650261010533563 1.0218637746359396 1.2302560523047354e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="0.8723079805295961" sigma-channel="0.5765428813065209" sigma-noise="0.3457845038304513" total="1.1013127757227366">
        <stand>1.7116414640993505e-06 1.1693014965768079e-05 0.4936997504091846 2.814026945349203e-05 2.094922462567124e-21 0.7174568480466403 0.00021252162053297672 0.04936997504091845</stand>
        <channel-parameters>0.022524491466334312 0.5143211254006004 0.02467023507773183 0.017149560306793977 0.018080189317163577 0.00022733625147520204 0.257173965227908</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="1.0155535267717941" sigma-channel="1.0227917421709356" sigma-noise="0.3062696168549336" total="1.4735172180195772">
        <stand>2.83592976900743e-06 8.200174685931205e-09 0.00034556978752374185 1.9734441964143095e-08 1.1195627277558573e-20 0.00024324925251233053 1.0155534382531155 3.455697875237418e-05</stand>
        <channel-parameters>0.02253782996991481 0.0003607782895262233 1.7688717572058536e-05 0.024658312918173563 0.02467573465575077 1.0219481098972998 7.031216299038556e-08</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="2.617737257136752" sigma-channel="1.9805022672466126" sigma-noise="0.2992146101472991" total="3.296129087413965">
        <stand>1.6082905717150135e-06 1.1683652013206324e-05 1.4800291241709786 2.8117736684249944e-05 1.389256070396414e-22 2.1541022288868588 0.0009292462287129154 0.14800291241709784</stand>
        <channel-parameters>0.022720324809355086 1.4916036368546466 0.024850219968526915 0.018245340697067392 0.01732591469326369 0.0009514019623529502 1.3022058552917943</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="3.0471028512614784" sigma-channel="3.0665064393737826" sigma-noise="0.34240080823206037" total="4.336535004166884">
        <stand>2.8269339116284623e-07 6.213998265637305e-09 0.0007850854373114106 1.495453363315601e-08 1.2056829375832309e-20 0.0016224737096747323 3.0471023171567566 7.850854373114105e-05</stand>
        <channel-parameters>0.02251513997144497 0.0008319779083155037 1.3392491756324131e-05 0.02463264365897935 0.02465026101053357 3.0662256466745395 3.55775136737391e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="2.6174876473419553" sigma-channel="1.726065390765103" sigma-noise="0.3457845038304513" total="3.1543795333272886">
        <stand>1.7116414640993505e-06 1.1693014965768079e-05 1.4813312284560136 2.814026945349204e-05 1.2178987192994672e-22 2.1528947061340507 0.000580407770927888 0.14813312284560134</stand>
        <channel-parameters>0.02252449146633431 1.5433821254453493 0.024670235077731813 0.017149560306793977 0.018080189317163584 0.0006208673105301757 0.7717097826888021</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="3.047323283073417" sigma-channel="3.0667926283660134" sigma-noise="0.3062696168549336" total="4.334189346944817">
        <stand>2.83592976900743e-06 8.200174685931292e-09 0.001036630701612126 1.973444196414383e-08 1.1410927802127005e-20 0.0007300557899853066 3.047323017538936 0.00010366307016121259</stand>
        <channel-parameters>0.02253782996991481 0.0010837807859746804 1.7688717572058546e-05 0.024658312918173556 0.024675734655750754 3.0665112053357753 2.1102552697433366e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="2.6175922447871427" sigma-channel="1.9802762942552754" sigma-noise="0.2992146101472991" total="3.295878144665667">
        <stand>1.6082905717150135e-06 1.1683652013206324e-05 1.4801451603107207 2.811773668424993e-05 4.484201111067654e-22 2.153845482926253 0.0008956400531599414 0.14801451603107202</stand>
        <channel-parameters>0.022720324809355086 1.4914391200720691 0.024850219968526915 0.018245340697067392 0.01732591469326369 0.0009169945250340357 1.3020506462730481</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="3.046787684274011" sigma-channel="3.0661893011172583" sigma-noise="0.34240080823206037" total="4.336089290686679">
        <stand>2.8269339116284623e-07 6.21399826563749e-09 0.0007849972165103645 1.4954533633155405e-08 1.4640435670653516e-20 0.0016528041377677 3.046787133834485 7.849972165103645e-05</stand>
        <channel-parameters>0.02251513997144497 0.0008098744064852337 1.3392491756324131e-05 0.02463264365897935 0.02465026101053357 3.0659084852911778 3.624259762144035e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="2.617205803155636" sigma-channel="1.7258361858583509" sigma-noise="0.3457845038304513" total="3.1540202408321525">
        <stand>1.7116414640993505e-06 1.1693014965768074e-05 1.4812152575101019 2.8140269453492042e-05 8.484291423484116e-22 2.1526326251369854 0.0006089863162634087 0.14812152575101023</stand>
        <channel-parameters>0.02252449146633431 1.5431727508235753 0.024670235077731813 0.017149560306793977 0.018080189317163584 0.0006514380324778906 0.7716158391862629</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="3.0469919316891128" sigma-channel="3.066459220889763" sigma-noise="0.3062696168549336" total="4.333720464377793">
        <stand>2.83592976900743e-06 8.200174685931312e-09 0.0010366700261005405 1.9734441964143813e-08 1.420983462151665e-20 0.0007299017737611489 3.046991666149141 0.00010366700261005408</stand>
        <channel-parameters>0.02253782996991481 0.001083057827276675 1.7688717572058546e-05 0.024658312918173556 0.024675734655750754 3.0661777675138366 2.1098100797275897e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="5.235402026280477" sigma-channel="3.960222389580489" sigma-noise="0.2992146101472991" total="6.571325979940572">
        <stand>1.6082905717150132e-06 1.1683652013206328e-05 2.9601163061949625 2.811773668424993e-05 1.5023729475622516e-21 4.308076084793416 0.0018416893696493433 0.29601163061949626</stand>
        <channel-parameters>0.022720324809355086 2.9831250153180044 0.02485021996852693 0.018245340697067396 0.017325914693263705 0.0018856002060464424 2.6043341060742153</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="6.09404811897195" sigma-channel="6.132433283779953" sigma-noise="0.34240080823206037" total="8.652248191645667">
        <stand>2.8269339116284634e-07 6.213998265637507e-09 0.0015701267339756865 1.4954533633155167e-08 1.4640435670653516e-20 0.003260112633395949 6.094047042652376 0.00015701267339756863</stand>
        <channel-parameters>0.022515139971444966 0.0016529040657158724 1.3392491756324138e-05 0.02463264365897935 0.02465026101053357 6.132292712657397 7.148756932132868e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="5.2348343493350455" sigma-channel="3.451261331480694" sigma-noise="0.3457845038304513" total="6.279670561919728">
        <stand>1.7116414640993512e-06 1.1693014965768079e-05 2.9626044316782885 2.814026945349204e-05 3.754092642743545e-22 4.305658371769569 0.001175104814523536 0.29626044316782885</stand>
        <channel-parameters>0.022524491466334316 3.0866595635798113 0.024670235077731827 0.017149560306793977 0.018080189317163577 0.0012570199820342084 1.543372593626334</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="6.094480890452704" sigma-channel="6.1329966990930265" sigma-noise="0.3062696168549336" total="8.651597939882992">
        <stand>2.83592976900743e-06 8.200174685931246e-09 0.0020732810789509093 1.9734441964143807e-08 1.2487430424969176e-20 0.0014600345718585345 6.094480359382973 0.00020732810789509087</stand>
        <channel-parameters>0.022537829969914804 0.0021672000926003573 1.7688717572058533e-05 0.024658312918173553 0.02467573465575077 6.132855691760579 4.2202879444788545e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="5.235256968492278" sigma-channel="3.9599963784043375" sigma-noise="0.2992146101472991" total="6.571074206402484">
        <stand>1.6082905717150132e-06 1.1683652013206324e-05 2.9602322627684354 2.811773668424994e-05 1.458009265253717e-21 4.307819338832809 0.0018080831940963699 0.2960232262768435</stand>
        <channel-parameters>0.022720324809355086 2.9829604985354266 0.02485021996852693 0.018245340697067396 0.017325914693263705 0.0018511927687275287 2.6041788970554705</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="6.093732951984496" sigma-channel="6.132116123748987" sigma-noise="0.34240080823206037" total="8.651801416972187">
        <stand>2.8269339116284634e-07 6.213998265637677e-09 0.0015700385736678632 1.495453363315592e-08 1.2487430424969176e-20 0.003290443061488916 6.093731859330103 0.00015700385736678628</stand>
        <channel-parameters>0.022515139971444966 0.0016308005638856024 1.3392491756324138e-05 0.02463264365897935 0.02465026101053357 6.131975551274034 7.215265326903018e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="5.234552550603546" sigma-channel="3.45103207643973" sigma-noise="0.3457845038304513" total="6.279309653197179">
        <stand>1.7116414640993512e-06 1.1693014965768076e-05 2.9624885402539434 2.814026945349204e-05 8.598354445533311e-22 4.305396290772503 0.0012036833598590571 0.2962488540253943</stand>
        <channel-parameters>0.022524491466334316 3.0864501889580374 0.024670235077731827 0.017149560306793977 0.018080189317163577 0.0012875907039819237 1.543278650123795</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="6.0941495390683915" sigma-channel="6.1326632686823315" sigma-noise="0.3062696168549336" total="8.65112816052227">
        <stand>2.83592976900743e-06 8.200174685931167e-09 0.002073320376474424 1.973444196414454e-08 1.3348632523242915e-20 0.0014598805556343768 6.09414900799318 0.00020733203764744244</stand>
        <channel-parameters>0.022537829969914804 0.0021664771339023527 1.7688717572058533e-05 0.024658312918173553 0.02467573465575077 6.132522253938643 4.219842754463089e-07</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="0.2539596833067542" sigma-channel="0.18859193922057652" sigma-noise="0.2992146101472991" total="0.4354214317300478">
        <stand>2.3466591480518778e-06 4.9522323939840965e-09 5.6255655861004076e-06 1.1917983032684739e-08 2.9783239231966716e-21 0.17962619430584936 0.17952702032561482 5.625565586100418e-07</stand>
        <channel-parameters>0.02272032480935508 5.277280511856316e-05 1.0533013494980799e-05 0.025818382788988518 0.024473288013160104 0.18380742816652978 4.6026230241288325e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="0.17544790591846066" sigma-channel="0.18699531379863818" sigma-noise="0.34240080823206037" total="0.4277704157042564">
        <stand>2.4937057357362356e-06 1.653711633668183e-05 0.17457711736825246 3.979802566406821e-05 4.586174504051727e-24 0.00012130469626363324 9.749395558803148e-05 0.017457711736825244</stand>
        <channel-parameters>0.022515139971444966 0.182181280252243 0.035641013200322674 3.9833042573682375e-06 2.2511356714397114e-05 9.810581854655585e-05 7.078874200029245e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="0.2539925309745565" sigma-channel="0.19669687570011618" sigma-noise="0.3457845038304513" total="0.47198388721472195">
        <stand>2.0066418968533026e-06 3.2276838213465866e-09 9.219889400901791e-05 7.767705139294655e-09 6.674316261621457e-21 0.17952801263482568 0.1796716167918066 9.219889400901791e-06</stand>
        <channel-parameters>0.022524491466334312 3.236347420209546e-05 6.809853477682725e-06 0.024276713640289556 0.025564140974552507 0.1921963128057377 1.7763474584585747e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="0.17546005801733808" sigma-channel="0.18704420972369665" sigma-noise="0.3062696168549336" total="0.39946570135504456">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 0.17458923562206471 3.980080277742381e-05 3.784579533429505e-24 6.09085732681655e-05 0.00010575003441997757 0.017458923562206467</stand>
        <channel-parameters>0.022537829969914817 0.18222202900911577 0.0356749464084258 1.8133498458573127e-05 6.323642491672175e-06 0.00010641591444263808 3.5507848012316825e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="0.25358668439465654" sigma-channel="0.18832173406407204" sigma-noise="0.2992146101472991" total="0.4350869625129836">
        <stand>2.3466591480518778e-06 4.9522323939840965e-09 0.00011043690725892475 1.19179830326878e-08 1.2164479638116526e-20 0.17936944834524335 0.179256227726731 1.1043690725892475e-05</stand>
        <channel-parameters>0.02272032480935508 5.259322938270128e-05 1.0533013494980799e-05 0.025818382788988518 0.024473288013160104 0.18353017914252726 4.596044335123013e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="0.17544783856335336" sigma-channel="0.1867565309924854" sigma-noise="0.34240080823206037" total="0.42766606061606977">
        <stand>2.4937057357362356e-06 1.653711633668183e-05 0.17457702912743073 3.979802566406821e-05 1.0074690887601692e-25 0.00015163512435660055 9.33263871110518e-05 0.01745770291274307</stand>
        <channel-parameters>0.022515139971444966 0.1819361738252173 0.035641013200322674 3.9833042573682375e-06 2.2511356714397114e-05 9.39120947991002e-05 8.848840998647876e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="0.25361453012959934" sigma-channel="0.19641209544338337" sigma-noise="0.3457845038304513" total="0.4716619172867252">
        <stand>2.0066418968533026e-06 3.227683821347104e-09 2.3798370210060092e-05 7.767705139294655e-09 2.0812384041615294e-21 0.17926593163776067 0.17939915013971064 2.3798370210060122e-06</stand>
        <channel-parameters>0.022524491466334312 3.863634397282655e-05 6.809853477682725e-06 0.024276713640289556 0.025564140974552507 0.19190485282541123 1.7737542870297025e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="0.17546012642051184" sigma-channel="0.18678390051833377" sigma-noise="0.3062696168549336" total="0.39934391151589205">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 0.17458927495547732 3.980080277742381e-05 4.905936432223433e-24 6.075455704400802e-05 0.00014606209633240795 0.017458927495547737</stand>
        <channel-parameters>0.022537829969914817 0.18195479297051229 0.0356749464084258 1.8133498458573127e-05 6.323642491672175e-06 0.00014698181075660762 3.541806123214161e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="1.015279209472906" sigma-channel="0.736025271622987" sigma-noise="0.2992146101472991" total="1.28920690991835">
        <stand>2.346659148051878e-06 4.952232393984717e-09 0.00015159282797383203 1.1917983032686574e-08 6.459015737053022e-21 0.7181196582824884 0.7177018924041336 1.5159282797383201e-05</stand>
        <channel-parameters>0.022720324809355083 0.00021082185687045985 1.0533013494980799e-05 0.025818382788988525 0.024473288013160104 0.7348138391301153 0.000184006240630066</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="0.7017915002199602" sigma-channel="0.7295766240902237" sigma-noise="0.34240080823206037" total="1.0686588200533593">
        <stand>2.493705735736236e-06 1.653711633668183e-05 0.6983083371107274 3.979802566406821e-05 4.888415230679778e-24 0.000530714427193984 0.00038372446963665644 0.06983083371107271</stand>
        <channel-parameters>0.022515139971444966 0.7283574613684332 0.035641013200322674 3.983304257368237e-06 2.251135671439711e-05 0.00038613268856504 0.0003097044699804492</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="1.0154030974325636" sigma-channel="0.7694861950988238" sigma-noise="0.3457845038304513" total="1.3201209709009931">
        <stand>2.0066418968533026e-06 3.227683821346618e-09 0.00019479829943268916 7.76770513929219e-09 3.73187575918619e-21 0.717718929043705 0.7182777671890824 1.947982994326891e-05</stand>
        <channel-parameters>0.022524491466334312 0.0001388632014644785 6.8098534776827275e-06 0.024276713640289552 0.025564140974552504 0.768348061252461 7.101500076690992e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="0.7018403104623826" sigma-channel="0.7297085744623786" sigma-noise="0.3062696168549336" total="1.0577596623251986">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 0.6983570014888458 3.980080277742381e-05 6.167462943366601e-24 0.0002434032687364258 0.0004834682305485559 0.06983570014888457</stand>
        <channel-parameters>0.02253782996991481 0.7284872619785578 0.03567494640842579 1.8133498458573124e-05 6.323642491672176e-06 0.00048651250224150677 0.00014189671187900447</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="1.0149062105509024" sigma-channel="0.735748479030285" sigma-noise="0.2992146101472991" total="1.2887551449114647">
        <stand>2.346659148051878e-06 4.952232393983164e-09 0.0002676525387174652 1.1917983032691168e-08 7.320217835326758e-21 0.7178629123218826 0.7174310998052499 2.676525387174651e-05</stand>
        <channel-parameters>0.022720324809355083 0.00021064228113459792 1.0533013494980799e-05 0.025818382788988525 0.024473288013160104 0.7345365901061128 0.0001839404537400078</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="0.701791432866961" sigma-channel="0.7293319329096128" sigma-noise="0.34240080823206037" total="1.0684917393621265">
        <stand>2.493705735736236e-06 1.653711633668183e-05 0.6983082488720055 3.979802566406821e-05 2.6457014330919227e-24 0.0005610448552869513 0.0003795569011596768 0.06983082488720055</stand>
        <channel-parameters>0.022515139971444966 0.7281123549414077 0.035641013200322674 3.983304257368237e-06 2.251135671439711e-05 0.0003819389648175844 0.00032740413796663546</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="1.0150250965785985" sigma-channel="0.7691951675308161" sigma-noise="0.3457845038304513" total="1.319660591033325">
        <stand>2.0066418968533026e-06 3.227683821347136e-09 7.880379576314205e-05 7.767705139293722e-09 8.324953616646118e-21 0.7174568480466403 0.7180053005369864 7.8803795763142e-06</stand>
        <channel-parameters>0.022524491466334312 0.00014513607123520957 6.8098534776827275e-06 0.024276713640289552 0.025564140974552504 0.7680566012721345 7.098906905262119e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="0.7018403788646183" sigma-channel="0.7294418140267522" sigma-noise="0.3062696168549336" total="1.0575756973682486">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 0.6983570408213225 3.980080277742381e-05 3.9247491457787466e-24 0.0002432492525122684 0.0005237802924609863 0.06983570408213223</stand>
        <channel-parameters>0.02253782996991481 0.7282200259399543 0.03567494640842579 1.8133498458573124e-05 6.323642491672176e-06 0.0005270783985554762 0.00014180692509882926</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="3.0454646249855104" sigma-channel="2.2045685678533475" sigma-noise="0.2992146101472991" total="3.7715390406743365">
        <stand>2.3466591480518778e-06 4.95223239398422e-09 0.000570849980165851 1.1917983032684949e-08 9.688523605579533e-21 2.154102228886859 2.1528348846135175 5.70849980165851e-05</stand>
        <channel-parameters>0.022720324809355086 0.0006322859948755179 1.053301349498079e-05 0.025818382788988507 0.02447328801316012 2.2041642683663434 0.0005519529350001399</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="2.105374429312068" sigma-channel="2.185234467008571" sigma-noise="0.34240080823206037" total="3.053700947519471">
        <stand>2.4937057357362365e-06 1.6537116336681826e-05 2.0949249230844993 3.979802566406821e-05 6.0973781371919804e-24 0.0016224737096749192 0.00114700584043299 0.20949249230845002</stand>
        <channel-parameters>0.02251513997144497 2.1848272776782744 0.03564101320032268 3.983304257368239e-06 2.251135671439712e-05 0.0011542043419476644 0.000946813077927534</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="3.045831286961918" sigma-channel="2.305132442797743" sigma-noise="0.3457845038304513" total="3.835399683287787">
        <stand>2.0066418968533026e-06 3.2276838213467876e-09 0.00046838861574937285 7.76770513929688e-09 7.966119409032062e-21 2.1528947061340507 2.1545608349151513 4.683886157493726e-05</stand>
        <channel-parameters>0.02252449146633431 0.00042286247416416646 6.809853477682724e-06 0.02427671364028955 0.025564140974552497 2.3047527237770566 0.00021301907058644102</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="2.105520995489006" sigma-channel="2.18560250464158" sigma-noise="0.3062696168549336" total="3.050225901297973">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 2.0950710438030082 3.980080277742381e-05 7.35890464833515e-24 0.0007300557899851198 0.0014907167535580983 0.2095071043803008</stand>
        <channel-parameters>0.02253782996991481 2.1851945498970706 0.0356749464084258 1.813349845857312e-05 6.323642491672175e-06 0.0015001034030384898 0.0004256003488568382</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="3.045091626058037" sigma-channel="2.204291369612923" sigma-noise="0.2992146101472991" total="3.7710758194664287">
        <stand>2.3466591480518778e-06 4.952232393984462e-09 0.0006868861199080405 1.1917983032683798e-08 7.212567573042541e-21 2.153845482926253 2.152564092014633 6.868861199080403e-05</stand>
        <channel-parameters>0.022720324809355086 0.0006321064191396556 1.053301349498079e-05 0.025818382788988507 0.02447328801316012 2.2038870193423405 0.0005518871481100816</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="2.105374361977079" sigma-channel="2.1849894117891235" sigma-noise="0.34240080823206037" total="3.0535255438883984">
        <stand>2.4937057357362365e-06 1.6537116336681832e-05 2.0949248348636984 3.979802566406821e-05 7.35890464833515e-24 0.0016528041377678866 0.0011428382719560102 0.20949248348636984</stand>
        <channel-parameters>0.02251513997144497 2.1845821712512477 0.03564101320032268 3.983304257368239e-06 2.251135671439712e-05 0.001150010618200209 0.0009645127459137198</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="3.045453286110603" sigma-channel="2.304841031992006" sigma-noise="0.3457845038304513" total="3.834924356975652">
        <stand>2.0066418968533026e-06 3.2276838213465332e-09 0.00035241766983812073 7.767705139297166e-09 1.0119124654716402e-20 2.1526326251369854 2.154288368263056 3.524176698381205e-05</stand>
        <channel-parameters>0.02252449146633431 0.00042913534393489763 6.809853477682724e-06 0.02427671364028955 0.025564140974552497 2.3044612637967306 0.00021299313887215227</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="2.1055210638832143" sigma-channel="2.1853353466952643" sigma-noise="0.3062696168549336" total="3.050034525407882">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 2.095071083127497 3.980080277742381e-05 6.202505346453911e-24 0.0007299017737609623 0.001531028815470528 0.20950710831274966</stand>
        <channel-parameters>0.02253782996991481 2.1849273138584664 0.0356749464084258 1.813349845857312e-05 6.323642491672175e-06 0.0015406692993524586 0.000425510562076663</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="6.090742749669244" sigma-channel="4.408392321883501" sigma-noise="0.2992146101472991" total="7.524666071608458">
        <stand>2.346659148051878e-06 4.952232393984183e-09 0.001199757813337681 1.1917983032684589e-08 1.1410927802127005e-20 4.308076084793415 4.305534372927593 0.00011997578133376807</stand>
        <channel-parameters>0.022720324809355086 0.0012644822018831041 1.05330134949808e-05 0.02581838278898853 0.024473288013160104 4.408189912220686 0.0011038729765552504</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="4.210748824178905" sigma-channel="4.369736384510369" sigma-noise="0.34240080823206037" total="6.078012836767932">
        <stand>2.493705735736235e-06 1.6537116336681826e-05 4.189849802028352 3.979802566406821e-05 4.310215579739159e-24 0.003260112633396322 0.00229192789662749 0.41898498020283514</stand>
        <channel-parameters>0.022515139971444966 4.369532002143036 0.03564101320032266 3.9833042573682375e-06 2.251135671439712e-05 0.002306311822021601 0.001902475989848161</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="6.091473572652704" sigma-channel="4.609549668335883" sigma-noise="0.3457845038304513" total="7.646800988274182">
        <stand>2.0066418968533026e-06 3.227683821346727e-09 0.0008787519977600212 7.767705139296306e-09 1.0334425179284836e-20 4.305658371769569 4.308985436504255 8.787519977600212e-05</stand>
        <channel-parameters>0.022524491466334316 0.0008488613832136986 6.809853477682728e-06 0.02427671364028955 0.025564140974552497 4.60935971756395 0.00042602517531573774</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="4.211042024381594" sigma-channel="4.37046032812991" sigma-noise="0.3062696168549336" total="6.0768083307830025">
        <stand>1.3628930306004697e-06 1.653827029962033e-05 4.190142107281743 3.980080277742381e-05 6.0973781371919804e-24 0.0014600345718581615 0.003001589538072411 0.41901421072817424</stand>
        <channel-parameters>0.022537829969914804 4.370255481774839 0.03567494640842579 1.8133498458573127e-05 6.3236424916721765e-06 0.0030204897542339634 0.000851155804323589</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="6.090369750725124" sigma-channel="4.408115085522101" sigma-noise="0.2992146101472991" total="7.524201731126081">
        <stand>2.346659148051878e-06 4.95223239398445e-09 0.0013157143868101015 1.1917983032683298e-08 8.396720458168929e-21 4.307819338832809 4.305263580328708 0.00013157143868101014</stand>
        <channel-parameters>0.022720324809355086 0.0012643026261472425 1.05330134949808e-05 0.02581838278898853 0.024473288013160104 4.407912663196683 0.0011038071896651922</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="4.21074875690471" sigma-channel="4.3694912950789195" sigma-noise="0.34240080823206037" total="6.077836587555064">
        <stand>2.493705735736235e-06 1.6537116336681822e-05 4.1898497138680435 3.979802566406821e-05 4.940978835310743e-24 0.003290443061489289 0.0022877603281505096 0.4189849713868044</stand>
        <channel-parameters>0.022515139971444966 4.3692868957160105 0.03564101320032266 3.9833042573682375e-06 2.251135671439712e-05 0.002302118098274145 0.001920175657834347</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="6.091095571812158" sigma-channel="4.609258221523937" sigma-noise="0.3457845038304513" total="7.6463241849090435">
        <stand>2.0066418968533026e-06 3.2276838213468488e-09 0.0007628605734149658 7.767705139296592e-09 1.0334425179284836e-20 4.305396290772503 4.308712969852158 7.628605734149655e-05</stand>
        <channel-parameters>0.022524491466334316 0.0008551342529844296 6.809853477682728e-06 0.02427671364028955 0.025564140974552497 4.609068257583623 0.00042599924360144906</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="4.211042092748702" sigma-channel="4.370193132825795" sigma-noise="0.3062696168549336" total="6.0766162132643835">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 4.190142146579267 3.980080277742381e-05 6.728141392763565e-24 0.0014598805556340039 0.003041901599984842 0.4190142146579266</stand>
        <channel-parameters>0.022537829969914804 4.369988245736236 0.03567494640842579 1.8133498458573127e-05 6.3236424916721765e-06 0.0030610556505479337 0.0008510660175434136</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="0.25395970749624247" sigma-channel="0.18859194710120644" sigma-noise="0.2992146101472991" total="0.4354214492518731">
        <stand>2.3466591480518778e-06 4.952232393984529e-09 0.00011043690725892474 1.1917983032695714e-08 1.2164479638116526e-20 0.17962619430584936 0.17952702032561482 1.104369072589247e-05</stand>
        <channel-parameters>0.02272032480935508 7.587763557025923e-05 1.0533013494980797e-05 0.025818382788988535 0.024473288013160104 0.18380742816652978 4.602623024131492e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="0.17544781723756991" sigma-channel="0.18697669066189085" sigma-noise="0.34240080823206037" total="0.42776223875216984">
        <stand>2.4937057357362356e-06 1.653711633668183e-05 0.17457702912743073 3.979802566406821e-05 1.287808313458651e-24 0.00012130469626360214 9.74939555880004e-05 0.01745770291274307</stand>
        <channel-parameters>0.022515139971444966 0.1821621649590484 0.035641013200322674 3.9833042573682375e-06 2.2511356714391076e-05 9.810581854652456e-05 7.078874200027427e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="0.2539925151992567" sigma-channel="0.19669687387640059" sigma-noise="0.3457845038304513" total="0.4719838779654075">
        <stand>2.0066418968533026e-06 3.2276838213509173e-09 2.379837021002989e-05 7.7677051392957e-09 2.0812384041615294e-21 0.17952801263482568 0.1796716167918066 2.3798370210029888e-06</stand>
        <channel-parameters>0.022524491466334312 1.816469497735318e-05 6.809853477688766e-06 0.024276713640289563 0.025564140974552504 0.1921963128057377 1.776347458458574e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="0.17546009754691774" sigma-channel="0.18701534373053852" sigma-noise="0.3062696168549336" total="0.39945220343652277">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 0.17458927495547732 3.980080277742381e-05 4.818330424505158e-25 6.090857326819666e-05 0.00010575003441994646 0.017458927495547737</stand>
        <channel-parameters>0.022537829969914817 0.18219239900634793 0.0356749464084258 1.8133498458573127e-05 6.3236424916661296e-06 0.00010641591444260678 3.550784801233498e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="0.2535866601695858" sigma-channel="0.18832172902885363" sigma-noise="0.2992146101472991" total="0.4350869462141816">
        <stand>2.3466591480518778e-06 4.952232393983494e-09 5.6255655861004245e-06 1.191798303269418e-08 2.9783239231966716e-21 0.17936944834524335 0.179256227726731 5.625565586100443e-07</stand>
        <channel-parameters>0.02272032480935508 2.9488398931005197e-05 1.0533013494980797e-05 0.025818382788988535 0.024473288013160104 0.18353017914252726 4.596044335125667e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="0.1754479272442333" sigma-channel="0.18677515295229266" sigma-noise="0.34240080823206037" total="0.42767422930616045">
        <stand>2.4937057357362356e-06 1.653711633668183e-05 0.17457711736825246 3.979802566406821e-05 1.287808313458651e-24 0.00015163512435656946 9.332638711102074e-05 0.017457711736825244</stand>
        <channel-parameters>0.022515139971444966 0.18195528911841183 0.035641013200322674 3.9833042573682375e-06 2.2511356714391076e-05 9.391209479906894e-05 8.848840998646062e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="0.2536145459284105" sigma-channel="0.19641209874965415" sigma-noise="0.3457845038304513" total="0.4716619271586261">
        <stand>2.0066418968533026e-06 3.2276838213509173e-09 9.219889400904819e-05 7.7677051392957e-09 6.674316261621457e-21 0.17926593163776064 0.17939915013971064 9.219889400904813e-06</stand>
        <channel-parameters>0.022524491466334312 5.28351231976318e-05 6.809853477688766e-06 0.024276713640289563 0.025564140974552504 0.19190485282541123 1.7737542870297028e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="0.17546008689093867" sigma-channel="0.18681276458748353" sigma-noise="0.3062696168549336" total="0.39935739546559307">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 0.17458923562206471 3.980080277742381e-05 1.6031899412444431e-24 6.075455704403909e-05 0.0001460620963323769 0.017458923562206467</stand>
        <channel-parameters>0.022537829969914817 0.1819844229732801 0.0356749464084258 1.8133498458573127e-05 6.3236424916661296e-06 0.00014698181075657637 3.541806123215972e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="1.01527923367515" sigma-channel="0.7360252786036166" sigma-noise="0.2992146101472991" total="1.289206932963491">
        <stand>2.346659148051878e-06 4.952232393984378e-09 0.0002676525387174651 1.191798303269679e-08 7.320217835326758e-21 0.7181196582824884 0.7177018924041336 2.676525387174651e-05</stand>
        <channel-parameters>0.022720324809355083 0.00023392668732215584 1.0533013494980795e-05 0.025818382788988535 0.024473288013160104 0.7348138391301153 0.00018400624063017232</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="0.701791411541181" sigma-channel="0.7295575407405736" sigma-noise="0.34240080823206037" total="1.0686457336472013">
        <stand>2.493705735736236e-06 1.653711633668183e-05 0.6983082488720055 3.979802566406821e-05 2.9085194562467496e-24 0.0005307144271938594 0.00038372446963653203 0.06983082488720055</stand>
        <channel-parameters>0.022515139971444966 0.728338346075239 0.035641013200322674 3.983304257368237e-06 2.251135671439108e-05 0.0003861326885649148 0.0003097044699803766</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="1.0154030816488306" sigma-channel="0.7694861926674803" sigma-noise="0.3457845038304513" total="1.3201209573433443">
        <stand>2.0066418968533026e-06 3.2276838213504867e-09 7.880379576326293e-05 7.767705139293315e-09 8.324953616646118e-21 0.717718929043705 0.7182777671890824 7.88037957632629e-06</stand>
        <channel-parameters>0.022524491466334312 0.0001246644222398307 6.809853477688766e-06 0.024276713640289556 0.025564140974552497 0.768348061252461 7.101500076690989e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="0.7018403499910207" sigma-channel="0.7296789940533276" sigma-noise="0.3062696168549336" total="1.0577392823596286">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 0.6983570408213225 3.980080277742381e-05 1.927332169802063e-24 0.00024340326873655027 0.0004834682305484315 0.06983570408213223</stand>
        <channel-parameters>0.02253782996991481 0.7284576319757899 0.03567494640842579 1.8133498458573124e-05 6.323642491666131e-06 0.0004865125022413815 0.000141896711879077</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="1.014906186339763" sigma-channel="0.7357484727782331" sigma-noise="0.2992146101472991" total="1.2887551222756883">
        <stand>2.346659148051878e-06 4.95223239398386e-09 0.00015159282797383197 1.1917983032693727e-08 6.459015737053022e-21 0.7178629123218825 0.7174310998052499 1.5159282797383196e-05</stand>
        <channel-parameters>0.022720324809355083 0.00018753745068290182 1.0533013494980795e-05 0.025818382788988535 0.024473288013160104 0.7345365901061128 0.00018394045374011406</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="0.7017915215457375" sigma-channel="0.7293510162393367" sigma-noise="0.34240080823206037" total="1.0685048236113877">
        <stand>2.493705735736236e-06 1.653711633668183e-05 0.6983083371107274 3.979802566406821e-05 6.6580565865889445e-25 0.000561044855286827 0.00037955690115955244 0.06983083371107271</stand>
        <channel-parameters>0.022515139971444966 0.7281314702346023 0.035641013200322674 3.983304257368237e-06 2.251135671439108e-05 0.00038193896481745923 0.000327404137966563</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="1.0150251123682092" sigma-channel="0.7691951703409711" sigma-noise="0.3457845038304513" total="1.3196606048159665">
        <stand>2.0066418968533026e-06 3.2276838213504867e-09 0.00019479829943281005 7.767705139293315e-09 3.73187575918619e-21 0.7174568480466402 0.7180053005369864 1.9479829943280998e-05</stand>
        <channel-parameters>0.022524491466334312 0.00015933485046010928 6.809853477688766e-06 0.024276713640289556 0.025564140974552497 0.7680566012721345 7.098906905262117e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="0.7018403393359818" sigma-channel="0.7294713944023744" sigma-noise="0.3062696168549336" total="1.0575960738292567">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 0.6983570014888458 3.980080277742381e-05 5.2914028661838455e-24 0.00024324925251239274 0.000523780292460862 0.06983570014888457</stand>
        <channel-parameters>0.02253782996991481 0.7282496559427222 0.03567494640842579 1.8133498458573124e-05 6.323642491666131e-06 0.0005270783985553511 0.00014180692509890174</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="3.0454646491858037" sigma-channel="2.204568574601052" sigma-noise="0.2992146101472991" total="3.7715390641599518">
        <stand>2.3466591480518778e-06 4.952232393982922e-09 0.0006868861199080401 1.1917983032695211e-08 7.212567573042541e-21 2.1541022288868605 2.1528348846135175 6.8688611990804e-05</stand>
        <channel-parameters>0.022720324809355086 0.0006553908253272135 1.0533013494980789e-05 0.025818382788988525 0.02447328801316012 2.2041642683663434 0.0005519529350004587</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="2.1053743406513" sigma-channel="2.185215355277289" sigma-noise="0.34240080823206037" total="3.0536872100283143">
        <stand>2.4937057357362365e-06 1.6537116336681826e-05 2.0949248348636984 3.979802566406821e-05 4.783288021417847e-24 0.001622473709674546 0.0011470058404326165 0.20949248348636984</stand>
        <channel-parameters>0.02251513997144497 2.184808162385081 0.03564101320032268 3.983304257368239e-06 2.251135671439107e-05 0.0011542043419472887 0.0009468130779273162</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="3.045831271179433" sigma-channel="2.3051324402367928" sigma-noise="0.3457845038304513" total="3.835399669215168">
        <stand>2.0066418968533026e-06 3.227683821351323e-09 0.00035241766983848323 7.76770513929401e-09 1.0119124654716402e-20 2.152894706134051 2.1545608349151513 3.524176698384833e-05</stand>
        <channel-parameters>0.02252449146633431 0.00040866369493977063 6.8098534776887635e-06 0.02427671364028955 0.025564140974552493 2.3047527237770566 0.00021301907058644094</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="2.1055210350096156" sigma-channel="2.18557288016949" sigma-noise="0.3062696168549336" total="3.0502047015911558">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 2.095071083127497 3.980080277742381e-05 7.779413485382873e-24 0.0007300557899854932 0.0014907167535577247 0.20950710831274966</stand>
        <channel-parameters>0.02253782996991481 2.1851649198943024 0.0356749464084258 1.813349845857312e-05 6.323642491666128e-06 0.0015001034030381142 0.00042560034885705576</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="3.04509160185478" sigma-channel="2.2042913631084313" sigma-noise="0.2992146101472991" total="3.771075796120589">
        <stand>2.3466591480518778e-06 4.9522323939830435e-09 0.0005708499801658509 1.1917983032695927e-08 9.688523605579533e-21 2.153845482926253 2.152564092014633 5.708499801658507e-05</stand>
        <channel-parameters>0.022720324809355086 0.0006090015886879595 1.0533013494980789e-05 0.025818382788988525 0.02447328801316012 2.2038870193423405 0.0005518871481104003</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="2.1053744506378465" sigma-channel="2.1850085235196226" sigma-noise="0.34240080823206037" total="3.053539280692158">
        <stand>2.4937057357362365e-06 1.6537116336681822e-05 2.0949249230844993 3.97980256640682e-05 3.942270347322402e-24 0.0016528041377675134 0.0011428382719556368 0.20949249230845002</stand>
        <channel-parameters>0.02251513997144497 2.184601286544443 0.03564101320032268 3.983304257368239e-06 2.251135671439107e-05 0.001150010618199833 0.0009645127459135022</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="3.0454533018950474" sigma-channel="2.3048410346793933" sigma-noise="0.3457845038304513" total="3.834924371125811">
        <stand>2.0066418968533026e-06 3.2276838213512506e-09 0.0004683886157497354 7.767705139293866e-09 7.966119409032062e-21 2.152632625136985 2.154288368263056 4.683886157497353e-05</stand>
        <channel-parameters>0.02252449146633431 0.00044333412316004914 6.8098534776887635e-06 0.02427671364028955 0.025564140974552493 2.3044612637967306 0.00021299313887215222</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="2.105521024362605" sigma-channel="2.185364971165769" sigma-noise="0.3062696168549336" total="3.0500557239892823">
        <stand>1.3628930306004697e-06 1.6538270299620326e-05 2.0950710438030082 3.980080277742381e-05 5.676869300144258e-24 0.0007299017737613356 0.0015310288154701552 0.2095071043803008</stand>
        <channel-parameters>0.02253782996991481 2.184956943861234 0.0356749464084258 1.813349845857312e-05 6.323642491666128e-06 0.0015406692993520836 0.0004255105620768806</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="6.090742773853683" sigma-channel="4.408392328571328" sigma-noise="0.2992146101472991" total="7.52466609510236">
        <stand>2.346659148051878e-06 4.952232393982947e-09 0.0013157143868101015 1.191798303269435e-08 8.396720458168929e-21 4.308076084793416 4.305534372927593 0.00013157143868101011</stand>
        <channel-parameters>0.022720324809355086 0.0012875870323348 1.0533013494980799e-05 0.02581838278898853 0.024473288013160104 4.408189912220686 0.0011038729765558883</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="4.210748735578932" sigma-channel="4.369717270111243" sigma-noise="0.34240080823206037" total="6.077999033264649">
        <stand>2.493705735736235e-06 1.6537116336681826e-05 4.1898497138680435 3.979802566406821e-05 4.940978835310743e-24 0.003260112633395576 0.0022919278966267434 0.4189849713868044</stand>
        <channel-parameters>0.022515139971444966 4.369512886849842 0.03564101320032266 3.9833042573682375e-06 2.2511356714391087e-05 0.00230631182202085 0.0019024759898477255</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="6.091473556880551" sigma-channel="4.609549665743007" sigma-noise="0.3457845038304513" total="7.646800974147015">
        <stand>2.0066418968533026e-06 3.2276838213513594e-09 0.000762860573415691 7.767705139293578e-09 1.0334425179284836e-20 4.305658371769569 4.308985436504255 7.62860573415691e-05</stand>
        <channel-parameters>0.022524491466334316 0.0008346626039896805 6.809853477688765e-06 0.024276713640289552 0.02556414097455249 4.60935971756395 0.00042602517531573753</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="4.211042063875103" sigma-channel="4.370430699515928" sigma-noise="0.3062696168549336" total="6.076787049190159">
        <stand>1.3628930306004702e-06 1.6538270299620326e-05 4.190142146579267 3.980080277742381e-05 6.5178869742397045e-24 0.0014600345718589081 0.003001589538071665 0.4190142146579266</stand>
        <channel-parameters>0.022537829969914804 4.370225851772069 0.03567494640842579 1.8133498458573127e-05 6.323642491666129e-06 0.0030204897542332127 0.000851155804324024</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="6.090369726539204" sigma-channel="4.408115078955897" sigma-noise="0.2992146101472991" total="7.524201707702232">
        <stand>2.346659148051878e-06 4.9522323939830195e-09 0.0011997578133376807 1.1917983032694923e-08 1.1410927802127005e-20 4.30781933883281 4.305263580328708 0.00011997578133376805</stand>
        <channel-parameters>0.022720324809355086 0.0012411977956955462 1.0533013494980799e-05 0.02581838278898853 0.024473288013160104 4.407912663196683 0.0011038071896658298</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="4.210748845504684" sigma-channel="4.369510409477928" sigma-noise="0.34240080823206037" total="6.077850390716521">
        <stand>2.493705735736235e-06 1.6537116336681832e-05 4.189849802028352 3.979802566406821e-05 3.153816277857921e-24 0.0032904430614885427 0.0022877603281497632 0.41898498020283514</stand>
        <channel-parameters>0.022515139971444966 4.369306011009204 0.03564101320032266 3.9833042573682375e-06 2.2511356714391087e-05 0.0023021180982733935 0.001920175657833912</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="6.091095587585288" sigma-channel="4.6092582241800395" sigma-noise="0.3457845038304513" total="7.6463241990751065">
        <stand>2.0066418968533026e-06 3.227683821351311e-09 0.0008787519977607465 7.76770513929243e-09 1.0334425179284836e-20 4.305396290772502 4.308712969852158 8.787519977607465e-05</stand>
        <channel-parameters>0.022524491466334316 0.000869333032209959 6.809853477688765e-06 0.024276713640289552 0.02556414097455249 4.609068257583623 0.0004259992436014488</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="4.211042053255192" sigma-channel="4.370222761439434" sigma-noise="0.3062696168549336" total="6.076637494296947">
        <stand>1.3628930306004702e-06 1.6538270299620326e-05 4.190142107281743 3.980080277742381e-05 6.728141392763565e-24 0.00145988055563475 0.0030419015999840946 0.41901421072817424</stand>
        <channel-parameters>0.022537829969914804 4.370017875739004 0.03567494640842579 1.8133498458573127e-05 6.323642491666129e-06 0.003061055650547182 0.0008510660175438488</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="0.25395968387612233" sigma-channel="0.1592215142351983" sigma-noise="0.2992146101472991" total="0.42352850500929645">
        <stand>7.030084248370498e-07 4.890743954016568e-09 3.041420348498535e-05 1.1770005691172227e-08 3.905436401377253e-21 0.25395967355085586 6.564780501191729e-05 3.0414203484977546e-06</stand>
        <channel-parameters>0.02272032480935508 3.703556216245353e-05 1.0402232361051656e-05 0.02580290889338227 0.024487964597590704 6.721302554976285e-05 0.1535246589997311</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="0.17965441030535484" sigma-channel="0.21306240480611882" sigma-noise="0.34240080823206037" total="0.44148568375644914">
        <stand>1.3117350504944175e-06 1.0678860141681468e-08 0.00011254484967280554 2.5699616627773637e-08 7.84052743636714e-21 1.6836736196792353e-05 0.17965437390712496 1.125448496728055e-05</stand>
        <channel-parameters>0.022515139971444966 0.00010137460193290792 2.3015221488756805e-05 4.803827629187016e-09 0.034860735670334514 0.18078186797655374 0.10483935962582606</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="0.1753728442848382" sigma-channel="0.18661206039768855" sigma-noise="0.3457845038304513" total="0.43028667035790924">
        <stand>1.915687665324088e-06 1.6530046040888417e-05 0.17450246592513224 3.978101037508373e-05 4.558359596601174e-23 0.00010154347320780958 2.493881775492472e-05 0.017450246592513225</stand>
        <channel-parameters>0.022524491466334312 0.18193516250129135 0.03487553234715802 1.4098232321205206e-05 4.870184054076806e-06 2.6677273260054357e-05 3.640094606724102e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="0.17967266016777395" sigma-channel="0.21304238657638214" sigma-noise="0.3062696168549336" total="0.4140898471327121">
        <stand>2.008771160142698e-06 2.9969003015093126e-09 3.1500908261702224e-05 7.2123042907784165e-09 5.095445748119607e-21 0.00011784543163939448 0.17967261872069742 3.1500908261702224e-06</stand>
        <channel-parameters>0.022537829969914817 7.922012654957665e-06 6.464657773203434e-06 3.714065123020278e-09 0.03489675818328674 0.18080396972291146 0.10474371291200006</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="0.2535866865026295" sigma-channel="0.1590040862502768" sigma-noise="0.2992146101472991" total="0.4232232152673912">
        <stand>7.030084248370498e-07 4.890743954017087e-09 0.00013367436501317455 1.1770005691169166e-08 6.8764145608267465e-22 0.2535866474581033 4.188465038866396e-05 1.3367436501318232e-05</stand>
        <channel-parameters>0.02272032480935508 6.702221525963384e-05 1.0402232361051656e-05 0.02580290889338227 0.024487964597590704 4.2883293298307566e-05 0.15329914979604162</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="0.1794315460450927" sigma-channel="0.2128081412705486" sigma-noise="0.34240080823206037" total="0.44127236281589877">
        <stand>1.3117350504944175e-06 1.0678860141681468e-08 0.00011256362267902294 2.5699616627773637e-08 1.0137066365097104e-20 4.123050350875212e-05 0.17943150564263105 1.125636226790229e-05</stand>
        <channel-parameters>0.022515139971444966 0.00013375462423171502 2.3015221488756805e-05 4.803827629187016e-09 0.034860735670334514 0.1805576010116496 0.10470929695367585</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="0.17537278062547196" sigma-channel="0.1863619419706008" sigma-noise="0.3457845038304513" total="0.43017822898030866">
        <stand>1.915687665324088e-06 1.6530046040888417e-05 0.17450240264180866 3.978101037508372e-05 5.533852492544174e-23 9.419970610836452e-05 4.514690095811884e-05 0.017450240264180863</stand>
        <channel-parameters>0.022524491466334312 0.18167860151238371 0.03487553234715802 1.4098232321205206e-05 4.870184054076806e-06 4.829403805505222e-05 3.377055629983211e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="0.1794383802879011" sigma-channel="0.21277515194370167" sigma-noise="0.3062696168549336" total="0.4138507893111702">
        <stand>2.008771160142698e-06 2.9969003015103474e-09 3.141552957231572e-05 7.212304290781479e-09 7.39198467684957e-21 0.00014624145806477144 0.17943831790601827 3.141552957231572e-06</stand>
        <channel-parameters>0.022537829969914817 5.807047675422297e-05 6.464657773203434e-06 3.714065123020278e-09 0.03489675818328674 0.18056819357791545 0.10460713086231799</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="1.01527918813644" sigma-channel="0.6152101669724872" sigma-noise="0.2992146101472991" total="1.2242568204159225">
        <stand>7.030084248370498e-07 4.890743954016414e-09 0.00012447799133016112 1.177000569116877e-08 2.7505658243306986e-21 1.0152791550642946 0.00022694648811278918 1.2447799133019233e-05</stand>
        <channel-parameters>0.022720324809355083 0.0001931222282955978 1.0402232361051656e-05 0.025802908893382274 0.0244879645975907 0.00023235750382186846 0.6137603721933902</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="0.7182833432550637" sigma-channel="0.836568235800593" sigma-noise="0.34240080823206037" total="1.154562985647018">
        <stand>1.3117350504944173e-06 1.0678860141681862e-08 0.00045020755842393204 2.569961662777723e-08 8.396720458168929e-21 0.00010393759575510905 0.7182831932317589 4.50207558423932e-05</stand>
        <channel-parameters>0.022515139971444966 0.0004540684411798423 2.3015221488756798e-05 4.803827629187016e-09 0.034860735670334514 0.7227910714588587 0.4191623444950789</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="0.7014912605336519" sigma-channel="0.728539749986631" sigma-noise="0.3457845038304513" total="1.0688438047745545">
        <stand>1.915687665324088e-06 1.6530046040888417e-05 0.6980097687747906 3.978101037508373e-05 1.069756960247863e-22 0.00039515824218205463 0.00013006739582449003 0.06980097687747905</stand>
        <channel-parameters>0.022524491466334312 0.7273558085218039 0.03487553234715802 1.4098232321205203e-05 4.870184054076806e-06 0.00013913424023271424 0.00014165819961785043</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="0.7183392186788475" sigma-channel="0.8364351889663688" sigma-noise="0.3062696168549336" total="1.1443059628621228">
        <stand>2.0087711601426977e-06 2.9969003015105033e-09 0.0001258755639967911 7.212304290776444e-09 6.602549420098645e-21 0.0005139757661956432 0.7183390236607708 1.2587556399679106e-05</stand>
        <channel-parameters>0.02253782996991481 0.00010691074676872863 6.464657773203434e-06 3.714065123020277e-09 0.03489675818328674 0.7228622146741517 0.41876997857347725</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="1.014906190743288" sigma-channel="0.6149851908315025" sigma-noise="0.2992146101472991" total="1.223834443001467">
        <stand>7.030084248370498e-07 4.890743954016673e-09 0.0002885626547825955 1.1770005691170301e-08 2.7505658243306986e-21 1.0149061289715418 0.00020318333348953585 2.8856265478262674e-05</stand>
        <channel-parameters>0.022720324809355083 0.00022310888139274798 1.0402232361051656e-05 0.025802908893382274 0.0244879645975907 0.00020802777157041317 0.6135348629897006</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="0.7180604789943126" sigma-channel="0.8363093206150188" sigma-noise="0.34240080823206037" total="1.1542367368607984">
        <stand>1.3117350504944173e-06 1.0678860141681344e-08 0.000450226330983382 2.569961662777723e-08 3.803642600709002e-21 0.00012833136306706887 0.7180603249672654 4.5022633098338176e-05</stand>
        <channel-parameters>0.022515139971444966 0.0004864484634786494 2.3015221488756798e-05 4.803827629187016e-09 0.034860735670334514 0.7225668044939549 0.4190322818229288</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="0.7014911968757971" sigma-channel="0.7282836100224384" sigma-noise="0.3457845038304513" total="1.068669190634232">
        <stand>1.915687665324088e-06 1.653004604088842e-05 0.6980097054929729 3.978101037508373e-05 9.038311816294493e-23 0.0003878144750826454 0.00015027547902768417 0.06980097054929729</stand>
        <channel-parameters>0.022524491466334312 0.7270992475328963 0.03487553234715802 1.4098232321205203e-05 4.870184054076806e-06 0.00016075100502771207 0.00013902780985044165</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="0.7181049387982664" sigma-channel="0.8361630538161944" sigma-noise="0.3062696168549336" total="1.14395997915231">
        <stand>2.0087711601426977e-06 2.9969003015099855e-09 0.00012579018733928094 7.212304290782567e-09 1.1195627277558573e-20 0.0005423717926210203 0.7181047228460918 1.2579018733928091e-05</stand>
        <channel-parameters>0.02253782996991481 0.0001570592108679939 6.464657773203434e-06 3.714065123020277e-09 0.03489675818328674 0.7226264385291559 0.418633396523795</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="3.0454645578970196" sigma-channel="1.8415396376760025" sigma-noise="0.2992146101472991" total="3.571505563969396">
        <stand>7.0300842483705e-07 4.890743954017186e-09 0.0005375352997274192 1.1770005691165492e-08 6.892665475258486e-22 3.0454644391001313 0.0006570763097151142 5.375352997274576e-05</stand>
        <channel-parameters>0.022720324809355086 0.0006093533379839736 1.0402232361051647e-05 0.02580290889338228 0.024487964597590717 0.00067274277921415 1.8410556073764808</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="2.154627165224241" sigma-channel="2.5066991359219797" sigma-noise="0.34240080823206037" total="3.3231306162461047">
        <stand>1.3117350504944171e-06 1.0678860141681554e-08 0.0013506414497375407 2.5699616627774467e-08 1.3563933047811348e-20 0.0003362065545772867 2.154626711430783 0.00013506414497375404</stand>
        <channel-parameters>0.02251513997144497 0.001394585345838334 2.3015221488756815e-05 4.803827629187015e-09 0.03486073567033452 2.1681489474116717 1.2573569708130865</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="2.104473714182706" sigma-channel="2.1822059196124464" sigma-noise="0.3457845038304513" total="3.0512946780615646">
        <stand>1.9156876653240885e-06 1.653004604088841e-05 2.094029243036128 3.978101037508373e-05 9.222284432502871e-23 0.0011781309594468975 0.0004104102706766644 0.2094029243036127</stand>
        <channel-parameters>0.02252449146633431 2.1818108645765033 0.03487553234715802 1.40982323212052e-05 4.870184054076804e-06 0.0004390194854931406 0.00042234420908619015</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="2.154783375769707" sigma-channel="2.506280681767925" sigma-noise="0.3062696168549336" total="3.319387794534567">
        <stand>2.0087711601426977e-06 2.996900301510459e-09 0.00037754130666313045 7.212304290780142e-09 1.3563933047811348e-20 0.0015703233250123066 2.1547827701676336 3.775413066631303e-05</stand>
        <channel-parameters>0.02253782996991481 0.0003708807044054512 6.464657773203431e-06 3.7140651230202762e-09 0.034896758183286726 2.1683508678774595 1.2561733536707496</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="3.0450915604959023" sigma-channel="1.8413141891918112" sigma-noise="0.2992146101472991" total="3.571071259166928">
        <stand>7.0300842483705e-07 4.890743954017065e-09 0.0007015866386108505 1.1770005691165207e-08 3.758034913090867e-21 3.0450914130073783 0.0006333131550918608 7.015866386108888e-05</stand>
        <channel-parameters>0.022720324809355086 0.0006393399910811439 1.0402232361051647e-05 0.02580290889338228 0.024487964597590717 0.0006484130469626949 1.840830098172792</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="2.1544043009634586" sigma-channel="2.506439937006893" sigma-noise="0.34240080823206037" total="3.322790598775513">
        <stand>1.3117350504944171e-06 1.0678860141681761e-08 0.0013506602184844016 2.5699616627775685e-08 1.270273094953761e-20 0.0003606003218892466 2.1544038431662895 0.00013506602184844011</stand>
        <channel-parameters>0.02251513997144497 0.001426965368137141 2.3015221488756815e-05 4.803827629187015e-09 0.03486073567033452 2.167924680446769 1.2572269081409366</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="2.1044736505377672" sigma-channel="2.1819494090243707" sigma-noise="0.3457845038304513" total="3.051111189786244">
        <stand>1.9156876653240885e-06 1.6530046040888423e-05 2.0940291797671624 3.978101037508373e-05 1.3259169268161008e-22 0.0011707871923473342 0.00043061835387985827 0.2094029179767162</stand>
        <channel-parameters>0.02252449146633431 2.181554303587596 0.03487553234715802 1.40982323212052e-05 4.870184054076804e-06 0.00046063625028813836 0.00041971381931872983</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="2.1545490958890867" sigma-channel="2.5060082476881735" sigma-noise="0.3062696168549336" total="3.3190300122605247">
        <stand>2.0087711601426977e-06 2.996900301510385e-09 0.0003774559473450855 7.212304290777765e-09 1.485573619522195e-20 0.0015987193514376838 2.1545484693529544 3.774559473450855e-05</stand>
        <channel-parameters>0.02253782996991481 0.00042102916850471643 6.464657773203431e-06 3.7140651230202762e-09 0.034896758183286726 2.168115091732463 1.2560367716210676</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="6.090742615394501" sigma-channel="3.6822408427613884" sigma-noise="0.2992146101472991" total="7.12359267603141">
        <stand>7.030084248370498e-07 4.890743954017235e-09 0.0011571525141022053 1.177000569116542e-08 1.9438020992530986e-22 6.090742365153884 0.0013022710421186014 0.0001157152514102282</stand>
        <channel-parameters>0.022720324809355086 0.0012337000025165789 1.0402232361051656e-05 0.02580290889338228 0.0244879645975907 0.0013333206923025723 3.6819984601511164</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="4.309142898265556" sigma-channel="5.012753352387932" sigma-noise="0.34240080823206037" total="6.619187790282648">
        <stand>1.3117350504944173e-06 1.0678860141681572e-08 0.0027012922902834 2.5699616627774877e-08 1.5071036719790386e-20 0.0006846099928105535 4.309141988729319 0.00027012922902833994</stand>
        <channel-parameters>0.022515139971444966 0.002805360702826072 2.3015221488756795e-05 4.803827629187017e-09 0.03486073567033451 4.336185761340892 2.514648910290098</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="4.208947395817279" sigma-channel="4.363691124897467" sigma-noise="0.3457845038304513" total="6.072611080692987">
        <stand>1.9156876653240885e-06 1.653004604088842e-05 4.1880584544160815 3.978101037508373e-05 3.0728683267262344e-22 0.002352590035344006 0.0008309245829549257 0.41880584544160804</stand>
        <channel-parameters>0.022524491466334316 4.363493448658554 0.034875532347158025 1.4098232321205208e-05 4.8701840540768085e-06 0.0008888473533837801 0.00084337322328856</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="4.309449611526674" sigma-channel="5.011908681795863" sigma-noise="0.3062696168549336" total="6.616977079237665">
        <stand>2.008771160142698e-06 2.9969003015105765e-09 0.0007550399044016901 7.212304290778994e-09 1.3348632523242915e-20 0.0031548446632373023 4.309448389927928 7.550399044016899e-05</stand>
        <channel-parameters>0.022537829969914804 0.0007668356408605349 6.464657773203432e-06 3.7140651230202775e-09 0.03489675818328675 4.33658384768242 2.512278416316658</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="6.090369617970168" sigma-channel="3.682015349842335" sigma-noise="0.2992146101472991" total="7.123157200490121">
        <stand>7.030084248370498e-07 4.890743954016992e-09 0.0013210913625743344 1.1770005691165134e-08 2.2128226277543793e-21 6.090369339061135 0.0012785078874953484 0.00013210913625744109</stand>
        <channel-parameters>0.022720324809355086 0.001263686655613694 1.0402232361051656e-05 0.02580290889338228 0.0244879645975907 0.0013089909600511173 3.6817729509474284</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="4.308920034004763" sigma-channel="5.012494126825356" sigma-noise="0.34240080823206037" total="6.618846390753019">
        <stand>1.3117350504944173e-06 1.0678860141681736e-08 0.0027013110461604835 2.569961662777701e-08 1.3348632523242915e-20 0.0007090037601225133 4.308919120464826 0.00027013110461604836</stand>
        <channel-parameters>0.022515139971444966 0.002837740725124879 2.3015221488756795e-05 4.803827629187017e-09 0.03486073567033451 4.335961494375988 2.514518847617948</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="4.20894733221594" sigma-channel="4.36343457948086" sigma-noise="0.3457845038304513" total="6.0724266893776715">
        <stand>1.9156876653240885e-06 1.653004604088842e-05 4.188058391190499 3.978101037508373e-05 3.072342690679925e-22 0.0023452462682443647 0.0008511326661581195 0.41880583911904984</stand>
        <channel-parameters>0.022524491466334316 4.363236887669647 0.034875532347158025 1.4098232321205208e-05 4.8701840540768085e-06 0.0009104641181787779 0.0008407428335213052</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="4.30921533164606" sigma-channel="5.011636219640933" sigma-noise="0.3062696168549336" total="6.616618127919941">
        <stand>2.008771160142698e-06 2.996900301510476e-09 0.000754954603614742 7.212304290780734e-09 1.3348632523242915e-20 0.0031832406896626793 4.309214089113248 7.549546036147417e-05</stand>
        <channel-parameters>0.022537829969914804 0.0008169841049598005 6.464657773203432e-06 3.7140651230202775e-09 0.03489675818328675 4.336348071537424 2.512141834266976</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="0.17535181744407552" sigma-channel="0.18085748379224822" sigma-noise="0.2992146101472991" total="0.3911356187439389">
        <stand>1.5714579139191009e-06 1.652806987907812e-05 0.1744815482762607 3.977625456779294e-05 1.0448330510520138e-22 7.012659394110435e-05 6.564780501190175e-05 0.01744815482762607</stand>
        <channel-parameters>0.02272032480935508 0.17594718424305716 0.03515392033980654 1.0062947178383413e-07 1.4578942142108142e-05 6.721302554974692e-05 4.2376367063271185e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="0.17965444166756261" sigma-channel="0.21305832179683215" sigma-noise="0.34240080823206037" total="0.44148372605990166">
        <stand>1.7115238782701566e-06 1.8909395178550826e-09 2.0088128513744573e-05 4.550712344806904e-09 5.543988507637177e-21 0.0001547140104387867 0.17965437390712496 2.0088128513744575e-06</stand>
        <channel-parameters>0.022515139971444966 2.514543884493034e-06 4.075378012996424e-06 0.03483581393580458 2.233201223281231e-09 0.18078186797655374 0.1048393972433788</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="0.2539925393381985" sigma-channel="0.10019647766284129" sigma-noise="0.3457845038304513" total="0.4405887734211778">
        <stand>5.049389071253545e-07 6.3743087323689915e-09 0.00014934560709525 1.5340334878025665e-08 3.968539008736726e-21 0.2539924937672666 2.493881775490917e-05 1.4934560709524853e-05</stand>
        <channel-parameters>0.022524491466334312 7.98379533457373e-05 1.344868670278681e-05 0.024267239006924544 0.02557411912665996 2.6677273260037728e-05 0.09104416343432793</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="0.17967264461191237" sigma-channel="0.21303836435143406" sigma-noise="0.3062696168549336" total="0.41408777102909083">
        <stand>2.001839181125208e-06 8.599897953162046e-09 9.062215803809928e-05 2.0696411180776853e-08 7.39198467684957e-21 3.170770125875945e-05 0.17967261872069742 9.062215803809924e-06</stand>
        <channel-parameters>0.022537829969914817 9.93198102231225e-05 1.8550966518185944e-05 0.034872124268185874 4.2839578548466655e-10 0.18080396972291146 0.10474368801354682</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="0.1753518632081721" sigma-channel="0.18062852551084002" sigma-noise="0.2992146101472991" total="0.3910298237786958">
        <stand>1.5714579139191009e-06 1.652806987907812e-05 0.17448159683094253 3.977625456779294e-05 1.2875892984393552e-22 8.005906712016926e-05 4.1884650388648436e-05 0.01744815968309425</stand>
        <channel-parameters>0.02272032480935508 0.175711833866414 0.03515392033980654 1.0062947178383413e-07 1.4578942142108142e-05 4.288329329829169e-05 4.838687143982441e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="0.1794315904044311" sigma-channel="0.21280404368030884" sigma-noise="0.34240080823206037" total="0.44127040476302337">
        <stand>1.7115238782701566e-06 1.8909395178550826e-09 2.019414687442799e-05 4.5507123448038415e-09 7.84052743636714e-21 0.00017321394588848323 0.17943150564263105 2.019414687442798e-06</stand>
        <channel-parameters>0.022515139971444966 3.9120531363089486e-05 4.075378012996424e-06 0.03483581393580458 2.233201223281231e-09 0.1805576010116496 0.10470934397693601</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="0.2536145159525202" sigma-channel="0.10007337739280794" sigma-noise="0.3457845038304513" total="0.44034296480573626">
        <stand>5.049389071253545e-07 6.374308732368733e-09 1.4762580485170864e-05 1.5340334878025665e-08 6.245388487232007e-22 0.25361451149967756 4.514690095810329e-05 1.476258048517228e-06</stand>
        <channel-parameters>0.022524491466334312 6.037861867282255e-05 1.344868670278681e-05 0.024267239006924544 0.02557411912665996 4.8294038055035606e-05 0.09090867686917307</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="0.17943835115351175" sigma-channel="0.21277111281267203" sigma-noise="0.3062696168549336" total="0.413848700035051">
        <stand>2.001839181125208e-06 8.599897953161528e-09 9.059240519436107e-05 2.069641118077379e-08 9.688523605579533e-21 6.032153951716543e-05 0.17943831790601827 9.059240519436101e-06</stand>
        <channel-parameters>0.022537829969914817 9.005207989548003e-05 1.8550966518185944e-05 0.034872124268185874 4.2839578548466655e-10 0.18056819357791545 0.10460710602682409</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="0.7014073167847542" sigma-channel="0.7046799964736735" sigma-noise="0.2992146101472991" total="1.0383041483086375">
        <stand>1.571457913919101e-06 1.652806987907812e-05 0.6979262659376433 3.977625456779292e-05 7.097838745334689e-23 0.0002954050855329931 0.00022694648811272705 0.06979262659376431</stand>
        <channel-parameters>0.022720324809355083 0.7034357114072639 0.035153920339806535 1.0062947178383415e-07 1.4578942142108142e-05 0.00023235750382180482 0.0001785212248179142</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="0.718283488831756" sigma-channel="0.8365671591041423" sigma-noise="0.34240080823206037" total="1.1545622960662896">
        <stand>1.7115238782701563e-06 1.890939517854639e-09 8.051154285753714e-05 4.550712344804944e-09 8.396720458168929e-21 0.0006466059449296915 0.7182831932317589 8.051154285753711e-06</stand>
        <channel-parameters>0.022515139971444966 6.49671567558668e-05 4.075378012996424e-06 0.03483581393580458 2.233201223281231e-09 0.7227910714588587 0.41916250907385105</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="1.0154030713471796" sigma-channel="0.3663700918545417" sigma-noise="0.3457845038304513" total="1.1335066672040628">
        <stand>5.049389071253547e-07 6.3743087323691206e-09 0.00035121819425405456 1.5340334878027416e-08 2.498155394892803e-21 1.015403001667683 0.00013006739582442785 3.512181942540489e-05</stand>
        <channel-parameters>0.022524491466334312 0.00029016281137357543 1.3448686702786808e-05 0.02426723900692454 0.025574119126659963 0.0001391342402326477 0.3639734238895795</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="0.7183391360721075" sigma-channel="0.8364341929743453" sigma-noise="0.3062696168549336" total="1.1443051829813295">
        <stand>2.001839181125208e-06 8.599897953161649e-09 0.00036244400253275473 2.0696411180775404e-08 2.0094715626387183e-21 0.0001697515624226467 0.7183390236607708 3.624440025327548e-05</stand>
        <channel-parameters>0.02253782996991481 0.0003833776454010263 1.855096651818594e-05 0.034872124268185874 4.2839578548466655e-10 0.7228622146741517 0.41876987907410324</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="0.7014073625476912" sigma-channel="0.7044450557483982" sigma-noise="0.2992146101472991" total="1.0381447431500448">
        <stand>1.571457913919101e-06 1.652806987907812e-05 0.6979263144911698 3.9776254567792925e-05 2.9943733438106593e-23 0.0003053375587121008 0.00020318333348947373 0.06979263144911695</stand>
        <channel-parameters>0.022720324809355083 0.7032003610306207 0.035153920339806535 1.0062947178383415e-07 1.4578942142108142e-05 0.00020802777157034958 0.0001845317291944633</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="0.7180606375683315" sigma-channel="0.836308233709802" sigma-noise="0.34240080823206037" total="1.1542360479875058">
        <stand>1.7115238782701563e-06 1.890939517855156e-09 8.061755869515297e-05 4.550712344804944e-09 8.396720458168929e-21 0.000665105880379388 0.7180603249672654 8.061755869515294e-06</stand>
        <channel-parameters>0.022515139971444966 0.00010157314423446329 4.075378012996424e-06 0.03483581393580458 2.233201223281231e-09 0.7225668044939549 0.41903245580740817</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="1.0150250479435805" sigma-channel="0.36623548587289806" sigma-noise="0.3457845038304513" total="1.1331245307355662">
        <stand>5.049389071253547e-07 6.3743087323691206e-09 0.000187113912186262 1.5340334878028948e-08 2.094922462567124e-21 1.0150250194000938 0.000150275479027622 1.8711391218625625e-05</stand>
        <channel-parameters>0.022524491466334312 0.0002707034767006595 1.3448686702786808e-05 0.02426723900692454 0.025574119126659963 0.00016075100502764556 0.36383793732442454</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="0.7181048426129936" sigma-channel="0.8361620454341839" sigma-noise="0.3062696168549336" total="1.1439591817094603">
        <stand>2.001839181125208e-06 8.599897953160615e-09 0.00036241425039708667 2.0696411180775404e-08 4.306010491368681e-21 0.00019836540068105272 0.7181047228460918 3.624142503970866e-05</stand>
        <channel-parameters>0.02253782996991481 0.0003741099150733838 1.855096651818594e-05 0.034872124268185874 4.2839578548466655e-10 0.7226264385291559 0.4186332970873804</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="2.1042219922753502" sigma-channel="2.1104870741968873" sigma-noise="0.2992146101472991" total="2.9952354274836193">
        <stand>1.5714579139190996e-06 1.6528069879078122e-05 2.0937788463713862 3.977625456779292e-05 2.318580600271882e-22 0.0008961477297781407 0.0006570763097149279 0.2093778846371386</stand>
        <channel-parameters>0.022720324809355086 2.110071783845148 0.03515392033980653 1.0062947178383416e-07 1.4578942142108142e-05 0.0006727427792139594 0.0005415741788302453</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="2.154627615064041" sigma-channel="2.506698664488001" sigma-noise="0.34240080823206037" total="3.3231305522986085">
        <stand>1.7115238782701555e-06 1.890939517854946e-09 0.00024164065517580401 4.5507123448040474e-09 1.420983462151665e-20 0.0019583177702387706 2.154626711430783 2.416406551758041e-05</stand>
        <channel-parameters>0.02251513997144497 0.00023150745774619695 4.075378012996424e-06 0.034835813935804566 2.2332012232812313e-09 2.1681489474116717 1.2573574739551097</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="3.045831181578744" sigma-channel="1.0925864823102662" sigma-noise="0.3457845038304513" total="3.254289435666988">
        <stand>5.049389071253543e-07 6.374308732368093e-09 0.0008895336364176604 1.5340334878029735e-08 1.1161881443385493e-21 3.0458310227354586 0.0004104102706764777 8.895336364176985e-05</stand>
        <channel-parameters>0.02252449146633431 0.000851029099447598 1.3448686702786803e-05 0.024267239006924558 0.025574119126659963 0.000439019485492941 1.0917847851035831</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="2.1547831143681977" sigma-channel="2.5062804215955414" sigma-noise="0.3062696168549336" total="3.319387428404208">
        <stand>2.001839181125209e-06 8.599897953161341e-09 0.00108730225244136 2.0696411180774987e-08 1.5716938293495687e-20 0.0005378685255263461 2.1547827701676336 0.00010873022524413596</stand>
        <channel-parameters>0.02253782996991481 0.0011408652058754363 1.855096651818594e-05 0.03487212426818589 4.2839578548466655e-10 2.1683508678774595 1.2561730552355872</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="2.104222038028377" sigma-channel="2.110251764071487" sigma-noise="0.2992146101472991" total="2.9950696612961636">
        <stand>1.5714579139190996e-06 1.6528069879078115e-05 2.0937788949150518 3.977625456779294e-05 2.5109633932212147e-22 0.0009060802029570838 0.0006333131550916744 0.20937788949150515</stand>
        <channel-parameters>0.022720324809355086 2.109836433468505 0.03515392033980653 1.0062947178383416e-07 1.4578942142108142e-05 0.0006484130469625038 0.0005475846832068084</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="2.154404763800597" sigma-channel="2.506439455638942" sigma-noise="0.34240080823206037" total="3.322790535761818">
        <stand>1.7115238782701555e-06 1.8909395178549743e-09 0.00024174664948226624 4.550712344803957e-09 1.5071036719790386e-20 0.001976817705688468 2.1544038431662895 2.417466494822663e-05</stand>
        <channel-parameters>0.02251513997144497 0.00026811344522479334 4.075378012996424e-06 0.034835813935804566 2.2332012232812313e-09 2.167924680446769 1.2572274206886673</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="3.0454531581829465" sigma-channel="1.0924510890874157" sigma-noise="0.3457845038304513" total="3.253890170829992">
        <stand>5.049389071253543e-07 6.374308732368191e-09 0.0007254626829032892 1.5340334878028518e-08 2.039310168867563e-21 3.04545304046787 0.00043061835387967173 7.254626829033275e-05</stand>
        <channel-parameters>0.02252449146633431 0.0008315697647750337 1.3448686702786803e-05 0.024267239006924558 0.025574119126659963 0.0004606362502879388 1.091649298538429</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="2.1545488209090444" sigma-channel="2.5060079754097404" sigma-noise="0.3062696168549336" total="3.319029628175417">
        <stand>2.001839181125209e-06 8.599897953161326e-09 0.0010872725063481648 2.0696411180774835e-08 1.0980326752990138e-20 0.0005664823637847523 2.1545484693529544 0.00010872725063481643</stand>
        <channel-parameters>0.02253782996991481 0.0011315974755477939 1.855096651818594e-05 0.03487212426818589 4.2839578548466655e-10 2.168115091732463 1.2560364732488642</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="4.208444006722666" sigma-channel="4.220233820814682" sigma-noise="0.2992146101472991" total="5.967487230232974">
        <stand>1.5714579139191009e-06 1.652806987907812e-05 4.18755771703125 3.9776254567792925e-05 5.133361628260076e-22 0.001797261696145613 0.001302271042118229 0.4187557717031249</stand>
        <channel-parameters>0.022720324809355086 4.220025892501977 0.035153920339806535 1.0062947178383419e-07 1.4578942142108142e-05 0.0013333206923021904 0.0010861536098486662</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="4.309143804464901" sigma-channel="5.012752924349847" sigma-noise="0.34240080823206037" total="6.619188056069578">
        <stand>1.7115238782701568e-06 1.8909395178550773e-09 0.00048333434384511897 4.550712344805244e-09 1.4640435670653516e-20 0.00392588550820239 4.309141988729319 4.833343438451191e-05</stand>
        <channel-parameters>0.022515139971444966 0.00048131790923169204 4.0753780129964236e-06 0.03483581393580458 2.2332012232812304e-09 4.336185761340892 2.514649921276999</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="6.091473349746711" sigma-channel="2.1839034249625833" sigma-noise="0.3457845038304513" total="6.480358683230968">
        <stand>5.049389071253548e-07 6.374308732368203e-09 0.0016969755441475832 1.534033487802902e-08 2.6387980796837227e-21 6.091473054337124 0.0008309245829545524 0.00016969755441476598</stand>
        <channel-parameters>0.022524491466334316 0.0016923285315594283 1.344868670278681e-05 0.024267239006924537 0.025574119126659963 0.0008888473533833808 2.183501826924589</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="4.309449081933872" sigma-channel="5.011908669814706" sigma-noise="0.3062696168549336" total="6.616976725253986">
        <stand>2.001839181125208e-06 8.59989795316122e-09 0.0021745896216376374 2.0696411180775103e-08 1.420983462151665e-20 0.0010900439701818955 4.309448389927928 0.00021745896216376366</stand>
        <channel-parameters>0.022537829969914804 0.0022770965465870514 1.855096651818594e-05 0.03487212426818587 4.283957854846666e-10 4.33658384768242 2.5122778194778133</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="4.208444052442238" sigma-channel="4.219998475968616" sigma-noise="0.2992146101472991" total="5.9673208278623235">
        <stand>1.5714579139191009e-06 1.652806987907812e-05 4.187557765541627 3.9776254567792925e-05 6.154146830193423e-22 0.0018071941693246314 0.0012785078874949759 0.4187557765541627</stand>
        <channel-parameters>0.022720324809355086 4.219790542125332 0.035153920339806535 1.0062947178383419e-07 1.4578942142108142e-05 0.0013089909600507356 0.0010921641142255774</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="4.308920953201446" sigma-channel="5.012493688879155" sigma-noise="0.34240080823206037" total="6.618846657497799">
        <stand>1.7115238782701568e-06 1.8909395178551984e-09 0.00048344026547102143 4.550712344804813e-09 1.6362839867200988e-20 0.003944385443652087 4.308919120464826 4.834402654710216e-05</stand>
        <channel-parameters>0.022515139971444966 0.0005179238967102886 4.0753780129964236e-06 0.03483581393580458 2.2332012232812304e-09 4.335961494375988 2.5145198680105563</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="6.091095326380936" sigma-channel="2.18376795722568" sigma-noise="0.3457845038304513" total="6.4799576919262805">
        <stand>5.049389071253548e-07 6.374308732368154e-09 0.0015330170944943156 1.5340334878028875e-08 1.747950108398122e-21 6.091095072069535 0.0008511326661577466 0.00015330170944943927</stand>
        <channel-parameters>0.022524491466334316 0.001672869196885897 1.344868670278681e-05 0.024267239006924537 0.025574119126659963 0.0009104641181783787 2.1833663403594348</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="4.309214788474725" sigma-channel="5.011636195580442" sigma-noise="0.3062696168549336" total="6.6166177559437225">
        <stand>2.001839181125208e-06 8.599897953161018e-09 0.0021745598959414113 2.069641118077537e-08 1.1195627277558573e-20 0.0011186578084403014 4.309214089113248 0.0002174559895941411</stand>
        <channel-parameters>0.022537829969914804 0.002267828816259409 1.855096651818594e-05 0.03487212426818587 4.283957854846666e-10 4.336348071537424 2.51214123749109</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="0.19980493320886802" sigma-channel="0.17959515328496375" sigma-noise="0.2992146101472991" total="0.4021266135729517">
        <stand>2.0935633412619547e-06 8.269982068623863e-06 0.08726267788383257 1.9902439573362532e-05 9.867940709386561e-21 0.12694925226738654 0.12694477347845737 0.008726267788383256</stand>
        <channel-parameters>0.02272032480935508 0.08803759470211665 0.017589609251352417 0.005354848787936804 0.029541920739761265 0.1299714788890124 0.07670859585681783</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="0.21839282882920114" sigma-channel="0.17126275406295335" sigma-noise="0.34240080823206037" total="0.44075466201869784">
        <stand>2.5168677164059295e-07 1.1687222203108786e-05 0.12343636168698077 2.812632866041259e-05 6.5028625439160185e-22 0.1797401492804428 6.893863712099716e-05 0.012343636168698081</stand>
        <channel-parameters>0.022515139971444966 0.12876291582197802 0.025188456822556538 0.017420721187440386 0.017446286884754317 6.937128956812661e-05 0.1048894336341025</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="0.19983471940002837" sigma-channel="0.17466321232496435" sigma-noise="0.3457845038304513" total="0.4358991579558683">
        <stand>2.124284471777373e-06 8.259553548960423e-06 0.08715232850321104 1.9877342423124604e-05 6.674316261621457e-21 0.12697041396478434 0.12704701862023718 0.008715232850321103</stand>
        <channel-parameters>0.022524491466334312 0.09090979786843892 0.017426226536654665 0.02930689745959557 0.005287082782957926 0.13590331610398798 0.04555284286353378</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="0.21836150862779755" sigma-channel="0.17126086079521408" sigma-noise="0.3062696168549336" total="0.41329542593524216">
        <stand>9.602449144607321e-07 1.169712457678343e-05 0.12354085686146013 2.8150159594029744e-05 1.1186936761592919e-21 0.17962954985550714 7.477656644907695e-05 0.01235408568614601</stand>
        <channel-parameters>0.022537829969914817 0.12888565550475972 0.025232039678237016 0.017423241671398797 0.017452850367933138 7.524741472855686e-05 0.10471859262265858</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="0.19961929820600466" sigma-channel="0.1793454586218814" sigma-noise="0.2992146101472991" total="0.40192292876887603">
        <stand>2.0935633412619547e-06 8.269982068623863e-06 0.08734471168042489 1.9902439573362532e-05 9.867940709386561e-21 0.1267914686122231 0.12675329419549153 0.008734471168042487</stand>
        <channel-parameters>0.02272032480935508 0.08791844827883254 0.017589609251352417 0.005354848787936804 0.029541920739761265 0.12977543422406285 0.07659288252114088</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="0.2181607490742327" sigma-channel="0.17104469809267722" sigma-noise="0.34240080823206037" total="0.4405550075305167">
        <stand>2.5168677164059295e-07 1.1687222203108786e-05 0.1233202076450687 2.812632866041259e-05 6.5028625439160185e-22 0.17953872786732974 6.599172118986554e-05 0.01233202076450687</stand>
        <channel-parameters>0.022515139971444966 0.12856862295386934 0.025188456822556538 0.017420721187440386 0.017446286884754317 6.640587906787767e-05 0.10477189122006378</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="0.19964355015902782" sigma-channel="0.17441561007812761" sigma-noise="0.3457845038304513" total="0.43571237674444946">
        <stand>2.124284471777373e-06 8.259553548960425e-06 0.08723437361389251 1.98773424231246e-05 2.153005245684341e-22 0.1268053027977427 0.12685435560289296 0.00872343736138925</stand>
        <channel-parameters>0.022524491466334312 0.09077677139949479 0.017426226536654665 0.02930689745959557 0.005287082782957926 0.13569722277545465 0.04548376604958162</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="0.2181025455141875" sigma-channel="0.17102861301353678" sigma-noise="0.3062696168549336" total="0.41306244689825067">
        <stand>9.602449144607321e-07 1.169712457678343e-05 0.12342478492725843 2.8150159594029744e-05 1.1186936761592919e-21 0.17939535794674447 0.00010328149879096842 0.01234247849272584</stand>
        <channel-parameters>0.022537829969914817 0.12868793456835606 0.025232039678237016 0.017423241671398797 0.017452850367933138 0.00010393183509707507 0.10458207409329734</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="0.798941196810297" sigma-channel="0.6997339490401033" sigma-noise="0.2992146101472991" total="1.1033875195621563">
        <stand>2.0935633412619547e-06 8.269982068623865e-06 0.3491737632063554 1.9902439573362526e-05 5.0236789065967954e-21 0.5075603335868011 0.5074918749893808 0.03491737632063554</stand>
        <channel-parameters>0.022720324809355083 0.35197165917354045 0.01758960925135242 0.005354848787936804 0.029541920739761262 0.5195918485586254 0.3066608134237559</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="0.8732231861863807" sigma-channel="0.6652880453561869" sigma-noise="0.34240080823206037" total="1.1499414027094244">
        <stand>2.5168677164059295e-07 1.1687222203108786e-05 0.4935712143029148 2.812632866041259e-05 2.6011450175664074e-21 0.7186584650021016 0.00027133417458729127 0.04935712143029148</stand>
        <channel-parameters>0.022515139971444966 0.514760223985749 0.025188456822556538 0.017420721187440386 0.017446286884754324 0.00027303704252213307 0.41938142091535185</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="0.7990520385085352" sigma-channel="0.6798006035188785" sigma-noise="0.3457845038304513" total="1.1046175554817823">
        <stand>2.124284471777373e-06 8.259553548960423e-06 0.3487323826551377 1.9877342423124594e-05 8.612020982737364e-22 0.5076339891085747 0.5078990799549324 0.03487323826551375</stand>
        <channel-parameters>0.022524491466334312 0.36343965177033954 0.017426226536654665 0.02930689745959557 0.005287082782957926 0.543304124423152 0.18210775623320688</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="0.8730575763276319" sigma-channel="0.6652184675030984" sigma-noise="0.3062696168549336" total="1.139537721753307">
        <stand>9.60244914460732e-07 1.1697124576783429e-05 0.4939893181633747 2.815015959402974e-05 1.1830315282275936e-22 0.7181669115588846 0.000341863664309145 0.049398931816337456</stand>
        <channel-parameters>0.02253782996991481 0.5152460406144334 0.025232039678237016 0.017423241671398797 0.017452850367933138 0.0003440162894670048 0.4186695926965925</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="0.7987555609259563" sigma-channel="0.6994777317532213" sigma-noise="0.2992146101472991" total="1.1030906246788479">
        <stand>2.0935633412619547e-06 8.269982068623863e-06 0.34925579505067444 1.9902439573362526e-05 5.0236789065967954e-21 0.5074025499316375 0.5073003957064148 0.03492557950506745</stand>
        <channel-parameters>0.022720324809355083 0.35185251275025636 0.01758960925135242 0.005354848787936804 0.029541920739761262 0.5193958038936758 0.306545100088079</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="0.8729911080071975" sigma-channel="0.6650636169265357" sigma-noise="0.34240080823206037" total="1.1496353346592163">
        <stand>2.5168677164059295e-07 1.1687222203108786e-05 0.4934550630252833 2.8126328660412597e-05 1.9919328398935194e-21 0.7184570435889884 0.0002683872586561596 0.04934550630252832</stand>
        <channel-parameters>0.022515139971444966 0.5145659311176404 0.025188456822556538 0.017420721187440386 0.017446286884754324 0.00027007163202188414 0.41926387850131325</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="0.7988608683861569" sigma-channel="0.6795462675503638" sigma-noise="0.3457845038304513" total="1.1043227516761513">
        <stand>2.124284471777373e-06 8.259553548960423e-06 0.3488144258132766 1.9877342423124604e-05 1.062149254537608e-20 0.5074688779415333 0.5077064169375881 0.03488144258132766</stand>
        <channel-parameters>0.022524491466334312 0.3633066253013953 0.017426226536654665 0.02930689745959557 0.005287082782957926 0.5430980310946185 0.1820386794192547</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="0.8727986147888915" sigma-channel="0.6649794174433044" sigma-noise="0.3062696168549336" total="1.1391997743192859">
        <stand>9.60244914460732e-07 1.1697124576783429e-05 0.4938732489914995 2.815015959402974e-05 4.4747747046371675e-21 0.7179327196501218 0.00037036859665103645 0.04938732489914993</stand>
        <channel-parameters>0.02253782996991481 0.5150483196780298 0.025232039678237016 0.017423241671398797 0.017452850367933138 0.000372700709835523 0.41853307416723107</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="2.3966379432985097" sigma-channel="2.0956518556899604" sigma-noise="0.2992146101472991" total="3.197680333373004">
        <stand>2.0935633412619547e-06 8.269982068623866e-06 1.0476033297934624 1.9902439573362532e-05 9.365572818726882e-21 1.5225232171052392 1.5222841456851763 0.10476033297934623</stand>
        <channel-parameters>0.022720324809355086 1.0557958310973368 0.017589609251352414 0.005354848787936807 0.029541920739761255 1.5585795010109265 0.9198667269355908</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="2.6194374720980345" sigma-channel="1.9921304890969267" sigma-noise="0.34240080823206037" total="3.3086666301244176">
        <stand>2.5168677164059295e-07 1.1687222203108786e-05 1.4805974798363135 2.812632866041259e-05 1.5529916988218713e-21 2.1557739735931913 0.0008110556078307418 0.1480597479836314</stand>
        <channel-parameters>0.02251513997144497 1.5440863790891384 0.025188456822556524 0.017420721187440386 0.01744628688475432 0.0008161457170661498 1.258026720332017</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="2.3969649338467294" sigma-channel="2.0358141943819397" sigma-noise="0.3457845038304513" total="3.1637868530018127">
        <stand>2.1242844717773728e-06 8.259553548960425e-06 1.0462791994547782 1.98773424231246e-05 9.473223081011098e-21 1.522736856158683 1.5235045768474527 0.10462791994547775</stand>
        <channel-parameters>0.02252449146633431 1.0901859288420743 0.01742622653665466 0.02930689745959557 0.005287082782957926 1.6297062799409223 0.5462541918856686</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="2.6189137584460624" sigma-channel="1.991899638351874" sigma-noise="0.3062696168549336" total="3.304568734593498">
        <stand>9.602449144607321e-07 1.1697124576783429e-05 1.4818518735317874 2.8150159594029744e-05 1.5356982728982838e-21 2.1542665427678904 0.0010540959252693263 0.1481851873531787</stand>
        <channel-parameters>0.02253782996991481 1.5455404009068965 0.025232039678237013 0.017423241671398793 0.01745285036793313 0.0010607332887695323 1.2558722595604157</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="2.3964523000572346" sigma-channel="2.0953952356524286" sigma-noise="0.2992146101472991" total="3.1973730159257467">
        <stand>2.0935633412619547e-06 8.269982068623861e-06 1.047685344977627 1.9902439573362532e-05 1.0549725703853269e-20 1.522365433450076 1.5220926664022103 0.10476853449776269</stand>
        <channel-parameters>0.022720324809355086 1.055676684674053 0.017589609251352414 0.005354848787936807 0.029541920739761255 1.558383456345977 0.9197510135999141</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="2.619205407385784" sigma-channel="1.9919056652829246" sigma-noise="0.34240080823206037" total="3.3083475420431734">
        <stand>2.5168677164059295e-07 1.1687222203108786e-05 1.4804813521482802 2.812632866041259e-05 4.587225776144346e-22 2.155572552180079 0.0008081086918996104 0.14804813521482804</stand>
        <channel-parameters>0.02251513997144497 1.5438920862210297 0.025188456822556524 0.017420721187440386 0.01744628688475432 0.0008131803065659012 1.2579091779179787</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="2.396773756376635" sigma-channel="2.03555944193187" sigma-noise="0.3457845038304513" total="3.1634780865343486">
        <stand>2.1242844717773728e-06 8.259553548960421e-06 1.0463612259504647 1.9877342423124594e-05 1.162622832669544e-20 1.5225717449916412 1.523311913830109 0.10463612259504645</stand>
        <channel-parameters>0.02252449146633431 1.09005290237313 0.01742622653665466 0.02930689745959557 0.005287082782957926 1.6295001866123893 0.5461851150717165</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="2.618654810378813" sigma-channel="1.9916601661966646" sigma-noise="0.3062696168549336" total="3.3042191682367394">
        <stand>9.602449144607321e-07 1.1697124576783429e-05 1.4817358279328354 2.815015959402975e-05 2.242153119138458e-21 2.1540323508591284 0.0010826008576112177 0.14817358279328346</stand>
        <channel-parameters>0.02253782996991481 1.5453426799704928 0.025232039678237013 0.017423241671398793 0.01745285036793313 0.0010894177091380507 1.2557357410310552</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="4.793183074592799" sigma-channel="4.190557268890645" sigma-noise="0.2992146101472991" total="6.373766829225924">
        <stand>2.0935633412619543e-06 8.269982068623863e-06 2.095247695298015 1.9902439573362526e-05 1.0119124654716402e-20 3.0449675423828966 3.0444725517288695 0.20952476952980148</stand>
        <channel-parameters>0.022720324809355086 2.1115320889830316 0.01758960925135242 0.005354848787936804 0.029541920739761262 3.117060979689378 1.8396755972033438</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="5.238758888819896" sigma-channel="3.983489935277917" sigma-noise="0.34240080823206037" total="6.590146058558028">
        <stand>2.5168677164059295e-07 1.1687222203108786e-05 2.9611368560140887 2.8126328660412584e-05 3.47445426610681e-22 4.311447236479826 0.0016206377576959182 0.2961136856014088</stand>
        <channel-parameters>0.022515139971444966 3.088075611744222 0.025188456822556545 0.017420721187440393 0.017446286884754327 0.0016308087288821752 2.5159946694570143</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="4.793834288502201" sigma-channel="4.070875443238446" sigma-noise="0.3457845038304513" total="6.298606273063152">
        <stand>2.124284471777374e-06 8.259553548960426e-06 2.0925994402802854 1.9877342423124594e-05 8.612020982737363e-21 3.0453911567338445 3.0469128221862345 0.20925994402802844</stand>
        <channel-parameters>0.022524491466334316 2.1803053444496765 0.01742622653665466 0.02930689745959557 0.005287082782957929 3.2593095132175787 1.0924738453643608</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="5.2376980196967615" sigma-channel="3.9830195001620456" sigma-noise="0.3062696168549336" total="6.58723963147045">
        <stand>9.60244914460732e-07 1.1697124576783429e-05 2.96364568447772 2.8150159594029744e-05 4.137806956549592e-22 4.3084159895814 0.002122444316709599 0.29636456844777204</stand>
        <channel-parameters>0.022537829969914804 3.090981941345592 0.02523203967823702 0.017423241671398793 0.017452850367933145 0.0021358087877233244 2.5116762598561513</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="4.792997406521248" sigma-channel="4.190300610997792" sigma-noise="0.2992146101472991" total="6.3734584592961365">
        <stand>2.0935633412619543e-06 8.269982068623866e-06 2.0953296542441637 1.9902439573362526e-05 1.0119124654716402e-20 3.0448097587277334 3.0442810724459037 0.20953296542441632</stand>
        <channel-parameters>0.022720324809355086 2.1114129425597477 0.01758960925135242 0.005354848787936804 0.029541920739761262 3.1168649350244286 1.8395598838676661</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="5.238526869567068" sigma-channel="3.983265074289404" sigma-noise="0.34240080823206037" total="6.589825697900355">
        <stand>2.5168677164059295e-07 1.1687222203108786e-05 2.961020807955099 2.8126328660412584e-05 3.2053286103962674e-22 4.311245815066713 0.0016176908417647865 0.2961020807955099</stand>
        <channel-parameters>0.022515139971444966 3.087881318876114 0.025188456822556545 0.017420721187440393 0.017446286884754327 0.0016278433183819266 2.5158771270429763</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="4.7936430862331445" sigma-channel="4.070620651638249" sigma-noise="0.3457845038304513" total="6.2982960751955686">
        <stand>2.124284471777374e-06 8.259553548960421e-06 2.0926814105301994 1.98773424231246e-05 9.257922556442665e-21 3.045226045566803 3.0467201591688897 0.2092681410530199</stand>
        <channel-parameters>0.022524491466334316 2.1801723179807326 0.01742622653665466 0.02930689745959557 0.005287082782957929 3.259103419889045 1.0924047685504086</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="5.23743911710461" sigma-channel="3.982779988320658" sigma-noise="0.3062696168549336" total="6.586888948430319">
        <stand>9.60244914460732e-07 1.1697124576783429e-05 2.963529718451524 2.8150159594029744e-05 6.559937857944476e-22 4.3081817976726375 0.00215094924905149 0.2963529718451524</stand>
        <channel-parameters>0.022537829969914804 3.0907842204091875 0.02523203967823702 0.017423241671398793 0.017452850367933145 0.002164493208091842 2.51153974132679</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="0.236819400917214" sigma-channel="0.17960479023456388" sigma-noise="0.2992146101472991" total="0.4217471899747407">
        <stand>5.221054273428546e-07 8.258087810454254e-06 0.08723594608332835 1.98738149944304e-05 3.355099841191431e-21 0.17962619430584942 0.1270104212834693 0.008723594608332835</stand>
        <channel-parameters>0.02272032480935508 0.08792114195616636 0.017564311088454115 0.00535494941740859 0.02955649968190337 0.1300386919145622 0.07675097222388114</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="0.21835733521445932" sigma-channel="0.22591906580793328" sigma-noise="0.34240080823206037" total="0.46471245261500926">
        <stand>1.96321064991075e-06 1.1689113142626645e-05 0.12339841744984612 2.8130879372757395e-05 3.2384787237168625e-21 0.00012130469626362868 0.179723312544246 0.01233984174498461</stand>
        <channel-parameters>0.022515139971444966 0.12877498801245985 0.025192532200569537 0.017415092748364194 0.0174462846515531 0.1808512392661219 5.003639072371057e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="0.23676558198977243" sigma-channel="0.1749672889736363" sigma-noise="0.3457845038304513" total="0.45413479949791447">
        <stand>2.6292233789027275e-06 8.265927857692793e-06 0.0872026810394087 1.9892682758002623e-05 1.5519579479307956e-21 0.17952801263482565 0.1270719574379921 0.00872026810394087</stand>
        <channel-parameters>0.022524491466334312 0.09098253643217231 0.01743967522335745 0.00503965845267103 0.03086120190961789 0.13592999337724804 0.04549132057079414</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="0.21837355043963902" sigma-channel="0.22596408462466228" sigma-noise="0.3062696168549336" total="0.4388027498550378">
        <stand>1.0415942666644762e-06 1.1688524678830273e-05 0.12339214146179277 2.812946318284897e-05 1.3725408441237672e-21 6.090857326817009e-05 0.17974739528714648 0.01233921414617928</stand>
        <channel-parameters>0.022537829969914817 0.12880115069592052 0.025213488711718853 0.01744888259678706 0.017452850796328925 0.18087921713764 2.509539088822388e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="0.23646604344636887" sigma-channel="0.17933017122728612" sigma-noise="0.2992146101472991" total="0.4214319434276286">
        <stand>5.221054273428546e-07 8.258087810454254e-06 0.08711988361048334 1.9873814994430396e-05 7.948177698651358e-21 0.17936944834524338 0.1267951788458802 0.008711988361048332</stand>
        <channel-parameters>0.02272032480935508 0.08778183317235562 0.017564311088454115 0.00535494941740859 0.02955649968190337 0.1298183175173612 0.07664126939258072</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="0.21817147983413487" sigma-channel="0.2256363948670324" sigma-noise="0.34240080823206037" total="0.46448777247584877">
        <stand>1.96321064991075e-06 1.1689113142626645e-05 0.12339832920902434 2.813087937275739e-05 3.2384787237168625e-21 0.00015163512435659596 0.17949749736382095 0.012339832920902431</stand>
        <channel-parameters>0.022515139971444966 0.1285981858386351 0.025192532200569537 0.017415092748364194 0.0174462846515531 0.18062400689071753 6.254724312779856e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="0.2365175586486884" sigma-channel="0.1747348060254068" sigma-noise="0.3457845038304513" total="0.45391599561498563">
        <stand>2.6292233789027275e-06 8.265927857692795e-06 0.0873186783036278 1.9892682758002623e-05 6.145035805390722e-21 0.17926593163776064 0.12689950250385107 0.008731867830362778</stand>
        <channel-parameters>0.022524491466334312 0.09084424940777999 0.01743967522335745 0.00503965845267103 0.03086120190961789 0.1357455168135097 0.045424910819591435</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="0.21820420967785442" sigma-channel="0.22567401726783543" sigma-noise="0.3062696168549336" total="0.43856917059844525">
        <stand>1.0415942666644762e-06 1.168852467883027e-05 0.12339218079520545 2.812946318284897e-05 5.965618701583694e-21 6.0754557044012596e-05 0.17954159940480924 0.012339218079520547</stand>
        <channel-parameters>0.022537829969914817 0.12858306748707668 0.025213488711718853 0.01744888259678706 0.017452850796328925 0.18067212541301253 2.5031933526789014e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="0.9467475613138342" sigma-channel="0.6997354239278883" sigma-noise="0.2992146101472991" total="1.2146974896157618">
        <stand>5.221054273428547e-07 8.258087810454252e-06 0.3487696892429953 1.9873814994430396e-05 3.5883420761405676e-22 0.7181196582824886 0.5077188214774936 0.03487696892429951</stand>
        <channel-parameters>0.022720324809355083 0.3514756046489494 0.01756431108845411 0.005354949417408589 0.02955649968190337 0.5198242060624473 0.3068393346485738</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="0.8731505124819348" sigma-channel="0.8886089269167944" sigma-noise="0.34240080823206037" total="1.2919968869628324">
        <stand>1.9632106499107502e-06 1.1689113142626643e-05 0.4935935374371018 2.8130879372757395e-05 6.06429810867756e-21 0.0005307144271939658 0.7185545274063464 0.049359353743710165</stand>
        <channel-parameters>0.022515139971444966 0.5148347487891023 0.02519253220056954 0.017415092748364194 0.0174462846515531 0.723064108501381 0.00021891184150097428</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="0.9466901897078134" sigma-channel="0.6800655975226431" sigma-noise="0.3457845038304513" total="1.2158447496749396">
        <stand>2.6292233789027284e-06 8.265927857692793e-06 0.34898472143423814 1.989268275800262e-05 2.9783239231966716e-21 0.7177189290437053 0.508029147350757 0.034898472143423814</stand>
        <channel-parameters>0.022524491466334312 0.36372271519210075 0.01743967522335745 0.00503965845267103 0.030861201909617893 0.5434432586633847 0.18186566765637258</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="0.873240153273392" sigma-channel="0.8887512695803599" sigma-noise="0.3062696168549336" total="1.2830542711351327">
        <stand>1.041594266664476e-06 1.168852467883027e-05 0.49356862484775815 2.812946318284897e-05 3.1936244477651055e-21 0.00024340326873644404 0.7186808873250802 0.04935686248477582</stand>
        <channel-parameters>0.02253782996991481 0.5148774779704164 0.025213488711718846 0.01744888259678706 0.017452850796328925 0.7232062309636189 0.00010028637751074324</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="0.946394204868604" sigma-channel="0.6994536310924162" sigma-noise="0.2992146101472991" total="1.2142597563877522">
        <stand>5.221054273428547e-07 8.258087810454252e-06 0.3486536295322516 1.98738149944304e-05 4.23424364984587e-21 0.7178629123218826 0.5075035790399045 0.03486536295322515</stand>
        <channel-parameters>0.022720324809355083 0.35133629586513854 0.01756431108845411 0.005354949417408589 0.02955649968190337 0.5196038316652463 0.3067296318172735</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="0.8729646570931641" sigma-channel="0.888321596365002" sigma-noise="0.34240080823206037" total="1.2916736679905723">
        <stand>1.9632106499107502e-06 1.1689113142626643e-05 0.4935934491983801 2.8130879372757395e-05 6.06429810867756e-21 0.0005610448552869331 0.7183287122259214 0.04935934491983799</stand>
        <channel-parameters>0.022515139971444966 0.5146579466152776 0.02519253220056954 0.017415092748364194 0.0174462846515531 0.7228368761259767 0.00023142269390506222</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="0.946442165311418" sigma-channel="0.6798264615603309" sigma-noise="0.3457845038304513" total="1.2155178786041267">
        <stand>2.6292233789027284e-06 8.265927857692793e-06 0.34910071593790776 1.989268275800262e-05 1.6757557495576454e-20 0.7174568480466402 0.5078566924166158 0.034910071593790774</stand>
        <channel-parameters>0.022524491466334312 0.3635844281677085 0.01743967522335745 0.00503965845267103 0.030861201909617893 0.5432587820996464 0.18179925790516982</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="0.87307081250383" sigma-channel="0.8884564127175112" sigma-noise="0.3062696168549336" total="1.282734781298704">
        <stand>1.041594266664476e-06 1.1688524678830273e-05 0.49356866418023476 2.812946318284897e-05 5.490163376495069e-21 0.0002432492525122866 0.7184750914427429 0.049356866418023476</stand>
        <channel-parameters>0.02253782996991481 0.5146593947615725 0.025213488711718846 0.01744888259678706 0.017452850796328925 0.7229991392389914 0.00010022292014930837</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="2.8398893221092565" sigma-channel="2.095630722338263" sigma-noise="0.2992146101472991" total="3.542057152159429">
        <stand>5.221054273428547e-07 8.258087810454254e-06 1.0461929962327412 1.9873814994430406e-05 8.396720458168929e-21 2.1541022288868596 1.522941221994892 0.10461929962327407</stand>
        <channel-parameters>0.022720324809355086 1.0542875051630372 0.017564311088454118 0.005354949417408591 0.029556499681903374 1.559252243790141 0.9204083011144211</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="2.619265673997157" sigma-channel="2.662913166346404" sigma-noise="0.34240080823206037" total="3.7508529051348813">
        <stand>1.96321064991075e-06 1.1689113142626643e-05 1.4807805240636234 2.8130879372757395e-05 8.504370720453146e-21 0.0016224737096748646 2.155437767038614 0.1480780524063623</stand>
        <channel-parameters>0.02251513997144497 1.5443274441934822 0.025192532200569523 0.017415092748364197 0.0174462846515531 2.1689650931287385 0.0006692463769070108</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="2.8398225306671847" sigma-channel="2.036446116291533" sigma-noise="0.3457845038304513" total="3.511591051551008">
        <stand>2.629223378902729e-06 8.265927857692793e-06 1.0470701705852634 1.989268275800262e-05 8.934971769590014e-21 2.15289470613405 1.52391498711813 0.10470701705852632</stand>
        <channel-parameters>0.02252449146633431 1.0910298585519098 0.017439675223357456 0.005039658452671031 0.030861201909617896 1.6301452994264158 0.5455305932179149</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="2.6195511124137543" sigma-channel="2.6633278453291767" sigma-noise="0.3062696168549336" total="3.7482214876474895">
        <stand>1.0415942666644758e-06 1.168852467883027e-05 1.4807059138797452 2.812946318284898e-05 7.64316862217941e-21 0.0007300557899851748 2.1558368660929035 0.14807059138797446</stand>
        <channel-parameters>0.02253782996991481 1.5444143507024053 0.02521348871171885 0.017448882596787053 0.017452850796328922 2.169411601166229 0.00030079567517079473</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="2.839535974434167" sigma-channel="2.095348486542146" sigma-noise="0.2992146101472991" total="3.5416068687935787">
        <stand>5.221054273428547e-07 8.258087810454249e-06 1.0460769600929989 1.98738149944304e-05 6.243715212484588e-21 2.153845482926253 1.5227259795573027 0.10460769600929985</stand>
        <channel-parameters>0.022720324809355086 1.054148196379226 0.017564311088454118 0.005354949417408591 0.029556499681903374 1.5590318693929401 0.9202985982831212</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="2.619079818618048" sigma-channel="2.662625552385798" sigma-noise="0.34240080823206037" total="3.750518929693342">
        <stand>1.96321064991075e-06 1.1689113142626643e-05 1.4807804358428225 2.8130879372757395e-05 1.0226774917000619e-20 0.0016528041377678318 2.155211951858189 0.14807804358428214</stand>
        <channel-parameters>0.02251513997144497 1.5441506420196576 0.025192532200569523 0.017415092748364197 0.0174462846515531 2.168737860753334 0.0006817572293110988</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="2.839574497495475" sigma-channel="2.0362065679273056" sigma-noise="0.3457845038304513" total="3.5112515485487856">
        <stand>2.629223378902729e-06 8.265927857692793e-06 1.0471861415311745 1.9892682758002623e-05 6.243715212484588e-21 2.1526326251369854 1.5237425321839884 0.10471861415311744</stand>
        <channel-parameters>0.02252449146633431 1.0908915715275174 0.017439675223357456 0.005039658452671031 0.030861201909617896 1.629960822862677 0.5454641834667121</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="2.619381771639201" sigma-channel="2.663032697144415" sigma-noise="0.3062696168549336" total="3.747893420291517">
        <stand>1.0415942666644758e-06 1.1688524678830272e-05 1.4807059532042337 2.812946318284897e-05 1.0765026228421704e-20 0.0007299017737610171 2.155631070210565 0.14807059532042333</stand>
        <channel-parameters>0.02253782996991481 1.5441962674935616 0.02521348871171885 0.017448882596787053 0.017452850796328922 2.1692045094416015 0.00030073221780935996</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="5.679601955390655" sigma-channel="4.190502195710323" sigma-noise="0.2992146101472991" total="7.06453936268006">
        <stand>5.221054273428547e-07 8.258087810454252e-06 2.0923279346124763 1.9873814994430406e-05 7.750818884463627e-21 4.308076084793416 3.0457748227709884 0.2092327934612476</stand>
        <channel-parameters>0.022720324809355086 2.108505355934168 0.01756431108845411 0.005354949417408589 0.02955649968190338 3.1183943003816808 1.8407617508131922</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="5.238438418777194" sigma-channel="5.325189818579498" sigma-noise="0.34240080823206037" total="7.477708337766432">
        <stand>1.96321064991075e-06 1.1689113142626643e-05 2.9615610039865996 2.81308793727574e-05 1.0119124654716402e-20 0.003260112633396212 4.310762626487016 0.29615610039865986</stand>
        <channel-parameters>0.022515139971444966 3.088566487300052 0.025192532200569544 0.01741509274836419 0.0174462846515531 4.3378165700697755 0.0013447481800160652</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="5.679521056097936" sigma-channel="4.072113404239624" sigma-noise="0.3457845038304513" total="6.997044656620187">
        <stand>2.629223378902729e-06 8.265927857692795e-06 2.0941983664042647 1.9892682758002623e-05 6.674316261621457e-21 4.305658371769569 3.047743746769189 0.2094198366404265</stand>
        <channel-parameters>0.022524491466334316 2.1819905735916243 0.017439675223357452 0.00503965845267103 0.030861201909617893 3.260198360570962 1.0910279815602284</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="5.2390175532030705" sigma-channel="5.32601450387148" sigma-noise="0.3062696168549336" total="7.477134243574053">
        <stand>1.0415942666644758e-06 1.1688524678830272e-05 2.961411847435218 2.812946318284897e-05 1.0119124654716402e-20 0.001460034571858271 4.3115708342446375 0.2961411847435217</stand>
        <channel-parameters>0.022537829969914804 3.0887196598003883 0.025213488711718846 0.017448882596787063 0.01745285079632893 4.338719656470144 0.0006015596216608723</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="5.679248637320461" sigma-channel="4.1902199182794675" sigma-noise="0.2992146101472991" total="7.064087869709571">
        <stand>5.221054273428547e-07 8.258087810454254e-06 2.0922119780390034 1.98738149944304e-05 2.583606294821209e-21 4.30781933883281 3.045559580333399 0.20922119780390036</stand>
        <channel-parameters>0.022720324809355086 2.108366047150358 0.01756431108845411 0.005354949417408589 0.02955649968190338 3.11817392598448 1.8406520479818917</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="5.238252563432573" sigma-channel="5.324902178006299" sigma-noise="0.34240080823206037" total="7.477373297965142">
        <stand>1.96321064991075e-06 1.1689113142626643e-05 2.9615609158262917 2.8130879372757395e-05 1.0119124654716402e-20 0.0032904430614891797 4.31053681130659 0.2961560915826291</stand>
        <channel-parameters>0.022515139971444966 3.0883896851262276 0.025192532200569544 0.01741509274836419 0.0174462846515531 4.33758933769437 0.0013572590324201534</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="5.679272993309564" sigma-channel="4.071873817103237" sigma-noise="0.3457845038304513" total="6.9967038695399655">
        <stand>2.629223378902729e-06 8.265927857692796e-06 2.0943142578286107 1.989268275800262e-05 7.535518359895193e-21 4.305396290772502 3.0475712918350477 0.20943142578286103</stand>
        <channel-parameters>0.022524491466334316 2.1818522865672314 0.017439675223357452 0.00503965845267103 0.030861201909617893 3.2600138840072246 1.090961571809026</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="5.238848212413083" sigma-channel="5.325719328330997" sigma-noise="0.3062696168549336" total="7.476805336176045">
        <stand>1.0415942666644758e-06 1.1688524678830273e-05 2.961411886732741 2.812946318284897e-05 1.0119124654716402e-20 0.0014598805556341131 4.311365038362299 0.296141188673274</stand>
        <channel-parameters>0.022537829969914804 3.088501576591545 0.025213488711718846 0.017448882596787063 0.01745285079632893 4.338512564745515 0.0006014961642994372</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="0.243142553525574" sigma-channel="0.1694064898348379" sigma-noise="0.2992146101472991" total="0.42112497320712033">
        <stand>7.808403155812124e-07 6.85244842240175e-09 1.3792179128684426e-06 1.6491020116454743e-08 3.355099841191431e-21 0.2199178708578934 0.10370357472014279 1.379217912867685e-07</stand>
        <channel-parameters>0.02272032480935508 6.525768546740541e-05 1.4574625333513461e-05 0.0061617366361729105 0.034123998790165234 0.106176147336554 0.12532578590495588</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="0.20628442316654802" sigma-channel="0.20475584505322408" sigma-noise="0.34240080823206037" total="0.44912863725505586">
        <stand>3.6871449399527956e-07 9.53898931580952e-06 0.10073373670594536 2.2956417181257684e-05 7.831556581176788e-21 0.10378274426542264 0.14674347020538198 0.010073373670594535</stand>
        <channel-parameters>0.022515139971444966 0.10509587493006514 0.020558556715742436 2.295839476417716e-06 0.028476668421312214 0.14766441851733067 0.08564184858038872</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="0.1913670194477913" sigma-channel="0.19003339101665864" sigma-noise="0.3457845038304513" total="0.4385213209444816">
        <stand>2.7226876681779717e-06 1.349486257084017e-05 0.14243721288315717 3.24765742704531e-05 1.5519579479307956e-21 0.07324777653009548 0.1037538187799141 0.014243721288315716</stand>
        <channel-parameters>0.022524491466334312 0.1485335491445287 0.02847182124875036 0.014027678313748024 0.01475548718463079 0.11098637483805149 3.9976994839583805e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="0.20626332616278917" sigma-channel="0.20477284969846637" sigma-noise="0.3062696168549336" total="0.4222292717254877">
        <stand>8.532881260288883e-07 9.545927850567025e-06 0.10080693086433885 2.2973115375714813e-05 8.262157630313657e-21 0.10364113087180854 0.14676313368261956 0.010080693086433886</stand>
        <channel-parameters>0.022537829969914817 0.1051936343628164 0.020591661541261415 1.0466347694933916e-05 0.028496734698810092 0.14768726235376683 0.08550238300071512</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="0.24279045033359756" sigma-channel="0.16915754599864175" sigma-noise="0.2992146101472991" total="0.42082164995051513">
        <stand>7.808403155812124e-07 6.852448422401492e-09 0.0001434780316514409 1.6491020116456275e-08 7.948177698651358e-21 0.2196114077070456 0.10352783000578074 1.4347803165144016e-05</stand>
        <channel-parameters>0.02272032480935508 8.053824239939005e-05 1.4574625333513461e-05 0.0061617366361729105 0.034123998790165234 0.10599621239471532 0.12514169639325437</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="0.2060687681701515" sigma-channel="0.20449956759056628" sigma-noise="0.34240080823206037" total="0.44891282431877616">
        <stand>3.6871449399527956e-07 9.53898931580952e-06 0.10066666429997974 2.295641718125768e-05 9.419397949868991e-22 0.10368053730646534 0.1465590928826433 0.010066666429997975</stand>
        <channel-parameters>0.022515139971444966 0.10493545298895819 0.020558556715742436 2.295839476417716e-06 0.028476668421312214 0.14747888405973686 0.08554587176134815</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="0.19129145912906417" sigma-channel="0.18977449365226978" sigma-noise="0.3457845038304513" total="0.4383762127054492">
        <stand>2.7226876681779717e-06 1.3494862570840173e-05 0.14248454511325087 3.24765742704531e-05 5.337658838259095e-21 0.07315668947926957 0.10361300991582384 0.014248454511325089</stand>
        <channel-parameters>0.022524491466334312 0.1483148541867622 0.02847182124875036 0.014027678313748024 0.01475548718463079 0.11083575035449784 3.781431890576211e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="0.20603454234921895" sigma-channel="0.20451007004362598" sigma-noise="0.3062696168549336" total="0.42199014158955034">
        <stand>8.532881260288883e-07 9.545927850567025e-06 0.10073996599529146 2.2973115375714806e-05 1.3725408441237672e-21 0.1034895256567418 0.14659510204832218 0.010073996599529145</stand>
        <channel-parameters>0.022537829969914817 0.10501006919777477 0.020591661541261415 1.0466347694933916e-05 0.028496734698810092 0.14751817266867004 0.08539091606255528</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="0.9720420183719584" sigma-channel="0.657944964161098" sigma-noise="0.2992146101472991" total="1.2113160794240203">
        <stand>7.808403155812123e-07 6.85244842240207e-09 0.00021866678312168272 1.649102011645746e-08 4.951912065073984e-21 0.8792117887053021 0.414550681809028 2.186667831216797e-05</stand>
        <channel-parameters>0.022720324809355083 0.00028395157726758655 1.4574625333513463e-05 0.0061617366361729105 0.03412399879016524 0.42443468693345787 0.5010270093522713</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="0.8248141985245141" sigma-channel="0.8025348235989732" sigma-noise="0.34240080823206037" total="1.2006743599555376">
        <stand>3.6871449399527956e-07 9.53898931580952e-06 0.4028343374167249 2.2956417181257684e-05 1.0657375966137486e-20 0.41497766662325464 0.5866973148374199 0.040283433741672495</stand>
        <channel-parameters>0.022515139971444966 0.4201428668086002 0.020558556715742436 2.295839476417716e-06 0.028476668421312214 0.590379372382932 0.342423429092994</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="0.765354665087978" sigma-channel="0.7424455003430411" sigma-noise="0.3457845038304513" total="1.1209638742800014">
        <stand>2.7226876681779717e-06 1.3494862570840173e-05 0.5698198504409849 3.2476574270453096e-05 2.9783239231966716e-21 0.2928544755441431 0.41480406182352103 0.05698198504409849</stand>
        <channel-parameters>0.022524491466334312 0.5938061541414651 0.02847182124875036 0.014027678313748022 0.014755487184630788 0.44371956262687545 0.00015666396545761772</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="0.8247101151592026" sigma-channel="0.8025612858331078" sigma-noise="0.3062696168549336" total="1.1908200828724986">
        <stand>8.532881260288883e-07 9.545927850567021e-06 0.4031272753569559 2.2973115375714813e-05 7.786702305225032e-21 0.4143371156646341 0.5868004872790322 0.04031272753569559</stand>
        <channel-parameters>0.02253782996991481 0.42049918970370315 0.02059166154126142 1.0466347694933914e-05 0.028496734698810103 0.5904954148874221 0.34184233159562066</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="0.9716899151641274" sigma-channel="0.6576887121925046" sigma-noise="0.2992146101472991" total="1.2108943456399093">
        <stand>7.808403155812123e-07 6.852448422402329e-09 0.00036076221513555454 1.6491020116454396e-08 3.5883420761405676e-22 0.8789053255544541 0.41437493709466605 3.607622151355515e-05</stand>
        <channel-parameters>0.022720324809355083 0.0002992321341996027 1.4574625333513463e-05 0.0061617366361729105 0.03412399879016524 0.4242547519916193 0.5008429198405698</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="0.8245985443125902" sigma-channel="0.802273401861304" sigma-noise="0.34240080823206037" total="1.2003514835640936">
        <stand>3.6871449399527956e-07 9.538989315809522e-06 0.40276726660697537 2.2956417181257684e-05 6.06429810867756e-21 0.4148754596642974 0.5865129375146813 0.04027672666069753</stand>
        <channel-parameters>0.022515139971444966 0.4199824448674931 0.020558556715742436 2.295839476417716e-06 0.028476668421312214 0.5901938379253381 0.3423274522739535</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="0.7652791039149667" sigma-channel="0.7421805682840056" sigma-noise="0.3457845038304513" total="1.120736822771758">
        <stand>2.7226876681779717e-06 1.3494862570840173e-05 0.5698671815446473 3.24765742704531e-05 1.8300544588316895e-21 0.29276338849331707 0.41466325295943074 0.056986718154464724</stand>
        <channel-parameters>0.022524491466334312 0.5935874591836988 0.02847182124875036 0.014027678313748022 0.014755487184630788 0.4435689381433218 0.0001545012895237673</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="0.8244813321287505" sigma-channel="0.8022932210984733" sigma-noise="0.3062696168549336" total="1.1904809775287595">
        <stand>8.532881260288883e-07 9.545927850567021e-06 0.4030603120815654 2.2973115375714813e-05 8.97085519035142e-22 0.4141855104495673 0.5866324556447348 0.04030603120815654</stand>
        <channel-parameters>0.02253782996991481 0.4203156245386615 0.02059166154126142 1.0466347694933914e-05 0.028496734698810103 0.5903263252023253 0.34173086465746094</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="2.9157739446327793" sigma-channel="1.9700922890358736" sigma-noise="0.2992146101472991" total="3.5316470246109826">
        <stand>7.808403155812129e-07 6.852448422402377e-09 0.0007981102107257265 1.6491020116451815e-08 4.306010491368681e-21 2.6373289029650593 1.2434763007127225 7.981102107257728e-05</stand>
        <channel-parameters>0.022720324809355086 0.0008671352887347121 1.4574625333513468e-05 0.006161736636172911 0.03412399879016524 1.2731241258585355 1.5028969385451125</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="2.4742269360010516" sigma-channel="2.4044493137395175" sigma-noise="0.34240080823206037" total="3.4670468336400586">
        <stand>3.687144939952795e-07 9.538989315809519e-06 1.208435934629594 2.2956417181257684e-05 9.473223081011098e-21 1.2448307929108067 1.7599075671895208 0.12084359346295945</stand>
        <channel-parameters>0.02251513997144497 1.2602681784846932 0.020558556715742436 2.295839476417716e-06 0.028476668421312207 1.7709525826912016 1.0271743104599413</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="2.295988424789687" sigma-channel="2.2239576868271" sigma-noise="0.3457845038304513" total="3.2151388092359006">
        <stand>2.7226876681779713e-06 1.3494862570840173e-05 1.7095068872329429 3.247657427045311e-05 6.566665999337239e-21 0.8784723395816032 1.2442713766064728 0.17095068872329422</stand>
        <channel-parameters>0.02252449146633431 1.7811997674666287 0.02847182124875034 0.014027678313748019 0.014755487184630788 1.3310080633970731 0.0004678292204390047</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="2.4739015567112963" sigma-channel="2.4045162754955363" sigma-noise="0.3062696168549336" total="3.4634792491986968">
        <stand>8.53288126028888e-07 9.545927850567021e-06 1.209314855995566 2.2973115375714813e-05 7.427868097610975e-21 1.2428597417788354 1.7602334302027989 0.12093148559955662</stand>
        <channel-parameters>0.02253782996991481 1.2613140039460677 0.02059166154126142 1.0466347694933925e-05 0.0284967346988101 1.771317154977169 1.025415527848702</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="2.915421841415379" sigma-channel="1.9698355835348456" sigma-noise="0.2992146101472991" total="3.5312131233455033">
        <stand>7.808403155812129e-07 6.852448422402147e-09 0.0009401767840459851 1.6491020116452748e-08 6.136064950200371e-21 2.63702243981421 1.2433005559983599 9.401767840460316e-05</stand>
        <channel-parameters>0.022720324809355086 0.0008824158456668385 1.4574625333513468e-05 0.006161736636172911 0.03412399879016524 1.2729441909166963 1.502712849033411</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="2.474011288508538" sigma-channel="2.404187577348669" sigma-noise="0.34240080823206037" total="3.46671142096127">
        <stand>3.687144939952795e-07 9.53898931580952e-06 1.2083688774415067 2.2956417181257684e-05 1.0765026228421704e-20 1.2447285859518487 1.7597231898667822 0.12083688774415072</stand>
        <channel-parameters>0.02251513997144497 1.2601077565435865 0.020558556715742436 2.295839476417716e-06 0.028476668421312207 1.7707670482336086 1.0270783336409006</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="2.2959128563872393" sigma-channel="2.223692383778289" sigma-noise="0.3457845038304513" total="3.2149013336161736">
        <stand>2.7226876681779713e-06 1.3494862570840173e-05 1.7095542087239537 3.24765742704531e-05 6.136064950200371e-21 0.8783812525307769 1.2441305677423826 0.1709554208723953</stand>
        <channel-parameters>0.02252449146633431 1.7809810725088626 0.02847182124875034 0.014027678313748019 0.014755487184630788 1.3308574389135193 0.0004656665445051527</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="2.4736727803952165" sigma-channel="2.404247887475488" sigma-noise="0.3062696168549336" total="3.463129510588222">
        <stand>8.53288126028888e-07 9.54592785056702e-06 1.2092479063199981 2.2973115375714813e-05 1.162622832669544e-20 1.2427081365637689 1.7600653985685015 0.12092479063199978</stand>
        <channel-parameters>0.02253782996991481 1.261130438781026 0.02059166154126142 1.0466347694933925e-05 0.0284967346988101 1.7711480652920728 1.0253040609105424</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="5.831371836306554" sigma-channel="3.9394018803938513" sigma-noise="0.2992146101472991" total="7.04367191537521">
        <stand>7.808403155812122e-07 6.852448422402206e-09 0.0016673024158130065 1.6491020116452675e-08 6.889616786189891e-21 5.274504574354692 2.4868647290682637 0.00016673024158130997</stand>
        <channel-parameters>0.022720324809355086 0.0017419108559354644 1.457462533351346e-05 0.006161736636172911 0.034123998790165234 2.546158284246151 3.0057018323343736</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="4.948346036539379" sigma-channel="4.808224812005173" sigma-noise="0.34240080823206037" total="6.908139594246423">
        <stand>3.687144939952794e-07 9.53898931580952e-06 2.4168383176745043 2.295641718125769e-05 8.396720458168929e-21 2.489610482342135 3.519722945717673 0.24168383176745045</stand>
        <channel-parameters>0.022515139971444966 2.520456145998833 0.020558556715742436 2.295839476417716e-06 0.02847666842131222 3.541812398153607 2.0543006325103623</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="4.591939075157552" sigma-channel="4.447198404695903" sigma-noise="0.3457845038304513" total="6.40180014088052">
        <stand>2.7226876681779713e-06 1.3494862570840173e-05 3.419037451435623 3.24765742704531e-05 5.5978136387792865e-21 1.756899135637793 2.4884723487809 0.34190374514356225</stand>
        <channel-parameters>0.022524491466334316 3.5622901874543746 0.028471821248750365 0.014027678313748028 0.014755487184630788 2.6619408145523686 0.0009345771029110854</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="4.947688713485674" sigma-channel="4.808354323763631" sigma-noise="0.3062696168549336" total="6.906062263447847">
        <stand>8.53288126028888e-07 9.545927850567021e-06 2.4185962141995687 2.2973115375714813e-05 7.966119409032062e-21 2.485643680950137 3.5203828445884504 0.24185962141995682</stand>
        <channel-parameters>0.022537829969914804 2.522536225309615 0.020591661541261415 1.0466347694933916e-05 0.028496734698810106 3.5425497651117914 2.0507753222283243</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="5.831019733059741" sigma-channel="3.9391451322505904" sigma-noise="0.2992146101472991" total="7.043236818621905">
        <stand>7.808403155812122e-07 6.852448422402158e-09 0.001809271573730417 1.649102011645167e-08 6.0284146879161544e-21 5.274198111203844 2.4866889843539006 0.000180927157373051</stand>
        <channel-parameters>0.022720324809355086 0.0017571914128675975 1.457462533351346e-05 0.006161736636172911 0.034123998790165234 2.545978349304312 3.005517742822671</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="4.948130411729479" sigma-channel="4.807963046057305" sigma-noise="0.34240080823206037" total="6.907802945742788">
        <stand>3.687144939952794e-07 9.538989315809522e-06 2.4167713064676972 2.2956417181257684e-05 9.903824130147969e-21 2.4895082753831765 3.5195385683949336 0.2416771306467698</stand>
        <channel-parameters>0.022515139971444966 2.5202957240577266 0.020558556715742436 2.295839476417716e-06 0.02847666842131222 3.541626863696013 2.0542046556913216</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="4.591863482352818" sigma-channel="4.446933066786841" sigma-noise="0.3457845038304513" total="6.401561595746529">
        <stand>2.7226876681779713e-06 1.3494862570840173e-05 3.41908474047817 3.2476574270453096e-05 7.104917310758325e-21 1.7568080485869675 2.4883315399168104 0.341908474047817</stand>
        <channel-parameters>0.022524491466334316 3.5620714924966075 0.028471821248750365 0.014027678313748028 0.014755487184630788 2.6617901900688152 0.00093241442697721</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="4.947459959835349" sigma-channel="4.80808590537557" sigma-noise="0.3062696168549336" total="6.905711491646149">
        <stand>8.53288126028888e-07 9.545927850567023e-06 2.418529310431559 2.2973115375714813e-05 1.0334425179284836e-20 2.4854920757350705 3.5202148129541513 0.24185293104315592</stand>
        <channel-parameters>0.022537829969914804 2.5223526601445734 0.020591661541261415 1.0466347694933916e-05 0.028496734698810106 3.542380675426693 2.050663855290164</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="0.19133978935965978" sigma-channel="0.18346757835876668" sigma-noise="0.2992146101472991" total="0.3997507351170594">
        <stand>2.6379343046108125e-06 1.349797171830757e-05 0.1424701851432054 3.248405670742589e-05 2.8886153712931572e-21 0.0733346725778866 0.10359637230346752 0.014247018514320534</stand>
        <channel-parameters>0.02272032480935508 0.14369529263390587 0.028709137001834382 0.014906168089643679 0.014117755765940659 0.10606638892544361 6.117341523889778e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="0.206281696003183" sigma-channel="0.20471287333503183" sigma-noise="0.34240080823206037" total="0.4491077956270661">
        <stand>4.228828302328439e-08 9.54616462295234e-06 0.10080925605193566 2.2973685189295105e-05 2.5297811636791005e-21 0.10386234774682138 0.1466308938823757 0.010080925605193566</stand>
        <channel-parameters>0.022515139971444966 0.10517659382945199 0.02057402103318371 0.02844562273420411 1.2998761260042488e-05 0.14755113567583678 0.08564187929499191</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="0.243174847220755" sigma-channel="0.13973253651581916" sigma-noise="0.3457845038304513" total="0.4452259102649504">
        <stand>7.462543480702009e-07 7.068105408872184e-09 0.00014576359250789743 1.701001763135312e-08 1.0163978930668158e-20 0.2199490373303621 0.10371309386105558 1.45763592507905e-05</stand>
        <channel-parameters>0.022524491466334312 8.107640424097391e-05 1.4912477449276708e-05 0.03383028483297047 0.006121717153896786 0.11094281103324087 0.074347503904387</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="0.2062691377723379" sigma-channel="0.20472654370443255" sigma-noise="0.3062696168549336" total="0.422209655388143">
        <stand>2.421361505049738e-06 9.555396596691671e-06 0.10090666934800092 2.2995902746475422e-05 2.987294778387023e-21 0.10372747541334543 0.1466410240609412 0.01009066693480009</stand>
        <channel-parameters>0.022537829969914817 0.1052811969445288 0.020612086712965105 0.02846250085444413 3.650606911131886e-06 0.1475643838400678 0.08550236267121315</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="0.1912686300891706" sigma-channel="0.1832288197172851" sigma-noise="0.2992146101472991" total="0.39960714727939683">
        <stand>2.6379343046108125e-06 1.3497971718307574e-05 0.14251757541080923 3.248405670742589e-05 5.9207644256319365e-22 0.07324931065816791 0.10345943265810935 0.014251757541080916</stand>
        <channel-parameters>0.02272032480935508 0.14349392641326136 0.028709137001834382 0.014906168089643679 0.014117755765940659 0.10592618427000139 6.604298943332846e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="0.20606775635572497" sigma-channel="0.20445830277109162" sigma-noise="0.34240080823206037" total="0.44889356339725567">
        <stand>4.228828302328439e-08 9.54616462295234e-06 0.10074213327484118 2.2973685189295095e-05 2.332422349491369e-22 0.10375673798245187 0.1464513288532012 0.010074213327484118</stand>
        <channel-parameters>0.022515139971444966 0.10501272140222462 0.02057402103318371 0.02844562273420411 1.2998761260042488e-05 0.14737044371331204 0.08554591015567925</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="0.2428170683012737" sigma-channel="0.13952606224745664" sigma-noise="0.3457845038304513" total="0.4449658119383757">
        <stand>7.462543480702009e-07 7.068105408871925e-09 3.646919494475294e-06 1.7010017631354652e-08 9.778232157483047e-22 0.21963548218968304 0.10353928533528027 3.646919494482906e-07</stand>
        <channel-parameters>0.022524491466334312 7.440171153731729e-05 1.4912477449276708e-05 0.03383028483297047 0.006121717153896786 0.11075688652059557 0.07423686461549417</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="0.20602379320730282" sigma-channel="0.20444712490910524" sigma-noise="0.3062696168549336" total="0.4219543914448487">
        <stand>2.421361505049738e-06 9.555396596691671e-06 0.1008396380077319 2.2995902746475422e-05 2.987294778387023e-21 0.10360878485900034 0.14642644406705033 0.010083963800773187</stand>
        <channel-parameters>0.022537829969914817 0.10513101075883753 0.020612086712965105 0.02846250085444413 3.650606911131886e-06 0.14734845269265742 0.08539089578445945</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="0.7652523498101803" sigma-channel="0.7152699565553535" sigma-noise="0.2992146101472991" total="1.0893813164206094">
        <stand>2.6379343046108125e-06 1.3497971718307574e-05 0.5699518265381336 3.248405670742589e-05 4.664844698982738e-21 0.2932106474319684 0.41418007974583276 0.05699518265381334</stand>
        <channel-parameters>0.022720324809355083 0.5744791212046568 0.028709137001834376 0.014906168089643679 0.014117755765940659 0.42405524871861117 0.000251998022247259</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="0.8248058635696441" sigma-channel="0.8023726693248614" sigma-noise="0.34240080823206037" total="1.2005602552709873">
        <stand>4.22882830232844e-08 9.54616462295234e-06 0.40313633924339354 2.2973685189295098e-05 5.5260467972564745e-21 0.4152909763407313 0.5862542279857411 0.04031363392433935</stand>
        <channel-parameters>0.022515139971444966 0.4204605666769669 0.02057402103318371 0.02844562273420411 1.2998761260042488e-05 0.5899335047595602 0.34242356347099867</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="0.972162680151446" sigma-channel="0.5354596401443681" sigma-noise="0.3457845038304513" total="1.162490527269814">
        <stand>7.462543480702009e-07 7.068105408872749e-09 0.00036987766943659503 1.7010017631354212e-08 8.504370720453146e-21 0.8793258166104299 0.4145916626555593 3.698776694366254e-05</stand>
        <channel-parameters>0.022524491466334312 0.0003142935779084361 1.491247744927671e-05 0.033830284832970466 0.006121717153896785 0.44349235736399567 0.2972240566842088</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="0.8247085179781112" sigma-channel="0.8023572422851512" sigma-noise="0.3062696168549336" total="1.1906814696137473">
        <stand>2.4213615050497376e-06 9.555396596691671e-06 0.40352612958398065 2.2995902746475422e-05 7.356101256088164e-21 0.4147318658218641 0.5862422262529285 0.04035261295839807</stand>
        <channel-parameters>0.02253782996991481 0.4208995084995784 0.020612086712965105 0.028462500854444125 3.6506069111318843e-06 0.5899336386391556 0.3418422503547221</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="0.7651811896848032" sigma-channel="0.7150251065629329" sigma-noise="0.2992146101472991" total="1.0891705738718727">
        <stand>2.6379343046108125e-06 1.3497971718307574e-05 0.5699992156779248 3.248405670742589e-05 4.664844698982738e-21 0.29312528551224964 0.41404314010047466 0.05699992156779246</stand>
        <channel-parameters>0.022720324809355083 0.574277754984012 0.028709137001834376 0.014906168089643679 0.014117755765940659 0.4239150440631689 0.0002568675964416437</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="0.8245919247080467" sigma-channel="0.8021129900028459" sigma-noise="0.34240080823206037" total="1.2002397279306307">
        <stand>4.22882830232844e-08 9.54616462295234e-06 0.4030692180637139 2.2973685189295098e-05 3.229507868526511e-21 0.4151853665763618 0.5860746629565665 0.04030692180637138</stand>
        <channel-parameters>0.022515139971444966 0.42029669424973953 0.02057402103318371 0.02844562273420411 1.2998761260042488e-05 0.5897528127970353 0.34232759433168597</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="0.9718049012181592" sigma-channel="0.5352442315093939" sigma-noise="0.3457845038304513" total="1.1620921118762442">
        <stand>7.462543480702009e-07 7.068105408872749e-09 0.0002277643785728958 1.701001763135574e-08 3.911292862993219e-21 0.8790122614697509 0.4144178541297841 2.2776437857292616e-05</stand>
        <channel-parameters>0.022524491466334312 0.00030761888520472106 1.491247744927671e-05 0.033830284832970466 0.006121717153896785 0.4433064328513503 0.2971134173953159</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="0.8244631741967541" sigma-channel="0.80207220435144" sigma-noise="0.3062696168549336" total="1.1903194633409273">
        <stand>2.4213615050497376e-06 9.555396596691671e-06 0.4034590998389505 2.2995902746475422e-05 9.652640184818128e-21 0.414613175267519 0.5860276462590377 0.04034590998389505</stand>
        <channel-parameters>0.02253782996991481 0.42074932231388706 0.020612086712965105 0.028462500854444125 3.6506069111318843e-06 0.5897177074917452 0.34173078346796837</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="2.2956858806322407" sigma-channel="2.1422777113242875" sigma-noise="0.2992146101472991" total="3.1542125543305817">
        <stand>2.6379343046108125e-06 1.349797171830757e-05 1.709902873566411 3.24840567074259e-05 9.042622031874231e-21 0.8795465803761867 1.2424032995921406 0.17099028735664107</stand>
        <channel-parameters>0.022720324809355086 1.723235997393325 0.028709137001834372 0.014906168089643677 0.014117755765940654 1.2720255415003912 0.0007608636409361162</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="2.474203646601844" sigma-channel="2.4039658915455453" sigma-noise="0.34240080823206037" total="3.4666949687058133">
        <stand>4.22882830232844e-08 9.546164622952343e-06 1.2093418897345551 2.2973685189295105e-05 1.1087977015274355e-20 1.2457673192578245 1.7585831189280492 0.12093418897345551</stand>
        <channel-parameters>0.02251513997144497 1.2612178276036732 0.020574021033183707 0.02844562273420411 1.2998761260042491e-05 1.769619822316155 1.027174721273683</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="2.916130254342036" sigma-channel="1.6019509023308036" sigma-noise="0.3457845038304513" total="3.3450903241701404">
        <stand>7.462543480702008e-07 7.068105408871682e-09 0.0009675052862857692 1.7010017631357752e-08 3.3371581308107287e-21 2.637663894690611 1.243601179440903 9.675052862857494e-05</stand>
        <channel-parameters>0.02252449146633431 0.0009362060410215578 1.4912477449276713e-05 0.03383028483297046 0.006121717153896784 1.3302911475793417 0.8915615307637335</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="2.4738802039674614" sigma-channel="2.403888258284282" sigma-noise="0.3062696168549336" total="3.463028024736097">
        <stand>2.4213615050497367e-06 9.555396596691668e-06 1.2105113522002509 2.2995902746475422e-05 1.0011474392432185e-20 1.2440769069112472 1.7585120987648948 0.12105113522002504</stand>
        <channel-parameters>0.02253782996991481 1.2625483393130432 0.02061208671296511 0.028462500854444114 3.650606911131885e-06 1.7695849847700564 1.0254152841774125</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="2.295614713265984" sigma-channel="2.1420324855684933" sigma-noise="0.2992146101472991" total="3.153994207971791">
        <stand>2.6379343046108125e-06 1.349797171830757e-05 1.7099502530817647 3.248405670742588e-05 6.566665999337239e-21 0.8794612184564676 1.242266359946782 0.1709950253081764</stand>
        <channel-parameters>0.022720324809355086 1.723034631172681 0.028709137001834372 0.014906168089643677 0.014117755765940654 1.2718853368449488 0.0007657332151305903</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="2.4739897144698175" sigma-channel="2.4037058997451783" sigma-noise="0.34240080823206037" total="3.466361993971517">
        <stand>4.22882830232844e-08 9.546164622952345e-06 1.2092747821867673 2.2973685189295098e-05 9.365572818726882e-21 1.2456617094934548 1.7584035538988738 0.1209274782186767</stand>
        <channel-parameters>0.02251513997144497 1.261053955176446 0.020574021033183707 0.02844562273420411 1.2998761260042491e-05 1.7694391303536305 1.0270787521343705</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="2.9157724754168304" sigma-channel="1.6017349271649515" sigma-noise="0.3457845038304513" total="3.3446749959282704">
        <stand>7.462543480702008e-07 7.068105408871767e-09 0.0008254208577427034 1.701001763135703e-08 6.351365474768805e-21 2.6373503395499314 1.2434273709151276 8.254208577426834e-05</stand>
        <channel-parameters>0.02252449146633431 0.000929531348317945 1.4912477449276713e-05 0.03383028483297046 0.006121717153896784 1.330105223066696 0.8914508914748408</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="2.4736348669138124" sigma-channel="2.4036028766321356" sigma-noise="0.3062696168549336" total="3.4626546639210876">
        <stand>2.4213615050497367e-06 9.555396596691671e-06 1.2104443360685426 2.2995902746475422e-05 9.903824130147969e-21 1.2439582163569025 1.7582975187710037 0.12104443360685421</stand>
        <channel-parameters>0.02253782996991481 1.2623981531273525 0.02061208671296511 0.028462500854444114 3.650606911131885e-06 1.7693690536226463 1.0253038172906588</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="4.591336187496878" sigma-channel="4.283815904497264" sigma-noise="0.2992146101472991" total="6.2865710902818615">
        <stand>2.6379343046108125e-06 1.349797171830757e-05 3.419829453134624 3.2484056707425894e-05 8.396720458168929e-21 1.7590504797925137 2.4847381293616015 0.34198294531346246</stand>
        <channel-parameters>0.022720324809355086 3.4463713116763284 0.02870913700183439 0.014906168089643677 0.014117755765940663 2.543980980673061 0.0015241620689694872</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="4.948300315426606" sigma-channel="4.807259083677952" sigma-noise="0.34240080823206037" total="6.907434706367712">
        <stand>4.22882830232844e-08 9.54616462295234e-06 2.41865020268731 2.2973685189295095e-05 1.0119124654716402e-20 2.491481833633464 3.5170764553415097 0.24186502026873094</stand>
        <channel-parameters>0.022515139971444966 2.5223537189937333 0.02057402103318371 0.02844562273420411 1.2998761260042481e-05 3.539149298651048 2.05430145797771</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="5.832081617861076" sigma-channel="3.2030027899773077" sigma-noise="0.3457845038304513" total="6.662729905458029">
        <stand>7.462543480702006e-07 7.068105408871682e-09 0.0018639196444768956 1.701001763135646e-08 4.951912065073984e-21 5.2751710118108806 2.487115454618918 0.00018639196444768558</stand>
        <channel-parameters>0.022524491466334316 0.0018690747356913254 1.4912477449276706e-05 0.03383028483297047 0.006121717153896782 2.66048933290236 1.7830677418830205</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="4.947637727523552" sigma-channel="4.80708999548586" sigma-noise="0.3062696168549336" total="6.905145500691722">
        <stand>2.421361505049738e-06 9.555396596691671e-06 2.4209891733580826 2.2995902746475425e-05 9.257922556442665e-21 2.488094468545323 3.516916907532844 0.24209891733580827</stand>
        <channel-parameters>0.022537829969914804 2.5250215855332425 0.020612086712965105 0.02846250085444412 3.650606911131886e-06 3.539062003966408 2.0507748349114476</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="4.591264995689557" sigma-channel="4.28357064342489" sigma-noise="0.2992146101472991" total="6.286351970800025">
        <stand>2.6379343046108125e-06 1.349797171830757e-05 3.419876800161725 3.2484056707425894e-05 6.459015737053022e-21 1.7589651178727952 2.4846011897162428 0.34198768001617263</stand>
        <channel-parameters>0.022720324809355086 3.4461699454556842 0.02870913700183439 0.014906168089643677 0.014117755765940663 2.543840776017618 0.0015290316431639376</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="4.948086406011452" sigma-channel="4.806999062524871" sigma-noise="0.34240080823206037" total="6.907100504694302">
        <stand>4.22882830232844e-08 9.546164622952341e-06 2.4185831411553336 2.2973685189295098e-05 7.966119409032062e-21 2.491376223869094 3.516896890312335 0.2418583141155335</stand>
        <channel-parameters>0.022515139971444966 2.5221898465665054 0.02057402103318371 0.02844562273420411 1.2998761260042481e-05 3.538968606688523 2.0542054888383974</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="5.831723838966039" sigma-channel="3.202786761469719" sigma-noise="0.3457845038304513" total="6.662312878910728">
        <stand>7.462543480702006e-07 7.068105408872022e-09 0.0017219326435800493 1.701001763135617e-08 6.243715212484588e-21 5.274857456670201 2.4869416460931424 0.0001721932643580009</stand>
        <channel-parameters>0.022524491466334316 0.0018624000429876698 1.4912477449276706e-05 0.03383028483297047 0.006121717153896782 2.660303408389715 1.7829571025941275</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="4.9473924131808715" sigma-channel="4.806804581546322" sigma-noise="0.3062696168549336" total="6.904771035550913">
        <stand>2.421361505049738e-06 9.555396596691673e-06 2.4209222031795035 2.2995902746475422e-05 7.750818884463627e-21 2.487975777990977 3.516702327538953 0.2420922203179502</stand>
        <channel-parameters>0.022537829969914804 2.5248713993475502 0.020612086712965105 0.02846250085444412 3.650606911131886e-06 3.5388460728189974 2.050663368024694</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="0.24316543479341565" sigma-channel="0.16974895878728977" sigma-noise="0.2992146101472991" total="0.4212760622362017">
        <stand>1.9288482660668877e-06 1.1341030108890663e-09 5.918654613176495e-05 2.7293186922180017e-09 6.010472977535451e-22 0.21999367441368411 0.10359637230346748 5.918654613178103e-06</stand>
        <channel-parameters>0.02272032480935508 9.018681095661487e-06 2.412148980100862e-06 0.03597423714269956 0.005864679945458779 0.10606638892544357 0.12537893241779507</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="0.20623551890338204" sigma-channel="0.20472340156409535" sigma-noise="0.34240080823206037" total="0.44909138700635226">
        <stand>2.5107688616187794e-06 9.5564278213973e-06 0.1009175293226762 2.299838447947315e-05 4.817349237218713e-21 0.10366425800732192 0.14663089388237574 0.010091752932267618</stand>
        <channel-parameters>0.022515139971444966 0.10525791124014962 0.020596140415052176 2.30368409409519e-06 0.028450674545594464 0.14755113567583683 0.0855601087818898</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="0.1913636500494928" sigma-channel="0.19003085184314475" sigma-noise="0.3457845038304513" total="0.43851875022827397">
        <stand>4.0561718954710067e-07 1.3498589579086405e-05 0.14247674988835585 3.248554364375941e-05 5.570901073208232e-21 0.07321897966380732 0.10371309386105555 0.014247674988835583</stand>
        <channel-parameters>0.022524491466334312 0.1485627215966061 0.02847968459022733 0.014004655996773252 0.014763440161888065 0.11094281103324086 1.9465501173271355e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="0.20629533706956293" sigma-channel="0.20470527477972142" sigma-noise="0.3062696168549336" total="0.4222121431552551">
        <stand>2.4270214422165815e-06 9.55082176826615e-06 0.10085840645613889 2.2984893019302873e-05 2.96935306800632e-21 0.10382693869699075 0.1466410240609412 0.010085840645613886</stand>
        <channel-parameters>0.022537829969914817 0.10520113374849505 0.020602218283198786 1.047241273787665e-05 0.02848943278542045 0.14756438384006784 0.08554338393193163</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="0.24280501758877102" sigma-channel="0.16952533927583452" sigma-noise="0.2992146101472991" total="0.42097802810653956">
        <stand>1.9288482660668877e-06 1.134103010888549e-09 8.295241076834856e-05 2.7293186922149395e-09 6.010472977535451e-22 0.21965977193539923 0.10345943265810932 8.295241076833246e-06</stand>
        <channel-parameters>0.02272032480935508 3.314839219693736e-05 2.412148980100862e-06 0.03597423714269956 0.005864679945458779 0.10592618427000135 0.12519476694193615</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="0.20599677652175444" sigma-channel="0.2044928379290659" sigma-noise="0.34240080823206037" total="0.4488767160141023">
        <stand>2.5107688616187794e-06 9.5564278213973e-06 0.10085055064224023 2.2998384479473147e-05 7.113888165948676e-21 0.10350911886128046 0.14645132885320125 0.010085055064224023</stand>
        <channel-parameters>0.022515139971444966 0.10515738109735286 0.020596140415052176 2.30368409409519e-06 0.028450674545594464 0.1473704437133121 0.08544369414669645</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="0.19126133661780984" sigma-channel="0.18976982640272133" sigma-noise="0.3457845038304513" total="0.4383610486653913">
        <stand>4.0561718954710067e-07 1.3498589579086405e-05 0.1425240559546061 3.2485543643759416e-05 3.274362144478268e-21 0.07310455832842704 0.10353928533528023 0.014252405595460612</stand>
        <channel-parameters>0.022524491466334312 0.14836766526295628 0.02847968459022733 0.014004655996773252 0.014763440161888065 0.11075688652059554 1.7332768603899536e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="0.20604982394307578" sigma-channel="0.20445634460585316" sigma-noise="0.3062696168549336" total="0.42197156895343996">
        <stand>2.4270214422165815e-06 9.55082176826615e-06 0.10079131088467591 2.2984893019302873e-05 2.96935306800632e-21 0.10370799663520476 0.14642644406705038 0.010079131088467589</stand>
        <channel-parameters>0.022537829969914817 0.1051103350960351 0.020602218283198786 1.047241273787665e-05 0.02848943278542045 0.14734845269265748 0.08543181331692837</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="0.9721210733192325" sigma-channel="0.6579579210330475" sigma-noise="0.2992146101472991" total="1.211386556788157">
        <stand>1.9288482660668877e-06 1.1341030108885268e-09 2.3536057836867558e-05 2.7293186922143476e-09 2.4041891910141806e-21 0.8794738439373091 0.4141800797458327 2.3536057836931988e-06</stand>
        <channel-parameters>0.022720324809355083 2.7175885556240388e-05 2.4121489801008634e-06 0.03597423714269956 0.005864679945458781 0.424055248718611 0.501239481457392</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="0.8245839472056227" sigma-channel="0.8024411652447833" sigma-noise="0.34240080823206037" total="1.2004535905842337">
        <stand>2.5107688616187798e-06 9.556427821397298e-06 0.4035696484730581 2.299838447947315e-05 3.1936244477651055e-21 0.4144243233102255 0.5862542279857412 0.0403569648473058</stand>
        <channel-parameters>0.022515139971444966 0.42088084974640344 0.020596140415052176 2.30368409409519e-06 0.02845067454559446 0.5899335047595603 0.3420658131747691</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="0.7653010323639661" sigma-channel="0.7424314619540594" sigma-noise="0.3457845038304513" total="1.1209179581601256">
        <stand>4.0561718954710067e-07 1.3498589579086402e-05 0.5699779592157033 3.2485543643759416e-05 1.6147539342632556e-21 0.2927042866521589 0.4145916626555593 0.0569977959215703</stand>
        <channel-parameters>0.022524491466334312 0.5939583018859499 0.02847968459022733 0.014004655996773252 0.014763440161888065 0.44349235736399556 7.466290583904129e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="0.8248130623642979" sigma-channel="0.8023065672535987" sigma-noise="0.3062696168549336" total="1.1907197377693426">
        <stand>2.4270214422165807e-06 9.55082176826615e-06 0.40333298166897724 2.2984893019302876e-05 4.98779548583539e-21 0.41512934169528404 0.5862422262529285 0.04033329816689773</stand>
        <channel-parameters>0.02253782996991481 0.4206683370152904 0.020602218283198786 1.047241273787665e-05 0.02848943278542045 0.5899336386391558 0.34200617980522174</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="0.9717606560995674" sigma-channel="0.6577272629585923" sigma-noise="0.2992146101472991" total="1.2109720509192865">
        <stand>1.9288482660668877e-06 1.1341030108880092e-09 0.0001185995163832022 2.7293186922158787e-09 1.1590344905934035e-20 0.8791399414590241 0.4140431401004745 1.1859951638313776e-05</stand>
        <channel-parameters>0.022720324809355083 6.934295884886359e-05 2.4121489801008634e-06 0.03597423714269956 0.005864679945458781 0.4239150440631687 0.5010553159815332</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="0.8243452056077945" sigma-channel="0.8022059723940247" sigma-noise="0.34240080823206037" total="1.2001323900433518">
        <stand>2.5107688616187798e-06 9.556427821397298e-06 0.4035026713866078 2.2998384479473147e-05 8.97085519035142e-22 0.414269184164184 0.5860746629565667 0.04035026713866075</stand>
        <channel-parameters>0.022515139971444966 0.42078031960360657 0.020596140415052176 2.30368409409519e-06 0.02845067454559446 0.5897528127970355 0.3419493985395758</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="0.7651987180722128" sigma-channel="0.7421643518399363" sigma-noise="0.3457845038304513" total="1.1206711945841306">
        <stand>4.0561718954710067e-07 1.3498589579086402e-05 0.5700252641561447 3.248554364375941e-05 1.6147539342632556e-21 0.29258986531677855 0.41441785412978394 0.05700252641561447</stand>
        <channel-parameters>0.022524491466334312 0.5937632455522999 0.02847968459022733 0.014004655996773252 0.014763440161888065 0.44330643285135013 7.253017326964081e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="0.8245675500217756" sigma-channel="0.8020526274291717" sigma-noise="0.3062696168549336" total="1.1903785700034333">
        <stand>2.4270214422165807e-06 9.55082176826615e-06 0.4032658876942818 2.2984893019302873e-05 9.580873343295317e-21 0.415010399633498 0.5860276462590379 0.04032658876942817</stand>
        <channel-parameters>0.02253782996991481 0.4205775383628303 0.020602218283198786 1.047241273787665e-05 0.02848943278542045 0.5897177074917455 0.3418946091902183</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="2.9160027956183057" sigma-channel="1.969900777887084" sigma-noise="0.2992146101472991" total="3.531729146140671">
        <stand>1.9288482660668885e-06 1.1341030108890484e-09 7.154183413258917e-05 2.7293186922113094e-09 6.566665999337239e-21 2.638087629333643 1.24240329959214 7.1541834132506835e-06</stand>
        <channel-parameters>0.022720324809355086 0.00012369472996122212 2.4121489801008634e-06 0.03597423714269954 0.005864679945458781 1.2720255415003905 1.5035342788963169</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="2.4735130940892116" sigma-channel="2.4041941495168695" sigma-noise="0.34240080823206037" total="3.466360461446544">
        <stand>2.51076886161878e-06 9.556427821397298e-06 1.21064196153141 2.2998384479473153e-05 1.0549725703853269e-20 1.243117830784635 1.7585831189280496 0.12106419615314096</stand>
        <channel-parameters>0.02251513997144497 1.2625420190964134 0.020596140415052176 2.30368409409519e-06 0.028450674545594454 1.769619822316156 1.0260810248891143</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="2.2958007689714237" sigma-channel="2.223913264212684" sigma-noise="0.3457845038304513" total="3.214974074645108">
        <stand>4.056171895471008e-07 1.3498589579086405e-05 1.70998118739122 3.248554364375941e-05 4.6289612782213324e-21 0.8779984386210962 1.2436011794409025 0.17099811873912193</stand>
        <channel-parameters>0.02252449146633431 1.7816798493241988 0.02847968459022733 0.014004655996773252 0.014763440161888072 1.3302911475793413 0.00022185598494768862</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="2.4741936685707127" sigma-channel="2.4037653087325173" sigma-noise="0.3062696168549336" total="3.463166621355346">
        <stand>2.4270214422165803e-06 9.550821768266152e-06 1.2099318442190532 2.298489301930288e-05 8.827321507305798e-21 1.245269083024066 1.758512098764895 0.12099318442190529</stand>
        <channel-parameters>0.02253782996991481 1.2619142123934108 0.020602218283198786 1.0472412737876658e-05 0.028489432785420446 1.7695849847700569 1.0259069688006615</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="2.9156423783963343" sigma-channel="1.9696696815676364" sigma-noise="0.2992146101472991" total="3.5313026656055677">
        <stand>1.9288482660668885e-06 1.1341030108891817e-09 0.00021364854150641486 2.7293186922104483e-09 9.150272294158448e-21 2.637753726855358 1.2422663599467816 2.1364854150633246e-05</stand>
        <channel-parameters>0.022720324809355086 0.00016586180325394486 2.4121489801008634e-06 0.03597423714269954 0.005864679945458781 1.2718853368449483 1.5033501134204588</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="2.473274359215552" sigma-channel="2.403958673514762" sigma-noise="0.34240080823206037" total="3.466026784864468">
        <stand>2.51076886161878e-06 9.556427821397296e-06 1.2105749980475866 2.299838447947315e-05 1.0657375966137486e-20 1.2429626916385934 1.758403553898875 0.12105749980475868</stand>
        <channel-parameters>0.02251513997144497 1.2624414889536166 0.020596140415052176 2.30368409409519e-06 0.028450674545594454 1.7694391303536312 1.0259646102539206</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="2.2956984474512403" sigma-channel="2.2236457800354286" sigma-noise="0.3457845038304513" total="3.214715981200933">
        <stand>4.056171895471008e-07 1.3498589579086398e-05 1.7100284827243235 3.248554364375941e-05 6.997267048474108e-21 0.8778840172857161 1.2434273709151271 0.1710028482724324</stand>
        <channel-parameters>0.02252449146633431 1.7814847929905495 0.02847968459022733 0.014004655996773252 0.014763440161888072 1.3301052230666957 0.00021972325237828085</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="2.473948162958269" sigma-channel="2.4035110624645126" sigma-noise="0.3062696168549336" total="3.462814753723097">
        <stand>2.4270214422165803e-06 9.55082176826615e-06 1.2098647638707245 2.2984893019302883e-05 1.1949179113548092e-20 1.2451501409622798 1.7582975187710044 0.12098647638707238</stand>
        <channel-parameters>0.02253782996991481 1.2618234137409514 0.020602218283198786 1.0472412737876658e-05 0.028489432785420446 1.7693690536226465 1.0257953981856587</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="5.831825381292908" sigma-channel="3.9389835715588557" sigma-noise="0.2992146101472991" total="7.043813472674325">
        <stand>1.9288482660668873e-06 1.134103010889303e-09 0.00021418574341352552 2.7293186922121705e-09 6.243715212484588e-21 5.2760083074281425 2.4847381293616007 2.141857434133608e-05</stand>
        <channel-parameters>0.022720324809355086 0.00026847299656881495 2.4121489801008625e-06 0.03597423714269955 0.005864679945458781 2.54398098067306 3.0069764750547052</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="4.946906808910682" sigma-channel="4.807727536706201" sigma-noise="0.34240080823206037" total="6.906762581465205">
        <stand>2.5107688616187785e-06 9.556427821397298e-06 2.421250418362395 2.299838447947315e-05 1.1195627277558573e-20 2.486158091996249 3.5170764553415106 0.24212504183623942</stand>
        <channel-parameters>0.022515139971444966 2.525033773121428 0.020596140415052172 2.30368409409519e-06 0.02845067454559447 3.5391492986510493 2.0521038424606317</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="4.591550386111072" sigma-channel="4.447108444451587" sigma-noise="0.3457845038304513" total="6.401458848418742">
        <stand>4.056171895471008e-07 1.3498589579086405e-05 3.4199860386642547 3.248554364375941e-05 6.243715212484588e-21 1.7559396665745028 2.487115454618917 0.34199860386642555</stand>
        <channel-parameters>0.022524491466334316 3.5632621704815746 0.02847968459022732 0.014004655996773252 0.014763440161888061 2.6604893329023596 0.0004426456036106562</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="4.948264572447978" sigma-channel="4.806859286071724" sigma-noise="0.3062696168549336" total="6.9054340597276145">
        <stand>2.427021442216581e-06 9.55082176826615e-06 2.419830125265361 2.2984893019302876e-05 1.0334425179284836e-20 2.490478695017239 3.516916907532845 0.24198301252653603</stand>
        <channel-parameters>0.022537829969914804 2.5237830254605917 0.020602218283198786 1.047241273787665e-05 0.028489432785420446 3.5390620039664094 2.051758152293822</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="5.83146496406604" sigma-channel="3.938752434025751" sigma-noise="0.2992146101472991" total="7.043385815543481">
        <stand>1.9288482660668873e-06 1.1341030108892787e-09 0.0003561950078644826 2.7293186922118834e-09 8.396720458168929e-21 5.275674404949856 2.4846011897162423 3.56195007864318e-05</stand>
        <channel-parameters>0.022720324809355086 0.0003106400698615414 2.4121489801008625e-06 0.03597423714269955 0.005864679945458781 2.5438407760176167 3.006792309578846</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="4.946668096735941" sigma-channel="4.807492034106192" sigma-noise="0.34240080823206037" total="6.906427675052975">
        <stand>2.5107688616187785e-06 9.556427821397298e-06 2.4211835007955993 2.299838447947315e-05 9.688523605579533e-21 2.4860029528502086 3.5168968903123363 0.24211835007955987</stand>
        <channel-parameters>0.022515139971444966 2.5249332429786318 0.020596140415052172 2.30368409409519e-06 0.02845067454559447 3.538968606688524 2.051987427825438</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="4.591448040193154" sigma-channel="4.446840925125286" sigma-noise="0.3457845038304513" total="6.401199594002045">
        <stand>4.056171895471008e-07 1.3498589579086402e-05 3.4200333015668316 3.248554364375941e-05 5.81311416334772e-21 1.755825245239122 2.4869416460931415 0.3420033301566831</stand>
        <channel-parameters>0.022524491466334316 3.5630671141479238 0.02847968459022732 0.014004655996773252 0.014763440161888061 2.660303408389714 0.00044051287104127014</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="4.948019089554504" sigma-channel="4.806605011017719" sigma-noise="0.3062696168549336" total="6.905081152364894">
        <stand>2.427021442216581e-06 9.550821768266152e-06 2.4197630909141936 2.2984893019302876e-05 9.042622031874231e-21 2.4903597529554533 3.5167023275389537 0.24197630909141934</stand>
        <channel-parameters>0.022537829969914804 2.5236922268081305 0.020602218283198786 1.047241273787665e-05 0.028489432785420446 3.5388460728189983 2.051646581678818</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="1.1363414503689332e-07" sigma-stand="4.5317401045960975e-10" bound="6.829665418039963e-10" sigma-canonical="3.053530279648741e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="7.081753585427007e-07" sigma-stand="1.0052339618550462e-05" bound="5.955813262083956e-05" sigma-canonical="1.0707304529443191e-05"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.0359711154513092e-06" sigma-stand="1.4855108707588163e-05" bound="5.0488607563383206e-08" sigma-canonical="1.032870706504345e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="6.617912469814121e-07" sigma-stand="8.767500344992019e-06" bound="5.955812219419056e-05" sigma-canonical="3.69618069245731e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.79124662849811e-08" sigma-stand="6.513245144804903e-11" bound="4.684599785004239e-11" sigma-canonical="5.3882772036846046e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.8599363946199806e-08" sigma-stand="1.9982389609702988e-11" bound="7.338981208687631e-11" sigma-canonical="5.388273791302265e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7640892902060176e-08" sigma-stand="4.591734561515539e-11" bound="5.855671526615429e-11" sigma-canonical="5.3882740596138324e-08"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="1.1254705391067542e-07" sigma-stand="1.8557968823459752e-10" bound="8.102183728442937e-10" sigma-canonical="3.4916301529620373e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="7.25404675429919e-07" sigma-stand="1.040329882365403e-05" bound="8.842709274229225e-05" sigma-canonical="1.0077495258641196e-05"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="6.72363859235446e-07" sigma-stand="1.4620237433244732e-05" bound="6.645484160163178e-08" sigma-canonical="7.310323807694168e-06"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="6.851235372326401e-07" sigma-stand="8.459860452238748e-06" bound="9.505364223967709e-08" sigma-canonical="7.310321129912386e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8150771658450245e-08" sigma-stand="5.2255286948692445e-11" bound="1.1032915661367987e-10" sigma-canonical="6.161347815255954e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7740772938418915e-08" sigma-stand="1.6404808174711718e-11" bound="7.568265680056246e-11" sigma-canonical="6.161346796534526e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7753470430495232e-08" sigma-stand="1.401379548966748e-11" bound="6.681757393589057e-11" sigma-canonical="6.16134678438711e-08"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="1.1264118906511651e-07" sigma-stand="4.592770415642876e-10" bound="4.0243102031165396e-10" sigma-canonical="3.531003501959026e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="6.559949142720376e-07" sigma-stand="1.0397914642014578e-05" bound="5.904776048174325e-05" sigma-canonical="1.0713995947195063e-05"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.0262226323584006e-06" sigma-stand="1.5524402435457265e-05" bound="3.2598519240789313e-08" sigma-canonical="1.033557112089105e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="7.019971820585445e-07" sigma-stand="5.165997373825918e-06" bound="5.904774291892003e-05" sigma-canonical="3.7106897955917747e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.7768466202313446e-08" sigma-stand="7.107867340571692e-11" bound="5.6574154862032755e-11" sigma-canonical="6.230827836079504e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7488471143542024e-08" sigma-stand="3.494623971231987e-11" bound="6.093237893299761e-11" sigma-canonical="6.230825139562527e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.8423131491104046e-08" sigma-stand="7.869136990783362e-12" bound="6.716423082659563e-11" sigma-canonical="6.23082493293134e-08"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="1.1265264808431308e-07" sigma-stand="1.6870263500092859e-10" bound="1.256895841894806e-09" sigma-canonical="3.1220280205769285e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="7.259838427543492e-07" sigma-stand="1.0404233348547686e-05" bound="8.851209034437198e-05" sigma-canonical="1.0071963279438548e-05"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="6.729924085217791e-07" sigma-stand="1.4620511782281368e-05" bound="8.77739220669881e-08" sigma-canonical="7.302695260754339e-06"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="6.858758633862921e-07" sigma-stand="8.451164186494396e-06" bound="4.240800785246384e-08" sigma-canonical="7.302695552181447e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="1.8166778475284846e-08" sigma-stand="5.4527577477027254e-11" bound="6.042116712313071e-11" sigma-canonical="5.5091466679202305e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="1.7758018010531913e-08" sigma-stand="2.5612863639423507e-11" bound="8.871820776250994e-11" sigma-canonical="5.509145472873163e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="1.7770572854217292e-08" sigma-stand="1.4504139199291352e-11" bound="8.888178970363338e-11" sigma-canonical="5.509145474645225e-08"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9564465030727956e-05" current="1e-10" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.003333332176894892" current="1e-05" limiting-channel="G3" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.3941314123516247" current="4.84813681109536e-06" limiting-channel="G4" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.004825545732612751" current="1.454441043328608e-05" limiting-channel="G1" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.002908876840326364" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333173268566617" current="1e-06" limiting-channel="G3" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
